//! `catcheck check`: validate every entry of a theory file, or every line of a table file.

use super::args::{AssocArg, CheckArgs, Format};
use super::{CliError, EXIT_FAILS, EXIT_HOLDS, EXIT_USAGE};
use catcheck::check::{check_table_lines, check_theory, Verdict};
use catcheck::core::axioms::AssocMethod;
use catcheck::mob::{self, MobOptions};
use catcheck::theory;

fn method(a: AssocArg) -> AssocMethod {
    match a {
        AssocArg::Generators => AssocMethod::Generators,
        AssocArg::Reference => AssocMethod::Reference,
    }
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

fn exit(verdicts: &[Verdict]) -> i32 {
    if verdicts.iter().all(|v| v.valid) {
        EXIT_HOLDS
    } else {
        EXIT_FAILS
    }
}

/// Runs `catcheck check`.
pub fn run(a: CheckArgs) -> Result<i32, CliError> {
    let m = method(a.assoc);
    let limit = a.max_errors.max(1);
    match a.format {
        Format::Theory => {
            let t = theory::load_file(&a.file, &mob::kinds(&MobOptions::default()))?;
            let verdicts = check_theory(&t, m, limit);
            for v in &verdicts {
                print(v, a.json)?;
            }
            if t.entries.is_empty() && !a.json {
                outln!("{}: no entries", t.file)?;
            }
            Ok(exit(&verdicts))
        }
        Format::Table => {
            let file = theory::input_name(&a.file);
            // One line at a time: memory follows the largest table, not the file.
            let lines = theory::table::file_lines(&a.file)?;
            let r = check_table_lines(lines, &file, m, limit)?;
            for v in &r.verdicts {
                print(v, a.json)?;
            }
            Ok(if r.unreadable {
                EXIT_USAGE
            } else {
                exit(&r.verdicts)
            })
        }
    }
}
