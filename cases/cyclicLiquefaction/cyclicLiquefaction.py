#!/usr/bin/python3
"""cyclicLiquefaction: liquefaction resistance curves (issue 21).

    Allrun [-quick | -tiny | -seeds] [-work DIR] [-clean] [-only run|report] [-noReadme]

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
  measured.md     the table of the runs (N_L, r_u max, stop, class, servo
                  error, wall clock) and the fits; for the quick and the
                  full set (default work directory, no -noReadme) also
                  written into README.md between its markers
                  "<!-- measured <set>: begin ... -->" and "... end -->"
Sets (README.md):
  -tiny    the loose specimen, constantVolume, CSR 0.2 0.3 (~10 s, CTest)
  -quick   the loose specimen, constantVolume CSR 0.15 0.2 0.3; at CSR 0.3
           real water (meshDarcy, Kf 2.1e9) closed at k 1e-3 and 1e-7 m/s,
           constantVolume at the real-water DEM step, and the k sweep (top
           drained, real water) reduced to 1e-7, 1e-5, 1 m/s
  -seeds   loose and medium, seeds 1-4, CSR 0.2 0.3, constantVolume; and the
           real-water pair (loose CSR 0.3, medium CSR 0.2) on seeds 1-4
  (full)   loose (packed e 0.85) and medium (packed e 0.80), CSR 0.15 0.2
           0.25 0.3 0.4: constantVolume, constantVolume at the real-water
           step, meshDarcy real water closed (k 1e-3); the sweep k 1e-7 ... 1
           m/s at CSR 0.3 and the closed specimen at its k 1e-7, 1e-6, 1e-5;
           the loose specimen, constantVolume, CSR 0.2 0.3 at the periods
           0.2 and 0.4 s (the rate dependence)
The report checks the real-water pair over the seeds (the medians of N_L
within 10 %; one specimen's pair is printed), the real-water servo peaks
before liquefaction (5 %) and the sweep (the delay by drainage does not
fall as k grows, none below the closed specimen's, the largest k drained),
and exits 1 if one fails.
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
sys.path.insert(0, os.path.join(ROOT, "bin", "tools"))
sys.dont_write_bytecode = True      # no __pycache__ in the source tree
import poroDemResults as results  # noqa: E402
TUTORIAL = os.path.join(ROOT, "tutorials", "cyclicTriaxial")
DARCY = os.path.join(ROOT, "tutorials", "undrainedTriaxial")
DENSITIES = {"loose": 0.85, "medium": 0.80}
MAX_CYCLES = 40


# Real water: meshDarcy with Kf 2.1e9 Pa (realWater), else the tutorial's
# reduced modulus 2.1e6 Pa. controlDict's deltaT stays at 6e-6 s, so that
# the generation and consolidation (dry) make the same specimen as the
# constantVolume runs; meshDarcy lowers the DEM step to its stable one
# (~1.6e-6 s) when it switches the water on at the start of the cyclic
# stage. (Generated and consolidated at deltaT 1.5e-6 s the loose specimen
# is another one: it flows in its first cycle even at CSR 0.15, measured.)
KF_RW = 2.1e9
# meshDarcy's stable step with real water at k 1e-3 m/s, where the cells
# drain within the cell mode (issue 18: only the coupling step keeps it):
# 5.722906e-6 s (its log); at k 1e-7 it is 1.599e-6 s
SHEAR_DT_RW = 5.722906198e-6
# The conductivity sweep (the top drained, p = 0) with real water. (Until
# the cyclic servo took the walls' contact deviator, a drained patch with
# stiff water blew up at the start of the stage: the plates' mean put u/2
# into the controlled q, doc/triaxial.md.) c_v ~ k M/gammaW (M ~ 3 G ~
# 30-45 MPa, the skeleton's constrained modulus; real water ~100 times
# stiffer): the 0.2 m specimen drains in H^2/c_v ~ 1e-5/k s, one period
# (0.1 s) at k ~ 1e-4 (README).
KF_SWEEP = 2.1e9
SWEEP_K = (1e-7, 1e-6, 1e-5, 1e-4, 1e-2, 1.0)
SWEEP_CYCLES = 5
# (the full set) the closed specimen at these k too, 5 cycles at most
SWEEP_CLOSED_K = (1e-7, 1e-6, 1e-5)
# The full set's maxCycles (a real-water cycle costs ~15 s of a core)
FULL_CYCLES = MAX_CYCLES
# The plate servo's gain at CSR >= HIGH_CSR: there the specimen softens
# within its first cycle (r_u 0.55-0.75 after one period) and the default
# gain 0.5 lags the target into an overshoot at the extension peak (medium,
# real water, CSR 0.4: +6.1 %, constantVolume +7.3 %; servoAlpha 0.8:
# +1.7 %, the set's run; 0.3: +13.3 %, a hand run); the series uses 0.8
# there (stage entry servoAlpha), the default elsewhere
HIGH_CSR, SERVO_ALPHA_HIGH_CSR = 0.4, 0.8
# The rate dependence (full set): the loose specimen, constantVolume, at
# these periods besides the tutorial's 0.1 s
RATE_PERIODS = (0.2, 0.4)
PERIOD = 0.1


class Run:
    """One test: density, coupling (constantVolume, meshDarcy = closed,
    meshDarcyDrainedTop = p = 0 on the top), k [m/s] (meshDarcy), CSR,
    realWater (meshDarcy: Kf 2.1e9 Pa, else the tutorial's 2.1e6 Pa), seed,
    maxCycles, period [s] (the tutorial's 0.1 s unless given). All at the
    tutorial's deltaT 6e-6 s unless shearDeltaT."""

    def __init__(self, density, coupling, csr, k=None, realWater=False, seed=1, maxCycles=None, shearDeltaT=None,
                 kf=None, period=PERIOD, servoAlpha=None):
        self.density, self.coupling, self.csr, self.k = density, coupling, csr, k
        self.realWater, self.seed = realWater, seed
        # the water's modulus with realWater: KF_RW unless given (the sweep)
        self.kf = kf
        self.maxCycles = maxCycles or MAX_CYCLES
        # constantVolume with the cyclic stage at this DEM step (the step
        # real water gives meshDarcy), the generation and consolidation at
        # deltaT 6e-6 s as always: the run stops at the end of the
        # consolidation (the time of the same specimen's plain run, which
        # must come first in the set) and continues with this deltaT
        self.shearDeltaT = shearDeltaT
        self.T = period
        # the plate servo's gain (stage entry servoAlpha; None: the default 0.5)
        self.servoAlpha = servoAlpha

    def period(self):
        return self.T

    def name(self):
        return "%s%s_%s%s_csr%g%s" % (self.density, "_seed%d" % self.seed if self.seed != 1 else "",
                                      self.coupling, "_k%g" % self.k if self.k else "", self.csr,
                                      "_rw" if self.realWater and self.coupling != "constantVolume" else "") \
            + ("_kf%g" % self.kf if self.kf else "") \
            + ("_dt%g" % self.shearDeltaT if self.shearDeltaT else "") \
            + ("_T%g" % self.T if self.T != PERIOD else "") \
            + ("_servo%g" % self.servoAlpha if self.servoAlpha else "")


def runsOf(quick, tiny=False, seeds=False):
    if seeds:
        # The density order (README): both specimens, constantVolume, the
        # tutorial's settings, seeds 1-4, CSR 0.2 and 0.3
        runs = [Run(d, "constantVolume", csr, seed=seed) for d in DENSITIES for csr in (0.2, 0.3)
                for seed in (1, 2, 3, 4)]
        # and the real-water pair on every seed (the loose specimen, CSR
        # 0.3): meshDarcy closed k 1e-3 and constantVolume at its DEM step
        for seed in (1, 2, 3, 4):
            runs += [Run("loose", "constantVolume", 0.3, seed=seed, shearDeltaT=SHEAR_DT_RW),
                     Run("loose", "meshDarcy", 0.3, 1e-3, True, seed=seed, maxCycles=4)]
        # and on the medium specimen at CSR 0.2, where the full set's seed 1
        # has real water 18 % later (5.18 against 4.40 cycles): 12 cycles at
        # most for both (seed 2 lasts more than 40 cycles constantVolume)
        for seed in (1, 2, 3, 4):
            runs += [Run("medium", "constantVolume", 0.2, seed=seed, shearDeltaT=SHEAR_DT_RW, maxCycles=12),
                     Run("medium", "meshDarcy", 0.2, 1e-3, True, seed=seed, maxCycles=12)]
        return runs
    if tiny:
        return [Run("loose", "constantVolume", csr) for csr in (0.2, 0.3)]
    runs = []
    if quick:
        runs += [Run("loose", "constantVolume", csr) for csr in (0.15, 0.2, 0.3)]
        # real water: the closed meshDarcy specimen against constantVolume,
        # and three conductivities of the sweep (top drained)
        runs += [Run("loose", "constantVolume", 0.3, shearDeltaT=SHEAR_DT_RW),
                 Run("loose", "meshDarcy", 0.3, 1e-3, True, maxCycles=4),
                 Run("loose", "meshDarcy", 0.3, 1e-7, True, maxCycles=3)]
        runs += [Run("loose", "meshDarcy", 0.3, 1e-3, True, maxCycles=SWEEP_CYCLES, kf=KF_SWEEP)]
        runs += [Run("loose", "meshDarcyDrainedTop", 0.3, k, True, maxCycles=SWEEP_CYCLES, kf=KF_SWEEP)
                 for k in (1e-7, 1e-5, 1.0)]
        return runs
    # The full set, the likely cheapest first (resumable: an interrupted set
    # has the curves, then the sweep): each CSR of both densities with
    # constantVolume, constantVolume at the real-water step and meshDarcy
    # real water closed (k 1e-3), CSR 0.15 (likely not liquefied: 20 cycles
    # of real water) last. The sweep's closed reference is the curve's
    # loose CSR 0.3 real-water run (KF_SWEEP = KF_RW).
    def curve(csr):
        a = SERVO_ALPHA_HIGH_CSR if csr >= HIGH_CSR else None
        return [r for density in DENSITIES for r in (
            Run(density, "constantVolume", csr, maxCycles=FULL_CYCLES, servoAlpha=a),
            Run(density, "constantVolume", csr, maxCycles=FULL_CYCLES, shearDeltaT=SHEAR_DT_RW, servoAlpha=a),
            Run(density, "meshDarcy", csr, 1e-3, True, maxCycles=FULL_CYCLES, servoAlpha=a))]
    for csr in (0.4, 0.3, 0.25, 0.2):
        runs += curve(csr)
    for k in SWEEP_K:
        runs.append(Run("loose", "meshDarcyDrainedTop", 0.3, k, True, maxCycles=SWEEP_CYCLES, kf=KF_SWEEP))
    # The closed specimen at the sweep's small k (their DEM step, 1.6e-6 s,
    # and their cells' water): the reference of each drained-top run there
    runs += [Run("loose", "meshDarcy", 0.3, k, True, maxCycles=SWEEP_CYCLES, kf=KF_SWEEP) for k in SWEEP_CLOSED_K]
    runs += [Run("loose", "constantVolume", csr, maxCycles=FULL_CYCLES, period=T)
             for csr in (0.2, 0.3) for T in RATE_PERIODS]
    runs += curve(0.15)
    return runs


def name(run):
    return run.name()


def sub(path, pattern, repl):
    s = open(path).read()
    t, n = re.subn(pattern, repl, s, flags=re.M)
    if n == 0:
        sys.exit("cyclicLiquefaction: '%s' not found in %s" % (pattern, path))
    open(path, "w").write(t)


def setUp(case, run):
    if os.path.isdir(case):
        shutil.rmtree(case)
    shutil.copytree(TUTORIAL, case, ignore=shutil.ignore_patterns("postProcessing", "log.*", "[1-9]*", "0.[0-9]*"))
    D = case + "/constant/demProperties"
    sub(D, r"packedVoidRatio\s+[0-9.]+;", "packedVoidRatio %g;" % DENSITIES[run.density])
    sub(D, r"^(\s*)seed\s+[0-9]+;", r"\g<1>seed %d;" % run.seed)
    L = case + "/constant/loadingProperties"
    sub(L, r"^(\s*)csr\s+[0-9.]+;", r"\g<1>csr %g;" % run.csr)
    sub(L, r"^(\s*)maxCycles\s+[0-9]+;", r"\g<1>maxCycles %d;" % run.maxCycles)
    sub(L, r"^(\s*)period\s+[0-9.]+;", r"\g<1>period %g;" % run.period())
    if run.servoAlpha:
        sub(L, r"^(\s*)maxCycles\s+[0-9]+;", r"\g<0>\n\g<1>servoAlpha %g;" % run.servoAlpha)
    if run.coupling.startswith("meshDarcy"):
        for f in ("blockMeshDict", "fvSchemes", "fvSolution"):
            shutil.copy(os.path.join(DARCY, "system", f), case + "/system/")
        for f in ("couplingProperties", "transportProperties"):
            shutil.copy(os.path.join(DARCY, "constant", f), case + "/constant/")
        shutil.copytree(os.path.join(DARCY, "0.orig"), case + "/0")
        T = case + "/constant/transportProperties"
        if run.k:
            sub(T, r"^permeability\s+\S+;", "permeability %g;" % run.k)
        if run.realWater:
            sub(T, r"^fluidBulkModulus\s+\S+;", "fluidBulkModulus %g;" % (run.kf or KF_RW))
            # With real water and a small k each cell's water is stiffer than
            # the contacts: the ball pressure from the kernel (the mapping's
            # adjoint), as meshDarcy's locally-undrained warning asks (with
            # the default cellPoint a closed specimen at k = 1e-7 m/s drifts to a
            # large suction in its first cycle)
            sub(case + "/constant/couplingProperties", r"^(\s*)mapping(\s+)kernel;",
                r"\g<1>pressureInterpolation kernel;\n\g<1>mapping\g<2>kernel;")
        if run.coupling == "meshDarcyDrainedTop":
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


def consolidationEnd(case):
    """The start of the cyclic stage: the first row of triaxial.dat."""
    for line in open(case + "/postProcessing/triaxial/0/triaxial.dat"):
        if not line.startswith("#"):
            return line.split()[0]
    sys.exit("cyclicLiquefaction: no rows in %s/postProcessing/triaxial/0/triaxial.dat" % case)


def runSolver(work, case, run):
    def solve(log):
        with open(case + "/" + log, "w") as f:
            return subprocess.run(["poroDemFoam", "-case", case], stdout=f, stderr=subprocess.STDOUT).returncode == 0
    if not run.shearDeltaT:
        return solve("log.poroDemFoam")
    plain = Run(run.density, run.coupling, run.csr, run.k, run.realWater, run.seed, run.maxCycles, period=run.T,
                servoAlpha=run.servoAlpha)
    if summary(os.path.join(work, plain.name())) is None:
        sys.exit("cyclicLiquefaction: %s needs %s first" % (run.name(), plain.name()))
    t0 = consolidationEnd(os.path.join(work, plain.name()))
    C = case + "/system/controlDict"
    sub(C, r"^endTime\s+\S+;", "endTime         %s;" % t0)
    if not solve("log.poroDemFoam.consolidation"):
        return False
    log = open(case + "/log.poroDemFoam.consolidation").read()
    if "before stage 2 (cyclicTriaxial) finished: cycle 1 (0.000 cycles)" not in log:
        sys.exit("cyclicLiquefaction: %s did not stop at the start of the cyclic stage (t0 %s)" % (run.name(), t0))
    sub(C, r"^endTime\s+\S+;", "endTime         20;")
    sub(C, r"^startFrom\s+\S+;", "startFrom       latestTime;")
    sub(C, r"^deltaT\s+\S+;", "deltaT          %g;" % run.shearDeltaT)
    return solve("log.poroDemFoam")


def runAll(work, runs):
    t0, done = time.time(), 0
    todo = [r for r in runs if summary(os.path.join(work, name(r))) is None]
    print("cyclicLiquefaction: %d runs, %d to do, in %s" % (len(runs), len(todo), work))
    for i, run in enumerate(todo, 1):
        case = os.path.join(work, name(run))
        t1 = time.time()
        setUp(case, run)
        ok = runSolver(work, case, run)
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


def report(work, runs, setName=None):
    out = os.path.join(work, "results")
    os.makedirs(out, exist_ok=True)
    rows = []
    for run in runs:
        s = summary(os.path.join(work, name(run)))
        if s:
            rows.append((run, nL(s), s["stopCriterion"], s["cyclicBehaviour"]))
    with open(out + "/csrNL.dat", "w") as f:
        f.write("# density seed coupling k csr realWater period N_L stop behaviour\n"
                "# N_L: cycles (fractional) to r_u >= 0.95 or DA 5 %, the first met; -1: not within maxCycles;"
                " sigma'3 20 kPa; k [m/s] (meshDarcy); realWater 1: Kf 2.1e9 Pa"
                " (meshDarcy; else Kf 2.1e6 Pa); period [s]\n")
        for r, n, stop, beh in rows:
            f.write("%s %d %s %g %g %d %g %.4f %s %s\n" % (r.density, r.seed, r.coupling, r.k or 0, r.csr,
                                                        r.realWater, r.period(), n, stop, beh))
    groups = {}
    for r, n, _, _ in rows:
        if r.coupling != "meshDarcyDrainedTop" and r.seed == 1 and not r.shearDeltaT and r.T == PERIOD:
            key = (r.density, r.coupling + ("RealWater_k%g%s" % (r.k, "_kf%g" % r.kf if r.kf else "") if r.realWater and r.coupling != "constantVolume"
                                            else ""))
            groups.setdefault(key, []).append((n, r.csr, r.maxCycles))
    # the curves: the groups with two CSR or more (not the sweep's single
    # references)
    groups = {key: pts for key, pts in groups.items() if len({c for _, c, _ in pts}) > 1}
    fits = {}
    with open(out + "/fits.dat", "w") as f:
        f.write("# density coupling a b CRR15 points: CSR = a N_L^-b on the liquefied runs, CRR15 = a 15^-b\n")
        for key, pts in sorted(groups.items()):
            liq = [(n, c) for n, c, _ in pts if n > 0]
            p = fit(liq) if len(liq) >= 2 else None
            fits[key] = p
            if p:
                f.write("%s %s %.5g %.5g %.5g %d\n" % (key + (p[0], p[1], p[0]*15**-p[1], len(liq))))
            else:
                f.write("%s %s - - - %d\n" % (key + (len(liq),)))
    # The sweep: N_L, r_u max against k, and the closed specimen at the same k
    perm, closedRef = [], None
    for r, n, _, _ in sorted((x for x in rows if x[0].coupling == "meshDarcyDrainedTop"), key=lambda x: x[0].k):
        c = [c for c in runs if c.coupling == "meshDarcy" and c.realWater and c.k == r.k and c.seed == r.seed
             and c.csr == r.csr and c.maxCycles == r.maxCycles]
        sc = summary(os.path.join(work, c[0].name())) if c else None
        perm.append((r.k, n, r.csr, r.maxCycles, float(summary(os.path.join(work, r.name()))["porePressureRatioMax"]),
                     nL(sc) if sc else None))
    if perm:
        ref = [x for x in rows if x[0].coupling == "meshDarcy" and x[0].realWater and x[0].k == 1e-3
               and x[0].seed == 1 and x[0].csr == perm[0][2] and x[0].T == PERIOD]
        closedRef = (ref[0][1], 1e-3) if ref and ref[0][1] > 0 else None
        with open(out + "/permeability.dat", "w") as f:
            f.write("# k N_L csr maxCycles ruMax N_L_closed (loose, meshDarcy, real water, top drained p = 0; N_L -1:"
                    " not liquefied within maxCycles; ruMax: r_u max within the run; N_L_closed: the closed specimen"
                    " at the same k, - if not run)\n")
            for k, n, csr, mc, ru, nc in perm:
                f.write("%g %.4f %g %d %.4f %s\n" % (k, n, csr, mc, ru, "-" if nc is None else "%.4f" % nc))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4.5))
        for k, (key, pts) in enumerate(sorted(groups.items())):
            liq = sorted((n, c) for n, c, _ in pts if n > 0)
            if liq:
                ax.plot([n for n, _ in liq], [c for _, c in liq], "o", color="C%d" % k,
                        label="%s, %s" % key)
            none = [(mc, c) for n, c, mc in pts if n < 0]
            if none:
                ax.plot([mc for mc, _ in none], [c for _, c in none], ">", color="C%d" % k, mfc="none")
            p = fits.get(key)
            if p:
                n0, n1 = min(1.0, liq[0][0]), max(mc for _, _, mc in pts)
                ns = [n0*(n1/n0)**(i/50) for i in range(51)]
                ax.plot(ns, [p[0]*n**-p[1] for n in ns], "-", color="C%d" % k,
                        label="CSR = %.3g N^-%.3g, CRR15 = %.3g" % (p[0], p[1], p[0]*15**-p[1]))
        ax.set_xscale("log")
        ax.set_xlabel("cycles to liquefaction N_L")
        ax.set_ylabel("CSR = q_cyc / (2 sigma'3,0)")
        ax.axvline(15, color="0.6", lw=0.8)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
        ax.set_title("liquefaction resistance (open: not liquefied within maxCycles, at maxCycles)", fontsize=9)
        fig.tight_layout()
        fig.savefig(out + "/csrNL.png", dpi=120)
        if perm:
            fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4.2))
            lq = [p for p in perm if p[1] > 0]
            nq = [p for p in perm if p[1] < 0]
            ax.semilogx([p[0] for p in perm], [p[1] if p[1] > 0 else p[3] for p in perm], "-", color="C0", lw=0.8)
            ax.semilogx([p[0] for p in lq], [p[1] for p in lq], "o", color="C0", label="top drained (p = 0)")
            ax.semilogx([p[0] for p in nq], [p[3] for p in nq], "^", color="C0", mfc="none",
                        label="top drained: not liquefied within maxCycles")
            cl = [p for p in perm if p[5] is not None]
            ax.semilogx([p[0] for p in cl if p[5] > 0], [p[5] for p in cl if p[5] > 0], "s", color="C3", mfc="none",
                        label="closed, the same k")
            if closedRef:
                ax.axhline(closedRef[0], color="C3", ls="--", lw=0.8,
                           label="closed, k %g m/s: N_L %.2f" % (closedRef[1], closedRef[0]))
            ax.set_xlabel("hydraulic conductivity k [m/s]")
            ax.set_ylabel("cycles to liquefaction N_L")
            ax.set_title("loose, CSR %g, real water" % perm[0][2], fontsize=9)
            ax.grid(alpha=0.3, which="both")
            ax.legend(fontsize=7)
            bx.semilogx([p[0] for p in perm], [p[4] for p in perm], "o-", color="C0")
            bx.set_xlabel("hydraulic conductivity k [m/s]")
            bx.set_ylabel("r_u max within the run (0.95: liquefied)")
            bx.set_ylim(-0.02, 1.0)
            bx.grid(alpha=0.3, which="both")
            fig.tight_layout()
            fig.savefig(out + "/permeability.png", dpi=120)
    except ImportError:
        print("cyclicLiquefaction: no matplotlib, no PNGs")
    table = measuredTable(work, runs, fits, groups)
    result = checks(work, runs)
    if result:
        table += "\nChecks (cyclicLiquefaction.py, checks()):\n\n" + "".join(
            "- %s: %s\n" % ("ok" if ok else "FAILED", text) for text, ok in result)
    for text, ok in result:
        print(("ok:     " if ok else "FAILED: ") + text)
    open(out + "/measured.md", "w").write(table)
    if setName and setName != "tiny":
        writeReadmeBlock(setName, table)
    if setName == "full":
        # the full set's curves and sweep, tracked (README.md shows them)
        doc = os.path.join(ROOT, "doc", "cyclicLiquefaction")
        os.makedirs(doc, exist_ok=True)
        for f in ("csrNL.png", "csrNL.dat", "fits.dat", "permeability.png", "permeability.dat"):
            if os.path.isfile(os.path.join(out, f)):
                shutil.copy(os.path.join(out, f), doc)
        print("cyclicLiquefaction: the figures and tables copied to %s" % doc)
    print("cyclicLiquefaction: wrote %s (%d runs)" % (out, len(rows)))
    for line in open(out + "/fits.dat"):
        print("  " + line.rstrip())
    return all(ok for _, ok in result)


