//! Budgets of the other commands: `enumerate`, `mob` and `gripper mob` take `--timeout`, and the
//! phases that did not read the clock (the thin closure and isomorphism, funcat's natural
//! transformations and its table, the Mob of a block model, the gripper's exploration) stop
//! within the documented bound: "within 10% or 0.2 s of the limit", measured on the wall clock with
//! the slack of tests/it/budgets.rs (startup and reading the input included). Inputs are generated
//! here.

use catcheck_gen::cli::timeout_bound;
use catcheck_gen::files::{chain_theory, discrete_theory, fresh_dir};

use std::time::Duration;

fn run(args: &[&str]) -> (i32, String, String, Duration) {
    catcheck_gen::cli::run_timed(env!("CARGO_BIN_EXE_catcheck"), args)
}

const Z3: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/theories/group_z3.json");

#[test]
fn enumerate_stops_at_its_timeout_with_how_far_it_got() {
    // The monoids of order 10: hours of search (and 9! - 1 layout permutations to build).
    // With --timeout 0.1 the deadline falls in the building of the layout group, which reads
    // the clock; with --timeout 1 it fell after it, in a stretch of the planning that reads it
    // seldom (0.3 to 0.5 s late here at load 5; 1.95 s late, over the bound, with a third of a
    // core: `taskset -c 0` beside two busy loops).
    let (code, out, err, t) = run(&[
        "enumerate",
        "--arrows",
        "10",
        "--objects",
        "1",
        "--threads",
        "2",
        "--timeout",
        "0.1",
    ]);
    assert_eq!(code, 3, "{out}{err}");
    assert!(
        out.contains("undecided: the time limit (--timeout 0.1 s)"),
        "{out}"
    );
    assert!(out.contains("so far:") || out.contains("planning"), "{out}");
    assert!(t < timeout_bound(0.1), "{t:?}");
    // The same facts in JSON.
    let (code, out, err, t) = run(&[
        "enumerate",
        "--arrows",
        "10",
        "--objects",
        "1",
        "--timeout",
        "0.1",
        "--json",
    ]);
    assert_eq!(code, 3, "{out}{err}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["undecided"], true, "{out}");
    assert!(
        v["reason"].as_str().unwrap().contains("time limit"),
        "{out}"
    );
    assert!(t < timeout_bound(0.1), "{t:?}");
}

#[test]
fn enumerate_keeps_a_node_limit() {
    let (code, out, err, _) = run(&[
        "enumerate",
        "--arrows",
        "7",
        "--objects",
        "1",
        "--max-nodes",
        "1000",
    ]);
    assert_eq!(code, 3, "{out}{err}");
    assert!(
        out.contains("undecided: the node limit (--max-nodes 1000)"),
        "{out}"
    );
    // Within the limit the counts are as before: 4 arrows, 55 categories up to isomorphism
    // (OEIS A125696).
    let (code, out, err, _) = run(&["enumerate", "--arrows", "4", "--max-nodes", "1000000"]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("total") && out.contains(" 55 "), "{out}");
}

#[test]
fn enumerate_refuses_group_tables_beyond_the_limit_before_building_them() {
    // The monoids of order 11: a layout group of 10! - 1 permutations over 100 cells, about
    // 1 GB of tables; refused from the shapes alone.
    let (code, out, err, t) = run(&["enumerate", "--arrows", "11", "--objects", "1"]);
    assert_eq!(code, 3, "{out}{err}");
    assert!(
        out.contains("undecided: the filler's group tables would take"),
        "{out}"
    );
    assert!(t < Duration::from_secs(5), "{t:?}");
}

#[test]
fn mob_of_a_block_model_stops_at_its_timeout() {
    // 3,268,760 arrangements of 10 blocks over 16 areas: 3.5 s of CPU to build here. (9 blocks,
    // 1,307,504 arrangements, took about 12 s on the old code with no clock read, but 1.1 s
    // now: a machine a little faster than this one built it within --timeout 1.) With 0.1 s
    // the margin is 35 here, 10 on a machine 3 times faster.
    let args = [
        "mob",
        "--block",
        "16,0,10",
        "--max-states",
        "5000000",
        "--timeout",
        "0.1",
    ];
    let (code, out, err, t) = run(&args);
    assert_eq!(code, 3, "{out}{err}");
    assert!(
        out.contains("undecided: the time limit (--timeout 0.1 s) ran out building the Mob"),
        "{out}"
    );
    // How far, in whichever step of the building: the moves listed, the arrangements visited
    // or named ("X of 3268760"), or the closure rows of the preorder of "the 3268760".
    assert!(
        out.contains(" of 3268760") || out.contains("the 3268760 arrangements ("),
        "how far: {out}"
    );
    assert!(t < timeout_bound(0.1), "{t:?}");
    let (code, out, err, _) = run(&[&args[..], &["--json"]].concat());
    assert_eq!(code, 3, "{out}{err}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["undecided"], true, "{out}");
}

#[test]
fn gripper_mob_stops_at_its_timeout() {
    let (code, out, err, t) = run(&[
        "gripper",
        "mob",
        "--n",
        "32",
        "--unit",
        "0.05",
        "--max-states",
        "100000000",
        "--horizon",
        "100000",
        "--timeout",
        "1",
    ]);
    assert_eq!(code, 3, "{out}{err}");
    assert!(
        err.contains("undecided: the time limit (--timeout) ran out"),
        "{err}"
    );
    assert!(err.contains("states found"), "{err}");
    assert!(t < timeout_bound(1.0), "{t:?}");
}

#[test]
fn iso_of_two_thin_chains_keeps_a_one_second_timeout() {
    // The closure of a 20,000-chain (50 MB of bits) took seconds per file on the old code
    // (bit by bit), and no phase of the thin isomorphism read the clock.
    let d = fresh_dir("bud-thin-iso");
    let p = chain_theory(&d, 20_000);
    let p = p.to_str().unwrap();
    let (code, out, err, t) = run(&["iso", p, p, "--timeout", "1"]);
    assert!(code == 0 || code == 3, "{out}{err}");
    if code == 3 {
        assert!(out.contains("undecided"), "{out}");
    }
    assert!(t < timeout_bound(1.0), "{t:?}");
}

#[test]
fn funcat_with_a_big_list_of_transformations_stops_at_its_timeout() {
    // 8 objects into Z3: 6,561 natural transformations and 43,046,721 composable pairs, within
    // the limits; the old code composed them all (about a minute) with no clock read.
    let d = fresh_dir("bud-funcat-list");
    let p = discrete_theory(&d, 8);
    let (code, out, err, t) = run(&["funcat", p.to_str().unwrap(), Z3, "--timeout", "1"]);
    assert_eq!(code, 3, "{out}{err}");
    assert!(
        out.contains("undecided: the search budget ran out while"),
        "{out}"
    );
    assert!(out.contains("so far"), "{out}");
    assert!(t < timeout_bound(1.0), "{t:?}");
}

#[test]
fn enumerate_mob_and_gripper_mob_have_a_documented_default_time_budget() {
    for cmd in [&["enumerate"][..], &["mob"], &["gripper", "mob"]] {
        let mut args = cmd.to_vec();
        args.push("--help");
        let (code, out, err, _) = run(&args);
        assert_eq!(code, 0, "{cmd:?}: {err}");
        let flat = out.split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(flat.contains("--timeout"), "{cmd:?}: {out}");
        assert!(flat.contains("[default: 600]"), "{cmd:?}: {out}");
    }
}
