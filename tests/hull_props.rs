//! Property tests of the exact hull (`Polytope`) against independent brute-force oracles.
//!
//! The oracle (module `oracle` below) shares no code with the library: it works on
//! homogeneous integer vectors in `i128` with *checked* arithmetic (an overflow panics, it
//! never wraps), computes determinants by Laplace expansion and ranks by its own
//! gcd-normalised integer elimination (on big integers, borrowing only their arithmetic), and finds extreme rays of a pointed cone
//! `{x : A x ≥ 0} ⊂ R^D` by enumerating every `(D−1)`-subset of rows. Applied to the
//! homogenised generators `(1, v)`, `(0, r)` this gives the facets of a polyhedron (a facet
//! hyperplane is spanned by `d` affinely independent generators with all generators on
//! one side); applied to homogenised inequalities `(b, −a)` it gives the vertices.
//!
//! Extreme generators are decided from the *definition*: a generator `g` is extreme iff
//! `g ∉ cone(G ∖ {g})`, decided by the brute-force facets of `cone(G ∖ {g})` (or `g` is
//! outside the span of the others). The oracle cross-checks that against the facet
//! characterisation (a point is a vertex iff the facets through it have normals of rank
//! `d`; a ray is extreme iff the facets parallel to it have normals of rank `d − 1`).
//!
//! The strategies come from `polardual::strategies` with feature `proptest`; without the
//! feature the same file is compiled into this test by path, so the properties also run
//! under plain `cargo test --release`.
//!
//! Case counts: the default of each property is given in its `proptest_config`; the
//! environment variable `PROPTEST_CASES` overrides all of them.

#[cfg(not(feature = "proptest"))]
use polardual::linalg;
use polardual::polytope::{EdgeEnd, RowRole};
#[cfg(feature = "proptest")]
use polardual::strategies;
use polardual::{ExactScalar, Generator, Inequality, Polytope, PolytopeError, Rational, Scalar};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use std::collections::{BTreeMap, BTreeSet};

#[cfg(not(feature = "proptest"))]
#[allow(dead_code)]
#[path = "../src/strategies.rs"]
mod strategies;

use strategies::{
    coplanar_heavy_point_set, integer_point_set, max_generators, pointed_cone,
    polytope_with_interior_point, rational_point_set, unbounded_generators,
};

/// The config of a property: `cases` cases unless `PROPTEST_CASES` says otherwise;
/// failures are persisted to `proptest-regressions/hull_props.txt`.
fn config(cases: u32) -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases);
    ProptestConfig {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "proptest-regressions/hull_props.txt",
        ))),
        ..ProptestConfig::default()
    }
}

/// Exact integer oracle, independent of the library.
mod oracle {
    pub type V = Vec<i128>;

    fn mul(a: i128, b: i128) -> i128 {
        a.checked_mul(b).expect("oracle overflow (mul)")
    }
    fn add(a: i128, b: i128) -> i128 {
        a.checked_add(b).expect("oracle overflow (add)")
    }

    pub fn gcd(a: i128, b: i128) -> i128 {
        let (mut a, mut b) = (a.abs(), b.abs());
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    }

    /// Divides by the gcd of the entries (the zero vector is returned unchanged).
    pub fn primitive(mut v: V) -> V {
        let g = v.iter().fold(0, |g, &x| gcd(g, x));
        if g > 1 {
            for x in &mut v {
                *x /= g;
            }
        }
        v
    }

    pub fn dot(a: &[i128], b: &[i128]) -> i128 {
        a.iter().zip(b).fold(0, |s, (&x, &y)| add(s, mul(x, y)))
    }

    pub fn neg(v: &[i128]) -> V {
        v.iter().map(|x| -x).collect()
    }

    /// Determinant by Laplace expansion along the first row.
    pub fn det(m: &[V]) -> i128 {
        match m.len() {
            0 => 1,
            1 => m[0][0],
            2 => add(mul(m[0][0], m[1][1]), -mul(m[0][1], m[1][0])),
            n => {
                let mut s = 0;
                for j in 0..n {
                    if m[0][j] == 0 {
                        continue;
                    }
                    let minor: Vec<V> = m[1..]
                        .iter()
                        .map(|r| {
                            r.iter()
                                .enumerate()
                                .filter(|&(k, _)| k != j)
                                .map(|(_, &x)| x)
                                .collect()
                        })
                        .collect();
                    let t = mul(m[0][j], det(&minor));
                    s = if j % 2 == 0 { add(s, t) } else { add(s, -t) };
                }
                s
            }
        }
    }

    /// The vector `c` with `det[rows; y] = c·y` (expansion along the last row).
    pub fn cofactor(rows: &[&V]) -> V {
        let n = rows.len() + 1;
        (0..n)
            .map(|k| {
                let minor: Vec<V> = rows
                    .iter()
                    .map(|r| {
                        r.iter()
                            .enumerate()
                            .filter(|&(j, _)| j != k)
                            .map(|(_, &x)| x)
                            .collect()
                    })
                    .collect();
                let d = det(&minor);
                if (n - 1 + k).is_multiple_of(2) {
                    d
                } else {
                    -d
                }
            })
            .collect()
    }

    /// Rank by integer elimination `r_i ← p·r_i − q·r_piv`, each row kept primitive. In
    /// big integers (`polardual::Int`, only its arithmetic is used): ranks of facet
    /// normals of rational point sets overflow `i128` under this elimination.
    pub fn rank(rows: &[V]) -> usize {
        rank_small(rows).unwrap_or_else(|| rank_big(rows))
    }

    /// The same elimination in `i128`; `None` on overflow.
    fn rank_small(rows: &[V]) -> Option<usize> {
        let mut m: Vec<V> = rows.to_vec();
        let cols = m.first().map_or(0, Vec::len);
        let mut r = 0;
        for c in 0..cols {
            let Some(p) = (r..m.len()).find(|&i| m[i][c] != 0) else {
                continue;
            };
            m.swap(p, r);
            for i in r + 1..m.len() {
                if m[i][c] != 0 {
                    let (a, b) = (m[r][c], m[i][c]);
                    let row: Option<V> = (0..cols)
                        .map(|k| a.checked_mul(m[i][k])?.checked_sub(b.checked_mul(m[r][k])?))
                        .collect();
                    m[i] = primitive(row?);
                }
            }
            r += 1;
        }
        Some(r)
    }

    fn rank_big(rows: &[V]) -> usize {
        use polardual::{ExactInt, Int};
        let big = |x: &i128| Int::parse_decimal(&x.to_string()).expect("an integer");
        let mut m: Vec<Vec<Int>> = rows.iter().map(|r| r.iter().map(big).collect()).collect();
        let cols = m.first().map_or(0, Vec::len);
        let mut r = 0;
        for c in 0..cols {
            let Some(p) = (r..m.len()).find(|&i| !m[i][c].is_zero()) else {
                continue;
            };
            m.swap(p, r);
            for i in r + 1..m.len() {
                if !m[i][c].is_zero() {
                    let (a, b) = (m[r][c].clone(), m[i][c].clone());
                    let mut row: Vec<Int> = (0..cols)
                        .map(|k| a.mul(&m[i][k]).sub(&b.mul(&m[r][k])))
                        .collect();
                    let g = row.iter().fold(Int::zero(), |g, x| g.gcd(x));
                    if !g.is_zero() {
                        row = row.iter().map(|x| x.div_exact(&g)).collect();
                    }
                    m[i] = row;
                }
            }
            r += 1;
        }
        r
    }

