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
