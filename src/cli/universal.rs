//! `catcheck limit`, `colimit`, the named limits (`product`, `coproduct`, `equalizer`,
//! `coequalizer`, `pullback`, `pushout`, `terminal`, `initial`), `adjoint` and `kan`. The work is in
//! `catcheck::universal`; every answer printed was re-checked by the kernel there.
//!
//! Argument syntax, the same for every command: a diagram is `FILE#D`, a functor entry
//! `D: J → C` of a theory file; the named limits take the category `FILE#C` (or `FILE` when it
//! holds one category) and then objects (`product`, `coproduct`) or arrows (`equalizer`,
//! `coequalizer`, `pullback`, `pushout`) of `C` by name; `terminal` and `initial` take the
//! category alone. Exit statuses: 0 it exists, 1 it does not (with the reason), 2 input error,
//! 3 undecided (the budget ran out).

use super::args::{AdjointArgs, KanArgs, LimitArgs, OneArgs, TwoArgs};
use super::load::{finish, load_in, load_theory, stop, Loaded, Stop};
use super::watch::Watch;
use super::{CliError, EXIT_FAILS, EXIT_HOLDS, EXIT_UNDECIDED};
use catcheck::core::functor::Functor;
use catcheck::core::thin::Preorder;
use catcheck::core::thin_functor::check_monotone;
use catcheck::core::{ArrowId, Category, CategoryRef, Checked, FiniteCategory, ObjId};
use catcheck::search::Budget;
use catcheck::theory::spec::split_entry;
use catcheck::theory::{Body, FunctorEntry, FunctorMap, Theory};
use catcheck::universal::adjoint::{thin_adjoint_until, AdjointAnswer, Which};
use catcheck::universal::comma::MAX_ARROWS;
use catcheck::universal::explicit::{explicit_limit, LimitAnswer};
use catcheck::universal::explicit_adjoint::{
    explicit_adjoint, ExplicitAdjoint, ExplicitAdjointAnswer,
};
use catcheck::universal::kan::{
    extension_word, kan_extension, thin_kan_extension, KanAnswer, ThinKanAnswer,
};
use catcheck::universal::thin::{thin_limit, ThinLimit};
use catcheck::universal::{shapes, Side};
use serde_json::{json, Map, Value};

/// Human output lists at most this many legs or object images.
const SHOW: usize = 20;

/// The named constructions of `C`.
#[derive(Debug, Clone, Copy)]
pub enum Named {
    /// `product C a b`.
    Product,
    /// `coproduct C a b`.
    Coproduct,
    /// `equalizer C f g`.
    Equalizer,
    /// `coequalizer C f g`.
    Coequalizer,
    /// `pullback C f g`.
    Pullback,
    /// `pushout C f g`.
    Pushout,
    /// `terminal C`.
    Terminal,
    /// `initial C`.
    Initial,
}

impl Named {
    fn command(self) -> &'static str {
        match self {
            Named::Product => "product",
            Named::Coproduct => "coproduct",
            Named::Equalizer => "equalizer",
            Named::Coequalizer => "coequalizer",
            Named::Pullback => "pullback",
            Named::Pushout => "pushout",
            Named::Terminal => "terminal",
            Named::Initial => "initial",
        }
    }

    fn side(self) -> Side {
        match self {
            Named::Product | Named::Equalizer | Named::Pullback | Named::Terminal => Side::Limit,
            _ => Side::Colimit,
        }
    }
}

/// Reads a theory file, on the clock of [`budget`].
fn load(file: &str, budget: &Budget) -> Result<Theory, Stop> {
    load_theory(file, budget)
}

/// The category `name` of `t`, checked by the kernel on the clock of `budget`.
fn category(
    t: &Theory,
    file: &str,
    name: Option<&str>,
    budget: &Budget,
) -> Result<(String, Checked), Stop> {
    let Loaded { label, category } = load_in(t, file, name, budget)?;
    Ok((label, category))
}

/// A diagram, ready for the library (one per run: its size does not matter).
#[allow(clippy::large_enum_variant)]
enum Diagram {
    Explicit {
        j: Category,
        c: Category,
        d: Functor,
    },
    Thin {
        c: Preorder,
        objects: Vec<ObjId>,
    },
}

/// The functor entry of `spec` (`FILE#F`): the theory, the file, the entry's name and its maps.
fn functor_entry(spec: &str, budget: &Budget) -> Result<(Theory, String, String), Stop> {
    let (file, name) = split_entry(spec);
    let Some(name) = name else {
        return Err(stop(format!("{spec}: name the functor entry as FILE#NAME")));
    };
    let t = load(file, budget)?;
    let e = t
        .get(name)
        .ok_or_else(|| CliError(format!("{file}: no entry named {name:?}")))?;
    if !matches!(e.body, Body::Functor(_)) {
        return Err(stop(format!(
            "{file}#{name}: the entry is a {}, not a functor",
            e.kind()
        )));
    }
    Ok((t, file.to_string(), name.to_string()))
}

