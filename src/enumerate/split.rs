//! Splitting a census into deterministic work units: threads inside one run, and parts across
//! runs (nauty `geng`'s `RES/MOD` convention), with a digest that keeps parts of different cells
//! or versions from being merged.
//!
//! # Work units
//!
//! The shapes of the cell ([`super::shapes`], for each object number in increasing order) are
//! numbered `0, 1, ...` in the enumerator's order. Below each shape, the search of [`super::fill`]
//! is cut into *units*: accepted prefixes of the filling (the empty prefix being the whole
//! shape). Units are numbered `0, 1, ...` in the order of the sequential search, so that
//! visiting the units in order visits the categories in exactly the order of the sequential
//! search. The cut is made in two steps:
//!
//! 1. *Uniform*: the prefixes of `d` cells, where `d` is the smallest depth at which the cell
//!    has at least [`target_units`]`(MOD)` units, or at which the search nodes above the cut
//!    (which every part visits) reach 16 times that number, or the largest number of cells of
//!    a shape.
//! 2. *Heavy prefixes deeper*: a prefix of the uniform cut whose cells hold at most
//!    [`HEAVY_DISTINCT`] distinct non-identity composites is replaced by its children,
//!    recursively, down to [`HEAVY_EXTRA_DEPTH`] cells below `d` or to [`HEAVY_MIN_DEPTH`] cells,
//!    whichever is deeper. Tables with few distinct
//!    composites (nearly nilpotent ones) are most of every cell, so their prefixes carry most
//!    of the search: for the monoids of order 7 cut at 9 cells, the 170 of the 1,301 prefixes
//!    with at most 3 distinct composites hold 96% of the search nodes, and the heaviest
//!    prefix alone (every composite the same arrow) holds 25%. Without this step one prefix
//!    of the monoids of order 8 held half of the search, and part times for 64 parts ranged
//!    from 1.25 s to 83.9 s; BENCHMARKS.md gives the spread with it.
//!
//! Both steps depend on the cell, `MOD` and the code only, never on the machine, the threads
//! or the time. Which prefixes are heavy is a heuristic about where the work is; whichever
//! prefixes it picks, the units partition the search tree, so the counts do not depend on it.
//!
//! # Parts
//!
//! Part `RES/MOD` (`0 <= RES < MOD`) owns the units `u` with `u mod MOD = RES`, and the shapes
//! `s` with `s mod MOD = RES` for the bookkeeping of a shape (the shape count and the search
//! nodes above the units, which every part visits to number the units). So the parts are
//! disjoint, their union is the whole cell, and the sums of their counts (categories, skeletal
//! categories, shapes, search nodes) are those of the whole run.
//!
//! # Threads
//!
//! The units of a part go through a work queue to `threads` workers (`std::thread::scope`);
//! the results are handed to the visitor in unit order on the calling thread, so the output is
//! the same for every number of threads.
//!
//! # The digest
//!
//! [`Split::digest`] is FNV-1a (64 bits, offset basis `0xcbf29ce484222325`, prime
//! `0x100000001b3`) over the bytes of: the tag `catcheck-enumerate-shapes-v1`, the number of
//! arrows, the object number (`0xff` for all), the skeletal flag (0 or 1), then for each shape
//! in order its object number followed by its `k×k` row-major counts (one byte each). It is
//! printed as 16 lower-case hex digits. The split itself (depth, number of units) is recorded
//! next to it and must agree too when parts are merged.

use super::fill::Filler;
use super::shape::{Layout, Shape};
use super::{
    form, skeletal_forms, Census, CensusReport, EnumerateError, Options, Stats, Verified,
    MAX_ARROWS,
};
use crate::core::Category;
use crate::search::budget::Budget;
use crate::theory::tape::{Json, JsonRef, Object};
use crate::theory::ReadLimits;
use hashbrown::HashSet;
use std::collections::BTreeMap;
use std::fmt;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};

/// Part `res` of `modulus` (`0 <= res < modulus`); `0/1` is the whole cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Part {
    res: u64,
    modulus: u64,
}

/// The largest number of parts, `MOD`: 65,536. The plan aims at 16 work units per part (at
/// least 1,024), so a larger `MOD` would make the plan itself (which every part computes) as
/// large as the search; a census is split into at most thousands of parts in practice.
pub const MAX_MODULUS: u64 = 1 << 16;

/// A part that is not `RES/MOD` with `0 <= RES < MOD <= MAX_MODULUS`.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct InvalidPart {
    /// The text given.
    pub given: String,
    /// Whether it is `MOD` above [`MAX_MODULUS`] (else not `RES/MOD` with `RES < MOD`).
    pub too_many: bool,
}

impl fmt::Display for InvalidPart {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.too_many {
            write!(
                f,
                "part {:?}: MOD is at most {MAX_MODULUS} (a part is at least 16 work units of the \
                plan every part computes)",
                self.given
            )
        } else {
            write!(
                f,
                "part {:?}: expected RES/MOD with 0 <= RES < MOD (e.g. 3/64)",
                self.given
            )
        }
    }
}

impl std::error::Error for InvalidPart {}

impl Part {
    /// The whole cell, `0/1`.
    pub const WHOLE: Part = Part { res: 0, modulus: 1 };

    /// Part `res` of `modulus`, or `Err` unless `res < modulus <= MAX_MODULUS`.
    pub fn new(res: u64, modulus: u64) -> Result<Part, InvalidPart> {
        if res < modulus && modulus <= MAX_MODULUS {
            Ok(Part { res, modulus })
        } else {
            Err(InvalidPart {
                given: format!("{res}/{modulus}"),
                too_many: res < modulus,
            })
        }
    }

    /// The residue.
    pub fn res(&self) -> u64 {
        self.res
    }

    /// The modulus.
    pub fn modulus(&self) -> u64 {
        self.modulus
    }

    fn owns(&self, i: u64) -> bool {
        i % self.modulus == self.res
    }
}

impl std::str::FromStr for Part {
    type Err = InvalidPart;
    fn from_str(s: &str) -> Result<Part, InvalidPart> {
        let bad = || InvalidPart {
            given: s.to_string(),
            too_many: false,
        };
        let (r, m) = s.split_once('/').ok_or_else(bad)?;
        let r: u64 = r.trim().parse().map_err(|_| bad())?;
        let m: u64 = m.trim().parse().map_err(|_| bad())?;
        Part::new(r, m).map_err(|e| InvalidPart {
            given: s.to_string(),
            too_many: e.too_many,
        })
    }
}

impl fmt::Display for Part {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.res, self.modulus)
    }
}

/// The number of units the uniform cut aims at for `modulus` parts: at least 1,024 (enough for
/// the threads of one machine), and 16 per part (before the heavy units are split further).
pub fn target_units(modulus: u64) -> u64 {
    1024u64.max(modulus.saturating_mul(16))
}

/// How a cell was cut into units.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Split {
    /// The digest of the cell and its shape list (see the module docs).
    pub digest: u64,
    /// The depth of the uniform cut.
    pub depth: usize,
    /// The number of units of the whole cell.
    pub units: u64,
}

impl Split {
    /// The digest as printed: 16 hex digits.
    pub fn digest_hex(&self) -> String {
        format!("{:016x}", self.digest)
    }
}

