//! `catcheck bench ...` is no longer a command of `catcheck`: the benchmarks are the program
//! `catcheck-bench`. The old command fails with the usage status and names the new one.

use std::process::Command;

#[test]
fn catcheck_bench_names_the_new_command() {
    for args in [
        &["bench", "iso", "--quick", "--pairs", "2"][..],
        &["bench"][..],
        &["bench", "count", "--help"][..],
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_catcheck"))
            .args(args)
            .output()
            .expect("run catcheck");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}");
        assert!(
            err.contains("cargo run --release -p catcheck-bench --"),
            "{args:?}: {err}"
        );
    }
    let out = Command::new(env!("CARGO_BIN_EXE_catcheck"))
        .args(["bench", "iso", "--quick", "--pairs", "2"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("catcheck-bench -- iso --quick --pairs 2"),
        "{err}"
    );
    // hidden from the help
    let out = Command::new(env!("CARGO_BIN_EXE_catcheck"))
        .arg("--help")
        .output()
        .unwrap();
    assert!(!String::from_utf8_lossy(&out.stdout).contains("bench"));
}
