//! Point and value files (`--at X`, `--points PTS`, `--values VALS`), read as a stream, and
//! the mapping of per-vertex results back to the rows of the input file.
//!
//! - [`parse_row`]: one row of exact numbers separated by commas and/or whitespace
//!   (`1/2,1/3,1/4`, `1/2 1/3 1/4`, `0.5, 1e-3`), the syntax of `--at`.
//! - [`PointReader`]: an iterator over the rows of a file, **one at a time** (memory bounded
//!   by the longest row, never by the file): either one row per line (blank lines and
//!   `#` comments skipped), or — when the first non-blank character is `[` — a JSON array
//!   of arrays whose entries are JSON numbers or strings in the exact syntax
//!   (`[[0.5, "1/3"], [1, 2]]`). Every number is read exactly ([`parse_number`](super::parse_number)).
//!   Errors are [`PointsError`], whose `Display` is one line `FILE:LINE: cause`.
//! - [`InputOrder`]: reports coordinates indexed by the polytope's vertices and rays against
//!   the *input rows* of a V-representation (a point row that is not a vertex gets 0 and is
//!   listed as redundant), or in the polytope's own order for an H-representation.

use super::number::{parse_number_with, NumberError, NumberLimits};
use super::Rows;
use crate::coordinates::Coordinates;
use crate::polytope::{Generator, Polytope, RowRole};
use crate::scalar::{ExactScalar, Scalar};
use std::io::BufRead;

/// Size limits of [`parse_row`] and [`PointReader`], checked before anything is allocated.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PointsLimits {
    /// Limits on each number.
    pub number: NumberLimits,
    /// Largest number of entries in one row. Default: 1 000.
    pub max_columns: usize,
    /// Largest length of one line (text form) or one row (JSON form), in bytes, counting
    /// the whitespace, blank lines and comments since the previous row (so an endless run
    /// of blank space stops too). Default: 1 MiB.
    pub max_row_bytes: usize,
}

impl Default for PointsLimits {
    fn default() -> Self {
        PointsLimits {
            number: NumberLimits::default(),
            max_columns: 1_000,
            max_row_bytes: 1 << 20,
        }
    }
}

/// Why a row of a point or value file cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum PointErrorKind {
    /// A row without any number.
    #[error("the row has no numbers")]
    EmptyRow,
    /// Two commas in a row, or a comma at either end.
    #[error("an empty entry between commas (or a comma at an end of the row)")]
    EmptyEntry,
    /// An entry that is not a number in the exact syntax.
    #[error("entry {}: {error}", entry + 1)]
    BadNumber {
        /// The 0-based entry within the row.
        entry: usize,
        /// Why it is not a number.
        #[source]
        error: NumberError,
    },
    /// A row whose length is not the expected one.
    #[error(
        "the point has {got} coordinates, expected {expected} (the dimension of the polytope)"
    )]
    WrongDimension {
        /// The expected number of entries.
        expected: usize,
        /// The number found.
        got: usize,
    },
    /// More entries than [`PointsLimits::max_columns`].
    #[error("the row has more than {limit} entries (PointsLimits::max_columns)")]
    TooManyEntries {
        /// The limit.
        limit: usize,
    },
    /// A line or JSON row longer than [`PointsLimits::max_row_bytes`], counting the blank
    /// space, blank lines and comments since the previous row.
    #[error("the row, with the blank space and comments before it, is longer than {limit} bytes")]
    RowTooLong {
        /// The limit.
        limit: usize,
    },
    /// Bytes that are not UTF-8.
    #[error("the line is not valid UTF-8 text")]
    NotUtf8,
    /// Malformed JSON (or JSON that is not an array of arrays of numbers).
    #[error("invalid JSON: {message}")]
    Json {
        /// What is wrong.
        message: String,
    },
    /// The file is empty (no rows at all).
    #[error("the file has no points")]
    Empty,
    /// The operating system could not read the file.
    #[error("cannot read: {0}")]
    Read(#[from] std::io::Error),
}

/// An error of [`PointReader`]: the file, the 1-based line (when there is one) and the cause.
/// `Display` is one line, `FILE:LINE: cause` or `FILE: cause`.
#[derive(Debug, thiserror::Error)]
#[error("{file}{}: {kind}", line.map_or_else(String::new, |l| format!(":{l}")))]
pub struct PointsError {
    /// The file name as given.
    pub file: String,
    /// The 1-based line of the row (for JSON: where the row starts).
    pub line: Option<usize>,
    /// What is wrong.
    pub kind: PointErrorKind,
}

/// Parses one row of exact numbers separated by commas and/or whitespace, with the default
/// limits: the syntax of `--at 1/2,1/3,1/4`.
///
/// ```
/// use polardual::io::parse_row;
/// use polardual::{Rational, Scalar};
/// let x: Vec<Rational> = parse_row("1/2, 0.25 1e-1").unwrap();
/// assert_eq!(x, vec![Rational::from_ratio(1, 2), Rational::from_ratio(1, 4), Rational::from_ratio(1, 10)]);
/// assert!(parse_row::<Rational>("1,,2").is_err());
/// assert!(parse_row::<Rational>("").is_err());
/// ```
pub fn parse_row<Q: ExactScalar>(text: &str) -> Result<Vec<Q>, PointErrorKind> {
    parse_row_with(text, &PointsLimits::default())
}

