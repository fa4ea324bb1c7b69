//! `catcheck check`: validate every entry of a theory file, or every line of a table file.
//!
//! The budget (`--timeout`, `--max-steps`) starts before the file is read: the reader, and the
//! kernel's axiom check of every entry or table line, look at it as they go. When it runs out,
//! the verdicts already known are printed as usual, then one line (one JSON Lines record with
//! `--json`) saying "undecided", where (which entry or table line, which phase) and how far it
//! got; the exit status is then 3 (2 if a table line was unreadable).

use super::args::{AssocArg, CheckArgs, Format, StepBudgetArgs};
use super::{CliError, EXIT_FAILS, EXIT_HOLDS, EXIT_UNDECIDED, EXIT_USAGE};
use catcheck::check::{
    check_table_lines_until, check_theory_until, CheckError, CheckStopped, Verdict,
};
use catcheck::core::axioms::{AssocMethod, STOP_EVERY};
use catcheck::mob;
use catcheck::search::Budget;
use catcheck::theory::{self, ErrorKind, TheoryError};
use std::cell::Cell;

fn method(a: AssocArg) -> AssocMethod {
    match a {
        AssocArg::Generators => AssocMethod::Generators,
        AssocArg::Reference => AssocMethod::Reference,
    }
}

/// What ran out, in words: `the time limit (--timeout 5 s)` or `the step budget (--max-steps N)`.
pub(super) fn ran_out(budget: &Budget, timeout: f64) -> String {
    if budget.expired() {
        format!("the time limit (--timeout {timeout} s)")
    } else {
        match budget.max_nodes {
            Some(n) => format!("the step budget (--max-steps {n})"),
            None => "the budget".to_string(),
        }
    }
}

/// A step-counting stop predicate for the kernel's checks: each call stands for
/// [`STOP_EVERY`] steps; it says stop when the steps pass `budget.max_nodes` or the deadline
/// has passed.
pub(super) fn kernel_stop(budget: &Budget) -> impl Fn() -> bool + '_ {
    let calls = Cell::new(0u64);
    move || {
        calls.set(calls.get() + 1);
        super::watch::steps(calls.get().saturating_mul(STOP_EVERY));
        budget
            .max_nodes
            .is_some_and(|m| calls.get().saturating_mul(STOP_EVERY) >= m)
            || budget.expired()
    }
}

/// The words of a read stopped by the deadline (`reading FILE: 1,048,576 of 9,999 bytes
/// read`), or `None` for any other reading error.
pub(super) fn reading_stopped(e: &TheoryError, file: &str) -> Option<String> {
    if e.kind != ErrorKind::OutOfTime {
        return None;
    }
    let f = if e.file.is_empty() { file } else { &e.file };
    let at = if e.location.is_empty() {
        String::new()
    } else {
        format!(" at {}", e.location)
    };
    Some(format!("reading {f}: {}{at}", e.message))
}

fn print(v: &Verdict, json_out: bool) -> Result<(), CliError> {
    if json_out {
        // One JSON Lines record per entry (or table line); keys sorted, as they always have been.
        super::print_json("check", v)?;
    } else {
        let status = if v.valid { "valid" } else { "INVALID" };
        outln!("{}: {}: {status}", v.name, v.summary)?;
        for e in &v.errors {
            let at = e.at.as_ref().map(|a| format!(" [{a}]")).unwrap_or_default();
            outln!("  - {}{at}", e.message)?;
        }
    }
    Ok(())
}

fn exit(all_valid: bool) -> i32 {
    if all_valid {
        EXIT_HOLDS
    } else {
        EXIT_FAILS
    }
}

/// The exit status when the budget ran out: 1 if an entry checked so far is INVALID (the
/// claim "every entry is a category" is then known not to hold), else 3 (undecided).
fn stopped_exit(all_valid: bool) -> i32 {
    if all_valid {
        EXIT_UNDECIDED
    } else {
        EXIT_FAILS
    }
}

/// Prints where the check stopped (`what`: `entry` or `table line`).
fn print_stopped(
    s: &CheckStopped,
    what: &str,
    b: &StepBudgetArgs,
    budget: &Budget,
    json: bool,
) -> Result<(), CliError> {
    let of = s.of.map(|n| format!(" of {n}")).unwrap_or_default();
    let reason = format!(
        "{} ({what} {}{of}): {}; stopped by {}",
        s.name,
        s.position,
        s.progress,
        ran_out(budget, b.time.timeout)
    );
    let fields = serde_json::to_value(s).map_err(|e| CliError(e.to_string()))?;
    super::load::Undecided::new("check", reason)
        .fields(fields)
        .print(json)
}

