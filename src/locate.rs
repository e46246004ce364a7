//! A certified floating-point filter for the location of a point and its slacks
//! `ℓ_f(x) = b_f − a_f·x` (the `f64` path of [`crate::wachspress::Wachspress::coordinates_f64`]).
//!
//! The exact route computes every slack in rationals, decides the location from the exact
//! signs and rounds each slack once to 53 bits. This filter obtains **the same rounded
//! slacks** and the same location in floating point whenever it can prove them, and says
//! "undecided" otherwise (the caller then takes the exact route). It never guesses.
//!
//! # The argument
//!
//! Notation: `u = 2^-53`, `fl(·)` one IEEE operation rounded to nearest; no value below
//! leaves the range `[2^-969, 2^1000]` unless noted (checked, or else undecided).
//!
//! 1. **Facet rows.** Facets are primitive integer rows. Per polytope each entry of `a_f`
//!    and `b_f` is stored as an `f64` only if that `f64` *is* the entry (checked with an
//!    exact comparison; a row of a polytope scaled by `2^±500` still qualifies); otherwise
//!    the polytope has no filter. So `|a_i| ≥ 1` for every non-zero entry.
//! 2. **The point as a double-double.** Each coordinate `x = n/q` (lowest terms) becomes
//!    `x = hi + lo + ε` with a bound `|ε| ≤ err` ([`Split`]). The integers are split
//!    exactly, `n = n_h + n_l`, `q = q_h + q_l` (`n_h` the nearest `f64`, `n_l` the exact
//!    integer remainder, accepted only when it has at most 53 bits, so `|q_l| ≤ u|q_h|`).
//!    Then `hi = fl(n_h/q_h)`, and `n − hi·q = n_h − p₁ − e₁ + n_l − p₂ − e₂` exactly,
//!    where `p₁ + e₁ = hi·q_h` and `p₂ + e₂ = hi·q_l` are error-free products
//!    (`e = fma(hi, q, −p)`) and `n_h − p₁` is exact (Sterbenz: `p₁` is within a factor
//!    `(1 + u)²` of `n_h`). The five terms are summed in `f64` (`r̃`, error at most
//!    `γ₄ Σ|t|` with `γ_k = ku/(1 − ku)`), and `lo = fl(r̃/q_h)`. With `|q| ≥ (1 − u)|q_h|`
//!    and `|1/q − 1/q_h| ≤ u/((1 − u)|q_h|)`:
//!    `|x − hi − lo| ≤ (γ₄ Σ|t| + u|r̃|)/((1 − u)|q_h|) + u|r̃|/|q_h|`, which
//!    `err = (6 Σ|t| + 3|r̃|)·u/|q_h|`, computed and then enlarged by `1 + 2^-40`, bounds
//!    (every rounding in evaluating a bound of non-negative terms loses at most a factor
//!    `1 − γ₈`, far less than the slack left in the constants). When `n_l = q_l = 0` (the
//!    common case) `n_h − hi·q_h` is itself a floating-point number (the remainder of a
//!    correctly rounded quotient is representable), computed exactly by one `fma`, and
//!    `err = u|lo|(1 + 2^-40)` plus the underflow term below.
//! 3. **The slack.** `ℓ = b − Σ a_i hi_i − Σ a_i lo_i − Σ a_i ε_i`. Each `a_i hi_i` is
//!    split exactly, `p_i + e_i` (`TwoProduct` by `fma`). `s ← b`, then `(s, t_i) ←
//!    TwoSum(s, −p_i)`, exactly, so `b − Σ p_i = s + Σ t_i`. The tail `τ = Σ t_i − Σ e_i −
//!    Σ fl(a_i lo_i)` (`3d` terms) is summed in `f64`: error at most `γ_{3d} A` with `A`
//!    the sum of the absolute values of those terms; each `fl(a_i lo_i)` is off by at most
//!    `u |fl(a_i lo_i)|/(1 − u)`, and the `ε` part by `D = Σ |a_i| err_i`. Finally
//!    `(r, ρ) = TwoSum(s, τ̃)`, `r + ρ = s + τ̃` exactly. So `|ℓ − r| ≤ E := ((3d + 2) u A +
//!    |ρ| + D)(1 + 2^-40) + 2^-1000` (`γ_{3d} + u(1 + u) ≤ (3d + 2)u` for `d < 2^20`; the
//!    last term covers every absolute error of a subnormal intermediate, each below
//!    `2^-1074`). Keeping `ρ` instead of bounding it by `u|r|` is what makes step 4
//!    possible: `ρ` is usually far below half an ulp of `r`.
//! 4. **Decisions.** If `|r| > E` the exact slack has the sign of `r` (it lies in
//!    `[r − E, r + E]`, which excludes 0). If moreover `r` is normal, `|r| ≥ 2^-960`, and
//!    `E` is below half the gap between `|r|` and the next `f64` toward zero (the smaller
//!    of the two gaps around `r`), then every real in `[r − E, r + E]` rounds to nearest to
//!    `r`, ties excluded by the strict inequality: `r` **is** the correctly rounded exact
//!    slack, the value the exact route passes to the closed form. In the normal range the
//!    53-bit rounding with an unbounded exponent (`WideF64`) is the IEEE rounding, so
//!    both the plain-`f64` and the `WideF64` evaluations receive bit for bit the data of
//!    the exact route and give bit for bit its results.
//!
//! Any overflow makes `r` or `E` infinite or NaN, and every test above then fails
//! (undecided). Cost per point: `d` exact splits of small integers, then about `12 d`
//! floating-point operations per facet.