/// FNV-1a, 64 bits.
fn fnv1a(bytes: impl IntoIterator<Item = u8>) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The digest of a cell and its shape list (see the module docs).
pub(crate) fn shape_digest(opts: &Options, shapes: &[Shape]) -> u64 {
    let mut bytes: Vec<u8> = b"catcheck-enumerate-shapes-v1".to_vec();
    bytes.push(opts.arrows as u8);
    bytes.push(opts.objects.map_or(0xff, |k| k as u8));
    bytes.push(opts.skeletal as u8);
    for sh in shapes {
        bytes.push(sh.k as u8);
        bytes.extend_from_slice(&sh.counts);
    }
    fnv1a(bytes)
}

/// The visitor of [`census_split`]: called on each category of the part, in order.
pub type Visit<'a> = &'a mut dyn FnMut(&Category) -> std::io::Result<()>;

/// The result of [`census_split`].
#[derive(Debug, Clone)]
pub struct SplitReport {
    /// The counts of the part, its verification, its wall-clock time.
    pub report: CensusReport,
    /// The part run.
    pub part: Part,
    /// How the cell was cut.
    pub split: Split,
    /// The number of units of this part.
    pub units_in_part: u64,
}

/// A unit of this part: the global shape index and the path of the prefix.
struct Unit {
    shape: usize,
    path: Vec<u8>,
}

/// What a worker hands back for one unit.
#[derive(Default)]
struct UnitResult {
    count: u64,
    skel: u64,
    nodes: u64,
    /// The budget ran out in this unit (its counts are partial and not used).
    stopped: bool,
    cats: Vec<Category>,
    /// With verification, for each category.
    forms: Vec<UnitForm>,
    error: Option<EnumerateError>,
}

/// What `--verify` keeps of a category.
struct UnitForm {
    /// Its canonical form.
    form: Vec<u8>,
    /// The canonical form of its skeleton.
    skeleton: Vec<u8>,
    /// The skeleton's numbers of arrows and objects.
    size: (usize, usize),
    /// Its table line, for a message.
    line: String,
}

/// The shapes of the cell, in order, with their object numbers, reading `budget`'s clock at
/// every candidate shape: `None` when it ran out.
fn cell_shapes_until(opts: &Options, budget: &Budget) -> Option<Vec<Shape>> {
    let n = opts.arrows;
    let ks: Vec<usize> = match opts.objects {
        Some(k) => vec![k],
        None => (0..=n).collect(),
    };
    let stop = || budget.expired();
    let mut out = Vec::new();
    for k in ks {
        out.extend(super::shape::shapes_until(n, k, &stop)?);
    }
    Some(out)
}

/// Where a run of [`census_split`] is, for a progress display.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub struct Progress {
    /// The number of objects of the shape of the last unit or shape finished.
    pub objects: usize,
    /// The shapes with that many objects finished, of those of this part.
    pub shapes_done: usize,
    /// The shapes with that many objects of this part.
    pub shapes: usize,
    /// The units of this part finished.
    pub units_done: u64,
    /// The units of this part.
    pub units: u64,
    /// The categories counted so far.
    pub found: u64,
}

/// The units of a cell: see the module docs.
struct Plan {
    /// Every unit of the cell, in search order.
    units: Vec<Unit>,
    /// Per shape, the search nodes above its units.
    top: Vec<u64>,
    /// The depth of the uniform cut.
    depth: usize,
}

/// A unit of the uniform cut whose filled cells hold at most this many distinct non-identity
/// composites is split further (see the module docs).
pub const HEAVY_DISTINCT: u32 = 3;
/// ... down to this many cells below the uniform cut, or to [`HEAVY_MIN_DEPTH`] cells if that is
/// deeper.
pub const HEAVY_EXTRA_DEPTH: usize = 20;
/// See [`HEAVY_EXTRA_DEPTH`].
pub const HEAVY_MIN_DEPTH: usize = 30;

/// Cuts a cell into units (see the module docs). A function of the cell, `modulus` and the code
/// only.
fn plan(layouts: &[Layout], modulus: u64, budget: &Budget) -> Result<Plan, String> {
    let target = target_units(modulus);
    let mut fillers: Vec<Filler> = Vec::with_capacity(layouts.len());
    for (s, lay) in layouts.iter().enumerate() {
        match Filler::with_budget(lay, budget.clone()) {
            Some(f) => fillers.push(f),
            None => {
                return Err(format!(
                    "planning: building the layout group of shape {} of {} ({} objects, {} permutations)",
                    s + 1,
                    layouts.len(),
                    lay.shape.k,
                    lay.group_order()
                ))
            }
        }
    }
    let stopped = |fillers: &[Filler], depth: usize| {
        fillers.iter().any(|f| f.stopped).then(|| {
            format!(
                "planning: cutting the {} shapes into work units at depth {depth}",
                layouts.len()
            )
        })
    };
    let max_cells = fillers.iter().map(|f| f.n_cells()).max().unwrap_or(0);
    let mut depth = 0;
    let (mut units, mut top) = loop {
        let mut units = Vec::new();
        let mut top = vec![0u64; layouts.len()];
        for (s, filler) in fillers.iter_mut().enumerate() {
            top[s] = filler.units(depth, &mut |path| {
                units.push(Unit {
                    shape: s,
                    path: path.to_vec(),
                })
            });
        }
        if let Some(why) = stopped(&fillers, depth) {
            return Err(why);
        }
        let n_units = units.len() as u64;
        let top_nodes = top.iter().fold(0u64, |a, &t| a.saturating_add(t));
        if n_units >= target || depth >= max_cells || top_nodes >= target.saturating_mul(16) {
            break (units, top);
        }
        depth += 1;
    };
    units.clear();
    for (s, filler) in fillers.iter_mut().enumerate() {
        top[s] = filler.heavy_split_units(
            depth,
            (depth + HEAVY_EXTRA_DEPTH).max(HEAVY_MIN_DEPTH),
            HEAVY_DISTINCT,
            &mut |path| {
                units.push(Unit {
                    shape: s,
                    path: path.to_vec(),
                })
            },
        );
    }
    if let Some(why) = stopped(&fillers, depth) {
        return Err(why);
    }
    Ok(Plan { units, top, depth })
}

/// Runs part `part` of the census `census` on `threads` workers (at least one): calls `visit`
/// (when given) on every category of the part, in the order of the sequential search, and
/// `progress` after each unit and each shape of the part. With `census.verify` the checks run
/// on the categories of the part. Fails with [`EnumerateError::GroupTooLarge`] before any work
/// when a shape's layout group is beyond the filler.
///
/// Panics if `census.options.arrows > MAX_ARROWS` (callers check).
pub fn census_split(
    census: &Census,
    part: Part,
    threads: usize,
    visit: Option<Visit<'_>>,
    progress: &mut dyn FnMut(&Progress),
) -> Result<SplitReport, EnumerateError> {
    census_split_within(census, part, threads, visit, progress, &Budget::unlimited())
}

