//! Functor search, isomorphism, skeletons, equivalence and functor categories, against
//! independent computations (gcd, brute force over all maps) and metamorphic properties.

use catcheck::construct::{cyclic_group, from_preorder, product_group};
use catcheck::core::thin_functor::{check_monotone_reference, MonotoneMap};
use catcheck::core::{
    check_category, check_equivalence, check_functor, check_isomorphism, ArrowId, AssocMethod,
    Category, FiniteCategory, Functor, ObjId, Preorder,
};
use catcheck::search::equivalence::{equivalence, thin_equivalence};
use catcheck::search::funcat::functor_category;
use catcheck::search::functors::{search, Constraints};
use catcheck::search::invariants::first_difference;
use catcheck::search::iso::{isomorphism, thin_isomorphism, Decision};
use catcheck::search::skeleton::skeleton;
use catcheck::search::thin::{monotone_maps, ThinConstraints};
use catcheck::search::Budget;
use catcheck_gen::families::*;
use catcheck_gen::random::*;
use proptest::prelude::*;

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

fn count(c: &Category, d: &Category, cons: &Constraints) -> u64 {
    let mut bad = 0;
    let s = search(c, d, cons, &Budget::unlimited(), |f| {
        if !check_functor(c, d, f, 1).is_empty() {
            bad += 1;
        }
        true
    });
    assert_eq!(bad, 0, "the engine produced a non-functor");
    s.unwrap().found
}

/// Every functor by brute force: all object maps and all arrow maps, checked by the core.
fn brute_force(c: &FiniteCategory, d: &FiniteCategory) -> Vec<Functor> {
    let (n, m) = (c.n_objects(), c.n_arrows());
    let (dn, dm) = (d.n_objects(), d.n_arrows());
    let mut out = Vec::new();
    let total_obj = dn.pow(n as u32);
    for oi in 0..total_obj {
        let mut k = oi;
        let objects: Vec<ObjId> = (0..n)
            .map(|_| {
                let y = k % dn;
                k /= dn;
                ObjId::new(y).unwrap()
            })
            .collect();
        let total = dm.pow(m as u32);
        for ai in 0..total {
            let mut k = ai;
            let arrows: Vec<ArrowId> = (0..m)
                .map(|_| {
                    let y = k % dm;
                    k /= dm;
                    ArrowId::new(y).unwrap()
                })
                .collect();
            let f = Functor {
                objects: objects.clone(),
                arrows,
            };
            if check_functor(c, d, &f, 1).is_empty() {
                out.push(f);
            }
        }
    }
    out
}

#[test]
fn homomorphisms_between_cyclic_groups_number_the_gcd() {
    for n in 1..=12 {
        for m in 1..=12 {
            let got = count(
                &cyclic_group(n).unwrap(),
                &cyclic_group(m).unwrap(),
                &Constraints::default(),
            );
            assert_eq!(got as usize, gcd(n, m), "Z{n} → Z{m}");
        }
    }
}

#[test]
fn homomorphisms_agree_with_brute_force_on_small_groups() {
    for (a, b) in [(2, 2), (2, 3), (3, 2), (4, 2), (1, 2)] {
        for (c, d) in [
            (product_group(a, b).unwrap(), cyclic_group(a * b).unwrap()),
            (cyclic_group(a * b).unwrap(), product_group(a, b).unwrap()),
        ] {
            let bf = brute_force(&c, &d);
            assert_eq!(count(&c, &d, &Constraints::default()), bf.len() as u64);
        }
    }
}

