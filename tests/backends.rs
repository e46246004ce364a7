//! Cross-backend agreement: random expression trees, random doubles and random big
//! integers evaluated in every enabled exact backend (malachite, num, rug) must give the
//! same exact values, the same correctly rounded doubles, and exact conversions between
//! each other.
//!
//! Every property is also checked against independent references that need no big-number
//! library: a naive `i128` fraction type (for values small enough not to overflow), IEEE
//! division of two exactly representable doubles (correctly rounded by definition), and
//! Rust's `as` conversions from integers (round to nearest, ties to even). So the file is
//! meaningful even when only the default backend is enabled.

use polardual::scalar::{ExactInt, ExactScalar, Scalar};
use proptest::prelude::*;
use std::cmp::Ordering;

// ---------------------------------------------------------------------------------------
// Naive reference: reduced i128 fractions with overflow detection
// ---------------------------------------------------------------------------------------

/// Why the reference could not evaluate an expression.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum RefErr {
    /// A division by zero: every backend must refuse too (the evaluator checks first).
    DivZero,
    /// An intermediate value left the i128 range: the reference abstains.
    Overflow,
}

/// `n/d` in lowest terms, `d > 0`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Frac {
    n: i128,
    d: i128,
}

fn gcd_u128(mut a: u128, mut b: u128) -> u128 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

impl Frac {
    fn new(n: i128, d: i128) -> Result<Frac, RefErr> {
        if d == 0 {
            return Err(RefErr::DivZero);
        }
        let g = gcd_u128(n.unsigned_abs(), d.unsigned_abs());
        let g = i128::try_from(g).map_err(|_| RefErr::Overflow)?;
        let (mut n, mut d) = (n / g, d / g);
        if d < 0 {
            n = n.checked_neg().ok_or(RefErr::Overflow)?;
            d = d.checked_neg().ok_or(RefErr::Overflow)?;
        }
        Ok(Frac { n, d })
    }
    fn add(self, o: Frac) -> Result<Frac, RefErr> {
        let of = RefErr::Overflow;
        let n = (self.n.checked_mul(o.d).ok_or(of)?)
            .checked_add(o.n.checked_mul(self.d).ok_or(of)?)
            .ok_or(of)?;
        Frac::new(n, self.d.checked_mul(o.d).ok_or(of)?)
    }
    fn neg(self) -> Result<Frac, RefErr> {
        Frac::new(self.n.checked_neg().ok_or(RefErr::Overflow)?, self.d)
    }
    fn sub(self, o: Frac) -> Result<Frac, RefErr> {
        self.add(o.neg()?)
    }
    fn mul(self, o: Frac) -> Result<Frac, RefErr> {
        let of = RefErr::Overflow;
        Frac::new(
            self.n.checked_mul(o.n).ok_or(of)?,
            self.d.checked_mul(o.d).ok_or(of)?,
        )
    }
    fn div(self, o: Frac) -> Result<Frac, RefErr> {
        if o.n == 0 {
            return Err(RefErr::DivZero);
        }
        let of = RefErr::Overflow;
        Frac::new(
            self.n.checked_mul(o.d).ok_or(of)?,
            self.d.checked_mul(o.n).ok_or(of)?,
        )
    }
    fn abs(self) -> Result<Frac, RefErr> {
        if self.n < 0 {
            self.neg()
        } else {
            Ok(self)
        }
    }
    /// `p/q` or `p`, the format every exact backend must print.
    fn to_exact_string(self) -> String {
        if self.d == 1 {
            self.n.to_string()
        } else {
            format!("{}/{}", self.n, self.d)
        }
    }
    /// The correctly rounded double, when both parts are exact doubles (|·| ≤ 2^53), so
    /// that IEEE division rounds once.
    fn to_f64_if_exact_parts(self) -> Option<f64> {
        let lim = 1i128 << 53;
        (self.n.abs() <= lim && self.d <= lim).then(|| self.n as f64 / self.d as f64)
    }
}

// ---------------------------------------------------------------------------------------
// Random expressions
// ---------------------------------------------------------------------------------------

