//! The certificate verifier on hand-written certificates: what it accepts (isomorphisms,
//! equivalences and functors, explicit and thin, in every syntax the entry reader knows), and
//! one test per way of refusing, each asserting its message.
//!
//! The kernel does not dev-depend on the library, so every fixture is written out here.

use catcheck_core::certificate::{read_entry, verify, CertError, Claim, Rejection, Side, Verified};
use catcheck_core::{AnyCategory, FunctorViolation, ThinViolation, Violation, WitnessError};
use serde_json::{json, Value};

/// Z/3 = {1, a, b = a∘a}: arrows a (0), b (1), then the implicit identity 1_* (2).
fn z3(name: &str) -> Value {
    json!({"kind": "category", "name": name, "objects": ["*"],
           "arrows": [["a", "*", "*"], {"name": "b", "dom": "*", "cod": "*"}],
           "composition": [["a", "a", "b"], ["a", "b", "1_*"], ["b", "a", "1_*"], ["b", "b", "a"]]})
}

/// Z/2 = {1, s}, written with a composition table: s (0), then 1_* (1).
fn z2(name: &str) -> Value {
    json!({"kind": "category", "name": name, "description": "Z/2", "objects": ["*"],
           "arrows": [["s", "*", "*"]], "composition_table": [["1_*"]]})
}

/// Two isomorphic objects: i: A → B, j: B → A, then 1_A (2), 1_B (3).
fn twins(name: &str) -> Value {
    json!({"kind": "category", "name": name, "objects": ["A", "B"],
           "arrows": [["i", "A", "B"], ["j", "B", "A"]],
           "composition": [["j", "i", "1_A"], ["i", "j", "1_B"]]})
}

/// The terminal category, its identity named explicitly.
fn point(name: &str) -> Value {
    json!({"kind": "category", "name": name, "objects": ["*"],
           "arrows": [{"name": "id", "dom": "*", "cod": "*"}], "identities": {"*": "id"}})
}

fn chain3(name: &str, objects: [&str; 3]) -> Value {
    let [a, b, c] = objects;
    json!({"kind": "thin", "name": name, "objects": [a, b, c], "relation": [[a, b], [b, c]]})
}

fn cert(claim: &str, left: Value, right: Value, witness: Value) -> Value {
    json!({"catcheck_certificate": 1, "claim": claim, "left": left, "right": right,
           "witness": witness})
}

/// Z/3 ≅ Z/3 by the automorphism a ↦ b (its own inverse).
fn z3_iso() -> Value {
    let swap = json!({"objects": [0], "arrows": [1, 0, 2]});
    cert(
        "isomorphism",
        z3("L"),
        z3("R"),
        json!({"forward": swap, "backward": swap}),
    )
}

/// Two isomorphic objects ≃ the point (not ≅: 4 arrows against 1).
fn twins_equivalence() -> Value {
    cert(
        "equivalence",
        twins("L"),
        point("R"),
        json!({"forward": {"objects": [0, 0], "arrows": [0, 0, 0, 0]},
               "backward": {"objects": [0], "arrows": [2]},
               "unit": [2, 1], "counit": [0]}),
    )
}

fn thin_iso() -> Value {
    cert(
        "isomorphism",
        chain3("L", ["a", "b", "c"]),
        json!({"kind": "thin", "name": "R", "objects": ["z", "y", "x"],
               "relation": [["x", "y"], ["y", "z"]]}),
        json!({"forward": {"objects": [2, 1, 0]}, "backward": {"objects": [2, 1, 0]}}),
    )
}

/// p ≅ q → r, equivalent to the chain u → v.
fn thin_equivalence() -> Value {
    cert(
        "equivalence",
        json!({"kind": "thin", "name": "L", "objects": ["p", "q", "r"],
               "relation": [["p", "q"], ["q", "p"], ["q", "r"]]}),
        json!({"kind": "thin", "name": "R", "objects": ["u", "v"], "relation": [["u", "v"]]}),
        json!({"forward": {"objects": [0, 0, 1]}, "backward": {"objects": [0, 2]}}),
    )
}

