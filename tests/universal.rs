//! The commands of issue 14's first part: `limit`, `colimit`, the named limits and `adjoint`,
//! on `theories/universal.json` and on inputs generated here: exit statuses (0 exists, 1 not
//! with a reason, 2 input error, 3 undecided), `--json` documents, a 100,000-object thin
//! category answered on its bitsets, and `--timeout` kept to the issue's bound.

use catcheck_gen::cli::{last_json, run, run_timed, timeout_bound};
use catcheck_gen::files::{chain_theory, fresh_dir};
use std::fmt::Write as _;

const EXE: &str = env!("CARGO_BIN_EXE_catcheck");
const U: &str = "theories/universal.json";

fn cat(args: &[&str]) -> (i32, String, String) {
    run(EXE, args)
}

fn spec(entry: &str) -> String {
    format!("{U}#{entry}")
}

#[test]
fn every_command_exits_as_documented() {
    let cases: &[(&[&str], i32, &str)] = &[
        (&["limit", "#product_AB"], 0, "P (re-checked by the core"),
        (
            &["limit", "#pair_AB"],
            1,
            "none of the 2 cones is universal",
        ),
        (&["colimit", "#pair_AB"], 1, "no cocone at all"),
        (&["product", "#Span", "A", "B"], 0, "leg at left: p"),
        (
            &["product", "#TwoCones", "A", "B"],
            1,
            "factors through X (left: xa, right: xb) by 0 arrows",
        ),
        (&["coproduct", "#Span", "A", "B"], 1, "no cocone at all"),
        (&["equalizer", "#Fork", "f", "g"], 0, "leg at source: e"),
        (&["coequalizer", "#Fork", "f", "g"], 1, "no cocone at all"),
        (&["pullback", "#Square", "f", "g"], 0, "leg at left: h"),
        (&["pushout", "#Square", "h", "k"], 0, "leg at base: d"),
        (
            &["terminal", "#Span"],
            1,
            "none of the 4 cones is universal",
        ),
        (&["initial", "#Span"], 0, "Z (re-checked"),
        (&["limit", "#meet_ab"], 0, "bot, the greatest lower bound"),
        (&["colimit", "#join_ab"], 0, "top, the least upper bound"),
        (
            &["limit", "#meet_ab_bad"],
            1,
            "x and y are lower bounds and no lower bound is above both",
        ),
        (&["product", "#Diamond", "a", "b"], 0, "bot"),
        (
            &["coproduct", "#TwoBottoms", "a", "b"],
            1,
            "no upper bound at all",
        ),
        (&["terminal", "#Diamond"], 0, "top"),
        (
            &["initial", "#TwoBottoms"],
            1,
            "no upper bound is below both",
        ),
        (&["adjoint", "#collapse", "--right"], 0, "1 ↦ top"),
        (
            &["adjoint", "#collapse", "--left"],
            1,
            "at 1: the set {p : 1 ≤ f p} has no least element",
        ),
        (
            &["adjoint", "#to_top", "--right"],
            1,
            "at 0: the set {p : f p ≤ 0} is empty",
        ),
        (&["adjoint", "#to_top", "--left"], 0, "1 ↦ bot"),
        // Input errors.
        (&["limit", "#Span"], 2, "not a functor"),
        (&["product", "#Span", "A", "Q"], 2, "no object named \"Q\""),
        (&["equalizer", "#Square", "f", "g"], 2, "not parallel"),
        (
            &["pullback", "#Square", "h", "k"],
            2,
            "two arrows into one object",
        ),
        (&["pullback", "#Diamond", "a", "b"], 2, "is thin"),
        // Between explicit categories (tests/adjoint_explicit.rs): A and B have no arrow to P.
        (
            &["adjoint", "#product_AB", "--right"],
            1,
            "at P: no universal arrow: there is no arrow F c → P",
        ),
        (&["adjoint", "#collapse"], 2, "--right"),
        (&["limit", "#no_such"], 2, "no entry named"),
    ];
    for (args, code, text) in cases {
        let mut a: Vec<String> = args.iter().map(|s| s.to_string()).collect();
        a[1] = spec(&a[1][1..]);
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        let (c, out, err) = cat(&a);
        assert_eq!(c, *code, "{a:?}: {out}{err}");
        assert!(
            out.contains(text) || err.contains(text),
            "{a:?}: {text:?} not in {out}{err}"
        );
        if *code == 2 {
            // catcheck's own errors, or clap's for a flag left out
            let said = err.starts_with("catcheck: ") || err.starts_with("error: ");
            assert!(out.is_empty() && said, "{a:?}: {out}{err}");
        }
    }
}

