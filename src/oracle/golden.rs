//! Exact golden files: a self-describing, versioned JSON record of a polytope, a list of
//! points and the exact Wachspress coordinates at each (optionally gradients), for pinning
//! regression tests in any language. The format is specified in `docs/GOLDEN.md`; this
//! module holds its writer ([`write_golden`], or streamed: [`write_head`], [`write_point`],
//! [`write_tail`]), a validating reader ([`parse_golden`], [`read_golden_file`]) and the
//! construction from a polytope ([`golden_polytope`], [`golden_point`]).
//!
//! The reader is strict: it uses its own small JSON parser, which remembers the line of
//! every value and refuses duplicate keys, and then checks the document against the format
//! (unknown or missing fields, types, lengths, canonical `"p/q"` numbers) and a set of
//! cheap exact integrity checks (partition of unity, linear precision, weights
//! proportional to coordinates, signs and location against the facets, `δ_ij` at
//! vertices, gradients summing to 0). Every error names the line and the JSON path of the
//! offending value. It never panics, on any input ([`fuzz_roundtrip`]).
//!
//! ```
//! use polardual::oracle::golden::{golden_point, golden_polytope, parse_golden, write_golden, Golden, GoldenOptions, Provenance};
//! use polardual::io::{read_str, InputOrder};
//! use polardual::{Polytope, Rational, Scalar};
//! let parsed = read_str::<Rational>("tri.ext", "V-representation\nbegin\n3 3 integer\n1 0 0\n1 1 0\n1 0 1\nend\n", None).unwrap();
//! let p = Polytope::from_generators(&parsed.clone().into_generators().unwrap()).unwrap();
//! let order = InputOrder::new(&p, &parsed.rows);
//! let eval = p.wachspress();
//! let x = vec![Rational::from_ratio(1, 4), Rational::from_ratio(1, 2)];
//! let opts = GoldenOptions::default();
//! let g = Golden {
//!     polardual: env!("CARGO_PKG_VERSION").to_string(),
//!     provenance: Provenance::default(),
//!     polytope: golden_polytope(&p, &order, &parsed.rows),
//!     options: opts,
//!     points: vec![golden_point(&eval, &order, &x, &opts).unwrap()],
//! };
//! // barycentric coordinates of (1/4, 1/2): 1 - 1/4 - 1/2, 1/4, 1/2
//! let b = &g.points[0].coordinates;
//! assert_eq!(b, &vec![Rational::from_ratio(1, 4), Rational::from_ratio(1, 4), Rational::from_ratio(1, 2)]);
//! assert_eq!(parse_golden(&write_golden(&g)).unwrap(), g);
//! ```

use crate::io::{
    exact_string, output::read_path_bounded, parse_number_with, InputOrder, NumberLimits,
    ReadError, Rows,
};
use crate::polytope::{Generator, Inequality, Polytope};
use crate::scalar::{ExactInt, ExactScalar, Int, Rational, Scalar};
use crate::wachspress::{self, CoordError, Location, Wachspress};
use std::cmp::Ordering;
use std::io::Write;
use std::path::Path;

/// The value of the `"format"` field.
pub const FORMAT: &str = "polardual-golden";

/// The value of the `"version"` field written (and the only one read) by this module.
pub const VERSION: u64 = 1;

/// The largest nesting depth of JSON arrays and objects the reader accepts (a golden file
/// nests at most 5 deep).
pub const MAX_DEPTH: usize = 16;

/// The largest number of JSON values (numbers, strings, arrays, objects, …) in a golden
/// file the reader accepts. The reader holds the document as a tree of about 60 bytes per
/// value plus the text of the numbers, so this caps its memory near 400 MB whatever the
/// file size limit. A golden of 10 000 points on a 24-cell has about 1.2 million values.
pub const MAX_JSON_VALUES: usize = 5_000_000;

/// The largest number of digits in each of `p` and `q` of one number the reader accepts
/// (the text is at most about twice as long). Exact coordinates of real goldens have at
/// most a few thousand digits; the cap keeps each rational operation of the checks short.
pub const MAX_NUMBER_DIGITS: usize = 100_000;

/// The default budget of the reader's integrity checks, in multiply-adds of rationals,
/// estimated from the counts in the file before any check runs: for the facet check,
/// facets times vertex and ray rows times `d + 1`; per point, facets times `d + 1` (the
/// slacks), four times rows times `d` (linear precision, the vertex lookup, gradients) and
/// four times rows (sums, weights). About 20 s at the default; a valid golden of 10 000
/// points on the 24-cell needs about 6·10⁶.
pub const MAX_CHECK_WORK: u64 = 200_000_000;

/// A golden file: everything in it, in order (see `docs/GOLDEN.md`).
#[derive(Clone, Debug, PartialEq)]
pub struct Golden {
    /// The version of polardual that wrote the file (`"polardual"`).
    pub polardual: String,
    /// Where the input came from and notes (`"provenance"`).
    pub provenance: Provenance,
    /// The polytope (`"polytope"`).
    pub polytope: GoldenPolytope,
    /// What was computed (`"options"`).
    pub options: GoldenOptions,
    /// The points with their exact coordinates (`"points"`), in the order of the point file.
    pub points: Vec<GoldenPoint>,
}

/// The `"provenance"` object: free text that says where the numbers come from.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Provenance {
    /// The polytope file as given to `polardual golden` (`"input"`).
    pub input: String,
    /// The point file as given (`"points"`).
    pub points: String,
    /// Notes: where the input comes from, which values were derived independently
    /// (`"notes"`, one string each).
    pub notes: Vec<String>,
}

/// The `"polytope"` object.
#[derive(Clone, Debug, PartialEq)]
pub struct GoldenPolytope {
    /// The dimension `d ≥ 1`.
    pub dimension: usize,
    /// The reported vertices: the point rows of a V-representation in input order
    /// (including rows that are not vertices), else the polytope's vertices in its order.
    pub vertices: Vec<Vec<Rational>>,
    /// The reported rays: the ray rows of a V-representation in input order, else the
    /// polytope's extreme rays (primitive integer directions).
    pub rays: Vec<Vec<Rational>>,
    /// Indices into `vertices` of the rows that are not vertices of P (coordinate 0).
    pub redundant_vertices: Vec<usize>,
    /// Indices into `rays` of the rows that are not extreme rays of P (coefficient 0).
    pub redundant_rays: Vec<usize>,
    /// The facets `a·y ≤ b`, primitive integer rows, in the polytope's order.
    pub facets: Vec<Inequality<Rational>>,
}

/// The `"options"` object.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct GoldenOptions {
    /// Points outside P were allowed (the exterior extension).
    pub extend: bool,
    /// Every point carries `"gradients"`.
    pub gradient: bool,
}

impl GoldenOptions {
    /// The Wachspress options that compute these values.
    pub fn wachspress(&self) -> wachspress::Options {
        wachspress::Options {
            gradient: self.gradient,
            extend: self.extend,
        }
    }
}

/// One entry of `"points"`.
#[derive(Clone, Debug, PartialEq)]
pub struct GoldenPoint {
    /// The point `x` (`"x"`).
    pub x: Vec<Rational>,
    /// Where it lies (`"location"`).
    pub location: Location,
    /// Unnormalized weights, one per reported vertex (`"weights"`); only their ratios are
    /// meaningful (on the boundary they are the weights of the smallest face).
    pub weights: Vec<Rational>,
    /// The coordinates `b_i`, one per reported vertex (`"coordinates"`).
    pub coordinates: Vec<Rational>,
    /// The coefficients `c_j` of the reported rays (`"ray_coordinates"`, present exactly
    /// when there are rays; empty otherwise).
    pub ray_coordinates: Vec<Rational>,
    /// `∇b_i`, one row of `d` per reported vertex (`"gradients"`): `Some` at interior and
    /// exterior points when [`GoldenOptions::gradient`], else `None`.
    pub gradients: Option<Vec<Vec<Rational>>>,
}

