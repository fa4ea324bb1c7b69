//! Every benchmark of `catcheck-bench` at a small size: it runs, checks its answers (exit
//! status 0, or the documented refusal when its baseline is not installed), and reports. Timings
//! are never looked at.

fn bench(args: &[&str]) -> (i32, String, String) {
    catcheck_gen::cli::run(env!("CARGO_BIN_EXE_catcheck-bench"), args)
}

fn dreadnaut_installed() -> bool {
    catcheck_gen::nauty::dreadnaut_available("dreadnaut").is_ok()
}

#[test]
fn help_lists_every_benchmark() {
    let (code, out, _) = bench(&["--help"]);
    assert_eq!(code, 0);
    for sub in ["axioms", "count", "iso", "mob", "gripper", "canon"] {
        assert!(out.contains(sub), "{sub}: {out}");
    }
    let (code, _, err) = bench(&["nosuch"]);
    assert_eq!(code, 2, "{err}");
}

#[test]
fn cli_bench_rejects_bad_ranges() {
    let (code, _, err) = bench(&[
        "count",
        "--min-log2-n",
        "10",
        "--max-log2-n",
        "4",
        "--no-python",
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("--min-log2-n 10 is above --max-log2-n 4"),
        "{err}"
    );
    let (code, _, err) = bench(&["count", "--max-log2-n", "40"]);
    assert_eq!(code, 2);
    assert!(err.contains("--max-log2-n"), "{err}");
}

/// A short benchmark run: it writes its CSV and SVG and its checks hold (timings are not looked
/// at).
#[test]
fn cli_bench_runs_and_checks() {
    let dir = std::env::temp_dir().join(format!("catcheck-bench-count-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    let (code, out, err) = bench(&[
        "count",
        "--min-log2-n",
        "4",
        "--max-log2-n",
        "10",
        "--min-time-ms",
        "1",
        "--out",
        d,
    ]);
    assert_eq!(code, 0, "{out}\n{err}");
    assert!(out.contains("checks: all hold"), "{out}");
    let csv = std::fs::read_to_string(dir.join("bench-count.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 7 * 5, "{csv}");
    assert!(
        csv.contains(",f64,") && csv.contains("overflow-states"),
        "{csv}"
    );
    let svg = std::fs::read_to_string(dir.join("bench-count.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// Both associativity methods accept every category; each case reports the reference's time
/// and the ratio (one JSON object per case).
#[test]
fn axioms_checks_both_methods() {
    let (code, out, err) = bench(&["axioms", "--groups", "4x3,5x2", "--posets", "6", "--json"]);
    assert_eq!(code, 0, "{out}\n{err}");
    let rows: Vec<serde_json::Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).expect("a JSON line"))
        .collect();
    // two groups, and a chain and a grid for the poset size
    assert_eq!(rows.len(), 4, "{out}");
    for r in &rows {
        assert_eq!(r["accepted"], true, "{r}");
        assert!(
            r["ratio"].is_number() && r["light_seconds"].is_number(),
            "{r}"
        );
    }
    assert_eq!(rows[0]["category"], "Z4 x Z3");
    assert_eq!(rows[2]["category"], "chain 6");
    assert_eq!(rows[3]["category"], "grid 2x3");
    let (code, _, err) = bench(&["axioms", "--groups", "0x3"]);
    assert_eq!(code, 2);
    assert!(err.contains("--groups 0x3"), "{err}");
}

/// Ranking and hashing give the same moves on every model (checked inside); the JSON has one
/// row per model with the ratio.
#[test]
fn mob_checks_ranked_against_hashed() {
    let (code, out, err) = bench(&["mob", "--quick", "--json"]);
    assert_eq!(code, 0, "{out}\n{err}");
    let v: serde_json::Value = serde_json::from_str(out.lines().last().unwrap()).unwrap();
    assert_eq!(v["bench"], "mob");
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3);
    assert_eq!(rows[0]["model"], "1024,7,8");
    assert!(rows.iter().all(|r| r["ratio"].is_number()));
}

/// Every relabelled copy gets its source's canonical form (and nauty's and Traces' classes agree
/// when dreadnaut is installed; otherwise they are reported as skipped).
#[test]
fn canon_checks_classes() {
    let (code, out, err) = bench(&["canon", "--arrows", "3", "--json"]);
    assert_eq!(code, 0, "{out}\n{err}");
    let v: serde_json::Value = serde_json::from_str(out.lines().last().unwrap()).unwrap();
    assert_eq!(v["agree"], true);
    // the categories with 3 arrows, up to isomorphism, each with one relabelled copy
    // `class_count` (it was `classes`, the list of classes in `catcheck skeleton`).
    let classes = v["class_count"].as_u64().unwrap();
    assert!(classes > 0);
    assert_eq!(v["inputs"].as_u64().unwrap(), 2 * classes);
    if !dreadnaut_installed() {
        // With --json the human lines go to standard error, and the document says why.
        assert!(err.contains("nauty and Traces skipped"), "{err}");
        assert!(v["skipped"].is_string(), "{v}");
    }
    let (code, _, err) = bench(&["canon", "--arrows", "9"]);
    assert_eq!(code, 2);
    assert!(err.contains("--arrows 9"), "{err}");
}

/// One thread and all threads give identical statistics; a baseline that cannot be run is
/// reported as skipped, not as a failure.
#[test]
fn gripper_checks_threads_and_reports_a_missing_baseline() {
    let (code, out, err) = bench(&[
        "gripper",
        "--runs",
        "2",
        "--numpy-runs",
        "1",
        "--cycles",
        "20",
        "--python",
        "/nonexistent/python3",
        "--json",
    ]);
    assert_eq!(code, 0, "{out}\n{err}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert!(v["catcheck"]["cycles_per_second_1"].is_number(), "{v}");
    assert!(
        v["numpy"]["skipped"]
            .as_str()
            .unwrap()
            .contains("cannot run /nonexistent/python3"),
        "{v}"
    );
    let (code, _, err) = bench(&["gripper", "--runs", "0"]);
    assert_eq!(code, 2);
    assert!(err.contains("--runs and --numpy-runs"), "{err}");
}

/// With dreadnaut, a small run checks every answer against nauty and Traces; without it, the
/// benchmark refuses with exit status 2 and says how to install the baseline.
#[test]
fn iso_checks_answers_or_names_the_missing_baseline() {
    let (code, out, err) = bench(&[
        "iso",
        "--quick",
        "--pairs",
        "1",
        "--family",
        "D(n/2)",
        "--nauty-timeout",
        "5",
        "--json",
    ]);
    if dreadnaut_installed() {
        assert_eq!(code, 0, "{out}\n{err}");
        let v: serde_json::Value = serde_json::from_str(out.lines().last().unwrap()).unwrap();
        assert_eq!(v["answers_checked"], true);
        // `row_count` (it was `rows`, the array of rows in `bench mob`).
        assert_eq!(v["row_count"], 3);
    } else {
        assert_eq!(code, 2, "{out}\n{err}");
        assert!(err.contains("dreadnaut (nauty) is not installed"), "{err}");
    }
}
