//! The category axioms, checked with counterexamples.
//!
//! [`check_category`] runs, in order: the composition table is total on composable pairs and
//! lands in the right hom-set; each identity is an endo-arrow of its object and a two-sided unit;
//! composition is associative. Associativity is checked one of two ways:
//!
//! * [`AssocMethod::Reference`]: the obvious loop over every composable triple `(h, g, f)`.
//! * [`AssocMethod::Generators`]: Light's test. Choose a set `G` of arrows that generates every
//!   arrow under composition, then test only the triples `(h, g, a)` with `a ∈ G`.
//!
//! # Why Light's test is sound
//!
//! Let `P` be the set of arrows `a` such that `(h∘g)∘a = h∘(g∘a)` for every composable pair
//! `h, g` with `dom g = cod a`. If `a, b ∈ P` are composable (`cod b = dom a`), then for every
//! composable `h, g` with `dom g = cod a`:
//!
//! ```text
//! (h∘g)∘(a∘b) = ((h∘g)∘a)∘b      (b ∈ P, with the pair h∘g, a)
//!             = (h∘(g∘a))∘b      (a ∈ P)
//!             = h∘((g∘a)∘b)      (b ∈ P, with the pair h, g∘a)
//!             = h∘(g∘(a∘b))      (b ∈ P, with the pair g, a)
//! ```
//!
//! so `a∘b ∈ P`: `P` is closed under composition. Nothing in this uses associativity; it uses
//! only that composites exist for composable pairs and have the right domain and codomain, which
//! the earlier checks establish (when they fail, the generator method falls back to the
//! reference loop, so the two methods agree on every input). Hence if `G ⊆ P` and every arrow
//! lies in the closure of `G` under binary composition, every arrow lies in `P`, which is
//! associativity. The generating set is chosen greedily: arrows are visited in order (the
//! identities, then the arrows that are not a composite of two non-identity arrows, which every
//! generating set must contain, then the rest by id), and one not yet in the closure becomes a
//! generator, after which the closure is extended by composing
//! each new element with every element already in it on either side. The closure is computed
//! with arbitrary binary products (not words read left to right), exactly as the argument needs.
//! Identities are always put in `G`, so the result does not depend on the unit laws either.
//!
//! [`check_category_until`] is the same check with a stop predicate (the caller's clock): it
//! asks it every [`STOP_EVERY`] composites looked up and, when it says stop, ends with
//! [`Stopped`], the phase and how many of its pairs, arrows or triples were done. The kernel
//! knows no clock and no budget; the predicate is a plain `&dyn Fn() -> bool`.
//!
//! Cost: the reference visits every composable triple (`m³` for a monoid of `m` elements); the
//! generator test visits `|G|·m²` for a monoid, and building `G` visits each composable pair
//! once (`m²`).

use super::explicit::FiniteCategory;
use super::ids::{ArrowId, ObjId};
use bitvec::prelude::*;
use std::fmt;

/// How associativity is checked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AssocMethod {
    /// Every composable triple.
    Reference,
    /// Light's test on a generating set (sound; see the module doc).
    #[default]
    Generators,
}

/// One way an explicit table fails to be a category. Arrow and object ids refer to the category
/// checked; [`Violation::describe`] renders them with names.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Violation {
    /// `g∘f` is composable but has no entry.
    MissingComposite {
        /// Second arrow.
        g: ArrowId,
        /// First arrow.
        f: ArrowId,
    },
    /// `g∘f = h` but `h` is not in `dom f → cod g`.
    WrongHomSet {
        /// Second arrow.
        g: ArrowId,
        /// First arrow.
        f: ArrowId,
        /// The composite given.
        h: ArrowId,
    },
    /// The identity of `object` is not an arrow `object → object`.
    IdentityNotEndo {
        /// The object.
        object: ObjId,
        /// Its given identity.
        identity: ArrowId,
    },
    /// `1_Y ∘ f != f` for `f: X → Y`.
    LeftUnit {
        /// The arrow.
        f: ArrowId,
        /// The identity `1_Y`.
        identity: ArrowId,
        /// What `1_Y ∘ f` is.
        found: ArrowId,
    },
    /// `f ∘ 1_X != f` for `f: X → Y`.
    RightUnit {
        /// The arrow.
        f: ArrowId,
        /// The identity `1_X`.
        identity: ArrowId,
        /// What `f ∘ 1_X` is.
        found: ArrowId,
    },
    /// `(h∘g)∘f != h∘(g∘f)`.
    NotAssociative {
        /// Third arrow.
        h: ArrowId,
        /// Second arrow.
        g: ArrowId,
        /// First arrow.
        f: ArrowId,
        /// `h∘g`.
        hg: ArrowId,
        /// `(h∘g)∘f`.
        left: ArrowId,
        /// `g∘f`.
        gf: ArrowId,
        /// `h∘(g∘f)`.
        right: ArrowId,
    },
}

