"""Section 3 with the measurement spheres (issue 19): tests 4, 8 and 14 of
cases/okada2007 (their set-up: poreForces effectiveStress, couplingInterval
10, rolling limit, test 14 re-consolidated without the restraint) at the
paper's size (475 and 507 balls) and scaled to about 4000 balls
(okadaCase.py), each on K random specimens, one whole run each (generation,
consolidation, shear to the set's strain).

Per test and size: the class frequencies (with how sure a class statement
from that many specimens is: the 95 % interval of the class's frequency,
Clopper-Pearson), the mean and spread (sample std) of e0, peak phi',
steady-state t and final u, the largest inertial number before liquefaction
(quick-static below 1e-3), CPU and wall-clock per run, and from which N the
class no longer depends on the specimen. Used by studies.py (section size).
"""
import math
import os

import numpy as np

import okadaCase
import studyLib


def plan(study):
    """{(test, N): [cases]}; N is the nominal size (None: the paper's)."""
    S = study.S
    out = {}
    for test in S["okadaTests"]:
        for balls, seeds in S["okadaSizes"]:
            for seed in seeds:
                case = os.path.join(study.work, "okada", "test%02d" % test, "N%s-s%d" % (balls or "paper", seed))
                est = (1.0 if not balls else balls/475)*(3 + 250*S["okadaStrain"])
                run = studyLib.Run("okada/test%02d N%s seed %d" % (test, balls or "paper", seed), case,
                                   lambda c=case, t=test, s=seed, b=balls: okadaCase.make(
                                       c, t, s, S["okadaStrain"], b, S.get("okadaTolerance") if b else None),
                                   estimate=est)
                study.add(run, "size")
                out.setdefault((test, balls), []).append(case)
    return out


def binomialInterval(k, n, conf=0.95):
    """Clopper-Pearson interval of a frequency from k of n (bisection)."""
    def tail(p, lo):     # P(X >= k) (lo) or P(X <= k) at p
        r = range(k, n + 1) if lo else range(0, k + 1)
        return sum(math.comb(n, i)*p**i*(1 - p)**(n - i) for i in r)
    a = (1 - conf)/2

    def solve(f, target):
        lo, hi = 0.0, 1.0
        for _ in range(60):
            mid = 0.5*(lo + hi)
            if f(mid) < target:
                lo = mid
            else:
                hi = mid
        return 0.5*(lo + hi)
    low = 0.0 if k == 0 else solve(lambda p: tail(p, True), a)
    high = 1.0 if k == n else 1 - solve(lambda q: tail(1 - q, False), a)
    return low, high


def runStats(case):
    s = studyLib.results.summary(case)
    c = studyLib.curves(case)
    before = studyLib.inertialNumber(case)
    info = studyLib.Run("", case, None).info()
    return dict(N=int(float(s["nParticles"])), e0=float(s["voidRatioInitial"]), cls=s.get("behaviour", "?"),
                phi=float(s["peakFrictionAngle"]), tss=float(s["steadyStateDeviator"])/1e3,
                finalU=float(np.mean(c["u"][c["eps"] >= 0.9*c["eps"][-1]]))/1e3, peakU=float(np.max(c["u"]))/1e3,
                inertial=before, cpu=info["cpu"], wallShear=float(s.get("wallClockShear", "nan")),
                wallConsolidation=float(s.get("wallClockConsolidation", "nan")), wall=info["wall"])


def analyse(study, runs, done):
    rows = []
    for (test, balls), cases in sorted(runs.items(), key=lambda kv: (kv[0][0], kv[0][1] or 0)):
        ok = [runStats(c) for c in cases if done(c)]
        row = dict(test=test, size=balls or "paper", runs=len(ok), planned=len(cases))
        if ok:
            def ms(k):
                x = [r[k] for r in ok]
                return float(np.mean(x)), float(np.std(x, ddof=1)) if len(x) > 1 else float("nan")
            for k in ("e0", "phi", "tss", "finalU", "peakU", "cpu", "wallShear", "wallConsolidation"):
                row[k], row[k + "Spread"] = ms(k)
            row["N"] = int(round(np.mean([r["N"] for r in ok])))
            row["inertial"] = max(r["inertial"] for r in ok)
            counts = {}
            for r in ok:
                counts[r["cls"]] = counts.get(r["cls"], 0) + 1
            top = max(counts, key=counts.get)
            lo, hi = binomialInterval(counts[top], len(ok))
            row.update(classes="/".join("%s:%d" % kv for kv in sorted(counts.items())), majority=top,
                       majorityLow=lo, majorityHigh=hi, oneClass=len(counts) == 1)
        rows.append(row)
    return rows


