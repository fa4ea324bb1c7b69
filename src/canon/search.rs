//! Individualisation-refinement search for the canonical labelling.
//!
//! The search tree: the root is the refined initial colouring; a node whose colouring is not
//! discrete picks its target cell (the first of the largest cells), and has one child
//! per arrow `a` of that cell: the colouring with `a` individualised (given a colour of its own
//! just before the rest of its cell), refined. A leaf is a discrete colouring, i.e. a labelling
//! `λ` of the arrows; its certificate is the relabelled composition table
//! `cert[p·m + q] = λ(λ⁻¹(p) ∘ λ⁻¹(q))` (or `m` when not composable). The canonical labelling is
//! a leaf with the lexicographically smallest certificate.
//!
//! # Why this is a canonical form
//!
//! Refinement, the choice of target cell and individualisation commute with isomorphisms, so an
//! isomorphism `φ: C → D` maps the search tree of `C` onto that of `D`, leaves to leaves with
//! equal certificates: the minimum certificate is an isomorphism invariant. Conversely a
//! certificate is a composition table that determines a category (identities and ends are read
//! off the table, as in the composition-table format), and the labelling is an isomorphism onto
//! it; so equal certificates mean isomorphic categories.
//!
//! # Pruning by automorphisms
//!
//! Both prunings skip only subtrees that are images of explored ones under an automorphism, so
//! they change no certificate seen (the subtree of `γ(ν)` is `γ` of the subtree of `ν`, with
//! the same certificates):
//!
//! * When a leaf has the certificate of the first leaf or of the best leaf so far, `γ =
//!   λ₂⁻¹∘λ₁` is an automorphism mapping that leaf's path onto the current one; it fixes their
//!   common prefix and maps the earlier child onto the current one, so the search returns to the
//!   node at the end of the common prefix (nauty's jump).
//! * At each node, a child in the orbit of an explored child under the automorphisms found so
//!   far that fix the node's path pointwise is skipped.
//!
//! Complexity: worst case exponential (as for graph isomorphism); with the prunings the leaves
//! visited are about the number of orbits along the first path times the tree depth for the
//! categories met in practice. Each leaf costs `O(m²)` for its certificate.

use super::refine::{n_colours, refine_metered};
use crate::core::axioms::grouped;
use crate::core::explicit::FiniteCategory;
use crate::core::ids::ArrowId;
use crate::core::Category;
use crate::search::budget::{Budget, Report};
use crate::search::meter::Meter;

/// Counters of one search.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SearchStats {
    /// Tree nodes visited.
    pub nodes: u64,
    /// Leaves visited.
    pub leaves: u64,
    /// Automorphisms found.
    pub automorphisms: u64,
}

struct Leaf {
    lab: Vec<u32>,
    cert: Vec<u32>,
    path: Vec<u32>,
}

/// The search ran out of its node budget, or of its time.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OutOfBudget {
    /// Nodes visited.
    pub nodes: u64,
    /// `None`: the node budget; else the deadline passed, in this phase (`colour refinement`,
    /// `canonical search`, `certificate of a leaf`), with how far it got in words.
    pub time: Option<(&'static str, String)>,
}

struct Search<'a> {
    c: &'a FiniteCategory,
    m: usize,
    first: Option<Leaf>,
    best: Option<Leaf>,
    autos: Vec<Vec<u32>>,
    path: Vec<u32>,
    stats: SearchStats,
    max_nodes: u64,
    meter: Meter<'a>,
}

/// Finds the canonical labelling `lab[a]` (the position of arrow `a`) of a category,
/// starting from a refined colouring, within `max_nodes` tree nodes.
///
/// Returns the labelling, its certificate and the counters.
pub fn canonical_labelling(
    c: &Category,
    col: Vec<u32>,
    max_nodes: u64,
) -> Result<(Vec<u32>, Vec<u32>, SearchStats), OutOfBudget> {
    canonical_labelling_within(c, col, max_nodes, &Budget::unlimited())
}

