"""poroDemResults: what the scripts that read poroDEM results share.

- readTable, table, arrays: the whitespace tables poroDemFoam writes
  (postProcessing/triaxial/0/triaxial.dat, consolidation.dat,
  postProcessing/meshDarcy/0/meshDarcy.dat, postProcessing/dem/0/dem.dat),
  columns by the names of their '#' header line; a line with the wrong
  number of columns or unreadable numbers (the partial last line of a file
  the solver is still writing) is left out.
- dictionary, entry: the top-level 'key value;' entries of an OpenFOAM
  dictionary (postProcessing/triaxial/summary, constant/transportProperties,
  system/controlDict).
- inertialNumbers: the inertial number of a triaxial test's rows.
- latestTime: the latest time directory of a case.
- Checks, finish: the checkResults convention, a line 'ok:     <check>' or
  'FAILED: <check>' per check, then 'regression check: passed' (or FAILED)
  and exit status 1 if any failed.

Plain python3; numpy only for arrays() (imported there). Scripts find this
file in bin/tools of the checkout they are in, else in $PORODEM_DIR/bin/tools
(etc/bashrc).
"""
import os
import re
import sys


class ResultsError(Exception):
    """A results file that cannot be read as expected (the message says why)."""


# ----------------------------------------------------------------------------
# Tables
# ----------------------------------------------------------------------------

def readTable(path, require=()):
    """Read a table: return (column names, rows of floats, lines left out).

    The header is the '#' comment line before the data naming the most of
    the columns in require (the first on a tie; without require, the first
    comment line): poroDemFoam writes the column names, then a comment line
    on units and conventions. Comment lines after the data are skipped.
    Raises OSError if the file cannot be read, ResultsError if it has data
    before a header or no header, a column twice, or misses a required
    column."""
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = f.read().splitlines()
    columns = None
    matched = -1
    rows = []
    skipped = 0
    for lineNo, line in enumerate(lines, 1):
        text = line.strip()
        if not text:
            continue
        if text.startswith("#"):
            names = text.lstrip("#").split()
            score = sum(c in names for c in require)
            if not rows and names and score > matched:
                columns, matched = names, score
            continue
        if columns is None:
            raise ResultsError(f"'{path}' line {lineNo}: data before the '#' "
                               "header line naming the columns")
        fields = text.split()
        if len(fields) != len(columns):
            skipped += 1
            continue
        try:
            rows.append([float(x) for x in fields])
        except ValueError:
            skipped += 1
    if columns is None:
        raise ResultsError(f"'{path}' is empty or has no '#' header line "
                           "naming the columns")
    duplicates = sorted({c for c in columns if columns.count(c) > 1})
    if duplicates:
        raise ResultsError(f"'{path}': duplicate column(s) in the header: "
                           + ", ".join(duplicates))
    missing = [c for c in require if c not in columns]
    if missing:
        raise ResultsError(f"'{path}': required column(s) missing from the "
                           "header: " + ", ".join(missing)
                           + " (header: " + " ".join(columns) + ")")
    return columns, rows, skipped


def table(path, require=()):
    """The rows of a table as dicts {column name: float}."""
    columns, rows, _ = readTable(path, require)
    return [dict(zip(columns, row)) for row in rows]


def toArrays(columns, rows):
    """{column name: numpy array} of readTable's columns and rows."""
    import numpy as np
    data = np.array(rows).reshape(len(rows), len(columns))
    return {name: data[:, i] for i, name in enumerate(columns)}


def arrays(path, require=()):
    """A table as {column name: numpy array} (empty arrays without rows)."""
    columns, rows, _ = readTable(path, require)
    return toArrays(columns, rows)


def triaxial(case="."):
    """The rows of <case>/postProcessing/triaxial/0/triaxial.dat as dicts."""
    return table(os.path.join(case, "postProcessing", "triaxial", "0",
                              "triaxial.dat"), require=("axialStrain",))


def consolidation(case="."):
    """The rows of <case>/postProcessing/triaxial/0/consolidation.dat (the
    state at the end of each isotropicConsolidation stage) as dicts."""
    return table(os.path.join(case, "postProcessing", "triaxial", "0",
                              "consolidation.dat"))


