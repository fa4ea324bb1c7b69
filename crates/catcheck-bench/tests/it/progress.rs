//! The progress bars of the benchmarks (`catcheck::progress`): nothing on a piped standard
//! error or with `--json`; drawn with a count, a rate and an estimate under
//! `CATCHECK_PROGRESS=always`.

use std::process::Command;

fn bench(args: &[&str], progress: Option<&str>) -> (i32, String, String) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_catcheck-bench"));
    cmd.args(args);
    match progress {
        Some(v) => cmd.env("CATCHECK_PROGRESS", v),
        None => cmd.env_remove("CATCHECK_PROGRESS"),
    };
    let out = cmd.output().expect("catcheck-bench runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

const AXIOMS: [&str; 5] = ["axioms", "--groups", "4x3,5x2", "--posets", "6"];
const GRIPPER: [&str; 9] = [
    "gripper",
    "--runs",
    "6",
    "--numpy-runs",
    "1",
    "--cycles",
    "100",
    "--python",
    "/nonexistent/python3",
];

#[test]
fn piped_or_json_benchmarks_print_nothing_on_stderr() {
    for args in [&AXIOMS[..], &GRIPPER[..]] {
        let (code, out, err) = bench(args, None);
        assert_eq!(code, 0, "{args:?}: {out}\n{err}");
        assert_eq!(err, "", "{args:?}: no progress on a piped standard error");
        let json: Vec<&str> = args.iter().copied().chain(["--json"]).collect();
        let (code, _, err) = bench(&json, Some("always"));
        assert_eq!(code, 0, "{json:?}: {err}");
        assert_eq!(err, "", "{json:?}: no progress with --json");
    }
}

#[test]
fn forced_bars_of_axioms_and_gripper_have_rate_and_estimate() {
    let (code, out, err) = bench(&AXIOMS, Some("always"));
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("both methods accepted"), "{out}");
    assert!(
        !out.contains('\r') && !out.contains('\x1b'),
        "stdout is clean: {out:?}"
    );
    assert!(
        err.contains("catcheck-bench axioms: Z4 x Z3, 12 arrows ["),
        "{err:?}"
    );
    assert!(err.contains("/4 categories ("), "{err:?}");
    assert!(err.contains("/s, ETA "), "{err:?}");
    let (code, _, err) = bench(&GRIPPER, Some("always"));
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("catcheck-bench gripper: catcheck, 1 thread ["),
        "{err:?}"
    );
    assert!(err.contains("/6 runs ("), "{err:?}");
    assert!(err.contains("/s, ETA "), "{err:?}");
    assert!(err.contains("NumPy reference, 1 runs"), "{err:?}");
}
