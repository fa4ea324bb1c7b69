//! `catcheck canon`: canonical forms. Each input is checked by the kernel first (a table that is
//! not a category is reported as such), and each form comes from the library with its
//! relabelling re-checked by the kernel (an isomorphism from the input).

use super::args::{CanonArgs, Format};
use super::CliError;
use catcheck::canon::{canonical_form, lexmin_form, CanonError};
use catcheck::core::explicit::FiniteCategory;
use catcheck::core::{AnyCategory, Category};
use catcheck::theory::{spec, table};
use std::path::Path;

/// The largest thin category converted to an explicit one for its canonical form.
const MAX_THIN_ARROWS: u64 = catcheck::canon::MAX_ARROWS as u64;

enum Outcome {
    Form(Box<catcheck::canon::Canonical>),
    Invalid(String),
    Budget(u64),
}

fn canon_of(label: &str, c: &Category, lexmin: bool) -> Result<Outcome, CliError> {
    let form = if lexmin {
        lexmin_form(c)
    } else {
        canonical_form(c)
    };
    match form {
        Ok(cf) => Ok(Outcome::Form(Box::new(cf))),
        Err(CanonError::OutOfBudget { nodes }) => Ok(Outcome::Budget(nodes)),
        Err(e) => Err(CliError(format!("{label}: {e}"))),
    }
}

/// The kernel's check: the category, or the first violation in words.
fn checked(t: FiniteCategory) -> Result<Category, String> {
    Category::new(t).map_err(|e| {
        e.report
            .violations
            .first()
            .map(|v| v.describe(&e.table))
            .unwrap_or_default()
    })
}

fn explicit(label: &str, c: AnyCategory) -> Result<Result<Category, String>, CliError> {
    match c {
        AnyCategory::Explicit(c) => Ok(checked(c)),
        AnyCategory::Thin(p) => {
            let n = p.n_arrows();
            if n > num_bigint::BigUint::from(MAX_THIN_ARROWS) {
                return Err(CliError(format!(
                    "{label}: a thin category with {n} arrows, above the limit of {MAX_THIN_ARROWS} for an explicit canonical form"
                )));
            }
            catcheck::construct::from_preorder(&p)
                .map(Ok)
                .map_err(|e| CliError(format!("{label}: {e}")))
        }
    }
}

/// Runs `catcheck canon`.
pub fn run(a: CanonArgs) -> Result<i32, CliError> {
    let items: Vec<(String, Result<Category, String>)> = match a.format {
        Format::Theory => {
            let (nc, _) = catcheck::mob::read::resolve_theory(&a.category)?;
            let c = explicit(&nc.label, nc.category)?;
            vec![(nc.label, c)]
        }
        Format::Table => {
            let is_line = matches!(a.category.rsplit_once(':'),
                Some((_, k)) if !k.is_empty() && k.chars().all(|c| c.is_ascii_digit()));
            if is_line {
                let nc = spec::resolve_table(&a.category)?;
                let c = explicit(&nc.label, nc.category)?;
                vec![(nc.label, c)]
            } else {
                let shown = catcheck::theory::input_name(Path::new(&a.category));
                let mut v = Vec::new();
                // One line at a time: memory follows the largest table, not the file.
                for item in table::file_lines(Path::new(&a.category))? {
                    let (k, l) = item?;
                    let loc = format!("line {k}");
                    let m = table::parse_matrix(&l, &loc).map_err(|mut e| {
                        e.file = shown.clone();
                        e
                    })?;
                    let label = format!("{}:{k}", a.category);
                    v.push((
                        label,
                        table::from_matrix(&m)
                            .map_err(|e| e.reason)
                            .and_then(checked),
                    ));
                }
                if v.is_empty() {
                    return Err(CliError(format!("{shown}: the file holds no table")));
                }
                v
            }
        }
    };
    let mut status = super::EXIT_HOLDS;
    for (label, c) in items {
        let outcome = match &c {
            Ok(c) => canon_of(&label, c, a.lexmin)?,
            Err(reason) => Outcome::Invalid(reason.clone()),
        };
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
                status = status.max(super::EXIT_FAILS);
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
                status = status.max(super::EXIT_UNDECIDED);
                let msg = format!(
                    "undecided: the canonical search stopped after {nodes} tree nodes (the budget)"
                );
                if a.json {
                    super::print_json(
                        "canon",
                        &serde_json::json!({"label": label, "undecided": true, "reason": msg}),
                    )?;
                } else {
                    outln!("# {label}: {msg}")?;
                }
            }
        }
    }
    Ok(status)
}
