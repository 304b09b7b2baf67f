"""Section 4's limits (issue 19; issue 18's k -> 0 check): meshDarcy against
the couplings it must approach, on the same specimens.

- stiff water that equalises inside the specimen (Kf = 2.1e9 Pa, the
  tutorial's k = 1e-3 m/s) against `constantVolume` (the undrained limit:
  the specimen's volume fixed, the water's pressure uniform);
- stiff water in nearly impermeable cells (Kf = 2.1e9 Pa, k = 1e-7 m/s,
  `pressureInterpolation kernel`: with the default cellPoint force it
  drifts, doc/meshDarcy.md "k -> 0") against `constantVolume`: each cell
  keeps its own water, so it is not expected to reach it;
- fast drainage through drained plates (0/p fixedValue 0 on top and bottom,
  Kf = 2.1e6 Pa, k = 1 m/s) against the drained test (`couplingModel none`).

Errors as in the Pareto table (curveError.py, RMS over the limit's peak),
each pair on the same specimen; "approaches" when both errors are below
the spread between the limit's own specimens (issue 19, section 1); for the
drained limit, whose u is 0, t only and the largest |u|. Used by studies.py.
"""
import itertools
import math
import os

import numpy as np

import curveError
import seedEnsemble
import studyLib


def pairs(meshDarcy):
    """(key, label, variant coupling, transport, drained patches, limit key)."""
    stiff = {"fluidBulkModulus": 2.1e9, "permeability": 1e-3}
    tight = {"fluidBulkModulus": 2.1e9, "permeability": 1e-7}
    kernel = dict(meshDarcy(10), pressureInterpolation="kernel")
    return [
        ("md-Kf2.1e9-k1e-3", "meshDarcy, Kf 2.1e9 Pa, k 1e-3 m/s (water equalises in the specimen)",
         meshDarcy(10), stiff, (), "constantVolume"),
        ("md-Kf2.1e9-k1e-7-kernel", "meshDarcy, Kf 2.1e9 Pa, k 1e-7 m/s, pressureInterpolation kernel "
         "(each cell keeps its water)", kernel, tight, (), "constantVolume"),
        ("md-k1-drainedPlates", "meshDarcy, Kf 2.1e6 Pa, k 1 m/s, plates drained (p = 0 on top and bottom)",
         meshDarcy(10), {"permeability": 1.0}, ("top", "bottom"), "drained"),
    ]


LIMITS = {"constantVolume": {"model": "constantVolume"}, "drained": {"model": "none"}}


def plan(study, Variant, meshDarcy):
    """Adds the runs to the study; returns {key: [cases]} per variant and limit."""
    S = study.S
    out = {}
    for key, coupling in LIMITS.items():
        v = Variant(key, key, coupling)
        out[key] = [study.shear("limits", v, 475, s, S["limitStrain"]) for s in S["limitSeeds"]]
    for key, label, coupling, transport, drained, limit in pairs(meshDarcy):
        v = Variant(key, label, coupling, drained=drained)
        out[key] = [study.shear("limits", v, 475, s, S["limitStrain"], transport=transport) for s in S["limitSeeds"]]
    return out


def analyse(study, runs, done):
    hi = study.S["limitStrain"]
    rows = []
    for key, label, coupling, transport, drained, limit in pairs(lambda ci: {}):
        lim = [c for c in runs[limit] if done(c)]
        got = [(a, b) for a, b in zip(runs[limit], runs[key]) if done(a) and done(b)]
        row = dict(key=key, label=label, limit=limit, n=len(got))
        if not got:
            rows.append(row)
            continue
        errs = [curveError.error(a, b, 0, hi) for a, b in got]
        spread = [curveError.error(a, b, 0, hi) for a, b in itertools.combinations(lim, 2)]

        def ms(x):
            x = [v for v in x if math.isfinite(v)]
            return (float(np.mean(x)) if x else float("nan"),
                    float(np.std(x, ddof=1)) if len(x) > 1 else float("nan"))
        row["errorU"], row["errorUSpread"] = ms([e["errorU"] for e in errs])
        row["errorT"], row["errorTSpread"] = ms([e["errorT"] for e in errs])
        row["spreadU"] = ms([e["errorU"] for e in spread])[0]
        row["spreadT"] = ms([e["errorT"] for e in spread])[0]
        row["maxU"] = float(max(np.max(np.abs(studyLib.curves(b)["u"])) for _, b in got))/1e3
        stats = seedEnsemble.ensemble([b for _, b in got], hi)[1][0]
        lstats = seedEnsemble.ensemble([a for a, _ in got], hi)[1][0]
        row["peakU"], row["peakULimit"] = stats["peakU"], lstats["peakU"]
        row["peakT"], row["peakTLimit"] = stats["peakT"], lstats["peakT"]
        uOk = limit == "drained" or (math.isfinite(row["spreadU"]) and row["errorU"] <= row["spreadU"])
        tOk = math.isfinite(row["spreadT"]) and row["errorT"] <= row["spreadT"]
        row["approaches"] = bool(uOk and tOk)
        rows.append(row)
    return rows


