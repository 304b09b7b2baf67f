#!/usr/bin/python3
"""seedEnsemble: a case run on K random specimens, its statistics in one table (issue 19, section 1).

    seedEnsemble.py run <case> -k K [-w WORK] [-o TABLE] [--to 0.10]
    seedEnsemble.py stats <finished case> ... [-o TABLE] [--to 0.10]

run: copies <case> (its 0.orig or 0, constant, system; any poroDEM triaxial
case whose specimen is generated: tutorials/undrainedTriaxial,
cases/okada2007/testNN) to WORK/seed<k> for k = 1..K, sets the specimen's
seed (`_seed` macro if the case has one, else particles/specimenCoeffs/seed
of constant/demProperties), runs blockMesh and poroDemFoam in each (one at a
time; a seed already finished, `study.done`, is skipped; a failed one is
reported and left out) and writes the table. stats: the table of runs that
have finished already (the studies call ensemble() on their shears).

The table (TABLE, default WORK/ensemble.dat) has a row per run: seed/name,
e0, peak u, final u, peak t, final t (kPa; "final" the mean over the last
10 % of the strain range, as the summary), the class (summary `behaviour`),
CPU and wall-clock time; then rows `mean` and `spread` (the sample standard
deviation over the runs; for the class, how many runs show each class). The
curves' statistics go beside it in TABLE with .curves.dat: per axial strain
(201 points over [0, to], cut to the shortest run) the mean, spread, min
and max over the runs of u(eps_a) and t(eps_a) [kPa].
"""
import argparse
import json
import os
import re
import shutil
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
sys.dont_write_bytecode = True
import studyLib  # noqa: E402

CLASSES = ("loose", "medium", "dense")


def runStats(case, hi=0.10):
    """The scalars of one finished run."""
    c = studyLib.curves(case)
    keep = c["eps"] <= hi + 1e-12
    eps, u, t = c["eps"][keep], c["u"][keep], c["t"][keep]
    last = eps >= 0.9*eps[-1]
    s = studyLib.results.summary(case)
    info = {}
    if os.path.exists(os.path.join(case, studyLib.DONE)):
        info = json.load(open(os.path.join(case, studyLib.DONE)))
    e0 = float(s.get("voidRatioInitial", "nan"))
    if not e0 > 0 and len(c["e"]):
        e0 = float(c["e"][0])
    return {"name": os.path.basename(os.path.normpath(case)), "e0": e0,
            "peakU": float(np.max(u))/1e3, "finalU": float(np.mean(u[last]))/1e3,
            "peakT": float(np.max(t))/1e3, "finalT": float(np.mean(t[last]))/1e3,
            "class": s.get("behaviour", "?"), "strain": float(eps[-1]),
            "cpu": float(info.get("cpu", "nan")), "wall": float(info.get("wall", "nan"))}


def ensemble(cases, hi=0.10, points=201):
    """(rows per run, {mean, spread} rows, curve statistics) of finished cases."""
    rows = [runStats(c, hi) for c in cases]
    if not rows:
        raise ValueError("no finished runs")
    keys = ("e0", "peakU", "finalU", "peakT", "finalT", "cpu", "wall")
    mean = {k: float(np.mean([r[k] for r in rows])) for k in keys}
    spread = {k: float(np.std([r[k] for r in rows], ddof=1)) if len(rows) > 1 else float("nan") for k in keys}
    counts = {c: sum(r["class"] == c for r in rows) for c in CLASSES}
    mean["class"] = max(counts, key=counts.get) if max(counts.values()) > len(rows)/2 else "mixed"
    spread["class"] = "/".join("%s:%d" % (c, n) for c, n in counts.items() if n)
    mean["name"], spread["name"] = "mean", "spread"
    top = min(hi, min(r["strain"] for r in rows))
    eps = np.linspace(0, top, points)
    cu = np.array([np.interp(eps, *_eu(c, "u")) for c in cases])/1e3
    ct = np.array([np.interp(eps, *_eu(c, "t")) for c in cases])/1e3
    ddof = 1 if len(cases) > 1 else 0
    curves = {"axialStrain": eps, "uMean": cu.mean(0), "uSpread": cu.std(0, ddof=ddof), "uMin": cu.min(0),
              "uMax": cu.max(0), "tMean": ct.mean(0), "tSpread": ct.std(0, ddof=ddof), "tMin": ct.min(0),
              "tMax": ct.max(0)}
    return rows, (mean, spread), curves


def _eu(case, key):
    c = studyLib.curves(case)
    return c["eps"], c[key]


COLUMNS = ("name", "e0", "peakU", "finalU", "peakT", "finalT", "class", "cpu", "wall")


