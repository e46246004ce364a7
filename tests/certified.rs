//! `check --tol certified` end to end (issue 13, "Done when"): the release CLI accepts the
//! correct `f64` output of another implementation of the same closed form on 10 000 points,
//! rejects one coordinate perturbed by `1e-9`, naming that point, and reports how wide the
//! accepted band was.
//!
//! "Another implementation" is written here, independently of polardual's code, in plain
//! `f64` with another operation order:
//! - 2D (the pentagon of CGAL's documentation, MATH.md): Meyer–Lee–Barr–Desbrun's area form
//!   `w_i = A(v_{i−1}, v_i, v_{i+1}) / (A(x, v_{i−1}, v_i) A(x, v_i, v_{i+1}))`, `A` the
//!   signed triangle area by the shoelace formula (edge normals, not polardual's primitive
//!   facet rows);
//! - 3D and 4D (simple polytopes, a cube and a tesseract each with one corner cut off, facets
//!   written down by hand below): Warren's form for simple vertices,
//!   `w_i = |det(n_f : f ∋ v_i)| / Π_{f ∋ v_i} ℓ_f(x)` (the factor `1/(d−1)!` is common to all
//!   vertices and dropped), the determinant by Gaussian elimination in `f64`, the normals
//!   scaled by 3, and the slack as `n_f · (v − x)` with `v` a vertex on `f`.
//!
//! The facets through each vertex are found by exact integer evaluation of the inequalities.
//! The points are convex combinations of the vertices with pseudo-random positive weights,
//! printed as the shortest decimal of their `f64` value (read back exactly by `check`), so
//! both sides evaluate at the same point.

mod common;
use common::{assert_one_line_error, run, stderr, write_temp, Lcg};
use serde_json::Value;

/// `n` interior points: convex combinations of `verts` with weights in (0, 1].
fn interior_points(verts: &[Vec<f64>], n: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut r = Lcg(seed);
    let d = verts[0].len();
    (0..n)
        .map(|_| {
            let lam: Vec<f64> = verts.iter().map(|_| r.unit_millionths().powi(3)).collect();
            let tot: f64 = lam.iter().sum();
            (0..d)
                .map(|k| verts.iter().zip(&lam).map(|(v, l)| v[k] * l).sum::<f64>() / tot)
                .collect()
        })
        .collect()
}

/// Meyer–Lee–Barr–Desbrun in f64 (counter-clockwise polygon).
fn mlbd(verts: &[Vec<f64>], x: &[f64]) -> Vec<f64> {
    let n = verts.len();
    let area = |a: &[f64], b: &[f64], c: &[f64]| {
        0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]))
    };
    let w: Vec<f64> = (0..n)
        .map(|i| {
            let (p, v, q) = (&verts[(i + n - 1) % n], &verts[i], &verts[(i + 1) % n]);
            area(p, v, q) / (area(x, p, v) * area(x, v, q))
        })
        .collect();
    let s: f64 = w.iter().sum();
    w.iter().map(|wi| wi / s).collect()
}

/// A simple polytope given by its vertices and facets `n·y ≤ b` (integers).
struct Simple {
    verts: Vec<Vec<i64>>,
    facets: Vec<(Vec<i64>, i64)>,
}

impl Simple {
    /// The facets through vertex `i` (exact integer test).
    fn tight(&self, i: usize) -> Vec<usize> {
        let v = &self.verts[i];
        (0..self.facets.len())
            .filter(|&f| {
                let (n, b) = &self.facets[f];
                n.iter().zip(v).map(|(a, c)| a * c).sum::<i64>() == *b
            })
            .collect()
    }

    /// Warren's form for simple vertices in f64 (see the module documentation).
    fn warren(&self, x: &[f64]) -> Vec<f64> {
        let d = x.len();
        let w: Vec<f64> = (0..self.verts.len())
            .map(|i| {
                let t = self.tight(i);
                assert_eq!(t.len(), d, "vertex {i} is not simple");
                let rows: Vec<Vec<f64>> = t
                    .iter()
                    .map(|&f| self.facets[f].0.iter().map(|&a| 3.0 * a as f64).collect())
                    .collect();
                let det = det_f64(rows.clone()).abs();
                let v: Vec<f64> = self.verts[i].iter().map(|&c| c as f64).collect();
                let prod = rows.iter().fold(1.0, |p, n| {
                    p * n
                        .iter()
                        .zip(&v)
                        .zip(x)
                        .map(|((a, vk), xk)| a * (vk - xk))
                        .sum::<f64>()
                });
                det / prod
            })
            .collect();
        let s: f64 = w.iter().sum();
        w.iter().map(|wi| wi / s).collect()
    }

