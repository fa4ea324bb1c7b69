//! The one JSON reader of catcheck: the certificate verifier ([`crate::certificate`]) and the
//! library's theory reader both read their untrusted text with it.
//!
//! A generic tree (`serde_json::Value`) costs about 32 bytes per value plus a heap block per
//! string, so a file of small values (`[0,0,0,...]`, two bytes each) took 12 to 17 times its
//! size in memory before a reader could look at it. A [`Doc`] stores every value as one word of
//! a tape (an array or object: two), strings in one shared buffer, and numbers that are not
//! small non-negative integers in a side table; the document takes about as much memory as its
//! text, or less.
//!
//! Reading refuses, as it reads, what a generic tree would silently accept or read in full
//! first:
//! - a key given twice in one object (a generic tree keeps the last): the error names the key
//!   and its path, and comes at the first repeat, before its value is read;
//! - with [`ParseOptions::root_keys`], a key of the root object outside the allowed ones:
//!   refused before its value is read;
//! - more than 2^29 values in one array or object, or a tape or string buffer beyond 32-bit
//!   offsets ([`ErrorKind::TooLarge`]).
//!
//! Stop and progress are an explicit [`ReadHook`]: every 1024 values the parser tells it how
//! many bytes of the text it has got through ([`ReadHook::parsed`]) and asks whether to stop
//! ([`ReadHook::expired`]); [`NoHook`] never stops. The reader keeps no state of its own between
//! calls (no thread-local, no clock).
//!
//! Layout: each word holds a 3-bit tag and a 29-bit payload. `null`, `false`, `true`: one word;
//! an integer `0..2^29`: one word (the payload); another number: one word (its index in the
//! side table); a string: one word (its index; its bytes are `ends[i-1]..ends[i]` of the
//! buffer); an array or object: a header word (the number of elements or keys) and a word
//! holding the tape position just past its last element, so that a value is skipped in O(1).
//! An object's elements are key, value, key, value, ... with each key a string word.
//!
//! On the tape sits the one typed walker of both readers ([`walk::Node`]): a value with its
//! JSON path, whose accessors fail with one plain [`walk::WalkError`] (path, what was
//! expected, what was found). The verifier and the theory reader each turn that error into
//! their own (`CertError`, the library's `TheoryError`) in one `From` impl, so a message of
//! either reader is made here once; a node carries a per-read context the walker only copies
//! (nothing for the verifier, the read's limits for the theory reader), so the library's stop
//! and progress need no hook in the walker.
//!
//! This module only stores text and names places in it; it decides nothing.

pub mod walk;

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

/// The parser asks its hook every this many values.
pub const HOOK_EVERY: usize = 1024;

/// A JSON document, stored compactly (see the module documentation).
#[derive(Debug, Default)]
pub struct Doc {
    tape: Vec<u32>,
    strs: String,
    ends: Vec<u32>,
    nums: Vec<Number>,
}

/// A value of a [`Doc`] (cheap to copy).
#[derive(Clone, Copy)]
pub struct Json<'a> {
    doc: &'a Doc,
    pos: usize,
}

/// What a [`Json`] value is, to match on.
#[derive(Clone)]
pub enum View<'a> {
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

/// An array of a [`Doc`]: `len` elements from tape position `pos + 2`.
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

/// Stop and progress while a text is parsed ([`Doc::parse`]): asked every [`HOOK_EVERY`]
/// values.
pub trait ReadHook {
    /// Whether to stop now (the parse ends with [`ErrorKind::Stopped`]).
    fn expired(&mut self) -> bool;
    /// About `done` bytes of the `total` of the text are parsed (told just before
    /// [`ReadHook::expired`] is asked).
    fn parsed(&mut self, done: u64, total: u64);
}

/// The hook that never stops and tells nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoHook;

impl ReadHook for NoHook {
    fn expired(&mut self) -> bool {
        false
    }
    fn parsed(&mut self, _done: u64, _total: u64) {}
}

