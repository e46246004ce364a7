//! `polardual`: the command-line front end. It only parses, calls the library and prints;
//! no mathematics lives here. See `DESIGN.md` for the stable interface.
//!
//! Exit status: 0 everything held / was computed, 1 an identity or a comparison failed,
//! 2 bad input or usage (one `error:` line on stderr).
#![forbid(unsafe_code)]
#![warn(missing_docs)]

use clap::{ArgGroup, Parser, Subcommand, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use polardual::cdv::{CdvInertia, InertiaMethod};
use polardual::check::{verify_corpus, CaseReport};
use polardual::cone::{Cone, ConeError};
use polardual::io::{self, InputOrder, Kind, Parsed, PointReader, Reported};
use polardual::wachspress::{CoordError, Coordinates, Location, Options};
use polardual::{Polytope, PolytopeError, Rational, Scalar};
use serde_json::Value;
use std::io::{BufRead, BufWriter, IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Exact generalized barycentric coordinates by the polar dual (Ju–Schaefer–Warren–Desbrun).
#[derive(Debug, Parser)]
#[command(name = "polardual", version, about, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Refuse an input FILE of more than N bytes (exit 2), counted as the bytes arrive, so
    /// pipes and devices are bounded too. Point files are streamed and limited per row.
    #[arg(long, global = true, value_name = "N", default_value_t = io::ReadLimits::default().max_file_bytes)]
    max_input_bytes: u64,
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
        /// Also write the corpus as files into DIR (inputs, sample points, cones, centred
        /// polytopes) for re-checking the CLI's output with proofs/checker.
        #[arg(long, value_name = "DIR")]
        emit: Option<PathBuf>,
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
        /// Refuse polytopes whose dual needs more simplices than this to triangulate
        /// (exit 2): about 5 s and 100 MB per 250 000.
        #[arg(long, value_name = "N", default_value_t = polardual::dual::MAX_DUAL_SIMPLICES)]
        max_simplices: usize,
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
        /// Refuse polytopes whose Wachspress closed form needs more simplices than this
        /// (exit 2): about 5 s and 80 MB per 250 000.
        #[arg(long, value_name = "N", default_value_t = polardual::wachspress::MAX_WACHSPRESS_SIMPLICES)]
        max_simplices: usize,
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
        #[arg(long, value_name = "OUT", conflicts_with = "no_inertia")]
        certificate: Option<PathBuf>,
        /// Skip the certified inertia.
        #[arg(long)]
        no_inertia: bool,
        /// How the inertia is certified: `ldl` (exact L D Lᵀ; about 25 s at 1 000
        /// vertices, hours at 10 000), `schur` (kernel, M-matrix block and bounded Schur
        /// complement; seconds at 10 000), or `auto` (`ldl` up to 64 vertices, else
        /// `schur`, falling back to `ldl`). See BENCHMARKS.md.
        #[arg(long, value_enum, default_value_t = InertiaArg::Auto, conflicts_with = "no_inertia")]
        inertia: InertiaArg,
    },
}

/// `--inertia` of `cdv`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum InertiaArg {
    /// `ldl` up to 64 vertices, `schur` above.
    Auto,
    /// Exact `L D Lᵀ`.
    Ldl,
    /// Schur-complement certificate.
    Schur,
}

