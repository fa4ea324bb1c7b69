//! The checked API, from outside the crate: every public entry point of search, canon,
//! enumerate and hasse takes checked categories (`Category`, `Preorder` or `Checked`) and gives
//! the right answer on them; a table that is not a category is refused by `Category::new` with
//! its violation, so it can never reach `isomorphism`, `skeleton`, `equivalence`, ... (before,
//! `isomorphism(&c, &c, ..)` on such a table answered "not isomorphic" and `skeleton` returned
//! an error starting with "bug:").

use catcheck::canon::{canonical_form, canonical_form_with_budget, CanonError};
use catcheck::construct::{
    cyclic_group, disjoint_union, free_category, from_fn, from_preorder, monoid, opposite, product,
    product_group, relabel, transformation_monoid, ConstructError,
};
use catcheck::core::thin_functor::MonotoneMap;
use catcheck::core::{
    check_equivalence, check_functor, check_isomorphism, check_thin_equivalence,
    check_thin_isomorphism, AnyCategory, ArrowId, Category, Checked, FiniteCategory, Functor,
    ObjId, Preorder,
};
use catcheck::enumerate::{census, Census, Options};
use catcheck::hasse::covers;
use catcheck::search::candidate::{
    explicit_functor_is_equivalence, thin_functor_is_equivalence, CandidateError,
};
use catcheck::search::equivalence::{
    any_equivalence, equivalence, thin_equivalence, AnyEquivalence,
};
use catcheck::search::funcat::functor_category;
use catcheck::search::functors::{first, search, Constraints};
use catcheck::search::invariants::first_difference;
use catcheck::search::iso::{
    any_isomorphism, as_preorder, isomorphism, thin_isomorphism, AnyIso, Decision,
};
use catcheck::search::skeleton::skeleton;
use catcheck::search::thin::{monotone_maps, skeleton as thin_skeleton, ThinConstraints};
use catcheck::search::{Budget, SearchError};

fn o(i: u32) -> ObjId {
    ObjId::from_u32(i)
}

fn a(i: u32) -> ArrowId {
    ArrowId::from_u32(i)
}

/// One object, arrows `e` (identity), `x`, `y` with `x∘x = x`, `x∘y = y`, `y∘x = x`,
/// `y∘y = x`: every composite is defined and the units hold, but `(y∘x)∘y = y` while
/// `y∘(x∘y) = x`: not associative.
fn not_a_category() -> FiniteCategory {
    let mut t = FiniteCategory::new(1, vec![o(0); 3], vec![o(0); 3], vec![a(0)]).unwrap();
    t.fill_identity_composites();
    for (g, f, h) in [(1, 1, 1), (1, 2, 2), (2, 1, 1), (2, 2, 1)] {
        t.set_composite(a(g), a(f), a(h)).unwrap();
    }
    t
}

/// The chain `0 → 1 → 2` as a preorder.
fn chain3() -> Preorder {
    Preorder::from_relation(3, &[(0, 1), (1, 2)]).unwrap()
}

#[test]
fn a_table_that_is_not_a_category_never_reaches_the_search() {
    let t = not_a_category();
    // The kernel refuses it, with the violation ...
    let e = Category::new(t.clone()).expect_err("not associative");
    assert_eq!(e.report.violations[0].kind(), "not_associative");
    assert!(e.to_string().starts_with("not a category:"), "{e}");
    // ... and so does the either-kind check that `Checked` comes from ...
    let e = AnyCategory::Explicit(t.clone())
        .check()
        .expect_err("not a category");
    assert_eq!(e.report.violations[0].kind(), "not_associative");
    // ... and the constructions that take a composition from the caller.
    let table = vec![vec![0, 1, 2], vec![1, 1, 2], vec![2, 1, 1]];
    match monoid(&table, 0) {
        Err(ConstructError::NotACategory(e)) => {
            assert_eq!(e.report.violations[0].kind(), "not_associative")
        }
        other => panic!("expected NotACategory, got {other:?}"),
    }
    let r = from_fn(1, &[(0, 0); 3], &[0], |g, f| table[g][f]);
    assert!(matches!(r, Err(ConstructError::NotACategory(_))));
    // Search, isomorphism, skeleton, equivalence, canonical forms take only `Category` (a
    // `FiniteCategory` does not compile, see the compile_fail example in the search module), so
    // there is no call left to make with `t`. A valid table with the same arrows is accepted:
    let mut ok = FiniteCategory::new(1, vec![o(0); 3], vec![o(0); 3], vec![a(0)]).unwrap();
    ok.fill_identity_composites();
    for (g, f, h) in [(1, 1, 1), (1, 2, 2), (2, 1, 1), (2, 2, 2)] {
        ok.set_composite(a(g), a(f), a(h)).unwrap();
    }
    let c = Category::new(ok).expect("{e, x, y} with x, y left zeros is a monoid");
    let ans = isomorphism(&c, &c, &Budget::unlimited()).unwrap();
    assert_eq!(ans.decision.as_bool(), Some(true));
    let s = skeleton(&c).unwrap();
    assert_eq!(s.category.n_objects(), 1);
}

