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
