//! `coords FILE (--at X | --points PTS) [--gradient] [--f64] [--extend] [--json]`:
//! Wachspress coordinates, streamed over a point file.

use super::common::*;
use indicatif::{ProgressBar, ProgressStyle};
use polardual::io::{InputOrder, Parsed, PointReader, Reported};
use polardual::wachspress::{CoordError, Coordinates, Location, Options};
use polardual::Rational;
use serde_json::Value;
use std::io::{BufRead, BufWriter, IsTerminal, Write};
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
}

/// Where a point came from, for error messages: `--at` or `PTS:LINE`.
pub(crate) fn point_origin(pts: Option<(&str, usize)>) -> String {
    match pts {
        Some((file, line)) => format!("{file}:{line}"),
        None => "--at".to_string(),
    }
}

/// The `error:` text of a coordinate error at a point; for an H-representation the violated
/// facet is also named by its line in FILE.
pub(crate) fn coord_error_message(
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
pub(crate) struct Sink {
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
pub(crate) fn coords_header<T: Print>(
    a: &CoordsArgs,
    d: usize,
    order: &InputOrder<Rational>,
) -> String {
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
            s.push_str(
                ", then `rays` and one coefficient per input ray row (sum of coordinate times vertex plus coefficient times ray = the point)",
            );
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
pub(crate) fn coords_entry<T: Print>(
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
            s.push_str(&format!(
                ", \"ray_weights\": {}, \"ray_coordinates\": {}",
                json_vec(&r.ray_weights),
                json_vec(&r.ray_coordinates)
            ));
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
            s.push_str(&format!(" rays {}", text_vec(&r.ray_coordinates, " ")));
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
pub(crate) fn coords(a: &CoordsArgs) -> ExitCode {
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
pub(crate) fn coords_run<T: Print>(
    a: &CoordsArgs,
    parsed: &Parsed<Rational>,
    order: &InputOrder<Rational>,
    evaluate: &dyn Fn(&[Rational]) -> Result<Coordinates<T>, CoordError>,
) -> ExitCode {
    let d = parsed.dim;
    let with_rays = !order.rays().is_empty();
    // Input errors found before any output are reported without printing anything.
    let single = match &a.at {
        Some(text) => match parse_point("--at", "point", text, d, "polytope") {
            Ok(x) => Some(x),
            Err(code) => return code,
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
pub(crate) fn incomplete_marker(json: bool, n: u64, line: Option<usize>, msg: &str) -> String {
    if json {
        let obj = serde_json::json!({ "points_written": n, "line": line, "error": msg });
        format!("\n  ],\n  \"incomplete\": {obj}\n}}\n")
    } else {
        let at = line.map_or_else(String::new, |l| format!(" at line {l} of the points"));
        format!("# incomplete: output stopped{at} ({n} points written above): {msg}\n")
    }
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
