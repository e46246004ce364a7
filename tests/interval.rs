//! The interval scalar and the certified evaluation (issue 13, items 1–2).
//!
//! Provenance of every expected value: the exact rational arithmetic of the default backend
//! (an independent route: big integers, no floating point) and the exact Wachspress
//! evaluation (`Wachspress::coordinates`, pinned against closed forms in
//! tests/wachspress*.rs); the `f64` values are those of `Wachspress::coordinates_f64`, the
//! code whose result the enclosures must contain. Every check is an exact containment
//! (`Interval::contains_exact` compares rationals; `contains` compares doubles, exactly).

use polardual::check::sample_points;
use polardual::coordinates::{CoordError, Coordinates, Location, Options};
use polardual::corpus::{corpus, CaseInput};
use polardual::wachspress::Wachspress;
use polardual::{Generator, Interval, Polytope, Rational, Scalar};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

#[cfg(not(feature = "proptest"))]
#[allow(dead_code)]
#[path = "../src/strategies.rs"]
mod strategies;
#[cfg(not(feature = "proptest"))]
use polardual::linalg;
#[cfg(feature = "proptest")]
use polardual::strategies;
use strategies::polytope_with_interior_point;

fn q(p: i64, d: i64) -> Rational {
    Rational::from_ratio(p, d)
}

/// The exact rational of a finite double.
fn exact(x: f64) -> Rational {
    Rational::from_f64(x).expect("finite")
}

/// Hostile operands: huge, tiny, subnormal, straddling 0, point and wide, half-unbounded.
fn operands() -> Vec<Interval> {
    let sub = f64::from_bits(1);
    let third = Interval::enclose(&q(1, 3));
    let mut v = vec![
        Interval::point(0.0).unwrap(),
        Interval::point(1.0).unwrap(),
        Interval::point(-2.5).unwrap(),
        third,
        third.neg(),
        Interval::point(f64::MAX).unwrap(),
        Interval::point(-f64::MAX).unwrap(),
        Interval::point(f64::MIN_POSITIVE).unwrap(),
        Interval::point(sub).unwrap(),
        Interval::point(-sub).unwrap(),
        Interval::point(1e300).unwrap(),
        Interval::point(1e-300).unwrap(),
        Interval::new(-1.0, 3.0).unwrap(),
        Interval::new(0.0, 2.0).unwrap(),
        Interval::new(-5e-324, 1e-300).unwrap(),
        Interval::new(-7.0, -1e-10).unwrap(),
        Interval::new(f64::MAX, f64::INFINITY).unwrap(),
        Interval::new(f64::NEG_INFINITY, -1.0).unwrap(),
        Interval::new(1e308, f64::MAX).unwrap(),
    ];
    v.push(Interval::enclose(&q(1, 10)));
    v
}

/// The finite members of `a` the checks pick: both finite bounds and the midpoint.
fn members(a: &Interval) -> Vec<f64> {
    let mut m: Vec<f64> = [a.lo(), a.hi(), a.mid()]
        .into_iter()
        .filter(|x| x.is_finite())
        .collect();
    if m.is_empty() {
        m.push(0.0);
    }
    m
}

fn well_formed(r: &Interval, what: &str) {
    assert!(
        !r.lo().is_nan() && !r.hi().is_nan(),
        "{what}: NaN bound {r}"
    );
    assert!(r.lo() <= r.hi(), "{what}: lo > hi in {r}");
    assert!(
        r.lo() < f64::INFINITY && r.hi() > f64::NEG_INFINITY,
        "{what}: {r}"
    );
}

#[test]
fn operations_contain_the_exact_and_the_rounded_result() {
    // For x ∈ A, y ∈ B: the exact x∘y (rationals) and the round-to-nearest double
    // x∘y (IEEE) both lie in A∘B; a divisor containing 0 gives the whole line.
    let ops = operands();
    let mut checked = 0;
    for a in &ops {
        for b in &ops {
            let results = [
                ("add", a.add(b)),
                ("sub", a.sub(b)),
                ("mul", a.mul(b)),
                ("div", a.div(b)),
            ];
            for (name, r) in &results {
                well_formed(r, &format!("{a} {name} {b}"));
            }
            if b.contains_zero() {
                assert!(results[3].1.same_bounds(&Interval::ENTIRE), "{a} / {b}");
            }
            for &x in &members(a) {
                for &y in &members(b) {
                    let (ex, ey) = (exact(x), exact(y));
                    let mut cases = vec![
                        ("add", ex.clone().add(&ey), x + y, results[0].1),
                        ("sub", ex.clone().sub(&ey), x - y, results[1].1),
                        ("mul", ex.clone().mul(&ey), x * y, results[2].1),
                    ];
                    if y != 0.0 {
                        cases.push(("div", ex.div(&ey), x / y, results[3].1));
                    }
                    for (name, e, f, r) in cases {
                        assert!(r.contains_exact(&e), "{x} {name} {y}: exact not in {r}");
                        if f.is_finite() {
                            assert!(r.contains(f), "{x} {name} {y}: rounded {f} not in {r}");
                        }
                        checked += 1;
                    }
                }
            }
        }
    }
    assert!(checked > 4000, "{checked}");
}