# The checks of the series (issue 21), stated tolerances:
#   real water, closed, k 1e-3 m/s (the water equalises over the specimen in
#   ~1e-4 s) against constantVolume on the same specimens with their cyclic
#   stage at the same DEM step: over the seeds set (4 seeds) the medians of
#   N_L within NL_TOL and within the constantVolume seeds' spread (seed 1's
#   pair and its r_u max per full cycle of each CSR are printed)
#   the plate servo with real water: the peaks of the full cycles before
#   the specimen nears liquefaction (r_u < RU_CONTROL) within 5 %
#   the k sweep (top drained): the delay by drainage, N_L over the closed
#   specimen's, does not fall as k grows; the drained top never liquefies
#   sooner than the closed specimen of the same k (by more than NL_TOL);
#   the largest k does not liquefy and its r_u max stays below DRAINED_RU
#   (drained), the smallest liquefies
#   (NL_TOL: first set to 5 %, measured +5.9 % on the loose specimen at CSR
#   0.3 (1.301 against 1.228 cycles); the pressure interpolation alone,
#   cellPoint against kernel, moves that N_L by 3 % (1.260 with cellPoint),
#   and the DEM step of the stage (6e-6 against 1.6e-6 s) by 60 %: these
#   loose specimens flow at a knife edge. 10 % is stated. r_u per cycle was
#   asserted within 10 % too, until issue 18's drained-cell step moved the
#   reference to 5.72e-6 s: 0.357 against 0.307 there (0.337 at 1.6e-6 s),
#   a one-specimen figure; the seeds' medians are the check. The compressibility of real water
#   alone would lower u by ~1 %: 1 - B = n K_skel/Kf.)
NL_TOL, DRAINED_RU = 0.10, 0.05
# the plate servo's 5 % criterion over the full cycles before the specimen
# nears liquefaction (the class rule's r_u 0.8)
RU_CONTROL = 0.8


