//! Checking every entry of a theory file: the verdicts `catcheck check` prints.
//!
//! Each entry kind is checked by the core: categories by the axiom checks, thin categories are
//! valid by construction (the preorder is built by closure), functors by the functor laws (or
//! monotonicity), natural transformations by naturality (and invertibility when claimed). A
//! functor or transformation whose categories are invalid is reported as not checkable. An entry
//! of a kind added to the reader (see `crate::theory::kind`) is summarised and checked by its
//! kind ([`Extension::summary`](crate::theory::Extension::summary),
//! [`Extension::problems`](crate::theory::Extension::problems)): this module knows no added
//! kind.
//!
//! The verdicts are typed values; their `serde::Serialize` form is the JSON of `catcheck check
//! --json` (the caller serializes them).

use crate::core::axioms::{
    check_category, check_category_until, AssocMethod, Report, Stopped, Violation,
};
use crate::core::explicit::FiniteCategory;
use crate::core::functor::{check_functor_until, check_natural_until};
use crate::core::thin_functor::{check_monotone_until, check_thin_natural_until};
use crate::core::CategoryRef;
use crate::theory::{
    table, Body, CategoryEntry, Entry, FunctorEntry, FunctorMap, Kinds, NaturalEntry, Theory,
    TheoryError,
};
use hashbrown::HashSet;
use serde::Serialize;
use std::fmt;

/// One entry's verdict.
#[derive(Debug, Clone, Serialize)]
pub struct Verdict {
    /// The entry's name (or `file:line` for a table line).
    pub name: String,
    /// The entry's kind.
    pub kind: &'static str,
    /// Whether it is valid.
    pub valid: bool,
    /// A one-line summary (sizes; not in the JSON).
    #[serde(skip)]
    pub summary: String,
    /// The counterexamples.
    pub errors: Vec<Counterexample>,
    /// The sizes (JSON fields beside the others).
    #[serde(flatten)]
    pub sizes: Sizes,
}

/// One counterexample of a verdict: `{"kind", "message", "at"?}` in the JSON.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Counterexample {
    /// A stable machine-readable kind.
    pub kind: &'static str,
    /// What is wrong, in words.
    pub message: String,
    /// Where in the file (a JSON path or `line K`), when known.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub at: Option<String>,
}

impl Counterexample {
    fn new(kind: &'static str, message: String, at: Option<&str>) -> Self {
        Counterexample {
            kind,
            message,
            at: at.map(str::to_string),
        }
    }
}

/// The sizes a verdict reports (each present only where it applies).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize)]
pub struct Sizes {
    /// The line of a table file.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub line: Option<usize>,
    /// The number of objects.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub objects: Option<usize>,
    /// The number of arrows (a decimal string: it can exceed 2^64 for thin categories).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub arrows: Option<String>,
    /// The number of strongly connected components (thin categories).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub components: Option<usize>,
    /// Whether the counterexamples were cut at the limit (explicit categories).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub truncated: Option<bool>,
}

impl Verdict {
    fn new(name: String, kind: &'static str) -> Self {
        Verdict {
            name,
            kind,
            valid: true,
            summary: String::new(),
            errors: Vec::new(),
            sizes: Sizes::default(),
        }
    }

    fn push(&mut self, kind: &'static str, message: String) {
        self.errors.push(Counterexample::new(kind, message, None));
    }

    /// Invalid, with one counterexample (a functor or transformation that cannot be checked).
    fn fail(mut self, kind: &'static str, message: String) -> Self {
        self.valid = false;
        self.push(kind, message);
        self
    }
}

/// `category, 2 objects, 3 arrows`.
fn category_summary(c: &FiniteCategory) -> String {
    format!(
        "category, {}, {}",
        plural(c.n_objects(), "object"),
        plural(c.n_arrows(), "arrow")
    )
}

/// Where in the file a violation's composite was given, if it was.
fn violation_path(e: &CategoryEntry, v: &Violation) -> Option<String> {
    let key = match *v {
        Violation::WrongHomSet { g, f, .. } => (g, f),
        Violation::LeftUnit { f, identity, .. } => (identity, f),
        Violation::RightUnit { f, identity, .. } => (f, identity),
        _ => return None,
    };
    e.composite_path(key.0, key.1)
}

