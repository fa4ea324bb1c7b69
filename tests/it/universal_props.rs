//! Limits, colimits and adjoints against brute force written here, independently of
//! the kernel's and the library's code: every cone over a diagram listed by a plain product of
//! hom-sets, the universal property counted cone by cone; meets and joins of preorders from
//! their lower and upper bounds; adjoints of monotone maps from the sets `{p : f p ≤ q}`.

use catcheck::construct;
use catcheck::core::functor::Functor;
use catcheck::core::thin::Preorder;
use catcheck::core::thin_functor::{check_monotone, MonotoneMap};
use catcheck::core::universal::{check_galois, check_limit, check_thin_limit, for_each_cone};
use catcheck::core::{ArrowId, Category, FiniteCategory, ObjId};
use catcheck::search::Budget;
use catcheck::universal::adjoint::{thin_adjoint, AdjointAnswer, Which};
use catcheck::universal::explicit::{explicit_limit, LimitAnswer, NoLimit};
use catcheck::universal::thin::{thin_limit, ThinLimit};
use catcheck::universal::{shapes, Cone, Side};
use catcheck_gen::strategies::*;
use proptest::prelude::*;

fn o(i: usize) -> ObjId {
    ObjId::from_u32(i as u32)
}

/// `g∘f` read forwards, or backwards for colimits.
fn comp(c: &FiniteCategory, side: Side, g: ArrowId, f: ArrowId) -> Option<ArrowId> {
    match side {
        Side::Limit => c.compose(g, f),
        Side::Colimit => c.compose(f, g),
    }
}

/// The arrows `x → y` (backwards: `y → x`).
fn hom(c: &FiniteCategory, side: Side, x: ObjId, y: ObjId) -> Vec<ArrowId> {
    c.arrows()
        .filter(|&a| match side {
            Side::Limit => c.dom(a) == x && c.cod(a) == y,
            Side::Colimit => c.dom(a) == y && c.cod(a) == x,
        })
        .collect()
}

/// Every cone over `d`: every choice of legs at every apex, kept when every arrow of `J`
/// commutes.
fn all_cones(j: &FiniteCategory, c: &FiniteCategory, d: &Functor, side: Side) -> Vec<Cone> {
    let mut out = Vec::new();
    for x in c.objects() {
        let mut partial: Vec<Vec<ArrowId>> = vec![Vec::new()];
        for jo in j.objects() {
            let legs = hom(c, side, x, d.objects[jo.index()]);
            partial = partial
                .into_iter()
                .flat_map(|p| {
                    legs.iter().map(move |&l| {
                        let mut q = p.clone();
                        q.push(l);
                        q
                    })
                })
                .collect();
        }
        for legs in partial {
            let ok = j.arrows().all(|u| {
                let (a, b) = match side {
                    Side::Limit => (j.dom(u), j.cod(u)),
                    Side::Colimit => (j.cod(u), j.dom(u)),
                };
                comp(c, side, d.arrows[u.index()], legs[a.index()]) == Some(legs[b.index()])
            });
            if ok {
                out.push(Cone { apex: x, legs });
            }
        }
    }
    out
}

fn factor_count(c: &FiniteCategory, side: Side, lim: &Cone, other: &Cone) -> usize {
    hom(c, side, other.apex, lim.apex)
        .into_iter()
        .filter(|&h| {
            lim.legs
                .iter()
                .zip(&other.legs)
                .all(|(&l, &m)| comp(c, side, l, h) == Some(m))
        })
        .count()
}

fn universal(c: &FiniteCategory, side: Side, cones: &[Cone], cand: &Cone) -> bool {
    cones.iter().all(|o| factor_count(c, side, cand, o) == 1)
}

