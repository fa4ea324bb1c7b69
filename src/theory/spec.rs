//! Naming a category on the command line, the same for every command: `FILE#name` (an entry of
//! a theory file), `FILE` alone when the file holds exactly one category, or a composition-table
//! file with `--format table` (`FILE:K` picks line K; a file of one line needs no `:K`).

use super::{input_name, load_file_within, table, ErrorKind, Kinds, Theory, TheoryError};
use crate::budget::Budget;
use crate::core::AnyCategory;
use std::path::Path;

/// A category named on the command line.
#[derive(Debug, Clone)]
pub struct NamedCategory {
    /// How it was named (`file#name`, `file:3`).
    pub label: String,
    /// The category.
    pub category: AnyCategory,
}

/// Splits `FILE#name` at its last `#` (an entry's name holds none, [`super::bad_entry_name`]):
/// `d#1/s.json#Z6` is the entry `Z6` of the file `d#1/s.json`. A spec that ends in `#`, or has
/// none, is a file alone. The one split of a theory spec: the reader and the command line's
/// check of its outputs (`catcheck::output_path`) both use it.
pub fn split_entry(spec: &str) -> (&str, Option<&str>) {
    match spec.rsplit_once('#') {
        Some((f, n)) if !n.is_empty() => (f, Some(n)),
        _ => (spec, None),
    }
}

/// Splits `FILE:K` (line K of a composition-table file) at its last `:` when K is a nonempty
/// string of digits; otherwise the spec is a file alone. The one split of a table spec, as
/// [`split_entry`] is of a theory spec.
pub fn split_table_line(spec: &str) -> (&str, Option<&str>) {
    match spec.rsplit_once(':') {
        Some((f, k)) if !k.is_empty() && k.chars().all(|c| c.is_ascii_digit()) => (f, Some(k)),
        _ => (spec, None),
    }
}

/// The category of a theory file entry named by `spec` (`FILE#name` or `FILE`), read with
/// `kinds`.
pub fn resolve_theory(spec: &str, kinds: &Kinds) -> Result<(NamedCategory, Theory), TheoryError> {
    resolve_theory_within(spec, kinds, &Budget::unlimited())
}

/// [`resolve_theory`], read within `budget` ([`super::load_file_within`]).
pub fn resolve_theory_within(
    spec: &str,
    kinds: &Kinds,
    budget: &Budget,
) -> Result<(NamedCategory, Theory), TheoryError> {
    let (file, name) = split_entry(spec);
    let theory = load_file_within(Path::new(file), kinds, budget)?;
    let named = resolve_in(&theory, file, name)?;
    Ok((named, theory))
}

/// [`resolve_theory`] that moves the category out of the theory it reads instead of copying it
/// (the rest of the theory is dropped): for a large thin category the copy of its closure is
/// most of the time spent after reading.
pub fn resolve_theory_owned(spec: &str, kinds: &Kinds) -> Result<NamedCategory, TheoryError> {
    resolve_theory_owned_within(spec, kinds, &Budget::unlimited())
}

/// [`resolve_theory_owned`], read within `budget` ([`super::load_file_within`]).
pub fn resolve_theory_owned_within(
    spec: &str,
    kinds: &Kinds,
    budget: &Budget,
) -> Result<NamedCategory, TheoryError> {
    let (file, name) = split_entry(spec);
    let mut theory = load_file_within(Path::new(file), kinds, budget)?;
    // Resolved first (the messages and checks of `resolve_in`), on a view of the entry.
    let name = match name {
        Some(n) => n.to_string(),
        None => match theory.category_names().as_slice() {
            [one] => one.to_string(),
            _ => return resolve_in(&theory, file, None),
        },
    };
    let i = match theory.entries.iter().position(|e| e.name == name) {
        Some(i)
            if matches!(
                theory.entries[i].body,
                super::Body::Category(_) | super::Body::Thin(_)
            ) =>
        {
            i
        }
        // No such entry, not a category, or a category of another kind (copied): `resolve_in`.
        _ => return resolve_in(&theory, file, Some(&name)),
    };
    let category = match theory.entries.swap_remove(i).body {
        super::Body::Category(c) => AnyCategory::Explicit(c.category),
        super::Body::Thin(p) => AnyCategory::Thin(p),
        _ => return resolve_in(&theory, file, Some(&name)),
    };
    Ok(NamedCategory {
        label: format!("{file}#{name}"),
        category,
    })
}

