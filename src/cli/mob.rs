//! `catcheck mob`: the size of a category of mobility, and the Hasse diagram of its skeleton
//! (the work is in `catcheck::mob::sizes` and `catcheck::mob::hasse`), or the generating arrows
//! of an explicit category (`catcheck::mob::generators`).

use super::args::MobArgs;
use super::load::Stop;
use super::CliError;
use catcheck::core::Category;
use catcheck::mob::read::load_file_within;
use catcheck::mob::sizes::{mob_sizes, MobItem, MobSize};
use catcheck::mob::{self, generators, hasse, BlockModel};
use catcheck::search::Budget;
use catcheck::theory::spec::split_entry;
use catcheck::theory::{Body, Entry, Theory};
use serde::Serialize;
use std::path::Path;

/// The JSON of `catcheck mob --json`.
#[derive(Serialize)]
struct Report<'a> {
    entries: Vec<&'a MobSize>,
}

fn parse_block(s: &str) -> Result<BlockModel, CliError> {
    let v: Vec<&str> = s.split(',').collect();
    if v.len() < 2 || v.len() > 3 {
        return Err(CliError(format!(
            "--block: expected N,SCALE or N,SCALE,BLOCKS, found {s:?}"
        )));
    }
    let num = |x: &str, what: &str| -> Result<u64, CliError> {
        x.trim().parse::<u64>().map_err(|_| {
            CliError(format!(
                "--block: {what} must be a non-negative integer, found {x:?}"
            ))
        })
    };
    let n = num(v[0], "N")?;
    let sc = num(v[1], "SCALE")?;
    let b = v.get(2).map(|x| num(x, "BLOCKS")).transpose()?;
    BlockModel::new(n, sc, b).map_err(|e| CliError(format!("--block: {e}")))
}

/// The explicit category `--dot` draws: the entry named, if it is a `"kind": "category"`
/// entry; without a name, the file's only category entry when the file has no category of
/// mobility.
fn explicit_entry<'a>(
    t: &'a Theory,
    file: &str,
    name: Option<&str>,
) -> Result<Option<&'a Entry>, CliError> {
    let is_cat = |e: &&Entry| matches!(e.body, Body::Category(_));
    match name {
        Some(n) => Ok(t.get(n).filter(is_cat)),
        None => {
            if t.entries.iter().any(|e| mob::scene::mob_of(e).is_some()) {
                return Ok(None);
            }
            let cats: Vec<&Entry> = t.entries.iter().filter(is_cat).collect();
            match cats.as_slice() {
                [] => Ok(None),
                [one] => Ok(Some(one)),
                _ => Err(CliError(format!(
                    "{file}: --dot draws one category; the file holds {} category entries: name one as FILE#NAME",
                    cats.len()
                ))),
            }
        }
    }
}

/// `catcheck mob FILE#NAME --dot OUT` on an explicit category: its generating arrows
/// (`catcheck::mob::generators`).
fn draw_explicit(a: &MobArgs, out: &str, file: &str, e: &Entry) -> Result<i32, CliError> {
    let Body::Category(ce) = &e.body else {
        return Err(CliError(format!("{file}#{}: not a category entry", e.name)));
    };
    if out == "-" && a.json {
        return Err(CliError(
            "--dot - writes the drawing to standard output; with --json give --dot FILE".into(),
        ));
    }
    let c = Category::new(ce.category.clone()).map_err(|err| {
        CliError(format!(
            "{file}#{}: {err}; only a category can be drawn (catcheck check {file} says more)",
            e.name
        ))
    })?;
    let dot = generators::to_dot(&c, &e.name, a.dot_max)
        .map_err(|err| CliError(format!("--dot: {err}")))?;
    super::write_output(std::path::Path::new(out), dot.as_bytes(), |err| {
        CliError(format!("--dot {out}: cannot write: {err}"))
    })?;
    if out == "-" {
        return Ok(0);
    }
    let g = generators::generators(&c);
    let non_identity = c.n_arrows() - c.n_objects();
    if a.json {
        let j = serde_json::json!({
            "entries": [{
                "name": e.name,
                "what": "explicit category",
                "objects": c.n_objects(),
                "arrows": c.n_arrows().to_string(),
                "irreducible_arrows": g.irreducible.len(),
                "extra_drawn_arrows": g.extra.len(),
                "composites_listed": g.composites.len(),
            }]
        });
        super::print_json("mob", &j)?;
    } else {
        outln!("{}: explicit category", e.name)?;
        outln!("  objects: {}", c.n_objects())?;
        outln!("  arrows: {} ({non_identity} not identities)", c.n_arrows())?;
        outln!("  irreducible arrows: {}", g.irreducible.len())?;
        outln!(
            "  composites drawn so that the drawn arrows generate: {}",
            g.extra.len()
        )?;
        outln!("  composites listed: {}", g.composites.len())?;
        outln!("Generating arrows written to {out}")?;
    }
    Ok(0)
}

/// "undecided: the time limit ran out ...", exit status 3 (`--json`: the same words under
/// `reason`, with `undecided: true`).
fn undecided(a: &MobArgs, why: &str) -> Result<i32, CliError> {
    super::load::Undecided::new("mob", why)
        .fields(serde_json::json!({"entries": []}))
        .exit(a.json)
}

/// Runs `catcheck mob`.
pub fn run(a: MobArgs) -> Result<i32, CliError> {
    // The clock starts here: reading, building, sizing and drawing all count.
    // Reading the theory file (and building its closures) looks at the same clock.
    let budget = super::watch::observed(a.time.budget()?.with_max_states(Some(a.max_states)));
    match mob_run(&a, &budget) {
        Ok(code) => Ok(code),
        Err(Stop::Error(e)) => Err(e),
        Err(Stop::Undecided(why, _)) => undecided(&a, &why),
    }
}

