"""Hypothesis strategies: random convex polytopes (2–5D) and exact points inside, on the
boundary of, and outside them, so that a property test of another implementation is
three lines::

    from hypothesis import given
    from polardual.hypothesis import polytopes_and_points
    import polardual

    @given(polytopes_and_points("interior"))
    def test_mine(pp):
        p, x = pp
        assert polardual.check(p, [x], [my_coordinates(p, x)])

Every polytope is the hull of a simplex with integer corners and a few more integer points
(so it is full-dimensional by construction); every point is an exact :class:`Fraction`
vector: interior points are strictly positive combinations of all vertices, boundary
points strictly positive combinations of the vertices of one facet (the relative interior
of that facet), exterior points lie beyond a boundary point, on the ray from an interior
point through it.
"""

from __future__ import annotations

from fractions import Fraction
from typing import List, Optional, Tuple

from hypothesis import strategies as st

from . import Polytope

__all__ = [
    "polytopes",
    "interior_points",
    "boundary_points",
    "exterior_points",
    "points",
    "polytopes_and_points",
]

Point = Tuple[Fraction, ...]


@st.composite
def polytopes(
    draw: st.DrawFn,
    min_dim: int = 2,
    max_dim: int = 5,
    max_extra_points: Optional[int] = None,
    coordinate_bound: int = 6,
) -> Polytope:
    """A random full-dimensional convex polytope in dimension ``min_dim..max_dim``: the hull
    of the simplex ``0, K e_1, …, K e_d`` (moved by a random integer vector) and up to
    ``max_extra_points`` more integer points with coordinates in ``[−K, K]``.

    The default number of extra points shrinks with the dimension (hulls and Wachspress
    closed forms grow quickly with it)."""
    if not 1 <= min_dim <= max_dim:
        raise ValueError(f"need 1 <= min_dim <= max_dim, got {min_dim}, {max_dim}")
    d = draw(st.integers(min_dim, max_dim))
    k = coordinate_bound
    extra_max = max_extra_points if max_extra_points is not None else max(2, 9 - 2 * d)
    shift = draw(st.lists(st.integers(-k, k), min_size=d, max_size=d))
    scale = draw(st.integers(1, k))
    corners = [tuple(shift)] + [
        tuple(shift[j] + (scale if j == i else 0) for j in range(d)) for i in range(d)
    ]
    extra = draw(
        st.lists(
            st.lists(st.integers(-k, k), min_size=d, max_size=d).map(tuple),
            max_size=extra_max,
        )
    )
    rows: List[Tuple[int, ...]] = []
    for r in corners + extra:
        if r not in rows:
            rows.append(r)
    return Polytope.from_vertices(rows)


def _combination(vertices: List[Point], lam: List[int]) -> Point:
    total = sum(lam)
    d = len(vertices[0])
    return tuple(
        sum((Fraction(l) * v[j] for l, v in zip(lam, vertices)), Fraction(0)) / total
        for j in range(d)
    )


def interior_points(p: Polytope, max_weight: int = 20) -> st.SearchStrategy[Point]:
    """Exact points strictly inside ``p``: ``Σ λ_i v_i / Σ λ_i`` with every ``λ_i ≥ 1``."""
    vs = list(p.vertices)
    return st.lists(
        st.integers(1, max_weight), min_size=len(vs), max_size=len(vs)
    ).map(lambda lam: _combination(vs, lam))


def _facet_vertices(p: Polytope) -> List[List[Point]]:
    vs = p.vertices
    out = []
    for f in p.facets:
        out.append(
            [v for v in vs if sum((a * c for a, c in zip(f.a, v)), Fraction(0)) == f.b]
        )
    return out


def boundary_points(p: Polytope, max_weight: int = 20) -> st.SearchStrategy[Point]:
    """Exact points on the boundary of ``p``, in the relative interior of one facet
    (a strictly positive combination of that facet's vertices)."""
    faces = _facet_vertices(p)
    return st.integers(0, len(faces) - 1).flatmap(
        lambda k: st.lists(
            st.integers(1, max_weight), min_size=len(faces[k]), max_size=len(faces[k])
        ).map(lambda lam, k=k: _combination(faces[k], lam))
    )


def exterior_points(p: Polytope, max_weight: int = 20) -> st.SearchStrategy[Point]:
    """Exact points outside ``p``: ``y + t (y − c)`` for a boundary point ``y``, an interior
    point ``c`` and a rational ``t > 0`` (beyond the facet of ``y``)."""
    return st.tuples(
        boundary_points(p, max_weight),
        interior_points(p, max_weight),
        st.fractions(min_value=Fraction(1, 8), max_value=Fraction(4), max_denominator=8),
    ).map(lambda yct: tuple(y + yct[2] * (y - c) for y, c in zip(yct[0], yct[1])))


def points(p: Polytope, location: str = "interior") -> st.SearchStrategy[Point]:
    """Points of ``p`` by location: ``"interior"``, ``"boundary"``, ``"exterior"``, or
    ``"closed"`` (interior or boundary)."""
    if location == "interior":
        return interior_points(p)
    if location == "boundary":
        return boundary_points(p)
    if location == "exterior":
        return exterior_points(p)
    if location == "closed":
        return st.one_of(interior_points(p), boundary_points(p))
    raise ValueError(
        f"location {location!r}: expected interior, boundary, exterior or closed"
    )


def polytopes_and_points(
    location: str = "interior", min_dim: int = 2, max_dim: int = 5
) -> st.SearchStrategy[Tuple[Polytope, Point]]:
    """A pair ``(polytope, point)`` with the point at ``location`` (see :func:`points`)."""
    return polytopes(min_dim, max_dim).flatmap(
        lambda p: st.tuples(st.just(p), points(p, location))
    )
