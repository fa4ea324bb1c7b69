//! The labelled cross-check of the enumeration (orbit counting): a count of the categories on a
//! fixed arrow set that shares nothing with the enumerator's filling and lex-leader logic, and
//! the identity that ties it to the classes the enumerator generates.
//!
//! # What "labelled" means here
//!
//! A *labelled category with `n` arrows* is a category whose set of arrows is `{0, …, n-1}`,
//! given by its composition as a partial binary operation on that set. The objects are not
//! labelled separately: they are the identity arrows (an object *is* its identity), and the
//! partial operation determines everything else (the identities are its two-sided units, the
//! domain of `f` is the identity `e` with `f∘e` defined, the codomain the one with `e∘f`
//! defined). Two labelled categories are equal exactly when their partial operations are equal.
//! `labelled(n, k)` is the number of them with `k` objects.
//!
//! # The identity checked
//!
//! The symmetric group `S_n` acts on the labelled categories by renaming arrows; the orbits are
//! the isomorphism classes (an isomorphism of categories is a bijection of arrows that preserves
//! the partial operation), and the stabiliser of a labelled category `C` is its automorphism
//! group `Aut(C)`: the permutations of the arrows that preserve composition, i.e. the functors
//! `C → C` that are bijective on arrows (and hence on objects). By the orbit-stabiliser theorem
//! the orbit of `C` has `n!/|Aut(C)|` elements, so
//!
//! ```text
//! labelled(n, k) = Σ over the isomorphism classes C with n arrows and k objects of n!/|Aut(C)|
//! ```
//!
//! [`check`] computes both sides: the left by [`count`], a plain backtracking over composition
//! tables with no isomorphism rejection, the right by [`orbit_sum`] over the classes that
//! [`super::enumerate`] generates, with `|Aut(C)|` from [`automorphisms`] (the functor search of
//! [`crate::search::functors`] with the constraint "isomorphism", every automorphism re-checked
//! by the kernel). A class the enumerator missed makes the right side too small by its orbit
//! size, a class generated twice (two isomorphic tables) makes it too large by the same amount.
//! Every orbit has at least one element, so either shows as a mismatch; the only way to hide
//! one is a miss and a duplicate with equal orbit sizes in the same cell, and duplicates are
//! excluded separately (the enumerator's tests and `--verify` check that no two generated
//! categories have the same canonical form).
//!
//! # The counter
//!
//! [`count`] fixes the identity arrows to be `0, …, k-1` and multiplies by `C(n, k)`, the number
//! of ways to choose which arrows are identities: renaming arrows by any permutation that maps a
//! set `S` of `k` arrows onto `{0, …, k-1}` is a bijection between the labelled categories whose
//! identities are `S` and those whose identities are `0, …, k-1`. ([`Counting::every_identity_set`]
//! skips this step and counts every `S`; the tests check that both agree.) Then every assignment
//! of domain and codomain (among the `k` objects) to each of the `n-k` other arrows, and for
//! each, every table: the composite of each composable pair of non-identity arrows is chosen
//! among the arrows with the right ends, by backtracking, and each associativity triple
//! `(h∘g)∘f = h∘(g∘f)` is checked as soon as its four cells are known (the cell just set in any
//! of its four places). Identities compose as units by construction. With
//! [`Counting::kernel_check`] every table counted is also built and checked by the kernel
//! (Light's test), which the tests use to check the incremental associativity check.
//!
//! Complexity: the number of labelled categories, times the dead ends, times `O(n²)` per node;
//! `n ≤ 6` takes well under a second, `n = 7` about a minute (figures in BENCHMARKS.md).
//!
//! # Example
//!
//! ```
//! use catcheck::enumerate::labelled::{check, count, Counting};
//! // The monoids on {0, 1}: 0 or 1 is the unit, the other element squares to itself or to the unit.
//! assert_eq!(count(2, 1, &Counting::default()).unwrap(), 4);
//! let c = check(4, None, &mut |_, _| {}).unwrap();
//! assert!(c.holds());
//! assert_eq!(c.cells[1].labelled, c.cells[1].orbit_sum); // one object: the monoids of order 4
//! ```

