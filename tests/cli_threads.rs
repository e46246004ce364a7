//! End-to-end tests of `--threads N` and `--shard k/n` (DESIGN.md, "Batch commands";
//! README, "Splitting a batch") for `coords --points`, `check`, `check --golden` and
//! `verify`.
//!
//! Provenance of the expected outputs: `--threads 1` is the sequential run (the pipeline
//! with one thread reads, evaluates and writes each chunk in turn), and it is itself tied to
//! `coords --at`, which evaluates one point without any pipeline; the other thread counts
//! and the concatenated shards must give the same bytes. Where a test needs a number (the
//! index of a planted bad point) the number is the one planted by the test.

mod common;
use common::{assert_one_line_error, run, stderr, stdout, write_temp, CUBE_REDUNDANT_EXT};
use serde_json::Value;
use std::process::Output;

/// The pentagon (0,0), (4,0), (5,3), (2,5), (-1,2) as cdd V-representation.
const PENTAGON: &str =
    "V-representation\nbegin\n5 3 rational\n1 0 0\n1 4 0\n1 5 3\n1 2 5\n1 -1 2\nend\n";

/// Many pipeline chunks (512 rows each), so chunk borders are crossed many times.
const ROWS: usize = 5000;

/// `ROWS` points inside the pentagon (the square [1, 3] × [1, 3] lies inside: each of its
/// corners satisfies the five facet inequalities), on a deterministic pseudo-random grid.
fn inside_points() -> Vec<String> {
    let mut s: u64 = 12345;
    (0..ROWS)
        .map(|_| {
            s = s
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            let a = 100 + (s >> 33) % 201;
            let b = 100 + (s >> 13) % 201;
            format!("{a}/100 {b}/100")
        })
        .collect()
}

fn file_of(lines: &[String]) -> String {
    let mut t = lines.join("\n");
    t.push('\n');
    t
}

fn ok(o: &Output) -> Vec<u8> {
    assert_eq!(o.status.code(), Some(0), "stderr: {}", stderr(o));
    o.stdout.clone()
}

fn with(base: &[&str], extra: &[&str]) -> Output {
    let mut args: Vec<&str> = base.to_vec();
    args.extend_from_slice(extra);
    run(&args)
}

/// Asserts that every thread count gives the bytes, stderr and status of `--threads 1`.
fn same_for_all_threads(base: &[&str]) -> Output {
    let one = with(base, &["--threads", "1"]);
    for t in ["2", "3", "8"] {
        let other = with(base, &["--threads", t]);
        assert_eq!(other.status.code(), one.status.code(), "--threads {t}");
        assert!(other.stdout == one.stdout, "--threads {t}: stdout differs");
        assert_eq!(stderr(&other), stderr(&one), "--threads {t}");
    }
    let default = run(base);
    assert!(
        default.stdout == one.stdout,
        "default threads: stdout differs"
    );
    one
}

/// Asserts that the `n` shards, concatenated in order, are the unsharded output.
fn shards_concatenate(base: &[&str], n: u64) {
    let whole = ok(&run(base));
    let mut cat = Vec::new();
    for k in 1..=n {
        let s = format!("{k}/{n}");
        cat.extend(ok(&with(base, &["--shard", &s, "--threads", "2"])));
    }
    assert!(
        cat == whole,
        "the {n} shards do not concatenate to the whole output"
    );
}

#[test]
fn coords_output_is_byte_identical_for_every_thread_count() {
    let p = write_temp("p.ext", PENTAGON);
    let pts = write_temp("pts.txt", &file_of(&inside_points()));
    for flags in [
        &[][..],
        &["--json"],
        &["--f64"],
        &["--f64", "--json"],
        &["--gradient"],
        &["--gradient", "--json"],
        &["--extend", "--gradient", "--f64"],
    ] {
        let mut base = vec!["coords", p.as_str(), "--points", pts.as_str()];
        base.extend_from_slice(flags);
        let one = same_for_all_threads(&base);
        assert_eq!(one.status.code(), Some(0), "{flags:?}: {}", stderr(&one));
    }
}

