//! The built-in corpus: named polyhedra, constructed in code, exact and deterministic.
//!
//! Each [`Case`] is an exact input — a V-representation (points and rays) or an
//! H-representation (inequalities `a·y ≤ b`) — with a note saying what it is and why it
//! is there. `polardual verify` runs every identity of [`crate::check`] on every case.
//!
//! The corpus covers, in dimensions 1 to 6: a segment and a half-line; simplices, cubes, cross-polytopes (the
//! octahedron `cross_3` and the 4-cross-polytope `cross_4` have non-simple vertices); boxes
//! with unequal rational sides; the CGAL reference pentagon; random rational polytopes up to
//! dimension 5; the cyclic polytopes `C(12, 4)` and `C(10, 6)`; the 24-cell; prisms and
//! pyramids (the square pyramid's apex is non-simple) over non-simplicial bases; point sets with redundant points (exact centres and midpoints, and pseudo-random
//! interior points from a fixed-seed LCG); H-representations with redundant and repeated
//! rows; and unbounded pointed polyhedra given by points and rays.
//!
//! Everything is small enough that the whole `verify` run takes well under a few seconds
//! in release mode.

use crate::polytope::{Generator, Inequality};
use crate::scalar::{ExactScalar, Rational, Scalar};

/// The input of a case: a V-representation or an H-representation.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CaseInput<Q> {
    /// Points and rays, in row order (cdd `.ext`).
    Generators(Vec<Generator<Q>>),
    /// Inequalities `a·y ≤ b`, in row order (cdd `.ine`).
    Inequalities(Vec<Inequality<Q>>),
}

impl<Q> CaseInput<Q> {
    /// The number of input rows.
    pub fn len(&self) -> usize {
        match self {
            CaseInput::Generators(g) => g.len(),
            CaseInput::Inequalities(h) => h.len(),
        }
    }
    /// `true` if there are no rows.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The ambient dimension, read off the first row (`None` for no rows).
    pub fn dim(&self) -> Option<usize> {
        match self {
            CaseInput::Generators(g) => g.first().map(|r| r.coords().len()),
            CaseInput::Inequalities(h) => h.first().map(|r| r.a.len()),
        }
    }
}

/// One named case of the corpus.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case<Q = Rational> {
    /// A short stable identifier, e.g. `cube_3` or `cyclic_12_4`.
    pub name: String,
    /// The exact input.
    pub input: CaseInput<Q>,
    /// What the case is and where its data come from.
    pub note: String,
}

/// The built-in corpus over the default [`Rational`] type. See [`corpus_in`].
pub fn corpus() -> Vec<Case<Rational>> {
    corpus_in::<Rational>()
}

