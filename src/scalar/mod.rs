//! Number types: the [`Scalar`] trait (an ordered field), the [`ExactScalar`] trait for
//! rationals with access to numerator and denominator, and the [`ExactInt`] trait for the
//! big integers the exact engine computes with.
//!
//! Implementations: `f64` (always), `malachite_q::Rational` (feature `malachite`, the
//! default), `num_rational::BigRational` (feature `num`) and `rug::Rational` (feature
//! `rug`). Generic code in the rest of the crate is written once against these traits.
//!
//! Arithmetic is by reference (`a.add(&b)`) so that big numbers are never copied
//! implicitly; no impl is `Copy` and there is no silent conversion to `f64`.

use std::cmp::Ordering;
use std::fmt::{Debug, Display};
use std::hash::Hash;

mod float;
mod interval;
#[cfg(feature = "malachite")]
mod malachite;
#[cfg(feature = "num")]
mod num;
#[cfg(feature = "rug")]
mod rug;
mod wide;

pub use interval::Interval;
pub(crate) use wide::WideF64;

#[cfg(not(any(feature = "malachite", feature = "num", feature = "rug")))]
compile_error!("polardual needs at least one exact backend: enable `malachite`, `num` or `rug`");

/// The default exact rational type: malachite's `Rational` when the `malachite` feature is
/// on, else rug's, else num-rational's `BigRational`.
#[cfg(feature = "malachite")]
pub type Rational = malachite_q::Rational;
/// The default exact rational type: malachite's `Rational` when the `malachite` feature is
/// on, else rug's, else num-rational's `BigRational`.
#[cfg(all(not(feature = "malachite"), feature = "rug"))]
pub type Rational = ::rug::Rational;
/// The default exact rational type: malachite's `Rational` when the `malachite` feature is
/// on, else rug's, else num-rational's `BigRational`.
#[cfg(all(not(feature = "malachite"), not(feature = "rug"), feature = "num"))]
pub type Rational = num_rational::BigRational;

/// The big-integer type that goes with the default [`Rational`].
pub type Int = <Rational as ExactScalar>::Int;

/// The greatest common divisor of two `u64` (binary algorithm); `gcd(0, b) = b`.
///
/// Both odd parts `u`, `v` per step: `v − u` is tested for zero and its trailing zeros
/// counted while `min(u, v)` and `|v − u|` are formed (negation keeps the trailing
/// zeros), so a step's chain is a subtraction, a count and a shift (10–15 % faster here
/// than shifting `v` first and then swapping).
pub(crate) fn gcd_u64(mut u: u64, mut v: u64) -> u64 {
    if u == 0 {
        return v;
    }
    if v == 0 {
        return u;
    }
    let shift = (u | v).trailing_zeros();
    u >>= u.trailing_zeros();
    let mut vz = v.trailing_zeros();
    loop {
        v >>= vz;
        let d = v.wrapping_sub(u);
        if d == 0 {
            return u << shift;
        }
        vz = d.trailing_zeros();
        let a = u;
        u = a.min(v);
        v = a.abs_diff(v);
    }
}

/// The greatest common divisor of `a` and `b` (binary algorithm: shifts and subtractions,
/// no 128-bit division); `gcd(0, b) = b`. Values that both fit `u64` go to [`gcd_u64`]
/// (several times faster: the common case of the integer routes' data).
pub(crate) fn gcd_u128(mut a: u128, mut b: u128) -> u128 {
    if let (Ok(x), Ok(y)) = (u64::try_from(a), u64::try_from(b)) {
        return u128::from(gcd_u64(x, y));
    }
    if a == 0 {
        return b;
    }
    if b == 0 {
        return a;
    }
    let shift = (a | b).trailing_zeros();
    a >>= a.trailing_zeros();
    loop {
        b >>= b.trailing_zeros();
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        if b == 0 {
            return a << shift;
        }
    }
}

