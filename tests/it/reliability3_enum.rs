//! Reliability, round three, `catcheck enumerate` parts and merge: a huge `--part` modulus is
//! refused with its bound (it once overflowed the plan's arithmetic and panicked); `enumerate
//! merge` refuses parts whose numbers contradict themselves, the cell, the cell's shape list or
//! one another, and says what it checked instead of claiming that every category was re-checked;
//! the part reader looks at the clock while it reads (a part of hundreds of megabytes once ran
//! past the time limit); `--emit` names its file when it cannot write.

use catcheck::enumerate::split::{PartFileError, PartSummary, MAX_MODULUS};
use catcheck::search::Budget;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn run(args: &[&str]) -> (i32, String, String) {
    catcheck_gen::cli::run(env!("CARGO_BIN_EXE_catcheck"), args)
}

fn dir(name: &str) -> PathBuf {
    catcheck_gen::files::fresh_dir(&format!("rel3-enum-{name}"))
}

/// The `--json` documents of the parts `0/2` and `1/2` of the cell of 6 arrows.
fn two_parts() -> [Value; 2] {
    [0, 1].map(|r| {
        let part = format!("{r}/2");
        let (code, out, err) = run(&[
            "enumerate",
            "--arrows",
            "6",
            "--part",
            &part,
            "--threads",
            "1",
            "--json",
        ]);
        assert_eq!(code, 0, "{err}");
        catcheck_gen::cli::last_json(&out)
    })
}

fn write(d: &Path, name: &str, v: &Value) -> String {
    let p = d.join(name);
    std::fs::write(&p, v.to_string()).unwrap();
    p.display().to_string()
}

/// Sets `key.k` of the part to `c` (a decimal string) and adds the difference to `total`.
fn set_count(v: &mut Value, key: &str, total: &str, k: &str, c: u64) {
    let old: u64 = v[key][k].as_str().map_or(0, |s| s.parse().unwrap());
    let t: u64 = v[total].as_str().unwrap().parse().unwrap();
    v[key][k] = Value::String(c.to_string());
    v[total] = Value::String((t - old + c).to_string());
}