#[derive(Clone, Debug)]
enum Expr {
    Leaf(i64, i64),
    Add(Box<Expr>, Box<Expr>),
    Sub(Box<Expr>, Box<Expr>),
    Mul(Box<Expr>, Box<Expr>),
    Div(Box<Expr>, Box<Expr>),
    Neg(Box<Expr>),
    Abs(Box<Expr>),
    Recip(Box<Expr>),
    AddMul(Box<Expr>, Box<Expr>, Box<Expr>),
}

fn expr_with(leaf: BoxedStrategy<Expr>) -> impl Strategy<Value = Expr> {
    leaf.prop_recursive(5, 48, 3, |inner| {
        let b = |e: Expr| Box::new(e);
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(move |(x, y)| Expr::Add(b(x), b(y))),
            (inner.clone(), inner.clone()).prop_map(move |(x, y)| Expr::Sub(b(x), b(y))),
            (inner.clone(), inner.clone()).prop_map(move |(x, y)| Expr::Mul(b(x), b(y))),
            (inner.clone(), inner.clone()).prop_map(move |(x, y)| Expr::Div(b(x), b(y))),
            inner.clone().prop_map(move |x| Expr::Neg(b(x))),
            inner.clone().prop_map(move |x| Expr::Abs(b(x))),
            inner.clone().prop_map(move |x| Expr::Recip(b(x))),
            (inner.clone(), inner.clone(), inner).prop_map(move |(x, y, z)| Expr::AddMul(
                b(x),
                b(y),
                b(z)
            )),
        ]
    })
}

/// Small leaves: the reference rarely overflows, and zero is common enough to exercise
/// division-by-zero handling.
fn small_expr() -> impl Strategy<Value = Expr> {
    expr_with(
        (-12i64..=12, prop_oneof![-12i64..=-1, 1i64..=12])
            .prop_map(|(p, q)| Expr::Leaf(p, q))
            .boxed(),
    )
}

/// Full-range leaves: multi-limb numbers after one or two operations.
fn big_expr() -> impl Strategy<Value = Expr> {
    expr_with(
        (
            any::<i64>(),
            any::<i64>().prop_filter("nonzero", |q| *q != 0),
        )
            .prop_map(|(p, q)| Expr::Leaf(p, q))
            .boxed(),
    )
}

/// Evaluates in any backend; `None` on a division by zero (checked before dividing, as
/// generic library code does).
fn eval<T: Scalar>(e: &Expr) -> Option<T> {
    Some(match e {
        Expr::Leaf(p, q) => T::from_ratio(*p, *q),
        Expr::Add(a, b) => {
            let mut x = eval::<T>(a)?;
            x.add_assign(&eval(b)?);
            x
        }
        Expr::Sub(a, b) => eval::<T>(a)?.sub(&eval(b)?),
        Expr::Mul(a, b) => {
            let mut x = eval::<T>(a)?;
            x.mul_assign(&eval(b)?);
            x
        }
        Expr::Div(a, b) => {
            let d = eval::<T>(b)?;
            if d.is_zero() {
                return None;
            }
            eval::<T>(a)?.div(&d)
        }
        Expr::Neg(a) => eval::<T>(a)?.neg(),
        Expr::Abs(a) => eval::<T>(a)?.abs(),
        Expr::Recip(a) => {
            let x = eval::<T>(a)?;
            if x.is_zero() {
                return None;
            }
            x.recip()
        }
        Expr::AddMul(a, b, c) => {
            let mut x = eval::<T>(a)?;
            x.add_mul_assign(&eval(b)?, &eval(c)?);
            x
        }
    })
}

fn eval_ref(e: &Expr) -> Result<Frac, RefErr> {
    match e {
        Expr::Leaf(p, q) => Frac::new(i128::from(*p), i128::from(*q)),
        Expr::Add(a, b) => eval_ref(a)?.add(eval_ref(b)?),
        Expr::Sub(a, b) => eval_ref(a)?.sub(eval_ref(b)?),
        Expr::Mul(a, b) => eval_ref(a)?.mul(eval_ref(b)?),
        Expr::Div(a, b) => {
            // Same evaluation order as `eval`: the divisor first.
            let d = eval_ref(b)?;
            if d.n == 0 {
                return Err(RefErr::DivZero);
            }
            eval_ref(a)?.div(d)
        }
        Expr::Neg(a) => eval_ref(a)?.neg(),
        Expr::Abs(a) => eval_ref(a)?.abs(),
        Expr::Recip(a) => Frac::new(1, 1)?.div(eval_ref(a)?),
        Expr::AddMul(a, b, c) => {
            let x = eval_ref(a)?;
            x.add(eval_ref(b)?.mul(eval_ref(c)?)?)
        }
    }
}

