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
//! points with weights 1..=50; 2026-12, after issue 9, exact slacks rounded once): max
//! |b_f64 − b| over all coordinates 2D 1.0e-16, 3D 1.1e-16, 4D 1.2e-16, 5D 1.1e-16; max
//! relative error per coordinate 2D 4.3e-16, 3D 5.0e-16, 4D 4.9e-16, 5D 6.6e-16 (before:
//! slacks in f64, relative errors up to 6.8e-14 in 5D). [`f64_path_at_all_scales`]: scales
//! `10^-300` to `10^300`, 96 draws × 3 points: every relative error of a weight or
//! coordinate below its proven bound (at most 0.93 of it; edge points, whose bound is
//! `u`, come closest), gradients norm-wise at most 1.1e-15 (1.0e-14 with
//! `PROPTEST_CASES=3000`).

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
    let agree = check::routes_agree(&pd, &c);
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

// ---------------------------------------------------------------------------------------
// The f64 path at every scale (issue 9).

#[cfg(not(feature = "proptest"))]
#[allow(dead_code)]
#[path = "../src/strategies.rs"]
mod strategies;
use polardual::linalg;
#[cfg(feature = "proptest")]
use polardual::strategies;

use polardual::wachspress::{CoordError, Coordinates};

/// `base^k` as an exact rational (`k` of either sign).
fn power(base: i64, k: i32) -> Rational {
    let b = if k >= 0 {
        q(base)
    } else {
        Rational::from_ratio(1, base)
    };
    (0..k.unsigned_abs()).fold(q(1), |acc, _| acc.mul(&b))
}

/// `|f − e|` exactly, as the nearest double.
fn abs_err(f: f64, e: &Rational) -> Rational {
    Rational::from_f64(f).expect("finite").sub(e).abs()
}

/// The relative error bound of the f64 path at a point whose smallest face is
/// `c.face` (MATH: the face is evaluated as a polytope of its own, so its own bound applies):
/// the face rebuilt here in a coordinate chart of its affine hull.
fn face_bound(p: &Polytope<Rational>, c: &Coordinates<Rational>) -> f64 {
    if c.face.len() == p.vertices().len() {
        return p.wachspress().f64_relative_error_bound();
    }
    if c.face.len() == 1 {
        return 0.0; // a vertex: δ_ij, exact
    }
    if c.face.len() == 2 {
        // an edge: `t` and `1 − t` computed exactly, each rounded once
        return f64::EPSILON / 2.0;
    }
    let vs: Vec<&Vec<Rational>> = c.face.iter().map(|&i| &p.vertices()[i]).collect();
    let dirs: Vec<Vec<Rational>> = vs[1..].iter().map(|v| sub(v, vs[0])).collect();
    let cols = linalg::independent_columns(&dirs);
    let rows: Vec<Vec<Rational>> = vs
        .iter()
        .map(|v| cols.iter().map(|&j| v[j].clone()).collect())
        .collect();
    Polytope::from_vertices(&rows)
        .expect("a face is a polytope in its own affine hull")
        .wachspress()
        .f64_relative_error_bound()
}

/// The largest relative errors of one `f64` result against the exact one: over weights and
/// coordinates (`|w̃ − w| / |w|`, and `w̃ = 0` required where `w = 0`), and of the gradients
/// norm-wise (`max_{i,k} |g̃_ik − g_ik| / max_{i,k} |g_ik|`).
fn relative_errors(
    e: &Coordinates<Rational>,
    f: &Coordinates<f64>,
) -> Result<(f64, f64), TestCaseError> {
    prop_assert_eq!(e.location, f.location);
    prop_assert_eq!(&e.face, &f.face);
    let mut rel: f64 = 0.0;
    for (fv, ev) in [(&f.weights, &e.weights), (&f.coordinates, &e.coordinates)] {
        for (x, y) in fv.iter().zip(ev) {
            if y.is_zero() {
                prop_assert_eq!(*x, 0.0);
            } else {
                rel = rel.max(abs_err(*x, y).div(&y.abs()).to_f64());
            }
        }
    }
    let mut grad: f64 = 0.0;
    prop_assert_eq!(e.gradients.is_some(), f.gradients.is_some());
    if let (Some(ge), Some(gf)) = (&e.gradients, &f.gradients) {
        let top = ge
            .iter()
            .flatten()
            .map(Scalar::abs)
            .fold(q(0), |m, a| if a > m { a } else { m });
        let worst = ge
            .iter()
            .flatten()
            .zip(gf.iter().flatten())
            .map(|(y, x)| abs_err(*x, y))
            .fold(q(0), |m, a| if a > m { a } else { m });
        grad = worst.div(&top).to_f64();
    }
    Ok((rel, grad))
}

