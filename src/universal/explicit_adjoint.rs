//! Adjoints of functors between explicit categories, by universal arrows.
//!
//! `F: C → D` has a right adjoint exactly when every object `d` of `D` has a universal arrow
//! from `F`: an object `G d` of `C` and `ε_d: F(G d) → d` such that every `f: F c → d` is
//! `ε_d ∘ F h` for exactly one `h: c → G d`. The search takes, for each `d`, every candidate
//! `(c₀, e: F c₀ → d)` in turn and decides it with the hom tables: for every `c` with an arrow
//! `F c → d`, the map `h ↦ e ∘ F h` from `hom(c, c₀)` to `hom(F c, d)` must be a bijection.
//! `G` on arrows is then given by the universal property (`G k` is the one `h` with
//! `ε_d' ∘ F h = k ∘ ε_d`), and so is the unit (`η_c` is the one `h: c → G F c` with
//! `ε_{F c} ∘ F h = 1`). A left adjoint is the same search read in the opposite categories
//! (a right adjoint of `F^op`): `η_d: d → F(H d)`, every `f: d → F c` is `F h ∘ η_d` for exactly
//! one `h: H d → c`.
//!
//! Nothing found is returned before the kernel accepts it: the kernel's functor check of `G`
//! and `check_adjunction` (both functors, both transformations natural, the two triangle
//! identities). A refusal names the object of `D` with no universal arrow and, for up to
//! [`KEPT_REFUTATIONS`] candidates, an arrow `f` that factors through it by 0 or by 2 and more
//! arrows.
//!
//! Work: for each `d`, `Σ_{(c₀, e)} Σ_c (|hom(c, c₀)| + |hom(F c, d)|)` compositions and
//! look-ups over the candidates, on hom tables built once (arrows into each object sorted by
//! source); polynomial in the sizes of `C` and `D`. Every candidate test of one `c` is a step of
//! the budget (`--max-nodes`), and the clock is read in every loop; when the budget runs out the
//! answer is [`ExplicitAdjointAnswer::Undecided`] with how far it got.

use crate::budget::Budget;
use crate::core::functor::{check_functor_until, Functor, NaturalTransformation};
use crate::core::universal::check_adjunction_until;
use crate::core::{ArrowId, Category, FiniteCategory, ObjId};

pub use super::adjoint::Which;
use super::Rejected;

/// How many refuted candidates [`NoUniversalArrow`] keeps (the count covers them all).
pub const KEPT_REFUTATIONS: usize = 3;

/// A candidate universal arrow at `d` and an arrow that refutes it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Refutation {
    /// The candidate's object `c₀` of `C`.
    pub apex: ObjId,
    /// The candidate's arrow of `D`: `F c₀ → d` (left adjoint: `d → F c₀`).
    pub arrow: ArrowId,
    /// The object `c` of `C` of the refuting arrow.
    pub object: ObjId,
    /// The refuting arrow of `D`: `F c → d` (left adjoint: `d → F c`).
    pub refuting: ArrowId,
    /// The number of `h: c → c₀` (left: `c₀ → c`) through which it factors: 0, or 2 and more.
    pub factorizations: usize,
}

/// Why `F` has no right (left) adjoint: the object `at` of `D` has no universal arrow.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NoUniversalArrow {
    /// The object of `D`.
    pub at: ObjId,
    /// The number of candidates `(c₀, e)`, all refuted (0: there is no arrow `F c → at`, or
    /// `at → F c`, at all).
    pub candidates: u64,
    /// The first [`KEPT_REFUTATIONS`] candidates with an arrow that refutes each.
    pub refutations: Vec<Refutation>,
}