#[test]
fn coords_batch_lines_are_the_single_point_lines() {
    // `coords --at X` does not go through the pipeline: its one line is an independent
    // route for the batch's line of the same point
    let p = write_temp("p.ext", PENTAGON);
    let lines = inside_points();
    let pts = write_temp("pts.txt", &file_of(&lines));
    let batch = String::from_utf8(ok(&run(&[
        "coords",
        &p,
        "--points",
        &pts,
        "--threads",
        "2",
    ])))
    .expect("UTF-8");
    let rows: Vec<&str> = batch.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(rows.len(), ROWS);
    for i in [0, 1, 511, 512, 513, 2047, 2048, 4096, ROWS - 1] {
        let at = lines[i].replace(' ', ",");
        let single = stdout(&run(&["coords", &p, "--at", &at]));
        let line = single
            .lines()
            .find(|l| !l.starts_with('#'))
            .expect("a line");
        assert_eq!(rows[i], line, "point {i}");
    }
}

#[test]
fn coords_shards_concatenate_to_the_whole_output() {
    let p = write_temp("p.ext", PENTAGON);
    let pts = write_temp("pts.txt", &file_of(&inside_points()));
    for flags in [&[][..], &["--json"], &["--f64", "--gradient", "--json"]] {
        let mut base = vec!["coords", p.as_str(), "--points", pts.as_str()];
        base.extend_from_slice(flags);
        for n in [1, 2, 3, 7] {
            shards_concatenate(&base, n);
        }
    }
    // more shards than rows: some shards are empty, the concatenation is still whole
    let few = write_temp("few.txt", "1 1\n2 2\n3/2 1\n");
    for flags in [&[][..], &["--json"]] {
        let mut base = vec!["coords", p.as_str(), "--points", few.as_str()];
        base.extend_from_slice(flags);
        shards_concatenate(&base, 5);
    }
    // a polytope with redundant rows and a JSON point file
    let cube = write_temp("cube.ext", CUBE_REDUNDANT_EXT);
    let json_pts = write_temp(
        "pts.json",
        "[[\"1/2\", \"1/3\", \"1/4\"], [0, 0, 0], [1, \"1/2\", 0], [\"1/5\", \"1/5\", \"1/5\"]]",
    );
    shards_concatenate(&["coords", &cube, "--points", &json_pts, "--json"], 3);
}

#[test]
fn the_json_of_shard_one_of_one_is_the_whole_document() {
    let p = write_temp("p.ext", PENTAGON);
    let pts = write_temp("pts.txt", &file_of(&inside_points()));
    let o = run(&["coords", &p, "--points", &pts, "--json", "--shard", "1/1"]);
    let v: Value = serde_json::from_slice(&ok(&o)).expect("JSON");
    assert_eq!(v["points"].as_array().map(Vec::len), Some(ROWS));
}

#[test]
fn the_first_error_is_the_earliest_points_for_every_thread_count() {
    let p = write_temp("p.ext", PENTAGON);
    let mut lines = inside_points();
    // planted: row 3000 is outside (9, 9); row 4500 does not parse; row 100 of the second
    // file is outside too, in the same chunk as row 3000's neighbours
    lines[3000] = "9 9".to_string();
    lines[4500] = "1 x".to_string();
    let pts = write_temp("bad.txt", &file_of(&lines));
    for flags in [&[][..], &["--json"], &["--f64"]] {
        let mut base = vec!["coords", p.as_str(), "--points", pts.as_str()];
        base.extend_from_slice(flags);
        let one = same_for_all_threads(&base);
        assert_one_line_error(&one, &["bad.txt:3001", "outside"]);
    }
    // two bad points in one chunk: the earlier one is reported, the later never runs
    let mut lines = inside_points();
    lines[2100] = "-5 0".to_string();
    lines[2050] = "0 9".to_string();
    let pts = write_temp("bad2.txt", &file_of(&lines));
    let one = same_for_all_threads(&["coords", &p, "--points", &pts, "--json"]);
    assert_one_line_error(&one, &["bad2.txt:2051"]);
    // the JSON still closes and says how many points came before the error
    let v: Value = serde_json::from_slice(&one.stdout).expect("JSON");
    assert_eq!(v["incomplete"]["points_written"], 2050);
    assert_eq!(v["points"].as_array().map(Vec::len), Some(2050));
}

