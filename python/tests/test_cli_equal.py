"""The exact path returns the same Fractions as `polardual coords --json` (and `cone`,
`cdv`, `golden`) of the release CLI on the same input."""

from __future__ import annotations

import itertools
import json
from fractions import Fraction as F

import numpy as np
import pytest

import polardual
from polardual import Cone, Polytope
from conftest import PENTAGON, cli_json, ext_text, fr, run_cli, write

def exact(v: float) -> str:
    """The exact value of a double as `p/q` text (the CLI reads decimals as decimals)."""
    q = F(float(v))
    return f"{q.numerator}/{q.denominator}"


CASES = {
    "pentagon": (ext_text(PENTAGON), ["1/2 1/2", "1/4 1/4", "1 0", "5/8 3/8", "0.3 0.7"]),
    "cube_redundant": (
        ext_text(list(itertools.product([0, 2], repeat=3)) + [[1, 1, 1]]),
        ["1 1 1", "1/3 1/5 1/7", "2 1 1", "0 0 0", "1/2 2 1/2"],
    ),
    "octahedron_h": (
        "H-representation\nbegin\n8 4 integer\n"
        + "".join(f"1 {a} {b} {c}\n" for a, b, c in itertools.product([-1, 1], repeat=3))
        + "end\n",
        ["0 0 0", "1/4 1/8 -1/3", "1/2 1/2 0", "1 0 0"],
    ),
    "quadrant_rays": (ext_text([[0, 0], [1, 0]], rays=[[1, 0], [0, 3]]), ["1 1", "1/2 1/2", "3 0"]),
    "box4": (ext_text(list(itertools.product([0, 1], repeat=4))), ["1/2 1/3 1/4 1/5", "0 1/2 1/2 1"]),
}


@pytest.mark.parametrize("name", sorted(CASES))
@pytest.mark.parametrize("gradient", [False, True])
def test_coords_json(cli, tmp_path, name, gradient):
    text, pts = CASES[name]
    path = write(tmp_path, name + (".ine" if "H-rep" in text else ".ext"), text)
    ptsf = write(tmp_path, "pts.txt", "\n".join(pts) + "\n")
    args = ["coords", path, "--points", ptsf, "--json"] + (["--gradient"] if gradient else [])
    doc = cli_json(cli, *args)
    p = Polytope.read(path)
    assert [fr(v) for v in doc["vertices"]] == [list(v) for v in p.input_vertices]
    assert doc["redundant"] == list(p.redundant_rows)
    for line, q in zip(pts, doc["points"]):
        c = p.wachspress(line.split(), gradient=gradient)
        assert list(c.x) == fr(q["x"])
        assert c.location == q["location"]
        assert list(c.coordinates) == fr(q["coordinates"])
        assert list(c.weights) == fr(q["weights"])
        if "ray_coordinates" in q:
            assert list(c.ray_coordinates) == fr(q["ray_coordinates"])
            assert list(c.ray_weights) == fr(q["ray_weights"])
        else:
            assert c.ray_coordinates == ()
        if gradient and "gradients" in q and q["gradients"] is not None:
            assert [list(g) for g in c.gradients] == [fr(g) for g in q["gradients"]]


@pytest.mark.parametrize("name", ["pentagon", "cube_redundant", "box4"])
def test_f64_equals_the_cli_f64_bit_for_bit(cli, tmp_path, name):
    text, pts = CASES[name]
    path = write(tmp_path, name + ".ext", text)
    rng = np.random.default_rng(7)
    p = Polytope.read(path)
    verts = np.array([[float(c) for c in v] for v in p.vertices])
    lam = rng.random((200, len(verts))) + 0.01
    x = (lam / lam.sum(axis=1, keepdims=True)) @ verts
    # each double written as the exact fraction it is, so the CLI reads the same points
    ptsf = write(tmp_path, "pts.txt", "".join(" ".join(exact(v) for v in r) + "\n" for r in x))
    doc = cli_json(cli, "coords", path, "--points", ptsf, "--json", "--f64")
    ours = p.wachspress_f64(x)
    theirs = np.array([q["coordinates"] for q in doc["points"]], dtype=np.float64)
    assert ours.shape == theirs.shape
    assert np.array_equal(ours, theirs)


