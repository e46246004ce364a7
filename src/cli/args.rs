//! The command line: `clap` definitions of every command and flag (DESIGN.md,
//! "Command line"). Parsing only; each command runs in a module of its own.

use clap::{ArgGroup, Parser, Subcommand, ValueEnum};
use polardual::io;
use std::path::PathBuf;

/// Exact generalized barycentric coordinates by the polar dual (Ju–Schaefer–Warren–Desbrun).
#[derive(Debug, Parser)]
#[command(name = "polardual", version, about, propagate_version = true)]
pub(crate) struct Cli {
    #[command(subcommand)]
    pub(crate) command: Command,
    /// Refuse an input FILE of more than N bytes (exit 2), counted as the bytes arrive, so
    /// pipes and devices are bounded too. Point files are streamed and limited per row.
    #[arg(long, global = true, value_name = "N", default_value_t = io::ReadLimits::default().max_file_bytes)]
    pub(crate) max_input_bytes: u64,
    /// Refuse a hull (of FILE, in every command) whose estimated exact work passes N units
    /// of about one 64-bit limb product (exit 2), checked before each step of the double
    /// description; the default is about 10–20 s of work.
    #[arg(long, global = true, value_name = "N", default_value_t = polardual::polytope::DEFAULT_MAX_DD_WORK)]
    pub(crate) max_dd_work: u64,
    /// Refuse a hull that keeps more than N intermediate rays of the double description
    /// (exit 2): about 1 KB each for small coordinates.
    #[arg(long, global = true, value_name = "N", default_value_t = polardual::polytope::Limits::default().max_dd_rays)]
    pub(crate) max_dd_rays: usize,
}

impl Cli {
    /// What clap parses from `hull FILE [--out ine|ext|json]` and nothing else, found
    /// without building clap's parser (start-up of the small hull files, issue 11): one
    /// argument after `hull` that does not start with `-` (the file) and at most one
    /// `--out V` or `--out=V` with `V` one of clap's names of [`HullOut`], in either order.
    /// `None` for anything else (every other command, flag, value or spelling), which
    /// clap then parses. The global flags take their `default_value_t` above.
    pub(crate) fn quick_hull(args: &[std::ffi::OsString]) -> Option<Cli> {
        let args: Vec<&str> = args.iter().map(|a| a.to_str()).collect::<Option<_>>()?;
        let ["hull", rest @ ..] = args.get(1..)? else {
            return None;
        };
        let value = |v: &str| match v {
            "ine" => Some(HullOut::Ine),
            "ext" => Some(HullOut::Ext),
            "json" => Some(HullOut::Json),
            _ => None,
        };
        let (mut file, mut out) = (None, None);
        let mut i = 0;
        while i < rest.len() {
            let a = rest[i];
            let v = if a == "--out" {
                i += 1;
                Some(value(rest.get(i)?)?)
            } else if let Some(v) = a.strip_prefix("--out=") {
                Some(value(v)?)
            } else {
                None
            };
            match v {
                Some(v) if out.is_none() => out = Some(v),
                Some(_) => return None,
                // (clap refuses an empty FILE with its own message)
                None if a.is_empty() || a.starts_with('-') || file.is_some() => return None,
                None => file = Some(PathBuf::from(a)),
            }
            i += 1;
        }
        Some(Cli {
            command: Command::Hull {
                file: file?,
                out,
                algorithm: HullAlgo::Auto,
                max_face_work: polardual::polytope::DEFAULT_MAX_FACE_WORK,
            },
            max_input_bytes: io::ReadLimits::default().max_file_bytes,
            max_dd_work: polardual::polytope::DEFAULT_MAX_DD_WORK,
            max_dd_rays: polardual::polytope::Limits::default().max_dd_rays,
        })
    }
}

/// Output formats of `hull`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub(crate) enum HullOut {
    /// cdd H-representation.
    Ine,
    /// cdd V-representation.
    Ext,
    /// JSON.
    Json,
}

/// The V→H routes of `hull --algorithm`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub(crate) enum HullAlgo {
    /// Chosen by dimension and input (see `polytope::HullAlgorithm::Auto`).
    Auto,
    /// Randomized incremental (beneath–beyond) for bounded input.
    Incremental,
    /// Double description.
    Dd,
}

