#!/usr/bin/python3
"""sensitivity: how far each reading of cases/okada2007 moves the steady-state
strength and the void ratio (issue 22, first item). One factor at a time
against the reference set-up (../common), 3 random specimens each.

    sensitivity.py run [-quick] [-j 2] [-only KEY ...]   runs, then the table
    sensitivity.py table [-quick]                         the table of finished runs

Measured per variant: the steady-state t (summary `steadyStateDeviator`, MIT
t, the mean over the last 10 % of the strain range) of tests 8 (restraint)
and 14 (none), and the void ratio at the start of shearing (summary
`voidRatioInitial`; after the drained re-consolidation for 9-14) of tests 1,
9 and 12 (and of 8 and 14 from their shears). The e0 runs shear only to
0.2 % axial strain (e0 is fixed before shearing starts): they cost the
generation and consolidation only, and are shared by the quick and the full
set. A factor that cannot change e0 (it acts only while shearing:
pore-force reading, couplingInterval) or a test it does not apply to (the
consolidation path of tests 9-14 for test 1 and 8) is not run: the table
shows "=" (the reference's value by construction).

Sets (levels in VARIANTS below):
  -quick  every level but damping ratio 1.0 (its consolidations do not
          converge within maxTime: 5 s simulated per run), tests 8 and 14
          sheared to 5 % axial strain (their steady-state t then is the mean over 4.5-5 %: compare
          it with the quick reference, not with Table 3), 3 seeds;
  full    the same levels, shears to 10 % as cases/okada2007, 3 seeds.
Run directories: runs/<set>/<variant>/testNN-sK (shears) and
runs/e0/<variant>/testNN-sK (e0 runs), each with its own copy of ../common,
edited; a run is finished when its study.done exists (cases/studies/studyLib:
finished runs are skipped, so an interrupted run resumes). Two runs at a time
(-j), each under nice. Results: results/sensitivity[-quick].dat, .md, .png,
copied to doc/okada2007/.
"""
import argparse
import concurrent.futures
import os
import re
import shutil
import sys
import threading
import time

HERE = os.path.dirname(os.path.realpath(__file__))
CASES = os.path.dirname(HERE)                       # cases/okada2007
REPO = os.path.realpath(os.path.join(CASES, "..", ".."))
sys.path.insert(0, os.path.join(REPO, "cases", "studies"))
sys.dont_write_bytecode = True
import studyLib  # noqa: E402  (Run, Runner._execute, setSeed, hms; poroDemResults as studyLib.results)

SEEDS = (1, 2, 3)
SHEAR_TESTS = (8, 14)       # steady-state t
E0_TESTS = (1, 9, 12)       # e0 at the start of shearing
E0_STRAIN = 0.002
# Relative cost of a run (for the ETA): a shear to 10 % at couplingInterval 10 is 1
COST_E0 = 0.3


def sub(path, pattern, repl, count=0):
    """An edit: (file relative to the variant directory, regex, replacement)."""
    return (path, pattern, repl, count)


DEM, LOAD, COUP = "common/demProperties", "common/loadingProperties", "common/couplingProperties"


def entry(path, name, value):
    return sub(path, r"(\b%s\s+)[^;]*;" % re.escape(name), r"\g<1>%s;" % value)


# Consolidation path of tests 9-14 (the test's own loadingProperties): without
# the drained re-consolidation, i.e. sheared straight after the consolidation
def noRelease():
    return [sub("TEST/constant/loadingProperties", r'#include\s+"\.\./\.\./common/releaseRolling".*\n',
                "_beforeShearing {}\n", -1)]   # -1: tests 1-8 have no such include


