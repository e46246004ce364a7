//! The fixed-width route of
//! [`Wachspress::coordinates_fixed`](crate::wachspress::Wachspress::coordinates_fixed)
//! for polygons (a child of `src/wachspress_int.rs`, whose `Polygon` data it reads): the
//! lattice 20- and 100-gons of the exact batch, whose coordinates need more than `u128`.
//!
//! In 2D every vertex `i` has one simplex, its two edges `F_i = {a, b}` and the corner
//! constant `K_i`, so with the integer slacks `L_f = q B_f − A_f·X` at `x = X / q`
//! (MATH.md, fast exact evaluation) `M_i = K_i Π_{f ∉ F_i} L_f = K_i Δ / (L_a L_b)`,
//! `Δ = Π_f L_f`, and `b_i = M_i / S`, `S = Σ_k M_k` (the point's denominator `q` cancels:
//! every `M_i` is homogeneous of degree `n − 2` in `(X, q)`, as in the `u128` polygon
//! route). Per point:
//!
//! 1. the slacks in `u64` and the bit bound `max(Σ bits L, max_i (bits K_i + Σ bits L −
//!    bits L_a − bits L_b) + ⌈log2 n⌉)` decide the width `W` (in 64-bit limbs, at most
//!    64: 4096 bits) before any product;
//! 2. `Δ` by `n` multiplications by a `u64` (slacks packed while their product fits);
//! 3. each `M_i` by one pass over `Δ`: Hensel's exact division by the odd part of
//!    `L_a L_b`, the shift by its power of 2 and the multiplication by `K_i` fused, written
//!    straight into the result's limbs, then added into `S` — `O(n W)` word operations
//!    for all `n` numerators, no product of `n − 2` factors per vertex, no copy of a
//!    fixed-width number;
//! 4. the reduction without a big gcd or a factorization: with `C_i = Δ / (L_a L_b)`,
//!    `gcd(M_i, S) = gcd(C_i, S) · gcd(K_i, S / gcd(C_i, S))` (`gcd(ab, c) = gcd(a, c) ·
//!    gcd(b, c / gcd(a, c))`, prime by prime `min(α + β, γ) = min(α, γ) + min(β, γ − min(α, γ))`).
//!    The same identity splits `G = gcd(Δ, S)` over the edges in order,
//!    `a_f = gcd(L_f, S / Π_{g<f} a_g)`: the powers of 2 from trailing zeros, the odd parts
//!    from `S` modulo products of odd slacks packed in one `u64` (one Hensel pass per
//!    product: `gcd(m, S) = gcd(m, c)` for the residue `c`), whose gcd with `S` is split over
//!    the product's slacks in `u64`. Then `Δ' = Δ / G = Π_f L_f / a_f`, `S' = S / G`, and
//!    prime by prime (`v_p(Δ')` and `v_p(S')` are not both positive)
//!    `gcd(C_i, S) = G / r_i` with `r_i = L_a L_b / d_i`, `d_i = gcd(L_a L_b, Δ')` (`L_a L_b`
//!    itself when neither edge's `a_f` exceeds 1, else one residue of `Δ'`), so
//!    `b_i = (K_i Δ' / d_i) / (S' r_i)`: one fused pass for the numerator, one multiplication
//!    by a `u64` for the denominator. `gcd(K_i, S' r_i)` is tested once per distinct `K_i`
//!    against `S'` and computed exactly only when that (or `gcd(K_i, r_i)`) is not 1. The
//!    result's width is that of the reduced numbers.
//!
//! Any overflow, a slack that is not positive (the boundary, outside: the other routes
//! decide) or out of `u64`, or a bound beyond 4096 bits declines (`None`), and the general
//! fixed-width route runs.

use super::{bits, integer_point, Polygon};
use crate::scalar::{gcd_u64, ExactScalar};
use crate::wide::{inverse_u64, WideRatios};

/// The widest numbers of the route, in 64-bit limbs (4096 bits, as the general
/// fixed-width route and the printer).
const MAX_LIMBS: usize = 64;

/// The most edges the route takes (its per-point slacks live on the stack, zeroed per
/// point; the general route takes at most 128 facets).
const MAX_EDGES: usize = 256;

