//! Fixed-width unsigned integers of `N` 64-bit limbs on the stack, with only what the
//! exact batch's wide ratio route needs (see `WideRoute` in `src/wachspress_int.rs`):
//! multiplication by a `u64`, addition, shifts, exact division and divisibility by an odd
//! `u64` (Hensel's method, one inverse mod `2^64`, limb by limb from the low end), and the
//! result type [`WideRatios`] that the printer reads.
//!
//! Every operation that could overflow reports it (`false` / `None`); the route sizes `N`
//! from a bit bound computed before the work, so a report means a bug of the bound and the
//! route declines rather than print a wrong number.

use crate::scalar::{ExactInt, ExactScalar};

/// An unsigned integer `Σ limbs[k] 2^(64k)` of `N` limbs, least significant first.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Wide<const N: usize>(pub [u64; N]);

/// The inverse of the odd `d` modulo `2^64`: Newton's iteration `y ← y (2 − d y)` from
/// `y = 3d ⊕ 2`, which is right in its low 5 bits (5 → 10 → 20 → 40 → 80).
pub fn inverse_u64(d: u64) -> u64 {
    debug_assert!(d & 1 == 1);
    let mut y = d.wrapping_mul(3) ^ 2;
    for _ in 0..4 {
        y = y.wrapping_mul(2u64.wrapping_sub(d.wrapping_mul(y)));
    }
    y
}

impl<const N: usize> Wide<N> {
    /// The value `x`.
    pub fn from_u64(x: u64) -> Self {
        let mut l = [0u64; N];
        l[0] = x;
        Wide(l)
    }

    /// `true` for 0.
    pub fn is_zero(&self) -> bool {
        self.0.iter().all(|&x| x == 0)
    }

    /// `self *= m`; `false` (and `self` unspecified) when the product needs more than `N`
    /// limbs.
    pub fn mul_u64(&mut self, m: u64) -> bool {
        let mut carry: u64 = 0;
        for x in self.0.iter_mut() {
            let p = u128::from(*x) * u128::from(m) + u128::from(carry);
            *x = p as u64;
            carry = (p >> 64) as u64;
        }
        carry == 0
    }

    /// `self += o`; `false` (and `self` unspecified) on a carry out of the top limb.
    pub fn add_assign(&mut self, o: &Self) -> bool {
        let mut carry = false;
        for (x, &y) in self.0.iter_mut().zip(&o.0) {
            let (s, c1) = x.overflowing_add(y);
            let (s, c2) = s.overflowing_add(u64::from(carry));
            *x = s;
            carry = c1 | c2;
        }
        !carry
    }

    /// The number of trailing zero bits (`64 N` for 0).
    pub fn trailing_zeros(&self) -> u32 {
        let mut t = 0;
        for &x in &self.0 {
            if x != 0 {
                return t + x.trailing_zeros();
            }
            t += 64;
        }
        t
    }

    /// `self >>= k` for `k < 64 N`.
    pub fn shr_assign(&mut self, k: u32) {
        let (words, bits) = ((k / 64) as usize, k % 64);
        if words > 0 {
            for i in 0..N {
                self.0[i] = if i + words < N { self.0[i + words] } else { 0 };
            }
        }
        if bits > 0 {
            for i in 0..N {
                let hi = if i + 1 < N { self.0[i + 1] } else { 0 };
                self.0[i] = (self.0[i] >> bits) | (hi << (64 - bits));
            }
        }
    }

    /// For the odd `d` with `dinv = d⁻¹ mod 2^64` ([`inverse_u64`]): a residue `c < d`
    /// with `self ≡ −c 2^(64N) (mod d)` — `c = 0` exactly when `d` divides `self`, and
    /// `gcd(d, self) = gcd(d, c)` (`2^(64N)` is prime to `d`). One pass of Hensel's exact
    /// division from the low limb, two multiplications per limb, no division.
    pub fn residue_odd(&self, d: u64, dinv: u64) -> u64 {
        let mut c: u64 = 0;
        for &a in &self.0 {
            let (x, b) = a.overflowing_sub(c);
            let q = x.wrapping_mul(dinv);
            c = ((u128::from(q) * u128::from(d)) >> 64) as u64 + u64::from(b);
        }
        c
    }

