//! The native module `polardual._polardual`: a thin pyo3 layer over the public API of the
//! `polardual` crate. Exact numbers cross the boundary as strings (`"p/q"` out, any number
//! syntax of `polardual::io::parse_number` in); the Python package `polardual` turns them
//! into `fractions.Fraction`. No mathematics lives here: every number comes from the
//! library, every error message is the text of the CLI's `error:` line.
//!
//! Every entry point runs under [`guard`], so a panic inside the library becomes a Python
//! `RuntimeError` ("internal error: …") instead of crossing the FFI boundary.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray2};
use polardual::cdv::{CdvError, InertiaMethod};
use polardual::cone::{Cone, ConeError};
use polardual::coordinates::{CoordError, Coordinates, Options};
use polardual::io::{self, InputOrder, Kind, Parsed, Rows};
use polardual::oracle::golden::{
    golden_point, golden_polytope, read_golden_file, write_golden, Golden, GoldenOptions,
    Provenance,
};
use polardual::oracle::{self, Judge, Sample};
use polardual::wachspress::Wachspress;
use polardual::{Generator, Inequality, Interval, Polytope, Rational, Scalar};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use rayon::prelude::*;
use std::ops::Range;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use std::sync::OnceLock;

/// The CLI's default `--max-simplices` of `coords`, `golden` and `check`.
const MAX_SIMPLICES: usize = 10_000_000;

/// Points per parallel work item of the batch functions.
const CHUNK: usize = 512;

/// Runs `f`, turning a panic into `RuntimeError` and a message into `ValueError`.
fn guard<T>(f: impl FnOnce() -> Result<T, String>) -> PyResult<T> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(v)) => Ok(v),
        Ok(Err(msg)) => Err(PyValueError::new_err(msg)),
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic".to_string());
            Err(PyRuntimeError::new_err(format!(
                "internal error (please report): {what}"
            )))
        }
    }
}

/// The exact text `"p/q"` (or `"p"`) of a rational.
fn s(q: &Rational) -> String {
    io::exact_string(q)
}

fn sv(v: &[Rational]) -> Vec<String> {
    v.iter().map(s).collect()
}

fn svv(v: &[Vec<Rational>]) -> Vec<Vec<String>> {
    v.iter().map(|r| sv(r)).collect()
}

/// Parses row `row` (1-based) of `what`, naming a bad entry as the file readers do.
fn parse_vec(what: &str, row: usize, texts: &[String]) -> Result<Vec<Rational>, String> {
    texts
        .iter()
        .enumerate()
        .map(|(k, t)| {
            io::parse_number::<Rational>(t)
                .map_err(|e| format!("{what}:{row}: entry {} of the row: {e}", k + 1))
        })
        .collect()
}

/// Parses the entries of a point or vector, naming a bad entry as `--at` does.
fn parse_entries(origin: &str, texts: &[String]) -> Result<Vec<Rational>, String> {
    texts
        .iter()
        .enumerate()
        .map(|(k, t)| {
            io::parse_number::<Rational>(t).map_err(|e| format!("{origin}: entry {}: {e}", k + 1))
        })
        .collect()
}

/// A point given to a function: `d` numbers, named `origin` in messages.
fn parse_point(origin: &str, texts: &[String], d: usize) -> Result<Vec<Rational>, String> {
    let x = parse_entries(origin, texts)?;
    if x.len() != d {
        return Err(format!(
            "{origin}: the point has {} coordinates, expected {d} (the dimension of the polytope)",
            x.len()
        ));
    }
    Ok(x)
}

/// Builds the polytope of a parsed input (V or H).
fn build(parsed: &Parsed<Rational>) -> Result<Polytope<Rational>, String> {
    let built = match parsed.kind() {
        Kind::V => Polytope::from_generators(&parsed.clone().into_generators().unwrap_or_default()),
        Kind::H => {
            Polytope::from_inequalities(&parsed.clone().into_inequalities().unwrap_or_default())
        }
    };
    built.map_err(|e| parsed.polytope_error_message(&e))
}

