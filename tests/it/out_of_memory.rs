//! An allocation failure is exit status 3 with a message, never an abort (exit 134):
//! past `CATCHECK_MAX_MEMORY`, and when the system refuses (`ulimit -v`).

use catcheck_gen::files::{discrete_theory, fresh_dir};
use std::process::Command;

const EXE: &str = env!("CARGO_BIN_EXE_catcheck");

fn check(out: std::process::Output) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{err}");
    assert!(
        err.contains("catcheck: out of memory: allocating "),
        "{err}"
    );
    assert!(err.contains("limit "), "{err}");
}

#[test]
fn past_the_budget_is_exit_3_with_a_message() {
    let d = fresh_dir("oom");
    // `iso` of 300,000 objects peaks at about 150 MB resident here, far past 10M (30,000 objects,
    // 21 MB resident with the program, came too close once the text printers stopped building
    // the witness's JSON).
    let p = discrete_theory(&d, 300_000);
    let out = Command::new(EXE)
        .args(["iso"])
        .arg(&p)
        .arg(&p)
        .env("CATCHECK_MAX_MEMORY", "10M")
        .output()
        .unwrap();
    check(out);
    // Under `ulimit -v` the system's refusal is the same exit 3. (`iso` of 30,000 objects needs
    // about 21 MB of resident memory, which fits in 40,000 KB of address space with the program
    // itself; 300,000 objects, about ten times that, do not.)
    let big = discrete_theory(&d, 300_000);
    let out = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -v 40000 && exec '{EXE}' iso '{0}' '{0}'",
            big.display()
        ))
        .output()
        .unwrap();
    check(out);
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn an_unreadable_budget_is_a_usage_error() {
    let out = Command::new(EXE)
        .args(["check", "missing.json"])
        .env("CATCHECK_MAX_MEMORY", "lots")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("CATCHECK_MAX_MEMORY=lots"), "{err}");
}

#[test]
fn the_max_memory_flag_wins_over_the_variable() {
    let d = fresh_dir("oom-flag");
    let p = discrete_theory(&d, 300_000);
    // The flag's 10M is below what `iso` of 300,000 objects needs (about 150 MB), the
    // variable's 1G above it: the flag decides. The flag is the memory limit of the command's
    // budget too: the reading stops at its periodic check, undecided (exit status 3), naming
    // the flag, before the allocator has to end the process.
    let out = Command::new(EXE)
        .args(["--max-memory", "10M", "iso"])
        .arg(&p)
        .arg(&p)
        .env("CATCHECK_MAX_MEMORY", "1G")
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert_eq!(out.status.code(), Some(3), "{text}");
    assert!(text.starts_with("undecided: reading "), "{text}");
    assert!(
        text.ends_with("; stopped by the memory limit (--max-memory 10M)\n"),
        "{text}"
    );
    // With the variable alone the limit is the process's only: the allocator ends it.
    let out = Command::new(EXE)
        .args(["iso"])
        .arg(&p)
        .arg(&p)
        .env("CATCHECK_MAX_MEMORY", "10M")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    check(out);
    assert!(
        err.contains("limit 10485760 bytes; set --max-memory"),
        "{err}"
    );
    // ... and the other way round; the flag may follow the command too.
    let out = Command::new(EXE)
        .arg("iso")
        .arg(&p)
        .arg(&p)
        .args(["--max-memory", "1G"])
        .env("CATCHECK_MAX_MEMORY", "10M")
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for bad in ["lots", "0", "1X", "4Q"] {
        let out = Command::new(EXE)
            .args(["--max-memory", bad, "check", "missing.json"])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{bad}: {err}");
        assert!(err.contains("--max-memory"), "{bad}: {err}");
        assert!(err.contains("expected a size"), "{bad}: {err}");
    }
    let _ = std::fs::remove_dir_all(&d);
}
