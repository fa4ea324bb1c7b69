//! The part files of `catcheck enumerate merge`: the body is `checks::enumerate_merge`
//! (fuzz/checks.rs). `tests/it/fuzz_replay.rs` runs the same body over the seeds and past
//! crashes on `cargo test`.
#![no_main]
use libfuzzer_sys::fuzz_target;

#[path = "../checks.rs"]
mod checks;

fuzz_target!(|data: &[u8]| checks::enumerate_merge(data));