#[test]
fn isomorphism_of_explicit_thin_and_mixed_categories() {
    let b = Budget::unlimited();
    let (z6, z2z3, z2z2, z4) = (
        cyclic_group(6).unwrap(),
        product_group(2, 3).unwrap(),
        product_group(2, 2).unwrap(),
        cyclic_group(4).unwrap(),
    );
    let ans = isomorphism(&z6, &z2z3, &b).unwrap();
    match &ans.decision {
        Decision::Yes(w) => assert!(check_isomorphism(&z6, &z2z3, w).is_ok()),
        d => panic!("Z6 ≅ Z2×Z3: {d:?}"),
    }
    assert_eq!(
        isomorphism(&z4, &z2z2, &b).unwrap().decision.as_bool(),
        Some(false)
    );
    assert!(first_difference(&z4, &z2z2).is_some());
    // thin
    let p = chain3();
    let q = Preorder::from_relation(3, &[(2, 0), (0, 1)]).unwrap();
    match thin_isomorphism(&p, &q, &b).unwrap().decision {
        Decision::Yes((f, g)) => assert!(check_thin_isomorphism(&p, &q, &f, &g).is_ok()),
        d => panic!("two chains of 3: {d:?}"),
    }
    let v = Preorder::from_relation(3, &[(0, 1), (0, 2)]).unwrap();
    assert_eq!(
        thin_isomorphism(&p, &v, &b).unwrap().decision.as_bool(),
        Some(false)
    );
    // either kind: the chain explicitly against the chain as a preorder
    let pe = from_preorder(&p).unwrap();
    assert!(as_preorder(&pe).is_ok());
    assert!(as_preorder(&z4).is_err());
    let ans = any_isomorphism(
        &Checked::Explicit(pe.clone()),
        &Checked::Thin(q.clone()),
        &b,
    )
    .unwrap();
    assert!(matches!(ans.decision, Decision::Yes(AnyIso::Thin(..))));
    let ans = any_isomorphism(
        &Checked::Thin(p.clone()),
        &Checked::Explicit(z4.clone()),
        &b,
    )
    .unwrap();
    assert_eq!(ans.decision.as_bool(), Some(false));
    let ans =
        any_isomorphism(&Checked::Explicit(z6.clone()), &Checked::Explicit(z2z3), &b).unwrap();
    assert!(matches!(ans.decision, Decision::Yes(AnyIso::Explicit(_))));
}

