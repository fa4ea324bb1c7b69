//! Command lines (one argument per line) through the program's own flag definitions and the
//! library's checks of the size and number arguments: the body is `args_check::args`
//! (fuzz/args_check.rs). `tests/it/fuzz_replay.rs` runs the same body over the seeds and past
//! crashes on `cargo test`.
#![no_main]
use libfuzzer_sys::fuzz_target;

/// The flag definitions of the `catcheck` program, as `src/main.rs` sees them.
#[allow(dead_code, missing_docs)]
#[path = "../../src/cli/args.rs"]
mod cli_args;
#[allow(dead_code, missing_docs)]
#[path = "../../src/cli/help.rs"]
mod cli_help;
mod cli {
    pub(crate) use super::cli_args as args;
    pub(crate) use super::cli_help as help;
}

#[path = "../args_check.rs"]
mod args_check;

fuzz_target!(|data: &[u8]| args_check::args(data));