use crate::scalar::{ExactInt, ExactScalar, Scalar};

/// `u = 2^-53`, the unit roundoff of `f64`.
const U: f64 = f64::EPSILON / 2.0;
/// `1 + 2^-40`: the enlargement that makes a bound computed in floating point an upper
/// bound.
const UP: f64 = 1.0 + 1.0 / (1u64 << 40) as f64;
/// `2^k` for a normal exponent `k`.
const fn pow2(k: i32) -> f64 {
    f64::from_bits(((1023 + k) as u64) << 52)
}
/// The largest magnitude any filtered quantity may reach.
const HUGE: f64 = pow2(1000);
/// Covers the absolute errors of subnormal intermediates.
const TINY: f64 = pow2(-1000);
/// The smallest non-zero `|hi|` of a coordinate that the filter accepts.
const SMALL_X: f64 = pow2(-800);
/// The smallest `|r|` accepted as a correctly rounded slack.
const SMALL_R: f64 = pow2(-960);

/// One coordinate of a point as `x = hi + lo + ε` with `|ε| ≤ err`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Split {
    /// The leading part (the nearest `f64` of `n_h / q_h`).
    pub hi: f64,
    /// The trailing part.
    pub lo: f64,
    /// A bound on `|x − hi − lo|`.
    pub err: f64,
}

/// `n` as `n_h + n_l` exactly (both `f64`), or `None` if the remainder needs more than 53
/// bits or `n` is out of range.
fn split_int<Q: ExactScalar>(n: &Q::Int) -> Option<(f64, f64)> {
    let nh = n.to_f64();
    if nh.is_nan() || nh.abs() > HUGE {
        return None;
    }
    if n.bit_length() <= 53 {
        return Some((nh, 0.0));
    }
    // nh is an integer here (|nh| ≥ 2^53); its exact value as a big integer
    let exact = Q::from_f64(nh)?.numer();
    let rest = n.sub(&exact);
    (rest.bit_length() <= 53).then(|| (nh, rest.to_f64()))
}

/// `TwoSum`: `s + t = a + b` exactly, `s = fl(a + b)` (Knuth; no overflow).
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let t = (a - (s - bb)) + (b - bb);
    (s, t)
}

