//! Exact identities of the hull on arbitrary small, degenerate inputs (the body lives in
//! `polardual::fuzz::hull`).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    polardual::fuzz::hull(data);
});