fn run(v: &Value) -> Result<Verified, CertError> {
    verify(&v.to_string())
}

fn malformed(v: &Value) -> (String, String) {
    match run(v) {
        Err(CertError::Malformed(m)) => (m.at, m.message),
        other => panic!("expected a malformed certificate, got {other:?}"),
    }
}

fn rejected(v: &Value) -> Rejection {
    match run(v) {
        Err(CertError::Rejected(r)) => r,
        other => panic!("expected a rejection, got {other:?}"),
    }
}

fn ok(v: &Value, claim: Claim, kind: &str) {
    let got = run(v).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((got.claim, got.kind), (claim, kind));
}

// ---------------------------------------------------------------- acceptance

#[test]
fn accepts_an_explicit_isomorphism() {
    ok(&z3_iso(), Claim::Isomorphism, "explicit");
}

#[test]
fn accepts_an_explicit_isomorphism_given_by_a_composition_table() {
    let id = json!({"objects": [0], "arrows": [0, 1]});
    let c = cert(
        "isomorphism",
        z2("L"),
        z2("R"),
        json!({"forward": id, "backward": id}),
    );
    ok(&c, Claim::Isomorphism, "explicit");
}

#[test]
fn accepts_an_explicit_equivalence() {
    ok(&twins_equivalence(), Claim::Equivalence, "explicit");
}

#[test]
fn accepts_an_explicit_functor() {
    // Z/3 → the point; `point` names its identity "id" under "identities".
    let c = cert(
        "functor",
        z3("L"),
        point("R"),
        json!({"forward": {"objects": [0], "arrows": [0, 0, 0]}}),
    );
    ok(&c, Claim::Functor, "explicit");
}

#[test]
fn accepts_a_thin_isomorphism() {
    ok(&thin_iso(), Claim::Isomorphism, "thin");
}

#[test]
fn accepts_a_thin_equivalence() {
    ok(&thin_equivalence(), Claim::Equivalence, "thin");
}

#[test]
fn accepts_a_thin_functor() {
    let c = cert(
        "functor",
        chain3("L", ["a", "b", "c"]),
        json!({"kind": "thin", "name": "R", "objects": ["u", "v"], "relation": [["u", "v"]],
               "description": "the chain of two"}),
        json!({"forward": {"objects": [0, 0, 1]}}),
    );
    ok(&c, Claim::Functor, "thin");
    // a thin entry without a relation is discrete
    let discrete = json!({"kind": "thin", "name": "D", "objects": ["x"]});
    let (_, d) = read_entry(&discrete).unwrap();
    assert_eq!(d.n_objects(), 1);
}

// ---------------------------------------------------------------- the entry reader

#[test]
fn reader_appends_implicit_identities_and_fills_unit_composites() {
    let (name, c) = read_entry(&z3("C")).unwrap();
    assert_eq!(name, "C");
    let AnyCategory::Explicit(t) = c else {
        panic!("an explicit category")
    };
    assert_eq!((t.n_objects(), t.n_arrows()), (1, 3));
    let ids: Vec<String> = t.arrows().map(|a| t.arrow_name(a).into_owned()).collect();
    assert_eq!(ids, ["a", "b", "1_*"]);
    let one = t.identity(t.objects().next().unwrap());
    assert_eq!(one.index(), 2);
    for a in t.arrows() {
        assert_eq!(t.compose(one, a), Some(a));
        assert_eq!(t.compose(a, one), Some(a));
    }
    assert!(AnyCategory::Explicit(t).check().is_ok());
}

#[test]
fn reader_refuses_an_implicit_identity_name_that_is_taken() {
    let e = json!({"kind": "category", "name": "C", "objects": ["X"],
                   "arrows": [["1_X", "X", "X"]]});
    let err = read_entry(&e).unwrap_err().to_string();
    assert!(
        err.contains(
            "(root): object \"X\" has no identity given, and the implicit name \"1_X\" is taken"
        ),
        "{err}"
    );
}

