//! How numbers are printed by the command line's writers ([`super::report`]): exact values
//! as `"p/q"` strings in lowest terms, `f64` as JSON numbers and as the shortest text that
//! reads back to the same `f64`.

use crate::scalar::{ExactScalar, Rational, Scalar};
use crate::wachspress::Ratio128;
use crate::wide::WideRatios;
use serde_json::Value;

/// How a number is printed: exact values as `"p/q"` strings, `f64` as JSON numbers.
pub trait Print: Scalar {
    /// The JSON value.
    fn json(&self) -> Value;
    /// The text form.
    fn text(&self) -> String;
    /// An exact input value (a vertex, the point x) in this representation.
    fn of(q: &Rational) -> Self;
    /// [`Print::text`] appended to `out` (the writers' hot path: no `String` per number).
    fn write_text(&self, out: &mut String) {
        out.push_str(&self.text());
    }
}

impl Print for Rational {
    /// The string `"p/q"` (`"p"` when `q = 1`).
    fn json(&self) -> Value {
        Value::String(self.to_exact_string())
    }
    /// `p/q` (`p` when `q = 1`).
    fn text(&self) -> String {
        self.to_exact_string()
    }
    fn of(q: &Rational) -> Self {
        q.clone()
    }
    /// As [`Print::text`]; numerator and denominator that fit in `u128` are printed by
    /// [`write_u128`], larger ones (malachite) by a schoolbook conversion on the stack
    /// (`write_natural` in this module), without building the backend's decimal string.
    fn write_text(&self, out: &mut String) {
        match self.to_u128_parts() {
            Some((negative, n, d)) => {
                if negative {
                    out.push('-');
                }
                write_ratio_parts(out, n, d);
            }
            None => write_big(self, out),
        }
    }
}

/// The text of an exact value beyond `u128`: numerator and denominator by
/// [`write_natural`] (malachite), else the backend's own decimal string.
fn write_big(x: &Rational, out: &mut String) {
    #[cfg(feature = "malachite")]
    {
        if *x < 0u32 {
            out.push('-');
        }
        let (n, d) = (x.numerator_ref(), x.denominator_ref());
        if write_natural(n, out) {
            if *d != 1u32 {
                out.push('/');
                if !write_natural(d, out) {
                    out.push_str(&d.to_string());
                }
            }
            return;
        }
        // too long for the stack buffers: the backend prints (the sign is out already)
        out.push_str(&n.to_string());
        if *d != 1u32 {
            out.push('/');
            out.push_str(&d.to_string());
        }
    }
    #[cfg(not(feature = "malachite"))]
    out.push_str(&x.to_exact_string());
}

/// The most 64-bit words [`write_natural`] handles (numbers below `2^4096`).
#[cfg(feature = "malachite")]
const MAX_WORDS: usize = 64;

/// `10^19`, the largest power of ten below `2^64`; its top bit is set (`10^19 > 2^63`), as
/// [`div_2by1`] needs.
const TEN19: u64 = 10_000_000_000_000_000_000;

/// `⌊(2^128 − 1) / 10^19⌋ − 2^64`, the reciprocal of [`TEN19`] for [`div_2by1`].
const TEN19_INV: u64 = (u128::MAX / TEN19 as u128 - (1u128 << 64)) as u64;

/// `(hi·2^64 + lo) / 10^19` and the remainder, for `hi < 10^19`: the two-by-one division
/// by a precomputed reciprocal of Möller and Granlund ("Improved division by invariant
/// integers", 2011, algorithm 4), two multiplications instead of a 128-bit division. The
/// `2^64 hi` term of the quotient estimate is added (not multiplied in), the first
/// correction is branch-free and the second, rare one (a few in 10^5 divisions of random
/// limbs) is a branch to [`div_2by1_fix`]: about 16 instructions per division, the decimal
/// printer's inner loop.
#[inline(always)]
fn div_2by1(hi: u64, lo: u64) -> (u64, u64) {
    let (q, r) = div_2by1_estimate(hi, lo);
    if r >= TEN19 {
        return div_2by1_fix(q, r);
    }
    (q, r)
}