fn diagram_of(spec: &str, budget: &Budget) -> Result<Diagram, Stop> {
    let (t, file, name) = functor_entry(spec, budget)?;
    let Some(Body::Functor(fe)) = t.get(&name).map(|e| &e.body) else {
        unreachable!("functor_entry returns functor entries")
    };
    let (_, j) = category(&t, &file, Some(&fe.source), budget)?;
    let (_, c) = category(&t, &file, Some(&fe.target), budget)?;
    match (j, c, &fe.map) {
        (Checked::Explicit(j), Checked::Explicit(c), FunctorMap::Explicit(d)) => {
            Ok(Diagram::Explicit { j, c, d: d.clone() })
        }
        (Checked::Thin(j), Checked::Thin(c), FunctorMap::Thin(m)) => {
            if let Some(v) = check_monotone(&j, &c, m, 1).into_iter().next() {
                return Err(stop(format!(
                    "{spec}: the diagram is not a functor: {}",
                    v.describe(&j, &c, m)
                )));
            }
            Ok(Diagram::Thin {
                c,
                objects: m.objects.clone(),
            })
        }
        _ => Err(stop(format!(
            "{spec}: a functor entry between categories of different kinds"
        ))),
    }
}

fn object_by_name(c: &Checked, label: &str, name: &str) -> Result<ObjId, CliError> {
    let n = c.n_objects();
    let found = (0..n)
        .map(|i| ObjId::from_u32(i as u32))
        .find(|&x| c.view().object_name(x) == name);
    found.ok_or_else(|| CliError(format!("{label}: no object named {name:?}")))
}

fn arrow_by_name(c: &FiniteCategory, label: &str, name: &str) -> Result<ArrowId, CliError> {
    c.arrows()
        .find(|&a| c.arrow_name(a) == name)
        .ok_or_else(|| CliError(format!("{label}: no arrow named {name:?}")))
}

/// Runs `catcheck limit` (`side` Limit) or `catcheck colimit`.
pub fn limit(a: LimitArgs, side: Side) -> Result<i32, CliError> {
    let json = a.json;
    let timeout = a.budget.time.timeout;
    // Reading, the kernel's checks and the construction; cleared at the end.
    let _watch = Watch::start(&format!("catcheck {}", side.word()), json);
    finish(side.word(), json, timeout, limit_run(a, side))
}

fn limit_run(a: LimitArgs, side: Side) -> Result<i32, Stop> {
    let b = super::watch::observed(a.budget.budget()?);
    let d = diagram_of(&a.diagram, &b)?;
    let title = format!("{} of {}", side.word(), a.diagram);
    answer(side.word(), &a.diagram, &title, d, side, &b, a.json)
}

/// Runs a named limit with two objects or arrows (`product`, ..., `pushout`).
pub fn named_two(a: TwoArgs, which: Named) -> Result<i32, CliError> {
    let json = a.json;
    let timeout = a.budget.time.timeout;
    // Reading, the kernel's checks and the construction; cleared at the end.
    let _watch = Watch::start(&format!("catcheck {}", which.command()), json);
    finish(which.command(), json, timeout, named_two_run(a, which))
}

fn named_two_run(a: TwoArgs, which: Named) -> Result<i32, Stop> {
    let b = super::watch::observed(a.budget.budget()?);
    let (file, name) = split_entry(&a.category);
    let t = load(file, &b)?;
    let (label, c) = category(&t, file, name, &b)?;
    let side = which.side();
    let shown = format!("{} {label} {} {}", which.command(), a.first, a.second);
    let title = format!(
        "{} of {} and {} in {label}",
        which.command(),
        a.first,
        a.second
    );
    let d = match (&c, which) {
        (_, Named::Product | Named::Coproduct) => {
            let x = object_by_name(&c, &label, &a.first)?;
            let y = object_by_name(&c, &label, &a.second)?;
            match c {
                Checked::Thin(p) => Diagram::Thin {
                    c: p,
                    objects: vec![x, y],
                },
                Checked::Explicit(c) => {
                    let (j, d) = shapes::pair(&c, x, y)?;
                    Diagram::Explicit { j, c, d }
                }
            }
        }
        (Checked::Thin(_), _) => {
            return Err(stop(format!(
                "{label} is thin: its arrows have no names; in a thin category an equalizer or \
                 coequalizer of two parallel arrows is their source (target), a pullback of \
                 a → c ← b is the product of a and b and a pushout the coproduct: use \
                 `catcheck product` or `coproduct`"
            )))
        }
        (Checked::Explicit(cc), _) => {
            let f = arrow_by_name(cc, &label, &a.first)?;
            let g = arrow_by_name(cc, &label, &a.second)?;
            let (j, d) = match which {
                Named::Equalizer | Named::Coequalizer => shapes::parallel(cc, f, g),
                Named::Pullback => shapes::cospan(cc, f, g),
                _ => shapes::span(cc, f, g),
            }
            .map_err(|e| CliError(format!("{label}: {e}")))?;
            let Checked::Explicit(c) = c else {
                unreachable!("matched as explicit")
            };
            Diagram::Explicit { j, c, d }
        }
    };
    answer(which.command(), &shown, &title, d, side, &b, a.json)
}

