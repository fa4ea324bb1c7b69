//! The kernel's checks of functors, natural transformations and witnesses with a stop
//! predicate: one that says stop at once gives the stopped outcome (the part and how far), one
//! that never does gives the plain verdict, and one that says stop after a while stops part way.

use std::cell::Cell;

use catcheck_core::{
    check_equivalence, check_equivalence_until, check_functor, check_functor_until,
    check_isomorphism, check_isomorphism_until, check_monotone, check_monotone_until,
    check_natural, check_natural_until, check_thin_equivalence, check_thin_equivalence_until,
    check_thin_isomorphism, check_thin_isomorphism_until, check_thin_natural,
    check_thin_natural_until, ArrowId, EquivalenceWitness, FiniteCategory, Functor, IsoWitness,
    MonotoneMap, NaturalTransformation, ObjId, Preorder,
};

/// The discrete category of `n` objects (arrows: the identities).
fn discrete(n: u32) -> FiniteCategory {
    let objs: Vec<ObjId> = (0..n).map(ObjId::from_u32).collect();
    let ids: Vec<ArrowId> = (0..n).map(ArrowId::from_u32).collect();
    let mut c = FiniteCategory::new(n as usize, objs.clone(), objs, ids).unwrap();
    c.fill_identity_composites();
    c
}

/// The chain `0 → 1 → ... → n-1`.
fn chain(n: usize) -> Preorder {
    let edges: Vec<(usize, usize)> = (1..n).map(|i| (i - 1, i)).collect();
    Preorder::from_relation(n, &edges).unwrap()
}

const N: u32 = 200_000;

fn yes() -> bool {
    true
}

fn no() -> bool {
    false
}

#[test]
fn explicit_checks_stop_at_once_and_give_the_verdict_without_stopping() {
    let c = discrete(N);
    let id = Functor::identity(&c);
    let t = NaturalTransformation {
        components: c.arrows().collect(),
    };
    let s = check_functor_until(&c, &c, &id, 1, &yes).unwrap_err();
    assert_eq!(
        (s.done, s.total, s.unit),
        (0, u64::from(N), "objects mapped")
    );
    assert_eq!(s.to_string(), "0 of 200,000 objects mapped");
    assert_eq!(
        check_functor_until(&c, &c, &id, 1, &no).unwrap(),
        check_functor(&c, &c, &id, 1)
    );
    assert!(check_functor(&c, &c, &id, 1).is_empty());
    let s = check_natural_until(&c, &c, &id, &id, &t, true, 1, &yes).unwrap_err();
    assert_eq!(s.which, "the source functor");
    assert!(check_natural_until(&c, &c, &id, &id, &t, true, 1, &no)
        .unwrap()
        .is_empty());
    assert!(check_natural(&c, &c, &id, &id, &t, true, 1).is_empty());
    let iso = IsoWitness {
        forward: id.clone(),
        backward: id.clone(),
    };
    let s = check_isomorphism_until(&c, &c, &iso, &yes).unwrap_err();
    assert_eq!(s.which, "the forward functor");
    assert!(check_isomorphism_until(&c, &c, &iso, &no).unwrap().is_ok());
    assert!(check_isomorphism(&c, &c, &iso).is_ok());
    let eq = EquivalenceWitness {
        forward: id.clone(),
        backward: id,
        unit: t.clone(),
        counit: t,
    };
    let s = check_equivalence_until(&c, &c, &eq, &yes).unwrap_err();
    assert_eq!(s.which, "the forward functor");
    assert!(check_equivalence_until(&c, &c, &eq, &no).unwrap().is_ok());
    assert!(check_equivalence(&c, &c, &eq).is_ok());
}

#[test]
fn a_rejected_witness_is_rejected_without_stopping() {
    let c = discrete(3);
    let mut bad = Functor::identity(&c);
    bad.objects.swap(0, 1);
    let iso = IsoWitness {
        forward: bad.clone(),
        backward: bad,
    };
    let e = check_isomorphism_until(&c, &c, &iso, &no)
        .unwrap()
        .unwrap_err();
    assert_eq!(Err(e), check_isomorphism(&c, &c, &iso));
}

#[test]
fn a_later_stop_says_how_far_it_got() {
    let c = discrete(N);
    let id = Functor::identity(&c);
    let t = NaturalTransformation {
        components: c.arrows().collect(),
    };
    let eq = EquivalenceWitness {
        forward: id.clone(),
        backward: id,
        unit: t.clone(),
        counit: t,
    };
    // Asked at the first step and every 65,536 after: say stop at the 40th question, well past
    // the two functors' checks (4 passes of N and N composable pairs each), in the unit's.
    let asked = Cell::new(0u32);
    let stop = || {
        asked.set(asked.get() + 1);
        asked.get() >= 40
    };
    let s = check_equivalence_until(&c, &c, &eq, &stop).unwrap_err();
    assert!(s.which.starts_with("the unit"), "{s}");
    assert!(s.done > 0 && s.done < s.total, "{s}");
}

