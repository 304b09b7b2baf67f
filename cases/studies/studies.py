#!/usr/bin/python3
"""The studies of issue 19: speed against error, cost split, stability map,
specimen size. Run by cases/studies/Allrun (see its header, or -h).

    studies.py [-quick | -tiny] [-work DIR] [-out DIR] [-only run|report]
               [-sections pareto,stability,limits,liquefaction,size]

Sets: full (default), -quick (<= 10 min on two cores, every figure coarser),
-tiny (CTest: seconds, checks that the scripts run). Runs go to
build/studies/<set>/ (or -work), one solver at a time; finished runs are
skipped. The report (README.md, .dat tables, PNG figures) goes to
doc/studies/ for full and -quick, to <work>/report for -tiny (or -out).
"""
import argparse
import datetime
import itertools
import math
import os
import platform
import re
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
sys.dont_write_bytecode = True
import studyLib  # noqa: E402
import curveError  # noqa: E402
import couplingsExplained  # noqa: E402
import limits  # noqa: E402
import liquefaction  # noqa: E402
import okadaSize  # noqa: E402
import seedEnsemble  # noqa: E402

SIGMA3 = 20e3           # [Pa] the confining stress of the tutorial
U_BOUND = 5*SIGMA3      # [Pa] stability: |u| beyond this is "pore pressure beyond bound"
SIGMA3_TOL = 0.10       # stability: total sigma3 off 20 kPa by more than 10 %


# ----------------------------------------------------------------------------
# The couplings
# ----------------------------------------------------------------------------

def meshDarcy(ci=10, mapping="kernel", support=None):
    c = {"model": "meshDarcy", "couplingInterval": ci, "mapping": mapping, "particleForce": "darcy"}
    if support is not None:
        c["kernelCoeffs"] = {"support": support}
    return c


def measurementSphere(ci=1, rr=2, strainMeasure="velocityFit", poreForces=None, waterStrain="pores",
                      volumeBalance="specimen", wallElements=None):
    """The set-up of tutorials/undrainedTriaxial/measurementSphere (Kf = Ew
    under waterStrain pores, so fluidBulkModulus is the sphere modulus)."""
    c = {"model": "measurementSphere", "radiusRatio": rr, "strainMeasure": strainMeasure,
         "volumeBalance": volumeBalance, "waterStrain": waterStrain, "couplingInterval": ci}
    if poreForces:
        c["poreForces"] = poreForces
    if wallElements:
        c["wallElements"] = wallElements
    if waterStrain == "sphere":     # eq 6 as written: Ew on the sphere's strain, the paper's 2.1e6 Pa
        c["sphereModulus"] = 2.1e6
    return c


# Section 5 (couplingsExplained.py): one measurement-sphere reading changed
# at a time; also Pareto variants (couplingInterval 10)
MS_READINGS = [("effectiveStress", dict(poreForces="effectiveStress")),
               ("solidFraction", dict(strainMeasure="solidFraction")),
               ("waterStrainSphere", dict(waterStrain="sphere")),
               ("volumeBalanceNone", dict(volumeBalance="none")),
               ("wallElementsNone", dict(wallElements="none"))]


class Variant:
    """A setting a user can choose: key (run directory), label, coupling,
    mesh factor (cell counts per direction x factor), DEM step factor."""

    def __init__(self, key, label, coupling, mesh=1.0, dt=1.0, default=False, seeds=None, drained=()):
        self.key, self.label, self.coupling, self.mesh, self.dt, self.default = key, label, coupling, mesh, dt, default
        self.drained = drained  # patches with p = 0 (fixedValue) instead of impermeable
        self.shearEntries = None    # entries added to the shearing stage (liquefaction.py)
        self.seeds = seeds      # None: all seeds of the set
        self.model = coupling["model"]


def paretoVariants(S):
    v = []
    for ci in S["mdIntervals"]:
        v.append(Variant("md-ci%d" % ci, "meshDarcy couplingInterval %d" % ci, meshDarcy(ci), default=(ci == 10)))
    for f in S["mdMeshes"]:
        v.append(Variant("md-mesh%g-ci%d" % (f, S["mdMeshInterval"]),
                         "meshDarcy mesh x%g (%d cells), couplingInterval %d" % (f, int(480*f**3), S["mdMeshInterval"]),
                         meshDarcy(S["mdMeshInterval"]), mesh=f, seeds=S.get("mdMeshSeeds") if f > 1 else None))
    for name, kw in S["mdMappings"]:
        v.append(Variant("md-" + name, "meshDarcy " + name + ", couplingInterval 10", meshDarcy(10, **kw)))
    for f in S["mdDeltaT"]:
        v.append(Variant("md-dt%g" % f, "meshDarcy deltaT x%g, couplingInterval 10" % f, meshDarcy(10), dt=f))
    if S.get("chaosFloor"):
        v.append(Variant("floor-md-ci10", "meshDarcy couplingInterval 10, deltaT x 0.9999 (a perturbation: the "
                         "chaos floor)", meshDarcy(10), dt=0.9999))
    for ci in S["msIntervals"]:
        v.append(Variant("ms-ci%d" % ci, "measurementSphere couplingInterval %d" % ci, measurementSphere(ci),
                         default=(ci == 1)))
    for rr in S["msRadii"]:
        v.append(Variant("ms-rr%g-ci%d" % (rr, S["msRadiusInterval"]),
                         "measurementSphere radiusRatio %g, couplingInterval %d" % (rr, S["msRadiusInterval"]),
                         measurementSphere(S["msRadiusInterval"], rr=rr)))
    for name, kw in S["msOptions"]:
        v.append(Variant("ms-" + name, "measurementSphere " + name + ", couplingInterval 10",
                         measurementSphere(10, **kw)))
    return v


def referenceVariant(S):
    r = S["reference"]
    return Variant("reference", "reference: meshDarcy mesh x%g (%d cells), couplingInterval %d"
                   % (r["mesh"], int(480*r["mesh"]**3), r["ci"]), meshDarcy(r["ci"]), mesh=r["mesh"])


# ----------------------------------------------------------------------------
# The sets
# ----------------------------------------------------------------------------

SETS = {
    "full": dict(
        seeds=[1, 2, 3, 4, 5], strain=0.10, chaosFloor=True,
        reference=dict(mesh=2, ci=1),
        mdIntervals=[1, 2, 5, 10, 20, 50], mdMeshes=[0.5, 2], mdMeshInterval=10,
        mdMappings=[("cellCentre", dict(mapping="cellCentre")), ("subParticle", dict(mapping="subParticle")),
                    ("kernelSupport1", dict(support=1)), ("kernelSupport3", dict(support=3))],
        mdDeltaT=[0.5],
        # couplingInterval 20 is refused at Kf = 2.1e6 Pa (the spheres' explicit
        # exchange limits deltaT x interval; the solver names the limit)
        msIntervals=[1, 2, 5, 10], msRadii=[1.5, 3], msRadiusInterval=10,
        msOptions=MS_READINGS,
        stabKf=[2.1e5, 2.1e6, 2.1e7, 2.1e8, 2.1e9], stabK=[1e-7, 1e-5, 1e-3, 1e-2, 1e-1, 1.0],
        stabDt=[0.5, 1.5, 2, 4, 8], stabDtK=[1e-7, 1e-3, 1.0],
        stabStrain=0.01, stabTimeout=1800, limitSeeds=[1, 2, 3], limitStrain=0.10,
        sizes=[(475, [1, 2, 3, 4, 5]), (4000, [1, 2, 3, 4, 5]), (30000, [1, 2, 3])], sizeStrain=0.10,
        # the measurement spheres' sizes in the paper's set-up (okadaSize.py,
        # as issue 19 asks), not the tutorial's: ~4.5 h less
        sizeCouplings=["meshDarcy"],
        okadaTests=[4, 8, 14], okadaSizes=[(None, [1, 2, 3, 4, 5]), (4000, [1, 2, 3, 4, 5])], okadaStrain=0.10,
        looseSeeds=[1, 2, 3], looseStrain=0.10, looseWrites=40),
    "quick": dict(
        seeds=[1, 2, 3], strain=0.01, chaosFloor=True,
        reference=dict(mesh=1, ci=1),
        mdIntervals=[1, 2, 5, 10, 20], mdMeshes=[0.5, 2], mdMeshInterval=10, mdMeshSeeds=[1],
        mdMappings=[], mdDeltaT=[],
        msIntervals=[1, 10], msRadii=[1.5, 3], msRadiusInterval=10, msOptions=MS_READINGS,
        stabKf=[2.1e5, 2.1e7, 2.1e9], stabK=[1e-7, 1e-4, 1e-2, 1.0], stabStrain=0.002, stabTimeout=45,
        stabDt=[1.5, 3, 8], stabDtK=[1e-4],
        limitSeeds=[1, 2, 3], limitStrain=0.003,
        sizes=[(475, [1, 2, 3]), (4000, [1, 2, 3])], sizeStrain=0.005, sizeCouplings=["meshDarcy"],
        okadaTests=[4, 8, 14], okadaSizes=[(None, [1, 2]), (4000, [1])], okadaStrain=0.005,
        looseSeeds=[1, 2], looseStrain=0.10, looseWrites=20),
    "tiny": dict(
        seeds=[1, 2], strain=0.0005, chaosFloor=True,
        reference=dict(mesh=1, ci=5),
        mdIntervals=[5, 10], mdMeshes=[], mdMeshInterval=10, mdMappings=[], mdDeltaT=[],
        msIntervals=[10], msRadii=[], msRadiusInterval=10, msOptions=MS_READINGS[:1],
        stabKf=[2.1e6, 2.1e9], stabK=[1e-3], stabStrain=0.0002, stabTimeout=30,
        stabDt=[8], stabDtK=[1e-3],
        limitSeeds=[1, 2], limitStrain=0.0002,
        sizes=[(475, [1, 2]), (700, [1, 2])], sizeStrain=0.0003, sizeCouplings=["meshDarcy"],
        okadaTests=[4], okadaSizes=[(None, [1, 2]), (700, [1])], okadaStrain=0.0003,
        looseSeeds=[1], looseStrain=0.0005, looseWrites=3),
}