/// An exact polytope with the rows it was built from (for messages and the input order).
#[pyclass(frozen, module = "polardual._polardual")]
struct NativePolytope {
    parsed: Parsed<Rational>,
    p: Polytope<Rational>,
    order: InputOrder<Rational>,
    /// The Wachspress evaluator, built on first use (or its error message).
    eval: OnceLock<Result<Wachspress<Rational>, String>>,
}

impl NativePolytope {
    fn new(parsed: Parsed<Rational>) -> Result<Self, String> {
        let p = build(&parsed)?;
        let order = InputOrder::new(&p, &parsed.rows);
        Ok(NativePolytope {
            parsed,
            p,
            order,
            eval: OnceLock::new(),
        })
    }

    fn eval(&self) -> Result<&Wachspress<Rational>, String> {
        self.eval
            .get_or_init(|| {
                self.p
                    .try_wachspress(MAX_SIMPLICES)
                    .map_err(|e| format!("{}: {e}", self.parsed.file))
            })
            .as_ref()
            .map_err(Clone::clone)
    }

    /// The exact coordinates at `x`, reported in input order.
    fn coords(
        &self,
        origin: &str,
        x: &[Rational],
        opts: &Options,
    ) -> Result<Coordinates<Rational>, String> {
        self.eval()?
            .coordinates(x, opts)
            .map_err(|e| self.parsed.coord_error_message(origin, &e, &self.order))
    }

    /// For each reported vertex (input point row), the polytope's vertex, if any.
    fn vertex_map(&self) -> Vec<Option<usize>> {
        let ids: Vec<Option<usize>> = (0..self.p.vertices().len()).map(Some).collect();
        self.order.by_vertex(&ids, &None)
    }

    /// Evaluates every point of `batch` by `eval_point` (the Wachspress evaluator, the
    /// point, the options), in chunks of [`CHUNK`] points on `threads` threads; `add`
    /// appends a point's result to its chunk's record, given the [`Self::vertex_map`]. The
    /// records in order, or the earliest point's error (named `points[i]`).
    fn per_point<R: Default + Send, T>(
        &self,
        batch: &Batch,
        extend: bool,
        threads: Option<usize>,
        eval_point: impl Fn(&Wachspress<Rational>, &[Rational], &Options) -> Result<T, CoordError>
            + Sync,
        add: impl Fn(&mut R, T, &[Option<usize>]) + Sync,
    ) -> Result<Vec<R>, String> {
        let eval = self.eval()?;
        let map = self.vertex_map();
        let opts = Options {
            gradient: false,
            extend,
        };
        in_chunks(batch.len(), threads, |rows| {
            let mut out = R::default();
            let mut x: Vec<Rational> = Vec::with_capacity(self.p.dim());
            for i in rows {
                batch.point(i, &mut x)?;
                let c = eval_point(eval, &x, &opts).map_err(|e| {
                    let origin = format!("points[{i}]");
                    self.parsed.coord_error_message(&origin, &e, &self.order)
                })?;
                add(&mut out, c, &map);
            }
            Ok(out)
        })
    }
}

/// Rows given by the caller as number texts.
type TextRows = Vec<Vec<String>>;

/// The result tuple of `wachspress`: location, weights, coordinates, ray weights, ray
/// coordinates, gradients, face.
type CoordTuple = (
    &'static str,
    Vec<String>,
    Vec<String>,
    Vec<String>,
    Vec<String>,
    Option<TextRows>,
    Vec<usize>,
);

/// Points given either as exact texts or as a float array (each float taken exactly).
#[derive(FromPyObject)]
enum PointsArg<'py> {
    Float(PyReadonlyArray2<'py, f64>),
    Text(TextRows),
}

impl PointsArg<'_> {
    /// The points as a [`Batch`]: a float array is copied (its floats are converted per
    /// point), texts are parsed now.
    fn batch(&self, d: usize) -> Result<Batch, String> {
        match self {
            PointsArg::Float(a) => Batch::from_floats(a, d),
            PointsArg::Text(rows) => rows
                .iter()
                .enumerate()
                .map(|(i, r)| parse_point(&format!("points[{i}]"), r, d))
                .collect::<Result<_, _>>()
                .map(Batch::Exact),
        }
    }

    /// The points as exact rationals (a NaN or an infinity is an error naming its row).
    fn exact(&self, d: usize) -> Result<Vec<Vec<Rational>>, String> {
        match self.batch(d)? {
            Batch::Exact(rows) => Ok(rows),
            b => (0..b.len())
                .map(|i| {
                    let mut x = Vec::with_capacity(d);
                    b.point(i, &mut x)?;
                    Ok(x)
                })
                .collect(),
        }
    }
}

