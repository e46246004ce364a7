//! Size limits on user input (DESIGN.md, "Bad input is a first-class case"): the
//! triangulations behind `coords` (Warren's closed form) and `dual` grow like `k!` on
//! cubical faces, so both refuse, with exit 2 and one line, inputs beyond
//! `--max-simplices` instead of running for hours.

mod common;
use common::{assert_one_line_error, run, write_temp};

/// The cross-polytope `conv(±e_k)` in `d` dimensions as a cdd `.ext` file.
fn cross(d: usize) -> String {
    let mut s = format!("V-representation\nbegin\n{} {} integer\n", 2 * d, d + 1);
    for k in 0..d {
        for sign in [1, -1] {
            let row: Vec<String> = (0..d)
                .map(|j| if j == k { sign.to_string() } else { "0".into() })
                .collect();
            s.push_str(&format!("1 {}\n", row.join(" ")));
        }
    }
    s.push_str("end\n");
    s
}

const CUBE: &str = "V-representation\nbegin\n8 4 integer\n1 -1 -1 -1\n1 1 -1 -1\n1 -1 1 -1\n1 1 1 -1\n1 -1 -1 1\n1 1 -1 1\n1 -1 1 1\n1 1 1 1\nend\n";

#[test]
fn coords_simplex_budget_is_exact() {
    // Every vertex figure of the 3-cube is a triangle: one simplex per vertex, 8 in all
    // (by hand), so a budget of 8 suffices and 7 does not.
    let f = write_temp("limit_cube.ext", CUBE);
    let ok = run(&["coords", &f, "--at", "0,0,0", "--max-simplices", "8"]);
    assert_eq!(ok.status.code(), Some(0));
    let o = run(&["coords", &f, "--at", "0,0,0", "--max-simplices", "7"]);
    assert_one_line_error(
        &o,
        &["limit_cube.ext", "more than 7 simplices", "--max-simplices"],
    );
}

#[test]
fn coords_refuses_the_10_cross_polytope_quickly() {
    // Each vertex figure of the 10-cross-polytope is combinatorially dual to a 9-cube:
    // 9! = 362 880 simplices for one vertex alone, beyond the default 250 000.
    let f = write_temp("cross10.ext", &cross(10));
    let at = ["1/40"; 10].join(",");
    let o = run(&["coords", &f, "--at", &at]);
    assert_one_line_error(&o, &["cross10.ext", "more than 250000 simplices"]);
}

#[test]
fn coords_refuses_the_12_cross_polytope_at_vertex_0() {
    // The polar of the vertex figure at vertex 0 (the 11-cross-polytope: 22 vertices,
    // 2^11 = 2048 facets) is the 11-cube, 11! simplices: the count, taken before any
    // triangulation is built, passes the default 250 000 inside vertex 0.
    let f = write_temp("cross12.ext", &cross(12));
    let at = ["1/100"; 12].join(",");
    let o = run(&["coords", &f, "--at", &at]);
    assert_one_line_error(
        &o,
        &[
            "cross12.ext",
            "more than 250000 simplices",
            "before any triangulation is built",
            "at vertex 0, whose vertex figure has dimension 11, 22 vertices",
            "and 2048 facets",
            "--max-simplices",
        ],
    );
}

#[test]
fn dual_refuses_the_9_cross_polytope_quickly() {
    // Its dual is the 9-cube: 8! = 40 320 simplices per dual facet, 18 facets, and 9! for
    // the dual itself — over 10⁶ in all.
    let f = write_temp("cross9.ext", &cross(9));
    let o = run(&["dual", &f]);
    assert_one_line_error(&o, &["cross9.ext", "more than 250000 simplices"]);
    // The 4-cross-polytope is fine: 8 dual facets (3-cubes, 6 simplices each) and the
    // 4-cube (24): 72 simplices.
    let f = write_temp("cross4.ext", &cross(4));
    assert_eq!(
        run(&["dual", &f, "--max-simplices", "72"]).status.code(),
        Some(0)
    );
    assert_one_line_error(
        &run(&["dual", &f, "--max-simplices", "71"]),
        &["more than 71"],
    );
}

/// The octahedron ±e_k: 0 is interior, every vertex lies on 4 facets and has 4 edges.
fn octahedron() -> String {
    cross(3)
}

#[test]
fn cdv_budgets_are_exact_and_name_their_flags() {
    // At each vertex of the octahedron the tangent cone has 4 rays (not simple), and the
    // polar dual of its cone is a pyramid with apex 0 over a quadrilateral: 2 triangles
    // for the apex's dual facet, 1 for each of the 4 side facets, 2 tetrahedra for the
    // pyramid pulled from a base vertex — 8 per vertex, 48 for the 6 vertices (by hand,
    // as in tests/budgets.rs): 48 passes, 47 fails.
    let f = write_temp("oct.ext", &octahedron());
    let ok = run(&["cdv", &f, "--max-simplices", "48"]);
    assert_eq!(ok.status.code(), Some(0), "{}", common::stderr(&ok));
    let o = run(&["cdv", &f, "--max-simplices", "47"]);
    assert_one_line_error(
        &o,
        &["oct.ext", "more than 47 simplices", "--max-simplices"],
    );
    // 4 facets at every vertex (the 4 sign patterns of the other two coordinates)
    let ok = run(&["cdv", &f, "--max-facets-at-vertex", "4"]);
    assert_eq!(ok.status.code(), Some(0));
    let o = run(&["cdv", &f, "--max-facets-at-vertex", "3"]);
    assert_one_line_error(&o, &["lies on 4 facets", "--max-facets-at-vertex"]);
}

