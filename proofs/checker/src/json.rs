//! Reading exact numbers and shapes out of a `serde_json::Value`, with a path in every
//! error message (`points[2].x[1]`), so that a malformed file is reported precisely.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};
use serde_json::{Map, Value};

/// Input that cannot be read as the documented format: exit status 2.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Malformed(pub String);

impl std::fmt::Display for Malformed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Malformed {}

/// Shorthand for the result of a reader.
pub type Read<T> = Result<T, Malformed>;

fn bad<T>(msg: String) -> Read<T> {
    Err(Malformed(msg))
}

/// Decimal digits without a leading zero (the single digit `0` is allowed).
fn is_canonical_int(s: &str) -> bool {
    !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit()) && (s == "0" || !s.starts_with('0'))
}

/// Parse the exact number syntax of polardual's JSON: `"p"` or `"p/q"`, `p` an integer with
/// an optional leading `-`, `q > 1`, `gcd(p, q) = 1`, no `+`, no leading zeros, no `-0`.
/// Anything else (including non-lowest terms) is rejected, because the format promises a
/// canonical form and a checker should not guess.
pub fn parse_rational(s: &str) -> Result<BigRational, String> {
    let (num, den) = match s.split_once('/') {
        Some((p, q)) => (p, Some(q)),
        None => (s, None),
    };
    let digits = num.strip_prefix('-').unwrap_or(num);
    if !is_canonical_int(digits) {
        return Err(format!("{s:?} is not an exact number \"p\" or \"p/q\""));
    }
    if num.starts_with('-') && digits == "0" {
        return Err(format!("{s:?}: write zero as \"0\""));
    }
    let p: BigInt = num
        .parse()
        .map_err(|_| format!("{s:?} is not an exact number"))?;
    let q: BigInt = match den {
        None => BigInt::one(),
        Some(q) => {
            if !is_canonical_int(q) {
                return Err(format!("{s:?}: the denominator must be a positive integer"));
            }
            let q: BigInt = q
                .parse()
                .map_err(|_| format!("{s:?} is not an exact number"))?;
            if q <= BigInt::one() {
                return Err(format!(
                    "{s:?}: the denominator must be greater than 1 (write integers as \"p\")"
                ));
            }
            q
        }
    };
    // Over a power of two (the common case: dyadic output), lowest terms means p odd;
    // otherwise reduce and compare.
    let lowest = if q.magnitude().count_ones() == 1 {
        q.is_one() || p.magnitude().bit(0)
    } else {
        let r = BigRational::new(p.clone(), q.clone());
        r.numer() == &p && r.denom() == &q
    };
    if !lowest {
        return Err(format!("{s:?} is not in lowest terms"));
    }
    Ok(BigRational::new_raw(p, q))
}

/// One exact number: a JSON string in the syntax of [`parse_rational`]. A JSON number is
/// refused with an explanation (float output, e.g. `--f64`, cannot be checked exactly).
pub fn rational(v: &Value, path: &str) -> Read<BigRational> {
    match v {
        Value::String(s) => parse_rational(s).or_else(|e| bad(format!("{path}: {e}"))),
        Value::Number(x) => bad(format!(
            "{path}: JSON number {x}; exact values must be strings \"p\" or \"p/q\" \
             (float output such as --f64 cannot be checked exactly)"
        )),
        other => bad(format!(
            "{path}: expected an exact number string, found {}",
            kind(other)
        )),
    }
}

/// A JSON array of exact numbers.
pub fn rational_vec(v: &Value, path: &str) -> Read<Vec<BigRational>> {
    array(v, path)?
        .iter()
        .enumerate()
        .map(|(k, x)| rational(x, &format!("{path}[{k}]")))
        .collect()
}

/// A JSON array of arrays of exact numbers.
pub fn rational_rows(v: &Value, path: &str) -> Read<Vec<Vec<BigRational>>> {
    array(v, path)?
        .iter()
        .enumerate()
        .map(|(k, x)| rational_vec(x, &format!("{path}[{k}]")))
        .collect()
}

/// A non-negative JSON integer (indices, sizes, counts).
pub fn index(v: &Value, path: &str) -> Read<usize> {
    match v.as_u64() {
        Some(k) => usize::try_from(k).or_else(|_| bad(format!("{path}: {k} is too large"))),
        None => bad(format!(
            "{path}: expected a non-negative integer, found {}",
            short(v)
        )),
    }
}

