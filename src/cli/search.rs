//! `catcheck functors`, `iso`, `skeleton`, `equivalence`, `funcat` and `verify`.
//!
//! Each command parses its arguments, loads its categories (checked by the kernel: an explicit
//! table that breaks the axioms is refused here with its violation), makes one library call and
//! prints the result. Every positive answer was re-checked by the kernel inside the library
//! (functors, isomorphisms, equivalences, skeletons, functor categories); a failed re-check is a
//! typed internal error, reported with exit status 2.

use super::args::{
    BudgetArgs, EquivalenceArgs, Format, FuncatArgs, FunctorsArgs, IsoArgs, SkeletonArgs,
    VerifyArgs,
};
use super::watch::Watch;
use super::{CliError, EXIT_FAILS, EXIT_HOLDS, EXIT_UNDECIDED, EXIT_USAGE};
use catcheck::core::axioms::STOP_EVERY;
use catcheck::core::thin_functor::MonotoneMap;
use catcheck::core::{
    AnyCategory, ArrowId, Category, Checked, EquivalenceWitness, FiniteCategory, Functor,
    NaturalTransformation, ObjId, Preorder,
};
use catcheck::mob::read::load_file_within;
use catcheck::mob::MobOptions;
use catcheck::progress::Bar;
use catcheck::search::candidate::CandidateError;
use catcheck::search::certificate::{
    certificate, verify_owned_until as verify_cert, CertError, Claim, Witness,
};
use catcheck::search::emit::{
    functor_map, names, thin_names, CategoryEntry, Entry, FunctorEntry, NamedFunctor as NamedMap,
    TheoryFile, ThinEntry,
};
use catcheck::search::equivalence::{compare, AnyEquivalence, CandidateMap};
use catcheck::search::funcat::{functor_category, FuncatError};
use catcheck::search::functors::{search as functor_search, Constraints};
use catcheck::search::iso::{any_isomorphism, as_preorder, AnyIso, Decision};
use catcheck::search::thin::{monotone_maps, skeleton as thin_skeleton, ThinConstraints};
use catcheck::search::{Budget, Completion, SearchError};
use catcheck::theory::spec::{resolve_in, resolve_table_within, split_entry, NamedCategory};
use catcheck::theory::{read_text_within, Body, FunctorMap, Theory};
use serde::Serialize;
use serde_json::{json, Value};
use std::collections::BTreeMap;
use std::path::Path;

/// Human output shows at most this many entries of a map.
const SHOW: usize = 6;

/// The budget of `--timeout` (0: none) and `--max-nodes`, its clock started now, before any
/// input is read: the readers are handed it too ([`super::check::start_budget`]).
pub(super) fn budget(b: &BudgetArgs) -> Result<Budget, CliError> {
    super::check::start_budget(b.timeout, b.max_nodes)
}

/// `d` with its undecided reason naming the limit of `bud` that stopped it
/// ([`Budget::name_limit`]), whatever the phase.
fn limit_named<W>(d: Decision<W>, bud: &Budget) -> Decision<W> {
    match d {
        Decision::Undecided(why) => Decision::Undecided(bud.name_limit(&why)),
        d => d,
    }
}

/// A stop predicate of the kernel's checks: the deadline of `budget` has passed (the node
/// budget counts search nodes, not the kernel's steps). Each call stands for
/// [`STOP_EVERY`] steps, shown on the progress line.
fn clock(budget: &Budget) -> impl Fn() -> bool + '_ {
    let calls = std::cell::Cell::new(0u64);
    move || {
        calls.set(calls.get() + 1);
        super::watch::steps(calls.get().saturating_mul(STOP_EVERY));
        budget.expired()
    }
}