/// The automorphisms (maps of arrows, `g[a]`) the search of [`canonical_labelling`] finds from
/// the colouring `col`: the leaves with equal certificates. For the least-table search of
/// [`super::lexmin`], which prunes by them from its first branch on (it re-checks each).
pub(crate) fn automorphisms_within(
    c: &Category,
    col: Vec<u32>,
    max_nodes: u64,
    budget: &Budget,
) -> Result<Vec<Vec<u32>>, OutOfBudget> {
    Ok(labelling_search(c, col, max_nodes, budget)?.autos)
}

/// [`canonical_labelling`] that also stops when `budget`'s deadline passes: the clock is read
/// at every tree node and, through a [`Meter`], inside every refinement and certificate.
pub(crate) fn canonical_labelling_within(
    c: &Category,
    col: Vec<u32>,
    max_nodes: u64,
    budget: &Budget,
) -> Result<(Vec<u32>, Vec<u32>, SearchStats), OutOfBudget> {
    let s = labelling_search(c, col, max_nodes, budget)?;
    let stats = s.stats;
    let best = s.best.expect("the tree has a leaf");
    Ok((best.lab, best.cert, stats))
}

/// The search of [`canonical_labelling_within`], run to its end.
fn labelling_search<'a>(
    c: &'a Category,
    col: Vec<u32>,
    max_nodes: u64,
    budget: &'a Budget,
) -> Result<Search<'a>, OutOfBudget> {
    let mut s = Search {
        c: c.table(),
        m: c.n_arrows(),
        first: None,
        best: None,
        autos: Vec::new(),
        path: Vec::new(),
        stats: SearchStats::default(),
        max_nodes,
        meter: Meter::new(budget),
    };
    let mut col = col;
    if let Err(e) = refine_metered(s.c, &mut col, &mut s.meter) {
        return Err(s.out_of_time(e.phase, e.progress));
    }
    s.rec(col)?;
    Ok(s)
}

/// The certificate of a leaf, `None` when the meter says the deadline passed (it is told `m`
/// steps per row).
fn certificate(c: &FiniteCategory, lab: &[u32], meter: &mut Meter<'_>) -> Option<Vec<u32>> {
    let m = c.n_arrows();
    let mut at = vec![0u32; m];
    for (a, &p) in lab.iter().enumerate() {
        at[p as usize] = a as u32;
    }
    let mut cert = Vec::with_capacity(m * m);
    for &gp in &at {
        if meter.spend(m as u64) {
            return None;
        }
        let g = ArrowId::from_u32(gp);
        for &fq in &at {
            let f = ArrowId::from_u32(fq);
            cert.push(match c.compose(g, f) {
                Some(h) => lab[h.index()],
                None => m as u32,
            });
        }
    }
    Some(cert)
}

fn find(uf: &mut [u32], mut x: u32) -> u32 {
    while uf[x as usize] != x {
        let p = uf[x as usize];
        uf[x as usize] = uf[p as usize];
        x = p;
    }
    x
}