/// How a text is read ([`Doc::parse`]).
#[derive(Debug, Clone, Copy)]
pub struct ParseOptions<'r> {
    /// The only keys allowed in a root object, if given: another is refused before its value
    /// is read.
    pub root_keys: Option<&'r [&'r str]>,
    /// What the text is, in the message of a document too large for the layout ("file",
    /// "certificate").
    pub what: &'r str,
    /// The tape is reserved at one word per this many bytes of text before parsing.
    pub bytes_per_word: usize,
}

impl Default for ParseOptions<'_> {
    fn default() -> Self {
        ParseOptions {
            root_keys: None,
            what: "document",
            bytes_per_word: 4,
        }
    }
}

/// What kind of error a [`JsonError`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// The text is not JSON (`at` is `line L, column C`).
    Syntax,
    /// A duplicate key, or a root key outside [`ParseOptions::root_keys`] (`at` is its path).
    Content,
    /// Too many values for the layout (`at` is the path being read).
    TooLarge,
    /// The hook said stop (`at` is empty; [`JsonError::values`] says how far it got).
    Stopped,
}

/// Why [`Doc::parse`] did not read a text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct JsonError {
    /// What kind of error.
    pub kind: ErrorKind,
    /// The JSON path (`(root)` for the document itself), or `line L, column C`.
    pub at: String,
    /// What was wrong.
    pub message: String,
    /// The number of values (tape words) read when it stopped.
    pub values: u64,
}

impl Doc {
    /// The root value.
    #[inline]
    pub fn root(&self) -> Json<'_> {
        Json { doc: self, pos: 0 }
    }

    #[inline]
    fn str_at(&self, i: usize) -> &str {
        let start = if i == 0 { 0 } else { self.ends[i - 1] as usize };
        &self.strs[start..self.ends[i] as usize]
    }

    /// Reads `text` as `opts` say, asking `hook` every [`HOOK_EVERY`] values. Errors: malformed
    /// JSON ([`ErrorKind::Syntax`]), a duplicate key or an unknown root key
    /// ([`ErrorKind::Content`]), a document too large for the layout ([`ErrorKind::TooLarge`]),
    /// the hook said stop ([`ErrorKind::Stopped`]).
    pub fn parse(
        text: &str,
        opts: &ParseOptions<'_>,
        hook: &mut dyn ReadHook,
    ) -> Result<Doc, JsonError> {
        let mut b = Builder {
            doc: Doc::default(),
            path: Vec::new(),
            err: None,
            opts,
            hasher: RandomState::new(),
            hook,
            text: (text.as_ptr() as usize, text.len()),
            at: 0,
        };
        let _ = b
            .doc
            .tape
            .try_reserve(text.len() / opts.bytes_per_word.max(1));
        let mut de = serde_json::Deserializer::from_str(text);
        let r = Seed(&mut b).deserialize(&mut de).and_then(|()| de.end());
        if let Err(e) = r {
            return Err(b.err.take().unwrap_or_else(|| JsonError {
                kind: ErrorKind::Syntax,
                at: format!("line {}, column {}", e.line(), e.column()),
                message: format!("malformed JSON: {e}"),
                values: b.doc.tape.len() as u64,
            }));
        }
        b.doc.tape.shrink_to_fit();
        b.doc.strs.shrink_to_fit();
        b.doc.ends.shrink_to_fit();
        Ok(b.doc)
    }
}

impl<'a> Json<'a> {
    #[inline]
    fn word(&self) -> u32 {
        self.doc.tape[self.pos]
    }

    #[inline]
    fn tag(&self) -> u32 {
        self.word() & 7
    }

    #[inline]
    fn payload(&self) -> usize {
        (self.word() >> 3) as usize
    }

    /// The tape position just past this value.
    #[inline]
    fn end(&self) -> usize {
        match self.tag() {
            ARR | OBJ => self.doc.tape[self.pos + 1] as usize,
            _ => self.pos + 1,
        }
    }

