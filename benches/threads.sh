#!/usr/bin/env bash
# benches/threads.sh [POINTS] [REPEATS] — all cores on a batch (issue 11, item 4).
#
# Whole-process wall time of `coords --points` (exact and --f64) and `check` on POINTS
# points (default 1 000 000) inside a pentagon with small integer vertices, with
# --threads 1 and --threads 2 in the same run, each REPEATS times (default 3; the minimum
# is kept). Prints the wall ratio t(1 thread) / t(2 threads) for each command, the CPU time
# (user + system) of each, and checks that both outputs are byte-identical; `check --golden`
# (judging against a golden file of the first GOLDEN points) and `verify` too; and, for the
# best run of each, the voluntary / involuntary context switches (threads that block on
# each other / are preempted) and the peak RSS. Each round also runs two one-thread
# processes side by side: 2·t1 / (their wall time) is the speed-up this machine gave two
# independent processes then (on a VM whose host is busy it falls well below 2, and no
# thread count can beat it). Each line shows the 1-minute load
# average after its runs (/proc/loadavg), so a ratio measured on a loaded machine shows it. With BASELINE=path/to/an/older/polardual (one without
# --threads) its sequential time is measured too, for the cost of the pipeline itself.
#
# The machine may be shared: run it with nothing else of yours running, under `nice`, and
# repeat. With the kernel's autogroup scheduling (/proc/sys/kernel/sched_autogroup_enabled)
# a session gets one share of the CPU however many threads it runs, so on a loaded machine
# the wall ratio stays near 1; the CPU columns still show the parallel overhead. Build first: cargo build --release.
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

# one run of "$@" (stdout to $dir/out): sets $t (wall s), $c (user + system s) and $x
# (voluntary / involuntary context switches, peak RSS)
once() {
  local u s w i m
  /usr/bin/time -f '%e %U %S %w %c %M' -o "$dir/time" "$@" > "$dir/out" || [ $? -eq 1 ]
  read -r t u s w i m < "$dir/time"
  c=$(echo "$u + $s" | bc -l); x="$w/$i $((m / 1024))MB"
}

# wall time of two one-thread runs of "$@" side by side (the later one to finish): what
# the machine gives two independent processes at that moment
pair() {
  local a b
  ( /usr/bin/time -f '%e' -o "$dir/pa" "$@" > /dev/null || true ) &
  /usr/bin/time -f '%e' -o "$dir/pb" "$@" > /dev/null || true
  wait
  read -r a < "$dir/pa"; read -r b < "$dir/pb"
  echo "$a $b" | awk '{ print ($1 > $2 ? $1 : $2) }'
}

lt() { [ "$(echo "$1 < $2" | bc -l)" = 1 ]; }

# REPEATS rounds, each: --threads 1, --threads 2, then two --threads 1 side by side; the
# best of each is kept (interleaved, so a change in what the host gives this machine's
# two cores hits all three alike)
run_case() {
  local name=$1
  shift
  local t1="" t2="" tp="" c1 c2 x1 x2 base="-" p r
  for ((r = 0; r < REPEATS; r++)); do
    once "$BIN" "$@" --threads 1
    if [ -z "$t1" ] || lt "$t" "$t1"; then t1=$t; c1=$c; x1=$x; fi
    cp "$dir/out" "$dir/out1"
    once "$BIN" "$@" --threads 2
    if [ -z "$t2" ] || lt "$t" "$t2"; then t2=$t; c2=$c; x2=$x; fi
    cmp -s "$dir/out1" "$dir/out" || { echo "$name: outputs differ between 1 and 2 threads" >&2; exit 1; }
    p=$(pair "$BIN" "$@" --threads 1)
    if [ -z "$tp" ] || lt "$p" "$tp"; then tp=$p; fi
  done
  if [ -n "$BASELINE" ]; then
    local bb=""
    for ((r = 0; r < REPEATS; r++)); do
      once "$BASELINE" "$@"
      if [ -z "$bb" ] || lt "$t" "$bb"; then bb=$t; fi
    done
    cmp -s "$dir/out1" "$dir/out" || { echo "$name: output differs from the baseline" >&2; exit 1; }
    base=$(printf '%.2f' "$bb")
  fi
  # wall ratio t1/t2; CPU ratio c2/c1 (the parallel overhead); 2·c1/c2 is the speed-up two
  # idle cores would give at that overhead; 2·t1/pair is the speed-up the machine gave two
  # independent processes (the bound for any program on these two cores at that time)
  printf '%-14s load %-5s baseline %6s s | 1 thread %6.2f s (cpu %6.2f) | 2 threads %6.2f s (cpu %6.2f) | wall 1/2 = %.2fx, cpu 2/1 = %.2f, 2·cpu1/cpu2 = %.2fx | 2 processes side by side %6.2f s: 2·t1/pair = %.2fx | switches vol/invol, peak RSS: %s, %s\n' \
    "$name" "$(cut -d' ' -f1 /proc/loadavg)" "$base" "$t1" "$c1" "$t2" "$c2" "$(echo "$t1 / $t2" | bc -l)" "$(echo "$c2 / $c1" | bc -l)" "$(echo "2 * $c1 / $c2" | bc -l)" "$tp" "$(echo "2 * $t1 / $tp" | bc -l)" "$x1" "$x2"
}

run_case "coords exact" coords "$dir/p.ext" --points "$dir/pts.txt"
run_case "coords --f64" coords "$dir/p.ext" --points "$dir/pts.txt" --f64
run_case "check" check "$dir/p.ext" --points "$dir/pts.txt" --values "$dir/vals.txt" --json
# a golden file holds at most 5 000 000 JSON values (MAX_JSON_VALUES): the first
# GOLDEN points (default 200 000) of the same points, with their rows of VALS
GOLDEN=$(( POINTS < ${GOLDEN:-200000} ? POINTS : ${GOLDEN:-200000} ))
head -n "$GOLDEN" "$dir/pts.txt" > "$dir/gpts.txt"
# (awk, not grep | head: under pipefail a closed pipe would end the script)
awk -v n="$GOLDEN" '!/^#/ { if (c++ < n) print; else exit }' "$dir/vals.txt" > "$dir/gvals.txt"
"$BIN" golden "$dir/p.ext" --points "$dir/gpts.txt" -o "$dir/p.golden.json"
run_case "check --golden" check --golden "$dir/p.golden.json" --values "$dir/gvals.txt" --json
run_case "verify" verify --json
