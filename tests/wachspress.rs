//! Wachspress coordinates: exact reference values and identities.

use polardual::wachspress::{CoordError, Location, Options};
use polardual::{Generator, Polytope, Rational, Scalar};

fn r(p: i64, q: i64) -> Rational {
    Rational::from_ratio(p, q)
}
fn pts(v: &[&[(i64, i64)]]) -> Vec<Vec<Rational>> {
    v.iter()
        .map(|p| p.iter().map(|&(a, b)| r(a, b)).collect())
        .collect()
}
fn ints(v: &[Vec<i64>]) -> Vec<Vec<Rational>> {
    v.iter()
        .map(|p| p.iter().map(|&a| r(a, 1)).collect())
        .collect()
}

/// Σ b = 1 and Σ b_i v_i = x, exactly.
fn assert_identities(p: &Polytope<Rational>, x: &[Rational], b: &[Rational]) {
    let total = b.iter().fold(Rational::zero(), |s, v| s.add(v));
    assert_eq!(total, Rational::one(), "partition of unity");
    for k in 0..p.dim() {
        let s = b
            .iter()
            .zip(p.vertices())
            .fold(Rational::zero(), |s, (bi, v)| s.add(&bi.mul(&v[k])));
        assert_eq!(s, x[k], "linear precision, coordinate {k}");
    }
}

#[test]
fn cgal_pentagon() {
    // CGAL Barycentric_coordinates_2 documentation/tests (MATH.md, public reference values):
    // the pentagon (0,0),(1,0),(5/4,3/4),(1/2,3/2),(−1/4,3/4) at (1/2,1/2) has Wachspress
    // coordinates 1/4, 1/4, 1/6, 1/6, 1/6
    let p = Polytope::from_vertices(&pts(&[
        &[(0, 1), (0, 1)],
        &[(1, 1), (0, 1)],
        &[(5, 4), (3, 4)],
        &[(1, 2), (3, 2)],
        &[(-1, 4), (3, 4)],
    ]))
    .unwrap();
    let x = vec![r(1, 2), r(1, 2)];
    let c = p.wachspress().coordinates(&x, &Options::default()).unwrap();
    assert_eq!(c.location, Location::Interior);
    assert_eq!(
        c.coordinates,
        vec![r(1, 4), r(1, 4), r(1, 6), r(1, 6), r(1, 6)]
    );
}

#[test]
fn calls_without_options_use_the_defaults() {
    // the CGAL pentagon of `cgal_pentagon`: at (1/2, 1/2) the coordinates are
    // 1/4, 1/4, 1/6, 1/6, 1/6 (CGAL's published values)
    let p = Polytope::from_vertices(&pts(&[
        &[(0, 1), (0, 1)],
        &[(1, 1), (0, 1)],
        &[(5, 4), (3, 4)],
        &[(1, 2), (3, 2)],
        &[(-1, 4), (3, 4)],
    ]))
    .unwrap();
    let x = vec![r(1, 2), r(1, 2)];
    let expected = vec![r(1, 4), r(1, 4), r(1, 6), r(1, 6), r(1, 6)];
    let c = p.wachspress_at(&x).unwrap();
    assert_eq!(c.coordinates, expected);
    assert_eq!(c.gradients, None, "no gradients by default");
    let w = p.wachspress();
    assert_eq!(w.at(&x).unwrap(), c);
    assert_eq!(
        w.at_f64(&x).unwrap(),
        w.coordinates_f64(&x, &Options::default()).unwrap()
    );
    // inside, each f64 coordinate is within the documented relative bound γ_N of the exact
    let gamma = w.f64_relative_error_bound();
    for (b, e) in w.at_f64(&x).unwrap().coordinates.iter().zip(&expected) {
        assert!((b - e.to_f64()).abs() <= gamma * e.to_f64(), "{b} vs {e:?}");
    }
    // (2, 0) violates the facet through (1, 0) and (5/4, 3/4): refused without --extend
    assert!(matches!(
        w.at(&[r(2, 1), r(0, 1)]),
        Err(CoordError::Outside { .. })
    ));
    assert!(matches!(
        p.wachspress_at(&[r(1, 2)]),
        Err(CoordError::WrongDimension {
            expected: 2,
            got: 1
        })
    ));
}

