//! Reading another implementation's values (`check --values VALS`, `--gradients GRADS`) as
//! a stream, one row per point, in bounded memory.
//!
//! Accepted forms (decided by the first non-blank character of the file):
//!
//! - **Plain rows** (text): one row of numbers per point, separated by commas and/or
//!   whitespace, in the exact number syntax (`0.25`, `2.5e-1`, `1/4`, `-3`); blank lines
//!   and `#` comments are skipped.
//! - **`coords` text output** (`polardual coords FILE --points PTS [--f64] [--gradient]`):
//!   the same, where a row may start with the location word (`interior`, `boundary`,
//!   `vertex`, `exterior`) and may continue with a `rays` section (the ray coefficients)
//!   and a `gradients` section (one comma-separated gradient per coordinate, or `none`).
//!   The `#` header lines are comments. A row `none` (or `LOCATION none`) is a row
//!   without values: a gradients row for a point that has no gradient.
//! - **JSON array of arrays** (first character `[`): `[[0.25, "3/4"], …]`, read by
//!   [`PointReader`].
//! - **`coords --json` output** (first character `{`): the document as `coords` prints it,
//!   one point object per line; each line that holds an object with `"coordinates"` is a
//!   row (its `"ray_coordinates"` and `"gradients"` too), the other lines are skipped.
//!
//! Numbers in text are read exactly as written (`0.1` is `1/10`); JSON numbers are read as
//! the `f64` they denote, converted exactly. `NaN`, `inf`, `infinity` (any case and sign)
//! and JSON `null` are refused with [`ValuesErrorKind::NotFinite`], naming the entry.

use super::Rational;
use crate::io::{parse_number_with, PointReader, PointsError, PointsLimits};
use crate::scalar::Scalar;
use crate::wachspress::Location;
use serde_json::Value;
use std::io::BufRead;

/// One row of a values file.
#[derive(Clone, Debug, PartialEq)]
pub struct ValuesRow {
    /// 0-based index of the row (counting rows, not lines).
    pub index: usize,
    /// 1-based line of the row (for JSON arrays: where the row starts).
    pub line: usize,
    /// The location word of a `coords` row, when there is one.
    pub location: Option<Location>,
    /// The values (for a `coords` row: the coordinates).
    pub values: Vec<Rational>,
    /// The `rays` section of a `coords` row.
    pub rays: Option<Vec<Rational>>,
    /// The `gradients` section of a `coords` row, flattened (gradient by gradient);
    /// `Some(empty)` for `gradients none`.
    pub gradients: Option<Vec<Rational>>,
}

/// Why a row of a values file cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum ValuesErrorKind {
    /// An entry that is NaN or infinite.
    #[error("{section}entry {} is {text}, not a finite number", entry + 1)]
    NotFinite {
        /// The 0-based entry within its section.
        entry: usize,
        /// The text of the entry.
        text: String,
        /// The section (`""`, `"rays "`, `"gradients "`).
        section: &'static str,
    },
    /// An entry that is not a number.
    #[error("{section}entry {}: {message}", entry + 1)]
    BadNumber {
        /// The 0-based entry within its section.
        entry: usize,
        /// Why.
        message: String,
        /// The section (`""`, `"rays "`, `"gradients "`).
        section: &'static str,
    },
    /// A row with no values.
    #[error("the row has no values")]
    EmptyRow,
    /// A row with more entries than the limit.
    #[error("the row has more than {limit} entries")]
    TooManyEntries {
        /// The limit.
        limit: usize,
    },
    /// A line longer than the limit, or a run of blank lines and comments longer than it.
    #[error("the line (with the blank lines and comments before it) is longer than {limit} bytes")]
    RowTooLong {
        /// The limit.
        limit: usize,
    },
    /// Not UTF-8.
    #[error("the line is not valid UTF-8 text")]
    NotUtf8,
    /// A malformed `coords --json` line.
    #[error("invalid JSON point object: {0}")]
    Json(String),
    /// An error of the JSON array reader.
    #[error("{0}")]
    Points(String),
    /// The operating system could not read the file.
    #[error("cannot read: {0}")]
    Read(#[from] std::io::Error),
}

