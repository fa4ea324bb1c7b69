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
//! colours on the components and backtracks over colour-preserving maps. The refinement runs
//! first on the Hasse diagram of the poset of components (its transitive reduction, computed
//! from the generating edges and the bitsets, so it depends on the order only): size, up-set
//! size and longest chains above and below, then the multisets of colours of the upper and
//! lower covers, `O(covers)` a round instead of `O(reachable pairs)` (for random posets about
//! `1.5n` covers against `n²/4` pairs). Posets are isomorphic exactly when their Hasse
//! diagrams are, so nothing is lost; only when that refinement stabilises far from discrete
//! does it bring in the whole reachability relation (the multisets of colours of the strict
//! up-set and down-set, as in [`super::invariants`]). The search checks a forced choice
//! against its covers and a real choice among a few candidates against every pair already
//! matched (`O(k)` with bitsets); a complete matching is accepted only if it preserves
//! reachability both ways on every generating edge, and the isomorphism built from it is
//! re-checked by the core.
//!
//! Witnesses are object maps (the arrow maps are forced) whose checks in
//! [`crate::core::thin_functor`] are reachability look-ups.

use super::backtrack::UNSET;
use super::budget::{Budget, SearchStats};
use super::error::SearchError;
use crate::core::thin_functor::MonotoneMap;
use crate::core::thin_functor::{check_monotone, check_thin_equivalence};
use crate::core::{ObjId, Preorder};
use crate::hasse::{covers, Covers};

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

/// The component size as a colour (0 when sizes do not count, as for equivalence).
fn size_colour(p: &Preorder, c: usize, weighted: bool) -> u64 {
    if weighted {
        p.members(c).len() as u64
    } else {
        0
    }
}

/// Rows of the reachability relation between two reads of the clock in the `O(reachable
/// pairs)` passes (a row is up to `k` bits: 64 rows of 32,768 components are 2^21 bits).
const ROWS_EVERY: usize = 64;

/// Whether the pass over row `c` must stop ([`ROWS_EVERY`]).
fn row_expired(budget: &Budget, c: usize) -> bool {
    c.is_multiple_of(ROWS_EVERY) && budget.expired()
}

fn initial_colours(p: &Preorder, weighted: bool, budget: &Budget) -> Option<Vec<u64>> {
    let k = p.n_components();
    let mut down = vec![0u64; k];
    for c in 0..k {
        if row_expired(budget, c) {
            return None;
        }
        for_each_one(p.reachable_components(c), |d| down[d] += 1);
    }
    let v = (0..k)
        .map(|c| {
            let size = size_colour(p, c, weighted);
            mix(mix(size)
                ^ (p.reachable_components(c).count_ones() as u64).rotate_left(21)
                ^ down[c].rotate_left(42))
        })
        .collect();
    Some(v)
}

