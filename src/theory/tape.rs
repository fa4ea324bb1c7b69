//! A compact, read-only JSON document: the reader's tree, built by a streaming visitor.
//!
//! A generic tree (`serde_json::Value`) costs about 32 bytes per value and a heap block per
//! string, so a file of small values (`[0,0,0,...]`, two bytes each) took 16 to 17 times its
//! size in memory before the reader could look at it. A [`Doc`] stores every value as one or two
//! 32-bit words of a flat tape (strings in one shared buffer, large or negative numbers in a side
//! table), so the tree of a file takes at most about twice the file's size, plus the text itself.
//!
//! Reading also refuses, as it reads, what a generic tree would silently accept or read in
//! full first:
//! - a key given twice in one object (the generic tree keeps the last): the error names the
//!   key and its path;
//! - at the top level, a key outside the allowed ones: refused before its value is read.
//!
//! Layout: each word holds a 3-bit tag and a 29-bit payload. `null`, `false`, `true`: one word;
//! an integer `0..2^29`: one word (the payload); another number: one word (its index in the
//! side table); a string: one word (its index; its bytes are `ends[i-1]..ends[i]` of the
//! buffer); an array or object: a header word (the number of elements or keys) and a word
//! holding the tape position just past its last element, so that a value is skipped in O(1).
//! An object's elements are key, value, key, value, ... with each key a string word.

use super::{ErrorKind, TheoryError};
use serde::de::{DeserializeSeed, MapAccess, SeqAccess, Visitor};
use serde_json::Number;
use std::fmt;

const NULL: u32 = 0;
const FALSE: u32 = 1;
const TRUE: u32 = 2;
const INT: u32 = 3;
const NUM: u32 = 4;
const STR: u32 = 5;
const ARR: u32 = 6;
const OBJ: u32 = 7;
const PAYLOAD_LIMIT: usize = 1 << 29;

/// A JSON document, stored compactly (see the module documentation).
#[derive(Debug, Default)]
pub struct Doc {
    tape: Vec<u32>,
    strs: String,
    ends: Vec<u32>,
    nums: Vec<Number>,
    /// The limits of the read that made it (the entries' readers look at them too).
    limits: super::ReadLimits,
}

/// A value of a [`Doc`] (cheap to copy).
#[derive(Clone, Copy)]
pub struct Json<'a> {
    doc: &'a Doc,
    pos: usize,
}

/// What a [`Json`] value is, to match on.
#[derive(Clone)]
pub enum JsonRef<'a> {
    /// `null`.
    Null,
    /// `true` or `false`.
    Bool(bool),
    /// A number.
    Number(Number),
    /// A string.
    String(&'a str),
    /// An array.
    Array(Array<'a>),
    /// An object.
    Object(Object<'a>),
}

/// An array of a [`Doc`].
#[derive(Clone, Copy)]
pub struct Array<'a> {
    doc: &'a Doc,
    pos: usize,
    len: usize,
}

/// An object of a [`Doc`] (its keys in file order).
#[derive(Clone, Copy)]
pub struct Object<'a> {
    doc: &'a Doc,
    pos: usize,
    len: usize,
}

impl Doc {
    /// The limits of the read that made this document ([`Doc::parse_with`]).
    pub fn limits(&self) -> &super::ReadLimits {
        &self.limits
    }

