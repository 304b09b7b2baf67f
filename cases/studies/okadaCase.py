"""okadaCase: a test of cases/okada2007 as a self-contained case (its
`#include`s of ../../common inlined), with a seed, a shear strain and, if
asked, scaled to about N balls in the same cell as benchmarks/coupledStep/
deriveCase.py scales the tutorial (same dimensionless problem):

  s = (N_test/N)^(1/3), N_test = V_cell/((1 + e_packed) V_ball) of the test
  demProperties   ballDiameter, skin, kn, ks x s; kr x s^3; etaR x s^4
  controlDict     deltaT x s
  loadingProperties  outputInterval, maxTime x s; axialRate x 1/s;
                  maxWallRate 0.05 (its default) x 1/s in every
                  consolidation stage (tests 9-14 have two)

The measurement spheres' radius is radiusRatio ball radii, so it follows;
the water (Ew, k) is the paper's. Used by okadaSize.py.
"""
import math
import os
import re
import shutil
import sys

import studyLib

OKADA = os.path.join(studyLib.REPO, "cases", "okada2007")
sys.path.insert(0, os.path.dirname(studyLib.DERIVE))
import deriveCase  # noqa: E402

CELL = math.pi*0.05**2*0.20         # [m3] the paper's cylinder, 0.10 x 0.20 m
BALL = math.pi/6*0.015**3           # [m3] its balls, 0.015 m


def inlined(path, depth=0):
    """The text of a dictionary with its relative #include lines replaced by
    the included files' text (recursively)."""
    if depth > 8:
        raise RuntimeError("okadaCase: #include nested too deep at %s" % path)
    text = open(path).read()

    def one(m):
        inc = os.path.normpath(os.path.join(os.path.dirname(path), m.group(1)))
        if not os.path.isfile(inc):
            raise RuntimeError("okadaCase: %s includes %s, which does not exist" % (path, inc))
        return "// ---- %s (inlined by cases/studies/okadaCase.py)\n%s\n" % (
            os.path.relpath(inc, OKADA), inlined(inc, depth + 1))
    return re.sub(r'^[ \t]*#include[ \t]+"([^"/][^"]*)"[^\n]*$', one, text, flags=re.M)


def testBalls(case):
    """The ball count of the test's packing: V_cell / ((1 + e) V_ball)."""
    text = open(os.path.join(case, "constant", "demProperties")).read()
    e = float(re.search(r"^_packedVoidRatio\s+([^;\s]+)\s*;", text, re.M).group(1))
    return CELL/((1 + e)*BALL)


def make(case, test, seed, strain, balls=None, tolerance=None):
    """cases/okada2007/test<test> in `case` (emptied first); commands to run."""
    src = os.path.join(OKADA, "test%02d" % test)
    if not os.path.isdir(src):
        raise RuntimeError("okadaCase: no test %d (%s)" % (test, src))
    if os.path.exists(case):
        shutil.rmtree(case)
    for sub in ("constant", "system"):
        os.makedirs(os.path.join(case, sub))
        for name in os.listdir(os.path.join(src, sub)):
            p = os.path.join(src, sub, name)
            if os.path.isfile(p):
                with open(os.path.join(case, sub, name), "w") as f:
                    f.write(inlined(p))
    studyLib.setSeed(case, seed)
    lp = os.path.join(case, "constant", "loadingProperties")
    studyLib.setEntry(lp, "axialStrain", float(strain))
    if tolerance is not None:
        studyLib.setEntry(lp, "tolerance", float(tolerance))
    n0 = testBalls(case)
    s = 1.0 if balls is None else (n0/balls)**(1.0/3.0)
    if balls is not None and abs(s - 1) > 1e-3:
        dp = os.path.join(case, "constant", "demProperties")
        deriveCase.edit(dp, lambda t: deriveCase.scale_entries(t, ["ballDiameter", "skin", "kn", "ks"], s, dp))
        deriveCase.edit(dp, lambda t: deriveCase.scale_entries(t, ["kr"], s**3, dp))
        deriveCase.edit(dp, lambda t: deriveCase.scale_entries(t, ["etaR"], s**4, dp))
        cd = os.path.join(case, "system", "controlDict")
        deriveCase.edit(cd, lambda t: deriveCase.scale_entries(t, ["deltaT"], s, cd))
        deriveCase.edit(lp, lambda t: deriveCase.scale_entries(t, ["outputInterval", "maxTime"], s, lp))
        deriveCase.edit(lp, lambda t: deriveCase.scale_entries(t, ["axialRate"], 1.0/s, lp))
        for stage in ("consolidation", "reconsolidation"):
            if re.search(r"\n\s*%s\s*\n\s*\{" % stage, open(lp).read()):
                deriveCase.edit(lp, lambda t, st=stage: deriveCase.set_stage_entry(t, st, "maxWallRate", 0.05/s))
    with open(os.path.join(case, "okadaCase.txt"), "w") as f:
        f.write("test: %d\nseed: %d\nlengthScale: %.6g\nballsPacked: %.1f\n" % (test, seed, s, n0/s**3))
    return ["blockMesh", "poroDemFoam"]