#[test]
fn reader_names_the_path_of_every_problem() {
    let cases = [
        (json!({"kind": "category", "name": "C", "objects": ["A"], "arrows": [["f", "A", "Q"]]}),
         "arrows[0][2]: unknown object \"Q\""),
        (json!({"kind": "category", "name": "C", "objects": ["A"], "arrows": [["f", "A"]]}),
         "arrows[0]: expected an arrow: {\"name\", \"dom\", \"cod\"} or [name, dom, cod], found an array of 2 elements"),
        (json!({"kind": "category", "name": "C", "objects": ["A"],
                "arrows": [{"name": "f", "dom": "A", "cod": "A", "codomain": "A"}]}),
         "arrows[0].codomain: unknown key \"codomain\""),
        (json!({"kind": "category", "name": "C", "objects": ["A", "A"], "arrows": []}),
         "objects[1]: duplicate object name \"A\""),
        (json!({"kind": "category", "name": "C", "objects": ["A"],
                "arrows": [["f", "A", "A"], ["f", "A", "A"]]}),
         "arrows[1]: duplicate arrow name \"f\""),
        (json!({"kind": "category", "name": "C", "objects": ["A"], "arrows": [],
                "identities": {"B": "1_A"}}),
         "identities.B: unknown object \"B\""),
        (json!({"kind": "category", "name": "C", "objects": ["A"], "arrows": [["f", "A", "A"]],
                "composition": [["f", "f", "g"]]}),
         "composition[0][2]: unknown arrow \"g\""),
        (json!({"kind": "category", "name": "C", "objects": ["A"], "arrows": [["f", "A", "A"]],
                "composition": [["f", "f"]]}),
         "composition[0]: expected a triple [g, f, h] meaning g∘f = h"),
        (json!({"kind": "category", "name": "C", "objects": ["A"], "arrows": [["f", "A", "A"]],
                "composition": [["f", "f", "f"], ["f", "f", "1_A"]]}),
         "composition[1]: composite f∘f given twice: first f, now 1_A"),
        (json!({"kind": "category", "name": "C", "objects": ["A", "B"],
                "arrows": [["f", "A", "B"]], "composition": [["f", "f", "f"]]}),
         "composition[0]: composite f∘f given, but f ends where f does not start"),
        (json!({"kind": "category", "name": "C", "objects": ["A"], "arrows": [["f", "A", "A"]],
                "composition": [], "composition_table": [[null]]}),
         "(root): give \"composition\" or \"composition_table\", not both"),
        (json!({"kind": "category", "name": "C", "objects": ["A"], "arrows": [["f", "A", "A"]],
                "composition_table": [[null], [null]]}),
         "composition_table: expected 1 rows (one per listed arrow, in order), found 2"),
        (json!({"kind": "category", "name": "C", "objects": ["A"], "arrows": [["f", "A", "A"]],
                "composition_table": [[3]]}),
         "composition_table[0][0]: expected a string, found the number 3"),
        (json!({"kind": "category", "name": "C", "objects": ["A"]}),
         "(root): missing key \"arrows\""),
        (json!({"kind": "category", "name": 7, "objects": [], "arrows": []}),
         "name: expected a string, found the number 7"),
        (json!({"kind": "category", "name": "C", "description": 1, "objects": [], "arrows": []}),
         "description: expected a string, found the number 1"),
        (json!({"kind": "functor", "name": "F", "source": "C", "target": "D"}),
         "kind: a certificate holds only \"category\" and \"thin\" entries, found \"functor\""),
        (json!({"kind": "thin", "name": "P", "objects": ["a"], "relation": [["a"]]}),
         "relation[0]: expected a pair [x, y] meaning x → y, found an array of 1 elements"),
        (json!({"kind": "thin", "name": "P", "objects": ["a"], "relation": [["a", "b"]]}),
         "relation[0][1]: unknown object \"b\""),
        (json!({"kind": "thin", "name": "P", "objects": ["a"], "arrows": []}),
         "arrows: unknown key \"arrows\" (allowed here: kind, name, description, objects, relation)"),
    ];
    for (entry, want) in cases {
        let got = read_entry(&entry).unwrap_err();
        assert!(
            matches!(got, CertError::Malformed(_)),
            "{entry}: not malformed: {got:?}"
        );
        let got = got.to_string();
        assert_eq!(
            got.strip_prefix("not a valid certificate: ")
                .map(|s| s.starts_with(want)),
            Some(true),
            "{entry}: {got}"
        );
    }
}

