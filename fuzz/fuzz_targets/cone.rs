//! Vector coordinates in cones of small integer rays against brute force (the body lives in `polardual::fuzz::cone`).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    polardual::fuzz::cone(data);
});