/// As [`census_split`] within `budget` (`catcheck enumerate --timeout`, `--max-nodes`): every
/// phase reads the clock (the shape list, each layout group, the plan, each worker every
/// [`crate::search::budget::CLOCK_EVERY`] search nodes, the verification), and the node limit
/// counts the search nodes of all the workers. Fails with [`EnumerateError::OutOfBudget`],
/// saying how far it got, when the budget runs out; with
/// [`EnumerateError::TablesTooLarge`] before any work when the group tables would be too big.
pub fn census_split_within(
    census: &Census,
    part: Part,
    threads: usize,
    visit: Option<Visit<'_>>,
    progress: &mut dyn FnMut(&Progress),
    budget: &Budget,
) -> Result<SplitReport, EnumerateError> {
    let opts = &census.options;
    let out_of_budget = |phase: String| EnumerateError::OutOfBudget {
        phase,
        nodes: 0,
        units_done: 0,
        units: 0,
        found: 0,
    };
    assert!(opts.arrows <= MAX_ARROWS, "at most {MAX_ARROWS} arrows");
    let start = std::time::Instant::now();
    let shs = match cell_shapes_until(opts, budget) {
        Some(shs) if !budget.expired() => shs,
        _ => return Err(out_of_budget("listing the object shapes".to_string())),
    };
    let digest = shape_digest(opts, &shs);
    let layouts: Vec<Layout> = shs.iter().map(Layout::new).collect();
    let mut stats = Stats::default();
    for sh in &shs {
        stats.by_objects.insert(sh.k, 0);
        stats.skeletal_by_objects.insert(sh.k, 0);
    }
    check_groups(&shs, &layouts)?;
    let plan = plan(&layouts, part.modulus, budget).map_err(out_of_budget)?;
    let total_units = plan.units.len() as u64;
    let top = plan.top;
    let depth = plan.depth;
    let units: Vec<Unit> = plan
        .units
        .into_iter()
        .enumerate()
        .filter(|(u, _)| part.owns(*u as u64))
        .map(|(_, u)| u)
        .collect();
    for (s, &t) in top.iter().enumerate() {
        if part.owns(s as u64) {
            stats.shapes += 1;
            stats.nodes += t;
        }
    }
    let threads = threads.max(1);
    let workers = Workers {
        census,
        units: &units,
        layouts: &layouts,
        budget,
        collect: visit.is_some(),
        next: AtomicUsize::new(0),
        halt: AtomicBool::new(false),
        unit_nodes: AtomicU64::new(0),
        plan_nodes: stats.nodes,
    };
    let mut merger = Merger::new(&shs, &units, part, stats, visit, progress);
    std::thread::scope(|scope| {
        let (tx, rx) = std::sync::mpsc::channel::<(usize, UnitResult)>();
        for _ in 0..threads.min(units.len().max(1)) {
            let tx = tx.clone();
            let workers = &workers;
            scope.spawn(move || workers.work(tx));
        }
        drop(tx);
        let mut pending: BTreeMap<usize, UnitResult> = BTreeMap::new();
        let mut flushed = 0usize;
        let mut any_stopped = false;
        for (i, r) in rx {
            any_stopped |= r.stopped;
            pending.insert(i, r);
            while let Some(r) = pending.remove(&flushed) {
                merger.flush(flushed, r);
                flushed += 1;
            }
        }
        merger.finish(any_stopped || workers.halt.load(Ordering::Relaxed));
    });
    let enumeration = start.elapsed();
    if let Some(e) = merger.error {
        return Err(e);
    }
    let stats = merger.stats;
    let verified = if census.verify {
        Some(verify_skeletons(
            census,
            &merger.forms,
            &merger.skeleton_forms,
            &stats,
            units.len() as u64,
            budget,
        )?)
    } else {
        None
    };
    Ok(SplitReport {
        report: CensusReport {
            stats,
            verified,
            enumeration,
        },
        part,
        split: Split {
            digest,
            depth,
            units: total_units,
        },
        units_in_part: units.len() as u64,
    })
}

/// Before any work in [`census_split_within`]: every shape's layout group must be within the
/// filler ([`EnumerateError::GroupTooLarge`]), and the size of the group tables, from the
/// shapes alone, before any is built, within [`super::fill::MAX_GROUP_BYTES`]
/// ([`EnumerateError::TablesTooLarge`]).
fn check_groups(shs: &[Shape], layouts: &[Layout]) -> Result<(), EnumerateError> {
    for (s, lay) in layouts.iter().enumerate() {
        let order = lay.group_order();
        if order > super::fill::MAX_GROUP as u128 {
            return Err(EnumerateError::GroupTooLarge {
                objects: shs[s].k,
                order,
            });
        }
    }
    let mut total: u128 = 0;
    let mut largest = (0usize, 0u128);
    for (s, lay) in layouts.iter().enumerate() {
        let b = super::fill::table_bytes(lay);
        total = total.saturating_add(b);
        if b > largest.1 {
            largest = (shs[s].k, b);
        }
    }
    if largest.1 > super::fill::MAX_GROUP_BYTES || total > super::fill::MAX_GROUP_BYTES {
        return Err(EnumerateError::TablesTooLarge {
            objects: largest.0,
            bytes: largest.1,
            total,
        });
    }
    Ok(())
}

/// What the worker threads of [`census_split_within`] share: the units of the part, the
/// layouts, the work queue and the limits.
struct Workers<'a> {
    census: &'a Census,
    units: &'a [Unit],
    layouts: &'a [Layout],
    budget: &'a Budget,
    /// Whether the categories are kept for the visitor.
    collect: bool,
    /// The next unit to take.
    next: AtomicUsize,
    /// Set by the worker that sees the budget run out: the others stop at their next unit.
    halt: AtomicBool,
    /// The search nodes of the units started so far (for the node limit across workers).
    unit_nodes: AtomicU64,
    /// The search nodes above the units (counted against the node limit first).
    plan_nodes: u64,
}

impl Workers<'_> {
    /// One worker: takes units from the queue until there are none left or the budget runs
    /// out (it then sets `halt`), runs each on a filler of its shape (kept while the shape
    /// stays the same) within what is left of the node limit, and sends each unit's result,
    /// with its index, to the calling thread.
    fn work(&self, tx: std::sync::mpsc::Sender<(usize, UnitResult)>) {
        let (census, budget, collect) = (self.census, self.budget, self.collect);
        let mut cache: Option<(usize, Filler)> = None;
        loop {
            if self.halt.load(Ordering::Relaxed) {
                break;
            }
            let i = self.next.fetch_add(1, Ordering::Relaxed);
            let Some(unit) = self.units.get(i) else {
                break;
            };
            let stop = |i: usize, tx: &std::sync::mpsc::Sender<(usize, UnitResult)>| {
                self.halt.store(true, Ordering::Relaxed);
                let r = UnitResult {
                    stopped: true,
                    ..UnitResult::default()
                };
                let _ = tx.send((i, r));
            };
            if cache.as_ref().is_none_or(|(s, _)| *s != unit.shape) {
                drop(cache.take()); // the old tables go before the new are built
                match Filler::with_budget(&self.layouts[unit.shape], budget.clone()) {
                    Some(f) => cache = Some((unit.shape, f)),
                    None => {
                        stop(i, &tx);
                        break;
                    }
                }
            }
            let (_, filler) = cache.as_mut().expect("just set");
            // The node limit: what the units started so far have not used.
            let used = self
                .plan_nodes
                .saturating_add(self.unit_nodes.load(Ordering::Relaxed));
            let mut b = budget.clone();
            if let Some(m) = budget.max_nodes {
                if used >= m {
                    stop(i, &tx);
                    break;
                }
                b.max_nodes = Some(filler.nodes.saturating_add(m - used));
            }
            filler.set_budget(b);
            let lay = &self.layouts[unit.shape];
            let mut r = UnitResult::default();
            let before = filler.nodes;
            filler.run_unit(&unit.path, &mut |tab| {
                let s = super::is_skeletal(lay, tab);
                if s {
                    r.skel += 1;
                }
                if census.options.skeletal && !s {
                    return;
                }
                r.count += 1;
                if r.error.is_some() {
                    return;
                }
                let found = super::Found {
                    layout: lay,
                    table: tab,
                    skeletal: s,
                };
                let c = match found.category() {
                    Ok(c) => c,
                    Err(e) => {
                        r.error = Some(EnumerateError::NotACategory(e));
                        return;
                    }
                };
                if census.verify {
                    let f = form(&c).and_then(|f| {
                        let sk = crate::search::skeleton::skeleton(&c)
                            .map_err(EnumerateError::Skeleton)?;
                        let size = (sk.category.n_arrows(), sk.category.n_objects());
                        Ok((f, form(&sk.category)?, size))
                    });
                    match f {
                        Ok((form, skeleton, size)) => r.forms.push(UnitForm {
                            form,
                            skeleton,
                            size,
                            line: crate::theory::table::to_line(&c),
                        }),
                        Err(e) => {
                            r.error = Some(e);
                            return;
                        }
                    }
                }
                if collect {
                    r.cats.push(c);
                }
            });
            r.nodes = filler.nodes - before;
            self.unit_nodes.fetch_add(r.nodes, Ordering::Relaxed);
            if filler.stopped {
                r.stopped = true;
                self.halt.store(true, Ordering::Relaxed);
                let _ = tx.send((i, r));
                break;
            }
            if tx.send((i, r)).is_err() {
                break;
            }
        }
    }
}

