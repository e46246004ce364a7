//! Unit tests of the scalar backends, written once as generic functions and instantiated
//! for every enabled backend by the macros at the bottom.
//!
//! All expected values are built from integers (never from float literals, except where a
//! double is the input under test) and each carries its provenance: the hand arithmetic
//! that gives it.

use super::{make_primitive, nearest_f64, primitive_integer_vector, ExactInt, ExactScalar, Scalar};
use std::cmp::Ordering;
use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};

// ---------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------

/// `p/q` in any backend.
fn r<T: Scalar>(p: i64, q: i64) -> T {
    T::from_ratio(p, q)
}

/// An integer of an exact backend from its decimal string.
fn int<I: ExactInt>(s: &str) -> I {
    I::parse_decimal(s).unwrap_or_else(|| panic!("not a decimal integer: {s:?}"))
}

/// `2^k` by repeated doubling (independent of any shift routine under test).
fn pow2_int<I: ExactInt>(k: u32) -> I {
    let two = I::from_i64(2);
    let mut x = I::one();
    for _ in 0..k {
        x = x.mul(&two);
    }
    x
}

/// `10^k` by repeated multiplication.
fn pow10_int<I: ExactInt>(k: u32) -> I {
    let ten = I::from_i64(10);
    let mut x = I::one();
    for _ in 0..k {
        x = x.mul(&ten);
    }
    x
}

/// `2^k` as a rational, for any sign of `k`.
fn pow2<Q: ExactScalar>(k: i32) -> Q {
    let p = Q::from_int(&pow2_int::<Q::Int>(k.unsigned_abs()));
    if k >= 0 {
        p
    } else {
        p.recip()
    }
}

/// `2^k` as a double, built exactly from its bit pattern (normal range only).
fn f64_pow2(k: i32) -> f64 {
    assert!((-1022..=1023).contains(&k));
    f64::from_bits(((k + 1023) as u64) << 52)
}

fn hash_of<H: Hash>(x: &H) -> u64 {
    let mut h = DefaultHasher::new();
    x.hash(&mut h);
    h.finish()
}

// ---------------------------------------------------------------------------------------
// Generic tests: any `Scalar` (including f64, so only dyadic values that f64 holds exactly
// and operations whose results are again exact doubles)
// ---------------------------------------------------------------------------------------

/// Dyadic sample values: every sum, difference and product of two of them (and of three,
/// for associativity) is an exact double.
fn dyadic_samples<T: Scalar>() -> Vec<T> {
    vec![
        T::zero(),
        T::one(),
        r(-2, 1),
        r(3, 4),
        r(-5, 8),
        r(7, 2),
        r(-1, 16),
    ]
}

fn field_axioms<T: Scalar>() {
    let v = dyadic_samples::<T>();
    let (zero, one) = (T::zero(), T::one());
    for a in &v {
        assert_eq!(a.add(&zero), *a, "a + 0 = a for {a:?}");
        assert_eq!(a.mul(&one), *a, "a * 1 = a for {a:?}");
        assert_eq!(a.mul(&zero), zero, "a * 0 = 0 for {a:?}");
        assert_eq!(a.add(&a.neg()), zero, "a + (-a) = 0 for {a:?}");
        assert_eq!(a.sub(a), zero, "a - a = 0 for {a:?}");
        assert_eq!(a.neg().neg(), *a, "-(-a) = a for {a:?}");
        if !a.is_zero() {
            assert_eq!(a.div(a), one, "a / a = 1 for {a:?}");
        }
        for b in &v {
            assert_eq!(a.add(b), b.add(a), "commutative + for {a:?}, {b:?}");
            assert_eq!(a.mul(b), b.mul(a), "commutative * for {a:?}, {b:?}");
            assert_eq!(
                a.sub(b),
                a.add(&b.neg()),
                "a - b = a + (-b) for {a:?}, {b:?}"
            );
            assert_eq!(a.sub(b).add(b), *a, "(a - b) + b = a for {a:?}, {b:?}");
            for c in &v {
                assert_eq!(a.add(b).add(c), a.add(&b.add(c)), "associative +");
                assert_eq!(a.mul(b).mul(c), a.mul(&b.mul(c)), "associative *");
                assert_eq!(a.mul(&b.add(c)), a.mul(b).add(&a.mul(c)), "distributive");
            }
        }
    }
    // Concrete values: 3/4 + (-5/8) = 6/8 - 5/8 = 1/8; (3/4)·(-5/8) = -15/32;
    // (7/2)/(-1/16) = -7·16/2 = -56.
    assert_eq!(r::<T>(3, 4).add(&r(-5, 8)), r(1, 8));
    assert_eq!(r::<T>(3, 4).mul(&r(-5, 8)), r(-15, 32));
    assert_eq!(r::<T>(7, 2).div(&r(-1, 16)), r(-56, 1));
    // from_ratio normalises signs: 6/-4 = -3/2, -6/-4 = 3/2.
    assert_eq!(r::<T>(6, -4), r(-3, 2));
    assert_eq!(r::<T>(-6, -4), r(3, 2));
    assert_eq!(T::from_i64(-7), r(-7, 1));
}

fn assign_ops<T: Scalar>() {
    let v = dyadic_samples::<T>();
    for a in &v {
        for b in &v {
            let mut x = a.clone();
            x.add_assign(b);
            assert_eq!(x, a.add(b));
            let mut x = a.clone();
            x.sub_assign(b);
            assert_eq!(x, a.sub(b));
            let mut x = a.clone();
            x.mul_assign(b);
            assert_eq!(x, a.mul(b));
            for c in &v {
                let mut x = a.clone();
                x.add_mul_assign(b, c);
                assert_eq!(x, a.add(&b.mul(c)), "a += b*c");
            }
        }
    }
}

