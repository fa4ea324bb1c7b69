//! Adjoints of functors between explicit categories: the search of
//! `catcheck::universal::explicit_adjoint` against a brute force written here, independently of
//! the library and the kernel (every functor `G: D → C` listed by catcheck's functor search,
//! every family of unit and counit components listed as a product of hom-sets, naturality and
//! the triangle identities checked arrow by arrow in this file); the known cases (equivalences
//! have adjoints on both sides, the diagonal `C → C × C` has a right (left) adjoint exactly when
//! `C` has binary products (coproducts), `C → 1` exactly when `C` has a terminal (initial)
//! object); corrupted witnesses rejected by the kernel's `check_adjunction`; the command line
//! on `theories/adjoints.json`.

use catcheck::construct;
use catcheck::core::functor::{Functor, NaturalTransformation};
use catcheck::core::universal::check_adjunction;
use catcheck::core::{ArrowId, Category, FiniteCategory, ObjId};
use catcheck::search::functors::{search, Constraints};
use catcheck::search::{Budget, Completion};
use catcheck::universal::explicit::{explicit_limit, LimitAnswer};
use catcheck::universal::explicit_adjoint::{
    explicit_adjoint, ExplicitAdjoint, ExplicitAdjointAnswer, Which,
};
use catcheck::universal::{shapes, Side};
use catcheck_gen::cli::{last_json, run};
use catcheck_gen::families::add_iso_copy;
use catcheck_gen::strategies::*;
use proptest::prelude::*;
use std::time::Duration;

const EXE: &str = env!("CARGO_BIN_EXE_catcheck");
const A: &str = "theories/adjoints.json";

fn o(i: usize) -> ObjId {
    ObjId::from_u32(i as u32)
}

fn hom(c: &FiniteCategory, x: ObjId, y: ObjId) -> Vec<ArrowId> {
    c.arrows()
        .filter(|&a| c.dom(a) == x && c.cod(a) == y)
        .collect()
}

/// Every functor `src → dst` (catcheck's search, each re-checked by the kernel), or `None`
/// when there are more than `cap`.
fn all_functors(src: &Category, dst: &Category, cap: usize) -> Option<Vec<Functor>> {
    let mut out = Vec::new();
    let stats = search(
        src,
        dst,
        &Constraints::default(),
        &Budget::unlimited(),
        |f| {
            out.push(f.clone());
            out.len() <= cap
        },
    )
    .unwrap();
    (stats.completion == Completion::Complete && out.len() <= cap).then_some(out)
}

/// Every family `t_x ∈ hom(s x, t x)` (one component per object of `a`, arrows of `b`) that
/// is natural from `s` to `t` (both functors `a → b`), or `None` past `cap` families.
fn natural_families(
    a: &FiniteCategory,
    b: &FiniteCategory,
    s: &Functor,
    t: &Functor,
    cap: usize,
) -> Option<Vec<Vec<ArrowId>>> {
    let mut partial: Vec<Vec<ArrowId>> = vec![Vec::new()];
    for x in a.objects() {
        let choices = hom(b, s.objects[x.index()], t.objects[x.index()]);
        let mut next = Vec::new();
        for p in &partial {
            for &c in &choices {
                let mut q = p.clone();
                q.push(c);
                next.push(q);
                if next.len() > cap {
                    return None;
                }
            }
        }
        partial = next;
    }
    Some(
        partial
            .into_iter()
            .filter(|comp| {
                a.arrows().all(|u| {
                    let (x, y) = (a.dom(u).index(), a.cod(u).index());
                    b.compose(comp[y], s.arrows[u.index()])
                        == b.compose(t.arrows[u.index()], comp[x])
                })
            })
            .collect(),
    )
}

