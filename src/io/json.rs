//! JSON reader.
//!
//! Accepted shapes:
//! - `{"vertices": [[x…]…], "rays": [[r…]…]}` — either field may be absent, not both (and
//!   together they need at least one row); vertices come first in the rows, then rays;
//! - `{"inequalities": [[b, a1…ad]…]}` meaning `a·y ≤ b`;
//! - a top-level array of arrays, read as `{"vertices": …}`.
//!
//! When both `vertices`/`rays` and `inequalities` are present (as in the output of
//! [`write_json`](super::write_json)), the generators win. Other fields are ignored.
//! Entries are JSON numbers or strings in our syntax (`"1/3"`, `"0.1"`).
//!
//! **Exactness of JSON numbers.** serde_json without its `arbitrary_precision` feature
//! turns every non-integer JSON number into an `f64`, losing the literal (`0.1` would be
//! recoverable, `0.12345678901234567890` or `1e400` would not). So this module has its own
//! small JSON scanner that keeps the *text* of each number literal and reads it with
//! [`parse_number`](super::parse_number): `0.1` is exactly `1/10`, any number of digits.
//! The scanner follows RFC 8259 (strings with escapes, `true`/`false`/`null`, no trailing
//! commas, no comments), tracks line and column for errors and the line of each row, limits
//! the nesting depth ([`ReadLimits::max_json_depth`]) and rejects duplicate keys.

use super::error::{ErrorKind, ParseError};
use super::number::{parse_number_with, snippet};
use super::{Parsed, ReadLimits, Rows};
use crate::polytope::{Generator, Inequality};
use crate::scalar::ExactScalar;

/// A JSON value with the 1-based line where it starts.
#[derive(Debug)]
struct Node {
    line: usize,
    value: Value,
}

#[derive(Debug)]
enum Value {
    Null,
    Bool,
    /// The literal text of a number.
    Number(String),
    String(String),
    Array(Vec<Node>),
    Object(Vec<(String, Node)>),
}

impl Value {
    fn type_name(&self) -> &'static str {
        match self {
            Value::Null => "null",
            Value::Bool => "a boolean",
            Value::Number(_) => "a number",
            Value::String(_) => "a string",
            Value::Array(_) => "an array",
            Value::Object(_) => "an object",
        }
    }
}

struct Scanner<'a> {
    src: &'a [u8],
    text: &'a str,
    pos: usize,
    line: usize,
    line_start: usize,
    max_depth: usize,
}

impl<'a> Scanner<'a> {
    fn error(&self, message: impl Into<String>) -> ParseError {
        let col = self
            .text
            .get(self.line_start..self.pos.min(self.text.len()))
            .map(|s| s.chars().count())
            .unwrap_or(0)
            + 1;
        ParseError::at(
            self.line,
            ErrorKind::Json {
                column: col,
                message: message.into(),
            },
        )
    }

    fn peek(&self) -> Option<u8> {
        self.src.get(self.pos).copied()
    }

    fn skip_ws(&mut self) {
        while let Some(b) = self.peek() {
            match b {
                b' ' | b'\t' | b'\r' => self.pos += 1,
                b'\n' => {
                    self.pos += 1;
                    self.line += 1;
                    self.line_start = self.pos;
                }
                _ => break,
            }
        }
    }

    fn expect_word(&mut self, w: &str, v: Value) -> Result<Value, ParseError> {
        if self.src[self.pos..].starts_with(w.as_bytes()) {
            self.pos += w.len();
            Ok(v)
        } else {
            Err(self.error("unexpected character"))
        }
    }

    fn value(&mut self, depth: usize) -> Result<Node, ParseError> {
        self.skip_ws();
        let line = self.line;
        let value = match self.peek() {
            None => return Err(self.error("unexpected end of input, expected a value")),
            Some(b'{') => self.object(depth + 1)?,
            Some(b'[') => self.array(depth + 1)?,
            Some(b'"') => Value::String(self.string()?),
            Some(b't') => self.expect_word("true", Value::Bool)?,
            Some(b'f') => self.expect_word("false", Value::Bool)?,
            Some(b'n') => self.expect_word("null", Value::Null)?,
            Some(b'-' | b'0'..=b'9') => Value::Number(self.number()?),
            Some(_) => return Err(self.error("unexpected character, expected a value")),
        };
        Ok(Node { line, value })
    }

    fn enter(&self, depth: usize) -> Result<(), ParseError> {
        if depth > self.max_depth {
            Err(self.error(format!(
                "nested deeper than the limit of {} (ReadLimits::max_json_depth)",
                self.max_depth
            )))
        } else {
            Ok(())
        }
    }

