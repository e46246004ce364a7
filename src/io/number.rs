//! Exact number syntax: integers, fractions `p/q`, decimals and exponents.
//!
//! Grammar (after trimming ASCII whitespace):
//!
//! ```text
//! number   := sign? digits '/' digits          fraction p/q, q ≠ 0 (no sign on q)
//!           | sign? mantissa exponent?
//! mantissa := digits ('.' digits?)? | '.' digits
//! exponent := ('e' | 'E') sign? digits
//! sign     := '+' | '-'
//! ```
//!
//! A decimal is read as the rational it denotes (`0.1` is exactly `1/10`, `1e-3` is
//! `1/1000`): the value is built from its decimal digit strings by
//! [`Scalar::from_decimal_ratio`](crate::Scalar::from_decimal_ratio), never through `f64`. `nan`, `inf` and `infinity` (any
//! case, any sign) are rejected with [`NumberError::NanOrInfinity`]; so are hexadecimal,
//! empty strings and anything else outside the grammar. Sizes are bounded by
//! [`NumberLimits`] *before* any big integer is built, so `1e1000000000` is an error and
//! never an attempt to build `10^(10^9)`.

use crate::scalar::ExactScalar;

/// Size limits on one number, checked before the number is built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NumberLimits {
    /// Largest number of decimal digits in one number: in the mantissa of a decimal
    /// (integer and fraction part together), or in each of `p` and `q` of a fraction.
    /// Leading zeros count. Default: 10 000.
    pub max_digits: usize,
    /// Largest absolute value of the written exponent of a decimal (`1e10000` is allowed
    /// by default, `1e10001` is not). Default: 10 000.
    pub max_exponent: u64,
}

impl Default for NumberLimits {
    fn default() -> Self {
        NumberLimits {
            max_digits: 10_000,
            max_exponent: 10_000,
        }
    }
}

/// Why a string is not a number in our syntax.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum NumberError {
    /// The string is empty (or only whitespace).
    #[error("empty number")]
    Empty,
    /// `nan`, `inf` or `infinity`, in any case and with any sign.
    #[error("NaN or infinity is not a number here")]
    NanOrInfinity,
    /// Outside the grammar.
    #[error("`{text}` is not a number: {reason} (expected an integer, p/q, or a decimal such as 0.1 or 1e-3)")]
    Malformed {
        /// The offending text (shortened to at most 40 characters, escaped).
        text: String,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// A fraction `p/0`.
    #[error("`{text}` has a zero denominator")]
    ZeroDenominator {
        /// The offending text (shortened, escaped).
        text: String,
    },
    /// More digits than [`NumberLimits::max_digits`].
    #[error(
        "number has {digits} digits, more than the limit of {limit} (NumberLimits::max_digits)"
    )]
    TooManyDigits {
        /// The number of digits found.
        digits: usize,
        /// The limit.
        limit: usize,
    },
    /// An exponent beyond [`NumberLimits::max_exponent`] in absolute value.
    #[error("exponent beyond ±{limit} (NumberLimits::max_exponent)")]
    ExponentTooLarge {
        /// The limit.
        limit: u64,
    },
}

/// A shortened, escaped copy of untrusted text for an error message (at most `max` chars,
/// never a newline).
pub(crate) fn snippet(s: &str, max: usize) -> String {
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i == max {
            out.push('…');
            break;
        }
        out.extend(c.escape_debug());
    }
    out
}

fn malformed(s: &str, reason: &'static str) -> NumberError {
    NumberError::Malformed {
        text: snippet(s, 40),
        reason,
    }
}

fn all_digits(s: &str) -> bool {
    !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit())
}

