//! Readers and writers: cdd `.ext`/`.ine`, OFF, JSON; exact number syntax.
//!
//! - [`parse_number`]: integers, `p/q`, decimals and exponents, read **exactly**.
//! - [`read_cdd`], [`read_off`], [`read_json`]: one format each, from text.
//! - [`read_file`] / [`read_str`]: dispatch on the extension (`.ext`, `.ine`, `.off`,
//!   `.json`) or, failing that, on the content ([`sniff`]); errors are an [`IoError`]
//!   whose `Display` is one line `FILE:LINE: cause`.
//! - [`write_ine`], [`write_ext`], [`write_json`]: a [`Polytope`](crate::Polytope) in each format; the
//!   readers read them back to the same rows.
//!
//! - [`report`]: the writers of every command's results (text and JSON), numbers printed
//!   by [`print::Print`]; the command line only hands its results to them.
//!
//! - [`points`]: point and value files (`--at`, `--points`, `--values`), read as a stream
//!   ([`PointReader`], [`parse_row`]), and [`InputOrder`], which reports per-vertex results
//!   against the input rows.
//!
//! Every reader returns a [`Parsed`]: the rows in input order with their source lines, and
//! the `linearity` rows of cdd; [`Parsed::into_generators`] / [`Parsed::into_inequalities`]
//! expand linearity into the plain rows the [`Polytope`](crate::Polytope) constructors take.
//!
//! No reader panics or allocates in proportion to an untrusted count: sizes are checked
//! against [`ReadLimits`] first and rows are pushed as they are read.

mod cdd;
mod error;
pub mod interval;
mod json;
mod number;
mod off;
pub mod output;
pub mod points;
pub mod print;
pub mod report;
mod write;

pub use cdd::{read_cdd, read_cdd_with};
pub use error::{ErrorKind, ParseError};
pub use json::{read_json, read_json_with};
pub use number::{exact_string, parse_number, parse_number_with, NumberError, NumberLimits};
pub use off::{read_off, read_off_with};
pub use output::{check_output, read_bounded, write_atomic, OutputError, ReadError};
pub use points::{
    parse_row, parse_row_with, InputOrder, Point, PointErrorKind, PointReader, PointsError,
    PointsLimits, Reported,
};
pub(crate) use write::generator_rows;
pub use write::{
    write_cdv_certificate, write_cdv_schur_certificate, write_ext, write_ext_rows, write_ine,
    write_ine_rows, write_json, write_json_within,
};

use crate::polytope::{Generator, Inequality};
use crate::scalar::{ExactScalar, Rational};
use std::path::Path;

/// Which representation a file holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// A V-representation: points and rays (cdd `.ext`).
    V,
    /// An H-representation: inequalities (cdd `.ine`).
    H,
}

/// A file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Format {
    /// cdd, with the representation to assume when the file has no keyword
    /// (`.ext` → `Some(Kind::V)`, `.ine` → `Some(Kind::H)`).
    Cdd(Option<Kind>),
    /// Geomview OFF (vertices only; faces are read and ignored).
    Off,
    /// The crate's JSON (`{"vertices", "rays"}` or `{"inequalities"}`).
    Json,
}

impl Format {
    /// The format named by a file extension (case-insensitive): `ext`, `ine`, `off`,
    /// `json`; `None` for anything else.
    pub fn from_extension(ext: &str) -> Option<Format> {
        match ext.to_ascii_lowercase().as_str() {
            "ext" => Some(Format::Cdd(Some(Kind::V))),
            "ine" => Some(Format::Cdd(Some(Kind::H))),
            "off" => Some(Format::Off),
            "json" => Some(Format::Json),
            _ => None,
        }
    }
}