/// A JSON array of non-negative integers.
pub fn index_vec(v: &Value, path: &str) -> Read<Vec<usize>> {
    array(v, path)?
        .iter()
        .enumerate()
        .map(|(k, x)| index(x, &format!("{path}[{k}]")))
        .collect()
}

/// A JSON array.
pub fn array<'a>(v: &'a Value, path: &str) -> Read<&'a Vec<Value>> {
    match v {
        Value::Array(a) => Ok(a),
        other => bad(format!("{path}: expected an array, found {}", kind(other))),
    }
}

/// A JSON object.
pub fn object<'a>(v: &'a Value, path: &str) -> Read<&'a Map<String, Value>> {
    match v {
        Value::Object(o) => Ok(o),
        other => bad(format!("{path}: expected an object, found {}", kind(other))),
    }
}

/// A required field of an object.
pub fn field<'a>(o: &'a Map<String, Value>, name: &str, path: &str) -> Read<&'a Value> {
    match o.get(name) {
        Some(v) => Ok(v),
        None => bad(format!("{path}: missing field \"{name}\"")),
    }
}

/// A JSON string.
pub fn string<'a>(v: &'a Value, path: &str) -> Read<&'a str> {
    match v {
        Value::String(s) => Ok(s),
        other => bad(format!("{path}: expected a string, found {}", kind(other))),
    }
}

/// A triple `[i, j, value]` (sparse matrix entry).
pub fn triple(v: &Value, path: &str) -> Read<(usize, usize, BigRational)> {
    let a = array(v, path)?;
    if a.len() != 3 {
        return bad(format!(
            "{path}: expected [row, column, value], found an array of length {}",
            a.len()
        ));
    }
    Ok((
        index(&a[0], &format!("{path}[0]"))?,
        index(&a[1], &format!("{path}[1]"))?,
        rational(&a[2], &format!("{path}[2]"))?,
    ))
}

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

fn short(v: &Value) -> String {
    let s = v.to_string();
    if s.chars().count() > 40 {
        format!("{}…", s.chars().take(40).collect::<String>())
    } else {
        s
    }
}

/// Exact rational in the output syntax (`p` or `p/q`).
pub fn show(x: &BigRational) -> String {
    if x.denom().is_one() {
        x.numer().to_string()
    } else {
        format!("{}/{}", x.numer(), x.denom())
    }
}

/// A vector as `(a, b, ...)` in the output syntax, for failure messages.
pub fn show_vec(v: &[BigRational]) -> String {
    let parts: Vec<String> = v.iter().map(show).collect();
    format!("({})", parts.join(", "))
}

/// `Σ_k a_k b_k`.
pub fn dot(a: &[BigRational], b: &[BigRational]) -> BigRational {
    a.iter()
        .zip(b)
        .fold(BigRational::zero(), |acc, (x, y)| acc + x * y)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(p: i64, r: i64) -> BigRational {
        BigRational::new(p.into(), r.into())
    }

    #[test]
    fn canonical_numbers_parse() {
        assert_eq!(parse_rational("0"), Ok(q(0, 1)));
        assert_eq!(parse_rational("-7"), Ok(q(-7, 1)));
        assert_eq!(parse_rational("3/4"), Ok(q(3, 4)));
        assert_eq!(parse_rational("-1/3"), Ok(q(-1, 3)));
        let big = "123456789012345678901234567891/2";
        assert!(parse_rational(big).is_ok());
        assert_eq!(parse_rational("5/1024"), Ok(q(5, 1024)));
        assert_eq!(parse_rational("-5/6"), Ok(q(-5, 6)));
    }

    #[test]
    fn non_canonical_numbers_are_refused() {
        for s in [
            "", "-", "+1", "01", "-0", "1/1", "2/4", "6/1024", "-2/8", "6/9", "1/0", "1/-2", "0/5",
            "1.5", "1e3", " 1", "1/", "/2", "1/2/3", "0x10", "1/01",
        ] {
            assert!(parse_rational(s).is_err(), "{s:?} accepted");
        }
    }

    #[test]
    fn json_numbers_are_refused_with_the_reason() {
        let e = rational(&serde_json::json!(0.5), "x[0]").unwrap_err();
        assert!(e.0.contains("x[0]") && e.0.contains("JSON number"), "{e}");
        let e = rational(&serde_json::json!(1), "y").unwrap_err();
        assert!(e.0.contains("cannot be checked exactly"), "{e}");
    }
}