#[test]
fn paths_inside_a_certificate_start_at_its_key() {
    let mut c = z3_iso();
    c["left"]["arrows"][1]["dom"] = json!("nowhere");
    assert_eq!(
        malformed(&c),
        (
            "left.arrows[1].dom".to_string(),
            "unknown object \"nowhere\"".to_string()
        )
    );
    let mut c = z3_iso();
    c["right"]["objects"] = json!("*");
    assert_eq!(
        malformed(&c),
        (
            "right.objects".to_string(),
            "expected an array, found the string \"*\"".to_string()
        )
    );
}

// ---------------------------------------------------------------- rejection paths

#[test]
fn rejects_an_unknown_key() {
    let mut c = z3_iso();
    c["extra"] = json!(1);
    let (at, message) = malformed(&c);
    assert_eq!(at, "extra");
    assert_eq!(
        message,
        "unknown key \"extra\" (allowed here: catcheck_certificate, claim, left, right, witness)"
    );
    let mut c = z3_iso();
    c["witness"]["forward"]["morphisms"] = json!([]);
    assert_eq!(
        malformed(&c),
        (
            "witness.forward.morphisms".to_string(),
            "unknown key \"morphisms\" (allowed here: objects, arrows)".to_string()
        )
    );
    // An isomorphism has no unit; between thin categories no equivalence has one either.
    let mut c = z3_iso();
    c["witness"]["unit"] = json!([]);
    assert_eq!(malformed(&c).0, "witness.unit");
    let mut c = thin_equivalence();
    c["witness"]["unit"] = json!([0, 0, 0]);
    assert_eq!(
        malformed(&c),
        (
            "witness.unit".to_string(),
            "unknown key \"unit\" (allowed here: forward, backward)".to_string()
        )
    );
}

#[test]
fn rejects_a_bad_version() {
    for v in [json!(2), json!("1"), json!(1.0)] {
        let mut c = z3_iso();
        c["catcheck_certificate"] = v.clone();
        let (at, message) = malformed(&c);
        assert_eq!(at, "catcheck_certificate");
        assert!(
            message.starts_with("expected version 1, found"),
            "{v}: {message}"
        );
    }
    let mut c = z3_iso();
    c.as_object_mut().unwrap().remove("catcheck_certificate");
    assert_eq!(
        malformed(&c),
        (
            "(root)".to_string(),
            "missing key \"catcheck_certificate\"".to_string()
        )
    );
}

#[test]
fn rejects_an_unknown_claim() {
    let mut c = z3_iso();
    c["claim"] = json!("homotopy");
    assert_eq!(
        malformed(&c),
        (
            "claim".to_string(),
            "expected the claim \"isomorphism\", \"equivalence\" or \"functor\", found the string \"homotopy\"".to_string()
        )
    );
}

#[test]
fn rejects_a_missing_witness_part() {
    let mut c = z3_iso();
    c["witness"].as_object_mut().unwrap().remove("backward");
    assert_eq!(
        malformed(&c),
        (
            "witness".to_string(),
            "missing key \"backward\"".to_string()
        )
    );
    let mut c = twins_equivalence();
    c["witness"].as_object_mut().unwrap().remove("counit");
    assert_eq!(malformed(&c).1, "missing key \"counit\"");
    let mut c = z3_iso();
    c["witness"]["forward"]
        .as_object_mut()
        .unwrap()
        .remove("arrows");
    assert_eq!(
        malformed(&c),
        (
            "witness.forward".to_string(),
            "missing key \"arrows\"".to_string()
        )
    );
    let mut c = z3_iso();
    c.as_object_mut().unwrap().remove("witness");
    assert_eq!(malformed(&c).1, "missing key \"witness\"");
}