/// The built-in corpus over any exact backend, in a fixed order.
pub fn corpus_in<Q: ExactScalar>() -> Vec<Case<Q>> {
    let mut out = Vec::new();
    for d in 2..=6 {
        out.push(v_case(
            format!("simplex_{d}"),
            simplex_points(d),
            format!("standard {d}-simplex conv(0, e_1, …, e_{d})"),
        ));
    }
    for d in 2..=6 {
        out.push(v_case(
            format!("cube_{d}"),
            cube_points(d, 1),
            format!("cube [-1,1]^{d}: all 2^{d} sign vectors"),
        ));
    }
    for d in 2..=6 {
        out.push(v_case(
            format!("cross_{d}"),
            cross_points(d),
            format!("cross-polytope conv(±e_i) in R^{d}"),
        ));
    }
    out.push(v_case(
        "tetrahedron_alt".into(),
        to_points(ipts(&[
            &[1, 1, 1],
            &[1, -1, -1],
            &[-1, 1, -1],
            &[-1, -1, 1],
        ])),
        "regular tetrahedron of alternate cube vertices; MATH.md's CdV reference: every entry 1/2"
            .into(),
    ));
    out.push(v_case(
        "cyclic_12_4".into(),
        cyclic_points(12, 4),
        "cyclic polytope C(12,4): moment curve (t, t², t³, t⁴), t = 1..12; 54 facets by Gale's evenness".into(),
    ));
    out.push(v_case(
        "cyclic_10_6".into(),
        cyclic_points(10, 6),
        "cyclic polytope C(10,6): moment curve (t, …, t⁶), t = 1..10; 50 facets by Gale's evenness"
            .into(),
    ));
    out.push(v_case(
        "cell_24".into(),
        cell24_points(),
        "24-cell: the 24 permutations of (±1, ±1, 0, 0); 24 octahedral facets".into(),
    ));
    out.push(v_case(
        "prism_triangle".into(),
        product_points(&ipts(&[&[0, 0], &[1, 0], &[0, 1]]), &ipts(&[&[0], &[1]])),
        "triangle × segment: conv(0, e_1, e_2) × [0, 1]".into(),
    ));
    out.push(v_case(
        "prism_pentagon".into(),
        product_points(&pentagon(), &ipts(&[&[-1], &[1]])),
        "pentagon × segment: the integer pentagon (0,0),(2,0),(3,2),(1,3),(-1,2) × [-1, 1]".into(),
    ));
    out.push(v_case(
        "prism_square_triangle".into(),
        product_points(&cube_raw(2, 1), &ipts(&[&[0, 0], &[1, 0], &[0, 1]])),
        "square × triangle in R^4: [-1,1]² × conv(0, e_1, e_2); 12 vertices, 7 facets".into(),
    ));
    out.push(v_case(
        "pyramid_square".into(),
        pyramid_points(cube_raw(2, 1)),
        "square pyramid: [-1,1]² × {0} and apex e_3".into(),
    ));
    out.push(v_case(
        "pyramid_cube_4".into(),
        pyramid_points(cube_raw(3, 1)),
        "pyramid over the 3-cube: [-1,1]³ × {0} and apex e_4".into(),
    ));
    out.push(v_case(
        "pyramid_octahedron_4".into(),
        pyramid_points(cross_raw(3)),
        "pyramid over the octahedron: conv(±e_i) × {0} in R^4 and apex e_4 (8 facets at the apex)"
            .into(),
    ));
    out.push(v_case(
        "cube_3_redundant".into(),
        cube_with_redundant(),
        "[-1,1]³ with its body centre, 6 face centres and 12 edge midpoints, interleaved with the 8 vertices".into(),
    ));
    out.push(v_case(
        "simplex_4_random_interior".into(),
        simplex_random_interior(4, 24, 0x5eed_0001),
        "standard 4-simplex and 24 interior points Σ w_i v_i / Σ w_i, w_i ∈ 1..=9 from a fixed-seed LCG"
            .into(),
    ));
    out.push(v_case(
        "cloud_3".into(),
        random_cloud(3, 40, 6, 1, 0x5eed_0002),
        "40 pseudo-random integer points in [-6,6]³ (fixed-seed LCG, duplicates dropped)".into(),
    ));
    out.push(v_case(
        "cloud_3_rational".into(),
        random_cloud(3, 40, 20, 7, 0x5eed_0007),
        "40 pseudo-random points with coordinates p/7, |p| ≤ 20 (fixed-seed LCG, duplicates dropped): a random rational 3-polytope"
            .into(),
    ));
    out.push(v_case(
        "cloud_2_rational".into(),
        random_cloud(2, 30, 12, 5, 0x5eed_0003),
        "30 pseudo-random points with coordinates p/5, |p| ≤ 12 (fixed-seed LCG, duplicates dropped)"
            .into(),
    ));
    out.push(v_case(
        "cloud_4".into(),
        random_cloud(4, 30, 5, 1, 0x5eed_0004),
        "30 pseudo-random integer points in [-5,5]⁴ (fixed-seed LCG, duplicates dropped)".into(),
    ));
    out.push(v_case(
        "pentagon_cgal".into(),
        vec![
            qpoint(&[(0, 1), (0, 1)]),
            qpoint(&[(1, 1), (0, 1)]),
            qpoint(&[(5, 4), (3, 4)]),
            qpoint(&[(1, 2), (3, 2)]),
            qpoint(&[(-1, 4), (3, 4)]),
        ],
        "the pentagon of CGAL's Barycentric_coordinates_2 documentation and tests: (0,0), (1,0), (5/4,3/4), (1/2,3/2), (−1/4,3/4)".into(),
    ));
    out.push(v_case(
        "box_3_rational".into(),
        box_points(&[(-1, 2), (0, 1), (1, 3)], &[(3, 4), (5, 3), (2, 1)]),
        "box [−1/2, 3/4] × [0, 5/3] × [1/3, 2]: unequal rational sides".into(),
    ));
    out.push(h_case(
        "box_4_rational_h".into(),
        box_h(
            &[(-2, 3), (1, 1), (-3, 1), (0, 1)],
            &[(1, 5), (7, 2), (-1, 4), (1, 7)],
        ),
        "box [−2/3, 1/5] × [1, 7/2] × [−3, −1/4] × [0, 1/7] by its 8 inequalities".into(),
    ));
    out.push(v_case(
        "simplex_5_rational".into(),
        random_cloud(5, 6, 9, 4, 0x5eed_0005),
        "a 5-simplex with pseudo-random vertices p/4, |p| ≤ 9 (fixed-seed LCG)".into(),
    ));
    out.push(v_case(
        "cloud_5_rational".into(),
        random_cloud(5, 11, 6, 3, 0x5eed_0006),
        "11 pseudo-random points in R^5 with coordinates p/3, |p| ≤ 6 (fixed-seed LCG, duplicates dropped)".into(),
    ));
    out.push(h_case(
        "cube_3_h_redundant".into(),
        cube_h_redundant(),
        "[-1,1]³ by inequalities, with a repeated row, a scaled repeat (2x ≤ 2), a strictly redundant row and a weakly redundant one (x+y+z ≤ 3, tight at one vertex)".into(),
    ));
    out.push(h_case(
        "simplex_4_h".into(),
        simplex_h(4),
        "standard 4-simplex by inequalities: −x_i ≤ 0 and Σ x_i ≤ 1".into(),
    ));
    out.push(h_case(
        "orthant_3_h".into(),
        (0..3)
            .map(|i| ineq(&neg_unit(3, i), 0))
            .collect::<Vec<Inequality<Q>>>(),
        "positive orthant of R³ by inequalities −x_i ≤ 0: unbounded, one vertex, three rays".into(),
    ));
    out.push(v_case(
        "orthant_3".into(),
        (0..3).map(|i| ray(&unit(3, i))).collect(),
        "positive orthant of R³ as rays e_1, e_2, e_3 only: a cone with apex 0".into(),
    ));
    out.push(v_case(
        "parabola_2".into(),
        parabola(),
        "the region y ≥ x² sampled: points (t, t²), t = -3..3, and the ray (0, 1)".into(),
    ));
    out.push(v_case(
        "triangle_times_ray".into(),
        vec![
            point(&[0, 0, 0]),
            point(&[1, 0, 0]),
            point(&[0, 1, 0]),
            ray(&[0, 0, 1]),
        ],
        "triangle × ray in R³: conv(0, e_1, e_2) + cone(e_3)".into(),
    ));
    out.push(v_case(
        "segment_1".into(),
        vec![
            qpoint(&[(5, 2)]),
            qpoint(&[(1, 3)]),
            qpoint(&[(-2, 3)]),
            point(&[0]),
        ],
        "the segment [−2/3, 5/2] in R¹ (dimension 1): points 5/2, 1/3 (redundant), −2/3, 0 (redundant); coordinates are the linear interpolation".into(),
    ));
    out.push(h_case(
        "half_line_1_h".into(),
        vec![
            Inequality {
                a: vq(&[-3]),
                b: Q::from_i64(-1),
            },
            ineq(&[-1], 2),
        ],
        "the half-line y ≥ 1/3 in R¹ by −3y ≤ −1 and the redundant −y ≤ 2: one vertex, one ray"
            .into(),
    ));
    out.push(v_case(
        "cone_square_apex_111".into(),
        vec![
            ray(&[1, 0, 1]),
            point(&[1, 1, 1]),
            ray(&[0, 1, 1]),
            ray(&[0, 0, 2]),
            ray(&[-1, 0, 1]),
            ray(&[0, -1, 1]),
        ],
        "translated cone over a square with apex (1,1,1): rays (±1,0,1), (0,±1,1), and a redundant interior ray (0,0,2)".into(),
    ));
    out
}

