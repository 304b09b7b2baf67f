#!/usr/bin/python3
"""cyclicLiquefaction: liquefaction resistance curves (issue 21).

    Allrun [-quick | -tiny] [-work DIR] [-clean] [-only run|report]

Runs tutorials/cyclicTriaxial (its generation, isotropic consolidation to
20 kPa, stress-controlled sine of period 0.1 s, stop at r_u 0.95, DA 5 % or
maxCycles) for each specimen, coupling and CSR of the set, one solver at a
time, then writes into <work>/results:
  csrNL.dat       density coupling k csr N_L stop behaviour (N_L: the cycles,
                  fractional, to r_u >= 0.95 or DA 5 %, whichever came first;
                  -1: not liquefied within maxCycles)
  fits.dat        per density and coupling: CSR = a N_L^-b fitted (log-log
                  least squares) on the liquefied runs, and CRR = a 15^-b
  csrNL.png       CSR against N_L, one line per density and coupling
  permeability.dat/.png  (full set) N_L against the hydraulic conductivity
                  (meshDarcy with the top drained, p = 0) at one CSR
Sets:
  -tiny    the loose specimen, constantVolume, CSR 0.2 0.3 (~10 s, CTest)
  -quick   the loose specimen, constantVolume, CSR 0.15 0.2 0.3 (~1 min)
  (full)   loose (packed e 0.85) and medium (packed e 0.80), constantVolume
           and meshDarcy (closed specimen, Kf 2.1e6 Pa), CSR 0.15 0.2 0.25
           0.3 0.4, and the k sweep 1e-5 ... 1 m/s at CSR 0.2 (~10 min)
A run whose summary exists is skipped (resumable); progress lines
"[k/n] name: ..., elapsed, ETA". -work: the run directories (default
build/cyclicLiquefaction/<set> of this checkout); -clean: remove it first.
"""
import math
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
TUTORIAL = os.path.join(ROOT, "tutorials", "cyclicTriaxial")
DARCY = os.path.join(ROOT, "tutorials", "undrainedTriaxial")
DENSITIES = {"loose": 0.85, "medium": 0.80}
MAX_CYCLES = 40


def runsOf(quick, tiny=False):
    runs = []
    if tiny:
        return [("loose", "constantVolume", None, csr) for csr in (0.2, 0.3)]
    if quick:
        for csr in (0.15, 0.2, 0.3):
            runs.append(("loose", "constantVolume", None, csr))
        return runs
    for density in DENSITIES:
        for coupling in ("constantVolume", "meshDarcy"):
            for csr in (0.15, 0.2, 0.25, 0.3, 0.4):
                runs.append((density, coupling, None, csr))
    for k in (1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1.0):
        runs.append(("loose", "meshDarcyDrainedTop", k, 0.2))
    return runs


def name(run):
    density, coupling, k, csr = run
    return "%s_%s%s_csr%g" % (density, coupling, "_k%g" % k if k else "", csr)


def sub(path, pattern, repl):
    s = open(path).read()
    t, n = re.subn(pattern, repl, s, flags=re.M)
    if n == 0:
        sys.exit("cyclicLiquefaction: '%s' not found in %s" % (pattern, path))
    open(path, "w").write(t)