#[test]
fn cube_gives_the_trilinear_interpolant() {
    // MATH.md: on [−1,1]^3, b_v(x) = Π_k (1 + v_k x_k)/8
    let mut v = Vec::new();
    for m in 0..8 {
        v.push(
            (0..3)
                .map(|k| if m >> k & 1 == 1 { 1 } else { -1 })
                .collect::<Vec<i64>>(),
        );
    }
    let p = Polytope::from_vertices(&ints(&v)).unwrap();
    let w = p.wachspress();
    for x in [
        [r(1, 3), r(-1, 5), r(2, 7)],
        [r(0, 1), r(0, 1), r(0, 1)],
        [r(-9, 10), r(1, 2), r(3, 4)],
    ] {
        let c = w.coordinates(&x, &Options::default()).unwrap();
        for (i, vi) in v.iter().enumerate() {
            let expect = (0..3).fold(r(1, 8), |acc, k| {
                acc.mul(&Rational::one().add(&r(vi[k], 1).mul(&x[k])))
            });
            assert_eq!(c.coordinates[i], expect);
        }
        assert_identities(&p, &x, &c.coordinates);
    }
}

#[test]
fn non_simple_vertices_octahedron_and_square_pyramid() {
    let oct = ints(&[
        vec![1, 0, 0],
        vec![-1, 0, 0],
        vec![0, 1, 0],
        vec![0, -1, 0],
        vec![0, 0, 1],
        vec![0, 0, -1],
    ]);
    let pyr = ints(&[
        vec![-1, -1, 0],
        vec![1, -1, 0],
        vec![1, 1, 0],
        vec![-1, 1, 0],
        vec![0, 0, 1],
    ]);
    for (v, x) in [
        (oct, vec![r(1, 5), r(-1, 7), r(1, 3)]),
        (pyr, vec![r(1, 5), r(-1, 7), r(1, 3)]),
    ] {
        let p = Polytope::from_vertices(&v).unwrap();
        let c = p
            .wachspress()
            .coordinates(
                &x,
                &Options {
                    gradient: true,
                    extend: false,
                },
            )
            .unwrap();
        assert!(c.coordinates.iter().all(|b| *b > Rational::zero()));
        assert_identities(&p, &x, &c.coordinates);
        // Σ ∇b_i = 0 and Σ v_i ⊗ ∇b_i = I
        let g = c.gradients.unwrap();
        for k in 0..3 {
            let s = g.iter().fold(Rational::zero(), |s, gi| s.add(&gi[k]));
            assert_eq!(s, Rational::zero());
            for l in 0..3 {
                let s = g
                    .iter()
                    .zip(p.vertices())
                    .fold(Rational::zero(), |s, (gi, vi)| s.add(&vi[k].mul(&gi[l])));
                assert_eq!(
                    s,
                    if k == l {
                        Rational::one()
                    } else {
                        Rational::zero()
                    }
                );
            }
        }
    }
}

#[test]
fn boundary_vertex_and_exterior() {
    // the square [0,2]^2: on the edge y = 0 at (1/2, 0) the coordinates are those of the
    // segment (3/4, 1/4 on its two ends); at a vertex δ; outside an error without --extend
    let p =
        Polytope::from_vertices(&ints(&[vec![0, 0], vec![2, 0], vec![2, 2], vec![0, 2]])).unwrap();
    let w = p.wachspress();
    let c = w
        .coordinates(&[r(1, 2), r(0, 1)], &Options::default())
        .unwrap();
    assert_eq!(c.location, Location::Boundary);
    assert_eq!(c.coordinates, vec![r(3, 4), r(1, 4), r(0, 1), r(0, 1)]);
    let c = w
        .coordinates(&[r(2, 1), r(2, 1)], &Options::default())
        .unwrap();
    assert_eq!(c.location, Location::Vertex);
    assert_eq!(c.coordinates, vec![r(0, 1), r(0, 1), r(1, 1), r(0, 1)]);
    let e = w
        .coordinates(&[r(3, 1), r(1, 1)], &Options::default())
        .unwrap_err();
    assert!(matches!(e, CoordError::Outside { .. }));
    // the bilinear interpolant extends outside: at (3, 1) b = ((1-3/2)(1-1/2), (3/2)(1/2), (3/2)(1/2), (−1/2)(1/2))
    let c = w
        .coordinates(
            &[r(3, 1), r(1, 1)],
            &Options {
                gradient: false,
                extend: true,
            },
        )
        .unwrap();
    assert_eq!(c.location, Location::Exterior);
    assert_eq!(c.coordinates, vec![r(-1, 4), r(3, 4), r(3, 4), r(-1, 4)]);
    let e = w
        .coordinates(
            &[r(3, 1), r(2, 1)],
            &Options {
                gradient: false,
                extend: true,
            },
        )
        .unwrap_err();
    assert!(matches!(e, CoordError::OnFacetHyperplane { .. }));
}