/// [`div_2by1`] up to its second correction: the quotient and remainder, or the quotient
/// one short and the remainder plus `10^19`.
#[inline(always)]
fn div_2by1_estimate(hi: u64, lo: u64) -> (u64, u64) {
    let m = u128::from(TEN19_INV) * u128::from(hi);
    let (p0, carry) = (m as u64).overflowing_add(lo);
    let p1 = ((m >> 64) as u64)
        .wrapping_add(hi)
        .wrapping_add(u64::from(carry));
    let mut q = p1.wrapping_add(1);
    let mut r = lo.wrapping_sub(q.wrapping_mul(TEN19));
    if r > p0 {
        q = q.wrapping_sub(1);
        r = r.wrapping_add(TEN19);
    }
    (q, r)
}

/// The second correction of [`div_2by1`] (`r ≥ 10^19`), out of line.
#[cold]
#[inline(never)]
fn div_2by1_fix(q: u64, r: u64) -> (u64, u64) {
    (q + 1, r - TEN19)
}

/// The decimal digits of `n` appended to `out`: by `itoa` below `2^64`, else as two or
/// three base-`10^19` digits, each split off by a two-by-one division by a reciprocal
/// (`itoa`'s own `u128` conversion divides by `10^19` with a 128-bit division).
pub fn write_u128(out: &mut String, n: u128) {
    let mut buf = itoa::Buffer::new();
    let (hi, lo) = ((n >> 64) as u64, n as u64);
    if hi == 0 {
        out.push_str(buf.format(lo));
        return;
    }
    // n = (t1 2^64 + t0) 10^19 + r0 with t1 = ⌊hi / 10^19⌋ ≤ 1
    let (t1, r1) = div_2by1(0, hi);
    let (t0, r0) = div_2by1(r1, lo);
    if t1 == 0 {
        out.push_str(buf.format(t0));
    } else {
        // t1 2^64 + t0 = u 10^19 + r, u < 10^19
        let (u, r) = div_2by1(t1, t0);
        out.push_str(buf.format(u));
        push_19_digits(out, r);
    }
    push_19_digits(out, r0);
}

/// The decimal digits `00`, `01`, …, `99`.
const DIGIT_PAIRS: &[u8; 200] = b"0001020304050607080910111213141516171819\
2021222324252627282930313233343536373839\
4041424344454647484950515253545556575859\
6061626364656667686970717273747576777879\
8081828384858687888990919293949596979899";

/// `r < 10^19` as exactly 19 decimal digits (with leading zeros), appended to `out`: the
/// lower base-`10^19` digits of [`write_u128`], by pairs of digits (divisions by
/// constants only).
fn push_19_digits(out: &mut String, r: u64) {
    let mut buf = [b'0'; 19];
    fill_19_digits(&mut buf, r);
    out.push_str(std::str::from_utf8(&buf).expect("ASCII digits"));
}

/// `x < 10^8` as exactly 8 ASCII digits, most significant first, in the bytes of a
/// little-endian `u64`: the number's two 4-digit halves, their 2-digit halves and their
/// digits are split inside the lanes of one word (SWAR: every lane's quotient by one
/// multiplication and a shift, exact on the lane's range, no carry between lanes).
#[inline(always)]
fn swar_8_digits(x: u32) -> u64 {
    // 32-bit lanes [x / 10^4, x mod 10^4] (the most significant digits in the low lane,
    // the first byte)
    let x = u64::from(x);
    let hi = x / 10_000;
    let v = hi | ((x - hi * 10_000) << 32);
    // 16-bit lanes: v / 100 = (v · 10486) >> 20 for v < 10^4 (v · 10486 < 2^28)
    let t = ((v * 10_486) >> 20) & 0x0000_007f_0000_007f;
    let v = t | ((v - t * 100) << 16);
    // 8-bit lanes: v / 10 = (v · 103) >> 10 for v < 100 (v · 103 < 2^14)
    let t = ((v * 103) >> 10) & 0x000f_000f_000f_000f;
    let v = t | ((v - t * 10) << 8);
    v | 0x3030_3030_3030_3030
}