/// Why a text is not a valid golden file: the 1-based line of the offending value (when
/// known), its JSON path (`points[3].coordinates[1]`, empty for the whole document) and
/// what is wrong. `Display`: `line L: PATH: message`.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{}{}{message}", line.map_or_else(String::new, |l| format!("line {l}: ")), if path.is_empty() { String::new() } else { format!("{path}: ") })]
pub struct GoldenError {
    /// The 1-based line.
    pub line: Option<usize>,
    /// The JSON path of the value.
    pub path: String,
    /// What is wrong.
    pub message: String,
}

/// Why a golden file could not be read: `Display` is one line naming the file (and the
/// line, for a content error).
#[derive(Debug, thiserror::Error)]
pub enum GoldenFileError {
    /// The operating system could not read it.
    #[error("{file}: cannot read: {source}")]
    Read {
        /// The file.
        file: String,
        /// The cause.
        source: std::io::Error,
    },
    /// Larger than the limit.
    #[error("{file}: the golden file is larger than {limit} bytes; raise the limit with --max-input-bytes N")]
    TooLarge {
        /// The file.
        file: String,
        /// The limit in bytes.
        limit: u64,
    },
    /// A NUL byte.
    #[error("{file}: byte {offset} is a NUL byte: this is binary data, not a golden file")]
    Binary {
        /// The file.
        file: String,
        /// The offset of the NUL byte.
        offset: u64,
    },
    /// The content is invalid.
    #[error("{file}{}: {}{}", error.line.map_or_else(String::new, |l| format!(":{l}")), if error.path.is_empty() { String::new() } else { format!("{}: ", error.path) }, error.message)]
    Invalid {
        /// The file.
        file: String,
        /// What is wrong, where.
        error: GoldenError,
    },
}

// ---------------------------------------------------------------------------------------
// Construction

/// The `"polytope"` section of `p`, reported in `order` (built from `rows`, the rows `p`
/// was built from, as in [`crate::io::Parsed::rows`]).
pub fn golden_polytope(
    p: &Polytope<Rational>,
    order: &InputOrder<Rational>,
    rows: &Rows<Rational>,
) -> GoldenPolytope {
    let mut redundant_vertices = Vec::new();
    let mut redundant_rays = Vec::new();
    if let Rows::Generators(g) = rows {
        let (mut i, mut j) = (0usize, 0usize);
        for (row, gen) in g.iter().enumerate() {
            let redundant = order.redundant().binary_search(&row).is_ok();
            match gen {
                Generator::Point(_) => {
                    if redundant {
                        redundant_vertices.push(i);
                    }
                    i += 1;
                }
                Generator::Ray(_) => {
                    if redundant {
                        redundant_rays.push(j);
                    }
                    j += 1;
                }
            }
        }
    }
    GoldenPolytope {
        dimension: p.dim(),
        vertices: order.vertices().to_vec(),
        rays: order.rays().to_vec(),
        redundant_vertices,
        redundant_rays,
        facets: p.facets().to_vec(),
    }
}

/// The exact entry of `"points"` for `x`: Wachspress coordinates by `eval` (of the
/// polytope `order` reports), reported in `order`.
///
/// # Errors
/// As [`Wachspress::coordinates`] (outside without `extend`, a pole, ...).
pub fn golden_point(
    eval: &Wachspress<Rational>,
    order: &InputOrder<Rational>,
    x: &[Rational],
    opts: &GoldenOptions,
) -> Result<GoldenPoint, CoordError> {
    let c = eval.coordinates(x, &opts.wachspress())?;
    let r = order.report(&c);
    let gradients = if opts.gradient { r.gradients } else { None };
    Ok(GoldenPoint {
        x: x.to_vec(),
        location: c.location,
        weights: r.weights,
        coordinates: r.coordinates,
        ray_coordinates: r.ray_coordinates,
        gradients,
    })
}

// ---------------------------------------------------------------------------------------
// Writer

fn json_string(s: &str) -> String {
    serde_json::Value::String(s.to_string()).to_string()
}

fn num_vec(v: &[Rational]) -> String {
    let parts: Vec<String> = v.iter().map(|q| json_string(&exact_string(q))).collect();
    format!("[{}]", parts.join(", "))
}

fn rows_block(rows: &[Vec<Rational>], indent: &str) -> String {
    if rows.is_empty() {
        return "[]".to_string();
    }
    let parts: Vec<String> = rows
        .iter()
        .map(|r| format!("{indent}  {}", num_vec(r)))
        .collect();
    format!("[\n{}\n{indent}]", parts.join(",\n"))
}

fn index_vec(v: &[usize]) -> String {
    let parts: Vec<String> = v.iter().map(usize::to_string).collect();
    format!("[{}]", parts.join(", "))
}

/// Everything before the first point: the document up to `"points": [`. `g.points` is not
/// written (a writer streams the points with [`write_point`] and ends with
/// [`write_tail`]).
///
/// # Errors
/// The writer's.
pub fn write_head(w: &mut dyn Write, g: &Golden) -> std::io::Result<()> {
    let p = &g.polytope;
    let notes = if g.provenance.notes.is_empty() {
        "[]".to_string()
    } else {
        let parts: Vec<String> = g
            .provenance
            .notes
            .iter()
            .map(|n| format!("      {}", json_string(n)))
            .collect();
        format!("[\n{}\n    ]", parts.join(",\n"))
    };
    let facets: Vec<Vec<Rational>> = p
        .facets
        .iter()
        .map(|f| {
            std::iter::once(f.b.clone())
                .chain(f.a.iter().cloned())
                .collect()
        })
        .collect();
    write!(
        w,
        "{{\n  \"format\": {},\n  \"version\": {VERSION},\n  \"polardual\": {},\n  \"provenance\": {{\n    \"input\": {},\n    \"points\": {},\n    \"notes\": {notes}\n  }},\n",
        json_string(FORMAT),
        json_string(&g.polardual),
        json_string(&g.provenance.input),
        json_string(&g.provenance.points),
    )?;
    write!(
        w,
        "  \"polytope\": {{\n    \"dimension\": {},\n    \"vertices\": {},\n    \"rays\": {},\n    \"redundant_vertices\": {},\n    \"redundant_rays\": {},\n    \"facets\": {}\n  }},\n",
        p.dimension,
        rows_block(&p.vertices, "    "),
        rows_block(&p.rays, "    "),
        index_vec(&p.redundant_vertices),
        index_vec(&p.redundant_rays),
        rows_block(&facets, "    "),
    )?;
    write!(
        w,
        "  \"options\": {{\"extend\": {}, \"gradient\": {}}},\n  \"points\": [",
        g.options.extend, g.options.gradient
    )
}