/// The category of the entry `name` of an already loaded theory (`None`: its only category);
/// `file` names it in labels and errors.
pub fn resolve_in(
    theory: &Theory,
    file: &str,
    name: Option<&str>,
) -> Result<NamedCategory, TheoryError> {
    let shown = input_name(Path::new(file));
    let err = |m: String| TheoryError::of(ErrorKind::Resolve, &shown, "", m);
    let name = match name {
        Some(n) => n.to_string(),
        None => {
            let cats = theory.category_names();
            match cats.as_slice() {
                [one] => one.to_string(),
                [] => return Err(err("the file holds no category".into())),
                many => {
                    return Err(err(format!(
                        "the file holds {} categories; name one as {file}#NAME (one of: {})",
                        many.len(),
                        many.join(", ")
                    )))
                }
            }
        }
    };
    let entry = theory.get(&name).ok_or_else(|| {
        err(format!(
            "no entry named {name:?} (entries: {})",
            names(theory)
        ))
    })?;
    let category = entry.as_category().ok_or_else(|| {
        err(format!(
            "entry {name:?} is a {}, not a category",
            entry.kind()
        ))
    })?;
    Ok(NamedCategory {
        label: format!("{file}#{name}"),
        category,
    })
}

fn names(t: &Theory) -> String {
    t.entries
        .iter()
        .map(|e| e.name.as_str())
        .collect::<Vec<_>>()
        .join(", ")
}

/// The category of a table file line named by `spec` (`FILE:K` or `FILE`).
pub fn resolve_table(spec: &str) -> Result<NamedCategory, TheoryError> {
    resolve_table_within(spec, &Budget::unlimited())
}

/// [`resolve_table`] within `budget`: its deadline and stop flag stop the reading of the line.
pub fn resolve_table_within(spec: &str, budget: &Budget) -> Result<NamedCategory, TheoryError> {
    let limits = budget.read_limits();
    let (file, line) = split_table_line(spec);
    let shown = input_name(Path::new(file));
    let err = |loc: String, m: String| TheoryError::of(ErrorKind::Resolve, &shown, &loc, m);
    // Line by line (at most one line held): a file up to line K, or to its second table.
    // Standard input is read whole once instead, so that `-:1` and `-:2` can both be named.
    let mut reader = if super::is_stdin(Path::new(file)) {
        let text = super::stdin_text(&limits)?;
        table::LineReader::new(
            Box::new(text.as_bytes()) as Box<dyn std::io::BufRead>,
            &shown,
            super::MAX_FILE_BYTES,
        )
    } else {
        table::line_reader_with(Path::new(file), &limits)?
    };
    let (k, l) = match line {
        Some(k) => {
            let k: usize = k
                .parse()
                .map_err(|_| err(String::new(), format!("line number {k:?} out of range")))?;
            let mut found = None;
            let mut past = false;
            for item in reader.by_ref() {
                let (n, l) = item?;
                if n >= k {
                    past = n > k;
                    found = (n == k).then_some((n, l));
                    break;
                }
            }
            match found {
                Some(f) => f,
                None if past || k == 0 => {
                    let why = if k == 0 {
                        "lines are numbered from 1".to_string()
                    } else {
                        "it is blank or a comment".to_string()
                    };
                    return Err(err(String::new(), format!("no table on line {k} ({why})")));
                }
                None => {
                    // The end came first: the reader counted every line.
                    let n = reader.lines_read();
                    return Err(err(
                        String::new(),
                        format!("no table on line {k} (the file has {n} lines)"),
                    ));
                }
            }
        }
        None => {
            let first = reader.next().transpose()?;
            let Some(first) = first else {
                return Err(err(String::new(), "the file holds no table".into()));
            };
            let mut more = 0usize;
            for item in reader.by_ref() {
                item?;
                more += 1;
            }
            if more > 0 {
                return Err(err(
                    String::new(),
                    format!(
                        "the file holds {} tables; pick one as {file}:LINE",
                        more + 1
                    ),
                ));
            }
            first
        }
    };
    let loc = format!("line {k}");
    let m = table::parse_matrix_with(&l, &loc, &limits).map_err(|mut e| {
        e.file = shown.clone();
        e
    })?;
    let c = table::from_matrix(&m).map_err(|e| {
        TheoryError::of(
            ErrorKind::Content,
            &shown,
            &loc,
            format!("not a category: {}", e.reason),
        )
    })?;
    Ok(NamedCategory {
        label: format!("{file}:{k}"),
        category: AnyCategory::Explicit(c),
    })
}
