//! Filling the composition table of a layout: a backtracking search over the composites of
//! non-identity arrows that checks associativity as soon as a triple is fully defined, and keeps
//! only tables that are lexicographically smallest in their orbit under the layout group
//! (orderly generation, with the lex-leader test applied to partial tables for pruning).
//!
//! # Why every category is produced exactly once
//!
//! Cells are the composable pairs `(g, f)` of non-identity arrows, in a fixed order (nested
//! squares: by `max(g, f)`, then `(g, f)`). A table `T` assigns each cell an arrow; a layout permutation `π` acts by
//! `(π·T)(πg, πf) = π(T(g, f))`. Two tables in one layout give isomorphic categories exactly when
//! they are in one orbit (see `super::shape`), so keeping the tables with `T ≤ π·T`
//! (lexicographically, cells in order, arrows compared by index) for every `π` keeps exactly
//! one table per isomorphism class: the orbit's minimum.
//!
//! Pruning is sound: cells are filled in order, so a partial table is a prefix. Comparing
//! `π·T` with `T` cell by cell, position `p` needs `T(p)` and `T(π⁻¹p)`; while both are known
//! and equal the comparison goes on, and if `π·T` is smaller at the first difference, every
//! completion of the prefix is smaller under `π` too and is rejected. When a needed cell is
//! unknown the test is inconclusive for `π` and says nothing. At a full table the test is
//! complete.
//!
//! Associativity: a triple `(h, g, f)` needs the four cells `h∘g`, `(h∘g)∘f`, `g∘f`, `h∘(g∘f)`;
//! when a cell is set, every triple in which it is one of these four and whose other cells are
//! known is checked, so each triple is checked when its last cell is set. Identities are filled
//! in beforehand, so the unit laws hold by construction.
//!
//! The lex-leader test is incremental: a permutation whose comparison stopped at a position
//! waits in the bucket of the cell that position needs, and setting a cell resumes only the
//! permutations in its bucket (with an undo log for the backtracking). Before this, every node
//! resumed every undecided permutation, most of which stopped again at once; the search nodes
//! are the same, and the monoids of order 8 went from 92.6 s to 43.4 s of CPU (BENCHMARKS.md).
//!
//! Complexity: exponential in the number of cells, as any exhaustive enumeration; each node
//! costs `O(n²)` for associativity and, for the lex-leader test, the permutations it wakes
//! (`O(|G| · cells)` in the worst case). The group tables take `|G| · (n + 2 · cells)` bytes,
//! hence [`MAX_GROUP`].

use super::shape::Layout;
use crate::search::budget::{Budget, CLOCK_EVERY};

/// The value of an unknown or undefined cell.
pub const NONE: u8 = u8::MAX;

/// The order in which cells are filled (and compared by the lex-leader test): by nested squares,
/// `max(g, f)` first, so that a prefix is the table of the first arrows among themselves and a
/// permutation that moves few arrows is decided early; then by `(g, f)`.
fn cell_order_key(g: u8, f: u8) -> (u8, u8, u8) {
    (g.max(f), g, f)
}

/// The backtracking state for one layout.
pub struct Filler<'a> {
    lay: &'a Layout,
    n: usize,
    /// `tab[g*n + f]` = `g∘f`, or [`NONE`].
    pub tab: Vec<u8>,
    cells: Vec<(u8, u8)>,
    /// For each cell, the candidates (the arrows `dom f → cod g`).
    cand: Vec<Vec<u8>>,
    /// The number of non-trivial layout permutations.
    n_perms: usize,
    /// The permutations, flat: `perm[pi * n + a]` is the image of arrow `a` under `pi`.
    perm: Vec<u8>,
    /// The inverse cell maps, flat: `inv[pi * cells + p]` is the cell `π⁻¹(p)`.
    inv: Vec<u16>,
    /// For each cell index, the index in `tab`.
    cell_slot: Vec<usize>,
    /// The value of each cell, in cell order (a copy of `tab` that the lex-leader test reads).
    vals: Vec<u8>,
    /// The permutations whose lex-leader comparison is undecided, by the cell that wakes them:
    /// `wait[w]` holds `(pi, p)` when every position before `p` compared equal and position `p`
    /// needs cells `p` and `π⁻¹(p)`, the later of which is `w` (see [`Filler::lex_wake`]).
    wait: Vec<Vec<(u32, u16)>>,
    /// The buckets pushed to, in order, so that a backtrack can pop them (a stack).
    log: Vec<u16>,
    /// Search nodes visited.
    pub nodes: u64,
    /// The limits of the search ([`Filler::set_budget`]; none by default).
    budget: Budget,
    /// Whether the budget ran out: the search stopped early, and what it visited is a part of
    /// the tree only.
    pub stopped: bool,
}

