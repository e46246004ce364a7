//! Bodies of the cargo-fuzz targets in `fuzz/`, kept in the library so that `cargo test`
//! replays the committed corpus (`tests/fuzz_corpus.rs`) with the very same code.
//!
//! A failing input panics with the decoded case in Rust constructor syntax (the `Debug`
//! form of [`CaseInput`]), ready to paste into a test.

use crate::check::hull_checks;
use crate::corpus::CaseInput;
use crate::linalg::rank;
use crate::polytope::{Generator, Inequality, Polytope, PolytopeError};
use crate::scalar::{ExactScalar, Rational, Scalar};

/// Every reader on arbitrary bytes, and write → read round trips:
/// - the polytope readers (cdd, OFF, JSON; [`crate::io::fuzz_parse`], which also writes
///   the rows back as cdd and re-reads them to the same rows);
/// - a polytope that builds from a small input, written as JSON ([`crate::io::write_json`])
///   and as cdd ([`crate::io::write_ine`], [`crate::io::write_ext`]), reads back to its
///   vertices and rays, or its facets;
/// - the streaming point and value reader ([`crate::io::PointReader`], the reader of
///   `--points` and `--values`) with the default limits and with tiny ones, through
///   buffers of 1, 3 and 64 bytes: the same rows (or the same error at the same line)
///   whatever the buffer, every error one line naming the file; and the rows read,
///   written back as text and as JSON, read back to the same numbers;
/// - [`golden_round_trip`], the hook for the golden-file reader.
pub fn parse(data: &[u8]) {
    crate::io::fuzz_parse(data);
    polytope_round_trip(data);
    points(data);
    golden_round_trip(data);
}

/// The golden-file reader and writer on arbitrary bytes: no panic, and a file that parses
/// is written back and parses to an equal value ([`crate::oracle::golden::fuzz_roundtrip`]).
pub fn golden_round_trip(data: &[u8]) {
    crate::oracle::golden::fuzz_roundtrip(data);
}

/// A small parsed polytope, built, written by the crate's writers and read back.
fn polytope_round_trip(data: &[u8]) {
    use crate::io::{
        read_bytes_with, read_str_with, write_ext, write_ine, write_json, ReadLimits, Rows,
    };
    let limits = ReadLimits::default();
    let Ok(parsed) = read_bytes_with::<Rational>("<fuzz>", data, None, &limits) else {
        return;
    };
    // keep the hull cheap: few rows, low dimension, short numbers
    let short = |v: &[Rational]| v.iter().all(|x| x.to_exact_string().len() <= 12);
    let (built, small) = match &parsed.rows {
        Rows::Generators(g) => (
            Polytope::from_generators(g),
            g.len() <= 12 && parsed.dim <= 4 && g.iter().all(|r| short(r.coords())),
        ),
        Rows::Inequalities(h) => (
            Polytope::from_inequalities(h),
            h.len() <= 12
                && parsed.dim <= 4
                && h.iter()
                    .all(|r| short(&r.a) && short(std::slice::from_ref(&r.b))),
        ),
    };
    if !small {
        return;
    }
    let Ok(p) = built else {
        return;
    };
    let relaxed = ReadLimits {
        number: crate::io::NumberLimits {
            max_digits: usize::MAX,
            ..limits.number.clone()
        },
        ..limits.clone()
    };
    let gens = crate::io::generator_rows(&p);
    let json = write_json(&p).to_string();
    let back = read_str_with::<Rational>("<json>", &json, None, &relaxed)
        .unwrap_or_else(|e| panic!("the written JSON does not read: {e}\n{json}"));
    assert_eq!(
        back.rows,
        Rows::Generators(gens.clone()),
        "JSON round trip of {json}"
    );
    let ext = write_ext(&p);
    let back = read_str_with::<Rational>("<ext>", &ext, None, &relaxed)
        .unwrap_or_else(|e| panic!("the written .ext does not read: {e}\n{ext}"));
    assert_eq!(
        back.rows,
        Rows::Generators(gens),
        ".ext round trip of {ext}"
    );
    let ine = write_ine(&p);
    let back = read_str_with::<Rational>("<ine>", &ine, None, &relaxed)
        .unwrap_or_else(|e| panic!("the written .ine does not read: {e}\n{ine}"));
    assert_eq!(
        back.rows,
        Rows::Inequalities(p.facets().to_vec()),
        ".ine round trip of {ine}"
    );
}

/// One row or one error of a point file, in a comparable form.
type Item = Result<(usize, usize, Vec<Rational>), (Option<usize>, String)>;

fn read_points<R: std::io::BufRead>(
    src: R,
    dim: Option<usize>,
    limits: &crate::io::PointsLimits,
) -> Vec<Item> {
    crate::io::PointReader::<R, Rational>::with_limits("pts", src, dim, limits.clone())
        .take(10_000)
        .map(|r| match r {
            Ok(pt) => Ok((pt.index, pt.line, pt.coords)),
            Err(e) => Err((e.line, e.to_string())),
        })
        .collect()
}

