//! Comma categories, slices, categories of cones and Kan extensions against what is
//! known of them and against brute force written here: the comma of two identities is the
//! arrow category, a slice of a poset is a down-set, the limit is the terminal object of the
//! category of cones (the colimit the initial cocone), Lan along an identity or a fully faithful
//! functor gives back `F` up to isomorphism, Lan along `A → 1` is the colimit of `F`, and the
//! universal property of `η` counted over every functor `G` and every transformation
//! `α: F ⇒ G∘K` on tiny categories. Corrupted constructions and witnesses are rejected by the
//! kernel.

use catcheck::construct;
use catcheck::core::functor::{
    check_functor, check_natural, inverse, Functor, NaturalTransformation,
};
use catcheck::core::universal::check_limit;
use catcheck::core::{ArrowId, Category, FiniteCategory, ObjId};
use catcheck::search::functors::{search, Constraints};
use catcheck::search::Budget;
use catcheck::universal::comma::{
    comma, cones, coslice, slice, terminal_category, ConstructionError, MAX_ARROWS,
};
use catcheck::universal::explicit::{explicit_limit, LimitAnswer};
use catcheck::universal::kan::{kan_extension, KanAnswer, KanExtension};
use catcheck::universal::{shapes, Side};
use catcheck_gen::strategies::*;
use proptest::prelude::*;

fn o(i: usize) -> ObjId {
    ObjId::from_u32(i as u32)
}

fn ar(i: usize) -> ArrowId {
    ArrowId::from_u32(i as u32)
}

/// A category from names: objects, arrows `(name, dom, cod)` and the composites
/// `(g, f, g∘f)` of non-identities, checked by the kernel.
fn cat(objects: &[&str], arrows: &[(&str, &str, &str)], comp: &[(&str, &str, &str)]) -> Category {
    let n = objects.len();
    let ob = |s: &str| o(objects.iter().position(|&x| x == s).unwrap());
    let mut dom: Vec<ObjId> = (0..n).map(o).collect();
    let mut cod = dom.clone();
    let mut names: Vec<String> = objects.iter().map(|x| format!("1_{x}")).collect();
    for &(name, d, c) in arrows {
        dom.push(ob(d));
        cod.push(ob(c));
        names.push(name.into());
    }
    let mut t = FiniteCategory::new(n, dom, cod, (0..n).map(ar).collect()).unwrap();
    t.fill_identity_composites();
    let a = |s: &str| ar(names.iter().position(|x| x == s).unwrap());
    for &(g, f, h) in comp {
        t.set_composite(a(g), a(f), a(h)).unwrap();
    }
    t.set_names(
        Some(objects.iter().map(|s| s.to_string()).collect()),
        Some(names.clone()),
    )
    .unwrap();
    Category::new(t).unwrap()
}

/// The functors `a → b`, at most `cap` of them.
fn functors(a: &Category, b: &Category, cap: usize) -> Vec<Functor> {
    let mut out = Vec::new();
    search(a, b, &Constraints::default(), &Budget::unlimited(), |f| {
        out.push(f.clone());
        out.len() < cap
    })
    .unwrap();
    out
}

/// The full subcategory of `c` on `keep`, and its inclusion.
fn full_sub(c: &Category, keep: &[ObjId]) -> (Category, Functor) {
    let pos = |x: ObjId| keep.iter().position(|&y| y == x);
    let arrows: Vec<ArrowId> = c
        .arrows()
        .filter(|&a| pos(c.dom(a)).is_some() && pos(c.cod(a)).is_some())
        .collect();
    let idx = |a: ArrowId| ar(arrows.iter().position(|&b| b == a).unwrap());
    let mut t = FiniteCategory::new(
        keep.len(),
        arrows.iter().map(|&a| o(pos(c.dom(a)).unwrap())).collect(),
        arrows.iter().map(|&a| o(pos(c.cod(a)).unwrap())).collect(),
        keep.iter().map(|&x| idx(c.identity(x))).collect(),
    )
    .unwrap();
    for &g in &arrows {
        for &f in &arrows {
            if c.cod(f) == c.dom(g) {
                t.set_composite(idx(g), idx(f), idx(c.compose(g, f).unwrap()))
                    .unwrap();
            }
        }
    }
    let sub = Category::new(t).unwrap();
    let incl = Functor {
        objects: keep.to_vec(),
        arrows,
    };
    assert!(check_functor(sub.table(), c.table(), &incl, 1).is_empty());
    (sub, incl)
}

