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
//! they are in one orbit (see [`super::shape`]), so keeping the tables with `T ≤ π·T`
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
//! Complexity: exponential in the number of cells, as any exhaustive enumeration; each node
//! costs `O(n²)` for associativity and `O(|G| · cells)` in the worst case for the lex-leader
//! test (usually a few cells per permutation).

use super::shape::Layout;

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
    /// The group: arrow permutations, and for each the inverse cell map `cell -> π⁻¹(cell)`.
    perms: Vec<Vec<u8>>,
    inv_cell: Vec<Vec<u16>>,
    /// For each cell index, the index in `tab`.
    cell_slot: Vec<usize>,
    /// Per depth, the permutations whose lex-leader comparison is still undecided, with the
    /// position where it resumes (see [`Filler::lex_filter`]).
    levels: Vec<Vec<(u16, u16)>>,
    /// Search nodes visited.
    pub nodes: u64,
}

impl<'a> Filler<'a> {
    /// Prepares the search for a layout.
    pub fn new(lay: &'a Layout) -> Filler<'a> {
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
        let mut cand = Vec::new();
        let mut cell_index = vec![u16::MAX; n * n];
        for (i, &(g, f)) in cells.iter().enumerate() {
            cell_index[g as usize * n + f as usize] = i as u16;
            let (x, y) = (lay.dom[f as usize] as usize, lay.cod[g as usize] as usize);
            cand.push(lay.hom[x * k + y].clone());
        }
        let perms = lay.group();
        let mut inv_cell = Vec::with_capacity(perms.len());
        for p in &perms {
            let mut inv = vec![0u8; n];
            for (a, &b) in p.iter().enumerate() {
                inv[b as usize] = a as u8;
            }
            let m: Vec<u16> = cells
                .iter()
                .map(|&(g, f)| {
                    let (g2, f2) = (inv[g as usize] as usize, inv[f as usize] as usize);
                    cell_index[g2 * n + f2]
                })
                .collect();
            inv_cell.push(m);
        }
        let cell_slot = cells
            .iter()
            .map(|&(g, f)| g as usize * n + f as usize)
            .collect();
        let mut levels = vec![Vec::new(); cells.len() + 1];
        levels[0] = (0..perms.len() as u16).map(|i| (i, 0)).collect();
        Filler {
            lay,
            n,
            tab,
            cells,
            cand,
            perms,
            inv_cell,
            cell_slot,
            levels,
            nodes: 0,
        }
    }

    /// The number of cells to fill.
    pub fn n_cells(&self) -> usize {
        self.cells.len()
    }

    /// The number of layout permutations tested.
    pub fn group_size(&self) -> usize {
        self.perms.len()
    }

    /// Runs the search, calling `visit` with each accepted full table (`tab[g*n + f]`).
    pub fn run(&mut self, visit: &mut dyn FnMut(&[u8])) {
        if self.cand.iter().any(|c| c.is_empty()) {
            return;
        }
        self.rec(0, visit);
    }

    /// The work units at depth `depth` (capped at the number of cells): calls `unit` with the
    /// path of each accepted prefix (the candidate index chosen at each cell) and the number of
    /// layout permutations still undecided by the lex-leader test there, in the order in
    /// which [`Filler::run`] visits them. Returns the number of search nodes above that depth
    /// (the nodes [`Filler::run`] visits that are in no unit's subtree); none when some cell has
    /// no candidate (then there is no unit either).
    pub fn units(&mut self, depth: usize, unit: &mut dyn FnMut(&[u8], usize)) -> u64 {
        if self.cand.iter().any(|c| c.is_empty()) {
            return 0;
        }
        let cut = depth.min(self.cells.len());
        let mut path = Vec::with_capacity(cut);
        let mut top = 0;
        self.rec_units(0, cut, &mut path, &mut top, unit);
        top
    }

    /// Puts candidate `vi` into cell `ci` and tests it: associativity with what is filled, and
    /// the lex-leader filter from the layout permutations `src` still undecided (the survivors
    /// go to `dst`). The one step of [`Filler::rec`], [`Filler::units`] and [`Filler::run_unit`].
    #[inline]
    fn try_cell(
        &mut self,
        ci: usize,
        vi: usize,
        src: &[(u16, u16)],
        dst: &mut Vec<(u16, u16)>,
    ) -> bool {
        let (g, f) = self.cells[ci];
        let v = self.cand[ci][vi];
        self.tab[self.cell_slot[ci]] = v;
        self.assoc_ok(g as usize, f as usize, v as usize) && self.lex_filter(ci, src, dst)
    }

    fn rec_units(
        &mut self,
        ci: usize,
        cut: usize,
        path: &mut Vec<u8>,
        top: &mut u64,
        unit: &mut dyn FnMut(&[u8], usize),
    ) {
        if ci == cut {
            unit(path, self.levels[ci].len());
            return;
        }
        *top += 1;
        let slot = self.cell_slot[ci];
        let src = std::mem::take(&mut self.levels[ci]);
        let mut dst = std::mem::take(&mut self.levels[ci + 1]);
        for vi in 0..self.cand[ci].len() {
            if self.try_cell(ci, vi, &src, &mut dst) {
                self.levels[ci + 1] = dst;
                path.push(vi as u8);
                self.rec_units(ci + 1, cut, path, top, unit);
                path.pop();
                dst = std::mem::take(&mut self.levels[ci + 1]);
            }
        }
        self.levels[ci] = src;
        self.levels[ci + 1] = dst;
        self.tab[slot] = NONE;
    }

    /// Runs the search below one work unit (a path from [`Filler::units`]), calling `visit` with
    /// each accepted full table, exactly as [`Filler::run`] does in that subtree. The nodes
    /// counted are those of the subtree (its root included). Panics if `path` is not a path
    /// that [`Filler::units`] produced for this layout.
    pub fn run_unit(&mut self, path: &[u8], visit: &mut dyn FnMut(&[u8])) {
        for (ci, &vi) in path.iter().enumerate() {
            let src = std::mem::take(&mut self.levels[ci]);
            let mut dst = std::mem::take(&mut self.levels[ci + 1]);
            let ok = self.try_cell(ci, vi as usize, &src, &mut dst);
            self.levels[ci] = src;
            self.levels[ci + 1] = dst;
            assert!(ok, "not a work unit of this layout");
        }
        self.rec(path.len(), visit);
        for ci in 0..path.len() {
            self.tab[self.cell_slot[ci]] = NONE;
        }
    }

    fn rec(&mut self, ci: usize, visit: &mut dyn FnMut(&[u8])) {
        self.nodes += 1;
        if ci == self.cells.len() {
            visit(&self.tab);
            return;
        }
        let slot = self.cell_slot[ci];
        let src = std::mem::take(&mut self.levels[ci]);
        let mut dst = std::mem::take(&mut self.levels[ci + 1]);
        for vi in 0..self.cand[ci].len() {
            if self.try_cell(ci, vi, &src, &mut dst) {
                self.levels[ci + 1] = dst;
                self.rec(ci + 1, visit);
                dst = std::mem::take(&mut self.levels[ci + 1]);
            }
        }
        self.levels[ci] = src;
        self.levels[ci + 1] = dst;
        self.tab[slot] = NONE;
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

    /// The lex-leader test on the prefix `0..=ci`, incrementally: `src` holds the permutations
    /// still undecided on the prefix `0..ci` with the position where each comparison stopped
    /// (every earlier position compared equal, and stays equal in the subtree). Each is resumed;
    /// one found smaller rejects the prefix (`false`), one found greater is dropped for the
    /// whole subtree, and the rest go to `dst` with their new position.
    fn lex_filter(&self, ci: usize, src: &[(u16, u16)], dst: &mut Vec<(u16, u16)>) -> bool {
        dst.clear();
        for &(pi, pos) in src {
            let perm = &self.perms[pi as usize];
            let inv = &self.inv_cell[pi as usize];
            let mut p = pos as usize;
            let mut keep = true;
            while p <= ci {
                let q = inv[p] as usize;
                if q > ci {
                    break;
                }
                let vp = self.tab[self.cell_slot[p]];
                let vq = perm[self.tab[self.cell_slot[q]] as usize];
                if vq < vp {
                    return false;
                }
                if vq > vp {
                    keep = false;
                    break;
                }
                p += 1;
            }
            if keep {
                dst.push((pi, p as u16));
            }
        }
        true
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