/// An ordered field, with arithmetic by reference.
///
/// Division by zero is a caller bug: generic code checks `is_zero` before dividing, and
/// implementations may panic (exact backends) or return an infinity (`f64`).
pub trait Scalar: Clone + PartialEq + PartialOrd + Debug + Display + Send + Sync + 'static {
    /// `true` for the rational backends, `false` for `f64`.
    const EXACT: bool;
    /// A short name of the backend, for reports and benchmarks.
    const NAME: &'static str;

    /// The additive identity.
    fn zero() -> Self;
    /// The multiplicative identity.
    fn one() -> Self;
    /// The value of a machine integer (rounded for `f64` beyond 2^53).
    fn from_i64(n: i64) -> Self;
    /// The value `p/q`.
    ///
    /// # Panics
    /// If `q == 0`.
    fn from_ratio(p: i64, q: i64) -> Self;
    /// The value of a finite double: exactly the dyadic rational it denotes for the
    /// rational backends, the double itself for `f64`. `None` for NaN and infinities.
    fn from_f64(x: f64) -> Option<Self>;
    /// The nearest double (rounding to nearest for the rational backends).
    fn to_f64(&self) -> f64;
    /// The value `numer/denom` of two decimal integer strings (an optional leading `-` on
    /// `numer`; `denom` positive). `None` if a string is not a decimal integer or the
    /// denominator is zero. For `f64` the result is correctly rounded only when both parts
    /// are exactly representable.
    fn from_decimal_ratio(numer: &str, denom: &str) -> Option<Self>;

    /// `self + o`.
    fn add(&self, o: &Self) -> Self;
    /// `self - o`.
    fn sub(&self, o: &Self) -> Self;
    /// `self * o`.
    fn mul(&self, o: &Self) -> Self;
    /// `self / o`.
    ///
    /// # Panics
    /// Exact backends panic if `o` is zero.
    fn div(&self, o: &Self) -> Self;
    /// `-self`.
    fn neg(&self) -> Self;
    /// `self += o`.
    fn add_assign(&mut self, o: &Self) {
        *self = Scalar::add(&*self, o);
    }
    /// `self -= o`.
    fn sub_assign(&mut self, o: &Self) {
        *self = Scalar::sub(&*self, o);
    }
    /// `self *= o`.
    fn mul_assign(&mut self, o: &Self) {
        *self = Scalar::mul(&*self, o);
    }
    /// `self += a * b`.
    fn add_mul_assign(&mut self, a: &Self, b: &Self) {
        let p = a.mul(b);
        self.add_assign(&p);
    }
    /// `self == 0`.
    fn is_zero(&self) -> bool {
        *self == Self::zero()
    }
    /// The sign of `self` compared with zero.
    ///
    /// For `f64`, NaN compares as `Equal`; the crate never produces NaN from finite input
    /// except through a division by zero that generic code excludes beforehand.
    fn sign(&self) -> Ordering {
        self.partial_cmp(&Self::zero()).unwrap_or(Ordering::Equal)
    }
    /// `|self|`.
    fn abs(&self) -> Self {
        if self.sign() == Ordering::Less {
            self.neg()
        } else {
            self.clone()
        }
    }
    /// `1 / self`.
    ///
    /// # Panics
    /// Exact backends panic if `self` is zero.
    fn recip(&self) -> Self {
        Self::one().div(self)
    }
    /// Exact rational conversion from any exact backend (rounded for `f64`).
    fn from_exact<Q: ExactScalar>(q: &Q) -> Self {
        if Self::EXACT {
            let n = q.numer().to_string();
            let d = q.denom().to_string();
            Self::from_decimal_ratio(&n, &d).expect("decimal strings of an exact rational")
        } else {
            Self::from_f64(q.to_f64()).unwrap_or_else(Self::zero)
        }
    }
    /// The string of an exact value in lowest terms, `"p/q"`, or `"p"` when `q = 1`; for
    /// `f64` the shortest round-trip decimal.
    fn to_exact_string(&self) -> String {
        self.to_string()
    }
}

