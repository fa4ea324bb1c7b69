//! The generators of finite categories shared by every test of the catcheck workspace and by the
//! benchmarks (`catcheck-bench`): one place for each way of making an input.
//!
//! | module | what |
//! |---|---|
//! | [`strategies`] | proptest strategies of categories valid by construction (posets, groups, free categories, monoids, products, opposites, disjoint unions) and relabellings |
//! | [`random`] | seeded random generators: posets, preorders, transformation monoids, small categories of several shapes, relabellings, one-entry mutations |
//! | [`families`] | fixed families: abelian and dihedral groups, two groups of order 16, grids, the block model's category of mobility, isomorphic copies of an object |
//!
//! Design decisions:
//! - Everything is deterministic given its input: the random generators take a seeded
//!   [`rand::rngs::StdRng`] (from [`random::rng`]) and draw from it in a fixed order, so a seed
//!   names one input across runs and machines (the benchmarks print their seed), and proptest
//!   strategies replay from the `tests/*.proptest-regressions` files of the tests using them.
//! - Generators build valid categories by construction (through `catcheck::construct`); a
//!   generator never returns an invalid category, and where a construction could fail for
//!   internal reasons it panics, since a generator bug must fail the test that uses it.
//! - The crate depends on the library, never the other way round: it is a dev-dependency of the
//!   root package (integration tests) and a dependency of `catcheck-bench`, so unit tests inside
//!   `src/` cannot use it (they would see a second copy of the library's types).

#![deny(missing_docs)]

pub mod families;
pub mod random;
pub mod strategies;