fn sign_abs_order<T: Scalar>() {
    assert_eq!(T::zero().sign(), Ordering::Equal);
    assert_eq!(r::<T>(-1, 16).sign(), Ordering::Less);
    assert_eq!(r::<T>(3, 4).sign(), Ordering::Greater);
    assert!(T::zero().is_zero());
    assert!(!r::<T>(-1, 16).is_zero());
    // -0 is zero too (matters for f64).
    assert!(T::zero().neg().is_zero());
    assert_eq!(T::zero().neg().sign(), Ordering::Equal);
    assert_eq!(r::<T>(-5, 8).abs(), r(5, 8));
    assert_eq!(r::<T>(5, 8).abs(), r(5, 8));
    assert_eq!(T::zero().abs(), T::zero());
    // recip(-2) = -1/2, recip(3/4) = 4/3 is not dyadic: checked for exact backends only.
    assert_eq!(r::<T>(-2, 1).recip(), r(-1, 2));
    assert_eq!(r::<T>(1, 16).recip(), r(16, 1));
    // Sorted by hand: -2 < -5/8 < -1/16 < 0 < 3/4 < 1 < 7/2.
    let mut v = dyadic_samples::<T>();
    v.sort_by(|a, b| a.partial_cmp(b).expect("no NaN"));
    let expect: Vec<T> = vec![
        r(-2, 1),
        r(-5, 8),
        r(-1, 16),
        T::zero(),
        r(3, 4),
        T::one(),
        r(7, 2),
    ];
    assert_eq!(v, expect);
    // The order agrees with the sign of the difference.
    for a in &v {
        for b in &v {
            assert_eq!(a.partial_cmp(b), Some(a.sub(b).sign()), "{a:?} vs {b:?}");
        }
    }
}

fn decimal_parsing<T: Scalar>() {
    // -6/4 = -3/2 (both parts exact in f64, so f64 agrees).
    assert_eq!(T::from_decimal_ratio("-6", "4"), Some(r(-3, 2)));
    assert_eq!(T::from_decimal_ratio("0", "7"), Some(T::zero()));
    assert_eq!(T::from_decimal_ratio("-0", "7"), Some(T::zero()));
    assert_eq!(T::from_decimal_ratio("007", "0014"), Some(r(1, 2)));
    assert_eq!(T::from_decimal_ratio("12", "1"), Some(r(12, 1)));
    for (n, d) in [
        ("1", "0"),
        ("1", "-0"),
        ("1", "-4"),
        ("", "1"),
        ("-", "1"),
        ("+1", "1"),
        ("1", "+1"),
        ("1_0", "1"),
        (" 1", "1"),
        ("1 ", "1"),
        ("1.5", "1"),
        ("1e3", "1"),
        ("0x10", "1"),
        ("--1", "1"),
        ("1", ""),
    ] {
        assert_eq!(
            T::from_decimal_ratio(n, d),
            None,
            "{n:?}/{d:?} must be rejected by {}",
            T::NAME
        );
    }
}

fn f64_round_trip_basics<T: Scalar>() {
    for x in [
        0.0,
        1.0,
        -2.5,
        0.1,
        1e300,
        -1e-300,
        5e-324,
        f64::MAX,
        f64::MIN_POSITIVE,
    ] {
        let t = T::from_f64(x).expect("finite");
        assert_eq!(t.to_f64(), x, "round trip of {x:e} in {}", T::NAME);
    }
    assert!(T::from_f64(f64::NAN).is_none());
    assert!(T::from_f64(f64::INFINITY).is_none());
    assert!(T::from_f64(f64::NEG_INFINITY).is_none());
    // 1/3, 2/7, -22/7, 1/10: both parts exact doubles, so IEEE division is correctly rounded
    // and every backend must give the same double.
    for (p, q) in [
        (1, 3),
        (2, 7),
        (-22, 7),
        (1, 10),
        (10, 3),
        (-1, 1_000_000_007),
    ] {
        assert_eq!(
            r::<T>(p, q).to_f64(),
            p as f64 / q as f64,
            "{p}/{q} in {}",
            T::NAME
        );
    }
}

// ---------------------------------------------------------------------------------------
// Generic tests: exact backends
// ---------------------------------------------------------------------------------------

fn exact_field<Q: ExactScalar>() {
    // Non-dyadic arithmetic: 1/3 + 1/6 = 2/6 + 1/6 = 1/2; (2/3)·(9/4) = 18/12 = 3/2;
    // (1/3)/(-5/7) = -7/15.
    assert_eq!(r::<Q>(1, 3).add(&r(1, 6)), r(1, 2));
    assert_eq!(r::<Q>(2, 3).mul(&r(9, 4)), r(3, 2));
    assert_eq!(r::<Q>(1, 3).div(&r(-5, 7)), r(-7, 15));
    assert_eq!(r::<Q>(-3, 2).recip(), r(-2, 3));
    assert_eq!(r::<Q>(3, 4).recip(), r(4, 3));
    for a in [r::<Q>(1, 3), r(-22, 7), r(5, 1), r(-1, 1_000_000_007)] {
        assert_eq!(a.mul(&a.recip()), Q::one(), "a·(1/a) = 1 for {a}");
    }
    // 1/3 + 1/3 + 1/3 = 1 exactly.
    let third = r::<Q>(1, 3);
    let mut s = Q::zero();
    for _ in 0..3 {
        s.add_assign(&third);
    }
    assert_eq!(s, Q::one());
    // Eq, Ord and Hash agree with the value, not the representation: 2/4 = 1/2.
    let (a, b) = (r::<Q>(2, 4), r::<Q>(1, 2));
    assert_eq!(a, b);
    assert_eq!(a.cmp(&b), Ordering::Equal);
    assert_eq!(hash_of(&a), hash_of(&b));
    // 1/3 < 1/2 < 2/3, -2/3 < -1/2.
    assert!(r::<Q>(1, 3) < r(1, 2) && r::<Q>(1, 2) < r(2, 3));
    assert_eq!(r::<Q>(-2, 3).cmp(&r(-1, 2)), Ordering::Less);
    // 10^30 + 1 > 10^30: needs more than 64 bits.
    let big = Q::from_int(&pow10_int::<Q::Int>(30));
    assert!(big.add(&Q::one()) > big);
}

