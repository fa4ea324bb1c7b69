//! Reliability, round three: the gripper commands. `gripper fig4` checks every parameter before
//! it creates, computes or writes anything; its files are one set, all new or all old (a run
//! that fails at one file leaves the earlier figure as it was); `gripper simulate`, `calibrate`
//! and `fig4` take `--timeout` (default 600 s) and stop a run of any size at it with exit status
//! 3, naming the limit and writing nothing; `gripper mob` reads the clock while it lists the
//! successors of one state (a state of a large model has millions).
//!
//! No timing decides a pass beyond the generous [`timeout_bound`] (the limit plus 10 % or 0.2 s
//! plus 1.5 s, on processor time); the heavy case runs with `CATCHECK_HEAVY=1`.

use catcheck_gen::cli::{last_json, run, run_timed, timeout_bound};
use catcheck_gen::files::{file_names, fresh_dir};
use std::path::Path;

const EXE: &str = env!("CARGO_BIN_EXE_catcheck");

fn heavy() -> bool {
    std::env::var_os("CATCHECK_HEAVY").is_some()
}

/// The name and bytes of every file of `d`, sorted by name.
fn contents(d: &Path) -> Vec<(String, Vec<u8>)> {
    file_names(d)
        .into_iter()
        .filter(|n| d.join(n).is_file())
        .map(|n| {
            let b = std::fs::read(d.join(&n)).unwrap();
            (n, b)
        })
        .collect()
}

/// A small complete figure in `out` (2 runs of 50 cycles): its 16 files.
fn small_figure(out: &Path) -> Vec<(String, Vec<u8>)> {
    let o = out.to_str().unwrap();
    let (code, _, err) = run(
        EXE,
        &[
            "gripper",
            "fig4",
            "--out",
            o,
            "--runs",
            "2",
            "--cycles",
            "50",
            "--threads",
            "1",
        ],
    );
    assert_eq!(code, 0, "{err}");
    let files = contents(out);
    assert_eq!(files.len(), 16, "{:?}", file_names(out));
    files
}

