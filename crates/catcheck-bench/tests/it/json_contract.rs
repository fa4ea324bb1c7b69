//! The JSON contract of `catcheck-bench` (GUIDE.md, "JSON output"), as `tests/it/json_contract.rs`
//! checks it for `catcheck`: every benchmark with `--json` writes one document or JSON Lines,
//! nothing else on standard output, `command` (`"bench SUB"`) and `catcheck_version` (the
//! version of the `catcheck` package) in every record, every key of the one type of GUIDE.md's
//! table; the benchmarks run are exactly those whose help offers `--json`.

use catcheck_gen::cli::run;
use catcheck_gen::json_contract::{commands, documents, key_types, Shape};
use std::collections::BTreeSet;

const EXE: &str = env!("CARGO_BIN_EXE_catcheck-bench");

/// The version of the root package, read from its Cargo.toml (not from the code under test).
fn root_version() -> String {
    let toml = std::fs::read_to_string("../../Cargo.toml").unwrap();
    let line = toml
        .lines()
        .find(|l| l.starts_with("version = "))
        .expect("a version");
    line.trim_start_matches("version = ")
        .trim_matches('"')
        .to_string()
}

#[test]
fn every_benchmark_writes_the_documented_json() {
    let t = key_types(&std::fs::read_to_string("../../GUIDE.md").unwrap());
    let version = root_version();
    assert_eq!(version, catcheck::VERSION);
    let dreadnaut = catcheck_gen::nauty::dreadnaut_available("dreadnaut").is_ok();
    let cases: [(&str, Shape, &[&str]); 5] = [
        (
            "bench axioms",
            Shape::Lines,
            &["axioms", "--groups", "2x3", "--posets", "4", "--json"],
        ),
        (
            "bench iso",
            Shape::Lines,
            &[
                "iso",
                "--quick",
                "--pairs",
                "1",
                "--family",
                "D(n/2)",
                "--nauty-timeout",
                "5",
                "--json",
            ],
        ),
        ("bench mob", Shape::One, &["mob", "--quick", "--json"]),
        (
            "bench gripper",
            Shape::One,
            &[
                "gripper",
                "--runs",
                "2",
                "--numpy-runs",
                "2",
                "--cycles",
                "50",
                "--json",
            ],
        ),
        (
            "bench canon",
            Shape::One,
            &["canon", "--arrows", "3", "--json"],
        ),
    ];
    let mut covered = BTreeSet::new();
    for (command, shape, args) in cases {
        let (code, out, err) = run(EXE, args);
        covered.insert(command.to_string());
        if command == "bench iso" && !dreadnaut {
            // Its baseline is refused: exit 2, a message, no JSON.
            assert_eq!(code, 2, "{err}");
            assert!(out.is_empty(), "{out}");
            continue;
        }
        assert!(matches!(code, 0 | 1), "{args:?}: exit {code}: {err}");
        let docs = documents(&out, shape).unwrap_or_else(|e| panic!("{args:?}: {e}\n{err}"));
        for doc in &docs {
            let problems = t.check(doc, command, &version);
            assert!(problems.is_empty(), "{args:?}: {problems:#?}\n{doc}");
        }
    }
    let mut with_json = BTreeSet::new();
    let mut without = BTreeSet::new();
    for (path, json) in commands(EXE) {
        let name = format!("bench {}", path.join(" ")).trim_end().to_string();
        if json {
            with_json.insert(name);
        } else {
            without.insert(name);
        }
    }
    assert_eq!(
        covered, with_json,
        "benchmarks with --json against the cases here"
    );
    // `count` writes a CSV and an SVG file; the root is the list of benchmarks.
    let expected: BTreeSet<String> = ["bench", "bench count"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(without, expected);
    assert_eq!(covered.len(), 5);
}
