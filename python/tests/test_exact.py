"""Exact reference values; every expected value says where it comes from."""

from __future__ import annotations

import itertools
from fractions import Fraction as F

import pytest

from polardual import Polytope
from conftest import PENTAGON


def test_cgal_pentagon():
    # CGAL's Wachspress_coordinates_2 documentation (MATH.md, "peers"); the same values are
    # pinned for the CLI in tests/cli_coords.rs (cgal_pentagon_at_one_half).
    p = Polytope.from_vertices(PENTAGON)
    c = p.wachspress([F(1, 2), F(1, 2)])
    assert c.location == "interior"
    assert c.coordinates == (F(1, 4), F(1, 4), F(1, 6), F(1, 6), F(1, 6))
    # the weights are the coordinates up to their sum (b_i = w_i / sum w, eq. (3))
    total = sum(c.weights)
    assert tuple(w / total for w in c.weights) == c.coordinates
    assert c.x == (F(1, 2), F(1, 2))
    assert c.gradients is None and c.ray_coordinates == ()


def multilinear(corner, x):
    """Hand derivation: on the box [0,1]^d every vertex figure is a simplex and Warren's
    form factors, w_v(x) ∝ prod_k (x_k if v_k = 1 else 1 - x_k), which sum to 1, so the
    Wachspress coordinates are the multilinear (tensor-product) interpolants."""
    out = F(1)
    for vk, xk in zip(corner, x):
        out *= xk if vk == 1 else 1 - xk
    return out


@pytest.mark.parametrize("d", [2, 3, 4])
def test_multilinear_on_boxes(d):
    corners = list(itertools.product([0, 1], repeat=d))
    p = Polytope.from_vertices(corners)
    for x in [(F(1, 3),) * d, tuple(F(k + 1, k + 3) for k in range(d)), (F(1, 2),) * d]:
        c = p.wachspress(x)
        assert c.location == "interior"
        assert c.coordinates == tuple(multilinear(v, x) for v in corners)


def test_gradients_on_the_square():
    # d/dx of (1-x)(1-y), x(1-y), xy, (1-x)y, by hand
    p = Polytope.from_vertices([[0, 0], [1, 0], [1, 1], [0, 1]])
    x, y = F(1, 3), F(1, 5)
    c = p.wachspress([x, y], gradient=True)
    assert c.gradients == (
        (-(1 - y), -(1 - x)),
        (1 - y, -x),
        (y, x),
        (-y, 1 - x),
    )


def solve(a, b):
    """Exact Gaussian elimination over Fractions (an independent route in the test)."""
    n = len(a)
    m = [list(map(F, row)) + [F(v)] for row, v in zip(a, b)]
    for col in range(n):
        piv = next(r for r in range(col, n) if m[r][col] != 0)
        m[col], m[piv] = m[piv], m[col]
        for r in range(n):
            if r != col and m[r][col] != 0:
                f = m[r][col] / m[col][col]
                m[r] = [u - f * v for u, v in zip(m[r], m[col])]
    return [m[r][n] / m[r][r] for r in range(n)]


@pytest.mark.parametrize(
    "simplex,x",
    [
        ([[0, 0], [3, 1], [1, 4]], [F(4, 3), F(5, 3)]),
        ([[0, 0, 0], [2, 0, 0], [0, 3, 0], [1, 1, 5]], [F(1, 2), F(1, 2), F(1, 2)]),
        ([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [-1, -1, -1, -1]],
         [F(1, 7), F(-1, 9), F(0), F(1, 11)]),
    ],
)
def test_barycentric_on_simplices(simplex, x):
    # on a simplex the Wachspress coordinates are the barycentric ones (MATH.md): the
    # unique b with sum b_i = 1 and sum b_i v_i = x, solved here by elimination
    d = len(x)
    a = [[v[k] for v in simplex] for k in range(d)] + [[1] * (d + 1)]
    expected = solve(a, list(x) + [1])
    c = Polytope.from_vertices(simplex).wachspress(x)
    assert list(c.coordinates) == expected


def test_boundary_vertex_and_exterior():
    p = Polytope.from_vertices([[0, 0], [1, 0], [1, 1], [0, 1]])
    # on the edge y = 0 the coordinates are linear interpolation on that edge (the face's
    # own coordinates), 0 for the vertices off it
    c = p.wachspress([F(1, 4), 0])
    assert c.location == "boundary"
    assert c.coordinates == (F(3, 4), F(1, 4), 0, 0)
    assert c.face == (0, 1)
    c = p.wachspress([1, 1])
    assert c.location == "vertex" and c.coordinates == (0, 0, 1, 0)
    # outside: the signed rational extension keeps partition of unity and linear precision
    # (the identities of eq. (1)); without extend it is an error
    c = p.wachspress([F(3, 2), F(1, 3)], extend=True)
    assert c.location == "exterior"
    assert sum(c.coordinates) == 1
    verts = p.input_vertices
    for k in range(2):
        assert sum(b * v[k] for b, v in zip(c.coordinates, verts)) == [F(3, 2), F(1, 3)][k]
    with pytest.raises(ValueError, match="outside the polytope"):
        p.wachspress([F(3, 2), F(1, 3)])


