//! The fast `f64` printer of `io::print` against Rust's own formatting (the independent
//! route: `format!("{}")` / `format!("{:e}")`, which `Print::text` used before).

use polardual::io::print::{text_by_format, Print};

#[test]
fn f64_text_is_rusts_formatting_bit_patterns() {
    // a 64-bit LCG (Knuth's constants) over all bit patterns, plus values of every
    // exponent range and the edges of the plain range
    let mut s: u64 = 1;
    let mut xs: Vec<f64> = vec![
        0.0,
        -0.0,
        1.0,
        -1.0,
        0.1,
        1e-5,
        1e16,
        9.999999999999998e15,
        1e-6,
        123456.0,
        f64::MIN_POSITIVE,
        5e-324,
        f64::MAX,
        0.30000000000000004,
        1.5e300,
        2.5e-300,
    ];
    for _ in 0..200_000 {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        xs.push(f64::from_bits(s));
        // and a value of ordinary size with random digits
        xs.push((s >> 11) as f64 / (1u64 << 53) as f64 * 10f64.powi((s % 40) as i32 - 20));
    }
    for x in xs.into_iter().filter(|x| x.is_finite()) {
        assert_eq!(x.text(), text_by_format(x), "{:#x}", x.to_bits());
    }
}

/// The exact printer's machine-word path (numerator and denominator below `2^128`, printed
/// by `itoa`) against the backend's own decimal string (`Scalar::to_exact_string`, the
/// route `Print::text` takes for larger values): integers, negative values, zero, and
/// fractions around the `u64` and `u128` limits (`2^64 ± k`, `2^128 ± k` over odd and even
/// denominators), so both routes of `write_text` run.
#[test]
fn rational_text_is_the_backends_string() {
    use polardual::{Rational, Scalar};
    let two = Rational::from_i64(2);
    let pow2 = |k: u32| (0..k).fold(Rational::one(), |s, _| s.mul(&two));
    let mut xs = vec![Rational::zero(), Rational::one(), Rational::from_i64(-7)];
    let mut s: u64 = 3;
    for _ in 0..2_000 {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let n = (s >> 33) as i64 - (1 << 30);
        let d = ((s >> 3) % 100_000) as i64 + 1;
        xs.push(Rational::from_ratio(n, d));
    }
    for k in [63, 64, 65, 127, 128, 129] {
        for e in [-3, -1, 0, 1, 2] {
            let big = pow2(k).add(&Rational::from_i64(e));
            for d in [1, 2, 3, 1 << 20] {
                let v = big.div(&Rational::from_i64(d));
                xs.push(v.clone());
                xs.push(v.neg());
                xs.push(Rational::one().div(&v));
            }
        }
    }
    let mut line = String::new();
    for x in &xs {
        let mut one = String::new();
        x.write_text(&mut one);
        assert_eq!(one, x.to_exact_string(), "{x:?}");
        assert_eq!(x.text(), x.to_exact_string());
        line.push(' ');
        x.write_text(&mut line);
    }
    let expected: String = xs
        .iter()
        .map(|x| format!(" {}", x.to_exact_string()))
        .collect();
    assert_eq!(line, expected);
}