/// Whether `g: src → dst` is a functor, written out: lengths, shapes, identities, composites.
fn is_functor(src: &FiniteCategory, dst: &FiniteCategory, g: &Functor) -> bool {
    if g.objects.len() != src.n_objects() || g.arrows.len() != src.n_arrows() {
        return false;
    }
    if g.objects.iter().any(|x| x.index() >= dst.n_objects())
        || g.arrows.iter().any(|a| a.index() >= dst.n_arrows())
    {
        return false;
    }
    src.arrows().all(|k| {
        let h = g.arrows[k.index()];
        dst.dom(h) == g.objects[src.dom(k).index()] && dst.cod(h) == g.objects[src.cod(k).index()]
    }) && src
        .objects()
        .all(|y| g.arrows[src.identity(y).index()] == dst.identity(g.objects[y.index()]))
        && src.arrows().all(|k2| {
            src.arrows().all(|k1| match src.compose(k2, k1) {
                None => true,
                Some(k) => {
                    dst.compose(g.arrows[k2.index()], g.arrows[k1.index()])
                        == Some(g.arrows[k.index()])
                }
            })
        })
}

/// Whether `l: a → b ⊣ r: b → a` with unit `η: Id_a ⇒ r∘l` and counit `ε: l∘r ⇒ Id_b`,
/// written out: both functors, both families natural (and typed), both triangles.
fn is_adjunction(
    a: &FiniteCategory,
    b: &FiniteCategory,
    l: &Functor,
    r: &Functor,
    unit: &[ArrowId],
    counit: &[ArrowId],
) -> bool {
    let r_ok = is_functor(b, a, r);
    if !is_functor(a, b, l) {
        return false;
    }
    if !r_ok || unit.len() != a.n_objects() || counit.len() != b.n_objects() {
        return false;
    }
    let rl = Functor {
        objects: l.objects.iter().map(|y| r.objects[y.index()]).collect(),
        arrows: l.arrows.iter().map(|k| r.arrows[k.index()]).collect(),
    };
    let lr = Functor {
        objects: r.objects.iter().map(|x| l.objects[x.index()]).collect(),
        arrows: r.arrows.iter().map(|h| l.arrows[h.index()]).collect(),
    };
    let typed = a
        .objects()
        .all(|x| a.dom(unit[x.index()]) == x && a.cod(unit[x.index()]) == rl.objects[x.index()])
        && b.objects().all(|y| {
            b.dom(counit[y.index()]) == lr.objects[y.index()] && b.cod(counit[y.index()]) == y
        });
    if !typed {
        return false;
    }
    let unit_natural = a.arrows().all(|u| {
        a.compose(unit[a.cod(u).index()], u)
            == a.compose(rl.arrows[u.index()], unit[a.dom(u).index()])
    });
    let counit_natural = b.arrows().all(|k| {
        b.compose(counit[b.cod(k).index()], lr.arrows[k.index()])
            == b.compose(k, counit[b.dom(k).index()])
    });
    let left = a.objects().all(|x| {
        let lx = l.objects[x.index()];
        b.compose(counit[lx.index()], l.arrows[unit[x.index()].index()]) == Some(b.identity(lx))
    });
    let right = b.objects().all(|y| {
        let ry = r.objects[y.index()];
        a.compose(r.arrows[counit[y.index()].index()], unit[ry.index()]) == Some(a.identity(ry))
    });
    unit_natural && counit_natural && left && right
}

/// The hand check of an answer of the library, in the orientation of `which`.
fn hand_check(
    c: &Category,
    d: &Category,
    f: &Functor,
    which: Which,
    adj: &ExplicitAdjoint,
) -> bool {
    let (u, e) = (&adj.unit.components, &adj.counit.components);
    match which {
        Which::Right => is_adjunction(c, d, f, &adj.functor, u, e),
        Which::Left => is_adjunction(d, c, &adj.functor, f, u, e),
    }
}

