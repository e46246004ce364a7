//! Writers: cdd `.ine` / `.ext` and the crate's JSON.
//!
//! Every exact number is written in lowest terms, `p/q` or `p`
//! ([`Scalar::to_exact_string`]). The readers read the output back to the same rows.
//! (A value read from a long exponent, e.g. `1e10000`, is written with all its digits and
//! may exceed the default [`NumberLimits::max_digits`](super::NumberLimits) on re-reading.)

use crate::linalg::inertia::{InertiaCertificate, Pivot, SymmetricMatrix};
use crate::linalg::schur::SchurCertificate;
use crate::polytope::{Generator, Inequality, Polytope, PolytopeError};
use crate::scalar::{ExactScalar, Scalar};
use serde_json::{json, Value};
use std::fmt::Write;

fn numtype<'a, Q: ExactScalar + 'a>(mut xs: impl Iterator<Item = &'a Q>) -> &'static str {
    if xs.all(|x| x.is_integer()) {
        "integer"
    } else {
        "rational"
    }
}

/// One cdd row: the entries `x` (negated when their flag is set) separated by spaces, as
/// [`Scalar::to_exact_string`] prints them (`p/q`, `p` when `q = 1`); values whose
/// numerator and denominator fit in `u128` by [`super::print::write_ratio_parts`], without
/// a `String` per number.
fn push_row<'a, Q: ExactScalar + 'a>(
    out: &mut String,
    entries: impl Iterator<Item = (&'a Q, bool)>,
) {
    let mut first = true;
    for (x, negate) in entries {
        if !first {
            out.push(' ');
        }
        first = false;
        match x.to_u128_parts() {
            Some((negative, n, d)) => {
                if n != 0 && negative != negate {
                    out.push('-');
                }
                super::print::write_ratio_parts(out, n, d);
            }
            None if negate => out.push_str(&x.neg().to_exact_string()),
            None => out.push_str(&x.to_exact_string()),
        }
    }
    out.push('\n');
}

/// An H-representation in cdd format: rows `b −a1 … −ad` (meaning `b − a·y ≥ 0`, i.e.
/// `a·y ≤ b`), numtype `integer` when every entry is an integer, else `rational`.
///
/// ```
/// use polardual::io::{read_cdd, write_ine_rows, Rows};
/// use polardual::{Inequality, Rational, Scalar};
/// let h = vec![Inequality { a: vec![Rational::from_i64(1), Rational::from_i64(0)], b: Rational::from_i64(1) }];
/// let text = write_ine_rows(2, &h);
/// assert!(text.contains("1 -1 0\n"));
/// assert_eq!(read_cdd::<Rational>(&text, None).unwrap().rows, Rows::Inequalities(h));
/// ```
pub fn write_ine_rows<Q: ExactScalar>(dim: usize, rows: &[Inequality<Q>]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "* polardual {}: H-representation, {} inequalities a.y <= b as rows b -a",
        env!("CARGO_PKG_VERSION"),
        rows.len()
    );
    out.push_str("H-representation\nbegin\n");
    let nt = numtype(
        rows.iter()
            .flat_map(|r| std::iter::once(&r.b).chain(r.a.iter())),
    );
    let _ = writeln!(out, "{} {} {nt}", rows.len(), dim + 1);
    for r in rows {
        push_row(
            &mut out,
            std::iter::once((&r.b, false)).chain(r.a.iter().map(|x| (x, true))),
        );
    }
    out.push_str("end\n");
    out
}

/// A V-representation in cdd format: rows in the order given, points `1 v…`, rays
/// `0 r…`; numtype `integer` when every coordinate is an integer, else `rational`.
pub fn write_ext_rows<Q: ExactScalar>(dim: usize, rows: &[Generator<Q>]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "* polardual {}: V-representation, {} points (rows 1 v) and {} rays (rows 0 r)",
        env!("CARGO_PKG_VERSION"),
        rows.iter().filter(|g| !g.is_ray()).count(),
        rows.iter().filter(|g| g.is_ray()).count()
    );
    out.push_str("V-representation\nbegin\n");
    let nt = numtype(rows.iter().flat_map(|g| g.coords().iter()));
    let _ = writeln!(out, "{} {} {nt}", rows.len(), dim + 1);
    let one = Q::one();
    let zero = Q::zero();
    for g in rows {
        let lead = if g.is_ray() { &zero } else { &one };
        push_row(
            &mut out,
            std::iter::once(lead)
                .chain(g.coords().iter())
                .map(|x| (x, false)),
        );
    }
    out.push_str("end\n");
    out
}

