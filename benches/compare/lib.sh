# Shared helpers of the benches/compare/*.sh peer scripts (sourced, not run).
#   root, here          repository root, this directory
#   need CMD PKG...     apt-get install PKG... unless CMD exists (apt-get update once)
#   need_header H PKG   the same for a header file under /usr/include
#   polardual_bin       sets $pd: $POLARDUAL, else target/release/polardual (built if missing)
#   build_cpp NAME      g++ -O2 -DNDEBUG cgal/NAME.cpp -> target/compare/bin/NAME when the
#                       source (or cgal/io.h) is newer than the binary; sets $bin
#   timed N OUT CMD...  runs CMD (stdout to OUT, stderr to OUT.log) up to N times, keeps
#                       the best wall time in $t (seconds; OUT is removed before each
#                       run, not truncated inside the timed span), $ok=1 if every run
#                       exited 0;
#                       runs after the first only while the best is under $REPEAT_BELOW s
#                       (default 20), and within $TIMEOUT s each (default 1800: $ok=0,
#                       $timed_out=1); with CPU=1, $t is then the median CPU time
#                       (user + system, microseconds resolution) of CPU_RUNS runs
#                       (default 30; 3 for runs over 0.5 s) by cputime.py
#   ratio A B           A/B to two decimals
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
cmp_out=${OUT:-$root/target/compare}
mkdir -p "$cmp_out/bin" "$cmp_out/inputs"
_apt_updated=0

need() {
  local cmd=$1; shift
  command -v "$cmd" >/dev/null && return 0
  echo "installing $*" >&2
  export DEBIAN_FRONTEND=noninteractive
  [ $_apt_updated = 1 ] || { apt-get update -qq >&2; _apt_updated=1; }
  apt-get install -y -qq "$@" >&2
}

need_header() {
  local h=$1; shift
  [ -e "/usr/include/$h" ] && return 0
  echo "installing $*" >&2
  export DEBIAN_FRONTEND=noninteractive
  [ $_apt_updated = 1 ] || { apt-get update -qq >&2; _apt_updated=1; }
  apt-get install -y -qq "$@" >&2
}

polardual_bin() {
  pd=${POLARDUAL:-$root/target/release/polardual}
  if [ ! -x "$pd" ]; then
    echo "building polardual (cargo build --release)" >&2
    (cd "$root" && cargo build --release --quiet >&2)
  fi
}

build_cpp() {
  local name=$1 src="$here/cgal/$1.cpp"
  bin="$cmp_out/bin/$name"
  if [ ! -x "$bin" ] || [ "$src" -nt "$bin" ] || [ "$here/cgal/io.h" -nt "$bin" ]; then
    need g++ g++
    echo "compiling $src" >&2
    g++ -O2 -DNDEBUG -std=c++17 -o "$bin.tmp" "$src" -lgmpxx -lgmp -lmpfr
    mv "$bin.tmp" "$bin"
  fi
}

now() { date +%s.%N; }

timed() {
  local n=$1 out=$2; shift 2
  local i t0 t1 dt
  t= ok=1 timed_out=0
  for ((i = 0; i < n; i++)); do
    if [ $i -gt 0 ] && awk -v t="$t" -v r="${REPEAT_BELOW:-20}" 'BEGIN { exit !(t >= r) }'; then
      break
    fi
    # the previous run's output is removed before the clock starts: truncating it in the
    # redirection below freed its page-cache pages inside the timed span (~35 ms for the
    # 104 MB of the exact 100-gon, a quarter of polardual's run; the same for both tools)
    rm -f "$out"
    t0=$(now)
    if nice timeout "${TIMEOUT:-1800}" "$@" >"$out" 2>"$out.log"; then :; else
      local rc=$?
      ok=0
      [ $rc = 124 ] && timed_out=1
    fi
    t1=$(now)
    dt=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')
    if [ -z "$t" ] || awk -v a="$dt" -v b="$t" 'BEGIN { exit !(a < b) }'; then t=$dt; fi
    [ $ok = 1 ] || break
  done
  if [ "${CPU:-0}" = 1 ] && [ $ok = 1 ]; then
    t=$(python3 "$here/cputime.py" "${CPU_RUNS:-30}" "$out" "$@") || ok=0
  fi
}

ratio() {  # a lower bound ">t" (timeout) gives a lower bound ">r"
  local a=${1#>} pre=""
  [ "$a" = "$1" ] || pre=">"
  awk -v a="$a" -v b="$2" -v p="$pre" 'BEGIN { if (a == "-" || b == "-" || a == "" || b == "") { print "-"; exit } if (b < 0.000001) b = 0.000001; printf "%s%.2f", p, a / b }'
}

# growth exponent log(t2/t1)/log(n2/n1); t2 = ">t" (timed out) gives a lower bound ">e",
# t1 = ">t" gives "-" (nothing known)
growth() {
  local t1=$1 t2=${2#>} pre=""
  [ "$t2" = "$2" ] || pre=">"
  case $t1 in ">"*) echo "-"; return ;; esac
  awk -v t1="$t1" -v t2="$t2" -v n1="$3" -v n2="$4" -v p="$pre" 'BEGIN { if (t1 <= 0 || t2 <= 0) { print "-"; exit } printf "%s%.2f", p, log(t2 / t1) / log(n2 / n1) }'
}

# input file from gen.py, written only when missing or older than gen.py
gen() {
  local out=$1; shift
  if [ ! -s "$out" ] || [ "$here/gen.py" -nt "$out" ]; then
    python3 "$here/gen.py" "$@" "$out.tmp" >/dev/null
    mv "$out.tmp" "$out"
  fi
}
