//! `polardual golden` → `polardual check --golden`, end to end: the binary on temporary
//! files, exit statuses and the report. The expected verdicts come from how the values
//! files are made: `coords --f64` output (honest rounding, within 1e-10 of the exact
//! values: pass) and the same with one entry moved by 1e-9 (fail at that point).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_polardual"))
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "polardual-golden-check-{}-{name}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(args: &[&Path]) -> Output {
    bin().args(args).output().unwrap()
}

fn p(s: &str) -> &Path {
    Path::new(s)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The pentagon of CGAL's docs with `n` interior points on a grid, written as a golden file
/// by the CLI; `(golden, points)`.
fn pentagon_golden(dir: &Path, n: usize) -> (PathBuf, PathBuf) {
    let pts = dir.join("pts.txt");
    // points (i/(m+1) · 1, j/(m+1) · 3/4 + 1/8): inside the square [0,1] × [1/8, 7/8], which
    // lies in the pentagon (its corners satisfy every facet strictly)
    let m = (n as f64).sqrt().ceil() as usize;
    let mut text = String::new();
    let mut k = 0;
    'outer: for i in 1..=m {
        for j in 1..=m {
            if k == n {
                break 'outer;
            }
            text.push_str(&format!(
                "{}/{} {}/{}\n",
                i,
                m + 1,
                6 * j + m + 1,
                8 * (m + 1)
            ));
            k += 1;
        }
    }
    std::fs::write(&pts, text).unwrap();
    let golden = dir.join("pentagon.json");
    let input = root().join("tests/data/golden/inputs/pentagon.ext");
    let o = run(&[p("golden"), &input, p("--points"), &pts, p("-o"), &golden]);
    assert!(o.status.success(), "{}", stderr(&o));
    (golden, pts)
}

/// `coords --f64` values for the points: a correct float implementation.
fn f64_values(dir: &Path, pts: &Path) -> PathBuf {
    let input = root().join("tests/data/golden/inputs/pentagon.ext");
    let o = run(&[p("coords"), &input, p("--points"), pts, p("--f64")]);
    assert!(o.status.success(), "{}", stderr(&o));
    let vals = dir.join("vals.txt");
    std::fs::write(&vals, &o.stdout).unwrap();
    vals
}

