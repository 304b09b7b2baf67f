#!/usr/bin/python3
"""curveError: the error of a triaxial run against a reference run (issue 19, section 1).

    curveError.py <reference case> <case> [--from 0] [--to 0.10]

Both cases are poroDEM triaxial runs (postProcessing/triaxial/0/triaxial.dat;
strains from the start of shearing). Over the axial strain range [from, to]
(cut to the shorter of the two runs) both curves are interpolated onto 201
equally spaced strains and

  errorU      = RMS(u - u_ref) / max |u_ref|      (pore pressure)
  errorT      = RMS(t - t_ref) / max |t_ref|      (MIT t = (s1' - s3')/2)
  errorUFinal = |u_final - u_ref,final| / max |u_ref|, "final" the mean over
                the last 10 % of the range (as the summary's final values)
  class, classRef  the summary's `behaviour` of each (only meaningful to 10 %)

Prints `name: value` lines; importable (error(), errorOfCurves()).
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
sys.dont_write_bytecode = True
import studyLib  # noqa: E402


def errorOfCurves(ref, run, lo=0.0, hi=0.10, points=201):
    """Errors of curves run against ref (dicts of arrays eps, u, t as
    studyLib.curves gives them) over [lo, hi]."""
    top = min(hi, float(ref["eps"][-1]), float(run["eps"][-1]))
    if top <= lo:
        raise ValueError("the runs do not cover the strain range [%g, %g]" % (lo, hi))
    eps = np.linspace(lo, top, points)
    out = {"strainFrom": lo, "strainTo": top}
    for key in ("u", "t"):
        r = np.interp(eps, ref["eps"], ref[key])
        x = np.interp(eps, run["eps"], run[key])
        peak = float(np.max(np.abs(r)))
        if not np.all(np.isfinite(x)):
            rms = float("inf")
        else:
            rms = float(np.sqrt(np.mean((x - r)**2)))
        out["error" + key.upper()] = rms/peak if peak > 0 else float("nan")
        out["peakRef" + key.upper()] = peak
        if key == "u":
            last = eps >= lo + 0.9*(top - lo)
            out["errorUFinal"] = abs(float(np.mean(x[last]) - np.mean(r[last])))/peak if peak > 0 else float("nan")
    return out


def error(refCase, case, lo=0.0, hi=0.10):
    """errorOfCurves of two cases, with their classes."""
    out = errorOfCurves(studyLib.curves(refCase), studyLib.curves(case), lo, hi)
    for key, c in (("classRef", refCase), ("class", case)):
        try:
            out[key] = studyLib.results.summary(c).get("behaviour", "?")
        except OSError:
            out[key] = "?"
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("reference")
    ap.add_argument("case")
    ap.add_argument("--from", dest="lo", type=float, default=0.0)
    ap.add_argument("--to", dest="hi", type=float, default=0.10)
    a = ap.parse_args()
    for k, v in error(a.reference, a.case, a.lo, a.hi).items():
        print("%s: %s" % (k, ("%.4g" % v) if isinstance(v, float) else v))


if __name__ == "__main__":
    main()