    /// Calls `f` on every `k`-subset of `0..n` (ascending index lists).
    pub fn for_each_subset(n: usize, k: usize, f: &mut impl FnMut(&[usize])) {
        fn rec(
            start: usize,
            n: usize,
            k: usize,
            cur: &mut Vec<usize>,
            f: &mut impl FnMut(&[usize]),
        ) {
            if cur.len() == k {
                f(cur);
                return;
            }
            for i in start..n {
                if n - i < k - cur.len() {
                    break;
                }
                cur.push(i);
                rec(i + 1, n, k, cur, f);
                cur.pop();
            }
        }
        rec(0, n, k, &mut Vec::with_capacity(k), f);
    }

    /// The extreme rays (primitive) of `{x : a_i·x ≥ 0 ∀i}`; the rows must have rank `D`
    /// (so the cone is pointed). Every extreme ray is tight on `D − 1` independent rows,
    /// whose cofactor vector is ± the ray: enumerate all `(D−1)`-subsets.
    pub fn extreme_rays(a: &[V]) -> std::collections::BTreeSet<V> {
        let dd = a[0].len();
        assert_eq!(rank(a), dd, "oracle: extreme_rays needs rank D");
        let mut out = std::collections::BTreeSet::new();
        for_each_subset(a.len(), dd - 1, &mut |s| {
            let rows: Vec<&V> = s.iter().map(|&i| &a[i]).collect();
            let c = cofactor(&rows);
            if c.iter().all(|&x| x == 0) {
                return;
            }
            let vals: Vec<i128> = a.iter().map(|r| dot(r, &c)).collect();
            if vals.iter().all(|&v| v >= 0) {
                out.insert(primitive(c));
            } else if vals.iter().all(|&v| v <= 0) {
                out.insert(primitive(neg(&c)));
            }
        });
        out
    }

    /// `g ∈ cone(others)`, given that `others ∪ {g}` spans `R^D`.
    pub fn in_cone(g: &V, others: &[V]) -> bool {
        let dd = g.len();
        if others.is_empty() || rank(others) < dd {
            // g is outside span(others), since together they span R^D
            return false;
        }
        extreme_rays(others).iter().all(|h| dot(h, g) >= 0)
    }
}

use oracle::V;

// ---------- conversions between the library's rationals and oracle integers ----------

fn int(x: &impl ExactScalar) -> i128 {
    assert!(x.is_integer(), "expected an integer, got {x}");
    x.numer().to_string().parse().expect("fits in i128")
}
fn ratio(x: &Rational) -> (i128, i128) {
    (
        x.numer().to_string().parse().unwrap(),
        x.denom().to_string().parse().unwrap(),
    )
}
fn q(n: i64) -> Rational {
    Rational::from_i64(n)
}
fn qr(p: i64, d: i64) -> Rational {
    Rational::from_ratio(p, d)
}

/// The primitive integer vector `(t, t·v)` (`t > 0`) of a point, or `(0, L·r)` of a ray.
fn hom(t: i128, v: &[Rational]) -> V {
    let l = v.iter().fold(1i128, |l, x| {
        let d = ratio(x).1;
        l / oracle::gcd(l, d) * d
    });
    let mut out = vec![t * l];
    out.extend(v.iter().map(|x| {
        let (n, d) = ratio(x);
        n * (l / d)
    }));
    oracle::primitive(out)
}
fn hom_point(v: &[Rational]) -> V {
    hom(1, v)
}
fn hom_ray(r: &[Rational]) -> V {
    hom(0, r)
}
fn hom_gen(g: &Generator<Rational>) -> V {
    match g {
        Generator::Point(v) => hom_point(v),
        Generator::Ray(r) => hom_ray(r),
    }
}
/// A facet `a·y ≤ b` as the oracle's dual vector `h = (b, −a)` (`h·(1, v) ≥ 0`).
fn hom_facet(f: &Inequality<Rational>) -> V {
    let mut h = vec![int(&f.b)];
    h.extend(f.a.iter().map(|x| -int(x)));
    h
}
/// `(b, a)` of a dual vector `h = (b, −a)`.
fn b_a(h: &V) -> V {
    let mut v = vec![h[0]];
    v.extend(h[1..].iter().map(|x| -x));
    v
}
fn points(rows: &[Vec<Rational>]) -> Vec<Generator<Rational>> {
    rows.iter().cloned().map(Generator::Point).collect()
}

// ---------------------------------- the hull oracle ----------------------------------

/// The brute-force description of `conv(points) + cone(rays)` (apex 0 for rays only).
struct Hull {
    d: usize,
    /// Homogeneous generators: the input rows, then the synthetic apex if rays only.
    gens: Vec<V>,
    is_ray: Vec<bool>,
    /// Facets as `h = (b, −a)`, primitive; the face at infinity `(1, 0…0)` removed.
    facets: BTreeSet<V>,
    /// Extreme generators (vertices and extreme rays), by generator index.
    extreme: Vec<bool>,
}

fn hull_oracle(rows: &[Generator<Rational>]) -> Hull {
    let d = rows[0].coords().len();
    let mut gens: Vec<V> = rows.iter().map(hom_gen).collect();
    let mut is_ray: Vec<bool> = rows.iter().map(Generator::is_ray).collect();
    if is_ray.iter().all(|&r| r) {
        let mut apex = vec![0; d + 1];
        apex[0] = 1;
        gens.push(apex);
        is_ray.push(false);
    }
    let facets: BTreeSet<V> = oracle::extreme_rays(&gens)
        .into_iter()
        .filter(|h| h[1..].iter().any(|&x| x != 0))
        .collect();
    let extreme: Vec<bool> = (0..gens.len())
        .map(|k| {
            let others: Vec<V> = (0..gens.len())
                .filter(|&j| j != k)
                .map(|j| gens[j].clone())
                .collect();
            !oracle::in_cone(&gens[k], &others)
        })
        .collect();
    // self-check of the oracle: the definition agrees with the facet characterisation
    for (k, g) in gens.iter().enumerate() {
        let normals: Vec<V> = facets
            .iter()
            .filter(|h| oracle::dot(h, g) == 0)
            .map(|h| h[1..].to_vec())
            .collect();
        let need = if is_ray[k] { d - 1 } else { d };
        assert_eq!(
            extreme[k],
            oracle::rank(&normals) == need,
            "oracle self-check failed for generator {k}"
        );
    }
    Hull {
        d,
        gens,
        is_ray,
        facets,
        extreme,
    }
}

/// All non-empty proper faces as generator sets (bit `i` = library generator `i`:
/// vertices first, then rays), with their dimension: the closure of the facets under
/// intersection, dropping ray-only sets (geometrically empty), dimension = rank − 1 of the
/// homogeneous generators in the face.
fn face_oracle(gens: &[V], facets: &[V], nv: usize) -> BTreeMap<usize, BTreeSet<u64>> {
    let facet_sets: Vec<u64> = facets
        .iter()
        .map(|h| {
            gens.iter()
                .enumerate()
                .filter(|(_, g)| oracle::dot(h, g) == 0)
                .fold(0u64, |m, (i, _)| m | 1 << i)
        })
        .collect();
    let vmask = if nv == 64 { u64::MAX } else { (1u64 << nv) - 1 };
    let mut all: BTreeSet<u64> = facet_sets.iter().copied().collect();
    let mut todo: Vec<u64> = all.iter().copied().collect();
    while let Some(f) = todo.pop() {
        for &g in &facet_sets {
            let x = f & g;
            if x & vmask != 0 && all.insert(x) {
                todo.push(x);
            }
        }
    }
    let mut by_dim: BTreeMap<usize, BTreeSet<u64>> = BTreeMap::new();
    for m in all {
        let rows: Vec<V> = (0..gens.len())
            .filter(|&i| m >> i & 1 == 1)
            .map(|i| gens[i].clone())
            .collect();
        by_dim.entry(oracle::rank(&rows) - 1).or_default().insert(m);
    }
    by_dim
}