# ----------------------------------------------------------------------------
# Dictionaries
# ----------------------------------------------------------------------------

def dictionary(path):
    """The top-level 'key value;' entries of an OpenFOAM dictionary as
    strings (quotes removed; comments, the FoamFile header and other
    sub-dictionaries are skipped). Raises OSError if unreadable."""
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)   # block comments
    entries = {}
    depth = 0
    for line in text.splitlines():
        line = re.sub(r"//.*", "", line).strip()
        if depth == 0:
            m = re.match(r'^([A-Za-z_][\w.:-]*)\s+("?)([^;{}"]*)\2\s*;$', line)
            if m:
                entries[m.group(1)] = m.group(3).strip()
        depth += line.count("{") - line.count("}")
        depth = max(depth, 0)
    return entries


def summary(case="."):
    """The entries of <case>/postProcessing/triaxial/summary."""
    return dictionary(os.path.join(case, "postProcessing", "triaxial",
                                   "summary"))


def entry(path, key):
    """The number of the top-level entry 'key value;' of a dictionary."""
    d = dictionary(path)
    if key not in d:
        raise ResultsError(f"no entry '{key}' in {path}")
    return float(d[key])


def inertialNumbers(case=".", ruBelow=0.5, demProperties=None):
    """The inertial number I = |d eps_a/dt| d sqrt(rho/p') (GDR MiDi 2004:
    quasi-static below ~1e-3) of a triaxial test's rows (triaxial.dat; the
    rate from successive rows, p' their mean; d ballDiameter, rho density of
    constant/demProperties): (its maximum over the rows while u < ruBelow
    sigma'3,0 (of the summary, or of the first row), before liquefaction; its maximum over them
    all, which grows without bound as p' -> 0 at liquefaction).
    demProperties: the file with ballDiameter, if not the case's own (a
    shear that reads its specimen's state has none)."""
    text = open(demProperties or os.path.join(case, "constant", "demProperties")).read()
    d = float(re.search(r"ballDiameter\s+([0-9.eE+-]+);", text).group(1))
    rho = float(re.search(r"^\s*density\s+([0-9.eE+-]+);", text, re.M).group(1))
    rows = triaxial(case)
    s = summary(case)       # sigma3Eff0: cyclic summaries; a monotonic shear: its first row
    s30 = float(s["sigma3Eff0"]) if "sigma3Eff0" in s else rows[0]["sigma3Eff"]
    before = every = 0.0
    for a, b in zip(rows, rows[1:]):
        p = max(0.5*(a["pEff"] + b["pEff"]), 1e-9*s30)
        i = abs(b["axialStrain"] - a["axialStrain"])/(b["time"] - a["time"])*d*(rho/p)**0.5
        every = max(every, i)
        if max(a["porePressure"], b["porePressure"]) < ruBelow*s30:
            before = max(before, i)
    return before, every


# ----------------------------------------------------------------------------
# Time directories
# ----------------------------------------------------------------------------

def latestTime(case="."):
    """The name of the latest time directory of a case ('0.5', '1')."""
    times = [d for d in os.listdir(case) if d.replace(".", "", 1).isdigit()]
    return max(times, key=float)


# ----------------------------------------------------------------------------
# Checks
# ----------------------------------------------------------------------------

def finish(failed, verdict="regression check:"):
    """Print '<verdict> passed' (or FAILED; nothing when verdict is None) and
    exit, with status 1 if anything failed."""
    if verdict is not None:
        print(verdict, "passed" if not failed else "FAILED")
    sys.exit(1 if failed else 0)


class Checks:
    """Counts and prints checks: 'ok:     <name>' or 'FAILED: <name>'."""

    def __init__(self, items=()):
        self.failed = 0
        self.each(items)

    def __call__(self, name, ok):
        print(("ok:     " if ok else "FAILED: ") + name)
        self.failed += not ok
        return ok

    def each(self, items):
        """Check each (name, ok) of items."""
        for name, ok in items:
            self(name, ok)

    def finish(self, verdict="regression check:"):
        finish(self.failed, verdict)
