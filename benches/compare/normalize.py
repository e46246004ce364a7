#!/usr/bin/env python3
"""Canonical form of a polyhedron's H- and V-representation, for comparing hull tools exactly.

    normalize.py OUTPUT [--input INPUT]

OUTPUT is what a tool printed: scdd_gmp's .ine/.ext, lrs's stdout, or polardual's
`--out ine|ext`; INPUT is the file that was given to the tool (the other representation).
All of these are cdd format: free text, an `H-representation`/`V-representation` keyword,
optional `linearity k i1..ik`, `begin`, `m n numtype` (lrs: `***** n numtype`), rows, `end`.
H rows `b -a1..-ad` mean b - a.y >= 0; V rows `1 v..` are points, `0 r..` rays.

Canonical form (plain text, stable, diffable), computed exactly with Fraction:
  * equalities (H linearity) as the reduced row echelon basis, each row primitive integer;
    lines (V linearity) the same;
  * H rows reduced modulo the equalities, scaled (positive factor) to primitive integers,
    sorted; the trivial row `c 0 .. 0` (c > 0, "1 >= 0", printed by cdd and lrs for
    unbounded input) is dropped;
  * V points reduced modulo the lines, as reduced fractions; rays as primitive integer
    directions; sorted, points first; vertex index = position in this list;
  * given INPUT, the other side is derived from INPUT and OUTPUT: the input rows that are
    extreme (vertices / extreme rays, resp. facets / equalities), deduplicated;
  * incidence: for each facet (in canonical order) the sorted canonical vertex/ray indices
    on it.
The side a tool printed is kept with multiplicities (a tool printing a row twice differs).
"""
import argparse
import sys
from fractions import Fraction
from math import gcd, lcm


# ---------------------------------------------------------------- parsing
class Rep:
    def __init__(self, kind, rows, linearity, cols):
        self.kind = kind            # 'H' or 'V'
        self.rows = rows            # list of lists of Fraction, each of length d+1
        self.linearity = linearity  # set of 0-based row indices
        self.d = cols - 1


def parse(text, default_kind=None):
    """Parse the last representation block in `text`. lrs's hybrid arithmetic restarts on
    overflow (64-bit, 128-bit, then GMP) after having printed part of a block, so a
    keyword or `begin` seen later starts over, and a cut-off block is discarded."""
    kind, lin, rows, cols, state = default_kind, set(), [], None, "pre"
    for raw in text.splitlines():
        line = raw.strip()
        if not line or line.startswith("*") and not line.startswith("*****"):
            continue
        low = line.lower()
        if low.startswith(("h-representation", "v-representation")):
            kind, lin, rows, cols, state = low[0].upper(), set(), [], None, "pre"
            continue
        if low == "begin":
            rows, cols, state = [], None, "size"
            continue
        if state in ("pre", "done", "cut"):
            if state == "pre" and low.startswith("linearity"):
                f = line.split()
                lin = {int(x) - 1 for x in f[2:2 + int(f[1])]}
            continue  # free text before begin, options after end
        if state == "size":  # "m n numtype" (cdd) or "***** n numtype" (lrs)
            f = line.split()
            size, cols, state = (None if f[0].startswith("*") else int(f[0])), int(f[1]), "rows"
            continue
        if low.startswith("end"):
            if size is not None and size != len(rows):
                raise ValueError(f"header says {size} rows, block has {len(rows)}")
            state = "done"
            continue
        try:
            row = [Fraction(x) for x in line.split()]
        except ValueError:
            state, cut = "cut", raw  # block cut off (lrs restart) unless nothing follows
            continue
        if len(row) != cols:
            raise ValueError(f"row has {len(row)} entries, expected {cols}: {raw!r}")
        rows.append(row)
    if state == "cut":
        raise ValueError(f"not a number: {cut!r}")
    if kind is None or cols is None or state != "done":
        raise ValueError("no complete cdd H-/V-representation block (begin .. end)")
    return Rep(kind, rows, lin, cols)


def read(path):
    text = open(path).read()
    default = "H" if path.endswith(".ine") else "V" if path.endswith(".ext") else None
    return parse(text, default)