/// An error of [`ValuesReader`]; `Display` is one line `FILE:LINE: cause`.
#[derive(Debug, thiserror::Error)]
#[error("{file}{}: {kind}", line.map_or_else(String::new, |l| format!(":{l}")))]
pub struct ValuesError {
    /// The file name as given.
    pub file: String,
    /// The 1-based line, when known.
    pub line: Option<usize>,
    /// What is wrong.
    pub kind: ValuesErrorKind,
}

enum Mode<R> {
    Start(Option<R>),
    Text(R),
    CoordsJson(R),
    Array(Box<PointReader<R, Rational>>),
    Done,
}

/// An iterator over the rows of a values file, one at a time; stops after the first error.
pub struct ValuesReader<R> {
    file: String,
    mode: Mode<R>,
    limits: PointsLimits,
    line: usize,
    rows: usize,
    bytes: u64,
    /// Bytes since the end of the last row.
    gap: u64,
    buf: Vec<u8>,
}

fn is_not_finite(tok: &str) -> bool {
    let t = tok.trim_start_matches(['+', '-']).to_ascii_lowercase();
    t == "nan" || t == "inf" || t == "infinity"
}

/// Parses a run of numbers separated by commas and/or whitespace.
fn parse_numbers(
    text: &str,
    section: &'static str,
    limits: &PointsLimits,
    out: &mut Vec<Rational>,
) -> Result<(), ValuesErrorKind> {
    let start = out.len();
    for tok in text.split(|c: char| c == ',' || c.is_whitespace()) {
        if tok.is_empty() {
            continue;
        }
        let entry = out.len() - start;
        if out.len() >= limits.max_columns {
            return Err(ValuesErrorKind::TooManyEntries {
                limit: limits.max_columns,
            });
        }
        if is_not_finite(tok) {
            return Err(ValuesErrorKind::NotFinite {
                entry,
                text: tok.to_string(),
                section,
            });
        }
        let q = parse_number_with::<Rational>(tok, &limits.number).map_err(|e| {
            ValuesErrorKind::BadNumber {
                entry,
                message: e.to_string(),
                section,
            }
        })?;
        out.push(q);
    }
    Ok(())
}

fn location_word(w: &str) -> Option<Location> {
    match w {
        "interior" => Some(Location::Interior),
        "boundary" => Some(Location::Boundary),
        "vertex" => Some(Location::Vertex),
        "exterior" => Some(Location::Exterior),
        _ => None,
    }
}

/// The byte offset of `kw` as a whole whitespace-separated word of `s`.
fn word_offset(s: &str, kw: &str) -> Option<usize> {
    let b = s.as_bytes();
    let mut from = 0;
    while let Some(p) = s[from..].find(kw) {
        let at = from + p;
        let end = at + kw.len();
        let before = at == 0 || b[at - 1].is_ascii_whitespace();
        let after = end == b.len() || b[end].is_ascii_whitespace();
        if before && after {
            return Some(at);
        }
        from = end;
    }
    None
}

/// What a text or JSON row holds: location, values, rays, gradients.
type RowParts = (
    Option<Location>,
    Vec<Rational>,
    Option<Vec<Rational>>,
    Option<Vec<Rational>>,
);

/// One text row (comment already removed).
fn parse_text_row(text: &str, limits: &PointsLimits) -> Result<RowParts, ValuesErrorKind> {
    let mut rest = text.trim();
    let first = rest.split_ascii_whitespace().next().unwrap_or("");
    let location = location_word(first);
    if location.is_some() {
        rest = rest[first.len()..].trim_start();
    }
    // split off the `gradients` and `rays` sections (keywords as whole words)
    let find = word_offset;
    let (head, grads) = match find(rest, "gradients") {
        Some(at) => (&rest[..at], Some(&rest[at + "gradients".len()..])),
        None => (rest, None),
    };
    let (vals, rays) = match find(head, "rays") {
        Some(at) => (&head[..at], Some(&head[at + "rays".len()..])),
        None => (head, None),
    };
    if grads.is_none() && vals.trim() == "none" {
        // a gradients row without a gradient (a boundary point)
        return Ok((location, Vec::new(), None, Some(Vec::new())));
    }
    let mut values = Vec::new();
    parse_numbers(vals, "", limits, &mut values)?;
    if values.is_empty() {
        return Err(ValuesErrorKind::EmptyRow);
    }
    let rays = match rays {
        Some(t) => {
            let mut r = Vec::new();
            parse_numbers(t, "rays ", limits, &mut r)?;
            Some(r)
        }
        None => None,
    };
    let gradients = match grads {
        Some(t) if t.trim() == "none" => Some(Vec::new()),
        Some(t) => {
            let mut g = Vec::new();
            parse_numbers(t, "gradients ", limits, &mut g)?;
            Some(g)
        }
        None => None,
    };
    Ok((location, values, rays, gradients))
}

