#!/usr/bin/env bash
# Issue 11's "exact within 2x of the f64 path on small-integer 3D polytopes", whole process:
# CPU time (user + sys) of `polardual coords P --points PTS` (exact) over that of
# `coords P --points PTS --f64` on 100 000 strictly interior points p/64 of the cube, the
# octahedron and the truncated octahedron (gen3d.py), --threads 1, best of REPEATS
# (default 3), exact and f64 interleaved; the load average is printed with every line.
#   BIN=target/release/polardual bash benches/filter/exact_vs_f64_3d.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
OUT=${OUT:-target/bench-filter}
BIN=${BIN:-target/release/polardual}
REPEATS=${REPEATS:-3}
mkdir -p "$OUT"
[ -f "$OUT/trunc.pts" ] || (cd "$OUT" && python3 "$here/gen3d.py")
cpu() { /usr/bin/time -f "%U %S" -o "$OUT/t" nice "$BIN" coords "$OUT/$1.ext" --points "$OUT/$1.pts" --threads 1 "${@:2}" >"$OUT/o"; awk '{print $1+$2}' "$OUT/t"; }
printf '%-6s %9s %9s %11s  %s\n' case exact_s f64_s exact/f64 load
for p in cube octa trunc; do
  be=999; bf=999
  for ((i = 0; i < REPEATS; i++)); do
    te=$(cpu $p); tf=$(cpu $p --f64)
    be=$(awk -v a="$be" -v b="$te" 'BEGIN{print (b<a?b:a)}'); bf=$(awk -v a="$bf" -v b="$tf" 'BEGIN{print (b<a?b:a)}')
  done
  printf '%-6s %9s %9s %11s  %s\n' $p "$be" "$bf" "$(awk -v a="$be" -v b="$bf" 'BEGIN{printf "%.2f", a/b}')" "$(cut -d' ' -f1-3 /proc/loadavg)"
done