/// Why a command's input is not there: the clock ran out while it was read or checked by the
/// kernel (the words of where and how far; the answer is undecided, exit status 3), or an
/// error (exit status 2).
pub(super) enum LoadFail {
    /// Where the clock stopped it, and the phase (`reading`, `kernel check`).
    Stopped(String, &'static str),
    /// Any other error.
    Error(CliError),
}

impl From<CliError> for LoadFail {
    fn from(e: CliError) -> Self {
        LoadFail::Error(e)
    }
}

/// The file of a category spec (`FILE#NAME`, `FILE:K`), as messages name it.
fn spec_file(spec: &str, format: Format) -> String {
    let file = spec.split_once('#').map_or(spec, |(f, _)| f);
    let file = match format {
        Format::Table => file.rsplit_once(':').map_or(file, |(f, _)| f),
        Format::Theory => file,
    };
    catcheck::theory::input_name(Path::new(file))
}

/// A reading error of `file`: [`LoadFail::Stopped`] when the reading deadline stopped it.
fn read_fail(e: catcheck::theory::TheoryError, file: &str) -> LoadFail {
    match super::check::reading_stopped(&e, file) {
        Some(r) => LoadFail::Stopped(r, "reading"),
        None => LoadFail::Error(e.into()),
    }
}

/// The undecided answer of `command` when its input was not loaded in time (exit status 3),
/// or the error: `undecided: reading FILE: ...; stopped by the time limit (--timeout T s)`,
/// with `--json` one document `{"undecided": true, "reason", "phase"}`.
fn load_failed(command: &str, json: bool, timeout: f64, e: LoadFail) -> Result<i32, CliError> {
    match e {
        LoadFail::Stopped(r, phase) => {
            let reason = format!("{r}; stopped by the time limit (--timeout {timeout} s)");
            let fields = json!({ "phase": phase });
            super::check::print_undecided(command, json, "", &reason, fields)?;
            Ok(EXIT_UNDECIDED)
        }
        LoadFail::Error(e) => Err(e),
    }
}

/// Reads a theory file within `budget` ([`budget`]).
pub(super) fn load_theory(file: &str, budget: &Budget) -> Result<Theory, LoadFail> {
    load_file_within(Path::new(file), &MobOptions::default(), budget)
        .map_err(|e| read_fail(e, &catcheck::theory::input_name(Path::new(file))))
}

/// The value of a [`LoadFail`] result, or the command's answer: `load_or!(cmd, args, expr)`.
macro_rules! load_or {
    ($cmd:expr, $a:expr, $e:expr) => {
        match $e {
            Ok(v) => v,
            Err(e) => return load_failed($cmd, $a.json, $a.budget.timeout, e),
        }
    };
}

/// A category named on the command line, checked by the kernel.
pub(super) struct Loaded {
    /// How it was named (`file#name`, `file:3`).
    pub(super) label: String,
    /// The category.
    pub(super) category: Checked,
}

/// Reads and checks the category `spec`, on the clock of `budget`: the reading and the
/// kernel's check ask it.
fn load(spec: &str, format: Format, budget: &Budget) -> Result<Loaded, LoadFail> {
    let named = match format {
        Format::Theory => catcheck::mob::read::resolve_theory_owned_within(spec, budget),
        Format::Table => resolve_table_within(spec, budget),
    };
    let named = named.map_err(|e| read_fail(e, &spec_file(spec, format)))?;
    checked(named, budget)
}

/// A category of an already loaded theory, checked as [`load`] checks it.
fn load_in(t: &Theory, file: &str, name: &str, budget: &Budget) -> Result<Loaded, LoadFail> {
    checked(
        resolve_in(t, file, Some(name)).map_err(CliError::from)?,
        budget,
    )
}

/// The kernel's check, on the clock of `budget`: an explicit category that fails the axioms is
/// refused.
pub(super) fn checked(named: NamedCategory, budget: &Budget) -> Result<Loaded, LoadFail> {
    let NamedCategory { label, category } = named;
    super::watch::stage(&format!("kernel check of {label}"));
    match category.check_until(&clock(budget)) {
        Err(s) => Err(LoadFail::Stopped(
            format!("{label}: stopped in the kernel's check of the input: {s}"),
            "kernel check",
        )),
        Ok(Ok(category)) => Ok(Loaded { label, category }),
        Ok(Err(e)) => Err(LoadFail::Error(CliError(format!(
            "{label} is not a category ({}); `catcheck check` reports why",
            e.report
                .violations
                .first()
                .map(|v| v.describe(&e.table))
                .unwrap_or_default()
        )))),
    }
}

/// A library error: the message (an internal error says so), exit status 2.
fn internal(e: impl std::fmt::Display) -> CliError {
    CliError(e.to_string())
}

fn write_json(path: &Path, v: &impl Serialize) -> Result<(), CliError> {
    let text = serde_json::to_string(v).map_err(internal)?;
    catcheck::output::write_whole(path, (text + "\n").as_bytes())
        .map_err(|e| CliError(format!("{}: cannot write: {e}", path.display())))
}

fn obj_names(c: &Checked) -> Vec<String> {
    match c {
        Checked::Explicit(c) => names(c).0,
        Checked::Thin(p) => thin_names(p),
    }
}

/// The certificate writer's view of a checked category.
fn any(c: &Checked) -> AnyCategory {
    c.view().to_owned()
}

fn functor_json(src: &FiniteCategory, dst: &FiniteCategory, f: &Functor) -> NamedMap {
    functor_map(src, dst, f)
}

/// A monotone map by names (`{"objects": ..}`).
#[derive(Serialize)]
struct MonotoneJson {
    objects: BTreeMap<String, String>,
}

fn monotone_json(src: &Preorder, dst: &Preorder, f: &MonotoneMap) -> MonotoneJson {
    let (so, to) = (thin_names(src), thin_names(dst));
    MonotoneJson {
        objects: f
            .objects
            .iter()
            .enumerate()
            .map(|(x, y)| (so[x].clone(), to[y.index()].clone()))
            .collect(),
    }
}

fn nat_json(
    src: &FiniteCategory,
    dst: &FiniteCategory,
    t: &NaturalTransformation,
) -> BTreeMap<String, String> {
    let so = names(src).0;
    let ta = names(dst).1;
    t.components
        .iter()
        .enumerate()
        .map(|(x, a)| (so[x].clone(), ta[a.index()].clone()))
        .collect()
}

fn to_value(v: impl Serialize) -> Value {
    serde_json::to_value(v).unwrap_or(Value::Null)
}

fn show_map(label: &str, v: &Value) -> Result<(), CliError> {
    if let Some(m) = v.as_object() {
        // A short map is shown whole; a long one by its first SHOW pairs and a count.
        let shown = if m.len() <= 2 * SHOW { m.len() } else { SHOW };
        let items: Vec<String> = m
            .iter()
            .take(shown)
            .map(|(k, v)| format!("{k} ↦ {}", v.as_str().unwrap_or("?")))
            .collect();
        let more = if m.len() > shown {
            format!(
                ", ... ({} more; --json or --certificate gives all)",
                m.len() - shown
            )
        } else {
            String::new()
        };
        outln!("  {label}: {}{more}", items.join(", "))?;
    }
    Ok(())
}

fn show_functor(v: &Value) -> Result<(), CliError> {
    for k in ["objects", "arrows"] {
        if let Some(m) = v.get(k) {
            show_map(k, m)?;
        }
    }
    Ok(())
}

// ---------------------------------------------------------------- functors

#[allow(clippy::large_enum_variant)] // one value per run
enum Side {
    Explicit(Category, Category),
    Thin(Preorder, Preorder),
}

/// Why a thin category is expanded into a table, for the refusal message.
const WHY_MIXED: &str = "functors between a thin and an explicit category expand the thin one";
const WHY_FUNCAT: &str = "funcat builds Fun(A, B) from tables and expands a thin category";

fn expand(c: &Checked, label: &str, why: &str) -> Result<Category, CliError> {
    use catcheck::construct::{ExpandError, MAX_EXPAND_ARROWS};
    catcheck::construct::expand(c).map_err(|e| match e {
        ExpandError::TooLarge { arrows } => CliError(format!(
            "{label} is thin with {arrows} arrows; {why} into a table, which is limited to {MAX_EXPAND_ARROWS} arrows"
        )),
        e => CliError(format!("{label}: {e}")),
    })
}

fn parse_fix(fix: &str, src: &Checked, dst: &Checked) -> Result<(bool, usize, usize), CliError> {
    let Some((l, r)) = fix.split_once('=') else {
        return Err(CliError(format!("--fix {fix:?}: expected X=Y")));
    };
    let (kind, l) = if let Some(s) = l.strip_prefix("object:") {
        (Some(true), s)
    } else if let Some(s) = l.strip_prefix("arrow:") {
        (Some(false), s)
    } else {
        (None, l)
    };
    let lookup = |c: &Checked, name: &str, object: bool| -> Option<usize> {
        match c {
            Checked::Explicit(c) => {
                let (o, a) = names(c);
                let v = if object { o } else { a };
                v.iter().position(|n| n == name)
            }
            Checked::Thin(p) => {
                if object {
                    thin_names(p).iter().position(|n| n == name)
                } else {
                    None
                }
            }
        }
    };
    let object = match kind {
        Some(k) => k,
        None => lookup(src, l, true).is_some(),
    };
    let what = if object { "object" } else { "arrow" };
    let x = lookup(src, l, object).ok_or_else(|| {
        CliError(format!(
            "--fix {fix:?}: the source has no {what} named {l:?}"
        ))
    })?;
    let y = lookup(dst, r, object).ok_or_else(|| {
        CliError(format!(
            "--fix {fix:?}: the target has no {what} named {r:?}"
        ))
    })?;
    Ok((object, x, y))
}

/// What `catcheck functors` reports.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    /// The first functor found (`--all` and `--count` not given).
    First,
    /// Every functor, listed.
    All,
    /// The number of functors.
    Count,
}

