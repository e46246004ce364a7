//! What every command shares: reading FILE with the command line's limits, the one
//! `error:` line, writing to standard output, and a progress bar on a terminal.

use polardual::io::{self, InputOrder, Kind, Parsed};
use polardual::wachspress::Wachspress;
use polardual::{Polytope, Rational};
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
        Err(e) => Err(usage_error(&parsed.polytope_error_message(&e))),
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

/// `--shard k/n` of the batch commands: the `k`-th (1-based) of `n` equal contiguous
/// slices of the rows of the point file (of the corpus cases for `verify`).
///
/// Of `R` rows, shard `k` holds the 0-based rows `⌊(k−1)·R/n⌋ ≤ i < ⌊k·R/n⌋`: the slices
/// are consecutive, cover every row once, and differ in size by at most one (with `n > R`
/// some are empty).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Shard {
    /// 1-based index of the slice.
    pub(crate) k: u64,
    /// Number of slices.
    pub(crate) n: u64,
}

impl Shard {
    /// The 0-based rows `[lo, hi)` of this shard among `rows` rows.
    pub(crate) fn range(&self, rows: u64) -> std::ops::Range<u64> {
        let at = |j: u64| (u128::from(j) * u128::from(rows) / u128::from(self.n)) as u64;
        at(self.k - 1)..at(self.k)
    }

    /// Whether this is the last slice (the one that ends the file).
    pub(crate) fn is_last(&self) -> bool {
        self.k == self.n
    }
}

/// Parses `--shard k/n` (`1 ≤ k ≤ n`); the message becomes the one `error:` line.
pub(crate) fn parse_shard(text: &str) -> Result<Shard, String> {
    let bad = || format!("'{text}' is not k/n with whole numbers 1 <= k <= n (e.g. 2/8)");
    let (k, n) = text.split_once('/').ok_or_else(bad)?;
    let num = |s: &str| -> Result<u64, String> {
        if s.is_empty() || !s.bytes().all(|b| b.is_ascii_digit()) {
            return Err(bad());
        }
        s.parse::<u64>().map_err(|_| bad())
    };
    let (k, n) = (num(k)?, num(n)?);
    if n == 0 {
        return Err(format!(
            "'{text}': the number of shards n must be at least 1"
        ));
    }
    if k == 0 || k > n {
        return Err(format!(
            "'{text}': the shard k must be between 1 and n = {n} (shards are numbered from 1)"
        ));
    }
    Ok(Shard { k, n })
}

/// Parses `--threads N` (`N ≥ 1`).
pub(crate) fn parse_threads(text: &str) -> Result<usize, String> {
    match text.parse::<usize>() {
        Ok(0) => Err("'0': the number of threads must be at least 1".to_string()),
        Ok(n) if n <= MAX_THREADS => Ok(n),
        Ok(n) => Err(format!(
            "'{n}': at most {MAX_THREADS} threads (one per core is fastest)"
        )),
        Err(_) => Err(format!("'{text}' is not a whole number of threads")),
    }
}

/// The largest `--threads`: a work limit, checked before any thread starts.
pub(crate) const MAX_THREADS: usize = 1024;

/// The thread pool of `--threads N` (`None`: one thread per core); a pool that cannot
/// start is the one `error:` line and status 2.
pub(crate) fn thread_pool(threads: Option<usize>) -> Result<rayon::ThreadPool, ExitCode> {
    let mut b = rayon::ThreadPoolBuilder::new().start_handler(|_| keep_small_blocks());
    if let Some(n) = threads {
        b = b.num_threads(n);
    }
    b.build()
        .map_err(|e| usage_error(&format!("--threads: cannot start the threads: {e}")))
}

/// Holds one block of each small size (16 to 1024 bytes) for the life of the calling
/// thread (each thread of [`thread_pool`] calls it as it starts).
///
/// A batch thread's heap otherwise holds only the temporaries of the point at hand, so
/// each of its allocator pages empties after every point, and mimalloc 2 then retires the
/// page (and later returns it to the OS and faults it in again): measured with `perf` on
/// `coords --points`, 2.0 % of two threads' time in `_mi_page_retire` (0.5 % on one thread,
/// where the main thread's heap also holds the polytope) and 5 times the page faults. One
/// long-lived block per size class keeps a page of that class in use, as on the main
/// thread.
fn keep_small_blocks() {
    thread_local! {
        static KEPT: Vec<Vec<u8>> = (1..=64).map(|k| Vec::with_capacity(16 * k)).collect();
    }
    KEPT.with(|k| std::hint::black_box(k.len()));
}

/// Rows per chunk of the batch pipeline ([`pipeline`]): the unit of work of one thread.
/// At most [`IN_FLIGHT_PER_THREAD`] chunks per thread are alive (at most
/// [`MAX_IN_FLIGHT`], or one per thread beyond), so memory is `O(CHUNK · threads)` rows,
/// never `O(file)`.
pub(crate) const CHUNK: usize = 512;

