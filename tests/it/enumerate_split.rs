//! Tests of `catcheck enumerate --threads` and `--part RES/MOD`, of `catcheck enumerate merge`
//! (the merged parts equal the whole run; every refusal, exit status 2 with the file and the
//! part named), and of scripts/census_parallel.sh (GNU parallel; skipped with a printed reason
//! where `parallel` is not on PATH).

use catcheck::enumerate::split::{census_split, Part};
use catcheck::enumerate::{Census, Options};
use std::path::{Path, PathBuf};
use std::process::Command;

fn run(args: &[&str]) -> (i32, String, String) {
    catcheck_gen::cli::run(env!("CARGO_BIN_EXE_catcheck"), args)
}

use catcheck_gen::cli::last_json;

fn dir(name: &str) -> PathBuf {
    catcheck_gen::files::fresh_dir(&format!("split-{name}"))
}

/// The keys that must agree between a whole run and its merged parts.
const SAME: [&str; 9] = [
    "arrows",
    "objects",
    "count",
    "by_objects",
    "skeletal_count",
    "skeletal_by_objects",
    "shapes",
    "nodes",
    "digest",
];

/// Writes the `--json` outputs of parts `0..m` of `cell` into `d`.
fn parts(d: &Path, cell: &[&str], m: u64) -> Vec<String> {
    std::fs::create_dir_all(d).unwrap();
    (0..m)
        .map(|r| {
            let part = format!("{r}/{m}");
            let mut args = vec!["enumerate"];
            args.extend_from_slice(cell);
            args.extend_from_slice(&["--part", &part, "--threads", "1", "--json"]);
            let (code, out, err) = run(&args);
            assert_eq!(code, 0, "{err}");
            let j = last_json(&out);
            assert_eq!(j["part"]["res"], r);
            assert_eq!(j["part"]["mod"], m);
            let f = d.join(format!("part-{r}.json"));
            std::fs::write(&f, out).unwrap();
            f.display().to_string()
        })
        .collect()
}

#[test]
fn merged_parts_equal_the_whole_run() {
    let d = dir("merge");
    for (cell, m) in [
        (&["--arrows", "6"][..], 5),
        (&["--arrows", "7", "--objects", "2"][..], 7),
        (&["--arrows", "5", "--skeletal"][..], 3),
        (&["--arrows", "4", "--objects", "1"][..], 64),
    ] {
        let mut args = vec!["enumerate"];
        args.extend_from_slice(cell);
        args.push("--json");
        let (code, out, err) = run(&args);
        assert_eq!(code, 0, "{err}");
        let whole = last_json(&out);
        let files = parts(&d, cell, m);
        let mut margs = vec!["enumerate", "merge", "--json"];
        margs.extend(files.iter().map(String::as_str));
        let (code, out, err) = run(&margs);
        assert_eq!(code, 0, "{err}");
        let merged = last_json(&out);
        for k in SAME {
            assert_eq!(merged[k], whole[k], "{cell:?} MOD {m}: key {k}");
        }
        assert_eq!(merged["part"]["mod"], 1);
        // --json prints the one JSON document alone; the human form names the parts merged
        assert!(
            serde_json::from_str::<serde_json::Value>(&out).is_ok(),
            "{out}"
        );
        let mut hargs = vec!["enumerate", "merge"];
        hargs.extend(files.iter().map(String::as_str));
        let (code, human, err) = run(&hargs);
        assert_eq!(code, 0, "{err}");
        assert!(human.contains(&format!("merged {m} parts")), "{human}");
    }
}