#[test]
fn rejects_an_index_out_of_range() {
    let mut c = z3_iso();
    c["witness"]["forward"]["arrows"][0] = json!(99);
    let r = rejected(&c);
    assert!(
        matches!(
            &r,
            Rejection::Witness(WitnessError::Functor {
                which: "forward",
                violation: FunctorViolation::ArrowOutOfRange { image: 99, .. },
                ..
            })
        ),
        "{r:?}"
    );
    assert_eq!(
        r.to_string(),
        "the forward functor is not a functor: arrow a is sent to 99, which is not an arrow of the target (3 arrows)"
    );
    let mut c = thin_iso();
    c["witness"]["backward"]["objects"][2] = json!(3);
    let r = rejected(&c);
    assert_eq!(
        r,
        Rejection::ThinWitness(ThinViolation::OutOfRange {
            object: catcheck_core::ObjId::from_u32(2),
            image: 3
        })
    );
    assert_eq!(
        r.to_string(),
        "the witness is refused: object o2 is sent to 3, which is not an object of the target"
    );
    // A wrong length is refused the same way.
    let mut c = twins_equivalence();
    c["witness"]["unit"] = json!([2]);
    assert_eq!(
        rejected(&c).to_string(),
        "the unit is not a natural isomorphism: 1 components given, expected 2 (one per object)"
    );
}

#[test]
fn rejects_a_non_integer_index() {
    for (bad, found) in [
        (json!(-1), "the number -1"),
        (json!(1.5), "the number 1.5"),
        (json!("0"), "the string \"0\""),
        (json!(null), "null"),
        (json!(4294967295u64), "the number 4294967295"),
    ] {
        let mut c = z3_iso();
        c["witness"]["backward"]["arrows"][1] = bad;
        assert_eq!(
            malformed(&c),
            (
                "witness.backward.arrows[1]".to_string(),
                format!("expected a non-negative integer index, found {found}")
            )
        );
    }
    let mut c = twins_equivalence();
    c["witness"]["counit"] = json!({"*": 0});
    assert_eq!(
        malformed(&c),
        (
            "witness.counit".to_string(),
            "expected an array, found an object with 1 keys".to_string()
        )
    );
}

#[test]
fn rejects_an_invalid_category() {
    // Z/3 with b∘b left out: a hole in the table.
    let mut c = z3_iso();
    c["right"]["composition"].as_array_mut().unwrap().pop();
    let r = rejected(&c);
    let Rejection::NotACategory { side, error } = &r else {
        panic!("{r:?}")
    };
    assert_eq!(*side, Side::Right);
    assert!(matches!(
        error.report.violations[0],
        Violation::MissingComposite { .. }
    ));
    assert_eq!(
        r.to_string(),
        "right is not a category: composite b∘b is missing (b: * → * then b: * → *)"
    );
    // A composite that contradicts a unit law: 1∘a = b.
    let mut c = z3_iso();
    c["left"]["composition"]
        .as_array_mut()
        .unwrap()
        .push(json!(["1_*", "a", "b"]));
    let r = rejected(&c);
    assert_eq!(
        r.to_string(),
        "left is not a category: left unit law fails: 1_*∘a = b, expected a"
    );
    // A composite in the wrong hom-set.
    let mut c = twins_equivalence();
    c["left"]["composition"][0] = json!(["j", "i", "i"]);
    let r = rejected(&c);
    assert!(
        r.to_string()
            .starts_with("left is not a category: composite j∘i = i lands in the wrong hom-set"),
        "{r}"
    );
}

#[test]
fn rejects_a_non_associative_category() {
    // a∘a = b, a∘b = a, b∘a = b, b∘b = b: (a∘a)∘a = b∘a = b, but a∘(a∘a) = a∘b = a.
    let mut c = z3_iso();
    c["left"]["composition"] = json!([
        ["a", "a", "b"],
        ["a", "b", "a"],
        ["b", "a", "b"],
        ["b", "b", "b"]
    ]);
    let r = rejected(&c);
    let Rejection::NotACategory { side, error } = &r else {
        panic!("{r:?}")
    };
    assert_eq!(*side, Side::Left);
    assert_eq!(error.report.violations[0].kind(), "not_associative");
    assert!(
        r.to_string()
            .starts_with("left is not a category: not associative"),
        "{r}"
    );
}

