//! `catcheck functors`, `iso`, `skeleton`, `equivalence`, `funcat` and `verify`.
//!
//! Each command parses its arguments, loads its categories (checked by the kernel: an explicit
//! table that breaks the axioms is refused here with its violation, see [`super::load`]),
//! makes one library call and prints the result: the text printers name only the entries they
//! show (a witness of 300,000 objects is not turned into names to show six of them), the
//! `--json` printers build the document. Every positive answer was re-checked by the kernel
//! inside the library (functors, isomorphisms, equivalences, skeletons, functor categories); a
//! failed re-check is a typed internal error, reported with exit status 2.

use super::args::{
    EquivalenceArgs, Format, FuncatArgs, FunctorsArgs, IsoArgs, SkeletonArgs, VerifyArgs,
};
use super::load::{
    checked_until, clock, finish, finish_with, load, load_in, load_theory, read_fail, resolve,
    Loaded, Stop,
};
use super::watch::Watch;
use super::{CliError, EXIT_FAILS, EXIT_HOLDS, EXIT_UNDECIDED};
use catcheck::core::thin_functor::MonotoneMap;
use catcheck::core::{
    ArrowId, Category, CategoryRef, Checked, EquivalenceWitness, FiniteCategory, Functor,
    NaturalTransformation, ObjId, Preorder,
};
use catcheck::progress::Bar;
use catcheck::search::candidate::CandidateError;
use catcheck::search::certificate::{
    verify_owned_until as verify_cert, write_certificate, CertError, Claim, Witness,
};
use catcheck::search::emit::{
    functor_map, names, thin_names, write_category_entry, write_functor_entry, write_theory_file,
    write_thin_entry, EntryNames, NamedFunctor as NamedMap,
};
use catcheck::search::equivalence::{compare, AnyEquivalence, CandidateMap, Comparison};
use catcheck::search::find::{find_functors, FindMode, FindPair, Found, FoundMap, FunctorsFound};
use catcheck::search::funcat::{functor_category, FuncatError};
use catcheck::search::functors::Constraints;
use catcheck::search::iso::{any_isomorphism, as_preorder, AnyIso, Decision};
use catcheck::search::skeleton::Skeleton;
use catcheck::search::thin::{skeleton as thin_skeleton, ThinConstraints};
use catcheck::search::{Budget, SearchError};
use catcheck::theory::spec::split_entry;
use catcheck::theory::{read_text_within, Body, FunctorMap, Theory};
use serde::Serialize;
use serde_json::{json, Map, Value};
use std::collections::BTreeMap;
use std::path::Path;

/// Human output shows at most this many entries of a map.
const SHOW: usize = 6;

/// A library error: the message (an internal error says so), exit status 2.
fn internal(e: impl std::fmt::Display) -> CliError {
    CliError(e.to_string())
}

/// Writes `path` whole, as it is made (`write`, then a newline), on the clock of `bud`
/// ([`catcheck::output::write_streamed`]): stopped by a limit, no file is left and the command
/// is undecided, naming the limit.
fn write_on_clock(
    path: &Path,
    bud: &Budget,
    what: &str,
    write: impl FnOnce(&mut dyn std::io::Write) -> std::io::Result<()>,
) -> Result<(), Stop> {
    use catcheck::output::{write_streamed, StreamError};
    if catcheck::output_path::Output::of(path).is_stdout() {
        // `-`: standard output, written once the document is made (on the clock too).
        let mut buf = Vec::new();
        write(&mut buf)
            .and_then(|_| std::io::Write::write_all(&mut buf, b"\n"))
            .map_err(|e| Stop::from(CliError(format!("writing {what}: {e}"))))?;
        if bud.expired() {
            return Err(Stop::Undecided(
                bud.name_limit(&format!("stopped while writing {what} to standard output")),
                "writing",
            ));
        }
        return super::write_output(path, &buf, |e| {
            CliError(format!("{}: cannot write: {e}", path.display()))
        })
        .map_err(Stop::from);
    }
    let done = write_streamed(path, &|| bud.expired(), |w| {
        write(w)?;
        w.write_all(b"\n")
    });
    match done {
        Ok(()) => Ok(()),
        Err(StreamError::Stopped) => Err(Stop::Undecided(
            bud.name_limit(&format!(
                "stopped while writing {what} {} (not written)",
                path.display()
            )),
            "writing",
        )),
        Err(e) => Err(CliError(format!("{}: cannot write: {e}", path.display())).into()),
    }
}

/// Undecided when a limit of `bud` has run out (read now): before and between the phases of
/// the answer that grow with the input (naming a witness, building its document).
fn on_clock(bud: &Budget, what: &str) -> Result<(), Stop> {
    if bud.expired() {
        return Err(Stop::Undecided(
            bud.name_limit(&format!("stopped while {what}")),
            "writing",
        ));
    }
    Ok(())
}