/// Runs `catcheck terminal` or `catcheck initial`.
pub fn named_one(a: OneArgs, which: Named) -> Result<i32, CliError> {
    let json = a.json;
    let timeout = a.budget.time.timeout;
    // Reading, the kernel's checks and the construction; cleared at the end.
    let _watch = Watch::start(&format!("catcheck {}", which.command()), json);
    finish(which.command(), json, timeout, named_one_run(a, which))
}

fn named_one_run(a: OneArgs, which: Named) -> Result<i32, Stop> {
    let b = super::watch::observed(a.budget.budget()?);
    let (file, name) = split_entry(&a.category);
    let t = load(file, &b)?;
    let (label, c) = category(&t, file, name, &b)?;
    let shown = format!("{} {label}", which.command());
    let title = format!("{} object of {label}", which.command());
    let d = match c {
        Checked::Thin(p) => Diagram::Thin {
            c: p,
            objects: Vec::new(),
        },
        Checked::Explicit(c) => {
            let (j, d) = shapes::empty(&c)?;
            Diagram::Explicit { j, c, d }
        }
    };
    answer(which.command(), &shown, &title, d, which.side(), &b, a.json)
}

/// The limit that stopped a computation run with `budget`, in words naming its flag: the
/// budget's own [`Budget::stopped_by`] (interrupted, the memory limit, the time limit once its
/// deadline has passed, else the node budget).
fn ran_out(budget: &Budget) -> String {
    budget.stopped_by()
}

/// `1 cone`, `2 cones`: a count with its noun, in the singular for one.
fn count(n: u64, word: &str) -> String {
    if n == 1 {
        format!("1 {word}")
    } else {
        format!("{n} {word}s")
    }
}

/// Prints the answer for `d`: `shown` is the `diagram` key, `title` what the human output
/// calls it ("product of A and B in FILE#C").
#[allow(clippy::too_many_arguments)]
fn answer(
    command: &str,
    shown: &str,
    title: &str,
    d: Diagram,
    side: Side,
    budget: &Budget,
    json_out: bool,
) -> Result<i32, Stop> {
    let mut doc = Map::new();
    doc.insert("diagram".into(), shown.into());
    let code = match d {
        Diagram::Thin { c, objects } => thin_answer(&mut doc, title, &c, &objects, side, json_out)?,
        Diagram::Explicit { j, c, d } => {
            explicit_answer(&mut doc, title, (&j, &c, &d), side, budget, json_out)?
        }
    };
    if json_out {
        super::print_json(command, &Value::Object(doc))?;
    }
    Ok(code)
}

/// The limit of the objects `objects` of the preorder `c`: printed, or put in `doc`.
fn thin_answer(
    doc: &mut Map<String, Value>,
    title: &str,
    c: &Preorder,
    objects: &[ObjId],
    side: Side,
    json_out: bool,
) -> Result<i32, Stop> {
    doc.insert("kind".into(), "thin".into());
    super::watch::stage(&format!("computing the {}", side.word()));
    Ok(match thin_limit(c, objects, side)? {
        ThinLimit::Exists(apex) => {
            let name = c.object_name(apex).into_owned();
            doc.insert("exists".into(), true.into());
            doc.insert("apex".into(), name.clone().into());
            doc.insert("legs".into(), Value::Null);
            if !json_out {
                let what = match (side, objects.is_empty()) {
                    (Side::Limit, false) => "greatest lower bound",
                    (Side::Colimit, false) => "least upper bound",
                    (Side::Limit, true) => "greatest object",
                    (Side::Colimit, true) => "least object",
                };
                outln!(
                    "{title}: {name}, the {what} (re-checked by the core; every object isomorphic to it is one too)"
                )?;
            }
            EXIT_HOLDS
        }
        ThinLimit::NoLimit(why) => {
            let reason = why.describe(c, side);
            doc.insert("exists".into(), false.into());
            doc.insert("reason".into(), reason.clone().into());
            if !json_out {
                outln!("no {title}: {reason}")?;
            }
            EXIT_FAILS
        }
    })
}