/// Whether some `G: D → C` with some unit and counit makes an adjunction (`F ⊣ G` for Right,
/// `G ⊣ F` for Left), by brute force; `None` when the lists are too long.
fn brute_force(c: &Category, d: &Category, f: &Functor, which: Which) -> Option<bool> {
    const CAP: usize = 4000;
    let id_c = Functor::identity(c);
    let id_d = Functor::identity(d);
    for g in all_functors(d, c, CAP)? {
        let compose = |p: &Functor, q: &Functor| Functor {
            objects: p.objects.iter().map(|x| q.objects[x.index()]).collect(),
            arrows: p.arrows.iter().map(|a| q.arrows[a.index()]).collect(),
        };
        let gf = compose(f, &g); // C → C
        let fg = compose(&g, f); // D → D
        let found = match which {
            Which::Right => {
                let units = natural_families(c, c, &id_c, &gf, CAP)?;
                let counits = natural_families(d, d, &fg, &id_d, CAP)?;
                if units.len() * counits.len() > 100 * CAP {
                    return None;
                }
                units
                    .iter()
                    .any(|u| counits.iter().any(|e| is_adjunction(c, d, f, &g, u, e)))
            }
            Which::Left => {
                let units = natural_families(d, d, &id_d, &fg, CAP)?;
                let counits = natural_families(c, c, &gf, &id_c, CAP)?;
                if units.len() * counits.len() > 100 * CAP {
                    return None;
                }
                units
                    .iter()
                    .any(|u| counits.iter().any(|e| is_adjunction(d, c, &g, f, u, e)))
            }
        };
        if found {
            return Some(true);
        }
    }
    Some(false)
}

/// Whether `y` of `d` has a universal arrow from `f` (Right: to `y`; Left: from `y`), by the
/// definition: some `(c0, e)` through which every `(c, k)` factors exactly once.
fn has_universal_arrow(
    c: &FiniteCategory,
    d: &FiniteCategory,
    f: &Functor,
    which: Which,
    y: ObjId,
) -> bool {
    let fo = |x: ObjId| f.objects[x.index()];
    let fa = |h: ArrowId| f.arrows[h.index()];
    c.objects().any(|c0| {
        let es = match which {
            Which::Right => hom(d, fo(c0), y),
            Which::Left => hom(d, y, fo(c0)),
        };
        es.into_iter().any(|e| {
            c.objects().all(|x| {
                let (ks, hs) = match which {
                    Which::Right => (hom(d, fo(x), y), hom(c, x, c0)),
                    Which::Left => (hom(d, y, fo(x)), hom(c, c0, x)),
                };
                ks.into_iter().all(|k| {
                    hs.iter()
                        .filter(|&&h| match which {
                            Which::Right => d.compose(e, fa(h)) == Some(k),
                            Which::Left => d.compose(fa(h), e) == Some(k),
                        })
                        .count()
                        == 1
                })
            })
        })
    })
}

/// The library's answer against the brute force; the witness against the hand check; every
/// one-arrow corruption of `G` and of the unit judged by the kernel as by the hand check.
fn compare(c: &Category, d: &Category, f: &Functor) -> Result<(), TestCaseError> {
    for which in [Which::Right, Which::Left] {
        let ans = explicit_adjoint(c, d, f, which, &Budget::unlimited()).unwrap();
        let brute = brute_force(c, d, f, which);
        match &ans {
            ExplicitAdjointAnswer::Exists(adj) => {
                prop_assert!(hand_check(c, d, f, which, adj), "{which:?}: {adj:?}");
                prop_assert!(
                    brute != Some(false),
                    "{which:?}: found {adj:?}, brute force none"
                );
                prop_assert!(d.objects().all(|y| has_universal_arrow(c, d, f, which, y)));
                corruptions(c, d, f, which, adj)?;
            }
            ExplicitAdjointAnswer::NoAdjoint(why) => {
                prop_assert!(
                    brute != Some(true),
                    "{which:?}: brute force finds one: {why:?}"
                );
                prop_assert!(!has_universal_arrow(c, d, f, which, why.at), "{why:?}");
                prop_assert_eq!(why.refutations.len() as u64, why.candidates.min(3));
                for r in &why.refutations {
                    let ks = match which {
                        Which::Right => hom(c, r.object, r.apex),
                        Which::Left => hom(c, r.apex, r.object),
                    };
                    let n = ks
                        .iter()
                        .filter(|&&h| {
                            let fh = f.arrows[h.index()];
                            match which {
                                Which::Right => d.compose(r.arrow, fh) == Some(r.refuting),
                                Which::Left => d.compose(fh, r.arrow) == Some(r.refuting),
                            }
                        })
                        .count();
                    prop_assert_eq!(n, r.factorizations);
                    prop_assert!(n != 1);
                }
                let text = why.describe(c, d, which);
                prop_assert!(text.contains(&*d.object_name(why.at)), "{text}");
            }
            ExplicitAdjointAnswer::Undecided(p) => {
                prop_assert!(false, "undecided without a budget: {p}")
            }
        }
    }
    Ok(())
}