#[test]
fn functors_agree_with_brute_force_on_random_small_categories() {
    let mut r = rng(7);
    let mut checked = 0;
    while checked < 60 {
        let c = random_category(&mut r, 5);
        let d = random_category(&mut r, 7);
        if (d.n_arrows() as f64).powi(c.n_arrows() as i32)
            * (d.n_objects() as f64).powi(c.n_objects() as i32)
            > 2e5
        {
            continue;
        }
        let bf = brute_force(&c, &d);
        assert_eq!(count(&c, &d, &Constraints::default()) as usize, bf.len());
        // the constraints, against filters of the brute force
        let full = |f: &Functor| {
            c.objects().all(|x| {
                c.objects().all(|y| {
                    let imgs: std::collections::HashSet<ArrowId> =
                        c.hom(x, y).map(|a| f.arrows[a.index()]).collect();
                    imgs.len() == d.hom(f.objects[x.index()], f.objects[y.index()]).count()
                })
            })
        };
        let faithful = |f: &Functor| {
            c.objects().all(|x| {
                c.objects().all(|y| {
                    let imgs: std::collections::HashSet<ArrowId> =
                        c.hom(x, y).map(|a| f.arrows[a.index()]).collect();
                    imgs.len() == c.hom(x, y).count()
                })
            })
        };
        let boo = |f: &Functor| {
            let s: std::collections::HashSet<ObjId> = f.objects.iter().copied().collect();
            s.len() == d.n_objects() && c.n_objects() == d.n_objects()
        };
        type Case<'a> = (Constraints, &'a dyn Fn(&Functor) -> bool);
        let cases: [Case; 3] = [
            (
                Constraints {
                    full: true,
                    ..Default::default()
                },
                &full,
            ),
            (
                Constraints {
                    faithful: true,
                    ..Default::default()
                },
                &faithful,
            ),
            (
                Constraints {
                    bijective_on_objects: true,
                    ..Default::default()
                },
                &boo,
            ),
        ];
        for (cons, filter) in cases {
            let want = bf.iter().filter(|f| filter(f)).count();
            assert_eq!(count(&c, &d, &cons) as usize, want);
        }
        if let Some(f0) = bf.first() {
            // fixing the image of an arrow keeps exactly the functors with that image
            let a = ArrowId::new(c.n_arrows() - 1).unwrap();
            let b = f0.arrows[a.index()];
            let want = bf.iter().filter(|f| f.arrows[a.index()] == b).count();
            let cons = Constraints {
                fix_arrows: vec![(a, b)],
                ..Default::default()
            };
            assert_eq!(count(&c, &d, &cons) as usize, want);
        }
        checked += 1;
    }
}

fn brute_force_monotone(p: &catcheck::core::Preorder, q: &catcheck::core::Preorder) -> u64 {
    let (n, k) = (p.n_objects(), q.n_objects());
    let mut total = 0;
    for i in 0..k.pow(n as u32) {
        let mut x = i;
        let objects = (0..n)
            .map(|_| {
                let y = x % k;
                x /= k;
                ObjId::new(y).unwrap()
            })
            .collect();
        if check_monotone_reference(p, q, &MonotoneMap { objects }, 1).is_empty() {
            total += 1;
        }
    }
    total
}

#[test]
fn functors_between_posets_are_the_monotone_maps() {
    let mut r = rng(11);
    for _ in 0..40 {
        let n = r.gen_range(1..=5);
        let p = random_preorder(&mut r, n, 0.3);
        let k = r.gen_range(1..=5);
        let q = random_poset(&mut r, k, 0.4);
        let want = brute_force_monotone(&p, &q);
        let thin = monotone_maps(
            &p,
            &q,
            &ThinConstraints::default(),
            &Budget::unlimited(),
            |_| true,
        );
        assert_eq!(thin.unwrap().found, want, "thin path");
        // full (order-reflecting) and bijective-on-objects maps, against the explicit engine
        for (full, boo) in [(true, false), (false, true), (true, true)] {
            let tc = ThinConstraints {
                full,
                bijective_on_objects: boo,
                ..Default::default()
            };
            let t = monotone_maps(&p, &q, &tc, &Budget::unlimited(), |_| true)
                .unwrap()
                .found;
            let ec = Constraints {
                full,
                bijective_on_objects: boo,
                ..Default::default()
            };
            let (pe, qe) = (from_preorder(&p).unwrap(), from_preorder(&q).unwrap());
            assert_eq!(
                t,
                count(&pe, &qe, &ec),
                "full {full}, bijective on objects {boo}"
            );
        }
        let (pe, qe) = (from_preorder(&p).unwrap(), from_preorder(&q).unwrap());
        assert_eq!(
            count(&pe, &qe, &Constraints::default()),
            want,
            "explicit path"
        );
    }
}

