"""Every input form gives the same exact polytope; floats are taken at their exact value."""

from __future__ import annotations

import decimal
import json
from fractions import Fraction as F

import numpy as np
import pytest

from polardual import Polytope
from conftest import PENTAGON, ext_text, write

SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1]]
X = [F(1, 3), F(1, 4)]


def forms_of_the_half_square():
    """The rectangle [0, 1/2] x [0, 1] spelled in every accepted way."""
    half = [[0, 0], [F(1, 2), 0], [F(1, 2), 1], [0, 1]]
    yield half
    yield [[0, 0], ["1/2", "0"], ["0.5", 1], [0, "1"]]
    yield [[0.0, 0.0], [0.5, 0.0], [0.5, 1.0], [0.0, 1.0]]
    yield [[0, 0], [decimal.Decimal("0.5"), 0], [decimal.Decimal("0.50"), 1], [0, 1]]
    yield np.array([[0, 0], [0.5, 0], [0.5, 1], [0, 1]])
    yield [[np.int64(0), np.int32(0)], [np.float32(0.5), 0], [np.float64(0.5), 1], [0, 1]]
    yield [[0, 0], ["5e-1", 0], ["1/2", "1e0"], [0, 1]]


@pytest.mark.parametrize("rows", list(forms_of_the_half_square()))
def test_every_form_gives_the_same_polytope(rows):
    p = Polytope.from_vertices(rows)
    assert p.vertices == ((0, 0), (F(1, 2), 0), (F(1, 2), 1), (0, 1))
    # the bilinear coordinates of the rectangle at (1/6, 1/4): by hand, with s = x / (1/2)
    s, t = F(1, 3), F(1, 4)
    assert p.wachspress([F(1, 6), "0.25"]).coordinates == (
        (1 - s) * (1 - t), s * (1 - t), s * t, (1 - s) * t
    )


def test_floats_are_taken_exactly():
    # 0.1 is not 1/10: its exact binary value is Fraction(0.1) (Python's own conversion)
    p = Polytope.from_vertices([[0, 0], [0.1, 0], [0, 0.1]])
    assert p.vertices[1] == (F(0.1), 0)
    assert F(0.1) != F(1, 10)
    # a point given as floats is the exact dyadic point: its barycentric coordinates on
    # this simplex are 1 - x/h - y/h, x/h, y/h with h = Fraction(0.1)
    x = [0.03, 0.05]
    h = F(0.1)
    c = p.wachspress(x)
    assert c.x == (F(0.03), F(0.05))
    assert c.coordinates == (1 - F(0.03) / h - F(0.05) / h, F(0.03) / h, F(0.05) / h)
    # while the decimal strings are the decimal values
    q = Polytope.from_vertices([[0, 0], ["0.1", 0], [0, "0.1"]])
    assert q.vertices[1] == (F(1, 10), 0)
    assert q.wachspress(["0.03", "0.05"]).coordinates == (F(1, 5), F(3, 10), F(1, 2))


def test_inequalities_round_trip():
    # rows [b, a1, a2] mean a.y <= b (the JSON convention): the unit square
    h = Polytope.from_inequalities([[0, -1, 0], [1, 1, 0], [0, 0, -1], [1, 0, 1]])
    assert sorted(h.vertices) == sorted(tuple(map(F, v)) for v in SQUARE)
    v = Polytope.from_vertices(SQUARE)
    # V -> H -> V and H -> V -> H
    back = Polytope.from_inequalities([[f.b, *f.a] for f in v.facets])
    assert sorted(back.vertices) == sorted(v.vertices)
    assert sorted(Polytope.from_vertices(h.vertices).facets, key=repr) == sorted(
        h.facets, key=repr
    )
    # the same point has the same coordinates (vertex order aside)
    cv = dict(zip(v.input_vertices, v.wachspress(X).coordinates))
    ch = dict(zip(h.input_vertices, h.wachspress(X).coordinates))
    assert cv == ch


def test_read_every_file_format(tmp_path):
    ext = write(tmp_path, "p.ext", ext_text(PENTAGON))
    js = write(
        tmp_path, "p.json", json.dumps({"vertices": [[str(F(c)) for c in v] for v in PENTAGON]})
    )
    base = Polytope.from_vertices(PENTAGON)
    ine = write(
        tmp_path,
        "p.ine",
        "H-representation\nbegin\n"
        f"{len(base.facets)} 3 rational\n"
        + "".join(f"{f.b} {-f.a[0]} {-f.a[1]}\n" for f in base.facets)
        + "end\n",
    )
    expected = base.wachspress([F(1, 2), F(1, 2)])
    for path in [ext, js, str(ext)]:
        p = Polytope.read(path)
        assert p.vertices == base.vertices
        assert p.wachspress([F(1, 2), F(1, 2)]).coordinates == expected.coordinates
    q = Polytope.read(ine)
    got = dict(zip(q.input_vertices, q.wachspress(["1/2", "1/2"]).coordinates))
    assert got == dict(zip(base.vertices, expected.coordinates))
    # OFF (3D): a tetrahedron, compared with the same rows given directly
    tet = [[0, 0, 0], [2, 0, 0], [0, 2, 0], [0, 0, 2]]
    off = write(
        tmp_path,
        "t.off",
        "OFF\n4 4 6\n"
        + "".join(" ".join(map(str, v)) + "\n" for v in tet)
        + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
    )
    t = Polytope.read(off)
    assert t.vertices == Polytope.from_vertices(tet).vertices
    # barycentric on the simplex, by hand: x = (1/2, 1/4, 1/4) gives 1 - (1/2+1/4+1/4)/2, x_k/2
    assert t.wachspress([F(1, 2), F(1, 4), F(1, 4)]).coordinates == (
        F(1, 2), F(1, 4), F(1, 8), F(1, 8)
    )


def test_redundant_rows_and_rays():
    # row 4 is the centre of the square: not a vertex, coordinate 0 (DESIGN.md)
    p = Polytope.from_vertices(SQUARE + [[F(1, 2), F(1, 2)]])
    assert p.redundant_rows == (4,)
    assert len(p.vertices) == 4 and len(p.input_vertices) == 5
    c = p.wachspress(X)
    assert c.coordinates[4] == 0
    assert c.coordinates[:4] == Polytope.from_vertices(SQUARE).wachspress(X).coordinates
    # an unbounded polyhedron: the triangle's corner plus two rays (the first quadrant)
    u = Polytope.from_vertices([[0, 0]], rays=[[1, 0], [0, 2]])
    assert u.rays == ((0, 1), (1, 0)) or u.rays == ((1, 0), (0, 1))
    c = u.wachspress([1, 1])
    # with rays: sum b_i v_i + sum c_j r_j = x (the rays as given: (1,0), (0,2))
    assert c.coordinates == (1,)
    assert c.ray_coordinates == (1, F(1, 2))


def test_bad_python_values_raise_type_errors():
    with pytest.raises(TypeError, match="bool"):
        Polytope.from_vertices([[True, 0], [1, 0], [0, 1]])
    with pytest.raises(TypeError, match="not a number"):
        Polytope.from_vertices([[object(), 0], [1, 0], [0, 1]])
    with pytest.raises(TypeError):
        Polytope.from_vertices(["ab", [1, 0], [0, 1]])