# (factor, level label, key, edits, tests it applies to (None: all), shear-only?, cost factor of a shear)
VARIANTS = [
    ("reference", "as cases/okada2007", "reference", [], None, False, 1.0),
    ("damping ratio zeta (0.5)", "0.2", "zeta0.2", [entry(DEM, "zeta", 0.2)], None, False, 1.0),
    ("damping ratio zeta (0.5)", "1.0 (critical)", "zeta1.0", [entry(DEM, "zeta", 1.0)], None, False, 1.0),
    ("rolling limit (0.15)", "0.1", "rollingLimit0.1", [entry(DEM, "rollingLimit", 0.1)], None, False, 1.0),
    ("rolling limit (0.15)", "0.3", "rollingLimit0.3", [entry(DEM, "rollingLimit", 0.3)], None, False, 1.0),
    ("generation friction (0.05)", "0.2", "genFriction0.2", [entry(DEM, "generationFriction", 0.2)], None,
     False, 1.0),
    ("generation friction (0.05)", "0", "genFriction0", [entry(DEM, "generationFriction", 0.0)], None,
     False, 1.0),
    ("generation procedure", "growth 4x slower (growthSteps 16000)", "growth16000",
     [entry(DEM, "growthSteps", 16000)], None, False, 1.0),
    ("generation procedure", "rolling restraint on while growing (generationRolling yes)", "genRolling",
     [entry(DEM, "generationRolling", "yes")], None, False, 1.0),
    # tests 9-14 have no rolling restraint at the walls: the same by construction
    ("generation procedure", "no rolling restraint at the walls either while growing (generationWallRolling no)",
     "genNoWallRolling", [sub(DEM, r"(\n(\s*)generationRolling\s+no;)", r"\1\n\2generationWallRolling no;")],
     tuple(range(1, 9)), False, 1.0),
    ("consolidation path", "9-14 consolidated without the restraint, no re-consolidation", "consNone",
     [sub(LOAD, r"\n\s*rolling\s+linearSpring;", "")] + noRelease(), (9, 12, 14), False, 1.0),
    ("consolidation path", "9-14 consolidated with it, sheared without re-consolidation", "noRelease",
     noRelease(), (9, 12, 14), False, 1.0),
    ("consolidation path", "walls 10x slower (maxWallRate 0.005 m/s)", "wallRate0.005",
     [sub(LOAD, r"(\n(\s*)unbalancedForceRatio\s+0.01;)", r"\1\n\2maxWallRate             0.005;"),
      sub("common/releaseRolling", r"(\n(\s*)unbalancedForceRatio\s+0.01;)", r"\1\n\2maxWallRate             0.005;")],
     None, False, 1.0),
    ("pore-force reading (effectiveStress)", "paper (eqs 6-7 as written)", "poreForcesPaper",
     [entry(COUP, "poreForces", "paper")], None, True, 1.0),
    ("couplingInterval (10)", "1 (every step, the paper)", "coupling1",
     [entry(COUP, "couplingInterval", 1)], None, True, 3.5),
]
# Generation procedures tried for issue 22's second item (e0all only)
NINE_TO_14 = tuple(range(9, 15))
# YADE's triaxial compaction (growth frictionDecrease) to the consolidation
# stress, from the contact law's mu (generationFriction goes)
REFD = [sub(DEM, r"generationFriction\s+[^;]*;", "growth             frictionDecrease;\n"
            "        generationStress   20e3;")]
NO_WALL_ROLLING = [sub(DEM, r"(\n(\s*)generationRolling\s+no;)", r"\1\n\2generationWallRolling no;")]
CANDIDATES = [
    ("consolidation path", "9-14 sheared after the consolidation with the restraint (no re-consolidation)",
     "noRelease9to14", noRelease(), NINE_TO_14, False, 1.0),
    ("generation friction + path", "generationFriction 0.2, 9-14 without re-consolidation", "genFriction0.2noRelease",
     [entry(DEM, "generationFriction", 0.2)] + noRelease(), None, False, 1.0),
    ("generation procedure + path", "generationWallRolling no, 9-14 without re-consolidation",
     "genNoWallRollingNoRelease",
     [sub(DEM, r"(\n(\s*)generationRolling\s+no;)", r"\1\n\2generationWallRolling no;")] + noRelease(),
     None, False, 1.0),
    ("generation friction + path", "generationFriction 0, 9-14 without re-consolidation", "genFriction0noRelease",
     [entry(DEM, "generationFriction", 0.0)] + noRelease(), None, False, 1.0),
    ("generation procedure", "growth frictionDecrease (YADE's triaxial compaction) to 20 kPa", "genREFD",
     REFD, None, False, 1.0),
    ("generation procedure", "growth frictionDecrease to 20 kPa, generationWallRolling no", "genREFDNoWallRolling",
     REFD + NO_WALL_ROLLING, None, False, 1.0),
    ("generation procedure + path", "growth frictionDecrease, generationWallRolling no, 9-14 without "
     "re-consolidation", "genREFDNoWallRollingNoRelease", REFD + NO_WALL_ROLLING + noRelease(), None, False, 1.0),
]
QUICK = ("reference", "zeta0.2", "rollingLimit0.1", "rollingLimit0.3", "genFriction0", "genFriction0.2", "growth16000", "genRolling",
         "genNoWallRolling", "consNone", "noRelease", "wallRate0.005", "poreForcesPaper", "coupling1")