use rand::Rng;

#[test]
fn sections_of_a_projection() {
    // P: Z2 × Z3 → Z3 (second projection, group hom); its sections are the homomorphisms
    // s: Z3 → Z2 × Z3 with P s = Id: exactly one (s(j) = (0, j)).
    let c = product_group(2, 3).unwrap();
    let d = cyclic_group(3).unwrap();
    let p = Functor {
        objects: vec![ObjId::new(0).unwrap()],
        arrows: (0..6).map(|a| ArrowId::new(a % 3).unwrap()).collect(),
    };
    assert!(check_functor(&c, &d, &p, 1).is_empty());
    let cons = Constraints {
        section_of: Some(p.clone()),
        ..Default::default()
    };
    let mut found = Vec::new();
    search(&d, &c, &cons, &Budget::unlimited(), |s| {
        found.push(s.clone());
        true
    })
    .unwrap();
    assert_eq!(found.len(), 1);
    let ps = found[0].then(&p).unwrap();
    assert_eq!(ps, Functor::identity(&d));
}

fn yes<W>(d: &Decision<W>) -> &W {
    match d {
        Decision::Yes(w) => w,
        Decision::No(r) => panic!("expected yes, got no: {r}"),
        Decision::Undecided(r) => panic!("expected yes, got undecided: {r}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn a_relabelled_category_is_isomorphic_to_its_source(seed in any::<u64>()) {
        let mut r = rng(seed);
        let c = random_category(&mut r, 60);
        let (d, _) = random_relabel(&mut r, &c);
        let a = isomorphism(&c, &d, &Budget::unlimited()).unwrap();
        let w = yes(&a.decision);
        prop_assert!(check_isomorphism(&c, &d, w).is_ok());
    }

    #[test]
    fn one_changed_entry_is_non_isomorphic_or_the_core_accepts(seed in any::<u64>()) {
        let mut r = rng(seed);
        let c = random_category(&mut r, 40);
        if let Some(d) = mutate(&mut r, &c) {
            match isomorphism(&c, &d, &Budget::unlimited()).unwrap().decision {
                Decision::Yes(w) => prop_assert!(check_isomorphism(&c, &d, &w).is_ok()),
                Decision::No(_) => {}
                Decision::Undecided(r) => prop_assert!(false, "undecided: {}", r),
            }
        }
    }

    #[test]
    fn a_category_is_equivalent_to_its_skeleton(seed in any::<u64>()) {
        let mut r = rng(seed);
        let c = random_category(&mut r, 40);
        let s = skeleton(&c).unwrap();
        prop_assert!(check_equivalence(&c, &s.category, &s.witness).is_ok());
        let e = equivalence(&c, &s.category, &Budget::unlimited()).unwrap();
        prop_assert!(check_equivalence(&c, &s.category, yes(&e.decision)).is_ok());
        // the skeleton is skeletal: no two of its objects are isomorphic
        let ss = skeleton(&s.category).unwrap();
        prop_assert_eq!(ss.category.n_objects(), s.category.n_objects());
    }

    #[test]
    fn an_isomorphic_copy_of_an_object_is_equivalent_not_isomorphic(seed in any::<u64>()) {
        let mut r = rng(seed);
        let c = random_category(&mut r, 30);
        let x = r.gen_range(0..c.n_objects());
        let d = add_iso_copy(&c, x);
        prop_assert!(check_category(&d, AssocMethod::Reference, 1).is_valid());
        let e = equivalence(&c, &d, &Budget::unlimited()).unwrap();
        prop_assert!(check_equivalence(&c, &d, yes(&e.decision)).is_ok());
        let i = isomorphism(&c, &d, &Budget::unlimited()).unwrap();
        prop_assert!(matches!(i.decision, Decision::No(_)));
    }

    #[test]
    fn relabelled_preorders_are_isomorphic_and_skeletons_equivalent(seed in any::<u64>()) {
        let mut r = rng(seed);
        let n = r.gen_range(1..=30);
        let p = random_preorder(&mut r, n, 0.08);
        let mut perm: Vec<usize> = (0..n).collect();
        rand::seq::SliceRandom::shuffle(perm.as_mut_slice(), &mut r);
        let edges: Vec<(usize, usize)> = p
            .generating_edges()
            .iter()
            .map(|&(a, b)| (perm[a.index()], perm[b.index()]))
            .collect();
        let q = catcheck::core::Preorder::from_relation(n, &edges).unwrap();
        let a = thin_isomorphism(&p, &q, &Budget::unlimited()).unwrap();
        let (f, g) = yes(&a.decision);
        prop_assert!(catcheck::core::check_thin_isomorphism(&p, &q, f, g).is_ok());
        let s = p.skeleton();
        let e = thin_equivalence(&p, &s, &Budget::unlimited()).unwrap();
        let (f, g) = yes(&e.decision);
        prop_assert!(catcheck::core::check_thin_equivalence(&p, &s, f, g).is_ok());
        // thin and explicit paths agree on isomorphism with a random other preorder
        let o = random_preorder(&mut r, n, 0.08);
        let thin = thin_isomorphism(&p, &o, &Budget::unlimited()).unwrap().decision.as_bool();
        let (pe, oe) = (from_preorder(&p).unwrap(), from_preorder(&o).unwrap());
        let expl = isomorphism(&pe, &oe, &Budget::unlimited()).unwrap().decision.as_bool();
        prop_assert_eq!(thin, expl);
    }
}

#[test]
fn groups_of_order_16_with_equal_element_orders_are_told_apart_by_the_search() {
    let z4z4 = product_group(4, 4).unwrap();
    let semi = z4_semidirect_z4();
    let z2q8 = z2_times_q8();
    for g in [&semi, &z2q8] {
        assert!(check_category(g, AssocMethod::Reference, 1).is_valid());
    }
    // same element-order statistics: 1 of order 1, 3 of order 2, 12 of order 4
    let orders = element_orders(&z4z4);
    assert_eq!(orders, element_orders(&semi));
    assert_eq!(orders, element_orders(&z2q8));
    assert_eq!(orders.iter().filter(|&&k| k == 4).count(), 12);
    for (a, b) in [(&z4z4, &semi), (&z4z4, &z2q8), (&semi, &z2q8)] {
        // the invariants tie ...
        assert_eq!(first_difference(a, b), None);
        // ... the search without colour refinement finds no isomorphism ...
        let cons = Constraints {
            isomorphism: true,
            bijective_on_objects: true,
            ..Default::default()
        };
        let s = search(a, b, &cons, &Budget::unlimited(), |_| true).unwrap();
        assert_eq!(s.found, 0);
        assert_eq!(s.completion, catcheck::search::Completion::Complete);
        assert!(s.nodes > 0, "the search did the work");
        // ... and the decision procedure says no
        let d = isomorphism(a, b, &Budget::unlimited()).unwrap();
        assert!(
            matches!(d.decision, Decision::No(_)),
            "{:?}",
            d.decision.reason()
        );
        // each is isomorphic to a relabelling of itself
        let mut r = rng(3);
        let (c, _) = random_relabel(&mut r, a);
        yes(&isomorphism(a, &c, &Budget::unlimited()).unwrap().decision);
    }
}

#[test]
fn an_exhausted_budget_is_undecided() {
    let z4z4 = product_group(4, 4).unwrap();
    let semi = z4_semidirect_z4();
    let cons = Constraints {
        isomorphism: true,
        bijective_on_objects: true,
        ..Default::default()
    };
    let s = search(&z4z4, &semi, &cons, &Budget::new(Some(3), None), |_| true).unwrap();
    assert_eq!(s.completion, catcheck::search::Completion::OutOfBudget);
}

#[test]
fn functor_categories() {
    // Fun(1, B) ≅ B; Fun(2, 2) has the 3 monotone maps and 6 transformations; Fun(Z2, Z2)
    // has the 2 homomorphisms, the transformations being the elements commuting.
    let two =
        from_preorder(&catcheck::core::Preorder::from_relation(2, &[(0, 1)]).unwrap()).unwrap();
    let fc = functor_category(&two, &two, 100, 100, &Budget::unlimited()).unwrap();
    assert_eq!((fc.category.n_objects(), fc.category.n_arrows()), (3, 6));
    assert!(check_category(&fc.category, AssocMethod::Reference, 1).is_valid());
    let one = cyclic_group(1).unwrap();
    let z3 = cyclic_group(3).unwrap();
    let fc = functor_category(&one, &z3, 100, 100, &Budget::unlimited()).unwrap();
    yes(&isomorphism(&fc.category, &z3, &Budget::unlimited())
        .unwrap()
        .decision);
    let z2 = cyclic_group(2).unwrap();
    let fc = functor_category(&z2, &z2, 100, 100, &Budget::unlimited()).unwrap();
    // two functors (trivial T, identity I); t: F ⇒ G is an element g with g F(a) = G(a) g,
    // which in an abelian group means F = G: two transformations T ⇒ T, two I ⇒ I
    assert_eq!(fc.category.n_objects(), 2);
    assert_eq!(fc.category.n_arrows(), 4);
    assert!(check_category(&fc.category, AssocMethod::Reference, 1).is_valid());
    // the size limit is exact
    match functor_category(&z3, &cyclic_group(6).unwrap(), 2, 100, &Budget::unlimited()) {
        Err(catcheck::search::funcat::FuncatError::TooLarge { count, .. }) => assert_eq!(count, 3),
        other => panic!("expected a refusal, got {other:?}"),
    }
}

// ---- large posets: the isomorphism test refines on the Hasse diagram, so it must not depend
// on the generating relation, and every verdict must hold up against brute force ----

/// `q` as the preorder on `n` objects generated by `edges` relabelled by `perm`, shuffled.
fn relabel_edges(r: &mut rand::rngs::StdRng, perm: &[usize], edges: &[(usize, usize)]) -> Preorder {
    let mut es: Vec<(usize, usize)> = edges.iter().map(|&(a, b)| (perm[a], perm[b])).collect();
    rand::seq::SliceRandom::shuffle(es.as_mut_slice(), r);
    Preorder::from_relation(perm.len(), &es).unwrap()
}

/// Whether `f` preserves and reflects the order on every pair (brute force, `n²` look-ups).
fn order_isomorphism_brute(p: &Preorder, q: &Preorder, f: &MonotoneMap) -> bool {
    let n = p.n_objects();
    let mut hit = vec![false; n];
    for x in p.objects() {
        if std::mem::replace(&mut hit[f.objects[x.index()].index()], true) {
            return false;
        }
    }
    p.objects().all(|x| {
        p.objects()
            .all(|y| p.le(x, y) == q.le(f.objects[x.index()], f.objects[y.index()]))
    })
}

/// A brute-force invariant, read off the order pair by pair (no Hasse diagram): the sorted
/// list over the objects of (up-set size, down-set size, the sum of the down-set sizes over
/// the up-set, the sum of the up-set sizes over the down-set). `O(n²)`.
fn brute_profile(p: &Preorder) -> Vec<(usize, usize, usize, usize)> {
    let objs: Vec<ObjId> = p.objects().collect();
    let up: Vec<usize> = objs
        .iter()
        .map(|&x| objs.iter().filter(|&&y| p.le(x, y)).count())
        .collect();
    let down: Vec<usize> = objs
        .iter()
        .map(|&x| objs.iter().filter(|&&y| p.le(y, x)).count())
        .collect();
    let mut v: Vec<(usize, usize, usize, usize)> = objs
        .iter()
        .map(|&x| {
            let above = objs
                .iter()
                .filter(|&&y| p.le(x, y))
                .map(|y| down[y.index()])
                .sum();
            let below = objs
                .iter()
                .filter(|&&y| p.le(y, x))
                .map(|y| up[y.index()])
                .sum();
            (up[x.index()], down[x.index()], above, below)
        })
        .collect();
    v.sort_unstable();
    v
}

#[test]
fn large_random_posets_under_other_generators_are_isomorphic_with_checked_witnesses() {
    use catcheck_gen::random::random_poset_with_degree as degree_poset;
    let mut r = rng(2026);
    for (n, degree, extra) in [(2000, 3.0, 2000), (2000, 1.0, 500), (1000, 3.0, usize::MAX)] {
        let p = degree_poset(&mut r, n, degree);
        let mut edges: Vec<(usize, usize)> = p
            .generating_edges()
            .iter()
            .map(|&(a, b)| (a.index(), b.index()))
            .collect();
        // redundant generators: implied pairs (all of them for `usize::MAX`), so the
        // generating relation of `q` is not the relabelled one of `p`
        let implied: Vec<(usize, usize)> = p
            .objects()
            .flat_map(|x| p.objects().map(move |y| (x, y)))
            .filter(|&(x, y)| x != y && p.le(x, y))
            .map(|(x, y)| (x.index(), y.index()))
            .collect();
        if extra == usize::MAX {
            edges = implied;
        } else {
            for _ in 0..extra {
                edges.push(implied[r.gen_range(0..implied.len())]);
            }
        }
        let mut perm: Vec<usize> = (0..n).collect();
        rand::seq::SliceRandom::shuffle(perm.as_mut_slice(), &mut r);
        let q = relabel_edges(&mut r, &perm, &edges);
        let a = thin_isomorphism(&p, &q, &Budget::unlimited()).unwrap();
        let (f, g) = yes(&a.decision);
        assert!(catcheck::core::check_thin_isomorphism(&p, &q, f, g).is_ok());
        assert!(
            order_isomorphism_brute(&p, &q, f),
            "n = {n}: witness fails brute force"
        );
        // and the other way round
        let b = thin_isomorphism(&q, &p, &Budget::unlimited()).unwrap();
        let (f, _) = yes(&b.decision);
        assert!(order_isomorphism_brute(&q, &p, f));
    }
}

#[test]
fn large_random_posets_with_one_cover_moved_are_decided_soundly() {
    use catcheck_gen::random::random_poset_with_degree as degree_poset;
    let mut r = rng(77);
    let (mut yes_count, mut no_count) = (0, 0);
    for round in 0..12 {
        let n = if round % 3 == 0 { 1000 } else { 2000 };
        let p = degree_poset(&mut r, n, if round % 2 == 0 { 3.0 } else { 1.5 });
        let mut edges: Vec<(usize, usize)> = p
            .generating_edges()
            .iter()
            .map(|&(a, b)| (a.index(), b.index()))
            .collect();
        // move one generating edge a → b to a → c with c incomparable to a (still a poset)
        let i = r.gen_range(0..edges.len());
        let a = edges[i].0;
        let ao = ObjId::from_u32(a as u32);
        let c = loop {
            let c = r.gen_range(0..n);
            let co = ObjId::from_u32(c as u32);
            if c != a && !p.le(ao, co) && !p.le(co, ao) {
                break c;
            }
        };
        edges[i] = (a, c);
        let mut perm: Vec<usize> = (0..n).collect();
        rand::seq::SliceRandom::shuffle(perm.as_mut_slice(), &mut r);
        let q = relabel_edges(&mut r, &perm, &edges);
        let ans = thin_isomorphism(&p, &q, &Budget::unlimited()).unwrap();
        match &ans.decision {
            Decision::Yes((f, g)) => {
                assert!(catcheck::core::check_thin_isomorphism(&p, &q, f, g).is_ok());
                assert!(
                    order_isomorphism_brute(&p, &q, f),
                    "round {round}: bad witness"
                );
                yes_count += 1;
            }
            Decision::No(why) => {
                // a "no" must be confirmed by an independent invariant
                assert_ne!(
                    brute_profile(&p),
                    brute_profile(&q),
                    "round {round}: catcheck says no ({why}) but brute force cannot tell them apart"
                );
                no_count += 1;
            }
            Decision::Undecided(s) => panic!("round {round}: undecided without a budget: {s}"),
        }
    }
    assert!(no_count > 0, "{yes_count} yes, {no_count} no");
}