/// [`parse_row`] with explicit limits. Cost: linear in the length of the text plus the size
/// of the values.
pub fn parse_row_with<Q: ExactScalar>(
    text: &str,
    limits: &PointsLimits,
) -> Result<Vec<Q>, PointErrorKind> {
    let has_commas = text.contains(',');
    let mut out = Vec::new();
    for piece in text.split(',') {
        let mut any = false;
        for tok in piece.split_ascii_whitespace() {
            any = true;
            if out.len() == limits.max_columns {
                return Err(PointErrorKind::TooManyEntries {
                    limit: limits.max_columns,
                });
            }
            let entry = out.len();
            let q = parse_number_with(tok, &limits.number)
                .map_err(|error| PointErrorKind::BadNumber { entry, error })?;
            out.push(q);
        }
        if has_commas && !any {
            return Err(PointErrorKind::EmptyEntry);
        }
    }
    if out.is_empty() {
        return Err(PointErrorKind::EmptyRow);
    }
    Ok(out)
}

/// Fails when `coords` does not have the `dim` entries expected.
fn check_dim<Q>(dim: Option<usize>, coords: &[Q]) -> Result<(), PointErrorKind> {
    match dim {
        Some(d) if coords.len() != d => Err(PointErrorKind::WrongDimension {
            expected: d,
            got: coords.len(),
        }),
        _ => Ok(()),
    }
}

/// Parses the text of one row of the text form (a line without its comment), and checks
/// its length: the one parser of [`PointReader`]'s text rows, whichever thread runs it.
fn parse_text<Q: ExactScalar>(
    text: &[u8],
    dim: Option<usize>,
    limits: &PointsLimits,
) -> Result<Vec<Q>, PointErrorKind> {
    let text = std::str::from_utf8(text).map_err(|_| PointErrorKind::NotUtf8)?;
    let coords = parse_row_with::<Q>(text, limits)?;
    check_dim(dim, &coords)?;
    Ok(coords)
}

/// A row cut by [`PointReader::next_raw`], parsed later by [`RowParser::parse`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RawRow<Q> {
    /// A row of the text form, not yet parsed: its text is `buf[span]` of the buffer given
    /// to [`PointReader::next_raw`].
    Text {
        /// The 0-based index of the row among the rows of the file.
        index: usize,
        /// The 1-based source line.
        line: usize,
        /// Where its text is in the buffer.
        span: std::ops::Range<usize>,
    },
    /// A row of the JSON form, parsed while it was cut.
    Parsed(Point<Q>),
}

/// Parses the rows cut by [`PointReader::next_raw`] with the reader's file name, dimension
/// and limits ([`PointReader::row_parser`]); it may be shared by threads.
#[derive(Clone, Debug)]
pub struct RowParser {
    file: String,
    dim: Option<usize>,
    limits: PointsLimits,
}

impl RowParser {
    /// The row as [`PointReader`]'s iterator gives it: the point, or the error that the
    /// iterator would give at that row (`FILE:LINE: cause`). `buf` is the buffer the row
    /// was cut into.
    pub fn parse<Q: ExactScalar>(
        &self,
        row: RawRow<Q>,
        buf: &[u8],
    ) -> Result<Point<Q>, PointsError> {
        match row {
            RawRow::Parsed(p) => Ok(p),
            RawRow::Text { index, line, span } => {
                let text = buf.get(span).unwrap_or_default();
                match parse_text::<Q>(text, self.dim, &self.limits) {
                    Ok(coords) => Ok(Point {
                        index,
                        line,
                        coords,
                    }),
                    Err(kind) => Err(PointsError {
                        file: self.file.clone(),
                        line: Some(line),
                        kind,
                    }),
                }
            }
        }
    }
}

/// One row read by [`PointReader`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Point<Q> {
    /// The 0-based index of the row among the rows of the file.
    pub index: usize,
    /// The 1-based source line (for JSON: the line where the row starts).
    pub line: usize,
    /// The numbers.
    pub coords: Vec<Q>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Mode {
    /// Not yet decided (nothing read).
    Start,
    /// One row per line.
    Text,
    /// Inside the outer JSON array, before the first row or `]`.
    JsonOpen,
    /// Inside the outer JSON array, after a row: `,` or `]` follows.
    JsonAfterRow,
    /// Finished (end of input, or after an error).
    Done,
}

/// A streaming reader of a point (or value) file: an iterator of [`Point`]s, one row at a
/// time, in bounded memory. After the first error it yields nothing more.
///
/// The form is decided by the first non-blank character: `[` means a JSON array of arrays,
/// anything else one row per line in the syntax of [`parse_row`] (blank lines skipped, `#`
/// starts a comment to the end of the line).
///
/// ```
/// use polardual::io::PointReader;
/// use polardual::{Rational, Scalar};
/// let text = "# two points\n1/2 1/2\n\n0.25, 0\n";
/// let pts: Vec<_> = PointReader::<_, Rational>::new("pts.txt", text.as_bytes(), Some(2))
///     .collect::<Result<_, _>>()
///     .unwrap();
/// assert_eq!(pts.len(), 2);
/// assert_eq!(pts[1].line, 4);
/// assert_eq!(pts[1].coords, vec![Rational::from_ratio(1, 4), Rational::from_i64(0)]);
///
/// let json = "[[0.5, \"1/3\"],\n [1, 2, 3]]";
/// let mut r = PointReader::<_, Rational>::new("pts.json", json.as_bytes(), Some(2));
/// assert!(r.next().unwrap().is_ok());
/// let e = r.next().unwrap().unwrap_err();
/// assert_eq!(e.to_string(), "pts.json:2: the point has 3 coordinates, expected 2 (the dimension of the polytope)");
/// assert!(r.next().is_none());
/// ```
pub struct PointReader<R, Q> {
    file: String,
    src: R,
    dim: Option<usize>,
    limits: PointsLimits,
    mode: Mode,
    /// The 1-based line of the next unread byte.
    line: usize,
    /// Bytes consumed so far.
    bytes: u64,
    /// Rows yielded so far.
    rows: usize,
    /// `bytes` at the end of the last row yielded: blank space and comments after it
    /// count towards the next row's [`PointsLimits::max_row_bytes`].
    row_end: u64,
    buf: Vec<u8>,
    /// Set after an error or after the one "no points" report: nothing more is yielded.
    stopped: bool,
    _q: std::marker::PhantomData<Q>,
}