/// `TwoProduct`: `p + e = a·b` exactly, `p = fl(a·b)`, when `|a·b| ≥ 2^-969`.
#[inline]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// The double-double form of an exact rational ([`Split`], step 2 of the module
/// documentation), or `None` when the numerator or denominator cannot be split exactly or
/// the value is out of the filter's range.
pub fn split<Q: ExactScalar>(x: &Q) -> Option<Split> {
    let n = x.numer();
    if n.is_zero() {
        return Some(Split {
            hi: 0.0,
            lo: 0.0,
            err: 0.0,
        });
    }
    let (nh, nl) = split_int::<Q>(&n)?;
    let (qh, ql) = split_int::<Q>(&x.denom())?;
    let hi = nh / qh;
    if !(SMALL_X..=HUGE).contains(&hi.abs()) {
        return None;
    }
    if nl == 0.0 && ql == 0.0 {
        // x = nh/qh: the remainder nh − hi·qh of a correctly rounded quotient is a
        // floating-point number, computed exactly by one fma; its quotient by qh rounds once
        let r = (-hi).mul_add(qh, nh);
        let lo = r / qh;
        return Some(Split {
            hi,
            lo,
            err: (lo.abs() * U + TINY) * UP,
        });
    }
    let (p1, e1) = two_prod(hi, qh);
    let (p2, e2) = two_prod(hi, ql);
    // nh − p1 is exact (Sterbenz: p1 = fl(hi·qh) is within a factor (1 + u)² of nh)
    let terms = [nh - p1, -e1, nl, -p2, -e2];
    let (mut r, mut abs) = (0.0, 0.0);
    for t in terms {
        r += t;
        abs += t.abs();
    }
    let lo = r / qh;
    let err = ((6.0 * abs + 3.0 * r.abs()) * U / qh.abs() + TINY) * UP;
    (lo.is_finite() && err.is_finite()).then_some(Split { hi, lo, err })
}

/// What the filter found at a point.
#[derive(Clone, Debug, PartialEq)]
pub enum Filtered {
    /// Every slack is certified positive; these are the exact slacks, each correctly
    /// rounded to `f64`.
    Interior(Vec<f64>),
    /// Every slack is certified non-zero, some negative (the caller decides the rest, e.g.
    /// the pole of the exterior extension, exactly).
    Exterior,
    /// Not certified: the exact route decides.
    Undecided,
}

/// The facet rows of a polytope in `f64`, for [`Filter::locate`].
#[derive(Clone, Debug)]
pub struct Filter {
    dim: usize,
    /// `a_f` row by row (`dim` entries each).
    a: Vec<f64>,
    /// `|a_f|` row by row.
    abs_a: Vec<f64>,
    b: Vec<f64>,
}

/// The `f64` equal to `q`, if there is one.
fn exact_f64<Q: ExactScalar>(q: &Q) -> Option<f64> {
    if !q.is_integer() {
        return None;
    }
    let f = q.to_f64();
    (f.abs() <= HUGE && Q::from_f64(f).as_ref() == Some(q)).then_some(f)
}

impl Filter {
    /// The filter for facets `a_f·y ≤ b_f` (`rows` yields `(a_f, b_f)`), or `None` if an
    /// entry is not an integer that is exactly an `f64` of magnitude at most `2^1000` (then every point takes
    /// the exact route). Cost: one exact comparison per entry.
    pub fn new<'a, Q: ExactScalar + 'a>(
        dim: usize,
        rows: impl IntoIterator<Item = (&'a [Q], &'a Q)>,
    ) -> Option<Filter> {
        if dim == 0 || dim > 1 << 16 {
            return None;
        }
        let (mut a, mut b) = (Vec::new(), Vec::new());
        for (af, bf) in rows {
            if af.len() != dim {
                return None;
            }
            for q in af {
                a.push(exact_f64(q)?);
            }
            b.push(exact_f64(bf)?);
        }
        let abs_a = a.iter().map(|x: &f64| x.abs()).collect();
        Some(Filter { dim, a, abs_a, b })
    }

    /// The number of facets.
    pub fn facets(&self) -> usize {
        self.b.len()
    }

    /// The location of the exact point `x` and, inside, its correctly rounded slacks (see
    /// the module documentation); [`Filtered::Undecided`] when that is not certified.
    pub fn locate<Q: ExactScalar>(&self, x: &[Q]) -> Filtered {
        if x.len() != self.dim {
            return Filtered::Undecided;
        }
        let mut xs = Vec::with_capacity(self.dim);
        for q in x {
            match split(q) {
                Some(s) => xs.push(s),
                None => return Filtered::Undecided,
            }
        }
        self.locate_split(&xs)
    }

