//! The public constructions of `catcheck::construct` never panic on an argument they accept:
//! every bad argument is a typed error naming the construction, the argument and its value.
//! Each case here panicked (or, for the sizes, ran out of memory) before the constructions
//! returned errors.

use catcheck::construct::{
    cyclic_group, free_category, from_fn, from_preorder, monoid, product, product_group, relabel,
    transformation_monoid, ConstructError, MAX_ELEMENTS,
};
use catcheck::core::explicit::BuildError;
use catcheck::core::Preorder;

/// The error's message, for the cases whose variant is shown by it.
fn message<T: std::fmt::Debug>(r: Result<T, ConstructError>) -> String {
    r.expect_err("an error, not a value").to_string()
}

#[test]
fn a_group_of_order_zero_is_an_error() {
    let e = cyclic_group(0).unwrap_err();
    assert!(
        matches!(
            e,
            ConstructError::Zero {
                function: "cyclic_group",
                argument: "n"
            }
        ),
        "{e:?}"
    );
    assert_eq!(e.to_string(), "cyclic_group: n = 0, expected at least 1");
    assert_eq!(
        message(product_group(2, 0)),
        "product_group: m = 0, expected at least 1"
    );
    assert_eq!(
        message(product_group(0, 2)),
        "product_group: n = 0, expected at least 1"
    );
    // the smallest ones still work
    assert_eq!(cyclic_group(1).unwrap().n_arrows(), 1);
    assert_eq!(product_group(1, 1).unwrap().n_arrows(), 1);
}

#[test]
fn a_group_above_the_pair_budget_is_refused_before_it_is_built() {
    assert_eq!(MAX_ELEMENTS, 10_000);
    let e = cyclic_group(MAX_ELEMENTS + 1).unwrap_err();
    assert!(
        matches!(
            e,
            ConstructError::TooLarge {
                count: 10_001,
                limit: 10_000,
                ..
            }
        ),
        "{e:?}"
    );
    assert!(e
        .to_string()
        .starts_with("cyclic_group: at least 10001 elements"));
    // n·m overflows a usize: still an error naming the product
    let e = product_group(usize::MAX, 2).unwrap_err();
    match e {
        ConstructError::TooLarge { count, .. } => {
            assert_eq!(count, usize::MAX as u128 * 2)
        }
        other => panic!("{other:?}"),
    }
    assert!(product_group(100, 101).is_err());
}

#[test]
fn a_ragged_monoid_table_is_an_error() {
    assert_eq!(
        message(monoid(&[vec![0, 1], vec![1]], 0)),
        "monoid: table[1] has 1 entries, expected 2"
    );
    assert_eq!(
        message(monoid(&[vec![0, 1], vec![1, 0, 0]], 0)),
        "monoid: table[1] has 3 entries, expected 2"
    );
}

#[test]
fn a_monoid_entry_or_unit_out_of_range_is_an_error() {
    assert_eq!(
        message(monoid(&[vec![0, 1], vec![1, 7]], 0)),
        "monoid: table[1][1] = 7, out of range (expected below 2)"
    );
    assert_eq!(
        message(monoid(&[vec![0]], 3)),
        "monoid: unit = 3, out of range (expected below 1)"
    );
    assert_eq!(
        message(monoid(&[], 0)),
        "monoid: unit = 0, out of range (expected below 0)"
    );
    // a good table still makes Z2
    assert_eq!(monoid(&[vec![0, 1], vec![1, 0]], 0).unwrap().n_arrows(), 2);
}

#[test]
fn a_transformation_out_of_range_is_an_error() {
    assert_eq!(
        message(transformation_monoid(2, &[vec![5, 0]])),
        "transformation_monoid: generators[0][0] = 5, out of range (expected below 2)"
    );
    assert_eq!(
        message(transformation_monoid(2, &[vec![1, 0], vec![1]])),
        "transformation_monoid: generators[1] has 1 entries, expected 2"
    );
    assert_eq!(
        transformation_monoid(2, &[vec![1, 0]]).unwrap().n_arrows(),
        2
    );
    assert_eq!(transformation_monoid(0, &[vec![]]).unwrap().n_arrows(), 1);
}