    /// The root value.
    pub fn root(&self) -> Json<'_> {
        Json { doc: self, pos: 0 }
    }

    fn str_at(&self, i: usize) -> &str {
        let start = if i == 0 { 0 } else { self.ends[i - 1] as usize };
        &self.strs[start..self.ends[i] as usize]
    }

    /// Reads `text` (`file` names it in errors). `root_keys`, when given, are the only keys
    /// allowed in a root object: another key is refused before its value is read. Errors:
    /// malformed JSON ([`ErrorKind::Syntax`], at `line L, column C`), a duplicate key or an
    /// unknown root key ([`ErrorKind::Content`], at its path), a document too large for the
    /// layout ([`ErrorKind::Io`]).
    pub fn parse(text: &str, root_keys: Option<&[&str]>) -> Result<Doc, TheoryError> {
        Doc::parse_with(text, root_keys, super::ReadLimits::unlimited())
    }

    /// [`Doc::parse`] within `limits`: its clock and stop flag are looked at every 1024 values
    /// (an [`ErrorKind::OutOfTime`] error saying how far it got), and the document keeps them
    /// for the readers of its entries ([`Doc::limits`]).
    pub fn parse_with(
        text: &str,
        root_keys: Option<&[&str]>,
        limits: super::ReadLimits,
    ) -> Result<Doc, TheoryError> {
        let mut b = Builder {
            doc: Doc {
                limits,
                ..Doc::default()
            },
            path: Vec::new(),
            err: None,
            root_keys,
            text: (text.as_ptr() as usize, text.len()),
            at: 0,
        };
        // Most files are mostly small values: reserve for about one word per three bytes.
        let _ = b.doc.tape.try_reserve(text.len() / 3);
        let mut de = serde_json::Deserializer::from_str(text);
        let r = Seed(&mut b).deserialize(&mut de).and_then(|()| de.end());
        if let Err(e) = r {
            return Err(b.err.take().unwrap_or_else(|| {
                TheoryError::of(
                    ErrorKind::Syntax,
                    "",
                    &format!("line {}, column {}", e.line(), e.column()),
                    format!("malformed JSON: {e}"),
                )
            }));
        }
        b.doc.tape.shrink_to_fit();
        Ok(b.doc)
    }
}

impl<'a> Json<'a> {
    /// The limits of the read of its document ([`Doc::limits`]).
    pub fn limits(&self) -> &'a super::ReadLimits {
        &self.doc.limits
    }

    fn word(&self) -> u32 {
        self.doc.tape[self.pos]
    }

    fn tag(&self) -> u32 {
        self.word() & 7
    }

    fn payload(&self) -> usize {
        (self.word() >> 3) as usize
    }

    /// The tape position just past this value.
    fn end(&self) -> usize {
        match self.tag() {
            ARR | OBJ => self.doc.tape[self.pos + 1] as usize,
            _ => self.pos + 1,
        }
    }

    /// What this value is.
    pub fn view(&self) -> JsonRef<'a> {
        match self.tag() {
            NULL => JsonRef::Null,
            FALSE => JsonRef::Bool(false),
            TRUE => JsonRef::Bool(true),
            INT => JsonRef::Number(Number::from(self.payload() as u64)),
            NUM => JsonRef::Number(self.doc.nums[self.payload()].clone()),
            STR => JsonRef::String(self.doc.str_at(self.payload())),
            ARR => JsonRef::Array(Array {
                doc: self.doc,
                pos: self.pos,
                len: self.payload(),
            }),
            _ => JsonRef::Object(Object {
                doc: self.doc,
                pos: self.pos,
                len: self.payload(),
            }),
        }
    }

    /// Whether it is `null`.
    pub fn is_null(&self) -> bool {
        self.tag() == NULL
    }

    /// Whether it is a number.
    pub fn is_number(&self) -> bool {
        matches!(self.tag(), INT | NUM)
    }

    /// It as a boolean, if it is one.
    pub fn as_bool(&self) -> Option<bool> {
        match self.tag() {
            FALSE => Some(false),
            TRUE => Some(true),
            _ => None,
        }
    }

    /// It as a non-negative integer that fits `u64`, if it is one.
    pub fn as_u64(&self) -> Option<u64> {
        match self.tag() {
            INT => Some(self.payload() as u64),
            NUM => self.doc.nums[self.payload()].as_u64(),
            _ => None,
        }
    }

    /// It as a string, if it is one.
    pub fn as_str(&self) -> Option<&'a str> {
        (self.tag() == STR).then(|| self.doc.str_at(self.payload()))
    }

    /// It as an array, if it is one.
    pub fn as_array(&self) -> Option<Array<'a>> {
        match self.view() {
            JsonRef::Array(a) => Some(a),
            _ => None,
        }
    }

    /// It as an object, if it is one.
    pub fn as_object(&self) -> Option<Object<'a>> {
        match self.view() {
            JsonRef::Object(o) => Some(o),
            _ => None,
        }
    }
}

/// The elements of an [`Array`].
pub struct Items<'a> {
    doc: &'a Doc,
    next: usize,
    left: usize,
}

impl<'a> Iterator for Items<'a> {
    type Item = Json<'a>;
    fn next(&mut self) -> Option<Json<'a>> {
        if self.left == 0 {
            return None;
        }
        self.left -= 1;
        let v = Json {
            doc: self.doc,
            pos: self.next,
        };
        self.next = v.end();
        Some(v)
    }
    fn size_hint(&self) -> (usize, Option<usize>) {
        (self.left, Some(self.left))
    }
}

