//! Explicit finite categories: objects, arrows, `dom`, `cod`, identities and a composition table.
//!
//! # Layout of the composition table
//!
//! Composition is stored only for composable pairs, so that memory is the number of composable
//! pairs, not `m²`. For each object `X` the arrows with codomain `X` are listed in `incoming(X)`,
//! and each arrow `f` knows its position `pos_in[f]` in the list of its codomain. The row of an
//! arrow `g` has one slot per arrow `f` with `cod f = dom g`, starting at `row_start[g]`; the
//! composite `g∘f` is `table[row_start[g] + pos_in[f]]`. Lookup is therefore O(1), and the table
//! holds exactly `Σ_X |in(X)|·|out(X)|` entries. A slot may be empty ([`NO_ARROW`]): the table of
//! an invalid category (as read from a file) is representable, and the checks report the hole.

use super::ids::{ArrowId, ObjId, MAX_ID};
use std::borrow::Cow;
use std::fmt;

/// The sentinel stored in an empty slot of the composition table.
pub const NO_ARROW: u32 = u32::MAX;

/// The default limit on the number of composable pairs (the size of the composition table).
pub const DEFAULT_MAX_PAIRS: u64 = 100_000_000;

/// Why an explicit category could not be built or a composite not be set.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum BuildError {
    /// More objects or arrows than ids allow.
    TooManyIds {
        /// What was counted ("objects", "arrows").
        what: &'static str,
        /// How many were asked for.
        count: usize,
    },
    /// An object id out of range.
    ObjectOutOfRange {
        /// The arrow whose `dom` or `cod` is bad, or the object whose identity is bad.
        context: String,
        /// The bad value.
        value: usize,
        /// The number of objects.
        n_objects: usize,
    },
    /// An arrow id out of range.
    ArrowOutOfRange {
        /// Where the id was used.
        context: String,
        /// The bad value.
        value: usize,
        /// The number of arrows.
        n_arrows: usize,
    },
    /// The composition table would be larger than the budget.
    TooLarge {
        /// The number of composable pairs.
        pairs: u128,
        /// The budget.
        limit: u64,
    },
    /// `g∘f` was set although `cod f != dom g`.
    NotComposable {
        /// The arrow applied second.
        g: ArrowId,
        /// The arrow applied first.
        f: ArrowId,
    },
    /// `g∘f` was set twice to different values.
    Conflict {
        /// The arrow applied second.
        g: ArrowId,
        /// The arrow applied first.
        f: ArrowId,
        /// The value set first.
        old: ArrowId,
        /// The value set second.
        new: ArrowId,
    },
    /// Names given for a different number of objects or arrows.
    NameCount {
        /// "objects" or "arrows".
        what: &'static str,
        /// The number of names.
        names: usize,
        /// The number of items.
        items: usize,
    },
}

impl fmt::Display for BuildError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BuildError::TooManyIds { what, count } => {
                write!(f, "too many {what}: {count} (the limit is {})", MAX_ID as u64 + 1)
            }
            BuildError::ObjectOutOfRange { context, value, n_objects } => write!(
                f,
                "{context}: object {value} out of range (there are {n_objects} objects)"
            ),
            BuildError::ArrowOutOfRange { context, value, n_arrows } => write!(
                f,
                "{context}: arrow {value} out of range (there are {n_arrows} arrows)"
            ),
            BuildError::TooLarge { pairs, limit } => write!(
                f,
                "the composition table would have {pairs} composable pairs, above the limit of {limit}"
            ),
            BuildError::NotComposable { g, f: ff } => write!(
                f,
                "composite of arrows {} after {} given, but cod {} != dom {}",
                g.index(),
                ff.index(),
                ff.index(),
                g.index()
            ),
            BuildError::Conflict { g, f: ff, old, new } => write!(
                f,
                "composite {}∘{} given twice: first {}, then {}",
                g.index(),
                ff.index(),
                old.index(),
                new.index()
            ),
            BuildError::NameCount { what, names, items } => {
                write!(f, "{names} names given for {items} {what}")
            }
        }
    }
}

impl std::error::Error for BuildError {}

