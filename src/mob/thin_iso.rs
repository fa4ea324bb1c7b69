//! The isomorphism and equivalence tests on preorders used by this module.
//!
//! Temporary minimal implementation with the signatures of `crate::search::thin` (issue 4),
//! to be replaced by a re-export of that module once it is merged. Preorders are isomorphic
//! exactly when their condensation posets are isomorphic with component sizes as colours, and
//! equivalent exactly when the posets are isomorphic; the poset isomorphism is found by
//! backtracking over components with the invariants (size, up-set size, down-set size). Every
//! positive answer is re-checked by the core.

use crate::core::ids::ObjId;
use crate::core::thin::Preorder;
use crate::core::thin_functor::{check_thin_equivalence, check_thin_isomorphism, MonotoneMap};

/// The answer of a search.
#[derive(Debug, Clone)]
pub enum Decision<W> {
    /// Yes, with a witness.
    Yes(W),
    /// No, and why.
    No(String),
    /// The budget ran out.
    Undecided(String),
}

/// Limits of a search.
#[derive(Debug, Clone)]
pub struct Budget {
    /// The most search nodes.
    pub max_nodes: u64,
    /// A wall-clock deadline.
    pub deadline: Option<std::time::Instant>,
}

impl Default for Budget {
    fn default() -> Self {
        Budget {
            max_nodes: 10_000_000,
            deadline: None,
        }
    }
}

fn inv(p: &Preorder, coloured: bool) -> Vec<(usize, usize, usize)> {
    let k = p.n_components();
    let mut down = vec![0usize; k];
    let mut up = vec![0usize; k];
    for c in 0..k {
        for d in p.reachable_components(c).iter_ones() {
            up[c] += 1;
            down[d] += 1;
        }
    }
    (0..k)
        .map(|c| {
            let s = if coloured { p.members(c).len() } else { 0 };
            (s, up[c], down[c])
        })
        .collect()
}

/// A poset isomorphism of the condensations (component → component).
fn poset_iso(p: &Preorder, q: &Preorder, coloured: bool, budget: &Budget) -> Decision<Vec<usize>> {
    let (k, l) = (p.n_components(), q.n_components());
    if k != l {
        return Decision::No(format!("the skeletons have {k} and {l} objects"));
    }
    let (ip, iq) = (inv(p, coloured), inv(q, coloured));
    let (mut sp, mut sq) = (ip.clone(), iq.clone());
    sp.sort_unstable();
    sq.sort_unstable();
    if sp != sq {
        return Decision::No(if coloured {
            "the multisets of (component size, up-set, down-set) differ".into()
        } else {
            "the skeletons' multisets of (up-set, down-set) sizes differ".into()
        });
    }
    let mut map = vec![usize::MAX; k];
    let mut used = vec![false; k];
    let mut nodes = 0u64;
    let order: Vec<usize> = (0..k).collect();
    fn go(
        i: usize,
        order: &[usize],
        p: &Preorder,
        q: &Preorder,
        ip: &[(usize, usize, usize)],
        iq: &[(usize, usize, usize)],
        map: &mut [usize],
        used: &mut [bool],
        nodes: &mut u64,
        budget: &Budget,
    ) -> Option<bool> {
        if i == order.len() {
            return Some(true);
        }
        let c = order[i];
        for d in 0..used.len() {
            if used[d] || ip[c] != iq[d] {
                continue;
            }
            *nodes += 1;
            if *nodes > budget.max_nodes
                || budget
                    .deadline
                    .is_some_and(|t| std::time::Instant::now() > t)
            {
                return None;
            }
            let ok = order[..i].iter().all(|&e| {
                p.component_le(c, e) == q.component_le(d, map[e])
                    && p.component_le(e, c) == q.component_le(map[e], d)
            });
            if ok {
                map[c] = d;
                used[d] = true;
                match go(i + 1, order, p, q, ip, iq, map, used, nodes, budget) {
                    Some(true) => return Some(true),
                    None => return None,
                    Some(false) => {}
                }
                used[d] = false;
                map[c] = usize::MAX;
            }
        }
        Some(false)
    }
    match go(
        0, &order, p, q, &ip, &iq, &mut map, &mut used, &mut nodes, budget,
    ) {
        Some(true) => Decision::Yes(map),
        Some(false) => Decision::No("exhaustive search: no isomorphism of the skeletons".into()),
        None => Decision::Undecided(format!("search stopped after {nodes} nodes")),
    }
}