/// Checks a polyhedron built from generators against the oracle: facets (as a set and in
/// the documented lexicographic `(b, a)` order), extreme generators and input roles,
/// incidences both ways, edges by the algebraic rank test, the face lattice, the Euler
/// relation, and that every input row satisfies every facet.
fn check_generators(rows: &[Generator<Rational>]) -> Result<Polytope<Rational>, TestCaseError> {
    let p = Polytope::from_generators(rows)
        .map_err(|e| TestCaseError::fail(format!("valid input rejected: {e:?}")))?;
    let o = hull_oracle(rows);
    let d = o.d;
    if std::env::var("HULL_STATS").is_ok() {
        let nonsimp = p.facet_vertices().iter().filter(|f| f.len() > d).count();
        let nonsimple = p.vertex_facets().iter().filter(|f| f.len() > d).count();
        eprintln!("STATS d={d} rows={} red={} facets={} nonsimplicial={nonsimp} nonsimple={nonsimple} rays={}",
            rows.len(), p.redundant_rows().len(), p.facets().len(), p.rays().len());
    }
    prop_assert_eq!(p.dim(), d);

    // facets: primitive integers, lexicographically sorted (b, a), equal to the oracle's
    let lib: Vec<V> = p.facets().iter().map(hom_facet).collect();
    for h in &lib {
        prop_assert_eq!(
            h.iter().fold(0, |g, &x| oracle::gcd(g, x)),
            1,
            "not primitive"
        );
    }
    let lib_ba: Vec<V> = lib.iter().map(b_a).collect();
    let mut sorted = lib_ba.clone();
    sorted.sort();
    prop_assert_eq!(&lib_ba, &sorted, "facets not in lexicographic (b, a) order");
    let oracle_ba: Vec<V> = o
        .facets
        .iter()
        .map(b_a)
        .collect::<BTreeSet<_>>()
        .into_iter()
        .collect();
    prop_assert_eq!(
        &lib_ba,
        &oracle_ba,
        "facet set differs from the brute force"
    );

    // every input row satisfies every facet: a·v ≤ b, a·r ≤ 0
    for g in &o.gens {
        for h in &lib {
            prop_assert!(oracle::dot(h, g) >= 0);
        }
    }

    // input roles, vertex and ray coordinates, order
    prop_assert_eq!(p.input_roles().len(), rows.len());
    let (mut nv, mut nr) = (0, 0);
    for (k, row) in rows.iter().enumerate() {
        let role = p.input_roles()[k];
        match (row, o.extreme[k]) {
            (Generator::Point(v), true) => {
                prop_assert_eq!(role, RowRole::Vertex(nv));
                prop_assert_eq!(&p.vertices()[nv], v);
                nv += 1;
            }
            (Generator::Ray(r), true) => {
                prop_assert_eq!(role, RowRole::Ray(nr));
                let dir: Vec<Rational> = hom_ray(r)[1..]
                    .iter()
                    .map(|&x| Rational::from_i64(x as i64))
                    .collect();
                prop_assert_eq!(&p.rays()[nr], &dir);
                nr += 1;
            }
            (_, false) => prop_assert_eq!(role, RowRole::RedundantGenerator),
        }
    }
    let apex = o.gens.len() > rows.len();
    prop_assert_eq!(p.vertices().len(), nv + apex as usize);
    prop_assert_eq!(p.rays().len(), nr);
    prop_assert_eq!(
        p.redundant_rows().len(),
        o.extreme[..rows.len()].iter().filter(|&&e| !e).count()
    );
    prop_assert_eq!(p.is_bounded(), nr == 0);

    // library generators in library order: vertices, then rays
    let lgens: Vec<V> = p
        .vertices()
        .iter()
        .map(|v| hom_point(v))
        .chain(p.rays().iter().map(|r| hom_ray(r)))
        .collect();
    let nvl = p.vertices().len();
    let oracle_extreme: BTreeSet<V> = o
        .gens
        .iter()
        .zip(&o.extreme)
        .filter(|(_, &e)| e)
        .map(|(g, _)| g.clone())
        .collect();
    prop_assert_eq!(
        &lgens.iter().cloned().collect::<BTreeSet<_>>(),
        &oracle_extreme
    );
    for (k, g) in o.gens.iter().enumerate() {
        prop_assert_eq!(o.is_ray[k], g[0] == 0);
    }

    // incidences, computed here by dot products, against the library's both ways
    for (f, h) in lib.iter().enumerate() {
        let fv: Vec<usize> = (0..nvl)
            .filter(|&i| oracle::dot(h, &lgens[i]) == 0)
            .collect();
        let fr: Vec<usize> = (0..p.rays().len())
            .filter(|&j| oracle::dot(h, &lgens[nvl + j]) == 0)
            .collect();
        prop_assert_eq!(&p.facet_vertices()[f], &fv, "facet_vertices of facet {}", f);
        prop_assert_eq!(&p.facet_rays()[f], &fr, "facet_rays of facet {}", f);
    }
    for i in 0..nvl {
        let vf: Vec<usize> = (0..lib.len())
            .filter(|&f| p.facet_vertices()[f].contains(&i))
            .collect();
        prop_assert_eq!(
            &p.vertex_facets()[i],
            &vf,
            "vertex_facets is not the transpose"
        );
    }
    for j in 0..p.rays().len() {
        let rf: Vec<usize> = (0..lib.len())
            .filter(|&f| p.facet_rays()[f].contains(&j))
            .collect();
        prop_assert_eq!(&p.ray_facets()[j], &rf, "ray_facets is not the transpose");
        // an extreme ray is parallel to facets whose normals have rank d − 1
        let normals: Vec<V> = rf.iter().map(|&f| lib[f][1..].to_vec()).collect();
        prop_assert_eq!(oracle::rank(&normals), d - 1);
    }

    // edges: the facets through both ends have normals of rank d − 1
    let tight_normals = |a: &V, b: &V| -> Vec<V> {
        lib.iter()
            .filter(|h| oracle::dot(h, a) == 0 && oracle::dot(h, b) == 0)
            .map(|h| h[1..].to_vec())
            .collect()
    };
    let mut edges = Vec::new();
    for i in 0..nvl {
        for j in i + 1..nvl {
            if oracle::rank(&tight_normals(&lgens[i], &lgens[j])) == d - 1 {
                edges.push((i, j));
            }
        }
    }
    prop_assert_eq!(p.edges(), &edges[..], "edges differ from the rank test");
    let mut ray_edges = Vec::new();
    for i in 0..nvl {
        for j in 0..p.rays().len() {
            if oracle::rank(&tight_normals(&lgens[i], &lgens[nvl + j])) == d - 1 {
                ray_edges.push((i, j));
            }
        }
    }
    prop_assert_eq!(
        p.ray_edges(),
        &ray_edges[..],
        "ray edges differ from the rank test"
    );

    // vertex figures: the facets through the vertex and the edges at it
    for (i, nb) in p.vertex_neighbours().iter().enumerate() {
        let fig = p.vertex_figure(i);
        prop_assert_eq!(fig.vertex, i);
        prop_assert_eq!(&fig.facets, &p.vertex_facets()[i]);
        prop_assert_eq!(&fig.edges, nb);
        let mut expect_ends: Vec<EdgeEnd> = edges
            .iter()
            .filter_map(|&(a, b)| match (a == i, b == i) {
                (true, _) => Some(EdgeEnd::Vertex(b)),
                (_, true) => Some(EdgeEnd::Vertex(a)),
                _ => None,
            })
            .chain(
                ray_edges
                    .iter()
                    .filter(|e| e.0 == i)
                    .map(|e| EdgeEnd::Ray(e.1)),
            )
            .collect();
        expect_ends.sort();
        prop_assert_eq!(&fig.edges, &expect_ends);
        for (e, pos) in fig.edges.iter().zip(&fig.edge_facets) {
            let other = match *e {
                EdgeEnd::Vertex(j) => &lgens[j],
                EdgeEnd::Ray(r) => &lgens[nvl + r],
            };
            let expect: Vec<usize> = fig
                .facets
                .iter()
                .enumerate()
                .filter(|(_, &f)| oracle::dot(&lib[f], other) == 0)
                .map(|(k, _)| k)
                .collect();
            prop_assert_eq!(pos, &expect);
        }
    }

    // face lattice and f-vector
    let faces = face_oracle(&lgens, &lib, nvl);
    let lattice = p.face_lattice();
    prop_assert_eq!(lattice.faces.len(), d);
    for k in 0..d {
        let lib_k: BTreeSet<u64> = lattice.faces[k]
            .iter()
            .map(|(vs, rs)| {
                vs.iter()
                    .map(|&i| 1u64 << i)
                    .chain(rs.iter().map(|&j| 1u64 << (nvl + j)))
                    .fold(0, |m, b| m | b)
            })
            .collect();
        let empty = BTreeSet::new();
        prop_assert_eq!(
            &lib_k,
            faces.get(&k).unwrap_or(&empty),
            "faces of dimension {}",
            k
        );
    }
    prop_assert!(faces.keys().all(|&k| k < d));
    let f = p.f_vector();
    prop_assert_eq!(f[0], nvl);
    prop_assert_eq!(f[1], p.edges().len() + p.ray_edges().len());
    prop_assert_eq!(f[d - 1], p.facets().len());
    let euler: i64 = f
        .iter()
        .enumerate()
        .map(|(i, &n)| if i % 2 == 0 { n as i64 } else { -(n as i64) })
        .sum();
    let sign_d = if d.is_multiple_of(2) { 1 } else { -1 };
    if p.is_bounded() {
        prop_assert_eq!(euler, 1 - sign_d, "Euler–Poincaré");
    } else {
        prop_assert_eq!(euler + sign_d, 0, "unbounded Euler relation");
    }
    Ok(p)
}

