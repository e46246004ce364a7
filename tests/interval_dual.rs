//! The polar dual and the cone's vector coordinates through the generic [`DualPlan`]
//! (issue 13, item 1 for the dual and the cone): on exact rationals it is the integer route
//! of `polar_dual` (`==` on every number), on [`Interval`] every enclosure contains the exact
//! value, and the `f64` run of the same operation sequence lies in every enclosure; the
//! orientations the plan decides once at its reference point are those at other interior
//! points (proofs/interval-inclusion.md, "The polar dual and the cone").
//!
//! Provenance of every expected value: `polar_dual` (the fraction-free integer route, pinned
//! against the naive rational elimination in src/dual.rs and against Warren's closed form by
//! `verify`) and `Cone::vector_coordinates` (pinned against the closed forms of MATH.md in
//! tests/cone.rs); the `f64` values are those of `DualPlan::evaluate_f64`, the code whose
//! results the enclosures must contain. Containment is decided exactly
//! (`Interval::contains_exact` compares rationals, `contains` compares doubles).

use polardual::check::sample_points;
use polardual::cone::Cone;
use polardual::coordinates::Location;
use polardual::corpus::{corpus, CaseInput};
use polardual::dual::{polar_dual, DualError, DualPlan, DualValues};
use polardual::{Interval, Polytope, Rational, Scalar};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

#[cfg(not(feature = "proptest"))]
#[allow(dead_code)]
#[path = "../src/strategies.rs"]
mod strategies;
#[cfg(feature = "proptest")]
use polardual::strategies;
#[cfg(not(feature = "proptest"))]
use polardual::{linalg, Generator};
use strategies::{pointed_cone, polytope_with_interior_point};

fn q(p: i64, d: i64) -> Rational {
    Rational::from_ratio(p, d)
}

/// A fixed pseudo-random sequence in `1..=m`.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self, m: u64) -> i64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 33) % m + 1) as i64
    }
}

/// `Σ λ_i v_i / Σ λ_i + Σ μ_j r_j` with every `λ_i`, `μ_j > 0`: strictly inside `P` (a
/// facet through it would hold every vertex and every ray).
fn interior_point(p: &Polytope<Rational>, rng: &mut Lcg) -> Vec<Rational> {
    let d = p.dim();
    let lam: Vec<Rational> = p.vertices().iter().map(|_| q(rng.next(50), 1)).collect();
    let tot = lam.iter().fold(Rational::zero(), |s, l| s.add(l));
    let mut x: Vec<Rational> = (0..d)
        .map(|k| {
            p.vertices()
                .iter()
                .zip(&lam)
                .fold(Rational::zero(), |s, (v, l)| s.add(&v[k].mul(l)))
                .div(&tot)
        })
        .collect();
    for r in p.rays() {
        let mu = q(rng.next(9), rng.next(7));
        for (xk, rk) in x.iter_mut().zip(r) {
            *xk = xk.add(&rk.mul(&mu));
        }
    }
    x
}

fn enclosed_vec(iv: &[Interval], e: &[Rational], f: &[f64], what: &str) {
    assert_eq!(iv.len(), e.len(), "{what}");
    for (k, ((b, e), f)) in iv.iter().zip(e).zip(f).enumerate() {
        assert!(
            b.contains_exact(e),
            "{what} [{k}]: exact {} outside {b}",
            e.to_exact_string()
        );
        assert!(b.contains(*f), "{what} [{k}]: f64 {f:e} outside {b}");
    }
}

fn enclosed_mat(iv: &[Vec<Interval>], e: &[Vec<Rational>], f: &[Vec<f64>], what: &str) {
    assert_eq!(iv.len(), e.len(), "{what}");
    for (k, ((b, e), f)) in iv.iter().zip(e).zip(f).enumerate() {
        enclosed_vec(b, e, f, &format!("{what} {k}"));
    }
}