#[test]
fn skeletons_and_equivalence() {
    let b = Budget::unlimited();
    // two isomorphic objects 0 ⇄ 1: the skeleton has one object and is equivalent to 1
    let ends = [(0, 0), (1, 1), (0, 1), (1, 0)];
    let c = from_fn(2, &ends, &[0, 1], |g, f| match (g, f) {
        (x, 0) | (x, 1) => x,
        (0, x) | (1, x) => x,
        (2, 3) => 1,
        (3, 2) => 0,
        _ => unreachable!(),
    })
    .unwrap();
    let s = skeleton(&c).unwrap();
    assert_eq!(s.category.n_objects(), 1);
    assert!(check_equivalence(&c, &s.category, &s.witness).is_ok());
    let one = cyclic_group(1).unwrap();
    match equivalence(&c, &one, &b).unwrap().decision {
        Decision::Yes(w) => assert!(check_equivalence(&c, &one, &w).is_ok()),
        d => panic!("C ≃ 1: {d:?}"),
    }
    assert_eq!(
        isomorphism(&c, &one, &b).unwrap().decision.as_bool(),
        Some(false)
    );
    assert_eq!(
        equivalence(&c, &cyclic_group(2).unwrap(), &b)
            .unwrap()
            .decision
            .as_bool(),
        Some(false)
    );
    // thin: a 2-cycle plus a point above is equivalent to the chain of 2
    let p = Preorder::from_relation(3, &[(0, 1), (1, 0), (1, 2)]).unwrap();
    let two = Preorder::from_relation(2, &[(0, 1)]).unwrap();
    match thin_equivalence(&p, &two, &b).unwrap().decision {
        Decision::Yes((f, g)) => assert!(check_thin_equivalence(&p, &two, &f, &g).is_ok()),
        d => panic!("{d:?}"),
    }
    let (sk, r, i) = thin_skeleton(&p).unwrap();
    assert_eq!(sk.n_objects(), 2);
    assert!(check_thin_equivalence(&p, &sk, &r, &i).is_ok());
    let ans = any_equivalence(
        &Checked::Explicit(c.clone()),
        &Checked::Thin(Preorder::from_relation(1, &[]).unwrap()),
        &b,
    )
    .unwrap();
    assert!(matches!(
        ans.decision,
        Decision::Yes(AnyEquivalence::Thin(..))
    ));
    let ans = any_equivalence(&Checked::Explicit(c), &Checked::Explicit(one), &b).unwrap();
    assert!(matches!(
        ans.decision,
        Decision::Yes(AnyEquivalence::Explicit(_))
    ));
}

#[test]
fn candidate_functors_are_checked_first() {
    let z4 = cyclic_group(4).unwrap();
    // the identity is an equivalence
    let id = Functor::identity(&z4);
    let w = explicit_functor_is_equivalence(&z4, &z4, &id).unwrap();
    assert!(check_equivalence(&z4, &z4, &w).is_ok());
    // x ↦ 2x is a functor Z4 → Z4, not faithful
    let double = Functor {
        objects: vec![o(0)],
        arrows: (0..4).map(|i| a((2 * i) % 4)).collect(),
    };
    assert!(check_functor(&z4, &z4, &double, 1).is_empty());
    assert!(matches!(
        explicit_functor_is_equivalence(&z4, &z4, &double),
        Err(CandidateError::NotFaithful(_))
    ));
    // x ↦ x + 1 is not a functor (the identity goes to 1): refused by the kernel's check
    let shift = Functor {
        objects: vec![o(0)],
        arrows: (0..4).map(|i| a((i + 1) % 4)).collect(),
    };
    let e = explicit_functor_is_equivalence(&z4, &z4, &shift).unwrap_err();
    assert!(matches!(e, CandidateError::NotAFunctor(_)), "{e}");
    assert!(!e.is_internal());
    // thin: the chain 0 → 1 → 2 onto the chain of 2 collapsing 1, 2 is not full; an
    // order-reversing map is not a functor
    let p = chain3();
    let two = Preorder::from_relation(2, &[(0, 1)]).unwrap();
    let collapse = MonotoneMap {
        objects: vec![o(0), o(1), o(1)],
    };
    assert!(matches!(
        thin_functor_is_equivalence(&p, &two, &collapse),
        Err(CandidateError::NotFull(_))
    ));
    let reverse = MonotoneMap {
        objects: vec![o(1), o(0), o(0)],
    };
    assert!(matches!(
        thin_functor_is_equivalence(&p, &two, &reverse),
        Err(CandidateError::NotAFunctor(_))
    ));
    let iso = MonotoneMap {
        objects: vec![o(0), o(1), o(2)],
    };
    let g = thin_functor_is_equivalence(&p, &p, &iso).unwrap();
    assert!(check_thin_equivalence(&p, &p, &iso, &g).is_ok());
}

