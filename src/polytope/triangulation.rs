//! Combinatorial pulling triangulations of bounded polytopes given by their facet sets.
//!
//! A bounded polytope `Q` is described only combinatorially: its vertices are labels
//! (`usize`) and `facets[t]` is the sorted label set of facet `t`. The faces of a face `F`
//! are the inclusion-maximal proper non-empty intersections `F ∩ facets[t]`, so the
//! recursion needs nothing else. The pulling triangulation of a `k`-face `F` picks one
//! label `a` of `F` (the smallest, or the largest) and cones `a` over the pulling
//! triangulations of the facets of `F` that miss `a`. Because it is defined from the
//! combinatorics alone, it is a valid triangulation of every geometric realization of the
//! same combinatorial type — which is what lets the Wachspress closed form precompute one
//! triangulation per vertex figure and reuse it for every point inside the polytope.

use std::collections::HashMap;

/// Which vertex a pulling triangulation pulls in each face.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pull {
    /// The smallest label of the face.
    Min,
    /// The largest label of the face.
    Max,
}

fn intersect(a: &[usize], b: &[usize]) -> Vec<usize> {
    let (mut i, mut j, mut out) = (0, 0, Vec::new());
    while i < a.len() && j < b.len() {
        match a[i].cmp(&b[j]) {
            std::cmp::Ordering::Less => i += 1,
            std::cmp::Ordering::Greater => j += 1,
            std::cmp::Ordering::Equal => {
                out.push(a[i]);
                i += 1;
                j += 1;
            }
        }
    }
    out
}

fn is_subset(a: &[usize], b: &[usize]) -> bool {
    intersect(a, b).len() == a.len()
}

/// The facets of the face `face` (sorted labels) of a bounded polytope with facet sets
/// `facets`: the maximal proper non-empty intersections with the facets.
pub fn subfaces(face: &[usize], facets: &[Vec<usize>]) -> Vec<Vec<usize>> {
    let mut cand: Vec<Vec<usize>> = facets
        .iter()
        .map(|t| intersect(face, t))
        .filter(|s| !s.is_empty() && s.len() < face.len())
        .collect();
    cand.sort_by_key(|s| std::cmp::Reverse(s.len()));
    cand.dedup();
    let mut out: Vec<Vec<usize>> = Vec::new();
    for s in cand {
        if !out.contains(&s) && out.iter().all(|m| !is_subset(&s, m)) {
            out.push(s);
        }
    }
    out
}

/// The pulling triangulation of the `k`-dimensional face `face` (sorted labels) of a
/// bounded polytope with facet label sets `facets`: a list of `(k+1)`-label simplices
/// (each sorted), whose union is the face and whose interiors are disjoint.
///
/// The labels of a `0`-face are a single vertex. Cost: one level of [`subfaces`] per
/// recursion step; fine for vertex figures, which are small.
pub fn pulling_triangulation(
    face: &[usize],
    k: usize,
    facets: &[Vec<usize>],
    pull: Pull,
) -> Vec<Vec<usize>> {
    let mut budget = usize::MAX;
    pulling_triangulation_within(face, k, facets, pull, &mut budget)
        .expect("an unbounded budget is never exhausted")
}

/// [`pulling_triangulation`] with a work budget: `None` as soon as more than `*budget`
/// simplices would be produced; otherwise the triangulation, with `*budget` reduced by its
/// size. The simplex count of a pulling triangulation can grow like `k!` (a `k`-cube has
/// `k!` simplices), so callers that see user input pass a budget.
pub fn pulling_triangulation_within(
    face: &[usize],
    k: usize,
    facets: &[Vec<usize>],
    pull: Pull,
    budget: &mut usize,
) -> Option<Vec<Vec<usize>>> {
    if k == 0 || face.len() == k + 1 {
        // a vertex, or a simplex (k+1 affinely independent labels)
        *budget = budget.checked_sub(1)?;
        return Some(vec![face.to_vec()]);
    }
    let a = match pull {
        Pull::Min => face[0],
        Pull::Max => face[face.len() - 1],
    };
    let mut out = Vec::new();
    for sub in subfaces(face, facets) {
        if sub.binary_search(&a).is_ok() {
            continue;
        }
        for mut s in pulling_triangulation_within(&sub, k - 1, facets, pull, budget)? {
            s.push(a);
            s.sort_unstable();
            out.push(s);
        }
    }
    Some(out)
}

/// The number of simplices of pulling triangulations, counted without building them and
/// memoized on faces (one counter per [`Pull`] rule, shared by many faces of the same
/// polytope): a `k`-cube's `k!` simplices cost about `3^k` face visits, and a count that
/// passes its cap stops at once. The count of a face depends only on its label set and
/// the rule, not on which list of sets is passed, as long as that list contains the
/// face's facets (as in [`pulling_triangulation`]); so faces shared by several vertex
/// figures or dual facets are counted once.
#[derive(Clone, Debug)]
pub struct PullingCounter {
    pull: Pull,
    memo: HashMap<Vec<usize>, usize>,
}

