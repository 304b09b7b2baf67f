"""Section 4's loose, liquefying test for meshDarcy (issue 19): the tutorial's
specimen generated at the loosest packed void ratio of Table 2 (test 1's
0.914), consolidated drained to 20 kPa and sheared undrained with meshDarcy's
defaults to the set's strain (10 % in the full and quick sets). It must run
to the end without a NaN and without a ball leaving the cell while p' falls
towards 0 and the contacts vanish.

Per run: whether it reached the end (axialStrainFinal of the summary), every
u, t, sigma3 and p' finite (and no "nan" in the log), the most balls outside
the walls at any written state (the shear writes its state `looseWrites`
times), p' at the end and its minimum over p'0, the coordination number at
the start, its minimum and at the end, the class. A solver error is kept as
the run's outcome (with its message), not retried. Used by studies.py.
"""
import os

import numpy as np

import studyLib

LOOSE_E = 0.914     # Table 2, test 1: the loosest packing of the paper


# The shear with the rolling restraint it was consolidated with (as tests
# 1-8), and without it (`rolling none` in the shearing stage, as tests 9-14
# shear; without their drained re-consolidation): the looser behaviour.
VARIANTS = [("md-loose", "with the rolling restraint", None),
            ("md-loose-noRolling", "without the rolling restraint", {"rolling": "none"})]
ZERO = 0.05     # p' below 5 % of p'0: "p' -> 0" (the summary's peak friction angle ignores such states)


def plan(study, Variant, meshDarcy):
    S = study.S
    out = {}
    for key, label, entries in VARIANTS:
        v = Variant(key, "meshDarcy couplingInterval 10, packed e %g (test 1's), %s" % (LOOSE_E, label),
                    meshDarcy(10))
        v.shearEntries = entries
        out[key] = [study.shear("liquefaction", v, 475, s, S["looseStrain"], packedVoidRatio=LOOSE_E,
                                outcome=True, writes=S["looseWrites"]) for s in S["looseSeeds"]]
    return out


def analyse(study, runs, done):
    target = study.S["looseStrain"]
    rows = []
    for key, label, _ in VARIANTS:
        rows += [dict(r, variant=key, shear=label) for r in analyseCases(runs[key], target, done)]
    return rows


def analyseCases(cases, target, done):
    rows = []
    for case in cases:
        seed = int(case.rsplit("-s", 1)[1])
        r = dict(seed=seed, case=case)
        if not done(case):
            r.update(outcome="not run")
            rows.append(r)
            continue
        info = studyLib.Run("", case, None).info()
        r["cpu"] = info["cpu"]
        log = open(os.path.join(case, "log.poroDemFoam"), errors="replace").read()
        try:
            c = studyLib.results.arrays(os.path.join(case, "postProcessing", "triaxial", "0", "triaxial.dat"),
                                        require=("axialStrain", "porePressure", "pEff", "coordination"))
        except Exception:
            c = None
        if c is None or not len(c["axialStrain"]):
            r.update(outcome="crashed", detail=studyLib.lastError(os.path.join(case, "log.poroDemFoam")))
            rows.append(r)
            continue
        s = studyLib.results.summary(case) if info["status"] == 0 else {}
        eps = c["axialStrain"]
        finite = all(np.all(np.isfinite(c[k])) for k in ("porePressure", "t", "sigma3", "pEff")) and \
            " nan" not in log.lower()
        worst, when, checked = studyLib.particlesOutsideEver(case)
        p0 = c["pEff"][0]
        r.update(N=int(float(s.get("nParticles", "nan"))) if s else None, e0=float(c["voidRatio"][0]),
                 strain=float(eps[-1]), reached=bool(eps[-1] >= 0.999*target), finite=bool(finite),
                 outside=worst, outsideAt=when, states=checked,
                 pEndRatio=float(np.mean(c["pEff"][eps >= 0.9*eps[-1]])/p0),
                 pMinRatio=float(np.min(c["pEff"])/p0), peakU=float(np.max(c["porePressure"]))/1e3,
                 coordStart=float(c["coordination"][0]), coordMin=float(np.min(c["coordination"])),
                 coordEnd=float(np.mean(c["coordination"][eps >= 0.9*eps[-1]])),
                 sigma3Dev=float(np.max(np.abs(c["sigma3"] - 20e3))/20e3),
                 behaviour=s.get("behaviour", "?"))
        r["liquefied"] = r["pEndRatio"] < 0.25     # the loose class's p'f/p'0 criterion (TriaxialTest.hpp)
        r["throughZero"] = r["pMinRatio"] < ZERO
        if info["status"] != 0:
            r.update(outcome="stopped", detail=info.get("error", ""))
        elif not finite:
            r.update(outcome="NaN")
        elif worst:
            r.update(outcome="balls outside", detail="%d at t = %s" % (worst, when))
        elif not r["reached"]:
            r.update(outcome="short", detail="ended at %.4g" % eps[-1])
        else:
            r.update(outcome="to the end")
        rows.append(r)
    return rows


