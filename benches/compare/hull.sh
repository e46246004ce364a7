#!/usr/bin/env bash
# Exact V<->H conversion: polardual vs scdd_gmp (cddlib), lrs (lrslib) and normaliz.
#
#   benches/compare/hull.sh [--quick] [--peers-only] [FILE...]
#
# Default files: tests/data/hull/*.ext *.ine, then the 3-8D bench set that gen.py hullnd
# writes to target/compare/inputs/hullnd (cubes, cross-polytopes, cyclic polytopes C(n,d),
# rational sphere points); --quick: tests/data/hull without its two slowest files and the
# small `hullnd --quick` set, one run each (< 1 minute).
# Runs each tool on each file (.ext: V->H, .ine: H->V; normaliz only V->H of points: the
# support hyperplanes of the cone over them, via normaliz_io.py, single-threaded -x=1 like
# the others), times it (whole process, best of REPS for runs under REPEAT_BELOW s), puts
# every output in canonical form with normalize.py (facets, equalities, vertices, rays,
# incidences; exact), compares the canonical forms pairwise and prints one table with
# polardual's time over the fastest peer's. Exit 1 if any pair differs or a tool fails.
# --peers-only: the peers only (no polardual build or run).
# Environment: POLARDUAL (default target/release/polardual, built if missing), OUT
# (default target/compare; this script uses OUT/hull), PD_ARGS (extra polardual flags),
# REPS (default 3), TIMEOUT (s per run, default 1800), REPEAT_BELOW (default 20), CPU=1
# (times are then median CPU seconds, user + system, of CPU_RUNS runs, default 30: the
# measure for files that take a few milliseconds, where wall times are start-up noise).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
peers_only=0
quick=0
files=()
for a in "$@"; do
  case $a in
    --peers-only) peers_only=1 ;;
    --quick) quick=1 ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0"; exit 0 ;;
    -*) echo "error: unknown option $a" >&2; exit 2 ;;
    *) files+=("$(cd "$(dirname "$a")" && pwd)/$(basename "$a")") ;;
  esac
