//! Budgets everywhere, for `check`, `canon`, `skeleton` and reading: each takes
//! `--timeout` with the documented default of 600 s, and with `--timeout 1` (0.1 where the
//! clock must fall in the reading) stops within the documented bound (10% or 0.2 s, with the slack of tests/it/budgets.rs for startup and a loaded
//! machine), exit status 3, saying "undecided" and how far it got. The clock starts before the
//! input is read, and the readers look at it. Inputs are generated here.

use catcheck::core::axioms::{check_category, check_category_until, AssocMethod, Phase};
use catcheck_gen::families::abelian_group;
use catcheck_gen::files::{cyclic_line, discrete_theory, fresh_dir, z2k_line};

use std::cell::Cell;
use std::path::{Path, PathBuf};
use std::time::Duration;

fn run(args: &[&str]) -> (i32, String, String, Duration) {
    catcheck_gen::cli::run_timed(env!("CARGO_BIN_EXE_catcheck"), args)
}

/// The documented bound with slack ([`catcheck_gen::cli::timeout_bound`]).
fn bound(limit: f64) -> Duration {
    catcheck_gen::cli::timeout_bound(limit)
}

/// A theory file with the group `Z_n` as an explicit category given by its composition table.
fn cyclic_theory(d: &Path, n: usize) -> PathBuf {
    let arrows: Vec<String> = (0..n).map(|i| format!("[\"a{i}\",\"*\",\"*\"]")).collect();
    let rows: Vec<String> = (0..n)
        .map(|i| {
            let r: Vec<String> = (0..n).map(|j| format!("\"a{}\"", (i + j) % n)).collect();
            format!("[{}]", r.join(","))
        })
        .collect();
    let text = format!(
        r#"{{"catcheck":1,"entries":[{{"kind":"category","name":"Z","objects":["*"],"arrows":[{}],"identities":{{"*":"a0"}},"composition_table":[{}]}}]}}"#,
        arrows.join(","),
        rows.join(",")
    );
    let p = d.join(format!("z{n}.json"));
    std::fs::write(&p, text).unwrap();
    p
}

