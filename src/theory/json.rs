//! Walking a theory file with the path of every value, so that each error says where.
//!
//! A [`Node`] is the kernel's one typed walker ([`crate::core::json::walk::Node`], shared with the
//! certificate verifier) carrying the read's [`ReadLimits`] as its context. Its accessors fail
//! with the kernel's plain [`WalkError`] (the path, what was expected and what was found);
//! `From<WalkError> for TheoryError`, here, is the one place that makes it a [`TheoryError`].
//! What is the theory reader's own: the closure helpers below, whose loops over big arrays and
//! objects ask the limits whether to stop.

use super::{ErrorKind, ReadLimits, TheoryError};
use crate::core::json::walk::WalkError;

pub use crate::core::json::describe;

/// A value of a theory file, where it sits, and the limits of the read it belongs to (the
/// readers of big arrays look at them as they go).
pub type Node<'a> = crate::core::json::walk::Node<'a, 'a, &'a ReadLimits>;

/// The one place where the walker's refusals become theory errors (of kind
/// [`ErrorKind::Content`], at the value's path).
impl From<WalkError> for TheoryError {
    fn from(e: WalkError) -> Self {
        TheoryError::at(&e.at, e.message)
    }
}

/// Calls `f` with the child of `node` at `key` (with its path), if present.
pub(crate) fn with_key<T>(
    node: Node<'_>,
    key: &str,
    f: impl FnOnce(Option<Node<'_>>) -> Result<T, TheoryError>,
) -> Result<T, TheoryError> {
    f(node.get(key)?)
}

/// Calls `f` with the child of `node` at `key`, which must be present.
pub(crate) fn require<T>(
    node: Node<'_>,
    key: &str,
    f: impl FnOnce(Node<'_>) -> Result<T, TheoryError>,
) -> Result<T, TheoryError> {
    f(node.require(key)?)
}

/// The error of a read stopped (by its deadline or stop flag) at `node`.
fn stopped(node: &Node<'_>) -> TheoryError {
    TheoryError::of(
        ErrorKind::OutOfTime,
        "",
        &node.at(),
        "stopped here while building the entries (the file was read and parsed)",
    )
}

/// Calls `f` with every element of the array `node` and its path.
pub fn each(
    node: Node<'_>,
    mut f: impl FnMut(usize, Node<'_>) -> Result<(), TheoryError>,
) -> Result<(), TheoryError> {
    for (i, child) in node.items()?.enumerate() {
        if node.context.tick() {
            return Err(stopped(&child));
        }
        f(i, child)?;
    }
    Ok(())
}

/// Calls `f` with every key of the object `node` and the node of its value (with its path).
pub(crate) fn each_key(
    node: Node<'_>,
    mut f: impl FnMut(&str, Node<'_>) -> Result<(), TheoryError>,
) -> Result<(), TheoryError> {
    for (k, child) in node.entries()? {
        if node.context.tick() {
            return Err(stopped(&child));
        }
        f(k, child)?;
    }
    Ok(())
}

/// Reads the array `node` of exactly `K` elements (`expected` says what, for the error), each
/// read by `f` with its path.
pub fn tuple<const K: usize>(
    node: Node<'_>,
    expected: &str,
    mut f: impl FnMut(Node<'_>) -> Result<usize, TheoryError>,
) -> Result<[usize; K], TheoryError> {
    if node.array()?.len() != K {
        return Err(node.expected(expected).into());
    }
    let mut out = [0; K];
    for (slot, child) in out.iter_mut().zip(node.items()?) {
        *slot = f(child)?;
    }
    Ok(out)
}