fn json_numbers(
    v: Option<&Value>,
    section: &'static str,
    out: &mut Vec<Rational>,
    limits: &PointsLimits,
) -> Result<(), ValuesErrorKind> {
    let Some(v) = v else { return Ok(()) };
    let items: Vec<&Value> = match v {
        Value::Array(a) => a
            .iter()
            .flat_map(|x| match x {
                Value::Array(inner) => inner.iter().collect::<Vec<_>>(),
                other => vec![other],
            })
            .collect(),
        Value::Null => return Ok(()),
        _ => return Err(ValuesErrorKind::Json(format!("{section}is not an array"))),
    };
    for (entry, x) in items.into_iter().enumerate() {
        if out.len() >= limits.max_columns {
            return Err(ValuesErrorKind::TooManyEntries {
                limit: limits.max_columns,
            });
        }
        let q = match x {
            Value::Number(n) => n.as_f64().and_then(Rational::from_f64),
            Value::String(s) if is_not_finite(s) => None,
            Value::String(s) => Some(parse_number_with::<Rational>(s, &limits.number).map_err(
                |e| ValuesErrorKind::BadNumber {
                    entry,
                    message: e.to_string(),
                    section,
                },
            )?),
            _ => None,
        };
        match q {
            Some(q) => out.push(q),
            None => {
                return Err(ValuesErrorKind::NotFinite {
                    entry,
                    text: x.to_string(),
                    section,
                })
            }
        }
    }
    Ok(())
}

impl<R: BufRead> ValuesReader<R> {
    /// A reader of `src`, named `file` in errors, with the default limits.
    pub fn new(file: &str, src: R) -> Self {
        Self::with_limits(file, src, PointsLimits::default())
    }

    /// A reader with explicit limits (row length, entries per row, number sizes).
    pub fn with_limits(file: &str, src: R, limits: PointsLimits) -> Self {
        ValuesReader {
            file: file.to_string(),
            mode: Mode::Start(Some(src)),
            limits,
            line: 0,
            rows: 0,
            bytes: 0,
            gap: 0,
            buf: Vec::new(),
        }
    }

    /// Bytes consumed so far (for a progress bar; JSON arrays count from the reader).
    pub fn bytes_read(&self) -> u64 {
        match &self.mode {
            Mode::Array(r) => r.bytes_read(),
            _ => self.bytes,
        }
    }

    fn fail(&mut self, line: Option<usize>, kind: ValuesErrorKind) -> ValuesError {
        self.mode = Mode::Done;
        ValuesError {
            file: self.file.clone(),
            line,
            kind,
        }
    }

    /// Reads one line (bounded) into `buf`; `Ok(false)` at the end.
    fn read_line(src: &mut R, buf: &mut Vec<u8>, limit: usize) -> Result<bool, ValuesErrorKind> {
        buf.clear();
        let n = std::io::Read::take(&mut *src, limit as u64 + 1).read_until(b'\n', buf)?;
        if n == 0 {
            return Ok(false);
        }
        if buf.last() == Some(&b'\n') {
            buf.pop();
        } else if buf.len() > limit {
            return Err(ValuesErrorKind::RowTooLong { limit });
        }
        if buf.len() > limit {
            return Err(ValuesErrorKind::RowTooLong { limit });
        }
        Ok(true)
    }