/// Everything observable about an exact value, for comparing backends.
#[derive(Clone, Debug, PartialEq)]
struct Observed {
    exact: String,
    numer: String,
    denom: String,
    sign: Ordering,
    is_integer: bool,
    nearest: u64,
}

fn observe<Q: ExactScalar>(x: &Q) -> Observed {
    Observed {
        exact: x.to_exact_string(),
        numer: x.numer().to_string(),
        denom: x.denom().to_string(),
        sign: x.sign(),
        is_integer: x.is_integer(),
        nearest: x.to_f64().to_bits(),
    }
}

fn observe_expr<Q: ExactScalar>(e: &Expr) -> Option<Observed> {
    eval::<Q>(e).map(|x| observe(&x))
}

/// Runs a generic function for every enabled exact backend; returns `(name, result)`.
macro_rules! each_backend {
    ($f:ident ( $($arg:expr),* )) => {{
        let v: Vec<(&str, _)> = vec![
            #[cfg(feature = "malachite")]
            ("malachite", $f::<malachite_q::Rational>($($arg),*)),
            #[cfg(feature = "num")]
            ("num", $f::<num_rational::BigRational>($($arg),*)),
            #[cfg(feature = "rug")]
            ("rug", $f::<rug::Rational>($($arg),*)),
        ];
        v
    }};
}

/// All results equal to the first; returns it.
fn agree<R: PartialEq + std::fmt::Debug + Clone>(rs: &[(&str, R)]) -> Result<R, TestCaseError> {
    let (name0, r0) = &rs[0];
    for (name, r) in &rs[1..] {
        prop_assert_eq!(r, r0, "{} disagrees with {}", name, name0);
    }
    Ok(r0.clone())
}

fn check_expr(e: &Expr) -> Result<(), TestCaseError> {
    let got = agree(&each_backend!(observe_expr(e)))?;
    match eval_ref(e) {
        Ok(f) => {
            let got = got.expect("reference divided by no zero, so must the backends");
            prop_assert_eq!(&got.exact, &f.to_exact_string());
            prop_assert_eq!(&got.numer, &f.n.to_string());
            prop_assert_eq!(&got.denom, &f.d.to_string());
            prop_assert_eq!(got.sign, f.n.cmp(&0));
            prop_assert_eq!(got.is_integer, f.d == 1);
            if let Some(x) = f.to_f64_if_exact_parts() {
                prop_assert_eq!(f64::from_bits(got.nearest), x, "to_f64 of {}", got.exact);
            }
        }
        Err(RefErr::DivZero) => prop_assert!(got.is_none()),
        Err(RefErr::Overflow) => {}
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// Helpers for doubles and big integers
// ---------------------------------------------------------------------------------------

/// `2^k` as an exact integer, by binary powering with `mul` only.
fn pow2_int<I: ExactInt>(k: u32) -> I {
    let mut base = I::from_i64(2);
    let mut acc = I::one();
    let mut k = k;
    while k > 0 {
        if k & 1 == 1 {
            acc = acc.mul(&base);
        }
        base = base.mul(&base);
        k >>= 1;
    }
    acc
}

/// `m·2^k` as an exact rational, from integers only.
fn scaled<Q: ExactScalar>(m: &Q::Int, k: i32) -> Q {
    let p = pow2_int::<Q::Int>(k.unsigned_abs());
    if k >= 0 {
        Q::from_int(&m.mul(&p))
    } else {
        Q::from_ints(m, &p)
    }
}

/// The finite double `x` as `±m·2^e` from its bit fields (independent of any backend).
fn decompose(x: f64) -> (i64, i32) {
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    let frac = (bits & ((1 << 52) - 1)) as i64;
    let (m, e) = if biased == 0 {
        (frac, -1074)
    } else {
        (frac | (1 << 52), biased - 1075)
    };
    (if bits >> 63 == 1 { -m } else { m }, e)
}

/// `2^k` as a double for `k` in the normal range.
fn f64_pow2(k: i32) -> f64 {
    assert!((-1022..=1023).contains(&k));
    f64::from_bits(((k + 1023) as u64) << 52)
}

fn from_f64_observed<Q: ExactScalar>(x: f64) -> (Observed, bool, f64) {
    let q = Q::from_f64(x).expect("finite");
    let (m, e) = decompose(x);
    let expected = scaled::<Q>(&Q::Int::from_i64(m), e);
    (observe(&q), q == expected, q.to_f64())
}

fn finite_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        // Uniform bit patterns: all exponents.
        any::<u64>().prop_map(f64::from_bits),
        // Subnormals and zeros.
        (0u64..(1 << 52), any::<bool>())
            .prop_map(|(b, s)| f64::from_bits(b | (u64::from(s) << 63))),
        // Ordinary magnitudes.
        -1e6f64..1e6,
    ]
    .prop_filter("finite", |x| x.is_finite())
}

