//! Dimension 1 (DESIGN.md: "Dimension 1 (a segment) is a polytope like any other"): the
//! segment `[a, b]` and the half-line `{y ≥ a}` through every command where they make
//! sense, by the library and by the CLI.
//!
//! Hand derivations used below (P ⊂ R¹, facets are the endpoints):
//! - Facets of `[a, b]`: `−y ≤ −a` and `y ≤ b`, slacks `ℓ_a = x − a`, `ℓ_b = b − x`.
//! - Warren's closed form (MATH.md) with one simplex `{f}` per vertex and `(d−1)! = 1`:
//!   `w_i = |n_f| / ℓ_f(x)`; with primitive integer normals scaled by the same `s` at both
//!   ends (`s · (a, b)` integers), `w_a = 1/(x − a)`, `w_b = 1/(b − x)` up to that common
//!   scale, so `b_a = (b − x)/(b − a)`, `b_b = (x − a)/(b − a)`: the linear interpolation,
//!   with gradients `∓1/(b − a)`. The same rational function outside (`--extend`).
//! - Polar dual of `[a, b] − x` (a < x < b): `{y : y z ≤ 1 ∀ z ∈ [a − x, b − x]}` =
//!   `[−1/(x − a), 1/(b − x)]`; its vertex for facet `f` is `n_f/ℓ_f(x)`, the pyramid of
//!   vertex `v_i` is the segment from 0 to it, of length `1/ℓ_f`, and the area vector of a
//!   dual facet (a point, 0-volume 1) is its outward unit normal `±1`.
//! - Half-line `[a, ∞)`, ray `r = 1`: eq. (1) at x, `w (a − x) + μ r = 0`, with
//!   `w = 1/(x − a)` gives `μ = 1`, `W = w`, `b = 1`, `c = μ/W = x − a` (and `a + c = x`).
//! - Cone `{t r : t ≥ 0}`, v = s r (s > 0): `C − v = [−v, ∞)·sign(r)`, dual `[−1/v, 0]`
//!   (for r > 0); `ω = 1/|v|` (the pyramid of the vertex `−v`), `μ = |B·r|/|r|² = 1/|r|`.
//! - CdV of `[a, b]`, a < 0 < b: the cone at `a` has the ray `b − a` and `−a` inside it,
//!   `μ_ab = 1/(b − a)`, `ω_a = w_a(0) = −1/a`; at b: `ω_b = 1/b`. So `M_ab = 1/(b − a)`,
//!   `M_aa = ω_a − μ = −b/(a (b − a))`, `M_bb = −a/(b (b − a))`; `det M = 0`, trace > 0:
//!   inertia (1, 1, 0) = (1, d, n − d − 1) for n = 2, d = 1.

use polardual::cone::Cone;
use polardual::wachspress::{CoordError, Location, Options};
use polardual::{Generator, Inequality, Polytope, PolytopeError, Rational, Scalar};
use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};
use std::sync::atomic::{AtomicUsize, Ordering};

fn q(p: i64, d: i64) -> Rational {
    Rational::from_ratio(p, d)
}
fn z(n: i64) -> Rational {
    Rational::from_i64(n)
}
fn pt(x: Rational) -> Generator<Rational> {
    Generator::Point(vec![x])
}
fn segment(a: Rational, b: Rational) -> Polytope<Rational> {
    Polytope::from_vertices(&[vec![a], vec![b]]).unwrap()
}
fn ineq(a: i64, b: i64) -> Inequality<Rational> {
    Inequality {
        a: vec![z(a)],
        b: z(b),
    }
}
const PLAIN: Options = Options {
    gradient: false,
    extend: false,
};
const GRAD: Options = Options {
    gradient: true,
    extend: false,
};
const EXTEND: Options = Options {
    gradient: true,
    extend: true,
};

// ---------------------------------------------------------------- hull

