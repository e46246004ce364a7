//! The hull of at most 10 small-integer points in 2–4D against a brute-force hull (the body lives in `polardual::fuzz::hull_brute`).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    polardual::fuzz::hull_brute(data);
});
