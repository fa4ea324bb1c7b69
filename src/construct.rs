//! Constructions of finite categories: the examples, the test generators and the benchmarks all
//! draw on these.
//!
//! # Design
//!
//! Every construction returns a checked [`Category`]: the table is built, then handed to
//! [`Category::new`] (Light's associativity test, exact and fast), so a value of this module can
//! go straight into search, isomorphism, skeletons and equivalence. There is no public way to
//! build an unchecked table here; the kernel's [`FiniteCategory`] builder is the place for raw
//! (possibly invalid) tables. A construction that is valid by its mathematics but fails the
//! check is reported as [`ConstructError::NotACategory`] (only [`from_fn`] and [`monoid`], whose
//! composition is given by the caller, can meet that on purpose).
//!
//! No construction panics on an argument: a zero order, a ragged table, an index or a
//! permutation out of range, a size above the kernel's budget of composable pairs (checked
//! before anything is built) are each a [`ConstructError`] naming the construction, the
//! argument and its value.

use crate::core::explicit::{BuildError, FiniteCategory, DEFAULT_MAX_PAIRS};
use crate::core::functor::Functor;
use crate::core::ids::{ArrowId, ObjId};
use crate::core::thin::Preorder;
use crate::core::{Category, InvalidCategory};
use hashbrown::HashMap;
use std::fmt;

/// Why a construction gave no category.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub enum ConstructError {
    /// The table could not be built (too many ids or composable pairs, an id out of range).
    Build(BuildError),
    /// The table was built but is not a category (the kernel's report).
    NotACategory(Box<InvalidCategory>),
    /// The graph of [`free_category`] has a cycle: its free category is infinite.
    Cyclic,
    /// [`free_category`] would have more than `limit` arrows (paths).
    TooManyPaths {
        /// The limit given.
        limit: usize,
    },
    /// An argument that must be at least 1 was 0 (the order of a group).
    Zero {
        /// The construction.
        function: &'static str,
        /// The argument.
        argument: &'static str,
    },
    /// A slice argument (or a row of one) of the wrong length.
    WrongLength {
        /// The construction.
        function: &'static str,
        /// The argument, with its index when it is a row (`table[1]`, `generators[0]`).
        argument: String,
        /// Its length.
        len: usize,
        /// The length it must have.
        expected: usize,
    },
    /// An index argument (or an entry of one) out of range.
    OutOfRange {
        /// The construction.
        function: &'static str,
        /// The argument, with the index of the entry (`table[1][0]`, `edges[2].1`).
        argument: String,
        /// Its value.
        value: usize,
        /// The bound: the value must be below it.
        bound: usize,
    },
    /// A permutation argument that maps two indices to the same value.
    NotAPermutation {
        /// The construction.
        function: &'static str,
        /// The argument.
        argument: &'static str,
        /// The first index.
        first: usize,
        /// The second index, mapped to the same value.
        second: usize,
        /// The value.
        value: usize,
    },
    /// The category would have more than `limit` elements or arrows (its table of composable
    /// pairs would pass [`DEFAULT_MAX_PAIRS`]); refused before it is built.
    TooLarge {
        /// The construction.
        function: &'static str,
        /// What was counted ("elements", "arrows").
        what: &'static str,
        /// At least this many (the count, or where the count stopped).
        count: u128,
        /// The limit.
        limit: u128,
    },
}