/// The points of a batch call, owned, so that the work needs nothing from Python.
enum Batch {
    /// A float array, row-major (each float is taken at its exact value when used).
    Floats { flat: Vec<f64>, d: usize },
    /// Exact points.
    Exact(Vec<Vec<Rational>>),
}

impl Batch {
    /// A contiguous copy of a float array of points in dimension `d`.
    fn from_floats(a: &PyReadonlyArray2<'_, f64>, d: usize) -> Result<Batch, String> {
        let a = a.as_array();
        if a.ncols() != d {
            return Err(format!(
                "points: the points have {} coordinates, expected {d} (the dimension of the polytope)",
                a.ncols()
            ));
        }
        Ok(Batch::Floats {
            flat: a.iter().copied().collect(),
            d,
        })
    }

    /// The number of points.
    fn len(&self) -> usize {
        match self {
            Batch::Floats { flat, d } => flat.len() / (*d).max(1),
            Batch::Exact(rows) => rows.len(),
        }
    }

    /// Point `i` into `x`, exactly (a NaN or an infinity is an error naming `points[i]`).
    fn point(&self, i: usize, x: &mut Vec<Rational>) -> Result<(), String> {
        x.clear();
        match self {
            Batch::Floats { flat, d } => {
                for &v in &flat[i * d..(i + 1) * d] {
                    x.push(
                        Rational::from_f64(v)
                            .ok_or_else(|| format!("points[{i}]: {v} is not a finite number"))?,
                    );
                }
            }
            Batch::Exact(rows) => x.extend(rows[i].iter().cloned()),
        }
        Ok(())
    }
}

/// Runs `chunk` on the consecutive ranges of [`CHUNK`] indices of `0..n` in parallel, on
/// `threads` threads (`None`: rayon's global pool); the results in order, or the earliest
/// range's error.
fn in_chunks<R: Send>(
    n: usize,
    threads: Option<usize>,
    chunk: impl Fn(Range<usize>) -> Result<R, String> + Sync,
) -> Result<Vec<R>, String> {
    let run = || -> Result<Vec<R>, String> {
        let results: Vec<Result<R, String>> = (0..n.div_ceil(CHUNK))
            .into_par_iter()
            .map(|k| chunk(k * CHUNK..n.min((k + 1) * CHUNK)))
            .collect();
        results.into_iter().collect()
    };
    match threads {
        None => run(),
        Some(t) => rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build()
            .map_err(|e| format!("threads: cannot start {t} threads: {e}"))?
            .install(run),
    }
}

/// One chunk of `wachspress_interval`: per point and reported vertex the bounds, per point
/// the widest enclosure, whether it was evaluated exactly, and its location.
#[derive(Default)]
struct IntervalChunk {
    lo: Vec<f64>,
    hi: Vec<f64>,
    width: Vec<f64>,
    exact: Vec<bool>,
    location: Vec<&'static str>,
}

/// The result tuple of `wachspress_interval`: `lo`, `hi` (`[n, m]`), the widest
/// enclosure and the exact flag per point, the locations.
type IntervalTuple<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<bool>>,
    Vec<&'static str>,
);

#[pymethods]
impl NativePolytope {
    /// The ambient dimension.
    #[getter]
    fn dim(&self) -> usize {
        self.p.dim()
    }

    /// The vertices, as number texts.
    fn vertices(&self) -> TextRows {
        svv(self.p.vertices())
    }

    /// The extreme rays (primitive integer directions), as number texts.
    fn rays(&self) -> TextRows {
        svv(self.p.rays())
    }

    /// The reported vertices: the input's point rows in input order (V), else the vertices.
    fn input_vertices(&self) -> TextRows {
        svv(self.order.vertices())
    }

    /// The reported rays: the input's ray rows in input order (V), else the rays.
    fn input_rays(&self) -> TextRows {
        svv(self.order.rays())
    }

