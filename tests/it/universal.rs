//! The commands of limits, colimits and adjoints: `limit`, `colimit`, the named limits and `adjoint`,
//! on `theories/universal.json` and on inputs generated here: exit statuses (0 exists, 1 not
//! with a reason, 2 input error, 3 undecided), `--json` documents, a 100,000-object thin
//! category answered on its bitsets, and `--timeout` kept to the documented bound.

use catcheck_gen::cli::{last_json, run, run_timed, timeout_bound};
use catcheck_gen::files::{chain_theory, fresh_dir, t4_theory};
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
        // Between explicit categories (tests/it/adjoint_explicit.rs): A and B have no arrow to P.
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
    let p = catcheck_gen::cli::with_entries(
        U,
        [g],
        &fresh_dir("universal-adjoint"),
        "with_adjoint.json",
    );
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

/// The monoid of all maps of a 4-element set (256 arrows, one object) `T4`, the diagram `XXX`
/// of three copies of its object (16,777,216 cones) and `XXXX` of four (4,294,967,296 cones:
/// even counted once, beyond any small budget).
fn transformation_monoid_file() -> String {
    let four = r#",{"kind":"category","name":"Four","objects":["a","b","c","d"],"arrows":[]},{"kind":"functor","name":"XXXX","source":"Four","target":"T4","objects":{"a":"X","b":"X","c":"X","d":"X"}}"#;
    t4_theory(&fresh_dir("universal-monoid"), four)
        .display()
        .to_string()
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
    let (c, out, err, took) = run_timed(EXE, &["limit", &format!("{f}#XXXX"), "--timeout", "1"]);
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

/// The chain `C` of `n` objects (catcheck_gen's `chain_theory`) and the functor entry `F: C → C`
/// sending `o_i` to `o_{map(i)}`, in one file; returns `FILE#F`.
fn chain_with_functor(tag: &str, n: usize, map: impl Fn(usize) -> usize) -> String {
    let d = fresh_dir(tag);
    let p = chain_theory(&d, n);
    let mut text = std::fs::read_to_string(&p).unwrap();
    let pairs: Vec<String> = (0..n)
        .map(|i| format!("\"o{i}\":\"o{}\"", map(i)))
        .collect();
    text.truncate(text.len() - 2);
    write!(
        text,
        r#",{{"kind":"functor","name":"F","source":"C","target":"C","objects":{{{}}}}}]}}"#,
        pairs.join(",")
    )
    .unwrap();
    std::fs::write(&p, text).unwrap();
    format!("{}#F", p.display())
}

/// Galois connections in time near-linear in the preorders' size. On a chain of
/// 30,000 objects (just under the closure's limit of 32,768 components), the identity has both
/// adjoints (itself), and `i ↦ ⌊i/2⌋` has the right adjoint `q ↦ min(2q + 1, 29999)` (the
/// greatest `p` with `⌊p/2⌋ ≤ q`) and no left adjoint (`{p : q ≤ ⌊p/2⌋}` is empty from
/// `q = 15000` up). The search before took `k_P · k_Q` bit look-ups (3.5 minutes on a loaded machine).
#[test]
fn a_30000_object_chain_has_its_galois_connections() {
    let n = 30_000;
    let f = chain_with_functor("universal-galois-id", n, |i| i);
    for side in ["--right", "--left"] {
        let (c, out, err) = cat(&["adjoint", &f, side, "--json"]);
        assert_eq!(c, 0, "{side}: {err}");
        let v = last_json(&out);
        let objects = v["adjoint"]["objects"].as_object().unwrap();
        assert_eq!(objects.len(), n);
        assert!(objects.iter().all(|(k, v)| v == k), "{side}");
    }
    let f = chain_with_functor("universal-galois-half", n, |i| i / 2);
    let (c, out, err) = cat(&["adjoint", &f, "--right", "--json"]);
    assert_eq!(c, 0, "{err}");
    let v = last_json(&out);
    for q in [0, 1, 7_000, 14_999, 15_000, 29_999] {
        let want = format!("o{}", (2 * q + 1).min(n - 1));
        assert_eq!(
            v["adjoint"]["objects"][format!("o{q}")],
            want.as_str(),
            "q = {q}"
        );
    }
    let (c, out, err) = cat(&["adjoint", &f, "--left", "--json"]);
    assert_eq!(c, 1, "{out}{err}");
    let v = last_json(&out);
    assert_eq!(v["exists"], false);
    let reason = v["reason"].as_str().unwrap();
    let at: usize = reason
        .strip_prefix("at o")
        .and_then(|r| r.split(':').next())
        .and_then(|k| k.parse().ok())
        .unwrap_or_else(|| panic!("{reason}"));
    assert!(at >= 15_000 && reason.contains("is empty"), "{reason}");
}

/// `theories/gripper_s7.json`'s `P` is a `coarse_grain` entry, an equivalence: it has adjoints
/// on both sides, each a functor entry `S8 → S7` naming all 165 states of `S8`.
#[test]
fn the_coarse_graining_of_gripper_s7_has_adjoints_on_both_sides() {
    for side in ["--right", "--left"] {
        let (c, out, err) = cat(&["adjoint", "theories/gripper_s7.json#P", side, "--json"]);
        assert_eq!(c, 0, "{side}: {out}{err}");
        let v = last_json(&out);
        assert_eq!(v["exists"], true);
        assert_eq!(v["adjoint"]["source"], "S8");
        assert_eq!(v["adjoint"]["target"], "S7");
        assert_eq!(v["adjoint"]["objects"].as_object().unwrap().len(), 165);
    }
}

/// A thin category of `n` objects in cycles of `m`, the cycles chained, and the identity
/// functor entry on it, written to `d`; returns `FILE#F`.
fn cycles_with_identity(d: &std::path::Path, n: usize, m: usize) -> String {
    let mut text = String::with_capacity(60 * n);
    text.push_str(r#"{"catcheck":1,"entries":[{"kind":"thin","name":"C","objects":["#);
    for i in 0..n {
        let _ = write!(text, "{}\"o{i}\"", if i == 0 { "" } else { "," });
    }
    text.push_str(r#"],"relation":["#);
    for i in 0..n {
        let next = if i % m == m - 1 { i + 1 - m } else { i + 1 };
        let _ = write!(
            text,
            "{}[\"o{i}\",\"o{next}\"]",
            if i == 0 { "" } else { "," }
        );
        if i % m == 0 && i + m < n {
            let _ = write!(text, ",[\"o{i}\",\"o{}\"]", i + m);
        }
    }
    text.push_str(r#"]},{"kind":"functor","name":"F","source":"C","target":"C","objects":{"#);
    for i in 0..n {
        let _ = write!(text, "{}\"o{i}\":\"o{i}\"", if i == 0 { "" } else { "," });
    }
    text.push_str("}}]}");
    let p = d.join(format!("cycles_{n}_{m}.json"));
    std::fs::write(&p, text).unwrap();
    format!("{}#F", p.display())
}

/// `adjoint --timeout` keeps to the documented bound on an input of 1,000,000 objects (31,250
/// cycles of 32, 52 MB), whose whole run takes several seconds: the indexing of the functor
/// entry's names (once for an endofunctor) is on the clock, and the categories are not copied
/// out of the file's entries (that took about 1.3 s off the clock for a 30,000-object chain).
/// With `CATCHECK_HEAVY=1`, 2,000,000 objects (cycles of 64) and the limits 1 to 4 s (the deadline then falls
/// in other phases of the run, each of which must stop in time).
#[test]
fn adjoint_keeps_to_the_timeout_bound_on_a_large_input() {
    let heavy = std::env::var("CATCHECK_HEAVY").is_ok_and(|v| v == "1");
    let d = fresh_dir("universal-adjoint-clock");
    // 31,250 components either way (the closure's limit is 32,768).
    let (n, m, limits): (usize, usize, &[f64]) = if heavy {
        (2_000_000, 64, &[1.0, 2.0, 3.0, 4.0])
    } else {
        // The whole run takes 3.7 s of CPU here: with --timeout 1 a machine 3 times faster
        // had answered (exit 0). 0.1 s leaves a margin of 37 here, 12 there.
        (1_000_000, 32, &[0.1])
    };
    let f = cycles_with_identity(&d, n, m);
    for &t in limits {
        let ts = t.to_string();
        let (c, out, err, took) = run_timed(EXE, &["adjoint", &f, "--right", "--timeout", &ts]);
        assert!(
            took <= timeout_bound(t),
            "--timeout {t}: {took:?}: {out}{err}"
        );
        if t == limits[0] {
            assert_eq!(c, 3, "{out}{err}");
            assert!(
                out.contains("undecided") && out.contains(&format!("--timeout {ts} s")),
                "{out}"
            );
        } else {
            assert!(c == 0 || c == 3, "--timeout {t}: {c}: {out}{err}");
        }
    }
}

/// A small file with a large coarse-graining: the block model of 8 blocks over 16 areas
/// (490,314 arrangements, 5,116,320 moves) onto 8 areas, about 3 s to build on a loaded
/// machine. Its building was off the reading clock (`--timeout 0.5` answered after 3.6 s): the
/// block models are now built within the reading deadline, and the coarse map and its check
/// look at it before they start.
#[test]
fn adjoint_of_a_large_coarse_graining_keeps_to_the_timeout_bound() {
    let d = fresh_dir("universal-adjoint-coarse");
    let p = d.join("s6_s7.json");
    std::fs::write(
        &p,
        r#"{"catcheck":1,"entries":[
{"kind":"block_model","name":"S6","n":1024,"scale":6,"blocks":8},
{"kind":"block_model","name":"S7","n":1024,"scale":7,"blocks":8},
{"kind":"coarse_grain","name":"P","source":"S6","target":"S7"}]}"#,
    )
    .unwrap();
    let f = format!("{}#P", p.display());
    // The whole run takes 2 s of CPU here: with --timeout 0.5 a machine 3 times faster had
    // nearly answered. 0.05 s leaves a margin of 40 here, 13 there.
    for t in ["0.05", "1"] {
        let (c, out, err, took) = run_timed(EXE, &["adjoint", &f, "--left", "--timeout", t]);
        let limit: f64 = t.parse().unwrap();
        assert!(
            took <= timeout_bound(limit),
            "--timeout {t}: {took:?}: {out}{err}"
        );
        if t == "0.05" {
            assert_eq!(c, 3, "{out}{err}");
            assert!(
                out.contains("undecided") && out.contains("--timeout 0.05 s"),
                "{out}"
            );
        } else {
            assert!(c == 0 || c == 3, "--timeout {t}: {c}: {out}{err}");
        }
    }
}