fn exact_display<Q: ExactScalar>() {
    // 6/-4 = -3/2: lowest terms, sign on the numerator.
    assert_eq!(r::<Q>(6, -4).to_exact_string(), "-3/2");
    assert_eq!(r::<Q>(6, -4).to_string(), "-3/2");
    assert_eq!(r::<Q>(4, 2).to_exact_string(), "2");
    assert_eq!(r::<Q>(-5, 1).to_exact_string(), "-5");
    assert_eq!(Q::zero().to_exact_string(), "0");
    assert_eq!(r::<Q>(0, -3).to_exact_string(), "0");
    assert_eq!(
        Q::from_decimal_ratio("-6", "4").unwrap().to_exact_string(),
        "-3/2"
    );
    // (10^400 + 1)/10^399 is already in lowest terms (10^400 + 1 is odd and ≡ 1 mod 5).
    let n = pow10_int::<Q::Int>(400).add(&Q::Int::one());
    let d = pow10_int::<Q::Int>(399);
    let x = Q::from_ints(&n, &d);
    assert_eq!(
        x.to_exact_string(),
        format!("1{}1/1{}", "0".repeat(399), "0".repeat(399))
    );
}

fn exact_parts<Q: ExactScalar>() {
    let i = |n: i64| Q::Int::from_i64(n);
    // 6/-4 = -3/2: numer -3, denom 2.
    let x = r::<Q>(6, -4);
    assert_eq!(x.numer(), i(-3));
    assert_eq!(x.denom(), i(2));
    assert!(!x.is_integer());
    let z = Q::zero();
    assert_eq!((z.numer(), z.denom()), (i(0), i(1)));
    assert!(z.is_integer());
    assert!(r::<Q>(-12, 4).is_integer());
    // from_ints reduces: 6/-4 = -3/2, -10/-15 = 2/3.
    assert_eq!(Q::from_ints(&i(6), &i(-4)), r(-3, 2));
    assert_eq!(Q::from_ints(&i(-10), &i(-15)), r(2, 3));
    assert_eq!(Q::from_int(&i(-9)), r(-9, 1));
    // numer/denom of a value beyond 64 bits: -(2^70 + 1)/2^65 (odd over a power of two).
    let n = pow2_int::<Q::Int>(70).add(&Q::Int::one()).neg();
    let d = pow2_int::<Q::Int>(65);
    let y = Q::from_ints(&n, &d);
    assert_eq!((y.numer(), y.denom()), (n, d));
    assert_eq!(y.numer().to_string(), "-1180591620717411303425");
    // from_i128_ratio and to_u128_parts (machine-word fast paths of some backends) against
    // from_ints on the same values: signs on either part, zero, and magnitudes around the
    // u64 and i128 limits
    let m = i128::from(u64::MAX);
    let vals = [
        0,
        1,
        -1,
        6,
        -4,
        15,
        m - 1,
        m,
        m + 1,
        -m,
        -(m + 1),
        i128::MAX,
        -i128::MAX,
    ];
    for &a in &vals {
        for &b in vals.iter().filter(|&&b| b != 0) {
            let big = Q::from_ints(&Q::Int::from_i128(a), &Q::Int::from_i128(b));
            assert_eq!(Q::from_i128_ratio(a, b), big, "{a}/{b}");
            // every value here is at most i128::MAX in magnitude, so its parts fit i128
            let (n, d) = big.to_i128_ratio().expect("within i128");
            let expected = (n < 0, n.unsigned_abs(), d.unsigned_abs());
            assert_eq!(big.to_u128_parts(), Some(expected), "{a}/{b}");
        }
    }
}

