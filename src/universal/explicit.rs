//! Limits and colimits in explicit categories, decided by the kernel.
//!
//! The search finds the possible apexes first (the objects with an arrow to every `D j`, from
//! the arrows into the distinct `D j`), lists the cones (cocones) at each with the kernel
//! (`catcheck_core::universal::for_each_cone`) and counts them per apex. A candidate at apex `x`
//! is the limit only if every object `y` has as many arrows `y → x` as cones (each cone factors
//! once, each arrow `y → x` makes a cone): an apex whose hom-set sizes differ is refuted without
//! a factorization. Every other candidate (and the first [`KEPT_REFUTATIONS`] refuted, for the
//! reason) is refuted by the first cone of a second listing that does not factor through it by
//! exactly one arrow (the kernel's `factorizations`), and the first candidate no cone refutes
//! is re-checked by the kernel's `check_limit` before it is returned. The listings are lazy, so
//! memory is a few cones and one count per object however many cones there are.
//! A limit is unique up to unique isomorphism, so the first one found is as good as any.
//!
//! Work: linear in the arrows for the apexes, `N` cones listed, and `N` factorization counts
//! of at most `|hom|` arrows each per candidate that passes the count (`N²` only when many do).
//! Every cone listed and every count is a step of the budget, and the clock is read in every
//! loop (also where no cone is listed); when the budget runs out the answer is
//! [`LimitAnswer::Undecided`] with how far it got.

use crate::budget::Budget;
use crate::core::functor::{check_functor, Functor};
use crate::core::universal::{check_limit, factorizations, for_each_cone, show_cone, Cone, Side};
use crate::core::{Category, FiniteCategory, ObjId};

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
                let what = if *cones == 1 {
                    format!("the 1 {word} is not universal")
                } else {
                    format!("none of the {cones} {word}s is universal")
                };
                format!("{what}: {}", parts.join("; "))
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
        /// The cones counted so far (while counting them per apex), or the candidate cones
        /// taken so far (after).
        cones: u64,
        /// The candidates refuted so far.
        refuted: u64,
        /// The steps taken (cones listed and factorizations counted).
        steps: u64,
    },
}

/// The limit (for [`Side::Colimit`], the colimit) of the diagram `d: j → c`. A diagram that is
/// not a functor, or an answer the kernel rejects, is [`Rejected`].
///
/// Work: the possible apexes first (the objects with an arrow to every `D j`, found from the
/// arrows into the distinct `D j`, not by a look at every pair of an object and an object of `J`),
/// then the cones at each counted once; a candidate at apex `x` can be the limit only if every
/// object `y` has as many arrows `y → x` as cones (every cone factors through it exactly once,
/// and each arrow `y → x` makes a cone), so an apex whose hom-set sizes differ from the counts
/// is refuted without a factorization. Only the candidates that pass (and the first
/// [`KEPT_REFUTATIONS`] refuted, for the reason) are tested cone by cone. The budget is read in
/// every loop.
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
    let mut run = Run {
        jt,
        ct,
        d,
        side,
        budget,
        steps: 0,
        ops: 0,
        next_clock: 0,
    };
    let mut cones = 0u64;
    let mut refuted_n = 0u64;
    let undecided = |cones: u64, refuted: u64, steps: u64| LimitAnswer::Undecided {
        cones,
        refuted,
        steps,
    };
    let Some(apexes) = run.apexes() else {
        return Ok(undecided(0, 0, run.steps));
    };
    // The cones at each apex, counted once.
    let mut count = vec![0u64; ct.n_objects()];
    let mut listed = 0u64;
    for &x in &apexes {
        if run.clock(jt.n_objects() + jt.n_arrows()) {
            return Ok(undecided(listed, 0, run.steps));
        }
        let mut out = false;
        for_each_cone(jt, ct, d, side, x, &mut |_| {
            run.steps += 1;
            if budget.exhausted(run.steps) {
                out = true;
                return false;
            }
            count[x.index()] += 1;
            listed += 1;
            true
        });
        if out {
            return Ok(undecided(listed, 0, run.steps));
        }
    }
    let support = apexes.iter().filter(|x| count[x.index()] > 0).count();
    let mut refutations = Vec::new();
    let mut found: Option<Cone> = None;
    // Arrows `y → x` (in the view) per `y`, for the apex `x` at hand.
    let mut homs = vec![(u32::MAX, 0u64); ct.n_objects()];
    for (i, &x) in apexes.iter().enumerate() {
        let n_here = count[x.index()];
        if n_here == 0 {
            continue;
        }
        let Some(sizes_fit) = run.sizes_fit(x, i as u32, &count, support, &mut homs) else {
            return Ok(undecided(cones, refuted_n, run.steps));
        };
        if !sizes_fit && refutations.len() >= KEPT_REFUTATIONS {
            cones += n_here;
            refuted_n += n_here;
            continue;
        }
        let mut out = false;
        let mut skipped = 0u64;
        for_each_cone(jt, ct, d, side, x, &mut |cand| {
            if !sizes_fit && refutations.len() >= KEPT_REFUTATIONS {
                // Refuted by the counts: only the reason's first few are spelled out.
                skipped += 1;
                return true;
            }
            run.steps += 1;
            if budget.exhausted(run.steps) {
                out = true;
                return false;
            }
            cones += 1;
            match run.refuter(&apexes, cand) {
                None => {
                    out = true;
                    false
                }
                Some(Some((other, n))) => {
                    refuted_n += 1;
                    if refutations.len() < KEPT_REFUTATIONS {
                        refutations.push((cand.clone(), other, n));
                    }
                    true
                }
                Some(None) => {
                    found = Some(cand.clone());
                    false
                }
            }
        });
        cones += skipped;
        refuted_n += skipped;
        if out {
            return Ok(undecided(cones, refuted_n, run.steps));
        }
        if found.is_some() {
            break;
        }
    }
    let steps = run.steps;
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
        Err(crate::core::ConeViolation::Stopped { .. }) => {
            Ok(undecided(cones, refuted_n, steps + kernel_steps))
        }
        Err(v) => Err(Rejected(format!(
            "internal error: the kernel rejects the {} found: {}",
            side.word(),
            v.describe(jt, ct, d, side, &cand)
        ))),
    }
}

