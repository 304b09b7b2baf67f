"""studyLib: what the study scripts of cases/studies share.

- cases: a specimen generated and consolidated once per (size, seed) from
  tutorials/undrainedTriaxial (scaled by benchmarks/coupledStep/deriveCase.py
  for other sizes), shears from its consolidated state (`particles { type
  state; }`) with one coupling's settings, so that every variant of a study
  shears the same specimen;
- Runner: runs them one at a time, resumable (a run is finished when its
  `study.done` exists, written only after success; a failed run writes
  `study.failed`, is reported and the rest go on), progress lines with the
  step and an ETA, the CPU time of each run (rusage of the solver process);
- triaxial results: the rows of postProcessing/triaxial/0/triaxial.dat, the
  summary, the timers (postProcessing/timing/<t>/timing.dat).

Plain python3 (numpy for the statistics); the solvers from $PATH (source
etc/bashrc of a built checkout first).
"""
import glob
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.realpath(__file__))
REPO = os.path.realpath(os.path.join(HERE, "..", ".."))
TUTORIAL = os.path.join(REPO, "tutorials", "undrainedTriaxial")
DERIVE = os.path.join(REPO, "benchmarks", "coupledStep", "deriveCase.py")
sys.path.insert(0, os.path.join(REPO, "bin", "tools"))
sys.dont_write_bytecode = True
import poroDemResults as results  # noqa: E402

DONE = "study.done"
FAILED = "study.failed"


# ----------------------------------------------------------------------------
# Dictionaries
# ----------------------------------------------------------------------------

def header(location, obj, note="cases/studies"):
    return ("/*--------------------------------*- C++ -*----------------------------------*\\\n"
            "  poroDEM %s (written by cases/studies/studyLib.py)\n"
            "\\*---------------------------------------------------------------------------*/\n"
            "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
            "    location    \"%s\";\n    object      %s;\n}\n\n" % (note, location, obj))


def fmt(value):
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return "%.10g" % value
    return str(value)


def couplingProperties(coupling):
    """constant/couplingProperties of a coupling: a dict with 'model' and its
    Coeffs entries (nested dicts become sub-dictionaries)."""
    def body(d, indent):
        out = ""
        for k, v in d.items():
            if isinstance(v, dict):
                out += "%s%s\n%s{\n%s%s}\n" % (indent, k, indent, body(v, indent + "    "), indent)
            else:
                out += "%s%-20s %s;\n" % (indent, k, fmt(v))
        return out
    model = coupling["model"]
    coeffs = {k: v for k, v in coupling.items() if k not in ("model", "label")}
    text = header("constant", "couplingProperties") + "couplingModel   %s;\n\n" % model
    if model != "none":
        text += "%sCoeffs\n{\n%s}\n" % (model, body(coeffs, "    "))
    return text


def setEntry(path, name, value):
    """Set a `name value;` entry (all occurrences, any dictionary) of a file."""
    with open(path) as f:
        text = f.read()
    pattern = re.compile(r"(^\s*%s\s+)[^;]*;" % re.escape(name), re.M)
    if not pattern.search(text):
        raise RuntimeError("no entry %s in %s" % (name, path))
    text = pattern.sub(lambda m: m.group(1) + fmt(value) + ";", text)
    with open(path, "w") as f:
        f.write(text)


def setSeed(case, seed):
    """The specimen's seed: a top-level `_seed` macro (cases/okada2007) or
    particles/specimenCoeffs/seed of constant/demProperties."""
    p = os.path.join(case, "constant", "demProperties")
    with open(p) as f:
        text = f.read()
    if re.search(r"^_seed\s", text, re.M):
        setEntry(p, "_seed", int(seed))
    elif re.search(r"^\s*seed\s", text, re.M):
        setEntry(p, "seed", int(seed))
    else:
        text = re.sub(r"(specimenCoeffs\s*\{)", r"\1\n        seed            %d;" % int(seed), text, count=1)
        if "seed            %d;" % int(seed) not in text:
            raise RuntimeError("%s: no specimenCoeffs to put a seed in" % p)
        with open(p, "w") as f:
            f.write(text)