impl PullingCounter {
    /// A counter for pulling triangulations by `pull`, with an empty memo.
    pub fn new(pull: Pull) -> Self {
        PullingCounter {
            pull,
            memo: HashMap::new(),
        }
    }

    /// The number of simplices of `pulling_triangulation(face, k, facets, pull)` if it is
    /// at most `cap`, else `None` (as soon as the partial count passes `cap`; nothing is
    /// memoized for the faces whose count was cut short).
    ///
    /// ```
    /// use polardual::polytope::triangulation::{PullingCounter, Pull};
    /// // a square (edges {0,1},{1,2},{2,3},{0,3}) is cut into 2 triangles
    /// let sq = vec![vec![0, 1], vec![1, 2], vec![2, 3], vec![0, 3]];
    /// let mut c = PullingCounter::new(Pull::Min);
    /// assert_eq!(c.count(&[0, 1, 2, 3], 2, &sq, 2), Some(2));
    /// assert_eq!(c.count(&[0, 1, 2, 3], 2, &sq, 1), None);
    /// ```
    pub fn count(
        &mut self,
        face: &[usize],
        k: usize,
        facets: &[Vec<usize>],
        cap: usize,
    ) -> Option<usize> {
        if k == 0 || face.len() == k + 1 {
            return (cap >= 1).then_some(1);
        }
        if let Some(&c) = self.memo.get(face) {
            return (c <= cap).then_some(c);
        }
        let a = match self.pull {
            Pull::Min => face[0],
            Pull::Max => face[face.len() - 1],
        };
        let mut total = 0usize;
        for sub in subfaces(face, facets) {
            if sub.binary_search(&a).is_ok() {
                continue;
            }
            total += self.count(&sub, k - 1, facets, cap - total)?;
        }
        self.memo.insert(face.to_vec(), total);
        Some(total)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_and_cube() {
        // square with vertices 0..4 in cyclic order: edges {0,1},{1,2},{2,3},{0,3}
        let sq = vec![vec![0, 1], vec![1, 2], vec![2, 3], vec![0, 3]];
        let t = pulling_triangulation(&[0, 1, 2, 3], 2, &sq, Pull::Min);
        assert_eq!(t, vec![vec![0, 1, 2], vec![0, 2, 3]]);
        let t = pulling_triangulation(&[0, 1, 2, 3], 2, &sq, Pull::Max);
        assert_eq!(t.len(), 2);
        // the 3-cube (vertex = 3-bit mask): 6 facets; a pulling triangulation has 6 tetrahedra
        // (pulling vertex 0 cones over the 3 facets missing it, each cut into 2 triangles)
        let cube: Vec<Vec<usize>> = (0..3)
            .flat_map(|k| {
                [0, 1].map(|b| (0..8).filter(|m| (m >> k) & 1 == b).collect::<Vec<usize>>())
            })
            .collect();
        let t = pulling_triangulation(&(0..8).collect::<Vec<_>>(), 3, &cube, Pull::Min);
        assert_eq!(t.len(), 6);
        assert!(t.iter().all(|s| s.len() == 4 && s[0] == 0));
    }

    #[test]
    fn counts_equal_the_triangulations() {
        // k-cubes (vertex = k-bit mask, facets x_j = 0 / x_j = 1): a pulling triangulation
        // has k! simplices (pulling 0 cones over the k facets x_j = 1, each a (k−1)-cube),
        // so 1, 2, 6, 24, 120 for k = 1..5
        for (k, fact) in [(1usize, 1usize), (2, 2), (3, 6), (4, 24), (5, 120)] {
            let n = 1usize << k;
            let cube: Vec<Vec<usize>> = (0..k)
                .flat_map(|j| {
                    [0, 1].map(|b| (0..n).filter(|m| (m >> j) & 1 == b).collect::<Vec<usize>>())
                })
                .collect();
            let all: Vec<usize> = (0..n).collect();
            for pull in [Pull::Min, Pull::Max] {
                let t = pulling_triangulation(&all, k, &cube, pull);
                assert_eq!(t.len(), fact);
                let mut c = PullingCounter::new(pull);
                assert_eq!(c.count(&all, k, &cube, fact), Some(fact));
                // memoized now, and still refused one below
                assert_eq!(c.count(&all, k, &cube, fact - 1), None);
                assert_eq!(
                    PullingCounter::new(pull).count(&all, k, &cube, fact - 1),
                    None
                );
            }
        }
    }
}
