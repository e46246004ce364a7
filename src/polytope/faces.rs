//! The face lattice of a pointed polyhedron, from its vertex/ray–facet incidences.
//!
//! Every non-empty face is the set of generators (vertices and rays) it contains. The
//! faces of dimension `k − 1` inside a `k`-face `F` are the inclusion-maximal proper
//! intersections `F ∩ G` with facets `G` that still contain a vertex (in a pointed
//! polyhedron every non-empty face has a vertex, so an intersection holding rays only is
//! the empty face). Starting from the facets, this yields every level down to the vertices
//! with no linear algebra at all.

use super::bitset::BitSet;
use super::Polytope;
use crate::scalar::Scalar;
use std::collections::HashSet;

/// All non-empty proper faces of a polyhedron, by dimension.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FaceLattice {
    /// `faces[k]`: the faces of dimension `k` (`0 ≤ k < d`), each as (sorted vertex
    /// indices, sorted ray indices), sorted.
    pub faces: Vec<Vec<(Vec<usize>, Vec<usize>)>>,
}

impl FaceLattice {
    pub(crate) fn new<T: Scalar>(p: &Polytope<T>) -> Self {
        let d = p.dim;
        let nv = p.vertices.len();
        let n = nv + p.rays.len();
        let facets: Vec<BitSet> = p
            .facet_vertices
            .iter()
            .zip(&p.facet_rays)
            .map(|(vs, rs)| {
                BitSet::from_indices(n, vs.iter().copied().chain(rs.iter().map(|r| nv + r)))
            })
            .collect();
        let gen_facets: Vec<&Vec<usize>> = p.vertex_facets.iter().chain(&p.ray_facets).collect();
        let has_vertex = |s: &BitSet| s.iter().next().is_some_and(|i| i < nv);
        let mut levels: Vec<Vec<BitSet>> = vec![Vec::new(); d];
        if d == 0 {
            return FaceLattice { faces: Vec::new() };
        }
        levels[d - 1] = facets.clone();
        for k in (1..d).rev() {
            let mut next: HashSet<BitSet> = HashSet::new();
            let mut seen = vec![0u32; facets.len()];
            let mut stamp = 0u32;
            for face in &levels[k] {
                let size = face.count();
                // a facet cutting a (k−1)-face out of this face contains at least k of its
                // `size` generators, hence one of any `size − k + 1` of them: take the
                // generators on the fewest facets
                let mut gens: Vec<usize> = face.iter().collect();
                gens.sort_by_key(|&g| gen_facets[g].len());
                stamp += 1;
                let mut near: Vec<usize> = Vec::new();
                for &g in &gens[..size + 1 - k.min(size)] {
                    for &t in gen_facets[g] {
                        if seen[t] != stamp {
                            seen[t] = stamp;
                            near.push(t);
                        }
                    }
                }
                // a (k−1)-face has at least k generators: count before building the set
                let mut cand: Vec<BitSet> = near
                    .iter()
                    .map(|&t| &facets[t])
                    .filter(|g| (k..size).contains(&face.and_count(g)))
                    .map(|g| face.and(g))
                    .filter(has_vertex)
                    .collect::<HashSet<_>>()
                    .into_iter()
                    .collect();
                cand.sort_by_key(|s| std::cmp::Reverse(s.count()));
                let mut maximal: Vec<BitSet> = Vec::new();
                for s in cand {
                    if maximal.iter().all(|m| !s.is_subset(m)) {
                        maximal.push(s);
                    }
                }
                next.extend(maximal);
            }
            levels[k - 1] = next.into_iter().collect();
        }
        let faces = levels
            .into_iter()
            .map(|level| {
                let mut out: Vec<(Vec<usize>, Vec<usize>)> = level
                    .iter()
                    .map(|s| {
                        let (vs, rs): (Vec<usize>, Vec<usize>) = s.iter().partition(|&i| i < nv);
                        (vs, rs.into_iter().map(|i| i - nv).collect())
                    })
                    .collect();
                out.sort();
                out
            })
            .collect();
        FaceLattice { faces }
    }

    /// The number of faces of each dimension `0..d`.
    pub fn f_vector(&self) -> Vec<usize> {
        self.faces.iter().map(|f| f.len()).collect()
    }
}