use super::{enumerate_budgeted, Options, MAX_ARROWS};
use crate::construct::{from_fn, ConstructError};
use crate::core::Category;
use crate::search::functors::{search, Constraints};
use crate::search::{Budget, Completion, SearchError};
use std::fmt;

/// How [`count`] counts.
#[derive(Debug, Clone, Copy, Default)]
pub struct Counting {
    /// Count the tables for every choice of the identity arrows, instead of those with
    /// identities `0, …, k-1` times `C(n, k)`.
    pub every_identity_set: bool,
    /// Build every table counted and check it with the kernel (slow; for the tests).
    pub kernel_check: bool,
}

/// Why a labelled count or an orbit sum was not computed.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub enum LabelledError {
    /// More arrows than [`MAX_ARROWS`].
    TooLarge {
        /// The number of arrows asked for.
        arrows: usize,
    },
    /// With [`Counting::kernel_check`], a table the counter counted is not a category (an
    /// internal error of the counter).
    Rejected(ConstructError),
    /// A category the enumerator generated is not a category (an internal error).
    NotACategory(String),
    /// The automorphism search failed (an internal error: an automorphism the kernel rejects).
    Automorphisms(SearchError),
    /// The budget of [`check_within`] ran out: in the cell of `objects` objects, in `stage`
    /// (`"labelled"`: the plain count, `"orbits"`: the classes and their automorphisms), after
    /// `cells_done` whole cells and `nodes` search nodes of the stage.
    OutOfBudget {
        /// The object number of the cell.
        objects: usize,
        /// `"labelled"` or `"orbits"`.
        stage: &'static str,
        /// The cells finished before.
        cells_done: usize,
        /// Search nodes of the stopped stage (the counter's; 0 for the orbit stage).
        nodes: u64,
    },
    /// The automorphism count does not divide `n!` (an internal error: the automorphisms are a
    /// subgroup of the permutations of the arrows).
    NotADivisor {
        /// The number of automorphisms found.
        automorphisms: u64,
        /// The number of arrows.
        arrows: usize,
    },
}

impl fmt::Display for LabelledError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LabelledError::TooLarge { arrows } => write!(
                f,
                "{arrows} arrows: at most {MAX_ARROWS} arrows are supported"
            ),
            LabelledError::OutOfBudget {
                objects,
                stage,
                cells_done,
                nodes,
            } => write!(
                f,
                "the budget ran out in the cell of {objects} objects ({stage} stage, {nodes} search nodes) after {cells_done} whole cells"
            ),
            LabelledError::Rejected(e) => write!(
                f,
                "internal error: the labelled counter counted a table that is not a category: {e}"
            ),
            LabelledError::NotACategory(e) => write!(
                f,
                "internal error: the enumerator produced a table that is not a category: {e}"
            ),
            LabelledError::Automorphisms(e) => {
                write!(f, "internal error: automorphisms of a generated category: {e}")
            }
            LabelledError::NotADivisor {
                automorphisms,
                arrows,
            } => write!(
                f,
                "internal error: {automorphisms} automorphisms found, which does not divide {arrows}!"
            ),
        }
    }
}

impl std::error::Error for LabelledError {}

fn factorial(n: usize) -> u128 {
    (1..=n as u128).product()
}

fn binomial(n: usize, k: usize) -> u128 {
    if k > n {
        return 0;
    }
    let mut r: u128 = 1;
    for i in 0..k as u128 {
        r = r * (n as u128 - i) / (i + 1);
    }
    r
}

/// The number of labelled categories with `arrows` arrows and `objects` objects (see the module
/// documentation), by plain backtracking over tables.
///
/// Errors: [`LabelledError::TooLarge`] above [`MAX_ARROWS`] arrows; with
/// [`Counting::kernel_check`], [`LabelledError::Rejected`] if a counted table is not a category.
pub fn count(arrows: usize, objects: usize, how: &Counting) -> Result<u128, LabelledError> {
    count_within(arrows, objects, how, &Budget::unlimited()).map(|(c, _)| c)
}

