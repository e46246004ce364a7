//! `polardual draw` (DESIGN.md, "Command line"; `polardual::draw`): the SVG is well-formed
//! XML, has one polygon per dual pyramid, its legend prints the exact coordinates, the dual
//! vertices are drawn where `a_f / ℓ_f(x)` lands after the documented panel transform, and
//! bad input exits 2 with one `error:` line.
#![allow(clippy::needless_range_loop)]

mod common;
use common::{assert_one_line_error, run, temp_dir, write_temp};

/// One element of the document: its name, attributes and the text directly inside it.
#[derive(Debug, Clone)]
struct Element {
    name: String,
    attrs: Vec<(String, String)>,
    text: String,
    /// Indices of the enclosing elements, outermost first.
    parents: Vec<usize>,
}

impl Element {
    fn attr(&self, k: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(a, _)| a == k)
            .map(|(_, v)| v.as_str())
    }
}

/// A small XML well-formedness checker and reader (enough for SVG): a prolog, comments,
/// elements with quoted unique attributes, text with entity references only; every tag
/// closed in order, one root. Panics with the byte offset on malformed input; returns the
/// elements in document order.
fn parse_xml(s: &str) -> Vec<Element> {
    let b = s.as_bytes();
    let mut i = 0;
    let mut out: Vec<Element> = Vec::new();
    let mut stack: Vec<usize> = Vec::new();
    let mut roots = 0;
    let check_entities = |t: &str, at: usize| {
        let mut rest = t;
        while let Some(k) = rest.find('&') {
            let tail = &rest[k..];
            let end = tail.find(';').unwrap_or_else(|| panic!("bad & at {at}"));
            let name = &tail[1..end];
            assert!(
                ["amp", "lt", "gt", "quot", "apos"].contains(&name)
                    || (name.starts_with('#') && name.len() > 1),
                "unknown entity &{name}; at {at}"
            );
            rest = &tail[end + 1..];
        }
    };
    let unescape = |t: &str| {
        t.replace("&lt;", "<")
            .replace("&gt;", ">")
            .replace("&quot;", "\"")
            .replace("&apos;", "'")
            .replace("&amp;", "&")
    };
    let is_name = |c: u8| c.is_ascii_alphanumeric() || b"-_:.".contains(&c);
    while i < b.len() {
        if s[i..].starts_with("<?") {
            assert!(out.is_empty() && i == 0, "a prolog must come first");
            i += s[i..].find("?>").expect("unterminated prolog") + 2;
        } else if s[i..].starts_with("<!--") {
            let end = s[i + 4..].find("-->").expect("unterminated comment");
            assert!(!s[i + 4..i + 4 + end].contains("--"), "-- in a comment");
            i += 4 + end + 3;
        } else if s[i..].starts_with("</") {
            let end = i + s[i..].find('>').expect("unterminated end tag");
            let name = s[i + 2..end].trim();
            let open = stack
                .pop()
                .unwrap_or_else(|| panic!("stray </{name}> at {i}"));
            assert_eq!(out[open].name, name, "mismatched end tag at {i}");
            i = end + 1;
        } else if b[i] == b'<' {
            let start = i;
            i += 1;
            let n0 = i;
            while i < b.len() && is_name(b[i]) {
                i += 1;
            }
            let name = s[n0..i].to_string();
            assert!(!name.is_empty(), "empty tag name at {start}");
            let mut attrs: Vec<(String, String)> = Vec::new();
            let self_closing;
            loop {
                while b[i].is_ascii_whitespace() {
                    i += 1;
                }
                if s[i..].starts_with("/>") {
                    self_closing = true;
                    i += 2;
                    break;
                }
                if b[i] == b'>' {
                    self_closing = false;
                    i += 1;
                    break;
                }
                let a0 = i;
                while is_name(b[i]) {
                    i += 1;
                }
                let key = s[a0..i].to_string();
                assert!(!key.is_empty(), "bad attribute at {i}");
                assert_eq!(b[i], b'=', "attribute {key} without = at {i}");
                i += 1;
                let q = b[i];
                assert!(q == b'"' || q == b'\'', "unquoted attribute {key} at {i}");
                let end = i + 1 + s[i + 1..].find(q as char).expect("unterminated value");
                let value = &s[i + 1..end];
                assert!(!value.contains('<'), "< in attribute {key} at {i}");
                check_entities(value, i);
                assert!(
                    attrs.iter().all(|(k, _)| *k != key),
                    "duplicate attribute {key} at {i}"
                );
                attrs.push((key, unescape(value)));
                i = end + 1;
            }
            if stack.is_empty() {
                roots += 1;
            }
            out.push(Element {
                name,
                attrs,
                text: String::new(),
                parents: stack.clone(),
            });
            if !self_closing {
                stack.push(out.len() - 1);
            }
        } else {
            let end = s[i..].find('<').map_or(b.len(), |k| i + k);
            let t = &s[i..end];
            check_entities(t, i);
            match stack.last() {
                Some(&top) => out[top].text.push_str(&unescape(t)),
                None => assert!(t.trim().is_empty(), "text outside the root at {i}"),
            }
            i = end;
        }
    }
    assert!(stack.is_empty(), "unclosed elements");
    assert_eq!(roots, 1, "one root element");
    assert_eq!(out[0].name, "svg");
    out
}