/// A dimension in 2..=5 and a strategy of that dimension.
fn any_dim<S: Strategy>(f: impl Fn(usize) -> S) -> impl Strategy<Value = S::Value> {
    (2usize..=5).prop_flat_map(f)
}

fn small_integer_set(d: usize) -> impl Strategy<Value = Vec<Vec<Rational>>> {
    integer_point_set(d, d + 1..max_generators(d) + 1, -5..=5)
}

// ------------------------------------ properties ------------------------------------

proptest! {
    #![proptest_config(config(256))]

    /// Random integer point sets, dims 2–5, against the brute-force oracle.
    #[test]
    fn integer_hull_matches_brute_force(pts in any_dim(small_integer_set)) {
        check_generators(&points(&pts))?;
    }

    /// Degenerate sets (boxes, heavy hyperplanes, grids) against the oracle.
    #[test]
    fn coplanar_hull_matches_brute_force(pts in any_dim(coplanar_heavy_point_set)) {
        check_generators(&points(&pts))?;
    }

    /// Rational points with small denominators against the oracle.
    #[test]
    fn rational_hull_matches_brute_force(
        pts in any_dim(|d| rational_point_set(d, d + 1..max_generators(d) + 1))
    ) {
        check_generators(&points(&pts))?;
    }

    /// Unbounded pointed polyhedra: the oracle, every input row satisfies every facet, the
    /// unbounded Euler relation (inside `check_generators`).
    #[test]
    fn unbounded_hull_matches_brute_force(rows in any_dim(unbounded_generators)) {
        let p = check_generators(&rows)?;
        prop_assert!(!p.is_bounded());
    }

    /// Rays given with rational entries (each scaled by a positive `k/3`): the same
    /// oracle checks, and the library reports the primitive integer directions.
    #[test]
    fn rational_rays_match_brute_force(
        (rows, scales) in any_dim(unbounded_generators).prop_flat_map(|rows| {
            let n = rows.len();
            (Just(rows), proptest::collection::vec(1i64..=5, n))
        })
    ) {
        let rows: Vec<Generator<Rational>> = rows
            .into_iter()
            .zip(scales)
            .map(|(g, k)| match g {
                Generator::Ray(r) => Generator::Ray(r.iter().map(|x| x.mul(&qr(k, 3))).collect()),
                pt => pt,
            })
            .collect();
        check_generators(&rows)?;
    }

    /// Cones given by rays only: apex 0 is the single vertex, every facet passes through it.
    #[test]
    fn cone_matches_brute_force(rows in any_dim(pointed_cone)) {
        let p = check_generators(&rows)?;
        prop_assert_eq!(p.vertices().len(), 1);
        prop_assert!(p.vertices()[0].iter().all(|x| *x == q(0)));
        prop_assert!(p.facets().iter().all(|f| f.b == q(0)));
        prop_assert_eq!(p.ray_edges().len(), p.rays().len());
    }
}

/// Rebuilds from the facets and checks that the same polytope comes back.
fn check_v_h_v(p: &Polytope<Rational>) -> Result<(), TestCaseError> {
    let h = Polytope::from_inequalities(p.facets())
        .map_err(|e| TestCaseError::fail(format!("facets rejected: {e:?}")))?;
    // facets follow the input rows, all of which are facets
    prop_assert_eq!(h.facets(), p.facets());
    for (k, role) in h.input_roles().iter().enumerate() {
        prop_assert_eq!(*role, RowRole::Facet(k));
    }
    // vertices in lexicographic order, the same set
    let mut v = p.vertices().to_vec();
    v.sort();
    prop_assert_eq!(h.vertices(), &v[..]);
    let mut r = p.rays().to_vec();
    r.sort();
    let mut hr = h.rays().to_vec();
    hr.sort();
    prop_assert_eq!(hr, r);
    prop_assert_eq!(h.f_vector(), p.f_vector());
    // edges, compared by coordinates
    let coord_edges = |x: &Polytope<Rational>| -> BTreeSet<(Vec<Rational>, Vec<Rational>)> {
        x.edges()
            .iter()
            .map(|&(i, j)| {
                let (a, b) = (x.vertices()[i].clone(), x.vertices()[j].clone());
                if a < b {
                    (a, b)
                } else {
                    (b, a)
                }
            })
            .collect()
    };
    prop_assert_eq!(coord_edges(&h), coord_edges(p));
    Ok(())
}

