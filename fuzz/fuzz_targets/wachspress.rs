//! Exact Wachspress identities at interior, boundary, vertex and arbitrary points (the body lives in `polardual::fuzz::wachspress`).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    polardual::fuzz::wachspress(data);
});