impl<R: BufRead, Q: ExactScalar> PointReader<R, Q> {
    /// A reader of `src` (named `file` in errors) with the default limits; `dim` `Some(d)`
    /// makes a row of another length an error ([`PointErrorKind::WrongDimension`]).
    pub fn new(file: &str, src: R, dim: Option<usize>) -> Self {
        Self::with_limits(file, src, dim, PointsLimits::default())
    }

    /// [`PointReader::new`] with explicit limits.
    pub fn with_limits(file: &str, src: R, dim: Option<usize>, limits: PointsLimits) -> Self {
        PointReader {
            file: file.to_string(),
            src,
            dim,
            limits,
            mode: Mode::Start,
            line: 1,
            bytes: 0,
            rows: 0,
            row_end: 0,
            buf: Vec::new(),
            stopped: false,
            _q: std::marker::PhantomData,
        }
    }

    /// The number of bytes consumed so far (for a progress bar).
    pub fn bytes_read(&self) -> u64 {
        self.bytes
    }

    fn fail(&mut self, line: Option<usize>, kind: PointErrorKind) -> PointsError {
        self.mode = Mode::Done;
        self.stopped = true;
        PointsError {
            file: self.file.clone(),
            line,
            kind,
        }
    }

    fn peek(&mut self) -> Result<Option<u8>, std::io::Error> {
        loop {
            match self.src.fill_buf() {
                Ok(b) => return Ok(b.first().copied()),
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(e),
            }
        }
    }

    fn bump(&mut self, b: u8) {
        self.src.consume(1);
        self.bytes += 1;
        if b == b'\n' {
            self.line += 1;
        }
    }

    /// Skips JSON whitespace; returns the next byte (not consumed). The whitespace counts
    /// towards the next row's length limit, so an endless run of it stops.
    fn skip_ws(&mut self) -> Result<Option<u8>, PointErrorKind> {
        loop {
            match self.peek()? {
                Some(b @ (b' ' | b'\t' | b'\r' | b'\n')) => {
                    self.bump(b);
                    self.check_gap(0)?;
                }
                other => return Ok(other),
            }
        }
    }

    /// Fails when the bytes since the end of the last row, plus `more`, exceed
    /// [`PointsLimits::max_row_bytes`].
    fn check_gap(&self, more: usize) -> Result<(), PointErrorKind> {
        let limit = self.limits.max_row_bytes;
        if (self.bytes - self.row_end).saturating_add(more as u64) > limit as u64 {
            return Err(PointErrorKind::RowTooLong { limit });
        }
        Ok(())
    }

    /// Reads the rest of the current line into `self.buf` (without the newline). `false` at
    /// the end of the input with nothing read.
    fn read_line(&mut self) -> Result<bool, PointErrorKind> {
        self.buf.clear();
        let mut any = false;
        loop {
            let avail = match self.src.fill_buf() {
                Ok(b) => b,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(e.into()),
            };
            if avail.is_empty() {
                return Ok(any);
            }
            any = true;
            let (take, newline) = match avail.iter().position(|&b| b == b'\n') {
                Some(i) => (i, true),
                None => (avail.len(), false),
            };
            let limit = self.limits.max_row_bytes;
            if (self.bytes - self.row_end).saturating_add(take as u64) > limit as u64 {
                return Err(PointErrorKind::RowTooLong { limit });
            }
            self.buf.extend_from_slice(&avail[..take]);
            let used = take + usize::from(newline);
            self.src.consume(used);
            self.bytes += used as u64;
            if newline {
                return Ok(true);
            }
        }
    }

    fn check_dim(&self, coords: &[Q]) -> Result<(), PointErrorKind> {
        check_dim(self.dim, coords)
    }

    /// Cuts the next text row: reads lines up to the next one that is not blank or a
    /// comment, checking the length limit and UTF-8; returns its 1-based line and the
    /// length of its text before any `#` (the text is `self.buf[..len]`), `None` at the end.
    fn cut_text(&mut self) -> Option<Result<(usize, usize), PointsError>> {
        loop {
            let line = self.line;
            match self.read_line() {
                Ok(true) => {}
                Ok(false) => {
                    self.mode = Mode::Done;
                    return None;
                }
                Err(k) => return Some(Err(self.fail(Some(line), k))),
            }
            self.line += 1;
            let Ok(text) = std::str::from_utf8(&self.buf) else {
                return Some(Err(self.fail(Some(line), PointErrorKind::NotUtf8)));
            };
            let text = text.split('#').next().unwrap_or("");
            if text.trim().is_empty() {
                continue;
            }
            return Some(Ok((line, text.len())));
        }
    }

    /// Counts a row that was read whole: returns its 0-based index and marks its end, from
    /// which the next row's bytes are counted against the row limit.
    fn accept_row(&mut self) -> usize {
        let index = self.rows;
        self.rows += 1;
        self.row_end = self.bytes;
        index
    }

    fn next_text(&mut self) -> Option<Result<Point<Q>, PointsError>> {
        let (line, len) = match self.cut_text()? {
            Ok(x) => x,
            Err(e) => return Some(Err(e)),
        };
        let parsed = parse_text::<Q>(&self.buf[..len], self.dim, &self.limits);
        Some(match parsed {
            Ok(coords) => {
                let index = self.accept_row();
                Ok(Point {
                    index,
                    line,
                    coords,
                })
            }
            Err(k) => Err(self.fail(Some(line), k)),
        })
    }