    /// Cuts the next row of the text forms: reads lines up to the next one that holds a
    /// row, checking the length limits and UTF-8; returns its 1-based line and where the
    /// row's text is in `self.buf` (`None` at the end).
    fn cut_line(
        &mut self,
        json: bool,
    ) -> Option<Result<(usize, std::ops::Range<usize>), ValuesError>> {
        loop {
            let mut buf = std::mem::take(&mut self.buf);
            let r = match &mut self.mode {
                Mode::Text(src) | Mode::CoordsJson(src) => {
                    Self::read_line(src, &mut buf, self.limits.max_row_bytes)
                }
                _ => return None,
            };
            self.line += 1;
            let line = self.line;
            self.bytes += buf.len() as u64 + 1;
            // blank lines and comments count towards the next row's length, so an endless
            // run of them stops (as in `PointReader`)
            self.gap += buf.len() as u64 + 1;
            if self.gap > self.limits.max_row_bytes as u64 {
                let limit = self.limits.max_row_bytes;
                return Some(Err(
                    self.fail(Some(line), ValuesErrorKind::RowTooLong { limit })
                ));
            }
            match r {
                Ok(true) => {}
                Ok(false) => {
                    self.mode = Mode::Done;
                    return None;
                }
                Err(e) => return Some(Err(self.fail(Some(line), e))),
            }
            let span = match std::str::from_utf8(&buf) {
                Ok(text) if json => {
                    let t = text.trim().trim_end_matches(',');
                    if !(t.starts_with('{') && t.contains("\"coordinates\"")) {
                        None
                    } else {
                        let start = text.len() - text.trim_start().len();
                        Some(start..start + t.len())
                    }
                }
                Ok(text) => {
                    let t = text.split('#').next().unwrap_or("");
                    if t.trim().is_empty() {
                        None
                    } else {
                        Some(0..t.len())
                    }
                }
                Err(_) => return Some(Err(self.fail(Some(line), ValuesErrorKind::NotUtf8))),
            };
            self.buf = buf;
            if let Some(span) = span {
                return Some(Ok((line, span)));
            }
        }
    }

    fn next_line(&mut self, json: bool) -> Option<Result<ValuesRow, ValuesError>> {
        let (line, span) = match self.cut_line(json)? {
            Ok(x) => x,
            Err(e) => return Some(Err(e)),
        };
        let parsed = parse_row_text(self.buf.get(span).unwrap_or_default(), json, &self.limits);
        Some(match parsed {
            Ok(parts) => {
                self.rows += 1;
                self.gap = 0;
                Ok(row_of(self.rows - 1, line, parts))
            }
            Err(e) => Err(self.fail(Some(line), e)),
        })
    }

    /// What parsing the rows of [`ValuesReader::next_raw`] needs (the file name, the
    /// limits), to share with the threads that parse them.
    pub fn row_parser(&self) -> ValuesParser {
        ValuesParser {
            file: self.file.clone(),
            limits: self.limits.clone(),
        }
    }

    /// The next row **cut but not parsed**, for a batch whose rows are parsed by several
    /// threads ([`ValuesParser::parse`]): the text of a row of the text forms is appended
    /// to `buf` and returned as its span there; a row of a JSON array is returned parsed.
    /// What the reader checks before parsing (the length limits, UTF-8, the form) is
    /// checked here with the errors and lines of [`Iterator::next`]. After a row that does
    /// not parse the reader goes on cutting: the caller keeps the rows in order and stops
    /// at the first error, which is then the one [`Iterator::next`] gives.
    pub fn next_raw(&mut self, buf: &mut Vec<u8>) -> Option<Result<RawValues, ValuesError>> {
        if let Mode::Start(_) = self.mode {
            if let Err(e) = self.start()? {
                return Some(Err(e));
            }
        }
        let json = match &self.mode {
            Mode::Array(_) => return self.next_array().map(|r| r.map(RawValues::Parsed)),
            Mode::Text(_) => false,
            Mode::CoordsJson(_) => true,
            Mode::Start(_) | Mode::Done => return None,
        };
        let span = match self.cut_ascii_line(json, buf) {
            Some(x) => x,
            None => {
                let (line, span) = match self.cut_line(json)? {
                    Ok(x) => x,
                    Err(e) => return Some(Err(e)),
                };
                let start = buf.len();
                buf.extend_from_slice(self.buf.get(span).unwrap_or_default());
                (line, start..buf.len())
            }
        };
        let (line, span) = span;
        self.rows += 1;
        self.gap = 0;
        Some(Ok(RawValues::Text {
            index: self.rows - 1,
            line,
            json,
            span,
        }))
    }

