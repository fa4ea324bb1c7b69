//! The checked `Category`: an invalid table gives its violation and the table back, a valid one
//! passes, and the reference associativity loop and Light's test accept exactly the same
//! tables (exhaustively on small one-object tables, and on seeded random two-object tables).

use catcheck_core::axioms::{assoc_reference, generating_set};
use catcheck_core::{
    check_category, AnyCategory, ArrowId, AssocMethod, Category, Checked, FiniteCategory, ObjId,
    Preorder, Violation,
};

fn a(i: u32) -> ArrowId {
    ArrowId::from_u32(i)
}

/// One object, arrows `0..m` with identity 0, and `table[(g-1)*(m-1) + (f-1)]` as `g∘f` for the
/// non-identity arrows (`None` leaves the slot empty). Unit composites are filled in.
fn monoid(m: u32, table: &[Option<u32>]) -> FiniteCategory {
    let x = ObjId::from_u32(0);
    let n = m as usize;
    let mut t = FiniteCategory::new(1, vec![x; n], vec![x; n], vec![a(0)]).unwrap();
    t.fill_identity_composites();
    for g in 1..m {
        for f in 1..m {
            if let Some(h) = table[((g - 1) * (m - 1) + (f - 1)) as usize] {
                t.set_composite(a(g), a(f), a(h)).unwrap();
            }
        }
    }
    t
}

fn valid(t: &FiniteCategory, method: AssocMethod) -> bool {
    check_category(t, method, 1).is_valid()
}

#[test]
fn a_valid_table_passes() {
    // Z/3: a∘a = b, a∘b = b∘a = 1, b∘b = a.
    let t = monoid(3, &[Some(2), Some(0), Some(0), Some(1)]);
    let c = Category::new(t.clone()).expect("Z/3 is a category");
    assert_eq!(c.n_arrows(), 3);
    assert_eq!(c.compose(a(1), a(1)), Some(a(2)));
    assert_eq!(c.table(), &t);
    assert_eq!(AsRef::<FiniteCategory>::as_ref(&c), &t);
    let c = Category::check_with(t.clone(), AssocMethod::Reference, 10).unwrap();
    assert_eq!(c.into_table(), t);
    let checked = AnyCategory::Explicit(t).check().unwrap();
    assert_eq!((checked.n_objects(), checked.kind()), (1, "explicit"));
    match checked {
        Checked::Explicit(c) => assert_eq!(c.n_arrows(), 3),
        Checked::Thin(_) => panic!("explicit in, explicit out"),
    }
}

#[test]
fn a_thin_category_is_always_checked() {
    let p = Preorder::from_relation(3, &[(0, 1), (1, 2), (2, 1)]).unwrap();
    let c = AnyCategory::Thin(p).check().unwrap();
    assert_eq!((c.n_objects(), c.kind()), (3, "thin"));
    assert_eq!(c.view().kind(), "thin");
}

#[test]
fn an_invalid_table_gives_its_violation_and_the_table_back() {
    // a∘a = b, a∘b = a, b∘a = b, b∘b = b: (a∘a)∘a = b∘a = b but a∘(a∘a) = a∘b = a.
    let t = monoid(3, &[Some(2), Some(1), Some(2), Some(2)]);
    for method in [AssocMethod::Reference, AssocMethod::Generators] {
        let e = Category::check_with(t.clone(), method, 1).unwrap_err();
        assert_eq!(e.table, t);
        assert_eq!(e.report.violations.len(), 1);
        let Violation::NotAssociative {
            h,
            g,
            f,
            left,
            right,
            ..
        } = e.report.violations[0]
        else {
            panic!("{:?}", e.report)
        };
        assert_eq!(t.compose(t.compose(h, g).unwrap(), f), Some(left));
        assert_eq!(t.compose(h, t.compose(g, f).unwrap()), Some(right));
        assert_ne!(left, right);
        assert!(
            e.to_string()
                .starts_with("not a category: not associative: "),
            "{e}"
        );
    }
    // A hole: the error names it.
    let e = Category::new(monoid(3, &[Some(2), Some(0), None, Some(1)])).unwrap_err();
    assert_eq!(
        e.report.violations[0],
        Violation::MissingComposite { g: a(2), f: a(1) }
    );
    assert_eq!(
        e.to_string(),
        "not a category: composite 2∘1 is missing (1: 0 → 0 then 2: 0 → 0)"
    );
    let e = AnyCategory::Explicit(monoid(2, &[None]))
        .check()
        .unwrap_err();
    assert_eq!(e.report.violations[0].kind(), "missing_composite");
    // A unit law that fails, and the limit on the number of violations.
    let x = ObjId::from_u32(0);
    let mut t = FiniteCategory::new(1, vec![x; 3], vec![x; 3], vec![a(0)]).unwrap();
    for (g, f, h) in [(0, 1, 2), (1, 0, 2), (0, 2, 1), (2, 0, 1), (0, 0, 0)] {
        t.set_composite(a(g), a(f), a(h)).unwrap();
    }
    t.fill_identity_composites();
    for (g, f, h) in [(1, 1, 1), (1, 2, 1), (2, 1, 1), (2, 2, 1)] {
        t.set_composite(a(g), a(f), a(h)).unwrap();
    }
    let e = Category::check_with(t.clone(), AssocMethod::Generators, 2).unwrap_err();
    assert_eq!(e.report.violations.len(), 2);
    assert!(e.report.truncated);
    assert!(e
        .report
        .violations
        .iter()
        .all(|v| matches!(v, Violation::LeftUnit { .. } | Violation::RightUnit { .. })));
    let all = check_category(&t, AssocMethod::Generators, usize::MAX);
    assert!(!all.truncated);
    let units = all
        .violations
        .iter()
        .take_while(|v| matches!(v, Violation::LeftUnit { .. } | Violation::RightUnit { .. }))
        .count();
    assert_eq!(units, 4, "{all:?}");
}