    /// What parsing the rows of [`PointReader::next_raw`] needs (the file name, the
    /// dimension, the limits), to share with the threads that parse them.
    pub fn row_parser(&self) -> RowParser {
        RowParser {
            file: self.file.clone(),
            dim: self.dim,
            limits: self.limits.clone(),
        }
    }

    /// The next row **cut but not parsed**, for a batch whose rows are parsed by several
    /// threads ([`RowParser::parse`]): a text row's text (before any `#`) is appended to
    /// `buf` and returned as its span there; a JSON row, whose extent is known only by
    /// parsing it, is returned parsed. Everything the reader checks before parsing — the
    /// row length limit (with the blank space and comments before it), UTF-8, the form,
    /// an empty file — is checked here with the same errors and lines as [`Iterator::next`];
    /// the rest (the numbers, the row's length) by [`RowParser::parse`]. After a row that
    /// does not parse the reader goes on cutting, so the caller keeps the rows in order
    /// and stops at the first error, which is then the error [`Iterator::next`] gives.
    pub fn next_raw(&mut self, buf: &mut Vec<u8>) -> Option<Result<RawRow<Q>, PointsError>> {
        if self.mode == Mode::Start {
            if let Err(e) = self.start() {
                return Some(Err(e));
            }
        }
        let item = match self.mode {
            Mode::Done | Mode::Start => None,
            Mode::Text => match self.cut_ascii_row(buf) {
                Some((line, span)) => {
                    let index = self.accept_row();
                    Some(Ok(RawRow::Text { index, line, span }))
                }
                None => self.cut_text_raw(buf),
            },
            Mode::JsonOpen | Mode::JsonAfterRow => self.next_json().map(|r| r.map(RawRow::Parsed)),
        };
        if item.is_none() && self.rows == 0 && !self.stopped {
            return Some(Err(self.fail(None, PointErrorKind::Empty)));
        }
        item
    }

    /// [`PointReader::next_raw`]'s text row by [`PointReader::cut_text`] (any case).
    fn cut_text_raw(&mut self, buf: &mut Vec<u8>) -> Option<Result<RawRow<Q>, PointsError>> {
        match self.cut_text() {
            None => None,
            Some(Err(e)) => Some(Err(e)),
            Some(Ok((line, len))) => {
                let start = buf.len();
                buf.extend_from_slice(&self.buf[..len]);
                let index = self.accept_row();
                Some(Ok(RawRow::Text {
                    index,
                    line,
                    span: start..buf.len(),
                }))
            }
        }
    }

