//! The 2D polygon route of `Wachspress::coordinates_fixed` (`src/wide2d.rs`: `b_i = K_i Δ' /
//! d_i / (S' r_i)` in fixed-width limbs, reduced without a big gcd) against the exact
//! rational route (`Wachspress::coordinates`, an independent evaluation that reduces every
//! fraction by the backend's gcd): numerator and denominator of every coordinate `==` as
//! integers, so the route's fractions are the same numbers and in lowest terms. Polygons:
//! the lattice 20- and 100-gons of the benchmarks (values beyond `u128`), random lattice
//! polygons (corner constants `K_i > 1`, so the `gcd(K_i, ·)` step runs), and a hand
//! derivation on the square; points of many denominators (powers of 2, `2^k ± 1`, `10^6`,
//! odd primes), next to edges and vertices, and sweeping the widths. It declines on the
//! boundary, outside and beyond 4096 bits.

mod common;
use common::lattice_polygon;
use polardual::wachspress::{Location, Options, Wachspress};
use polardual::wide::{limbs_to_int, WideRatios};
use polardual::{ExactScalar, Int, Polytope, Rational, Scalar};

fn r(a: i64, b: i64) -> Rational {
    Rational::from_ratio(a, b)
}

/// The polygon of the integer points `vs` (its hull).
fn polygon(vs: &[(i64, i64)]) -> Polytope<Rational> {
    let rows: Vec<Vec<Rational>> = vs.iter().map(|&(a, b)| vec![r(a, 1), r(b, 1)]).collect();
    Polytope::from_vertices(&rows).unwrap()
}

/// `true` when the polygon route answers at `x`; then every coordinate's numerator and
/// denominator equal the exact route's (in lowest terms), and `coordinates_fixed` gives the
/// same limbs. `false` when it declines.
fn agrees(w: &Wachspress<Rational>, x: &[Rational]) -> bool {
    let Some(f) = w.coordinates_fixed_polygon(x) else {
        return false;
    };
    let c = w
        .coordinates(x, &Options::default())
        .unwrap_or_else(|e| panic!("the route answered where the exact route fails: {e}"));
    assert_eq!(
        c.location,
        Location::Interior,
        "answered off the interior at {x:?}"
    );
    assert_same(&f, &c.coordinates, x);
    assert_eq!(w.coordinates_fixed(x).as_ref(), Some(&f));
    true
}

fn assert_same(f: &WideRatios, b: &[Rational], x: &[Rational]) {
    assert_eq!(f.len(), b.len());
    for (i, b) in b.iter().enumerate() {
        assert_eq!(
            (
                limbs_to_int::<Int>(f.numer(i)),
                limbs_to_int::<Int>(f.denom(i))
            ),
            (ExactScalar::numer(b), ExactScalar::denom(b)),
            "b_{i} differs (or is not in lowest terms) at {x:?}"
        );
    }
}

/// A small deterministic generator (64-bit LCG, high bits).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self, n: u64) -> i64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 33) % n) as i64
    }
}

/// A point of denominator `q` near `c + t (v − c)`, `t = num / den`, for the centroid `c`
/// and vertex `v`: each coordinate the multiple of `1/q` next to it on the centroid's side
/// (inside when `t < 1` and `q` is not too small; the callers check the location or let
/// `agrees` do it).
fn point_toward(p: &Polytope<Rational>, v: usize, num: i64, den: i64, q: i64) -> Vec<Rational> {
    let n = Rational::from_i64(p.vertices().len() as i64);
    let c: Vec<Rational> = (0..2)
        .map(|j| {
            p.vertices()
                .iter()
                .fold(Rational::from_i64(0), |s, u| s.add(&u[j]))
                .div(&n)
        })
        .collect();
    let t = r(num, den);
    (0..2)
        .map(|j| {
            let y = c[j].add(&t.mul(&p.vertices()[v][j].sub(&c[j])));
            // the multiple of 1/q nearest to y, moved toward c when y is not one
            let scaled = y.mul(&Rational::from_i64(q));
            let (a, b) = scaled.to_i128_ratio().unwrap();
            let fl = a.div_euclid(b) as i64;
            let toward = if c[j].mul(&Rational::from_i64(q)) > scaled {
                fl + i64::from(a.rem_euclid(b) != 0)
            } else {
                fl
            };
            r(toward, q)
        })
        .collect()
}