# ----------------------------------------------------------------------------
# The runs
# ----------------------------------------------------------------------------

def shearEstimate(strain, balls, coupling, mesh=1.0, dt=1.0, transport=None):
    """Rough seconds on an idle core (for the ETA only)."""
    steps = strain/0.01*33333/dt
    dem = 3.6e-5*balls/475
    ci = coupling.get("couplingInterval", 1)
    kf = (transport or {}).get("fluidBulkModulus", 2.1e6)
    k = (transport or {}).get("permeability", 1e-3)
    if coupling["model"] == "meshDarcy" and kf > 1e8:     # the stiff fluid lowers deltaT and the interval
        steps, ci = steps*3.8*math.sqrt(kf/2.1e9), 1
    if coupling["model"] == "measurementSphere" and kf < 1e9:   # Darcy exchange sub-cycles grow with k
        steps *= 1 + 50*k*kf/2.1e7
    if coupling["model"] == "meshDarcy":
        if mesh > 1:        # cells smaller than the balls: a stiffer fluid, interval and deltaT lowered
            ci, steps = 1, steps*1.7
        fluid = 4e-4*max(balls/475, mesh**3)/ci
    else:
        fluid = 1.7e-4*balls/475/ci
    return 0.5 + steps*(dem + fluid)


class Study:
    def __init__(self, name, S, work):
        self.name, self.S, self.work = name, S, work
        self.runs = []
        self.specimens = {}
        self.specimenRuns = {}

    def specimen(self, balls, seed, packedVoidRatio=None):
        key = (balls, seed) if packedVoidRatio is None else (balls, seed, packedVoidRatio)
        if key not in self.specimens:
            name = "N%d-s%d" % (balls, seed) + ("" if packedVoidRatio is None else "-e%g" % packedVoidRatio)
            case = os.path.join(self.work, "specimens", name)
            self.specimens[key] = case
            run = studyLib.Run("specimen %s" % name, case,
                               lambda c=case, b=balls, s=seed, e=packedVoidRatio: studyLib.makeSpecimen(c, b, s, e),
                               estimate=1.5*(balls/475)**1.1)
            run.section = "specimens"
            self.runs.append(run)
            self.specimenRuns[case] = run
        return self.specimens[key]

    def add(self, run, section, needs=()):
        """A run of a section (-sections), with the runs it needs (its specimen)."""
        run.section, run.needs = section, list(needs)
        self.runs.append(run)
        return run

    def shear(self, group, v, balls, seed, strain, transport=None, outcome=False, timeout=None, section=None,
              packedVoidRatio=None, force=False, writes=None):
        spec = self.specimen(balls, seed, packedVoidRatio)
        case = os.path.join(self.work, group, v.key, "N%d-s%d" % (balls, seed))
        run = studyLib.Run("%s/%s N%d seed %d" % (group, v.key, balls, seed), case,
                           lambda: studyLib.makeShear(case, spec, strain, v.coupling, transport, v.mesh, v.dt,
                                                      v.drained, force, writes, v.shearEntries),
                           estimate=min(shearEstimate(strain, balls, v.coupling, v.mesh, v.dt, transport), timeout or 1e9),
                           errorIsOutcome=outcome, timeout=timeout)
        self.add(run, section or group, [self.specimenRuns[spec]])
        return case

    def selected(self, sections):
        """The runs of the given sections and the specimens they need, in plan order."""
        if not sections:
            return self.runs
        keep = set()
        for r in self.runs:
            if getattr(r, "section", None) in sections:
                keep.add(id(r))
                keep.update(id(n) for n in getattr(r, "needs", ()))
        return [r for r in self.runs if id(r) in keep]

    def plan(self):
        S = self.S
        self.reference = referenceVariant(S)
        self.variants = paretoVariants(S)
        # specimens first, so that a seed's failure shows early
        for s in S["seeds"]:
            self.specimen(475, s)
        self.pareto = {}
        same = [v for v in self.variants if v.model == "meshDarcy" and v.mesh == S["reference"]["mesh"]
                and v.dt == 1.0 and v.coupling == self.reference.coupling]
        if same:        # the reference is one of the variants: its runs serve both
            self.reference.label += " (the runs of %s)" % same[0].key
        self.paretoSeeds = {}
        for v in ([] if same else [self.reference]) + self.variants:
            self.paretoSeeds[v.key] = v.seeds or S["seeds"]
            self.pareto[v.key] = [self.shear("pareto", v, 475, s, S["strain"]) for s in self.paretoSeeds[v.key]]
        self.paretoSeeds["reference"] = S["seeds"]
        self.pareto["reference"] = self.pareto[same[0].key] if same else self.pareto["reference"]
        self.stability = []
        # Kf x k at the tutorial's DEM step, and the time-step axis: Kf x the
        # factors stabDt on deltaT at the conductivities stabDtK (forced past
        # the solver's 0.5 x critical-step refusal, to see where it breaks)
        points = [(kf, k, 1.0) for kf, k in itertools.product(S["stabKf"], S["stabK"])]
        points += [(kf, k, f) for f, k, kf in itertools.product(S["stabDt"], S["stabDtK"], S["stabKf"])]
        for model in ("meshDarcy", "measurementSphere"):
            for kf, k, f in points:
                c = meshDarcy(10) if model == "meshDarcy" else measurementSphere(1)
                v = Variant("%s-Kf%g-k%g%s" % ("md" if model == "meshDarcy" else "ms", kf, k,
                                               "" if f == 1.0 else "-dt%g" % f), "", c, dt=f)
                case = self.shear("stability", v, 475, S["seeds"][0], S["stabStrain"],
                                  transport={"fluidBulkModulus": kf, "permeability": k}, outcome=True,
                                  timeout=S["stabTimeout"], force=f > 1.0)
                self.stability.append((model, kf, k, f, case))
        self.limits = limits.plan(self, Variant, meshDarcy)
        self.loose = liquefaction.plan(self, Variant, meshDarcy)
        self.size = {}
        for model in S["sizeCouplings"]:
            v = Variant("md-ci10" if model == "meshDarcy" else "ms-ci1", model,
                        meshDarcy(10) if model == "meshDarcy" else measurementSphere(1))
            for balls, seeds in S["sizes"]:
                self.size[(model, balls)] = [self.shear("size", v, balls, s, S["sizeStrain"]) for s in seeds]
        self.okada = okadaSize.plan(self)
        return self.runs


# ----------------------------------------------------------------------------
# Analysis
# ----------------------------------------------------------------------------

def done(case):
    return os.path.exists(os.path.join(case, studyLib.DONE))


def info(case):
    import json
    return json.load(open(os.path.join(case, studyLib.DONE)))


def balanceError(case, kf):
    """RMS(u - Kf (e0/e - 1)) / max |Kf (e0/e - 1)|: the closed specimen's exact
    volume balance (meaningful where drainage is slow next to loading)."""
    c = studyLib.curves(case)
    ub = kf*(c["e"][0]/c["e"] - 1)
    peak = np.max(np.abs(ub))
    return float(np.sqrt(np.mean((c["u"] - ub)**2))/peak) if peak > 0 else float("nan")


def kfOf(case):
    return studyLib.results.entry(os.path.join(case, "constant", "transportProperties"), "fluidBulkModulus")


def shearCost(case):
    """(CPU s, wall s) of a shear run: the solver process, and the shear stage's
    wall-clock from the summary."""
    i = info(case)
    s = studyLib.results.summary(case)
    return i.get("cpu.poroDemFoam", i["cpu"]), float(s.get("wallClockShear", "nan"))