/// The exact printer's large path (numerator or denominator beyond `2^128`: the schoolbook
/// conversion by `10^9` on the stack, with the backend's decimal string beyond `2^4096`)
/// against the backend's own decimal string (`Scalar::to_exact_string`, an independent
/// implementation): products of random 64-bit factors of every size up to 80 words, powers
/// of ten and their neighbours (`10^(9k) ± 1`: a base-`10^9` digit of zeros, a carry
/// through all of them), values with runs of zero words, the `2^4096` limit itself, and
/// the 100-gon's sizes (about 870 bits over 870 bits).
#[test]
fn rational_text_large_is_the_backends_string() {
    use polardual::{Rational, Scalar};
    let int = |k: i64| Rational::from_i64(k);
    let pow = |b: i64, k: u32| (0..k).fold(Rational::one(), |s, _| s.mul(&int(b)));
    let mut xs = Vec::new();
    let mut s: u64 = 11;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        s
    };
    for words in 1..=80u32 {
        // a product of `words` random 31-bit factors over one of a random size
        let mut n = Rational::one();
        for _ in 0..words {
            n = n.mul(&int((next() >> 33) as i64 | 1));
        }
        let mut d = Rational::one();
        for _ in 0..(next() % 40) {
            d = d.mul(&int((next() >> 34) as i64 + 2));
        }
        let v = n.div(&d);
        xs.push(v.clone());
        xs.push(v.neg());
        xs.push(Rational::one().div(&v));
    }
    for k in [2u32, 3, 4, 5, 9, 10, 27, 28, 29, 60, 100] {
        let t = pow(10, 9 * k);
        for e in [-1, 0, 1] {
            let v = t.add(&int(e));
            xs.push(v.clone());
            xs.push(Rational::from_i64(7).div(&v));
        }
        // zero words inside: 2^(64k) + 1 and 2^(32k) · 3
        let w = pow(2, 64 * k).add(&int(1));
        xs.push(w.div(&int(3)));
        xs.push(pow(2, 32 * k).mul(&int(3)));
    }
    for k in [4095u32, 4096, 4097, 5000] {
        let v = pow(2, k).add(&int(-1));
        xs.push(v.clone());
        xs.push(v.div(&pow(3, 500)));
        xs.push(pow(3, 101).div(&v));
    }
    let mut line = String::new();
    for x in &xs {
        let mut one = String::new();
        x.write_text(&mut one);
        assert_eq!(one, x.to_exact_string(), "{x:?}");
        line.push(' ');
        x.write_text(&mut line);
    }
    let expected: String = xs
        .iter()
        .map(|x| format!(" {}", x.to_exact_string()))
        .collect();
    assert_eq!(line, expected);
}

/// `write_u128` and the exact printer of `Rational` against Rust's `Display` of `u128`
/// and malachite's decimal string (the independent routes), around every boundary of the
/// base-`10^19` split (`2^64`, `10^19 · 2^64`, `10^38`, `u128::MAX`) and on random values
/// of every bit length.
#[test]
fn u128_and_rational_text_are_the_decimal_strings() {
    use polardual::io::print::{write_ratio_vec, write_u128};
    use polardual::wachspress::Ratio128;
    use polardual::{ExactScalar, Rational, Scalar};
    let ten19: u128 = 10_000_000_000_000_000_000;
    let mut ns: Vec<u128> = vec![
        0,
        1,
        9,
        10,
        u128::from(u64::MAX),
        1 << 64,
        (1 << 64) + 1,
        ten19 - 1,
        ten19,
        ten19 + 1,
        ten19 * ten19 - 1,
        ten19 * ten19,
        ten19 * (1 << 64) - 1,
        ten19 * (1 << 64),
        u128::MAX - 1,
        u128::MAX,
    ];
    let mut s: u64 = 7;
    for k in 0..20_000u32 {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let t = s.wrapping_mul(0x9e3779b97f4a7c15);
        ns.push(((u128::from(s) << 64) | u128::from(t)) >> (k % 128));
    }
    for &n in &ns {
        let mut out = String::new();
        write_u128(&mut out, n);
        assert_eq!(out, n.to_string());
    }
    // p/q in lowest terms printed from machine integers and from the rational
    for w in ns.windows(2) {
        let (n, d) = (w[0] / 3, w[1].max(1));
        let q = Ratio128 { numer: n, denom: d }.to_exact::<Rational>();
        let (_, n, d) = q.to_u128_parts().unwrap();
        let mut out = String::new();
        write_ratio_vec(&mut out, &[Ratio128 { numer: n, denom: d }], " ");
        assert_eq!(out, q.to_exact_string());
        let mut text = String::new();
        q.write_text(&mut text);
        assert_eq!(text, q.to_exact_string());
    }
}