impl Violation {
    /// A short machine name of the kind of violation.
    pub fn kind(&self) -> &'static str {
        match self {
            Violation::MissingComposite { .. } => "missing_composite",
            Violation::WrongHomSet { .. } => "wrong_hom_set",
            Violation::IdentityNotEndo { .. } => "identity_not_endo",
            Violation::LeftUnit { .. } => "left_unit",
            Violation::RightUnit { .. } => "right_unit",
            Violation::NotAssociative { .. } => "not_associative",
        }
    }

    /// The counterexample in words, with the category's names, so that a person can check it.
    pub fn describe(&self, c: &FiniteCategory) -> String {
        let a = |x: ArrowId| c.arrow_name(x).into_owned();
        let o = |x: ObjId| c.object_name(x).into_owned();
        let sig = |x: ArrowId| format!("{}: {} → {}", a(x), o(c.dom(x)), o(c.cod(x)));
        match *self {
            Violation::MissingComposite { g, f } => format!(
                "composite {}∘{} is missing ({} then {})",
                a(g),
                a(f),
                sig(f),
                sig(g)
            ),
            Violation::WrongHomSet { g, f, h } => format!(
                "composite {}∘{} = {} lands in the wrong hom-set: expected {} → {}, found {}",
                a(g),
                a(f),
                a(h),
                o(c.dom(f)),
                o(c.cod(g)),
                sig(h)
            ),
            Violation::IdentityNotEndo { object, identity } => format!(
                "identity of {} is {}, which is not an arrow {} → {}",
                o(object),
                sig(identity),
                o(object),
                o(object)
            ),
            Violation::LeftUnit { f, identity, found } => format!(
                "left unit law fails: {}∘{} = {}, expected {}",
                a(identity),
                a(f),
                a(found),
                a(f)
            ),
            Violation::RightUnit { f, identity, found } => format!(
                "right unit law fails: {}∘{} = {}, expected {}",
                a(f),
                a(identity),
                a(found),
                a(f)
            ),
            Violation::NotAssociative { h, g, f, hg, left, gf, right } => format!(
                "not associative: ({h}∘{g})∘{f} = {hg}∘{f} = {left} but {h}∘({g}∘{f}) = {h}∘{gf} = {right}",
                h = a(h),
                g = a(g),
                f = a(f),
                hg = a(hg),
                left = a(left),
                gf = a(gf),
                right = a(right)
            ),
        }
    }
}

/// The violation with ids (`a3`, `o1`) instead of names; [`Violation::describe`] gives names.
impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Violation::MissingComposite { g, f: a } => {
                write!(f, "composite {g:?}∘{a:?} is missing")
            }
            Violation::WrongHomSet { g, f: a, h } => {
                write!(f, "composite {g:?}∘{a:?} = {h:?} lands in the wrong hom-set")
            }
            Violation::IdentityNotEndo { object, identity } => write!(
                f,
                "identity {identity:?} of {object:?} is not an arrow {object:?} → {object:?}"
            ),
            Violation::LeftUnit { f: a, identity, found } => {
                write!(f, "left unit law fails: {identity:?}∘{a:?} = {found:?}")
            }
            Violation::RightUnit { f: a, identity, found } => {
                write!(f, "right unit law fails: {a:?}∘{identity:?} = {found:?}")
            }
            Violation::NotAssociative { h, g, f: a, left, right, .. } => write!(
                f,
                "not associative: ({h:?}∘{g:?})∘{a:?} = {left:?} but {h:?}∘({g:?}∘{a:?}) = {right:?}"
            ),
        }
    }
}

