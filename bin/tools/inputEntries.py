#!/usr/bin/python3
"""inputEntries: the dictionary entries poroDEM's solvers read, found in the
sources, checked against doc/input.md.

    inputEntries.py [--list] [<repository root>]

Scans src/ and applications/solvers/ for the keys the code reads from a
dictionary: string literals passed to get / getOrDefault / found / subDict /
isDict / findDict / subOrEmptyDict / readCount / readCountOrDefault /
readBounded / readModelName / readChoice, the names of the Enum-selected
entries (xxxNames.get/getOrDefault), and every name in the allowed lists of
checkEntries / checkCoeffs (what a dictionary accepts). With --list it
prints them; otherwise it prints the ones doc/input.md does not name (in a
table's first column, as `entry`) and exits 1 if there are any.
"""
import os
import re
import sys

READERS = (r"get|getOrDefault|lookupOrDefault|found|subDict|isDict|findDict|subOrEmptyDict|readCount"
           r"|readCountOrDefault|readBounded|readModelName|readChoice|readPositive|optionalDictionary")
CALL = re.compile(r"\b(?:%s)\s*(?:<[^<>()]*(?:<[^<>()]*>)?[^<>()]*>)?\s*\(\s*(?:[\w.*>\-\[\]]+\s*,\s*)?\"([A-Za-z_][A-Za-z0-9_]*)\"" % READERS)
ENUM = re.compile(r"\w+Names\s*\.\s*(?:get|getOrDefault|lookupOrDefault)\s*\(\s*\"([A-Za-z_]\w*)\"")
ALLOWED = re.compile(r"\b(?:checkEntries|checkCoeffs)\s*\([^;]*?\{([^{}]*)\}", re.S)
WORDLIST = re.compile(r"wordList\s*\{([^{}]*)\}|wordList\s*\(\s*\{([^{}]*)\}\s*\)", re.S)
STRING = re.compile(r"\"([A-Za-z_][A-Za-z0-9_]*)\"")
# Not entries of a case: OpenFOAM's header and the fields of restart files
# are listed in doc/input.md too, but these are the header's own keys
IGNORE = {"FoamFile", "class", "version", "format", "object", "location"}


def sources(root):
    for top in ("src", "applications/solvers"):
        for d, _, files in os.walk(os.path.join(root, top)):
            if "lnInclude" in d or "/Make/" in d + "/":
                continue
            for f in files:
                if f.endswith((".C", ".H", ".cpp", ".hpp")):
                    yield os.path.join(d, f)


def entries(root):
    found = {}
    for path in sources(root):
        text = open(path, encoding="utf-8", errors="replace").read()
        # comments out
        text = re.sub(r"//[^\n]*", "", text)
        text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
        names = set(CALL.findall(text)) | set(ENUM.findall(text))
        for m in ALLOWED.finditer(text):
            names |= set(STRING.findall(m.group(1)))
        for m in WORDLIST.finditer(text):
            body = m.group(1) or m.group(2) or ""
            names |= set(STRING.findall(body))
        for n in names - IGNORE:
            found.setdefault(n, set()).add(os.path.relpath(path, root))
    return found


def documented(root):
    doc = open(os.path.join(root, "doc", "input.md"), encoding="utf-8").read()
    names = set()
    for line in doc.splitlines():
        m = re.match(r"\|\s*(.*?)\s*\|", line)
        if m:
            names |= set(re.findall(r"`([A-Za-z_][A-Za-z0-9_]*)`", m.group(1)))
    return names


def main():
    args = [a for a in sys.argv[1:] if a != "--list"]
    root = args[0] if args else os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..")
    found = entries(root)
    if "--list" in sys.argv:
        for n in sorted(found, key=str.lower):
            print("%-28s %s" % (n, " ".join(sorted(found[n]))))
        return 0
    missing = sorted(set(found) - documented(root), key=str.lower)
    for n in missing:
        print("FAILED: entry '%s' (read in %s) is not in doc/input.md" % (n, ", ".join(sorted(found[n]))))
    print("inputEntries: %d entries read by the code, %d missing from doc/input.md" % (len(found), len(missing)))
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