def setUp(case, run):
    density, coupling, k, csr = run
    if os.path.isdir(case):
        shutil.rmtree(case)
    shutil.copytree(TUTORIAL, case, ignore=shutil.ignore_patterns("postProcessing", "log.*", "[1-9]*", "0.[0-9]*"))
    sub(case + "/constant/demProperties", r"packedVoidRatio\s+[0-9.]+;", "packedVoidRatio %g;" % DENSITIES[density])
    L = case + "/constant/loadingProperties"
    sub(L, r"^(\s*)csr\s+[0-9.]+;", r"\g<1>csr %g;" % csr)
    sub(L, r"^(\s*)maxCycles\s+[0-9]+;", r"\g<1>maxCycles %d;" % MAX_CYCLES)
    if coupling.startswith("meshDarcy"):
        for f in ("blockMeshDict", "fvSchemes", "fvSolution"):
            shutil.copy(os.path.join(DARCY, "system", f), case + "/system/")
        for f in ("couplingProperties", "transportProperties"):
            shutil.copy(os.path.join(DARCY, "constant", f), case + "/constant/")
        shutil.copytree(os.path.join(DARCY, "0.orig"), case + "/0")
        if k:
            sub(case + "/constant/transportProperties", r"^permeability\s+\S+;", "permeability %g;" % k)
            sub(case + "/0/p", r"top\s*\{[^}]*\}", "top { type fixedValue; value uniform 0; }")
    subprocess.run(["blockMesh", "-case", case], stdout=open(case + "/log.blockMesh", "w"),
                   stderr=subprocess.STDOUT, check=True)


def summary(case):
    d = {}
    path = case + "/postProcessing/triaxial/summary"
    if not os.path.isfile(path):
        return None
    for line in open(path):
        p = line.split()
        if len(p) == 2 and p[1].endswith(";"):
            d[p[0]] = p[1][:-1]
    return d if "cyclicBehaviour" in d else None


def runAll(work, runs):
    t0, done = time.time(), 0
    todo = [r for r in runs if summary(os.path.join(work, name(r))) is None]
    print("cyclicLiquefaction: %d runs, %d to do, in %s" % (len(runs), len(todo), work))
    for i, run in enumerate(todo, 1):
        case = os.path.join(work, name(run))
        t1 = time.time()
        setUp(case, run)
        with open(case + "/log.poroDemFoam", "w") as log:
            ok = subprocess.run(["poroDemFoam", "-case", case], stdout=log, stderr=subprocess.STDOUT).returncode == 0
        done += 1
        elapsed = time.time() - t0
        eta = elapsed/done*(len(todo) - done)
        s = summary(case) if ok else None
        what = ("N_L %s (%s, %s)" % (nL(s), s["stopCriterion"], s["cyclicBehaviour"])) if s else "FAILED (see log)"
        print("[%d/%d] %s: %s, %.0f s; elapsed %.0f s, ETA %.0f s"
              % (i, len(todo), name(run), what, time.time() - t1, elapsed, eta), flush=True)


def nL(s):
    """Cycles to liquefaction: the first of r_u 0.95 and DA 5 % (-1: neither)."""
    v = [float(s[k]) for k in ("cyclesToPorePressureRatio", "cyclesToDoubleAmplitudeStrain") if float(s[k]) >= 0]
    return min(v) if v else -1.0


def fit(points):
    """CSR = a N^-b by least squares on log CSR = log a - b log N."""
    x = [math.log(n) for n, _ in points]
    y = [math.log(c) for _, c in points]
    mx, my = sum(x)/len(x), sum(y)/len(y)
    sxx = sum((v - mx)**2 for v in x)
    if sxx == 0:
        return None
    slope = sum((u - mx)*(v - my) for u, v in zip(x, y))/sxx
    return math.exp(my - slope*mx), -slope


