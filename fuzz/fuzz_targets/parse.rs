//! Every reader on arbitrary bytes: no panic, and whatever parses writes back and re-reads
//! to the same rows (the body lives in `polardual::io::fuzz_parse`).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    polardual::fuzz::parse(data);
});
