//! `polardual-checker`: re-verify polardual's exact JSON output from the JSON alone.
//!
//! Nothing here depends on polardual; every check is plain rational arithmetic
//! (`num-rational`) on the numbers written in the file. Four kinds of document are
//! recognised (see `README.md`):
//!
//! * a CdV inertia certificate by `L D Lᵀ` (`"format": "polardual-cdv-certificate-1"`):
//!   [`cdv`];
//! * a CdV inertia certificate by a Schur complement
//!   (`"format": "polardual-cdv-schur-certificate-1"`): [`schur`];
//! * `polardual coords --json` output (has `"points"`): [`coords`];
//! * `polardual cone --json` output (has `"mu"`): [`cone`];
//! * a golden file (`"format": "polardual-golden"`): [`golden`].
//!
//! A document that cannot be read as its format is [`Malformed`] (exit status 2); a
//! readable document whose numbers violate an identity gives an [`Outcome`] with
//! failures (exit status 1).

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod cdv;
pub mod cone;
pub mod coords;
pub mod golden;
pub mod json;
pub mod schur;

pub use json::Malformed;

use serde_json::Value;

/// The format tag of a CdV inertia certificate (`L D Lᵀ`).
pub const CDV_FORMAT: &str = "polardual-cdv-certificate-1";

/// The format tag of a CdV inertia certificate by a bounded Schur complement.
pub const CDV_SCHUR_FORMAT: &str = "polardual-cdv-schur-certificate-1";

/// Which kind of document was checked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `polardual cdv --certificate` output, `L D Lᵀ` format.
    CdvCertificate,
    /// `polardual cdv --certificate` output, Schur-complement format.
    CdvSchurCertificate,
    /// `polardual coords --json` output.
    Coords,
    /// `polardual cone --json` output.
    Cone,
    /// A golden file (`polardual golden`, `"format": "polardual-golden"`).
    Golden,
}

/// The result of checking one readable document.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Outcome {
    /// What the document was.
    pub kind: Kind,
    /// One line on what was verified (used when nothing failed).
    pub summary: String,
    /// Every identity that failed, in words; empty when the document checks out.
    pub failures: Vec<String>,
}

impl Outcome {
    /// No identity failed.
    pub fn ok(&self) -> bool {
        self.failures.is_empty()
    }

    /// The text after `FILE: ` in the checker's report.
    pub fn line(&self) -> String {
        if self.ok() {
            format!("ok: {}", self.summary)
        } else {
            let more = if self.failures.len() > 1 {
                format!(" (and {} more)", self.failures.len() - 1)
            } else {
                String::new()
            };
            format!("FAILED: {}{more}", self.failures[0])
        }
    }
}

/// Check a parsed JSON document, detecting its kind.
///
/// # Errors
/// [`Malformed`] when the document is not one of the four formats, or a field has the
/// wrong type or number syntax.
pub fn check_value(v: &Value) -> Result<Outcome, Malformed> {
    let o = json::object(v, "document")?;
    if let Some(f) = o.get("format") {
        let f = json::string(f, "format")?;
        if f == CDV_FORMAT {
            return cdv::check(o);
        }
        if f == CDV_SCHUR_FORMAT {
            return schur::check(o);
        }
        if f == golden::GOLDEN_FORMAT {
            return golden::check(o);
        }
        return Err(Malformed(format!(
            "unknown format {f:?} (this checker reads {CDV_FORMAT:?}, {CDV_SCHUR_FORMAT:?} and {:?})",
            golden::GOLDEN_FORMAT
        )));
    }
    if o.contains_key("points") {
        return coords::check(o);
    }
    if o.contains_key("mu") {
        return cone::check(o);
    }
    Err(Malformed(
        "not a polardual document: expected a \"format\" field (CdV certificate), \
         \"points\" (coords --json) or \"mu\" (cone --json)"
            .to_string(),
    ))
}

/// Parse and check a document given as text.
///
/// # Errors
/// [`Malformed`] for invalid JSON or as in [`check_value`].
pub fn check_str(text: &str) -> Result<Outcome, Malformed> {
    let v: Value =
        serde_json::from_str(text).map_err(|e| Malformed(format!("invalid JSON: {e}")))?;
    check_value(&v)
}
