//! CdV Schur-complement certificates (`"format": "polardual-cdv-schur-certificate-1"`):
//! the inertia of a large sparse symmetric `M` from a known kernel, an M-matrix block and
//! a small, approximately computed Schur complement whose error is bounded exactly.
//!
//! # The certificate
//! `V` (`vertices`, `n × d`) with `M V = 0`; a partition of the rows `0..n` into
//! `S0` (`kernel_rows`, `d` rows), a separator `S` and an interior `T`; a vector `x > 0`
//! on `T`; an approximate solution `Y ≈ K⁻¹ M[T,S]` where `K = −M[T,T]`; a rounded Schur
//! complement `C_r` (`schur`); three bounds `tau_solve`, `tau_round`, `shift`; and the
//! claimed inertia. Everything below is exact rational (mostly integer) arithmetic.
//!
//! # Why a passing certificate proves the inertia
//! Write `R = T ∪ S` and `inertia = (positive, zero, negative)`.
//!
//! 1. *The kernel.* If `M V = 0` and the `d × d` block `V[S0]` is invertible, then every
//!    `z ∈ ℝⁿ` splits uniquely as `z = V a + y` with `y` vanishing on `S0` (solve
//!    `V[S0] a = z[S0]`). As `M` is symmetric, `Vᵀ M = 0`, so `zᵀ M z = yᵀ M y =
//!    y[R]ᵀ M[R,R] y[R]`: the quadratic form of `M` is that of `M[R,R]` composed with the
//!    surjection `z ↦ y[R]`, whose kernel is the `d`-dimensional column space of `V`. By
//!    Sylvester's law, `inertia(M) = inertia(M[R,R]) + (0, d, 0)`.
//! 2. *The interior block.* `K` is symmetric with non-positive off-diagonal entries (a
//!    Z-matrix) and `K x > 0` for some `x > 0`: a nonsingular M-matrix. Hence `K⁻¹ ≥ 0`
//!    entrywise, and being symmetric, `K` is positive definite, so `M[T,T] = −K` has `|T|`
//!    negative eigenvalues. With `ν = min_t (K x)_t > 0`, `K (x/ν) ≥ 1` gives
//!    `K⁻¹ 1 ≤ x/ν`, and for any `r`, `|K⁻¹ r| ≤ K⁻¹ |r| ≤ ‖r‖∞ x/ν` entrywise. As
//!    `M[T,T]` is invertible, Haynsworth's inertia additivity gives
//!    `inertia(M[R,R]) = inertia(M[T,T]) + inertia(C)` for the exact Schur complement
//!    `C = M[S,S] − M[S,T] M[T,T]⁻¹ M[T,S] = M[S,S] + M[S,T] K⁻¹ M[T,S]`.
//! 3. *The solve error.* Let `E = K Y − M[T,S]` (entry `E_tb = −Σ_{j∈T} M_tj Y_jb −
//!    M_{t,S_b}`), `h_b = max_t |E_tb|` and `g_a = Σ_t |M_{S_a,t}| x_t`. Then
//!    `K⁻¹ M[T,S] = Y − K⁻¹ E`, so `C = C_a − M[S,T] K⁻¹ E` with `C_a = M[S,S] +
//!    M[S,T] Y` computed exactly here, and by 2, `|(M[S,T] K⁻¹ E)_ab| ≤ g_a h_b / ν`. Its
//!    Frobenius norm is at most `√(Σ g_a² · Σ h_b²) / ν ≤ tau_solve`. With
//!    `‖C_a − C_r‖_F ≤ tau_round`, the spectral norm satisfies `‖C − C_r‖₂ ≤
//!    ‖C − C_a‖_F + ‖C_a − C_r‖_F ≤ tau_solve + tau_round ≤ shift`.
//! 4. *Weyl.* `C` and `C_r` are symmetric, so their sorted eigenvalues differ by at most
//!    `shift`. An eigenvalue of `C_r` above `shift` belongs to a positive eigenvalue of
//!    `C`, one below `−shift` to a negative one. `p` = the number of positive eigenvalues
//!    of `C_r − shift·I`, `q` = the number of negative eigenvalues of `C_r + shift·I`
//!    (both exact, by [`inertia`]); if `p + q = |S|`, then `inertia(C) = (p, 0, q)`.
//!
//! Together: `inertia(M) = (p, d, |T| + q)`, which must be the claim; and, as for the
//! L D Lᵀ certificate, the claim must be the Colin de Verdière inertia `(1, d, n − d − 1)`.
//!
//! # Cost
//! The heavy part is `E` (`|T| · |S|` sparse dot products). It is done in integers: each
//! row of `M` is put over one common denominator, each column of `Y` over one common
//! denominator (a power of two for the dyadic `Y` polardual writes), so that every
//! `E_tb` is an integer dot product over a known positive denominator, and the maxima
//! `h_b` are taken by cross-multiplication, and the rows are shared among a few threads.
//! The two inertias of step 4 are usually decided by an exact congruence to a diagonally
//! dominant matrix ([`inertia`]), which keeps a 300-row separator to seconds. No
//! floating point is used anywhere.

use crate::cdv::{self, Inertia, Rows};
use crate::json::{self, show, Read};
use crate::{Kind, Outcome};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use serde_json::{Map, Value};
use std::cmp::Ordering;

/// A Schur certificate as read from JSON (shapes checked, meaning not yet).
#[derive(Clone, Debug)]
pub struct Certificate {
    /// `d`.
    pub dimension: usize,
    /// `n`.
    pub n: usize,
    /// `V`, `n` rows of `d` numbers: the kernel basis (`M V = 0`).
    pub vertices: Vec<Vec<BigRational>>,
    /// Nonzero entries `(i, j, M_ij)` of `M`, both triangles.
    pub matrix: Vec<(usize, usize, BigRational)>,
    /// `S0`: `d` rows where `V` is invertible.
    pub kernel_rows: Vec<usize>,
    /// `S`, sorted.
    pub separator: Vec<usize>,
    /// `T`, sorted.
    pub interior: Vec<usize>,
    /// `x > 0` with `K x > 0`, by position in `interior`.
    pub x: Vec<BigRational>,
    /// `Y ≈ K⁻¹ M[T,S]`: rows by position in `interior`, columns by position in `separator`.
    pub y: Vec<Vec<BigRational>>,
    /// `C_r`, the rounded Schur complement, `|S| × |S|`.
    pub schur: Vec<Vec<BigRational>>,
    /// Bound on `‖C − C_a‖_F` (the error of `Y`).
    pub tau_solve: BigRational,
    /// Bound on `‖C_a − C_r‖_F` (the rounding of `C_a`).
    pub tau_round: BigRational,
    /// Bound on `‖C − C_r‖₂`, at least `tau_solve + tau_round`.
    pub shift: BigRational,
    /// The claimed inertia of `M`.
    pub inertia: Inertia,
}

/// Read a Schur certificate's fields.
///
/// # Errors
/// A missing field, a wrong JSON type or a bad number.
pub fn read(o: &Map<String, Value>) -> Read<Certificate> {
    let get = |name: &str| json::field(o, name, "document");
    let matrix = json::array(get("matrix")?, "matrix")?
        .iter()
        .enumerate()
        .map(|(k, t)| json::triple(t, &format!("matrix[{k}]")))
        .collect::<Read<Vec<_>>>()?;
    Ok(Certificate {
        dimension: json::index(get("dimension")?, "dimension")?,
        n: json::index(get("n")?, "n")?,
        vertices: json::rational_rows(get("vertices")?, "vertices")?,
        matrix,
        kernel_rows: json::index_vec(get("kernel_rows")?, "kernel_rows")?,
        separator: json::index_vec(get("separator")?, "separator")?,
        interior: json::index_vec(get("interior")?, "interior")?,
        x: json::rational_vec(get("x")?, "x")?,
        y: json::rational_rows(get("y")?, "y")?,
        schur: json::rational_rows(get("schur")?, "schur")?,
        tau_solve: json::rational(get("tau_solve")?, "tau_solve")?,
        tau_round: json::rational(get("tau_round")?, "tau_round")?,
        shift: json::rational(get("shift")?, "shift")?,
        inertia: cdv::read_inertia(o)?,
    })
}

/// Read and check a Schur certificate.
///
/// # Errors
/// As in [`read`].
pub fn check(o: &Map<String, Value>) -> Read<Outcome> {
    let c = read(o)?;
    let (summary, failures) = verify(&c);
    Ok(Outcome {
        kind: Kind::CdvSchurCertificate,
        summary,
        failures,
    })
}

/// Where a row of `M` belongs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Place {
    Kernel,
    Separator(usize),
    Interior(usize),
}

/// Check 1's shapes: lengths, and that the three index sets partition `0..n`. On success,
/// the place of every row.
fn shapes(c: &Certificate) -> Result<Vec<Place>, Vec<String>> {
    let (n, d) = (c.n, c.dimension);
    let (ns, nt) = (c.separator.len(), c.interior.len());
    let mut f = Vec::new();
    if c.vertices.len() != n || c.vertices.iter().any(|v| v.len() != d) {
        f.push(format!(
            "\"vertices\" must be {n} rows of length {d} (dimension), found {} rows",
            c.vertices.len()
        ));
    }
    if c.kernel_rows.len() != d {
        f.push(format!(
            "\"kernel_rows\" has {} entries, expected d = {d}",
            c.kernel_rows.len()
        ));
    }
    for (name, set) in [("separator", &c.separator), ("interior", &c.interior)] {
        if let Some(k) = set.windows(2).position(|w| w[0] >= w[1]) {
            f.push(format!(
                "\"{name}\" is not strictly increasing: entry {} is {}, entry {} is {}",
                k,
                set[k],
                k + 1,
                set[k + 1]
            ));
        }
    }
    let mut place: Vec<Option<Place>> = vec![None; n];
    let name = |p: Place| match p {
        Place::Kernel => "kernel_rows",
        Place::Separator(_) => "separator",
        Place::Interior(_) => "interior",
    };
    // each index set, and the place of its k-th entry
    type Set<'a> = (&'a [usize], fn(usize) -> Place);
    let sets: [Set; 3] = [
        (&c.kernel_rows, |_| Place::Kernel),
        (&c.separator, Place::Separator),
        (&c.interior, Place::Interior),
    ];
    let mut covered = true;
    'partition: for (set, at) in sets {
        for (k, &i) in set.iter().enumerate() {
            let here = at(k);
            if i >= n {
                f.push(format!(
                    "{}[{k}] = {i} is not a row index 0..{n}",
                    name(here)
                ));
                covered = false;
                break 'partition;
            }
            if let Some(was) = place[i] {
                f.push(format!(
                    "kernel_rows, separator and interior are not a partition of 0..{n}: \
                     row {i} is in {} and again in {}",
                    name(was),
                    name(here)
                ));
                covered = false;
                break 'partition;
            }
            place[i] = Some(here);
        }
    }
    if covered {
        if let Some(i) = place.iter().position(Option::is_none) {
            f.push(format!(
                "kernel_rows, separator and interior are not a partition of 0..{n}: \
                 row {i} is in none of them"
            ));
        }
    }
    if c.x.len() != nt {
        f.push(format!(
            "\"x\" has {} entries, expected |interior| = {nt}",
            c.x.len()
        ));
    }
    if c.y.len() != nt || c.y.iter().any(|r| r.len() != ns) {
        f.push(format!(
            "\"y\" must be {nt} rows (|interior|) of length {ns} (|separator|), found {} rows",
            c.y.len()
        ));
    }
    if c.schur.len() != ns || c.schur.iter().any(|r| r.len() != ns) {
        f.push(format!(
            "\"schur\" must be {ns} rows of length {ns} (|separator|), found {} rows",
            c.schur.len()
        ));
    }
    if f.is_empty() {
        // every row has its place (checked above), so nothing is dropped here
        Ok(place.into_iter().flatten().collect())
    } else {
        Err(f)
    }
}

