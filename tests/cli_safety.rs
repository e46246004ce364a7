//! Hostile input and data safety of the `polardual` binary (issue 9): reads bounded as the
//! bytes arrive (pipes and devices too), output files written atomically and never over
//! an input or standard output, and a cut-short point stream marked as incomplete.
//!
//! Each test states the failure it guards against; the limits are those documented in
//! README.md ("Limits").

mod common;
use common::{assert_one_line_error, bin, run, stderr, stdout, temp_dir, write_temp};
use std::io::Write;
use std::process::{Command, Output, Stdio};

/// The unit square as a cdd V-representation.
const SQUARE: &str = "V-representation\nbegin\n4 3 integer\n1 0 0\n1 1 0\n1 0 1\n1 1 1\nend\n";

/// The octahedron ±e_k (0 interior, so `cdv` applies): its CdV matrix is the adjacency
/// matrix (MATH.md).
const OCTAHEDRON: &str = "V-representation\nbegin\n6 4 integer\n1 1 0 0\n1 -1 0 0\n1 0 1 0\n1 0 -1 0\n1 0 0 1\n1 0 0 -1\nend\n";

/// Runs the binary with `stdin` fed from `input` (written by a thread, so a reader that
/// stops early does not deadlock the test).
fn run_with_stdin(args: &[&str], input: Vec<u8>) -> Output {
    let mut child = bin()
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let mut sink = child.stdin.take().expect("stdin");
    let feeder = std::thread::spawn(move || {
        let _ = sink.write_all(&input); // a broken pipe is expected when the reader stops
    });
    let out = child.wait_with_output().expect("the binary ends");
    feeder.join().expect("feeder");
    out
}

/// Runs `sh -c script` with the binary's path in `$P`.
fn sh(script: &str) -> Output {
    Command::new("sh")
        .arg("-c")
        .arg(script)
        .env("P", env!("CARGO_BIN_EXE_polardual"))
        .output()
        .expect("sh runs")
}

#[test]
fn a_file_from_a_device_or_pipe_stops_at_the_byte_limit() {
    // /dev/zero reports size 0 and never ends; its first byte is NUL, so it is refused as
    // binary at once.
    let o = run(&["hull", "/dev/zero"]);
    assert_one_line_error(&o, &["/dev/zero", "NUL byte"]);
    // An endless pipe of valid rows stops at --max-input-bytes (here 4 096 bytes, so the
    // test feeds 64 KiB of "1 0 0\n").
    let rows = b"1 0 0\n".repeat(64 * 1024 / 6);
    let o = run_with_stdin(&["hull", "-", "--max-input-bytes", "4096"], rows.clone());
    assert_one_line_error(
        &o,
        &["<stdin>", "more than 4096 bytes", "--max-input-bytes"],
    );
    let o = run_with_stdin(&["hull", "/dev/stdin", "--max-input-bytes", "4096"], rows);
    assert_one_line_error(&o, &["/dev/stdin", "more than 4096 bytes"]);
    // Below the limit a pipe reads like a file.
    let o = run_with_stdin(&["hull", "-"], SQUARE.as_bytes().to_vec());
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("4 3 integer"), "{}", stdout(&o));
}

#[test]
fn whitespace_counts_towards_the_row_limit_of_point_files() {
    let f = write_temp("sq.ext", SQUARE);
    // 2 MiB of spaces before a row (the row limit is 1 MiB): refused, not accepted.
    let mut spaces = vec![b' '; 2 << 20];
    spaces.extend_from_slice(b"1/2 1/2\n");
    let o = run_with_stdin(&["coords", &f, "--points", "-"], spaces);
    assert_one_line_error(&o, &["<stdin>:1", "longer than 1048576 bytes"]);
    // The same run as blank lines, and before a JSON row.
    let mut blank = vec![b'\n'; 2 << 20];
    blank.extend_from_slice(b"1/2 1/2\n");
    let o = run_with_stdin(&["coords", &f, "--points", "-"], blank);
    assert_one_line_error(&o, &["longer than 1048576 bytes"]);
    let mut json = b"[".to_vec();
    json.extend(vec![b' '; 2 << 20]);
    json.extend_from_slice(b"[1, 0]]");
    let o = run_with_stdin(&["coords", &f, "--points", "-"], json);
    assert_one_line_error(&o, &["longer than 1048576 bytes"]);
    // An endless run of spaces ends too (the feeder stops at a broken pipe).
    let o = sh(&format!(
        "yes ' ' | tr -d '\\n' | \"$P\" coords '{f}' --points /dev/stdin"
    ));
    assert_one_line_error(&o, &["/dev/stdin:1", "longer than"]);
}

