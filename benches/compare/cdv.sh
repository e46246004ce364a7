#!/usr/bin/env bash
# `polardual cdv` end to end: hull, M by the cone construction, its exact checks and the
# certified inertia, on the first N points of benches/common/sphere.rs (gen.py sphere3).
#
#   benches/compare/cdv.sh [--quick] [SIZE...]        (default sizes 1000 10000 100000)
#
# Per size: `polardual hull FILE --out ine` alone (the hull's share, same run) and
# `polardual cdv FILE --json`, each under /usr/bin/time -v (wall time, peak resident
# memory); the answer is checked by cdv_check.py (N vertices, every check true, inertia
# (1, 3, N-4)); growth exponents log(t2/t1)/log(n2/n1) of the cdv time. Results: ok, FAIL
# (exit 1), LIMIT (polardual refused at a documented work budget with exit 2; raise it with
# CDV_ARGS, e.g. "--max-simplices 100000000") or TIMEOUT (TIMEOUT s, default 1800).
# Baseline: Lovasz's closed formula on the same polytopes is in `cargo bench --bench cdv`
# (criterion; in process, so not in this table).
# Environment: POLARDUAL, OUT, PD_ARGS (extra flags for both commands: the ones hull and
# cdv share, e.g. "--threads 1"), CDV_ARGS (extra flags for cdv only: its budgets), TIMEOUT,
# REPEAT_BELOW (runs are repeated, best of 3, while under it; default 20 s).
# --quick: 1000 vertices, one run.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
quick=0
sizes=()
for a in "$@"; do
  case $a in
    --quick) quick=1 ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0"; exit 0 ;;
    [0-9]*) sizes+=("$a") ;;
    *) echo "error: unknown argument $a" >&2; exit 2 ;;
  esac
done
[ -x /usr/bin/time ] || need /usr/bin/time time
polardual_bin
reps=3
[ ${#sizes[@]} -gt 0 ] || sizes=(1000 10000 100000)
if [ $quick = 1 ]; then sizes=(1000); reps=1; fi
read -r -a pd_args <<<"${PD_ARGS:-}"
read -r -a cdv_args <<<"${CDV_ARGS:-}"
w="$cmp_out/cdv"
mkdir -p "$w"

echo "polardual: $pd ($("$pd" --version)) ${PD_ARGS:+with $PD_ARGS}${CDV_ARGS:+, cdv with $CDV_ARGS}"
fmt='%-8s %7s %9s %9s %8s %9s %9s  %s\n'
printf "$fmt" n edges t_hull t_cdv hull% hull_MB cdv_MB result
failed=0
declare -A T
rss() { awk -F': ' '/Maximum resident set size/ { printf "%.0f", $2 / 1024 }' "$1" 2>/dev/null || echo -; }
for n in "${sizes[@]}"; do
  f="$cmp_out/inputs/sphere3_$n.ext"
  gen "$f" sphere3 "$n"
  d="$w/$n"
  mkdir -p "$d"
  timed $reps "$d/hull.ine" /usr/bin/time -v -o "$d/hull.time" "$pd" hull "$f" --out ine "${pd_args[@]}"
  th=$t; okh=$ok; toh=$timed_out
  timed $reps "$d/cdv.json" /usr/bin/time -v -o "$d/cdv.time" "$pd" cdv "$f" --json "${pd_args[@]}" "${cdv_args[@]}"
  tc=$t; okc=$ok; toc=$timed_out
  edges=-
  if [ $okc = 1 ]; then
    if res=$(python3 "$here/cdv_check.py" "$d/cdv.json" "$n"); then
      edges=$(echo "$res" | awk '{ print $2 }')
      res="ok: ${res#edges * }"
    else
      failed=1
    fi
  elif [ $toc = 1 ]; then
    res="TIMEOUT (${TIMEOUT:-1800} s)"; tc=">$tc"
  elif grep -q "limit" "$d/cdv.json.log"; then
    res="LIMIT: $(grep -m1 -o 'error: .*' "$d/cdv.json.log" | cut -c1-110)"
  else
    res="FAIL (see $d/cdv.json.log)"; failed=1
  fi
  [ $okh = 1 ] || { [ $toh = 1 ] && th=">$th" || th="$th(x)"; }
  share=-
  [ $okh = 1 ] && [ $okc = 1 ] && share=$(awk -v a="$th" -v b="$tc" 'BEGIN { printf "%.0f", 100 * a / b }')
  T[$n]=$tc
  printf "$fmt" "$n" "$edges" "$th" "$tc" "$share" "$(rss "$d/hull.time")" "$(rss "$d/cdv.time")" "$res"
done
line=""
for ((i = 1; i < ${#sizes[@]}; i++)); do
  a=${sizes[i-1]} b=${sizes[i]}
  line+=" $a->$b: $(growth "${T[$a]}" "${T[$b]}" "$a" "$b")"
done
[ -z "$line" ] || echo "growth exponent of t_cdv:$line"
echo "(wall times in s; MB = peak resident memory from /usr/bin/time -v; hull% = t_hull/t_cdv; outputs in $w)"
exit $failed