/// One point, one line, preceded by the separator (`index` is its 0-based position).
///
/// # Errors
/// The writer's.
pub fn write_point(
    w: &mut dyn Write,
    index: usize,
    pt: &GoldenPoint,
    opts: &GoldenOptions,
    with_rays: bool,
) -> std::io::Result<()> {
    let sep = if index == 0 { "\n    " } else { ",\n    " };
    write!(
        w,
        "{sep}{{\"x\": {}, \"location\": \"{}\", \"weights\": {}, \"coordinates\": {}",
        num_vec(&pt.x),
        pt.location.name(),
        num_vec(&pt.weights),
        num_vec(&pt.coordinates)
    )?;
    if with_rays {
        write!(w, ", \"ray_coordinates\": {}", num_vec(&pt.ray_coordinates))?;
    }
    if opts.gradient {
        match &pt.gradients {
            Some(g) => {
                let rows: Vec<String> = g.iter().map(|r| num_vec(r)).collect();
                write!(w, ", \"gradients\": [{}]", rows.join(", "))?;
            }
            None => write!(w, ", \"gradients\": null")?,
        }
    }
    write!(w, "}}")
}

/// The end of the document after `n` points.
///
/// # Errors
/// The writer's.
pub fn write_tail(w: &mut dyn Write, n: usize) -> std::io::Result<()> {
    if n == 0 {
        writeln!(w, "]\n}}")
    } else {
        writeln!(w, "\n  ]\n}}")
    }
}

/// The whole document as text (the same bytes as [`write_head`], [`write_point`] for each
/// point, [`write_tail`]).
pub fn write_golden(g: &Golden) -> String {
    let mut out: Vec<u8> = Vec::new();
    let with_rays = !g.polytope.rays.is_empty();
    // writing to a Vec cannot fail
    let _ = write_head(&mut out, g);
    for (k, pt) in g.points.iter().enumerate() {
        let _ = write_point(&mut out, k, pt, &g.options, with_rays);
    }
    let _ = write_tail(&mut out, g.points.len());
    String::from_utf8(out).unwrap_or_default()
}

// ---------------------------------------------------------------------------------------
// A small strict JSON parser that keeps the line of every value

#[derive(Clone, Debug)]
enum J {
    Null,
    Bool(bool),
    /// The literal text of a number.
    Num(String),
    Str(String),
    Arr(Vec<Node>),
    /// Keys in order, duplicates refused while parsing.
    Obj(Vec<(String, Node)>),
}

#[derive(Clone, Debug)]
struct Node {
    line: usize,
    v: J,
}

/// The smallest array (in bytes of text) that [`Lexer::array_in_parallel`] lexes in
/// parallel.
const PARALLEL_ARRAY_BYTES: usize = 1 << 16;

/// Where the lexer is in the document: its JSON path, written out only for an error.
#[derive(Clone, Copy)]
enum At<'p> {
    /// The document itself (the path "").
    Root,
    /// A field of an object.
    Key(&'p At<'p>, &'p str),
    /// An entry of an array.
    Index(&'p At<'p>, usize),
}

impl At<'_> {
    /// The path as the error messages write it: `key`, `a.b`, `a[3]`.
    fn path(&self) -> String {
        match self {
            At::Root => String::new(),
            At::Key(parent, key) => join(&parent.path(), key),
            At::Index(parent, k) => format!("{}[{k}]", parent.path()),
        }
    }
}

struct Lexer<'a> {
    s: &'a [u8],
    i: usize,
    line: usize,
    /// JSON values read so far.
    values: usize,
}

fn err_at<T>(line: usize, path: &str, message: impl Into<String>) -> Result<T, GoldenError> {
    Err(GoldenError {
        line: Some(line),
        path: path.to_string(),
        message: message.into(),
    })
}

impl<'a> Lexer<'a> {
    fn peek(&self) -> Option<u8> {
        self.s.get(self.i).copied()
    }

    fn ws(&mut self) {
        while let Some(c) = self.peek() {
            match c {
                b' ' | b'\t' | b'\r' => self.i += 1,
                b'\n' => {
                    self.i += 1;
                    self.line += 1;
                }
                _ => break,
            }
        }
    }

    fn fail<T>(&self, at: &At<'_>, message: impl Into<String>) -> Result<T, GoldenError> {
        err_at(
            self.line,
            &at.path(),
            format!("invalid JSON: {}", message.into()),
        )
    }

    fn literal(&mut self, word: &str, at: &At<'_>) -> Result<(), GoldenError> {
        if self.s.get(self.i..self.i + word.len()) == Some(word.as_bytes()) {
            self.i += word.len();
            Ok(())
        } else {
            self.fail(at, "unexpected character")
        }
    }

    fn value(&mut self, at: &At<'_>, depth: usize) -> Result<Node, GoldenError> {
        self.ws();
        let line = self.line;
        self.values += 1;
        if self.values > MAX_JSON_VALUES {
            return self.fail(
                at,
                format!("more than {MAX_JSON_VALUES} values (MAX_JSON_VALUES): too large for a golden file"),
            );
        }
        let v = match self.peek() {
            None => return self.fail(at, "unexpected end of input"),
            Some(b'{') => {
                if depth >= MAX_DEPTH {
                    return self.fail(at, format!("nested more than {MAX_DEPTH} deep"));
                }
                self.i += 1;
                let mut fields: Vec<(String, Node)> = Vec::new();
                self.ws();
                if self.peek() == Some(b'}') {
                    self.i += 1;
                } else {
                    loop {
                        self.ws();
                        if self.peek() != Some(b'"') {
                            return self.fail(at, "expected a string key");
                        }
                        let key_line = self.line;
                        let key = self.string(at)?;
                        let sub = At::Key(at, &key);
                        if fields.iter().any(|(k, _)| *k == key) {
                            return err_at(key_line, &sub.path(), "duplicate field");
                        }
                        self.ws();
                        if self.peek() != Some(b':') {
                            return self.fail(&sub, "expected `:` after the key");
                        }
                        self.i += 1;
                        // the points of a golden file are most of it: lexed in parallel
                        let parallel = if depth == 0 && key == "points" {
                            self.array_in_parallel(&sub, depth + 1)
                        } else {
                            None
                        };
                        let node = match parallel {
                            Some(node) => node,
                            None => self.value(&sub, depth + 1)?,
                        };
                        fields.push((key, node));
                        self.ws();
                        match self.peek() {
                            Some(b',') => self.i += 1,
                            Some(b'}') => {
                                self.i += 1;
                                break;
                            }
                            _ => return self.fail(at, "expected `,` or `}`"),
                        }
                    }
                }
                J::Obj(fields)
            }
            Some(b'[') => {
                if depth >= MAX_DEPTH {
                    return self.fail(at, format!("nested more than {MAX_DEPTH} deep"));
                }
                self.i += 1;
                let mut items = Vec::new();
                self.ws();
                if self.peek() == Some(b']') {
                    self.i += 1;
                } else {
                    loop {
                        let sub = At::Index(at, items.len());
                        items.push(self.value(&sub, depth + 1)?);
                        self.ws();
                        match self.peek() {
                            Some(b',') => self.i += 1,
                            Some(b']') => {
                                self.i += 1;
                                break;
                            }
                            _ => return self.fail(at, "expected `,` or `]`"),
                        }
                    }
                }
                J::Arr(items)
            }
            Some(b'"') => J::Str(self.string(at)?),
            Some(b't') => {
                self.literal("true", at)?;
                J::Bool(true)
            }
            Some(b'f') => {
                self.literal("false", at)?;
                J::Bool(false)
            }
            Some(b'n') => {
                self.literal("null", at)?;
                J::Null
            }
            Some(c) if c == b'-' || c.is_ascii_digit() => J::Num(self.number(at)?),
            Some(_) => return self.fail(at, "unexpected character"),
        };
        Ok(Node { line, v })
    }

