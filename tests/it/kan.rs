//! `catcheck kan`: exit statuses (0 the extension exists, 1 a pointwise colimit or
//! limit is missing, named, 2 input error, 3 undecided), the `--json` document, the extension
//! pasted back into the file as a functor entry, thin categories, and `--timeout` kept to the
//! documented bound.

use catcheck_gen::cli::{last_json, run, run_timed, timeout_bound, with_entries};
use catcheck_gen::files::{fresh_dir, t4_theory};

const EXE: &str = env!("CARGO_BIN_EXE_catcheck");
const KAN: &str = "theories/kan.json";

fn spec(entry: &str) -> String {
    format!("{KAN}#{entry}")
}

fn kan(k: &str, f: &str, extra: &[&str]) -> (i32, String, String) {
    let (k, f) = (spec(k), spec(f));
    let mut args = vec!["kan", k.as_str(), f.as_str()];
    args.extend_from_slice(extra);
    run(EXE, &args)
}

#[test]
fn kan_exits_as_documented() {
    let cases: &[(&str, &str, &[&str], i32, &str)] = &[
        ("K", "F", &["--left"], 0, "  s ↦ S\n"),
        ("K", "F", &["--left"], 0, "  i ↦ a\n"),
        ("K", "F", &["--left"], 0, "  η at x: 1_A\n"),
        ("K", "F", &["--right"], 0, "  s ↦ Z\n"),
        ("K", "F", &["--right"], 0, "  j ↦ z2\n"),
        ("to_point", "F", &["--left"], 0, "  η at y: b\n"),
        (
            "to_point",
            "F",
            &["--right"],
            1,
            "F has no right Kan extension along to_point: at *: no cone at all",
        ),
        (
            "K",
            "F_bad",
            &["--left"],
            1,
            "at s: none of the 2 cocones is universal",
        ),
        ("K", "F_bad", &["--right"], 1, "at s: none of the 4 cones"),
        ("incl", "pick", &["--left"], 0, "  top ↦ top\n"),
        ("incl", "pick", &["--right"], 0, "  l ↦ a\n"),
    ];
    for &(k, f, extra, code, text) in cases {
        let (c, out, err) = kan(k, f, extra);
        assert_eq!(c, code, "{k} {f} {extra:?}: {out}{err}");
        assert!(out.contains(text), "{k} {f} {extra:?}: {out}");
    }
    let errors: &[(&str, &str, &[&str], &str)] = &[
        ("K", "pick", &["--left"], "must have the same domain"),
        ("K", "nope", &["--left"], "no entry named \"nope\""),
        ("K", "A", &["--left"], "not a functor"),
        ("K", "F", &[], "--left"),
        ("K", "F", &["--left", "--right"], "cannot be used with"),
    ];
    for &(k, f, extra, text) in errors {
        let (c, out, err) = kan(k, f, extra);
        assert_eq!(c, 2, "{k} {f} {extra:?}: {out}{err}");
        assert!(out.is_empty(), "{out}");
        assert!(err.contains(text), "{k} {f} {extra:?}: {err}");
    }
}

#[test]
fn kan_json_is_one_document() {
    let (c, out, err) = kan("K", "F", &["--left", "--json"]);
    assert_eq!(c, 0, "{err}");
    let v = last_json(&out);
    assert_eq!(v["command"], "kan");
    assert_eq!(v["exists"], true);
    assert_eq!(v["side"], "left");
    assert_eq!(v["kind"], "explicit");
    assert_eq!(v["extension"]["objects"]["s"], "S");
    assert_eq!(v["extension"]["arrows"]["j"], "b");
    assert_eq!(v["extension"]["source"], "B");
    assert_eq!(v["extension"]["target"], "C");
    assert_eq!(v["transformation"]["y"], "1_B");
    let (c, out, _) = kan("K", "F_bad", &["--left", "--json"]);
    assert_eq!(c, 1);
    let v = last_json(&out);
    assert_eq!(v["exists"], false);
    assert_eq!(v["at"], "s");
    assert!(v["reason"].as_str().unwrap().contains("cocones"), "{v}");
}

/// The printed extension is a functor entry: pasted into the file, `catcheck check` accepts
/// it (explicit and thin).
#[test]
fn the_extension_is_a_functor_entry_of_the_file() {
    let extensions = [
        ("K", "F", "--left"),
        ("K", "F", "--right"),
        ("incl", "pick", "--left"),
    ]
    .map(|(k, f, side)| {
        let (_, out, _) = kan(k, f, &[side, "--json"]);
        last_json(&out)["extension"].clone()
    });
    let p = with_entries(
        KAN,
        extensions,
        &fresh_dir("kan-entry"),
        "with_extensions.json",
    );
    let (c, out, err) = run(EXE, &["check", p.to_str().unwrap()]);
    assert_eq!(c, 0, "{out}{err}");
    for line in [
        "Lan_K_F: functor B → C: valid",
        "Ran_K_F: functor B → C: valid",
        "Lan_incl_pick: functor Vee → Diamond: valid",
    ] {
        assert!(out.contains(line), "{out}");
    }
}

/// The monoid T4 of all maps of a 4-element set (256 arrows, one object X), and Lan of four
/// copies of X along `Four → 1`: the coproduct X + X + X + X, over 256⁴ cocones (three copies,
/// 256³ cocones, are counted once and decided in about two seconds: not beyond a small budget).
fn t4_file() -> String {
    let extra = r#",{"kind":"category","name":"Point","objects":["*"],"arrows":[]},{"kind":"category","name":"Four","objects":["a","b","c","d"],"arrows":[]},{"kind":"functor","name":"XXXX","source":"Four","target":"T4","objects":{"a":"X","b":"X","c":"X","d":"X"}},{"kind":"functor","name":"K","source":"Four","target":"Point","objects":{"a":"*","b":"*","c":"*","d":"*"}}"#;
    t4_theory(&fresh_dir("kan-monoid"), extra)
        .display()
        .to_string()
}

#[test]
fn an_exhausted_budget_is_undecided_within_the_timeout_bound() {
    let f = t4_file();
    let (k, x) = (format!("{f}#K"), format!("{f}#XXXX"));
    let (c, out, err) = run(
        EXE,
        &["kan", &k, &x, "--left", "--max-nodes", "1000", "--json"],
    );
    assert_eq!(c, 3, "{out}{err}");
    let v = last_json(&out);
    assert_eq!(v["undecided"], true, "{v}");
    assert_eq!(v["at"], "*", "{v}");
    let (c, out, err, took) = run_timed(EXE, &["kan", &k, &x, "--left", "--timeout", "1"]);
    assert_eq!(c, 3, "{out}{err}");
    assert!(
        out.contains("undecided") && out.contains("--timeout 1"),
        "{out}"
    );
    assert!(took <= timeout_bound(1.0), "{took:?}");
}