def scaleMesh(case, factor):
    """Multiply the cell counts of every hex block of system/blockMeshDict by
    factor (0.5: half as many per direction; counts must stay integers >= 1)."""
    p = os.path.join(case, "system", "blockMeshDict")
    with open(p) as f:
        text = f.read()

    def block(m):
        n = []
        for i in (2, 3, 4):
            x = int(m.group(i))*factor
            if abs(x - round(x)) > 1e-9 or round(x) < 1:
                raise RuntimeError("mesh factor %g does not divide the block counts of %s" % (factor, p))
            n.append(int(round(x)))
        return "%s(%d %d %d)%s" % (m.group(1), n[0], n[1], n[2], m.group(5))
    text, count = re.subn(r"(hex\s*\([0-9 ]+\)\s*)\((\d+)\s+(\d+)\s+(\d+)\)(\s*simpleGrading)", block, text)
    if not count:
        raise RuntimeError("no hex blocks in %s" % p)
    with open(p, "w") as f:
        f.write(text)


def timeDirs(case):
    return sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d)
                   and os.path.isdir(os.path.join(case, d))), key=float)


# ----------------------------------------------------------------------------
# Cases
# ----------------------------------------------------------------------------

def makeSpecimen(case, balls, seed, packedVoidRatio=None):
    """Generation + drained consolidation of a specimen of about `balls` balls
    (the tutorial's for 475, deriveCase.py's scaled copy otherwise) with the
    given seed (and packedVoidRatio, if given, instead of the tutorial's
    0.87; the ball count then follows it); the shearing stage removed. For
    the scaled sizes the consolidation tolerance is 5 % (benchmarks/coupledStep:
    they creep)."""
    if os.path.exists(case):
        shutil.rmtree(case)
    out = subprocess.run([sys.executable, DERIVE, TUTORIAL, case, str(balls)], capture_output=True, text=True)
    if out.returncode:
        raise RuntimeError("deriveCase.py: " + out.stderr.strip())
    with open(os.path.join(case, "deriveCase.txt"), "w") as f:
        f.write(out.stdout)
    setSeed(case, seed)
    if packedVoidRatio is not None:
        setEntry(os.path.join(case, "constant", "demProperties"), "packedVoidRatio", float(packedVoidRatio))
    lp = os.path.join(case, "constant", "loadingProperties")
    with open(lp) as f:
        text = f.read()
    text = removeStage(text, "shearing", lp)
    if balls != 475:
        dt = float(re.search(r"^deltaT\s+(\S+);", open(os.path.join(case, "system", "controlDict")).read(),
                             re.M).group(1))
        text = re.sub(r"(\btolerance\s+)[^;]*;", r"\g<1>0.05;", text)
        text = re.sub(r"(\bmaxTime\s+)[^;]*;", lambda m: m.group(1) + "%.8g;" % (400000*dt), text)
    with open(lp, "w") as f:
        f.write(text)
    return ["blockMesh", "poroDemFoam"]