/// The largest layout group the filler accepts (permutation indices are `u32`, and the tables
/// of the group take `perms × (arrows + 2 × cells)` bytes).
pub const MAX_GROUP: usize = 1 << 22;

/// The most bytes the filler's group tables may take ([`table_bytes`]), for one shape and for
/// all the shapes of a cell together (the plan of a census holds them all): 512 MiB. The
/// monoids of order 11 (a group of 10! − 1 permutations over 100 cells, 766 MB) are beyond.
pub const MAX_GROUP_BYTES: u128 = 1 << 29;

/// The bytes of the group tables of the filler of `lay`, without building anything: the
/// permutations (`arrows` bytes each), their inverse cell maps (2 bytes a cell) and a wake-up
/// entry (8 bytes), plus the list the group is built in (`arrows` bytes and 24 of a vector
/// header each).
pub fn table_bytes(lay: &Layout) -> u128 {
    let k = lay.shape.k;
    let c = &lay.shape.counts;
    // cells: composable pairs (g, f) of non-identity arrows, f: x → y, g: y → z
    let mut cells: u128 = 0;
    for y in 0..k {
        let into: u128 = (0..k).map(|x| c[x * k + y] as u128).sum();
        let out: u128 = (0..k).map(|z| c[y * k + z] as u128).sum();
        cells += into * out;
    }
    let n = lay.n as u128;
    lay.group_order()
        .saturating_mul(n + 2 * cells + 8 + n.next_multiple_of(8) + 24)
}