/// The plan at `x`: rationals `==` the integer route, enclosures containing the exact and
/// the `f64` values, the orientations at `x` those of the plan. `false` if `x` is not
/// interior (then all three refuse it alike).
fn compare_at(
    p: &Polytope<Rational>,
    plan: &DualPlan<Rational>,
    x: &[Rational],
    what: &str,
) -> bool {
    let exact = match polar_dual(p, x) {
        Ok(e) => e,
        Err(e) => {
            assert!(matches!(e, DualError::NotInterior { .. }), "{what}: {e}");
            assert_eq!(plan.evaluate_exact(x).err(), Some(e.clone()), "{what}");
            assert_eq!(plan.evaluate_interval(x).err(), Some(e), "{what}");
            return false;
        }
    };
    let g: DualValues<Rational> = plan.evaluate_exact(x).unwrap();
    assert_eq!(
        g.pyramid_weights, exact.pyramid_weights,
        "{what}: pyramid weights"
    );
    assert_eq!(g.area_vectors, exact.area_vectors, "{what}: area vectors");
    assert_eq!(
        g.ray_area_vectors, exact.ray_area_vectors,
        "{what}: ray area vectors"
    );
    assert_eq!(g.ray_weights, exact.ray_weights, "{what}: ray weights");
    assert_eq!(g.volume, exact.volume, "{what}: volume");
    assert_eq!(
        g.dual_vertices, exact.dual_vertices,
        "{what}: dual vertices"
    );
    assert_eq!(g.coordinates(), exact.coordinates(), "{what}: coordinates");
    assert_eq!(
        g.origin_is_dual_vertex,
        exact.origin_vertex.is_some(),
        "{what}"
    );
    let iv = plan.evaluate_interval(x).unwrap();
    let f = plan.evaluate_f64(x).unwrap();
    enclosed_vec(
        &iv.pyramid_weights,
        &exact.pyramid_weights,
        &f.pyramid_weights,
        &format!("{what}: w"),
    );
    enclosed_mat(
        &iv.area_vectors,
        &exact.area_vectors,
        &f.area_vectors,
        &format!("{what}: A"),
    );
    enclosed_mat(
        &iv.ray_area_vectors,
        &exact.ray_area_vectors,
        &f.ray_area_vectors,
        &format!("{what}: B"),
    );
    enclosed_vec(
        &iv.ray_weights,
        &exact.ray_weights,
        &f.ray_weights,
        &format!("{what}: mu"),
    );
    enclosed_vec(
        &[iv.volume],
        std::slice::from_ref(&exact.volume),
        &[f.volume],
        &format!("{what}: volume"),
    );
    enclosed_mat(
        &iv.dual_vertices,
        &exact.dual_vertices,
        &f.dual_vertices,
        &format!("{what}: p_f"),
    );
    enclosed_vec(
        &iv.coordinates(),
        &exact.coordinates(),
        &f.coordinates(),
        &format!("{what}: b"),
    );
    assert_eq!(
        plan.check_orientations(x),
        Ok(Ok(())),
        "{what}: orientations"
    );
    true
}

#[test]
fn corpus_plan_is_the_exact_route_and_encloses_it() {
    // every corpus polyhedron up to 5D (bounded and unbounded) at its interior samples and
    // at three pseudo-random interior points; boundary samples are refused like polar_dual
    let mut rng = Lcg(13);
    let (mut points, mut unbounded) = (0, 0);
    for case in corpus() {
        let built = match &case.input {
            CaseInput::Generators(r) => Polytope::from_generators(r),
            CaseInput::Inequalities(r) => Polytope::from_inequalities(r),
        };
        let Ok(p) = built else { continue };
        if p.dim() > 5 || p.facets().len() > 40 {
            continue;
        }
        let Ok(plan) = DualPlan::new_within(&p, 20_000) else {
            continue;
        };
        for (kind, x) in sample_points(&p) {
            let what = format!("{} {}", case.name, kind.label());
            let inside = compare_at(&p, &plan, &x, &what);
            assert_eq!(inside, kind.is_interior(), "{what}");
            points += usize::from(inside);
        }
        for k in 0..3 {
            let x = interior_point(&p, &mut rng);
            assert!(compare_at(
                &p,
                &plan,
                &x,
                &format!("{} random {k}", case.name)
            ));
            points += 1;
        }
        unbounded += usize::from(!p.is_bounded());
    }
    assert!(
        points > 150 && unbounded >= 3,
        "{points} points, {unbounded} unbounded"
    );
}

