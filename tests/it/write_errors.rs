//! A write error on standard output or standard error is exit status 2 with a
//! message (141 for a closed pipe, tests/it/cli_conventions.rs), never a panic (exit 101). The
//! full disk is `/dev/full`, whose every write fails with ENOSPC.

use std::fs::File;
use std::process::{Command, Stdio};

const EXE: &str = env!("CARGO_BIN_EXE_catcheck");

fn full() -> File {
    File::options().write(true).open("/dev/full").unwrap()
}

/// Runs `args` from the package root with standard output on `/dev/full`: (status, stderr).
fn stdout_full(args: &[&str]) -> (Option<i32>, String) {
    let out = Command::new(EXE)
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(full())
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn a_full_standard_output_is_exit_2_with_a_message() {
    let z3 = "theories/group_z3.json";
    let cases: &[&[&str]] = &[
        &["check", "theories/iso_objects.json"],
        &["check", "theories/iso_objects.json", "--json"],
        &["count", "--n", "1024", "--scale", "3", "--blocks", "4"],
        &["iso", z3, z3],
        &["skeleton", z3],
        &["functors", z3, z3, "--all"],
        &["functors", z3, z3, "--all", "--json"],
        &["enumerate", "--arrows", "3"],
        &["canon", z3],
        &["gripper", "simulate", "--runs", "2", "--cycles", "10"],
        &["completions", "bash"],
        &["--help"],
        &["check", "--help"],
    ];
    for args in cases {
        let (code, err) = stdout_full(args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(
            err.contains("catcheck: writing standard output: No space left on device"),
            "{args:?}: {err}"
        );
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        // Said once, not again by the last flush.
        assert_eq!(
            err.matches("writing standard output").count(),
            1,
            "{args:?}: {err}"
        );
    }
}

#[test]
fn a_full_standard_error_is_exit_2_not_a_panic() {
    let cases: &[&[&str]] = &[
        &["check", "missing.json"],
        &["count", "--n", "5", "--scale", "2", "--blocks", "3"],
        &["iso", "missing.json", "missing.json"],
        &["no-such-command"],
    ];
    for args in cases {
        for stdout_too in [false, true] {
            let mut cmd = Command::new(EXE);
            cmd.args(*args)
                .current_dir(env!("CARGO_MANIFEST_DIR"))
                .stderr(full());
            if stdout_too {
                cmd.stdout(full());
            } else {
                cmd.stdout(Stdio::piped());
            }
            let out = cmd.output().unwrap();
            assert_eq!(
                out.status.code(),
                Some(2),
                "{args:?} (stdout full: {stdout_too})"
            );
        }
    }
}