    /// [`Lexer::value`] on a large array, its entries lexed on the threads of the current
    /// `rayon` pool: the entries are cut at the commas outside brackets and strings, each
    /// lexed by a lexer of its own (from its line, with the values counted so far), and the
    /// lexer moves past the array. On anything but a valid array of at least
    /// [`PARALLEL_ARRAY_BYTES`] bytes it moves nowhere and returns `None`, and the caller
    /// lexes the array sequentially (which finds the same error, at the same place, as if
    /// nothing had been tried).
    fn array_in_parallel(&mut self, at: &At<'_>, depth: usize) -> Option<Node> {
        use rayon::prelude::*;
        let (i0, line0) = (self.i, self.line);
        self.ws();
        let line = self.line;
        let base = self.values + 1;
        if self.peek() != Some(b'[') || depth >= MAX_DEPTH || base > MAX_JSON_VALUES {
            (self.i, self.line) = (i0, line0);
            return None;
        }
        // the entries' spans (start, end, line at the start), cut by brackets and quotes
        // alone; what they hold is checked by the lexers
        let s = self.s;
        let mut spans = Vec::new();
        let (mut j, mut ln) = (self.i + 1, self.line);
        let (mut start, mut start_line) = (j, ln);
        let (mut nest, mut in_str) = (0usize, false);
        let cut = loop {
            let Some(&c) = s.get(j) else {
                break None;
            };
            j += 1;
            if in_str {
                match c {
                    b'\\' => j += 1,
                    b'"' => in_str = false,
                    _ => {}
                }
                continue;
            }
            match c {
                b'"' => in_str = true,
                b'[' | b'{' => nest += 1,
                b'\n' => ln += 1,
                b']' | b'}' if nest > 0 => nest -= 1,
                b',' if nest == 0 => {
                    spans.push((start, j - 1, start_line));
                    (start, start_line) = (j, ln);
                }
                b']' => {
                    spans.push((start, j - 1, start_line));
                    break Some(j);
                }
                b'}' => break None,
                _ => {}
            }
        };
        let end = match cut {
            Some(end) if end - i0 >= PARALLEL_ARRAY_BYTES => end,
            _ => {
                (self.i, self.line) = (i0, line0);
                return None;
            }
        };
        let lexed: Vec<Option<(Node, usize)>> = spans
            .par_iter()
            .enumerate()
            .with_min_len(64)
            .map(|(k, &(a, b, l))| {
                let mut sub = Lexer {
                    s: s.get(..b)?,
                    i: a,
                    line: l,
                    values: base,
                };
                let node = sub.value(&At::Index(at, k), depth + 1).ok()?;
                sub.ws();
                (sub.i == b).then_some((node, sub.values - base))
            })
            .collect();
        let mut values = base;
        let mut items = Vec::with_capacity(lexed.len());
        for r in lexed {
            let Some((node, n)) = r else {
                (self.i, self.line) = (i0, line0);
                return None;
            };
            values += n;
            items.push(node);
        }
        if values > MAX_JSON_VALUES {
            (self.i, self.line) = (i0, line0);
            return None;
        }
        (self.i, self.line, self.values) = (end, ln, values);
        Some(Node {
            line,
            v: J::Arr(items),
        })
    }

    fn digits(&mut self) -> usize {
        let start = self.i;
        while self.peek().is_some_and(|c| c.is_ascii_digit()) {
            self.i += 1;
        }
        self.i - start
    }

    fn number(&mut self, at: &At<'_>) -> Result<String, GoldenError> {
        let start = self.i;
        if self.peek() == Some(b'-') {
            self.i += 1;
        }
        match self.peek() {
            Some(b'0') => self.i += 1,
            Some(c) if c.is_ascii_digit() => {
                self.digits();
            }
            _ => return self.fail(at, "malformed number"),
        }
        if self.peek() == Some(b'.') {
            self.i += 1;
            if self.digits() == 0 {
                return self.fail(at, "malformed number");
            }
        }
        if matches!(self.peek(), Some(b'e' | b'E')) {
            self.i += 1;
            if matches!(self.peek(), Some(b'+' | b'-')) {
                self.i += 1;
            }
            if self.digits() == 0 {
                return self.fail(at, "malformed number");
            }
        }
        let text = self.s.get(start..self.i).unwrap_or_default();
        Ok(String::from_utf8_lossy(text).into_owned())
    }

    fn hex4(&mut self, at: &At<'_>) -> Result<u32, GoldenError> {
        let Some(h) = self.s.get(self.i..self.i + 4) else {
            return self.fail(at, "truncated \\u escape");
        };
        let Ok(text) = std::str::from_utf8(h) else {
            return self.fail(at, "bad \\u escape");
        };
        let Ok(n) = u32::from_str_radix(text, 16) else {
            return self.fail(at, "bad \\u escape");
        };
        if !h.iter().all(u8::is_ascii_hexdigit) {
            return self.fail(at, "bad \\u escape");
        }
        self.i += 4;
        Ok(n)
    }

    fn string(&mut self, at: &At<'_>) -> Result<String, GoldenError> {
        // at the opening quote
        self.i += 1;
        let mut out: Vec<u8> = Vec::new();
        loop {
            let Some(c) = self.peek() else {
                return self.fail(at, "unterminated string");
            };
            self.i += 1;
            match c {
                b'"' => break,
                b'\\' => {
                    let Some(e) = self.peek() else {
                        return self.fail(at, "unterminated string");
                    };
                    self.i += 1;
                    let ch = match e {
                        b'"' => '"',
                        b'\\' => '\\',
                        b'/' => '/',
                        b'b' => '\u{8}',
                        b'f' => '\u{c}',
                        b'n' => '\n',
                        b'r' => '\r',
                        b't' => '\t',
                        b'u' => {
                            let hi = self.hex4(at)?;
                            let code = if (0xD800..0xDC00).contains(&hi) {
                                if self.s.get(self.i..self.i + 2) != Some(b"\\u") {
                                    return self.fail(at, "unpaired surrogate in \\u escape");
                                }
                                self.i += 2;
                                let lo = self.hex4(at)?;
                                if !(0xDC00..0xE000).contains(&lo) {
                                    return self.fail(at, "unpaired surrogate in \\u escape");
                                }
                                0x10000 + ((hi - 0xD800) << 10) + (lo - 0xDC00)
                            } else {
                                hi
                            };
                            match char::from_u32(code) {
                                Some(ch) => ch,
                                None => return self.fail(at, "unpaired surrogate in \\u escape"),
                            }
                        }
                        _ => return self.fail(at, "unknown escape in a string"),
                    };
                    let mut buf = [0u8; 4];
                    out.extend_from_slice(ch.encode_utf8(&mut buf).as_bytes());
                }
                c if c < 0x20 => return self.fail(at, "control character in a string (escape it)"),
                c => out.push(c),
            }
        }
        // the input is a &str, and escapes produce UTF-8, so this cannot fail
        String::from_utf8(out).or_else(|_| self.fail(at, "string is not UTF-8"))
    }
}

fn parse_json(text: &str) -> Result<Node, GoldenError> {
    let mut lx = Lexer {
        s: text.as_bytes(),
        i: 0,
        line: 1,
        values: 0,
    };
    let node = lx.value(&At::Root, 0)?;
    lx.ws();
    if lx.i != lx.s.len() {
        return lx.fail(&At::Root, "text after the end of the document");
    }
    Ok(node)
}