fn exact_from_f64<Q: ExactScalar>() {
    let f = |x: f64| Q::from_f64(x).expect("finite");
    // 0.1 = 0x3FB999999999999A: significand 0x1999999999999A = 7205759403792794, exponent
    // -56, so 0.1 = 7205759403792794/2^56 = 3602879701896397/2^55 = .../36028797018963968.
    assert_eq!(
        f(0.1).to_exact_string(),
        "3602879701896397/36028797018963968"
    );
    // -0.1 is its negative; 0.5 = 1/2; -2.5 = -5/2; 3 = 3.
    assert_eq!(
        f(-0.1).to_exact_string(),
        "-3602879701896397/36028797018963968"
    );
    assert_eq!(f(0.5), r(1, 2));
    assert_eq!(f(-2.5), r(-5, 2));
    assert_eq!(f(3.0), r(3, 1));
    // -0.0 is zero.
    assert_eq!(f(-0.0), Q::zero());
    assert_eq!(f(-0.0).to_exact_string(), "0");
    // Smallest subnormal 5e-324 = 2^-1074: numerator 1, denominator of 1075 bits.
    let tiny = f(5e-324);
    assert_eq!(tiny, pow2::<Q>(-1074));
    assert_eq!(tiny.numer(), Q::Int::one());
    assert_eq!(tiny.denom().bit_length(), 1075);
    // Largest subnormal (2^52 - 1)·2^-1074 (bit pattern 0x000F_FFFF_FFFF_FFFF).
    let sub = f(f64::from_bits((1 << 52) - 1));
    assert_eq!(sub, r::<Q>((1 << 52) - 1, 1).mul(&pow2(-1074)));
    // MIN_POSITIVE = 2^-1022.
    assert_eq!(f(f64::MIN_POSITIVE), pow2(-1022));
    // MAX = (2^53 - 1)·2^971.
    let max = r::<Q>((1 << 53) - 1, 1).mul(&pow2(971));
    assert_eq!(f(f64::MAX), max);
    assert!(f(f64::MAX).is_integer());
    assert_eq!(f(f64::MIN), max.neg());
    // 2^-1022 · (1 + 2^-52) (bit pattern 0x0010_0000_0000_0001).
    let next = f(f64::from_bits((1 << 52) | 1));
    assert_eq!(next, r::<Q>((1 << 52) + 1, 1).mul(&pow2(-1074)));
    assert!(Q::from_f64(f64::NAN).is_none());
    assert!(Q::from_f64(f64::INFINITY).is_none());
    assert!(Q::from_f64(f64::NEG_INFINITY).is_none());
}

fn exact_to_f64<Q: ExactScalar>() {
    // (10^400 + 1)/10^399 = 10 + 10^-399, nearest double 10 (ulp of 10 is 2^-49).
    let n = pow10_int::<Q::Int>(400).add(&Q::Int::one());
    let d = pow10_int::<Q::Int>(399);
    assert_eq!(Q::from_ints(&n, &d).to_f64(), 10.0);
    assert_eq!(Q::from_ints(&n.neg(), &d).to_f64(), -10.0);
    // 10^400 > MAX: +inf; 10^-400 < 2^-1075: +0; their negatives.
    let big = Q::from_int(&pow10_int::<Q::Int>(400));
    assert_eq!(big.to_f64(), f64::INFINITY);
    assert_eq!(big.neg().to_f64(), f64::NEG_INFINITY);
    let small = big.recip();
    assert_eq!(small.to_f64(), 0.0);
    assert_eq!(small.neg().to_f64(), 0.0);
    assert_eq!(small.neg().to_f64().to_bits(), (-0.0f64).to_bits());
    // 1/3 and 2/3 with 400-digit numerator and denominator: (10^400)/(3·10^400).
    let third = Q::from_ints(
        &pow10_int(400),
        &pow10_int::<Q::Int>(400).mul(&Q::Int::from_i64(3)),
    );
    assert_eq!(third.to_f64(), 1.0 / 3.0);

    // Ties to even in the normal range, at 2^53 where the ulp is 2:
    let two53 = || r::<Q>(1 << 53, 1);
    let x = f64_pow2(53);
    // 2^53 + 1: tie between 2^53 (even significand) and 2^53 + 2: 2^53.
    assert_eq!(two53().add(&r(1, 1)).to_f64(), x);
    // 2^53 + 3: tie between 2^53 + 2 (odd significand) and 2^53 + 4: 2^53 + 4.
    assert_eq!(two53().add(&r(3, 1)).to_f64(), x + 4.0);
    // 2^53 + 1 + 2^-100: just above the tie: 2^53 + 2.
    assert_eq!(two53().add(&r(1, 1)).add(&pow2(-100)).to_f64(), x + 2.0);
    // 2^53 + 1 - 2^-100: just below the tie: 2^53.
    assert_eq!(two53().add(&r(1, 1)).sub(&pow2(-100)).to_f64(), x);
    // -(2^53 + 3): -(2^53 + 4).
    assert_eq!(two53().add(&r(3, 1)).neg().to_f64(), -(x + 4.0));
    // With a denominator: (2^53 + 1)/2 = 2^52 + 1/2, ulp 1 at 2^52: tie to 2^52;
    // (2^53 + 3)/2 = 2^52 + 3/2: tie between 2^52 + 1 (odd) and 2^52 + 2: 2^52 + 2.
    assert_eq!(r::<Q>((1 << 53) + 1, 2).to_f64(), f64_pow2(52));
    assert_eq!(r::<Q>((1 << 53) + 3, 2).to_f64(), f64_pow2(52) + 2.0);
    // Odd denominators: 1 + 2^-53 ± 2^-80·(1/3) around the tie between 1 and 1 + 2^-52.
    let tie = Q::one().add(&pow2(-53));
    let eps = pow2::<Q>(-80).mul(&r(1, 3));
    assert_eq!(tie.to_f64(), 1.0);
    assert_eq!(tie.add(&eps).to_f64(), 1.0 + f64::EPSILON);
    assert_eq!(tie.sub(&eps).to_f64(), 1.0);

    // Overflow boundary: MAX = (2^53 - 1)·2^971, half an ulp is 2^970.
    let max = r::<Q>((1 << 53) - 1, 1).mul(&pow2(971));
    let half_ulp = pow2::<Q>(970);
    assert_eq!(max.to_f64(), f64::MAX);
    // MAX + 2^969 (a quarter ulp): MAX.
    assert_eq!(max.add(&pow2(969)).to_f64(), f64::MAX);
    // MAX + 2^970 = 2^1024 - 2^970: a tie, MAX's significand is odd: rounds to 2^1024 = inf.
    assert_eq!(max.add(&half_ulp).to_f64(), f64::INFINITY);
    // Just below that tie: MAX.
    assert_eq!(max.add(&half_ulp).sub(&pow2(-10)).to_f64(), f64::MAX);
    assert_eq!(max.add(&half_ulp).neg().to_f64(), f64::NEG_INFINITY);

    // Subnormals: the ulp is 2^-1074 throughout.
    let t = pow2::<Q>(-1074);
    assert_eq!(t.to_f64(), 5e-324);
    // 2^-1075: tie between 0 (even) and 2^-1074: 0.
    assert_eq!(pow2::<Q>(-1075).to_f64(), 0.0);
    // 2^-1075 + 2^-1200: above the tie: 2^-1074.
    assert_eq!(pow2::<Q>(-1075).add(&pow2(-1200)).to_f64(), 5e-324);
    // 3·2^-1075: tie between 1·2^-1074 (odd) and 2·2^-1074: 2^-1073.
    assert_eq!(r::<Q>(3, 1).mul(&pow2(-1075)).to_f64(), f64::from_bits(2));
    // 5·2^-1075: tie between 2·2^-1074 (even) and 3·2^-1074: 2^-1073.
    assert_eq!(r::<Q>(5, 1).mul(&pow2(-1075)).to_f64(), f64::from_bits(2));
    // (2^52 - 1/2)·2^-1074: tie between the largest subnormal (odd) and MIN_POSITIVE.
    let s = r::<Q>((1 << 53) - 1, 2).mul(&t);
    assert_eq!(s.to_f64(), f64::MIN_POSITIVE);
    // (2^52 - 1)/3 ·2^-1074 ≈ 1501199875790165.0 ulps: 1501199875790165·2^-1074
    // (2^52 - 1 = 4503599627370495 = 3·1501199875790165, so this one is exact).
    let u = r::<Q>((1 << 52) - 1, 3).mul(&t);
    assert_eq!(u.to_f64(), f64::from_bits(1501199875790165));
    // 2^-1074/3: below half an ulp: 0; 2·2^-1074/3: above: 2^-1074.
    assert_eq!(t.mul(&r(1, 3)).to_f64(), 0.0);
    assert_eq!(t.mul(&r(2, 3)).to_f64(), 5e-324);
}