    /// The common case of [`PointReader::cut_text`] in one pass over the reader's buffer:
    /// while the next line is whole in it, within the row limit and ASCII, a blank or
    /// comment line is skipped and a row's text (before any `#`) is appended to `out`
    /// straight from the buffer; returns the row's 1-based line and its span in `out`.
    /// Anything else (a line across the buffer's end, a long line, non-ASCII bytes, a read
    /// error, the end of the input) returns `None` with that line not consumed, for
    /// [`PointReader::cut_text`], which then gives the same rows, lines and errors.
    fn cut_ascii_row(&mut self, out: &mut Vec<u8>) -> Option<(usize, std::ops::Range<usize>)> {
        loop {
            let avail = self.src.fill_buf().ok()?;
            let end = avail.iter().position(|&b| b == b'\n')?;
            let limit = self.limits.max_row_bytes;
            if (self.bytes - self.row_end).saturating_add(end as u64) > limit as u64 {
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
            let line = self.line;
            let start = out.len();
            if !blank {
                out.extend_from_slice(text);
            }
            self.src.consume(end + 1);
            self.bytes += end as u64 + 1;
            self.line += 1;
            if !blank {
                return Some((line, start..out.len()));
            }
        }
    }

    /// Decides the form from the first non-blank byte (a UTF-8 byte order mark skipped).
    fn start(&mut self) -> Result<(), PointsError> {
        if let Ok(b) = self.src.fill_buf() {
            if b.starts_with(&[0xEF, 0xBB, 0xBF]) {
                self.src.consume(3);
                self.bytes += 3;
            }
        }
        match self.skip_ws() {
            Ok(Some(b'[')) => {
                self.bump(b'[');
                self.mode = Mode::JsonOpen;
            }
            Ok(_) => self.mode = Mode::Text,
            Err(e) => {
                let line = self.line;
                return Err(self.fail(Some(line), e));
            }
        }
        Ok(())
    }

    fn json_error(&mut self, message: &str) -> PointsError {
        let line = self.line;
        self.fail(
            Some(line),
            PointErrorKind::Json {
                message: message.to_string(),
            },
        )
    }

    /// Reads one JSON row `[e, e, …]` (the `[` is next).
    fn json_row(&mut self) -> Result<Point<Q>, PointsError> {
        let line = self.line;
        self.bump(b'[');
        let mut coords: Vec<Q> = Vec::new();
        let io = |s: &mut Self, e: PointErrorKind| s.fail(Some(line), e);
        let mut first = true;
        loop {
            if let Err(k) = self.check_gap(0) {
                return Err(self.fail(Some(line), k));
            }
            let c = match self.skip_ws() {
                Ok(c) => c,
                Err(e) => return Err(io(self, e)),
            };
            match c {
                Some(b']') if first => {
                    self.bump(b']');
                    return Err(self.fail(Some(line), PointErrorKind::EmptyRow));
                }
                Some(b']') => {
                    self.bump(b']');
                    break;
                }
                Some(b',') if !first => {
                    self.bump(b',');
                    match self.skip_ws() {
                        Ok(_) => {}
                        Err(e) => return Err(io(self, e)),
                    }
                }
                None => return Err(self.json_error("the file ends inside a row")),
                Some(_) if !first => return Err(self.json_error("expected `,` or `]` in a row")),
                Some(_) => {}
            }
            first = false;
            if coords.len() == self.limits.max_columns {
                let limit = self.limits.max_columns;
                return Err(self.fail(Some(line), PointErrorKind::TooManyEntries { limit }));
            }
            let token = self.json_token()?;
            let entry = coords.len();
            match parse_number_with::<Q>(&token, &self.limits.number) {
                Ok(q) => coords.push(q),
                Err(error) => {
                    return Err(self.fail(Some(line), PointErrorKind::BadNumber { entry, error }))
                }
            }
        }
        if let Err(k) = self.check_dim(&coords) {
            return Err(self.fail(Some(line), k));
        }
        let index = self.accept_row();
        Ok(Point {
            index,
            line,
            coords,
        })
    }

    /// Reads one entry: a JSON string (decoded) or the characters of a JSON number.
    fn json_token(&mut self) -> Result<String, PointsError> {
        let mut raw: Vec<u8> = Vec::new();
        let max = self.limits.max_row_bytes;
        let first = match self.peek() {
            Ok(c) => c,
            Err(e) => {
                let line = self.line;
                return Err(self.fail(Some(line), PointErrorKind::Read(e)));
            }
        };
        match first {
            Some(b'"') => {
                self.bump(b'"');
                raw.push(b'"');
                let mut escaped = false;
                loop {
                    let c = match self.peek() {
                        Ok(Some(c)) => c,
                        Ok(None) => return Err(self.json_error("the file ends inside a string")),
                        Err(e) => {
                            let line = self.line;
                            return Err(self.fail(Some(line), PointErrorKind::Read(e)));
                        }
                    };
                    if c == b'\n' {
                        return Err(self.json_error("a newline inside a string"));
                    }
                    self.bump(c);
                    raw.push(c);
                    if raw.len() > max {
                        let line = self.line;
                        return Err(
                            self.fail(Some(line), PointErrorKind::RowTooLong { limit: max })
                        );
                    }
                    if escaped {
                        escaped = false;
                    } else if c == b'\\' {
                        escaped = true;
                    } else if c == b'"' {
                        break;
                    }
                }
                match serde_json::from_slice::<String>(&raw) {
                    Ok(s) => Ok(s),
                    Err(e) => Err(self.json_error(&format!("bad string: {e}"))),
                }
            }
            Some(b'-' | b'+' | b'.' | b'0'..=b'9') => {
                while let Ok(Some(c @ (b'-' | b'+' | b'.' | b'e' | b'E' | b'0'..=b'9'))) =
                    self.peek()
                {
                    self.bump(c);
                    raw.push(c);
                    if raw.len() > max {
                        let line = self.line;
                        return Err(
                            self.fail(Some(line), PointErrorKind::RowTooLong { limit: max })
                        );
                    }
                }
                // only ASCII bytes were collected
                Ok(String::from_utf8_lossy(&raw).into_owned())
            }
            _ => Err(self.json_error(
                "expected a number or a string such as \"1/3\" (an array of arrays of numbers)",
            )),
        }
    }

    fn next_json(&mut self) -> Option<Result<Point<Q>, PointsError>> {
        let c = match self.skip_ws() {
            Ok(c) => c,
            Err(e) => {
                let line = self.line;
                return Some(Err(self.fail(Some(line), e)));
            }
        };
        match (self.mode, c) {
            (_, None) => Some(Err(self.json_error("the file ends before the closing `]`"))),
            (_, Some(b']')) => {
                self.bump(b']');
                // only whitespace may follow
                match self.skip_ws() {
                    Ok(None) => {
                        self.mode = Mode::Done;
                        None
                    }
                    Ok(Some(_)) => Some(Err(self.json_error("text after the closing `]`"))),
                    Err(e) => {
                        let line = self.line;
                        Some(Err(self.fail(Some(line), e)))
                    }
                }
            }
            (Mode::JsonAfterRow, Some(b',')) => {
                self.bump(b',');
                match self.skip_ws() {
                    Ok(Some(b'[')) => self.json_row_item(),
                    Ok(_) => Some(Err(self.json_error("expected a row `[…]` after `,`"))),
                    Err(e) => {
                        let line = self.line;
                        Some(Err(self.fail(Some(line), e)))
                    }
                }
            }
            (Mode::JsonOpen, Some(b'[')) => self.json_row_item(),
            (Mode::JsonOpen, Some(_)) => Some(Err(self.json_error(
                "expected a row `[…]`: the file must be an array of arrays of numbers",
            ))),
            (_, Some(_)) => Some(Err(self.json_error("expected `,` or `]` between rows"))),
        }
    }

    fn json_row_item(&mut self) -> Option<Result<Point<Q>, PointsError>> {
        let r = self.json_row();
        if r.is_ok() {
            self.mode = Mode::JsonAfterRow;
        }
        Some(r)
    }
}

impl<R: BufRead, Q: ExactScalar> Iterator for PointReader<R, Q> {
    type Item = Result<Point<Q>, PointsError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.mode == Mode::Start {
            if let Err(e) = self.start() {
                return Some(Err(e));
            }
        }
        let item = match self.mode {
            Mode::Done | Mode::Start => None,
            Mode::Text => self.next_text(),
            Mode::JsonOpen | Mode::JsonAfterRow => self.next_json(),
        };
        if item.is_none() && self.rows == 0 && !self.stopped {
            // an empty file, a file of comments only, or `[]`
            return Some(Err(self.fail(None, PointErrorKind::Empty)));
        }
        item
    }
}

