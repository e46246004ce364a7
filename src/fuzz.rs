//! Bodies of the cargo-fuzz targets in `fuzz/`, kept in the library so that `cargo test`
//! replays the committed corpus (`tests/fuzz_corpus.rs`) with the very same code.
//!
//! A failing input panics with the decoded case in Rust constructor syntax (the `Debug`
//! form of [`CaseInput`]), ready to paste into a test.

use crate::check::hull_checks;
use crate::corpus::CaseInput;
use crate::linalg::rank;
use crate::polytope::{Generator, Inequality, Polytope, PolytopeError};
use crate::scalar::{Rational, Scalar};

/// Every reader on arbitrary bytes (see [`crate::io::fuzz_parse`]).
pub fn parse(data: &[u8]) {
    crate::io::fuzz_parse(data);
}

/// Decodes bytes into a small, often degenerate, exact input: byte 0 picks the dimension
/// (2–5) and the kind (points; points and rays; inequalities); each following group of
/// `d + 1` bytes is one row with coordinates in `−4..=4` (so many points are coplanar).
/// Repeated rows are skipped. At most 16 rows.
pub fn decode_hull_case(data: &[u8]) -> Option<CaseInput<Rational>> {
    let (&head, rest) = data.split_first()?;
    let d = 2 + (head % 4) as usize;
    let mode = (head / 4) % 3;
    let coord = |b: u8| Rational::from_i64(((b as i8) % 5) as i64);
    let mut seen = std::collections::HashSet::new();
    let mut gens = Vec::new();
    let mut ineqs = Vec::new();
    for chunk in rest.chunks_exact(d + 1).take(16) {
        if !seen.insert(chunk.to_vec()) {
            continue;
        }
        let v: Vec<Rational> = chunk[1..].iter().map(|&b| coord(b)).collect();
        match mode {
            0 => gens.push(Generator::Point(v)),
            1 if chunk[0] % 4 == 0 => gens.push(Generator::Ray(v)),
            1 => gens.push(Generator::Point(v)),
            _ => ineqs.push(Inequality {
                a: v,
                b: Rational::from_i64((chunk[0] % 9) as i64 - 1),
            }),
        }
    }
    match mode {
        0 | 1 if !gens.is_empty() => Some(CaseInput::Generators(gens)),
        2 if !ineqs.is_empty() => Some(CaseInput::Inequalities(ineqs)),
        _ => None,
    }
}

/// The exact hull of a decoded input either fails with an error that an independent rank
/// computation confirms, or satisfies every identity of [`hull_checks`].
///
/// # Panics
/// On any violated identity (that is the point).
pub fn hull(data: &[u8]) {
    let Some(case) = decode_hull_case(data) else {
        return;
    };
    let built = match &case {
        CaseInput::Generators(g) => Polytope::from_generators(g),
        CaseInput::Inequalities(h) => Polytope::from_inequalities(h),
    };
    match built {
        Ok(p) => {
            for c in hull_checks(&case, &p) {
                assert!(c.holds, "{} fails ({:?}) on {case:?}", c.identity, c.detail);
            }
        }
        Err(PolytopeError::NotFullDimensional { dim, affine_dim }) => {
            if let CaseInput::Generators(g) = &case {
                // independent: the rank of the homogenized rows is affine_dim + 1
                let mut rows: Vec<Vec<Rational>> = g
                    .iter()
                    .map(|r| {
                        let t = if r.is_ray() { 0 } else { 1 };
                        std::iter::once(Rational::from_i64(t))
                            .chain(r.coords().iter().cloned())
                            .collect()
                    })
                    .collect();
                if g.iter().all(Generator::is_ray) {
                    rows.push(
                        std::iter::once(Rational::one())
                            .chain(vec![Rational::zero(); dim])
                            .collect(),
                    );
                }
                assert_eq!(
                    rank(&rows),
                    affine_dim + 1,
                    "wrong affine dimension on {case:?}"
                );
            }
        }
        Err(e @ (PolytopeError::LimitExceeded { .. } | PolytopeError::BudgetExceeded { .. })) => {
            panic!("{e} on a tiny input {case:?}")
        }
        Err(_) => {}
    }
}

/// A decoded point set (no rays) and its hull, if it builds.
fn decode_bounded(data: &[u8]) -> Option<(Vec<Generator<Rational>>, Polytope<Rational>)> {
    let Some(CaseInput::Generators(g)) = decode_hull_case(data) else {
        return None;
    };
    if g.iter().any(Generator::is_ray) {
        return None;
    }
    let p = Polytope::from_generators(&g).ok()?;
    Some((g, p))
}