/// `±m·2^k` in each backend, rounded to a double.
fn scaled_to_f64<Q: ExactScalar>(m: u128, negative: bool, k: i32) -> f64 {
    let mut mi = <Q::Int as ExactInt>::parse_decimal(&m.to_string()).expect("decimal");
    if negative {
        mi = mi.neg();
    }
    scaled::<Q>(&mi, k).to_f64()
}

/// `n/d` for multi-limb `n`, `d` built from 128-bit pieces: `(a·2^128 + b)/(c·2^64 + 1)`.
fn big_ratio<Q: ExactScalar>(a: i128, b: u128, c: u128) -> Observed {
    let int = |s: String| <Q::Int as ExactInt>::parse_decimal(&s).expect("decimal");
    let n = int(a.to_string())
        .mul(&pow2_int(128))
        .add(&int(b.to_string()));
    let d = int(c.to_string()).mul(&pow2_int(64)).add(&Q::Int::one());
    observe(&Q::from_ints(&n, &d))
}

/// Integer operations on random machine integers, reported as strings.
fn int_ops<Q: ExactScalar>(a: i64, b: i64, c: i64) -> Vec<String> {
    let i = |n: i64| Q::Int::from_i64(n);
    let (x, y, z) = (i(a), i(b), i(c));
    let mut am = x.clone();
    am.add_mul_assign(&y, &z);
    let mut sm = x.clone();
    sm.sub_mul_assign(&y, &z);
    let prod = x.mul(&y);
    let mut out = vec![
        x.add(&y).to_string(),
        x.sub(&y).to_string(),
        prod.to_string(),
        x.neg().to_string(),
        x.abs().to_string(),
        am.to_string(),
        sm.to_string(),
        x.gcd(&y).to_string(),
        format!("{:?}", x.sign()),
        x.bit_length().to_string(),
        prod.bit_length().to_string(),
        prod.to_f64().to_bits().to_string(),
    ];
    if b != 0 {
        out.push(prod.div_exact(&y).to_string());
    }
    out
}

fn int_ops_ref(a: i64, b: i64, c: i64) -> Vec<String> {
    let (x, y, z) = (i128::from(a), i128::from(b), i128::from(c));
    let prod = x * y;
    let bits = |v: i128| 128 - v.unsigned_abs().leading_zeros();
    let mut out = vec![
        (x + y).to_string(),
        (x - y).to_string(),
        prod.to_string(),
        (-x).to_string(),
        x.abs().to_string(),
        (x + y * z).to_string(),
        (x - y * z).to_string(),
        gcd_u128(x.unsigned_abs(), y.unsigned_abs()).to_string(),
        format!("{:?}", x.cmp(&0)),
        bits(x).to_string(),
        bits(prod).to_string(),
        // Rust's i128 → f64 conversion rounds to nearest, ties to even.
        (prod as f64).to_bits().to_string(),
    ];
    if b != 0 {
        out.push(x.to_string());
    }
    out
}