#[test]
fn overflow_and_underflow_give_valid_bounds() {
    // MAX · 2 overflows: the exact 2·MAX is above MAX, so [MAX, +∞]
    let two = Interval::point(2.0).unwrap();
    let big = Interval::point(f64::MAX).unwrap().mul(&two);
    assert_eq!((big.lo(), big.hi()), (f64::MAX, f64::INFINITY));
    // 2^-1074 / 2 underflows: the exact 2^-1075 lies in [0, 2^-1074]
    let tiny = Interval::point(f64::from_bits(1)).unwrap().div(&two);
    assert!(tiny.contains_exact(&exact(f64::from_bits(1)).div(&q(2, 1))));
    assert!(tiny.lo() <= 0.0 && tiny.hi() >= f64::from_bits(1));
    // 0 · [MAX, ∞] = 0: a bound is a limit of reals, never 0 · ∞ = NaN
    let z = Interval::zero().mul(&big);
    assert!(z.same_bounds(&Interval::zero()), "{z}");
    // [1, 1] / [0, 0] and [−1, 2] / [−1, 1]: undefined, the whole line
    assert!(Interval::one()
        .div(&Interval::zero())
        .same_bounds(&Interval::ENTIRE));
    assert!(Interval::new(-1.0, 2.0)
        .unwrap()
        .div(&Interval::new(-1.0, 1.0).unwrap())
        .same_bounds(&Interval::ENTIRE));
    assert!(Interval::ENTIRE.mid().is_nan());
    assert!(!Interval::ENTIRE.is_bounded());
}

#[test]
fn conversions_are_the_tightest_enclosures() {
    // a rational that is not a double lies strictly between two consecutive doubles
    let ten = q(10, 1);
    let mut huge = q(1, 1);
    for _ in 0..400 {
        huge = huge.mul(&ten);
    }
    let sub3 = exact(f64::from_bits(1)).div(&q(3, 1));
    let big_int = Rational::from_i64((1 << 60) + 1);
    for v in [
        q(1, 3),
        q(-1, 10),
        q(7, 8),
        sub3.clone(),
        huge.clone(),
        huge.neg(),
        big_int.clone(),
        huge.recip(),
    ] {
        let i = Interval::enclose(&v);
        well_formed(&i, "enclose");
        assert!(i.contains_exact(&v), "{v} not in {i}");
        if exact_double(&v) {
            assert_eq!(i.lo(), i.hi());
        } else if i.is_bounded() {
            assert_eq!(i.lo().next_up(), i.hi(), "{v}: {i} is not two neighbours");
        }
    }
    // 7/8 is a double: a point; 10^400 is beyond MAX: [MAX, +∞]
    assert!(Interval::enclose(&q(7, 8)).same_bounds(&Interval::point(0.875).unwrap()));
    let h = Interval::enclose(&huge);
    assert_eq!((h.lo(), h.hi()), (f64::MAX, f64::INFINITY));
    // the Scalar constructors enclose too
    let n = (1i64 << 53) + 1;
    let i = Interval::from_i64(n);
    assert!(i.contains_exact(&Rational::from_i64(n)) && i.lo() < i.hi());
    assert!(Interval::from_ratio(1, 3).same_bounds(&Interval::enclose(&q(1, 3))));
    let d = Interval::from_decimal_ratio("-1", "10").unwrap();
    assert!(d.same_bounds(&Interval::enclose(&q(-1, 10))));
    assert!(Interval::from_f64(f64::NAN).is_none());
    assert!(Interval::from_exact(&big_int).contains_exact(&big_int));
    // certain comparisons only
    let a = Interval::new(0.0, 1.0).unwrap();
    assert_eq!(
        a.partial_cmp(&Interval::point(2.0).unwrap()),
        Some(std::cmp::Ordering::Less)
    );
    assert_eq!(a.partial_cmp(&Interval::point(0.5).unwrap()), None);
    let b = a;
    assert!(a != b, "a wide interval is not certainly equal to itself");
    assert_eq!(a.certain_sign(), None);
}

/// `true` if the rational is exactly a double.
fn exact_double(v: &Rational) -> bool {
    let x = v.to_f64();
    x.is_finite() && exact(x) == *v
}