/// An explicit finite category, possibly invalid (the checks in [`super::axioms`] say whether it
/// is a category).
#[derive(Clone, PartialEq, Eq)]
pub struct FiniteCategory {
    n_objects: usize,
    dom: Vec<ObjId>,
    cod: Vec<ObjId>,
    identity: Vec<ArrowId>,
    /// The arrows with codomain `x` are `in_list[in_start[x]..in_start[x + 1]]`, in id order
    /// (one flat list rather than a vector per object: a category of many objects with few
    /// arrows each pays 8 bytes per object, not two heap blocks).
    in_start: Vec<u32>,
    in_list: Vec<ArrowId>,
    /// The same for the arrows with domain `x`.
    out_start: Vec<u32>,
    out_list: Vec<ArrowId>,
    pos_in: Vec<u32>,
    row_start: Vec<usize>,
    table: Vec<u32>,
    object_names: Option<Box<Names>>,
    arrow_names: Option<Box<Names>>,
}

/// A list of names kept in one string buffer (`ends[i]` is where name `i` ends), rather than a
/// heap block per name: about the names' own bytes plus 4 bytes each.
#[derive(Clone, Default, PartialEq, Eq)]
pub struct Names {
    buf: String,
    ends: Vec<u32>,
}

impl fmt::Debug for Names {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

impl Names {
    /// No names.
    pub fn new() -> Names {
        Names::default()
    }

    /// Appends a name; `false` (and nothing appended) when the buffer would pass 4 GiB.
    pub fn push(&mut self, name: &str) -> bool {
        match u32::try_from(self.buf.len() + name.len()) {
            Ok(end) => {
                self.buf.push_str(name);
                self.ends.push(end);
                true
            }
            Err(_) => false,
        }
    }

    /// The number of names.
    pub fn len(&self) -> usize {
        self.ends.len()
    }

    /// Whether there is none.
    pub fn is_empty(&self) -> bool {
        self.ends.is_empty()
    }

    /// Name `i`, if there is one.
    pub fn get(&self, i: usize) -> Option<&str> {
        let end = *self.ends.get(i)? as usize;
        let start = if i == 0 { 0 } else { self.ends[i - 1] as usize };
        self.buf.get(start..end)
    }

    /// The names in order.
    pub fn iter(&self) -> impl Iterator<Item = &str> + '_ {
        (0..self.len()).map(move |i| self.get(i).unwrap_or_default())
    }

    /// Room for `names` more names of `bytes` bytes in all, allocated once.
    pub fn reserve_exact(&mut self, names: usize, bytes: usize) {
        self.buf.reserve_exact(bytes);
        self.ends.reserve_exact(names);
    }

    /// The bytes of all the names.
    pub fn total_bytes(&self) -> usize {
        self.buf.len()
    }

    /// Releases spare capacity.
    pub fn shrink_to_fit(&mut self) {
        self.buf.shrink_to_fit();
        self.ends.shrink_to_fit();
    }
}

impl std::ops::Index<usize> for Names {
    type Output = str;
    fn index(&self, i: usize) -> &str {
        self.get(i).expect("name index in range")
    }
}

impl<S: AsRef<str>> FromIterator<S> for Names {
    fn from_iter<I: IntoIterator<Item = S>>(it: I) -> Names {
        let mut n = Names::new();
        for s in it {
            n.push(s.as_ref());
        }
        n
    }
}

impl fmt::Debug for FiniteCategory {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "FiniteCategory({} objects, {} arrows)",
            self.n_objects,
            self.dom.len()
        )
    }
}

/// The number of composable pairs of a category with these domains and codomains.
pub fn composable_pairs(n_objects: usize, dom: &[ObjId], cod: &[ObjId]) -> u128 {
    // Counts fit in 32 bits when there are fewer than 2^32 arrows (4 bytes an object, not 8).
    if u32::try_from(dom.len()).is_ok() {
        pairs_with::<u32>(n_objects, dom, cod)
    } else {
        pairs_with::<u64>(n_objects, dom, cod)
    }
}