/// `r < 10^19` as exactly 19 decimal digits (with leading zeros) into `buf`.
fn fill_19_digits(buf: &mut [u8; 19], r: u64) {
    // r = a 10^16 + b 10^8 + c, a < 1000, b, c < 10^8
    let a = (r / 10_000_000_000_000_000) as u32;
    let rest = r % 10_000_000_000_000_000;
    let (b, c) = ((rest / 100_000_000) as u32, (rest % 100_000_000) as u32);
    let k = 2 * (a % 100) as usize;
    buf[0] = b'0' + (a / 100) as u8;
    buf[1] = DIGIT_PAIRS[k];
    buf[2] = DIGIT_PAIRS[k + 1];
    buf[3..11].copy_from_slice(&swar_8_digits(b).to_le_bytes());
    buf[11..19].copy_from_slice(&swar_8_digits(c).to_le_bytes());
}

/// `n/d` (`n` when `d = 1`), each by [`write_u128`], appended to `out`: the text of a
/// non-negative exact value in lowest terms.
pub fn write_ratio_parts(out: &mut String, n: u128, d: u128) {
    write_u128(out, n);
    if d != 1 {
        out.push('/');
        write_u128(out, d);
    }
}

/// The text forms of coordinates of machine integers ([`Ratio128`], in lowest terms, as
/// [`Wachspress::coordinates_ratios`](crate::wachspress::Wachspress::coordinates_ratios)
/// gives them), joined by `sep`, appended to `out`: the same text as [`write_text_vec`]
/// of the same values as [`Rational`]s.
pub fn write_ratio_vec(out: &mut String, v: &[Ratio128], sep: &str) {
    for (i, x) in v.iter().enumerate() {
        if i > 0 {
            out.push_str(sep);
        }
        write_ratio_parts(out, x.numer, x.denom);
    }
}

/// The decimal digits of `n` appended to `out`, `false` (and nothing appended) when `n`
/// has more than [`MAX_WORDS`] 64-bit words. Schoolbook conversion on the stack: the
/// magnitude as 64-bit words, divided by `10^19` word by word ([`div_2by1`]) until it is
/// zero; the remainders are the base-`10^19` digits, printed with zero padding after the
/// first. No heap allocation but `out`'s.
#[cfg(feature = "malachite")]
fn write_natural(n: &malachite_nz::natural::Natural, out: &mut String) -> bool {
    let mut words = [0u64; MAX_WORDS];
    let mut len = 0;
    // limbs are 64-bit, or 32-bit on targets built with malachite's 32-bit limbs
    let mut half = false;
    for limb in n.limbs() {
        let wide = size_of_val(&limb) == 8;
        // the identity with 64-bit limbs, a widening with 32-bit ones
        #[allow(clippy::useless_conversion)]
        let limb = u64::from(limb);
        if wide {
            if len == MAX_WORDS {
                return false;
            }
            words[len] = limb;
            len += 1;
        } else if half {
            words[len - 1] |= limb << 32;
            half = false;
        } else {
            if len == MAX_WORDS {
                return false;
            }
            words[len] = limb;
            len += 1;
            half = true;
        }
    }
    write_words(&mut words[..len], out);
    true
}

/// The most limbs [`write_limbs`] takes (numbers below `2^4096`, the widest
/// [`WideRatios`] part).
const MAX_LIMBS: usize = 64;