/// The library's answer against the brute force, and the kernel's check of every cone against
/// the brute force's verdict on it (so every wrong apex or leg is rejected).
fn compare(j: &Category, c: &Category, d: &Functor, side: Side) -> Result<(), TestCaseError> {
    let cones = all_cones(j, c, d, side);
    let universal_cones: Vec<&Cone> = cones
        .iter()
        .filter(|k| universal(c, side, &cones, k))
        .collect();
    let ans = explicit_limit(j, c, d, side, &Budget::unlimited()).unwrap();
    match &ans {
        LimitAnswer::Exists(cone) => {
            prop_assert!(universal_cones.contains(&cone), "{cone:?} is not universal");
        }
        LimitAnswer::NoLimit(NoLimit::NoCone) => prop_assert!(cones.is_empty()),
        LimitAnswer::NoLimit(NoLimit::NotUniversal {
            cones: n,
            refutations,
        }) => {
            prop_assert!(universal_cones.is_empty());
            prop_assert_eq!(*n as usize, cones.len());
            prop_assert_eq!(refutations.len(), cones.len().min(3));
            for (cand, other, n) in refutations {
                prop_assert_eq!(factor_count(c, side, cand, other), *n);
                prop_assert!(*n != 1);
            }
        }
        LimitAnswer::Undecided { .. } => prop_assert!(false, "undecided without a budget"),
    }
    // The kernel accepts exactly the universal cones; corrupted witnesses (a wrong apex, a
    // wrong leg) are rejected.
    for k in &cones {
        let ok = check_limit(j, c, d, side, k, &mut || false).is_ok();
        prop_assert_eq!(ok, universal_cones.contains(&k), "{:?}", k);
    }
    // The kernel's own listing is the brute force's.
    let mut listed = Vec::new();
    for x in c.objects() {
        for_each_cone(j, c, d, side, x, &mut |k| {
            listed.push(k.clone());
            true
        });
    }
    prop_assert_eq!(listed.len(), cones.len());
    if let Some(k) = cones.first() {
        // A leg of the wrong type.
        for bad in c.arrows() {
            if !k.legs.is_empty() && hom(c, side, k.apex, d.objects[0]).contains(&bad) {
                continue;
            }
            if k.legs.is_empty() {
                break;
            }
            let mut w = k.clone();
            w.legs[0] = bad;
            prop_assert!(check_limit(j, c, d, side, &w, &mut || false).is_err());
        }
    }
    Ok(())
}

fn small() -> impl Strategy<Value = Category> {
    category().prop_filter("small enough for N² cones", |c| c.n_arrows() <= 30)
}

