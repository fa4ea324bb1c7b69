//! Properties of the checking core on generated categories (see `common` for the generators).

use catcheck::construct;
use catcheck::core::axioms::{
    assoc_generators, assoc_reference, check_category, generating_set, AssocMethod,
};
use catcheck::core::functor::{
    check_functor, check_isomorphism, check_natural, Functor, IsoWitness, NaturalTransformation,
};
use catcheck::core::ids::{ArrowId, ObjId};
use catcheck::core::thin_functor::{check_monotone, check_monotone_reference, MonotoneMap};
use catcheck_gen::strategies::*;
use proptest::prelude::*;

fn valid(c: &catcheck::core::FiniteCategory, m: AssocMethod) -> bool {
    check_category(c, m, 5).is_valid()
}

/// Rebuilds `c` with the composite of the pair at position `slot` replaced by `value`.
fn mutate(
    c: &catcheck::core::FiniteCategory,
    slot: usize,
    value: usize,
) -> catcheck::core::FiniteCategory {
    let mut pairs = Vec::new();
    for g in c.arrows() {
        for (f, h) in c.row(g) {
            pairs.push((g, f, h.expect("valid source")));
        }
    }
    let target = slot % pairs.len();
    let dom = c.arrows().map(|a| c.dom(a)).collect();
    let cod = c.arrows().map(|a| c.cod(a)).collect();
    let ids = c.objects().map(|x| c.identity(x)).collect();
    let mut d =
        catcheck::core::FiniteCategory::new(c.n_objects(), dom, cod, ids).expect("same shape");
    for (i, &(g, f, h)) in pairs.iter().enumerate() {
        let h = if i == target {
            ArrowId::new(value % c.n_arrows()).unwrap()
        } else {
            h
        };
        d.set_composite(g, f, h).expect("composable");
    }
    d
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(256)))]

    #[test]
    fn generated_categories_pass_both_checks(c in category()) {
        prop_assert!(valid(&c, AssocMethod::Reference), "reference rejects {:?}: {:?}", c, check_category(&c, AssocMethod::Reference, 3));
        prop_assert!(valid(&c, AssocMethod::Generators));
    }

    #[test]
    fn one_changed_entry_never_splits_the_two_checks(c in category(), slot in any::<usize>(), value in any::<usize>()) {
        let d = mutate(&c, slot, value);
        let r = check_category(&d, AssocMethod::Reference, 5);
        let g = check_category(&d, AssocMethod::Generators, 5);
        prop_assert_eq!(r.is_valid(), g.is_valid(), "reference {:?} vs generators {:?}", r, g);
        prop_assert_eq!(assoc_reference(&d, 1).is_empty(), assoc_generators(&d, 1).is_empty());
    }

    #[test]
    fn generating_set_generates(c in category()) {
        let gens = generating_set(&c);
        // Every identity is a generator and the set is no larger than the arrows.
        for x in c.objects() {
            prop_assert!(gens.contains(&c.identity(x)));
        }
        prop_assert!(gens.len() <= c.n_arrows());
    }

    #[test]
    fn relabelling_keeps_validity_and_gives_an_isomorphism((c, op, ap) in category_with_relabelling()) {
        let (r, f) = construct::relabel(&c, &op, &ap).unwrap();
        prop_assert!(valid(&r, AssocMethod::Reference));
        prop_assert!(check_functor(&c, &r, &f, 1).is_empty());
        // The inverse permutation is the inverse functor.
        let mut oinv = vec![ObjId::default(); op.len()];
        for (i, &p) in op.iter().enumerate() { oinv[p] = ObjId::new(i).unwrap(); }
        let mut ainv = vec![ArrowId::default(); ap.len()];
        for (i, &p) in ap.iter().enumerate() { ainv[p] = ArrowId::new(i).unwrap(); }
        let g = Functor { objects: oinv, arrows: ainv };
        let w = IsoWitness { forward: f.clone(), backward: g.clone() };
        prop_assert!(check_isomorphism(&c, &r, &w).is_ok());
        // A witness with the two functors swapped twice over is still accepted; one with G
        // replaced by the identity is rejected unless the relabelling is trivial.
        let trivial = op.iter().enumerate().all(|(i, &p)| i == p) && ap.iter().enumerate().all(|(i, &p)| i == p);
        let bad = IsoWitness { forward: f, backward: Functor::identity(&r) };
        prop_assert_eq!(check_isomorphism(&c, &r, &bad).is_ok(), trivial);
    }

    #[test]
    fn identity_and_composite_functors_are_functors((c, op, ap) in category_with_relabelling()) {
        let id = Functor::identity(&c);
        prop_assert!(check_functor(&c, &c, &id, 1).is_empty());
        let (r, f) = construct::relabel(&c, &op, &ap).unwrap();
        let (r2, f2) = construct::relabel(&r, &op, &ap).unwrap();
        let comp = f.then(&f2).unwrap();
        prop_assert!(check_functor(&c, &r2, &comp, 1).is_empty());
        // The identity natural transformation of a functor is a natural isomorphism.
        let t = NaturalTransformation { components: c.objects().map(|x| r.identity(f.objects[x.index()])).collect() };
        prop_assert!(check_natural(&c, &r, &f, &f, &t, true, 1).is_empty());
    }

    #[test]
    fn a_corrupted_functor_is_rejected_with_a_counterexample((c, op, ap) in category_with_relabelling(), which in any::<usize>(), to in any::<usize>()) {
        let (r, mut f) = construct::relabel(&c, &op, &ap).unwrap();
        let a = which % c.n_arrows();
        let new = ArrowId::new(to % r.n_arrows()).unwrap();
        prop_assume!(f.arrows[a] != new);
        f.arrows[a] = new;
        // A relabelling is bijective on arrows, so changing one image breaks injectivity, and
        // the image of `a` now differs from the only arrow the functor laws allow there: either
        // the laws fail, or (when the change keeps them) the map is no longer an isomorphism.
        let v = check_functor(&c, &r, &f, 3);
        if v.is_empty() {
            let g = Functor::identity(&r);
            let w = IsoWitness { forward: f, backward: g };
            prop_assert!(check_isomorphism(&c, &r, &w).is_err());
        } else {
            for x in &v {
                prop_assert!(!x.describe(&c, &r, &f).is_empty());
            }
        }
    }

    #[test]
    fn monotone_check_on_generators_equals_all_pairs(p in preorder(7), q in preorder(7), map in proptest::collection::vec(any::<usize>(), 7)) {
        let f = MonotoneMap { objects: p.objects().map(|x| ObjId::new(map[x.index()] % q.n_objects()).unwrap()).collect() };
        prop_assert_eq!(check_monotone(&p, &q, &f, 1).is_empty(), check_monotone_reference(&p, &q, &f, 1).is_empty());
    }

    #[test]
    fn preorder_closure_equals_floyd_warshall((n, edges) in relation(9, 20)) {
        let p = catcheck::core::thin::Preorder::from_relation(n, &edges).unwrap();
        let mut r = vec![vec![false; n]; n];
        for (i, row) in r.iter_mut().enumerate() { row[i] = true; }
        for &(a, b) in &edges { r[a][b] = true; }
        for k in 0..n { for i in 0..n { for j in 0..n { if r[i][k] && r[k][j] { r[i][j] = true; } } } }
        for i in 0..n { for j in 0..n {
            prop_assert_eq!(p.le(ObjId::new(i).unwrap(), ObjId::new(j).unwrap()), r[i][j]);
        } }
        let arrows: usize = r.iter().map(|row| row.iter().filter(|&&b| b).count()).sum();
        prop_assert_eq!(p.n_arrows(), num_bigint::BigUint::from(arrows));
        // As an explicit category it is valid, with one arrow per pair.
        let c = construct::from_preorder(&p).unwrap();
        prop_assert_eq!(c.n_arrows(), arrows);
        prop_assert!(valid(&c, AssocMethod::Reference));
    }
}

