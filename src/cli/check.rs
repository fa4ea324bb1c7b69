//! `catcheck check`: validate every entry of a theory file, or every line of a table file.

use super::args::{AssocArg, CheckArgs, Format};
use super::{CliError, EXIT_FAILS, EXIT_HOLDS, EXIT_USAGE};
use catcheck::check::{check_theory, err, plural, Verdict};
use catcheck::core::axioms::{check_category, AssocMethod};
use catcheck::theory::{self, table};
use serde_json::{json, Value};

fn method(a: AssocArg) -> AssocMethod {
    match a {
        AssocArg::Generators => AssocMethod::Generators,
        AssocArg::Reference => AssocMethod::Reference,
    }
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
            for (e, v) in t.entries.iter().zip(check_theory(&t, m, limit)) {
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
                                "category, {}, {}",
                                plural(c.n_objects(), "object"),
                                plural(c.n_arrows(), "arrow")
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