impl NoUniversalArrow {
    /// The reason in words, with the names of `c` and `d`.
    pub fn describe(&self, c: &FiniteCategory, d: &FiniteCategory, which: Which) -> String {
        let at = d.object_name(self.at);
        let dir = |x: &str| match which {
            Which::Right => format!("F {x} → {at}"),
            Which::Left => format!("{at} → F {x}"),
        };
        if self.candidates == 0 {
            return format!(
                "at {at}: no universal arrow: there is no arrow {} for any object c of the source",
                dir("c")
            );
        }
        let mut parts: Vec<String> = self
            .refutations
            .iter()
            .map(|r| {
                let (c0, x) = (c.object_name(r.apex), c.object_name(r.object));
                let (e, f) = (d.arrow_name(r.arrow), d.arrow_name(r.refuting));
                let (through, h) = match which {
                    Which::Right => (format!("{e} ∘ F h"), format!("h: {x} → {c0}")),
                    Which::Left => (format!("F h ∘ {e}"), format!("h: {c0} → {x}")),
                };
                format!(
                    "the candidate ({c0}, {e}: {}) is refuted by {f}: {}, which is {through} for {} {h}",
                    dir(&c0),
                    dir(&x),
                    super::count(r.factorizations as u64, "arrow")
                )
            })
            .collect();
        if self.candidates > self.refutations.len() as u64 {
            parts.push(format!(
                "... ({} more)",
                self.candidates - self.refutations.len() as u64
            ));
        }
        format!(
            "at {at}: no universal arrow: {}: {}",
            if self.candidates == 1 {
                "the 1 candidate is not universal".to_string()
            } else {
                format!("none of the {} candidates is universal", self.candidates)
            },
            parts.join("; ")
        )
    }
}

/// An adjoint found and re-checked by the kernel.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExplicitAdjoint {
    /// The adjoint `D → C` (`G` with `F ⊣ G`, or `H` with `H ⊣ F`).
    pub functor: Functor,
    /// The unit: for a right adjoint `η_c: c → G F c` (one per object of `C`); for a left
    /// adjoint `η_d: d → F H d` (one per object of `D`).
    pub unit: NaturalTransformation,
    /// The counit: for a right adjoint `ε_d: F G d → d` (one per object of `D`); for a left
    /// adjoint `ε_c: H F c → c` (one per object of `C`).
    pub counit: NaturalTransformation,
}

/// How far [`explicit_adjoint`] got when the budget ran out.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AdjointProgress {
    /// The phase: `universal arrows`, `arrows of the adjoint`, `unit and counit` or
    /// `kernel check`.
    pub phase: &'static str,
    /// The objects of `D` whose universal arrow was found.
    pub objects_done: usize,
    /// The objects of `D`.
    pub objects: usize,
    /// The candidates tried.
    pub candidates: u64,
    /// The steps taken (candidates tested against one object of `C`).
    pub steps: u64,
}

impl std::fmt::Display for AdjointProgress {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "in the phase {}: universal arrows found for {} of {} of the target, {} tried, {}",
            self.phase,
            self.objects_done,
            super::count(self.objects as u64, "object"),
            super::count(self.candidates, "candidate"),
            super::count(self.steps, "step")
        )
    }
}

/// The answer of [`explicit_adjoint`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ExplicitAdjointAnswer {
    /// The adjoint with its unit and counit, re-checked by the kernel.
    Exists(ExplicitAdjoint),
    /// There is none, and where.
    NoAdjoint(NoUniversalArrow),
    /// The budget ran out first.
    Undecided(AdjointProgress),
}

/// A category read forwards or backwards, with the arrows into each object sorted by source
/// (so that `hom(x, y)` is a slice).
struct Homs<'a> {
    c: &'a FiniteCategory,
    op: bool,
    /// `into[start[y]..start[y + 1]]`: the arrows into `y` (in the view), by source and id.
    into: Vec<ArrowId>,
    start: Vec<usize>,
}

impl<'a> Homs<'a> {
    fn new(c: &'a FiniteCategory, op: bool, budget: &Budget, ops: &mut u64) -> Option<Self> {
        let mut into = Vec::with_capacity(c.n_arrows());
        let mut start = Vec::with_capacity(c.n_objects() + 1);
        for y in c.objects() {
            start.push(into.len());
            let list = if op { c.outgoing(y) } else { c.incoming(y) };
            let first = into.len();
            into.extend_from_slice(list);
            *ops += list.len() as u64 + 1;
            if budget.tick(*ops) || (list.len() > 4096 && budget.expired()) {
                return None;
            }
            into[first..].sort_unstable_by_key(|&a| (Self::src_of(c, op, a), a));
        }
        start.push(into.len());
        Some(Homs { c, op, into, start })
    }

    fn src_of(c: &FiniteCategory, op: bool, a: ArrowId) -> ObjId {
        if op {
            c.cod(a)
        } else {
            c.dom(a)
        }
    }

    fn src(&self, a: ArrowId) -> ObjId {
        Self::src_of(self.c, self.op, a)
    }

    /// The arrows into `y`, by source.
    fn arrows_into(&self, y: ObjId) -> &[ArrowId] {
        &self.into[self.start[y.index()]..self.start[y.index() + 1]]
    }

