//! The certified float filter of the f64 path against exact rationals (the body lives in `polardual::fuzz::filter`).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    polardual::fuzz::filter(data);
});
