"""Section 5 of issue 19: why meshDarcy and measurementSphere differ on the
same specimen. One reading of the paper's equations changed at a time from
the measurement-sphere default (doc/porePressure.md, "Readings"), on the same
specimens as the Pareto runs (studies.py runs them: its `msOptions` and
`msRadii` are the readings); here the effect of each on peak u, peak t and
the volumetric strain, judged against the spread between specimens, and
which coupling is closer to the reference. Used by studies.py (report)."""
import math
import os

import numpy as np

import seedEnsemble
import studyLib

# The measurement-sphere baseline of the comparison: the default readings at
# couplingInterval 10 (the Pareto table shows it within the spread of the
# couplingInterval 1 default), the interval of the one-reading variants.
BASELINE = "ms-ci10"
MESH = "md-ci10"

# What each variant changes, for the table (keys as studies.py names them).
READINGS = {
    "ms-ci10": "measurementSphere defaults (poreForces paper, strainMeasure velocityFit, waterStrain pores, "
               "volumeBalance specimen, wallElements wallVelocity, radiusRatio 2)",
    "ms-effectiveStress": "poreForces effectiveStress: a uniform P loads only the walls (Terzaghi's effective "
                          "stress, as meshDarcy), not eqs 6-7's pair repulsion",
    "ms-solidFraction": "strainMeasure solidFraction: dε_v from each sphere's solid volume, not the velocity fit",
    "ms-waterStrainSphere": "waterStrain sphere: dP = Ew dε_v (eq 6 as written, Ew = sphereModulus 2.1e6 Pa), not Kf dε_v / n",
    "ms-volumeBalanceNone": "volumeBalance none: the spheres' strains not shifted to the specimen's volume change",
    "ms-wallElementsNone": "wallElements none: walls are not elements of the velocity fit",
    "ms-rr1.5-ci10": "radiusRatio 1.5 (R = 1.5 r)",
    "ms-rr3-ci10": "radiusRatio 3 (R = 3 r)",
    "md-ci10": "meshDarcy defaults (couplingInterval 10)",
}


def _volumetricStrain(case, hi):
    """ε_v at the end of the range, from the void ratio: (e0 − e)/(1 + e0)."""
    c = studyLib.curves(case)
    keep = c["eps"] <= hi + 1e-12
    e = c["e"][keep]
    return float((e[0] - e[-1])/(1 + e[0]))


def _uOverBalance(case, hi):
    """u / (Kf (e0/e − 1)) at the peak of u: 1 when the coupling's mean pore
    pressure is the closed specimen's volume balance."""
    c = studyLib.curves(case)
    keep = c["eps"] <= hi + 1e-12
    u, e = c["u"][keep], c["e"][keep]
    kf = studyLib.results.entry(os.path.join(case, "constant", "transportProperties"), "fluidBulkModulus")
    i = int(np.argmax(u))
    ub = kf*(e[0]/e[i] - 1)
    return float(u[i]/ub) if abs(ub) > 0 else float("nan")


def analyse(st, pareto, done):
    """Rows, one per variant present in the study: mean and sample std over the
    specimens of peak u, peak t, final u, ε_v; the change of peak u against
    the baseline and whether it is beyond the spread; the error against the
    reference (from the Pareto rows)."""
    hi = st.S["strain"]
    byKey = {r["key"]: r for r in pareto}
    keys = [k for k in [BASELINE] + [k for k in st.pareto if k.startswith("ms-") and k != BASELINE
                                     and not k.startswith("ms-ci")] + [MESH, "reference"] if k in st.pareto]
    rows = []
    base = None
    for k in keys:
        cases = [c for c in st.pareto[k] if done(c)]
        if not cases:
            continue
        per, (mean, spread), _ = seedEnsemble.ensemble(cases, hi)
        ev = [_volumetricStrain(c, hi) for c in cases]
        bal = [_uOverBalance(c, hi) for c in cases]
        sd = (lambda x: float(np.std(x, ddof=1)) if len(x) > 1 else float("nan"))
        row = dict(key=k, reading=READINGS.get(k, st.reference.label if k == "reference" else k), n=len(cases),
                   peakU=mean["peakU"], peakUSpread=spread["peakU"], peakT=mean["peakT"], peakTSpread=spread["peakT"],
                   finalU=mean["finalU"], volumetricStrain=float(np.mean(ev)), volumetricStrainSpread=sd(ev),
                   uOverBalance=float(np.mean(bal)),
                   errorU=byKey.get(k, {}).get("errorU", float("nan")), errorT=byKey.get(k, {}).get("errorT", float("nan")))
        if k == BASELINE:
            base = row
        rows.append(row)
    for r in rows:
        if base is None or r is base:
            r["deltaPeakU"], r["beyondSpread"] = 0.0, False
            continue
        r["deltaPeakU"] = r["peakU"] - base["peakU"]
        s = max(x for x in (r["peakUSpread"], base["peakUSpread"]) if math.isfinite(x)) \
            if any(math.isfinite(x) for x in (r["peakUSpread"], base["peakUSpread"])) else float("nan")
        r["beyondSpread"] = bool(math.isfinite(s) and abs(r["deltaPeakU"]) > s)
    return rows


