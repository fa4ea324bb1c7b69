//! What `catcheck robot` checks, taken from a theory file: a composite entry with a `robot`
//! part (and optionally a `target` part), or, in a file with no composite, exactly two
//! categories of mobility and one functor between them (the first as the composite, the second
//! as the robot, the functor as `P_robot`).
//!
//! [`check_robot`] picks the scene and checks Definitions 9-14 on it ([`robot_report`]); the
//! answer is a typed value whose `serde::Serialize` form is the JSON of `catcheck robot --json`.

use super::definitions::{robot_report, Options, Verdict};
use super::theory::{BlockModelEntry, CompositeEntry, SystemEntry};
use super::MobError;
use crate::check::plural;
use crate::core::thin::Preorder;
use crate::core::thin_functor::MonotoneMap;
use crate::core::universal::check_galois;
use crate::core::ObjId;
use crate::theory::{Body, Entry, FunctorMap, Theory};
use serde::Serialize;

/// The categories and functors Definitions 9-14 are checked on.
#[derive(Debug, Clone)]
pub struct Scene<'a> {
    /// How it was named (`file#entry`, or `file`).
    pub label: String,
    /// `Mob(composite)`.
    pub c: &'a Preorder,
    /// `Mob(robot)`.
    pub r: &'a Preorder,
    /// `P_robot`.
    pub pr: &'a MonotoneMap,
    /// `Mob(target)` and `P_target`, when there is a target part.
    pub target: Option<(&'a Preorder, &'a MonotoneMap)>,
    /// One line on the sizes.
    pub summary: String,
}

/// The answer of `catcheck robot`.
#[derive(Debug, Clone, Serialize)]
pub struct RobotAnswer {
    /// The scene's label.
    pub scene: String,
    /// The scene's summary line.
    pub summary: String,
    /// One verdict per definition, 9 to 14.
    pub definitions: Vec<Verdict>,
    /// The definition whose verdict is the answer (14 with a target part, else 11).
    pub verdict_def: u8,
    /// That verdict.
    pub holds: Option<bool>,
    /// Whether `P_robot` has a left and a right adjoint, and whether each is a section (beside
    /// Definition 9; not part of the verdict).
    pub adjoints: Adjoints,
}

/// The left and right adjoints of `P_robot` ([`best_sections`]).
#[derive(Debug, Clone, Serialize)]
pub struct Adjoints {
    /// `H ⊣ P_robot`: `H ρ` is the least composite state `x` with `ρ ≤ P_robot x`.
    pub left: AdjointReport,
    /// `P_robot ⊣ G`: `G ρ` is the greatest composite state `x` with `P_robot x ≤ ρ`.
    pub right: AdjointReport,
}

/// One adjoint of `P_robot`: whether it exists, and whether it is a section
/// (`P_robot ∘ G ≅ Id`: `P_robot(G ρ)` in the component of `ρ` for every robot state `ρ`).
#[derive(Debug, Clone, Serialize)]
pub struct AdjointReport {
    /// Whether it exists (`None`: the time limit stopped the search).
    pub exists: Option<bool>,
    /// Whether it is a section (`None` when there is no adjoint or it was not decided).
    pub section: Option<bool>,
    /// The answer in words: the first images, or where there is none, or where it stopped.
    pub detail: String,
    /// The adjoint as pairs `[ρ, G ρ]` (the first 1000 robot states), when it exists.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub adjoint: Option<super::definitions::MapPairs>,
}

