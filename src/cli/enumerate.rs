//! `catcheck enumerate`: every category with n arrows, once up to isomorphism, with counts per
//! object number. The library hands out every generated category checked by the kernel's axiom
//! check; `--verify` also checks with canonical forms that no two are isomorphic and that the
//! skeleton of each is among the skeletal categories of its own size
//! ([`catcheck::enumerate::census`]).

use super::args::{EnumerateArgs, EnumerateCommand, MergeArgs};
use super::load::Undecided;
use super::CliError;
use catcheck::enumerate::split::{
    census_split_within, merge_within, Part, PartFileError, PartSummary,
};
use catcheck::enumerate::{labelled, Census, EnumerateError, Options, MAX_ARROWS};
use catcheck::search::Budget;
use std::io::Write;

/// Runs `catcheck enumerate`.
pub fn run(a: EnumerateArgs) -> Result<i32, CliError> {
    if let Some(EnumerateCommand::Merge(m)) = a.command {
        return run_merge(m);
    }
    let arrows = a
        .arrows
        .expect("clap requires --arrows without a subcommand");
    // The clock starts here: the shapes, the plan, the search and the verification all count.
    let budget = a.budget.budget()?;
    let part = a.part.unwrap_or(Part::WHOLE);
    let threads = threads_of(&a, arrows, part)?;
    if a.labelled_check {
        return labelled_check(&a, arrows, &budget);
    }
    census(&a, arrows, part, threads, &budget)
}

/// The number of threads, after the checks of the flags against one another.
fn threads_of(a: &EnumerateArgs, arrows: usize, part: Part) -> Result<usize, CliError> {
    if a.verify && part.modulus() > 1 {
        return Err(CliError(
            "--verify checks a whole cell; it cannot be combined with --part".to_string(),
        ));
    }
    let threads = match a.threads {
        Some(0) => return Err(CliError("--threads 0: at least one thread".to_string())),
        Some(t) => t,
        None => std::thread::available_parallelism().map_or(1, |t| t.get()),
    };
    if arrows > MAX_ARROWS {
        return Err(CliError(format!(
            "--arrows {arrows}: at most {MAX_ARROWS} arrows are supported (the counts grow too fast beyond)"
        )));
    }
    if let Some(k) = a.objects {
        if k > arrows {
            return Err(CliError(format!(
                "--objects {k}: a category with {arrows} arrows has at most {arrows} objects"
            )));
        }
    }
    Ok(threads)
}

/// The census of `--arrows N`: counted (written with `--emit`), then printed.
fn census(
    a: &EnumerateArgs,
    arrows: usize,
    part: Part,
    threads: usize,
    budget: &Budget,
) -> Result<i32, CliError> {
    let mut emit = match &a.emit {
        // Whole or absent: a temporary renamed over the file at the end (written directly
        // when the file is a device or FIFO, `--emit /dev/stdout`).
        Some(p) => Some(catcheck::output_path::Output::of(p).create().map_err(|e| {
            CliError(format!(
                "--emit {}: cannot create the file: {e}",
                p.display()
            ))
        })?),
        None => None,
    };
    let options = Options {
        arrows,
        objects: a.objects,
        skeletal: a.skeletal,
    };
    let run = Census {
        options: options.clone(),
        verify: a.verify,
    };
    let mut write = |c: &catcheck::core::Category| match emit.as_mut() {
        Some(w) => writeln!(w, "{}", catcheck::theory::table::to_line(c)),
        None => Ok(()),
    };
    let visit: Option<catcheck::enumerate::split::Visit<'_>> = if a.emit.is_some() {
        Some(&mut write)
    } else {
        None
    };
    let bar = catcheck::progress::Bar::spinner("catcheck enumerate", "planning", a.json);
    let mut counting = false;
    let report = census_split_within(
        &run,
        part,
        threads,
        visit,
        &mut |p| {
            if !counting {
                // The plan is made: from a spinner to a bar over the units of the part.
                bar.stage("", p.units, "units");
                counting = true;
            }
            bar.set_total(p.units);
            bar.set_position(p.units_done);
            bar.set_message(format!(
                "{} object{}, shape {}/{}, {} categories",
                p.objects,
                if p.objects == 1 { "" } else { "s" },
                p.shapes_done,
                p.shapes,
                p.found
            ));
        },
        budget,
    );
    drop(bar);
    let report = match report {
        Ok(r) => r,
        Err(e) => return census_error(a, &options, part, e, budget),
    };
    if let Some(w) = emit {
        match w.commit() {
            Ok(()) => {}
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {
                return Ok(super::EXIT_CLOSED_STDOUT);
            }
            Err(e) => return Err(emit_error(a, e)),
        }
    }
    print_census(a, arrows, part, &options, &report)
}

