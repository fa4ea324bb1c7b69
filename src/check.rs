//! Checking every entry of a theory file: the verdicts `catcheck check` prints.
//!
//! Each entry kind is checked by the core: categories by the axiom checks, thin categories are
//! valid by construction (the preorder is built by closure), functors by the functor laws (or
//! monotonicity), natural transformations by naturality (and invertibility when claimed). A
//! functor or transformation whose categories are invalid is reported as not checkable.

use crate::core::axioms::{check_category, AssocMethod, Violation};
use crate::core::functor::{check_functor, check_natural};
use crate::core::thin_functor::{check_monotone, check_thin_natural};
use crate::core::CategoryRef;
use crate::theory::{Body, CategoryEntry, Entry, FunctorMap, Theory};
use hashbrown::HashSet;
use serde_json::{json, Value};

/// One entry's verdict.
#[derive(Debug, Clone)]
pub struct Verdict {
    /// The entry's name (or `file:line` for a table line).
    pub name: String,
    /// The entry's kind.
    pub kind: &'static str,
    /// Whether it is valid.
    pub valid: bool,
    /// A one-line summary (sizes).
    pub summary: String,
    /// The counterexamples, each `{"kind", "message", "at"?}`.
    pub errors: Vec<Value>,
    /// Further JSON fields (sizes).
    pub extra: Value,
}

/// A JSON error record.
pub fn err(kind: &str, message: String, at: Option<&str>) -> Value {
    match at {
        Some(at) => json!({"kind": kind, "message": message, "at": at}),
        None => json!({"kind": kind, "message": message}),
    }
}