/// The decimal digits of `words` (little-endian 64-bit limbs, at most [`MAX_LIMBS`] of
/// them once leading zero limbs are dropped), consumed: divided by `10^19` four times per
/// pass limb by limb ([`div_2by1`]) until zero; the remainders are the base-`10^19` digits,
/// printed with zero padding after the first, laid out in one stack buffer.
fn write_words(words: &mut [u64], out: &mut String) {
    let mut len = words.len();
    while len > 0 && words[len - 1] == 0 {
        len -= 1;
    }
    if len <= 2 {
        let lo = words.first().copied().unwrap_or(0);
        let hi = if len == 2 { words[1] } else { 0 };
        write_u128(out, (u128::from(hi) << 64) | u128::from(lo));
        return;
    }
    // the stack buffers sized by the number (they are zeroed per call: 2.4 KB for the
    // widest, which was a visible share of printing three-limb numbers)
    match len {
        3..=8 => write_words_n::<12, { 12 * 19 }>(&mut words[..len], out),
        9..=16 => write_words_n::<20, { 20 * 19 }>(&mut words[..len], out),
        17..=32 => write_words_n::<36, { 36 * 19 }>(&mut words[..len], out),
        _ => write_words_n::<CHUNKS, { CHUNKS * 19 }>(&mut words[..len], out),
    }
}

/// The base-`10^19` digits [`write_words_n`] holds for [`MAX_LIMBS`] limbs (4096 bits are
/// at most 1 234 decimal digits, 65 such digits; a pass produces four, so the last pass
/// may add three zero digits).
const CHUNKS: usize = MAX_LIMBS * 64 / 63 + 4;

/// [`write_words`] with room for `C` base-`10^19` digits (`T = 19 C` bytes of text):
/// `C ≥ 4 ⌈D / 4⌉` for numbers of `L` limbs, `D` the base-`10^19` digits of `2^(64 L) − 1`
/// (the passes write four digits each): `D` = 9, 17, 33, 65 for `L` = 8, 16, 32, 64, so
/// the arms of [`write_words`] (12, 20, 36, [`CHUNKS`] = 69) hold 12, 20, 36, 68 — the
/// first three exactly (more chains per pass, or wider arms, need larger buffers; an
/// overflow would be an index panic, never a wrong digit).
fn write_words_n<const C: usize, const T: usize>(words: &mut [u64], out: &mut String) {
    let mut len = words.len();
    // base-10^19 digits, least significant first
    let mut chunks = [0u64; C];
    let mut k = 0;
    while len > 0 {
        // four divisions by 10^19 in one pass from the top limb: each divides the
        // previous one's quotient limb by limb as it is produced (four remainder chains,
        // each latency-bound alone, whose multiplications overlap: 1.25× faster than two
        // chains on 14-limb numbers, the 100-gon's numerators)
        let (mut ra, mut rb, mut rc, mut rd) = (0u64, 0u64, 0u64, 0u64);
        for w in words[..len].iter_mut().rev() {
            let (qa, a) = div_2by1(ra, *w);
            let (qb, b) = div_2by1(rb, qa);
            let (qc, c) = div_2by1(rc, qb);
            let (qd, d) = div_2by1(rd, qc);
            *w = qd;
            (ra, rb, rc, rd) = (a, b, c, d);
        }
        chunks[k..k + 4].copy_from_slice(&[ra, rb, rc, rd]);
        k += 4;
        while len > 0 && words[len - 1] == 0 {
            len -= 1;
        }
    }
    // the last pass may leave up to three zero top digits
    while k > 1 && chunks[k - 1] == 0 {
        k -= 1;
    }
    // all digits in one stack buffer, checked as text once
    let mut text = [b'0'; T];
    let mut lead = itoa::Buffer::new();
    let first = lead.format(chunks[k - 1]).as_bytes();
    text[..first.len()].copy_from_slice(first);
    let mut at = first.len();
    for &c in chunks[..k - 1].iter().rev() {
        let mut d = [b'0'; 19];
        fill_19_digits(&mut d, c);
        text[at..at + 19].copy_from_slice(&d);
        at += 19;
    }
    out.push_str(std::str::from_utf8(&text[..at]).expect("ASCII digits"));
}