impl fmt::Display for ConstructError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ConstructError::Build(e) => write!(f, "{e}"),
            ConstructError::NotACategory(e) => write!(f, "{e}"),
            ConstructError::Cyclic => {
                write!(f, "the graph has a cycle: its free category is infinite")
            }
            ConstructError::TooManyPaths { limit } => write!(f, "more than {limit} paths"),
            ConstructError::Zero { function, argument } => {
                write!(f, "{function}: {argument} = 0, expected at least 1")
            }
            ConstructError::WrongLength {
                function,
                argument,
                len,
                expected,
            } => write!(
                f,
                "{function}: {argument} has {len} entries, expected {expected}"
            ),
            ConstructError::OutOfRange {
                function,
                argument,
                value,
                bound,
            } => write!(
                f,
                "{function}: {argument} = {value}, out of range (expected below {bound})"
            ),
            ConstructError::NotAPermutation {
                function,
                argument,
                first,
                second,
                value,
            } => write!(
                f,
                "{function}: {argument}[{first}] = {argument}[{second}] = {value}: not a permutation"
            ),
            ConstructError::TooLarge {
                function,
                what,
                count,
                limit,
            } => write!(
                f,
                "{function}: at least {count} {what}, above the limit of {limit} (the table would pass {DEFAULT_MAX_PAIRS} composable pairs)"
            ),
        }
    }
}

impl std::error::Error for ConstructError {}

impl From<BuildError> for ConstructError {
    fn from(e: BuildError) -> Self {
        ConstructError::Build(e)
    }
}

impl From<Box<InvalidCategory>> for ConstructError {
    fn from(e: Box<InvalidCategory>) -> Self {
        ConstructError::NotACategory(e)
    }
}

fn oid(i: usize) -> ObjId {
    ObjId::new(i).expect("object id in range")
}

fn aid(i: usize) -> ArrowId {
    ArrowId::new(i).expect("arrow id in range")
}

/// Builds the raw table of arrows with the given ends and identities, whose composite `g∘f` is
/// `compose(g, f)` for every composable pair. Crate-internal: the callers check the result
/// (or, as the enumerator's inner loop, know it is a category by construction and check it
/// when they hand it out).
pub(crate) fn table_from_fn(
    n_objects: usize,
    ends: &[(usize, usize)],
    identities: &[usize],
    mut compose: impl FnMut(usize, usize) -> usize,
) -> Result<FiniteCategory, BuildError> {
    let built = try_table_from_fn(n_objects, ends, identities, |g, f| Some(compose(g, f)))?;
    Ok(built.expect("never stopped"))
}

/// [`table_from_fn`] whose `compose` may stop the building by returning `None` (a deadline):
/// `Ok(None)` then, at once.
pub(crate) fn try_table_from_fn(
    n_objects: usize,
    ends: &[(usize, usize)],
    identities: &[usize],
    mut compose: impl FnMut(usize, usize) -> Option<usize>,
) -> Result<Option<FiniteCategory>, BuildError> {
    // Every id is converted with a check: an index past the ids' range is an error, not a panic
    // (the kernel's builder then checks the ranges against the counts).
    let m = ends.len();
    let object = |a: usize, which: &str, x: usize| {
        ObjId::new(x).ok_or_else(|| BuildError::ObjectOutOfRange {
            context: format!("arrow {a} {which}"),
            value: x,
            n_objects,
        })
    };
    let arrow = |context: &dyn Fn() -> String, a: usize| {
        ArrowId::new(a).ok_or_else(|| BuildError::ArrowOutOfRange {
            context: context(),
            value: a,
            n_arrows: m,
        })
    };
    let mut dom = Vec::with_capacity(m);
    let mut cod = Vec::with_capacity(m);
    for (a, &(d, c)) in ends.iter().enumerate() {
        dom.push(object(a, "dom", d)?);
        cod.push(object(a, "cod", c)?);
    }
    let ids = identities
        .iter()
        .enumerate()
        .map(|(x, &i)| arrow(&|| format!("identity of object {x}"), i))
        .collect::<Result<Vec<_>, _>>()?;
    let mut c = FiniteCategory::with_budget(n_objects, dom, cod, ids, DEFAULT_MAX_PAIRS)?;
    for g in 0..m {
        let g = aid(g); // below the count the builder accepted
        let fs: Vec<ArrowId> = c.incoming(c.dom(g)).to_vec();
        for f in fs {
            let Some(h) = compose(g.index(), f.index()) else {
                return Ok(None);
            };
            let h = arrow(&|| "composite (value)".to_string(), h)?;
            c.set_composite(g, f, h)?;
        }
    }
    Ok(Some(c))
}

