//! Shared bench input: rational points on the unit 2-sphere.

use polardual::{Generator, Rational, Scalar};

/// `n` distinct rational points on the unit 2-sphere, by the inverse stereographic
/// projection `(2a, 2b, 1 − a² − b²)/(1 + a² + b²)` of grid points `(a, b) = (i, j)/97`,
/// `|i|, |j| ≤ 200` (a fixed LCG picks them; deterministic). Every point is a vertex of
/// the hull, and 0 is interior.
pub fn sphere3(n: usize) -> Vec<Generator<Rational>> {
    let mut seen = std::collections::HashSet::new();
    let mut out = Vec::new();
    let mut s: u64 = 0x2545_f491_4f6c_dd1d;
    while out.len() < n {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let a = ((s >> 33) % 401) as i64 - 200;
        let b = ((s >> 13) % 401) as i64 - 200;
        if !seen.insert((a, b)) {
            continue;
        }
        let (qa, qb) = (Rational::from_ratio(a, 97), Rational::from_ratio(b, 97));
        let r2 = qa.mul(&qa).add(&qb.mul(&qb));
        let den = Rational::one().add(&r2);
        let two = Rational::from_i64(2);
        out.push(Generator::Point(vec![
            two.mul(&qa).div(&den),
            two.mul(&qb).div(&den),
            Rational::one().sub(&r2).div(&den),
        ]));
    }
    out
}
