//! Deciding whether two finite categories are equivalent (and whether they are isomorphic).
//!
//! # Design
//!
//! `C ≃ D` exactly when their skeletons are isomorphic (docs/semantics.md section 2). With the
//! skeleton equivalences `(R_C, I_C, i)` and `(R_D, I_D, j)` of [`super::skeleton`] and an
//! isomorphism `φ: Sk C → Sk D` with inverse `ψ`, the witness is
//! `F = I_D φ R_C`, `G = I_C ψ R_D`, `η_x = i_x: x → G F x = rep(x)` and
//! `ε_y = j_y⁻¹: F G y = rep(y) → y`. It is re-checked by [`crate::core::check_equivalence`]
//! before it is returned. Thin categories: isomorphism of the posets of components
//! ([`super::thin`]), re-checked by [`crate::core::check_thin_equivalence`]. Equivalence is
//! invariant under hom-set sizes (an equivalence is full and faithful), so an explicit
//! category with a hom-set of two or more arrows is not equivalent to a thin one.

use super::budget::Budget;
use super::candidate::{
    explicit_functor_is_equivalence_until, thin_functor_is_equivalence_until, CandidateError,
};
use super::error::SearchError;
use super::iso::{any_isomorphism, as_preorder, isomorphism, Answer, AnyIso, Decision, NotThin};
use super::skeleton::skeleton_within;
use super::thin::{component_isomorphism, equivalence_from_matching, Matching};
use crate::core::functor::inverse;
use crate::core::thin_functor::{check_thin_equivalence_until, MonotoneMap};
use crate::core::{
    check_equivalence_until, Category, Checked, EquivalenceWitness, Functor, NaturalTransformation,
    Preorder,
};

/// An equivalence witness of either kind.
#[derive(Debug, Clone)]
pub enum AnyEquivalence {
    /// Between explicit categories.
    Explicit(EquivalenceWitness),
    /// Between thin categories: `F`, `G` (the natural isomorphisms are implied by
    /// reachability).
    Thin(MonotoneMap, MonotoneMap),
}

/// Decides `c ≃ d` for explicit categories. `Err` only when the kernel rejects a witness built
/// on the way ([`SearchError::WitnessRejected`], an internal error).
pub fn equivalence(
    c: &Category,
    d: &Category,
    budget: &Budget,
) -> Result<Answer<EquivalenceWitness>, SearchError> {
    let skel = |x: &Category, which: &str| match skeleton_within(x, budget) {
        Ok(r) => r.map(Ok),
        Err(s) => Ok(Err(Answer {
            decision: Decision::Undecided(format!(
                "the time limit ran out in the skeleton of the {which} category: {s}"
            )),
            nodes: 0,
        })),
    };
    let sc = match skel(c, "first")? {
        Ok(s) => s,
        Err(a) => return Ok(a),
    };
    let sd = match skel(d, "second")? {
        Ok(s) => s,
        Err(a) => return Ok(a),
    };
    if sc.category.n_objects() != sd.category.n_objects() {
        return Ok(Answer {
            decision: Decision::No(format!(
                "the skeletons have different numbers of objects: {} and {} isomorphism classes",
                sc.category.n_objects(),
                sd.category.n_objects()
            )),
            nodes: 0,
        });
    }
    let r = isomorphism(&sc.category, &sd.category, budget)?;
    let phi = match r.decision {
        Decision::Yes(w) => w,
        Decision::No(why) => {
            return Ok(Answer {
                decision: Decision::No(format!("the skeletons are not isomorphic: {why}")),
                nodes: r.nodes,
            })
        }
        Decision::Undecided(why) => {
            return Ok(Answer {
                decision: Decision::Undecided(format!("comparing the skeletons: {why}")),
                nodes: r.nodes,
            })
        }
    };
    let compose = |a: &Functor, b: &Functor, e: &Functor| -> Result<Functor, SearchError> {
        a.then(b).and_then(|ab| ab.then(e)).ok_or_else(|| {
            SearchError::rejected("the equivalence built", "the functors do not compose")
        })
    };
    let f = compose(&sc.witness.forward, &phi.forward, &sd.witness.backward)?;
    let g = compose(&sd.witness.forward, &phi.backward, &sc.witness.backward)?;
    let unit = sc.witness.unit.clone();
    let counit = NaturalTransformation {
        components: sd
            .witness
            .unit
            .components
            .iter()
            .map(|&j| {
                inverse(d, j).ok_or_else(|| {
                    SearchError::rejected("the equivalence built", "an isomorphism has no inverse")
                })
            })
            .collect::<Result<_, _>>()?,
    };
    let w = EquivalenceWitness {
        forward: f,
        backward: g,
        unit,
        counit,
    };
    let decision = match check_equivalence_until(c, d, &w, &|| budget.expired()) {
        Err(s) => Decision::Undecided(super::iso::kernel_stopped(&s)),
        Ok(v) => {
            v.map_err(|e| SearchError::rejected("the equivalence found", e))?;
            Decision::Yes(w)
        }
    };
    Ok(Answer {
        decision,
        nodes: r.nodes,
    })
}

