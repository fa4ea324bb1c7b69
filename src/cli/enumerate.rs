//! `catcheck enumerate`: every category with n arrows, once up to isomorphism, with counts per
//! object number. The library hands out every generated category checked by the kernel's axiom
//! check; `--verify` also checks with canonical forms that no two are isomorphic and that the
//! skeleton of each is among the skeletal categories with at most n arrows
//! ([`catcheck::enumerate::census`]).

use super::args::EnumerateArgs;
use super::CliError;
use catcheck::enumerate::{census, Census, Options, MAX_ARROWS};
use std::collections::BTreeMap;
use std::io::{IsTerminal, Write};

/// Runs `catcheck enumerate`.
pub fn run(a: EnumerateArgs) -> Result<i32, CliError> {
    if a.arrows > MAX_ARROWS {
        return Err(CliError(format!(
            "--arrows {}: at most {MAX_ARROWS} arrows are supported (the counts grow too fast beyond)",
            a.arrows
        )));
    }
    if let Some(k) = a.objects {
        if k > a.arrows {
            return Err(CliError(format!(
                "--objects {k}: a category with {} arrows has at most {} objects",
                a.arrows, a.arrows
            )));
        }
    }
    let mut emit = match &a.emit {
        Some(p) => Some(std::io::BufWriter::new(std::fs::File::create(p).map_err(
            |e| {
                CliError(format!(
                    "--emit {}: cannot create the file: {e}",
                    p.display()
                ))
            },
        )?)),
        None => None,
    };
    let run = Census {
        options: Options {
            arrows: a.arrows,
            objects: a.objects,
            skeletal: a.skeletal,
        },
        verify: a.verify,
    };
    let tty = std::io::stderr().is_terminal();
    let report = census(
        &run,
        &mut |c| match emit.as_mut() {
            Some(w) => writeln!(w, "{}", catcheck::theory::table::to_line(c)),
            None => Ok(()),
        },
        &mut |k, i, total| {
            if tty {
                eprint!("\r{k} objects: shape {i}/{total}   ");
                if i == total {
                    eprintln!();
                }
            }
        },
    )
    .map_err(|e| {
        if e.is_internal() {
            CliError(e.to_string())
        } else {
            CliError(format!("--emit: cannot write: {e}"))
        }
    })?;
    if let Some(mut w) = emit {
        w.flush()
            .map_err(|e| CliError(format!("--emit: cannot write: {e}")))?;
    }
    let stats = &report.stats;
    let seconds = report.enumeration.as_secs_f64();
    let what = if a.skeletal {
        "skeletal categories"
    } else {
        "categories"
    };
    let obj = a
        .objects
        .map(|k| format!(" and {k} objects"))
        .unwrap_or_default();
    println!("{what} with {} arrows{obj}, up to isomorphism", a.arrows);
    if a.skeletal {
        println!("{:>8}  {:>12}", "objects", "skeletal");
    } else {
        println!("{:>8}  {:>12}  {:>12}", "objects", "categories", "skeletal");
    }
    let mut by = BTreeMap::new();
    let mut sk = BTreeMap::new();
    for (&k, &cnt) in &stats.by_objects {
        let s = stats.skeletal_by_objects[&k];
        if a.skeletal {
            println!("{k:>8}  {s:>12}");
        } else {
            println!("{k:>8}  {cnt:>12}  {s:>12}");
        }
        by.insert(k.to_string(), cnt.to_string());
        sk.insert(k.to_string(), s.to_string());
    }
    if a.skeletal {
        println!("{:>8}  {:>12}", "total", stats.skeletal_total());
    } else {
        println!(
            "{:>8}  {:>12}  {:>12}",
            "total",
            stats.total(),
            stats.skeletal_total()
        );
    }
    println!(
        "{} shapes, {} search nodes, {seconds:.2} s; every category re-checked by the core{}",
        stats.shapes,
        stats.nodes,
        match report.verified {
            Some(v) => format!(
                "; verified: {} distinct canonical forms, the {} distinct skeletons are all among the skeletal categories with <= {} arrows",
                v.distinct_forms,
                v.distinct_skeletons,
                a.arrows
            ),
            None => String::new(),
        }
    );
    if let Some(p) = &a.emit {
        println!("written to {}", p.display());
    }
    if a.json {
        let j = serde_json::json!({
            "arrows": a.arrows,
            "objects": a.objects,
            "skeletal_only": a.skeletal,
            "skeletal_count": stats.skeletal_total().to_string(),
            "skeletal_by_objects": sk,
            "verified": a.verify,
            "seconds": seconds,
            "count": stats.total().to_string(),
            "by_objects": by,
        });
        println!("{j}");
    }
    Ok(super::EXIT_HOLDS)
}