fn exact_int_ops<Q: ExactScalar>() {
    type I<Q> = <Q as ExactScalar>::Int;
    let i = |n: i64| I::<Q>::from_i64(n);
    // gcd is non-negative: gcd(12, -18) = 6, gcd(-12, -18) = 6, gcd(0, -5) = 5,
    // gcd(-4, 0) = 4, gcd(0, 0) = 0, gcd(7, 13) = 1.
    assert_eq!(i(12).gcd(&i(-18)), i(6));
    assert_eq!(i(-12).gcd(&i(-18)), i(6));
    assert_eq!(i(0).gcd(&i(-5)), i(5));
    assert_eq!(i(-4).gcd(&i(0)), i(4));
    assert_eq!(i(0).gcd(&i(0)), i(0));
    assert_eq!(i(7).gcd(&i(13)), i(1));
    // gcd(2^70·3, 2^65·9) = 2^65·3.
    let a = pow2_int::<I<Q>>(70).mul(&i(3));
    let b = pow2_int::<I<Q>>(65).mul(&i(9));
    assert_eq!(a.gcd(&b), pow2_int::<I<Q>>(65).mul(&i(3)));
    // div_exact: -36/12 = -3, 36/-12 = -3, 0/5 = 0, (2^70·3)/(2^65·3) = 32.
    assert_eq!(i(-36).div_exact(&i(12)), i(-3));
    assert_eq!(i(36).div_exact(&i(-12)), i(-3));
    assert_eq!(i(0).div_exact(&i(5)), i(0));
    assert_eq!(a.div_exact(&pow2_int::<I<Q>>(65).mul(&i(3))), i(32));
    // add_mul_assign: 5 + 3·4 = 17; sub_mul_assign: 5 - 3·4 = -7; 5 - (-3)(4) = 17.
    let mut x = i(5);
    x.add_mul_assign(&i(3), &i(4));
    assert_eq!(x, i(17));
    let mut x = i(5);
    x.sub_mul_assign(&i(3), &i(4));
    assert_eq!(x, i(-7));
    let mut x = i(5);
    x.sub_mul_assign(&i(-3), &i(4));
    assert_eq!(x, i(17));
    assert_eq!(i(5).add(&i(-8)), i(-3));
    assert_eq!(i(5).sub(&i(-8)), i(13));
    assert_eq!(i(-5).mul(&i(-8)), i(40));
    assert_eq!(i(-5).neg(), i(5));
    // sign, abs, is_zero.
    assert_eq!(i(-3).sign(), Ordering::Less);
    assert_eq!(i(0).sign(), Ordering::Equal);
    assert_eq!(i(3).sign(), Ordering::Greater);
    assert_eq!(i(-3).abs(), i(3));
    assert!(i(0).is_zero() && !i(-1).is_zero());
    // bit_length of |n|: 0 → 0, 1 → 1, -8 = -0b1000 → 4, 255 → 8, 2^70 → 71.
    assert_eq!(i(0).bit_length(), 0);
    assert_eq!(i(1).bit_length(), 1);
    assert_eq!(i(-8).bit_length(), 4);
    assert_eq!(i(255).bit_length(), 8);
    assert_eq!(pow2_int::<I<Q>>(70).bit_length(), 71);
    // Ordering: -2^70 < -1 < 0 < 2^70.
    assert!(pow2_int::<I<Q>>(70).neg() < i(-1) && i(-1) < i(0) && i(0) < pow2_int(70));
    // parse_decimal and Display.
    assert_eq!(
        int::<I<Q>>("-1180591620717411303424"),
        pow2_int::<I<Q>>(70).neg()
    );
    assert_eq!(pow2_int::<I<Q>>(70).to_string(), "1180591620717411303424");
    assert_eq!(int::<I<Q>>("-0"), i(0));
    assert_eq!(int::<I<Q>>("000123"), i(123));
    for s in ["", "-", "+1", "1_0", " 1", "1 ", "1.0", "0x1f", "--1", "١"] {
        assert_eq!(I::<Q>::parse_decimal(s), None, "{s:?} in {}", Q::NAME);
    }
}