def report(work, runs):
    out = os.path.join(work, "results")
    os.makedirs(out, exist_ok=True)
    rows = []
    for run in runs:
        s = summary(os.path.join(work, name(run)))
        if s:
            rows.append((run, nL(s), s["stopCriterion"], s["cyclicBehaviour"]))
    with open(out + "/csrNL.dat", "w") as f:
        f.write("# density coupling k csr N_L stop behaviour\n"
                "# N_L: cycles (fractional) to r_u >= 0.95 or DA 5 %%, the first met; -1: not within %d cycles;"
                " period 0.1 s, sigma'3 20 kPa; k [m/s] (meshDarcyDrainedTop only)\n" % MAX_CYCLES)
        for (density, coupling, k, csr), n, stop, beh in rows:
            f.write("%s %s %g %g %.4f %s %s\n" % (density, coupling, k or 0, csr, n, stop, beh))
    groups = {}
    for (density, coupling, k, csr), n, _, _ in rows:
        if not k:
            groups.setdefault((density, coupling), []).append((n, csr))
    fits = {}
    with open(out + "/fits.dat", "w") as f:
        f.write("# density coupling a b CRR15 points: CSR = a N_L^-b on the liquefied runs, CRR15 = a 15^-b\n")
        for key, pts in sorted(groups.items()):
            liq = [(n, c) for n, c in pts if n > 0]
            p = fit(liq) if len(liq) >= 2 else None
            fits[key] = p
            if p:
                f.write("%s %s %.5g %.5g %.5g %d\n" % (key + (p[0], p[1], p[0]*15**-p[1], len(liq))))
            else:
                f.write("%s %s - - - %d\n" % (key + (len(liq),)))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4.5))
        for k, (key, pts) in enumerate(sorted(groups.items())):
            liq = sorted((n, c) for n, c in pts if n > 0)
            if liq:
                ax.plot([n for n, _ in liq], [c for _, c in liq], "o", color="C%d" % k,
                        label="%s, %s" % key)
            none = [c for n, c in pts if n < 0]
            if none:
                ax.plot([MAX_CYCLES]*len(none), none, ">", color="C%d" % k, mfc="none")
            p = fits.get(key)
            if p:
                ns = [1 + i*(MAX_CYCLES - 1)/50 for i in range(51)]
                ax.plot(ns, [p[0]*n**-p[1] for n in ns], "-", color="C%d" % k,
                        label="CSR = %.3g N^-%.3g, CRR15 = %.3g" % (p[0], p[1], p[0]*15**-p[1]))
        ax.set_xscale("log")
        ax.set_xlabel("cycles to liquefaction N_L")
        ax.set_ylabel("CSR = q_cyc / (2 sigma'3,0)")
        ax.axvline(15, color="0.6", lw=0.8)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
        ax.set_title("liquefaction resistance (open: not liquefied in %d cycles)" % MAX_CYCLES, fontsize=9)
        fig.tight_layout()
        fig.savefig(out + "/csrNL.png", dpi=120)
        perm = [(k, n) for (d, c, k, csr), n, _, _ in rows if k]
        if perm:
            with open(out + "/permeability.dat", "w") as f:
                f.write("# k N_L (loose, meshDarcy, top drained p = 0, CSR 0.2; -1: not liquefied)\n")
                for k, n in sorted(perm):
                    f.write("%g %.4f\n" % (k, n))
            fig, ax = plt.subplots(figsize=(6, 4.5))
            ax.semilogx([k for k, _ in sorted(perm)], [n if n > 0 else MAX_CYCLES for _, n in sorted(perm)], "o-")
            ax.set_xlabel("hydraulic conductivity k [m/s]")
            ax.set_ylabel("N_L (%d: not liquefied)" % MAX_CYCLES)
            ax.grid(alpha=0.3, which="both")
            fig.tight_layout()
            fig.savefig(out + "/permeability.png", dpi=120)
    except ImportError:
        print("cyclicLiquefaction: no matplotlib, no PNGs")
    print("cyclicLiquefaction: wrote %s (%d runs)" % (out, len(rows)))
    for line in open(out + "/fits.dat"):
        print("  " + line.rstrip())


def main(argv):
    quick, tiny = "-quick" in argv, "-tiny" in argv
    work = os.path.join(ROOT, "build", "cyclicLiquefaction", "tiny" if tiny else "quick" if quick else "full")
    if "-work" in argv:
        work = os.path.abspath(argv[argv.index("-work") + 1])
    only = argv[argv.index("-only") + 1] if "-only" in argv else None
    if "-clean" in argv and os.path.isdir(work):
        shutil.rmtree(work)
    os.makedirs(work, exist_ok=True)
    runs = runsOf(quick, tiny)
    if only != "report":
        runAll(work, runs)
    if only != "run":
        report(work, runs)


if __name__ == "__main__":
    main(sys.argv[1:])
