//! The SmallCategories database's normal form: the lexicographically least composition table of
//! an isomorphism class.
//!
//! # The database's convention
//!
//! The SmallCategories database (Ben Spitz, <https://github.com/diracdeltafunk/SmallCategories>,
//! public domain) writes a category with `n` arrows and `k` objects as an `n×n` matrix `m` with
//! `m[i][j] = i∘j`, or `n` when `i∘j` is undefined ([`crate::theory::table`]). Its generator
//! fixes arrows `0..k` to be the identities (object `x` is identity `x`) and arrows `k..n` the
//! other arrows; each line of its files is the least, in the lexicographic order of the matrix
//! read row by row, of the tables `m^σ[σ(i)][σ(j)] = σ(m[i][j])` over the relabellings `σ` that
//! map identities to `0..k` and the other arrows to `k..n` (the group `S_k × S_{n−k}` of its
//! `process-minion-out`). [`lexmin_form`] computes that table for a checked category, so its
//! [`Canonical::table_line`] is a line of the database's file `cats<n>-<k>.txt`.
//!
//! # The search
//!
//! A branch-and-bound search assigns the new labels `0, 1, 2, …` in order, choosing the arrow
//! that gets each (an identity for labels below `k`, another arrow above). At a node with
//! labels `0..t` assigned, the relabelled table is read row by row against the best complete
//! table found so far: an entry whose row and column arrows are assigned is known exactly when
//! the composite is undefined or assigned, and is at least `t` otherwise; an entry whose column
//! is not assigned is bounded by the values over the arrows that may still take that label
//! (exact when they all agree, as for the row of an identity). The first entry that is not
//! equal to the best's decides: greater (or a lower bound above the best's) prunes the subtree;
//! smaller or undecided goes on. Two candidates `x`, `y` for the same label are interchangeable
//! when the transposition `(x y)` is an automorphism (it fixes every assigned arrow, so it maps
//! the subtree of `x` onto that of `y`, with the same tables): only the first is explored.
//! Likewise two leaves with equal tables give an automorphism `λ₁⁻¹∘λ₂`, and a candidate in the
//! orbit of a tried one under the automorphisms found that fix every assigned arrow is skipped
//! (nauty's orbit pruning).
//!
//! Every complete table the search compares is a relabelling in the group, and a subtree is cut
//! only when all its tables are greater than one seen or are those of an explored subtree, so
//! the least table is found. The relabelling is re-checked by the kernel as an isomorphism
//! ([`Canonical::verify`]) before it is returned.

use super::{CanonError, Canonical, SearchStats, MAX_ARROWS};
use crate::core::axioms::grouped;
use crate::core::Category;
use crate::search::budget::Budget;

/// The most automorphisms found at leaves kept for pruning (beside the group known at the start).
const MAX_AUTOMORPHISMS: usize = 256;

/// The most elements of the automorphism group listed before the search (the generators the
/// canonical search found, closed under composition), and the most table entries they hold.
const MAX_GROUP: usize = 5040;
const MAX_GROUP_ENTRIES: usize = 1 << 21;

/// What the prefix of a partial relabelling says against the best table.
enum Verdict {
    /// Every completion is greater than the best: cut.
    Prune,
    /// Some completion may be smaller or equal: go on.
    Open,
}

struct Search {
    n: usize,
    k: usize,
    /// `table[a·n + b]`: the composite `a∘b` (old labels), `n` when undefined.
    table: Vec<usize>,
    is_id: Vec<bool>,
    /// `twin[x·n + y]`: the transposition `(x y)` is an automorphism.
    twin: Vec<bool>,
    /// `label[a]`: the new label of old arrow `a` (`n` while unassigned).
    label: Vec<usize>,
    /// `at[p]`: the old arrow with new label `p`.
    at: Vec<usize>,
    best: Option<(Vec<usize>, Vec<usize>)>,
    /// Automorphisms, as maps of old labels: the group listed before the search (the first
    /// `known`), then those found at leaves with equal tables.
    automorphisms: Vec<Vec<usize>>,
    /// How many of `automorphisms` were listed before the search.
    known: usize,
    stats: SearchStats,
    max_nodes: u64,
    budget: Budget,
}

