#!/usr/bin/env bash
# benches/threads.sh [POINTS] [REPEATS] — all cores on a batch (issue 11, item 4).
#
# Whole-process wall time of `coords --points` (exact and --f64) and `check` on POINTS
# points (default 1 000 000) inside a pentagon with small integer vertices, with
# --threads 1 and --threads 2 in the same run, each REPEATS times (default 3; the minimum
# is kept). Prints the ratio t(1 thread) / t(2 threads) for each command and checks that
# both outputs are byte-identical. With BASELINE=path/to/an/older/polardual (one without
# --threads) its sequential time is measured too, for the cost of the pipeline itself.
#
# The machine may be shared: run it with nothing else of yours running, under `nice`, and
# repeat. Build first: cargo build --release.
set -euo pipefail
POINTS=${1:-1000000}
REPEATS=${2:-3}
BIN=${POLARDUAL:-$(dirname "$0")/../target/release/polardual}
BASELINE=${BASELINE:-}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

printf 'V-representation\nbegin\n5 3 integer\n1 0 0\n1 4 0\n1 5 3\n1 2 5\n1 -1 2\nend\n' > "$dir/p.ext"
# deterministic points in [1, 3]^2 (inside the pentagon), two decimals each
awk -v n="$POINTS" 'BEGIN { s = 12345; for (i = 0; i < n; i++) {
  s = (s * 1103515245 + 12345) % 2147483648; a = 100 + s % 201;
  s = (s * 1103515245 + 12345) % 2147483648; b = 100 + s % 201;
  printf "%d/100 %d/100\n", a, b } }' > "$dir/pts.txt"
"$BIN" coords "$dir/p.ext" --points "$dir/pts.txt" --f64 > "$dir/vals.txt"

echo "machine: $(nproc) cores, $(uname -sr); $(date -u '+%Y-%m-%d %H:%M UTC'); $POINTS points, best of $REPEATS"

# best wall time of REPEATS runs of "$@" (stdout to $dir/out), in seconds
best() {
  local b="" t
  for _ in $(seq "$REPEATS"); do
    local s e
    s=$(date +%s.%N)
    "$@" > "$dir/out" || [ $? -eq 1 ]
    e=$(date +%s.%N)
    t=$(echo "$e - $s" | bc -l)
    if [ -z "$b" ] || [ "$(echo "$t < $b" | bc -l)" = 1 ]; then b=$t; fi
  done
  echo "$b"
}

run_case() {
  local name=$1
  shift
  local t1 t2 base="-"
  t1=$(best "$BIN" "$@" --threads 1)
  cp "$dir/out" "$dir/out1"
  t2=$(best "$BIN" "$@" --threads 2)
  cmp -s "$dir/out1" "$dir/out" || { echo "$name: outputs differ between 1 and 2 threads" >&2; exit 1; }
  if [ -n "$BASELINE" ]; then
    base=$(best "$BASELINE" "$@")
    cmp -s "$dir/out1" "$dir/out" || { echo "$name: output differs from the baseline" >&2; exit 1; }
    base=$(printf '%.2f' "$base")
  fi
  printf '%-14s baseline %6s s   1 thread %6.2f s   2 threads %6.2f s   ratio 1/2 = %.2fx\n' \
    "$name" "$base" "$t1" "$t2" "$(echo "$t1 / $t2" | bc -l)"
}

run_case "coords exact" coords "$dir/p.ext" --points "$dir/pts.txt"
run_case "coords --f64" coords "$dir/p.ext" --points "$dir/pts.txt" --f64
run_case "check" check "$dir/p.ext" --points "$dir/pts.txt" --values "$dir/vals.txt" --json
