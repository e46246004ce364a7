"""Certified enclosures (`Polytope.wachspress_interval`, issue 13): every enclosure holds the
exact coordinate (compared as Fractions, exactly) and the f64 API's value at the same point;
the numbers are those of `coords --interval --json`; bad input raises ValueError."""

from __future__ import annotations

import itertools
import math
import re
from fractions import Fraction as F

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings

from polardual import Enclosures, Polytope
from polardual.hypothesis import polytopes_and_points
from conftest import PENTAGON, ROOT, cli_error, cli_json, ext_text, write

FAST = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])

TRIANGLE = [[0, 0], [1, 0], [0, 1]]
# (0,0), (2,0), (1,1), (0,1): opposite edges y = 0 and y = 1 meet at infinity in the
# direction (1, 0), x = 0 and x + y = 2 meet at (0, 2); the adjoint (the zero set of Σ w
# of the exterior extension) of a quadrilateral is the line through those two points, y = 2
QUAD = [[0, 0], [2, 0], [1, 1], [0, 1]]


def exact_text(v: float) -> str:
    """A double as the exact fraction it is (the CLI reads decimals as decimals)."""
    q = F(float(v))
    return f"{q.numerator}/{q.denominator}"


def assert_encloses(e: Enclosures, k: int, exact) -> None:
    """Row k of `e` holds the exact values, compared as Fractions (no rounding)."""
    for i, b in enumerate(exact):
        assert F(e.lo[k, i]) <= b <= F(e.hi[k, i]), (k, i, b, e.lo[k, i], e.hi[k, i])


