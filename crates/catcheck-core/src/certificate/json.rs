//! Walking the untrusted JSON of a certificate, with the path of every value.
//!
//! A [`Node`] is a JSON value and its path (`left.arrows[3].dom`). The path is a chain of
//! borrowed links to the parent, rendered only when an error is made, so that walking a large
//! certificate allocates nothing for paths. Every accessor fails with a
//! [`Malformed`](super::Malformed) naming the path, what was expected and what was found.

use super::tape::{Array, Doc, Json, Object, View};
use super::{CertError, Malformed};
use std::fmt;

/// Where a value sits in the document: a chain of keys and indices from the root.
#[derive(Clone, Copy)]
pub(crate) enum Path<'a> {
    /// The document itself.
    Root,
    /// The value at `key` of the object at the parent path.
    Key(&'a Path<'a>, &'a str),
    /// The element `index` of the array at the parent path.
    Index(&'a Path<'a>, usize),
}

impl Path<'_> {
    /// Writes the path without the root marker; returns whether anything was written.
    fn write(&self, f: &mut fmt::Formatter<'_>) -> Result<bool, fmt::Error> {
        match self {
            Path::Root => Ok(false),
            Path::Key(parent, key) => {
                let mut s = String::new();
                push_key(&mut s, parent.write(f)?, key);
                f.write_str(&s)?;
                Ok(true)
            }
            Path::Index(parent, i) => {
                parent.write(f)?;
                write!(f, "[{i}]")?;
                Ok(true)
            }
        }
    }
}

/// Appends one key to a path being written: `.key` after something (`key` first) for a key of
/// letters, digits and `_`; otherwise `["key"]` quoted, so that an empty key or one with a dot
/// still names a place (`[""]`, `left["a.b"]`).
pub(crate) fn push_key(s: &mut String, after: bool, key: &str) {
    let plain = !key.is_empty() && key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if plain {
        if after {
            s.push('.');
        }
        s.push_str(key);
    } else {
        s.push_str(&format!("[{key:?}]"));
    }
}

impl fmt::Display for Path<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if !self.write(f)? {
            f.write_str("(root)")?;
        }
        Ok(())
    }
}

/// What a JSON value is, in words ("the string \"a\"", "the number -1", ...).
pub(crate) fn describe(v: Json<'_>) -> String {
    match v.view() {
        View::Null => "null".into(),
        View::Bool(b) => format!("the boolean {b}"),
        View::Number(n) => format!("the number {n}"),
        View::String(s) => {
            let s: String = s.chars().take(40).collect();
            format!("the string {s:?}")
        }
        View::Array(a) => format!("an array of {} elements", a.len()),
        View::Object(o) => format!("an object with {} keys", o.len()),
    }
}

/// A JSON value (borrowed from the document for `'v`) and its path (borrowed for `'p`).
#[derive(Clone, Copy)]
pub(crate) struct Node<'v, 'p> {
    /// The value.
    pub value: Json<'v>,
    /// Where it is.
    pub path: Path<'p>,
}

impl<'v, 'p> Node<'v, 'p> {
    /// The document.
    pub fn root(value: Json<'v>) -> Self {
        Node {
            value,
            path: Path::Root,
        }
    }

    /// A child of this node: `value`, found at `key` of this object.
    pub fn key<'s>(&'s self, value: Json<'v>, key: &'s str) -> Node<'v, 's> {
        Node {
            value,
            path: Path::Key(&self.path, key),
        }
    }

    /// A child of this node: `value`, found at `index` of this array.
    pub fn index<'s>(&'s self, value: Json<'v>, index: usize) -> Node<'v, 's> {
        Node {
            value,
            path: Path::Index(&self.path, index),
        }
    }

    /// A rejection of this value with a free message.
    pub fn fail(&self, message: impl Into<String>) -> CertError {
        CertError::Malformed(Malformed {
            at: self.path.to_string(),
            message: message.into(),
        })
    }

    /// A rejection of this value: "expected `what`, found ...".
    pub fn expected(&self, what: &str) -> CertError {
        self.fail(format!("expected {what}, found {}", describe(self.value)))
    }

    /// This value as an object.
    pub fn object(&self) -> Result<Object<'v>, CertError> {
        self.value
            .as_object()
            .ok_or_else(|| self.expected("an object"))
    }

    /// This value as an array.
    pub fn array(&self) -> Result<Array<'v>, CertError> {
        self.value
            .as_array()
            .ok_or_else(|| self.expected("an array"))
    }

    /// This value as a string.
    pub fn str(&self) -> Result<&'v str, CertError> {
        self.value.as_str().ok_or_else(|| self.expected("a string"))
    }

    /// Rejects every key of this object outside `allowed` (a misspelt key is never ignored).
    pub fn only_keys(&self, allowed: &[&str]) -> Result<(), CertError> {
        for (k, v) in self.object()?.entries() {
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
    pub fn get<'s>(&'s self, key: &'s str) -> Result<Option<Node<'v, 's>>, CertError> {
        Ok(self.object()?.get(key).map(|value| self.key(value, key)))
    }

    /// The value at `key` of this object, which must be present.
    pub fn require<'s>(&'s self, key: &'s str) -> Result<Node<'v, 's>, CertError> {
        self.get(key)?
            .ok_or_else(|| self.fail(format!("missing key {key:?}")))
    }

    /// The elements of this array, with their paths.
    pub fn items<'s>(&'s self) -> Result<impl Iterator<Item = Node<'v, 's>> + 's, CertError> {
        Ok(self
            .array()?
            .iter()
            .enumerate()
            .map(move |(i, value)| self.index(value, i)))
    }

    /// The entries of this object, with their paths.
    pub fn entries<'s>(
        &'s self,
    ) -> Result<impl Iterator<Item = (&'v str, Node<'v, 's>)> + 's, CertError> {
        Ok(self
            .object()?
            .entries()
            .map(move |(k, value)| (k, self.key(value, k))))
    }
}

/// The largest certificate the verifier reads (bytes of text).
pub const MAX_CERTIFICATE_BYTES: usize = 1 << 30;

/// Parses the text of a certificate: JSON, at most [`MAX_CERTIFICATE_BYTES`] long, with no key
/// given twice in one object (the error names the key and its path), into a compact
/// [`Doc`] (about the text's size in memory, see [`super::tape`]).
pub(crate) fn parse_strict(text: &str) -> Result<Doc, CertError> {
    if text.len() > MAX_CERTIFICATE_BYTES {
        return Err(CertError::Malformed(Malformed {
            at: "(root)".into(),
            message: format!(
                "{} bytes of text, above the limit of {MAX_CERTIFICATE_BYTES}",
                text.len()
            ),
        }));
    }
    Doc::parse(text).map_err(CertError::Malformed)
}

/// [`parse_strict`] that asks `stop` every 65,536 values read; `Err` with the number of values
/// read when it says stop.
pub(crate) fn parse_strict_until(
    text: &str,
    stop: &dyn Fn() -> bool,
) -> Result<Result<Doc, CertError>, u64> {
    if text.len() > MAX_CERTIFICATE_BYTES {
        return Ok(parse_strict(text));
    }
    Ok(Doc::parse_until(text, stop)?.map_err(CertError::Malformed))
}