/// The left and right adjoints of `P_robot: c → r` (Galois connections, re-checked by the
/// core), each checked for being a section, asking `deadline` as the search goes; `ex` images
/// are named in the words.
pub fn best_sections(
    c: &Preorder,
    r: &Preorder,
    pr: &MonotoneMap,
    deadline: Option<std::time::Instant>,
    ex: usize,
) -> Result<Adjoints, MobError> {
    use crate::universal::adjoint::{thin_adjoint_until, AdjointAnswer, Which};
    let stop = || deadline.is_some_and(|d| std::time::Instant::now() >= d);
    // The adjoint's image of ρ is a component of the composite; of its members, one over ρ
    // itself is taken when there is one, so that a section is one exactly where it can be
    // (`P_robot(G ρ) = ρ`, not only isomorphic). `over[(ρ, K)]`: the first composite state of
    // the component K over ρ.
    let mut over: hashbrown::HashMap<(u32, u32), ObjId> = hashbrown::HashMap::new();
    for x in c.objects() {
        over.entry((pr.objects[x.index()].raw(), c.component(x) as u32))
            .or_insert(x);
    }
    let one = |which: Which| -> Result<AdjointReport, MobError> {
        let (word, name, law) = match which {
            Which::Left => ("left", "H", "H ρ ≤ x ⟺ ρ ≤ P_robot x"),
            Which::Right => ("right", "G", "x ≤ G ρ ⟺ P_robot x ≤ ρ"),
        };
        let found = thin_adjoint_until(c, r, pr, which, &stop)
            .map_err(|e| MobError::rejected(format!("the {word} adjoint of P_robot"), e.0))?;
        Ok(match found {
            Err(at) => AdjointReport {
                exists: None,
                section: None,
                detail: format!("undecided: stopped by the time limit after {at}"),
                adjoint: None,
            },
            Ok(AdjointAnswer::NoAdjoint(why)) => AdjointReport {
                exists: Some(false),
                section: None,
                detail: format!(
                    "P_robot has no {word} adjoint: {}",
                    why.describe(c, r, which)
                        .replace("f p", "P_robot x")
                        .replace("{p :", "{x :")
                ),
                adjoint: None,
            },
            Ok(AdjointAnswer::Exists(g)) => {
                let g = MonotoneMap {
                    objects: r
                        .objects()
                        .map(|y| {
                            let x = g.objects[y.index()];
                            over.get(&(y.raw(), c.component(x) as u32))
                                .copied()
                                .unwrap_or(x)
                        })
                        .collect(),
                };
                // The members chosen are isomorphic to those found: the kernel checks again.
                let again = match which {
                    Which::Right => {
                        check_galois(c, r, pr, &g).map_err(|v| v.describe(c, r, pr, &g))
                    }
                    Which::Left => check_galois(r, c, &g, pr).map_err(|v| v.describe(r, c, &g, pr)),
                };
                again
                    .map_err(|v| MobError::rejected(format!("the {word} adjoint of P_robot"), v))?;
                let exact = r
                    .objects()
                    .all(|y| pr.objects[g.objects[y.index()].index()] == y);
                let off = r
                    .objects()
                    .find(|&y| !r.iso(pr.objects[g.objects[y.index()].index()], y));
                let images: Vec<String> = r
                    .objects()
                    .take(ex)
                    .map(|y| {
                        format!(
                            "{} ↦ {}",
                            r.object_name(y),
                            c.object_name(g.objects[y.index()])
                        )
                    })
                    .collect();
                let more = if r.n_objects() > ex {
                    format!(", ... ({} more)", r.n_objects() - ex)
                } else {
                    String::new()
                };
                let section = match off {
                    None if exact => format!("a section (P_robot∘{name} = Id)"),
                    None => format!("a section up to isomorphism (P_robot∘{name} ≅ Id)"),
                    Some(y) => {
                        let x = g.objects[y.index()];
                        format!(
                            "not a section: P_robot({name}({})) = P_robot({}) = {} is not isomorphic to {}",
                            r.object_name(y),
                            c.object_name(x),
                            r.object_name(pr.objects[x.index()]),
                            r.object_name(y)
                        )
                    }
                };
                AdjointReport {
                    exists: Some(true),
                    section: Some(off.is_none()),
                    detail: format!(
                        "P_robot has a {word} adjoint {name} (re-checked by the core: {law}), {section}; {}{more}",
                        images.join(", ")
                    ),
                    adjoint: Some(
                        r.objects()
                            .take(1000)
                            .map(|y| {
                                (
                                    r.object_name(y).into_owned(),
                                    c.object_name(g.objects[y.index()]).into_owned(),
                                )
                            })
                            .collect(),
                    ),
                }
            }
        })
    };
    Ok(Adjoints {
        left: one(Which::Left)?,
        right: one(Which::Right)?,
    })
}

/// The thin category an entry denotes, if it is a category of mobility (a thin category, a
/// transition system, a composite or a block model).
pub fn mob_of(e: &Entry) -> Option<&Preorder> {
    if let Body::Thin(p) = &e.body {
        return Some(p);
    }
    if let Some(t) = e.extension::<SystemEntry>() {
        return Some(&t.mob.preorder);
    }
    if let Some(c) = e.extension::<CompositeEntry>() {
        return Some(&c.composite.mob.preorder);
    }
    e.extension::<BlockModelEntry>().map(|b| &b.mob.preorder)
}

/// `1 strongly connected component`, `2 strongly connected components`.
fn n_comps(p: &Preorder) -> String {
    plural(p.n_components(), "strongly connected component")
}

