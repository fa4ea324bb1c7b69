//! Search above the checking core: functors, isomorphism, skeletons, equivalence, functor
//! categories and certificates (docs/semantics.md section 2).
//!
//! Everything here computes answers; nothing here is trusted. Every positive answer carries a
//! witness (functors, components of natural isomorphisms, or object maps between thin
//! categories) that is handed to [`crate::core`] and re-checked before it is returned; a failed
//! re-check is returned as [`SearchError::WitnessRejected`] (an internal error), never as an
//! answer. Every negative answer says why (an invariant that differs, or an exhausted search),
//! and a search that hits its [`Budget`] says "undecided" and how far it got.
//!
//! # Checked inputs
//!
//! Every entry point takes checked categories: [`crate::core::Category`] (an explicit table
//! the kernel has accepted), [`crate::core::Preorder`] (thin, always a category) or
//! [`crate::core::Checked`] (either). A composition table that breaks the axioms is refused by
//! [`crate::core::Category::new`] with its violation, so no search ever answers about it. A
//! bare [`crate::core::FiniteCategory`] does not compile:
//!
//! ```compile_fail
//! use catcheck::core::{ArrowId, FiniteCategory, ObjId};
//! use catcheck::search::{iso::isomorphism, Budget};
//! let mut t = FiniteCategory::new(1, vec![ObjId::from_u32(0)], vec![ObjId::from_u32(0)],
//!     vec![ArrowId::from_u32(0)]).unwrap();
//! t.fill_identity_composites();
//! // expected `&Category`, found `&FiniteCategory`
//! let _ = isomorphism(&t, &t, &Budget::unlimited());
//! ```
//!
//! The same table, checked, is accepted:
//!
//! ```
//! use catcheck::core::{ArrowId, Category, FiniteCategory, ObjId};
//! use catcheck::search::{iso::isomorphism, Budget};
//! let mut t = FiniteCategory::new(1, vec![ObjId::from_u32(0)], vec![ObjId::from_u32(0)],
//!     vec![ArrowId::from_u32(0)]).unwrap();
//! t.fill_identity_composites();
//! let c = Category::new(t).unwrap();
//! let a = isomorphism(&c, &c, &Budget::unlimited()).unwrap();
//! assert_eq!(a.decision.as_bool(), Some(true));
//! ```
//!
//! | module | what |
//! |---|---|
//! | [`functors`] | the functor search engine: generators, propagation through composition, pruning |
//! | [`invariants`] | counts, hom-set profiles, colour refinement |
//! | [`iso`] | isomorphism of categories (explicit and thin) |
//! | [`skeleton`] | skeletons of explicit categories with the equivalence witnessing them |
//! | [`equivalence`] | equivalence, decided as isomorphism of skeletons |
//! | [`candidate`] | whether a given functor is an equivalence (full, faithful, essentially surjective) |
//! | [`thin`] | the fast path for thin categories (preorders, never expanded) |
//! | [`funcat`] | functor categories `Fun(A, B)` |
//! | [`certificate`] | certificates: writing witnesses, and re-checking them with the core only |
//! | [`emit`] | writing categories as theory-file entries (typed, serialised with serde) |
//! | [`error`] | [`SearchError`]: unusable input, or a witness the kernel rejected |
//! | [`nauty`] | categories as coloured graphs, and running nauty and Traces (`dreadnaut`) on them |

pub mod backtrack;
pub mod budget;
pub mod candidate;
pub mod certificate;
pub mod emit;
pub mod equivalence;
pub mod error;
pub mod funcat;
pub mod functors;
pub mod invariants;
pub mod iso;
pub mod nauty;
pub mod props;
pub mod skeleton;
pub mod thin;

pub use budget::{with_stop_flag, Budget, Completion, SearchStats};
pub use error::SearchError;