/// The panel transform of the `<g id=...>` (the documented `data-scale`, `data-x0`,
/// `data-y0`): `(u, v) ↦ (x0 + scale·u, y0 − scale·v)`.
fn frame(doc: &[Element], id: &str) -> (usize, f64, f64, f64) {
    let k = doc
        .iter()
        .position(|e| e.attr("id") == Some(id))
        .unwrap_or_else(|| panic!("no element with id {id}"));
    let f = |a: &str| doc[k].attr(a).unwrap().parse::<f64>().unwrap();
    (k, f("data-scale"), f("data-x0"), f("data-y0"))
}

fn in_panel(doc: &[Element], k: usize, e: &Element) -> bool {
    let _ = doc;
    e.parents.contains(&k)
}

fn points(e: &Element) -> Vec<(f64, f64)> {
    e.attr("points")
        .unwrap()
        .split_whitespace()
        .map(|p| {
            let (a, b) = p.split_once(',').unwrap();
            (a.parse().unwrap(), b.parse().unwrap())
        })
        .collect()
}

/// Pixel coordinates are printed with 2 decimals.
const PIXEL: f64 = 0.0051;

fn close(a: (f64, f64), b: (f64, f64)) -> bool {
    (a.0 - b.0).abs() <= PIXEL && (a.1 - b.1).abs() <= PIXEL
}

/// `a` and `b` are the same set of pixels (up to the printing).
fn same_set(a: &[(f64, f64)], b: &[(f64, f64)]) -> bool {
    a.len() == b.len()
        && a.iter().all(|p| b.iter().any(|q| close(*p, *q)))
        && b.iter().all(|p| a.iter().any(|q| close(*p, *q)))
}

fn draw(file: &str, extra: &[&str]) -> (std::process::Output, String) {
    let out = temp_dir().join("out.svg");
    let out_s = out.display().to_string();
    let mut args = vec!["draw", file];
    args.extend_from_slice(extra);
    args.extend_from_slice(&["-o", &out_s]);
    let o = run(&args);
    let svg = std::fs::read_to_string(&out).unwrap_or_default();
    (o, svg)
}

const SQUARE: &str = "V-representation\nbegin\n4 3 integer\n1 0 0\n1 1 0\n1 1 1\n1 0 1\nend\n";

