//! Walking the untrusted JSON of a certificate, with the path of every value.
//!
//! A [`Node`] is a JSON value and its path (`left.arrows[3].dom`). The path is a chain of
//! borrowed links to the parent, rendered only when an error is made, so that walking a large
//! certificate allocates nothing for paths. Every accessor fails with a
//! [`Malformed`](super::Malformed) naming the path, what was expected and what was found.

use super::{CertError, Malformed};
pub(crate) use crate::json::describe;
use crate::json::{push_key, Array, Doc, Json, Object, ParseOptions, ReadHook};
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

impl fmt::Display for Path<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut s = String::new();
        self.push_to(&mut s);
        f.write_str(if s.is_empty() { "(root)" } else { &s })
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
            .iter()
            .map(move |(k, value)| (k, self.key(value, k))))
    }
}

/// The largest certificate the verifier reads (bytes of text).
pub const MAX_CERTIFICATE_BYTES: usize = 1 << 30;

/// How the verifier reads a certificate's text.
const OPTIONS: ParseOptions<'static> = ParseOptions {
    root_keys: None,
    what: "certificate",
    // Most certificates are mostly small values: about one word per four bytes.
    bytes_per_word: 4,
};

/// Parses the text of a certificate: JSON, at most [`MAX_CERTIFICATE_BYTES`] long, with no key
/// given twice in one object (the error names the key and its path), into a compact
/// [`Doc`] (about the text's size in memory, see [`crate::json`]).
pub(crate) fn parse_strict(text: &str) -> Result<Doc, CertError> {
    // A predicate that never says stop never stops the reading.
    parse_strict_until(text, &|| false).unwrap_or_else(|_| {
        Err(CertError::Malformed(Malformed {
            at: "(root)".into(),
            message: "internal error: stopped without a stop predicate".into(),
        }))
    })
}

/// The verifier's hook: asks `stop` every 64th time it is asked, every 65,536 values.
struct Every64<'s> {
    stop: &'s dyn Fn() -> bool,
    asked: u64,
}

impl ReadHook for Every64<'_> {
    fn expired(&mut self) -> bool {
        self.asked += 1;
        self.asked.is_multiple_of(64) && (self.stop)()
    }
    fn parsed(&mut self, _done: u64, _total: u64) {}
}

/// [`parse_strict`] that asks `stop` every 65,536 values read; `Err` with the number of values
/// read when it says stop.
pub(crate) fn parse_strict_until(
    text: &str,
    stop: &dyn Fn() -> bool,
) -> Result<Result<Doc, CertError>, u64> {
    if text.len() > MAX_CERTIFICATE_BYTES {
        return Ok(Err(CertError::Malformed(Malformed {
            at: "(root)".into(),
            message: format!(
                "{} bytes of text, above the limit of {MAX_CERTIFICATE_BYTES}",
                text.len()
            ),
        })));
    }
    let mut hook = Every64 { stop, asked: 0 };
    match Doc::parse(text, &OPTIONS, &mut hook) {
        Ok(d) => Ok(Ok(d)),
        Err(e) if e.kind == crate::json::ErrorKind::Stopped => Err(e.values),
        Err(e) => Ok(Err(CertError::Malformed(Malformed {
            at: e.at,
            message: e.message,
        }))),
    }
}
