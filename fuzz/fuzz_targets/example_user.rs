//! A template, not one of polardual's own targets: how to fuzz **your own** implementation
//! against polardual. Here "yours" is a deliberately naive 2D Wachspress routine (the
//! textbook cross-product formula in `f64`), compared with polardual's exact coordinates at
//! the points of `polardual::fuzz::decode_point`. It fails on boundary points (a zero
//! area in a denominator gives NaN), which is the kind of finding this is for. It is left
//! out of `.ci/run` and of `.clusterfuzzlite/build.sh` (names `example_*`).
//!
//! Run: `RUSTC_BOOTSTRAP=1 cargo fuzz run -s none example_user` (from `fuzz/`).
#![no_main]
use libfuzzer_sys::fuzz_target;
use polardual::fuzz::{decode_point, decode_polytope};
use polardual::wachspress::Options;
use polardual::{Polytope, Rational, Scalar};

/// Your implementation: Wachspress coordinates of `x` in the convex polygon `v`
/// (counter-clockwise), `w_i = A(v_{i−1}, v_i, v_{i+1}) / (A(x, v_{i−1}, v_i) A(x, v_i, v_{i+1}))`
/// with `A` the signed triangle area, normalized.
fn naive_wachspress(v: &[[f64; 2]], x: [f64; 2]) -> Vec<f64> {
    let area = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]))
    };
    let n = v.len();
    let w: Vec<f64> = (0..n)
        .map(|i| {
            let (prev, next) = (v[(i + n - 1) % n], v[(i + 1) % n]);
            area(prev, v[i], next) / (area(x, prev, v[i]) * area(x, v[i], next))
        })
        .collect();
    let total: f64 = w.iter().sum();
    w.iter().map(|wi| wi / total).collect()
}

/// The vertices of a polygon in counter-clockwise order, as indices (walking the edges).
fn cycle(p: &Polytope<Rational>) -> Vec<usize> {
    let n = p.vertices().len();
    let mut order = vec![0];
    while order.len() < n {
        let (last, before) = (
            order[order.len() - 1],
            order.get(order.len().wrapping_sub(2)),
        );
        let next = p
            .edges()
            .iter()
            .filter_map(|&(a, b)| match (a == last, b == last) {
                (true, _) => Some(b),
                (_, true) => Some(a),
                _ => None,
            })
            .find(|&c| Some(&c) != before)
            .expect("a polygon's vertex has two edges");
        order.push(next);
    }
    // orient counter-clockwise (the signed area of the first three is positive)
    let v = |i: usize| [p.vertices()[i][0].to_f64(), p.vertices()[i][1].to_f64()];
    let (a, b, c) = (v(order[0]), v(order[1]), v(order[2]));
    if (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]) < 0.0 {
        order.reverse();
    }
    order
}

fuzz_target!(|data: &[u8]| {
    let Some((p, rest)) = decode_polytope(data) else {
        return;
    };
    if p.dim() != 2 {
        return; // this implementation is 2D only
    }
    let (_, x) = decode_point(&p, rest);
    let Ok(exact) = p.wachspress().coordinates(&x, &Options::default()) else {
        return; // outside: no coordinates to compare
    };
    let order = cycle(&p);
    let v: Vec<[f64; 2]> = order
        .iter()
        .map(|&i| [p.vertices()[i][0].to_f64(), p.vertices()[i][1].to_f64()])
        .collect();
    let got = naive_wachspress(&v, [x[0].to_f64(), x[1].to_f64()]);
    for (k, &i) in order.iter().enumerate() {
        let want = exact.coordinates[i].to_f64();
        // small integer polygons: an absolute error of 1e-12 is far above rounding
        assert!(
            (got[k] - want).abs() <= 1e-12,
            "b_{i}: yours {} polardual {} ({}) at x = {x:?} in {:?}",
            got[k],
            want,
            exact.coordinates[i].to_exact_string(),
            p.vertices()
        );
    }
});