/// A table the construction knows to be a category, checked by the kernel.
fn checked(t: FiniteCategory, what: &str) -> Category {
    Category::new(t).unwrap_or_else(|e| panic!("{what} is a category, but the kernel says {e}"))
}

/// Builds a category from arrows and a composition function (called for every composable
/// pair, with arrow indices `g`, `f`, returning the index of `g∘f`), and checks it.
pub fn from_fn(
    n_objects: usize,
    ends: &[(usize, usize)],
    identities: &[usize],
    compose: impl FnMut(usize, usize) -> usize,
) -> Result<Category, ConstructError> {
    Ok(Category::new(table_from_fn(
        n_objects, ends, identities, compose,
    )?)?)
}

/// A monoid as a one-object category from its multiplication table `table[g][f] = g·f` (applied
/// as "`f` then `g`") and its unit; [`ConstructError::NotACategory`] when the table is not
/// associative or `unit` is not a unit.
///
/// Every row of `table` must have one entry per element ([`ConstructError::WrongLength`]), and
/// every entry and `unit` must be an element ([`ConstructError::OutOfRange`]).
pub fn monoid(table: &[Vec<usize>], unit: usize) -> Result<Category, ConstructError> {
    const F: &str = "monoid";
    let m = table.len();
    if unit >= m {
        return Err(out_of_range(F, "unit".to_string(), unit, m));
    }
    for (g, row) in table.iter().enumerate() {
        if row.len() != m {
            return Err(ConstructError::WrongLength {
                function: F,
                argument: format!("table[{g}]"),
                len: row.len(),
                expected: m,
            });
        }
        if let Some((f, &h)) = row.iter().enumerate().find(|&(_, &h)| h >= m) {
            return Err(out_of_range(F, format!("table[{g}][{f}]"), h, m));
        }
    }
    let ends = vec![(0, 0); m];
    from_fn(1, &ends, &[unit], |g, f| table[g][f])
}

fn out_of_range(
    function: &'static str,
    argument: String,
    value: usize,
    bound: usize,
) -> ConstructError {
    ConstructError::OutOfRange {
        function,
        argument,
        value,
        bound,
    }
}

/// The largest number of elements of a one-object category built here: its table has one
/// composable pair for every two elements, and the kernel's builder takes at most
/// [`DEFAULT_MAX_PAIRS`] (10,000 elements).
pub const MAX_ELEMENTS: usize = isqrt(DEFAULT_MAX_PAIRS) as usize;

const fn isqrt(v: u64) -> u64 {
    let mut r = 0u64;
    while (r + 1) * (r + 1) <= v {
        r += 1;
    }
    r
}

/// The cyclic group `Z_n` as a one-object category (arrow `i` is `i mod n`).
/// [`ConstructError::Zero`] when `n = 0`, [`ConstructError::TooLarge`] above [`MAX_ELEMENTS`].
pub fn cyclic_group(n: usize) -> Result<Category, ConstructError> {
    if n == 0 {
        return Err(ConstructError::Zero {
            function: "cyclic_group",
            argument: "n",
        });
    }
    group_table("cyclic_group", n, 1)
}

/// The group `Z_n × Z_m` as a one-object category (arrow `i·m + j` is `(i, j)`).
/// [`ConstructError::Zero`] when `n` or `m` is 0, [`ConstructError::TooLarge`] when `n·m`
/// passes [`MAX_ELEMENTS`].
pub fn product_group(n: usize, m: usize) -> Result<Category, ConstructError> {
    for (argument, v) in [("n", n), ("m", m)] {
        if v == 0 {
            return Err(ConstructError::Zero {
                function: "product_group",
                argument,
            });
        }
    }
    group_table("product_group", n, m)
}