/// The decimal digits of the integer of the little-endian 64-bit `limbs` (leading zero
/// limbs allowed) appended to `out`.
///
/// # Panics
///
/// With more than 64 significant limbs (numbers of `2^4096` and more; the widest `Wide` is
/// 64 limbs).
pub fn write_limbs(out: &mut String, limbs: &[u64]) {
    let mut len = limbs.len();
    while len > 0 && limbs[len - 1] == 0 {
        len -= 1;
    }
    assert!(len <= MAX_LIMBS, "write_limbs: more than {MAX_LIMBS} limbs");
    if len <= 8 {
        let mut words = [0u64; 8];
        words[..len].copy_from_slice(&limbs[..len]);
        write_words(&mut words[..len], out);
    } else {
        let mut words = [0u64; MAX_LIMBS];
        words[..len].copy_from_slice(&limbs[..len]);
        write_words(&mut words[..len], out);
    }
}

/// The distinct denominators [`coords_fixed_entry`] keeps the text of.
const DENOM_CACHE: usize = 16;

/// One interior point's text line of `coords` (`interior b_1 … b_n` and a newline) from
/// the wide ratio route's coordinates ([`WideRatios`], in lowest terms, as
/// [`Wachspress::coordinates_fixed`](crate::wachspress::Wachspress::coordinates_fixed)
/// gives them): `slots` lists per reported coordinate the route's coordinate (`None`: a
/// redundant input row, printed `0`). The same text as the exact coordinates printed by
/// [`Print::write_text`].
///
/// The coordinates of a point share few distinct denominators (`S / gcd(M_i, S)` is often
/// `S` itself): the text of the last few distinct ones is copied instead of
/// converted again.
pub fn coords_fixed_entry(c: &WideRatios, slots: &[Option<usize>]) -> String {
    // numerator and denominator: at most 2 · 19.3 digits per limb each, and separators
    let mut s = String::with_capacity(16 + (40 * c.width() + 2) * slots.len());
    s.push_str(crate::coordinates::Location::Interior.name());
    // recently printed denominators: their limbs and where their text is in `s`
    let mut cache: [(&[u64], usize, usize); DENOM_CACHE] = [(&[], 0, 0); DENOM_CACHE];
    let mut next = 0;
    for slot in slots {
        s.push(' ');
        match slot {
            None => s.push('0'),
            Some(i) => {
                write_limbs(&mut s, c.numer(*i));
                let d = c.denom(*i);
                if d != [1] {
                    s.push('/');
                    // the lowest limbs first: distinct denominators differ there
                    match cache
                        .iter()
                        .find(|e| e.2 > e.1 && e.0.first() == d.first() && e.0 == d)
                    {
                        Some(&(_, from, to)) => s.extend_from_within(from..to),
                        None => {
                            let from = s.len();
                            write_limbs(&mut s, d);
                            cache[next] = (d, from, s.len());
                            next = (next + 1) % DENOM_CACHE;
                        }
                    }
                }
            }
        }
    }
    s.push('\n');
    s
}

impl Print for f64 {
    /// A JSON number (`null` for a non-finite value, which the writers never receive).
    fn json(&self) -> Value {
        serde_json::Number::from_f64(*self).map_or(Value::Null, Value::Number)
    }
    /// The shortest text that reads back to the same `f64` (Rust's formatting), in
    /// exponent form outside `[1e-5, 1e16)` so that `1e-91` is not 91 zeros long.
    fn text(&self) -> String {
        let mut out = String::new();
        self.write_text(&mut out);
        out
    }
    /// The nearest `f64`.
    fn of(q: &Rational) -> Self {
        q.to_f64()
    }
    fn write_text(&self, out: &mut String) {
        let a = self.abs();
        if !a.is_finite() {
            out.push_str(&format!("{self}"));
        } else if may_tie(*self) {
            out.push_str(&text_by_format(*self));
        } else {
            let plain = *self == 0.0 || (1e-5..1e16).contains(&a);
            shortest_text(*self, plain, out);
        }
    }
}