def figure(rows, path, strain):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 0.9 + 0.42*len(rows)), sharey=True)
    y = np.arange(len(rows))[::-1]
    col = ["C0" if r["key"].startswith("md-") else "k" if r["key"] == "reference" else "C1" for r in rows]
    for ax, k, name in ((axes[0], "peakU", "peak u [kPa]"), (axes[1], "peakT", "peak t [kPa]")):
        err = [r[k + "Spread"] if math.isfinite(r[k + "Spread"]) else 0 for r in rows]
        ax.barh(y, [r[k] for r in rows], xerr=err, color=col, alpha=0.7, capsize=3)
        ref = [r for r in rows if r["key"] == "reference"]
        if ref:
            ax.axvline(ref[0][k], color="k", ls=":", lw=1)
        ax.set_xlabel(name + ", mean over the specimens (bars: sample std)")
        ax.grid(alpha=0.3, axis="x")
    axes[0].set_yticks(y)
    axes[0].set_yticklabels([r["key"] for r in rows], fontsize=8)
    fig.suptitle("Why the couplings differ: one measurement-sphere reading changed at a time (orange), meshDarcy "
                 "(blue), the reference (black, dotted); shear to %g %%" % (100*strain), fontsize=9)
    studyLib.saveFigure(fig, path, dpi=130, rect=(0, 0, 1, 0.95))
    plt.close(fig)