def analysePareto(st):
    S = st.S
    hi = S["strain"]
    refCases = st.pareto["reference"]
    ok = [c for c in refCases if done(c)]
    rows = []
    # the spread between specimens: the error of one seed's reference against another's
    pairs = [curveError.error(a, b, 0, hi) for a, b in itertools.combinations(ok, 2)]
    specimenSpread = {k: float(np.mean([p[k] for p in pairs])) if pairs else float("nan")
                      for k in ("errorU", "errorT")}
    chaos = {"errorU": float("nan"), "errorT": float("nan")}
    if "floor-md-ci10" in st.pareto and "md-ci10" in st.pareto:
        fl = [curveError.error(a, b, 0, hi) for a, b in zip(st.pareto["md-ci10"], st.pareto["floor-md-ci10"])
              if done(a) and done(b)]
        if fl:
            chaos = {k: float(np.mean([p[k] for p in fl])) for k in ("errorU", "errorT")}
    specimenSpread["chaosU"], specimenSpread["chaosT"] = chaos["errorU"], chaos["errorT"]
    for v in [st.reference] + st.variants:
        cases = st.pareto[v.key]
        errs, cpu, wall, bal, ci, dts = [], [], [], [], [], []
        refBySeed = dict(zip(S["seeds"], refCases))
        for seed, c in zip(st.paretoSeeds[v.key], cases):
            ref = refBySeed[seed]
            if not (done(ref) and done(c)):
                continue
            errs.append(curveError.error(ref, c, 0, hi))
            a, b = shearCost(c)
            cpu.append(a)
            wall.append(b)
            bal.append(balanceError(c, kfOf(c)))
            n, dt = studyLib.effectiveCoupling(c)
            ci.append(n)
            dts.append(dt)
        if not errs:
            rows.append(dict(key=v.key, label=v.label, model=v.model, n=0, default=v.default))
            continue

        def ms(k):
            x = [e[k] for e in errs]
            return float(np.mean(x)), float(np.std(x, ddof=1)) if len(x) > 1 else float("nan")
        eu, eus = ms("errorU")
        et, ets = ms("errorT")
        ef, _ = ms("errorUFinal")
        classes = "/".join(e["class"] for e in errs)
        classMatch = "%d/%d" % (sum(e["class"] == e["classRef"] for e in errs), len(errs))
        ens = seedEnsemble.ensemble([c for c in cases if done(c)], hi)[1][0]
        nodiff = v.key != "reference" and eu <= specimenSpread["errorU"] and et <= specimenSpread["errorT"]
        rows.append(dict(key=v.key, label=v.label, model=v.model, n=len(errs), default=v.default,
                         cpu=float(np.mean(cpu)), cpuSpread=float(np.std(cpu)), wall=float(np.mean(wall)),
                         errorU=eu, errorUSpread=eus, errorT=et, errorTSpread=ets, errorUFinal=ef,
                         errorBalance=float(np.mean(bal)), interval=("/".join(sorted({str(x) for x in ci}))),
                         deltaT="/".join(sorted({"%.3g" % x for x in dts if x})),
                         classes=classes, classMatch=classMatch, peakU=ens["peakU"], peakT=ens["peakT"], noDifference=nodiff))
    # the Pareto front of (CPU time, max(errorU, errorT)) over the variants (not the reference)
    cand = [r for r in rows if r["n"] and r["key"] != "reference" and st.pareto[r["key"]] != refCases
            and not r["key"].startswith("floor-")]
    for r in cand:
        r["error"] = max(r["errorU"], r["errorT"])
    front = []
    for r in sorted(cand, key=lambda r: (r["cpu"], r["error"])):
        if not front or r["error"] < front[-1]["error"]:
            front.append(r)
    for r in rows:
        r["front"] = r in front
    return rows, front, specimenSpread


def analyseStability(st):
    out = []
    for model, kf, k, f, case in st.stability:
        o = dict(model=model, Kf=kf, k=k, dtFactor=f, case=case)
        if not done(case):
            o.update(outcome="not run", detail=open(os.path.join(case, studyLib.FAILED)).read().strip()
                     if os.path.exists(os.path.join(case, studyLib.FAILED)) else "")
            out.append(o)
            continue
        i = info(case)
        o["cpu"] = i["cpu"]
        n, dt = studyLib.effectiveCoupling(case)
        o["interval"], o["deltaT"] = n, dt
        c = None
        try:
            c = studyLib.curves(case)
        except Exception:
            pass
        log = open(os.path.join(case, "log.poroDemFoam"), errors="replace").read()
        m = re.findall(r"DEM time step (\S+) s = (\S+) x sqrt\(m_min/k_max\)", log)
        o["dtOverCritical"] = float(m[0][1]) if m else None
        if m and dt:        # the step the run used over the critical one (meshDarcy may lower it)
            o["usedOverCritical"] = dt/(float(m[0][0])/float(m[0][1]))
        if i["status"] == "timeout":
            o.update(outcome="too slow", detail="stopped after %d s wall-clock (the time-step limits of the stiff "
                     "fluid: DEM step %s s, couplingInterval %s)" % (st.S["stabTimeout"], dt, n))
        elif i["status"] != 0:
            err = i.get("error", "")
            if "nan" in err.lower() or "not finite" in err.lower():
                o.update(outcome="NaN", detail=err)
            elif "unstable" in err.lower():     # the neighbour list caught balls moving too far in a step
                o.update(outcome="blew up", detail=err)
            elif c is None or len(c["eps"]) <= 1:
                o.update(outcome="refused", detail=err)
            else:
                o.update(outcome="crashed", detail=err)
        elif c is None or not len(c["eps"]):
            o.update(outcome="crashed", detail="no triaxial.dat")
        else:
            u, s3 = c["u"], c["sigma3"]
            tail = c["eps"] >= 0.1*c["eps"][-1]
            dev = float(np.max(np.abs(s3[tail] - SIGMA3))/SIGMA3) if tail.any() else float("nan")
            outside = studyLib.particlesOutside(case)
            o["maxU"], o["sigma3Dev"], o["outside"] = float(np.max(np.abs(u))), dev, outside
            if not (np.all(np.isfinite(u)) and np.all(np.isfinite(s3))) or " nan" in log.lower():
                o.update(outcome="NaN", detail="non-finite u or sigma3")
            elif o["maxU"] > U_BOUND:
                o.update(outcome="u beyond bound", detail="max |u| %.0f kPa > %.0f kPa" % (o["maxU"]/1e3, U_BOUND/1e3))
            elif outside:
                o.update(outcome="balls outside", detail="%d ball centres beyond the walls" % outside)
            elif dev > SIGMA3_TOL:
                o.update(outcome="sigma3 off", detail="max |sigma3 - 20 kPa| = %.0f %%" % (100*dev))
            else:
                o.update(outcome="stable", detail="max |u| %.1f kPa, max |sigma3 - 20 kPa| %.1f %%"
                         % (o["maxU"]/1e3, 100*dev))
        out.append(o)
    return out


def analyseSize(st):
    rows = []
    hi = st.S["sizeStrain"]
    for (model, balls), cases in sorted(st.size.items()):
        ok = [c for c in cases if done(c)]
        if not ok:
            rows.append(dict(model=model, N=balls, runs=0))
            continue
        per, (mean, spread), _ = seedEnsemble.ensemble(ok, hi)
        specs = [st.specimens[(balls, s)] for s, c in zip(dict(st.S["sizes"])[balls], cases) if c in ok]
        gen = [info(s)["cpu"] for s in specs if done(s)]
        nballs = studyLib.results.summary(ok[0]).get("nParticles", balls)
        cpu = [shearCost(c)[0] for c in ok]
        wall = [shearCost(c)[1] for c in ok]
        summ = [studyLib.results.summary(c) for c in ok]
        phi = [float(x["peakFrictionAngle"]) for x in summ]
        tss = [float(x["steadyStateDeviator"])/1e3 for x in summ]
        sd = (lambda x: float(np.std(x, ddof=1)) if len(x) > 1 else float("nan"))
        inertial = max(studyLib.inertialNumber(c, s) for c, s in zip(ok, specs))
        specWall = [info(s)["wall"] for s in specs if done(s)]
        rows.append(dict(model=model, N=int(nballs), runs=len(ok), e0=mean["e0"], e0Spread=spread["e0"],
                         cpu=float(np.mean(cpu)), wall=float(np.mean(wall)), specimenCpu=float(np.mean(gen)),
                         peakU=mean["peakU"], peakUSpread=spread["peakU"], peakT=mean["peakT"],
                         peakTSpread=spread["peakT"], finalU=mean["finalU"], finalUSpread=spread["finalU"],
                         classes=spread["class"], phi=float(np.mean(phi)), phiSpread=sd(phi),
                         tss=float(np.mean(tss)), tssSpread=sd(tss), inertial=inertial,
                         specimenWall=float(np.mean(specWall)) if specWall else float("nan"),
                         specimenCpuMax=float(max(gen)) if gen else float("nan")))
    return rows