fn main() -> ExitCode {
    // clap prints help/version with status 0 and usage errors with status 2
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                e.exit()
            }
            // one `error:` line (DESIGN.md), without clap's usage block
            let text = e.to_string();
            let lines: Vec<&str> = text
                .lines()
                .take_while(|l| !l.trim().is_empty() && !l.starts_with("Usage:"))
                .map(str::trim)
                .collect();
            let msg = lines.join(" ");
            eprintln!("error: {}", msg.trim_start_matches("error: "));
            return ExitCode::from(2);
        }
    };
    // A write beyond the file-size limit (`ulimit -f`) must fail with EFBIG and be
    // reported, not kill the process halfway through a file: catch SIGXFSZ.
    let _ = signal_hook::flag::register(
        signal_hook::consts::SIGXFSZ,
        std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false)),
    );
    let _ = READ_LIMITS.set(io::ReadLimits {
        max_file_bytes: cli.max_input_bytes,
        ..io::ReadLimits::default()
    });
    match cli.command {
        Command::Verify { json, emit } => {
            if let Some(dir) = emit {
                if let Err(e) = polardual::check::emit_corpus(&dir) {
                    return usage_error(&e);
                }
            }
            verify(json)
        }
        Command::Hull { file, out } => hull(&file, out),
        Command::Dual {
            file,
            at,
            out,
            max_simplices,
        } => dual(&file, at.as_deref(), out, max_simplices),
        Command::Coords {
            file,
            at,
            points,
            gradient,
            float,
            extend,
            json,
            max_simplices,
        } => coords(&CoordsArgs {
            file,
            at,
            points,
            opts: Options { gradient, extend },
            float,
            json,
            max_simplices,
        }),
        Command::Cone { file, vector, json } => cone(&file, &vector, json),
        Command::Cdv {
            file,
            json,
            certificate,
            no_inertia,
            inertia,
        } => cdv(
            &file,
            json,
            certificate.as_deref(),
            (!no_inertia).then_some(match inertia {
                InertiaArg::Auto => InertiaMethod::Auto,
                InertiaArg::Ldl => InertiaMethod::Ldl,
                InertiaArg::Schur => InertiaMethod::Schur,
            }),
        ),
    }
}

/// The reader limits of FILE (`--max-input-bytes`), set once in `main`.
static READ_LIMITS: std::sync::OnceLock<io::ReadLimits> = std::sync::OnceLock::new();

/// Reads FILE with the limits of the command line; the error is the one `error:` line
/// (with the flag that raises a size limit).
fn read_input(file: &Path) -> Result<Parsed<Rational>, ExitCode> {
    let limits = READ_LIMITS.get_or_init(io::ReadLimits::default);
    io::read_file_with::<Rational>(file, limits).map_err(|e| match e {
        io::IoError::TooLarge { .. } => {
            usage_error(&format!("{e}; raise the limit with --max-input-bytes N"))
        }
        e => usage_error(&e.to_string()),
    })
}

/// Prints one `error:` line and returns status 2.
fn usage_error(msg: &str) -> ExitCode {
    eprintln!("error: {msg}");
    ExitCode::from(2)
}

/// Reads FILE and builds the exact polytope; on failure prints the one `error:` line and
/// returns status 2.
fn load(file: &Path) -> Result<(Parsed<Rational>, Polytope<Rational>), ExitCode> {
    let parsed = read_input(file)?;
    let built = match parsed.kind() {
        Kind::V => Polytope::from_generators(&parsed.clone().into_generators().unwrap_or_default()),
        Kind::H => {
            Polytope::from_inequalities(&parsed.clone().into_inequalities().unwrap_or_default())
        }
    };
    match built {
        Ok(p) => Ok((parsed, p)),
        Err(e) => Err(usage_error(&polytope_error_message(&parsed, &e))),
    }
}