impl Mode {
    fn name(self) -> &'static str {
        match self {
            Mode::First => "first",
            Mode::All => "all",
            Mode::Count => "count",
        }
    }
}

/// One functor found, by names, and its certificate.
struct FoundMap {
    json: Value,
    cert: Value,
}

/// A `--section-of` functor, read from its theory file.
fn section_of(spec: &str, bud: &Budget) -> Result<FunctorMap, LoadFail> {
    let (file, name) = split_entry(spec);
    let name = name.ok_or_else(|| {
        CliError(format!(
            "--section-of {spec:?}: expected FILE#NAME of a functor entry"
        ))
    })?;
    let t = load_theory(file, bud)?;
    let e = t
        .get(name)
        .ok_or_else(|| CliError(format!("--section-of: {file} has no entry named {name:?}")))?;
    let Body::Functor(fe) = &e.body else {
        return Err(CliError(format!(
            "--section-of: entry {name:?} is a {}, not a functor",
            e.kind()
        ))
        .into());
    };
    Ok(fe.map.clone())
}

fn section_error(e: SearchError) -> CliError {
    match e {
        SearchError::SectionNotAFunctor { .. } => CliError(format!("--section-of: {e}")),
        e => internal(e),
    }
}

/// Runs `catcheck functors`.
pub fn functors(a: FunctorsArgs) -> Result<i32, CliError> {
    let bud = budget(&a.budget)?;
    // Reading and the kernel's check; the search has a bar of its own.
    let watch = Watch::start("catcheck functors", a.json);
    let src = load_or!("functors", a, load(&a.source, a.format, &bud));
    let dst = load_or!("functors", a, load(&a.target, a.format, &bud));
    let mut fixes = Vec::new();
    for f in &a.fix {
        fixes.push(parse_fix(f, &src.category, &dst.category)?);
    }
    let section = load_or!(
        "functors",
        a,
        a.section_of
            .as_deref()
            .map(|s| section_of(s, &bud))
            .transpose()
    );
    let side = match (&src.category, &dst.category) {
        (Checked::Thin(p), Checked::Thin(q)) => Side::Thin(p.clone(), q.clone()),
        _ => Side::Explicit(
            expand(&src.category, &src.label, WHY_MIXED)?,
            expand(&dst.category, &dst.label, WHY_MIXED)?,
        ),
    };
    let mode = if a.count {
        Mode::Count
    } else if a.all {
        Mode::All
    } else {
        Mode::First
    };
    let limit = a.limit.unwrap_or(u64::MAX);
    let mut found: u64 = 0;
    let mut first: Option<FoundMap> = None;
    let mut hit_limit = false;
    let json_out = a.json;
    let want_cert = a.certificate.is_some();
    watch.finish();
    // A counter while the search runs (not with --all, which prints each functor as found).
    let bar = match mode {
        Mode::Count => Bar::counter("catcheck functors", "counting", "functors", a.json),
        Mode::First => Bar::spinner("catcheck functors", "searching", a.json),
        Mode::All => Bar::spinner("catcheck functors", "", true),
    };
    // Called with each functor the library found and re-checked; returns whether to go on.
    // A failed write of --all's output stops the search; the error is the command's.
    let mut write_failed: Option<CliError> = None;
    // The functor's JSON is built only when it is shown (the first, or every one with --all):
    // counting costs O(source) per functor, not O(target) for the names.
    let mut each = |v: &dyn Fn() -> Value, cert: &dyn Fn() -> Value| -> bool {
        found += 1;
        bar.set_position(found);
        // Built only where shown or written: the first functor's JSON is shown by the
        // first-functor mode only, its certificate written only with --certificate (for a
        // 1,500,000-object category they took 40 s and 4 GB when built in --count mode).
        let v = if (first.is_none() && mode == Mode::First) || mode == Mode::All {
            v()
        } else {
            Value::Null
        };
        if first.is_none() {
            first = Some(FoundMap {
                json: v.clone(),
                cert: if want_cert { cert() } else { Value::Null },
            });
        }
        if mode == Mode::All {
            let wrote = if json_out {
                // One JSON Lines record per functor; the summary document comes last.
                outln!(
                    "{}",
                    super::json_text("functors", &json!({"index": found - 1, "functor": v}))
                        .unwrap_or_default()
                )
            } else {
                outln!("functor {}:", found - 1).and_then(|()| show_functor(&v))
            };
            if let Err(e) = wrote {
                write_failed = Some(e);
                return false;
            }
        }
        if found >= limit {
            hit_limit = true;
            return false;
        }
        mode != Mode::First
    };
    let stats = match &side {
        Side::Explicit(c, d) => {
            let section_of = match section {
                None => None,
                Some(FunctorMap::Explicit(p)) => Some(p),
                Some(FunctorMap::Thin(_)) => {
                    return Err(CliError(
                        "--section-of: a functor between thin categories, but the search is between explicit ones".into(),
                    ))
                }
            };
            let mut cons = Constraints {
                full: a.full,
                faithful: a.faithful,
                bijective_on_objects: a.bijective_on_objects,
                section_of,
                ..Constraints::default()
            };
            for &(obj, x, y) in &fixes {
                if obj {
                    cons.fix_objects
                        .push((ObjId::from_u32(x as u32), ObjId::from_u32(y as u32)));
                } else {
                    cons.fix_arrows
                        .push((ArrowId::from_u32(x as u32), ArrowId::from_u32(y as u32)));
                }
            }
            functor_search(c, d, &cons, &bud, |f| {
                each(&|| to_value(functor_json(c, d, f)), &|| {
                    let (ca, da) = (
                        AnyCategory::Explicit(c.table().clone()),
                        AnyCategory::Explicit(d.table().clone()),
                    );
                    certificate(&ca, &da, &Witness::Functor(f))
                })
            })
            .map_err(section_error)?
        }
        Side::Thin(p, q) => {
            let section_of = match section {
                None => None,
                Some(FunctorMap::Thin(s)) => Some(s),
                Some(FunctorMap::Explicit(_)) => {
                    return Err(CliError(
                        "--section-of: a functor between explicit categories, but the search is between thin ones".into(),
                    ))
                }
            };
            if fixes.iter().any(|f| !f.0) {
                return Err(CliError(
                    "--fix: thin categories have only objects to fix".into(),
                ));
            }
            let cons = ThinConstraints {
                fix_objects: fixes
                    .iter()
                    .map(|&(_, x, y)| (ObjId::from_u32(x as u32), ObjId::from_u32(y as u32)))
                    .collect(),
                full: a.full,
                bijective_on_objects: a.bijective_on_objects,
                section_of,
            };
            monotone_maps(p, q, &cons, &bud, |f| {
                each(&|| to_value(monotone_json(p, q, f)), &|| {
                    let (pa, qa) = (AnyCategory::Thin(p.clone()), AnyCategory::Thin(q.clone()));
                    certificate(&pa, &qa, &Witness::Monotone(f))
                })
            })
            .map_err(section_error)?
        }
    };
    drop(bar);
    if let Some(e) = write_failed {
        return Err(e);
    }
    if let (Some(path), Some(f)) = (&a.certificate, &first) {
        write_json(path, &f.cert)?;
    }
    let complete = stats.completion == Completion::Complete && (!hit_limit || mode == Mode::First);
    let undecided = !(complete || mode == Mode::First && found > 0);
    let what = format!("{} → {}", src.label, dst.label);
    let mut out = json!({
        "command": "functors",
        "source": src.label,
        "target": dst.label,
        "mode": mode.name(),
        "complete": complete,
        "nodes": stats.nodes,
    });
    match mode {
        Mode::Count | Mode::All => {
            out["count"] = json!(found.to_string());
            if !complete {
                out["count_is_lower_bound"] = json!(true);
                out["reason"] = json!(if hit_limit {
                    format!("stopped at --limit {limit}")
                } else {
                    bud.name_limit(&format!(
                        "search budget exhausted after {} nodes",
                        stats.nodes
                    ))
                });
            }
        }
        Mode::First => {
            out["found"] = json!(found > 0);
            if let Some(f) = &first {
                out["functor"] = f.json.clone();
            }
            if found == 0 {
                out["reason"] = json!(if complete {
                    format!("exhausted search: no such functor ({} nodes)", stats.nodes)
                } else {
                    bud.name_limit(&format!(
                        "search budget exhausted after {} nodes without finding one",
                        stats.nodes
                    ))
                });
            }
        }
    }
    if a.json {
        super::print_json("functors", &out)?;
    } else {
        match mode {
            Mode::Count | Mode::All => {
                if complete {
                    outln!("{found} functors {what}")?;
                } else {
                    outln!(
                        "undecided: at least {found} functors {what} ({})",
                        out["reason"].as_str().unwrap_or("")
                    )?;
                }
            }
            Mode::First => match &first {
                Some(f) => {
                    outln!("a functor {what} (re-checked by the core):")?;
                    show_functor(&f.json)?;
                }
                None => outln!(
                    "{}: {}",
                    if complete { "no functor" } else { "undecided" },
                    out["reason"].as_str().unwrap_or("")
                )?,
            },
        }
    }
    Ok(if undecided {
        EXIT_UNDECIDED
    } else if found > 0 {
        EXIT_HOLDS
    } else {
        EXIT_FAILS
    })
}

