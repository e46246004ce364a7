//! The polytopes of the per-point benches (`benches/coords.rs`, `benches/interval.rs`),
//! each with one interior point: the CGAL reference pentagon, a 20-gon and a 100-gon
//! (rational points on the unit circle), the cube, the octahedron (non-simple vertices), the
//! truncated octahedron (a small-integer 3D polytope), the 24-cell (4D) and the 5-cube.

use polardual::{Rational, Scalar};

pub fn r(p: i64, q: i64) -> Rational {
    Rational::from_ratio(p, q)
}

/// A named polytope (its vertices) with an interior point.
pub type Case = (&'static str, Vec<Vec<Rational>>, Vec<Rational>);

pub fn cases() -> Vec<Case> {
    let pentagon = vec![
        vec![r(0, 1), r(0, 1)],
        vec![r(1, 1), r(0, 1)],
        vec![r(5, 4), r(3, 4)],
        vec![r(1, 2), r(3, 2)],
        vec![r(-1, 4), r(3, 4)],
    ];
    let mut octahedron = Vec::new();
    for k in 0..3 {
        for s in [1, -1] {
            let mut v = vec![r(0, 1); 3];
            v[k] = r(s, 1);
            octahedron.push(v);
        }
    }
    let mut cell24 = Vec::new();
    for i in 0..4 {
        for j in i + 1..4 {
            for si in [1, -1] {
                for sj in [1, -1] {
                    let mut v = vec![r(0, 1); 4];
                    v[i] = r(si, 1);
                    v[j] = r(sj, 1);
                    cell24.push(v);
                }
            }
        }
    }
    let mut cube = Vec::new();
    for m in 0..8 {
        cube.push(
            (0..3)
                .map(|k| r(if m >> k & 1 == 1 { 1 } else { -1 }, 1))
                .collect(),
        );
    }
    let mut cube5 = Vec::new();
    for m in 0..32 {
        cube5.push(
            (0..5)
                .map(|k| r(if m >> k & 1 == 1 { 1 } else { -1 }, 1))
                .collect(),
        );
    }
    // the truncated octahedron: every permutation of (0, ±1, ±2)
    let mut trunc = Vec::new();
    for perm in [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ] {
        for s1 in [1, -1] {
            for s2 in [1, -1] {
                let base = [0, s1, 2 * s2];
                trunc.push(perm.iter().map(|&i| r(base[i], 1)).collect());
            }
        }
    }
    vec![
        ("pentagon", pentagon, vec![r(1, 2), r(1, 2)]),
        ("20-gon", circle(20), vec![r(1, 7), r(-1, 5)]),
        ("100-gon", circle(100), vec![r(1, 7), r(-1, 5)]),
        ("cube", cube, vec![r(1, 5), r(-1, 7), r(1, 3)]),
        ("octahedron", octahedron, vec![r(1, 5), r(-1, 7), r(1, 3)]),
        ("trunc-octahedron", trunc, vec![r(1, 5), r(-1, 7), r(1, 3)]),
        ("cell24", cell24, vec![r(1, 5), r(-1, 7), r(1, 3), r(2, 9)]),
        (
            "5-cube",
            cube5,
            vec![r(1, 5), r(-1, 7), r(1, 3), r(2, 9), r(-1, 11)],
        ),
    ]
}

/// `n` rational points on the unit circle, `((1 − t²)/(1 + t²), 2t/(1 + t²))` for
/// `t = (k − n/2)/(n/4)`, `k = 0..n` (distinct `t`, so a convex `n`-gon).
fn circle(n: i64) -> Vec<Vec<Rational>> {
    (0..n)
        .map(|k| {
            let (a, b) = (4 * k - 2 * n, n); // t = a/b
            let den = a * a + b * b;
            vec![r(b * b - a * a, den), r(2 * a * b, den)]
        })
        .collect()
}
