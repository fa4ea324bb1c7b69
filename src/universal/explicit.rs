//! Limits and colimits in explicit categories, decided by the kernel.
//!
//! The search takes every cone (cocone) over the diagram in turn as a candidate, listed by the
//! kernel (`catcheck_core::universal::for_each_cone`, for every object of `C` as apex): a
//! candidate is refuted by the first cone of a second listing that does not factor through it
//! by exactly one arrow (the kernel's `factorizations`), and the first candidate no cone
//! refutes is re-checked by the kernel's `check_limit` before it is returned. Both listings are
//! lazy, so memory is a few cones however many there are (the first refutations are kept for
//! the reason, and the count of all).
//! A limit is unique up to unique isomorphism, so the first one found is as good as any.
//!
//! Work: `N` cones, `N²` factorization counts of at most `|hom|` arrows each, in the worst
//! case. Every cone listed and every count is a step of the budget; when it runs out the answer
//! is [`LimitAnswer::Undecided`] with how far it got.

use crate::budget::Budget;
use crate::core::functor::{check_functor, Functor};
use crate::core::universal::{check_limit, factorizations, for_each_cone, show_cone, Cone, Side};
use crate::core::{Category, FiniteCategory};

use super::Rejected;

/// How many refutations [`NoLimit::NotUniversal`] keeps (the count covers them all).
pub const KEPT_REFUTATIONS: usize = 3;

/// Why a diagram has no limit (colimit) in an explicit category.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum NoLimit {
    /// There is no cone (cocone) over the diagram at all.
    NoCone,
    /// Every cone is refuted: for each, a cone that factors through it by 0 or 2 and more
    /// arrows.
    NotUniversal {
        /// The number of cones (each refuted).
        cones: u64,
        /// `(candidate, refuting cone, number of factorizations)` for the first
        /// [`KEPT_REFUTATIONS`] cones, in listing order (memory stays bounded however many
        /// cones there are).
        refutations: Vec<(Cone, Cone, usize)>,
    },
}

impl NoLimit {
    /// The reason in words, with the refutations kept spelled out.
    pub fn describe(&self, j: &FiniteCategory, c: &FiniteCategory, side: Side) -> String {
        let word = side.cone_word();
        match self {
            NoLimit::NoCone => format!("no {word} at all: no object of the category has {word} legs that commute with the diagram"),
            NoLimit::NotUniversal { cones, refutations } => {
                let mut parts: Vec<String> = refutations
                    .iter()
                    .map(|(cand, other, n)| {
                        format!(
                            "{} factors through {} by {n} arrows",
                            show_cone(j, c, other),
                            show_cone(j, c, cand)
                        )
                    })
                    .collect();
                if *cones > refutations.len() as u64 {
                    parts.push(format!("... ({} more)", cones - refutations.len() as u64));
                }
                format!("none of the {cones} {word}s is universal: {}", parts.join("; "))
            }
        }
    }
}

/// The answer of [`explicit_limit`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum LimitAnswer {
    /// The limit (colimit) cone, re-checked by the kernel.
    Exists(Cone),
    /// There is none, and why.
    NoLimit(NoLimit),
    /// The budget ran out first.
    Undecided {
        /// The candidate cones taken so far.
        cones: u64,
        /// The candidates refuted so far.
        refuted: u64,
        /// The steps taken (cones listed and factorizations counted).
        steps: u64,
    },
}

/// The limit (for [`Side::Colimit`], the colimit) of the diagram `d: j → c`. A diagram that is
/// not a functor, or an answer the kernel rejects, is [`Rejected`].
pub fn explicit_limit(
    j: &Category,
    c: &Category,
    d: &Functor,
    side: Side,
    budget: &Budget,
) -> Result<LimitAnswer, Rejected> {
    let (jt, ct) = (j.table(), c.table());
    if let Some(v) = check_functor(jt, ct, d, 1).into_iter().next() {
        return Err(Rejected(format!(
            "the diagram is not a functor: {}",
            v.describe(jt, ct, d)
        )));
    }
    let mut steps = 0u64;
    let mut cones = 0u64;
    let mut refutations = Vec::new();
    let mut refuted_n = 0u64;
    let mut out_of_budget = false;
    let mut found: Option<Cone> = None;
    // Candidates and the cones that test them are both listed by the kernel, lazily: memory
    // is a few cones, however many there are.
    for x in ct.objects() {
        let done = for_each_cone(jt, ct, d, side, x, &mut |cand| {
            steps += 1;
            if budget.exhausted(steps) {
                out_of_budget = true;
                return false;
            }
            cones += 1;
            let mut refuted: Option<(Cone, usize)> = None;
            for y in ct.objects() {
                let all = for_each_cone(jt, ct, d, side, y, &mut |other| {
                    steps += 1;
                    if budget.exhausted(steps) {
                        out_of_budget = true;
                        return false;
                    }
                    let n = factorizations(ct, side, cand, other);
                    if n != 1 {
                        refuted = Some((other.clone(), n));
                        return false;
                    }
                    true
                });
                if !all {
                    break;
                }
            }
            if out_of_budget {
                return false;
            }
            match refuted {
                Some((other, n)) => {
                    refuted_n += 1;
                    if refutations.len() < KEPT_REFUTATIONS {
                        refutations.push((cand.clone(), other, n));
                    }
                    true
                }
                None => {
                    found = Some(cand.clone());
                    false
                }
            }
        });
        if !done {
            break;
        }
    }
    let undecided = |steps: u64| LimitAnswer::Undecided {
        cones,
        refuted: refuted_n,
        steps,
    };
    if out_of_budget {
        return Ok(undecided(steps));
    }
    let Some(cand) = found else {
        return Ok(LimitAnswer::NoLimit(if cones == 0 {
            NoLimit::NoCone
        } else {
            NoLimit::NotUniversal { cones, refutations }
        }));
    };
    // The kernel decides: its brute force lists the cones again itself.
    let mut kernel_steps = 0u64;
    let verdict = check_limit(jt, ct, d, side, &cand, &mut || {
        kernel_steps += 1;
        budget.exhausted(steps + kernel_steps)
    });
    match verdict {
        Ok(()) => Ok(LimitAnswer::Exists(cand)),
        Err(crate::core::ConeViolation::Stopped { .. }) => Ok(undecided(steps + kernel_steps)),
        Err(v) => Err(Rejected(format!(
            "internal error: the kernel rejects the {} found: {}",
            side.word(),
            v.describe(jt, ct, d, side, &cand)
        ))),
    }
}
