//! Universal constructions with witnesses: limits and colimits of finite diagrams on explicit
//! and thin categories, adjoints of monotone maps (Galois connections) and of functors between
//! explicit categories (by universal arrows), comma categories and pointwise Kan extensions.
//! docs/semantics.md
//! section 2, "Limits, colimits and adjoints"; the commands are `catcheck limit`, `colimit`,
//! `product`, ..., `adjoint`, `kan` (GUIDE.md "Limits, colimits and adjoints").
//!
//! Every answer is the kernel's: a limit found is re-checked by `catcheck_core::universal`
//! (every cone factors through it by exactly one arrow, or on a preorder every lower bound is
//! below it) before it is returned; a "no limit" names what a person can check (no cone at
//! all, or for each cone another cone that does not factor through it exactly once; on a
//! preorder no bound at all, or two bounds with no bound above both). A search that runs out of
//! its budget says so ([`explicit::LimitAnswer::Undecided`]), never "no".
//!
//! | module | what |
//! |---|---|
//! | [`explicit`] | limits and colimits in explicit categories: candidate cones decided by the kernel |
//! | [`thin`] | greatest lower and least upper bounds on the components' bitsets |
//! | [`adjoint`] | right and left adjoints of monotone maps, re-checked as Galois connections |
//! | [`explicit_adjoint`] | right and left adjoints of functors between explicit categories, by universal arrows, re-checked by the kernel's triangle identities |
//! | [`shapes`] | the diagram shapes of the named limits (products, equalizers, pullbacks, ...) |
//! | [`comma`] | comma categories, slices, coslices and the categories of cones, checked by the kernel |
//! | [`kan`] | pointwise left and right Kan extensions, re-checked (functor, naturality, each pointwise colimit) |
//!
//! Design: a limit is asked for by a diagram `D: J → C` given as a kernel `Functor` and a
//! [`Side`]; the pointwise Kan extension ([`kan`]) asks for the colimits of the diagrams
//! `(K ↓ b) → A → C` on the comma categories of [`comma`] through the same functions.

pub mod adjoint;
pub mod comma;
pub mod explicit;
pub mod explicit_adjoint;
pub mod kan;
pub mod shapes;
pub mod thin;

pub use crate::core::universal::{Cone, Side};

/// An input the computation cannot take (an object out of range, a diagram that is not a
/// functor), or an answer the kernel rejected (an internal error: the command fails closed with
/// exit status 2, never printing it).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Rejected(pub String);

impl std::fmt::Display for Rejected {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Rejected {}

/// `1 cone`, `2 cones`: a count with its noun, in the singular for one.
pub(crate) fn count(n: u64, word: &str) -> String {
    if n == 1 {
        format!("1 {word}")
    } else {
        format!("{n} {word}s")
    }
}