    /// The common case of [`ValuesReader::cut_line`] for the plain text form, in one pass
    /// over the reader's buffer: while the next line is whole in it, ASCII and within the
    /// length limits (its own, and with the blank and comment lines before it), a blank
    /// or comment line is skipped and a row's text (before any `#`) is appended to `out`
    /// straight from the buffer; returns its 1-based line and its span in `out`. Anything
    /// else (the `coords --json` form, a line across the buffer's end, a limit, non-ASCII
    /// bytes, a read error, the end of the input) returns `None` with that line not
    /// consumed, for [`ValuesReader::cut_line`], which then gives the same rows, lines
    /// and errors.
    fn cut_ascii_line(
        &mut self,
        json: bool,
        out: &mut Vec<u8>,
    ) -> Option<(usize, std::ops::Range<usize>)> {
        let limit = self.limits.max_row_bytes;
        loop {
            let Mode::Text(src) = &mut self.mode else {
                return None;
            };
            if json {
                return None;
            }
            let avail = src.fill_buf().ok()?;
            let end = avail.iter().position(|&b| b == b'\n')?;
            let gap = self.gap.saturating_add(end as u64 + 1);
            if end > limit || gap > limit as u64 {
                return None;
            }
            let row = avail.get(..end)?;
            if !row.is_ascii() {
                return None;
            }
            let text = row.split(|&b| b == b'#').next().unwrap_or_default();
            // `str::trim`'s white space, in ASCII
            let blank = text
                .iter()
                .all(|b| matches!(b, b' ' | b'\t' | b'\n' | b'\r' | 0x0B | 0x0C));
            let start = out.len();
            if !blank {
                out.extend_from_slice(text);
            }
            src.consume(end + 1);
            self.line += 1;
            self.bytes += end as u64 + 1;
            self.gap = gap;
            if !blank {
                return Some((self.line, start..out.len()));
            }
        }
    }

    /// Decides the form from the first non-blank byte; `None` when already decided.
    fn start(&mut self) -> Option<Result<(), ValuesError>> {
        let Mode::Start(src) = &mut self.mode else {
            return None;
        };
        let mut src = src.take()?;
        // the first non-blank byte decides the form (not consumed)
        let first = loop {
            let avail = match src.fill_buf() {
                Ok(b) => b,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                Err(e) => return Some(Err(self.fail(None, e.into()))),
            };
            match avail.iter().position(|b| !b.is_ascii_whitespace()) {
                Some(p) => break Some(avail[p]),
                None if avail.is_empty() => break None,
                None => {
                    // blank bytes only: consume them, counting lines
                    let n = avail.len();
                    let nl = avail.iter().filter(|&&b| b == b'\n').count();
                    if self.bytes + n as u64 > self.limits.max_row_bytes as u64 {
                        let limit = self.limits.max_row_bytes;
                        return Some(Err(self.fail(None, ValuesErrorKind::RowTooLong { limit })));
                    }
                    self.bytes += n as u64;
                    self.line += nl;
                    src.consume(n);
                }
            }
        };
        self.mode = match first {
            Some(b'[') => {
                // the array reader counts lines from the start of what it is given
                let r = PointReader::with_limits(&self.file, src, None, self.limits.clone());
                Mode::Array(Box::new(r))
            }
            Some(b'{') => Mode::CoordsJson(src),
            _ => Mode::Text(src),
        };
        Some(Ok(()))
    }

    /// The next row of a JSON array of arrays.
    fn next_array(&mut self) -> Option<Result<ValuesRow, ValuesError>> {
        let Mode::Array(r) = &mut self.mode else {
            return None;
        };
        match r.next()? {
            Ok(p) => {
                self.rows += 1;
                Some(Ok(ValuesRow {
                    index: p.index,
                    line: p.line + self.line,
                    location: None,
                    values: p.coords,
                    rays: None,
                    gradients: None,
                }))
            }
            Err(e) => {
                let line = e.line.map(|l| l + self.line);
                if matches!(e.kind, crate::io::PointErrorKind::Empty) {
                    self.mode = Mode::Done;
                    return None;
                }
                let kind = points_error(e);
                Some(Err(self.fail(line, kind)))
            }
        }
    }
}

