#!/usr/bin/env python3
"""Check one `polardual cdv FILE --json` answer for cdv.sh.

    cdv_check.py OUT.json N

Holds (exit 0, prints `edges E inertia (p, z, n) checks ok`) when: the JSON has N
vertices; every entry of "checks" is true; and the inertia is (1, 3, N - 4): exactly one
positive eigenvalue, corank exactly d = 3, the rest negative -- the Colin de Verdiere
property of the paper's M for a 3-polytope with 0 inside (Lovasz 2001; this paper's M is
-1/2 times Lovasz's, MATH.md "Sign convention"), which polardual certifies exactly. Else
prints what failed and exits 1.
"""
import json
import sys


def main():
    path, n = sys.argv[1], int(sys.argv[2])
    try:
        d = json.load(open(path))
    except (OSError, ValueError) as e:
        print(f"FAIL: {path}: {e}")
        return 1
    bad = []
    verts = d.get("vertices")
    nv = len(verts) if isinstance(verts, list) else verts
    if nv != n:
        bad.append(f"{str(nv)[:40]} vertices, expected {n}")
    checks = d.get("checks", {})
    if not checks or not all(v is True for v in checks.values()):
        bad.append(f"checks {str(checks)[:200]}")
    inertia = d.get("inertia") or {}
    got = (inertia.get("positive"), inertia.get("zero"), inertia.get("negative"))
    if got != (1, 3, n - 4):
        bad.append(f"inertia {got} != (1, 3, {n - 4})")
    if bad:
        print("FAIL: " + "; ".join(bad))
        return 1
    edges = d.get("edges")
    print(f"edges {len(edges) if isinstance(edges, list) else edges} inertia {got} checks ok ({d.get('inertia_method')})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
