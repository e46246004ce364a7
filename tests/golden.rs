//! The golden files of `tests/data/golden/` (format: `docs/GOLDEN.md`).
//!
//! - Every golden is re-derived from its input files (named in its provenance) by the
//!   library and compared exactly, value and text; and re-derived once more from the
//!   polytope written in the golden itself.
//! - The values are checked against **independent** derivations computed here, by hand
//!   formulas that do not use polardual's Wachspress code: barycentric coordinates on
//!   simplices (a linear solve), multilinear coordinates on boxes (a product), CGAL's
//!   published pentagon values, hand derivations for the polyhedra with rays, `δ_ij` at
//!   vertices, and the identities `Σ ∇b_i = 0`, `Σ v_i ⊗ ∇b_i = I`.
//! - Write → read round trips, the validating reader's errors (line and path), the
//!   fuzz entry point on damaged files, and the CLI writing exactly what the library writes.

use polardual::io::{parse_number, read_file, InputOrder, PointReader};
use polardual::oracle::golden::{
    fuzz_roundtrip, golden_point, golden_polytope, parse_golden, parse_golden_file, write_golden,
    Golden, GoldenPoint, Provenance,
};
use polardual::wachspress::Location;
use polardual::{Generator, Polytope, Rational, Scalar};
use std::path::{Path, PathBuf};
use std::process::Command;

fn q(p: i64, d: i64) -> Rational {
    Rational::from_ratio(p, d)
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every `*.json` of tests/data/golden, sorted by name.
fn goldens() -> Vec<(String, String)> {
    let dir = root().join("tests/data/golden");
    let mut v: Vec<(String, String)> = std::fs::read_dir(&dir)
        .expect("tests/data/golden")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .map(|p| {
            let name = p.file_stem().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read_to_string(&p).expect("readable golden"))
        })
        .collect();
    v.sort();
    assert!(v.len() >= 11, "the committed goldens are there");
    v
}

/// Computes a golden from a polytope file and a point file, with the library, as
/// `polardual golden` does.
fn derive(input: &Path, points: &Path, like: &Golden) -> Golden {
    let parsed = read_file::<Rational>(input).expect("input reads");
    let p = match parsed.clone().into_generators() {
        Some(g) => Polytope::from_generators(&g),
        None => Polytope::from_inequalities(&parsed.clone().into_inequalities().unwrap()),
    }
    .expect("polytope builds");
    let order = InputOrder::new(&p, &parsed.rows);
    let eval = p.wachspress();
    let text = std::fs::read_to_string(points).expect("points read");
    let pts: Vec<Vec<Rational>> =
        PointReader::<_, Rational>::new("pts", text.as_bytes(), Some(p.dim()))
            .map(|r| r.expect("point reads").coords)
            .collect();
    Golden {
        polardual: like.polardual.clone(),
        provenance: like.provenance.clone(),
        polytope: golden_polytope(&p, &order, &parsed.rows),
        options: like.options,
        points: pts
            .iter()
            .map(|x| golden_point(&eval, &order, x, &like.options).expect("coordinates"))
            .collect(),
    }
}

