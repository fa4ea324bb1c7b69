//! Search above the checking core: functors, isomorphism, skeletons, equivalence, functor
//! categories and certificates (docs/semantics.md section 2).
//!
//! Everything here computes answers; nothing here is trusted. Every positive answer carries a
//! witness (functors, components of natural isomorphisms, or object maps between thin
//! categories) that is handed to [`crate::core`] and re-checked before it is returned; a failed
//! re-check is returned as an error whose message starts with `bug:`, never as an answer.
//! Every negative answer says why (an invariant that differs, or an exhausted search), and a
//! search that hits its [`Budget`] says "undecided" and how far it got.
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
//! | [`emit`] | writing categories as theory-file entries |
//! | [`nauty`] | encoding categories as coloured graphs for nauty and Traces (tests, benchmark) |

pub mod backtrack;
pub mod budget;
pub mod candidate;
pub mod certificate;
pub mod emit;
pub mod equivalence;
pub mod funcat;
pub mod functors;
pub mod invariants;
pub mod iso;
pub mod nauty;
pub mod props;
pub mod skeleton;
pub mod thin;

pub use budget::{Budget, Completion, SearchStats};