/// Parses one exact number with the default [`NumberLimits`].
///
/// Grammar (after trimming ASCII whitespace):
///
/// ```text
/// number   := sign? digits '/' digits          fraction p/q, q ≠ 0 (no sign on q)
///           | sign? mantissa exponent?
/// mantissa := digits ('.' digits?)? | '.' digits
/// exponent := ('e' | 'E') sign? digits
/// sign     := '+' | '-'
/// ```
///
/// A decimal is the rational it denotes (`0.1` is exactly `1/10`), built from its digit
/// strings, never through `f64`. `nan`, `inf`, `infinity` (any case, any sign) give
/// [`NumberError::NanOrInfinity`]; sizes are checked against [`NumberLimits`] before any
/// big integer is built.
///
/// ```
/// use polardual::io::parse_number;
/// use polardual::{Rational, Scalar};
/// assert_eq!(parse_number::<Rational>("0.1"), Ok(Rational::from_ratio(1, 10)));
/// assert_eq!(parse_number::<Rational>("-3/4"), Ok(Rational::from_ratio(-3, 4)));
/// assert_eq!(parse_number::<Rational>("-1.25e2"), Ok(Rational::from_i64(-125)));
/// assert!(parse_number::<Rational>("nan").is_err());
/// ```
pub fn parse_number<Q: ExactScalar>(s: &str) -> Result<Q, NumberError> {
    parse_number_with(s, &NumberLimits::default())
}

/// Parses one exact number (see [`parse_number`] for the grammar), with explicit limits. Cost: linear in the length of the string plus the size of the value.
pub fn parse_number_with<Q: ExactScalar>(s: &str, limits: &NumberLimits) -> Result<Q, NumberError> {
    let t = s.trim_matches(|c: char| c.is_ascii_whitespace());
    if t.is_empty() {
        return Err(NumberError::Empty);
    }
    let (negative, body) = match t.as_bytes()[0] {
        b'-' => (true, &t[1..]),
        b'+' => (false, &t[1..]),
        _ => (false, t),
    };
    if ["nan", "inf", "infinity"]
        .iter()
        .any(|w| body.eq_ignore_ascii_case(w))
    {
        return Err(NumberError::NanOrInfinity);
    }
    if body.is_empty() {
        return Err(malformed(t, "a sign without digits"));
    }
    let sign = if negative { "-" } else { "" };
    if let Some((p, q)) = body.split_once('/') {
        if !all_digits(p) {
            return Err(malformed(
                t,
                "the numerator of a fraction must be an integer",
            ));
        }
        if !all_digits(q) {
            return Err(malformed(
                t,
                "the denominator of a fraction must be an unsigned integer",
            ));
        }
        for part in [p, q] {
            if part.len() > limits.max_digits {
                return Err(NumberError::TooManyDigits {
                    digits: part.len(),
                    limit: limits.max_digits,
                });
            }
        }
        if q.bytes().all(|b| b == b'0') {
            return Err(NumberError::ZeroDenominator {
                text: snippet(t, 40),
            });
        }
        if let Some(x) = small_fraction(p, q, negative) {
            return Ok(x);
        }
        let numer = format!("{sign}{p}");
        return Q::from_decimal_ratio(&numer, q).ok_or_else(|| malformed(t, "unreadable fraction"));
    }

    // Decimal: mantissa and optional exponent.
    let (mantissa, exponent) = match body.find(['e', 'E']) {
        Some(i) => (&body[..i], Some(&body[i + 1..])),
        None => (body, None),
    };
    let (int_part, frac_part) = match mantissa.split_once('.') {
        Some((a, b)) => (a, b),
        None => (mantissa, ""),
    };
    if int_part.is_empty() && frac_part.is_empty() {
        return Err(malformed(t, "no digits in the mantissa"));
    }
    if !(int_part.is_empty() || all_digits(int_part))
        || !(frac_part.is_empty() || all_digits(frac_part))
    {
        return Err(malformed(t, "unexpected character"));
    }
    let digits = int_part.len() + frac_part.len();
    if digits > limits.max_digits {
        return Err(NumberError::TooManyDigits {
            digits,
            limit: limits.max_digits,
        });
    }
    // Written exponent, as a signed value bounded by the limit.
    let mut exp: i128 = 0;
    if let Some(e) = exponent {
        let (eneg, edigits) = match e.as_bytes().first() {
            Some(b'-') => (true, &e[1..]),
            Some(b'+') => (false, &e[1..]),
            _ => (false, e),
        };
        if !all_digits(edigits) {
            return Err(malformed(t, "the exponent must be an integer"));
        }
        let significant = edigits.trim_start_matches('0');
        let too_large = NumberError::ExponentTooLarge {
            limit: limits.max_exponent,
        };
        if significant.len() > 19 {
            return Err(too_large);
        }
        let value: u64 = if significant.is_empty() {
            0
        } else {
            significant.parse().map_err(|_| too_large.clone())?
        };
        if value > limits.max_exponent {
            return Err(too_large);
        }
        exp = if eneg {
            -(value as i128)
        } else {
            value as i128
        };
    }
    // value = ±(int_part frac_part) · 10^(exp − len(frac_part))
    let scale = exp - frac_part.len() as i128;
    if let Some(q) = small_decimal(int_part, frac_part, scale, negative) {
        return Ok(q);
    }
    let mut numer = String::with_capacity(1 + digits + scale.max(0) as usize);
    numer.push_str(sign);
    let all = format!("{int_part}{frac_part}");
    let stripped = all.trim_start_matches('0');
    numer.push_str(if stripped.is_empty() { "0" } else { stripped });
    let mut denom = String::from("1");
    if scale >= 0 {
        numer.extend(std::iter::repeat_n('0', scale as usize));
    } else {
        denom.extend(std::iter::repeat_n('0', (-scale) as usize));
    }
    Q::from_decimal_ratio(&numer, &denom).ok_or_else(|| malformed(t, "unreadable decimal"))
}

