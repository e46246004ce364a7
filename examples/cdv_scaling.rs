//! One-shot scaling table for Colin de Verdière matrices on hulls of `n` rational points on
//! the 2-sphere: hull (without the double-description work limit), the matrix by the cone
//! construction, Lovász's formula (baseline), the exact checks (with two of their parts
//! timed alone: the dual volume of the `total` check and the Wachspress weights at 0 of
//! the row sums), the Schur inertia certificate (built and re-verified) at the same
//! sizes, and the exact `L D Lᵀ` inertia certificate at the `--inertia` sizes, with growth
//! exponents between sizes.
//!
//! `cargo run --release --example cdv_scaling -- [M_SIZES] [--inertia I_SIZES]`, sizes
//! comma-separated; default `100,1000,10000 --inertia 100,300,1000`.

use polardual::cdv::{dual_volume, lovasz_weights};
use polardual::coordinates::Options;
use polardual::polytope::Limits;
use polardual::progress::Progress;
use polardual::{Generator, Polytope, Rational, Scalar};
use std::hint::black_box;
use std::time::Instant;

#[path = "../benches/common/sphere.rs"]
mod sphere;
use sphere::sphere3;

fn sizes(s: &str) -> Vec<usize> {
    s.split(',')
        .map(|x| x.trim().parse().expect("a size"))
        .collect()
}

/// The hull, without the double description's work limit (10 000 sphere points exceed
/// the default `--max-dd-work`).
fn hull(points: &[Generator<Rational>]) -> Polytope<Rational> {
    let limits = Limits {
        max_dd_work: u64::MAX,
        ..Limits::default()
    };
    Polytope::from_generators_with(points, &limits, &Progress::none())
        .expect("sphere points span R^3")
}

fn exponent(a: (usize, f64), b: (usize, f64)) -> f64 {
    (b.1 / a.1).ln() / (b.0 as f64 / a.0 as f64).ln()
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut m_sizes = vec![100, 1000, 10000];
    let mut i_sizes = vec![100, 300, 1000];
    let mut k = 0;
    while k < args.len() {
        if args[k] == "--inertia" {
            i_sizes = sizes(&args[k + 1]);
            k += 2;
        } else {
            m_sizes = sizes(&args[k]);
            k += 1;
        }
    }
    println!("n\tedges\thull_s\tcone_M_s\tlovasz_s\tratio\tchecks_s\tall_hold\tdual_volume_s\twachspress_0_s\tschur_s\tschur_verify_s\tseparator\tinertia");
    let mut prev: Option<(usize, f64)> = None;
    let mut prev_schur: Option<(usize, f64)> = None;
    for &n in &m_sizes {
        let t = Instant::now();
        let p = hull(&sphere3(n));
        let hull = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let m = p.cdv_matrix().expect("0 is interior");
        let cone = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let lov = lovasz_weights(&p).expect("bounded").expect("3D");
        let lovasz = t.elapsed().as_secs_f64();
        assert_eq!(
            m.mu_ij, lov,
            "the cone construction equals Lovász's formula"
        );
        let t = Instant::now();
        let ok = m.checks().all_hold();
        let checks = t.elapsed().as_secs_f64();
        let t = Instant::now();
        black_box(dual_volume(&p));
        let dual_vol = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let zero = vec![Rational::zero(); 3];
        black_box(
            p.wachspress()
                .coordinates(&zero, &Options::default())
                .expect("0 is interior"),
        );
        let wachspress = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let cert = m.schur_inertia().expect("a Schur certificate");
        let schur = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let proved = cert
            .verify(&m.symmetric_matrix().expect("symmetric"), p.vertices())
            .expect("the Schur certificate verifies");
        let schur_verify = t.elapsed().as_secs_f64();
        println!(
            "{n}\t{}\t{hull:.3}\t{cone:.3}\t{lovasz:.4}\t{:.1}\t{checks:.3}\t{ok}\t{dual_vol:.3}\t{wachspress:.3}\t{schur:.3}\t{schur_verify:.3}\t{}\t({}, {}, {})",
            m.edges.len(),
            cone / lovasz,
            cert.separator.len(),
            proved.positive,
            proved.zero,
            proved.negative
        );
        if let (Some(a), Some(b)) = (prev, prev_schur) {
            println!(
                "  growth exponents: cone construction {:.2}, Schur certificate {:.2}",
                exponent(a, (n, cone)),
                exponent(b, (n, schur))
            );
        }
        prev = Some((n, cone));
        prev_schur = Some((n, schur));
    }
    println!("n\tinertia_s\tinertia\tL_nonzeros\tL_max_digits\tcertificate_verify_s");
    let mut prev: Option<(usize, f64)> = None;
    for &n in &i_sizes {
        let p = hull(&sphere3(n));
        let m = p.cdv_matrix().expect("0 is interior");
        let t = Instant::now();
        let cert = m.inertia().expect("symmetric");
        let ti = t.elapsed().as_secs_f64();
        let nnz: usize = cert.l.iter().map(Vec::len).sum();
        let digits = cert
            .l
            .iter()
            .flatten()
            .map(|(_, x)| x.to_exact_string().len())
            .max()
            .unwrap_or(0);
        let t = Instant::now();
        cert.verify(&m.symmetric_matrix().expect("symmetric"))
            .expect("the certificate verifies");
        let tv = t.elapsed().as_secs_f64();
        let i = cert.inertia;
        println!(
            "{n}\t{ti:.3}\t({}, {}, {})\t{nnz}\t{digits}\t{tv:.3}",
            i.positive, i.zero, i.negative
        );
        if let Some(a) = prev {
            println!(
                "  growth exponent of the inertia certificate: {:.2}",
                exponent(a, (n, ti))
            );
        }
        prev = Some((n, ti));
    }
}