/// `Z_n × Z_m` for `n, m ≥ 1`, its size checked before anything is built.
fn group_table(function: &'static str, n: usize, m: usize) -> Result<Category, ConstructError> {
    let size = n as u128 * m as u128;
    if size > MAX_ELEMENTS as u128 {
        return Err(ConstructError::TooLarge {
            function,
            what: "elements",
            count: size,
            limit: MAX_ELEMENTS as u128,
        });
    }
    let ends = vec![(0, 0); n * m];
    let t = table_from_fn(1, &ends, &[0], |g, f| {
        let (a, b) = (g / m, g % m);
        let (c, d) = (f / m, f % m);
        ((a + c) % n) * m + (b + d) % m
    })?;
    Ok(checked(t, "a product of cyclic groups"))
}

/// The monoid of all transformations of `{0..k}` generated by `generators` (each a vector of
/// length `k`), under composition, with the identity; arrow 0 is the identity.
///
/// [`ConstructError::WrongLength`] for a generator whose length is not `k`,
/// [`ConstructError::OutOfRange`] for an entry not below `k`, [`ConstructError::TooLarge`] as
/// soon as the closure passes [`MAX_ELEMENTS`] elements (before the table is built).
pub fn transformation_monoid(
    k: usize,
    generators: &[Vec<usize>],
) -> Result<Category, ConstructError> {
    const F: &str = "transformation_monoid";
    for (i, g) in generators.iter().enumerate() {
        if g.len() != k {
            return Err(ConstructError::WrongLength {
                function: F,
                argument: format!("generators[{i}]"),
                len: g.len(),
                expected: k,
            });
        }
        if let Some((x, &v)) = g.iter().enumerate().find(|&(_, &v)| v >= k) {
            return Err(out_of_range(F, format!("generators[{i}][{x}]"), v, k));
        }
    }
    let id: Vec<usize> = (0..k).collect();
    let mut elems: Vec<Vec<usize>> = vec![id.clone()];
    let mut index: HashMap<Vec<usize>, usize> = HashMap::new();
    index.insert(id, 0);
    let mut i = 0;
    while i < elems.len() {
        for g in generators {
            // g after elems[i]
            let t: Vec<usize> = elems[i].iter().map(|&x| g[x]).collect();
            if !index.contains_key(&t) {
                index.insert(t.clone(), elems.len());
                elems.push(t);
                if elems.len() > MAX_ELEMENTS {
                    return Err(ConstructError::TooLarge {
                        function: F,
                        what: "elements",
                        count: elems.len() as u128,
                        limit: MAX_ELEMENTS as u128,
                    });
                }
            }
        }
        i += 1;
    }
    let ends = vec![(0, 0); elems.len()];
    let t = table_from_fn(1, &ends, &[0], |g, f| {
        let t: Vec<usize> = elems[f].iter().map(|&x| elems[g][x]).collect();
        index[&t]
    })?;
    Ok(checked(t, "a transformation monoid"))
}