/// Every value of `iv` contains the exact value of `ex` and the `f64` value of `fl`.
fn check_enclosures(
    iv: &Coordinates<Interval>,
    ex: &Coordinates<Rational>,
    fl: Option<&Coordinates<f64>>,
    what: &str,
) {
    assert_eq!(iv.location, ex.location, "{what}");
    assert_eq!(iv.face, ex.face, "{what}");
    let fields = |c: &Coordinates<Interval>| {
        let mut v = vec![
            c.weights.clone(),
            c.coordinates.clone(),
            c.ray_weights.clone(),
            c.ray_coordinates.clone(),
        ];
        v.extend(c.gradients.iter().flatten().cloned());
        v
    };
    let exf = {
        let mut v = vec![
            ex.weights.clone(),
            ex.coordinates.clone(),
            ex.ray_weights.clone(),
            ex.ray_coordinates.clone(),
        ];
        v.extend(ex.gradients.iter().flatten().cloned());
        v
    };
    let ivf = fields(iv);
    assert_eq!(
        ivf.len(),
        exf.len(),
        "{what}: gradients present in both or neither"
    );
    for (k, (iv_row, ex_row)) in ivf.iter().zip(&exf).enumerate() {
        assert_eq!(iv_row.len(), ex_row.len());
        for (j, (i, e)) in iv_row.iter().zip(ex_row).enumerate() {
            well_formed(i, what);
            assert!(
                i.contains_exact(e),
                "{what}: field {k}[{j}] exact {e} not in {i}"
            );
        }
    }
    if let Some(fl) = fl {
        let mut flf = vec![
            fl.weights.clone(),
            fl.coordinates.clone(),
            fl.ray_weights.clone(),
            fl.ray_coordinates.clone(),
        ];
        flf.extend(fl.gradients.iter().flatten().cloned());
        assert_eq!(ivf.len(), flf.len(), "{what}");
        for (k, (iv_row, fl_row)) in ivf.iter().zip(&flf).enumerate() {
            for (j, (i, &f)) in iv_row.iter().zip(fl_row).enumerate() {
                assert!(i.contains(f), "{what}: field {k}[{j}] f64 {f:e} not in {i}");
            }
        }
    }
}

/// Exact, `f64` and interval evaluation at `x` (interval both with and without the
/// filter), compared; `false` if the exact evaluation refuses the point.
fn compare_at(w: &Wachspress<Rational>, x: &[Rational], opts: &Options, what: &str) -> bool {
    let ex = match w.coordinates(x, opts) {
        Ok(c) => c,
        Err(e) => {
            // the interval path refuses the same points with the same error
            let iv = w.coordinates_interval(x, opts);
            assert_eq!(iv.err(), Some(e), "{what}");
            return false;
        }
    };
    let fl = w.coordinates_f64(x, opts).ok();
    for filter in [true, false] {
        let (iv, _) = w
            .coordinates_interval_located(x, opts, filter)
            .unwrap_or_else(|e| panic!("{what}: {e}"));
        check_enclosures(&iv, &ex, fl.as_ref(), what);
    }
    true
}

#[test]
fn corpus_enclosures_contain_exact_and_f64() {
    // every corpus polytope up to 5D, at its deterministic samples (interior, facet, edge,
    // vertex points), with gradients, and two exterior points with the extension
    let mut points = 0;
    for case in corpus() {
        let built = match &case.input {
            CaseInput::Generators(r) => Polytope::from_generators(r),
            CaseInput::Inequalities(r) => Polytope::from_inequalities(r),
        };
        let Ok(p) = built else { continue };
        if p.dim() > 5 || p.vertices().len() > 40 {
            continue;
        }
        let Ok(w) = p.try_wachspress(20_000) else {
            continue;
        };
        let grad = Options {
            gradient: true,
            extend: false,
        };
        for (kind, x) in sample_points(&p) {
            let what = format!("{} {}", case.name, kind.label());
            let opts = if kind.is_interior() {
                grad
            } else {
                Options::default()
            };
            points += usize::from(compare_at(&w, &x, &opts, &what));
        }
        // exterior: the first vertex pushed away from the centroid, twice as far
        let v = &p.vertices()[0];
        let n = Rational::from_i64(p.vertices().len() as i64);
        let c: Vec<Rational> = (0..p.dim())
            .map(|k| {
                p.vertices()
                    .iter()
                    .fold(Rational::zero(), |s, u| s.add(&u[k]))
                    .div(&n)
            })
            .collect();
        for t in [q(3, 2), q(7, 3)] {
            let x: Vec<Rational> = v
                .iter()
                .zip(&c)
                .map(|(vi, ci)| ci.add(&vi.sub(ci).mul(&t)))
                .collect();
            let ext = Options {
                gradient: true,
                extend: true,
            };
            compare_at(&w, &x, &ext, &format!("{} exterior {t}", case.name));
        }
    }
    assert!(points > 200, "{points}");
}

