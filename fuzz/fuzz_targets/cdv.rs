//! Colin de Verdière matrices (identities, routes, certified inertia) and tangent-cone
//! vector coordinates of arbitrary small polytopes (the body lives in
//! `polardual::fuzz::cdv`).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    polardual::fuzz::cdv(data);
});