/// A bounded H-representation: the box `|y_i| ≤ w_i` and random cuts `a·y ≤ b`, `b ≥ 1`
/// (the origin is interior), with zero-normal rows allowed; rows shuffled.
fn box_with_cuts(d: usize) -> impl Strategy<Value = Vec<(Vec<i64>, i64)>> {
    let ncuts = [0, 0, 8, 6, 4, 3][d];
    (
        proptest::collection::vec(1i64..=4, d),
        proptest::collection::vec(
            (proptest::collection::vec(-4i64..=4, d), 1i64..=12),
            1..=ncuts,
        ),
    )
        .prop_map(move |(w, cuts)| {
            let mut rows = Vec::new();
            for (i, &wi) in w.iter().enumerate() {
                for s in [1, -1] {
                    let mut a = vec![0; d];
                    a[i] = s;
                    rows.push((a, wi));
                }
            }
            rows.extend(cuts);
            rows
        })
        .prop_shuffle()
}

fn inequalities(rows: &[(Vec<i64>, i64)]) -> Vec<Inequality<Rational>> {
    rows.iter()
        .map(|(a, b)| Inequality {
            a: a.iter().map(|&x| q(x)).collect(),
            b: q(*b),
        })
        .collect()
}

proptest! {
    #![proptest_config(config(128))]

    /// V→H→V on random and degenerate sets: the facets give back the same polytope.
    #[test]
    fn v_to_h_to_v_round_trip(
        pts in any_dim(|d| prop_oneof![small_integer_set(d).boxed(), coplanar_heavy_point_set(d)])
    ) {
        let p = Polytope::from_vertices(&pts).unwrap();
        check_v_h_v(&p)?;
    }

    /// V→H→V for unbounded polyhedra and cones (vertices and rays come back).
    #[test]
    fn unbounded_round_trip(
        rows in any_dim(|d| prop_oneof![unbounded_generators(d), pointed_cone(d)])
    ) {
        let p = Polytope::from_generators(&rows).unwrap();
        check_v_h_v(&p)?;
    }

    /// H→V→H with an independent H→V oracle: the vertices of a box with random cuts are
    /// the brute-force extreme rays of `{(t, y) : t ≥ 0, b t − a·y ≥ 0}` with `t > 0`; a row
    /// is a facet iff the vertices on it span a hyperplane; roles and facet order follow
    /// the first input row of each facet.
    #[test]
    fn h_to_v_matches_brute_force(rows in any_dim(box_with_cuts)) {
        let d = rows[0].0.len();
        let p = Polytope::from_inequalities(&inequalities(&rows)).unwrap();
        let mut cons: Vec<V> = vec![{ let mut t = vec![0i128; d + 1]; t[0] = 1; t }];
        cons.extend(rows.iter().map(|(a, b)| {
            std::iter::once(*b as i128).chain(a.iter().map(|&x| -(x as i128))).collect::<V>()
        }));
        let ext = oracle::extreme_rays(&cons);
        prop_assert!(ext.iter().all(|r| r[0] > 0), "a bounded input has no rays");
        let lib_v: BTreeSet<V> = p.vertices().iter().map(|v| hom_point(v)).collect();
        prop_assert_eq!(&lib_v, &ext);
        prop_assert!(p.vertices().windows(2).all(|w| w[0] < w[1]), "vertices not sorted");
        // facets in order of their first input row
        let mut expect: Vec<V> = Vec::new();
        let mut roles = Vec::new();
        for c in &cons[1..] {
            let tight: Vec<V> = ext.iter().filter(|v| oracle::dot(c, v) == 0).cloned().collect();
            let key = oracle::primitive(c.clone());
            let is_facet = c[1..].iter().any(|&x| x != 0) && oracle::rank(&tight) == d;
            match expect.iter().position(|k| *k == key) {
                None if is_facet => {
                    roles.push(RowRole::Facet(expect.len()));
                    expect.push(key);
                }
                _ => roles.push(RowRole::RedundantInequality),
            }
        }
        let lib: Vec<V> = p.facets().iter().map(hom_facet).collect();
        prop_assert_eq!(&lib, &expect);
        prop_assert_eq!(p.input_roles(), &roles[..]);
        // and the vertices give back exactly the facets (H→V→H)
        let back = Polytope::from_vertices(p.vertices()).unwrap();
        let b: BTreeSet<V> = back.facets().iter().map(hom_facet).collect();
        prop_assert_eq!(b, lib.into_iter().collect::<BTreeSet<_>>());
    }

    /// Redundant inequalities (sums of two facets, facets moved outwards, positive
    /// multiples of facets, `0·y ≤ 1`) are recognised; the facets stay the same.
    #[test]
    fn redundant_inequalities_are_dropped(
        (pts, extra, perm) in any_dim(small_integer_set).prop_flat_map(|pts| {
            let p = Polytope::from_vertices(&pts).unwrap();
            let m = p.facets().len();
            let extra = proptest::collection::vec((0..4u8, 0..m, 0..m, 1i64..=3), 0..6);
            (Just(pts), extra).prop_flat_map(move |(pts, extra)| {
                let n = m + extra.len();
                (Just(pts), Just(extra), Just((0..n).collect::<Vec<_>>()).prop_shuffle())
            })
        })
    ) {
        let p = Polytope::from_vertices(&pts).unwrap();
        let d = p.dim();
        let f = p.facets();
        let mut rows: Vec<Inequality<Rational>> = f.to_vec();
        for &(kind, i, j, s) in &extra {
            let s = q(s);
            rows.push(match kind {
                0 => Inequality {
                    a: f[i].a.iter().zip(&f[j].a).map(|(x, y)| x.add(y)).collect(),
                    b: f[i].b.add(&f[j].b),
                },
                1 => Inequality { a: f[i].a.clone(), b: f[i].b.add(&s) },
                2 => {
                    let s = s.mul(&qr(1, 2));
                    Inequality { a: f[i].a.iter().map(|x| x.mul(&s)).collect(), b: f[i].b.mul(&s) }
                }
                _ => Inequality { a: vec![q(0); d], b: q(1) },
            });
        }
        let shuffled: Vec<Inequality<Rational>> = perm.iter().map(|&k| rows[k].clone()).collect();
        let h = Polytope::from_inequalities(&shuffled).unwrap();
        let mut a: Vec<V> = h.facets().iter().map(hom_facet).collect();
        a.sort();
        let mut b: Vec<V> = p.facets().iter().map(hom_facet).collect();
        b.sort();
        prop_assert_eq!(a, b);
        let mut v = p.vertices().to_vec();
        v.sort();
        prop_assert_eq!(h.vertices(), &v[..]);
        // exactly one row per facet has role Facet, numbered in order of appearance
        let facet_rows: Vec<usize> = h.input_roles().iter().enumerate()
            .filter(|(_, r)| matches!(r, RowRole::Facet(_))).map(|(i, _)| i).collect();
        prop_assert_eq!(facet_rows.len(), h.facets().len());
        for (k, &row) in facet_rows.iter().enumerate() {
            prop_assert_eq!(h.input_roles()[row], RowRole::Facet(k));
            prop_assert_eq!(hom_facet(&h.facets()[k]), oracle::primitive(hom_facet_rational(&shuffled[row])));
            // and it is the first row with that primitive vector
            let first = shuffled.iter().position(|r| r.a.iter().any(|x| !x.is_zero())
                && oracle::primitive(hom_facet_rational(r)) == hom_facet(&h.facets()[k]));
            prop_assert_eq!(first, Some(row));
        }
    }

    /// Shuffling the input rows: the same facets (in the same sorted order), the same
    /// vertex set, roles permuted with the rows.
    #[test]
    fn shuffling_rows_permutes_roles(
        (pts, perm) in any_dim(|d| prop_oneof![small_integer_set(d).boxed(), coplanar_heavy_point_set(d)])
            .prop_flat_map(|pts| {
                let n = pts.len();
                (Just(pts), Just((0..n).collect::<Vec<_>>()).prop_shuffle())
            })
    ) {
        let p = Polytope::from_vertices(&pts).unwrap();
        let shuffled: Vec<Vec<Rational>> = perm.iter().map(|&k| pts[k].clone()).collect();
        let s = Polytope::from_vertices(&shuffled).unwrap();
        prop_assert_eq!(s.facets(), p.facets());
        for (new, &old) in perm.iter().enumerate() {
            let vertex_new = matches!(s.input_roles()[new], RowRole::Vertex(_));
            let vertex_old = matches!(p.input_roles()[old], RowRole::Vertex(_));
            prop_assert_eq!(vertex_new, vertex_old);
        }
        let mut a = s.vertices().to_vec();
        a.sort();
        let mut b = p.vertices().to_vec();
        b.sort();
        prop_assert_eq!(a, b);
        prop_assert_eq!(s.f_vector(), p.f_vector());
    }

    /// `y ↦ s·y + t` with `s > 0` rational and `t` a rational vector: facets `a·y ≤ b` go
    /// to `a·y ≤ s b + a·t` (made primitive); roles, edges (vertex indices follow the
    /// input rows), incidences and the f-vector are invariant.
    #[test]
    fn scaling_and_translation(
        (pts, s, t) in any_dim(|d| (
            prop_oneof![small_integer_set(d).boxed(), rational_point_set(d, d + 1..max_generators(d) + 1).boxed()],
            (1i64..=5, 1i64..=4),
            proptest::collection::vec((-5i64..=5, 1i64..=3), d),
        ))
    ) {
        let s = qr(s.0, s.1);
        let t: Vec<Rational> = t.iter().map(|&(n, m)| qr(n, m)).collect();
        let moved: Vec<Vec<Rational>> = pts.iter()
            .map(|v| v.iter().zip(&t).map(|(x, ti)| x.mul(&s).add(ti)).collect())
            .collect();
        let p = Polytope::from_vertices(&pts).unwrap();
        let m = Polytope::from_vertices(&moved).unwrap();
        let expect: BTreeSet<V> = p.facets().iter().map(|f| {
            let at = f.a.iter().zip(&t).fold(q(0), |acc, (x, y)| acc.add(&x.mul(y)));
            let g = Inequality { a: f.a.clone(), b: f.b.mul(&s).add(&at) };
            oracle::primitive(hom_facet_rational(&g))
        }).collect();
        let got: BTreeSet<V> = m.facets().iter().map(hom_facet).collect();
        prop_assert_eq!(got, expect);
        prop_assert_eq!(m.input_roles(), p.input_roles());
        prop_assert_eq!(m.edges(), p.edges());
        prop_assert_eq!(m.f_vector(), p.f_vector());
        let inc = |x: &Polytope<Rational>| x.facet_vertices().iter().cloned().collect::<BTreeSet<_>>();
        prop_assert_eq!(inc(&m), inc(&p));
        for (v, w) in m.vertices().iter().zip(p.vertices()) {
            let image: Vec<Rational> = w.iter().zip(&t).map(|(x, ti)| x.mul(&s).add(ti)).collect();
            prop_assert_eq!(v, &image);
        }
    }

    /// The interior point lies strictly inside every facet; adding it and midpoints of
    /// pairs of vertices changes no facet, and those rows are redundant.
    #[test]
    fn interior_and_midpoints_are_redundant(
        ((pts, x), pairs) in any_dim(polytope_with_interior_point)
            .prop_flat_map(|(pts, x)| {
                let n = pts.len();
                (Just((pts, x)), proptest::collection::vec((0..n, 0..n), 0..4))
            })
    ) {
        let p = Polytope::from_vertices(&pts).unwrap();
        for f in p.facets() {
            let ax = f.a.iter().zip(&x).fold(q(0), |s, (a, y)| s.add(&a.mul(y)));
            prop_assert!(ax < f.b, "centroid not strictly inside");
        }
        let mut more = pts.clone();
        more.push(x);
        let half = qr(1, 2);
        for &(i, j) in &pairs {
            let (u, w) = (&p.vertices()[i % p.vertices().len()], &p.vertices()[j % p.vertices().len()]);
            if u != w {
                more.push(u.iter().zip(w).map(|(a, b)| a.add(b).mul(&half)).collect());
            }
        }
        let mut seen = BTreeSet::new();
        let more: Vec<Vec<Rational>> = more.into_iter().filter(|r| seen.insert(r.clone())).collect();
        let m = Polytope::from_vertices(&more).unwrap();
        prop_assert_eq!(m.facets(), p.facets());
        prop_assert_eq!(m.vertices(), p.vertices());
        prop_assert!(m.input_roles()[pts.len()..].iter().all(|r| *r == RowRole::RedundantGenerator));
    }

    /// The facets, as decimal strings, are the same from every enabled exact backend and
    /// from the brute-force oracle.
    #[test]
    fn backends_agree(
        pts in any_dim(|d| prop_oneof![small_integer_set(d).boxed(), rational_point_set(d, d + 1..max_generators(d) + 1).boxed()])
    ) {
        let mal = facet_strings::<Rational>(&pts).unwrap();
        let o = hull_oracle(&points(&pts));
        let brute: Vec<Vec<String>> = o.facets.iter().map(b_a).collect::<BTreeSet<_>>()
            .into_iter().map(|v| v.iter().map(|x| x.to_string()).collect()).collect();
        prop_assert_eq!(&mal, &brute);
        #[cfg(feature = "num")]
        prop_assert_eq!(&facet_strings::<num_rational::BigRational>(&pts).unwrap(), &mal);
        #[cfg(feature = "rug")]
        prop_assert_eq!(&facet_strings::<rug::Rational>(&pts).unwrap(), &mal);
    }
}