    /// What this value is.
    #[inline]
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
            _ => View::Object(Object { doc, pos, len }),
        }
    }

    /// Whether it is `null`.
    #[inline]
    pub fn is_null(&self) -> bool {
        self.tag() == NULL
    }

    /// Whether it is a number.
    #[inline]
    pub fn is_number(&self) -> bool {
        matches!(self.tag(), INT | NUM)
    }

    /// It as a boolean, if it is one.
    #[inline]
    pub fn as_bool(&self) -> Option<bool> {
        match self.tag() {
            FALSE => Some(false),
            TRUE => Some(true),
            _ => None,
        }
    }

    /// It as a non-negative integer that fits `u64`, if it is one.
    #[inline]
    pub fn as_u64(&self) -> Option<u64> {
        match self.tag() {
            INT => Some(self.payload() as u64),
            NUM => self.doc.nums[self.payload()].as_u64(),
            _ => None,
        }
    }

    /// It as a string, if it is one.
    #[inline]
    pub fn as_str(&self) -> Option<&'a str> {
        (self.tag() == STR).then(|| self.doc.str_at(self.payload()))
    }

    /// It as an array, if it is one.
    #[inline]
    pub fn as_array(&self) -> Option<Array<'a>> {
        match self.view() {
            View::Array(a) => Some(a),
            _ => None,
        }
    }

    /// It as an object, if it is one.
    #[inline]
    pub fn as_object(&self) -> Option<Object<'a>> {
        match self.view() {
            View::Object(o) => Some(o),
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
    #[inline]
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
    #[inline]
    fn size_hint(&self) -> (usize, Option<usize>) {
        (self.left, Some(self.left))
    }
}

impl ExactSizeIterator for Items<'_> {}

impl<'a> Array<'a> {
    /// The number of elements.
    #[inline]
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether it has no element.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The elements in order.
    #[inline]
    pub fn iter(&self) -> Items<'a> {
        Items {
            doc: self.doc,
            next: self.pos + 2,
            left: self.len,
        }
    }

    /// The element `i` (O(i): the elements before it are skipped).
    #[inline]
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
    #[inline]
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
    #[inline]
    fn size_hint(&self) -> (usize, Option<usize>) {
        (self.left, Some(self.left))
    }
}

impl ExactSizeIterator for Entries<'_> {}

impl<'a> Object<'a> {
    /// The number of keys.
    #[inline]
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether it has no key.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The keys and values in file order.
    #[inline]
    pub fn iter(&self) -> Entries<'a> {
        Entries {
            doc: self.doc,
            next: self.pos + 2,
            left: self.len,
        }
    }

    /// The keys in file order.
    #[inline]
    pub fn keys(&self) -> impl Iterator<Item = &'a str> {
        self.iter().map(|(k, _)| k)
    }

    /// The value at `key` (keys are unique: the reader refuses duplicates).
    #[inline]
    pub fn get(&self, key: &str) -> Option<Json<'a>> {
        self.iter().find(|(k, _)| *k == key).map(|(_, v)| v)
    }

    /// Whether `key` is present.
    #[inline]
    pub fn contains_key(&self, key: &str) -> bool {
        self.get(key).is_some()
    }
}

/// Appends one key to a path being written: `.key` after something (`key` first) for a key of
/// letters, digits and `_`; otherwise `["key"]` quoted, so that an empty key, or one with a dot
/// or a space, still names one place (`[""]`, `entries[0].objects["a.b"]`).
pub fn push_key(s: &mut String, key: &str) {
    let plain = !key.is_empty() && key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if plain {
        if !s.is_empty() {
            s.push('.');
        }
        s.push_str(key);
    } else {
        s.push_str(&format!("[{key:?}]"));
    }
}

