"""Bad input raises ValueError with the text of the release CLI's `error:` line on the same
input; nothing panics across the FFI boundary."""

from __future__ import annotations

import re

import numpy as np
import pytest

import polardual
from polardual import Cone, Polytope
from conftest import cli_error, ext_text, write

SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1]]
HEADER = 3  # cdd files from ext_text: V-representation / begin / size line

BAD_FILES = {
    "empty.ext": "",
    "garbage.ext": "V-representation\nbegin\n3 3 rational\n1 0 0\n1 a 0\n1 0 1\nend\n",
    "columns.json": '{"vertices": [[0, 0], [1, 0, 0], [0, 1]]}',
    "duplicate.ext": ext_text([[0, 0], [1, 0], [0, 1], [1, 0]]),
    "few.ext": ext_text([[0, 0], [1, 0]]),
    "flat.ext": ext_text([[0, 0], [1, 1], [2, 2], [3, 3]]),
    "nan.ext": "V-representation\nbegin\n3 3 real\n1 0 0\n1 nan 0\n1 0 1\nend\n",
    "zero_ray.ext": ext_text([[0, 0]], rays=[[1, 0], [0, 0]]),
    "line.ine": "H-representation\nbegin\n1 3 rational\n0 1 0\nend\n",
    "infeasible.ine": "H-representation\nbegin\n2 2 rational\n-1 1\n-1 -1\nend\n",
    "contradiction.ine": "H-representation\nbegin\n2 3 rational\n-1 0 0\n1 1 0\nend\n",
    "huge_number.ext": ext_text([[0, 0], [1, 0], [0, "1/0"]]),
}


@pytest.mark.parametrize("name", sorted(BAD_FILES))
def test_bad_files_raise_the_cli_message(cli, tmp_path, name):
    path = write(tmp_path, name, BAD_FILES[name])
    expected = cli_error(cli, "coords", path, "--at", "0,0")
    with pytest.raises(ValueError) as e:
        Polytope.read(path)
    assert str(e.value) == expected


def test_missing_file(cli, tmp_path):
    path = tmp_path / "nope.ext"
    expected = cli_error(cli, "coords", path, "--at", "0,0")
    with pytest.raises(ValueError) as e:
        Polytope.read(path)
    assert str(e.value) == expected


def as_rows(message: str, path, name: str) -> str:
    """The CLI's message on a file of ext_text rows, with file:line renamed to the rows'
    own numbering (`<vertices>:ROW`, ROW from 1, entries without cdd's leading 1), as
    from_vertices names them."""
    message = re.sub(
        re.escape(str(path)) + r":(\d+)",
        lambda m: f"{name}:{int(m.group(1)) - HEADER}",
        message,
    )
    message = re.sub(r"line (\d+)", lambda m: f"line {int(m.group(1)) - HEADER}", message)
    # a cdd row starts with its homogenizing 1, which a Python row does not have
    message = re.sub(r"entry (\d+) of the row", lambda m: f"entry {int(m.group(1)) - 1} of the row", message)
    return message.replace(str(path), name)


@pytest.mark.parametrize(
    "rows",
    [
        [[0, 0], [1, 0], [0, 1], [1, 0]],
        [[0, 0], [1, 1], [2, 2]],
        [[0, 0], [1, 0]],
        [[0, 0], [1, 0], [0, "1/0"]],
        [[0, 0], [1, 0], [0, float("nan")]],
        [[0, 0], [1, 0], [0, float("inf")]],
    ],
)
def test_bad_rows_raise_the_cli_message(cli, tmp_path, rows):
    path = write(tmp_path, "rows.ext", ext_text([[str(c) if isinstance(c, float) else c for c in r] for r in rows]))
    expected = as_rows(cli_error(cli, "coords", path, "--at", "0,0"), path, "<vertices>")
    with pytest.raises(ValueError) as e:
        Polytope.from_vertices(rows)
    assert str(e.value) == expected