/// `x` and `y` are isomorphic in `c`.
fn iso(c: &FiniteCategory, x: ObjId, y: ObjId) -> bool {
    c.hom(x, y).any(|a| inverse(c, a).is_some())
}

/// Every family of arrows `t_x: f x → g x` (the product of the hom-sets), kept when natural.
fn transformations(
    src: &FiniteCategory,
    dst: &FiniteCategory,
    f: &Functor,
    g: &Functor,
) -> Vec<NaturalTransformation> {
    let mut partial: Vec<Vec<ArrowId>> = vec![Vec::new()];
    for x in src.objects() {
        let hom: Vec<ArrowId> = dst
            .hom(f.objects[x.index()], g.objects[x.index()])
            .collect();
        partial = partial
            .into_iter()
            .flat_map(|p| {
                hom.iter().map(move |&h| {
                    let mut q = p.clone();
                    q.push(h);
                    q
                })
            })
            .collect();
    }
    partial
        .into_iter()
        .map(|components| NaturalTransformation { components })
        .filter(|t| check_natural(src, dst, f, g, t, false, 1).is_empty())
        .collect()
}

fn lan(a: &Category, b: &Category, c: &Category, k: &Functor, f: &Functor) -> KanAnswer {
    kan_extension(a, b, c, k, f, Side::Colimit, MAX_ARROWS, &bounded()).unwrap()
}

/// The right extension, with no budget (the fixed examples are small).
fn ran(a: &Category, b: &Category, c: &Category, k: &Functor, f: &Functor) -> KanAnswer {
    kan_extension(a, b, c, k, f, Side::Limit, MAX_ARROWS, &Budget::unlimited()).unwrap()
}

/// The budget of the generated cases: one whose cocones are too many to list quickly is
/// undecided and rejected (skipped), never passed.
fn bounded() -> Budget {
    Budget::new(Some(300_000), None)
}

fn tiny() -> impl Strategy<Value = Category> {
    category().prop_filter("tiny", |c| c.n_arrows() <= 6)
}

fn small() -> impl Strategy<Value = Category> {
    category().prop_filter("small", |c| c.n_arrows() <= 12)
}

fn side() -> impl Strategy<Value = Side> {
    prop_oneof![Just(Side::Limit), Just(Side::Colimit)]
}

