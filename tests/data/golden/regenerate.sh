#!/usr/bin/env bash
# Rewrites the goldens of tests/data/golden/ with the release CLI, from the inputs in
# inputs/ (run from anywhere; paths in the files are relative to the repository root).
# tests/golden.rs re-derives every golden on each `cargo test` and checks the values
# recorded here against hand formulas, so a regenerated file that changes a number fails.
set -euo pipefail
cd "$(dirname "$0")/../../.."
cargo build --release --quiet
pd=target/release/polardual
dir=tests/data/golden
gen() { # NAME EXT FLAGS... -- NOTES...
    local name=$1 ext=$2; shift 2
    local flags=()
    while [ "$1" != "--" ]; do flags+=("$1"); shift; done
    shift
    local notes=()
    for n in "$@"; do notes+=(--note "$n"); done
    "$pd" golden "$dir/inputs/$name.$ext" --points "$dir/inputs/$name.pts" \
        -o "$dir/$name.json" "${flags[@]}" "${notes[@]}"
}
gen pentagon ext --gradient -- \
    "input: the pentagon (0,0),(1,0),(5/4,3/4),(1/2,3/2),(-1/4,3/4) of CGAL's Barycentric_coordinates_2 documentation and tests (MATH.md, public reference values)" \
    "independent: at (1/2,1/2) the coordinates are 1/4, 1/4, 1/6, 1/6, 1/6 (CGAL's published values); at the vertices delta_ij; on the edge (0,0)-(1,0) linear interpolation (hand)" \
    "identities checked by tests/golden.rs: partition of unity, linear precision, sum of gradients 0, sum v_i (x) grad b_i = I"
gen triangle ext --gradient --extend -- \
    "input: a triangle written for this file" \
    "independent: Wachspress coordinates of a simplex are barycentric coordinates, inside and (signed) outside; tests/golden.rs solves for them by Cramer's rule; their gradients are constant"
gen square ext --gradient --extend -- \
    "input: the unit square with a redundant input row (1/2,0), written for this file" \
    "independent: on a box the coordinates are bilinear, b_v(x) = prod_k (v_k x_k + (1-v_k)(1-x_k)), also outside; the redundant row has coordinate 0; gradients by differentiating the product (hand, in tests/golden.rs)"
gen strip ext --gradient -- \
    "input: the half-strip 0 <= x <= 1, y >= 0 (vertices (0,0), (1,0), ray (0,1)), written for this file" \
    "independent (hand): the weights are 1/(x y) and 1/((1-x) y), so b = (1-x, x), and linear precision forces the ray coefficient y"
gen cube ext --gradient --extend -- \
    "input: the box [-1,1]^3 of MATH.md, public reference values" \
    "independent: trilinear coordinates b_v(x) = prod_k (1 + v_k x_k)/8 (MATH.md), also outside; gradients by differentiating the product (hand, in tests/golden.rs)"
gen tetrahedron ext --gradient --extend -- \
    "input: a tetrahedron written for this file" \
    "independent: barycentric coordinates (Cramer's rule in tests/golden.rs), inside and outside"
gen orthant ext -- \
    "input: the orthant x, y, z >= 0 with its rays written as (2,0,0), (0,1,0), (0,0,3), written for this file" \
    "independent (hand): one vertex, so b = 1; the ray coefficients of the rays as written are x/2, y, z/3"
gen box4 ine --gradient -- \
    "input: the box [0,1]^4 as an H-representation (vertices in the polytope's order), written for this file" \
    "independent: multilinear coordinates b_v(x) = prod_k (v_k x_k + (1-v_k)(1-x_k)) (hand, in tests/golden.rs)"
gen simplex4 ext -- \
    "input: a 4-simplex written for this file; the points are given barycentric combinations" \
    "independent: barycentric coordinates (Cramer's rule in tests/golden.rs)"
gen simplex5 ext -- \
    "input: a 5-simplex written for this file" \
    "independent: barycentric coordinates (Cramer's rule in tests/golden.rs)"
gen box5 ext -- \
    "input: the box [-1,1]^5 (32 vertices), written for this file" \
    "independent: multilinear coordinates b_v(x) = prod_k (1 + v_k x_k)/32 (hand, in tests/golden.rs)"
echo "wrote $(ls $dir/*.json | wc -l) goldens"