impl std::error::Error for Violation {}

/// The outcome of an axiom check: the violations found, up to a limit.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Report {
    /// The first violations found, in the order the checks run.
    pub violations: Vec<Violation>,
    /// Whether more violations exist than were kept.
    pub truncated: bool,
}

impl Report {
    /// Whether no violation was found.
    pub fn is_valid(&self) -> bool {
        self.violations.is_empty()
    }
}

struct Collector {
    report: Report,
    limit: usize,
}

impl Collector {
    fn new(limit: usize) -> Self {
        Collector {
            report: Report::default(),
            limit: limit.max(1),
        }
    }
    /// Records a violation; returns `true` when the limit is reached and checking should stop.
    fn push(&mut self, v: Violation) -> bool {
        if self.report.violations.len() < self.limit {
            self.report.violations.push(v);
            false
        } else {
            self.report.truncated = true;
            true
        }
    }
    fn full(&self) -> bool {
        self.report.truncated
    }
}

/// Checks every axiom of a category, keeping at most `limit` violations.
///
/// Associativity is only checked once the table is total and well-typed (otherwise its
/// composites are not all defined); a table that fails those checks is reported with those
/// failures and the unit-law failures.
pub fn check_category(c: &FiniteCategory, method: AssocMethod, limit: usize) -> Report {
    // A predicate that never says stop never stops the check.
    check_category_until(c, method, limit, &|| false).unwrap_or_default()
}

/// A phase of [`check_category_until`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// The composites exist and lie in the right hom-sets (counted in composable pairs).
    Typing,
    /// The identities are two-sided units (counted in arrows).
    Units,
    /// Light's generating set (counted in arrows reached by its closure).
    GeneratingSet,
    /// Associativity (counted in composable triples).
    Associativity,
}

impl Phase {
    /// The phase and its unit in words: `("associativity", "triples")`.
    pub fn words(self) -> (&'static str, &'static str) {
        match self {
            Phase::Typing => ("the composition table", "composable pairs"),
            Phase::Units => ("the unit laws", "arrows"),
            Phase::GeneratingSet => ("the generating set", "arrows reached"),
            Phase::Associativity => ("associativity", "triples"),
        }
    }

    /// A stable machine name: `typing`, `units`, `generating_set`, `associativity`.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Typing => "typing",
            Phase::Units => "units",
            Phase::GeneratingSet => "generating_set",
            Phase::Associativity => "associativity",
        }
    }
}

/// Where [`check_category_until`] stopped because its predicate said so: the phase, and how
/// much of it was done out of its total (in the phase's unit, [`Phase::words`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Stopped {
    /// The phase that was running.
    pub phase: Phase,
    /// How many of its steps were done.
    pub done: u64,
    /// How many it has in all.
    pub total: u64,
}

/// `checked associativity for 1,234,000 of 8,000,000,000 triples`.
impl fmt::Display for Stopped {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (what, unit) = self.phase.words();
        write!(
            f,
            "checked {what} for {} of {} {unit}",
            grouped(self.done),
            grouped(self.total)
        )
    }
}

/// `1234000` as `1,234,000`.
pub fn grouped(n: u64) -> String {
    let s = n.to_string();
    let mut out = String::with_capacity(s.len() + s.len() / 3);
    for (i, ch) in s.chars().enumerate() {
        if i > 0 && (s.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(ch);
    }
    out
}

/// How often [`check_category_until`] asks its predicate: every this many elementary steps
/// (composites looked up), about a millisecond of work.
pub const STOP_EVERY: u64 = 1 << 16;

/// Counts the work done and asks the stop predicate every [`STOP_EVERY`] steps.
struct Poll<'a> {
    stop: &'a dyn Fn() -> bool,
    work: u64,
    next: u64,
}

