//! The permissive-licence build's test binary: `tests/polytope.rs` with num-rational as the
//! only exact backend (`.ci/run`: `--no-default-features --features num`). Built only when the
//! `num` feature is on (`required-features` in Cargo.toml).

#[path = "polytope.rs"]
mod polytope;