#[test]
fn random_polytopes_2_to_5d() {
    // random integer polytopes (the crate's strategy) at their centroid and at two
    // pseudo-random interior points
    for dim in 2..=5 {
        let cases = if dim <= 3 { 16 } else { 6 };
        let mut runner = TestRunner::new(Config {
            cases,
            failure_persistence: None,
            ..Config::default()
        });
        runner
            .run(&polytope_with_interior_point(dim), |(pts, x)| {
                let p = Polytope::from_vertices(&pts).unwrap();
                let Ok(plan) = DualPlan::new_within(&p, 20_000) else {
                    return Ok(());
                };
                prop_assert!(compare_at(&p, &plan, &x, "centroid"));
                let mut rng = Lcg(2026 + pts.len() as u64);
                for _ in 0..2 {
                    let y = interior_point(&p, &mut rng);
                    prop_assert!(compare_at(&p, &plan, &y, "random"));
                }
                Ok(())
            })
            .unwrap();
    }
}

#[test]
fn plan_refuses_what_polar_dual_refuses() {
    // the unit square: a point on a facet and a point outside, and a wrong dimension
    let sq: Vec<Vec<Rational>> = [[0, 0], [1, 0], [1, 1], [0, 1]]
        .iter()
        .map(|v| v.iter().map(|&c| q(c, 1)).collect())
        .collect();
    let p = Polytope::from_vertices(&sq).unwrap();
    let plan = DualPlan::new(&p).unwrap();
    for x in [
        vec![q(1, 2), q(0, 1)],
        vec![q(2, 1), q(1, 2)],
        vec![q(1, 2)],
    ] {
        let e = polar_dual(&p, &x).unwrap_err();
        assert_eq!(plan.evaluate_interval(&x).unwrap_err(), e);
        assert_eq!(plan.check_orientations(&x).unwrap_err(), e);
    }
    // the square's dual at its centre (1/2, 1/2): the diamond with vertices ±2e_k, four
    // pyramids of weight 2 · area(conv(0, 2e_1, 2e_2)) = 4 each, volume 8 (by hand)
    let c = [q(1, 2), q(1, 2)];
    let g = plan.evaluate_exact(&c).unwrap();
    assert_eq!(g.pyramid_weights, vec![q(4, 1); 4]);
    assert_eq!(g.volume, q(8, 1));
}

/// The cone's three plan routes at `v` against the exact route: rationals `==`, the
/// enclosures containing the exact and the `f64` values; the exact location and face.
fn compare_cone_at(cone: &Cone<Rational>, v: &[Rational], what: &str) {
    let exact = cone.vector_coordinates(v).unwrap();
    assert_eq!(cone.vector_coordinates_plan(v).unwrap(), exact, "{what}");
    let iv = cone.vector_coordinates_interval(v).unwrap();
    let f = cone.vector_coordinates_f64(v).unwrap();
    assert_eq!(
        (iv.location, &iv.face),
        (exact.location, &exact.face),
        "{what}"
    );
    assert_eq!(
        (f.location, &f.face),
        (exact.location, &exact.face),
        "{what}"
    );
    enclosed_vec(&iv.mu, &exact.mu, &f.mu, &format!("{what}: mu"));
    enclosed_vec(
        &[iv.omega],
        &[exact.omega],
        &[f.omega],
        &format!("{what}: omega"),
    );
}