#[test]
fn square_pyramids_legend_and_transform() {
    let f = write_temp("square.ext", SQUARE);
    let (o, svg) = draw(&f, &["--at", "1/4,1/2"]);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    assert!(o.stdout.is_empty() && o.stderr.is_empty());
    let doc = parse_xml(&svg);
    // By hand: on the unit square Wachspress coordinates are bilinear (MATH.md, the box
    // case), so at x = (1/4, 1/2): b_0 = (1 − 1/4)(1 − 1/2) = 3/8 at (0,0),
    // b_1 = (1/4)(1/2) = 1/8 at (1,0), b_2 = 1/8 at (1,1), b_3 = (3/4)(1/2) = 3/8 at (0,1)
    let want = ["3/8", "1/8", "1/8", "3/8"];
    let legend: Vec<&Element> = doc
        .iter()
        .filter(|e| e.attr("class") == Some("coordinate"))
        .collect();
    assert_eq!(legend.len(), 4);
    for e in &legend {
        let i: usize = e.attr("data-vertex").unwrap().parse().unwrap();
        assert_eq!(e.attr("data-value"), Some(want[i]), "b_{i}");
        assert!(
            e.text.contains(&format!("v{i}: b = {} ", want[i])),
            "{}",
            e.text
        );
    }
    // The dual vertices a_f/ℓ_f(x), by hand: x ≥ 0 is −y_1 ≤ 0 with ℓ = 1/4, so (−4, 0);
    // x ≤ 1: (1, 0)/(3/4) = (4/3, 0); y ≥ 0: (0, −1)/(1/2) = (0, −2); y ≤ 1: (0, 2).
    let (dual, s, x0, y0) = frame(&doc, "dual");
    let px = |u: f64, v: f64| (x0 + s * u, y0 - s * v);
    let dual_vertices = [
        px(-4.0, 0.0),
        px(4.0 / 3.0, 0.0),
        px(0.0, -2.0),
        px(0.0, 2.0),
    ];
    let drawn: Vec<(f64, f64)> = doc
        .iter()
        .filter(|e| e.attr("class") == Some("dual-vertex") && in_panel(&doc, dual, e))
        .map(|e| {
            (
                e.attr("cx").unwrap().parse().unwrap(),
                e.attr("cy").unwrap().parse().unwrap(),
            )
        })
        .collect();
    assert!(same_set(&drawn, &dual_vertices), "{drawn:?}");
    let outline = doc
        .iter()
        .find(|e| e.attr("id") == Some("dual-polygon"))
        .unwrap();
    assert!(same_set(&points(outline), &dual_vertices));
    // One pyramid per vertex: conv(0, p_f, p_g) for the two edges f, g at v_i.
    let origin = px(0.0, 0.0);
    let (left, right, bottom, top) = (
        dual_vertices[0],
        dual_vertices[1],
        dual_vertices[2],
        dual_vertices[3],
    );
    let pyramids_by_hand = [
        [origin, left, bottom],  // v_0 = (0,0): x ≥ 0 and y ≥ 0
        [origin, right, bottom], // v_1 = (1,0)
        [origin, right, top],    // v_2 = (1,1)
        [origin, left, top],     // v_3 = (0,1)
    ];
    let pyramids: Vec<&Element> = doc
        .iter()
        .filter(|e| e.name == "polygon" && e.attr("class") == Some("pyramid"))
        .collect();
    assert_eq!(pyramids.len(), 4);
    let mut seen = [false; 4];
    for e in pyramids {
        assert!(in_panel(&doc, dual, e));
        let i: usize = e.attr("data-vertex").unwrap().parse().unwrap();
        assert!(!seen[i]);
        seen[i] = true;
        assert!(same_set(&points(e), &pyramids_by_hand[i]), "pyramid {i}");
    }
    // The primal panel: P's vertices and x in world coordinates.
    let (primal, s, x0, y0) = frame(&doc, "primal");
    let px = |u: f64, v: f64| (x0 + s * u, y0 - s * v);
    let p = doc.iter().find(|e| e.attr("id") == Some("P")).unwrap();
    assert!(in_panel(&doc, primal, p));
    assert!(same_set(
        &points(p),
        &[px(0.0, 0.0), px(1.0, 0.0), px(1.0, 1.0), px(0.0, 1.0)]
    ));
    let x = doc.iter().find(|e| e.attr("id") == Some("x")).unwrap();
    let xy = (
        x.attr("cx").unwrap().parse().unwrap(),
        x.attr("cy").unwrap().parse().unwrap(),
    );
    assert!(close(xy, px(0.25, 0.5)));
    // equal coordinates get equal shades, unequal ones different shades
    let fill = |i: usize| {
        doc.iter()
            .find(|e| {
                e.attr("class") == Some("pyramid") && e.attr("data-vertex") == Some(&i.to_string())
            })
            .and_then(|e| e.attr("fill"))
            .unwrap()
            .to_string()
    };
    assert_eq!(fill(0), fill(3));
    assert_eq!(fill(1), fill(2));
    assert_ne!(fill(0), fill(1));
}