fn exact_int_to_f64<Q: ExactScalar>() {
    type I<Q> = <Q as ExactScalar>::Int;
    let p = |k: u32| pow2_int::<I<Q>>(k);
    let i = |n: i64| I::<Q>::from_i64(n);
    assert_eq!(i(0).to_f64(), 0.0);
    assert_eq!(i(-7).to_f64(), -7.0);
    // 2^53 + 1: tie, to even 2^53; 2^53 + 3: tie, to 2^53 + 4.
    assert_eq!(p(53).add(&i(1)).to_f64(), f64_pow2(53));
    assert_eq!(p(53).add(&i(3)).to_f64(), f64_pow2(53) + 4.0);
    assert_eq!(p(53).add(&i(3)).neg().to_f64(), -(f64_pow2(53) + 4.0));
    // 2^64 + 2^11: tie (ulp 2^12), to even 2^64; + 1 more: up to 2^64 + 2^12.
    assert_eq!(p(64).add(&p(11)).to_f64(), f64_pow2(64));
    assert_eq!(
        p(64).add(&p(11)).add(&i(1)).to_f64(),
        f64_pow2(64) + f64_pow2(12)
    );
    // 2^100 + 2^47: tie (ulp 2^48), to even 2^100; 2^100 + 2^47 + 1: up to 2^100 + 2^48;
    // 2^100 + 3·2^47: tie between odd 2^100 + 2^48 and 2^100 + 2^49: the latter.
    assert_eq!(p(100).add(&p(47)).to_f64(), f64_pow2(100));
    assert_eq!(
        p(100).add(&p(47)).add(&i(1)).to_f64(),
        f64_pow2(100) + f64_pow2(48)
    );
    assert_eq!(
        p(100).add(&p(47).mul(&i(3))).to_f64(),
        f64_pow2(100) + f64_pow2(49)
    );
    // 2^64 - 1 (64 ones): rounds up to 2^64.
    assert_eq!(p(64).sub(&i(1)).to_f64(), f64_pow2(64));
    // MAX + 2^970 (tie, odd): inf; MAX + 2^970 - 1: MAX; 10^400: inf.
    let max = i((1 << 53) - 1).mul(&p(971));
    assert_eq!(max.to_f64(), f64::MAX);
    assert_eq!(max.add(&p(970)).to_f64(), f64::INFINITY);
    assert_eq!(max.add(&p(970)).sub(&i(1)).to_f64(), f64::MAX);
    assert_eq!(pow10_int::<I<Q>>(400).to_f64(), f64::INFINITY);
    assert_eq!(pow10_int::<I<Q>>(400).neg().to_f64(), f64::NEG_INFINITY);
    // Agrees with the rational conversion.
    for v in [
        p(64).add(&p(11)).add(&i(1)),
        max.add(&p(970)).sub(&i(1)),
        i(-12345),
    ] {
        assert_eq!(v.to_f64(), Q::from_int(&v).to_f64());
    }
}

fn exact_primitive<Q: ExactScalar>() {
    type I<Q> = <Q as ExactScalar>::Int;
    let iv = |v: &[i64]| v.iter().map(|&n| I::<Q>::from_i64(n)).collect::<Vec<_>>();
    // [6, -9, 0, 12]: gcd 3 → [2, -3, 0, 4].
    let mut v = iv(&[6, -9, 0, 12]);
    assert_eq!(make_primitive(&mut v), I::<Q>::from_i64(3));
    assert_eq!(v, iv(&[2, -3, 0, 4]));
    // [-4, 6]: gcd 2 → [-2, 3] (signs kept).
    let mut v = iv(&[-4, 6]);
    assert_eq!(make_primitive(&mut v), I::<Q>::from_i64(2));
    assert_eq!(v, iv(&[-2, 3]));
    // [0, 0]: unchanged, gcd 0.
    let mut v = iv(&[0, 0]);
    assert_eq!(make_primitive(&mut v), I::<Q>::zero());
    assert_eq!(v, iv(&[0, 0]));
    // [0, -5]: gcd 5 → [0, -1].
    let mut v = iv(&[0, -5]);
    assert_eq!(make_primitive(&mut v), I::<Q>::from_i64(5));
    assert_eq!(v, iv(&[0, -1]));
    // [3, 5, 10]: gcd 1, unchanged.
    let mut v = iv(&[3, 5, 10]);
    assert_eq!(make_primitive(&mut v), I::<Q>::one());
    assert_eq!(v, iv(&[3, 5, 10]));
    // Empty vector: gcd 0.
    let mut v: Vec<I<Q>> = Vec::new();
    assert_eq!(make_primitive(&mut v), I::<Q>::zero());

    let qv = |v: &[(i64, i64)]| v.iter().map(|&(p, q)| r::<Q>(p, q)).collect::<Vec<_>>();
    // [1/2, -1/3, 5/6]: lcm 6 → [3, -2, 5], gcd 1.
    assert_eq!(
        primitive_integer_vector(&qv(&[(1, 2), (-1, 3), (5, 6)])),
        iv(&[3, -2, 5])
    );
    // [2/3, 4/3]: lcm 3 → [2, 4] → /2 → [1, 2].
    assert_eq!(
        primitive_integer_vector(&qv(&[(2, 3), (4, 3)])),
        iv(&[1, 2])
    );
    // [-3/4, 0, 9/8]: lcm 8 → [-6, 0, 9] → /3 → [-2, 0, 3].
    assert_eq!(
        primitive_integer_vector(&qv(&[(-3, 4), (0, 1), (9, 8)])),
        iv(&[-2, 0, 3])
    );
    // [6, -4]: integers, gcd 2 → [3, -2]; [0, 0] stays.
    assert_eq!(
        primitive_integer_vector(&qv(&[(6, 1), (-4, 1)])),
        iv(&[3, -2])
    );
    assert_eq!(
        primitive_integer_vector(&qv(&[(0, 1), (0, 1)])),
        iv(&[0, 0])
    );
    // [1/4, 1/6, 1/10]: lcm 60 → [15, 10, 6], gcd 1.
    assert_eq!(
        primitive_integer_vector(&qv(&[(1, 4), (1, 6), (1, 10)])),
        iv(&[15, 10, 6])
    );
}