/// The limit of the diagram `d: j → c` of explicit categories: printed, or put in `doc`.
fn explicit_answer(
    doc: &mut Map<String, Value>,
    title: &str,
    (j, c, d): (&Category, &Category, &Functor),
    side: Side,
    budget: &Budget,
    json_out: bool,
) -> Result<i32, Stop> {
    doc.insert("kind".into(), "explicit".into());
    super::watch::stage(&format!("computing the {}", side.word()));
    Ok(match explicit_limit(j, c, d, side, budget)? {
        LimitAnswer::Exists(cone) => {
            let apex = c.object_name(cone.apex).into_owned();
            let legs: Map<String, Value> = cone
                .legs
                .iter()
                .enumerate()
                .map(|(x, &l)| {
                    (
                        j.object_name(ObjId::from_u32(x as u32)).into_owned(),
                        Value::from(c.arrow_name(l).into_owned()),
                    )
                })
                .collect();
            if !json_out {
                outln!("{title}: {apex} (re-checked by the core: every {} factors through it by exactly one arrow)", side.cone_word())?;
                for (k, v) in legs.iter().take(SHOW) {
                    outln!("  leg at {k}: {}", v.as_str().unwrap_or_default())?;
                }
                if legs.len() > SHOW {
                    outln!("  ... ({} legs)", legs.len())?;
                }
            }
            doc.insert("exists".into(), true.into());
            doc.insert("apex".into(), apex.into());
            doc.insert("legs".into(), Value::Object(legs));
            EXIT_HOLDS
        }
        LimitAnswer::NoLimit(why) => {
            let reason = why.describe(j, c, side);
            doc.insert("exists".into(), false.into());
            doc.insert("reason".into(), reason.clone().into());
            if !json_out {
                outln!("no {title}: {reason}")?;
            }
            EXIT_FAILS
        }
        LimitAnswer::Undecided {
            cones,
            refuted,
            steps,
        } => {
            let reason = format!(
                "ran out of {} after {}: {} tried as candidates, {refuted} refuted",
                ran_out(budget),
                count(steps, "step"),
                count(cones, side.cone_word())
            );
            if json_out {
                doc.insert("undecided".into(), true.into());
                doc.insert("reason".into(), reason.into());
                doc.insert("cones".into(), cones.into());
                doc.insert("refuted".into(), refuted.into());
                doc.insert("steps".into(), steps.into());
            } else {
                outln!("undecided: {title}: {reason}")?;
            }
            EXIT_UNDECIDED
        }
    })
}

/// Runs `catcheck adjoint`.
pub fn adjoint(a: AdjointArgs) -> Result<i32, CliError> {
    let json = a.json;
    let timeout = a.budget.time.timeout;
    // Reading, the kernel's checks and the construction; cleared at the end.
    let _watch = Watch::start(&format!("catcheck {}", "adjoint"), json);
    finish("adjoint", json, timeout, adjoint_run(a))
}

fn adjoint_run(a: AdjointArgs) -> Result<i32, Stop> {
    let which = if a.right { Which::Right } else { Which::Left };
    let b = super::watch::observed(a.budget.budget()?);
    let (t, file, name) = functor_entry(&a.functor, &b)?;
    let Some(Body::Functor(fe)) = t.get(&name).map(|e| &e.body) else {
        unreachable!("functor_entry returns functor entries")
    };
    // Thin categories are borrowed from the file as read (a thin category needs no check of
    // the axioms, and a copy of its closure is as large as the closure: 112 MB for 30,000
    // components); explicit ones are checked as the other commands check them, so that a bad
    // table is reported as such.
    let thin = |n: &str| match t.get(n).and_then(|e| e.view()) {
        Some(CategoryRef::Thin(p)) => Some(p),
        _ => None,
    };
    let (p, q, f) = match (thin(&fe.source), thin(&fe.target), &fe.map) {
        (Some(p), Some(q), FunctorMap::Thin(f)) => (p, q, f),
        _ => {
            let (_, c) = category(&t, &file, Some(&fe.source), &b)?;
            let (_, d) = category(&t, &file, Some(&fe.target), &b)?;
            return match (c, d, &fe.map) {
                (Checked::Explicit(c), Checked::Explicit(d), FunctorMap::Explicit(f)) => {
                    explicit_adjoint_run(&a, &name, fe, &c, &d, f, which, &b)
                }
                _ => Err(stop(format!(
                    "{}: a functor entry between categories of different kinds",
                    a.functor
                ))),
            };
        }
    };
    if b.expired() {
        return Err(Stop::Undecided(
            format!(
                "{}: stopped after reading the file; stopped by {}",
                a.functor,
                b.stopped_by()
            ),
            "reading",
        ));
    }
    super::watch::stage("computing the adjoint");
    let answer = match thin_adjoint_until(p, q, f, which, &|| b.expired())? {
        Ok(answer) => answer,
        Err(s) => {
            return Err(Stop::Undecided(
                format!(
                    "{}: stopped after {s}; stopped by {}",
                    a.functor,
                    b.stopped_by()
                ),
                "search",
            ))
        }
    };
    thin_adjoint_answer(&a, &name, fe, (p, q), which, answer)
}