/// Every one-arrow change of `G`'s arrow map and of the unit: the kernel accepts it exactly when
/// the hand check does (a change can give another adjunction, through an automorphism).
fn corruptions(
    c: &Category,
    d: &Category,
    f: &Functor,
    which: Which,
    adj: &ExplicitAdjoint,
) -> Result<(), TestCaseError> {
    let kernel = |w: &ExplicitAdjoint| match which {
        Which::Right => check_adjunction(c, d, f, &w.functor, &w.unit, &w.counit).is_ok(),
        Which::Left => check_adjunction(d, c, &w.functor, f, &w.unit, &w.counit).is_ok(),
    };
    prop_assert!(kernel(adj));
    for k in 0..adj.functor.arrows.len().min(4) {
        for h in c.arrows() {
            if h == adj.functor.arrows[k] {
                continue;
            }
            let mut w = adj.clone();
            w.functor.arrows[k] = h;
            prop_assert_eq!(
                kernel(&w),
                hand_check(c, d, f, which, &w),
                "G arrow {} to {:?}",
                k,
                h
            );
        }
    }
    let on = match which {
        Which::Right => c,
        Which::Left => d,
    };
    for x in 0..adj.unit.components.len().min(4) {
        for h in on.arrows() {
            if h == adj.unit.components[x] {
                continue;
            }
            let mut w = adj.clone();
            w.unit.components[x] = h;
            prop_assert_eq!(
                kernel(&w),
                hand_check(c, d, f, which, &w),
                "unit at {} to {:?}",
                x,
                h
            );
        }
    }
    // A unit of the wrong length, and G moved on an object, are rejected outright.
    let mut w = adj.clone();
    w.unit.components.pop();
    prop_assert!(!kernel(&w));
    if c.n_objects() > 1 {
        let mut w = adj.clone();
        w.functor.objects[0] = o((w.functor.objects[0].index() + 1) % c.n_objects());
        prop_assert!(!kernel(&w));
    }
    Ok(())
}