#[test]
fn merge_refuses_missing_duplicated_and_mismatched_parts() {
    let d = dir("refuse");
    let six = parts(&d.join("six"), &["--arrows", "6"], 4);
    let five = parts(&d.join("five"), &["--arrows", "5"], 4);
    let six3 = parts(&d.join("six3"), &["--arrows", "6"], 3);
    let refuse = |files: &[&str], needles: &[&str]| {
        let mut args = vec!["enumerate", "merge"];
        args.extend_from_slice(files);
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{files:?}: {out}{err}");
        for n in needles {
            assert!(err.contains(n), "{files:?}: {n:?} not in {err}");
        }
    };
    // Missing part 2/4.
    refuse(&[&six[0], &six[1], &six[3]], &["part 2/4 is missing"]);
    // Part 1/4 twice.
    refuse(
        &[&six[0], &six[1], &six[1], &six[2], &six[3]],
        &[&six[1], "part 1/4 is duplicated"],
    );
    // A part of another cell.
    refuse(
        &[&six[0], &five[1], &six[2], &six[3]],
        &[&five[1], "part 1/4", "different cell"],
    );
    // Another MOD.
    refuse(
        &[&six[0], &six3[1], &six[2], &six[3]],
        &[&six3[1], "part 1/3", "different MOD"],
    );
    // Another shape list (a digest edited, as a part of another version would have).
    let text = std::fs::read_to_string(&six[2]).unwrap();
    let digest = last_json(&text)["digest"].as_str().unwrap().to_string();
    let forged = d.join("forged.json");
    std::fs::write(&forged, text.replace(&digest, "0123456789abcdef")).unwrap();
    let forged = forged.display().to_string();
    refuse(
        &[&six[0], &six[1], &forged, &six[3]],
        &[&forged, "part 2/4", "different digest"],
    );
    // A key given twice (the first `count` would have been overridden by the last).
    let twice = d.join("twice.json");
    std::fs::write(&twice, text.replacen('{', "{\"count\": \"1\", ", 1)).unwrap();
    let twice = twice.display().to_string();
    refuse(
        &[&six[0], &six[1], &twice, &six[3]],
        &[&twice, "duplicate key \"count\""],
    );
    // Not a part at all.
    let junk = d.join("junk.json");
    std::fs::write(&junk, "{\"count\": 3}\n").unwrap();
    refuse(
        &[&junk.display().to_string()],
        &["junk.json", "not the JSON"],
    );
}

#[test]
fn threads_give_the_same_output() {
    let d = dir("threads");
    for cell in [
        &["--arrows", "6"][..],
        &["--arrows", "7", "--objects", "3"][..],
    ] {
        let mut outs = Vec::new();
        for t in ["1", "2", "3"] {
            let emit = d.join(format!("t{t}.txt"));
            let emit_s = emit.display().to_string();
            let mut args = vec!["enumerate"];
            args.extend_from_slice(cell);
            args.extend_from_slice(&["--threads", t, "--json", "--emit", &emit_s]);
            let (code, out, err) = run(&args);
            assert_eq!(code, 0, "{err}");
            let j = last_json(&out);
            let keys: Vec<_> = SAME.iter().map(|k| j[*k].clone()).collect();
            outs.push((keys, std::fs::read(&emit).unwrap()));
        }
        assert!(!outs[0].1.is_empty());
        assert_eq!(outs[0], outs[1], "{cell:?}: 1 vs 2 threads");
        assert_eq!(outs[0], outs[2], "{cell:?}: 1 vs 3 threads");
    }
}

#[test]
fn parts_and_threads_in_the_library() {
    // The categories of the parts, in part order, are the categories of the whole run; on
    // any number of threads each part hands them out in the same order.
    let census = Census {
        options: Options {
            arrows: 5,
            objects: None,
            skeletal: false,
        },
        verify: false,
    };
    let lines = |part: Part, threads: usize| {
        let mut v = Vec::new();
        let r = census_split(
            &census,
            part,
            threads,
            Some(&mut |c: &catcheck::core::Category| {
                v.push(catcheck::theory::table::to_line(c));
                Ok(())
            }),
            &mut |_| {},
        )
        .unwrap();
        (v, r)
    };
    let (whole, wr) = lines(Part::WHOLE, 1);
    assert_eq!(whole.len(), 329);
    let m = 6;
    let mut union = Vec::new();
    let mut nodes = 0;
    for r in 0..m {
        let (a, ra) = lines(Part::new(r, m).unwrap(), 1);
        let (b, _) = lines(Part::new(r, m).unwrap(), 2);
        assert_eq!(a, b, "part {r}/{m}");
        nodes += ra.report.stats.nodes;
        union.extend(a);
    }
    assert_eq!(nodes, wr.report.stats.nodes);
    let mut sorted = whole.clone();
    sorted.sort();
    union.sort();
    assert_eq!(union, sorted, "the parts are disjoint and cover the cell");
}

