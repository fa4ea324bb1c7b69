//! Tests of the canonical form: invariance under relabelling (proptest), completeness on known
//! non-isomorphic pairs, agreement with nauty and Traces, and the `catcheck canon` command.

use catcheck::canon::canonical_form;
use catcheck::construct::{
    cyclic_group, disjoint_union, opposite, product, product_group, transformation_monoid,
};
use catcheck::core::{Category, FiniteCategory};
use catcheck_gen::cli::last_json;
use catcheck_gen::families::all_categories;
use catcheck_gen::nauty::{category_graph, dreadnaut_available, run_dreadnaut, Engine, Mode};
use catcheck_gen::random::{random_relabel, rng};
use proptest::prelude::*;
use std::collections::HashMap;

/// A random relabelling of `c` (the generator crate's), seeded.
fn shuffle(c: &Category, seed: u64) -> Category {
    random_relabel(&mut rng(seed), c).0
}

fn form(c: &Category) -> Vec<u32> {
    let cf = canonical_form(c).expect("canonical form");
    cf.verify(c).expect("the core accepts the relabelling");
    cf.certificate
}

/// Larger categories with many automorphisms and several objects.
fn zoo() -> Vec<(&'static str, Category)> {
    let z2 = cyclic_group(2).unwrap();
    let z2_2 = product(&z2, &z2).unwrap();
    let z2_3 = product(&z2_2, &z2).unwrap();
    let z2_4 = product(&z2_3, &z2).unwrap();
    let z2_5 = product(&z2_4, &z2).unwrap();
    let s3 = transformation_monoid(3, &[vec![1, 0, 2], vec![1, 2, 0]]).unwrap();
    let full_t3 = transformation_monoid(3, &[vec![1, 0, 2], vec![1, 2, 0], vec![0, 0, 2]]).unwrap();
    vec![
        ("Z8", cyclic_group(8).unwrap()),
        ("Z2xZ4", product_group(2, 4).unwrap()),
        ("Z2^3", z2_3),
        ("Z4xZ4", product_group(4, 4).unwrap()),
        ("Z2xZ8", product_group(2, 8).unwrap()),
        ("Z2^4", z2_4),
        ("Z2^5", z2_5),
        ("S3", s3.clone()),
        ("T3", full_t3.clone()),
        ("T3op", opposite(&full_t3)),
        ("S3+S3", disjoint_union(&s3, &s3).unwrap()),
        ("S3xZ2", product(&s3, &z2).unwrap()),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// A random relabelling of any category with 5 arrows gets its source's form.
    #[test]
    fn relabelling_keeps_the_form(i in 0usize..329, seed in any::<u64>()) {
        thread_local!(static CATS: Vec<Category> = all_categories(5));
        let c = CATS.with(|v| v[i].clone());
        prop_assert_eq!(form(&shuffle(&c, seed)), form(&c));
    }

    /// The same for the larger, more symmetric categories.
    #[test]
    fn relabelling_keeps_the_form_zoo(i in 0usize..12, seed in any::<u64>()) {
        let (name, c) = zoo().swap_remove(i);
        prop_assert_eq!(form(&shuffle(&c, seed)), form(&c), "{}", name);
    }
}

#[test]
fn relabelled_enumerations_collide_only_with_their_source() {
    // Every category with 6 arrows relabelled: the forms of the copies are exactly the forms of
    // the sources, which are pairwise distinct.
    let cats = all_categories(6);
    let mut index = HashMap::new();
    for (i, c) in cats.iter().enumerate() {
        assert!(index.insert(form(c), i).is_none());
    }
    for (i, c) in cats.iter().enumerate() {
        assert_eq!(index.get(&form(&shuffle(c, i as u64))), Some(&i));
    }
}

#[test]
fn non_isomorphic_pairs_differ() {
    let z = zoo();
    let forms: Vec<Vec<u32>> = z.iter().map(|(_, c)| form(c)).collect();
    for i in 0..z.len() {
        for j in 0..i {
            assert_ne!(forms[i], forms[j], "{} vs {}", z[i].0, z[j].0);
        }
    }
}

#[test]
fn invalid_input_has_no_form() {
    let mut c = FiniteCategory::new(
        1,
        vec![catcheck::core::ObjId::new(0).unwrap(); 2],
        vec![catcheck::core::ObjId::new(0).unwrap(); 2],
        vec![catcheck::core::ArrowId::new(0).unwrap()],
    )
    .unwrap();
    c.fill_identity_composites();
    // a∘a missing: the kernel refuses the table, so it never reaches `canonical_form` (which
    // takes a checked `Category` only).
    let e = Category::new(c).expect_err("not a category");
    assert!(!e.report.violations.is_empty());
    assert!(e.to_string().starts_with("not a category"), "{e}");
}

#[test]
fn agrees_with_nauty_and_traces() {
    if let Err(why) = dreadnaut_available("dreadnaut") {
        eprintln!("skipped: {why}");
        return;
    }
    let mut cats: Vec<Category> = Vec::new();
    for n in 1..=5 {
        for c in all_categories(n) {
            cats.push(shuffle(&c, cats.len() as u64));
            cats.push(c);
        }
    }
    cats.extend(zoo().into_iter().map(|(_, c)| c));
    let ours: Vec<Vec<u32>> = cats.iter().map(form).collect();
    let graphs: Vec<_> = cats.iter().map(category_graph).collect();
    for alg in [Engine::DenseNauty, Engine::Traces] {
        let (hashes, _) =
            run_dreadnaut("dreadnaut", &graphs, alg, Mode::Canonical).expect("dreadnaut runs");
        for i in 0..cats.len() {
            for j in 0..i {
                assert_eq!(
                    ours[i] == ours[j],
                    hashes[i] == hashes[j],
                    "{alg:?} disagrees on {} and {}",
                    catcheck::theory::table::to_line(&cats[i]),
                    catcheck::theory::table::to_line(&cats[j])
                );
            }
        }
    }
}

fn run(args: &[&str]) -> (i32, String, String) {
    catcheck_gen::cli::run(env!("CARGO_BIN_EXE_catcheck"), args)
}

#[test]
fn cli_theory_entries() {
    let f = "tests/data/canon/small.json";
    let (c1, o1, e1) = run(&["canon", &format!("{f}#Z2")]);
    let (c2, o2, _) = run(&["canon", &format!("{f}#Z2_renamed")]);
    assert_eq!((c1, c2), (0, 0), "{e1}");
    assert_eq!(o1, o2);
    assert_eq!(o1.trim(), "[[0, 1], [1, 0]]");
    let (_, l, _) = run(&["canon", &format!("{f}#left_zero")]);
    let (_, r, _) = run(&["canon", &format!("{f}#right_zero")]);
    assert_ne!(l, r, "a monoid and its opposite, not isomorphic");
    let (code, out, _) = run(&["canon", &format!("{f}#left_zero"), "--json"]);
    assert_eq!(code, 0);
    let j = last_json(&out);
    assert_eq!(j["verified"], true);
    // A decimal string, as in every document (GUIDE.md, "JSON output").
    assert_eq!(j["arrows"], "3");
    // A thin category gets the form of the same category built explicitly.
    let (code, out, err) = run(&["canon", &format!("{f}#chain3"), "--json"]);
    assert_eq!(code, 0, "{err}");
    let j = last_json(&out);
    let chain = catcheck::construct::free_category(3, &[(0, 1), (1, 2)], 100).unwrap();
    let expected = canonical_form(&chain).unwrap().table_line();
    let expected: serde_json::Value = serde_json::from_str(&expected).unwrap();
    assert_eq!(j["canonical"], expected);
    // A file with several categories needs a name.
    let (code, _, err) = run(&["canon", f]);
    assert_eq!(code, 2);
    assert!(err.contains("#NAME"), "{err}");
    let (code, _, err) = run(&["canon", &format!("{f}#nope")]);
    assert_eq!(code, 2);
    assert!(err.contains("nope"), "{err}");
}

#[test]
fn cli_table_file() {
    let f = "tests/data/canon/tables.txt";
    let (code, out, _) = run(&["canon", "--format", "table", f]);
    assert_eq!(code, 1, "one line is not a category");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 6);
    assert_eq!(lines[0], lines[1]);
    assert_eq!(lines[0], lines[2]);
    assert_eq!(lines[3], lines[5]);
    assert!(lines[4].starts_with("# ") && lines[4].contains("not a category"));
    let (code, out, _) = run(&["canon", "--format", "table", &format!("{f}:6"), "--json"]);
    assert_eq!(code, 0);
    let j = last_json(&out);
    assert_eq!(j["canonical"].to_string(), "[[0,3,3],[3,1,2],[2,3,3]]");
    let (code, _, err) = run(&["canon", "--format", "table", "tests/data/canon/missing.txt"]);
    assert_eq!(code, 2);
    assert!(err.contains("missing.txt"), "{err}");
}

