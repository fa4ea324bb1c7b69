//! The progress bar of the long commands (`catcheck::progress`): nothing on standard error when
//! it is not a terminal (the test harness pipes it) or with `--json`; with
//! `CATCHECK_PROGRESS=always` the bar is drawn to the pipe, with a count, a rate and a time
//! estimate, and standard output is the same as without it.

use catcheck_gen::files::{cyclic_line, z2k_line};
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

/// `args` run three times: without `CATCHECK_PROGRESS` (standard error is a pipe: nothing
/// drawn), with `always` (the bar `catcheck CMD: ` drawn, cleared at the end, standard output
/// the same byte for byte), and with `always` and `--json` (nothing on standard error). With
/// `never` too when `never` is set. The stage texts drawn are returned.
fn drawn_once(args: &[&str], never: bool) -> Vec<String> {
    let who = format!("catcheck {}: ", args[0]);
    // Nothing drawn: no bar text, no carriage return (canon's human output has a line of its
    // own on standard error).
    let quiet = |err: &str| !err.contains(&who) && !err.contains('\r');
    let (code, plain, err) = catcheck(args, None);
    assert!(quiet(&err), "{args:?}: nothing drawn on a pipe: {err:?}");
    let (code2, out, err) = catcheck(args, Some("always"));
    assert_eq!(code2, code, "{args:?}: {err:?}");
    assert_eq!(out, plain, "{args:?}: standard output unchanged by the bar");
    let lines = drawn(&err);
    assert!(
        lines.iter().any(|l| l.starts_with(&who)),
        "{args:?}: a bar {who:?}: {lines:?}"
    );
    assert!(
        err.ends_with("\r\x1b[K"),
        "{args:?}: cleared at the end: {err:?}"
    );
    let mut json = args.to_vec();
    json.push("--json");
    let (_, out, err) = catcheck(&json, Some("always"));
    assert!(quiet(&err), "{args:?} --json: nothing drawn: {err:?}");
    assert!(!out.is_empty(), "{args:?} --json");
    if never {
        let (_, out, err) = catcheck(args, Some("never"));
        assert!(quiet(&err), "{args:?}: CATCHECK_PROGRESS=never: {err:?}");
        assert_eq!(out, plain, "{args:?}");
    }
    lines
}

/// Whether a drawn line of `lines` starts with `prefix` and contains every one of `parts`.
fn has(lines: &[String], prefix: &str, parts: &[&str]) -> bool {
    lines
        .iter()
        .any(|l| l.starts_with(prefix) && parts.iter().all(|p| l.contains(p)))
}

#[test]
fn check_shows_reading_the_kernel_steps_and_a_bar_over_a_table_files_lines() {
    let d = catcheck_gen::files::fresh_dir("progress-check");
    // Z_300 by every triple (27,000,000 of them): about a second.
    let table = d.join("z300.txt");
    std::fs::write(&table, cyclic_line(300)).unwrap();
    let table = table.to_str().unwrap();
    let lines = drawn_once(
        &["check", "--format", "table", "--assoc", "reference", table],
        true,
    );
    assert!(
        has(
            &lines,
            "catcheck check: kernel check of line 1",
            &[" steps [", " bytes ("]
        ),
        "a bar over the file's bytes, the kernel's steps of the line: {lines:?}"
    );
    // A theory file of 1,000,000 objects: reading (a bar over bytes), parsing, building.
    let theory = catcheck_gen::files::discrete_theory(&d, 1_000_000);
    let theory = theory.to_str().unwrap();
    let lines = drawn_once(&["check", theory], false);
    let file = "reading discrete_1000000.json [";
    assert!(
        has(&lines, "catcheck check: ", &[file, " bytes (", "/s, ETA "]),
        "{lines:?}"
    );
    assert!(
        has(
            &lines,
            "catcheck check: ",
            &["parsing discrete_1000000.json ["]
        ),
        "{lines:?}"
    );
    assert!(
        has(&lines, "catcheck check: ", &["kernel check of 1 entry"]),
        "{lines:?}"
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn canon_shows_the_phases_and_the_search_nodes() {
    let d = catcheck_gen::files::fresh_dir("progress-canon");
    // Z2^8: 256 arrows, a canonical search of 128 nodes, about 2 s.
    let p = d.join("z2_8.txt");
    std::fs::write(&p, z2k_line(8)).unwrap();
    let line = format!("{}:1", p.display());
    let lines = drawn_once(&["canon", "--format", "table", &line], false);
    for phase in [
        "kernel check",
        "colour refinement",
        "canonical search",
        "re-check",
    ] {
        assert!(
            has(&lines, "catcheck canon: ", &[phase]),
            "{phase}: {lines:?}"
        );
    }
    assert!(
        has(
            &lines,
            "catcheck canon: ",
            &["canonical search: ", " nodes, "]
        ),
        "a counter of the nodes: {lines:?}"
    );
    // The whole file: a bar over its lines.
    let lines = drawn_once(&["canon", "--format", "table", p.to_str().unwrap()], false);
    assert!(
        has(&lines, "catcheck canon: line 1: ", &[" bytes ("]),
        "{lines:?}"
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn iso_skeleton_equivalence_and_verify_show_their_phases() {
    let d = catcheck_gen::files::fresh_dir("progress-search");
    // The discrete category of 40,000 objects: each command takes a second or more.
    let p = catcheck_gen::files::discrete_theory(&d, 40_000);
    let p = p.to_str().unwrap();
    let spec = format!("{p}#D");
    let lines = drawn_once(&["iso", &spec, &spec], false);
    for phase in [
        "reading ",
        "kernel check of ",
        "invariants",
        "colour refinement",
        "search",
    ] {
        assert!(
            has(&lines, "catcheck iso: ", &[phase]),
            "{phase}: {lines:?}"
        );
    }
    let lines = drawn_once(&["skeleton", p], false);
    for phase in ["invertible arrows", "kernel check of the equivalence"] {
        assert!(
            has(&lines, "catcheck skeleton: ", &[phase]),
            "{phase}: {lines:?}"
        );
    }
    let lines = drawn_once(&["equivalence", &spec, &spec], false);
    assert!(
        has(&lines, "catcheck equivalence: ", &["search"]),
        "{lines:?}"
    );
    let cert = d.join("cert.json");
    let cert = cert.to_str().unwrap();
    let (code, _, err) = catcheck(&["iso", &spec, &spec, "--certificate", cert], None);
    assert_eq!(code, 0, "{err}");
    let lines = drawn_once(&["verify", cert], false);
    assert!(
        has(&lines, "catcheck verify: ", &["checking the certificate"]),
        "{lines:?}"
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn the_universal_commands_show_reading_and_their_construction() {
    let d = catcheck_gen::files::fresh_dir("progress-universal");
    // Reading 500,000 objects takes about a second.
    let p = catcheck_gen::files::discrete_theory(&d, 500_000);
    let spec = format!("{}#D", p.display());
    for args in [
        vec!["terminal", spec.as_str()],
        vec!["product", spec.as_str(), "o5", "o7"],
    ] {
        let who = format!("catcheck {}: ", args[0]);
        let lines = drawn_once(&args, false);
        assert!(has(&lines, &who, &["reading "]), "{lines:?}");
        assert!(has(&lines, &who, &["computing the "]), "{lines:?}");
    }
    let _ = std::fs::remove_dir_all(&d);
}
