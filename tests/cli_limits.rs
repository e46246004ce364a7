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
