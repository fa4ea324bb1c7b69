//! The fast path for thin categories: isomorphism of preorders, skeletons as posets of strongly
//! connected components, equivalence as isomorphism of those posets, and monotone-map search.
//! Nothing here expands a preorder into a composition table: every question is answered on
//! the reachability bitsets of [`Preorder`].
//!
//! # Design
//!
//! Two preorders are isomorphic exactly when there is a bijection of their components that
//! preserves the component sizes and reachability both ways (members of matched components
//! are then matched in any order). They are equivalent exactly when the posets of components
//! are isomorphic, sizes ignored. Both reduce to [`component_isomorphism`], which refines
//! colours on the components (size, then the multisets of colours of the strict up-set and
//! down-set, as in [`super::invariants`]) and backtracks over colour-preserving maps, checking
//! each new pair against every pair already matched (`O(k)` per candidate with bitsets).
//!
//! Witnesses are object maps (the arrow maps are forced) whose checks in
//! [`crate::core::thin_functor`] are reachability look-ups.

use super::backtrack::{backtrack, UNSET};
use super::budget::{Budget, SearchStats};
use crate::core::thin_functor::MonotoneMap;
use crate::core::{ObjId, Preorder};
use hashbrown::HashMap;

#[inline]
fn mix(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^ (x >> 31)
}

/// Round 0: size (when weighted) and the sizes of the up-set and of the down-set of each
/// component (the down-set sizes by one counting pass over the closure).
/// Calls `f` on each set bit of `b`, a word at a time (bitvec's `iter_ones` is slower here);
/// falls back on `iter_ones` when `b` does not start at a word boundary.
#[inline]
fn for_each_one(b: &bitvec::slice::BitSlice, mut f: impl FnMut(usize)) {
    let len = b.len();
    #[inline(always)]
    fn word(w: usize, mut x: usize, len: usize, f: &mut impl FnMut(usize)) {
        let bits = usize::BITS as usize;
        let base = w * bits;
        if base + bits > len {
            x &= (1usize << (len - base)) - 1;
        }
        while x != 0 {
            f(base + x.trailing_zeros() as usize);
            x &= x - 1;
        }
    }
    match b.domain() {
        bitvec::domain::Domain::Region {
            head: None,
            body,
            tail,
        } => {
            for (w, &x) in body.iter().enumerate() {
                word(w, x, len, &mut f);
            }
            if let Some(t) = tail {
                word(body.len(), t.load_value(), len, &mut f);
            }
        }
        _ => {
            for i in b.iter_ones() {
                f(i);
            }
        }
    }
}

fn initial_colours(p: &Preorder, weighted: bool) -> Vec<u64> {
    let k = p.n_components();
    let mut down = vec![0u64; k];
    for c in 0..k {
        for_each_one(p.reachable_components(c), |d| down[d] += 1);
    }
    (0..k)
        .map(|c| {
            let size = if weighted {
                p.members(c).len() as u64
            } else {
                0
            };
            mix(mix(size)
                ^ (p.reachable_components(c).count_ones() as u64).rotate_left(21)
                ^ down[c].rotate_left(42))
        })
        .collect()
}

/// One round: each component's colour with the multisets of colours of its strict up-set and
/// strict down-set (the down-sets are accumulated while the up-sets are read, so no transposed
/// closure is needed). `O(reachable pairs)`.
fn refine_round(p: &Preorder, col: &[u64]) -> Vec<u64> {
    let k = p.n_components();
    let mut up = vec![0u64; k];
    let mut down = vec![0u64; k];
    let mixed: Vec<u64> = col.iter().map(|&x| mix(x)).collect();
    for c in 0..k {
        let mc = mix(col[c] ^ 1);
        let mut u = 0u64;
        for_each_one(p.reachable_components(c), |d| {
            u = u.wrapping_add(mixed[d]);
            down[d] = down[d].wrapping_add(mc);
        });
        // the loop counted c itself (reflexivity): take it out again
        up[c] = u.wrapping_sub(mixed[c]);
        down[c] = down[c].wrapping_sub(mc);
    }
    (0..k)
        .map(|c| mix(col[c] ^ mix(up[c]).rotate_left(13) ^ mix(down[c]).rotate_left(29)))
        .collect()
}