/// `true` if every non-zero exact weight and coordinate is a double between `2^-1000` and
/// `2^1000` and the largest gradient component between `2^-960` and `2^1000`: far enough from
/// the range limits that the f64 path must not refuse.
fn comfortably_in_range(e: &Coordinates<Rational>) -> bool {
    let ok = |x: &Rational, lo: i32| {
        x.is_zero() || {
            let a = x.abs().to_f64();
            a >= 2f64.powi(lo) && a <= 2f64.powi(1000)
        }
    };
    e.weights.iter().chain(&e.coordinates).all(|x| ok(x, -1000))
        && e.gradients.as_ref().is_none_or(|g| {
            let top = g
                .iter()
                .flatten()
                .map(Scalar::abs)
                .fold(q(0), |m, a| if a > m { a } else { m });
            ok(&top, -960)
        })
}

/// The gradient tolerance of [`f64_path_at_all_scales`], norm-wise (largest absolute error
/// of a component over the largest component). There is no a priori bound (signed sums,
/// see `Wachspress::coordinates_f64`); see that test for the observed maximum.
const GRADIENT_TOLERANCE: f64 = 1e-12;

/// One case of [`f64_path_at_all_scales`]: returns (largest relative error over its bound,
/// largest norm-wise gradient error, results, refusals).
fn f64_at_scale(
    pts: &[Vec<Rational>],
    s: &Rational,
    w: &[i64],
) -> Result<(f64, f64, u32, u32), TestCaseError> {
    let unscaled = Polytope::from_vertices(pts).expect("valid");
    let scaled: Vec<Vec<Rational>> = pts
        .iter()
        .map(|v| v.iter().map(|x| x.mul(s)).collect())
        .collect();
    let p = Polytope::from_vertices(&scaled).expect("valid");
    let n = p.vertices().len();
    // interior: all vertices; a facet: the vertices of facet 0; an edge: edge 0
    let facet: Vec<usize> = (0..n)
        .filter(|&i| p.vertex_facets()[i].contains(&0))
        .collect();
    let (e0, e1) = p.edges()[0];
    let wp = p.wachspress();
    let wu = unscaled.wachspress();
    let mut out = (0.0f64, 0.0f64, 0u32, 0u32);
    for (set, gradient) in [
        ((0..n).collect::<Vec<_>>(), true),
        (facet, false),
        (vec![e0, e1], false),
    ] {
        let lam = normalized(&set.iter().map(|&i| w[i]).collect::<Vec<_>>());
        let verts: Vec<Vec<Rational>> = set.iter().map(|&i| p.vertices()[i].clone()).collect();
        let x = combine(&lam, &verts);
        let opts = Options {
            gradient,
            extend: false,
        };
        let exact = wp.coordinates(&x, &opts).unwrap();
        // scale invariance of the exact path (MATH.md: invariance under affine maps)
        let xu: Vec<Rational> = x.iter().map(|c| c.div(s)).collect();
        prop_assert_eq!(
            &wu.coordinates(&xu, &opts).unwrap().coordinates,
            &exact.coordinates
        );
        match wp.coordinates_f64(&x, &opts) {
            Ok(f) => {
                let (rel, grad) = relative_errors(&exact, &f)?;
                let bound = face_bound(&p, &exact);
                prop_assert!(
                    rel <= bound,
                    "relative error {} > bound {} at scale {}",
                    rel,
                    bound,
                    s.to_f64()
                );
                prop_assert!(
                    grad <= GRADIENT_TOLERANCE,
                    "gradient error {} at scale {}",
                    grad,
                    s.to_f64()
                );
                if bound > 0.0 {
                    out.0 = out.0.max(rel / bound);
                }
                out.1 = out.1.max(grad);
                out.2 += 1;
            }
            Err(CoordError::NotRepresentableInF64(_)) => {
                prop_assert!(
                    !comfortably_in_range(&exact),
                    "refused at scale {} although in range",
                    s.to_f64()
                );
                out.3 += 1;
            }
            Err(e) => prop_assert!(false, "untyped refusal {:?}", e),
        }
    }
    Ok(out)
}

