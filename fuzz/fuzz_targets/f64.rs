//! The f64 path against the exact one, within the documented error bound (the body lives in `polardual::fuzz::float`).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    polardual::fuzz::float(data);
});