#[test]
fn part_and_thread_usage_errors() {
    for bad in ["4/4", "1", "a/3", "1/0", "-1/3"] {
        let (code, _, err) = run(&["enumerate", "--arrows", "3", "--part", bad]);
        assert_eq!(code, 2, "--part {bad}: {err}");
    }
    let (code, _, err) = run(&["enumerate", "--arrows", "3", "--threads", "0"]);
    assert_eq!(code, 2, "{err}");
    let (code, _, err) = run(&["enumerate", "--arrows", "3", "--part", "0/2", "--verify"]);
    assert_eq!(code, 2);
    assert!(err.contains("--verify"), "{err}");
    let (code, _, _) = run(&["enumerate", "merge"]);
    assert_eq!(code, 2);
}

#[test]
fn census_parallel_script_merges_to_the_whole_run() {
    let has_parallel = Command::new("parallel")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !has_parallel {
        eprintln!(
            "skipped: GNU parallel is not on PATH (Debian package `parallel`; .ci/run installs it)"
        );
        return;
    }
    let d = dir("parallel");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/census_parallel.sh");
    let out = Command::new("bash")
        .arg(&script)
        .args(["6", "all", "8"])
        .arg(&d)
        .args(["-j", "2"])
        .env("CATCHECK", env!("CARGO_BIN_EXE_catcheck"))
        .output()
        .expect("runs bash");
    assert!(
        out.status.success(),
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let merged: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("merged.json")).unwrap()).unwrap();
    let (code, whole, err) = run(&["enumerate", "--arrows", "6", "--json"]);
    assert_eq!(code, 0, "{err}");
    let whole = last_json(&whole);
    for k in SAME {
        assert_eq!(merged[k], whole[k], "key {k}");
    }
    assert_eq!(merged["count"], "2858");
}

#[test]
fn progress_moves_inside_one_shape() {
    // The monoids of order 6 are one shape: progress comes after every work unit, not only at
    // the end of the shape, with the units done increasing to the units of the run.
    let census = Census {
        options: Options {
            arrows: 6,
            objects: Some(1),
            skeletal: false,
        },
        verify: false,
    };
    let mut seen = Vec::new();
    let r = census_split(&census, Part::WHOLE, 2, None, &mut |p| seen.push(*p)).unwrap();
    assert_eq!(r.report.stats.total(), 2237);
    let units = r.units_in_part;
    assert!(units > 100, "{units} units");
    // One call per unit; the last one also ends the shape.
    assert_eq!(seen.len() as u64, units);
    for (i, p) in seen.iter().enumerate() {
        assert_eq!(p.units_done, i as u64 + 1);
        assert_eq!(p.units, units);
        let shapes_done = usize::from(i as u64 + 1 == units);
        assert_eq!((p.objects, p.shapes_done, p.shapes), (1, shapes_done, 1));
    }
    assert_eq!(seen.last().unwrap().found, 2237);
    assert!(seen.windows(2).all(|w| w[0].found <= w[1].found));
}

#[test]
fn parts_balance_in_search_nodes_where_one_prefix_used_to_dominate() {
    // The monoids of order 7: a uniform cut left one prefix (every composite the same arrow)
    // with a quarter of the search, so 8 parts ranged from 48,447 to 156,915 nodes. With the
    // heavy prefixes cut deeper, the largest part has at most twice the nodes of the smallest,
    // and the parts still add up to the whole run.
    let census = Census {
        options: Options {
            arrows: 7,
            objects: Some(1),
            skeletal: false,
        },
        verify: false,
    };
    let run = |part| census_split(&census, part, 1, None, &mut |_| {}).unwrap();
    let whole = run(Part::WHOLE);
    let nodes: Vec<u64> = (0..8)
        .map(|r| run(Part::new(r, 8).unwrap()).report.stats.nodes)
        .collect();
    assert_eq!(nodes.iter().sum::<u64>(), whole.report.stats.nodes);
    let (min, max) = (nodes.iter().min().unwrap(), nodes.iter().max().unwrap());
    assert!(*max <= 2 * *min, "part nodes {nodes:?}");
}
