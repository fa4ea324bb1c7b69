//! Walking a [`Doc`](super::Doc) with the path of every value: the one typed walker of the
//! certificate verifier and the library's theory reader.
//!
//! A [`Node`] is a JSON value and its [`Path`] (`left.arrows[3].dom`). The path is a chain of
//! borrowed links to the parent, rendered only when an error is made, so that walking a large
//! document allocates nothing for paths. Every accessor fails with a [`WalkError`]: the path,
//! and what was expected and found. Each reader maps that plain error into its own error type
//! in one place (`From<WalkError>`), so the two readers' messages are made by the same code.
//!
//! A node also carries a per-read context `C`, copied to every child: the verifier carries
//! nothing (`()`), the theory reader its read's limits (the readers of big arrays ask them
//! whether to stop). The walker never looks at it, so it stays a plain value here rather than
//! a hook the kernel would have to call.

use super::{describe, push_key, Array, Json, Object};
use std::fmt;

/// Where a value sits in the document: a chain of keys and indices from the root.
#[derive(Clone, Copy)]
pub enum Path<'a> {
    /// The document itself.
    Root,
    /// The value at `key` of the object at the parent path.
    Key(&'a Path<'a>, &'a str),
    /// The element `index` of the array at the parent path.
    Index(&'a Path<'a>, usize),
}

impl Path<'_> {
    /// Appends the path (without the root marker) to `s`.
    fn push_to(&self, s: &mut String) {
        match self {
            Path::Root => {}
            Path::Key(parent, key) => {
                parent.push_to(s);
                push_key(s, key);
            }
            Path::Index(parent, i) => {
                parent.push_to(s);
                s.push_str(&format!("[{i}]"));
            }
        }
    }
}

/// The path as written in errors: `entries[2].arrows[3].dom`, `(root)` for the document.
impl fmt::Display for Path<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut s = String::new();
        self.push_to(&mut s);
        f.write_str(if s.is_empty() { "(root)" } else { &s })
    }
}

/// Why a value was refused: where it is and what was wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct WalkError {
    /// The JSON path (`(root)` for the document itself).
    pub at: String,
    /// What was wrong ("expected an array, found the number 3", "missing key \"name\"").
    pub message: String,
}

/// A JSON value (borrowed from the document for `'v`), its path (borrowed for `'p`) and the
/// context of its read.
#[derive(Clone, Copy)]
pub struct Node<'v, 'p, C = ()> {
    /// The value.
    pub value: Json<'v>,
    /// Where it is.
    pub path: Path<'p>,
    /// The context of the read, the same for every node of it.
    pub context: C,
}

impl<'v, 'p, C: Copy> Node<'v, 'p, C> {
    /// The document, read in `context`.
    pub fn root(value: Json<'v>, context: C) -> Self {
        Node {
            value,
            path: Path::Root,
            context,
        }
    }