#[test]
fn a_modulus_beyond_the_bound_is_refused_naming_it() {
    for m in ["18446744073709551615", "9223372036854775808", "65537"] {
        let part = format!("0/{m}");
        let (code, _, err) = run(&["enumerate", "--arrows", "6", "--part", &part]);
        assert_eq!(code, 2, "--part {part}: {err}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(err.contains(&format!("at most {MAX_MODULUS}")), "{err}");
    }
    // The bound itself is a part like any other: its counts are those of its units.
    let last = format!("{}/{MAX_MODULUS}", MAX_MODULUS - 1);
    let (code, out, err) = run(&["enumerate", "--arrows", "3", "--part", &last, "--json"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        catcheck_gen::cli::last_json(&out)["part"]["mod"],
        MAX_MODULUS
    );
}

/// Each contradiction (made consistent otherwise, so that only the check named can catch it) is
/// refused with exit status 2, naming the file, never summed.
#[test]
fn a_merge_refuses_parts_that_contradict_themselves_or_the_cell() {
    let d = dir("contradict");
    let [p0, p1] = two_parts();
    let good1 = write(&d, "part-1.json", &p1);
    type Edit = fn(&mut Value);
    let cases: [(&str, Edit, &str); 10] = [
        (
            "count_not_the_sum",
            |v| v["count"] = Value::String("5".into()),
            "count: 5, but the counts of by_objects add up to",
        ),
        (
            "one_object_above_skeletal",
            |v| {
                let c: u64 = v["by_objects"]["1"].as_str().unwrap().parse().unwrap();
                set_count(v, "by_objects", "count", "1", c + 100);
            },
            "every category with one object is skeletal",
        ),
        (
            "99_objects",
            |v| {
                set_count(v, "by_objects", "count", "99", 3);
                set_count(v, "skeletal_by_objects", "skeletal_count", "99", 3);
            },
            "by_objects.99: a count for 99 objects in the cell of 6 arrows",
        ),
        (
            "two_discrete",
            |v| {
                set_count(v, "by_objects", "count", "6", 2);
                set_count(v, "skeletal_by_objects", "skeletal_count", "6", 2);
            },
            "there is one category with 6 arrows and 6 objects",
        ),
        (
            "skeletal_above_all",
            |v| {
                let c: u64 = v["by_objects"]["3"].as_str().unwrap().parse().unwrap();
                set_count(v, "skeletal_by_objects", "skeletal_count", "3", c + 1);
            },
            "the skeletal categories are among the categories",
        ),
        (
            "shapes",
            |v| v["shapes"] = 1000.into(),
            "1000 shapes, but the part owns 28 of the cell's 56",
        ),
        (
            "no_such_digest",
            |v| v["digest"] = Value::String("0123456789abcdef".into()),
            "does not match",
        ),
        (
            "monoids",
            |v| v["monoids"] = true.into(),
            "monoids: true, but objects is None",
        ),
        (
            "unknown_key",
            |v| v["pad"] = Value::Array(vec![0.into(); 1000]),
            "unknown key \"pad\"",
        ),
        (
            "negative_seconds",
            |v| v["seconds"] = (-1.0).into(),
            "seconds: -1, not a duration",
        ),
    ];
    for (name, edit, want) in cases {
        let mut v = p0.clone();
        edit(&mut v);
        let f = write(&d, &format!("{name}.json"), &v);
        for json in [false, true] {
            let mut args = vec!["enumerate", "merge", f.as_str(), good1.as_str()];
            if json {
                args.push("--json");
            }
            let (code, out, err) = run(&args);
            assert_eq!(code, 2, "{name}: {out}{err}");
            assert!(out.is_empty(), "{name}: {out}");
            assert!(err.contains(&f) && err.contains(want), "{name}: {err}");
        }
    }
}

/// The digest of both parts made up alike: they agree with each other, not with the cell's shape
/// list as this catcheck lists it.
#[test]
fn a_merge_checks_the_digest_against_the_cells_shape_list() {
    let d = dir("digest");
    let [mut p0, mut p1] = two_parts();
    p0["digest"] = Value::String("0123456789abcdef".into());
    p1["digest"] = Value::String("0123456789abcdef".into());
    let (f0, f1) = (write(&d, "p0.json", &p0), write(&d, "p1.json", &p1));
    let (code, out, err) = run(&["enumerate", "merge", &f0, &f1]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(
        err.contains("this catcheck's shape list of the cell (arrows 6, objects all, skeletal false) has digest 700409576dd31738"),
        "{err}"
    );
}

/// Two parts each within 64 bits whose sum is not: refused, not a panic.
#[test]
fn a_merge_whose_sums_overflow_is_refused() {
    let d = dir("overflow");
    let [mut p0, mut p1] = two_parts();
    let big = 1u64 << 63;
    for v in [&mut p0, &mut p1] {
        set_count(v, "by_objects", "count", "2", big);
        set_count(v, "skeletal_by_objects", "skeletal_count", "2", big);
    }
    let (f0, f1) = (write(&d, "p0.json", &p0), write(&d, "p1.json", &p1));
    let (code, out, err) = run(&["enumerate", "merge", &f0, &f1]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.contains("more than 2^64 - 1"), "{err}");
}

/// The merge does not claim to have re-checked categories: it says what it checked, in the text
/// and in `merge_checked`, and keeps every key it had.
#[test]
fn a_merge_says_what_it_checked() {
    let d = dir("says");
    let [p0, p1] = two_parts();
    let (f0, f1) = (write(&d, "p0.json", &p0), write(&d, "p1.json", &p1));
    let (code, out, err) = run(&["enumerate", "merge", &f0, &f1]);
    assert_eq!(code, 0, "{err}");
    assert!(
        !out.contains("every category re-checked by the core"),
        "{out}"
    );
    assert!(
        out.contains("each part says its categories were re-checked by the core; the merge re-checked no category"),
        "{out}"
    );
    assert!(
        out.contains("the merge checked the parts' consistency:"),
        "{out}"
    );
    for c in catcheck::enumerate::split::MERGE_CHECKS {
        assert!(out.contains(&format!("  - {c}\n")), "{c}: {out}");
    }
    let (code, out, err) = run(&["enumerate", "merge", &f0, &f1, "--json"]);
    assert_eq!(code, 0, "{err}");
    let j = catcheck_gen::cli::last_json(&out);
    let checked: Vec<&str> = j["merge_checked"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap())
        .collect();
    assert_eq!(checked, catcheck::enumerate::split::MERGE_CHECKS);
    for k in [
        "arrows",
        "objects",
        "skeletal_only",
        "monoids",
        "count",
        "by_objects",
        "skeletal_count",
        "skeletal_by_objects",
        "shapes",
        "nodes",
        "seconds",
        "part",
        "digest",
        "split",
        "verified",
        "catcheck_version",
        "command",
    ] {
        assert!(j.get(k).is_some(), "{k} missing: {j}");
    }
    assert_eq!(j["count"], "2858");
    assert_eq!(j["verified"], false);
    // A merge's own output is a part 0/1 that merges again.
    let f = write(&d, "merged.json", &j);
    let (code, out, err) = run(&["enumerate", "merge", &f, "--json"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(catcheck_gen::cli::last_json(&out)["count"], "2858");
}

/// The part reader looks at the clock while it parses: a deadline passed stops it, whatever the
/// text (a valid part, one behind white space).
#[test]
fn the_part_reader_reads_the_clock() {
    let [p0, _] = two_parts();
    let text = p0.to_string();
    let mut passed = Budget::unlimited();
    passed.deadline = Some(std::time::Instant::now());
    let padded = format!("{}{text}", " ".repeat(3 << 20));
    for t in [&text, &padded] {
        assert!(PartSummary::read(t, &Budget::unlimited().read_limits()).is_ok());
        assert_eq!(
            PartSummary::read(t, &passed.read_limits()),
            Err(PartFileError::Stopped)
        );
    }
}

/// A part of hundreds of megabytes (an array of 150 million zeros beside the keys of a part, or
/// white space) at `--timeout 1` ends well within the bound: undecided (exit 3), or refused as
/// no part (exit 2) when it was read in time. It once built the whole array as JSON values, for
/// 53 s and 5 GB. Heavy (`CATCHECK_HEAVY=1`): 300 MB each; by default 30 MB.
#[test]
fn a_huge_part_ends_at_the_time_limit() {
    let heavy = std::env::var("CATCHECK_HEAVY").is_ok_and(|v| v == "1");
    let n: usize = if heavy { 300_000_000 } else { 30_000_000 };
    let d = dir("huge");
    let [p0, p1] = two_parts();
    let f1 = write(&d, "p1.json", &p1);
    let s = p0.to_string();
    let arr = {
        let mut a = String::with_capacity(n + 16);
        a.push('[');
        while a.len() < n {
            a.push_str("0,");
        }
        a.push_str("0]");
        a
    };
    let cases = [
        ("array", format!("{},\"pad\":{arr}}}", &s[..s.len() - 1])),
        ("space", format!("{}{}}}", &s[..s.len() - 1], " ".repeat(n))),
    ];
    drop(arr);
    for (name, text) in cases {
        let f = d.join(format!("{name}.json"));
        std::fs::write(&f, text).unwrap();
        let f = f.display().to_string();
        let (code, out, err, took) = catcheck_gen::cli::run_timed(
            env!("CARGO_BIN_EXE_catcheck"),
            &["enumerate", "merge", "--timeout", "1", &f, &f1],
        );
        // White space is no contradiction: that part merges when it is read in time.
        let allowed: &[i32] = if name == "space" { &[0, 3] } else { &[2, 3] };
        assert!(allowed.contains(&code), "{name}: exit {code}: {out}{err}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(
            took < std::time::Duration::from_secs(30),
            "{name}: {took:?}"
        );
        std::fs::remove_file(&f).unwrap();
    }
}

/// `--emit` names its file and the system's error when it cannot write.
#[test]
fn emit_names_the_file_it_cannot_write() {
    if !Path::new("/dev/full").exists() {
        println!("skipped: no /dev/full on this system");
        return;
    }
    let (code, _, err) = run(&["enumerate", "--arrows", "3", "--emit", "/dev/full"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--emit /dev/full: cannot write: "), "{err}");
    assert!(err.contains("os error 28"), "{err}");
}

/// The fuzz seed of two parts (fuzz/seeds/enumerate_merge/parts_4_mod2.txt) reaches the merge:
/// both parts read, and they merge into the whole cell of 4 arrows.
#[test]
fn the_fuzz_seed_of_two_parts_merges() {
    let text = std::fs::read_to_string("fuzz/seeds/enumerate_merge/parts_4_mod2.txt").unwrap();
    let limits = Budget::unlimited().read_limits();
    let parts: Vec<(String, PartSummary)> = text
        .split('\u{1e}')
        .enumerate()
        .map(|(i, t)| (format!("part{i}"), PartSummary::read(t, &limits).unwrap()))
        .collect();
    assert_eq!(parts.len(), 2);
    let m = catcheck::enumerate::split::merge_within(&parts, &Budget::unlimited()).unwrap();
    assert_eq!(m.summary.stats.total(), 55);
}
