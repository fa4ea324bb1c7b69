//! catcheck verifies finite categories exactly and applies them to soft robotics.
//!
//! The architecture follows a trust boundary: [`core`] is a small, plain checking core
//! (categories, functors, natural transformations and their checks); everything else computes
//! answers (theory files, search, counts, simulations) and hands its witnesses to the core.
//!
//! Search, isomorphism, skeletons, equivalence and canonical forms take checked categories: a
//! composition table becomes a [`core::Category`] only through a kernel check (of its axioms, or
//! of an isomorphism from a category already checked), and
//! the constructions of [`construct`] return checked categories.
//!
//! The commonest path: a theory file's JSON text, read into checked categories, compared.
//!
//! ```
//! use catcheck::core::Checked;
//! use catcheck::search::equivalence::{any_equivalence, AnyEquivalence};
//! use catcheck::search::iso::Decision;
//! use catcheck::search::Budget;
//! use catcheck::theory::{parse_str_within, Kinds};
//!
//! // Two isomorphic objects a ≅ b, written once as a table and once as a preorder, and a
//! // category with one object.
//! let text = r#"{ "catcheck": 1, "entries": [
//!   { "kind": "category", "name": "Pair", "objects": ["a", "b"],
//!     "arrows": [["f", "a", "b"], ["g", "b", "a"]],
//!     "composition": [["g", "f", "1_a"], ["f", "g", "1_b"]] },
//!   { "kind": "thin", "name": "Twins", "objects": ["a", "b"], "relation": [["a", "b"], ["b", "a"]] },
//!   { "kind": "category", "name": "Point", "objects": ["*"], "arrows": [] } ] }"#;
//! // Every read takes its limits; this one has none.
//! let theory = parse_str_within(text, "example.json", &Kinds::basic(), &Budget::unlimited()).unwrap();
//! // Only the kernel's axiom check makes a `Checked` category (an invalid table is refused
//! // here, with its counterexample).
//! let check = |name: &str| theory.category(name).unwrap().check().unwrap();
//! let (pair, twins, point) = (check("Pair"), check("Twins"), check("Point"));
//! assert!(matches!(twins, Checked::Thin(_)));
//!
//! // Pair ≃ Point, with a witness (F, G and the natural isomorphisms) the kernel re-checked.
//! let ans = any_equivalence(&pair, &point, &Budget::unlimited()).unwrap();
//! assert!(matches!(ans.decision, Decision::Yes(AnyEquivalence::Explicit(_))));
//! // The explicit table and the preorder are the same category up to equivalence.
//! let ans = any_equivalence(&pair, &twins, &Budget::unlimited()).unwrap();
//! assert_eq!(ans.decision.as_bool(), Some(true));
//! ```
//!
//! Categories can also be built in code ([`construct`]), and compared up to isomorphism:
//!
//! ```
//! use catcheck::construct::{cyclic_group, product_group};
//! use catcheck::core::{ArrowId, Category, FiniteCategory, ObjId};
//! use catcheck::search::{iso::isomorphism, Budget};
//! // Z6 ≅ Z2 × Z3, with a witness the kernel re-checked.
//! let ans = isomorphism(&cyclic_group(6).unwrap(), &product_group(2, 3).unwrap(), &Budget::unlimited()).unwrap();
//! assert_eq!(ans.decision.as_bool(), Some(true));
//! // A table whose composite x∘x is missing is refused with its violation.
//! let mut t = FiniteCategory::new(1, vec![ObjId::from_u32(0); 2], vec![ObjId::from_u32(0); 2],
//!     vec![ArrowId::from_u32(0)]).unwrap();
//! t.fill_identity_composites();
//! let e = Category::new(t).unwrap_err();
//! assert_eq!(e.report.violations[0].kind(), "missing_composite");
//! ```
//!
//! | module | what |
//! |---|---|
//! | [`core`] | explicit and thin categories, functors, natural transformations, the checks |
//! | [`theory`] | the JSON theory-file format and the composition-table format |
//! | [`chart`] | charts as SVG text: the Fig. 4 panels, the accuracy and benchmark charts |
//! | [`check`] | the verdicts of `catcheck check`, entry by entry |
//! | [`construct`] | constructions of categories (posets, groups, free categories, products, ...) |
//! | [`hasse`] | the Hasse diagram (covering pairs) of the poset of components of a preorder |
//! | [`count`] | exact and approximate counts of states and transitions of the block model (Fig. 4E) |
//! | [`gripper`] | the gripper simulator of Section 3: Fig. 4, calibration, generated transition systems |
//! | [`mob`] | categories of mobility, the block model, composites, Definitions 9-14 |
//! | [`budget`] | limits on long work: a node or step limit, a wall-clock deadline, a stop flag |
//! | [`search`] | functor search, isomorphism, skeletons, equivalence, functor categories, certificates |
//! | [`canon`] | canonical forms of explicit categories (equal exactly for isomorphic ones) |
//! | [`enumerate`] | every category with n arrows, once up to isomorphism |
//! | [`universal`] | limits and colimits of diagrams, adjoints of monotone maps, re-checked by the kernel |
//! | [`output`] | output files that are whole or absent (a temporary renamed on commit) |
//! | [`output_path`] | where outputs go (`-`: standard output), checked against the inputs before any work |
//! | [`status`] | exit statuses of the command-line programs |
//! | `progress` | the progress bar of the long commands (feature `progress`, on with `cli`) |

#![deny(missing_docs)]
// The reference checks are written as the plain index loops of the definitions, on purpose.
#![allow(clippy::needless_range_loop)]

pub mod budget;
pub mod canon;
pub mod chart;
pub mod check;
pub mod construct;
/// The checking kernel, re-exported from the `catcheck-core` crate.
pub use catcheck_core as core;
pub mod count;
pub mod enumerate;
pub mod gripper;
pub mod hasse;
pub mod memory;
pub mod mob;
pub mod output;
pub mod output_path;
#[cfg(feature = "progress")]
pub mod progress;
pub mod search;
pub mod status;
pub mod theory;
pub mod universal;

/// The version of the `catcheck` package (`CARGO_PKG_VERSION`): the `catcheck_version` key of
/// every `--json` document of `catcheck` and `catcheck-bench` (GUIDE.md, "JSON output").
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