    fn ext(&self) -> String {
        let d = self.verts[0].len();
        let mut s = format!(
            "V-representation\nbegin\n{} {} integer\n",
            self.verts.len(),
            d + 1
        );
        for v in &self.verts {
            let row: Vec<String> = v.iter().map(i64::to_string).collect();
            s.push_str(&format!("1 {}\n", row.join(" ")));
        }
        s.push_str("end\n");
        s
    }

    fn verts_f64(&self) -> Vec<Vec<f64>> {
        self.verts
            .iter()
            .map(|v| v.iter().map(|&c| c as f64).collect())
            .collect()
    }
}

/// Determinant by Gaussian elimination with partial pivoting, in f64.
fn det_f64(mut m: Vec<Vec<f64>>) -> f64 {
    let n = m.len();
    let mut det = 1.0;
    for c in 0..n {
        let p = (c..n)
            .max_by(|&a, &b| m[a][c].abs().total_cmp(&m[b][c].abs()))
            .unwrap();
        if m[p][c] == 0.0 {
            return 0.0;
        }
        if p != c {
            m.swap(p, c);
            det = -det;
        }
        det *= m[c][c];
        let pivot = m[c].clone();
        for row in m.iter_mut().skip(c + 1) {
            let f = row[c] / pivot[c];
            for (x, p) in row.iter_mut().zip(&pivot).skip(c) {
                *x -= f * p;
            }
        }
    }
    det
}

/// The box `[0, 2]^d` with the corner `(2, …, 2)` cut off by `Σ y ≤ 2d − 1`: a simple
/// polytope (the cut meets only the d edges at that corner, at their midpoints).
fn cut_box(d: usize) -> Simple {
    let mut verts = Vec::new();
    for m in 0..(1u32 << d) {
        let v: Vec<i64> = (0..d).map(|k| 2 * ((m >> k) & 1) as i64).collect();
        if v.iter().all(|&c| c == 2) {
            for k in 0..d {
                let mut u = vec![2; d];
                u[k] = 1;
                verts.push(u);
            }
        } else {
            verts.push(v);
        }
    }
    let mut facets = Vec::new();
    for k in 0..d {
        let mut n = vec![0; d];
        n[k] = -1;
        facets.push((n.clone(), 0));
        n[k] = 1;
        facets.push((n, 2));
    }
    facets.push((vec![1; d], 2 * d as i64 - 1));
    Simple { verts, facets }
}

fn rows(v: &[Vec<f64>]) -> String {
    v.iter()
        .map(|r| {
            let s: Vec<String> = r.iter().map(|c| format!("{c:e}")).collect();
            s.join(" ") + "\n"
        })
        .collect()
}

fn check_json(file: &str, pts: &str, vals: &str) -> (Option<i32>, Value) {
    let o = run(&[
        "check",
        file,
        "--points",
        pts,
        "--values",
        vals,
        "--tol",
        "certified",
        "--json",
    ]);
    let v = serde_json::from_slice(&o.stdout).unwrap_or_else(|_| panic!("JSON: {}", stderr(&o)));
    (o.status.code(), v)
}