/// A JSON array of the numbers of `v`.
pub fn json_vec<T: Print>(v: &[T]) -> Value {
    Value::Array(v.iter().map(Print::json).collect())
}

/// A JSON array of exact input values `v`, printed as `T` ([`Print::of`]).
pub fn json_exact_vec<T: Print>(v: &[Rational]) -> Value {
    Value::Array(v.iter().map(|q| T::of(q).json()).collect())
}

/// A JSON array of arrays of the numbers of `m`.
pub fn json_mat<T: Print>(m: &[Vec<T>]) -> Value {
    Value::Array(m.iter().map(|r| json_vec(r)).collect())
}

/// The text forms of the numbers of `v`, joined by `sep`.
pub fn text_vec<T: Print>(v: &[T], sep: &str) -> String {
    let mut out = String::new();
    write_text_vec(&mut out, v, sep);
    out
}

/// [`text_vec`] appended to `out`.
pub fn write_text_vec<T: Print>(out: &mut String, v: &[T], sep: &str) {
    for (i, x) in v.iter().enumerate() {
        if i > 0 {
            out.push_str(sep);
        }
        x.write_text(out);
    }
}

/// `true` unless `x` is provably not a tie between two shortest round-trip decimals (then
/// every shortest, closest printer gives the same digits). Why: a shortest round-trip
/// decimal of a double has at most 17 significant digits, and two `n`-digit neighbours
/// `d·10^q`, `(d + 1)·10^q` both read back to `x` only if `10^q ≤ ulp(x) ≤ 2^-52 |x|`, so
/// `n ≥ 17`: a tie is `x = (d + 1/2)·10^q` with exactly 18 significant digits. A normal
/// `x = m·2^-k` with `m` odd and `k > 0` has exactly as many as `m·5^k`, which is at least
/// `2^(bits(m) − 1 + 2.32 k)`, above `10^18 ≈ 2^59.8` when the test below says so (so 19 or
/// more digits: no tie). Integers (`k ≤ 0`) and subnormal numbers take the general route.
fn may_tie(x: f64) -> bool {
    if !x.is_normal() {
        return true;
    }
    let bits = x.abs().to_bits();
    let mant = (bits & ((1 << 52) - 1)) | (1 << 52);
    let e = ((bits >> 52) & 0x7ff) as i64 - 1075; // x = mant · 2^e
    let tz = i64::from(mant.trailing_zeros());
    let k = -(e + tz);
    let m_bits = 53 - tz;
    k <= 0 || 100 * (m_bits - 1) + 232 * k < 5980
}

