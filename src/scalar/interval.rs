//! [`Interval`]: a closed interval `[lo, hi]` of reals with `f64` bounds, rounded outward,
//! the scalar of the certified float evaluation (`Wachspress::coordinates_interval`).
//!
//! Every operation computes each bound in round-to-nearest and then moves it one `f64`
//! outward (`f64::next_down` for `lo`, `f64::next_up` for `hi`), except where the bound is
//! known to be exact (a product or quotient with a zero operand, a sum with a zero
//! operand). A round-to-nearest result is within half a unit in the last place of the exact
//! value, so the neighbour one step outward is a valid bound, also when the result
//! underflows (the error is then below half the smallest subnormal) or overflows (an exact
//! value beyond `f64::MAX` rounds to `±∞`, and `next_down(+∞) = f64::MAX` is still below it).
//!
//! **Inclusion.** For `x ∈ X`, `y ∈ Y` the exact `x ∘ y` lies in `X ∘ Y`. And because
//! rounding to nearest is monotone, so does the round-to-nearest double of `x ∘ y` (and its
//! 53-bit rounding with an unbounded exponent, [`super::WideF64`]): a float computation that
//! performs the same operations in the same order on data inside the input enclosures stays
//! inside every intermediate enclosure (proofs/ has the argument in full).
//!
//! Invariants: `lo ≤ hi`, no bound is NaN, `lo < +∞` and `hi > −∞` (an unbounded side is
//! `±∞`). Products of bounds take `0 · ∞ = 0` (a bound is a limit of reals, not a
//! number). Division by an interval containing 0 gives the whole line
//! ([`Interval::ENTIRE`]): an honest "undefined", never a NaN and never a panic.
//!
//! Why not a crate: `inari` needs a nightly toolchain in most releases and a Haswell
//! `target-cpu` in all of them; the two-step rounding here needs neither, and no FMA (a
//! software `mul_add` without `target-feature=+fma` would cost more than it saves).
//!
//! Ordering: [`Interval`] implements [`Scalar`] so that the crate's reporting code can carry
//! it, with `partial_cmp` answering only when the order is certain (disjoint intervals, or
//! two equal points) and `==` meaning "certainly equal" (two equal points). The evaluation
//! code itself is bounded by [`super::Field`], which has no comparison at all.

use super::{ExactScalar, Scalar};
use std::cmp::Ordering;
use std::fmt;

/// A closed interval `[lo, hi]` with `f64` bounds, every operation rounded outward (see the
/// module documentation). `Copy`, 16 bytes.
#[derive(Clone, Copy, Debug)]
pub struct Interval {
    lo: f64,
    hi: f64,
}

/// `x · y` for bounds, with `0 · ±∞ = 0`, rounded down (exact when an operand is 0).
#[inline]
fn mul_down(x: f64, y: f64) -> f64 {
    if x == 0.0 || y == 0.0 {
        0.0
    } else {
        (x * y).next_down()
    }
}

/// `x · y` for bounds, with `0 · ±∞ = 0`, rounded up (exact when an operand is 0).
#[inline]
fn mul_up(x: f64, y: f64) -> f64 {
    if x == 0.0 || y == 0.0 {
        0.0
    } else {
        (x * y).next_up()
    }
}

/// `x / y` for bounds, rounded down (exact when `x` is 0). Callers never pass `y = 0`
/// or two infinities (see [`Interval::div`]), so the quotient is never NaN.
#[inline]
fn div_down(x: f64, y: f64) -> f64 {
    if x == 0.0 {
        0.0
    } else {
        (x / y).next_down()
    }
}

/// `x / y` for bounds, rounded up (see [`div_down`]).
#[inline]
fn div_up(x: f64, y: f64) -> f64 {
    if x == 0.0 {
        0.0
    } else {
        (x / y).next_up()
    }
}

