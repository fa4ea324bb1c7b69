//! The JSON contract of `catcheck` (GUIDE.md, "JSON output"): every command
//! with `--json` writes one document, or JSON Lines where documented, and nothing else on
//! standard output; every document and record has `command` and `catcheck_version`; every key
//! has the one type of GUIDE.md's table. The commands run are exactly those whose help page
//! offers `--json`, so a new command without a case here fails.
//! `crates/catcheck-bench/tests/it/json_contract.rs` does the same for `catcheck-bench`.

use catcheck_gen::cli::run;
use catcheck_gen::json_contract::{commands, documents, key_types, KeyTypes, Shape};
use std::collections::BTreeSet;

const EXE: &str = env!("CARGO_BIN_EXE_catcheck");
const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The commands without `--json` (a script, a man page, and the command groups), as GUIDE.md
/// says; the hidden `bench` (the message that the benchmarks moved) is not on the help pages.
const NO_JSON: &[&str] = &["", "completions", "gripper", "man"];

fn table() -> KeyTypes {
    key_types(&std::fs::read_to_string("GUIDE.md").unwrap())
}

/// One run: the command's name, how it writes, and its arguments (`{d}` is the scratch
/// directory).
struct Case {
    command: &'static str,
    shape: Shape,
    args: &'static [&'static str],
}

