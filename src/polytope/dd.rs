//! The double description method over big integers.
use super::{Generator, Inequality, Limits, Polytope, PolytopeError};
use crate::scalar::ExactScalar;

pub(crate) fn from_generators<Q: ExactScalar>(_rows: &[Generator<Q>], _l: &Limits) -> Result<Polytope<Q>, PolytopeError> {
    Err(PolytopeError::Empty)
}
pub(crate) fn from_inequalities<Q: ExactScalar>(_rows: &[Inequality<Q>], _l: &Limits) -> Result<Polytope<Q>, PolytopeError> {
    Err(PolytopeError::Empty)
}