/// [`count`] within `budget` (read every [`crate::search::budget::CLOCK_EVERY`] nodes of the
/// backtracking): the count and the search nodes, or [`LabelledError::OutOfBudget`] (with
/// `objects` and `nodes` filled in; the caller sets `cells_done`).
pub(crate) fn count_within(
    arrows: usize,
    objects: usize,
    how: &Counting,
    budget: &Budget,
) -> Result<(u128, u64), LabelledError> {
    if arrows > MAX_ARROWS {
        return Err(LabelledError::TooLarge { arrows });
    }
    if objects > arrows || (objects == 0) != (arrows == 0) {
        return Ok((0, 0));
    }
    if arrows == 0 {
        return Ok((1, 0)); // the empty category
    }
    let mut nodes = 0u64;
    if how.every_identity_set {
        let mut total = 0u128;
        for mask in 0u32..(1 << arrows) {
            if mask.count_ones() as usize == objects {
                let ids: Vec<usize> = (0..arrows).filter(|&a| mask >> a & 1 == 1).collect();
                let (found, n) = Counter::new(arrows, ids, how.kernel_check, budget.clone(), nodes)
                    .run(objects)?;
                nodes = n;
                total += found as u128;
            }
        }
        Ok((total, nodes))
    } else {
        let ids: Vec<usize> = (0..objects).collect();
        let (fixed, nodes) =
            Counter::new(arrows, ids, how.kernel_check, budget.clone(), nodes).run(objects)?;
        Ok((binomial(arrows, objects) * fixed as u128, nodes))
    }
}

const NONE: u8 = u8::MAX;

/// The backtracking state: identities given, ends and tables enumerated.
struct Counter {
    n: usize,
    /// `ids[x]` = the identity arrow of object `x`.
    ids: Vec<usize>,
    /// The non-identity arrows.
    others: Vec<usize>,
    /// The ends (object indices) of each arrow.
    dom: Vec<usize>,
    cod: Vec<usize>,
    /// `tab[g*n + f]` = `g∘f`, or [`NONE`].
    tab: Vec<u8>,
    /// The cells to fill and the candidates of each.
    cells: Vec<(usize, usize)>,
    cand: Vec<Vec<u8>>,
    kernel: bool,
    found: u64,
    error: Option<LabelledError>,
    budget: Budget,
    /// Search nodes (ends chosen and cells set), for the budget.
    nodes: u64,
    stopped: bool,
}

impl Counter {
    fn new(n: usize, ids: Vec<usize>, kernel: bool, budget: Budget, nodes: u64) -> Counter {
        let mut dom = vec![usize::MAX; n];
        let mut cod = vec![usize::MAX; n];
        for (x, &e) in ids.iter().enumerate() {
            dom[e] = x;
            cod[e] = x;
        }
        let others = (0..n).filter(|a| !ids.contains(a)).collect();
        Counter {
            n,
            ids,
            others,
            dom,
            cod,
            tab: vec![NONE; n * n],
            cells: Vec::new(),
            cand: Vec::new(),
            kernel,
            found: 0,
            error: None,
            budget,
            nodes,
            stopped: false,
        }
    }

    /// The count and the node counter, or why not (`objects` names the cell when the budget
    /// runs out).
    fn run(mut self, objects: usize) -> Result<(u64, u64), LabelledError> {
        self.ends(0);
        if self.stopped {
            return Err(LabelledError::OutOfBudget {
                objects,
                stage: "labelled",
                cells_done: 0,
                nodes: self.nodes,
            });
        }
        match self.error {
            Some(e) => Err(e),
            None => Ok((self.found, self.nodes)),
        }
    }