def makeShear(case, specimen, strain, coupling, transport=None, mesh=1.0, deltaTFactor=1.0, drainedPatches=(),
              forceTimeStep=False, writes=None, shearEntries=None):
    """A shear of the consolidated specimen to `strain` with a coupling
    (couplingProperties dict), the water (transportProperties entries to
    change), the mesh (cell-count factor per direction) and the patches
    whose p is held at 0 (drained; the others stay impermeable);
    forceTimeStep: deltaT above the solver's limit (0.5 x its critical step)
    is run, not refused (the stability map's time-step axis); writes: the
    state written about that many times over the shear (else the
    tutorial's writeInterval); shearEntries: entries added to the shearing
    stage (`rolling none`: shear without the rolling restraint)."""
    if os.path.exists(case):
        shutil.rmtree(case)
    t = timeDirs(specimen)[-1]
    os.makedirs(case)
    for d in ("system", "constant", t):
        shutil.copytree(os.path.join(specimen, d), os.path.join(case, d))
    shutil.rmtree(os.path.join(case, "constant", "polyMesh"), ignore_errors=True)
    if os.path.exists(os.path.join(specimen, "0", "p")) and not os.path.exists(os.path.join(case, t, "p")):
        shutil.copy(os.path.join(specimen, "0", "p"), os.path.join(case, t, "p"))
    for patch in drainedPatches:
        pf = os.path.join(case, t, "p")
        with open(pf) as f:
            text = f.read()
        text, n = re.subn(r"(\b%s\s*\{)[^}]*\}" % re.escape(patch), r"\1 type fixedValue; value uniform 0; }", text)
        if n != 1:
            raise ValueError("%s: no single boundaryField entry of patch %s" % (pf, patch))
        with open(pf, "w") as f:
            f.write(text)
    cd = os.path.join(case, "system", "controlDict")
    setEntry(cd, "startFrom", "startTime")
    setEntry(cd, "startTime", t)
    if deltaTFactor != 1.0:
        with open(cd) as f:
            dt = float(re.search(r"^deltaT\s+(\S+);", f.read(), re.M).group(1))
        setEntry(cd, "deltaT", "%.10g" % (dt*deltaTFactor))
    dp = os.path.join(case, "constant", "demProperties")
    with open(dp) as f:
        text = f.read()
    density = re.search(r"^\s*density\s+([^;\s]+)\s*;", text, re.M).group(1)
    a = text.index("particles\n{")
    b = text.index("\n}\n", a) + 3
    text = (text[:a] + "particles\n{\n    type        state;\n    density     %s;\n}\n" % density + text[b:]
            + "\ntiming yes;      // cases/studies: postProcessing/timing\n"
            + ("forceTimeStep yes;   // cases/studies: the stability map's time-step axis\n" if forceTimeStep else ""))
    with open(dp, "w") as f:
        f.write(text)
    lp = os.path.join(case, "constant", "loadingProperties")
    with open(os.path.join(TUTORIAL, "constant", "loadingProperties")) as f:
        tut = f.read()
    # the specimen's stages (scaled outputInterval, rates) with its shearing stage back
    with open(os.path.join(specimen, "constant", "loadingProperties")) as f:
        spec = f.read()
    a, b = stageSpan(tut, "shearing", "tutorial loadingProperties")
    shearing = tut[a:b]
    rate = re.search(r"\baxialRate\s+([^;]+);", shearing).group(1)
    scale = lengthScale(specimen)
    shearing = re.sub(r"(\baxialRate\s+)[^;]*;", lambda m: m.group(1) + "%.10g;" % (float(rate)/scale), shearing)
    shearing = re.sub(r"(\baxialStrain\s+)[^;]*;", lambda m: m.group(1) + "%.10g;" % strain, shearing)
    for k, v in (shearEntries or {}).items():
        shearing = shearing[:-1].rstrip() + "\n        %-23s %s;   // cases/studies\n    }" % (k, fmt(v))
    a, b = stageSpan(spec, "consolidation", specimen)
    text = spec[:a] + shearing + spec[b:]
    if writes:      # the shear lasts strain x 0.2 m / axialRate [s] (the cell's height)
        duration = strain*0.2/(float(rate)/scale)
        setEntry(cd, "writeInterval", "%.6g" % (duration/writes))
    with open(lp, "w") as f:
        f.write(text)
    with open(os.path.join(case, "constant", "couplingProperties"), "w") as f:
        f.write(couplingProperties(coupling))
    for k, v in (transport or {}).items():
        setEntry(os.path.join(case, "constant", "transportProperties"), k, v)
    if mesh != 1.0:
        scaleMesh(case, mesh)
    return ["blockMesh", "poroDemFoam"]


def stageSpan(text, stage, where):
    """(start, end) of `<stage> { ... }` (no nested braces) in a loadingProperties text."""
    m = re.search(r"^([ \t]*)%s\s*\{" % re.escape(stage), text, re.M)
    if not m:
        raise RuntimeError("no stage %s in %s" % (stage, where))
    return m.start(), text.index("}", m.end()) + 1


def removeStage(text, stage, where):
    a, b = stageSpan(text, stage, where)
    return text[:a] + text[b:]


def lengthScale(specimen):
    p = os.path.join(specimen, "deriveCase.txt")
    if os.path.exists(p):
        m = re.search(r"lengthScale:\s*(\S+)", open(p).read())
        if m:
            return float(m.group(1))
    return 1.0


# ----------------------------------------------------------------------------
# Running
# ----------------------------------------------------------------------------

class Run:
    """One solver run: a case directory, how to make it (a function returning
    the commands), a cost estimate for the ETA, and whether a solver error is
    an outcome (stability runs) instead of a failure."""

    def __init__(self, name, case, make, estimate=1.0, errorIsOutcome=False, timeout=None):
        self.name, self.case, self.make = name, case, make
        self.estimate, self.errorIsOutcome, self.timeout = estimate, errorIsOutcome, timeout

    def done(self):
        return os.path.exists(os.path.join(self.case, DONE))

    def info(self):
        with open(os.path.join(self.case, DONE)) as f:
            return json.load(f)


