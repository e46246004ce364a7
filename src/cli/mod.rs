//! The front end, shaped like ripgrep's `crates/core`: flags in [`args`], one module per
//! command, what they share in [`common`]. Commands parse, call the library and print
//! through `polardual::io`; no mathematics lives here.

pub(crate) mod args;
pub(crate) mod cdv;
pub(crate) mod check;
pub(crate) mod check_golden;
pub(crate) mod common;
pub(crate) mod cone;
pub(crate) mod coords;
pub(crate) mod draw;
pub(crate) mod dual;
pub(crate) mod golden;
pub(crate) mod hull;
pub(crate) mod verify;