/// One run of [`explicit_limit`]: the inputs, the steps taken (cones listed, factorizations
/// counted: the node budget) and the elementary operations (the clock's count).
struct Run<'a> {
    jt: &'a FiniteCategory,
    ct: &'a FiniteCategory,
    d: &'a Functor,
    side: Side,
    budget: &'a Budget,
    steps: u64,
    ops: u64,
    next_clock: u64,
}

/// The elementary operations between two reads of the clock in [`Run::clock`].
const OPS_PER_CLOCK: u64 = 4096;

impl Run<'_> {
    /// Counts `ops` elementary operations; whether the budget has run out (read every
    /// [`OPS_PER_CLOCK`] operations).
    fn clock(&mut self, ops: usize) -> bool {
        self.ops += ops as u64 + 1;
        if self.ops < self.next_clock {
            return false;
        }
        self.next_clock = self.ops + OPS_PER_CLOCK;
        self.budget.expired() || self.budget.exhausted(self.steps)
    }

    /// The other ends of the arrows into `x` in the view (`y → x`; for a colimit `x → y`).
    fn ends_into(&self, x: ObjId) -> Vec<ObjId> {
        match self.side {
            Side::Limit => self
                .ct
                .incoming(x)
                .iter()
                .map(|&a| self.ct.dom(a))
                .collect(),
            Side::Colimit => self
                .ct
                .outgoing(x)
                .iter()
                .map(|&a| self.ct.cod(a))
                .collect(),
        }
    }

    /// The objects of `C` that have an arrow to every `D j` (in the view), in id order: the
    /// only apexes a cone can have. Every object when `J` is empty. `None`: the budget ran
    /// out.
    fn apexes(&mut self) -> Option<Vec<ObjId>> {
        let n = self.ct.n_objects();
        let mut seen = vec![false; n];
        let mut targets = Vec::new();
        for &t in &self.d.objects {
            if !seen[t.index()] {
                seen[t.index()] = true;
                targets.push(t);
            }
            if self.clock(1) {
                return None;
            }
        }
        let Some((&first, rest)) = targets.split_first() else {
            return Some(self.ct.objects().collect());
        };
        let mut stamp = vec![u32::MAX; n];
        let mut cand = Vec::new();
        let ends = self.ends_into(first);
        if self.clock(ends.len()) {
            return None;
        }
        for y in ends {
            if stamp[y.index()] != 0 {
                stamp[y.index()] = 0;
                cand.push(y);
            }
        }
        for (i, &t) in rest.iter().enumerate() {
            if cand.is_empty() {
                break;
            }
            let ends = self.ends_into(t);
            if self.clock(ends.len() + cand.len()) {
                return None;
            }
            let mark = i as u32 + 1;
            for y in ends {
                stamp[y.index()] = mark;
            }
            cand.retain(|y| stamp[y.index()] == mark);
        }
        cand.sort_unstable();
        Some(cand)
    }

    /// Whether every object `y` has exactly `count[y]` arrows `y → x` (in the view): `support`
    /// objects have a cone. `homs` is scratch, stamped with `mark`. `None`: the budget ran out.
    fn sizes_fit(
        &mut self,
        x: ObjId,
        mark: u32,
        count: &[u64],
        support: usize,
        homs: &mut [(u32, u64)],
    ) -> Option<bool> {
        let ends = self.ends_into(x);
        if self.clock(ends.len()) {
            return None;
        }
        let mut distinct = Vec::new();
        for y in ends {
            let h = &mut homs[y.index()];
            if h.0 != mark {
                *h = (mark, 0);
                distinct.push(y);
            }
            h.1 += 1;
        }
        Some(
            distinct.len() == support
                && distinct
                    .iter()
                    .all(|y| homs[y.index()].1 == count[y.index()]),
        )
    }

    /// The first cone (apexes in id order, cones in the kernel's order) that does not factor
    /// through `cand` by exactly one arrow, with its number of factorizations: `Some(None)`
    /// when every cone does, `None` when the budget ran out.
    fn refuter(&mut self, apexes: &[ObjId], cand: &Cone) -> Option<Option<(Cone, usize)>> {
        let mut refuted: Option<(Cone, usize)> = None;
        let mut out = false;
        for &y in apexes {
            if self.clock(self.jt.n_objects()) {
                return None;
            }
            let (jt, ct, d, side, budget) = (self.jt, self.ct, self.d, self.side, self.budget);
            let steps = &mut self.steps;
            let all = for_each_cone(jt, ct, d, side, y, &mut |other| {
                *steps += 1;
                if budget.exhausted(*steps) {
                    out = true;
                    return false;
                }
                let n = factorizations(ct, side, cand, other);
                if n != 1 {
                    refuted = Some((other.clone(), n));
                    return false;
                }
                true
            });
            if out {
                return None;
            }
            if !all {
                break;
            }
        }
        Some(refuted)
    }
}
