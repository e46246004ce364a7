//! `malachite_q::Rational` and `malachite_nz::integer::Integer` (feature `malachite`).

use super::{ExactInt, ExactScalar, Scalar};
use malachite_base::num::arithmetic::traits::{
    AddMulAssign, DivExact, Gcd, Sign, SubMulAssign, UnsignedAbs,
};
use malachite_base::num::basic::traits::{One, Zero};
use malachite_base::num::conversion::traits::RoundingFrom;
use malachite_base::num::logic::traits::SignificantBits;
use malachite_base::rounding_modes::RoundingMode;
use malachite_nz::integer::Integer;
use malachite_nz::platform::SignedLimb;
use malachite_q::Rational;
use std::cmp::Ordering;
use std::str::FromStr;

impl Scalar for Rational {
    const EXACT: bool = true;
    const NAME: &'static str = "malachite";

    fn zero() -> Self {
        <Rational as Zero>::ZERO
    }
    fn one() -> Self {
        <Rational as One>::ONE
    }
    fn from_i64(n: i64) -> Self {
        Rational::from(n)
    }
    /// Word-sized parts by malachite's `const_from_signeds` (a word gcd, no `Natural`
    /// arithmetic: 39 ns instead of 69 ns per value here), else `from_signeds`.
    fn from_ratio(p: i64, q: i64) -> Self {
        assert!(q != 0, "from_ratio: zero denominator");
        match (SignedLimb::try_from(p), SignedLimb::try_from(q)) {
            (Ok(p), Ok(q)) => Rational::const_from_signeds(p, q),
            _ => Rational::from_signeds(p, q),
        }
    }
    fn from_f64(x: f64) -> Option<Self> {
        Rational::try_from(x).ok()
    }
    /// A numerator and a denominator below `2^53` are exact doubles, and their IEEE
    /// quotient is the correctly rounded value (nearest, ties to even, as malachite's
    /// `rounding_from`, which takes ~80 ns per value here and is the route otherwise).
    fn to_f64(&self) -> f64 {
        const EXACT: u64 = 1 << 53;
        if let (Ok(n), Ok(d)) = (
            u64::try_from(self.numerator_ref()),
            u64::try_from(self.denominator_ref()),
        ) {
            if n <= EXACT && d <= EXACT {
                let q = n as f64 / d as f64;
                return if *self < 0u32 { -q } else { q };
            }
        }
        f64::rounding_from(self, RoundingMode::Nearest).0
    }
    fn from_decimal_ratio(numer: &str, denom: &str) -> Option<Self> {
        // The sign belongs to the numerator: a denominator such as "-4" is rejected.
        if denom.starts_with('-') {
            return None;
        }
        let n = <Integer as ExactInt>::parse_decimal(numer)?;
        let d = <Integer as ExactInt>::parse_decimal(denom)?;
        if ExactInt::is_zero(&d) {
            return None;
        }
        Some(Rational::from_integers(n, d))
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
        Sign::sign(self) == Ordering::Equal
    }
    fn sign(&self) -> Ordering {
        Sign::sign(self)
    }
}

impl ExactScalar for Rational {
    type Int = Integer;
    fn from_int(n: &Integer) -> Self {
        Rational::from(n)
    }
    fn from_ints(n: &Integer, d: &Integer) -> Self {
        assert!(!ExactInt::is_zero(d), "from_ints: zero denominator");
        Rational::from_integers_ref(n, d)
    }
    fn numer(&self) -> Integer {
        Integer::from_sign_and_abs_ref(*self >= 0u32, self.numerator_ref())
    }
    fn denom(&self) -> Integer {
        Integer::from(self.denominator_ref())
    }
    fn is_integer(&self) -> bool {
        *self.denominator_ref() == 1u32
    }
    fn to_i128_ratio(&self) -> Option<(i128, i128)> {
        let n = i128::try_from(u128::try_from(self.numerator_ref()).ok()?).ok()?;
        let d = i128::try_from(u128::try_from(self.denominator_ref()).ok()?).ok()?;
        Some((if *self < 0u32 { -n } else { n }, d))
    }
    fn to_u128_parts(&self) -> Option<(bool, u128, u128)> {
        let n = u128::try_from(self.numerator_ref()).ok()?;
        let d = u128::try_from(self.denominator_ref()).ok()?;
        Some((*self < 0u32, n, d))
    }
    fn from_i128_ratio(n: i128, d: i128) -> Self {
        assert!(d != 0, "from_i128_ratio: zero denominator");
        // machine words straight to naturals (the common case of the integer routes), not
        // through signed big integers
        match (
            u64::try_from(n.unsigned_abs()),
            u64::try_from(d.unsigned_abs()),
        ) {
            (Ok(a), Ok(b)) => Rational::from_sign_and_unsigneds((n < 0) == (d < 0), a, b),
            _ => Rational::from_signeds(n, d),
        }
    }
}