fn parse_pair<Q: ExactScalar>(n: &str, d: &str) -> Option<String> {
    Q::from_decimal_ratio(n, d).map(|q| q.to_exact_string())
}

fn parse_pair_ref(n: &str, d: &str) -> Option<String> {
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    let nd = n.strip_prefix('-').unwrap_or(n);
    if !digits(nd) || !digits(d) {
        return None;
    }
    // Short enough for i128 by construction of the strategy.
    let f = Frac::new(n.parse().ok()?, d.parse().ok()?).ok()?;
    Some(f.to_exact_string())
}

/// `B::from_exact(A)` is exact: same string, same value as evaluating in `B` directly,
/// and it converts back to the same `A`.
fn from_exact_pair<A: ExactScalar, B: ExactScalar>(e: &Expr) -> Result<(), TestCaseError> {
    if let (Some(a), Some(b)) = (eval::<A>(e), eval::<B>(e)) {
        let ab = B::from_exact(&a);
        prop_assert_eq!(&ab, &b, "{} -> {}", A::NAME, B::NAME);
        prop_assert_eq!(ab.to_exact_string(), a.to_exact_string());
        prop_assert_eq!(A::from_exact(&ab), a.clone());
        // To f64 it is the correctly rounded value.
        prop_assert_eq!(f64::from_exact(&a).to_bits(), a.to_f64().to_bits());
    }
    Ok(())
}

/// Applies `from_exact_pair` to every ordered pair of enabled exact backends.
macro_rules! each_pair {
    ($e:expr) => {{
        #[cfg(feature = "malachite")]
        from_exact_pair::<malachite_q::Rational, malachite_q::Rational>($e)?;
        #[cfg(feature = "num")]
        from_exact_pair::<num_rational::BigRational, num_rational::BigRational>($e)?;
        #[cfg(feature = "rug")]
        from_exact_pair::<rug::Rational, rug::Rational>($e)?;
        #[cfg(all(feature = "malachite", feature = "num"))]
        {
            from_exact_pair::<malachite_q::Rational, num_rational::BigRational>($e)?;
            from_exact_pair::<num_rational::BigRational, malachite_q::Rational>($e)?;
        }
        #[cfg(all(feature = "malachite", feature = "rug"))]
        {
            from_exact_pair::<malachite_q::Rational, rug::Rational>($e)?;
            from_exact_pair::<rug::Rational, malachite_q::Rational>($e)?;
        }
        #[cfg(all(feature = "num", feature = "rug"))]
        {
            from_exact_pair::<num_rational::BigRational, rug::Rational>($e)?;
            from_exact_pair::<rug::Rational, num_rational::BigRational>($e)?;
        }
    }};
}