fn side() -> impl Strategy<Value = Side> {
    prop_oneof![Just(Side::Limit), Just(Side::Colimit)]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(64)))]

    #[test]
    fn products_and_terminal_objects_against_brute_force(
        c in small(), a in 0usize..8, b in 0usize..8, s in side()
    ) {
        let n = c.n_objects();
        let (j, d) = shapes::pair(&c, o(a % n), o(b % n)).unwrap();
        compare(&j, &c, &d, s)?;
        let (j, d) = shapes::empty(&c).unwrap();
        compare(&j, &c, &d, s)?;
    }

    #[test]
    fn equalizers_and_pullbacks_against_brute_force(
        c in small(), f in 0usize..64, g in 0usize..64, s in side()
    ) {
        let m = c.n_arrows();
        let (f, g) = (ArrowId::from_u32((f % m) as u32), ArrowId::from_u32((g % m) as u32));
        if let Ok((j, d)) = shapes::parallel(&c, f, g) {
            compare(&j, &c, &d, s)?;
        }
        if let Ok((j, d)) = shapes::cospan(&c, f, g) {
            compare(&j, &c, &d, s)?;
        }
        if let Ok((j, d)) = shapes::span(&c, f, g) {
            compare(&j, &c, &d, s)?;
        }
    }

    /// Meets and joins on the bitsets against the bounds listed here, and against the explicit
    /// search on the same preorder as a table.
    #[test]
    fn meets_and_joins_against_brute_force(
        p in preorder(6), picks in proptest::collection::vec(0usize..6, 0..=3), s in side()
    ) {
        let n = p.n_objects();
        let objs: Vec<ObjId> = picks.iter().map(|&i| o(i % n)).collect();
        let below = |x: ObjId, y: ObjId| match s {
            Side::Limit => p.le(x, y),
            Side::Colimit => p.le(y, x),
        };
        let bounds: Vec<ObjId> = p.objects().filter(|&x| objs.iter().all(|&t| below(x, t))).collect();
        let best: Vec<ObjId> = bounds
            .iter()
            .copied()
            .filter(|&g| bounds.iter().all(|&b| below(b, g)))
            .collect();
        match thin_limit(&p, &objs, s).unwrap() {
            ThinLimit::Exists(apex) => prop_assert!(best.contains(&apex)),
            ThinLimit::NoLimit(_) => prop_assert!(best.is_empty()),
        }
        for x in p.objects() {
            prop_assert_eq!(check_thin_limit(&p, &objs, x, s).is_ok(), best.contains(&x));
        }
        // The same question on the explicit table of p: a discrete diagram of the picks.
        let c = construct::from_preorder(&p).unwrap();
        let disc = Preorder::from_relation(objs.len(), &[]).unwrap();
        let j = construct::from_preorder(&disc).unwrap();
        let d = Functor {
            objects: objs.clone(),
            arrows: (0..objs.len()).map(|i| c.identity(objs[i])).collect(),
        };
        let ans = explicit_limit(&j, &c, &d, s, &Budget::unlimited()).unwrap();
        prop_assert_eq!(matches!(ans, LimitAnswer::Exists(_)), !best.is_empty());
    }

    /// A monotone map has a right (left) adjoint exactly when every `{p : f p ≤ q}`
    /// (`{p : q ≤ f p}`) has a greatest (least) element; the adjoint found satisfies
    /// `f p ≤ q ⟺ p ≤ g q`, and any map not pointwise isomorphic to it is rejected.
    #[test]
    fn adjoints_of_monotone_maps_against_brute_force(
        p in preorder(5), q in preorder(5), img in proptest::collection::vec(0usize..5, 5)
    ) {
        let f = MonotoneMap { objects: p.objects().map(|x| o(img[x.index()] % q.n_objects())).collect() };
        if !check_monotone(&p, &q, &f, 1).is_empty() {
            prop_assert!(thin_adjoint(&p, &q, &f, Which::Right).is_err());
            return Ok(());
        }
        for which in [Which::Right, Which::Left] {
            let in_set = |x: ObjId, y: ObjId| match which {
                Which::Right => q.le(f.objects[x.index()], y),
                Which::Left => q.le(y, f.objects[x.index()]),
            };
            let above = |a: ObjId, b: ObjId| match which {
                Which::Right => p.le(a, b),
                Which::Left => p.le(b, a),
            };
            let exists = q.objects().all(|y| {
                let set: Vec<ObjId> = p.objects().filter(|&x| in_set(x, y)).collect();
                set.iter().any(|&g| set.iter().all(|&x| above(x, g)))
            });
            match thin_adjoint(&p, &q, &f, which).unwrap() {
                AdjointAnswer::Exists(g) => {
                    prop_assert!(exists);
                    for x in p.objects() {
                        for y in q.objects() {
                            let (gy, fx) = (g.objects[y.index()], f.objects[x.index()]);
                            match which {
                                Which::Right => prop_assert_eq!(q.le(fx, y), p.le(x, gy)),
                                Which::Left => prop_assert_eq!(p.le(gy, x), q.le(y, fx)),
                            }
                        }
                    }
                    // A wrong g: one image moved off its isomorphism class.
                    for y in q.objects() {
                        for z in p.objects() {
                            if p.iso(z, g.objects[y.index()]) {
                                continue;
                            }
                            let mut w = g.clone();
                            w.objects[y.index()] = z;
                            let r = match which {
                                Which::Right => check_galois(&p, &q, &f, &w),
                                Which::Left => check_galois(&q, &p, &w, &f),
                            };
                            prop_assert!(r.is_err());
                        }
                    }
                }
                AdjointAnswer::NoAdjoint(why) => {
                    prop_assert!(!exists);
                    let y = why.at;
                    let set: Vec<ObjId> = p.objects().filter(|&x| in_set(x, y)).collect();
                    prop_assert!(!set.iter().any(|&g| set.iter().all(|&x| above(x, g))));
                    // The reason is checkable: an empty set, or two members with no member
                    // above (below) both.
                    match why.pair {
                        None => prop_assert!(set.is_empty()),
                        Some((a, b)) => {
                            prop_assert!(set.contains(&a) && set.contains(&b));
                            prop_assert!(!set.iter().any(|&m| above(a, m) && above(b, m)));
                        }
                    }
                }
            }
        }
    }
}