/// Checks one entry of a theory, keeping at most `limit` counterexamples. `invalid` names the
/// explicit categories of the file already found invalid (entries refer only to earlier ones, so
/// [`check_theory`] knows them by the time they are used): a functor or transformation between
/// them is reported as not checkable, without checking their axioms again.
pub fn check_entry(
    t: &Theory,
    e: &Entry,
    m: AssocMethod,
    limit: usize,
    invalid: &HashSet<String>,
) -> Verdict {
    match check_entry_until(t, e, m, limit, invalid, &|| false) {
        Ok(v) => v,
        // A predicate that never says stop never stops the check.
        Err(_) => Verdict::new(e.name.clone(), e.kind()),
    }
}

/// How far the check of one entry got when its stop predicate said stop: the phase (of the
/// axiom check, `typing`, `units`, `generating_set`, `associativity`; or `functor`, `natural`
/// for the kernel's check of a functor or natural transformation entry), its steps done of
/// its total, and the same in words.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EntryStopped {
    /// The phase.
    pub phase: &'static str,
    /// Its steps done.
    pub done: u64,
    /// Its steps in all.
    pub total: u64,
    /// In words: `checked associativity for 1,234 of 8,000,000,000 triples`, `the kernel's
    /// check of the functor: 65,536 of 1,000,000 composable pairs`.
    pub progress: String,
}

impl From<Stopped> for EntryStopped {
    fn from(s: Stopped) -> Self {
        EntryStopped {
            phase: s.phase.name(),
            done: s.done,
            total: s.total,
            progress: s.to_string(),
        }
    }
}

impl EntryStopped {
    fn kernel(phase: &'static str, what: &str, s: crate::core::CheckStopped) -> Self {
        EntryStopped {
            phase,
            done: s.done,
            total: s.total,
            progress: format!("the kernel's check of the {what}: {s}"),
        }
    }
}

/// [`check_entry`] whose axiom check asks `stop` as it goes
/// ([`crate::core::axioms::check_category_until`]), and so do the kernel's checks of a functor
/// or natural transformation ([`crate::core::check_functor_until`] and the like): `Err` with
/// how far it got when it said stop.
pub fn check_entry_until(
    t: &Theory,
    e: &Entry,
    m: AssocMethod,
    limit: usize,
    invalid: &HashSet<String>,
    stop: &dyn Fn() -> bool,
) -> Result<Verdict, EntryStopped> {
    let mut v = Verdict::new(e.name.clone(), e.kind());
    match &e.body {
        Body::Category(ce) => return check_category_entry(v, ce, m, limit, stop),
        Body::Thin(p) => {
            v.summary = format!(
                "thin category, {}, {} arrows, {}",
                plural(p.n_objects(), "object"),
                p.n_arrows(),
                plural(p.n_components(), "strongly connected component")
            );
            v.sizes = Sizes {
                objects: Some(p.n_objects()),
                arrows: Some(p.n_arrows().to_string()),
                components: Some(p.n_components()),
                ..Sizes::default()
            };
        }
        Body::Functor(fe) => return check_functor_entry(t, v, fe, limit, invalid, stop),
        Body::Natural(ne) => return check_natural_entry(t, v, ne, limit, invalid, stop),
        // An added kind summarises and checks its own entries.
        Body::Extension(x) => {
            v.summary = x.summary();
            for p in x.problems() {
                v.push(p.kind, p.message);
            }
            v.valid = v.errors.is_empty();
        }
    }
    Ok(v)
}

/// The verdict `v` on an explicit category: the kernel's check of its axioms, asking `stop`.
fn check_category_entry(
    mut v: Verdict,
    ce: &CategoryEntry,
    m: AssocMethod,
    limit: usize,
    stop: &dyn Fn() -> bool,
) -> Result<Verdict, EntryStopped> {
    let c = &ce.category;
    let r: Report = check_category_until(c, m, limit, stop).map_err(EntryStopped::from)?;
    v.valid = r.is_valid();
    for x in &r.violations {
        v.errors.push(Counterexample::new(
            x.kind(),
            x.describe(c),
            violation_path(ce, x).as_deref(),
        ));
    }
    v.summary = category_summary(c);
    v.sizes = Sizes {
        objects: Some(c.n_objects()),
        arrows: Some(c.n_arrows().to_string()),
        truncated: Some(r.truncated),
        ..Sizes::default()
    };
    Ok(v)
}