/// A preorder as an explicit category: one arrow `x → y` per pair `x ≤ y`, named `x<=y`, in
/// the order of `x`, then `y`. Time O(objects + arrows · log) (the pairs are read from the
/// components' reachability bitsets, not from all `n²` pairs); use [`expand`] for a size check
/// first. [`ConstructError::TooLarge`] (before anything is built) above [`DEFAULT_MAX_PAIRS`]
/// arrows: every arrow makes a composable pair with an identity.
pub fn from_preorder(p: &Preorder) -> Result<Category, ConstructError> {
    let arrows = p.n_arrows();
    if arrows > num_bigint::BigUint::from(DEFAULT_MAX_PAIRS) {
        return Err(ConstructError::TooLarge {
            function: "from_preorder",
            what: "arrows",
            count: u128::try_from(&arrows).unwrap_or(u128::MAX),
            limit: DEFAULT_MAX_PAIRS as u128,
        });
    }
    let n = p.n_objects();
    let mut ends = Vec::new();
    let mut index = HashMap::new();
    let mut ys: Vec<usize> = Vec::new();
    for x in p.objects() {
        ys.clear();
        for d in p.reachable_components(p.component(x)).iter_ones() {
            ys.extend(p.members(d).iter().map(|y| y.index()));
        }
        ys.sort_unstable();
        for &y in &ys {
            index.insert((x.index(), y), ends.len());
            ends.push((x.index(), y));
        }
    }
    let ids: Vec<usize> = (0..n).map(|x| index[&(x, x)]).collect();
    let ends2 = ends.clone();
    let mut c = table_from_fn(n, &ends, &ids, |g, f| index[&(ends2[f].0, ends2[g].1)])?;
    let onames: Vec<String> = p.objects().map(|x| p.object_name(x).into_owned()).collect();
    let anames: Vec<String> = ends
        .iter()
        .map(|&(x, y)| format!("{}<={}", onames[x], onames[y]))
        .collect();
    c.set_names(Some(onames), Some(anames))?;
    Ok(Category::new(c)?)
}

/// The largest thin category [`expand`] turns into a table, in arrows.
pub const MAX_EXPAND_ARROWS: u64 = 1_000_000;

/// Why [`expand`] refused.
#[derive(Debug)]
#[non_exhaustive]
pub enum ExpandError {
    /// The thin category has more than [`MAX_EXPAND_ARROWS`] arrows.
    TooLarge {
        /// Its number of arrows.
        arrows: num_bigint::BigUint,
    },
    /// The table could not be built.
    Construct(ConstructError),
}

