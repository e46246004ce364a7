#!/usr/bin/env bash
# The expensive inputs of issue 9 (and the cut polytope of K6 of the peers' examples), each run as a user would under a 2 GB address-space
# limit and a 60 s timeout: prints exit status, wall time, peak memory and the error line.
# Every line must show rc=0 or rc=2 (never 124 = timeout, 137 = killed).
# Usage: bash benches/hostile.sh   (builds the release binary; needs python3)
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q
P=$PWD/target/release/polardual
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
python3 - "$W" <<'PY'
import itertools, random, sys
w = sys.argv[1]
def ext(name, pts):
    with open(f"{w}/{name}", "w") as f:
        f.write("V-representation\nbegin\n%d %d rational\n" % (len(pts), len(pts[0]) + 1))
        for p in pts:
            f.write("1 " + " ".join(str(x) for x in p) + "\n")
        f.write("end\n")
def cross(d):
    return [[s if j == k else 0 for j in range(d)] for k in range(d) for s in (1, -1)]
for d in (12, 14, 20):
    ext(f"cross{d}.ext", cross(d))
ext("cube10.ext", [list(p) for p in itertools.product((-1, 1), repeat=10)])
ext("simplex32.ext", [[int(j == k) for j in range(32)] for k in range(32)] + [[-1] * 32])
random.seed(1)
ext("big6.ext", [[random.randrange(10**2999, 10**3000) * random.choice((1, -1)) for _ in range(6)] for _ in range(30)])
# the cut polytope of K6 (cddlib's ccp6.ext, lrslib's cut32_16.ext): the 32 cuts S ∋ 1 as
# ±1 vectors over the 15 edges; 368 facets, more than a million faces
pairs = list(itertools.combinations(range(6), 2))
ext("cut6.ext", [[1 - 2 * ((i in s) != (j in s)) for i, j in pairs]
                 for s in ({0} | {k + 1 for k in range(5) if m >> k & 1} for m in range(32))])
PY
run() {
    local start end rc
    start=$(date +%s.%N)
    set +e
    (ulimit -v 2000000; timeout 60 /usr/bin/time -f "%M" -o "$W/mem" "$P" "$@" >/dev/null 2>"$W/err")
    rc=$?
    set -e
    end=$(date +%s.%N)
    printf 'rc=%s %6.2f s %7s KB  polardual %s  %s\n' "$rc" "$(echo "$end - $start" | bc)" \
        "$(tail -1 "$W/mem" 2>/dev/null || echo ?)" "$*" "$(grep '^error' "$W/err" | head -c 160)"
}
cd "$W"
run hull big6.ext
run hull cross20.ext
run cdv cross20.ext
run dual cross12.ext
run dual cross14.ext
run dual cross12.ext --max-simplices 0
run cdv simplex32.ext
run cdv cube10.ext --no-inertia
run cdv cube10.ext
run coords cross12.ext --at 1/100,0,0,0,0,0,0,0,0,0,0,0
run hull cut6.ext
run hull cut6.ext --out json