/// Decides `p ≃ q` for thin categories. `Err` only when the kernel rejects the witness (an
/// internal error).
pub fn thin_equivalence(
    p: &Preorder,
    q: &Preorder,
    budget: &Budget,
) -> Result<Answer<(MonotoneMap, MonotoneMap)>, SearchError> {
    let (m, stats) = component_isomorphism(p, q, false, budget);
    let decision = match m {
        Matching::Found(m) => {
            let (f, g) = equivalence_from_matching(p, q, &m);
            match check_thin_equivalence_until(p, q, &f, &g, &|| budget.expired()) {
                Err(s) => Decision::Undecided(super::iso::kernel_stopped(&s)),
                Ok(r) => {
                    r.map_err(|e| SearchError::rejected("the equivalence found", e.kind()))?;
                    Decision::Yes((f, g))
                }
            }
        }
        Matching::None(r) => Decision::No(format!("the skeletons are not isomorphic: {r}")),
        Matching::Undecided(s) => Decision::Undecided(format!(
            "search budget exhausted after {} nodes comparing the skeletons",
            s.nodes
        )),
        Matching::Expired(phase) => Decision::Undecided(format!(
            "the time limit ran out comparing the skeletons, {phase}"
        )),
    };
    Ok(Answer {
        decision,
        nodes: stats.nodes,
    })
}

/// Decides `a ≃ b` for checked categories of either kind.
pub fn any_equivalence(
    a: &Checked,
    b: &Checked,
    budget: &Budget,
) -> Result<Answer<AnyEquivalence>, SearchError> {
    let thin = |r: Answer<(MonotoneMap, MonotoneMap)>| r.map(|(f, g)| AnyEquivalence::Thin(f, g));
    let mixed = |c: &Category,
                 q: &Preorder,
                 flip: bool|
     -> Result<Answer<AnyEquivalence>, SearchError> {
        match as_preorder(c) {
            Ok(p) => {
                let r = if flip {
                    thin_equivalence(q, &p, budget)?
                } else {
                    thin_equivalence(&p, q, budget)?
                };
                Ok(thin(r))
            }
            Err(NotThin::HomSet { from, to, arrows }) => Ok(Answer {
                decision: Decision::No(format!(
                    "one category is thin, the other has {arrows} arrows {} → {} (an equivalence is full and faithful, so hom-set sizes agree)",
                    c.object_name(from),
                    c.object_name(to)
                )),
                nodes: 0,
            }),
            Err(NotThin::TooLarge(e)) => Err(SearchError::PreorderTooLarge(e)),
        }
    };
    match (a, b) {
        (Checked::Explicit(c), Checked::Explicit(d)) => {
            Ok(equivalence(c, d, budget)?.map(AnyEquivalence::Explicit))
        }
        (Checked::Thin(p), Checked::Thin(q)) => Ok(thin(thin_equivalence(p, q, budget)?)),
        (Checked::Explicit(c), Checked::Thin(q)) => mixed(c, q, false),
        (Checked::Thin(p), Checked::Explicit(d)) => mixed(d, p, true),
    }
}

/// A functor named by the caller as a candidate equivalence (`catcheck equivalence` takes the
/// functor entry of the theory file between the two categories).
#[derive(Debug, Clone, Copy)]
pub enum CandidateMap<'a> {
    /// Between explicit categories.
    Explicit(&'a Functor),
    /// Between thin categories.
    Thin(&'a MonotoneMap),
}

/// Equivalence and isomorphism of two categories, with the verdict on a candidate functor.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// `a ≃ b`: the candidate itself when it is an equivalence (0 nodes), else the search.
    pub equivalence: Answer<AnyEquivalence>,
    /// `a ≅ b` (not searched when they are not equivalent).
    pub isomorphism: Decision<AnyIso>,
    /// Whether the candidate is an equivalence: the witness built from it, or why not.
    pub candidate: Option<Result<AnyEquivalence, CandidateError>>,
}

/// Decides `a ≃ b` and `a ≅ b`, using `candidate` as the witness when it is an equivalence
/// ([`super::candidate`]). A candidate of the other kind than the categories is
/// [`CandidateError::NotAFunctor`]. `Err` only for an internal error (a witness the kernel
/// rejected).
pub fn compare(
    a: &Checked,
    b: &Checked,
    candidate: Option<CandidateMap<'_>>,
    budget: &Budget,
) -> Result<Comparison, SearchError> {
    let stop = || budget.expired();
    let verdict = candidate.map(|m| match (m, a, b) {
        (CandidateMap::Thin(f), Checked::Thin(p), Checked::Thin(q)) => {
            thin_functor_is_equivalence_until(p, q, f, &stop)
                .map(|g| AnyEquivalence::Thin(f.clone(), g))
        }
        (CandidateMap::Explicit(f), Checked::Explicit(c), Checked::Explicit(d)) => {
            explicit_functor_is_equivalence_until(c, d, f, &stop).map(AnyEquivalence::Explicit)
        }
        _ => Err(CandidateError::NotAFunctor(
            "a functor between categories of the other kind (explicit, thin)".into(),
        )),
    });
    if let Some(Err(e)) = &verdict {
        if e.is_internal() {
            return Err(SearchError::rejected(
                "the witness built from the candidate",
                e,
            ));
        }
    }
    let equivalence = match &verdict {
        Some(Ok(w)) => Answer {
            decision: Decision::Yes(w.clone()),
            nodes: 0,
        },
        _ => any_equivalence(a, b, budget)?,
    };
    let isomorphism = match &equivalence.decision {
        Decision::No(why) => Decision::No(format!("not equivalent, so not isomorphic: {why}")),
        _ => any_isomorphism(a, b, budget)?.decision,
    };
    Ok(Comparison {
        equivalence,
        isomorphism,
        candidate: verdict,
    })
}