def writeTable(path, rows, stats, curves, title):
    def cell(v):
        return ("%.4g" % v) if isinstance(v, float) else str(v)
    with open(path, "w") as f:
        f.write("# %s\n# u, t [kPa] (MIT t); final = mean over the last 10 %% of the strain range; cpu, wall [s];"
                " spread = sample standard deviation over the runs (class: runs per class)\n" % title)
        f.write("# " + " ".join(COLUMNS) + "\n")
        for r in list(rows) + list(stats):
            f.write(" ".join(cell(r[k]) for k in COLUMNS) + "\n")
    cpath = os.path.splitext(path)[0] + ".curves.dat"
    names = list(curves)
    with open(cpath, "w") as f:
        f.write("# %s: u(eps_a), t(eps_a) over %d runs [kPa]; spread = sample standard deviation\n"
                % (title, len(rows)))
        f.write("# " + " ".join(names) + "\n")
        for i in range(len(curves["axialStrain"])):
            f.write(" ".join("%.6g" % curves[n][i] for n in names) + "\n")
    return path, cpath


def readTable(path):
    """The rows of a table written by writeTable, as dicts (numbers as floats)."""
    out = []
    cols = None
    for line in open(path):
        if line.startswith("# name"):
            cols = line[2:].split()
        elif not line.startswith("#") and line.strip():
            vals = line.split()
            d = {}
            for k, v in zip(cols, vals):
                try:
                    d[k] = float(v)
                except ValueError:
                    d[k] = v
            out.append(d)
    return out


def absoluteIncludes(src, dest):
    """#include "relative path" of the copied dictionaries made absolute (to
    the source case), so that a copy anywhere finds cases/okada2007/common."""
    for sub in ("constant", "system"):
        for name in os.listdir(os.path.join(dest, sub)):
            p = os.path.join(dest, sub, name)
            if not os.path.isfile(p):
                continue
            text = open(p, errors="replace").read()
            new = re.sub(r'(#include(?:Etc)?\s+")([^"/][^"]*)"',
                         lambda m: m.group(1) + os.path.normpath(os.path.join(src, sub, m.group(2))) + '"'
                         if not m.group(0).startswith("#includeEtc") else m.group(0), text)
            if new != text:
                open(p, "w").write(new)


def runSeeds(case, k, work, log=print):
    """Run case on seeds 1..k in work/seed<k>; the finished case directories."""
    runs = []
    for seed in range(1, k + 1):
        dest = os.path.join(work, "seed%d" % seed)

        def make(dest=dest, seed=seed):
            if os.path.exists(dest):
                shutil.rmtree(dest)
            os.makedirs(dest)
            for d in ("constant", "system"):
                shutil.copytree(os.path.join(case, d), os.path.join(dest, d),
                                ignore=shutil.ignore_patterns("polyMesh"))
            zero = os.path.join(case, "0.orig") if os.path.isdir(os.path.join(case, "0.orig")) else \
                os.path.join(case, "0")
            if os.path.isdir(zero):
                shutil.copytree(zero, os.path.join(dest, "0"))
            absoluteIncludes(case, dest)
            studyLib.setSeed(dest, seed)
            return ["blockMesh", "poroDemFoam"]
        runs.append(studyLib.Run("seed%d" % seed, dest, make))
    studyLib.Runner(runs, log).go()
    return [r.case for r in runs if r.done()]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("case")
    r.add_argument("-k", type=int, default=3)
    r.add_argument("-w", "--work")
    r.add_argument("-o", "--output")
    r.add_argument("--to", type=float, default=0.10)
    s = sub.add_parser("stats")
    s.add_argument("cases", nargs="+")
    s.add_argument("-o", "--output", default="ensemble.dat")
    s.add_argument("--to", type=float, default=0.10)
    a = ap.parse_args()
    if a.cmd == "run":
        case = os.path.abspath(a.case)
        work = os.path.abspath(a.work or os.path.join(studyLib.REPO, "build", "studies", "ensemble",
                                                      os.path.basename(case)))
        os.makedirs(work, exist_ok=True)
        cases = runSeeds(case, a.k, work)
        out = a.output or os.path.join(work, "ensemble.dat")
        title = "seedEnsemble of %s, %d seeds" % (a.case, a.k)
    else:
        cases = [c for c in a.cases]
        out = a.output
        title = "seedEnsemble of %d runs" % len(cases)
    if not cases:
        sys.exit("seedEnsemble: no finished runs")
    rows, stats, curves = ensemble(cases, a.to)
    for p in writeTable(out, rows, stats, curves, title):
        print("seedEnsemble: wrote", p)
    print(open(out).read())


if __name__ == "__main__":
    main()