impl Interval {
    /// The whole real line `[−∞, +∞]`: the result of a division by an interval containing 0.
    pub const ENTIRE: Interval = Interval {
        lo: f64::NEG_INFINITY,
        hi: f64::INFINITY,
    };

    /// `[lo, hi]`, `None` unless `lo ≤ hi`, neither is NaN, `lo < +∞` and `hi > −∞`.
    pub fn new(lo: f64, hi: f64) -> Option<Interval> {
        (lo <= hi && lo < f64::INFINITY && hi > f64::NEG_INFINITY).then_some(Interval { lo, hi })
    }

    /// The point interval `[x, x]` of a finite double, `None` for NaN and infinities.
    pub fn point(x: f64) -> Option<Interval> {
        x.is_finite().then_some(Interval { lo: x, hi: x })
    }

    /// `[next_down(x), next_up(x)]`: the enclosure of every real that rounds to nearest to
    /// the finite double `x` (e.g. a correctly rounded slack). `None` for NaN and infinities.
    pub fn around(x: f64) -> Option<Interval> {
        x.is_finite().then(|| Interval {
            lo: x.next_down(),
            hi: x.next_up(),
        })
    }

    /// The tightest enclosure of an exact rational: `[x, x]` if it is the double `x`, else
    /// the two consecutive doubles around it (`[f64::MAX, +∞]` beyond the range). Cost:
    /// one correctly rounded conversion and one exact comparison.
    pub fn enclose<Q: ExactScalar>(q: &Q) -> Interval {
        let x = q.to_f64();
        if x == f64::INFINITY {
            return Interval {
                lo: f64::MAX,
                hi: x,
            };
        }
        if x == f64::NEG_INFINITY {
            return Interval {
                lo: x,
                hi: -f64::MAX,
            };
        }
        // finite: x is exactly a rational
        let back = Q::from_f64(x).expect("a finite double is a rational");
        match back.cmp(q) {
            Ordering::Equal => Interval { lo: x, hi: x },
            Ordering::Less => Interval {
                lo: x,
                hi: x.next_up(),
            },
            Ordering::Greater => Interval {
                lo: x.next_down(),
                hi: x,
            },
        }
    }

    /// The lower bound (`−∞` if unbounded below).
    pub fn lo(&self) -> f64 {
        self.lo
    }

    /// The upper bound (`+∞` if unbounded above).
    pub fn hi(&self) -> f64 {
        self.hi
    }

    /// `true` if both bounds are finite.
    pub fn is_bounded(&self) -> bool {
        self.lo.is_finite() && self.hi.is_finite()
    }

    /// `hi − lo`, rounded up (`+∞` when unbounded).
    pub fn width(&self) -> f64 {
        let w = self.hi - self.lo;
        if w == 0.0 {
            0.0
        } else {
            w.next_up()
        }
    }

    /// `max(|lo|, |hi|)`, the largest magnitude in the interval.
    pub fn magnitude(&self) -> f64 {
        self.lo.abs().max(self.hi.abs())
    }

    /// The midpoint, rounded to nearest (a double in `[lo, hi]`); `±∞` when unbounded on
    /// one side only, NaN for [`Interval::ENTIRE`].
    pub fn mid(&self) -> f64 {
        if self.lo == self.hi {
            return self.lo;
        }
        if !self.is_bounded() {
            return self.lo + self.hi;
        }
        // lo/2 + hi/2 cannot overflow; clamp against the rounding of halves near 0
        (self.lo / 2.0 + self.hi / 2.0).clamp(self.lo, self.hi)
    }

    /// `true` if the double `x` lies in `[lo, hi]`.
    pub fn contains(&self, x: f64) -> bool {
        self.lo <= x && x <= self.hi
    }

