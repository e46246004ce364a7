//! The face lattice of a pointed polyhedron, from its vertex/ray–facet incidences.
//!
//! Every non-empty face is the set of generators (vertices and rays) it contains. The
//! faces of dimension `k − 1` inside a `k`-face `F` are the inclusion-maximal proper
//! intersections `F ∩ G` with facets `G` that still contain a vertex (in a pointed
//! polyhedron every non-empty face has a vertex, so an intersection holding rays only is
//! the empty face). Starting from the facets, this yields every level down to the vertices
//! with no linear algebra at all.

use super::bitset::BitSet;
use super::{Polytope, PolytopeError};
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
    /// The face lattice of `p` within a budget of `max_work` units
    /// ([`Polytope::face_lattice_within`]).
    pub(crate) fn new<T: Scalar>(p: &Polytope<T>, max_work: u64) -> Result<Self, PolytopeError> {
        let nv = p.vertices.len();
        let mut levels: Vec<Vec<BitSet>> = vec![Vec::new(); p.dim];
        let mut spent = 0u64;
        face_levels(p, max_work, &mut spent, |k, level| levels[k] = level)?;
        // the index lists: one word per generator of every face, charged before
        let lists: u64 = levels.iter().flatten().map(|s| s.count() as u64 + 2).sum();
        charge_faces(&mut spent, lists, max_work)?;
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
        Ok(FaceLattice { faces })
    }

    /// The number of faces of each dimension `0..d`.
    pub fn f_vector(&self) -> Vec<usize> {
        self.faces.iter().map(|f| f.len()).collect()
    }
}

/// What [`charge_faces`] names in its refusal (the command-line messages key on it).
pub(crate) const FACE_WORK: &str = "the estimated work of the face lattice (for the f-vector)";

/// Charges `cost` units of face-lattice work against `max_work`, before the work.
fn charge_faces(spent: &mut u64, cost: u64, max_work: u64) -> Result<(), PolytopeError> {
    *spent = spent.saturating_add(cost);
    if *spent > max_work {
        return Err(PolytopeError::BudgetExceeded {
            what: FACE_WORK,
            needed: *spent,
            limit: max_work,
        });
    }
    Ok(())
}

/// The faces of `p` level by level, from the facets (dimension `d − 1`) down to the
/// vertices, each level handed to `keep(k, faces of dimension k)` once it is complete and
/// no longer needed for the next one (so that counting the faces keeps two levels in
/// memory, not all of them). Every face is the set of its generators (vertices, then rays
/// offset by the number of vertices).
///
/// The work is charged to `spent` against `max_work` before it is done, in units of one
/// 64-bit word of an incidence set: per face, sorting its generators (one unit a
/// comparison) and listing their facets (one a facet), the intersections with the
/// facets near it (`words` each), the maximality filter of its candidates (`words` per
/// pair), and the storage of each new face (`4 (words + 4)`: a kept face costs at most
/// ~3.5 bytes per unit, so the memory of the faces kept is bounded by the budget too). A
/// polytope can have exponentially many faces in its vertices and facets (the
/// 15-dimensional cut polytope of `K_6` has 32 vertices and 368 facets), and a face's set
/// is as wide as the polytope has generators (35 700 for the dual of the cyclic polytope
/// `C(25, 12)`), so the units count both.
pub(crate) fn face_levels<T: Scalar>(
    p: &Polytope<T>,
    max_work: u64,
    spent: &mut u64,
    mut keep: impl FnMut(usize, Vec<BitSet>),
) -> Result<(), PolytopeError> {
    let d = p.dim;
    if d == 0 {
        return Ok(());
    }
    let nv = p.vertices.len();
    let n = nv + p.rays.len();
    let words = (n as u64).div_ceil(64).max(1);
    // a kept face: its set and its hash-set entry, ~70 bytes for one word (3.5 per unit)
    let stored = 4 * (words + 4);
    charge_faces(
        spent,
        (p.facet_vertices.len() as u64).saturating_mul(stored),
        max_work,
    )?;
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
    let mut level = facets.clone();
    for k in (1..d).rev() {
        let mut next: HashSet<BitSet> = HashSet::new();
        let mut seen = vec![0u32; facets.len()];
        let mut stamp = 0u32;
        for face in &level {
            let size = face.count();
            // a facet cutting a (k−1)-face out of this face contains at least k of its
            // `size` generators, hence one of any `size − k + 1` of them: take the
            // generators on the fewest facets (the sort charged first, one unit a
            // comparison, then the facets of the generators taken)
            let sort = (size as u64).saturating_mul(1 + u64::from((size as u64 + 1).ilog2()));
            charge_faces(spent, sort, max_work)?;
            let mut gens: Vec<usize> = face.iter().collect();
            gens.sort_by_key(|&g| gen_facets[g].len());
            let taken = &gens[..size + 1 - k.min(size)];
            let incident: u64 = taken.iter().map(|&g| gen_facets[g].len() as u64).sum();
            charge_faces(spent, incident, max_work)?;
            stamp += 1;
            let mut near: Vec<usize> = Vec::new();
            for &g in taken {
                for &t in gen_facets[g] {
                    if seen[t] != stamp {
                        seen[t] = stamp;
                        near.push(t);
                    }
                }
            }
            charge_faces(
                spent,
                (near.len() as u64 + 1).saturating_mul(words),
                max_work,
            )?;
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
            let c = cand.len() as u64;
            charge_faces(spent, c.saturating_mul(c).saturating_mul(words), max_work)?;
            cand.sort_by_key(|s| std::cmp::Reverse(s.count()));
            let mut maximal: Vec<BitSet> = Vec::new();
            for s in cand {
                if maximal.iter().all(|m| !s.is_subset(m)) {
                    maximal.push(s);
                }
            }
            // storage, charged for every maximal intersection (some are already in `next`)
            charge_faces(
                spent,
                (maximal.len() as u64).saturating_mul(stored),
                max_work,
            )?;
            next.extend(maximal);
        }
        keep(k, std::mem::replace(&mut level, next.into_iter().collect()));
    }
    keep(0, level);
    Ok(())
}