#[test]
fn rejects_a_wrong_witness() {
    // Explicit isomorphism: a ↦ a, b ↦ a is not a functor (b = a∘a should go to a∘a = b).
    let mut c = z3_iso();
    c["witness"]["forward"]["arrows"] = json!([0, 0, 2]);
    let r = rejected(&c);
    assert!(
        matches!(
            &r,
            Rejection::Witness(WitnessError::Functor {
                violation: FunctorViolation::Composition { .. },
                ..
            })
        ),
        "{r:?}"
    );
    // Functors that are not inverse: G∘F is not the identity.
    let mut c = z3_iso();
    c["witness"]["backward"]["arrows"] = json!([0, 1, 2]);
    assert_eq!(
        rejected(&c).to_string(),
        "G∘F is not the identity: arrow a goes to b"
    );
    // Explicit equivalence: a unit component that is not natural / not typed.
    let mut c = twins_equivalence();
    c["witness"]["unit"] = json!([2, 3]);
    assert_eq!(
        rejected(&c).to_string(),
        "the unit is not a natural isomorphism: component at B is 1_B: B → B, expected an arrow B → A"
    );
    // Explicit functor claim.
    let c = cert(
        "functor",
        point("L"),
        z3("R"),
        json!({"forward": {"objects": [0], "arrows": [0]}}),
    );
    let r = rejected(&c);
    assert!(
        matches!(
            r,
            Rejection::NotAFunctor {
                violation: FunctorViolation::Identity { .. },
                ..
            }
        ),
        "{r:?}"
    );
    assert_eq!(
        r.to_string(),
        "not a functor: F sends the identity id of * to a, but the identity of F(*) = * is 1_*"
    );
    // Thin isomorphism: not monotone.
    let mut c = thin_iso();
    c["witness"]["forward"]["objects"] = json!([0, 1, 2]);
    assert!(matches!(
        rejected(&c),
        Rejection::ThinWitness(ThinViolation::NotMonotone { .. })
    ));
    // Thin equivalence whose backward map misses r up to isomorphism.
    let mut c = thin_equivalence();
    c["witness"]["backward"]["objects"] = json!([0, 1]);
    assert_eq!(
        rejected(&c).to_string(),
        "the witness is refused: no component at o2: the first image does not reach the second"
    );
    // Thin isomorphism claimed for an equivalence that is not one.
    let mut c = thin_equivalence();
    c["claim"] = json!("isomorphism");
    assert!(matches!(
        rejected(&c),
        Rejection::ThinWitness(ThinViolation::NotIdentity { .. })
    ));
    // Thin functor claim.
    let c = cert(
        "functor",
        chain3("L", ["a", "b", "c"]),
        chain3("R", ["x", "y", "z"]),
        json!({"forward": {"objects": [2, 1, 0]}}),
    );
    assert_eq!(
        rejected(&c).to_string(),
        "not a functor: arrow a → b is sent to z → y, which is not an arrow of the target"
    );
}

#[test]
fn rejects_mixed_kinds() {
    let mut c = z3_iso();
    c["right"] = chain3("R", ["x", "y", "z"]);
    assert_eq!(
        malformed(&c),
        (
            "(root)".to_string(),
            "left and right must both be explicit (\"category\") or both thin, found explicit and thin"
                .to_string()
        )
    );
}

#[test]
fn rejects_malformed_json() {
    for text in ["{ not json", "", "[1, 2", "{\"catcheck_certificate\": 1,}"] {
        match verify(text) {
            Err(CertError::Malformed(m)) => {
                assert!(m.at.starts_with("line "), "{text}: {m}");
                assert!(m.message.starts_with("malformed JSON: "), "{text}: {m}");
            }
            other => panic!("{text}: {other:?}"),
        }
    }
    assert_eq!(
        verify("[]").unwrap_err().to_string(),
        "not a valid certificate: (root): expected an object, found an array of 0 elements"
    );
}