fn from_composite<'a>(file: &str, e: &'a Entry) -> Result<Scene<'a>, MobError> {
    let label = format!("{file}#{}", e.name);
    let Some(ce) = e.extension::<CompositeEntry>() else {
        return Err(MobError::input(
            label,
            format!("a {} entry, not a composite", e.kind()),
        ));
    };
    let comp = &ce.composite;
    let parts: Vec<&str> = comp.parts.iter().map(|p| p.name.as_str()).collect();
    let robot = comp.part("robot").ok_or_else(|| {
        MobError::input(
            &label,
            format!(
                "the composite has no part named \"robot\" (parts: {})",
                parts.join(", ")
            ),
        )
    })?;
    let pr = robot
        .projection
        .as_ref()
        .map_err(|m| MobError::input(&label, m.to_string()))?;
    let target = match comp.part("target") {
        None => None,
        Some(t) => Some((
            &t.mob,
            t.projection
                .as_ref()
                .map_err(|m| MobError::input(&label, m.to_string()))?,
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
        label,
        c,
        r: &robot.mob,
        pr,
        target,
        summary,
    })
}

/// The scene of a theory file read from `file`: the entry `name`, which must be a composite,
/// or (without a name) the file's only composite, or its two categories of mobility and the
/// functor between them.
pub fn pick<'a>(file: &str, name: Option<&str>, t: &'a Theory) -> Result<Scene<'a>, MobError> {
    if let Some(n) = name {
        let e = t
            .get(n)
            .ok_or_else(|| MobError::input(file, format!("no entry named {n:?}")))?;
        return from_composite(file, e);
    }
    let comps: Vec<&Entry> = t
        .entries
        .iter()
        .filter(|e| e.extension::<CompositeEntry>().is_some())
        .collect();
    match comps.as_slice() {
        [one] => return from_composite(file, one),
        [] => {}
        many => {
            return Err(MobError::input(
                file,
                format!(
                    "the file holds {} composites; name one as {file}#NAME ({})",
                    many.len(),
                    many.iter()
                        .map(|e| e.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            ))
        }
    }
    // No composite: two categories and a functor from one to the other.
    let cats: Vec<(&Entry, &Preorder)> = t
        .entries
        .iter()
        .filter_map(|e| mob_of(e).map(|p| (e, p)))
        .collect();
    let funs: Vec<(&Entry, &MonotoneMap, &str, &str)> = t
        .entries
        .iter()
        .filter_map(|e| match &e.body {
            Body::Functor(f) => match &f.map {
                FunctorMap::Thin(m) => Some((e, m, f.source.as_str(), f.target.as_str())),
                FunctorMap::Explicit(_) => None,
            },
            _ => None,
        })
        .collect();
    if let ([a, b], [(fe, m, s, d)]) = (cats.as_slice(), funs.as_slice()) {
        let ((src, c), (dst, r)) = if a.0.name == *s && b.0.name == *d {
            (a, b)
        } else if b.0.name == *s && a.0.name == *d {
            (b, a)
        } else {
            return Err(MobError::input(
                file,
                format!(
                    "the functor {} does not go between the file's two categories",
                    fe.name
                ),
            ));
        };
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
    Err(MobError::input(
        file,
        format!(
            "catcheck robot needs a composite entry (with a \"robot\" part), or exactly two categories of mobility and one functor between them; found {} composites, {} categories, {} thin functors",
            comps.len(),
            cats.len(),
            funs.len()
        ),
    ))
}

/// `catcheck robot`: picks the scene of `t` (read from `file`; `name` as for [`pick`]) and
/// checks Definitions 9-14 on it.
pub fn check_robot(
    t: &Theory,
    file: &str,
    name: Option<&str>,
    opts: &Options,
) -> Result<RobotAnswer, MobError> {
    let scene = pick(file, name, t)?;
    let rep =
        robot_report(scene.c, scene.r, scene.pr, scene.target, opts).map_err(|e| match e {
            MobError::NotAFunctor { .. } => MobError::input(&scene.label, e.to_string()),
            other => other,
        })?;
    let verdict_def = if rep.has_target { 14 } else { 11 };
    let holds = rep.get(verdict_def).and_then(|v| v.holds);
    let adjoints = best_sections(
        scene.c,
        scene.r,
        scene.pr,
        opts.budget.deadline,
        opts.examples,
    )?;
    Ok(RobotAnswer {
        scene: scene.label,
        summary: scene.summary,
        definitions: rep.verdicts,
        verdict_def,
        holds,
        adjoints,
    })
}
