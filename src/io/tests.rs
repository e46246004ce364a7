//! Unit tests that need crate-private access (a hand-built `Polytope` for the writers).
