"""`check` judges another implementation exactly: a naive numpy Wachspress written here
passes in the middle of the pentagon and is caught near a vertex."""

from __future__ import annotations

import numpy as np

import polardual
from polardual import Polytope
from conftest import PENTAGON

V = np.array([[float(c) for c in v] for v in PENTAGON])


def area(a, b, c):
    """Signed triangle area by the shoelace formula in absolute coordinates (the naive
    choice: near a vertex the small areas cancel catastrophically)."""
    return 0.5 * (a[0] * (b[1] - c[1]) + b[0] * (c[1] - a[1]) + c[0] * (a[1] - b[1]))


def naive_weights(v, x):
    """Floater's 2D form of the Wachspress weights, w_i = A(v_{i-1}, v_i, v_{i+1}) /
    (A(x, v_{i-1}, v_i) A(x, v_i, v_{i+1})), evaluated naively in float64."""
    n = len(v)
    return np.array(
        [
            area(v[i - 1], v[i], v[(i + 1) % n])
            / (area(x, v[i - 1], v[i]) * area(x, v[i], v[(i + 1) % n]))
            for i in range(n)
        ]
    )


def naive(v, x):
    w = naive_weights(v, x)
    return w / w.sum()


def interior_points(n, seed=3):
    lam = np.random.default_rng(seed).random((n, len(V))) + 0.2
    return (lam / lam.sum(axis=1, keepdims=True)) @ V


def test_naive_passes_in_the_middle():
    p = Polytope.from_vertices(PENTAGON)
    pts = interior_points(300)
    rep = polardual.check(p, pts, [naive(V, x) for x in pts], relative=True)
    assert rep.passed and bool(rep)
    assert rep.points == 300 and rep.beyond_tolerance == 0
    assert rep.max_rel_error < 1e-12
    assert "verdict: PASS" in rep.text
    assert sum(b["count"] for b in rep.histogram) == 300


def test_naive_is_caught_near_a_vertex():
    p = Polytope.from_vertices(PENTAGON)
    centre = V.mean(axis=0)
    near = V[2] + 1e-8 * (centre - V[2])  # 1e-8 of the way from vertex 2 to the centre
    pts = np.vstack([interior_points(100), near[None, :]])
    rep = polardual.check(p, pts, [naive(V, x) for x in pts], relative=True)
    # the small coordinates at `near` (about 1e-8) have lost most of their digits
    assert not rep.passed
    assert rep.beyond_tolerance == 1 and rep.first_beyond == 100
    assert rep.worst_point == 100
    assert rep.max_rel_error > 1e-10
    assert rep.worst is not None and rep.worst["location"] == "interior"
    assert "verdict: FAIL" in rep.text
    # absolute errors stay at rounding level: only the relative measure sees it
    assert polardual.check(p, pts, [naive(V, x) for x in pts]).passed


def test_weights_mode_normalizes_exactly():
    p = Polytope.from_vertices(PENTAGON)
    pts = interior_points(50)
    rep = polardual.check(p, pts, [naive_weights(V, x) for x in pts], weights=True)
    assert rep.passed and rep.weights
    assert "scale" in rep.json


def test_a_wrong_implementation_fails():
    # mean of the vertices' "inverse distance" weights: not Wachspress at all
    p = Polytope.from_vertices(PENTAGON)
    pts = interior_points(20)

    def inverse_distance(x):
        w = 1 / np.linalg.norm(V - x, axis=1)
        return w / w.sum()

    rep = polardual.check(p, pts, [inverse_distance(x) for x in pts])
    assert not rep.passed and rep.beyond_tolerance == 20
    assert rep.max_abs_error > 1e-3


def test_exact_points_and_values():
    # points as exact texts; the f64 values of the exact coordinates pass, and a value
    # off by 1e-9 fails (the default tolerance is 1e-10)
    p = Polytope.from_vertices(PENTAGON)
    pts = [["1/2", "1/2"], ["1/3", "1/5"]]
    vals = np.array([[float(b) for b in p.wachspress(x).coordinates] for x in pts])
    assert polardual.check(p, pts, vals).passed
    vals[0, 0] += 1e-9
    rep = polardual.check(p, pts, vals)
    assert not rep.passed and rep.worst_point == 0 and rep.tol == polardual.DEFAULT_TOL
