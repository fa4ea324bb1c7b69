//! Budgets everywhere, for loading: every command that reads a theory or table
//! file starts its clock before reading it, and the reader, the thin category's closure and the
//! kernel's check of the input look at it. With `--timeout 0.05` and an input whose loading alone
//! takes several seconds, each stops within the documented bound (10% or 0.2 s, with the slack of
//! tests/it/budgets.rs for start-up and a loaded machine), exit status 3, saying "undecided" and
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

/// The documented bound with slack ([`catcheck_gen::cli::timeout_bound`]).
fn bound(limit: f64) -> Duration {
    catcheck_gen::cli::timeout_bound(limit)
}

/// Objects of the discrete input: loading one copy takes 1.7 to 2.2 s of CPU here, well past
/// [`LIMIT`] on any machine.
const DISCRETE: usize = 1_500_000;

/// The `--timeout` of the loading tests. With 1 s a machine twice as fast as this one had
/// loaded the file before the deadline (then `robot` said exit 2, `functors` counted, `iso`
/// searched); 0.05 s leaves a margin of more than 30 here and 10 on a machine 3 times faster.
const LIMIT: &str = "0.05";

fn discrete(tag: &str) -> (PathBuf, String) {
    let d = fresh_dir(tag);
    let p = discrete_theory(&d, DISCRETE);
    let s = p.to_string_lossy().into_owned();
    (p, s)
}

/// Runs `args` (with `--timeout` [`LIMIT`] among them) and checks the bound, the exit status 3 and the
/// words "undecided" and "reading" or "kernel's check of the input" (the clock stopped the loading,
/// not a later phase).
fn stops_while_loading(args: &[&str]) -> String {
    let limit: f64 = LIMIT.parse().unwrap();
    let (code, out, err, took) = run(args);
    assert!(
        took <= bound(limit),
        "{args:?}: took {took:?} with --timeout {LIMIT} (bound {:?}); {out} {err}",
        bound(limit)
    );
    assert_eq!(code, 3, "{args:?}: {out} {err}");
    assert!(out.contains("undecided"), "{args:?}: {out} {err}");
    // Loading is reading the file and then the kernel's check of what was read: the clock
    // may run out in either, depending on the machine's speed.
    assert!(
        out.contains("reading") || out.contains("kernel's check of the input"),
        "{args:?}: {out} {err}"
    );
    assert!(
        out.contains(&format!("--timeout {LIMIT} s")),
        "{args:?}: {out}"
    );
    out
}

#[test]
fn functors_stops_while_loading() {
    let (p, s) = discrete("load-functors");
    stops_while_loading(&["functors", &s, &s, "--count", "--timeout", LIMIT]);
    let _ = std::fs::remove_file(p);
}

#[test]
fn iso_stops_while_loading_and_says_so_in_json() {
    let (p, s) = discrete("load-iso");
    let out = stops_while_loading(&["iso", &s, &s, "--timeout", LIMIT, "--json"]);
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
    stops_while_loading(&["equivalence", &s, &s, "--timeout", LIMIT]);
    let _ = std::fs::remove_file(p);
}

#[test]
fn funcat_stops_while_loading() {
    let (p, s) = discrete("load-funcat");
    stops_while_loading(&["funcat", &s, &s, "--timeout", LIMIT]);
    let _ = std::fs::remove_file(p);
}

#[test]
fn robot_stops_while_loading() {
    let (p, s) = discrete("load-robot");
    stops_while_loading(&["robot", &s, "--timeout", LIMIT]);
    let _ = std::fs::remove_file(p);
}

#[test]
fn mob_stops_while_loading() {
    let (p, s) = discrete("load-mob");
    stops_while_loading(&["mob", &s, "--timeout", LIMIT]);
    let _ = std::fs::remove_file(p);
}

/// A thin chain's closure is built while its file is read, and looks at the clock: with a
/// short limit `iso` of two chains stops while reading (before, the closure ran to its end
/// and the search, not the reading, said undecided). The limit is 0.02 s: reading the two
/// copies takes about 0.6 s of CPU here and the whole `iso` 0.9 s, so with the 0.3 s of before
/// a machine 3 times faster was past the reading, or done. Where in the reading the clock stops
/// depends on the machine; that the closure itself stops, at a known place, is checked on the
/// kernel's construction with a counting stop predicate.
#[test]
fn the_closure_of_a_thin_chain_is_on_the_clock() {
    let d = fresh_dir("load-chain");
    let p = chain_theory(&d, 32_000);
    let s = p.to_string_lossy().into_owned();
    let (code, out, err, took) = run(&["iso", &s, &s, "--timeout", "0.02", "--json"]);
    assert!(took <= bound(0.02), "took {took:?}; {out} {err}");
    assert_eq!(code, 3, "{out} {err}");
    let j = last_json(&out);
    assert_eq!(j["phase"], "reading", "{out}");
    assert_eq!(j["undecided"], true, "{out}");
    assert!(
        j["reason"]
            .as_str()
            .unwrap_or("")
            .starts_with(&format!("reading {s}: ")),
        "{out}"
    );
    // The kernel's closure of the same chain asks its stop predicate as it goes: stopped at
    // its last question, it has computed part of the closure and says how much.
    use catcheck::core::thin::{Preorder, ThinError};
    let n = 32_000;
    let edges: Vec<(usize, usize)> = (1..n).map(|i| (i - 1, i)).collect();
    let mut asked = 0usize;
    let full = Preorder::from_relation_with_stop(n, &edges, u128::MAX, &mut || {
        asked += 1;
        false
    });
    assert!(full.is_ok(), "{:?}", full.err());
    assert!(asked > 2, "{asked}");
    let mut left = asked;
    let cut = Preorder::from_relation_with_stop(n, &edges, u128::MAX, &mut || {
        left -= 1;
        left == 0
    });
    match cut {
        Err(e @ ThinError::Stopped { rows, components }) => {
            assert_eq!(components, n, "{e}");
            assert!(0 < rows && rows < n, "{e}");
            assert!(
                e.to_string()
                    .starts_with("stopped computing the reachability closure after "),
                "{e}"
            );
        }
        other => panic!("expected a stop in the closure: {other:?}"),
    }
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