    /// [`Filter::locate`] for a point already split into double-doubles.
    pub fn locate_split(&self, x: &[Split]) -> Filtered {
        let d = self.dim;
        if x.len() != d {
            return Filtered::Undecided;
        }
        let k = (3 * d + 2) as f64 * U;
        let mut ell = Vec::with_capacity(self.b.len());
        let mut negative = false;
        for ((a, abs_a), &b) in self
            .a
            .chunks_exact(d)
            .zip(self.abs_a.chunks_exact(d))
            .zip(&self.b)
        {
            let mut s = b;
            let (mut tail, mut abs, mut dd) = (0.0f64, 0.0f64, 0.0f64);
            for ((&ai, &aa), xi) in a.iter().zip(abs_a).zip(x) {
                let (p, e) = two_prod(ai, xi.hi);
                let (s1, t) = two_sum(s, -p);
                s = s1;
                let q = ai * xi.lo;
                tail += t - e - q;
                abs += t.abs() + e.abs() + q.abs();
                dd += aa * xi.err;
            }
            let (r, r_err) = two_sum(s, tail);
            let bound = ((k * abs + r_err.abs() + dd) * UP + TINY) * UP;
            let m = r.abs();
            // NaN or infinite values fail every comparison below
            if !(m > bound && m <= HUGE && abs <= HUGE && bound <= HUGE) {
                return Filtered::Undecided;
            }
            if r < 0.0 {
                negative = true;
                continue;
            }
            let half = (m - m.next_down()) * 0.5;
            if !(m >= SMALL_R && r.is_normal() && bound < half) {
                return Filtered::Undecided;
            }
            ell.push(r);
        }
        if negative {
            Filtered::Exterior
        } else {
            Filtered::Interior(ell)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Rational;

    fn q(n: i64, d: i64) -> Rational {
        Rational::from_ratio(n, d)
    }

    /// `hi + lo` against the exact value: within `err`, checked exactly.
    fn check_split(x: &Rational) {
        let s = split(x).expect("in range");
        let sum = Rational::from_f64(s.hi)
            .unwrap()
            .add(&Rational::from_f64(s.lo).unwrap());
        let gap = x.sub(&sum).abs();
        assert!(gap <= Rational::from_f64(s.err).unwrap(), "{x}: {s:?}");
    }

    #[test]
    fn splits_are_within_their_bounds() {
        // 1/10, 1/3, a 17-digit decimal (numerator above 2^53), a huge denominator
        check_split(&q(1, 10));
        check_split(&q(-1, 3));
        check_split(&Rational::from_decimal_ratio("11608253634367674", "100000000000").unwrap());
        check_split(
            &Rational::from_decimal_ratio("123456789012345678901", "98765432109876543").unwrap(),
        );
        check_split(&q(i64::MAX, i64::MAX - 2));
    }

    #[test]
    fn split_refuses_what_it_cannot_split_exactly() {
        // 10^60 + 1 (200 bits): its nearest f64 leaves a remainder of about 146 bits
        let n = format!("1{}1", "0".repeat(59));
        assert_eq!(split(&Rational::from_decimal_ratio(&n, "7").unwrap()), None);
    }

    #[test]
    fn decides_the_unit_square() {
        // 0 ≤ y_i ≤ 1 as a·y ≤ b rows: (-1,0)≤0, (1,0)≤1, (0,-1)≤0, (0,1)≤1
        let rows: Vec<(Vec<Rational>, Rational)> = [(-1, 0, 0), (1, 0, 1), (0, -1, 0), (0, 1, 1)]
            .iter()
            .map(|&(a0, a1, b)| (vec![q(a0, 1), q(a1, 1)], q(b, 1)))
            .collect();
        let f = Filter::new(2, rows.iter().map(|(a, b)| (a.as_slice(), b))).unwrap();
        // (1/10, 1/3): slacks 1/10, 9/10, 1/3, 2/3, each the nearest f64 of the exact one
        // (Rust's literal parsing is correctly rounded, as is `from_ratio` below)
        assert_eq!(
            f.locate(&[q(1, 10), q(1, 3)]),
            Filtered::Interior(vec![0.1, 0.9, 1.0 / 3.0, 2.0 / 3.0])
        );
        // on a facet, at a vertex, and 2^-60 outside: not decided / exterior
        assert_eq!(f.locate(&[q(0, 1), q(1, 2)]), Filtered::Undecided);
        assert_eq!(f.locate(&[q(1, 1), q(1, 1)]), Filtered::Undecided);
        assert_eq!(
            f.locate(&[q(1, 2), Rational::from_f64(-(2f64.powi(-60))).unwrap()]),
            Filtered::Exterior
        );
    }
}
