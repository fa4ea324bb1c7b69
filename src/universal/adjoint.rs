//! Adjoints of monotone maps: Galois connections between preorders.
//!
//! A monotone `f: P → Q` has a right adjoint `g` (`f p ≤ q ⟺ p ≤ g q`) exactly when, for every
//! `q`, the set `{p : f p ≤ q}` has a greatest element, and then `g q` is that element (any
//! member of its component). Dually `f` has a left adjoint `h` (`h q ≤ p ⟺ q ≤ f p`) exactly
//! when every `{p : q ≤ f p}` has a least element. The sets are unions of components of `P`
//! (`f` is monotone, so isomorphic objects have isomorphic images) and depend on `q` only
//! through its component, so the work is over components: `k_P · k_Q` bit look-ups to form the
//! sets and find each one's greatest (least) element, as in [`super::thin`] (the candidate is the
//! smallest (largest) component number of the set). The map found is re-checked by the kernel
//! (`check_galois`: monotone both ways, unit and counit) before it is returned.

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
            "the adjoint's images for {} of {} components of the target",
            self.done, self.of
        )
    }
}

/// [`thin_adjoint`], asking `stop` before each component of the target (it takes time
/// proportional to the product of the numbers of components): `Ok(Err(..))` says how far it got
/// when `stop` said so.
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
    let kp = p.n_components();
    let fc: Vec<usize> = (0..kp)
        .map(|c| q.component(f.objects[p.members(c)[0].index()]))
        .collect();
    let in_set = |c: usize, e: usize| match which {
        Which::Right => q.component_le(fc[c], e),
        Which::Left => q.component_le(e, fc[c]),
    };
    let mut image: Vec<ObjId> = Vec::with_capacity(q.n_components());
    for e in 0..q.n_components() {
        if stop() {
            return Ok(Err(AdjointStopped {
                done: e,
                of: q.n_components(),
            }));
        }
        let at = q.members(e)[0];
        let candidate = match which {
            Which::Right => (0..kp).find(|&c| in_set(c, e)),
            Which::Left => (0..kp).rev().find(|&c| in_set(c, e)),
        };
        let Some(g) = candidate else {
            return Ok(Ok(AdjointAnswer::NoAdjoint(NoAdjoint { at, pair: None })));
        };
        for c in (0..kp).filter(|&c| in_set(c, e)) {
            let ok = match which {
                Which::Right => p.component_le(c, g),
                Which::Left => p.component_le(g, c),
            };
            if !ok {
                return Ok(Ok(AdjointAnswer::NoAdjoint(NoAdjoint {
                    at,
                    pair: Some((p.members(g)[0], p.members(c)[0])),
                })));
            }
        }
        image.push(p.members(g)[0]);
    }
    let g = MonotoneMap {
        objects: q.objects().map(|y| image[q.component(y)]).collect(),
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