/// The answer of `adjoint` for a monotone map `F: P → Q`: printed, or the `--json` document.
fn thin_adjoint_answer(
    a: &AdjointArgs,
    name: &str,
    fe: &FunctorEntry,
    (p, q): (&Preorder, &Preorder),
    which: Which,
    answer: AdjointAnswer,
) -> Result<i32, Stop> {
    let word = which.word();
    let mut doc = Map::new();
    doc.insert("kind".into(), "thin".into());
    let code = match answer {
        AdjointAnswer::Exists(g) => {
            let gname = format!("{name}_{word}_adjoint");
            // The human output shows SHOW images: only --json names them all.
            let shown = if a.json { q.n_objects() } else { SHOW };
            let objects: Map<String, Value> = q
                .objects()
                .take(shown)
                .map(|y| {
                    (
                        q.object_name(y).into_owned(),
                        Value::from(p.object_name(g.objects[y.index()]).into_owned()),
                    )
                })
                .collect();
            if !a.json {
                let law = match which {
                    Which::Right => "F p ≤ q ⟺ p ≤ G q",
                    Which::Left => "G q ≤ p ⟺ q ≤ F p",
                };
                outln!(
                    "{name}: {} → {} has a {word} adjoint {gname}: {} → {} (re-checked by the core: {law})",
                    fe.source, fe.target, fe.target, fe.source
                )?;
                show_map("  ", &objects, q.n_objects(), "objects")?;
            }
            doc.insert("exists".into(), true.into());
            doc.insert(
                "adjoint".into(),
                json!({
                    "kind": "functor",
                    "name": gname,
                    "source": fe.target,
                    "target": fe.source,
                    "objects": Value::Object(objects),
                }),
            );
            EXIT_HOLDS
        }
        AdjointAnswer::NoAdjoint(why) => {
            let reason = why.describe(p, q, which);
            if !a.json {
                outln!("{name} has no {word} adjoint: {reason}")?;
            }
            doc.insert("exists".into(), false.into());
            doc.insert("reason".into(), reason.into());
            EXIT_FAILS
        }
    };
    if a.json {
        super::print_json("adjoint", &Value::Object(doc))?;
    }
    Ok(code)
}

/// `catcheck adjoint` of a functor `F: C → D` between explicit categories: universal arrows at
/// every object of `D` (`catcheck::universal::explicit_adjoint`), the adjoint, unit and counit
/// re-checked by the kernel's triangle identities before they are printed.
#[allow(clippy::too_many_arguments)]
fn explicit_adjoint_run(
    a: &AdjointArgs,
    name: &str,
    fe: &FunctorEntry,
    c: &Category,
    d: &Category,
    f: &Functor,
    which: Which,
    b: &Budget,
) -> Result<i32, Stop> {
    let word = which.word();
    let mut doc = Map::new();
    doc.insert("kind".into(), "explicit".into());
    super::watch::stage("computing the adjoint");
    let code = match explicit_adjoint(c, d, f, which, b)? {
        ExplicitAdjointAnswer::Exists(adj) => {
            explicit_adjoint_exists(a, name, fe, (c, d), which, &adj, &mut doc)?
        }
        ExplicitAdjointAnswer::NoAdjoint(why) => {
            let reason = why.describe(c, d, which);
            if !a.json {
                outln!("{name} has no {word} adjoint: {reason}")?;
            }
            doc.insert("exists".into(), false.into());
            doc.insert("reason".into(), reason.into());
            EXIT_FAILS
        }
        ExplicitAdjointAnswer::Undecided(progress) => {
            let phase = match progress.phase {
                "functor check" | "kernel check" => "kernel check",
                _ => "search",
            };
            return Err(Stop::Undecided(
                format!("{}: ran out of {} {progress}", a.functor, ran_out(b)),
                phase,
            ));
        }
    };
    if a.json {
        super::print_json("adjoint", &Value::Object(doc))?;
    }
    Ok(code)
}