/// The arithmetic of a field, **without any comparison**: the bound of the evaluation code
/// (Warren's terms, weights, coordinates, gradients in [`crate::wachspress`]), so that the
/// compiler rejects a comparison there and an [`Interval`] never has to decide one.
///
/// Every [`Scalar`] is a `Field` (a blanket impl delegating to the `Scalar` methods, so the
/// operations are the very same ones, bit for bit). It is a separate trait rather than a
/// supertrait so that `use polardual::Scalar` alone keeps calling `add`, `mul`, … on
/// concrete types, as every existing caller does (a supertrait's methods need that trait
/// in scope). Do not import both traits where concrete types call these methods (the calls
/// would be ambiguous); generic code bounded by `Field` only needs `Field`.
///
/// The point of the trait, checked by the compiler (this does not build):
/// ```compile_fail
/// fn smaller<T: polardual::Field>(a: &T, b: &T) -> bool {
///     a < b
/// }
/// ```
pub trait Field: Clone + Debug + Send + Sync + 'static {
    /// The additive identity.
    fn zero() -> Self;
    /// The multiplicative identity.
    fn one() -> Self;
    /// `self + o`.
    fn add(&self, o: &Self) -> Self;
    /// `self - o`.
    fn sub(&self, o: &Self) -> Self;
    /// `self * o`.
    fn mul(&self, o: &Self) -> Self;
    /// `self / o` (callers that need a value exclude a zero divisor beforehand, exactly;
    /// an [`Interval`] divisor containing 0 gives [`Interval::ENTIRE`]).
    fn div(&self, o: &Self) -> Self;
    /// `-self`.
    fn neg(&self) -> Self;
    /// `self += o`.
    fn add_assign(&mut self, o: &Self);
    /// `self -= o`.
    fn sub_assign(&mut self, o: &Self);
    /// `self *= o`.
    fn mul_assign(&mut self, o: &Self);
    /// `self += a * b` (two roundings in the float types: no fused multiply-add).
    fn add_mul_assign(&mut self, a: &Self, b: &Self);
}

impl<T: Scalar> Field for T {
    #[inline]
    fn zero() -> Self {
        <T as Scalar>::zero()
    }
    #[inline]
    fn one() -> Self {
        <T as Scalar>::one()
    }
    #[inline]
    fn add(&self, o: &Self) -> Self {
        Scalar::add(self, o)
    }
    #[inline]
    fn sub(&self, o: &Self) -> Self {
        Scalar::sub(self, o)
    }
    #[inline]
    fn mul(&self, o: &Self) -> Self {
        Scalar::mul(self, o)
    }
    #[inline]
    fn div(&self, o: &Self) -> Self {
        Scalar::div(self, o)
    }
    #[inline]
    fn neg(&self) -> Self {
        Scalar::neg(self)
    }
    #[inline]
    fn add_assign(&mut self, o: &Self) {
        Scalar::add_assign(self, o)
    }
    #[inline]
    fn sub_assign(&mut self, o: &Self) {
        Scalar::sub_assign(self, o)
    }
    #[inline]
    fn mul_assign(&mut self, o: &Self) {
        Scalar::mul_assign(self, o)
    }
    #[inline]
    fn add_mul_assign(&mut self, a: &Self, b: &Self) {
        Scalar::add_mul_assign(self, a, b)
    }
}