#[test]
fn boundary_of_a_3d_face() {
    // cube [0,2]^3 at (1/2, 1/2, 0) on the bottom face: bilinear on the face, 0 elsewhere
    let mut v = Vec::new();
    for m in 0..8 {
        v.push(
            (0..3)
                .map(|k| if m >> k & 1 == 1 { 2 } else { 0 })
                .collect::<Vec<i64>>(),
        );
    }
    let p = Polytope::from_vertices(&ints(&v)).unwrap();
    let x = vec![r(1, 2), r(1, 2), r(0, 1)];
    let c = p.wachspress().coordinates(&x, &Options::default()).unwrap();
    assert_eq!(c.location, Location::Boundary);
    for (i, vi) in v.iter().enumerate() {
        let expect = if vi[2] == 0 {
            (0..2).fold(r(1, 1), |acc, k| {
                acc.mul(&if vi[k] == 2 { r(1, 4) } else { r(3, 4) })
            })
        } else {
            r(0, 1)
        };
        assert_eq!(c.coordinates[i], expect, "vertex {vi:?}");
    }
    assert_identities(&p, &x, &c.coordinates);
}

#[test]
fn unbounded_quadrant_with_apex() {
    // the cone x ≥ 0, y ≥ 0 (apex 0, rays e1, e2) at (1,2): one vertex, weights of the rays
    // reproduce x: b_0 · 0 + (μ_1 e1 + μ_2 e2)/w_0 = x
    let g = vec![
        Generator::Point(vec![r(0, 1), r(0, 1)]),
        Generator::Ray(vec![r(1, 1), r(0, 1)]),
        Generator::Ray(vec![r(0, 1), r(1, 1)]),
    ];
    let p = Polytope::from_generators(&g).unwrap();
    let x = vec![r(1, 1), r(2, 1)];
    let c = p.wachspress().coordinates(&x, &Options::default()).unwrap();
    assert_eq!(c.coordinates, vec![r(1, 1)]);
    let w0 = &c.weights[0];
    for k in 0..2 {
        let s = c
            .ray_weights
            .iter()
            .zip(p.rays())
            .fold(Rational::zero(), |s, (m, ray)| s.add(&m.mul(&ray[k])));
        assert_eq!(s.div(w0), x[k]);
    }
}

#[test]
fn pole_of_the_exterior_extension() {
    // The trapezoid (0,0),(4,0),(3,1),(1,1): its legs y = x and y = 4 − x meet at (2,2) and
    // its other sides are horizontal, so its adjoint (the conic through the meeting points
    // of non-adjacent edge lines, here degenerate to a line) is y = 2. Σw = adjoint/Πℓ
    // vanishes there: (5, 2) is off every edge line, outside, and a pole.
    let p =
        Polytope::from_vertices(&ints(&[vec![0, 0], vec![4, 0], vec![3, 1], vec![1, 1]])).unwrap();
    let ext = Options {
        gradient: false,
        extend: true,
    };
    let e = p
        .wachspress()
        .coordinates(&[r(5, 1), r(2, 1)], &ext)
        .unwrap_err();
    assert_eq!(e, CoordError::Pole);
    // just off the adjoint line the extension is defined
    let c = p
        .wachspress()
        .coordinates(&[r(5, 1), r(3, 1)], &ext)
        .unwrap();
    assert_eq!(c.location, Location::Exterior);
    assert_identities(&p, &[r(5, 1), r(3, 1)], &c.coordinates);
}