/// Whether the bijection `m` of components preserves reachability both ways, checked on the
/// generating edges (as [`crate::core::thin_functor`] argues, that suffices). `O(edges)`.
fn preserves(p: &Preorder, q: &Preorder, m: &[usize]) -> bool {
    let mut inv = vec![0usize; m.len()];
    for (c, &d) in m.iter().enumerate() {
        inv[d] = c;
    }
    p.generating_edges()
        .iter()
        .all(|&(a, b)| q.component_le(m[p.component(a)], m[p.component(b)]))
        && q.generating_edges()
            .iter()
            .all(|&(a, b)| p.component_le(inv[q.component(a)], inv[q.component(b)]))
}

fn hist(v: &[u64]) -> Vec<(u64, usize)> {
    let mut s = v.to_vec();
    s.sort_unstable();
    let mut h: Vec<(u64, usize)> = Vec::new();
    for x in s {
        match h.last_mut() {
            Some((y, n)) if *y == x => *n += 1,
            _ => h.push((x, 1)),
        }
    }
    h
}

/// The outcome of a component matching.
#[derive(Debug, Clone)]
pub enum Matching {
    /// `map[c]` is the component of the second preorder matched to component `c`.
    Found(Vec<usize>),
    /// No matching exists; the reason in words.
    None(String),
    /// The budget ran out.
    Undecided(SearchStats),
}

/// Finds a bijection between the components of `p` and `q` preserving reachability both ways
/// (and, when `weighted`, the number of members of each component).
///
/// Complexity: `O(k²)` bits for the transposed closure, `O(k²)` per refinement round, then the
/// search: `O(k)` per node.
pub fn component_isomorphism(
    p: &Preorder,
    q: &Preorder,
    weighted: bool,
    budget: &Budget,
) -> (Matching, SearchStats) {
    let empty = SearchStats {
        nodes: 0,
        found: 0,
        completion: super::budget::Completion::Complete,
    };
    let k = p.n_components();
    if k != q.n_components() {
        return (
            Matching::None(format!(
                "different numbers of isomorphism classes of objects (strongly connected components): {} and {}",
                k,
                q.n_components()
            )),
            empty,
        );
    }
    if weighted {
        let mut a: Vec<usize> = (0..k).map(|c| p.members(c).len()).collect();
        let mut b: Vec<usize> = (0..k).map(|c| q.members(c).len()).collect();
        a.sort_unstable();
        b.sort_unstable();
        if a != b {
            return (
                Matching::None("different multisets of component sizes".to_string()),
                empty,
            );
        }
    }
    let rel = |r: &Preorder| -> usize {
        (0..r.n_components())
            .map(|c| r.reachable_components(c).count_ones())
            .sum()
    };
    let (ra, rb) = (rel(p), rel(q));
    if ra != rb {
        return (
            Matching::None(format!(
                "different numbers of reachable pairs of components: {ra} and {rb}"
            )),
            empty,
        );
    }
    // Refine in lockstep until the class count is stable; compare every round.
    let mut rounds = 0;
    let mut cp = initial_colours(p, weighted);
    let mut cq = initial_colours(q, weighted);
    let mut prev = 0;
    let mut discrete = false;
    loop {
        let (hp, hq) = (hist(&cp), hist(&cq));
        if hp != hq {
            return (
                Matching::None(format!(
                    "colour refinement on the reachability relation separates them after {rounds} rounds ({} and {} colour classes)",
                    hp.len(),
                    hq.len()
                )),
                empty,
            );
        }
        if hp.len() == k {
            discrete = true;
            break;
        }
        // stable, or nearly discrete (the search settles the rest cheaply): stop refining
        if (rounds > 0 && hp.len() == prev) || rounds >= k || hp.len() * 10 >= k * 9 {
            break;
        }
        prev = hp.len();
        cp = refine_round(p, &cp);
        cq = refine_round(q, &cq);
        rounds += 1;
    }
    if discrete {
        // Every class is a single component: an isomorphism preserves colours, so the only
        // candidate is the colour-preserving bijection.
        let pos: HashMap<u64, usize> = cq.iter().enumerate().map(|(d, &c)| (c, d)).collect();
        let m: Vec<usize> = cp.iter().map(|c| pos[c]).collect();
        return if preserves(p, q, &m) {
            (Matching::Found(m), empty)
        } else {
            (
                Matching::None(format!(
                    "after {rounds} rounds of colour refinement every colour class is one component, and the only colour-preserving bijection does not preserve reachability"
                )),
                empty,
            )
        };
    }
    // Candidates by colour.
    let mut by_colour: HashMap<u64, Vec<u32>> = HashMap::new();
    for (d, &c) in cq.iter().enumerate() {
        by_colour.entry(c).or_default().push(d as u32);
    }
    let mut order: Vec<usize> = (0..k).collect();
    order.sort_by_key(|&c| (by_colour[&cp[c]].len(), c));
    let cands: Vec<&[u32]> = (0..k).map(|c| by_colour[&cp[c]].as_slice()).collect();
    let stats = match_components(p, q, &order, &cands, budget);
    match stats.0 {
        Some(m) => (Matching::Found(m), stats.1),
        None if stats.1.completion == super::budget::Completion::Complete => (
            Matching::None(format!(
                "exhausted search: no reachability-preserving bijection of components ({} nodes)",
                stats.1.nodes
            )),
            stats.1,
        ),
        None => (Matching::Undecided(stats.1), stats.1),
    }
}

