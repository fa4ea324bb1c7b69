//! proptest strategies of categories valid by construction: posets, cyclic and product groups,
//! free categories on small DAGs, monoids of transformations of a small set, products,
//! opposites and disjoint unions of those, and random relabellings.
//!
//! The strategies are kept small (a few hundred arrows at most) so that the reference checks
//! stay fast; [`cases`] scales the number of cases with `CATCHECK_HEAVY=1`. A strategy's shape
//! is part of the replay format of the `tests/proptest-regressions/*.txt` files: changing it changes what
//! a stored seed replays.

use catcheck::construct;
use catcheck_core::thin::Preorder;
use catcheck_core::Category;
use proptest::prelude::*;

/// A random relation on `n` objects.
pub fn relation(
    max_n: usize,
    max_edges: usize,
) -> impl Strategy<Value = (usize, Vec<(usize, usize)>)> {
    (1..=max_n).prop_flat_map(move |n| {
        (
            Just(n),
            proptest::collection::vec((0..n, 0..n), 0..=max_edges),
        )
    })
}

/// A random preorder.
pub fn preorder(max_n: usize) -> impl Strategy<Value = Preorder> {
    relation(max_n, 2 * max_n)
        .prop_map(|(n, e)| Preorder::from_relation(n, &e).expect("valid relation"))
}

/// A poset or preorder as an explicit category.
pub fn poset_category(max_n: usize) -> impl Strategy<Value = Category> {
    preorder(max_n).prop_map(|p| construct::from_preorder(&p).expect("small"))
}

/// Cyclic and product groups.
pub fn group() -> impl Strategy<Value = Category> {
    prop_oneof![
        (1usize..=12).prop_map(|n| construct::cyclic_group(n).unwrap()),
        (1usize..=4, 1usize..=4).prop_map(|(a, b)| construct::product_group(a, b).unwrap()),
    ]
}

/// The free category on a random DAG (edges go from lower to higher index).
pub fn free_dag() -> impl Strategy<Value = Category> {
    (1usize..=4)
        .prop_flat_map(|n| (Just(n), proptest::collection::vec((0..n, 0..n), 0..=5)))
        .prop_map(|(n, es)| {
            let es: Vec<(usize, usize)> = es.into_iter().filter(|(a, b)| a < b).collect();
            construct::free_category(n, &es, 200).expect("a DAG has a finite free category")
        })
}

/// Monoids of transformations of `{0..k}` for `k <= 3`.
pub fn transformation_monoid() -> impl Strategy<Value = Category> {
    (1usize..=3)
        .prop_flat_map(|k| {
            (
                Just(k),
                proptest::collection::vec(proptest::collection::vec(0..k, k), 1..=2),
            )
        })
        .prop_map(|(k, gens)| {
            construct::transformation_monoid(k, &gens).expect("k <= 3 points: at most 27 elements")
        })
}

/// A basic construction.
pub fn basic() -> impl Strategy<Value = Category> {
    prop_oneof![
        poset_category(5),
        group(),
        free_dag(),
        transformation_monoid()
    ]
}

/// Any generated category: a basic one, or a product, opposite or disjoint union of basic ones
/// (kept small).
pub fn category() -> impl Strategy<Value = Category> {
    prop_oneof![
        3 => basic(),
        1 => basic().prop_map(|c| construct::opposite(&c)),
        1 => (basic(), basic())
            .prop_filter("small product", |(a, b)| a.n_arrows() * b.n_arrows() <= 200)
            .prop_map(|(a, b)| construct::product(&a, &b).expect("small")),
        1 => (basic(), basic()).prop_map(|(a, b)| construct::disjoint_union(&a, &b).expect("small")),
    ]
}

/// A random permutation of `0..n`.
pub fn permutation(n: usize) -> impl Strategy<Value = Vec<usize>> {
    Just((0..n).collect::<Vec<usize>>()).prop_shuffle()
}

/// A category with random permutations of its objects and arrows.
pub fn category_with_relabelling() -> impl Strategy<Value = (Category, Vec<usize>, Vec<usize>)> {
    category().prop_flat_map(|c| {
        let (n, m) = (c.n_objects(), c.n_arrows());
        (Just(c), permutation(n), permutation(m))
    })
}

/// Cases for proptest: `CATCHECK_HEAVY=1` runs 20 times more.
pub fn cases(default: u32) -> u32 {
    if std::env::var("CATCHECK_HEAVY")
        .map(|v| v == "1")
        .unwrap_or(false)
    {
        default * 20
    } else {
        default
    }
}