/// The distinct corner constants whose `gcd(K, S)` is kept per point.
const K_SLOTS: usize = 8;

/// The coordinates of the polygon `p` at `x` in lowest terms, in vertex order, or `None`
/// (see the module's documentation).
pub(super) fn coordinates<Q: ExactScalar>(p: &Polygon, x: &[Q]) -> Option<WideRatios> {
    let m = p.rows.len();
    let nv = p.vertices.len();
    if x.len() != 2 || m > MAX_EDGES || nv == 0 {
        return None;
    }
    let (big_x, q) = integer_point(x)?;
    // the slacks L_f = q B_f − A_f·X, positive (interior) and in u64
    let mut ell = [0u64; MAX_EDGES];
    let mut all_bits = 0u32;
    for (slot, &([a0, a1], b)) in ell.iter_mut().zip(&p.rows) {
        let s = q
            .checked_mul(b)?
            .checked_sub(a0.checked_mul(big_x[0])?)?
            .checked_sub(a1.checked_mul(big_x[1])?)?;
        if s <= 0 {
            return None;
        }
        *slot = u64::try_from(s).ok()?;
        all_bits += bits(*slot);
    }
    let ell = &ell[..m];
    // the bit bound, before any product: M_i < 2^(bits K_i + Σ_{f ∉ F_i} bits L_f),
    // S < n max M_i, Δ < 2^(Σ bits L); every L_a L_b in u64
    let (mut top, mut k_bits, mut d_bits) = (0u32, 0u32, 0u32);
    for v in &p.vertices {
        let k = u64::try_from(v.coef).ok().filter(|&k| k > 0)?;
        let (la, lb) = (ell[v.edges[0]], ell[v.edges[1]]);
        d_bits = d_bits.max(bits(la.checked_mul(lb)?));
        k_bits = k_bits.max(bits(k));
        top = top.max(bits(k) + all_bits - bits(la) - bits(lb));
    }
    let bound = all_bits.max(top + usize::BITS - (nv - 1).leading_zeros());
    let w = (bound as usize).div_ceil(64).max(1);
    if w > MAX_LIMBS {
        return None;
    }
    // Δ = Π L_f, then S = Σ_i K_i Δ / (L_a L_b), one pass over Δ per vertex
    let mut delta = [0u64; MAX_LIMBS];
    product(&mut delta[..w], ell)?;
    let mut sum = [0u64; MAX_LIMBS];
    // K_i and L_a L_b in u64: checked above; two vertices per pass over Δ
    let corner = |v: &super::PolygonVertex| (ell[v.edges[0]] * ell[v.edges[1]], v.coef as u64);
    let mut pairs = p.vertices.chunks_exact(2);
    for pair in &mut pairs {
        let ((da, ka), (db, kb)) = (corner(&pair[0]), corner(&pair[1]));
        if !div_mul_add(&delta[..w], [da, db], [ka, kb], &mut sum[..w]) {
            return None;
        }
    }
    if let [v] = pairs.remainder() {
        let (d, k) = corner(v);
        if !div_mul_add(&delta[..w], [d], [k], &mut sum[..w]) {
            return None;
        }
    }
    // G = gcd(Δ, S) split over the edges in order: a_f = gcd(L_f, S / Π_{g<f} a_g),
    // λ_f = L_f / a_f (so G = Π a_f); S' = S / G in place. First the powers of 2.
    let s = &mut sum[..w];
    let mut lam = [0u64; MAX_EDGES];
    let mut shared = [false; MAX_EDGES];
    let mut twos = trailing_zeros(s);
    shr_in_place(s, twos.min(ell.iter().map(|l| l.trailing_zeros()).sum()));
    for (f, &l) in ell.iter().enumerate() {
        let t = l.trailing_zeros().min(twos);
        twos -= t;
        lam[f] = l >> t;
        shared[f] = t > 0;
    }
    // then the odd parts: S' modulo a product of odd slacks that fits a u64 (one pass),
    // the product's gcd with S' split over its members in u64, S' divided by it
    let mut members = [0usize; 64];
    let (mut nm, mut chunk) = (0, 1u64);
    for f in 0..=m {
        let o = ell.get(f).map_or(1, |l| l >> l.trailing_zeros());
        if f < m && o == 1 {
            continue;
        }
        if f < m && nm < members.len() {
            if let Some(c) = chunk.checked_mul(o) {
                chunk = c;
                members[nm] = f;
                nm += 1;
                continue;
            }
        }
        if chunk > 1 {
            let g = gcd_u64(chunk, residue(s, chunk, inverse_u64(chunk)));
            if g > 1 {
                // gcd(o_1 o_2 …, S') = gcd(o_1, g) · gcd(o_2, g / gcd(o_1, g)) · …
                let mut rest = g;
                for &j in &members[..nm] {
                    let a = gcd_u64(ell[j] >> ell[j].trailing_zeros(), rest);
                    if a > 1 {
                        lam[j] /= a;
                        rest /= a;
                        shared[j] = true;
                    }
                }
                if rest != 1 || !div_in_place(s, g, inverse_u64(g)) {
                    return None;
                }
            }
        }
        (chunk, nm) = (o, 0);
        if f < m {
            members[0] = f;
            nm = 1;
        }
    }
    // Δ' = Δ / G = Π λ_f; per vertex d = L_a L_b, d' = gcd(d, Δ') (d itself when neither
    // edge shares a factor with S), b_i = (K_i Δ' / d') / (S' d / d'), then gcd(K_i, ·)
    let mut dp = [0u64; MAX_LIMBS];
    product(&mut dp[..w], &lam[..m])?;
    let out_bits = (limb_bits(&dp[..w]) + k_bits).max(limb_bits(s) + d_bits);
    let wo = (out_bits as usize).div_ceil(64).clamp(1, w);
    let (dp, s) = (&dp[..wo], &sum[..wo]);
    let dp_twos = trailing_zeros(dp);
    let mut out = WideRatios::zeroed(wo, nv);
    // gcd(odd part of K, S') per distinct K
    let mut ks = [(0u64, 0u64); K_SLOTS];
    let mut next_k = 0;
    // d' and r = d / d' of a vertex
    let split = |v: &super::PolygonVertex| {
        let [ea, eb] = v.edges;
        let d = ell[ea] * ell[eb];
        let dd = if shared[ea] || shared[eb] {
            let t = d.trailing_zeros();
            let o = d >> t;
            let g = if o == 1 {
                1
            } else {
                gcd_u64(o, residue(dp, o, inverse_u64(o)))
            };
            g << t.min(dp_twos)
        } else {
            d
        };
        (dd, d / dd)
    };
    // the denominator S' r of coordinate i (its numerator made), then h = gcd(K_i, S' r)
    // divided out (the rest of the numerator is prime to S' r)
    let mut finish = |out: &mut WideRatios, i: usize, r: u64, k: u64| -> Option<()> {
        let (numer, denom) = out.parts_mut(i);
        denom.copy_from_slice(s);
        if r != 1 {
            mul_small(denom, wo, r)?;
        }
        if k == 1 {
            return Some(());
        }
        let t = k.trailing_zeros().min(trailing_zeros(denom));
        if t > 0 {
            shr_in_place(numer, t);
            shr_in_place(denom, t);
        }
        let o = k >> k.trailing_zeros();
        if o == 1 {
            return Some(());
        }
        let with_s = match ks.iter().find(|e| e.0 == o) {
            Some(e) => e.1,
            None => {
                let g = gcd_u64(o, residue(s, o, inverse_u64(o)));
                ks[next_k] = (o, g);
                next_k = (next_k + 1) % K_SLOTS;
                g
            }
        };
        if with_s != 1 || gcd_u64(o, r) != 1 {
            let h = gcd_u64(o, residue(denom, o, inverse_u64(o)));
            if h != 1 {
                let hi = inverse_u64(h);
                if !div_in_place(numer, h, hi) || !div_in_place(denom, h, hi) {
                    return None;
                }
            }
        }
        Some(())
    };
    // the numerators K_i Δ' / d', two vertices per pass over Δ'
    let mut i = 0;
    while i < nv {
        let (va, ka) = (&p.vertices[i], p.vertices[i].coef as u64);
        let (dda, ra) = split(va);
        if let Some(vb) = p.vertices.get(i + 1) {
            let (ddb, rb) = split(vb);
            let kb = vb.coef as u64;
            if !div_shr_mul(dp, [dda, ddb], [ka, kb], out.numers_mut2(i)) {
                return None;
            }
            finish(&mut out, i, ra, ka)?;
            finish(&mut out, i + 1, rb, kb)?;
            i += 2;
        } else {
            if !div_shr_mul(dp, [dda], [ka], [out.parts_mut(i).0]) {
                return None;
            }
            finish(&mut out, i, ra, ka)?;
            i += 1;
        }
    }
    Some(out)
}