#[test]
fn fig4_checks_every_parameter_before_it_writes_anything() {
    let d = fresh_dir("r3g-params");
    for (flag, value, says) in [
        ("--cycles", "0", "--cycles: between 1 and"),
        (
            "--unit",
            "0",
            "--unit: the height unit must be a positive finite number",
        ),
        (
            "--unit",
            "nan",
            "--unit: the height unit must be a positive finite number",
        ),
        ("--unit", "1e300", "--unit"),
    ] {
        let out = d.join(format!("new{flag}{value}"));
        let o = out.to_str().unwrap();
        let (code, _, err) = run(
            EXE,
            &["gripper", "fig4", "--out", o, "--runs", "2", flag, value],
        );
        assert_eq!(code, 2, "{flag} {value}: {err}");
        assert!(err.contains(says), "{flag} {value}: {err}");
        assert!(!out.exists(), "{flag} {value}: {:?}", file_names(&out));
        // Into an existing folder: nothing is added to it.
        let kept = d.join("existing");
        std::fs::create_dir_all(&kept).unwrap();
        std::fs::write(kept.join("mine.txt"), "mine").unwrap();
        let k = kept.to_str().unwrap();
        let (code, _, err) = run(
            EXE,
            &["gripper", "fig4", "--out", k, "--runs", "2", flag, value],
        );
        assert_eq!(code, 2, "{flag} {value}: {err}");
        assert_eq!(file_names(&kept), ["mine.txt"], "{flag} {value}");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn fig4_failing_at_one_file_leaves_the_earlier_figure_as_it_was() {
    let d = fresh_dir("r3g-set");
    let out = d.join("fig");
    let before = small_figure(&out);
    // fig4c.csv becomes a folder: the new figure cannot be written whole.
    std::fs::remove_file(out.join("fig4c.csv")).unwrap();
    std::fs::create_dir(out.join("fig4c.csv")).unwrap();
    let o = out.to_str().unwrap();
    let (code, _, err) = run(
        EXE,
        &[
            "gripper",
            "fig4",
            "--out",
            o,
            "--runs",
            "2",
            "--cycles",
            "60",
            "--threads",
            "1",
        ],
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("fig4c.csv"), "{err}");
    let after = contents(&out);
    let expected: Vec<_> = before
        .into_iter()
        .filter(|(n, _)| n != "fig4c.csv")
        .collect();
    assert_eq!(after.len(), 15, "{:?}", file_names(&out));
    assert!(after == expected, "an earlier file changed or went");
    assert!(out.join("fig4c.csv").is_dir());
    assert_eq!(file_names(&out).len(), 16, "{:?}", file_names(&out));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn fig4_out_of_time_leaves_the_earlier_figure_as_it_was() {
    use catcheck::budget::Budget;
    use catcheck::gripper::fig4::{write_fig4_within, Fig4Config};
    use catcheck::gripper::GripperError;
    let d = fresh_dir("r3g-budget-lib");
    let out = d.join("fig");
    let before = small_figure(&out);
    let cfg = Fig4Config {
        unit: catcheck::gripper::DEFAULT_UNIT,
        cycles: 60,
        runs: 2,
        seed: 1,
        threads: 1,
    };
    let spent = Budget::unlimited().with_timeout(Some(std::time::Duration::ZERO));
    let e = write_fig4_within(&out, &cfg, None, &spent).unwrap_err();
    assert!(matches!(e, GripperError::Undecided { .. }), "{e}");
    assert!(e.to_string().contains("the time limit"), "{e}");
    assert!(contents(&out) == before, "{:?}", file_names(&out));
    // Within no limit the same call replaces the whole figure.
    let s = write_fig4_within(&out, &cfg, None, &Budget::unlimited()).unwrap();
    assert_eq!(s.files.len(), 16);
    let now = contents(&out);
    assert_eq!(now.len(), 16);
    assert!(now != before);
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn simulate_calibrate_and_fig4_stop_at_their_timeout_and_write_nothing() {
    let d = fresh_dir("r3g-timeout");
    let out = d.join("fig");
    let csv = d.join("sim.csv");
    let huge = ["--runs", "1048576", "--cycles", "1000000", "--timeout", "1"];
    let cases: Vec<Vec<&str>> = vec![
        vec!["gripper", "simulate", "--out", csv.to_str().unwrap()],
        vec!["gripper", "calibrate"],
        vec!["gripper", "fig4", "--out", out.to_str().unwrap()],
    ];
    for case in cases {
        let args: Vec<&str> = case.iter().chain(huge.iter()).copied().collect();
        let (code, stdout, err, t) = run_timed(EXE, &args);
        assert_eq!(code, 3, "{case:?}: {stdout}{err}");
        assert!(stdout.contains("undecided: "), "{case:?}: {stdout}");
        assert!(
            stdout.contains("stopped by the time limit (--timeout 1 s)"),
            "{case:?}: {stdout}"
        );
        assert!(t < timeout_bound(1.0), "{case:?}: {t:?}");
    }
    assert!(!out.exists());
    assert!(!csv.exists());
    assert!(file_names(&d).is_empty(), "{:?}", file_names(&d));
    // With --json: one document.
    let (code, stdout, err) = run(
        EXE,
        &[
            "gripper",
            "simulate",
            "--runs",
            "1048576",
            "--cycles",
            "1000000",
            "--timeout",
            "0.5",
            "--json",
        ],
    );
    assert_eq!(code, 3, "{err}");
    let v = last_json(&stdout);
    assert_eq!(v["undecided"], true, "{v}");
    assert_eq!(v["phase"], "simulation", "{v}");
    assert!(
        v["reason"].as_str().unwrap().contains("--timeout 0.5 s"),
        "{v}"
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn the_simulating_gripper_commands_have_the_default_time_budget() {
    for cmd in ["simulate", "calibrate", "fig4"] {
        let (code, out, err) = run(EXE, &["gripper", cmd, "--help"]);
        assert_eq!(code, 0, "{cmd}: {err}");
        let flat = out.split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(flat.contains("--timeout"), "{cmd}: {out}");
        assert!(flat.contains("[default: 600]"), "{cmd}: {out}");
    }
    // A small run is as before: it finishes, exit 0.
    let (code, out, err) = run(
        EXE,
        &[
            "gripper",
            "simulate",
            "--n",
            "64",
            "--smax",
            "5",
            "--runs",
            "2",
            "--cycles",
            "20",
            "--timeout",
            "30",
        ],
    );
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().count(), 22, "{out}");
}

#[test]
fn gripper_mob_reads_the_clock_while_it_lists_successors() {
    // One state of N = 64 has millions of successors when --max-states allows them; the old
    // exploration listed them all before it looked at the clock (15 s and more, 1.6 GB).
    let states = if heavy() { "1000000000" } else { "100000000" };
    let limit = if heavy() { 3.0 } else { 1.0 };
    let (code, out, err, t) = run_timed(
        EXE,
        &[
            "gripper",
            "mob",
            "--n",
            "64",
            "--max-states",
            states,
            "--timeout",
            &limit.to_string(),
        ],
    );
    assert_eq!(code, 3, "{out}{err}");
    assert!(err.contains("the time limit (--timeout) ran out"), "{err}");
    assert!(t < timeout_bound(limit), "{t:?}");
}