/// Where in the file a violation's composite was given, if it was.
fn violation_path(e: &CategoryEntry, v: &Violation) -> Option<String> {
    let key = match *v {
        Violation::WrongHomSet { g, f, .. } => (g, f),
        Violation::LeftUnit { f, identity, .. } => (identity, f),
        Violation::RightUnit { f, identity, .. } => (f, identity),
        _ => return None,
    };
    e.composite_paths.get(&key).cloned()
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
    let mut v = Verdict {
        name: e.name.clone(),
        kind: e.kind(),
        valid: true,
        summary: String::new(),
        errors: Vec::new(),
        extra: json!({}),
    };
    match &e.body {
        Body::Category(ce) => {
            let c = &ce.category;
            let r = check_category(c, m, limit);
            v.valid = r.is_valid();
            for x in &r.violations {
                v.errors.push(err(
                    x.kind(),
                    x.describe(c),
                    violation_path(ce, x).as_deref(),
                ));
            }
            v.summary = format!(
                "category, {}, {}",
                plural(c.n_objects(), "object"),
                plural(c.n_arrows(), "arrow")
            );
            v.extra = json!({"objects": c.n_objects(), "arrows": c.n_arrows().to_string(), "truncated": r.truncated});
        }
        Body::Thin(p) => {
            v.summary = format!(
                "thin category, {}, {} arrows, {}",
                plural(p.n_objects(), "object"),
                p.n_arrows(),
                plural(p.n_components(), "strongly connected component")
            );
            v.extra = json!({"objects": p.n_objects(), "arrows": p.n_arrows().to_string(), "components": p.n_components()});
        }
        Body::Functor(fe) => {
            let (Some(src), Some(dst)) = (t.category_view(&fe.source), t.category_view(&fe.target))
            else {
                v.valid = false;
                v.errors
                    .push(err("unresolved", "source or target missing".into(), None));
                return v;
            };
            v.summary = format!("functor {} → {}", fe.source, fe.target);
            if let Some(bad) = invalid_category(&[&fe.source, &fe.target], invalid) {
                v.valid = false;
                v.errors.push(err(
                    "invalid_category",
                    format!("cannot check: {bad} is not a valid category"),
                    None,
                ));
                return v;
            }
            match (&fe.map, src, dst) {
                (FunctorMap::Explicit(f), CategoryRef::Explicit(s), CategoryRef::Explicit(d)) => {
                    for x in check_functor(s, d, f, limit) {
                        v.errors.push(err(x.kind(), x.describe(s, d, f), None));
                    }
                }
                (FunctorMap::Thin(f), CategoryRef::Thin(s), CategoryRef::Thin(d)) => {
                    for x in check_monotone(s, d, f, limit) {
                        v.errors.push(err(x.kind(), x.describe(s, d, f), None));
                    }
                }
                _ => v.errors.push(err(
                    "mismatch",
                    "functor kind does not match its categories".into(),
                    None,
                )),
            }
            v.valid = v.errors.is_empty();
        }
        Body::Natural(ne) => {
            let fun = |n: &str| match t.get(n).map(|e| &e.body) {
                Some(Body::Functor(f)) => Some(f),
                _ => None,
            };
            let (Some(f), Some(g)) = (fun(&ne.source), fun(&ne.target)) else {
                v.valid = false;
                v.errors.push(err(
                    "unresolved",
                    "source or target functor missing".into(),
                    None,
                ));
                return v;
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
                v.valid = false;
                v.errors.push(err(
                    "invalid_category",
                    format!("cannot check: {bad} is not a valid category"),
                    None,
                ));
                return v;
            }
            let (src, dst) = (
                t.category_view(&f.source).expect("resolved"),
                t.category_view(&f.target).expect("resolved"),
            );
            match (&f.map, &g.map, src, dst, &ne.components) {
                (
                    FunctorMap::Explicit(ff),
                    FunctorMap::Explicit(gg),
                    CategoryRef::Explicit(s),
                    CategoryRef::Explicit(d),
                    Some(tt),
                ) => {
                    for x in check_natural(s, d, ff, gg, tt, ne.iso, limit) {
                        v.errors
                            .push(err(x.kind(), x.describe(s, d, ff, gg, tt), None));
                    }
                }
                (
                    FunctorMap::Thin(ff),
                    FunctorMap::Thin(gg),
                    CategoryRef::Thin(s),
                    CategoryRef::Thin(d),
                    None,
                ) => {
                    for x in check_thin_natural(s, d, ff, gg, ne.iso, limit) {
                        v.errors.push(err(x.kind(), x.describe(s, d, ff), None));
                    }
                }
                _ => v.errors.push(err(
                    "mismatch",
                    "transformation kind does not match its functors".into(),
                    None,
                )),
            }
            v.valid = v.errors.is_empty();
        }
        // Transition systems, composites and block models: valid by construction, except a
        // composite part with dynamics of its own whose projection is not a functor.
        _ => {
            v.summary = crate::mob::theory::summary(e).unwrap_or_else(|| e.kind().to_string());
            for p in crate::mob::theory::problems(e) {
                v.errors.push(err("projection_not_a_functor", p, None));
            }
            v.valid = v.errors.is_empty();
        }
    }
    v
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
    let mut invalid = HashSet::new();
    let mut out = Vec::with_capacity(t.entries.len());
    for e in &t.entries {
        let v = check_entry(t, e, m, limit, &invalid);
        if matches!(e.body, Body::Category(_)) && !v.valid {
            invalid.insert(e.name.clone());
        }
        out.push(v);
    }
    out
}

/// Reads `bytes` as a theory file and as a table file and checks everything in them; the fuzz
/// target and its stable-toolchain replay test call this, which must never panic.
pub fn fuzz_one(bytes: &[u8]) {
    let Ok(text) = std::str::from_utf8(bytes) else {
        return;
    };
    if let Ok(t) = crate::theory::parse_str(text, "fuzz") {
        for m in [AssocMethod::Reference, AssocMethod::Generators] {
            let _ = check_theory(&t, m, 3);
        }
    }
    for (k, line) in crate::theory::table::lines(text) {
        if let Ok(mx) = crate::theory::table::parse_matrix(line, &format!("line {k}")) {
            if mx.len() <= 64 {
                if let Ok(c) = crate::theory::table::from_matrix(&mx) {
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
pub fn plural(n: usize, word: &str) -> String {
    if n == 1 {
        format!("1 {word}")
    } else {
        format!("{n} {word}s")
    }
}
