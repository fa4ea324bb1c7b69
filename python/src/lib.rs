//! The native module `catcheck._catcheck` of the Python package `catcheck`: thin wrappers of
//! the Rust library. The Python package (`python/catcheck/__init__.py`) re-exports these and
//! adds what is easier in Python (NumPy arrays, the transition-system classes).
//!
//! Every call validates its arguments before the library sees them (no panic crosses into
//! Python), releases the GIL while it works, and runs the work on a worker thread while the
//! calling thread checks for signals every 50 ms: Ctrl-C (`KeyboardInterrupt`) sets a stop
//! flag, and the call raises `KeyboardInterrupt`. The flag is read by the searches, skeletons,
//! canonical forms and the readers (the stop flag is in the [`Budget`] of each call), the kernel's
//! axiom checks (`check_until`), the exact counts
//! ([`catcheck::count::exact_counts_until`]) and the simulation
//! ([`catcheck::gripper::Progress::stop`]).

#![deny(missing_docs)]

use catcheck::check::{check_entry_until, check_table_until, CheckError, Verdict};
use catcheck::core::axioms::AssocMethod;
use catcheck::core::thin_functor::MonotoneMap;
use catcheck::core::{
    Category, Checked, EquivalenceWitness, FiniteCategory, Functor, NaturalTransformation, Preorder,
};
use catcheck::count::{
    exact_counts_until, log10_natural, BlockModel, CountError, MAX_EXACT_TOP, MAX_SIZE,
};
use catcheck::gripper::{simulate_with, Keep, Params, Progress, Tracker, MAX_RUNS};
use catcheck::mob::definitions::Options;
use catcheck::search::emit::{functor_map, names, thin_names};
use catcheck::search::equivalence::{compare, AnyEquivalence};
use catcheck::search::functors::{search as functor_search, Constraints};
use catcheck::search::iso::{any_isomorphism, as_preorder, AnyIso, Decision};
use catcheck::search::thin::{monotone_maps, ThinConstraints};
use catcheck::search::{Budget, Completion};
use catcheck::theory::{self, table};
use hashbrown::HashSet;
use pyo3::create_exception;
use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::{json, Value};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{mpsc, Arc};
use std::time::Duration;

create_exception!(
    catcheck,
    CatcheckError,
    PyValueError,
    "An error of catcheck: the message `catcheck` prints for the same input (without its \
     `catcheck: ` prefix)."
);
create_exception!(
    catcheck,
    InvalidCategory,
    CatcheckError,
    "A table or entry that is not a category. `violations` lists the counterexamples as \
     `catcheck check` prints them; `counterexamples` gives them as dicts (`kind`, `message`, \
     `at`)."
);

/// How many counterexamples an invalid category reports by default (`catcheck check`'s
/// `--max-errors`).
const DEFAULT_MAX_ERRORS: usize = 3;

/// How often the calling thread looks for signals while the worker runs.
const POLL: Duration = Duration::from_millis(50);

fn error(msg: impl std::fmt::Display) -> PyErr {
    CatcheckError::new_err(msg.to_string())
}

/// The version of the `catcheck` crate these bindings were built from (the root Cargo.toml's
/// `[package] version`, read at build time).
fn crate_version() -> &'static str {
    const ROOT: &str = include_str!("../../Cargo.toml");
    let mut in_package = false;
    for line in ROOT.lines() {
        let l = line.trim();
        if l.starts_with('[') {
            in_package = l == "[package]";
        } else if in_package {
            if let Some(v) = l.strip_prefix("version") {
                if let Some(v) = v.trim_start().strip_prefix('=') {
                    return v.trim().trim_matches('"');
                }
            }
        }
    }
    "unknown"
}

/// Runs `work` on a worker thread with the GIL released; the calling thread polls for
/// signals. On a signal the stop flag is set, the worker is waited for (it stops at its next
/// check) and the signal's exception (`KeyboardInterrupt` for Ctrl-C) is raised. A panic of the
/// worker (a bug) becomes a `RuntimeError`, never a crash of the interpreter.
fn interruptible<T, W>(py: Python<'_>, work: W) -> PyResult<T>
where
    T: Send,
    W: FnOnce(Arc<AtomicBool>) -> T + Send,
{
    let stop = Arc::new(AtomicBool::new(false));
    py.allow_threads(|| {
        std::thread::scope(|s| {
            let (tx, rx) = mpsc::channel();
            let flag = stop.clone();
            let handle = s.spawn(move || {
                let r = work(flag);
                let _ = tx.send(());
                r
            });
            let mut signal: Option<PyErr> = None;
            loop {
                match rx.recv_timeout(POLL) {
                    Ok(()) | Err(mpsc::RecvTimeoutError::Disconnected) => break,
                    Err(mpsc::RecvTimeoutError::Timeout) => {
                        if signal.is_none() {
                            if let Err(e) = Python::with_gil(|py| py.check_signals()) {
                                stop.store(true, Ordering::Relaxed);
                                signal = Some(e);
                            }
                        }
                    }
                }
            }
            let r = handle.join();
            match (signal, r) {
                (Some(e), _) => Err(e),
                (None, Ok(v)) => Ok(v),
                (None, Err(_)) => Err(PyRuntimeError::new_err(
                    "internal error: the computation panicked (please report it)",
                )),
            }
        })
    })
}

/// The error of a computation stopped by its stop flag without a Python signal (should not
/// happen: the flag is set only with one).
fn interrupted() -> PyErr {
    PyKeyboardInterrupt::new_err("interrupted")
}

/// Why a worker gave up: an error (the message `catcheck` prints for the same input), or its
/// stop flag (the call then raises the signal's exception, never this error).
enum Fail {
    Error(String),
    Stopped,
}

impl Fail {
    /// The error for `msg`, or [`Fail::Stopped`] when the stop flag is set: a reader or check
    /// stopped by the flag ends with an "out of time" error, which is not an input error.
    fn or_stopped(stop: &AtomicBool, msg: impl std::fmt::Display) -> Fail {
        if stop.load(Ordering::Relaxed) {
            Fail::Stopped
        } else {
            Fail::Error(msg.to_string())
        }
    }
}

impl From<Fail> for PyErr {
    fn from(f: Fail) -> PyErr {
        match f {
            Fail::Error(m) => error(m),
            Fail::Stopped => interrupted(),
        }
    }
}

// ---------------------------------------------------------------- Category

/// A checked finite category: an explicit composition table that passed the kernel's axiom
/// check, or a thin category (a preorder, always valid). Make one with `Category.from_table`
/// or `Category.from_file`; the searches (`count_functors`, `is_isomorphic`, ...) take them.
#[pyclass(module = "catcheck", name = "Category", frozen)]
struct PyCategory {
    inner: Checked,
    label: String,
}

fn counterexample_dicts<'py>(py: Python<'py>, v: &Verdict) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for e in &v.errors {
        let d = PyDict::new(py);
        d.set_item("kind", e.kind)?;
        d.set_item("message", &e.message)?;
        d.set_item("at", e.at.as_deref())?;
        list.append(d)?;
    }
    Ok(list)
}