/// A row cut by [`ValuesReader::next_raw`], parsed later by [`ValuesParser::parse`].
#[derive(Clone, Debug, PartialEq)]
pub enum RawValues {
    /// A row of the text forms, not yet parsed: its text is `buf[span]` of the buffer
    /// given to [`ValuesReader::next_raw`].
    Text {
        /// 0-based index of the row.
        index: usize,
        /// 1-based line of the row.
        line: usize,
        /// Whether it is a line of `coords --json` output (else a text row).
        json: bool,
        /// Where its text is in the buffer.
        span: std::ops::Range<usize>,
    },
    /// A row of a JSON array, parsed while it was cut.
    Parsed(ValuesRow),
}

impl RawValues {
    /// The 1-based line of the row.
    pub fn line(&self) -> usize {
        match self {
            RawValues::Text { line, .. } => *line,
            RawValues::Parsed(r) => r.line,
        }
    }
}

/// Parses the rows cut by [`ValuesReader::next_raw`] with the reader's file name and
/// limits ([`ValuesReader::row_parser`]); it may be shared by threads.
#[derive(Clone, Debug)]
pub struct ValuesParser {
    file: String,
    limits: PointsLimits,
}

impl ValuesParser {
    /// The row as [`ValuesReader`]'s iterator gives it, or the error it would give at that
    /// row. `buf` is the buffer the row was cut into.
    pub fn parse(&self, row: RawValues, buf: &[u8]) -> Result<ValuesRow, ValuesError> {
        match row {
            RawValues::Parsed(r) => Ok(r),
            RawValues::Text {
                index,
                line,
                json,
                span,
            } => match parse_row_text(buf.get(span).unwrap_or_default(), json, &self.limits) {
                Ok(parts) => Ok(row_of(index, line, parts)),
                Err(kind) => Err(ValuesError {
                    file: self.file.clone(),
                    line: Some(line),
                    kind,
                }),
            },
        }
    }
}

/// The row of parsed parts.
fn row_of(index: usize, line: usize, parts: RowParts) -> ValuesRow {
    let (location, values, rays, gradients) = parts;
    ValuesRow {
        index,
        line,
        location,
        values,
        rays,
        gradients,
    }
}

/// Parses the text of one row (a `coords --json` point object when `json`): the one
/// parser of [`ValuesReader`]'s text rows, whichever thread runs it.
fn parse_row_text(
    text: &[u8],
    json: bool,
    limits: &PointsLimits,
) -> Result<RowParts, ValuesErrorKind> {
    let t = std::str::from_utf8(text).map_err(|_| ValuesErrorKind::NotUtf8)?;
    if json {
        json_row(t, limits)
    } else {
        parse_text_row(t, limits)
    }
}

fn json_row(t: &str, limits: &PointsLimits) -> Result<RowParts, ValuesErrorKind> {
    let v: Value = serde_json::from_str(t).map_err(|e| ValuesErrorKind::Json(e.to_string()))?;
    let location = v
        .get("location")
        .and_then(Value::as_str)
        .and_then(location_word);
    let mut values = Vec::new();
    json_numbers(v.get("coordinates"), "", &mut values, limits)?;
    if values.is_empty() {
        return Err(ValuesErrorKind::EmptyRow);
    }
    let rays = match v.get("ray_coordinates") {
        Some(r) => {
            let mut out = Vec::new();
            json_numbers(Some(r), "rays ", &mut out, limits)?;
            Some(out)
        }
        None => None,
    };
    let gradients = match v.get("gradients") {
        Some(Value::Null) => Some(Vec::new()),
        Some(g) => {
            let mut out = Vec::new();
            json_numbers(Some(g), "gradients ", &mut out, limits)?;
            Some(out)
        }
        None => None,
    };
    Ok((location, values, rays, gradients))
}

fn points_error(e: PointsError) -> ValuesErrorKind {
    ValuesErrorKind::Points(e.kind.to_string())
}

impl<R: BufRead> Iterator for ValuesReader<R> {
    type Item = Result<ValuesRow, ValuesError>;

