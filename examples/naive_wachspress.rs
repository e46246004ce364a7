//! A deliberately naive `f64` Wachspress implementation, judged by the oracle.
//!
//! The textbook 2D formula: for a convex polygon `v_0 … v_{n−1}` (counter-clockwise),
//! `w_i = A(v_{i−1}, v_i, v_{i+1}) / (A(x, v_{i−1}, v_i) · A(x, v_i, v_{i+1}))`, `b_i = w_i / Σ w`,
//! with `A` the signed area of a triangle. It is exact mathematics, but in floating point
//! the small areas next to `x` lose their relative accuracy as `x` approaches an edge or a
//! vertex (the error grows like `ε / distance`), and on the boundary it divides 0 by 0.
//!
//! Run: `cargo run --release --example naive_wachspress`. The program prints, for points
//! approaching a vertex and an edge midpoint, the naive formula's error and the error of
//! polardual's own `f64` path, then the oracle's report on the naive formula (FAIL) and on
//! polardual's `f64` path (PASS) — for the pentagon of CGAL's documentation and for the
//! same pentagon moved to `(1000, 1000)`. What it shows: at the origin the absolute error
//! stays tiny but the relative error of the small coordinates grows to `2e-4` near the
//! vertex (so `--relative` catches it) and the formula gives NaN on the boundary; moved to
//! `(1000, 1000)`, the cross products cancel, the absolute error reaches `1e-10`, the
//! relative error `1e-3`, and the formula gives NaN from `1e-10` from the boundary on.
//! polardual's `f64` path stays within a few ulps everywhere, exact limits included. The
//! program exits with status 0 when the naive formula fails and polardual passes.

use polardual::oracle::{compare, Options, Report};
use polardual::wachspress::Options as CoordOptions;
use polardual::{Polytope, Rational, Scalar};

/// Twice the signed area of the triangle `(a, b, c)` by the cross-product (shoelace) form
/// `a × b + b × c + c × a`.
fn area2(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    let cross = |p: [f64; 2], q: [f64; 2]| p[0] * q[1] - p[1] * q[0];
    cross(a, b) + cross(b, c) + cross(c, a)
}

/// The naive formula (the factors 1/2 of the areas cancel in the normalization).
fn naive(poly: &[[f64; 2]], x: &[f64]) -> Vec<f64> {
    let n = poly.len();
    let x = [x[0], x[1]];
    let w: Vec<f64> = (0..n)
        .map(|i| {
            let (prev, v, next) = (poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
            area2(prev, v, next) / (area2(x, prev, v) * area2(x, v, next))
        })
        .collect();
    let sum: f64 = w.iter().sum();
    w.iter().map(|wi| wi / sum).collect()
}

fn q(p: i64, d: i64) -> Rational {
    Rational::from_ratio(p, d)
}

/// `a + t (b − a)`, exactly.
fn towards(a: &[Rational], b: &[Rational], t: &Rational) -> Vec<Rational> {
    a.iter()
        .zip(b)
        .map(|(ai, bi)| ai.add(&t.mul(&bi.sub(ai))))
        .collect()
}

fn describe(r: &Result<Report, polardual::oracle::OracleError>) -> String {
    match r {
        Ok(r) => format!("{:>9.2e} {:>9.2e}", r.max_abs_error, r.max_rel_error),
        Err(e) => format!("error: {e}"),
    }
}

/// Prints the table and the reports for the pentagon moved by `(shift, shift)`; returns
/// whether the naive formula failed (relative mode) and polardual's `f64` path passed.
fn run(shift: i64) -> bool {
    let sh = q(shift, 1);
    // the pentagon of CGAL's documentation (MATH.md, public reference values), moved
    let verts: Vec<Vec<Rational>> = [
        (0, 1, 0, 1),
        (1, 1, 0, 1),
        (5, 4, 3, 4),
        (1, 2, 3, 2),
        (-1, 4, 3, 4),
    ]
    .iter()
    .map(|&(a, b, c, d)| vec![q(a, b).add(&sh), q(c, d).add(&sh)])
    .collect();
    let p = Polytope::from_vertices(&verts).expect("a valid pentagon");
    let poly: Vec<[f64; 2]> = p
        .vertices()
        .iter()
        .map(|v| [v[0].to_f64(), v[1].to_f64()])
        .collect();
    let eval = p.wachspress();
    // polardual's own f64 path, as "another implementation"
    let polardual_f64 = |x: &[f64]| -> Vec<f64> {
        let xr: Vec<Rational> = x.iter().filter_map(|&v| Rational::from_f64(v)).collect();
        eval.coordinates_f64(&xr, &CoordOptions::default())
            .map(|c| c.coordinates)
            .unwrap_or_default()
    };
    let naive_f = |x: &[f64]| naive(&poly, x);
    let opts = Options::default();
    let relative = Options {
        relative: true,
        ..Options::default()
    };

    let centre = vec![q(1, 2).add(&sh), q(1, 2).add(&sh)];
    let vertex = verts[1].clone();
    let edge_mid = vec![q(1, 2).add(&sh), sh.clone()];
    let mut series = Vec::new();
    let mut nan = 0;
    println!("\n#### the pentagon moved by ({shift}, {shift})");
    println!("errors (absolute, relative) at x = target + t (centre - target):");
    println!("  t         naive formula         polardual f64");
    for (name, target) in [
        ("vertex v1", &vertex),
        ("midpoint of the edge v0 v1", &edge_mid),
    ] {
        println!(" approaching the {name}:");
        for k in [1, 2, 4, 6, 8, 10, 12, 14, 0] {
            // t = 10^-k of the way from the target back to the centre (k = 0: on it)
            let t = if k == 0 {
                Rational::zero()
            } else {
                q(1, 10i64.pow(k))
            };
            let x = towards(target, &centre, &t);
            let a = compare(&p, std::slice::from_ref(&x), naive_f, &opts);
            let b = compare(&p, std::slice::from_ref(&x), polardual_f64, &opts);
            let label = if k == 0 {
                "0".to_string()
            } else {
                format!("1e-{k}")
            };
            println!("  {label:<8}  {:<20}  {}", describe(&a), describe(&b));
            if a.is_ok() {
                series.push(x);
            } else {
                nan += 1;
            }
        }
    }

    println!(
        "\n== the oracle (--relative) on the naive formula: the {} points above where it is finite ({nan} gave NaN) ==",
        series.len()
    );
    let naive_report =
        compare(&p, &series, naive_f, &relative).expect("finite values at these points");
    print!("{}", naive_report.to_text());

    // on the boundary itself polardual judges against the exact limits; its f64 path agrees
    let mut series = Vec::new();
    for target in [&vertex, &edge_mid] {
        for k in 0..15 {
            let t = q(1, 10i64.pow(k));
            series.push(towards(target, &centre, &t));
        }
        series.push(target.clone());
    }
    println!("\n== the oracle (--relative) on polardual's f64 path: every point above, the vertex and the edge midpoint included ==");
    let ours = compare(&p, &series, polardual_f64, &relative).expect("polardual's f64 path");
    print!("{}", ours.to_text());

    let exact = eval
        .coordinates(&vertex, &CoordOptions::default())
        .expect("a vertex of P");
    let shown: Vec<String> = exact
        .coordinates
        .iter()
        .map(Scalar::to_exact_string)
        .collect();
    println!("exact coordinates at the vertex v1: {}", shown.join(" "));
    !naive_report.passed() && ours.passed()
}

fn main() {
    let ok = run(0) & run(1000);
    if !ok {
        eprintln!("unexpected: the naive formula should fail and polardual's f64 path pass");
        std::process::exit(1);
    }
}