#[test]
fn functor_search_returns_checked_functors() {
    let b = Budget::unlimited();
    let (z4, z6) = (cyclic_group(4).unwrap(), cyclic_group(6).unwrap());
    let mut seen = Vec::new();
    let stats = search(&z4, &z6, &Constraints::default(), &b, |f| {
        seen.push(f.clone());
        true
    })
    .unwrap();
    assert_eq!(stats.found, 2); // gcd(4, 6)
    assert!(seen
        .iter()
        .all(|f| check_functor(&z4, &z6, f, 1).is_empty()));
    let (f, _) = first(
        &z4,
        &z6,
        &Constraints {
            faithful: true,
            ..Constraints::default()
        },
        &b,
    )
    .unwrap();
    assert!(f.is_none(), "Z4 has no faithful functor into Z6");
    // a section_of constraint that is not a functor is a typed error
    let bad = Functor {
        objects: vec![o(0)],
        arrows: (0..6).map(|i| a((i + 1) % 4)).collect(),
    };
    let cons = Constraints {
        section_of: Some(bad),
        ..Constraints::default()
    };
    assert!(matches!(
        search(&z4, &z6, &cons, &b, |_| true),
        Err(SearchError::SectionNotAFunctor { .. })
    ));
    // monotone maps of the chain of 3 into itself: the monotone self-maps of a 3-chain, 10
    let p = chain3();
    let stats = monotone_maps(&p, &p, &ThinConstraints::default(), &b, |_| true).unwrap();
    assert_eq!(stats.found, 10);
    let cons = ThinConstraints {
        section_of: Some(MonotoneMap {
            objects: vec![o(2), o(1), o(0)],
        }),
        ..ThinConstraints::default()
    };
    assert!(matches!(
        monotone_maps(&p, &p, &cons, &b, |_| true),
        Err(SearchError::SectionNotAFunctor { .. })
    ));
}

#[test]
fn functor_categories_are_checked_categories() {
    let b = Budget::unlimited();
    let two = from_preorder(&Preorder::from_relation(2, &[(0, 1)]).unwrap()).unwrap();
    let fc = functor_category(&two, &two, 100, 100, &b).unwrap();
    // the 3 monotone maps and the 6 natural transformations between them
    assert_eq!(fc.category.n_objects(), 3);
    assert_eq!(fc.category.n_arrows(), 6);
    let again = Category::new(fc.category.table().clone()).expect("a category");
    assert_eq!(
        isomorphism(&fc.category, &again, &b)
            .unwrap()
            .decision
            .as_bool(),
        Some(true)
    );
}

#[test]
fn canonical_forms_of_checked_categories() {
    let (z6, z2z3, z4) = (
        cyclic_group(6).unwrap(),
        product_group(2, 3).unwrap(),
        cyclic_group(4).unwrap(),
    );
    let (f6, f23, f4) = (
        canonical_form(&z6).unwrap(),
        canonical_form(&z2z3).unwrap(),
        canonical_form(&z4).unwrap(),
    );
    assert_eq!(f6.certificate, f23.certificate);
    assert_ne!(f6.certificate, f4.certificate);
    f6.verify(&z6).unwrap();
    assert!(matches!(
        canonical_form_with_budget(&product_group(2, 8).unwrap(), 1),
        Err(CanonError::OutOfBudget { .. })
    ));
}

#[test]
fn census_hands_out_checked_categories() {
    let mut n = 0;
    let run = Census {
        options: Options {
            arrows: 3,
            objects: None,
            skeletal: false,
        },
        verify: true,
    };
    let report = census(
        &run,
        &mut |c| {
            assert_eq!(c.n_arrows(), 3);
            n += 1;
            Ok(())
        },
        &mut |_| {},
    )
    .unwrap();
    assert_eq!(n, 11);
    assert_eq!(report.stats.total(), 11);
    assert_eq!(report.verified.unwrap().distinct_forms, 11);
}

#[test]
fn constructions_are_checked() {
    let z2 = cyclic_group(2).unwrap();
    let p = product(&z2, &z2).unwrap();
    assert_eq!(p.n_arrows(), 4);
    let u = disjoint_union(&z2, &z2).unwrap();
    assert_eq!(u.n_objects(), 2);
    let op = opposite(&u);
    assert_eq!(op.n_arrows(), 4);
    let (r, f) = relabel(&p, &[0], &[3, 2, 1, 0]).unwrap();
    assert!(check_functor(&p, &r, &f, 1).is_empty());
    assert!(matches!(
        free_category(2, &[(0, 1), (1, 0)], 100),
        Err(ConstructError::Cyclic)
    ));
    let t = transformation_monoid(2, &[vec![1, 0]]).unwrap();
    assert_eq!(
        isomorphism(&t, &z2, &Budget::unlimited())
            .unwrap()
            .decision
            .as_bool(),
        Some(true)
    );
}

