//! Property tests of Wachspress coordinates, exact (`==` on rationals), against closed
//! forms computed here independently of `polardual::wachspress`:
//!
//! - 2D: the Meyer–Lee–Barr–Desbrun formula (MATH.md; Meyer et al. 2002)
//!   `w_i = Det[v_{i+1} − v_i, v_{i−1} − v_i] / (Det[v_{i−1} − x, v_i − x] Det[v_i − x, v_{i+1} − x])`
//!   on random convex integer polygons, vertices put in counter-clockwise order here by an
//!   exact angular sort;
//! - boxes in 2–4D: the tensor-product multilinear interpolant;
//! - simplices in 2–5D: the barycentric coordinates `λ` that generated the point;
//! - random integer polytopes in 3–5D: partition of unity, linear precision, positivity,
//!   `Σ ∇b_i = 0`, `Σ v_i ⊗ ∇b_i = I`, both routes agree (the dual-pyramid weights of
//!   `polardual::dual` equal Warren's closed form) with Stokes and the canonical function;
//!   and every check of `polardual::check`'s coordinate
//!   suite (boundary agreement, affine invariance, …) on random polytopes;
//! - the exterior extension: partition of unity, linear precision, gradient identities;
//! - the `f64` path against the exact one: the observed maximum errors are printed (run
//!   with `--nocapture`) and bounded.
//!
//! Case counts are given per property (`config(n)`); `PROPTEST_CASES` overrides them all.
//! Failures are persisted to `proptest-regressions/wachspress_props.txt`.
//!
//! Observed accuracy of the `f64` path (release build, the deterministic runs of
//! [`f64_path_accuracy`], 200 draws per dimension, integer vertices, random interior
//! points with weights 1..=50; 2026-12): max |b_f64 − b| over all coordinates
//! 2D 8.1e-16, 3D 5.3e-16, 4D 1.2e-15, 5D 9.0e-15; max relative error per coordinate
//! 2D 2.9e-15, 3D 2.8e-15, 4D 4.1e-14, 5D 6.8e-14. With `PROPTEST_CASES=1500`: max abs
//! 2D 1.8e-15, 3D 2.2e-15, 4D 6.9e-15, 5D 1.4e-14; max relative 2D 2.8e-14, 3D 2.9e-14,
//! 4D 1.5e-13, 5D 9.2e-14 (the test prints the current values with `--nocapture`).

use polardual::check;
use polardual::dual::{self, polar_dual};
use polardual::wachspress::{Location, Options};
use polardual::{Generator, Polytope, Rational, Scalar};
use proptest::collection::vec;
use proptest::prelude::*;
use proptest::test_runner::{FileFailurePersistence, RngAlgorithm, TestRng, TestRunner};
use std::cmp::Ordering;

/// The config of a property: `cases` cases unless `PROPTEST_CASES` says otherwise.
fn config(cases: u32) -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases);
    ProptestConfig {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "proptest-regressions/wachspress_props.txt",
        ))),
        ..ProptestConfig::default()
    }
}

fn q(n: i64) -> Rational {
    Rational::from_i64(n)
}

fn qv(v: &[i64]) -> Vec<Rational> {
    v.iter().map(|&x| q(x)).collect()
}

fn sum(v: &[Rational]) -> Rational {
    v.iter().fold(q(0), |s, x| s.add(x))
}

fn sub(a: &[Rational], b: &[Rational]) -> Vec<Rational> {
    a.iter().zip(b).map(|(x, y)| x.sub(y)).collect()
}

/// `Det[a, b]` of two plane vectors.
fn det2(a: &[Rational], b: &[Rational]) -> Rational {
    a[0].mul(&b[1]).sub(&a[1].mul(&b[0]))
}

/// `Σ_i c_i v_i`.
fn combine(c: &[Rational], v: &[Vec<Rational>]) -> Vec<Rational> {
    let d = v[0].len();
    (0..d)
        .map(|k| {
            c.iter()
                .zip(v)
                .fold(q(0), |s, (ci, vi)| s.add(&ci.mul(&vi[k])))
        })
        .collect()
}