impl ExactInt for Integer {
    fn zero() -> Self {
        <Integer as Zero>::ZERO
    }
    fn one() -> Self {
        <Integer as One>::ONE
    }
    fn from_i64(n: i64) -> Self {
        Integer::from(n)
    }
    fn parse_decimal(s: &str) -> Option<Self> {
        let digits = s.strip_prefix('-').unwrap_or(s);
        if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
            return None;
        }
        Integer::from_str(s).ok()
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
        AddMulAssign::add_mul_assign(self, a, b);
    }
    fn sub_mul_assign(&mut self, a: &Self, b: &Self) {
        SubMulAssign::sub_mul_assign(self, a, b);
    }
    fn div_exact(&self, o: &Self) -> Self {
        assert!(!ExactInt::is_zero(o), "div_exact: division by zero");
        DivExact::div_exact(self, o)
    }
    fn gcd(&self, o: &Self) -> Self {
        Integer::from(Gcd::gcd(self.unsigned_abs(), o.unsigned_abs()))
    }
    fn sign(&self) -> Ordering {
        Sign::sign(self)
    }
    fn bit_length(&self) -> u64 {
        self.significant_bits()
    }
    /// `i64` values by the cast (round to nearest, ties to even, as malachite's
    /// `rounding_from`, the route for larger ones).
    fn to_f64(&self) -> f64 {
        match i64::try_from(self) {
            Ok(v) => v as f64,
            Err(_) => f64::rounding_from(self, RoundingMode::Nearest).0,
        }
    }
    fn to_i128(&self) -> Option<i128> {
        i128::try_from(self).ok()
    }
    fn from_i128(n: i128) -> Self {
        Integer::from(n)
    }
}

#[cfg(test)]
mod tests {
    use super::{ExactInt, Integer, Rational, RoundingFrom, RoundingMode, Scalar};

    /// The word-sized fast paths of `from_ratio`, `Rational::to_f64` and `Integer::to_f64`
    /// against malachite's general routes (`from_signeds`, `rounding_from` to nearest), on
    /// the extremes and around `2^53` (where the exact-double shortcut stops) and `2^63`.
    #[test]
    fn word_fast_paths_are_the_general_routes() {
        let mut vals: Vec<i64> = vec![0, 1, -1, 2, 3, 64, -64, i64::MAX, i64::MIN, i64::MIN + 1];
        for k in [52u32, 53, 54, 62] {
            let p = 1i64 << k;
            vals.extend([p - 1, p, p + 1, -(p - 1), -p, -(p + 1)]);
        }
        let mut s: u64 = 5;
        for _ in 0..2000 {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            vals.push((s as i64) >> (s % 64));
        }
        for (i, &p) in vals.iter().enumerate() {
            for &q in vals.iter().skip(i % 7).step_by(37) {
                if q == 0 {
                    continue;
                }
                let fast = <Rational as Scalar>::from_ratio(p, q);
                assert_eq!(fast, Rational::from_signeds(p, q), "{p}/{q}");
                let nearest = f64::rounding_from(&fast, RoundingMode::Nearest).0;
                assert_eq!(
                    Scalar::to_f64(&fast).to_bits(),
                    nearest.to_bits(),
                    "{p}/{q}"
                );
            }
            let n = Integer::from(p);
            let nearest = f64::rounding_from(&n, RoundingMode::Nearest).0;
            assert_eq!(ExactInt::to_f64(&n).to_bits(), nearest.to_bits(), "{p}");
        }
    }
}
