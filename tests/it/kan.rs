//! `catcheck kan`: exit statuses (0 the extension exists, 1 a pointwise colimit or
//! limit is missing, named, 2 input error, 3 undecided), the `--json` document, the extension
//! pasted back into the file as a functor entry, thin categories, and `--timeout` kept to the
//! documented bound.

use catcheck_gen::cli::{last_json, run, run_timed, timeout_bound};
use catcheck_gen::files::fresh_dir;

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
    let mut file: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(KAN).unwrap()).unwrap();
    for (k, f, side) in [
        ("K", "F", "--left"),
        ("K", "F", "--right"),
        ("incl", "pick", "--left"),
    ] {
        let (_, out, _) = kan(k, f, &[side, "--json"]);
        let e = last_json(&out)["extension"].clone();
        file["entries"].as_array_mut().unwrap().push(e);
    }
    let d = fresh_dir("kan-entry");
    let p = d.join("with_extensions.json");
    std::fs::write(&p, file.to_string()).unwrap();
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

/// The monoid T4 of all maps of a 4-element set (256 arrows, one object X), and Lan of three
/// copies of X along `Three → 1`: the coproduct X + X + X, over 256³ cocones.
fn t4_file() -> String {
    let d = fresh_dir("kan-monoid");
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
            r#"{{"catcheck":1,"entries":[{{"kind":"category","name":"T4","objects":["X"],"arrows":[{}],"composition":[{}]}},{{"kind":"category","name":"Three","objects":["a","b","c"],"arrows":[]}},{{"kind":"category","name":"Point","objects":["*"],"arrows":[]}},{{"kind":"functor","name":"XXX","source":"Three","target":"T4","objects":{{"a":"X","b":"X","c":"X"}}}},{{"kind":"functor","name":"K","source":"Three","target":"Point","objects":{{"a":"*","b":"*","c":"*"}}}}]}}"#,
            arrows.join(","),
            comp.join(",")
        ),
    )
    .unwrap();
    p.display().to_string()
}

#[test]
fn an_exhausted_budget_is_undecided_within_the_timeout_bound() {
    let f = t4_file();
    let (k, x) = (format!("{f}#K"), format!("{f}#XXX"));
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
