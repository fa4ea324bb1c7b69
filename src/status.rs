//! What the command-line programs (`catcheck` and `catcheck-bench`) share about reporting: the
//! exit statuses. The progress bar is in `catcheck::progress` (feature `progress`).
//!
//! Design decisions:
//! - The exit statuses are one convention for every command of both programs: 0 the property
//!   holds (or a benchmark's checks all hold), 1 it does not, 2 an input or usage error (also a
//!   benchmark answer that failed its check), 3 undecided within the limits, 141 standard
//!   output closed early (every write to standard output, the last flush included), 130
//!   interrupted by Ctrl-C (SIGINT), with no output file left partial.
//! - Progress goes to standard error and only when standard error is a terminal (and not with
//!   `--json`), as one line rewritten in place; piped or redirected output stays exactly the
//!   program's answer (`catcheck::progress`).

/// The property holds.
pub const EXIT_HOLDS: i32 = 0;
/// The property does not hold.
pub const EXIT_FAILS: i32 = 1;
/// Input or usage error.
pub const EXIT_USAGE: i32 = 2;
/// Undecided within the limits.
pub const EXIT_UNDECIDED: i32 = 3;
/// Standard output was closed before everything was written (`catcheck ... | head`): the
/// status of a process killed by SIGPIPE (128 + 13), as other Unix tools end.
pub const EXIT_CLOSED_STDOUT: i32 = 141;
/// Interrupted by Ctrl-C (SIGINT): the status of a process killed by SIGINT (128 + 2). No output
/// file is left partial: the handler removes the temporaries of [`crate::output`] first.
pub const EXIT_INTERRUPTED: i32 = 130;

/// Clears the progress bar, if one is drawn (`catcheck::progress::clear`; nothing without the
/// `progress` feature). The Ctrl-C handler calls it before it says `interrupted`.
pub fn clear() {
    #[cfg(feature = "progress")]
    crate::progress::clear();
}

/// Makes a write to a closed standard output (`catcheck ... | head`) end the process quietly with
/// status 141, the status of a process killed by SIGPIPE, as other Unix tools do.
///
/// Rust ignores SIGPIPE, so `println!` into a closed pipe panics with "failed printing to stdout:
/// Broken pipe". That is not an error of the program's; this panic hook turns exactly that panic
/// into exit 141 and leaves every other panic to the default hook. SIGPIPE itself stays ignored,
/// so that writing to a child process that has died (the dreadnaut runs of the benchmarks) is an
/// error the code handles, not a signal that kills the program.
pub fn exit_quietly_on_closed_stdout() {
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let payload = info.payload();
        let msg = payload
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| payload.downcast_ref::<&str>().copied())
            .unwrap_or("");
        if msg.starts_with("failed printing to stdout") && msg.contains("Broken pipe") {
            std::process::exit(EXIT_CLOSED_STDOUT);
        }
        default_hook(info)
    }));
}
