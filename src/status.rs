//! What the command-line programs (`catcheck` and `catcheck-bench`) share about reporting: the
//! exit statuses and the progress line on a terminal.
//!
//! Design decisions:
//! - The exit statuses are one convention for every command of both programs: 0 the property
//!   holds (or a benchmark's checks all hold), 1 it does not, 2 an input or usage error (also a
//!   benchmark answer that failed its check), 3 undecided within the limits, 141 standard
//!   output closed early (every write to standard output, the last flush included), 130
//!   interrupted by Ctrl-C (SIGINT), with no output file left partial.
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
/// Standard output was closed before everything was written (`catcheck ... | head`): the
/// status of a process killed by SIGPIPE (128 + 13), as other Unix tools end.
pub const EXIT_CLOSED_STDOUT: i32 = 141;
/// Interrupted by Ctrl-C (SIGINT): the status of a process killed by SIGINT (128 + 2). No output
/// file is left partial: the handler removes the temporaries of [`crate::output`] first.
pub const EXIT_INTERRUPTED: i32 = 130;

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

/// A progress line with a count, a rate and an estimated time to go, redrawn at most five
/// times a second (and only on a terminal, as [`line()`]).
#[derive(Debug)]
pub struct Meter {
    who: &'static str,
    start: std::time::Instant,
    last: Option<std::time::Instant>,
    shown: bool,
}

impl Meter {
    /// A meter for the program and command `who` (e.g. `catcheck: enumerate`), started now.
    pub fn new(who: &'static str) -> Meter {
        Meter {
            who,
            start: std::time::Instant::now(),
            last: None,
            shown: shown(),
        }
    }

    /// Shows `{msg}: {done}/{total} {what} ({percent}%), {rate}/s, ETA {time}`; the estimate
    /// assumes the rest goes at the rate so far. Nothing when not on a terminal or when the
    /// line was drawn less than 0.2 s ago (unless `done == total`).
    pub fn show(&mut self, msg: &str, done: u64, total: u64, what: &str) {
        if !self.shown {
            return;
        }
        let now = std::time::Instant::now();
        if done < total
            && self
                .last
                .is_some_and(|t| now - t < std::time::Duration::from_millis(200))
        {
            return;
        }
        self.last = Some(now);
        line(
            self.who,
            &meter_text(msg, done, total, what, (now - self.start).as_secs_f64()),
        );
    }
}

/// The text of a [`Meter`] line after `secs` seconds.
pub fn meter_text(msg: &str, done: u64, total: u64, what: &str, secs: f64) -> String {
    let pct = if total == 0 {
        100.0
    } else {
        100.0 * done as f64 / total as f64
    };
    let mut t = format!("{msg}: {done}/{total} {what} ({pct:.1}%)");
    if secs > 0.0 && done > 0 {
        let rate = done as f64 / secs;
        t.push_str(&format!(", {rate:.1}/s"));
        if done < total {
            let eta = secs * (total - done) as f64 / done as f64;
            t.push_str(&format!(", ETA {}", hms(eta)));
        }
    }
    t
}

/// Seconds as `h:mm:ss` (or `m:ss` under an hour).
fn hms(secs: f64) -> String {
    let s = secs.round() as u64;
    let (h, m, s) = (s / 3600, (s / 60) % 60, s % 60);
    if h > 0 {
        format!("{h}:{m:02}:{s:02}")
    } else {
        format!("{m}:{s:02}")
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
            std::process::exit(EXIT_CLOSED_STDOUT);
        }
        default_hook(info)
    }));
}

#[cfg(test)]
mod tests {
    use super::meter_text;

    #[test]
    fn meter_text_has_rate_and_eta() {
        assert_eq!(
            meter_text("1 object", 25, 100, "units", 10.0),
            "1 object: 25/100 units (25.0%), 2.5/s, ETA 0:30"
        );
        assert_eq!(
            meter_text("x", 100, 100, "units", 4000.0),
            "x: 100/100 units (100.0%), 0.0/s"
        );
        assert_eq!(meter_text("x", 0, 7, "units", 1.0), "x: 0/7 units (0.0%)");
        assert_eq!(
            meter_text("x", 1, 3, "units", 3600.0),
            "x: 1/3 units (33.3%), 0.0/s, ETA 2:00:00"
        );
    }
}