fn obj_names(c: &Checked) -> Vec<String> {
    match c {
        Checked::Explicit(c) => names(c).0,
        Checked::Thin(p) => thin_names(p),
    }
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
/// The names a map is shown by: those of `--json`, `--emit` and certificates.
struct Names {
    objects: Vec<String>,
    arrows: Vec<String>,
}

impl Names {
    fn of(c: &FiniteCategory) -> Names {
        let (objects, arrows) = names(c);
        Names { objects, arrows }
    }

    fn thin(p: &Preorder) -> Names {
        Names {
            objects: thin_names(p),
            arrows: Vec::new(),
        }
    }
}

/// Prints `  LABEL: k ↦ v, ...`, the map `keys[x] ↦ image(x)` in the order of its names (as
/// `--json` lists it): a short map whole, a long one by its first SHOW pairs and a count. Only
/// the pairs shown are formatted.
fn show_pairs<'a>(
    label: &str,
    keys: &[String],
    image: impl Fn(usize) -> &'a str,
) -> Result<(), CliError> {
    let n = keys.len();
    let shown = if n <= 2 * SHOW { n } else { SHOW };
    let by_name = |x: &usize, y: &usize| keys[*x].cmp(&keys[*y]);
    let mut first: Vec<usize> = (0..n).collect();
    if shown < n {
        first.select_nth_unstable_by(shown, by_name);
        first.truncate(shown);
    }
    first.sort_unstable_by(by_name);
    let items: Vec<String> = first
        .iter()
        .map(|&x| format!("{} ↦ {}", keys[x], image(x)))
        .collect();
    let more = if n > shown {
        format!(
            ", ... ({} more; --json or --certificate gives all)",
            n - shown
        )
    } else {
        String::new()
    };
    outln!("  {label}: {}{more}", items.join(", "))
}

/// Prints a functor `s → t` by its first objects and arrows.
fn show_explicit(s: &Names, t: &Names, f: &Functor) -> Result<(), CliError> {
    show_pairs("objects", &s.objects, |x| &t.objects[f.objects[x].index()])?;
    show_pairs("arrows", &s.arrows, |x| &t.arrows[f.arrows[x].index()])
}

/// Prints a monotone map `s → t` by its first objects.
fn show_monotone(s: &Names, t: &Names, f: &MonotoneMap) -> Result<(), CliError> {
    show_pairs("objects", &s.objects, |x| &t.objects[f.objects[x].index()])
}

/// Prints `f: c → d` between explicit categories.
fn show_functor(c: &FiniteCategory, d: &FiniteCategory, f: &Functor) -> Result<(), CliError> {
    show_explicit(&Names::of(c), &Names::of(d), f)
}

