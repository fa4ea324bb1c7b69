//! The composition-table format of the public database of small categories (SmallCategories):
//! one category per line, an `n×n` matrix `m` (a list of lists) of arrow indices where `m[i][j]`
//! is `i∘j`, or `n` when `i∘j` is undefined.
//!
//! Objects and identities are inferred: an arrow `e` is an identity when `e∘e = e` and it is a
//! two-sided unit for everything it composes with (`m[e][j] ∈ {j, n}` and `m[i][e] ∈ {i, n}`
//! for all `i`, `j`). Each identity is an object; the domain of `f` is the identity `e` with
//! `f∘e = f`, its codomain the identity `e` with `e∘f = f`. A line whose arrows do not have
//! exactly one such identity on each side, or whose table defines a composite for a pair that
//! is not composable, is well-formed but not a category: it is reported as invalid (exit 1),
//! not as a reading error.

use super::{ErrorKind, TheoryError};
use crate::core::explicit::{FiniteCategory, DEFAULT_MAX_PAIRS};
use crate::core::ids::{ArrowId, ObjId};
use serde_json::Value;

/// The largest table read (arrows per line).
pub const MAX_TABLE_ARROWS: usize = 10_000;

/// A table line that is well-formed but does not describe a category's structure.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NotACategory {
    /// Why.
    pub reason: String,
}

fn syntax(location: &str, message: impl Into<String>) -> TheoryError {
    TheoryError::of(ErrorKind::Syntax, "", location, message)
}

/// Parses one line into a raw `n×n` matrix with entries in `0..=n`.
pub fn parse_matrix(line: &str, location: &str) -> Result<Vec<Vec<usize>>, TheoryError> {
    let v: Value = serde_json::from_str(line).map_err(|e| {
        syntax(
            location,
            format!("malformed table (expected a list of lists of integers): {e}"),
        )
    })?;
    let rows = v
        .as_array()
        .ok_or_else(|| syntax(location, "expected a list of rows, found something else"))?;
    let n = rows.len();
    if n > MAX_TABLE_ARROWS {
        return Err(syntax(
            location,
            format!("{n} arrows, above the limit of {MAX_TABLE_ARROWS}"),
        ));
    }
    let mut m = Vec::with_capacity(n);
    for (i, r) in rows.iter().enumerate() {
        let r = r
            .as_array()
            .ok_or_else(|| syntax(location, format!("row {i}: expected a list of integers")))?;
        if r.len() != n {
            return Err(syntax(
                location,
                format!(
                    "row {i}: expected {n} entries (the table is square), found {}",
                    r.len()
                ),
            ));
        }
        let mut row = Vec::with_capacity(n);
        for (j, x) in r.iter().enumerate() {
            let x = x
                .as_u64()
                .and_then(|x| usize::try_from(x).ok())
                .filter(|&x| x <= n)
                .ok_or_else(|| {
                    syntax(
                        location,
                        format!("row {i}, column {j}: expected an arrow index 0..={n}, found {x}"),
                    )
                })?;
            row.push(x);
        }
        m.push(row);
    }
    Ok(m)
}

/// Infers the category structure of a matrix. Arrow `i` of the result is arrow `i` of the
/// table; objects are numbered in the order of their identities.
pub fn from_matrix(m: &[Vec<usize>]) -> Result<FiniteCategory, NotACategory> {
    let n = m.len();
    let undefined = n;
    let is_identity = |e: usize| {
        m[e][e] == e
            && (0..n).all(|j| m[e][j] == j || m[e][j] == undefined)
            && (0..n).all(|i| m[i][e] == i || m[i][e] == undefined)
    };
    let identities: Vec<usize> = (0..n).filter(|&e| is_identity(e)).collect();
    let mut object_of = vec![usize::MAX; n];
    for (k, &e) in identities.iter().enumerate() {
        object_of[e] = k;
    }
    let mut dom = Vec::with_capacity(n);
    let mut cod = Vec::with_capacity(n);
    for f in 0..n {
        let ds: Vec<usize> = identities
            .iter()
            .copied()
            .filter(|&e| m[f][e] == f)
            .collect();
        let cs: Vec<usize> = identities
            .iter()
            .copied()
            .filter(|&e| m[e][f] == f)
            .collect();
        if ds.len() != 1 {
            return Err(NotACategory {
                reason: format!(
                    "arrow {f} has {} identities e with {f}∘e = {f} (expected exactly one, its domain)",
                    ds.len()
                ),
            });
        }
        if cs.len() != 1 {
            return Err(NotACategory {
                reason: format!(
                    "arrow {f} has {} identities e with e∘{f} = {f} (expected exactly one, its codomain)",
                    cs.len()
                ),
            });
        }
        dom.push(ObjId::new(object_of[ds[0]]).expect("fits"));
        cod.push(ObjId::new(object_of[cs[0]]).expect("fits"));
    }
    let ids = identities
        .iter()
        .map(|&e| ArrowId::new(e).expect("fits"))
        .collect();
    let mut c = FiniteCategory::with_budget(identities.len(), dom, cod, ids, DEFAULT_MAX_PAIRS)
        .map_err(|e| NotACategory {
            reason: e.to_string(),
        })?;
    for (g, row) in m.iter().enumerate() {
        for (f, &h) in row.iter().enumerate() {
            let (ga, fa) = (
                ArrowId::new(g).expect("fits"),
                ArrowId::new(f).expect("fits"),
            );
            let composable = c.composable(ga, fa);
            if h == undefined {
                continue; // a missing composite of a composable pair is reported by the checks
            }
            if !composable {
                return Err(NotACategory {
                    reason: format!(
                        "{g}∘{f} = {h} is defined, but {f} does not end where {g} starts"
                    ),
                });
            }
            c.set_composite(ga, fa, ArrowId::new(h).expect("fits"))
                .map_err(|e| NotACategory {
                    reason: e.to_string(),
                })?;
        }
    }
    Ok(c)
}

/// Writes a category as a table line (`m[i][j] = i∘j`, or `n`).
pub fn to_line(c: &FiniteCategory) -> String {
    let n = c.n_arrows();
    let mut s = String::from("[");
    for g in c.arrows() {
        if g.index() > 0 {
            s.push_str(", ");
        }
        s.push('[');
        for f in c.arrows() {
            if f.index() > 0 {
                s.push_str(", ");
            }
            let v = c.compose(g, f).map(|h| h.index()).unwrap_or(n);
            s.push_str(&v.to_string());
        }
        s.push(']');
    }
    s.push(']');
    s
}

/// One line of a table file: its 1-based number and text (blank lines and `#` comments skipped).
pub fn lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'))
}