/// A V-case.
fn v_case<Q>(name: String, rows: Vec<Generator<Q>>, note: String) -> Case<Q> {
    Case {
        name,
        input: CaseInput::Generators(rows),
        note,
    }
}

/// An H-case.
fn h_case<Q>(name: String, rows: Vec<Inequality<Q>>, note: String) -> Case<Q> {
    Case {
        name,
        input: CaseInput::Inequalities(rows),
        note,
    }
}

fn vq<Q: Scalar>(v: &[i64]) -> Vec<Q> {
    v.iter().map(|&x| Q::from_i64(x)).collect()
}

fn point<Q: Scalar>(v: &[i64]) -> Generator<Q> {
    Generator::Point(vq(v))
}

fn ray<Q: Scalar>(v: &[i64]) -> Generator<Q> {
    Generator::Ray(vq(v))
}

fn qpoint<Q: Scalar>(v: &[(i64, i64)]) -> Generator<Q> {
    Generator::Point(v.iter().map(|&(p, q)| Q::from_ratio(p, q)).collect())
}

/// The `2^d` corners of the box `Π_k [lo_k, hi_k]` (bounds as `(p, q)` = `p/q`), in the
/// lexicographic order of [`cube_raw`].
fn box_points<Q: Scalar>(lo: &[(i64, i64)], hi: &[(i64, i64)]) -> Vec<Generator<Q>> {
    cube_raw(lo.len(), 1)
        .iter()
        .map(|s| {
            Generator::Point(
                s.iter()
                    .enumerate()
                    .map(|(k, &e)| {
                        let (p, q) = if e > 0 { hi[k] } else { lo[k] };
                        Q::from_ratio(p, q)
                    })
                    .collect(),
            )
        })
        .collect()
}