/// The exact string of a rational in lowest terms: `"p/q"`, or `"p"` when `q = 1`
/// (the JSON convention of the crate). Same as [`Scalar::to_exact_string`](crate::Scalar::to_exact_string).
pub fn exact_string<Q: ExactScalar>(q: &Q) -> String {
    let n = q.numer();
    let d = q.denom();
    if q.is_integer() {
        n.to_string()
    } else {
        format!("{n}/{d}")
    }
}

/// The fast path of [`parse_number_with`] for a decimal whose digits and scale fit machine
/// words (the common case of point files: at most 18 digits, `|scale| ≤ 18`): the value
/// `±m · 10^scale` built from `i64` numerator and denominator instead of decimal strings of
/// big integers. The same exact rational (`from_ratio` reduces to lowest terms); `None`
/// when it does not fit (then the general route reads it).
fn small_decimal<Q: ExactScalar>(int: &str, frac: &str, scale: i128, negative: bool) -> Option<Q> {
    if int.len() + frac.len() > 18 || !(-18..=18).contains(&scale) {
        return None;
    }
    let mut m: i64 = 0;
    for b in int.bytes().chain(frac.bytes()) {
        // at most 18 digits: below 10^18 < 2^63, no overflow
        m = m * 10 + i64::from(b - b'0');
    }
    let m = if negative { -m } else { m };
    if scale >= 0 {
        let p = 10i64.checked_pow(scale as u32)?;
        return Some(Q::from_i64(m.checked_mul(p)?));
    }
    Some(Q::from_ratio(m, 10i64.pow((-scale) as u32)))
}

/// The fast path of [`parse_number_with`] for a fraction `±p/q` whose parts have at most 18
/// digits each (the common case of point files, e.g. `13/32`): both read as `i64` (below
/// `10^18 < 2^63`, no overflow) and given to `from_ratio`, which reduces to lowest terms,
/// instead of decimal strings of big integers. The same exact rational; `None` when a part
/// is longer (then the general route reads it). The caller has checked that `p` and `q`
/// are digit strings and `q` is not zero.
fn small_fraction<Q: ExactScalar>(p: &str, q: &str, negative: bool) -> Option<Q> {
    if p.len() > 18 || q.len() > 18 {
        return None;
    }
    let read = |s: &str| s.bytes().fold(0i64, |m, b| m * 10 + i64::from(b - b'0'));
    let n = read(p);
    Some(Q::from_ratio(if negative { -n } else { n }, read(q)))
}