/// A reading error: the undecided record (exit 3) when the deadline stopped it, else the error.
fn read_failed(
    e: TheoryError,
    file: &str,
    b: &StepBudgetArgs,
    budget: &Budget,
    json: bool,
) -> Result<i32, CliError> {
    let stop = super::load::read_fail(e, file);
    let mut fields = serde_json::Map::new();
    fields.insert("name".into(), file.into());
    if let super::load::Stop::Undecided(r, _) = &stop {
        fields.insert("progress".into(), r.clone().into());
    }
    let limit = || ran_out(budget, b.time.timeout);
    super::load::finish_with("check", json, limit, fields, Err(stop))
}

/// Runs `catcheck check`.
pub fn run(a: CheckArgs) -> Result<i32, CliError> {
    let budget = super::watch::observed(a.budget.budget()?);
    // Reading, then the kernel's check: a bar over bytes, then a counter of kernel steps.
    let watch = super::watch::Watch::start("catcheck check", a.json);
    let stop = kernel_stop(&budget);
    let m = method(a.assoc);
    let limit = a.max_errors.max(1);
    let file = theory::input_name(&a.file);
    match a.format {
        Format::Theory => {
            let t = match theory::load_file_within(&a.file, &mob::kinds(), &budget) {
                Ok(t) => t,
                Err(e) => return read_failed(e, &file, &a.budget, &budget, a.json),
            };
            super::watch::stage(&format!(
                "kernel check of {} {}",
                t.entries.len(),
                if t.entries.len() == 1 {
                    "entry"
                } else {
                    "entries"
                }
            ));
            let r = check_theory_until(&t, m, limit, &stop);
            watch.finish();
            if t.entries.is_empty() && !a.json && r.stopped.is_none() {
                outln!("{}: no entries", t.file)?;
            }
            // The process ends once this is printed: the theory is not freed (freeing the
            // names of 3,000,000 objects took seconds after the verdict).
            super::leak(t);
            for v in &r.verdicts {
                print(v, a.json)?;
            }
            let all_valid = r.verdicts.iter().all(|v| v.valid);
            if let Some(s) = &r.stopped {
                print_stopped(s, "entry", &a.budget, &budget, a.json)?;
                return Ok(stopped_exit(all_valid));
            }
            Ok(exit(all_valid))
        }
        Format::Table => {
            // One line at a time: memory follows the largest table, not the file.
            let lines = match theory::table::file_lines_within(&a.file, &budget) {
                Ok(l) => l,
                Err(e) => return read_failed(e, &file, &a.budget, &budget, a.json),
            };
            // A bar over the file's bytes (a counter of them for standard input), advanced as
            // each line is read; the line number in the stage text.
            let lines: theory::table::Lines = if super::watch::live() {
                let size = (!theory::is_stdin(&a.file))
                    .then(|| std::fs::metadata(&a.file).ok().map(|m| m.len()))
                    .flatten();
                super::watch::bar_over(&format!("kernel check of {file}"), size, "bytes");
                // The bytes of the lines before the one being checked.
                let mut done = 0u64;
                Box::new(lines.inspect(move |l| {
                    if let Ok((n, text)) = l {
                        super::watch::advance(done, Some(format!("kernel check of line {n}")));
                        done += text.len() as u64 + 1;
                    }
                }))
            } else {
                lines
            };
            // Each line's verdict is printed as soon as it is known (JSON Lines stream).
            let mut each = |v: &Verdict| print(v, a.json).map_err(TableFail::Cli);
            let read = budget.read_limits();
            let r = check_table_lines_until::<TableFail>(
                lines, None, &file, m, limit, &stop, &read, &mut each,
            )
            .map_err(|e| match e {
                TableFail::Cli(c) => c,
                TableFail::Check(c) => CliError(c.to_string()),
            })?;
            if let Some(s) = &r.stopped {
                print_stopped(s, "table line", &a.budget, &budget, a.json)?;
                return Ok(if r.unreadable {
                    EXIT_USAGE
                } else {
                    stopped_exit(r.all_valid())
                });
            }
            Ok(if r.unreadable {
                EXIT_USAGE
            } else {
                exit(r.all_valid())
            })
        }
    }
}

/// An error of the table check: a failed write, or the file holds no table.
enum TableFail {
    Cli(CliError),
    Check(CheckError),
}

impl From<CheckError> for TableFail {
    fn from(e: CheckError) -> Self {
        TableFail::Check(e)
    }
}

impl From<CliError> for TableFail {
    fn from(e: CliError) -> Self {
        TableFail::Cli(e)
    }
}
