//! Coarse-graining the block model from scale `S` to `S + 1` (docs/semantics.md section 4).
//!
//! The arrangement `(c_1, ..., c_M)` at scale `S` goes to `(c_1 + c_2, c_3 + c_4, ...)` at
//! scale `S + 1` (same `N`, same `B`, half as many areas). A move inside a pair of areas goes to
//! an identity; a move across the boundary of two pairs goes to a move of the coarse model. So
//! the map is monotone on the generating moves, hence a functor of the thin categories; the map
//! is computed by ranking the summed arrangement and then handed to
//! [`check_monotone`], which checks it on every generating move. The
//! map is also onto (every coarse arrangement splits into a fine one), and since both `Mob`s are
//! one strongly connected component it is an equivalence: that is what
//! `catcheck equivalence theories/gripper_s7.json` shows.
//!
//! Complexity: `O(M)` per arrangement of the fine model, then `O(e)` for the check.
//!
//! Example:
//! ```
//! use catcheck::mob::{BlockModel, coarse::coarse_grain};
//! let fine = BlockModel::new(1024, 7, Some(8)).unwrap();
//! let coarse = BlockModel::new(1024, 8, Some(8)).unwrap();
//! let (f, _) = coarse_grain(&fine, &coarse, 10_000).unwrap();
//! assert_eq!(f.objects.len(), 6435);
//! ```

use super::block::{BlockError, BlockModel};
use super::system::Mob;
use crate::core::ids::ObjId;
use crate::core::thin_functor::{check_monotone, MonotoneMap};
use std::fmt;

/// Why a coarse-graining could not be made.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum CoarseError {
    /// The two models do not fit (N, B, scales).
    Mismatch(String),
    /// A model could not be built.
    Block(BlockError),
    /// The core rejected the map (an internal error: it is a functor by construction).
    Rejected(String),
}

impl fmt::Display for CoarseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CoarseError::Mismatch(m) => write!(f, "{m}"),
            CoarseError::Block(e) => write!(f, "{e}"),
            CoarseError::Rejected(m) => write!(
                f,
                "internal error: the core rejects the coarse-graining, a functor by construction: {m}"
            ),
        }
    }
}

impl std::error::Error for CoarseError {}

/// Checks that `coarse` is `fine` coarse-grained once: same `N` and `B`, scale one more.
pub(crate) fn check_pair(fine: &BlockModel, coarse: &BlockModel) -> Result<(), CoarseError> {
    if fine.n != coarse.n {
        return Err(CoarseError::Mismatch(format!(
            "coarse-graining needs the same n, found {} and {}",
            fine.n, coarse.n
        )));
    }
    if fine.blocks != coarse.blocks {
        return Err(CoarseError::Mismatch(format!(
            "coarse-graining needs the same number of blocks, found {} and {}",
            fine.blocks, coarse.blocks
        )));
    }
    if coarse.scale != fine.scale + 1 {
        return Err(CoarseError::Mismatch(format!(
            "coarse-graining goes from scale S to S + 1, found scales {} and {}",
            fine.scale, coarse.scale
        )));
    }
    Ok(())
}

/// The object map of coarse-graining, arrangement rank → arrangement rank (no checks).
pub(crate) fn coarse_map(
    fine: &BlockModel,
    coarse: &BlockModel,
    limit: usize,
) -> Result<MonotoneMap, CoarseError> {
    check_pair(fine, coarse)?;
    let rf = fine.ranker(limit).map_err(CoarseError::Block)?;
    let rc = coarse.ranker(limit).map_err(CoarseError::Block)?;
    let mut objects = Vec::with_capacity(rf.total());
    let mut it = rf.iter();
    let mut summed = vec![0u32; rc.areas()];
    while let Some(c) = it.next_counts() {
        for (i, s) in summed.iter_mut().enumerate() {
            *s = c[2 * i] + c[2 * i + 1];
        }
        objects.push(ObjId::from_u32(rc.rank(&summed) as u32));
    }
    Ok(MonotoneMap { objects })
}

/// Builds the coarse-graining functor between the two models' `Mob`s, checked by the core;
/// returns it with the two `Mob`s.
pub fn coarse_grain(
    fine: &BlockModel,
    coarse: &BlockModel,
    limit: usize,
) -> Result<(MonotoneMap, (Mob, Mob)), CoarseError> {
    let f = coarse_map(fine, coarse, limit)?;
    let mf = fine.build(limit).map_err(CoarseError::Block)?;
    let mc = coarse.build(limit).map_err(CoarseError::Block)?;
    check(&mf, &mc, &f)?;
    Ok((f, (mf, mc)))
}

/// Hands the map to the core.
pub fn check(fine: &Mob, coarse: &Mob, f: &MonotoneMap) -> Result<(), CoarseError> {
    let v = check_monotone(&fine.preorder, &coarse.preorder, f, 1);
    match v.first() {
        None => Ok(()),
        Some(e) => Err(CoarseError::Rejected(e.describe(
            &fine.preorder,
            &coarse.preorder,
            f,
        ))),
    }
}