#[test]
fn triangle_default_point_is_the_centroid() {
    // a triangle: Wachspress coordinates are barycentric (MATH.md, reproduction of simplex
    // coordinates); the default x is the vertex centroid, where each is 1/3
    let f = write_temp(
        "tri.ext",
        "V-representation\nbegin\n3 3 integer\n1 0 0\n1 3 0\n1 0 3\nend\n",
    );
    let (o, svg) = draw(&f, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let doc = parse_xml(&svg);
    let values: Vec<&str> = doc
        .iter()
        .filter(|e| e.attr("class") == Some("coordinate"))
        .map(|e| e.attr("data-value").unwrap())
        .collect();
    assert_eq!(values, ["1/3", "1/3", "1/3"]);
    assert_eq!(
        doc.iter()
            .filter(|e| e.attr("class") == Some("pyramid"))
            .count(),
        3
    );
    // and at x = (1, 1/2): b = (1 − x − y, x, y)/… with the triangle of side 3:
    // b_1 = x/3 = 1/3, b_2 = y/3 = 1/6, b_0 = 1/2
    let (o, svg) = draw(&f, &["--at", "1 1/2"]);
    assert_eq!(o.status.code(), Some(0));
    let doc = parse_xml(&svg);
    let values: Vec<&str> = doc
        .iter()
        .filter(|e| e.attr("class") == Some("coordinate"))
        .map(|e| e.attr("data-value").unwrap())
        .collect();
    assert_eq!(values, ["1/2", "1/3", "1/6"]);
}

#[test]
fn field_contours_follow_the_bilinear_function() {
    let f = write_temp("square.ext", SQUARE);
    let (o, svg) = draw(&f, &["--field", "0", "--grid", "40"]);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let doc = parse_xml(&svg);
    let (_, s, x0, y0) = frame(&doc, "field");
    let marked = doc
        .iter()
        .find(|e| e.attr("class") == Some("vertex") && e.attr("data-vertex") == Some("0"))
        .unwrap();
    let at = (
        marked.attr("cx").unwrap().parse().unwrap(),
        marked.attr("cy").unwrap().parse().unwrap(),
    );
    assert!(close(at, (x0, y0)), "vertex 0 = (0,0) is marked");
    // b_0 = (1 − u)(1 − v) on the unit square (bilinear, by hand). It is linear along
    // the grid lines, so marching squares puts each contour point exactly on the level
    // set, up to f64 rounding and the printed pixel (2 decimals, here 1/12 000 of a unit)
    let contours: Vec<&Element> = doc
        .iter()
        .filter(|e| e.attr("class") == Some("contour"))
        .collect();
    assert_eq!(contours.len(), 9);
    for (k, c) in contours.iter().enumerate() {
        let level: f64 = c.attr("data-level").unwrap().parse().unwrap();
        assert_eq!(level, (k + 1) as f64 / 10.0);
        let d = c.attr("d").unwrap();
        let nums: Vec<f64> = d
            .split(['M', 'L', ' '])
            .filter(|t| !t.is_empty())
            .map(|t| t.parse().unwrap())
            .collect();
        assert!(nums.len() >= 4 && nums.len().is_multiple_of(2));
        for p in nums.chunks(2) {
            let (u, v) = ((p[0] - x0) / s, (y0 - p[1]) / s);
            let b = (1.0 - u) * (1.0 - v);
            assert!((b - level).abs() < 1e-3, "({u}, {v}): {b} vs {level}");
        }
    }
}

#[test]
fn cube_wireframe() {
    let f = write_temp(
        "cube.ext",
        "V-representation\nbegin\n8 4 integer\n1 -1 -1 -1\n1 1 -1 -1\n1 1 1 -1\n1 -1 1 -1\n1 -1 -1 1\n1 1 -1 1\n1 1 1 1\n1 -1 1 1\nend\n",
    );
    let (o, svg) = draw(&f, &["--at", "1/5,1/4,1/3"]);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let doc = parse_xml(&svg);
    let (primal, _, _, _) = frame(&doc, "primal");
    let (dual, s, x0, y0) = frame(&doc, "dual");
    let count = |panel: usize, class: &str| {
        doc.iter()
            .filter(|e| e.attr("class") == Some(class) && in_panel(&doc, panel, e))
            .count()
    };
    // By hand, seen from w = (3, −5, 4): the facets −x, +y, −z face away (normals·w =
    // −3, −5, −4), so the 3 edges between two of them are hidden, 9 seen.
    assert_eq!(count(primal, "hidden-edge"), 3);
    assert_eq!(count(primal, "edge"), 9);
    // the dual of a cube is an octahedron: 12 edges
    assert_eq!(count(dual, "hidden-edge") + count(dual, "edge"), 12);
    // legend: trilinear coordinates b_v = Π (1 + v_k x_k)/8 (MATH.md, box [−1,1]³); e.g.
    // v_0 = (−1,−1,−1): (4/5)(3/4)(2/3)/8 = 1/20, v_6 = (1,1,1): (6/5)(5/4)(4/3)/8 = 1/4
    let want = ["1/20", "3/40", "1/8", "1/12", "1/10", "3/20", "1/4", "1/6"];
    let values: Vec<&str> = doc
        .iter()
        .filter(|e| e.attr("class") == Some("coordinate"))
        .map(|e| e.attr("data-value").unwrap())
        .collect();
    assert_eq!(values, want);
    // dual vertices a_f/ℓ_f(x) for the facets ±e_k·y ≤ 1: ±e_k/(1 ∓ x_k), projected on the
    // documented basis (data-right, data-up)
    let basis = |a: &str| -> Vec<f64> {
        doc[dual]
            .attr(a)
            .unwrap()
            .split_whitespace()
            .map(|t| t.parse().unwrap())
            .collect()
    };
    let (r, up) = (basis("data-right"), basis("data-up"));
    let x = [0.2, 0.25, 1.0 / 3.0];
    let mut want_px = Vec::new();
    for k in 0..3 {
        for sign in [1.0, -1.0] {
            let mut y = [0.0; 3];
            y[k] = sign / (1.0 - sign * x[k]);
            let u: f64 = (0..3).map(|m| y[m] * r[m]).sum();
            let v: f64 = (0..3).map(|m| y[m] * up[m]).sum();
            want_px.push((x0 + s * u, y0 - s * v));
        }
    }
    let drawn: Vec<(f64, f64)> = doc
        .iter()
        .filter(|e| e.attr("class") == Some("dual-vertex"))
        .map(|e| {
            (
                e.attr("cx").unwrap().parse().unwrap(),
                e.attr("cy").unwrap().parse().unwrap(),
            )
        })
        .collect();
    assert!(same_set(&drawn, &want_px), "{drawn:?} vs {want_px:?}");
    // the basis is orthonormal, up is the projection of +z, right ⟂ w
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(p, q)| p * q).sum::<f64>();
    assert!((dot(&r, &r) - 1.0).abs() < 1e-12 && (dot(&up, &up) - 1.0).abs() < 1e-12);
    assert!(dot(&r, &up).abs() < 1e-12 && dot(&r, &[3.0, -5.0, 4.0]).abs() < 1e-12);
    assert!(dot(&up, &[3.0, -5.0, 4.0]).abs() < 1e-12 && up[2] > 0.0);
}

