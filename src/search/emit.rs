//! Writing categories and functors as theory-file entries (docs/theory-format.md), so that
//! whatever catcheck computes (a skeleton, a functor category) can be read back by every
//! command.
//!
//! # Design
//!
//! Entries are typed structs ([`CategoryEntry`], [`ThinEntry`], [`FunctorEntry`],
//! [`TheoryFile`]) serialised with serde; their fields are declared in the order of their JSON
//! keys (alphabetical, as `serde_json` writes an object), so the files are the same bytes as
//! those of earlier versions. Writing needs no axiom check: any table can be written (the reader
//! checks what it reads).
//!
//! Names: the category's own names when they are present and unique, otherwise `o0, o1, ...`
//! for objects and `a0, a1, ...` for arrows. Every arrow is listed (identities included, named
//! under `"identities"`), and composites with an identity are left out (the reader fills
//! them in); every other composable pair is one `[g, f, g∘f]` triple.

use crate::core::{ArrowId, FiniteCategory, Functor, Preorder};
use serde::Serialize;
use serde_json::Value;
use std::collections::BTreeMap;
use std::io::{self, Write};

fn unique(names: Option<&[String]>, n: usize, prefix: &str) -> Vec<String> {
    if let Some(v) = names {
        let mut s: Vec<&String> = v.iter().collect();
        s.sort();
        s.dedup();
        if v.len() == n && s.len() == n {
            return v.to_vec();
        }
    }
    (0..n).map(|i| format!("{prefix}{i}")).collect()
}

fn owned(n: Option<&crate::core::explicit::Names>) -> Option<Vec<String>> {
    n.map(|n| n.iter().map(String::from).collect())
}

/// The object and arrow names used when `c` is emitted.
pub fn names(c: &FiniteCategory) -> (Vec<String>, Vec<String>) {
    (
        unique(owned(c.object_names()).as_deref(), c.n_objects(), "o"),
        unique(owned(c.arrow_names()).as_deref(), c.n_arrows(), "a"),
    )
}

/// The object names used when `p` is emitted.
pub fn thin_names(p: &Preorder) -> Vec<String> {
    unique(owned(p.names()).as_deref(), p.n_objects(), "o")
}

/// A `"kind": "category"` entry.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct CategoryEntry {
    /// Every arrow as `[name, domain, codomain]`.
    pub arrows: Vec<(String, String, String)>,
    /// Every composite of two non-identity arrows as `[g, f, g∘f]`.
    pub composition: Vec<(String, String, String)>,
    /// The identity of each object.
    pub identities: BTreeMap<String, String>,
    kind: &'static str,
    /// The entry's name.
    pub name: String,
    /// The objects.
    pub objects: Vec<String>,
}

impl CategoryEntry {
    /// `c` as an entry named `name`.
    pub fn new(name: &str, c: &FiniteCategory) -> Self {
        let (on, an) = names(c);
        let arrows = c
            .arrows()
            .map(|a| {
                (
                    an[a.index()].clone(),
                    on[c.dom(a).index()].clone(),
                    on[c.cod(a).index()].clone(),
                )
            })
            .collect();
        let identities = c
            .objects()
            .map(|x| (on[x.index()].clone(), an[c.identity(x).index()].clone()))
            .collect();
        let is_id = |a: ArrowId| c.identity(c.dom(a)) == a;
        let mut composition = Vec::new();
        for g in c.arrows().filter(|&g| !is_id(g)) {
            for (f, h) in c.row(g) {
                if let (false, Some(h)) = (is_id(f), h) {
                    composition.push((
                        an[g.index()].clone(),
                        an[f.index()].clone(),
                        an[h.index()].clone(),
                    ));
                }
            }
        }
        CategoryEntry {
            arrows,
            composition,
            identities,
            kind: "category",
            name: name.to_string(),
            objects: on,
        }
    }
}