    /// The facets `(b, a)` meaning `a·y ≤ b`, as number texts.
    fn facets(&self) -> Vec<(String, Vec<String>)> {
        self.p
            .facets()
            .iter()
            .map(|f| (s(&f.b), sv(&f.a)))
            .collect()
    }

    /// The 0-based input rows that are not vertices, extreme rays or facets.
    fn redundant_rows(&self) -> Vec<usize> {
        self.p.redundant_rows()
    }

    /// `(f_0, …, f_{d−1})`, within a face-lattice budget of `max_work` units
    /// (`Polytope::f_vector_within`; `ValueError` past it).
    #[pyo3(signature = (max_work = polardual::polytope::DEFAULT_MAX_FACE_WORK))]
    fn f_vector(&self, max_work: u64) -> PyResult<Vec<usize>> {
        guard(|| {
            self.p
                .f_vector_within(max_work)
                .map_err(|e| format!("{}: {e}; raise max_work", self.parsed.file))
        })
    }

    /// Where the polytope came from (a path, `<vertices>` or `<inequalities>`).
    #[getter]
    fn source(&self) -> String {
        self.parsed.file.clone()
    }

    /// Exact Wachspress coordinates at one point (see the Python wrapper).
    #[pyo3(signature = (x, gradient = false, extend = false))]
    fn wachspress(&self, x: Vec<String>, gradient: bool, extend: bool) -> PyResult<CoordTuple> {
        guard(|| {
            let x = parse_point("x", &x, self.p.dim())?;
            let c = self.coords("x", &x, &Options { gradient, extend })?;
            let r = self.order.report(&c);
            Ok((
                c.location.name(),
                sv(&r.weights),
                sv(&r.coordinates),
                sv(&r.ray_weights),
                sv(&r.ray_coordinates),
                r.gradients.as_deref().map(svv),
                c.face.clone(),
            ))
        })
    }