    /// `true` if the exact rational `q` lies in `[lo, hi]` (exact comparisons).
    pub fn contains_exact<Q: ExactScalar>(&self, q: &Q) -> bool {
        let above_lo = !self.lo.is_finite()
            || Q::from_f64(self.lo).is_some_and(|l| l.cmp(q) != Ordering::Greater);
        let below_hi = !self.hi.is_finite()
            || Q::from_f64(self.hi).is_some_and(|h| h.cmp(q) != Ordering::Less);
        above_lo && below_hi
    }

    /// `true` if `0 ∈ [lo, hi]`.
    pub fn contains_zero(&self) -> bool {
        self.lo <= 0.0 && 0.0 <= self.hi
    }

    /// `true` if both intervals have the same bounds (set equality; `==` is "certainly
    /// equal as numbers", see the module documentation).
    pub fn same_bounds(&self, o: &Interval) -> bool {
        self.lo == o.lo && self.hi == o.hi
    }

    /// The sign when it is certain: `Greater` if `lo > 0`, `Less` if `hi < 0`, `Equal` for
    /// `[0, 0]`, `None` when the interval contains 0 and another number.
    pub fn certain_sign(&self) -> Option<Ordering> {
        if self.lo > 0.0 {
            Some(Ordering::Greater)
        } else if self.hi < 0.0 {
            Some(Ordering::Less)
        } else if self.lo == 0.0 && self.hi == 0.0 {
            Some(Ordering::Equal)
        } else {
            None
        }
    }

    /// The smallest interval containing both.
    pub fn hull(&self, o: &Interval) -> Interval {
        Interval {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }
}

impl PartialEq for Interval {
    /// Certainly equal: both are the same point `[x, x]`. Two equal wide intervals are
    /// **not** `==` (their numbers may differ); use [`Interval::same_bounds`] for sets.
    fn eq(&self, o: &Self) -> bool {
        self.lo == self.hi && o.lo == o.hi && self.lo == o.lo
    }
}

impl PartialOrd for Interval {
    /// The order when certain: `Less` if `self.hi < o.lo`, `Greater` if `self.lo > o.hi`,
    /// `Equal` for the same point; `None` when the intervals overlap otherwise.
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        if self.hi < o.lo {
            Some(Ordering::Less)
        } else if self.lo > o.hi {
            Some(Ordering::Greater)
        } else if self == o {
            Some(Ordering::Equal)
        } else {
            None
        }
    }
}

impl fmt::Display for Interval {
    /// `[lo, hi]`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}, {}]", self.lo, self.hi)
    }
}

impl Scalar for Interval {
    const EXACT: bool = false;
    const NAME: &'static str = "interval";

