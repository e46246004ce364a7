//! `coords FILE (--at X | --points PTS) [--gradient] [--f64] [--extend] [--json]`:
//! Wachspress coordinates, streamed over a point file.

use super::common::*;
use indicatif::{ProgressBar, ProgressStyle};
use polardual::coordinates::{CoordError, Coordinates, Options};
use polardual::io::interval;
use polardual::io::points::RawRow;
use polardual::io::report::{self, CoordsFormat};
use polardual::io::{InputOrder, Parsed, PointReader, PointsError};
use polardual::wachspress::Ratio128;
use polardual::{Interval, Rational};
use std::io::{BufWriter, IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// The arguments of `coords`.
pub(crate) struct CoordsArgs {
    pub(crate) file: PathBuf,
    pub(crate) at: Option<String>,
    pub(crate) points: Option<PathBuf>,
    pub(crate) opts: Options,
    pub(crate) float: bool,
    pub(crate) json: bool,
    pub(crate) max_simplices: usize,
    /// `--threads N` (`None`: one per core).
    pub(crate) threads: Option<usize>,
    /// `--shard k/n`.
    pub(crate) shard: Option<Shard>,
    /// `--interval[=MODE]`.
    pub(crate) interval: Option<IntervalMode>,
}

/// `coords --interval[=MODE]`: certified enclosures.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum IntervalMode {
    /// The enclosures of the interval evaluation, however wide (`--interval`).
    Plain,
    /// Points whose enclosure is not useful (`Coordinates::is_useful`) evaluated exactly.
    ExactFallback,
}

/// Where a point came from, for error messages: `--at` or `PTS:LINE`.
pub(crate) fn point_origin(pts: Option<(&str, usize)>) -> String {
    match pts {
        Some((file, line)) => format!("{file}:{line}"),
        None => "--at".to_string(),
    }
}

/// The buffered standard output of `coords`, remembering the first write error.
pub(crate) struct Sink {
    out: BufWriter<std::io::Stdout>,
    error: Option<std::io::Error>,
}

impl Sink {
    /// Bytes below which a piece of output is gathered in the buffer: the header, the
    /// footer, a single point. A chunk of the batch (longer) goes to standard output in
    /// one write, without a copy into the buffer first: that copy is the whole output
    /// once more (91 MB for 1 000 000 pentagon points; `memmove` 4.7 % → 4.2 % of a
    /// one-thread `perf` profile), made under the pipeline's writing lock.
    const GATHER: usize = 1 << 13;