    /// One more search node; whether the budget says stop (then remembered).
    #[inline]
    fn step(&mut self) -> bool {
        self.nodes += 1;
        if !self.stopped && self.budget.exhausted(self.nodes) {
            self.stopped = true;
        }
        self.stopped
    }

    /// Every choice of ends for the non-identity arrows from the `i`-th on.
    fn ends(&mut self, i: usize) {
        if self.error.is_some() || self.step() {
            return;
        }
        let k = self.ids.len();
        if i < self.others.len() {
            let a = self.others[i];
            for d in 0..k {
                for c in 0..k {
                    self.dom[a] = d;
                    self.cod[a] = c;
                    self.ends(i + 1);
                }
            }
            return;
        }
        self.prepare();
        if self.cand.iter().all(|c| !c.is_empty()) {
            self.fill(0);
        }
    }

    /// The unit cells, and the cells to fill with their candidates, for the current ends.
    fn prepare(&mut self) {
        let n = self.n;
        self.tab.fill(NONE);
        for f in 0..n {
            self.tab[self.ids[self.cod[f]] * n + f] = f as u8;
            self.tab[f * n + self.ids[self.dom[f]]] = f as u8;
        }
        self.cells.clear();
        self.cand.clear();
        for &g in &self.others {
            for &f in &self.others {
                if self.cod[f] == self.dom[g] {
                    self.cells.push((g, f));
                }
            }
        }
        // Small squares first: the cells among the first arrows, so that triples close early.
        self.cells.sort_by_key(|&(g, f)| (g.max(f), f, g));
        for &(g, f) in &self.cells {
            let c: Vec<u8> = (0..n)
                .filter(|&h| self.dom[h] == self.dom[f] && self.cod[h] == self.cod[g])
                .map(|h| h as u8)
                .collect();
            self.cand.push(c);
        }
    }

    fn fill(&mut self, i: usize) {
        if self.error.is_some() || self.step() {
            return;
        }
        if i == self.cells.len() {
            self.leaf();
            return;
        }
        let (g, f) = self.cells[i];
        for j in 0..self.cand[i].len() {
            let v = self.cand[i][j];
            self.tab[g * self.n + f] = v;
            if self.associative_at(g, f) {
                self.fill(i + 1);
            }
        }
        self.tab[g * self.n + f] = NONE;
    }

    #[inline]
    fn t(&self, a: usize, b: usize) -> u8 {
        self.tab[a * self.n + b]
    }

    /// Checks every triple in which the cell `(g, f)` (just set) is one of the four cells and
    /// whose other cells are known.
    fn associative_at(&self, g: usize, f: usize) -> bool {
        let n = self.n;
        let v = self.t(g, f);
        let ok = |l: u8, r: u8| l == NONE || r == NONE || l == r;
        let at = |a: u8, b: u8| {
            if a == NONE || b == NONE {
                NONE
            } else {
                self.t(a as usize, b as usize)
            }
        };
        for x in 0..n {
            // (g∘f)∘x = g∘(f∘x)
            if !ok(at(v, x as u8), at(g as u8, self.t(f, x))) {
                return false;
            }
            // (x∘g)∘f = x∘(g∘f)
            if !ok(at(self.t(x, g), f as u8), at(x as u8, v)) {
                return false;
            }
            for y in 0..n {
                // g = x∘y: (x∘y)∘f = x∘(y∘f)
                if self.t(x, y) == g as u8 && !ok(v, at(x as u8, self.t(y, f))) {
                    return false;
                }
                // f = x∘y: (g∘x)∘y = g∘(x∘y)
                if self.t(x, y) == f as u8 && !ok(at(self.t(g, x), y as u8), v) {
                    return false;
                }
            }
        }
        true
    }

    fn leaf(&mut self) {
        self.found += 1;
        if !self.kernel {
            return;
        }
        let n = self.n;
        let ends: Vec<(usize, usize)> = (0..n).map(|a| (self.dom[a], self.cod[a])).collect();
        let tab = &self.tab;
        if let Err(e) = from_fn(self.ids.len(), &ends, &self.ids, |g, f| {
            tab[g * n + f] as usize
        }) {
            self.error = Some(LabelledError::Rejected(e));
        }
    }
}