/// The calling thread's side of [`census_split_within`]: takes the units' results in unit
/// order, adds up their counts, checks their forms, hands their categories to the visitor and
/// reports the progress.
struct Merger<'a, 'v> {
    shs: &'a [Shape],
    units: &'a [Unit],
    part: Part,
    /// The number of units of this part.
    part_units: u64,
    visit: Option<Visit<'v>>,
    progress: &'a mut dyn FnMut(&Progress),
    stats: Stats,
    /// The first error of a unit (or the budget running out).
    error: Option<EnumerateError>,
    /// The first error of the visitor.
    emit_error: Option<EnumerateError>,
    forms: HashSet<Vec<u8>>,
    skeleton_forms: BTreeMap<(usize, usize), HashSet<Vec<u8>>>,
    shape_done: Vec<bool>,
    /// The units of each shape not yet merged.
    remaining: Vec<usize>,
    /// For each object number, the shapes of this part done and in all, for the progress calls.
    per_k: BTreeMap<usize, (usize, usize)>,
    /// The first shape not yet reported finished.
    s_next: usize,
    units_done: u64,
    found: u64,
    /// The unit in which the budget ran out.
    stopped_at: Option<usize>,
}

impl<'a, 'v> Merger<'a, 'v> {
    /// The merger of the units `units` of part `part`, from `stats` (the counts of the plan).
    fn new(
        shs: &'a [Shape],
        units: &'a [Unit],
        part: Part,
        stats: Stats,
        visit: Option<Visit<'v>>,
        progress: &'a mut dyn FnMut(&Progress),
    ) -> Self {
        // The last unit of each shape in this part, for the progress calls.
        let mut per_k: BTreeMap<usize, (usize, usize)> = BTreeMap::new();
        for (s, sh) in shs.iter().enumerate() {
            if part.owns(s as u64) {
                per_k.entry(sh.k).or_default().1 += 1;
            }
        }
        // Shapes of this part with no unit of this part are done from the start, in order.
        let mut remaining = vec![0usize; shs.len()];
        for u in units {
            remaining[u.shape] += 1;
        }
        Merger {
            shs,
            units,
            part,
            part_units: units.len() as u64,
            visit,
            progress,
            stats,
            error: None,
            emit_error: None,
            forms: HashSet::new(),
            skeleton_forms: BTreeMap::new(),
            shape_done: vec![false; shs.len()],
            remaining,
            per_k,
            s_next: 0,
            units_done: 0,
            found: 0,
            stopped_at: None,
        }
    }

    /// Reports the end of shape `s` (`shape_end`), or a unit of shape `s` done.
    fn report(&mut self, s: usize, shape_end: bool) {
        if shape_end {
            if !self.part.owns(s as u64) || self.shape_done[s] {
                return;
            }
            self.shape_done[s] = true;
            self.per_k.get_mut(&self.shs[s].k).expect("counted above").0 += 1;
        }
        let (shapes_done, shapes) = self.per_k.get(&self.shs[s].k).copied().unwrap_or_default();
        (self.progress)(&Progress {
            objects: self.shs[s].k,
            shapes_done,
            shapes,
            units_done: self.units_done,
            units: self.part_units,
            found: self.found,
        });
    }

    /// Merges the result `r` of unit `i` (the units come in order).
    fn flush(&mut self, i: usize, r: UnitResult) {
        if r.stopped || self.stopped_at.is_some() {
            // The budget ran out in this unit: it and the units after it are not counted.
            self.stopped_at.get_or_insert(i);
            return;
        }
        let sh = self.units[i].shape;
        // Shapes before this unit's shape are finished.
        while self.s_next < sh {
            self.report(self.s_next, true);
            self.s_next += 1;
        }
        let k = self.shs[sh].k;
        *self.stats.by_objects.get_mut(&k).expect("inserted") += r.count;
        *self
            .stats
            .skeletal_by_objects
            .get_mut(&k)
            .expect("inserted") += r.skel;
        self.stats.nodes += r.nodes;
        if self.error.is_some() || self.emit_error.is_some() {
            return;
        }
        if let Some(e) = r.error {
            self.error = Some(e);
            return;
        }
        for UnitForm {
            form: f,
            skeleton: sk,
            size,
            line,
        } in r.forms
        {
            if !self.forms.insert(f) {
                self.error = Some(EnumerateError::DuplicateForm(line));
                return;
            }
            self.skeleton_forms.entry(size).or_default().insert(sk);
        }
        if let Some(v) = self.visit.as_mut() {
            for c in &r.cats {
                if let Err(e) = v(c) {
                    self.emit_error = Some(EnumerateError::Visit(e));
                    return;
                }
            }
        }
        self.remaining[sh] -= 1;
        self.units_done += 1;
        self.found += r.count;
        if self.remaining[sh] == 0 {
            self.report(sh, true);
            self.s_next = sh + 1;
        } else {
            self.report(sh, false);
        }
    }

    /// After the last result: with `stopped` (the budget ran out somewhere) the error says how
    /// far the run got in order; otherwise the shapes left are reported finished. The error
    /// of the run, if any, is left in `error`.
    fn finish(&mut self, stopped: bool) {
        if stopped {
            // Units after a stopped one may have finished: only those in order before it count.
            if self.error.is_none() && self.emit_error.is_none() {
                let (units_done, part_units, found) =
                    (self.units_done, self.part_units, self.found);
                self.error = Some(EnumerateError::OutOfBudget {
                    phase: format!(
                        "enumerating: {units_done} of {part_units} work units finished in order, \
                        {found} categories counted in them"
                    ),
                    nodes: self.stats.nodes,
                    units_done,
                    units: part_units,
                    found,
                });
            }
        } else {
            while self.s_next < self.shs.len() {
                self.report(self.s_next, true);
                self.s_next += 1;
            }
        }
        if self.error.is_none() {
            self.error = self.emit_error.take();
        }
    }
}