#[test]
fn hull_of_a_segment_v_to_h_and_back() {
    // [−2/3, 5/2] with the redundant interior points 1/3 and 0. Facets as primitive
    // integer (b; a): −y ≤ 2/3 ⇔ −3y ≤ 2 → (2; −3); y ≤ 5/2 ⇔ 2y ≤ 5 → (5; 2); in
    // lexicographic order of (b, a): (2; −3) first.
    let rows = vec![pt(q(5, 2)), pt(q(1, 3)), pt(q(-2, 3)), pt(z(0))];
    let p = Polytope::from_generators(&rows).unwrap();
    assert_eq!(p.dim(), 1);
    assert_eq!(p.vertices(), &[vec![q(5, 2)], vec![q(-2, 3)]]);
    assert_eq!(p.facets(), &[ineq(-3, 2), ineq(2, 5)]);
    assert_eq!(p.vertex_facets(), &[vec![1], vec![0]]);
    assert_eq!(p.facet_vertices(), &[vec![1], vec![0]]);
    // the only 1-face is the segment itself: one edge; f-vector (f_0) = (2)
    assert_eq!(p.edges(), &[(0, 1)]);
    assert!(p.ray_edges().is_empty());
    assert_eq!(p.f_vector(), vec![2]);
    assert_eq!(p.redundant_rows(), vec![1, 3]);
    // H → V: the same two inequalities give the endpoints in lexicographic order
    let h = Polytope::from_inequalities(&[ineq(2, 5), ineq(-3, 2), ineq(1, 7)]).unwrap();
    assert_eq!(h.vertices(), &[vec![q(-2, 3)], vec![q(5, 2)]]);
    // y ≤ 7 is redundant; the facets keep input order
    assert_eq!(h.facets(), &[ineq(2, 5), ineq(-3, 2)]);
    assert_eq!(h.edges(), &[(0, 1)]);
}

#[test]
fn hull_of_a_half_line_and_errors() {
    // y ≥ 1/3 ⇔ −3y ≤ −1: the vertex 1/3 and the ray +1 (hand)
    let h = Polytope::from_inequalities(&[ineq(-3, -1)]).unwrap();
    assert_eq!(h.vertices(), &[vec![q(1, 3)]]);
    assert_eq!(h.rays(), &[vec![z(1)]]);
    assert!(h.edges().is_empty());
    assert_eq!(h.ray_edges(), &[(0, 0)]);
    assert_eq!(h.f_vector(), vec![1]);
    // V → H: the point 1/3 plus the ray 2 (primitive: 1) give back −3y ≤ −1
    let v = Polytope::from_generators(&[pt(q(1, 3)), Generator::Ray(vec![z(2)])]).unwrap();
    assert_eq!(v.facets(), &[ineq(-3, -1)]);
    assert_eq!(v.rays(), &[vec![z(1)]]);
    // y ≤ 4 as well: the segment [1/3, 4]
    let s = Polytope::from_inequalities(&[ineq(-3, -1), ineq(1, 4)]).unwrap();
    assert_eq!(s.vertices(), &[vec![q(1, 3)], vec![z(4)]]);
    // the whole line is not pointed: by rays ±1, and by the single row 0·y ≤ 1
    let line = [Generator::Ray(vec![z(1)]), Generator::Ray(vec![z(-1)])];
    assert_eq!(
        Polytope::from_generators(&line).err(),
        Some(PolytopeError::Lineality { lineality_dim: 1 })
    );
    assert_eq!(
        Polytope::from_inequalities(&[ineq(0, 1)]).err(),
        Some(PolytopeError::Lineality { lineality_dim: 1 })
    );
    // y ≥ 1 and y ≤ 0: empty
    assert_eq!(
        Polytope::from_inequalities(&[ineq(-1, -1), ineq(1, 0)]).err(),
        Some(PolytopeError::Infeasible)
    );
    // one point cannot span R¹; a repeated point is named
    assert_eq!(
        Polytope::from_vertices(&[vec![z(3)]]).err(),
        Some(PolytopeError::TooFewPoints { dim: 1, got: 1 })
    );
    assert_eq!(
        Polytope::from_vertices(&[vec![z(3)], vec![z(3)]]).err(),
        Some(PolytopeError::Duplicate { row: 1, first: 0 })
    );
    // dimension 0 stays refused
    assert_eq!(
        Polytope::<Rational>::from_vertices(&[vec![], vec![]]).err(),
        Some(PolytopeError::DimensionTooSmall { dim: 0 })
    );
}

// ---------------------------------------------------------------- coords

/// The linear interpolation on [a, b] (module header), for the comparisons below.
fn interpolation(a: &Rational, b: &Rational, x: &Rational) -> Vec<Rational> {
    let len = b.sub(a);
    vec![b.sub(x).div(&len), x.sub(a).div(&len)]
}