/// Issue 9: the `f64` path on the pyramid over the square `[−1, 1]² × {0}` with apex
/// `(0, 0, 1)`, scaled by `s`, at `s·(1/10, 1/5, 1/4)`. Before the fix the gradients at
/// `s = 10^90` came out all zero (exit 0) and at `10^80` with relative errors near 1e-4.
/// The expected values are the exact path's (its coordinates are checked here by partition
/// of unity and linear precision; its gradients by `Σ ∇b_i = 0`), scaled: coordinates are
/// invariant under `P, x ↦ sP, sx`, gradients scale by `1/s` (checked exactly below).
#[test]
fn f64_path_on_a_scaled_pyramid() {
    let base = ints(&[
        vec![-1, -1, 0],
        vec![1, -1, 0],
        vec![1, 1, 0],
        vec![-1, 1, 0],
        vec![0, 0, 1],
    ]);
    let x1 = vec![r(1, 10), r(1, 5), r(1, 4)];
    let opts = Options {
        gradient: true,
        extend: false,
    };
    let p1 = Polytope::from_vertices(&base).unwrap();
    let e1 = p1.wachspress().coordinates(&x1, &opts).unwrap();
    assert_identities(&p1, &x1, &e1.coordinates);
    let g1 = e1.gradients.clone().unwrap();
    for k in 0..3 {
        let s = g1.iter().fold(Rational::zero(), |s, g| s.add(&g[k]));
        assert_eq!(s, Rational::zero(), "Σ ∇b_i = 0, component {k}");
    }
    let ten = |k: u32| (0..k).fold(r(1, 1), |a, _| a.mul(&r(10, 1)));
    for (s, ok) in [
        (ten(80), true),
        (ten(90), true),
        (r(1, 1).div(&ten(90)), true),
        (ten(300), false),
        (r(1, 1).div(&ten(300)), false),
    ] {
        let p = Polytope::from_vertices(
            &base
                .iter()
                .map(|v| v.iter().map(|c| c.mul(&s)).collect())
                .collect::<Vec<_>>(),
        )
        .unwrap();
        let x: Vec<Rational> = x1.iter().map(|c| c.mul(&s)).collect();
        let w = p.wachspress();
        let exact = w.coordinates(&x, &opts).unwrap();
        assert_eq!(exact.coordinates, e1.coordinates, "scale invariance");
        let g: Vec<Vec<Rational>> = g1
            .iter()
            .map(|v| v.iter().map(|c| c.div(&s)).collect())
            .collect();
        assert_eq!(exact.gradients.as_ref(), Some(&g), "gradients scale by 1/s");
        match w.coordinates_f64(&x, &opts) {
            Ok(f) => {
                assert!(ok, "scale {}: expected a refusal", s.to_f64());
                // coordinates: the proven relative bound of the f64 path
                let bound = w.f64_relative_error_bound();
                for (a, b) in f.coordinates.iter().zip(&exact.coordinates) {
                    let e = Rational::from_f64(*a).unwrap().sub(b).abs().div(b);
                    assert!(e.to_f64() <= bound, "scale {}: {e}", s.to_f64());
                }
                // gradients, norm-wise: every component within 1e-14 of the largest (about
                // 45 u; the observed error is below 2 u, see tests/wachspress_props.rs)
                let top = g.iter().flatten().fold(Rational::zero(), |m, c| {
                    let a = c.abs();
                    if a > m {
                        a
                    } else {
                        m
                    }
                });
                for (fv, ev) in f.gradients.unwrap().iter().zip(&g) {
                    for (a, b) in fv.iter().zip(ev) {
                        let e = Rational::from_f64(*a).unwrap().sub(b).abs().div(&top);
                        assert!(e.to_f64() <= 1e-14, "scale {}: {e}", s.to_f64());
                    }
                }
            }
            // 10^300: the gradients (near 10^-301) are below 2^-969; 10^-300: the weights
            // (near 10^900) overflow
            Err(CoordError::NotRepresentableInF64(what)) => {
                assert!(!ok, "scale {}: refused ({what})", s.to_f64())
            }
            Err(e) => panic!("{e:?}"),
        }
    }
}