    fn next(&mut self) -> Option<Self::Item> {
        if let Mode::Start(_) = self.mode {
            if let Err(e) = self.start()? {
                return Some(Err(e));
            }
        }
        match &mut self.mode {
            Mode::Array(_) => self.next_array(),
            Mode::Text(_) => self.next_line(false),
            Mode::CoordsJson(_) => self.next_line(true),
            Mode::Start(_) | Mode::Done => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(p: i64, d: i64) -> Rational {
        Rational::from_ratio(p, d)
    }

    fn rows(text: &str) -> Vec<Result<ValuesRow, ValuesError>> {
        ValuesReader::new("v", text.as_bytes()).collect()
    }

    #[test]
    fn plain_and_coords_text_rows() {
        let r = rows("# header\n0.25 3/4\n\ninterior 2.5e-1,0.75 rays 1 gradients 1,2 3,4\nvertex 1 0 gradients none\n");
        let r: Vec<ValuesRow> = r.into_iter().map(Result::unwrap).collect();
        assert_eq!(r.len(), 3);
        assert_eq!((r[0].index, r[0].line), (0, 2));
        assert_eq!(r[0].values, vec![q(1, 4), q(3, 4)]);
        assert_eq!(r[1].line, 4);
        assert_eq!(r[1].location, Some(Location::Interior));
        assert_eq!(r[1].values, vec![q(1, 4), q(3, 4)]);
        assert_eq!(r[1].rays, Some(vec![q(1, 1)]));
        assert_eq!(
            r[1].gradients,
            Some(vec![q(1, 1), q(2, 1), q(3, 1), q(4, 1)])
        );
        assert_eq!(r[2].gradients, Some(vec![]));
    }

    #[test]
    fn not_finite_and_bad_numbers_name_line_and_entry() {
        let r = rows("1 2\n1 NaN\n");
        let e = r[1].as_ref().unwrap_err();
        assert_eq!(e.line, Some(2));
        assert_eq!(e.to_string(), "v:2: entry 2 is NaN, not a finite number");
        let r = rows("-inf 2\n");
        assert!(matches!(
            r[0].as_ref().unwrap_err().kind,
            ValuesErrorKind::NotFinite { entry: 0, .. }
        ));
        let r = rows("1 x\n");
        assert_eq!(r[0].as_ref().unwrap_err().line, Some(1));
        assert_eq!(r.len(), 1);
    }

    #[test]
    fn json_forms() {
        let r: Vec<ValuesRow> = rows("\n[[0.5, \"1/2\"],\n [1, 0]]")
            .into_iter()
            .map(Result::unwrap)
            .collect();
        assert_eq!(r.len(), 2);
        assert_eq!(r[0].values, vec![q(1, 2), q(1, 2)]);
        assert_eq!(r[1].line, 3);
        let doc = "{\n  \"dimension\": 1,\n  \"points\": [\n    {\"x\": [0.5], \"location\": \"interior\", \"weights\": [1, 1], \"coordinates\": [0.5, 0.5]},\n    {\"x\": [1], \"location\": \"vertex\", \"weights\": [0, 1], \"coordinates\": [0, 1], \"gradients\": null}\n  ]\n}\n";
        let r: Vec<ValuesRow> = rows(doc).into_iter().map(Result::unwrap).collect();
        assert_eq!(r.len(), 2);
        assert_eq!(r[0].line, 4);
        assert_eq!(r[0].values, vec![q(1, 2), q(1, 2)]);
        assert_eq!(r[1].location, Some(Location::Vertex));
        assert_eq!(r[1].gradients, Some(vec![]));
        let r = rows("{\n{\"coordinates\": [1, null]}\n");
        assert_eq!(r[0].as_ref().unwrap_err().line, Some(2));
    }

    #[test]
    fn long_lines_stop() {
        let limits = PointsLimits {
            max_row_bytes: 8,
            ..PointsLimits::default()
        };
        let r: Vec<_> =
            ValuesReader::with_limits("v", "1 2 3 4 5 6 7 8\n".as_bytes(), limits).collect();
        assert!(matches!(
            r[0].as_ref().unwrap_err().kind,
            ValuesErrorKind::RowTooLong { limit: 8 }
        ));
    }

    /// The batch route ([`ValuesReader::next_raw`], then [`ValuesParser::parse`] of each
    /// row, stopping at the first error) on `text`, as the iterator's items would print.
    fn raw_route(text: &[u8], limits: &PointsLimits) -> Vec<String> {
        raw_route_from(text, limits)
    }

    /// [`raw_route`] from any reader (e.g. a small buffer, so lines cross its end).
    fn raw_route_from(src: impl BufRead, limits: &PointsLimits) -> Vec<String> {
        let mut r = ValuesReader::with_limits("v", src, limits.clone());
        let parser = r.row_parser();
        let mut buf = Vec::new();
        let mut out = Vec::new();
        while let Some(item) = r.next_raw(&mut buf) {
            let item = item.and_then(|row| parser.parse(row, &buf));
            let stop = item.is_err();
            out.push(format!("{item:?}"));
            if stop {
                break;
            }
        }
        out
    }

    #[test]
    fn the_batch_route_gives_the_iterators_rows_and_first_error() {
        // expected: the iterator, which parses each row as it reads it (pinned by the
        // tests above); the batch route cuts rows first and parses them later
        let small = PointsLimits {
            max_row_bytes: 16,
            ..PointsLimits::default()
        };
        let cases: [&[u8]; 12] = [
            b"# header\n0.25 3/4\n\ninterior 1/2 1/2 rays 1\n",
            b"0.25 3/4\n1 x\n1 2\n",
            b"0.25 3/4\n1 nan\n\xff\n",
            b"0.25 3/4\n\xff\n1 x\n",
            b"vertex 1 0 gradients none\nnone\n",
            b"1 2\n                          \n3 4\n",
            b"1 2\n3 4 5 6 7 8 9 10 11 12\n",
            b"{\n \"points\": [\n  {\"coordinates\": [0.5, 0.5]},\n  {\"coordinates\": []}\n]}\n",
            b"{\n  {\"coordinates\": [0.5, \"1/2\"], \"gradients\": null},\n  {\"coordinates\": [1, 0]}\n}\n",
            b"\n\n[[1, 2], [\"1/3\", 4]]",
            b"[[1, 2], [1, x]]",
            b"",
        ];
        for text in cases {
            for limits in [&PointsLimits::default(), &small] {
                let it: Vec<String> = ValuesReader::with_limits("v", text, limits.clone())
                    .map(|item| format!("{item:?}"))
                    .collect();
                assert_eq!(
                    raw_route(text, limits),
                    it,
                    "{:?}",
                    String::from_utf8_lossy(text)
                );
            }
        }
    }

    #[test]
    fn the_one_pass_cut_gives_the_rows_lines_and_errors_of_the_iterator() {
        // expected: the iterator (every line by `read_line`, `from_utf8` and `str::trim`);
        // the batch route takes its one-pass ASCII cut when a line is whole in the
        // reader's buffer, so each text is also read through buffers of 1, 3 and 7 bytes
        // (every line then crosses a buffer end and takes the general cut)
        let small = PointsLimits {
            max_row_bytes: 16,
            ..PointsLimits::default()
        };
        let cases: [&[u8]; 10] = [
            // white space of `str::trim` that `u8::is_ascii_whitespace` lacks (\x0B)
            b"0.5 0.5\n\x0b\x0c \t\r\n1 0\n",
            b"0.5 0.5\r\n1 0\r\n",
            b"0.5 0.5 # \xc3\xa9\n1 0\n",
            b"0.5 0.5\n\xc3\xa9 0\n",
            b"0.5 0.5\n1 0",
            b"# a\n\n  # b\n0.5 0.5\n",
            b"0.5 0.5#1\n#\n1 0 #\n",
            b"1 0\n\n\n\n\n\n\n\n\n\n\n\n\n\n\n\n\n0 1\n",
            b"1 0\n1234567890123456 1\n",
            b"1 0\n12345678901234\n",
        ];
        for text in cases {
            for limits in [&PointsLimits::default(), &small] {
                let it: Vec<String> = ValuesReader::with_limits("v", text, limits.clone())
                    .map(|item| format!("{item:?}"))
                    .collect();
                let what = String::from_utf8_lossy(text);
                assert_eq!(raw_route(text, limits), it, "{what:?}");
                for cap in [1, 3, 7] {
                    let src = std::io::BufReader::with_capacity(cap, text);
                    assert_eq!(raw_route_from(src, limits), it, "{what:?} buffer {cap}");
                }
            }
        }
    }
}