fn pairs_with<T>(n_objects: usize, dom: &[ObjId], cod: &[ObjId]) -> u128
where
    T: Copy + Default + std::ops::AddAssign + From<u8> + Into<u128>,
{
    let mut inc = vec![T::default(); n_objects];
    let mut out = vec![T::default(); n_objects];
    for (&d, &c) in dom.iter().zip(cod) {
        out[d.index()] += T::from(1);
        inc[c.index()] += T::from(1);
    }
    inc.iter()
        .zip(&out)
        .map(|(&i, &o)| i.into() * o.into())
        .sum()
}

impl FiniteCategory {
    /// A category with the given arrows and identities and an empty composition table, with the
    /// default budget of [`DEFAULT_MAX_PAIRS`] composable pairs.
    ///
    /// `dom[a]`, `cod[a]` give each arrow's ends; `identity[x]` names the identity of object `x`.
    /// Nothing is assumed of the identities: the checks test them.
    pub fn new(
        n_objects: usize,
        dom: Vec<ObjId>,
        cod: Vec<ObjId>,
        identity: Vec<ArrowId>,
    ) -> Result<Self, BuildError> {
        Self::with_budget(n_objects, dom, cod, identity, DEFAULT_MAX_PAIRS)
    }

    /// As [`FiniteCategory::new`] with a budget on the number of composable pairs.
    pub fn with_budget(
        n_objects: usize,
        dom: Vec<ObjId>,
        cod: Vec<ObjId>,
        identity: Vec<ArrowId>,
        max_pairs: u64,
    ) -> Result<Self, BuildError> {
        if n_objects > MAX_ID as usize + 1 {
            return Err(BuildError::TooManyIds {
                what: "objects",
                count: n_objects,
            });
        }
        let m = dom.len();
        if m > MAX_ID as usize + 1 {
            return Err(BuildError::TooManyIds {
                what: "arrows",
                count: m,
            });
        }
        if cod.len() != m {
            return Err(BuildError::NameCount {
                what: "codomains",
                names: cod.len(),
                items: m,
            });
        }
        if identity.len() != n_objects {
            return Err(BuildError::NameCount {
                what: "objects (identities)",
                names: identity.len(),
                items: n_objects,
            });
        }
        for (a, (&d, &c)) in dom.iter().zip(&cod).enumerate() {
            for (which, x) in [("dom", d), ("cod", c)] {
                if x.index() >= n_objects {
                    return Err(BuildError::ObjectOutOfRange {
                        context: format!("arrow {a} {which}"),
                        value: x.index(),
                        n_objects,
                    });
                }
            }
        }
        for (x, &i) in identity.iter().enumerate() {
            if i.index() >= m {
                return Err(BuildError::ArrowOutOfRange {
                    context: format!("identity of object {x}"),
                    value: i.index(),
                    n_arrows: m,
                });
            }
        }
        let pairs = composable_pairs(n_objects, &dom, &cod);
        if pairs > max_pairs as u128 {
            return Err(BuildError::TooLarge {
                pairs,
                limit: max_pairs,
            });
        }
        // Counting sort of the arrows by codomain and by domain (ids stay in order in each).
        let mut in_start = vec![0u32; n_objects + 1];
        let mut out_start = vec![0u32; n_objects + 1];
        for a in 0..m {
            in_start[cod[a].index() + 1] += 1;
            out_start[dom[a].index() + 1] += 1;
        }
        for x in 0..n_objects {
            in_start[x + 1] += in_start[x];
            out_start[x + 1] += out_start[x];
        }
        let mut in_list = vec![ArrowId::default(); m];
        let mut out_list = vec![ArrowId::default(); m];
        let mut in_fill: Vec<u32> = in_start[..n_objects].to_vec();
        let mut out_fill: Vec<u32> = out_start[..n_objects].to_vec();
        let mut pos_in = vec![0u32; m];
        for a in 0..m {
            let id = ArrowId::from_u32(a as u32);
            let (c, d) = (cod[a].index(), dom[a].index());
            pos_in[a] = in_fill[c] - in_start[c];
            in_list[in_fill[c] as usize] = id;
            in_fill[c] += 1;
            out_list[out_fill[d] as usize] = id;
            out_fill[d] += 1;
        }
        drop((in_fill, out_fill));
        let mut row_start = Vec::with_capacity(m + 1);
        let mut total = 0usize;
        for a in 0..m {
            row_start.push(total);
            let d = dom[a].index();
            total += (in_start[d + 1] - in_start[d]) as usize;
        }
        row_start.push(total);
        Ok(FiniteCategory {
            n_objects,
            dom,
            cod,
            identity,
            in_start,
            in_list,
            out_start,
            out_list,
            pos_in,
            row_start,
            table: vec![NO_ARROW; total],
            object_names: None,
            arrow_names: None,
        })
    }