/// `x = Π ls` (`x` zero on entry), the factors multiplied in `u64` while they fit; `None`
/// when the product needs more limbs than `x` has.
fn product(x: &mut [u64], ls: &[u64]) -> Option<()> {
    x[0] = 1;
    let mut len = 1;
    let mut acc: u64 = 1;
    for &l in ls {
        match acc.checked_mul(l) {
            Some(a) => acc = a,
            None => {
                len = mul_small(x, len, acc)?;
                acc = l;
            }
        }
    }
    mul_small(x, len, acc).map(|_| ())
}

/// The bits of the number of the limbs `x`.
fn limb_bits(x: &[u64]) -> u32 {
    match x.iter().rposition(|&l| l != 0) {
        Some(i) => 64 * i as u32 + bits(x[i]),
        None => 0,
    }
}

/// The limbs of `src / d[s]` for `K` divisors `d[s] > 0` (`d = 2^t o`, `o` odd), low limb
/// first, each limb's `K` quotient limbs handed to `emit(j, q_j)` as soon as they are
/// known: one pass — the quotients by the `o` by Hensel's method (`o⁻¹ mod 2^64`, two
/// multiplications per limb, no division), shifted right by `t` one limb behind. The `K`
/// borrow chains are independent, so with `K = 2` each one's multiplications overlap the
/// other's (a chain alone is latency-bound). `false` when some `d[s]` does not divide
/// `src`.
#[inline(always)]
fn div_shr_each<const K: usize>(
    src: &[u64],
    d: [u64; K],
    mut emit: impl FnMut(usize, [u64; K]),
) -> bool {
    let t = d.map(u64::trailing_zeros);
    let mut o = d;
    let mut oinv = d;
    for s in 0..K {
        o[s] = d[s] >> t[s];
        oinv[s] = inverse_u64(o[s]);
    }
    let (mut c, mut prev, mut low, mut q) = ([0u64; K], [0u64; K], [0u64; K], [0u64; K]);
    for (j, &a) in src.iter().enumerate() {
        for s in 0..K {
            let (x, borrow) = a.overflowing_sub(c[s]);
            q[s] = x.wrapping_mul(oinv[s]);
            c[s] = ((u128::from(q[s]) * u128::from(o[s])) >> 64) as u64 + u64::from(borrow);
        }
        if j == 0 {
            low = q;
        } else {
            // (prev >> t) | (q << (64 − t)), also for t = 0
            let mut y = q;
            for s in 0..K {
                y[s] = (prev[s] >> t[s]) | ((q[s] << 1) << (63 - t[s]));
            }
            emit(j - 1, y);
        }
        prev = q;
    }
    if !src.is_empty() {
        let mut y = prev;
        for s in 0..K {
            y[s] = prev[s] >> t[s];
        }
        emit(src.len() - 1, y);
    }
    (0..K).all(|s| c[s] == 0 && low[s] & ((1u64 << t[s]) - 1) == 0)
}