#[test]
fn coordinates_on_a_segment_are_the_linear_interpolation() {
    let p = segment(z(-1), z(2));
    let w = p.wachspress();
    // x = 1/3: b = ((2 − 1/3)/3, (1/3 + 1)/3) = (5/9, 4/9); weights 1/(x − a) = 3/4,
    // 1/(b − x) = 3/5 (unit normals); gradients (−1/3, 1/3)
    let c = w.coordinates(&[q(1, 3)], &GRAD).unwrap();
    assert_eq!(c.location, Location::Interior);
    assert_eq!(c.coordinates, vec![q(5, 9), q(4, 9)]);
    assert_eq!(c.weights, vec![q(3, 4), q(3, 5)]);
    assert_eq!(c.gradients, Some(vec![vec![q(-1, 3)], vec![q(1, 3)]]));
    // at the vertices: the delta
    let at_a = w.coordinates(&[z(-1)], &PLAIN).unwrap();
    assert_eq!(at_a.location, Location::Vertex);
    assert_eq!(at_a.coordinates, vec![z(1), z(0)]);
    let at_b = w.coordinates(&[z(2)], &PLAIN).unwrap();
    assert_eq!(at_b.location, Location::Vertex);
    assert_eq!(at_b.coordinates, vec![z(0), z(1)]);
    // every x = k/7 in [−1, 2]: the interpolation formula, partition of unity, linear
    // precision (a b_a + b b_b = x)
    for k in -7..=14 {
        let x = q(k, 7);
        let c = w.coordinates(std::slice::from_ref(&x), &PLAIN).unwrap();
        assert_eq!(c.coordinates, interpolation(&z(-1), &z(2), &x), "x = {k}/7");
        let back = z(-1)
            .mul(&c.coordinates[0])
            .add(&z(2).mul(&c.coordinates[1]));
        assert_eq!(back, x);
    }
    // non-unit normals (−3y ≤ 2, 2y ≤ 5 for [−2/3, 5/2]): at 0, b = ((5/2)/(19/6),
    // (2/3)/(19/6)) = (15/19, 4/19); the weights |n_f|/ℓ_f are 3/2 and 2/5 (ℓ = 2 and 5)
    let r = segment(q(-2, 3), q(5, 2)).wachspress();
    let c = r.coordinates(&[z(0)], &PLAIN).unwrap();
    assert_eq!(c.coordinates, vec![q(15, 19), q(4, 19)]);
    assert_eq!(c.weights, vec![q(3, 2), q(2, 5)]);
}

#[test]
fn exterior_of_a_segment_is_the_same_affine_formula() {
    let w = segment(z(-1), z(2)).wachspress();
    // without --extend: outside is an error naming the facet (2 is facet 1, y ≤ 2)
    assert!(matches!(
        w.coordinates(&[z(3)], &PLAIN),
        Err(CoordError::Outside { facet: 1, .. })
    ));
    // with it: x = 3 → ((2 − 3)/3, (3 + 1)/3) = (−1/3, 4/3); x = −2 → (4/3, −1/3);
    // gradients still (−1/3, 1/3) (the formula is affine)
    for (x, want) in [(z(3), [q(-1, 3), q(4, 3)]), (z(-2), [q(4, 3), q(-1, 3)])] {
        let c = w.coordinates(std::slice::from_ref(&x), &EXTEND).unwrap();
        assert_eq!(c.location, Location::Exterior);
        assert_eq!(c.coordinates, want.to_vec());
        assert_eq!(c.coordinates, interpolation(&z(-1), &z(2), &x));
        assert_eq!(c.gradients, Some(vec![vec![q(-1, 3)], vec![q(1, 3)]]));
    }
    // the exterior weights: signed 1/ℓ: at 3, ℓ_a = 4, ℓ_b = −1 → (1/4, −1)
    let c = w.coordinates(&[z(3)], &EXTEND).unwrap();
    assert_eq!(c.weights, vec![q(1, 4), z(-1)]);
}