/// Positive weights normalized to sum 1.
fn normalized(w: &[i64]) -> Vec<Rational> {
    let t: i64 = w.iter().sum();
    w.iter().map(|&x| Rational::from_ratio(x, t)).collect()
}

/// The hull of integer points, if full-dimensional.
fn hull(points: &[Vec<i64>]) -> Option<Polytope<Rational>> {
    let mut pts: Vec<Vec<i64>> = Vec::new();
    for p in points {
        if !pts.contains(p) {
            pts.push(p.clone());
        }
    }
    let rows: Vec<Vec<Rational>> = pts.iter().map(|p| qv(p)).collect();
    Polytope::from_vertices(&rows).ok()
}

/// Half-plane index of a non-zero plane vector for an exact angular sort: 0 for angles in
/// `[0, π)`, 1 for `[π, 2π)`.
fn half(v: &[Rational]) -> u8 {
    let zero = q(0);
    if v[1] > zero || (v[1] == zero && v[0] > zero) {
        0
    } else {
        1
    }
}

/// The indices of the vertices in counter-clockwise order around the vertex centroid,
/// by an exact angular sort (independent of the library's edge graph).
fn ccw_order(v: &[Vec<Rational>]) -> Vec<usize> {
    let n = q(v.len() as i64);
    let c: Vec<Rational> = (0..2)
        .map(|k| sum(&v.iter().map(|p| p[k].clone()).collect::<Vec<_>>()).div(&n))
        .collect();
    let rel: Vec<Vec<Rational>> = v.iter().map(|p| sub(p, &c)).collect();
    let mut idx: Vec<usize> = (0..v.len()).collect();
    idx.sort_by(|&i, &j| {
        half(&rel[i]).cmp(&half(&rel[j])).then_with(|| {
            // within a half-plane: i before j iff j is counter-clockwise of i
            match det2(&rel[i], &rel[j]).sign() {
                Ordering::Greater => Ordering::Less,
                Ordering::Less => Ordering::Greater,
                Ordering::Equal => Ordering::Equal,
            }
        })
    });
    idx
}

/// Integer points in `[-c, c]^d`, `n` of them (repeats possible).
fn int_points(
    d: usize,
    n: std::ops::RangeInclusive<usize>,
    c: i64,
) -> impl Strategy<Value = Vec<Vec<i64>>> {
    vec(vec(-c..=c, d), n)
}

/// A random point strictly inside `P`: a combination of all vertices with positive weights.
fn interior_point(p: &Polytope<Rational>, w: &[i64]) -> Vec<Rational> {
    let n = p.vertices().len();
    combine(&normalized(&w[..n]), p.vertices())
}