def costSplit(st):
    """Per coupling and size: the timers per shear step [s] of the default runs."""
    parts = ["step.neighbours", "step.contacts", "step.walls", "step.integration", "step.couplingForces",
             "fluidUpdate.meshMotion", "fluidUpdate.mapping", "fluidUpdate.solve", "fluidUpdate.forces",
             "step.couplingUpdate.other", "step.output"]
    bars = []
    sel = [("meshDarcy", 475, st.pareto.get("md-ci10", [])), ("measurementSphere", 475, st.pareto.get("ms-ci1", []))]
    big = max(b for b, _ in st.S["sizes"])
    for model in st.S["sizeCouplings"]:
        sel.append((model, big, st.size.get((model, big), [])))
    for model, balls, cases in sel:
        ok = [c for c in cases if done(c)]
        if not ok:
            continue
        vals = {p: [] for p in parts}
        for c in ok:
            t = studyLib.timers(c)
            steps = t.get("step.integration.calls", 0)
            if not steps:
                continue
            fluid = sum(t.get("fluidUpdate.%s.total" % q, 0.0) for q in ("meshMotion", "mapping", "solve", "forces"))
            for p in parts:
                if p == "step.couplingUpdate.other":
                    v = max(t.get("step.couplingUpdate.total", 0.0) - fluid, 0.0)
                else:
                    v = t.get(p + ".total", 0.0)
                vals[p].append(v/steps)
        n = studyLib.results.summary(ok[0]).get("nParticles", balls)
        bars.append(dict(label="%s\nN=%s" % (model, n), model=model, N=int(n), runs=len(ok),
                         parts={p: float(np.mean(vals[p])) if vals[p] else 0.0 for p in parts}))
    return parts, bars


# ----------------------------------------------------------------------------
# Report
# ----------------------------------------------------------------------------

PART_LABELS = {"step.neighbours": "neighbour build", "step.contacts": "contact forces", "step.walls": "walls and servos",
               "step.integration": "integration", "step.couplingForces": "coupling forces on balls (measurementSphere: its update)",
               "fluidUpdate.meshMotion": "mesh motion", "fluidUpdate.mapping": "particle -> mesh mapping",
               "fluidUpdate.solve": "fluid solve", "fluidUpdate.forces": "mesh -> particle forces",
               "step.couplingUpdate.other": "coupling update, other", "step.output": "output"}
OUTCOME_STYLE = {"stable": ("o", "C2"), "refused": ("x", "C7"), "NaN": ("X", "C3"), "u beyond bound": ("^", "C1"),
                 "blew up": ("P", "C9"),
                 "sigma3 off": ("s", "C4"), "balls outside": ("D", "C5"), "too slow": ("v", "C8"),
                 "crashed": ("*", "C3"), "not run": ("+", "k")}


def g(x, f="%.3g"):
    if x is None:
        return "—"
    if isinstance(x, float):
        return f % x if math.isfinite(x) else "—"
    return str(x)


def writeDat(path, columns, rows, title):
    with open(path, "w") as f:
        f.write("# %s\n# %s\n" % (title, " ".join(columns)))
        for r in rows:
            f.write(" ".join(g(r.get(c, float("nan")), "%.5g").replace(" ", "_") if not isinstance(r.get(c), str)
                             else r[c].replace(" ", "_") for c in columns) + "\n")


def mdTable(columns, heads, rows, fmts=None):
    fmts = fmts or {}
    out = "| " + " | ".join(heads) + " |\n|" + "---|"*len(heads) + "\n"
    for r in rows:
        cells = []
        for c in columns:
            v = r.get(c, "")
            if isinstance(v, bool):
                v = "yes" if v else ""
            cells.append((fmts[c](r) if c in fmts else g(v)).replace("|", "\\|"))
        out += "| " + " | ".join(cells) + " |\n"
    return out


def figures(st, out, pareto, front, spread, stab, size, parts, bars):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    files = {}
    # Pareto
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.2))
    style = {"meshDarcy": ("o", "C0"), "measurementSphere": ("s", "C1")}
    for ax, key, name in ((axes[0], "errorU", "u"), (axes[1], "errorT", "t")):
        for model, (m, col) in style.items():
            sel = [r for r in pareto if r["n"] and r["model"] == model and r["key"] != "reference" and r[key] > 0
                   and not r["key"].startswith("floor-")]
            ax.errorbar([r["cpu"] for r in sel], [r[key] for r in sel], yerr=[r[key + "Spread"] if math.isfinite(
                r[key + "Spread"]) else 0 for r in sel], fmt=m, color=col, mfc="none", capsize=2, label=model)
            for r in sel:
                ax.annotate(r["key"].replace("md-", "").replace("ms-", ""), (r["cpu"], r[key]), fontsize=6,
                            xytext=(3, 3), textcoords="offset points")
                if r["default"]:
                    ax.plot(r["cpu"], r[key], m, color=col, ms=12, mfc="none", mew=2)
        ref = [r for r in pareto if r["key"] == "reference" and r["n"]]
        if ref:
            ax.axvline(ref[0]["cpu"], color="k", ls=":", lw=1, label="reference run's CPU time")
        if math.isfinite(spread[key]):
            ax.axhline(spread[key], color="C3", ls="--", lw=1, label="spread between specimens")
        ck = "chaosU" if key == "errorU" else "chaosT"
        if math.isfinite(spread[ck]):
            ax.axhline(spread[ck], color="C2", ls="-.", lw=1, label="chaos floor (default vs deltaT x 0.9999)")
        fr = [r for r in front]
        ax.plot([r["cpu"] for r in fr if r[key] > 0], [r[key] for r in fr if r[key] > 0], "-", color="0.6", lw=0.8,
                zorder=0, label="Pareto front (of max(error u, error t))")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("CPU time of the shear [s] (= wall-clock on an idle core)")
        ax.set_ylabel("RMS error of %s(eps_a) / reference peak" % name)
        ax.grid(alpha=0.3, which="both")
        ax.set_title("error of %s, mean over %d specimens (bars: spread)" % (name, len(st.S["seeds"])), fontsize=9)
    axes[0].plot([], [], "o", color="k", ms=12, mfc="none", mew=2, label="default settings")
    h, l = axes[0].get_legend_handles_labels()
    fig.legend(h, l, loc="lower center", ncol=4, fontsize=7)
    fig.suptitle("Speed against error, undrained triaxial test 4 (475 balls) to %g %% axial strain; %s"
                 % (100*st.S["strain"], st.reference.label), fontsize=9)
    files["pareto"] = os.path.join(out, "pareto.png")
    studyLib.saveFigure(fig, files["pareto"], dpi=130, rect=(0, 0.1, 1, 1))
    plt.close(fig)
    # curves of the reference and defaults
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for key, col in (("reference", "k"), ("md-ci10", "C0"), ("ms-ci1", "C1")):
        cases = [c for c in st.pareto.get(key, []) if done(c)]
        if not cases:
            continue
        _, _, cv = seedEnsemble.ensemble(cases, st.S["strain"])
        for ax, q in ((axes[0], "u"), (axes[1], "t")):
            ax.plot(100*cv["axialStrain"], cv[q + "Mean"], color=col, label=key)
            ax.fill_between(100*cv["axialStrain"], cv[q + "Min"], cv[q + "Max"], color=col, alpha=0.15)
    for ax, q in ((axes[0], "pore pressure u [kPa]"), (axes[1], "t [kPa]")):
        ax.set_xlabel("axial strain [%]")
        ax.set_ylabel(q)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("mean over the specimens (band: min-max) of the reference and the two default couplings",
                 fontsize=9)
    files["curves"] = os.path.join(out, "curves.png")
    studyLib.saveFigure(fig, files["curves"], dpi=130)
    plt.close(fig)
    # cost split
    fig, ax = plt.subplots(figsize=(8, 4.8))
    bottom = np.zeros(len(bars))
    for i, p in enumerate(parts):
        h = np.array([1e6*b["parts"][p] for b in bars])
        if not h.any():
            continue
        ax.bar(range(len(bars)), h, bottom=bottom, label=PART_LABELS[p], color=plt.cm.tab20(i))
        bottom += h
    ax.set_xticks(range(len(bars)))
    ax.set_xticklabels([b["label"] for b in bars], fontsize=8)
    ax.set_ylabel("wall-clock per DEM step [us] (code's timers)")
    ax.set_title("cost of one step, by part (default settings; meshDarcy couplingInterval 10,\n"
                 "measurementSphere the tutorial's, interval 1; mean over the specimens)", fontsize=9)
    ax.legend(fontsize=7, loc="upper left")
    files["costSplit"] = os.path.join(out, "costSplit.png")
    studyLib.saveFigure(fig, files["costSplit"], dpi=130)
    plt.close(fig)
    # stability map
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.0), sharey=True)
    for ax, model in zip(axes, ("meshDarcy", "measurementSphere")):
        seen = set()
        for o in stab:
            if o["model"] != model or o["dtFactor"] != 1.0:
                continue
            m, col = OUTCOME_STYLE.get(o["outcome"], ("?", "k"))
            ax.plot(o["k"], o["Kf"], m, color=col, ms=10, label=o["outcome"] if o["outcome"] not in seen else None)
            seen.add(o["outcome"])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("hydraulic conductivity k [m/s]")
        ax.set_title("%s%s" % (model, " (Kf = Ew, waterStrain pores)" if model == "measurementSphere" else
                                " (couplingInterval 10)"), fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.margins(0.12)
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=4)
    axes[0].set_ylabel("fluid bulk modulus Kf [Pa]")
    fig.suptitle("stability, undrained shear of test 4 (475 balls) to %g %%: outcome per run" %
                 (100*st.S["stabStrain"]), fontsize=9)
    files["stabilityMap"] = os.path.join(out, "stabilityMap.png")
    studyLib.saveFigure(fig, files["stabilityMap"], dpi=130)
    plt.close(fig)
    files["stabilityTimeStep"] = stabilityTimeStepFigure(plt, st, stab, os.path.join(out, "stabilityTimeStep.png"))
    # specimen size
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
    for model, (m, col) in style.items():
        sel = [r for r in size if r["model"] == model and r.get("runs")]
        if not sel:
            continue
        N = [r["N"] for r in sel]
        axes[0].plot(N, [r["cpu"] for r in sel], m + "-", color=col, label=model + ", shear CPU time")
        axes[0].plot(N, [r["wall"] for r in sel], m + "--", color=col, mfc="none", label=model + ", shear wall-clock")
        axes[0].plot(N, [r["specimenCpu"] for r in sel], m + ":", color=col, ms=4,
                     label=model + ", generation + consolidation CPU")
        axes[1].plot(N, [r["peakUSpread"] for r in sel], m + "-", color=col, label=model + ", peak u")
        axes[1].plot(N, [r["peakTSpread"] for r in sel], m + "--", color=col, mfc="none", label=model + ", peak t")
    axes[0].set_xscale("log")
    axes[0].set_yscale("log")
    axes[0].set_xlabel("balls N")
    axes[0].set_ylabel("time per run [s]")
    axes[1].set_xscale("log")
    axes[1].set_xlabel("balls N")
    axes[1].set_ylabel("spread over the specimens [kPa] (sample std)")
    for ax in axes:
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    fig.suptitle("specimen size: cost and spread of peak u and t across seeds, shear to %g %%"
                 % (100*st.S["sizeStrain"]), fontsize=9)
    files["specimenSize"] = os.path.join(out, "specimenSize.png")
    studyLib.saveFigure(fig, files["specimenSize"], dpi=130)
    plt.close(fig)
    return files