/// Decides `p ≅ q`; the witness `(F, G)` is re-checked by the core.
pub fn thin_isomorphism(
    p: &Preorder,
    q: &Preorder,
    budget: &Budget,
) -> Decision<(MonotoneMap, MonotoneMap)> {
    if p.n_objects() != q.n_objects() {
        return Decision::No(format!("{} and {} objects", p.n_objects(), q.n_objects()));
    }
    match poset_iso(p, q, true, budget) {
        Decision::Yes(map) => {
            let mut f = vec![ObjId::from_u32(0); p.n_objects()];
            let mut g = vec![ObjId::from_u32(0); q.n_objects()];
            for (c, &d) in map.iter().enumerate() {
                for (x, y) in p.members(c).iter().zip(q.members(d)) {
                    f[x.index()] = *y;
                    g[y.index()] = *x;
                }
            }
            let (f, g) = (MonotoneMap { objects: f }, MonotoneMap { objects: g });
            match check_thin_isomorphism(p, q, &f, &g) {
                Ok(()) => Decision::Yes((f, g)),
                Err(e) => Decision::Undecided(format!("bug: {}", e.describe(p, q, &f))),
            }
        }
        Decision::No(r) => Decision::No(r),
        Decision::Undecided(r) => Decision::Undecided(r),
    }
}

/// Decides `p ≃ q`; the witness `(F, G)` is re-checked by the core.
pub fn thin_equivalence(
    p: &Preorder,
    q: &Preorder,
    budget: &Budget,
) -> Decision<(MonotoneMap, MonotoneMap)> {
    match poset_iso(p, q, false, budget) {
        Decision::Yes(map) => {
            let f = p
                .objects()
                .map(|x| q.members(map[p.component(x)])[0])
                .collect();
            let mut back = vec![0usize; map.len()];
            for (c, &d) in map.iter().enumerate() {
                back[d] = c;
            }
            let g = q
                .objects()
                .map(|y| p.members(back[q.component(y)])[0])
                .collect();
            let (f, g) = (MonotoneMap { objects: f }, MonotoneMap { objects: g });
            match check_thin_equivalence(p, q, &f, &g) {
                Ok(()) => Decision::Yes((f, g)),
                Err(e) => Decision::Undecided(format!("bug: {}", e.describe(p, q, &f))),
            }
        }
        Decision::No(r) => Decision::No(r),
        Decision::Undecided(r) => Decision::Undecided(r),
    }
}

/// Whether the functor `f: p → q` is an equivalence; `Ok(G)` (re-checked) or why not.
pub fn thin_functor_is_equivalence(
    p: &Preorder,
    q: &Preorder,
    f: &MonotoneMap,
) -> Result<MonotoneMap, String> {
    let k = p.n_components();
    let rep = |c: usize| p.members(c)[0];
    for c in 0..k {
        for d in 0..k {
            let (x, y) = (rep(c), rep(d));
            if !p.component_le(c, d) && q.le(f.objects[x.index()], f.objects[y.index()]) {
                return Err(format!(
                    "not full: F {} ≤ F {} but not {} ≤ {}",
                    p.object_name(x),
                    p.object_name(y),
                    p.object_name(x),
                    p.object_name(y)
                ));
            }
        }
    }
    let mut hit: Vec<Option<ObjId>> = vec![None; q.n_components()];
    for x in p.objects() {
        let d = q.component(f.objects[x.index()]);
        hit[d].get_or_insert(x);
    }
    let mut g = Vec::with_capacity(q.n_objects());
    for y in q.objects() {
        match hit[q.component(y)] {
            Some(x) => g.push(x),
            None => {
                return Err(format!(
                    "not essentially surjective: no object goes to one isomorphic to {}",
                    q.object_name(y)
                ))
            }
        }
    }
    let g = MonotoneMap { objects: g };
    check_thin_equivalence(p, q, f, &g)
        .map(|()| g.clone())
        .map_err(|e| format!("bug: {}", e.describe(p, q, f)))
}