/// Coordinates at one point, indexed as reported by an [`InputOrder`].
#[derive(Clone, Debug, PartialEq)]
pub struct Reported<T> {
    /// One weight per reported vertex (0 for a redundant input row).
    pub weights: Vec<T>,
    /// One coordinate per reported vertex (0 for a redundant input row).
    pub coordinates: Vec<T>,
    /// One weight `μ` per reported ray, on the scale of `weights` and of the ray **as
    /// written in the input**: `Σ w_i (v_i − x) + Σ μ_j r_j = 0`.
    pub ray_weights: Vec<T>,
    /// One normalized coefficient `c_j = μ_j / Σ w` per reported ray, of the ray **as written
    /// in the input** (0 for a redundant ray row), so that with the reported vertices and rays
    /// `Σ b_i v_i + Σ c_j r_j = x` and `Σ b_i = 1` (MATH.md, "With rays").
    pub ray_coordinates: Vec<T>,
    /// One gradient per reported vertex (zero vectors for redundant input rows), when
    /// computed.
    pub gradients: Option<Vec<Vec<T>>>,
}

/// How per-vertex results of a [`Polytope`] are reported against the input rows.
///
/// For a V-representation the reported vertices are the input's **point rows**, in input
/// order (a point row that is not a vertex gets coordinate 0 and its row index is listed in
/// [`InputOrder::redundant`]); the reported rays are the input's ray rows, in input order
/// (a ray row that is not extreme gets weight 0, and is listed as redundant too). For an
/// H-representation there are no input vertex rows: the polytope's vertices and rays are
/// reported in its own order.
#[derive(Clone, Debug)]
pub struct InputOrder<Q> {
    vertices: Vec<Vec<Q>>,
    rays: Vec<Vec<Q>>,
    /// For each reported vertex, the polytope's vertex.
    vertex_of: Vec<Option<usize>>,
    /// For each reported ray, the polytope's ray and the factor `s` with `μ_reported = s μ`.
    ray_of: Vec<Option<(usize, Q)>>,
    /// For each reported vertex, its input row (V-representation only).
    vertex_rows: Option<Vec<usize>>,
    redundant: Vec<usize>,
    /// For each facet of the polytope, the input row that defines it (H-representation).
    facet_rows: Vec<Option<usize>>,
}

impl<Q: ExactScalar> InputOrder<Q> {
    /// The reporting order of `p`, built from the rows it was built from (`rows`, in input
    /// order, as in [`super::Parsed::rows`]).
    pub fn new(p: &Polytope<Q>, rows: &Rows<Q>) -> Self {
        let roles = p.input_roles();
        let mut facet_rows = vec![None; p.facets().len()];
        for (row, role) in roles.iter().enumerate() {
            if let RowRole::Facet(k) = *role {
                if let Some(slot) = facet_rows.get_mut(k) {
                    if slot.is_none() {
                        *slot = Some(row);
                    }
                }
            }
        }
        match rows {
            Rows::Inequalities(_) => InputOrder {
                vertices: p.vertices().to_vec(),
                rays: p.rays().to_vec(),
                vertex_of: (0..p.vertices().len()).map(Some).collect(),
                ray_of: (0..p.rays().len()).map(|j| Some((j, Q::one()))).collect(),
                vertex_rows: None,
                redundant: Vec::new(),
                facet_rows,
            },
            Rows::Generators(g) => {
                let mut o = InputOrder {
                    vertices: Vec::new(),
                    rays: Vec::new(),
                    vertex_of: Vec::new(),
                    ray_of: Vec::new(),
                    vertex_rows: Some(Vec::new()),
                    redundant: Vec::new(),
                    facet_rows,
                };
                for (row, gen) in g.iter().enumerate() {
                    let role = roles.get(row).copied();
                    match gen {
                        Generator::Point(v) => {
                            o.vertices.push(v.clone());
                            if let Some(rows) = o.vertex_rows.as_mut() {
                                rows.push(row);
                            }
                            match role {
                                Some(RowRole::Vertex(i)) => o.vertex_of.push(Some(i)),
                                _ => {
                                    o.vertex_of.push(None);
                                    o.redundant.push(row);
                                }
                            }
                        }
                        Generator::Ray(r) => {
                            o.rays.push(r.clone());
                            let scaled = match role {
                                Some(RowRole::Ray(j)) => p.rays().get(j).and_then(|prim| {
                                    // μ_in r_in = μ_j prim_j, so μ_in = (prim_j[k] / r_in[k]) μ_j
                                    let k = r.iter().position(|x| !x.is_zero())?;
                                    Some((j, prim.get(k)?.div(&r[k])))
                                }),
                                _ => None,
                            };
                            if scaled.is_none() {
                                o.redundant.push(row);
                            }
                            o.ray_of.push(scaled);
                        }
                    }
                }
                // a list of rays only is a cone with apex 0, a vertex without an input row:
                // report it (and say so by reporting in vertex order, not by input rows)
                for i in 0..p.vertices().len() {
                    if !o.vertex_of.contains(&Some(i)) {
                        o.vertices.push(p.vertices()[i].clone());
                        o.vertex_of.push(Some(i));
                        o.vertex_rows = None;
                    }
                }
                o
            }
        }
    }

    /// The reported vertices (see the type's documentation).
    pub fn vertices(&self) -> &[Vec<Q>] {
        &self.vertices
    }

    /// The reported rays (empty for a bounded polytope).
    pub fn rays(&self) -> &[Vec<Q>] {
        &self.rays
    }

    /// The 0-based input rows that are not vertices or extreme rays, ascending (empty for
    /// an H-representation).
    pub fn redundant(&self) -> &[usize] {
        &self.redundant
    }

    /// For a V-representation, the input row of each reported vertex; `None` for an
    /// H-representation.
    pub fn vertex_rows(&self) -> Option<&[usize]> {
        self.vertex_rows.as_deref()
    }

    /// The input row that defines facet `k` of the polytope (H-representation input only).
    pub fn facet_row(&self, k: usize) -> Option<usize> {
        self.facet_rows.get(k).copied().flatten()
    }