/// The verdict `v` on a functor of `t`: its categories must resolve and be valid, then the
/// kernel's check of the map (explicit or thin), asking `stop`.
fn check_functor_entry(
    t: &Theory,
    mut v: Verdict,
    fe: &FunctorEntry,
    limit: usize,
    invalid: &HashSet<String>,
    stop: &dyn Fn() -> bool,
) -> Result<Verdict, EntryStopped> {
    let (Some(src), Some(dst)) = (t.category_view(&fe.source), t.category_view(&fe.target)) else {
        return Ok(v.fail("unresolved", "source or target missing".into()));
    };
    v.summary = format!("functor {} → {}", fe.source, fe.target);
    if let Some(bad) = invalid_category(&[&fe.source, &fe.target], invalid) {
        return Ok(v.fail(
            "invalid_category",
            format!("cannot check: {bad} is not a valid category"),
        ));
    }
    match (&fe.map, src, dst) {
        (FunctorMap::Explicit(f), CategoryRef::Explicit(s), CategoryRef::Explicit(d)) => {
            let vs = check_functor_until(s, d, f, limit, stop)
                .map_err(|x| EntryStopped::kernel("functor", "functor", x))?;
            for x in vs {
                v.push(x.kind(), x.describe(s, d, f));
            }
        }
        (FunctorMap::Thin(f), CategoryRef::Thin(s), CategoryRef::Thin(d)) => {
            let vs = check_monotone_until(s, d, f, limit, stop)
                .map_err(|x| EntryStopped::kernel("functor", "functor", x))?;
            for x in vs {
                v.push(x.kind(), x.describe(s, d, f));
            }
        }
        _ => v.push(
            "mismatch",
            "functor kind does not match its categories".into(),
        ),
    }
    v.valid = v.errors.is_empty();
    Ok(v)
}

/// The verdict `v` on a natural transformation of `t`: its functors and their categories must
/// resolve and be valid, then the kernel's check of the components (explicit or thin),
/// asking `stop`.
fn check_natural_entry(
    t: &Theory,
    mut v: Verdict,
    ne: &NaturalEntry,
    limit: usize,
    invalid: &HashSet<String>,
    stop: &dyn Fn() -> bool,
) -> Result<Verdict, EntryStopped> {
    let fun = |n: &str| match t.get(n).map(|e| &e.body) {
        Some(Body::Functor(f)) => Some(f),
        _ => None,
    };
    let (Some(f), Some(g)) = (fun(&ne.source), fun(&ne.target)) else {
        return Ok(v.fail("unresolved", "source or target functor missing".into()));
    };
    v.summary = format!(
        "natural {} {} ⇒ {} ({} → {})",
        if ne.iso {
            "isomorphism"
        } else {
            "transformation"
        },
        ne.source,
        ne.target,
        f.source,
        f.target
    );
    if let Some(bad) = invalid_category(&[&f.source, &f.target], invalid) {
        return Ok(v.fail(
            "invalid_category",
            format!("cannot check: {bad} is not a valid category"),
        ));
    }
    let (Some(src), Some(dst)) = (t.category_view(&f.source), t.category_view(&f.target)) else {
        return Ok(v.fail("unresolved", "source or target missing".into()));
    };
    match (&f.map, &g.map, src, dst, &ne.components) {
        (
            FunctorMap::Explicit(ff),
            FunctorMap::Explicit(gg),
            CategoryRef::Explicit(s),
            CategoryRef::Explicit(d),
            Some(tt),
        ) => {
            let vs = check_natural_until(s, d, ff, gg, tt, ne.iso, limit, stop)
                .map_err(|x| EntryStopped::kernel("natural", "natural transformation", x))?;
            for x in vs {
                v.push(x.kind(), x.describe(s, d, ff, gg, tt));
            }
        }
        (
            FunctorMap::Thin(ff),
            FunctorMap::Thin(gg),
            CategoryRef::Thin(s),
            CategoryRef::Thin(d),
            None,
        ) => {
            let vs = check_thin_natural_until(s, d, ff, gg, ne.iso, limit, stop)
                .map_err(|x| EntryStopped::kernel("natural", "natural transformation", x))?;
            for x in vs {
                v.push(x.kind(), x.describe(s, d, ff));
            }
        }
        _ => v.push(
            "mismatch",
            "transformation kind does not match its functors".into(),
        ),
    }
    v.valid = v.errors.is_empty();
    Ok(v)
}