/// `InvalidCategory` from an invalid verdict: the message is the verdict's line as `catcheck
/// check` prints it; `violations` its counterexample lines.
fn invalid(py: Python<'_>, v: &Verdict, show_at: bool) -> PyErr {
    let lines: Vec<String> = v
        .errors
        .iter()
        .map(|e| match (&e.at, show_at) {
            (Some(a), true) => format!("{} [{a}]", e.message),
            _ => e.message.clone(),
        })
        .collect();
    let mut msg = format!("{}: {}: INVALID", v.name, v.summary);
    for l in &lines {
        msg.push_str("\n  - ");
        msg.push_str(l);
    }
    let err = InvalidCategory::new_err(msg);
    let value = err.value(py);
    let set = || -> PyResult<()> {
        value.setattr("violations", PyList::new(py, &lines)?)?;
        value.setattr("counterexamples", counterexample_dicts(py, v)?)?;
        Ok(())
    };
    match set() {
        Ok(()) => err,
        Err(e) => e,
    }
}

/// A category made by a worker: checked, or the verdict of an invalid one (its exception is
/// made back on the calling thread, with the GIL; `bool`: whether to show the locations).
enum Loaded {
    Category(PyCategory),
    Invalid(Verdict, bool),
}

/// The category of a worker's [`Loaded`], or its exception.
fn finish(py: Python<'_>, r: Result<Loaded, Fail>) -> PyResult<PyCategory> {
    match r? {
        Loaded::Category(c) => Ok(c),
        Loaded::Invalid(v, show_at) => Err(invalid(py, &v, show_at)),
    }
}

/// One table line (JSON text) as a checked category, checked as `catcheck check --format table`
/// checks it; `label` names it, `at` is the location of its counterexamples (`line K`). Runs on
/// a worker with the stop flag in its [`Budget`]: the reading (`parse_matrix` reads the flag with its clock)
/// and the kernel's axiom check ([`Category::check_until`]) stop when `stop` is set.
fn category_of_line(
    line: &str,
    label: &str,
    show_at: bool,
    max_errors: usize,
    stop: &Arc<AtomicBool>,
) -> Result<Loaded, Fail> {
    let is_stop = || stop.load(Ordering::Relaxed);
    let read = Budget::unlimited().with_stop(stop.clone()).read_limits();
    // The usual case, a valid table: read and checked once.
    if let Ok(m) = table::parse_matrix_with(line, "table", &read) {
        if let Ok(t) = table::from_matrix(&m) {
            drop(m);
            match Category::check_until(t, AssocMethod::Generators, 1, &is_stop) {
                Err(_) => return Err(Fail::Stopped),
                Ok(Ok(c)) => {
                    return Ok(Loaded::Category(PyCategory {
                        inner: Checked::Explicit(c),
                        label: label.to_string(),
                    }))
                }
                Ok(Err(_)) => {} // invalid: the verdict below says how
            }
        }
    }
    if is_stop() {
        return Err(Fail::Stopped);
    }
    // Not a category (or not a table): the verdict of `catcheck check --format table`.
    let mut kept: Vec<Verdict> = Vec::new();
    let r = check_table_until(
        line,
        label,
        AssocMethod::Generators,
        max_errors.max(1),
        &is_stop,
        &read,
        &mut |v: &Verdict| {
            if kept.is_empty() {
                kept.push(v.clone());
            }
            Ok::<(), CheckError>(())
        },
    )
    .map_err(|e| Fail::or_stopped(stop, e))?;
    if r.stopped.is_some() {
        return Err(Fail::Stopped);
    }
    let Some(mut v) = kept.into_iter().next() else {
        return Err(Fail::Error(format!("{label}: no table")));
    };
    if r.unreadable {
        let e = &v.errors[0];
        return Err(Fail::Error(format!("{label}: {}", e.message)));
    }
    if v.valid {
        return Err(Fail::Error(format!(
            "internal error: {label}: the verdict and the kernel disagree (please report it)"
        )));
    }
    if !show_at {
        v.name = label.to_string(); // a table given in Python has no line number
    }
    Ok(Loaded::Invalid(v, show_at))
}