impl ExactSizeIterator for Items<'_> {}

impl<'a> Array<'a> {
    /// The number of elements.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether it has no element.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The elements in order.
    pub fn iter(&self) -> Items<'a> {
        Items {
            doc: self.doc,
            next: self.pos + 2,
            left: self.len,
        }
    }

    /// The element `i` (O(i): the elements before it are skipped).
    pub fn get(&self, i: usize) -> Option<Json<'a>> {
        self.iter().nth(i)
    }
}

/// The entries of an [`Object`]: key and value.
pub struct Entries<'a> {
    doc: &'a Doc,
    next: usize,
    left: usize,
}

impl<'a> Iterator for Entries<'a> {
    type Item = (&'a str, Json<'a>);
    fn next(&mut self) -> Option<Self::Item> {
        if self.left == 0 {
            return None;
        }
        self.left -= 1;
        let key = Json {
            doc: self.doc,
            pos: self.next,
        };
        let value = Json {
            doc: self.doc,
            pos: self.next + 1,
        };
        self.next = value.end();
        Some((key.as_str().unwrap_or_default(), value))
    }
    fn size_hint(&self) -> (usize, Option<usize>) {
        (self.left, Some(self.left))
    }
}

impl ExactSizeIterator for Entries<'_> {}

impl<'a> Object<'a> {
    /// The number of keys.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether it has no key.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The keys and values in file order.
    pub fn iter(&self) -> Entries<'a> {
        Entries {
            doc: self.doc,
            next: self.pos + 2,
            left: self.len,
        }
    }

    /// The keys in file order.
    pub fn keys(&self) -> impl Iterator<Item = &'a str> {
        self.iter().map(|(k, _)| k)
    }

    /// The value at `key` (keys are unique: the reader refuses duplicates).
    pub fn get(&self, key: &str) -> Option<Json<'a>> {
        self.iter().find(|(k, _)| *k == key).map(|(_, v)| v)
    }

    /// Whether `key` is present.
    pub fn contains_key(&self, key: &str) -> bool {
        self.get(key).is_some()
    }
}

/// One step of the path of the value being read.
enum Seg {
    Key(usize),
    Index(usize),
}

struct Builder<'r> {
    doc: Doc,
    path: Vec<Seg>,
    err: Option<TheoryError>,
    root_keys: Option<&'r [&'r str]>,
    /// The text's address and length, and the offset of the last string seen in it: how far
    /// parsing got, for a read stopped by the deadline ([`Doc::parse_with`]).
    text: (usize, usize),
    at: usize,
}

impl Builder<'_> {
    fn here(&self) -> String {
        let mut s = String::new();
        for seg in &self.path {
            match seg {
                Seg::Key(k) => super::json::push_key(&mut s, self.doc.str_at(*k)),
                Seg::Index(i) => s.push_str(&format!("[{i}]")),
            }
        }
        s
    }

    fn fail<E: serde::de::Error>(&mut self, kind: ErrorKind, message: String) -> E {
        let at = self.here();
        let at = if at.is_empty() { "(root)".into() } else { at };
        self.err = Some(TheoryError::of(kind, "", &at, message));
        E::custom("refused")
    }

    fn too_large<E: serde::de::Error>(&mut self) -> E {
        self.fail(
            ErrorKind::Io,
            format!("more than {PAYLOAD_LIMIT} values in one array, object or file"),
        )
    }

    /// Notes where in the text a borrowed string lies (how far parsing got).
    fn seen(&mut self, s: &str) {
        let p = s.as_ptr() as usize;
        if p >= self.text.0 && p <= self.text.0 + self.text.1 {
            self.at = p - self.text.0;
        }
    }

    fn push<E: serde::de::Error>(&mut self, tag: u32, payload: usize) -> Result<(), E> {
        if payload >= PAYLOAD_LIMIT || self.doc.tape.len() >= u32::MAX as usize - 2 {
            return Err(self.too_large());
        }
        if self.doc.limits.step().is_multiple_of(1024) && {
            self.doc.limits.report(super::ReadReport::Parsed {
                done: self.at as u64,
                total: self.text.1 as u64,
            });
            self.doc.limits.expired()
        } {
            let m = format!(
                "parsed about {} of {} bytes",
                super::grouped(self.at as u64),
                super::grouped(self.text.1 as u64)
            );
            self.err = Some(TheoryError::of(ErrorKind::OutOfTime, "", "", m));
            return Err(E::custom("refused"));
        }
        self.doc.tape.push(tag | ((payload as u32) << 3));
        Ok(())
    }

    fn number<E: serde::de::Error>(&mut self, n: Number) -> Result<(), E> {
        let i = self.doc.nums.len();
        self.doc.nums.push(n);
        self.push(NUM, i)
    }

    fn string<E: serde::de::Error>(&mut self, s: &str) -> Result<usize, E> {
        let i = self.doc.ends.len();
        if i >= PAYLOAD_LIMIT || self.doc.strs.len() + s.len() > u32::MAX as usize {
            return Err(self.too_large());
        }
        self.doc.strs.push_str(s);
        self.doc.ends.push(self.doc.strs.len() as u32);
        Ok(i)
    }

    /// The first key of the object whose keys are `ids` given a second time, if any.
    fn duplicate(&self, ids: &mut [u32]) -> Option<usize> {
        ids.sort_by(|&a, &b| {
            self.doc
                .str_at(a as usize)
                .cmp(self.doc.str_at(b as usize))
                .then(a.cmp(&b))
        });
        ids.windows(2)
            .filter(|w| self.doc.str_at(w[0] as usize) == self.doc.str_at(w[1] as usize))
            .map(|w| w[1] as usize)
            .min()
    }
}

