//! The kernel's own reader of the two entry kinds a certificate holds: `"category"` and
//! `"thin"`, in the theory-file syntax of docs/theory-format.md.
//!
//! # Why the kernel reads these itself
//!
//! The library's theory reader knows every kind of entry (functors, transition systems, block
//! models, ...) and is large; trusting it would put all of it, and everything it calls, inside
//! what must be audited. This reader accepts exactly what that reader accepts for these two
//! kinds and nothing more:
//!
//! * `category`: `objects` (unique names); `arrows`, each `{"name", "dom", "cod"}` or
//!   `[name, dom, cod]` (unique names); optional `identities` (object → listed arrow), an
//!   object left out getting an implicit identity `1_X` appended after the listed arrows;
//!   `composition` triples `[g, f, h]` (`g∘f = h`) or a `composition_table` (one row per listed
//!   arrow, `null` when not composable), not both; composites with an identity that are not
//!   given are filled in as the unit laws say.
//! * `thin`: `objects` (unique names) and an optional `relation` of pairs `[x, y]` (`x → y`),
//!   whose reflexive-transitive closure is the category.
//! * Both: `kind`, `name` (a string) and an optional string `description`; any other key is
//!   a rejection.
//!
//! Reading builds data only. Whether the result is a category is decided afterwards by
//! [`Category::new`](crate::Category::new), never here; the only facts established while reading
//! are those the data structures need (names resolve, ids in range, a composite is given once).

use super::json::Node;
use super::CertError;
use crate::explicit::{BuildError, FiniteCategory, Names};
use crate::ids::{ArrowId, ObjId};
use crate::json::View;
use crate::thin::Preorder;
use crate::AnyCategory;
use std::borrow::Cow;
use std::cell::Cell;
use std::collections::HashMap;

const CATEGORY_KEYS: &[&str] = &[
    "kind",
    "name",
    "description",
    "objects",
    "arrows",
    "identities",
    "composition",
    "composition_table",
];

const THIN_KEYS: &[&str] = &["kind", "name", "description", "objects", "relation"];

/// Names to indices; implicit identity names (`1_X`) are the only owned ones.
type Index<'a> = HashMap<Cow<'a, str>, usize>;

/// The caller's stop predicate, asked every 4,096 names, arrows, identities, composites or
/// pairs read; `stopped` once it said stop (the error returned then only says where).
pub(super) struct Clock<'a> {
    stop: &'a dyn Fn() -> bool,
    n: Cell<u64>,
    stopped: Cell<bool>,
}

impl<'a> Clock<'a> {
    pub(super) fn new(stop: &'a dyn Fn() -> bool) -> Self {
        Clock {
            stop,
            n: Cell::new(0),
            stopped: Cell::new(false),
        }
    }

    /// Whether the predicate said stop.
    pub(super) fn stopped(&self) -> bool {
        self.stopped.get()
    }

    fn tick(&self, at: Node<'_, '_>) -> Result<(), CertError> {
        let n = self.n.get() + 1;
        self.n.set(n);
        if n.is_multiple_of(4096) && (self.stop)() {
            self.stopped.set(true);
            return Err(at.fail("stopped").into());
        }
        Ok(())
    }
}

/// Reads one entry: its name and its (unchecked) category.
pub(super) fn read_entry(node: Node<'_, '_>) -> Result<(String, AnyCategory), CertError> {
    read_entry_until(node, &Clock::new(&|| false))
}

/// [`read_entry`] on the caller's clock.
pub(super) fn read_entry_until(
    node: Node<'_, '_>,
    clock: &Clock<'_>,
) -> Result<(String, AnyCategory), CertError> {
    node.object()?;
    let name = node.require("name")?.str()?.to_string();
    let kind = node.require("kind")?;
    if let Some(d) = node.get("description")? {
        d.str()?;
    }
    let category = match kind.str()? {
        "category" => AnyCategory::Explicit(read_category(node, clock)?),
        "thin" => AnyCategory::Thin(read_thin(node, clock)?),
        other => {
            return Err(kind
                .fail(format!(
                    "a certificate holds only \"category\" and \"thin\" entries, found {other:?}"
                ))
                .into())
        }
    };
    Ok((name, category))
}