# ---------------------------------------------------------------- exact linear algebra
def primitive(row):
    """Positive multiple of a rational vector with coprime integer entries."""
    m = lcm(*(Fraction(x).denominator for x in row))
    ints = [int(x * m) for x in row]
    g = 0
    for x in ints:
        g = gcd(g, x)
    return tuple(x // g for x in ints) if g else tuple(ints)


def rref(rows, order, limit=None):
    """Reduced row echelon form, pivots searched in column order `order`; rows primitive."""
    m = [list(map(Fraction, r)) for r in rows]
    basis = []  # (pivot column, row with 1 at pivot)
    for r in m:
        if len(basis) == (limit or len(order)):
            break  # full rank, or as much as the caller needs
        for p, b in basis:
            if r[p]:
                r = [x - r[p] * y for x, y in zip(r, b)]
        piv = next((c for c in order if r[c]), None)
        if piv is None:
            continue
        r = [x / r[piv] for x in r]
        basis = [(p, [x - b[piv] * y for x, y in zip(b, r)]) for p, b in basis]
        basis.append((piv, r))
    basis.sort(key=lambda pb: order.index(pb[0]))
    return basis


def reduce(row, basis):
    row = list(map(Fraction, row))
    for p, b in basis:
        if row[p]:
            row = [x - row[p] * y for x, y in zip(row, b)]
    return row


def rank(rows, limit=None):
    """Rank, or `limit` if it is at least that."""
    if not rows:
        return 0
    return len(rref(rows, list(range(len(rows[0]))), limit))


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


# ---------------------------------------------------------------- canonical pieces
def fmt(x):
    x = Fraction(x)
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


class Canon:
    """Canonical H (equalities, facets) and V (points, rays, lines) of one polyhedron."""

    def __init__(self, d):
        self.d = d
        self.equalities, self.facets = [], []       # primitive int tuples, cdd H convention
        self.lines, self.points, self.rays = [], [], []  # int tuples / Fraction tuples
        self.point_src, self.ray_src = [], []       # input row index of each (derived side)
        self.dropped_trivial = 0

    # homogeneous generators as primitive integer vectors (same signs of h.g), in
    # canonical index order (points then rays)
    def generators(self):
        return [primitive((1, *p)) for p in self.points] + [(0, *r) for r in self.rays]

    def incidence(self):
        gens = self.generators()
        return [[j for j, g in enumerate(gens) if dot(h, g) == 0] for h in self.facets]

    def dimension(self):
        """From the side the tool printed (set in from_*_output)."""
        return self.dim

    def text(self):
        out = [f"ambient {self.d}", f"dimension {self.dimension()}",
               f"equalities {len(self.equalities)}"]
        out += [" ".join(map(str, r)) for r in self.equalities]
        out.append(f"facets {len(self.facets)}")
        out += [" ".join(map(str, r)) for r in self.facets]
        out.append(f"lines {len(self.lines)}")
        out += [" ".join(map(str, r)) for r in self.lines]
        out.append(f"points {len(self.points)}")
        out += [" ".join(map(fmt, p)) for p in self.points]
        out.append(f"rays {len(self.rays)}")
        out += [" ".join(map(str, r)) for r in self.rays]
        if self.facets and (self.points or self.rays):
            out.append("incidence")
            out += [f"{i}: " + " ".join(map(str, inc)) for i, inc in enumerate(self.incidence())]
        return "\n".join(out) + "\n"


def h_canon(rep, keep=None):
    """Equalities basis and canonical facet rows of an H-rep. keep: indices to use as
    facets (default: all non-linearity rows). Returns (eq_basis, eq_rows, facets, dropped)."""
    d = rep.d
    order = list(range(1, d + 1)) + [0]  # pivot on coordinates before the constant
    eqb = rref([rep.rows[i] for i in sorted(rep.linearity)], order)
    idx = keep if keep is not None else [i for i in range(len(rep.rows)) if i not in rep.linearity]
    facets, dropped = [], 0
    for i in idx:
        r = primitive(reduce(rep.rows[i], eqb))
        if not any(r[1:]):
            if r[0] < 0:
                raise ValueError(f"infeasible row {i + 1}")
            dropped += 1  # "c >= 0": trivial (the face at infinity of unbounded input)
            continue
        facets.append(r)
    return eqb, sorted(primitive(b) for _, b in eqb), facets, dropped


def v_canon(rep, keep=None):
    """Lines basis, canonical points and rays of a V-rep, in input order (not yet sorted)."""
    d = rep.d
    lb = rref([rep.rows[i] for i in sorted(rep.linearity)], list(range(d + 1)))
    idx = keep if keep is not None else [i for i in range(len(rep.rows)) if i not in rep.linearity]
    pts, rays = [], []
    for i in idx:
        r = reduce(rep.rows[i], lb)
        if r[0] > 0:
            pts.append((tuple(x / r[0] for x in r[1:]), i))
        elif r[0] == 0:
            if not any(r):
                continue  # a ray inside the lineality space
            rays.append((primitive(r)[1:], i))
        else:
            raise ValueError(f"V row {i + 1} has a negative leading entry")
    return lb, sorted(primitive(b)[1:] for _, b in lb), pts, rays


def set_v(c, pts, rays, lines):
    pts, rays = sorted(pts), sorted(rays)
    c.points, c.point_src = [p for p, _ in pts], [i for _, i in pts]
    c.rays, c.ray_src = [r for r, _ in rays], [i for _, i in rays]
    c.lines = lines


def from_h_output(h, v_in=None):
    """Tool printed H (V->H run); v_in is the V input, from which extreme rows are picked."""
    c = Canon(h.d)
    eqb, c.equalities, facets, c.dropped_trivial = h_canon(h)
    c.facets = sorted(facets)
    c.dim = h.d - len(c.equalities)
    if v_in is None:
        return c
    hrows = c.facets + [tuple(primitive(b)) for _, b in eqb]
    lin_dim = rank([v_in.rows[i] for i in v_in.linearity])
    e0 = tuple([1] + [0] * h.d)
    seen, keep = set(), []
    for i, row in enumerate(v_in.rows):
        if i in v_in.linearity:
            continue
        g = primitive(row)  # integer dot products: much faster than Fraction
        if any(dot(r, g) < 0 for r in c.facets) or any(dot(r, g) for r in c.equalities):
            raise ValueError(f"input row {i + 1} violates the H output")
        active = [r for r in hrows if dot(r, g) == 0]
        if g[0] == 0:
            active.append(e0)  # a ray lies on the face at infinity
        if rank(active, h.d) != h.d - lin_dim:  # active rows vanish at g: rank <= d
            continue  # not extreme
        key = g
        if key not in seen:
            seen.add(key)
            keep.append(i)
    _, lines, pts, rays = v_canon(v_in, keep)
    set_v(c, pts, rays, lines)
    return c


def from_v_output(v, h_in=None):
    """Tool printed V (H->V run); h_in is the H input, whose facet rows are picked."""
    c = Canon(v.d)
    _, lines, pts, rays = v_canon(v)
    set_v(c, pts, rays, lines)
    c.dim = rank([primitive(r) for r in v.rows]) - 1
    if h_in is None:
        return c
    gens = [primitive(r) for r in v.rows]
    D = rank(gens)
    eq, fac = set(h_in.linearity), []
    for i, row in enumerate(h_in.rows):
        h = primitive(row)
        vals = [dot(h, g) for g in gens]
        if any(x < 0 for x in vals) or (i in h_in.linearity and any(vals)):
            raise ValueError(f"an output generator violates input row {i + 1}")
        tight = [g for g, x in zip(gens, vals) if x == 0]
        if len(tight) == len(gens):
            eq.add(i)  # implicit equality
        elif rank(tight, D - 1) == D - 1:  # h != 0 vanishes on them: rank <= D - 1
            fac.append(i)
    full = Rep("H", h_in.rows, eq, h_in.d + 1)
    _, c.equalities, facets, c.dropped_trivial = h_canon(full, fac)
    c.facets = sorted(set(facets))
    return c


def canonical(output_path, input_path=None):
    out = read(output_path)
    inp = read(input_path) if input_path else None
    if inp is not None and inp.kind == out.kind:
        raise ValueError("INPUT and OUTPUT are the same representation")
    return from_h_output(out, inp) if out.kind == "H" else from_v_output(out, inp)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("output")
    ap.add_argument("--input")
    a = ap.parse_args()
    try:
        c = canonical(a.output, a.input)
    except (ValueError, OSError) as e:
        print(f"error: {a.output}: {e}", file=sys.stderr)
        return 2
    if c.dropped_trivial:
        print(f"note: {a.output}: dropped {c.dropped_trivial} trivial row(s) 'c 0 .. 0'",
              file=sys.stderr)
    sys.stdout.write(c.text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