def variants(quick):
    return [v for v in VARIANTS if not quick or v[2] in QUICK]


def applies(v, test):
    tests = v[4]
    return tests is None or test in tests


def makeCase(vdir, key, edits, test, seed, strain):
    """runs/.../<variant>/testNN-sK from ../testNN and ../common with the edits."""
    common = os.path.join(vdir, "common")
    if not os.path.isdir(common):
        tmp = common + ".tmp%d" % threading.get_ident()
        shutil.copytree(os.path.join(CASES, "common"), tmp)
        for path, pat, repl, count in edits:
            if path.startswith("common/"):
                _edit(os.path.join(vdir, path.replace("common/", os.path.basename(tmp) + "/", 1)), pat, repl, count)
        _edit(os.path.join(tmp, "loadingProperties"), r"(\baxialStrain\s+)[^;]*;", r"\g<1>%g;" % strain, 0)
        try:
            os.rename(tmp, common)
        except OSError:         # the other worker made it first
            shutil.rmtree(tmp)
    case = os.path.join(vdir, "test%02d-s%d" % (test, seed))
    if os.path.exists(case):
        shutil.rmtree(case)
    src = os.path.join(CASES, "test%02d" % test)
    os.makedirs(os.path.join(case, "constant"))
    shutil.copytree(os.path.join(src, "system"), os.path.join(case, "system"))
    for f in os.listdir(os.path.join(src, "constant")):
        p = os.path.join(src, "constant", f)
        if os.path.isfile(p):
            shutil.copy(p, os.path.join(case, "constant", f))
    for path, pat, repl, count in edits:
        if path.startswith("TEST/"):
            _edit(os.path.join(case, path[5:]), pat, repl, count)
    studyLib.setSeed(case, seed)
    return ["blockMesh", "poroDemFoam"]


def _edit(path, pat, repl, count):
    """count 0: all matches, at least one; -1: all matches, none is fine."""
    text = open(path).read()
    new, n = re.subn(pat, repl, text, count=max(count, 0))
    if n == 0 and count >= 0:
        raise RuntimeError("sensitivity: no match of %r in %s" % (pat, path))
    open(path, "w").write(new)


def plan(quick):
    """The runs: (variant, test, seed, kind 'shear'|'e0', studyLib.Run)."""
    setName = "quick" if quick else "full"
    strain = 0.05 if quick else 0.10
    out = []
    for v in variants(quick):
        factor, label, key, edits, tests, shearOnly, cost = v
        for kind, testList, vdir, st, c in (
                ("shear", SHEAR_TESTS, os.path.join(HERE, "runs", setName, key), strain, cost*strain/0.10),
                ("e0", () if shearOnly else E0_TESTS, os.path.join(HERE, "runs", "e0", key), E0_STRAIN, COST_E0)):
            for t in testList:
                if not applies(v, t):
                    continue
                for s in SEEDS:
                    case = os.path.join(vdir, "test%02d-s%d" % (t, s))
                    run = studyLib.Run("%s %s test %d seed %d" % (kind, key, t, s), case,
                                       lambda vd=vdir, k=key, e=edits, t=t, s=s, st=st: makeCase(vd, k, e, t, s, st),
                                       estimate=c)
                    out.append((v, t, s, kind, run))
    return out


