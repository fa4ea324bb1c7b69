//! Budgets: sizes are estimated before enumerating, `--timeout` is kept
//! to within the bound GUIDE.md documents, and every search command has a documented default budget.
//! Inputs are generated here. The one timing bound is the documented "stops within 10% or 0.2 s
//! of the limit", measured on the wall clock with a generous slack for a loaded 2-core machine
//! (startup and reading the input included).

use catcheck_gen::files::{discrete_theory, fresh_dir};

use std::time::Duration;

fn run(args: &[&str]) -> (i32, String, String, Duration) {
    catcheck_gen::cli::run_timed(env!("CARGO_BIN_EXE_catcheck"), args)
}

const Z3: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/theories/group_z3.json");

/// The documented bound with slack ([`catcheck_gen::cli::timeout_bound`]).
fn bound(limit: f64) -> Duration {
    catcheck_gen::cli::timeout_bound(limit)
}

#[test]
fn funcat_refuses_at_once_with_the_exact_size() {
    // 40 objects into Z3: 3^40 natural transformations. The old code enumerated the 3^40
    // (undecided at the time limit); the estimate is a product over components.
    let d = fresh_dir("bud-funcat");
    let p = discrete_theory(&d, 40);
    let (code, out, err, _) = run(&["funcat", p.to_str().unwrap(), Z3, "--timeout", "20"]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(
        err.contains("would have 12157665459056928801 arrows"),
        "{err}"
    );
    // Within the limits it is built as before (3 objects: 27 transformations).
    let p = discrete_theory(&d, 3);
    let (code, out, err, _) = run(&["funcat", p.to_str().unwrap(), Z3]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("1 objects (functors), 27 arrows"), "{out}");
}

#[test]
fn iso_of_4000_objects_keeps_a_one_second_timeout() {
    // The old code took 9-10 s with --timeout 1 (the candidate lists were rebuilt, O(n²) each,
    // between two clock reads).
    let d = fresh_dir("bud-iso");
    let p = discrete_theory(&d, 4000);
    let p = p.to_str().unwrap();
    let (code, out, err, t) = run(&["iso", p, p, "--timeout", "1"]);
    assert!(code == 0 || code == 3, "{out}{err}");
    assert!(t < bound(1.0), "{t:?}");
}

#[test]
fn a_long_count_stops_at_its_timeout_with_how_far_it_got() {
    // 20^20 functors between discrete categories of 20 objects.
    let d = fresh_dir("bud-count");
    let p = discrete_theory(&d, 20);
    let p = p.to_str().unwrap();
    let (code, out, err, t) = run(&["functors", p, p, "--count", "--timeout", "1"]);
    assert_eq!(code, 3, "{out}{err}");
    assert!(out.contains("undecided: at least"), "{out}");
    assert!(out.contains("nodes"), "{out}");
    assert!(t < bound(1.0), "{t:?}");
}

#[test]
fn the_search_commands_have_a_documented_default_time_budget() {
    for cmd in ["functors", "iso", "equivalence", "funcat", "robot"] {
        let (code, out, err, _) = run(&[cmd, "--help"]);
        assert_eq!(code, 0, "{cmd}: {err}");
        let flat = out.split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(flat.contains("--timeout"), "{cmd}: {out}");
        assert!(flat.contains("[default: 600]"), "{cmd}: {out}");
    }
}