/// The facets of `p` in cdd `.ine` format (see [`write_ine_rows`]), in facet order.
pub fn write_ine<Q: ExactScalar>(p: &Polytope<Q>) -> String {
    write_ine_rows(p.dim(), p.facets())
}

/// The vertices then the extreme rays of `p` in cdd `.ext` format (see
/// [`write_ext_rows`]), in vertex and ray order.
pub fn write_ext<Q: ExactScalar>(p: &Polytope<Q>) -> String {
    write_ext_rows(p.dim(), &generator_rows(p))
}

/// The vertices then the extreme rays of `p` as generator rows, in vertex and ray order
/// (what [`write_ext`] writes).
pub(crate) fn generator_rows<Q: ExactScalar>(p: &Polytope<Q>) -> Vec<Generator<Q>> {
    p.vertices()
        .iter()
        .cloned()
        .map(Generator::Point)
        .chain(p.rays().iter().cloned().map(Generator::Ray))
        .collect()
}

fn strings<Q: Scalar>(v: &[Q]) -> Value {
    Value::Array(
        v.iter()
            .map(|x| Value::String(x.to_exact_string()))
            .collect(),
    )
}

/// `p` as JSON:
///
/// ```text
/// {"dimension": d,
///  "vertices": [["p/q", …], …], "rays": [[…], …],
///  "inequalities": [[b, a1, …, ad], …]        (a·y ≤ b, one per facet)
///  "vertex_facets": [[facet indices], …], "edges": [[i, j], …],
///  "ray_edges": [[vertex, ray], …], "f_vector": [f0, …],
///  "redundant": [input row indices that are not extreme]}
/// ```
///
/// Every exact number is a string in lowest terms; indices are 0-based. The JSON reader
/// reads it back to the vertices and rays (generators win over `inequalities`). The
/// f-vector comes from the whole face lattice, without a limit: for input from outside,
/// use [`write_json_within`].
pub fn write_json<Q: ExactScalar>(p: &Polytope<Q>) -> Value {
    json_with_f_vector(p, p.f_vector())
}

/// [`write_json`], refused with [`PolytopeError::BudgetExceeded`] (before anything is
/// written) when the face lattice behind `f_vector` needs more than `max_work` units
/// ([`Polytope::f_vector_within`]).
pub fn write_json_within<Q: ExactScalar>(
    p: &Polytope<Q>,
    max_work: u64,
) -> Result<Value, PolytopeError> {
    Ok(json_with_f_vector(p, p.f_vector_within(max_work)?))
}

/// [`write_json`] with its f-vector given.
fn json_with_f_vector<Q: ExactScalar>(p: &Polytope<Q>, f_vector: Vec<usize>) -> Value {
    let ineqs: Vec<Value> = p
        .facets()
        .iter()
        .map(|f| {
            let mut row = vec![Value::String(f.b.to_exact_string())];
            row.extend(f.a.iter().map(|x| Value::String(x.to_exact_string())));
            Value::Array(row)
        })
        .collect();
    json!({
        "dimension": p.dim(),
        "vertices": p.vertices().iter().map(|v| strings(v)).collect::<Vec<_>>(),
        "rays": p.rays().iter().map(|r| strings(r)).collect::<Vec<_>>(),
        "inequalities": ineqs,
        "vertex_facets": p.vertex_facets(),
        "edges": p.edges().iter().map(|&(i, j)| json!([i, j])).collect::<Vec<_>>(),
        "ray_edges": p.ray_edges().iter().map(|&(i, j)| json!([i, j])).collect::<Vec<_>>(),
        "f_vector": f_vector,
        "redundant": p.redundant_rows(),
    })
}