/// The f64 path on random polytopes in 2–4D (`strategies::polytope_with_interior_point`)
/// scaled by `10^k` (`|k| ≤ 300`) or `2^k` (`|k| ≤ 1000`), exact rational factors applied
/// to the vertices and the point, at an interior point (a random positive combination of
/// the vertices, with gradients), a point inside a facet and a point inside an edge (random
/// positive combinations of their vertices). Every `Ok` result agrees with the exact one:
/// weights and coordinates to the relative bound `Wachspress::f64_relative_error_bound` of
/// the smallest face (a proven bound, see `coordinates_f64`), gradients norm-wise to
/// [`GRADIENT_TOLERANCE`]; every refusal is `CoordError::NotRepresentableInF64`, and only
/// where an exact value is near or beyond the range of `f64` ([`comfortably_in_range`]
/// fails). The exact coordinates are also checked to be scale-invariant (`==` against the
/// unscaled polytope). Deterministic, so the printed maxima (`--nocapture`) are
/// reproducible.
#[test]
fn f64_path_at_all_scales() {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(96u32);
    let mut runner = TestRunner::new_with_rng(
        ProptestConfig {
            cases,
            failure_persistence: None,
            ..ProptestConfig::default()
        },
        TestRng::deterministic_rng(RngAlgorithm::ChaCha),
    );
    let total = std::cell::Cell::new((0.0f64, 0.0f64, 0u32, 0u32));
    let strategy = (2usize..=4).prop_flat_map(|d| {
        (
            strategies::polytope_with_interior_point(d),
            prop::bool::ANY,
            -1000i32..=1000,
            vec(1i64..=50, 14),
        )
    });
    runner
        .run(&strategy, |((pts, _), ten, k, w)| {
            let s = if ten {
                power(10, k * 3 / 10)
            } else {
                power(2, k)
            };
            let r = f64_at_scale(&pts, &s, &w)?;
            let t = total.get();
            total.set((t.0.max(r.0), t.1.max(r.1), t.2 + r.2, t.3 + r.3));
            Ok(())
        })
        .unwrap();
    let t = total.get();
    println!(
        "f64 at all scales: {} points, {} refused; max relative error / its bound {:.3}; max gradient error (norm-wise) {:.2e}",
        t.2 + t.3,
        t.3,
        t.0,
        t.1
    );
    // the test must exercise both outcomes
    assert!(t.2 > 0 && t.3 > 0, "{t:?}");
}

// ---------------------------------------------------------------------------------------
// Normalized ray coefficients on unbounded polyhedra (issue 9).

/// `Σ b_i v_i + Σ c_j r_j == x` and `Σ b_i == 1`, exactly, for the polytope's vertices and
/// rays and, through `InputOrder::report`, for the input rows as written.
fn assert_reconstruction(
    p: &Polytope<Rational>,
    rows: &[Generator<Rational>],
    c: &Coordinates<Rational>,
    x: &[Rational],
) -> Result<(), TestCaseError> {
    prop_assert_eq!(sum(&c.coordinates), q(1));
    prop_assert_eq!(c.ray_coordinates.len(), p.rays().len());
    let mut y = combine(&c.coordinates, p.vertices());
    let r = combine(&c.ray_coordinates, p.rays());
    y = y.iter().zip(&r).map(|(a, b)| a.add(b)).collect();
    prop_assert_eq!(&y, x, "Σ b_i v_i + Σ c_j r_j at {:?}", c.location);
    let order = polardual::io::InputOrder::new(p, &polardual::io::Rows::Generators(rows.to_vec()));
    let rep = order.report(c);
    let mut y = combine(&rep.coordinates, order.vertices());
    let r = combine(&rep.ray_coordinates, order.rays());
    y = y.iter().zip(&r).map(|(a, b)| a.add(b)).collect();
    prop_assert_eq!(&y, x, "in input order at {:?}", c.location);
    Ok(())
}