/// Reads a list of unique names.
fn names<'v>(
    node: Node<'v, '_>,
    what: &str,
    clock: &Clock<'_>,
) -> Result<(Names, Index<'v>), CertError> {
    let mut names = Names::new();
    let mut index = Index::with_capacity(node.array()?.len());
    for (i, item) in node.items()?.enumerate() {
        clock.tick(item)?;
        let s = item.str()?;
        if index.insert(Cow::Borrowed(s), i).is_some() {
            return Err(item.fail(format!("duplicate {what} name {s:?}")).into());
        }
        push_name(&mut names, item, s)?;
    }
    Ok((names, index))
}

/// Appends a name, refusing names of more than 4 GiB in all.
fn push_name(names: &mut Names, at: Node<'_, '_>, s: &str) -> Result<(), CertError> {
    if names.push(s) {
        Ok(())
    } else {
        Err(at.fail("more than 4 GiB of names").into())
    }
}

/// Resolves a name.
fn lookup(node: Node<'_, '_>, index: &Index<'_>, what: &str) -> Result<usize, CertError> {
    let s = node.str()?;
    index
        .get(s)
        .copied()
        .ok_or_else(|| node.fail(format!("unknown {what} {s:?}")).into())
}

fn obj(node: Node<'_, '_>, i: usize) -> Result<ObjId, CertError> {
    ObjId::new(i).ok_or_else(|| node.fail(format!("object index {i} is too large")).into())
}

fn arrow(node: Node<'_, '_>, i: usize) -> Result<ArrowId, CertError> {
    ArrowId::new(i).ok_or_else(|| node.fail(format!("arrow index {i} is too large")).into())
}

fn read_category(node: Node<'_, '_>, clock: &Clock<'_>) -> Result<FiniteCategory, CertError> {
    node.only_keys(CATEGORY_KEYS)?;
    let objects = node.require("objects")?;
    let (onames, oindex) = names(objects, "object", clock)?;
    let mut anames = Names::new();
    let mut aindex = Index::new();
    let mut dom = Vec::new();
    let mut cod = Vec::new();
    let arrows = node.require("arrows")?;
    for a in arrows.items()? {
        clock.tick(a)?;
        let (name, d, c) = match a.value.view() {
            View::Array(v) if v.len() == 3 => {
                let v: Vec<_> = v.iter().collect();
                let part = |i: usize| a.index(v[i], i);
                (
                    part(0).str()?,
                    lookup(part(1), &oindex, "object")?,
                    lookup(part(2), &oindex, "object")?,
                )
            }
            View::Object(_) => {
                a.only_keys(&["name", "dom", "cod"])?;
                (
                    a.require("name")?.str()?,
                    lookup(a.require("dom")?, &oindex, "object")?,
                    lookup(a.require("cod")?, &oindex, "object")?,
                )
            }
            _ => {
                return Err(a
                    .expected("an arrow: {\"name\", \"dom\", \"cod\"} or [name, dom, cod]")
                    .into())
            }
        };
        if aindex.insert(Cow::Borrowed(name), anames.len()).is_some() {
            return Err(a.fail(format!("duplicate arrow name {name:?}")).into());
        }
        push_name(&mut anames, a, name)?;
        dom.push(obj(a, d)?);
        cod.push(obj(a, c)?);
    }
    let n_listed = anames.len();
    // Identities: given (a listed arrow), or an implicit arrow named 1_X after the listed ones.
    let mut identity: Vec<Option<usize>> = vec![None; onames.len()];
    if let Some(ids) = node.get("identities")? {
        for (k, v) in ids.entries()? {
            clock.tick(v)?;
            let x = *oindex
                .get(k)
                .ok_or_else(|| v.fail(format!("unknown object {k:?}")))?;
            identity[x] = Some(lookup(v, &aindex, "arrow")?);
        }
    }
    let mut ids = Vec::with_capacity(onames.len());
    for (x, slot) in identity.iter().enumerate() {
        clock.tick(node)?;
        let i = match slot {
            Some(i) => *i,
            None => {
                let name = format!("1_{}", &onames[x]);
                if aindex.contains_key(name.as_str()) {
                    return Err(node.fail(format!(
                        "object {:?} has no identity given, and the implicit name {name:?} is taken by an arrow; list it under \"identities\"",
                        &onames[x]
                    )).into());
                }
                let i = anames.len();
                push_name(&mut anames, node, &name)?;
                aindex.insert(Cow::Owned(name), i);
                dom.push(obj(node, x)?);
                cod.push(obj(node, x)?);
                i
            }
        };
        ids.push(arrow(node, i)?);
    }
    let mut c =
        FiniteCategory::new(onames.len(), dom, cod, ids).map_err(|e| node.fail(e.to_string()))?;
    let triples = node.get("composition")?;
    let table = node.get("composition_table")?;
    if triples.is_some() && table.is_some() {
        return Err(node
            .fail("give \"composition\" or \"composition_table\", not both")
            .into());
    }
    if let Some(triples) = triples {
        for t in triples.items()? {
            clock.tick(t)?;
            let v: Vec<_> = match t.value.view() {
                View::Array(v) if v.len() == 3 => v.iter().collect(),
                _ => return Err(t.expected("a triple [g, f, h] meaning g∘f = h").into()),
            };
            let mut ids = [ArrowId::default(); 3];
            for (i, id) in ids.iter_mut().enumerate() {
                let part = t.index(v[i], i);
                *id = arrow(part, lookup(part, &aindex, "arrow")?)?;
            }
            set(&mut c, t, ids, &anames)?;
        }
    }
    if let Some(table) = table {
        let rows = table.array()?;
        if rows.len() != n_listed {
            return Err(table
                .fail(format!(
                    "expected {n_listed} rows (one per listed arrow, in order), found {}",
                    rows.len()
                ))
                .into());
        }
        for (gi, row) in table.items()?.enumerate() {
            let cells = row.array()?;
            if cells.len() != n_listed {
                return Err(row
                    .fail(format!(
                        "expected {n_listed} entries, found {}",
                        cells.len()
                    ))
                    .into());
            }
            for (fi, cell) in row.items()?.enumerate() {
                clock.tick(cell)?;
                if cell.value.is_null() {
                    continue;
                }
                let h = arrow(cell, lookup(cell, &aindex, "arrow")?)?;
                set(
                    &mut c,
                    cell,
                    [arrow(cell, gi)?, arrow(cell, fi)?, h],
                    &anames,
                )?;
            }
        }
    }
    c.fill_identity_composites();
    drop((oindex, aindex));
    c.set_compact_names(Some(onames), Some(anames))
        .map_err(|e| node.fail(e.to_string()))?;
    Ok(c)
}