def stabilityTimeStepFigure(plt, st, stab, path):
    """The time-step axis: per coupling (rows) and conductivity (columns) the
    outcome against the deltaT factor and Kf; the solver's refusal limit
    (0.5 x the critical step) as a line."""
    ks = st.S["stabDtK"]
    fig, axes = plt.subplots(2, len(ks), figsize=(max(8.5, 4.6*len(ks) + 1.5), 7.4), squeeze=False, sharex=True,
                             sharey=True)
    for i, model in enumerate(("meshDarcy", "measurementSphere")):
        for j, k in enumerate(ks):
            ax = axes[i][j]
            seen = set()
            for o in stab:
                if o["model"] != model or o["k"] != k:
                    continue
                m, col = OUTCOME_STYLE.get(o["outcome"], ("?", "k"))
                ax.plot(o["dtFactor"], o["Kf"], m, color=col, ms=10,
                        label=o["outcome"] if o["outcome"] not in seen else None)
                seen.add(o["outcome"])
            lim = refusalFactor(stab)
            if lim:
                ax.axvline(lim, color="k", ls=":", lw=1, label="solver's limit 0.5 x critical step")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.grid(alpha=0.3, which="both")
            ax.margins(0.15)
            ax.set_title("%s, k = %g m/s" % (model, k), fontsize=9)
            ax.legend(fontsize=6, loc="best")
            if i == 1:
                ax.set_xlabel("deltaT / the tutorial's 6e-6 s")
            if j == 0:
                ax.set_ylabel("fluid bulk modulus Kf [Pa]")
    fig.suptitle("stability against the DEM time step (forced beyond the solver's limit),\ntest 4 (475 balls), "
                 "shear to %g %%" % (100*st.S["stabStrain"]), fontsize=9)
    studyLib.saveFigure(fig, path, dpi=130)
    plt.close(fig)
    return path


def timeStepConclusions(st, stab):
    """The time-step axis in words, from the outcomes: per coupling and k, the
    largest deltaT factor stable at every Kf and the first one that is not."""
    L = ["### The time-step axis\n", "![time step](stabilityTimeStep.png)\n",
         "deltaT × %s of the tutorial's 6e-6 s (the runs above at factor 1) at k = %s m/s, every Kf; "
         "`forceTimeStep yes` beyond factor 1, so that a step above the solver's limit (it refuses deltaT > "
         "0.5 × the critical step sqrt(m_min/k_max), damping included, unless forced: factor %s here) is run "
         "and its outcome seen; the couplings' own limits stay (meshDarcy lowers the step to its stable coupling "
         "step, whose estimate includes the contacts, unless `forceCouplingInterval`; the measurement spheres "
         "refuse a step beyond their water spring's limit): what a user who sets deltaT gets. Columns "
         "`deltaT / critical step` (the log's `DEM time step` line) and `used / critical` (the step the run "
         "took).\n"
         % (", ".join(g(f) for f in st.S["stabDt"]), ", ".join(g(k) for k in st.S["stabDtK"]),
            g(refusalFactor(stab))), ""]
    for model in ("meshDarcy", "measurementSphere"):
        for k in st.S["stabDtK"]:
            sel = [o for o in stab if o["model"] == model and o["k"] == k and o["outcome"] != "not run"]
            parts = []
            for kf in sorted({o["Kf"] for o in sel}):
                runs = sorted([o for o in sel if o["Kf"] == kf], key=lambda o: o["dtFactor"])
                bad = [o for o in runs if o["outcome"] != "stable"]
                good = [o["dtFactor"] for o in runs if not bad or o["dtFactor"] < bad[0]["dtFactor"]]
                parts.append("Kf %s: %s%s" % (
                    g(kf), "stable to × %s" % g(max(good)) if good else "not stable at × %s" % g(runs[0]["dtFactor"]),
                    "" if not bad else ", × %s %s (requested %s critical steps, used %s)" % (
                        g(bad[0]["dtFactor"]), bad[0]["outcome"], g(bad[0].get("dtOverCritical")),
                        g(bad[0].get("usedOverCritical")))))
            if len({o["dtFactor"] for o in sel}) > 1:
                L.append("- %s, k = %s m/s: %s." % (model, g(k), "; ".join(parts)))
    lowered = [o for o in stab if o["model"] == "meshDarcy" and o["dtFactor"] > 1 and o.get("usedOverCritical")
               and o["usedOverCritical"] < 0.999*o["dtOverCritical"]]
    if lowered:
        L.append("- meshDarcy lowered the forced step itself in %d of %d runs of the axis (used %s–%s critical "
                 "steps against the %s–%s requested): its stable coupling step bounds the DEM step, so the "
                 "requested factor does not reach the DEM there." % (
                     len(lowered), len([o for o in stab if o["model"] == "meshDarcy" and o["dtFactor"] > 1]),
                     g(min(o["usedOverCritical"] for o in lowered)), g(max(o["usedOverCritical"] for o in lowered)),
                     g(min(o["dtOverCritical"] for o in lowered)), g(max(o["dtOverCritical"] for o in lowered))))
    broke = [o for o in stab if o["dtFactor"] > 1 and o["outcome"] in ("blew up", "NaN", "balls outside",
                                                                      "u beyond bound")]
    if broke:
        L.append("- Why (%d runs of the axis broke): beyond about two critical steps an explicit step cannot "
                 "follow a contact's oscillation (velocity Verlet is stable to 2/ω, damping lowers it): the "
                 "balls gain energy and the neighbour list or the outcome checks catch it. The fix is the step the solver asks for (≤ 0.5 critical "
                 "steps, its refusal without `forceTimeStep`); meshDarcy lowers the step further itself where "
                 "the fluid is stiff, the measurement spheres refuse a step beyond their explicit water-spring "
                 "limit." % len(broke))
    L.append("")
    return L


def refusalFactor(stab):
    """The deltaT factor at which deltaT reaches 0.5 x the critical step (the
    solver refuses beyond it unless forceTimeStep), from a factor-1 run's log."""
    r = [o["dtOverCritical"] for o in stab if o.get("dtOverCritical") and o["dtFactor"] == 1.0]
    return 0.5/r[0] if r else None


def fitExponent(size, model):
    sel = [r for r in size if r["model"] == model and r.get("runs")]
    if len(sel) < 2:
        return float("nan")
    return float(np.polyfit(np.log([r["N"] for r in sel]), np.log([r["cpu"] for r in sel]), 1)[0])