def runCommand(cmd, case, log, timeout=None):
    """Run cmd in case, output to log; (exit status, CPU s, wall s). The
    status is 'timeout' if it ran longer than timeout seconds."""
    t0 = time.time()
    with open(os.path.join(case, log), "w") as out:
        p = subprocess.Popen(cmd, cwd=case, stdout=out, stderr=subprocess.STDOUT)
        status = None
        while status is None:
            pid, st, ru = os.wait4(p.pid, os.WNOHANG)
            if pid:
                status = os.waitstatus_to_exitcode(st)
                break
            if timeout and time.time() - t0 > timeout:
                p.kill()
                _, st, ru = os.wait4(p.pid, 0)
                status = "timeout"
                break
            time.sleep(0.05)
    return status, ru.ru_utime + ru.ru_stime, time.time() - t0


class Runner:
    """Runs Runs one at a time, skipping finished ones; progress and ETA."""

    def __init__(self, runs, log=print):
        self.runs = runs
        self.log = log
        self.failed = []

    def go(self):
        todo = [r for r in self.runs if not r.done()]
        total = len(self.runs)
        self.log("studies: %d runs, %d finished already, %d to run" % (total, total - len(todo), len(todo)))
        spent, spentEstimate = 0.0, 0.0
        left = sum(r.estimate for r in todo)
        step = total - len(todo)
        t0 = time.time()
        for r in todo:
            step += 1
            try:
                cmds = r.make()
            except Exception as e:      # a case that cannot be made: reported, the rest go on
                self._fail(r, "could not make the case: %s" % e)
                cmds = None
            info = None
            if cmds is not None:
                info = self._execute(r, cmds)
            left -= r.estimate
            spentEstimate += r.estimate
            spent = time.time() - t0
            eta = spent/spentEstimate*left if spentEstimate > 0 else float("nan")
            what = ("FAILED (%s)" % self.failed[-1][1]) if info is None else \
                   ("done in %.1f s wall, %.1f s CPU%s" % (info["wall"], info["cpu"],
                    (", outcome " + info["outcome"]) if info.get("outcome") else ""))
            self.log("[%d/%d] %s: %s; elapsed %s, ETA %s" % (step, total, r.name, what, hms(spent), hms(eta)))
        if self.failed:
            self.log("studies: %d run(s) FAILED: %s" % (len(self.failed), ", ".join(n for n, _ in self.failed)))
        return not self.failed

    def _fail(self, r, why):
        self.failed.append((r.name, why))
        os.makedirs(r.case, exist_ok=True)
        with open(os.path.join(r.case, FAILED), "w") as f:
            f.write(why + "\n")

    def _execute(self, r, cmds):
        if os.path.exists(os.path.join(r.case, FAILED)):
            os.remove(os.path.join(r.case, FAILED))
        cpu = wall = 0.0
        status = 0
        info = {}
        for cmd in cmds:
            log = "log." + cmd
            status, c, w = runCommand([cmd], r.case, log, r.timeout if cmd == "poroDemFoam" else None)
            cpu += c
            wall += w
            info["cpu." + cmd], info["wall." + cmd] = c, w
            if status != 0:
                break
        info.update({"cpu": cpu, "wall": wall, "status": status})
        if status != 0 and not r.errorIsOutcome:
            self._fail(r, "%s exited with %s, see %s/log.%s: %s" % (cmd, status, r.case, cmd,
                                                                  lastError(os.path.join(r.case, "log." + cmd))))
            return None
        if status != 0:
            info["error"] = lastError(os.path.join(r.case, "log.poroDemFoam"))
        with open(os.path.join(r.case, DONE), "w") as f:
            json.dump(info, f)
        return info


def lastError(log):
    """The message of a FOAM FATAL ERROR in a log (its first lines), else its last line."""
    try:
        lines = open(log, errors="replace").read().splitlines()
    except OSError:
        return "no log"
    for i, l in enumerate(lines):
        if "FOAM FATAL" in l or "Error" in l and "--> FOAM" in l:
            msg = " ".join(x.strip() for x in lines[i + 1:i + 8] if x.strip() and not x.startswith("    From")
                           and not x.strip().startswith("in file"))
            return re.sub(r"\s+", " ", msg)[:800]
    return lines[-1].strip()[:400] if lines else "empty log"


