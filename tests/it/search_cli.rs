//! The search commands through the binary: answers, exit statuses, the last JSON line,
//! certificates and `verify` failing closed.

use serde_json::Value;
use std::path::PathBuf;

const BIN: &str = env!("CARGO_BIN_EXE_catcheck");

fn theory() -> String {
    format!("{}/theories/search.json", env!("CARGO_MANIFEST_DIR"))
}

fn e(name: &str) -> String {
    format!("{}#{name}", theory())
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("catcheck-search-cli-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn run(args: &[&str]) -> (i32, String, String) {
    catcheck_gen::cli::run(BIN, args)
}

use catcheck_gen::cli::last_json;

#[test]
fn functors_count_is_a_string_of_digits() {
    let (code, out, _) = run(&["functors", &e("Z4"), &e("Z6"), "--count", "--json"]);
    assert_eq!(code, 0);
    assert_eq!(last_json(&out)["count"], "2");
    // Z6 → Z2 × Z2: the generator may go to any of the 4 elements (orders 1, 2 divide 6)
    let (code, out, _) = run(&["functors", &e("Z6"), &e("V4"), "--count", "--json"]);
    assert_eq!(code, 0);
    assert_eq!(last_json(&out)["count"], "4");
}

#[test]
fn functors_all_streams_json_lines_then_a_summary() {
    let (code, out, _) = run(&["functors", &e("Z6"), &e("Z6"), "--all", "--json"]);
    assert_eq!(code, 0);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 7);
    for l in &lines[..6] {
        let v: Value = serde_json::from_str(l).unwrap();
        assert!(v["functor"]["arrows"].is_object());
    }
    assert_eq!(last_json(&out)["count"], "6");
}

#[test]
fn functors_with_constraints() {
    // Z4 → Z6 faithful: none (4 does not divide 6)
    let (code, out, _) = run(&["functors", &e("Z4"), &e("Z6"), "--faithful", "--json"]);
    assert_eq!(code, 1);
    assert_eq!(last_json(&out)["found"], false);
    // fixing a1 ↦ a3 in Z6 → Z6: exactly one
    let (code, out, _) = run(&[
        "functors",
        &e("Z6"),
        &e("Z6"),
        "--fix",
        "a1=a3",
        "--count",
        "--json",
    ]);
    assert_eq!(code, 0);
    assert_eq!(last_json(&out)["count"], "1");
    // sections of Collapse: Arrow → TwoIsoPlusArrow, X ↦ A or B
    let (code, out, _) = run(&[
        "functors",
        &e("Arrow"),
        &e("TwoIsoPlusArrow"),
        "--section-of",
        &e("Collapse"),
        "--count",
        "--json",
    ]);
    assert_eq!(code, 0);
    assert_eq!(last_json(&out)["count"], "2");
    // a bad --fix names the flag
    let (code, _, err) = run(&["functors", &e("Z6"), &e("Z6"), "--fix", "zz=a1"]);
    assert_eq!(code, 2);
    assert!(err.contains("--fix") && err.contains("zz"), "{err}");
}

#[test]
fn iso_positive_negative_and_certificate() {
    let cert = tmp("iso.json");
    let (code, out, _) = run(&[
        "iso",
        &e("Z6"),
        &e("Z2xZ3"),
        "--json",
        "--certificate",
        cert.to_str().unwrap(),
    ]);
    assert_eq!(code, 0);
    let v = last_json(&out);
    assert_eq!(v["isomorphic"], true);
    assert!(v["witness"]["forward"]["arrows"].is_object());
    let (code, out, _) = run(&["verify", cert.to_str().unwrap(), "--json"]);
    assert_eq!(code, 0, "{out}");
    assert_eq!(last_json(&out)["verified"], true);
    let (code, out, _) = run(&["iso", &e("Z4"), &e("V4"), "--json"]);
    assert_eq!(code, 1);
    let v = last_json(&out);
    assert_eq!(v["isomorphic"], false);
    assert!(v["reason"].as_str().unwrap().contains("endomorphisms"));
    // thin
    let (code, out, _) = run(&["iso", &e("Chain3"), &e("Chain2"), "--json"]);
    assert_eq!(code, 1);
    assert_eq!(last_json(&out)["isomorphic"], false);
}