#[test]
fn json_documents_name_the_apex_the_legs_and_the_reason() {
    let (c, out, _) = cat(&["limit", &spec("product_AB"), "--json"]);
    assert_eq!(c, 0);
    let v = last_json(&out);
    assert_eq!(v["command"], "limit");
    assert_eq!(v["exists"], true);
    assert_eq!(v["apex"], "P");
    assert_eq!(v["legs"], serde_json::json!({"left": "p", "right": "q"}));
    let (c, out, _) = cat(&["pullback", &spec("Square"), "f", "g", "--json"]);
    assert_eq!(c, 0);
    let v = last_json(&out);
    assert_eq!(v["command"], "pullback");
    assert_eq!(
        v["legs"],
        serde_json::json!({"left": "h", "right": "k", "base": "d"})
    );
    let (c, out, _) = cat(&["product", &spec("TwoCones"), "A", "B", "--json"]);
    assert_eq!(c, 1);
    let v = last_json(&out);
    assert_eq!(v["exists"], false);
    assert!(
        v["reason"]
            .as_str()
            .unwrap()
            .contains("none of the 2 cones"),
        "{v}"
    );
    assert!(v.get("apex").is_none());
    let (c, out, _) = cat(&["colimit", &spec("join_ab"), "--json"]);
    assert_eq!(c, 0);
    let v = last_json(&out);
    assert_eq!(
        (v["apex"].as_str(), v["kind"].as_str()),
        (Some("top"), Some("thin"))
    );
    assert!(v["legs"].is_null());
    let (c, out, _) = cat(&["adjoint", &spec("collapse"), "--right", "--json"]);
    assert_eq!(c, 0);
    let v = last_json(&out);
    assert_eq!(
        v["adjoint"]["objects"],
        serde_json::json!({"0": "bot", "1": "top"})
    );
    assert_eq!(
        (
            v["adjoint"]["source"].as_str(),
            v["adjoint"]["target"].as_str()
        ),
        (Some("Chain2"), Some("Diamond"))
    );
    let (c, out, _) = cat(&["adjoint", &spec("collapse"), "--left", "--json"]);
    assert_eq!(c, 1);
    assert!(last_json(&out)["reason"].as_str().unwrap().contains("at 1"));
}

/// The printed adjoint is a functor entry: pasted into the file, `catcheck check` accepts it.
#[test]
fn the_adjoint_is_a_functor_entry_of_the_file() {
    let (_, out, _) = cat(&["adjoint", &spec("collapse"), "--right", "--json"]);
    let g = last_json(&out)["adjoint"].clone();
    let mut file: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(U).unwrap()).unwrap();
    file["entries"].as_array_mut().unwrap().push(g);
    let d = fresh_dir("universal-adjoint");
    let p = d.join("with_adjoint.json");
    std::fs::write(&p, file.to_string()).unwrap();
    let (c, out, err) = cat(&["check", p.to_str().unwrap()]);
    assert_eq!(c, 0, "{out}{err}");
    assert!(
        out.contains("collapse_right_adjoint: functor Chain2 → Diamond: valid"),
        "{out}"
    );
}

