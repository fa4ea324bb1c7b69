//! What the command-line programs (`catcheck` and `catcheck-bench`) share about reporting: the
//! exit statuses and the progress line on a terminal.
//!
//! Design decisions:
//! - The exit statuses are one convention for every command of both programs: 0 the property
//!   holds (or a benchmark's checks all hold), 1 it does not, 2 an input or usage error (also a
//!   benchmark answer that failed its check), 3 undecided within the limits.
//! - Progress goes to standard error and only when standard error is a terminal, as one line
//!   rewritten in place; piped or redirected output stays exactly the program's answer.

use std::io::{IsTerminal, Write};

/// The property holds.
pub const EXIT_HOLDS: i32 = 0;
/// The property does not hold.
pub const EXIT_FAILS: i32 = 1;
/// Input or usage error.
pub const EXIT_USAGE: i32 = 2;
/// Undecided within the limits.
pub const EXIT_UNDECIDED: i32 = 3;

/// Whether progress is shown: standard error is a terminal.
pub fn shown() -> bool {
    std::io::stderr().is_terminal()
}

/// Replaces the progress line with `{who}: {msg}` (`who` names the program and command, e.g.
/// `catcheck: count`), when standard error is a terminal; nothing otherwise.
pub fn line(who: &str, msg: &str) {
    let mut err = std::io::stderr();
    if err.is_terminal() {
        let _ = write!(err, "\r\x1b[K{who}: {msg}");
        let _ = err.flush();
    }
}

/// Clears the progress line, when standard error is a terminal.
pub fn clear() {
    let mut err = std::io::stderr();
    if err.is_terminal() {
        let _ = write!(err, "\r\x1b[K");
        let _ = err.flush();
    }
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
            std::process::exit(141);
        }
        default_hook(info)
    }));
}