/// The facets `(b, a)` of the hull of `pts` computed over backend `Q`, as strings.
fn facet_strings<Q: ExactScalar>(pts: &[Vec<Rational>]) -> Result<Vec<Vec<String>>, PolytopeError> {
    let rows: Vec<Vec<Q>> = pts
        .iter()
        .map(|r| r.iter().map(Q::from_exact).collect())
        .collect();
    let p = Polytope::<Q>::from_vertices(&rows)?;
    Ok(p.facets()
        .iter()
        .map(|f| {
            std::iter::once(f.b.to_string())
                .chain(f.a.iter().map(|x| x.to_string()))
                .collect()
        })
        .collect())
}

/// `(b, −a)` of a rational inequality, scaled to integers (not necessarily primitive).
fn hom_facet_rational(f: &Inequality<Rational>) -> V {
    let mut h = vec![f.b.clone()];
    h.extend(f.a.iter().map(|x| x.neg()));
    let l = h.iter().fold(1i128, |l, x| {
        let d = ratio(x).1;
        l / oracle::gcd(l, d) * d
    });
    h.iter()
        .map(|x| {
            let (n, d) = ratio(x);
            n * (l / d)
        })
        .collect()
}

// ------------------------------------ error cases ------------------------------------

/// `k + 1 ≤ n` integer points on a random `k`-dimensional affine subspace of `R^d`
/// (`1 ≤ k < d`), at least `d + 1` of them, with the true affine dimension `k`; and,
/// optionally, rays in the direction space.
fn lower_dimensional(d: usize) -> impl Strategy<Value = (Vec<Generator<Rational>>, usize)> {
    (1..d).prop_flat_map(move |k| {
        (
            proptest::collection::vec(-3i64..=3, d),
            proptest::collection::vec(proptest::collection::vec(-2i64..=2, d), k),
            proptest::collection::vec(proptest::collection::vec(-3i64..=3, k), d + 1..d + 6),
            proptest::collection::vec(proptest::collection::vec(-2i64..=2, k), 0..3),
        )
            .prop_map(move |(base, dirs, coefs, ray_coefs)| {
                let comb = |c: &[i64]| -> Vec<i64> {
                    (0..d)
                        .map(|i| c.iter().zip(&dirs).map(|(x, u)| x * u[i]).sum())
                        .collect()
                };
                let mut seen = BTreeSet::new();
                let mut rows: Vec<Generator<Rational>> = coefs
                    .iter()
                    .map(|c| {
                        comb(c)
                            .iter()
                            .zip(&base)
                            .map(|(x, b)| x + b)
                            .collect::<Vec<i64>>()
                    })
                    .filter(|p| seen.insert(p.clone()))
                    .map(|p| Generator::Point(p.iter().map(|&x| q(x)).collect()))
                    .collect();
                let mut seen_dir = BTreeSet::new();
                for c in &ray_coefs {
                    let r = comb(c);
                    let r128: Vec<i128> = r.iter().map(|&x| x as i128).collect();
                    if r.iter().any(|&x| x != 0) && seen_dir.insert(oracle::primitive(r128)) {
                        rows.push(Generator::Ray(r.iter().map(|&x| q(x)).collect()));
                    }
                }
                let gens: Vec<V> = rows.iter().map(hom_gen).collect();
                let affine = oracle::rank(&gens) - 1;
                (rows, affine)
            })
            .prop_filter(
                "need d + 1 points and affine dimension ≥ 1",
                move |(rows, k)| rows.iter().filter(|g| !g.is_ray()).count() > d && *k >= 1,
            )
    })
}

