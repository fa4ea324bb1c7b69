//! `catcheck enumerate`: every category with n arrows, once up to isomorphism, with counts per
//! object number. Every generated category is re-checked by the core's axiom check before it is
//! counted or written; `--verify` also checks with canonical forms that no two are isomorphic and
//! that the skeleton of each is among the skeletal categories with at most n arrows.

use super::args::EnumerateArgs;
use super::CliError;
use catcheck::canon::{canonical_form_unchecked, DEFAULT_MAX_NODES};
use catcheck::core::axioms::{check_category, AssocMethod};
use catcheck::enumerate::{enumerate_with_progress, skeleton, Options, MAX_ARROWS};
use hashbrown::HashSet;
use std::collections::BTreeMap;
use std::io::{IsTerminal, Write};

fn cert_bytes(c: &catcheck::core::explicit::FiniteCategory) -> Result<Vec<u8>, CliError> {
    let cf = canonical_form_unchecked(c, DEFAULT_MAX_NODES).map_err(|e| {
        CliError(format!(
            "bug: canonical form failed on a generated category: {e}"
        ))
    })?;
    Ok(cf.certificate.iter().map(|&x| x as u8).collect())
}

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
    let opts = Options {
        arrows: a.arrows,
        objects: a.objects,
        skeletal: a.skeletal,
    };
    let start = std::time::Instant::now();
    let tty = std::io::stderr().is_terminal();
    let mut error: Option<CliError> = None;
    let mut certs: HashSet<Vec<u8>> = HashSet::new();
    let mut skeleton_certs: HashSet<Vec<u8>> = HashSet::new();
    let stats = enumerate_with_progress(
        &opts,
        &mut |found| {
            if error.is_some() {
                return;
            }
            let c = found.category();
            let rep = check_category(&c, AssocMethod::Reference, 1);
            if let Some(v) = rep.violations.first() {
                error = Some(CliError(format!(
                    "bug: the enumerator produced a table that is not a category ({}): {}",
                    v.describe(&c),
                    catcheck::theory::table::to_line(&c)
                )));
                return;
            }
            if a.verify {
                match cert_bytes(&c) {
                    Ok(k) => {
                        if !certs.insert(k) {
                            error = Some(CliError(format!(
                                "bug: two generated categories have the same canonical form: {}",
                                catcheck::theory::table::to_line(&c)
                            )));
                            return;
                        }
                    }
                    Err(e) => {
                        error = Some(e);
                        return;
                    }
                }
                match cert_bytes(&skeleton(&c)) {
                    Ok(k) => {
                        skeleton_certs.insert(k);
                    }
                    Err(e) => {
                        error = Some(e);
                        return;
                    }
                }
            }
            if let Some(w) = emit.as_mut() {
                if let Err(e) = writeln!(w, "{}", catcheck::theory::table::to_line(&c)) {
                    error = Some(CliError(format!("--emit: cannot write: {e}")));
                }
            }
        },
        &mut |k, i, total| {
            if tty {
                eprint!("\r{k} objects: shape {i}/{total}   ");
                if i == total {
                    eprintln!();
                }
            }
        },
    );
    if let Some(e) = error {
        return Err(e);
    }
    if let Some(mut w) = emit {
        w.flush()
            .map_err(|e| CliError(format!("--emit: cannot write: {e}")))?;
    }
    let seconds = start.elapsed().as_secs_f64();
    // Skeleton check: every skeleton must be among the skeletal categories with <= n arrows.
    let mut skeleton_checked = None;
    if a.verify {
        let mut skeletal: HashSet<Vec<u8>> = HashSet::new();
        let mut error = None;
        for m in 0..=a.arrows {
            let o = Options {
                arrows: m,
                objects: None,
                skeletal: true,
            };
            enumerate_with_progress(
                &o,
                &mut |f| {
                    if error.is_none() {
                        match cert_bytes(&f.category()) {
                            Ok(k) => {
                                skeletal.insert(k);
                            }
                            Err(e) => error = Some(e),
                        }
                    }
                },
                &mut |_, _, _| {},
            );
        }
        if let Some(e) = error {
            return Err(e);
        }
        let missing = skeleton_certs
            .iter()
            .filter(|k| !skeletal.contains(*k))
            .count();
        if missing > 0 {
            return Err(CliError(format!(
                "bug: {missing} skeletons of generated categories are not among the skeletal categories generated"
            )));
        }
        skeleton_checked = Some(skeleton_certs.len());
    }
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
        match skeleton_checked {
            Some(s) => format!(
                "; verified: {} distinct canonical forms, the {s} distinct skeletons are all among the skeletal categories with <= {} arrows",
                certs.len(),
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
