#!/usr/bin/env python3
"""normaliz input and output for hull.sh: normaliz computes the support hyperplanes of the
cone over the points, so a V->H run goes through this converter both ways.

    normaliz_io.py to-in FILE.ext PROJECT.in     cdd points -> normaliz `cone` input
    normaliz_io.py from-cst PROJECT.cst OUT.ine  normaliz support hyperplanes -> cdd H-rep

to-in: each point row `1 x1..xd` (cdd) becomes the integer cone generator
(q*x1, .., q*xd, q) with q the least common denominator of the row (the cone over the
polytope, homogenizing coordinate last). Rays and `linearity` are not supported (exit 2).
from-cst: a support hyperplane h of that cone, h.(x, 1) >= 0, is the cdd row
`h_{d+1} h_1 .. h_d` (b - a.y >= 0 with b = h_{d+1}, -a = (h_1..h_d)); the equations of
the .cst file (lower-dimensional input) become `linearity` rows.
"""
import sys
from fractions import Fraction
from math import lcm
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import normalize  # noqa: E402


def to_in(ext, out):
    rep = normalize.read(ext)
    if rep.kind != "V" or rep.linearity or any(r[0] != 1 for r in rep.rows):
        raise ValueError(f"{ext}: normaliz route supports bounded V input (points only)")
    lines = [f"amb_space {rep.d + 1}", f"cone {len(rep.rows)}"]
    for r in rep.rows:
        q = lcm(*(Fraction(x).denominator for x in r[1:]))
        lines.append(" ".join(str(int(x * q)) for x in r[1:]) + f" {q}")
    Path(out).write_text("\n".join(lines) + "\n")


def matrices(path):
    """The matrices of a .cst file: `rows cols`, rows, then a type name; in order."""
    tok = Path(path).read_text().split()
    i, out = 0, {}
    while i < len(tok):
        m, n = int(tok[i]), int(tok[i + 1])
        i += 2
        rows = [[int(x) for x in tok[i + k * n:i + (k + 1) * n]] for k in range(m)]
        i += m * n
        name = tok[i] if i < len(tok) else ""
        i += 1
        out.setdefault(name, rows)
    return out


def from_cst(cst, out):
    mats = matrices(cst)
    ineq, eqs = mats.get("inequalities", []), mats.get("equations", [])
    rows = [[h[-1], *h[:-1]] for h in eqs + ineq]
    if not rows:
        raise ValueError(f"{cst}: no support hyperplanes")
    lines = ["* normaliz support hyperplanes (benches/compare/normaliz_io.py)", "H-representation"]
    if eqs:
        lines.append(f"linearity {len(eqs)} " + " ".join(str(i + 1) for i in range(len(eqs))))
    lines += ["begin", f"{len(rows)} {len(rows[0])} integer"]
    lines += [" ".join(map(str, r)) for r in rows]
    lines.append("end")
    Path(out).write_text("\n".join(lines) + "\n")


def main():
    cmd, src, dst = sys.argv[1:4]
    try:
        (to_in if cmd == "to-in" else from_cst)(src, dst)
    except (ValueError, OSError, IndexError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