/// The one-line form of a help page.
fn flat(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[test]
fn check_canon_and_skeleton_have_a_documented_default_time_budget() {
    for cmd in ["check", "canon", "skeleton"] {
        let (code, out, err, _) = run(&[cmd, "--help"]);
        assert_eq!(code, 0, "{cmd}: {err}");
        let f = flat(&out);
        assert!(f.contains("--timeout"), "{cmd}: {out}");
        assert!(f.contains("[default: 600]"), "{cmd}: {out}");
    }
    for cmd in ["check", "skeleton"] {
        let (_, out, _, _) = run(&[cmd, "--help"]);
        assert!(flat(&out).contains("--max-steps"), "{cmd}: {out}");
    }
    let (_, out, _, _) = run(&["canon", "--help"]);
    assert!(flat(&out).contains("--max-nodes"), "{out}");
}

/// The phases of `check --assoc reference` of `Z_1000` (JSON name, words of the message, total
/// with its unit), in order; the table line is read before them.
const TABLE_PHASES: [(&str, &str, &str); 3] = [
    (
        "typing",
        "the composition table",
        "1,000,000 composable pairs",
    ),
    ("units", "the unit laws", "1,000 arrows"),
    ("associativity", "associativity", "1,000,000,000 triples"),
];

#[test]
fn check_of_a_big_table_with_the_reference_loop_stops_at_its_timeout() {
    // Z_1000 by every triple: 10^9 triples (about 20 s or more); reading it takes well under 1 s.
    let d = fresh_dir("budc-table");
    let p = d.join("z1000.txt");
    std::fs::write(&p, cyclic_line(1000)).unwrap();
    let p = p.to_str().unwrap();
    let args = ["check", "--format", "table", "--assoc", "reference", p];
    let (code, out, err, t) = run(&[&args[..], &["--timeout", "1"]].concat());
    assert_eq!(code, 3, "{out}{err}");
    assert!(out.contains("undecided: "), "{out}");
    // A table file is read line by line: the number of lines is not known ahead.
    assert!(out.contains("(table line 1): "), "{out}");
    // How far, in the phase the clock ran out in: nearly always associativity (20 s or more of
    // it), but a slow or loaded machine may still be reading the line (0.2 s of CPU here) or in
    // the kernel's first checks (CI stopped in the composition table's 10^6 pairs).
    let reading = out.contains("(table line 1): table line 1 not started; stopped by")
        || out.contains("(table line 1): reading the table: stopped at row ");
    let checking = TABLE_PHASES.iter().any(|(_, words, total)| {
        out.contains(&format!("(table line 1): checked {words} for "))
            && out.contains(&format!(" of {total}; stopped by"))
    });
    assert!(reading || checking, "{out}");
    assert!(out.contains("--timeout 1 s"), "{out}");
    assert!(t < bound(1.0), "{t:?}");
    // The JSON Lines stream ends with the undecided record, with the same facts.
    let (code, out, err, t) = run(&[&args[..], &["--timeout", "1", "--json"]].concat());
    assert_eq!(code, 3, "{out}{err}");
    assert!(t < bound(1.0), "{t:?}");
    let last: serde_json::Value = serde_json::from_str(out.lines().last().unwrap()).unwrap();
    assert_eq!(last["undecided"], true, "{out}");
    assert_eq!(last["position"], 1, "{out}");
    assert!(
        last.get("of").is_none(),
        "a streamed table file has no count of lines: {out}"
    );
    if last["phase"] == "reading" {
        assert_eq!(last["total"], 0, "{out}");
    } else {
        let (name, _, total) = TABLE_PHASES
            .iter()
            .find(|(name, _, _)| last["phase"] == *name)
            .unwrap_or_else(|| panic!("not a phase of the check: {out}"));
        let total: u64 = total
            .split(' ')
            .next()
            .unwrap()
            .replace(',', "")
            .parse()
            .unwrap();
        assert_eq!(last["total"], total, "{name}: {out}");
        assert!(last["done"].as_u64().unwrap() < total, "{out}");
    }
    // A step budget stops it too, and says so.
    let (code, out, err, _) = run(&[&args[..], &["--max-steps", "1000000"]].concat());
    assert_eq!(code, 3, "{out}{err}");
    assert!(
        out.contains("the step budget (--max-steps 1000000)"),
        "{out}"
    );
}

#[test]
fn check_of_a_theory_entry_stops_at_its_timeout_and_names_the_entry() {
    // Z_1000 by every triple: 10^9 triples (20 s or more; Z_700's 3.4·10^8 left a fast machine
    // a margin of about 4 over the limit).
    let d = fresh_dir("budc-theory");
    let p = cyclic_theory(&d, 1000);
    let p = p.to_str().unwrap();
    let (code, out, err, t) = run(&["check", "--assoc", "reference", p, "--timeout", "1"]);
    assert_eq!(code, 3, "{out}{err}");
    assert!(out.contains("undecided: "), "{out}");
    // How far: the triples checked, or (on a slow machine) the cell of the table reached.
    assert!(
        out.contains("Z (entry 1 of 1): checked ")
            || out.contains(&format!("reading {p}: parsed about "))
            || out.contains("at entries[0].composition_table["),
        "{out}"
    );
    assert!(t < bound(1.0), "{t:?}");
    // Without a deadline in reach the same file is valid.
    let (code, out, err, _) = run(&["check", p]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(
        out.contains("Z: category, 1 object, 1000 arrows: valid"),
        "{out}"
    );
}

#[test]
fn canon_of_z2_to_the_10_stops_at_its_timeout_with_the_search_counters() {
    // Z2^10: 1,024 arrows and a huge automorphism group; its canonical form takes minutes.
    let d = fresh_dir("budc-canon");
    let p = d.join("z2_10.txt");
    std::fs::write(&p, z2k_line(10)).unwrap();
    let line = format!("{}:1", p.display());
    let (code, out, err, t) = run(&["canon", "--format", "table", &line, "--timeout", "1"]);
    assert_eq!(code, 3, "{out}{err}");
    // Wherever the clock runs out in the search (the refinement, the tree, a leaf's
    // certificate), the message carries the search's counters. Before the search the line is
    // read (4 MB) and checked by the kernel (10^6 pairs, then 10^7 triples): 0.55 s of the
    // second here at load 4, so a slow or loaded machine stops there, and says how far.
    if out.contains(&format!("undecided: reading {}: ", p.display())) {
        assert!(out.contains(" of the table"), "{out}");
    } else if out.contains("undecided: stopped in the kernel's check of the input: checked ") {
        assert!(
            out.contains(" of 1,048,576 composable pairs;")
                || out.contains(" of 1,024 arrows")
                || out.contains(" of 10,485,760 triples;"),
            "{out}"
        );
    } else {
        assert!(out.contains("undecided: stopped in the "), "{out}");
        assert!(out.contains(" tree nodes, "), "{out}");
        assert!(out.contains(" automorphisms, at depth "), "{out}");
    }
    assert!(t < bound(1.0), "{t:?}");
    // The JSON Lines stream of a whole table file: the line being done gets the undecided
    // record, with the phase and the nodes.
    let file = p.to_str().unwrap();
    let (code, out, err, t) = run(&[
        "canon",
        "--format",
        "table",
        file,
        "--timeout",
        "1",
        "--json",
    ]);
    assert_eq!(code, 3, "{out}{err}");
    assert!(t < bound(1.0), "{t:?}");
    let last: serde_json::Value = serde_json::from_str(out.lines().last().unwrap()).unwrap();
    assert_eq!(last["undecided"], true, "{out}");
    assert!(last["phase"].is_string(), "{out}");
    assert!(last["nodes"].is_u64(), "{out}");
}

#[test]
fn skeleton_and_reading_stop_at_their_timeout_with_how_many_bytes_were_read() {
    // A discrete category of 3,000,000 objects (32 MB): reading and building its names takes
    // several seconds (4.2 s of CPU for `check` here), so --timeout 0.1 falls in the reading
    // by a wide margin on a faster machine too (with --timeout 1 a machine 4 times faster
    // would have reached the kernel's check).
    let d = fresh_dir("budc-read");
    let p = discrete_theory(&d, 3_000_000);
    let p = p.to_str().unwrap();
    for cmd in ["check", "skeleton", "canon"] {
        let spec = if cmd == "canon" {
            format!("{p}#D")
        } else {
            p.to_string()
        };
        let (code, out, err, t) = run(&[cmd, &spec, "--timeout", "0.1"]);
        assert_eq!(code, 3, "{cmd}: {out}{err}");
        assert!(
            out.contains(&format!("undecided: reading {p}: ")),
            "{cmd}: {out}"
        );
        // "parsed about X of N bytes", "X of N bytes read" or the path reached.
        assert!(
            out.contains(" bytes") || out.contains("entries[0].objects["),
            "{cmd}: {out}"
        );
        assert!(t < bound(0.1), "{cmd}: {t:?}");
    }
    let (code, out, err, t) = run(&["skeleton", p, "--timeout", "0.1", "--json"]);
    assert_eq!(code, 3, "{out}{err}");
    assert!(t < bound(0.1), "{t:?}");
    let doc: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(doc["undecided"], true, "{out}");
    assert_eq!(doc["phase"], "reading", "{out}");
}

#[test]
fn the_kernels_stoppable_check_says_how_far_it_got_and_agrees_when_not_stopped() {
    let g = abelian_group(&[2, 2, 2, 2, 2, 2]);
    for m in [AssocMethod::Reference, AssocMethod::Generators] {
        let full = check_category(&g, m, 3);
        assert_eq!(check_category_until(&g, m, 3, &|| false), Ok(full));
        // Stop at the third question: associativity (64 arrows: 262,144 triples).
        let asked = Cell::new(0);
        let stop = || {
            asked.set(asked.get() + 1);
            asked.get() > 2
        };
        let s = check_category_until(&g, AssocMethod::Reference, 3, &stop).unwrap_err();
        assert!(s.done <= s.total, "{s:?}");
        assert!(s.to_string().starts_with("checked "), "{s}");
        if s.phase == Phase::Associativity {
            assert_eq!(s.total, 64 * 64 * 64);
        }
    }
}