/// The strip `[−1, 1] × [−1, ∞)`: vertices `(−1, −1)`, `(1, −1)`, ray `(0, 1)`, at `(0, 5)`
/// (issue 9: the CLI printed the raw `μ = 2` where the reconstruction needs `c = 6`).
///
/// By hand: `Σ b_i v_i + c r = x` with `b_0 + b_1 = 1`: the first coordinate gives
/// `−b_0 + b_1 = 0`, so `b_0 = b_1 = 1/2`; the second `−1 + c = 5`, so `c = 6`. The raw
/// values from Warren's form: facets `−x ≤ 1`, `x ≤ 1`, `−y ≤ 1` with slacks 1, 1, 6 at x;
/// each vertex has one simplex of two facets with `|det| = 1`, so `w_0 = w_1 = 1/(1·6) =
/// 1/6`, `W = 1/3`; the ray's dual facet has one term per vertex (the facet of the edge
/// towards the ray, `|det(a_f, r)| / |r|² = 1`, over its slack 1): `μ = 2`; and indeed
/// `c = μ / W = 6`, and eq. (1) `Σ w_i (v_i − x) + μ r = (1/6)(−1, −6) + (1/6)(1, −6) +
/// 2 (0, 1) = 0`. At the boundary point `(1, 5)` (on the unbounded edge `(1, −1) + t (0, 1)`,
/// `t = 6`): `b = (0, 1)`, `c = 6`. Outside, at `(3, 5)` (`--extend`), the same rational
/// function with signed slacks `4, −2, 6`: `w_0 = 1/(4·6) = 1/24`, `w_1 = 1/(−2·6) = −1/12`,
/// `W = −1/24`, `μ = 1/4 − 1/2 = −1/4`, so `b = (−1, 2)`, `c = 6`: `−1·(−1, −1) + 2·(1, −1)
/// + 6·(0, 1) = (3, 5)`.
#[test]
fn strip_ray_coordinates_by_hand() {
    let g = vec![
        Generator::Point(vec![r(-1, 1), r(-1, 1)]),
        Generator::Point(vec![r(1, 1), r(-1, 1)]),
        Generator::Ray(vec![r(0, 1), r(1, 1)]),
    ];
    let p = Polytope::from_generators(&g).unwrap();
    assert_eq!(p.rays(), &[vec![r(0, 1), r(1, 1)]]);
    let w = p.wachspress();
    let c = w
        .coordinates(&[r(0, 1), r(5, 1)], &Options::default())
        .unwrap();
    assert_eq!(c.location, Location::Interior);
    assert_eq!(c.weights, vec![r(1, 6), r(1, 6)]);
    assert_eq!(c.ray_weights, vec![r(2, 1)]);
    assert_eq!(c.coordinates, vec![r(1, 2), r(1, 2)]);
    assert_eq!(c.ray_coordinates, vec![r(6, 1)]);
    let f = w
        .coordinates_f64(&[r(0, 1), r(5, 1)], &Options::default())
        .unwrap();
    // every value is a small dyadic or 1/6: the f64 path rounds 1/6 once (relative error
    // below its proven bound), the others are exact
    assert_eq!(f.coordinates, vec![0.5, 0.5]);
    assert_eq!(f.ray_coordinates, vec![6.0]);
    assert_eq!(f.ray_weights, vec![2.0]);
    let b = w
        .coordinates(&[r(1, 1), r(5, 1)], &Options::default())
        .unwrap();
    assert_eq!(b.location, Location::Boundary);
    assert_eq!(b.coordinates, vec![r(0, 1), r(1, 1)]);
    assert_eq!(b.ray_coordinates, vec![r(6, 1)]);
    let ext = Options {
        gradient: false,
        extend: true,
    };
    let e = w.coordinates(&[r(3, 1), r(5, 1)], &ext).unwrap();
    assert_eq!(e.location, Location::Exterior);
    assert_eq!(e.weights, vec![r(1, 24), r(-1, 12)]);
    assert_eq!(e.ray_weights, vec![r(-1, 4)]);
    assert_eq!(e.coordinates, vec![r(-1, 1), r(2, 1)]);
    assert_eq!(e.ray_coordinates, vec![r(6, 1)]);
}

/// `InputOrder` reports the ray coordinates against the ray **as written in the input**: the
/// strip with its ray written `(0, 3)` (primitive `(0, 1)`): `c_in · (0, 3) = 6 · (0, 1)`,
/// so `c_in = 2` (and `μ_in = 2/3`), at `(0, 5)` as in [`strip_ray_coordinates_by_hand`].
#[test]
fn strip_ray_coordinates_in_input_order() {
    use polardual::io::{InputOrder, Rows};
    let g = vec![
        Generator::Ray(vec![r(0, 1), r(3, 1)]),
        Generator::Point(vec![r(-1, 1), r(-1, 1)]),
        Generator::Point(vec![r(1, 1), r(-1, 1)]),
    ];
    let p = Polytope::from_generators(&g).unwrap();
    let order = InputOrder::new(&p, &Rows::Generators(g));
    let c = p
        .wachspress()
        .coordinates(&[r(0, 1), r(5, 1)], &Options::default())
        .unwrap();
    let rep = order.report(&c);
    assert_eq!(rep.coordinates, vec![r(1, 2), r(1, 2)]);
    assert_eq!(rep.ray_weights, vec![r(2, 3)]);
    assert_eq!(rep.ray_coordinates, vec![r(2, 1)]);
}

