//! A plain fixed-size bit set for incidence sets.
//!
//! Every method is `#[inline]`: the generic hull code that calls them is instantiated in
//! the crates that use the library (the binary), and without the attribute each one-word
//! `and_count` of the double description's pair screen was a call across crates (8–31 %
//! of the samples of the 6D–8D bench files, `perf record`).

/// A set of indices `0..len` stored as 64-bit words.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) struct BitSet {
    words: Vec<u64>,
}

impl BitSet {
    /// The empty set able to hold `0..len`.
    #[inline]
    pub(crate) fn new(len: usize) -> Self {
        BitSet {
            words: vec![0; len.div_ceil(64)],
        }
    }
    /// Adds `i`.
    #[inline]
    pub(crate) fn insert(&mut self, i: usize) {
        self.words[i / 64] |= 1 << (i % 64);
    }
    /// `true` if `i` is in the set.
    #[inline]
    pub(crate) fn contains(&self, i: usize) -> bool {
        self.words[i / 64] >> (i % 64) & 1 == 1
    }
    /// The number of elements.
    #[inline]
    pub(crate) fn count(&self) -> usize {
        self.words.iter().map(|w| w.count_ones() as usize).sum()
    }
    /// `self ∩ o`.
    #[inline]
    pub(crate) fn and(&self, o: &BitSet) -> BitSet {
        BitSet {
            words: self
                .words
                .iter()
                .zip(&o.words)
                .map(|(a, b)| a & b)
                .collect(),
        }
    }
    /// `self ∪= o`.
    #[inline]
    pub(crate) fn union_with(&mut self, o: &BitSet) {
        for (a, b) in self.words.iter_mut().zip(&o.words) {
            *a |= b;
        }
    }
    /// `|self ∩ o|`.
    #[inline]
    pub(crate) fn and_count(&self, o: &BitSet) -> usize {
        self.words
            .iter()
            .zip(&o.words)
            .map(|(a, b)| (a & b).count_ones() as usize)
            .sum()
    }
    /// `true` if `self ∩ o ⊆ t`, without building the intersection.
    #[inline]
    pub(crate) fn and_is_subset(&self, o: &BitSet, t: &BitSet) -> bool {
        self.words
            .iter()
            .zip(&o.words)
            .zip(&t.words)
            .all(|((a, b), c)| a & b & !c == 0)
    }
    /// The elements of `self ∩ o` in increasing order, without building the intersection.
    #[inline]
    pub(crate) fn and_iter<'a>(&'a self, o: &'a BitSet) -> impl Iterator<Item = usize> + 'a {
        self.words
            .iter()
            .zip(&o.words)
            .enumerate()
            .flat_map(|(k, (&a, &b))| {
                let mut w = a & b;
                std::iter::from_fn(move || {
                    if w == 0 {
                        None
                    } else {
                        let bit = w.trailing_zeros() as usize;
                        w &= w - 1;
                        Some(k * 64 + bit)
                    }
                })
            })
    }
    /// `true` if `self ⊆ o`.
    #[inline]
    pub(crate) fn is_subset(&self, o: &BitSet) -> bool {
        self.words.iter().zip(&o.words).all(|(a, b)| a & !b == 0)
    }
    /// `true` if the set is empty.
    #[inline]
    #[cfg(test)]
    pub(crate) fn is_empty(&self) -> bool {
        self.words.iter().all(|&w| w == 0)
    }
    /// The elements in increasing order.
    #[inline]
    pub(crate) fn iter(&self) -> impl Iterator<Item = usize> + '_ {
        self.words.iter().enumerate().flat_map(|(k, &w)| {
            let mut w = w;
            std::iter::from_fn(move || {
                if w == 0 {
                    None
                } else {
                    let b = w.trailing_zeros() as usize;
                    w &= w - 1;
                    Some(k * 64 + b)
                }
            })
        })
    }
    /// The set of the given indices.
    #[inline]
    pub(crate) fn from_indices(len: usize, idx: impl IntoIterator<Item = usize>) -> Self {
        let mut s = BitSet::new(len);
        for i in idx {
            s.insert(i);
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::BitSet;

    #[test]
    fn operations() {
        let a = BitSet::from_indices(130, [0, 5, 64, 129]);
        let b = BitSet::from_indices(130, [5, 64, 100]);
        assert_eq!(a.and(&b).iter().collect::<Vec<_>>(), vec![5, 64]);
        assert_eq!(a.and_count(&b), 2);
        assert_eq!(a.count(), 4);
        assert!(a.and(&b).is_subset(&a));
        assert!(!a.is_subset(&b));
        assert!(a.contains(129) && !a.contains(128));
        assert!(BitSet::new(10).is_empty());
        // hand: a ∩ b = {5, 64}
        assert_eq!(a.and_iter(&b).collect::<Vec<_>>(), vec![5, 64]);
        assert!(a.and_is_subset(&b, &BitSet::from_indices(130, [5, 64])));
        assert!(!a.and_is_subset(&b, &BitSet::from_indices(130, [5])));
    }
}