/// The fields every CdV certificate starts with: `format`, `dimension`, `n`, `vertices`
/// and the sparse `matrix`, leaving the `matrix` array open.
fn certificate_head<Q: Scalar>(
    format: &str,
    vertices: &[Vec<Q>],
    m: &SymmetricMatrix<Q>,
) -> String {
    let s = |x: &Q| format!("\"{}\"", x.to_exact_string());
    let mut out = String::new();
    let d = vertices.first().map_or(0, Vec::len);
    let _ = write!(
        out,
        "{{\n  \"format\": \"{format}\",\n  \"dimension\": {d},\n  \"n\": {},\n  \"vertices\": [",
        m.n()
    );
    for (k, v) in vertices.iter().enumerate() {
        let row: Vec<String> = v.iter().map(s).collect();
        let _ = write!(out, "{}[{}]", if k == 0 { "" } else { "," }, row.join(","));
    }
    out.push_str("],\n  \"matrix\": [");
    for (k, (i, j, x)) in m.entries().enumerate() {
        let _ = write!(out, "{}[{i},{j},{}]", if k == 0 { "" } else { "," }, s(x));
    }
    out
}

/// A Schur inertia certificate of a Colin de Verdière matrix as JSON (format
/// `polardual-cdv-schur-certificate-1`, read by `proofs/checker`; the mathematics is in
/// [`crate::linalg::schur`]):
///
/// - `dimension`, `n`, `vertices`, `matrix` as in [`write_cdv_certificate`] (the vertex
///   matrix `V` is the kernel basis, `M V = 0`);
/// - `kernel_rows` (`S₀`, `d` rows with `det V[S₀] ≠ 0`), `separator` (`S`), `interior`
///   (`T`): a partition of `0..n`, the last two sorted;
/// - `x`: `|T|` dyadic strings, `x > 0` with `−M[T, T] x > 0`;
/// - `y`: `|T|` rows of `|S|` dyadic strings, `Y ≈ (−M[T, T])⁻¹ M[T, S]`;
/// - `schur`: `|S|` rows of `|S|` dyadic strings, the symmetric `C_r`;
/// - `tau_solve`, `tau_round`, `shift`: dyadic strings, `τ₁ ≥ ‖g‖‖h‖/ν`,
///   `τ₂ ≥ ‖M[S, S] + M[S, T] Y − C_r‖_F`, `shift ≥ τ₁ + τ₂`;
/// - `inertia`: `{"positive", "zero", "negative"}`.
///
/// # Panics
/// If the certificate holds a non-finite number (never for one from
/// [`crate::linalg::schur::schur_certificate`]).
pub fn write_cdv_schur_certificate<Q: ExactScalar>(
    vertices: &[Vec<Q>],
    m: &SymmetricMatrix<Q>,
    cert: &SchurCertificate,
) -> String {
    let s = |x: f64| {
        let q = Q::from_f64(x).expect("a finite dyadic");
        format!("\"{}\"", q.to_exact_string())
    };
    let list = |v: &[usize]| v.iter().map(usize::to_string).collect::<Vec<_>>().join(",");
    let mut out = certificate_head("polardual-cdv-schur-certificate-1", vertices, m);
    let _ = write!(
        out,
        "],\n  \"kernel_rows\": [{}],\n  \"separator\": [{}],\n  \"interior\": [{}],\n  \"x\": [",
        list(&cert.kernel_rows),
        list(&cert.separator),
        list(&cert.interior)
    );
    let xs: Vec<String> = cert.x.iter().map(|&v| s(v)).collect();
    out.push_str(&xs.join(","));
    let ns = cert.separator.len();
    let rows = |out: &mut String, data: &[f64], count: usize| {
        for k in 0..count {
            let row: Vec<String> = data[k * ns..(k + 1) * ns].iter().map(|&v| s(v)).collect();
            let _ = write!(out, "{}[{}]", if k == 0 { "" } else { "," }, row.join(","));
        }
    };
    out.push_str("],\n  \"y\": [");
    rows(&mut out, &cert.y, cert.interior.len());
    out.push_str("],\n  \"schur\": [");
    rows(&mut out, &cert.schur, ns);
    let _ = writeln!(
        out,
        "],\n  \"tau_solve\": {},\n  \"tau_round\": {},\n  \"shift\": {},\n  \"inertia\": {{\"positive\": {}, \"zero\": {}, \"negative\": {}}}\n}}",
        s(cert.tau_solve),
        s(cert.tau_round),
        s(cert.shift),
        cert.inertia.positive,
        cert.inertia.zero,
        cert.inertia.negative
    );
    out
}