def test_cone_json(cli, tmp_path):
    rays = [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, -1]]
    path = write(tmp_path, "c.ext", ext_text([], rays=rays))
    for v in ["1,1,1", "1/2,1/3,0", "2,1,0"]:
        doc = cli_json(cli, "cone", path, "--vector", v, "--json")
        vc = Cone.from_rays(rays).vector_coordinates(v.split(","))
        assert list(vc.mu) == fr(doc["mu"])
        assert vc.omega == F(doc["omega"])
        assert vc.location == doc["location"]


def test_cdv_json(cli, tmp_path):
    # cdv needs the origin inside: the centred cube with a pyramid on top
    cube = list(itertools.product([-1, 1], repeat=3))
    path = write(tmp_path, "cube.ext", ext_text(cube + [[0, 0, 2]]))
    r = run_cli(cli, "cdv", path, "--json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    m = Polytope.read(path).cdv_matrix()
    assert m.n == len(doc["vertices"])
    assert [list(e) for e in m.edges] == doc["edges"]
    assert m.dense() == [fr(row) for row in doc["matrix"]]
    inertia = doc["inertia"]
    assert (m.inertia.positive, m.inertia.zero, m.inertia.negative) == (
        inertia["positive"],
        inertia["zero"],
        inertia["negative"],
    )
    for k in ["symmetric", "edge_pattern", "mv_zero", "row_sums"]:
        assert m.checks[k] == doc["checks"][k]


def test_cdv_without_scipy_is_a_dict(monkeypatch):
    import builtins

    real = builtins.__import__

    def no_scipy(name, *a, **k):
        if name.startswith("scipy"):
            raise ImportError("no scipy here")
        return real(name, *a, **k)

    monkeypatch.setattr(builtins, "__import__", no_scipy)
    m = Polytope.from_vertices(list(itertools.product([-1, 1], repeat=3))).cdv_matrix()
    assert m.matrix == m.entries


def test_scipy_matrix_when_available():
    sp = pytest.importorskip("scipy.sparse")
    m = Polytope.from_vertices(list(itertools.product([-1, 1], repeat=3))).cdv_matrix()
    assert sp.issparse(m.matrix) and m.matrix.shape == (8, 8)
    dense = m.matrix.toarray()
    for (i, j), v in m.entries.items():
        assert dense[i, j] == float(v)


def test_golden_files_are_the_clis(cli, tmp_path):
    """A golden file written by the package is read by `polardual check --golden`, and one
    written by `polardual golden` is read by the package; both judge the same values the
    same way as `check`."""
    text, pts = CASES["pentagon"]
    path = write(tmp_path, "p.ext", text)
    ptsf = write(tmp_path, "pts.txt", "\n".join(pts) + "\n")
    p = Polytope.read(path)
    ours = tmp_path / "ours.json"
    assert polardual.golden(p, [s.split() for s in pts], ours) == len(pts)
    theirs = tmp_path / "theirs.json"
    r = run_cli(cli, "golden", path, "--points", ptsf, "-o", theirs)
    assert r.returncode == 0, r.stderr
    coords = [p.wachspress(s.split()).coordinates for s in pts]
    values = np.array([[float(b) for b in c] for c in coords])
    values[1, 0] += 1e-6  # one wrong value
    vals = write(tmp_path, "vals.txt", "".join(" ".join(exact(v) for v in r) + "\n" for r in values))
    for g in [ours, theirs]:
        rc = run_cli(cli, "check", "--golden", g, "--values", vals, "--json")
        assert rc.returncode == 1, rc.stderr  # a comparison failed
        doc = json.loads(rc.stdout)
        rep = polardual.check_golden(g, values)
        assert not rep.passed and rep.beyond_tolerance == doc["beyond_tolerance"] == 1
        assert rep.worst_point == doc["worst_point"] == 1
        assert rep.max_abs_error == doc["max_abs_error"]
    direct = polardual.check(p, [s.split() for s in pts], values)
    assert direct.beyond_tolerance == 1 and direct.max_abs_error == rep.max_abs_error