fn exact_from_exact<Q: ExactScalar>() {
    // Through every enabled exact backend and back, and to f64.
    let samples = [
        r::<Q>(-3, 2),
        Q::zero(),
        r(1, 1_000_000_007),
        Q::from_ints(
            &pow10_int::<Q::Int>(400).add(&Q::Int::one()),
            &pow10_int(399),
        ),
        pow2(-1074),
    ];
    for x in &samples {
        assert_eq!(Q::from_exact(x), *x);
        #[cfg(feature = "malachite")]
        {
            let y = malachite_q::Rational::from_exact(x);
            assert_eq!(y.to_exact_string(), x.to_exact_string());
            assert_eq!(Q::from_exact(&y), *x);
        }
        #[cfg(feature = "num")]
        {
            let y = num_rational::BigRational::from_exact(x);
            assert_eq!(y.to_exact_string(), x.to_exact_string());
            assert_eq!(Q::from_exact(&y), *x);
        }
        #[cfg(feature = "rug")]
        {
            let y = ::rug::Rational::from_exact(x);
            assert_eq!(y.to_exact_string(), x.to_exact_string());
            assert_eq!(Q::from_exact(&y), *x);
        }
        assert_eq!(f64::from_exact(x), x.to_f64());
    }
    // Beyond the range of f64: ±10^400 converts to ±inf, 10^-400 to 0.
    let big = Q::from_int(&pow10_int::<Q::Int>(400));
    assert_eq!(f64::from_exact(&big), f64::INFINITY);
    assert_eq!(f64::from_exact(&big.neg()), f64::NEG_INFINITY);
    assert_eq!(f64::from_exact(&big.recip()), 0.0);
}

// ---------------------------------------------------------------------------------------
// f64-specific and helper tests
// ---------------------------------------------------------------------------------------

#[test]
fn f64_is_not_exact() {
    const { assert!(!<f64 as Scalar>::EXACT) };
    // 1/10 + 2/10 is not 3/10 in f64: the reason the combinatorics are never decided in
    // floating point.
    assert_ne!(r::<f64>(1, 10).add(&r(2, 10)), r::<f64>(3, 10));
    // Division by zero gives an infinity instead of a panic.
    assert_eq!(r::<f64>(1, 1).div(&0.0), f64::INFINITY);
}

#[test]
fn nearest_f64_direct() {
    // Exact small heads.
    assert_eq!(nearest_f64(false, 0, 0, false), 0.0);
    assert_eq!(
        nearest_f64(true, 0, 0, false).to_bits(),
        (-0.0f64).to_bits()
    );
    assert_eq!(nearest_f64(false, 3, -1, false), 1.5);
    assert_eq!(nearest_f64(true, 5, 2, false), -20.0);
    // u64::MAX = 2^64 - 1: rounds to 2^64.
    assert_eq!(nearest_f64(false, u64::MAX, 0, false), f64_pow2(64));
    // 2^54 + 2 at exponent 0 is a tie (ulp 4) between 2^54 (even) and 2^54 + 4: 2^54; with
    // the sticky bit it lies above the tie: 2^54 + 4.
    assert_eq!(nearest_f64(false, (1 << 54) + 2, 0, false), f64_pow2(54));
    assert_eq!(
        nearest_f64(false, (1 << 54) + 2, 0, true),
        f64_pow2(54) + 4.0
    );
    // 2^54 + 1 + sticky is below the tie: 2^54.
    assert_eq!(nearest_f64(false, (1 << 54) + 1, 0, true), f64_pow2(54));
    // Overflow and underflow by the exponent alone.
    assert_eq!(nearest_f64(false, 1, 1024, false), f64::INFINITY);
    assert_eq!(nearest_f64(true, 1, 1023, false), -f64_pow2(1023));
    assert_eq!(nearest_f64(false, 1, -1074, false), 5e-324);
    assert_eq!(nearest_f64(false, 1, -1075, false), 0.0);
    assert_eq!(nearest_f64(false, 1 << 54, -1129, true), 5e-324); // 2^-1075 + δ
    assert_eq!(nearest_f64(false, 1, i64::MAX, false), f64::INFINITY);
    assert_eq!(
        nearest_f64(true, 1, i64::MIN, false).to_bits(),
        (-0.0f64).to_bits()
    );
    // Every finite positive double d = m·2^e is reproduced from its own decomposition.
    for bits in [
        1u64,
        2,
        0x000F_FFFF_FFFF_FFFF,
        0x0010_0000_0000_0000,
        0x3FB9_9999_9999_999A,
    ]
    .into_iter()
    .chain([f64::MAX.to_bits(), 1.0f64.to_bits()])
    {
        let d = f64::from_bits(bits);
        let biased = (bits >> 52) as i64;
        let frac = bits & ((1 << 52) - 1);
        let (m, e) = if biased == 0 {
            (frac, -1074)
        } else {
            (frac | (1 << 52), biased - 1075)
        };
        assert_eq!(nearest_f64(false, m, e, false), d);
        // Shifted up to a 64-bit head with exponent lowered accordingly: same value.
        let lz = m.leading_zeros();
        assert_eq!(nearest_f64(false, m << lz, e - i64::from(lz), false), d);
    }
}

