//! catcheck verifies finite categories exactly and applies them to soft robotics.
//!
//! The architecture follows a trust boundary: [`core`] is a small, plain checking core
//! (categories, functors, natural transformations and their checks); everything else computes
//! answers (theory files, search, counts, simulations) and hands its witnesses to the core.
//!
//! | module | what |
//! |---|---|
//! | [`core`] | explicit and thin categories, functors, natural transformations, the checks |
//! | [`theory`] | the JSON theory-file format and the composition-table format |
//! | [`check`] | the verdicts of `catcheck check`, entry by entry |
//! | [`construct`] | constructions of categories (posets, groups, free categories, products, ...) |
//! | [`search`] | functor search, isomorphism, skeletons, equivalence, functor categories, certificates |

#![deny(missing_docs)]
// The reference checks are written as the plain index loops of the definitions, on purpose.
#![allow(clippy::needless_range_loop)]

pub mod check;
pub mod construct;
pub mod core;
pub mod search;
pub mod theory;