def classSettles(rows, test):
    """The smallest N from which every specimen of this and every larger size
    shows one and the same class; None if not within the sizes run."""
    sel = sorted([r for r in rows if r["test"] == test and r["runs"]], key=lambda r: r["N"])
    for i, r in enumerate(sel):
        rest = sel[i:]
        if all(x["oneClass"] for x in rest) and len({x["majority"] for x in rest}) == 1 and \
                all(x["runs"] >= 2 for x in rest):
            return r["N"]
    return None


def cpuExponent(rows, test):
    sel = [r for r in rows if r["test"] == test and r["runs"]]
    if len(sel) < 2:
        return float("nan")
    return float(np.polyfit(np.log([r["N"] for r in sel]), np.log([r["cpu"] for r in sel]), 1)[0])


def figure(rows, strain, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker  # noqa: F401
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.4))
    tests = sorted({r["test"] for r in rows})
    for i, test in enumerate(tests):
        sel = sorted([r for r in rows if r["test"] == test and r["runs"]], key=lambda r: r["N"])
        if not sel:
            continue
        N = [r["N"] for r in sel]
        col = "C%d" % i
        axes[0].plot(N, [r["phiSpread"] for r in sel], "o-", color=col, label="test %d: peak φ′ [°]" % test)
        axes[0].plot(N, [r["tssSpread"] for r in sel], "s--", color=col, mfc="none",
                     label="test %d: steady-state t [kPa]" % test)
        axes[0].plot(N, [r["finalUSpread"] for r in sel], "^:", color=col, mfc="none",
                     label="test %d: final u [kPa]" % test)
        axes[1].plot(N, [r["cpu"] for r in sel], "o-", color=col, label="test %d: CPU per run" % test)
        axes[1].plot(N, [r["wallShear"] for r in sel], "s--", color=col, mfc="none",
                     label="test %d: shear wall-clock" % test)
        for r in sel:
            axes[2].bar("%d\nN=%d" % (test, r["N"]), 0, color="w")
            bottom = 0.0
            for cls, cc in (("loose", "C0"), ("medium", "C1"), ("dense", "C2")):
                n = dict(x.split(":") for x in r["classes"].split("/")).get(cls, 0)
                f = int(n)/r["runs"]
                axes[2].bar("%d\nN=%d" % (test, r["N"]), f, bottom=bottom, color=cc,
                            label=cls if (i == 0 and r is sel[0]) else None)
                bottom += f
    axes[0].set_xscale("log")
    axes[0].xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    axes[0].set_xlabel("balls N")
    axes[0].set_ylabel("spread over the specimens (sample std)")
    axes[1].set_xscale("log")
    axes[1].set_yscale("log")
    axes[1].set_xlabel("balls N")
    axes[1].set_ylabel("time per run [s] (generation + consolidation + shear)")
    axes[2].set_ylabel("class frequency over the specimens")
    axes[2].tick_params(axis="x", labelsize=7)
    for ax in axes:
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=6)
    fig.suptitle("specimen size with the measurement spheres, cases/okada2007 tests %s, shear to %g %%"
                 % (", ".join(map(str, tests)), 100*strain), fontsize=9)
    studyLib.saveFigure(fig, path, dpi=120)
    plt.close(fig)