/// A real choice among at most this many free candidates is checked against every matched
/// component; with more (a large class of interchangeable components, typically related by
/// automorphisms) only against its neighbours, which is much cheaper and still a necessary
/// condition (the complete matching is checked by [`preserves`]).
const FULL_CHECK_MAX_FREE: usize = 4;

/// The condensation's generating edges, as out- and in-neighbour lists of components.
fn condensed_adjacency(p: &Preorder) -> (Vec<Vec<u32>>, Vec<Vec<u32>>) {
    let k = p.n_components();
    let (mut out, mut inc) = (vec![Vec::new(); k], vec![Vec::new(); k]);
    for &(a, b) in p.generating_edges() {
        let (c, d) = (p.component(a), p.component(b));
        if c != d {
            out[c].push(d as u32);
            inc[d].push(c as u32);
        }
    }
    for v in out.iter_mut().chain(inc.iter_mut()) {
        v.sort_unstable();
        v.dedup();
    }
    (out, inc)
}

/// Backtracking over the components of `p` in `order`, each to an unused candidate of
/// `cands[c]`. A choice among a few candidates (at most [`FULL_CHECK_MAX_FREE`]) is checked
/// against every component already matched (reachability both ways, `O(k)`); a forced choice
/// (one candidate left by colour) or one among many only against its neighbours in the
/// generating edges, `O(degree)`. A complete matching is accepted
/// only if [`preserves`] holds, so the weaker check on forced choices loses nothing: both
/// checks are necessary conditions, and the final one is sufficient.
fn match_components(
    p: &Preorder,
    q: &Preorder,
    order: &[usize],
    cands: &[&[u32]],
    budget: &Budget,
) -> (Option<Vec<usize>>, SearchStats) {
    let k = p.n_components();
    let mut stats = SearchStats {
        nodes: 0,
        found: 0,
        completion: super::budget::Completion::Complete,
    };
    let (pout, pin) = condensed_adjacency(p);
    let (qout, qin) = condensed_adjacency(q);
    let mut phi = vec![UNSET; k];
    let mut psi = vec![UNSET; k];
    let mut assigned: Vec<usize> = Vec::with_capacity(k);
    // frame: (position in candidate list)
    let mut frames: Vec<usize> = Vec::with_capacity(k);
    let consistent =
        |c: usize, d: usize, phi: &[u32], psi: &[u32], assigned: &[usize], full: bool| {
            if full {
                assigned.iter().all(|&x| {
                    let e = phi[x] as usize;
                    p.component_le(c, x) == q.component_le(d, e)
                        && p.component_le(x, c) == q.component_le(e, d)
                })
            } else {
                pout[c].iter().all(|&x| {
                    phi[x as usize] == UNSET || q.component_le(d, phi[x as usize] as usize)
                }) && pin[c].iter().all(|&x| {
                    phi[x as usize] == UNSET || q.component_le(phi[x as usize] as usize, d)
                }) && qout[d].iter().all(|&e| {
                    psi[e as usize] == UNSET || p.component_le(c, psi[e as usize] as usize)
                }) && qin[d].iter().all(|&e| {
                    psi[e as usize] == UNSET || p.component_le(psi[e as usize] as usize, c)
                })
            }
        };
    frames.push(0);
    loop {
        let depth = frames.len() - 1;
        if depth == k {
            let m: Vec<usize> = phi.iter().map(|&d| d as usize).collect();
            if preserves(p, q, &m) {
                stats.found = 1;
                return (Some(m), stats);
            }
            frames.pop();
        } else {
            let c = order[depth];
            // undo this level's previous choice
            if phi[c] != UNSET {
                psi[phi[c] as usize] = UNSET;
                phi[c] = UNSET;
                assigned.pop();
            }
            let list = cands[c];
            let free = list.iter().filter(|&&d| psi[d as usize] == UNSET).count();
            let pos = frames.last_mut().expect("a frame per level");
            let mut chosen = None;
            while *pos < list.len() {
                let d = list[*pos] as usize;
                *pos += 1;
                if psi[d] != UNSET {
                    continue;
                }
                stats.nodes += 1;
                if budget.exhausted(stats.nodes) {
                    stats.completion = super::budget::Completion::OutOfBudget;
                    return (None, stats);
                }
                if consistent(
                    c,
                    d,
                    &phi,
                    &psi,
                    &assigned,
                    free > 1 && free <= FULL_CHECK_MAX_FREE,
                ) {
                    chosen = Some(d);
                    break;
                }
            }
            match chosen {
                Some(d) => {
                    phi[c] = d as u32;
                    psi[d] = c as u32;
                    assigned.push(c);
                    frames.push(0);
                    continue;
                }
                None => {
                    frames.pop();
                }
            }
        }
        if frames.is_empty() {
            return (None, stats);
        }
    }
}