/// The adjoint `G` found of `F: C → D` between explicit categories, its unit and counit:
/// printed, or put in `doc`.
fn explicit_adjoint_exists(
    a: &AdjointArgs,
    name: &str,
    fe: &FunctorEntry,
    (c, d): (&Category, &Category),
    which: Which,
    adj: &ExplicitAdjoint,
    doc: &mut Map<String, Value>,
) -> Result<i32, Stop> {
    let word = which.word();
    let gname = format!("{name}_{word}_adjoint");
    let g = &adj.functor;
    let objects: Map<String, Value> = d
        .objects()
        .map(|y| {
            let image = c.object_name(g.objects[y.index()]).into_owned();
            (d.object_name(y).into_owned(), Value::from(image))
        })
        .collect();
    let arrows: Map<String, Value> = d
        .arrows()
        .map(|k| {
            let image = c.arrow_name(g.arrows[k.index()]).into_owned();
            (d.arrow_name(k).into_owned(), Value::from(image))
        })
        .collect();
    // Right: unit on C (in C), counit on D (in D); left: unit on D, counit on C.
    let components = |on: &Category, t: &[ArrowId]| -> Map<String, Value> {
        on.objects()
            .map(|x| {
                let arrow = on.arrow_name(t[x.index()]).into_owned();
                (on.object_name(x).into_owned(), Value::from(arrow))
            })
            .collect()
    };
    let (unit, counit) = match which {
        Which::Right => (
            components(c, &adj.unit.components),
            components(d, &adj.counit.components),
        ),
        Which::Left => (
            components(d, &adj.unit.components),
            components(c, &adj.counit.components),
        ),
    };
    if !a.json {
        let (law, eta, eps) = match which {
            Which::Right => (
                "ε_F ∘ F η = 1_F and G ε ∘ η_G = 1_G",
                "η_c: c → G F c",
                "ε_d: F G d → d",
            ),
            Which::Left => (
                "ε_G ∘ G η = 1_G and F ε ∘ η_F = 1_F",
                "η_d: d → F G d",
                "ε_c: G F c → c",
            ),
        };
        outln!(
            "{name}: {} → {} has a {word} adjoint {gname}: {} → {} (re-checked by the core: the triangle identities {law})",
            fe.source, fe.target, fe.target, fe.source
        )?;
        for (title, m) in [
            ("objects", &objects),
            ("arrows", &arrows),
            (eta, &unit),
            (eps, &counit),
        ] {
            outln!("  {title}:")?;
            show_map("    ", m, m.len(), "in all")?;
        }
    }
    doc.insert("exists".into(), true.into());
    doc.insert(
        "adjoint".into(),
        json!({
            "kind": "functor",
            "name": gname,
            "source": fe.target,
            "target": fe.source,
            "objects": Value::Object(objects),
            "arrows": Value::Object(arrows),
        }),
    );
    doc.insert("unit_components".into(), Value::Object(unit));
    doc.insert("counit_components".into(), Value::Object(counit));
    Ok(EXIT_HOLDS)
}

/// Runs `catcheck kan`.
pub fn kan(a: KanArgs) -> Result<i32, CliError> {
    let json = a.json;
    let timeout = a.budget.time.timeout;
    // Reading, the kernel's checks and the construction; cleared at the end.
    let _watch = Watch::start(&format!("catcheck {}", "kan"), json);
    finish("kan", json, timeout, kan_run(a))
}

/// The names of a Kan extension's output: `Lan_K_F: B → C` (or `Ran`) and its transformation.
struct KanNames<'a> {
    word: &'static str,
    kname: &'a str,
    fname: &'a str,
    lname: String,
    tname: &'static str,
    /// B, the source of the extension.
    source: &'a str,
    /// C, its target.
    target: &'a str,
}

impl KanNames<'_> {
    /// The `--json` entry of the extension.
    fn entry(&self, objects: Map<String, Value>, arrows: Option<Map<String, Value>>) -> Value {
        let mut e = json!({
            "kind": "functor",
            "name": self.lname,
            "source": self.source,
            "target": self.target,
            "objects": Value::Object(objects),
        });
        if let Some(arrows) = arrows {
            e["arrows"] = Value::Object(arrows);
        }
        e
    }

    /// The undecided answer at `at`.
    fn undecided(
        &self,
        json_out: bool,
        doc: &mut Map<String, Value>,
        at: String,
        reason: String,
    ) -> Result<i32, Stop> {
        if json_out {
            doc.insert("undecided".into(), true.into());
            doc.insert("at".into(), at.into());
            doc.insert("reason".into(), reason.into());
        } else {
            outln!(
                "undecided: the {} Kan extension of {} along {}: at {at}: {reason}",
                self.word,
                self.fname,
                self.kname
            )?;
        }
        Ok(EXIT_UNDECIDED)
    }

    /// The answer that there is no extension: it fails at `at`.
    fn none(
        &self,
        json_out: bool,
        doc: &mut Map<String, Value>,
        at: String,
        reason: String,
    ) -> Result<i32, Stop> {
        if !json_out {
            outln!(
                "{} has no {} Kan extension along {}: at {at}: {reason}",
                self.fname,
                self.word,
                self.kname
            )?;
        }
        doc.insert("exists".into(), false.into());
        doc.insert("at".into(), at.into());
        doc.insert("reason".into(), reason.into());
        Ok(EXIT_FAILS)
    }
}