#[test]
fn hasse_covers_of_a_preorder() {
    let p = Preorder::from_relation(4, &[(0, 1), (1, 2), (0, 2), (2, 3), (3, 2)]).unwrap();
    let h = covers(&p);
    assert_eq!(h.n_components(), 3);
    let c = |x: u32| p.component(o(x));
    let mut pairs: Vec<(usize, usize)> = h.pairs().collect();
    pairs.sort();
    let mut want = vec![(c(0), c(1)), (c(1), c(2))];
    want.sort();
    assert_eq!(pairs, want);
}

#[test]
fn comparison_with_a_candidate_functor() {
    use catcheck::search::equivalence::{compare, CandidateMap};
    let b = Budget::unlimited();
    let z4 = Checked::Explicit(cyclic_group(4).unwrap());
    let id = Functor::identity(&cyclic_group(4).unwrap());
    let cmp = compare(&z4, &z4, Some(CandidateMap::Explicit(&id)), &b).unwrap();
    assert!(matches!(
        cmp.candidate,
        Some(Ok(AnyEquivalence::Explicit(_)))
    ));
    assert_eq!(cmp.equivalence.nodes, 0, "the candidate is the witness");
    assert_eq!(cmp.isomorphism.as_bool(), Some(true));
    // a candidate that is not a functor: the verdict says so, the search decides
    let shift = Functor {
        objects: vec![o(0)],
        arrows: (0..4).map(|i| a((i + 1) % 4)).collect(),
    };
    let cmp = compare(&z4, &z4, Some(CandidateMap::Explicit(&shift)), &b).unwrap();
    assert!(matches!(
        cmp.candidate,
        Some(Err(CandidateError::NotAFunctor(_)))
    ));
    assert_eq!(cmp.equivalence.decision.as_bool(), Some(true));
    // a thin map between explicit categories is refused as a candidate
    let m = MonotoneMap {
        objects: vec![o(0)],
    };
    let cmp = compare(&z4, &z4, Some(CandidateMap::Thin(&m)), &b).unwrap();
    assert!(matches!(
        cmp.candidate,
        Some(Err(CandidateError::NotAFunctor(_)))
    ));
    // not equivalent: not isomorphic either, without a second search
    let z2 = Checked::Explicit(cyclic_group(2).unwrap());
    let cmp = compare(&z4, &z2, None, &b).unwrap();
    assert_eq!(cmp.equivalence.decision.as_bool(), Some(false));
    assert!(cmp
        .isomorphism
        .reason()
        .starts_with("not equivalent, so not isomorphic"));
}

#[test]
fn a_thin_category_is_expanded_in_the_order_of_its_pairs_and_refused_above_the_limit() {
    use catcheck::construct::{expand, ExpandError, MAX_EXPAND_ARROWS};
    // A diamond with an isomorphic pair: 0 <= 1 ~ 2 <= 3, objects given out of order.
    let p = Preorder::from_relation(4, &[(0, 2), (2, 1), (1, 2), (1, 3)]).unwrap();
    let c = expand(&Checked::Thin(p.clone())).unwrap();
    let mut pairs = Vec::new();
    for x in p.objects() {
        for y in p.objects() {
            if p.le(x, y) {
                pairs.push((x.index(), y.index()));
            }
        }
    }
    let ends: Vec<(usize, usize)> = c
        .arrows()
        .map(|a| (c.dom(a).index(), c.cod(a).index()))
        .collect();
    assert_eq!(
        ends, pairs,
        "one arrow per pair x <= y, in the order of x then y"
    );
    // A discrete preorder of 30,000 objects: 30,000 arrows, built from the bitsets (not from
    // all 9·10^8 pairs).
    let big = Preorder::from_relation(30_000, &[]).unwrap();
    let c = expand(&Checked::Thin(big)).unwrap();
    assert_eq!(c.n_arrows(), 30_000);
    // Above the limit: refused before anything is built.
    let n = 1_500;
    let edges: Vec<(usize, usize)> = (1..n).map(|i| (i - 1, i)).collect();
    let chain = Preorder::from_relation(n, &edges).unwrap();
    match expand(&Checked::Thin(chain)) {
        Err(ExpandError::TooLarge { arrows }) => {
            assert_eq!(arrows.to_string(), "1125750");
            assert!(arrows > num_bigint::BigUint::from(MAX_EXPAND_ARROWS));
        }
        other => panic!("{other:?}"),
    }
}