impl Search {
    /// Bounds `(lo, hi)` on the entry `(i, j)` of the relabelled table at a node with labels
    /// `0..t` assigned (`i < t`); `lo == hi` when it is known.
    fn bounds(&self, t: usize, i: usize, j: usize) -> (usize, usize) {
        let n = self.n;
        let a = self.at[i];
        let value_with = |x: usize, x_label: usize| -> (usize, usize) {
            let c = self.table[a * n + x];
            if c == n {
                (n, n)
            } else if c == x {
                (x_label, x_label)
            } else if self.label[c] < n {
                (self.label[c], self.label[c])
            } else {
                (t, n - 1)
            }
        };
        if j < t {
            value_with(self.at[j], j)
        } else {
            let want_id = j < self.k;
            let mut lo = usize::MAX;
            let mut hi = 0;
            for x in 0..n {
                if self.label[x] == n && self.is_id[x] == want_id {
                    let (l, h) = value_with(x, j);
                    lo = lo.min(l);
                    hi = hi.max(h);
                }
            }
            (lo, hi)
        }
    }

    fn verdict(&self, t: usize) -> Verdict {
        let Some((best, _)) = &self.best else {
            return Verdict::Open;
        };
        let n = self.n;
        for i in 0..t {
            for j in 0..n {
                let b = best[i * n + j];
                let (lo, hi) = self.bounds(t, i, j);
                if lo > b {
                    return Verdict::Prune;
                }
                if lo != hi || lo < b {
                    return Verdict::Open;
                }
            }
        }
        Verdict::Open
    }

    fn leaf(&mut self) {
        let n = self.n;
        self.stats.leaves += 1;
        let mut t = vec![0usize; n * n];
        for i in 0..n {
            for j in 0..n {
                let c = self.table[self.at[i] * n + self.at[j]];
                t[i * n + j] = if c == n { n } else { self.label[c] };
            }
        }
        match &self.best {
            Some((b, best_label)) if *b == t => {
                // equal tables: `a ↦ λ_best⁻¹(λ(a))` is an automorphism
                if self.automorphisms.len() < self.known + MAX_AUTOMORPHISMS {
                    let mut best_at = vec![0usize; n];
                    for (a, &p) in best_label.iter().enumerate() {
                        best_at[p] = a;
                    }
                    let g: Vec<usize> = (0..n).map(|a| best_at[self.label[a]]).collect();
                    self.automorphisms.push(g);
                }
            }
            Some((b, _)) if *b <= t => {}
            _ => self.best = Some((t, self.label.clone())),
        }
    }

    /// Whether `x` is the image of a tried candidate under the automorphisms that fix the
    /// arrows labelled `0..t`: those of the group listed first in `stab` (the ones that fix
    /// them), and those found at leaves since.
    fn in_orbit(&self, t: usize, stab: &[usize], tried: &[usize], x: usize) -> bool {
        if tried.is_empty() {
            return false;
        }
        let gens: Vec<&Vec<usize>> = stab
            .iter()
            .map(|&i| &self.automorphisms[i])
            .chain(
                self.automorphisms[self.known..]
                    .iter()
                    .filter(|g| self.at[..t].iter().all(|&a| g[a] == a)),
            )
            .collect();
        if gens.is_empty() {
            return false;
        }
        let mut seen = vec![false; self.n];
        let mut stack: Vec<usize> = tried.to_vec();
        for &y in tried {
            seen[y] = true;
        }
        while let Some(y) = stack.pop() {
            for g in &gens {
                let z = g[y];
                if !seen[z] {
                    if z == x {
                        return true;
                    }
                    seen[z] = true;
                    stack.push(z);
                }
            }
        }
        false
    }