fn tiny() -> impl Strategy<Value = Category> {
    category().prop_filter("tiny, for the brute force", |c| {
        c.n_arrows() <= 8 && c.n_objects() <= 4
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(24)))]

    /// On generated tiny categories and every functor between them (one picked), the search
    /// agrees with the brute force over all candidate adjoints.
    #[test]
    fn explicit_adjoints_against_brute_force(c in tiny(), d in tiny(), pick in 0usize..1000) {
        let fs = all_functors(&c, &d, 200);
        prop_assume!(fs.is_some());
        let fs = fs.unwrap();
        prop_assert!(!fs.is_empty(), "a constant functor at an identity always exists");
        compare(&c, &d, &fs[pick % fs.len()])?;
    }

    /// A functor `C → C'` and back, where `C'` is `C` with an isomorphic copy of an object:
    /// the inclusion and the collapse are equivalences, so both have adjoints on both sides.
    #[test]
    fn equivalences_have_adjoints_on_both_sides(c in tiny(), x in 0usize..4) {
        let x = x % c.n_objects();
        let big = add_iso_copy(&c, x);
        let n = c.n_objects();
        let inclusion = Constraints {
            fix_objects: (0..n).map(|u| (o(u), o(u))).collect(),
            full: true,
            faithful: true,
            ..Constraints::default()
        };
        let collapse = Constraints {
            fix_objects: (0..=n).map(|u| (o(u), o(if u == n { x } else { u }))).collect(),
            full: true,
            faithful: true,
            ..Constraints::default()
        };
        let (inc, _) = catcheck::search::functors::first(&c, &big, &inclusion, &Budget::unlimited()).unwrap();
        let (col, _) = catcheck::search::functors::first(&big, &c, &collapse, &Budget::unlimited()).unwrap();
        for (src, dst, f) in [(&c, &big, inc.unwrap()), (&big, &c, col.unwrap())] {
            for which in [Which::Right, Which::Left] {
                match explicit_adjoint(src, dst, &f, which, &Budget::unlimited()).unwrap() {
                    ExplicitAdjointAnswer::Exists(adj) => {
                        prop_assert!(hand_check(src, dst, &f, which, &adj));
                    }
                    other => prop_assert!(false, "{which:?}: {other:?}"),
                }
            }
        }
    }

    /// The diagonal `C → C × C` has a right (left) adjoint exactly when every two objects have
    /// a product (coproduct), and the adjoint sends `(x, y)` to one.
    #[test]
    fn the_diagonal_has_a_right_adjoint_exactly_with_binary_products(c in tiny()) {
        let cc = construct::product(&c, &c).unwrap();
        let (n, m) = (c.n_objects(), c.n_arrows());
        let diag = Functor {
            objects: c.objects().map(|x| o(x.index() * n + x.index())).collect(),
            arrows: c.arrows().map(|a| ArrowId::from_u32((a.index() * m + a.index()) as u32)).collect(),
        };
        for (which, side) in [(Which::Right, Side::Limit), (Which::Left, Side::Colimit)] {
            let mut all = true;
            for x in 0..n {
                for y in 0..n {
                    let (j, dd) = shapes::pair(&c, o(x), o(y)).unwrap();
                    let ans = explicit_limit(&j, &c, &dd, side, &Budget::unlimited()).unwrap();
                    all &= matches!(ans, LimitAnswer::Exists(_));
                }
            }
            match explicit_adjoint(&c, &cc, &diag, which, &Budget::unlimited()).unwrap() {
                ExplicitAdjointAnswer::Exists(adj) => {
                    prop_assert!(all, "{which:?}");
                    prop_assert!(hand_check(&c, &cc, &diag, which, &adj));
                    // G(x, y) is a product (coproduct) of x and y.
                    for x in 0..n {
                        for y in 0..n {
                            let (j, dd) = shapes::pair(&c, o(x), o(y)).unwrap();
                            if let LimitAnswer::Exists(cone) = explicit_limit(&j, &c, &dd, side, &Budget::unlimited()).unwrap() {
                                let g = adj.functor.objects[x * n + y];
                                // Isomorphic apexes: arrows both ways (enough to tell apart
                                // most wrong choices; the kernel checked the triangles).
                                prop_assert!(!hom(&c, g, cone.apex).is_empty() && !hom(&c, cone.apex, g).is_empty());
                            }
                        }
                    }
                }
                ExplicitAdjointAnswer::NoAdjoint(why) => {
                    prop_assert!(!all, "{which:?}: {why:?}");
                    let (x, y) = (why.at.index() / n, why.at.index() % n);
                    let (j, dd) = shapes::pair(&c, o(x), o(y)).unwrap();
                    let ans = explicit_limit(&j, &c, &dd, side, &Budget::unlimited()).unwrap();
                    prop_assert!(!matches!(ans, LimitAnswer::Exists(_)), "({x}, {y})");
                }
                other => prop_assert!(false, "{other:?}"),
            }
        }
    }

    /// `C → 1` has a right (left) adjoint exactly when `C` has a terminal (initial) object.
    #[test]
    fn to_the_point_exactly_with_a_terminal_object(c in tiny()) {
        let one = construct::cyclic_group(1).unwrap();
        let f = Functor {
            objects: vec![o(0); c.n_objects()],
            arrows: vec![ArrowId::from_u32(0); c.n_arrows()],
        };
        for (which, side) in [(Which::Right, Side::Limit), (Which::Left, Side::Colimit)] {
            let (j, dd) = shapes::empty(&c).unwrap();
            let lim = explicit_limit(&j, &c, &dd, side, &Budget::unlimited()).unwrap();
            let ans = explicit_adjoint(&c, &one, &f, which, &Budget::unlimited()).unwrap();
            match (&lim, &ans) {
                (LimitAnswer::Exists(cone), ExplicitAdjointAnswer::Exists(adj)) => {
                    let g = adj.functor.objects[0];
                    prop_assert!(!hom(&c, g, cone.apex).is_empty() && !hom(&c, cone.apex, g).is_empty());
                }
                (LimitAnswer::NoLimit(_), ExplicitAdjointAnswer::NoAdjoint(why)) => {
                    prop_assert_eq!(why.at, o(0));
                }
                _ => prop_assert!(false, "{which:?}: {lim:?} against {ans:?}"),
            }
        }
    }

    /// A budget that runs out is undecided, never "no"; a large enough one gives the answer of
    /// the unlimited search.
    #[test]
    fn a_budget_is_undecided_or_the_same_answer(c in tiny(), n in 1u64..40) {
        let cc = construct::product(&c, &c).unwrap();
        let (k, m) = (c.n_objects(), c.n_arrows());
        let diag = Functor {
            objects: c.objects().map(|x| o(x.index() * k + x.index())).collect(),
            arrows: c.arrows().map(|a| ArrowId::from_u32((a.index() * m + a.index()) as u32)).collect(),
        };
        let full = explicit_adjoint(&c, &cc, &diag, Which::Right, &Budget::unlimited()).unwrap();
        let cut = explicit_adjoint(&c, &cc, &diag, Which::Right, &Budget::new(Some(n), None)).unwrap();
        match &cut {
            ExplicitAdjointAnswer::Undecided(p) => {
                prop_assert!(p.steps <= n, "{p:?}");
                prop_assert!(p.objects_done <= cc.n_objects());
            }
            other => prop_assert_eq!(other, &full),
        }
        let none = explicit_adjoint(&c, &cc, &diag, Which::Left, &Budget::new(None, Some(Duration::ZERO))).unwrap();
        prop_assert!(matches!(none, ExplicitAdjointAnswer::Undecided(_)), "{none:?}");
    }
}

