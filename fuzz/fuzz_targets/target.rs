//! Target files (`gripper ... --target-file`): the body is `checks::target_file` (fuzz/checks.rs).
//! `tests/it/fuzz_replay.rs` runs the same body over the seeds and past crashes on `cargo test`.
#![no_main]
use libfuzzer_sys::fuzz_target;

#[path = "../checks.rs"]
mod checks;

fuzz_target!(|data: &[u8]| checks::target_file(data));