    /// Sets `g∘f = h`. Fails when `cod f != dom g`, when an id is out of range, or when the
    /// composite was already set to something else.
    pub fn set_composite(&mut self, g: ArrowId, f: ArrowId, h: ArrowId) -> Result<(), BuildError> {
        let m = self.dom.len();
        for (ctx, a) in [
            ("composite (g)", g),
            ("composite (f)", f),
            ("composite (value)", h),
        ] {
            if a.index() >= m {
                return Err(BuildError::ArrowOutOfRange {
                    context: ctx.to_string(),
                    value: a.index(),
                    n_arrows: m,
                });
            }
        }
        let Some(slot) = self.slot(g, f) else {
            return Err(BuildError::NotComposable { g, f });
        };
        let old = self.table[slot];
        if old != NO_ARROW && old != h.raw() {
            return Err(BuildError::Conflict {
                g,
                f,
                old: ArrowId::from_u32(old),
                new: h,
            });
        }
        self.table[slot] = h.raw();
        Ok(())
    }

    /// Fills every empty slot `1∘f` and `f∘1` (for the given identities) with `f`. Used by readers
    /// whose format leaves the unit laws implicit; slots already set are left for the checks.
    pub fn fill_identity_composites(&mut self) {
        for a in 0..self.dom.len() {
            let f = ArrowId::from_u32(a as u32);
            let left = self.identity[self.cod[a].index()];
            let right = self.identity[self.dom[a].index()];
            for (g, ff) in [(left, f), (f, right)] {
                if let Some(slot) = self.slot(g, ff) {
                    if self.table[slot] == NO_ARROW {
                        self.table[slot] = f.raw();
                    }
                }
            }
        }
    }

    // Always inlined, as `compose`: the axiom checks' inner loops call them four times a
    // triple, and a call each costs about 40% of the reference check.
    #[inline(always)]
    fn slot(&self, g: ArrowId, f: ArrowId) -> Option<usize> {
        if self.cod[f.index()] != self.dom[g.index()] {
            return None;
        }
        Some(self.row_start[g.index()] + self.pos_in[f.index()] as usize)
    }

    /// The composite `g∘f` ("`f` then `g`"), or `None` when the pair is not composable or the
    /// table has no entry.
    #[inline(always)]
    pub fn compose(&self, g: ArrowId, f: ArrowId) -> Option<ArrowId> {
        let s = self.slot(g, f)?;
        let v = self.table[s];
        (v != NO_ARROW).then(|| ArrowId::from_u32(v))
    }

    /// Whether `g∘f` is composable (`cod f = dom g`).
    #[inline]
    pub fn composable(&self, g: ArrowId, f: ArrowId) -> bool {
        self.cod[f.index()] == self.dom[g.index()]
    }

    /// The number of objects.
    #[inline]
    pub fn n_objects(&self) -> usize {
        self.n_objects
    }

    /// The number of arrows.
    #[inline]
    pub fn n_arrows(&self) -> usize {
        self.dom.len()
    }

    /// The number of composable pairs (the size of the composition table).
    pub fn n_composable_pairs(&self) -> usize {
        self.table.len()
    }

    /// The domain of `a`.
    #[inline]
    pub fn dom(&self, a: ArrowId) -> ObjId {
        self.dom[a.index()]
    }

    /// The codomain of `a`.
    #[inline]
    pub fn cod(&self, a: ArrowId) -> ObjId {
        self.cod[a.index()]
    }

    /// The arrow given as the identity of `x`.
    #[inline]
    pub fn identity(&self, x: ObjId) -> ArrowId {
        self.identity[x.index()]
    }

