//! Interval enclosures as hard identities: the exact value and the f64 path's value lie in
//! every enclosure (the body lives in `polardual::fuzz::interval`).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    polardual::fuzz::interval(data);
});