#[test]
fn cone_interval_inside_and_on_faces() {
    // by hand: the quadrant cone(e_1, e_2) at v = (1, 1) has μ = (1, 1), ω = 1 (MATH.md,
    // d = 2: μ_1 = 1/Det[r_1, v], μ_2 = 1/Det[v, r_2], ω = Det[r_1, r_2]/(Det[r_1,v] Det[v,r_2]));
    // with r_1 = (2, 0) the coefficient on the input row halves (the scale)
    let qv = |v: &[i64]| v.iter().map(|&c| q(c, 1)).collect::<Vec<_>>();
    let c = Cone::from_rays(&[qv(&[2, 0]), qv(&[0, 1])]).unwrap();
    let iv = c.vector_coordinates_interval(&qv(&[1, 1])).unwrap();
    assert!(iv.mu[0].contains_exact(&q(1, 2)) && iv.mu[1].contains_exact(&q(1, 1)));
    assert!(iv.omega.contains_exact(&q(1, 1)));
    // the orthant at (1, 1, 0) (boundary: the facet cone(e_1, e_2), the quadrant again) and
    // at (0, 0, 3) on the ray e_3 (ω = 1, μ_3 = 3, the documented convention)
    let o = Cone::from_rays(&[qv(&[1, 0, 0]), qv(&[0, 1, 0]), qv(&[0, 0, 1])]).unwrap();
    let b = o.vector_coordinates_interval(&qv(&[1, 1, 0])).unwrap();
    assert_eq!(b.location, Location::Boundary);
    assert!(b
        .mu
        .iter()
        .zip(qv(&[1, 1, 0]))
        .all(|(i, e)| i.contains_exact(&e)));
    let r = o.vector_coordinates_interval(&qv(&[0, 0, 3])).unwrap();
    assert!(r.mu[2].contains_exact(&q(3, 1)) && r.omega.contains_exact(&q(1, 1)));
    assert_eq!(
        o.vector_coordinates_interval(&qv(&[1, -1, 0])).unwrap_err(),
        o.vector_coordinates(&qv(&[1, -1, 0])).unwrap_err()
    );
    // random pointed cones in 2..5D: an interior vector (a combination of all rays with
    // positive weights), a vector inside facet 0 and one on ray 0
    for dim in 2..=5usize {
        let cases = if dim <= 3 { 12 } else { 4 };
        let mut runner = TestRunner::new(Config {
            cases,
            failure_persistence: None,
            ..Config::default()
        });
        runner
            .run(&pointed_cone(dim), |rows| {
                let cone = Cone::from_generators(&rows).unwrap();
                let p = cone.polyhedron();
                let mut rng = Lcg(7 + rows.len() as u64);
                let comb = |rays: &[usize], rng: &mut Lcg| -> Vec<Rational> {
                    let lam: Vec<Rational> =
                        rays.iter().map(|_| q(rng.next(9), rng.next(4))).collect();
                    (0..dim)
                        .map(|k| {
                            rays.iter()
                                .zip(&lam)
                                .fold(Rational::zero(), |s, (&r, l)| s.add(&p.rays()[r][k].mul(l)))
                        })
                        .collect()
                };
                let all: Vec<usize> = (0..p.rays().len()).collect();
                compare_cone_at(&cone, &comb(&all, &mut rng), "interior");
                compare_cone_at(&cone, &comb(&p.facet_rays()[0], &mut rng), "facet 0");
                compare_cone_at(&cone, &comb(&[0], &mut rng), "ray 0");
                Ok(())
            })
            .unwrap();
    }
}

/// One `[lo,hi]` token of a text output, parsed by Rust's correctly rounded `f64` parser.
fn pair(t: &str) -> (Rational, Rational) {
    let (lo, hi) = t
        .strip_prefix('[')
        .and_then(|t| t.strip_suffix(']'))
        .and_then(|t| t.split_once(','))
        .unwrap_or_else(|| panic!("not an interval: {t}"));
    let r = |x: &str| Rational::from_f64(x.parse().unwrap()).unwrap();
    (r(lo), r(hi))
}

fn inside(t: &str, e: &Rational) -> bool {
    let (lo, hi) = pair(t);
    lo <= *e && *e <= hi
}

