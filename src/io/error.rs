//! Errors of the readers.

use super::number::NumberError;
use std::fmt;

/// A reader error: the 1-based source line (when there is one) and the cause.
///
/// Its `Display` is `line L: cause` (or just `cause`); [`super::IoError`] puts the file name
/// in front: `FILE:L: cause`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseError {
    /// The 1-based line of the input where the problem was found, if it has one.
    pub line: Option<usize>,
    /// What is wrong.
    pub kind: ErrorKind,
}

impl ParseError {
    pub(crate) fn at(line: usize, kind: ErrorKind) -> Self {
        ParseError {
            line: Some(line),
            kind,
        }
    }
    pub(crate) fn nowhere(kind: ErrorKind) -> Self {
        ParseError { line: None, kind }
    }
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(l) => write!(f, "line {l}: {}", self.kind),
            None => write!(f, "{}", self.kind),
        }
    }
}

impl std::error::Error for ParseError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.kind)
    }
}

/// The cause of a [`ParseError`]. Row and entry indices are 0-based (the row among the
/// data rows in input order, the entry among the numbers of the row); messages phrase them
/// so that the line number identifies the row.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ErrorKind {
    /// The input has no content (only whitespace or comments).
    #[error("the file is empty")]
    Empty,
    /// The bytes are not UTF-8 (the line is the one holding the first bad byte).
    #[error("the file is not valid UTF-8 text")]
    NotUtf8,
    /// A cdd file without a `begin` line.
    #[error(
        "no `begin` line: a cdd file needs `begin`, the header `m n numtype`, the rows and `end`"
    )]
    NoBegin,
    /// A cdd file with neither `V-representation` nor `H-representation` before `begin`,
    /// read without a hint from the file extension.
    #[error("cannot tell V- from H-representation: write `V-representation` or `H-representation` before `begin`, or name the file .ext or .ine")]
    NoRepresentation,
    /// Both representation keywords before `begin` (the line is the second one).
    #[error("both `V-representation` and `H-representation` appear before `begin`")]
    ConflictingRepresentation,
    /// A header line that is not of the expected shape.
    #[error("malformed header: {reason}")]
    BadHeader {
        /// What is wrong with it.
        reason: String,
    },
    /// A count in a header that is not a positive integer (`m`, `n` in cdd; vertex count
    /// in OFF).
    #[error("{what} must be a positive integer, found `{text}`")]
    BadCount {
        /// Which count.
        what: &'static str,
        /// The text found (shortened, escaped).
        text: String,
    },
    /// cdd `n < 2`: a row needs the leading entry and at least one coordinate.
    #[error("n = {n} columns: a row needs the leading entry and at least one coordinate, so n must be at least 2")]
    TooFewColumns {
        /// The column count found.
        n: usize,
    },
    /// A size beyond the configured limit (see [`super::ReadLimits`]).
    #[error("{what} = {value} exceeds the limit of {limit}")]
    LimitExceeded {
        /// What is too large.
        what: &'static str,
        /// The value found (as text: it may not fit a machine integer).
        value: String,
        /// The limit.
        limit: usize,
    },
    /// A cdd numtype other than `integer`, `rational`, `real`.
    #[error("unknown number type `{numtype}`: expected integer, rational or real")]
    UnknownNumtype {
        /// The word found (shortened, escaped).
        numtype: String,
    },
    /// A row with the wrong number of entries.
    #[error("expected {expected} entries on this row, found {got}")]
    WrongEntryCount {
        /// The 0-based data row.
        row: usize,
        /// The number of entries expected.
        expected: usize,
        /// The number found.
        got: usize,
    },
    /// A cdd file whose numbers run out in the middle of a row, at `end` (the line of
    /// `end`) or at the end of the file (its last line). cdd rows may continue on the
    /// next line, so only the last row can be short.
    #[error("the last row (from line {start}) has only {got} of its {expected} entries before {}", if *at_eof { "the end of the file" } else { "`end`" })]
    ShortLastRow {
        /// The 0-based data row.
        row: usize,
        /// The 1-based line where the row starts.
        start: usize,
        /// The number of entries of a row (cdd `n`).
        expected: usize,
        /// The entries found.
        got: usize,
        /// `true` if the file ended, `false` if `end` came.
        at_eof: bool,
    },
    /// An entry that is not a number.
    #[error("entry {} of the row: {error}", entry + 1)]
    BadNumber {
        /// The 0-based data row.
        row: usize,
        /// The 0-based entry within the row.
        entry: usize,
        /// Why it is not a number.
        #[source]
        error: NumberError,
    },
    /// Fewer data rows than the header promised, before `end` or the end of the file.
    #[error("expected {expected} rows, found only {got} before {}", if *at_eof { "the end of the file" } else { "`end`" })]
    TooFewRows {
        /// The promised count.
        expected: usize,
        /// The rows found.
        got: usize,
        /// `true` if the file ended, `false` if `end` came early.
        at_eof: bool,
    },
    /// Another number where `end` was expected (after `m` rows of `n` numbers).
    #[error("expected `end` after {expected} rows, found another number (a row has the header's n numbers and may continue on the next line)")]
    TooManyRows {
        /// The promised count.
        expected: usize,
    },
    /// The file ends after the last row without `end`.
    #[error("missing `end` after the last row")]
    MissingEnd,
    /// A malformed `linearity k i1 … ik` line.
    #[error("malformed linearity line: {reason}")]
    BadLinearity {
        /// What is wrong with it.
        reason: String,
    },
    /// A cdd or lrs option that cannot be read as the peers read it (the line is the
    /// option's).
    #[error("unsupported option: {reason}")]
    BadOption {
        /// What is wrong with it.
        reason: String,
    },
    /// A linearity index outside `1..=m` (the line is that of `linearity`).
    #[error("linearity index {index} is not a row number in 1..={m}")]
    LinearityOutOfRange {
        /// The 1-based index as written.
        index: String,
        /// The row count.
        m: usize,
    },
    /// A V-row listed under `linearity` that is a point: only rays (leading 0) can be lines.
    #[error("this row is listed under linearity but is a point (leading entry nonzero); only rays (leading 0) can be lines")]
    LinearityPoint {
        /// The 0-based data row.
        row: usize,
    },
    /// A V-row with a negative leading entry.
    #[error("the leading entry of a V-row must be 0 (ray) or positive (the point v/t), found a negative number")]
    NegativeLeadingEntry {
        /// The 0-based data row.
        row: usize,
    },
    /// A malformed OFF face line.
    #[error("malformed face: {reason}")]
    BadFace {
        /// What is wrong with it.
        reason: String,
    },
    /// Malformed JSON (the line of the error is in [`ParseError::line`]).
    #[error("invalid JSON at column {column}: {message}")]
    Json {
        /// The 1-based column (in characters).
        column: usize,
        /// What is wrong.
        message: String,
    },
    /// Well-formed JSON of the wrong shape (wrong types, missing fields).
    #[error("{message}")]
    JsonShape {
        /// What is wrong.
        message: String,
    },
    /// A JSON row whose length differs from the first row's.
    #[error("`{key}` row {row} has {got} entries, expected {expected}")]
    JsonRowLength {
        /// The field (`vertices`, `rays`, `inequalities`).
        key: &'static str,
        /// The 0-based row index within that field.
        row: usize,
        /// The expected length.
        expected: usize,
        /// The length found.
        got: usize,
    },
    /// A JSON entry that is not a number in our syntax.
    #[error("`{key}` row {row} entry {entry}: {error}")]
    JsonBadNumber {
        /// The field (`vertices`, `rays`, `inequalities`).
        key: &'static str,
        /// The 0-based row index within that field.
        row: usize,
        /// The 0-based entry.
        entry: usize,
        /// Why it is not a number.
        #[source]
        error: NumberError,
    },
}