#[test]
fn a_shard_refuses_a_pts_that_does_not_read_before_any_output() {
    let p = write_temp("p.ext", PENTAGON);
    let mut lines = inside_points();
    lines[4500] = "1 x".to_string();
    let pts = write_temp("junk.txt", &file_of(&lines));
    // the junk row is in shard 2 of 2, but shard 1 reports it too: the rows are counted
    // over the whole file first
    for k in ["1/2", "2/2"] {
        let o = run(&["coords", &p, "--points", &pts, "--shard", k]);
        assert_one_line_error(&o, &["junk.txt:4501"]);
        assert!(o.stdout.is_empty());
    }
}

#[test]
fn bad_shard_and_thread_arguments_are_one_error_line() {
    let p = write_temp("p.ext", PENTAGON);
    let pts = write_temp("pts.txt", "1 1\n");
    for bad in [
        "0/2", "3/2", "1/0", "0/0", "x", "1/", "/2", "2/2/2", "1.5/2", "+1/2",
    ] {
        let o = run(&["coords", &p, "--points", &pts, "--shard", bad]);
        assert_one_line_error(&o, &["--shard"]);
    }
    for bad in ["0", "-1", "x", "1.5", "100000"] {
        let arg = format!("--threads={bad}");
        let o = run(&["coords", &p, "--points", &pts, &arg]);
        assert_one_line_error(&o, &["--threads"]);
    }
    let o = run(&["coords", &p, "--at", "1,1", "--shard", "1/2"]);
    assert_one_line_error(&o, &["--shard", "--points"]);
    // a shard of standard input cannot count its rows first
    let o = run(&["coords", &p, "--points", "-", "--shard", "1/2"]);
    assert_one_line_error(&o, &["--shard", "<stdin>", "regular file"]);
    for cmd in [
        &["verify", "--shard", "0/1"][..],
        &[
            "check", &p, "--points", &pts, "--values", &pts, "--shard", "2/1",
        ],
    ] {
        assert_one_line_error(&run(cmd), &["--shard"]);
    }
}

/// `coords --f64` output of the pentagon's points, with one planted error of `1e-6` at
/// row `planted` (in the first coordinate).
fn values_with_error(p: &str, pts: &str, planted: usize, gradient: bool) -> String {
    let mut args = vec!["coords", p, "--points", pts, "--f64"];
    if gradient {
        args.push("--gradient");
    }
    let text = stdout(&run(&args));
    let mut row = 0;
    let mut out = String::new();
    for line in text.lines() {
        if line.starts_with('#') {
            out.push_str(line);
        } else {
            if row == planted {
                // `interior b0 b1 …`: add 1e-6 to b0
                let mut words: Vec<String> = line.split(' ').map(str::to_string).collect();
                let b0: f64 = words[1].parse().expect("a number");
                words[1] = format!("{:e}", b0 + 1e-6);
                out.push_str(&words.join(" "));
            } else {
                out.push_str(line);
            }
            row += 1;
        }
        out.push('\n');
    }
    out
}