#[test]
fn half_line_ray_coordinates() {
    // [1/2, ∞) as the point 1/2 and the ray 1 (module header: b = 1, c = x − a)
    let p = Polytope::from_generators(&[pt(q(1, 2)), Generator::Ray(vec![z(1)])]).unwrap();
    let w = p.wachspress();
    let c = w.coordinates(&[z(3)], &GRAD).unwrap();
    assert_eq!(c.location, Location::Interior);
    assert_eq!(c.coordinates, vec![z(1)]);
    assert_eq!(c.ray_coordinates, vec![q(5, 2)]);
    // the facet −2y ≤ −1 has |n| = 2 and ℓ = 2x − 1 = 5: w = 2/5; eq. (1):
    // (2/5)(1/2 − 3) + μ = 0 → μ = 1
    assert_eq!(c.weights, vec![q(2, 5)]);
    assert_eq!(c.ray_weights, vec![z(1)]);
    // b ≡ 1: its gradient is 0
    assert_eq!(c.gradients, Some(vec![vec![z(0)]]));
    // at the vertex: b = 1, c = 0
    let v = w.coordinates(&[q(1, 2)], &PLAIN).unwrap();
    assert_eq!(v.location, Location::Vertex);
    assert_eq!((v.coordinates, v.ray_coordinates), (vec![z(1)], vec![z(0)]));
    // outside with --extend: x = 0 → c = 0 − 1/2
    let e = w.coordinates(&[z(0)], &EXTEND).unwrap();
    assert_eq!(e.location, Location::Exterior);
    assert_eq!(
        (e.coordinates, e.ray_coordinates),
        (vec![z(1)], vec![q(-1, 2)])
    );
}

#[test]
fn f64_path_on_a_segment() {
    let p = segment(z(-1), z(2));
    let w = p.wachspress();
    // the f64 evaluation of the exact (5/9, 4/9) within the documented relative bound
    // (the float path is not exact; its error bound is part of its contract)
    let c = w.coordinates_f64(&[q(1, 3)], &PLAIN).unwrap();
    let bound = w.f64_relative_error_bound();
    for (got, want) in c.coordinates.iter().zip([5.0 / 9.0, 4.0 / 9.0]) {
        assert!((got - want).abs() <= 2.0 * bound * want, "{got} vs {want}");
    }
    // at a vertex the values are exact
    let v = w.coordinates_f64(&[z(2)], &PLAIN).unwrap();
    assert_eq!(v.coordinates, vec![0.0, 1.0]);
    // the float twin keeps the combinatorics
    let f = Polytope::<f64>::from_exact(&p);
    assert_eq!(f.vertices(), &[vec![-1.0], vec![2.0]]);
    assert_eq!(f.edges(), &[(0, 1)]);
}

// ---------------------------------------------------------------- dual

#[test]
fn polar_dual_of_a_segment() {
    let p = segment(z(-1), z(2));
    // facets in order: (1; −1) i.e. y ≥ −1, then (2; 1). At x = 1/3 the dual vertices
    // n_f/ℓ_f: −1/(4/3) = −3/4 and 1/(5/3) = 3/5: the dual [−1/(x − a), 1/(b − x)]
    let d = p.polar_dual(&[q(1, 3)]).unwrap();
    assert_eq!(d.dual_vertices(), &[vec![q(-3, 4)], vec![q(3, 5)]]);
    // pyramids conv(0, dual facet of v_i): the lengths 3/4 (vertex −1) and 3/5 (vertex 2)
    assert_eq!(d.pyramid_weights(), &[q(3, 4), q(3, 5)]);
    // vol = 3/4 + 3/5 = 27/20 (d = 1: Σ w = d·vol)
    assert_eq!(d.volume(), &q(27, 20));
    // area vectors: outward unit normals of the two points, −1 and +1; Stokes: sum 0
    assert_eq!(d.area_vectors(), &[vec![z(-1)], vec![z(1)]]);
    // around 0: [1/a, 1/b] = [−1, 1/2]
    let d0 = p.polar_dual(&[z(0)]).unwrap();
    assert_eq!(d0.dual_vertices(), &[vec![z(-1)], vec![q(1, 2)]]);
    assert!(polardual::dual::check_all(&d).is_ok());
    // at an endpoint there is no polar dual (x must be interior)
    assert!(p.polar_dual(&[z(2)]).is_err());
}

