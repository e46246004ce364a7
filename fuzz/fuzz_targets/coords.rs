//! Exact Wachspress identities and the f64 path against the exact one, at interior points
//! of arbitrary small polytopes (the body lives in `polardual::fuzz::coords`).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    polardual::fuzz::coords(data);
});