    fn array(&mut self, depth: usize) -> Result<Value, ParseError> {
        self.enter(depth)?;
        self.pos += 1; // '['
        let mut items = Vec::new();
        self.skip_ws();
        if self.peek() == Some(b']') {
            self.pos += 1;
            return Ok(Value::Array(items));
        }
        loop {
            items.push(self.value(depth)?);
            self.skip_ws();
            match self.peek() {
                Some(b',') => self.pos += 1,
                Some(b']') => {
                    self.pos += 1;
                    return Ok(Value::Array(items));
                }
                _ => return Err(self.error("expected `,` or `]`")),
            }
        }
    }

    fn object(&mut self, depth: usize) -> Result<Value, ParseError> {
        self.enter(depth)?;
        self.pos += 1; // '{'
        let mut fields: Vec<(String, Node)> = Vec::new();
        self.skip_ws();
        if self.peek() == Some(b'}') {
            self.pos += 1;
            return Ok(Value::Object(fields));
        }
        loop {
            self.skip_ws();
            if self.peek() != Some(b'"') {
                return Err(self.error("expected a string key"));
            }
            let key_err = self.error("duplicate key");
            let key = self.string()?;
            if fields.iter().any(|(k, _)| *k == key) {
                return Err(match key_err.kind {
                    ErrorKind::Json { column, .. } => ParseError::at(
                        key_err.line.unwrap_or(self.line),
                        ErrorKind::Json {
                            column,
                            message: format!("duplicate key \"{}\"", snippet(&key, 40)),
                        },
                    ),
                    _ => key_err,
                });
            }
            self.skip_ws();
            if self.peek() != Some(b':') {
                return Err(self.error("expected `:`"));
            }
            self.pos += 1;
            let v = self.value(depth)?;
            fields.push((key, v));
            self.skip_ws();
            match self.peek() {
                Some(b',') => self.pos += 1,
                Some(b'}') => {
                    self.pos += 1;
                    return Ok(Value::Object(fields));
                }
                _ => return Err(self.error("expected `,` or `}`")),
            }
        }
    }

    fn hex4(&mut self) -> Result<u32, ParseError> {
        let mut v = 0u32;
        for _ in 0..4 {
            let d = self
                .peek()
                .and_then(|b| (b as char).to_digit(16))
                .ok_or_else(|| self.error("expected 4 hex digits after \\u"))?;
            v = v * 16 + d;
            self.pos += 1;
        }
        Ok(v)
    }

    fn string(&mut self) -> Result<String, ParseError> {
        self.pos += 1; // opening quote
        let mut out = String::new();
        loop {
            let start = self.pos;
            while let Some(b) = self.peek() {
                if b == b'"' || b == b'\\' || b < 0x20 {
                    break;
                }
                self.pos += 1;
            }
            // `start..pos` is on char boundaries: only ASCII bytes stop the loop.
            out.push_str(self.text.get(start..self.pos).unwrap_or(""));
            match self.peek() {
                None => return Err(self.error("unterminated string")),
                Some(b'"') => {
                    self.pos += 1;
                    return Ok(out);
                }
                Some(b'\\') => {
                    self.pos += 1;
                    let c = match self.peek() {
                        Some(b'"') => '"',
                        Some(b'\\') => '\\',
                        Some(b'/') => '/',
                        Some(b'b') => '\u{8}',
                        Some(b'f') => '\u{c}',
                        Some(b'n') => '\n',
                        Some(b'r') => '\r',
                        Some(b't') => '\t',
                        Some(b'u') => {
                            self.pos += 1;
                            let hi = self.hex4()?;
                            let code = if (0xD800..0xDC00).contains(&hi) {
                                if !self.src[self.pos..].starts_with(b"\\u") {
                                    return Err(self.error("unpaired surrogate in \\u escape"));
                                }
                                self.pos += 2;
                                let lo = self.hex4()?;
                                if !(0xDC00..0xE000).contains(&lo) {
                                    return Err(self.error("unpaired surrogate in \\u escape"));
                                }
                                0x10000 + ((hi - 0xD800) << 10) + (lo - 0xDC00)
                            } else {
                                hi
                            };
                            let c = char::from_u32(code)
                                .ok_or_else(|| self.error("invalid \\u escape"))?;
                            out.push(c);
                            continue;
                        }
                        _ => return Err(self.error("invalid escape")),
                    };
                    self.pos += 1;
                    out.push(c);
                }
                Some(_) => return Err(self.error("control character in string")),
            }
        }
    }

