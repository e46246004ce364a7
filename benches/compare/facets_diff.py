#!/usr/bin/env python3
"""Exact comparison of facet sets printed as cdd H-representations.

    facets_diff.py A.ine B.ine [C.ine ...]

Each file is read with normalize.parse (the last complete block; lrs's restarts handled);
every row b -a1..-ad (b - a.y >= 0) is scaled by a positive factor to a primitive integer
row; the rows are sorted. A file with a repeated facet, an equality (linearity) or a
trivial row is an error. All files must give the same sorted list: prints
`AGREE <facets>` and exits 0, else names the first file that differs and a few rows only
one side has, and exits 1. Linear in the output (no incidences: normalize.py is the full
comparison, for small outputs).
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import normalize  # noqa: E402


def facets(path):
    rep = normalize.read(path)
    if rep.kind != "H" or rep.linearity:
        raise ValueError(f"{path}: expected an H-representation without linearity")
    rows = sorted(normalize.primitive(r) for r in rep.rows)
    for a, b in zip(rows, rows[1:]):
        if a == b:
            raise ValueError(f"{path}: facet {' '.join(map(str, a))} printed twice")
    if any(not any(r[1:]) for r in rows):
        raise ValueError(f"{path}: trivial row")
    return rows


def main():
    paths = sys.argv[1:]
    try:
        sets = [facets(p) for p in paths]
    except (ValueError, OSError) as e:
        print(f"error: {e}")
        return 2
    for p, s in zip(paths[1:], sets[1:]):
        if s != sets[0]:
            a, b = set(sets[0]), set(s)
            only_a = sorted(a - b)[:3]
            only_b = sorted(b - a)[:3]
            print(f"DIFFER: {paths[0]} has {len(sets[0])} facets, {p} has {len(s)}; "
                  f"only in the first: {only_a}; only in the second: {only_b}")
            return 1
    print(f"AGREE {len(sets[0])}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