/// The box `Π_k [lo_k, hi_k]` by inequalities `x_k ≤ hi_k`, `−x_k ≤ −lo_k`.
fn box_h<Q: Scalar>(lo: &[(i64, i64)], hi: &[(i64, i64)]) -> Vec<Inequality<Q>> {
    let d = lo.len();
    let mut rows = Vec::new();
    for k in 0..d {
        rows.push(Inequality {
            a: vq(&unit(d, k)),
            b: Q::from_ratio(hi[k].0, hi[k].1),
        });
        rows.push(Inequality {
            a: vq(&neg_unit(d, k)),
            b: Q::from_ratio(-lo[k].0, lo[k].1),
        });
    }
    rows
}

fn ineq<Q: Scalar>(a: &[i64], b: i64) -> Inequality<Q> {
    Inequality {
        a: vq(a),
        b: Q::from_i64(b),
    }
}

fn unit(d: usize, i: usize) -> Vec<i64> {
    let mut v = vec![0; d];
    v[i] = 1;
    v
}

fn neg_unit(d: usize, i: usize) -> Vec<i64> {
    let mut v = vec![0; d];
    v[i] = -1;
    v
}

fn ipts(rows: &[&[i64]]) -> Vec<Vec<i64>> {
    rows.iter().map(|r| r.to_vec()).collect()
}

fn to_points<Q: Scalar>(rows: Vec<Vec<i64>>) -> Vec<Generator<Q>> {
    rows.iter().map(|r| point(r)).collect()
}

fn simplex_points<Q: Scalar>(d: usize) -> Vec<Generator<Q>> {
    let mut rows = vec![vec![0; d]];
    rows.extend((0..d).map(|i| unit(d, i)));
    to_points(rows)
}

/// All sign vectors `(±s, …, ±s)` in lexicographic order of the signs.
fn cube_raw(d: usize, s: i64) -> Vec<Vec<i64>> {
    (0..1u32 << d)
        .map(|m| {
            (0..d)
                .map(|i| if m >> (d - 1 - i) & 1 == 1 { s } else { -s })
                .collect()
        })
        .collect()
}