/// The canonical form against the search module's isomorphism test (an independent engine:
/// invariants, refinement and backtracking with witnesses re-checked by the core), on every pair
/// of categories with 4 arrows, each also against a relabelled copy of the other.
#[test]
fn agrees_with_the_isomorphism_search() {
    use catcheck::search::budget::Budget;
    use catcheck::search::iso::{isomorphism, Decision};
    let mut cats = all_categories(4);
    cats.extend(all_categories(3));
    let forms: Vec<Vec<u32>> = cats.iter().map(form).collect();
    for i in 0..cats.len() {
        for j in 0..=i {
            let other = shuffle(&cats[j], (i * 1000 + j) as u64);
            let a = isomorphism(&cats[i], &other, &Budget::unlimited()).expect("no bug");
            let iso = match a.decision {
                Decision::Yes(_) => true,
                Decision::No(_) => false,
                Decision::Undecided(s) => panic!("undecided: {s}"),
            };
            assert_eq!(iso, forms[i] == forms[j], "pair {i}, {j}");
            assert_eq!(iso, i == j);
        }
    }
}

/// The skeleton (with its equivalence witness checked by the core inside the library) against
/// a brute-force count of the isomorphism classes of objects, and skeletal (its own skeleton has
/// the same canonical form), for every category with at most 5 arrows.
#[test]
fn skeleton_agrees_with_brute_force_classes() {
    fn classes(c: &FiniteCategory) -> usize {
        let iso = |x, y| {
            c.hom(x, y).any(|f| {
                c.hom(y, x).any(|g| {
                    c.compose(g, f) == Some(c.identity(x)) && c.compose(f, g) == Some(c.identity(y))
                })
            })
        };
        let mut reps: Vec<catcheck::core::ObjId> = Vec::new();
        for x in c.objects() {
            if !reps.iter().any(|&r| iso(r, x)) {
                reps.push(x);
            }
        }
        reps.len()
    }
    for n in 1..=5 {
        for c in all_categories(n) {
            let s = catcheck::search::skeleton::skeleton(&c).expect("skeleton");
            let line = catcheck::theory::table::to_line(&c);
            assert_eq!(s.category.n_objects(), classes(&c), "{line}");
            assert_eq!(classes(&s.category), s.category.n_objects(), "{line}");
            let again = catcheck::search::skeleton::skeleton(&s.category).expect("skeleton");
            assert_eq!(form(&again.category), form(&s.category), "{line}");
        }
    }
}