impl<'a> Filler<'a> {
    /// Prepares the search for a layout. Panics if the layout group has more than
    /// [`MAX_GROUP`] elements (callers check with [`Layout::group_order`]).
    pub fn new(lay: &'a Layout) -> Filler<'a> {
        Filler::with_budget(lay, Budget::unlimited()).expect("no budget to run out")
    }

    /// As [`Filler::new`], with `budget` for the search (see [`Filler::set_budget`]) and for
    /// building the group, which reads the clock every [`crate::search::budget::TICK_EVERY`]
    /// permutations: `None` when it runs out first.
    pub(crate) fn with_budget(lay: &'a Layout, budget: Budget) -> Option<Filler<'a>> {
        let n = lay.n;
        let k = lay.shape.k;
        let mut tab = vec![NONE; n * n];
        for f in 0..n {
            let (d, c) = (lay.dom[f] as usize, lay.cod[f] as usize);
            tab[c * n + f] = f as u8; // 1_c ∘ f
            tab[f * n + d] = f as u8; // f ∘ 1_d
        }
        let mut cells: Vec<(u8, u8)> = Vec::new();
        for g in k..n {
            for f in k..n {
                if lay.cod[f] == lay.dom[g] {
                    cells.push((g as u8, f as u8));
                }
            }
        }
        cells.sort_by_key(|&(g, f)| cell_order_key(g, f));
        let nc = cells.len();
        let mut cand = Vec::new();
        let mut cell_index = vec![u16::MAX; n * n];
        for (i, &(g, f)) in cells.iter().enumerate() {
            cell_index[g as usize * n + f as usize] = i as u16;
            let (x, y) = (lay.dom[f as usize] as usize, lay.cod[g as usize] as usize);
            cand.push(lay.hom[x * k + y].clone());
        }
        let perms = lay.group_with(&mut |i| budget.tick(i))?;
        assert!(perms.len() <= MAX_GROUP, "layout group too large");
        let mut perm = Vec::with_capacity(perms.len() * n);
        let mut inv = Vec::with_capacity(perms.len() * nc);
        for p in &perms {
            perm.extend_from_slice(p);
            let mut pinv = vec![0u8; n];
            for (a, &b) in p.iter().enumerate() {
                pinv[b as usize] = a as u8;
            }
            inv.extend(cells.iter().map(|&(g, f)| {
                let (g2, f2) = (pinv[g as usize] as usize, pinv[f as usize] as usize);
                cell_index[g2 * n + f2]
            }));
        }
        let cell_slot = cells
            .iter()
            .map(|&(g, f)| g as usize * n + f as usize)
            .collect();
        let mut wait = vec![Vec::new(); nc];
        if nc > 0 {
            for pi in 0..perms.len() {
                let q = inv[pi * nc] as usize;
                wait[q].push((pi as u32, 0));
            }
        }
        Some(Filler {
            lay,
            n,
            tab,
            cells,
            cand,
            n_perms: perms.len(),
            perm,
            inv,
            cell_slot,
            vals: vec![NONE; nc],
            wait,
            log: Vec::new(),
            nodes: 0,
            budget,
            stopped: false,
        })
    }

    /// Sets the limits of the search: [`Filler::run`], [`Filler::run_unit`] and the unit
    /// listings stop when `budget` runs out (its node limit counts this filler's
    /// [`Filler::nodes`]; the clock is read every [`CLOCK_EVERY`] nodes), and set
    /// [`Filler::stopped`]. A stopped filler is not reused.
    pub fn set_budget(&mut self, budget: Budget) {
        self.budget = budget;
    }

    /// The number of cells to fill.
    pub(crate) fn n_cells(&self) -> usize {
        self.cells.len()
    }

    /// The number of layout permutations tested.
    pub fn group_size(&self) -> usize {
        self.n_perms
    }

    /// Runs the search, calling `visit` with each accepted full table (`tab[g*n + f]`).
    pub fn run(&mut self, visit: &mut dyn FnMut(&[u8])) {
        if self.cand.iter().any(|c| c.is_empty()) {
            return;
        }
        self.rec(0, visit);
    }

    /// The work units at depth `depth` (capped at the number of cells): calls `unit` with the
    /// path of each accepted prefix (the candidate index chosen at each cell), in the order in
    /// which [`Filler::run`] visits them. Returns the number of search nodes above that depth
    /// (the nodes [`Filler::run`] visits that are in no unit's subtree); none when some cell has
    /// no candidate (then there is no unit either).
    pub fn units(&mut self, depth: usize, unit: &mut dyn FnMut(&[u8])) -> u64 {
        self.units_under(&[], depth, unit)
    }

    /// The units at depth `depth` below the prefix `path` (a path that [`Filler::units`] or this
    /// function produced): calls `unit` with the path of each accepted prefix of `depth` cells
    /// (capped at the number of cells, and at least `path.len()`) that extends `path`, in search
    /// order, and returns the number of search nodes above them in the subtree of `path` (its
    /// root included), as [`Filler::units`] does for the root. Panics if `path` is not such a
    /// path.
    pub(crate) fn units_under(
        &mut self,
        path: &[u8],
        depth: usize,
        unit: &mut dyn FnMut(&[u8]),
    ) -> u64 {
        if self.cand.iter().any(|c| c.is_empty()) {
            return 0;
        }
        let mark = self.replay(path);
        let cut = depth.min(self.cells.len()).max(path.len());
        let mut p = path.to_vec();
        let mut top = 0;
        // The uniform cut: no prefix is heavy below `cut`.
        self.rec_heavy(path.len(), cut, cut, 0, &mut p, &mut top, unit);
        self.unreplay(path, mark);
        top
    }

    /// Work units cut deeper where the search is heavy: the prefixes at depth `depth` (capped
    /// at the number of cells), where a prefix whose filled cells hold at most `max_distinct`
    /// distinct non-identity composites is replaced by its children, recursively, down to
    /// depth `limit` (and never below the last cell). Calls `unit` with the path
    /// of each unit in the order of [`Filler::run`] and returns the search nodes above the units
    /// (as [`Filler::units`]); none when some cell has no candidate.
    pub(crate) fn heavy_split_units(
        &mut self,
        depth: usize,
        limit: usize,
        max_distinct: u32,
        unit: &mut dyn FnMut(&[u8]),
    ) -> u64 {
        if self.cand.iter().any(|c| c.is_empty()) {
            return 0;
        }
        let cut = depth.min(self.cells.len());
        let mut path = Vec::new();
        let mut top = 0;
        self.rec_heavy(0, cut, limit, max_distinct, &mut path, &mut top, unit);
        top
    }

    #[allow(clippy::too_many_arguments)]
    fn rec_heavy(
        &mut self,
        ci: usize,
        cut: usize,
        limit: usize,
        max_distinct: u32,
        path: &mut Vec<u8>,
        top: &mut u64,
        unit: &mut dyn FnMut(&[u8]),
    ) {
        if ci >= cut {
            if ci == self.cells.len() || ci >= limit {
                unit(path);
                return;
            }
            // Few distinct composites so far: a heavy subtree (see the docs of `split`).
            let k = self.lay.shape.k;
            let mask = self.vals[..ci]
                .iter()
                .filter(|&&v| v as usize >= k)
                .fold(0u32, |m, &v| m | 1 << v);
            if mask.count_ones() > max_distinct {
                unit(path);
                return;
            }
        }
        *top += 1;
        // A node of a big layout group can wake hundreds of thousands of permutations: then
        // the clock is read at every node (it costs about 25 ns).
        let every = if self.n_perms > 1024 { 1 } else { CLOCK_EVERY };
        if self.stopped || ((*top).is_multiple_of(every) && self.budget.expired()) {
            self.stopped = true;
            return;
        }
        for vi in 0..self.cand[ci].len() {
            let mark = self.log.len();
            if self.try_cell(ci, vi) {
                path.push(vi as u8);
                self.rec_heavy(ci + 1, cut, limit, max_distinct, path, top, unit);
                path.pop();
            }
            self.undo(mark);
            if self.stopped {
                break;
            }
        }
        self.clear(ci);
    }

    /// Puts candidate `vi` into cell `ci` and tests it: associativity with what is filled, and
    /// the lex-leader test of the permutations that this cell wakes. The one step of
    /// [`Filler::rec`], [`Filler::units`] and [`Filler::run_unit`]; the caller undoes the
    /// pushes with [`Filler::undo`] whether it succeeds or not.
    #[inline]
    fn try_cell(&mut self, ci: usize, vi: usize) -> bool {
        let (g, f) = self.cells[ci];
        let v = self.cand[ci][vi];
        self.tab[self.cell_slot[ci]] = v;
        self.vals[ci] = v;
        self.assoc_ok(g as usize, f as usize, v as usize) && self.lex_wake(ci)
    }

    /// Pops the wake-up buckets pushed since `mark` (a length of the log).
    #[inline]
    fn undo(&mut self, mark: usize) {
        while self.log.len() > mark {
            let w = self.log.pop().expect("longer than mark") as usize;
            self.wait[w].pop();
        }
    }

    /// Clears cell `ci`.
    #[inline]
    fn clear(&mut self, ci: usize) {
        self.tab[self.cell_slot[ci]] = NONE;
        self.vals[ci] = NONE;
    }

    /// Sets the cells of a prefix path (with their lex-leader state), asserting each is accepted;
    /// returns the log mark to hand to [`Filler::unreplay`].
    fn replay(&mut self, path: &[u8]) -> usize {
        let mark = self.log.len();
        for (ci, &vi) in path.iter().enumerate() {
            let ok = self.try_cell(ci, vi as usize);
            assert!(ok, "not a work unit of this layout");
        }
        mark
    }

    /// Clears the cells that [`Filler::replay`] set and undoes its pushes.
    fn unreplay(&mut self, path: &[u8], mark: usize) {
        self.undo(mark);
        for ci in 0..path.len() {
            self.clear(ci);
        }
    }

    /// Runs the search below one work unit (a path from [`Filler::units`]), calling `visit` with
    /// each accepted full table, exactly as [`Filler::run`] does in that subtree. The nodes
    /// counted are those of the subtree (its root included). Panics if `path` is not a path
    /// that [`Filler::units`] produced for this layout.
    pub fn run_unit(&mut self, path: &[u8], visit: &mut dyn FnMut(&[u8])) {
        let mark = self.replay(path);
        self.rec(path.len(), visit);
        self.unreplay(path, mark);
    }

    fn rec(&mut self, ci: usize, visit: &mut dyn FnMut(&[u8])) {
        self.nodes += 1;
        // As in `rec_heavy`: with a big layout group, the clock at every node.
        if self.budget.exhausted(self.nodes) || (self.n_perms > 1024 && self.budget.expired()) {
            self.stopped = true;
            return;
        }
        if ci == self.cells.len() {
            visit(&self.tab);
            return;
        }
        for vi in 0..self.cand[ci].len() {
            let mark = self.log.len();
            if self.try_cell(ci, vi) {
                self.rec(ci + 1, visit);
            }
            self.undo(mark);
            if self.stopped {
                break;
            }
        }
        self.clear(ci);
    }

    #[inline]
    fn t(&self, a: usize, b: usize) -> usize {
        self.tab[a * self.n + b] as usize
    }

    /// Checks every triple whose last known cell is `(g, f) = v`.
    fn assoc_ok(&self, g: usize, f: usize, v: usize) -> bool {
        let n = self.n;
        let none = NONE as usize;
        let lay = self.lay;
        // (g, f, c): (g∘f)∘c = g∘(f∘c), for c with cod c = dom f.
        for c in 0..n {
            if lay.cod[c] != lay.dom[f] {
                continue;
            }
            let l = self.t(v, c);
            let fc = self.t(f, c);
            if l == none || fc == none {
                continue;
            }
            let r = self.t(g, fc);
            if r != none && l != r {
                return false;
            }
        }
        // (a, g, f): (a∘g)∘f = a∘(g∘f), for a with dom a = cod g.
        for a in 0..n {
            if lay.dom[a] != lay.cod[g] {
                continue;
            }
            let ag = self.t(a, g);
            let r = self.t(a, v);
            if ag == none || r == none {
                continue;
            }
            let l = self.t(ag, f);
            if l != none && l != r {
                return false;
            }
        }
        // (a, b, f) with a∘b = g: g∘f = a∘(b∘f); and (g, b, c) with b∘c = f: (g∘b)∘c = g∘f.
        for a in 0..n {
            for b in 0..n {
                let ab = self.t(a, b);
                if ab == g && lay.cod[f] == lay.dom[b] {
                    let bf = self.t(b, f);
                    if bf != none {
                        let r = self.t(a, bf);
                        if r != none && r != v {
                            return false;
                        }
                    }
                }
                if ab == f && lay.dom[g] == lay.cod[a] {
                    // here (b, c) = (a, b): b∘c = f with b = a, c = b
                    let gb = self.t(g, a);
                    if gb != none {
                        let l = self.t(gb, b);
                        if l != none && l != v {
                            return false;
                        }
                    }
                }
            }
        }
        true
    }

    /// The lex-leader test on the prefix `0..=ci`, incrementally. A permutation `π` is compared
    /// position by position (`π·T` against `T`); position `p` needs cells `p` and `π⁻¹(p)`, so
    /// a comparison that stopped at `p` waits in the bucket of the later of the two, and only
    /// the permutations in the bucket of the cell just set (`ci`) are resumed here: each goes on
    /// while both cells are known and equal; one found smaller rejects the prefix (`false`), one
    /// found greater is dropped for the whole subtree, one that reaches an unknown cell waits
    /// in that cell's bucket (the push is logged for [`Filler::undo`]), and one equal on every
    /// cell (an automorphism of the full table) is dropped. Every position before a waiting
    /// permutation's position compared equal and stays equal in the subtree, so this is the
    /// same test as comparing from the start at every node.
    fn lex_wake(&mut self, ci: usize) -> bool {
        let nc = self.cells.len();
        let n = self.n;
        let bucket = std::mem::take(&mut self.wait[ci]);
        let mut ok = true;
        'perms: for &(pi, pos) in &bucket {
            let pi = pi as usize;
            let perm = &self.perm[pi * n..(pi + 1) * n];
            let inv = &self.inv[pi * nc..(pi + 1) * nc];
            let mut p = pos as usize;
            while p < nc {
                let q = inv[p] as usize;
                let w = p.max(q);
                if w > ci {
                    self.wait[w].push((pi as u32, p as u16));
                    self.log.push(w as u16);
                    continue 'perms;
                }
                let vp = self.vals[p];
                let vq = perm[self.vals[q] as usize];
                if vq < vp {
                    ok = false;
                    break 'perms;
                }
                if vq > vp {
                    continue 'perms;
                }
                p += 1;
            }
        }
        self.wait[ci] = bucket;
        ok
    }
}

/// Whether the category with this full table is skeletal (no two distinct objects isomorphic).
pub fn is_skeletal(lay: &Layout, tab: &[u8]) -> bool {
    let k = lay.shape.k;
    let n = lay.n;
    for x in 0..k {
        for y in x + 1..k {
            for &a in &lay.hom[x * k + y] {
                for &b in &lay.hom[y * k + x] {
                    let (a, b) = (a as usize, b as usize);
                    if tab[b * n + a] as usize == x && tab[a * n + b] as usize == y {
                        return false;
                    }
                }
            }
        }
    }
    true
}