/// The universal property of `η: F ⇒ L∘K` (`ε: R∘K ⇒ F`), counted: for every functor
/// `G: B → C` and every natural `α: F ⇒ G∘K` (`α: G∘K ⇒ F`) exactly one natural `σ: L ⇒ G`
/// (`σ: G ⇒ R`) with `σ_{K a} ∘ η_a = α_a` (`ε_a ∘ σ_{K a} = α_a`).
fn universal_by_brute_force(
    a: &Category,
    b: &Category,
    c: &Category,
    k: &Functor,
    f: &Functor,
    side: Side,
    ext: &KanExtension,
) -> Result<(), TestCaseError> {
    let (at, bt, ct) = (a.table(), b.table(), c.table());
    let l = &ext.functor;
    for g in functors(b, c, 200) {
        let gk = k.then(&g).unwrap();
        let alphas = match side {
            Side::Colimit => transformations(at, ct, f, &gk),
            Side::Limit => transformations(at, ct, &gk, f),
        };
        let sigmas = match side {
            Side::Colimit => transformations(bt, ct, l, &g),
            Side::Limit => transformations(bt, ct, &g, l),
        };
        for alpha in &alphas {
            let n = sigmas
                .iter()
                .filter(|s| {
                    at.objects().all(|x| {
                        let sk = s.components[k.objects[x.index()].index()];
                        let e = ext.transformation.components[x.index()];
                        let got = match side {
                            Side::Colimit => ct.compose(sk, e),
                            Side::Limit => ct.compose(e, sk),
                        };
                        got == Some(alpha.components[x.index()])
                    })
                })
                .count();
            prop_assert_eq!(n, 1, "G = {:?}, α = {:?}", g, alpha);
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(48)))]

    /// `(Id ↓ Id)` is the arrow category: one object per arrow of `C`; its projections are
    /// the domain and codomain functors.
    #[test]
    fn comma_of_identities_is_the_arrow_category(c in small()) {
        let id = Functor::identity(c.table());
        let m = comma(&c, &c, &c, &id, &id, MAX_ARROWS, &Budget::unlimited()).unwrap();
        prop_assert_eq!(m.category.n_objects(), c.n_arrows());
        for (i, &(x, y, h)) in m.objects.iter().enumerate() {
            prop_assert_eq!(c.dom(h), x);
            prop_assert_eq!(c.cod(h), y);
            prop_assert_eq!(m.projections[0].objects[i], x);
        }
        // An arrow (u, v): h → h' for every commuting square, counted here.
        let squares: usize = c
            .arrows()
            .map(|h| {
                c.arrows()
                    .map(|h2| {
                        c.hom(c.dom(h), c.dom(h2))
                            .map(|u| {
                                c.hom(c.cod(h), c.cod(h2))
                                    .filter(|&v| c.compose(v, h) == c.compose(h2, u))
                                    .count()
                            })
                            .sum::<usize>()
                    })
                    .sum::<usize>()
            })
            .sum();
        prop_assert_eq!(m.category.n_arrows(), squares);
    }

    /// The slice of a poset at `x` is the down-set of `x` (and the coslice the up-set).
    #[test]
    fn slice_of_a_poset_is_the_down_set(p in preorder(6), x in 0usize..6) {
        let c = construct::from_preorder(&p).unwrap();
        let x = o(x % p.n_objects());
        let s = slice(&c, x, MAX_ARROWS, &Budget::unlimited()).unwrap();
        let down = p.objects().filter(|&y| p.le(y, x)).count();
        prop_assert_eq!(s.category.n_objects(), down);
        let up = p.objects().filter(|&y| p.le(x, y)).count();
        let cs = coslice(&c, x, MAX_ARROWS, &Budget::unlimited()).unwrap();
        prop_assert_eq!(cs.category.n_objects(), up);
    }

    /// The limit found by `explicit_limit` is a terminal object of the category of cones, and
    /// there is none when it finds no limit; the colimit is an initial cocone.
    #[test]
    fn the_limit_is_the_terminal_cone(c in small(), a in 0usize..8, b in 0usize..8, s in side(), empty in any::<bool>()) {
        let n = c.n_objects();
        let (j, d) = if empty {
            shapes::empty(&c).unwrap()
        } else {
            shapes::pair(&c, o(a % n), o(b % n)).unwrap()
        };
        let k = cones(&j, &c, &d, s, MAX_ARROWS, &Budget::unlimited()).unwrap();
        let kt = k.category.table();
        // Terminal (cones) or initial (cocones): exactly one arrow from (to) every object.
        let extreme = |t: ObjId| kt.objects().all(|y| match s {
            Side::Limit => kt.hom(y, t).count() == 1,
            Side::Colimit => kt.hom(t, y).count() == 1,
        });
        match explicit_limit(&j, &c, &d, s, &Budget::unlimited()).unwrap() {
            LimitAnswer::Exists(cone) => {
                let i = k.objects.iter().position(|x| *x == cone).unwrap();
                prop_assert!(extreme(o(i)));
            }
            LimitAnswer::NoLimit(_) => prop_assert!(!kt.objects().any(extreme)),
            LimitAnswer::Undecided { .. } => unreachable!("unlimited"),
        }
    }

    /// Lan along the identity is `F` up to isomorphism, with `η` invertible.
    #[test]
    fn lan_along_the_identity_is_f(a in small(), c in small(), pick in 0usize..50) {
        let fs = functors(&a, &c, 50);
        prop_assume!(!fs.is_empty());
        let f = &fs[pick % fs.len()];
        let id = Functor::identity(a.table());
        let answer = lan(&a, &a, &c, &id, f);
        if matches!(answer, KanAnswer::Undecided { .. }) {
            return Err(TestCaseError::reject("too many cocones"));
        }
        let KanAnswer::Exists(ext) = answer else {
            return Err(TestCaseError::fail("Lan along the identity always exists"));
        };
        for x in a.objects() {
            let e = ext.transformation.components[x.index()];
            prop_assert!(inverse(c.table(), e).is_some());
            prop_assert!(iso(c.table(), f.objects[x.index()], ext.functor.objects[x.index()]));
        }
    }

    /// Along a fully faithful `K` (a full subcategory's inclusion), `Lan_K F ∘ K ≅ F`: `η` is
    /// invertible, whenever the extension exists.
    #[test]
    fn lan_along_a_fully_faithful_functor_restricts_to_f(
        b in small(), c in small(), keep in proptest::collection::vec(any::<bool>(), 8), pick in 0usize..50
    ) {
        let objs: Vec<ObjId> = b.objects().filter(|x| keep[x.index() % 8]).collect();
        prop_assume!(!objs.is_empty());
        let (a, k) = full_sub(&b, &objs);
        let fs = functors(&a, &c, 50);
        prop_assume!(!fs.is_empty());
        let f = &fs[pick % fs.len()];
        if let KanAnswer::Exists(ext) = lan(&a, &b, &c, &k, f) {
            for x in a.objects() {
                prop_assert!(inverse(c.table(), ext.transformation.components[x.index()]).is_some());
            }
        }
    }

    /// Lan along `A → 1` is the colimit of `F` (and Ran its limit): the same existence, an
    /// isomorphic apex.
    #[test]
    fn lan_along_a_to_one_is_the_colimit(a in small(), c in small(), pick in 0usize..50, s in side()) {
        let one = terminal_category();
        let to_one = Functor {
            objects: vec![o(0); a.n_objects()],
            arrows: vec![ar(0); a.n_arrows()],
        };
        let fs = functors(&a, &c, 50);
        prop_assume!(!fs.is_empty());
        let f = &fs[pick % fs.len()];
        let got = kan_extension(&a, &one, &c, &to_one, f, s, MAX_ARROWS, &bounded()).unwrap();
        let want = explicit_limit(&a, &c, f, s, &bounded()).unwrap();
        match (got, want) {
            (KanAnswer::Exists(ext), LimitAnswer::Exists(cone)) => {
                prop_assert!(iso(c.table(), ext.functor.objects[0], cone.apex));
            }
            (KanAnswer::NoExtension { .. }, LimitAnswer::NoLimit(_)) => {}
            (KanAnswer::Undecided { .. }, _) | (_, LimitAnswer::Undecided { .. }) => {
                return Err(TestCaseError::reject("too many cones"));
            }
            (g, w) => return Err(TestCaseError::fail(format!("{g:?} against {w:?}"))),
        }
    }

    /// The universal property of the extension's transformation, by brute force over every `G`
    /// and `α` on tiny categories, for both sides.
    #[test]
    fn the_extension_is_universal(
        a in tiny(), b in tiny(), c in tiny(), pk in 0usize..50, pf in 0usize..50, s in side()
    ) {
        let ks = functors(&a, &b, 50);
        let fs = functors(&a, &c, 50);
        prop_assume!(!ks.is_empty() && !fs.is_empty());
        let (k, f) = (&ks[pk % ks.len()], &fs[pf % fs.len()]);
        let answer = kan_extension(&a, &b, &c, k, f, s, MAX_ARROWS, &bounded()).unwrap();
        if let KanAnswer::Exists(ext) = answer {
            universal_by_brute_force(&a, &b, &c, k, f, s, &ext)?;
        }
    }
}

