#!/usr/bin/env bash
# Issue 11's "exact within 2x of the f64 path on small-integer 3D polytopes", whole process:
# CPU time (user + sys) of `polardual coords P --points PTS` (exact) over that of
# `coords P --points PTS --f64` on 100 000 strictly interior points p/64 of the cube, the
# octahedron and the truncated octahedron (gen3d.py), --threads 1, best of REPEATS
# (default 3), exact and f64 interleaved; the load average is printed with every line.
# The cases `cube6`, `octa6`, `trunc6` use the same points rounded to denominators 10^6
# (`round(0.999 x 10^6) / 10^6`, so they stay strictly inside): slacks beyond 2^16, where
# the u128 route declines and the fixed-width route (or the rational one) runs. BASE, if
# set, is a second binary (e.g. main's) timed in the same run, exact only, as `base_s`.
#   BIN=target/release/polardual bash benches/filter/exact_vs_f64_3d.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
OUT=${OUT:-target/bench-filter}
BIN=${BIN:-target/release/polardual}
REPEATS=${REPEATS:-3}
mkdir -p "$OUT"
[ -f "$OUT/trunc.pts" ] || (cd "$OUT" && python3 "$here/gen3d.py")
for p in cube octa trunc; do
  [ -f "$OUT/${p}6.pts" ] || python3 - "$OUT/$p.pts" "$OUT/${p}6.pts" <<'PY'
import sys
from fractions import Fraction
with open(sys.argv[1]) as f, open(sys.argv[2], "w") as g:
    for line in f:
        xs = [Fraction(t) for t in line.split()]
        g.write(" ".join(str(Fraction(round(Fraction(999, 1000) * x * 10**6), 10**6)) for x in xs) + "\n")
PY
done
# cpu BIN POLYTOPE POINTS [ARGS]: user + sys seconds of one run
cpu() { /usr/bin/time -f "%U %S" -o "$OUT/t" nice "$1" coords "$OUT/$2.ext" --points "$OUT/$3.pts" --threads 1 "${@:4}" >"$OUT/o"; awk '{print $1+$2}' "$OUT/t"; }
min() { awk -v a="$1" -v b="$2" 'BEGIN{print (b<a?b:a)}'; }
printf '%-6s %9s %9s %11s %9s  %s\n' case exact_s f64_s exact/f64 base_s load
for c in cube octa trunc cube6 octa6 trunc6; do
  p=${c%6}
  be=999; bf=999; bb=999
  for ((i = 0; i < REPEATS; i++)); do
    be=$(min "$be" "$(cpu "$BIN" $p $c)"); bf=$(min "$bf" "$(cpu "$BIN" $p $c --f64)")
    if [ -n "${BASE:-}" ]; then bb=$(min "$bb" "$(cpu "$BASE" $p $c)"); fi
  done
  [ -n "${BASE:-}" ] || bb=-
  printf '%-6s %9s %9s %11s %9s  %s\n' $c "$be" "$bf" "$(awk -v a="$be" -v b="$bf" 'BEGIN{printf "%.2f", a/b}')" "$bb" "$(cut -d' ' -f1-3 /proc/loadavg)"
done