    /// A number literal per RFC 8259, returned as text.
    fn number(&mut self) -> Result<String, ParseError> {
        let start = self.pos;
        if self.peek() == Some(b'-') {
            self.pos += 1;
        }
        let digits = |s: &mut Self| {
            let p = s.pos;
            while s.peek().is_some_and(|b| b.is_ascii_digit()) {
                s.pos += 1;
            }
            s.pos - p
        };
        match self.peek() {
            Some(b'0') => self.pos += 1,
            Some(b'1'..=b'9') => {
                digits(self);
            }
            _ => return Err(self.error("invalid number")),
        }
        if self.peek() == Some(b'.') {
            self.pos += 1;
            if digits(self) == 0 {
                return Err(self.error("invalid number: no digits after `.`"));
            }
        }
        if matches!(self.peek(), Some(b'e' | b'E')) {
            self.pos += 1;
            if matches!(self.peek(), Some(b'+' | b'-')) {
                self.pos += 1;
            }
            if digits(self) == 0 {
                return Err(self.error("invalid number: no digits in the exponent"));
            }
        }
        Ok(self.text.get(start..self.pos).unwrap_or("").to_string())
    }
}

/// Parses a whole JSON document into a positioned tree.
fn parse_document(text: &str, max_depth: usize) -> Result<Node, ParseError> {
    let mut s = Scanner {
        src: text.as_bytes(),
        text,
        pos: 0,
        line: 1,
        line_start: 0,
        max_depth,
    };
    s.skip_ws();
    if s.peek().is_none() {
        return Err(ParseError::nowhere(ErrorKind::Empty));
    }
    let v = s.value(0)?;
    s.skip_ws();
    if s.peek().is_some() {
        return Err(s.error("trailing characters after the JSON value"));
    }
    Ok(v)
}

fn shape(line: usize, message: String) -> ParseError {
    ParseError::at(line, ErrorKind::JsonShape { message })
}

/// Reads the rows of one field: an array of arrays of numbers, all of length `*len`
/// (fixed by the first row seen when `None`).
fn rows_of<Q: ExactScalar>(
    key: &'static str,
    node: &Node,
    len: &mut Option<usize>,
    limits: &ReadLimits,
    out: &mut Vec<(Vec<Q>, usize)>,
) -> Result<(), ParseError> {
    let Value::Array(rows) = &node.value else {
        return Err(shape(
            node.line,
            format!(
                "`{key}` must be an array of rows, found {}",
                node.value.type_name()
            ),
        ));
    };
    if rows.len().saturating_add(out.len()) > limits.max_rows {
        return Err(ParseError::at(
            node.line,
            ErrorKind::LimitExceeded {
                what: "the number of rows",
                value: (rows.len() + out.len()).to_string(),
                limit: limits.max_rows,
            },
        ));
    }
    for (row, r) in rows.iter().enumerate() {
        let Value::Array(entries) = &r.value else {
            return Err(shape(
                r.line,
                format!(
                    "`{key}` row {row} must be an array of numbers, found {}",
                    r.value.type_name()
                ),
            ));
        };
        let expected = *len.get_or_insert(entries.len());
        if entries.len() != expected {
            return Err(ParseError::at(
                r.line,
                ErrorKind::JsonRowLength {
                    key,
                    row,
                    expected,
                    got: entries.len(),
                },
            ));
        }
        if entries.len() > limits.max_columns {
            return Err(ParseError::at(
                r.line,
                ErrorKind::LimitExceeded {
                    what: "the row length",
                    value: entries.len().to_string(),
                    limit: limits.max_columns,
                },
            ));
        }
        let mut v = Vec::with_capacity(entries.len());
        for (entry, e) in entries.iter().enumerate() {
            let text = match &e.value {
                Value::Number(t) | Value::String(t) => t,
                other => {
                    return Err(shape(
                        e.line,
                        format!(
                        "`{key}` row {row} entry {entry} must be a number or a string, found {}",
                        other.type_name()
                    ),
                    ))
                }
            };
            let x = parse_number_with::<Q>(text, &limits.number).map_err(|error| {
                ParseError::at(
                    e.line,
                    ErrorKind::JsonBadNumber {
                        key,
                        row,
                        entry,
                        error,
                    },
                )
            })?;
            v.push(x);
        }
        out.push((v, r.line));
    }
    Ok(())
}