/// The exponent `k` when the positive `a` is `2^k`.
fn log2_exact(a: &BigInt) -> Option<u64> {
    if a.magnitude().count_ones() == 1 {
        a.magnitude().trailing_zeros()
    } else {
        None
    }
}

/// `lcm(a, b)` of positive integers: the larger when both are powers of two (the dyadic
/// numbers polardual writes), otherwise `a · (b / gcd(a, b))` with the gcd that
/// `num-rational` finds when it reduces `a/b` (the reduced denominator is
/// `b / gcd(a, b)`).
fn lcm(a: &BigInt, b: &BigInt) -> BigInt {
    if b.is_one() || a == b {
        a.clone()
    } else if a.is_one() {
        b.clone()
    } else if let (Some(x), Some(y)) = (log2_exact(a), log2_exact(b)) {
        if x >= y {
            a.clone()
        } else {
            b.clone()
        }
    } else {
        a * BigRational::new(a.clone(), b.clone()).denom()
    }
}

/// The numerator of `v` over the common denominator `l` (a multiple of `v`'s):
/// `v · l`, by a shift when both denominators are powers of two.
fn over(v: &BigRational, l: &BigInt) -> BigInt {
    if v.denom() == l {
        return v.numer().clone();
    }
    match (log2_exact(v.denom()), log2_exact(l)) {
        (Some(x), Some(y)) => v.numer() << (y - x),
        _ => v.numer() * (l / v.denom()),
    }
}

/// Compare `a/b` with `c/d` for `a, c ≥ 0` and `b, d > 0`, by `a·d` against `c·b`, with a
/// shortcut on bit lengths (`bits(u·v)` is `bits(u) + bits(v)` or one less).
fn cmp_frac(a: &BigInt, b: &BigInt, c: &BigInt, d: &BigInt) -> Ordering {
    match (a.is_zero(), c.is_zero()) {
        (true, true) => return Ordering::Equal,
        (true, false) => return Ordering::Less,
        (false, true) => return Ordering::Greater,
        _ => {}
    }
    let left = a.bits() + d.bits();
    let right = c.bits() + b.bits();
    if left > right + 1 {
        Ordering::Greater
    } else if right > left + 1 {
        Ordering::Less
    } else {
        (a * d).cmp(&(c * b))
    }
}

/// A row of `M` restricted to the columns in `T ∪ S`, over one common denominator:
/// `M_rj = interior/separator numerator / den`.
struct Scaled {
    /// The positive common denominator.
    den: BigInt,
    /// `(position in interior, numerator)`.
    interior: Vec<(usize, BigInt)>,
    /// `(position in separator, numerator)`, by increasing position.
    separator: Vec<(usize, BigInt)>,
}

impl Scaled {
    fn new(row: &[(usize, BigRational)], place: &[Place]) -> Scaled {
        let mut den = BigInt::one();
        for (j, v) in row {
            if place[*j] != Place::Kernel {
                den = lcm(&den, v.denom());
            }
        }
        let mut interior = Vec::new();
        let mut separator = Vec::new();
        for (j, v) in row {
            let num = || over(v, &den);
            match place[*j] {
                Place::Kernel => {}
                Place::Interior(p) => interior.push((p, num())),
                Place::Separator(b) => separator.push((b, num())),
            }
        }
        Scaled {
            den,
            interior,
            separator,
        }
    }

    /// `(M_{r,S_b} + Σ_{j∈T} M_rj Y_jb) · den · L_b` for every separator position `b`, as
    /// integers (`Y_jb = ynum[j][b] / L_b`).
    fn times_y(&self, ynum: &[Vec<BigInt>], l: &[BigInt]) -> Vec<BigInt> {
        let mut acc = vec![BigInt::zero(); l.len()];
        for (p, n) in &self.interior {
            for (a, y) in acc.iter_mut().zip(&ynum[*p]) {
                if !y.is_zero() {
                    *a += n * y;
                }
            }
        }
        for (b, n) in &self.separator {
            acc[*b] += n * &l[*b];
        }
        acc
    }
}

/// A non-negative fraction `num / den` (`den > 0`) kept unreduced. The sums of squares
/// below add many fractions with unrelated denominators; reducing after each addition
/// (a gcd of ever longer integers) would cost far more than the multiplications.
#[derive(Clone, Debug)]
struct Frac {
    num: BigInt,
    den: BigInt,
}

impl Frac {
    fn zero() -> Frac {
        Frac {
            num: BigInt::zero(),
            den: BigInt::one(),
        }
    }

    fn of(x: &BigRational) -> Frac {
        Frac {
            num: x.numer().clone(),
            den: x.denom().clone(),
        }
    }

    /// `self += num / den`.
    fn add(&mut self, num: &BigInt, den: &BigInt) {
        if num.is_zero() {
            return;
        }
        if *den == self.den {
            self.num += num;
        } else {
            self.num = &self.num * den + num * &self.den;
            self.den *= den;
        }
    }

    fn mul(&self, o: &Frac) -> Frac {
        Frac {
            num: &self.num * &o.num,
            den: &self.den * &o.den,
        }
    }

    fn cmp(&self, o: &Frac) -> Ordering {
        (&self.num * &o.den).cmp(&(&o.num * &self.den))
    }

    fn brief(&self) -> String {
        brief_parts(&self.num, &self.den)
    }
}

/// A rational shown exactly when short, else as `≈ m.mmmmme±k` (truncated; computed with
/// integers, for messages only).
fn brief(x: &BigRational) -> String {
    brief_parts(x.numer(), x.denom())
}

/// [`brief`] of `a / b`, `b > 0`, not necessarily in lowest terms.
fn brief_parts(a: &BigInt, b: &BigInt) -> String {
    if a.bits() + b.bits() <= 120 {
        return show(&BigRational::new(a.clone(), b.clone()));
    }
    let digits = |v: &BigInt| v.magnitude().to_string().len() as i64;
    let k = digits(a) - digits(b) - 6;
    let ten = BigInt::from(10u8);
    let q = if k >= 0 {
        a.abs() / (b * num_traits::pow(ten, k as usize))
    } else {
        a.abs() * num_traits::pow(ten, (-k) as usize) / b
    };
    let s = q.to_string();
    let e = k + s.len() as i64 - 1;
    let sign = if a.is_negative() { "-" } else { "" };
    format!("≈ {sign}{}.{}e{e}", &s[..1], &s[1..s.len().min(6)])
}

/// The number of rows out of which the first failure of a kind is reported.
fn more(count: usize) -> String {
    if count > 1 {
        format!(" ({} such rows in all)", count)
    } else {
        String::new()
    }
}

/// `f` applied to consecutive chunks of `items` on a few threads (as many as the machine
/// offers, at most 8), the results in chunk order. Only whole-row work is split this
/// way, and every caller combines the chunks' results so that the split cannot change
/// the outcome.
fn par_chunks<T: Sync, R: Send>(items: &[T], f: impl Fn(&[T]) -> R + Sync) -> Vec<R> {
    let threads = std::thread::available_parallelism().map_or(1, |t| t.get().min(8));
    if threads <= 1 || items.len() < 256 {
        return vec![f(items)];
    }
    let f = &f;
    std::thread::scope(|scope| {
        let workers: Vec<_> = items
            .chunks(items.len().div_ceil(threads))
            .map(|chunk| scope.spawn(move || f(chunk)))
            .collect();
        workers
            .into_iter()
            .map(|w| w.join().expect("a checker thread panicked"))
            .collect()
    })
}

/// The least common denominator of some positive integers: the largest when all are
/// powers of two (no big-integer work per entry), else an lcm fold.
fn common_den<'a>(dens: impl Iterator<Item = &'a BigInt>) -> BigInt {
    let mut max_exp = 0u64;
    let mut other: Option<BigInt> = None;
    for v in dens {
        match (&mut other, log2_exact(v)) {
            (None, Some(k)) => max_exp = max_exp.max(k),
            (None, None) => other = Some(v.clone()),
            (Some(l), _) => {
                if !v.is_one() && v != l {
                    *l = lcm(l, v);
                }
            }
        }
    }
    let two_part = BigInt::one() << max_exp;
    match other {
        None => two_part,
        Some(l) => lcm(&l, &two_part),
    }
}