    /// Values given per vertex of the polytope (in its order), reported per reported vertex
    /// (`zero` for a redundant input row). Cost: linear in the number of rows.
    pub fn by_vertex<T: Clone>(&self, per_vertex: &[T], zero: &T) -> Vec<T> {
        self.vertex_of
            .iter()
            .map(|s| {
                s.and_then(|i| per_vertex.get(i).cloned())
                    .unwrap_or_else(|| zero.clone())
            })
            .collect()
    }

    /// Values given per extreme ray of the polytope that do not depend on how a ray is
    /// scaled (e.g. vectors `μ_j r_j`), reported per reported ray (`zero` for a redundant
    /// ray row).
    pub fn by_ray<T: Clone>(&self, per_ray: &[T], zero: &T) -> Vec<T> {
        self.ray_of
            .iter()
            .map(|s| {
                s.as_ref()
                    .and_then(|(j, _)| per_ray.get(*j).cloned())
                    .unwrap_or_else(|| zero.clone())
            })
            .collect()
    }

    /// Ray weights `μ_j` (coefficients of the polytope's primitive rays `r_j`), reported as
    /// coefficients of the rays **as written in the input**, so that `Σ μ_j r_j` is
    /// unchanged (0 for a redundant ray row). The same map reports the ray coordinates
    /// `c_j = μ_j / Σ w` (any per-ray coefficients).
    pub fn ray_weights<T: Scalar>(&self, mu: &[T]) -> Vec<T> {
        self.ray_of
            .iter()
            .map(|s| match s {
                Some((j, scale)) => mu
                    .get(*j)
                    .map_or_else(T::zero, |m| m.mul(&T::from_exact(scale))),
                None => T::zero(),
            })
            .collect()
    }