/// The f64 fast path (plain `f64`) is the route of ordinary inputs: the benchmark polytopes
/// (the CGAL pentagon, the octahedron, the 24-cell) at 50 interior points each, with and
/// without gradients, all take it. And where it is not taken the `WideF64` route gives the
/// same numbers: the pentagon scaled by `2^400` with gradients leaves the fast path (the
/// gradient terms `coef / (ℓ_f Π ℓ)` are near `2^-1200`), and its coordinates are those at
/// scale 1 bit for bit, its gradients those at scale 1 times `2^-400` bit for bit (WideF64
/// commutes with scaling by powers of two, and at scale 1 the fast path equals it).
#[test]
fn f64_fast_path_is_taken_on_ordinary_inputs() {
    use polardual::wachspress::F64Route;
    let pentagon = pts(&[
        &[(0, 1), (0, 1)],
        &[(1, 1), (0, 1)],
        &[(5, 4), (3, 4)],
        &[(1, 2), (3, 2)],
        &[(-1, 4), (3, 4)],
    ]);
    let mut octahedron = Vec::new();
    let mut cell24 = Vec::new();
    for k in 0..3 {
        for s in [1, -1] {
            let mut v = vec![0; 3];
            v[k] = s;
            octahedron.push(v);
        }
    }
    for i in 0..4 {
        for j in i + 1..4 {
            for si in [1, -1] {
                for sj in [1, -1] {
                    let mut v = vec![0; 4];
                    v[i] = si;
                    v[j] = sj;
                    cell24.push(v);
                }
            }
        }
    }
    let mut counts = (0, 0);
    for v in [pentagon.clone(), ints(&octahedron), ints(&cell24)] {
        let p = Polytope::from_vertices(&v).unwrap();
        let w = p.wachspress();
        let n = p.vertices().len();
        for t in 0..50i64 {
            // a positive combination of the vertices, weights 1 + (t i mod 7)
            let lam: Vec<i64> = (0..n as i64).map(|i| 1 + (t * i + t) % 7).collect();
            let total: i64 = lam.iter().sum();
            let x: Vec<Rational> = (0..p.dim())
                .map(|k| {
                    p.vertices()
                        .iter()
                        .zip(&lam)
                        .fold(Rational::zero(), |s, (v, &l)| {
                            s.add(&v[k].mul(&r(l, total)))
                        })
                })
                .collect();
            for gradient in [false, true] {
                let opts = Options {
                    gradient,
                    extend: false,
                };
                let (_, route) = w.coordinates_f64_route(&x, &opts, true).unwrap();
                counts.0 += 1;
                counts.1 += usize::from(route == F64Route::Fast);
            }
        }
    }
    assert_eq!(counts, (300, 300), "(points, fast path)");

    let opts = Options {
        gradient: true,
        extend: false,
    };
    let x = vec![r(1, 2), r(1, 2)];
    let p1 = Polytope::from_vertices(&pentagon).unwrap().wachspress();
    let (c1, route1) = p1.coordinates_f64_route(&x, &opts, true).unwrap();
    assert_eq!(route1, F64Route::Fast);
    let s = (0..400).fold(r(1, 1), |a, _| a.mul(&r(2, 1)));
    let scale = |v: &[Rational]| v.iter().map(|c| c.mul(&s)).collect::<Vec<_>>();
    let big = Polytope::from_vertices(&pentagon.iter().map(|v| scale(v)).collect::<Vec<_>>())
        .unwrap()
        .wachspress();
    let (c2, route2) = big.coordinates_f64_route(&scale(&x), &opts, true).unwrap();
    assert_eq!(route2, F64Route::Wide);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&c1.coordinates), bits(&c2.coordinates));
    let g1: Vec<f64> = c1.gradients.unwrap().concat();
    let g2: Vec<f64> = c2.gradients.unwrap().concat();
    let down = 2f64.powi(-400);
    assert!(g1.iter().all(|g| *g == 0.0 || g.abs() > 1e-10));
    assert_eq!(
        bits(&g1.iter().map(|g| g * down).collect::<Vec<_>>()),
        bits(&g2)
    );
}