/// A `"kind": "thin"` entry (the generating relation of a preorder).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct ThinEntry {
    kind: &'static str,
    /// The entry's name.
    pub name: String,
    /// The objects.
    pub objects: Vec<String>,
    /// The generating relation, pairs `[x, y]` for `x ≤ y`.
    pub relation: Vec<(String, String)>,
}

impl ThinEntry {
    /// `p` as an entry named `name`.
    pub fn new(name: &str, p: &Preorder) -> Self {
        let on = thin_names(p);
        let relation = p
            .generating_edges()
            .iter()
            .map(|&(a, b)| (on[a.index()].clone(), on[b.index()].clone()))
            .collect();
        ThinEntry {
            kind: "thin",
            name: name.to_string(),
            objects: on,
            relation,
        }
    }
}

/// A `"kind": "functor"` entry between two entries.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct FunctorEntry {
    /// The image of each arrow, by name.
    pub arrows: BTreeMap<String, String>,
    kind: &'static str,
    /// The entry's name.
    pub name: String,
    /// The image of each object, by name.
    pub objects: BTreeMap<String, String>,
    /// The source entry's name.
    pub source: String,
    /// The target entry's name.
    pub target: String,
}

impl FunctorEntry {
    /// `f: c → d` as an entry named `name` between entries named `source.0` and `target.0`.
    pub fn new(
        name: &str,
        source: (&str, &FiniteCategory),
        target: (&str, &FiniteCategory),
        f: &Functor,
    ) -> Self {
        let map = functor_map(source.1, target.1, f);
        FunctorEntry {
            arrows: map.arrows,
            kind: "functor",
            name: name.to_string(),
            objects: map.objects,
            source: source.0.to_string(),
            target: target.0.to_string(),
        }
    }
}

/// A functor between explicit categories by names (`{"arrows": .., "objects": ..}`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct NamedFunctor {
    /// The image of each arrow.
    pub arrows: BTreeMap<String, String>,
    /// The image of each object.
    pub objects: BTreeMap<String, String>,
}

/// `f: c → d` by the names used when `c` and `d` are emitted.
pub fn functor_map(c: &FiniteCategory, d: &FiniteCategory, f: &Functor) -> NamedFunctor {
    let (so, sa) = names(c);
    let (to, ta) = names(d);
    NamedFunctor {
        objects: f
            .objects
            .iter()
            .enumerate()
            .map(|(x, y)| (so[x].clone(), to[y.index()].clone()))
            .collect(),
        arrows: f
            .arrows
            .iter()
            .enumerate()
            .map(|(a, b)| (sa[a].clone(), ta[b.index()].clone()))
            .collect(),
    }
}

/// An entry of a theory file written by catcheck.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[serde(untagged)]
pub enum Entry {
    /// An explicit category.
    Category(CategoryEntry),
    /// A thin category.
    Thin(ThinEntry),
    /// A functor.
    Functor(FunctorEntry),
}

/// A theory file (`{"catcheck": 1, "description": .., "entries": [..]}`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct TheoryFile {
    catcheck: u32,
    /// What the file holds.
    pub description: String,
    /// The entries.
    pub entries: Vec<Entry>,
}

impl TheoryFile {
    /// A theory file holding `entries`.
    pub fn new(description: &str, entries: Vec<Entry>) -> Self {
        TheoryFile {
            catcheck: 1,
            description: description.to_string(),
            entries,
        }
    }
}

fn value(v: impl Serialize) -> Value {
    serde_json::to_value(v).expect("entries have string keys")
}

/// `c` as a `"kind": "category"` entry, as JSON ([`CategoryEntry`]).
pub(crate) fn category_entry(name: &str, c: &FiniteCategory) -> Value {
    value(CategoryEntry::new(name, c))
}

/// `p` as a `"kind": "thin"` entry, as JSON ([`ThinEntry`]).
pub(crate) fn thin_entry(name: &str, p: &Preorder) -> Value {
    value(ThinEntry::new(name, p))
}