#[test]
fn the_hull_work_budget_stops_before_the_step_and_names_its_flag() {
    // Any double description run charges its first step before doing it, so a budget of
    // 1 unit refuses the 4-cross-polytope in every command that builds a hull.
    let f = write_temp("cross4.ext", &cross(4));
    for cmd in [
        vec!["hull", f.as_str()],
        vec!["dual", f.as_str()],
        vec!["cdv", f.as_str()],
        vec!["coords", f.as_str(), "--at", "0,0,0,0"],
    ] {
        let mut args = cmd.clone();
        args.extend(["--max-dd-work", "1"]);
        let o = run(&args);
        assert_one_line_error(&o, &["cross4.ext", "max_dd_work", "--max-dd-work N"]);
    }
    // the default lets it through: 2^4 = 16 facets
    let o = run(&["hull", &f]);
    assert_eq!(o.status.code(), Some(0));
    assert!(
        common::stdout(&o).contains("16 5 integer"),
        "{}",
        common::stdout(&o)
    );
    // A bounded polygon takes the O(n log n) hull, which the DD budget does not bound.
    let sq = write_temp(
        "sq.ext",
        "V-representation\nbegin\n4 3 integer\n1 0 0\n1 1 0\n1 0 1\n1 1 1\nend\n",
    );
    assert_eq!(
        run(&["hull", &sq, "--max-dd-work", "1"]).status.code(),
        Some(0)
    );
}

#[test]
fn the_intermediate_ray_limit_names_its_flag() {
    // The 4-cross-polytope's double description keeps more than 2 rays at some step.
    let f = write_temp("cross4.ext", &cross(4));
    let o = run(&["hull", &f, "--max-dd-rays", "2"]);
    assert_one_line_error(&o, &["cross4.ext", "--max-dd-rays N"]);
}

#[test]
fn inertia_budgets_refuse_before_the_elimination_and_name_their_flags() {
    // A budget of 0 multiply-adds refuses any exact L D Lᵀ of the octahedron (6 × 6, its
    // symbolic elimination needs at least one operation); --no-inertia still answers.
    let f = write_temp("oct.ext", &octahedron());
    let o = run(&["cdv", &f, "--inertia", "ldl", "--max-ldl-operations", "0"]);
    assert_one_line_error(&o, &["oct.ext", "multiply-adds", "--max-ldl-operations"]);
    let o = run(&["cdv", &f, "--no-inertia", "--max-ldl-operations", "0"]);
    assert_eq!(o.status.code(), Some(0));
    // The Schur route charges its dense elimination before it starts: 0 refuses it.
    let o = run(&["cdv", &f, "--inertia", "schur", "--max-schur-work", "0"]);
    assert_one_line_error(&o, &["oct.ext", "--max-schur-work"]);
    // the defaults certify (1, 3, 2) (MATH.md: the octahedron's M is its adjacency matrix)
    let o = run(&["cdv", &f]);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    assert!(common::stdout(&o).contains("inertia positive 1 zero 3 negative 2"));
}

#[test]
fn the_face_lattice_budget_of_hull_json_refuses_before_the_work_and_names_its_flag() {
    // `hull --out json` reports the f-vector, which needs the whole face lattice. The
    // 4-cross-polytope's f-vector by hand: 8 vertices ±e_k; 24 edges (the C(8, 2) = 28
    // pairs but the 4 antipodal ones); 32 triangles (3 of the 4 axes, 2^3 signs); 16
    // facets (one per sign vector).
    let f = write_temp("facework_cross4.ext", &cross(4));
    let o = run(&["hull", &f, "--out", "json"]);
    let j = common::json_ok(&o);
    assert_eq!(j["f_vector"], serde_json::json!([8, 24, 32, 16]));
    // The first charge, before any face is built, is the facets' own storage: 16 facets
    // × 4 (1 word of 8 generators + 4) = 320 units, so 319 refuses at once.
    let o = run(&["hull", &f, "--out", "json", "--max-face-work", "319"]);
    assert_one_line_error(
        &o,
        &["facework_cross4.ext", "face lattice", "--max-face-work N"],
    );
    assert!(
        common::stdout(&o).is_empty(),
        "nothing printed before the refusal"
    );
    // the cdd outputs need no face lattice: the budget does not apply to them
    let o = run(&["hull", &f, "--max-face-work", "0"]);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    assert!(common::stdout(&o).contains("16 5 integer"));
    // The 12-cross-polytope has 3^12 − 1 = 531 440 faces (a face is a choice of sign or
    // absence per axis, not all absent), 4 096 of them facets, each meeting ~2 000 others
    // at a vertex: a budget of 10^5 units refuses it while the ridges of its first facets
    // are found, long before the lattice is built.
    let f = write_temp("facework_cross12.ext", &cross(12));
    let o = run(&["hull", &f, "--out", "json", "--max-face-work", "100000"]);
    assert_one_line_error(
        &o,
        &["facework_cross12.ext", "would reach", "--max-face-work N"],
    );
}