/// The text of a finite `f64` that is not a tie ([`may_tie`]) exactly as Rust's `{}`
/// (`plain`) or `{:e}` formatting prints it, from the shortest round-trip digits of `zmij`
/// (both print the shortest decimal that reads back to the same `f64`, the closest one;
/// `tests/io_print.rs` compares the two on random bit patterns) laid out without the
/// general formatting machinery (the hot path of `coords --f64` text). `zmij` (Schubfach)
/// took 26 ns per coordinate-like value here where `ryu` took 37 ns, with the same text
/// on 30 million random values but for its `e+` exponent sign.
fn shortest_text(x: f64, plain: bool, out: &mut String) {
    let mut buf = zmij::Buffer::new();
    let r = buf.format_finite(x);
    // in the plain range zmij lays the digits out as `{}` does (`d.ddd`, `0.000ddd`), but
    // for a `.0` after an integer: its text is used as it is
    if plain && !r.contains('e') {
        out.push_str(r.strip_suffix(".0").unwrap_or(r));
        return;
    }
    let (neg, r) = match r.strip_prefix('-') {
        Some(t) => (true, t),
        None => (false, r),
    };
    // zmij prints `m[.f][e±k]` (`e+k` for positive exponents, which `parse` reads); read
    // its digits and the decimal exponent `e` of the first significant digit (value =
    // 0.d1d2… · 10^e)
    let (mant, exp10) = match r.split_once('e') {
        Some((m, e)) => (m, e.parse::<i32>().unwrap_or(0)),
        None => (r, 0),
    };
    let (int, frac) = mant.split_once('.').unwrap_or((mant, ""));
    // the digits side by side on the stack (zmij prints at most 17 of them)
    let mut bytes = [0u8; 40];
    let len = (int.len() + frac.len()).min(bytes.len());
    for (slot, b) in bytes.iter_mut().zip(int.bytes().chain(frac.bytes())) {
        *slot = b;
    }
    let digits = std::str::from_utf8(&bytes[..len]).unwrap_or_default();
    let lead = digits.len() - digits.trim_start_matches('0').len();
    let point = int.len() as i32 - lead as i32 + exp10; // digits before the decimal point
    let digits = digits.trim_matches('0');
    if neg {
        out.push('-');
    }
    if digits.is_empty() {
        out.push('0');
        if !plain {
            out.push_str("e0");
        }
        return;
    }
    if plain {
        if point <= 0 {
            out.push_str("0.");
            out.extend(std::iter::repeat_n('0', (-point) as usize));
            out.push_str(digits);
        } else if point as usize >= digits.len() {
            out.push_str(digits);
            out.extend(std::iter::repeat_n('0', point as usize - digits.len()));
        } else {
            out.push_str(&digits[..point as usize]);
            out.push('.');
            out.push_str(&digits[point as usize..]);
        }
    } else {
        out.push_str(&digits[..1]);
        if digits.len() > 1 {
            out.push('.');
            out.push_str(&digits[1..]);
        }
        out.push('e');
        out.push_str(itoa::Buffer::new().format(point - 1));
    }
}

/// [`Print::text`] of an `f64` computed by Rust's own formatting (`{}` / `{:e}`), the
/// independent route the fast printer is tested against.
#[doc(hidden)]
pub fn text_by_format(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 || (1e-5..1e16).contains(&a) || !a.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::{div_2by1, div_2by1_estimate, TEN19};

    /// `div_2by1` against `u128` division (the independent route) on random `hi < 10^19`,
    /// `lo`, on the extremes, and on at least 50 inputs that need the rare second
    /// correction (found by the estimate alone, so the out-of-line branch is exercised).
    #[test]
    fn div_2by1_is_the_u128_division() {
        let d = u128::from(TEN19);
        let check = |hi: u64, lo: u64| {
            let n = (u128::from(hi) << 64) | u128::from(lo);
            assert_eq!(
                div_2by1(hi, lo),
                ((n / d) as u64, (n % d) as u64),
                "{hi} {lo}"
            );
        };
        for hi in [0, 1, TEN19 / 2, TEN19 - 2, TEN19 - 1] {
            for lo in [0, 1, TEN19 - 1, TEN19, TEN19 + 1, u64::MAX - 1, u64::MAX] {
                check(hi, lo);
            }
        }
        let mut s: u64 = 11;
        let mut fixes = 0;
        let mut tries = 0u64;
        while fixes < 50 {
            tries += 1;
            assert!(tries < 100_000_000, "no second correction in {tries} tries");
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let (hi, lo) = (
                s % TEN19,
                s.rotate_left(29) ^ s.wrapping_mul(0x9e37_79b9_7f4a_7c15),
            );
            if div_2by1_estimate(hi, lo).1 >= TEN19 {
                fixes += 1;
            }
            check(hi, lo);
        }
    }
}