// ------------------------------------------------------------------ streamed writing
//
// The writers below write the same bytes as `serde_json::to_writer` of the entries above (the
// keys of each object in alphabetical order, maps by their keys' byte order), without building
// the entries or a `serde_json::Value` first: the names are made once per category and every
// pair, triple and map is written as it is walked. A witness of a million objects is written in
// the memory of its names.

/// Writes `s` as a JSON string.
pub(crate) fn write_str(w: &mut dyn Write, s: &str) -> io::Result<()> {
    serde_json::to_writer(&mut *w, s).map_err(io::Error::from)
}

/// Writes `[s0,s1,...]`.
fn write_strs<'a>(w: &mut dyn Write, items: impl Iterator<Item = &'a str>) -> io::Result<()> {
    w.write_all(b"[")?;
    for (i, s) in items.enumerate() {
        if i > 0 {
            w.write_all(b",")?;
        }
        write_str(w, s)?;
    }
    w.write_all(b"]")
}

/// Writes `[[a,b,..],[..],..]` (tuples of strings).
fn write_tuples<'a, const K: usize>(
    w: &mut dyn Write,
    items: impl Iterator<Item = [&'a str; K]>,
) -> io::Result<()> {
    w.write_all(b"[")?;
    for (i, t) in items.enumerate() {
        if i > 0 {
            w.write_all(b",")?;
        }
        write_strs(w, t.into_iter())?;
    }
    w.write_all(b"]")
}

/// Writes the map `keys[i] ↦ value(i)` for `i < keys.len()`, in the byte order of the keys
/// (as a `BTreeMap<String, String>` is written).
fn write_map<'a>(
    w: &mut dyn Write,
    keys: &'a [String],
    value: impl Fn(usize) -> &'a str,
) -> io::Result<()> {
    let mut order: Vec<u32> = (0..keys.len() as u32).collect();
    order.sort_unstable_by(|&x, &y| keys[x as usize].cmp(&keys[y as usize]));
    w.write_all(b"{")?;
    for (i, &x) in order.iter().enumerate() {
        if i > 0 {
            w.write_all(b",")?;
        }
        write_str(w, &keys[x as usize])?;
        w.write_all(b":")?;
        write_str(w, value(x as usize))?;
    }
    w.write_all(b"}")
}

/// The names of an explicit category as its entry writes them ([`names`]), made once.
#[derive(Debug, Clone)]
pub struct EntryNames {
    /// The object names.
    pub objects: Vec<String>,
    /// The arrow names.
    pub arrows: Vec<String>,
}

impl EntryNames {
    /// The names of `c` ([`names`]).
    pub fn of(c: &FiniteCategory) -> EntryNames {
        let (objects, arrows) = names(c);
        EntryNames { objects, arrows }
    }

    /// The names of `p` ([`thin_names`]; no arrows).
    pub fn thin(p: &Preorder) -> EntryNames {
        EntryNames {
            objects: thin_names(p),
            arrows: Vec::new(),
        }
    }
}

/// Writes `c` as the entry named `name` ([`CategoryEntry`]), by the names `n` (those of
/// [`EntryNames::of`]`(c)`).
pub fn write_category_entry(
    w: &mut dyn Write,
    name: &str,
    c: &FiniteCategory,
    n: &EntryNames,
) -> io::Result<()> {
    let (on, an) = (&n.objects, &n.arrows);
    w.write_all(b"{\"arrows\":")?;
    write_tuples(
        w,
        c.arrows().map(|a| {
            [
                an[a.index()].as_str(),
                on[c.dom(a).index()].as_str(),
                on[c.cod(a).index()].as_str(),
            ]
        }),
    )?;
    w.write_all(b",\"composition\":")?;
    let is_id = |a: ArrowId| c.identity(c.dom(a)) == a;
    write_tuples(
        w,
        c.arrows().filter(|&g| !is_id(g)).flat_map(|g| {
            c.row(g).filter_map(move |(f, h)| match (is_id(f), h) {
                (false, Some(h)) => Some([
                    an[g.index()].as_str(),
                    an[f.index()].as_str(),
                    an[h.index()].as_str(),
                ]),
                _ => None,
            })
        }),
    )?;
    w.write_all(b",\"identities\":")?;
    let ids: Vec<&str> = c
        .objects()
        .map(|x| an[c.identity(x).index()].as_str())
        .collect();
    write_map(w, on, |x| ids[x])?;
    w.write_all(b",\"kind\":\"category\",\"name\":")?;
    write_str(w, name)?;
    w.write_all(b",\"objects\":")?;
    write_strs(w, on.iter().map(String::as_str))?;
    w.write_all(b"}")
}