    fn new() -> Self {
        Sink {
            out: BufWriter::with_capacity(Self::GATHER, std::io::stdout()),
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

/// `coords FILE (--at X | --points PTS) [--gradient] [--f64] [--extend] [--json]`.
pub(crate) fn coords(a: &CoordsArgs) -> ExitCode {
    let Loaded {
        parsed,
        p: _,
        order,
        eval,
    } = match load_wachspress(&a.file, a.max_simplices) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let f = CoordsFormat {
        json: a.json,
        gradient: a.opts.gradient,
    };
    let with_rays = !order.rays().is_empty();
    if let Some(mode) = a.interval {
        let header =
            report::coords_header::<f64>(f, parsed.dim, &order) + interval::coords_interval_note(f);
        let entry = |x: &[Rational], (c, exact): &(Coordinates<Interval>, bool)| {
            let r = order.report(c);
            interval::coords_interval_entry(f, x, c.location, &r, with_rays, c.max_width(), *exact)
        };
        return match mode {
            IntervalMode::Plain => coords_run(a, &parsed, &order, &header, &entry, &|x| {
                eval.coordinates_interval(x, &a.opts).map(|c| (c, false))
            }),
            IntervalMode::ExactFallback => coords_run(a, &parsed, &order, &header, &entry, &|x| {
                eval.coordinates_interval_or_exact(x, &a.opts)
            }),
        };
    }
    if a.float {
        coords_run(
            a,
            &parsed,
            &order,
            &report::coords_header::<f64>(f, parsed.dim, &order),
            &|x, c: &Coordinates<f64>| {
                report::coords_entry(f, x, c.location, &order.report(c), with_rays)
            },
            &|x| eval.coordinates_f64(x, &a.opts),
        )
    } else if !a.json && !a.opts.gradient && !with_rays {
        // text: interior points straight from machine integers when they fit
        // (`Wachspress::coordinates_ratios`, then the fixed-width `coordinates_fixed`),
        // every other point as below (the same text)
        let slots = order.by_vertex(
            &(0..order.vertices().len()).map(Some).collect::<Vec<_>>(),
            &None,
        );
        coords_run(
            a,
            &parsed,
            &order,
            &report::coords_header::<Rational>(f, parsed.dim, &order),
            &|x, c: &ExactText| match c {
                ExactText::Ratios(r) => {
                    report::coords_ratio_entry(&order.by_vertex(r, &Ratio128::ZERO))
                }
                ExactText::Fixed(r) => polardual::io::print::coords_fixed_entry(r, &slots),
                ExactText::Full(c) => {
                    report::coords_entry(f, x, c.location, &order.report(c), with_rays)
                }
            },
            &|x| {
                // both routes give the same numbers in lowest terms, so the order only
                // decides the cost. After a point that needed more than two limbs the
                // fixed-width route goes first (the u128 route would decline) until it
                // answers a point in two limbs; after a point in two limbs that the u128
                // route declined all the same (slacks of 2^16 and more: points with large
                // denominators) it goes first for the next FIXED_RUN points, then the u128
                // route is tried again
                let run = FIXED_FIRST.get();
                if run > 0 {
                    if let Some(r) = eval.coordinates_fixed(x) {
                        FIXED_FIRST.set(match run {
                            UNTIL_NARROW if r.width() <= 2 => 0,
                            UNTIL_NARROW => UNTIL_NARROW,
                            n => n - 1,
                        });
                        return Ok(ExactText::Fixed(r));
                    }
                }
                match eval.coordinates_ratios(x) {
                    Some(r) => {
                        FIXED_FIRST.set(0);
                        Ok(ExactText::Ratios(r))
                    }
                    None => match eval.coordinates_fixed(x) {
                        Some(r) => {
                            FIXED_FIRST.set(if r.width() > 2 {
                                UNTIL_NARROW
                            } else {
                                FIXED_RUN
                            });
                            Ok(ExactText::Fixed(r))
                        }
                        None => eval.coordinates(x, &a.opts).map(ExactText::Full),
                    },
                }
            },
        )
    } else {
        coords_run(
            a,
            &parsed,
            &order,
            &report::coords_header::<Rational>(f, parsed.dim, &order),
            &|x, c: &Coordinates<Rational>| {
                report::coords_entry(f, x, c.location, &order.report(c), with_rays)
            },
            &|x| eval.coordinates(x, &a.opts),
        )
    }
}

thread_local! {
    /// Per pool thread: how many more points `coords`' text route evaluates by the
    /// fixed-width route before the `u128` one: 0 (the `u128` route first), a count (set to
    /// [`FIXED_RUN`] after a point in two limbs that the `u128` route declined), or
    /// [`UNTIL_NARROW`] (after a point that needed more than two limbs).
    static FIXED_FIRST: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
}

/// The points the fixed-width route goes first after a point in two limbs that the `u128`
/// route declined (then the `u128` route is tried once more: a batch whose points all
/// have slacks of `2^16` and more pays its refusal on one point in 64 instead of every
/// point).
const FIXED_RUN: u32 = 63;

/// [`FIXED_FIRST`]: the fixed-width route first until it answers a point in two limbs.
const UNTIL_NARROW: u32 = u32::MAX;

/// An exact point of `coords` in text form: coordinates of machine integers (interior,
/// small data) or the full result.
enum ExactText {
    Ratios(Vec<Ratio128>),
    Fixed(polardual::wide::WideRatios),
    Full(Coordinates<Rational>),
}

/// The points of `coords`, one at a time (streamed for `--points`): `header` before the
/// first point, `entry` prints one evaluated point (without separator).
#[allow(clippy::type_complexity)]
pub(crate) fn coords_run<R>(
    a: &CoordsArgs,
    parsed: &Parsed<Rational>,
    order: &InputOrder<Rational>,
    header: &str,
    entry: &(dyn Fn(&[Rational], &R) -> String + Sync),
    evaluate: &(dyn Fn(&[Rational]) -> Result<R, CoordError> + Sync),
) -> ExitCode {
    let d = parsed.dim;
    // Input errors found before any output are reported without printing anything.
    let single = match &a.at {
        Some(text) => match parse_point("--at", "point", text, d, "polytope") {
            Ok(x) => Some(x),
            Err(code) => return code,
        },
        None => None,
    };
    let mut sink = Sink::new();
    let f = CoordsFormat {
        json: a.json,
        gradient: a.opts.gradient,
    };
    let mut first = true;
    // Prints one evaluated point; `false` once output fails (e.g. a closed pipe).
    let mut print = |sink: &mut Sink, x: &[Rational], c: &R| {
        let body = entry(x, c);
        let sep = report::coords_separator(f, first);
        first = false;
        sink.put(sep) && sink.put(&body)
    };
    let footer = report::coords_footer(f);
    if single.is_some() && a.shard.is_some() {
        return usage_error("--shard slices a point file: it needs --points PTS, not --at X");
    }
    if let Some(x) = single {
        let c = match evaluate(&x) {
            Ok(c) => c,
            Err(e) => return usage_error(&parsed.coord_error_message("--at", &e, order)),
        };
        sink.put(header);
        print(&mut sink, &x, &c);
        sink.put(footer);
        return sink.finish(ExitCode::SUCCESS);
    }
    let Some(pts) = &a.points else {
        return usage_error("coords needs --at X or --points PTS");
    };
    let pool = match thread_pool(a.threads) {
        Ok(p) => p,
        Err(code) => return code,
    };
    // the slice of the rows of PTS to evaluate: all, or the shard's (counted first)
    let (lo, hi, last) = match a.shard {
        None => (0, u64::MAX, true),
        Some(shard) => match count_rows(pts, d, "") {
            Ok(rows) => {
                let r = shard.range(rows);
                (r.start, r.end, shard.is_last())
            }
            Err(code) => return code,
        },
    };
    let (name, src) = match open_stream_send(pts) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let bar = progress_bar(pts);
    let mut reader = PointReader::<_, Rational>::new(&name, src, Some(d));
    let parser = reader.row_parser();
    // read: the next chunk of rows of the slice, cut but not parsed (a read error ends the
    // input); the rows before a shard's slice were read by `count_rows` already
    let mut index: u64 = 0;
    // buffers handed back after use (a chunk's cut rows by its worker, its printed text
    // by the writer) and reused by later chunks: no buffer grows again or is freed on
    // another thread than the one that made it while the batch runs
    let spare = Spare::new(pool.current_num_threads());
    // rows per chunk: few at first, then as many as make about `CHUNK_OUT_BYTES` of output
    // at the rows' printed size so far (a chunk of 512 points of a 100-gon prints 26 MB:
    // with the chunks in flight, memory would grow with the output's width)
    let rows_target = std::sync::atomic::AtomicUsize::new(FIRST_CHUNK_ROWS);
    let read = |chunk: &mut Cut| {
        let want = rows_target.load(std::sync::atomic::Ordering::Relaxed);
        if let Some((text, rows)) = spare.take(|l| &l.cuts, spare.me()) {
            (chunk.text, chunk.rows) = (text, rows);
        }
        while chunk.rows.len() < want && chunk.text.len() < CHUNK_BYTES && index < hi {
            match reader.next_raw(&mut chunk.text) {
                None => return false,
                Some(Err(e)) => {
                    chunk.error = Some(e);
                    return false;
                }
                Some(Ok(row)) => {
                    if index >= lo {
                        chunk.rows.push((index, row));
                    } else {
                        chunk.text.clear();
                    }
                    index += 1;
                }
            }
        }
        bar.set_position(reader.bytes_read());
        bar.set_message(format!("{index} points"));
        index < hi
    };
    // work: a chunk's rows parsed, evaluated and printed into one text (chunks run in
    // parallel); the header goes before row 0 of PTS
    let work = |chunk: Cut| -> Printed {
        let me = spare.me();
        let mut out = Printed {
            first: false,
            text: spare.take(|l| &l.texts, me).unwrap_or_default(),
            owner: me,
            rows: 0,
            stop: None,
        };
        let Cut {
            mut text,
            mut rows,
            error,
        } = chunk;
        for (i, row) in rows.drain(..) {
            let pt = match parser.parse(row, &text) {
                Ok(pt) => pt,
                Err(e) => {
                    out.stop = Some((e.line, e.to_string()));
                    return out;
                }
            };
            match evaluate(&pt.coords) {
                Ok(c) => {
                    if i == 0 {
                        out.first = true;
                        out.text.push_str(header);
                    }
                    out.text.push_str(report::coords_separator(f, i == 0));
                    out.text.push_str(&entry(&pt.coords, &c));
                    out.rows += 1;
                }
                Err(e) => {
                    let origin = point_origin(Some((&name, pt.line)));
                    let msg = parsed.coord_error_message(&origin, &e, order);
                    out.stop = Some((Some(pt.line), msg));
                    return out;
                }
            }
        }
        if let Some(e) = error {
            out.stop = Some((e.line, e.to_string()));
        }
        if out.rows > 0 {
            let per_row = (out.text.len() / out.rows as usize).max(1);
            rows_target.store(
                (CHUNK_OUT_BYTES / per_row).clamp(1, CHUNK),
                std::sync::atomic::Ordering::Relaxed,
            );
        }
        text.clear();
        spare.give(|l| &l.cuts, me, (text, rows));
        out
    };
    // write: in input order; the first error (of the earliest point) ends the output
    // the header went out with row 0 (in this shard or an earlier one)
    let mut started = lo > 0;
    let mut written = lo;
    let mut failed: Option<String> = None;
    let write = |mut p: Printed| {
        started |= p.first;
        if !p.text.is_empty() && !sink.put(&p.text) {
            return false;
        }
        p.text.clear();
        spare.give(|l| &l.texts, p.owner, std::mem::take(&mut p.text));
        written += p.rows;
        if let Some((line, msg)) = p.stop {
            if started {
                sink.put(&report::coords_incomplete(f, written, line, &msg));
            }
            failed = Some(msg);
            return false;
        }
        true
    };
    pipeline(&pool, read, work, write);
    bar.finish_and_clear();
    if let Some(msg) = failed {
        return sink.finish(usage_error(&msg));
    }
    if last {
        sink.put(footer);
    }
    sink.finish(ExitCode::SUCCESS)
}

/// Rows of `coords --points`' first chunks, before a chunk's printed size is known.
const FIRST_CHUNK_ROWS: usize = 16;

/// The printed bytes a chunk of `coords --points` aims at: its rows are at most [`CHUNK`]
/// and at least one, as many as print about this much at the size of the last chunk's
/// rows, so the output held in flight stays `O(CHUNK_OUT_BYTES · chunks in flight)`
/// however wide the numbers are.
const CHUNK_OUT_BYTES: usize = 1 << 20;

/// A chunk of PTS as the reading stage cuts it: the rows' text, the rows (0-based index
/// in PTS, the row cut), and the read error that ends the input after them.
#[derive(Default)]
struct Cut {
    text: Vec<u8>,
    rows: Vec<(u64, RawRow<Rational>)>,
    error: Option<PointsError>,
}

impl Chunk for Cut {
    fn is_empty(&self) -> bool {
        self.rows.is_empty() && self.error.is_none()
    }
}

/// The buffers of a [`Cut`]: its text and its row list.
type CutBuffers = (Vec<u8>, Vec<(u64, RawRow<Rational>)>);

/// The buffers of the `coords --points` pipeline kept for reuse: the cut rows' text and
/// row list of a chunk, and a chunk's printed text, in one list per thread of the pool
/// (each list at most [`Spare::KEEP`]).
///
/// A thread takes from its own lists first, and a buffer goes back to the list of the
/// thread that filled it (a printed text written by another thread too), so that a
/// buffer's memory is mostly reused by the core that has it in its cache; with one shared
/// list, a thread could take the buffers that the other had just filled (a chunk's output
/// text, cut rows and their text: about 80 KB for 512 pentagon points). Only when its own
/// list is empty does a thread take another's, so a buffer is still made only when every
/// buffer made so far is in use: as many as the chunks in flight at most, as with one list.
struct Spare {
    threads: Vec<SpareLists>,
}

/// The spare buffers of one thread ([`Spare`]).
#[derive(Default)]
struct SpareLists {
    cuts: std::sync::Mutex<Vec<CutBuffers>>,
    texts: std::sync::Mutex<Vec<String>>,
}

impl Spare {
    /// Buffers kept per list: more than the chunks a thread has alive at once.
    const KEEP: usize = 4 * IN_FLIGHT_PER_THREAD;

    /// Lists for the `threads` threads of a pool.
    fn new(threads: usize) -> Self {
        Spare {
            threads: (0..threads.max(1)).map(|_| SpareLists::default()).collect(),
        }
    }

    /// The calling thread's place: its index in the pool (0 for the calling thread of a
    /// one-thread pipeline, which runs outside the pool).
    fn me(&self) -> usize {
        rayon::current_thread_index().map_or(0, |i| i % self.threads.len())
    }

    fn take<T>(
        &self,
        list: impl Fn(&SpareLists) -> &std::sync::Mutex<Vec<T>>,
        thread: usize,
    ) -> Option<T> {
        let n = self.threads.len();
        (0..n).find_map(|k| list(&self.threads[(thread + k) % n]).lock().ok()?.pop())
    }

    fn give<T>(
        &self,
        list: impl Fn(&SpareLists) -> &std::sync::Mutex<Vec<T>>,
        thread: usize,
        item: T,
    ) {
        if let Ok(mut l) = list(&self.threads[thread]).lock() {
            if l.len() < Self::KEEP {
                l.push(item);
            }
        }
    }
}

/// A chunk of `coords --points` evaluated, ready to write.
struct Printed {
    /// Whether it starts with row 0 of PTS (and the header before it).
    first: bool,
    /// Its points printed, each with the separator before it.
    text: String,
    /// The thread that printed it ([`Spare::me`]), whose list its buffer goes back to.
    owner: usize,
    /// The number of points in `text`.
    rows: u64,
    /// An unreadable row or a point that cannot be evaluated after them: the output stops
    /// here (the line, the message).
    stop: Option<(Option<usize>, String)>,
}

/// A progress bar over the bytes of PTS on a terminal; hidden otherwise.
pub(crate) fn progress_bar(pts: &Path) -> ProgressBar {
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