/// Prints `  k ↦ v` for the first SHOW pairs of `pairs` (`n` in all), then `  ... (n WHAT)`.
fn show_first(
    pairs: impl Iterator<Item = (String, String)>,
    n: usize,
    what: &str,
    prefix: &str,
) -> Result<(), CliError> {
    for (k, v) in pairs.take(SHOW) {
        outln!(
            "  {prefix}{k}{}{v}",
            if prefix.is_empty() { " ↦ " } else { ": " }
        )?;
    }
    if n > SHOW {
        outln!("  ... ({n} {what})")?;
    }
    Ok(())
}

fn kan_run(a: KanArgs) -> Result<i32, Stop> {
    let side = if a.right { Side::Limit } else { Side::Colimit };
    let word = extension_word(side);
    let b = super::watch::observed(a.budget.budget()?);
    let (tk, kfile, kname) = functor_entry(&a.along, &b)?;
    let (tf, ffile, fname) = functor_entry(&a.functor, &b)?;
    let Some(Body::Functor(ke)) = tk.get(&kname).map(|e| &e.body) else {
        unreachable!("functor_entry returns functor entries")
    };
    let Some(Body::Functor(fe)) = tf.get(&fname).map(|e| &e.body) else {
        unreachable!("functor_entry returns functor entries")
    };
    if kfile != ffile || ke.source != fe.source {
        return Err(stop(format!(
            "K and F must have the same domain: {} is {}: {} → {} (in {kfile}), {} is {}: {} → {} (in {ffile}); give two functor entries of one file with the same source",
            a.along, kname, ke.source, ke.target, a.functor, fname, fe.source, fe.target
        )));
    }
    let (_, ca) = category(&tk, &kfile, Some(&ke.source), &b)?;
    let (_, cb) = category(&tk, &kfile, Some(&ke.target), &b)?;
    let (_, cc) = category(&tk, &kfile, Some(&fe.target), &b)?;
    let names = KanNames {
        word,
        kname: &kname,
        fname: &fname,
        lname: match side {
            Side::Colimit => format!("Lan_{kname}_{fname}"),
            Side::Limit => format!("Ran_{kname}_{fname}"),
        },
        tname: match side {
            Side::Colimit => "η",
            Side::Limit => "ε",
        },
        source: &ke.target,
        target: &fe.target,
    };
    let mut doc = Map::new();
    doc.insert("side".into(), word.into());
    doc.insert("along".into(), a.along.clone().into());
    doc.insert("extended".into(), a.functor.clone().into());
    let code = match (ca, cb, cc, &ke.map, &fe.map) {
        (
            Checked::Explicit(ca),
            Checked::Explicit(cb),
            Checked::Explicit(cc),
            FunctorMap::Explicit(k),
            FunctorMap::Explicit(f),
        ) => {
            doc.insert("kind".into(), "explicit".into());
            super::watch::stage(&format!("computing the {word}"));
            let answer = kan_extension(&ca, &cb, &cc, k, f, side, MAX_ARROWS, &b)?;
            let cats = (&ca, &cb, &cc);
            kan_explicit(&a, &names, cats, answer, side, &b, &mut doc)?
        }
        (
            Checked::Thin(pa),
            Checked::Thin(pb),
            Checked::Thin(pc),
            FunctorMap::Thin(k),
            FunctorMap::Thin(f),
        ) => {
            doc.insert("kind".into(), "thin".into());
            super::watch::stage(&format!("computing the {word}"));
            let answer = thin_kan_extension(&pa, &pb, &pc, k, f, side, &|| b.expired())?;
            kan_thin(&a, &names, (&pb, &pc), answer, side, &b, &mut doc)?
        }
        _ => {
            return Err(stop(format!(
                "{} and {}: the categories A, B and C must be all explicit or all thin",
                a.along, a.functor
            )))
        }
    };
    if a.json {
        super::print_json("kan", &Value::Object(doc))?;
    }
    Ok(code)
}