// ---------------------------------------------------------------------------------------
// Reading the document

fn kind(v: &J) -> &'static str {
    match v {
        J::Null => "null",
        J::Bool(_) => "a boolean",
        J::Num(_) => "a number",
        J::Str(_) => "a string",
        J::Arr(_) => "an array",
        J::Obj(_) => "an object",
    }
}

fn wrong<T>(n: &Node, path: &str, expected: &str) -> Result<T, GoldenError> {
    err_at(
        n.line,
        path,
        format!("expected {expected}, found {}", kind(&n.v)),
    )
}

/// The fields of an object, checked against the allowed names (`required` must all be
/// present; `optional` may be).
struct Fields<'a> {
    node: &'a Node,
    path: String,
    fields: &'a [(String, Node)],
}

impl<'a> Fields<'a> {
    fn new(
        n: &'a Node,
        path: &str,
        required: &[&str],
        optional: &[&str],
    ) -> Result<Self, GoldenError> {
        let J::Obj(fields) = &n.v else {
            return wrong(n, path, "an object");
        };
        for (k, v) in fields {
            if !required.contains(&k.as_str()) && !optional.contains(&k.as_str()) {
                let allowed: Vec<&str> = required.iter().chain(optional).copied().collect();
                return err_at(
                    v.line,
                    &join(path, k),
                    format!(
                        "unknown field (version {VERSION} has {})",
                        allowed.join(", ")
                    ),
                );
            }
        }
        for r in required {
            if !fields.iter().any(|(k, _)| k == r) {
                return err_at(n.line, path, format!("missing field \"{r}\""));
            }
        }
        Ok(Fields {
            node: n,
            path: path.to_string(),
            fields,
        })
    }

    fn get(&self, name: &str) -> Option<(&'a Node, String)> {
        self.fields
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| (v, join(&self.path, name)))
    }

    /// A required field (checked present by `new`).
    fn req(&self, name: &str) -> Result<(&'a Node, String), GoldenError> {
        self.get(name).map_or_else(
            || {
                err_at(
                    self.node.line,
                    &self.path,
                    format!("missing field \"{name}\""),
                )
            },
            Ok,
        )
    }
}

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

fn as_str<'a>(n: &'a Node, path: &str) -> Result<&'a str, GoldenError> {
    match &n.v {
        J::Str(s) => Ok(s),
        _ => wrong(n, path, "a string"),
    }
}

fn as_bool(n: &Node, path: &str) -> Result<bool, GoldenError> {
    match &n.v {
        J::Bool(b) => Ok(*b),
        _ => wrong(n, path, "true or false"),
    }
}

fn as_array<'a>(n: &'a Node, path: &str) -> Result<&'a [Node], GoldenError> {
    match &n.v {
        J::Arr(a) => Ok(a),
        _ => wrong(n, path, "an array"),
    }
}

/// A non-negative integer written canonically (`0` or digits without a leading zero).
fn as_index(n: &Node, path: &str) -> Result<usize, GoldenError> {
    let J::Num(t) = &n.v else {
        return wrong(n, path, "a non-negative integer");
    };
    let canonical = t == "0" || (!t.starts_with('0') && t.bytes().all(|c| c.is_ascii_digit()));
    match t.parse::<usize>() {
        Ok(k) if canonical => Ok(k),
        _ => err_at(
            n.line,
            path,
            format!("expected a non-negative integer without sign, fraction, exponent or leading zeros, found {t}"),
        ),
    }
}

/// `p` or `p/q` in lowest terms: `-` allowed, no `+`, no leading zeros, no `-0`, `q > 1`.
fn canonical_syntax(s: &str) -> bool {
    let int = |t: &str, positive: bool| {
        let t = if positive {
            t
        } else {
            t.strip_prefix('-').unwrap_or(t)
        };
        !t.is_empty() && t.bytes().all(|c| c.is_ascii_digit()) && (t == "0" || !t.starts_with('0'))
    };
    match s.split_once('/') {
        None => int(s, false) && s != "-0",
        Some((p, q)) => {
            int(p, false) && int(q, true) && q != "0" && q != "1" && p != "0" && p != "-0"
        }
    }
}

fn as_rational(n: &Node, path: &str) -> Result<Rational, GoldenError> {
    let s = match &n.v {
        J::Str(s) => s,
        J::Num(t) => {
            return err_at(
                n.line,
                path,
                format!("expected an exact number as a string \"p/q\", found the JSON number {t}"),
            )
        }
        _ => return wrong(n, path, "an exact number \"p/q\""),
    };
    if !canonical_syntax(s) {
        return err_at(
            n.line,
            path,
            format!("{:?} is not a canonical exact number (expected \"p\" or \"p/q\": optional -, no leading zeros, q > 1)", snippet(s)),
        );
    }
    // no exponent in the canonical syntax: the value is as long as the text
    let limits = NumberLimits {
        max_digits: MAX_NUMBER_DIGITS,
        max_exponent: 0,
    };
    let q: Rational = match parse_number_with(s, &limits) {
        Ok(q) => q,
        Err(e) => return err_at(n.line, path, e.to_string()),
    };
    if exact_string(&q) != *s {
        return err_at(
            n.line,
            path,
            format!(
                "{:?} is not in lowest terms (it is {})",
                snippet(s),
                snippet(&exact_string(&q))
            ),
        );
    }
    Ok(q)
}

fn snippet(s: &str) -> String {
    if s.chars().count() <= 40 {
        s.to_string()
    } else {
        let head: String = s.chars().take(37).collect();
        format!("{head}...")
    }
}

fn as_vec(n: &Node, path: &str, len: usize) -> Result<Vec<Rational>, GoldenError> {
    let a = as_array(n, path)?;
    if a.len() != len {
        return err_at(
            n.line,
            path,
            format!("has {} entries, expected {len}", a.len()),
        );
    }
    a.iter()
        .enumerate()
        .map(|(k, v)| as_rational(v, &format!("{path}[{k}]")))
        .collect()
}

fn as_rows(
    n: &Node,
    path: &str,
    len: Option<usize>,
    row_len: usize,
) -> Result<Vec<Vec<Rational>>, GoldenError> {
    let a = as_array(n, path)?;
    if let Some(len) = len {
        if a.len() != len {
            return err_at(
                n.line,
                path,
                format!("has {} rows, expected {len}", a.len()),
            );
        }
    }
    a.iter()
        .enumerate()
        .map(|(k, v)| as_vec(v, &format!("{path}[{k}]"), row_len))
        .collect()
}

fn as_indices(n: &Node, path: &str, bound: usize) -> Result<Vec<usize>, GoldenError> {
    let a = as_array(n, path)?;
    let mut out: Vec<usize> = Vec::with_capacity(a.len());
    for (k, v) in a.iter().enumerate() {
        let p = format!("{path}[{k}]");
        let i = as_index(v, &p)?;
        if i >= bound {
            return err_at(
                v.line,
                &p,
                format!("index {i} out of range (there are {bound})"),
            );
        }
        if out.last().is_some_and(|&prev| prev >= i) {
            return err_at(v.line, &p, "indices must be strictly increasing");
        }
        out.push(i);
    }
    Ok(out)
}