/// Prints `f: p → q` between preorders.
fn show_thin(p: &Preorder, q: &Preorder, f: &MonotoneMap) -> Result<(), CliError> {
    show_monotone(&Names::thin(p), &Names::thin(q), f)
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

/// What `catcheck functors` is asked for: `--count`, `--all`, or the first functor.
fn mode_of(a: &FunctorsArgs) -> FindMode {
    if a.count {
        FindMode::Count
    } else if a.all {
        FindMode::All
    } else {
        FindMode::First
    }
}

/// A `--section-of` functor, read from its theory file.
fn section_of(spec: &str, bud: &Budget) -> Result<FunctorMap, Stop> {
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
    let run = functors_run(&a);
    finish("functors", a.json, a.budget.time.timeout, run)
}

fn functors_run(a: &FunctorsArgs) -> Result<i32, Stop> {
    let bud = super::watch::observed(a.budget.budget()?);
    // Reading and the kernel's check; the search has a bar of its own.
    let watch = Watch::start("catcheck functors", a.json);
    let src = load(&a.source, a.format, &bud)?;
    let dst = load(&a.target, a.format, &bud)?;
    let fixes = a
        .fix
        .iter()
        .map(|f| parse_fix(f, &src.category, &dst.category))
        .collect::<Result<Vec<_>, _>>()?;
    let section = a
        .section_of
        .as_deref()
        .map(|s| section_of(s, &bud))
        .transpose()?;
    let side = match (&src.category, &dst.category) {
        (Checked::Thin(p), Checked::Thin(q)) => Side::Thin(p.clone(), q.clone()),
        _ => Side::Explicit(
            expand(&src.category, &src.label, WHY_MIXED)?,
            expand(&dst.category, &dst.label, WHY_MIXED)?,
        ),
    };
    let mode = mode_of(a);
    watch.finish();
    let found = search_functors(a, mode, &side, &fixes, section, &bud)?;
    if let (Some(path), Some(f)) = (&a.certificate, &found.first) {
        write_on_clock(path, &bud, "the certificate", |w| {
            write_functor_certificate(w, &side, f)
        })?;
    }
    let what = format!("{} → {}", src.label, dst.label);
    if a.json {
        print_functors_json(&src, &dst, &side, &found)?;
    } else {
        print_functors_text(&what, &side, &found)?;
    }
    Ok(if found.undecided() {
        EXIT_UNDECIDED
    } else if found.found > 0 {
        EXIT_HOLDS
    } else {
        EXIT_FAILS
    })
}

/// The `--section-of` functor when it is between categories of the kind the search is
/// between (`search`: `explicit` or `thin`, `pick` takes that kind), else the refusal.
fn section_as<T>(
    section: Option<FunctorMap>,
    search: &str,
    pick: impl FnOnce(FunctorMap) -> Option<T>,
) -> Result<Option<T>, CliError> {
    let Some(s) = section else {
        return Ok(None);
    };
    let other = if search == "explicit" {
        "thin"
    } else {
        "explicit"
    };
    pick(s).map(Some).ok_or_else(|| {
        CliError(format!(
            "--section-of: a functor between {other} categories, but the search is between {search} ones"
        ))
    })
}

/// The constraints of an explicit search.
fn explicit_constraints(
    a: &FunctorsArgs,
    fixes: &[(bool, usize, usize)],
    section: Option<FunctorMap>,
) -> Result<Constraints, CliError> {
    let section_of = section_as(section, "explicit", |s| match s {
        FunctorMap::Explicit(p) => Some(p),
        FunctorMap::Thin(_) => None,
    })?;
    let mut cons = Constraints {
        full: a.full,
        faithful: a.faithful,
        bijective_on_objects: a.bijective_on_objects,
        section_of,
        ..Constraints::default()
    };
    for &(obj, x, y) in fixes {
        if obj {
            cons.fix_objects
                .push((ObjId::from_u32(x as u32), ObjId::from_u32(y as u32)));
        } else {
            cons.fix_arrows
                .push((ArrowId::from_u32(x as u32), ArrowId::from_u32(y as u32)));
        }
    }
    Ok(cons)
}

/// The constraints of a search between preorders.
fn thin_constraints(
    a: &FunctorsArgs,
    fixes: &[(bool, usize, usize)],
    section: Option<FunctorMap>,
) -> Result<ThinConstraints, CliError> {
    let section_of = section_as(section, "thin", |s| match s {
        FunctorMap::Thin(s) => Some(s),
        FunctorMap::Explicit(_) => None,
    })?;
    if fixes.iter().any(|f| !f.0) {
        return Err(CliError(
            "--fix: thin categories have only objects to fix".into(),
        ));
    }
    Ok(ThinConstraints {
        fix_objects: fixes
            .iter()
            .map(|&(_, x, y)| (ObjId::from_u32(x as u32), ObjId::from_u32(y as u32)))
            .collect(),
        full: a.full,
        bijective_on_objects: a.bijective_on_objects,
        section_of,
    })
}

/// The library's search ([`find_functors`]) with a bar, `--all` printed as found (one JSON
/// Lines record, or the text, per functor).
fn search_functors(
    a: &FunctorsArgs,
    mode: FindMode,
    side: &Side,
    fixes: &[(bool, usize, usize)],
    section: Option<FunctorMap>,
    bud: &Budget,
) -> Result<FunctorsFound, CliError> {
    // A counter while the search runs (not with --all, which prints each functor as found).
    let bar = match mode {
        FindMode::Count => Bar::counter("catcheck functors", "counting", "functors", a.json),
        FindMode::First => Bar::spinner("catcheck functors", "searching", a.json),
        FindMode::All => Bar::spinner("catcheck functors", "", true),
    };
    // Names for the text of --all, made once.
    let text = mode == FindMode::All && !a.json;
    let (explicit, thin);
    let (pair, names) = match side {
        Side::Explicit(c, d) => {
            explicit = explicit_constraints(a, fixes, section)?;
            let names = text.then(|| (Names::of(c), Names::of(d)));
            (FindPair::Explicit(c, d, &explicit), names)
        }
        Side::Thin(p, q) => {
            thin = thin_constraints(a, fixes, section)?;
            let names = text.then(|| (Names::thin(p), Names::thin(q)));
            (FindPair::Thin(p, q, &thin), names)
        }
    };
    let mut write_failed = None;
    let found = find_functors(pair, mode, a.limit, bud, |index, f| {
        bar.set_position(index + 1);
        if mode != FindMode::All {
            return true;
        }
        let wrote = if a.json {
            // One JSON Lines record per functor; the summary document comes last.
            let record = json!({"index": index, "functor": found_ref_json(side, f)});
            outln!(
                "{}",
                super::json_text("functors", &record).unwrap_or_default()
            )
        } else {
            outln!("functor {index}:").and_then(|()| match (&names, f) {
                (Some((s, t)), Found::Explicit(f)) => show_explicit(s, t, f),
                (Some((s, t)), Found::Thin(f)) => show_monotone(s, t, f),
                (None, _) => Ok(()),
            })
        };
        match wrote {
            Ok(()) => true,
            Err(e) => {
                write_failed = Some(e);
                false
            }
        }
    })
    .map_err(section_error)?;
    drop(bar);
    match write_failed {
        Some(e) => Err(e),
        None => Ok(found),
    }
}

/// Writes the certificate of a functor found.
fn write_functor_certificate(
    w: &mut dyn std::io::Write,
    side: &Side,
    f: &FoundMap,
) -> std::io::Result<()> {
    match (side, f) {
        (Side::Explicit(c, d), FoundMap::Explicit(f)) => write_certificate(
            w,
            CategoryRef::Explicit(c.table()),
            CategoryRef::Explicit(d.table()),
            &Witness::Functor(f),
        ),
        (Side::Thin(p, q), FoundMap::Thin(f)) => write_certificate(
            w,
            CategoryRef::Thin(p),
            CategoryRef::Thin(q),
            &Witness::Monotone(f),
        ),
        _ => w.write_all(b"null"),
    }
}

/// The JSON of a functor found, by names.
fn found_ref_json(side: &Side, f: Found<'_>) -> Value {
    match (side, f) {
        (Side::Explicit(c, d), Found::Explicit(f)) => to_value(functor_json(c, d, f)),
        (Side::Thin(p, q), Found::Thin(f)) => to_value(monotone_json(p, q, f)),
        _ => Value::Null,
    }
}

/// The JSON of the first functor found, by names.
fn found_json(side: &Side, f: &FoundMap) -> Value {
    match f {
        FoundMap::Explicit(f) => found_ref_json(side, Found::Explicit(f)),
        FoundMap::Thin(f) => found_ref_json(side, Found::Thin(f)),
    }
}

fn print_functors_json(
    src: &Loaded,
    dst: &Loaded,
    side: &Side,
    found: &FunctorsFound,
) -> Result<(), CliError> {
    let complete = found.complete();
    let mut out = json!({
        "command": "functors",
        "source": src.label,
        "target": dst.label,
        "mode": found.mode.name(),
        "complete": complete,
        "nodes": found.nodes,
    });
    match found.mode {
        FindMode::Count | FindMode::All => {
            out["count"] = json!(found.found.to_string());
            if !complete {
                out["count_is_lower_bound"] = json!(true);
            }
        }
        FindMode::First => {
            out["found"] = json!(found.found > 0);
            if let Some(f) = &found.first {
                out["functor"] = found_json(side, f);
            }
        }
    }
    if let Some(r) = &found.reason {
        out["reason"] = json!(r);
    }
    super::print_json("functors", &out)
}

/// `functor` for one, `functors` for any other number.
fn functors_word(n: u64) -> &'static str {
    if n == 1 {
        "functor"
    } else {
        "functors"
    }
}