    /// Wachspress coordinates in `f64` of many points, in parallel without the GIL.
    #[pyo3(signature = (points, extend = false, threads = None))]
    fn wachspress_f64<'py>(
        &self,
        py: Python<'py>,
        points: PyReadonlyArray2<'py, f64>,
        extend: bool,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let batch = Batch::from_floats(&points, self.p.dim()).map_err(PyValueError::new_err)?;
        let m = self.order.vertices().len();
        let out = py.allow_threads(|| {
            guard(|| {
                let chunks = self.per_point(
                    &batch,
                    extend,
                    threads,
                    |eval, x, opts| eval.coordinates_f64(x, opts),
                    |out: &mut Vec<f64>, c, map| {
                        out.extend(map.iter().map(|vi| vi.map_or(0.0, |vi| c.coordinates[vi])));
                    },
                )?;
                Array2::from_shape_vec((batch.len(), m), chunks.concat()).map_err(|e| e.to_string())
            })
        })?;
        Ok(out.into_pyarray(py))
    }

    /// Certified enclosures of the Wachspress coordinates of many points (see the Python
    /// wrapper), in parallel without the GIL: `Wachspress::coordinates_interval`, or with
    /// `exact_fallback` `coordinates_interval_or_exact` (`coords --interval[=exact-fallback]`).
    #[pyo3(signature = (points, extend = false, exact_fallback = false, threads = None))]
    fn wachspress_interval<'py>(
        &self,
        py: Python<'py>,
        points: PointsArg<'py>,
        extend: bool,
        exact_fallback: bool,
        threads: Option<usize>,
    ) -> PyResult<IntervalTuple<'py>> {
        let batch = guard(|| points.batch(self.p.dim()))?;
        let m = self.order.vertices().len();
        let all = py.allow_threads(|| {
            guard(|| {
                let chunks = self.per_point(
                    &batch,
                    extend,
                    threads,
                    |eval, x, opts| {
                        if exact_fallback {
                            eval.coordinates_interval_or_exact(x, opts)
                        } else {
                            eval.coordinates_interval(x, opts).map(|c| (c, false))
                        }
                    },
                    |out: &mut IntervalChunk, (c, exact), map| {
                        for vi in map {
                            let b = vi.map(|vi| &c.coordinates[vi]);
                            out.lo.push(b.map_or(0.0, Interval::lo));
                            out.hi.push(b.map_or(0.0, Interval::hi));
                        }
                        out.width.push(c.max_width());
                        out.exact.push(exact);
                        out.location.push(c.location.name());
                    },
                )?;
                let mut all = IntervalChunk::default();
                for c in chunks {
                    all.lo.extend(c.lo);
                    all.hi.extend(c.hi);
                    all.width.extend(c.width);
                    all.exact.extend(c.exact);
                    all.location.extend(c.location);
                }
                Ok(all)
            })
        })?;
        let n = batch.len();
        let shape = |v: Vec<f64>| {
            Array2::from_shape_vec((n, m), v)
                .map(|a| a.into_pyarray(py))
                .map_err(|e| PyRuntimeError::new_err(e.to_string()))
        };
        Ok((
            shape(all.lo)?,
            shape(all.hi)?,
            all.width.into_pyarray(py),
            all.exact.into_pyarray(py),
            all.location,
        ))
    }

    /// The polar dual of `P − x` (see the Python wrapper).
    #[allow(clippy::type_complexity)]
    fn polar_dual(
        &self,
        x: Vec<String>,
    ) -> PyResult<(
        TextRows,
        Vec<String>,
        TextRows,
        Vec<String>,
        TextRows,
        String,
    )> {
        guard(|| {
            let x = parse_point("x", &x, self.p.dim())?;
            let pd = self
                .p
                .polar_dual(&x)
                .map_err(|e| format!("{}: {e}", self.parsed.file))?;
            Ok((
                svv(&pd.dual_vertices),
                sv(pd.pyramid_weights()),
                svv(pd.area_vectors()),
                sv(pd.ray_weights()),
                svv(pd.ray_area_vectors()),
                s(pd.volume()),
            ))
        })
    }

    /// The Colin de Verdière matrix and its certified inertia (see the Python wrapper).
    #[allow(clippy::type_complexity)]
    #[pyo3(signature = (inertia = true))]
    fn cdv_matrix(
        &self,
        inertia: bool,
    ) -> PyResult<(
        usize,
        Vec<(usize, usize)>,
        Vec<(usize, usize, String)>,
        Option<(usize, usize, usize, &'static str, bool)>,
        Vec<(&'static str, bool)>,
    )> {
        guard(|| {
            let file = &self.parsed.file;
            let m = self.p.cdv_matrix().map_err(|e| match e {
                e @ CdvError::TooLarge { .. } => {
                    format!("{file}: {e}; raise the limit with --max-facets-at-vertex N")
                }
                e @ CdvError::TooManySimplices { .. } => {
                    format!("{file}: {e}; raise the limit with --max-simplices N")
                }
                e => format!("{file}: {e}"),
            })?;
            let checks = m.checks();
            let check_list = vec![
                ("symmetric", checks.symmetric.is_ok()),
                ("edge_pattern", checks.edge_pattern.is_ok()),
                ("mv_zero", checks.mv_zero.is_ok()),
                ("row_sums", checks.row_sums.is_ok()),
                ("total", checks.total.is_ok()),
            ];
            let mut entries = Vec::new();
            for (i, row) in m.rows().into_iter().enumerate() {
                for (j, v) in row {
                    entries.push((i, j, s(&v)));
                }
            }
            let cert = match (inertia, m.symmetric_matrix()) {
                (true, Ok(sym)) => {
                    let c = m
                        .certified_inertia_within(
                            InertiaMethod::Auto,
                            &polardual::cdv::InertiaLimits::default(),
                        )
                        .map_err(|e| format!("{file}: {e}"))?;
                    let verified = c.verify(&sym, self.p.vertices()).is_ok();
                    let i = c.inertia();
                    Some((i.positive, i.zero, i.negative, c.method(), verified))
                }
                _ => None,
            };
            Ok((m.n(), m.edges.clone(), entries, cert, check_list))
        })
    }

    /// The report of the oracle on another implementation's values, as JSON and text.
    #[pyo3(signature = (points, values, tol, relative = false, weights = false, extend = false))]
    #[allow(clippy::too_many_arguments)]
    fn check(
        &self,
        py: Python<'_>,
        points: PointsArg<'_>,
        values: PyReadonlyArray2<'_, f64>,
        tol: f64,
        relative: bool,
        weights: bool,
        extend: bool,
    ) -> PyResult<(String, String, bool)> {
        let d = self.p.dim();
        let pts = guard(|| points.exact(d))?;
        let vals = values.as_array();
        let m = self.order.vertices().len();
        if vals.nrows() != pts.len() {
            return Err(PyValueError::new_err(format!(
                "values: {} rows for {} points",
                vals.nrows(),
                pts.len()
            )));
        }
        if vals.ncols() != m {
            return Err(PyValueError::new_err(format!(
                "values: each row has {} values, expected {m} (one per vertex row)",
                vals.ncols()
            )));
        }
        if !(tol.is_finite() && tol >= 0.0) {
            return Err(PyValueError::new_err(format!(
                "tol: {tol} is not a finite number >= 0"
            )));
        }
        let given: Vec<f64> = vals.iter().copied().collect();
        py.allow_threads(|| {
            guard(|| {
                let eval = self.eval()?;
                let opts = oracle::Options {
                    tol,
                    relative,
                    weights,
                    extend,
                };
                let wopts = Options {
                    gradient: false,
                    extend,
                };
                let base = Judge::new(opts);
                let judges: Vec<Result<Judge, String>> = pts
                    .par_chunks(CHUNK)
                    .zip(given.par_chunks(CHUNK * m.max(1)))
                    .enumerate()
                    .map(|(k, (xs, gs))| {
                        let first = k * CHUNK;
                        let mut judge = base.fresh_at(first as u64);
                        for (i, (x, g)) in xs.iter().zip(gs.chunks(m.max(1))).enumerate() {
                            let origin = format!("points[{}]", first + i);
                            let c = eval.coordinates(x, &wopts).map_err(|e| {
                                self.parsed.coord_error_message(&origin, &e, &self.order)
                            })?;
                            let r = self.order.report(&c);
                            let given = g
                                .iter()
                                .map(|&v| {
                                    Rational::from_f64(v).ok_or_else(|| {
                                        format!("values[{}]: {v} is not a finite number", first + i)
                                    })
                                })
                                .collect::<Result<Vec<_>, _>>()?;
                            let sum = r.weights.iter().fold(Rational::zero(), |acc, w| acc.add(w));
                            let weight_sum = if c.location
                                == polardual::coordinates::Location::Interior
                                || c.location == polardual::coordinates::Location::Exterior
                            {
                                sum
                            } else {
                                Rational::zero()
                            };
                            judge
                                .add_sample(&Sample {
                                    x,
                                    expected: &r.coordinates,
                                    given: &given,
                                    vertex_entries: Some(m),
                                    weight_sum: Some(&weight_sum),
                                    location: Some(c.location),
                                    lines: None,
                                })
                                .map_err(|e| format!("values: {e}"))?;
                        }
                        Ok(judge)
                    })
                    .collect();
                let mut judge = base;
                for j in judges {
                    judge.merge(j?);
                }
                let report = judge.report();
                Ok((
                    report.to_json().to_string(),
                    report.to_text(),
                    report.passed(),
                ))
            })
        })
    }

    /// Writes a golden file (the format of `polardual golden`) for `points` to `path`.
    #[pyo3(signature = (points, path, gradient = false, extend = false, notes = Vec::new()))]
    fn golden(
        &self,
        points: PointsArg<'_>,
        path: String,
        gradient: bool,
        extend: bool,
        notes: Vec<String>,
    ) -> PyResult<usize> {
        guard(|| {
            let pts = points.exact(self.p.dim())?;
            let eval = self.eval()?;
            let opts = GoldenOptions { extend, gradient };
            let gps = pts
                .iter()
                .enumerate()
                .map(|(i, x)| {
                    golden_point(eval, &self.order, x, &opts).map_err(|e| {
                        self.parsed
                            .coord_error_message(&format!("points[{i}]"), &e, &self.order)
                    })
                })
                .collect::<Result<Vec<_>, _>>()?;
            let g = Golden {
                polardual: format!("{} (python)", env!("CARGO_PKG_VERSION")),
                provenance: Provenance {
                    input: self.parsed.file.clone(),
                    points: "<python>".to_string(),
                    notes,
                },
                polytope: golden_polytope(&self.p, &self.order, &self.parsed.rows),
                options: opts,
                points: gps,
            };
            let text = write_golden(&g);
            io::write_atomic(Path::new(&path), &[], false, |w| {
                w.write_all(text.as_bytes())
            })
            .map_err(|e| e.to_string())?;
            Ok(g.points.len())
        })
    }
}

/// Reads a polytope file (cdd `.ine`/`.ext`, `.off`, `.json`), as `polardual` FILE does.
#[pyfunction]
fn read(path: String) -> PyResult<NativePolytope> {
    guard(|| {
        let parsed = io::read_file::<Rational>(Path::new(&path)).map_err(|e| e.to_string())?;
        NativePolytope::new(parsed)
    })
}

/// A polytope from rows given as number texts: `kind` `"V"` (points, then rays) or `"H"`
/// (rows `[b, a1, …, ad]` meaning `a·y ≤ b`). Rows are numbered from 1 in messages, as the
/// lines of a file named `<vertices>` / `<inequalities>`.
#[pyfunction]
#[pyo3(signature = (kind, rows, rays = Vec::new()))]
fn from_rows(kind: &str, rows: TextRows, rays: TextRows) -> PyResult<NativePolytope> {
    guard(|| {
        let (file, parsed_rows) = match kind {
            "V" => {
                let what = "<vertices>";
                let mut g = Vec::new();
                for (i, r) in rows.iter().enumerate() {
                    g.push(Generator::Point(parse_vec(what, i + 1, r)?));
                }
                for (i, r) in rays.iter().enumerate() {
                    g.push(Generator::Ray(parse_vec(what, rows.len() + i + 1, r)?));
                }
                (what, Rows::Generators(g))
            }
            "H" => {
                let what = "<inequalities>";
                let mut h = Vec::new();
                for (i, r) in rows.iter().enumerate() {
                    let v = parse_vec(what, i + 1, r)?;
                    let Some((b, a)) = v.split_first() else {
                        return Err(format!("{what}:{}: an empty row", i + 1));
                    };
                    h.push(Inequality {
                        a: a.to_vec(),
                        b: b.clone(),
                    });
                }
                (what, Rows::Inequalities(h))
            }
            other => return Err(format!("kind {other:?}: expected \"V\" or \"H\"")),
        };
        let n = rows.len() + rays.len();
        let dim = match &parsed_rows {
            Rows::Generators(g) => g.first().map_or(0, |r| match r {
                Generator::Point(v) | Generator::Ray(v) => v.len(),
            }),
            Rows::Inequalities(h) => h.first().map_or(0, |r| r.a.len()),
        };
        let parsed = Parsed {
            file: file.to_string(),
            dim,
            rows: parsed_rows,
            lines: (1..=n).collect(),
            linearity: Vec::new(),
        };
        NativePolytope::new(parsed)
    })
}

/// A pointed cone with apex 0.
#[pyclass(frozen, module = "polardual._polardual")]
struct NativeCone {
    cone: Cone<Rational>,
}

#[pymethods]
impl NativeCone {
    /// The cone spanned by `rays` (number texts).
    #[staticmethod]
    fn from_rays(rays: TextRows) -> PyResult<NativeCone> {
        guard(|| {
            let what = "<rays>";
            let rows = rays
                .iter()
                .enumerate()
                .map(|(i, r)| parse_vec(what, i + 1, r))
                .collect::<Result<Vec<_>, _>>()?;
            let parsed = Parsed {
                file: what.to_string(),
                dim: rows.first().map_or(0, Vec::len),
                rows: Rows::Generators(rows.iter().cloned().map(Generator::Ray).collect()),
                lines: (1..=rows.len()).collect(),
                linearity: Vec::new(),
            };
            let at = |row: usize| format!("{what}:{}", row + 1);
            let cone = Cone::from_rays(&rows).map_err(|e| match e {
                ConeError::Polytope(e) => parsed.polytope_error_message(&e),
                e @ (ConeError::PointRow { row } | ConeError::NotThroughOrigin { row, .. }) => {
                    format!("{}: {e}", at(row))
                }
                e => format!("{what}: {e}"),
            })?;
            Ok(NativeCone { cone })
        })
    }

    /// The dimension.
    #[getter]
    fn dim(&self) -> usize {
        self.cone.dim()
    }

    /// The rays as given.
    fn rays(&self) -> TextRows {
        svv(self.cone.rays())
    }

    /// `(location, mu, omega, face)` with `Σ mu_j r_j = omega · v` (eqs. (4)–(6)).
    #[allow(clippy::type_complexity)]
    fn vector_coordinates(
        &self,
        v: Vec<String>,
    ) -> PyResult<(&'static str, Vec<String>, String, Vec<usize>)> {
        guard(|| {
            let d = self.cone.dim();
            let v = parse_entries("vector", &v)?;
            if v.len() != d {
                return Err(format!(
                    "vector: the vector has {} coordinates, expected {d} (the dimension of the cone)",
                    v.len()
                ));
            }
            let vc = self
                .cone
                .vector_coordinates(&v)
                .map_err(|e| format!("<rays>: vector: {e}"))?;
            Ok((vc.location.name(), sv(&vc.mu), s(&vc.omega), vc.face))
        })
    }
}

/// Judges `values` against a golden file's exact coordinates: `(json, text, passed)`.
#[pyfunction]
#[pyo3(signature = (path, values, tol, relative = false))]
fn check_golden(
    py: Python<'_>,
    path: String,
    values: PyReadonlyArray2<'_, f64>,
    tol: f64,
    relative: bool,
) -> PyResult<(String, String, bool)> {
    let vals = values.as_array();
    let (rows, cols) = vals.dim();
    let given: Vec<f64> = vals.iter().copied().collect();
    if !(tol.is_finite() && tol >= 0.0) {
        return Err(PyValueError::new_err(format!(
            "tol: {tol} is not a finite number >= 0"
        )));
    }
    py.allow_threads(|| {
        guard(|| {
            let gf = read_golden_file(Path::new(&path), io::ReadLimits::default().max_file_bytes)
                .map_err(|e| e.to_string())?;
            let points = &gf.golden.points;
            if rows != points.len() {
                return Err(format!(
                    "values: {rows} rows for the {} points of {path}",
                    points.len()
                ));
            }
            let m = gf.golden.polytope.vertices.len();
            if cols != m {
                return Err(format!(
                    "values: each row has {cols} values, expected {m} (one per vertex row of {path})"
                ));
            }
            let mut judge = Judge::new(oracle::Options {
                tol,
                relative,
                weights: false,
                extend: gf.golden.options.extend,
            });
            for (i, (gp, g)) in points.iter().zip(given.chunks(m.max(1))).enumerate() {
                let g = g
                    .iter()
                    .map(|&v| {
                        Rational::from_f64(v)
                            .ok_or_else(|| format!("values[{i}]: {v} is not a finite number"))
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                judge
                    .add_sample(&Sample {
                        x: &gp.x,
                        expected: &gp.coordinates,
                        given: &g,
                        vertex_entries: Some(m),
                        weight_sum: None,
                        location: Some(gp.location),
                        lines: gf.point_lines.get(i).map(|&l| (l, i + 1)),
                    })
                    .map_err(|e| format!("values: {e}"))?;
            }
            let report = judge.report();
            Ok((report.to_json().to_string(), report.to_text(), report.passed()))
        })
    })
}

/// Panics inside [`guard`]: the test that no panic crosses the FFI boundary.
#[pyfunction]
fn _panic_for_test() -> PyResult<()> {
    guard(|| -> Result<(), String> { panic!("a deliberate panic for the tests") })
}

/// The native module.
#[pymodule]
fn _polardual(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<NativePolytope>()?;
    m.add_class::<NativeCone>()?;
    m.add_function(wrap_pyfunction!(read, m)?)?;
    m.add_function(wrap_pyfunction!(from_rows, m)?)?;
    m.add_function(wrap_pyfunction!(check_golden, m)?)?;
    m.add_function(wrap_pyfunction!(_panic_for_test, m)?)?;
    m.add("DEFAULT_TOL", oracle::DEFAULT_TOL)?;
    m.add("VERSION", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