#[test]
fn rejects_two_entries_with_one_name() {
    let c = cert(
        "isomorphism",
        z3("C"),
        z3("C"),
        json!({"forward": {"objects": [0], "arrows": [0, 1, 2]},
               "backward": {"objects": [0], "arrows": [0, 1, 2]}}),
    );
    assert_eq!(
        malformed(&c),
        (
            "right.name".to_string(),
            "duplicate entry name \"C\" (left has it too)".to_string()
        )
    );
}

#[test]
fn errors_are_std_errors_with_sources() {
    let mut c = z3_iso();
    c["witness"]["forward"]["arrows"][0] = json!(99);
    let e = run(&c).unwrap_err();
    let source = std::error::Error::source(&e).expect("the rejection");
    let inner = source.source().expect("the witness error");
    assert!(inner.source().is_some(), "the functor violation");
    assert!(e.to_string().starts_with("certificate rejected: "));
}

// ---------------------------------------------------------------- untrusted input never panics

/// Every value of `v`, with a way to reach it: the paths of all nodes.
fn paths(v: &Value, at: &mut Vec<Value>, out: &mut Vec<Vec<Value>>) {
    out.push(at.clone());
    match v {
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                at.push(json!(i));
                paths(x, at, out);
                at.pop();
            }
        }
        Value::Object(o) => {
            for (k, x) in o {
                at.push(json!(k));
                paths(x, at, out);
                at.pop();
            }
        }
        _ => {}
    }
}

fn node_mut<'a>(v: &'a mut Value, path: &[Value]) -> &'a mut Value {
    path.iter().fold(v, |v, k| match k {
        Value::String(k) => &mut v[k.as_str()],
        k => &mut v[k.as_u64().unwrap() as usize],
    })
}

#[test]
fn every_one_value_replacement_is_answered_without_a_panic() {
    let replacements = [
        json!(null),
        json!(0),
        json!(1),
        json!(2),
        json!(99),
        json!(-1),
        json!(4294967294u64),
        json!("*"),
        json!("1_*"),
        json!([]),
        json!({}),
        json!(["a", "a", "a"]),
    ];
    let mut answered = [0usize; 3];
    for good in [
        z3_iso(),
        twins_equivalence(),
        thin_iso(),
        thin_equivalence(),
    ] {
        let mut all = Vec::new();
        paths(&good, &mut Vec::new(), &mut all);
        for path in all.iter().filter(|p| !p.is_empty()) {
            for r in &replacements {
                let mut v = good.clone();
                *node_mut(&mut v, path) = r.clone();
                let slot = match run(&v) {
                    Ok(_) => 0,
                    Err(CertError::Malformed(_)) => 1,
                    Err(CertError::Rejected(_)) => 2,
                    Err(e) => panic!("{e}"),
                };
                answered[slot] += 1;
            }
        }
        // Truncations of the text are malformed JSON, never a panic or an acceptance.
        let text = good.to_string();
        for cut in (0..text.len()).filter(|&i| text.is_char_boundary(i)) {
            assert!(matches!(verify(&text[..cut]), Err(CertError::Malformed(_))));
        }
    }
    // All three outcomes occur, so the loop exercised the checks, not only the reader.
    assert!(answered.iter().all(|&n| n > 0), "{answered:?}");
}

#[test]
fn a_path_through_an_empty_or_dotted_key_still_names_a_place() {
    // Found by the `certificate` fuzz target: an unknown empty key gave an empty path.
    let mut c = z3_iso();
    c[""] = json!([1]);
    let (at, message) = malformed(&c);
    assert_eq!(at, "[\"\"]");
    assert!(message.starts_with("unknown key \"\""), "{message}");
    let mut c = z3_iso();
    c["a.b"] = json!(1);
    assert_eq!(malformed(&c).0, "[\"a.b\"]");
    let mut c = z3_iso();
    c["witness"]["forward"][""] = json!(1);
    assert_eq!(malformed(&c).0, "witness.forward[\"\"]");
    // A duplicate empty key, refused while reading.
    let text = r#"{"": 1, "": 2}"#;
    match verify(text) {
        Err(CertError::Malformed(m)) => assert_eq!(m.at, "[\"\"]"),
        other => panic!("expected a malformed certificate, got {other:?}"),
    }
}
