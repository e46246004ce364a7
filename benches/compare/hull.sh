#!/usr/bin/env bash
# Exact V<->H conversion: polardual vs scdd_gmp (cddlib) vs lrs (lrslib).
#
#   benches/compare/hull.sh [--peers-only] [FILE...]    (default: tests/data/hull/*.ext *.ine)
#
# Runs each tool on each file (.ext: V->H, .ine: H->V), times it, puts every output in
# canonical form with normalize.py (facets, equalities, vertices, rays, incidences; exact),
# compares the canonical forms pairwise and prints one table. Exit 1 if any pair differs or
# a tool fails. --peers-only: compare scdd_gmp and lrs only (no polardual build or run).
# Environment: POLARDUAL (binary, default target/release/polardual, built if missing),
# OUT (work directory, default target/compare/hull: outputs, canonical forms, logs).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
peers_only=0
files=()
for a in "$@"; do
  case $a in
    --peers-only) peers_only=1 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    -*) echo "error: unknown option $a" >&2; exit 2 ;;
    *) files+=("$(cd "$(dirname "$a")" && pwd)/$(basename "$a")") ;;
  esac
done
if [ ${#files[@]} -eq 0 ]; then
  files=("$root"/tests/data/hull/*.ext "$root"/tests/data/hull/*.ine)
fi

if ! command -v scdd_gmp >/dev/null || ! command -v lrs >/dev/null; then
  echo "installing peers: libcdd-tools lrslib" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >&2
  apt-get install -y -qq libcdd-tools lrslib >&2
fi

pd=""
if [ $peers_only -eq 0 ]; then
  pd=${POLARDUAL:-$root/target/release/polardual}
  if [ ! -x "$pd" ]; then
    echo "building polardual (cargo build --release)" >&2
    (cd "$root" && cargo build --release --quiet >&2)
  fi
fi

out=${OUT:-$root/target/compare/hull}
mkdir -p "$out"
norm=(python3 "$here/normalize.py")

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b < 0.001) b = 0.001; printf "%.2f", a / b }'; }

# run TOOL_NAME LOGFILE CMD...: runs CMD, sets $t (seconds) and $ok (1 on exit 0)
run() {
  local log=$1; shift
  local t0 t1
  t0=$(now)
  if "$@" 2>"$log"; then ok=1; else ok=0; fi
  t1=$(now)
  t=$(elapsed "$t0" "$t1")
}

fmt='%-26s %-4s %4s %6s %7s %8s %8s %8s %8s %8s  %s\n'
printf "$fmt" file conv dim in out "t_cdd" "t_lrs" "t_pd" "pd/cdd" "pd/lrs" result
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
  (
    cd "$w"
    run cdd.log scdd_gmp "in.${name##*.}" >/dev/null
    [ $ok -eq 1 ] && [ -f "in.$oext" ] && mv "in.$oext" cdd.out || : >cdd.fail
    echo "$t" >cdd.time
  )
  run "$w/lrs.log" lrs "$f" >"$w/lrs.out"
  [ $ok -eq 1 ] || : >"$w/lrs.fail"
  echo "$t" >"$w/lrs.time"
  if [ -n "$pd" ]; then
    tools+=(pd)
    run "$w/pd.log" "$pd" hull "$f" --out "$oext" >"$w/pd.out"
    [ $ok -eq 1 ] || : >"$w/pd.fail"
    echo "$t" >"$w/pd.time"
  fi

  status=AGREE
  notes=()
  # polardual supports full-dimensional input only: on input the peers find to be
  # lower-dimensional, a clear "not full-dimensional" error (exit 2) is the right answer
  lowdim_ok=0
  if [ -f "$w/pd.fail" ] && grep -q "not full-dimensional" "$w/pd.log" 2>/dev/null; then
    lowdim_ok=1
    tools=(cdd lrs)
    notes+=("polardual rejects it as specified: $(grep -m1 '^error:' "$w/pd.log")")
  fi
  for tool in "${tools[@]}"; do
    if [ -f "$w/$tool.fail" ]; then
      status=DIFFER; notes+=("$tool failed (see $w/$tool.log)")
    elif ! "${norm[@]}" "$w/$tool.out" --input "$f" >"$w/$tool.canon" 2>"$w/$tool.norm.log"; then
      : >"$w/$tool.fail"; status=DIFFER; notes+=("$tool output rejected: $(head -1 "$w/$tool.norm.log")")
    fi
  done
  good=()
  for tool in "${tools[@]}"; do [ -f "$w/$tool.fail" ] || good+=("$tool"); done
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
  tc=$(cat "$w/cdd.time"); tl=$(cat "$w/lrs.time")
  tp=- r1=- r2=-
  if [ -n "$pd" ]; then
    tp=$(cat "$w/pd.time"); r1=$(ratio "$tp" "$tc"); r2=$(ratio "$tp" "$tl")
  fi
  if [ $lowdim_ok = 1 ] && [ $status = AGREE ]; then
    # only valid if the peers agree that the input is lower-dimensional
    if awk '$1 == "equalities" && $2 > 0 { found = 1 } END { exit !found }' "$w/cdd.canon"; then
      status=REJECTED-LOWDIM
    else
      status=DIFFER
    fi
  fi
  printf "$fmt" "$name" "$conv" "$dim" "$nin" "$nout" "$tc" "$tl" "$tp" "$r1" "$r2" "$status"
  for n in "${notes[@]+"${notes[@]}"}"; do echo "    $n"; done
  [ $status = AGREE ] || [ $status = REJECTED-LOWDIM ] || failed+=("$name")
done

# the same polyhedron given both ways (NAME.ext and NAME.ine) must have one canonical form
for f in "${files[@]}"; do
  case $f in *.ext) ;; *) continue ;; esac
  g=${f%.ext}.ine; a="$out/$(basename "$f")"; b="$out/$(basename "$g")"
  [ -d "$b" ] || continue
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

echo
if [ ${#failed[@]} -eq 0 ]; then
  echo "all ${#files[@]} files: AGREE (tools: cdd lrs${pd:+ polardual}); outputs in $out"
else
  echo "${#failed[@]} of ${#files[@]} files DIFFER: ${failed[*]}; outputs in $out"
  exit 1
fi