/// The isomorphism `p → q` (and its inverse) given by a size-preserving component matching.
pub fn iso_from_matching(p: &Preorder, q: &Preorder, m: &[usize]) -> (MonotoneMap, MonotoneMap) {
    let mut f = vec![ObjId::default(); p.n_objects()];
    let mut g = vec![ObjId::default(); q.n_objects()];
    for (c, &d) in m.iter().enumerate() {
        for (&x, &y) in p.members(c).iter().zip(q.members(d)) {
            f[x.index()] = y;
            g[y.index()] = x;
        }
    }
    (MonotoneMap { objects: f }, MonotoneMap { objects: g })
}

/// The equivalence `p → q` (and back) given by a component matching: each object goes to the
/// first member of the matched component.
pub fn equivalence_from_matching(
    p: &Preorder,
    q: &Preorder,
    m: &[usize],
) -> (MonotoneMap, MonotoneMap) {
    let mut inv = vec![0usize; m.len()];
    for (c, &d) in m.iter().enumerate() {
        inv[d] = c;
    }
    let f = p
        .objects()
        .map(|x| q.members(m[p.component(x)])[0])
        .collect();
    let g = q
        .objects()
        .map(|y| p.members(inv[q.component(y)])[0])
        .collect();
    (MonotoneMap { objects: f }, MonotoneMap { objects: g })
}

/// The skeleton of `p` (the poset of its components), with the retraction `p → skeleton`
/// (each object to its component) and the inclusion `skeleton → p` (each component to its
/// first member).
pub fn skeleton(p: &Preorder) -> (Preorder, MonotoneMap, MonotoneMap) {
    let s = p.skeleton();
    let r = MonotoneMap {
        objects: p
            .objects()
            .map(|x| ObjId::from_u32(p.component(x) as u32))
            .collect(),
    };
    let i = MonotoneMap {
        objects: (0..p.n_components()).map(|c| p.members(c)[0]).collect(),
    };
    (s, r, i)
}