const fn case(command: &'static str, shape: Shape, args: &'static [&'static str]) -> Case {
    Case {
        command,
        shape,
        args,
    }
}

/// Small, cheap runs of every command with `--json`, in an order where the later ones read
/// what the earlier ones wrote (certificates, parts). Several per command where the document
/// differs (JSON Lines variants, refusals, undecided, failing checks).
const CASES: &[Case] = &[
    case(
        "limit",
        Shape::One,
        &["limit", "--json", "theories/universal.json#product_AB"],
    ),
    case(
        "limit",
        Shape::One,
        &["limit", "--json", "theories/universal.json#meet_ab_bad"],
    ),
    case(
        "colimit",
        Shape::One,
        &["colimit", "--json", "theories/universal.json#join_ab"],
    ),
    case(
        "colimit",
        Shape::One,
        &["colimit", "--json", "theories/universal.json#pair_AB"],
    ),
    case(
        "product",
        Shape::One,
        &[
            "product",
            "--json",
            "theories/universal.json#TwoCones",
            "A",
            "B",
        ],
    ),
    case(
        "product",
        Shape::One,
        &[
            "product",
            "--json",
            "--max-nodes",
            "1",
            "theories/universal.json#Span",
            "A",
            "B",
        ],
    ),
    case(
        "coproduct",
        Shape::One,
        &[
            "coproduct",
            "--json",
            "theories/universal.json#Diamond",
            "a",
            "b",
        ],
    ),
    case(
        "equalizer",
        Shape::One,
        &[
            "equalizer",
            "--json",
            "theories/universal.json#Fork",
            "f",
            "g",
        ],
    ),
    case(
        "coequalizer",
        Shape::One,
        &[
            "coequalizer",
            "--json",
            "theories/universal.json#Fork",
            "f",
            "g",
        ],
    ),
    case(
        "pullback",
        Shape::One,
        &[
            "pullback",
            "--json",
            "theories/universal.json#Square",
            "f",
            "g",
        ],
    ),
    case(
        "pushout",
        Shape::One,
        &[
            "pushout",
            "--json",
            "theories/universal.json#Square",
            "h",
            "k",
        ],
    ),
    case(
        "terminal",
        Shape::One,
        &["terminal", "--json", "theories/universal.json#Span"],
    ),
    case(
        "initial",
        Shape::One,
        &["initial", "--json", "theories/universal.json#TwoBottoms"],
    ),
    case(
        "adjoint",
        Shape::One,
        &[
            "adjoint",
            "--json",
            "--right",
            "theories/universal.json#collapse",
        ],
    ),
    case(
        "adjoint",
        Shape::One,
        &[
            "adjoint",
            "--json",
            "--left",
            "theories/universal.json#collapse",
        ],
    ),
    case(
        "adjoint",
        Shape::One,
        &[
            "adjoint",
            "--json",
            "--right",
            "theories/adjoints.json#diagonal",
        ],
    ),
    case(
        "adjoint",
        Shape::One,
        &[
            "adjoint",
            "--json",
            "--left",
            "theories/adjoints.json#twocones_to_point",
        ],
    ),
    case(
        "adjoint",
        Shape::One,
        &[
            "adjoint",
            "--json",
            "--right",
            "--max-nodes",
            "1",
            "theories/adjoints.json#diagonal",
        ],
    ),
    case(
        "kan",
        Shape::One,
        &[
            "kan",
            "--json",
            "--left",
            "theories/kan.json#K",
            "theories/kan.json#F",
        ],
    ),
    case(
        "kan",
        Shape::One,
        &[
            "kan",
            "--json",
            "--right",
            "theories/kan.json#K",
            "theories/kan.json#F_bad",
        ],
    ),
    case(
        "kan",
        Shape::One,
        &[
            "kan",
            "--json",
            "--left",
            "theories/kan.json#incl",
            "theories/kan.json#pick",
        ],
    ),
    case(
        "kan",
        Shape::One,
        &[
            "kan",
            "--json",
            "--left",
            "--max-nodes",
            "2",
            "theories/kan.json#K",
            "theories/kan.json#F",
        ],
    ),
    case(
        "check",
        Shape::Lines,
        &["check", "--json", "theories/search.json"],
    ),
    case(
        "check",
        Shape::Lines,
        &["check", "--json", "theories/gripper_s7.json"],
    ),
    case(
        "check",
        Shape::Lines,
        &["check", "--json", "theories/rigid_gripper.json"],
    ),
    case(
        "check",
        Shape::Lines,
        &["check", "--json", "theories/invalid/not_associative.json"],
    ),
    case(
        "check",
        Shape::Lines,
        &["check", "--json", "--format", "table", "{d}/tables.txt"],
    ),
    case(
        "count",
        Shape::One,
        &["count", "--n", "64", "--scale", "2", "--json"],
    ),
    case(
        "count",
        Shape::Lines,
        &["count", "--n", "64", "--all-scales", "--json"],
    ),
    case(
        "count",
        Shape::Lines,
        &[
            "count",
            "--n",
            "1099511627776",
            "--all-scales",
            "--method",
            "f64",
            "--json",
        ],
    ),
    case(
        "count",
        Shape::One,
        &[
            "count", "--n", "1024", "--scale", "7", "--method", "lgamma", "--json",
        ],
    ),
    case(
        "functors",
        Shape::One,
        &[
            "functors",
            "--count",
            "--json",
            "theories/search.json#Z4",
            "theories/search.json#Z6",
        ],
    ),
    case(
        "functors",
        Shape::Lines,
        &[
            "functors",
            "--all",
            "--json",
            "theories/search.json#Chain2",
            "theories/search.json#Chain3",
        ],
    ),
    case(
        "functors",
        Shape::One,
        &[
            "functors",
            "--json",
            "theories/search.json#Chain2",
            "theories/search.json#Chain3",
            "--certificate",
            "{d}/fun.json",
        ],
    ),
    case(
        "functors",
        Shape::One,
        &[
            "functors",
            "--count",
            "--limit",
            "2",
            "--json",
            "theories/search.json#Chain2",
            "theories/search.json#Chain3",
        ],
    ),
    case(
        "iso",
        Shape::One,
        &[
            "iso",
            "--json",
            "theories/search.json#Z6",
            "theories/search.json#Z2xZ3",
            "--certificate",
            "{d}/iso.json",
        ],
    ),
    case(
        "iso",
        Shape::One,
        &[
            "iso",
            "--json",
            "theories/search.json#Z4",
            "theories/search.json#V4",
        ],
    ),
    case(
        "skeleton",
        Shape::One,
        &[
            "skeleton",
            "--json",
            "theories/iso_objects.json#twins",
            "--certificate",
            "{d}/sk.json",
        ],
    ),
    case(
        "skeleton",
        Shape::One,
        &["skeleton", "--json", "theories/poset_divisors12.json"],
    ),
    case(
        "equivalence",
        Shape::One,
        &[
            "equivalence",
            "--json",
            "theories/iso_objects.json",
            "--left",
            "twins",
            "--right",
            "arrow",
        ],
    ),
    case(
        "equivalence",
        Shape::One,
        &[
            "equivalence",
            "--json",
            "theories/search.json#Z6",
            "theories/search.json#Z2xZ3",
        ],
    ),
    case(
        "equivalence",
        Shape::One,
        &["equivalence", "--json", "theories/gripper_s7.json"],
    ),
    case(
        "funcat",
        Shape::One,
        &[
            "funcat",
            "--json",
            "theories/search.json#Chain2",
            "theories/search.json#Chain3",
        ],
    ),
    case("verify", Shape::One, &["verify", "--json", "{d}/iso.json"]),
    case("verify", Shape::One, &["verify", "--json", "{d}/sk.json"]),
    case("verify", Shape::One, &["verify", "--json", "{d}/fun.json"]),
    case(
        "gripper simulate",
        Shape::One,
        &[
            "gripper",
            "simulate",
            "--n",
            "64",
            "--smax",
            "5",
            "--runs",
            "4",
            "--cycles",
            "50",
            "--json",
            "--out",
            "{d}/sim.csv",
        ],
    ),
    case(
        "gripper simulate",
        Shape::One,
        &[
            "gripper", "simulate", "--n", "64", "--smax", "5", "--runs", "2", "--cycles", "20",
            "--json",
        ],
    ),
    case(
        "gripper fig4",
        Shape::One,
        &[
            "gripper", "fig4", "--out", "{d}/fig4", "--runs", "2", "--cycles", "100", "--json",
        ],
    ),
    case(
        "gripper calibrate",
        Shape::One,
        &[
            "gripper",
            "calibrate",
            "--units",
            "0.015625",
            "--runs",
            "2",
            "--cycles",
            "100",
            "--json",
        ],
    ),
    case(
        "gripper accuracy",
        Shape::One,
        &[
            "gripper",
            "accuracy",
            "--out",
            "{d}/acc",
            "--runs-list",
            "10,20",
            "--resamples",
            "5",
            "--cycles",
            "100",
            "--tracker-n",
            "32",
            "--tracker-runs",
            "2",
            "--json",
        ],
    ),
    case(
        "gripper mob",
        Shape::One,
        &[
            "gripper",
            "mob",
            "--n",
            "8",
            "--out",
            "{d}/g8.json",
            "--json",
        ],
    ),
    case(
        "mob",
        Shape::One,
        &["mob", "--json", "theories/poset_divisors12.json"],
    ),
    case(
        "mob",
        Shape::One,
        &["mob", "--json", "theories/gripper_s7_composite.json"],
    ),
    case(
        "mob",
        Shape::One,
        &["mob", "--json", "--block", "16,2", "--dot", "{d}/b.dot"],
    ),
    case(
        "mob",
        Shape::One,
        &[
            "mob",
            "--json",
            "theories/group_z3.json",
            "--dot",
            "{d}/z3.dot",
        ],
    ),
    case(
        "robot",
        Shape::One,
        &["robot", "--json", "theories/jamming_gripper.json"],
    ),
    case(
        "robot",
        Shape::One,
        &["robot", "--json", "theories/too_soft_gripper.json"],
    ),
    case(
        "robot",
        Shape::One,
        &["robot", "--json", "theories/rigid_gripper.json"],
    ),
    case(
        "robot",
        Shape::One,
        &["robot", "--json", "theories/clumsy_gripper.json"],
    ),
    case(
        "canon",
        Shape::One,
        &["canon", "--json", "theories/search.json#Z6"],
    ),
    case(
        "canon",
        Shape::One,
        &["canon", "--json", "--lexmin", "theories/search.json#Z6"],
    ),
    case(
        "canon",
        Shape::Lines,
        &["canon", "--json", "--format", "table", "{d}/tables.txt"],
    ),
    case(
        "enumerate",
        Shape::One,
        &["enumerate", "--arrows", "4", "--json"],
    ),
    case(
        "enumerate",
        Shape::One,
        &[
            "enumerate",
            "--arrows",
            "4",
            "--objects",
            "2",
            "--skeletal",
            "--verify",
            "--json",
        ],
    ),
    case(
        "enumerate",
        Shape::One,
        &["enumerate", "--arrows", "4", "--labelled-check", "--json"],
    ),
    case(
        "enumerate",
        Shape::One,
        &[
            "enumerate",
            "--arrows",
            "4",
            "--part",
            "0/2",
            "--json",
            "--threads",
            "1",
        ],
    ),
    case(
        "enumerate merge",
        Shape::One,
        &["enumerate", "merge", "--json", "{d}/p0.json", "{d}/p1.json"],
    ),
];

/// Runs `args` (with `{d}` replaced): status and standard output, checked against the case.
fn run_case(c: &Case, d: &str, t: &KeyTypes) -> (i32, String) {
    let args: Vec<String> = c.args.iter().map(|a| a.replace("{d}", d)).collect();
    let argv: Vec<&str> = args.iter().map(String::as_str).collect();
    let (code, out, err) = run(EXE, &argv);
    assert!(matches!(code, 0..=3), "{argv:?}: exit {code}: {err}");
    let docs = documents(&out, c.shape).unwrap_or_else(|e| panic!("{argv:?}: {e}\n{err}"));
    for doc in &docs {
        let problems = t.check(doc, c.command, VERSION);
        assert!(problems.is_empty(), "{argv:?}: {problems:#?}\n{doc}");
    }
    (code, out)
}

#[test]
fn every_command_writes_the_documented_json() {
    let t = table();
    let dir = catcheck_gen::files::fresh_dir("json-contract");
    let d = dir.display().to_string();
    std::fs::write(
        dir.join("tables.txt"),
        "[[0]]\n[[0,1],[1,0]]\n[[0,0],[0,0]]\n",
    )
    .unwrap();
    let mut covered = BTreeSet::new();
    for c in CASES {
        let (code, out) = run_case(c, &d, &t);
        // The second part of the enumeration, for `merge`.
        if c.args.contains(&"0/2") {
            std::fs::write(dir.join("p0.json"), &out).unwrap();
            let p1 = Case {
                command: "enumerate",
                shape: Shape::One,
                args: &[
                    "enumerate",
                    "--arrows",
                    "4",
                    "--part",
                    "1/2",
                    "--json",
                    "--threads",
                    "1",
                ],
            };
            let (_, out1) = run_case(&p1, &d, &t);
            std::fs::write(dir.join("p1.json"), out1).unwrap();
        }
        // No case here is an error: an error prints no document (its message is on standard
        // error only, `verify` of a malformed certificate included).
        assert!(code != 2, "{:?}", c.args);
        covered.insert(c.command.to_string());
    }
    // The commands run are exactly the commands whose help offers --json.
    let mut with_json = BTreeSet::new();
    let mut without = BTreeSet::new();
    for (path, json) in commands(EXE) {
        let name = path.join(" ");
        if json {
            with_json.insert(name);
        } else {
            without.insert(name);
        }
    }
    assert_eq!(
        covered, with_json,
        "commands with --json against the cases here"
    );
    let expected: BTreeSet<String> = NO_JSON.iter().map(|s| s.to_string()).collect();
    assert_eq!(without, expected, "commands without --json");
    assert_eq!(covered.len(), 30, "{covered:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The documents of two commands, read by name and type.
#[test]
fn arrows_is_a_decimal_string_in_every_command() {
    let (_, out, _) = run(EXE, &["canon", "--json", "theories/search.json#Z6"]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["arrows"], "6");
    let (_, out, _) = run(EXE, &["check", "--json", "theories/group_z3.json"]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["arrows"], "3");
    assert_eq!(v["command"], "check");
    let (_, out, _) = run(EXE, &["enumerate", "--arrows", "3", "--json"]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["arrows"], "3");
    assert!(v["nodes"].is_u64(), "{v}");
    assert_eq!(v["catcheck_version"], VERSION);
}

/// An error writes its message on standard error and nothing on standard output.
#[test]
fn errors_write_no_json() {
    for args in [
        &[
            "funcat",
            "--json",
            "--max-objects",
            "1",
            "theories/search.json#Chain2",
            "theories/search.json#Chain3",
        ][..],
        &["check", "--json", "theories/no_such_file.json"],
        &["gripper", "mob", "--n", "8", "--json"],
        &["count", "--n", "3", "--scale", "1", "--json"],
    ] {
        let (code, out, err) = run(EXE, args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}: {out}");
        assert!(err.starts_with("catcheck: "), "{args:?}: {err}");
    }
}

/// The check itself fails on an outlier: a key of another type, a key not in the table, a
/// missing common key.
#[test]
fn the_table_rejects_outliers() {
    let t = table();
    let ok = serde_json::json!({"command": "canon", "catcheck_version": VERSION, "arrows": "3"});
    assert!(t.check(&ok, "canon", VERSION).is_empty());
    let int = serde_json::json!({"command": "canon", "catcheck_version": VERSION, "arrows": 3});
    assert_eq!(t.check(&int, "canon", VERSION).len(), 1);
    let nested = serde_json::json!({"command": "mob", "catcheck_version": VERSION,
        "entries": [{"arrows": 3}]});
    assert_eq!(t.check(&nested, "mob", VERSION).len(), 1);
    let unknown =
        serde_json::json!({"command": "canon", "catcheck_version": VERSION, "arrow_count": 3});
    assert_eq!(t.check(&unknown, "canon", VERSION).len(), 1);
    let bare = serde_json::json!({"arrows": "3"});
    assert_eq!(t.check(&bare, "canon", VERSION).len(), 2);
    // Inside a witness the keys are the input's names: not checked.
    let w = serde_json::json!({"command": "iso", "catcheck_version": VERSION,
        "witness": {"forward": {"objects": {"a": "b"}, "arrows": {"f": "g"}}}});
    assert!(t.check(&w, "iso", VERSION).is_empty());
    assert!(documents("{}\n{}\n", Shape::One).is_err());
    assert!(documents("{}\n{}\n", Shape::Lines).is_ok());
    assert!(documents("table\n{}\n", Shape::Lines).is_err());
}