/// `|Aut(C)|`: the number of functors `C → C` bijective on objects and arrows, found by the
/// functor search of [`crate::search::functors`] (each re-checked by the kernel), with no budget.
pub fn automorphisms(c: &Category) -> Result<u64, LabelledError> {
    automorphisms_within(c, &Budget::unlimited())?
        .ok_or_else(|| LabelledError::NotACategory("an unlimited budget ran out".to_string()))
}

/// [`automorphisms`] within `budget`: `None` when it runs out.
fn automorphisms_within(c: &Category, budget: &Budget) -> Result<Option<u64>, LabelledError> {
    let cons = Constraints {
        isomorphism: true,
        ..Constraints::default()
    };
    let stats = search(c, c, &cons, budget, |_| true).map_err(LabelledError::Automorphisms)?;
    Ok(match stats.completion {
        Completion::Complete => Some(stats.found),
        Completion::OutOfBudget => None,
    })
}

/// `Σ n!/|Aut(C)|` over the given categories, each with `arrows` arrows (the orbit sizes under
/// renaming arrows). Errors: an automorphism search failed, or an automorphism count does not
/// divide `n!` (both internal errors).
pub fn orbit_sum_of<'a>(
    arrows: usize,
    cats: impl IntoIterator<Item = &'a Category>,
) -> Result<u128, LabelledError> {
    let nf = factorial(arrows);
    let mut sum = 0u128;
    for c in cats {
        let aut = automorphisms(c)?;
        if aut == 0 || !nf.is_multiple_of(aut as u128) {
            return Err(LabelledError::NotADivisor {
                automorphisms: aut,
                arrows,
            });
        }
        sum += nf / aut as u128;
    }
    Ok(sum)
}

/// One cell `(n, k)` of [`check`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CellCheck {
    /// The number of objects `k`.
    pub objects: usize,
    /// The isomorphism classes the enumerator generated.
    pub classes: u64,
    /// The labelled count of [`count`].
    pub labelled: u128,
    /// `Σ n!/|Aut(C)|` over the classes generated.
    pub orbit_sum: u128,
}

impl CellCheck {
    /// Whether the two sides agree.
    pub fn holds(&self) -> bool {
        self.labelled == self.orbit_sum
    }
}

/// The result of [`check`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LabelledCheck {
    /// The number of arrows.
    pub arrows: usize,
    /// One entry per object number checked, in increasing order.
    pub cells: Vec<CellCheck>,
}

impl LabelledCheck {
    /// Whether every cell agrees.
    pub fn holds(&self) -> bool {
        self.cells.iter().all(CellCheck::holds)
    }

    /// The labelled count over all cells checked.
    pub fn labelled(&self) -> u128 {
        self.cells.iter().map(|c| c.labelled).sum()
    }

    /// The orbit sum over all cells checked.
    pub fn orbit_sum(&self) -> u128 {
        self.cells.iter().map(|c| c.orbit_sum).sum()
    }
}

/// The orbit sum over the classes the enumerator generates with `arrows` arrows and `objects`
/// objects, and the number of classes.
pub fn orbit_sum(arrows: usize, objects: usize) -> Result<(u64, u128), LabelledError> {
    orbit_sum_within(arrows, objects, &Budget::unlimited())
}