impl Search<'_> {
    /// The error of a search stopped by the deadline in `phase`, with `detail` and the
    /// counters in words.
    fn out_of_time(&self, phase: &'static str, detail: String) -> OutOfBudget {
        let sep = if detail.is_empty() { "" } else { "; " };
        OutOfBudget {
            nodes: self.stats.nodes,
            time: Some((
                phase,
                format!(
                    "{detail}{sep}{} tree nodes, {} leaves, {} automorphisms, at depth {}",
                    grouped(self.stats.nodes),
                    grouped(self.stats.leaves),
                    grouped(self.stats.automorphisms),
                    self.path.len()
                ),
            )),
        }
    }

    /// Returns `Ok(Some(d))` to jump back to the node at depth `d`.
    fn rec(&mut self, col: Vec<u32>) -> Result<Option<usize>, OutOfBudget> {
        self.stats.nodes += 1;
        if self.stats.nodes > self.max_nodes {
            return Err(OutOfBudget {
                nodes: self.stats.nodes,
                time: None,
            });
        }
        // Every node: a node costs at least a refinement, and the clock is read here too.
        self.meter.budget().report(Report::Nodes(self.stats.nodes));
        if self.meter.budget().expired() {
            return Err(self.out_of_time("canonical search", String::new()));
        }
        let depth = self.path.len();
        let k = n_colours(&col);
        if k == self.m {
            return match self.leaf(col) {
                Some(r) => Ok(r),
                None => Err(self.out_of_time("certificate of a leaf", String::new())),
            };
        }
        // Target cell: the first of the largest cells (individualising in a large cell tends to
        // refine most: a generator of a cyclic group makes everything discrete).
        let mut size = vec![0u32; k];
        for &x in &col {
            size[x as usize] += 1;
        }
        let largest = *size.iter().max().expect("not discrete");
        let t = size.iter().position(|&s| s == largest).expect("present") as u32;
        let cell: Vec<u32> = (0..self.m as u32)
            .filter(|&a| col[a as usize] == t)
            .collect();
        let mut explored: Vec<u32> = Vec::new();
        let mut uf: Vec<u32> = Vec::new();
        let mut uf_autos = usize::MAX;
        for &a in &cell {
            if !explored.is_empty() {
                if uf_autos != self.autos.len() {
                    uf = (0..self.m as u32).collect();
                    for g in &self.autos {
                        if self.path.iter().all(|&v| g[v as usize] == v) {
                            for (x, &y) in g.iter().enumerate() {
                                let (rx, ry) = (find(&mut uf, x as u32), find(&mut uf, y));
                                if rx != ry {
                                    uf[rx.max(ry) as usize] = rx.min(ry);
                                }
                            }
                        }
                    }
                    uf_autos = self.autos.len();
                }
                let ra = find(&mut uf, a);
                if explored.iter().any(|&b| find(&mut uf, b) == ra) {
                    continue;
                }
            }
            explored.push(a);
            let mut child = col.clone();
            for x in child.iter_mut() {
                if *x > t {
                    *x += 1;
                } else if *x == t {
                    *x = t + 1;
                }
            }
            child[a as usize] = t;
            if let Err(e) = refine_metered(self.c, &mut child, &mut self.meter) {
                return Err(self.out_of_time(e.phase, e.progress));
            }
            self.path.push(a);
            let r = self.rec(child);
            self.path.pop();
            match r? {
                Some(d) if d < depth => return Ok(Some(d)),
                _ => {}
            }
        }
        Ok(None)
    }

    /// `None` when the deadline passed while the certificate was computed; else `Some` of
    /// where to jump back to.
    fn leaf(&mut self, lab: Vec<u32>) -> Option<Option<usize>> {
        self.stats.leaves += 1;
        let cert = certificate(self.c, &lab, &mut self.meter)?;
        let leaf = Leaf {
            lab,
            cert,
            path: self.path.clone(),
        };
        if self.first.is_none() {
            self.first = Some(Leaf {
                lab: leaf.lab.clone(),
                cert: leaf.cert.clone(),
                path: leaf.path.clone(),
            });
            self.best = Some(leaf);
            return Some(None);
        }
        for which in [0, 1] {
            let other = if which == 0 {
                self.first.as_ref()
            } else {
                self.best.as_ref()
            }
            .expect("set");
            if other.cert == leaf.cert {
                // γ = λ_leaf⁻¹ ∘ λ_other maps the other leaf onto this one.
                let mut at = vec![0u32; self.m];
                for (a, &p) in leaf.lab.iter().enumerate() {
                    at[p as usize] = a as u32;
                }
                let g: Vec<u32> = other.lab.iter().map(|&p| at[p as usize]).collect();
                let common = other
                    .path
                    .iter()
                    .zip(&leaf.path)
                    .take_while(|(x, y)| x == y)
                    .count();
                self.autos.push(g);
                self.stats.automorphisms += 1;
                return Some(Some(common));
            }
        }
        if leaf.cert < self.best.as_ref().expect("set").cert {
            self.best = Some(leaf);
        }
        Some(None)
    }
}