fn cube_points<Q: Scalar>(d: usize, s: i64) -> Vec<Generator<Q>> {
    to_points(cube_raw(d, s))
}

fn cross_raw(d: usize) -> Vec<Vec<i64>> {
    (0..d).flat_map(|i| [unit(d, i), neg_unit(d, i)]).collect()
}

fn cross_points<Q: Scalar>(d: usize) -> Vec<Generator<Q>> {
    to_points(cross_raw(d))
}

/// Points of the moment curve `(t, t², …, t^d)`, `t = 1..=n`.
fn cyclic_points<Q: Scalar>(n: i64, d: u32) -> Vec<Generator<Q>> {
    to_points(
        (1..=n)
            .map(|t| (1..=d).map(|k| t.pow(k)).collect())
            .collect(),
    )
}

/// The 24 permutations of `(±1, ±1, 0, 0)`.
fn cell24_points<Q: Scalar>() -> Vec<Generator<Q>> {
    let mut rows = Vec::new();
    for i in 0..4 {
        for j in i + 1..4 {
            for (si, sj) in [(1, 1), (1, -1), (-1, 1), (-1, -1)] {
                let mut v = vec![0; 4];
                v[i] = si;
                v[j] = sj;
                rows.push(v);
            }
        }
    }
    to_points(rows)
}

/// A convex integer pentagon (counter-clockwise).
fn pentagon() -> Vec<Vec<i64>> {
    ipts(&[&[0, 0], &[2, 0], &[3, 2], &[1, 3], &[-1, 2]])
}

/// The Cartesian product of two point lists.
fn product_points<Q: Scalar>(a: &[Vec<i64>], b: &[Vec<i64>]) -> Vec<Generator<Q>> {
    let mut rows = Vec::new();
    for x in a {
        for y in b {
            let mut v = x.clone();
            v.extend_from_slice(y);
            rows.push(v);
        }
    }
    to_points(rows)
}

/// `base × {0}` and the apex `e_{d+1}`.
fn pyramid_points<Q: Scalar>(base: Vec<Vec<i64>>) -> Vec<Generator<Q>> {
    let d = base.first().map_or(0, Vec::len) + 1;
    let mut rows: Vec<Vec<i64>> = base
        .into_iter()
        .map(|mut v| {
            v.push(0);
            v
        })
        .collect();
    rows.push(unit(d, d - 1));
    to_points(rows)
}

/// `[-1,1]³` with body centre, face centres and edge midpoints (the 3×3×3 grid), the
/// vertices interleaved with the redundant points.
fn cube_with_redundant<Q: Scalar>() -> Vec<Generator<Q>> {
    // body centre first, so that vertex rows are not a prefix
    let mut rows: Vec<Vec<i64>> = vec![vec![0, 0, 0]];
    let verts = cube_raw(3, 1);
    // face centres ±e_i
    let faces = cross_raw(3);
    // edge midpoints: one coordinate 0, the others ±1
    let mut mids = Vec::new();
    for i in 0..3 {
        for mut v in cube_raw(2, 1) {
            v.insert(i, 0);
            mids.push(v);
        }
    }
    for (k, v) in verts.iter().enumerate() {
        rows.push(v.clone());
        if let Some(f) = faces.get(k) {
            rows.push(f.clone());
        }
        // midpoints k and k + 8: all 12 are emitted over k = 0..8
        rows.extend(mids.iter().skip(k).step_by(8).cloned());
    }
    to_points(rows)
}

/// A tiny deterministic linear congruential generator (Knuth's MMIX constants); only the
/// high bits are used.
#[derive(Clone, Debug)]
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        self.0 >> 33
    }
    /// Uniform-ish in `lo..=hi`.
    fn range(&mut self, lo: i64, hi: i64) -> i64 {
        let span = (hi - lo + 1) as u64;
        lo + (self.next() % span) as i64
    }
}