    /// The subtree of the node with labels `0..t` assigned; `stab` lists the automorphisms of
    /// the group listed first that fix the arrows labelled `0..t`.
    fn go(&mut self, t: usize, stab: &[usize]) -> Result<(), CanonError> {
        self.stats.nodes += 1;
        if self.stats.nodes > self.max_nodes {
            return Err(CanonError::OutOfBudget {
                nodes: self.stats.nodes,
            });
        }
        if self.budget.expired() {
            return Err(CanonError::OutOfTime {
                phase: "least-table search",
                progress: format!(
                    "{} tree nodes, {} leaves, at label {t} of {}",
                    grouped(self.stats.nodes),
                    grouped(self.stats.leaves),
                    self.n
                ),
                nodes: self.stats.nodes,
            });
        }
        if t == self.n {
            self.leaf();
            return Ok(());
        }
        if let Verdict::Prune = self.verdict(t) {
            return Ok(());
        }
        let n = self.n;
        let want_id = t < self.k;
        let mut tried: Vec<usize> = Vec::new();
        for x in 0..n {
            if self.label[x] != n || self.is_id[x] != want_id {
                continue;
            }
            if tried.iter().any(|&y| self.twin[y * n + x]) || self.in_orbit(t, stab, &tried, x) {
                self.stats.automorphisms += 1;
                continue;
            }
            tried.push(x);
            self.label[x] = t;
            self.at[t] = x;
            let fixing: Vec<usize> = stab
                .iter()
                .copied()
                .filter(|&i| self.automorphisms[i][x] == x)
                .collect();
            let r = self.go(t + 1, &fixing);
            self.label[x] = n;
            r?;
        }
        Ok(())
    }
}

/// The automorphism group of `c` as far as it is listed before the search: the automorphisms
/// the canonical search ([`super::search`]) finds, each re-checked on `table` (an automorphism
/// maps every composite to the composite of the images, and identities to identities), closed
/// under composition up to [`MAX_GROUP`] elements (a part of the group when it is larger: any
/// automorphisms prune soundly). Nothing when that search runs out of `max_nodes`; its deadline
/// is the least-table search's.
fn known_group(
    c: &Category,
    table: &[usize],
    is_id: &[bool],
    n: usize,
    max_nodes: u64,
    budget: &Budget,
) -> Result<Vec<Vec<usize>>, CanonError> {
    let out_of_time = |phase: &'static str, progress: String| CanonError::OutOfTime {
        phase,
        progress,
        nodes: 0,
    };
    if n == 0 {
        return Ok(Vec::new());
    }
    let col =
        super::refine::initial_within(c, budget).map_err(|e| out_of_time(e.phase, e.progress))?;
    let gens = match super::search::automorphisms_within(c, col, max_nodes, budget) {
        Ok(g) => g,
        Err(e) => match e.time {
            Some((phase, progress)) => return Err(out_of_time(phase, progress)),
            None => return Ok(Vec::new()),
        },
    };
    let is_auto = |g: &[usize]| {
        let img = |a: usize| if a == n { n } else { g[a] };
        let mut hit = vec![false; n];
        g.iter()
            .all(|&y| y < n && !std::mem::replace(&mut hit[y], true))
            && (0..n).all(|a| (0..n).all(|b| img(table[a * n + b]) == table[g[a] * n + g[b]]))
            && (0..n).all(|a| is_id[g[a]] == is_id[a])
    };
    let gens: Vec<Vec<usize>> = gens
        .into_iter()
        .map(|g| g.into_iter().map(|y| y as usize).collect::<Vec<usize>>())
        .filter(|g| g.len() == n && is_auto(g))
        .collect();
    let cap = MAX_GROUP.min(MAX_GROUP_ENTRIES / n).max(1);
    let identity: Vec<usize> = (0..n).collect();
    let mut seen = std::collections::HashSet::new();
    seen.insert(identity.clone());
    let mut group = vec![identity];
    let mut i = 0;
    while i < group.len() && group.len() < cap {
        if budget.expired() {
            return Err(out_of_time(
                "automorphism group",
                format!("{} elements", group.len()),
            ));
        }
        for g in &gens {
            let h: Vec<usize> = group[i].iter().map(|&a| g[a]).collect();
            if group.len() < cap && seen.insert(h.clone()) {
                group.push(h);
            }
        }
        i += 1;
    }
    Ok(group)
}

/// Whether the transposition `(x y)` is an automorphism of the table.
fn transposition_is_automorphism(table: &[usize], n: usize, x: usize, y: usize) -> bool {
    let tau = |a: usize| {
        if a == x {
            y
        } else if a == y {
            x
        } else {
            a
        }
    };
    (0..n).all(|a| (0..n).all(|b| tau(table[a * n + b]) == table[tau(a) * n + tau(b)]))
}