/// [`orbit_sum`] within `budget` (the enumeration and each automorphism search read it), or
/// [`LabelledError::OutOfBudget`] with stage `"orbits"`.
pub(crate) fn orbit_sum_within(
    arrows: usize,
    objects: usize,
    budget: &Budget,
) -> Result<(u64, u128), LabelledError> {
    if arrows > MAX_ARROWS {
        return Err(LabelledError::TooLarge { arrows });
    }
    let nf = factorial(arrows);
    let mut classes = 0u64;
    let mut sum = 0u128;
    let mut error = None;
    let out = LabelledError::OutOfBudget {
        objects,
        stage: "orbits",
        cells_done: 0,
        nodes: 0,
    };
    let done = enumerate_budgeted(
        &Options {
            arrows,
            objects: Some(objects),
            skeletal: false,
        },
        &mut |found| {
            if error.is_some() {
                return;
            }
            let r = found
                .category()
                .map_err(|e| LabelledError::NotACategory(e.to_string()))
                .and_then(|c| automorphisms_within(&c, budget));
            match r {
                Ok(None) => error = Some(out.clone()),
                Ok(Some(aut)) if aut > 0 && nf.is_multiple_of(aut as u128) => {
                    classes += 1;
                    sum += nf / aut as u128;
                }
                Ok(Some(aut)) => {
                    error = Some(LabelledError::NotADivisor {
                        automorphisms: aut,
                        arrows,
                    })
                }
                Err(e) => error = Some(e),
            }
        },
        &mut |_, _, _| {},
        budget,
    );
    match (error, done) {
        (Some(e), _) => Err(e),
        (None, None) => Err(out),
        (None, Some(_)) => Ok((classes, sum)),
    }
}

/// The labelled cross-check for `arrows` arrows and `objects` objects (every object number
/// `0..=arrows` when `None`): for each cell, [`count`] against [`orbit_sum`]. `progress(k,
/// stage)` is called before each stage (`"labelled"`, `"orbits"`) of each cell.
pub fn check(
    arrows: usize,
    objects: Option<usize>,
    progress: &mut dyn FnMut(usize, &'static str),
) -> Result<LabelledCheck, LabelledError> {
    check_within(arrows, objects, progress, &Budget::unlimited())
}

/// [`check`] within `budget`: both stages of every cell read it, and
/// [`LabelledError::OutOfBudget`] says in which cell and stage it ran out.
pub fn check_within(
    arrows: usize,
    objects: Option<usize>,
    progress: &mut dyn FnMut(usize, &'static str),
    budget: &Budget,
) -> Result<LabelledCheck, LabelledError> {
    if arrows > MAX_ARROWS {
        return Err(LabelledError::TooLarge { arrows });
    }
    let ks: Vec<usize> = match objects {
        Some(k) => vec![k],
        None => (0..=arrows).collect(),
    };
    let mut cells = Vec::new();
    for k in ks {
        let done = cells.len();
        let at = |e: LabelledError| match e {
            LabelledError::OutOfBudget {
                objects,
                stage,
                nodes,
                ..
            } => LabelledError::OutOfBudget {
                objects,
                stage,
                cells_done: done,
                nodes,
            },
            e => e,
        };
        progress(k, "labelled");
        let (labelled, _) = count_within(arrows, k, &Counting::default(), budget).map_err(at)?;
        progress(k, "orbits");
        let (classes, orbit_sum) = orbit_sum_within(arrows, k, budget).map_err(at)?;
        cells.push(CellCheck {
            objects: k,
            classes,
            labelled,
            orbit_sum,
        });
    }
    Ok(LabelledCheck { arrows, cells })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_counts_by_hand() {
        let c = Counting::default();
        assert_eq!(count(0, 0, &c).unwrap(), 1);
        assert_eq!(count(1, 0, &c).unwrap(), 0);
        assert_eq!(count(1, 1, &c).unwrap(), 1);
        // Two objects, two arrows: the discrete category; which arrow is which identity does
        // not matter (objects are their identities).
        assert_eq!(count(2, 2, &c).unwrap(), 1);
        // Z2 and {1, e} with e² = e, each with either element as the unit.
        assert_eq!(count(2, 1, &c).unwrap(), 4);
        // Three arrows, two objects: one non-identity arrow between them (2 directions × 3
        // choices of which arrow it is), or an endo-arrow at one of the objects (2 objects ×
        // 2 tables × 3 choices of the non-identity arrow).
        assert_eq!(count(3, 2, &c).unwrap(), 6 + 12);
    }
}