/// Wachspress coordinates at an interior point of a decoded bounded polytope: the exact
/// values satisfy partition of unity, linear precision and positivity, and the `f64` path
/// (same generic code, same exact combinatorics) stays within `1e-9` of them.
///
/// The point is a convex combination of the vertices with weights `1 + byte` taken from
/// the tail of the input, so it is strictly inside; coordinates are in `[0, 1]` and the
/// inputs are small integers, so an absolute bound is meaningful.
///
/// # Panics
/// On any violated identity or an `f64` error beyond the bound.
pub fn coords(data: &[u8]) {
    let Some((g, p)) = decode_bounded(data) else {
        return;
    };
    let nv = p.vertices().len();
    let d = p.dim();
    let tail = &data[data.len().saturating_sub(nv)..];
    let lambda: Vec<Rational> = (0..nv)
        .map(|i| Rational::from_i64(1 + *tail.get(i).unwrap_or(&0) as i64))
        .collect();
    let total = lambda.iter().fold(Rational::zero(), |s, x| s.add(x));
    let x: Vec<Rational> = (0..d)
        .map(|k| {
            p.vertices()
                .iter()
                .zip(&lambda)
                .fold(Rational::zero(), |s, (v, l)| s.add(&v[k].mul(l)))
                .div(&total)
        })
        .collect();
    let w = p.wachspress();
    let opts = crate::coordinates::Options::default();
    let exact = w.coordinates(&x, &opts).expect("an interior point");
    // small integer input: every value is far inside the range of f64, so no refusal
    let float = w
        .coordinates_f64(&x, &opts)
        .expect("an interior point of a small integer polytope");
    assert_eq!(
        exact.location,
        crate::coordinates::Location::Interior,
        "{g:?}"
    );
    let sum = exact
        .coordinates
        .iter()
        .fold(Rational::zero(), |s, b| s.add(b));
    assert_eq!(sum, Rational::one(), "partition of unity on {g:?} at {x:?}");
    for k in 0..d {
        let s = exact
            .coordinates
            .iter()
            .zip(p.vertices())
            .fold(Rational::zero(), |s, (b, v)| s.add(&b.mul(&v[k])));
        assert_eq!(s, x[k], "linear precision on {g:?} at {x:?}");
    }
    for (e, f) in exact.coordinates.iter().zip(&float.coordinates) {
        assert!(*e > Rational::zero(), "positivity on {g:?} at {x:?}");
        let err = (e.to_f64() - f).abs();
        assert!(err <= 1e-9, "f64 error {err} on {g:?} at {x:?}");
    }
}

/// Cones and Colin de Verdière matrices of a decoded bounded polytope (translated so that
/// its vertex centroid is 0): every CdV identity of [`crate::cdv::CdvMatrix::checks`], the
/// dual-wall route, the exact inertia certificate re-multiplied and equal to
/// `(1, d, n − d − 1)` (the Colin de Verdière theorem; Descartes' rule on the
/// characteristic polynomial for `n ≤ 10` as an independent count), the Schur certificate
/// of [`crate::linalg::schur`] found, verified and equal to it, and at every vertex the two
/// routes to the vector coordinates of the tangent cone.
///
/// # Panics
/// On any violated identity.
pub fn cdv(data: &[u8]) {
    use crate::check::{centred, cone_checks};
    use crate::linalg::inertia::{characteristic_polynomial, descartes_inertia, Inertia};
    let Some((g, p)) = decode_bounded(data) else {
        return;
    };
    for c in cone_checks(&p) {
        assert!(c.holds, "{} fails ({:?}) on {g:?}", c.identity, c.detail);
    }
    let p = centred(&p).expect("the centred polytope");
    let m = p.cdv_matrix().expect("0 is interior");
    let checks = m.checks();
    assert!(checks.all_hold(), "{checks:?} on {g:?}");
    let wall = crate::cdv::dual_wall_weights(&p).expect("0 is interior");
    assert_eq!(m.mu_ij, wall, "the dual-wall route on {g:?}");
    let sym = m.symmetric_matrix().expect("symmetric");
    let cert = m.inertia().expect("symmetric");
    assert_eq!(cert.verify(&sym), Ok(()), "the certificate on {g:?}");
    let (n, d) = (m.n(), p.dim());
    assert_eq!(
        cert.inertia,
        Inertia::new(1, d, n - d - 1),
        "CdV inertia on {g:?}"
    );
    if n <= 10 {
        let descartes = descartes_inertia(&characteristic_polynomial(&m.dense()));
        assert_eq!(descartes, cert.inertia, "Descartes on {g:?}");
    }
    // The Schur certificate must be found on every CdV matrix, verify, and agree.
    let schur = m
        .schur_inertia()
        .expect("a Schur certificate of a CdV matrix");
    assert_eq!(
        schur.verify(&sym, p.vertices()),
        Ok(cert.inertia),
        "the Schur certificate on {g:?}"
    );
}