/// All the checks on a read certificate: `(summary, failures)`.
pub fn verify(c: &Certificate) -> (String, Vec<String>) {
    let (n, d) = (c.n, c.dimension);
    let (ns, nt) = (c.separator.len(), c.interior.len());

    // --- 1. M in range, no duplicates, symmetric; shapes and the partition
    let m: Rows = match cdv::by_rows(n, &c.matrix, "matrix") {
        Ok(m) => m,
        Err(e) => return (String::new(), vec![e]),
    };
    let mut failures = Vec::new();
    if let Some(e) = cdv::asymmetry(&m) {
        failures.push(e);
    }
    let place = match shapes(c) {
        Ok(p) => p,
        Err(f) => {
            failures.extend(f);
            return (String::new(), failures);
        }
    };
    let nnz: usize = m.iter().map(Vec::len).sum();

    // --- 2. M V = 0, V[S0] invertible
    if let Some((i, k, s)) = cdv::mv_nonzero(&m, &c.vertices) {
        failures.push(format!(
            "M V ≠ 0: (M V)[{i}][{k}] = {} (row {i} of M applied to coordinate {k} of the vertices)",
            brief(&s)
        ));
    }
    let v0: Vec<Vec<BigRational>> = c
        .kernel_rows
        .iter()
        .map(|&i| c.vertices[i].clone())
        .collect();
    if cdv::rank(&v0) != d {
        failures.push(format!(
            "V[kernel_rows] is singular: the vertices in rows {:?} are linearly dependent",
            c.kernel_rows
        ));
    }

    // --- 3. K = −M[T,T] a Z-matrix, x > 0, K x > 0; ν = min (K x)_t
    let rows_t: Vec<Scaled> = par_chunks(&c.interior, |is| {
        is.iter()
            .map(|&i| Scaled::new(&m[i], &place))
            .collect::<Vec<_>>()
    })
    .into_iter()
    .flatten()
    .collect();
    let rows_s: Vec<Scaled> = c
        .separator
        .iter()
        .map(|&i| Scaled::new(&m[i], &place))
        .collect();
    let mut z_bad = Vec::new();
    for (p, row) in rows_t.iter().enumerate() {
        for (q, v) in &row.interior {
            if *q != p && v.is_negative() {
                z_bad.push((
                    c.interior[p],
                    c.interior[*q],
                    BigRational::new(v.clone(), row.den.clone()),
                ));
            }
        }
    }
    if let Some((i, j, v)) = z_bad.first() {
        failures.push(format!(
            "K = −M[T,T] is not a Z-matrix: M[{i}][{j}] = {} < 0 between interior rows{}",
            show(v),
            more(z_bad.len())
        ));
    }
    let x_bad: Vec<usize> = (0..nt).filter(|&p| !c.x[p].is_positive()).collect();
    if let Some(&p) = x_bad.first() {
        failures.push(format!(
            "x[{p}] = {} is not positive (interior row {}){}",
            show(&c.x[p]),
            c.interior[p],
            more(x_bad.len())
        ));
    }
    let xden = common_den(c.x.iter().map(BigRational::denom));
    let xnum: Vec<BigInt> = c.x.iter().map(|v| over(v, &xden)).collect();
    // (K x)_t · den_t · xden, and the least (K x)_t as (numerator, den_t)
    let mut kx_bad: Vec<(usize, BigRational)> = Vec::new();
    let mut nu: Option<(BigInt, BigInt)> = None;
    for (p, row) in rows_t.iter().enumerate() {
        let kx: BigInt = -row
            .interior
            .iter()
            .fold(BigInt::zero(), |a, (q, v)| a + v * &xnum[*q]);
        if !kx.is_positive() {
            kx_bad.push((p, BigRational::new(kx, &row.den * &xden)));
            continue;
        }
        let smaller = match &nu {
            None => true,
            Some((a, b)) => cmp_frac(&kx, &row.den, a, b) == Ordering::Less,
        };
        if smaller {
            nu = Some((kx, row.den.clone()));
        }
    }
    if let Some((p, v)) = kx_bad.first() {
        failures.push(format!(
            "(K x)[{p}] = −Σ_j M[{i}][j] x_j = {} is not positive (interior row {i}){}",
            brief(v),
            more(kx_bad.len()),
            i = c.interior[*p]
        ));
    }
    let nu = nu.map(|(a, b)| BigRational::new(a, b * &xden));

    // --- 4. the solve error: E = K Y − M[T,S], h_b = max_t |E_tb|, g_a = Σ_t |M_{S_a,t}| x_t
    let lden: Vec<BigInt> = (0..ns)
        .map(|b| common_den(c.y.iter().map(|r| r[b].denom())))
        .collect();
    let ynum: Vec<Vec<BigInt>> =
        c.y.iter()
            .map(|r| r.iter().zip(&lden).map(|(v, l)| over(v, l)).collect())
            .collect();
    // h_b = max_t |E_tb| kept as (|numerator|, den_t), E_tb = −numerator / (den_t · L_b):
    // the largest over each chunk of rows, then over the chunks
    let larger = |best: &mut (BigInt, BigInt), e: BigInt, den: &BigInt| {
        if cmp_frac(&e, den, &best.0, &best.1) == Ordering::Greater {
            *best = (e, den.clone());
        }
    };
    let mut hmax: Vec<(BigInt, BigInt)> = vec![(BigInt::zero(), BigInt::one()); ns];
    for part in par_chunks(&rows_t, |rows| {
        let mut best = vec![(BigInt::zero(), BigInt::one()); ns];
        for row in rows {
            for (e, b) in row.times_y(&ynum, &lden).into_iter().zip(best.iter_mut()) {
                larger(b, e.abs(), &row.den);
            }
        }
        best
    }) {
        for (b, (e, den)) in hmax.iter_mut().zip(part) {
            larger(b, e, &den);
        }
    }
    // Σ_b h_b² and Σ_a g_a², h_b = hnum / (hden · L_b), g_a = Σ |N_at| xnum_t / (den_a · X)
    let mut hh = Frac::zero();
    for ((a, b), l) in hmax.iter().zip(&lden) {
        let den = b * l;
        hh.add(&(a * a), &(&den * &den));
    }
    let mut gg = Frac::zero();
    for row in &rows_s {
        let s = row
            .interior
            .iter()
            .fold(BigInt::zero(), |a, (q, v)| a + v.abs() * &xnum[*q]);
        let den = &row.den * &xden;
        gg.add(&(&s * &s), &(&den * &den));
    }
    if c.tau_solve.is_negative() {
        failures.push(format!("tau_solve = {} is negative", show(&c.tau_solve)));
    } else if let Some(nu) = &nu {
        if kx_bad.is_empty() {
            let tn = Frac::of(&(&c.tau_solve * nu));
            let lhs = tn.mul(&tn);
            let rhs = gg.mul(&hh);
            if lhs.cmp(&rhs) == Ordering::Less {
                let nu2 = Frac::of(&(nu * nu));
                let need = Frac {
                    num: &rhs.num * &nu2.den,
                    den: &rhs.den * &nu2.num,
                };
                failures.push(format!(
                    "solve bound fails: tau_solve² · ν² < (Σ_a g_a²)(Σ_b h_b²), i.e. \
                     tau_solve = {} but the solve error bound √(Σ g² Σ h²)/ν is √({}) \
                     (ν = min (K x)_t = {}, Σ g² = {}, Σ h² = {})",
                    brief(&c.tau_solve),
                    need.brief(),
                    brief(nu),
                    gg.brief(),
                    hh.brief()
                ));
            }
        }
    }

    // --- 5. C_a = M[S,S] + M[S,T] Y exactly; ‖C_a − C_r‖_F ≤ tau_round; C_r symmetric
    let mut schur_symmetric = true;
    'sym: for a in 0..ns {
        for b in a + 1..ns {
            if c.schur[a][b] != c.schur[b][a] {
                failures.push(format!(
                    "\"schur\" is not symmetric: schur[{a}][{b}] = {} but schur[{b}][{a}] = {}",
                    show(&c.schur[a][b]),
                    show(&c.schur[b][a])
                ));
                schur_symmetric = false;
                break 'sym;
            }
        }
    }
    // row a of C_a − C_r over den_a · P, P = lcm_b of L_b and the denominators of C_r
    let p_den = common_den(
        c.schur
            .iter()
            .flatten()
            .map(BigRational::denom)
            .chain(&lden),
    );
    let mut round = Frac::zero();
    for (row, cr) in rows_s.iter().zip(&c.schur) {
        let mut w2 = BigInt::zero();
        for ((v, l), r) in row.times_y(&ynum, &lden).into_iter().zip(&lden).zip(cr) {
            let w = v * (&p_den / l) - over(r, &p_den) * &row.den;
            w2 += &w * &w;
        }
        let den = &row.den * &p_den;
        round.add(&w2, &(&den * &den));
    }
    if c.tau_round.is_negative() {
        failures.push(format!("tau_round = {} is negative", show(&c.tau_round)));
    } else if Frac::of(&(&c.tau_round * &c.tau_round)).cmp(&round) == Ordering::Less {
        failures.push(format!(
            "rounding bound fails: tau_round² < ‖C_a − C_r‖_F² = {} (tau_round = {})",
            round.brief(),
            brief(&c.tau_round)
        ));
    }

    // --- 6. shift ≥ tau_solve + tau_round
    if c.shift < &c.tau_solve + &c.tau_round {
        failures.push(format!(
            "shift = {} is less than tau_solve + tau_round = {}",
            brief(&c.shift),
            brief(&(&c.tau_solve + &c.tau_round))
        ));
    }

    // --- 7. p = #positive eigenvalues of C_r − shift·I, q = #negative of C_r + shift·I
    let mut proven = None;
    if schur_symmetric {
        let shifted = |s: &BigRational| -> Vec<Vec<BigRational>> {
            let mut a = c.schur.clone();
            for (k, r) in a.iter_mut().enumerate() {
                r[k] += s;
            }
            a
        };
        let (below, above) = (shifted(&-&c.shift), shifted(&c.shift));
        let (p, q) = std::thread::scope(|scope| {
            let p = scope.spawn(|| inertia(&below).positive);
            let q = inertia(&above).negative;
            (p.join().expect("a checker thread panicked"), q)
        });
        if p + q != ns {
            failures.push(format!(
                "p + q = {p} + {q} ≠ |S| = {ns}: C_r − shift·I has {p} positive and \
                 C_r + shift·I {q} negative eigenvalues, so {} eigenvalue(s) of C_r lie \
                 within shift = {} of 0 and the inertia of C is not determined",
                ns.abs_diff(p + q),
                brief(&c.shift)
            ));
        } else {
            proven = Some(Inertia {
                positive: p,
                zero: d,
                negative: nt + q,
            });
        }
    }

    // --- 8. the claim, and the CdV theorem
    if let Some(pr) = proven {
        if pr != c.inertia {
            failures.push(format!(
                "claimed inertia {} but the certificate proves {pr}",
                c.inertia
            ));
        }
    }
    failures.extend(cdv::theorem_failure(n, d, c.inertia));
    let summary = match proven {
        Some(pr) => format!(
            "CdV Schur certificate, n = {n}, d = {d}: M symmetric ({nnz} nonzeros), M V = 0 \
             with V[kernel_rows] invertible, −M[T,T] an M-matrix on |T| = {nt} interior rows \
             (K x > 0), Schur complement on |S| = {ns} separator rows within shift = {} of \
             C_r (tau_solve + tau_round), C_r ∓ shift·I give p = {}, q = {}: inertia {pr} \
             as claimed, CdV inertia (1, d, n − d − 1) holds",
            brief(&c.shift),
            pr.positive,
            pr.negative - nt
        ),
        None => String::new(),
    };
    (summary, failures)
}

/// The exact inertia of a symmetric rational matrix (only the upper triangle is read).
///
/// The matrix is scaled by the common denominator of its entries (a positive factor:
/// the inertia does not change). First a fast exact test: an exact congruence
/// `W A Wᵀ` by a unit triangular `W` (found by an approximate fixed-point elimination)
/// that is strictly diagonally dominant has the inertia of its diagonal. When that is
/// not the case (singular or ill-conditioned input), fraction-free symmetric elimination
/// with 1×1 and 2×2 pivots decides, for any input. No rounding error enters a decision.
pub fn inertia(a: &[Vec<BigRational>]) -> Inertia {
    let full = integer_matrix(a);
    congruence_inertia(&full).unwrap_or_else(|| bareiss_inertia(upper_triangle(full)))
}