/// The full subcategory of finite sets of the given sizes (every function an arrow).
fn finset(sizes: &[usize]) -> Category {
    // Arrows: every function [m] → [n], as a vector of images, per pair of objects.
    let mut ends = Vec::new();
    let mut maps: Vec<Vec<usize>> = Vec::new();
    for (s, &m) in sizes.iter().enumerate() {
        for (t, &n) in sizes.iter().enumerate() {
            let total = n.pow(m as u32);
            for code in 0..total {
                let mut v = Vec::with_capacity(m);
                let mut k = code;
                for _ in 0..m {
                    v.push(k % n);
                    k /= n;
                }
                ends.push((s, t));
                maps.push(v);
            }
        }
    }
    let find = |s: usize, t: usize, v: &[usize]| {
        (0..ends.len())
            .find(|&a| ends[a] == (s, t) && maps[a] == v)
            .expect("every function is an arrow")
    };
    let identities: Vec<usize> = sizes
        .iter()
        .enumerate()
        .map(|(s, &m)| find(s, s, &(0..m).collect::<Vec<_>>()))
        .collect();
    construct::from_fn(sizes.len(), &ends, &identities, |g, f| {
        let v: Vec<usize> = maps[f].iter().map(|&i| maps[g][i]).collect();
        find(ends[f].0, ends[g].1, &v)
    })
    .unwrap()
}

/// Products in FinSet-like categories (sets of some sizes, 1 among them, all functions): the
/// product of sets of sizes a and b exists exactly when a set of size a·b is present.
#[test]
fn products_in_finset_like_categories_exist_exactly_when_the_product_set_is_present() {
    for sizes in [vec![1, 2, 3], vec![1, 2, 4], vec![1, 2], vec![1, 3, 2, 4]] {
        let c = finset(&sizes);
        for a in 0..sizes.len() {
            for b in 0..sizes.len() {
                let (j, d) = shapes::pair(&c, o(a), o(b)).unwrap();
                let ans = explicit_limit(&j, &c, &d, Side::Limit, &Budget::unlimited()).unwrap();
                let present = sizes.contains(&(sizes[a] * sizes[b]));
                match ans {
                    LimitAnswer::Exists(cone) => {
                        assert!(present, "{sizes:?}: {a} × {b}");
                        assert_eq!(sizes[cone.apex.index()], sizes[a] * sizes[b]);
                    }
                    other => assert!(!present, "{sizes:?}: {a} × {b}: {other:?}"),
                }
            }
        }
    }
}