#[test]
fn golden_then_check_passes_correct_floats_and_catches_one_error_of_1e_9() {
    let dir = scratch("big");
    let (golden, pts) = pentagon_golden(&dir, 10_000);
    let vals = f64_values(&dir, &pts);
    let o = run(&[
        p("check"),
        p("--golden"),
        &golden,
        p("--values"),
        &vals,
        p("--json"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let r: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(r["points"], 10_000);
    assert_eq!(r["beyond_tolerance"], 0);

    // one coordinate of point 6543 moved by 1e-9
    let text = std::fs::read_to_string(&vals).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let first = lines.iter().position(|l| !l.starts_with('#')).unwrap();
    let row = &mut lines[first + 6543];
    let mut parts: Vec<String> = row.split_whitespace().map(str::to_string).collect();
    let v: f64 = parts[1].parse().unwrap();
    parts[1] = format!("{:e}", v + 1e-9);
    *row = parts.join(" ");
    let bad = dir.join("bad.txt");
    std::fs::write(&bad, lines.join("\n") + "\n").unwrap();
    let o = run(&[
        p("check"),
        p("--golden"),
        &golden,
        p("--values"),
        &bad,
        p("--json"),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let r: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(r["beyond_tolerance"], 1);
    assert_eq!(r["worst_point"], 6543);
}

#[test]
fn check_golden_refuses_bad_input_naming_both_files_and_lines() {
    let dir = scratch("bad");
    let (golden, pts) = pentagon_golden(&dir, 4);
    let vals = f64_values(&dir, &pts);
    let text = std::fs::read_to_string(&vals).unwrap();
    let g = golden.display().to_string();
    let cases: Vec<(&str, String, String)> = vec![
        // (one `#` header line, then one row per point)
        // a row of the wrong length: VALS and its line, the golden's point line
        (
            "short-row",
            text.replacen("interior ", "interior 1/2 ", 1),
            format!(":2: the row has 6 values, expected 5 (one per vertex) for point 0 on {g}:"),
        ),
        // a missing row
        (
            "missing",
            text.lines().take(3).collect::<Vec<_>>().join("\n") + "\n",
            format!(": ends after 2 rows, but {g} has 4 points (point 2 is on {g}:"),
        ),
        // an extra row
        (
            "extra",
            format!("{text}0.2 0.2 0.2 0.2 0.2\n"),
            format!(":6: row 5 of the values has no point in {g}, which has 4 points"),
        ),
        // NaN
        (
            "nan",
            text.replacen("interior ", "interior NaN ", 1)
                .replacen(" NaN 0.", " NaN ", 1),
            ":2: entry 1 is NaN".to_string(),
        ),
    ];
    for (name, body, want) in cases {
        let f = dir.join(format!("{name}.txt"));
        std::fs::write(&f, body).unwrap();
        let o = run(&[p("check"), p("--golden"), &golden, p("--values"), &f]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{name}: {err}");
        assert_eq!(err.lines().count(), 1, "{name}: {err}");
        assert!(err.starts_with("error: "), "{name}: {err}");
        assert!(err.contains(&want), "{name}: {err} lacks {want}");
        if name != "nan" {
            assert!(err.contains(&f.display().to_string()), "{name}: {err}");
        }
    }
    // an invalid golden file: its line and path
    let gtext = std::fs::read_to_string(&golden).unwrap();
    let broken = dir.join("broken.json");
    std::fs::write(
        &broken,
        gtext.replacen("\"version\": 1", "\"version\": 7", 1),
    )
    .unwrap();
    let o = run(&[p("check"), p("--golden"), &broken, p("--values"), &vals]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.starts_with(&format!("error: {}:3: version: ", broken.display())),
        "{err}"
    );
    // a golden file too large for --max-input-bytes
    let o = bin()
        .args(["check", "--max-input-bytes", "100", "--golden"])
        .arg(&golden)
        .arg("--values")
        .arg(&vals)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--max-input-bytes"), "{}", stderr(&o));
}

#[test]
fn committed_goldens_judge_coords_output_with_rays_and_gradients() {
    // every committed golden against `coords --f64` of its own inputs: pass; this also
    // covers ray coefficients (`rays` sections) and gradients (`--gradient`)
    let dir = scratch("committed");
    for name in ["strip", "orthant", "cube", "square", "box4"] {
        let golden = root().join(format!("tests/data/golden/{name}.json"));
        let g: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&golden).unwrap()).unwrap();
        let input = root().join(g["provenance"]["input"].as_str().unwrap());
        let pts = root().join(g["provenance"]["points"].as_str().unwrap());
        let mut cmd = bin();
        cmd.arg("coords")
            .arg(&input)
            .arg("--points")
            .arg(&pts)
            .arg("--f64");
        if g["options"]["extend"] == true {
            cmd.arg("--extend");
        }
        if g["options"]["gradient"] == true {
            cmd.arg("--gradient");
        }
        let o = cmd.output().unwrap();
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let vals = dir.join(format!("{name}.vals"));
        std::fs::write(&vals, &o.stdout).unwrap();
        let o = run(&[
            p("check"),
            p("--golden"),
            &golden,
            p("--values"),
            &vals,
            p("--json"),
        ]);
        assert_eq!(o.status.code(), Some(0), "{name}: {}", stderr(&o));
        let r: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(r["points"], g["points"].as_array().unwrap().len(), "{name}");
        if g["options"]["gradient"] == true {
            assert!(r["gradients"]["points"].as_u64().unwrap() > 0, "{name}");
        }
    }
}
