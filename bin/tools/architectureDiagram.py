#!/usr/bin/python3
"""architectureDiagram: draw doc/architecture.png, the layers of poroDEM and
the libraries each links, from the code itself (src/*/Make/files for the
library names, src/*/Make/options for what they link, and the project
#includes of each layer's sources for what it sees).

    architectureDiagram.py [<repository root>]

Exits 1 (and says which) if a layer includes a layer above it.
"""
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LAYERS = ["dem", "porePressure", "laboratory", "foamIO", "parallel", "coupling", "simulation"]
APPS = ["poroDemFoam", "darcyFoam"]


def libraryName(d):
    text = open(os.path.join(d, "Make", "files")).read()
    m = re.search(r"(?:LIB|EXE)\s*=\s*\S*/(?:lib)?(\w+)", text)
    return m.group(1) if m else os.path.basename(d)


def links(d):
    text = open(os.path.join(d, "Make", "options")).read()
    return re.findall(r"-l(\w+)", text)


def includedLayers(d):
    seen = set()
    for top, _, files in os.walk(d):
        if "lnInclude" in top or "/Make" in top:
            continue
        for f in files:
            if f.endswith((".C", ".H", ".cpp", ".hpp")):
                for inc in re.findall(r'#include\s+"(\w+)/', open(os.path.join(top, f), errors="replace").read()):
                    if inc in LAYERS:
                        seen.add(inc)
    return seen


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..")
    nodes = [(l, os.path.join(root, "src", l)) for l in LAYERS] + \
            [(a, os.path.join(root, "applications", "solvers", a)) for a in APPS]
    lib = {name: libraryName(d) for name, d in nodes}
    byLib = {v: k for k, v in lib.items()}
    bad = []
    for i, l in enumerate(LAYERS):
        above = includedLayers(os.path.join(root, "src", l)) & set(LAYERS[i + 1:])
        bad += ["%s includes %s" % (l, a) for a in sorted(above)]

    fig, ax = plt.subplots(figsize=(9, 6.5))
    pos = {l: (0.0, i) for i, l in enumerate(LAYERS)}
    pos["poroDemFoam"] = (-0.9, len(LAYERS))
    pos["darcyFoam"] = (0.9, len(LAYERS))
    deps = {name: {byLib[t] for t in links(d) if t in byLib and byLib[t] != name} for name, d in nodes}

    def reach(n, seen=None):
        seen = set() if seen is None else seen
        for m in deps[n]:
            if m not in seen:
                seen.add(m)
                reach(m, seen)
        return seen
    # Only the direct links (a link also reachable through another is implied)
    direct = {n: {m for m in deps[n] if not any(m in reach(o) for o in deps[n] - {m})} for n in deps}
    for name, d in nodes:
        x, y = pos[name]
        openfoam = name not in ("dem", "porePressure", "laboratory")
        ax.text(x, y, "%s\n%s" % ("src/" + name if name in LAYERS else name, "lib" + lib[name] if name in LAYERS
                                  else "solver"), ha="center", va="center", fontsize=9,
                bbox=dict(boxstyle="round", fc="#dbe9f6" if openfoam else "#e8f3e0", ec="k"))
        for target in sorted(direct[name]):
            tx, ty = pos[target]
            rad = 0.0 if (tx == x and abs(ty - y) == 1) or tx != x else 0.5
            ax.annotate("", xy=(tx, ty + 0.28), xytext=(x, y - 0.28),
                        arrowprops=dict(arrowstyle="->", color="0.35", lw=1.0,
                                        connectionstyle="arc3,rad=%g" % rad))
    ax.set_xlim(-2, 2)
    ax.set_ylim(-0.7, len(LAYERS) + 0.7)
    ax.axis("off")
    ax.set_title("poroDEM layers (green: no OpenFOAM type; arrows: direct links, from Make/options)",
                 fontsize=9)
    out = os.path.join(root, "doc", "architecture.png")
    fig.savefig(out, dpi=120, bbox_inches="tight")
    print("architectureDiagram: wrote %s" % out)
    for b in bad:
        print("FAILED: upward include: %s" % b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
