"""The Hypothesis strategies produce what they promise, checked exactly."""

from __future__ import annotations

from fractions import Fraction as F

import pytest
from hypothesis import HealthCheck, given, settings

from polardual.hypothesis import polytopes, polytopes_and_points

FAST = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def on_facets(p, x):
    """The facets whose hyperplane contains x, and whether x satisfies every facet."""
    slacks = [f.b - sum(a * c for a, c in zip(f.a, x)) for f in p.facets]
    return [k for k, s in enumerate(slacks) if s == 0], all(s >= 0 for s in slacks)


@FAST
@given(polytopes())
def test_polytopes_are_full_dimensional(p):
    assert 2 <= p.dim <= 5
    assert len(p.vertices) >= p.dim + 1
    assert len(p.f_vector()) == p.dim


@FAST
@given(polytopes_and_points("interior"))
def test_interior_points(pp):
    p, x = pp
    tight, inside = on_facets(p, x)
    assert inside and tight == []
    c = p.wachspress(x)
    assert c.location == "interior"
    # partition of unity and linear precision (eq. (1)), exactly
    assert sum(c.coordinates) == 1
    for k in range(p.dim):
        assert sum(b * v[k] for b, v in zip(c.coordinates, p.input_vertices)) == x[k]


@FAST
@given(polytopes_and_points("boundary"))
def test_boundary_points(pp):
    p, x = pp
    tight, inside = on_facets(p, x)
    assert inside and len(tight) >= 1
    c = p.wachspress(x)
    assert c.location in ("boundary", "vertex")
    assert sum(c.coordinates) == 1


@FAST
@given(polytopes_and_points("exterior", max_dim=4))
def test_exterior_points(pp):
    p, x = pp
    _, inside = on_facets(p, x)
    assert not inside
    with pytest.raises(ValueError, match="outside the polytope"):
        p.wachspress(x)


def test_bad_location():
    from polardual.hypothesis import points
    from polardual import Polytope

    with pytest.raises(ValueError, match="location"):
        points(Polytope.from_vertices([[0, 0], [1, 0], [0, 1]]), "inside")