@pytest.mark.parametrize(
    "at,extend",
    [
        ("2,0", False),  # outside
        ("2,1", True),  # outside, on the hyperplane y = 1 of a facet
        ("1,2,3", False),  # wrong dimension
        ("1/0,0", False),  # bad number
        ("x,0", False),
    ],
)
def test_bad_points_raise_the_cli_message(cli, tmp_path, at, extend):
    path = write(tmp_path, "sq.ext", ext_text(SQUARE))
    args = ["coords", path, "--at", at] + (["--extend"] if extend else [])
    expected = cli_error(cli, *args)
    with pytest.raises(ValueError) as e:
        Polytope.read(path).wachspress(at.split(","), extend=extend)
    # the CLI names the point by its flag, the package by its argument
    assert "--at: " + str(e.value)[len("x: ") :] == expected


def test_outside_an_h_representation_names_the_facet_line(cli, tmp_path):
    path = write(
        tmp_path,
        "sq.ine",
        "H-representation\nbegin\n4 3 rational\n0 1 0\n1 -1 0\n0 0 1\n1 0 -1\nend\n",
    )
    expected = cli_error(cli, "coords", path, "--at", "1/2,3")
    assert "is the inequality on" in expected
    with pytest.raises(ValueError) as e:
        Polytope.read(path).wachspress(["1/2", "3"])
    assert "--at: " + str(e.value)[len("x: ") :] == expected


def test_f64_batch_errors_name_the_point(cli, tmp_path):
    path = write(tmp_path, "sq.ext", ext_text(SQUARE))
    pts = write(tmp_path, "pts.txt", "0.5 0.5\n0.25 0.25\n3 0.5\n")
    expected = cli_error(cli, "coords", path, "--points", pts, "--f64")
    p = Polytope.read(path)
    with pytest.raises(ValueError) as e:
        p.wachspress_f64(np.array([[0.5, 0.5], [0.25, 0.25], [3, 0.5]]))
    # PTS:LINE (1-based) in the CLI, points[INDEX] (0-based) here
    assert str(e.value) == expected.replace(f"{pts}:3", "points[2]")
    with pytest.raises(ValueError, match=r"points\[1\]: NaN is not a finite number"):
        p.wachspress_f64(np.array([[0.5, 0.5], [np.nan, 0.5]]))
    with pytest.raises(ValueError, match="expected 2"):
        p.wachspress_f64(np.zeros((3, 3)))


def test_cone_and_dual_errors(cli, tmp_path):
    # a cone with a line is not pointed
    rays = [[1, 0], [-1, 0], [0, 1]]
    path = write(tmp_path, "c.ext", ext_text([], rays=rays).replace("rational", "rational"))
    expected = cli_error(cli, "cone", path, "--vector", "0,1")
    with pytest.raises(ValueError) as e:
        Cone.from_rays(rays)
    assert str(e.value) == expected.replace(str(path), "<rays>")
    # a vector outside the quadrant
    q = write(tmp_path, "q.ext", ext_text([], rays=[[1, 0], [0, 1]]))
    expected = cli_error(cli, "cone", q, "--vector", "-1,1")
    with pytest.raises(ValueError) as e:
        Cone.from_rays([[1, 0], [0, 1]]).vector_coordinates([-1, 1])
    assert str(e.value) == expected.replace(str(q), "<rays>").replace("--vector: ", "vector: ")
    # the polar dual at a boundary point
    sq = write(tmp_path, "sq.ext", ext_text(SQUARE))
    expected = cli_error(cli, "dual", sq, "--at", "1,0")
    with pytest.raises(ValueError) as e:
        Polytope.read(sq).polar_dual([1, 0])
    assert str(e.value) == expected


def test_no_panic_crosses_the_boundary():
    # a deliberate panic inside the native guard comes out as an exception, and the
    # interpreter goes on
    with pytest.raises(RuntimeError, match="internal error"):
        polardual._native._panic_for_test()
    assert Polytope.from_vertices(SQUARE).dim == 2


def test_check_input_errors():
    p = Polytope.from_vertices(SQUARE)
    with pytest.raises(ValueError, match="rows for"):
        polardual.check(p, np.array([[0.5, 0.5]]), np.zeros((2, 4)))
    with pytest.raises(ValueError, match="expected 4"):
        polardual.check(p, np.array([[0.5, 0.5]]), np.zeros((1, 3)))
    with pytest.raises(ValueError, match="not a finite number"):
        polardual.check(p, np.array([[0.5, 0.5]]), np.full((1, 4), np.inf))
    with pytest.raises(ValueError, match="outside"):
        polardual.check(p, np.array([[1.5, 0.5]]), np.zeros((1, 4)))