fn location_of(n: &Node, path: &str) -> Result<Location, GoldenError> {
    match as_str(n, path)? {
        "interior" => Ok(Location::Interior),
        "boundary" => Ok(Location::Boundary),
        "vertex" => Ok(Location::Vertex),
        "exterior" => Ok(Location::Exterior),
        other => err_at(
            n.line,
            path,
            format!(
                "unknown location {:?} (expected interior, boundary, vertex or exterior)",
                snippet(other)
            ),
        ),
    }
}

fn dot(a: &[Rational], b: &[Rational]) -> Rational {
    let mut s = Rational::zero();
    for (x, y) in a.iter().zip(b) {
        s.add_mul_assign(x, y);
    }
    s
}

/// `Σ_k v_k`.
fn total(v: &[Rational]) -> Rational {
    let mut s = Rational::zero();
    for q in v {
        s.add_assign(q);
    }
    s
}

/// The first of the row indices `rows` whose entry of `values` is not zero.
fn first_nonzero(rows: &[usize], values: &[Rational]) -> Option<usize> {
    rows.iter().copied().find(|&i| !values[i].is_zero())
}

/// `acc += Σ_k coefs_k rows_k` (rows and coefficients zipped, entries zipped with `acc`).
fn add_combination(acc: &mut [Rational], coefs: &[Rational], rows: &[Vec<Rational>]) {
    for (c, row) in coefs.iter().zip(rows) {
        for (a, r) in acc.iter_mut().zip(row) {
            a.add_mul_assign(c, r);
        }
    }
}

fn show(v: &[Rational]) -> String {
    let parts: Vec<String> = v.iter().map(|q| snippet(&exact_string(q))).collect();
    format!("({})", parts.join(", "))
}

/// Parses and validates a golden file's text (see the module documentation and
/// `docs/GOLDEN.md` for every check). Never panics.
///
/// # Errors
/// [`GoldenError`] with the line and JSON path of the first problem.
pub fn parse_golden(text: &str) -> Result<Golden, GoldenError> {
    parse_golden_file(text).map(|f| f.golden)
}

/// A golden file as read: the value and where each point is in the text.
#[derive(Clone, Debug, PartialEq)]
pub struct GoldenFile {
    /// The document.
    pub golden: Golden,
    /// The 1-based line where each entry of `points` starts.
    pub point_lines: Vec<usize>,
}

/// [`parse_golden`], keeping the line of each point (for error messages that name it).
///
/// # Errors
/// As [`parse_golden`].
pub fn parse_golden_file(text: &str) -> Result<GoldenFile, GoldenError> {
    parse_golden_file_with(text, MAX_CHECK_WORK)
}

fn array_len(n: Option<(&Node, String)>) -> u64 {
    match n.map(|(n, _)| &n.v) {
        Some(J::Arr(a)) => a.len() as u64,
        _ => 0,
    }
}

/// [`parse_golden_file`] with a budget for the integrity checks (see [`MAX_CHECK_WORK`]),
/// checked before they run.
///
/// # Errors
/// As [`parse_golden`]; a file whose checks are estimated above `max_check_work` is
/// refused before any check.
pub fn parse_golden_file_with(text: &str, max_check_work: u64) -> Result<GoldenFile, GoldenError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut root = parse_json(text)?;
    let top = Fields::new(
        &root,
        "",
        &[
            "format",
            "version",
            "polardual",
            "provenance",
            "polytope",
            "options",
            "points",
        ],
        &[],
    )?;
    let (n, p) = top.req("format")?;
    let format = as_str(n, &p)?;
    if format != FORMAT {
        return err_at(
            n.line,
            &p,
            format!(
                "this is not a golden file: format {:?}, expected {FORMAT:?}",
                snippet(format)
            ),
        );
    }
    let (n, p) = top.req("version")?;
    let version = as_index(n, &p)?;
    if version as u64 != VERSION {
        return err_at(
            n.line,
            &p,
            format!("version {version} is not supported: this polardual reads version {VERSION}"),
        );
    }
    let (n, p) = top.req("polardual")?;
    let polardual = as_str(n, &p)?.to_string();
    if polardual.is_empty() {
        return err_at(n.line, &p, "the writer's version is empty");
    }

    let (pn, pp) = top.req("provenance")?;
    let prov = Fields::new(pn, &pp, &["input", "points", "notes"], &[])?;
    let (n, p) = prov.req("input")?;
    let input = as_str(n, &p)?.to_string();
    let (n, p) = prov.req("points")?;
    let points_src = as_str(n, &p)?.to_string();
    let (n, p) = prov.req("notes")?;
    let notes = as_array(n, &p)?
        .iter()
        .enumerate()
        .map(|(k, v)| as_str(v, &format!("{p}[{k}]")).map(str::to_string))
        .collect::<Result<Vec<_>, _>>()?;
    let provenance = Provenance {
        input,
        points: points_src,
        notes,
    };

    // the budget of the checks, from the counts alone
    let (pn, pp) = top.req("polytope")?;
    if let J::Obj(_) = pn.v {
        let f = Fields::new(
            pn,
            &pp,
            &[],
            &[
                "dimension",
                "vertices",
                "rays",
                "redundant_vertices",
                "redundant_rays",
                "facets",
            ],
        )?;
        let d = match f.get("dimension") {
            Some((n, p)) => as_index(n, &p)? as u64,
            None => 0,
        };
        let rows = array_len(f.get("vertices")) + array_len(f.get("rays"));
        let facets = array_len(f.get("facets"));
        let points = array_len(top.get("points"));
        let per_point = facets
            .saturating_mul(d + 1)
            .saturating_add(rows.saturating_mul(d).saturating_mul(4))
            .saturating_add(rows.saturating_mul(4));
        let work = facets
            .saturating_mul(rows)
            .saturating_mul(d + 1)
            .saturating_add(points.saturating_mul(per_point));
        if work > max_check_work {
            return err_at(
                pn.line,
                &pp,
                format!("the integrity checks of this file would take about {work} multiply-adds ({facets} facets, {rows} vertex and ray rows, dimension {d}, {points} points), more than the limit {max_check_work}"),
            );
        }
    }
    let polytope = read_polytope((pn, pp))?;

    let (on, op) = top.req("options")?;
    let of = Fields::new(on, &op, &["extend", "gradient"], &[])?;
    let (n, p) = of.req("extend")?;
    let extend = as_bool(n, &p)?;
    let (n, p) = of.req("gradient")?;
    let gradient = as_bool(n, &p)?;
    let options = GoldenOptions { extend, gradient };

    let (n, p) = top.req("points")?;
    let point_lines = as_array(n, &p)?.iter().map(|v| v.line).collect();
    // the points' nodes move into the reading, which frees each chunk as soon as it is
    // read, so the values read reuse their memory instead of new pages
    let items = match root.v {
        J::Obj(ref mut fields) => fields
            .iter_mut()
            .find(|(k, _)| k == "points")
            .map(|(_, n)| std::mem::replace(&mut n.v, J::Null)),
        _ => None,
    };
    let items = match items {
        Some(J::Arr(items)) => items,
        _ => Vec::new(),
    };
    let points = read_points(items, &polytope, &options)?;
    drop_in_parallel(root);
    Ok(GoldenFile {
        golden: Golden {
            polardual,
            provenance,
            polytope,
            options,
            points,
        },
        point_lines,
    })
}

/// Frees the document tree, the entries of its large top-level arrays (the points) on the
/// threads of the current `rayon` pool: freeing them is a few per cent of reading a golden
/// file, done after the reading.
fn drop_in_parallel(root: Node) {
    use rayon::prelude::*;
    let J::Obj(fields) = root.v else {
        return;
    };
    for (_, n) in fields {
        match n.v {
            J::Arr(a) if a.len() > POINTS_CHUNK => {
                a.into_par_iter().with_min_len(POINTS_CHUNK).for_each(drop)
            }
            other => drop(other),
        }
    }
}