    /// A child of this node: `value`, found at `key` of this object.
    pub fn key<'s>(&'s self, value: Json<'v>, key: &'s str) -> Node<'v, 's, C> {
        Node {
            value,
            path: Path::Key(&self.path, key),
            context: self.context,
        }
    }

    /// A child of this node: `value`, found at `index` of this array.
    pub fn index<'s>(&'s self, value: Json<'v>, index: usize) -> Node<'v, 's, C> {
        Node {
            value,
            path: Path::Index(&self.path, index),
            context: self.context,
        }
    }

    /// The path, rendered (`(root)` for the document).
    pub fn at(&self) -> String {
        self.path.to_string()
    }

    /// A refusal of this value with a free message.
    pub fn fail(&self, message: impl Into<String>) -> WalkError {
        WalkError {
            at: self.at(),
            message: message.into(),
        }
    }

    /// A refusal of this value: "expected `what`, found ...".
    pub fn expected(&self, what: &str) -> WalkError {
        self.fail(format!("expected {what}, found {}", describe(self.value)))
    }

    /// This value as an object.
    pub fn object(&self) -> Result<Object<'v>, WalkError> {
        self.value
            .as_object()
            .ok_or_else(|| self.expected("an object"))
    }

    /// This value as an array.
    pub fn array(&self) -> Result<Array<'v>, WalkError> {
        self.value
            .as_array()
            .ok_or_else(|| self.expected("an array"))
    }

    /// This value as a string.
    pub fn str(&self) -> Result<&'v str, WalkError> {
        self.value.as_str().ok_or_else(|| self.expected("a string"))
    }

    /// This value as a non-negative integer that fits `usize`.
    pub fn usize(&self) -> Result<usize, WalkError> {
        self.value
            .as_u64()
            .and_then(|v| usize::try_from(v).ok())
            .ok_or_else(|| self.expected("a non-negative integer"))
    }

    /// This value as a boolean.
    pub fn bool(&self) -> Result<bool, WalkError> {
        self.value
            .as_bool()
            .ok_or_else(|| self.expected("a boolean"))
    }

    /// Refuses every key of this object outside `allowed` (a misspelt key is never ignored).
    pub fn only_keys(&self, allowed: &[&str]) -> Result<(), WalkError> {
        for (k, v) in self.object()?.iter() {
            if !allowed.contains(&k) {
                return Err(self.key(v, k).fail(format!(
                    "unknown key {k:?} (allowed here: {})",
                    allowed.join(", ")
                )));
            }
        }
        Ok(())
    }

    /// The value at `key` of this object, if present.
    pub fn get<'s>(&'s self, key: &'s str) -> Result<Option<Node<'v, 's, C>>, WalkError> {
        Ok(self.object()?.get(key).map(|value| self.key(value, key)))
    }

    /// The value at `key` of this object, which must be present.
    pub fn require<'s>(&'s self, key: &'s str) -> Result<Node<'v, 's, C>, WalkError> {
        self.get(key)?
            .ok_or_else(|| self.fail(format!("missing key {key:?}")))
    }

    /// The elements of this array, with their paths.
    pub fn items<'s>(
        &'s self,
    ) -> Result<impl ExactSizeIterator<Item = Node<'v, 's, C>> + 's, WalkError> {
        Ok(self
            .array()?
            .iter()
            .enumerate()
            .map(move |(i, value)| self.index(value, i)))
    }

    /// The entries of this object, with their paths.
    pub fn entries<'s>(
        &'s self,
    ) -> Result<impl ExactSizeIterator<Item = (&'v str, Node<'v, 's, C>)> + 's, WalkError> {
        Ok(self
            .object()?
            .iter()
            .map(move |(k, value)| (k, self.key(value, k))))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::json::{Doc, NoHook, ParseOptions};

    fn error(at: &str, message: &str) -> WalkError {
        WalkError {
            at: at.into(),
            message: message.into(),
        }
    }

    #[test]
    fn errors_name_the_path_what_was_expected_and_what_was_found() {
        let text = r#"{"a": [1, {"b c": "x"}], "n": true}"#;
        let d = Doc::parse(text, &ParseOptions::default(), &mut NoHook).unwrap();
        let root = Node::root(d.root(), ());
        let a = root.require("a").unwrap();
        let second = a.items().unwrap().nth(1).unwrap();
        let e = second.require("b c").unwrap().usize().unwrap_err();
        let found = "expected a non-negative integer, found the string \"x\"";
        assert_eq!(e, error("a[1][\"b c\"]", found));
        assert_eq!(
            root.require("z").err(),
            Some(error("(root)", "missing key \"z\""))
        );
        assert_eq!(
            root.only_keys(&["a"]).unwrap_err(),
            error("n", "unknown key \"n\" (allowed here: a)")
        );
        assert_eq!(
            a.object().err(),
            Some(error(
                "a",
                "expected an object, found an array of 2 elements"
            ))
        );
        assert_eq!(a.items().unwrap().next().unwrap().usize(), Ok(1));
        assert_eq!(root.require("n").unwrap().bool(), Ok(true));
        assert!(root.get("z").unwrap().is_none());
    }
}