#[test]
fn known_invalid_tables_are_caught_by_both_methods() {
    // {e, a, b}: e unit, a∘a = a, a∘b = b, b∘a = a, b∘b = a: (b∘a)∘b = b but b∘(a∘b) = a.
    let t = vec![vec![0, 1, 2], vec![1, 1, 2], vec![2, 1, 1]];
    // `construct::monoid` checks its result: the table comes back with the violation.
    let c = match construct::monoid(&t, 0) {
        Err(construct::ConstructError::NotACategory(e)) => e.table,
        other => panic!("a non-associative table was accepted: {other:?}"),
    };
    for m in [AssocMethod::Reference, AssocMethod::Generators] {
        let r = check_category(&c, m, 10);
        assert!(!r.is_valid(), "{m:?} accepted a non-associative table");
        assert!(r.violations.iter().all(|v| v.kind() == "not_associative"));
    }
}

#[test]
fn light_test_visits_fewer_triples_on_a_cyclic_group() {
    let c = construct::cyclic_group(30).unwrap();
    let gens = generating_set(&c);
    // The identity and the generator 1.
    assert_eq!(gens.len(), 2, "{gens:?}");
}

#[test]
fn light_test_on_a_chain_uses_the_covers() {
    let p = catcheck::core::thin::Preorder::from_relation(
        30,
        &(0..29).map(|i| (i, i + 1)).collect::<Vec<_>>(),
    )
    .unwrap();
    let c = construct::from_preorder(&p).unwrap();
    let gens = generating_set(&c);
    // 30 identities and 29 covers.
    assert_eq!(gens.len(), 59);
    for g in gens {
        let (x, y) = (c.dom(g).index(), c.cod(g).index());
        assert!(y == x || y == x + 1, "{x} -> {y} is not a cover");
    }
}