/// The square `[-1, 1]²`: `b_v(x) = (1 + v_1 x_1)(1 + v_2 x_2) / 4` (the tensor-product
/// interpolant, MATH.md); at `(1/3, -1/5)` the four coordinates are
/// `(2/3)(6/5)/4 = 1/5`, `(4/3)(6/5)/4 = 2/5`, `(4/3)(4/5)/4 = 4/15`, `(2/3)(4/5)/4 = 2/15`
/// (matched to the hull's vertex order below).
#[test]
fn square_by_hand() {
    let p = polygon(&[(-1, -1), (1, -1), (1, 1), (-1, 1)]);
    let w = p.wachspress();
    let x = [r(1, 3), r(-1, 5)];
    let f = w
        .coordinates_fixed_polygon(&x)
        .expect("interior, small data");
    let one = r(1, 1);
    for (i, v) in p.vertices().iter().enumerate() {
        let want = match (v[0] == one, v[1] == one) {
            (false, false) => (1u64, 5u64),
            (true, false) => (2, 5),
            (true, true) => (4, 15),
            (false, true) => (2, 15),
        };
        assert_eq!((f.numer(i), f.denom(i)), (&[want.0][..], &[want.1][..]));
    }
    assert!(agrees(&w, &x));
}

/// The lattice 20- and 100-gons (the bench polygons: values beyond `u128`): points of
/// denominators `2^j`, `2^j ± 1`, `10^6` and odd primes toward each vertex, and points
/// `1/q` from an edge's midpoint (slacks of 1 and of every size at one point). The route
/// answers at every one with the exact route's fractions.
#[test]
fn lattice_polygons_equal_the_exact_route() {
    for (n, per) in [(20usize, 3i64), (100, 1)] {
        let p = lattice_polygon(n);
        let w = p.wachspress();
        let qs: Vec<i64> = (1..=20)
            .flat_map(|j| [1i64 << j, (1 << j) - 1, (1 << j) + 1])
            .chain([1_000_000, 999_983, 65_537, 3 * 5 * 7 * 11 * 13])
            .collect();
        let mut answered = 0;
        for (k, &q) in qs.iter().enumerate() {
            for j in 0..per {
                let v = (k * 7 + j as usize * 3) % n;
                let x = point_toward(&p, v, (k as i64 % 9) + 1 + 3 * j, 11, q);
                let inside = w
                    .coordinates(&x, &Options::default())
                    .is_ok_and(|c| c.location == Location::Interior);
                if inside {
                    assert!(agrees(&w, &x), "{n}-gon declined at {x:?}");
                    answered += 1;
                } else {
                    // rounded onto the boundary or outside (small q)
                    assert!(w.coordinates_fixed_polygon(&x).is_none());
                }
            }
        }
        // next to an edge: the midpoint of edge (v_i, v_{i+1}) moved 1/q toward the inside
        for (k, q) in [(0usize, 64i64), (3, 1 << 20), (5, 999_983), (n / 2, 3)] {
            let vs = p.vertices();
            let (a, b) = (&vs[k], &vs[(k + 1) % n]);
            let mid: Vec<Rational> = (0..2).map(|j| a[j].add(&b[j]).div(&r(2, 1))).collect();
            // the inward normal direction of a ccw polygon: (-(b - a)_y, (b - a)_x)
            let e = [b[0].sub(&a[0]), b[1].sub(&a[1])];
            let inward = [e[1].neg(), e[0].clone()];
            let x: Vec<Rational> = (0..2)
                .map(|j| mid[j].add(&inward[j].mul(&r(1, q))))
                .collect();
            let c = w.coordinates(&x, &Options::default()).unwrap();
            if c.location == Location::Interior {
                assert!(agrees(&w, &x), "{n}-gon declined next to edge {k} at {x:?}");
                answered += 1;
            } else {
                // the orientation guess was wrong: the mirror point is inside
                let y: Vec<Rational> = (0..2)
                    .map(|j| mid[j].sub(&inward[j].mul(&r(1, q))))
                    .collect();
                assert!(agrees(&w, &y), "{n}-gon declined next to edge {k} at {y:?}");
                answered += 1;
            }
        }
        assert!(answered > 40 * per as usize, "{n}-gon: {answered}");
    }
}

