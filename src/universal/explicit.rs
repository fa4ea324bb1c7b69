//! Limits and colimits in explicit categories, decided by the kernel.
//!
//! The search lists every cone (cocone) over the diagram with the kernel's own listing
//! (`catcheck_core::universal::for_each_cone`, for every object of `C` as apex), then takes the
//! cones one at a time as candidates: a candidate is refuted by the first listed cone that does
//! not factor through it by exactly one arrow (the kernel's `factorizations`), and the first
//! candidate no cone refutes is re-checked by the kernel's `check_limit` before it is returned.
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

/// Why a diagram has no limit (colimit) in an explicit category.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum NoLimit {
    /// There is no cone (cocone) over the diagram at all.
    NoCone,
    /// Every cone is refuted: for each, a cone that factors through it by 0 or 2 and more
    /// arrows.
    NotUniversal {
        /// `(candidate, refuting cone, number of factorizations)`, one per cone, in listing
        /// order.
        refutations: Vec<(Cone, Cone, usize)>,
    },
}

impl NoLimit {
    /// The reason in words, with at most `show` refutations spelled out.
    pub fn describe(&self, j: &FiniteCategory, c: &FiniteCategory, side: Side, show: usize) -> String {
        let word = side.cone_word();
        match self {
            NoLimit::NoCone => format!("no {word} at all: no object of the category has {word} legs that commute with the diagram"),
            NoLimit::NotUniversal { refutations } => {
                let mut parts: Vec<String> = refutations
                    .iter()
                    .take(show)
                    .map(|(cand, other, n)| {
                        format!(
                            "{} factors through {} by {n} arrows",
                            show_cone(j, c, other),
                            show_cone(j, c, cand)
                        )
                    })
                    .collect();
                if refutations.len() > show {
                    parts.push(format!("... ({} more)", refutations.len() - show));
                }
                format!(
                    "none of the {} {word}s is universal: {}",
                    refutations.len(),
                    parts.join("; ")
                )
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
        /// The cones listed so far.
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
    let mut cones: Vec<Cone> = Vec::new();
    let mut out_of_budget = false;
    for x in ct.objects() {
        let done = for_each_cone(jt, ct, d, side, x, &mut |cone| {
            steps += 1;
            if budget.exhausted(steps) {
                out_of_budget = true;
                return false;
            }
            cones.push(cone.clone());
            true
        });
        if !done {
            break;
        }
    }
    let undecided = |cones: usize, refuted: usize, steps: u64| LimitAnswer::Undecided {
        cones: cones as u64,
        refuted: refuted as u64,
        steps,
    };
    if out_of_budget {
        return Ok(undecided(cones.len(), 0, steps));
    }
    if cones.is_empty() {
        return Ok(LimitAnswer::NoLimit(NoLimit::NoCone));
    }
    let mut refutations = Vec::new();
    for cand in &cones {
        let mut refuted = None;
        for other in &cones {
            steps += 1;
            if budget.exhausted(steps) {
                return Ok(undecided(cones.len(), refutations.len(), steps));
            }
            let n = factorizations(ct, side, cand, other);
            if n != 1 {
                refuted = Some((other.clone(), n));
                break;
            }
        }
        match refuted {
            Some((other, n)) => refutations.push((cand.clone(), other, n)),
            None => {
                // The kernel decides: its brute force lists the cones again itself.
                let mut kernel_steps = 0u64;
                let verdict = check_limit(jt, ct, d, side, cand, &mut || {
                    kernel_steps += 1;
                    budget.exhausted(steps + kernel_steps)
                });
                return match verdict {
                    Ok(()) => Ok(LimitAnswer::Exists(cand.clone())),
                    Err(crate::core::ConeViolation::Stopped { .. }) => {
                        Ok(undecided(cones.len(), refutations.len(), steps + kernel_steps))
                    }
                    Err(v) => Err(Rejected(format!(
                        "internal error: the kernel rejects the {} found: {}",
                        side.word(),
                        v.describe(jt, ct, d, side, cand)
                    ))),
                };
            }
        }
    }
    Ok(LimitAnswer::NoLimit(NoLimit::NotUniversal { refutations }))
}
