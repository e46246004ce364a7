//! Judging another implementation's numbers (issue 10). This placeholder holds only the
//! golden files; the `oracle` branch provides the rest of the module.

pub mod golden;