/// The category of a file, as [`PyCategory::from_file`] names it, read and checked on a worker
/// with the stop flag in its [`Budget`]: the reading, the building of its entries and the kernel's axiom
/// check stop when `stop` is set.
fn category_of_file(
    path: &std::path::Path,
    name: Option<&str>,
    format: &str,
    max_errors: usize,
    stop: &Arc<AtomicBool>,
) -> Result<Loaded, Fail> {
    let budget = Budget::unlimited().with_stop(stop.clone());
    let file = path.display().to_string();
    let is_stop = || stop.load(Ordering::Relaxed);
    let fail = |e: &dyn std::fmt::Display| Fail::or_stopped(stop, e);
    if format == "theory" {
        let t = catcheck::mob::read::load_file_within(path, &budget).map_err(|e| fail(&e))?;
        let named = theory::spec::resolve_in(&t, &file, name).map_err(|e| fail(&e))?;
        let entry_name = catcheck::theory::spec::split_entry(&named.label)
            .1
            .unwrap_or_default()
            .to_string();
        return match named.category.check_until(&is_stop) {
            Err(_) => Err(Fail::Stopped),
            Ok(Ok(c)) => Ok(Loaded::Category(PyCategory {
                inner: c,
                label: named.label,
            })),
            Ok(Err(_)) => {
                let e = t
                    .get(&entry_name)
                    .ok_or_else(|| Fail::Error("internal error".into()))?;
                let v = check_entry_until(
                    &t,
                    e,
                    AssocMethod::Generators,
                    max_errors.max(1),
                    &HashSet::new(),
                    &is_stop,
                )
                .map_err(|_| Fail::Stopped)?;
                Ok(Loaded::Invalid(v, true))
            }
        };
    }
    let text = theory::read_text_within(path, &budget).map_err(|e| fail(&e))?;
    let all: Vec<(usize, &str)> = table::lines(&text).collect();
    let (k, l) = match name {
        Some(k) => {
            let k: usize = k
                .parse()
                .map_err(|_| Fail::Error(format!("{file}: expected a line number, found {k:?}")))?;
            let l = all.iter().find(|(i, _)| *i == k).ok_or_else(|| {
                Fail::Error(format!(
                    "{file}: no table on line {k} (the file has {} lines)",
                    text.lines().count()
                ))
            })?;
            *l
        }
        None => match all.as_slice() {
            [one] => *one,
            [] => return Err(Fail::Error(format!("{file}: the file holds no table"))),
            many => {
                return Err(Fail::Error(format!(
                    "{file}: the file holds {} tables; pick one with name=LINE",
                    many.len()
                )))
            }
        },
    };
    // The line keeps its number in the counterexamples, as `check` prints them.
    let padded = format!("{}{l}", "\n".repeat(k - 1));
    drop(all);
    drop(text);
    Ok(
        match category_of_line(&padded, &file, true, max_errors, stop)? {
            Loaded::Category(mut c) => {
                c.label = format!("{file}:{k}");
                Loaded::Category(c)
            }
            other => other,
        },
    )
}

/// The rows of a Python table as a JSON line (`None` and `"n"` stand for `n`, undefined),
/// written straight into the text. It reads Python objects, so it holds the GIL; it looks for
/// signals after every row (Ctrl-C stops the conversion of a big table too).
fn rows_to_line(rows: &Bound<'_, PyAny>) -> PyResult<String> {
    use std::fmt::Write;
    let py = rows.py();
    let rows: Vec<Bound<'_, PyAny>> = rows
        .try_iter()
        .map_err(|_| PyTypeError::new_err("rows: expected a list of lists of integers"))?
        .collect::<PyResult<_>>()?;
    let n = rows.len();
    if n > table::MAX_TABLE_ARROWS {
        return Err(error(format!(
            "table: {n} arrows, above the limit of {}",
            table::MAX_TABLE_ARROWS
        )));
    }
    let mut out = String::with_capacity(2 + n * (n * 3 + 3));
    out.push('[');
    for (i, row) in rows.iter().enumerate() {
        py.check_signals()?;
        if row.is_instance_of::<pyo3::types::PyString>() {
            return Err(PyTypeError::new_err(format!(
                "rows[{i}]: expected a list of integers, found a string"
            )));
        }
        let it = row
            .try_iter()
            .map_err(|_| PyTypeError::new_err(format!("rows[{i}]: expected a list of integers")))?;
        if i > 0 {
            out.push(',');
        }
        out.push('[');
        for (j, x) in it.enumerate() {
            let x = x?;
            if j > n {
                break; // too long: parse_matrix says so
            }
            let v: i64 = if x.is_none() {
                n as i64
            } else if let Ok(s) = x.extract::<String>() {
                if s == "n" {
                    n as i64
                } else {
                    return Err(PyTypeError::new_err(format!(
                        "rows[{i}][{j}]: expected an arrow index 0..={n}, None or \"n\", found {s:?}"
                    )));
                }
            } else if x.is_instance_of::<pyo3::types::PyBool>() {
                return Err(PyTypeError::new_err(format!(
                    "rows[{i}][{j}]: expected an arrow index 0..={n}, found a bool"
                )));
            } else if let Ok(k) = x.extract::<i64>() {
                k
            } else {
                return Err(PyTypeError::new_err(format!(
                    "rows[{i}][{j}]: expected an arrow index 0..={n}, found {}",
                    x.repr().map(|r| r.to_string()).unwrap_or_default()
                )));
            };
            if j > 0 {
                out.push(',');
            }
            let _ = write!(out, "{v}");
        }
        out.push(']');
    }
    out.push(']');
    Ok(out)
}