def hms(s):
    if not math.isfinite(s):
        return "?"
    s = int(round(s))
    return "%dm%02ds" % (s // 60, s % 60) if s >= 60 else "%ds" % s


# ----------------------------------------------------------------------------
# Results of a run
# ----------------------------------------------------------------------------

def curves(case):
    """numpy arrays of a shear: axialStrain, u (porePressure), t, sigma3, e."""
    import numpy as np
    a = results.arrays(os.path.join(case, "postProcessing", "triaxial", "0", "triaxial.dat"),
                       require=("axialStrain", "porePressure", "t", "sigma3"))
    return {"eps": a["axialStrain"], "u": a["porePressure"], "t": a["t"], "sigma3": a["sigma3"],
            "e": a.get("voidRatio", np.array([]))}


def timers(case):
    """{name: value} of postProcessing/timing/<t>/timing.dat (empty if none)."""
    files = glob.glob(os.path.join(case, "postProcessing", "timing", "*", "timing.dat"))
    d = {}
    for path in files[:1]:
        for line in open(path):
            m = re.match(r"(\S+): (\S+)", line)
            if m:
                d[m.group(1)] = float(m.group(2))
    return d


def effectiveCoupling(case):
    """(DEM steps per fluid step, DEM step [s]) the run used (meshDarcy lowers
    both when the fluid is stiff; None when not in the log)."""
    try:
        log = open(os.path.join(case, "log.poroDemFoam"), errors="replace").read()
    except OSError:
        return None, None
    m = re.findall(r"meshDarcy: fluid step (\S+) s = (\d+) DEM steps", log)
    if m:
        return int(m[-1][1]), float(m[-1][0])/int(m[-1][1])
    m = re.findall(r"update every (\d+) DEM step", log)
    return (int(m[-1]), None) if m else (None, None)


def particlesOutside(case):
    """Balls whose centre is beyond a wall of the triaxial cell at the last
    written state (uniform/demParticles.dat, demWalls.dat); None if unknown."""
    for t in reversed(timeDirs(case)):
        n = outsideAt(case, t)
        if n is not None:
            return n
    return None


def particlesOutsideEver(case):
    """(the most balls outside the walls at any written state, its time, how
    many states were checked); (None, None, 0) if no state was written."""
    worst, when, checked = None, None, 0
    for t in timeDirs(case):
        n = outsideAt(case, t)
        if n is None:
            continue
        checked += 1
        if worst is None or n > worst:
            worst, when = n, t
    return worst, when, checked


def outsideAt(case, t):
    """Balls beyond the walls (or with a non-finite centre) in time directory
    t; None if it holds no DEM state."""
    u = os.path.join(case, t, "uniform")
    if not (os.path.exists(os.path.join(u, "demParticles.dat")) and os.path.exists(os.path.join(u, "demWalls.dat"))):
        return None
    walls = {}
    for line in open(os.path.join(u, "demWalls.dat")):
        if not line.startswith("#"):
            f = line.split()
            walls[f[0]] = float(f[2])
    height = 0.2
    zb, zt, R = walls.get("bottom", 0.0), height - walls.get("top", 0.0), walls.get("cylinder", 0.05)
    out = 0
    for line in open(os.path.join(u, "demParticles.dat")):
        if line.startswith("#"):
            continue
        f = line.split()
        x, y, z = float(f[1]), float(f[2]), float(f[3])
        if not all(map(math.isfinite, (x, y, z))) or not (zb <= z <= zt and math.hypot(x, y) <= R):
            out += 1
    return out


def saveFigure(fig, path, dpi=130, rect=None):
    """Lay out and save a figure; if an axis has nothing to show (a section
    whose runs have not finished: log axes without positive data), it is
    saved with linear axes and a note instead of failing the report."""
    try:
        fig.tight_layout(**({"rect": rect} if rect else {}))
        fig.savefig(path, dpi=dpi)
    except ValueError:
        for ax in fig.axes:
            ax.set_xscale("linear")
            ax.set_yscale("linear")
            if not ax.has_data():
                ax.text(0.5, 0.5, "no finished runs", transform=ax.transAxes, ha="center")
        fig.savefig(path, dpi=dpi)



def inertialNumber(case, specimen=None):
    """The largest inertial number of a shear before liquefaction
    (poroDemResults.inertialNumbers), the ball diameter from the specimen's
    demProperties when the shear reads a state."""
    return results.inertialNumbers(case, demProperties=os.path.join(specimen or case, "constant",
                                                                     "demProperties"))[0]
