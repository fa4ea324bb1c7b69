//! Walking untrusted JSON with the path of every value, so that each error says where.
//!
//! A [`Node`] is a JSON value together with its path (`entries[2].arrows[3].dom`). Every
//! accessor returns a [`TheoryError`] naming the path, what was expected and what was found.
//! The values, their descriptions and the rendering of paths are the kernel's one JSON reader's
//! ([`crate::core::json`]).

use super::tape::{Array, Json, Object};
use super::{ReadLimits, TheoryError};

/// A JSON value and where it sits in the file.
#[derive(Clone, Copy)]
pub struct Node<'a> {
    /// The value.
    pub value: Json<'a>,
    path: &'a str,
    /// The limits of the read (the readers of big arrays look at them as they go).
    limits: &'a ReadLimits,
}

/// The owned path of a node (kept separately so that child nodes can borrow it).
pub struct PathBuf(pub String);

pub use crate::core::json::describe;
pub(crate) use crate::core::json::push_key;

impl<'a> Node<'a> {
    /// The root node of a document, read within `limits`.
    pub fn root(value: Json<'a>, limits: &'a ReadLimits) -> Self {
        Node {
            value,
            path: "",
            limits,
        }
    }

    /// A node below this one (in the same read) with an explicit path.
    pub fn child(&self, value: Json<'a>, path: &'a str) -> Self {
        Node {
            value,
            path,
            limits: self.limits,
        }
    }

    /// The limits of the read this node belongs to.
    pub fn limits(&self) -> &'a ReadLimits {
        self.limits
    }

    /// The path of this node (`(root)` for the document itself).
    pub fn path(&self) -> &str {
        if self.path.is_empty() {
            "(root)"
        } else {
            self.path
        }
    }

    /// The path of a key below this node.
    pub(crate) fn key_path(&self, key: &str) -> String {
        let mut s = self.path.to_string();
        push_key(&mut s, key);
        s
    }

    /// The path of an index below this node.
    pub(crate) fn index_path(&self, i: usize) -> String {
        format!("{}[{i}]", self.path)
    }

    /// An error at this node.
    pub fn error(&self, expected: impl Into<String>) -> TheoryError {
        TheoryError::at(
            self.path(),
            format!(
                "expected {}, found {}",
                expected.into(),
                describe(self.value)
            ),
        )
    }

    /// An error at this node with a free message.
    pub fn fail(&self, message: impl Into<String>) -> TheoryError {
        TheoryError::at(self.path(), message.into())
    }

    /// This node as an object.
    pub fn object(&self) -> Result<Object<'a>, TheoryError> {
        self.value
            .as_object()
            .ok_or_else(|| self.error("an object"))
    }

    /// This node as an array.
    pub fn array(&self) -> Result<Array<'a>, TheoryError> {
        self.value.as_array().ok_or_else(|| self.error("an array"))
    }

    /// This node as a string.
    pub fn str(&self) -> Result<&'a str, TheoryError> {
        self.value.as_str().ok_or_else(|| self.error("a string"))
    }

    /// This node as a non-negative integer that fits `usize`.
    pub fn usize(&self) -> Result<usize, TheoryError> {
        self.value
            .as_u64()
            .and_then(|v| usize::try_from(v).ok())
            .ok_or_else(|| self.error("a non-negative integer"))
    }

    /// This node as a boolean.
    pub fn bool(&self) -> Result<bool, TheoryError> {
        self.value.as_bool().ok_or_else(|| self.error("a boolean"))
    }

    /// Rejects keys other than `allowed` (a misspelt key is an error, not silently ignored).
    pub(crate) fn only_keys(&self, allowed: &[&str]) -> Result<(), TheoryError> {
        for k in self.object()?.keys() {
            if !allowed.contains(&k) {
                return Err(TheoryError::at(
                    &self.key_path(k),
                    format!("unknown key {k:?} (allowed here: {})", allowed.join(", ")),
                ));
            }
        }
        Ok(())
    }
}

/// Calls `f` with the child of `node` at `key` (with its path), if present.
pub(crate) fn with_key<'a, T>(
    node: Node<'a>,
    key: &str,
    f: impl FnOnce(Option<Node<'_>>) -> Result<T, TheoryError>,
) -> Result<T, TheoryError> {
    let obj = node.object()?;
    match obj.get(key) {
        None => f(None),
        Some(v) => {
            let p = node.key_path(key);
            f(Some(node.child(v, &p)))
        }
    }
}

/// Calls `f` with the child of `node` at `key`, which must be present.
pub(crate) fn require<'a, T>(
    node: Node<'a>,
    key: &str,
    f: impl FnOnce(Node<'_>) -> Result<T, TheoryError>,
) -> Result<T, TheoryError> {
    with_key(node, key, |c| match c {
        Some(c) => f(c),
        None => Err(TheoryError::at(node.path(), format!("missing key {key:?}"))),
    })
}

/// Calls `f` with every element of the array `node` and its path.
pub fn each<'a>(
    node: Node<'a>,
    mut f: impl FnMut(usize, Node<'_>) -> Result<(), TheoryError>,
) -> Result<(), TheoryError> {
    for (i, v) in node.array()?.iter().enumerate() {
        let p = node.index_path(i);
        if node.limits().tick() {
            return Err(TheoryError::of(
                super::ErrorKind::OutOfTime,
                "",
                &p,
                "stopped here while building the entries (the file was read and parsed)",
            ));
        }
        f(i, node.child(v, &p))?;
    }
    Ok(())
}

/// Calls `f` with every key of the object `node` and the node of its value (with its path).
pub(crate) fn each_key<'a>(
    node: Node<'a>,
    mut f: impl FnMut(&str, Node<'_>) -> Result<(), TheoryError>,
) -> Result<(), TheoryError> {
    for (k, v) in node.object()?.iter() {
        let p = node.key_path(k);
        if node.limits().tick() {
            return Err(TheoryError::of(
                super::ErrorKind::OutOfTime,
                "",
                &p,
                "stopped here while building the entries (the file was read and parsed)",
            ));
        }
        f(k, node.child(v, &p))?;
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
    let v = node.array()?;
    if v.len() != K {
        return Err(node.error(expected));
    }
    let mut out = [0; K];
    for (i, (slot, x)) in out.iter_mut().zip(v.iter()).enumerate() {
        let p = node.index_path(i);
        *slot = f(node.child(x, &p))?;
    }
    Ok(out)
}