/// The category as a table; a thin one is expanded (the library's limit,
/// `catcheck::construct::MAX_EXPAND_ARROWS`, checked before anything is built).
fn expand(c: &PyCategory) -> PyResult<Category> {
    catcheck::construct::expand(&c.inner).map_err(|e| error(format!("{}: {e}", c.label)))
}

fn table_rows(c: &FiniteCategory) -> Vec<Vec<usize>> {
    let n = c.n_arrows();
    c.arrows()
        .map(|g| {
            c.arrows()
                .map(|f| c.compose(g, f).map_or(n, |h| h.index()))
                .collect()
        })
        .collect()
}

#[pymethods]
impl PyCategory {
    /// Category.from_table(rows, name=None, max_errors=3)
    ///
    /// A category from its composition table in the SmallCategories format: `rows[i][j]` is
    /// the index of `i∘j`, or `n` (the number of arrows; `None` and `"n"` are accepted too) when
    /// `i∘j` is undefined. Objects are the identities (see `catcheck check --format table`).
    /// Raises `InvalidCategory` (with `.violations`) when the table is not a category, and
    /// `CatcheckError` when it is not a square table of indices. The reading and the kernel's
    /// axiom check release the GIL; Ctrl-C stops them (`KeyboardInterrupt`), and the
    /// conversion of the Python lists too.
    #[staticmethod]
    #[pyo3(signature = (rows, name=None, max_errors=DEFAULT_MAX_ERRORS))]
    fn from_table(
        py: Python<'_>,
        rows: &Bound<'_, PyAny>,
        name: Option<String>,
        max_errors: usize,
    ) -> PyResult<PyCategory> {
        let line = rows_to_line(rows)?;
        let label = name.unwrap_or_else(|| "table".to_string());
        let r = interruptible(py, |stop| {
            category_of_line(&line, &label, false, max_errors, &stop)
        })?;
        finish(py, r)
    }

    /// Category.from_file(path, name=None, format="theory", max_errors=3)
    ///
    /// A category of a file, as the commands name it: the entry `name` of a theory file (or its
    /// only category), or with `format="table"` the table on line `name` of a table file (or
    /// its only table). Raises `InvalidCategory` when it breaks the axioms, `CatcheckError` for
    /// a reading error (the message `catcheck` prints). Releases the GIL; Ctrl-C stops the
    /// reading, the building of the entries and the kernel's axiom check (`KeyboardInterrupt`).
    #[staticmethod]
    #[pyo3(signature = (path, name=None, format="theory", max_errors=DEFAULT_MAX_ERRORS))]
    fn from_file(
        py: Python<'_>,
        path: std::path::PathBuf,
        name: Option<&Bound<'_, PyAny>>,
        format: &str,
        max_errors: usize,
    ) -> PyResult<PyCategory> {
        let name: Option<String> = match name {
            None => None,
            Some(n) if n.is_none() => None,
            Some(n) => Some(n.str()?.to_string()),
        };
        if format != "theory" && format != "table" {
            return Err(PyValueError::new_err(format!(
                "format: expected \"theory\" or \"table\", found {format:?}"
            )));
        }
        let r = interruptible(py, |stop| {
            category_of_file(&path, name.as_deref(), format, max_errors, &stop)
        })?;
        finish(py, r)
    }

    /// How the category was named (`file#entry`, `file:LINE`, or the `name` given).
    #[getter]
    fn label(&self) -> &str {
        &self.label
    }

    /// `"explicit"` (a composition table) or `"thin"` (a preorder).
    #[getter]
    fn kind(&self) -> &'static str {
        match self.inner {
            Checked::Explicit(_) => "explicit",
            Checked::Thin(_) => "thin",
        }
    }

    /// The number of objects.
    #[getter]
    fn n_objects(&self) -> usize {
        self.inner.n_objects()
    }

    /// The number of arrows (an exact int; a thin category's can be large).
    #[getter]
    fn n_arrows<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let s = match &self.inner {
            Checked::Explicit(c) => c.n_arrows().to_string(),
            Checked::Thin(p) => p.n_arrows().to_string(),
        };
        py.get_type::<pyo3::types::PyInt>().call1((s,))
    }

    /// The object names (`o0`, `o1`, ... where the source gives none).
    fn objects(&self) -> Vec<String> {
        match &self.inner {
            Checked::Explicit(c) => names(c).0,
            Checked::Thin(p) => thin_names(p),
        }
    }

    /// The composition table in the SmallCategories format (`rows[i][j]` = `i∘j`, or `n`). A
    /// thin category is expanded (at most 1,000,000 arrows).
    fn table(&self) -> PyResult<Vec<Vec<usize>>> {
        Ok(table_rows(expand(self)?.table()))
    }

    /// The composition table as one line of a table file (`catcheck check --format table`).
    fn to_line(&self) -> PyResult<String> {
        Ok(table::to_line(expand(self)?.table()))
    }

    fn __repr__(&self) -> String {
        let arrows = match &self.inner {
            Checked::Explicit(c) => c.n_arrows().to_string(),
            Checked::Thin(p) => p.n_arrows().to_string(),
        };
        format!(
            "<catcheck.Category {:?}: {}, {} objects, {arrows} arrows>",
            self.label,
            self.kind(),
            self.inner.n_objects()
        )
    }
}

// ---------------------------------------------------------------- searches

fn named_functor(c: &FiniteCategory, d: &FiniteCategory, f: &Functor) -> Value {
    serde_json::to_value(functor_map(c, d, f)).unwrap_or(Value::Null)
}