/// The answer of `kan` between explicit categories `A`, `B`, `C`: printed, or put in `doc`.
fn kan_explicit(
    a: &KanArgs,
    n: &KanNames,
    (ca, cb, cc): (&Category, &Category, &Category),
    answer: KanAnswer,
    side: Side,
    b: &Budget,
    doc: &mut Map<String, Value>,
) -> Result<i32, Stop> {
    let ext = match answer {
        KanAnswer::Exists(ext) => ext,
        KanAnswer::NoExtension { at, reason } => {
            return n.none(
                a.json,
                doc,
                cb.object_name(at).into_owned(),
                reason.to_string(),
            )
        }
        KanAnswer::Undecided {
            at,
            done,
            reason,
            budget: stopped,
        } => {
            let why = if stopped {
                format!(
                    "{reason} ({} ran out; {} of {} done)",
                    ran_out(b),
                    count(done as u64, "object"),
                    n.source
                )
            } else {
                format!(
                    "{reason} ({} of {} done)",
                    count(done as u64, "object"),
                    n.source
                )
            };
            return n.undecided(a.json, doc, cb.object_name(at).into_owned(), why);
        }
    };
    let objects = cb.objects().map(|y| {
        let image = cc.object_name(ext.functor.objects[y.index()]);
        (cb.object_name(y).into_owned(), image.into_owned())
    });
    let arrows = cb.arrows().map(|g| {
        let image = cc.arrow_name(ext.functor.arrows[g.index()]);
        (cb.arrow_name(g).into_owned(), image.into_owned())
    });
    let comps = ca.objects().map(|x| {
        let arrow = cc.arrow_name(ext.transformation.components[x.index()]);
        (ca.object_name(x).into_owned(), arrow.into_owned())
    });
    if a.json {
        let pairs = |it: &mut dyn Iterator<Item = (String, String)>| -> Map<String, Value> {
            it.map(|(k, v)| (k, Value::from(v))).collect()
        };
        let (mut objects, mut arrows, mut comps) = (objects, arrows, comps);
        let ext = n.entry(pairs(&mut objects), Some(pairs(&mut arrows)));
        doc.insert("exists".into(), true.into());
        doc.insert("extension".into(), ext);
        doc.insert("transformation".into(), Value::Object(pairs(&mut comps)));
        return Ok(EXIT_HOLDS);
    }
    let (what, law) = match side {
        Side::Colimit => (
            "colimit over (K ↓ b)",
            format!("{}: {} ⇒ {} ∘ {}", n.tname, n.fname, n.lname, n.kname),
        ),
        Side::Limit => (
            "limit over (b ↓ K)",
            format!("{}: {} ∘ {} ⇒ {}", n.tname, n.lname, n.kname, n.fname),
        ),
    };
    outln!(
        "the {} Kan extension of {} along {}: {}: {} → {} (re-checked by the core: a functor, each value the {what}, {law} natural)",
        n.word, n.fname, n.kname, n.lname, n.source, n.target
    )?;
    show_first(objects, cb.n_objects(), "objects", "")?;
    show_first(arrows, cb.n_arrows(), "arrows", "")?;
    let at = format!("{} at ", n.tname);
    show_first(comps, ca.n_objects(), "components", &at)?;
    Ok(EXIT_HOLDS)
}

/// The answer of `kan` between preorders `B`, `C` (of `A` only the maps): printed, or put in
/// `doc`.
fn kan_thin(
    a: &KanArgs,
    n: &KanNames,
    (pb, pc): (&Preorder, &Preorder),
    answer: ThinKanAnswer,
    side: Side,
    b: &Budget,
    doc: &mut Map<String, Value>,
) -> Result<i32, Stop> {
    let ext = match answer {
        ThinKanAnswer::Exists(ext) => ext,
        ThinKanAnswer::NoExtension { at, reason } => {
            return n.none(
                a.json,
                doc,
                pb.object_name(at).into_owned(),
                reason.to_string(),
            )
        }
        ThinKanAnswer::Undecided { at } => {
            let at = pb.object_name(at).into_owned();
            let why = format!("stopped by {}", ran_out(b));
            return n.undecided(a.json, doc, at, why);
        }
    };
    let objects = pb.objects().map(|y| {
        let image = pc.object_name(ext.objects[y.index()]);
        (pb.object_name(y).into_owned(), image.into_owned())
    });
    if a.json {
        let objects = objects.map(|(k, v)| (k, Value::from(v))).collect();
        doc.insert("exists".into(), true.into());
        doc.insert("extension".into(), n.entry(objects, None));
        doc.insert("transformation".into(), Value::Null);
        return Ok(EXIT_HOLDS);
    }
    let what = match side {
        Side::Colimit => "least upper bound of {F a : K a ≤ b}",
        Side::Limit => "greatest lower bound of {F a : b ≤ K a}",
    };
    outln!(
        "the {} Kan extension of {} along {}: {}: {} → {} (re-checked by the core: monotone, each value the {what})",
        n.word, n.fname, n.kname, n.lname, n.source, n.target
    )?;
    show_first(objects, pb.n_objects(), "objects", "")?;
    Ok(EXIT_HOLDS)
}

/// Prints the first [`SHOW`] entries of the name map `m` (`INDENTk ↦ v`, in the order of its
/// keys), then `INDENT... (COUNT WHAT)` when `count` (how many there are) is more.
fn show_map(
    indent: &str,
    m: &Map<String, Value>,
    count: usize,
    what: &str,
) -> Result<(), CliError> {
    for (k, v) in m.iter().take(SHOW) {
        outln!("{indent}{k} ↦ {}", v.as_str().unwrap_or_default())?;
    }
    if count > SHOW {
        outln!("{indent}... ({count} {what})")?;
    }
    Ok(())
}