/// Bytes of row text after which a chunk of cut rows is full even with fewer than
/// [`CHUNK`] rows, so that long rows keep a chunk's memory bounded too.
pub(crate) const CHUNK_BYTES: usize = 1 << 20;

/// A chunk of the batch pipeline ([`pipeline`]): what the reading stage fills.
pub(crate) trait Chunk: Default + Send {
    /// Whether the reading stage put nothing in it (then it is not worked on).
    fn is_empty(&self) -> bool;
}

impl<I: Send> Chunk for Vec<I> {
    fn is_empty(&self) -> bool {
        Vec::is_empty(self)
    }
}

/// Chunks per thread that may be read ahead of the one being written.
///
/// The slack for a thread that is descheduled (or a write that blocks in the kernel)
/// while it holds the next chunk to write: with 4, two threads of `coords --points --f64`
/// on a loaded machine waited for room 180–290 times per 1 000 000 points (voluntary
/// context switches, `perf record -e context-switches`: the wait in [`pipeline`]), with
/// 16 8–22 times, for 0.3–1.3 MB more peak RSS (9.2 → 9.4–10.5 MB). The total is capped
/// at [`MAX_IN_FLIGHT`].
pub(crate) const IN_FLIGHT_PER_THREAD: usize = 16;

/// The most chunks read ahead of the one being written, whatever the number of threads:
/// a chunk's result can be large (512 rows of exact coordinates of a 256-vertex polytope,
/// each of up to thousands of digits), so memory must not grow with 16 × the cores of a
/// big machine; from 8 threads on, this is at most the old bound of 4 per thread.
pub(crate) const MAX_IN_FLIGHT: usize = 32;

/// The bounded pipeline of the batch commands: `read` fills a chunk of at most [`CHUNK`]
/// items (returning whether more may follow), `work` turns one chunk into its result, and
/// `write` consumes the results in input order (returning `false` to stop: an error or a
/// closed output).
///
/// Each of the pool's threads loops: take the next chunk from `read` (one thread at a
/// time), work on it, then put its result in a reorder buffer and `write` every result
/// that is next in input order (one thread at a time; a thread that finds another one
/// writing does not wait for it: the writer takes its result too, and it goes on with the
/// next chunk). No thread waits for the others at a chunk border, and no extra thread
/// competes for the cores; a thread may read ahead
/// by at most [`IN_FLIGHT_PER_THREAD`] chunks per thread of the last one written, so
/// memory stays bounded. On a pool of one thread it is the sequential loop: read a chunk,
/// work, write, next chunk. A panic in `work` stops the others and is raised again.
pub(crate) fn pipeline<C: Chunk, O: Send>(
    pool: &rayon::ThreadPool,
    read: impl FnMut(&mut C) -> bool + Send,
    work: impl Fn(C) -> O + Sync,
    write: impl FnMut(O) -> bool + Send,
) {
    use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
    use std::sync::{Condvar, Mutex, PoisonError};
    let (mut read, mut write) = (read, write);
    let threads = pool.current_num_threads();
    if threads <= 1 {
        loop {
            let mut chunk = C::default();
            let more = read(&mut chunk);
            if !chunk.is_empty() && !write(work(chunk)) {
                return;
            }
            if !more {
                return;
            }
        }
    }
    /// The reading side: the reader, the next chunk's number, whether more may follow.
    struct Source<R> {
        read: R,
        seq: u64,
        more: bool,
    }
    /// The writing side: the writer and the next chunk to write.
    struct Sink<W> {
        write: W,
        next: u64,
    }
    let source = Mutex::new(Source {
        read: &mut read,
        seq: 0,
        more: true,
    });
    let sink = Mutex::new(Sink {
        write: &mut write,
        next: 0,
    });
    // the results waiting for their turn (a lock of its own, held only to insert or take
    // one, so that a thread never waits for another's write)
    let ready = Mutex::new(std::collections::BTreeMap::<u64, O>::new());
    let written = AtomicU64::new(0);
    let room = Condvar::new();
    // threads waiting for room: a writer wakes them only if there are any (a `notify_all`
    // is a system call even with no one waiting, once per chunk written)
    let waiting = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let ahead = (threads * IN_FLIGHT_PER_THREAD).clamp(1, MAX_IN_FLIGHT.max(threads)) as u64;
    let worker = || loop {
        if stop.load(Ordering::Relaxed) {
            return;
        }
        let (seq, chunk) = {
            let mut src = source.lock().unwrap_or_else(PoisonError::into_inner);
            while src.more
                && src.seq - written.load(Ordering::Acquire) >= ahead
                && !stop.load(Ordering::Relaxed)
            {
                // the timeout makes a missed wake-up cost at most a millisecond
                waiting.fetch_add(1, Ordering::SeqCst);
                src = room
                    .wait_timeout(src, std::time::Duration::from_millis(1))
                    .unwrap_or_else(PoisonError::into_inner)
                    .0;
                waiting.fetch_sub(1, Ordering::SeqCst);
            }
            if !src.more || stop.load(Ordering::Relaxed) {
                return;
            }
            let mut chunk = C::default();
            src.more = (src.read)(&mut chunk);
            if chunk.is_empty() {
                continue;
            }
            src.seq += 1;
            (src.seq - 1, chunk)
        };
        let done = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| work(chunk)));
        let o = match done {
            Ok(o) => o,
            Err(panic) => {
                stop.store(true, Ordering::Relaxed);
                room.notify_all();
                std::panic::resume_unwind(panic);
            }
        };
        ready
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .insert(seq, o);
        // whoever holds the sink writes every result that is next, ours included; if
        // another thread holds it, it sees ours before it lets go (it looks again after
        // releasing the sink), so this thread goes on with the next chunk at once
        let mut wrote = false;
        while let Ok(mut out) = sink.try_lock() {
            // after a stop (an error, a closed output) nothing more is written
            while !stop.load(Ordering::Relaxed) {
                let next = out.next;
                let taken = ready
                    .lock()
                    .unwrap_or_else(PoisonError::into_inner)
                    .remove(&next);
                let Some(o) = taken else {
                    break;
                };
                out.next += 1;
                written.store(out.next, Ordering::SeqCst);
                wrote = true;
                if !(out.write)(o) {
                    stop.store(true, Ordering::Relaxed);
                    break;
                }
            }
            let next = out.next;
            drop(out);
            // a result inserted while this thread held the sink, by a thread whose
            // `try_lock` failed, is written now
            let pending = !stop.load(Ordering::Relaxed)
                && ready
                    .lock()
                    .unwrap_or_else(PoisonError::into_inner)
                    .contains_key(&next);
            if !pending {
                break;
            }
        }
        if (wrote || stop.load(Ordering::Relaxed)) && waiting.load(Ordering::SeqCst) > 0 {
            room.notify_all();
        }
    };
    pool.scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|_| worker());
        }
    });
}

