//! Running a program of the workspace from a test: the one helper that every command-line test
//! uses (`catcheck` from the root package's tests, `catcheck-bench` from its own).
//!
//! The executable's path comes from the caller (`env!("CARGO_BIN_EXE_catcheck")`), because Cargo
//! sets that variable only for the integration tests of the package that owns the binary.

use std::process::Command;

/// Runs `exe` with `args` in the current directory (the package's root under `cargo test`) and
/// returns its exit status (-1 when killed by a signal), standard output and standard error.
/// Panics when the program cannot be started: the test cannot go on without it.
pub fn run(exe: &str, args: &[&str]) -> (i32, String, String) {
    let out = Command::new(exe)
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {exe}: {e}"));
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The last line of `stdout` read as JSON (the `--json` document of a command). Panics, naming
/// the output, when there is none or it is not JSON.
pub fn last_json(stdout: &str) -> serde_json::Value {
    let line = stdout.lines().last().unwrap_or("");
    serde_json::from_str(line).unwrap_or_else(|e| panic!("not JSON ({e}): {stdout}"))
}

/// [`run`], and how long the program took on the wall clock (start-up included): for the tests
/// of `--timeout` (tests/budgets*.rs), which compare it with [`timeout_bound`].
pub fn run_timed(exe: &str, args: &[&str]) -> (i32, String, String, std::time::Duration) {
    let t = std::time::Instant::now();
    let (code, out, err) = run(exe, args);
    (code, out, err, t.elapsed())
}

/// How long a command given `--timeout limit` may take: the documented bound (10% of the limit or
/// 0.2 s, whichever is larger) plus 1.5 s of slack for start-up and a loaded 2-core machine.
pub fn timeout_bound(limit: f64) -> std::time::Duration {
    std::time::Duration::from_secs_f64(limit + (0.1 * limit).max(0.2) + 1.5)
}