def go(runs, jobs):
    runner = studyLib.Runner([r for *_, r in runs])
    # a run that failed (study.failed) is not retried unless RETRY is set: a
    # failure is a result here (e.g. a consolidation path that does not converge)
    todo = [r for *_, r in runs if not r.done() and
            (os.environ.get("RETRY") or not os.path.exists(os.path.join(r.case, studyLib.FAILED)))]
    total = len(runs)
    print("sensitivity: %d runs, %d finished already, %d to run, %d at a time"
          % (total, total - len(todo), len(todo), jobs), flush=True)
    left = sum(r.estimate for r in todo)
    lock = threading.Lock()
    state = {"done": total - len(todo), "spentEstimate": 0.0, "left": left}
    t0 = time.time()

    def one(r):
        try:
            cmds = r.make()
            info = runner._execute(r, cmds)
        except Exception as e:
            runner._fail(r, "could not make or run the case: %s" % e)
            info = None
        with lock:
            state["done"] += 1
            state["spentEstimate"] += r.estimate
            state["left"] -= r.estimate
            spent = time.time() - t0
            eta = spent/state["spentEstimate"]*state["left"] if state["spentEstimate"] else float("nan")
            what = "FAILED (%s)" % runner.failed[-1][1] if info is None else \
                "done in %.0f s wall, %.0f s CPU" % (info["wall"], info["cpu"])
            print("[%d/%d] %s: %s; elapsed %s, ETA %s" % (state["done"], total, r.name, what,
                                                         studyLib.hms(spent), studyLib.hms(eta)), flush=True)

    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        list(pool.map(one, todo))
    print("sensitivity: %d runs took %s%s" % (len(todo), studyLib.hms(time.time() - t0),
          "; FAILED: " + ", ".join(n for n, _ in runner.failed) if runner.failed else ""), flush=True)


# ----------------------------------------------------------------------------
# The table
# ----------------------------------------------------------------------------

def value(run, kind):
    if not run.done():
        return None
    try:
        s = studyLib.results.summary(run.case)
        return float(s["voidRatioInitial"]) if kind == "e0" else float(s["steadyStateDeviator"])/1e3
    except (OSError, KeyError, ValueError, studyLib.results.ResultsError):
        return None