fn print_functors_text(what: &str, side: &Side, found: &FunctorsFound) -> Result<(), CliError> {
    let complete = found.complete();
    let reason = found.reason.as_deref().unwrap_or_default();
    let n = found.found;
    match (found.mode, &found.first) {
        (FindMode::Count | FindMode::All, _) if complete => {
            outln!("{n} {} {what}", functors_word(n))
        }
        (FindMode::Count | FindMode::All, _) => {
            outln!(
                "undecided: at least {n} {} {what} ({reason})",
                functors_word(n)
            )
        }
        (FindMode::First, Some(f)) => {
            outln!("a functor {what} (re-checked by the core):")?;
            match (side, f) {
                (Side::Explicit(c, d), FoundMap::Explicit(f)) => show_functor(c, d, f),
                (Side::Thin(p, q), FoundMap::Thin(f)) => show_thin(p, q, f),
                _ => Ok(()),
            }
        }
        (FindMode::First, None) => outln!(
            "{}: {reason}",
            if complete { "no functor" } else { "undecided" }
        ),
    }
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
    let run = iso_run(&a);
    finish("iso", a.json, a.budget.time.timeout, run)
}

/// `d` with its undecided reason naming the limit of `bud` that stopped it
/// ([`Budget::name_limit`]), whatever the phase.
fn limit_named<W>(d: Decision<W>, bud: &Budget) -> Decision<W> {
    match d {
        Decision::Undecided(why) => Decision::Undecided(bud.name_limit(&why)),
        d => d,
    }
}

fn iso_run(a: &IsoArgs) -> Result<i32, Stop> {
    let bud = super::watch::observed(a.budget.budget()?);
    let watch = Watch::start("catcheck iso", a.json);
    let l = load(&a.left, a.format, &bud)?;
    let r = load(&a.right, a.format, &bud)?;
    // The library reports its phases (invariants, colour refinement, search, re-check).
    super::watch::stage("search");
    let mut ans = any_isomorphism(&l.category, &r.category, &bud).map_err(internal)?;
    ans.decision = limit_named(ans.decision, &bud);
    if let (Decision::Yes(w), Some(path)) = (&ans.decision, &a.certificate) {
        write_iso_certificate(path, &bud, &l.category, &r.category, w)?;
    }
    if matches!(ans.decision, Decision::Yes(_)) {
        on_clock(&bud, "writing the isomorphism")?;
    }
    watch.finish();
    if a.json {
        let mut out = json!({
            "command": "iso",
            "left": l.label,
            "right": r.label,
            "isomorphic": decision_json(&ans.decision),
            "reason": ans.decision.reason(),
            "nodes": ans.nodes,
        });
        if let Decision::Yes(w) = &ans.decision {
            out["witness"] = iso_witness_json(&l.category, &r.category, w, true);
            on_clock(&bud, "writing the isomorphism")?;
        }
        super::print_json("iso", &out)?;
    } else {
        match &ans.decision {
            Decision::Yes(w) => {
                let n = forward_names(&l.category, &r.category, &bud)?;
                outln!(
                    "isomorphic: {} ≅ {} (witness re-checked by the core)",
                    l.label,
                    r.label
                )?;
                show_forward(w, n.as_ref())?;
            }
            Decision::No(why) => outln!("not isomorphic: {why}")?,
            Decision::Undecided(why) => outln!("undecided: {why}")?,
        }
    }
    Ok(exit_of(&ans.decision))
}