    /// The arrows with codomain `x`.
    pub fn incoming(&self, x: ObjId) -> &[ArrowId] {
        let x = x.index();
        &self.in_list[self.in_start[x] as usize..self.in_start[x + 1] as usize]
    }

    /// The arrows with domain `x`.
    pub fn outgoing(&self, x: ObjId) -> &[ArrowId] {
        let x = x.index();
        &self.out_list[self.out_start[x] as usize..self.out_start[x + 1] as usize]
    }

    /// The arrows `x → y`, in id order.
    pub fn hom(&self, x: ObjId, y: ObjId) -> impl Iterator<Item = ArrowId> + '_ {
        self.outgoing(x)
            .iter()
            .copied()
            .filter(move |&a| self.cod[a.index()] == y)
    }

    /// All objects.
    pub fn objects(&self) -> impl Iterator<Item = ObjId> + Clone {
        super::ids::objects(self.n_objects)
    }

    /// All arrows.
    pub fn arrows(&self) -> impl Iterator<Item = ArrowId> + Clone {
        super::ids::arrows(self.dom.len())
    }

    /// Attaches names to objects and arrows (used in messages and output).
    pub fn set_names(
        &mut self,
        objects: Option<Vec<String>>,
        arrows: Option<Vec<String>>,
    ) -> Result<(), BuildError> {
        if let Some(o) = &objects {
            if o.len() != self.n_objects {
                return Err(BuildError::NameCount {
                    what: "objects",
                    names: o.len(),
                    items: self.n_objects,
                });
            }
        }
        if let Some(a) = &arrows {
            if a.len() != self.dom.len() {
                return Err(BuildError::NameCount {
                    what: "arrows",
                    names: a.len(),
                    items: self.dom.len(),
                });
            }
        }
        self.set_compact_names(
            objects.map(|v| v.iter().collect()),
            arrows.map(|v| v.iter().collect()),
        )
    }

    /// [`set_names`](Self::set_names) with names already in one buffer each ([`Names`]).
    pub fn set_compact_names(
        &mut self,
        objects: Option<Names>,
        arrows: Option<Names>,
    ) -> Result<(), BuildError> {
        for (what, names, items) in [
            ("objects", &objects, self.n_objects),
            ("arrows", &arrows, self.dom.len()),
        ] {
            if let Some(n) = names {
                if n.len() != items {
                    return Err(BuildError::NameCount {
                        what,
                        names: n.len(),
                        items,
                    });
                }
            }
        }
        self.object_names = objects.map(Box::new);
        self.arrow_names = arrows.map(Box::new);
        Ok(())
    }

    /// The name of object `x` (its index when no names were given).
    pub fn object_name(&self, x: ObjId) -> Cow<'_, str> {
        match &self.object_names {
            Some(n) => Cow::Borrowed(&n[x.index()]),
            None => Cow::Owned(x.index().to_string()),
        }
    }

    /// The name of arrow `a` (its index when no names were given).
    pub fn arrow_name(&self, a: ArrowId) -> Cow<'_, str> {
        match &self.arrow_names {
            Some(n) => Cow::Borrowed(&n[a.index()]),
            None => Cow::Owned(a.index().to_string()),
        }
    }

    /// Whether names were attached.
    pub fn has_names(&self) -> bool {
        self.object_names.is_some() || self.arrow_names.is_some()
    }

    /// The object names, if any were attached.
    pub fn object_names(&self) -> Option<&Names> {
        self.object_names.as_deref()
    }

    /// The arrow names, if any were attached.
    pub fn arrow_names(&self) -> Option<&Names> {
        self.arrow_names.as_deref()
    }

    /// The raw composition entries of the row of `g`, paired with the arrows `f` they compose
    /// with (`g∘f`), `None` for an empty slot.
    pub fn row(&self, g: ArrowId) -> impl Iterator<Item = (ArrowId, Option<ArrowId>)> + '_ {
        let start = self.row_start[g.index()];
        self.incoming(self.dom[g.index()])
            .iter()
            .enumerate()
            .map(move |(i, &f)| {
                let v = self.table[start + i];
                (f, (v != NO_ARROW).then(|| ArrowId::from_u32(v)))
            })
    }
}
