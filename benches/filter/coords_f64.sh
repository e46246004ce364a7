#!/usr/bin/env bash
# Whole-process time of `polardual coords P --points PTS --f64 [--json]` on 100 000 points
# in the CGAL pentagon, a 20-gon, a 100-gon and a pentagonal prism, for a baseline binary
# and a new one in the same run (interleaved), with the outputs compared byte for byte.
#   BASE=/tmp/polardual-base NEW=target/release/polardual bash benches/filter/coords_f64.sh
# Inputs are written by gen.py (fixed seed) into $OUT (default target/bench-filter).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
OUT=${OUT:-target/bench-filter}
BASE=${BASE:?set BASE to the baseline binary}
NEW=${NEW:-target/release/polardual}
mkdir -p "$OUT"
[ -f "$OUT/prism.pts" ] || (cd "$OUT" && python3 "$here/gen.py")
printf '%-14s %10s %10s %8s %s\n' case base_cpu_s new_cpu_s ratio output
for p in pent poly20 poly100 prism; do
  for j in "" --json; do
    for b in base new; do
      bin=$BASE; [ $b = new ] && bin=$NEW
      /usr/bin/time -f "%U %S" -o "$OUT/t_$b" "$bin" coords "$OUT/$p.ext" --points "$OUT/$p.pts" --f64 $j >"$OUT/o_$b"
    done
    tb=$(awk '{print $1+$2}' "$OUT/t_base"); tn=$(awk '{print $1+$2}' "$OUT/t_new")
    same=identical; cmp -s "$OUT/o_base" "$OUT/o_new" || same=DIFFERENT
    printf '%-14s %10s %10s %8s %s\n' "$p$j" "$tb" "$tn" "$(awk -v a="$tb" -v b="$tn" 'BEGIN{printf "%.2f", (b>0?a/b:0)}')" "$same"
  done
done