/// Every one-object table with `m` arrows whose identity row and column are right (with
/// `holes`, also every way of leaving composites out): the two methods accept the same tables.
/// Returns the number accepted and the number of tables.
fn exhaustive(m: u32, holes: bool) -> (usize, usize) {
    let cells = ((m - 1) * (m - 1)) as usize;
    let values = m + holes as u32; // m arrows, or a hole
    let total = (values as usize).pow(cells as u32);
    let mut accepted = 0;
    for code in 0..total {
        let mut c = code;
        let table: Vec<Option<u32>> = (0..cells)
            .map(|_| {
                let v = (c % values as usize) as u32;
                c /= values as usize;
                (v < m).then_some(v)
            })
            .collect();
        let t = monoid(m, &table);
        let r = valid(&t, AssocMethod::Reference);
        assert_eq!(r, valid(&t, AssocMethod::Generators), "{table:?}");
        assert_eq!(r, Category::new(t.clone()).is_ok());
        if table.iter().all(Option::is_some) {
            let reference = assoc_reference(&t, 1).is_empty();
            assert_eq!(
                reference, r,
                "{table:?}: total tables fail only associativity"
            );
        }
        accepted += r as usize;
    }
    (accepted, total)
}

#[test]
fn reference_and_light_agree_on_every_small_monoid_table() {
    // Order 2: {1, e} is a monoid exactly when e∘e ∈ {1, e}.
    assert_eq!(exhaustive(2, true), (2, 3));
    let (three, total) = exhaustive(3, true);
    assert_eq!(total, 256);
    assert!(three > 2 && three < total, "{three}");
    let (four, total) = exhaustive(4, false);
    assert_eq!(total, 4usize.pow(9));
    assert!(four > three && four < total, "{four}");
}

/// A small deterministic generator (xorshift), so that the test needs no dependency.
struct Rng(u64);

impl Rng {
    fn below(&mut self, n: usize) -> usize {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 % n as u64) as usize
    }
}

#[test]
fn reference_and_light_agree_on_random_two_object_tables() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut kinds = std::collections::BTreeSet::new();
    for _ in 0..4000 {
        let n = 1 + rng.below(2);
        let extra = rng.below(4);
        let mut dom: Vec<ObjId> = (0..n as u32).map(ObjId::from_u32).collect();
        let mut cod = dom.clone();
        for _ in 0..extra {
            dom.push(ObjId::from_u32(rng.below(n) as u32));
            cod.push(ObjId::from_u32(rng.below(n) as u32));
        }
        let ids: Vec<ArrowId> = (0..n as u32).map(ArrowId::from_u32).collect();
        let mut t = FiniteCategory::new(n, dom, cod, ids).unwrap();
        if rng.below(4) != 0 {
            t.fill_identity_composites();
        }
        let m = t.n_arrows();
        for g in t.arrows() {
            for f in t.arrows() {
                if t.composable(g, f) && t.compose(g, f).is_none() && rng.below(10) != 0 {
                    // Mostly in the right hom-set, sometimes anywhere.
                    let right: Vec<ArrowId> = t.hom(t.dom(f), t.cod(g)).collect();
                    let h = if !right.is_empty() && rng.below(8) != 0 {
                        right[rng.below(right.len())]
                    } else {
                        ArrowId::from_u32(rng.below(m) as u32)
                    };
                    t.set_composite(g, f, h).unwrap();
                }
            }
        }
        let reference = check_category(&t, AssocMethod::Reference, 1);
        let light = check_category(&t, AssocMethod::Generators, 1);
        assert_eq!(
            reference.is_valid(),
            light.is_valid(),
            "{reference:?} {light:?}"
        );
        // The checks before associativity are shared, so the first violation's kind agrees.
        assert_eq!(
            reference.violations.first().map(Violation::kind),
            light.violations.first().map(Violation::kind)
        );
        if let Some(v) = reference.violations.first() {
            kinds.insert(v.kind());
        } else {
            kinds.insert("valid");
        }
        // A generating set generates: its closure under composition is every arrow.
        if reference.is_valid() {
            let gens = generating_set(&t);
            let mut reached: Vec<bool> = vec![false; m];
            for g in &gens {
                reached[g.index()] = true;
            }
            loop {
                let mut grew = false;
                for g in t.arrows() {
                    for f in t.arrows() {
                        if reached[g.index()] && reached[f.index()] && t.composable(g, f) {
                            let h = t.compose(g, f).unwrap();
                            if !reached[h.index()] {
                                reached[h.index()] = true;
                                grew = true;
                            }
                        }
                    }
                }
                if !grew {
                    break;
                }
            }
            assert!(reached.iter().all(|&r| r), "{gens:?} does not generate");
        }
    }
    // The generator reaches every outcome, so the agreement above is not vacuous.
    for k in [
        "valid",
        "missing_composite",
        "wrong_hom_set",
        "left_unit",
        "not_associative",
    ] {
        assert!(kinds.contains(k), "{k} never produced: {kinds:?}");
    }
}
