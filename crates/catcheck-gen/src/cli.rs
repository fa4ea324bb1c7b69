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

/// Writes a copy of the theory file `theory` with `entries` added after its own (the entries a
/// command printed with `--json`, pasted back) to `d/name`, and returns that path. Panics when
/// the file cannot be read, is not a theory file, or the copy cannot be written.
pub fn with_entries(
    theory: &str,
    entries: impl IntoIterator<Item = serde_json::Value>,
    d: &std::path::Path,
    name: &str,
) -> std::path::PathBuf {
    let text = std::fs::read_to_string(theory).unwrap_or_else(|e| panic!("{theory}: {e}"));
    let mut file: serde_json::Value =
        serde_json::from_str(&text).unwrap_or_else(|e| panic!("{theory}: not JSON ({e})"));
    file["entries"]
        .as_array_mut()
        .unwrap_or_else(|| panic!("{theory}: no entries"))
        .extend(entries);
    let p = d.join(name);
    std::fs::write(&p, file.to_string()).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    p
}

/// [`run`], and how long the program took ([`output_timed`]): for the tests of `--timeout`
/// (tests/it/budgets*.rs), which compare it with [`timeout_bound`].
pub fn run_timed(exe: &str, args: &[&str]) -> (i32, String, String, std::time::Duration) {
    let (out, took) = output_timed(Command::new(exe).args(args));
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
        took,
    )
}

/// Runs `cmd` to its end with its standard output and error captured (as
/// [`Command::output`]) and returns them with how long the program took: its time on the wall
/// clock (start-up included), or the processor time it used (user and system, all its threads)
/// when that is less. On a loaded machine a program waits for a core, so its wall-clock time
/// says more about the load than about the program; the processor time it used does not grow
/// with the load, and a program that kept working past its deadline used it (the tests' inputs
/// take far longer than their limits). So a bound on this time holds at any load, and still
/// fails for a program that does not stop. Panics when the program cannot be started.
pub fn output_timed(cmd: &mut Command) -> (std::process::Output, std::time::Duration) {
    use std::io::Read;
    use std::process::Stdio;
    let t = std::time::Instant::now();
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot run {cmd:?}: {e}"));
    let read = |mut r: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut v = Vec::new();
            let _ = r.read_to_end(&mut v);
            v
        })
    };
    let out = read(Box::new(child.stdout.take().unwrap()));
    let err = read(Box::new(child.stderr.take().unwrap()));
    let (status, cpu) = wait_with_cpu(&mut child);
    let wall = t.elapsed();
    let output = std::process::Output {
        status,
        stdout: out.join().unwrap(),
        stderr: err.join().unwrap(),
    };
    (output, cpu.map_or(wall, |c| c.min(wall)))
}

/// Waits for `child` and returns its status and, where the system says it (`wait4`), the
/// processor time it used.
#[cfg(unix)]
fn wait_with_cpu(
    child: &mut std::process::Child,
) -> (std::process::ExitStatus, Option<std::time::Duration>) {
    use std::os::unix::process::ExitStatusExt;
    let pid = child.id() as libc::pid_t;
    let mut status: libc::c_int = 0;
    // SAFETY: an all-zero `rusage` is a valid value of the plain C struct.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    loop {
        // SAFETY: `pid` is our own child, not yet waited for; the pointers are to live locals.
        let r = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
        if r == pid {
            break;
        }
        if r == -1 && std::io::Error::last_os_error().kind() == std::io::ErrorKind::Interrupted {
            continue;
        }
        panic!("wait4({pid}): {}", std::io::Error::last_os_error());
    }
    let tv = |t: libc::timeval| {
        std::time::Duration::from_secs(t.tv_sec as u64)
            + std::time::Duration::from_micros(t.tv_usec as u64)
    };
    (
        std::process::ExitStatus::from_raw(status),
        Some(tv(usage.ru_utime) + tv(usage.ru_stime)),
    )
}

#[cfg(not(unix))]
fn wait_with_cpu(
    child: &mut std::process::Child,
) -> (std::process::ExitStatus, Option<std::time::Duration>) {
    (child.wait().unwrap(), None)
}

/// How long a command given `--timeout limit` may take: the documented bound (10% of the limit or
/// 0.2 s, whichever is larger) plus 1.5 s of slack for start-up and a loaded 2-core machine, for
/// the time that [`output_timed`] gives.
pub fn timeout_bound(limit: f64) -> std::time::Duration {
    std::time::Duration::from_secs_f64(limit + (0.1 * limit).max(0.2) + 1.5)
}
