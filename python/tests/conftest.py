"""Shared helpers: the release CLI (for cross-checks) and small polytope files."""

from __future__ import annotations

import json
import os
import subprocess
from fractions import Fraction
from pathlib import Path
from typing import List, Sequence

import pytest

ROOT = Path(__file__).resolve().parents[2]


def cli_path() -> Path:
    """The release CLI: $POLARDUAL_CLI, else the root's target/release/polardual
    (python/ci.sh builds it; CARGO_TARGET_DIR is honoured)."""
    env = os.environ.get("POLARDUAL_CLI")
    if env:
        return Path(env)
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    return target / "release" / "polardual"


@pytest.fixture(scope="session")
def cli() -> Path:
    p = cli_path()
    if not p.exists():
        pytest.fail(f"the release CLI {p} is missing: run `cargo build --release` first")
    return p


def run_cli(cli: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [str(cli), *map(str, args)], capture_output=True, text=True, timeout=600
    )


def cli_json(cli: Path, *args: str):
    r = run_cli(cli, *args)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def cli_error(cli: Path, *args: str) -> str:
    """The CLI's one `error:` line (exit 2), without the `error: ` prefix."""
    r = run_cli(cli, *args)
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    lines = r.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), r.stderr
    return lines[0][len("error: ") :]


def ext_text(rows: Sequence[Sequence[object]], rays: Sequence[Sequence[object]] = ()) -> str:
    """A cdd V-representation of points (and rays)."""
    d = len((list(rows) + list(rays))[0])
    body = [" ".join(["1", *map(str, r)]) for r in rows]
    body += [" ".join(["0", *map(str, r)]) for r in rays]
    return (
        "V-representation\nbegin\n"
        f"{len(body)} {d + 1} rational\n" + "\n".join(body) + "\nend\n"
    )


def write(tmp_path: Path, name: str, text: str) -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def fr(strings: Sequence[str]) -> List[Fraction]:
    return [Fraction(s) for s in strings]


# The pentagon of CGAL's Wachspress_coordinates_2 documentation (MATH.md, "peers"): at
# (1/2, 1/2) its Wachspress coordinates are 1/4, 1/4, 1/6, 1/6, 1/6.
PENTAGON = [
    [0, 0],
    [1, 0],
    [Fraction(5, 4), Fraction(3, 4)],
    [Fraction(1, 2), Fraction(3, 2)],
    [Fraction(-1, 4), Fraction(3, 4)],
]
