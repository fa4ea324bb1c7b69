//! Limits and colimits in thin categories: the greatest lower bound (least upper bound) of the
//! image objects of a diagram, on the components' reachability bitsets, never a table.
//!
//! Components are numbered so that `c ≤ d` implies `c >= d` (`Preorder::component`). The
//! bounds are one bitset ([`thin_bounds`]); a greatest lower bound, if there is one, is above
//! every lower bound, so it has the smallest number among them: the candidate is the first
//! lower bound, and it is the answer exactly when every lower bound is below it. If some lower
//! bound `b` is not below the candidate `g`, no lower bound is above both (one would have a
//! number at most `g`'s, hence be `g`'s component): that pair is the reason. Dually for least
//! upper bounds (the last upper bound). Work: `k·m` bit look-ups for `k` components and `m`
//! image objects for a meet, `m` row intersections for a join, then one pass over the bounds.

use crate::core::thin::Preorder;
use crate::core::universal::{check_thin_limit, thin_bounds, Side};
use crate::core::ObjId;

use super::Rejected;

/// The answer for a diagram in a preorder.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ThinLimit {
    /// The limit (colimit) exists; its apex (any member of its component is one too).
    Exists(ObjId),
    /// It does not, and why.
    NoLimit(ThinNoLimit),
}

/// Why a diagram in a preorder has no limit (colimit).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ThinNoLimit {
    /// No lower (upper) bound of the image objects at all.
    NoBound,
    /// Two lower (upper) bounds with no lower (upper) bound above (below) both.
    TwoBounds {
        /// The bound of the smallest (largest) component number.
        first: ObjId,
        /// A bound not below (above) it.
        second: ObjId,
    },
}

impl ThinNoLimit {
    /// The reason in words.
    pub fn describe(&self, p: &Preorder, side: Side) -> String {
        let (bound, above) = match side {
            Side::Limit => ("lower bound", "above"),
            Side::Colimit => ("upper bound", "below"),
        };
        match self {
            ThinNoLimit::NoBound => format!("no {bound} at all (no {} exists)", side.cone_word()),
            ThinNoLimit::TwoBounds { first, second } => format!(
                "{} and {} are {bound}s and no {bound} is {above} both",
                p.object_name(*first),
                p.object_name(*second)
            ),
        }
    }
}

/// The limit (colimit) of a diagram in `p` whose image objects are `objects`: the first object
/// of the greatest (least) component of bounds, re-checked by the kernel, or the reason there
/// is none. Every member of the apex's component is also a limit. An object out of range, or an
/// answer the kernel rejects, is [`Rejected`].
pub fn thin_limit(p: &Preorder, objects: &[ObjId], side: Side) -> Result<ThinLimit, Rejected> {
    if let Some(x) = objects.iter().find(|x| x.index() >= p.n_objects()) {
        return Err(Rejected(format!(
            "object {} out of range ({})",
            x.index(),
            super::count(p.n_objects() as u64, "object")
        )));
    }
    let targets: Vec<usize> = objects.iter().map(|&x| p.component(x)).collect();
    let bounds = thin_bounds(p, &targets, side);
    let candidate = match side {
        Side::Limit => bounds.first_one(),
        Side::Colimit => bounds.last_one(),
    };
    let Some(g) = candidate else {
        return Ok(ThinLimit::NoLimit(ThinNoLimit::NoBound));
    };
    for b in bounds.iter_ones() {
        let ok = match side {
            Side::Limit => p.component_le(b, g),
            Side::Colimit => p.component_le(g, b),
        };
        if !ok {
            return Ok(ThinLimit::NoLimit(ThinNoLimit::TwoBounds {
                first: p.members(g)[0],
                second: p.members(b)[0],
            }));
        }
    }
    let apex = p.members(g)[0];
    // The kernel is the judge: an answer it rejects is an error, never output.
    check_thin_limit(p, objects, apex, side).map_err(|v| {
        Rejected(format!(
            "internal error: the kernel rejects the {} found: {}",
            side.word(),
            v.describe(p, side, apex)
        ))
    })?;
    Ok(ThinLimit::Exists(apex))
}