/// Meets and joins in the lattice of divisors of 12, and in a non-lattice.
#[test]
fn meets_in_a_lattice_and_a_non_lattice() {
    let divs = [1usize, 2, 3, 4, 6, 12];
    let mut rel = Vec::new();
    for (i, &a) in divs.iter().enumerate() {
        for (j, &b) in divs.iter().enumerate() {
            if b.is_multiple_of(a) {
                rel.push((i, j));
            }
        }
    }
    let p = Preorder::from_relation(divs.len(), &rel).unwrap();
    let gcd = |a: usize, b: usize| {
        (1..=a.min(b))
            .rev()
            .find(|&k| a.is_multiple_of(k) && b.is_multiple_of(k))
            .unwrap()
    };
    for (i, &a) in divs.iter().enumerate() {
        for (j, &b) in divs.iter().enumerate() {
            let ThinLimit::Exists(m) = thin_limit(&p, &[o(i), o(j)], Side::Limit).unwrap() else {
                panic!("a lattice has meets");
            };
            assert_eq!(divs[m.index()], gcd(a, b));
            let ThinLimit::Exists(l) = thin_limit(&p, &[o(i), o(j)], Side::Colimit).unwrap() else {
                panic!("a lattice has joins");
            };
            assert_eq!(divs[l.index()], a * b / gcd(a, b));
        }
    }
    // x, y ≤ a, b: a ∧ b and x ∨ y do not exist; a ∧ a = a.
    let q = Preorder::from_relation(4, &[(0, 2), (0, 3), (1, 2), (1, 3)]).unwrap();
    assert!(matches!(
        thin_limit(&q, &[o(2), o(3)], Side::Limit).unwrap(),
        ThinLimit::NoLimit(_)
    ));
    assert!(matches!(
        thin_limit(&q, &[o(0), o(1)], Side::Colimit).unwrap(),
        ThinLimit::NoLimit(_)
    ));
    assert_eq!(
        thin_limit(&q, &[o(2), o(2)], Side::Limit).unwrap(),
        ThinLimit::Exists(o(2))
    );
}

/// A budget that runs out is "undecided", never "no".
#[test]
fn an_exhausted_budget_is_undecided() {
    let c = finset(&[1, 2, 4]);
    let (j, d) = shapes::pair(&c, o(1), o(1)).unwrap();
    let b = Budget::new(Some(10), None);
    let ans = explicit_limit(&j, &c, &d, Side::Limit, &b).unwrap();
    assert!(matches!(ans, LimitAnswer::Undecided { .. }), "{ans:?}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(64)))]

    /// Every equivalence has adjoints on both sides: a preorder relabelled by a permutation and
    /// then skeleton-collapsed (each object sent to the first member of its component) is an
    /// equivalence onto the relabelled copy's image; its right and left adjoints exist and are
    /// quasi-inverses (`g(f p) ≅ p`).
    #[test]
    fn an_equivalence_has_adjoints_on_both_sides(p in preorder(6), seed in 0usize..720) {
        let n = p.n_objects();
        // A permutation of 0..n from the seed (Lehmer code).
        let mut rest: Vec<usize> = (0..n).collect();
        let mut perm = Vec::with_capacity(n);
        let mut s = seed;
        for k in (1..=n).rev() {
            perm.push(rest.remove(s % k));
            s /= k;
        }
        let edges: Vec<(usize, usize)> = p
            .generating_edges()
            .iter()
            .map(|&(a, b)| (perm[a.index()], perm[b.index()]))
            .collect();
        let q = Preorder::from_relation(n, &edges).unwrap();
        // f sends x to the first member of the component of perm(x): an equivalence.
        let f = MonotoneMap {
            objects: p
                .objects()
                .map(|x| q.members(q.component(o(perm[x.index()])))[0])
                .collect(),
        };
        prop_assert!(check_monotone(&p, &q, &f, 1).is_empty());
        for which in [Which::Right, Which::Left] {
            let AdjointAnswer::Exists(g) = thin_adjoint(&p, &q, &f, which).unwrap() else {
                return Err(TestCaseError::fail(format!("no {} adjoint", which.word())));
            };
            for x in p.objects() {
                prop_assert!(p.iso(g.objects[f.objects[x.index()].index()], x));
            }
        }
    }
}