impl Poll<'_> {
    /// Adds `w` steps; whether the predicate (asked only every [`STOP_EVERY`] steps) says stop.
    #[inline]
    fn spend(&mut self, w: u64) -> bool {
        self.work = self.work.saturating_add(w);
        if self.work >= self.next {
            self.next = self.work.saturating_add(STOP_EVERY);
            (self.stop)()
        } else {
            false
        }
    }
}

/// [`check_category`] that asks `stop` every [`STOP_EVERY`] steps (and once at the start of
/// each phase) and ends with [`Stopped`] (the phase, and how far it got) when it says so. The
/// predicate is the caller's clock: a deadline, a Ctrl-C flag. A check that is not stopped
/// returns what [`check_category`] returns.
pub fn check_category_until(
    c: &FiniteCategory,
    method: AssocMethod,
    limit: usize,
    stop: &dyn Fn() -> bool,
) -> Result<Report, Stopped> {
    let mut poll = Poll {
        stop,
        work: 0,
        next: 0,
    };
    let mut col = Collector::new(limit);
    let typed = check_typing_until(c, &mut col, &mut poll)?;
    if col.full() {
        return Ok(col.report);
    }
    if stop() {
        return Err(Stopped {
            phase: Phase::Units,
            done: 0,
            total: c.n_arrows() as u64,
        });
    }
    check_units(c, &mut col);
    if col.full() || !typed {
        return Ok(col.report);
    }
    let v = match method {
        AssocMethod::Reference => {
            let all: Vec<ArrowId> = c.arrows().collect();
            assoc_first_until(c, &all, limit, &mut poll, false)?
        }
        AssocMethod::Generators => {
            // With the unit laws established, identities are in P (the module doc's set):
            // (h∘g)∘1 = h∘g = h∘(g∘1). They need not be tested.
            let units_ok = col.report.violations.is_empty();
            let gens: Vec<ArrowId> = generating_set_until(c, &mut poll)?
                .into_iter()
                .filter(|&a| !(units_ok && c.identity(c.dom(a)) == a))
                .collect();
            assoc_first_until(c, &gens, limit, &mut poll, true)?
        }
    };
    for x in v {
        if col.push(x) {
            break;
        }
    }
    Ok(col.report)
}

/// [`check_typing`], asking `poll` once per row.
fn check_typing_until(
    c: &FiniteCategory,
    col: &mut Collector,
    poll: &mut Poll<'_>,
) -> Result<bool, Stopped> {
    let total: u64 = c.objects().map(|x| pairs_at(c, x)).sum();
    let mut done = 0u64;
    let mut ok = true;
    for g in c.arrows() {
        let w = c.incoming(c.dom(g)).len() as u64;
        if poll.spend(w) {
            return Err(Stopped {
                phase: Phase::Typing,
                done,
                total,
            });
        }
        done += w;
        for (f, h) in c.row(g) {
            match h {
                None => {
                    ok = false;
                    if col.push(Violation::MissingComposite { g, f }) {
                        return Ok(false);
                    }
                }
                Some(h) => {
                    if c.dom(h) != c.dom(f) || c.cod(h) != c.cod(g) {
                        ok = false;
                        if col.push(Violation::WrongHomSet { g, f, h }) {
                            return Ok(false);
                        }
                    }
                }
            }
        }
    }
    Ok(ok)
}

/// The composable pairs `(g, f)` with `g` out of `x`: `|out(x)|·|in(x)|`.
fn pairs_at(c: &FiniteCategory, x: ObjId) -> u64 {
    (c.outgoing(x).len() as u64).saturating_mul(c.incoming(x).len() as u64)
}

/// The composable triples `(h, g, f)` for a fixed `f` with `cod f = x`:
/// `Σ_{g: x → y} |out(y)|`.
fn triples_after(c: &FiniteCategory, x: ObjId) -> u64 {
    c.outgoing(x)
        .iter()
        .map(|&g| c.outgoing(c.cod(g)).len() as u64)
        .fold(0u64, u64::saturating_add)
}

