//! Issue 13, "Budgets everywhere", for loading: every command that reads a theory or table
//! file starts its clock before reading it, and the reader, the thin category's closure and the
//! kernel's check of the input look at it. With `--timeout 1` and an input whose loading alone
//! takes several seconds, each stops within the bound (10% or 0.2 s, with the slack of
//! tests/budgets.rs for start-up and a loaded machine), exit status 3, saying "undecided" and
//! where: `reading FILE: ...` (`phase` `reading` with `--json`). Inputs are generated here: an
//! explicit discrete category of 1,500,000 objects (17 MB; `check` of it took 2.47 s, 7.05 s
//! before the names were kept compactly, at load 3) and thin chains (`catcheck_gen::files`).

use catcheck_gen::cli::last_json;
use catcheck_gen::files::{chain_theory, discrete_theory, fresh_dir};
use std::path::PathBuf;
use std::time::Duration;

fn run(args: &[&str]) -> (i32, String, String, Duration) {
    catcheck_gen::cli::run_timed(env!("CARGO_BIN_EXE_catcheck"), args)
}

/// The bound with slack ([`catcheck_gen::cli::timeout_bound`]).
fn bound(limit: f64) -> Duration {
    catcheck_gen::cli::timeout_bound(limit)
}

/// Objects of the discrete input: loading it takes well past `--timeout 1` on any machine.
const DISCRETE: usize = 1_500_000;

fn discrete(tag: &str) -> (PathBuf, String) {
    let d = fresh_dir(tag);
    let p = discrete_theory(&d, DISCRETE);
    let s = p.to_string_lossy().into_owned();
    (p, s)
}

/// Runs `args` (with `--timeout 1` among them) and checks the bound, the exit status 3 and the
/// words "undecided" and "reading" or "kernel's check of the input" (the clock stopped the loading,
/// not a later phase).
fn stops_while_loading(args: &[&str]) -> String {
    let (code, out, err, took) = run(args);
    assert!(
        took <= bound(1.0),
        "{args:?}: took {took:?} with --timeout 1 (bound {:?}); {out} {err}",
        bound(1.0)
    );
    assert_eq!(code, 3, "{args:?}: {out} {err}");
    assert!(out.contains("undecided"), "{args:?}: {out} {err}");
    // Loading is reading the file and then the kernel's check of what was read: the clock
    // may run out in either, depending on the machine's speed.
    assert!(
        out.contains("reading") || out.contains("kernel's check of the input"),
        "{args:?}: {out} {err}"
    );
    assert!(out.contains("--timeout 1 s"), "{args:?}: {out}");
    out
}

#[test]
fn functors_stops_while_loading() {
    let (p, s) = discrete("load-functors");
    stops_while_loading(&["functors", &s, &s, "--count", "--timeout", "1"]);
    let _ = std::fs::remove_file(p);
}

#[test]
fn iso_stops_while_loading_and_says_so_in_json() {
    let (p, s) = discrete("load-iso");
    let out = stops_while_loading(&["iso", &s, &s, "--timeout", "1", "--json"]);
    let j = last_json(&out);
    assert_eq!(j["undecided"], true, "{out}");
    assert!(
        j["phase"] == "reading" || j["phase"] == "kernel check",
        "{out}"
    );
    assert_eq!(j["command"], "iso", "{out}");
    let _ = std::fs::remove_file(p);
}

#[test]
fn equivalence_stops_while_loading() {
    let (p, s) = discrete("load-equivalence");
    stops_while_loading(&["equivalence", &s, &s, "--timeout", "1"]);
    let _ = std::fs::remove_file(p);
}

#[test]
fn funcat_stops_while_loading() {
    let (p, s) = discrete("load-funcat");
    stops_while_loading(&["funcat", &s, &s, "--timeout", "1"]);
    let _ = std::fs::remove_file(p);
}

#[test]
fn robot_stops_while_loading() {
    let (p, s) = discrete("load-robot");
    stops_while_loading(&["robot", &s, "--timeout", "1"]);
    let _ = std::fs::remove_file(p);
}

#[test]
fn mob_stops_while_loading() {
    let (p, s) = discrete("load-mob");
    stops_while_loading(&["mob", &s, "--timeout", "1"]);
    let _ = std::fs::remove_file(p);
}

/// A thin chain's closure is built while its file is read, and looks at the clock: with a
/// short limit `iso` of two chains stops while reading (before, the closure ran to its end
/// and the search, not the reading, said undecided).
#[test]
fn the_closure_of_a_thin_chain_is_on_the_clock() {
    let d = fresh_dir("load-chain");
    let p = chain_theory(&d, 32_000);
    let s = p.to_string_lossy().into_owned();
    let (code, out, err, took) = run(&["iso", &s, &s, "--timeout", "0.3", "--json"]);
    assert!(took <= bound(0.3), "took {took:?}; {out} {err}");
    assert_eq!(code, 3, "{out} {err}");
    let j = last_json(&out);
    assert_eq!(j["phase"], "reading", "{out}");
    assert_eq!(j["undecided"], true, "{out}");
}

/// `verify` takes `--timeout` (default 600 s) and its clock starts before the certificate is
/// read.
#[test]
fn verify_has_a_documented_default_time_budget() {
    let (code, out, err, _) = run(&["verify", "--help"]);
    assert_eq!(code, 0, "{err}");
    let f: String = out.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(f.contains("--timeout"), "{out}");
    assert!(f.contains("[default: 600]"), "{out}");
}

/// A bad input is still an error (exit 2), not "undecided", when the clock has time left.
#[test]
fn a_bad_file_is_still_an_error() {
    let d = fresh_dir("load-bad");
    let bad = d.join("bad.json");
    std::fs::write(&bad, "{\"catcheck\":1,\"entries\":[{\"kind\":\"thin\"").unwrap();
    let b = bad.to_string_lossy().into_owned();
    for cmd in ["iso", "functors", "equivalence", "funcat"] {
        let (code, out, err, _) = run(&[cmd, &b, &b, "--timeout", "60"]);
        assert_eq!(code, 2, "{cmd}: {out} {err}");
        assert!(!out.contains("undecided"), "{cmd}: {out}");
    }
    let (code, out, err, _) = run(&["verify", &b, "--timeout", "60"]);
    assert_eq!(code, 2, "verify: {out} {err}");
}