#[test]
fn check_reports_are_identical_for_every_thread_count() {
    let p = write_temp("p.ext", PENTAGON);
    let pts = write_temp("pts.txt", &file_of(&inside_points()));
    let vals = write_temp("vals.txt", &values_with_error(&p, &pts, 3333, false));
    let gvals = write_temp("gvals.txt", &values_with_error(&p, &pts, 17, true));
    for flags in [
        &[][..],
        &["--json"],
        &["--relative", "--json"],
        &["--tol", "0"],
    ] {
        let mut base = vec!["check", p.as_str(), "--points", &pts, "--values", &vals];
        base.extend_from_slice(flags);
        let one = same_for_all_threads(&base);
        assert_eq!(one.status.code(), Some(1), "{flags:?}: {}", stderr(&one));
    }
    let one = same_for_all_threads(&[
        "check",
        &p,
        "--points",
        &pts,
        "--values",
        &gvals,
        "--gradients",
        &gvals,
        "--json",
    ]);
    let v: Value = serde_json::from_slice(&one.stdout).expect("JSON");
    // the planted error is the worst point, by its 0-based row index
    assert_eq!(v["worst_point"], 17);
    assert_eq!(v["beyond_tolerance"], 1);
    // the weights mode: the text output of coords has no weights, so judge with the
    // --f64 coordinates as weights (already normalized: the scale is 1 where defined)
    let base = [
        "check",
        p.as_str(),
        "--points",
        &pts,
        "--values",
        &vals,
        "--weights",
        "--json",
    ];
    same_for_all_threads(&base);
}

#[test]
fn check_shards_judge_their_slice_with_whole_file_indices() {
    let p = write_temp("p.ext", PENTAGON);
    let pts = write_temp("pts.txt", &file_of(&inside_points()));
    let planted = 3333;
    let vals = write_temp("vals.txt", &values_with_error(&p, &pts, planted, false));
    let n = 3u64;
    let mut points = 0;
    for k in 1..=n {
        let s = format!("{k}/{n}");
        let o = run(&[
            "check", &p, "--points", &pts, "--values", &vals, "--json", "--shard", &s,
        ]);
        let v: Value = serde_json::from_slice(&o.stdout).expect("JSON");
        points += v["points"].as_u64().expect("points");
        // shard k holds rows ⌊(k−1)·5000/3⌋ … ⌊k·5000/3⌋ − 1: [0, 1666), [1666, 3333),
        // [3333, 5000), so the planted row 3333 is the first of shard 3
        if k == 3 {
            assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
            assert_eq!(v["worst_point"], planted);
            assert_eq!(v["first_beyond"], planted);
        } else {
            assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
            assert_eq!(v["beyond_tolerance"], 0);
            let w = v["worst_point"].as_u64().expect("index");
            let lo = (k - 1) * 5000 / n;
            assert!(
                lo <= w && w < k * 5000 / n,
                "worst point {w} outside shard {k}"
            );
        }
    }
    assert_eq!(points, ROWS as u64);
}

