#!/usr/bin/python3
"""The figures of benchmarks/coupledStep/Allrun: report.py <work> <balls> ...

Reads, per size N, <work>/N<N>/{consolidated,dry,interval1,interval10}
(logs, summaries, timers) and prints `name: value unit` lines (Allrun's
header lists them).
"""
import glob
import re
import sys

PARTS = ["meshMotion", "mapping", "solve", "forces"]


def read(path):
    with open(path) as f:
        return f.read()


def number(pattern, text, what):
    m = re.search(pattern, text)
    if not m:
        sys.exit("coupledStep: no %s (%s)" % (what, pattern))
    return m.group(1)


def timers(case):
    files = glob.glob(case + "/postProcessing/timing/*/timing.dat")
    if len(files) != 1:
        sys.exit("coupledStep: expected one timing.dat in %s, found %d" % (case, len(files)))
    d = {}
    for line in open(files[0]):
        m = re.match(r"(\S+): (\S+)", line)
        if m:
            d[m.group(1)] = float(m.group(2))
    return d


def shear(case):
    """(wall-clock of the shear stage [s], shear steps, DEM steps per fluid step)"""
    wall = float(number(r"wallClockShear\s+(\S+);", read(case + "/postProcessing/triaxial/summary"), "wallClockShear"))
    steps = int(timers(case)["step.integration.calls"])
    m = re.search(r"meshDarcy: fluid step \S+ s = (\d+) DEM steps", read(case + "/log.poroDemFoam"))
    return wall, steps, int(m.group(1)) if m else 0


def cpu(case):
    """user + system CPU time of the run [s]"""
    user, system = read(case + "/cpuTime").split()
    return float(user) + float(system)


def cpu_step(case):
    """CPU time per shear step: the run less its one-step copy (start-up, end), over the steps between"""
    steps = int(timers(case)["step.integration.calls"])
    steps0 = int(timers(case + ".start")["step.integration.calls"])
    return (cpu(case) - cpu(case + ".start"))/(steps - steps0)


def size(work, n):
    base = "%s/N%s" % (work, n)
    log = read(base + "/consolidated/log.poroDemFoam")
    balls = int(number(r"Specimen: (\d+) balls", log, "ball count"))
    cells = int(number(r"meshDarcy: (\d+) cells", log, "cell count"))
    e0 = float(number(r"consolidated: e0 = (\S+)", log, "e0"))
    m = re.search(r"stage finished at t = (\S+) s after (\S+) s wall-clock", log)
    tc, wc = float(m.group(1)), float(m.group(2))
    dt = float(number(r"DEM time step (\S+) s", log, "DEM step"))
    total = float(read(base + "/consolidated/wallClock"))
    (wd, nd, _), (w1, n1, m1), (w10, n10, m10) = (shear(base + "/" + r) for r in ("dry", "interval1", "interval10"))
    if m1 != 1 or m10 < 2:
        sys.exit("coupledStep: N%s: the coupled runs used %d and %d DEM steps per fluid step "
                 "(the stability limits lowered couplingInterval?)" % (n, m1, m10))
    dry, s1, s10 = wd/nd, w1/n1, w10/n10
    update = (s1 - s10)/(1 - 1.0/m10)          # issue 17: from the two coupled runs
    dem = s1 - update
    t1 = timers(base + "/interval1")
    p = "N%s." % n
    out = [(p + "balls", balls, ""), (p + "cells", cells, ""), (p + "deltaT", dt, "s"),
           (p + "e0", e0, "(consolidated void ratio)"),
           (p + "generation", total - wc, "s wall-clock (generation and start-up)"),
           (p + "consolidationSteps", int(round(tc/dt)), ""),
           (p + "consolidation", wc, "s wall-clock"),
           (p + "shearSteps", n1, "(dry %d, interval10 %d)" % (nd, n10)),
           (p + "dry.wallClock", wd, "s"), (p + "interval1.wallClock", w1, "s"), (p + "interval10.wallClock", w10, "s"),
           (p + "dryStep", dry, "s"), (p + "coupledStep1", s1, "s"), (p + "coupledStep10", s10, "s"),
           (p + "fluidUpdate", update, "s"), (p + "demPart", dem, "s")]
    # the DEM part from the timers: the step's parts but the coupling's update
    demTimed = sum(v for k, v in t1.items() if k.startswith("step.") and k.endswith(".perCall")
                   and k != "step.couplingUpdate.perCall")
    out.append((p + "demPart.timed", demTimed, "s (timers of the couplingInterval 1 run)"))
    # CPU time (robust against other processes on the machine's cores)
    cd, c1, c10 = (cpu_step(base + "/" + r) for r in ("dry", "interval1", "interval10"))
    cu = (c1 - c10)/(1 - 1.0/m10)
    out += [(p + "cpu.dryStep", cd, "s"), (p + "cpu.coupledStep1", c1, "s"), (p + "cpu.coupledStep10", c10, "s"),
            (p + "cpu.fluidUpdate", cu, "s"), (p + "cpu.updateInDryDemSteps", cu/cd, "")]
    part = {q: t1.get("fluidUpdate.%s.perCall" % q, 0.0) for q in PARTS}
    for q in PARTS:
        out.append((p + "fluidUpdate.%s.perCall" % q, part[q], "s"))
    timed = sum(part.values())
    out += [(p + "fluidUpdate.timed", timed, "s"),
            (p + "updateInDemSteps", update/dem, "(target <= 2)"),
            (p + "ratio1", s1/dry, "(coupled/dry at couplingInterval 1, target <= 3)"),
            (p + "ratio10", s10/dry, "(coupled/dry at couplingInterval %d, target <= 1.2)" % m10),
            (p + "dryStep.perParticle", dry/balls, "s"),
            (p + "demPart.perParticle", dem/balls, "s"),
            (p + "fluidUpdate.perParticle", update/balls, "s"),
            (p + "fluidUpdate.timed.perParticle", timed/balls, "s"),
            (p + "fluidUpdate.perCell", update/cells, "s"),
            (p + "cpu.dryStep.perParticle", cd/balls, "s"),
            (p + "cpu.fluidUpdate.perParticle", cu/balls, "s")]
    for q in PARTS:
        out.append((p + "fluidUpdate.%s.perParticle" % q, part[q]/balls, "s"))
    if n == "475":
        out += [(p + "yadeReference", 3.7e-4, "s per coupled step (issue 17, YADE DEM-PFV, not measured here)"),
                (p + "fasterThanYade", 3.7e-4/s1, "(target >= 3)")]
    return out


def main():
    work, sizes = sys.argv[1], sys.argv[2:]
    figures = {}
    for n in sizes:
        out = size(work, n)
        for name, value, unit in out:
            figures[name] = value
            text = "%d" % value if isinstance(value, int) else "%.4g" % value
            print(("%s: %s %s" % (name, text, unit)).rstrip())
    if len(sizes) > 1:
        counts = {n: figures["N%s.balls" % n] for n in sizes}
        small, large = min(sizes, key=counts.get), max(sizes, key=counts.get)
        for f in ["dryStep", "fluidUpdate", "cpu.dryStep", "cpu.fluidUpdate", "fluidUpdate.timed"] + ["fluidUpdate.%s" % q for q in PARTS]:
            a = figures["N%s.%s.perParticle" % (small, f)]
            b = figures["N%s.%s.perParticle" % (large, f)]
            note = " (N%s/N%s per particle%s)" % (large, small, ", target <= 1.5" if f.endswith("fluidUpdate") else "")
            print("scaling.%s.perParticle: %.4g%s" % (f, b/a if a > 0 else float("nan"), note))


if __name__ == "__main__":
    main()
