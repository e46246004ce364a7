//! What every command shares: reading FILE with the command line's limits, the one
//! `error:` line, writing to standard output, and a progress bar on a terminal.

use polardual::io::{self, InputOrder, Kind, Parsed};
use polardual::wachspress::Wachspress;
use polardual::{Polytope, PolytopeError, Rational};
use std::io::{BufRead, Write};
use std::path::Path;
use std::process::ExitCode;

/// The limits of the command line that every command shares.
#[derive(Debug, Default)]
pub(crate) struct Limits {
    /// Reading FILE (`--max-input-bytes`).
    pub(crate) read: io::ReadLimits,
    /// Building its hull (`--max-dd-work`, `--max-dd-rays`).
    pub(crate) hull: polardual::polytope::Limits,
}

/// The shared limits, set once in `main`.
pub(crate) static LIMITS: std::sync::OnceLock<Limits> = std::sync::OnceLock::new();

/// Reads FILE with the limits of the command line; the error is the one `error:` line
/// (with the flag that raises a size limit).
pub(crate) fn read_input(file: &Path) -> Result<Parsed<Rational>, ExitCode> {
    let limits = &LIMITS.get_or_init(Limits::default).read;
    io::read_file_with::<Rational>(file, limits).map_err(|e| match e {
        io::IoError::TooLarge { .. } => {
            usage_error(&format!("{e}; raise the limit with --max-input-bytes N"))
        }
        e => usage_error(&e.to_string()),
    })
}

/// Parses the point of a flag (`--at`, `--vector`) and checks its length: `d` entries,
/// the dimension of `of` ("polytope" or "cone"); otherwise the one `error:` line.
pub(crate) fn parse_point(
    flag: &str,
    what: &str,
    text: &str,
    d: usize,
    of: &str,
) -> Result<Vec<Rational>, ExitCode> {
    match io::parse_row::<Rational>(text) {
        Ok(x) if x.len() == d => Ok(x),
        Ok(x) => Err(usage_error(&format!(
            "{flag}: the {what} has {} coordinates, expected {d} (the dimension of the {of})",
            x.len()
        ))),
        Err(e) => Err(usage_error(&format!("{flag}: {e}"))),
    }
}

/// Prints one `error:` line and returns status 2.
pub(crate) fn usage_error(msg: &str) -> ExitCode {
    eprintln!("error: {msg}");
    ExitCode::from(2)
}

/// Opens a file for streaming (`-` is standard input): the name used in messages and a
/// buffered reader; a file that does not open is the one `error:` line and status 2.
pub(crate) fn open_stream(path: &Path) -> Result<(String, Box<dyn BufRead>), ExitCode> {
    if path.as_os_str() == "-" {
        return Ok((
            "<stdin>".to_string(),
            Box::new(std::io::BufReader::new(std::io::stdin().lock())),
        ));
    }
    match std::fs::File::open(path) {
        Ok(f) => Ok((
            path.display().to_string(),
            Box::new(std::io::BufReader::with_capacity(1 << 16, f)),
        )),
        Err(e) => Err(usage_error(&format!(
            "{}: cannot read: {e}",
            path.display()
        ))),
    }
}

/// FILE read and built, with its input order and its exact Wachspress evaluator
/// ([`load_wachspress`]).
pub(crate) struct Loaded {
    /// What the reader returned.
    pub parsed: Parsed<Rational>,
    /// The exact polytope.
    pub p: Polytope<Rational>,
    /// The input order of its vertex and ray rows.
    pub order: InputOrder<Rational>,
    /// The evaluator.
    pub eval: Wachspress<Rational>,
}

/// [`load`], then the input order and the evaluator with at most `max_simplices`
/// simplices; on failure prints the one `error:` line (naming FILE) and returns status 2.
pub(crate) fn load_wachspress(file: &Path, max_simplices: usize) -> Result<Loaded, ExitCode> {
    let (parsed, p) = load(file)?;
    let order = InputOrder::new(&p, &parsed.rows);
    let eval = match p.try_wachspress(max_simplices) {
        Ok(e) => e,
        Err(e) => return Err(usage_error(&format!("{}: {e}", parsed.file))),
    };
    Ok(Loaded {
        parsed,
        p,
        order,
        eval,
    })
}

/// Reads FILE and builds the exact polytope; on failure prints the one `error:` line and
/// returns status 2.
pub(crate) fn load(file: &Path) -> Result<(Parsed<Rational>, Polytope<Rational>), ExitCode> {
    let parsed = read_input(file)?;
    let limits = &LIMITS.get_or_init(Limits::default).hull;
    let built = with_progress(|progress| match parsed.kind() {
        Kind::V => Polytope::from_generators_with(
            &parsed.clone().into_generators().unwrap_or_default(),
            limits,
            progress,
        ),
        Kind::H => Polytope::from_inequalities_with(
            &parsed.clone().into_inequalities().unwrap_or_default(),
            limits,
            progress,
        ),
    });
    match built {
        Ok(p) => Ok((parsed, p)),
        Err(e) => Err(usage_error(&polytope_error_message(&parsed, &e))),
    }
}

/// One line `FILE:LINE: problem` for a polytope-level error, the 0-based row index mapped
/// to its source line.
pub(crate) fn polytope_error_message(parsed: &Parsed<Rational>, e: &PolytopeError) -> String {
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
        PolytopeError::BudgetExceeded { .. } => {
            format!("{file}: {e}; raise the limit with --max-dd-work N")
        }
        PolytopeError::LimitExceeded { what, .. } if what.contains("rays") => {
            format!("{file}: {e}; raise the limit with --max-dd-rays N")
        }
        _ => format!("{file}: {e}"),
    }
}

/// Writes to stdout, treating a closed pipe as success; any other write error (a full
/// disk, say) is reported with status 2, so that a truncated output is never taken for a
/// complete one.
pub(crate) fn emit(text: &str) {
    let mut out = std::io::stdout().lock();
    let r = out.write_all(text.as_bytes()).and_then(|()| out.flush());
    if let Err(e) = r {
        if e.kind() != std::io::ErrorKind::BrokenPipe {
            eprintln!("error: cannot write to standard output: {e}");
            std::process::exit(2);
        }
    }
}

/// The number printing of the writers, for the commands that still format their own
/// output (`cdv`).
pub(crate) use polardual::io::print::Print;

/// Runs `f` with a [`Progress`](polardual::progress::Progress) that drives a progress bar
/// on a terminal (standard error), and reports nowhere otherwise.
pub(crate) fn with_progress<R>(f: impl FnOnce(&polardual::progress::Progress) -> R) -> R {
    use indicatif::{ProgressBar, ProgressStyle};
    use polardual::progress::Progress;
    use std::io::IsTerminal;
    if !std::io::stderr().is_terminal() {
        return f(&Progress::none());
    }
    let bar = ProgressBar::new(0);
    if let Ok(style) = ProgressStyle::with_template("{msg} [{wide_bar}] {pos}/{len} {elapsed}") {
        bar.set_style(style.progress_chars("=> "));
    }
    let stage = std::sync::Mutex::new(String::new());
    let hook = |name: &str, done: u64, total: u64| {
        if let Ok(mut s) = stage.lock() {
            if *s != name {
                name.clone_into(&mut s);
                bar.set_message(name.to_string());
            }
        }
        if total > 0 {
            bar.set_length(total);
        }
        bar.set_position(done);
    };
    let r = f(&Progress::new(&hook));
    bar.finish_and_clear();
    r
}