/// The chunk judging of `check` and `check --golden`: [`pipeline`] where each chunk is
/// judged by `judge_chunk` with a fresh judge of its own (starting at the chunk's first
/// row, `first`), the judges merged into `judge` in input order; the first error (of the
/// earliest row) stops, and is returned.
pub(crate) fn judge_chunks<C: Chunk>(
    pool: &rayon::ThreadPool,
    judge: &mut polardual::oracle::Judge,
    read: impl FnMut(&mut C) -> bool + Send,
    first: impl Fn(&C) -> u64 + Sync,
    judge_chunk: impl Fn(&mut polardual::oracle::Judge, C) -> Result<(), String> + Sync,
) -> Option<String> {
    let template = judge.fresh_at(0);
    let work = |chunk: C| {
        let mut j = template.fresh_at(first(&chunk));
        let r = judge_chunk(&mut j, chunk);
        (j, r.err())
    };
    let mut failed = None;
    let write = |(j, err): (polardual::oracle::Judge, Option<String>)| {
        judge.merge(j);
        if let Some(msg) = err {
            failed = Some(msg);
            return false;
        }
        true
    };
    pipeline(pool, read, work, write);
    failed
}

/// Opens a file for streaming like [`open_stream`], as a reader that may move to another
/// thread (the batch pipeline reads while the pool evaluates).
pub(crate) fn open_stream_send(path: &Path) -> Result<(String, Box<dyn BufRead + Send>), ExitCode> {
    if path.as_os_str() == "-" {
        return Ok((
            "<stdin>".to_string(),
            Box::new(std::io::BufReader::with_capacity(1 << 16, std::io::stdin())),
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

/// The number of rows of the point file PTS, for `--shard`: a first pass with the same
/// reader (and limits) as the evaluation, so a shard knows its slice before any output.
/// PTS must be a regular file (standard input and pipes cannot be read twice); an
/// unreadable row is its one `error:` line (followed by `suffix`) and status 2, in every
/// shard, before anything is printed.
pub(crate) fn count_rows(path: &Path, dim: usize, suffix: &str) -> Result<u64, ExitCode> {
    let regular = path.as_os_str() != "-" && std::fs::metadata(path).is_ok_and(|m| m.is_file());
    if !regular {
        let name = if path.as_os_str() == "-" {
            "<stdin>".to_string()
        } else {
            path.display().to_string()
        };
        return Err(usage_error(&format!(
            "--shard: {name} is not a regular file: a shard counts the rows of the point file first, which needs a file that can be read twice (save the stream to a file)"
        )));
    }
    let (name, src) = open_stream(path)?;
    let mut rows = 0u64;
    for item in io::PointReader::<_, Rational>::new(&name, src, Some(dim)) {
        if let Err(e) = item {
            return Err(usage_error(&format!("{e}{suffix}")));
        }
        rows += 1;
    }
    Ok(rows)
}
