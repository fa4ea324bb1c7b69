//! Arbitrary bytes into the theory-file and table readers and the checker: must never panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    catcheck::check::fuzz_one(data, &catcheck::mob::kinds(&Default::default()));
});