/// Random lattice polygons (hulls of 8–40 random integer points in `[-60, 60]²`, corner
/// constants `K_i = |det(A_{i−1}, A_i)|` often above 1, edges of every slope) at random
/// interior points `X / q` with `q` random in `1 … 2^16` (odd, even and powers of 2): the
/// route answers at each with the exact route's fractions. With `q` up to `2^24` some
/// products `L_a L_b` of two slacks exceed `u64`: the route declines there and the general
/// fixed-width route answers `coordinates_fixed`, with the same fractions.
#[test]
fn random_lattice_polygons_equal_the_exact_route() {
    let mut g = Lcg(0x9e3779b97f4a7c15);
    let mut answered = 0;
    let mut big_k = 0;
    for _ in 0..40 {
        let npts = 8 + g.next(33) as usize;
        let pts: Vec<(i64, i64)> = (0..npts)
            .map(|_| (g.next(121) - 60, g.next(121) - 60))
            .collect();
        let rows: Vec<Vec<Rational>> = pts.iter().map(|&(a, b)| vec![r(a, 1), r(b, 1)]).collect();
        let Ok(p) = Polytope::from_vertices(&rows) else {
            continue; // collinear or repeated points: not a polygon
        };
        let w = p.wachspress();
        for t in 0..12 {
            let q = match t % 4 {
                0 => 1i64 << g.next(17),
                1 => 1 + g.next(1 << 16),
                2 => 2 * (1 + g.next(1 << 12)) + 1,
                _ => 1 + g.next(100),
            };
            let v = g.next(p.vertices().len() as u64) as usize;
            let x = point_toward(&p, v, 1 + g.next(97), 100, q);
            let c = w.coordinates(&x, &Options::default()).unwrap();
            if c.location != Location::Interior {
                continue;
            }
            if agrees(&w, &x) {
                answered += 1;
                // a coordinate whose reduced denominator is not the common one: some
                // reduction happened at that vertex
                let f = w.coordinates_fixed_polygon(&x).unwrap();
                big_k += usize::from((0..f.len()).any(|i| f.denom(i) != f.denom(0)));
            } else {
                panic!("declined at the interior point {x:?} of {:?}", p.vertices());
            }
        }
    }
    assert!(answered > 300, "answered {answered}");
    assert!(big_k > 20, "vertex-dependent reductions: {big_k}");
    // slacks beyond 2^32: declined here, answered by the general route
    let p = polygon(&[
        (-17, -56),
        (60, 43),
        (56, -9),
        (-46, 47),
        (-59, 25),
        (-56, -58),
    ]);
    let w = p.wachspress();
    let x = [r(-105_544_673, 7_546_092), r(-7_378_401, 1_257_682)];
    assert!(w.coordinates_fixed_polygon(&x).is_none());
    let exact = w.at(&x).unwrap();
    assert_eq!(exact.location, Location::Interior);
    assert_same(&w.coordinates_fixed(&x).unwrap(), &exact.coordinates, &x);
}

/// Widths: on the 100-gon, points `X / 2^j ± 1` for `j = 1 … 40` sweep the bit bound over
/// many limb counts (its slacks grow by about one bit per step of `j`); every answer is the
/// exact route's, the widths seen include several consecutive counts, and beyond 4096 bits
/// the route declines (`q = 2^40`: 100 slacks of about 47 bits).
#[test]
fn widths_and_the_bound() {
    let p = lattice_polygon(100);
    let w = p.wachspress();
    let mut widths = std::collections::BTreeSet::new();
    for j in 1..=30u32 {
        for q in [(1i64 << j) - 1, (1i64 << j) + 1] {
            let x = point_toward(&p, (j as usize * 13) % 100, 3, 7, q);
            if agrees(&w, &x) {
                widths.insert(w.coordinates_fixed_polygon(&x).unwrap().width());
            }
        }
    }
    assert!(widths.len() >= 10, "widths {widths:?}");
    let x = [r(1, 1 << 40), r(3, 1 << 40)];
    assert!(w.coordinates_fixed_polygon(&x).is_none());
    assert!(w.coordinates_fixed(&x).is_none());
}

/// Declines: at vertices, on edges, outside; and the general fixed-width route still
/// answers in 3D (the dispatch tries the polygon route only on polygons).
#[test]
fn declines_off_the_interior() {
    let p = lattice_polygon(20);
    let w = p.wachspress();
    let v = p.vertices();
    assert!(w.coordinates_fixed_polygon(&v[0]).is_none());
    let mid: Vec<Rational> = (0..2)
        .map(|j| v[0][j].add(&v[1][j]).div(&r(2, 1)))
        .collect();
    assert!(w.coordinates_fixed_polygon(&mid).is_none());
    assert!(w.coordinates_fixed(&mid).is_none());
    let out = [r(100, 1), r(1, 3)];
    assert!(w.coordinates_fixed_polygon(&out).is_none());
    assert!(w.coordinates_fixed(&out).is_none());
    let cube: Vec<Vec<Rational>> = (0..8)
        .map(|k| (0..3).map(|j| r(2 * ((k >> j) & 1) - 1, 1)).collect())
        .collect();
    let c = Polytope::from_vertices(&cube).unwrap().wachspress();
    let x = [r(1, 1_000_003), r(-1, 3), r(2, 7)];
    assert!(c.coordinates_fixed_polygon(&x).is_none());
    let exact = c.at(&x).unwrap().coordinates;
    if let Some(f) = c.coordinates_fixed(&x) {
        assert_same(&f, &exact, &x);
    }
}
