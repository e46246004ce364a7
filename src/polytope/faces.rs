//! The face lattice.
use super::Polytope;
use crate::scalar::Scalar;

/// All non-empty faces of a polyhedron, by dimension.
#[derive(Clone, Debug)]
pub struct FaceLattice {
    /// `faces[k]`: the faces of dimension `k`, each as (sorted vertex indices, sorted ray indices).
    pub faces: Vec<Vec<(Vec<usize>, Vec<usize>)>>,
}

impl FaceLattice {
    pub(crate) fn new<T: Scalar>(_p: &Polytope<T>) -> Self {
        FaceLattice { faces: Vec::new() }
    }
    /// The number of faces of each dimension `0..d`.
    pub fn f_vector(&self) -> Vec<usize> {
        self.faces.iter().map(|f| f.len()).collect()
    }
}