#[test]
fn every_golden_is_rederived_exactly_from_its_inputs() {
    for (name, text) in goldens() {
        let g = parse_golden(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        let input = root().join(&g.provenance.input);
        let points = root().join(&g.provenance.points);
        let again = derive(&input, &points, &g);
        assert_eq!(again, g, "{name}: re-derived values differ");
        // the text too: regenerate.sh wrote exactly what the library writes
        assert_eq!(write_golden(&again), text, "{name}: text differs");
        assert!(!g.provenance.notes.is_empty(), "{name}: provenance notes");
    }
}

#[test]
fn every_golden_is_rederived_from_its_own_polytope() {
    // A reader in another language has only the golden: the vertex and ray rows written
    // in it, as a V-representation, give the same coordinates at every point.
    for (name, text) in goldens() {
        let g = parse_golden(&text).unwrap();
        let rows: Vec<Generator<Rational>> = g
            .polytope
            .vertices
            .iter()
            .map(|v| Generator::Point(v.clone()))
            .chain(g.polytope.rays.iter().map(|r| Generator::Ray(r.clone())))
            .collect();
        let p = Polytope::from_generators(&rows).unwrap();
        let order = InputOrder::new(&p, &polardual::io::Rows::Generators(rows.clone()));
        let eval = p.wachspress();
        for (k, pt) in g.points.iter().enumerate() {
            let again = golden_point(&eval, &order, &pt.x, &g.options).unwrap();
            assert_eq!(&again, pt, "{name}: point {k}");
        }
        let mut f1: Vec<String> = p.facets().iter().map(|f| format!("{f:?}")).collect();
        let mut f2: Vec<String> = g.polytope.facets.iter().map(|f| format!("{f:?}")).collect();
        f1.sort();
        f2.sort();
        assert_eq!(f1, f2, "{name}: the same facets");
    }
}

// ---------------------------------------------------------------------------------------
// Independent derivations

/// Solves `A y = b` by Gaussian elimination over the rationals (square, nonsingular).
#[allow(clippy::needless_range_loop)] // matrix indices read best as indices
fn solve(mut a: Vec<Vec<Rational>>, mut b: Vec<Rational>) -> Vec<Rational> {
    let n = b.len();
    for c in 0..n {
        let piv = (c..n).find(|&r| !a[r][c].is_zero()).expect("nonsingular");
        a.swap(c, piv);
        b.swap(c, piv);
        for r in 0..n {
            if r != c && !a[r][c].is_zero() {
                let f = a[r][c].div(&a[c][c]);
                for k in 0..n {
                    let t = f.mul(&a[c][k]);
                    a[r][k] = a[r][k].sub(&t);
                }
                let t = f.mul(&b[c]);
                b[r] = b[r].sub(&t);
            }
        }
    }
    (0..n).map(|i| b[i].div(&a[i][i])).collect()
}

/// Barycentric coordinates of `x` in the simplex `v` (d + 1 vertices): the solution of
/// `Σ λ_i v_i = x`, `Σ λ_i = 1`.
#[allow(clippy::needless_range_loop)]
fn barycentric(v: &[Vec<Rational>], x: &[Rational]) -> Vec<Rational> {
    let d = x.len();
    let mut a = vec![vec![Rational::one(); d + 1]; d + 1];
    for (i, vi) in v.iter().enumerate() {
        for k in 0..d {
            a[k][i] = vi[k].clone();
        }
    }
    let mut b = x.to_vec();
    b.push(Rational::one());
    solve(a, b)
}

/// The gradients of the (affine) barycentric coordinates: `∂λ_i/∂x_k = λ_i(x + e_k) − λ_i(x)`.
fn barycentric_gradients(v: &[Vec<Rational>], x: &[Rational]) -> Vec<Vec<Rational>> {
    let l0 = barycentric(v, x);
    let d = x.len();
    let cols: Vec<Vec<Rational>> = (0..d)
        .map(|k| {
            let mut y = x.to_vec();
            y[k] = y[k].add(&Rational::one());
            barycentric(v, &y)
        })
        .collect();
    (0..=d)
        .map(|i| (0..d).map(|k| cols[k][i].sub(&l0[i])).collect())
        .collect()
}

/// The multilinear coordinate of the box vertex `v` of `[lo, hi]^d` at `x`:
/// `Π_k t_k`, `t_k = (x_k − lo)/(hi − lo)` where `v_k = hi`, `(hi − x_k)/(hi − lo)` where
/// `v_k = lo`; and its gradient by the product rule. A row that is not a box vertex is 0.
fn multilinear(
    v: &[Rational],
    x: &[Rational],
    lo: &Rational,
    hi: &Rational,
) -> (Rational, Vec<Rational>) {
    let d = x.len();
    let len = hi.sub(lo);
    if !v.iter().all(|c| c == lo || c == hi) {
        return (Rational::zero(), vec![Rational::zero(); d]);
    }
    let factor = |k: usize| {
        if v[k] == *hi {
            (x[k].sub(lo).div(&len), len.recip())
        } else {
            (hi.sub(&x[k]).div(&len), len.recip().neg())
        }
    };
    let mut value = Rational::one();
    for k in 0..d {
        value = value.mul(&factor(k).0);
    }
    let grad = (0..d)
        .map(|k| {
            let mut g = factor(k).1;
            for j in (0..d).filter(|&j| j != k) {
                g = g.mul(&factor(j).0);
            }
            g
        })
        .collect();
    (value, grad)
}

fn strs(v: &[Rational]) -> Vec<String> {
    v.iter().map(Scalar::to_exact_string).collect()
}

fn golden(name: &str) -> Golden {
    let text = std::fs::read_to_string(root().join(format!("tests/data/golden/{name}.json")))
        .expect("golden");
    parse_golden(&text).expect("valid golden")
}

fn check_simplex(name: &str) {
    let g = golden(name);
    let v = &g.polytope.vertices;
    assert_eq!(v.len(), g.polytope.dimension + 1, "{name} is a simplex");
    for pt in &g.points {
        let l = barycentric(v, &pt.x);
        assert_eq!(
            strs(&pt.coordinates),
            strs(&l),
            "{name} at {:?}",
            strs(&pt.x)
        );
        if let Some(gr) = &pt.gradients {
            assert_eq!(gr, &barycentric_gradients(v, &pt.x), "{name} gradients");
        }
    }
}

fn check_box(name: &str, lo: Rational, hi: Rational) {
    let g = golden(name);
    let mut checked = 0;
    for pt in &g.points {
        for (i, v) in g.polytope.vertices.iter().enumerate() {
            let (b, grad) = multilinear(v, &pt.x, &lo, &hi);
            assert_eq!(
                pt.coordinates[i],
                b,
                "{name}: vertex {i} at {:?}",
                strs(&pt.x)
            );
            if let Some(gr) = &pt.gradients {
                assert_eq!(gr[i], grad, "{name}: gradient {i} at {:?}", strs(&pt.x));
                checked += 1;
            }
        }
    }
    if g.options.gradient {
        assert!(checked > 0, "{name}: some gradients were checked");
    }
}

#[test]
fn simplices_have_barycentric_coordinates_inside_and_outside() {
    for name in ["triangle", "tetrahedron", "simplex4", "simplex5"] {
        check_simplex(name);
    }
    // the exterior points are there
    assert!(golden("triangle")
        .points
        .iter()
        .any(|p| p.location == Location::Exterior));
}

#[test]
fn boxes_have_multilinear_coordinates() {
    check_box("square", q(0, 1), q(1, 1));
    check_box("cube", q(-1, 1), q(1, 1));
    check_box("box4", q(0, 1), q(1, 1));
    check_box("box5", q(-1, 1), q(1, 1));
    // the redundant row of square.ext (the midpoint (1/2, 0), row 1) is listed
    assert_eq!(golden("square").polytope.redundant_vertices, vec![1]);
}

#[test]
fn pentagon_matches_cgal_and_hand_values() {
    let g = golden("pentagon");
    let c = |k: usize| g.points[k].coordinates.clone();
    // CGAL's documentation and tests: (1/2, 1/2) has 1/4, 1/4, 1/6, 1/6, 1/6
    assert_eq!(g.points[0].x, vec![q(1, 2), q(1, 2)]);
    assert_eq!(c(0), vec![q(1, 4), q(1, 4), q(1, 6), q(1, 6), q(1, 6)]);
    // (1/2, 0) is the midpoint of the edge v0 = (0,0), v1 = (1,0): 1/2, 1/2 (hand)
    assert_eq!(g.points[3].x, vec![q(1, 2), q(0, 1)]);
    assert_eq!(c(3), vec![q(1, 2), q(1, 2), q(0, 1), q(0, 1), q(0, 1)]);
    // (1/8, 9/8) = (v3 + v4)/2 with v3 = (1/2, 3/2), v4 = (-1/4, 3/4) (hand)
    assert_eq!(g.points[4].x, vec![q(1, 8), q(9, 8)]);
    assert_eq!(c(4), vec![q(0, 1), q(0, 1), q(0, 1), q(1, 2), q(1, 2)]);
    // gradients: Σ ∇b_i = 0 and Σ v_i ⊗ ∇b_i = I (differentiating Σ b_i = 1, Σ b_i v_i = x)
    for pt in &g.points {
        let Some(gr) = &pt.gradients else { continue };
        for k in 0..2 {
            let mut s = Rational::zero();
            for row in gr {
                s = s.add(&row[k]);
            }
            assert_eq!(s, Rational::zero());
            for j in 0..2 {
                let mut m = Rational::zero();
                for (v, row) in g.polytope.vertices.iter().zip(gr) {
                    m = m.add(&v[j].mul(&row[k]));
                }
                assert_eq!(
                    m,
                    if j == k {
                        Rational::one()
                    } else {
                        Rational::zero()
                    }
                );
            }
        }
    }
}

#[test]
fn polyhedra_with_rays_match_hand_derivations() {
    // the half-strip 0 <= x <= 1, y >= 0: weights 1/(x y) and 1/((1 − x) y), so
    // b = (1 − x, x), and Σ b_i v_i + c (0, 1) = (x, y) forces c = y
    let g = golden("strip");
    for pt in &g.points {
        let (x, y) = (&pt.x[0], &pt.x[1]);
        assert_eq!(pt.coordinates, vec![Rational::one().sub(x), x.clone()]);
        assert_eq!(pt.ray_coordinates, vec![y.clone()]);
    }
    // the orthant with rays (2,0,0), (0,1,0), (0,0,3): one vertex, b = 1, c = (x/2, y, z/3)
    let g = golden("orthant");
    for pt in &g.points {
        assert_eq!(pt.coordinates, vec![Rational::one()]);
        let x = &pt.x;
        assert_eq!(
            pt.ray_coordinates,
            vec![x[0].div(&q(2, 1)), x[1].clone(), x[2].div(&q(3, 1))]
        );
    }
}

#[test]
fn vertices_have_kronecker_coordinates_and_every_dimension_is_covered() {
    let mut dims = std::collections::BTreeSet::new();
    let mut seen = std::collections::BTreeSet::new();
    for (name, text) in goldens() {
        let g = parse_golden(&text).unwrap();
        dims.insert(g.polytope.dimension);
        for pt in &g.points {
            seen.insert(pt.location.name());
            if pt.location == Location::Vertex {
                let i = g.polytope.vertices.iter().position(|v| *v == pt.x).unwrap();
                for (j, c) in pt.coordinates.iter().enumerate() {
                    let want = if i == j {
                        Rational::one()
                    } else {
                        Rational::zero()
                    };
                    assert_eq!(*c, want, "{name}");
                }
            }
        }
    }
    assert_eq!(dims.into_iter().collect::<Vec<_>>(), vec![2, 3, 4, 5]);
    assert_eq!(
        seen.len(),
        4,
        "interior, boundary, vertex and exterior points: {seen:?}"
    );
}

// ---------------------------------------------------------------------------------------
// The reader

#[test]
fn write_then_read_round_trips() {
    for (name, text) in goldens() {
        let g = parse_golden(&text).unwrap();
        let w = write_golden(&g);
        assert_eq!(parse_golden(&w).as_ref(), Ok(&g), "{name}");
        fuzz_roundtrip(text.as_bytes());
    }
    // an empty point list and odd strings in the provenance round-trip too
    let mut g = golden("triangle");
    g.points.clear();
    g.provenance = Provenance {
        input: "a \"quoted\" \\ path\n".to_string(),
        points: "ünïcode ∑ \u{1}".to_string(),
        notes: vec![String::new(), "tab\there".to_string()],
    };
    let w = write_golden(&g);
    assert_eq!(parse_golden(&w), Ok(g));
}

/// The committed pentagon with one substitution (which must occur exactly once).
fn damaged(from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(root().join("tests/data/golden/pentagon.json")).unwrap();
    assert_eq!(text.matches(from).count(), 1, "{from:?} occurs once");
    text.replacen(from, to, 1)
}

fn line_of(text: &str, needle: &str) -> usize {
    let at = text.find(needle).expect("needle");
    1 + text[..at].matches('\n').count()
}

#[test]
fn the_reader_names_the_line_and_path_of_each_problem() {
    let point0 = "{\"x\": [\"1/2\", \"1/2\"]";
    let cases: Vec<(String, &str, &str, &str)> = vec![
        // (text, a needle on the expected line, expected path, part of the message)
        (
            damaged("\"1/4\", \"1/4\", \"1/6\", \"1/6\", \"1/6\"", "\"1/4\", \"1/4\", \"1/6\", \"1/6\", \"1/3\""),
            point0,
            "points[0].coordinates",
            "sum to 7/6, not 1",
        ),
        (
            damaged("\"version\": 1", "\"version\": 2"),
            "\"version\"",
            "version",
            "not supported",
        ),
        (
            damaged("\"format\": \"polardual-golden\"", "\"format\": \"other\""),
            "\"format\"",
            "format",
            "not a golden file",
        ),
        (
            damaged("\"polardual\": \"", "\"version\": 1, \"polardual\": \""),
            "\"polardual\"",
            "version",
            "duplicate field",
        ),
        (
            damaged("\"location\": \"vertex\", \"weights\": [\"1\", \"0\"", "\"location\": \"vertex\", \"weights\": [\"2/2\", \"0\""),
            "\"2/2\"",
            "points[5].weights[0]",
            "not in lowest terms",
        ),
        (
            damaged("\"location\": \"vertex\", \"weights\": [\"1\", \"0\"", "\"location\": \"vertex\", \"weights\": [\"1\", \"1\""),
            "\"location\": \"vertex\", \"weights\": [\"1\", \"1\"",
            "points[5].weights",
            "not coordinates[0]",
        ),
        (
            damaged("      [\"5/4\", \"3/4\"],", "      [\"5/4\", 0.75],"),
            "[\"5/4\", 0.75]",
            "polytope.vertices[2][1]",
            "JSON number 0.75",
        ),
        (
            damaged("      [\"5/4\", \"3/4\"],", "      [\"5/4\", \"3/4\", \"1\"],"),
            "[\"5/4\", \"3/4\", \"1\"]",
            "polytope.vertices[2]",
            "has 3 entries, expected 2",
        ),
        (
            damaged("\"location\": \"boundary\", \"weights\": [\"1/2\"", "\"location\": \"interior\", \"weights\": [\"1/2\""),
            "\"location\": \"interior\", \"weights\": [\"1/2\"",
            "points[3].location",
            "the point is boundary, not interior",
        ),
        (
            damaged("\"options\": {", "\"options\": {\"colour\": true, "),
            "\"colour\"",
            "options.colour",
            "unknown field",
        ),
        (
            damaged("\"input\": ", "\"inpt\": "),
            "\"inpt\"",
            "provenance.inpt",
            "unknown field",
        ),
        (
            damaged("\"location\": \"vertex\", \"weights\": [\"1\", \"0\", \"0\", \"0\", \"0\"], \"coordinates\": [\"1\", \"0\", \"0\", \"0\", \"0\"], \"gradients\": null", "\"location\": \"vertex\", \"weights\": [\"1\", \"0\", \"0\", \"0\", \"0\"], \"coordinates\": [\"1\", \"0\", \"0\", \"0\", \"0\"]"),
            "\"x\": [\"0\", \"0\"]",
            "points[5]",
            "missing field \"gradients\"",
        ),
        (
            damaged("[\"0\", \"-3\", \"-1\"]", "[\"0\", \"-6\", \"-2\"]"),
            "[\"0\", \"-6\", \"-2\"]",
            "polytope.facets[0]",
            "primitive",
        ),
    ];
    for (text, needle, path, msg) in cases {
        let e = parse_golden(&text).expect_err(msg);
        assert_eq!(e.line, Some(line_of(&text, needle)), "{e}");
        assert_eq!(e.path, path, "{e}");
        assert!(e.message.contains(msg), "{e}");
    }
    // syntax errors name the line too
    let text = damaged("\"rays\": [],", "\"rays\": [],,");
    let e = parse_golden(&text).unwrap_err();
    assert_eq!(e.line, Some(line_of(&text, ",,")), "{e}");
    assert!(e.message.starts_with("invalid JSON"), "{e}");
    let e = parse_golden(&format!("{}x", damaged("\"rays\"", "\"rays\""))).unwrap_err();
    assert!(e.message.contains("text after the end"), "{e}");
    assert!(parse_golden("").is_err());
    assert!(parse_golden(&"[".repeat(100_000)).is_err());
}

#[test]
fn the_reader_keeps_the_line_of_each_point() {
    let text = std::fs::read_to_string(root().join("tests/data/golden/cube.json")).unwrap();
    let f = parse_golden_file(&text).unwrap();
    let lines: Vec<usize> = text
        .lines()
        .enumerate()
        .filter(|(_, l)| l.trim_start().starts_with("{\"x\""))
        .map(|(i, _)| i + 1)
        .collect();
    assert_eq!(f.point_lines, lines);
}

#[test]
fn damaged_goldens_never_panic() {
    // every prefix, and every byte replaced by a few others, of two goldens
    for name in ["strip", "square"] {
        let text =
            std::fs::read_to_string(root().join(format!("tests/data/golden/{name}.json"))).unwrap();
        let bytes = text.as_bytes();
        for n in 0..bytes.len() {
            fuzz_roundtrip(&bytes[..n]);
        }
        for i in 0..bytes.len() {
            for b in [b'0', b'-', b'"', b'/', b'1', b'}', b']', 0xff] {
                let mut m = bytes.to_vec();
                m[i] = b;
                fuzz_roundtrip(&m);
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// The command line

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_polardual"))
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("polardual-golden-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn the_cli_writes_exactly_what_the_library_writes() {
    let dir = scratch("cli");
    let out = dir.join("out.json");
    let r = bin()
        .current_dir(root())
        .args([
            "golden",
            "tests/data/golden/inputs/tetrahedron.ext",
            "--points",
            "tests/data/golden/inputs/tetrahedron.pts",
            "-o",
        ])
        .arg(&out)
        .args(["--gradient", "--extend", "--note", "a \"note\""])
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(r.stdout.is_empty() && r.stderr.is_empty());
    let text = std::fs::read_to_string(&out).unwrap();
    let written = parse_golden(&text).unwrap();
    let like = Golden {
        polardual: env!("CARGO_PKG_VERSION").to_string(),
        provenance: Provenance {
            input: "tests/data/golden/inputs/tetrahedron.ext".to_string(),
            points: "tests/data/golden/inputs/tetrahedron.pts".to_string(),
            notes: vec!["a \"note\"".to_string()],
        },
        ..written.clone()
    };
    let lib = derive(
        &root().join(&like.provenance.input),
        &root().join(&like.provenance.points),
        &like,
    );
    assert_eq!(write_golden(&lib), text);
    assert_eq!(lib, written);
}

#[test]
fn the_cli_refuses_bad_input_with_one_error_line() {
    let dir = scratch("bad");
    let tri = root().join("tests/data/golden/inputs/triangle.ext");
    let pts = dir.join("pts.txt");
    // line 3 is outside the triangle, and there is no --extend
    std::fs::write(&pts, "1 1\n\n5 1\n").unwrap();
    let out = dir.join("out.json");
    let run = |args: &[&std::ffi::OsStr]| bin().args(args).output().unwrap();
    let r = run(&[
        "golden".as_ref(),
        tri.as_os_str(),
        "--points".as_ref(),
        pts.as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
    ]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2));
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with(&format!("error: {}:3: ", pts.display())),
        "{err}"
    );
    assert!(err.contains("--extend"), "{err}");
    assert!(!out.exists(), "nothing written");
    // an existing output keeps its content
    std::fs::write(&out, "old").unwrap();
    let r = run(&[
        "golden".as_ref(),
        tri.as_os_str(),
        "--points".as_ref(),
        pts.as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
    ]);
    assert_eq!(r.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "old");
    // a point of the wrong dimension names its line
    std::fs::write(&pts, "1 1\n1 1 1\n").unwrap();
    let r = run(&[
        "golden".as_ref(),
        tri.as_os_str(),
        "--points".as_ref(),
        pts.as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
    ]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2));
    assert!(
        err.starts_with(&format!("error: {}:2: ", pts.display())),
        "{err}"
    );
    // the output may not be an input
    let r = run(&[
        "golden".as_ref(),
        tri.as_os_str(),
        "--points".as_ref(),
        pts.as_os_str(),
        "-o".as_ref(),
        pts.as_os_str(),
    ]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2));
    assert!(err.contains("this is the input file"), "{err}");
    assert_eq!(std::fs::read_to_string(&pts).unwrap(), "1 1\n1 1 1\n");
    // a bad polytope names its file and line
    let bad = dir.join("bad.ext");
    std::fs::write(
        &bad,
        "V-representation\nbegin\n3 3 integer\n1 0 0\n1 1 x\n1 0 1\nend\n",
    )
    .unwrap();
    let r = run(&[
        "golden".as_ref(),
        bad.as_os_str(),
        "--points".as_ref(),
        pts.as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
    ]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2));
    assert!(
        err.starts_with(&format!("error: {}:5", bad.display())),
        "{err}"
    );
}