/// Associativity on the triples whose first arrow is in `first`, asking `poll` as it goes:
/// the reference loop ([`assoc_at`]) or, with `cached`, the loop of [`assoc_at_cached`]. The
/// triples are counted for [`Stopped`].
fn assoc_first_until(
    c: &FiniteCategory,
    first: &[ArrowId],
    limit: usize,
    poll: &mut Poll<'_>,
    cached: bool,
) -> Result<Vec<Violation>, Stopped> {
    let after: Vec<u64> = c.objects().map(|x| triples_after(c, x)).collect();
    let total = first
        .iter()
        .map(|&f| after[c.cod(f).index()])
        .fold(0u64, u64::saturating_add);
    let mut done = 0u64;
    let mut out = Vec::new();
    let mut column = vec![super::explicit::NO_ARROW; if cached { c.n_arrows() } else { 0 }];
    for &f in first {
        // A fixed f has Σ_g |out(cod g)| triples; ask every few g (a g has |out(cod g)|).
        let stopped = |done| Stopped {
            phase: Phase::Associativity,
            done,
            total,
        };
        if poll.spend(0) {
            return Err(stopped(done));
        }
        if cached {
            let mut done_f = 0u64;
            let mut check = |w: u64| {
                let s = poll.spend(w);
                if !s {
                    done_f = done_f.saturating_add(w);
                }
                s
            };
            let r = assoc_at_cached(c, f, &mut column, limit, &mut out, &mut check);
            match r {
                Some(true) => break,
                Some(false) => done = done.saturating_add(after[c.cod(f).index()]),
                None => return Err(stopped(done.saturating_add(done_f))),
            }
        } else {
            let mut full = false;
            'g: for &g in c.outgoing(c.cod(f)) {
                let hs = c.outgoing(c.cod(g));
                if poll.spend(hs.len() as u64) {
                    return Err(stopped(done));
                }
                done = done.saturating_add(hs.len() as u64);
                for &h in hs {
                    if let Some(v) = triple(c, h, g, f) {
                        out.push(v);
                        if out.len() >= limit {
                            full = true;
                            break 'g;
                        }
                    }
                }
            }
            if full {
                break;
            }
        }
    }
    Ok(out)
}

/// Whether every composable pair has a composite in the right hom-set.
fn check_typing(c: &FiniteCategory, col: &mut Collector) -> bool {
    let mut ok = true;
    for g in c.arrows() {
        for (f, h) in c.row(g) {
            match h {
                None => {
                    ok = false;
                    if col.push(Violation::MissingComposite { g, f }) {
                        return false;
                    }
                }
                Some(h) => {
                    if c.dom(h) != c.dom(f) || c.cod(h) != c.cod(g) {
                        ok = false;
                        if col.push(Violation::WrongHomSet { g, f, h }) {
                            return false;
                        }
                    }
                }
            }
        }
    }
    ok
}

fn check_units(c: &FiniteCategory, col: &mut Collector) {
    let mut endo = bitvec![0; c.n_objects()];
    for x in c.objects() {
        let i = c.identity(x);
        if c.dom(i) != x || c.cod(i) != x {
            if col.push(Violation::IdentityNotEndo {
                object: x,
                identity: i,
            }) {
                return;
            }
        } else {
            endo.set(x.index(), true);
        }
    }
    for f in c.arrows() {
        let (x, y) = (c.dom(f), c.cod(f));
        if endo[y.index()] {
            let i = c.identity(y);
            if let Some(found) = c.compose(i, f) {
                if found != f
                    && col.push(Violation::LeftUnit {
                        f,
                        identity: i,
                        found,
                    })
                {
                    return;
                }
            }
        }
        if endo[x.index()] {
            let i = c.identity(x);
            if let Some(found) = c.compose(f, i) {
                if found != f
                    && col.push(Violation::RightUnit {
                        f,
                        identity: i,
                        found,
                    })
                {
                    return;
                }
            }
        }
    }
}