struct Seed<'b, 'r>(&'b mut Builder<'r>);

impl<'de> DeserializeSeed<'de> for Seed<'_, '_> {
    type Value = ();
    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_any(self)
    }
}

/// Reads an object key into the string buffer; its value is the key's string index.
struct KeySeed<'b, 'r>(&'b mut Builder<'r>);

impl<'de> DeserializeSeed<'de> for KeySeed<'_, '_> {
    type Value = usize;
    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<usize, D::Error> {
        d.deserialize_str(self)
    }
}

impl<'de> Visitor<'de> for KeySeed<'_, '_> {
    type Value = usize;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a key")
    }
    fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<usize, E> {
        self.0.string(v)
    }
    fn visit_borrowed_str<E: serde::de::Error>(self, v: &'de str) -> Result<usize, E> {
        self.0.seen(v);
        self.0.string(v)
    }
}

impl<'de> Visitor<'de> for Seed<'_, '_> {
    type Value = ();
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E: serde::de::Error>(self, v: bool) -> Result<(), E> {
        self.0.push(if v { TRUE } else { FALSE }, 0)
    }
    fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<(), E> {
        match usize::try_from(v) {
            Ok(x) if x < PAYLOAD_LIMIT => self.0.push(INT, x),
            _ => self.0.number(Number::from(v)),
        }
    }
    fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<(), E> {
        match u64::try_from(v) {
            Ok(u) => self.visit_u64(u),
            Err(_) => self.0.number(Number::from(v)),
        }
    }
    fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<(), E> {
        match Number::from_f64(v) {
            Some(n) => self.0.number(n),
            None => self.0.push(NULL, 0),
        }
    }
    fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<(), E> {
        let i = self.0.string(v)?;
        self.0.push(STR, i)
    }
    fn visit_borrowed_str<E: serde::de::Error>(self, v: &'de str) -> Result<(), E> {
        self.0.seen(v);
        self.visit_str(v)
    }
    fn visit_unit<E: serde::de::Error>(self) -> Result<(), E> {
        self.0.push(NULL, 0)
    }
    fn visit_none<E: serde::de::Error>(self) -> Result<(), E> {
        self.0.push(NULL, 0)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        let b = self.0;
        let at = b.doc.tape.len();
        b.push(ARR, 0)?;
        b.push(NULL, 0)?;
        let mut n = 0;
        b.path.push(Seg::Index(0));
        loop {
            if let Some(Seg::Index(i)) = b.path.last_mut() {
                *i = n;
            }
            if seq.next_element_seed(Seed(&mut *b))?.is_none() {
                break;
            }
            n += 1;
        }
        b.path.pop();
        if n >= PAYLOAD_LIMIT {
            return Err(b.too_large());
        }
        b.doc.tape[at] = ARR | ((n as u32) << 3);
        b.doc.tape[at + 1] = b.doc.tape.len() as u32;
        Ok(())
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
        let b = self.0;
        let at = b.doc.tape.len();
        let root = b.path.is_empty() && at == 0;
        b.push(OBJ, 0)?;
        b.push(NULL, 0)?;
        let mut keys: Vec<u32> = Vec::new();
        while let Some(k) = map.next_key_seed(KeySeed(&mut *b))? {
            b.path.push(Seg::Key(k));
            if let (true, Some(allowed)) = (root, b.root_keys) {
                let key = b.doc.str_at(k);
                if !allowed.contains(&key) {
                    let m = format!("unknown key {key:?} (allowed here: {})", allowed.join(", "));
                    return Err(b.fail(ErrorKind::Content, m));
                }
            }
            // Small objects: check at once, so that the error comes before the value is read.
            if keys.len() < 16 {
                let key = b.doc.str_at(k);
                if keys.iter().any(|&j| b.doc.str_at(j as usize) == key) {
                    let m = format!("duplicate key {key:?} (a key may appear once in an object)");
                    return Err(b.fail(ErrorKind::Content, m));
                }
            }
            b.push(STR, k)?;
            keys.push(k as u32);
            map.next_value_seed(Seed(&mut *b))?;
            b.path.pop();
        }
        if keys.len() > 16 {
            if let Some(k) = b.duplicate(&mut keys) {
                b.path.push(Seg::Key(k));
                let m = format!(
                    "duplicate key {:?} (a key may appear once in an object)",
                    b.doc.str_at(k)
                );
                return Err(b.fail(ErrorKind::Content, m));
            }
        }
        let n = keys.len();
        if n >= PAYLOAD_LIMIT {
            return Err(b.too_large());
        }
        b.doc.tape[at] = OBJ | ((n as u32) << 3);
        b.doc.tape[at + 1] = b.doc.tape.len() as u32;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_every_kind_of_value_and_skips_nested_ones() {
        let d = Doc::parse(
            r#"{"a": [1, -2, 3.5, 1e30, 600000000, "x\"y", null, true, false, {"b": []}], "c": {}}"#,
            None,
        )
        .unwrap();
        let o = d.root().as_object().unwrap();
        assert_eq!(o.keys().collect::<Vec<_>>(), ["a", "c"]);
        let a = o.get("a").unwrap().as_array().unwrap();
        assert_eq!(a.len(), 10);
        let v: Vec<String> = a
            .iter()
            .map(|x| match x.view() {
                JsonRef::Null => "null".into(),
                JsonRef::Bool(b) => b.to_string(),
                JsonRef::Number(n) => n.to_string(),
                JsonRef::String(s) => s.to_string(),
                JsonRef::Array(a) => format!("[{}]", a.len()),
                JsonRef::Object(o) => format!("{{{}}}", o.len()),
            })
            .collect();
        assert_eq!(
            v,
            [
                "1",
                "-2",
                "3.5",
                "1e+30",
                "600000000",
                "x\"y",
                "null",
                "true",
                "false",
                "{1}"
            ]
        );
        assert_eq!(a.get(4).unwrap().as_u64(), Some(600_000_000));
        assert!(o.get("c").unwrap().as_object().unwrap().is_empty());
    }

    #[test]
    fn duplicate_keys_are_refused_with_their_path() {
        let e = Doc::parse(r#"{"x": [{"A": 1, "A": 2}]}"#, None).unwrap_err();
        assert_eq!(
            (e.location.as_str(), e.kind),
            ("x[0].A", ErrorKind::Content)
        );
        assert!(e.message.contains("duplicate key \"A\""), "{e}");
        // a large object: found after the object is read, still the first repeated key
        let mut text = String::from("{");
        for i in 0..40 {
            text.push_str(&format!("\"k{i}\": {i}, "));
        }
        text.push_str("\"k7\": 0, \"k3\": 1}");
        let e = Doc::parse(&text, None).unwrap_err();
        assert_eq!(e.location, "k7", "{e}");
    }

    #[test]
    fn an_unknown_root_key_is_refused_before_its_value() {
        let e = Doc::parse(r#"{"entries": [], "bogus": [0, 0, "#, Some(&["entries"])).unwrap_err();
        assert_eq!(e.location, "bogus");
        assert!(e.message.starts_with("unknown key \"bogus\""), "{e}");
        let e = Doc::parse("[1, 2", None).unwrap_err();
        assert_eq!(e.kind, ErrorKind::Syntax);
    }
}
