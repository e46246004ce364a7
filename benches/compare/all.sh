#!/usr/bin/env bash
# Every peer comparison in a row, each table also saved for BENCHMARKS.md.
#
#   benches/compare/all.sh [--quick]
#
# Runs wachspress2d.sh, hull3d.sh, hull.sh and cdv.sh (same environment: POLARDUAL, OUT,
# PD_ARGS, TIMEOUT, ...), writes each one's output to OUT/results/SCRIPT.txt (default
# target/compare/results/) with the machine (nproc, lscpu model, load average) and the
# date, and exits 1 if any of them did.
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
res="$cmp_out/results"
mkdir -p "$res"
rc=0
for s in wachspress2d hull3d hull cdv; do
  {
    echo "# bash benches/compare/$s.sh $*  ($(date -u '+%Y-%m-%d %H:%M UTC'))"
    echo "# nproc $(nproc), $(lscpu | sed -n 's/^Model name: *//p'), load average $(cut -d' ' -f1-3 /proc/loadavg)"
  } >"$res/$s.txt"
  bash "$here/$s.sh" "$@" 2>&1 | tee -a "$res/$s.txt"
  [ "${PIPESTATUS[0]}" = 0 ] || rc=1
done
echo "tables saved in $res"
exit $rc
