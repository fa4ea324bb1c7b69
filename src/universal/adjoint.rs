//! Adjoints of monotone maps: Galois connections between preorders.
//!
//! A monotone `f: P → Q` has a right adjoint `g` (`f p ≤ q ⟺ p ≤ g q`) exactly when, for every
//! `q`, the set `{p : f p ≤ q}` has a greatest element, and then `g q` is that element (any
//! member of its component). Dually `f` has a left adjoint `h` (`h q ≤ p ⟺ q ≤ f p`) exactly
//! when every `{p : q ≤ f p}` has a least element. The sets are unions of components of `P`
//! (`f` is monotone, so isomorphic objects have isomorphic images) and depend on `q` only
//! through its component, so the work is over components, in one pass over the target's
//! components and generating edges (each set is built from its neighbours' answers, see
//! [`thin_adjoint_until`]): linear, with no bitset walked. The map found is re-checked by the
//! kernel (`check_galois`: monotone both ways, unit and counit, linear too) before it is
//! returned.

use crate::core::thin::Preorder;
use crate::core::thin_functor::{check_monotone, MonotoneMap};
use crate::core::universal::check_galois;
use crate::core::ObjId;

use super::Rejected;

/// Which adjoint.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Which {
    /// `g` with `f ⊣ g`.
    Right,
    /// `h` with `h ⊣ f`.
    Left,
}

impl Which {
    /// "right" or "left".
    pub fn word(self) -> &'static str {
        match self {
            Which::Right => "right",
            Which::Left => "left",
        }
    }
}

/// Why there is no adjoint: at the object `at` of `Q`, the set `{p : f p ≤ at}` (for a left
/// adjoint, `{p : at ≤ f p}`) has no greatest (least) element.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NoAdjoint {
    /// The object of `Q`.
    pub at: ObjId,
    /// `None` when the set is empty; otherwise two of its elements with no element of the set
    /// above (below) both.
    pub pair: Option<(ObjId, ObjId)>,
}

impl NoAdjoint {
    /// The reason in words.
    pub fn describe(&self, p: &Preorder, q: &Preorder, which: Which) -> String {
        let at = q.object_name(self.at);
        let (set, most, above) = match which {
            Which::Right => (format!("{{p : f p ≤ {at}}}"), "greatest", "above"),
            Which::Left => (format!("{{p : {at} ≤ f p}}"), "least", "below"),
        };
        match self.pair {
            None => format!("at {at}: the set {set} is empty, so it has no {most} element"),
            Some((a, b)) => format!(
                "at {at}: the set {set} has no {most} element: it holds {} and {}, and nothing in it is {above} both",
                p.object_name(a),
                p.object_name(b)
            ),
        }
    }
}

/// The answer of [`thin_adjoint`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum AdjointAnswer {
    /// The adjoint `Q → P`, re-checked by the kernel as a Galois connection.
    Exists(MonotoneMap),
    /// There is none, and where.
    NoAdjoint(NoAdjoint),
}

/// The right (left) adjoint of the monotone map `f: p → q`. A map that is not monotone, or an
/// answer the kernel rejects, is [`Rejected`].
pub fn thin_adjoint(
    p: &Preorder,
    q: &Preorder,
    f: &MonotoneMap,
    which: Which,
) -> Result<AdjointAnswer, Rejected> {
    match thin_adjoint_until(p, q, f, which, &|| false)? {
        Ok(answer) => Ok(answer),
        Err(s) => Err(Rejected(format!(
            "internal error: stopped without a stop: {s}"
        ))),
    }
}

/// Where [`thin_adjoint_until`] stopped: the components of the target whose best element was
/// found, of all of them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AdjointStopped {
    /// Components of the target done.
    pub done: usize,
    /// Components of the target.
    pub of: usize,
}

impl std::fmt::Display for AdjointStopped {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "the adjoint's images for {} of {} of the target",
            self.done,
            super::count(self.of as u64, "component")
        )
    }
}

