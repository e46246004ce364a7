#!/usr/bin/env python3
"""Write tests/data/hull/<name>.expected.json for each bounded V file (.ext without rays),
from scdd_gmp's answer put in canonical form by normalize.py, so that the Rust tests check
exact agreement with cddlib without cddlib installed. Needs scdd_gmp (libcdd-tools).

    python3 benches/compare/expected.py [FILE.ext ...]

Fields (numbers in facets/equalities are strings of integers, like all exact numbers in
polardual's JSON; every index is a 0-based input row index):
  dimension            affine dimension of the polytope
  ambient_dimension    d (coordinates per point)
  facets               sorted primitive integer rows [b, a1..ad] meaning a.y <= b
  equalities           rows [b, a1..ad] meaning a.y = b: a reduced row echelon basis of the
                       affine hull, first nonzero a_i > 0 ([] if full-dimensional); then
                       the facet rows are reduced modulo it (zero in the pivot columns)
  vertices             sorted input rows that are vertices (the other rows are redundant)
  facet_vertices       for each facet, in the order of "facets", its sorted vertex rows
  f_vector             [f_0, .., f_{dim-1}] from the vertex-facet incidences
"""
import itertools
import json
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import normalize  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


def run_cdd(path):
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / "in.ext"
        shutil.copy(path, src)
        subprocess.run(["scdd_gmp", str(src)], cwd=tmp, check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        text = (Path(tmp) / "in.ine").read_text()
    m = re.search(r"Version\s+(\S+)", text)
    return text, m.group(1) if m else "?"


def f_vector(facet_sets, nvert, dim):
    """Face numbers from the facets' vertex sets (bit masks). Every face is an intersection
    of facets; the facets of a k-face F are the maximal proper intersections F & G."""
    if dim <= 0:
        return [nvert] if dim == 0 else []
    counts = [len(set(facet_sets))]
    if all(bin(F).count("1") == dim for F in facet_sets):  # simplicial: faces = subsets
        verts = [[i for i in range(nvert) if F >> i & 1] for F in facet_sets]
        for k in range(dim - 2, -1, -1):
            counts.append(len({s for v in verts for s in itertools.combinations(v, k + 1)}))
        return counts[::-1]
    level = set(facet_sets)
    for _ in range(dim - 1):
        below = set()
        for F in level:
            cands = {F & G for G in facet_sets} - {F, 0}
            below.update(c for c in cands if not any(c != o and c & o == c for o in cands))
        counts.append(len(below))
        level = below
    return counts[::-1]


def expected(path):
    text, version = run_cdd(path)
    with tempfile.NamedTemporaryFile("w", suffix=".ine") as out:
        out.write(text)
        out.flush()
        c = normalize.canonical(out.name, str(path))
    if c.rays or c.lines:
        return None
    inc = c.incidence()
    src = c.point_src
    # cdd row (b, -a) means b - a.y >= 0; expected row [b, a] means a.y <= b
    rows = sorted(((f[0], *(-x for x in f[1:])), [src[j] for j in js]) for f, js in zip(c.facets, inc))
    eqs = []
    for e in c.equalities:
        r = (e[0], *(-x for x in e[1:]))  # [b, a]: a.y = b
        if next(x for x in r[1:] if x) < 0:
            r = tuple(-x for x in r)  # either sign is the same equality: first a_i > 0
        eqs.append(r)
    eqs.sort()
    masks = [sum(1 << j for j in js) for js in inc]
    fv = f_vector(masks, len(c.points), c.dim)
    euler = sum((-1) ** k * f for k, f in enumerate(fv))
    assert euler == 1 - (-1) ** c.dim, (path, fv)
    return {
        "provenance": f"scdd_gmp {version}, normalized by benches/compare/normalize.py",
        "dimension": c.dim,
        "ambient_dimension": c.d,
        "facets": [[str(x) for x in r] for r, _ in rows],
        "equalities": [[str(x) for x in e] for e in eqs],
        "vertices": sorted(src),
        "facet_vertices": [sorted(js) for _, js in rows],
        "f_vector": fv,
    }


def main():
    files = [Path(a).resolve() for a in sys.argv[1:]] or sorted((ROOT / "tests/data/hull").glob("*.ext"))
    for path in files:
        e = expected(path)
        if e is None:
            print(f"skip {path.name}: unbounded")
            continue
        dest = path.with_name(path.stem + ".expected.json")
        body = json.dumps(e, indent=1)
        # one facet / incidence row per line keeps the files short and diffable
        body = re.sub(r"\[\s+([^\[\]]*?)\s+\]", lambda m: "[" + " ".join(m.group(1).split()) + "]", body)
        dest.write_text(body + "\n")
        print(f"{dest.relative_to(ROOT)}: dim {e['dimension']}, {len(e['facets'])} facets, "
              f"{len(e['vertices'])} vertices, f-vector {e['f_vector']}")


if __name__ == "__main__":
    main()