fn monotone(p: &Preorder, q: &Preorder, f: &MonotoneMap) -> Value {
    let (so, to) = (thin_names(p), thin_names(q));
    let m: serde_json::Map<String, Value> = f
        .objects
        .iter()
        .enumerate()
        .map(|(x, y)| (so[x].clone(), Value::String(to[y.index()].clone())))
        .collect();
    json!({ "objects": m })
}

fn nat(src: &FiniteCategory, dst: &FiniteCategory, t: &NaturalTransformation) -> Value {
    let so = names(src).0;
    let ta = names(dst).1;
    let m: serde_json::Map<String, Value> = t
        .components
        .iter()
        .enumerate()
        .map(|(x, a)| (so[x].clone(), Value::String(ta[a.index()].clone())))
        .collect();
    Value::Object(m)
}

fn equivalence_witness(c: &FiniteCategory, d: &FiniteCategory, w: &EquivalenceWitness) -> Value {
    json!({
        "forward": named_functor(c, d, &w.forward),
        "backward": named_functor(d, c, &w.backward),
        "unit": nat(c, c, &w.unit),
        "counit": nat(d, d, &w.counit),
    })
}

fn thin_view(c: &Checked) -> Option<Preorder> {
    match c {
        Checked::Thin(p) => Some(p.clone()),
        Checked::Explicit(c) => as_preorder(c).ok(),
    }
}

fn thin_pair_json(a: &Checked, b: &Checked, f: &MonotoneMap, g: &MonotoneMap) -> Value {
    match (thin_view(a), thin_view(b)) {
        (Some(p), Some(q)) => json!({
            "forward": monotone(&p, &q, f),
            "backward": monotone(&q, &p, g),
        }),
        _ => Value::Null,
    }
}

fn iso_json(a: &Checked, b: &Checked, w: &AnyIso) -> Value {
    match (w, a, b) {
        (AnyIso::Explicit(w), Checked::Explicit(c), Checked::Explicit(d)) => json!({
            "forward": named_functor(c, d, &w.forward),
            "backward": named_functor(d, c, &w.backward),
        }),
        (AnyIso::Thin(f, g), _, _) => thin_pair_json(a, b, f, g),
        _ => Value::Null,
    }
}

/// A JSON value as a Python object (through the `json` module, so that big integers and
/// nested maps come out as Python's own).
fn to_py<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (v.to_string(),))
}

/// Functors `a → b` found by the search; `on_each` gets each (as JSON) and says whether to go
/// on. Returns whether the search was complete.
fn each_functor(
    a: &PyCategory,
    b: &PyCategory,
    full: bool,
    faithful: bool,
    stop: Arc<AtomicBool>,
    mut on_each: impl FnMut(Value) -> bool,
) -> PyResult<bool> {
    let bud = Budget::unlimited().with_stop(stop);
    let stats = match (&a.inner, &b.inner) {
        (Checked::Thin(p), Checked::Thin(q)) => {
            // Every functor between thin categories is faithful: `faithful` adds nothing.
            let cons = ThinConstraints {
                full,
                ..ThinConstraints::default()
            };
            monotone_maps(p, q, &cons, &bud, |f| on_each(monotone(p, q, f)))
        }
        _ => {
            let (c, d) = (expand(a)?, expand(b)?);
            let cons = Constraints {
                full,
                faithful,
                ..Constraints::default()
            };
            functor_search(&c, &d, &cons, &bud, |f| on_each(named_functor(&c, &d, f)))
        }
    }
    .map_err(error)?;
    Ok(stats.completion == Completion::Complete)
}

/// count_functors(a, b, full=False, faithful=False) -> int
///
/// The exact number of functors `a → b` (with `full`/`faithful`: of those functors), as
/// `catcheck functors A B --count` counts them. Releases the GIL; Ctrl-C stops it
/// (`KeyboardInterrupt`).
#[pyfunction]
#[pyo3(signature = (a, b, full=false, faithful=false))]
fn count_functors(
    py: Python<'_>,
    a: &PyCategory,
    b: &PyCategory,
    full: bool,
    faithful: bool,
) -> PyResult<u64> {
    let (n, complete) = interruptible(py, |stop| {
        let mut n: u64 = 0;
        let complete = each_functor(a, b, full, faithful, stop, |_| {
            n += 1;
            true
        });
        complete.map(|c| (n, c))
    })??;
    if !complete {
        return Err(interrupted());
    }
    Ok(n)
}

/// find_functor(a, b, full=False, faithful=False) -> dict | None
///
/// A functor `a → b` re-checked by the kernel, as `{"objects": {...}, "arrows": {...}}` by
/// names (a thin one: `{"objects": {...}}`), the `functor` of `catcheck functors A B --json`;
/// `None` when there is none. Releases the GIL; Ctrl-C stops it.
#[pyfunction]
#[pyo3(signature = (a, b, full=false, faithful=false))]
fn find_functor<'py>(
    py: Python<'py>,
    a: &PyCategory,
    b: &PyCategory,
    full: bool,
    faithful: bool,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let (first, complete) = interruptible(py, |stop| {
        let mut first: Option<Value> = None;
        let complete = each_functor(a, b, full, faithful, stop.clone(), |v| {
            first = Some(v);
            false
        });
        // Stopped by the flag: not a negative answer.
        complete.map(|c| (first, c || !stop.load(Ordering::Relaxed)))
    })??;
    match (first, complete) {
        (Some(v), _) => Ok(Some(to_py(py, &v)?)),
        (None, true) => Ok(None),
        (None, false) => Err(interrupted()),
    }
}

