//! The integration tests whose code changes with the backend features (`num`, `rug`,
//! `proptest`), as a second test binary that is built only with all of them on
//! (`required-features` in Cargo.toml): `.ci/run` runs it with `--all-features`, after
//! `tests/all.rs` ran every file with the default features.

// Each file declares its own `mod common;` (and some `mod strategies;`), so that it reads as
// a self-contained test crate; the copies are deliberate.
#![allow(clippy::duplicate_mod)]

#[path = "backends.rs"]
mod backends;
#[path = "cdv.rs"]
mod cdv;
#[path = "cone.rs"]
mod cone;
#[path = "hull_props.rs"]
mod hull_props;
#[path = "oracle_proptest.rs"]
mod oracle_proptest;
#[path = "schur.rs"]
mod schur;
