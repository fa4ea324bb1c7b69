//! The certificate's JSON, stored compactly: a flat tape of 32-bit words.
//!
//! A generic tree (`serde_json::Value`) costs about 32 bytes per value plus a heap block per
//! string, so a certificate of small indices and short names took 12 to 17 times its size in
//! memory before the verifier could look at it. Here every value is one word of a tape (an
//! array or object: two), strings are kept in one shared buffer, and numbers that are not
//! small non-negative integers sit in a side table; the document takes about as much memory as
//! its text, or less.
//!
//! Layout: each word holds a 3-bit tag and a 29-bit payload. `null`, `false`, `true`: one word;
//! an integer `0..2^29`: one word (the payload); another number: one word (its index in the
//! side table); a string: one word (its index; its bytes are `ends[i-1]..ends[i]` of the
//! buffer); an array or object: a header word (the number of elements or keys) and a word
//! holding the tape position just past its last element, so that a value is skipped in O(1).
//! An object's elements are key, value, key, value, ... with each key a string word.
//!
//! Reading refuses a key given twice in one object (the error names the key and its path),
//! which a generic tree would keep silently. This module only stores text; it decides nothing.

use super::Malformed;
use serde::de::{DeserializeSeed, MapAccess, SeqAccess, Visitor};
use serde_json::Number;
use std::collections::hash_map::RandomState;
use std::fmt;
use std::hash::BuildHasher;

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
pub(crate) struct Doc {
    tape: Vec<u32>,
    strs: String,
    ends: Vec<u32>,
    nums: Vec<Number>,
}

/// A value of a [`Doc`] (cheap to copy).
#[derive(Clone, Copy)]
pub(crate) struct Json<'a> {
    doc: &'a Doc,
    pos: usize,
}

/// What a [`Json`] value is, to match on.
pub(crate) enum View<'a> {
    Null,
    Bool(bool),
    Number(Number),
    String(&'a str),
    Array(Array<'a>),
    Object(Object<'a>),
}

/// An array or an object of a [`Doc`]: `len` elements (or keys) from tape position `pos + 2`.
#[derive(Clone, Copy)]
pub(crate) struct Array<'a> {
    doc: &'a Doc,
    pos: usize,
    len: usize,
}

/// An object of a [`Doc`] (its keys in file order).
pub(crate) type Object<'a> = Array<'a>;

impl Doc {
    /// The root value.
    pub fn root(&self) -> Json<'_> {
        Json { doc: self, pos: 0 }
    }

    fn str_at(&self, i: usize) -> &str {
        let start = if i == 0 { 0 } else { self.ends[i - 1] as usize };
        &self.strs[start..self.ends[i] as usize]
    }

    /// Reads `text`. Errors: malformed JSON (at `line L, column C`), a duplicate key (at its
    /// path), a document too large for the layout (at the path being read).
    pub fn parse(text: &str) -> Result<Doc, Malformed> {
        // A predicate that never says stop never stops the reading.
        Doc::parse_until(text, &|| false).unwrap_or_else(|_| {
            Err(Malformed {
                at: "(root)".into(),
                message: "internal error: stopped without a stop predicate".into(),
            })
        })
    }

    /// [`Doc::parse`] that asks `stop` every 65,536 values read; `Err` with the number of
    /// values read when it says stop.
    pub fn parse_until(text: &str, stop: &dyn Fn() -> bool) -> Result<Result<Doc, Malformed>, u64> {
        let mut b = Builder {
            doc: Doc::default(),
            path: Vec::new(),
            err: None,
            hasher: RandomState::new(),
            stop,
            stopped: false,
        };
        // Most certificates are mostly small values: about one word per four bytes.
        let _ = b.doc.tape.try_reserve(text.len() / 4);
        let mut de = serde_json::Deserializer::from_str(text);
        let r = Seed(&mut b).deserialize(&mut de).and_then(|()| de.end());
        if let Err(e) = r {
            if b.stopped {
                return Err(b.doc.tape.len() as u64);
            }
            return Ok(Err(b.err.take().unwrap_or_else(|| Malformed {
                at: format!("line {}, column {}", e.line(), e.column()),
                message: format!("malformed JSON: {e}"),
            })));
        }
        b.doc.tape.shrink_to_fit();
        b.doc.strs.shrink_to_fit();
        b.doc.ends.shrink_to_fit();
        Ok(Ok(b.doc))
    }
}

impl<'a> Json<'a> {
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
    pub fn view(&self) -> View<'a> {
        let (doc, pos, len) = (self.doc, self.pos, self.payload());
        match self.tag() {
            NULL => View::Null,
            FALSE => View::Bool(false),
            TRUE => View::Bool(true),
            INT => View::Number(Number::from(len as u64)),
            NUM => View::Number(doc.nums[len].clone()),
            STR => View::String(doc.str_at(len)),
            ARR => View::Array(Array { doc, pos, len }),
            _ => View::Object(Array { doc, pos, len }),
        }
    }

    /// Whether it is `null`.
    pub fn is_null(&self) -> bool {
        self.tag() == NULL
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
            View::Array(a) => Some(a),
            _ => None,
        }
    }

    /// It as an object, if it is one.
    pub fn as_object(&self) -> Option<Object<'a>> {
        match self.view() {
            View::Object(o) => Some(o),
            _ => None,
        }
    }
}

/// The elements of an array, or the keys and values of an object (key, value, key, ...).
pub(crate) struct Items<'a> {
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
}