#[test]
fn random_polytopes_2_to_5d() {
    // random integer polytopes (the crate's strategy) at their centroid with gradients,
    // and at two exterior points with the extension
    for dim in 2..=5 {
        let cases = if dim <= 3 { 24 } else { 8 };
        let mut runner = TestRunner::new(Config {
            cases,
            failure_persistence: None,
            ..Config::default()
        });
        runner
            .run(&polytope_with_interior_point(dim), |(pts, x)| {
                let p = Polytope::from_vertices(&pts).unwrap();
                let Ok(w) = p.try_wachspress(20_000) else {
                    return Ok(());
                };
                let grad = Options {
                    gradient: true,
                    extend: false,
                };
                compare_at(&w, &x, &grad, "centroid");
                let ext = Options {
                    gradient: true,
                    extend: true,
                };
                for s in [q(5, 1), q(-3, 2)] {
                    let y: Vec<Rational> = x
                        .iter()
                        .zip(&pts[0])
                        .map(|(xi, vi)| xi.add(&vi.sub(xi).mul(&s)))
                        .collect();
                    compare_at(&w, &y, &ext, "exterior");
                }
                prop_assert!(true);
                Ok(())
            })
            .unwrap();
    }
}

/// The quadrilateral (0,0), (2,0), (1,1), (0,1): bottom y = 0 and top y = 1 are parallel,
/// left x = 0 and right x + y = 2 meet at (0, 2), so the adjoint (the denominator of the
/// exterior extension) vanishes on the line through (0, 2) parallel to the x-axis: y = 2.
fn trapezoid() -> Wachspress<Rational> {
    let v = [[0, 0], [2, 0], [1, 1], [0, 1]];
    let rows: Vec<Vec<Rational>> = v
        .iter()
        .map(|r| r.iter().map(|&c| q(c, 1)).collect())
        .collect();
    Polytope::from_vertices(&rows).unwrap().wachspress()
}

#[test]
fn near_a_pole_the_enclosure_widens_and_the_pole_is_an_error() {
    let w = trapezoid();
    let ext = Options {
        gradient: false,
        extend: true,
    };
    // on y = 2 (exactly the pole, decided exactly): an error, as on the exact path
    let pole = [q(1, 2), q(2, 1)];
    assert_eq!(w.coordinates(&pole, &ext).err(), Some(CoordError::Pole));
    assert_eq!(
        w.coordinates_interval(&pole, &ext).err(),
        Some(CoordError::Pole)
    );
    // 2^-40 above it: still an enclosure of the exact value, but a wide one
    let eps = Rational::from_f64(2f64.powi(-40)).unwrap();
    let near = [q(1, 2), q(2, 1).add(&eps)];
    assert!(compare_at(&w, &near, &ext, "near the pole"));
    let c = w.coordinates_interval(&near, &ext).unwrap();
    assert_eq!(c.location, Location::Exterior);
    let widest = c
        .coordinates
        .iter()
        .map(Interval::width)
        .fold(0.0, f64::max);
    let far = w
        .coordinates_interval(&[q(1, 2), q(5, 1)], &ext)
        .unwrap()
        .coordinates
        .iter()
        .map(Interval::width)
        .fold(0.0, f64::max);
    assert!(widest > 1e6 * far, "near {widest:e}, far {far:e}");
}

#[test]
fn pentagon_interior_point() {
    // MATH.md (CGAL's docs and tests): the pentagon (0,0), (1,0), (5/4,3/4), (1/2,3/2),
    // (−1/4,3/4) at (1/2,1/2) has Wachspress coordinates 1/4, 1/4, 1/6, 1/6, 1/6
    let rows = vec![
        vec![q(0, 1), q(0, 1)],
        vec![q(1, 1), q(0, 1)],
        vec![q(5, 4), q(3, 4)],
        vec![q(1, 2), q(3, 2)],
        vec![q(-1, 4), q(3, 4)],
    ];
    let w = Polytope::from_vertices(&rows).unwrap().wachspress();
    let c = w
        .coordinates_interval(&[q(1, 2), q(1, 2)], &Options::default())
        .unwrap();
    let expected = [q(1, 4), q(1, 4), q(1, 6), q(1, 6), q(1, 6)];
    for (i, e) in c.coordinates.iter().zip(&expected) {
        assert!(i.contains_exact(e), "{e} not in {i}");
        assert!(i.width() <= 1e-14, "{i}");
    }
}
