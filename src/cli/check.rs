//! `catcheck check`: validate every entry of a theory file, or every line of a table file.

use super::args::{AssocArg, CheckArgs, Format};
use super::{CliError, EXIT_FAILS, EXIT_HOLDS, EXIT_USAGE};
use catcheck::core::axioms::{check_category, AssocMethod, Violation};
use catcheck::core::functor::{check_functor, check_natural};
use catcheck::core::thin_functor::{check_monotone, check_thin_natural};
use catcheck::core::AnyCategory;
use catcheck::theory::{self, table, Body, CategoryEntry, Entry, FunctorMap, Theory};
use serde_json::{json, Value};

/// One entry's verdict.
struct Verdict {
    name: String,
    kind: &'static str,
    valid: bool,
    summary: String,
    errors: Vec<Value>,
    extra: Value,
}

fn method(a: AssocArg) -> AssocMethod {
    match a {
        AssocArg::Generators => AssocMethod::Generators,
        AssocArg::Reference => AssocMethod::Reference,
    }
}

fn err(kind: &str, message: String, at: Option<&str>) -> Value {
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

fn check_entry(t: &Theory, e: &Entry, m: AssocMethod, limit: usize) -> Verdict {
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
                "category, {} objects, {} arrows",
                c.n_objects(),
                c.n_arrows()
            );
            v.extra = json!({"objects": c.n_objects(), "arrows": c.n_arrows().to_string(), "truncated": r.truncated});
        }
        Body::Thin(p) => {
            v.summary = format!(
                "thin category, {} objects, {} arrows, {} strongly connected components",
                p.n_objects(),
                p.n_arrows(),
                p.n_components()
            );
            v.extra = json!({"objects": p.n_objects(), "arrows": p.n_arrows().to_string(), "components": p.n_components()});
        }
        Body::Functor(fe) => {
            let (Some(src), Some(dst)) = (t.category(&fe.source), t.category(&fe.target)) else {
                v.valid = false;
                v.errors
                    .push(err("unresolved", "source or target missing".into(), None));
                return v;
            };
            v.summary = format!("functor {} → {}", fe.source, fe.target);
            if let Some(bad) = invalid_category(t, &[&fe.source, &fe.target], m) {
                v.valid = false;
                v.errors.push(err(
                    "invalid_category",
                    format!("cannot check: {bad} is not a valid category"),
                    None,
                ));
                return v;
            }
            match (&fe.map, &src, &dst) {
                (FunctorMap::Explicit(f), AnyCategory::Explicit(s), AnyCategory::Explicit(d)) => {
                    for x in check_functor(s, d, f, limit) {
                        v.errors.push(err(x.kind(), x.describe(s, d, f), None));
                    }
                }
                (FunctorMap::Thin(f), AnyCategory::Thin(s), AnyCategory::Thin(d)) => {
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
                Some(Body::Functor(f)) => Some(f.clone()),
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
            if let Some(bad) = invalid_category(t, &[&f.source, &f.target], m) {
                v.valid = false;
                v.errors.push(err(
                    "invalid_category",
                    format!("cannot check: {bad} is not a valid category"),
                    None,
                ));
                return v;
            }
            let (src, dst) = (
                t.category(&f.source).expect("resolved"),
                t.category(&f.target).expect("resolved"),
            );
            match (&f.map, &g.map, &src, &dst, &ne.components) {
                (
                    FunctorMap::Explicit(ff),
                    FunctorMap::Explicit(gg),
                    AnyCategory::Explicit(s),
                    AnyCategory::Explicit(d),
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
                    AnyCategory::Thin(s),
                    AnyCategory::Thin(d),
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
        #[allow(unreachable_patterns)]
        _ => {
            v.summary = e.kind().to_string();
        }
    }
    v
}

/// The first of `names` that is an invalid explicit category.
fn invalid_category(t: &Theory, names: &[&str], m: AssocMethod) -> Option<String> {
    names.iter().find_map(|n| match t.get(n).map(|e| &e.body) {
        Some(Body::Category(c)) if !check_category(&c.category, m, 1).is_valid() => {
            Some(n.to_string())
        }
        _ => None,
    })
}

fn print(v: &Verdict, json_out: bool, label: &str) {
    if json_out {
        let mut o = json!({"name": v.name, "kind": v.kind, "valid": v.valid, "errors": v.errors});
        if let (Value::Object(o), Value::Object(extra)) = (&mut o, &v.extra) {
            for (k, x) in extra {
                o.insert(k.clone(), x.clone());
            }
        }
        println!("{o}");
    } else {
        let status = if v.valid { "valid" } else { "INVALID" };
        println!("{label}: {}: {status}", v.summary);
        for e in &v.errors {
            let at = e
                .get("at")
                .and_then(Value::as_str)
                .map(|a| format!(" [{a}]"))
                .unwrap_or_default();
            println!("  - {}{at}", e["message"].as_str().unwrap_or(""));
        }
    }
}

/// Runs `catcheck check`.
pub fn run(a: CheckArgs) -> Result<i32, CliError> {
    let m = method(a.assoc);
    let limit = a.max_errors.max(1);
    match a.format {
        Format::Theory => {
            let t = theory::load_file(&a.file)?;
            let mut all = true;
            for e in &t.entries {
                let v = check_entry(&t, e, m, limit);
                all &= v.valid;
                print(&v, a.json, &e.name);
            }
            if t.entries.is_empty() && !a.json {
                println!("{}: no entries", t.file);
            }
            Ok(if all { EXIT_HOLDS } else { EXIT_FAILS })
        }
        Format::Table => {
            let file = a.file.display().to_string();
            let text = theory::read_text(&a.file)?;
            let (mut all, mut unreadable, mut count) = (true, false, 0usize);
            for (k, line) in table::lines(&text) {
                count += 1;
                let label = format!("{file}:{k}");
                let loc = format!("line {k}");
                let mut v = Verdict {
                    name: label.clone(),
                    kind: "table",
                    valid: false,
                    summary: String::new(),
                    errors: Vec::new(),
                    extra: json!({"line": k}),
                };
                match table::parse_matrix(line, &loc) {
                    Err(e) => {
                        unreadable = true;
                        v.summary = "unreadable".into();
                        v.errors.push(err("malformed", e.message, Some(&loc)));
                    }
                    Ok(mx) => match table::from_matrix(&mx) {
                        Err(nc) => {
                            v.summary = format!("{} arrows", mx.len());
                            v.errors.push(err("structure", nc.reason, Some(&loc)));
                        }
                        Ok(c) => {
                            let r = check_category(&c, m, limit);
                            v.valid = r.is_valid();
                            v.summary = format!(
                                "category, {} objects, {} arrows",
                                c.n_objects(),
                                c.n_arrows()
                            );
                            v.extra = json!({"line": k, "objects": c.n_objects(), "arrows": c.n_arrows().to_string()});
                            for x in &r.violations {
                                v.errors.push(err(x.kind(), x.describe(&c), Some(&loc)));
                            }
                        }
                    },
                }
                all &= v.valid;
                print(&v, a.json, &label);
            }
            if count == 0 {
                return Err(CliError(format!("{file}: no tables in the file")));
            }
            Ok(if unreadable {
                EXIT_USAGE
            } else if all {
                EXIT_HOLDS
            } else {
                EXIT_FAILS
            })
        }
    }
}