// ---------------------------------------------------------------- iso

/// An explicit isomorphism or equivalence witness by names.
#[derive(Serialize)]
struct PairJson<M> {
    backward: M,
    forward: M,
}

/// The witness `{"forward": F, "backward": G}` by names; with `both` false the forward functor
/// only (all that the text output shows: building the names of a big witness takes seconds).
fn iso_witness_json(a: &Checked, b: &Checked, w: &AnyIso, both: bool) -> Value {
    let pair = |forward: Value, backward: &dyn Fn() -> Value| {
        if both {
            json!({"forward": forward, "backward": backward()})
        } else {
            json!({ "forward": forward })
        }
    };
    match (w, a, b) {
        (AnyIso::Explicit(w), Checked::Explicit(c), Checked::Explicit(d)) => {
            pair(to_value(functor_json(c, d, &w.forward)), &|| {
                to_value(functor_json(d, c, &w.backward))
            })
        }
        (AnyIso::Thin(f, g), _, _) => match (thin_view(a), thin_view(b)) {
            (Some(p), Some(q)) => pair(to_value(monotone_json(&p, &q, f)), &|| {
                to_value(monotone_json(&q, &p, g))
            }),
            _ => Value::Null,
        },
        _ => Value::Null,
    }
}

/// The preorder a thin witness refers to (an explicit thin category read as a preorder).
fn thin_view(c: &Checked) -> Option<Preorder> {
    match c {
        Checked::Thin(p) => Some(p.clone()),
        Checked::Explicit(c) => as_preorder(c).ok(),
    }
}

fn decision_json<W>(d: &Decision<W>) -> Value {
    match d.as_bool() {
        Some(b) => json!(b),
        None => Value::Null,
    }
}

fn exit_of<W>(d: &Decision<W>) -> i32 {
    match d.as_bool() {
        Some(true) => EXIT_HOLDS,
        Some(false) => EXIT_FAILS,
        None => EXIT_UNDECIDED,
    }
}