impl<'a> Array<'a> {
    /// The number of elements (of keys, for an object).
    pub fn len(&self) -> usize {
        self.len
    }

    /// The elements in order.
    pub fn iter(&self) -> Items<'a> {
        Items {
            doc: self.doc,
            next: self.pos + 2,
            left: self.len,
        }
    }

    /// The keys and values of an object, in file order.
    pub fn entries(&self) -> impl Iterator<Item = (&'a str, Json<'a>)> {
        let mut items = Items {
            doc: self.doc,
            next: self.pos + 2,
            left: 2 * self.len,
        };
        std::iter::from_fn(move || {
            let k = items.next()?;
            let v = items.next()?;
            Some((k.as_str().unwrap_or_default(), v))
        })
    }

    /// The value at `key` of an object (keys are unique: the reader refuses duplicates).
    pub fn get(&self, key: &str) -> Option<Json<'a>> {
        self.entries().find(|(k, _)| *k == key).map(|(_, v)| v)
    }
}

/// One step of the path of the value being read.
enum Seg {
    Key(usize),
    Index(usize),
}

struct Builder<'s> {
    doc: Doc,
    path: Vec<Seg>,
    err: Option<Malformed>,
    hasher: RandomState,
    /// Asked every 65,536 words of the tape; `stopped` once it said stop.
    stop: &'s dyn Fn() -> bool,
    stopped: bool,
}

impl Builder<'_> {
    fn here(&self) -> String {
        let mut s = String::new();
        for seg in &self.path {
            match seg {
                Seg::Key(k) => {
                    let after = !s.is_empty();
                    super::json::push_key(&mut s, after, self.doc.str_at(*k));
                }
                Seg::Index(i) => s.push_str(&format!("[{i}]")),
            }
        }
        if s.is_empty() {
            s.push_str("(root)");
        }
        s
    }

    fn fail<E: serde::de::Error>(&mut self, message: String) -> E {
        self.err = Some(Malformed {
            at: self.here(),
            message,
        });
        E::custom("refused")
    }

    fn too_large<E: serde::de::Error>(&mut self) -> E {
        self.fail(format!(
            "more than {PAYLOAD_LIMIT} values in one array, object or certificate"
        ))
    }

    fn push<E: serde::de::Error>(&mut self, tag: u32, payload: usize) -> Result<(), E> {
        if payload >= PAYLOAD_LIMIT || self.doc.tape.len() >= u32::MAX as usize - 2 {
            return Err(self.too_large());
        }
        self.doc.tape.push(tag | ((payload as u32) << 3));
        if self.doc.tape.len().is_multiple_of(1 << 16) && (self.stop)() {
            self.stopped = true;
            return Err(E::custom("stopped"));
        }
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

    /// Whether the key with string index `k` is among the keys of one object read so far
    /// (`keys`), adding it if not. Up to 16 keys are compared in turn; a larger object keeps an
    /// open-addressing table of string indices (`table`, `u32::MAX` for an empty slot).
    fn seen(&self, keys: &mut Vec<u32>, table: &mut Vec<u32>, k: usize) -> bool {
        let key = self.doc.str_at(k);
        if table.is_empty() {
            if keys.iter().any(|&j| self.doc.str_at(j as usize) == key) {
                return true;
            }
            keys.push(k as u32);
            if keys.len() > 16 {
                *table = vec![u32::MAX; 64];
                for &j in keys.iter() {
                    self.place(table, j);
                }
            }
            return false;
        }
        let mask = table.len() - 1;
        let mut i = self.hash(key) & mask;
        while table[i] != u32::MAX {
            if self.doc.str_at(table[i] as usize) == key {
                return true;
            }
            i = (i + 1) & mask;
        }
        keys.push(k as u32);
        if 2 * keys.len() > table.len() {
            *table = vec![u32::MAX; 2 * table.len()];
            for &j in keys.iter() {
                self.place(table, j);
            }
        } else {
            table[i] = k as u32;
        }
        false
    }

    /// A hash of a key, keyed at random per document (a crafted file cannot make every key
    /// of an object collide).
    fn hash(&self, s: &str) -> usize {
        self.hasher.hash_one(s) as usize
    }

    /// Puts the string index `j` in the first free slot of its probe sequence.
    fn place(&self, table: &mut [u32], j: u32) {
        let mask = table.len() - 1;
        let mut i = self.hash(self.doc.str_at(j as usize)) & mask;
        while table[i] != u32::MAX {
            i = (i + 1) & mask;
        }
        table[i] = j;
    }
}

struct Seed<'b, 's>(&'b mut Builder<'s>);

impl<'de> DeserializeSeed<'de> for Seed<'_, '_> {
    type Value = ();
    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_any(self)
    }
}

/// Reads an object key into the string buffer; its value is the key's string index.
struct KeySeed<'b, 's>(&'b mut Builder<'s>);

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
        b.push(OBJ, 0)?;
        b.push(NULL, 0)?;
        let (mut keys, mut table) = (Vec::new(), Vec::new());
        while let Some(k) = map.next_key_seed(KeySeed(&mut *b))? {
            b.path.push(Seg::Key(k));
            // Checked before the value is read, so that the error names the first repeat.
            if b.seen(&mut keys, &mut table, k) {
                let m = format!(
                    "duplicate key {:?} (a key may appear once in an object)",
                    b.doc.str_at(k)
                );
                return Err(b.fail(m));
            }
            b.push(STR, k)?;
            map.next_value_seed(Seed(&mut *b))?;
            b.path.pop();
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