    /// `self / d` for the odd `d` (`dinv = d⁻¹ mod 2^64`) when `d` divides `self`, else
    /// `None` ([`Wide::residue_odd`]'s pass, keeping the quotient limbs).
    pub fn div_exact_odd(&self, d: u64, dinv: u64) -> Option<Self> {
        let mut out = [0u64; N];
        let mut c: u64 = 0;
        for (o, &a) in out.iter_mut().zip(&self.0) {
            let (x, b) = a.overflowing_sub(c);
            let q = x.wrapping_mul(dinv);
            *o = q;
            c = ((u128::from(q) * u128::from(d)) >> 64) as u64 + u64::from(b);
        }
        (c == 0).then_some(Wide(out))
    }

    /// The limbs without the leading zero ones (empty for 0).
    pub fn significant(&self) -> &[u64] {
        significant(&self.0)
    }
}

/// `limbs` without its leading (most significant) zero limbs.
fn significant(limbs: &[u64]) -> &[u64] {
    let mut len = limbs.len();
    while len > 0 && limbs[len - 1] == 0 {
        len -= 1;
    }
    &limbs[..len]
}

/// The integer of the little-endian 64-bit `limbs` in an exact integer type.
pub fn limbs_to_int<I: ExactInt>(limbs: &[u64]) -> I {
    let base = I::from_i128(1 << 64);
    significant(limbs).iter().rev().fold(I::zero(), |acc, &l| {
        acc.mul(&base).add(&I::from_i128(i128::from(l)))
    })
}

/// The coordinates of one point from the wide ratio route
/// ([`Wachspress::coordinates_fixed`](crate::wachspress::Wachspress::coordinates_fixed)):
/// per vertex a non-negative fraction `numer / denom` in lowest terms (`denom > 0`), each
/// part as little-endian 64-bit limbs of one fixed width. One allocation per point.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WideRatios {
    limbs: usize,
    /// Per coordinate its numerator then its denominator, `limbs` limbs each.
    data: Vec<u64>,
}

impl WideRatios {
    /// An empty list of coordinates of `limbs` limbs per part, room for `n`.
    pub(crate) fn with_capacity(limbs: usize, n: usize) -> Self {
        WideRatios {
            limbs,
            data: Vec::with_capacity(2 * limbs * n),
        }
    }

    /// Appends the coordinate `numer / denom`.
    pub(crate) fn push<const N: usize>(&mut self, numer: &Wide<N>, denom: &Wide<N>) {
        debug_assert_eq!(N, self.limbs);
        self.data.extend_from_slice(&numer.0);
        self.data.extend_from_slice(&denom.0);
    }

    /// Part `j` (the numerator of coordinate `j / 2` for even `j`, else its
    /// denominator) as a [`Wide`] of this width.
    pub(crate) fn part<const N: usize>(&self, j: usize) -> Wide<N> {
        debug_assert_eq!(N, self.limbs);
        let mut l = [0u64; N];
        l.copy_from_slice(&self.data[N * j..N * (j + 1)]);
        Wide(l)
    }

    /// Replaces coordinate `i` by `numer / denom`.
    pub(crate) fn set<const N: usize>(&mut self, i: usize, numer: &Wide<N>, denom: &Wide<N>) {
        debug_assert_eq!(N, self.limbs);
        self.data[2 * N * i..2 * N * i + N].copy_from_slice(&numer.0);
        self.data[2 * N * i + N..2 * N * (i + 1)].copy_from_slice(&denom.0);
    }

    /// The number of coordinates.
    pub fn len(&self) -> usize {
        self.data.len() / (2 * self.limbs).max(1)
    }

    /// `true` when there is no coordinate.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The limbs of each part (the route's width for this point).
    pub fn width(&self) -> usize {
        self.limbs
    }

    /// The numerator of coordinate `i`, little-endian limbs without leading zero limbs
    /// (empty for 0).
    pub fn numer(&self, i: usize) -> &[u64] {
        let at = 2 * self.limbs * i;
        significant(&self.data[at..at + self.limbs])
    }

