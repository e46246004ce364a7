//! `rug::Rational` and `rug::Integer` (feature `rug`), on the system GMP library.
//!
//! rug's own `to_f64` conversions round towards zero; this backend instead reduces the
//! value to a 64-bit head plus a sticky bit and rounds with [`nearest_f64`], so `to_f64`
//! is correctly rounded (to nearest, ties to even) like the other exact backends.

use super::{nearest_f64, ExactInt, ExactScalar, Scalar};
use rug::{Integer, Rational};
use std::cmp::Ordering;

/// The nearest double to `n/d` (`d > 0`), correctly rounded.
///
/// Cost: one division of a number of about `max(bits(n), bits(d)) + 55` bits.
fn ratio_to_f64(n: &Integer, d: &Integer) -> f64 {
    let negative = n.cmp0() == Ordering::Less;
    if n.cmp0() == Ordering::Equal {
        return 0.0;
    }
    let bn = i64::from(n.significant_bits());
    let bd = i64::from(d.significant_bits());
    // |n|/d lies in [2^(bn-bd-1), 2^(bn-bd+1)): beyond the
    // two bounds below it is at least 2^1024 (overflow) or below 2^-1076 (underflow to 0).
    let signed = |x: f64| if negative { -x } else { x };
    if bn - bd > 1024 {
        return signed(f64::INFINITY);
    }
    if bn - bd < -1076 {
        return signed(0.0);
    }
    // Scale by 2^k so that the integer quotient has 55 or 56 bits.
    let k = 55 - bn + bd;
    let a = Integer::from(n.abs_ref());
    let (q, r) = if k >= 0 {
        let scaled = a << (k as u32);
        <(Integer, Integer)>::from(scaled.div_rem_ref(d))
    } else {
        let scaled = Integer::from(d << ((-k) as u32));
        <(Integer, Integer)>::from(a.div_rem_ref(&scaled))
    };
    let q = q.to_u64().expect("quotient has at most 56 bits");
    nearest_f64(negative, q, -k, r.cmp0() != Ordering::Equal)
}

impl Scalar for Rational {
    const EXACT: bool = true;
    const NAME: &'static str = "rug";

    fn zero() -> Self {
        Rational::new()
    }
    fn one() -> Self {
        Rational::from(1)
    }
    fn from_i64(n: i64) -> Self {
        Rational::from(n)
    }
    fn from_ratio(p: i64, q: i64) -> Self {
        assert!(q != 0, "from_ratio: zero denominator");
        Rational::from((p, q))
    }
    fn from_f64(x: f64) -> Option<Self> {
        // Documented by rug as "losing no precision".
        Rational::from_f64(x)
    }
    fn to_f64(&self) -> f64 {
        ratio_to_f64(self.numer(), self.denom())
    }
    fn from_decimal_ratio(numer: &str, denom: &str) -> Option<Self> {
        // The sign belongs to the numerator: a denominator such as "-4" is rejected.
        if denom.starts_with('-') {
            return None;
        }
        let n = <Integer as ExactInt>::parse_decimal(numer)?;
        let d = <Integer as ExactInt>::parse_decimal(denom)?;
        if d.cmp0() == Ordering::Equal {
            return None;
        }
        Some(Rational::from((n, d)))
    }
    fn add(&self, o: &Self) -> Self {
        Rational::from(self + o)
    }
    fn sub(&self, o: &Self) -> Self {
        Rational::from(self - o)
    }
    fn mul(&self, o: &Self) -> Self {
        Rational::from(self * o)
    }
    fn div(&self, o: &Self) -> Self {
        assert!(o.cmp0() != Ordering::Equal, "div: division by zero");
        Rational::from(self / o)
    }
    fn neg(&self) -> Self {
        Rational::from(-self)
    }
    fn add_assign(&mut self, o: &Self) {
        *self += o;
    }
    fn sub_assign(&mut self, o: &Self) {
        *self -= o;
    }
    fn mul_assign(&mut self, o: &Self) {
        *self *= o;
    }
    fn is_zero(&self) -> bool {
        self.cmp0() == Ordering::Equal
    }
    fn sign(&self) -> Ordering {
        self.cmp0()
    }
}

impl ExactScalar for Rational {
    type Int = Integer;
    fn from_int(n: &Integer) -> Self {
        Rational::from(n)
    }
    fn from_ints(n: &Integer, d: &Integer) -> Self {
        assert!(d.cmp0() != Ordering::Equal, "from_ints: zero denominator");
        Rational::from((n, d))
    }
    fn numer(&self) -> Integer {
        // rug keeps rationals canonical: reduced, with a positive denominator.
        Rational::numer(self).clone()
    }
    fn denom(&self) -> Integer {
        Rational::denom(self).clone()
    }
    fn is_integer(&self) -> bool {
        *Rational::denom(self) == 1
    }
}

impl ExactInt for Integer {
    fn zero() -> Self {
        Integer::new()
    }
    fn one() -> Self {
        Integer::from(1)
    }
    fn from_i64(n: i64) -> Self {
        Integer::from(n)
    }
    fn parse_decimal(s: &str) -> Option<Self> {
        // rug's parser would also accept `+`, `_` and whitespace: check the digits first.
        let digits = s.strip_prefix('-').unwrap_or(s);
        if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
            return None;
        }
        Integer::from_str_radix(s, 10).ok()
    }
    fn add(&self, o: &Self) -> Self {
        Integer::from(self + o)
    }
    fn sub(&self, o: &Self) -> Self {
        Integer::from(self - o)
    }
    fn mul(&self, o: &Self) -> Self {
        Integer::from(self * o)
    }
    fn neg(&self) -> Self {
        Integer::from(-self)
    }
    fn add_mul_assign(&mut self, a: &Self, b: &Self) {
        *self += a * b;
    }
    fn sub_mul_assign(&mut self, a: &Self, b: &Self) {
        *self -= a * b;
    }
    fn div_exact(&self, o: &Self) -> Self {
        assert!(o.cmp0() != Ordering::Equal, "div_exact: division by zero");
        Integer::from(self.div_exact_ref(o))
    }
    fn gcd(&self, o: &Self) -> Self {
        Integer::from(self.gcd_ref(o))
    }
    fn sign(&self) -> Ordering {
        self.cmp0()
    }
    fn is_zero(&self) -> bool {
        self.cmp0() == Ordering::Equal
    }
    fn bit_length(&self) -> u64 {
        u64::from(self.significant_bits())
    }
    fn to_f64(&self) -> f64 {
        let negative = self.cmp0() == Ordering::Less;
        let b = self.significant_bits();
        if b <= 64 {
            let m = Integer::from(self.abs_ref())
                .to_u64()
                .expect("at most 64 bits");
            return nearest_f64(negative, m, 0, false);
        }
        if b > 1025 {
            return if negative {
                f64::NEG_INFINITY
            } else {
                f64::INFINITY
            };
        }
        let sh = b - 64;
        let m = (Integer::from(self.abs_ref()) >> sh)
            .to_u64()
            .expect("exactly 64 bits");
        // The lowest set bit of -n is that of n.
        let sticky = self.find_one(0).is_some_and(|t| t < sh);
        nearest_f64(negative, m, i64::from(sh), sticky)
    }
    fn to_i128(&self) -> Option<i128> {
        Integer::to_i128(self)
    }
    fn from_i128(n: i128) -> Self {
        Integer::from(n)
    }
}