/// Writes `p` as the entry named `name` ([`ThinEntry`]), by the names `n` (those of
/// [`EntryNames::thin`]`(p)`).
pub fn write_thin_entry(
    w: &mut dyn Write,
    name: &str,
    p: &Preorder,
    n: &EntryNames,
) -> io::Result<()> {
    let on = &n.objects;
    w.write_all(b"{\"kind\":\"thin\",\"name\":")?;
    write_str(w, name)?;
    w.write_all(b",\"objects\":")?;
    write_strs(w, on.iter().map(String::as_str))?;
    w.write_all(b",\"relation\":")?;
    write_tuples(
        w,
        p.generating_edges()
            .iter()
            .map(|&(a, b)| [on[a.index()].as_str(), on[b.index()].as_str()]),
    )?;
    w.write_all(b"}")
}

/// Writes `f` by names, `{"arrows": .., "objects": ..}` ([`NamedFunctor`]), from the names `s`
/// of its source and `t` of its target.
pub fn write_named_functor(
    w: &mut dyn Write,
    s: &EntryNames,
    t: &EntryNames,
    f: &Functor,
) -> io::Result<()> {
    w.write_all(b"{\"arrows\":")?;
    write_map(w, &s.arrows, |a| t.arrows[f.arrows[a].index()].as_str())?;
    w.write_all(b",\"objects\":")?;
    write_map(w, &s.objects, |x| t.objects[f.objects[x].index()].as_str())?;
    w.write_all(b"}")
}

/// Writes `f` as the functor entry named `name` from the entry `source` to `target`
/// ([`FunctorEntry`]), by the names `s` and `t` of their categories.
pub fn write_functor_entry(
    w: &mut dyn Write,
    name: &str,
    source: (&str, &EntryNames),
    target: (&str, &EntryNames),
    f: &Functor,
) -> io::Result<()> {
    let (s, t) = (source.1, target.1);
    w.write_all(b"{\"arrows\":")?;
    write_map(w, &s.arrows, |a| t.arrows[f.arrows[a].index()].as_str())?;
    w.write_all(b",\"kind\":\"functor\",\"name\":")?;
    write_str(w, name)?;
    w.write_all(b",\"objects\":")?;
    write_map(w, &s.objects, |x| t.objects[f.objects[x].index()].as_str())?;
    w.write_all(b",\"source\":")?;
    write_str(w, source.0)?;
    w.write_all(b",\"target\":")?;
    write_str(w, target.0)?;
    w.write_all(b"}")
}

/// One entry's writer, for [`write_theory_file`].
pub type EntryWriter<'a> = &'a mut dyn FnMut(&mut dyn Write) -> io::Result<()>;

/// Writes a theory file (`{"catcheck":1,"description":..,"entries":[..]}`, as [`TheoryFile`])
/// whose entries each `entries` function writes, in order.
pub fn write_theory_file(
    w: &mut dyn Write,
    description: &str,
    entries: &mut [EntryWriter<'_>],
) -> io::Result<()> {
    w.write_all(b"{\"catcheck\":1,\"description\":")?;
    write_str(w, description)?;
    w.write_all(b",\"entries\":[")?;
    for (i, e) in entries.iter_mut().enumerate() {
        if i > 0 {
            w.write_all(b",")?;
        }
        e(w)?;
    }
    w.write_all(b"]}")
}