// ---------------------------------------------------------------------------------------
// Instantiation
// ---------------------------------------------------------------------------------------

/// Tests meaningful for every `Scalar`, `f64` included.
macro_rules! scalar_suite {
    ($m:ident, $t:ty) => {
        mod $m {
            #[test]
            fn field_axioms() {
                crate::scalar::tests::field_axioms::<$t>();
            }
            #[test]
            fn assign_ops() {
                crate::scalar::tests::assign_ops::<$t>();
            }
            #[test]
            fn sign_abs_order() {
                crate::scalar::tests::sign_abs_order::<$t>();
            }
            #[test]
            fn decimal_parsing() {
                crate::scalar::tests::decimal_parsing::<$t>();
            }
            #[test]
            fn f64_round_trip_basics() {
                crate::scalar::tests::f64_round_trip_basics::<$t>();
            }
        }
    };
}

/// The full suite for an exact backend: the `Scalar` tests plus the exact ones.
macro_rules! exact_suite {
    ($m:ident, $t:ty, $name:literal) => {
        mod $m {
            scalar_suite!(scalar, $t);
            #[test]
            fn name_and_exactness() {
                assert!(<$t as crate::scalar::Scalar>::EXACT);
                assert_eq!(<$t as crate::scalar::Scalar>::NAME, $name);
            }
            #[test]
            fn exact_field() {
                crate::scalar::tests::exact_field::<$t>();
            }
            #[test]
            fn exact_display() {
                crate::scalar::tests::exact_display::<$t>();
            }
            #[test]
            fn exact_parts() {
                crate::scalar::tests::exact_parts::<$t>();
            }
            #[test]
            fn exact_from_f64() {
                crate::scalar::tests::exact_from_f64::<$t>();
            }
            #[test]
            fn exact_to_f64() {
                crate::scalar::tests::exact_to_f64::<$t>();
            }
            #[test]
            fn exact_int_ops() {
                crate::scalar::tests::exact_int_ops::<$t>();
            }
            #[test]
            fn exact_int_to_f64() {
                crate::scalar::tests::exact_int_to_f64::<$t>();
            }
            #[test]
            fn exact_primitive() {
                crate::scalar::tests::exact_primitive::<$t>();
            }
            #[test]
            fn exact_from_exact() {
                crate::scalar::tests::exact_from_exact::<$t>();
            }
            #[test]
            #[should_panic]
            fn div_by_zero_panics() {
                use crate::scalar::Scalar;
                let _ = <$t>::one().div(&<$t>::zero());
            }
            #[test]
            #[should_panic]
            fn recip_of_zero_panics() {
                use crate::scalar::Scalar;
                let _ = <$t>::zero().recip();
            }
            #[test]
            #[should_panic]
            fn from_ratio_zero_denominator_panics() {
                let _ = <$t as crate::scalar::Scalar>::from_ratio(1, 0);
            }
            #[test]
            #[should_panic]
            fn from_ints_zero_denominator_panics() {
                type I = <$t as crate::scalar::ExactScalar>::Int;
                let one = <I as crate::scalar::ExactInt>::one();
                let zero = <I as crate::scalar::ExactInt>::zero();
                let _ = <$t as crate::scalar::ExactScalar>::from_ints(&one, &zero);
            }
        }
    };
}

scalar_suite!(f64_backend, f64);
#[cfg(feature = "malachite")]
exact_suite!(malachite_backend, malachite_q::Rational, "malachite");
#[cfg(feature = "num")]
exact_suite!(num_backend, num_rational::BigRational, "num");
#[cfg(feature = "rug")]
exact_suite!(rug_backend, ::rug::Rational, "rug");

/// `gcd_u64` against Euclid's algorithm by remainders (the independent route) on random
/// pairs of every bit length, with zeros, equal values, powers of two and the largest
/// values.
#[test]
fn gcd_u64_is_euclids() {
    fn euclid(a: u64, b: u64) -> u64 {
        if b == 0 {
            a
        } else {
            euclid(b, a % b)
        }
    }
    let mut pairs = vec![
        (0, 0),
        (0, 9),
        (9, 0),
        (1, 1),
        (u64::MAX, u64::MAX),
        (u64::MAX, 1),
        (u64::MAX - 1, u64::MAX),
        (1 << 63, 1 << 62),
        (3 << 62, 9 << 58),
    ];
    let mut s: u64 = 17;
    for k in 0..200_000u32 {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let t = s.rotate_left(31).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        // a common factor of random size, so that non-trivial gcds occur
        let c = 1 + (t >> (40 + k % 24));
        pairs.push((s >> (k % 64), t >> ((k / 64) % 64)));
        pairs.push(((s >> 40).wrapping_mul(c), (t >> 40).wrapping_mul(c)));
    }
    for (a, b) in pairs {
        assert_eq!(super::gcd_u64(a, b), euclid(a, b), "gcd({a}, {b})");
    }
}