/// is_isomorphic(a, b) -> bool
///
/// Whether `a ≅ b` (the answer of `catcheck iso`; a positive answer's witness was re-checked by
/// the kernel). Releases the GIL; Ctrl-C stops it.
#[pyfunction]
fn is_isomorphic(py: Python<'_>, a: &PyCategory, b: &PyCategory) -> PyResult<bool> {
    let d = interruptible(py, |stop| {
        any_isomorphism(&a.inner, &b.inner, &Budget::unlimited().with_stop(stop))
            .map(|x| x.decision)
    })?
    .map_err(error)?;
    d.as_bool().ok_or_else(interrupted)
}

/// equivalence(a, b) -> dict
///
/// `a ≃ b` and `a ≅ b`, as `catcheck equivalence A B --json` reports them: `equivalent` and
/// `isomorphic` (bools), `reason`, `isomorphic_reason`, and, when they hold, the witnesses
/// `witness` (the equivalence: `forward`, `backward`, and for explicit categories `unit` and
/// `counit`) and `isomorphism` (`forward`, `backward`), by names. Releases the GIL; Ctrl-C
/// stops it.
#[pyfunction]
fn equivalence<'py>(
    py: Python<'py>,
    a: &PyCategory,
    b: &PyCategory,
) -> PyResult<Bound<'py, PyAny>> {
    let cmp = interruptible(py, |stop| {
        compare(
            &a.inner,
            &b.inner,
            None,
            &Budget::unlimited().with_stop(stop),
        )
    })?
    .map_err(error)?;
    let (eq, iso) = (&cmp.equivalence.decision, &cmp.isomorphism);
    let (Some(e), Some(i)) = (eq.as_bool(), iso.as_bool()) else {
        return Err(interrupted());
    };
    let mut out = json!({
        "left": a.label,
        "right": b.label,
        "equivalent": e,
        "isomorphic": i,
        "reason": eq.reason(),
        "isomorphic_reason": iso.reason(),
    });
    if let Decision::Yes(w) = eq {
        out["witness"] = match (w, &a.inner, &b.inner) {
            (AnyEquivalence::Explicit(w), Checked::Explicit(c), Checked::Explicit(d)) => {
                equivalence_witness(c, d, w)
            }
            (AnyEquivalence::Thin(f, g), _, _) => thin_pair_json(&a.inner, &b.inner, f, g),
            _ => Value::Null,
        };
    }
    if let Decision::Yes(w) = iso {
        out["isomorphism"] = iso_json(&a.inner, &b.inner, w);
    }
    to_py(py, &out)
}

/// skeleton(c) -> Category
///
/// The skeleton of `c` (one object per isomorphism class, the representative its smallest
/// object), as `catcheck skeleton` builds it; its equivalence with `c` was re-checked by the
/// kernel. A thin category's skeleton is its poset of strongly connected components. Releases
/// the GIL; Ctrl-C stops an explicit category's (`KeyboardInterrupt`) in every phase (the
/// invertible arrows, the skeleton's table and axioms, the retraction, the kernel's check).
#[pyfunction]
fn skeleton(py: Python<'_>, c: &PyCategory) -> PyResult<PyCategory> {
    let inner = interruptible(py, |stop| {
        match &c.inner {
            Checked::Explicit(cat) => {
                let budget = Budget::unlimited().with_stop(stop);
                match catcheck::search::skeleton::skeleton_within(cat, &budget) {
                    Ok(r) => r
                        .map(|s| Checked::Explicit(s.category))
                        .map_err(|e| Fail::Error(e.to_string())),
                    // An unlimited budget runs out only by the stop flag.
                    Err(_) => Err(Fail::Stopped),
                }
            }
            Checked::Thin(p) => catcheck::search::thin::skeleton(p)
                .map(|(s, _, _)| Checked::Thin(s))
                .map_err(|e| Fail::Error(e.to_string())),
        }
    })??;
    Ok(PyCategory {
        inner,
        label: format!("skeleton of {}", c.label),
    })
}

/// canon(c, lexmin=False) -> Category
///
/// The canonical form of `c` (`catcheck canon`): equal tables (`.table()`) exactly for
/// isomorphic categories. With `lexmin=True`, the lexicographically least table of the class,
/// the form of the SmallCategories database (`catcheck canon --lexmin`). A thin category is
/// expanded into its table first. Releases the GIL; Ctrl-C stops both forms
/// (`KeyboardInterrupt`) in every phase (colour refinement, the search, the kernel's check of
/// the relabelling).
#[pyfunction]
#[pyo3(signature = (c, lexmin=false))]
fn canon(py: Python<'_>, c: &PyCategory, lexmin: bool) -> PyResult<PyCategory> {
    let form = interruptible(py, |stop| {
        let budget = Budget::unlimited().with_stop(stop);
        let cat = catcheck::construct::expand(&c.inner)
            .map_err(|e| Fail::Error(format!("{}: {e}", c.label)))?;
        let max = catcheck::canon::DEFAULT_MAX_NODES;
        let r = if lexmin {
            catcheck::canon::lexmin_form_within(&cat, max, &budget)
        } else {
            catcheck::canon::canonical_form_within(&cat, max, &budget)
        };
        r.map_err(|e| match e {
            // An unlimited budget runs out of time only by the stop flag.
            catcheck::canon::CanonError::OutOfTime { .. } => Fail::Stopped,
            e => Fail::Error(e.to_string()),
        })
    })??;
    Ok(PyCategory {
        inner: Checked::Explicit(form.category),
        label: format!("canonical form of {}", c.label),
    })
}

// ---------------------------------------------------------------- count, simulate, robot

