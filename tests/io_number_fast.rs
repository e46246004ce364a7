//! The machine-word fast path of decimal parsing against the big-integer route: the same
//! rational for every short decimal (the independent route builds `numerator / 10^k` from
//! decimal strings with `Scalar::from_decimal_ratio`).

use polardual::io::parse_number;
use polardual::{Rational, Scalar};

#[test]
fn short_decimals_read_to_the_same_rationals() {
    let mut s: u64 = 7;
    for _ in 0..20_000 {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let digits = 1 + (s >> 60) as usize; // 1..=16 digits
        let m = (s >> 4) % 10u64.pow(digits as u32);
        let frac = ((s >> 20) % (digits as u64 + 1)) as usize;
        let exp = ((s >> 30) % 13) as i64 - 6;
        let neg = (s >> 40) & 1 == 1;
        let body = format!("{m:0digits$}");
        let text = format!(
            "{}{}.{}e{exp}",
            if neg { "-" } else { "" },
            &body[..digits - frac],
            &body[digits - frac..]
        );
        let scale = exp - frac as i64;
        let numer = format!("{}{}", if neg { "-" } else { "" }, m);
        let expected = if scale >= 0 {
            Rational::from_decimal_ratio(&format!("{numer}{}", "0".repeat(scale as usize)), "1")
        } else {
            Rational::from_decimal_ratio(&numer, &format!("1{}", "0".repeat((-scale) as usize)))
        }
        .unwrap();
        assert_eq!(parse_number::<Rational>(&text), Ok(expected), "{text}");
    }
}

/// Fractions `±p/q` of 1 to 20 digits each (the fast path takes at most 18 per part, so
/// both routes are exercised), leading zeros included, against the big-integer route
/// (`from_decimal_ratio` on the same digit strings).
#[test]
fn short_fractions_read_to_the_same_rationals() {
    let mut s: u64 = 11;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        s
    };
    for _ in 0..20_000 {
        let mut part = |nonzero: bool| {
            let r = next();
            let digits = 1 + (r >> 59) as usize % 20; // 1..=20 digits
            let mut t: String = (0..digits)
                .map(|i| char::from(b'0' + (((r >> (i % 16 * 4)) + i as u64) % 10) as u8))
                .collect();
            if nonzero && t.bytes().all(|b| b == b'0') {
                t.push('7');
            }
            t
        };
        let (p, q) = (part(false), part(true));
        let sign = ["", "-", "+"][(next() % 3) as usize];
        let text = format!("{sign}{p}/{q}");
        let numer = format!("{}{p}", if sign == "-" { "-" } else { "" });
        let expected = Rational::from_decimal_ratio(&numer, &q).unwrap();
        assert_eq!(parse_number::<Rational>(&text), Ok(expected), "{text}");
    }
    // the words are still refused in any case (read without a lowercase copy now)
    for w in ["nan", "NaN", "-Inf", "+INFINITY", "iNf"] {
        assert!(parse_number::<Rational>(w).is_err(), "{w}");
    }
}