/// The done-when on one polytope: with `good`, the correct values pass (exit 0); then one
/// coordinate of one point perturbed by `1e-9` fails (exit 1) naming that point, and every
/// other point passes (exactly one point is beyond); the band widths are reported.
fn done_when(name: &str, ext: &str, pts: &[Vec<f64>], vals: &[Vec<f64>], good: bool) {
    let file = write_temp(&format!("{name}.ext"), ext);
    let p = write_temp(&format!("{name}.pts"), &rows(pts));
    if good {
        let goodf = write_temp(&format!("{name}.vals"), &rows(vals));
        let (code, r) = check_json(&file, &p, &goodf);
        assert_eq!(code, Some(0), "{name}: {r:#}");
        assert_eq!(r["certified"]["outside"], 0, "{name}");
    }
    let (at, entry) = (pts.len() * 3 / 7, 2);
    let mut bad = vals.to_vec();
    bad[at][entry] += 1e-9;
    let badf = write_temp(&format!("{name}.bad"), &rows(&bad));
    let (code, r) = check_json(&file, &p, &badf);
    assert_eq!(code, Some(1), "{name}: {r:#}");
    assert_eq!(r["points"], pts.len() as u64, "{name}");
    assert_eq!(r["beyond_tolerance"], 1, "{name}");
    assert_eq!(r["worst_point"], at as u64, "{name}");
    assert_eq!(r["first_beyond"], at as u64, "{name}");
    assert_eq!(r["worst"]["entry"], entry as u64, "{name}");
    let c = &r["certified"];
    assert_eq!(c["outside"], 1, "{name}");
    assert_eq!(
        c["unbounded"], 0,
        "{name}: interior points, none within rounding of a facet"
    );
    // the band is reported; on a typical point it is narrow, far below the 1e-9 that must
    // fail, and not 0 (the interior coordinates are not all exact in f64); the widest
    // bands are those of points near the boundary (the weights λ³ put some there), where
    // the slacks lose relative accuracy
    let bw = &c["band_width"];
    let f = |k: &str| bw[k].as_f64().unwrap();
    assert!(
        f("median_rel") > 0.0 && f("median_rel") < 1e-12,
        "{name}: {bw}"
    );
    assert!(
        f("median_abs") > 0.0 && f("median_abs") < 1e-12,
        "{name}: {bw}"
    );
    assert!(f("max_rel") >= f("median_rel") && f("max_abs") >= f("median_abs"));
    let widened = c["only_by_widening"].as_u64().unwrap();
    let inside = c["in_enclosure"].as_u64().unwrap();
    assert_eq!(widened + inside + 1, pts.len() as u64, "{name}");
    eprintln!(
        "{name}: {} points, {inside} in the enclosure, {widened} only by the widening, band width {bw}",
        pts.len()
    );
}

#[test]
fn certified_accepts_another_implementation_and_rejects_1e_9() {
    // the pentagon of MATH.md (CGAL's documentation), counter-clockwise, scaled by 4 to
    // integers: (0,0), (4,0), (5,3), (2,6), (-1,3)
    let pent = Simple {
        verts: vec![vec![0, 0], vec![4, 0], vec![5, 3], vec![2, 6], vec![-1, 3]],
        facets: Vec::new(),
    };
    let pv = pent.verts_f64();
    let pts = interior_points(&pv, 10_000, 1);
    let vals: Vec<Vec<f64>> = pts.iter().map(|x| mlbd(&pv, x)).collect();
    done_when("pentagon", &pent.ext(), &pts, &vals, true);
    // 3D and 4D: fewer points (the exact side of `check` costs most there; CI time), the
    // perturbed run only (exactly one point beyond: the others passed)
    for (d, n) in [(3, 4_000), (4, 2_000)] {
        let p = cut_box(d);
        let pts = interior_points(&p.verts_f64(), n, d as u64);
        let vals: Vec<Vec<f64>> = pts.iter().map(|x| p.warren(x)).collect();
        done_when(&format!("cut-box-{d}"), &p.ext(), &pts, &vals, false);
    }
}