def report(st, out, command, elapsed):
    os.makedirs(out, exist_ok=True)
    S = st.S
    pareto, front, spread = analysePareto(st)
    stab = analyseStability(st)
    size = analyseSize(st)
    parts, bars = costSplit(st)
    files = figures(st, out, pareto, front, spread, stab, size, parts, bars)
    explained = couplingsExplained.section(st, pareto, done, out, g, mdTable, writeDat)
    explained += limits.section(st, st.limits, done, out, g, mdTable, writeDat)
    st.looseSection = liquefaction.section(st, st.loose, done, out, g, mdTable, writeDat)
    st.okadaSection = okadaSize.section(st, st.okada, done, out, g, mdTable, writeDat)
    pcols = ["key", "model", "n", "default", "interval", "deltaT", "cpu", "wall", "errorU", "errorUSpread", "errorT",
             "errorTSpread", "errorUFinal", "errorBalance", "noDifference", "front", "peakU", "peakT", "classes", "classMatch"]
    writeDat(os.path.join(out, "pareto.dat"), pcols, pareto,
             "speed against error: per variant the mean over n specimens (cpu, wall [s] of the shear; errors over "
             "the reference's peak; noDifference: both errors below the spread between specimens)")
    writeDat(os.path.join(out, "paretoFront.dat"), ["key", "cpu", "error", "errorU", "errorT"], front,
             "Pareto front of (CPU time, max(errorU, errorT))")
    ccols = ["model", "N", "runs"] + parts
    crow = [dict(model=b["model"], N=b["N"], runs=b["runs"], **b["parts"]) for b in bars]
    writeDat(os.path.join(out, "costSplit.dat"), ccols, crow, "timers per DEM step [s] (total / steps), mean over runs")
    scols = ["model", "Kf", "k", "dtFactor", "dtOverCritical", "usedOverCritical", "outcome", "interval", "deltaT", "cpu", "detail"]
    writeDat(os.path.join(out, "stability.dat"), scols, stab, "stability map: outcome per run")
    zcols = ["model", "N", "runs", "e0", "e0Spread", "cpu", "wall", "specimenCpu", "specimenCpuMax", "specimenWall",
             "peakU", "peakUSpread", "peakT", "peakTSpread", "finalU", "finalUSpread", "phi", "phiSpread", "tss",
             "tssSpread", "inertial", "classes"]
    writeDat(os.path.join(out, "specimenSize.dat"), zcols, size, "specimen size: means and spreads over the seeds [kPa, s]")
    ens = [c for c in st.pareto["reference"] if done(c)]
    if ens:
        rows, stats, cv = seedEnsemble.ensemble(ens, S["strain"])
        seedEnsemble.writeTable(os.path.join(out, "ensembleReference.dat"), rows, stats, cv,
                                "seed ensemble of the reference run (%s)" % st.reference.label)
    readme(st, out, command, time.time() - st.t0, pareto, front, spread, stab, size, parts, bars, files, explained)


def gitInfo():
    def git(*a):
        try:
            return subprocess.run(["git", "-C", studyLib.REPO] + list(a), capture_output=True, text=True).stdout
        except OSError:
            return ""
    commit = git("rev-parse", "--short", "HEAD").strip()
    dirty = [l for l in git("status", "--porcelain", "--untracked-files=no").splitlines()
             if "doc/studies/" not in l]
    return commit + (" (with uncommitted changes: %s)" % ", ".join(l[3:] for l in dirty) if dirty else "")


def solverNote():
    """Which poroDemFoam ran: $STUDIES_SOLVER_NOTE if set, else its path and
    the commit of the checkout it was built in (if a git checkout)."""
    path = subprocess.run(["which", "poroDemFoam"], capture_output=True, text=True).stdout.strip()
    note = os.environ.get("STUDIES_SOLVER_NOTE")
    if note:
        return "`%s` (%s)" % (path, note)
    root = path.split("/platforms/")[0] if "/platforms/" in path else ""
    c = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"], capture_output=True,
                       text=True).stdout.strip() if root else ""
    return "`%s`%s" % (path, " (checkout %s at %s; the build may differ from that commit if it was not rebuilt)"
                       % (root, c) if c else "")


def machine():
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        model = [l.split(":", 1)[1].strip() for l in out.splitlines() if l.startswith("Model name")]
        cpus = [l.split(":", 1)[1].strip() for l in out.splitlines() if l.startswith("CPU(s)")]
        m = "%s, %s CPU(s)" % (model[0] if model else platform.processor(), cpus[0] if cpus else os.cpu_count())
    except OSError:
        m = "%s, %d CPU(s)" % (platform.processor(), os.cpu_count())
    load = os.getloadavg()
    return m + "; load average at the end %.1f / %.1f / %.1f (1/5/15 min)" % load