/// `--verify` after the enumeration of [`census_split_within`]: every skeleton met (`skeleton_forms`,
/// by numbers of arrows and objects) is among the skeletal categories of its size (this run's
/// `forms` for the cell's own number of arrows, a census within `budget` for fewer), else
/// [`EnumerateError::SkeletonsMissing`].
fn verify_skeletons(
    census: &Census,
    forms: &HashSet<Vec<u8>>,
    skeleton_forms: &BTreeMap<(usize, usize), HashSet<Vec<u8>>>,
    stats: &Stats,
    n_units: u64,
    budget: &Budget,
) -> Result<Verified, EnumerateError> {
    let opts = &census.options;
    let mut missing = 0;
    for (&(m, k), sks) in skeleton_forms {
        missing += if m == opts.arrows {
            // A skeleton with as many arrows is the category itself, of this run.
            sks.iter().filter(|f| !forms.contains(*f)).count()
        } else {
            let Some(skeletal) = skeletal_forms(m, k, budget)? else {
                return Err(EnumerateError::OutOfBudget {
                    phase: format!(
                        "verifying: enumerating the skeletal categories with {m} arrows and {k} \
                        objects, to find the skeletons among them"
                    ),
                    nodes: stats.nodes,
                    units_done: n_units,
                    units: n_units,
                    found: stats.by_objects.values().sum(),
                });
            };
            sks.iter().filter(|f| !skeletal.contains(*f)).count()
        };
    }
    if missing > 0 {
        return Err(EnumerateError::SkeletonsMissing(missing));
    }
    Ok(Verified {
        distinct_forms: forms.len(),
        distinct_skeletons: skeleton_forms.values().map(HashSet::len).sum(),
    })
}

/// The counts of one part (or of a merged cell), as `catcheck enumerate --json` prints them and
/// `catcheck enumerate merge` reads them back.
#[derive(Debug, Clone, PartialEq)]
pub struct PartSummary {
    /// The cell.
    pub options: Options,
    /// The part.
    pub part: Part,
    /// How the cell was cut.
    pub split: Split,
    /// The counts (shapes and search nodes as attributed in the module docs).
    pub stats: Stats,
    /// Seconds of the enumeration (for a merge, the sum over the parts).
    pub seconds: f64,
}

impl PartSummary {
    /// The summary of a run of [`census_split`].
    pub fn of(options: &Options, r: &SplitReport) -> PartSummary {
        PartSummary {
            options: options.clone(),
            part: r.part,
            split: r.split,
            stats: r.report.stats.clone(),
            seconds: r.report.enumeration.as_secs_f64(),
        }
    }

    /// The JSON keys of the part (counts as decimal strings, as elsewhere in catcheck):
    /// `arrows`, `objects`, `skeletal_only`, `monoids`, `count`, `by_objects`,
    /// `skeletal_count`, `skeletal_by_objects`, `shapes`, `nodes`, `seconds`,
    /// `part` (`{"res", "mod"}`), `digest`, `split` (`{"depth", "units"}`).
    pub fn to_json(&self) -> serde_json::Map<String, serde_json::Value> {
        use serde_json::json;
        let s = &self.stats;
        let strs = |m: &BTreeMap<usize, u64>| -> serde_json::Value {
            m.iter()
                .map(|(k, v)| (k.to_string(), json!(v.to_string())))
                .collect::<serde_json::Map<_, _>>()
                .into()
        };
        let v = json!({
            "arrows": self.options.arrows,
            "objects": self.options.objects,
            "skeletal_only": self.options.skeletal,
            "monoids": self.options.objects == Some(1),
            "count": s.total().to_string(),
            "by_objects": strs(&s.by_objects),
            "skeletal_count": s.skeletal_total().to_string(),
            "skeletal_by_objects": strs(&s.skeletal_by_objects),
            "shapes": s.shapes,
            "nodes": s.nodes.to_string(),
            "seconds": self.seconds,
            "part": {"res": self.part.res, "mod": self.part.modulus},
            "digest": self.split.digest_hex(),
            "split": {"depth": self.split.depth, "units": self.split.units},
        });
        match v {
            serde_json::Value::Object(m) => m,
            _ => unreachable!("an object literal"),
        }
    }

    /// Reads the keys of [`PartSummary::to_json`] back (as the document [`PartSummary::read`]
    /// reads), and checks them against one another as it does.
    pub fn from_json(v: &serde_json::Value) -> Result<PartSummary, BadSummary> {
        let text = v.to_string();
        let doc = crate::theory::tape::parse(&text, None)
            .map_err(|e| BadSummary::contradicts("(root)", e.message))?;
        PartSummary::from_doc(doc.root())
    }

    /// Reads a part file's text: the whole text is one JSON document, or its last line is (the
    /// `--json` output of `catcheck enumerate --part`, or a log that ends with it). The document
    /// has at most [`MAX_PART_BYTES`] bytes besides white space (a part has about one
    /// thousand); it is read by the theory reader, after the white space outside its strings is
    /// dropped, and every 1 MiB of the text looks at the deadline and the stop flag of
    /// `limits` ([`PartFileError::Stopped`]). The keys are those of [`PART_KEYS`], each of its
    /// type, and they must agree with one another and with the cell ([`PartSummary::check`]).
    pub fn read(text: &str, limits: &ReadLimits) -> Result<PartSummary, PartFileError> {
        let parse = |t: &str| -> Result<Option<crate::theory::tape::Doc>, PartFileError> {
            let Some(t) = compact(t, limits)? else {
                return Ok(None);
            };
            match crate::theory::tape::parse_with(&t, Some(PART_KEYS), &mut &*limits) {
                Ok(doc) => Ok(Some(doc)),
                Err(_) if limits.expired() => Err(PartFileError::Stopped),
                Err(e) if e.kind == crate::theory::ErrorKind::OutOfTime => {
                    Err(PartFileError::Stopped)
                }
                Err(e) => Err(PartFileError::of_json(e)),
            }
        };
        let doc = match parse(text) {
            Ok(Some(doc)) => doc,
            Err(PartFileError::Stopped) => return Err(PartFileError::Stopped),
            whole => {
                let last = last_line(text);
                if last.len() == text.len() {
                    return Err(whole.err().unwrap_or(PartFileError::TooLarge));
                }
                match parse(last)? {
                    Some(doc) => doc,
                    None => return Err(PartFileError::TooLarge),
                }
            }
        };
        PartSummary::from_doc(doc.root()).map_err(PartFileError::Bad)
    }

