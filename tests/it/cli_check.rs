//! `catcheck check` on the shipped theories, the invalid corpus and table files, through the
//! built binary: verdicts, exit statuses, and the JSON shape.

use std::process::Command;

fn catcheck(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_catcheck"))
        .args(args)
        .output()
        .expect("runs");
    (
        out.status.code().expect("exited"),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

#[test]
fn every_shipped_theory_is_valid() {
    let mut n = 0;
    for entry in std::fs::read_dir("theories").unwrap() {
        let p = entry.unwrap().path();
        if p.extension().map(|e| e == "json").unwrap_or(false) {
            let (code, out, err) = catcheck(&["check", p.to_str().unwrap()]);
            assert_eq!(code, 0, "{}: {out}{err}", p.display());
            n += 1;
        }
    }
    assert!(n >= 4);
}

#[test]
fn every_invalid_theory_is_rejected_with_its_violation() {
    let expect = [
        ("not_associative.json", "not_associative"),
        ("wrong_hom_set.json", "wrong_hom_set"),
        ("missing_composite.json", "missing_composite"),
        ("identity_not_unit.json", "left_unit"),
        ("not_a_functor.json", "identity"),
        ("not_natural.json", "not_natural"),
        ("not_monotone.json", "not_monotone"),
    ];
    let files = std::fs::read_dir("theories/invalid").unwrap().count();
    assert_eq!(
        files,
        expect.len(),
        "every file of theories/invalid has an expectation here"
    );
    for (file, kind) in expect {
        let path = format!("theories/invalid/{file}");
        let (code, out, _) = catcheck(&["check", "--json", &path]);
        assert_eq!(code, 1, "{path}: {out}");
        let kinds: Vec<String> = out
            .lines()
            .map(|l| serde_json::from_str::<serde_json::Value>(l).unwrap())
            .filter(|v| v["valid"] == false)
            .flat_map(|v| {
                v["errors"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|e| e["kind"].as_str().unwrap().to_string())
                    .collect::<Vec<_>>()
            })
            .collect();
        assert!(
            kinds.iter().any(|k| k == kind),
            "{path}: expected {kind}, got {kinds:?}"
        );
    }
}

#[test]
fn both_associativity_methods_agree_on_the_corpus() {
    for entry in std::fs::read_dir("theories/invalid").unwrap() {
        let p = entry.unwrap().path();
        let p = p.to_str().unwrap();
        let a = catcheck(&["check", "--json", "--assoc", "reference", p]);
        let b = catcheck(&["check", "--json", "--assoc", "generators", p]);
        assert_eq!(a.0, b.0, "{p}");
    }
}

#[test]
fn json_has_name_valid_errors() {
    let (code, out, _) = catcheck(&["check", "--json", "theories/group_z3.json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["name"], "Z3");
    assert_eq!(v["valid"], true);
    assert_eq!(v["errors"], serde_json::json!([]));
    assert_eq!(v["arrows"], "3");
}

#[test]
fn table_file_reports_per_line() {
    let (code, out, _) = catcheck(&[
        "check",
        "--format",
        "table",
        "--json",
        "tests/data/tables.txt",
    ]);
    assert_eq!(code, 1, "{out}");
    let lines: Vec<serde_json::Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let valid: Vec<bool> = lines
        .iter()
        .map(|v| v["valid"].as_bool().unwrap())
        .collect();
    assert_eq!(valid, vec![true, true, true, false]);
    assert_eq!(lines[0]["line"], 3);
    assert_eq!(lines[1]["objects"], 2);
    assert_eq!(lines[3]["errors"][0]["kind"], "not_associative");
}

#[test]
fn unreadable_input_exits_2() {
    let (code, _, err) = catcheck(&["check", "no/such/file.json"]);
    assert_eq!(code, 2);
    assert!(err.contains("no/such/file.json: cannot read"), "{err}");
    let dir = std::env::temp_dir().join(format!("catcheck-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.json");
    std::fs::write(&bad, "{\"entries\": [}").unwrap();
    let (code, _, err) = catcheck(&["check", bad.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("line 1, column"), "{err}");
    let bin = dir.join("bin.json");
    std::fs::write(&bin, [0xff, 0xfe, 0x00]).unwrap();
    let (code, _, err) = catcheck(&["check", bin.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("not UTF-8"), "{err}");
    let t = dir.join("t.txt");
    std::fs::write(&t, "[[0, 1]]\n").unwrap();
    let (code, out, _) = catcheck(&["check", "--format", "table", t.to_str().unwrap()]);
    assert_eq!(code, 2, "{out}");
    assert!(out.contains("row 0: expected 1 entries"), "{out}");
}

#[test]
fn usage_errors_exit_2() {
    assert_eq!(catcheck(&["check"]).0, 2);
    assert_eq!(catcheck(&["frobnicate"]).0, 2);
    assert_eq!(catcheck(&["check", "--format", "xml", "x"]).0, 2);
}

#[test]
fn a_closed_pipe_ends_the_output_quietly() {
    use std::io::Read;
    use std::process::Stdio;
    // More than a pipe buffer of output: 100,000 one-line verdicts.
    let dir = std::env::temp_dir().join(format!("catcheck-pipe-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let big = dir.join("big.txt");
    std::fs::write(&big, "[[0]]\n".repeat(100_000)).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_catcheck"))
        .args(["check", "--format", "table", big.to_str().unwrap()])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 16];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap();
    // The read end is dropped here: the next write fails with EPIPE.
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    // The status of a process ended by a closed pipe, as for other Unix tools.
    assert_eq!(out.status.code(), Some(141), "{err}");
}

#[test]
fn a_functor_into_an_invalid_category_is_not_checked() {
    let dir = std::env::temp_dir().join(format!("catcheck-inv-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("inv.json");
    std::fs::write(
        &f,
        r#"{"entries": [
        {"kind": "category", "name": "C", "objects": ["A", "B", "C"], "arrows": [["f", "A", "B"], ["g", "B", "C"]]},
        {"kind": "functor", "name": "F", "source": "C", "target": "C",
         "objects": {"A": "A", "B": "B", "C": "C"}, "arrows": {"f": "f", "g": "g"}}]}"#,
    )
    .unwrap();
    let (code, out, _) = catcheck(&["check", "--json", f.to_str().unwrap()]);
    assert_eq!(code, 1);
    let v: Vec<serde_json::Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(v[0]["errors"][0]["kind"], "missing_composite");
    assert_eq!(v[1]["valid"], false);
    assert_eq!(v[1]["errors"][0]["kind"], "invalid_category");
    assert!(v[1]["errors"][0]["message"]
        .as_str()
        .unwrap()
        .contains("C is not a valid category"));
}
