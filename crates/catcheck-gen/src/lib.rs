//! The generators of finite categories shared by every test of the catcheck workspace and by the
//! benchmarks (`catcheck-bench`): one place for each way of making an input.
//!
//! | module | what |
//! |---|---|
//! | [`strategies`] | proptest strategies of categories valid by construction (posets, groups, free categories, monoids, products, opposites, disjoint unions) and relabellings |
//! | [`random`] | seeded random generators: posets, preorders, transformation monoids, small categories of several shapes, relabellings, one-entry mutations |
//! | [`cli`] | running a program of the workspace from a test: exit status, stdout, stderr, the JSON document |
//! | [`json_contract`] | the `--json` contract of both programs: GUIDE.md's key-type table and the check of a document against it |
//! | [`families`] | fixed families: abelian and dihedral groups, two groups of order 16, semidirect products `Z_m ⋊ Z_n`, grids, the block model's category of mobility, isomorphic copies of an object |
//! | [`files`] | for the command-line tests: fresh temporary folders, their listings, generated theory files too large to ship (a discrete category of n objects) |
//!
//! ```
//! use catcheck_gen::random::{random_category, random_relabel, rng};
//! use catcheck::search::{iso::isomorphism, Budget};
//! // A seeded random category and a random relabelling of it: isomorphic, and the same seed
//! // gives the same category.
//! let c = random_category(&mut rng(7), 12);
//! let (d, _iso) = random_relabel(&mut rng(8), &c);
//! let ans = isomorphism(&c, &d, &Budget::unlimited()).unwrap();
//! assert_eq!(ans.decision.as_bool(), Some(true));
//! assert_eq!(random_category(&mut rng(7), 12).n_arrows(), c.n_arrows());
//! ```
//!
//! Design decisions:
//! - Everything is deterministic given its input: the random generators take a seeded
//!   [`rand::rngs::StdRng`] (from [`random::rng`]) and draw from it in a fixed order, so a seed
//!   names one input across runs and machines (the benchmarks print their seed), and proptest
//!   strategies replay from the `tests/proptest-regressions/*.txt` files of the test modules using them.
//! - Generators build valid categories by construction (through `catcheck::construct`); a
//!   generator never returns an invalid category, and where a construction could fail for
//!   internal reasons it panics, since a generator bug must fail the test that uses it.
//! - The crate depends on the library, never the other way round: it is a dev-dependency of the
//!   root package (integration tests) and a dependency of `catcheck-bench`, so unit tests inside
//!   `src/` cannot use it (they would see a second copy of the library's types).

#![deny(missing_docs)]

pub mod cli;
pub mod families;
pub mod files;
pub mod json_contract;
pub mod nauty;
pub mod random;
pub mod strategies;