done
need scdd_gmp libcdd-tools
need lrs lrslib
need normaliz normaliz
reps=${REPS:-3}
[ $quick = 0 ] || reps=1
if [ ${#files[@]} -eq 0 ]; then
  files=("$root"/tests/data/hull/*.ext "$root"/tests/data/hull/*.ine)
  if [ $quick = 1 ]; then  # the two slowest (cdd: seconds) are in the full run only
    files=("${files[@]/*cyclic_30_6.ext}"); files=("${files[@]/*sphere4_100.ext}")
    mapfile -t files < <(printf '%s\n' "${files[@]}" | grep .)
  fi
  nd="$cmp_out/inputs/hullnd"
  stamp="$nd/.stamp$quick"
  if [ ! -f "$stamp" ] || [ "$here/gen.py" -nt "$stamp" ]; then
    rm -rf "$nd"; mkdir -p "$nd"
    if [ $quick = 1 ]; then python3 "$here/gen.py" hullnd "$nd" --quick >/dev/null
    else python3 "$here/gen.py" hullnd "$nd" >/dev/null; fi
    : >"$stamp"
  fi
  mapfile -t gen_files < <(ls "$nd"/*.ext)
  files+=("${gen_files[@]}")
fi
read -r -a pd_args <<<"${PD_ARGS:-}"

pd=""
[ $peers_only = 1 ] || polardual_bin
out="$cmp_out/hull"
mkdir -p "$out"
norm=(python3 "$here/normalize.py")

[ -z "$pd" ] || echo "polardual: $pd ($("$pd" --version)) ${PD_ARGS:+with $PD_ARGS}"
echo "peers: scdd_gmp (cddlib $(dpkg-query -W -f='${Version}' libcdd-tools 2>/dev/null)), lrs (lrslib $(dpkg-query -W -f='${Version}' lrslib 2>/dev/null)), normaliz $(dpkg-query -W -f='${Version}' normaliz 2>/dev/null) -x=1"
fmt='%-24s %-4s %3s %5s %6s %8s %8s %8s %8s %7s %-4s  %s\n'
printf "$fmt" file conv dim in out t_cdd t_lrs t_nmz t_pd pd/best best result
failed=()
for f in "${files[@]}"; do
  name=$(basename "$f")
  case $name in
    *.ext) conv="V>H"; oext=ine ;;
    *.ine) conv="H>V"; oext=ext ;;
    *) continue ;;
  esac
  w="$out/$name"
  rm -rf "$w"; mkdir -p "$w"
  # scdd_gmp writes BASE.ine/.ext (+ .iad .ead .icd .ecd) next to its input: use a copy
  cp "$f" "$w/in.${name##*.}"
  tools=(cdd lrs)
  declare -A tt=()
  timed $reps "$w/cdd.stdout" env -C "$w" scdd_gmp "in.${name##*.}"
  if [ $ok = 1 ] && [ -f "$w/in.$oext" ]; then mv "$w/in.$oext" "$w/cdd.out"; else : >"$w/cdd.fail"; fi
  tt[cdd]=$t
  timed $reps "$w/lrs.out" lrs "$f"
  [ $ok = 1 ] || : >"$w/lrs.fail"
  tt[lrs]=$t
  # normaliz: bounded V input only (points, no rays or linearity)
  tt[nmz]=-
  if [ $conv = "V>H" ] && python3 "$here/normaliz_io.py" to-in "$f" "$w/nmz.in" 2>/dev/null; then
    tools+=(nmz)
    timed $reps "$w/nmz.stdout" normaliz -s -x=1 --cst "$w/nmz"
    if [ $ok = 1 ] && python3 "$here/normaliz_io.py" from-cst "$w/nmz.cst" "$w/nmz.out" 2>"$w/nmz.conv.log"; then :; else : >"$w/nmz.fail"; fi
    tt[nmz]=$t
  fi
  tt[pd]=-
  if [ -n "$pd" ]; then
    tools+=(pd)
    timed $reps "$w/pd.out" "$pd" hull "$f" --out "$oext" "${pd_args[@]}"
    [ $ok = 1 ] || : >"$w/pd.fail"
    tt[pd]=$t
  fi

  status=AGREE
  notes=()
  # polardual supports full-dimensional input only: on input the peers find to be
  # lower-dimensional, a clear "not full-dimensional" error (exit 2) is the right answer
  lowdim_ok=0
  if [ -f "$w/pd.fail" ] && grep -q "not full-dimensional" "$w/pd.out.log" 2>/dev/null; then
    lowdim_ok=1
    tools=("${tools[@]/pd}")
    notes+=("polardual rejects it as specified: $(grep -m1 '^error:' "$w/pd.out.log")")
  fi
  for tool in ${tools[@]}; do
    if [ -f "$w/$tool.fail" ]; then
      status=DIFFER; notes+=("$tool failed (see $w/$tool.*log)")
    elif ! "${norm[@]}" "$w/$tool.out" --input "$f" >"$w/$tool.canon" 2>"$w/$tool.norm.log"; then
      : >"$w/$tool.fail"; status=DIFFER; notes+=("$tool output rejected: $(head -1 "$w/$tool.norm.log")")
    fi
  done
  good=()
  for tool in ${tools[@]}; do [ -f "$w/$tool.fail" ] || good+=("$tool"); done
  for ((i = 0; i < ${#good[@]}; i++)); do
    for ((j = i + 1; j < ${#good[@]}; j++)); do
      a=${good[i]}; b=${good[j]}
      if ! diff "$w/$a.canon" "$w/$b.canon" >"$w/$a-$b.diff"; then
        status=DIFFER; notes+=("$a != $b ($w/$a-$b.diff)")
      fi
    done
  done

  ref=${good[0]:-}
  dim=- nout=-
  if [ -n "$ref" ]; then
    dim=$(awk '$1 == "dimension" { print $2 }' "$w/$ref.canon")
    if [ $conv = "V>H" ]; then
      nout=$(awk '$1 == "facets" || $1 == "equalities" { n += $2 } END { print n }' "$w/$ref.canon")
    else
      nout=$(awk '$1 == "points" || $1 == "rays" || $1 == "lines" { n += $2 } END { print n }' "$w/$ref.canon")
    fi
  fi
  nin=$(awk 'tolower($1) == "begin" { getline; print $1; exit }' "$f")
  best=- tb=-
  for tool in cdd lrs nmz; do
    [ "${tt[$tool]}" != - ] && [ ! -f "$w/$tool.fail" ] || continue
    if [ "$tb" = - ] || awk -v a="${tt[$tool]}" -v b="$tb" 'BEGIN { exit !(a < b) }'; then
      tb=${tt[$tool]}; best=$tool
    fi
  done
  r=-
  [ -z "$pd" ] || [ -f "$w/pd.fail" ] || r=$(ratio "${tt[pd]}" "$tb")
  if [ $lowdim_ok = 1 ] && [ $status = AGREE ]; then
    # only valid if the peers agree that the input is lower-dimensional
    if awk '$1 == "equalities" && $2 > 0 { found = 1 } END { exit !found }' "$w/cdd.canon"; then
      status=REJECTED-LOWDIM
    else
      status=DIFFER
    fi
  fi
  printf "$fmt" "$name" "$conv" "$dim" "$nin" "$nout" "${tt[cdd]}" "${tt[lrs]}" "${tt[nmz]}" "${tt[pd]}" "$r" "$best" "$status"
  for n in "${notes[@]+"${notes[@]}"}"; do echo "    $n"; done
  [ $status = AGREE ] || [ $status = REJECTED-LOWDIM ] || failed+=("$name")
  unset tt
done

# the same polyhedron given both ways (NAME.ext and NAME.ine) must have one canonical form
for f in "${files[@]}"; do
  case $f in *.ext) ;; *) continue ;; esac
  g=${f%.ext}.ine; a="$out/$(basename "$f")"; b="$out/$(basename "$g")"
  [ -f "$g" ] && [ -d "$b" ] || continue
  for tool in cdd lrs pd; do
    if [ -f "$a/$tool.canon" ] && [ -f "$b/$tool.canon" ] && [ ! -f "$a/$tool.fail" ] && [ ! -f "$b/$tool.fail" ]; then
      if diff "$a/$tool.canon" "$b/$tool.canon" >"$a/$tool-ext-ine.diff"; then
        echo "$(basename "${f%.ext}"): V>H and H>V canonical forms identical ($tool)"
      else
        echo "$(basename "${f%.ext}"): V>H and H>V canonical forms DIFFER ($tool): $a/$tool-ext-ine.diff"
        failed+=("$(basename "${f%.ext}") (ext vs ine)")
      fi
      break
    fi
  done
done

if [ "${CPU:-0}" = 1 ]; then
  echo "(times: median CPU s, user + system, of ${CPU_RUNS:-30} runs (3 above 0.5 s); pd/best: polardual over the fastest peer, < 1: polardual faster)"
else
  echo "(times in s, best of $reps; pd/best: polardual over the fastest peer, < 1: polardual faster)"
fi
if [ ${#failed[@]} -eq 0 ]; then
  echo "all ${#files[@]} files: AGREE (tools: cdd lrs normaliz${pd:+ polardual}); outputs in $out"
else
  echo "${#failed[@]} of ${#files[@]} files DIFFER: ${failed[*]}; outputs in $out"
  exit 1
fi