// ---------------------------------------------------------------------------------------
// Properties
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// Small expression trees: backends agree with each other and with the i128 reference.
    #[test]
    fn small_expressions_agree(e in small_expr()) {
        check_expr(&e)?;
    }

    /// Full-range leaves: multi-limb intermediates; backends agree with each other, and
    /// with the reference whenever it does not overflow.
    #[test]
    fn big_expressions_agree(e in big_expr()) {
        check_expr(&e)?;
    }

    /// A long running sum of random small fractions (denominators grow): the sequence
    /// of partial sums agrees with the reference.
    #[test]
    fn running_sums_agree(
        terms in proptest::collection::vec((-20i64..=20, 1i64..=20), 1..40)
    ) {
        fn partial_sums<Q: ExactScalar>(terms: &[(i64, i64)]) -> Vec<String> {
            let mut s = Q::zero();
            terms
                .iter()
                .map(|&(p, q)| {
                    s.add_assign(&Q::from_ratio(p, q));
                    s.to_exact_string()
                })
                .collect()
        }
        let got = agree(&each_backend!(partial_sums(&terms)))?;
        let mut s = Frac::new(0, 1).unwrap();
        for (k, &(p, q)) in terms.iter().enumerate() {
            match s.add(Frac::new(p.into(), q.into()).unwrap()) {
                Ok(t) => s = t,
                Err(_) => break,
            }
            prop_assert_eq!(&got[k], &s.to_exact_string());
        }
    }

    /// `from_f64` is the exact dyadic value `m·2^e` of the bit fields, identical in all
    /// backends, and `to_f64` gives the double back (−0 comes back as +0).
    #[test]
    fn from_f64_exact_and_round_trips(x in finite_f64()) {
        let rs = each_backend!(from_f64_observed(x));
        let (obs, is_expected, back) = agree(&rs)?;
        prop_assert!(is_expected, "from_f64({:e}) = {}", x, obs.exact);
        prop_assert_eq!(back, x);
        if x != 0.0 {
            prop_assert_eq!(back.to_bits(), x.to_bits());
        }
        // The f64 backend is the identity.
        prop_assert_eq!(<f64 as Scalar>::from_f64(x), Some(x));
    }

    /// Correct rounding of `±m·2^k` for 128-bit `m` (up to 75 bits cut off, with sticky
    /// bits): the reference is Rust's u128 → f64 conversion (round to nearest, ties to
    /// even) followed by an exact scaling by 2^k in the normal range.
    #[test]
    fn to_f64_of_scaled_u128(m in 1u128.., neg in any::<bool>(), k in -1022i32..=895) {
        let got = agree(&each_backend!(scaled_to_f64(m, neg, k)))?;
        let mag = (m as f64) * f64_pow2(k);
        let expect = if neg { -mag } else { mag };
        prop_assert_eq!(got, expect);
    }

    /// Same for values near ties: `m` with its low 75 bits equal to 1000…0 (a tie at 53
    /// bits), optionally ± 1 (just off the tie).
    #[test]
    fn to_f64_near_ties(hi in 1u64..(1 << 53), off in -1i128..=1, k in -1022i32..=800) {
        let m = ((u128::from(hi) << 75) | (1u128 << 74)).wrapping_add_signed(off);
        let got = agree(&each_backend!(scaled_to_f64(m, false, k)))?;
        prop_assert_eq!(got, (m as f64) * f64_pow2(k));
    }

    /// Ratios of multi-limb integers: backends agree on everything, including the
    /// correctly rounded double.
    #[test]
    fn big_ratios_agree(a in any::<i128>(), b in any::<u128>(), c in any::<u128>()) {
        agree(&each_backend!(big_ratio(a, b, c)))?;
    }

    /// Small ratios: to_f64 equals IEEE division of the two parts, and the f64 backend's
    /// from_ratio is that same double.
    #[test]
    fn small_ratio_to_f64(p in -(1i64 << 53)..=(1 << 53), q in 1i64..=(1 << 53)) {
        fn nearest<Q: ExactScalar>(p: i64, q: i64) -> f64 {
            Q::from_ratio(p, q).to_f64()
        }
        let got = agree(&each_backend!(nearest(p, q)))?;
        prop_assert_eq!(got, p as f64 / q as f64);
        prop_assert_eq!(<f64 as Scalar>::from_ratio(p, q), got);
    }

    /// Integer operations agree with i128 arithmetic.
    #[test]
    fn int_ops_agree(a in any::<i64>(), b in any::<i64>(), c in any::<i64>()) {
        let got = agree(&each_backend!(int_ops(a, b, c)))?;
        prop_assert_eq!(got, int_ops_ref(a, b, c));
    }

    /// Decimal parsing accepts exactly `-?[0-9]+` / `[0-9]+` with a nonzero denominator.
    #[test]
    fn decimal_parsing_agrees(
        n in "-?[0-9]{1,20}|[-+_ 0-9a.]{0,6}",
        d in "[0-9]{1,18}|[-+_ 0-9a.]{0,6}",
    ) {
        let got = agree(&each_backend!(parse_pair(&n, &d)))?;
        prop_assert_eq!(&got, &parse_pair_ref(&n, &d), "{:?}/{:?}", n, d);
        // f64 accepts and rejects the same strings.
        prop_assert_eq!(
            <f64 as Scalar>::from_decimal_ratio(&n, &d).is_some(),
            got.is_some(),
            "{:?}/{:?}", n, d
        );
    }

    /// `from_exact` between (and within) backends is exact.
    #[test]
    fn from_exact_is_exact(e in big_expr()) {
        each_pair!(&e);
    }
}