    /// The arrows `x → y` of the view.
    fn hom(&self, x: ObjId, y: ObjId) -> &[ArrowId] {
        let all = self.arrows_into(y);
        let lo = all.partition_point(|&a| self.src(a) < x);
        let hi = lo + all[lo..].partition_point(|&a| self.src(a) == x);
        &all[lo..hi]
    }

    /// `g∘f` of the view (`f` first).
    fn compose(&self, g: ArrowId, f: ArrowId) -> Option<ArrowId> {
        if self.op {
            self.c.compose(f, g)
        } else {
            self.c.compose(g, f)
        }
    }
}

/// What a stopped loop reports.
enum Halt {
    Stopped(&'static str),
    Rejected(Rejected),
}

impl From<Rejected> for Halt {
    fn from(r: Rejected) -> Self {
        Halt::Rejected(r)
    }
}

fn broken(what: &str) -> Rejected {
    Rejected(format!(
        "internal error: {what} (the categories and the functor were checked)"
    ))
}

/// The right (left) adjoint of the functor `f: c → d` between explicit categories, with its
/// unit and counit, re-checked by the kernel. A map that is not a functor, or an answer the
/// kernel rejects, is [`Rejected`].
pub fn explicit_adjoint(
    c: &Category,
    d: &Category,
    f: &Functor,
    which: Which,
    budget: &Budget,
) -> Result<ExplicitAdjointAnswer, Rejected> {
    let (ct, dt) = (c.table(), d.table());
    let mut progress = AdjointProgress {
        phase: "functor check",
        objects_done: 0,
        objects: dt.n_objects(),
        candidates: 0,
        steps: 0,
    };
    match check_functor_until(ct, dt, f, 1, &|| budget.expired()) {
        Err(_) => return Ok(ExplicitAdjointAnswer::Undecided(progress)),
        Ok(v) => {
            if let Some(v) = v.into_iter().next() {
                return Err(Rejected(format!(
                    "the map is not a functor: {}",
                    v.describe(ct, dt, f)
                )));
            }
        }
    }
    match search(ct, dt, f, which == Which::Left, budget, &mut progress) {
        Ok(Ok((g, eps, eta))) => {
            progress.phase = "kernel check";
            let stopped = ExplicitAdjointAnswer::Undecided(progress.clone());
            match check_functor_until(dt, ct, &g, 1, &|| budget.expired()) {
                Err(_) => return Ok(stopped),
                Ok(v) => {
                    if let Some(v) = v.into_iter().next() {
                        return Err(Rejected(format!(
                            "internal error: the kernel rejects the {} adjoint found: it is not a functor: {}",
                            which.word(),
                            v.describe(dt, ct, &g)
                        )));
                    }
                }
            }
            if budget.expired() {
                return Ok(stopped);
            }
            let eps = NaturalTransformation { components: eps };
            let eta = NaturalTransformation { components: eta };
            let stop = || budget.expired();
            let verdict = match which {
                Which::Right => check_adjunction_until(ct, dt, f, &g, &eta, &eps, &stop)
                    .map(|r| r.map_err(|v| v.describe(ct, dt))),
                Which::Left => check_adjunction_until(dt, ct, &g, f, &eps, &eta, &stop)
                    .map(|r| r.map_err(|v| v.describe(dt, ct))),
            };
            let Ok(verdict) = verdict else {
                return Ok(stopped);
            };
            verdict.map_err(|v| {
                Rejected(format!(
                    "internal error: the kernel rejects the {} adjoint found: {v}",
                    which.word()
                ))
            })?;
            let (unit, counit) = match which {
                Which::Right => (eta, eps),
                Which::Left => (eps, eta),
            };
            Ok(ExplicitAdjointAnswer::Exists(ExplicitAdjoint {
                functor: g,
                unit,
                counit,
            }))
        }
        Ok(Err(no)) => Ok(ExplicitAdjointAnswer::NoAdjoint(no)),
        Err(Halt::Stopped(phase)) => {
            progress.phase = phase;
            Ok(ExplicitAdjointAnswer::Undecided(progress))
        }
        Err(Halt::Rejected(r)) => Err(r),
    }
}

/// The adjoint `G` of `f` read in the view (`op`: the opposite categories), its components
/// `ε_d` (one per object of `D`) and `η_c` (one per object of `C`), or where there is no
/// universal arrow.
#[allow(clippy::type_complexity)]
fn search(
    ct: &FiniteCategory,
    dt: &FiniteCategory,
    f: &Functor,
    op: bool,
    budget: &Budget,
    progress: &mut AdjointProgress,
) -> Result<Result<(Functor, Vec<ArrowId>, Vec<ArrowId>), NoUniversalArrow>, Halt> {
    let mut ops = 0u64;
    let stop = "universal arrows";
    let hc = Homs::new(ct, op, budget, &mut ops).ok_or(Halt::Stopped(stop))?;
    let hd = Homs::new(dt, op, budget, &mut ops).ok_or(Halt::Stopped(stop))?;
    // The objects of C over each object of D.
    let mut over_start = vec![0usize; dt.n_objects() + 1];
    for &y in &f.objects {
        over_start[y.index() + 1] += 1;
    }
    for i in 0..dt.n_objects() {
        over_start[i + 1] += over_start[i];
    }
    let mut fill = over_start.clone();
    let mut over = vec![ObjId::from_u32(0); ct.n_objects()];
    for x in ct.objects() {
        let y = f.objects[x.index()].index();
        over[fill[y]] = x;
        fill[y] += 1;
    }
    let mut s = Search {
        ct,
        dt,
        f,
        op,
        budget,
        hc,
        hd,
        ops,
        over_start,
        over,
        // Scratch counts of factorizations, by arrow of D (reset after each use).
        count: vec![0u32; dt.n_arrows()],
    };
    let mut g_objects = Vec::with_capacity(dt.n_objects());
    let mut eps = Vec::with_capacity(dt.n_objects());
    for y in dt.objects() {
        let (c0, e) = match s.universal_arrow(y, progress)? {
            Ok(found) => found,
            Err(no) => return Ok(Err(no)),
        };
        g_objects.push(c0);
        eps.push(e);
        progress.objects_done += 1;
    }
    let (g_arrows, eta) = s.adjoint_arrows(&g_objects, &eps)?;
    Ok(Ok((
        Functor {
            objects: g_objects,
            arrows: g_arrows,
        },
        eps,
        eta,
    )))
}

/// The state of [`search`]: the categories in the view, their hom-sets, the objects of `C`
/// over each object of `D`, and the operations counted for the clock.
struct Search<'a> {
    ct: &'a FiniteCategory,
    dt: &'a FiniteCategory,
    f: &'a Functor,
    op: bool,
    budget: &'a Budget,
    hc: Homs<'a>,
    hd: Homs<'a>,
    /// The operations so far (the clock is read every few thousand).
    ops: u64,
    /// `over[over_start[y]..over_start[y + 1]]`: the objects of `C` over `y`.
    over_start: Vec<usize>,
    over: Vec<ObjId>,
    /// Scratch counts of factorizations, by arrow of D (reset after each use).
    count: Vec<u32>,
}