/// The time limit ran out in `phase`: `the time limit (--timeout T s) ran out PHASE`.
fn late(a: &MobArgs, phase: &str) -> Stop {
    let why = format!(
        "the time limit (--timeout {} s) ran out {phase}",
        a.time.timeout
    );
    Stop::Undecided(why, "")
}

fn mob_run(a: &MobArgs, budget: &Budget) -> Result<i32, Stop> {
    let owned_block;
    let theory;
    let items: Vec<MobItem<'_>> = if let Some(b) = &a.block {
        let (describe, block) = build_block(a, b, budget)?;
        owned_block = block;
        let p = &owned_block.preorder;
        vec![MobItem {
            size: MobSize::of(format!("block {b}"), describe, p, vec![]),
            mob: p,
        }]
    } else {
        let spec = a.file.as_deref().unwrap_or_default();
        let (file, name) = split_entry(spec);
        theory = read_theory(a, file, budget)?;
        if let Some(out) = &a.dot {
            if let Some(e) = explicit_entry(&theory, file, name)? {
                return Ok(draw_explicit(a, out, file, e)?);
            }
        }
        mob_sizes(&theory, file, name)?
    };
    if budget.expired() {
        return Err(late(
            a,
            &format!(
                "computing the sizes of {} categor{}, before printing them",
                items.len(),
                if items.len() == 1 { "y" } else { "ies" }
            ),
        ));
    }
    if let Some(out) = &a.dot {
        if let Some(code) = draw_dot(a, out, &items, budget)? {
            return Ok(code);
        }
    }
    print_mob(a, &items)?;
    Ok(0)
}

/// The Mob of `--block N,S`, built on the clock, and the model's description.
fn build_block(a: &MobArgs, b: &str, budget: &Budget) -> Result<(String, mob::Mob), Stop> {
    let m = parse_block(b)?;
    // A large Mob takes seconds to build: a spinner (on a terminal, without --json).
    let bar = (m.n_states_at_most(100_000).is_none()).then(|| {
        catcheck::progress::Bar::spinner(
            "catcheck mob",
            &format!(
                "building the Mob of the {} ({} arrangements, {} moves)",
                m.describe(),
                mob::block::short_decimal(&m.n_states()),
                mob::block::short_decimal(&m.n_moves())
            ),
            a.json,
        )
    });
    let built = m.build_within(budget.states_limit(), None, budget);
    drop(bar);
    match built {
        Ok(mob) => Ok((m.describe(), mob)),
        Err(mob::block::BlockError::OutOfBudget { model, phase }) => Err(late(
            a,
            &format!("building the Mob of the {model}, while {phase}"),
        )),
        Err(e) => Err(CliError(format!("--block {b}: {e}")).into()),
    }
}

/// The theory file of `catcheck mob FILE`, read on the clock.
fn read_theory(a: &MobArgs, file: &str, budget: &Budget) -> Result<Theory, Stop> {
    // A progress line while the file is read (the Mob's own work has none of its own).
    let watch = super::watch::Watch::start("catcheck mob", a.json);
    let loaded = load_file_within(Path::new(file), budget);
    watch.finish();
    let theory = match loaded {
        Ok(t) => t,
        Err(e) => {
            let shown = catcheck::theory::input_name(Path::new(file));
            return Err(match super::check::reading_stopped(&e, &shown) {
                Some(r) => late(a, &format!("while {r}")),
                None => e.into(),
            });
        }
    };
    if budget.expired() {
        return Err(late(
            a,
            &format!("reading {file} (building its transition systems), before the sizes"),
        ));
    }
    Ok(theory)
}

/// `--dot`: the Hasse diagram of the one category's skeleton, written (the exit status when
/// it went to standard output, which is then all the output).
fn draw_dot(
    a: &MobArgs,
    out: &str,
    items: &[MobItem<'_>],
    budget: &Budget,
) -> Result<Option<i32>, Stop> {
    if out == "-" && a.json {
        return Err(CliError(
            "--dot - writes the drawing to standard output; with --json give --dot FILE".into(),
        )
        .into());
    }
    let [one] = items else {
        return Err(CliError(format!(
            "--dot draws one category; the file holds {}: name one as FILE#NAME",
            items.len()
        ))
        .into());
    };
    let dot = hasse::to_dot(one.mob, &one.size.name, a.dot_max)
        .map_err(|e| CliError(format!("--dot: {e}")))?;
    if budget.expired() {
        return Err(late(a, "drawing the Hasse diagram, before writing it"));
    }
    super::write_output(std::path::Path::new(out), dot.as_bytes(), |e| {
        CliError(format!("--dot {out}: cannot write: {e}"))
    })?;
    if out == "-" {
        return Ok(Some(0));
    }
    Ok(None)
}

/// The sizes of the categories (`--json`: their document).
fn print_mob(a: &MobArgs, items: &[MobItem<'_>]) -> Result<(), CliError> {
    if a.json {
        let r = Report {
            entries: items.iter().map(|it| &it.size).collect(),
        };
        // Through a `Value`: its keys come out sorted, as they always have.
        super::print_json("mob", &r)
    } else {
        for it in items {
            out!("{}", it.size.text())?;
        }
        if let Some(out) = &a.dot {
            outln!("Hasse diagram of the skeleton written to {out}")?;
        }
        Ok(())
    }
}