/// polardual's own `coords --f64` output lies in every enclosure (proofs/interval-inclusion.md,
/// "Where the sequences come from": its slacks are the correctly rounded exact ones, inside
/// the slack enclosures, and the rest of its sequence is the one enclosed), so nothing
/// passes only by the widening, even with `--widen 1`.
#[test]
fn certified_own_f64_output_is_inside() {
    let p = cut_box(3);
    let ext = write_temp("own.ext", &p.ext());
    let pts = rows(&interior_points(&p.verts_f64(), 1_000, 7));
    let ptsf = write_temp("own.pts", &pts);
    let o = run(&["coords", &ext, "--points", &ptsf, "--f64"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let vals = write_temp("own.vals", &String::from_utf8_lossy(&o.stdout));
    let o = run(&[
        "check",
        &ext,
        "--points",
        &ptsf,
        "--values",
        &vals,
        "--tol",
        "certified",
        "--widen",
        "1",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let r: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(r["certified"]["in_enclosure"], 1_000, "{r:#}");
    assert_eq!(r["certified"]["only_by_widening"], 0);
}

/// What `--tol certified` does not support, and `--widen` misuse: one `error:` line, exit 2.
#[test]
fn certified_usage_errors() {
    let sq = write_temp(
        "sq.ext",
        "V-representation\nbegin\n4 3 integer\n1 0 0\n1 1 0\n1 1 1\n1 0 1\nend\n",
    );
    let pts = write_temp("sq.pts", "1/2 1/2\n");
    let vals = write_temp("sq.vals", "0.25 0.25 0.25 0.25\n");
    let base = ["check", &sq, "--points", &pts, "--values", &vals];
    let with = |extra: &[&str]| {
        let mut a = base.to_vec();
        a.extend_from_slice(extra);
        run(&a)
    };
    assert_one_line_error(&with(&["--widen", "2"]), &["--widen", "--tol certified"]);
    assert_one_line_error(
        &with(&["--tol", "certified", "--widen", "0.5"]),
        &["--widen", ">= 1"],
    );
    assert_one_line_error(
        &with(&["--tol", "certified", "--gradients", &vals]),
        &["--gradients", "not supported"],
    );
    let ray = write_temp(
        "ray.ext",
        "V-representation\nbegin\n3 3 integer\n1 0 0\n0 1 0\n0 0 1\nend\n",
    );
    let o = run(&[
        "check",
        &ray,
        "--points",
        &pts,
        "--values",
        &vals,
        "--tol",
        "certified",
    ]);
    assert_one_line_error(&o, &["unbounded", "not supported"]);
    // the bilinear square at (1/2, 1/2): 1/4 each (MATH.md, "Box"); exact in f64, so the
    // band is degenerate there and the exact values pass
    let o = with(&["--tol", "certified"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

/// The band arithmetic of the judge, by hand: the enclosure `[1/4, 1/2]` widened by `K = 2`
/// is `3/8 ± 2 · 1/8 = [1/8, 5/8]`; `3/10` is in the enclosure, `3/5` only in the band,
/// `7/10` is `7/10 − 5/8 = 3/40` beyond it; an unbounded enclosure passes anything.
#[test]
fn band_arithmetic_by_hand() {
    use polardual::oracle::{Judge, Options, Sample};
    use polardual::{Rational, Scalar};
    let q = |p, d| Rational::from_ratio(p, d);
    let x = [q(1, 2)];
    let expected = [q(3, 8), q(5, 8)];
    let band = [(0.25, 0.5), (0.5, 0.75)];
    let mut j = Judge::certified(Options::default(), 2.0);
    let mut add = |given: &[Rational], bands: Option<&[(f64, f64)]>| {
        let s = Sample {
            x: &x,
            expected: &expected,
            given,
            vertex_entries: None,
            weight_sum: None,
            location: None,
            lines: None,
        };
        j.add_certified(&s, bands).unwrap();
    };
    add(&[q(3, 10), q(5, 8)], Some(&band)); // point 0: in the enclosure
    add(&[q(3, 5), q(5, 8)], Some(&band)); // point 1: only by the widening
    add(&[q(7, 10), q(5, 8)], Some(&band)); // point 2: outside by 3/40
    add(&[q(100, 1), q(-7, 1)], None); // point 3: unbounded enclosure
    let r = j.report();
    let c = r.certified.as_ref().unwrap();
    assert_eq!(
        (c.in_enclosure, c.only_by_widening, c.outside, c.unbounded),
        (1, 1, 1, 1)
    );
    assert_eq!(r.beyond_tolerance, 1);
    assert_eq!(r.first_beyond, Some(2));
    let w = r.worst_point.unwrap();
    assert_eq!((w.index, w.entry), (2, 0));
    assert_eq!(w.error, (q(3, 40)).to_f64());
    // band width 5/8 − 1/8 = 1/2 at every bounded point (entry 1: 7/8 − 3/8 = 1/2 too);
    // relative 1/2 / (3/8) = 4/3
    let b = c.widths.as_ref().unwrap();
    assert_eq!((b.max_abs, b.median_abs), (0.5, 0.5));
    assert_eq!(b.max_rel, q(4, 3).to_f64());
}