/// The names the forward functor of an isomorphism `a → b` is shown by (`None`: nothing to
/// show); undecided when the clock of `bud` runs out while they are made, before anything is
/// printed.
fn forward_names(a: &Checked, b: &Checked, bud: &Budget) -> Result<Option<(Names, Names)>, Stop> {
    let what = "naming the isomorphism";
    let pair = match (a, b) {
        (Checked::Explicit(c), Checked::Explicit(d)) => {
            let s = Names::of(c);
            on_clock(bud, what)?;
            (s, Names::of(d))
        }
        _ => match (thin_view(a), thin_view(b)) {
            (Some(p), Some(q)) => {
                let s = Names::thin(&p);
                on_clock(bud, what)?;
                (s, Names::thin(&q))
            }
            _ => return Ok(None),
        },
    };
    on_clock(bud, what)?;
    Ok(Some(pair))
}

/// Prints the forward functor of an isomorphism by the names `n` ([`forward_names`]).
fn show_forward(w: &AnyIso, n: Option<&(Names, Names)>) -> Result<(), CliError> {
    match (w, n) {
        (AnyIso::Explicit(w), Some((s, t))) => show_explicit(s, t, &w.forward),
        (AnyIso::Thin(f, _), Some((s, t))) => show_monotone(s, t, f),
        _ => Ok(()),
    }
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

/// Writes the certificate of the isomorphism `w: a ≅ b` to `path`, streamed on the clock.
fn write_iso_certificate(
    path: &Path,
    bud: &Budget,
    a: &Checked,
    b: &Checked,
    w: &AnyIso,
) -> Result<(), Stop> {
    match w {
        AnyIso::Explicit(w) => write_on_clock(path, bud, "the certificate", |out| {
            write_certificate(out, a.view(), b.view(), &Witness::Iso(w))
        }),
        AnyIso::Thin(f, g) => {
            let (p, q) = thin_pair(a, b)?;
            on_clock(bud, "writing the certificate")?;
            write_on_clock(path, bud, "the certificate", |out| {
                write_certificate(
                    out,
                    CategoryRef::Thin(&p),
                    CategoryRef::Thin(&q),
                    &Witness::Thin(Claim::Isomorphism, f, g),
                )
            })
        }
    }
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

/// The library's skeleton of a checked category.
#[allow(clippy::large_enum_variant)] // one value per run
enum SkeletonOf<'c> {
    /// Of an explicit category: the skeleton, its classes and the equivalence.
    Explicit(&'c Category, Skeleton),
    /// Of a preorder: its poset of components, the retraction and the inclusion.
    Thin(&'c Preorder, Preorder, MonotoneMap, MonotoneMap),
}

impl SkeletonOf<'_> {
    /// The number of isomorphism classes.
    fn n_classes(&self) -> usize {
        match self {
            SkeletonOf::Explicit(_, s) => s.classes.len(),
            SkeletonOf::Thin(p, ..) => p.n_components(),
        }
    }

    /// The members of class `k` (its representative first).
    fn class(&self, k: usize) -> Vec<usize> {
        match self {
            SkeletonOf::Explicit(_, s) => s.classes[k].iter().map(|x| x.index()).collect(),
            SkeletonOf::Thin(p, ..) => p.members(k).iter().map(|x| x.index()).collect(),
        }
    }

    /// The representative of class `k`.
    fn rep(&self, k: usize) -> usize {
        match self {
            SkeletonOf::Explicit(_, s) => s.representatives[k].index(),
            SkeletonOf::Thin(p, ..) => p.members(k)[0].index(),
        }
    }

    /// The size of the skeleton.
    fn size(&self) -> SizeJson {
        match self {
            SkeletonOf::Explicit(_, s) => SizeJson {
                objects: s.category.n_objects(),
                arrows: s.category.n_arrows().to_string(),
            },
            SkeletonOf::Thin(_, s, ..) => SizeJson {
                objects: s.n_objects(),
                arrows: s.n_arrows().to_string(),
            },
        }
    }
}

/// Runs `catcheck skeleton`.
pub fn skeleton(a: SkeletonArgs) -> Result<i32, CliError> {
    let budget = super::watch::observed(a.budget.budget()?);
    let run = skeleton_run(&a, &budget);
    let limit = || super::check::ran_out(&budget, a.budget.time.timeout);
    let fields = Map::from_iter([("category".to_string(), Value::from(a.category.clone()))]);
    finish_with("skeleton", a.json, limit, fields, run)
}

fn skeleton_run(a: &SkeletonArgs, budget: &Budget) -> Result<i32, Stop> {
    let watch = Watch::start("catcheck skeleton", a.json);
    let named = resolve(&a.category, a.format, budget)?;
    let c = checked_until(named, &super::check::kernel_stop(budget))?;
    // The library reports its phases (invertible arrows, skeleton table, ...).
    super::watch::stage("skeleton");
    let s = match &c.category {
        Checked::Explicit(cat) => match catcheck::search::skeleton::skeleton_within(cat, budget) {
            Err(s) => {
                let reason = format!("{}: stopped in the {s}", c.label);
                return Err(Stop::Undecided(reason, s.phase));
            }
            Ok(r) => SkeletonOf::Explicit(cat, r.map_err(internal)?),
        },
        Checked::Thin(p) => {
            let (s, r, i) = thin_skeleton(p).map_err(internal)?;
            SkeletonOf::Thin(p, s, r, i)
        }
    };
    // The emitted file and the certificate are written as they are made, on the clock: for
    // 1,000,000 objects building them whole took seconds and gigabytes.
    on_clock(budget, "writing the skeleton")?;
    if let Some(path) = &a.emit {
        write_on_clock(path, budget, "the skeleton", |w| {
            write_skeleton_file(w, &c.label, &s)
        })?;
    }
    if let Some(path) = &a.certificate {
        write_on_clock(path, budget, "the certificate", |w| {
            write_skeleton_certificate(w, &c.category, &s)
        })?;
    }
    let names = obj_names(&c.category);
    on_clock(budget, "naming the skeleton")?;
    watch.finish();
    if a.json {
        print_skeleton_json(&c, &s, &names)?;
    } else {
        print_skeleton_text(&c, &s, &names)?;
    }
    Ok(EXIT_HOLDS)
}

/// Writes the `--emit` file of a skeleton (the bytes of its [`TheoryFile`], streamed).
fn write_skeleton_file(
    out: &mut dyn std::io::Write,
    label: &str,
    s: &SkeletonOf,
) -> std::io::Result<()> {
    match s {
        SkeletonOf::Explicit(cat, s) => {
            let (w, sk) = (&s.witness, &s.category);
            let (cn, sn) = (EntryNames::of(cat), EntryNames::of(sk));
            write_theory_file(
                out,
                &format!("the skeleton of {label}, with its retraction and inclusion"),
                &mut [
                    &mut |o| write_category_entry(o, "C", cat, &cn),
                    &mut |o| write_category_entry(o, "skeleton", sk, &sn),
                    &mut |o| {
                        write_functor_entry(
                            o,
                            "retraction",
                            ("C", &cn),
                            ("skeleton", &sn),
                            &w.forward,
                        )
                    },
                    &mut |o| {
                        write_functor_entry(
                            o,
                            "inclusion",
                            ("skeleton", &sn),
                            ("C", &cn),
                            &w.backward,
                        )
                    },
                ],
            )
        }
        SkeletonOf::Thin(_, s, ..) => write_theory_file(
            out,
            &format!("the skeleton of {label} (its poset of strongly connected components)"),
            &mut [&mut |o| write_thin_entry(o, "skeleton", s, &EntryNames::thin(s))],
        ),
    }
}

/// Writes the `--certificate` of a skeleton: the equivalence `c ≃ skeleton`.
fn write_skeleton_certificate(
    out: &mut dyn std::io::Write,
    c: &Checked,
    s: &SkeletonOf,
) -> std::io::Result<()> {
    match s {
        SkeletonOf::Explicit(_, s) => write_certificate(
            out,
            c.view(),
            CategoryRef::Explicit(s.category.table()),
            &Witness::Equivalence(&s.witness),
        ),
        SkeletonOf::Thin(_, s, r, i) => write_certificate(
            out,
            c.view(),
            CategoryRef::Thin(s),
            &Witness::Thin(Claim::Equivalence, r, i),
        ),
    }
}

/// The equivalence of a skeleton by names.
fn skeleton_witness_json(s: &SkeletonOf) -> Value {
    match s {
        SkeletonOf::Explicit(cat, s) => {
            let (w, sk) = (&s.witness, &s.category);
            to_value(SkeletonWitnessJson {
                retraction: functor_json(cat, sk, &w.forward),
                inclusion: functor_json(sk, cat, &w.backward),
                unit: nat_json(cat, cat, &w.unit),
                counit: nat_json(sk, sk, &w.counit),
            })
        }
        SkeletonOf::Thin(p, s, r, i) => to_value(ThinSkeletonWitnessJson {
            retraction: monotone_json(p, s, r),
            inclusion: monotone_json(s, p, i),
        }),
    }
}

fn print_skeleton_json(c: &Loaded, s: &SkeletonOf, names: &[String]) -> Result<(), CliError> {
    let classes: Vec<Vec<&str>> = (0..s.n_classes())
        .map(|k| s.class(k).iter().map(|&x| names[x].as_str()).collect())
        .collect();
    let reps: Vec<&str> = (0..s.n_classes())
        .map(|k| names[s.rep(k)].as_str())
        .collect();
    let full = json!({
        "command": "skeleton",
        "category": c.label,
        "objects": c.category.n_objects(),
        "classes": classes,
        "representatives": reps,
        "skeleton": s.size(),
        "witness": skeleton_witness_json(s),
    });
    super::print_json("skeleton", &full)
}

fn print_skeleton_text(c: &Loaded, s: &SkeletonOf, names: &[String]) -> Result<(), CliError> {
    let size = s.size();
    let n = s.n_classes();
    outln!(
        "{}: {} objects in {n} isomorphism classes; skeleton with {} objects and {} arrows (equivalence re-checked by the core)",
        c.label,
        c.category.n_objects(),
        size.objects,
        size.arrows
    )?;
    for k in 0..n.min(SHOW) {
        let class: Vec<&str> = s.class(k).iter().map(|&x| names[x].as_str()).collect();
        outln!(
            "  class {k}: representative {}: {{{}}}",
            class[0],
            class.join(", ")
        )?;
    }
    if n > SHOW {
        outln!("  ... ({} more classes; --json gives all)", n - SHOW)?;
    }
    Ok(())
}

// ---------------------------------------------------------------- equivalence

/// The two categories of `catcheck equivalence`, and the theory file they both come from (for
/// its candidate functor), loaded once.
fn two_categories(
    a: &EquivalenceArgs,
    bud: &Budget,
) -> Result<(Loaded, Loaded, Option<Theory>), Stop> {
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
                            load_in(&t, lf, Some(ln), bud)?,
                            load_in(&t, rf, Some(rn), bud)?,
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
                load_in(&t, file, Some(&l), bud)?,
                load_in(&t, file, Some(&r), bud)?,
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
    let run = equivalence_run(&a);
    finish("equivalence", a.json, a.budget.time.timeout, run)
}

fn equivalence_run(a: &EquivalenceArgs) -> Result<i32, Stop> {
    let bud = super::watch::observed(a.budget.budget()?);
    let watch = Watch::start("catcheck equivalence", a.json);
    let (l, r, theory) = two_categories(a, &bud)?;
    let (name, cand) = candidate(&l, &r, theory.as_ref()).unzip();
    super::watch::stage("search");
    let mut cmp = compare(&l.category, &r.category, cand, &bud).map_err(internal)?;
    cmp.equivalence.decision = limit_named(cmp.equivalence.decision, &bud);
    cmp.isomorphism = limit_named(cmp.isomorphism, &bud);
    if let Decision::Yes(w) = &cmp.equivalence.decision {
        let thin = witness_kinds(w, &l.category, &r.category)?;
        if let Some(path) = &a.certificate {
            on_clock(&bud, "writing the certificate")?;
            write_on_clock(path, &bud, "the certificate", |out| {
                write_equivalence_certificate(out, &l, &r, w, thin.as_ref())
            })?;
        }
        on_clock(&bud, "writing the equivalence")?;
    }
    watch.finish();
    let name = name.filter(|_| cmp.candidate.is_some());
    if a.json {
        print_equivalence_json(&l, &r, &cmp, name)?;
    } else {
        print_equivalence_text(&l, &r, &cmp, name)?;
    }
    Ok(exit_of(&cmp.equivalence.decision))
}

/// The preorders of a thin witness (`None` for an explicit one); an error for a witness of
/// the wrong kind.
fn witness_kinds(
    w: &AnyEquivalence,
    a: &Checked,
    b: &Checked,
) -> Result<Option<(Preorder, Preorder)>, CliError> {
    match (w, a, b) {
        (AnyEquivalence::Explicit(_), Checked::Explicit(_), Checked::Explicit(_)) => Ok(None),
        (AnyEquivalence::Explicit(_), _, _) => Err(CliError(
            "internal error: an explicit witness between thin categories".into(),
        )),
        (AnyEquivalence::Thin(..), _, _) => thin_pair(a, b).map(Some),
    }
}

/// Writes the certificate of an equivalence `l ≃ r` (`thin`: the preorders of a thin
/// witness).
fn write_equivalence_certificate(
    out: &mut dyn std::io::Write,
    l: &Loaded,
    r: &Loaded,
    w: &AnyEquivalence,
    thin: Option<&(Preorder, Preorder)>,
) -> std::io::Result<()> {
    match (w, thin) {
        (AnyEquivalence::Thin(f, g), Some((p, q))) => write_certificate(
            out,
            CategoryRef::Thin(p),
            CategoryRef::Thin(q),
            &Witness::Thin(Claim::Equivalence, f, g),
        ),
        (AnyEquivalence::Explicit(w), _) => write_certificate(
            out,
            l.category.view(),
            r.category.view(),
            &Witness::Equivalence(w),
        ),
        _ => out.write_all(b"null"),
    }
}

/// The candidate's verdict: whether it is an equivalence (unknown when the budget ran out
/// before it was decided), and why.
fn candidate_verdict(v: &Result<AnyEquivalence, CandidateError>) -> (Option<bool>, String) {
    let stopped = matches!(v, Err(CandidateError::Stopped(_)));
    let reason = match v {
        Ok(_) => {
            "full, faithful and essentially surjective; witness re-checked by the core".to_string()
        }
        Err(why) => why.to_string(),
    };
    ((!stopped).then_some(v.is_ok()), reason)
}

fn print_equivalence_json(
    l: &Loaded,
    r: &Loaded,
    cmp: &Comparison,
    candidate: Option<&str>,
) -> Result<(), CliError> {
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
    if let (Some(name), Some(verdict)) = (candidate, &cmp.candidate) {
        let (is, reason) = candidate_verdict(verdict);
        out["candidate"] = json!({"functor": name, "equivalence": is, "reason": reason});
    }
    if let Decision::Yes(w) = &eq.decision {
        out["witness"] = match (w, &l.category, &r.category) {
            (AnyEquivalence::Explicit(w), Checked::Explicit(c), Checked::Explicit(d)) => {
                equivalence_json(c, d, w, true)
            }
            (AnyEquivalence::Thin(f, g), _, _) => {
                let (p, q) = thin_pair(&l.category, &r.category)?;
                to_value(PairJson {
                    forward: monotone_json(&p, &q, f),
                    backward: monotone_json(&q, &p, g),
                })
            }
            _ => Value::Null,
        };
    }
    if let Decision::Yes(w) = iso {
        out["isomorphism"] = iso_witness_json(&l.category, &r.category, w, true);
    }
    super::print_json("equivalence", &out)
}

fn print_equivalence_text(
    l: &Loaded,
    r: &Loaded,
    cmp: &Comparison,
    candidate: Option<&str>,
) -> Result<(), CliError> {
    let (eq, iso) = (&cmp.equivalence, &cmp.isomorphism);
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
    if let (Some(name), Some(verdict)) = (candidate, &cmp.candidate) {
        let (is, reason) = candidate_verdict(verdict);
        let is = match is {
            Some(true) => "an equivalence",
            Some(false) => "not an equivalence",
            None => "undecided",
        };
        outln!("candidate {name}: {is} ({reason})")?;
    }
    let Decision::Yes(w) = &eq.decision else {
        return Ok(());
    };
    let (fl, gl) = (
        format!("F: {} → {}", l.label, r.label),
        format!("G: {} → {}", r.label, l.label),
    );
    match (w, &l.category, &r.category) {
        (AnyEquivalence::Explicit(w), Checked::Explicit(c), Checked::Explicit(d)) => {
            let (cn, dn) = (Names::of(c), Names::of(d));
            outln!("{fl}")?;
            show_explicit(&cn, &dn, &w.forward)?;
            outln!("{gl}")?;
            show_explicit(&dn, &cn, &w.backward)?;
        }
        (AnyEquivalence::Thin(f, g), _, _) => {
            let (p, q) = thin_pair(&l.category, &r.category)?;
            let (pn, qn) = (Names::thin(&p), Names::thin(&q));
            outln!("{fl}")?;
            show_monotone(&pn, &qn, f)?;
            outln!("{gl}")?;
            show_monotone(&qn, &pn, g)?;
            outln!("η: Id ⇒ G∘F and ε: F∘G ⇒ Id: each component is a reachability fact x ≅ G(F x), F(G y) ≅ y, checked by the core")?;
        }
        _ => {}
    }
    Ok(())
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
    let run = funcat_run(&a);
    finish("funcat", a.json, a.budget.time.timeout, run)
}

fn funcat_run(a: &FuncatArgs) -> Result<i32, Stop> {
    let bud = super::watch::observed(a.budget.budget()?);
    // Reading and the kernel's check; building Fun(A, B) has a spinner of its own.
    let watch = Watch::start("catcheck funcat", a.json);
    let s = load(&a.source, a.format, &bud)?;
    let t = load(&a.target, a.format, &bud)?;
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
        Err(e) => return Err(internal(e).into()),
    };
    let cat = &fc.category;
    if let Some(path) = &a.emit {
        let description = format!(
            "Fun(A, B) for A = {}, B = {}: object Fi is functor i, arrow tj natural transformation j",
            s.label, t.label
        );
        write_on_clock(path, &bud, "Fun(A, B)", |w| {
            write_theory_file(
                w,
                &description,
                &mut [
                    &mut |o| write_category_entry(o, "A", &c, &EntryNames::of(&c)),
                    &mut |o| write_category_entry(o, "B", &d, &EntryNames::of(&d)),
                    &mut |o| write_category_entry(o, "Fun", cat, &EntryNames::of(cat)),
                ],
            )
        })?;
    }
    if a.json {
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
        let (cn, dn) = (Names::of(&c), Names::of(&d));
        for (i, f) in fc.functors.iter().enumerate().take(SHOW) {
            outln!("F{i}:")?;
            show_explicit(&cn, &dn, f)?;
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
    let run = verify_run(&a);
    finish("verify", a.json, a.time.timeout, run)
}

fn verify_run(a: &VerifyArgs) -> Result<i32, Stop> {
    // The clock starts before the certificate is read: the reading looks at it.
    let budget = super::watch::observed(a.time.budget()?);
    let watch = Watch::start("catcheck verify", a.json);
    let file = catcheck::theory::input_name(&a.certificate);
    let text = read_text_within(&a.certificate, &budget).map_err(|e| read_fail(e, &file))?;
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
            return Err(Stop::Undecided(format!("{file}: stopped in {s}"), phase));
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
        // Malformed (and any kind of error added later): "not a valid certificate: ...", an
        // error like every other: its message on standard error only, `--json` or not.
        Err(e) => return Err(Stop::Error(CliError(format!("{file}: {e}")))),
    };
    if a.json {
        super::print_json("verify", &out)?;
    } else if code == EXIT_HOLDS {
        outln!(
            "verified: {file}: {} ({}), re-checked by the core",
            out["claim"].as_str().unwrap_or("?"),
            out["kind"].as_str().unwrap_or("?")
        )?;
    } else {
        outln!("{file}: {}", out["reason"].as_str().unwrap_or(""))?;
    }
    Ok(code)
}
