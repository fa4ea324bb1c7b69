//! What every command that reads categories does before its library call, and how it ends
//! early: the budget's clock started before anything is read, the inputs read and checked by
//! the kernel on that clock, and one error type, [`Stop`], for "the command cannot go on"
//! (an input error, exit status 2, or a clock or budget that ran out, undecided, exit status 3),
//! turned into the command's answer in one place, [`finish`].

use super::args::{BudgetArgs, Format, StepBudgetArgs, TimeLimit};
use super::{CliError, EXIT_UNDECIDED};
use catcheck::core::axioms::STOP_EVERY;
use catcheck::core::Checked;
use catcheck::search::Budget;
use catcheck::theory::spec::{
    resolve_in, resolve_table_within, split_entry, split_table_line, NamedCategory,
};
use catcheck::theory::Theory;
use serde_json::{Map, Value};
use std::path::Path;

/// How a command ends before its answer: an error (exit status 2), or undecided (exit status
/// 3): the clock or the budget ran out while the input was read, checked by the kernel or
/// searched.
pub(super) enum Stop {
    /// An input or internal error.
    Error(CliError),
    /// Where it stopped (the words of where and how far), and the phase (`reading`,
    /// `kernel check`, `search`).
    Undecided(String, &'static str),
}

impl<T: std::fmt::Display> From<T> for Stop {
    fn from(e: T) -> Self {
        Stop::Error(CliError(e.to_string()))
    }
}

impl From<CliError> for Stop {
    fn from(e: CliError) -> Self {
        Stop::Error(e)
    }
}

/// An input error of a [`Stop`] function.
pub(super) fn stop(message: String) -> Stop {
    Stop::Error(CliError(message))
}

/// The exit status of `run`; an undecided [`Stop`] is printed as the command's answer:
/// `undecided: REASON; stopped by the time limit (--timeout T s)` (the limit added when the
/// reason does not name it), with `--json` one document `{"undecided": true, "reason",
/// "phase"}`.
pub(super) fn finish(
    command: &str,
    json: bool,
    timeout: f64,
    run: Result<i32, Stop>,
) -> Result<i32, CliError> {
    let limit = || format!("the time limit (--timeout {timeout} s)");
    finish_with(command, json, limit, Map::new(), run)
}

/// [`finish`], the limit named by `limit` (called when the reason does not name one), the
/// undecided `--json` document with `fields` too.
pub(super) fn finish_with(
    command: &str,
    json: bool,
    limit: impl FnOnce() -> String,
    mut fields: Map<String, Value>,
    run: Result<i32, Stop>,
) -> Result<i32, CliError> {
    match run {
        Ok(code) => Ok(code),
        Err(Stop::Error(e)) => Err(e),
        Err(Stop::Undecided(mut reason, phase)) => {
            if !catcheck::budget::names_a_limit(&reason) {
                let limit = memory_stopped().unwrap_or_else(limit);
                reason = format!("{reason}; stopped by {limit}");
            }
            fields.insert("phase".into(), phase.into());
            Undecided::new(command, reason)
                .fields(Value::Object(fields))
                .exit(json)
        }
    }
}

/// An answer "undecided" (exit status 3), as every command prints it: the text line
/// `PREFIXundecided: REASON` and the lines after it, or with `--json` one document with
/// `undecided: true`, `reason` and the command's own keys. The one printer of "undecided".
pub(super) struct Undecided {
    command: String,
    reason: String,
    prefix: String,
    json_reason: Option<String>,
    fields: Map<String, Value>,
    more: Vec<String>,
}

impl Undecided {
    /// The answer of `command` (the name its `--json` document is printed under), for `reason`.
    pub(super) fn new(command: &str, reason: impl Into<String>) -> Undecided {
        Undecided {
            command: command.to_string(),
            reason: reason.into(),
            prefix: String::new(),
            json_reason: None,
            fields: Map::new(),
            more: Vec::new(),
        }
    }

