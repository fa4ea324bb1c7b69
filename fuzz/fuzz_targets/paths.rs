//! The command line's check of its outputs against its inputs (`catcheck::output_path::check`):
//! the body is `checks::paths` (fuzz/checks.rs). `tests/it/fuzz_replay.rs` runs the same body
//! over the seeds and past crashes on `cargo test`.
#![no_main]
use libfuzzer_sys::fuzz_target;

#[path = "../checks.rs"]
mod checks;

fuzz_target!(|data: &[u8]| checks::paths(data));