    /// The part in a parsed document (see [`PartSummary::read`]).
    fn from_doc(v: Json<'_>) -> Result<PartSummary, BadSummary> {
        let bad = |key: &str| BadSummary::malformed(key);
        let root = v.as_object().ok_or_else(|| bad("(root)"))?;
        if let Some(k) = root.keys().find(|k| !PART_KEYS.contains(k)) {
            return Err(BadSummary::contradicts(
                k,
                "not a key of a part".to_string(),
            ));
        }
        let uint = |v: Json<'_>, key: &str| -> Result<u64, BadSummary> {
            if let Some(x) = v.as_u64() {
                return Ok(x);
            }
            match v.as_str() {
                Some(s) if !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit()) => {
                    s.parse().map_err(|_| bad(key))
                }
                _ => Err(bad(key)),
            }
        };
        fn get<'a>(o: Object<'a>, key: &str, path: &str) -> Result<Json<'a>, BadSummary> {
            o.get(key).ok_or_else(|| BadSummary::malformed(path))
        }
        let key = |key: &str| get(root, key, key);
        let small = |v: Json<'_>, key: &str| -> Result<usize, BadSummary> {
            usize::try_from(uint(v, key)?).map_err(|_| bad(key))
        };
        let map = |k: &str| -> Result<BTreeMap<usize, u64>, BadSummary> {
            let o = key(k)?.as_object().ok_or_else(|| bad(k))?;
            let mut m = BTreeMap::new();
            for (name, x) in o.iter() {
                let path = format!("{k}.{name}");
                let n = match name.bytes().all(|b| b.is_ascii_digit()) {
                    true => name.parse::<usize>().map_err(|_| bad(&path))?,
                    false => return Err(bad(&path)),
                };
                m.insert(n, uint(x, &path)?);
            }
            Ok(m)
        };
        let sub = |k: &str, keys: [&str; 2]| -> Result<[u64; 2], BadSummary> {
            let o = key(k)?.as_object().ok_or_else(|| bad(k))?;
            if let Some(x) = o.keys().find(|x| !keys.contains(x)) {
                return Err(BadSummary::contradicts(
                    &format!("{k}.{x}"),
                    "not a key of a part".to_string(),
                ));
            }
            let one = |x: &str| {
                let path = format!("{k}.{x}");
                uint(get(o, x, &path)?, &path)
            };
            Ok([one(keys[0])?, one(keys[1])?])
        };
        let arrows = small(key("arrows")?, "arrows")?;
        let objects_v = key("objects")?;
        let objects = match objects_v.is_null() {
            true => None,
            false => Some(small(objects_v, "objects")?),
        };
        let skeletal = key("skeletal_only")?
            .as_bool()
            .ok_or_else(|| bad("skeletal_only"))?;
        let monoids = key("monoids")?.as_bool().ok_or_else(|| bad("monoids"))?;
        let [res, modulus] = sub("part", ["res", "mod"])?;
        let part =
            Part::new(res, modulus).map_err(|e| BadSummary::contradicts("part", e.to_string()))?;
        let digest = key("digest")?
            .as_str()
            .filter(|d| d.len() == 16 && d.bytes().all(|b| b.is_ascii_hexdigit()))
            .and_then(|d| u64::from_str_radix(d, 16).ok())
            .ok_or_else(|| bad("digest"))?;
        let [depth, units] = sub("split", ["depth", "units"])?;
        let seconds = match key("seconds")?.view() {
            JsonRef::Number(x) => x.as_f64(),
            _ => None,
        }
        .ok_or_else(|| bad("seconds"))?;
        if let Some(x) = root.get("verified") {
            x.as_bool().ok_or_else(|| bad("verified"))?;
        }
        if let Some(x) = root.get("catcheck_version") {
            x.as_str().ok_or_else(|| bad("catcheck_version"))?;
        }
        if let Some(x) = root.get("command") {
            x.as_str()
                .filter(|c| ["enumerate", "enumerate merge"].contains(c))
                .ok_or_else(|| bad("command"))?;
        }
        if let Some(x) = root.get("merge_checked") {
            let a = x.as_array().ok_or_else(|| bad("merge_checked"))?;
            if a.iter().any(|c| c.as_str().is_none()) {
                return Err(bad("merge_checked"));
            }
        }
        let summary = PartSummary {
            options: Options {
                arrows,
                objects,
                skeletal,
            },
            part,
            split: Split {
                digest,
                depth: usize::try_from(depth).map_err(|_| bad("split.depth"))?,
                units,
            },
            stats: Stats {
                by_objects: map("by_objects")?,
                skeletal_by_objects: map("skeletal_by_objects")?,
                shapes: uint(key("shapes")?, "shapes")?,
                nodes: uint(key("nodes")?, "nodes")?,
            },
            seconds,
        };
        if monoids != (objects == Some(1)) {
            return Err(BadSummary::contradicts(
                "monoids",
                format!("{monoids}, but objects is {objects:?}"),
            ));
        }
        summary.check()?;
        for (k, total, mut sum) in [
            ("count", key("count")?, summary.stats.by_objects.values()),
            (
                "skeletal_count",
                key("skeletal_count")?,
                summary.stats.skeletal_by_objects.values(),
            ),
        ] {
            let total = uint(total, k)?;
            let sum = sum.try_fold(0u64, |a, &c| a.checked_add(c));
            if sum != Some(total) {
                let by = if k == "count" {
                    "by_objects"
                } else {
                    "skeletal_by_objects"
                };
                return Err(BadSummary::contradicts(
                    k,
                    format!(
                        "{total}, but the counts of {by} add up to {}",
                        sum.map_or("more than 2^64 - 1".to_string(), |s| s.to_string())
                    ),
                ));
            }
        }
        Ok(summary)
    }

    /// Checks what follows from the cell alone, without listing its shapes: at most
    /// [`MAX_ARROWS`] arrows, at most as many objects as arrows; the same object numbers in
    /// `by_objects` and `skeletal_by_objects`, each at most the number of arrows (and at least 1
    /// when there are arrows), only `objects` itself when it is given; per object number the
    /// skeletal count at most the count (equal with `skeletal_only`, for one object, where every
    /// category is a monoid and skeletal, and for as many objects as arrows, where the one
    /// category is discrete), and at most one category with as many objects as arrows; the
    /// counts adding up within 64 bits; `seconds` finite and not negative; the split depth at
    /// most the number of cells of a table, `arrows²`.
    pub fn check(&self) -> Result<(), BadSummary> {
        let (o, s) = (&self.options, &self.stats);
        let n = o.arrows;
        let no = |key: &str, why: String| Err(BadSummary::contradicts(key, why));
        if n > MAX_ARROWS {
            return no(
                "arrows",
                format!("{n}, but a cell has at most {MAX_ARROWS}"),
            );
        }
        if let Some(k) = o.objects.filter(|&k| k > n) {
            return no(
                "objects",
                format!("{k}, but a category with {n} arrows has at most {n} objects"),
            );
        }
        if !s.by_objects.keys().eq(s.skeletal_by_objects.keys()) {
            return no(
                "skeletal_by_objects",
                "its object numbers are not those of by_objects".to_string(),
            );
        }
        for (&k, &c) in &s.by_objects {
            let sk = s.skeletal_by_objects[&k];
            let at = format!("by_objects.{k}");
            if k > n || (k == 0 && n > 0) || o.objects.is_some_and(|x| x != k) {
                return no(
                    &at,
                    format!(
                        "a count for {k} objects in the cell of {n} arrows and {} objects",
                        o.objects
                            .map_or("any number of".to_string(), |x| x.to_string())
                    ),
                );
            }
            let equal = o.skeletal || k == 1 || k == n;
            if sk > c || (equal && sk != c) {
                let why = if o.skeletal {
                    "with skeletal_only the counts are of skeletal categories"
                } else if k == 1 {
                    "every category with one object is skeletal"
                } else if k == n {
                    "the category with as many objects as arrows is discrete, and skeletal"
                } else {
                    "the skeletal categories are among the categories"
                };
                return no(
                    &format!("skeletal_by_objects.{k}"),
                    format!("{sk} skeletal of {c} categories, but {why}"),
                );
            }
            if k == n && c > 1 {
                return no(
                    &at,
                    format!("{c}, but there is one category with {n} arrows and {n} objects"),
                );
            }
        }
        for (k, m) in [
            ("count", &s.by_objects),
            ("skeletal_count", &s.skeletal_by_objects),
        ] {
            if m.values()
                .try_fold(0u64, |a, &c| a.checked_add(c))
                .is_none()
            {
                return no(k, "the counts add up to more than 2^64 - 1".to_string());
            }
        }
        if !(self.seconds.is_finite() && self.seconds >= 0.0) {
            return no("seconds", format!("{}, not a duration", self.seconds));
        }
        if self.split.depth > n * n {
            return no(
                "split.depth",
                format!(
                    "{}, but a table of {n} arrows has {} cells",
                    self.split.depth,
                    n * n
                ),
            );
        }
        Ok(())
    }
}

