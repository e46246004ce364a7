//! [`WideF64`]: a double with an unbounded exponent, the evaluation type of the `f64` path of
//! [`crate::wachspress`].
//!
//! A value is `m · 2^e` with `1 ≤ |m| < 2` (or `m = 0`), `m` an `f64` and `e` an `i64`. Every
//! operation rounds its result to 53 bits exactly as IEEE 754 double arithmetic (round to
//! nearest, ties to even) would, but the exponent never overflows or underflows: products,
//! quotients and sums of any magnitude keep their full relative accuracy. Only the final
//! [`Scalar::to_f64`] is subject to the range of `f64` (gradual underflow, overflow to `±∞`).

use super::{nearest_f64, ExactInt, ExactScalar, Scalar};
use std::cmp::Ordering;
use std::fmt;

/// `m · 2^e` with `1 ≤ |m| < 2`, or zero (`m = ±0`, `e = 0`); NaN or `±∞` in `m` only
/// after a division by zero (which generic code excludes).
#[derive(Clone, Copy, Debug)]
pub struct WideF64 {
    m: f64,
    e: i64,
}

/// The exponent field of a double's bit pattern.
fn biased_exponent(x: f64) -> i64 {
    ((x.to_bits() >> 52) & 0x7ff) as i64
}

impl WideF64 {
    /// `x · 2^e`, normalized. Constant time.
    fn new(x: f64, e: i64) -> Self {
        if x == 0.0 || !x.is_finite() {
            return WideF64 { m: x, e: 0 };
        }
        // a subnormal is scaled into the normal range first (exactly)
        let (x, e) = if x.is_normal() {
            (x, e)
        } else {
            (x * f64::from_bits((1023 + 64) << 52), e.saturating_sub(64))
        };
        let k = biased_exponent(x) - 1023;
        let m = f64::from_bits((x.to_bits() & !(0x7ff << 52)) | (1023 << 52));
        WideF64 {
            m,
            e: e.saturating_add(k),
        }
    }

    /// The binary exponent `e` of `m · 2^e` (0 for zero): `2^e ≤ |self| < 2^(e+1)`.
    pub fn exponent(&self) -> i64 {
        self.e
    }

    /// `self · 2^k`, exactly.
    #[cfg(test)]
    pub fn scale_pow2(&self, k: i64) -> Self {
        if self.m == 0.0 || !self.m.is_finite() {
            *self
        } else {
            WideF64 {
                m: self.m,
                e: self.e.saturating_add(k),
            }
        }
    }
}

impl PartialEq for WideF64 {
    fn eq(&self, o: &Self) -> bool {
        self.m == o.m && (self.m == 0.0 || self.e == o.e)
    }
}

impl PartialOrd for WideF64 {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        if self.m.is_nan() || o.m.is_nan() {
            return None;
        }
        let sign = |x: f64| {
            if x > 0.0 {
                1
            } else if x < 0.0 {
                -1
            } else {
                0
            }
        };
        let (s, t) = (sign(self.m), sign(o.m));
        if s != t || s == 0 || !self.m.is_finite() || !o.m.is_finite() {
            return self
                .m
                .partial_cmp(&o.m)
                .map(|c| if s == t { c } else { s.cmp(&t) });
        }
        // same sign, both non-zero and finite: the exponent decides, then the mantissa
        let c = self.e.cmp(&o.e).then(self.m.abs().total_cmp(&o.m.abs()));
        Some(if s > 0 { c } else { c.reverse() })
    }
}

impl fmt::Display for WideF64 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.to_f64();
        if self.m.is_finite() && self.m != 0.0 && !x.is_normal() {
            write!(f, "{}·2^{}", self.m, self.e)
        } else {
            write!(f, "{x}")
        }
    }
}

/// `2^k` as a big integer (`k ≥ 0`), by repeated squaring.
fn pow2<I: ExactInt>(mut k: u64) -> I {
    let mut r = I::one();
    let mut b = I::from_i64(2);
    while k > 0 {
        if k & 1 == 1 {
            r = r.mul(&b);
        }
        k >>= 1;
        if k > 0 {
            b = b.mul(&b);
        }
    }
    r
}

