//! # polardual
//!
//! Exact generalized barycentric coordinates by the polar-dual construction of Ju,
//! Schaefer, Warren and Desbrun (SGP 2005), in any dimension, over rational numbers and —
//! through the same generic code — over `f64`.
//!
//! Layers, bottom to top (a module imports only from below): [`scalar`], [`linalg`],
//! [`polytope`], [`coordinates`] (the result types both routes share), [`dual`] and
//! [`wachspress`] (the two routes, which meet only in [`check`]), [`cone`], [`cdv`], [`io`]
//! (readers and writers), [`check`]. See `ARCHITECTURE.md`.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod cdv;
pub mod check;
pub mod cone;
pub mod coordinates;
pub mod corpus;
pub mod draw;
pub mod dual;
pub mod fuzz;
pub mod io;
pub mod linalg;
pub mod locate;
pub mod oracle;
pub mod polytope;
pub mod progress;
pub mod scalar;
#[cfg(feature = "proptest")]
pub mod strategies;
pub mod wachspress;
pub mod wide;

pub use polytope::{Generator, Inequality, Polytope, PolytopeError};
pub use scalar::{ExactInt, ExactScalar, Int, Rational, Scalar};
pub use scalar::{Field, Interval};

/// The examples of `README.md`, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