    /// The denominator of coordinate `i`, as [`WideRatios::numer`].
    pub fn denom(&self, i: usize) -> &[u64] {
        let at = 2 * self.limbs * i + self.limbs;
        significant(&self.data[at..at + self.limbs])
    }

    /// Coordinate `i` in an exact rational type.
    pub fn to_exact<Q: ExactScalar>(&self, i: usize) -> Q {
        Q::from_ints(
            &limbs_to_int::<Q::Int>(self.numer(i)),
            &limbs_to_int::<Q::Int>(self.denom(i)),
        )
    }
}

impl WideRatios {
    /// `n` coordinates of `limbs` limbs per part, every limb 0, to be filled through
    /// [`WideRatios::parts_mut`] (the 2D polygon route writes its numbers in place).
    pub(crate) fn zeroed(limbs: usize, n: usize) -> Self {
        WideRatios {
            limbs,
            data: vec![0; 2 * limbs * n],
        }
    }

    /// The numerator limbs of coordinates `i` and `i + 1`, all `limbs` of each.
    pub(crate) fn numers_mut2(&mut self, i: usize) -> [&mut [u64]; 2] {
        let l = self.limbs;
        let at = 2 * l * i;
        let (a, rest) = self.data[at..at + 4 * l].split_at_mut(l);
        let (_, rest) = rest.split_at_mut(l);
        [a, &mut rest[..l]]
    }

    /// The numerator and the denominator limbs of coordinate `i`, all `limbs` of each.
    pub(crate) fn parts_mut(&mut self, i: usize) -> (&mut [u64], &mut [u64]) {
        let at = 2 * self.limbs * i;
        self.data[at..at + 2 * self.limbs].split_at_mut(self.limbs)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scalar::gcd_u64;

    /// The two limbs as a `u128` (the independent route: Rust's `u128` arithmetic).
    fn v(w: &Wide<2>) -> u128 {
        (u128::from(w.0[1]) << 64) | u128::from(w.0[0])
    }

    fn w(x: u128) -> Wide<2> {
        Wide([x as u64, (x >> 64) as u64])
    }

    #[test]
    fn two_limbs_equal_u128_arithmetic() {
        let mut s: u64 = 7;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            s
        };
        for round in 0..20_000 {
            let a = (u128::from(next()) << 64 | u128::from(next())) >> (round % 128);
            let b = (u128::from(next()) << 64 | u128::from(next())) >> (round % 97);
            let m = next() >> (round % 64);
            let mut x = w(a);
            assert_eq!(x.mul_u64(m), a.checked_mul(u128::from(m)).is_some());
            if let Some(p) = a.checked_mul(u128::from(m)) {
                assert_eq!(v(&x), p);
            }
            let mut x = w(a);
            assert_eq!(x.add_assign(&w(b)), a.checked_add(b).is_some());
            if let Some(p) = a.checked_add(b) {
                assert_eq!(v(&x), p);
            }
            let k = (next() % 128) as u32;
            let mut x = w(a);
            x.shr_assign(k);
            assert_eq!(v(&x), a >> k);
            assert_eq!(w(a).trailing_zeros(), a.trailing_zeros());
            // odd divisors: divisibility, the exact quotient, and gcd(d, a) = gcd(d, c)
            let d = (next() >> (round % 60)) | 1;
            let inv = inverse_u64(d);
            assert_eq!(d.wrapping_mul(inv), 1);
            let c = w(a).residue_odd(d, inv);
            assert_eq!(c == 0, a % u128::from(d) == 0);
            assert_eq!(
                u128::from(gcd_u64(d, c)),
                crate::scalar::gcd_u128(u128::from(d), a)
            );
            let prod = (a >> 64).wrapping_mul(u128::from(d));
            assert_eq!(
                w(prod).div_exact_odd(d, inv).map(|q| v(&q)),
                Some(prod / u128::from(d))
            );
            assert_eq!(w(a).div_exact_odd(d, inv).is_some(), a % u128::from(d) == 0);
            assert_eq!(
                u128::from(gcd_u64(m, d)),
                crate::scalar::gcd_u128(u128::from(m), u128::from(d))
            );
        }
    }
}