#[test]
fn golden_points_are_the_points_of_coords() {
    // the same numbers as `coords --json` (another writer of the same library values)
    let r = bin()
        .current_dir(root())
        .args([
            "coords",
            "tests/data/golden/inputs/strip.ext",
            "--points",
            "tests/data/golden/inputs/strip.pts",
            "--json",
            "--gradient",
        ])
        .output()
        .unwrap();
    assert!(r.status.success());
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    let g = golden("strip");
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), g.points.len());
    for (c, p) in pts.iter().zip(&g.points) {
        let vec = |key: &str| -> Vec<Rational> {
            c[key]
                .as_array()
                .unwrap()
                .iter()
                .map(|s| parse_number(s.as_str().unwrap()).unwrap())
                .collect()
        };
        let gp = GoldenPoint {
            x: vec("x"),
            location: p.location,
            weights: vec("weights"),
            coordinates: vec("coordinates"),
            ray_coordinates: vec("ray_coordinates"),
            gradients: p.gradients.clone(),
        };
        assert_eq!(&gp, p);
        assert_eq!(c["location"].as_str(), Some(p.location.name()));
    }
}

#[test]
fn the_reader_bounds_its_work_before_checking() {
    use polardual::oracle::golden::{parse_golden_file_with, MAX_NUMBER_DIGITS};
    let text = std::fs::read_to_string(root().join("tests/data/golden/cube.json")).unwrap();
    // cube.json: 6 facets, 8 rows, d = 3, 7 points: 6·8·4 + 7·(6·4 + 8·3·4 + 8·4) = 1 256
    assert!(parse_golden_file_with(&text, 1_256).is_ok());
    let e = parse_golden_file_with(&text, 1_255).unwrap_err();
    assert_eq!(e.path, "polytope");
    assert_eq!(e.line, Some(line_of(&text, "\"polytope\"")));
    assert!(e.message.contains("about 1256 multiply-adds"), "{e}");
    // one number longer than the cap
    let long = format!("\"1{}\"", "0".repeat(MAX_NUMBER_DIGITS));
    let bad = text.replacen(
        "[\"-1\", \"-1\", \"-1\"],",
        &format!("[\"-1\", \"-1\", {long}],"),
        1,
    );
    let e = parse_golden(&bad).unwrap_err();
    assert_eq!(e.path, "polytope.vertices[0][2]", "{e}");
}
