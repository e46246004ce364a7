//! `f64` as a [`Scalar`]: the same generic code, evaluated in floating point.

use super::{ExactScalar, Scalar};

impl Scalar for f64 {
    const EXACT: bool = false;
    const NAME: &'static str = "f64";

    fn zero() -> Self {
        0.0
    }
    fn one() -> Self {
        1.0
    }
    fn from_i64(n: i64) -> Self {
        n as f64
    }
    fn from_ratio(p: i64, q: i64) -> Self {
        assert!(q != 0, "from_ratio: zero denominator");
        p as f64 / q as f64
    }
    fn from_f64(x: f64) -> Option<Self> {
        x.is_finite().then_some(x)
    }
    fn to_f64(&self) -> f64 {
        *self
    }
    fn from_decimal_ratio(numer: &str, denom: &str) -> Option<Self> {
        let ok = |s: &str, signed: bool| {
            let t = if signed {
                s.strip_prefix('-').unwrap_or(s)
            } else {
                s
            };
            !t.is_empty() && t.bytes().all(|b| b.is_ascii_digit())
        };
        if !ok(numer, true) || !ok(denom, false) {
            return None;
        }
        let n: f64 = numer.parse().ok()?;
        let d: f64 = denom.parse().ok()?;
        if d == 0.0 {
            return None;
        }
        let r = n / d;
        r.is_finite().then_some(r)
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
    fn add_mul_assign(&mut self, a: &Self, b: &Self) {
        *self += a * b;
    }
    fn abs(&self) -> Self {
        f64::abs(*self)
    }
    /// The correctly rounded double of an exact value; `±∞` beyond the range (the default
    /// method would go through `from_f64`, which rejects infinities, and give 0).
    fn from_exact<Q: ExactScalar>(q: &Q) -> Self {
        q.to_f64()
    }
}