/// A symmetric rational matrix (upper triangle read) times the common denominator of its
/// entries, all entries filled in.
fn integer_matrix(a: &[Vec<BigRational>]) -> Vec<Vec<BigInt>> {
    let n = a.len();
    let den = common_den(
        a.iter()
            .enumerate()
            .flat_map(|(i, r)| r[i..].iter().map(BigRational::denom)),
    );
    let mut full = vec![vec![BigInt::zero(); n]; n];
    for (i, r) in a.iter().enumerate() {
        for (j, v) in r.iter().enumerate().skip(i) {
            let v = over(v, &den);
            full[j][i] = v.clone();
            full[i][j] = v;
        }
    }
    full
}

/// The upper triangle of a square matrix: row `i` keeps the entries `(i, j)`, `j ≥ i`.
fn upper_triangle(full: Vec<Vec<BigInt>>) -> Vec<Vec<BigInt>> {
    full.into_iter()
        .enumerate()
        .map(|(i, mut r)| r.split_off(i))
        .collect()
}

/// The inertia of a symmetric integer matrix `A` (all entries given) by an exact
/// congruence found approximately, or `None`.
///
/// An approximate `L D Lᵀ` elimination with diagonal pivoting (largest remaining
/// diagonal) is run on a fixed-point copy of `A` (integers `i128` scaled by `2^62`,
/// entries at most 1 in size; any overflow gives up). Its row operations build `W ≈ L⁻¹`.
/// By construction `W` is exactly unit lower triangular in pivot order (row `i` has 1 on
/// its diagonal and entries only in columns pivoted before `i`), so it is invertible
/// however inaccurate the rounding was. Then `B = W A Wᵀ` is computed exactly (with
/// `W` as integers, a positive multiple `2^124 W A Wᵀ`): by Sylvester's law,
/// `inertia(B) = inertia(A)`. If `B` is strictly diagonally dominant (`|B_ii| > Σ_{j≠i}
/// |B_ij|` for every `i`), then each `D + t (B − D)`, `D = diag(B)`, `0 ≤ t ≤ 1`, is
/// strictly diagonally dominant and so nonsingular (Levy–Desplanques); the eigenvalues
/// move continuously with `t` and never cross 0, so `inertia(B) = inertia(D)`, the signs
/// of the diagonal. When `A` is singular or too ill-conditioned for the precision, `B`
/// is not dominant and `None` is returned.
fn congruence_inertia(a: &[Vec<BigInt>]) -> Option<Inertia> {
    const G: u64 = 62;
    let n = a.len();
    let bits = a.iter().flatten().map(BigInt::bits).max().unwrap_or(0);
    if bits == 0 {
        return None; // empty or zero: the elimination says it directly
    }
    // the fixed-point copy: round(A / 2^bits) · 2^G, at most 2^G in size
    let approx = |v: &BigInt| -> Option<i128> {
        let w = if bits > G {
            v >> (bits - G)
        } else {
            v << (G - bits)
        };
        i128::try_from(w).ok()
    };
    let mut s: Vec<Vec<i128>> = a
        .iter()
        .map(|r| r.iter().map(approx).collect::<Option<Vec<_>>>())
        .collect::<Option<_>>()?;
    let one: i128 = 1 << G;
    let fix = |x: i128, y: i128| -> Option<i128> { Some(x.checked_mul(y)? >> G) };
    // w[i][c]: W_ic scaled by 2^G, read only for columns c pivoted before row i
    let mut w = vec![vec![0i128; n]; n];
    let mut order = vec![usize::MAX; n]; // pivot step of each row
    let mut active: Vec<usize> = (0..n).collect();
    for step in 0..n {
        let (k, p) = active
            .iter()
            .enumerate()
            .max_by_key(|(_, &i)| s[i][i].unsigned_abs())
            .map(|(k, &i)| (k, i))?;
        let piv = s[p][p];
        if piv == 0 {
            return None;
        }
        active.swap_remove(k);
        order[p] = step;
        let wp: Vec<(usize, i128)> = (0..n)
            .filter(|&c| order[c] < step)
            .map(|c| (c, w[p][c]))
            .collect();
        let mut l = Vec::with_capacity(active.len());
        for &i in &active {
            l.push(s[i][p].checked_mul(one)? / piv);
        }
        for (x, &i) in active.iter().enumerate() {
            for &j in &active[x..] {
                let v = s[i][j].checked_sub(fix(l[x], s[p][j])?)?;
                s[i][j] = v;
                s[j][i] = v;
            }
            // row i of W minus l_i times row p (whose diagonal is 1)
            w[i][p] = l[x].checked_neg()?;
            for &(c, v) in &wp {
                w[i][c] = w[i][c].checked_sub(fix(l[x], v)?)?;
            }
        }
    }
    // row i of W as (column, value), the diagonal 2^G included
    let w_rows: Vec<Vec<(usize, i128)>> = (0..n)
        .map(|i| {
            (0..n)
                .filter(|&c| c == i || order[c] < order[i])
                .map(|c| (c, if c == i { one } else { w[i][c] }))
                .filter(|e| e.1 != 0)
                .collect()
        })
        .collect();
    let rows: Vec<usize> = (0..n).collect();
    // P = W A, row by row
    let pa: Vec<Vec<BigInt>> = par_chunks(&rows, |is| {
        is.iter()
            .map(|&i| {
                let mut r = vec![BigInt::zero(); n];
                for &(c, v) in &w_rows[i] {
                    for (x, y) in r.iter_mut().zip(&a[c]) {
                        if !y.is_zero() {
                            *x += y * v;
                        }
                    }
                }
                r
            })
            .collect::<Vec<_>>()
    })
    .into_iter()
    .flatten()
    .collect();
    // B = P Wᵀ on and above the diagonal, then row i's diagonal and off-diagonal sum
    let upper: Vec<Vec<BigInt>> = par_chunks(&rows, |is| {
        is.iter()
            .map(|&i| {
                (i..n)
                    .map(|j| {
                        w_rows[j]
                            .iter()
                            .fold(BigInt::zero(), |acc, &(c, v)| acc + &pa[i][c] * v)
                    })
                    .collect::<Vec<_>>()
            })
            .collect::<Vec<_>>()
    })
    .into_iter()
    .flatten()
    .collect();
    let mut out = Inertia::default();
    for i in 0..n {
        let off = (0..n)
            .filter(|&j| j != i)
            .map(|j| {
                if j > i {
                    upper[i][j - i].magnitude()
                } else {
                    upper[j][i - j].magnitude()
                }
            })
            .fold(num_bigint::BigUint::zero(), |acc, v| acc + v);
        let d = &upper[i][0];
        if d.magnitude() <= &off {
            return None;
        }
        if d.is_positive() {
            out.positive += 1;
        } else {
            out.negative += 1;
        }
    }
    Some(out)
}

/// The exact inertia of a symmetric integer matrix by fraction-free elimination, for
/// any input; `w[i][j - i]` is entry `(i, j)` for `j ≥ i`.
///
/// After `k` pivot rows, the working entry `(l, m)` is the determinant of the leading
/// `k` pivot rows and columns bordered by row `l` and column `m` (Bareiss / Sylvester's
/// identity), and `Δ` is the leading principal minor of the pivot rows. A nonzero
/// diagonal `a_pp` is a 1×1 pivot: the corresponding entry of `D` in `L D Lᵀ` is
/// `a_pp / Δ`, whose sign is counted, and `a_lm ← (a_pp a_lm − a_lp a_pm) / Δ`,
/// `Δ ← a_pp`. When the remaining diagonal is all zero but some `a_ij ≠ 0`, rows `i, j`
/// form a 2×2 pivot `[[0, b], [b, 0]] / Δ` (`b = a_ij`; determinant < 0: one positive,
/// one negative eigenvalue), and by Sylvester's identity on the 3×3 bordered
/// determinant `a_lm ← b (a_li a_jm + a_lj a_im − b a_lm) / Δ²`, `Δ ← −b² / Δ`. When
/// everything left is zero, every remaining row counts as a zero eigenvalue. By
/// Sylvester's law of inertia the counts are the inertia. All divisions are exact. The
/// entries grow to `k` times their original length, so this costs about `|S|⁵`
/// word operations: a fallback for [`congruence_inertia`].
fn bareiss_inertia(mut w: Vec<Vec<BigInt>>) -> Inertia {
    fn at(w: &[Vec<BigInt>], i: usize, j: usize) -> &BigInt {
        let (i, j) = if i <= j { (i, j) } else { (j, i) };
        &w[i][j - i]
    }
    fn set(w: &mut [Vec<BigInt>], i: usize, j: usize, v: BigInt) {
        let (i, j) = if i <= j { (i, j) } else { (j, i) };
        w[i][j - i] = v;
    }
    let n = w.len();
    let mut out = Inertia::default();
    let mut active: Vec<usize> = (0..n).collect();
    let mut delta = BigInt::one();
    while !active.is_empty() {
        let diagonal = active
            .iter()
            .enumerate()
            .filter(|(_, &i)| !w[i][0].is_zero())
            .min_by_key(|(_, &i)| w[i][0].bits())
            .map(|(k, &i)| (k, i));
        if let Some((k, p)) = diagonal {
            active.swap_remove(k);
            let piv = w[p][0].clone();
            if piv.is_positive() == delta.is_positive() {
                out.positive += 1;
            } else {
                out.negative += 1;
            }
            for (x, &l) in active.iter().enumerate() {
                for &m in &active[x..] {
                    let v = (&piv * at(&w, l, m) - at(&w, l, p) * at(&w, p, m)) / &delta;
                    set(&mut w, l, m, v);
                }
            }
            delta = piv;
            continue;
        }
        let pair = active.iter().enumerate().find_map(|(x, &i)| {
            active[x + 1..]
                .iter()
                .find(|&&j| !at(&w, i, j).is_zero())
                .map(|&j| (i, j))
        });
        let Some((i, j)) = pair else {
            out.zero += active.len();
            break;
        };
        active.retain(|&r| r != i && r != j);
        let b = at(&w, i, j).clone();
        out.positive += 1;
        out.negative += 1;
        let delta2 = &delta * &delta;
        for (x, &l) in active.iter().enumerate() {
            for &m in &active[x..] {
                let t =
                    at(&w, l, i) * at(&w, j, m) + at(&w, l, j) * at(&w, i, m) - &b * at(&w, l, m);
                set(&mut w, l, m, &b * t / &delta2);
            }
        }
        delta = -(&b * &b) / &delta;
    }
    out
}

#[cfg(test)]
mod tests {
    //! Hand-made Schur certificates. Every expected inertia is stated with its
    //! provenance (closed-form eigenvalues, or an independent oracle written here: the
    //! characteristic polynomial by Faddeev–LeVerrier and Descartes' rule of signs, which
    //! is exact for a polynomial with only real roots). Where a certificate needs `Y` or
    //! `C`, the test computes them by a plain dense rational solve, not by the code under
    //! test; bounds are recomputed naively with `BigRational`.
    use super::*;
    use crate::check_value;
    use serde_json::json;

    fn q(p: i64, r: i64) -> BigRational {
        BigRational::new(p.into(), r.into())
    }

    fn s(x: &BigRational) -> Value {
        Value::String(show(x))
    }