def conclusions(rows, g):
    """Sentences computed from the rows (no claim without a figure)."""
    L = []
    by = {r["key"]: r for r in rows}
    base, mesh, ref = by.get(BASELINE), by.get(MESH), by.get("reference")
    if not base:
        return ["- The measurement-sphere baseline (%s) has not run: no conclusion." % BASELINE]
    if mesh:
        L.append("- Both couplings keep the closed specimen's volume balance (u at its peak / Kf (e0/e − 1): "
                 "measurementSphere %s, meshDarcy %s), so their difference in u is a difference in how much the "
                 "skeleton contracts: ε_v at %s is %s (measurementSphere) against %s (meshDarcy), peak u %s against "
                 "%s kPa." % (g(base["uOverBalance"]), g(mesh["uOverBalance"]), "the end",
                              g(base["volumetricStrain"]), g(mesh["volumetricStrain"]), g(base["peakU"]),
                              g(mesh["peakU"])))
    movers = sorted([r for r in rows if r["key"].startswith("ms-") and r is not base and r["beyondSpread"]],
                    key=lambda r: -abs(r["deltaPeakU"]))
    still = [r for r in rows if r["key"].startswith("ms-") and r is not base and not r["beyondSpread"]]
    if movers:
        L.append("- Readings that move peak u by more than the spread between specimens, largest first: " + "; ".join(
            "*%s* (%+.1f kPa, to %s ± %s)" % (r["key"], r["deltaPeakU"], g(r["peakU"]), g(r["peakUSpread"]))
            for r in movers) + ".")
    if still:
        L.append("- Within the spread (no difference): " + ", ".join("*%s* (%+.1f kPa)" % (r["key"], r["deltaPeakU"])
                                                              for r in still) + ".")
    eff = by.get("ms-effectiveStress")
    target = ref or mesh
    if eff and target:
        gap0 = abs(base["peakU"] - target["peakU"])
        gap1 = abs(eff["peakU"] - target["peakU"])
        s = max(x for x in (eff["peakUSpread"], target["peakUSpread"], 0.0) if math.isfinite(x))
        L.append("- With `poreForces effectiveStress` the measurement spheres' peak u is %s kPa against the %s's %s "
                 "(gap %s kPa, %s the spread %s kPa; with the paper's pore forces the gap is %s kPa): the paper's "
                 "eqs 6-7 push every pair of balls apart with about P πr² even when P is uniform, the contacts carry "
                 "that as an internal stress, and a servo holding the total σ3 then unloads the skeleton early "
                 "(doc/porePressure.md, \"Why poreForces effectiveStress exists\"), so u stops rising."
                 % (g(eff["peakU"]), "reference" if ref else "meshDarcy default", g(target["peakU"]), g(gap1),
                    "within" if gap1 <= s else "beyond", g(s), g(gap0)))
    if ref:
        cands = [r for r in rows if r["key"] != "reference" and math.isfinite(r["errorU"])]
        if cands:
            best = min(cands, key=lambda r: max(r["errorU"], r["errorT"]))
            L.append("- Closest to the reference (%s) by max(error u, error t): *%s* (u %s, t %s)%s."
                     % (ref["reading"], best["key"], g(best["errorU"]), g(best["errorT"]),
                        "; the measurement-sphere default: u %s, t %s" % (g(base["errorU"]), g(base["errorT"]))
                        if best is not base else ""))
    return L


def section(st, pareto, done, out, g, mdTable, writeDat):
    """The README lines of section 5 and its files (couplings.dat, couplings.png)."""
    rows = analyse(st, pareto, done)
    cols = ["key", "n", "peakU", "peakUSpread", "peakT", "peakTSpread", "finalU", "volumetricStrain",
            "volumetricStrainSpread", "uOverBalance", "deltaPeakU", "beyondSpread", "errorU", "errorT"]
    writeDat(os.path.join(out, "couplings.dat"), cols, rows,
             "why the couplings differ: per variant the mean (and sample std) over n specimens [kPa]; deltaPeakU "
             "against %s; beyondSpread: |deltaPeakU| above the larger of the two spreads" % BASELINE)
    L = ["## Why the two couplings differ (section 5)\n"]
    if not rows:
        return L + ["No run of this section has finished.\n"]
    figure(rows, os.path.join(out, "couplings.png"), st.S["strain"])
    L.append("![couplings](couplings.png)\n")
    L.append("The measurement-sphere default (%s) with one reading changed at a time, on the same %d specimens, "
             "shear to %g %%; beside it meshDarcy's default and the reference. `u / balance`: the mean pore "
             "pressure at its peak over the closed specimen's volume balance Kf (e0/e − 1). `change`: of peak u "
             "against the measurement-sphere default; `beyond spread`: larger than the larger of the two sample "
             "stds (else no difference, section 1). Errors against the reference as in the Pareto table. Table: "
             "`couplings.dat`.\n" % (BASELINE, len(st.S["seeds"]), 100*st.S["strain"]))
    L.append(mdTable(["key", "reading", "peakU", "peakT", "volumetricStrain", "uOverBalance", "deltaPeakU",
                      "beyondSpread", "errorU", "errorT"],
                     ["variant", "what it changes", "peak u [kPa]", "peak t [kPa]", "ε_v at the end", "u / balance",
                      "change of peak u [kPa]", "beyond spread", "error u", "error t"], rows,
                     {"peakU": lambda r: "%s ± %s" % (g(r["peakU"]), g(r["peakUSpread"])),
                      "peakT": lambda r: "%s ± %s" % (g(r["peakT"]), g(r["peakTSpread"])),
                      "deltaPeakU": lambda r: "%+.2f" % r["deltaPeakU"]}))
    L.append("\n**What it says** (computed from the table):\n")
    L += conclusions(rows, g)
    L.append("")
    return L
