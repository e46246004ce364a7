#!/usr/bin/env python3
"""Exact comparison of two files of Wachspress coordinates, one point per line.

    coords_diff.py POLARDUAL_OUT PEER_OUT

POLARDUAL_OUT is `polardual coords FILE --points PTS` (a `#` header line, then per point
its location and one coordinate per vertex); PEER_OUT has one line of coordinates per
point (the CGAL programs of cgal/). Every coordinate is compared as an exact rational:
lines that are identical as text are equal (both sides print p/q in lowest terms), any
other line is compared value by value with fractions.Fraction, so a peer that prints
`2/1` or `0.5` is still read exactly. Exit 0 and `AGREE n` if all n points agree, else
exit 1 naming the first differing point (0-based).
"""
import sys
from fractions import Fraction


def main():
    pd_path, peer_path = sys.argv[1:3]
    n = 0
    with open(pd_path) as a, open(peer_path) as b:
        a_lines = (ln for ln in a if not ln.startswith("#"))
        for la, lb in zip(a_lines, b):
            loc, _, vals = la.partition(" ")
            if vals.rstrip("\n") != lb.rstrip("\n"):
                fa = [Fraction(x) for x in vals.split()]
                fb = [Fraction(x) for x in lb.split()]
                if fa != fb:
                    print(f"DIFFER at point {n} ({loc}): polardual {vals.strip()[:200]} | peer {lb.strip()[:200]}")
                    return 1
            n += 1
        rest_a, rest_b = next(a_lines, None), next(b, None)
    if rest_a is not None or rest_b is not None:
        print(f"DIFFER: different number of points (first {n} agree)")
        return 1
    print(f"AGREE {n}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