/// The first of `names` that is an invalid explicit category.
fn invalid_category(names: &[&str], invalid: &HashSet<String>) -> Option<String> {
    names
        .iter()
        .find(|n| invalid.contains(**n))
        .map(|n| n.to_string())
}

/// Checks every entry of a theory, in file order; each category's axioms are checked once.
pub fn check_theory(t: &Theory, m: AssocMethod, limit: usize) -> Vec<Verdict> {
    check_theory_until(t, m, limit, &|| false).verdicts
}

/// Where a check of a theory or table file stopped because its stop predicate said so (the
/// time limit): which entry or table line, and how far its axiom check got. Its `Serialize`
/// form is the fields of the undecided record of `catcheck check --json`.
#[derive(Debug, Clone, Serialize)]
pub struct CheckStopped {
    /// The entry's name (or `file:K` for a table line).
    pub name: String,
    /// The entry's position in the file, from 1 (or the table line's number, `K`).
    pub position: usize,
    /// How many entries (or table lines) the file has (`None`: not known, for a table file
    /// read line by line; the JSON record then has no `of`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub of: Option<usize>,
    /// The phase of the axiom check (`typing`, `units`, `generating_set`, `associativity`), of
    /// the kernel's check of a functor or natural transformation entry (`functor`, `natural`),
    /// or `reading`.
    pub phase: &'static str,
    /// The steps of that phase done.
    pub done: u64,
    /// The steps of that phase in all.
    pub total: u64,
    /// The same in words: `checked associativity for 1,234 of 8,000,000,000 triples`.
    pub progress: String,
}

impl CheckStopped {
    fn new(name: String, position: usize, of: Option<usize>, s: EntryStopped) -> Self {
        CheckStopped {
            name,
            position,
            of,
            phase: s.phase,
            done: s.done,
            total: s.total,
            progress: s.progress,
        }
    }
}

/// The verdicts of the entries of a theory checked so far, and where the check stopped if
/// its predicate said so.
#[derive(Debug, Clone)]
pub struct TheoryCheck {
    /// One verdict per entry checked, in file order.
    pub verdicts: Vec<Verdict>,
    /// Where the check stopped (`None`: every entry was checked).
    pub stopped: Option<CheckStopped>,
}

/// [`check_theory`] that asks `stop` between entries and inside each axiom check: the entries
/// checked before it said stop, and where it stopped.
pub fn check_theory_until(
    t: &Theory,
    m: AssocMethod,
    limit: usize,
    stop: &dyn Fn() -> bool,
) -> TheoryCheck {
    let mut invalid = HashSet::new();
    let mut out = Vec::with_capacity(t.entries.len());
    let n = t.entries.len();
    for (i, e) in t.entries.iter().enumerate() {
        let v = match check_entry_until(t, e, m, limit, &invalid, stop) {
            Ok(v) => v,
            Err(s) => {
                return TheoryCheck {
                    verdicts: out,
                    stopped: Some(CheckStopped::new(e.name.clone(), i + 1, Some(n), s)),
                }
            }
        };
        if matches!(e.body, Body::Category(_)) && !v.valid {
            invalid.insert(e.name.clone());
        }
        out.push(v);
    }
    TheoryCheck {
        verdicts: out,
        stopped: None,
    }
}

/// The verdicts on the lines of a table file (`file` labels them `file:K`), or only their
/// summary: [`check_table`] and [`check_table_lines`] keep every verdict, the streaming
/// [`check_table_until`] and [`check_table_lines_until`] hand each one to their callback and
/// keep only the counts (a file of a million lines would otherwise keep a million verdicts).
#[derive(Debug, Clone)]
pub struct TableCheck {
    /// One verdict per table line checked, in file order ([`check_table`],
    /// [`check_table_lines`]); empty from the streaming variants, whose callback had them.
    pub verdicts: Vec<Verdict>,
    /// How many table lines were checked (each had a verdict).
    pub lines: usize,
    /// How many of them are not categories (INVALID, unreadable lines included).
    pub invalid: usize,
    /// The line number (`K` of `file:K`) of the first of them, if any.
    pub first_invalid: Option<usize>,
    /// Whether some line could not be read as a table (an input error, not an invalid
    /// category).
    pub unreadable: bool,
    /// Where the check stopped ([`check_table_until`]; `None`: every line was checked).
    pub stopped: Option<CheckStopped>,
}