/// `sum += Σ_s k[s] · (src / d[s])` for `K` divisors `d[s] > 0` dividing `src`
/// ([`div_shr_each`], the products added); `false` when some `d[s]` does not divide `src`
/// or on a carry out.
fn div_mul_add<const K: usize>(src: &[u64], d: [u64; K], k: [u64; K], sum: &mut [u64]) -> bool {
    let (mut carry, mut add) = ([0u64; K], 0u64);
    let exact = div_shr_each(src, d, |j, y| {
        let mut t = u128::from(sum[j]) + u128::from(add);
        for s in 0..K {
            let p = u128::from(y[s]) * u128::from(k[s]) + u128::from(carry[s]);
            carry[s] = (p >> 64) as u64;
            t += u128::from(p as u64);
        }
        sum[j] = t as u64;
        add = (t >> 64) as u64;
    });
    exact && carry.iter().all(|&c| c == 0) && add == 0
}

/// `x *= m` for the number of `x[..len]` (the rest zero); the new significant length, or
/// `None` when the product needs more limbs than `x` has.
fn mul_small(x: &mut [u64], len: usize, m: u64) -> Option<usize> {
    let mut carry: u64 = 0;
    for limb in &mut x[..len] {
        let p = u128::from(*limb) * u128::from(m) + u128::from(carry);
        *limb = p as u64;
        carry = (p >> 64) as u64;
    }
    if carry == 0 {
        return Some(len);
    }
    *x.get_mut(len)? = carry;
    Some(len + 1)
}