proptest! {
    #![proptest_config(config(256))]

    /// Inputs in a proper affine subspace: `NotFullDimensional` with its dimension.
    #[test]
    fn lower_dimensional_input_is_rejected((rows, k) in any_dim(lower_dimensional)) {
        let d = rows[0].coords().len();
        prop_assert!(k < d);
        prop_assert_eq!(
            Polytope::from_generators(&rows).err(),
            Some(PolytopeError::NotFullDimensional { dim: d, affine_dim: k })
        );
    }

    /// A repeated point (or a positive multiple of a ray) inserted anywhere:
    /// `Duplicate { row, first }` names the first repeating row and the row it repeats.
    #[test]
    fn duplicate_rows_are_named(
        (rows, src, at, scale) in any_dim(|d| prop_oneof![
            small_integer_set(d).prop_map(|p| points(&p)).boxed(),
            unbounded_generators(d).boxed(),
        ]).prop_flat_map(|rows| {
            let n = rows.len();
            (Just(rows), 0..n, 0..=n, 1i64..=3)
        })
    ) {
        let mut rows = rows;
        let copy = match &rows[src] {
            Generator::Point(v) => Generator::Point(v.clone()),
            Generator::Ray(r) => Generator::Ray(r.iter().map(|x| x.mul(&qr(scale, 2))).collect()),
        };
        rows.insert(at, copy);
        let keys: Vec<V> = rows.iter().map(hom_gen).collect();
        let (row, first) = (0..keys.len())
            .find_map(|r| keys[..r].iter().position(|k| *k == keys[r]).map(|f| (r, f)))
            .unwrap();
        prop_assert_eq!(
            Polytope::from_generators(&rows).err(),
            Some(PolytopeError::Duplicate { row, first })
        );
    }

    /// Full-dimensional points with `k` independent directions `±r_i`: `Lineality { k }`.
    #[test]
    fn opposite_rays_give_lineality(
        (pts, dirs, perm) in any_dim(|d| (1..=d).prop_flat_map(move |k| (
            small_integer_set(d),
            proptest::collection::vec(proptest::collection::vec(-3i64..=3, d), k)
                .prop_filter("independent directions", |u| {
                    oracle::rank(&u.iter().map(|r| r.iter().map(|&x| x as i128).collect()).collect::<Vec<V>>()) == u.len()
                }),
        ))).prop_flat_map(|(pts, dirs)| {
            let n = pts.len() + 2 * dirs.len();
            (Just(pts), Just(dirs), Just((0..n).collect::<Vec<_>>()).prop_shuffle())
        })
    ) {
        let mut rows = points(&pts);
        for r in &dirs {
            rows.push(Generator::Ray(r.iter().map(|&x| q(x)).collect()));
            rows.push(Generator::Ray(r.iter().map(|&x| q(-x)).collect()));
        }
        let rows: Vec<Generator<Rational>> = perm.iter().map(|&k| rows[k].clone()).collect();
        prop_assert_eq!(
            Polytope::from_generators(&rows).err(),
            Some(PolytopeError::Lineality { lineality_dim: dirs.len() })
        );
    }

    /// Inequalities whose normals span only a `k`-dimensional space (origin feasible):
    /// `Lineality { d − k }`.
    #[test]
    fn degenerate_normals_give_lineality(
        (d, rows) in (2usize..=5).prop_flat_map(|d| (1..d).prop_flat_map(move |k| (
            Just(d),
            (
                proptest::collection::vec(proptest::collection::vec(-3i64..=3, d), k),
                proptest::collection::vec((proptest::collection::vec(-2i64..=2, k), 1i64..=5), 1..8),
            ).prop_map(move |(basis, coefs)| {
                coefs.iter().map(|(c, b)| {
                    let a: Vec<i64> = (0..d).map(|i| c.iter().zip(&basis).map(|(x, u)| x * u[i]).sum()).collect();
                    (a, *b)
                }).collect::<Vec<_>>()
            })
        )))
    ) {
        let normals: Vec<V> = rows.iter().map(|(a, _)| a.iter().map(|&x| x as i128).collect()).collect();
        let k = oracle::rank(&normals);
        prop_assert_eq!(
            Polytope::from_inequalities(&inequalities(&rows)).err(),
            Some(PolytopeError::Lineality { lineality_dim: d - k })
        );
    }

    /// At most `d` distinct points: `TooFewPoints`; a box cut by `y_0 ≤ −w_0 − c`: `Infeasible`.
    #[test]
    fn too_few_points_and_infeasible(
        (pts, rows, c) in any_dim(|d| (
            proptest::collection::vec(proptest::collection::vec(-5i64..=5, d), 1..=d),
            box_with_cuts(d),
            1i64..=3,
        ))
    ) {
        let d = rows[0].0.len();
        let mut seen = BTreeSet::new();
        let pts: Vec<Vec<i64>> = pts.into_iter().filter(|p| seen.insert(p.clone())).collect();
        let pts: Vec<Vec<Rational>> = pts.iter().map(|p| p.iter().map(|&x| q(x)).collect()).collect();
        prop_assert_eq!(
            Polytope::from_vertices(&pts).err(),
            Some(PolytopeError::TooFewPoints { dim: d, got: pts.len() })
        );
        // −y_0 ≤ w_0 is one of the box rows; y_0 ≤ −w_0 − c contradicts it
        let w0 = rows.iter().find(|(a, _)| a[0] == -1 && a[1..].iter().all(|&x| x == 0)).unwrap().1;
        let mut rows = rows;
        let mut a = vec![0; d];
        a[0] = 1;
        rows.push((a, -w0 - c));
        prop_assert_eq!(
            Polytope::from_inequalities(&inequalities(&rows)).err(),
            Some(PolytopeError::Infeasible)
        );
    }
}