    /// The text line begins with `prefix` (the input it is about: `# LABEL: `).
    pub(super) fn prefix(mut self, prefix: impl Into<String>) -> Undecided {
        self.prefix = prefix.into();
        self
    }

    /// The `--json` document's `reason` is `reason` (where its words have always differed from
    /// the text line's).
    pub(super) fn json_reason(mut self, reason: impl Into<String>) -> Undecided {
        self.json_reason = Some(reason.into());
        self
    }

    /// The keys of `fields` (an object; anything else adds none) in the `--json` document too.
    pub(super) fn fields(mut self, fields: Value) -> Undecided {
        if let Value::Object(m) = fields {
            self.fields.extend(m);
        }
        self
    }

    /// A line after the text line (how far it got).
    pub(super) fn then(mut self, line: impl Into<String>) -> Undecided {
        self.more.push(line.into());
        self
    }

    /// Prints the answer (with `--json` its document).
    pub(super) fn print(self, json: bool) -> Result<(), CliError> {
        if json {
            let mut m = self.fields;
            m.insert("undecided".into(), true.into());
            m.insert(
                "reason".into(),
                self.json_reason.unwrap_or(self.reason).into(),
            );
            super::print_json(&self.command, &Value::Object(m))
        } else {
            outln!("{}undecided: {}", self.prefix, self.reason)?;
            for line in &self.more {
                outln!("{line}")?;
            }
            Ok(())
        }
    }

    /// Prints the answer ([`Undecided::print`]): exit status 3.
    pub(super) fn exit(self, json: bool) -> Result<i32, CliError> {
        self.print(json)?;
        Ok(EXIT_UNDECIDED)
    }
}

/// The last budget with a memory limit the command made ([`TimeLimit::budget`]); its clones,
/// which the computations ran with, share the record of whether the memory limit stopped them.
static MEMORY_BUDGET: std::sync::Mutex<Option<Budget>> = std::sync::Mutex::new(None);

/// `the memory limit (--max-memory SIZE)` when the memory limit stopped the command's budget.
fn memory_stopped() -> Option<String> {
    let last = MEMORY_BUDGET.lock().ok()?;
    last.as_ref()
        .filter(|b| b.memory_stopped())
        .map(Budget::stopped_by)
}

impl TimeLimit {
    /// The budget of `--timeout` (0: no limit) and of `--max-memory` (the memory limit of the
    /// call, beside the process's allocator), its clock started now: the one place where the
    /// flags become the library's limits value. A command calls it before it reads its input
    /// (the readers are handed the budget too) and attaches its observers itself
    /// ([`super::watch::observed`]).
    pub(super) fn budget(&self) -> Result<Budget, CliError> {
        let t = super::args::timeout_duration(self.timeout)
            .map_err(|e| CliError(format!("--timeout: {e}")))?;
        let b = Budget::new(None, (self.timeout > 0.0).then_some(t))
            .with_max_memory(super::max_memory())
            .map_err(|e| CliError(format!("--max-memory: {e}")))?;
        if b.max_memory().is_some() {
            // The undecided printer names the memory limit when it stopped this budget.
            if let Ok(mut last) = MEMORY_BUDGET.lock() {
                *last = Some(b.clone());
            }
        }
        Ok(b)
    }
}

impl BudgetArgs {
    /// The budget of `--timeout` ([`TimeLimit::budget`]) and `--max-nodes`, its clock started
    /// now.
    pub(super) fn budget(&self) -> Result<Budget, CliError> {
        Ok(self.time.budget()?.with_max_nodes(self.max_nodes))
    }
}

impl StepBudgetArgs {
    /// The budget of `--timeout` ([`TimeLimit::budget`]) and `--max-steps`, its clock started
    /// now.
    pub(super) fn budget(&self) -> Result<Budget, CliError> {
        Ok(self.time.budget()?.with_max_nodes(self.max_steps))
    }
}

/// A stop predicate of the kernel's checks: the deadline of `budget` has passed (the node
/// budget counts search nodes, not the kernel's steps). Each call stands for
/// [`STOP_EVERY`] steps, shown on the progress line.
pub(super) fn clock(budget: &Budget) -> impl Fn() -> bool + '_ {
    let calls = std::cell::Cell::new(0u64);
    move || {
        calls.set(calls.get() + 1);
        super::watch::steps(calls.get().saturating_mul(STOP_EVERY));
        budget.expired()
    }
}