/// What a JSON value is, in words ("the string \"a\"", "the number -1", ...).
pub fn describe(v: Json<'_>) -> String {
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

/// One step of the path of the value being read.
enum Seg {
    Key(usize),
    Index(usize),
}

struct Builder<'r, 'h> {
    doc: Doc,
    path: Vec<Seg>,
    err: Option<JsonError>,
    opts: &'r ParseOptions<'r>,
    hasher: RandomState,
    hook: &'h mut dyn ReadHook,
    /// The text's address and length, and the offset of the last string seen in it: how far
    /// parsing got, for the hook.
    text: (usize, usize),
    at: usize,
}

impl Builder<'_, '_> {
    fn here(&self) -> String {
        let mut s = String::new();
        for seg in &self.path {
            match seg {
                Seg::Key(k) => push_key(&mut s, self.doc.str_at(*k)),
                Seg::Index(i) => s.push_str(&format!("[{i}]")),
            }
        }
        if s.is_empty() {
            s.push_str("(root)");
        }
        s
    }

    fn fail<E: serde::de::Error>(&mut self, kind: ErrorKind, message: String) -> E {
        self.err = Some(JsonError {
            kind,
            at: self.here(),
            message,
            values: self.doc.tape.len() as u64,
        });
        E::custom("refused")
    }

    fn too_large<E: serde::de::Error>(&mut self) -> E {
        let m = format!(
            "more than {PAYLOAD_LIMIT} values in one array, object or {}",
            self.opts.what
        );
        self.fail(ErrorKind::TooLarge, m)
    }

    /// Notes where in the text a borrowed string lies (how far parsing got).
    fn seen_at(&mut self, s: &str) {
        let p = s.as_ptr() as usize;
        if p >= self.text.0 && p <= self.text.0 + self.text.1 {
            self.at = p - self.text.0;
        }
    }

    fn push<E: serde::de::Error>(&mut self, tag: u32, payload: usize) -> Result<(), E> {
        if payload >= PAYLOAD_LIMIT || self.doc.tape.len() >= u32::MAX as usize - 2 {
            return Err(self.too_large());
        }
        self.doc.tape.push(tag | ((payload as u32) << 3));
        if self.doc.tape.len().is_multiple_of(HOOK_EVERY) {
            self.hook.parsed(self.at as u64, self.text.1 as u64);
            if self.hook.expired() {
                self.err = Some(JsonError {
                    kind: ErrorKind::Stopped,
                    at: String::new(),
                    message: format!(
                        "parsed about {} of {} bytes",
                        crate::axioms::grouped(self.at as u64),
                        crate::axioms::grouped(self.text.1 as u64)
                    ),
                    values: self.doc.tape.len() as u64,
                });
                return Err(E::custom("stopped"));
            }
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

struct Seed<'b, 'r, 'h>(&'b mut Builder<'r, 'h>);

impl<'de> DeserializeSeed<'de> for Seed<'_, '_, '_> {
    type Value = ();
    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_any(self)
    }
}

/// Reads an object key into the string buffer; its value is the key's string index.
struct KeySeed<'b, 'r, 'h>(&'b mut Builder<'r, 'h>);

impl<'de> DeserializeSeed<'de> for KeySeed<'_, '_, '_> {
    type Value = usize;
    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<usize, D::Error> {
        d.deserialize_str(self)
    }
}

impl<'de> Visitor<'de> for KeySeed<'_, '_, '_> {
    type Value = usize;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a key")
    }
    fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<usize, E> {
        self.0.string(v)
    }
    fn visit_borrowed_str<E: serde::de::Error>(self, v: &'de str) -> Result<usize, E> {
        self.0.seen_at(v);
        self.0.string(v)
    }
}