impl Scalar for WideF64 {
    const EXACT: bool = false;
    const NAME: &'static str = "wide-f64";

    fn zero() -> Self {
        WideF64 { m: 0.0, e: 0 }
    }
    fn one() -> Self {
        WideF64 { m: 1.0, e: 0 }
    }
    fn from_i64(n: i64) -> Self {
        WideF64::new(n as f64, 0)
    }
    fn from_ratio(p: i64, q: i64) -> Self {
        assert!(q != 0, "from_ratio: zero denominator");
        Self::from_i64(p).div(&Self::from_i64(q))
    }
    fn from_f64(x: f64) -> Option<Self> {
        x.is_finite().then(|| WideF64::new(x, 0))
    }
    /// The nearest double: gradual underflow and overflow to `±∞` as IEEE 754.
    fn to_f64(&self) -> f64 {
        if self.m == 0.0 || !self.m.is_finite() {
            return self.m;
        }
        if (-1022..=1023).contains(&self.e) {
            // exact: the mantissa has 53 bits and the exponent is in the normal range
            return f64::from_bits(
                (self.m.to_bits() & !(0x7ff << 52)) | (((self.e + 1023) as u64) << 52),
            );
        }
        // m = (2^52 + frac) · 2^-52
        let frac = self.m.abs().to_bits() & ((1 << 52) - 1);
        nearest_f64(
            self.m < 0.0,
            (1 << 52) | frac,
            self.e.saturating_sub(52),
            false,
        )
    }
    fn from_decimal_ratio(numer: &str, denom: &str) -> Option<Self> {
        let q = crate::Rational::from_decimal_ratio(numer, denom)?;
        Some(Self::from_exact(&q))
    }
    fn add(&self, o: &Self) -> Self {
        if o.m == 0.0 {
            return *self;
        }
        if self.m == 0.0 {
            return *o;
        }
        if !self.m.is_finite() || !o.m.is_finite() {
            return WideF64::new(self.m + o.m, 0);
        }
        let (big, small) = if self.e >= o.e { (self, o) } else { (o, self) };
        let gap = big.e - small.e;
        if gap > 60 {
            // |small| < 2^-59 |big|: below half an ulp of big, so the rounded sum is big
            return *big;
        }
        // small.m · 2^-gap is ≥ 2^-60 in magnitude: normal, so the scaling is exact, and the
        // sum is rounded once
        let scale = f64::from_bits(((1023 - gap) as u64) << 52); // 2^-gap, 0 ≤ gap ≤ 60
        WideF64::new(big.m + small.m * scale, big.e)
    }
    fn sub(&self, o: &Self) -> Self {
        self.add(&o.neg())
    }
    fn mul(&self, o: &Self) -> Self {
        // 1 ≤ |m1 m2| < 4: rounded once, no range issue
        WideF64::new(self.m * o.m, self.e.saturating_add(o.e))
    }
    fn div(&self, o: &Self) -> Self {
        // 1/2 < |m1/m2| < 2
        WideF64::new(self.m / o.m, self.e.saturating_sub(o.e))
    }
    fn neg(&self) -> Self {
        WideF64 {
            m: -self.m,
            e: self.e,
        }
    }
    /// The correctly rounded value of an exact rational, whatever its magnitude.
    fn from_exact<Q: ExactScalar>(q: &Q) -> Self {
        let n = q.numer();
        let d = q.denom();
        if n.bit_length() <= 53 && d.bit_length() <= 53 {
            // both exact as doubles: one IEEE division is correctly rounded (the common
            // case, and much cheaper than rounding the rational)
            return WideF64::new(n.to_f64() / d.to_f64(), 0);
        }
        let x = q.to_f64();
        if x.is_normal() || x == 0.0 && q.is_zero() {
            return WideF64::new(x, 0);
        }
        // out of the normal range of f64: scale by an exact power of two first
        let e = n.bit_length() as i64 - d.bit_length() as i64; // 2^(e−1) < |q| < 2^(e+1)
        let scaled = if e >= 0 {
            Q::from_ints(&n, &d.mul(&pow2(e as u64)))
        } else {
            Q::from_ints(&n.mul(&pow2(e.unsigned_abs())), &d)
        };
        // |scaled| ∈ (1/2, 2): correctly rounded and normal
        WideF64::new(scaled.to_f64(), e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Rational;

    fn w(x: f64) -> WideF64 {
        WideF64::from_f64(x).unwrap()
    }

    #[test]
    fn agrees_with_f64_in_range() {
        // provenance: IEEE 754 double arithmetic on the same operands
        let xs = [1.0, -3.5, 0.1, 1e300, -1e-300, 7.0 / 3.0, 2f64.powi(-1070)];
        for &a in &xs {
            assert_eq!(w(a).to_f64(), a);
            for &b in &xs {
                assert_eq!(w(a).add(&w(b)).to_f64(), a + b, "{a} + {b}");
                assert_eq!(w(a).sub(&w(b)).to_f64(), a - b, "{a} - {b}");
                let p = a * b;
                if p.is_normal() {
                    assert_eq!(w(a).mul(&w(b)).to_f64(), p, "{a} * {b}");
                }
                let q = a / b;
                if q.is_normal() {
                    assert_eq!(w(a).div(&w(b)).to_f64(), q, "{a} / {b}");
                }
                assert_eq!(w(a).partial_cmp(&w(b)), a.partial_cmp(&b), "{a} vs {b}");
            }
        }
    }

    #[test]
    fn no_overflow_or_underflow_inside() {
        // (1e300)^4 / (1e300)^4 = 1 and (1e-300)^4 · (1e300)^4 = 1 up to rounding; in f64 the
        // first is inf/inf = NaN, the second 0 · inf = NaN
        let big = w(1e300);
        let small = w(1e-300);
        let b4 = big.mul(&big).mul(&big).mul(&big);
        let s4 = small.mul(&small).mul(&small).mul(&small);
        assert!((b4.div(&b4).to_f64() - 1.0).abs() == 0.0);
        assert!((s4.mul(&b4).to_f64() - 1.0).abs() < 1e-15);
        assert!(b4.to_f64().is_infinite());
        assert_eq!(s4.to_f64(), 0.0);
        // 10^1200 exactly from a rational, back to 10^1200 · 10^-1200 = 1
        let ten = Rational::from_i64(10);
        let mut q = Rational::one();
        for _ in 0..1200 {
            q = q.mul(&ten);
        }
        let x = WideF64::from_exact(&q);
        let y = WideF64::from_exact(&q.recip());
        assert!((x.mul(&y).to_f64() - 1.0).abs() < 1e-15);
        // 2^-1074 is the smallest subnormal; 2^-1075 rounds to 0 (tie to even)
        assert_eq!(w(1.0).scale_pow2(-1074).to_f64(), f64::from_bits(1));
        assert_eq!(w(1.0).scale_pow2(-1075).to_f64(), 0.0);
        assert_eq!(w(1.0).scale_pow2(1023).to_f64(), 2f64.powi(1023));
        assert_eq!(w(1.0).scale_pow2(1024).to_f64(), f64::INFINITY);
    }

    #[test]
    fn from_exact_is_correctly_rounded() {
        // 1/3 · 2^-2000: the mantissa of 1/3, exponent −2002 (1/3 = 1.333… · 2^-2)
        let mut q = Rational::from_ratio(1, 3);
        for _ in 0..2000 {
            q = q.div(&Rational::from_i64(2));
        }
        let x = WideF64::from_exact(&q);
        assert_eq!(x.exponent(), -2002);
        assert_eq!(x.scale_pow2(2000).to_f64(), 1.0 / 3.0);
        assert_eq!(WideF64::from_exact(&Rational::zero()), WideF64::zero());
        // the small-integer fast path and the general path agree with the rational's own
        // correctly rounded conversion
        for (p, d) in [
            (1, 3),
            (-2, 7),
            (1 << 53, 3),
            ((1 << 53) + 1, 1),
            (-5, 1 << 60),
        ] {
            let q = Rational::from_ratio(p, d);
            assert_eq!(WideF64::from_exact(&q).to_f64(), q.to_f64(), "{p}/{d}");
        }
    }
}