    fn rows(a: &[Vec<BigRational>]) -> Value {
        json!(a
            .iter()
            .map(|r| r.iter().map(s).collect::<Vec<_>>())
            .collect::<Vec<_>>())
    }

    fn int_matrix(a: &[&[i64]]) -> Vec<Vec<BigRational>> {
        a.iter()
            .map(|r| r.iter().map(|&v| q(v, 1)).collect())
            .collect()
    }

    /// Everything a certificate holds, in the test's own terms.
    #[derive(Clone)]
    struct Parts {
        vertices: Vec<Vec<BigRational>>,
        m: Vec<Vec<BigRational>>,
        kernel: Vec<usize>,
        separator: Vec<usize>,
        interior: Vec<usize>,
        x: Vec<BigRational>,
        y: Vec<Vec<BigRational>>,
        schur: Vec<Vec<BigRational>>,
        tau_solve: BigRational,
        tau_round: BigRational,
        shift: BigRational,
        claim: (usize, usize, usize),
    }

    impl Parts {
        fn doc(&self) -> Value {
            let mut matrix = Vec::new();
            for (i, r) in self.m.iter().enumerate() {
                for (j, v) in r.iter().enumerate() {
                    if !v.is_zero() {
                        matrix.push(json!([i, j, s(v)]));
                    }
                }
            }
            json!({
                "format": crate::CDV_SCHUR_FORMAT,
                "dimension": self.kernel.len(),
                "n": self.m.len(),
                "vertices": rows(&self.vertices),
                "matrix": matrix,
                "kernel_rows": self.kernel,
                "separator": self.separator,
                "interior": self.interior,
                "x": self.x.iter().map(s).collect::<Vec<_>>(),
                "y": rows(&self.y),
                "schur": rows(&self.schur),
                "tau_solve": s(&self.tau_solve),
                "tau_round": s(&self.tau_round),
                "shift": s(&self.shift),
                "inertia": {"positive": self.claim.0, "zero": self.claim.1, "negative": self.claim.2},
            })
        }
    }

    /// `K⁻¹ B` for `K = −M[T,T]`, `B = M[T,S]`, by Gauss–Jordan over Q.
    fn solve(m: &[Vec<BigRational>], t: &[usize], sep: &[usize]) -> Vec<Vec<BigRational>> {
        let nt = t.len();
        let mut a: Vec<Vec<BigRational>> = t
            .iter()
            .map(|&i| {
                t.iter()
                    .map(|&j| -m[i][j].clone())
                    .chain(sep.iter().map(|&j| m[i][j].clone()))
                    .collect()
            })
            .collect();
        for k in 0..nt {
            let p = (k..nt)
                .find(|&p| !a[p][k].is_zero())
                .expect("K is singular");
            a.swap(k, p);
            let piv = a[k][k].clone();
            for v in a[k].iter_mut() {
                *v /= &piv;
            }
            for i in 0..nt {
                if i != k && !a[i][k].is_zero() {
                    let f = a[i][k].clone();
                    let rk = a[k].clone();
                    for (v, w) in a[i].iter_mut().zip(&rk) {
                        *v -= &f * w;
                    }
                }
            }
        }
        a.into_iter().map(|r| r[nt..].to_vec()).collect()
    }

    /// `C_a = M[S,S] + M[S,T] Y`, naively.
    fn schur_of(m: &[Vec<BigRational>], p: &Parts) -> Vec<Vec<BigRational>> {
        p.separator
            .iter()
            .map(|&sa| {
                (0..p.separator.len())
                    .map(|b| {
                        let mut v = m[sa][p.separator[b]].clone();
                        for (k, &t) in p.interior.iter().enumerate() {
                            v += &m[sa][t] * &p.y[k][b];
                        }
                        v
                    })
                    .collect()
            })
            .collect()
    }

    /// A certificate with the exact solve `Y = K⁻¹ M[T,S]`, `C_r = C` exactly and all
    /// bounds 0; the separator is every row in neither `kernel` nor `interior`.
    fn exact(
        m: Vec<Vec<BigRational>>,
        vertices: Vec<Vec<BigRational>>,
        kernel: &[usize],
        interior: &[usize],
        x: Vec<BigRational>,
        claim: (usize, usize, usize),
    ) -> Parts {
        let separator: Vec<usize> = (0..m.len())
            .filter(|i| !kernel.contains(i) && !interior.contains(i))
            .collect();
        let y = solve(&m, interior, &separator);
        let mut p = Parts {
            vertices,
            m,
            kernel: kernel.to_vec(),
            separator,
            interior: interior.to_vec(),
            x,
            y,
            schur: Vec::new(),
            tau_solve: q(0, 1),
            tau_round: q(0, 1),
            shift: q(0, 1),
            claim,
        };
        p.schur = schur_of(&p.m, &p);
        p
    }

    fn run(doc: &Value) -> Outcome {
        check_value(doc).expect("readable")
    }

    fn assert_ok(doc: &Value) -> Outcome {
        let o = run(doc);
        assert!(o.ok(), "{:?}", o.failures);
        assert_eq!(o.kind, Kind::CdvSchurCertificate);
        o
    }

    /// Some failure mentions `what`; with `only`, it is the only failure.
    fn fails(doc: &Value, what: &str, only: bool) {
        let o = run(doc);
        assert!(!o.ok(), "tampered certificate accepted");
        assert!(
            o.failures.iter().any(|f| f.contains(what)),
            "no failure mentions {what:?}: {:?}",
            o.failures
        );
        if only {
            assert_eq!(o.failures.len(), 1, "{:?}", o.failures);
        }
    }

    /// The octahedron ±e_k in the order e1, −e1, e2, −e2, e3, −e3 and its CdV matrix, the
    /// adjacency (all pairs but antipodes): eigenvalues 4, 0 (×3), −2 (×2), inertia
    /// (1, 3, 2) (as in `cdv`'s tests). Kernel rows e1, e2, e3 (V[S0] = I), interior
    /// empty, separator −e1, −e2, −e3: C = M[S,S] = J − I, eigenvalues 2, −1, −1.
    fn octahedron() -> Parts {
        let v: Vec<Vec<BigRational>> = (0..6)
            .map(|k: usize| {
                (0..3)
                    .map(|t| match (t == k / 2, k % 2) {
                        (true, 0) => q(1, 1),
                        (true, _) => q(-1, 1),
                        _ => q(0, 1),
                    })
                    .collect()
            })
            .collect();
        let m = (0..6)
            .map(|i: usize| {
                (0..6)
                    .map(|j: usize| q(i64::from(i / 2 != j / 2), 1))
                    .collect()
            })
            .collect();
        exact(m, v, &[0, 2, 4], &[], Vec::new(), (1, 3, 2))
    }

    /// The cube [−1,1]³ in binary order (coordinate t of vertex k is +1 iff bit t is set)
    /// and its CdV matrix (A − I)/4 (as in `cdv`'s tests: eigenvalues 1/2, 0 (×3),
    /// −1/2 (×3), −1, inertia (1, 3, 4)). Kernel rows 1, 2, 4: det V[S0] = −4. Interior
    /// {0, 7} (not adjacent: K = I/4, x = 1, K x = 1/4). Separator {3, 5, 6}: Y = 4 M[T,S]
    /// = [[0, 0, 0], [1, 1, 1]] and C = −I/4 + J/4, eigenvalues 1/2, −1/4, −1/4.
    fn cube() -> Parts {
        // the vertex matrix and (A − I)/4 of the L D Lᵀ tests
        let (v, m) = crate::cdv::tests::cube();
        exact(m, v, &[1, 2, 4], &[0, 7], vec![q(1, 1), q(1, 1)], (1, 3, 4))
    }

    /// The brief's tridiagonal example with `M_11 = m11`, `d = 0`, `T = {0, 2}`,
    /// `S = {1}`, `x = (1, 1)`: `K = 2I`, `Y = (1/2, 1/2)`, `C = m11 + 1`.
    fn tridiagonal(m11: i64, claim: (usize, usize, usize)) -> Parts {
        let m = int_matrix(&[&[-2, 1, 0], &[1, m11, 1], &[0, 1, -2]]);
        exact(
            m,
            vec![Vec::new(); 3],
            &[],
            &[0, 2],
            vec![q(1, 1), q(1, 1)],
            claim,
        )
    }

    #[test]
    fn octahedron_with_empty_interior_holds() {
        let p = octahedron();
        assert_eq!(p.separator, vec![1, 3, 5]);
        assert_eq!(p.schur, int_matrix(&[&[0, 1, 1], &[1, 0, 1], &[1, 1, 0]]));
        let o = assert_ok(&p.doc());
        assert!(
            o.summary.contains("(+1, 0×3, −2) as claimed"),
            "{}",
            o.summary
        );
        assert!(o.summary.contains("CdV inertia (1, d, n − d − 1) holds"));
    }

    #[test]
    fn cube_with_an_interior_holds() {
        let p = cube();
        assert_eq!(p.y, int_matrix(&[&[0, 0, 0], &[1, 1, 1]]));
        assert_eq!(p.schur[0], vec![q(0, 1), q(1, 4), q(1, 4)]);
        assert_ok(&p.doc());
    }

    #[test]
    fn tridiagonal_example_proves_all_negative() {
        // M = [[-2,1,0],[1,-2,1],[0,1,-2]]: eigenvalues −2 and −2 ± √2, inertia (0, 0, 3).
        // The certificate proves exactly that; the only failure is the CdV theorem, which
        // for n = 3, d = 0 wants (1, 0, 2).
        let p = tridiagonal(-2, (0, 0, 3));
        assert_eq!(p.y, vec![vec![q(1, 2)], vec![q(1, 2)]]);
        assert_eq!(p.schur, vec![vec![q(-1, 1)]]);
        fails(&p.doc(), "CdV inertia theorem", true);
        // with M_11 = 2 the Schur complement is 3 > 0: inertia (1, 0, 2), a CdV pattern
        assert_ok(&tridiagonal(2, (1, 0, 2)).doc());
    }

    #[test]
    fn inexact_solve_needs_tau_solve() {
        // Y = (1/2, 1/4): E = K Y − M[T,S] = (0, −1/2), h = 1/2, g = |1|·1 + |1|·1 = 2,
        // ν = min K x = 2, so tau_solve² · 4 ≥ 4 · 1/4: tau_solve ≥ 1/2. C_a = M_11 + 3/4.
        for (m11, claim) in [(-2, (0, 0, 3)), (2, (1, 0, 2))] {
            let mut p = tridiagonal(m11, claim);
            p.y = vec![vec![q(1, 2)], vec![q(1, 4)]];
            p.schur = vec![vec![q(4 * m11 + 3, 4)]];
            p.shift = q(1, 2);
            let theorem = m11 == -2;
            let expect = usize::from(theorem);
            let o = run(&p.doc());
            assert_eq!(o.failures.len(), expect + 1, "{:?}", o.failures);
            assert!(o.failures.iter().any(|f| f.contains("solve bound fails")));
            p.tau_solve = q(1, 2);
            let o = run(&p.doc());
            assert_eq!(o.failures.len(), expect, "{:?}", o.failures);
            p.tau_solve = q(1, 3);
            let o = run(&p.doc());
            assert_eq!(o.failures.len(), expect + 1, "{:?}", o.failures);
            assert!(o.failures.iter().any(|f| f.contains("solve bound fails")));
            // the true C = M_11 + 1 as C_r instead: |C_a − C_r| = 1/4 needs tau_round
            p.tau_solve = q(1, 2);
            p.schur = vec![vec![q(m11 + 1, 1)]];
            p.shift = q(3, 4);
            let o = run(&p.doc());
            assert!(o
                .failures
                .iter()
                .any(|f| f.contains("rounding bound fails")));
            p.tau_round = q(1, 4);
            assert_eq!(run(&p.doc()).failures.len(), expect);
            p.tau_round = q(1, 5);
            p.shift = q(7, 10);
            assert!(run(&p.doc())
                .failures
                .iter()
                .any(|f| f.contains("rounding bound fails")));
        }
    }