/// Checks one triple; returns the violation if `(h∘g)∘f != h∘(g∘f)`. Triples with an undefined
/// composite are skipped (the typing check reports those).
// Always inlined: the reference loop calls it for every triple (a call costs about a third).
#[inline(always)]
fn triple(c: &FiniteCategory, h: ArrowId, g: ArrowId, f: ArrowId) -> Option<Violation> {
    let hg = c.compose(h, g)?;
    let gf = c.compose(g, f)?;
    let left = c.compose(hg, f)?;
    let right = c.compose(h, gf)?;
    (left != right).then_some(Violation::NotAssociative {
        h,
        g,
        f,
        hg,
        left,
        gf,
        right,
    })
}

/// The reference associativity check: every composable triple `(h, g, f)`, in id order of `f`,
/// then `g`, then `h`. Returns at most `limit` violations.
pub fn assoc_reference(c: &FiniteCategory, limit: usize) -> Vec<Violation> {
    let mut out = Vec::new();
    for f in c.arrows() {
        if assoc_at(c, f, limit, &mut out) {
            break;
        }
    }
    out
}

/// Tests every triple `(h, g, f)` for the fixed first arrow `f`; `true` when `limit` is reached.
fn assoc_at(c: &FiniteCategory, f: ArrowId, limit: usize, out: &mut Vec<Violation>) -> bool {
    for &g in c.outgoing(c.cod(f)) {
        for &h in c.outgoing(c.cod(g)) {
            if let Some(v) = triple(c, h, g, f) {
                out.push(v);
                if out.len() >= limit {
                    return true;
                }
            }
        }
    }
    false
}

/// A generating set of arrows under binary composition, identities included, chosen greedily
/// in id order (see the module doc). Requires a total, well-typed table for the closure to be
/// meaningful; on other tables it still returns a set whose closure is every arrow.
pub fn generating_set(c: &FiniteCategory) -> Vec<ArrowId> {
    let mut never = Poll {
        stop: &|| false,
        work: 0,
        next: u64::MAX,
    };
    generating_set_until(c, &mut never).unwrap_or_default()
}

/// [`generating_set`], asking `poll` as the closure grows.
fn generating_set_until(c: &FiniteCategory, poll: &mut Poll<'_>) -> Result<Vec<ArrowId>, Stopped> {
    let m = c.n_arrows();
    let mut reached = 0u64;
    let stopped = |done| Stopped {
        phase: Phase::GeneratingSet,
        done,
        total: m as u64,
    };
    let mut inset = bitvec![0; m];
    let mut gens = Vec::new();
    let mut work: Vec<ArrowId> = Vec::new();
    let add = |a: ArrowId, inset: &mut BitVec, work: &mut Vec<ArrowId>| {
        if !inset[a.index()] {
            inset.set(a.index(), true);
            work.push(a);
        }
    };
    // Arrows that are not a composite of two non-identity arrows must be in every generating
    // set; visiting them first keeps the greedy choice small (for a poset they are the covers,
    // whose closure is everything).
    let mut is_identity = bitvec![0; m];
    for x in c.objects() {
        is_identity.set(c.identity(x).index(), true);
    }
    let mut decomposable = bitvec![0; m];
    for g in c.arrows().filter(|g| !is_identity[g.index()]) {
        if poll.spend(c.incoming(c.dom(g)).len() as u64) {
            return Err(stopped(0));
        }
        for (f, h) in c.row(g) {
            if let Some(h) = h {
                if !is_identity[f.index()] {
                    decomposable.set(h.index(), true);
                }
            }
        }
    }
    let order = c
        .objects()
        .map(|x| c.identity(x))
        .chain(c.arrows().filter(|a| !decomposable[a.index()]))
        .chain(c.arrows());
    for a in order {
        if inset[a.index()] {
            continue;
        }
        gens.push(a);
        add(a, &mut inset, &mut work);
        while let Some(e) = work.pop() {
            reached += 1;
            let w = c.incoming(c.dom(e)).len() + c.outgoing(c.cod(e)).len();
            if poll.spend(w as u64) {
                return Err(stopped(reached));
            }
            // e ∘ x for x already in the set with cod x = dom e; x ∘ e for cod e = dom x.
            let incoming: Vec<ArrowId> = c
                .incoming(c.dom(e))
                .iter()
                .copied()
                .filter(|x| inset[x.index()])
                .collect();
            for x in incoming {
                if let Some(p) = c.compose(e, x) {
                    add(p, &mut inset, &mut work);
                }
            }
            let outgoing: Vec<ArrowId> = c
                .outgoing(c.cod(e))
                .iter()
                .copied()
                .filter(|x| inset[x.index()])
                .collect();
            for x in outgoing {
                if let Some(p) = c.compose(x, e) {
                    add(p, &mut inset, &mut work);
                }
            }
        }
    }
    Ok(gens)
}