    fn zero() -> Self {
        Interval { lo: 0.0, hi: 0.0 }
    }
    fn one() -> Self {
        Interval { lo: 1.0, hi: 1.0 }
    }
    /// The tightest enclosure (a point up to `2^53`).
    fn from_i64(n: i64) -> Self {
        let x = n as f64;
        // x is an integer of magnitude ≤ 2^63, exactly an i128
        match (x as i128).cmp(&i128::from(n)) {
            Ordering::Equal => Interval { lo: x, hi: x },
            Ordering::Less => Interval {
                lo: x,
                hi: x.next_up(),
            },
            Ordering::Greater => Interval {
                lo: x.next_down(),
                hi: x,
            },
        }
    }
    /// The tightest enclosure of `p/q`.
    ///
    /// # Panics
    /// If `q == 0`.
    fn from_ratio(p: i64, q: i64) -> Self {
        assert!(q != 0, "from_ratio: zero denominator");
        Interval::enclose(&crate::Rational::from_ratio(p, q))
    }
    /// The point `[x, x]`; `None` for NaN and infinities.
    fn from_f64(x: f64) -> Option<Self> {
        Interval::point(x)
    }
    /// The midpoint ([`Interval::mid`]).
    fn to_f64(&self) -> f64 {
        self.mid()
    }
    /// The tightest enclosure of `numer/denom`.
    fn from_decimal_ratio(numer: &str, denom: &str) -> Option<Self> {
        let q = crate::Rational::from_decimal_ratio(numer, denom)?;
        Some(Interval::enclose(&q))
    }
    fn add(&self, o: &Self) -> Self {
        // a zero bound makes the sum exact (and keeps `[0, 0] + y = y`)
        let lo = if o.lo == 0.0 {
            self.lo
        } else if self.lo == 0.0 {
            o.lo
        } else {
            (self.lo + o.lo).next_down()
        };
        let hi = if o.hi == 0.0 {
            self.hi
        } else if self.hi == 0.0 {
            o.hi
        } else {
            (self.hi + o.hi).next_up()
        };
        Interval { lo, hi }
    }
    fn sub(&self, o: &Self) -> Self {
        self.add(&o.neg())
    }
    fn mul(&self, o: &Self) -> Self {
        let (a, b) = (self, o);
        if a.lo >= 0.0 && b.lo >= 0.0 {
            // both non-negative (every product on the interior of a polytope)
            return Interval {
                lo: mul_down(a.lo, b.lo),
                hi: mul_up(a.hi, b.hi),
            };
        }
        if a.lo == a.hi && b.lo == b.hi {
            let (x, y) = (a.lo, b.lo);
            return Interval {
                lo: mul_down(x, y),
                hi: mul_up(x, y),
            };
        }
        let lo = mul_down(a.lo, b.lo)
            .min(mul_down(a.lo, b.hi))
            .min(mul_down(a.hi, b.lo))
            .min(mul_down(a.hi, b.hi));
        let hi = mul_up(a.lo, b.lo)
            .max(mul_up(a.lo, b.hi))
            .max(mul_up(a.hi, b.lo))
            .max(mul_up(a.hi, b.hi));
        Interval { lo, hi }
    }
    /// `self / o`; [`Interval::ENTIRE`] when `o` contains 0 (never a panic or a NaN).
    /// With `o > 0`, each bound divides a finite numerator or by a finite denominator
    /// (`a.lo ≥ 0` is finite, `o.lo < +∞`, `a.hi ≤ 0` is finite), and never by 0.
    fn div(&self, o: &Self) -> Self {
        let (a, b) = (self, o);
        if b.lo > 0.0 {
            if a.lo >= 0.0 {
                Interval {
                    lo: div_down(a.lo, b.hi),
                    hi: div_up(a.hi, b.lo),
                }
            } else if a.hi <= 0.0 {
                Interval {
                    lo: div_down(a.lo, b.lo),
                    hi: div_up(a.hi, b.hi),
                }
            } else {
                Interval {
                    lo: div_down(a.lo, b.lo),
                    hi: div_up(a.hi, b.lo),
                }
            }
        } else if b.hi < 0.0 {
            a.neg().div(&b.neg())
        } else {
            Interval::ENTIRE
        }
    }
    fn neg(&self) -> Self {
        Interval {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
    /// `[0, 0]` exactly.
    fn is_zero(&self) -> bool {
        self.lo == 0.0 && self.hi == 0.0
    }
    /// The certain sign ([`Interval::certain_sign`]); an interval that contains 0 and
    /// another number reports `Equal` (undecided: the evaluation code never asks, see the
    /// module documentation).
    fn sign(&self) -> Ordering {
        self.certain_sign().unwrap_or(Ordering::Equal)
    }
    /// `{|x| : x ∈ self}`.
    fn abs(&self) -> Self {
        if self.lo >= 0.0 {
            *self
        } else if self.hi <= 0.0 {
            self.neg()
        } else {
            Interval {
                lo: 0.0,
                hi: self.hi.max(-self.lo),
            }
        }
    }
    /// The tightest enclosure ([`Interval::enclose`]).
    fn from_exact<Q: ExactScalar>(q: &Q) -> Self {
        Interval::enclose(q)
    }
    /// `[lo, hi]` of the shortest round-trip decimals.
    fn to_exact_string(&self) -> String {
        self.to_string()
    }
}
