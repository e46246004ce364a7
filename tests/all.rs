//! Every integration test of the crate, in one test binary.
//!
//! Each file `tests/NAME.rs` is a module here (`cargo test --release --test all NAME::`
//! runs one file's tests). One binary instead of one per file: each test binary
//! instantiates and optimizes the library's generic code it uses anew (release builds do
//! not share generics across crates), so forty binaries compiled the same
//! `Polytope<Rational>` code forty times. `every_test_file_is_a_module` below fails when a
//! new file is not listed.
//!
//! The shared helpers stay `mod common;` in each file (a module loaded by `#[path]`
//! resolves its own `mod` declarations beside it, so `tests/common/mod.rs` is found);
//! `common::temp_dir` names its directories after the module it is compiled into.

// Each file declares its own `mod common;` (and some `mod strategies;`), so that it reads as
// a self-contained test crate; the copies are deliberate.
#![allow(clippy::duplicate_mod)]

#[path = "backends.rs"]
mod backends;
#[path = "budgets.rs"]
mod budgets;
#[path = "cdv.rs"]
mod cdv;
#[path = "certified.rs"]
mod certified;
#[path = "cli.rs"]
mod cli;
#[path = "cli_cdv_sparse.rs"]
mod cli_cdv_sparse;
#[path = "cli_check.rs"]
mod cli_check;
#[path = "cli_cone_cdv.rs"]
mod cli_cone_cdv;
#[path = "cli_coords.rs"]
mod cli_coords;
#[path = "cli_hostile.rs"]
mod cli_hostile;
#[path = "cli_limits.rs"]
mod cli_limits;
#[path = "cli_safety.rs"]
mod cli_safety;
#[path = "cli_startup.rs"]
mod cli_startup;
#[path = "cli_threads.rs"]
mod cli_threads;
#[path = "cone.rs"]
mod cone;
#[path = "dimension1.rs"]
mod dimension1;
#[path = "draw.rs"]
mod draw;
#[path = "dual.rs"]
mod dual;
#[path = "fuzz_corpus.rs"]
mod fuzz_corpus;
#[path = "golden.rs"]
mod golden;
#[path = "golden_check.rs"]
mod golden_check;
#[path = "hull_expected.rs"]
mod hull_expected;
#[path = "hull_input.rs"]
mod hull_input;
#[path = "hull_props.rs"]
mod hull_props;
#[path = "hull_routes.rs"]
mod hull_routes;
#[path = "inertia.rs"]
mod inertia;
#[path = "interval.rs"]
mod interval;
#[path = "interval_cli.rs"]
mod interval_cli;
#[path = "interval_dual.rs"]
mod interval_dual;
#[path = "io.rs"]
mod io;
#[path = "io_number_fast.rs"]
mod io_number_fast;
#[path = "io_print.rs"]
mod io_print;
#[path = "io_report.rs"]
mod io_report;
#[path = "linalg.rs"]
mod linalg;
#[path = "locate.rs"]
mod locate;
#[path = "oracle.rs"]
mod oracle;
#[path = "oracle_merge.rs"]
mod oracle_merge;
#[path = "oracle_proptest.rs"]
mod oracle_proptest;
#[path = "polytope.rs"]
mod polytope;
#[path = "schur.rs"]
mod schur;
#[path = "verify.rs"]
mod verify;
#[path = "wachspress.rs"]
mod wachspress;
#[path = "wachspress_int.rs"]
mod wachspress_int;
#[path = "wachspress_props.rs"]
mod wachspress_props;
#[path = "wide2d.rs"]
mod wide2d;

/// Fails when a file `tests/NAME.rs` is not declared above (it would silently never run).
#[test]
fn every_test_file_is_a_module() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests");
    let this = std::fs::read_to_string(dir.join("all.rs")).expect("tests/all.rs");
    let mut missing = Vec::new();
    for entry in std::fs::read_dir(&dir).expect("tests/") {
        let name = entry
            .expect("entry")
            .file_name()
            .to_string_lossy()
            .into_owned();
        if let Some(stem) = name.strip_suffix(".rs") {
            let root = matches!(stem, "all" | "all_features" | "num_only");
            if !root && !this.contains(&format!("#[path = \"{name}\"]\nmod {stem};")) {
                missing.push(name);
            }
        }
    }
    assert!(
        missing.is_empty(),
        "tests/all.rs does not declare {missing:?}"
    );
}
