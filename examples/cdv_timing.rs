use polardual::{Generator, Polytope, Rational, Scalar};
use std::time::Instant;
fn sphere3(n: usize) -> Vec<Generator<Rational>> {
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
fn main() {
    for n in std::env::args()
        .skip(1)
        .map(|a| a.parse::<usize>().unwrap())
    {
        let g = sphere3(n);
        let t = Instant::now();
        let p = Polytope::from_generators(&g).unwrap();
        let th = t.elapsed();
        let t = Instant::now();
        let m = p.cdv_matrix().unwrap();
        let tm = t.elapsed();
        let t = Instant::now();
        let w = polardual::cdv::dual_wall_weights(&p).unwrap();
        let tw = t.elapsed();
        let t = Instant::now();
        let l = polardual::cdv::lovasz_weights(&p).unwrap().unwrap();
        let tl = t.elapsed();
        assert_eq!(m.mu_ij, l);
        assert_eq!(w, l);
        let t = Instant::now();
        let c = m.checks();
        let tc = t.elapsed();
        let t = Instant::now();
        let cert = m.inertia().unwrap();
        let ti = t.elapsed();
        let lbits = cert
            .l
            .iter()
            .flatten()
            .map(|(_, x)| x.to_exact_string().len())
            .max()
            .unwrap_or(0);
        let lnnz: usize = cert.l.iter().map(|c| c.len()).sum();
        println!(
            "inertia {:?} in {:?}; L nnz {} max digits {}",
            cert.inertia, ti, lnnz, lbits
        );
        let maxlen = m
            .mu_ij
            .iter()
            .map(|x| x.to_exact_string().len())
            .max()
            .unwrap();
        println!("n={n} verts={} edges={} hull={:?} cone={:?} wall={:?} lovasz={:?} checks={:?} ok={} maxdigits={}", p.vertices().len(), p.edges().len(), th, tm, tw, tl, tc, c.all_hold(), maxlen);
    }
}