#[test]
fn polar_dual_of_a_half_line() {
    // [1/2, ∞) at x = 3: P − x = [−5/2, ∞), dual [−2/5, 0]: the vertex −2/ℓ = −2/5 for the
    // facet −2y ≤ −1 (ℓ = 5); its pyramid has length 2/5; the ray's dual facet is the
    // point 0 with area vector +1, μ = (B·r)/|r|² = 1
    let p = Polytope::from_generators(&[pt(q(1, 2)), Generator::Ray(vec![z(1)])]).unwrap();
    let d = p.polar_dual(&[z(3)]).unwrap();
    assert_eq!(d.dual_vertices(), &[vec![q(-2, 5)]]);
    assert_eq!(d.pyramid_weights(), &[q(2, 5)]);
    assert_eq!(d.ray_weights(), &[z(1)]);
    assert_eq!(d.ray_area_vectors(), &[vec![z(1)]]);
    assert!(polardual::dual::check_all(&d).is_ok());
}

// ---------------------------------------------------------------- cone

#[test]
fn one_dimensional_cones() {
    // the ray 1, v = 5: ω = 1/5, μ = 1 (module header); Σ μ r = 1 = ω v
    let c = Cone::from_rays(&[vec![z(1)]]).unwrap();
    let vc = c.vector_coordinates(&[z(5)]).unwrap();
    assert_eq!(vc.location, Location::Interior);
    assert_eq!((vc.mu.clone(), vc.omega.clone()), (vec![z(1)], q(1, 5)));
    assert_eq!(c.vector_coordinates_warren(&[z(5)]).unwrap(), vc);
    // the ray −3, v = −1/2: μ = 1/|r| = 1/3, ω = 1/|v| = 2; (1/3)(−3) = −1 = 2 (−1/2)
    let c = Cone::from_rays(&[vec![z(-3)]]).unwrap();
    let vc = c.vector_coordinates(&[q(-1, 2)]).unwrap();
    assert_eq!((vc.mu, vc.omega), (vec![q(1, 3)], z(2)));
    // v outside (the other side) and v = 0 (the apex) are errors
    assert!(c.vector_coordinates(&[z(1)]).is_err());
    assert!(c.vector_coordinates(&[z(0)]).is_err());
    // the whole line is no pointed cone
    assert!(Cone::from_rays(&[vec![z(1)], vec![z(-1)]]).is_err());
}

// ---------------------------------------------------------------- cdv

#[test]
fn cdv_of_a_segment() {
    // [−1, 2]: M_01 = 1/3, M_00 = −2/(−1·3) = 2/3, M_11 = 1/(2·3) = 1/6 (module header)
    let m = segment(z(-1), z(2)).cdv_matrix().unwrap();
    assert_eq!(
        m.dense(),
        vec![vec![q(2, 3), q(1, 3)], vec![q(1, 3), q(1, 6)]]
    );
    // ω = (−1/a, 1/b) = (1, 1/2)
    assert_eq!(m.omega, vec![z(1), q(1, 2)]);
    let inertia = m.inertia().unwrap().inertia;
    assert_eq!(
        (inertia.positive, inertia.zero, inertia.negative),
        (1, 1, 0)
    );
    assert!(m.checks().all_hold());
    // [−2/3, 5/2], b − a = 19/6: M_01 = 6/19, M_00 = (5/2)/((2/3)(19/6)) = 45/38,
    // M_11 = (2/3)/((5/2)(19/6)) = 8/95; MV = 0: (45/38)(−2/3) + (6/19)(5/2) = 0
    let m = segment(q(-2, 3), q(5, 2)).cdv_matrix().unwrap();
    assert_eq!(
        m.dense(),
        vec![vec![q(45, 38), q(6, 19)], vec![q(6, 19), q(8, 95)]]
    );
    // 0 must be interior; a half-line is unbounded
    assert!(segment(z(1), z(2)).cdv_matrix().is_err());
    let half = Polytope::from_inequalities(&[ineq(-1, 1)]).unwrap();
    assert!(half.cdv_matrix().is_err());
}

// ---------------------------------------------------------------- verify corpus

#[test]
fn corpus_has_one_dimensional_cases_and_every_identity_holds() {
    let cases = polardual::corpus::corpus();
    for name in ["segment_1", "half_line_1_h"] {
        let case = cases.iter().find(|c| c.name == name).expect(name);
        let report = polardual::check::check_case(case);
        assert_eq!(report.dimension, 1);
        assert!(!report.checks.is_empty());
        for c in &report.checks {
            assert!(c.holds, "{name}: {} fails: {:?}", c.identity, c.detail);
        }
    }
}