def table(quick):
    import numpy as np
    runs = plan(quick)
    # what each (variant key, quantity) has: quantity = ("t", test) or ("e0", test)
    vals = {}
    for v, t, s, kind, r in runs:
        if kind == "shear":
            vals.setdefault((v[2], ("t", t)), []).append(value(r, "t"))
            vals.setdefault((v[2], ("e0", t)), []).append(value(r, "e0"))
        else:
            vals.setdefault((v[2], ("e0", t)), []).append(value(r, "e0"))
    quantities = [("t", t) for t in SHEAR_TESTS] + [("e0", t) for t in E0_TESTS] + [("e0", t) for t in SHEAR_TESTS]

    def stats(key, q):
        """(mean, min, max, n) over the finished seeds; 'same' if not run by construction."""
        if (key, q) not in vals:
            return "same"
        x = [a for a in vals[(key, q)] if a is not None]
        if not x:
            return None
        return (float(np.mean(x)), min(x), max(x), len(x))

    ref = {q: stats("reference", q) for q in quantities}
    rows = []
    for v in variants(quick):
        row = {"factor": v[0], "level": v[1], "key": v[2]}
        for q in quantities:
            st = stats(v[2], q)
            if st == "same":
                st = ref[q]
                row[q] = ("same", st)
            else:
                row[q] = ("run", st)
        rows.append(row)

    setName = "quick" if quick else "full"
    suffix = "-quick" if quick else ""
    outDir = os.path.join(HERE, "results")
    os.makedirs(outDir, exist_ok=True)
    strain = 5 if quick else 10
    title = ("cases/okada2007 sensitivity, %s set: one factor at a time, seeds %s; t_ss = steady-state t [kPa] "
             "(MIT, mean over the last 10 %% of a shear to %d %% axial strain), e0 at the start of shearing"
             % (setName, ",".join(map(str, SEEDS)), strain))
    # .dat
    cols = []
    for q in quantities:
        n = "%s%d" % ("tss" if q[0] == "t" else "e0_", q[1])
        cols += [n + "Mean", n + "Min", n + "Max"]
    with open(os.path.join(outDir, "sensitivity%s.dat" % suffix), "w") as f:
        f.write("# %s\n# per quantity: mean, min, max over the seeds; nan: not finished; a factor that cannot "
                "change a quantity repeats the reference's value (see the .md: '=')\n" % title)
        f.write("# key " + " ".join(cols) + "\n")
        for row in rows:
            cells = [row["key"]]
            for q in quantities:
                st = row[q][1]
                cells += ["nan"]*3 if st is None else ["%.4g" % st[0], "%.4g" % st[1], "%.4g" % st[2]]
            f.write(" ".join(cells) + "\n")
    # .md
    def fmtCell(row, q):
        how, st = row[q]
        if st is None:
            return "—"
        if how == "same":
            return "="
        digits = 1 if q[0] == "t" else 3
        r = ref[q]
        m = "%.*f" % (digits, st[0])
        rng = "%.*f–%.*f" % (digits, st[1], digits, st[2])
        if row["key"] == "reference" or r is None:
            return "%s (%s)" % (m, rng)
        d = st[0] - r[0]
        rel = (" %+.0f %%" % (100*d/r[0])) if q[0] == "t" and r[0] else ""
        return "%s (%s) %+.*f%s" % (m, rng, digits, d, rel) + ("" if st[3] == len(SEEDS) else " [%d seeds]" % st[3])

    heads = ["factor (reference)", "level"] + \
        ["t_ss test %d [kPa]" % t for t in SHEAR_TESTS] + ["e0 test %d" % t for t in E0_TESTS] + \
        ["e0 test %d" % t for t in SHEAR_TESTS]
    md = ["<!-- written by cases/okada2007/sensitivity/sensitivity.py table%s: do not edit -->" % (" -quick" if quick else ""),
          "", title[0].upper() + title[1:] + ".", "",
          "Each cell: mean over the seeds (range) and the change of the mean against the reference; "
          "'=': not run, the factor cannot change it (it acts only in shearing, or not on this test); "
          "'—': not finished.", "",
          "| " + " | ".join(heads) + " |", "|" + "---|"*len(heads)]
    for row in rows:
        md.append("| " + " | ".join([row["factor"], row["level"]] + [fmtCell(row, q) for q in quantities]) + " |")
    md.append("")
    fin = [r for *_, r in runs if r.done()]
    cpu = sum(r.info().get("cpu", 0.0) for r in fin)
    wall = sum(r.info().get("wall", 0.0) for r in fin)
    failed = [r.name for *_, r in runs if os.path.exists(os.path.join(r.case, studyLib.FAILED))]
    md.append("Runs: %d of %d finished (%d e0 runs, %d shears), %d failed%s; solver CPU %s in all, wall-clock %s "
              "summed over the runs (two at a time on a shared machine)."
              % (len(fin), len(runs), sum(1 for x in runs if x[3] == "e0" and x[4].done()),
                 sum(1 for x in runs if x[3] == "shear" and x[4].done()), len(failed),
                 (" (" + ", ".join(failed) + ")") if failed else "", studyLib.hms(cpu), studyLib.hms(wall)))
    md.append("")
    md.append("Paper (Table 2, Table 3): t_ss test 8 189.4, test 14 179.8 kPa; e0 test 1 0.914, 9 0.914, "
              "12 0.850, 8 0.766, 14 0.766.")
    mdText = "\n".join(md) + "\n"
    open(os.path.join(outDir, "sensitivity%s.md" % suffix), "w").write(mdText)
    # .png
    try:
        _plot(rows, quantities, ref, os.path.join(outDir, "sensitivity%s.png" % suffix), title)
    except Exception as e:  # a missing matplotlib must not lose the table
        print("sensitivity: no figure (%s)" % e, file=sys.stderr)
    docDir = os.path.join(REPO, "doc", "okada2007")
    os.makedirs(docDir, exist_ok=True)
    for ext in ("dat", "md", "png"):
        p = os.path.join(outDir, "sensitivity%s.%s" % (suffix, ext))
        if os.path.exists(p):
            shutil.copy(p, docDir)
    print(mdText)
    return rows


