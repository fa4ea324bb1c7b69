//! Certificates (`catcheck verify`): the body is `checks::certificate` (fuzz/checks.rs).
//! `tests/it/fuzz_replay.rs` runs the same body over the seeds and past crashes on `cargo test`.
#![no_main]
use libfuzzer_sys::fuzz_target;

#[path = "../checks.rs"]
mod checks;

fuzz_target!(|data: &[u8]| checks::certificate(data));