/// A map that is not a functor is refused (exit status 2 at the command line), not answered.
#[test]
fn a_map_that_is_not_a_functor_is_rejected() {
    let c = construct::cyclic_group(2).unwrap();
    let one = construct::cyclic_group(1).unwrap();
    let bad = Functor {
        objects: vec![o(0)],
        arrows: vec![ArrowId::from_u32(0)],
    };
    let e = explicit_adjoint(&c, &one, &bad, Which::Right, &Budget::unlimited()).unwrap_err();
    assert!(e.0.contains("not a functor"), "{e}");
    // From Z/2 to itself, the identity is its own adjoint; the involution as the unit with the
    // identity as the counit breaks the triangles.
    let id = Functor::identity(&c);
    let ans = explicit_adjoint(&c, &c, &id, Which::Right, &Budget::unlimited()).unwrap();
    let ExplicitAdjointAnswer::Exists(adj) = ans else {
        panic!("{ans:?}")
    };
    assert!(check_adjunction(&c, &c, &id, &adj.functor, &adj.unit, &adj.counit).is_ok());
    let s = c.arrows().find(|&a| a != c.identity(o(0))).unwrap();
    let wrong = NaturalTransformation {
        components: vec![if adj.unit.components[0] == s {
            c.identity(o(0))
        } else {
            s
        }],
    };
    let e = check_adjunction(&c, &c, &id, &adj.functor, &wrong, &adj.counit).unwrap_err();
    assert_eq!(e.kind(), "left_triangle");
}

fn cat(args: &[&str]) -> (i32, String, String) {
    run(EXE, args)
}

