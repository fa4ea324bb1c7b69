//! `catcheck equivalence` with a candidate functor named in the file: whether it is itself an
//! equivalence (full, faithful, essentially surjective), and its witness re-checked by the core.

use catcheck::construct;
use catcheck::core::functor::{check_equivalence, Functor};
use catcheck::core::ids::{ArrowId, ObjId};
use catcheck::search::candidate::{explicit_functor_is_equivalence, CandidateError};
use catcheck_gen::strategies::*;
use proptest::prelude::*;
use std::process::Command;

fn equivalence_json(file: &str) -> (i32, serde_json::Value) {
    let out = Command::new(env!("CARGO_BIN_EXE_catcheck"))
        .args(["equivalence", "--json", file])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    let last = text.lines().last().unwrap_or("{}").to_string();
    (
        out.status.code().unwrap(),
        serde_json::from_str(&last).unwrap(),
    )
}

#[test]
fn coarse_graining_is_the_witness_for_the_gripper() {
    let (code, v) = equivalence_json("theories/gripper_s7.json");
    assert_eq!(code, 0);
    assert_eq!(v["equivalent"], true);
    assert_eq!(v["isomorphic"], false);
    assert_eq!(v["candidate"]["functor"], "P");
    assert_eq!(v["candidate"]["equivalence"], true);
    // The witness is the coarse-graining itself: adjacent pairs of areas summed.
    assert_eq!(
        v["witness"]["forward"]["objects"]["(0,0,0,0,0,0,1,7)"],
        "(0,0,0,8)"
    );
    assert_eq!(
        v["witness"]["forward"]["objects"]["(1,2,0,0,0,0,3,2)"],
        "(3,0,0,5)"
    );
}

#[test]
fn collapsing_isomorphic_objects_is_an_equivalence() {
    let (code, v) = equivalence_json("theories/iso_objects.json");
    assert_eq!(code, 0, "{v}");
    assert_eq!(v["candidate"]["functor"], "collapse");
    assert_eq!(v["candidate"]["equivalence"], true);
    assert_eq!(v["isomorphic"], false);
}

#[test]
fn a_quotient_that_identifies_arrows_is_not_faithful() {
    let (code, v) = equivalence_json("theories/free_square.json");
    assert_eq!(code, 1, "{v}");
    assert_eq!(v["candidate"]["functor"], "quotient");
    assert_eq!(v["candidate"]["equivalence"], false);
    let why = v["candidate"]["reason"].as_str().unwrap();
    assert!(
        why.contains("not faithful: gf and kh both go to diag"),
        "{why}"
    );
}

#[test]
fn not_full_and_not_essentially_surjective() {
    // The inclusion of one object into the walking arrow: faithful, full, not essentially
    // surjective. The functor from the walking arrow to the terminal category: not faithful.
    let dir = std::env::temp_dir().join(format!("catcheck-cand-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("incl.json");
    std::fs::write(
        &f,
        r#"{"entries": [
        {"kind": "category", "name": "one", "objects": ["X"], "arrows": []},
        {"kind": "category", "name": "arrow", "objects": ["X", "Y"], "arrows": [["a", "X", "Y"]]},
        {"kind": "functor", "name": "incl", "source": "one", "target": "arrow", "objects": {"X": "X"}}]}"#,
    )
    .unwrap();
    let (code, v) = equivalence_json(f.to_str().unwrap());
    assert_eq!(code, 1);
    let why = v["candidate"]["reason"].as_str().unwrap();
    assert!(
        why.contains("not essentially surjective: Y is isomorphic to no image"),
        "{why}"
    );
    // Two parallel arrows onto one: the functor that identifies them is not faithful; the one
    // from the discrete category on two objects into the walking arrow is not full.
    let g = dir.join("notfull.json");
    std::fs::write(
        &g,
        r#"{"entries": [
        {"kind": "category", "name": "two", "objects": ["X", "Y"], "arrows": []},
        {"kind": "category", "name": "arrow", "objects": ["X", "Y"], "arrows": [["a", "X", "Y"]]},
        {"kind": "functor", "name": "incl", "source": "two", "target": "arrow", "objects": {"X": "X", "Y": "Y"}}]}"#,
    )
    .unwrap();
    let (_, v) = equivalence_json(g.to_str().unwrap());
    let why = v["candidate"]["reason"].as_str().unwrap();
    assert!(
        why.contains("not full: a: FX → FY is the image of no arrow X → Y"),
        "{why}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(64)))]

    #[test]
    fn every_relabelling_is_an_equivalence_with_a_checked_witness((c, op, ap) in category_with_relabelling()) {
        let (r, f) = construct::relabel(&c, &op, &ap).unwrap();
        let w = explicit_functor_is_equivalence(&c, &r, &f).unwrap();
        prop_assert!(check_equivalence(&c, &r, &w).is_ok());
    }

    #[test]
    fn folding_a_disjoint_copy_is_not_an_equivalence(c in basic()) {
        // C + C → C, the identity on each copy: faithful and essentially surjective, but not
        // full: the two copies of an object X have no arrow between them, while 1_X between
        // their images needs a preimage.
        let u = construct::disjoint_union(&c, &c).unwrap();
        let (n, m) = (c.n_objects(), c.n_arrows());
        let f = Functor {
            objects: (0..2 * n).map(|i| ObjId::new(i % n).unwrap()).collect(),
            arrows: (0..2 * m).map(|i| ArrowId::new(i % m).unwrap()).collect(),
        };
        let why = explicit_functor_is_equivalence(&u, &c, &f).unwrap_err();
        prop_assert!(matches!(why, CandidateError::NotFull(_)), "{}", why);
        prop_assert!(why.to_string().starts_with("not full"), "{}", why);
    }
}