def random_interior(p: Polytope, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    verts = np.array([[float(c) for c in v] for v in p.vertices])
    lam = rng.random((n, len(verts))) + 0.01
    return (lam / lam.sum(axis=1, keepdims=True)) @ verts


def test_hand_values_lie_in_tight_enclosures():
    # on a triangle Wachspress coordinates are the barycentric ones: at (1/4, 1/2) they are
    # (1 − x − y, x, y) = (1/4, 1/4, 1/2); the pentagon's at (1/2, 1/2) are CGAL's
    # documented 1/4, 1/4, 1/6, 1/6, 1/6 (conftest)
    for rows, x, expected in [
        (TRIANGLE, ["1/4", "1/2"], [F(1, 4), F(1, 4), F(1, 2)]),
        (PENTAGON, [F(1, 2), F(1, 2)], [F(1, 4), F(1, 4), F(1, 6), F(1, 6), F(1, 6)]),
    ]:
        e = Polytope.from_vertices(rows).wachspress_interval([x])
        lo, hi = e  # unpacks to the two bounds
        assert lo.shape == hi.shape == (1, len(rows)) and lo.dtype == np.float64
        assert_encloses(e, 0, expected)
        # the width is rounded up: at least the float difference of the bounds
        assert np.max(hi - lo) <= e.width[0] <= 1e-14
        assert e.location == ("interior",) and not e.exact[0]
    # at a vertex the values are exact: [1, 1] and [0, 0]
    e = Polytope.from_vertices(TRIANGLE).wachspress_interval(np.array([[1.0, 0.0]]))
    assert e.lo.tolist() == e.hi.tolist() == [[0.0, 1.0, 0.0]] and e.location == ("vertex",)


def test_the_numbers_are_the_clis(cli, tmp_path):
    # the same enclosures, widths, flags and locations as `coords --interval --json`, bit
    # for bit, on a pentagon and on a cube with a redundant row (its column is [0, 0])
    for name, rows in [
        ("pentagon", PENTAGON),
        ("cube", list(itertools.product([0, 2], repeat=3)) + [[1, 1, 1]]),
    ]:
        path = write(tmp_path, name + ".ext", ext_text(rows))
        p = Polytope.read(path)
        x = random_interior(p, 60, seed=3)
        x[0] = [float(c) for c in p.vertices[1]]  # a vertex
        x[1] = (x[1] + x[1]) / 2
        ptsf = write(tmp_path, "pts.txt", "".join(" ".join(map(exact_text, r)) + "\n" for r in x))
        doc = cli_json(cli, "coords", path, "--points", ptsf, "--interval", "--json")
        e = p.wachspress_interval(x)
        theirs = np.array([q["intervals"] for q in doc["points"]], dtype=np.float64)
        assert np.array_equal(e.lo, theirs[:, :, 0]) and np.array_equal(e.hi, theirs[:, :, 1])
        assert e.width.tolist() == [q["max_width"] for q in doc["points"]]
        assert e.exact.tolist() == [q["exact"] for q in doc["points"]]
        assert list(e.location) == [q["location"] for q in doc["points"]]
        assert e.location[0] == "vertex"
    # near the pole of the quadrilateral's exterior extension, with the exact fallback
    path = write(tmp_path, "quad.ext", ext_text(QUAD))
    pts = ["1/2 2.000000000001", "1/2 3", "-1/3 1/7"]
    ptsf = write(tmp_path, "pole.txt", "\n".join(pts) + "\n")
    args = ["coords", path, "--points", ptsf, "--extend", "--json"]
    for mode, fallback in [("--interval", False), ("--interval=exact-fallback", True)]:
        doc = cli_json(cli, *args, mode)
        e = Polytope.read(path).wachspress_interval(
            [r.split() for r in pts], extend=True, exact_fallback=fallback
        )
        bound = lambda b, s: s * math.inf if b is None else b  # noqa: E731 (null: unbounded)
        lo = [[bound(i[0], -1) for i in q["intervals"]] for q in doc["points"]]
        hi = [[bound(i[1], 1) for i in q["intervals"]] for q in doc["points"]]
        assert e.lo.tolist() == lo and e.hi.tolist() == hi
        assert e.exact.tolist() == [q["exact"] for q in doc["points"]] == [fallback, False, False]


def test_exact_fallback_near_a_pole():
    p = Polytope.from_vertices(QUAD)
    near = [[F(1, 2), F(2) + F(1, 10**12)]]  # 10^-12 above the pole line y = 2
    plain = p.wachspress_interval(near, extend=True)
    assert plain.location == ("exterior",) and not plain.exact[0]
    exact = p.wachspress(near[0], extend=True).coordinates
    # too wide to be useful: wider than 2^-20 relative to the largest coordinate (or
    # unbounded)
    assert plain.width[0] > max(1, *(abs(float(b)) for b in exact)) * 2.0**-20
    assert_encloses(plain, 0, exact)
    fb = p.wachspress_interval(near, extend=True, exact_fallback=True)
    assert fb.exact[0] and fb.location == ("exterior",)
    assert_encloses(fb, 0, exact)
    for lo, hi, b in zip(fb.lo[0], fb.hi[0], exact):
        # the tightest enclosure: the value itself if it is a double, else its neighbours
        assert (lo == hi == b) if F(float(b)) == b else (np.nextafter(lo, math.inf) == hi)
    # far from the pole the fallback is not taken
    far = p.wachspress_interval([[-1, F(1, 3)]], extend=True, exact_fallback=True)
    assert not far.exact[0] and far.width[0] < 1e-12
    # on the pole: the exact route's error
    with pytest.raises(ValueError, match="pole"):
        p.wachspress_interval([[F(1, 2), 2]], extend=True, exact_fallback=True)


def check_point(p: Polytope, x, extend: bool) -> None:
    """At x (exact) and at its nearest doubles: the exact value and, at the doubles, the f64
    API's value lie in the enclosure; where the exact route refuses the point, the interval
    route refuses it with the same message."""
    xf = np.array([[float(c) for c in x]])
    for point, pts in [(list(x), [list(x)]), ([F(c) for c in xf[0]], xf)]:
        try:
            exact = p.wachspress(point, extend=extend).coordinates
        except ValueError as err:
            with pytest.raises(ValueError) as e:
                p.wachspress_interval(pts, extend=extend)
            assert str(e.value) == str(err).replace("x: ", "points[0]: ", 1)
            continue
        e = p.wachspress_interval(pts, extend=extend)
        assert_encloses(e, 0, [b for b in exact])
        if pts is xf:
            f = p.wachspress_f64(xf, extend=extend)
            assert e.contains(f).all(), (e.lo, f, e.hi)


@FAST
@given(polytopes_and_points("closed", max_dim=4))
def test_exact_and_f64_values_lie_in_the_enclosure(pp):
    p, x = pp
    check_point(p, x, extend=False)


@FAST
@given(polytopes_and_points("exterior", max_dim=3))
def test_exterior_extension_values_lie_in_the_enclosure(pp):
    p, x = pp
    check_point(p, x, extend=True)


def test_many_points_and_threads():
    p = Polytope.from_vertices(list(itertools.product([0, 1], repeat=3)))
    x = random_interior(p, 1500, seed=5)
    one = p.wachspress_interval(x, threads=1)
    two = p.wachspress_interval(x, threads=2)
    for a, b in [(one.lo, two.lo), (one.hi, two.hi), (one.width, two.width)]:
        assert np.array_equal(a, b)
    assert one.contains(p.wachspress_f64(x)).all()
    assert np.all(one.lo <= one.hi) and np.all(one.width < 1e-13)
    assert p.wachspress_interval(np.zeros((0, 3))).lo.shape == (0, 8)
    assert p.wachspress_interval([]).hi.shape == (0, 8)
    # float32 input is taken at its exact (float32) value
    assert p.wachspress_interval(x[:3].astype(np.float32)).lo.shape == (3, 8)


def test_bad_input_raises_value_error(cli, tmp_path):
    sq = [[0, 0], [1, 0], [1, 1], [0, 1]]
    path = write(tmp_path, "sq.ext", ext_text(sq))
    p = Polytope.read(path)
    # the earliest bad point wins, named as the f64 batch names it (the CLI: PTS:LINE)
    pts = write(tmp_path, "pts.txt", "0.5 0.5\n3 0.5\n5 5\n")
    expected = cli_error(cli, "coords", path, "--points", pts, "--interval")
    bad = np.array([[0.5, 0.5], [3, 0.5], [5, 5]])
    with pytest.raises(ValueError) as e:
        p.wachspress_interval(bad)
    assert str(e.value) == expected.replace(f"{pts}:2", "points[1]")
    with pytest.raises(ValueError) as e:
        p.wachspress_interval([["1/2", "1/2"], ["3", "1/2"]])
    assert str(e.value) == expected.replace(f"{pts}:2", "points[1]")
    # on a facet hyperplane outside, with extend
    expected = cli_error(cli, "coords", path, "--at", "2,1", "--extend", "--interval")
    with pytest.raises(ValueError) as e:
        p.wachspress_interval([[2, 1]], extend=True)
    assert str(e.value) == expected.replace("--at: ", "points[0]: ", 1)
    with pytest.raises(ValueError, match=r"points\[1\]: NaN is not a finite number"):
        p.wachspress_interval(np.array([[0.5, 0.5], [np.nan, 0.5]]))
    with pytest.raises(ValueError, match=r"points\[0\]: inf is not a finite number"):
        p.wachspress_interval(np.array([[np.inf, 0.5]]))
    with pytest.raises(ValueError, match="expected 2"):
        p.wachspress_interval(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="2-dimensional"):
        p.wachspress_interval(np.zeros((2, 2, 2)))
    with pytest.raises(ValueError, match=r"points\[1\]: the point has 3 coordinates"):
        p.wachspress_interval([[0, 0], [0, 0, 0]])
    with pytest.raises(ValueError, match=r"points\[0\]: entry 2"):
        p.wachspress_interval([["1/2", "abc"]])
    with pytest.raises(TypeError, match="not a number"):
        p.wachspress_interval([[0.5, object()]])
    with pytest.raises(ValueError, match="shape"):
        p.wachspress_interval(np.array([[0.5, 0.5]])).contains(np.zeros((2, 4)))


def test_the_readme_example_runs():
    text = (ROOT / "python" / "README.md").read_text()
    start = text.index("## Certified enclosures")
    end = text.find("\n## ", start + 1)
    blocks = re.findall(r"```python\n(.*?)```", text[start : end if end != -1 else None], re.S)
    assert len(blocks) == 1
    namespace: dict = {}
    exec(compile(blocks[0], "python/README.md", "exec"), namespace)  # its asserts run
    assert isinstance(namespace["e"], Enclosures)