/// `dst[s] = k[s] · (src / d[s])` for `K` divisors `d[s] > 0` dividing `src`
/// ([`div_shr_each`], the products stored). `false` when some `d[s]` does not divide `src`
/// or a product does not fit its `dst` (`src`'s length).
fn div_shr_mul<const K: usize>(
    src: &[u64],
    d: [u64; K],
    k: [u64; K],
    mut dst: [&mut [u64]; K],
) -> bool {
    let mut carry = [0u64; K];
    let exact = div_shr_each(src, d, |j, y| {
        for s in 0..K {
            let p = u128::from(y[s]) * u128::from(k[s]) + u128::from(carry[s]);
            dst[s][j] = p as u64;
            carry[s] = (p >> 64) as u64;
        }
    });
    exact && carry.iter().all(|&c| c == 0)
}

/// `x /= o` in place for the odd `o` (`oinv = o⁻¹ mod 2^64`) dividing `x`; `false` when it
/// does not.
fn div_in_place(x: &mut [u64], o: u64, oinv: u64) -> bool {
    let mut c: u64 = 0;
    for limb in x.iter_mut() {
        let (y, borrow) = limb.overflowing_sub(c);
        let qj = y.wrapping_mul(oinv);
        *limb = qj;
        c = ((u128::from(qj) * u128::from(o)) >> 64) as u64 + u64::from(borrow);
    }
    c == 0
}

/// For the odd `o` (`oinv = o⁻¹ mod 2^64`): `c < o` with `x ≡ −c 2^(64 len) (mod o)`, so
/// `gcd(o, x) = gcd(o, c)` (Hensel's pass without the quotient, as `Wide::residue_odd`).
fn residue(x: &[u64], o: u64, oinv: u64) -> u64 {
    let mut c: u64 = 0;
    for &a in x {
        let (y, borrow) = a.overflowing_sub(c);
        let qj = y.wrapping_mul(oinv);
        c = ((u128::from(qj) * u128::from(o)) >> 64) as u64 + u64::from(borrow);
    }
    c
}

/// The trailing zero bits of `x` (`64 len` for 0).
fn trailing_zeros(x: &[u64]) -> u32 {
    let mut t = 0;
    for &l in x {
        if l != 0 {
            return t + l.trailing_zeros();
        }
        t += 64;
    }
    t
}

/// `x >>= k` in place.
fn shr_in_place(x: &mut [u64], k: u32) {
    let n = x.len();
    let (words, b) = ((k / 64) as usize, k % 64);
    for i in 0..n {
        let lo = x.get(i + words).copied().unwrap_or(0);
        let hi = x.get(i + words + 1).copied().unwrap_or(0);
        x[i] = (lo >> b) | ((hi << 1) << (63 - b));
    }
}

impl<Q: ExactScalar> crate::wachspress::Wachspress<Q> {
    /// The 2D polygon route of [`Self::coordinates_fixed`] alone (for tests and
    /// benchmarks: `coordinates_fixed` tries it first on polygons and otherwise runs the
    /// general fixed-width route); `None` when the polytope is not a polygon with small
    /// integer data or the route declines at `x`.
    #[doc(hidden)]
    pub fn coordinates_fixed_polygon(&self, x: &[Q]) -> Option<WideRatios> {
        coordinates(self.int.as_ref()?.polygon.as_ref()?, x)
    }
}