#[test]
fn skeleton_emit_reads_back() {
    let out_file = tmp("skel.json");
    let cert = tmp("skel-cert.json");
    let (code, out, _) = run(&[
        "skeleton",
        &e("TwoIsoPlusArrow"),
        "--json",
        "--emit",
        out_file.to_str().unwrap(),
        "--certificate",
        cert.to_str().unwrap(),
    ]);
    assert_eq!(code, 0);
    let v = last_json(&out);
    assert_eq!(v["representatives"], serde_json::json!(["A", "C"]));
    assert_eq!(v["skeleton"]["objects"], 2);
    let spec = format!("{}#skeleton", out_file.display());
    let (code, _, err) = run(&["iso", &spec, &e("Arrow")]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(run(&["verify", cert.to_str().unwrap()]).0, 0);
    // the emitted file's functors are functors: `check` would say; here iso against itself
    let (code, _, _) = run(&[
        "iso",
        &format!("{}#C", out_file.display()),
        &e("TwoIsoPlusArrow"),
    ]);
    assert_eq!(code, 0);
}

#[test]
fn equivalence_reports_both_answers() {
    let cert = tmp("eq.json");
    let (code, out, _) = run(&[
        "equivalence",
        &e("TwoIsoPlusArrow"),
        &e("Arrow"),
        "--json",
        "--certificate",
        cert.to_str().unwrap(),
    ]);
    assert_eq!(code, 0);
    let v = last_json(&out);
    assert_eq!(v["equivalent"], true);
    assert_eq!(v["isomorphic"], false);
    assert!(v["witness"]["unit"].is_object());
    assert_eq!(run(&["verify", cert.to_str().unwrap()]).0, 0);
    // --left/--right in one file
    let (code, out, _) = run(&[
        "equivalence",
        &theory(),
        "--left",
        "CycleThenTail",
        "--right",
        "Chain2",
        "--json",
    ]);
    assert_eq!(code, 0);
    let v = last_json(&out);
    assert_eq!(
        (v["equivalent"].clone(), v["isomorphic"].clone()),
        (true.into(), false.into())
    );
    let (code, out, _) = run(&["equivalence", &e("Chain3"), &e("Chain2"), "--json"]);
    assert_eq!(code, 1);
    assert!(last_json(&out)["reason"]
        .as_str()
        .unwrap()
        .contains("skeletons"));
}

#[test]
fn undecided_on_a_tiny_budget() {
    let (code, out, _) = run(&[
        "functors",
        &e("Z6"),
        &e("Z6"),
        "--count",
        "--json",
        "--max-nodes",
        "2",
    ]);
    assert_eq!(code, 3);
    let v = last_json(&out);
    assert_eq!(v["count_is_lower_bound"], true);
    assert!(v["reason"].as_str().unwrap().contains("budget"));
}

#[test]
fn funcat_builds_and_refuses_with_the_exact_size() {
    let f = tmp("fun.json");
    let (code, out, _) = run(&[
        "funcat",
        &e("Arrow"),
        &e("Arrow"),
        "--json",
        "--emit",
        f.to_str().unwrap(),
    ]);
    assert_eq!(code, 0);
    let v = last_json(&out);
    assert_eq!(v["objects"], 3);
    assert_eq!(v["arrows"], "6");
    // Fun(2, 2) is the chain of 3 monotone maps
    let (code, _, err) = run(&["iso", &format!("{}#Fun", f.display()), &e("Chain3")]);
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = run(&["funcat", &e("Z6"), &e("Z6"), "--max-objects", "5"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("6 objects (functors)") && err.contains("limit of 5"),
        "{err}"
    );
}

#[test]
fn verify_fails_closed() {
    let cert = tmp("good.json");
    let (code, _, _) = run(&[
        "iso",
        &e("Z6"),
        &e("Z2xZ3"),
        "--certificate",
        cert.to_str().unwrap(),
    ]);
    assert_eq!(code, 0);
    let good: Value = serde_json::from_str(&std::fs::read_to_string(&cert).unwrap()).unwrap();
    type Case = (&'static str, Box<dyn Fn(&mut Value)>, i32, &'static str);
    let cases: Vec<Case> = vec![
        (
            "unknown top key",
            Box::new(|v| v["extra"] = 1.into()),
            2,
            "unknown key",
        ),
        (
            "version",
            Box::new(|v| v["catcheck_certificate"] = 2.into()),
            2,
            "version",
        ),
        (
            "claim",
            Box::new(|v| v["claim"] = "homotopy".into()),
            2,
            "claim",
        ),
        (
            "witness key",
            Box::new(|v| v["witness"]["unit"] = serde_json::json!([])),
            2,
            "unknown key",
        ),
        (
            "negative index",
            Box::new(|v| v["witness"]["forward"]["arrows"][0] = (-1).into()),
            2,
            "non-negative",
        ),
        (
            "missing backward",
            Box::new(|v| {
                v["witness"].as_object_mut().unwrap().remove("backward");
            }),
            2,
            "backward",
        ),
        (
            "out of range",
            Box::new(|v| v["witness"]["forward"]["arrows"][0] = 99.into()),
            1,
            "rejected",
        ),
        (
            "not a functor",
            Box::new(|v| {
                let a = v["witness"]["forward"]["arrows"][2].clone();
                v["witness"]["forward"]["arrows"][1] = a;
            }),
            1,
            "rejected",
        ),
        (
            "wrong length",
            Box::new(|v| {
                v["witness"]["backward"]["objects"]
                    .as_array_mut()
                    .unwrap()
                    .push(0.into());
            }),
            1,
            "rejected",
        ),
        (
            "mixed kinds",
            Box::new(|v| {
                v["right"] = serde_json::json!({"kind": "thin", "name": "right", "objects": ["x"], "relation": []});
            }),
            2,
            "both",
        ),
    ];
    for (name, change, want, text) in cases {
        let mut v = good.clone();
        change(&mut v);
        let p = tmp(&format!("bad-{}.json", name.replace(' ', "-")));
        std::fs::write(&p, v.to_string()).unwrap();
        let (code, out, err) = run(&["verify", p.to_str().unwrap(), "--json"]);
        assert_eq!(code, want, "{name}: {out}{err}");
        if want == 2 {
            // Malformed: an error, its message on standard error only, `--json` or not.
            assert!(out.is_empty(), "{name}: {out}");
            assert!(err.contains("not a valid certificate"), "{name}: {err}");
            assert!(err.contains(text), "{name}: {err}");
            continue;
        }
        let j = last_json(&out);
        assert_eq!(j["verified"], false, "{name}");
        assert!(
            j["reason"].as_str().unwrap().contains(text),
            "{name}: {}",
            j["reason"]
        );
    }
    // not JSON at all
    let p = tmp("garbage.json");
    std::fs::write(&p, "{ not json").unwrap();
    assert_eq!(run(&["verify", p.to_str().unwrap()]).0, 2);
}

#[test]
fn invalid_input_is_a_usage_error() {
    let p = tmp("bad-cat.json");
    std::fs::write(
        &p,
        r#"{"entries":[{"kind":"category","name":"C","objects":["A"],"arrows":[["f","A","A"]],"composition":[["f","f","f"]]},
                       {"kind":"category","name":"D","objects":["A"],"arrows":[["f","A","A"]],"composition":[["f","f","1_A"]]}]}"#,
    )
    .unwrap();
    // both valid: {1, f} with f idempotent vs f an involution; not isomorphic
    let (code, out, _) = run(&[
        "iso",
        &format!("{}#C", p.display()),
        &format!("{}#D", p.display()),
        "--json",
    ]);
    assert_eq!(code, 1, "{out}");
    let (code, _, err) = run(&[
        "iso",
        &format!("{}#nope", p.display()),
        &format!("{}#D", p.display()),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("nope"), "{err}");
    let (code, _, err) = run(&["iso", &e("Z6"), &e("Z6"), "--timeout=-1"]);
    assert_eq!(code, 2);
    assert!(err.contains("--timeout"), "{err}");
}
