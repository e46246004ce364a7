#!/usr/bin/env bash
# Exact 3D convex hull: polardual vs CGAL convex_hull_3 (Epeck kernel), whole process.
#
#   benches/compare/hull3d.sh [--quick] [SIZE...]        (default sizes 1000 10000 100000)
#
# Inputs (gen.py, identical files for both tools): sphereN = the first N points of
# benches/common/sphere.rs on the unit 2-sphere (all vertices; co-circular grid points give
# some non-triangular facets), cubeN = the 8 corners of [-1,1]^3 and N random interior
# rational points (hull known: 6 facets x_i <= 1, -x_i <= 1, also checked).
# polardual: `hull FILE --out ine $PD_ARGS`; CGAL: cgal/hull3d.cpp, convex_hull_3 with
# Epeck, each triangle's plane made exact and primitive, coplanar triangles merged. The
# facet sets are compared exactly as sorted primitive integer rows (facets_diff.py).
# Result per file: AGREE, DIFFER (exit 1), FAIL (a tool failed: exit 1), LIMIT (polardual
# refused the input with exit 2 at a documented work budget, e.g. --max-dd-work; raise it
# with PD_ARGS) or TIMEOUT (TIMEOUT s, default 1800) -- LIMIT and TIMEOUT do not fail.
# Wall time of the whole process, best of 3 for runs under REPEAT_BELOW s (default 20).
# Environment: POLARDUAL, OUT, PD_ARGS, TIMEOUT, REPEAT_BELOW. --quick: 1000 points, 1 run.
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
need_header CGAL/convex_hull_3.h libcgal-dev libgmp-dev libmpfr-dev
need_header gmpxx.h libgmp-dev
polardual_bin
build_cpp hull3d
cgal=$bin
reps=3
[ ${#sizes[@]} -gt 0 ] || sizes=(1000 10000 100000)
if [ $quick = 1 ]; then sizes=(1000); reps=1; fi
read -r -a pd_args <<<"${PD_ARGS:-}"
w="$cmp_out/hull3d"
mkdir -p "$w"
# [-1,1]^3: x_i <= 1 and -x_i <= 1, cdd rows b -a (hand-derived; facets_diff sorts them)
cube_expected="$w/cube.expected.ine"
printf 'H-representation\nbegin\n6 4 integer\n1 -1 0 0\n1 1 0 0\n1 0 -1 0\n1 0 1 0\n1 0 0 -1\n1 0 0 1\nend\n' >"$cube_expected"

echo "polardual: $pd ($("$pd" --version)) ${PD_ARGS:+with $PD_ARGS}"
echo "peer: CGAL $(awk '$2 == "CGAL_VERSION" { print $3 }' /usr/include/CGAL/version.h) convex_hull_3, Epeck, g++ -O2 -DNDEBUG"
fmt='%-14s %8s %8s %9s %9s %8s  %s\n'
printf "$fmt" file points facets t_pd t_cgal pd/cgal result
failed=0
declare -A T
for kind in sphere cube; do
  for n in "${sizes[@]}"; do
    name="$kind$n"
    f="$cmp_out/inputs/${kind}3_$n.ext"
    gen "$f" "${kind}3" "$n"
    d="$w/$name"
    mkdir -p "$d"
    timed $reps "$d/cgal.ine" "$cgal" "$f"; tc=$t; okc=$ok; toc=$timed_out
    timed $reps "$d/pd.ine" "$pd" hull "$f" --out ine "${pd_args[@]}"; tp=$t; okp=$ok; top=$timed_out
    nf=-
    if [ $okp = 1 ] && [ $okc = 1 ]; then
      files=("$d/pd.ine" "$d/cgal.ine")
      [ $kind = sphere ] || files+=("$cube_expected")
      if res=$(python3 "$here/facets_diff.py" "${files[@]}"); then
        nf=${res#AGREE }; res=AGREE
        [ $kind = sphere ] || res="AGREE (and = the 6 cube facets)"
      else
        failed=1
      fi
    elif [ $top = 1 ]; then
      res="TIMEOUT (polardual, ${TIMEOUT:-1800} s)"; tp=">$tp"
    elif [ $okp = 0 ] && grep -q "limit" "$d/pd.ine.log"; then
      res="LIMIT: $(grep -m1 -o 'error: .*' "$d/pd.ine.log" | cut -c1-110)"
    else
      res="FAIL (pd ok=$okp, cgal ok=$okc; see $d/*.log)"; failed=1
    fi
    T[$name]=$tp
    printf "$fmt" "$name" "$n" "$nf" "$tp" "$tc" "$(ratio "$tp" "$tc")" "$res"
  done
done
# growth exponents of polardual's time between consecutive sizes
for kind in sphere cube; do
  line=""
  for ((i = 1; i < ${#sizes[@]}; i++)); do
    a=${sizes[i-1]} b=${sizes[i]}
    line+=" $a->$b: $(growth "${T[$kind$a]}" "${T[$kind$b]}" "$a" "$b")"
  done
  [ -z "$line" ] || echo "polardual growth exponent ($kind):$line"
done
echo "(times in s; pd/cgal < 1: polardual faster; outputs in $w)"
exit $failed