/// The example of theories/kan.json: `F: A → C` (x to A, y to B) along the inclusion of the
/// discrete `A = {x, y}` into `B = {x, y, s}` with `i: x → s`, `j: y → s`.
fn example() -> (Category, Category, Category, Functor, Functor) {
    let a = cat(&["x", "y"], &[], &[]);
    let b = cat(&["x", "y", "s"], &[("i", "x", "s"), ("j", "y", "s")], &[]);
    let c = cat(
        &["A", "B", "S", "Z"],
        &[
            ("a", "A", "S"),
            ("b", "B", "S"),
            ("z1", "A", "Z"),
            ("z2", "B", "Z"),
            ("u", "S", "Z"),
        ],
        &[("u", "a", "z1"), ("u", "b", "z2")],
    );
    let k = Functor {
        objects: vec![o(0), o(1)],
        arrows: vec![ar(0), ar(1)],
    };
    let f = Functor {
        objects: vec![o(0), o(1)],
        arrows: vec![ar(0), ar(1)],
    };
    (a, b, c, k, f)
}

#[test]
fn the_example_has_both_extensions() {
    let (a, b, c, k, f) = example();
    let name = |x: ObjId| c.object_name(x).into_owned();
    let KanAnswer::Exists(l) = lan(&a, &b, &c, &k, &f) else {
        panic!("Lan exists")
    };
    let objects: Vec<String> = l.functor.objects.iter().map(|&x| name(x)).collect();
    assert_eq!(objects, ["A", "B", "S"]);
    let arrows: Vec<String> = l
        .functor
        .arrows
        .iter()
        .map(|&x| c.arrow_name(x).into_owned())
        .collect();
    assert_eq!(arrows, ["1_A", "1_B", "1_S", "a", "b"]);
    let KanAnswer::Exists(r) = ran(&a, &b, &c, &k, &f) else {
        panic!("Ran exists")
    };
    let objects: Vec<String> = r.functor.objects.iter().map(|&x| name(x)).collect();
    assert_eq!(objects, ["A", "B", "Z"]);
}

