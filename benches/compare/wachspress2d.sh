#!/usr/bin/env bash
# 2D Wachspress coordinates: polardual vs CGAL Wachspress_coordinates_2, whole process.
#
#   benches/compare/wachspress2d.sh [--quick]
#
# Polygons: CGAL's pentagon, lattice 20- and 100-gons (gen.py polygon); points: interior
# points p/64 (gen.py points2d), identical files for both tools. Two comparisons per polygon:
#   exact: `polardual coords P --points PTS` vs CGAL with Epeck (exact values printed via
#          CGAL::exact), every coordinate compared as a rational (coords_diff.py);
#   f64:   `polardual coords P --points PTS --f64` vs CGAL with Epick; both outputs judged
#          by `polardual check P --points PTS --values OUT` (max abs error vs exact).
# Wall time of the whole process (start, parse, precompute, evaluate, print), best of 3
# for runs under REPEAT_BELOW s. Exit 1 if the exact answers differ or a tool fails.
# Environment: POLARDUAL (default target/release/polardual, built if missing), OUT
# (default target/compare), POINTS (default 100000), POINTS_EXACT_100 (exact points of
# the 100-gon, default 2000: its exact coordinates take ~520 characters each, 52 MB of
# output per 1 000 points), POLICY (CGAL policy: fast = FAST_WITH_EDGE_CASES, the default;
# precise = PRECISE_WITH_EDGE_CASES), PD_ARGS (extra flags for both coords commands, e.g.
# "--threads 1" once coords is parallel, for a one-thread comparison), TIMEOUT, REPEAT_BELOW,
# MODES (default "exact f64"; "exact" skips the f64 rows and their slow exact judging),
# SIZES (default "5 20 100"), CPU=1 (CPU time instead of wall time, lib.sh).
# --quick: pentagon and 20-gon, 2 000 points, one run each.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
quick=0
for a in "$@"; do
  case $a in
    --quick) quick=1 ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0"; exit 0 ;;
    *) echo "error: unknown argument $a" >&2; exit 2 ;;
  esac
done
need_header CGAL/Barycentric_coordinates_2/Wachspress_coordinates_2.h libcgal-dev libgmp-dev libmpfr-dev
need_header gmpxx.h libgmp-dev
polardual_bin
build_cpp wachspress2d
cgal=$bin
policy=${POLICY:-fast}
npts=${POINTS:-100000}
read -r -a pd_args <<<"${PD_ARGS:-}"
read -r -a sizes <<<"${SIZES:-5 20 100}"
reps=3
if [ $quick = 1 ]; then npts=2000; sizes=(5 20); reps=1; fi
w="$cmp_out/wachspress2d"
mkdir -p "$w"

echo "polardual: $pd ($("$pd" --version)) ${PD_ARGS:+with $PD_ARGS}"
echo "peer: CGAL $(awk '$2 == "CGAL_VERSION" { print $3 }' /usr/include/CGAL/version.h) Wachspress_coordinates_2, policy $policy, g++ -O2 -DNDEBUG"
fmt='%-5s %-6s %8s %9s %9s %8s  %s\n'
printf "$fmt" n mode points t_pd t_cgal pd/cgal result
failed=0
for n in "${sizes[@]}"; do
  P="$cmp_out/inputs/polygon$n.ext"
  gen "$P" polygon "$n"
  for mode in ${MODES:-exact f64}; do
    m=$npts
    if [ $mode = exact ] && [ "$n" = 100 ]; then m=${POINTS_EXACT_100:-2000}; fi
    [ "$m" -le "$npts" ] || m=$npts
    X="$cmp_out/inputs/points2d_${n}_$m.txt"
    gen "$X" points2d "$P" "$m"
    d="$w/${n}_${mode}_$m"
    mkdir -p "$d"
    if [ $mode = exact ]; then
      timed $reps "$d/pd.out" "$pd" coords "$P" --points "$X" "${pd_args[@]}"; tp=$t; okp=$ok
      timed $reps "$d/cgal.out" "$cgal" epeck "$P" "$X" "$policy"; tc=$t; okc=$ok
      if [ $okp = 1 ] && [ $okc = 1 ]; then
        if res=$(python3 "$here/coords_diff.py" "$d/pd.out" "$d/cgal.out"); then :; else failed=1; fi
      else
        res="FAILED (pd ok=$okp, cgal ok=$okc; logs in $d)"; failed=1
      fi
    else
      timed $reps "$d/pd.out" "$pd" coords "$P" --points "$X" --f64 "${pd_args[@]}"; tp=$t; okp=$ok
      timed $reps "$d/cgal.out" "$cgal" epick "$P" "$X" "$policy"; tc=$t; okc=$ok
      res=""
      for tool in pd cgal; do
        f="$d/$tool.out"
        if [ $tool = pd ]; then [ $okp = 1 ] || { res+="pd FAILED "; failed=1; continue; }
        else [ $okc = 1 ] || { res+="cgal FAILED "; failed=1; continue; }; fi
        # exit 1 only means "beyond the default tolerance": report the error, do not fail
        nice "$pd" check "$P" --points "$X" --values "$f" --json >"$d/$tool.check.json" 2>"$d/$tool.check.log" || true
        e=$(python3 -c 'import json,sys; print("%.2e" % json.load(open(sys.argv[1]))["max_abs_error"])' "$d/$tool.check.json" 2>/dev/null || echo "?")
        [ "$e" != "?" ] || { failed=1; }
        res+="max_err_$tool=$e "
      done
    fi
    printf "$fmt" "$n" "$mode" "$m" "$tp" "$tc" "$(ratio "$tp" "$tc")" "$res"
  done
done
echo "(times in s; pd/cgal < 1: polardual faster; outputs in $w)"
exit $failed