def readme(st, out, command, elapsed, pareto, front, spread, stab, size, parts, bars, files, explained):
    S = st.S
    name = st.name
    L = []
    L.append("# Studies: speed against error, cost, stability, specimen size (issue 19)\n")
    L.append("Generated by `%s` — do not edit by hand; rerun it.\n" % command)
    L.append("- set: **%s**%s" % (name, " (the reduced set: small strains, few seeds, coarse sweeps)" if name != "full" else ""))
    L.append("- commit: `%s`" % gitInfo())
    L.append("- date: %s" % datetime.datetime.now().strftime("%Y-%m-%d %H:%M"))
    L.append("- machine: %s" % machine())
    walls = [info(r.case)["wall"] for r in st.runs if r.done()]
    L.append("- command: `%s`; its %d runs took %s wall-clock in all (one solver at a time; sum over the runs, "
             "whichever invocation ran them), %s CPU; this invocation %s, the report included"
             % (command, len(walls), studyLib.hms(sum(walls)),
                studyLib.hms(sum(info(r.case)["cpu"] for r in st.runs if r.done())), studyLib.hms(elapsed)))
    L.append("- solver: %s\n" % solverNote())
    L.append("All runs shear specimens of the paper's test 4 (tutorials/undrainedTriaxial: packed e 0.87, 20 kPa, "
             "Kf = 2.1e6 Pa, k = 1e-3 m/s, undrained) generated and consolidated once per seed "
             "(seeds %s) and sheared from the consolidated state, so every variant shears the same specimens. "
             "Times: CPU time (user + system) of the solver process, which on this shared machine is the robust "
             "measure (wall-clock grows with the other workers' load); the wall-clock of the shear stage is in "
             "the tables beside it.\n" % ", ".join(map(str, S["seeds"])))
    # 1/2 Pareto
    L.append("## Speed against error\n")
    L.append("![Pareto](pareto.png)\n")
    L.append("Reference: **%s**, on each specimen; error = RMS difference of u(eps_a) and of t(eps_a) over 0–%g %% "
             "axial strain, over the reference's peak, mean (± sample std) over the %d specimens "
             "(`curveError.py`). Spread between specimens (the error of one specimen's reference against "
             "another's, mean over pairs): u %s, t %s; a variant whose errors are both below it is marked "
             "\"no difference\" (issue 19, section 1). Chaos floor (the default meshDarcy run against a copy "
             "with deltaT × 0.9999, a perturbation that changes nothing but the trajectory): u %s, t %s. "
             "`interval`: DEM steps per fluid step the run used (meshDarcy lowers "
             "couplingInterval to its stable estimate). `balance`: RMS(u − Kf (e0/e − 1)) over its peak, "
             "the closed specimen's exact volume balance. `class as the reference's`: on how many specimens the "
             "summary's class equals the reference run's. Table: `pareto.dat`; front: `paretoFront.dat`.\n"
             % (st.reference.label, 100*S["strain"], len(S["seeds"]), g(spread["errorU"]), g(spread["errorT"]),
                g(spread["chaosU"]), g(spread["chaosT"])))
    L.append(mdTable(["label", "default", "interval", "deltaT", "cpu", "wall", "errorU", "errorT", "errorUFinal", "errorBalance",
                      "noDifference", "front", "peakU", "peakT", "classMatch"],
                     ["variant", "default", "interval", "DEM step [s]", "CPU [s]", "wall [s]", "error u", "error t", "error final u",
                      "balance", "no difference", "Pareto front", "peak u [kPa]", "peak t [kPa]", "class as the reference's"],
                     [r for r in pareto if r["n"]],
                     {"errorU": lambda r: "%s ± %s" % (g(r["errorU"]), g(r["errorUSpread"])),
                      "errorT": lambda r: "%s ± %s" % (g(r["errorT"]), g(r["errorTSpread"]))}))
    L.append("\nPareto front (CPU time against max(error u, error t), cheapest first):\n")
    L.append(mdTable(["label", "cpu", "errorU", "errorT"], ["variant", "CPU [s]", "error u", "error t"], front))
    L.append("\n![curves](curves.png)\n")
    # conclusions from the numbers
    L.append("**What the table says** (computed from it):\n")
    md = [r for r in pareto if r["n"] and r["model"] == "meshDarcy" and r["key"] != "reference"
          and not r["key"].startswith("floor-")]
    msr = [r for r in pareto if r["n"] and r["model"] == "measurementSphere"]
    ref = [r for r in pareto if r["key"] == "reference" and r["n"]]
    if md:
        nd = [r for r in md if r["noDifference"]]
        if nd:
            c = min(nd, key=lambda r: r["cpu"])
            L.append("- The cheapest meshDarcy setting whose errors are within the spread between specimens is "
                     "*%s* (CPU %.1f s%s); at that size of difference the setting does not matter, the specimen does."
                     % (c["label"], c["cpu"], (", the reference %.1f s" % ref[0]["cpu"]) if ref else ""))
        big = [r for r in md if not r["noDifference"]]
        if big:
            L.append("- meshDarcy settings with an error beyond the spread between specimens: " +
                     "; ".join("*%s* (u %s, t %s)" % (r["label"], g(r["errorU"]), g(r["errorT"])) for r in big) + ".")
    if msr:
        L.append("- measurementSphere against the meshDarcy reference: error of u %s–%s, of t %s–%s; its peak u "
                 "%s–%s kPa against the reference's %s kPa: the two couplings disagree by far more than the "
                 "spread between specimens (why: the next section)."
                 % (g(min(r["errorU"] for r in msr)), g(max(r["errorU"] for r in msr)),
                    g(min(r["errorT"] for r in msr)), g(max(r["errorT"] for r in msr)),
                    g(min(r["peakU"] for r in msr)), g(max(r["peakU"] for r in msr)),
                    g(ref[0]["peakU"]) if ref else "?"))
    if md and math.isfinite(spread["chaosU"]):
        below = [r for r in md if r["errorU"] <= 2*spread["chaosU"] and r["errorT"] <= 2*spread["chaosT"]
                 and st.pareto[r["key"]] != st.pareto["reference"]]
        L.append("- Chaos: %d of the %d meshDarcy settings differ from the reference by at most twice the chaos "
                 "floor (%s); at this strain range their errors are mostly the divergence of the trajectory, not "
                 "a systematic effect of the setting." % (len(below), len([r for r in md if st.pareto[r["key"]] !=
                                                                         st.pareto["reference"]]), ", ".join(
                     "*%s*" % r["label"] for r in below) or "none"))
    lowered = [r for r in md if r.get("deltaT") and r["deltaT"] != "6e-06"]
    if lowered:
        L.append("- The solver lowered the DEM step (and couplingInterval) for " + "; ".join(
            "*%s* (DEM step %s s, interval %s; CPU %.1f s)" % (r["label"], r["deltaT"], r["interval"], r["cpu"])
            for r in lowered) + ": cells smaller than the balls make the fluid stiffer (the log's `meshDarcy: "
            "stable coupling step` line), so a finer mesh costs far more than its cell count.")
    if ref:
        L.append("- The closed specimen's exact balance u = Kf (e0/e − 1): the reference run is within %s of its "
                 "peak (RMS)." % g(ref[0]["errorBalance"]))
    L.append("")
    L += explained
    # cost split
    L.append("## Cost of one step, by part\n")
    L.append("![cost split](costSplit.png)\n")
    L.append("The code's timers (`timing yes;` in constant/demProperties: postProcessing/timing/<t>/timing.dat), "
             "totals over the shear divided by its DEM steps, mean over the specimens; meshDarcy's fluid update "
             "(every couplingInterval steps) is split into its four timers. The measurement spheres' update is "
             "timed inside `step.couplingForces`. Table (s per step): `costSplit.dat`.\n")
    crow = []
    for b in bars:
        d = {"label": b["label"].replace("\n", ", ")}
        tot = sum(b["parts"].values())
        d["total"] = "%.3g" % (1e6*tot)
        for p in parts:
            d[p] = "%.3g" % (1e6*b["parts"][p])
        crow.append(d)
    L.append(mdTable(["label", "total"] + parts, ["run", "total [us/step]"] + [PART_LABELS[p] for p in parts], crow))
    L.append("")
    # stability
    L.append("## Stability map\n")
    L.append("![stability](stabilityMap.png)\n")
    L.append("Seed %d, shear to %g %% axial strain from the consolidated state, Kf (transportProperties "
             "fluidBulkModulus; for the measurement spheres Ew = Kf, `waterStrain pores`, which is what "
             "`sphereModulus` is under `waterStrain sphere`) × k (permeability). Outcome: **refused** (the "
             "solver stopped at start-up with a message), **NaN**, **u beyond bound** (|u| > %g kPa = 5 σ3), "
             "**balls outside** (a ball centre beyond the walls at the last state), **sigma3 off** (total σ3 "
             "beyond 20 kPa ± %d %% after the first tenth of the run), **blew up** (the solver stopped: balls "
             "moved further in a step than the neighbour list allows, an unstable DEM step), **too slow** (stopped after %d s: the stiff "
             "fluid's step limits), **stable** otherwise. Table: `stability.dat`.\n"
             % (S["seeds"][0], 100*S["stabStrain"], U_BOUND/1e3, int(100*SIGMA3_TOL), S["stabTimeout"]))
    L.append(mdTable(["model", "Kf", "k", "dtFactor", "dtOverCritical", "usedOverCritical", "outcome", "interval",
                      "deltaT", "cpu", "detail"],
                     ["coupling", "Kf [Pa]", "k [m/s]", "deltaT factor", "deltaT / critical step", "used / critical",
                      "outcome",
                      "interval used", "DEM step used [s]", "CPU [s]", "detail"],
                     [dict(o, detail=o["detail"] if len(o["detail"]) < 300 else o["detail"][:300] + " …")
                      for o in stab]))
    counts = {}
    for o in stab:
        counts.setdefault(o["model"], {}).setdefault(o["outcome"], 0)
        counts[o["model"]][o["outcome"]] += 1
    L.append("\n" + "; ".join("%s: %s" % (m, ", ".join("%d %s" % (n, k) for k, n in c.items()))
                              for m, c in counts.items()) + ".\n")
    bad = [o for o in stab if o["outcome"] != "stable"]
    if bad:
        L.append("Not stable: " + "; ".join("%s Kf %s k %s%s: %s" % (o["model"], g(o["Kf"]), g(o["k"]), "" if
                                                                     o["dtFactor"] == 1.0 else " deltaT × %g" %
                                                                     o["dtFactor"], o["outcome"])
                                            for o in bad) + ".\n")
    L += timeStepConclusions(st, stab)
    stiff = sorted({(o["Kf"], o["deltaT"], o["interval"]) for o in stab
                    if o["model"] == "meshDarcy" and o.get("deltaT") and o["dtFactor"] == 1.0
                    and o["deltaT"] < 6e-6 - 1e-12})
    for kf, dt, n in stiff:
        L.append("meshDarcy at Kf = %s Pa ran with the DEM step lowered to %.3g s and couplingInterval %s "
                 "(the solver's own limits for the stiff fluid)." % (g(kf), dt, n))
    L.append("")
    L += st.looseSection
    # size
    L.append("## Specimen size\n")
    L.append("![specimen size](specimenSize.png)\n")
    L.append("Sizes made by `benchmarks/coupledStep/deriveCase.py` (the tutorial with smaller balls in the same "
             "cell: kn, ks ∝ d, kr ∝ d³, etaR ∝ d⁴, deltaT ∝ d, axialRate ∝ 1/d, so the same strain is the "
             "same number of steps and the inertial number is the tutorial's; mesh refined with N; "
             "consolidation tolerance 5 %% for the scaled sizes, as the benchmark), meshDarcy couplingInterval "
             "10, shear to %g %%; peak and final u, t over that range. Table: `specimenSize.dat`.\n"
             % (100*S["sizeStrain"]))
    L.append(mdTable(["model", "N", "runs", "e0", "cpu", "wall", "specimenCpu", "specimenWall", "peakU", "peakUSpread",
                      "peakT", "peakTSpread", "phi", "tss", "inertial", "classes"],
                     ["coupling", "N", "seeds", "e0 (mean)", "shear CPU [s]", "shear wall [s]",
                      "generation + consolidation CPU [s]", "its wall [s]", "peak u [kPa]", "spread", "peak t [kPa]",
                      "spread", "peak φ′ [°]", "steady-state t [kPa]", "inertial number (max)", "classes"], size,
                     {"phi": lambda r: "%s ± %s" % (g(r.get("phi")), g(r.get("phiSpread"))),
                      "tss": lambda r: "%s ± %s" % (g(r.get("tss")), g(r.get("tssSpread"))),
                      "inertial": lambda r: "%.2g" % r["inertial"] if r.get("runs") else "—"}))
    sz = [r for r in size if r.get("runs")]
    if len(sz) > 1:
        L.append("\nThe consolidated void ratio is not the same at every N (mean e0 %s): the scaled specimens "
                 "creep denser in consolidation (benchmarks/coupledStep/README.md), so this figure mixes the size "
                 "with the density." % ", ".join("%s at N = %d" % (g(r["e0"]), r["N"]) for r in sz))
    for model in S["sizeCouplings"]:
        ex = fitExponent(size, model)
        if math.isfinite(ex):
            L.append("\n%s: shear CPU time ∝ N^%.2f (fit over %s)." % (model, ex, ", ".join(
                str(r["N"]) for r in size if r["model"] == model and r.get("runs"))))
    if sz:
        big = max(sz, key=lambda r: r["N"])
        imax = max(r["inertial"] for r in sz)
        L.append("\nThe largest specimen (N = %d): generation + drained consolidation %s CPU (the slowest of its "
                 "%d seeds %s), %s wall-clock on this machine; the shear's largest inertial number before "
                 "liquefaction over all sizes %.2g (%s 1e-3)." % (
                     big["N"], studyLib.hms(big["specimenCpu"]), big["runs"], studyLib.hms(big["specimenCpuMax"]),
                     studyLib.hms(big["specimenWall"]), imax, "below" if imax < 1e-3 else "NOT below"))
    L.append("")
    L += st.okadaSection
    L.append(NOT_COVERED[name] if name in NOT_COVERED else NOT_COVERED["quick"])
    L.append("\n## Tools\n")
    L.append(TOOLS)
    with open(os.path.join(out, "README.md"), "w") as f:
        f.write("\n".join(L) + "\n")