#[test]
fn a_transformation_monoid_too_large_for_a_table_stops_early() {
    // the full transformation monoid on 6 points has 6^6 = 46,656 elements: refused as soon as
    // the closure passes MAX_ELEMENTS
    let gens = [
        vec![1, 2, 3, 4, 5, 0],
        vec![1, 0, 2, 3, 4, 5],
        vec![0, 0, 2, 3, 4, 5],
    ];
    let e = transformation_monoid(6, &gens).unwrap_err();
    assert!(
        matches!(
            e,
            ConstructError::TooLarge {
                function: "transformation_monoid",
                what: "elements",
                count: 10_001,
                limit: 10_000
            }
        ),
        "{e:?}"
    );
}

#[test]
fn relabelling_with_a_bad_permutation_is_an_error() {
    let c = cyclic_group(2).unwrap();
    assert_eq!(
        message(relabel(&c, &[], &[0, 1])),
        "relabel: obj_perm has 0 entries, expected 1"
    );
    assert_eq!(
        message(relabel(&c, &[0], &[0])),
        "relabel: arrow_perm has 1 entries, expected 2"
    );
    assert_eq!(
        message(relabel(&c, &[0], &[0, 5])),
        "relabel: arrow_perm[1] = 5, out of range (expected below 2)"
    );
    assert_eq!(
        message(relabel(&c, &[0], &[1, 1])),
        "relabel: arrow_perm[0] = arrow_perm[1] = 1: not a permutation"
    );
    let (r, f) = relabel(&c, &[0], &[1, 0]).unwrap();
    assert_eq!(r.n_arrows(), 2);
    assert_eq!(f.arrows[0].index(), 1);
}

#[test]
fn from_fn_with_an_index_past_the_ids_is_an_error() {
    for r in [
        from_fn(1, &[(usize::MAX, 0)], &[0], |_, _| 0),
        from_fn(1, &[(0, usize::MAX)], &[0], |_, _| 0),
    ] {
        assert!(
            matches!(
                r,
                Err(ConstructError::Build(BuildError::ObjectOutOfRange {
                    value: usize::MAX,
                    ..
                }))
            ),
            "{r:?}"
        );
    }
    for r in [
        from_fn(1, &[(0, 0)], &[usize::MAX], |_, _| 0),
        from_fn(1, &[(0, 0)], &[0], |_, _| usize::MAX),
    ] {
        assert!(
            matches!(
                r,
                Err(ConstructError::Build(BuildError::ArrowOutOfRange {
                    value: usize::MAX,
                    ..
                }))
            ),
            "{r:?}"
        );
    }
}

#[test]
fn a_free_category_edge_out_of_range_is_an_error() {
    assert_eq!(
        message(free_category(2, &[(0, 1), (0, 7)], 100)),
        "free_category: edges[1].1 = 7, out of range (expected below 2)"
    );
    assert_eq!(
        message(free_category(2, &[(9, 0)], 100)),
        "free_category: edges[0].0 = 9, out of range (expected below 2)"
    );
    assert_eq!(free_category(2, &[(0, 1)], 100).unwrap().n_arrows(), 3);
}

#[test]
fn a_product_above_the_pair_budget_is_refused_before_it_is_built() {
    // 2000^2 pairs each: the product would have 1.6e13
    let z = cyclic_group(2000).unwrap();
    let r = product(&z, &z);
    assert!(
        matches!(
            r,
            Err(ConstructError::Build(BuildError::TooLarge {
                pairs: 16_000_000_000_000,
                ..
            }))
        ),
        "{r:?}"
    );
}

#[test]
fn a_preorder_with_too_many_arrows_is_refused_before_it_is_built() {
    // one component of 20,000 objects: 4e8 arrows, above the 1e8 pairs of a table
    let n = 20_000;
    let cycle: Vec<(usize, usize)> = (0..n).map(|i| (i, (i + 1) % n)).collect();
    let p = Preorder::from_relation(n, &cycle).unwrap();
    let e = from_preorder(&p).unwrap_err();
    assert!(
        matches!(
            e,
            ConstructError::TooLarge {
                function: "from_preorder",
                what: "arrows",
                count: 400_000_000,
                ..
            }
        ),
        "{e:?}"
    );
}