// ---------------------------------------------------------------- CLI

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_polardual"))
}
fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("the binary runs")
}
static SEQ: AtomicUsize = AtomicUsize::new(0);
fn write_temp(name: &str, text: &str) -> String {
    let n = SEQ.fetch_add(1, Ordering::SeqCst);
    let dir: PathBuf =
        std::env::temp_dir().join(format!("polardual-dim1-{}-{n}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}
fn stdout(o: &Output) -> String {
    assert!(
        o.status.success(),
        "status {:?}, stderr {}",
        o.status,
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout.clone()).unwrap()
}
fn json(o: &Output) -> Value {
    serde_json::from_str(&stdout(o)).unwrap()
}
fn strs(v: &Value) -> Vec<String> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_str().unwrap().to_string())
        .collect()
}
/// One `error:` line naming the file, exit 2.
fn bad_input(o: &Output, file: &str) -> String {
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8(o.stderr.clone()).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("error: "), "{err}");
    assert!(err.contains(file), "{err}");
    err
}

const SEG: &str = "V-representation\nbegin\n2 2 rational\n1 -1\n1 2\nend\n";
const HALF: &str = "V-representation\nbegin\n2 2 rational\n1 1/2\n0 1\nend\n";

#[test]
fn cli_coords_on_a_segment() {
    let f = write_temp("seg.ext", SEG);
    // text: the location then one coordinate per input point row (5/9, 4/9 by hand)
    let out = stdout(&run(&["coords", &f, "--at", "1/3"]));
    assert_eq!(out.lines().last(), Some("interior 5/9 4/9"));
    let j = json(&run(&["coords", &f, "--at", "1/3", "--json", "--gradient"]));
    assert_eq!(j["dimension"], 1);
    let pt = &j["points"][0];
    assert_eq!(pt["location"], "interior");
    assert_eq!(strs(&pt["coordinates"]), ["5/9", "4/9"]);
    assert_eq!(strs(&pt["weights"]), ["3/4", "3/5"]);
    assert_eq!(strs(&pt["gradients"][0]), ["-1/3"]);
    assert_eq!(strs(&pt["gradients"][1]), ["1/3"]);
    // the vertex 2: (0, 1)
    let out = stdout(&run(&["coords", &f, "--at", "2"]));
    assert_eq!(out.lines().last(), Some("vertex 0 1"));
    // outside: exit 2 with one error line; with --extend, (−1/3, 4/3)
    bad_input(&run(&["coords", &f, "--at", "3"]), "--at");
    let out = stdout(&run(&["coords", &f, "--at", "3", "--extend"]));
    assert_eq!(out.lines().last(), Some("exterior -1/3 4/3"));
    // a point file: −1, 0, 1/2 → (1, 0), (2/3, 1/3), (1/2, 1/2)
    let pts = write_temp("pts.txt", "-1\n0\n1/2\n");
    let out = stdout(&run(&["coords", &f, "--points", &pts]));
    let body: Vec<&str> = out.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(body, ["vertex 1 0", "interior 2/3 1/3", "interior 1/2 1/2"]);
    // --f64: the numbers parse and are within a few ulps of 2/3, 1/3 (the float path)
    let out = stdout(&run(&["coords", &f, "--at", "0", "--f64"]));
    let last: Vec<&str> = out.lines().last().unwrap().split(' ').collect();
    assert_eq!(last[0], "interior");
    let got: Vec<f64> = last[1..].iter().map(|s| s.parse().unwrap()).collect();
    assert!((got[0] - 2.0 / 3.0).abs() < 1e-15 && (got[1] - 1.0 / 3.0).abs() < 1e-15);
    // a bad point: two coordinates for dimension 1
    bad_input(&run(&["coords", &f, "--at", "1,2"]), "--at");
}