/// A target without the coproduct: no left extension, at `s`, with the search's reason.
#[test]
fn a_missing_colimit_names_the_object() {
    let (a, b, _, k, f) = example();
    let c = cat(
        &["A", "B", "X", "Y"],
        &[
            ("ax", "A", "X"),
            ("bx", "B", "X"),
            ("ay", "A", "Y"),
            ("by", "B", "Y"),
        ],
        &[],
    );
    match lan(&a, &b, &c, &k, &f) {
        KanAnswer::NoExtension { at, reason } => {
            assert_eq!(b.object_name(at), "s");
            assert!(
                reason.contains("none of the 2 cocones is universal"),
                "{reason}"
            );
        }
        other => panic!("{other:?}"),
    }
}

/// The kernel rejects corrupted witnesses: the right extension passed off as the left one is a
/// functor with a natural `η`, but its value at `s` is not a colimit (`check_limit`); a wrong
/// arrow image is not a functor; a wrong component is not natural (or not typed).
#[test]
fn corrupted_witnesses_are_rejected_by_the_kernel() {
    let (a, b, c, k, f) = example();
    let KanAnswer::Exists(l) = lan(&a, &b, &c, &k, &f) else {
        panic!("Lan exists")
    };
    let KanAnswer::Exists(r) = ran(&a, &b, &c, &k, &f) else {
        panic!("Ran exists")
    };
    let (bt, ct) = (b.table(), c.table());
    // Ran passed off as Lan: a functor, η still natural, but Z with z1, z2 is no colimit.
    assert!(check_functor(bt, ct, &r.functor, 1).is_empty());
    let lk = k.then(&r.functor).unwrap();
    assert!(check_natural(a.table(), ct, &f, &lk, &l.transformation, false, 1).is_empty());
    let s = 2;
    let m = catcheck::universal::comma::comma(
        &a,
        &terminal_category(),
        &b,
        &k,
        &catcheck::universal::comma::constant(bt, o(s)),
        MAX_ARROWS,
        &Budget::unlimited(),
    )
    .unwrap();
    let d = m.projections[0].then(&f).unwrap();
    let good = &l.cones[s];
    assert!(
        check_limit(m.category.table(), ct, &d, Side::Colimit, good, &mut || {
            false
        })
        .is_ok()
    );
    let mut bad = good.clone();
    bad.apex = r.functor.objects[s];
    bad.legs = vec![ar(6), ar(7)]; // z1, z2
    assert_eq!(ct.arrow_name(ar(6)), "z1");
    assert!(
        check_limit(m.category.table(), ct, &d, Side::Colimit, &bad, &mut || {
            false
        })
        .is_err()
    );
    // A wrong arrow image.
    let mut g = l.functor.clone();
    g.arrows[3] = ar(6);
    assert!(!check_functor(bt, ct, &g, 1).is_empty());
    // A wrong component.
    let mut t = l.transformation.clone();
    t.components[0] = ar(4); // a: A → S, not A → A
    let lk = k.then(&l.functor).unwrap();
    assert!(!check_natural(a.table(), ct, &f, &lk, &t, false, 1).is_empty());
}

