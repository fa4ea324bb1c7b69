//! `catcheck robot`: Definitions 9-14 for a composite of a theory file.

use super::args::RobotArgs;
use super::{CliError, EXIT_FAILS, EXIT_HOLDS, EXIT_UNDECIDED};
use catcheck::core::thin::Preorder;
use catcheck::core::thin_functor::MonotoneMap;
use catcheck::mob::definitions::{plural, robot_report, Options};
use catcheck::mob::thin_iso::Budget;
use catcheck::mob::{self};
use catcheck::theory::{load_file, spec::split_entry, Body, Entry, FunctorMap, Theory};
use serde_json::json;
use std::path::Path;

fn thin(e: &Entry) -> Option<&Preorder> {
    match &e.body {
        Body::Thin(p) => Some(p),
        Body::TransitionSystem(t) => Some(&t.mob.preorder),
        Body::Composite(c) => Some(&c.composite.mob.preorder),
        Body::BlockModel(b) => Some(&b.mob.preorder),
        _ => None,
    }
}

fn n_comps(p: &Preorder) -> String {
    match p.n_components() {
        1 => "1 strongly connected component".into(),
        k => format!("{k} strongly connected components"),
    }
}

struct Scene<'a> {
    label: String,
    c: &'a Preorder,
    r: &'a Preorder,
    pr: &'a MonotoneMap,
    target: Option<(&'a Preorder, &'a MonotoneMap)>,
    summary: String,
}

fn from_composite<'a>(file: &str, e: &'a Entry) -> Result<Scene<'a>, CliError> {
    let Body::Composite(ce) = &e.body else {
        return Err(CliError(format!(
            "{file}#{}: a {} entry, not a composite",
            e.name,
            e.kind()
        )));
    };
    let comp = &ce.composite;
    let parts: Vec<&str> = comp.parts.iter().map(|p| p.name.as_str()).collect();
    let robot = comp.part("robot").ok_or_else(|| {
        CliError(format!(
            "{file}#{}: the composite has no part named \"robot\" (parts: {})",
            e.name,
            parts.join(", ")
        ))
    })?;
    let pr = robot
        .projection
        .as_ref()
        .map_err(|m| CliError(format!("{file}#{}: {m}", e.name)))?;
    let target = match comp.part("target") {
        None => None,
        Some(t) => Some((
            &t.mob,
            t.projection
                .as_ref()
                .map_err(|m| CliError(format!("{file}#{}: {m}", e.name)))?,
        )),
    };
    let c = &comp.mob.preorder;
    let summary = format!(
        "composite {}: {} reachable ({}); robot: {} ({}){}",
        e.name,
        plural(c.n_objects(), "state"),
        n_comps(c),
        plural(robot.mob.n_objects(), "state"),
        n_comps(&robot.mob),
        match target {
            Some((t, _)) => format!(
                "; target: {} ({})",
                plural(t.n_objects(), "state"),
                n_comps(t)
            ),
            None => "; no target part".into(),
        }
    );
    Ok(Scene {
        label: format!("{file}#{}", e.name),
        c,
        r: &robot.mob,
        pr,
        target,
        summary,
    })
}

fn pick<'a>(file: &str, name: Option<&str>, t: &'a Theory) -> Result<Scene<'a>, CliError> {
    if let Some(n) = name {
        let e = t
            .get(n)
            .ok_or_else(|| CliError(format!("{file}: no entry named {n:?}")))?;
        return from_composite(file, e);
    }
    let comps: Vec<&Entry> = t
        .entries
        .iter()
        .filter(|e| matches!(e.body, Body::Composite(_)))
        .collect();
    match comps.as_slice() {
        [one] => return from_composite(file, one),
        [] => {}
        many => {
            return Err(CliError(format!(
                "{file}: the file holds {} composites; name one as {file}#NAME ({})",
                many.len(),
                many.iter()
                    .map(|e| e.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            )))
        }
    }
    // No composite: two categories and a functor from one to the other.
    let cats: Vec<&Entry> = t.entries.iter().filter(|e| thin(e).is_some()).collect();
    let funs: Vec<(&Entry, &MonotoneMap, &str, &str)> = t
        .entries
        .iter()
        .filter_map(|e| match &e.body {
            Body::Functor(f) => match &f.map {
                FunctorMap::Thin(m) => Some((e, m, f.source.as_str(), f.target.as_str())),
                _ => None,
            },
            _ => None,
        })
        .collect();
    if let ([a, b], [(fe, m, s, d)]) = (cats.as_slice(), funs.as_slice()) {
        let (src, dst) = if a.name == *s && b.name == *d {
            (a, b)
        } else if b.name == *s && a.name == *d {
            (b, a)
        } else {
            return Err(CliError(format!(
                "{file}: the functor {} does not go between the file's two categories",
                fe.name
            )));
        };
        let (c, r) = (thin(src).expect("thin"), thin(dst).expect("thin"));
        return Ok(Scene {
            label: file.to_string(),
            c,
            r,
            pr: m,
            target: None,
            summary: format!(
                "{} as the composite ({} states, {}), {} as the robot ({} states, {}), {} as P_robot; no target part",
                src.name,
                c.n_objects(),
                n_comps(c),
                dst.name,
                r.n_objects(),
                n_comps(r),
                fe.name
            ),
        });
    }
    Err(CliError(format!(
        "{file}: catcheck robot needs a composite entry (with a \"robot\" part), or exactly two categories of mobility and one functor between them; found {} composites, {} categories, {} thin functors",
        comps.len(),
        cats.len(),
        funs.len()
    )))
}

/// Runs `catcheck robot`.
pub fn run(a: RobotArgs) -> Result<i32, CliError> {
    mob::set_max_states(a.max_states);
    let (file, name) = split_entry(&a.file);
    let theory = load_file(Path::new(file))?;
    let scene = pick(file, name, &theory)?;
    let opts = Options {
        max_section_nodes: a.max_section_nodes,
        budget: Budget {
            max_nodes: Some(a.max_nodes),
            deadline: match a.timeout {
                None => None,
                Some(t) if t.is_finite() && (0.0..1e9).contains(&t) => {
                    Some(std::time::Instant::now() + std::time::Duration::from_secs_f64(t))
                }
                Some(t) => {
                    return Err(CliError(format!(
                        "--timeout: expected a number of seconds between 0 and 1e9, found {t}"
                    )))
                }
            },
        },
        examples: a.examples,
        critical_through_projection: a.critical == super::args::CriticalArg::ThroughProjection,
    };
    let rep = robot_report(scene.c, scene.r, scene.pr, scene.target, &opts).map_err(|e| {
        if e.starts_with("bug:") {
            CliError(e)
        } else {
            CliError(format!("{}: {e}", scene.label))
        }
    })?;
    let head = if rep.has_target { 14 } else { 11 };
    let holds = rep.get(head).and_then(|v| v.holds);
    if a.json {
        let defs: Vec<_> = rep.verdicts.iter().map(|v| v.json.clone()).collect();
        println!(
            "{}",
            json!({"scene": scene.label, "summary": scene.summary, "definitions": defs,
                   "verdict_def": head, "holds": holds})
        );
    } else {
        println!("{}", scene.summary);
        for v in &rep.verdicts {
            println!("Def. {:<2} {}: {}", v.def, v.name, v.detail);
        }
    }
    Ok(match holds {
        Some(true) => EXIT_HOLDS,
        Some(false) => EXIT_FAILS,
        None => EXIT_UNDECIDED,
    })
}