/// The most bytes of a part's JSON document besides white space ([`PartSummary::read`]): 1 MiB,
/// a thousand times those of a part.
pub const MAX_PART_BYTES: usize = 1 << 20;

/// `text` without the JSON white space outside its strings (which does not change what a JSON
/// document means), or `None` when more than [`MAX_PART_BYTES`] bytes are left; the deadline
/// of `limits` is looked at every 1 MiB.
fn compact(text: &str, limits: &ReadLimits) -> Result<Option<String>, PartFileError> {
    let mut out: Vec<u8> = Vec::new();
    let (mut in_string, mut escaped) = (false, false);
    for chunk in text.as_bytes().chunks(1 << 20) {
        if limits.expired() {
            return Err(PartFileError::Stopped);
        }
        for &b in chunk {
            if in_string {
                if escaped {
                    escaped = false;
                } else if b == b'\\' {
                    escaped = true;
                } else if b == b'"' {
                    in_string = false;
                }
            } else if matches!(b, b' ' | b'\t' | b'\n' | b'\r') {
                continue;
            } else if b == b'"' {
                in_string = true;
            }
            if out.len() == MAX_PART_BYTES {
                return Ok(None);
            }
            out.push(b);
        }
    }
    // Only ASCII bytes were dropped, so the rest is still UTF-8.
    Ok(String::from_utf8(out).ok())
}

/// The last line of `text`, as `str::lines` gives it (a final line ending is not a line).
fn last_line(text: &str) -> &str {
    let t = text.strip_suffix('\n').unwrap_or(text);
    let t = t
        .strip_suffix('\r')
        .filter(|_| t.len() < text.len())
        .unwrap_or(t);
    let line = t.rsplit('\n').next().unwrap_or("");
    line.strip_suffix('\r').unwrap_or(line)
}

/// The keys a part's document may have: those of [`PartSummary::to_json`], and `verified`,
/// `catcheck_version`, `command` of the program's output and `merge_checked` of a merge's.
pub const PART_KEYS: &[&str] = &[
    "arrows",
    "objects",
    "skeletal_only",
    "monoids",
    "count",
    "by_objects",
    "skeletal_count",
    "skeletal_by_objects",
    "shapes",
    "nodes",
    "seconds",
    "part",
    "digest",
    "split",
    "verified",
    "catcheck_version",
    "command",
    "merge_checked",
];

/// Why [`PartSummary::read`] did not read a part file.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum PartFileError {
    /// No JSON document: neither the text nor its last line is JSON.
    NotJson,
    /// The JSON reader refused the document (a duplicate key, a document too large).
    Json(crate::theory::TheoryError),
    /// The deadline of the read passed, or its stop flag was set.
    Stopped,
    /// Neither the text nor its last line has at most [`MAX_PART_BYTES`] bytes besides white
    /// space.
    TooLarge,
    /// The document is not a part, or a part that contradicts itself.
    Bad(BadSummary),
}

impl PartFileError {
    fn of_json(e: crate::theory::TheoryError) -> PartFileError {
        match e.kind {
            crate::theory::ErrorKind::Syntax => PartFileError::NotJson,
            _ => PartFileError::Json(e),
        }
    }
}

impl fmt::Display for PartFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PartFileError::NotJson => write!(f, "not the --json output of a part"),
            PartFileError::Json(e) => write!(f, "{e}"),
            PartFileError::Stopped => write!(f, "the read was stopped"),
            PartFileError::TooLarge => write!(
                f,
                "not the --json output of a part (a part's JSON has at most {MAX_PART_BYTES} \
                bytes besides white space)"
            ),
            PartFileError::Bad(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for PartFileError {}

/// A part summary with a key missing or of the wrong type, or whose values contradict one
/// another or the cell.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct BadSummary {
    /// The key.
    pub key: String,
    /// For a key that is present and well formed: how its value contradicts the others.
    pub contradiction: Option<String>,
}

impl BadSummary {
    fn malformed(key: &str) -> BadSummary {
        BadSummary {
            key: key.to_string(),
            contradiction: None,
        }
    }

    fn contradicts(key: &str, why: String) -> BadSummary {
        BadSummary {
            key: key.to_string(),
            contradiction: Some(why),
        }
    }
}

impl fmt::Display for BadSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.contradiction {
            None => write!(
                f,
                "not the JSON of a part of `catcheck enumerate` (key {:?} missing or malformed)",
                self.key
            ),
            Some(why) => write!(
                f,
                "not a consistent part of `catcheck enumerate`: {}: {why}",
                self.key
            ),
        }
    }
}

impl std::error::Error for BadSummary {}

/// Why [`merge`] refused its parts. Each names the file and the part.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum MergeError {
    /// No part given.
    Empty,
    /// A part is missing.
    Missing {
        /// The part.
        part: Part,
    },
    /// A part was given twice.
    Duplicate {
        /// The part.
        part: Part,
        /// The first file with it.
        first: String,
        /// The second file with it.
        file: String,
    },
    /// A part of another cell, modulus, shape list or split than the first file.
    Mismatch {
        /// The file.
        file: String,
        /// Its part.
        part: Part,
        /// What differs (`cell`, `MOD`, `digest`, `split`), with both values.
        what: String,
        /// The first file, the reference.
        first: String,
    },
    /// A part whose values contradict themselves or the cell ([`PartSummary::check`]), or the
    /// shape list of the cell as this catcheck lists it.
    Inconsistent {
        /// The file.
        file: String,
        /// Its part.
        part: Part,
        /// What is wrong.
        what: String,
    },
    /// The parts together contradict the cell (a sum beyond 64 bits, a count the whole cell
    /// cannot have).
    Whole {
        /// What is wrong.
        what: String,
    },
    /// The budget ran out while the cell's shapes were listed to check the parts against.
    OutOfBudget,
}

impl fmt::Display for MergeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MergeError::Empty => write!(f, "merge: no part given"),
            MergeError::Missing { part } => write!(f, "merge: part {part} is missing"),
            MergeError::Duplicate { part, first, file } => {
                write!(
                    f,
                    "merge: {file}: part {part} is duplicated (also in {first})"
                )
            }
            MergeError::Mismatch {
                file,
                part,
                what,
                first,
            } => write!(
                f,
                "merge: {file}: part {part} does not match {first}: different {what}"
            ),
            MergeError::Inconsistent { file, part, what } => {
                write!(f, "merge: {file}: part {part}: {what}")
            }
            MergeError::Whole { what } => write!(f, "merge: the parts together: {what}"),
            MergeError::OutOfBudget => write!(
                f,
                "merge: the budget ran out while listing the shapes of the cell"
            ),
        }
    }
}

impl std::error::Error for MergeError {}