/// A corrupted comma category (one unit law broken) is not a category for the kernel, and a
/// corrupted projection is not a functor.
#[test]
fn a_corrupted_construction_is_rejected_by_the_kernel() {
    let c = construct::cyclic_group(2).unwrap();
    let id = Functor::identity(c.table());
    let m = comma(&c, &c, &c, &id, &id, MAX_ARROWS, &Budget::unlimited()).unwrap();
    let t = m.category.table();
    assert_eq!(t.n_objects(), 2);
    // Copy the table, with f ∘ 1 set to a parallel arrow other than f.
    let (f, other) = t
        .arrows()
        .find_map(|f| {
            let other = t.hom(t.dom(f), t.cod(f)).find(|&g| g != f)?;
            Some((f, other))
        })
        .expect("a hom-set of the arrow category of Z2 with two arrows");
    let mut bad = FiniteCategory::new(
        t.n_objects(),
        t.arrows().map(|a| t.dom(a)).collect(),
        t.arrows().map(|a| t.cod(a)).collect(),
        t.objects().map(|x| t.identity(x)).collect(),
    )
    .unwrap();
    let one = t.identity(t.dom(f));
    for g in t.arrows() {
        for h in t.arrows() {
            if let Some(gh) = t.compose(g, h) {
                let v = if (g, h) == (f, one) { other } else { gh };
                bad.set_composite(g, h, v).unwrap();
            }
        }
    }
    assert!(Category::new(bad).is_err());
    let mut p = m.projections[0].clone();
    let a = t
        .arrows()
        .find(|&a| m.projections[0].arrows[a.index()] != c.identity(c.objects().next().unwrap()))
        .unwrap();
    p.arrows[a.index()] = c.identity(o(0));
    assert!(!check_functor(t, c.table(), &p, 1).is_empty());
}

/// Too large a construction is refused with its size, before the table is built; a budget that
/// runs out stops it.
#[test]
fn sizes_and_budgets_are_refused_not_allocated() {
    let c = construct::cyclic_group(12).unwrap();
    let id = Functor::identity(c.table());
    // The arrow category of Z12: 12 objects, 12³ = 1728 arrows (u, v, and h' = v h u⁻¹).
    match comma(&c, &c, &c, &id, &id, 1727, &Budget::unlimited()) {
        Err(ConstructionError::TooLarge { what, limit, .. }) => {
            assert_eq!((what, limit), ("arrows", 1727));
        }
        other => panic!("{other:?}"),
    }
    let m = comma(&c, &c, &c, &id, &id, 1728, &Budget::unlimited()).unwrap();
    assert_eq!(m.category.n_arrows(), 1728);
    match comma(&c, &c, &c, &id, &id, 1728, &Budget::new(Some(10), None)) {
        Err(ConstructionError::Stopped { .. }) => {}
        other => panic!("{other:?}"),
    }
    let (a, b, c, k, f) = example();
    match kan_extension(
        &a,
        &b,
        &c,
        &k,
        &f,
        Side::Colimit,
        MAX_ARROWS,
        &Budget::new(Some(3), None),
    )
    .unwrap()
    {
        KanAnswer::Undecided { at, .. } => assert_eq!(at, o(0)),
        other => panic!("{other:?}"),
    }
}