proptest! {
    #![proptest_config(config(512))]

    /// 2D: the library equals the Meyer–Lee–Barr–Desbrun closed form, exactly, weights
    /// and coordinates (with primitive normals `|det(n_{i−1}, n_i)|/(ℓ_{i−1} ℓ_i)` is the
    /// same number: the edge-vector factors cancel).
    #[test]
    fn meyer_lee_barr_desbrun_2d(pts in int_points(2, 3..=12, 12), w in vec(1i64..=20, 12)) {
        let p = hull(&pts);
        prop_assume!(p.is_some());
        let p = p.unwrap();
        let x = interior_point(&p, &w);
        let c = p.wachspress().coordinates(&x, &Options::default()).unwrap();
        prop_assert_eq!(c.location, Location::Interior);
        let v = p.vertices();
        let ord = ccw_order(v);
        let n = ord.len();
        let mut mlbd = vec![q(0); n];
        for pos in 0..n {
            let prev = &v[ord[(pos + n - 1) % n]];
            let cur = &v[ord[pos]];
            let next = &v[ord[(pos + 1) % n]];
            let num = det2(&sub(next, cur), &sub(prev, cur));
            let den = det2(&sub(prev, &x), &sub(cur, &x)).mul(&det2(&sub(cur, &x), &sub(next, &x)));
            prop_assert!(num > q(0) && den > q(0), "not counter-clockwise / not inside");
            mlbd[ord[pos]] = num.div(&den);
        }
        let total = sum(&mlbd);
        let b: Vec<Rational> = mlbd.iter().map(|wi| wi.div(&total)).collect();
        prop_assert_eq!(&c.coordinates, &b);
        prop_assert_eq!(&c.weights, &mlbd);
    }

    /// Boxes `Π [lo_k, hi_k]` with random rational bounds in 2–4D: the multilinear
    /// interpolant `Π_k (x_k − lo_k or hi_k − x_k)/(hi_k − lo_k)`.
    #[test]
    fn boxes_are_multilinear(
        d in 2usize..=4,
        lo in vec((-9i64..=9, 1i64..=5), 4),
        width in vec((1i64..=9, 1i64..=5), 4),
        s in vec((1i64..=9, 10i64..=11), 4),
    ) {
        let lo: Vec<Rational> = lo[..d].iter().map(|&(a, b)| Rational::from_ratio(a, b)).collect();
        let hi: Vec<Rational> = (0..d).map(|k| lo[k].add(&Rational::from_ratio(width[k].0, width[k].1))).collect();
        let corners: Vec<Vec<Rational>> = (0..1usize << d)
            .map(|m| (0..d).map(|k| if m >> k & 1 == 1 { hi[k].clone() } else { lo[k].clone() }).collect())
            .collect();
        let p = Polytope::from_vertices(&corners).unwrap();
        prop_assert_eq!(p.vertices(), &corners[..]);
        let x: Vec<Rational> = (0..d)
            .map(|k| lo[k].add(&hi[k].sub(&lo[k]).mul(&Rational::from_ratio(s[k].0, s[k].1))))
            .collect();
        let c = p.wachspress().coordinates(&x, &Options::default()).unwrap();
        for (i, v) in corners.iter().enumerate() {
            let mut e = q(1);
            for k in 0..d {
                let num = if v[k] == hi[k] { x[k].sub(&lo[k]) } else { hi[k].sub(&x[k]) };
                e = e.mul(&num.div(&hi[k].sub(&lo[k])));
            }
            prop_assert_eq!(&c.coordinates[i], &e, "corner {}", i);
        }
    }

    /// Simplices in 2–5D: the coordinates are the barycentric coordinates `λ` that made the
    /// point.
    #[test]
    fn simplices_are_barycentric(d in 2usize..=5, pts in int_points(5, 6..=6, 8), w in vec(1i64..=30, 6)) {
        let pts: Vec<Vec<i64>> = pts[..=d].iter().map(|p| p[..d].to_vec()).collect();
        let p = hull(&pts);
        prop_assume!(p.as_ref().is_some_and(|p| p.vertices().len() == d + 1));
        let p = p.unwrap();
        let lambda = normalized(&w[..=d]);
        let x = combine(&lambda, p.vertices());
        let c = p.wachspress().coordinates(&x, &Options::default()).unwrap();
        prop_assert_eq!(c.coordinates, lambda);
    }
}

