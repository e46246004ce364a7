#!/usr/bin/env bash
# Runs the polardual CLI on the built-in corpus (written by `polardual verify --emit`) and
# re-checks every output with the independent checker in proofs/checker:
#   coords --points --json   -> partition of unity, linear precision, signs
#   cone --vector --json     -> sum of mu_j r_j = omega v
#   cdv --certificate        -> P M P^T = L D L^T, block signs, M V = 0, inertia (1, d, n-d-1)
#   cdv --inertia schur --certificate
#                            -> M V = 0, M-matrix interior, bounded Schur complement, inertia
#   golden --points          -> per point: partition of unity, linear precision, signs,
#                               location against the facets (and tests/data/golden/*.json)
# Usage: bash proofs/check-corpus.sh [WORKDIR]   (exit 0 only if every file checks out)
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-$(mktemp -d)}
mkdir -p "$work/in" "$work/out"
cargo build --release --quiet
pd=target/release/polardual
"$pd" verify --emit "$work/in" >/dev/null
n=0
for f in "$work"/in/*.ext "$work"/in/*.ine; do
    base=$(basename "$f")
    case "$base" in *.cone.ext|*.cdv.ext) continue ;; esac
    name=${base%.*}
    "$pd" coords "$f" --points "$work/in/$name.points" --json >"$work/out/$name.coords.json"
    "$pd" golden "$f" --points "$work/in/$name.points" -o "$work/out/$name.golden.json"
    "$pd" cone "$work/in/$name.cone.ext" --vector "$(cat "$work/in/$name.cone.vector")" --json \
        >"$work/out/$name.cone.json"
    if [ -f "$work/in/$name.cdv.ext" ]; then
        "$pd" cdv "$work/in/$name.cdv.ext" --inertia ldl --certificate "$work/out/$name.cert.json" >/dev/null
        "$pd" cdv "$work/in/$name.cdv.ext" --inertia schur \
            --certificate "$work/out/$name.schur.json" >/dev/null
    fi
    n=$((n + 1))
done
echo "ran the CLI on $n corpus cases; checking $(ls "$work"/out | wc -l) outputs"
cargo run --release --quiet --manifest-path proofs/checker/Cargo.toml -- "$work"/out/*.json \
    tests/data/golden/*.json