/// `write_limbs` (the fixed-width route's decimal printer: base `10^19` digits by a
/// reciprocal, two digits at a time) against the exact integer type's own decimal string
/// (the independent route), on numbers of 0 to 64 limbs: random limbs, all ones, powers of
/// ten and their neighbours (the digit-group boundaries), and leading zero limbs.
#[test]
fn write_limbs_is_the_integers_decimal_string() {
    use polardual::wide::limbs_to_int;
    use polardual::Int;
    let mut s: u64 = 3;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        s
    };
    let mut cases: Vec<Vec<u64>> = vec![vec![], vec![0], vec![0, 0, 0], vec![u64::MAX; 64]];
    for len in 0..=64usize {
        cases.push((0..len).map(|_| next()).collect());
        let mut v: Vec<u64> = (0..len).map(|_| next() >> (next() % 64)).collect();
        v.push(0); // a leading zero limb
        cases.push(v);
    }
    // 10^k − 1, 10^k, 10^k + 1 for k up to 1 200 (below 2^4096), by schoolbook
    // multiplication by 10 and ±1 with carries
    let mut p: Vec<u64> = vec![1];
    for _ in 0..1200 {
        let mut carry = 0u128;
        for l in p.iter_mut() {
            let t = u128::from(*l) * 10 + carry;
            *l = t as u64;
            carry = t >> 64;
        }
        if carry > 0 {
            p.push(carry as u64);
        }
        let mut minus = p.clone();
        for l in minus.iter_mut() {
            let (d, borrow) = l.overflowing_sub(1);
            *l = d;
            if !borrow {
                break;
            }
        }
        let mut plus = p.clone();
        for l in plus.iter_mut() {
            let (d, c) = l.overflowing_add(1);
            *l = d;
            if !c {
                break;
            }
        }
        cases.extend([minus, p.clone(), plus]);
    }
    for limbs in cases {
        let mut out = String::from("x");
        polardual::io::print::write_limbs(&mut out, &limbs);
        assert_eq!(
            out[1..],
            limbs_to_int::<Int>(&limbs).to_string(),
            "{limbs:?}"
        );
    }
}

/// A `coords` text line of the fixed-width route (`coords_fixed_entry`) against the same
/// coordinates as exact rationals printed by `Print::write_text` (the exact route's
/// printer), on a lattice 20-gon at a point where the values exceed `2^128`, with a `0`
/// slot for a redundant input row.
#[test]
fn fixed_entry_is_the_exact_text() {
    use polardual::{Polytope, Rational, Scalar};
    let q = |a: i64, b: i64| Rational::from_ratio(a, b);
    // a 20-gon: partial sums of 20 directions sorted by angle
    let dirs = [
        (1, 0),
        (3, 1),
        (2, 1),
        (3, 2),
        (1, 1),
        (2, 3),
        (1, 2),
        (1, 3),
        (0, 1),
        (-1, 3),
    ];
    let mut all: Vec<(i64, i64)> = dirs.to_vec();
    all.extend(dirs.iter().map(|&(a, b)| (-a, -b)));
    let (mut x, mut y) = (0, 0);
    let vs: Vec<Vec<Rational>> = all
        .iter()
        .map(|&(a, b)| {
            x += a;
            y += b;
            vec![q(x, 1), q(y, 1)]
        })
        .collect();
    let p = Polytope::from_vertices(&vs).unwrap();
    assert_eq!(p.vertices().len(), 20);
    let w = p.wachspress();
    let pt = [q(417, 64), q(545, 64)];
    let c = w.coordinates_fixed(&pt).expect("inside, small data");
    assert!(w.coordinates_ratios(&pt).is_none(), "beyond u128");
    let exact = w.at(&pt).unwrap().coordinates;
    let slots: Vec<Option<usize>> = (0..20).map(Some).chain([None]).rev().collect();
    let line = polardual::io::print::coords_fixed_entry(&c, &slots);
    let mut expect = String::from("interior 0");
    for b in exact.iter().rev() {
        expect.push(' ');
        b.write_text(&mut expect);
    }
    expect.push('\n');
    assert_eq!(line, expect);
}