#[test]
fn cut_short_point_streams_are_marked_incomplete() {
    let f = write_temp("sq.ext", SQUARE);
    // Line 3 is outside the square: two good lines, then the marker, then exit 2.
    let pts = "1/2 1/2\n1/3 1/3\n5 5\n1/4 1/4\n";
    let o = run_with_stdin(&["coords", &f, "--points", "-"], pts.as_bytes().to_vec());
    assert_one_line_error(&o, &["<stdin>:3", "outside"]);
    let out = stdout(&o);
    let lines: Vec<&str> = out.lines().collect();
    // by hand: at (1/2,1/2) all four bilinear weights are 1/4
    assert_eq!(lines[1], "interior 1/4 1/4 1/4 1/4");
    assert!(
        lines
            .last()
            .is_some_and(|l| l
                .starts_with("# incomplete: output stopped at line 3 of the points (2 points written above): <stdin>:3: ")),
        "{out}"
    );
    assert_eq!(lines.len(), 4, "{out}");
    // JSON stays a valid document and says where it stopped.
    let o = run_with_stdin(
        &["coords", &f, "--points", "-", "--json"],
        pts.as_bytes().to_vec(),
    );
    assert_eq!(o.status.code(), Some(2));
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).expect("valid JSON");
    assert_eq!(doc["points"].as_array().map(Vec::len), Some(2));
    assert_eq!(doc["incomplete"]["points_written"], 2);
    assert_eq!(doc["incomplete"]["line"], 3);
    // A bad row (not an outside point) is marked the same way.
    let o = run_with_stdin(
        &["coords", &f, "--points", "-"],
        b"1/2 1/2\n1/2 x\n".to_vec(),
    );
    assert_one_line_error(&o, &["<stdin>:2", "entry 2"]);
    assert!(stdout(&o)
        .contains("# incomplete: output stopped at line 2 of the points (1 points written above)"));
    // A complete run has no marker.
    let o = run_with_stdin(&["coords", &f, "--points", "-"], b"1/2 1/2\n".to_vec());
    assert_eq!(o.status.code(), Some(0));
    assert!(!stdout(&o).contains("incomplete"));
}