proptest! {
    #![proptest_config(config(96))]

    /// Random unbounded pointed polyhedra in 2–4D (`strategies::unbounded_generators`): the
    /// normalized ray coefficients `c_j = μ_j / Σ w` reconstruct the point exactly (MATH.md,
    /// "With rays"), at an interior point (positive combination of all vertices plus a
    /// positive combination of all rays: in the relative interior of `conv V + cone R`), a
    /// point inside facet 0 (the same over the vertices and rays on it), and an exterior
    /// point with `extend` (the interior point moved against the rays; skipped where it
    /// stays inside, lands on a facet hyperplane or at a pole). The `f64` path gives the
    /// same `c_j` to its proven relative bound at the interior point.
    #[test]
    fn ray_coordinates_reconstruct_the_point(
        rows in (2usize..=4).prop_flat_map(strategies::unbounded_generators),
        w in vec(1i64..=9, 14),
        cr in vec(1i64..=9, 14),
        back in 1i64..=20,
    ) {
        let p = Polytope::from_generators(&rows).unwrap();
        prop_assume!(!p.is_bounded());
        let ws = p.wachspress();
        let nv = p.vertices().len();
        let nr = p.rays().len();
        let point = |vs: &[usize], rs: &[usize]| -> Vec<Rational> {
            let lam = normalized(&vs.iter().map(|&i| w[i]).collect::<Vec<_>>());
            let v: Vec<Vec<Rational>> = vs.iter().map(|&i| p.vertices()[i].clone()).collect();
            let mut x = combine(&lam, &v);
            for &j in rs {
                for (xk, rk) in x.iter_mut().zip(&p.rays()[j]) {
                    *xk = xk.add(&q(cr[j]).mul(rk));
                }
            }
            x
        };
        let all_v: Vec<usize> = (0..nv).collect();
        let all_r: Vec<usize> = (0..nr).collect();
        let inside = point(&all_v, &all_r);
        let c = ws.coordinates(&inside, &Options::default()).unwrap();
        prop_assert_eq!(c.location, Location::Interior);
        let total = sum(&c.weights);
        let expected: Vec<Rational> = c.ray_weights.iter().map(|m| m.div(&total)).collect();
        prop_assert_eq!(&c.ray_coordinates, &expected);
        assert_reconstruction(&p, &rows, &c, &inside)?;
        let f = ws.coordinates_f64(&inside, &Options::default()).unwrap();
        let bound = ws.f64_relative_error_bound();
        for (a, b) in f.ray_coordinates.iter().zip(&c.ray_coordinates) {
            let e = Rational::from_f64(*a).unwrap().sub(b).abs().div(b);
            prop_assert!(e.to_f64() <= bound, "ray coordinate {} vs {}", a, b);
        }
        // facet 0
        let fv: Vec<usize> = (0..nv).filter(|&i| p.vertex_facets()[i].contains(&0)).collect();
        let fr: Vec<usize> = (0..nr).filter(|&j| p.ray_facets()[j].contains(&0)).collect();
        let on = point(&fv, &fr);
        let c = ws.coordinates(&on, &Options::default()).unwrap();
        prop_assert!(c.location != Location::Interior);
        assert_reconstruction(&p, &rows, &c, &on)?;
        // exterior
        let out: Vec<Rational> = (0..p.dim())
            .map(|k| {
                let s = p.rays().iter().fold(q(0), |s, r| s.add(&r[k]));
                inside[k].sub(&q(back).mul(&s))
            })
            .collect();
        let ext = Options { gradient: false, extend: true };
        if let Ok(c) = ws.coordinates(&out, &ext) {
            if c.location == Location::Exterior {
                assert_reconstruction(&p, &rows, &c, &out)?;
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// The fast path of the f64 path: plain f64 where it provably equals the WideF64 route.

use polardual::wachspress::{F64Route, Wachspress};

/// The bit patterns of a list of doubles (so that `-0.0 != 0.0` and NaN is compared too).
fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// The f64 path at `x` with the fast path allowed and with the `WideF64` route alone:
/// the same result bit for bit (every weight, ray weight, coordinate, ray coordinate and
/// gradient component), or the same error; the route the first one took (`None` on an
/// error).
fn routes_agree(
    ws: &Wachspress<Rational>,
    x: &[Rational],
    opts: &Options,
) -> Result<Option<F64Route>, TestCaseError> {
    let fast = ws.coordinates_f64_route(x, opts, true);
    let wide = ws.coordinates_f64_route(x, opts, false);
    match (fast, wide) {
        (Ok((a, ra)), Ok((b, rb))) => {
            prop_assert!(rb != F64Route::Fast, "the fast path was not allowed");
            prop_assert_eq!(ra == F64Route::Face, rb == F64Route::Face);
            prop_assert_eq!(a.location, b.location);
            prop_assert_eq!(&a.face, &b.face);
            prop_assert_eq!(bits(&a.weights), bits(&b.weights), "weights");
            prop_assert_eq!(bits(&a.ray_weights), bits(&b.ray_weights), "ray weights");
            prop_assert_eq!(bits(&a.coordinates), bits(&b.coordinates), "coordinates");
            prop_assert_eq!(
                bits(&a.ray_coordinates),
                bits(&b.ray_coordinates),
                "ray coordinates"
            );
            let flat = |g: &Option<Vec<Vec<f64>>>| g.as_ref().map(|g| bits(&g.concat()));
            prop_assert_eq!(flat(&a.gradients), flat(&b.gradients), "gradients");
            Ok(Some(ra))
        }
        (Err(a), Err(b)) => {
            prop_assert_eq!(a, b);
            Ok(None)
        }
        (a, b) => {
            prop_assert!(false, "{:?} against {:?}", a, b);
            Ok(None)
        }
    }
}

/// `v · 2^k` exactly, for every coordinate.
fn scaled_by_pow2(v: &[Rational], k: i32) -> Vec<Rational> {
    let s = power(2, k);
    v.iter().map(|c| c.mul(&s)).collect()
}

proptest! {
    #![proptest_config(config(96))]

    /// The fast path of `coordinates_f64` (plain `f64`) equals the `WideF64` route bit for
    /// bit on random polytopes in 2–5D scaled by `2^k`, `|k| ≤ 200`: at an interior point
    /// (a random positive combination of the vertices) with gradients, and outside with the
    /// extension (`2 v_0 − c`, beyond vertex 0 as seen from the interior point `c`; errors,
    /// such as a point on a facet hyperplane, must agree too). At moderate scales
    /// (`|k| ≤ 16`) the interior point must take the fast path: it is the common case, and
    /// this keeps the fast path from silently never firing. Extreme scales are
    /// `f64_path_at_all_scales` (the route taken there is whichever is provably right).
    #[test]
    fn f64_fast_path_is_bit_identical_to_the_wide_route(
        (pts, c) in (2usize..=5).prop_flat_map(strategies::polytope_with_interior_point),
        w in vec(1i64..=50, 14),
        k in prop_oneof![-16i32..=16, -200i32..=200],
    ) {
        let p = Polytope::from_vertices(
            &pts.iter().map(|v| scaled_by_pow2(v, k)).collect::<Vec<_>>(),
        )
        .unwrap();
        let ws = p.wachspress();
        let inside = interior_point(&p, &w);
        let grad = Options { gradient: true, extend: false };
        let route = routes_agree(&ws, &inside, &grad)?;
        if k.abs() <= 16 {
            prop_assert_eq!(route, Some(F64Route::Fast), "2^{} in {}D", k, p.dim());
        }
        let plain = routes_agree(&ws, &inside, &Options::default())?;
        if route == Some(F64Route::Fast) {
            // the gradient needs the wider range: without it the fast path is taken too
            prop_assert_eq!(plain, Some(F64Route::Fast));
        }
        let c = scaled_by_pow2(&c, k);
        let out: Vec<Rational> = p.vertices()[0]
            .iter()
            .zip(&c)
            .map(|(v, ck)| q(2).mul(v).sub(ck))
            .collect();
        for gradient in [false, true] {
            routes_agree(&ws, &out, &Options { gradient, extend: true })?;
        }
    }

    /// The same on unbounded polyhedra in 2–4D (ray weights and ray coordinates), at an
    /// interior point (vertices and rays combined with positive weights) with gradients.
    #[test]
    fn f64_fast_path_is_bit_identical_on_unbounded_polyhedra(
        rows in (2usize..=4).prop_flat_map(strategies::unbounded_generators),
        w in vec(1i64..=9, 14),
        cr in vec(1i64..=9, 14),
    ) {
        let p = Polytope::from_generators(&rows).unwrap();
        prop_assume!(!p.is_bounded());
        let ws = p.wachspress();
        let mut x = interior_point(&p, &w);
        for (j, r) in p.rays().iter().enumerate() {
            for (xk, rk) in x.iter_mut().zip(r) {
                *xk = xk.add(&q(cr[j]).mul(rk));
            }
        }
        let grad = Options { gradient: true, extend: false };
        prop_assert_eq!(routes_agree(&ws, &x, &grad)?, Some(F64Route::Fast));
    }
}
