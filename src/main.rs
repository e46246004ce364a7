//! `polardual`: the command-line front end. It only parses, calls the library and prints;
//! no mathematics lives here. See `DESIGN.md` for the stable interface.
//!
//! Exit status: 0 everything held / was computed, 1 an identity or a comparison failed,
//! 2 bad input or usage (one `error:` line on stderr).
#![forbid(unsafe_code)]
#![warn(missing_docs)]

use clap::{ArgGroup, Parser, Subcommand, ValueEnum};
use polardual::check::{verify_corpus, CaseReport};
use polardual::io::{self, Kind, Parsed};
use polardual::{Polytope, PolytopeError, Rational};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Exact generalized barycentric coordinates by the polar dual (Ju–Schaefer–Warren–Desbrun).
#[derive(Debug, Parser)]
#[command(name = "polardual", version, about, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// Output formats of `hull`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum HullOut {
    /// cdd H-representation.
    Ine,
    /// cdd V-representation.
    Ext,
    /// JSON.
    Json,
}

/// Output formats of `dual`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum DualOut {
    /// cdd V-representation.
    Ext,
    /// JSON.
    Json,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Check every identity on the built-in corpus (exit 1 if one fails).
    Verify {
        /// Print a JSON report instead of the table.
        #[arg(long)]
        json: bool,
    },
    /// Exact V <-> H conversion of a polyhedron.
    Hull {
        /// Input file: .ext, .ine, .off or .json.
        file: PathBuf,
        /// Output format (default: ine for V input, ext for H input).
        #[arg(long, value_enum)]
        out: Option<HullOut>,
    },
    /// The polar dual of P - x.
    Dual {
        /// Input file.
        file: PathBuf,
        /// The point x (default 0), e.g. 1/2,1/3,1/4.
        #[arg(long, allow_hyphen_values = true, value_name = "X")]
        at: Option<String>,
        /// Output format.
        #[arg(long, value_enum)]
        out: Option<DualOut>,
    },
    /// Wachspress coordinates at a point or at many points.
    #[command(group(ArgGroup::new("where").required(true).args(["at", "points"])))]
    Coords {
        /// Input file.
        file: PathBuf,
        /// One point, e.g. 1/2,1/3,1/4.
        #[arg(long, allow_hyphen_values = true, value_name = "X")]
        at: Option<String>,
        /// A file of points, one per line (or a JSON array of arrays).
        #[arg(long, value_name = "PTS")]
        points: Option<PathBuf>,
        /// Also the gradients.
        #[arg(long)]
        gradient: bool,
        /// Evaluate in f64 (same combinatorics).
        #[arg(long = "f64")]
        float: bool,
        /// Allow points outside P (exterior extension).
        #[arg(long)]
        extend: bool,
        /// JSON output.
        #[arg(long)]
        json: bool,
    },
    /// Vector coordinates of a vector in a pointed cone.
    Cone {
        /// Input file (rays).
        file: PathBuf,
        /// The vector V.
        #[arg(long, required = true, allow_hyphen_values = true, value_name = "V")]
        vector: String,
        /// JSON output.
        #[arg(long)]
        json: bool,
    },
    /// The Colin de Verdière matrix by the cone construction, with exact inertia.
    Cdv {
        /// Input file.
        file: PathBuf,
        /// JSON output.
        #[arg(long)]
        json: bool,
        /// Write a re-checkable inertia certificate here.
        #[arg(long, value_name = "OUT")]
        certificate: Option<PathBuf>,
    },
    /// Compare values computed elsewhere against the exact coordinates.
    Check {
        /// Input file.
        file: PathBuf,
        /// The points, one per line.
        #[arg(long, required = true, value_name = "PTS")]
        points: PathBuf,
        /// The values to check, one row per point.
        #[arg(long, required = true, value_name = "VALS")]
        values: PathBuf,
        /// Tolerance.
        #[arg(long, value_name = "T")]
        tol: Option<String>,
        /// JSON output.
        #[arg(long)]
        json: bool,
    },
    /// Draw a 2D polygon (and a point) as SVG.
    Draw {
        /// Input file.
        file: PathBuf,
        /// The point x.
        #[arg(long, allow_hyphen_values = true, value_name = "X")]
        at: Option<String>,
        /// The SVG file to write.
        #[arg(short = 'o', long = "output", required = true, value_name = "OUT.svg")]
        output: PathBuf,
    },
}

fn main() -> ExitCode {
    // clap prints help/version with status 0 and usage errors with status 2
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => e.exit(),
    };
    match cli.command {
        Command::Verify { json } => verify(json),
        Command::Hull { file, out } => hull(&file, out),
        Command::Dual { .. } => not_yet("dual"),
        Command::Coords { .. } => not_yet("coords"),
        Command::Cone { .. } => not_yet("cone"),
        Command::Cdv { .. } => not_yet("cdv"),
        Command::Check { .. } => not_yet("check"),
        Command::Draw { .. } => not_yet("draw"),
    }
}

/// Prints one `error:` line and returns status 2.
fn usage_error(msg: &str) -> ExitCode {
    eprintln!("error: {msg}");
    ExitCode::from(2)
}