def figure(study, runs, done, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    hi = study.S["limitStrain"]
    ps = pairs(lambda ci: {})
    fig, axes = plt.subplots(2, len(ps), figsize=(4.2*len(ps), 6.4), squeeze=False)
    for j, (key, label, _, _, _, limit) in enumerate(ps):
        for name, col in ((limit, "k"), (key, "C0")):
            cases = [c for c in runs[name] if done(c)]
            if not cases:
                continue
            _, _, cv = seedEnsemble.ensemble(cases, hi)
            e = 100*cv["axialStrain"]
            for i, q in enumerate(("u", "t")):
                ax = axes[i][j]
                ax.plot(e, cv[q + "Mean"], "-", color=col, label=name)
                ax.fill_between(e, cv[q + "Min"], cv[q + "Max"], color=col, alpha=0.15)
        for i, q in enumerate(("u", "t")):
            axes[i][j].set_xlabel("axial strain [%]")
            axes[i][j].set_ylabel("%s [kPa] (mean, band: min-max over specimens)" % q, fontsize=7)
            axes[i][j].grid(alpha=0.3)
            axes[i][j].legend(fontsize=7)
        axes[0][j].set_title(label, fontsize=7)
    fig.suptitle("meshDarcy against its limits, same specimens, shear to %g %%" % (100*hi), fontsize=9)
    studyLib.saveFigure(fig, path, dpi=120, rect=(0, 0, 1, 0.95))
    plt.close(fig)


def section(study, runs, done, out, g, mdTable, writeDat):
    rows = analyse(study, runs, done)
    cols = ["key", "limit", "n", "errorU", "errorUSpread", "errorT", "errorTSpread", "spreadU", "spreadT",
            "peakU", "peakULimit", "peakT", "peakTLimit", "maxU", "approaches"]
    writeDat(os.path.join(out, "limits.dat"), cols, rows,
             "meshDarcy against its limits: errors over the limit's peak (mean, sample std over n specimens); "
             "spreadU/T: between the limit's own specimens; peaks [kPa]")
    L = ["## Limits: meshDarcy against constantVolume and drained\n"]
    if not any(r["n"] for r in rows):
        return L + ["No run of this section has finished.\n"]
    figure(study, runs, done, os.path.join(out, "limits.png"))
    L.append("![limits](limits.png)\n")
    L.append("Same specimens (seeds %s), shear to %g %%; errors of u(ε_a) and t(ε_a) against the limit on the "
             "same specimen, over the limit's peak (drained: u is 0, so t only, and the largest |u|); "
             "`approaches`: both errors below the spread between the limit's own specimens. Table: `limits.dat`.\n"
             % (", ".join(map(str, study.S["limitSeeds"])), 100*study.S["limitStrain"]))
    L.append(mdTable(["label", "limit", "n", "errorU", "errorT", "spreadU", "spreadT", "peakU", "peakULimit",
                      "peakT", "peakTLimit", "maxU", "approaches"],
                     ["variant", "limit", "specimens", "error u", "error t", "spread u (limit)", "spread t (limit)",
                      "peak u [kPa]", "limit's", "peak t [kPa]", "limit's", "max |u| [kPa]", "approaches"],
                     [r for r in rows if r["n"]],
                     {"errorU": lambda r: "—" if r["limit"] == "drained" else "%s ± %s" % (g(r["errorU"]), g(r["errorUSpread"])),
                      "errorT": lambda r: "%s ± %s" % (g(r["errorT"]), g(r["errorTSpread"])),
                      "spreadU": lambda r: "—" if r["limit"] == "drained" else g(r["spreadU"])}))
    L.append("\n**What it says** (computed from the table):\n")
    for r in rows:
        if not r["n"]:
            continue
        L.append("- *%s* %s *%s* (error t %s against the spread %s%s)." % (
            r["label"], "approaches" if r["approaches"] else "does not approach", r["limit"], g(r["errorT"]),
            g(r["spreadT"]), "" if r["limit"] == "drained" else ", error u %s against %s" % (g(r["errorU"]), g(r["spreadU"]))))
    by = {r["key"]: r for r in rows if r["n"]}
    eq, tight = by.get("md-Kf2.1e9-k1e-3"), by.get("md-Kf2.1e9-k1e-7-kernel")
    if eq and tight and eq["approaches"] and not tight["approaches"]:
        L.append("- So `constantVolume` is the limit of stiff water that still equalises inside the specimen during "
                 "the loading, not of k → 0, where each cell keeps its own water: a stiffer constraint than a "
                 "fixed total volume (doc/meshDarcy.md, \"k → 0\").")
    L.append("")
    return L
