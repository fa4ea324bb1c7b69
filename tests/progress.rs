//! The progress bar of the long commands (`catcheck::progress`): nothing on standard error when
//! it is not a terminal (the test harness pipes it) or with `--json`; with
//! `CATCHECK_PROGRESS=always` the bar is drawn to the pipe, with a count, a rate and a time
//! estimate, and standard output is the same as without it.

use std::process::Command;

/// Runs `catcheck` with `args`, and with `CATCHECK_PROGRESS` set to `progress` (or removed):
/// exit status, standard output, standard error.
fn catcheck(args: &[&str], progress: Option<&str>) -> (i32, String, String) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_catcheck"));
    cmd.args(args);
    match progress {
        Some(v) => cmd.env("CATCHECK_PROGRESS", v),
        None => cmd.env_remove("CATCHECK_PROGRESS"),
    };
    let out = cmd.output().expect("catcheck runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn accuracy_args(dir: &std::path::Path) -> Vec<String> {
    [
        "gripper",
        "accuracy",
        "--runs-list",
        "4,8",
        "--resamples",
        "3",
        "--cycles",
        "200",
        "--tracker-n",
        "64",
        "--tracker-runs",
        "2",
        "--out",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain([dir.display().to_string()])
    .collect()
}

fn temp_dir(name: &str) -> std::path::PathBuf {
    std::env::temp_dir().join(format!("catcheck-progress-{name}-{}", std::process::id()))
}

/// The drawn lines: the text between the control sequences.
fn drawn(err: &str) -> Vec<String> {
    err.split(['\r', '\n'])
        .map(|l| l.replace("\x1b[K", "").replace("\x1b[2K", ""))
        .map(|l| l.split("\x1b[").last().map(str::to_string).unwrap_or(l))
        .filter(|l| !l.trim().is_empty())
        .collect()
}

#[test]
fn piped_or_json_long_commands_print_nothing_on_stderr() {
    let dir = temp_dir("quiet");
    let args = accuracy_args(&dir);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let (code, out, err) = catcheck(&args, None);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("runs"), "{out}");
    assert_eq!(err, "", "no progress on a piped standard error");
    // --json wins even over CATCHECK_PROGRESS=always.
    let mut json = args.clone();
    json.push("--json");
    let (code, out, err) = catcheck(&json, Some("always"));
    assert_eq!(code, 0, "{err}");
    assert_eq!(err, "", "no progress with --json");
    serde_json::from_str::<serde_json::Value>(out.trim()).expect("one JSON document");
    let sim = [
        "gripper", "simulate", "--runs", "20", "--cycles", "100", "--json",
    ];
    let (code, _, err) = catcheck(&sim, Some("always"));
    assert_eq!(code, 0, "{err}");
    assert_eq!(err, "");
    let (code, _, err) = catcheck(&["enumerate", "--arrows", "5"], Some("never"));
    assert_eq!(code, 0, "{err}");
    assert_eq!(err, "", "CATCHECK_PROGRESS=never");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn forced_bar_has_count_rate_and_estimate_and_leaves_stdout_alone() {
    let sim = ["gripper", "simulate", "--runs", "40", "--cycles", "300"];
    let (code, plain, err) = catcheck(&sim, None);
    assert_eq!(code, 0, "{err}");
    assert_eq!(err, "");
    let (code, out, err) = catcheck(&sim, Some("always"));
    assert_eq!(code, 0, "{err}");
    assert_eq!(out, plain, "the bar never goes to standard output");
    let lines = drawn(&err);
    let line = lines
        .iter()
        .find(|l| l.starts_with("catcheck gripper simulate: simulating ["))
        .unwrap_or_else(|| panic!("a bar: {err:?}"));
    assert!(line.contains("/40 runs ("), "{line}");
    assert!(line.contains("%), "), "{line}");
    assert!(line.contains("/s, ETA "), "a rate and an estimate: {line}");
    assert!(
        err.ends_with("\r\x1b[K"),
        "the bar is cleared at the end: {err:?}"
    );
}

#[test]
fn accuracy_gives_the_tracker_timings_their_own_stage() {
    let dir = temp_dir("stages");
    let args = accuracy_args(&dir);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let (code, _, err) = catcheck(&args, Some("always"));
    assert_eq!(code, 0, "{err}");
    let lines = drawn(&err);
    assert!(
        lines
            .iter()
            .any(|l| l.contains("catcheck gripper accuracy: 1/2 runs against error [")),
        "{lines:?}"
    );
    // 3 timings x 2 trackers x 1 pixel count x 2 runs.
    assert!(
        lines.iter().any(|l| l
            .contains("catcheck gripper accuracy: 2/2 incremental against full, 1 thread [")
            && l.contains("/12 runs")),
        "{lines:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