/// The brute-force universal property on the example, where it is not vacuous: several
/// functors `B → C` and transformations `α` (for Lan, every `G` with `G x = A`, `G y = B` has
/// one `α` per pair of arrows, and `σ_s` must be the factorization through the coproduct).
#[test]
fn the_example_is_universal_by_brute_force() {
    let (a, b, c, k, f) = example();
    let gs = functors(&b, &c, 1000);
    assert!(gs.len() > 5, "{}", gs.len());
    for side in [Side::Colimit, Side::Limit] {
        let KanAnswer::Exists(ext) =
            kan_extension(&a, &b, &c, &k, &f, side, MAX_ARROWS, &bounded()).unwrap()
        else {
            panic!("exists")
        };
        universal_by_brute_force(&a, &b, &c, &k, &f, side, &ext).unwrap();
        // Moved off the colimit (limit) at s, the property fails for some G and α.
        let mut moved = ext.clone();
        let s = 2;
        let other = if moved.functor.objects[s] == o(2) {
            o(3)
        } else {
            o(2)
        };
        moved.functor.objects[s] = other;
        moved.functor.arrows[2] = c.identity(other);
        moved.functor.arrows[3] = c.hom(o(0), other).next().unwrap();
        moved.functor.arrows[4] = c.hom(o(1), other).next().unwrap();
        assert!(universal_by_brute_force(&a, &b, &c, &k, &f, side, &moved).is_err());
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(48)))]

    /// On preorders the bitset extension (joins of `{F a : K a ≤ b}`, meets of
    /// `{F a : b ≤ K a}`) agrees with the explicit one on the same preorders as tables: the same
    /// existence, isomorphic values.
    #[test]
    fn thin_extensions_agree_with_explicit_ones(
        p in preorder(4), q in preorder(4), r in preorder(4), pk in 0usize..50, pf in 0usize..50, s in side()
    ) {
        use catcheck::core::thin_functor::MonotoneMap;
        use catcheck::universal::kan::{thin_kan_extension, ThinKanAnswer};
        let (a, b, c) = (
            construct::from_preorder(&p).unwrap(),
            construct::from_preorder(&q).unwrap(),
            construct::from_preorder(&r).unwrap(),
        );
        let ks = functors(&a, &b, 50);
        let fs = functors(&a, &c, 50);
        prop_assume!(!ks.is_empty() && !fs.is_empty());
        let (k, f) = (&ks[pk % ks.len()], &fs[pf % fs.len()]);
        let (mk, mf) = (
            MonotoneMap { objects: k.objects.clone() },
            MonotoneMap { objects: f.objects.clone() },
        );
        let thin = thin_kan_extension(&p, &q, &r, &mk, &mf, s, &|| false).unwrap();
        let explicit = kan_extension(&a, &b, &c, k, f, s, MAX_ARROWS, &Budget::unlimited()).unwrap();
        match (thin, explicit) {
            (ThinKanAnswer::Exists(m), KanAnswer::Exists(e)) => {
                for y in q.objects() {
                    prop_assert!(r.iso(m.objects[y.index()], e.functor.objects[y.index()]));
                }
            }
            (ThinKanAnswer::NoExtension { at: t, .. }, KanAnswer::NoExtension { at: x, .. }) => {
                prop_assert_eq!(t, x);
            }
            (t, x) => return Err(TestCaseError::fail(format!("{t:?} against {x:?}"))),
        }
    }
}