/// Guesses the format from the content: a line whose first word is `begin` → cdd (without
/// a hint); first non-blank character `{` or `[` → JSON; first word starting with `OFF`,
/// `4OFF` or `nOFF` → OFF. `None` otherwise.
pub fn sniff(text: &str) -> Option<Format> {
    let trimmed = text.trim_start();
    if trimmed.starts_with('{') || trimmed.starts_with('[') {
        return Some(Format::Json);
    }
    // The first word that is not in a `#` comment.
    let first_word = text
        .lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .find(|l| !l.is_empty())
        .and_then(|l| l.split_ascii_whitespace().next());
    if let Some(w) = first_word {
        if w.starts_with("OFF") || w.starts_with("4OFF") || w.starts_with("nOFF") {
            return Some(Format::Off);
        }
    }
    if text.lines().any(|l| {
        l.split_ascii_whitespace()
            .next()
            .is_some_and(|w| w.eq_ignore_ascii_case("begin"))
    }) {
        return Some(Format::Cdd(None));
    }
    None
}

/// Size limits of the readers, checked before anything is allocated.
///
/// Memory is proportional to the rows actually present in the input, never to a count
/// announced in a header. One short literal may still denote a long number (`1e10000` has
/// 10 001 digits), so the value size is bounded by [`NumberLimits`] per number, not by the
/// input length.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ReadLimits {
    /// Limits on each number.
    pub number: NumberLimits,
    /// Largest number of rows (cdd `m`, OFF vertex count, JSON rows). Default: 1 000 000.
    pub max_rows: usize,
    /// Largest number of entries on a row (cdd `n`, i.e. dimension + 1; JSON row length;
    /// OFF dimension + 1). Default: 1 000.
    pub max_columns: usize,
    /// Largest nesting depth of JSON arrays and objects. Default: 64.
    pub max_json_depth: usize,
    /// Largest input read by [`read_file`], in bytes, counted as the bytes arrive (pipes
    /// and devices included). Default: 256 MiB.
    pub max_file_bytes: u64,
}

impl Default for ReadLimits {
    fn default() -> Self {
        ReadLimits {
            number: NumberLimits::default(),
            max_rows: 1_000_000,
            max_columns: 1_000,
            max_json_depth: 64,
            max_file_bytes: 1 << 28,
        }
    }
}

/// The rows of a file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Rows<Q> {
    /// A V-representation: points and rays in input order.
    Generators(Vec<Generator<Q>>),
    /// An H-representation: inequalities `a·y ≤ b` in input order.
    Inequalities(Vec<Inequality<Q>>),
}

/// What a reader read: the rows in input order, their source lines and cdd's linearity.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Parsed<Q> {
    /// The file name or path (`"<input>"` when read from a string without a name).
    pub file: String,
    /// The ambient dimension `d` (cdd `n − 1`; the row length for OFF/JSON). Not yet
    /// validated: the polytope layer rejects `d = 0`.
    pub dim: usize,
    /// The rows, in input order.
    pub rows: Rows<Q>,
    /// The 1-based source line of each row (same length as the rows).
    pub lines: Vec<usize>,
    /// The 0-based indices of the rows listed on cdd's `linearity` line (ascending, no
    /// repeats): equalities in an H-representation, lines (ray rows whose negatives are
    /// also in the cone) in a V-representation. Empty for OFF and JSON.
    pub linearity: Vec<usize>,
}

impl<Q: ExactScalar> Parsed<Q> {
    /// The representation.
    pub fn kind(&self) -> Kind {
        match self.rows {
            Rows::Generators(_) => Kind::V,
            Rows::Inequalities(_) => Kind::H,
        }
    }

    /// The number of rows as read (before linearity expansion).
    pub fn len(&self) -> usize {
        self.lines.len()
    }

    /// `true` if there are no rows.
    pub fn is_empty(&self) -> bool {
        self.lines.is_empty()
    }