def section(study, runs, done, out, g, mdTable, writeDat):
    S = study.S
    rows = analyse(study, runs, done)
    cols = ["test", "size", "N", "runs", "e0", "e0Spread", "classes", "majority", "majorityLow", "majorityHigh",
            "phi", "phiSpread", "tss", "tssSpread", "peakU", "peakUSpread", "finalU", "finalUSpread", "inertial",
            "cpu", "cpuSpread", "wallShear", "wallConsolidation"]
    writeDat(os.path.join(out, "okadaSize.dat"), cols, rows,
             "specimen size with the measurement spheres (cases/okada2007): per test and size the mean and sample "
             "std over the runs (phi [deg], tss = steady-state t, u [kPa]; cpu, wall [s] per run; majorityLow/High: "
             "95 % interval of the majority class's frequency; inertial: largest before liquefaction)")
    L = ["### With the measurement spheres: cases/okada2007 tests %s\n" % ", ".join(map(str, S["okadaTests"]))]
    if not any(r["runs"] for r in rows):
        return L + ["No run of this part has finished.\n"]
    figure(rows, S["okadaStrain"], os.path.join(out, "okadaSize.png"))
    L.append("![okada size](okadaSize.png)\n")
    L.append("The tests as `cases/okada2007` runs them (measurementSphere, poreForces effectiveStress, "
             "couplingInterval 10, rolling limit 0.15; test 14 re-consolidated without the restraint), one whole "
             "run per specimen (generation, consolidation, shear to %g %%), at the paper's size and scaled to about "
             "%s balls by `okadaCase.py` (deriveCase.py's scaling: kn, ks ∝ d, kr ∝ d³, etaR ∝ d⁴, deltaT ∝ d, "
             "axialRate ∝ 1/d: the same strain in the same steps, the same inertial number%s). `class (95 %%)`: "
             "the majority class and the 95 %% interval of its frequency from that many specimens "
             "(Clopper–Pearson). Table: `okadaSize.dat`.\n"
             % (100*S["okadaStrain"], " and ".join(str(b) for b, _ in S["okadaSizes"] if b),
                "" if not S.get("okadaTolerance") else "; consolidation tolerance %g %% for the scaled sizes"
                % (100*S["okadaTolerance"])))
    L.append(mdTable(["test", "N", "runs", "e0", "classes", "majority", "phi", "tss", "finalU", "inertial", "cpu",
                      "wallShear", "wallConsolidation"],
                     ["test", "N", "specimens", "e0", "classes", "class (95 %)", "peak φ′ [°]", "steady-state t [kPa]",
                      "final u [kPa]", "inertial number (max)", "CPU per run [s]", "shear wall [s]",
                      "consolidation wall [s]"],
                     [r for r in rows if r["runs"]],
                     {"e0": lambda r: "%s ± %s" % (g(r["e0"]), g(r["e0Spread"])),
                      "majority": lambda r: "%s (%.2f–%.2f)" % (r["majority"], r["majorityLow"], r["majorityHigh"]),
                      "phi": lambda r: "%s ± %s" % (g(r["phi"]), g(r["phiSpread"])),
                      "tss": lambda r: "%s ± %s" % (g(r["tss"]), g(r["tssSpread"])),
                      "finalU": lambda r: "%s ± %s" % (g(r["finalU"]), g(r["finalUSpread"])),
                      "inertial": lambda r: "%.2g" % r["inertial"]}))
    L.append("\n**What it says** (computed from the table):\n")
    done_ = [r for r in rows if r["runs"]]
    imax = max(r["inertial"] for r in done_)
    L.append("- Largest inertial number before liquefaction: %.2g (%s 1e-3: %s)." % (
        imax, "below" if imax < 1e-3 else "NOT below", "quasi-static" if imax < 1e-3 else "not quasi-static"))
    for test in S["okadaTests"]:
        n = classSettles(rows, test)
        sel = sorted([r for r in done_ if r["test"] == test], key=lambda r: r["N"])
        if not sel:
            continue
        L.append("- Test %d: classes %s; %s; CPU per run ∝ N^%s." % (
            test, ", ".join("%s at N = %d" % (r["classes"], r["N"]) for r in sel),
            ("the class no longer depends on the specimen from N = %d (every specimen of that size and above "
             "shows %s)" % (n, sel[-1]["majority"])) if n else "the class still depends on the specimen at the "
            "largest N run (or too few specimens to say)", g(cpuExponent(rows, test), "%.2f")))
    dens = ["test %d: %s" % (test, ", ".join("%s at N = %d" % (g(r["e0"]), r["N"]) for r in
                                          sorted([x for x in done_ if x["test"] == test], key=lambda x: x["N"])))
            for test in S["okadaTests"] if len([x for x in done_ if x["test"] == test]) > 1]
    if dens:
        L.append("- e0 after consolidation (mean): %s. Where it falls with N the scaled specimens consolidate "
                 "denser (as the tutorial's, benchmarks/coupledStep/README.md), so a change of class or strength "
                 "with N mixes the size with the density." % "; ".join(dens))
    L.append("- How sure: all K specimens in one class bound its frequency below by 0.025^(1/K) at 95 %% "
             "(K = 3: %.2f, K = 5: %.2f); a class statement from 3 or 5 specimens says the class is the usual "
             "one, not that it always is." % (binomialInterval(3, 3)[0], binomialInterval(5, 5)[0]))
    if S["okadaStrain"] < 0.1:
        L.append("- At %g %% strain no class is reached: the classes here are the summary's guess of a short run; "
                 "the full set shears to 10 %%." % (100*S["okadaStrain"]))
    L.append("")
    return L
