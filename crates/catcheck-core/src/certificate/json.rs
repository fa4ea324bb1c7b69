//! Walking the untrusted JSON of a certificate, with the path of every value.
//!
//! A [`Node`] is a JSON value and its path (`left.arrows[3].dom`). The path is a chain of
//! borrowed links to the parent, rendered only when an error is made, so that walking a large
//! certificate allocates nothing for paths. Every accessor fails with a
//! [`Malformed`](super::Malformed) naming the path, what was expected and what was found.

use super::{CertError, Malformed};
use serde_json::{Map, Value};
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
fn push_key(s: &mut String, after: bool, key: &str) {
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
pub(crate) fn describe(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(b) => format!("the boolean {b}"),
        Value::Number(n) => format!("the number {n}"),
        Value::String(s) => {
            let s: String = s.chars().take(40).collect();
            format!("the string {s:?}")
        }
        Value::Array(a) => format!("an array of {} elements", a.len()),
        Value::Object(o) => format!("an object with {} keys", o.len()),
    }
}

/// A JSON value (borrowed from the document for `'v`) and its path (borrowed for `'p`).
#[derive(Clone, Copy)]
pub(crate) struct Node<'v, 'p> {
    /// The value.
    pub value: &'v Value,
    /// Where it is.
    pub path: Path<'p>,
}

impl<'v, 'p> Node<'v, 'p> {
    /// The document.
    pub fn root(value: &'v Value) -> Self {
        Node {
            value,
            path: Path::Root,
        }
    }

    /// A child of this node: `value`, found at `key` of this object.
    pub fn key<'s>(&'s self, value: &'v Value, key: &'s str) -> Node<'v, 's> {
        Node {
            value,
            path: Path::Key(&self.path, key),
        }
    }

    /// A child of this node: `value`, found at `index` of this array.
    pub fn index<'s>(&'s self, value: &'v Value, index: usize) -> Node<'v, 's> {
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
    pub fn object(&self) -> Result<&'v Map<String, Value>, CertError> {
        self.value
            .as_object()
            .ok_or_else(|| self.expected("an object"))
    }

    /// This value as an array.
    pub fn array(&self) -> Result<&'v [Value], CertError> {
        self.value
            .as_array()
            .map(Vec::as_slice)
            .ok_or_else(|| self.expected("an array"))
    }

    /// This value as a string.
    pub fn str(&self) -> Result<&'v str, CertError> {
        self.value.as_str().ok_or_else(|| self.expected("a string"))
    }

    /// Rejects every key of this object outside `allowed` (a misspelt key is never ignored).
    pub fn only_keys(&self, allowed: &[&str]) -> Result<(), CertError> {
        for (k, v) in self.object()? {
            if !allowed.contains(&k.as_str()) {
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
            .map(move |(k, value)| (k.as_str(), self.key(value, k))))
    }
}

/// One step of the path of the value being read by [`parse_strict`].
enum Seg {
    Key(String),
    Index(usize),
}

/// What [`parse_strict`] keeps while it reads: the path of the current value and the first
/// duplicate key met.
#[derive(Default)]
struct Ctx {
    path: Vec<Seg>,
    duplicate: Option<Malformed>,
}

impl Ctx {
    fn here(&self) -> String {
        let mut s = String::new();
        for seg in &self.path {
            match seg {
                Seg::Key(k) => {
                    let after = !s.is_empty();
                    push_key(&mut s, after, k);
                }
                Seg::Index(i) => s.push_str(&format!("[{i}]")),
            }
        }
        if s.is_empty() {
            s.push_str("(root)");
        }
        s
    }
}

/// Reads one JSON value into a [`Value`], refusing a key given twice in one object (the
/// generic reader keeps the last silently, so `{"a":0,"a":1}` would be read as `{"a":1}`).
struct Strict<'c>(&'c mut Ctx);

impl<'de> serde::de::DeserializeSeed<'de> for Strict<'_> {
    type Value = Value;
    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> serde::de::Visitor<'de> for Strict<'_> {
    type Value = Value;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E>(self, v: bool) -> Result<Value, E> {
        Ok(Value::Bool(v))
    }
    fn visit_i64<E>(self, v: i64) -> Result<Value, E> {
        Ok(Value::from(v))
    }
    fn visit_u64<E>(self, v: u64) -> Result<Value, E> {
        Ok(Value::from(v))
    }
    fn visit_f64<E>(self, v: f64) -> Result<Value, E> {
        Ok(serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number))
    }
    fn visit_str<E>(self, v: &str) -> Result<Value, E> {
        Ok(Value::String(v.to_string()))
    }
    fn visit_string<E>(self, v: String) -> Result<Value, E> {
        Ok(Value::String(v))
    }
    fn visit_unit<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_none<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut out = Vec::new();
        self.0.path.push(Seg::Index(0));
        loop {
            if let Some(Seg::Index(i)) = self.0.path.last_mut() {
                *i = out.len();
            }
            match seq.next_element_seed(Strict(&mut *self.0))? {
                Some(v) => out.push(v),
                None => break,
            }
        }
        self.0.path.pop();
        Ok(Value::Array(out))
    }
    fn visit_map<A: serde::de::MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut out = Map::new();
        while let Some(k) = map.next_key::<String>()? {
            self.0.path.push(Seg::Key(k));
            if let Some(Seg::Key(k)) = self.0.path.last() {
                if out.contains_key(k) {
                    let message =
                        format!("duplicate key {k:?} (a key may appear once in an object)");
                    self.0.duplicate = Some(Malformed {
                        at: self.0.here(),
                        message,
                    });
                    return Err(serde::de::Error::custom("duplicate key"));
                }
            }
            let v = map.next_value_seed(Strict(&mut *self.0))?;
            let Some(Seg::Key(k)) = self.0.path.pop() else {
                unreachable!("pushed above")
            };
            out.insert(k, v);
        }
        Ok(Value::Object(out))
    }
}

/// The largest certificate the verifier reads (bytes of text).
pub const MAX_CERTIFICATE_BYTES: usize = 1 << 30;

/// Parses the text of a certificate: JSON, at most [`MAX_CERTIFICATE_BYTES`] long, with no key
/// given twice in one object (the error names the key and its path).
pub(crate) fn parse_strict(text: &str) -> Result<Value, CertError> {
    if text.len() > MAX_CERTIFICATE_BYTES {
        return Err(CertError::Malformed(Malformed {
            at: "(root)".into(),
            message: format!(
                "{} bytes of text, above the limit of {MAX_CERTIFICATE_BYTES}",
                text.len()
            ),
        }));
    }
    let mut ctx = Ctx::default();
    let mut de = serde_json::Deserializer::from_str(text);
    let r = serde::de::DeserializeSeed::deserialize(Strict(&mut ctx), &mut de).and_then(|v| {
        de.end()?;
        Ok(v)
    });
    r.map_err(|e| match ctx.duplicate.take() {
        Some(m) => CertError::Malformed(m),
        None => CertError::Malformed(Malformed {
            at: format!("line {}, column {}", e.line(), e.column()),
            message: format!("malformed JSON: {e}"),
        }),
    })
}
