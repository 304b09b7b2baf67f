#!/usr/bin/python3
"""Derive a larger specimen of tutorials/undrainedTriaxial for benchmarks/coupledStep.

    deriveCase.py <tutorial case> <new case> <balls>

Copies 0.orig, constant and system of the tutorial into <new case> (0.orig
also as 0) and scales it to about <balls> balls in the same cell (0.10 x
0.20 m) at the same packed void ratio, with as many mesh cells as balls:

  s = (475/balls)^(1/3)  length scale of the balls (475: the tutorial itself)
  f = round((balls/480)^(1/3)) mesh refinement per direction (O-grid blocks
      inner (4 4 10), outer (4 2 10) times f: 480 f^3 cells)

Scaled with s, so that the dimensionless problem stays the tutorial's
(contact stiffness over ball size kn/d, hence the mean overlap per diameter
at 20 kPa, the ratio deltaT / sqrt(m/kn), wall motion per step over the ball
radius, the inertial number of the shear):
  demProperties   ballDiameter x s, skin x s, kn and ks x s (both laws),
                  kr x s^3, etaR x s^4 (doc/dem.md: etaR must follow d^4)
  controlDict     deltaT x s
  loadingProperties
                  outputInterval x s, axialRate x 1/s (same shear steps for
                  the same axial strain), consolidation maxWallRate
                  0.05 (its default) x 1/s and maxTime x s (the same number of
                  steps as the tutorial's bound)
  blockMeshDict   cell counts x f
The water (Kf, k) is the tutorial's. Prints `name: value` lines (s, f,
cells) for the caller.
"""
import os
import re
import shutil
import sys

TUTORIAL_BALLS = 475
TUTORIAL_CELLS = 480
NUM = r"([-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)"


def scale_entries(text, names, factor, path):
    """Multiply every `name value;` of names by factor (all dictionaries)."""
    for name in names:
        pattern = re.compile(r"(\b%s\s+)%s(\s*;)" % (re.escape(name), NUM))
        if not pattern.search(text):
            sys.exit("deriveCase: no entry %s in %s" % (name, path))
        text = pattern.sub(lambda m: "%s%.10g%s" % (m.group(1), float(m.group(2))*factor, m.group(3)), text)
    return text


def entry(text, name, path):
    m = re.search(r"\b%s\s+%s\s*;" % (re.escape(name), NUM), text)
    if not m:
        sys.exit("deriveCase: no entry %s in %s" % (name, path))
    return float(m.group(1))


def edit(path, fn):
    with open(path) as f:
        text = f.read()
    text = fn(text)
    with open(path, "w") as f:
        f.write(text)


def stage_block(text, stage):
    """(start, end) of the body of stages/<stage> { ... } (no nested braces inside)."""
    m = re.search(r"\n(\s*)%s\s*\n\s*\{" % re.escape(stage), text)
    if not m:
        sys.exit("deriveCase: no stage %s in loadingProperties" % stage)
    start = m.end()
    end = text.index("}", start)
    return start, end


def set_stage_entry(text, stage, name, value):
    a, b = stage_block(text, stage)
    body = text[a:b]
    pattern = re.compile(r"(\b%s\s+)%s(\s*;)" % (re.escape(name), NUM))
    if pattern.search(body):
        body = pattern.sub(lambda m: "%s%.10g%s" % (m.group(1), value, m.group(2)), body)
    else:
        body = body.rstrip(" ") + "        %-23s %.10g;   // benchmarks/coupledStep/deriveCase.py\n    " % (name, value)
    return text[:a] + body + text[b:]


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    src, case, balls = sys.argv[1], sys.argv[2], int(sys.argv[3])
    if balls < 1:
        sys.exit("deriveCase: balls must be >= 1, got %d" % balls)
    s = (TUTORIAL_BALLS/balls)**(1.0/3.0)
    f = max(1, int(round((balls/TUTORIAL_CELLS)**(1.0/3.0))))
    if os.path.exists(case):
        shutil.rmtree(case)
    os.makedirs(case)
    for d in ("0.orig", "constant", "system"):
        shutil.copytree(os.path.join(src, d), os.path.join(case, d))
    shutil.copytree(os.path.join(src, "0.orig"), os.path.join(case, "0"))
    if balls != TUTORIAL_BALLS:
        c = os.path.join(case, "constant")
        p = os.path.join(c, "demProperties")
        edit(p, lambda t: scale_entries(t, ["ballDiameter", "skin", "kn", "ks"], s, p))
        edit(p, lambda t: scale_entries(t, ["kr"], s**3, p))
        edit(p, lambda t: scale_entries(t, ["etaR"], s**4, p))
        p = os.path.join(case, "system", "controlDict")
        edit(p, lambda t: scale_entries(t, ["deltaT"], s, p))
        p = os.path.join(c, "loadingProperties")
        edit(p, lambda t: scale_entries(t, ["outputInterval", "maxTime"], s, p))
        edit(p, lambda t: scale_entries(t, ["axialRate"], 1.0/s, p))
        edit(p, lambda t: set_stage_entry(t, "consolidation", "maxWallRate", 0.05/s))
    p = os.path.join(case, "system", "blockMeshDict")
    cells = [0]

    def refine(text):
        def block(m):
            n = [int(m.group(i))*f for i in (2, 3, 4)]
            cells[0] += n[0]*n[1]*n[2]
            return "%s(%d %d %d)%s" % (m.group(1), n[0], n[1], n[2], m.group(5))
        text, count = re.subn(r"(hex\s*\([0-9 ]+\)\s*)\((\d+)\s+(\d+)\s+(\d+)\)(\s*simpleGrading)", block, text)
        if count == 0:
            sys.exit("deriveCase: no hex blocks in %s" % p)
        return text
    edit(p, refine)
    with open(os.path.join(case, "constant", "demProperties")) as fh:
        d = entry(fh.read(), "ballDiameter", "demProperties")
    print("lengthScale: %.6g" % s)
    print("meshFactor: %d" % f)
    print("cells: %d" % cells[0])
    print("ballDiameter: %.6g m" % d)


if __name__ == "__main__":
    main()