/// Runs `catcheck iso`.
pub fn iso(a: IsoArgs) -> Result<i32, CliError> {
    let bud = budget(&a.budget)?;
    let watch = Watch::start("catcheck iso", a.json);
    let l = load_or!("iso", a, load(&a.left, a.format, &bud));
    let r = load_or!("iso", a, load(&a.right, a.format, &bud));
    // The library reports its phases (invariants, colour refinement, search, re-check).
    super::watch::stage("search");
    let mut ans = any_isomorphism(&l.category, &r.category, &bud).map_err(internal)?;
    ans.decision = limit_named(ans.decision, &bud);
    watch.finish();
    let mut out = json!({
        "command": "iso",
        "left": l.label,
        "right": r.label,
        "isomorphic": decision_json(&ans.decision),
        "reason": ans.decision.reason(),
        "nodes": ans.nodes,
    });
    if let Decision::Yes(w) = &ans.decision {
        out["witness"] = iso_witness_json(&l.category, &r.category, w, a.json);
        if let Some(path) = &a.certificate {
            write_json(path, &iso_certificate(&l.category, &r.category, w)?)?;
        }
    }
    if a.json {
        super::print_json("iso", &out)?;
    } else {
        match &ans.decision {
            Decision::Yes(_) => {
                outln!(
                    "isomorphic: {} ≅ {} (witness re-checked by the core)",
                    l.label,
                    r.label
                )?;
                if let Some(f) = out["witness"].get("forward") {
                    show_functor(f)?;
                }
            }
            Decision::No(why) => outln!("not isomorphic: {why}")?,
            Decision::Undecided(why) => outln!("undecided: {why}")?,
        }
    }
    Ok(exit_of(&ans.decision))
}

/// The preorders of a thin witness between `a` and `b` (an explicit one read as a preorder, as
/// the library did to find the witness).
fn thin_pair(a: &Checked, b: &Checked) -> Result<(Preorder, Preorder), CliError> {
    match (thin_view(a), thin_view(b)) {
        (Some(p), Some(q)) => Ok((p, q)),
        _ => Err(CliError(
            "internal error: a thin witness between categories that are not both thin".into(),
        )),
    }
}

fn iso_certificate(a: &Checked, b: &Checked, w: &AnyIso) -> Result<Value, CliError> {
    Ok(match w {
        AnyIso::Explicit(w) => certificate(&any(a), &any(b), &Witness::Iso(w)),
        AnyIso::Thin(f, g) => {
            let (p, q) = thin_pair(a, b)?;
            certificate(
                &AnyCategory::Thin(p),
                &AnyCategory::Thin(q),
                &Witness::Thin(Claim::Isomorphism, f, g),
            )
        }
    })
}

// ---------------------------------------------------------------- skeleton

/// The size of a skeleton.
#[derive(Serialize)]
struct SizeJson {
    arrows: String,
    objects: usize,
}

/// The equivalence of an explicit skeleton by names.
#[derive(Serialize)]
struct SkeletonWitnessJson {
    counit: BTreeMap<String, String>,
    inclusion: NamedMap,
    retraction: NamedMap,
    unit: BTreeMap<String, String>,
}

/// The equivalence of a thin skeleton by names.
#[derive(Serialize)]
struct ThinSkeletonWitnessJson {
    inclusion: MonotoneJson,
    retraction: MonotoneJson,
}

/// What `skeleton` prints and writes: the classes, their representatives, the JSON fields of
/// the answer, and the `--emit` file and `--certificate` when asked for.
type SkeletonOutput = (
    Vec<Vec<usize>>,
    Vec<usize>,
    Value,
    Option<TheoryFile>,
    Option<Value>,
);