/// The file of a category spec (`FILE#NAME`, `FILE:K`), as messages name it: split as the
/// reader splits it ([`split_entry`], [`split_table_line`]).
fn spec_file(spec: &str, format: Format) -> String {
    let file = match format {
        Format::Table => split_table_line(spec).0,
        Format::Theory => split_entry(spec).0,
    };
    catcheck::theory::input_name(Path::new(file))
}

/// A reading error of `file`: undecided when the reading deadline stopped it.
pub(super) fn read_fail(e: catcheck::theory::TheoryError, file: &str) -> Stop {
    match super::check::reading_stopped(&e, file) {
        Some(r) => Stop::Undecided(r, "reading"),
        None => Stop::Error(e.into()),
    }
}

/// Reads a theory file within `budget` ([`budget`]).
pub(super) fn load_theory(file: &str, budget: &Budget) -> Result<Theory, Stop> {
    catcheck::mob::read::load_file_within(Path::new(file), budget)
        .map_err(|e| read_fail(e, &catcheck::theory::input_name(Path::new(file))))
}

/// A category named on the command line, checked by the kernel.
pub(super) struct Loaded {
    /// How it was named (`file#name`, `file:3`).
    pub(super) label: String,
    /// The category.
    pub(super) category: Checked,
}

/// Reads the category `spec` (not yet checked) within `budget`.
pub(super) fn resolve(spec: &str, format: Format, budget: &Budget) -> Result<NamedCategory, Stop> {
    let named = match format {
        Format::Theory => catcheck::mob::read::resolve_theory_owned_within(spec, budget),
        Format::Table => resolve_table_within(spec, budget),
    };
    named.map_err(|e| read_fail(e, &spec_file(spec, format)))
}

/// Reads and checks the category `spec`, on the clock of `budget`: the reading and the
/// kernel's check ask it.
pub(super) fn load(spec: &str, format: Format, budget: &Budget) -> Result<Loaded, Stop> {
    checked(resolve(spec, format, budget)?, budget)
}

/// A category of an already loaded theory, checked as [`load`] checks it.
pub(super) fn load_in(
    t: &Theory,
    file: &str,
    name: Option<&str>,
    budget: &Budget,
) -> Result<Loaded, Stop> {
    checked(resolve_in(t, file, name)?, budget)
}

/// The kernel's check, on the clock of `budget`: an explicit category that fails the axioms is
/// refused.
pub(super) fn checked(named: NamedCategory, budget: &Budget) -> Result<Loaded, Stop> {
    checked_until(named, &clock(budget))
}

/// The kernel's check, stopped when `stop` says so.
pub(super) fn checked_until(named: NamedCategory, stop: &dyn Fn() -> bool) -> Result<Loaded, Stop> {
    let NamedCategory { label, category } = named;
    super::watch::stage(&format!("kernel check of {label}"));
    match category.check_until(stop) {
        Err(s) => Err(Stop::Undecided(
            format!("{label}: stopped in the kernel's check of the input: {s}"),
            "kernel check",
        )),
        Ok(Ok(category)) => Ok(Loaded { label, category }),
        Ok(Err(e)) => Err(Stop::Error(CliError(format!(
            "{label} is not a category ({}); `catcheck check` reports why",
            e.report
                .violations
                .first()
                .map(|v| v.describe(&e.table))
                .unwrap_or_default()
        )))),
    }
}