/// One round: each component's colour with the multisets of colours of its strict up-set and
/// strict down-set (the down-sets are accumulated while the up-sets are read, so no transposed
/// closure is needed). `O(reachable pairs)`.
fn refine_round(p: &Preorder, col: &[u64], budget: &Budget) -> Option<Vec<u64>> {
    let k = p.n_components();
    let mut up = vec![0u64; k];
    let mut down = vec![0u64; k];
    let mixed: Vec<u64> = col.iter().map(|&x| mix(x)).collect();
    for c in 0..k {
        if row_expired(budget, c) {
            return None;
        }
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
    let v = (0..k)
        .map(|c| mix(col[c] ^ mix(up[c]).rotate_left(13) ^ mix(down[c]).rotate_left(29)))
        .collect();
    Some(v)
}

/// Round 0 on the Hasse diagram: the size (when weighted), the size of the up-set (`up`, a
/// popcount of the component's row), and the lengths of the longest chains above and below (two passes
/// in the components' topological numbering). `O(k²/64 + covers)`: no scan of the reachable
/// pairs.
fn hasse_initial_colours(p: &Preorder, h: &Covers, up: &[u32], weighted: bool) -> Vec<u64> {
    let k = p.n_components();
    // components above c have smaller numbers: increasing order settles them first
    let mut above = vec![0u32; k];
    for c in 0..k {
        above[c] = h
            .ups(c)
            .iter()
            .map(|&d| above[d as usize] + 1)
            .max()
            .unwrap_or(0);
    }
    let mut below = vec![0u32; k];
    for c in (0..k).rev() {
        below[c] = h
            .downs(c)
            .iter()
            .map(|&d| below[d as usize] + 1)
            .max()
            .unwrap_or(0);
    }
    (0..k)
        .map(|c| {
            let size = size_colour(p, c, weighted);
            mix(mix(size)
                ^ (up[c] as u64).rotate_left(17)
                ^ (above[c] as u64).rotate_left(34)
                ^ (below[c] as u64).rotate_left(51))
        })
        .collect()
}

/// One round on the Hasse diagram: each component's colour with the multisets of colours of
/// its upper and its lower covers. `O(covers)`.
fn hasse_round(h: &Covers, col: &[u64]) -> Vec<u64> {
    let mixed: Vec<u64> = col.iter().map(|&x| mix(x)).collect();
    (0..col.len())
        .map(|c| {
            let u = h
                .ups(c)
                .iter()
                .fold(0u64, |a, &d| a.wrapping_add(mixed[d as usize]));
            let d = h
                .downs(c)
                .iter()
                .fold(0u64, |a, &d| a.wrapping_add(mixed[d as usize]));
            mix(col[c] ^ mix(u ^ 0x5555).rotate_left(11) ^ mix(d ^ 0xAAAA).rotate_left(37))
        })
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

/// The number of distinct colours.
fn class_count(v: &[u64]) -> usize {
    let mut s = v.to_vec();
    s.sort_unstable();
    s.dedup();
    s.len()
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
    /// The budget ran out in the search.
    Undecided(SearchStats),
    /// The time limit ran out before the search (or the stop flag was set): the phase and how
    /// far it got, in words ("colour refinement, round 3 of at most 64000").
    Expired(String),
}

/// Finds a bijection between the components of `p` and `q` preserving reachability both ways
/// (and, when `weighted`, the number of members of each component).
///
/// Complexity: `O(k²/64)` for the up-set sizes and the Hasse diagram (`O(Σ min(deg², deg·k/64))`
/// over the condensation's edges), `O(covers + k log k)` per round on the Hasse diagram,
/// `O(reachable pairs)` per round on the reachability relation when that is needed, then the
/// search: `O(degree)` or `O(k)` per node.
pub fn component_isomorphism(
    p: &Preorder,
    q: &Preorder,
    weighted: bool,
    budget: &Budget,
) -> (Matching, SearchStats) {
    let empty = NO_SEARCH;
    let k = p.n_components();
    if let Some(why) = size_difference(p, q, weighted) {
        return (Matching::None(why), empty);
    }
    // Every phase below reads the clock: the popcounts and the Hasse diagram once each, a
    // refinement round on the Hasse diagram once (`O(covers)`), the passes over the
    // reachability relation every [`ROWS_EVERY`] rows.
    if budget.expired() {
        return expired(format!("before comparing the {k} components"));
    }
    // the size of each component's up-set, one popcount of its row
    let ups = |r: &Preorder| -> Vec<u32> {
        (0..r.n_components())
            .map(|c| r.reachable_components(c).count_ones() as u32)
            .collect()
    };
    let (up_p, up_q) = (ups(p), ups(q));
    let rel = |u: &[u32]| -> usize { u.iter().map(|&x| x as usize).sum() };
    let (ra, rb) = (rel(&up_p), rel(&up_q));
    if ra != rb {
        return (
            Matching::None(format!(
                "different numbers of reachable pairs of components: {ra} and {rb}"
            )),
            empty,
        );
    }
    if budget.expired() {
        return expired(format!(
            "after the up-set sizes of the {k} components, before their Hasse diagrams"
        ));
    }
    let hp_graph = covers(p);
    if budget.expired() {
        return expired(format!(
            "in the Hasse diagrams of the {k} components (the first of two built)"
        ));
    }
    let hq_graph = covers(q);
    if budget.expired() {
        return expired(format!(
            "after the Hasse diagrams of the {k} components, before colour refinement"
        ));
    }
    let graphs = (&hp_graph, &hq_graph);
    let refined = match refine_colours(p, q, graphs, (&up_p, &up_q), weighted, budget) {
        Ok(refined) => refined,
        Err(early) => return early,
    };
    match_by_colours(p, q, &refined, graphs, budget)
}

/// The statistics of an answer found without a search.
const NO_SEARCH: SearchStats = SearchStats {
    nodes: 0,
    found: 0,
    completion: super::budget::Completion::Complete,
};

/// The answer of [`component_isomorphism`] when the time limit ran out (or the stop flag was
/// set) in `phase`.
fn expired(phase: String) -> (Matching, SearchStats) {
    let stats = SearchStats {
        completion: super::budget::Completion::OutOfBudget,
        ..NO_SEARCH
    };
    (Matching::Expired(phase), stats)
}

/// The first step of [`component_isomorphism`]: why `p` and `q` cannot match, from their
/// numbers of components and (when `weighted`) the multisets of the components' sizes.
fn size_difference(p: &Preorder, q: &Preorder, weighted: bool) -> Option<String> {
    let k = p.n_components();
    if k != q.n_components() {
        return Some(format!(
            "different numbers of isomorphism classes of objects (strongly connected components): {} and {}",
            k,
            q.n_components()
        ));
    }
    if weighted {
        let mut a: Vec<usize> = (0..k).map(|c| p.members(c).len()).collect();
        let mut b: Vec<usize> = (0..k).map(|c| q.members(c).len()).collect();
        a.sort_unstable();
        b.sort_unstable();
        if a != b {
            return Some("different multisets of component sizes".to_string());
        }
    }
    None
}

/// The colourings of both sides' components after [`refine_colours`].
struct Refined {
    cp: Vec<u64>,
    cq: Vec<u64>,
    /// The rounds made.
    rounds: usize,
    /// Whether the reachability relation was brought in.
    on_reachability: bool,
}

/// Why the colourings `cp` and `cq` show the sides are not isomorphic (different colour
/// histograms), after `rounds` rounds.
fn colour_difference(
    cp: &[u64],
    cq: &[u64],
    rounds: usize,
    on_reachability: bool,
) -> Option<String> {
    let (hp, hq) = (hist(cp), hist(cq));
    (hp != hq).then(|| {
        let what = if on_reachability {
            "the Hasse diagram and the reachability relation"
        } else {
            "the Hasse diagram"
        };
        format!(
            "colour refinement on {what} separates them after {rounds} rounds ({} and {} colour classes)",
            hp.len(),
            hq.len()
        )
    })
}

/// The phase of colour refinement of `k` components, for [`Matching::Expired`].
fn refining(k: usize, rounds: usize, classes: usize, on_reachability: bool) -> String {
    format!(
        "in colour refinement of the {k} components {}, round {} of at most {} ({classes} colour classes so far)",
        if on_reachability {
            "on the reachability relation"
        } else {
            "on the Hasse diagram"
        },
        rounds + 1,
        2 * k
    )
}

/// The colour refinement of [`component_isomorphism`], from the up-set sizes `ups` and on the
/// Hasse diagrams `graphs`; `Err` is the answer when it separates the sides or the clock runs
/// out (read once a round, and by the passes over the reachability relation).
///
/// Refine in lockstep. First on the Hasse diagram (`O(covers)` a round) until the class
/// count is stable; then, unless the colouring is discrete or nearly so, on the whole
/// reachability relation as well (`O(reachable pairs)` a round, each round followed by one
/// on the Hasse diagram) until stable again. Every colour is an isomorphism invariant, so
/// both phases are sound; the second makes the colouring at least as fine as the
/// reachability refinement alone would. The class count of `p` decides when to stop; the
/// colour histograms of `p` and `q` are compared when the phase changes and at the end (a
/// difference at any round would persist: each colour hashes the previous one).
fn refine_colours(
    p: &Preorder,
    q: &Preorder,
    (hp_graph, hq_graph): (&Covers, &Covers),
    (up_p, up_q): (&[u32], &[u32]),
    weighted: bool,
    budget: &Budget,
) -> Result<Refined, (Matching, SearchStats)> {
    let k = p.n_components();
    let mut rounds = 0;
    let mut cp = hasse_initial_colours(p, hp_graph, up_p, weighted);
    let mut cq = hasse_initial_colours(q, hq_graph, up_q, weighted);
    let mut prev = 0;
    let mut on_reachability = false;
    loop {
        let classes = class_count(&cp);
        if classes == k {
            break;
        }
        if budget.expired() {
            return Err(expired(refining(k, rounds, classes, on_reachability)));
        }
        let stable = rounds > 0 && classes == prev;
        // nearly discrete: the search settles the rest cheaply
        let nearly = classes * 10 >= k * 9;
        if rounds >= 2 * k || (stable && (on_reachability || nearly)) || (on_reachability && nearly)
        {
            break;
        }
        if stable {
            if let Some(why) = colour_difference(&cp, &cq, rounds, on_reachability) {
                return Err((Matching::None(why), NO_SEARCH));
            }
            // the Hasse diagram is exhausted: bring in the reachability relation, starting
            // from its round 0 (up- and down-set sizes) combined with the colours so far
            on_reachability = true;
            let (Some(ip), Some(iq)) = (
                initial_colours(p, weighted, budget),
                initial_colours(q, weighted, budget),
            ) else {
                return Err(expired(refining(k, rounds, classes, on_reachability)));
            };
            for (x, y) in cp.iter_mut().zip(ip) {
                *x = mix(*x ^ y.rotate_left(7));
            }
            for (x, y) in cq.iter_mut().zip(iq) {
                *x = mix(*x ^ y.rotate_left(7));
            }
        }
        prev = classes;
        if on_reachability {
            let (Some(rp), Some(rq)) = (refine_round(p, &cp, budget), refine_round(q, &cq, budget))
            else {
                return Err(expired(refining(k, rounds, classes, on_reachability)));
            };
            cp = hasse_round(hp_graph, &rp);
            cq = hasse_round(hq_graph, &rq);
        } else {
            cp = hasse_round(hp_graph, &cp);
            cq = hasse_round(hq_graph, &cq);
        }
        rounds += 1;
    }
    Ok(Refined {
        cp,
        cq,
        rounds,
        on_reachability,
    })
}

/// The last step of [`component_isomorphism`]: from the refined colourings, the
/// colour-preserving bijection when every class is one component, else the search of
/// [`match_components`] among the components of equal colour.
fn match_by_colours(
    p: &Preorder,
    q: &Preorder,
    refined: &Refined,
    graphs: (&Covers, &Covers),
    budget: &Budget,
) -> (Matching, SearchStats) {
    let empty = NO_SEARCH;
    let k = p.n_components();
    let Refined {
        cp,
        cq,
        rounds,
        on_reachability,
    } = refined;
    let (rounds, on_reachability) = (*rounds, *on_reachability);
    // Both sides' components sorted by colour: equal colour sequences (equal histograms) or
    // not isomorphic; then the runs of equal colour are the classes, aligned on both sides.
    let sorted = |col: &[u64]| -> Vec<(u64, u32)> {
        let mut v: Vec<(u64, u32)> = col
            .iter()
            .enumerate()
            .map(|(c, &x)| (x, c as u32))
            .collect();
        v.sort_unstable();
        v
    };
    let (sp, sq) = (sorted(cp), sorted(cq));
    if sp.iter().zip(&sq).any(|(a, b)| a.0 != b.0) {
        let why = colour_difference(cp, cq, rounds, on_reachability)
            .expect("different colour sequences are different histograms");
        return (Matching::None(why), empty);
    }
    let mut runs: Vec<(usize, usize)> = Vec::new();
    for i in 0..k {
        if i == 0 || sp[i].0 != sp[i - 1].0 {
            runs.push((i, i + 1));
        } else {
            runs.last_mut().expect("a run is open").1 = i + 1;
        }
    }
    if runs.len() == k {
        // Every class is a single component: an isomorphism preserves colours, so the only
        // candidate is the colour-preserving bijection.
        let mut m = vec![0usize; k];
        for (a, b) in sp.iter().zip(&sq) {
            m[a.1 as usize] = b.1 as usize;
        }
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
    // Candidates by colour: the components of `q` in the run of `c`'s colour.
    let q_sorted: Vec<u32> = sq.iter().map(|x| x.1).collect();
    let mut cands: Vec<&[u32]> = vec![&[]; k];
    let mut order: Vec<(usize, usize)> = Vec::with_capacity(k);
    for &(lo, hi) in &runs {
        for x in &sp[lo..hi] {
            cands[x.1 as usize] = &q_sorted[lo..hi];
            order.push((hi - lo, x.1 as usize));
        }
    }
    order.sort_unstable();
    let order: Vec<usize> = order.into_iter().map(|x| x.1).collect();
    let stats = match_components(p, q, &order, &cands, graphs, budget);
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

/// Backtracking over the components of `p` in `order`, each to an unused candidate of
/// `cands[c]`. A choice among a few candidates (at most [`FULL_CHECK_MAX_FREE`]) is checked
/// against every component already matched (reachability both ways, `O(k)`); a forced choice
/// (one candidate left by colour) or one among many only against its neighbours in the
/// Hasse diagram, `O(degree)`. A complete matching is accepted
/// only if [`preserves`] holds, so the weaker check on forced choices loses nothing: both
/// checks are necessary conditions, and the final one is sufficient.
fn match_components(
    p: &Preorder,
    q: &Preorder,
    order: &[usize],
    cands: &[&[u32]],
    (hp, hq): (&Covers, &Covers),
    budget: &Budget,
) -> (Option<Vec<usize>>, SearchStats) {
    let k = p.n_components();
    let mut stats = SearchStats {
        nodes: 0,
        found: 0,
        completion: super::budget::Completion::Complete,
    };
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
                hp.ups(c).iter().all(|&x| {
                    phi[x as usize] == UNSET || q.component_le(d, phi[x as usize] as usize)
                }) && hp.downs(c).iter().all(|&x| {
                    phi[x as usize] == UNSET || q.component_le(phi[x as usize] as usize, d)
                }) && hq.ups(d).iter().all(|&e| {
                    psi[e as usize] == UNSET || p.component_le(c, psi[e as usize] as usize)
                }) && hq.downs(d).iter().all(|&e| {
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
pub(crate) fn iso_from_matching(
    p: &Preorder,
    q: &Preorder,
    m: &[usize],
) -> (MonotoneMap, MonotoneMap) {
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
pub(crate) fn equivalence_from_matching(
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
/// first member); the equivalence is re-checked by the kernel (`Err` only when it is rejected,
/// an internal error).
pub fn skeleton(p: &Preorder) -> Result<(Preorder, MonotoneMap, MonotoneMap), SearchError> {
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
    check_thin_equivalence(p, &s, &r, &i)
        .map_err(|e| SearchError::rejected("the skeleton's equivalence", e.kind()))?;
    Ok((s, r, i))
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
/// of thin categories is faithful). `visit` returns whether to go on. Each map is re-checked
/// by the kernel ([`check_monotone`]) before `visit` sees it, and a `section_of` constraint is
/// checked to be monotone first ([`SearchError::SectionNotAFunctor`]).
///
/// Complexity: exponential in the worst case; `O(n)` per node (the checks against the objects
/// already placed).
pub fn monotone_maps(
    p: &Preorder,
    q: &Preorder,
    cons: &ThinConstraints,
    budget: &Budget,
    mut visit: impl FnMut(&MonotoneMap) -> bool,
) -> Result<SearchStats, SearchError> {
    if let Some(s) = &cons.section_of {
        if let Some(v) = check_monotone(q, p, s, 1).into_iter().next() {
            return Err(SearchError::SectionNotAFunctor {
                reason: v.describe(q, p, s),
            });
        }
    }
    let mut rejected = None;
    let stats = monotone_maps_unchecked(p, q, cons, budget, |f| {
        if let Some(v) = check_monotone(p, q, f, 1).into_iter().next() {
            rejected = Some(SearchError::rejected(
                "a monotone map found",
                v.describe(p, q, f),
            ));
            return false;
        }
        visit(f)
    });
    match rejected {
        Some(e) => Err(e),
        None => Ok(stats),
    }
}

fn monotone_maps_unchecked(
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
    monotone_search(p, q, cons, &fixed, &order, budget, |val| {
        let m = MonotoneMap {
            objects: val.iter().map(|&y| ObjId::from_u32(y)).collect(),
        };
        visit(&m)
    })
}

/// The bounds on the image of the next object of [`monotone_search`]: it must lie above every
/// object of `lower` and below every object of `upper`. Both are antichains of `q`: the images
/// of the objects placed so far below (above) it, reduced to their maxima (minima), which
/// imply the rest because the placed images are monotone among themselves.
struct Frame {
    var: usize,
    lower: Vec<u32>,
    upper: Vec<u32>,
    next: u32,
}

/// Adds `w` to the antichain `a` of the bounds "above `w`" (`above`: keep the maxima) or
/// "below `w`" (keep the minima) of `q`.
fn add_bound(q: &Preorder, a: &mut Vec<u32>, w: u32, above: bool) {
    let le = |x: u32, y: u32| {
        let (x, y) = (ObjId::from_u32(x), ObjId::from_u32(y));
        if above {
            q.le(x, y)
        } else {
            q.le(y, x)
        }
    };
    if a.iter().any(|&m| le(w, m)) {
        return;
    }
    a.retain(|&m| !le(m, w));
    a.push(w);
}

/// The backtracking search of monotone maps `p → q` in `order`: the same candidates, in the
/// same order, as the check of each value against every object placed so far, but found from
/// the bounds of a [`Frame`] (an image must lie above the maxima of the images placed below it
/// and below the minima of those above) and one at a time, so that a chain of `n` objects costs
/// `O(n)` a node instead of `O(n²)`, and no list of `n` candidates is kept per level. With
/// `cons.full` the converse is checked against every object placed, as before.
fn monotone_search(
    p: &Preorder,
    q: &Preorder,
    cons: &ThinConstraints,
    fixed: &[u32],
    order: &[usize],
    budget: &Budget,
    mut visit: impl FnMut(&[u32]) -> bool,
) -> SearchStats {
    let n = p.n_objects();
    let m = q.n_objects() as u32;
    let mut stats = SearchStats {
        nodes: 0,
        found: 0,
        completion: super::budget::Completion::Complete,
    };
    let mut val = vec![UNSET; n];
    let mut used = vec![0u32; m as usize];
    let mut marks = vec![(0u32, 0u32); m as usize];
    let mut stamp = 0u32;
    let mut frames: Vec<Frame> = Vec::new();
    let mut descend = true;
    let fits = |x: usize, y: u32, f: &Frame, val: &[u32], used: &[u32], depth: usize| {
        if fixed[x] != UNSET && fixed[x] != y {
            return false;
        }
        let (xo, yo) = (ObjId::from_u32(x as u32), ObjId::from_u32(y));
        if let Some(s) = &cons.section_of {
            if s.objects[y as usize] != xo {
                return false;
            }
        }
        if cons.bijective_on_objects && used[y as usize] > 0 {
            return false;
        }
        if !f.lower.iter().all(|&w| q.le(ObjId::from_u32(w), yo))
            || !f.upper.iter().all(|&w| q.le(yo, ObjId::from_u32(w)))
        {
            return false;
        }
        if cons.full {
            return order[..depth].iter().all(|&z| {
                let zo = ObjId::from_u32(z as u32);
                let w = ObjId::from_u32(val[z]);
                (p.le(zo, xo) || !q.le(w, yo)) && (p.le(xo, zo) || !q.le(yo, w))
            });
        }
        true
    };
    loop {
        if descend {
            descend = false;
            let depth = frames.len();
            if depth == order.len() {
                stats.found += 1;
                if !visit(&val) {
                    return stats;
                }
                continue;
            }
            let x = order[depth];
            let xo = ObjId::from_u32(x as u32);
            let mut f = Frame {
                var: x,
                lower: Vec::new(),
                upper: Vec::new(),
                next: 0,
            };
            // Each image is added to a bound once (a map that sends many objects to one
            // image adds it once).
            if stamp == u32::MAX {
                marks.fill((0, 0));
                stamp = 0;
            }
            stamp += 1;
            for &z in &order[..depth] {
                let (zo, w) = (ObjId::from_u32(z as u32), val[z]);
                if marks[w as usize].0 != stamp && p.le(zo, xo) {
                    marks[w as usize].0 = stamp;
                    add_bound(q, &mut f.lower, w, true);
                }
                if marks[w as usize].1 != stamp && p.le(xo, zo) {
                    marks[w as usize].1 = stamp;
                    add_bound(q, &mut f.upper, w, false);
                }
            }
            frames.push(f);
            continue;
        }
        let depth = frames.len();
        let Some(f) = frames.last() else {
            return stats;
        };
        let x = f.var;
        if val[x] != UNSET {
            used[val[x] as usize] -= 1;
            val[x] = UNSET;
        }
        let mut y = f.next;
        while y < m && !fits(x, y, f, &val, &used, depth - 1) {
            y += 1;
        }
        if y < m {
            if let Some(f) = frames.last_mut() {
                f.next = y + 1;
            }
            val[x] = y;
            used[y as usize] += 1;
            stats.nodes += 1;
            if budget.exhausted(stats.nodes) {
                stats.completion = super::budget::Completion::OutOfBudget;
                return stats;
            }
            descend = true;
        } else {
            frames.pop();
        }
    }
}