#[test]
fn check_golden_is_identical_for_every_thread_count_and_shards() {
    let p = write_temp("p.ext", PENTAGON);
    let pts = write_temp("pts.txt", &file_of(&inside_points()));
    let g = common::temp_dir()
        .join("x.golden.json")
        .display()
        .to_string();
    let o = run(&["golden", &p, "--points", &pts, "-o", &g, "--gradient"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let vals = write_temp("vals.txt", &values_with_error(&p, &pts, 4999, true));
    let one = same_for_all_threads(&["check", "--golden", &g, "--values", &vals, "--json"]);
    assert_eq!(one.status.code(), Some(1));
    let v: Value = serde_json::from_slice(&one.stdout).expect("JSON");
    assert_eq!(v["worst_point"], 4999);
    // shards: the points add up, the planted row is in the last one
    let mut points = 0;
    for k in 1..=4 {
        let s = format!("{k}/4");
        let o = run(&[
            "check", "--golden", &g, "--values", &vals, "--json", "--shard", &s,
        ]);
        assert_eq!(o.status.code(), Some(if k == 4 { 1 } else { 0 }));
        let v: Value = serde_json::from_slice(&o.stdout).expect("JSON");
        points += v["points"].as_u64().expect("points");
    }
    assert_eq!(points, ROWS as u64);
    // an extra row of VALS is still found by the last shard
    let extra = write_temp(
        "extra.txt",
        &format!(
            "{}0.2 0.2 0.2 0.2 0.2\n",
            std::fs::read_to_string(&vals).expect("vals")
        ),
    );
    let o = run(&[
        "check", "--golden", &g, "--values", &extra, "--shard", "4/4",
    ]);
    assert_one_line_error(&o, &["extra.txt", "no point"]);
}

#[test]
fn verify_is_identical_for_every_thread_count_and_shards_cover_the_corpus() {
    let one = same_for_all_threads(&["verify", "--json"]);
    assert_eq!(one.status.code(), Some(0), "{}", stderr(&one));
    let whole: Value = serde_json::from_slice(&one.stdout).expect("JSON");
    let all: Vec<Value> = whole["cases"].as_array().expect("cases").clone();
    let mut cat = Vec::new();
    for k in 1..=3 {
        let s = format!("{k}/3");
        let v: Value =
            serde_json::from_slice(&ok(&run(&["verify", "--json", "--shard", &s]))).expect("JSON");
        cat.extend(v["cases"].as_array().expect("cases").iter().cloned());
    }
    assert_eq!(cat, all);
}

#[test]
fn verify_cases_are_the_reports_of_check_case_in_corpus_order() {
    // provenance: `check_case` checks one case on its own (its hull, then its groups of
    // checks in their fixed order), with no schedule across cases; `verify_cases` orders
    // the groups of all cases by an estimate of their cost and must give the same reports
    let cases = polardual::corpus::corpus();
    // simplex_5 .. cross_3: the estimate puts cube_6 first, ahead of earlier cases
    let range = 3..12;
    let want: Vec<_> = cases[range.clone()]
        .iter()
        .map(polardual::check::check_case)
        .collect();
    for threads in [1, 3] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool");
        let got = pool.install(|| polardual::check::verify_cases(range.clone()));
        assert_eq!(got, want, "{threads} threads");
    }
}

/// Writes `bytes` to a fresh file named `name`; returns its path.
fn write_bytes(name: &str, bytes: &[u8]) -> String {
    let p = common::temp_dir().join(name);
    std::fs::write(&p, bytes).expect("write temp file");
    p.display().to_string()
}

/// Planted rows: (0-based row, its bytes).
type Planted<'a> = &'a [(usize, &'a [u8])];

/// `lines` as a file, with the `planted` rows replaced (by any bytes).
fn file_with(lines: &[String], planted: Planted<'_>) -> Vec<u8> {
    let mut out = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        match planted.iter().find(|(at, _)| *at == i) {
            Some((_, bad)) => out.extend_from_slice(bad),
            None => out.extend_from_slice(l.as_bytes()),
        }
        out.push(b'\n');
    }
    out
}

/// A line longer than the 1 MiB row limit (`PointsLimits::max_row_bytes`, the default):
/// found by the reading stage, which cuts rows; a row that does not parse is found later,
/// by the thread that parses its chunk.
fn too_long() -> Vec<u8> {
    let mut l = vec![b' '; (1 << 20) + 10];
    l.extend_from_slice(b"1 1");
    l
}

#[test]
fn a_row_that_does_not_parse_stops_before_a_later_row_that_does_not_read() {
    let p = write_temp("p.ext", PENTAGON);
    let lines = inside_points();
    let long = too_long();
    // planted (0-based rows; the error names the 1-based line): the earliest is reported,
    // whichever stage finds it and however far the reading stage has read past it
    let cases: [(Planted<'_>, usize, &str); 6] = [
        (&[(700, b"1 1/0"), (1900, &long)], 701, "entry 2"),
        (&[(700, &long), (1900, b"1 1/0")], 701, "longer than"),
        (&[(700, b"1 \xff"), (1900, b"1 x")], 701, "UTF-8"),
        (&[(700, b"1 x"), (1900, b"1 \xff")], 701, "entry 2"),
        (&[(1023, b"1 2 3"), (1024, &long)], 1024, "3 coordinates"),
        (&[(4999, b"1 1/0")], 5000, "entry 2"),
    ];
    for (planted, line, cause) in cases {
        let pts = write_bytes("rows.txt", &file_with(&lines, planted));
        let at = format!("rows.txt:{line}");
        for flags in [&[][..], &["--f64", "--json"]] {
            let mut base = vec!["coords", p.as_str(), "--points", pts.as_str()];
            base.extend_from_slice(flags);
            let one = same_for_all_threads(&base);
            assert_one_line_error(&one, &[&at, cause]);
            // an independent route: a shard counts the rows of PTS with the sequential
            // reader (which parses each row as it reads it) before anything is evaluated
            let mut shard = base.clone();
            shard.extend_from_slice(&["--shard", "1/1"]);
            assert_eq!(stderr(&run(&shard)), stderr(&one), "{planted:?}");
        }
    }
}

#[test]
fn check_reports_the_first_error_in_the_order_pts_then_vals() {
    let p = write_temp("p.ext", PENTAGON);
    let lines = inside_points();
    let vals: Vec<String> = (0..ROWS)
        .map(|_| "0.2 0.2 0.2 0.2 0.2".to_string())
        .collect();
    let long = too_long();
    // (PTS planted, VALS planted, the file and line of the error, its cause); a point's
    // PTS row is read before its VALS row, so at one point PTS's error comes first
    let cases: [(Planted<'_>, Planted<'_>, &str, &str); 5] = [
        (&[(900, b"1 x")], &[(900, &long)], "pts.txt:901", "entry 2"),
        (
            &[(900, &long)],
            &[(900, b"1 x")],
            "pts.txt:901",
            "longer than",
        ),
        (
            &[(1300, &long)],
            &[(900, b"0.2 x 0.2 0.2 0.2")],
            "vals.txt:901",
            "entry 2",
        ),
        (
            &[(1300, b"1 x")],
            &[(900, &long)],
            "vals.txt:901",
            "longer than",
        ),
        (&[], &[(900, b"0.2 0.2")], "vals.txt:901", "2 values"),
    ];
    for (pp, vp, at, cause) in cases {
        let pts = write_bytes("pts.txt", &file_with(&lines, pp));
        let v = write_bytes("vals.txt", &file_with(&vals, vp));
        let base = ["check", p.as_str(), "--points", &pts, "--values", &v];
        let one = same_for_all_threads(&base);
        assert_one_line_error(&one, &[at, cause]);
        if at.starts_with("pts") {
            // the independent route of a PTS error: the shard's first, sequential count
            let mut shard = base.to_vec();
            shard.extend_from_slice(&["--shard", "1/1"]);
            assert_eq!(stderr(&run(&shard)), stderr(&one));
        }
    }
    // a VALS row before a shard's slice that does not parse: every shard reports it, as
    // the whole run does (the rows before the slice are read, and parsed)
    let pts = write_bytes("pts.txt", &file_with(&lines, &[]));
    let v = write_bytes("vals.txt", &file_with(&vals, &[(10, b"0.2 x")]));
    let whole = run(&["check", &p, "--points", &pts, "--values", &v]);
    assert_one_line_error(&whole, &["vals.txt:11", "entry 2", "pts.txt:11"]);
    for k in ["1/3", "2/3", "3/3"] {
        let o = run(&[
            "check",
            &p,
            "--points",
            &pts,
            "--values",
            &v,
            "--shard",
            k,
            "--threads",
            "2",
        ]);
        assert_eq!(stderr(&o), stderr(&whole), "--shard {k}");
    }
}

#[test]
fn check_golden_reports_the_first_bad_row_of_vals() {
    let p = write_temp("p.ext", PENTAGON);
    let pts = write_temp("pts.txt", &file_of(&inside_points()));
    let g = common::temp_dir()
        .join("x.golden.json")
        .display()
        .to_string();
    let o = run(&["golden", &p, "--points", &pts, "-o", &g]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let vals: Vec<String> = (0..ROWS)
        .map(|_| "0.2 0.2 0.2 0.2 0.2".to_string())
        .collect();
    let long = too_long();
    let cases: [(Planted<'_>, &str, &str); 3] = [
        (&[(700, b"0.2 x"), (1900, &long)], "vals.txt:701", "entry 2"),
        (
            &[(700, &long), (1900, b"0.2 x")],
            "vals.txt:701",
            "longer than",
        ),
        (&[(600, b"0.2 \xff")], "vals.txt:601", "UTF-8"),
    ];
    for (vp, at, cause) in cases {
        let v = write_bytes("vals.txt", &file_with(&vals, vp));
        let one = same_for_all_threads(&["check", "--golden", &g, "--values", &v]);
        assert_one_line_error(&one, &[at, cause]);
        // a row before a shard's slice is read and parsed by every shard
        let o = run(&["check", "--golden", &g, "--values", &v, "--shard", "4/4"]);
        assert_eq!(stderr(&o), stderr(&one));
    }
}

#[test]
fn check_golden_reports_the_first_bad_point_of_the_golden_file() {
    // the golden's points are lexed and validated in parallel (validated in chunks of 256
    // points): errors planted at points 700 and 1900 (in different chunks) report point
    // 700 for every thread count, and point 1900 alone is found too
    let p = write_temp("p.ext", PENTAGON);
    let pts = write_temp("pts.txt", &file_of(&inside_points()));
    let g = common::temp_dir()
        .join("planted.golden.json")
        .display()
        .to_string();
    let o = run(&["golden", &p, "--points", &pts, "-o", &g]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = std::fs::read_to_string(&g).expect("the golden file");
    let lines: Vec<&str> = text.lines().collect();
    // the writer puts each point on a line of its own; the k-th such line is point k
    let point_line: Vec<usize> = (0..lines.len())
        .filter(|&i| lines[i].trim_start().starts_with("{\"x\""))
        .collect();
    assert_eq!(point_line.len(), ROWS);
    let vals: Vec<String> = (0..ROWS)
        .map(|_| "0.2 0.2 0.2 0.2 0.2".to_string())
        .collect();
    let v = write_temp("vals.txt", &file_of(&vals));
    // every point is interior (the points are), so "boundary" or "vertex" is wrong there;
    // an unquoted location is not JSON
    let planted = |at: &[(usize, &str)]| {
        let mut out: Vec<String> = lines.iter().map(|l| (*l).to_string()).collect();
        for &(k, loc) in at {
            let l = &mut out[point_line[k]];
            assert!(l.contains("\"location\": \"interior\""));
            *l = l.replacen("\"interior\"", loc, 1);
        }
        write_temp("bad.golden.json", &file_of(&out))
    };
    let wrong = "the point is interior, not";
    for (at, k, cause) in [
        (
            &[(700, "\"boundary\""), (1900, "\"vertex\"")][..],
            700,
            wrong,
        ),
        (&[(1900, "\"vertex\"")][..], 1900, wrong),
        // the whole document is parsed as JSON before any point is validated (the entries
        // of `points` are lexed in parallel): the JSON error comes first
        (
            &[(700, "\"boundary\""), (1900, "interior")][..],
            1900,
            "invalid JSON: unexpected character",
        ),
    ] {
        let bad = planted(at);
        let one = same_for_all_threads(&["check", "--golden", &bad, "--values", &v]);
        let line = format!(
            "bad.golden.json:{}: points[{k}].location",
            point_line[k] + 1
        );
        assert_one_line_error(&one, &[&line, cause]);
    }
}