#[test]
fn cli_hull_dual_cone_cdv_in_dimension_1() {
    let seg = write_temp("seg.ext", SEG);
    // hull: rows `b −a`: y ≥ −1 is "1 1", y ≤ 2 is "2 -1" (primitive, lexicographic)
    let out = stdout(&run(&["hull", &seg]));
    let body: Vec<&str> = out.lines().filter(|l| !l.starts_with('*')).collect();
    assert_eq!(
        body,
        [
            "H-representation",
            "begin",
            "2 2 integer",
            "1 1",
            "2 -1",
            "end"
        ]
    );
    // and back from H
    let ine = write_temp("seg.ine", &out);
    let j = json(&run(&["hull", &ine, "--out", "json"]));
    assert_eq!(j["vertices"], serde_json::json!([["-1"], ["2"]]));
    assert_eq!(j["edges"], serde_json::json!([[0, 1]]));
    // a half-line by H: y ≥ 1/2 is "-1/2 1" (−1/2 + y ≥ 0): vertex 1/2, ray 1
    let half_h = write_temp(
        "half.ine",
        "H-representation\nbegin\n1 2 rational\n-1/2 1\nend\n",
    );
    let j = json(&run(&["hull", &half_h, "--out", "json"]));
    assert_eq!(j["vertices"], serde_json::json!([["1/2"]]));
    assert_eq!(j["rays"], serde_json::json!([["1"]]));
    // the whole line: the existing "contains a line" error
    let line = write_temp(
        "line.ext",
        "V-representation\nbegin\n2 2 rational\n0 1\n0 -1\nend\n",
    );
    let err = bad_input(&run(&["hull", &line]), "line.ext");
    assert!(err.contains("contains a line"), "{err}");

    // dual around 0: [1/a, 1/b] = [−1, 1/2]; at 1/3: [−3/4, 3/5], volume 27/20
    let out = stdout(&run(&["dual", &seg]));
    let body: Vec<&str> = out.lines().filter(|l| !l.starts_with('*')).collect();
    assert_eq!(
        body,
        [
            "V-representation",
            "begin",
            "2 2 rational",
            "1 -1",
            "1 1/2",
            "end"
        ]
    );
    let j = json(&run(&["dual", &seg, "--at", "1/3", "--out", "json"]));
    assert_eq!(j["dual_vertices"], serde_json::json!([["-3/4"], ["3/5"]]));
    assert_eq!(j["volume"], "27/20");
    bad_input(&run(&["dual", &seg, "--at", "2"]), "seg.ext");

    // cone: the ray 1 at v = 5: μ = 1, ω = 1/5
    let cone = write_temp(
        "ray.ext",
        "V-representation\nbegin\n1 2 rational\n0 1\nend\n",
    );
    let j = json(&run(&["cone", &cone, "--vector", "5", "--json"]));
    assert_eq!(strs(&j["mu"]), ["1"]);
    assert_eq!(j["omega"], "1/5");
    bad_input(&run(&["cone", &cone, "--vector", "-1"]), "ray.ext");

    // cdv: M = [[2/3, 1/3], [1/3, 1/6]], inertia (1, 1, 0), every check true
    let j = json(&run(&["cdv", &seg, "--json"]));
    assert_eq!(
        j["matrix"],
        serde_json::json!([["2/3", "1/3"], ["1/3", "1/6"]])
    );
    assert_eq!(
        j["inertia"],
        serde_json::json!({"positive": 1, "zero": 1, "negative": 0})
    );
    for (k, v) in j["checks"].as_object().unwrap() {
        assert_eq!(v, &Value::Bool(true), "check {k}");
    }
    let half = write_temp("half.ext", HALF);
    let err = bad_input(&run(&["cdv", &half]), "half.ext");
    assert!(err.contains("unbounded"), "{err}");
}

#[test]
fn cli_half_line_coords_and_verify() {
    let half = write_temp("half.ext", HALF);
    // x = 3: b = 1, the ray coefficient x − a = 5/2
    let j = json(&run(&["coords", &half, "--at", "3", "--json"]));
    let pt = &j["points"][0];
    assert_eq!(strs(&pt["coordinates"]), ["1"]);
    assert_eq!(strs(&pt["ray_coordinates"]), ["5/2"]);
    // verify: the 1D cases are in the corpus and hold
    let j = json(&run(&["verify", "--json"]));
    for name in ["segment_1", "half_line_1_h"] {
        let case = j["cases"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["name"] == name)
            .unwrap_or_else(|| panic!("{name} in the corpus"));
        assert_eq!(case["dimension"], 1);
        assert!(case["checks"]
            .as_array()
            .unwrap()
            .iter()
            .all(|c| c["holds"] == Value::Bool(true)));
    }
    assert_eq!(j["summary"]["failed"], 0);
}