/// A thin category of 100,000 objects (10,000 cycles of 10, chained): meets and joins on the
/// bitsets, without a table.
#[test]
fn a_100000_object_thin_category_is_answered_on_its_bitsets() {
    let d = fresh_dir("universal-big");
    let n = 100_000;
    let mut objs = String::new();
    let mut rel = String::new();
    for i in 0..n {
        let _ = write!(objs, "{}\"o{i}\"", if i == 0 { "" } else { "," });
        let next = if i % 10 == 9 { i - 9 } else { i + 1 };
        let _ = write!(
            rel,
            "{}[\"o{i}\",\"o{next}\"]",
            if i == 0 { "" } else { "," }
        );
        if i % 10 == 0 && i + 10 < n {
            let _ = write!(rel, ",[\"o{i}\",\"o{}\"]", i + 10);
        }
    }
    let p = d.join("cycles.json");
    std::fs::write(
        &p,
        format!(r#"{{"catcheck":1,"entries":[{{"kind":"thin","name":"C","objects":[{objs}],"relation":[{rel}]}}]}}"#),
    )
    .unwrap();
    let f = p.to_str().unwrap();
    let member = |v: &serde_json::Value, block: usize| {
        let a = v["apex"].as_str().unwrap()[1..].parse::<usize>().unwrap();
        a / 10 == block
    };
    let (c, out, err) = cat(&["product", f, "o5", "o99999", "--json"]);
    assert_eq!(c, 0, "{out}{err}");
    assert!(member(&last_json(&out), 0), "{out}");
    let (c, out, err) = cat(&["coproduct", f, "o5", "o50003", "--json"]);
    assert_eq!(c, 0, "{out}{err}");
    assert!(member(&last_json(&out), 5000), "{out}");
    let (c, out, _) = cat(&["terminal", f, "--json"]);
    assert_eq!(c, 0);
    assert!(member(&last_json(&out), 9999), "{out}");
    let (c, out, _) = cat(&["initial", f, "--json"]);
    assert_eq!(c, 0);
    assert!(member(&last_json(&out), 0), "{out}");
}

/// A chain just under the closure's limit of 32,768 components.
#[test]
fn a_30000_object_chain_has_meets_and_joins() {
    let d = fresh_dir("universal-chain");
    let p = chain_theory(&d, 30_000);
    let f = format!("{}#C", p.display());
    let (c, out, err) = cat(&["product", &f, "o100", "o29999", "--json"]);
    assert_eq!(c, 0, "{out}{err}");
    assert_eq!(last_json(&out)["apex"], "o100");
    let (c, out, _) = cat(&["coproduct", &f, "o100", "o29999", "--json"]);
    assert_eq!(c, 0);
    assert_eq!(last_json(&out)["apex"], "o29999");
}

/// The monoid of all maps of a 4-element set (256 arrows, one object) `T4`, and the diagram
/// `XXX` of three copies of its object: 16,777,216 cones, each candidate tested against a
/// listing of them, beyond any small budget.
fn transformation_monoid_file() -> String {
    let d = fresh_dir("universal-monoid");
    let maps: Vec<[usize; 4]> = (0..256)
        .map(|c| [c % 4, (c / 4) % 4, (c / 16) % 4, (c / 64) % 4])
        .collect();
    let name = |m: &[usize; 4]| format!("m{}{}{}{}", m[0], m[1], m[2], m[3]);
    let id = [0, 1, 2, 3];
    let arrows: Vec<String> = maps
        .iter()
        .filter(|m| **m != id)
        .map(|m| format!("[\"{}\",\"X\",\"X\"]", name(m)))
        .collect();
    let mut comp = Vec::new();
    for g in maps.iter().filter(|m| **m != id) {
        for f in maps.iter().filter(|m| **m != id) {
            let gf = [g[f[0]], g[f[1]], g[f[2]], g[f[3]]];
            let gf = if gf == id {
                "1_X".to_string()
            } else {
                name(&gf)
            };
            comp.push(format!("[\"{}\",\"{}\",\"{gf}\"]", name(g), name(f)));
        }
    }
    let p = d.join("t4.json");
    std::fs::write(
        &p,
        format!(
            r#"{{"catcheck":1,"entries":[{{"kind":"category","name":"T4","objects":["X"],"arrows":[{}],"composition":[{}]}},{{"kind":"category","name":"Three","objects":["a","b","c"],"arrows":[]}},{{"kind":"functor","name":"XXX","source":"Three","target":"T4","objects":{{"a":"X","b":"X","c":"X"}}}}]}}"#,
            arrows.join(","),
            comp.join(",")
        ),
    )
    .unwrap();
    p.display().to_string()
}

#[test]
fn an_exhausted_budget_is_undecided_within_the_timeout_bound() {
    let f = transformation_monoid_file();
    let (c, out, err) = cat(&[
        "product",
        &format!("{f}#T4"),
        "X",
        "X",
        "--max-nodes",
        "1000",
        "--json",
    ]);
    assert_eq!(c, 3, "{out}{err}");
    let v = last_json(&out);
    assert_eq!(v["undecided"], true);
    assert!(
        v["reason"].as_str().unwrap().contains("--max-nodes 1000"),
        "{v}"
    );
    let (c, out, err, took) = run_timed(EXE, &["limit", &format!("{f}#XXX"), "--timeout", "1"]);
    assert_eq!(c, 3, "{out}{err}");
    assert!(
        out.contains("undecided") && out.contains("--timeout 1"),
        "{out}"
    );
    assert!(took <= timeout_bound(1.0), "{took:?}");
}

/// `adjoint` has the budget of the other searches: `--timeout` (0 is no limit) is accepted, and
/// a clock that has run out before the file is read is "undecided" in the phase `reading`,
/// exit status 3 (the flag was refused, exit status 2, before).
#[test]
fn adjoint_takes_a_time_budget() {
    let f = spec("collapse");
    let (c, out, err) = cat(&["adjoint", &f, "--right", "--timeout", "0", "--json"]);
    assert_eq!(c, 0, "{out}{err}");
    assert_eq!(last_json(&out)["exists"], true, "{out}");
    let d = fresh_dir("universal-adjoint-budget");
    let p = chain_theory(&d, 30_000);
    let mut text = std::fs::read_to_string(&p).unwrap();
    let map: Vec<String> = (0..30_000).map(|i| format!("\"o{i}\":\"o{i}\"")).collect();
    text.truncate(text.len() - 2);
    write!(
        text,
        r#",{{"kind":"functor","name":"F","source":"C","target":"C","objects":{{{}}}}}]}}"#,
        map.join(",")
    )
    .unwrap();
    std::fs::write(&p, text).unwrap();
    let f = format!("{}#F", p.display());
    let (c, out, err) = cat(&["adjoint", &f, "--right", "--timeout", "0.001", "--json"]);
    assert_eq!(c, 3, "{out}{err}");
    let v = last_json(&out);
    assert_eq!(v["undecided"], true, "{out}");
    assert!(v["phase"].is_string(), "{out}");
}