fn cell_name(o: &Options) -> String {
    format!(
        "cell (arrows {}, objects {}, skeletal {})",
        o.arrows,
        o.objects.map_or("all".to_string(), |k| k.to_string()),
        o.skeletal
    )
}

/// What [`merge_within`] checked, in words, in order (`catcheck enumerate merge` prints them,
/// and its `--json` has them as `merge_checked`). The merge re-checks no category: each part
/// says its categories were checked by the kernel when they were generated.
pub const MERGE_CHECKS: [&str; 8] = [
    "each part's keys and their types",
    "each part's count and skeletal_count are the sums of its by_objects and skeletal_by_objects",
    "each part's counts per object number are within what the cell allows (object numbers at \
    most the arrows and only the cell's; skeletal at most all, equal for one object, for as many \
    objects as arrows and with skeletal_only; at most one discrete category)",
    "every part has the cell, MOD, digest and split of the first",
    "the digest is that of the cell's shape list as this catcheck lists it",
    "each part's shapes are the shapes it owns and its object numbers those of the cell's shapes",
    "the parts are 0/MOD .. MOD-1/MOD, each once",
    "the sums fit 64 bits, and the whole cell has its one discrete category",
];

/// The result of [`merge_within`].
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Merged {
    /// The summary of the whole cell (part `0/1`; `seconds` the sum over the parts).
    pub summary: PartSummary,
    /// What was checked ([`MERGE_CHECKS`]).
    pub checked: &'static [&'static str],
}

/// [`merge_within`] without limits: the summary of the whole cell.
pub fn merge(parts: &[(String, PartSummary)]) -> Result<PartSummary, MergeError> {
    merge_within(parts, &Budget::unlimited()).map(|m| m.summary)
}

/// Sums the parts `0/MOD .. MOD-1/MOD` of one cell (each with the name of its file) into the
/// summary of the whole cell (part `0/1`; `seconds` is the sum over the parts), after the checks
/// of [`MERGE_CHECKS`]: each part against itself and the cell ([`PartSummary::check`]), the parts
/// against the first (cell, `MOD`, digest, split), the digest against the cell's shape list as
/// this catcheck lists it (within `budget`: [`MergeError::OutOfBudget`] when it runs out), each
/// part's shapes against those it owns, the parts complete and without repeats, the sums within
/// 64 bits and the one discrete category of the cell. The counts of categories cannot be
/// checked without enumerating them: the merge trusts each part for those within these bounds.
pub fn merge_within(
    parts: &[(String, PartSummary)],
    budget: &Budget,
) -> Result<Merged, MergeError> {
    let (first, p0) = parts.first().ok_or(MergeError::Empty)?;
    let mut seen: BTreeMap<u64, &str> = BTreeMap::new();
    for (file, p) in parts {
        let inconsistent = |what: String| MergeError::Inconsistent {
            file: file.clone(),
            part: p.part,
            what,
        };
        p.check().map_err(|e| inconsistent(e.to_string()))?;
        let mismatch = |what: String| MergeError::Mismatch {
            file: file.clone(),
            part: p.part,
            what,
            first: first.clone(),
        };
        if p.options.arrows != p0.options.arrows
            || p.options.objects != p0.options.objects
            || p.options.skeletal != p0.options.skeletal
        {
            return Err(mismatch(format!(
                "cell: {} vs {}",
                cell_name(&p.options),
                cell_name(&p0.options)
            )));
        }
        if p.part.modulus != p0.part.modulus {
            return Err(mismatch(format!(
                "MOD: {} vs {}",
                p.part.modulus, p0.part.modulus
            )));
        }
        if p.split.digest != p0.split.digest {
            return Err(mismatch(format!(
                "digest: {} vs {}",
                p.split.digest_hex(),
                p0.split.digest_hex()
            )));
        }
        if p.split != p0.split {
            return Err(mismatch(format!(
                "split: depth {} with {} units vs depth {} with {} units",
                p.split.depth, p.split.units, p0.split.depth, p0.split.units
            )));
        }
        if let Some(f) = seen.insert(p.part.res, file) {
            return Err(MergeError::Duplicate {
                part: p.part,
                first: f.to_string(),
                file: file.clone(),
            });
        }
    }
    if let Some(res) = (0..p0.part.modulus).find(|r| !seen.contains_key(r)) {
        return Err(MergeError::Missing {
            part: Part::new(res, p0.part.modulus).expect("res < mod"),
        });
    }
    // The cell's shapes as this catcheck lists them: the digest, each part's shapes and object
    // numbers.
    let opts = &p0.options;
    let shs = cell_shapes_until(opts, budget).ok_or(MergeError::OutOfBudget)?;
    let digest = shape_digest(opts, &shs);
    let ks: std::collections::BTreeSet<usize> = shs.iter().map(|s| s.k).collect();
    let n_shapes = shs.len() as u64;
    let mut stats = Stats::default();
    let mut seconds = 0.0;
    let overflow = |what: &str| MergeError::Whole {
        what: format!("the sum of the {what} is more than 2^64 - 1"),
    };
    for (file, p) in parts {
        let inconsistent = |what: String| MergeError::Inconsistent {
            file: file.clone(),
            part: p.part,
            what,
        };
        if p.split.digest != digest {
            return Err(inconsistent(format!(
                "digest {}, but this catcheck's shape list of the {} has digest {:016x} (a part \
                of another version?)",
                p.split.digest_hex(),
                cell_name(opts),
                digest
            )));
        }
        let (res, m) = (p.part.res, p.part.modulus);
        let owned = if res < n_shapes {
            (n_shapes - 1 - res) / m + 1
        } else {
            0
        };
        if p.stats.shapes != owned {
            return Err(inconsistent(format!(
                "{} shapes, but the part owns {owned} of the cell's {n_shapes}",
                p.stats.shapes
            )));
        }
        if !p.stats.by_objects.keys().eq(ks.iter()) {
            return Err(inconsistent(format!(
                "counts for the object numbers {:?}, but the cell's shapes have {:?}",
                p.stats.by_objects.keys().collect::<Vec<_>>(),
                ks
            )));
        }
        for (&k, &c) in &p.stats.by_objects {
            let e = stats.by_objects.entry(k).or_default();
            *e = e.checked_add(c).ok_or_else(|| overflow("counts"))?;
        }
        for (&k, &c) in &p.stats.skeletal_by_objects {
            let e = stats.skeletal_by_objects.entry(k).or_default();
            *e = e
                .checked_add(c)
                .ok_or_else(|| overflow("skeletal counts"))?;
        }
        stats.shapes += p.stats.shapes;
        stats.nodes = stats
            .nodes
            .checked_add(p.stats.nodes)
            .ok_or_else(|| overflow("search nodes"))?;
        seconds += p.seconds;
    }
    let whole = PartSummary {
        options: opts.clone(),
        part: Part::WHOLE,
        split: p0.split,
        stats,
        seconds,
    };
    whole.check().map_err(|e| MergeError::Whole {
        what: e.to_string(),
    })?;
    let n = opts.arrows;
    if let Some(&c) = whole.stats.by_objects.get(&n) {
        if c != 1 {
            return Err(MergeError::Whole {
                what: format!(
                    "{c} categories with {n} arrows and {n} objects, but there is one (the \
                    discrete category)"
                ),
            });
        }
    }
    Ok(Merged {
        summary: whole,
        checked: &MERGE_CHECKS,
    })
}