fn not_yet(cmd: &str) -> ExitCode {
    usage_error(&format!("'{cmd}' is not implemented yet"))
}

/// `hull FILE [--out ine|ext|json]`: reads the file, computes the exact hull and prints
/// the other representation (or JSON).
fn hull(file: &Path, out: Option<HullOut>) -> ExitCode {
    let parsed = match io::read_file::<Rational>(file) {
        Ok(p) => p,
        Err(e) => return usage_error(&e.to_string()),
    };
    let kind = parsed.kind();
    let built = match kind {
        Kind::V => Polytope::from_generators(&parsed.clone().into_generators().unwrap_or_default()),
        Kind::H => {
            Polytope::from_inequalities(&parsed.clone().into_inequalities().unwrap_or_default())
        }
    };
    let p = match built {
        Ok(p) => p,
        Err(e) => return usage_error(&polytope_error_message(&parsed, &e)),
    };
    let out = out.unwrap_or(match kind {
        Kind::V => HullOut::Ine,
        Kind::H => HullOut::Ext,
    });
    match out {
        HullOut::Ine => emit(&io::write_ine(&p)),
        HullOut::Ext => emit(&io::write_ext(&p)),
        HullOut::Json => emit(&format!("{:#}\n", io::write_json(&p))),
    }
    ExitCode::SUCCESS
}

/// One line `FILE:LINE: problem` for a polytope-level error, the 0-based row index mapped
/// to its source line.
fn polytope_error_message(parsed: &Parsed<Rational>, e: &PolytopeError) -> String {
    let file = &parsed.file;
    let at = |row: usize| match parsed.line_of_row(row) {
        Some(l) => format!("{file}:{l}"),
        None => file.clone(),
    };
    let line = |row: usize| {
        parsed
            .line_of_row(row)
            .map_or_else(|| format!("row {row}"), |l| format!("line {l}"))
    };
    match *e {
        PolytopeError::WrongLength { row, expected, got } => {
            format!("{}: row has {got} coordinates, expected {expected}", at(row))
        }
        PolytopeError::Duplicate { row, first } => {
            format!("{}: this row duplicates the row on {}", at(row), line(first))
        }
        PolytopeError::ZeroRay { row } => format!("{}: a ray with zero direction", at(row)),
        PolytopeError::ContradictoryRow { row } => format!(
            "{}: an inequality with zero normal and negative right-hand side: the polyhedron is empty",
            at(row)
        ),
        _ => format!("{file}: {e}"),
    }
}

/// Writes to stdout, treating a closed pipe as success.
fn emit(text: &str) {
    let mut out = std::io::stdout().lock();
    let _ = out.write_all(text.as_bytes());
    let _ = out.flush();
}

fn verify(json: bool) -> ExitCode {
    let reports = verify_corpus();
    let checks: usize = reports.iter().map(|r| r.checks.len()).sum();
    let failed: usize = reports.iter().map(|r| r.checks.len() - r.passed()).sum();
    if json {
        let cases: Vec<serde_json::Value> = reports
            .iter()
            .map(|r| {
                serde_json::json!({
                    "name": r.name,
                    "dimension": r.dimension,
                    "checks": r.checks,
                })
            })
            .collect();
        let doc = serde_json::json!({
            "cases": cases,
            "summary": {"cases": reports.len(), "checks": checks, "failed": failed},
        });
        emit(&format!("{doc:#}\n"));
    } else {
        emit(&table(&reports, checks, failed));
    }
    if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// The human-readable `verify` table, failures listed under their case.
fn table(reports: &[CaseReport], checks: usize, failed: usize) -> String {
    let fv = |r: &CaseReport| {
        let parts: Vec<String> = r.f_vector.iter().map(usize::to_string).collect();
        format!("({})", parts.join(", "))
    };
    let w = reports
        .iter()
        .map(|r| r.name.len())
        .max()
        .unwrap_or(4)
        .max(4);
    let wf = reports
        .iter()
        .map(|r| fv(r).len())
        .max()
        .unwrap_or(8)
        .max(8);
    let mut s = format!(
        "{:<w$}  {:>3}  {:>5}  {:>4}  {:>6}  {:<wf$}  {:>7}  result\n",
        "case", "dim", "verts", "rays", "facets", "f-vector", "checks"
    );
    let failed_cases = reports.iter().filter(|r| !r.ok()).count();
    for r in reports {
        s.push_str(&format!(
            "{:<w$}  {:>3}  {:>5}  {:>4}  {:>6}  {:<wf$}  {:>7}  {}\n",
            r.name,
            r.dimension,
            r.vertices,
            r.rays,
            r.facets,
            fv(r),
            format!("{}/{}", r.passed(), r.checks.len()),
            if r.ok() { "OK" } else { "FAIL" }
        ));
        for c in r.checks.iter().filter(|c| !c.holds) {
            s.push_str(&format!(
                "    FAIL {}: {}\n",
                c.identity,
                c.detail.as_deref().unwrap_or("")
            ));
        }
    }
    s.push_str(&format!(
        "summary: {} cases, {} checks, {} failed ({} cases failing)\n",
        reports.len(),
        checks,
        failed,
        failed_cases
    ));
    s
}
