//! One test per rejection path of the theory-file reader: each asserts where and what.

use catcheck::mob::read::{parse_str_within, resolve_theory_within};
use catcheck::theory::{spec, table};

fn err(text: &str) -> String {
    match parse_str_within(text, "t.json", &catcheck::budget::Budget::unlimited()) {
        Ok(_) => panic!("accepted: {text}"),
        Err(e) => e.to_string(),
    }
}

/// The text is rejected with a message containing `needle`.
fn rejects(text: &str, needle: &str) {
    let e = err(text);
    assert!(e.contains(needle), "{e}");
}

fn cat(body: &str) -> String {
    format!(r#"{{"entries": [{{"kind": "category", "name": "C", {body}}}]}}"#)
}

#[test]
fn malformed_json_names_line_and_column() {
    let e = err("{\"entries\": [\n  {\"kind\": }\n]}");
    assert!(e.starts_with("t.json: line 2, column"), "{e}");
    assert!(e.contains("malformed JSON"), "{e}");
}

#[test]
fn root_must_be_an_object_with_entries() {
    assert!(err("[1, 2]").contains("(root): expected an object, found an array of 2 elements"));
    assert!(err("{}").contains("missing key \"entries\""));
    assert!(err(r#"{"entries": 3}"#).contains("entries: expected an array, found the number 3"));
}

#[test]
fn unknown_top_level_key() {
    rejects(
        r#"{"entries": [], "entires": []}"#,
        "entires: unknown key \"entires\"",
    );
}

#[test]
fn wrong_version() {
    assert!(err(r#"{"catcheck": 2, "entries": []}"#)
        .contains("catcheck: expected the format version 1, found the number 2"));
}

#[test]
fn unknown_kind() {
    rejects(
        r#"{"entries": [{"kind": "categroy", "name": "C"}]}"#,
        "entries[0].kind: unknown kind \"categroy\"",
    );
}

#[test]
fn missing_name() {
    assert!(
        err(r#"{"entries": [{"kind": "category"}]}"#).contains("entries[0]: missing key \"name\"")
    );
}

#[test]
fn duplicate_entry_names() {
    rejects(
        r#"{"entries": [
        {"kind": "thin", "name": "P", "objects": ["a"]},
        {"kind": "thin", "name": "P", "objects": ["b"]}]}"#,
        "entries[1].name: duplicate entry name \"P\" (first at entries[0])",
    );
}

#[test]
fn wrong_type_for_objects() {
    rejects(
        &cat(r#""objects": "A", "arrows": []"#),
        "entries[0].objects: expected an array, found the string \"A\"",
    );
    rejects(
        &cat(r#""objects": ["A", 3], "arrows": []"#),
        "entries[0].objects[1]: expected a string, found the number 3",
    );
}

#[test]
fn duplicate_object_name() {
    rejects(
        &cat(r#""objects": ["A", "A"], "arrows": []"#),
        "entries[0].objects[1]: duplicate object name \"A\"",
    );
}

#[test]
fn duplicate_arrow_name() {
    rejects(
        &cat(r#""objects": ["A"], "arrows": [["f", "A", "A"], ["f", "A", "A"]]"#),
        "entries[0].arrows[1]: duplicate arrow name \"f\"",
    );
}

#[test]
fn unknown_object_in_arrow() {
    rejects(
        &cat(r#""objects": ["A"], "arrows": [{"name": "f", "dom": "A", "cod": "B"}]"#),
        "entries[0].arrows[0].cod: unknown object \"B\"",
    );
}

#[test]
fn malformed_arrow() {
    rejects(
        &cat(r#""objects": ["A"], "arrows": [["f", "A"]]"#),
        "entries[0].arrows[0]: expected an arrow",
    );
    rejects(
        &cat(r#""objects": ["A"], "arrows": [{"name": "f", "dom": "A", "cod": "A", "codd": 1}]"#),
        "entries[0].arrows[0].codd: unknown key",
    );
}

#[test]
fn unknown_arrow_in_composition() {
    rejects(
        &cat(r#""objects": ["A"], "arrows": [["f", "A", "A"]], "composition": [["f", "g", "f"]]"#),
        "entries[0].composition[0][1]: unknown arrow \"g\"",
    );
}

#[test]
fn composite_of_non_composable_pair() {
    rejects(
        &cat(
            r#""objects": ["A", "B"], "arrows": [["f", "A", "B"]], "composition": [["f", "f", "f"]]"#,
        ),
        "entries[0].composition[0]: composite f∘f given, but f ends where f does not start",
    );
}

#[test]
fn composite_given_twice_differently() {
    rejects(
        &cat(
            r#""objects": ["A"], "arrows": [["f", "A", "A"]], "composition": [["f", "f", "f"], ["f", "f", "1_A"]]"#,
        ),
        "entries[0].composition[1]: composite f∘f given twice: first f, now 1_A",
    );
}

#[test]
fn malformed_triple() {
    rejects(
        &cat(r#""objects": ["A"], "arrows": [["f", "A", "A"]], "composition": [["f", "f"]]"#),
        "entries[0].composition[0]: expected a triple [g, f, h]",
    );
}

#[test]
fn implicit_identity_name_taken() {
    rejects(
        &cat(r#""objects": ["A"], "arrows": [["1_A", "A", "A"]]"#),
        "implicit name \"1_A\" is taken",
    );
}

#[test]
fn identity_names_unknown_object_or_arrow() {
    rejects(
        &cat(r#""objects": ["A"], "arrows": [["e", "A", "A"]], "identities": {"B": "e"}"#),
        "entries[0].identities.B: unknown object \"B\"",
    );
    rejects(
        &cat(r#""objects": ["A"], "arrows": [["e", "A", "A"]], "identities": {"A": "x"}"#),
        "entries[0].identities.A: unknown arrow \"x\"",
    );
}

#[test]
fn composition_and_table_both_given() {
    rejects(
        &cat(r#""objects": ["A"], "arrows": [], "composition": [], "composition_table": []"#),
        "not both",
    );
}

#[test]
fn composition_table_of_wrong_size() {
    rejects(
        &cat(
            r#""objects": ["A"], "arrows": [["f", "A", "A"]], "composition_table": [["f"], ["f"]]"#,
        ),
        "entries[0].composition_table: expected 1 rows",
    );
}

#[test]
fn too_many_composable_pairs() {
    // 10,001 endo-arrows on one object: 100,020,001 composable pairs, above the 10^8 budget.
    let arrows: Vec<String> = (0..10_000)
        .map(|i| format!("[\"a{i}\", \"*\", \"*\"]"))
        .collect();
    let text = cat(&format!(
        r#""objects": ["*"], "arrows": [{}]"#,
        arrows.join(",")
    ));
    rejects(
        &text,
        "100020001 composable pairs, above the limit of 100000000",
    );
}

#[test]
fn functor_errors() {
    let base = r#"{"kind": "category", "name": "C", "objects": ["A"], "arrows": [["f", "A", "A"]], "composition": [["f", "f", "f"]]}"#;
    let f = |body: &str| {
        format!(r#"{{"entries": [{base}, {{"kind": "functor", "name": "F", {body}}}]}}"#)
    };
    assert!(err(&f(r#""source": "D", "target": "C", "objects": {}"#))
        .contains("entries[1].source: unknown category \"D\""));
    assert!(err(&f(r#""source": "C", "target": "C", "objects": {}"#))
        .contains("object \"A\" has no image"));
    assert!(
        err(&f(r#""source": "C", "target": "C", "objects": {"A": "B"}"#))
            .contains("entries[1].objects.A: unknown object of \"C\" \"B\"")
    );
    assert!(
        err(&f(r#""source": "C", "target": "C", "objects": {"A": "A"}"#))
            .contains("arrow \"f\" has no image")
    );
    assert!(err(&f(
        r#""source": "C", "target": "C", "objects": {"A": "A"}, "arrows": {"g": "f"}"#
    ))
    .contains("entries[1].arrows.g: unknown arrow \"g\""));
}

#[test]
fn natural_errors() {
    let text = r#"{"entries": [
        {"kind": "category", "name": "C", "objects": ["A"], "arrows": []},
        {"kind": "category", "name": "D", "objects": ["B"], "arrows": []},
        {"kind": "functor", "name": "F", "source": "C", "target": "C", "objects": {"A": "A"}},
        {"kind": "functor", "name": "G", "source": "C", "target": "D", "objects": {"A": "B"}},
        {"kind": "natural", "name": "t", "source": "F", "target": "G", "components": {}}]}"#;
    assert!(err(text).contains("needs the same source and target"));
    let text = r#"{"entries": [
        {"kind": "category", "name": "C", "objects": ["A"], "arrows": []},
        {"kind": "natural", "name": "t", "source": "C", "target": "C", "components": {}}]}"#;
    assert!(err(text).contains("entries[1].source: \"C\" is not a functor"));
}

#[test]
fn thin_errors() {
    rejects(
        r#"{"entries": [{"kind": "thin", "name": "P", "objects": ["a"], "relation": [["a", "b"]]}]}"#,
        "entries[0].relation[0][1]: unknown object \"b\"",
    );
    rejects(
        r#"{"entries": [{"kind": "thin", "name": "P", "objects": ["a"], "relation": [["a"]]}]}"#,
        "entries[0].relation[0]: expected a pair",
    );
}

#[test]
fn deep_nesting_is_an_error_not_a_crash() {
    let text = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
    assert!(err(&text).contains("malformed JSON"));
}

#[test]
fn table_rejections() {
    assert!(table::parse_matrix_with(
        "[[0, 1]",
        "line 1",
        &catcheck::theory::ReadLimits::unlimited()
    )
    .unwrap_err()
    .message
    .contains("malformed table"));
    assert!(table::parse_matrix_with(
        "[[0, 1], [1]]",
        "line 1",
        &catcheck::theory::ReadLimits::unlimited()
    )
    .unwrap_err()
    .message
    .contains("row 1: expected 2 entries"));
    assert!(table::parse_matrix_with(
        "[[0, 5], [1, 1]]",
        "line 1",
        &catcheck::theory::ReadLimits::unlimited()
    )
    .unwrap_err()
    .message
    .contains("row 0, column 1: expected an arrow index 0..=2, found 5"));
    assert!(table::parse_matrix_with(
        "[[0, -1], [1, 1]]",
        "line 1",
        &catcheck::theory::ReadLimits::unlimited()
    )
    .unwrap_err()
    .message
    .contains("found -1"));
    // Well-formed but not a category: arrow 1 has no identity on its domain side.
    let m = table::parse_matrix_with(
        "[[0, 2], [2, 2]]",
        "line 1",
        &catcheck::theory::ReadLimits::unlimited(),
    )
    .unwrap();
    assert!(table::from_matrix(&m)
        .unwrap_err()
        .reason
        .contains("arrow 1 has 0 identities"));
}

#[test]
fn command_line_names() {
    let dir = std::env::temp_dir().join(format!("catcheck-spec-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let two = dir.join("two.json");
    std::fs::write(&two, r#"{"entries": [{"kind": "thin", "name": "P", "objects": ["a"]}, {"kind": "thin", "name": "Q", "objects": ["b"]}]}"#).unwrap();
    let f = two.display().to_string();
    let e = resolve_theory_within(&f, &catcheck::budget::Budget::unlimited())
        .unwrap_err()
        .to_string();
    assert!(e.contains("holds 2 categories; name one as"), "{e}");
    assert!(
        resolve_theory_within(&format!("{f}#Q"), &catcheck::budget::Budget::unlimited()).is_ok()
    );
    let e = resolve_theory_within(&format!("{f}#R"), &catcheck::budget::Budget::unlimited())
        .unwrap_err()
        .to_string();
    assert!(e.contains("no entry named \"R\""), "{e}");
    let t = dir.join("t.txt");
    std::fs::write(&t, "[[0]]\n[[0, 2], [2, 1]]\n").unwrap();
    let tf = t.display().to_string();
    assert!(spec::resolve_table(&tf)
        .unwrap_err()
        .to_string()
        .contains("holds 2 tables"));
    assert!(spec::resolve_table(&format!("{tf}:2")).is_ok());
    assert!(spec::resolve_table(&format!("{tf}:7"))
        .unwrap_err()
        .to_string()
        .contains("no table on line 7"));
}

#[test]
fn thin_closure_beyond_the_memory_budget() {
    // 100,000 unrelated objects: 100,000 components, 10^10 bits of closure, above 2^30.
    let names: Vec<String> = (0..100_000).map(|i| format!("\"x{i}\"")).collect();
    let text = format!(
        r#"{{"entries": [{{"kind": "thin", "name": "P", "objects": [{}]}}]}}"#,
        names.join(",")
    );
    rejects(
        &text,
        "entries[0]: the reachability closure of 100000 components needs 10000000000 bits",
    );
}

#[test]
fn errors_say_what_kind_they_are() {
    use catcheck::theory::{read_text_within, ErrorKind, Kinds};
    let kind = |text: &str| {
        parse_str_within(text, "t.json", &catcheck::budget::Budget::unlimited())
            .unwrap_err()
            .kind
    };
    assert_eq!(kind("{\"entries\": ["), ErrorKind::Syntax);
    assert_eq!(kind(r#"{"entries": 3}"#), ErrorKind::Content);
    let e = read_text_within(
        std::path::Path::new("no/such/file.json"),
        &catcheck::budget::Budget::unlimited(),
    )
    .unwrap_err();
    assert_eq!(e.kind, ErrorKind::Io);
    assert_eq!(e.file, "no/such/file.json");
    let e = resolve_theory_within(
        "no/such/file.json#X",
        &catcheck::budget::Budget::unlimited(),
    )
    .unwrap_err();
    assert_eq!(e.kind, ErrorKind::Io);
    // The basic reader alone does not know the kinds of categories of mobility, and says which
    // it knows.
    let text = r#"{"entries": [{"kind": "transition_system", "name": "T"}]}"#;
    let e = catcheck::theory::parse_str_within(
        text,
        "t.json",
        &Kinds::basic(),
        &catcheck::budget::Budget::unlimited(),
    )
    .unwrap_err();
    assert_eq!(e.kind, ErrorKind::Content);
    assert!(
        e.to_string().contains(
            "unknown kind \"transition_system\" (known: category, thin, functor, natural)"
        ),
        "{e}"
    );
}