    /// The generators for [`Polytope::from_generators`](crate::Polytope::from_generators), or `None` for an
    /// H-representation. Rows `0..len()` keep their input indices; for each linearity row
    /// `r` (a ray) the ray `−r` is appended after them, in linearity order, so that the
    /// cone contains the line `R·r`. (Such a polyhedron is not pointed; the polytope layer
    /// reports it.)
    pub fn into_generators(self) -> Option<Vec<Generator<Q>>> {
        match self.rows {
            Rows::Generators(mut g) => {
                for &i in &self.linearity {
                    if let Some(Generator::Ray(r)) = g.get(i) {
                        let neg = r.iter().map(|x| x.neg()).collect();
                        g.push(Generator::Ray(neg));
                    }
                }
                Some(g)
            }
            Rows::Inequalities(_) => None,
        }
    }

    /// The inequalities for [`Polytope::from_inequalities`](crate::Polytope::from_inequalities), or `None` for a
    /// V-representation. Rows `0..len()` keep their input indices; for each equality row
    /// `a·y ≤ b` (a linearity row) the reverse inequality `−a·y ≤ −b` is appended after
    /// them, in linearity order.
    pub fn into_inequalities(self) -> Option<Vec<Inequality<Q>>> {
        match self.rows {
            Rows::Inequalities(mut h) => {
                for &i in &self.linearity {
                    if let Some(row) = h.get(i) {
                        let rev = Inequality {
                            a: row.a.iter().map(|x| x.neg()).collect(),
                            b: row.b.neg(),
                        };
                        h.push(rev);
                    }
                }
                Some(h)
            }
            Rows::Generators(_) => None,
        }
    }

    /// The 1-based source line of row `row` of the *expanded* rows of
    /// [`Parsed::into_generators`] / [`Parsed::into_inequalities`] (an appended row maps
    /// to the line of its linearity row), for error messages.
    pub fn line_of_row(&self, row: usize) -> Option<usize> {
        if let Some(&l) = self.lines.get(row) {
            return Some(l);
        }
        let k = row.checked_sub(self.lines.len())?;
        let i = *self.linearity.get(k)?;
        self.lines.get(i).copied()
    }

    /// The one-line message `FILE:LINE: problem` of a polytope-level error, the 0-based
    /// row index mapped to its source line; the text the CLI prints after `error: ` (the
    /// budget errors name the CLI flag that raises the limit).
    pub fn polytope_error_message(&self, e: &crate::PolytopeError) -> String {
        use crate::PolytopeError as E;
        let file = &self.file;
        let at = |row: usize| match self.line_of_row(row) {
            Some(l) => format!("{file}:{l}"),
            None => file.clone(),
        };
        let line = |row: usize| {
            self.line_of_row(row)
                .map_or_else(|| format!("row {row}"), |l| format!("line {l}"))
        };
        match *e {
            E::WrongLength { row, expected, got } => {
                format!("{}: row has {got} coordinates, expected {expected}", at(row))
            }
            E::Duplicate { row, first } => {
                format!("{}: this row duplicates the row on {}", at(row), line(first))
            }
            E::ZeroRay { row } => format!("{}: a ray with zero direction", at(row)),
            E::ContradictoryRow { row } => format!(
                "{}: an inequality with zero normal and negative right-hand side: the polyhedron is empty",
                at(row)
            ),
            E::BudgetExceeded { what, .. } if what == crate::polytope::FACE_WORK => format!(
                "{file}: {e}; raise the limit with --max-face-work N (the ine and ext outputs need no face lattice)"
            ),
            E::BudgetExceeded { .. } => {
                format!("{file}: {e}; raise the limit with --max-dd-work N")
            }
            E::LimitExceeded { what, .. } if what.contains("rays") => {
                format!("{file}: {e}; raise the limit with --max-dd-rays N")
            }
            _ => format!("{file}: {e}"),
        }
    }

    /// The message `ORIGIN: problem` of a coordinate error at a point (`origin` names the
    /// point, e.g. `PTS:LINE` or `--at`); for an H-representation the violated facet is
    /// also named by its line in this file.
    pub fn coord_error_message(
        &self,
        origin: &str,
        e: &crate::coordinates::CoordError,
        order: &points::InputOrder<Q>,
    ) -> String {
        use crate::coordinates::CoordError as E;
        let facet = match *e {
            E::Outside { facet, .. } | E::OnFacetHyperplane { facet, .. } => Some(facet),
            _ => None,
        };
        let hint = facet
            .and_then(|k| Some((k, self.line_of_row(order.facet_row(k)?)?)))
            .map_or_else(String::new, |(k, l)| {
                format!(" [facet {k} is the inequality on {}:{l}]", self.file)
            });
        format!("{origin}: {e}{hint}")
    }
}