def _plot(rows, quantities, ref, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    fig, axes = plt.subplots(1, 2, figsize=(13, 0.45*len(rows) + 2), sharey=True)
    labels = ["%s: %s" % (r["factor"].split(" (")[0], r["level"].split(" (")[0]) for r in rows]
    y = np.arange(len(rows))[::-1]
    for ax, kind in zip(axes, ("t", "e0")):
        qs = [q for q in quantities if q[0] == kind]
        w = 0.8/len(qs)
        for j, q in enumerate(qs):
            for i, row in enumerate(rows):
                how, st = row[q]
                if st is None or how == "same" or ref[q] is None:
                    continue
                r = ref[q][0]
                f = (lambda x: x/r) if kind == "t" else (lambda x: x - r)
                yy = y[i] + (j - (len(qs) - 1)/2)*w
                clip = (lambda x: min(max(x, 0.25), 4.0)) if kind == "t" else (lambda x: x)
                ax.barh(yy, clip(f(st[0])) - (1 if kind == "t" else 0), left=1 if kind == "t" else 0, height=w,
                        color="C%d" % j, label="test %d" % q[1] if i == 0 else None)
                ax.plot([clip(f(st[1])), clip(f(st[2]))], [yy, yy], color="k", lw=1)
                if kind == "t" and clip(f(st[0])) != f(st[0]):
                    ax.text(clip(f(st[0])), yy, " x%.2g (off the axis)" % f(st[0]), fontsize=7, va="center")
        ax.axvline(1 if kind == "t" else 0, color="k", lw=0.8)
        if kind == "t":
            ax.set_xscale("log")
            ax.set_xlim(0.2, 5.0)
        ax.set_xlabel("t_ss / reference's mean (bar: mean over the seeds, line: range)" if kind == "t"
                      else "e0 − reference's mean (bar: mean, line: range)")
        ax.legend(fontsize=8, loc="lower right")
    axes[0].set_yticks(y)
    axes[0].set_yticklabels(labels, fontsize=8)
    fig.suptitle(title, fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def e0all(keys, jobs, run=True):
    """e0 at the start of shearing of all 14 tests on the seeds, per variant
    (issue 22, second item): results/e0all-<key>.dat, mean/min/max against
    Table 2 and the count within 0.015."""
    import numpy as np
    paper = {int(l.split()[0]): float(l.split()[2]) for l in open(os.path.join(CASES, "paper.dat"))
             if l.strip() and not l.startswith("#")}
    byKey = {v[2]: v for v in VARIANTS + CANDIDATES}
    runs = []
    for key in keys:
        v = byKey[key]
        vdir = os.path.join(HERE, "runs", "e0", key)
        for t in sorted(paper):     # all 14, also where the variant is the reference's by construction
            for s in SEEDS:
                case = os.path.join(vdir, "test%02d-s%d" % (t, s))
                runs.append((v, t, s, "e0", studyLib.Run("e0 %s test %d seed %d" % (key, t, s), case,
                             lambda vd=vdir, k=key, e=v[3], t=t, s=s: makeCase(vd, k, e, t, s, E0_STRAIN),
                             estimate=COST_E0)))
    if run:
        go(runs, jobs)
    out = []
    for key in keys:
        lines = ["# e0 at the start of shearing, variant %s (%s: %s), seeds %s; Table 2's e0; mean - Table 2"
                 % (key, byKey[key][0], byKey[key][1], ",".join(map(str, SEEDS))),
                 "# test e0Mean e0Min e0Max n e0Paper diff within0.015"]
        ok = 0
        for t in sorted(paper):
            x = [value(r, "e0") for v, tt, s, k, r in runs if v[2] == key and tt == t]
            x = [a for a in x if a is not None]
            if not x:
                lines.append("%d nan nan nan 0 %.3f nan no" % (t, paper[t]))
                continue
            m = float(np.mean(x))
            good = abs(m - paper[t]) <= 0.015
            ok += good
            lines.append("%d %.4f %.4f %.4f %d %.3f %+.4f %s" % (t, m, min(x), max(x), len(x), paper[t], m - paper[t],
                                                                "yes" if good else "no"))
        lines.append("# %d of 14 within 0.015 of Table 2" % ok)
        os.makedirs(os.path.join(HERE, "results"), exist_ok=True)
        path = os.path.join(HERE, "results", "e0all-%s.dat" % key)
        open(path, "w").write("\n".join(lines) + "\n")
        out.append(path)
        print("\n".join(lines), flush=True)
    return out


def e0allTable(keys):
    """results/e0all.md (and its doc copy): the e0all tables of the variants
    side by side, each cell mean (range) and the difference from Table 2."""
    byKey = {v[2]: v for v in VARIANTS + CANDIDATES}
    cols, have = {}, []
    for key in keys:
        path = os.path.join(HERE, "results", "e0all-%s.dat" % key)
        if not os.path.exists(path):
            continue
        have.append(key)
        for l in open(path):
            if l.startswith("#") or not l.strip():
                continue
            f = l.split()
            cols.setdefault(int(f[0]), {"paper": f[5]})[key] = f
    heads = ["test", "Table 2"] + ["%s: %s" % (byKey[k][0], byKey[k][1]) if k != "reference" else "reference"
                                   for k in have]
    md = ["<!-- written by cases/okada2007/sensitivity/sensitivity.py e0all %s: do not edit -->" % " ".join(have), "",
          "e0 at the start of shearing (after the drained re-consolidation for 9-14 where the path has it), mean over "
          "seeds %s (range) and the mean's difference from Table 2; bold: within 0.015." % ",".join(map(str, SEEDS)), "",
          "| " + " | ".join(heads) + " |", "|" + "---|"*len(heads)]
    within = {k: 0 for k in have}
    for t in sorted(cols):
        cells = [str(t), cols[t]["paper"]]
        for k in have:
            f = cols[t].get(k)
            if f is None or f[1] == "nan":
                cells.append("—")
                continue
            good = f[7] == "yes"
            within[k] += good
            c = "%s (%s–%s) %s" % (f[1][:5], f[2][:5], f[3][:5], "%+.3f" % float(f[6]))
            cells.append("**%s**" % c if good else c)
        md.append("| " + " | ".join(cells) + " |")
    md.append("| within 0.015 | | " + " | ".join("%d of %d" % (within[k], len(cols)) for k in have) + " |")
    text = "\n".join(md) + "\n"
    open(os.path.join(HERE, "results", "e0all.md"), "w").write(text)
    docDir = os.path.join(REPO, "doc", "okada2007")
    os.makedirs(docDir, exist_ok=True)
    open(os.path.join(docDir, "e0all.md"), "w").write(text)
    for k in have:
        shutil.copy(os.path.join(HERE, "results", "e0all-%s.dat" % k), docDir)
    print(text)


E0ALL_KEYS = ("reference", "genNoWallRolling", "genNoWallRollingNoRelease", "noRelease9to14", "genFriction0",
              "genFriction0noRelease", "genFriction0.2noRelease", "genREFD", "genREFDNoWallRolling",
              "genREFDNoWallRollingNoRelease")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cmd", choices=("run", "table", "e0all"))
    ap.add_argument("keys", nargs="*", help="e0all: the variant keys")
    ap.add_argument("-quick", action="store_true")
    ap.add_argument("-j", type=int, default=2)
    ap.add_argument("-only", nargs="*", help="variant keys to run (default: all of the set)")
    a = ap.parse_args()
    if a.cmd == "e0all":
        if a.keys:
            e0all(a.keys, a.j)
        e0allTable(E0ALL_KEYS)
        return
    if a.cmd == "run":
        runs = plan(a.quick)
        if a.only:
            runs = [x for x in runs if x[0][2] in a.only]
        # the cheap e0 runs first, so that the generation's effect shows early
        runs.sort(key=lambda x: (x[3] != "e0", x[0][2] != "reference"))
        go(runs, a.j)
    table(a.quick)


if __name__ == "__main__":
    main()