impl<'de> Visitor<'de> for Seed<'_, '_, '_> {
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
        self.0.seen_at(v);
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
        let (mut keys, mut table) = (Vec::new(), Vec::new());
        while let Some(k) = map.next_key_seed(KeySeed(&mut *b))? {
            b.path.push(Seg::Key(k));
            if let (true, Some(allowed)) = (root, b.opts.root_keys) {
                let key = b.doc.str_at(k);
                if !allowed.contains(&key) {
                    let m = format!("unknown key {key:?} (allowed here: {})", allowed.join(", "));
                    return Err(b.fail(ErrorKind::Content, m));
                }
            }
            // Checked before the value is read, so that the error names the first repeat.
            if b.seen(&mut keys, &mut table, k) {
                let m = format!(
                    "duplicate key {:?} (a key may appear once in an object)",
                    b.doc.str_at(k)
                );
                return Err(b.fail(ErrorKind::Content, m));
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

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str, root_keys: Option<&[&str]>) -> Result<Doc, JsonError> {
        let opts = ParseOptions {
            root_keys,
            ..ParseOptions::default()
        };
        Doc::parse(text, &opts, &mut NoHook)
    }

    #[test]
    fn reads_every_kind_of_value_and_skips_nested_ones() {
        let d = parse(
            r#"{"a": [1, -2, 3.5, 1e30, 600000000, "x\"y", null, true, false, {"b": []}], "c": {}}"#,
            None,
        )
        .unwrap();
        let o = d.root().as_object().unwrap();
        assert_eq!(o.keys().collect::<Vec<_>>(), ["a", "c"]);
        let a = o.get("a").unwrap().as_array().unwrap();
        let v: Vec<String> = a
            .iter()
            .map(|x| match x.view() {
                View::String(s) => s.to_string(),
                View::Number(n) => n.to_string(),
                _ => describe(x),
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
                "the boolean true",
                "the boolean false",
                "an object with 1 keys"
            ]
        );
        assert_eq!(a.get(4).unwrap().as_u64(), Some(600_000_000));
        assert!(o.get("c").unwrap().as_object().unwrap().is_empty());
    }

    #[test]
    fn duplicate_keys_are_refused_at_their_first_repeat() {
        let e = parse(r#"{"x": [{"A": 1, "A": 2}]}"#, None).unwrap_err();
        assert_eq!((e.at.as_str(), e.kind), ("x[0].A", ErrorKind::Content));
        assert!(e.message.contains("duplicate key \"A\""), "{e:?}");
        // a large object (a hashed table of keys): the first repeat, before anything after it
        let mut text = String::from("{");
        for i in 0..40 {
            text.push_str(&format!("\"k{i}\": {i}, "));
        }
        text.push_str("\"k7\": 0, \"k3\": 1, \"bad\": [");
        let e = parse(&text, None).unwrap_err();
        assert_eq!((e.at.as_str(), e.kind), ("k7", ErrorKind::Content), "{e:?}");
    }

    #[test]
    fn an_unknown_root_key_is_refused_before_its_value() {
        let e = parse(r#"{"entries": [], "bogus": [0, 0, "#, Some(&["entries"])).unwrap_err();
        assert_eq!(e.at, "bogus");
        assert!(e.message.starts_with("unknown key \"bogus\""), "{e:?}");
        let e = parse("[1, 2", None).unwrap_err();
        assert_eq!(e.kind, ErrorKind::Syntax);
    }

    /// Stops at the `n`th time it is asked; counts what it was told.
    struct StopAt(u64, u64);

    impl ReadHook for StopAt {
        fn expired(&mut self) -> bool {
            self.0 -= 1;
            self.0 == 0
        }
        fn parsed(&mut self, done: u64, total: u64) {
            assert!(done <= total);
            self.1 += 1;
        }
    }

    #[test]
    fn the_hook_is_asked_every_1024_values_and_stops_the_parse() {
        let text = format!("[{}\"x\"]", "\"a\", ".repeat(5000));
        let mut hook = StopAt(3, 0);
        let e = Doc::parse(&text, &ParseOptions::default(), &mut hook).unwrap_err();
        assert_eq!(
            (e.kind, e.values, hook.1),
            (ErrorKind::Stopped, 3 * 1024, 3)
        );
        assert!(e.message.starts_with("parsed about "), "{e:?}");
        let mut hook = StopAt(100, 0);
        assert!(Doc::parse(&text, &ParseOptions::default(), &mut hook).is_ok());
        assert_eq!(hook.1, 4);
    }
}