    /// Reports coordinates computed on the polytope (indexed by its vertices and rays) in
    /// this order. Cost: linear in the size of the output.
    pub fn report<T: Scalar>(&self, c: &Coordinates<T>) -> Reported<T> {
        let zero = T::zero();
        let gradients = c.gradients.as_ref().map(|g| {
            let d = g.first().map_or(0, Vec::len);
            self.by_vertex(g, &vec![T::zero(); d])
        });
        Reported {
            weights: self.by_vertex(&c.weights, &zero),
            coordinates: self.by_vertex(&c.coordinates, &zero),
            ray_weights: self.ray_weights(&c.ray_weights),
            ray_coordinates: self.ray_weights(&c.ray_coordinates),
            gradients,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Rational;

    fn q(p: i64, d: i64) -> Rational {
        Rational::from_ratio(p, d)
    }

    fn read_all(text: &str, dim: Option<usize>) -> Vec<Result<Point<Rational>, PointsError>> {
        PointReader::<_, Rational>::new("p", text.as_bytes(), dim).collect()
    }

    #[test]
    fn rows_with_commas_and_spaces() {
        assert_eq!(
            parse_row::<Rational>(" 1/2 ,-1/3,\t0.25 ").unwrap(),
            vec![q(1, 2), q(-1, 3), q(1, 4)]
        );
        assert_eq!(
            parse_row::<Rational>("1 2 3").unwrap(),
            vec![q(1, 1), q(2, 1), q(3, 1)]
        );
        assert!(matches!(
            parse_row::<Rational>("1,2,"),
            Err(PointErrorKind::EmptyEntry)
        ));
        assert!(matches!(
            parse_row::<Rational>("1 x"),
            Err(PointErrorKind::BadNumber { entry: 1, .. })
        ));
        assert!(matches!(
            parse_row::<Rational>("  "),
            Err(PointErrorKind::EmptyRow)
        ));
    }

    #[test]
    fn text_lines_comments_and_errors() {
        let r = read_all("# c\n\n1 2 # note\r\n3,4\n", Some(2));
        let pts: Vec<Point<Rational>> = r.into_iter().map(Result::unwrap).collect();
        assert_eq!(pts.len(), 2);
        assert_eq!((pts[0].index, pts[0].line), (0, 3));
        assert_eq!((pts[1].index, pts[1].line), (1, 4));
        assert_eq!(pts[1].coords, vec![q(3, 1), q(4, 1)]);

        let r = read_all("1 2\n1 2 3\n4 5\n", Some(2));
        assert_eq!(r.len(), 2, "stops after the first error");
        let e = r[1].as_ref().unwrap_err();
        assert_eq!(e.line, Some(2));
        assert!(e
            .to_string()
            .starts_with("p:2: the point has 3 coordinates"));

        let r = read_all("1 2\n1 1/0\n", Some(2));
        assert_eq!(r[1].as_ref().unwrap_err().line, Some(2));

        let r = read_all("# nothing\n\n", None);
        assert!(matches!(
            r.as_slice(),
            [Err(PointsError {
                kind: PointErrorKind::Empty,
                ..
            })]
        ));
        assert!(matches!(
            read_all("", None).as_slice(),
            [Err(PointsError {
                kind: PointErrorKind::Empty,
                ..
            })]
        ));
        // no newline at the end
        assert_eq!(read_all("1 2", Some(2)).len(), 1);
        // not UTF-8
        let bad: &[u8] = b"1 2\n\xff 1\n";
        let r: Vec<_> = PointReader::<_, Rational>::new("p", bad, Some(2)).collect();
        assert!(matches!(
            r[1],
            Err(PointsError {
                line: Some(2),
                kind: PointErrorKind::NotUtf8,
                ..
            })
        ));
    }

    #[test]
    fn json_rows() {
        let r = read_all(" [ [0.5, \"1/3\"] ,\n[ -1 , 2e0 ] ]\n", Some(2));
        let pts: Vec<Point<Rational>> = r.into_iter().map(Result::unwrap).collect();
        assert_eq!(pts.len(), 2);
        assert_eq!(pts[0].coords, vec![q(1, 2), q(1, 3)]);
        assert_eq!(pts[1].coords, vec![q(-1, 1), q(2, 1)]);
        assert_eq!(pts[1].line, 2);
        for bad in [
            "[[1,2],]",
            "[[1,2] [3,4]]",
            "[[1,2]] x",
            "[[1,2]",
            "[[1,,2]]",
            "[[1,2,]]",
            "[[true,1]]",
            "[1,2]",
            "[[\"1/0\",1]]",
            "[[]]",
        ] {
            let r = read_all(bad, Some(2));
            assert!(r.iter().any(Result::is_err), "{bad} should fail");
        }
        assert!(matches!(
            read_all("[]", None).as_slice(),
            [Err(PointsError {
                kind: PointErrorKind::Empty,
                ..
            })]
        ));
    }

    #[test]
    fn limits_bound_rows() {
        let limits = PointsLimits {
            max_row_bytes: 8,
            max_columns: 3,
            ..PointsLimits::default()
        };
        let r: Vec<_> = PointReader::<_, Rational>::with_limits(
            "p",
            "1 2 3 4 5 6 7 8\n".as_bytes(),
            None,
            limits.clone(),
        )
        .collect();
        assert!(matches!(
            r[0],
            Err(PointsError {
                kind: PointErrorKind::RowTooLong { .. },
                ..
            })
        ));
        let r: Vec<_> =
            PointReader::<_, Rational>::with_limits("p", "1 2 3 4\n".as_bytes(), None, limits)
                .collect();
        assert!(matches!(
            r[0],
            Err(PointsError {
                kind: PointErrorKind::TooManyEntries { .. },
                ..
            })
        ));
    }

    /// The batch route ([`PointReader::next_raw`], then [`RowParser::parse`] of each row,
    /// stopping at the first error) on `text`, as the iterator's items would print.
    fn raw_route(text: &[u8], dim: Option<usize>, limits: &PointsLimits) -> Vec<String> {
        raw_route_from(text, dim, limits)
    }

    /// [`raw_route`] from any reader (e.g. a small buffer, so lines cross its end).
    fn raw_route_from(
        src: impl std::io::BufRead,
        dim: Option<usize>,
        limits: &PointsLimits,
    ) -> Vec<String> {
        let mut r = PointReader::<_, Rational>::with_limits("p", src, dim, limits.clone());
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
            max_row_bytes: 12,
            ..PointsLimits::default()
        };
        let cases: [&[u8]; 16] = [
            b"# c\n1 2\n\n 3, 4 # x\n",
            b"1 2\n1 x\n3 4\n",
            b"1 2\n1 2 3\n3 4\n",
            b"1 2\n1 x\n\xff\n",
            b"1 2\n\xff\n1 x\n",
            b"",
            b"# only comments\n\n",
            b"\xef\xbb\xbf1/2 2\n",
            b"1 2\n1,,2\n",
            b"1 2\n                    \n3 4\n",
            b"1 2\n3 4 5 6 7 8 9 10\n",
            b"1 2\n1 x\n3 4 5 6 7 8 9 10\n",
            b"[[1, 2], [\"1/3\", 4]]",
            b"[[1, 2], [1, 2, 3]]",
            b"[]",
            b"  \xc2\xa0\n1 2\n",
        ];
        for text in cases {
            for dim in [None, Some(2)] {
                for limits in [&PointsLimits::default(), &small] {
                    let it: Vec<String> =
                        PointReader::<_, Rational>::with_limits("p", text, dim, limits.clone())
                            .map(|item| format!("{item:?}"))
                            .collect();
                    assert_eq!(
                        raw_route(text, dim, limits),
                        it,
                        "{:?} dim {dim:?}",
                        String::from_utf8_lossy(text)
                    );
                }
            }
        }
    }

    #[test]
    fn the_one_pass_cut_gives_the_rows_lines_and_errors_of_the_iterator() {
        // expected: the iterator (it cuts every line by `read_line`, `from_utf8` and
        // `str::trim`); the batch route takes its one-pass ASCII cut when a line is whole
        // in the reader's buffer, so each text is also read through buffers of 1, 3 and 7
        // bytes (every line then crosses a buffer end and takes the general cut)
        let small = PointsLimits {
            max_row_bytes: 12,
            ..PointsLimits::default()
        };
        let cases: [&[u8]; 10] = [
            // white space of `str::trim` that `u8::is_ascii_whitespace` lacks (\x0B)
            b"1 2\n\x0b\x0c \t\r\n3 4\n",
            b"1 2\r\n3 4\r\n",
            b"1 2 # \xc3\xa9\n3 4\n",
            b"1 2\n\xc3\xa9 4\n",
            b"1 2\n3 4",
            b"\n\n# a\n  # b\n1 2\n",
            b"1 2#3\n#\n4 5 #\n",
            b"1 2\n\n\n\n\n\n\n\n\n\n\n\n\n3 4\n",
            b"1 2\n123456789012 3\n",
            b"1 2\n1 \x0b 2\n",
        ];
        for text in cases {
            for dim in [None, Some(2)] {
                for limits in [&PointsLimits::default(), &small] {
                    let it: Vec<String> =
                        PointReader::<_, Rational>::with_limits("p", text, dim, limits.clone())
                            .map(|item| format!("{item:?}"))
                            .collect();
                    let what = String::from_utf8_lossy(text);
                    assert_eq!(raw_route(text, dim, limits), it, "{what:?} dim {dim:?}");
                    for cap in [1, 3, 7] {
                        let src = std::io::BufReader::with_capacity(cap, text);
                        assert_eq!(
                            raw_route_from(src, dim, limits),
                            it,
                            "{what:?} dim {dim:?} buffer {cap}"
                        );
                    }
                }
            }
        }
    }
}