    #[test]
    fn row_denominators_and_non_dyadic_solves() {
        // M/3: Y unchanged, E, g, ν scale by 1/3: h = 1/6, g = 2/3, ν = 2/3, so
        // tau_solve ≥ (2/3)(1/6)/(2/3) = 1/6; C_a = (2 + 3/4)/3 = 11/12.
        let mut p = tridiagonal(2, (1, 0, 2));
        for v in p.m.iter_mut().flatten() {
            *v /= q(3, 1);
        }
        p.y = vec![vec![q(1, 2)], vec![q(1, 4)]];
        p.schur = vec![vec![q(11, 12)]];
        p.shift = q(1, 6);
        p.tau_solve = q(1, 6);
        assert_ok(&p.doc());
        p.tau_solve = q(1, 7);
        fails(&p.doc(), "solve bound fails", true);
        // Y = (1/3, 1/3) on the unscaled matrix: E = (−1/3, −1/3), h = 1/3, g = 2, ν = 2:
        // tau_solve ≥ 1/3; C_a = 2 + 2/3.
        let mut p = tridiagonal(2, (1, 0, 2));
        p.y = vec![vec![q(1, 3)], vec![q(1, 3)]];
        p.schur = vec![vec![q(8, 3)]];
        p.tau_solve = q(1, 3);
        p.shift = q(1, 3);
        assert_ok(&p.doc());
        p.tau_solve = q(1, 4);
        p.shift = q(1, 4);
        fails(&p.doc(), "solve bound fails", true);
    }

    #[test]
    fn empty_separator() {
        // T = everything: K = [[2,-1,0],[-1,2,-1],[0,-1,2]]; x = (1,1,1) gives K x =
        // (1, 0, 1), not positive; x = (3, 4, 3) gives (2, 2, 2). Proves (0, 0, 3).
        let m = int_matrix(&[&[-2, 1, 0], &[1, -2, 1], &[0, 1, -2]]);
        let ones = vec![q(1, 1); 3];
        let mut p = exact(m, vec![Vec::new(); 3], &[], &[0, 1, 2], ones, (0, 0, 3));
        assert!(p.separator.is_empty() && p.schur.is_empty());
        fails(&p.doc(), "(K x)[1]", false);
        p.x = vec![q(3, 1), q(4, 1), q(3, 1)];
        fails(&p.doc(), "CdV inertia theorem", true);
        // the octahedron with T = all non-kernel rows: −M[T,T] = I − J is no M-matrix
        let mut o = octahedron();
        o.interior = vec![1, 3, 5];
        o.separator = Vec::new();
        o.x = vec![q(1, 1); 3];
        o.y = vec![Vec::new(); 3];
        o.schur = Vec::new();
        fails(&o.doc(), "is not positive", false);
    }

    /// A random symmetric matrix with `−M[T,T]` a Z-matrix, `K x > 0`, a rounded solve,
    /// a rounded Schur complement and bounds recomputed naively; `sqrt_up` gives the
    /// least dyadic `k/2^40` above a square root, so one step less must fail.
    #[test]
    #[allow(clippy::needless_range_loop)] // matrix indices read best as indices
    fn random_certificates_agree_with_naive_bounds() {
        let mut rng = Lcg(12345);
        let scale = BigInt::one() << 40u32;
        for _ in 0..12 {
            let (nt, ns) = (2 + rng.below(5) as usize, 1 + rng.below(4) as usize);
            let n = nt + ns;
            // interleave: interior rows 0, 2, 4, … as far as there are separator rows
            let interior: Vec<usize> = (0..nt).map(|k| k + k.min(ns)).collect();
            let mut m = vec![vec![q(0, 1); n]; n];
            let den = [1, 2, 3, 5, 7];
            let is_t = |i: usize| interior.contains(&i);
            for i in 0..n {
                for j in i..n {
                    let v = if is_t(i) && is_t(j) && i != j {
                        q(rng.below(4) as i64, den[rng.below(5) as usize])
                    } else {
                        q(rng.below(9) as i64 - 4, den[rng.below(5) as usize])
                    };
                    m[i][j] = v.clone();
                    m[j][i] = v;
                }
            }
            let x: Vec<BigRational> = (0..nt).map(|_| q(1 + rng.below(8) as i64, 4)).collect();
            for (k, &t) in interior.iter().enumerate() {
                // M_tt = −(Σ_{j≠t} M_tj x_j + r)/x_t makes (K x)_t = r > 0
                let off = interior
                    .iter()
                    .enumerate()
                    .filter(|&(_, &j)| j != t)
                    .fold(q(0, 1), |a, (l, &j)| a + &m[t][j] * &x[l]);
                m[t][t] = -(off + q(1 + rng.below(3) as i64, 3)) / &x[k];
            }
            let claim = oracle_inertia(&m);
            let mut p = exact(m.clone(), vec![Vec::new(); n], &[], &interior, x, claim);
            let round = |v: &BigRational, bits: u32| {
                let f = BigRational::from_integer(BigInt::one() << bits);
                (v * &f).floor() / f
            };
            for v in p.y.iter_mut().flatten() {
                *v = round(v, 30);
            }
            let ca = schur_of(&m, &p);
            p.schur = ca
                .iter()
                .enumerate()
                .map(|(a, r)| {
                    (0..r.len())
                        .map(|b| round(&ca[a.min(b)][a.max(b)], 28))
                        .collect::<Vec<_>>()
                })
                .collect::<Vec<_>>();
            // naive bounds
            let sep = p.separator.clone();
            let kx: Vec<BigRational> = interior
                .iter()
                .map(|&t| {
                    -interior
                        .iter()
                        .enumerate()
                        .fold(q(0, 1), |a, (l, &j)| a + &m[t][j] * &p.x[l])
                })
                .collect();
            let nu = kx.iter().min().unwrap().clone();
            let mut hh = q(0, 1);
            for b in 0..ns {
                let h = interior
                    .iter()
                    .map(|&t| {
                        let e = -interior
                            .iter()
                            .enumerate()
                            .fold(q(0, 1), |a, (l, &j)| a + &m[t][j] * &p.y[l][b])
                            - &m[t][sep[b]];
                        e.abs()
                    })
                    .max()
                    .unwrap();
                hh += &h * &h;
            }
            let gg = sep.iter().fold(q(0, 1), |acc, &sa| {
                let g = interior
                    .iter()
                    .enumerate()
                    .fold(q(0, 1), |a, (l, &t)| a + m[sa][t].abs() * &p.x[l]);
                acc + &g * &g
            });
            let rr =
                (0..ns)
                    .flat_map(|a| (0..ns).map(move |b| (a, b)))
                    .fold(q(0, 1), |acc, (a, b)| {
                        let dlt = &ca[a][b] - &p.schur[a][b];
                        acc + &dlt * &dlt
                    });
            let (ts, ts_lo) = sqrt_up(&(&gg * &hh / (&nu * &nu)), &scale);
            let (tr, tr_lo) = sqrt_up(&rr, &scale);
            p.tau_solve = ts.clone();
            p.tau_round = tr.clone();
            p.shift = &ts + &tr;
            let o = run(&p.doc());
            let cdv_ok = claim == (1, 0, n - 1);
            let expect = usize::from(!cdv_ok);
            assert_eq!(
                o.failures.len(),
                expect,
                "claim {claim:?}: {:?}",
                o.failures
            );
            if !ts.is_zero() {
                let mut lo = p.clone();
                lo.tau_solve = ts_lo;
                let o = run(&lo.doc());
                assert!(
                    o.failures.iter().any(|f| f.contains("solve bound fails")),
                    "{:?}",
                    o.failures
                );
            }
            if !tr.is_zero() {
                let mut lo = p.clone();
                lo.tau_round = tr_lo;
                let o = run(&lo.doc());
                assert!(
                    o.failures
                        .iter()
                        .any(|f| f.contains("rounding bound fails")),
                    "{:?}",
                    o.failures
                );
            }
        }
    }

