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

/// A part that is not `RES/MOD` with `0 <= RES < MOD`.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct InvalidPart {
    /// The text given.
    pub given: String,
}

impl fmt::Display for InvalidPart {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "part {:?}: expected RES/MOD with 0 <= RES < MOD (e.g. 3/64)",
            self.given
        )
    }
}

impl std::error::Error for InvalidPart {}

impl Part {
    /// The whole cell, `0/1`.
    pub const WHOLE: Part = Part { res: 0, modulus: 1 };

    /// Part `res` of `modulus`, or `Err` unless `res < modulus`.
    pub fn new(res: u64, modulus: u64) -> Result<Part, InvalidPart> {
        if res < modulus {
            Ok(Part { res, modulus })
        } else {
            Err(InvalidPart {
                given: format!("{res}/{modulus}"),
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
        };
        let (r, m) = s.split_once('/').ok_or_else(bad)?;
        let r: u64 = r.trim().parse().map_err(|_| bad())?;
        let m: u64 = m.trim().parse().map_err(|_| bad())?;
        Part::new(r, m).map_err(|_| bad())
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
        if n_units >= target || depth >= max_cells || top.iter().sum::<u64>() >= 16 * target {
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
            let used = self.plan_nodes + self.unit_nodes.load(Ordering::Relaxed);
            let mut b = budget.clone();
            if let Some(m) = budget.max_nodes {
                if used >= m {
                    stop(i, &tx);
                    break;
                }
                b.max_nodes = Some(filler.nodes + (m - used));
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

    /// Reads the keys of [`PartSummary::to_json`] back.
    pub fn from_json(v: &serde_json::Value) -> Result<PartSummary, BadSummary> {
        let bad = |key: &str| BadSummary {
            key: key.to_string(),
        };
        let uint = |v: &serde_json::Value, key: &str| -> Result<u64, BadSummary> {
            match v {
                serde_json::Value::Number(x) => x.as_u64().ok_or_else(|| bad(key)),
                serde_json::Value::String(x) => x.parse().map_err(|_| bad(key)),
                _ => Err(bad(key)),
            }
        };
        let get = |key: &str| v.get(key).ok_or_else(|| bad(key));
        let map = |key: &str| -> Result<BTreeMap<usize, u64>, BadSummary> {
            let o = get(key)?.as_object().ok_or_else(|| bad(key))?;
            o.iter()
                .map(|(k, x)| Ok((k.parse().map_err(|_| bad(key))?, uint(x, key)?)))
                .collect()
        };
        let arrows = uint(get("arrows")?, "arrows")? as usize;
        let objects = match get("objects")? {
            serde_json::Value::Null => None,
            x => Some(uint(x, "objects")? as usize),
        };
        let skeletal = get("skeletal_only")?
            .as_bool()
            .ok_or_else(|| bad("skeletal_only"))?;
        let p = get("part")?;
        let res = uint(p.get("res").ok_or_else(|| bad("part.res"))?, "part.res")?;
        let modulus = uint(p.get("mod").ok_or_else(|| bad("part.mod"))?, "part.mod")?;
        let part = Part::new(res, modulus).map_err(|_| bad("part"))?;
        let digest = get("digest")?
            .as_str()
            .and_then(|d| u64::from_str_radix(d, 16).ok())
            .ok_or_else(|| bad("digest"))?;
        let sp = get("split")?;
        let depth = uint(
            sp.get("depth").ok_or_else(|| bad("split.depth"))?,
            "split.depth",
        )?;
        let units = uint(
            sp.get("units").ok_or_else(|| bad("split.units"))?,
            "split.units",
        )?;
        Ok(PartSummary {
            options: Options {
                arrows,
                objects,
                skeletal,
            },
            part,
            split: Split {
                digest,
                depth: depth as usize,
                units,
            },
            stats: Stats {
                by_objects: map("by_objects")?,
                skeletal_by_objects: map("skeletal_by_objects")?,
                shapes: uint(get("shapes")?, "shapes")?,
                nodes: uint(get("nodes")?, "nodes")?,
            },
            seconds: get("seconds")?.as_f64().ok_or_else(|| bad("seconds"))?,
        })
    }
}

/// A part summary with a key missing or of the wrong type.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct BadSummary {
    /// The key.
    pub key: String,
}

impl fmt::Display for BadSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "not the JSON of a part of `catcheck enumerate` (key {:?} missing or malformed)",
            self.key
        )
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

/// Sums the parts `0/MOD .. MOD-1/MOD` of one cell (each with the name of its file) into the
/// summary of the whole cell (part `0/1`; `seconds` is the sum over the parts). Refuses a
/// missing or duplicated part, and a part of another cell, modulus, digest or split.
pub fn merge(parts: &[(String, PartSummary)]) -> Result<PartSummary, MergeError> {
    let (first, p0) = parts.first().ok_or(MergeError::Empty)?;
    let mut seen: BTreeMap<u64, &str> = BTreeMap::new();
    let mut stats = Stats::default();
    let mut seconds = 0.0;
    for (file, p) in parts {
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
        for (&k, &c) in &p.stats.by_objects {
            *stats.by_objects.entry(k).or_default() += c;
        }
        for (&k, &c) in &p.stats.skeletal_by_objects {
            *stats.skeletal_by_objects.entry(k).or_default() += c;
        }
        stats.shapes += p.stats.shapes;
        stats.nodes += p.stats.nodes;
        seconds += p.seconds;
    }
    if let Some(res) = (0..p0.part.modulus).find(|r| !seen.contains_key(r)) {
        return Err(MergeError::Missing {
            part: Part::new(res, p0.part.modulus).expect("res < mod"),
        });
    }
    Ok(PartSummary {
        options: p0.options.clone(),
        part: Part::WHOLE,
        split: p0.split,
        stats,
        seconds,
    })
}