/// The streaming point reader on arbitrary bytes (see [`parse`]).
fn points(data: &[u8]) {
    use crate::io::{NumberLimits, PointsLimits};
    let tiny = PointsLimits {
        number: NumberLimits {
            max_digits: 4,
            max_exponent: 3,
        },
        max_columns: 3,
        max_row_bytes: 24,
    };
    let default = PointsLimits::default();
    let dim = data.first().map(|&b| (b % 4) as usize + 1);
    for limits in [&default, &tiny] {
        for dim in [None, dim] {
            let whole = read_points(data, dim, limits);
            for cap in [1, 3, 64] {
                let small = read_points(std::io::BufReader::with_capacity(cap, data), dim, limits);
                assert_eq!(small, whole, "a buffer of {cap} bytes changes the rows");
            }
            let mut rows = Vec::new();
            for (k, item) in whole.iter().enumerate() {
                match item {
                    Ok((index, line, coords)) => {
                        assert_eq!(*index, k, "row index");
                        assert!(
                            *line >= 1 && *line <= 1 + data.iter().filter(|&&b| b == b'\n').count()
                        );
                        if let Some(d) = dim {
                            assert_eq!(coords.len(), d, "a row of the wrong length was accepted");
                        }
                        rows.push(coords.clone());
                    }
                    Err((_, message)) => {
                        assert_eq!(k + 1, whole.len(), "rows after an error");
                        assert!(
                            message.starts_with("pts"),
                            "the error names the file: {message}"
                        );
                        assert!(!message.contains('\n'), "a one-line error: {message}");
                    }
                }
            }
            if rows.is_empty() || limits == &tiny {
                continue;
            }
            // write back, as text and as JSON strings, and read again
            let text: String = rows
                .iter()
                .map(|r| {
                    r.iter()
                        .map(Scalar::to_exact_string)
                        .collect::<Vec<_>>()
                        .join(" ")
                        + "\n"
                })
                .collect();
            let json = serde_json::Value::Array(
                rows.iter()
                    .map(|r| {
                        serde_json::Value::Array(
                            r.iter()
                                .map(|x| serde_json::Value::String(x.to_exact_string()))
                                .collect(),
                        )
                    })
                    .collect(),
            )
            .to_string();
            let relaxed = PointsLimits {
                number: NumberLimits {
                    max_digits: usize::MAX,
                    ..default.number.clone()
                },
                max_row_bytes: usize::MAX,
                ..default.clone()
            };
            for written in [text, json] {
                let again: Vec<Vec<Rational>> = read_points(written.as_bytes(), dim, &relaxed)
                    .into_iter()
                    .map(|r| {
                        r.map(|(_, _, c)| c)
                            .unwrap_or_else(|e| panic!("{e:?} re-reading {written}"))
                    })
                    .collect();
                assert_eq!(again, rows, "point round trip through {written}");
            }
        }
    }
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
    // both V→H routes build the identical polytope or fail the same way
    let agree = crate::check::check_hull_routes_agree(&case);
    assert!(agree.holds, "{:?} on {case:?}", agree.detail);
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
/// values satisfy partition of unity, linear precision and positivity, and the exact value
/// and the `f64` path's value (same generic code, same exact combinatorics) both lie in the
/// interval enclosure of [`crate::wachspress::Wachspress::coordinates_interval`] — a hard
/// identity (`proofs/interval-inclusion.md`) that replaced an absolute `1e-9` bound.
///
/// The point is a convex combination of the vertices with weights `1 + byte` taken from
/// the tail of the input, so it is strictly inside.
///
/// # Panics
/// On any violated identity or a value outside its enclosure.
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
    for e in &exact.coordinates {
        assert!(*e > Rational::zero(), "positivity on {g:?} at {x:?}");
    }
    let iv = w
        .coordinates_interval(&x, &opts)
        .expect("an interior point");
    assert_enclosed(&iv, &exact, &[("f64", &float)], &|| {
        format!("{g:?} at {x:?}")
    });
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

// ---------------------------------------------------------------------------------------
// Exact small-integer helpers of the brute-force oracles: independent of the hull engine
// and of `crate::linalg` (plain `i128` arithmetic; every input is a small integer, so no
// value comes near overflow: the largest determinant is that of a 5 × 5 matrix with
// entries of absolute value at most 4, below 5! · 4^5 < 2^17).
// ---------------------------------------------------------------------------------------

fn gcd_i(a: i128, b: i128) -> i128 {
    let (mut a, mut b) = (a.abs(), b.abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// Divides by the gcd of the entries (the zero vector is left unchanged).
fn primitive_i(mut v: Vec<i128>) -> Vec<i128> {
    let g = v.iter().fold(0, |g, &x| gcd_i(g, x));
    if g > 1 {
        for x in &mut v {
            *x /= g;
        }
    }
    v
}

/// The determinant by Laplace expansion along the first row (matrices of size ≤ 5).
fn det_i(m: &[Vec<i128>]) -> i128 {
    match m.len() {
        0 => 1,
        1 => m[0][0],
        n => (0..n)
            .map(|j| {
                let minor: Vec<Vec<i128>> = m[1..]
                    .iter()
                    .map(|r| {
                        r.iter()
                            .enumerate()
                            .filter(|&(c, _)| c != j)
                            .map(|(_, &x)| x)
                            .collect()
                    })
                    .collect();
                let s = if j.is_multiple_of(2) { 1 } else { -1 };
                s * m[0][j] * det_i(&minor)
            })
            .sum(),
    }
}

/// The rank, by fraction-free elimination with the rows kept primitive.
fn rank_i(rows: &[Vec<i128>]) -> usize {
    let mut m: Vec<Vec<i128>> = rows.to_vec();
    let cols = m.first().map_or(0, Vec::len);
    let mut r = 0;
    for c in 0..cols {
        let Some(p) = (r..m.len()).find(|&i| m[i][c] != 0) else {
            continue;
        };
        m.swap(r, p);
        for i in 0..m.len() {
            if i != r && m[i][c] != 0 {
                let (a, b) = (m[r][c], m[i][c]);
                let row: Vec<i128> = (0..cols).map(|k| a * m[i][k] - b * m[r][k]).collect();
                m[i] = primitive_i(row);
            }
        }
        r += 1;
    }
    r
}

fn dot_i(a: &[i128], b: &[i128]) -> i128 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Calls `f` on every `k`-subset of `0..n` (increasing index lists).
fn subsets(n: usize, k: usize, f: &mut dyn FnMut(&[usize])) {
    fn go(start: usize, n: usize, k: usize, cur: &mut Vec<usize>, f: &mut dyn FnMut(&[usize])) {
        if cur.len() == k {
            f(cur);
            return;
        }
        for i in start..n {
            if n - i < k - cur.len() {
                break;
            }
            cur.push(i);
            go(i + 1, n, k, cur, f);
            cur.pop();
        }
    }
    go(0, n, k, &mut Vec::new(), f);
}

/// The facets of the cone spanned by `rows` (vectors of `R^m` of rank `m`), by brute
/// force: every `m − 1` rows whose cofactor vector `c` (the generalized cross product,
/// `c·y = det(rows…, y)`) is non-zero and has all rows on one side give the inward facet
/// normal `±c`, made primitive. Returned sorted and without repeats.
fn brute_facets(rows: &[Vec<i128>]) -> Vec<Vec<i128>> {
    let m = rows.first().map_or(0, Vec::len);
    let mut out = std::collections::BTreeSet::new();
    if m < 2 {
        return Vec::new();
    }
    subsets(rows.len(), m - 1, &mut |s| {
        let c: Vec<i128> = (0..m)
            .map(|j| {
                let minor: Vec<Vec<i128>> = s
                    .iter()
                    .map(|&i| {
                        rows[i]
                            .iter()
                            .enumerate()
                            .filter(|&(k, _)| k != j)
                            .map(|(_, &x)| x)
                            .collect()
                    })
                    .collect();
                let sign = if (m - 1 + j).is_multiple_of(2) { 1 } else { -1 };
                sign * det_i(&minor)
            })
            .collect();
        if c.iter().all(|&x| x == 0) {
            return;
        }
        let sides: Vec<i128> = rows.iter().map(|r| dot_i(&c, r).signum()).collect();
        if sides.iter().all(|&s| s >= 0) {
            out.insert(primitive_i(c));
        } else if sides.iter().all(|&s| s <= 0) {
            out.insert(primitive_i(c.iter().map(|x| -x).collect()));
        }
    });
    out.into_iter().collect()
}

fn to_q(v: &[i128]) -> Vec<Rational> {
    v.iter().map(|&x| Rational::from_i64(x as i64)).collect()
}

/// The primitive integer row `(b, −a)` of a facet `a·y ≤ b` (that is `b − a·y ≥ 0`), as
/// rationals, for comparison with the brute-force rows.
fn facet_row(f: &Inequality<Rational>) -> Vec<Rational> {
    let row: Vec<Rational> = std::iter::once(f.b.clone())
        .chain(f.a.iter().map(Scalar::neg))
        .collect();
    crate::scalar::primitive_integer_vector(&row)
        .iter()
        .map(Rational::from_int)
        .collect()
}

/// Decodes bytes into at most 10 small-integer points in dimension 2–4: byte 0 picks the
/// dimension `d = 2 + b % 3`, each following group of `d` bytes is a point with
/// coordinates `b % 7 − 3` in `−3..=3` (so repeated, coplanar and interior points are
/// common). Returns the dimension and the points (possibly repeated, possibly fewer than
/// `d + 1`).
pub fn decode_small_points(data: &[u8]) -> Option<(usize, Vec<Vec<i64>>)> {
    let (&head, rest) = data.split_first()?;
    let d = 2 + (head % 3) as usize;
    let pts: Vec<Vec<i64>> = rest
        .chunks_exact(d)
        .take(10)
        .map(|c| c.iter().map(|&b| (b % 7) as i64 - 3).collect())
        .collect();
    Some((d, pts))
}

/// The hull of at most 10 small-integer points in 2–4D against brute force (written
/// here, independent of the hull engine): the facets are the cone facets of the
/// homogenized points `(1, p)` found from every `d`-subset (`brute_facets`); a point is a
/// vertex iff the facets through it have normals of rank `d` (it is then the only point
/// of their intersection, a 0-dimensional face); two vertices span an edge iff the facets
/// through both have rank `d − 1`. Checked: the same facets as primitive integer rows
/// `(b, −a)`, the same vertices, vertex–facet incidences, edges, the input roles of the
/// rows; and for repeated points, too few points or a flat set, the matching error.
///
/// # Panics
/// On any disagreement.
pub fn hull_brute(data: &[u8]) {
    use crate::polytope::{HullAlgorithm, Limits};
    use std::collections::BTreeSet;
    // the same brute-force checks on both routes: the double description and the
    // incremental hull
    let run = |algorithm: HullAlgorithm| {
        let limits = Limits {
            algorithm,
            ..Limits::default()
        };
        let Some((d, pts)) = decode_small_points(data) else {
            return;
        };
        if pts.is_empty() {
            return;
        }
        let rows: Vec<Generator<Rational>> = pts
            .iter()
            .map(|p| Generator::Point(p.iter().map(|&x| Rational::from_i64(x)).collect()))
            .collect();
        let built =
            Polytope::from_generators_with(&rows, &limits, &crate::progress::Progress::none());
        let distinct: BTreeSet<&Vec<i64>> = pts.iter().collect();
        if distinct.len() < pts.len() {
            assert!(
                matches!(built, Err(PolytopeError::Duplicate { .. })),
                "repeated points must be refused as duplicates: {built:?} on {pts:?}"
            );
            return;
        }
        let hom: Vec<Vec<i128>> = pts
            .iter()
            .map(|p| {
                std::iter::once(1)
                    .chain(p.iter().map(|&x| x as i128))
                    .collect()
            })
            .collect();
        let r = rank_i(&hom);
        if r < d + 1 {
            match built {
                Err(PolytopeError::NotFullDimensional { dim, affine_dim }) => {
                    assert_eq!((dim, affine_dim), (d, r - 1), "affine dimension of {pts:?}")
                }
                Err(PolytopeError::TooFewPoints { got, dim }) => {
                    assert_eq!((got, dim), (pts.len(), d), "too few points {pts:?}");
                    assert!(pts.len() < d + 1, "TooFewPoints with enough points {pts:?}");
                }
                other => panic!("a flat point set must be refused, got {other:?} on {pts:?}"),
            }
            return;
        }
        let p = match built {
            Ok(p) => p,
            Err(e) => panic!("full-dimensional {pts:?} refused: {e}"),
        };
        let facets = brute_facets(&hom);
        let tight = |x: &[i128]| -> Vec<usize> {
            (0..facets.len())
                .filter(|&k| dot_i(&facets[k], x) == 0)
                .collect()
        };
        let rank_of = |fs: &[usize]| -> usize {
            let m: Vec<Vec<i128>> = fs.iter().map(|&k| facets[k].clone()).collect();
            rank_i(&m)
        };
        let is_vertex: Vec<bool> = hom.iter().map(|h| rank_of(&tight(h)) == d).collect();

        // facets, as sets of primitive rows
        let lib_facets: Vec<Vec<Rational>> = p.facets().iter().map(facet_row).collect();
        let want: BTreeSet<Vec<Rational>> = facets.iter().map(|f| to_q(f)).collect();
        let got: BTreeSet<Vec<Rational>> = lib_facets.iter().cloned().collect();
        assert_eq!(got.len(), lib_facets.len(), "repeated facets on {pts:?}");
        assert_eq!(got, want, "facets of {pts:?}");
        let brute_of_facet: Vec<usize> = lib_facets
            .iter()
            .map(|f| {
                facets
                    .iter()
                    .position(|g| to_q(g) == *f)
                    .unwrap_or(usize::MAX)
            })
            .collect();

        // vertices, and the input roles of the rows
        let want_v: BTreeSet<Vec<Rational>> = (0..pts.len())
            .filter(|&i| is_vertex[i])
            .map(|i| rows[i].coords().to_vec())
            .collect();
        let got_v: BTreeSet<Vec<Rational>> = p.vertices().iter().cloned().collect();
        assert_eq!(got_v.len(), p.vertices().len(), "repeated vertices {pts:?}");
        assert_eq!(got_v, want_v, "vertices of {pts:?}");
        let mut point_of_vertex = vec![usize::MAX; p.vertices().len()];
        for (i, role) in p.input_roles().iter().enumerate() {
            match *role {
                crate::polytope::RowRole::Vertex(j) => {
                    assert!(is_vertex[i], "row {i} is not a vertex of {pts:?}");
                    assert_eq!(p.vertices()[j], rows[i].coords(), "row {i} of {pts:?}");
                    point_of_vertex[j] = i;
                }
                crate::polytope::RowRole::RedundantGenerator => {
                    assert!(!is_vertex[i], "vertex row {i} called redundant in {pts:?}")
                }
                ref other => panic!("role {other:?} of a point row in {pts:?}"),
            }
        }

        // incidences
        for (j, fs) in p.vertex_facets().iter().enumerate() {
            let want: BTreeSet<usize> = tight(&hom[point_of_vertex[j]]).into_iter().collect();
            let got: BTreeSet<usize> = fs.iter().map(|&k| brute_of_facet[k]).collect();
            assert_eq!(got, want, "facets at vertex {j} of {pts:?}");
        }
        for (k, vs) in p.facet_vertices().iter().enumerate() {
            for &j in vs {
                assert_eq!(
                    dot_i(&facets[brute_of_facet[k]], &hom[point_of_vertex[j]]),
                    0,
                    "vertex {j} on facet {k} of {pts:?}"
                );
            }
            assert_eq!(
                vs.len(),
                (0..pts.len())
                    .filter(|&i| is_vertex[i] && dot_i(&facets[brute_of_facet[k]], &hom[i]) == 0)
                    .count(),
                "vertices of facet {k} of {pts:?}"
            );
        }

        // edges: the facets through both ends have rank d − 1
        let nv = p.vertices().len();
        let mut want_e = BTreeSet::new();
        for a in 0..nv {
            for b in a + 1..nv {
                let fa = tight(&hom[point_of_vertex[a]]);
                let fb: BTreeSet<usize> = tight(&hom[point_of_vertex[b]]).into_iter().collect();
                let common: Vec<usize> = fa.into_iter().filter(|k| fb.contains(k)).collect();
                if rank_of(&common) == d - 1 {
                    want_e.insert((a, b));
                }
            }
        }
        let got_e: BTreeSet<(usize, usize)> = p
            .edges()
            .iter()
            .map(|&(a, b)| (a.min(b), a.max(b)))
            .collect();
        assert_eq!(got_e.len(), p.edges().len(), "repeated edges of {pts:?}");
        assert_eq!(got_e, want_e, "edges of {pts:?}");
        assert_eq!(p.f_vector()[0], nv, "f_vector of {pts:?}");
        assert_eq!(p.f_vector()[d - 1], facets.len(), "f_vector of {pts:?}");
    };
    run(HullAlgorithm::Dd);
    run(HullAlgorithm::Incremental);
}

/// What kind of point [`decode_point`] made.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PointKind {
    /// A convex combination of all vertices with positive weights: strictly inside.
    Interior,
    /// A convex combination with positive weights of some vertices of one facet: on the
    /// boundary (in the relative interior of the smallest face containing those vertices;
    /// a vertex when only one was picked).
    Boundary,
    /// A vertex.
    Vertex,
    /// Any point with small rational coordinates: inside, on the boundary or outside.
    Anywhere,
}

/// Decodes bytes into a small bounded polytope and returns it with the unused bytes (for
/// [`decode_point`]): byte 0 picks the dimension `d = 2 + b % 3` (2–4), byte 1 the number
/// of points `d + 1 + b % (10 − d)` (at most 10), then `d` bytes per point, coordinates
/// `b % 7 − 3` in `−3..=3`. `None` when the bytes run out or the points do not span
/// dimension `d` (or repeat). The vertices are small integers, so everything computed from
/// them is far inside the range of `f64`.
///
/// This is the decoder to start from when fuzzing another implementation against
/// polardual (see the README, "Fuzzing").
///
/// ```
/// use polardual::fuzz::{decode_point, decode_polytope, PointKind};
/// use polardual::{Rational, Scalar};
/// // d = 2, 3 points: (0,0), (3,0), (0,3) (byte b gives b % 7 − 3)
/// let bytes = [0, 0, 3, 3, 6, 3, 3, 6, /* the point: */ 0, 1, 1, 1];
/// let (p, rest) = decode_polytope(&bytes).unwrap();
/// assert_eq!(p.vertices().len(), 3);
/// let (kind, x) = decode_point(&p, rest);
/// assert_eq!(kind, PointKind::Interior);
/// let c = p.wachspress().coordinates(&x, &Default::default()).unwrap();
/// // equal weights 2, 2, 2 on the three vertices: the centroid, b = (1/3, 1/3, 1/3)
/// assert!(c.coordinates.iter().all(|b| *b == Rational::from_ratio(1, 3)));
/// ```
pub fn decode_polytope(data: &[u8]) -> Option<(Polytope<Rational>, &[u8])> {
    let (&head, rest) = data.split_first()?;
    let (&count, rest) = rest.split_first()?;
    let d = 2 + (head % 3) as usize;
    let n = d + 1 + (count as usize) % (10 - d);
    if rest.len() < n * d {
        return None;
    }
    let (coords, tail) = rest.split_at(n * d);
    let rows: Vec<Generator<Rational>> = coords
        .chunks_exact(d)
        .map(|c| {
            Generator::Point(
                c.iter()
                    .map(|&b| Rational::from_i64((b % 7) as i64 - 3))
                    .collect(),
            )
        })
        .collect();
    let p = Polytope::from_generators(&rows).ok()?;
    Some((p, tail))
}

/// Decodes bytes into a point of `p` (byte 0 picks the [`PointKind`]; missing bytes read
/// as 0, so every input gives a point):
/// - `Interior`: `Σ λ_i v_i / Σ λ_i` over all vertices, `λ_i = 1 + b_i % 16`;
/// - `Boundary`: facet `b % (number of facets)`, its vertices picked by odd bytes (the
///   first one if none is), combined with weights `1 + b % 16`;
/// - `Vertex`: vertex `b % (number of vertices)`;
/// - `Anywhere`: coordinates `(b % 17 − 8) / (1 + b' % 4)`.
pub fn decode_point(p: &Polytope<Rational>, bytes: &[u8]) -> (PointKind, Vec<Rational>) {
    let at = |i: usize| bytes.get(i).copied().unwrap_or(0);
    let d = p.dim();
    let combine = |vs: &[usize], weights: &dyn Fn(usize) -> i64| -> Vec<Rational> {
        let total = vs.iter().map(|&k| weights(k)).sum::<i64>();
        (0..d)
            .map(|c| {
                vs.iter()
                    .fold(Rational::zero(), |s, &k| {
                        s.add(&p.vertices()[k][c].mul(&Rational::from_i64(weights(k))))
                    })
                    .div(&Rational::from_i64(total))
            })
            .collect()
    };
    match at(0) % 4 {
        0 => {
            let all: Vec<usize> = (0..p.vertices().len()).collect();
            let x = combine(&all, &|k| 1 + (at(1 + k) % 16) as i64);
            (PointKind::Interior, x)
        }
        1 => {
            let f = at(1) as usize % p.facets().len();
            let on = &p.facet_vertices()[f];
            let mut picked: Vec<usize> = on
                .iter()
                .enumerate()
                .filter(|&(j, _)| at(2 + j) % 2 == 1)
                .map(|(_, &k)| k)
                .collect();
            if picked.is_empty() {
                picked.push(on[0]);
            }
            let x = combine(&picked, &|k| 1 + (at(12 + k) % 16) as i64);
            (PointKind::Boundary, x)
        }
        2 => {
            let k = at(1) as usize % p.vertices().len();
            (PointKind::Vertex, p.vertices()[k].clone())
        }
        _ => {
            let x = (0..d)
                .map(|c| {
                    Rational::from_ratio(
                        (at(1 + 2 * c) % 17) as i64 - 8,
                        1 + (at(2 + 2 * c) % 4) as i64,
                    )
                })
                .collect();
            (PointKind::Anywhere, x)
        }
    }
}

/// The slacks `ℓ_f(x) = b_f − a_f·x` of every facet of `p`.
fn slacks(p: &Polytope<Rational>, x: &[Rational]) -> Vec<Rational> {
    p.facets()
        .iter()
        .map(|f| f.b.sub(&crate::linalg::dot(&f.a, x)))
        .collect()
}

/// The vertices (sorted) on every facet in `on`: the smallest face containing a point whose
/// tight facets are `on`.
fn face_of(p: &Polytope<Rational>, on: &[usize]) -> Vec<usize> {
    (0..p.vertices().len())
        .filter(|&i| on.iter().all(|f| p.vertex_facets()[i].contains(f)))
        .collect()
}

/// Partition of unity, linear precision and `b = w / Σ w` of exact coordinates at `x`.
fn assert_reproduces(
    p: &Polytope<Rational>,
    c: &crate::wachspress::Coordinates<Rational>,
    x: &[Rational],
) {
    let verts = p.vertices();
    let sum = c.coordinates.iter().fold(Rational::zero(), |s, b| s.add(b));
    assert_eq!(
        sum,
        Rational::one(),
        "partition of unity on {verts:?} at {x:?}"
    );
    for (k, xk) in x.iter().enumerate() {
        let s = c
            .coordinates
            .iter()
            .zip(verts)
            .fold(Rational::zero(), |s, (b, v)| s.add(&b.mul(&v[k])));
        assert_eq!(s, *xk, "linear precision on {verts:?} at {x:?}");
    }
    let total = c.weights.iter().fold(Rational::zero(), |s, w| s.add(w));
    assert!(!total.is_zero(), "weights sum to 0 on {verts:?} at {x:?}");
    for (w, b) in c.weights.iter().zip(&c.coordinates) {
        assert_eq!(w.div(&total), *b, "b = w / Σ w on {verts:?} at {x:?}");
    }
}

/// The gradients of an affine-exact set of functions: `Σ_i ∇b_i = 0` (partition of unity
/// differentiated) and `Σ_i v_i ∇b_iᵀ = I` (linear precision differentiated).
fn assert_gradients(p: &Polytope<Rational>, grads: &[Vec<Rational>], x: &[Rational]) {
    let (d, verts) = (p.dim(), p.vertices());
    assert_eq!(grads.len(), verts.len(), "one gradient per vertex");
    for a in 0..d {
        let s = grads.iter().fold(Rational::zero(), |s, g| s.add(&g[a]));
        assert!(s.is_zero(), "Σ ∇b_i ≠ 0 on {verts:?} at {x:?}");
        for b in 0..d {
            let s = grads
                .iter()
                .zip(verts)
                .fold(Rational::zero(), |s, (g, v)| s.add(&v[a].mul(&g[b])));
            let want = if a == b {
                Rational::one()
            } else {
                Rational::zero()
            };
            assert_eq!(s, want, "Σ v_i ∇b_iᵀ ≠ I on {verts:?} at {x:?}");
        }
    }
}

/// An affine chart of the face `face` of `p` chosen here (not the library's): the
/// coordinates taken in reverse order, greedily while they stay independent on the face's
/// directions, each mixed with `mix` times the next coordinate when that keeps the chart
/// injective. Returns the chart as an integer `k × d` matrix (`k` the face's dimension).
fn face_chart(p: &Polytope<Rational>, face: &[usize], mix: u8) -> Vec<Vec<i128>> {
    let d = p.dim();
    let int = |q: &Rational| -> i128 {
        // the decoded vertices are integers
        q.to_f64() as i128
    };
    let base: Vec<i128> = p.vertices()[face[0]].iter().map(int).collect();
    let dirs: Vec<Vec<i128>> = face[1..]
        .iter()
        .map(|&i| {
            p.vertices()[i]
                .iter()
                .zip(&base)
                .map(|(a, b)| int(a) - b)
                .collect()
        })
        .collect();
    let k = rank_i(&dirs);
    let image = |m: &[Vec<i128>]| -> Vec<Vec<i128>> {
        dirs.iter()
            .map(|v| m.iter().map(|row| dot_i(row, v)).collect())
            .collect()
    };
    let mut chart: Vec<Vec<i128>> = Vec::new();
    for c in (0..d).rev() {
        let mut row = vec![0; d];
        row[c] = 1;
        chart.push(row);
        if rank_i(&image(&chart)) < chart.len() {
            chart.pop();
        }
        if chart.len() == k {
            break;
        }
    }
    let mut mixed = chart.clone();
    for (j, row) in mixed.iter_mut().enumerate() {
        let c = row.iter().position(|&x| x == 1).unwrap_or(0);
        row[(c + 1) % d] += (((mix >> j) % 3) as i128) - 1;
    }
    if rank_i(&image(&mixed)) == k {
        mixed
    } else {
        chart
    }
}

/// Exact Wachspress identities at interior, boundary, vertex and arbitrary points of a
/// decoded polytope ([`decode_polytope`], [`decode_point`]), with gradients and the
/// exterior extension:
/// - the location and the smallest face agree with the slacks computed here;
/// - partition of unity, linear precision, `b = w / Σ w` (inside and, for the rational
///   extension, outside);
/// - non-negativity: `b_i > 0` exactly on the vertices of the smallest face;
/// - a vertex gets the Kronecker delta;
/// - on the boundary, the coordinates equal those of the face as a polytope of its own,
///   in a chart chosen here (`face_chart`; Wachspress coordinates are affine invariant);
/// - inside and outside, `Σ ∇b_i = 0` and `Σ v_i ∇b_iᵀ = I`;
/// - without the extension, a point outside is refused naming its first violated facet;
/// - where [`crate::wachspress::Wachspress::coordinates_fixed`] answers (interior points
///   only), numerator and denominator of every coordinate equal the exact coordinates';
/// - where [`crate::wachspress::Wachspress::coordinates_ratios`] answers (interior points
///   only), its machine-integer fractions are the exact coordinates in lowest terms.
///
/// # Panics
/// On any violated identity.
pub fn wachspress(data: &[u8]) {
    use crate::wachspress::{CoordError, Location, Options};
    use std::cmp::Ordering;
    let Some((p, rest)) = decode_polytope(data) else {
        return;
    };
    let (kind, x) = decode_point(&p, rest);
    let w = p.wachspress();
    let verts = p.vertices();
    let ell = slacks(&p, &x);
    let first_out = ell.iter().position(|s| s.sign() == Ordering::Less);
    let on: Vec<usize> = (0..ell.len()).filter(|&f| ell[f].is_zero()).collect();
    let plain = w.coordinates(&x, &Options::default());
    let opts = Options {
        gradient: true,
        extend: true,
    };
    let got = w.coordinates(&x, &opts);
    if let Some(f) = first_out {
        assert_eq!(
            kind,
            PointKind::Anywhere,
            "a decoded point outside {verts:?}: {x:?}"
        );
        assert!(
            matches!(&plain, Err(CoordError::Outside { facet, .. }) if *facet == f),
            "outside (facet {f}) but {plain:?} on {verts:?} at {x:?}"
        );
        match got {
            Err(CoordError::OnFacetHyperplane { facet, .. }) => {
                assert!(ell[facet].is_zero(), "not on facet {facet}");
                assert!(!on.is_empty());
            }
            Err(CoordError::Pole) => assert!(on.is_empty()),
            Ok(c) => {
                assert!(on.is_empty(), "on a facet hyperplane outside, got {c:?}");
                assert_eq!(c.location, Location::Exterior);
                assert_reproduces(&p, &c, &x);
                assert_gradients(&p, c.gradients.as_deref().expect("gradients"), &x);
            }
            Err(e) => panic!("{e} outside {verts:?} at {x:?}"),
        }
        return;
    }
    let c = got.unwrap_or_else(|e| panic!("{e} inside {verts:?} at {x:?}"));
    let c0 = plain.unwrap_or_else(|e| panic!("{e} inside {verts:?} at {x:?}"));
    assert_eq!(c.coordinates, c0.coordinates, "options change b at {x:?}");
    // the machine-integer route of the exact batch (`coords` text): where it answers, the
    // same numbers, each already in lowest terms (it is printed as is)
    if let Some(r) = w.coordinates_ratios(&x) {
        assert!(
            on.is_empty(),
            "coordinates_ratios answered off the interior at {x:?}"
        );
        assert_eq!(r.len(), c0.coordinates.len());
        for (k, (q, b)) in r.iter().zip(&c0.coordinates).enumerate() {
            assert!(q.denom > 0, "b_{k}: denominator 0 at {x:?}");
            assert_eq!(
                crate::scalar::gcd_u128(q.numer, q.denom),
                1,
                "b_{k} = {}/{} not in lowest terms on {verts:?} at {x:?}",
                q.numer,
                q.denom
            );
            assert_eq!(&q.to_exact::<Rational>(), b, "b_{k} on {verts:?} at {x:?}");
        }
    }
    // the fixed-width route (`coords` text beyond u128): the same numbers, numerator and
    // denominator those of the exact coordinates (so in lowest terms)
    if let Some(f) = w.coordinates_fixed(&x) {
        use crate::wide::limbs_to_int;
        assert!(
            on.is_empty(),
            "coordinates_fixed answered off the interior at {x:?}"
        );
        assert_eq!(f.len(), c0.coordinates.len());
        for (k, b) in c0.coordinates.iter().enumerate() {
            assert_eq!(
                (
                    limbs_to_int::<crate::Int>(f.numer(k)),
                    limbs_to_int::<crate::Int>(f.denom(k))
                ),
                (ExactScalar::numer(b), ExactScalar::denom(b)),
                "fixed b_{k} on {verts:?} at {x:?}"
            );
        }
    }
    assert_reproduces(&p, &c, &x);
    let face = face_of(&p, &on);
    assert_eq!(c.face, face, "smallest face on {verts:?} at {x:?}");
    for (i, b) in c.coordinates.iter().enumerate() {
        let want = if face.contains(&i) {
            Ordering::Greater
        } else {
            Ordering::Equal
        };
        assert_eq!(b.sign(), want, "b_{i} on {verts:?} at {x:?}");
    }
    let want_location = if on.is_empty() {
        Location::Interior
    } else if face.len() == 1 {
        Location::Vertex
    } else {
        Location::Boundary
    };
    assert_eq!(c.location, want_location, "location of {x:?} in {verts:?}");
    match kind {
        PointKind::Interior => assert_eq!(c.location, Location::Interior),
        PointKind::Vertex => assert_eq!(c.location, Location::Vertex),
        PointKind::Boundary => assert_ne!(c.location, Location::Interior),
        PointKind::Anywhere => {}
    }
    match c.location {
        Location::Interior => {
            assert_gradients(&p, c.gradients.as_deref().expect("gradients"), &x);
        }
        Location::Vertex => {
            // b_i = 1 at x = v_i: implied by the sign pattern and partition of unity
            assert_eq!(c.coordinates[face[0]], Rational::one());
            assert_eq!(verts[face[0]], x);
        }
        _ => {
            let chart = face_chart(&p, &face, rest.get(20).copied().unwrap_or(0));
            if chart.len() >= 2 {
                let map = |v: &[Rational]| -> Vec<Rational> {
                    chart
                        .iter()
                        .map(|row| {
                            row.iter().zip(v).fold(Rational::zero(), |s, (&a, b)| {
                                s.add(&Rational::from_i64(a as i64).mul(b))
                            })
                        })
                        .collect()
                };
                let rows: Vec<Generator<Rational>> = face
                    .iter()
                    .map(|&i| Generator::Point(map(&verts[i])))
                    .collect();
                let g = Polytope::from_generators(&rows)
                    .unwrap_or_else(|e| panic!("the face {face:?} in a chart: {e}"));
                let fc = g
                    .wachspress()
                    .coordinates(&map(&x), &Options::default())
                    .unwrap_or_else(|e| panic!("{e} in the face {face:?}"));
                assert_eq!(fc.location, Location::Interior, "x in its smallest face");
                for (pos, role) in g.input_roles().iter().enumerate() {
                    let crate::polytope::RowRole::Vertex(j) = *role else {
                        panic!("a vertex of the face is not a vertex of it: {role:?}");
                    };
                    assert_eq!(
                        c.coordinates[face[pos]], fc.coordinates[j],
                        "boundary against the face's own coordinates on {verts:?} at {x:?}"
                    );
                }
            }
        }
    }
}

/// `|got − exact| ≤ bound · |exact|`, decided exactly (`got` and `bound` are read as the
/// rationals they are).
fn within(exact: &Rational, got: f64, bound: f64) -> bool {
    let (Some(g), Some(b)) = (Rational::from_f64(got), Rational::from_f64(bound)) else {
        return false;
    };
    g.sub(exact).abs() <= b.mul(&exact.abs())
}

/// The `f64` path against the exact one on a decoded polytope and point
/// ([`decode_polytope`], [`decode_point`]).
///
/// The bound is the one [`crate::wachspress::Wachspress::coordinates_f64`] documents and
/// proves: inside, every weight and coordinate has relative error at most
/// `γ_N = N u / (1 − N u)`, `N = 4d + 2m + n + 2` (products and sums of positive terms,
/// each rounded once, plus the rounding of the slacks and of the result), returned by
/// [`crate::wachspress::Wachspress::f64_relative_error_bound`]; on the boundary the same
/// with the `d`, `m`, `n` of the smallest face, evaluated as a polytope of its own in the
/// chart the library uses (the coordinate projection onto
/// [`crate::linalg::independent_columns`] of the face's directions, vertices in order),
/// rebuilt here to read its bound; at a vertex the values are exact. The comparison with
/// the exact value is itself exact. The vertices are integers in `−3..=3`, so no value
/// leaves the range of `f64` and a refusal is a finding.
///
/// Also: the fast path and the `WideF64` route give the same numbers bit for bit (with
/// gradients), as the library promises; and scaling the polytope and the point by `2^k`
/// (`k` from a byte, `0..=127`) gives the same coordinates bit for bit, or a refusal
/// (the slacks scale by `2^k` exactly; the facet rows `(b, a)` are made primitive and
/// `a` already is, so the normals, their order and the closed-form coefficients do not
/// change; and every operation of the unbounded-exponent evaluation commutes with an
/// exact power of two). Shrinking (`k < 0`) is not such an identity: the primitive row
/// of a shrunk facet has `b = 1` and a normal scaled by a facet-dependent factor, the
/// facets may come in another order, and the products `Π ℓ_f` are then rounded in
/// another order (the campaign found a last-bit difference at `k = −56`, kept as the
/// test `f64_shrinking_is_not_bitwise_invariant`).
///
/// # Panics
/// On an error beyond the bound, a refusal, or a difference between the routes.
pub fn float(data: &[u8]) {
    use crate::wachspress::{CoordError, Location, Options};
    let Some((p, rest)) = decode_polytope(data) else {
        return;
    };
    let (_, x) = decode_point(&p, rest);
    let w = p.wachspress();
    let verts = p.vertices();
    let opts = Options::default();
    let Ok(exact) = w.coordinates(&x, &opts) else {
        return;
    };
    let float = w
        .coordinates_f64(&x, &opts)
        .unwrap_or_else(|e| panic!("{e} on {verts:?} at {x:?}"));
    assert_eq!(float.location, exact.location, "location at {x:?}");
    assert_eq!(float.face, exact.face, "face at {x:?}");
    let bound = match exact.location {
        Location::Interior => w.f64_relative_error_bound(),
        Location::Vertex => 0.0,
        _ => {
            // the smallest face as the library evaluates it (see the doc comment)
            let face = &exact.face;
            let base = &verts[face[0]];
            let dirs: Vec<Vec<Rational>> = face[1..]
                .iter()
                .map(|&i| verts[i].iter().zip(base).map(|(a, b)| a.sub(b)).collect())
                .collect();
            let cols = crate::linalg::independent_columns(&dirs);
            if cols.len() == 1 {
                // an edge: t and 1 − t, each rounded once from the exact value
                f64::EPSILON / 2.0
            } else {
                let rows: Vec<Generator<Rational>> = face
                    .iter()
                    .map(|&i| Generator::Point(cols.iter().map(|&c| verts[i][c].clone()).collect()))
                    .collect();
                let g = Polytope::from_generators(&rows).expect("the smallest face");
                g.wachspress().f64_relative_error_bound()
            }
        }
    };
    for (i, (e, f)) in exact.coordinates.iter().zip(&float.coordinates).enumerate() {
        assert!(
            within(e, *f, bound),
            "b_{i} = {f} against {} (bound {bound:e}) on {verts:?} at {x:?}",
            e.to_exact_string()
        );
    }
    if exact.location == Location::Interior {
        for (i, (e, f)) in exact.weights.iter().zip(&float.weights).enumerate() {
            assert!(
                within(e, *f, bound),
                "w_{i} = {f} against {} (bound {bound:e}) on {verts:?} at {x:?}",
                e.to_exact_string()
            );
        }
    }
    // both inside the interval enclosure (proofs/interval-inclusion.md)
    let iv = w
        .coordinates_interval(&x, &opts)
        .unwrap_or_else(|e| panic!("{e} (interval) on {verts:?} at {x:?}"));
    assert_enclosed(&iv, &exact, &[("f64", &float)], &|| {
        format!("{verts:?} at {x:?}")
    });
    // the two routes, bit for bit
    let with_grad = Options {
        gradient: true,
        extend: true,
    };
    let routes = (
        w.coordinates_f64_route(&x, &with_grad, true),
        w.coordinates_f64_route(&x, &with_grad, false),
    );
    if let (Ok((a, _)), Ok((b, _))) = &routes {
        let bits = |c: &crate::wachspress::Coordinates<f64>| -> Vec<u64> {
            c.coordinates
                .iter()
                .chain(&c.weights)
                .chain(c.gradients.iter().flatten().flatten())
                .map(|v| v.to_bits())
                .collect()
        };
        assert_eq!(
            bits(a),
            bits(b),
            "fast and wide routes on {verts:?} at {x:?}"
        );
    } else {
        assert!(
            matches!(
                routes,
                (
                    Err(CoordError::NotRepresentableInF64(_)),
                    Err(CoordError::NotRepresentableInF64(_))
                )
            ),
            "the routes disagree on refusing: {routes:?} on {verts:?} at {x:?}"
        );
    }
    // scaling by an exact power of two
    let k = (rest.get(24).copied().unwrap_or(0) % 128) as i32;
    let s = pow2(k);
    let scale = |v: &[Rational]| -> Vec<Rational> { v.iter().map(|c| c.mul(&s)).collect() };
    let rows: Vec<Generator<Rational>> = verts.iter().map(|v| Generator::Point(scale(v))).collect();
    let q = Polytope::from_generators(&rows).expect("a scaled polytope");
    let wq = q.wachspress();
    match wq.coordinates_f64(&scale(&x), &opts) {
        Ok(c) => {
            // the scaled hull may list the vertices in another order: compare per vertex
            for (vi, v) in q.vertices().iter().enumerate() {
                let j = verts
                    .iter()
                    .position(|u| scale(u) == *v)
                    .expect("a vertex of the scaled polytope");
                assert_eq!(
                    c.coordinates[vi].to_bits(),
                    float.coordinates[j].to_bits(),
                    "scaling by 2^{k} changes b_{j} on {verts:?} at {x:?}"
                );
            }
        }
        Err(CoordError::NotRepresentableInF64(_)) => {}
        Err(e) => panic!("{e} on {verts:?} scaled by 2^{k} at {x:?}"),
    }
}

fn pow2(k: i32) -> Rational {
    (0..k).fold(Rational::one(), |s, _| s.mul(&Rational::from_i64(2)))
}

/// Decodes bytes into the rays of a cone and a vector: byte 0 picks the dimension
/// `d = 2 + b % 3`, byte 1 the number of rays `1 + b % 8`, then `d` bytes per ray with
/// coordinates `b % 7 − 3`; zero rays and rays positively parallel to an earlier one are
/// dropped. The rest gives the vector: byte 0 picks an arbitrary vector (coordinates
/// `b % 9 − 4`), a positive combination of the rays on one brute-force facet (a boundary
/// vector, when the cone is pointed), of all rays, or a positive multiple of one ray.
/// Returns the dimension, the rays and the vector; `None` when the bytes run out or no
/// ray is left.
pub fn decode_cone(data: &[u8]) -> Option<(usize, Vec<Vec<i128>>, Vec<i128>)> {
    let (&head, rest) = data.split_first()?;
    let (&count, rest) = rest.split_first()?;
    let d = 2 + (head % 3) as usize;
    let m = 1 + (count % 8) as usize;
    if rest.len() < m * d {
        return None;
    }
    let (coords, tail) = rest.split_at(m * d);
    let mut rays: Vec<Vec<i128>> = Vec::new();
    for c in coords.chunks_exact(d) {
        let r: Vec<i128> = c.iter().map(|&b| (b % 7) as i128 - 3).collect();
        if r.iter().all(|&x| x == 0)
            || rays
                .iter()
                .any(|s| primitive_i(s.clone()) == primitive_i(r.clone()))
        {
            continue;
        }
        rays.push(r);
    }
    if rays.is_empty() {
        return None;
    }
    let at = |i: usize| tail.get(i).copied().unwrap_or(0);
    let combo = |which: &[usize]| -> Vec<i128> {
        (0..d)
            .map(|c| {
                which
                    .iter()
                    .map(|&j| (1 + (at(2 + j) % 5) as i128) * rays[j][c])
                    .sum()
            })
            .collect()
    };
    let v = match at(0) % 4 {
        0 => (0..d).map(|c| (at(1 + c) % 9) as i128 - 4).collect(),
        1 => {
            let facets = brute_facets(&rays);
            match facets.get(at(1) as usize % facets.len().max(1)) {
                Some(f) => {
                    let on: Vec<usize> = (0..rays.len())
                        .filter(|&j| dot_i(f, &rays[j]) == 0)
                        .collect();
                    combo(&on)
                }
                None => combo(&[0]),
            }
        }
        2 => combo(&(0..rays.len()).collect::<Vec<_>>()),
        _ => combo(&[at(1) as usize % rays.len()]),
    };
    Some((d, rays, v))
}

/// Vector coordinates in a cone of small integer rays against brute force
/// ([`decode_cone`]; the cone's facets found from every `d − 1` rays, `brute_facets`):
/// - rays spanning less than `R^d` are refused as not full-dimensional, with the span's
///   dimension; a cone whose facet normals span less than `R^d` (it contains the lines
///   orthogonal to them) is refused as not pointed, with the lineality's dimension;
/// - a zero vector, and a vector on the wrong side of a facet, are refused;
/// - otherwise `Σ μ_j r_j = ω v` exactly, `ω > 0`, `μ_j ≥ 0` with `μ_j > 0` exactly for the
///   extreme rays of the smallest face containing `v`, the location (interior iff strictly
///   inside every facet), and the two routes (polar dual; Warren's closed form) and, in
///   2D and 3D inside, the closed forms of MATH.md all give the same numbers.
///
/// # Panics
/// On any disagreement.
pub fn cone(data: &[u8]) {
    use crate::cone::{Cone, ConeError};
    use crate::wachspress::Location;
    let Some((d, rays, v)) = decode_cone(data) else {
        return;
    };
    if rays.is_empty() {
        return;
    }
    let q = |r: &[i128]| to_q(r);
    let qrays: Vec<Vec<Rational>> = rays.iter().map(|r| q(r)).collect();
    let built = Cone::from_rays(&qrays);
    let span = rank_i(&rays);
    if span < d {
        assert!(
            matches!(&built, Err(ConeError::NotFullDimensional { dim, span_dim }) if (*dim, *span_dim) == (d, span)),
            "rays of span {span} in R^{d}: {:?} on {rays:?}",
            built.as_ref().err()
        );
        return;
    }
    let facets = brute_facets(&rays);
    let normals = rank_i(&facets);
    if normals < d {
        assert!(
            matches!(&built, Err(ConeError::NotPointed { lineality_dim }) if *lineality_dim == d - normals),
            "a cone with lineality {}: {:?} on {rays:?}",
            d - normals,
            built.as_ref().err()
        );
        return;
    }
    let c = built.unwrap_or_else(|e| panic!("{e} on the pointed cone {rays:?}"));
    assert_eq!(c.rays(), &qrays[..], "the rays as given");
    let qv = q(&v);
    let routes = (c.vector_coordinates(&qv), c.vector_coordinates_warren(&qv));
    if v.iter().all(|&x| x == 0) {
        assert!(
            matches!(
                routes,
                (Err(ConeError::ZeroVector), Err(ConeError::ZeroVector))
            ),
            "the zero vector: {routes:?}"
        );
        return;
    }
    let sides: Vec<i128> = facets.iter().map(|f| dot_i(f, &v)).collect();
    if sides.iter().any(|&s| s < 0) {
        assert!(
            matches!(
                routes,
                (
                    Err(ConeError::Outside { .. }),
                    Err(ConeError::Outside { .. })
                )
            ),
            "a vector outside: {routes:?} on {rays:?}, {v:?}"
        );
        return;
    }
    let (Ok(a), Ok(b)) = routes else {
        panic!("a vector inside refused: {routes:?} on {rays:?}, {v:?}");
    };
    assert_eq!(a, b, "the two routes on {rays:?} at {v:?}");
    let lhs: Vec<Rational> = (0..d)
        .map(|k| {
            a.mu.iter()
                .zip(&qrays)
                .fold(Rational::zero(), |s, (m, r)| s.add(&m.mul(&r[k])))
        })
        .collect();
    let rhs: Vec<Rational> = qv.iter().map(|x| x.mul(&a.omega)).collect();
    assert_eq!(lhs, rhs, "Σ μ_j r_j = ω v on {rays:?} at {v:?}");
    assert!(a.omega > Rational::zero(), "ω > 0 on {rays:?} at {v:?}");
    let tight: Vec<usize> = (0..facets.len()).filter(|&k| sides[k] == 0).collect();
    let want_location = if tight.is_empty() {
        Location::Interior
    } else {
        Location::Boundary
    };
    assert_eq!(a.location, want_location, "location of {v:?} in {rays:?}");
    for (j, r) in rays.iter().enumerate() {
        let at_r: Vec<Vec<i128>> = facets
            .iter()
            .filter(|f| dot_i(f, r) == 0)
            .cloned()
            .collect();
        let extreme = rank_i(&at_r) == d - 1;
        let in_face = tight.iter().all(|&k| dot_i(&facets[k], r) == 0);
        let want = if extreme && in_face {
            std::cmp::Ordering::Greater
        } else {
            std::cmp::Ordering::Equal
        };
        assert_eq!(a.mu[j].sign(), want, "μ_{j} on {rays:?} at {v:?}");
    }
    if let Some(cf) = c
        .vector_coordinates_closed_form(&qv)
        .unwrap_or_else(|e| panic!("{e}: the closed form on {rays:?} at {v:?}"))
    {
        assert_eq!(cf, a, "the closed form on {rays:?} at {v:?}");
    }
}

/// The certified float filter of the `f64` path ([`crate::locate`]) against exact
/// rationals. The polytope and point come from [`decode_polytope`] and [`decode_point`];
/// the next byte then moves the point to a nearby double (`% 4`: 0 unchanged, 1 and 2 the
/// next double up / down in every coordinate, so within one ulp of a facet, vertex or
/// boundary point, 3 the nearest double) and, if its high bit is set, scales the polytope
/// and the point by `2^500` or `2^-500` (the bit below picks which). Asserts:
/// - a filter-decided interior has every exact slack positive, and each slack it returns
///   is bit for bit the exact slack rounded to nearest (as the exact route rounds it);
/// - a filter-decided exterior has every exact slack non-zero and one negative;
/// - `coordinates_f64` with and without the filter: the same result bit for bit (weights,
///   coordinates, ray values, gradients, location, face) or the same error, with and
///   without gradients and the exterior extension.
pub fn filter(data: &[u8]) {
    use crate::locate::{Filter, Filtered};
    use crate::scalar::WideF64;
    use crate::wachspress::Options;
    let Some((p, rest)) = decode_polytope(data) else {
        return;
    };
    let (_, mut x) = decode_point(&p, rest);
    let mode = rest.get(1 + p.vertices().len()).copied().unwrap_or(0);
    let to_f64 = |q: &Rational| Rational::from_f64(q.to_f64()).expect("finite");
    x = x
        .iter()
        .map(|q| match mode % 4 {
            1 => Rational::from_f64(q.to_f64().next_up()).expect("finite"),
            2 => Rational::from_f64(q.to_f64().next_down()).expect("finite"),
            3 => to_f64(q),
            _ => q.clone(),
        })
        .collect();
    let p = if mode & 0x80 != 0 {
        let k = if mode & 0x40 != 0 { 500 } else { -500 };
        let s = Rational::from_f64(2f64.powi(k)).expect("a power of two");
        let rows: Vec<Vec<Rational>> = p
            .vertices()
            .iter()
            .map(|v| v.iter().map(|c| c.mul(&s)).collect())
            .collect();
        x = x.iter().map(|c| c.mul(&s)).collect();
        Polytope::from_vertices(&rows).expect("a scaled polytope")
    } else {
        p
    };
    let case = format!("{:?} at {x:?}", p.vertices());
    let flt = Filter::new(p.dim(), p.facets().iter().map(|f| (&f.a[..], &f.b)))
        .unwrap_or_else(|| panic!("integer facets of a small polytope: {case}"));
    let exact = slacks(&p, &x);
    match flt.locate(&x) {
        Filtered::Interior(ell) => {
            assert_eq!(ell.len(), exact.len());
            for (l, e) in ell.iter().zip(&exact) {
                assert!(e.sign() == std::cmp::Ordering::Greater, "{case}: slack {e}");
                let rounded = WideF64::from_exact(e).to_f64();
                assert_eq!(l.to_bits(), rounded.to_bits(), "{case}: slack {e}");
            }
        }
        Filtered::Exterior => {
            assert!(exact.iter().all(|e| !e.is_zero()), "{case}");
            assert!(
                exact.iter().any(|e| e.sign() == std::cmp::Ordering::Less),
                "{case}"
            );
        }
        Filtered::Undecided => {}
    }
    let w = p.wachspress();
    for opts in [
        Options::default(),
        Options {
            gradient: true,
            extend: true,
        },
    ] {
        let with = w.coordinates_f64_located(&x, &opts, true, true);
        let without = w.coordinates_f64_located(&x, &opts, true, false);
        match (with, without) {
            (Ok((a, ra, _)), Ok((b, rb, _))) => {
                let bits = |c: &crate::wachspress::Coordinates<f64>| -> Vec<u64> {
                    c.coordinates
                        .iter()
                        .chain(&c.weights)
                        .chain(&c.ray_weights)
                        .chain(&c.ray_coordinates)
                        .chain(c.gradients.iter().flatten().flatten())
                        .map(|v| v.to_bits())
                        .collect()
                };
                assert_eq!(bits(&a), bits(&b), "{case}");
                assert_eq!(
                    (a.location, &a.face, ra),
                    (b.location, &b.face, rb),
                    "{case}"
                );
            }
            (Err(a), Err(b)) => assert_eq!(a, b, "{case}"),
            (a, b) => panic!("{case}: with the filter {a:?}, without {b:?}"),
        }
    }
}

/// Asserts that every value of `exact` lies in the matching enclosure of `iv` (weights,
/// coordinates, ray weights, ray coordinates, gradients), and every value of each `floats`
/// too; `what` names the case in the message.
fn assert_enclosed(
    iv: &crate::wachspress::Coordinates<crate::Interval>,
    exact: &crate::wachspress::Coordinates<Rational>,
    floats: &[(&str, &crate::wachspress::Coordinates<f64>)],
    what: &dyn Fn() -> String,
) {
    fn flat<T: Clone>(c: &crate::wachspress::Coordinates<T>) -> Vec<(String, T)> {
        let mut out = Vec::new();
        let mut push = |name: &str, v: &[T]| {
            for (i, x) in v.iter().enumerate() {
                out.push((format!("{name}_{i}"), x.clone()));
            }
        };
        push("w", &c.weights);
        push("b", &c.coordinates);
        push("mu", &c.ray_weights);
        push("c", &c.ray_coordinates);
        if let Some(g) = &c.gradients {
            for (i, gi) in g.iter().enumerate() {
                for (k, x) in gi.iter().enumerate() {
                    out.push((format!("grad b_{i}[{k}]"), x.clone()));
                }
            }
        }
        out
    }
    let ivs = flat(iv);
    let ex = flat(exact);
    assert_eq!(ivs.len(), ex.len(), "the same values on {}", what());
    for ((name, i), (_, e)) in ivs.iter().zip(&ex) {
        assert!(
            i.contains_exact(e),
            "exact {name} = {} outside {i} on {}",
            e.to_exact_string(),
            what()
        );
    }
    for (route, f) in floats {
        let fl = flat(f);
        assert_eq!(
            ivs.len(),
            fl.len(),
            "the same values ({route}) on {}",
            what()
        );
        for ((name, i), (_, x)) in ivs.iter().zip(&fl) {
            assert!(
                i.contains(*x),
                "{route} {name} = {x:e} outside {i} on {}",
                what()
            );
        }
    }
}

/// The interval enclosures as hard identities ([`crate::Interval`],
/// `proofs/interval-inclusion.md`), on a decoded polytope and point ([`decode_polytope`],
/// [`decode_point`]: interior, boundary, vertex or anywhere; outside with the exterior
/// extension):
/// - [`crate::wachspress::Wachspress::coordinates_interval`] succeeds exactly when the
///   exact route does, at the same location and face, and every enclosure (weights,
///   coordinates, ray values, gradients) contains the exact value and the value of the
///   `f64` path — both of its routes (plain `f64` and `WideF64`), whenever they are not
///   refused;
/// - the oracle's enclosure of a straightforward float evaluation
///   ([`crate::oracle::certified::ClosedForm`], the bands of `check --tol certified`)
///   contains, at interior and exterior points, the exact coordinates, the same sequence
///   run in `f64` (`ClosedForm<f64>`) and the `f64` path's coordinates.
///
/// No tolerance anywhere: an enclosure either contains a number or the body panics.
///
/// # Panics
/// On a value outside its enclosure, or the interval route failing where the exact one
/// does not.
pub fn interval(data: &[u8]) {
    use crate::oracle::certified::ClosedForm;
    use crate::wachspress::{Location, Options};
    let Some((p, rest)) = decode_polytope(data) else {
        return;
    };
    let (_, x) = decode_point(&p, rest);
    let w = p.wachspress();
    let verts = p.vertices();
    let what = || format!("{verts:?} at {x:?}");
    let opts = Options {
        gradient: rest.get(30).is_some_and(|b| b % 2 == 1),
        extend: true,
    };
    let exact = w.coordinates(&x, &opts);
    let iv = w.coordinates_interval(&x, &opts);
    let (exact, iv) = match (exact, iv) {
        (Ok(e), Ok(i)) => (e, i),
        (Err(a), Err(b)) => {
            assert_eq!(a, b, "the same refusal on {}", what());
            return;
        }
        (e, i) => panic!("exact {e:?} but interval {i:?} on {}", what()),
    };
    assert_eq!(iv.location, exact.location, "location on {}", what());
    assert_eq!(iv.face, exact.face, "face on {}", what());
    let fast = w.coordinates_f64_route(&x, &opts, true).ok();
    let wide = w.coordinates_f64_route(&x, &opts, false).ok();
    let mut floats = Vec::new();
    if let Some((c, _)) = &fast {
        floats.push(("f64", c));
    }
    if let Some((c, _)) = &wide {
        floats.push(("f64 (wide route)", c));
    }
    assert_enclosed(&iv, &exact, &floats, &what);
    if exact.location == Location::Interior {
        dual_and_cone_enclosed(&p, &x, &what);
    }
    // the bands of check --tol certified
    if matches!(exact.location, Location::Interior | Location::Exterior) {
        let (Ok(fi), Ok(ff)) = (
            ClosedForm::<crate::Interval>::new(&w),
            ClosedForm::<f64>::new(&w),
        ) else {
            return; // rays: not enclosed by the oracle
        };
        let Some(ei) = fi.evaluate(&x) else {
            return; // an enclosure of a slack or of Σ w contains 0: unbounded band
        };
        for (i, (b, e)) in ei.coordinates.iter().zip(&exact.coordinates).enumerate() {
            assert!(
                b.contains_exact(e),
                "oracle band: exact b_{i} = {} outside {b} on {}",
                e.to_exact_string(),
                what()
            );
            if let Some((c, _)) = &fast {
                assert!(
                    b.contains(c.coordinates[i]),
                    "oracle band: the f64 path's b_{i} = {:e} outside {b} on {}",
                    c.coordinates[i],
                    what()
                );
            }
        }
        // the same sequence in f64: a zero slack or weight sum there is also a zero in the
        // enclosure, excluded above, so it evaluates
        let ef = ff
            .evaluate(&x)
            .unwrap_or_else(|| panic!("f64 closed form undefined on {}", what()));
        for (i, (b, f)) in ei.coordinates.iter().zip(&ef.coordinates).enumerate() {
            assert!(
                b.contains(*f),
                "oracle band: its own f64 run b_{i} = {f:e} outside {b} on {}",
                what()
            );
        }
    }
}

/// The polar dual and the cone's vector coordinates of [`interval`] at an interior `x`:
/// [`crate::dual::DualPlan`] on rationals `==` [`crate::dual::polar_dual`], its enclosures
/// containing the exact and the `f64` values, its orientations those at `x`; then the
/// tangent cone of `P` at vertex 0 (rays: its edge directions) at `x − v_0` (interior) and
/// at the sum of two edge directions (a 2-face: boundary from 3D on), by
/// [`crate::cone::Cone::vector_coordinates_interval`] against the exact route.
fn dual_and_cone_enclosed(p: &Polytope<Rational>, x: &[Rational], what: &dyn Fn() -> String) {
    use crate::cone::Cone;
    use crate::dual::{polar_dual_within, DualPlan};
    use crate::polytope::EdgeEnd;
    const BUDGET: usize = 2_000;
    let in_box = |b: &crate::Interval, e: &Rational, f: f64, name: &str| {
        assert!(
            b.contains_exact(e) && b.contains(f),
            "{name}: exact {} or f64 {f:e} outside {b} on {}",
            e.to_exact_string(),
            what()
        );
    };
    let (Ok(plan), Ok(exact)) = (
        DualPlan::new_within(p, BUDGET),
        polar_dual_within(p, x, BUDGET),
    ) else {
        return; // over the budget: refused alike (the budget is counted the same way)
    };
    let g = plan.evaluate_exact(x).expect("x is interior");
    assert_eq!(g.pyramid_weights, exact.pyramid_weights, "w on {}", what());
    assert_eq!(g.area_vectors, exact.area_vectors, "A on {}", what());
    assert_eq!(g.volume, exact.volume, "volume on {}", what());
    assert_eq!(
        plan.check_orientations(x),
        Ok(Ok(())),
        "orientations on {}",
        what()
    );
    let iv = plan.evaluate_interval(x).expect("x is interior");
    let f = plan.evaluate_f64(x).expect("x is interior");
    for (i, e) in exact.pyramid_weights.iter().enumerate() {
        in_box(&iv.pyramid_weights[i], e, f.pyramid_weights[i], "w");
        for (k, a) in exact.area_vectors[i].iter().enumerate() {
            in_box(&iv.area_vectors[i][k], a, f.area_vectors[i][k], "A");
        }
    }
    for (i, e) in exact.coordinates().iter().enumerate() {
        in_box(&iv.coordinates()[i], e, f.coordinates()[i], "b");
    }
    in_box(&iv.volume, &exact.volume, f.volume, "volume");
    // the tangent cone at vertex 0
    let v0 = &p.vertices()[0];
    let dirs: Vec<Vec<Rational>> = p.vertex_neighbours()[0]
        .iter()
        .map(|e| match *e {
            EdgeEnd::Vertex(j) => p.vertices()[j]
                .iter()
                .zip(v0)
                .map(|(a, b)| a.sub(b))
                .collect(),
            EdgeEnd::Ray(r) => p.rays()[r].clone(),
        })
        .collect();
    let Ok(cone) = Cone::from_rays(&dirs) else {
        return;
    };
    let sum2: Vec<Rational> = dirs[0]
        .iter()
        .zip(&dirs[1])
        .map(|(a, b)| a.add(b))
        .collect();
    for v in [x.iter().zip(v0).map(|(a, b)| a.sub(b)).collect(), sum2] {
        let (Ok(e), Ok(i), Ok(f)) = (
            cone.vector_coordinates(&v),
            cone.vector_coordinates_interval(&v),
            cone.vector_coordinates_f64(&v),
        ) else {
            // both edges on one 2-face or not: every route refuses or accepts alike
            assert_eq!(
                cone.vector_coordinates(&v).err(),
                cone.vector_coordinates_interval(&v).err(),
                "cone refusal on {}",
                what()
            );
            continue;
        };
        assert_eq!(
            (i.location, &i.face),
            (e.location, &e.face),
            "cone on {}",
            what()
        );
        in_box(&i.omega, &e.omega, f.omega, "omega");
        for (k, m) in e.mu.iter().enumerate() {
            in_box(&i.mu[k], m, f.mu[k], "mu");
        }
    }
}