def test_polar_dual_of_the_centered_square():
    # hand derivation: P = [-1,1]^2, x = 0; facets ±y_k <= 1 give dual vertices ±e_k (eq.
    # (1)'s p_f = a_f / l_f(0)), the dual is the diamond |y1| + |y2| <= 1 of area 2; the dual
    # facet of vertex (1,1) is the segment e1–e2, its pyramid from 0 has area 1/2, so its
    # weight is w = d · vol = 1 (eq. (2)), and its area vector is its length sqrt(2) times
    # the unit normal (1,1)/sqrt(2) = (1, 1)
    p = Polytope.from_vertices([[-1, -1], [1, -1], [1, 1], [-1, 1]])
    pd = p.polar_dual()
    assert sorted(pd.vertices) == sorted([(1, 0), (-1, 0), (0, 1), (0, -1)])
    assert pd.volume == 2
    assert pd.pyramid_weights == (1,) * 4
    assert pd.area_vectors[2] == (1, 1)
    # Stokes (eq. (1)): the area vectors sum to zero
    assert tuple(map(sum, zip(*pd.area_vectors))) == (0, 0)
    with pytest.raises(ValueError):
        p.polar_dual([1, 0])  # on the boundary: not interior


def test_cone_quadrant():
    # MATH.md, d = 2 (and the Rust doc example of Cone::from_rays): the quadrant and
    # v = (1, 1) give mu = (1, 1), omega = 1
    from polardual import Cone

    c = Cone.from_rays([[1, 0], [0, 1]])
    vc = c.vector_coordinates([1, 1])
    assert vc.mu == (1, 1) and vc.omega == 1 and vc.location == "interior"
    # sum mu_j r_j = omega v holds for any v inside
    vc = c.vector_coordinates([F(2, 3), 5])
    assert tuple(sum(m * r[k] for m, r in zip(vc.mu, c.rays)) for k in range(2)) == (
        vc.omega * F(2, 3),
        vc.omega * 5,
    )


def test_cdv_of_the_cube():
    # the paper's CdV section (eqs. (7), (8)) and MATH.md: the matrix of a d-polytope with
    # n vertices has inertia (1, d, n - d - 1) in polardual's sign convention, the theorem
    # `polardual cdv` checks (src/cli/cdv.rs); for the cube (1, 3, 4)
    cube = Polytope.from_vertices(list(itertools.product([-1, 1], repeat=3)))
    m = cube.cdv_matrix()
    assert m.n == 8
    assert m.inertia is not None
    assert (m.inertia.positive, m.inertia.zero, m.inertia.negative) == (1, 3, 4)
    assert m.inertia.verified
    assert all(m.checks.values())
    # symmetric with the edge pattern (12 edges of the cube)
    assert len(m.edges) == 12
    for (i, j), v in m.entries.items():
        assert m.entries[(j, i)] == v
        if i != j:
            assert (min(i, j), max(i, j)) in m.edges
    # M V = 0 (eq. (8)): each coordinate column of the vertices is in the kernel
    dense = m.dense()
    for k in range(3):
        col = [v[k] for v in cube.vertices]
        assert all(sum(row[j] * col[j] for j in range(8)) == 0 for row in dense)


def test_f_vectors_and_facets():
    # by hand: the cube has 8 vertices, 12 edges, 6 facets; the pentagon 5 and 5
    cube = Polytope.from_vertices(list(itertools.product([0, 1], repeat=3)))
    assert cube.f_vector() == (8, 12, 6)
    assert Polytope.from_vertices(PENTAGON).f_vector() == (5, 5)
    # the face lattice is charged before the work: the cube's 6 facets alone are
    # 6 * 4 * (1 word + 4) = 120 units, so 119 refuses (and the default answers)
    with pytest.raises(ValueError, match="face lattice"):
        cube.f_vector(max_work=119)
    assert cube.f_vector(max_work=1 << 28) == (8, 12, 6)
    assert cube.dim == 3 and len(cube.facets) == 6
    for f in cube.facets:
        on = [v for v in cube.vertices if sum(a * c for a, c in zip(f.a, v)) == f.b]
        assert len(on) == 4