/// Points validated per chunk of [`read_points`] (a unit of work of one thread).
const POINTS_CHUNK: usize = 256;

/// [`read_point`] on every entry of `points`, in chunks on the threads of the current
/// `rayon` pool (one file of many points is most of `check --golden`'s work); the points
/// come back in order and the error is that of the earliest point, as when they are read
/// one after another. A chunk after one that failed is not validated. Each chunk's
/// entries are freed as soon as they are read, so the points read reuse their memory.
fn read_points(
    items: Vec<Node>,
    poly: &GoldenPolytope,
    opts: &GoldenOptions,
) -> Result<Vec<GoldenPoint>, GoldenError> {
    use rayon::prelude::*;
    use std::sync::atomic::{AtomicUsize, Ordering as AtomicOrdering};
    let chunk = |c: usize, entries: &[Node]| -> Result<Vec<GoldenPoint>, GoldenError> {
        entries
            .iter()
            .enumerate()
            .map(|(k, v)| read_point(v, &format!("points[{}]", c * POINTS_CHUNK + k), poly, opts))
            .collect()
    };
    if items.len() <= POINTS_CHUNK {
        return chunk(0, &items);
    }
    // the entries in chunks of their own, each freed by the thread that reads it
    let total = items.len();
    let mut parts: Vec<Vec<Node>> = Vec::with_capacity(total.div_ceil(POINTS_CHUNK));
    let mut entries = items.into_iter();
    loop {
        let part: Vec<Node> = entries.by_ref().take(POINTS_CHUNK).collect();
        if part.is_empty() {
            break;
        }
        parts.push(part);
    }
    // the first chunk known to fail: later chunks are skipped (their result is never used)
    let failed = AtomicUsize::new(usize::MAX);
    let chunks: Vec<Option<Result<Vec<GoldenPoint>, GoldenError>>> = parts
        .into_par_iter()
        .enumerate()
        .with_max_len(1)
        .map(|(c, entries)| {
            if c > failed.load(AtomicOrdering::Relaxed) {
                return None;
            }
            let r = chunk(c, &entries);
            drop(entries);
            if r.is_err() {
                failed.fetch_min(c, AtomicOrdering::Relaxed);
            }
            Some(r)
        })
        .collect();
    let mut points = Vec::with_capacity(total);
    // every chunk before the first failing one ran, so the first `None` comes after an error
    for r in chunks.into_iter().map_while(|r| r) {
        points.extend(r?);
    }
    Ok(points)
}

fn read_polytope((n, path): (&Node, String)) -> Result<GoldenPolytope, GoldenError> {
    let f = Fields::new(
        n,
        &path,
        &[
            "dimension",
            "vertices",
            "rays",
            "redundant_vertices",
            "redundant_rays",
            "facets",
        ],
        &[],
    )?;
    let (n, p) = f.req("dimension")?;
    let d = as_index(n, &p)?;
    if d == 0 {
        return err_at(n.line, &p, "the dimension must be at least 1");
    }
    let (vn, vp) = f.req("vertices")?;
    let vertices = as_rows(vn, &vp, None, d)?;
    if vertices.is_empty() {
        return err_at(vn.line, &vp, "there must be at least one vertex");
    }
    let (rn, rp) = f.req("rays")?;
    let rays = as_rows(rn, &rp, None, d)?;
    let (n, p) = f.req("redundant_vertices")?;
    let redundant_vertices = as_indices(n, &p, vertices.len())?;
    if redundant_vertices.len() == vertices.len() {
        return err_at(n.line, &p, "every vertex row is listed as redundant");
    }
    let (n, p) = f.req("redundant_rays")?;
    let redundant_rays = as_indices(n, &p, rays.len())?;
    let (fnode, fp) = f.req("facets")?;
    let rows = as_rows(fnode, &fp, None, d + 1)?;
    let farr = as_array(fnode, &fp)?;
    let mut facets = Vec::with_capacity(rows.len());
    for (k, row) in rows.into_iter().enumerate() {
        let line = farr.get(k).map_or(fnode.line, |x| x.line);
        let path = format!("{fp}[{k}]");
        // primitive integer rows (b, a) with a ≠ 0
        if !row.iter().all(<Rational as ExactScalar>::is_integer) {
            return err_at(line, &path, "a facet row must be integers");
        }
        let mut g = Int::from_i64(0);
        for q in &row {
            g = g.gcd(&ExactScalar::numer(q));
        }
        if g != Int::from_i64(1) {
            return err_at(
                line,
                &path,
                "a facet row must be primitive (the gcd of its entries 1) with a nonzero normal",
            );
        }
        let Some((b, a)) = row.split_first() else {
            return err_at(line, &path, "empty facet row");
        };
        if a.iter().all(Rational::is_zero) {
            return err_at(line, &path, "a facet normal must be nonzero");
        }
        // every vertex row satisfies it, every ray points inwards
        for (i, v) in vertices.iter().enumerate() {
            if dot(a, v) > *b {
                return err_at(
                    line,
                    &path,
                    format!("vertices[{i}] violates this facet (a·v > b)"),
                );
            }
        }
        for (j, r) in rays.iter().enumerate() {
            if dot(a, r).sign() == Ordering::Greater {
                return err_at(
                    line,
                    &path,
                    format!("rays[{j}] leaves this facet (a·r > 0)"),
                );
            }
        }
        facets.push(Inequality {
            a: a.to_vec(),
            b: b.clone(),
        });
    }
    if facets.is_empty() {
        return err_at(fnode.line, &fp, "there must be at least one facet");
    }
    Ok(GoldenPolytope {
        dimension: d,
        vertices,
        rays,
        redundant_vertices,
        redundant_rays,
        facets,
    })
}

