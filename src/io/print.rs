//! How numbers are printed by the command line's writers ([`super::report`]): exact values
//! as `"p/q"` strings in lowest terms, `f64` as JSON numbers and as the shortest text that
//! reads back to the same `f64`.

use crate::scalar::{Rational, Scalar};
use serde_json::Value;

/// How a number is printed: exact values as `"p/q"` strings, `f64` as JSON numbers.
pub trait Print: Scalar {
    /// The JSON value.
    fn json(&self) -> Value;
    /// The text form.
    fn text(&self) -> String;
    /// An exact input value (a vertex, the point x) in this representation.
    fn of(q: &Rational) -> Self;
}

impl Print for Rational {
    /// The string `"p/q"` (`"p"` when `q = 1`).
    fn json(&self) -> Value {
        Value::String(self.to_exact_string())
    }
    /// `p/q` (`p` when `q = 1`).
    fn text(&self) -> String {
        self.to_exact_string()
    }
    fn of(q: &Rational) -> Self {
        q.clone()
    }
}

impl Print for f64 {
    /// A JSON number (`null` for a non-finite value, which the writers never receive).
    fn json(&self) -> Value {
        serde_json::Number::from_f64(*self).map_or(Value::Null, Value::Number)
    }
    /// The shortest text that reads back to the same `f64` (Rust's formatting), in
    /// exponent form outside `[1e-5, 1e16)` so that `1e-91` is not 91 zeros long.
    fn text(&self) -> String {
        let a = self.abs();
        if *self == 0.0 || (1e-5..1e16).contains(&a) || !a.is_finite() {
            format!("{self}")
        } else {
            format!("{self:e}")
        }
    }
    /// The nearest `f64`.
    fn of(q: &Rational) -> Self {
        q.to_f64()
    }
}

/// A JSON array of the numbers of `v`.
pub fn json_vec<T: Print>(v: &[T]) -> Value {
    Value::Array(v.iter().map(Print::json).collect())
}

/// A JSON array of exact input values `v`, printed as `T` ([`Print::of`]).
pub fn json_exact_vec<T: Print>(v: &[Rational]) -> Value {
    Value::Array(v.iter().map(|q| T::of(q).json()).collect())
}

/// A JSON array of arrays of the numbers of `m`.
pub fn json_mat<T: Print>(m: &[Vec<T>]) -> Value {
    Value::Array(m.iter().map(|r| json_vec(r)).collect())
}

/// The text forms of the numbers of `v`, joined by `sep`.
pub fn text_vec<T: Print>(v: &[T], sep: &str) -> String {
    v.iter().map(Print::text).collect::<Vec<_>>().join(sep)
}