/// Runs `catcheck skeleton`.
pub fn skeleton(a: SkeletonArgs) -> Result<i32, CliError> {
    let budget = super::check::start_budget(a.budget.timeout, a.budget.max_steps)?;
    let watch = Watch::start("catcheck skeleton", a.json);
    let undecided = |reason: String, phase: &str| -> Result<i32, CliError> {
        let reason = format!(
            "{reason}; stopped by {}",
            super::check::ran_out(&budget, a.budget.timeout)
        );
        let fields = json!({"category": a.category, "phase": phase});
        super::check::print_undecided("skeleton", a.json, "", &reason, fields)?;
        Ok(super::EXIT_UNDECIDED)
    };
    let named = match a.format {
        Format::Theory => catcheck::mob::read::resolve_theory_owned_within(&a.category, &budget),
        Format::Table => resolve_table_within(&a.category, &budget),
    };
    let named = match named {
        Ok(n) => n,
        Err(e) => {
            let file = spec_file(&a.category, a.format);
            return match super::check::reading_stopped(&e, &file) {
                Some(r) => undecided(r, "reading"),
                None => Err(e.into()),
            };
        }
    };
    let stop = super::check::kernel_stop(&budget);
    super::watch::stage(&format!("kernel check of {}", named.label));
    let c = match named.category.check_until(&stop) {
        Err(s) => {
            return undecided(
                format!(
                    "{}: stopped in the kernel's check of the input: {s}",
                    named.label
                ),
                "kernel check",
            )
        }
        Ok(Ok(category)) => Loaded {
            label: named.label,
            category,
        },
        Ok(Err(e)) => {
            return Err(CliError(format!(
                "{} is not a category ({}); `catcheck check` reports why",
                named.label,
                e.report
                    .violations
                    .first()
                    .map(|v| v.describe(&e.table))
                    .unwrap_or_default()
            )))
        }
    };
    let onames = obj_names(&c.category);
    // The library reports its phases (invertible arrows, skeleton table, ...).
    super::watch::stage("skeleton");
    let (classes, reps, out, emitted, cert): SkeletonOutput = match &c.category {
        Checked::Explicit(cat) => {
            let s = match catcheck::search::skeleton::skeleton_within(cat, &budget) {
                Err(s) => return undecided(format!("{}: stopped in the {s}", c.label), s.phase),
                Ok(r) => r.map_err(internal)?,
            };
            let classes: Vec<Vec<usize>> = s
                .classes
                .iter()
                .map(|k| k.iter().map(|x| x.index()).collect())
                .collect();
            let reps: Vec<usize> = s.representatives.iter().map(|x| x.index()).collect();
            let w = &s.witness;
            let sk = &s.category;
            // The witness's JSON, the emitted file and the certificate are built only when
            // asked for (--json, --emit, --certificate): for 300,000 objects they took 9 s.
            let witness = if a.json {
                to_value(SkeletonWitnessJson {
                    retraction: functor_json(cat, sk, &w.forward),
                    inclusion: functor_json(sk, cat, &w.backward),
                    unit: nat_json(cat, cat, &w.unit),
                    counit: nat_json(sk, sk, &w.counit),
                })
            } else {
                Value::Null
            };
            let out = json!({
                "skeleton": SizeJson { objects: sk.n_objects(), arrows: sk.n_arrows().to_string() },
                "witness": witness,
            });
            let emitted = a.emit.is_some().then(|| {
                TheoryFile::new(
                    &format!(
                        "the skeleton of {}, with its retraction and inclusion",
                        c.label
                    ),
                    vec![
                        Entry::Category(CategoryEntry::new("C", cat)),
                        Entry::Category(CategoryEntry::new("skeleton", sk)),
                        Entry::Functor(FunctorEntry::new(
                            "retraction",
                            ("C", cat),
                            ("skeleton", sk),
                            &w.forward,
                        )),
                        Entry::Functor(FunctorEntry::new(
                            "inclusion",
                            ("skeleton", sk),
                            ("C", cat),
                            &w.backward,
                        )),
                    ],
                )
            });
            let cert = a.certificate.is_some().then(|| {
                certificate(
                    &any(&c.category),
                    &AnyCategory::Explicit(sk.table().clone()),
                    &Witness::Equivalence(w),
                )
            });
            (classes, reps, out, emitted, cert)
        }
        Checked::Thin(p) => {
            let (s, r, i) = thin_skeleton(p).map_err(internal)?;
            let classes: Vec<Vec<usize>> = (0..p.n_components())
                .map(|k| p.members(k).iter().map(|x| x.index()).collect())
                .collect();
            let reps: Vec<usize> = classes.iter().map(|k| k[0]).collect();
            let witness = if a.json {
                to_value(ThinSkeletonWitnessJson {
                    retraction: monotone_json(p, &s, &r),
                    inclusion: monotone_json(&s, p, &i),
                })
            } else {
                Value::Null
            };
            let out = json!({
                "skeleton": SizeJson { objects: s.n_objects(), arrows: s.n_arrows().to_string() },
                "witness": witness,
            });
            let emitted = a.emit.is_some().then(|| {
                TheoryFile::new(
                    &format!(
                        "the skeleton of {} (its poset of strongly connected components)",
                        c.label
                    ),
                    vec![Entry::Thin(ThinEntry::new("skeleton", &s))],
                )
            });
            let cert = a.certificate.is_some().then(|| {
                certificate(
                    &any(&c.category),
                    &AnyCategory::Thin(s.clone()),
                    &Witness::Thin(Claim::Equivalence, &r, &i),
                )
            });
            (classes, reps, out, emitted, cert)
        }
    };
    watch.finish();
    if let (Some(path), Some(emitted)) = (&a.emit, &emitted) {
        write_json(path, emitted)?;
    }
    if let (Some(path), Some(cert)) = (&a.certificate, &cert) {
        write_json(path, cert)?;
    }
    let class_names: Vec<Vec<&str>> = classes
        .iter()
        .map(|k| k.iter().map(|&x| onames[x].as_str()).collect())
        .collect();
    let rep_names: Vec<&str> = reps.iter().map(|&x| onames[x].as_str()).collect();
    let mut full = json!({
        "command": "skeleton",
        "category": c.label,
        "objects": c.category.n_objects(),
        "classes": class_names,
        "representatives": rep_names,
    });
    if let (Some(m), Some(o)) = (full.as_object_mut(), out.as_object()) {
        for (k, v) in o {
            m.insert(k.clone(), v.clone());
        }
    }
    if a.json {
        super::print_json("skeleton", &full)?;
    } else {
        outln!(
            "{}: {} objects in {} isomorphism classes; skeleton with {} objects and {} arrows (equivalence re-checked by the core)",
            c.label,
            c.category.n_objects(),
            classes.len(),
            full["skeleton"]["objects"],
            full["skeleton"]["arrows"].as_str().unwrap_or("?")
        )?;
        for (k, class) in class_names.iter().take(SHOW).enumerate() {
            outln!(
                "  class {k}: representative {}: {{{}}}",
                class[0],
                class.join(", ")
            )?;
        }
        if class_names.len() > SHOW {
            outln!(
                "  ... ({} more classes; --json gives all)",
                class_names.len() - SHOW
            )?;
        }
    }
    Ok(EXIT_HOLDS)
}

// ---------------------------------------------------------------- equivalence

/// The two categories of `catcheck equivalence`, and the theory file they both come from (for
/// its candidate functor), loaded once.
fn two_categories(
    a: &EquivalenceArgs,
    bud: &Budget,
) -> Result<(Loaded, Loaded, Option<Theory>), LoadFail> {
    match a.files.as_slice() {
        [l, r] => {
            if a.left.is_some() || a.right.is_some() {
                return Err(CliError(
                    "--left/--right name entries of one file; with two specs, name them as FILE#NAME".into(),
                )
                .into());
            }
            if a.format == Format::Theory {
                // Two entries of one file: read it once.
                if let ((lf, Some(ln)), (rf, Some(rn))) = (split_entry(l), split_entry(r)) {
                    if lf == rf {
                        let t = load_theory(lf, bud)?;
                        return Ok((
                            load_in(&t, lf, ln, bud)?,
                            load_in(&t, rf, rn, bud)?,
                            Some(t),
                        ));
                    }
                }
            }
            Ok((load(l, a.format, bud)?, load(r, a.format, bud)?, None))
        }
        [file] => {
            if a.format == Format::Table {
                return Err(
                    CliError("with --format table, give two specs FILE:K FILE:L".into()).into(),
                );
            }
            let t = load_theory(file, bud)?;
            let (l, r) = match (&a.left, &a.right) {
                (Some(l), Some(r)) => (l.clone(), r.clone()),
                (None, None) => {
                    let cats = t.category_names();
                    if cats.len() != 2 {
                        return Err(CliError(format!(
                            "{file} holds {} categories ({}); name the two with --left and --right",
                            cats.len(),
                            cats.join(", ")
                        ))
                        .into());
                    }
                    (cats[0].to_string(), cats[1].to_string())
                }
                _ => return Err(CliError("give both --left and --right".into()).into()),
            };
            Ok((
                load_in(&t, file, &l, bud)?,
                load_in(&t, file, &r, bud)?,
                Some(t),
            ))
        }
        _ => Err(CliError("expected one file or two category specs".into()).into()),
    }
}