/// A rational backend: a [`Scalar`] that is exact, totally ordered and hashable, with
/// access to its numerator and denominator as big integers of type [`ExactScalar::Int`].
pub trait ExactScalar: Scalar + Eq + Ord + Hash {
    /// The big-integer type of this backend.
    type Int: ExactInt;
    /// The integer `n` as a rational.
    fn from_int(n: &Self::Int) -> Self;
    /// The rational `n/d` in lowest terms.
    ///
    /// # Panics
    /// If `d` is zero.
    fn from_ints(n: &Self::Int, d: &Self::Int) -> Self;
    /// The numerator in lowest terms (carries the sign).
    fn numer(&self) -> Self::Int;
    /// The denominator in lowest terms (always positive).
    fn denom(&self) -> Self::Int;
    /// `true` if the denominator is 1.
    fn is_integer(&self) -> bool {
        self.denom() == Self::Int::one()
    }
    /// Numerator and denominator in lowest terms as `i128`s (the denominator positive),
    /// `None` if either does not fit.
    fn to_i128_ratio(&self) -> Option<(i128, i128)> {
        Some((self.numer().to_i128()?, self.denom().to_i128()?))
    }
    /// The sign (`true` when negative), the magnitude of the numerator and the
    /// denominator in lowest terms as `u128`s, `None` if either does not fit (the fast
    /// printer of [`crate::io::print`]; a backend may override it to avoid building its big
    /// integers).
    fn to_u128_parts(&self) -> Option<(bool, u128, u128)> {
        let (n, d) = self.to_i128_ratio()?;
        Some((n < 0, n.unsigned_abs(), d.unsigned_abs()))
    }
    /// The rational `n/d` in lowest terms from machine integers.
    ///
    /// # Panics
    /// If `d` is zero.
    fn from_i128_ratio(n: i128, d: i128) -> Self {
        Self::from_ints(&Self::Int::from_i128(n), &Self::Int::from_i128(d))
    }
}

/// A signed arbitrary-precision integer, as used by the exact polytope engine.
pub trait ExactInt: Clone + Eq + Ord + Hash + Debug + Display + Send + Sync + 'static {
    /// 0.
    fn zero() -> Self;
    /// 1.
    fn one() -> Self;
    /// A machine integer.
    fn from_i64(n: i64) -> Self;
    /// Parses an optionally signed decimal integer; `None` on anything else.
    fn parse_decimal(s: &str) -> Option<Self>;
    /// `self + o`.
    fn add(&self, o: &Self) -> Self;
    /// `self - o`.
    fn sub(&self, o: &Self) -> Self;
    /// `self * o`.
    fn mul(&self, o: &Self) -> Self;
    /// `-self`.
    fn neg(&self) -> Self;
    /// `self += a * b`.
    fn add_mul_assign(&mut self, a: &Self, b: &Self);
    /// `self -= a * b`.
    fn sub_mul_assign(&mut self, a: &Self, b: &Self);
    /// `self / o` when `o` divides `self` exactly (the result is unspecified otherwise).
    ///
    /// # Panics
    /// If `o` is zero.
    fn div_exact(&self, o: &Self) -> Self;
    /// The non-negative greatest common divisor (`gcd(0, 0) = 0`).
    fn gcd(&self, o: &Self) -> Self;
    /// The sign compared with zero.
    fn sign(&self) -> Ordering;
    /// `|self|`.
    fn abs(&self) -> Self {
        if self.sign() == Ordering::Less {
            self.neg()
        } else {
            self.clone()
        }
    }
    /// `self == 0`.
    fn is_zero(&self) -> bool {
        self.sign() == Ordering::Equal
    }
    /// The number of bits of `|self|` (0 for zero).
    fn bit_length(&self) -> u64;
    /// The nearest double (may be infinite for huge values).
    fn to_f64(&self) -> f64;
    /// The value as an `i128`, `None` if it does not fit (the machine-word route of the
    /// fast exact Wachspress evaluation). The default goes through the decimal string;
    /// backends override it.
    fn to_i128(&self) -> Option<i128> {
        if self.bit_length() > 127 {
            return None;
        }
        self.to_string().parse().ok()
    }
    /// An `i128` as a big integer. The default goes through the decimal string; backends
    /// override it.
    fn from_i128(n: i128) -> Self {
        Self::parse_decimal(&n.to_string()).expect("the decimal string of an i128")
    }
}

