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
//! - Every line the programs print goes through [`write_stdout`] or [`write_stderr`], which
//!   return the write's error instead of panicking as `println!` does: a full disk or a closed
//!   descriptor becomes exit status 2 with a message (`writing standard output: No space left
//!   on device`), and a closed pipe on standard output exit 141, recorded by [`stdout_closed`]
//!   so that the program ends quietly. When standard error itself fails there is nowhere to say
//!   so: the program ends with status 2 and no message.

use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};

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

/// Set once a write to standard output found the pipe closed (`EPIPE`).
static STDOUT_CLOSED: AtomicBool = AtomicBool::new(false);

/// Set once any write to standard output failed (its error is the command's, reported once).
static STDOUT_FAILED: AtomicBool = AtomicBool::new(false);

/// A failed write to standard output or standard error: `writing standard output: <error>`.
#[derive(Debug)]
pub struct OutputError {
    /// `"standard output"` or `"standard error"`.
    pub stream: &'static str,
    /// The error of the write.
    pub error: std::io::Error,
}

impl std::fmt::Display for OutputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "writing {}: {}", self.stream, self.error)
    }
}

impl std::error::Error for OutputError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.error)
    }
}

/// Whether a write to standard output has found the pipe closed (`catcheck ... | head`): the
/// program then ends with [`EXIT_CLOSED_STDOUT`] and says nothing.
pub fn stdout_closed() -> bool {
    STDOUT_CLOSED.load(Ordering::Relaxed)
}

/// Records `e`, an error of writing standard output, as a closed pipe if it is one.
pub fn note_stdout_error(e: &std::io::Error) {
    STDOUT_FAILED.store(true, Ordering::Relaxed);
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        STDOUT_CLOSED.store(true, Ordering::Relaxed);
    }
}

/// Writes `args` to standard output (line-buffered, as `print!`). A closed pipe is recorded
/// ([`stdout_closed`]) and returned as an error like any other, so that the caller stops.
pub fn write_stdout(args: std::fmt::Arguments<'_>) -> Result<(), OutputError> {
    std::io::stdout().lock().write_fmt(args).map_err(|error| {
        note_stdout_error(&error);
        OutputError {
            stream: "standard output",
            error,
        }
    })
}

/// Flushes standard output (as at exit), recording a closed pipe as [`write_stdout`] does.
pub(crate) fn flush_stdout() -> Result<(), OutputError> {
    std::io::stdout().lock().flush().map_err(|error| {
        note_stdout_error(&error);
        OutputError {
            stream: "standard output",
            error,
        }
    })
}

/// Writes `args` to standard error (unbuffered, as `eprint!`), returning the write's error.
pub fn write_stderr(args: std::fmt::Arguments<'_>) -> Result<(), OutputError> {
    std::io::stderr()
        .lock()
        .write_fmt(args)
        .map_err(|error| OutputError {
            stream: "standard error",
            error,
        })
}

/// The exit status of a program that stopped with an error, after saying `PROGRAM: MESSAGE` on
/// standard error: [`EXIT_CLOSED_STDOUT`] and no message when standard output was found
/// closed, otherwise [`EXIT_USAGE`] (with no message when standard error cannot be written).
pub fn report_error(program: &str, message: &std::fmt::Arguments<'_>) -> i32 {
    if stdout_closed() {
        return EXIT_CLOSED_STDOUT;
    }
    let _ = write_stderr(format_args!("{program}: {message}\n"));
    EXIT_USAGE
}

/// The exit status after the last flush of standard output, for a program that would end with
/// `code`: `code`, or [`EXIT_CLOSED_STDOUT`] when standard output was found closed, or
/// [`EXIT_USAGE`] with `PROGRAM: writing standard output: ...` when the flush failed otherwise.
pub fn finish(program: &str, code: i32) -> i32 {
    match flush_stdout() {
        Ok(()) if stdout_closed() => EXIT_CLOSED_STDOUT,
        Ok(()) => code,
        Err(_) if stdout_closed() => EXIT_CLOSED_STDOUT,
        // The buffered rest of a line whose write failed: that error was already the
        // command's (and reported), the status is already 2.
        Err(_) if code == EXIT_USAGE && STDOUT_FAILED.load(Ordering::Relaxed) => EXIT_USAGE,
        Err(e) => report_error(program, &format_args!("{e}")),
    }
}

/// The exit status after printing a help page, version or usage error (`clap`'s `print`, whose
/// result is `printed`): `code`, or [`EXIT_CLOSED_STDOUT`], or [`EXIT_USAGE`] with
/// `PROGRAM: writing standard output: ...` (`--help >/dev/full`).
pub fn printed(program: &str, printed: std::io::Result<()>, code: i32) -> i32 {
    let done = printed
        .map_err(|error| {
            note_stdout_error(&error);
            OutputError {
                stream: "standard output",
                error,
            }
        })
        .and_then(|()| flush_stdout());
    match done {
        Ok(()) => code,
        Err(_) if stdout_closed() => EXIT_CLOSED_STDOUT,
        Err(e) => report_error(program, &format_args!("{e}")),
    }
}

/// Clears the progress bar, if one is drawn (`catcheck::progress::clear`; nothing without the
/// `progress` feature). The Ctrl-C handler calls it before it says `interrupted`.
pub fn clear() {
    #[cfg(feature = "progress")]
    crate::progress::clear();
}

/// Makes a write to a closed standard output (`catcheck ... | head`) end the process quietly with
/// status 141, the status of a process killed by SIGPIPE, as other Unix tools do, and any other
/// failed `println!`/`eprintln!` end it with status 2: a safety net behind [`write_stdout`] and
/// [`write_stderr`], which the programs' own lines go through.
///
/// Rust ignores SIGPIPE, so `println!` into a closed pipe panics with "failed printing to stdout:
/// Broken pipe". That is not an error of the program's; this panic hook turns exactly that panic
/// into exit 141, a failed print to a full disk into exit 2 with the message (standard error
/// permitting), and leaves every other panic to the default hook. SIGPIPE itself stays ignored,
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
        if msg.starts_with("failed printing to std") {
            crate::output::remove_temporaries();
            let _ = write_stderr(format_args!("error: {msg}\n"));
            std::process::exit(EXIT_USAGE);
        }
        default_hook(info)
    }));
}

/// The one JSON document of a command's `--json` output (GUIDE.md "JSON output"): `body`'s keys
/// (a body that is not an object goes under `value`) with `command` (the subcommand path, for
/// example `"gripper simulate"`) and `catcheck_version` (the package version, as
/// `catcheck::VERSION`). Both programs print through this.
pub fn json_document(command: &str, body: serde_json::Value) -> serde_json::Value {
    let mut map = match body {
        serde_json::Value::Object(m) => m,
        other => {
            let mut m = serde_json::Map::new();
            m.insert("value".to_string(), other);
            m
        }
    };
    map.insert("command".to_string(), command.into());
    map.insert(
        "catcheck_version".to_string(),
        env!("CARGO_PKG_VERSION").into(),
    );
    serde_json::Value::Object(map)
}