/// Constraints on monotone maps.
#[derive(Debug, Clone, Default)]
pub struct ThinConstraints {
    /// Fixed images `(x, F x)`.
    pub fix_objects: Vec<(ObjId, ObjId)>,
    /// Full: `F x ≤ F y` implies `x ≤ y`.
    pub full: bool,
    /// Bijective on objects.
    pub bijective_on_objects: bool,
    /// Sections of `P: target → source` (`P ∘ F = Id`).
    pub section_of: Option<MonotoneMap>,
}

/// Searches the monotone maps `p → q` (the functors between thin categories; every functor
/// of thin categories is faithful). `visit` returns whether to go on.
///
/// Complexity: exponential in the worst case; `O(n)` per node (the checks against the objects
/// already placed).
pub fn monotone_maps(
    p: &Preorder,
    q: &Preorder,
    cons: &ThinConstraints,
    budget: &Budget,
    mut visit: impl FnMut(&MonotoneMap) -> bool,
) -> SearchStats {
    let n = p.n_objects();
    let mut fixed = vec![UNSET; n];
    let none = SearchStats {
        nodes: 0,
        found: 0,
        completion: super::budget::Completion::Complete,
    };
    for &(x, y) in &cons.fix_objects {
        if x.index() >= n || y.index() >= q.n_objects() {
            return none;
        }
        if fixed[x.index()] != UNSET && fixed[x.index()] != y.raw() {
            return none;
        }
        fixed[x.index()] = y.raw();
    }
    if cons.bijective_on_objects && n != q.n_objects() {
        return none;
    }
    if let Some(s) = &cons.section_of {
        if s.objects.len() != q.n_objects() || s.objects.iter().any(|x| x.index() >= n) {
            return none;
        }
    }
    // Order: breadth-first along the generating edges so that constraints bite early.
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
    for &(a, b) in p.generating_edges() {
        adj[a.index()].push(b.index());
        adj[b.index()].push(a.index());
    }
    let mut order = Vec::with_capacity(n);
    let mut seen = vec![false; n];
    for root in 0..n {
        if seen[root] {
            continue;
        }
        seen[root] = true;
        let mut queue = std::collections::VecDeque::from([root]);
        while let Some(x) = queue.pop_front() {
            order.push(x);
            for &y in &adj[x] {
                if !seen[y] {
                    seen[y] = true;
                    queue.push_back(y);
                }
            }
        }
    }
    let mut placed: Vec<usize> = Vec::new();
    backtrack(
        n,
        &order,
        |x, val| {
            placed.retain(|&z| val[z] != UNSET);
            let xo = ObjId::from_u32(x as u32);
            let out = (0..q.n_objects() as u32)
                .filter(|&y| {
                    if fixed[x] != UNSET && fixed[x] != y {
                        return false;
                    }
                    let yo = ObjId::from_u32(y);
                    if let Some(s) = &cons.section_of {
                        if s.objects[y as usize] != xo {
                            return false;
                        }
                    }
                    placed.iter().all(|&z| {
                        let zo = ObjId::from_u32(z as u32);
                        let w = ObjId::from_u32(val[z]);
                        if cons.bijective_on_objects && w == yo {
                            return false;
                        }
                        // monotone on every pair (exact, not only generating edges)
                        if p.le(xo, zo) && !q.le(yo, w) || p.le(zo, xo) && !q.le(w, yo) {
                            return false;
                        }
                        if cons.full
                            && (q.le(yo, w) && !p.le(xo, zo) || q.le(w, yo) && !p.le(zo, xo))
                        {
                            return false;
                        }
                        true
                    })
                })
                .collect();
            placed.push(x);
            out
        },
        budget,
        |val| {
            let m = MonotoneMap {
                objects: val.iter().map(|&y| ObjId::from_u32(y)).collect(),
            };
            visit(&m)
        },
    )
}