NOT_COVERED = {
    "quick": """## What this set does not cover (issue 19)

This is the quick set: every figure, but coarse. Not covered here, left to
the full set (`cases/studies/Allrun`, same scripts, larger parameters) or to
later work:
- **Strain range.** The quick set shears to 1 % (the size study to 0.5 %,
  the stability map to 0.2 %); the issue's errors are over 0–10 %, with the
  error of the final u and of the class. At 1 % no class is reached, so the
  class column (`classes`) is only the summary's guess of a short run.
- **Reference.** The quick reference is the tutorial's mesh at
  couplingInterval 1; the full set's is the finer mesh (×2, 3840 cells) at
  couplingInterval 1 (whose cells, smaller than the balls, make the solver
  lower the DEM step and the interval itself: the quick table's mesh ×2
  row). Neither varies the DEM step on purpose. The refined mesh runs on
  one specimen only in the quick set (it costs ~25 times the default), so
  its row has no spread. Only test 4 (not tests 2
  and 8), no Terzaghi or Skempton-B errors in this summary (those are
  checked by tutorials/terzaghi and tutorials/skemptonB).
- **Sweeps.** Quick: meshDarcy couplingInterval 1, 2, 5, 10, 20 and the mesh
  ×0.5 and ×2; measurementSphere couplingInterval 1, 10, radiusRatio 1.5, 3
  and the readings of section 5 (poreForces, strainMeasure, waterStrain,
  volumeBalance, wallElements).
  The full set adds couplingInterval 50, the mapping options (cellCentre,
  subParticle, kernel support 1 and 3), deltaT × 0.5, measurementSphere
  intervals 2, 5 (measurementSphere couplingInterval 20 is refused by the
  solver at Kf = 2.1e6 Pa: deltaT × interval beyond the spheres' explicit
  water-spring limit, 4.3e-6 s per DEM step at interval 20). A mesh of four ball diameters and "the coarsest mesh that
  still works" are not searched for.
- **Specimen size.** Quick: meshDarcy at 475 and 4000 balls, 3 seeds, to
  0.5 %; the measurement spheres in the okada2007 set-up (tests 4, 8, 14) at
  the paper's size on 2 seeds and at 4000 balls on 1, to 0.5 %. The issue's
  N ≈ 20 000–30 000, 5/5/3 specimens (5/5 for okada2007), the classes, peak
  φ′ and steady-state t of a shear to 10 % and "from which N the class no
  longer depends on the specimen" need the full set (hours; its size
  section alone: `-sections size`).
- **Stability.** Kf × k at the tutorial's DEM step, and the time-step axis
  (deltaT × 1.5, 3, 8, forced past the solver's refusal) at k = 1e-4 m/s
  only; the full set has deltaT × 0.5, 1.5, 2, 4, 8 at k = 1e-7, 1e-3 and 1 m/s. The
  default pressureInterpolation (cellPoint: the Kf 2.1e9, k 1e-7 point
  drifts; the limits section runs it with `kernel`). The limits (stiff
  water against constantVolume, drained plates against drained) run to
  0.3 % only. The explicit limit of measurementSphere is mapped only as far
  as these points go.
- **The loose test.** Quick: 2 seeds (full: 3) to 10 %, with and without
  the rolling restraint in the shear; the specimen is the tutorial's at
  test 1's packed e, not test 1 of cases/okada2007 itself (its coupling is
  measurementSphere; the drained re-consolidation of tests 9-14 before a
  shear without the restraint is not run).
- **Section 5** (why the couplings differ) runs one reading at a time at
  1 % strain on 3 specimens, where the effect of a reading on peak u is
  measurable; its effect on the class and the steady state (10 %) needs the
  full set.
- **Chaos.** At 1 % most meshDarcy settings differ from the reference by
  about as much as the default differs from a copy of itself with deltaT ×
  0.9999 (the chaos floor): to separate a setting's systematic effect from
  the divergence of the trajectory needs more specimens or the ensemble
  mean curves compared (`seedEnsemble.py`), not single runs.
- **Wall-clock.** On a machine shared with other workers wall-clock is
  about twice the CPU time and varies; the figures plot CPU time. The
  timers of the cost split are wall-clock (the code's), so they carry the
  load too.
""",
}

TOOLS = """- `cases/studies/Allrun [-quick] [-work DIR] [-out DIR] [-only run|report]
  [-sections a,b]`: runs the set (resumable: a run is finished when its
  `study.done` exists, written only after success; a failed run is reported
  and the others go on; `-sections` runs only those sections, of pareto,
  stability, limits, liquefaction, size, and their specimens), then writes
  this report from every finished run.
- `cases/studies/seedEnsemble.py run <case> -k K` (any generated-specimen
  case, e.g. `tutorials/undrainedTriaxial`, `cases/okada2007/test04`) or
  `seedEnsemble.py stats <cases...>`: a case on K seeds, the mean and
  spread of u(eps_a), t(eps_a), peak u, final u and the class in one table
  (`ensembleReference.dat` here: the reference's).
- `cases/studies/curveError.py <reference> <case> [--to 0.10]`: RMS
  difference of u(eps_a) and t(eps_a) over a strain range, over the
  reference's peak, and of the final u; the classes.
"""


# -sections: what each run belongs to (issue 19's sections 2 and 5: pareto;
# 3: size, with the okada2007 runs; 4: stability, limits, liquefaction)
SECTIONS = ("pareto", "stability", "limits", "liquefaction", "size")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-quick", action="store_true")
    ap.add_argument("-full", action="store_true", help="the full set (the default)")
    ap.add_argument("-tiny", action="store_true")
    ap.add_argument("-work")
    ap.add_argument("-out")
    ap.add_argument("-only", choices=("run", "report"))
    ap.add_argument("-clean", action="store_true", help="remove the work directory first (no resuming)")
    ap.add_argument("-sections", help="run only these sections (comma-separated: %s) and the specimens they "
                    "need; the report covers every finished run" % ",".join(SECTIONS))
    a = ap.parse_args()
    sections = [s for s in (a.sections or "").split(",") if s]
    bad = [s for s in sections if s not in SECTIONS]
    if bad:
        ap.error("unknown section(s) %s; the sections: %s" % (", ".join(bad), ", ".join(SECTIONS)))
    name = "tiny" if a.tiny else "quick" if a.quick else "full"
    work = os.path.abspath(a.work or os.path.join(studyLib.REPO, "build", "studies", name))
    out = os.path.abspath(a.out or (os.path.join(work, "report") if name == "tiny"
                                    else os.path.join(studyLib.REPO, "doc", "studies")))
    if a.clean and os.path.isdir(work):
        import shutil
        shutil.rmtree(work)
    st = Study(name, SETS[name], work)
    st.plan()
    runs = st.selected(sections)
    t0 = st.t0 = time.time()
    ok = True
    if a.only != "report":
        ok = studyLib.Runner(runs).go()
    elapsed = time.time() - t0
    command = "cases/studies/Allrun" + ("" if name == "full" else " -" + name) + \
        (" -sections " + ",".join(sections) if sections else "")
    if a.only != "run":
        report(st, out, command, elapsed)
        need = ["README.md", "pareto.png", "pareto.dat", "paretoFront.dat", "costSplit.png", "costSplit.dat",
                "couplings.png", "couplings.dat", "limits.png", "limits.dat",
                "stabilityMap.png", "stabilityTimeStep.png", "stability.dat", "specimenSize.png", "specimenSize.dat",
                "liquefaction.png", "liquefaction.dat", "okadaSize.png", "okadaSize.dat"]
        missing = [f for f in need if not os.path.isfile(os.path.join(out, f))]
        if missing and sections:    # a partial set: the other sections' files come with their runs
            print("studies: no report files yet for the sections not run: " + ", ".join(missing))
        elif missing:
            print("studies: report files missing: " + ", ".join(missing))
            ok = False
        print("studies: wrote %s (README.md, *.dat, *.png)" % out)
    print("studies: %s set, %d runs, %s wall-clock%s" % (name, len(runs), studyLib.hms(time.time() - t0),
                                                        "" if ok else ", some runs FAILED (above)"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