/// The double nearest to `±(m + δ)·2^e`, where `δ = 0` if `sticky` is false and
/// `0 < δ < 1` otherwise: IEEE 754 round-to-nearest, ties to even, with gradual underflow
/// and overflow to `±∞`. The sign is negative when `negative` is true (also for zero).
///
/// This is the backend-independent last step of a correctly rounded conversion to `f64`:
/// a backend reduces its value to a 64-bit head `m`, a binary exponent `e` and a sticky
/// bit (whether anything nonzero was cut off below the head). The head may have any
/// number of significant bits; when `sticky` is set it must have at least 55 (two more
/// than the 53 of a double) so that the discarded tail stays below the rounding bit.
/// Constant time.
pub(crate) fn nearest_f64(negative: bool, m: u64, e: i64, sticky: bool) -> f64 {
    debug_assert!(
        !sticky || m >= 1 << 54,
        "nearest_f64: sticky head needs 55 bits"
    );
    let signed = |x: f64| if negative { -x } else { x };
    if m == 0 {
        return signed(0.0);
    }
    // Normalize the head to exactly 64 significant bits: value = (q + δ')·2^e.
    let lz = m.leading_zeros();
    let q = m << lz;
    let e = e.saturating_sub(i64::from(lz));
    // The leading bit has weight 2^(e + 63).
    let top = e.saturating_add(63);
    if top > 1023 {
        return signed(f64::INFINITY);
    }
    if top < -1075 {
        // Below half the smallest subnormal 2^-1074 (ties at exactly 2^-1075 also go
        // to zero, which is even).
        return signed(0.0);
    }
    // Number of low bits of q to discard: keep 53 bits, or fewer for subnormals whose
    // last bit has weight 2^-1074.
    let s = std::cmp::max(11, -1074 - e) as u32; // 11..=65 here
    let q = u128::from(q);
    let kept = q >> s;
    let rest = q & ((1u128 << s) - 1);
    let half = 1u128 << (s - 1);
    let up = rest > half || (rest == half && (sticky || kept & 1 == 1));
    let mut kept = (kept + u128::from(up)) as u64; // ≤ 2^53
    let mut e2 = e + i64::from(s); // value = kept·2^e2
    if kept == 1 << 53 {
        kept >>= 1;
        e2 += 1;
    }
    let bits = if kept < 1 << 52 {
        // Subnormal (or zero after rounding down): e2 = -1074.
        kept
    } else {
        let biased = e2 + 52 + 1023;
        if biased >= 2047 {
            return signed(f64::INFINITY);
        }
        ((biased as u64) << 52) | (kept - (1 << 52))
    };
    signed(f64::from_bits(bits))
}

/// Divides an integer vector by the gcd of its entries, making it primitive (the zero
/// vector is left unchanged). Returns the gcd that was divided out.
pub fn make_primitive<I: ExactInt>(v: &mut [I]) -> I {
    let mut g = I::zero();
    for x in v.iter() {
        if !x.is_zero() {
            g = g.gcd(x);
            if g == I::one() {
                return g;
            }
        }
    }
    if !g.is_zero() && g != I::one() {
        for x in v.iter_mut() {
            *x = x.div_exact(&g);
        }
    }
    g
}

/// Clears denominators: returns the primitive integer vector that is a positive multiple
/// of the rational vector `v`.
pub fn primitive_integer_vector<Q: ExactScalar>(v: &[Q]) -> Vec<Q::Int> {
    // lcm of denominators
    let mut l = Q::Int::one();
    for x in v {
        let d = x.denom();
        if d != Q::Int::one() {
            let g = l.gcd(&d);
            l = l.mul(&d.div_exact(&g));
        }
    }
    let mut out: Vec<Q::Int> = v
        .iter()
        .map(|x| x.numer().mul(&l.div_exact(&x.denom())))
        .collect();
    make_primitive(&mut out);
    out
}

#[cfg(test)]
mod tests;
