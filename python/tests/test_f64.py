"""The numpy side: shapes, dtypes, agreement with the exact path, and the GIL released."""

from __future__ import annotations

import itertools
import threading
import time
from fractions import Fraction as F

import numpy as np
import pytest

from polardual import Polytope
from conftest import PENTAGON

CUBE = list(itertools.product([0, 1], repeat=3))


def random_interior(p: Polytope, n: int, seed: int = 1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    verts = np.array([[float(c) for c in v] for v in p.vertices])
    lam = rng.random((n, len(verts))) + 0.05
    return (lam / lam.sum(axis=1, keepdims=True)) @ verts


def test_shapes_and_dtypes():
    p = Polytope.from_vertices(PENTAGON)
    x = random_interior(p, 10)
    out = p.wachspress_f64(x)
    assert out.shape == (10, 5) and out.dtype == np.float64
    assert out.flags["C_CONTIGUOUS"]
    # empty input, non-contiguous input, float32 and integer input
    assert p.wachspress_f64(np.zeros((0, 2))).shape == (0, 5)
    wide = np.zeros((10, 4))
    wide[:, ::2] = x
    assert np.array_equal(p.wachspress_f64(wide[:, ::2]), out)
    assert p.wachspress_f64(x.astype(np.float32)).dtype == np.float64
    cube = Polytope.from_vertices(CUBE)
    ints = cube.wachspress_f64(np.array([[0, 0, 0], [1, 1, 1]]))
    assert ints.shape == (2, 8) and ints[0, 0] == 1.0 and ints[1, 7] == 1.0
    # a redundant input row is a column of zeros (as in coords --f64)
    r = Polytope.from_vertices(CUBE + [[F(1, 2)] * 3]).wachspress_f64(np.array([[0.3, 0.2, 0.1]]))
    assert r.shape == (1, 9) and r[0, 8] == 0.0
    with pytest.raises(ValueError, match="2-dimensional"):
        p.wachspress_f64(np.zeros((2, 2, 2)))


def test_f64_is_the_exact_value_rounded():
    # the f64 path rounds the exact closed form: within a few ulps of the exact
    # coordinates at the same (exact dyadic) points
    p = Polytope.from_vertices(PENTAGON)
    x = random_interior(p, 50)
    out = p.wachspress_f64(x)
    for row, xs in zip(out, x):
        exact = p.wachspress([float(v) for v in xs]).coordinates
        assert np.all(np.abs(row - np.array([float(b) for b in exact])) <= 8 * 2.0**-53)
    # partition of unity up to rounding
    assert np.allclose(out.sum(axis=1), 1.0, rtol=0, atol=1e-15)


def test_threads_give_the_same_numbers():
    p = Polytope.from_vertices(CUBE)
    x = random_interior(p, 3000)
    one = p.wachspress_f64(x, threads=1)
    assert np.array_equal(one, p.wachspress_f64(x, threads=2))
    assert np.array_equal(one, p.wachspress_f64(x))


def test_the_gil_is_released():
    """While one thread is inside wachspress_f64, another runs Python code. With the GIL
    held for the whole call the main thread could run no bytecode between the worker's
    entry and exit, and `inside` below would stay 0."""
    p = Polytope.from_vertices(CUBE)
    x = random_interior(p, 1)
    # size the call to last at least ~0.4 s on this machine, whatever its speed
    n = 20_000
    while True:
        big = np.repeat(x, n, axis=0)
        t0 = time.perf_counter()
        p.wachspress_f64(big, threads=1)
        if time.perf_counter() - t0 > 0.4 or n > 5_000_000:
            break
        n *= 4
    span = {}

    def work():
        span["start"] = time.perf_counter()
        p.wachspress_f64(big, threads=1)
        span["end"] = time.perf_counter()

    t = threading.Thread(target=work)
    stamps = []
    t.start()
    while t.is_alive():
        stamps.append(time.perf_counter())
    t.join()
    length = span["end"] - span["start"]
    margin = 0.1 * length
    inside = sum(span["start"] + margin < s < span["end"] - margin for s in stamps)
    assert inside > 1000, (inside, length)