#[test]
fn bad_input_exit_2() {
    let sq = write_temp("square.ext", SQUARE);
    let dir = temp_dir();
    let out = dir.join("o.svg");
    let out_s = out.display().to_string();
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        // x on the boundary: the dual needs an interior point
        (vec!["--at", "0,1/2"], vec!["square.ext", "interior"]),
        // x outside
        (
            vec!["--at", "2,1/2"],
            vec!["square.ext", "not strictly inside"],
        ),
        // wrong length of --at
        (vec!["--at", "1/2"], vec!["--at", "expected 2"]),
        (vec!["--field", "4"], vec!["--field 4", "4 vertices"]),
        (
            vec!["--field", "0", "--at", "2,0"],
            vec!["square.ext", "outside"],
        ),
        (vec!["--field", "0", "--grid", "0"], vec!["grid"]),
        (
            vec!["--max-vertices", "3"],
            vec!["square.ext", "4 vertices", "limit"],
        ),
    ];
    for (extra, needles) in cases {
        let mut args = vec!["draw", sq.as_str()];
        args.extend_from_slice(&extra);
        args.extend_from_slice(&["-o", &out_s]);
        assert_one_line_error(&run(&args), &needles);
        assert!(!out.exists(), "{extra:?} wrote the output");
    }
    // the output is the input: refused before any work, the input untouched
    assert_one_line_error(&run(&["draw", &sq, "-o", &sq]), &["square.ext"]);
    assert_eq!(std::fs::read_to_string(&sq).unwrap(), SQUARE);
    // no -o; -o a directory; -o in a directory that does not exist
    assert_one_line_error(&run(&["draw", &sq]), &["--output"]);
    let d = dir.display().to_string();
    assert_one_line_error(&run(&["draw", &sq, "-o", &d]), &[&d]);
    let missing = dir.join("no-such-dir").join("o.svg");
    assert_one_line_error(
        &run(&["draw", &sq, "-o", missing.to_str().unwrap()]),
        &["no-such-dir"],
    );
    // a polygon too large for f64: refused, not drawn with infinite coordinates
    let huge = write_temp(
        "huge.ext",
        &format!(
            "V-representation\nbegin\n3 3 integer\n1 0 0\n1 1{z} 0\n1 0 1{z}\nend\n",
            z = "0".repeat(400)
        ),
    );
    assert_one_line_error(
        &run(&["draw", &huge, "-o", &out_s]),
        &["huge.ext", "range of f64"],
    );
    // x so close to an edge that the dual vertex a_f/ℓ_f(x) is beyond f64
    let close = format!("1/1{},1/2", "0".repeat(400));
    assert_one_line_error(
        &run(&["draw", &sq, "--at", &close, "-o", &out_s]),
        &["square.ext", "polar dual", "range of f64"],
    );
    // unbounded: the positive quadrant with apex (0,0)
    let quad = write_temp(
        "quadrant.ext",
        "V-representation\nbegin\n3 3 integer\n1 0 0\n0 1 0\n0 0 1\nend\n",
    );
    assert_one_line_error(
        &run(&["draw", &quad, "-o", &out_s]),
        &["quadrant.ext", "bounded", "2 rays"],
    );
    // dimension 4: a 4-simplex
    let s4 = write_temp(
        "simplex4.ext",
        "V-representation\nbegin\n5 5 integer\n1 0 0 0 0\n1 1 0 0 0\n1 0 1 0 0\n1 0 0 1 0\n1 0 0 0 1\nend\n",
    );
    assert_one_line_error(
        &run(&["draw", &s4, "-o", &out_s]),
        &["simplex4.ext", "dimension 4"],
    );
    // --field in 3D
    let t3 = write_temp(
        "tet.ext",
        "V-representation\nbegin\n4 4 integer\n1 0 0 0\n1 1 0 0\n1 0 1 0\n1 0 0 1\nend\n",
    );
    assert_one_line_error(
        &run(&["draw", &t3, "--field", "0", "-o", &out_s]),
        &["tet.ext", "--field", "dimension 3"],
    );
    // a bad file names its line
    let bad = write_temp(
        "bad.ext",
        "V-representation\nbegin\n3 3 integer\n1 0 0\n1 x 0\n1 0 1\nend\n",
    );
    assert_one_line_error(&run(&["draw", &bad, "-o", &out_s]), &["bad.ext:5"]);
    assert!(!out.exists());
}