impl Search<'_> {
    /// A universal arrow `ε_y: F c0 → y` at the object `y` of `D`: the first candidate `(c0,
    /// e)` through which every arrow `F x → y` factors uniquely, or the candidates tried and
    /// (the first [`KEPT_REFUTATIONS`] of) their refutations.
    fn universal_arrow(
        &mut self,
        y: ObjId,
        progress: &mut AdjointProgress,
    ) -> Result<Result<(ObjId, ArrowId), NoUniversalArrow>, Halt> {
        let stop = "universal arrows";
        let Search {
            f,
            budget,
            hc,
            hd,
            ops,
            over_start,
            over,
            count,
            ..
        } = self;
        let over = |y: ObjId| &over[over_start[y.index()]..over_start[y.index() + 1]];
        let into = hd.arrows_into(y);
        // The groups of arrows into y by source: (source, range).
        let mut groups: Vec<(ObjId, usize, usize)> = Vec::new();
        for (i, &a) in into.iter().enumerate() {
            let s = hd.src(a);
            match groups.last_mut() {
                Some(g) if g.0 == s => g.2 = i + 1,
                _ => groups.push((s, i, i + 1)),
            }
        }
        let mut candidates = 0u64;
        let mut refutations = Vec::new();
        let mut found = None;
        'candidates: for &(s0, lo0, hi0) in &groups {
            for &c0 in over(s0) {
                for &e in &into[lo0..hi0] {
                    candidates += 1;
                    progress.candidates += 1;
                    let mut refuted = None;
                    'objects: for &(s, lo, hi) in &groups {
                        let fs = &into[lo..hi];
                        for &x in over(s) {
                            progress.steps += 1;
                            if budget.exhausted(progress.steps) {
                                return Err(Halt::Stopped(stop));
                            }
                            let hs = hc.hom(x, c0);
                            *ops += (hs.len() + fs.len()) as u64;
                            if budget.tick(*ops) || (hs.len() > 4096 && budget.expired()) {
                                return Err(Halt::Stopped(stop));
                            }
                            for &h in hs {
                                let img = hd
                                    .compose(e, f.arrows[h.index()])
                                    .ok_or_else(|| broken("e ∘ F h is not composed"))?;
                                count[img.index()] += 1;
                            }
                            let bad = fs.iter().find(|&&a| count[a.index()] != 1).copied();
                            for &h in hs {
                                if let Some(img) = hd.compose(e, f.arrows[h.index()]) {
                                    count[img.index()] = 0;
                                }
                            }
                            if bad.is_none() && hs.len() != fs.len() {
                                return Err(broken("e ∘ F h leaves hom(F c, d)").into());
                            }
                            if let Some(a) = bad {
                                let n = hs
                                    .iter()
                                    .filter(|&&h| hd.compose(e, f.arrows[h.index()]) == Some(a))
                                    .count();
                                refuted = Some(Refutation {
                                    apex: c0,
                                    arrow: e,
                                    object: x,
                                    refuting: a,
                                    factorizations: n,
                                });
                                break 'objects;
                            }
                        }
                    }
                    match refuted {
                        Some(r) => {
                            if refutations.len() < KEPT_REFUTATIONS {
                                refutations.push(r);
                            }
                        }
                        None => {
                            found = Some((c0, e));
                            break 'candidates;
                        }
                    }
                }
            }
        }
        let Some((c0, e)) = found else {
            return Ok(Err(NoUniversalArrow {
                at: y,
                candidates,
                refutations,
            }));
        };
        Ok(Ok((c0, e)))
    }

    /// From the universal arrows (`G` on objects, `eps`): `G` on arrows and the unit, each
    /// the one arrow that factors through a universal arrow.
    fn adjoint_arrows(
        &mut self,
        g_objects: &[ObjId],
        eps: &[ArrowId],
    ) -> Result<(Vec<ArrowId>, Vec<ArrowId>), Halt> {
        let Search {
            ct,
            dt,
            f,
            op,
            budget,
            hc,
            hd,
            ops,
            ..
        } = self;
        let (ct, dt, f, op, budget) = (*ct, *dt, *f, *op, *budget);
        // The unique h: G y → G y' with ε_y' ∘ F h = k ∘ ε_y, for every k: y → y'.
        let stop = "arrows of the adjoint";
        // The one h: x → x' with ε_y ∘ F h = target, where ε_y: F x' → y.
        let mut factor =
            |x: ObjId, x2: ObjId, e: ArrowId, target: ArrowId| -> Result<ArrowId, Halt> {
                let hs = hc.hom(x, x2);
                *ops += hs.len() as u64 + 1;
                if budget.tick(*ops) || (hs.len() > 4096 && budget.expired()) {
                    return Err(Halt::Stopped(stop));
                }
                hs.iter()
                    .copied()
                    .find(|&h| hd.compose(e, f.arrows[h.index()]) == Some(target))
                    .ok_or_else(|| broken("a universal arrow does not factor").into())
            };
        let mut g_arrows = Vec::with_capacity(dt.n_arrows());
        for k in dt.arrows() {
            let (y, y2) = if op {
                (dt.cod(k), dt.dom(k))
            } else {
                (dt.dom(k), dt.cod(k))
            };
            let target = hd
                .compose(k, eps[y.index()])
                .ok_or_else(|| broken("k ∘ ε is not composed"))?;
            g_arrows.push(factor(
                g_objects[y.index()],
                g_objects[y2.index()],
                eps[y2.index()],
                target,
            )?);
        }
        // The unit: the one h: x → G F x with ε_{F x} ∘ F h = 1_{F x}.
        let mut eta = Vec::with_capacity(ct.n_objects());
        for x in ct.objects() {
            let fx = f.objects[x.index()];
            eta.push(
                factor(x, g_objects[fx.index()], eps[fx.index()], dt.identity(fx)).map_err(
                    |h| match h {
                        Halt::Stopped(_) => Halt::Stopped("unit and counit"),
                        r => r,
                    },
                )?,
            );
        }
        Ok((g_arrows, eta))
    }
}