/// [`thin_adjoint`], asking `stop` every [`STOP_EVERY`] components of the target (and before
/// the first): `Ok(Err(..))` says how far it got when `stop` said so.
///
/// The search is linear in the components and the generating edges of the target (one pass),
/// plus the kernel's checks (linear in the objects and generating edges of both). For a right
/// adjoint, `S_q = {p : f p ≤ q}` is the union of `f`'s preimage of the component of `q` and
/// of the sets `S_{q'}` of the components `q'` with a generating edge `q' → q` (every `q'' ≤ q`
/// in another component lies below some such `q'`). When each `S_{q'}` has a greatest element
/// `g q'`, `S_q` has one exactly when the finite set `L_q` = the preimage and the `g q'` has
/// one, and it is the same element: an upper bound of `L_q` in `S_q` bounds every `S_{q'}`,
/// and the greatest element of `S_q`, lying below some member of `L_q`, is that member. So the
/// components of the target are taken in an order in which every `q'` comes before `q` (the
/// component numbering of [`Preorder`] is one, read backwards), and at each one the candidate
/// is the member of `L_q` with the smallest component number (a greatest element has the
/// smallest number of its set), checked against every member of `L_q` by one look-up each.
/// A left adjoint is the dual: `{p : q ≤ f p}` from the edges `q → q'`, the candidate the
/// largest number, the order forwards.
pub fn thin_adjoint_until(
    p: &Preorder,
    q: &Preorder,
    f: &MonotoneMap,
    which: Which,
    stop: &dyn Fn() -> bool,
) -> Result<Result<AdjointAnswer, AdjointStopped>, Rejected> {
    if let Some(v) = check_monotone(p, q, f, 1).into_iter().next() {
        return Err(Rejected(format!(
            "the map is not monotone: {}",
            v.describe(p, q, f)
        )));
    }
    let (kp, kq) = (p.n_components(), q.n_components());
    // The components of P over each component of Q (CSR), in increasing number.
    let mut own_start = vec![0usize; kq + 1];
    let fc: Vec<usize> = (0..kp)
        .map(|c| q.component(f.objects[p.members(c)[0].index()]))
        .collect();
    for &e in &fc {
        own_start[e + 1] += 1;
    }
    for e in 0..kq {
        own_start[e + 1] += own_start[e];
    }
    let mut own = vec![0u32; kp];
    let mut fill = own_start.clone();
    for (c, &e) in fc.iter().enumerate() {
        own[fill[e]] = c as u32;
        fill[e] += 1;
    }
    // The components joined to each component of Q by a generating edge: for a right adjoint
    // those below it (`q' → q`), for a left adjoint those above it (`q → q'`).
    let mut near_start = vec![0usize; kq + 1];
    let pairs: Vec<(u32, u32)> = q
        .generating_edges()
        .iter()
        .filter_map(|&(x, y)| {
            let (cx, cy) = (q.component(x), q.component(y));
            match (cx == cy, which) {
                (true, _) => None,
                (false, Which::Right) => Some((cy as u32, cx as u32)),
                (false, Which::Left) => Some((cx as u32, cy as u32)),
            }
        })
        .collect();
    for &(e, _) in &pairs {
        near_start[e as usize + 1] += 1;
    }
    for e in 0..kq {
        near_start[e + 1] += near_start[e];
    }
    let mut near = vec![0u32; pairs.len()];
    let mut fill = near_start.clone();
    for &(e, d) in &pairs {
        near[fill[e as usize]] = d;
        fill[e as usize] += 1;
    }
    drop(pairs);
    // `best[e]`: the component of P that is the greatest (least) element of the set at e.
    const NONE: u32 = u32::MAX;
    let mut best = vec![NONE; kq];
    let order: Box<dyn Iterator<Item = usize>> = match which {
        Which::Right => Box::new((0..kq).rev()),
        Which::Left => Box::new(0..kq),
    };
    for (done, e) in order.enumerate() {
        if done % STOP_EVERY == 0 && stop() {
            return Ok(Err(AdjointStopped { done, of: kq }));
        }
        let at = q.members(e)[0];
        let from_near = near[near_start[e]..near_start[e + 1]].iter().map(|&d| {
            let b = best[d as usize];
            debug_assert!(b != NONE, "the order takes every neighbour first");
            b
        });
        let set = || {
            own[own_start[e]..own_start[e + 1]]
                .iter()
                .copied()
                .chain(from_near.clone())
        };
        let candidate = match which {
            Which::Right => set().min(),
            Which::Left => set().max(),
        };
        let Some(g) = candidate else {
            return Ok(Ok(AdjointAnswer::NoAdjoint(NoAdjoint { at, pair: None })));
        };
        let bad = set().find(|&c| match which {
            Which::Right => !p.component_le(c as usize, g as usize),
            Which::Left => !p.component_le(g as usize, c as usize),
        });
        if let Some(c) = bad {
            return Ok(Ok(AdjointAnswer::NoAdjoint(NoAdjoint {
                at,
                pair: Some((p.members(g as usize)[0], p.members(c as usize)[0])),
            })));
        }
        best[e] = g;
    }
    let g = MonotoneMap {
        objects: q
            .objects()
            .map(|y| p.members(best[q.component(y)] as usize)[0])
            .collect(),
    };
    let verdict = match which {
        Which::Right => check_galois(p, q, f, &g).map_err(|v| v.describe(p, q, f, &g)),
        Which::Left => check_galois(q, p, &g, f).map_err(|v| v.describe(q, p, &g, f)),
    };
    verdict.map_err(|v| {
        Rejected(format!(
            "internal error: the kernel rejects the {} adjoint found: {v}",
            which.word()
        ))
    })?;
    Ok(Ok(AdjointAnswer::Exists(g)))
}

/// How many components of the target [`thin_adjoint_until`] takes between two calls of `stop`.
pub const STOP_EVERY: usize = 1024;