impl fmt::Display for ExpandError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExpandError::TooLarge { arrows } => write!(
                f,
                "thin with {arrows} arrows, above the limit of {MAX_EXPAND_ARROWS} arrows for a table"
            ),
            ExpandError::Construct(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for ExpandError {}

/// A checked category as an explicit one: an explicit category as it is, a thin one through
/// [`from_preorder`] when it has at most [`MAX_EXPAND_ARROWS`] arrows (checked before anything
/// is built).
pub fn expand(c: &crate::core::Checked) -> Result<Category, ExpandError> {
    match c {
        crate::core::Checked::Explicit(c) => Ok(c.clone()),
        crate::core::Checked::Thin(p) => {
            let arrows = p.n_arrows();
            if arrows > num_bigint::BigUint::from(MAX_EXPAND_ARROWS) {
                return Err(ExpandError::TooLarge { arrows });
            }
            from_preorder(p).map_err(ExpandError::Construct)
        }
    }
}

/// The free category on a directed acyclic graph: arrows are the paths (identities included).
/// Returns an error if the graph has a cycle (the free category would be infinite) or the
/// paths exceed `max_arrows`, and [`ConstructError::OutOfRange`] for an edge whose end is not
/// below `n`.
pub fn free_category(
    n: usize,
    edges: &[(usize, usize)],
    max_arrows: usize,
) -> Result<Category, ConstructError> {
    for (i, &(a, b)) in edges.iter().enumerate() {
        for (end, x) in [("0", a), ("1", b)] {
            if x >= n {
                return Err(out_of_range(
                    "free_category",
                    format!("edges[{i}].{end}"),
                    x,
                    n,
                ));
            }
        }
    }
    // paths as sequences of edge indices; identity = empty path at x.
    let mut paths: Vec<(usize, usize, Vec<usize>)> = (0..n).map(|x| (x, x, Vec::new())).collect();
    let mut frontier: Vec<usize> = (0..n).collect();
    while !frontier.is_empty() {
        let mut next = Vec::new();
        for &p in &frontier {
            for (e, &(a, b)) in edges.iter().enumerate() {
                if a == paths[p].1 {
                    let mut seq = paths[p].2.clone();
                    seq.push(e);
                    if seq.len() > n {
                        return Err(ConstructError::Cyclic);
                    }
                    paths.push((paths[p].0, b, seq));
                    next.push(paths.len() - 1);
                    if paths.len() > max_arrows {
                        return Err(ConstructError::TooManyPaths { limit: max_arrows });
                    }
                }
            }
        }
        frontier = next;
    }
    let index: HashMap<Vec<usize>, usize> = paths
        .iter()
        .enumerate()
        .map(|(i, p)| ((p.0, p.2.clone()), i))
        .map(|((_, s), i)| (s, i))
        .collect();
    // Empty paths collide in `index`; identities are looked up by object instead.
    let ends: Vec<(usize, usize)> = paths.iter().map(|p| (p.0, p.1)).collect();
    let ids: Vec<usize> = (0..n).collect();
    from_fn(n, &ends, &ids, |g, f| {
        if paths[f].2.is_empty() {
            return g;
        }
        if paths[g].2.is_empty() {
            return f;
        }
        let mut s = paths[f].2.clone();
        s.extend_from_slice(&paths[g].2);
        index[&s]
    })
}

/// The opposite category (arrow ids and identities kept, ends swapped).
pub fn opposite(c: &Category) -> Category {
    let ends: Vec<(usize, usize)> = c
        .arrows()
        .map(|a| (c.cod(a).index(), c.dom(a).index()))
        .collect();
    let ids: Vec<usize> = c.objects().map(|x| c.identity(x).index()).collect();
    let t = table_from_fn(c.n_objects(), &ends, &ids, |g, f| {
        c.compose(aid(f), aid(g))
            .expect("the source is a category")
            .index()
    })
    .expect("the opposite has as many pairs as the category");
    checked(t, "the opposite of a category")
}

/// The product `C × D` (arrow `(a, b)` has index `a·|D| + b`, object `(x, y)` has `x·|D₀| + y`).
/// Its size is checked before anything is built: its composable pairs are the products of
/// those of `C` and `D` ([`BuildError::TooLarge`] above [`DEFAULT_MAX_PAIRS`]).
pub fn product(c: &Category, d: &Category) -> Result<Category, ConstructError> {
    let pairs = c.n_composable_pairs() as u128 * d.n_composable_pairs() as u128;
    if pairs > DEFAULT_MAX_PAIRS as u128 {
        return Err(ConstructError::Build(BuildError::TooLarge {
            pairs,
            limit: DEFAULT_MAX_PAIRS,
        }));
    }
    let (dn, dm) = (d.n_objects(), d.n_arrows());
    let mut ends = Vec::with_capacity(c.n_arrows() * dm);
    for a in c.arrows() {
        for b in d.arrows() {
            ends.push((
                c.dom(a).index() * dn + d.dom(b).index(),
                c.cod(a).index() * dn + d.cod(b).index(),
            ));
        }
    }
    let mut ids = Vec::new();
    for x in c.objects() {
        for y in d.objects() {
            ids.push(c.identity(x).index() * dm + d.identity(y).index());
        }
    }
    let t = table_from_fn(c.n_objects() * dn, &ends, &ids, |g, f| {
        let (ga, gb) = (g / dm, g % dm);
        let (fa, fb) = (f / dm, f % dm);
        let a = c.compose(aid(ga), aid(fa)).expect("a category").index();
        let b = d.compose(aid(gb), aid(fb)).expect("a category").index();
        a * dm + b
    })?;
    Ok(checked(t, "a product of categories"))
}

/// The disjoint union `C + D` (the arrows and objects of `D` come after those of `C`).
pub fn disjoint_union(c: &Category, d: &Category) -> Result<Category, ConstructError> {
    let (cn, cm) = (c.n_objects(), c.n_arrows());
    let mut ends: Vec<(usize, usize)> = c
        .arrows()
        .map(|a| (c.dom(a).index(), c.cod(a).index()))
        .collect();
    ends.extend(
        d.arrows()
            .map(|a| (d.dom(a).index() + cn, d.cod(a).index() + cn)),
    );
    let mut ids: Vec<usize> = c.objects().map(|x| c.identity(x).index()).collect();
    ids.extend(d.objects().map(|x| d.identity(x).index() + cm));
    let t = table_from_fn(cn + d.n_objects(), &ends, &ids, |g, f| {
        if g < cm {
            c.compose(aid(g), aid(f)).expect("a category").index()
        } else {
            d.compose(aid(g - cm), aid(f - cm))
                .expect("a category")
                .index()
                + cm
        }
    })?;
    Ok(checked(t, "a disjoint union of categories"))
}

/// Relabels a category: object `x` becomes `obj_perm[x]`, arrow `a` becomes `arrow_perm[a]`.
/// Returns the relabelled category and the isomorphism functor from the source to it.
/// [`ConstructError::WrongLength`], [`ConstructError::OutOfRange`] or
/// [`ConstructError::NotAPermutation`] unless both are permutations of the right sizes.
pub fn relabel(
    c: &Category,
    obj_perm: &[usize],
    arrow_perm: &[usize],
) -> Result<(Category, Functor), ConstructError> {
    permutation("obj_perm", obj_perm, c.n_objects())?;
    permutation("arrow_perm", arrow_perm, c.n_arrows())?;
    let (r, fun) = relabel_table(c, obj_perm, arrow_perm)?;
    Ok((checked(r, "a relabelled category"), fun))
}

/// Whether `perm` (the argument `argument` of [`relabel`]) is a permutation of `0..n`.
fn permutation(argument: &'static str, perm: &[usize], n: usize) -> Result<(), ConstructError> {
    const F: &str = "relabel";
    if perm.len() != n {
        return Err(ConstructError::WrongLength {
            function: F,
            argument: argument.to_string(),
            len: perm.len(),
            expected: n,
        });
    }
    let mut first = vec![usize::MAX; n];
    for (i, &v) in perm.iter().enumerate() {
        if v >= n {
            return Err(out_of_range(F, format!("{argument}[{i}]"), v, n));
        }
        if first[v] != usize::MAX {
            return Err(ConstructError::NotAPermutation {
                function: F,
                argument,
                first: first[v],
                second: i,
                value: v,
            });
        }
        first[v] = i;
    }
    Ok(())
}

/// [`relabel`] on a table, before the check. The permutations must be permutations of the
/// objects and arrows: [`relabel`] checks them first ([`permutation`]); the canonical form's are
/// by construction (it checks the result by the isomorphism).
pub(crate) fn relabel_table(
    c: &FiniteCategory,
    obj_perm: &[usize],
    arrow_perm: &[usize],
) -> Result<(FiniteCategory, Functor), BuildError> {
    let m = c.n_arrows();
    let mut inv = vec![0usize; m];
    for (a, &p) in arrow_perm.iter().enumerate() {
        inv[p] = a;
    }
    let mut ends = vec![(0, 0); m];
    for a in c.arrows() {
        ends[arrow_perm[a.index()]] = (obj_perm[c.dom(a).index()], obj_perm[c.cod(a).index()]);
    }
    let mut ids = vec![0usize; c.n_objects()];
    for x in c.objects() {
        ids[obj_perm[x.index()]] = arrow_perm[c.identity(x).index()];
    }
    let r = table_from_fn(c.n_objects(), &ends, &ids, |g, f| {
        let h = c.compose(aid(inv[g]), aid(inv[f])).expect("a category");
        arrow_perm[h.index()]
    })?;
    let fun = Functor {
        objects: obj_perm.iter().map(|&x| oid(x)).collect(),
        arrows: arrow_perm.iter().map(|&a| aid(a)).collect(),
    };
    Ok((r, fun))
}