/// Sets `g∘f = h`, naming the arrows when the table refuses.
fn set(
    c: &mut FiniteCategory,
    at: Node<'_, '_>,
    [g, f, h]: [ArrowId; 3],
    names: &Names,
) -> Result<(), CertError> {
    let name = |a: ArrowId| &names[a.index()];
    c.set_composite(g, f, h).map_err(|e| -> CertError {
        match e {
            BuildError::NotComposable { .. } => at.fail(format!(
                "composite {}∘{} given, but {} ends where {} does not start",
                name(g),
                name(f),
                name(f),
                name(g)
            )),
            BuildError::Conflict { old, new, .. } => at.fail(format!(
                "composite {}∘{} given twice: first {}, now {}",
                name(g),
                name(f),
                name(old),
                name(new)
            )),
            other => at.fail(other.to_string()),
        }
        .into()
    })
}

fn read_thin(node: Node<'_, '_>, clock: &Clock<'_>) -> Result<Preorder, CertError> {
    node.only_keys(THIN_KEYS)?;
    let (names, index) = names(node.require("objects")?, "object", clock)?;
    let mut edges = Vec::new();
    if let Some(relation) = node.get("relation")? {
        for e in relation.items()? {
            clock.tick(e)?;
            let v: Vec<_> = match e.value.view() {
                View::Array(v) if v.len() == 2 => v.iter().collect(),
                _ => return Err(e.expected("a pair [x, y] meaning x → y").into()),
            };
            let part = |i: usize| e.index(v[i], i);
            edges.push((
                lookup(part(0), &index, "object")?,
                lookup(part(1), &index, "object")?,
            ));
        }
    }
    let mut p =
        Preorder::from_relation(names.len(), &edges).map_err(|e| node.fail(e.to_string()))?;
    p.set_names(Some(names.iter().map(String::from).collect()))
        .map_err(|e| node.fail(e.to_string()))?;
    Ok(p)
}
