//! Messages name the flag given and its real range, a unit that the
//! gripper model cannot represent is refused, and `gripper calibrate` never picks a best unit
//! from nothing.

use catcheck_gen::cli::run;

const EXE: &str = env!("CARGO_BIN_EXE_catcheck");

fn scratch(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("catcheck-messages-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

/// `gripper mob --horizon 2^64-1` said "--cycles" (the horizon becomes the cycles internally).
#[test]
fn mob_horizon_is_named() {
    let (code, _, err) = run(
        EXE,
        &["gripper", "mob", "--horizon", "18446744073709551615"],
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--horizon"), "{err}");
    assert!(!err.contains("--cycles"), "{err}");
    assert!(err.contains("1000000"), "the range: {err}");
}

/// `gripper calibrate --units 0` said "--unit".
#[test]
fn calibrate_units_are_named() {
    for units in ["0", "0.015625,-1", "0.015625,1e300"] {
        let (code, _, err) = run(
            EXE,
            &[
                "gripper",
                "calibrate",
                "--units",
                units,
                "--runs",
                "1",
                "--cycles",
                "10",
            ],
        );
        assert_eq!(code, 2, "{units}: {err}");
        assert!(err.contains("--units"), "{units}: {err}");
        assert!(!err.contains("--unit:"), "{units}: {err}");
    }
}

/// Every `--timeout` goes through one parser whose message states the real range (it said
/// "non-negative" where 1e10 is non-negative but above the limit of 1e9).
#[test]
fn timeout_states_its_range() {
    let z3 = "theories/group_z3.json";
    for t in ["1e10", "-1", "nan", "inf", "abc"] {
        let flag = format!("--timeout={t}");
        for args in [
            vec!["iso", z3, z3, &flag],
            vec!["functors", z3, z3, &flag],
            vec!["robot", "theories/rigid_gripper.json", &flag],
        ] {
            let (code, _, err) = run(EXE, &args);
            assert_eq!(code, 2, "{args:?}: {err}");
            assert!(err.contains("--timeout"), "{args:?}: {err}");
            assert!(err.contains("from 0 to 1e9"), "{args:?}: {err}");
            assert!(!err.contains("non-negative"), "{args:?}: {err}");
        }
    }
    // The ends of the range are accepted.
    for t in ["0", "1e9"] {
        let (code, _, err) = run(EXE, &["iso", z3, z3, "--timeout", t]);
        assert!(code == 0 || code == 3, "--timeout {t}: {code} {err}");
    }
}

/// `funcat` of two thin categories said "a thin and an explicit category".
#[test]
fn funcat_of_two_thin_categories_says_so() {
    let n = 1500; // a chain of 1500: 1,125,750 arrows, above the expansion limit of 10^6
    let objs: Vec<String> = (0..n).map(|i| format!("\"o{i}\"")).collect();
    let rel: Vec<String> = (0..n - 1)
        .map(|i| format!("[\"o{i}\",\"o{}\"]", i + 1))
        .collect();
    let text = format!(
        "{{\"catcheck\":1,\"entries\":[{{\"kind\":\"thin\",\"name\":\"C\",\"objects\":[{}],\"relation\":[{}]}}]}}",
        objs.join(","),
        rel.join(",")
    );
    let path = scratch("chain1500.json");
    std::fs::write(&path, text).unwrap();
    let p = path.to_str().unwrap();
    let (code, _, err) = run(EXE, &["funcat", p, p]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("is thin with 1125750 arrows"), "{err}");
    assert!(!err.contains("a thin and an explicit"), "{err}");
    assert!(err.contains("funcat"), "{err}");
    let _ = std::fs::remove_file(&path);
}

/// `gripper simulate --unit 1e300` quantised the target away and reported R_a 0, exit 0.
#[test]
fn simulate_refuses_a_unit_that_quantises_the_target_away() {
    for unit in ["1e300", "1e6"] {
        let (code, out, err) = run(
            EXE,
            &[
                "gripper", "simulate", "--unit", unit, "--runs", "1", "--cycles", "10",
            ],
        );
        assert_eq!(code, 2, "{unit}: {out} {err}");
        assert!(err.contains("--unit"), "{unit}: {err}");
        assert!(err.contains("must be from"), "the valid range: {err}");
        assert!(out.is_empty(), "{out}");
    }
    // The largest unit of the stated range is accepted.
    let (code, _, err) = run(
        EXE,
        &[
            "gripper", "simulate", "--unit", "1e5", "--runs", "1", "--cycles", "10",
        ],
    );
    assert_eq!(code, 0, "{err}");
}

/// `gripper calibrate --cycles 100 --runs 1 --units 0.03,0.015625` printed "best unit: 0.03",
/// exit 0, with no crossover found and equal scores.
#[test]
fn calibrate_without_crossovers_is_undecided() {
    let args = [
        "gripper",
        "calibrate",
        "--cycles",
        "100",
        "--runs",
        "1",
        "--units",
        "0.03,0.015625",
    ];
    let (code, out, err) = run(EXE, &args);
    assert_eq!(code, 3, "{out} {err}");
    assert!(!out.contains("best unit"), "{out}");
    assert!(
        out.contains("undecided: no candidate unit found any crossover"),
        "{out}"
    );
    let mut json = args.to_vec();
    json.push("--json");
    let (code, out, _) = run(EXE, &json);
    assert_eq!(code, 3);
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert!(v["best_unit"].is_null(), "{v}");
    assert_eq!(v["undecided"], true);
    assert!(v["reason"].as_str().unwrap().contains("crossover"), "{v}");
}

/// Equal scores (the same unit twice) tie within their statistical error; single runs have no
/// statistical error to compare by; distinct scores decide.
#[test]
fn calibrate_ties_and_single_runs_are_undecided() {
    let run_cal = |units: &str, runs: &str| {
        run(
            EXE,
            &[
                "gripper",
                "calibrate",
                "--cycles",
                "2000",
                "--runs",
                runs,
                "--units",
                units,
            ],
        )
    };
    let (code, out, _) = run_cal("0.03,0.03", "2");
    assert_eq!(code, 3, "{out}");
    assert!(
        out.contains("undecided: the two lowest scores tie"),
        "{out}"
    );
    let (code, out, _) = run_cal("0.015625,0.03", "1");
    assert_eq!(code, 3, "{out}");
    assert!(out.contains("undecided: with --runs 1"), "{out}");
    let (code, out, _) = run_cal("0.015625,0.03", "4");
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("best unit: 0.015625"), "{out}");
}