/// The SmallCategories database's form of a category, with the default node budget: the
/// lexicographically least table of its class with the identities first (see the module
/// documentation).
///
/// # Arguments
/// `c`: a checked explicit category.
///
/// # Returns
/// The relabelling (identities to `0..k`, object `x` to the label of its identity) and the
/// relabelled category; [`Canonical::table_line`] is the database's line, and two inputs give
/// equal lines exactly when they are isomorphic. The relabelling has been re-checked by the
/// kernel.
///
/// # Errors
/// [`CanonError::TooLarge`] above [`MAX_ARROWS`] arrows, [`CanonError::OutOfBudget`] when the
/// search exceeds [`super::DEFAULT_MAX_NODES`] nodes.
///
/// # Complexity
/// Exponential in the worst case (at most `k!·(n−k)!` leaves); each node costs `O(n³)`. The
/// database's categories with 11 and 12 arrows, relabelled, took at most 111,916 nodes each in
/// the runs of GUIDE.md; groups are the hard case (every row is a permutation).
///
/// # Example
///
/// ```
/// use catcheck::canon::lexmin_form;
/// use catcheck::construct::cyclic_group;
/// let z3 = cyclic_group(3).unwrap();
/// // the line of Z/3 in the database's file cats3-1.txt
/// assert_eq!(lexmin_form(&z3).unwrap().table_line(), "[[0, 1, 2], [1, 2, 0], [2, 0, 1]]");
/// ```
pub fn lexmin_form(c: &Category) -> Result<Canonical, CanonError> {
    lexmin_form_with_budget(c, super::DEFAULT_MAX_NODES)
}

/// As [`lexmin_form`] with a budget on search-tree nodes.
pub fn lexmin_form_with_budget(c: &Category, max_nodes: u64) -> Result<Canonical, CanonError> {
    lexmin_form_within(c, max_nodes, &Budget::unlimited())
}

/// As [`lexmin_form_with_budget`], also stopping when `budget`'s deadline passes
/// ([`CanonError::OutOfTime`]): the clock is read while the automorphism test of the
/// transpositions runs and at every search node.
pub fn lexmin_form_within(
    c: &Category,
    max_nodes: u64,
    budget: &Budget,
) -> Result<Canonical, CanonError> {
    let n = c.n_arrows();
    if n > MAX_ARROWS {
        return Err(CanonError::TooLarge { arrows: n });
    }
    let k = c.n_objects();
    let mut table = vec![n; n * n];
    for g in c.arrows() {
        for f in c.arrows() {
            if let Some(h) = c.compose(g, f) {
                table[g.index() * n + f.index()] = h.index();
            }
        }
    }
    let mut is_id = vec![false; n];
    for x in c.objects() {
        is_id[c.identity(x).index()] = true;
    }
    let mut twin = vec![false; n * n];
    for x in 0..n {
        if budget.expired() {
            return Err(CanonError::OutOfTime {
                phase: "transposition test",
                progress: format!("{x} of {n} arrows"),
                nodes: 0,
            });
        }
        for y in x + 1..n {
            if is_id[x] == is_id[y] && transposition_is_automorphism(&table, n, x, y) {
                twin[x * n + y] = true;
                twin[y * n + x] = true;
            }
        }
    }
    let group = known_group(c, &table, &is_id, n, max_nodes, budget)?;
    let known = group.len();
    let mut s = Search {
        n,
        k,
        table,
        is_id,
        twin,
        label: vec![n; n],
        at: vec![n; n],
        best: None,
        automorphisms: group,
        known,
        stats: SearchStats::default(),
        max_nodes,
        budget: budget.clone(),
    };
    let all: Vec<usize> = (0..known).collect();
    s.go(0, &all)?;
    // the search always reaches a leaf (the empty category's is the empty labelling)
    let (cert, arrows) = s.best.unwrap_or_default();
    let mut objects = vec![0usize; k];
    for x in c.objects() {
        objects[x.index()] = arrows[c.identity(x).index()];
    }
    let certificate = cert.iter().map(|&x| x as u32).collect();
    super::relabelled(c, arrows, objects, certificate, s.stats, budget)
}