/// The functor entry of the file (when both categories are entries of one theory file) that
/// goes from the left category to the right one, between categories of its kind.
fn candidate<'t>(
    l: &Loaded,
    r: &Loaded,
    t: Option<&'t Theory>,
) -> Option<(&'t str, CandidateMap<'t>)> {
    let (Some(t), (_, Some(ln)), (_, Some(rn))) = (t, split_entry(&l.label), split_entry(&r.label))
    else {
        return None;
    };
    t.entries.iter().find_map(|e| {
        let Body::Functor(fe) = &e.body else {
            return None;
        };
        if fe.source != ln || fe.target != rn {
            return None;
        }
        match (&fe.map, &l.category, &r.category) {
            (FunctorMap::Thin(f), Checked::Thin(_), Checked::Thin(_)) => {
                Some((e.name.as_str(), CandidateMap::Thin(f)))
            }
            (FunctorMap::Explicit(f), Checked::Explicit(_), Checked::Explicit(_)) => {
                Some((e.name.as_str(), CandidateMap::Explicit(f)))
            }
            _ => None,
        }
    })
}

/// Runs `catcheck equivalence`.
pub fn equivalence(a: EquivalenceArgs) -> Result<i32, CliError> {
    let bud = budget(&a.budget)?;
    let watch = Watch::start("catcheck equivalence", a.json);
    let (l, r, theory) = load_or!("equivalence", a, two_categories(&a, &bud));
    let cand = candidate(&l, &r, theory.as_ref());
    super::watch::stage("search");
    let mut cmp = compare(&l.category, &r.category, cand.map(|c| c.1), &bud).map_err(internal)?;
    cmp.equivalence.decision = limit_named(cmp.equivalence.decision, &bud);
    cmp.isomorphism = limit_named(cmp.isomorphism, &bud);
    watch.finish();
    let (eq, iso) = (&cmp.equivalence, &cmp.isomorphism);
    let mut out = json!({
        "command": "equivalence",
        "left": l.label,
        "right": r.label,
        "equivalent": decision_json(&eq.decision),
        "isomorphic": decision_json(iso),
        "reason": eq.decision.reason(),
        "isomorphic_reason": iso.reason(),
        "nodes": eq.nodes,
    });
    if let (Some((name, _)), Some(verdict)) = (&cand, &cmp.candidate) {
        let stopped = matches!(verdict, Err(CandidateError::Stopped(_)));
        out["candidate"] = json!({
            "functor": name,
            // Unknown (null) when the budget ran out before the candidate was decided.
            "equivalence": if stopped { Value::Null } else { json!(verdict.is_ok()) },
            "reason": match verdict {
                Ok(_) => "full, faithful and essentially surjective; witness re-checked by the core".to_string(),
                Err(why) => why.to_string(),
            },
        });
    }
    if let Decision::Yes(w) = &eq.decision {
        let (wj, cert) = match (w, &l.category, &r.category) {
            (AnyEquivalence::Explicit(w), Checked::Explicit(c), Checked::Explicit(d)) => (
                equivalence_json(c, d, w, a.json),
                a.certificate.is_some().then(|| {
                    certificate(
                        &any(&l.category),
                        &any(&r.category),
                        &Witness::Equivalence(w),
                    )
                }),
            ),
            (AnyEquivalence::Explicit(_), _, _) => {
                return Err(CliError(
                    "internal error: an explicit witness between thin categories".into(),
                ))
            }
            (AnyEquivalence::Thin(f, g), _, _) => {
                let (p, q) = thin_pair(&l.category, &r.category)?;
                (
                    to_value(PairJson {
                        forward: monotone_json(&p, &q, f),
                        backward: monotone_json(&q, &p, g),
                    }),
                    a.certificate.is_some().then(|| {
                        certificate(
                            &AnyCategory::Thin(p.clone()),
                            &AnyCategory::Thin(q.clone()),
                            &Witness::Thin(Claim::Equivalence, f, g),
                        )
                    }),
                )
            }
        };
        out["witness"] = wj;
        if let (Some(path), Some(cert)) = (&a.certificate, &cert) {
            write_json(path, cert)?;
        }
    }
    if let (Decision::Yes(w), true) = (iso, a.json) {
        out["isomorphism"] = iso_witness_json(&l.category, &r.category, w, true);
    }
    if a.json {
        super::print_json("equivalence", &out)?;
    } else {
        let word = |d: Option<bool>| match d {
            Some(true) => "yes",
            Some(false) => "no",
            None => "undecided",
        };
        outln!(
            "equivalent: {} ({})",
            word(eq.decision.as_bool()),
            eq.decision.reason()
        )?;
        outln!("isomorphic: {} ({})", word(iso.as_bool()), iso.reason())?;
        if let Some(c) = out.get("candidate") {
            outln!(
                "candidate {}: {} ({})",
                c["functor"].as_str().unwrap_or(""),
                match c["equivalence"].as_bool() {
                    Some(true) => "an equivalence",
                    Some(false) => "not an equivalence",
                    None => "undecided",
                },
                c["reason"].as_str().unwrap_or("")
            )?;
        }
        if let Some(f) = out["witness"].get("forward") {
            outln!("F: {} → {}", l.label, r.label)?;
            show_functor(f)?;
        }
        if let Some(g) = out["witness"].get("backward") {
            outln!("G: {} → {}", r.label, l.label)?;
            show_functor(g)?;
        }
        if let Some(Decision::Yes(AnyEquivalence::Thin(..))) = Some(&eq.decision) {
            outln!("η: Id ⇒ G∘F and ε: F∘G ⇒ Id: each component is a reachability fact x ≅ G(F x), F(G y) ≅ y, checked by the core")?;
        }
    }
    Ok(exit_of(&eq.decision))
}