def figure(runs, done, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    cases = [(k, c) for k, _, _ in VARIANTS for c in runs[k] if done(c)]
    for i, (key, case) in enumerate(cases):
        try:
            a = studyLib.results.arrays(os.path.join(case, "postProcessing", "triaxial", "0", "triaxial.dat"))
        except Exception:
            continue
        e = 100*a["axialStrain"]
        lab = "%s, seed %s" % (key.replace("md-loose", "restraint").replace("restraint-noRolling", "no restraint"),
                               case.rsplit("-s", 1)[1])
        axes[0].plot(e, a["porePressure"]/1e3, color="C%d" % i, label=lab + ": u")
        axes[0].plot(e, a["pEff"]/1e3, "--", color="C%d" % i, label=lab + ": p'")
        axes[1].plot(a["pEff"]/1e3, a["q"]/1e3, color="C%d" % i, label=lab)
        axes[2].plot(e, a["coordination"], color="C%d" % i, label=lab)
    axes[0].set_xlabel("axial strain [%]")
    axes[0].set_ylabel("u, p' [kPa]")
    axes[1].set_xlabel("p' [kPa]")
    axes[1].set_ylabel("q [kPa]")
    axes[2].set_xlabel("axial strain [%]")
    axes[2].set_ylabel("coordination number")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("the loose, liquefying test with meshDarcy (packed e %g, 20 kPa, undrained)" % LOOSE_E, fontsize=9)
    studyLib.saveFigure(fig, path, dpi=120)
    plt.close(fig)


def section(study, runs, done, out, g, mdTable, writeDat):
    rows = analyse(study, runs, done)
    cols = ["variant", "seed", "N", "e0", "outcome", "strain", "reached", "finite", "outside", "states", "peakU",
            "pEndRatio", "pMinRatio", "throughZero", "liquefied", "coordStart", "coordMin", "coordEnd", "sigma3Dev",
            "behaviour", "cpu", "detail"]
    writeDat(os.path.join(out, "liquefaction.dat"), cols, rows,
             "the loose, liquefying test with meshDarcy: per shear and seed (peakU [kPa]; pEndRatio, pMinRatio: "
             "p' at the end (mean over the last 10 %) and its minimum over p'0; throughZero: pMinRatio < 0.05; "
             "liquefied: pEndRatio < 0.25; outside: the most balls beyond the walls at any of `states` written "
             "states; sigma3Dev: max |sigma3 - 20 kPa| / 20 kPa; cpu [s])")
    figure(runs, done, os.path.join(out, "liquefaction.png"))
    L = ["## The loose, liquefying test (meshDarcy)\n", "![liquefaction](liquefaction.png)\n",
         "The tutorial's specimen generated at test 1's packed void ratio %g (the loosest of Table 2), "
         "consolidated drained to 20 kPa with the rolling restraint, sheared undrained with meshDarcy's defaults "
         "(couplingInterval 10) to %g %% on seeds %s, with the restraint (as tests 1–8) and without it (`rolling "
         "none` in the shearing stage, as tests 9–14 shear, without their drained re-consolidation), the state "
         "written %d times over the shear. A run passes when it reaches the end, every u, t, σ3 and p′ is "
         "finite and no ball is outside the walls at any written state. `p′ → 0`: p′ fell below %g p′0 at some "
         "row; `liquefied`: p′ at the end below 0.25 p′0 (the loose class's criterion). Table: "
         "`liquefaction.dat`.\n" % (LOOSE_E, 100*study.S["looseStrain"],
                                     ", ".join(map(str, study.S["looseSeeds"])), study.S["looseWrites"], ZERO)]
    L.append(mdTable(["shear", "seed", "N", "e0", "outcome", "strain", "finite", "outside", "states", "peakU",
                      "pEndRatio", "pMinRatio", "throughZero", "liquefied", "coordStart", "coordMin", "coordEnd",
                      "sigma3Dev", "behaviour", "cpu", "detail"],
                     ["shear", "seed", "N", "e0", "outcome", "strain reached", "all finite", "balls outside (max)",
                      "states checked", "peak u [kPa]", "p'end/p'0", "p'min/p'0", "p′ → 0", "liquefied",
                      "coordination at start", "min", "end", "max \\|σ3 − 20 kPa\\|/20 kPa", "class", "CPU [s]",
                      "detail"],
                     [dict(r, strain=g(100*r["strain"]) + " %" if r.get("strain") is not None else "—",
                           detail=r.get("detail", "")[:300]) for r in rows]))
    ran = [r for r in rows if r["outcome"] != "not run"]
    if not ran:
        return L + ["\nNo run of this section has finished.\n"]
    L.append("\n**What it says** (computed from the table):\n")
    for key, label, _ in VARIANTS:
        sel = [r for r in ran if r["variant"] == key]
        if not sel:
            continue
        end = [r for r in sel if r["outcome"] == "to the end"]
        zero = [r for r in sel if r.get("throughZero")]
        liq = [r for r in sel if r.get("liquefied")]
        L.append("- Sheared %s: %d of %d runs reached %g %% with every value finite and no ball outside the walls "
                 "at any written state%s. p′ → 0 in %d (%s), the coordination number falling to %s at its lowest "
                 "(from %s at the start); liquefied at the end in %d (p′end/p′0 %s); classes %s." % (
                     label, len(end), len(sel), 100*study.S["looseStrain"], "" if len(end) == len(sel) else
                     "; not: " + "; ".join("seed %d: %s (%s)" % (r["seed"], r["outcome"], r.get("detail", ""))
                                           for r in sel if r not in end),
                     len(zero), ", ".join("seed %d: p′min/p′0 %s" % (r["seed"], g(r["pMinRatio"])) for r in zero)
                     or "none",
                     ", ".join(g(r["coordMin"]) for r in sel if "coordMin" in r),
                     ", ".join(g(r["coordStart"]) for r in sel if "coordStart" in r), len(liq),
                     ", ".join(g(r["pEndRatio"]) for r in sel if "pEndRatio" in r),
                     ", ".join(r.get("behaviour", "?") for r in sel)))
    both = [r for r in ran if r.get("throughZero") and r["outcome"] == "to the end"]
    if both:
        L.append("- So meshDarcy runs through p′ → 0 (the contacts' load gone, the water carrying σ3) and on to "
                 "the end in %d run(s) without a NaN or a ball leaving the cell." % len(both))
    L.append("")
    return L