    /// The least `k / scale` with `(k / scale)² ≥ v`, and `(k − 1) / scale` (or 0).
    fn sqrt_up(v: &BigRational, scale: &BigInt) -> (BigRational, BigRational) {
        let fits = |k: &BigInt| {
            let r = BigRational::new(k.clone(), scale.clone());
            &r * &r >= *v
        };
        let mut hi = BigInt::one();
        while !fits(&hi) {
            hi <<= 1u32;
        }
        let mut lo = BigInt::zero(); // !fits(lo) unless v = 0
        if fits(&lo) {
            return (q(0, 1), q(0, 1));
        }
        while &hi - &lo > BigInt::one() {
            let mid: BigInt = (&hi + &lo) >> 1u32;
            if fits(&mid) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        (
            BigRational::new(hi, scale.clone()),
            BigRational::new(lo, scale.clone()),
        )
    }

    /// A tiny linear congruential generator (deterministic test data, no dependency).
    struct Lcg(u64);

    impl Lcg {
        fn below(&mut self, k: u64) -> u64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 33) % k
        }
    }

    /// Inertia by the characteristic polynomial (Faddeev–LeVerrier over Q) and
    /// Descartes' rule of signs, exact for real-rooted polynomials such as those of
    /// symmetric matrices: positive roots = sign changes of the coefficients, zero roots =
    /// the lowest nonzero power. Independent of the elimination under test.
    fn oracle_inertia(a: &[Vec<BigRational>]) -> (usize, usize, usize) {
        let n = a.len();
        let mut coeff = vec![q(0, 1); n + 1]; // coeff[i] of λ^i
        coeff[n] = q(1, 1);
        let mut mk = vec![vec![q(0, 1); n]; n];
        for k in 1..=n {
            // M_k = A M_{k−1} + c_{n−k+1} I; c_{n−k} = −tr(A M_k) / k
            let mut next = vec![vec![q(0, 1); n]; n];
            for i in 0..n {
                for j in 0..n {
                    let mut v = q(0, 1);
                    for (l, row) in mk.iter().enumerate() {
                        v += &a[i][l] * &row[j];
                    }
                    if i == j {
                        v += &coeff[n - k + 1];
                    }
                    next[i][j] = v;
                }
            }
            mk = next;
            let mut tr = q(0, 1);
            for i in 0..n {
                for l in 0..n {
                    tr += &a[i][l] * &mk[l][i];
                }
            }
            coeff[n - k] = -tr / q(k as i64, 1);
        }
        let zero = coeff.iter().position(|c| !c.is_zero()).unwrap_or(n);
        let signs = |flip: bool| -> usize {
            let s: Vec<bool> = coeff
                .iter()
                .enumerate()
                .filter(|(_, c)| !c.is_zero())
                .map(|(i, c)| c.is_positive() != (flip && i % 2 == 1))
                .collect();
            s.windows(2).filter(|w| w[0] != w[1]).count()
        };
        (signs(false), zero, signs(true))
    }

    fn tuple(i: Inertia) -> (usize, usize, usize) {
        (i.positive, i.zero, i.negative)
    }

    #[test]
    fn elimination_on_known_matrices() {
        let t = |a: &[&[i64]]| tuple(inertia(&int_matrix(a)));
        assert_eq!(t(&[]), (0, 0, 0));
        assert_eq!(t(&[&[0, 1], &[1, 0]]), (1, 0, 1)); // ±1, no diagonal pivot
        assert_eq!(t(&[&[0, 1, 1], &[1, 0, 1], &[1, 1, 0]]), (1, 0, 2)); // 2, −1, −1
        assert_eq!(t(&[&[0, 0, 1], &[0, 0, 0], &[1, 0, 0]]), (1, 1, 1));
        assert_eq!(t(&[&[0, 0], &[0, 0]]), (0, 2, 0));
        assert_eq!(t(&[&[1, 1], &[1, 1]]), (1, 1, 0)); // 2, 0
        assert_eq!(t(&[&[-3]]), (0, 0, 1));
        // a zero diagonal after a 1×1 pivot, then a 2×2 pivot: [[1,1,1],[1,1,0],[1,0,1]]
        // has char. poly −(λ−1)(λ² − 2λ − 1): 1, 1 ± √2 → (2, 0, 1)
        assert_eq!(t(&[&[1, 1, 1], &[1, 1, 0], &[1, 0, 1]]), (2, 0, 1));
        let oct = octahedron().m;
        assert_eq!(tuple(inertia(&oct)), (1, 3, 2));
        assert_eq!(tuple(inertia(&cube().m)), (1, 3, 4));
        // the oracle agrees on these
        assert_eq!(oracle_inertia(&oct), (1, 3, 2));
        assert_eq!(oracle_inertia(&cube().m), (1, 3, 4));
    }

    #[test]
    #[allow(clippy::needless_range_loop)] // matrix indices read best as indices
    fn elimination_agrees_with_the_characteristic_polynomial() {
        // both exact methods on their own, and `inertia` (which picks one)
        let mut rng = Lcg(99);
        let mut fast = 0;
        for trial in 0..400 {
            let n = 1 + (trial % 7);
            let zero_diagonal = trial % 3 == 0;
            let mut a = vec![vec![q(0, 1); n]; n];
            for i in 0..n {
                for j in i..n {
                    if (i == j && zero_diagonal) || rng.below(3) == 0 {
                        continue;
                    }
                    let v = q(rng.below(7) as i64 - 3, 1 + rng.below(3) as i64);
                    a[i][j] = v.clone();
                    a[j][i] = v;
                }
            }
            let want = oracle_inertia(&a);
            assert_eq!(tuple(inertia(&a)), want, "{a:?}");
            let full = integer_matrix(&a);
            assert_eq!(tuple(bareiss_inertia(upper_triangle(full.clone()))), want);
            if let Some(i) = congruence_inertia(&full) {
                assert_eq!(tuple(i), want, "{a:?}");
                assert_eq!(want.1, 0, "a dominant congruent matrix is nonsingular");
                fast += 1;
            }
        }
        assert!(fast > 100, "the fast path decided only {fast} of 400");
    }

    #[test]
    fn congruence_gives_up_where_it_must() {
        // singular, zero diagonal, and nearly singular beyond 2⁻⁶² precision: the fast
        // path returns None and the elimination decides
        let ints = |a: &[&[i64]]| integer_matrix(&int_matrix(a));
        assert!(congruence_inertia(&ints(&[&[1, 1], &[1, 1]])).is_none());
        assert!(congruence_inertia(&ints(&[&[0, 1], &[1, 0]])).is_none());
        assert!(congruence_inertia(&ints(&[&[0, 0], &[0, 0]])).is_none());
        assert!(congruence_inertia(&[]).is_none());
        let tiny = BigRational::new(BigInt::one(), BigInt::one() << 100u32);
        let a = vec![vec![q(1, 1), q(1, 1)], vec![q(1, 1), q(1, 1) + &tiny]];
        assert!(congruence_inertia(&integer_matrix(&a)).is_none());
        assert_eq!(tuple(inertia(&a)), (2, 0, 0)); // det = 2⁻¹⁰⁰ > 0, trace > 0
        let a = vec![vec![q(1, 1), q(1, 1)], vec![q(1, 1), q(1, 1) - &tiny]];
        assert_eq!(tuple(inertia(&a)), (1, 0, 1)); // det < 0
                                                   // well conditioned: decided by the fast path, with a positive and a negative sign
        let a = ints(&[&[2, 1, 0], &[1, -3, 1], &[0, 1, 5]]);
        assert_eq!(congruence_inertia(&a).map(tuple), Some((2, 0, 1)));
        // huge entries: the fixed-point copy is scaled down first
        let big = BigRational::from_integer(BigInt::one() << 300u32);
        let a = vec![vec![big.clone(), q(1, 1)], vec![q(1, 1), -big]];
        assert_eq!(
            congruence_inertia(&integer_matrix(&a)).map(tuple),
            Some((1, 0, 1))
        );
    }

    #[test]
    fn many_interior_rows_split_over_threads() {
        // n = 602: a path T = 0..600 with K = 3I − A (x = 1: K x = 1 inside, 2 at the
        // ends, ν = 1), separator {600, 601} with M[T,S] = K Y for Y₀ = (e10 + e11)/2,
        // Y₁ = e400/4, and M[S,S] = diag(100, −100). The certificate's Y adds δ·e_t at
        // (t, b) = (100, 0), (500, 0), (200, 1), (450, 1) with δ = 2⁻¹⁰, 2⁻⁹, 2⁻⁸, 2⁻¹⁰,
        // so E = K (Y' − Y) has column maxima 3·2⁻⁹ (row 500) and 3·2⁻⁸ (row 200), in
        // different halves of the rows: Σh² = 45/2¹⁸. g = (3, 5/4): Σg² = 169/16. So
        // tau_solve² ≥ 7605/2²², met by 44/1024 and not by 43/1024 (which a merge that
        // missed row 500's maximum would accept: Σh² would be 153/2²⁰).
        let (nt, n) = (600usize, 602usize);
        let mut m = vec![vec![q(0, 1); n]; n];
        for t in 0..nt {
            m[t][t] = q(-3, 1);
            if t + 1 < nt {
                m[t][t + 1] = q(1, 1);
                m[t + 1][t] = q(1, 1);
            }
        }
        let kcol = |col: &[(usize, BigRational)]| -> Vec<(usize, BigRational)> {
            // K v for a sparse v, as (row, value)
            let mut out: Vec<(usize, BigRational)> = Vec::new();
            for (t, v) in col {
                for (r, k) in [(*t as i64 - 1, -1), (*t as i64, 3), (*t as i64 + 1, -1)] {
                    if (0..nt as i64).contains(&r) {
                        let r = r as usize;
                        match out.iter_mut().find(|e| e.0 == r) {
                            Some(e) => e.1 += v * q(k, 1),
                            None => out.push((r, v * q(k, 1))),
                        }
                    }
                }
            }
            out
        };
        let y0 = vec![(10, q(1, 2)), (11, q(1, 2))];
        let y1 = vec![(400, q(1, 4))];
        for (b, col) in [(0usize, &y0), (1, &y1)] {
            for (t, v) in kcol(col) {
                m[t][nt + b] = v.clone();
                m[nt + b][t] = v;
            }
        }
        m[nt][nt] = q(100, 1);
        m[nt + 1][nt + 1] = q(-100, 1);
        let mut y = vec![vec![q(0, 1); 2]; nt];
        for (b, col) in [(0usize, &y0), (1, &y1)] {
            for (t, v) in col.iter() {
                y[*t][b] = v.clone();
            }
        }
        for (t, b, d) in [(100, 0, 1024), (500, 0, 512), (200, 1, 256), (450, 1, 1024)] {
            y[t][b] += q(1, d);
        }
        let mut p = Parts {
            vertices: vec![Vec::new(); n],
            m,
            kernel: Vec::new(),
            separator: vec![nt, nt + 1],
            interior: (0..nt).collect(),
            x: vec![q(1, 1); nt],
            y,
            schur: Vec::new(),
            tau_solve: q(44, 1024),
            tau_round: q(0, 1),
            shift: q(44, 1024),
            claim: (1, 0, nt + 1),
        };
        p.schur = schur_of(&p.m, &p);
        assert_eq!(p.schur[0][1], p.schur[1][0]);
        assert_ok(&p.doc());
        p.tau_solve = q(43, 1024);
        fails(&p.doc(), "solve bound fails", true);
    }

    #[test]
    fn structural_faults_fail() {
        let good = cube().doc();
        let edit = |f: &dyn Fn(&mut Value)| {
            let mut d = good.clone();
            f(&mut d);
            d
        };
        // M: out of range, duplicate, asymmetric
        fails(
            &edit(&|d| d["matrix"].as_array_mut().unwrap().push(json!([8, 0, "1"]))),
            "outside",
            true,
        );
        fails(
            &edit(&|d| {
                let first = d["matrix"][0].clone();
                d["matrix"].as_array_mut().unwrap().push(first);
            }),
            "given twice",
            true,
        );
        let mut asym = good.clone();
        let e = asym["matrix"].as_array_mut().unwrap();
        let k = e
            .iter()
            .position(|t| t[0] == json!(3) && t[1] == json!(7))
            .unwrap();
        e[k][2] = json!("1/3");
        fails(&asym, "not symmetric", false);
        // shapes
        fails(
            &edit(&|d| d["vertices"][2] = json!(["1", "1"])),
            "\"vertices\" must be",
            true,
        );
        fails(
            &edit(&|d| d["x"] = json!(["1"])),
            "\"x\" has 1 entries",
            true,
        );
        fails(
            &edit(&|d| d["y"][1] = json!(["1", "1"])),
            "\"y\" must be",
            true,
        );
        fails(
            &edit(&|d| d["schur"] = json!([["0", "1/4", "1/4"]])),
            "\"schur\" must be",
            true,
        );
        fails(
            &edit(&|d| d["schur"][0] = json!(["0", "1/4"])),
            "\"schur\" must be",
            true,
        );
        // the partition
        fails(
            &edit(&|d| d["kernel_rows"] = json!([1, 2])),
            "\"kernel_rows\" has 2 entries",
            false,
        );
        fails(
            &edit(&|d| d["separator"] = json!([5, 3, 6])),
            "\"separator\" is not strictly increasing",
            true,
        );
        fails(
            &edit(&|d| d["interior"] = json!([7, 0])),
            "\"interior\" is not strictly increasing",
            true,
        );
        fails(
            &edit(&|d| d["separator"] = json!([3, 5, 7])),
            "row 7 is in separator and again in interior",
            true,
        );
        fails(
            &edit(&|d| d["separator"] = json!([3, 5, 9])),
            "separator[2] = 9 is not a row index",
            true,
        );
        let mut missing = good.clone();
        missing["separator"] = json!([3, 5]);
        missing["y"] = json!([["0", "0"], ["1", "1"]]);
        missing["schur"] = json!([["0", "1/4"], ["1/4", "0"]]);
        fails(&missing, "row 6 is in none of them", true);
    }

    #[test]
    fn kernel_faults_fail() {
        // a vertex moved: M V ≠ 0
        let mut p = cube();
        p.vertices[0][0] = q(-2, 1);
        fails(&p.doc(), "M V ≠ 0", true);
        // the third coordinate zeroed: M V = 0 still (column by column), V[S0] singular
        let mut p = cube();
        for v in p.vertices.iter_mut() {
            v[2] = q(0, 1);
        }
        fails(&p.doc(), "V[kernel_rows] is singular", true);
        // octahedron with kernel rows e1, −e1, e2: dependent
        let mut p = octahedron();
        p.kernel = vec![0, 1, 2];
        p.separator = vec![3, 4, 5];
        p.schur = schur_of(&p.m, &p);
        fails(&p.doc(), "V[kernel_rows] is singular", false);
    }

    #[test]
    fn interior_faults_fail() {
        // M[0][7] = −1/8 in the cube: −M[T,T] has a positive off-diagonal entry
        let mut p = cube();
        p.m[0][7] = q(-1, 8);
        p.m[7][0] = q(-1, 8);
        fails(&p.doc(), "is not a Z-matrix", false);
        // x not positive
        let mut p = tridiagonal(2, (1, 0, 2));
        p.x[1] = q(-1, 2);
        fails(&p.doc(), "x[1] = -1/2 is not positive", false);
        let mut p = tridiagonal(2, (1, 0, 2));
        p.x[0] = q(0, 1);
        fails(&p.doc(), "x[0] = 0 is not positive", false);
        // M_00 = 1/2 > 0: (K x)_0 = −1/2; nothing else depends on it (the solve bound is
        // not evaluated without ν)
        let mut p = tridiagonal(2, (1, 0, 2));
        p.m[0][0] = q(1, 2);
        fails(
            &p.doc(),
            "(K x)[0] = −Σ_j M[0][j] x_j = -1/2 is not positive",
            true,
        );
    }

    #[test]
    fn bound_faults_fail() {
        // negative bounds
        let mut p = tridiagonal(2, (1, 0, 2));
        p.tau_solve = q(-1, 2);
        fails(&p.doc(), "tau_solve = -1/2 is negative", true);
        let mut p = tridiagonal(2, (1, 0, 2));
        p.tau_round = q(-1, 2);
        fails(&p.doc(), "tau_round = -1/2 is negative", true);
        // C_r off by 1/16 on one diagonal entry of the octahedron's J − I
        let mut p = octahedron();
        p.schur[1][1] = q(1, 16);
        fails(&p.doc(), "rounding bound fails", true);
        p.tau_round = q(1, 16);
        fails(
            &p.doc(),
            "shift = 0 is less than tau_solve + tau_round = 1/16",
            true,
        );
        p.shift = q(1, 16);
        assert_ok(&p.doc());
        // C_r not symmetric
        let mut p = octahedron();
        p.schur[0][1] = q(3, 2);
        fails(&p.doc(), "\"schur\" is not symmetric", false);
        // shift below tau_solve (the inexact example with tau_solve = 1/2)
        let mut p = tridiagonal(2, (1, 0, 2));
        p.y = vec![vec![q(1, 2)], vec![q(1, 4)]];
        p.schur = vec![vec![q(11, 4)]];
        p.tau_solve = q(1, 2);
        p.shift = q(1, 4);
        fails(&p.doc(), "shift = 1/4 is less than", true);
    }

    #[test]
    fn undetermined_and_wrong_inertia_fail() {
        // C_r = 3 with shift 3: C_r − 3 = 0 and C_r + 3 = 6 count neither way: p + q = 0
        let mut p = tridiagonal(2, (1, 0, 2));
        p.shift = q(3, 1);
        fails(&p.doc(), "p + q = 0 + 0 ≠ |S| = 1", true);
        // a shift just below 3 decides it
        p.shift = q(2999, 1000);
        assert_ok(&p.doc());
        // wrong claims: the proof disagrees, and so does the theorem
        let mut p = octahedron();
        p.claim = (2, 3, 1);
        let o = run(&p.doc());
        assert_eq!(o.failures.len(), 2, "{:?}", o.failures);
        assert!(o.failures[0]
            .contains("claimed inertia (+2, 0×3, −1) but the certificate proves (+1, 0×3, −2)"));
        assert!(o.failures[1].contains("CdV inertia theorem"));
        // a claim that fits the theorem for a different dimension is still wrong
        let mut p = cube();
        p.claim = (1, 2, 5);
        fails(&p.doc(), "claimed inertia", false);
    }

    #[test]
    fn malformed_certificates_are_errors() {
        let good = cube().doc();
        let err = |f: &dyn Fn(&mut Value)| {
            let mut d = good.clone();
            f(&mut d);
            check_value(&d).unwrap_err().0
        };
        let e = err(&|d| d["x"][0] = json!(1));
        assert!(e.contains("x[0]") && e.contains("JSON number"), "{e}");
        let e = err(&|d| d["y"][1][2] = json!("2/4"));
        assert!(e.contains("y[1][2]") && e.contains("lowest terms"), "{e}");
        let e = err(&|d| {
            d.as_object_mut().unwrap().remove("shift");
        });
        assert!(e.contains("missing field \"shift\""), "{e}");
        let e = err(&|d| d["schur"] = json!("none"));
        assert!(e.contains("schur: expected an array"), "{e}");
        let e = err(&|d| d["kernel_rows"][0] = json!("1"));
        assert!(e.contains("kernel_rows[0]"), "{e}");
        let e = err(&|d| d["separator"][0] = json!(-3));
        assert!(e.contains("separator[0]"), "{e}");
        let e = err(&|d| d["tau_round"] = json!(0.0));
        assert!(e.contains("tau_round") && e.contains("JSON number"), "{e}");
        let e = err(&|d| d["inertia"] = json!({"positive": 1, "zero": 3}));
        assert!(e.contains("\"negative\""), "{e}");
        let e = err(&|d| {
            d.as_object_mut().unwrap().remove("vertices");
        });
        assert!(e.contains("\"vertices\""), "{e}");
        let e = err(&|d| d["matrix"][0] = json!([0, 0]));
        assert!(e.contains("matrix[0]"), "{e}");
        let e = err(&|d| d["format"] = json!("polardual-cdv-schur-certificate-2"));
        assert!(
            e.contains("unknown format")
                && e.contains(crate::CDV_FORMAT)
                && e.contains(crate::CDV_SCHUR_FORMAT),
            "{e}"
        );
    }

    #[test]
    fn helpers() {
        let b = |v: i64| BigInt::from(v);
        assert_eq!(lcm(&b(4), &b(6)), b(12));
        assert_eq!(lcm(&b(8), &b(2)), b(8));
        assert_eq!(lcm(&b(1), &b(9)), b(9));
        assert_eq!(common_den([b(2), b(8), b(4)].iter()), b(8));
        assert_eq!(common_den([b(2), b(3), b(8), b(9)].iter()), b(72));
        assert_eq!(common_den(std::iter::empty()), b(1));
        assert_eq!(over(&q(3, 4), &b(32)), b(24));
        assert_eq!(over(&q(-2, 3), &b(12)), b(-8));
        assert_eq!(cmp_frac(&b(1), &b(3), &b(2), &b(6)), Ordering::Equal);
        assert_eq!(cmp_frac(&b(0), &b(3), &b(2), &b(6)), Ordering::Less);
        assert_eq!(
            cmp_frac(&(b(1) << 200u32), &b(1), &b(3), &b(1)),
            Ordering::Greater
        );
        assert_eq!(
            cmp_frac(&b(3), &(b(1) << 200u32), &b(1), &b(7)),
            Ordering::Less
        );
        assert_eq!(brief(&q(-5, 8)), "-5/8");
        let big = BigRational::new(b(123456789) * (b(10).pow(60u32)), b(7));
        assert_eq!(brief(&big), "≈ 1.76366e67");
        let small = BigRational::new(b(-3), b(10).pow(50u32) * b(7));
        assert_eq!(brief(&small), "≈ -4.28571e-51");
        let mut f = Frac::zero();
        f.add(&b(1), &b(3));
        f.add(&b(1), &b(6));
        assert_eq!(f.cmp(&Frac::of(&q(1, 2))), Ordering::Equal);
    }
}