/// The standard `d`-simplex followed by `n` distinct interior points.
fn simplex_random_interior<Q: Scalar>(d: usize, n: usize, seed: u64) -> Vec<Generator<Q>> {
    let mut rows: Vec<Vec<Q>> = simplex_points::<Q>(d)
        .into_iter()
        .map(|g| g.coords().to_vec())
        .collect();
    let mut rng = Lcg(seed);
    let mut added = 0;
    let mut tries = 0;
    while added < n && tries < 100 * n {
        tries += 1;
        // weights of 0, e_1, …, e_d, all positive: a strictly interior point
        let w: Vec<i64> = (0..=d).map(|_| rng.range(1, 9)).collect();
        let total: i64 = w.iter().sum();
        let v: Vec<Q> = w[1..].iter().map(|&x| Q::from_ratio(x, total)).collect();
        if !rows.contains(&v) {
            rows.push(v);
            added += 1;
        }
    }
    rows.into_iter().map(Generator::Point).collect()
}

/// `n` distinct points with coordinates `p / den`, `|p| ≤ m`.
fn random_cloud<Q: Scalar>(d: usize, n: usize, m: i64, den: i64, seed: u64) -> Vec<Generator<Q>> {
    let mut rng = Lcg(seed);
    let mut raw: Vec<Vec<i64>> = Vec::new();
    let mut tries = 0;
    while raw.len() < n && tries < 100 * n {
        tries += 1;
        let v: Vec<i64> = (0..d).map(|_| rng.range(-m, m)).collect();
        if !raw.contains(&v) {
            raw.push(v);
        }
    }
    raw.iter()
        .map(|v| Generator::Point(v.iter().map(|&p| Q::from_ratio(p, den)).collect()))
        .collect()
}

/// `[-1,1]³` by inequalities with a repeated, a scaled repeated, a strictly redundant and
/// a weakly redundant row.
fn cube_h_redundant<Q: Scalar>() -> Vec<Inequality<Q>> {
    let mut rows = Vec::new();
    rows.push(ineq(&[1, 1, 0], 5)); // strictly redundant, first row
    for i in 0..3 {
        rows.push(ineq(&unit(3, i), 1));
        rows.push(ineq(&neg_unit(3, i), 1));
    }
    rows.push(ineq(&[1, 0, 0], 1)); // exact repeat of row 1
    rows.push(ineq(&[0, 2, 0], 2)); // scaled repeat of y ≤ 1
    rows.push(ineq(&[1, 1, 1], 3)); // weakly redundant: tight only at (1,1,1)
    rows
}

/// The standard simplex by inequalities.
fn simplex_h<Q: Scalar>(d: usize) -> Vec<Inequality<Q>> {
    let mut rows: Vec<Inequality<Q>> = (0..d).map(|i| ineq(&neg_unit(d, i), 0)).collect();
    rows.push(ineq(&vec![1; d], 1));
    rows
}

/// Points `(t, t²)`, `t = -3..=3`, and the ray `(0, 1)`.
fn parabola<Q: Scalar>() -> Vec<Generator<Q>> {
    let mut rows: Vec<Generator<Q>> = (-3..=3).map(|t| point(&[t, t * t])).collect();
    rows.insert(3, ray(&[0, 1]));
    rows
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_inputs_nonempty() {
        let c = corpus();
        let mut names: Vec<&str> = c.iter().map(|c| c.name.as_str()).collect();
        names.sort();
        let n = names.len();
        names.dedup();
        assert_eq!(names.len(), n);
        assert!(c.iter().all(|c| !c.input.is_empty()));
    }

    #[test]
    fn deterministic() {
        assert_eq!(corpus(), corpus());
    }

    #[test]
    fn redundant_cube_has_27_distinct_points() {
        let c = corpus();
        let cube = c.iter().find(|c| c.name == "cube_3_redundant").unwrap();
        let CaseInput::Generators(rows) = &cube.input else {
            panic!("V input expected")
        };
        // 8 vertices + 1 centre + 6 face centres + 12 edge midpoints (the 3×3×3 grid)
        assert_eq!(rows.len(), 27);
        for (i, r) in rows.iter().enumerate() {
            assert!(rows[..i].iter().all(|s| s != r), "row {i} repeated");
        }
    }
}