/// A big natural number as a Python int, through its 64-bit limbs as little-endian bytes
/// (linear time: no decimal conversion, which for the largest exact count, 40 million digits,
/// would take far longer than the count).
fn big_int<'py>(
    py: Python<'py>,
    x: &malachite_nz::natural::Natural,
) -> PyResult<Bound<'py, PyAny>> {
    let bytes: Vec<u8> = x
        .to_limbs_asc()
        .iter()
        .flat_map(|w| w.to_le_bytes())
        .collect();
    py.get_type::<pyo3::types::PyInt>().call_method1(
        "from_bytes",
        (pyo3::types::PyBytes::new(py, &bytes), "little"),
    )
}

/// The message of `catcheck count` for a refusal of the library (it names the flag).
fn count_error(e: &CountError, n: u64) -> PyErr {
    error(match e {
        CountError::ZeroPixels => "--n 0: must be a positive power of two".to_string(),
        CountError::NotPowerOfTwo { n } => format!("--n {n}: not a power of two"),
        CountError::TooManyPixels { n } => {
            format!("--n {n}: too large (at most 2^40 = {MAX_SIZE})")
        }
        CountError::ScaleOutOfRange { scale, max } => {
            format!("--scale {scale}: out of range for --n {n} (0 ..= log2 N = {max})")
        }
        CountError::TooManyBlocks { blocks } => {
            format!("--blocks {blocks}: too large (at most 2^40 = {MAX_SIZE})")
        }
        CountError::TooLargeForExact { top } => format!(
            "--method exact: B + M - 1 = {top} is too large to count exactly (at most 2^27 = \
             {MAX_EXACT_TOP}); use --method lgamma"
        ),
        other => other.to_string(),
    })
}

/// count(n, scale, blocks=None) -> dict
///
/// The exact numbers of states and transitions of the block model of Fig. 4E with `n` pixels
/// at `scale` (`blocks` defaults to the number of areas), as `catcheck count --n N --scale S
/// --json` gives them: `states` and `transitions` are exact Python ints, beside `n`, `scale`,
/// `areas`, `blocks`, `method` ("exact"), `log10_states` and `log10_transitions`. Releases the
/// GIL; Ctrl-C stops it (`KeyboardInterrupt`) in the sieve, the exponents, between the
/// products of the product tree and before the division (the largest exact count, `B + M - 1`
/// at 2^27, took 15 s; Ctrl-C at any time in it stopped it within 0.03 s).
#[pyfunction]
#[pyo3(signature = (n, scale, blocks=None))]
fn count<'py>(
    py: Python<'py>,
    n: u64,
    scale: u32,
    blocks: Option<u64>,
) -> PyResult<Bound<'py, PyDict>> {
    let model = BlockModel::new(n, scale, blocks).map_err(|e| count_error(&e, n))?;
    let c = interruptible(py, |stop| {
        exact_counts_until(&model, &|| stop.load(Ordering::Relaxed))
    })?
    .map_err(|_| interrupted())?
    .map_err(|e| count_error(&e, n))?;
    let d = PyDict::new(py);
    d.set_item("n", model.n())?;
    d.set_item("scale", model.scale())?;
    d.set_item("areas", model.areas())?;
    d.set_item("blocks", model.blocks())?;
    d.set_item("method", "exact")?;
    d.set_item("exact", true)?;
    d.set_item("states", big_int(py, &c.states)?)?;
    d.set_item("transitions", big_int(py, &c.transitions)?)?;
    let log = |x: &malachite_nz::natural::Natural| Some(log10_natural(x)).filter(|l| l.is_finite());
    d.set_item("log10_states", log(&c.states))?;
    d.set_item("log10_transitions", log(&c.transitions))?;
    Ok(d)
}

/// simulate_lists(target, smin, smax, runs, cycles, seed, threads, n, waves, unit)
///
/// The gripper simulation of `catcheck gripper simulate` (see `catcheck.simulate`, which
/// wraps this and makes NumPy arrays): per cycle the mean `R_a`, its standard error and the
/// mean particles moved, as lists of floats. Releases the GIL; Ctrl-C stops it between runs.
#[pyfunction]
#[pyo3(signature = (target, smin, smax, runs, cycles, seed, threads, n, waves, unit))]
#[allow(clippy::too_many_arguments)]
fn simulate_lists<'py>(
    py: Python<'py>,
    target: &str,
    smin: u32,
    smax: u32,
    runs: usize,
    cycles: usize,
    seed: u64,
    threads: usize,
    n: usize,
    waves: u32,
    unit: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let target = match target {
        "A" | "a" => catcheck::gripper::TargetKind::A,
        "B" | "b" => catcheck::gripper::TargetKind::B,
        other => {
            return Err(error(format!(
                "target {other:?}: expected \"A\" or \"B\" (TARGET A or B)"
            )))
        }
    };
    if n < 4 || !n.is_power_of_two() || n > catcheck::gripper::MAX_N {
        return Err(error(format!(
            "--n {n}: the pixel count must be a power of two between 4 and {}",
            catcheck::gripper::MAX_N
        )));
    }
    if runs == 0 {
        return Err(error("--runs 0: at least one run is needed"));
    }
    if runs > MAX_RUNS {
        return Err(error(format!("--runs {runs}: at most {MAX_RUNS} runs")));
    }
    if threads > 1024 {
        return Err(error(format!("--threads {threads}: at most 1024")));
    }
    let threads = if threads == 0 {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    } else {
        threads
    };
    let p = Params {
        n,
        target,
        waves,
        smin,
        smax,
        unit,
        cycles,
    };
    let model = p.model().map_err(error)?;
    let progress = Progress::new("simulate", runs as u64);
    let stats = interruptible(py, |stop| {
        std::thread::scope(|s| {
            let watcher = s.spawn(|| {
                while !progress.stopped() && progress.done() < runs as u64 {
                    if stop.load(Ordering::Relaxed) {
                        progress.stop();
                    }
                    std::thread::sleep(Duration::from_millis(10));
                }
            });
            let st = simulate_with(
                Tracker::Incremental,
                &model,
                seed,
                runs,
                threads,
                Keep::default(),
                Some(&progress),
            );
            progress.stop(); // ends the watcher
            let _ = watcher.join();
            st
        })
    })?;
    if stats.runs != runs {
        return Err(interrupted());
    }
    let c = stats.cycles;
    let d = PyDict::new(py);
    d.set_item("cycle", (0..=c).collect::<Vec<usize>>())?;
    d.set_item(
        "ra_mean",
        (0..=c).map(|t| stats.ra_mean(t)).collect::<Vec<f64>>(),
    )?;
    d.set_item(
        "ra_sem",
        (0..=c).map(|t| stats.ra_sem(t)).collect::<Vec<f64>>(),
    )?;
    d.set_item(
        "particles_mean",
        (0..=c)
            .map(|t| stats.particles_mean(t))
            .collect::<Vec<f64>>(),
    )?;
    d.set_item("runs", stats.runs)?;
    d.set_item("threads", threads)?;
    Ok(d)
}

