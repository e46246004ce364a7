//! Probe: Schur certificate on sphere hulls.
use polardual::linalg::schur::schur_certificate;
use polardual::Polytope;
use std::time::Instant;
#[path = "../benches/common/sphere.rs"]
mod sphere;
fn main() {
    for n in std::env::args()
        .skip(1)
        .map(|a| a.parse::<usize>().unwrap())
    {
        let t = Instant::now();
        let p = Polytope::from_generators(&sphere::sphere3(n)).unwrap();
        let m = p.cdv_matrix().unwrap();
        let sm = m.symmetric_matrix().unwrap();
        let setup = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let c = schur_certificate(&sm, p.vertices());
        let el = t.elapsed().as_secs_f64();
        match c {
            Ok(c) => {
                let t = Instant::now();
                let v = c.verify(&sm, p.vertices());
                println!("n={n} setup {setup:.2}s cert {el:.2}s verify {:.2}s {:?} |S|={} inertia {:?} tau {:e} {:e} shift {:e}", t.elapsed().as_secs_f64(), v, c.separator.len(), c.inertia, c.tau_solve, c.tau_round, c.shift)
            }
            Err(e) => println!("n={n} {e} after {el:.2}s"),
        }
    }
}