fn run(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_polardual"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn dual_and_cone_interval_from_the_command_line() {
    let dir = std::env::temp_dir().join(format!("polardual-interval-dual-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let rect = dir.join("rect.ext");
    std::fs::write(
        &rect,
        "V-representation\nbegin\n4 3 integer\n1 0 0\n1 2 0\n1 2 1\n1 0 1\nend\n",
    )
    .unwrap();
    let rect = rect.to_str().unwrap();
    let out = run(&["dual", rect, "--at", "1/2,1/3", "--interval"]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).unwrap();
    // the rectangle [0,2]×[0,1] at (1/2, 1/3): Wachspress coordinates are bilinear (by
    // hand): (1 − x/2)(1 − y) = 1/2, (x/2)(1 − y) = 1/6, (x/2) y = 1/12, (1 − x/2) y = 1/4;
    // the pyramid weights and the volume are the exact route's (`dual --out json`)
    let json: serde_json::Value =
        serde_json::from_slice(&run(&["dual", rect, "--at", "1/2,1/3", "--out", "json"]).stdout)
            .unwrap();
    let exact = |v: &serde_json::Value| {
        let s = v.as_str().unwrap();
        polardual::io::parse_number::<Rational>(s).unwrap()
    };
    let b = [q(1, 2), q(1, 6), q(1, 12), q(1, 4)];
    let vertex_lines: Vec<&str> = text.lines().filter(|l| l.starts_with("vertex ")).collect();
    assert_eq!(vertex_lines.len(), 4, "{text}");
    for (i, line) in vertex_lines.iter().enumerate() {
        let t: Vec<&str> = line.split(' ').collect();
        assert_eq!(
            (t[2], t[4], t[6]),
            ("weight", "coordinate", "area"),
            "{line}"
        );
        assert!(inside(t[3], &exact(&json["pyramid_weights"][i])), "{line}");
        assert!(inside(t[5], &b[i]), "{line}");
        for k in 0..2 {
            assert!(
                inside(t[7 + k], &exact(&json["area_vectors"][i][k])),
                "{line}"
            );
        }
    }
    let volume = text
        .lines()
        .find_map(|l| l.strip_prefix("volume "))
        .unwrap();
    assert!(inside(volume, &exact(&json["volume"])));
    // JSON: the exact combinatorial fields as in the exact output, the enclosures added
    let ji: serde_json::Value = serde_json::from_slice(
        &run(&[
            "dual",
            rect,
            "--at",
            "1/2,1/3",
            "--out",
            "json",
            "--interval",
        ])
        .stdout,
    )
    .unwrap();
    for key in [
        "dimension",
        "x",
        "vertices",
        "rays",
        "origin_is_dual_vertex",
    ] {
        assert_eq!(ji[key], json[key], "{key}");
    }
    assert_eq!(ji["pyramid_weight_intervals"].as_array().unwrap().len(), 4);
    assert!(ji["max_width"].as_f64().unwrap() < 1e-12);
    // unusable flags and bad points: one error line, exit 2
    for args in [
        vec![
            "dual",
            rect,
            "--out",
            "ext",
            "--interval",
            "--at",
            "1/2,1/3",
        ],
        vec!["dual", rect, "--at", "2,1/3", "--interval"],
    ] {
        let out = run(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(
            err.starts_with("error: ") && err.lines().count() == 1,
            "{err}"
        );
    }
    // the cone: the orthant at (1, 2, 3) (interior) and (1, 2, 0) (on the facet y_3 = 0),
    // against the exact command's own numbers
    let orth = dir.join("orth.ext");
    std::fs::write(
        &orth,
        "V-representation\nbegin\n3 4 integer\n0 1 0 0\n0 0 1 0\n0 0 0 1\nend\n",
    )
    .unwrap();
    let orth = orth.to_str().unwrap();
    for v in ["1,2,3", "1,2,0"] {
        let e = String::from_utf8(run(&["cone", orth, "--vector", v]).stdout).unwrap();
        let i =
            String::from_utf8(run(&["cone", orth, "--vector", v, "--interval"]).stdout).unwrap();
        let field = |s: &str, k: &str| -> Vec<String> {
            let line = s.lines().find(|l| l.starts_with(k)).unwrap();
            line.split(' ').skip(1).map(str::to_string).collect()
        };
        assert_eq!(field(&e, "location"), field(&i, "location"));
        for k in ["omega ", "mu "] {
            let (ev, iv) = (field(&e, k), field(&i, k));
            assert_eq!(ev.len(), iv.len());
            for (a, b) in ev.iter().zip(&iv) {
                let a = polardual::io::parse_number::<Rational>(a).unwrap();
                assert!(inside(b, &a), "{v} {k}: {a:?} outside {b}");
            }
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}
