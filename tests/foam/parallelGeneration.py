#!/usr/bin/python3
"""Checks of tests/foam/parallelGeneration (its header): the specimens as
generated (<case>/0/uniform; processor*/0/uniform: each rank writes its
part of the state, joined here) and one step later (6e-06)."""
import glob
import math
import re
import sys

work = sys.argv[1]
R_CELL, H_CELL = 0.05, 0.20   # the tutorial's cell (diameter 0.10, height 0.20)
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def parts(case, parallel, time="0"):
    """The time directories holding the state: the case's, or every processor's (its part)."""
    if not parallel:
        return [f"{work}/{case}/{time}"]
    return sorted(glob.glob(f"{work}/{case}/processor[0-9]*/{time}"))


def state(case, parallel, time="0"):
    dirs = parts(case, parallel, time)
    balls = {}
    for d in dirs:
        with open(f"{d}/uniform/demParticles.dat") as f:
            for line in f:
                if line.startswith("#") or not line.strip():
                    continue
                v = line.split()
                balls[int(v[0])] = v[1:]   # the text as written: exact comparisons
    return balls, dirs


def raw(dirs, name):
    lines = []
    for d in dirs:
        with open(f"{d}/uniform/{name}") as f:
            lines += [l for l in f if not l.startswith("# poroDEM particle states, time")]
    return lines


def specimen_line(case):
    with open(f"{work}/{case}/log.poroDemFoam") as f:
        log = f.read()
    m = re.search(r"Specimen: (\d+) balls, packed void ratio ([0-9.eE+-]+)", log)
    return int(m.group(1)), float(m.group(2))


def packing(balls):
    """Ball-ball contacts per ball and the largest overlap over the radius; balls outside the cell."""
    b = [tuple(float(x) for x in v[:4]) for v in balls.values()]
    cell = {}
    h = 2.2*max(r for *_, r in b)
    for k, (x, y, z, r) in enumerate(b):
        cell.setdefault((int(x//h), int(y//h), int(z//h)), []).append(k)
    contacts, worst = 0, 0.0
    for k, (x, y, z, r) in enumerate(b):
        cx, cy, cz = int(x//h), int(y//h), int(z//h)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for j in cell.get((cx + dx, cy + dy, cz + dz), []):
                        if j <= k:
                            continue
                        xj, yj, zj, rj = b[j]
                        gap = math.sqrt((x - xj)**2 + (y - yj)**2 + (z - zj)**2) - r - rj
                        if gap < 0:
                            contacts += 1
                            worst = max(worst, -gap/min(r, rj))
    outside = sum(1 for x, y, z, r in b if math.hypot(x, y) > R_CELL or z < 0 or z > H_CELL)
    return 2.0*contacts/len(b), worst, outside


serial, serialDir = state("serial", False)
same, sameDir = state("sameOn2", True)
a, aDir = state("dist2a", True)
bb, bDir = state("dist2b", True)

check(same == serial, f"distributed no on 2 ranks: the serial specimen exactly ({len(same)} balls, by id)")
for time in ("0", "6e-06"):
    da, db = state("dist2a", True, time)[1], state("dist2b", True, time)[1]
    same_bits = all(raw(da, n) == raw(db, n) for n in ("demParticles.dat", "demContacts.dat", "demWalls.dat"))
    check(same_bits, f"distributed on 2 ranks, run twice: demParticles, demContacts, demWalls at {time} identical")
check(sorted(a) == sorted(serial), f"distributed: the serial ids ({len(a)} balls)")
check(all(a[i][3] == serial[i][3] for i in serial), "distributed: the serial radii (as written, 17 digits)")
ns, es = specimen_line("serial")
na, ea = specimen_line("dist2a")
check(ns == na and abs(ea - es) <= 1e-12*es, f"Specimen line: {na} balls, packed e {ea} (serial {ns}, {es})")
s1, s2 = state("short1", False)[0], state("short2", True)[0]
check(sorted(s1) == sorted(s2), "short growth: the same ids")
dx = max(max(abs(float(s1[i][k]) - float(s2[i][k])) for k in range(3))/float(s1[i][3]) for i in s1)
# (velocities are zeroed at the end of growth: the contact forces of its last step)
fmax = max(max(abs(float(s1[i][k])) for k in (10, 11, 12)) for i in s1)
df = max(max(abs(float(s1[i][k]) - float(s2[i][k])) for k in (10, 11, 12)) for i in s1)/fmax
check(dx <= 1e-9 and df <= 1e-9, f"short growth distributed = serial to round-off: positions {dx:.1e} r, forces {df:.1e} |f|max")
zs, ws, os_ = packing(serial)
za, wa, oa = packing(a)
print(f"coordination serial {zs:.4f}, distributed {za:.4f}; largest overlap/r serial {ws:.3e}, distributed {wa:.3e}")
check(oa == 0 and os_ == 0, f"every ball inside the cell (outside: serial {os_}, distributed {oa})")
check(wa <= 2.0*ws, "distributed: largest overlap within 2 x the serial one")
check(a != serial, "distributed: another specimen than the serial one (the distributed step ran)")
print("parallelGeneration: " + ("all checks passed" if not failures else f"{len(failures)} check(s) failed"))
sys.exit(1 if failures else 0)