impl HullAlgo {
    /// The library's choice.
    pub(crate) fn to_lib(self) -> polardual::polytope::HullAlgorithm {
        use polardual::polytope::HullAlgorithm as A;
        match self {
            HullAlgo::Auto => A::Auto,
            HullAlgo::Incremental => A::Incremental,
            HullAlgo::Dd => A::Dd,
        }
    }
}

/// Output formats of `dual`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub(crate) enum DualOut {
    /// cdd V-representation.
    Ext,
    /// JSON.
    Json,
}

// `defer`: a command's flags are built only when that command runs or its help is shown,
// not at every start for all nine (clap's `Command::defer`).
#[derive(Debug, Subcommand)]
#[command(defer = true)]
pub(crate) enum Command {
    /// Check every identity on the built-in corpus (exit 1 if one fails).
    Verify {
        /// Print a JSON report instead of the table.
        #[arg(long)]
        json: bool,
        /// Also write the corpus as files into DIR (inputs, sample points, cones, centred
        /// polytopes) for re-checking the CLI's output with proofs/checker.
        #[arg(long, value_name = "DIR")]
        emit: Option<PathBuf>,
        /// Worker threads (default: one per core); `--threads 1` is the sequential run. The
        /// output is byte-identical for every N.
        #[arg(long, value_name = "N", value_parser = crate::cli::common::parse_threads)]
        threads: Option<usize>,
        /// Only the k-th (1-based) of n equal contiguous slices of the corpus cases (README, "Splitting
        /// a batch"): rows floor((k-1)R/n) to floor(kR/n) - 1 of the R rows.
        #[arg(long, value_name = "k/n", value_parser = crate::cli::common::parse_shard)]
        shard: Option<crate::cli::common::Shard>,
    },
    /// Exact V <-> H conversion of a polyhedron.
    Hull {
        /// Input file: .ext, .ine, .off or .json.
        file: PathBuf,
        /// Output format (default: ine for V input, ext for H input).
        #[arg(long, value_enum)]
        out: Option<HullOut>,
        /// The route from generators to facets (the output is the same for all).
        #[arg(long, value_enum, default_value_t = HullAlgo::Auto)]
        algorithm: HullAlgo,
        /// With `--out json`: refuse (exit 2) a polyhedron whose face lattice, behind the
        /// `f_vector` field, needs more than N units of work (one 64-bit word of an
        /// incidence set touched or stored; the default is about 2 s), checked before the
        /// work. A polytope can have exponentially many faces: the 15-dimensional cut
        /// polytope of K6 (32 vertices, 368 facets) has more than a million. The ine and ext outputs
        /// need no face lattice.
        #[arg(long, value_name = "N", default_value_t = polardual::polytope::DEFAULT_MAX_FACE_WORK)]
        max_face_work: u64,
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
        /// Certified enclosures [lo, hi] (lo <= exact <= hi) of the dual vertices, pyramid
        /// weights, area vectors, coordinates and volume, as text or with --out json
        /// (fields "..._intervals", "max_width"); not with --out ext.
        #[arg(long)]
        interval: bool,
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
        /// Worker threads (default: one per core); `--threads 1` is the sequential run. The
        /// output is byte-identical for every N.
        #[arg(long, value_name = "N", value_parser = crate::cli::common::parse_threads)]
        threads: Option<usize>,
        /// Only the k-th (1-based) of n equal contiguous slices of the points of PTS (README, "Splitting
        /// a batch"): rows floor((k-1)R/n) to floor(kR/n) - 1 of the R rows.
        #[arg(long, value_name = "k/n", value_parser = crate::cli::common::parse_shard)]
        shard: Option<crate::cli::common::Shard>,
        /// Certified enclosures [lo, hi] of every number (lo <= exact <= hi) at about float
        /// speed, JSON "intervals" and "max_width"; `--interval=exact-fallback` evaluates a
        /// point exactly when its enclosure is unbounded or wider than 2^-20 (relative,
        /// above 1), e.g. near a pole of --extend, and flags it "exact".
        #[arg(long, value_name = "MODE", num_args = 0..=1, require_equals = true,
              default_missing_value = "plain", conflicts_with = "float")]
        interval: Option<crate::cli::coords::IntervalMode>,
    },
    /// Write an exact golden file (docs/GOLDEN.md): the polytope, the points and their
    /// exact Wachspress coordinates, for regression tests in any language.
    Golden {
        /// Input file.
        file: PathBuf,
        /// A file of points, one per line (or a JSON array of arrays); `-` is stdin.
        #[arg(long, required = true, value_name = "PTS")]
        points: PathBuf,
        /// The golden file to write (atomically; never one of the inputs).
        #[arg(short = 'o', long = "output", required = true, value_name = "OUT.json")]
        output: PathBuf,
        /// Also the exact gradients (at interior and exterior points).
        #[arg(long)]
        gradient: bool,
        /// Allow points outside P (exterior extension).
        #[arg(long)]
        extend: bool,
        /// A provenance note stored in the file (repeatable).
        #[arg(long = "note", value_name = "TEXT")]
        notes: Vec<String>,
        /// Refuse polytopes whose Wachspress closed form needs more simplices than this
        /// (exit 2), as for `coords`.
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
        /// Certified enclosures [lo, hi] (lo <= exact <= hi) of mu and omega (JSON
        /// "mu_intervals", "omega_interval", "max_width").
        #[arg(long)]
        interval: bool,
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
        /// Refuse polytopes whose cone construction needs more than N simplices in all to
        /// triangulate the polar duals of the cones at non-simple vertices (exit 2),
        /// counted from the face lattice before any exact arithmetic. Default 1 000 000;
        /// in 3D 4 000 000 (a closed form replaces the polar dual there, a vertex with k
        /// edges is charged 3k - 4).
        #[arg(long, value_name = "N")]
        max_simplices: Option<usize>,
        /// Refuse polytopes with a vertex on more than N facets (exit 2).
        #[arg(long, value_name = "N", default_value_t = polardual::cdv::MAX_FACETS_AT_A_VERTEX)]
        max_facets_at_vertex: usize,
        /// Refuse an exact L D Lᵀ inertia needing more than N multiply-adds, counted by a
        /// symbolic elimination before any exact arithmetic (exit 2).
        #[arg(long, value_name = "N", default_value_t = polardual::linalg::inertia::MAX_LDL_OPERATIONS)]
        max_ldl_operations: u64,
        /// Refuse a Schur certificate whose exact elimination of the Schur complement is
        /// estimated above N word operations, before it starts (exit 2).
        #[arg(long, value_name = "N", default_value_t = polardual::linalg::schur::MAX_SCHUR_WORK)]
        max_schur_work: u64,
        /// How `--json` writes M: `dense` (`"matrix"`: n rows of n entries), `sparse`
        /// (`"entries"`: `[i, j, "p/q"]` for every non-zero entry, both (i, j) and (j, i),
        /// rows in order, j ascending), or `auto` (dense up to 1 000 vertices, sparse
        /// above).
        #[arg(long, value_enum, default_value_t = MatrixArg::Auto)]
        matrix: MatrixArg,
    },
    /// An SVG picture: in 2D, P with x, its polar dual d[P - x] and the dual pyramids
    /// shaded by the coordinates (exact values in the legend), or with --field a heat map
    /// of one coordinate; in 3D, orthographic wireframes of P and d[P - x].
    Draw {
        /// Input file (a bounded polygon or 3-polytope).
        file: PathBuf,
        /// The point x (default: the vertex centroid), strictly inside P; with --field it
        /// is only marked and may lie on the boundary.
        #[arg(long, allow_hyphen_values = true, value_name = "X")]
        at: Option<String>,
        /// Draw a heat map of b_i over the polygon, with contour lines every 0.1 (i is a
        /// 0-based vertex index).
        #[arg(long, value_name = "i")]
        field: Option<usize>,
        /// The SVG file to write.
        #[arg(short = 'o', long = "output", value_name = "OUT.svg", required = true)]
        output: PathBuf,
        /// Refuse polytopes with more than N vertices or facets (exit 2).
        #[arg(long, value_name = "N", default_value_t = polardual::draw::MAX_DRAW_VERTICES)]
        max_vertices: usize,
        /// Grid cells along the longer side of P for --field (1 to 1000).
        #[arg(long, value_name = "N", default_value_t = polardual::draw::FIELD_GRID)]
        grid: usize,
    },
    /// Judge another implementation's coordinates against the exact ones (exit 1 if a
    /// point is beyond the tolerance). VALS: one row per point of PTS, in input vertex
    /// order: plain numbers, or the output of `coords` (text or `--json`).
    Check {
        /// Input file (not needed with --golden).
        #[arg(required_unless_present = "golden")]
        file: Option<PathBuf>,
        /// The points, one per line (or a JSON array of arrays); `-` for standard input.
        #[arg(long, value_name = "PTS", required_unless_present = "golden")]
        points: Option<PathBuf>,
        /// The other implementation's values, one row per point of PTS.
        #[arg(long, value_name = "VALS")]
        values: PathBuf,
        /// Tolerance on each coordinate's error (compared exactly); the default 1e-10 passes
        /// honest f64 rounding and fails an error of 1e-9. `certified`: a value passes when
        /// it lies in the interval enclosure of a plain f64 evaluation of the closed form,
        /// widened by --widen (see proofs/interval-inclusion.md).
        #[arg(long, value_name = "T", allow_hyphen_values = true, default_value = "1e-10", value_parser = parse_tol)]
        tol: TolArg,
        /// With --tol certified: the band of a value is its enclosure's midpoint ± K times
        /// its radius (K ≥ 1; default 4, the reason is in the README).
        #[arg(long, value_name = "K")]
        widen: Option<f64>,
        /// Judge the relative error (the absolute error where the exact value is 0).
        #[arg(long)]
        relative: bool,
        /// VALS holds unnormalized weights: normalize them before comparing.
        #[arg(long)]
        weights: bool,
        /// Also judge gradients: one row per point, the gradients of the coordinates
        /// flattened vertex by vertex (or `coords --gradient` output).
        #[arg(long, value_name = "GRADS")]
        gradients: Option<PathBuf>,
        /// Allow points outside P (judged against the exterior extension).
        #[arg(long)]
        extend: bool,
        /// JSON report.
        #[arg(long)]
        json: bool,
        /// Judge against a golden file instead of FILE and PTS.
        #[arg(long, value_name = "G", conflicts_with_all = ["file", "points", "extend", "gradients"])]
        golden: Option<PathBuf>,
        /// Refuse polytopes whose Wachspress closed form needs more simplices than this.
        #[arg(long, value_name = "N", default_value_t = polardual::wachspress::MAX_WACHSPRESS_SIMPLICES)]
        max_simplices: usize,
        /// Worker threads (default: one per core); `--threads 1` is the sequential run. The
        /// output is byte-identical for every N.
        #[arg(long, value_name = "N", value_parser = crate::cli::common::parse_threads)]
        threads: Option<usize>,
        /// Only the k-th (1-based) of n equal contiguous slices of the points of PTS (or of the golden file), with their VALS rows (README, "Splitting
        /// a batch"): rows floor((k-1)R/n) to floor(kR/n) - 1 of the R rows.
        #[arg(long, value_name = "k/n", value_parser = crate::cli::common::parse_shard)]
        shard: Option<crate::cli::common::Shard>,
    },
}

/// `--inertia` of `cdv`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum InertiaArg {
    /// `ldl` up to 64 vertices, `schur` above.
    Auto,
    /// Exact `L D Lᵀ`.
    Ldl,
    /// Schur-complement certificate.
    Schur,
}

/// `--matrix` of `cdv --json`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum MatrixArg {
    /// Dense up to `cli::cdv::DENSE_MATRIX_MAX_VERTICES` vertices, sparse above.
    Auto,
    /// `"matrix"`: all n × n entries.
    Dense,
    /// `"entries"`: the non-zero entries `[i, j, "p/q"]`.
    Sparse,
}

/// `--tol` of `check`: a number, or `certified`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum TolArg {
    /// An absolute (or relative) tolerance.
    Value(f64),
    /// `--tol certified`.
    Certified,
}

/// Parses `--tol T|certified` (a number as `f64` parses it).
fn parse_tol(text: &str) -> Result<TolArg, String> {
    if text == "certified" {
        return Ok(TolArg::Certified);
    }
    text.parse::<f64>()
        .map(TolArg::Value)
        .map_err(|e| e.to_string())
}
