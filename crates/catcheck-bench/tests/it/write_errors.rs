//! Write errors of `catcheck-bench`: a write error on standard output or standard error is
//! exit status 2 with a message, never a panic (exit 101). `/dev/full` fails every write.

use std::fs::File;
use std::process::{Command, Stdio};

const EXE: &str = env!("CARGO_BIN_EXE_catcheck-bench");

fn full() -> File {
    File::options().write(true).open("/dev/full").unwrap()
}

#[test]
fn a_full_standard_output_is_exit_2_with_a_message() {
    let cases: &[&[&str]] = &[
        &["mob", "--quick"],
        &["mob", "--quick", "--json"],
        &["--help"],
    ];
    for args in cases {
        let out = Command::new(EXE)
            .args(*args)
            .stdout(full())
            .stderr(Stdio::piped())
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains("catcheck-bench: writing standard output: No space left on device"),
            "{args:?}: {err}"
        );
        assert_eq!(
            err.matches("writing standard output").count(),
            1,
            "{args:?}: {err}"
        );
    }
}

#[test]
fn a_full_standard_error_is_exit_2_not_a_panic() {
    for args in [&["mob", "--no-such-flag"][..], &["no-such-benchmark"]] {
        let out = Command::new(EXE)
            .args(args)
            .stdout(Stdio::piped())
            .stderr(full())
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
    }
}