/// Partition of unity, linear precision, positivity and the gradient identities at `x`.
fn assert_identities(p: &Polytope<Rational>, x: &[Rational]) -> Result<(), TestCaseError> {
    let d = p.dim();
    let c = p
        .wachspress()
        .coordinates(
            x,
            &Options {
                gradient: true,
                extend: false,
            },
        )
        .unwrap();
    prop_assert_eq!(c.location, Location::Interior);
    prop_assert_eq!(sum(&c.coordinates), q(1));
    prop_assert_eq!(combine(&c.coordinates, p.vertices()), x.to_vec());
    prop_assert!(c.coordinates.iter().all(|b| *b > q(0)));
    // route (a): the dual-pyramid weights of the actual polar dual
    let pd = polar_dual(p, x).unwrap();
    let agree = dual::routes_agree(&pd, &c);
    prop_assert!(agree.is_ok(), "{:?}", agree);
    let all = dual::check_all(&pd);
    prop_assert!(all.is_ok(), "{:?}", all);
    let g = c.gradients.unwrap();
    for l in 0..d {
        prop_assert_eq!(
            sum(&g.iter().map(|gi| gi[l].clone()).collect::<Vec<_>>()),
            q(0)
        );
        for k in 0..d {
            let s = g
                .iter()
                .zip(p.vertices())
                .fold(q(0), |s, (gi, vi)| s.add(&vi[k].mul(&gi[l])));
            prop_assert_eq!(
                s,
                if k == l { q(1) } else { q(0) },
                "(Σ v ⊗ ∇b)[{}][{}]",
                k,
                l
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(256))]

    /// Random integer polytopes in 3D (≤ 12 points).
    #[test]
    fn identities_3d(pts in int_points(3, 4..=12, 4), w in vec(1i64..=20, 12)) {
        let p = hull(&pts);
        prop_assume!(p.is_some());
        let p = p.unwrap();
        assert_identities(&p, &interior_point(&p, &w))?;
    }

    /// Random integer polytopes in 4D (≤ 10 points).
    #[test]
    fn identities_4d(pts in int_points(4, 5..=10, 3), w in vec(1i64..=20, 10)) {
        let p = hull(&pts);
        prop_assume!(p.is_some());
        let p = p.unwrap();
        assert_identities(&p, &interior_point(&p, &w))?;
    }
}

proptest! {
    #![proptest_config(config(128))]

    /// Random integer polytopes in 5D (≤ 10 points).
    #[test]
    fn identities_5d(pts in int_points(5, 6..=10, 3), w in vec(1i64..=20, 10)) {
        let p = hull(&pts);
        prop_assume!(p.is_some());
        let p = p.unwrap();
        assert_identities(&p, &interior_point(&p, &w))?;
    }
}

proptest! {
    #![proptest_config(config(64))]

    /// The whole coordinate suite of `verify` (boundary agreement with the faces as their
    /// own polytopes and the interior limit, affine invariance, δ at vertices, …) on random
    /// polytopes in 2–4D.
    #[test]
    fn verify_suite_on_random_polytopes(d in 2usize..=4, pts in int_points(4, 5..=10, 3)) {
        let pts: Vec<Vec<i64>> = pts.iter().map(|p| p[..d].to_vec()).collect();
        let p = hull(&pts);
        prop_assume!(p.is_some());
        let p = p.unwrap();
        for c in check::coordinate_checks(&p) {
            prop_assert!(c.holds, "{:?}", c);
        }
    }
}

proptest! {
    #![proptest_config(config(64))]

    /// The same suite on random unbounded pointed polyhedra in 2–4D: `conv(points) +
    /// cone(rays)` with every ray in the open half-space `y_d > 0` (so the recession cone
    /// is pointed).
    #[test]
    fn verify_suite_on_random_unbounded(
        d in 2usize..=4,
        pts in int_points(4, 1..=5, 3),
        rays in vec((vec(-3i64..=3, 3), 1i64..=3), 1..=4),
    ) {
        let mut rows: Vec<Generator<Rational>> = Vec::new();
        for p in &pts {
            let g = Generator::Point(qv(&p[..d]));
            if !rows.contains(&g) {
                rows.push(g);
            }
        }
        for (head, last) in &rays {
            let mut r = head[..d - 1].to_vec();
            r.push(*last);
            rows.push(Generator::Ray(qv(&r)));
        }
        let p = Polytope::from_generators(&rows);
        prop_assume!(p.is_ok());
        let p = p.unwrap();
        prop_assume!(!p.is_bounded());
        for c in check::coordinate_checks(&p) {
            prop_assert!(c.holds, "{:?}", c);
        }
    }
}

proptest! {
    #![proptest_config(config(128))]

    /// The exterior extension (MATH.md: the same rational function with signed `ℓ_f`) keeps
    /// the partition of unity, linear precision and the gradient identities, in 2–4D, at
    /// `x = c + s (v_0 − c) + (rational jitter)`, `s ∈ {2, 3}`, `c` an interior point (points
    /// on a facet hyperplane or at a pole are skipped: there it is undefined).
    #[test]
    fn exterior_extension_identities(
        d in 2usize..=4,
        pts in int_points(4, 5..=10, 3),
        w in vec(1i64..=20, 10),
        s in 2i64..=3,
        jitter in vec((-5i64..=5, 7i64..=13), 4),
    ) {
        let pts: Vec<Vec<i64>> = pts.iter().map(|p| p[..d].to_vec()).collect();
        let p = hull(&pts);
        prop_assume!(p.is_some());
        let p = p.unwrap();
        let c = interior_point(&p, &w);
        let x: Vec<Rational> = (0..d)
            .map(|k| {
                c[k].add(&q(s).mul(&p.vertices()[0][k].sub(&c[k])))
                    .add(&Rational::from_ratio(jitter[k].0, jitter[k].1))
            })
            .collect();
        let opts = Options { gradient: true, extend: true };
        let r = p.wachspress().coordinates(&x, &opts);
        prop_assume!(r.as_ref().is_ok_and(|c| c.location == Location::Exterior));
        let e = r.unwrap();
        prop_assert_eq!(sum(&e.coordinates), q(1));
        prop_assert_eq!(combine(&e.coordinates, p.vertices()), x.clone());
        let g = e.gradients.unwrap();
        for l in 0..d {
            prop_assert_eq!(sum(&g.iter().map(|gi| gi[l].clone()).collect::<Vec<_>>()), q(0));
            for k in 0..d {
                let t = g
                    .iter()
                    .zip(p.vertices())
                    .fold(q(0), |t, (gi, vi)| t.add(&vi[k].mul(&gi[l])));
                prop_assert_eq!(t, if k == l { q(1) } else { q(0) });
            }
        }
    }
}

/// The largest errors of the `f64` path on one polytope at one point: `max_i |b̃_i − b_i|`
/// and `max_i |b̃_i − b_i| / |b_i|` (every `b_i > 0` inside), computed exactly.
fn f64_errors(p: &Polytope<Rational>, x: &[Rational]) -> (f64, f64) {
    let w = p.wachspress();
    let exact = w.coordinates(x, &Options::default()).unwrap();
    let float = w.coordinates_f64(x, &Options::default()).unwrap();
    let mut abs: f64 = 0.0;
    let mut rel: f64 = 0.0;
    for (bf, b) in float.coordinates.iter().zip(&exact.coordinates) {
        let e = Rational::from_f64(*bf).expect("finite").sub(b).abs();
        abs = abs.max(e.to_f64());
        rel = rel.max(e.div(b).to_f64());
    }
    (abs, rel)
}

/// The `f64` path against the exact one on random polytopes in 2–5D at random interior
/// points (deterministic runs, so the printed maxima are reproducible): every error is
/// below `1e-9` (absolute and relative). The maxima go into the documentation as the
/// observed accuracy of the `f64` path (module comment above).
#[test]
fn f64_path_accuracy() {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(200u32);
    for (d, n, c) in [(2usize, 12usize, 20i64), (3, 12, 6), (4, 10, 4), (5, 10, 3)] {
        let mut runner = TestRunner::new_with_rng(
            ProptestConfig {
                cases,
                failure_persistence: None,
                ..ProptestConfig::default()
            },
            TestRng::deterministic_rng(RngAlgorithm::ChaCha),
        );
        let max = std::cell::Cell::new((0.0f64, 0.0f64));
        let count = std::cell::Cell::new(0usize);
        runner
            .run(
                &(int_points(d, d + 1..=n, c), vec(1i64..=50, n)),
                |(pts, w)| {
                    let Some(p) = hull(&pts) else { return Ok(()) };
                    let (a, r) = f64_errors(&p, &interior_point(&p, &w));
                    let (ma, mr) = max.get();
                    max.set((ma.max(a), mr.max(r)));
                    count.set(count.get() + 1);
                    prop_assert!(
                        a < 1e-9 && r < 1e-9,
                        "f64 error {} (relative {}) in {}D",
                        a,
                        r,
                        d
                    );
                    Ok(())
                },
            )
            .unwrap();
        let (a, r) = max.get();
        println!(
            "f64 path, {d}D: {} polytopes, max abs error {a:.2e}, max rel error {r:.2e}",
            count.get()
        );
    }
}