proptest! {
    #![proptest_config(config(256))]

    /// A box with `k` coordinates pinned (`y_i ≤ c`, `−y_i ≤ −c`): `NotFullDimensional` with
    /// affine dimension `d − k` (a single point for `k = d`).
    #[test]
    fn pinned_box_is_lower_dimensional(
        (rows, d, k) in (2usize..=5).prop_flat_map(|d| (1..=d).prop_flat_map(move |k| (
            box_with_cuts(d).prop_flat_map(move |rows| {
                (Just(rows), proptest::collection::vec(-1i64..=1, k))
            }),
            Just(d),
            Just(k),
        ))).prop_map(|((rows, pins), d, k)| {
            let mut rows: Vec<(Vec<i64>, i64)> = rows
                .into_iter()
                .filter(|(a, _)| {
                    // drop the box rows of the pinned coordinates
                    !(a.iter().filter(|&&x| x != 0).count() == 1
                        && (0..pins.len()).any(|i| a[i].abs() == 1))
                })
                .collect();
            for (i, &c) in pins.iter().enumerate() {
                let mut a = vec![0; d];
                a[i] = 1;
                rows.push((a.clone(), c));
                a[i] = -1;
                rows.push((a, -c));
            }
            (rows, d, k)
        })
    ) {
        // the pins may violate a cut (then the set is empty) or the cuts may pin more
        // coordinates: the oracle's vertices decide the expected affine dimension
        let mut cons: Vec<V> = vec![{ let mut t = vec![0i128; d + 1]; t[0] = 1; t }];
        cons.extend(rows.iter().map(|(a, b)| {
            std::iter::once(*b as i128).chain(a.iter().map(|&x| -(x as i128))).collect::<V>()
        }));
        let ext = oracle::extreme_rays(&cons);
        let got = Polytope::from_inequalities(&inequalities(&rows)).err();
        if ext.iter().any(|r| r[0] > 0) {
            let affine = oracle::rank(&ext.iter().cloned().collect::<Vec<_>>()) - 1;
            prop_assert!(affine <= d - k);
            prop_assert_eq!(got, Some(PolytopeError::NotFullDimensional { dim: d, affine_dim: affine }));
        } else {
            prop_assert_eq!(got, Some(PolytopeError::Infeasible));
        }
    }

    /// Malformed rows are named: a row of the wrong length, a zero ray, a contradictory
    /// inequality `0·y ≤ −1`; and dimension 0 is refused (dimension 1 is
    /// supported, see tests/dimension1.rs).
    #[test]
    fn malformed_rows_are_named(
        (pts, at, extra) in any_dim(small_integer_set).prop_flat_map(|pts| {
            let n = pts.len();
            (Just(pts), 0..=n, 0usize..=1)
        })
    ) {
        let d = pts[0].len();
        let mut rows = points(&pts);
        let len = if extra == 0 { d - 1 } else { d + 1 };
        rows.insert(at, Generator::Point(vec![q(7); len]));
        let expect = if at == 0 {
            // the first row sets the dimension: every other row is then "wrong"
            PolytopeError::WrongLength { row: 1, expected: len, got: d }
        } else {
            PolytopeError::WrongLength { row: at, expected: d, got: len }
        };
        if !(at == 0 && len < 2) {
            prop_assert_eq!(Polytope::from_generators(&rows).err(), Some(expect));
        }
        let mut rows = points(&pts);
        rows.insert(at, Generator::Ray(vec![q(0); d]));
        prop_assert_eq!(Polytope::from_generators(&rows).err(), Some(PolytopeError::ZeroRay { row: at }));
        let p = Polytope::from_vertices(&pts).unwrap();
        let mut h = p.facets().to_vec();
        h.insert(at.min(h.len()), Inequality { a: vec![q(0); d], b: q(-1) });
        prop_assert_eq!(
            Polytope::from_inequalities(&h).err(),
            Some(PolytopeError::ContradictoryRow { row: at.min(p.facets().len()) })
        );
        let empty: Vec<Vec<Rational>> = pts.iter().map(|_| vec![]).collect();
        prop_assert_eq!(Polytope::from_vertices(&empty).err(), Some(PolytopeError::DimensionTooSmall { dim: 0 }));
    }
}

/// The oracle is not vacuous: hand-known polytopes.
#[test]
fn oracle_on_known_polytopes() {
    // the square [0,2]^2 with an interior point and a point on an edge (hand): 4 facets
    // x ≥ 0, y ≥ 0, x ≤ 2, y ≤ 2; rows 2 and 4 are not vertices
    let sq: Vec<Vec<Rational>> = [[0, 0], [2, 0], [1, 1], [2, 2], [1, 0], [0, 2]]
        .iter()
        .map(|r| r.iter().map(|&x| q(x)).collect())
        .collect();
    let o = hull_oracle(&points(&sq));
    let ba: BTreeSet<V> = o.facets.iter().map(b_a).collect();
    let expect: BTreeSet<V> = [[0, -1, 0], [0, 0, -1], [2, 1, 0], [2, 0, 1]]
        .iter()
        .map(|v| v.to_vec())
        .collect();
    assert_eq!(ba, expect);
    assert_eq!(o.extreme, vec![true, true, false, true, false, true]);
    // the 3-cube: 6 facets, f = (8, 12, 6) from the face oracle
    let cube: Vec<Vec<Rational>> = (0..8)
        .map(|m: i64| (0..3).map(|k| q(m >> k & 1)).collect())
        .collect();
    let o = hull_oracle(&points(&cube));
    assert_eq!(o.facets.len(), 6);
    let gens: Vec<V> = cube.iter().map(|v| hom_point(v)).collect();
    let facets: Vec<V> = o.facets.iter().cloned().collect();
    let faces = face_oracle(&gens, &facets, 8);
    let f: Vec<usize> = (0..3).map(|k| faces[&k].len()).collect();
    assert_eq!(f, vec![8, 12, 6]);
    // the positive quadrant from (0,0) with rays (1,0), (0,1), (1,1): (1,1) is not extreme
    let rows = vec![
        Generator::Point(vec![q(0), q(0)]),
        Generator::Ray(vec![q(1), q(0)]),
        Generator::Ray(vec![q(1), q(1)]),
        Generator::Ray(vec![q(0), q(1)]),
    ];
    let o = hull_oracle(&rows);
    assert_eq!(o.extreme, vec![true, true, false, true]);
    assert_eq!(o.facets.len(), 2);
    check_generators(&rows).unwrap();
}

/// An empty polyhedron whose normals do not span `R^d` (`x ≤ −1` and `−x ≤ −1` in `R^2`:
/// `x ≤ −1` and `x ≥ 1`) is infeasible, not "contains a line" (a regression test: the
/// lineality test once ran before the feasibility test).
#[test]
fn infeasible_with_non_spanning_normals() {
    let rows = vec![
        Inequality {
            a: vec![q(1), q(0)],
            b: q(-1),
        },
        Inequality {
            a: vec![q(-1), q(0)],
            b: q(-1),
        },
    ];
    assert_eq!(
        Polytope::from_inequalities(&rows).err(),
        Some(PolytopeError::Infeasible)
    );
}