/// A Colin de Verdière inertia certificate as JSON (format `polardual-cdv-certificate-1`,
/// read by `proofs/checker`):
///
/// - `dimension`, `n`, `vertices` (the `n` vertices in order, so that `M V = 0` can be
///   re-checked);
/// - `matrix`: every non-zero entry `[i, j, "value"]` of the symmetric `M`, both triangles,
///   row-major, 0-based vertex indices;
/// - `permutation`: row `k` of `P M Pᵀ` is row `permutation[k]` of `M`;
/// - `l`: the non-zero strictly-lower entries `[i, j, "value"]` (`i > j`, permuted indices)
///   of the unit lower-triangular `L`, column by column;
/// - `d`: the blocks of `D` in order, `{"start": k, "entries": ["a"]}` or
///   `{"start": k, "entries": ["a", "b", "c"]}` for `[[a, b], [b, c]]`;
/// - `inertia`: `{"positive", "zero", "negative"}`.
///
/// Written directly into a string (no intermediate JSON tree), so that certificates of
/// matrices with 10⁴ rows stay cheap.
pub fn write_cdv_certificate<Q: Scalar>(
    vertices: &[Vec<Q>],
    m: &SymmetricMatrix<Q>,
    cert: &InertiaCertificate<Q>,
) -> String {
    let s = |x: &Q| format!("\"{}\"", x.to_exact_string());
    let mut out = certificate_head("polardual-cdv-certificate-1", vertices, m);
    let perm: Vec<String> = cert.permutation.iter().map(usize::to_string).collect();
    let _ = write!(
        out,
        "],\n  \"permutation\": [{}],\n  \"l\": [",
        perm.join(",")
    );
    let mut first = true;
    for (j, col) in cert.l.iter().enumerate() {
        for (i, x) in col {
            let _ = write!(out, "{}[{i},{j},{}]", if first { "" } else { "," }, s(x));
            first = false;
        }
    }
    out.push_str("],\n  \"d\": [");
    for (k, (start, piv)) in cert.blocks.iter().enumerate() {
        let entries: Vec<String> = match piv {
            Pivot::One(a) => vec![s(a)],
            Pivot::Two(a, b, c) => vec![s(a), s(b), s(c)],
        };
        let _ = write!(
            out,
            "{}{{\"start\":{start},\"entries\":[{}]}}",
            if k == 0 { "" } else { "," },
            entries.join(",")
        );
    }
    let _ = writeln!(
        out,
        "],\n  \"inertia\": {{\"positive\": {}, \"zero\": {}, \"negative\": {}}}\n}}",
        cert.inertia.positive, cert.inertia.zero, cert.inertia.negative
    );
    out
}