#[test]
fn the_certificate_never_replaces_the_input_or_goes_to_stdout() {
    let dir = temp_dir();
    let p = dir.join("oct.ext");
    std::fs::write(&p, OCTAHEDRON).unwrap();
    let ps = p.display().to_string();
    let o = run(&["cdv", &ps, "--certificate", &ps]);
    assert_one_line_error(&o, &["oct.ext", "input file"]);
    assert_eq!(std::fs::read_to_string(&p).unwrap(), OCTAHEDRON);
    // a hard link to the input is the same file
    let link = dir.join("link.ext");
    std::fs::hard_link(&p, &link).unwrap();
    let o = run(&["cdv", &ps, "--certificate", &link.display().to_string()]);
    assert_one_line_error(&o, &["link.ext", "input file"]);
    assert_eq!(std::fs::read_to_string(&p).unwrap(), OCTAHEDRON);
    // standard output, while the results go there: refused before any work
    let out = dir.join("out.txt");
    let o = sh(&format!(
        "\"$P\" cdv '{ps}' --certificate /dev/stdout > '{}'",
        out.display()
    ));
    assert_one_line_error(&o, &["/dev/stdout", "standard output"]);
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "");
    // /dev/null is fine, and a good path gets the certificate
    let o = run(&["cdv", &ps, "--certificate", "/dev/null"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let cert = dir.join("cert.json");
    let o = run(&["cdv", &ps, "--certificate", &cert.display().to_string()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&cert).unwrap()).unwrap();
    assert!(doc.get("format").is_some(), "{doc}");
    // and no temporary file is left behind
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(names.iter().all(|n| !n.contains("polardual-")), "{names:?}");
}

#[test]
fn a_failed_write_leaves_the_existing_file_unchanged() {
    let dir = temp_dir();
    let p = dir.join("oct.ext");
    std::fs::write(&p, OCTAHEDRON).unwrap();
    let cert = dir.join("cert.json");
    std::fs::write(&cert, "the previous certificate").unwrap();
    // A file-size limit of 1 block (512 bytes) is exceeded by the certificate: the write
    // fails with EFBIG (SIGXFSZ is caught), exit 2, and the old file stays.
    let o = sh(&format!(
        "ulimit -f 1; exec \"$P\" cdv '{}' --certificate '{}'",
        p.display(),
        cert.display()
    ));
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.starts_with("error: ") && e.contains("unchanged"), "{e}");
    assert_eq!(
        std::fs::read_to_string(&cert).unwrap(),
        "the previous certificate"
    );
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 2, "a temporary file was left: {names:?}");
    // A full device fails with exit 2 and one line.
    let o = run(&[
        "cdv",
        &p.display().to_string(),
        "--certificate",
        "/dev/full",
    ]);
    assert_one_line_error(&o, &["/dev/full", "cannot write"]);
    // Standard output on a full device: exit 2, one line.
    let o = sh(&format!("\"$P\" hull '{}' > /dev/full", p.display()));
    assert_one_line_error(&o, &["standard output"]);
}

#[test]
fn verify_emit_wants_a_directory_and_writes_whole_files() {
    let f = write_temp("not_a_dir", "keep me");
    let o = run(&["verify", "--emit", &f]);
    assert_one_line_error(&o, &["not_a_dir", "expects a directory"]);
    assert_eq!(std::fs::read_to_string(&f).unwrap(), "keep me");
}

#[test]
fn help_lists_no_command_that_is_not_implemented() {
    let o = run(&["--help"]);
    let help = stdout(&o);
    for cmd in ["verify", "hull", "dual", "coords", "cone", "cdv"] {
        assert!(help.contains(cmd), "{help}");
    }
    for absent in ["check", "draw"] {
        let o = run(&[absent, "x"]);
        assert_eq!(o.status.code(), Some(2));
        assert!(!stderr(&o).contains("not implemented"), "{}", stderr(&o));
    }
}

#[test]
fn an_interrupted_emit_leaves_every_file_old_or_whole() {
    // First the whole corpus (through the library), then every file replaced by a marker;
    // `verify --emit` under a 512-byte file-size limit must fail with exit 2, and each file
    // must hold either the marker or its whole new content, never a prefix.
    let dir = temp_dir();
    let n = polardual::check::emit_corpus(&dir).expect("emit");
    assert!(n > 0);
    let mut whole = std::collections::BTreeMap::new();
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        whole.insert(p.clone(), std::fs::read_to_string(&p).unwrap());
        std::fs::write(&p, "old").unwrap();
    }
    assert!(
        whole.values().any(|t| t.len() > 512),
        "some file exceeds the limit"
    );
    let o = sh(&format!(
        "ulimit -f 1; exec \"$P\" verify --emit '{}'",
        dir.display()
    ));
    assert_one_line_error(&o, &["cannot write", "unchanged"]);
    for (p, text) in &whole {
        let now = std::fs::read_to_string(p).unwrap();
        assert!(now == "old" || &now == text, "{} holds a part", p.display());
    }
    let count = std::fs::read_dir(&dir).unwrap().count();
    assert_eq!(count, whole.len(), "no temporary file is left");
}
