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
