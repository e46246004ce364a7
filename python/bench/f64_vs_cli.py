"""Issue 12's goal: `wachspress_f64` on N points in a 3D polytope vs `polardual coords
--points PTS --f64` on the same points, same run, alternating, `nice`d by the caller.

    python python/bench/f64_vs_cli.py [--n 1000000] [--repeat 3] [--cli PATH]

Prints each timing with the load average and the ratio python / CLI (< 1: the package is
faster). The CLI reads the points from a file (shortest round-trip decimals, which it reads
exactly) and writes its text output to /dev/null; the package gets the same doubles as a
numpy array and returns an array. Threads: all cores on both sides.
"""

from __future__ import annotations

import argparse
import itertools
import os
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

import polardual

ROOT = Path(__file__).resolve().parents[2]


def load() -> str:
    return Path("/proc/loadavg").read_text().split()[0]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--polytope", default="truncated_octahedron")
    ap.add_argument(
        "--cli",
        default=str(Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target")) / "release" / "polardual"),
    )
    a = ap.parse_args()
    if a.polytope == "cube":
        verts = [list(v) for v in itertools.product([-1, 1], repeat=3)]
    else:
        # the truncated octahedron: all permutations of (0, ±1, ±2), 24 vertices, 14 facets
        verts = sorted(
            {p for s in itertools.product([1, -1], repeat=2) for p in itertools.permutations((0, s[0] * 1, s[1] * 2))}
        )
        verts = [list(v) for v in verts]
    p = polardual.Polytope.from_vertices(verts)
    rng = np.random.default_rng(12)
    v = np.array(verts, dtype=float)
    lam = rng.random((a.n, len(v))) ** 4 + 1e-3
    x = (lam / lam.sum(axis=1, keepdims=True)) @ v
    with tempfile.TemporaryDirectory() as tmp:
        poly = Path(tmp) / "p.ext"
        poly.write_text(
            "V-representation\nbegin\n"
            f"{len(verts)} 4 integer\n" + "".join("1 " + " ".join(map(str, r)) + "\n" for r in verts) + "end\n"
        )
        pts = Path(tmp) / "pts.txt"
        with pts.open("w") as f:
            for r in x.tolist():
                f.write(f"{r[0]!r} {r[1]!r} {r[2]!r}\n")
        print(f"{a.polytope}: {len(verts)} vertices, {len(p.facets)} facets; {a.n} points; cores {os.cpu_count()}")
        ratios = []
        for k in range(a.repeat):
            l0 = load()
            t0 = time.perf_counter()
            with open(os.devnull, "w") as devnull:
                subprocess.run([a.cli, "coords", str(poly), "--points", str(pts), "--f64"], check=True, stdout=devnull)
            t_cli = time.perf_counter() - t0
            l1 = load()
            t0 = time.perf_counter()
            out = p.wachspress_f64(x)
            t_py = time.perf_counter() - t0
            l2 = load()
            assert out.shape == (a.n, len(verts))
            ratios.append(t_py / t_cli)
            print(
                f"run {k + 1}: CLI {t_cli:.2f} s (load {l0}->{l1}), python {t_py:.2f} s (load {l1}->{l2}), "
                f"ratio python/CLI {t_py / t_cli:.2f}"
            )
        print(f"median ratio python/CLI: {statistics.median(ratios):.2f} (goal <= 1.5)")


if __name__ == "__main__":
    main()