impl TableCheck {
    /// Whether every line checked is a category (no INVALID or unreadable line).
    pub fn all_valid(&self) -> bool {
        self.invalid == 0
    }

    /// How many of the lines checked are categories.
    pub fn valid(&self) -> usize {
        self.lines - self.invalid
    }
}

/// Why a table file could not be checked.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum CheckError {
    /// The file holds no table line.
    NoTables {
        /// The file.
        file: String,
    },
    /// The file could not be read (its bytes are not text, it passes the size limit, ...).
    Read(TheoryError),
}

impl fmt::Display for CheckError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CheckError::NoTables { file } => write!(f, "{file}: no tables in the file"),
            CheckError::Read(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for CheckError {}

/// Checks every line of a table file's text, keeping at most `limit` counterexamples a line.
pub fn check_table(
    text: &str,
    file: &str,
    m: AssocMethod,
    limit: usize,
) -> Result<TableCheck, CheckError> {
    let mut kept = Vec::new();
    let none = crate::theory::ReadLimits::unlimited();
    let mut r = check_table_until(
        text,
        file,
        m,
        limit,
        &|| false,
        &none,
        &mut |v: &Verdict| {
            kept.push(v.clone());
            Ok::<(), CheckError>(())
        },
    )?;
    r.verdicts = kept;
    Ok(r)
}

/// [`check_table`] that asks `stop` between lines and inside each axiom check, and hands each
/// verdict to `each` as soon as it is known (so that a caller can print them as they come; an
/// error of `each`, a failed write, ends the check with that error). Only their summary is
/// returned ([`TableCheck::verdicts`] is empty: memory does not grow with the number of lines),
/// with where the check stopped. A line whose reading `read` stops (its deadline or stop flag,
/// [`crate::theory::ReadLimits`]) stops the check there too, with the phase `reading`.
pub fn check_table_until<E: From<CheckError>>(
    text: &str,
    file: &str,
    m: AssocMethod,
    limit: usize,
    stop: &dyn Fn() -> bool,
    read: &crate::theory::ReadLimits,
    each: &mut dyn FnMut(&Verdict) -> Result<(), E>,
) -> Result<TableCheck, E> {
    let n_lines = table::lines(text).count();
    let lines = table::lines(text).map(|(k, l)| Ok((k, l.to_string())));
    check_table_lines_until(lines, Some(n_lines), file, m, limit, stop, read, each)
}

/// [`check_table`] of lines read one at a time (`table::file_lines`), so that only one table
/// is in memory at once: a line that cannot be read ends the check with [`CheckError::Read`].
pub fn check_table_lines(
    lines: impl Iterator<Item = Result<(usize, String), TheoryError>>,
    file: &str,
    m: AssocMethod,
    limit: usize,
) -> Result<TableCheck, CheckError> {
    let mut kept = Vec::new();
    let none = crate::theory::ReadLimits::unlimited();
    let mut r = check_table_lines_until(lines, None, file, m, limit, &|| false, &none, &mut |v| {
        kept.push(v.clone());
        Ok::<(), CheckError>(())
    })?;
    r.verdicts = kept;
    Ok(r)
}

/// [`check_table_until`] of lines read one at a time ([`check_table_lines`]); `n_lines` is
/// their number when it is known (a file read line by line does not know it: its undecided
/// record then has no `of`). A line whose reading the deadline stopped
/// ([`crate::theory::ErrorKind::OutOfTime`]) stops the check with the phase `reading`; any
/// other reading error ends it with [`CheckError::Read`].
#[allow(clippy::too_many_arguments)]
pub fn check_table_lines_until<E: From<CheckError>>(
    lines: impl Iterator<Item = Result<(usize, String), TheoryError>>,
    n_lines: Option<usize>,
    file: &str,
    m: AssocMethod,
    limit: usize,
    stop: &dyn Fn() -> bool,
    read: &crate::theory::ReadLimits,
    each: &mut dyn FnMut(&Verdict) -> Result<(), E>,
) -> Result<TableCheck, E> {
    let mut out = TableCheck {
        verdicts: Vec::new(),
        lines: 0,
        invalid: 0,
        first_invalid: None,
        unreadable: false,
        stopped: None,
    };
    let reading = |k: usize, progress: String| CheckStopped {
        phase: "reading",
        progress,
        ..CheckStopped::new(
            format!("{file}:{k}"),
            k,
            n_lines,
            EntryStopped {
                phase: "reading",
                done: 0,
                total: 0,
                progress: String::new(),
            },
        )
    };
    let mut last = 0;
    for item in lines {
        let (k, line) = match item {
            Ok(x) => x,
            Err(e) if e.kind == crate::theory::ErrorKind::OutOfTime => {
                out.stopped = Some(reading(
                    last + 1,
                    format!("reading the table: {}", e.message),
                ));
                return Ok(out);
            }
            Err(e) => return Err(CheckError::Read(e).into()),
        };
        last = k;
        let line = line.as_str();
        let loc = format!("line {k}");
        let mut v = Verdict::new(format!("{file}:{k}"), "table");
        v.valid = false;
        v.sizes.line = Some(k);
        let stopped_at =
            |s: Stopped| CheckStopped::new(format!("{file}:{k}"), k, n_lines, s.into());
        if stop() {
            out.stopped = Some(reading(k, format!("table line {k} not started")));
            return Ok(out);
        }
        match table::parse_matrix_with(line, &loc, read) {
            Err(e) if e.kind == crate::theory::ErrorKind::OutOfTime => {
                out.stopped = Some(reading(k, format!("reading the table: {}", e.message)));
                return Ok(out);
            }
            Err(e) => {
                out.unreadable = true;
                v.summary = "unreadable".into();
                v.errors
                    .push(Counterexample::new("malformed", e.message, Some(&loc)));
            }
            Ok(mx) => match table::from_matrix(&mx) {
                Err(nc) => {
                    v.summary = format!("{} arrows", mx.len());
                    v.errors
                        .push(Counterexample::new("structure", nc.reason, Some(&loc)));
                }
                Ok(c) => {
                    let r = match check_category_until(&c, m, limit, stop) {
                        Ok(r) => r,
                        Err(s) => {
                            out.stopped = Some(stopped_at(s));
                            return Ok(out);
                        }
                    };
                    v.valid = r.is_valid();
                    v.summary = category_summary(&c);
                    v.sizes.objects = Some(c.n_objects());
                    v.sizes.arrows = Some(c.n_arrows().to_string());
                    for x in &r.violations {
                        v.errors
                            .push(Counterexample::new(x.kind(), x.describe(&c), Some(&loc)));
                    }
                }
            },
        }
        each(&v)?;
        out.lines += 1;
        if !v.valid {
            out.invalid += 1;
            out.first_invalid.get_or_insert(k);
        }
    }
    if out.lines == 0 {
        return Err(CheckError::NoTables {
            file: file.to_string(),
        }
        .into());
    }
    Ok(out)
}

/// Reads `bytes` as a theory file (with `kinds`) and as a table file and checks everything in
/// them; the fuzz target and its stable-toolchain replay test call this, which must never
/// panic.
pub fn fuzz_one(bytes: &[u8], kinds: &Kinds, limits: &crate::theory::ReadLimits) {
    let Ok(text) = std::str::from_utf8(bytes) else {
        return;
    };
    if let Ok(t) = crate::theory::parse_str_within(text, "fuzz", kinds, limits.budget()) {
        for m in [AssocMethod::Reference, AssocMethod::Generators] {
            let _ = check_theory(&t, m, 3);
        }
    }
    for (k, line) in table::lines(text) {
        if let Ok(mx) = table::parse_matrix_with(line, &format!("line {k}"), limits) {
            if mx.len() <= 64 {
                if let Ok(c) = table::from_matrix(&mx) {
                    let r = check_category(&c, AssocMethod::Reference, 3);
                    let g = check_category(&c, AssocMethod::Generators, 3);
                    assert_eq!(
                        r.is_valid(),
                        g.is_valid(),
                        "the two associativity checks disagree"
                    );
                }
            }
        }
    }
}

/// `1 object`, `2 objects`.
pub(crate) fn plural(n: usize, word: &str) -> String {
    if n == 1 {
        format!("1 {word}")
    } else {
        format!("{n} {word}s")
    }
}