/// An error of [`read_file`] / [`read_str`]: the file name with the cause. `Display` is one
/// line, `FILE:LINE: cause` or `FILE: cause`.
#[derive(Debug, thiserror::Error)]
pub enum IoError {
    /// The file could not be read.
    #[error("{file}: cannot read: {source}")]
    Read {
        /// The path.
        file: String,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// More than [`ReadLimits::max_file_bytes`] bytes arrived.
    #[error("{file}: the input has more than {limit} bytes")]
    TooLarge {
        /// The path.
        file: String,
        /// The limit.
        limit: u64,
    },
    /// The input contains a NUL byte.
    #[error("{file}: byte {offset} is a NUL byte: this is binary data, not a text file")]
    Binary {
        /// The path.
        file: String,
        /// 0-based offset of the first NUL byte.
        offset: u64,
    },
    /// Neither the extension nor the content tells the format.
    #[error("{file}: unknown format: name it .ext, .ine, .off or .json, or start it with a cdd `begin` block, `OFF` or a JSON object")]
    UnknownFormat {
        /// The path.
        file: String,
    },
    /// The content is malformed.
    #[error("{file}:{}", display_parse(error))]
    Parse {
        /// The path.
        file: String,
        /// The reader's error (with its line).
        #[source]
        error: ParseError,
    },
}

fn display_parse(e: &ParseError) -> String {
    match e.line {
        Some(l) => format!("{l}: {}", e.kind),
        None => format!(" {}", e.kind),
    }
}

impl IoError {
    /// The reader's error, if the content was at fault.
    pub fn parse_error(&self) -> Option<&ParseError> {
        match self {
            IoError::Parse { error, .. } => Some(error),
            _ => None,
        }
    }
}

/// Reads a polyhedron file with the default [`ReadLimits`], choosing the format by the
/// extension (`.ext`, `.ine`, `.off`, `.json`, any case) or else by [`sniff`]. The path
/// `-` is standard input.
pub fn read_file<Q: ExactScalar>(path: &Path) -> Result<Parsed<Q>, IoError> {
    read_file_with(path, &ReadLimits::default())
}

/// [`read_file`] with explicit limits. The bytes are counted as they arrive, so a pipe or
/// a device (`/dev/zero`, `/dev/stdin`) stops at [`ReadLimits::max_file_bytes`] like a
/// regular file; a NUL byte stops the read at once ([`IoError::Binary`]).
pub fn read_file_with<Q: ExactScalar>(
    path: &Path,
    limits: &ReadLimits,
) -> Result<Parsed<Q>, IoError> {
    let (file, read) = output::read_path_bounded(path, limits.max_file_bytes);
    let bytes = match read {
        Ok(b) => b,
        Err(ReadError::TooLarge { limit }) => return Err(IoError::TooLarge { file, limit }),
        Err(ReadError::Binary { offset }) => return Err(IoError::Binary { file, offset }),
        Err(ReadError::Io(source)) => return Err(IoError::Read { file, source }),
    };
    let format = path
        .extension()
        .and_then(|e| e.to_str())
        .and_then(Format::from_extension);
    read_bytes_with(&file, &bytes, format, limits)
}

/// Reads text with the default limits. `file` names it in errors and in
/// [`Parsed::file`]; `format` `None` means [`sniff`].
pub fn read_str<Q: ExactScalar>(
    file: &str,
    text: &str,
    format: Option<Format>,
) -> Result<Parsed<Q>, IoError> {
    read_str_with(file, text, format, &ReadLimits::default())
}

/// [`read_str`] with explicit limits.
pub fn read_str_with<Q: ExactScalar>(
    file: &str,
    text: &str,
    format: Option<Format>,
    limits: &ReadLimits,
) -> Result<Parsed<Q>, IoError> {
    let format = match format.or_else(|| sniff(text)) {
        Some(f) => f,
        None => {
            if text.trim().is_empty() {
                return Err(IoError::Parse {
                    file: file.to_string(),
                    error: ParseError::nowhere(ErrorKind::Empty),
                });
            }
            return Err(IoError::UnknownFormat {
                file: file.to_string(),
            });
        }
    };
    let result = match format {
        Format::Cdd(hint) => read_cdd_with(text, hint, limits),
        Format::Off => read_off_with(text, limits),
        Format::Json => read_json_with(text, limits),
    };
    match result {
        Ok(mut p) => {
            p.file = file.to_string();
            Ok(p)
        }
        Err(error) => Err(IoError::Parse {
            file: file.to_string(),
            error,
        }),
    }
}

/// Reads bytes (which must be UTF-8) like [`read_str_with`].
pub fn read_bytes_with<Q: ExactScalar>(
    file: &str,
    bytes: &[u8],
    format: Option<Format>,
    limits: &ReadLimits,
) -> Result<Parsed<Q>, IoError> {
    match std::str::from_utf8(bytes) {
        // a UTF-8 byte order mark is not part of the text
        Ok(text) => read_str_with(
            file,
            text.strip_prefix('\u{feff}').unwrap_or(text),
            format,
            limits,
        ),
        Err(e) => {
            let valid = bytes.get(..e.valid_up_to()).unwrap_or(&[]);
            let line = 1 + valid.iter().filter(|&&b| b == b'\n').count();
            Err(IoError::Parse {
                file: file.to_string(),
                error: ParseError::at(line, ErrorKind::NotUtf8),
            })
        }
    }
}

/// Fuzz entry point: runs every reader on arbitrary bytes, and for each input that reads,
/// writes its rows back ([`write_ext_rows`] / [`write_ine_rows`]) and checks that they
/// read back to the same rows.
///
/// # Panics
/// Never on malformed input; only if a round trip fails, which is a bug of this module.
pub fn fuzz_parse(bytes: &[u8]) {
    let limits = ReadLimits::default();
    let _ = read_bytes_with::<Rational>("<fuzz>", bytes, None, &limits);
    let Ok(text) = std::str::from_utf8(bytes) else {
        return;
    };
    let _ = parse_number::<Rational>(text);
    let _ = sniff(text);
    let results = [
        read_cdd_with::<Rational>(text, None, &limits),
        read_cdd_with::<Rational>(text, Some(Kind::V), &limits),
        read_cdd_with::<Rational>(text, Some(Kind::H), &limits),
        read_off_with::<Rational>(text, &limits),
        read_json_with::<Rational>(text, &limits),
    ];
    // Written values may have more digits than the input had (`1e10000`), so the round
    // trip re-reads without the digit limit.
    let relaxed = ReadLimits {
        number: NumberLimits {
            max_digits: usize::MAX,
            ..limits.number.clone()
        },
        ..limits.clone()
    };
    for parsed in results.into_iter().flatten() {
        let parsed: Parsed<Rational> = parsed;
        match &parsed.rows {
            Rows::Generators(g) => {
                let again =
                    read_cdd_with::<Rational>(&write_ext_rows(parsed.dim, g), None, &relaxed);
                assert_eq!(
                    again.map(|p| p.rows),
                    Ok(parsed.rows.clone()),
                    "ext round trip"
                );
            }
            Rows::Inequalities(h) => {
                let again =
                    read_cdd_with::<Rational>(&write_ine_rows(parsed.dim, h), None, &relaxed);
                assert_eq!(
                    again.map(|p| p.rows),
                    Ok(parsed.rows.clone()),
                    "ine round trip"
                );
            }
        }
    }
}

#[cfg(test)]
mod tests;