/// The answer of a census that did not go through: undecided (a limit ran out, or a group or
/// table too large to try), a closed pipe, or an error.
fn census_error(
    a: &EnumerateArgs,
    options: &Options,
    part: Part,
    e: EnumerateError,
    budget: &Budget,
) -> Result<i32, CliError> {
    match e {
        e @ (EnumerateError::GroupTooLarge { .. } | EnumerateError::TablesTooLarge { .. }) => {
            undecided(options, part, &e.to_string(), None, a.json)
        }
        EnumerateError::OutOfBudget {
            phase,
            nodes,
            units_done,
            units,
            found,
        } => {
            let why = format!("{} ran out while {phase}", limit_words(a, budget));
            let far = Far {
                nodes,
                units_done,
                units,
                found,
            };
            undecided(options, part, &why, Some(far), a.json)
        }
        e if e.is_internal() => Err(CliError(e.to_string())),
        // `--emit /dev/stdout | head`: a closed pipe, exit status 141 as for standard output.
        EnumerateError::Visit(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {
            Ok(super::EXIT_CLOSED_STDOUT)
        }
        EnumerateError::Visit(e) => Err(emit_error(a, e)),
        e => Err(CliError(format!(
            "--emit {}: cannot write: {e}",
            a.emit
                .as_ref()
                .map_or(String::new(), |p| p.display().to_string())
        ))),
    }
}

/// A failed write of `--emit FILE`, naming the file (`--emit -`: standard output).
fn emit_error(a: &EnumerateArgs, error: std::io::Error) -> CliError {
    match &a.emit {
        Some(p) if p.as_os_str() == "-" => CliError::from(catcheck::status::OutputError {
            stream: "standard output",
            error,
        }),
        Some(p) => CliError(format!("--emit {}: cannot write: {error}", p.display())),
        None => CliError(format!("--emit: cannot write: {error}")),
    }
}

/// The summary of a census (`--json`: its document).
fn print_census(
    a: &EnumerateArgs,
    arrows: usize,
    part: Part,
    options: &Options,
    report: &catcheck::enumerate::split::SplitReport,
) -> Result<i32, CliError> {
    let summary = PartSummary::of(options, report);
    let verified = report.report.verified.map(|v| {
        format!(
            "; verified: {} distinct canonical forms, the {} distinct skeletons are all among the skeletal categories with <= {} arrows",
            v.distinct_forms, v.distinct_skeletons, arrows
        )
    });
    let mut tail = Vec::new();
    if part.modulus() > 1 {
        tail.push(format!(
            "part {part}: {} of the {} units (split depth {}); shape-list digest {}",
            report.units_in_part,
            report.split.units,
            report.split.depth,
            report.split.digest_hex()
        ));
    }
    if let Some(p) = &a.emit {
        tail.push(format!("written to {}", p.display()));
    }
    print_summary(
        &summary,
        &verified.unwrap_or_default(),
        &tail,
        a.json.then_some("enumerate"),
        a.verify,
    )?;
    Ok(super::EXIT_HOLDS)
}

/// Runs `catcheck enumerate merge`.
fn run_merge(m: MergeArgs) -> Result<i32, CliError> {
    // The clock starts before the first part is read; the reading, the parsing and the checks
    // look at it.
    let budget = super::watch::observed(m.time.budget()?);
    let read = budget.read_limits();
    let stopped = |what: String, phase: &str| -> Result<i32, CliError> {
        let reason = format!(
            "the time limit (--timeout {} s) ran out while {what}",
            m.time.timeout
        );
        Undecided::new("enumerate merge", reason)
            .fields(serde_json::json!({ "phase": phase }))
            .exit(m.json)
    };
    let mut parts = Vec::new();
    for (i, f) in m.files.iter().enumerate() {
        let name = catcheck::theory::input_name(f);
        // Any failure after the deadline may be the deadline's doing: undecided, not an error.
        let reading = |parts: usize| {
            stopped(
                format!("reading {name}, after {parts} of {} parts", m.files.len()),
                "reading",
            )
        };
        if read.expired() {
            return reading(i);
        }
        let text = match catcheck::theory::read_text_with(f, &read) {
            Ok(t) => t,
            Err(_) if read.expired() => return reading(i),
            Err(e) => return Err(CliError(format!("merge: {name}: {}", e.message))),
        };
        let p = match PartSummary::read(&text, &read) {
            Ok(p) => p,
            Err(_) if read.expired() => return reading(i),
            Err(PartFileError::Stopped) => return reading(i),
            Err(e) => return Err(CliError(format!("merge: {name}: {e}"))),
        };
        drop(text);
        parts.push((name, p));
    }
    let merged = match merge_within(&parts, &budget) {
        Ok(w) => w,
        Err(_) if budget.expired() => {
            return stopped(
                "listing the shapes of the cell to check the parts against".to_string(),
                "checking",
            )
        }
        Err(e) => return Err(e.into()),
    };
    let whole = &merged.summary;
    if m.json {
        print_json_summary(whole, "enumerate merge", false, Some(merged.checked))?;
        return Ok(super::EXIT_HOLDS);
    }
    let tail = vec![format!(
        "merged {} parts; shape-list digest {}",
        parts.len(),
        whole.split.digest_hex()
    )];
    print_table(whole, MERGE_TRUST, &tail)?;
    outln!("the merge checked the parts' consistency:")?;
    for c in merged.checked {
        outln!("  - {c}")?;
    }
    Ok(super::EXIT_HOLDS)
}

/// What the summary line says of the categories of a merge: the merge re-checks none.
const MERGE_TRUST: &str =
    "each part says its categories were re-checked by the core; the merge re-checked no category";

/// Prints the table of counts, then `tail`; with `json` (the command's name), only the JSON
/// document.
fn print_summary(
    s: &PartSummary,
    verified: &str,
    tail: &[String],
    json: Option<&str>,
    verify: bool,
) -> Result<(), CliError> {
    if let Some(command) = json {
        return print_json_summary(s, command, verify, None);
    }
    print_table(
        s,
        &format!("every category re-checked by the core{verified}"),
        tail,
    )
}

/// The JSON document of a summary: [`PartSummary::to_json`], `verified`, and for a merge
/// `merge_checked` (what the merge checked).
fn print_json_summary(
    s: &PartSummary,
    command: &str,
    verify: bool,
    merge_checked: Option<&[&str]>,
) -> Result<(), CliError> {
    // Exactly one JSON document on standard output: no table before it.
    let mut j = s.to_json();
    j.insert("verified".to_string(), serde_json::Value::Bool(verify));
    // The JSON contract (GUIDE.md, "JSON output"): `arrows` is a decimal string and `nodes`
    // an integer in every document (`merge` reads either form of a part).
    j.insert("arrows".to_string(), s.options.arrows.to_string().into());
    j.insert("nodes".to_string(), s.stats.nodes.into());
    if let Some(c) = merge_checked {
        j.insert("merge_checked".to_string(), c.into());
    }
    super::print_json(command, &j)
}

/// The table of counts, the line of shapes, nodes and seconds ending with `trust` (what was
/// re-checked), then `tail`.
fn print_table(s: &PartSummary, trust: &str, tail: &[String]) -> Result<(), CliError> {
    let o = &s.options;
    let stats = &s.stats;
    let what = if o.skeletal {
        "skeletal categories"
    } else {
        "categories"
    };
    let obj = o
        .objects
        .map(|k| format!(" and {k} objects"))
        .unwrap_or_default();
    outln!("{what} with {} arrows{obj}, up to isomorphism", o.arrows)?;
    if o.skeletal {
        outln!("{:>8}  {:>12}", "objects", "skeletal")?;
    } else {
        outln!("{:>8}  {:>12}  {:>12}", "objects", "categories", "skeletal")?;
    }
    for (&k, &cnt) in &stats.by_objects {
        let sk = stats.skeletal_by_objects.get(&k).copied().unwrap_or(0);
        if o.skeletal {
            outln!("{k:>8}  {sk:>12}")?;
        } else {
            outln!("{k:>8}  {cnt:>12}  {sk:>12}")?;
        }
    }
    if o.skeletal {
        outln!("{:>8}  {:>12}", "total", stats.skeletal_total())?;
    } else {
        outln!(
            "{:>8}  {:>12}  {:>12}",
            "total",
            stats.total(),
            stats.skeletal_total()
        )?;
    }
    outln!(
        "{} shapes, {} search nodes, {:.2} s; {trust}",
        stats.shapes,
        stats.nodes,
        s.seconds
    )?;
    for t in tail {
        outln!("{t}")?;
    }
    Ok(())
}

/// `--labelled-check`: the labelled count against the orbit sum, per object number
/// ([`catcheck::enumerate::labelled::check`]).
fn labelled_check(a: &EnumerateArgs, arrows: usize, budget: &Budget) -> Result<i32, CliError> {
    let start = std::time::Instant::now();
    let bar = catcheck::progress::Bar::spinner("catcheck enumerate", "labelled check", a.json);
    let r = labelled::check_within(
        arrows,
        a.objects,
        &mut |k, stage| {
            bar.set_message(format!("labelled check, {k} objects: {stage}"));
        },
        budget,
    );
    drop(bar);
    let r = match r {
        Ok(r) => r,
        Err(labelled::LabelledError::OutOfBudget {
            objects,
            stage,
            cells_done,
            nodes,
        }) => {
            let stage = match stage {
                "labelled" => "the labelled count",
                _ => "the orbit sum",
            };
            let reason = format!(
                "{} ran out in {stage} of the cell of {objects} objects, after {cells_done} whole cell{}",
                limit_words(a, budget),
                if cells_done == 1 { "" } else { "s" }
            );
            let fields = serde_json::json!({
                "arrows": arrows.to_string(),
                "objects": a.objects,
                "phase": stage,
                "nodes": nodes,
            });
            return Undecided::new("enumerate", reason)
                .fields(fields)
                .exit(a.json);
        }
        Err(e) => return Err(CliError(e.to_string())),
    };
    let seconds = start.elapsed().as_secs_f64();
    let code = if r.holds() {
        super::EXIT_HOLDS
    } else {
        super::EXIT_FAILS
    };
    if a.json {
        print_labelled_json(a, arrows, &r, seconds)?;
    } else {
        print_labelled_text(arrows, &r, seconds)?;
    }
    Ok(code)
}

/// The `--json` document of `--labelled-check`.
fn print_labelled_json(
    a: &EnumerateArgs,
    arrows: usize,
    r: &labelled::LabelledCheck,
    seconds: f64,
) -> Result<(), CliError> {
    let cells: Vec<serde_json::Value> = r
        .cells
        .iter()
        .map(|c| {
            serde_json::json!({
                "objects": c.objects,
                "classes": c.classes.to_string(),
                "labelled": c.labelled.to_string(),
                "orbit_sum": c.orbit_sum.to_string(),
                "holds": c.holds(),
            })
        })
        .collect();
    let j = serde_json::json!({
        "arrows": arrows.to_string(),
        "objects": a.objects,
        "labelled": r.labelled().to_string(),
        "orbit_sum": r.orbit_sum().to_string(),
        "holds": r.holds(),
        "cells": cells,
        "seconds": seconds,
    });
    super::print_json("enumerate", &j)
}

/// The table of `--labelled-check`.
fn print_labelled_text(
    arrows: usize,
    r: &labelled::LabelledCheck,
    seconds: f64,
) -> Result<(), CliError> {
    outln!(
        "labelled categories with {} arrows (arrow set 0..{}) against the sum of {}!/|Aut(C)| over the classes generated",
        arrows,
        arrows.saturating_sub(1),
        arrows
    )?;
    outln!(
        "{:>8}  {:>10}  {:>16}  {:>16}",
        "objects",
        "classes",
        "labelled",
        "orbit sum"
    )?;
    for c in &r.cells {
        outln!(
            "{:>8}  {:>10}  {:>16}  {:>16}{}",
            c.objects,
            c.classes,
            c.labelled,
            c.orbit_sum,
            if c.holds() { "" } else { "  MISMATCH" }
        )?;
    }
    outln!(
        "{:>8}  {:>10}  {:>16}  {:>16}",
        "total",
        r.cells.iter().map(|c| c.classes).sum::<u64>(),
        r.labelled(),
        r.orbit_sum()
    )?;
    outln!(
        "{}, {seconds:.2} s",
        if r.holds() {
            "holds: every cell agrees"
        } else {
            "FAILS: a cell disagrees"
        }
    )?;
    Ok(())
}

/// How far a census got when its budget ran out.
struct Far {
    nodes: u64,
    units_done: u64,
    units: u64,
    found: u64,
}

/// Which limit ran out, in words: the time limit once its deadline has passed, else the node
/// limit.
fn limit_words(a: &EnumerateArgs, budget: &Budget) -> String {
    let timed_out = budget
        .deadline
        .is_none_or(|d| std::time::Instant::now() >= d);
    match a.budget.max_nodes {
        Some(m) if !timed_out => format!("the node limit (--max-nodes {m})"),
        _ => format!("the time limit (--timeout {} s)", a.budget.time.timeout),
    }
}

/// Reports a cell that is too large to enumerate within the limits: "undecided", exit 3.
fn undecided(
    options: &Options,
    part: Part,
    reason: &str,
    far: Option<Far>,
    json: bool,
) -> Result<i32, CliError> {
    let mut fields = serde_json::json!({
        "arrows": options.arrows.to_string(),
        "objects": options.objects,
        "skeletal_only": options.skeletal,
        "part": {"res": part.res(), "mod": part.modulus()},
    });
    let mut answer = Undecided::new("enumerate", reason);
    if let Some(f) = &far {
        fields["nodes"] = f.nodes.into();
        fields["units_done"] = f.units_done.into();
        fields["units"] = f.units.into();
        fields["categories_counted"] = f.found.into();
        answer = answer.then(format!(
            "  so far: {} of {} work units, {} categories counted, {} search nodes",
            f.units_done, f.units, f.found, f.nodes
        ));
    }
    answer.fields(fields).exit(json)
}