#[test]
fn thin_checks_stop_at_once_and_give_the_verdict_without_stopping() {
    // A chain of 20,000 objects (the closure of 200,000 would pass the kernel's bit limit).
    const M: u32 = 20_000;
    let p = chain(M as usize);
    let id = MonotoneMap::identity(&p);
    let s = check_monotone_until(&p, &p, &id, 1, &yes).unwrap_err();
    assert_eq!(
        (s.done, s.total, s.unit),
        (0, u64::from(M), "objects mapped")
    );
    assert!(check_monotone_until(&p, &p, &id, 1, &no)
        .unwrap()
        .is_empty());
    assert!(check_monotone(&p, &p, &id, 1).is_empty());
    let s = check_thin_natural_until(&p, &p, &id, &id, true, 1, &yes).unwrap_err();
    assert_eq!(s.which, "the source functor");
    assert!(check_thin_natural_until(&p, &p, &id, &id, true, 1, &no)
        .unwrap()
        .is_empty());
    assert!(check_thin_natural(&p, &p, &id, &id, true, 1).is_empty());
    let s = check_thin_isomorphism_until(&p, &p, &id, &id, &yes).unwrap_err();
    assert_eq!(s.which, "the forward functor");
    assert!(check_thin_isomorphism_until(&p, &p, &id, &id, &no)
        .unwrap()
        .is_ok());
    assert!(check_thin_isomorphism(&p, &p, &id, &id).is_ok());
    let s = check_thin_equivalence_until(&p, &p, &id, &id, &yes).unwrap_err();
    assert_eq!(s.which, "the forward functor");
    assert!(check_thin_equivalence_until(&p, &p, &id, &id, &no)
        .unwrap()
        .is_ok());
    assert!(check_thin_equivalence(&p, &p, &id, &id).is_ok());
    // A map that is not monotone is refused, stop predicate or not.
    let rev = MonotoneMap {
        objects: (0..M).rev().map(ObjId::from_u32).collect(),
    };
    assert_eq!(
        check_monotone_until(&p, &p, &rev, 1, &no).unwrap(),
        check_monotone(&p, &p, &rev, 1)
    );
    assert!(!check_monotone(&p, &p, &rev, 1).is_empty());
}

/// The identity adjunction of a discrete category: stopped at once in the functor `F`, the
/// plain verdict without stopping, and after a while part way (a later part of the check);
/// a broken triangle is found without a stop.
#[test]
fn the_adjunction_check_stops() {
    use catcheck_core::{check_adjunction, check_adjunction_until};
    let c = discrete(N);
    let id = Functor::identity(&c);
    let t = NaturalTransformation {
        components: c.arrows().collect(),
    };
    let s = check_adjunction_until(&c, &c, &id, &id, &t, &t, &yes).unwrap_err();
    assert_eq!(s.which, "the functor F");
    assert_eq!(s.done, 0);
    assert_eq!(
        check_adjunction_until(&c, &c, &id, &id, &t, &t, &no).unwrap(),
        Ok(())
    );
    assert_eq!(check_adjunction(&c, &c, &id, &id, &t, &t), Ok(()));
    // Count the questions of a whole check, then say stop at the last one: the check stops in
    // its last part, the right triangle.
    let asked = Cell::new(0u32);
    let count = || {
        asked.set(asked.get() + 1);
        false
    };
    assert_eq!(
        check_adjunction_until(&c, &c, &id, &id, &t, &t, &count).unwrap(),
        Ok(())
    );
    let total = asked.get();
    asked.set(0);
    let last = || {
        asked.set(asked.get() + 1);
        asked.get() >= total
    };
    let s = check_adjunction_until(&c, &c, &id, &id, &t, &t, &last).unwrap_err();
    assert_eq!(s.which, "the triangle identities", "{s:?}");
    assert_eq!(s.unit, "objects of the right triangle", "{s:?}");
    // A small category whose identity "adjunction" has a wrong unit component.
    let small = discrete(2);
    let sid = Functor::identity(&small);
    let good = NaturalTransformation {
        components: small.arrows().collect(),
    };
    let bad = NaturalTransformation {
        components: vec![ArrowId::from_u32(1), ArrowId::from_u32(1)],
    };
    assert!(
        check_adjunction_until(&small, &small, &sid, &sid, &bad, &good, &no)
            .unwrap()
            .is_err()
    );
}