/// The shipped examples: exit statuses, the names in the output and the JSON document.
#[test]
fn the_command_answers_the_shipped_examples() {
    let cases: &[(&str, &str, i32, &str)] = &[
        ("diagonal", "--right", 0, "XY ↦ X"),
        ("diagonal", "--left", 0, "XY ↦ Y"),
        ("walk_to_point", "--right", 0, "* ↦ Y"),
        ("walk_to_point", "--left", 0, "* ↦ X"),
        (
            "twocones_to_point",
            "--right",
            1,
            "at *: no universal arrow: none of the 4 candidates is universal",
        ),
        ("twocones_to_point", "--left", 1, "for 0 arrows h: A → B"),
        (
            "pair_diagonal",
            "--right",
            1,
            "at lr: no universal arrow: there is no arrow F c → lr",
        ),
        (
            "pair_diagonal",
            "--left",
            1,
            "there is no arrow lr → F c for any object c",
        ),
    ];
    for &(entry, side, code, text) in cases {
        let f = format!("{A}#{entry}");
        let (c, out, err) = cat(&["adjoint", &f, side]);
        assert_eq!(c, code, "{entry} {side}: {out}{err}");
        assert!(out.contains(text), "{entry} {side}: {out}");
    }
    let (c, out, err) = cat(&["adjoint", &format!("{A}#diagonal"), "--right", "--json"]);
    assert_eq!(c, 0, "{out}{err}");
    let v = last_json(&out);
    assert_eq!(v["kind"], "explicit");
    assert_eq!(v["exists"], true);
    assert_eq!(v["adjoint"]["kind"], "functor");
    assert_eq!(v["adjoint"]["source"], "WalkSquare");
    assert_eq!(v["adjoint"]["target"], "Walk");
    assert_eq!(v["adjoint"]["objects"]["YX"], "X");
    assert_eq!(v["adjoint"]["arrows"]["y_a"], "a");
    assert_eq!(v["unit_components"]["X"], "1_X");
    assert_eq!(v["counit_components"]["XY"], "x_a");
    let (c, out, _) = cat(&["adjoint", &format!("{A}#pair_diagonal"), "--left", "--json"]);
    assert_eq!(c, 1);
    let v = last_json(&out);
    assert_eq!(v["exists"], false);
    assert!(v["reason"].as_str().unwrap().contains("at lr"), "{v}");
    // The equivalence of theories/iso_objects.json has adjoints on both sides.
    for side in ["--right", "--left"] {
        let (c, out, err) = cat(&["adjoint", "theories/iso_objects.json#collapse", side]);
        assert_eq!(c, 0, "{out}{err}");
    }
}

/// The printed adjoint is a functor entry of the file: pasted in, `catcheck check` accepts it.
#[test]
fn the_explicit_adjoint_is_a_functor_entry_of_the_file() {
    let (_, out, _) = cat(&["adjoint", &format!("{A}#diagonal"), "--left", "--json"]);
    let g = last_json(&out)["adjoint"].clone();
    let p = catcheck_gen::cli::with_entries(
        A,
        [g],
        &catcheck_gen::files::fresh_dir("adjoint-explicit-entry"),
        "with_adjoint.json",
    );
    let (c, out, err) = cat(&["check", p.to_str().unwrap()]);
    assert_eq!(c, 0, "{out}{err}");
    assert!(
        out.contains("diagonal_left_adjoint: functor WalkSquare → Walk: valid"),
        "{out}"
    );
}

/// The budget at the command line: `--max-nodes 1` is undecided (exit status 3) with how far
/// it got.
#[test]
fn the_command_is_undecided_when_the_budget_runs_out() {
    let f = format!("{A}#diagonal");
    let (c, out, err) = cat(&["adjoint", &f, "--right", "--max-nodes", "1", "--json"]);
    assert_eq!(c, 3, "{out}{err}");
    let v = last_json(&out);
    assert_eq!(v["undecided"], true, "{v}");
    assert_eq!(v["phase"], "search", "{v}");
    let reason = v["reason"].as_str().unwrap();
    assert!(reason.contains("--max-nodes 1"), "{reason}");
    assert!(reason.contains("of 4 objects of the target"), "{reason}");
}