/// Definitions 9-14 of the scene of a theory file, read (from `path`, else from `text`) and
/// checked on a worker with the stop flag in its [`Budget`]: the reading, the building of the categories
/// of mobility and the searches stop when the flag is set.
fn robot_worker(
    path: Option<&std::path::Path>,
    text: Option<&str>,
    file: &str,
    name: Option<&str>,
    stop: &Arc<AtomicBool>,
) -> Result<catcheck::mob::scene::RobotAnswer, Fail> {
    let budget = Budget::unlimited().with_stop(stop.clone());
    let owned;
    let text = match (path, text) {
        (Some(p), _) => {
            owned = theory::read_text_within(p, &budget).map_err(|e| Fail::or_stopped(stop, e))?;
            owned.as_str()
        }
        (None, Some(t)) => t,
        (None, None) => return Err(Fail::Error("internal error: no scene".into())),
    };
    let t = catcheck::mob::read::parse_str_within(text, file, &budget)
        .map_err(|e| Fail::or_stopped(stop, e))?;
    let mut opts = Options::default();
    opts.budget.stop = Some(stop.clone());
    let ans = catcheck::mob::scene::check_robot(&t, file, name, &opts)
        .map_err(|e| Fail::or_stopped(stop, e))?;
    if stop.load(Ordering::Relaxed) {
        return Err(Fail::Stopped); // an answer cut short by the flag ("undecided")
    }
    Ok(ans)
}

/// The document of `catcheck robot FILE --json` for an answer.
fn robot_doc<'py>(
    py: Python<'py>,
    ans: &catcheck::mob::scene::RobotAnswer,
) -> PyResult<Bound<'py, PyAny>> {
    let mut v = serde_json::to_value(ans).map_err(error)?;
    v["command"] = json!("robot");
    v["catcheck_version"] = json!(crate_version());
    to_py(py, &v)
}

/// robot_json(text, file, name=None) -> dict
///
/// Definitions 9-14 for the scene of a theory file given as text (`file` names it), as
/// `catcheck robot FILE --json` reports them, with `command` and `catcheck_version`
/// (`catcheck.robot` wraps this). Releases the GIL; Ctrl-C stops it (`KeyboardInterrupt`):
/// the reading, the building of the categories of mobility and the searches.
#[pyfunction]
#[pyo3(signature = (text, file, name=None))]
fn robot_json<'py>(
    py: Python<'py>,
    text: &str,
    file: &str,
    name: Option<&str>,
) -> PyResult<Bound<'py, PyAny>> {
    let ans = interruptible(py, |stop| robot_worker(None, Some(text), file, name, &stop))??;
    robot_doc(py, &ans)
}

/// robot_file(path, name=None) -> dict
///
/// [`robot_json`] for a theory file read from `path` (errors as `catcheck robot` gives them).
#[pyfunction]
#[pyo3(signature = (path, name=None))]
fn robot_file<'py>(
    py: Python<'py>,
    path: std::path::PathBuf,
    name: Option<&str>,
) -> PyResult<Bound<'py, PyAny>> {
    let file = theory::input_name(&path);
    let ans = interruptible(py, |stop| {
        robot_worker(Some(&path), None, &file, name, &stop)
    })??;
    robot_doc(py, &ans)
}

/// The native module: see the package `catcheck`.
#[pymodule]
fn _catcheck(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", crate_version())?;
    m.add("CatcheckError", py.get_type::<CatcheckError>())?;
    m.add("InvalidCategory", py.get_type::<InvalidCategory>())?;
    m.add_class::<PyCategory>()?;
    m.add_function(wrap_pyfunction!(count_functors, m)?)?;
    m.add_function(wrap_pyfunction!(find_functor, m)?)?;
    m.add_function(wrap_pyfunction!(is_isomorphic, m)?)?;
    m.add_function(wrap_pyfunction!(equivalence, m)?)?;
    m.add_function(wrap_pyfunction!(skeleton, m)?)?;
    m.add_function(wrap_pyfunction!(canon, m)?)?;
    m.add_function(wrap_pyfunction!(count, m)?)?;
    m.add_function(wrap_pyfunction!(simulate_lists, m)?)?;
    m.add_function(wrap_pyfunction!(robot_json, m)?)?;
    m.add_function(wrap_pyfunction!(robot_file, m)?)?;
    Ok(())
}