/// An explicit equivalence by names.
#[derive(Serialize)]
struct EquivalenceJson {
    backward: NamedMap,
    counit: BTreeMap<String, String>,
    forward: NamedMap,
    unit: BTreeMap<String, String>,
}

/// The witness by names; with `full` false F and G only (all that the text output shows: the
/// unit's and counit's names of a big witness take seconds to build).
fn equivalence_json(
    c: &FiniteCategory,
    d: &FiniteCategory,
    w: &EquivalenceWitness,
    full: bool,
) -> Value {
    if full {
        to_value(EquivalenceJson {
            forward: functor_json(c, d, &w.forward),
            backward: functor_json(d, c, &w.backward),
            unit: nat_json(c, c, &w.unit),
            counit: nat_json(d, d, &w.counit),
        })
    } else {
        to_value(PairJson {
            forward: functor_json(c, d, &w.forward),
            backward: functor_json(d, c, &w.backward),
        })
    }
}

// ---------------------------------------------------------------- funcat

/// Runs `catcheck funcat`.
pub fn funcat(a: FuncatArgs) -> Result<i32, CliError> {
    let bud = budget(&a.budget)?;
    // Reading and the kernel's check; building Fun(A, B) has a spinner of its own.
    let watch = Watch::start("catcheck funcat", a.json);
    let s = load_or!("funcat", a, load(&a.source, a.format, &bud));
    let t = load_or!("funcat", a, load(&a.target, a.format, &bud));
    watch.finish();
    let (c, d) = (
        expand(&s.category, &s.label, WHY_FUNCAT)?,
        expand(&t.category, &t.label, WHY_FUNCAT)?,
    );
    let bar = Bar::spinner("catcheck funcat", "building Fun(A, B)", a.json);
    let fc = functor_category(&c, &d, a.max_objects, a.max_arrows, &bud);
    drop(bar);
    let fc = match fc {
        Ok(fc) => fc,
        Err(FuncatError::Undecided { what, so_far }) => {
            let msg = bud.name_limit(&format!(
                "undecided: the search budget ran out while {what} of Fun(A, B) ({so_far} so far)"
            ));
            if a.json {
                super::print_json(
                    "funcat",
                    &json!({"command": "funcat", "built": Value::Null, "reason": msg}),
                )?;
            } else {
                outln!("{msg}")?;
            }
            return Ok(EXIT_UNDECIDED);
        }
        Err(e) => return Err(internal(e)),
    };
    let cat = &fc.category;
    if let Some(path) = &a.emit {
        let entries = vec![
            Entry::Category(CategoryEntry::new("A", &c)),
            Entry::Category(CategoryEntry::new("B", &d)),
            Entry::Category(CategoryEntry::new("Fun", cat)),
        ];
        write_json(
            path,
            &TheoryFile::new(
                &format!(
                    "Fun(A, B) for A = {}, B = {}: object Fi is functor i, arrow tj natural transformation j",
                    s.label, t.label
                ),
                entries,
            ),
        )?;
    }
    let functors: Vec<Value> = fc
        .functors
        .iter()
        .map(|f| to_value(functor_json(&c, &d, f)))
        .collect();
    let out = json!({
        "command": "funcat",
        "source": s.label,
        "target": t.label,
        "built": true,
        "objects": cat.n_objects(),
        "arrows": cat.n_arrows().to_string(),
        "composable_pairs": cat.n_composable_pairs().to_string(),
        "functors": functors,
    });
    if a.json {
        super::print_json("funcat", &out)?;
    } else {
        outln!(
            "Fun({}, {}): {} objects (functors), {} arrows (natural transformations), {} composable pairs",
            s.label,
            t.label,
            cat.n_objects(),
            cat.n_arrows(),
            cat.n_composable_pairs()
        )?;
        for (i, f) in functors.iter().enumerate().take(SHOW) {
            outln!("F{i}:")?;
            show_functor(f)?;
        }
        if let Some(p) = &a.emit {
            outln!("written to {}", p.display())?;
        }
    }
    Ok(EXIT_HOLDS)
}

// ---------------------------------------------------------------- verify

/// Runs `catcheck verify`.
pub fn verify(a: VerifyArgs) -> Result<i32, CliError> {
    // The clock starts before the certificate is read: the reading looks at it.
    let budget = super::check::start_budget(a.timeout, None)?;
    let watch = Watch::start("catcheck verify", a.json);
    let file = catcheck::theory::input_name(&a.certificate);
    let text = match read_text_within(&a.certificate, &budget) {
        Ok(t) => t,
        Err(e) => return load_failed("verify", a.json, a.timeout, read_fail(e, &file)),
    };
    super::watch::stage(&format!("checking the certificate {file}"));
    let verdict = verify_cert(text, &clock(&budget));
    watch.finish();
    let verdict = match verdict {
        Ok(r) => r,
        Err(s) => {
            let phase = if s.phase.starts_with("the kernel's check") {
                "kernel check"
            } else {
                "reading"
            };
            let stopped = LoadFail::Stopped(format!("{file}: stopped in {s}"), phase);
            return load_failed("verify", a.json, a.timeout, stopped);
        }
    };
    let (code, out) = match verdict {
        Ok(v) => (
            EXIT_HOLDS,
            json!({"command": "verify", "file": file, "verified": true, "claim": v.claim.name(), "kind": v.kind,
                   "reason": "the checking core accepts the witness"}),
        ),
        Err(CertError::Rejected(m)) => (
            EXIT_FAILS,
            json!({"command": "verify", "file": file, "verified": false, "reason": format!("rejected: {m}")}),
        ),
        // Malformed (and any kind of error added later): "not a valid certificate: ...".
        Err(e) => (
            EXIT_USAGE,
            json!({"command": "verify", "file": file, "verified": false, "reason": e.to_string()}),
        ),
    };
    if a.json {
        super::print_json("verify", &out)?;
    } else if code == EXIT_HOLDS {
        outln!(
            "verified: {file}: {} ({}), re-checked by the core",
            out["claim"].as_str().unwrap_or("?"),
            out["kind"].as_str().unwrap_or("?")
        )?;
    } else if code == EXIT_USAGE {
        errln!("catcheck: {file}: {}", out["reason"].as_str().unwrap_or(""))?;
    } else {
        outln!("{file}: {}", out["reason"].as_str().unwrap_or(""))?;
    }
    Ok(code)
}