/// Reads the crate's JSON format with the default [`ReadLimits`].
///
/// Accepted shapes: `{"vertices": [[x…]…], "rays": [[r…]…]}` (either may be absent, not
/// both; the rows are the vertices then the rays); `{"inequalities": [[b, a1…ad]…]}`
/// meaning `a·y ≤ b`; a top-level array of arrays, read as vertices. When generators and
/// inequalities are both present (as in [`write_json`](super::write_json) output) the
/// generators win; other fields are ignored. Entries are JSON numbers or strings in the
/// syntax of [`parse_number`](super::parse_number).
///
/// JSON numbers are read **exactly from their literal text** by a small dedicated scanner
/// (serde_json without `arbitrary_precision` would round non-integers to `f64`):
/// `0.1` is `1/10`, `1e400` is `10^400`. The scanner follows RFC 8259, reports line and
/// column, limits the nesting depth and rejects duplicate keys.
///
/// ```
/// use polardual::io::{read_json, Rows};
/// use polardual::{Inequality, Rational, Scalar};
/// let p = read_json::<Rational>(r#"{"inequalities": [["1", 0.5, -2]]}"#).unwrap();
/// assert_eq!(p.rows, Rows::Inequalities(vec![Inequality {
///     a: vec![Rational::from_ratio(1, 2), Rational::from_i64(-2)],
///     b: Rational::from_i64(1),
/// }]));
/// ```
pub fn read_json<Q: ExactScalar>(text: &str) -> Result<Parsed<Q>, ParseError> {
    read_json_with(text, &ReadLimits::default())
}

/// [`read_json`] with explicit limits.
pub fn read_json_with<Q: ExactScalar>(
    text: &str,
    limits: &ReadLimits,
) -> Result<Parsed<Q>, ParseError> {
    let doc = parse_document(text, limits.max_json_depth)?;
    let (vertices, rays, inequalities): (Option<&Node>, Option<&Node>, Option<&Node>) =
        match &doc.value {
            Value::Array(_) => (Some(&doc), None, None),
            Value::Object(fields) => {
                let find = |k: &str| fields.iter().find(|(key, _)| key == k).map(|(_, n)| n);
                (find("vertices"), find("rays"), find("inequalities"))
            }
            other => {
                return Err(shape(
                    doc.line,
                    format!(
                        "expected an object with `vertices`/`rays` or `inequalities`, found {}",
                        other.type_name()
                    ),
                ))
            }
        };
    let mut len = None;
    if vertices.is_some() || rays.is_some() {
        let mut points = Vec::new();
        let mut dirs = Vec::new();
        if let Some(v) = vertices {
            rows_of::<Q>("vertices", v, &mut len, limits, &mut points)?;
        }
        if let Some(r) = rays {
            rows_of::<Q>("rays", r, &mut len, limits, &mut dirs)?;
        }
        let d = len.unwrap_or(0);
        if points.is_empty() && dirs.is_empty() {
            return Err(shape(
                doc.line,
                "no rows: `vertices` and `rays` are empty".into(),
            ));
        }
        if d == 0 {
            return Err(shape(
                doc.line,
                "rows must have at least one coordinate".into(),
            ));
        }
        let mut lines = Vec::new();
        let mut gens = Vec::new();
        for (v, l) in points {
            gens.push(Generator::Point(v));
            lines.push(l);
        }
        for (r, l) in dirs {
            gens.push(Generator::Ray(r));
            lines.push(l);
        }
        return Ok(Parsed {
            file: "<input>".to_string(),
            dim: d,
            rows: Rows::Generators(gens),
            lines,
            linearity: Vec::new(),
        });
    }
    let Some(h) = inequalities else {
        return Err(shape(
            doc.line,
            "expected a field `vertices`, `rays` or `inequalities`".into(),
        ));
    };
    let mut rows = Vec::new();
    rows_of::<Q>("inequalities", h, &mut len, limits, &mut rows)?;
    if rows.is_empty() {
        return Err(shape(h.line, "no rows: `inequalities` is empty".into()));
    }
    if len.unwrap_or(0) < 2 {
        return Err(shape(
            h.line,
            "an inequality row [b, a1, …, ad] needs at least 2 entries".into(),
        ));
    }
    let mut lines = Vec::new();
    let mut ineqs = Vec::new();
    for (mut r, l) in rows {
        let a = r.split_off(1);
        let Some(b) = r.pop() else { continue };
        ineqs.push(Inequality { a, b });
        lines.push(l);
    }
    Ok(Parsed {
        file: "<input>".to_string(),
        dim: len.unwrap_or(1) - 1,
        rows: Rows::Inequalities(ineqs),
        lines,
        linearity: Vec::new(),
    })
}