fn read_point(
    n: &Node,
    path: &str,
    poly: &GoldenPolytope,
    opts: &GoldenOptions,
) -> Result<GoldenPoint, GoldenError> {
    let with_rays = !poly.rays.is_empty();
    let mut required = vec!["x", "location", "weights", "coordinates"];
    if with_rays {
        required.push("ray_coordinates");
    }
    if opts.gradient {
        required.push("gradients");
    }
    let f = Fields::new(n, path, &required, &[])?;
    let line = n.line;
    let d = poly.dimension;
    let nv = poly.vertices.len();
    let (xn, xp) = f.req("x")?;
    let x = as_vec(xn, &xp, d)?;
    let (ln, lp) = f.req("location")?;
    let location = location_of(ln, &lp)?;
    let (wn, wp) = f.req("weights")?;
    let weights = as_vec(wn, &wp, nv)?;
    let (cn, cp) = f.req("coordinates")?;
    let coordinates = as_vec(cn, &cp, nv)?;
    let ray_coordinates = match f.get("ray_coordinates") {
        Some((rn, rp)) => as_vec(rn, &rp, poly.rays.len())?,
        None => Vec::new(),
    };
    let gradients = match f.get("gradients") {
        Some((gn, gp)) => match &gn.v {
            J::Null => None,
            _ => Some(as_rows(gn, &gp, Some(nv), d)?),
        },
        None => None,
    };

    // location against the facets
    let slacks: Vec<Rational> = poly
        .facets
        .iter()
        .map(|f| f.b.sub(&dot(&f.a, &x)))
        .collect();
    let negative = slacks.iter().position(|s| s.sign() == Ordering::Less);
    let zero = slacks.iter().position(Rational::is_zero);
    let at_vertex = poly
        .vertices
        .iter()
        .enumerate()
        .find(|(i, v)| **v == x && poly.redundant_vertices.binary_search(i).is_err())
        .map(|(i, _)| i);
    let actual = match (negative, zero, at_vertex) {
        (Some(_), _, _) => Location::Exterior,
        (None, None, _) => Location::Interior,
        (None, Some(_), Some(_)) => Location::Vertex,
        (None, Some(_), None) => Location::Boundary,
    };
    if actual != location {
        let why = match (negative, zero) {
            (Some(k), _) => format!("it violates facets[{k}]"),
            (None, Some(k)) => format!("it lies on facets[{k}]"),
            (None, None) => "it satisfies every facet strictly".to_string(),
        };
        return err_at(
            ln.line,
            &lp,
            format!(
                "the point is {}, not {} ({why})",
                actual.name(),
                location.name()
            ),
        );
    }
    if location == Location::Exterior {
        if !opts.extend {
            return err_at(
                ln.line,
                &lp,
                "an exterior point, but options.extend is false",
            );
        }
        if let Some(k) = zero {
            return err_at(
                ln.line,
                &lp,
                format!("an exterior point on the hyperplane of facets[{k}], where the extension is undefined"),
            );
        }
    }

    // partition of unity
    let sum = total(&coordinates);
    if sum != Rational::one() {
        return err_at(
            cn.line,
            &cp,
            format!(
                "the coordinates sum to {}, not 1",
                snippet(&exact_string(&sum))
            ),
        );
    }
    // weights proportional to the coordinates: b_i = w_i / Σ w
    let wsum = total(&weights);
    if wsum.is_zero() {
        return err_at(wn.line, &wp, "the weights sum to 0");
    }
    if let Some(i) = (0..nv).find(|&i| weights[i].div(&wsum) != coordinates[i]) {
        return err_at(
            wn.line,
            &wp,
            format!("weights[{i}] / (sum of weights) is not coordinates[{i}]"),
        );
    }
    // redundant rows have coordinate 0
    if let Some(i) = first_nonzero(&poly.redundant_vertices, &coordinates) {
        return err_at(
            cn.line,
            &cp,
            format!("coordinates[{i}] belongs to a redundant vertex row and must be 0"),
        );
    }
    if let Some(j) = first_nonzero(&poly.redundant_rays, &ray_coordinates) {
        return err_at(
            line,
            &format!("{path}.ray_coordinates"),
            format!("ray_coordinates[{j}] belongs to a redundant ray row and must be 0"),
        );
    }
    // linear precision: Σ b_i v_i + Σ c_j r_j = x
    let mut rec = vec![Rational::zero(); d];
    add_combination(&mut rec, &coordinates, &poly.vertices);
    add_combination(&mut rec, &ray_coordinates, &poly.rays);
    if rec != x {
        return err_at(
            cn.line,
            &cp,
            format!(
                "linear precision fails: the coordinates reproduce {}, not x",
                show(&rec)
            ),
        );
    }
    // signs: non-negative inside; δ_ij at a vertex
    if location != Location::Exterior {
        if let Some(i) = coordinates.iter().position(|c| c.sign() == Ordering::Less) {
            return err_at(
                cn.line,
                &cp,
                format!("coordinates[{i}] is negative at a point of P"),
            );
        }
        if let Some(j) = ray_coordinates
            .iter()
            .position(|c| c.sign() == Ordering::Less)
        {
            return err_at(
                line,
                &format!("{path}.ray_coordinates"),
                format!("ray_coordinates[{j}] is negative at a point of P"),
            );
        }
    }
    if let (Location::Vertex, Some(v)) = (location, at_vertex) {
        if coordinates[v] != Rational::one() {
            return err_at(
                cn.line,
                &cp,
                format!("at vertices[{v}] its coordinate must be 1"),
            );
        }
    }
    // gradients: present exactly at interior and exterior points; Σ_i ∇b_i = 0
    let wants = opts.gradient && matches!(location, Location::Interior | Location::Exterior);
    match (&gradients, wants, f.get("gradients")) {
        (None, true, Some((gn, gp))) => {
            return err_at(
                gn.line,
                &gp,
                format!("an {} point needs its gradients", location.name()),
            )
        }
        (Some(_), false, Some((gn, gp))) => {
            return err_at(
                gn.line,
                &gp,
                "gradients are given only at interior and exterior points (null here)",
            )
        }
        (Some(g), true, Some((gn, gp))) => {
            let mut total = vec![Rational::zero(); d];
            for row in g {
                for (acc, v) in total.iter_mut().zip(row) {
                    acc.add_assign(v);
                }
            }
            if total.iter().any(|t| !t.is_zero()) {
                return err_at(
                    gn.line,
                    &gp,
                    format!("the gradients sum to {}, not 0", show(&total)),
                );
            }
            if let Some(&i) = poly
                .redundant_vertices
                .iter()
                .find(|&&i| g[i].iter().any(|v| !v.is_zero()))
            {
                return err_at(
                    gn.line,
                    &gp,
                    format!("gradients[{i}] belongs to a redundant vertex row and must be 0"),
                );
            }
        }
        _ => {}
    }
    Ok(GoldenPoint {
        x,
        location,
        weights,
        coordinates,
        ray_coordinates,
        gradients,
    })
}

/// Reads and validates a golden file, at most `max_bytes` bytes counted as they arrive
/// ([`read_bounded`](crate::io::read_bounded)); the path `-` is standard input.
///
/// # Errors
/// [`GoldenFileError`], whose `Display` names the file and, for content errors, the line.
pub fn read_golden_file(path: &Path, max_bytes: u64) -> Result<GoldenFile, GoldenFileError> {
    let (file, read) = read_path_bounded(path, max_bytes);
    let bytes = match read {
        Ok(b) => b,
        Err(ReadError::TooLarge { limit }) => {
            return Err(GoldenFileError::TooLarge { file, limit })
        }
        Err(ReadError::Binary { offset }) => return Err(GoldenFileError::Binary { file, offset }),
        Err(ReadError::Io(source)) => return Err(GoldenFileError::Read { file, source }),
    };
    let text = match std::str::from_utf8(&bytes) {
        Ok(t) => t,
        Err(e) => {
            let valid = bytes.get(..e.valid_up_to()).unwrap_or(&[]);
            let line = 1 + valid.iter().filter(|&&b| b == b'\n').count();
            return Err(GoldenFileError::Invalid {
                file,
                error: GoldenError {
                    line: Some(line),
                    path: String::new(),
                    message: "the text is not valid UTF-8".to_string(),
                },
            });
        }
    };
    parse_golden_file(text).map_err(|error| GoldenFileError::Invalid { file, error })
}

/// Fuzz entry point: [`parse_golden`] on arbitrary bytes; when they parse, the written
/// text parses back to an equal value and writes the same text again.
///
/// # Panics
/// Never on malformed input; only if a round trip fails, which is a bug of this module.
pub fn fuzz_roundtrip(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(g) = parse_golden(text) else {
        return;
    };
    let written = write_golden(&g);
    let again = parse_golden(&written);
    assert_eq!(again.as_ref(), Ok(&g), "golden round trip");
    assert_eq!(
        again.map(|a| write_golden(&a)).ok().as_deref(),
        Some(written.as_str())
    );
}