#[cfg(test)]
mod timing {
    //! `cargo test --release -- --ignored schur_inertia`: the inertia of separator-sized
    //! matrices shaped like polardual's rounded Schur complements (entries over 2²⁸,
    //! diagonal about −3, off-diagonal entries below 2⁻⁷: negative definite by
    //! Gershgorin, so the expected inertia is (0, 0, n)).
    use super::*;

    #[allow(clippy::needless_range_loop)] // matrix indices read best as indices
    fn sample(n: usize) -> Vec<Vec<BigRational>> {
        let mut state = 7u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 33) as i64
        };
        let mut a = vec![vec![BigRational::zero(); n]; n];
        for i in 0..n {
            for j in i..n {
                let v = if i == j {
                    -(3 << 28) + next() % (1 << 27)
                } else {
                    next() % (1 << 22) - (1 << 21)
                };
                let v = BigRational::new(v.into(), BigInt::one() << 28u32);
                a[i][j] = v.clone();
                a[j][i] = v;
            }
        }
        a
    }

    #[test]
    #[ignore = "timing: a few seconds in release mode"]
    fn schur_inertia() {
        for n in [100usize, 300] {
            let a = sample(n);
            let t = std::time::Instant::now();
            let i = inertia(&a);
            eprintln!("n = {n}: inertia {i} in {:?}", t.elapsed());
            assert_eq!((i.positive, i.zero, i.negative), (0, 0, n));
        }
        let a = sample(100);
        let t = std::time::Instant::now();
        let i = bareiss_inertia(upper_triangle(integer_matrix(&a)));
        eprintln!("n = 100: by elimination alone {i} in {:?}", t.elapsed());
        assert_eq!((i.positive, i.zero, i.negative), (0, 0, 100));
    }
}
