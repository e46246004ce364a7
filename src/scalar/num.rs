//! `num_rational::BigRational` and `num_bigint::BigInt` (feature `num`).
//!
//! The permissively licensed backend. It is markedly slower than malachite and rug on
//! long sums (see DESIGN.md), so it is meant for licence-constrained builds and as an
//! independent cross-check, not for hot paths.
//!
//! Conversions to `f64` do not use num's `ToPrimitive` (whose rounding is not documented);
//! they reduce the value to a 64-bit head plus a sticky bit and round with
//! [`nearest_f64`], so they are correctly rounded (to nearest, ties to even) like the
//! other exact backends.

use super::{nearest_f64, ExactInt, ExactScalar, Scalar};
use num_bigint::{BigInt, BigUint, Sign};
use num_integer::Integer as _;
use num_rational::BigRational;
use num_traits::{One, ToPrimitive, Zero};
use std::cmp::Ordering;
use std::str::FromStr;

/// The nearest double to `±n/d` (`d > 0`), correctly rounded.
///
/// Cost: one division of a number of about `max(bits(n), bits(d)) + 55` bits.
fn ratio_to_f64(negative: bool, n: &BigUint, d: &BigUint) -> f64 {
    if n.is_zero() {
        return 0.0;
    }
    let bn = n.bits() as i64;
    let bd = d.bits() as i64;
    // n/d lies in [2^(bn-bd-1), 2^(bn-bd+1)): beyond the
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
    let (q, r) = if k >= 0 {
        (n << (k as u64)).div_rem(d)
    } else {
        n.div_rem(&(d << ((-k) as u64)))
    };
    let q = q.to_u64().expect("quotient has at most 56 bits");
    nearest_f64(negative, q, -k, !r.is_zero())
}

/// The nearest double to the integer `±n`, correctly rounded.
fn biguint_to_f64(negative: bool, n: &BigUint) -> f64 {
    let b = n.bits();
    if b <= 64 {
        let m = n.to_u64().expect("at most 64 bits");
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
    let m = (n >> sh).to_u64().expect("exactly 64 bits");
    let sticky = n.trailing_zeros().is_some_and(|t| t < sh);
    nearest_f64(negative, m, sh as i64, sticky)
}

impl Scalar for BigRational {
    const EXACT: bool = true;
    const NAME: &'static str = "num";

    fn zero() -> Self {
        <BigRational as Zero>::zero()
    }
    fn one() -> Self {
        <BigRational as One>::one()
    }
    fn from_i64(n: i64) -> Self {
        BigRational::from_integer(BigInt::from(n))
    }
    fn from_ratio(p: i64, q: i64) -> Self {
        assert!(q != 0, "from_ratio: zero denominator");
        BigRational::new(BigInt::from(p), BigInt::from(q))
    }
    fn from_f64(x: f64) -> Option<Self> {
        if !x.is_finite() {
            return None;
        }
        // x = ±m·2^e exactly, from the IEEE 754 fields.
        let bits = x.to_bits();
        let negative = bits >> 63 == 1;
        let biased = ((bits >> 52) & 0x7ff) as i64;
        let frac = bits & ((1 << 52) - 1);
        let (m, e) = if biased == 0 {
            (frac, -1074)
        } else {
            (frac | (1 << 52), biased - 1075)
        };
        let mut m = BigInt::from(m);
        if negative {
            m = -m;
        }
        Some(if e >= 0 {
            BigRational::from_integer(m << (e as u64))
        } else {
            BigRational::new(m, <BigInt as One>::one() << ((-e) as u64))
        })
    }
    fn to_f64(&self) -> f64 {
        let n = self.numer();
        ratio_to_f64(
            n.sign() == Sign::Minus,
            n.magnitude(),
            self.denom().magnitude(),
        )
    }
    fn from_decimal_ratio(numer: &str, denom: &str) -> Option<Self> {
        // The sign belongs to the numerator: a denominator such as "-4" is rejected.
        if denom.starts_with('-') {
            return None;
        }
        let n = <BigInt as ExactInt>::parse_decimal(numer)?;
        let d = <BigInt as ExactInt>::parse_decimal(denom)?;
        if Zero::is_zero(&d) {
            return None;
        }
        Some(BigRational::new(n, d))
    }
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    fn div(&self, o: &Self) -> Self {
        assert!(!Zero::is_zero(o), "div: division by zero");
        self / o
    }
    fn neg(&self) -> Self {
        -self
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
        Zero::is_zero(self.numer())
    }
    fn sign(&self) -> Ordering {
        ExactInt::sign(self.numer())
    }
}

impl ExactScalar for BigRational {
    type Int = BigInt;
    fn from_int(n: &BigInt) -> Self {
        BigRational::from_integer(n.clone())
    }
    fn from_ints(n: &BigInt, d: &BigInt) -> Self {
        assert!(!Zero::is_zero(d), "from_ints: zero denominator");
        BigRational::new(n.clone(), d.clone())
    }
    fn numer(&self) -> BigInt {
        // `Ratio` keeps itself reduced with a positive denominator.
        BigRational::numer(self).clone()
    }
    fn denom(&self) -> BigInt {
        BigRational::denom(self).clone()
    }
    fn is_integer(&self) -> bool {
        BigRational::denom(self).is_one()
    }
}

impl ExactInt for BigInt {
    fn zero() -> Self {
        <BigInt as Zero>::zero()
    }
    fn one() -> Self {
        <BigInt as One>::one()
    }
    fn from_i64(n: i64) -> Self {
        BigInt::from(n)
    }
    fn parse_decimal(s: &str) -> Option<Self> {
        // `FromStr` would also accept `+` and `_` separators: check the digits first.
        let digits = s.strip_prefix('-').unwrap_or(s);
        if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
            return None;
        }
        BigInt::from_str(s).ok()
    }
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    fn neg(&self) -> Self {
        -self
    }
    fn add_mul_assign(&mut self, a: &Self, b: &Self) {
        *self += a * b;
    }
    fn sub_mul_assign(&mut self, a: &Self, b: &Self) {
        *self -= a * b;
    }
    fn div_exact(&self, o: &Self) -> Self {
        assert!(!Zero::is_zero(o), "div_exact: division by zero");
        self / o
    }
    fn gcd(&self, o: &Self) -> Self {
        num_integer::Integer::gcd(self, o)
    }
    fn sign(&self) -> Ordering {
        match BigInt::sign(self) {
            Sign::Minus => Ordering::Less,
            Sign::NoSign => Ordering::Equal,
            Sign::Plus => Ordering::Greater,
        }
    }
    fn is_zero(&self) -> bool {
        Zero::is_zero(self)
    }
    fn bit_length(&self) -> u64 {
        self.bits()
    }
    fn to_f64(&self) -> f64 {
        biguint_to_f64(BigInt::sign(self) == Sign::Minus, self.magnitude())
    }
    fn to_i128(&self) -> Option<i128> {
        ToPrimitive::to_i128(self)
    }
    fn from_i128(n: i128) -> Self {
        BigInt::from(n)
    }
}