/// Light's test: associativity checked on the triples whose first arrow is a generator. Falls
/// back to [`assoc_reference`] when the table is not total and well-typed, so that the two
/// checks agree on every input.
pub fn assoc_generators(c: &FiniteCategory, limit: usize) -> Vec<Violation> {
    let mut tmp = Collector::new(1);
    if !check_typing(c, &mut tmp) {
        return assoc_reference(c, limit);
    }
    assoc_on(c, &generating_set(c), limit)
}

/// Associativity on the triples whose first arrow is in `first` (sound as a full check when
/// `first` generates every arrow and the table is total and well-typed).
fn assoc_on(c: &FiniteCategory, first: &[ArrowId], limit: usize) -> Vec<Violation> {
    let mut out = Vec::new();
    let mut column = vec![super::explicit::NO_ARROW; c.n_arrows()];
    for &a in first {
        if assoc_at_cached(c, a, &mut column, limit, &mut out, &mut |_| false) == Some(true) {
            break;
        }
    }
    out
}

/// The same triples as [`assoc_at`], visited in a cache-friendly order: the column `x∘f` is
/// copied into `column` (indexed by arrow id) first, and for each `h` the arrows `g` are visited
/// together, so that both remaining lookups (`h∘g` and `h∘(g∘f)`) fall in the row of `h`.
/// `column` must hold [`NO_ARROW`](super::explicit::NO_ARROW) everywhere on entry, and does
/// again on return. `stop` is told the triples of each `h` before they are tested; `None`
/// when it said stop, else whether `limit` was reached.
fn assoc_at_cached(
    c: &FiniteCategory,
    f: ArrowId,
    column: &mut [u32],
    limit: usize,
    out: &mut Vec<Violation>,
    stop: &mut dyn FnMut(u64) -> bool,
) -> Option<bool> {
    let outs = c.outgoing(c.cod(f));
    for &x in outs {
        column[x.index()] = c
            .compose(x, f)
            .map(|a| a.raw())
            .unwrap_or(super::explicit::NO_ARROW);
    }
    // The arrows g out of cod f, grouped by their codomain.
    let mut gs: Vec<ArrowId> = outs.to_vec();
    gs.sort_by_key(|g| c.cod(*g));
    let mut done = Some(false);
    'groups: for group in gs.chunk_by(|a, b| c.cod(*a) == c.cod(*b)) {
        for &h in c.outgoing(c.cod(group[0])) {
            if stop(group.len() as u64) {
                done = None;
                break 'groups;
            }
            for &g in group {
                let gf = column[g.index()];
                let Some(hg) = c.compose(h, g) else { continue };
                if gf == super::explicit::NO_ARROW {
                    continue;
                }
                let gf = ArrowId::from_u32(gf);
                // (h∘g)∘f: hg starts where g does, at cod f, so its column entry is cached.
                let left = column[hg.index()];
                let Some(right) = c.compose(h, gf) else {
                    continue;
                };
                if left == super::explicit::NO_ARROW || c.dom(hg) != c.cod(f) {
                    continue;
                }
                let left = ArrowId::from_u32(left);
                if left != right {
                    out.push(Violation::NotAssociative {
                        h,
                        g,
                        f,
                        hg,
                        left,
                        gf,
                        right,
                    });
                    if out.len() >= limit {
                        done = Some(true);
                        break 'groups;
                    }
                }
            }
        }
    }
    for &x in outs {
        column[x.index()] = super::explicit::NO_ARROW;
    }
    done
}