/// `hull FILE [--out ine|ext|json]`: reads the file, computes the exact hull and prints
/// the other representation (or JSON).
fn hull(file: &Path, out: Option<HullOut>) -> ExitCode {
    let (parsed, p) = match load(file) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let out = out.unwrap_or(match parsed.kind() {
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

/// `dual FILE [--at X] [--out ext|json]`: the polar dual of `P − x` (x default 0, which
/// must be interior): its vertices `a_f/ℓ_f(x)` (one per facet of P, in facet order), the
/// pyramid weights and area vectors of the dual facets (one per vertex of P, in vertex
/// order), the ray weights and ray area vectors (one per ray), and the dual volume.
fn dual(file: &Path, at: Option<&str>, out: Option<DualOut>, max_simplices: usize) -> ExitCode {
    let (_, p) = match load(file) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let d = p.dim();
    let x = match at {
        None => vec![Rational::zero(); d],
        Some(text) => match io::parse_row::<Rational>(text) {
            Ok(x) if x.len() == d => x,
            Ok(x) => {
                return usage_error(&format!(
                "--at: the point has {} coordinates, expected {d} (the dimension of the polytope)",
                x.len()
            ))
            }
            Err(e) => return usage_error(&format!("--at: {e}")),
        },
    };
    let pd = match polardual::dual::polar_dual_within(&p, &x, max_simplices) {
        Ok(pd) => pd,
        Err(e) => return usage_error(&format!("{}: {e}", file.display())),
    };
    match out.unwrap_or(DualOut::Ext) {
        DualOut::Ext => {
            // the vertices of the dual polytope itself: one per facet of P, and the origin
            // when P is unbounded
            let rows: Vec<polardual::Generator<Rational>> = pd
                .dual
                .vertices()
                .iter()
                .cloned()
                .map(polardual::Generator::Point)
                .collect();
            emit(&io::write_ext_rows(d, &rows));
        }
        DualOut::Json => {
            let vec = |v: &[Rational]| Value::Array(v.iter().map(Print::json).collect());
            let mat = |m: &[Vec<Rational>]| Value::Array(m.iter().map(|r| vec(r)).collect());
            let json = serde_json::json!({
                "dimension": d,
                "x": vec(&x),
                "vertices": mat(p.vertices()),
                "rays": mat(p.rays()),
                "dual_vertices": mat(&pd.dual_vertices),
                "origin_is_dual_vertex": pd.origin_vertex.is_some(),
                "pyramid_weights": vec(&pd.pyramid_weights),
                "area_vectors": mat(&pd.area_vectors),
                "ray_weights": vec(&pd.ray_weights),
                "ray_area_vectors": mat(&pd.ray_area_vectors),
                "volume": pd.volume.json(),
            });
            emit(&format!("{json:#}\n"));
        }
    }
    ExitCode::SUCCESS
}

/// `cone FILE --vector V [--json]`: vector coordinates `Σ mu_j r_j = omega · v` (eqs. (4)–(6))
/// in the cone given by ray rows (apex 0; the point row 0 is allowed) or by inequalities
/// `a·y ≤ 0`; one `mu` per input ray row (or per extreme ray of an H-representation).
fn cone(file: &Path, vector: &str, json: bool) -> ExitCode {
    let parsed = match read_input(file) {
        Ok(p) => p,
        Err(code) => return code,
    };
    let built = match parsed.kind() {
        Kind::V => Cone::from_generators(&parsed.clone().into_generators().unwrap_or_default()),
        Kind::H => Cone::from_inequalities(&parsed.clone().into_inequalities().unwrap_or_default()),
    };
    let at = |row: usize| match parsed.line_of_row(row) {
        Some(l) => format!("{}:{l}", parsed.file),
        None => parsed.file.clone(),
    };
    let cone = match built {
        Ok(c) => c,
        Err(ConeError::Polytope(e)) => return usage_error(&polytope_error_message(&parsed, &e)),
        Err(e @ (ConeError::PointRow { row } | ConeError::NotThroughOrigin { row, .. })) => {
            return usage_error(&format!("{}: {e}", at(row)))
        }
        Err(e) => return usage_error(&format!("{}: {e}", parsed.file)),
    };
    let d = cone.dim();
    let v = match io::parse_row::<Rational>(vector) {
        Ok(v) if v.len() == d => v,
        Ok(v) => {
            return usage_error(&format!(
                "--vector: the vector has {} coordinates, expected {d} (the dimension of the cone)",
                v.len()
            ))
        }
        Err(e) => return usage_error(&format!("--vector: {e}")),
    };
    let vc = match cone.vector_coordinates(&v) {
        Ok(vc) => vc,
        Err(e) => return usage_error(&format!("{}: --vector: {e}", parsed.file)),
    };
    if json {
        let vec = |v: &[Rational]| Value::Array(v.iter().map(Print::json).collect());
        let rays: Vec<Value> = cone.rays().iter().map(|r| vec(r)).collect();
        let out = serde_json::json!({
            "dimension": d,
            "rays": rays,
            "vector": vec(&v),
            "location": vc.location.name(),
            "mu": vec(&vc.mu),
            "omega": vc.omega.json(),
            "redundant": cone.redundant(),
        });
        emit(&format!("{out:#}\n"));
    } else {
        let mut s = format!(
            "# polardual cone: dimension {d}; sum of mu_j r_j = omega v, one mu per {}\n",
            match parsed.kind() {
                Kind::V => "input ray row",
                Kind::H => "extreme ray (hull order)",
            }
        );
        if !cone.redundant().is_empty() {
            s.push_str(&format!(
                "# rays that are not extreme (mu 0): {}\n",
                cone.redundant()
                    .iter()
                    .map(usize::to_string)
                    .collect::<Vec<_>>()
                    .join(" ")
            ));
        }
        for (j, r) in cone.rays().iter().enumerate() {
            s.push_str(&format!("ray {j} {}\n", text_vec(r, " ")));
        }
        s.push_str(&format!(
            "location {}\nomega {}\nmu {}\n",
            vc.location.name(),
            vc.omega.text(),
            text_vec(&vc.mu, " ")
        ));
        emit(&s);
    }
    ExitCode::SUCCESS
}

/// `cdv FILE [--json] [--certificate OUT]`: the Colin de Verdière matrix by the cone
/// construction (eqs. (7), (8)), its exact checks and its certified inertia. Indices are
/// vertex indices (vertices in the order of their input rows; for an H-representation,
/// hull order). Exit 1 if a check fails or the inertia is not `(1, d, n − d − 1)`.
fn cdv(
    file: &Path,
    json: bool,
    certificate: Option<&Path>,
    method: Option<InertiaMethod>,
) -> ExitCode {
    let with_inertia = method.is_some();
    // refuse a bad --certificate path before minutes of work
    if let Some(out) = certificate {
        if let Err(e) = io::check_output(out, &[file], true) {
            return usage_error(&e.to_string());
        }
    }
    let (parsed, p) = match load(file) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let m = match p.cdv_matrix() {
        Ok(m) => m,
        Err(e) => return usage_error(&format!("{}: {e}", parsed.file)),
    };
    let (n, d) = (m.n(), p.dim());
    let checks = m.checks();
    let sym = m.symmetric_matrix().ok();
    let cert = match (&sym, method) {
        (Some(s), Some(method)) => match m.certified_inertia(method) {
            Ok(c) => Some((s, c)),
            Err(e) => {
                return usage_error(&format!(
                    "{}: {e} (--inertia ldl always applies)",
                    parsed.file
                ))
            }
        },
        _ => None,
    };
    let verified = cert.as_ref().map(|(s, c)| c.verify(s, p.vertices()));
    let inertia = cert.as_ref().map(|(_, c)| c.inertia());
    let theorem = inertia.is_some_and(|i| (i.positive, i.zero, i.negative) == (1, d, n - d - 1))
        && matches!(verified, Some(Ok(())));
    let all_ok = checks.all_hold() && (theorem || !with_inertia);
    if let Some(out) = certificate {
        match &cert {
            Some((s, c)) => {
                let text = match c {
                    CdvInertia::Ldl(c) => io::write_cdv_certificate(p.vertices(), s, c),
                    CdvInertia::Schur(c) => io::write_cdv_schur_certificate(p.vertices(), s, c),
                };
                if let Err(e) =
                    io::write_atomic(out, &[file], true, |w| w.write_all(text.as_bytes()))
                {
                    return usage_error(&e.to_string());
                }
            }
            None => {
                eprintln!(
                    "error: {}: M is not symmetric, so no inertia certificate was written",
                    parsed.file
                );
                return ExitCode::from(1);
            }
        }
    }
    let vertex_rows: Option<Vec<usize>> = match parsed.kind() {
        Kind::V => {
            let mut rows = vec![0; n];
            for (r, role) in p.input_roles().iter().enumerate() {
                if let polardual::polytope::RowRole::Vertex(i) = role {
                    rows[*i] = r;
                }
            }
            Some(rows)
        }
        Kind::H => None,
    };
    let check_list = [
        ("symmetric", checks.symmetric.is_ok()),
        ("edge_pattern", checks.edge_pattern.is_ok()),
        ("mv_zero", checks.mv_zero.is_ok()),
        ("row_sums", checks.row_sums.is_ok()),
        ("total", checks.total.is_ok()),
    ];
    let theorem_value = with_inertia.then_some(theorem);
    if json {
        let vec = |v: &[Rational]| Value::Array(v.iter().map(Print::json).collect());
        let mut checks_obj = serde_json::Map::new();
        for (k, v) in check_list {
            checks_obj.insert(k.to_string(), Value::Bool(v));
        }
        checks_obj.insert("cdv_theorem".to_string(), serde_json::json!(theorem_value));
        let out = serde_json::json!({
            "dimension": d,
            "vertices": p.vertices().iter().map(|v| vec(v)).collect::<Vec<_>>(),
            "vertex_rows": vertex_rows,
            "redundant": p.redundant_rows(),
            "edges": m.edges.iter().map(|&(i, j)| [i, j]).collect::<Vec<_>>(),
            "omega": vec(&m.omega),
            "inertia": inertia.map(|i| serde_json::json!({
                "positive": i.positive, "zero": i.zero, "negative": i.negative
            })),
            "inertia_method": cert.as_ref().map(|(_, c)| c.method()),
            "checks": Value::Object(checks_obj),
        });
        // the dense matrix is written row by row from the sparse rows (n² strings would
        // not fit a JSON tree in memory for large n)
        let rest = out.to_string();
        emit("{\"matrix\":[");
        for (i, row) in m.rows().iter().enumerate() {
            let mut line = String::with_capacity(4 * n + 2);
            line.push_str(if i == 0 { "[" } else { ",[" });
            let mut next = row.iter().peekable();
            for j in 0..n {
                if j > 0 {
                    line.push(',');
                }
                match next.peek() {
                    Some((c, x)) if *c == j => {
                        line.push_str(&x.json().to_string());
                        next.next();
                    }
                    _ => line.push_str("\"0\""),
                }
            }
            line.push(']');
            emit(&line);
        }
        emit(&format!("],{}\n", &rest[1..]));
    } else {
        let mut s = format!(
            "# polardual cdv: dimension {d}, {n} vertices ({}), {} edges; entries `M i j value` for j >= i, zeros omitted\n",
            match &vertex_rows {
                Some(r) => format!(
                    "input point rows {}",
                    r.iter().map(usize::to_string).collect::<Vec<_>>().join(" ")
                ),
                None => "in hull order".to_string(),
            },
            m.edges.len()
        );
        for (i, row) in m.rows().iter().enumerate() {
            for (j, x) in row.iter().filter(|(j, _)| *j >= i) {
                s.push_str(&format!("M {i} {j} {}\n", x.text()));
            }
        }
        match inertia {
            Some(i) => s.push_str(&format!(
                "inertia positive {} zero {} negative {} (certified by {})\n",
                i.positive,
                i.zero,
                i.negative,
                cert.as_ref().map_or("", |(_, c)| c.method())
            )),
            None if !with_inertia => s.push_str("inertia not computed (--no-inertia)\n"),
            None => s.push_str("inertia not computed (M is not symmetric)\n"),
        }
        s.push_str("checks");
        for (k, v) in check_list {
            s.push_str(&format!(" {k} {v}"));
        }
        if let Some(t) = theorem_value {
            s.push_str(&format!(" cdv_theorem {t}"));
        }
        s.push('\n');
        emit(&s);
    }
    if all_ok {
        ExitCode::SUCCESS
    } else {
        for (k, r) in [
            ("symmetric", &checks.symmetric),
            ("edge_pattern", &checks.edge_pattern),
            ("mv_zero", &checks.mv_zero),
            ("row_sums", &checks.row_sums),
            ("total", &checks.total),
        ] {
            if let Err(e) = r {
                eprintln!("{k} failed: {e}");
            }
        }
        if let Some(Err(e)) = &verified {
            eprintln!("the inertia certificate does not verify: {e}");
        }
        ExitCode::from(1)
    }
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
/// Writes to stdout, treating a closed pipe as success; any other write error (a full
/// disk, say) is reported with status 2, so that a truncated output is never taken for a
/// complete one.
fn emit(text: &str) {
    let mut out = std::io::stdout().lock();
    let r = out.write_all(text.as_bytes()).and_then(|()| out.flush());
    if let Err(e) = r {
        if e.kind() != std::io::ErrorKind::BrokenPipe {
            eprintln!("error: cannot write to standard output: {e}");
            std::process::exit(2);
        }
    }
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

/// The arguments of `coords`.
struct CoordsArgs {
    file: PathBuf,
    at: Option<String>,
    points: Option<PathBuf>,
    opts: Options,
    float: bool,
    json: bool,
    max_simplices: usize,
}

/// How a number is printed: exact values as `"p/q"` strings, `f64` as JSON numbers.
trait Print: Scalar {
    /// The JSON value.
    fn json(&self) -> Value;
    /// The text form.
    fn text(&self) -> String;
    /// An exact input value (a vertex, the point x) in this representation.
    fn of(q: &Rational) -> Self;
}

impl Print for Rational {
    fn json(&self) -> Value {
        Value::String(self.to_exact_string())
    }
    fn text(&self) -> String {
        self.to_exact_string()
    }
    fn of(q: &Rational) -> Self {
        q.clone()
    }
}

impl Print for f64 {
    fn json(&self) -> Value {
        serde_json::Number::from_f64(*self).map_or(Value::Null, Value::Number)
    }
    fn text(&self) -> String {
        format!("{self}")
    }
    fn of(q: &Rational) -> Self {
        q.to_f64()
    }
}

fn json_vec<T: Print>(v: &[T]) -> Value {
    Value::Array(v.iter().map(Print::json).collect())
}

fn json_exact_vec<T: Print>(v: &[Rational]) -> Value {
    Value::Array(v.iter().map(|q| T::of(q).json()).collect())
}

fn text_vec<T: Print>(v: &[T], sep: &str) -> String {
    v.iter().map(Print::text).collect::<Vec<_>>().join(sep)
}

/// Where a point came from, for error messages: `--at` or `PTS:LINE`.
fn point_origin(pts: Option<(&str, usize)>) -> String {
    match pts {
        Some((file, line)) => format!("{file}:{line}"),
        None => "--at".to_string(),
    }
}

/// The `error:` text of a coordinate error at a point; for an H-representation the violated
/// facet is also named by its line in FILE.
fn coord_error_message(
    origin: &str,
    e: &CoordError,
    order: &InputOrder<Rational>,
    parsed: &Parsed<Rational>,
) -> String {
    let facet = match *e {
        CoordError::Outside { facet, .. } | CoordError::OnFacetHyperplane { facet, .. } => {
            Some(facet)
        }
        _ => None,
    };
    let hint = facet
        .and_then(|k| Some((k, parsed.line_of_row(order.facet_row(k)?)?)))
        .map_or_else(String::new, |(k, l)| {
            format!(" [facet {k} is the inequality on {}:{l}]", parsed.file)
        });
    format!("{origin}: {e}{hint}")
}

/// The buffered standard output of `coords`, remembering the first write error.
struct Sink {
    out: BufWriter<std::io::StdoutLock<'static>>,
    error: Option<std::io::Error>,
}

impl Sink {
    fn new() -> Self {
        Sink {
            out: BufWriter::with_capacity(1 << 16, std::io::stdout().lock()),
            error: None,
        }
    }
    fn put(&mut self, s: &str) -> bool {
        if self.error.is_none() {
            if let Err(e) = self.out.write_all(s.as_bytes()) {
                self.error = Some(e);
            }
        }
        self.error.is_none()
    }
    /// Flushes; the exit status for the output (a closed pipe counts as success).
    fn finish(mut self, status: ExitCode) -> ExitCode {
        if self.error.is_none() {
            if let Err(e) = self.out.flush() {
                self.error = Some(e);
            }
        }
        match self.error {
            None => status,
            Some(e) if e.kind() == std::io::ErrorKind::BrokenPipe => status,
            Some(e) => usage_error(&format!("cannot write to standard output: {e}")),
        }
    }
}

/// The header of the output: JSON up to `"points": [`, or `#` comment lines for text.
fn coords_header<T: Print>(a: &CoordsArgs, d: usize, order: &InputOrder<Rational>) -> String {
    if a.json {
        let vertices: Vec<Value> = order
            .vertices()
            .iter()
            .map(|v| json_exact_vec::<T>(v))
            .collect();
        let mut s = format!(
            "{{\n  \"dimension\": {d},\n  \"vertices\": {},\n",
            Value::Array(vertices)
        );
        if !order.rays().is_empty() {
            let rays: Vec<Value> = order
                .rays()
                .iter()
                .map(|v| json_exact_vec::<T>(v))
                .collect();
            s.push_str(&format!("  \"rays\": {},\n", Value::Array(rays)));
        }
        s.push_str(&format!(
            "  \"redundant\": {},\n  \"points\": [",
            serde_json::json!(order.redundant())
        ));
        s
    } else {
        let who = match order.vertex_rows() {
            Some(rows) => format!(
                "input point rows {}",
                rows.iter()
                    .map(usize::to_string)
                    .collect::<Vec<_>>()
                    .join(" ")
            ),
            None => format!("the {} vertices in hull order", order.vertices().len()),
        };
        let mut s = format!(
            "# polardual coords: dimension {d}; per point: location, then one coordinate for each of {who}"
        );
        if !order.rays().is_empty() {
            s.push_str(", then `rays` and one weight per input ray row");
        }
        if a.opts.gradient {
            s.push_str(", then `gradients` and one comma-separated gradient per coordinate");
        }
        s.push('\n');
        if !order.redundant().is_empty() {
            s.push_str(&format!(
                "# redundant input rows (coordinate 0): {}\n",
                order
                    .redundant()
                    .iter()
                    .map(usize::to_string)
                    .collect::<Vec<_>>()
                    .join(" ")
            ));
        }
        s
    }
}

/// One point of the output: a JSON object (without separator) or a text line.
fn coords_entry<T: Print>(
    a: &CoordsArgs,
    x: &[Rational],
    location: Location,
    r: &Reported<T>,
    with_rays: bool,
) -> String {
    if a.json {
        let mut s = format!(
            "{{\"x\": {}, \"location\": \"{}\", \"weights\": {}, \"coordinates\": {}",
            json_exact_vec::<T>(x),
            location.name(),
            json_vec(&r.weights),
            json_vec(&r.coordinates)
        );
        if with_rays {
            s.push_str(&format!(", \"ray_weights\": {}", json_vec(&r.ray_weights)));
        }
        if a.opts.gradient {
            let g = match &r.gradients {
                Some(g) => Value::Array(g.iter().map(|v| json_vec(v)).collect()),
                None => Value::Null,
            };
            s.push_str(&format!(", \"gradients\": {g}"));
        }
        s.push('}');
        s
    } else {
        let mut s = format!("{} {}", location.name(), text_vec(&r.coordinates, " "));
        if with_rays {
            s.push_str(&format!(" rays {}", text_vec(&r.ray_weights, " ")));
        }
        if a.opts.gradient {
            match &r.gradients {
                Some(g) => {
                    let gs: Vec<String> = g.iter().map(|v| text_vec(v, ",")).collect();
                    s.push_str(&format!(" gradients {}", gs.join(" ")));
                }
                None => s.push_str(" gradients none"),
            }
        }
        s.push('\n');
        s
    }
}

/// `coords FILE (--at X | --points PTS) [--gradient] [--f64] [--extend] [--json]`.
fn coords(a: &CoordsArgs) -> ExitCode {
    let (parsed, p) = match load(&a.file) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let order = InputOrder::new(&p, &parsed.rows);
    let eval = match p.try_wachspress(a.max_simplices) {
        Ok(e) => e,
        Err(e) => return usage_error(&format!("{}: {e}", parsed.file)),
    };
    if a.float {
        coords_run::<f64>(a, &parsed, &order, &|x| eval.coordinates_f64(x, &a.opts))
    } else {
        coords_run::<Rational>(a, &parsed, &order, &|x| eval.coordinates(x, &a.opts))
    }
}

/// The points of `coords`, one at a time (streamed for `--points`).
#[allow(clippy::type_complexity)]
fn coords_run<T: Print>(
    a: &CoordsArgs,
    parsed: &Parsed<Rational>,
    order: &InputOrder<Rational>,
    evaluate: &dyn Fn(&[Rational]) -> Result<Coordinates<T>, CoordError>,
) -> ExitCode {
    let d = parsed.dim;
    let with_rays = !order.rays().is_empty();
    // Input errors found before any output are reported without printing anything.
    let single = match &a.at {
        Some(text) => match io::parse_row::<Rational>(text) {
            Ok(x) if x.len() == d => Some(x),
            Ok(x) => {
                return usage_error(&format!(
                "--at: the point has {} coordinates, expected {d} (the dimension of the polytope)",
                x.len()
            ))
            }
            Err(e) => return usage_error(&format!("--at: {e}")),
        },
        None => None,
    };
    let mut sink = Sink::new();
    let header = coords_header::<T>(a, d, order);
    let mut first = true;
    // Prints one evaluated point; `false` once output fails (e.g. a closed pipe).
    let mut print = |sink: &mut Sink, x: &[Rational], c: &Coordinates<T>| {
        let r = order.report(c);
        let body = coords_entry(a, x, c.location, &r, with_rays);
        let sep = match (a.json, first) {
            (true, true) => "\n    ",
            (true, false) => ",\n    ",
            (false, _) => "",
        };
        first = false;
        sink.put(sep) && sink.put(&body)
    };
    let footer = if a.json { "\n  ]\n}\n" } else { "" };
    if let Some(x) = single {
        let c = match evaluate(&x) {
            Ok(c) => c,
            Err(e) => return usage_error(&coord_error_message("--at", &e, order, parsed)),
        };
        sink.put(&header);
        print(&mut sink, &x, &c);
        sink.put(footer);
        return sink.finish(ExitCode::SUCCESS);
    }
    let Some(pts) = &a.points else {
        return usage_error("coords needs --at X or --points PTS");
    };
    let (name, src): (String, Box<dyn BufRead>) = if pts.as_os_str() == "-" {
        (
            "<stdin>".to_string(),
            Box::new(std::io::BufReader::new(std::io::stdin().lock())),
        )
    } else {
        match std::fs::File::open(pts) {
            Ok(f) => (
                pts.display().to_string(),
                Box::new(std::io::BufReader::with_capacity(1 << 16, f)),
            ),
            Err(e) => return usage_error(&format!("{}: cannot read: {e}", pts.display())),
        }
    };
    let bar = progress_bar(pts);
    let mut reader = PointReader::<_, Rational>::new(&name, src, Some(d));
    let mut started = false;
    let mut n: u64 = 0;
    while let Some(item) = reader.next() {
        let pt = match item {
            Ok(pt) => pt,
            Err(e) => {
                bar.finish_and_clear();
                let msg = e.to_string();
                if started {
                    sink.put(&incomplete_marker(a.json, n, e.line, &msg));
                }
                return sink.finish(usage_error(&msg));
            }
        };
        let c = match evaluate(&pt.coords) {
            Ok(c) => c,
            Err(e) => {
                bar.finish_and_clear();
                let origin = point_origin(Some((&name, pt.line)));
                let msg = coord_error_message(&origin, &e, order, parsed);
                if started {
                    sink.put(&incomplete_marker(a.json, n, Some(pt.line), &msg));
                }
                return sink.finish(usage_error(&msg));
            }
        };
        if !started {
            started = true;
            sink.put(&header);
        }
        if !print(&mut sink, &pt.coords, &c) {
            break;
        }
        n += 1;
        if n.is_multiple_of(512) {
            bar.set_position(reader.bytes_read());
            bar.set_message(format!("{n} points"));
        }
    }
    bar.finish_and_clear();
    sink.put(footer);
    sink.finish(ExitCode::SUCCESS)
}

/// The end of a `coords --points` output cut short by a bad point after `n` good ones:
/// text gets a last `# incomplete:` line; JSON closes the `points` array and adds an
/// `"incomplete"` object (`points_written`, `line` of PTS, `error`), so the document
/// stays valid JSON and says that it is not complete. The exit status stays 2.
fn incomplete_marker(json: bool, n: u64, line: Option<usize>, msg: &str) -> String {
    if json {
        let obj = serde_json::json!({ "points_written": n, "line": line, "error": msg });
        format!("\n  ],\n  \"incomplete\": {obj}\n}}\n")
    } else {
        let at = line.map_or_else(String::new, |l| format!(" at line {l} of the points"));
        format!("# incomplete: output stopped{at} ({n} points written above): {msg}\n")
    }
}

/// A progress bar over the bytes of PTS on a terminal; hidden otherwise.
fn progress_bar(pts: &Path) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let len = std::fs::metadata(pts)
        .ok()
        .filter(|m| m.is_file())
        .map(|m| m.len());
    let bar = match len {
        Some(len) => ProgressBar::new(len),
        None => ProgressBar::no_length(),
    };
    if let Ok(style) =
        ProgressStyle::with_template("{msg} [{wide_bar}] {bytes}/{total_bytes} eta {eta}")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}
