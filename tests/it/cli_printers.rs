//! The text printers show the first entries of a witness in the order of their names, the
//! order of `--json`, and agree with the `--json` document on every entry they show (they are
//! built from the typed witness, not from its JSON).

use catcheck_gen::cli::{last_json, run};
use catcheck_gen::files::{chain_theory, discrete_theory, fresh_dir};
use serde_json::Value;

const BIN: &str = env!("CARGO_BIN_EXE_catcheck");

/// The pairs `k ↦ v` of a text line `  LABEL: k ↦ v, k ↦ v, ...` and what follows them.
fn pairs(line: &str, label: &str) -> (Vec<(String, String)>, String) {
    let rest = line
        .strip_prefix(&format!("  {label}: "))
        .unwrap_or_else(|| panic!("not a {label} line: {line:?}"));
    let (shown, more) = match rest.split_once(", ... (") {
        Some((s, m)) => (s, m.to_string()),
        None => (rest, String::new()),
    };
    let pairs = shown
        .split(", ")
        .map(|p| {
            let (k, v) = p.split_once(" ↦ ").expect("k ↦ v");
            (k.to_string(), v.to_string())
        })
        .collect();
    (pairs, more)
}

/// The line after the one that starts with `head`.
fn after<'a>(out: &'a str, head: &str) -> &'a str {
    let mut lines = out.lines();
    lines
        .by_ref()
        .find(|l| l.starts_with(head))
        .unwrap_or_else(|| panic!("no line {head:?} in {out}"));
    lines.next().expect("a line after it")
}

/// Checks the shown pairs: the first six names in name order, each mapped as in `map`.
fn agrees(shown: &[(String, String)], map: &Value) {
    let mut keys: Vec<&String> = map.as_object().expect("a map").keys().collect();
    keys.sort();
    let want: Vec<&String> = keys.into_iter().take(6).collect();
    let got: Vec<&String> = shown.iter().map(|(k, _)| k).collect();
    assert_eq!(got, want, "the first names in name order");
    for (k, v) in shown {
        assert_eq!(map[k].as_str(), Some(v.as_str()), "the image of {k}");
    }
}

#[test]
fn equivalence_text_shows_the_first_names_of_the_json_witness() {
    let d = fresh_dir("cli-printers-eq");
    let f = discrete_theory(&d, 50);
    let spec = format!("{}#D", f.display());
    let (code, text, _) = run(BIN, &["equivalence", &spec, &spec]);
    assert_eq!(code, 0, "{text}");
    let (code, json, _) = run(BIN, &["equivalence", &spec, &spec, "--json"]);
    assert_eq!(code, 0);
    let v = last_json(&json);
    let (shown, more) = pairs(after(&text, "F: "), "objects");
    // o0, o1, o10, o11, ...: the order of names, not of indices.
    assert_eq!(shown[2].0, "o10");
    assert_eq!(more, "44 more; --json or --certificate gives all)");
    agrees(&shown, &v["witness"]["forward"]["objects"]);
    let (shown, _) = pairs(after(&text, "G: "), "objects");
    agrees(&shown, &v["witness"]["backward"]["objects"]);
}

#[test]
fn iso_text_of_a_thin_witness_agrees_with_the_json() {
    let d = fresh_dir("cli-printers-iso");
    let f = chain_theory(&d, 40);
    let spec = format!("{}#C", f.display());
    let (code, text, _) = run(BIN, &["iso", &spec, &spec]);
    assert_eq!(code, 0, "{text}");
    let (_, json, _) = run(BIN, &["iso", &spec, &spec, "--json"]);
    let v = last_json(&json);
    let (shown, more) = pairs(after(&text, "isomorphic: "), "objects");
    assert_eq!(more, "34 more; --json or --certificate gives all)");
    agrees(&shown, &v["witness"]["forward"]["objects"]);
}

#[test]
fn a_short_map_is_shown_whole() {
    let d = fresh_dir("cli-printers-short");
    let f = discrete_theory(&d, 12);
    let spec = format!("{}#D", f.display());
    let (code, text, _) = run(BIN, &["iso", &spec, &spec]);
    assert_eq!(code, 0, "{text}");
    let (shown, more) = pairs(after(&text, "isomorphic: "), "objects");
    assert_eq!(shown.len(), 12);
    assert_eq!(more, "");
}

#[test]
fn skeleton_text_lists_the_first_classes_of_the_json() {
    let d = fresh_dir("cli-printers-skeleton");
    let f = discrete_theory(&d, 50);
    let spec = format!("{}#D", f.display());
    let (code, text, _) = run(BIN, &["skeleton", &spec]);
    assert_eq!(code, 0, "{text}");
    let (_, json, _) = run(BIN, &["skeleton", &spec, "--json"]);
    let v = last_json(&json);
    let classes = v["classes"].as_array().expect("classes");
    let lines: Vec<&str> = text.lines().filter(|l| l.starts_with("  class ")).collect();
    assert_eq!(lines.len(), 6);
    for (k, line) in lines.iter().enumerate() {
        let rep = classes[k][0].as_str().unwrap();
        assert_eq!(
            *line,
            format!("  class {k}: representative {rep}: {{{rep}}}")
        );
    }
    assert!(
        text.contains("  ... (44 more classes; --json gives all)"),
        "{text}"
    );
}
