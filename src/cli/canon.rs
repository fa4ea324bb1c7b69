//! `catcheck canon`: canonical forms. Each input is checked by the kernel first (a table that is
//! not a category is reported as such), and each form comes from the library with its
//! relabelling re-checked by the kernel (an isomorphism from the input).

use super::args::{CanonArgs, Format};
use super::load::Undecided;
use super::CliError;
use catcheck::canon::{canonical_form_within, lexmin_form_within, CanonError};
use catcheck::core::explicit::FiniteCategory;
use catcheck::core::{AnyCategory, AssocMethod, Category};
use catcheck::search::Budget;
use catcheck::theory::{spec, table, TheoryError};
use std::path::Path;

/// The largest thin category converted to an explicit one for its canonical form.
const MAX_THIN_ARROWS: u64 = catcheck::canon::MAX_ARROWS as u64;

enum Outcome {
    Form(Box<catcheck::canon::Canonical>),
    Invalid(String),
    /// The node budget ran out (the nodes visited).
    Budget(u64),
    /// The time (or the reading) ran out: the reason in words, the phase, the nodes visited.
    Stopped(String, &'static str, u64),
}

fn canon_of(label: &str, c: &Category, lexmin: bool, b: &Budget) -> Result<Outcome, CliError> {
    let max = b.max_nodes.unwrap_or(catcheck::canon::DEFAULT_MAX_NODES);
    let time = b.clock_only();
    let form = if lexmin {
        lexmin_form_within(c, max, &time)
    } else {
        canonical_form_within(c, max, &time)
    };
    match form {
        Ok(cf) => Ok(Outcome::Form(Box::new(cf))),
        Err(CanonError::OutOfBudget { nodes }) => Ok(Outcome::Budget(nodes)),
        Err(CanonError::OutOfTime {
            phase,
            progress,
            nodes,
        }) => Ok(Outcome::Stopped(
            format!("stopped in the {phase}: {progress}"),
            phase,
            nodes,
        )),
        Err(e) => Err(CliError(format!("{label}: {e}"))),
    }
}

/// The kernel's check, with the budget's clock: the category, or why not (the first violation
/// in words, or how far the check got).
fn checked(t: FiniteCategory, b: &Budget) -> Outcome2 {
    // The node budget is the search's; the kernel's check has the clock only.
    let time = b.clock_only();
    let stop = super::check::kernel_stop(&time);
    super::watch::stage("kernel check");
    match Category::check_until(t, AssocMethod::Generators, 1, &stop) {
        Err(s) => Outcome2::Stopped(format!("stopped in the kernel's check of the input: {s}")),
        Ok(Ok(c)) => Outcome2::Cat(Box::new(c)),
        Ok(Err(e)) => Outcome2::Invalid(
            e.report
                .violations
                .first()
                .map(|v| v.describe(&e.table))
                .unwrap_or_default(),
        ),
    }
}

/// An input after the kernel's check.
enum Outcome2 {
    Cat(Box<Category>),
    Invalid(String),
    Stopped(String),
}

fn explicit(label: &str, c: AnyCategory, b: &Budget) -> Result<Outcome2, CliError> {
    match c {
        AnyCategory::Explicit(c) => Ok(checked(c, b)),
        AnyCategory::Thin(p) => {
            let n = p.n_arrows();
            if n > num_bigint::BigUint::from(MAX_THIN_ARROWS) {
                return Err(CliError(format!(
                    "{label}: a thin category with {n} arrows, above the limit of {MAX_THIN_ARROWS} for an explicit canonical form"
                )));
            }
            catcheck::construct::from_preorder(&p)
                .map(|c| Outcome2::Cat(Box::new(c)))
                .map_err(|e| CliError(format!("{label}: {e}")))
        }
    }
}

/// A reading error: `Ok(reason)` when the deadline stopped it.
fn read_or_stop(e: TheoryError, file: &str) -> Result<String, CliError> {
    match super::check::reading_stopped(&e, file) {
        Some(r) => Ok(r),
        None => Err(e.into()),
    }
}

/// Runs `catcheck canon`. The budget's clock starts before the input is read. With
/// `--format table` and no `:K`, each line is read, checked and given its form in turn, and its
/// record printed at once; when the budget runs out, the line being done gets an undecided
/// record and the later lines none (exit status 3).
pub fn run(a: CanonArgs) -> Result<i32, CliError> {
    let budget = super::watch::observed(a.budget.budget()?);
    // Reading, the kernel's check, then the library's phases (colour refinement, canonical
    // search, re-check); with a table file, a bar over its bytes, line by line.
    let _watch = super::watch::Watch::start("catcheck canon", a.json);
    let mut status = super::EXIT_HOLDS;
    let spec_file = a
        .category
        .split_once('#')
        .map_or(a.category.as_str(), |(f, _)| f);
    let is_line = matches!(a.category.rsplit_once(':'),
        Some((_, k)) if !k.is_empty() && k.chars().all(|c| c.is_ascii_digit()));
    match a.format {
        Format::Theory => {
            let item = match catcheck::mob::read::resolve_theory_within(&a.category, &budget) {
                Ok((nc, _)) => (nc.label.clone(), explicit(&nc.label, nc.category, &budget)?),
                Err(e) => {
                    let file = catcheck::theory::input_name(Path::new(spec_file));
                    let r = read_or_stop(e, &file)?;
                    (a.category.clone(), Outcome2::Stopped(r))
                }
            };
            one(&a, &budget, item.0, item.1, &mut status)?;
        }
        Format::Table if is_line => {
            let item = match spec::resolve_table_within(&a.category, &budget) {
                Ok(nc) => (nc.label.clone(), explicit(&nc.label, nc.category, &budget)?),
                Err(e) => {
                    let file = a.category.rsplit_once(':').map_or("", |(f, _)| f);
                    let file = catcheck::theory::input_name(Path::new(file));
                    let r = read_or_stop(e, &file)?;
                    (a.category.clone(), Outcome2::Stopped(r))
                }
            };
            one(&a, &budget, item.0, item.1, &mut status)?;
        }
        Format::Table => table_file(&a, &budget, &mut status)?,
    }
    Ok(status)
}

/// `canon --format table FILE`: the canonical form of every table of the file, one line at a
/// time, until one stops on the clock.
fn table_file(a: &CanonArgs, budget: &Budget, status: &mut i32) -> Result<(), CliError> {
    let shown = catcheck::theory::input_name(Path::new(&a.category));
    // One line at a time: memory follows the largest table, not the file.
    let lines = match table::file_lines_within(Path::new(&a.category), budget) {
        Ok(l) => l,
        Err(e) => {
            let r = read_or_stop(e, &shown)?;
            one(a, budget, a.category.clone(), Outcome2::Stopped(r), status)?;
            return Ok(());
        }
    };
    let size = (!catcheck::theory::is_stdin(Path::new(&a.category)))
        .then(|| std::fs::metadata(&a.category).ok().map(|m| m.len()))
        .flatten();
    super::watch::bar_over(&format!("canonical forms of {shown}"), size, "bytes");
    let mut done = 0u64;
    let mut seen = 0;
    let read = budget.read_limits();
    for (i, item) in lines.enumerate() {
        seen += 1;
        let (k, l) = match item {
            Ok(x) => x,
            Err(e) => {
                let r = read_or_stop(e, &shown)?;
                let label = format!("{}:{}", a.category, i + 1);
                one(a, budget, label, Outcome2::Stopped(r), status)?;
                break;
            }
        };
        let loc = format!("line {k}");
        // The bytes of the lines before this one.
        super::watch::advance(done, Some(loc.clone()));
        done += l.len() as u64 + 1;
        let label = format!("{}:{k}", a.category);
        let item = match table::parse_matrix_with(&l, &loc, &read) {
            Err(e) if e.kind == catcheck::theory::ErrorKind::OutOfTime => {
                Outcome2::Stopped(format!("reading {shown}: {loc}: {}", e.message))
            }
            Err(mut e) => {
                e.file = shown.clone();
                return Err(e.into());
            }
            Ok(m) => match table::from_matrix(&m) {
                Err(e) => Outcome2::Invalid(e.reason),
                Ok(t) => checked(t, budget),
            },
        };
        let stopped = matches!(item, Outcome2::Stopped(_));
        let stopped = one(a, budget, label, item, status)? || stopped;
        if stopped {
            if !a.json {
                errln!(
                    "{shown}: stopped at table line {} (line {k} of the file)",
                    i + 1
                )?;
            }
            break;
        }
    }
    if seen == 0 {
        return Err(CliError(format!("{shown}: the file holds no table")));
    }
    Ok(())
}

/// Raises the exit status by an input's outcome: 1 (a line is not a category, so the claim
/// that every line is one does not hold) wins over 3 (undecided), which wins over 0.
fn raise(status: &mut i32, s: i32) {
    if *status != super::EXIT_FAILS && (s == super::EXIT_FAILS || s > *status) {
        *status = s;
    }
}

/// Computes and prints the form of one input (or its refusal, or where the budget stopped);
/// `true` when the budget stopped it.
fn one(
    a: &CanonArgs,
    budget: &Budget,
    label: String,
    item: Outcome2,
    status: &mut i32,
) -> Result<bool, CliError> {
    let (outcome, c) = match item {
        Outcome2::Cat(c) => (canon_of(&label, &c, a.lexmin, budget)?, Some(c)),
        Outcome2::Invalid(r) => (Outcome::Invalid(r), None),
        Outcome2::Stopped(r) => (Outcome::Stopped(r, "reading", 0), None),
    };
    let mut stopped = false;
    match outcome {
        Outcome::Form(cf) => {
            let c = c.as_ref().expect("a category");
            if a.json {
                let j = serde_json::json!({
                    "label": label,
                    "objects": c.n_objects(),
                    "arrows": c.n_arrows().to_string(),
                    "canonical": serde_json::from_str::<serde_json::Value>(&cf.table_line())
                        .expect("a table line is JSON"),
                    "hash": format!("{:016x}", cf.hash()),
                    "arrow_map": cf.arrows,
                    "object_map": cf.objects,
                    "search": {"nodes": cf.stats.nodes, "leaves": cf.stats.leaves,
                               "automorphisms": cf.stats.automorphisms},
                    "verified": true,
                    "form": if a.lexmin { "lexmin" } else { "canonical" },
                });
                super::print_json("canon", &j)?;
            } else {
                outln!("{}", cf.table_line())?;
                errln!(
                    "{label}: {} objects, {} arrows, {}hash {:016x} ({} search nodes; relabelling re-checked by the core)",
                    c.n_objects(),
                    c.n_arrows(),
                    if a.lexmin { "lexicographically least table, " } else { "" },
                    cf.hash(),
                    cf.stats.nodes
                )?;
            }
        }
        Outcome::Invalid(reason) => {
            raise(status, super::EXIT_FAILS);
            if a.json {
                super::print_json(
                    "canon",
                    &serde_json::json!({"label": label, "error": format!("not a category: {reason}")}),
                )?;
            } else {
                outln!("# {label}: not a category: {reason}")?;
            }
        }
        Outcome::Budget(nodes) => {
            raise(status, super::EXIT_UNDECIDED);
            let max = a
                .budget
                .max_nodes
                .unwrap_or(catcheck::canon::DEFAULT_MAX_NODES);
            let reason = format!(
                "the canonical search stopped after {nodes} tree nodes (the node budget, --max-nodes {max})"
            );
            // Its JSON reason has always begun with the word "undecided".
            Undecided::new("canon", reason.clone())
                .prefix(format!("# {label}: "))
                .json_reason(format!("undecided: {reason}"))
                .fields(serde_json::json!({"label": label, "phase": "canonical search", "nodes": nodes}))
                .print(a.json)?;
        }
        Outcome::Stopped(why, phase, nodes) => {
            raise(status, super::EXIT_UNDECIDED);
            stopped = true;
            let reason = format!(
                "{why}; stopped by {}",
                super::check::ran_out(budget, a.budget.time.timeout)
            );
            let fields = serde_json::json!({"label": label, "phase": phase, "nodes": nodes});
            Undecided::new("canon", reason)
                .prefix(format!("# {label}: "))
                .fields(fields)
                .print(a.json)?;
        }
    }
    Ok(stopped)
}