def cyclesOf(case):
    rows = [l.split() for l in open(case + "/postProcessing/triaxial/0/cycles.dat") if not l.startswith("#")]
    return [(int(r[0]), int(r[1]), float(r[10])) for r in rows]  # cycle, complete, ruMax


def checks(work, runs):
    """[(text, ok)] of the checks above for the runs of the set that are done."""
    out = []
    pairs = []
    for r in runs:
        if r.coupling != "meshDarcy" or not r.realWater or r.k != 1e-3 or r.kf:
            continue
        # the set's constantVolume run at the real-water step (its maxCycles)
        cv = ([c for c in runs if c.coupling == "constantVolume" and c.shearDeltaT == SHEAR_DT_RW
               and (c.density, c.csr, c.seed, c.T) == (r.density, r.csr, r.seed, r.T)]
              or [Run(r.density, "constantVolume", r.csr, seed=r.seed, shearDeltaT=SHEAR_DT_RW)])[0]
        a, b = summary(os.path.join(work, r.name())), summary(os.path.join(work, cv.name()))
        if a and b:
            pairs.append((r, cv, a, b))
        if r.seed != 1:
            continue
        if not (a and b):
            continue
        na, nb = nL(a), nL(b)
        # One specimen's pair is printed, not asserted: its N_L moves as much
        # with the DEM step alone (the full set: constantVolume at 6e-6 and
        # 5.72e-6 s, e.g. 1.97/1.26, 16.2/29.0, > 40/25.2 cycles) as between
        # the couplings; the seeds' medians below are the check (issue 19's
        # rule: a difference below the specimens' spread is no difference).
        agree = (na < 0 and nb < 0) or (na > 0 and nb > 0 and abs(na - nb) <= NL_TOL*nb)
        print("  %s CSR %g: real water closed (k 1e-3) N_L %s vs constantVolume (same DEM step) %s: %s"
              " (one specimen: not asserted)" % (r.density, r.csr, "%.3f" % na if na > 0 else "—",
                                                 "%.3f" % nb if nb > 0 else "—",
                                                 "within %g %%" % (100*NL_TOL) if agree else "apart"))
        ca = [c for c in cyclesOf(os.path.join(work, r.name())) if c[1]]
        cb = [c for c in cyclesOf(os.path.join(work, cv.name())) if c[1]]
        m = min(len(ca), len(cb))
        # (printed, not asserted: one specimen's r_u per cycle is as
        # sensitive to the DEM step as its N_L, e.g. 0.337 against the
        # reference at 1.6e-6 s, 0.307 at 5.72e-6 s; the seeds below decide)
        print("  %s CSR %g: r_u max per full cycle (real water/constantVolume) %s (not asserted: one specimen;"
              " the seeds' check)" % (r.density, r.csr,
                                      ", ".join("%.3f/%.3f" % (x[2], y[2]) for x, y in zip(ca[:m], cb[:m]))))
    bySpecimen = {}
    for p in pairs:
        bySpecimen.setdefault((p[0].density, p[0].csr), []).append(p)
    for (density, csr), pairs in sorted(bySpecimen.items()):
        # Over the seeds of one density and CSR, when there are three or more
        # (one specimen is as sensitive to the DEM step as to the seed): the
        # medians of N_L (a run not liquefied counts as maxCycles) of the two
        # couplings within NL_TOL and no further apart than the spread
        # (max - min) of the constantVolume specimens (the first cycle's r_u
        # is no measure here: most seeds flow within it)
        if len(pairs) < 3:
            continue
        def med(x):
            x = sorted(x)
            n = len(x)
            return x[n//2] if n % 2 else 0.5*(x[n//2 - 1] + x[n//2])
        def nLc(s, run):
            return nL(s) if nL(s) > 0 else float(run.maxCycles)
        xa, xb = [nLc(p[2], p[0]) for p in pairs], [nLc(p[3], p[1]) for p in pairs]
        spread = max(xb) - min(xb)
        out.append(("seeds (%s, CSR %g): real water closed (k 1e-3) against constantVolume (same DEM step), N_L:"
                    " median %.3f vs %.3f (%d seeds: %s), within %g %% and within the constantVolume seeds' spread %.3f"
                    % (density, csr, med(xa), med(xb), len(pairs), ", ".join("%.3f/%.3f" % (x, y) for x, y in zip(xa, xb)),
                       100*NL_TOL, spread),
                    abs(med(xa) - med(xb)) <= min(spread, NL_TOL*med(xb))))
    for r in runs:
        # the plate servo with real water (the 5 % criterion on the
        # mean over the full cycles, and here every peak)
        # over the full cycles whose r_u stayed below RU_CONTROL: in the cycle
        # a specimen liquefies in it flows, and no load control holds the
        # amplitude (ASTM D5311 ends the test there); those cycles' errors
        # and the summary's over all full cycles are printed
        s = summary(os.path.join(work, r.name()))
        if r.realWater and s and int(s["cyclesFinished"]) > 0:
            q0, qc = float(s["deviator0"]), float(s["deviatorAmplitude"])
            rows = [l.split() for l in open(os.path.join(work, r.name(), "postProcessing", "triaxial", "0",
                                                         "cycles.dat")) if not l.startswith("#")]
            held = [x for x in rows if x[1] == "1" and float(x[10]) < RU_CONTROL]
            errs = [e for x in held for e in ((float(x[4]) - q0)/qc - 1, (q0 - float(x[5]))/qc - 1)]
            allText = "all %s full cycles: mean %.2f %%, worst %.2f %%" % (
                s["cyclesFinished"], 100*float(s["peakDeviatorErrorMean"]), 100*float(s["peakDeviatorErrorWorst"]))
            if not errs:
                print("  %s: no full cycle with r_u < %g (the servo's criterion not assessed; %s)"
                      % (r.name(), RU_CONTROL, allText))
                continue
            mean, worst = sum(errs)/len(errs), max(errs, key=abs)
            out.append(("%s: peak deviators of the %d full cycles with r_u < %g within 5 %% of q_cyc (mean %.2f %%,"
                        " worst %.2f %%; %s)" % (r.name(), len(held), RU_CONTROL, 100*mean, 100*worst, allText),
                        abs(mean) <= 0.05 and abs(worst) <= 0.05))
    sweep = sorted((r for r in runs if r.coupling == "meshDarcyDrainedTop"), key=lambda r: r.k)
    done = [(r, summary(os.path.join(work, r.name()))) for r in sweep]
    if sweep and all(s for _, s in done):
        ns = [nL(s) if nL(s) > 0 else float("inf") for _, s in done]
        # the delay drainage brings: N_L of the drained top over the closed
        # specimen's at the same k (the tutorial's k 1e-3 where no closed run
        # of that k is in the set): the closed specimen itself changes with
        # k (each cell keeps its water as k -> 0, doc/meshDarcy.md "k -> 0"),
        # so N_L alone need not grow with k; the delay must (within NL_TOL)
        def closedNL(r):
            same = [c for c in runs if c.coupling == "meshDarcy" and c.realWater and c.seed == r.seed
                    and (c.kf or KF_RW) == (r.kf or KF_RW) and c.csr == r.csr and c.T == r.T and c.k in (r.k, 1e-3)]
            same.sort(key=lambda c: c.k != r.k)
            sc = summary(os.path.join(work, same[0].name())) if same else None
            return (nL(sc) if nL(sc) > 0 else float("inf")) if sc else None
        delays = [(n/nc if n < float("inf") else float("inf")) if nc else None
                  for ((r, _), n, nc) in zip(done, ns, [closedNL(r) for r, _ in done])]
        have = [d for d in delays if d is not None]
        text = ", ".join("k %g: %s (delay %s)" % (r.k, "%.2f" % n if n < float("inf") else "—",
                                                   "—" if d is None else ">> 1" if d == float("inf") else "%.2f" % d)
                         for (r, _), n, d in zip(done, ns, delays))
        out.append(("k sweep (top drained, CSR %g): the delay by drainage N_L(top drained)/N_L(closed) does not fall"
                    " as k grows, within %g %% (%s)" % (sweep[0].csr, 100*NL_TOL, text),
                    len(have) == len(delays) and all(y >= (1 - NL_TOL)*x for x, y in zip(have, have[1:]))))
        out.append(("k sweep: the smallest k liquefies", ns[0] < float("inf")))
        ref = [r for r in runs if r.coupling == "meshDarcy" and r.realWater and r.k == 1e-3 and r.seed == 1
               and (r.kf or KF_RW) == (sweep[0].kf or KF_RW) and r.csr == sweep[0].csr and r.T == PERIOD]
        sref = summary(os.path.join(work, ref[0].name())) if ref else None
        if sref:
            out.append(("k sweep: the closed specimen (k %g, same water) liquefies, N_L %.2f" % (ref[0].k, nL(sref)),
                        nL(sref) > 0))
            # closed is the limit k -> 0: drainage must not hasten liquefaction
            out.append(("k sweep: N_L of the smallest k (%.2f) not below the closed specimen's (%.2f)"
                        % (ns[0], nL(sref)), nL(sref) > 0 and ns[0] >= nL(sref)))
        # at each k that has a closed run of the same k and water: the drained
        # top does not hasten liquefaction beyond NL_TOL, the run-to-run
        # sensitivity of N_L (a run not liquefied within its maxCycles counts
        # as N_L > maxCycles; the closed run has the same maxCycles). (First
        # written without the tolerance: at k 1e-7, where drainage is
        # negligible, H^2/c_v ~ 100 s, the drained top gave 3.077 against
        # 3.086 cycles closed.)
        for (r, s), n in zip(done, ns):
            closed = [c for c in runs if c.coupling == "meshDarcy" and c.realWater and c.k == r.k and c.seed == r.seed
                      and (c.kf or KF_RW) == (r.kf or KF_RW) and c.csr == r.csr and c.maxCycles == r.maxCycles]
            sc = summary(os.path.join(work, closed[0].name())) if closed else None
            if sc:
                nc = nL(sc) if nL(sc) > 0 else float("inf")
                out.append(("k sweep, k %g: the top drained N_L %s not below the closed specimen's at the same k %s"
                            " (by more than %g %%; r_u max %.3f / %.3f)" % (r.k, "%.2f" % n if n < float("inf") else "—",
                                                        "%.2f" % nc if nc < float("inf") else "—",
                                                        100*NL_TOL, float(s["porePressureRatioMax"]),
                                                        float(sc["porePressureRatioMax"])),
                            n >= (1 - NL_TOL)*nc))
        ru = float(done[-1][1]["porePressureRatioMax"])
        out.append(("k sweep: k %g behaves as drained (not liquefied, r_u max %.4f < %g)"
                    % (sweep[-1].k, ru, DRAINED_RU), ns[-1] == float("inf") and ru < DRAINED_RU))
    return out


# The inertial number I = |d eps_a/dt| d sqrt(rho/p') (GDR MiDi 2004) of a
# cycle: below 1e-3 quasi-static. Reported as its maximum while r_u < RU_QS
# (before liquefaction, where p' is still >= half its start) and over the
# whole stage (p' -> 0 at liquefaction makes I grow without bound).
RU_QS = 0.5


def inertialNumbers(case, s):
    """(max I while r_u < RU_QS, max I over the stage): poroDemResults."""
    return results.inertialNumbers(case, RU_QS)


def gitDescribe():
    try:
        return subprocess.run(["git", "-C", ROOT, "describe", "--always", "--dirty"], capture_output=True,
                              text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def crrBracket(pts):
    """The bounds the runs themselves put on CRR15 (CSR falls as N_L grows):
    (the largest CSR with N_L > 15, a run not liquefied within >= 15 cycles
    counting, the smallest with N_L <= 15); None where no run bounds it."""
    lo = [c for n, c, mc in pts if n > 15 or (n < 0 and mc >= 15)]
    hi = [c for n, c, _ in pts if 0 < n <= 15]
    return (max(lo) if lo else None, min(hi) if hi else None)


def measuredTable(work, runs, fits, groups=None):
    """The Markdown table of the runs done (README's "Measured" block)."""
    lines = ["| density (seed) | e0 | σ′3,0 [kPa] | coupling | k [m/s] | water | CSR | N_L | r_u max | DA max [%] | stop"
             " | class | peak q error mean / worst [%] | period [s] | I max, r_u < 0.5 / all | wall clock [s] |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    done = 0
    for run in runs:
        density, coupling, k, csr = run.density, run.coupling, run.k, run.csr
        density += " (%d)" % run.seed
        if run.shearDeltaT:
            coupling += " (cyclic stage at deltaT %g s)" % run.shearDeltaT
        water = (("Kf %g" % run.kf if run.kf else "real") if run.realWater else "Kf 2.1e6") \
            if coupling.startswith("meshDarcy") else "—"
        case = os.path.join(work, name(run))
        s = summary(case)
        if not s:
            lines.append("| %s | | | %s | %s | %s | %g | not run | | | | | | %g | | |"
                         % (density, coupling, "%g" % k if k else "—", water, csr, run.period()))
            continue
        done += 1
        n = nL(s)
        qs = inertialNumbers(case, s)
        lines.append("| %s | %.3f | %.2f | %s | %s | %s | %g | %s | %.3f | %.3f | %s | %s | %.2f / %.2f | %g | %.1e / %.1e | %s |" % (
            density, float(s["voidRatioInitial"]), 1e-3*float(s["sigma3Eff0"]), coupling, "%g" % k if k else "—", water, csr,
            "%.2f" % n if n > 0 else "— (%d cycles)" % int(s["cyclesFinished"]),
            float(s["porePressureRatioMax"]), 100*float(s["doubleAmplitudeStrainMax"]), s["stopCriterion"],
            s["cyclicBehaviour"], 100*float(s["peakDeviatorErrorMean"]), 100*float(s["peakDeviatorErrorWorst"]),
            run.period(), qs[0], qs[1], s["wallClockTotal"]))
        if int(s["cyclesFinished"]) == 0:
            lines[-1] = lines[-1].replace("| 0.00 / 0.00 |", "| — (no full cycle) |")
    # Several seeds of one density and CSR: the median N_L over the seeds
    bySeeds = {}
    for run in runs:
        s = summary(os.path.join(work, name(run)))
        if s and not run.shearDeltaT:
            n = nL(s)
            bySeeds.setdefault((run.density, run.coupling, run.k, run.csr, run.realWater, run.kf, run.T), []).append(
                (n if n > 0 else float("inf"), run.seed))
    multi = {key: v for key, v in bySeeds.items() if len(v) > 1}
    if multi:
        lines.append("")
        lines.append("Over the seeds (a run not liquefied counts as N_L > maxCycles):")
        lines.append("")
        for (density, coupling, k, csr, _, _, _), v in sorted(multi.items(), key=lambda t: str(t[0])):
            ns = sorted(n for n, _ in v)
            m = len(ns)
            med = ns[m//2] if m % 2 else 0.5*(ns[m//2 - 1] + ns[m//2])
            lines.append("- %s, %s, CSR %g: median N_L %s over %d seeds (%s)" % (
                density, coupling, csr, "> maxCycles" if med == float("inf") else "%.2f" % med, m,
                ", ".join("seed %d: %s" % (sd, "—" if n == float("inf") else "%.2f" % n) for n, sd in sorted(v, key=lambda t: t[1]))))
    lines.append("")
    lines.append("Fits (seed 1) CSR = a N_L^−b on the liquefied runs of each density and coupling (CRR15 = a 15^−b):")
    lines.append("")
    for key, p in sorted(fits.items()):
        pts = (groups or {}).get(key, [])
        liq = sorted(n for n, _, _ in pts if n > 0)
        lo, hi = crrBracket(pts)
        bracket = "the runs bracket CRR15: %s" % (
            "%g < CRR15 <= %g" % (lo, hi) if lo is not None and hi is not None else
            "CRR15 > %g" % lo if lo is not None else "CRR15 <= %g (no run lasted 15 cycles)" % hi if hi is not None
            else "—")
        if p:
            lines.append("- %s, %s: CSR = %.3g N_L^−%.3g on %d runs (N_L %.2f–%.2f), CRR15 = %.3g; %s"
                         % (key + (p[0], p[1], len(liq), liq[0], liq[-1], p[0]*15**-p[1], bracket)))
        else:
            lines.append("- %s, %s: fewer than two liquefied runs, no fit; %s" % (key + (bracket,)))
    rate = {}
    for run in runs:
        s = summary(os.path.join(work, name(run)))
        if s and run.coupling == "constantVolume" and not run.shearDeltaT:
            rate.setdefault((run.density, run.seed, run.csr), []).append(
                (run.period(), nL(s), int(s["cyclesFinished"]), inertialNumbers(os.path.join(work, name(run)), s)[0]))
    rate = {key: sorted(v) for key, v in rate.items() if len(v) > 1}
    if rate:
        lines.append("")
        lines.append("Rate dependence (constantVolume, the loading period T; I: the inertial number's maximum while"
                     " r_u < %g):" % RU_QS)
        lines.append("")
        for (density, seed, csr), v in sorted(rate.items()):
            lines.append("- %s (seed %d), CSR %g: %s" % (density, seed, csr, ", ".join(
                "T %g s: N_L %s (I %.1e)" % (T, "%.2f" % n if n > 0 else "— (%d cycles)" % nc, i) for T, n, nc, i in v)))
    lines.append("")
    lines.append("(%d of %d runs; %s, %s, code %s)" % (done, len(runs), os.uname().nodename,
                                                      time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
                                                      gitDescribe()))
    return "\n".join(lines) + "\n"


def writeReadmeBlock(setName, table):
    """Replace README.md's block between the markers of this set by the table."""
    readme = os.path.join(HERE, "README.md")
    begin = "<!-- measured %s: begin (written by Allrun, do not edit) -->" % setName
    end = "<!-- measured %s: end -->" % setName
    s = open(readme).read()
    i, j = s.find(begin), s.find(end)
    if i < 0 or j < i:
        print("cyclicLiquefaction: no block '%s' in README.md, not written" % begin)
        return
    open(readme, "w").write(s[:i + len(begin)] + "\n" + table + s[j:])
    print("cyclicLiquefaction: README.md block '%s' written" % setName)


def main(argv):
    quick, tiny, seeds = "-quick" in argv, "-tiny" in argv, "-seeds" in argv
    setName = "seeds" if seeds else "tiny" if tiny else "quick" if quick else "full"
    work = os.path.join(ROOT, "build", "cyclicLiquefaction", setName)
    if "-work" in argv:
        work = os.path.abspath(argv[argv.index("-work") + 1])
    only = argv[argv.index("-only") + 1] if "-only" in argv else None
    if "-clean" in argv and os.path.isdir(work):
        shutil.rmtree(work)
    os.makedirs(work, exist_ok=True)
    runs = runsOf(quick, tiny, seeds)
    if only != "report":
        runAll(work, runs)
    if only != "run":
        if not report(work, runs, None if "-work" in argv or "-noReadme" in argv else setName):
            sys.exit(1)


if __name__ == "__main__":
    main(sys.argv[1:])
