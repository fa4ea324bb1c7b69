//! `catcheck mob`: the size of a category of mobility, and the Hasse diagram of its skeleton.

use super::args::MobArgs;
use super::CliError;
use catcheck::core::thin::Preorder;
use catcheck::mob::{self, hasse, BlockModel};
use catcheck::theory::{load_file, spec::split_entry, Body, Entry};
use num_bigint::BigUint;
use serde_json::{json, Value};
use std::io::IsTerminal;
use std::path::Path;

struct Item<'a> {
    name: String,
    what: String,
    p: &'a Preorder,
    extra: Vec<String>,
}

fn thin_of(e: &Entry) -> Option<(&Preorder, String, Vec<String>)> {
    match &e.body {
        Body::Thin(p) => Some((p, "thin category".into(), vec![])),
        Body::TransitionSystem(t) => Some((
            &t.mob.preorder,
            format!(
                "transition system ({} states, {} steps given)",
                t.system.n_states(),
                t.system.steps().len()
            ),
            vec![],
        )),
        Body::Composite(c) => {
            let parts = c
                .composite
                .parts
                .iter()
                .map(|p| {
                    format!(
                        "part {}: {} objects, {} ({}){}",
                        p.name,
                        p.mob.n_objects(),
                        match p.mob.n_components() {
                            1 => "1 component".to_string(),
                            k => format!("{k} components"),
                        },
                        if p.own_dynamics {
                            "own dynamics"
                        } else {
                            "derived from the projection"
                        },
                        match &p.projection {
                            Ok(_) => String::new(),
                            Err(e) => format!("; {e}"),
                        }
                    )
                })
                .collect();
            Some((
                &c.composite.mob.preorder,
                format!(
                    "composite ({} states, {} reachable)",
                    c.composite.mob.n_system_states(),
                    c.composite.mob.preorder.n_objects()
                ),
                parts,
            ))
        }
        Body::BlockModel(b) => Some((&b.mob.preorder, b.model.describe(), vec![])),
        _ => None,
    }
}

fn skeleton_arrows(p: &Preorder) -> BigUint {
    let mut t = BigUint::from(0u32);
    for c in 0..p.n_components() {
        t += p.reachable_components(c).count_ones() as u64;
    }
    t
}

fn report(it: &Item<'_>) -> (String, Value) {
    let p = it.p;
    let (arrows, k, sk) = (p.n_arrows(), p.n_components(), skeleton_arrows(p));
    let mut s = format!("{}: {}\n", it.name, it.what);
    s.push_str(&format!("  objects: {}\n", p.n_objects()));
    s.push_str(&format!(
        "  generating transitions: {}\n",
        p.generating_edges().len()
    ));
    s.push_str(&format!("  arrows: {arrows}\n"));
    s.push_str(&format!("  strongly connected components: {k}\n"));
    s.push_str(&format!(
        "  skeleton: {k} object{}, {sk} arrow{}\n",
        if k == 1 { "" } else { "s" },
        if sk == BigUint::from(1u32) { "" } else { "s" }
    ));
    for e in &it.extra {
        s.push_str(&format!("  {e}\n"));
    }
    let j = json!({
        "name": it.name, "what": it.what, "objects": p.n_objects(),
        "generating_transitions": p.generating_edges().len(),
        "arrows": arrows.to_string(), "components": k,
        "skeleton_objects": k, "skeleton_arrows": sk.to_string(),
    });
    (s, j)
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

/// Runs `catcheck mob`.
pub fn run(a: MobArgs) -> Result<i32, CliError> {
    mob::set_max_states(a.max_states);
    let owned_block;
    let theory;
    let mut items: Vec<Item<'_>> = Vec::new();
    if let Some(b) = &a.block {
        let m = parse_block(b)?;
        let noisy = std::io::stderr().is_terminal() && m.n_states_at_most(100_000).is_none();
        let t0 = std::time::Instant::now();
        if noisy {
            eprintln!(
                "building the Mob of the {} ({} arrangements, {} moves)...",
                m.describe(),
                mob::block::short_decimal(&m.n_states()),
                mob::block::short_decimal(&m.n_moves())
            );
        }
        owned_block = m
            .build(a.max_states)
            .map_err(|e| CliError(format!("--block {b}: {e}")))?;
        if noisy {
            eprintln!("built in {:.2} s", t0.elapsed().as_secs_f64());
        }
        items.push(Item {
            name: format!("block {b}"),
            what: m.describe(),
            p: &owned_block.preorder,
            extra: vec![],
        });
    } else {
        let spec = a.file.as_deref().unwrap_or_default();
        let (file, name) = split_entry(spec);
        theory = load_file(Path::new(file))?;
        match name {
            Some(n) => {
                let e = theory
                    .get(n)
                    .ok_or_else(|| CliError(format!("{file}: no entry named {n:?}")))?;
                let (p, what, extra) = thin_of(e).ok_or_else(|| {
                    CliError(format!(
                        "{file}#{n}: a {} entry, not a category of mobility (catcheck mob reads thin, transition_system, composite and block_model entries)",
                        e.kind()
                    ))
                })?;
                items.push(Item {
                    name: n.to_string(),
                    what,
                    p,
                    extra,
                });
            }
            None => {
                for e in &theory.entries {
                    if let Some((p, what, extra)) = thin_of(e) {
                        items.push(Item {
                            name: e.name.clone(),
                            what,
                            p,
                            extra,
                        });
                    }
                }
                if items.is_empty() {
                    return Err(CliError(format!(
                        "{file}: no category of mobility in the file (thin, transition_system, composite or block_model entries)"
                    )));
                }
            }
        }
    }
    if let Some(out) = &a.dot {
        if out == "-" && a.json {
            return Err(CliError(
                "--dot - writes the drawing to standard output; with --json give --dot FILE".into(),
            ));
        }
        if items.len() != 1 {
            return Err(CliError(format!(
                "--dot draws one category; the file holds {}: name one as FILE#NAME",
                items.len()
            )));
        }
        let dot = hasse::to_dot(items[0].p, &items[0].name, a.dot_max)
            .map_err(|e| CliError(format!("--dot: {e}")))?;
        if out == "-" {
            print!("{dot}");
            return Ok(0);
        }
        std::fs::write(out, dot)
            .map_err(|e| CliError(format!("--dot {out}: cannot write: {e}")))?;
    }
    let mut js = Vec::new();
    for it in &items {
        let (s, j) = report(it);
        if !a.json {
            print!("{s}");
        }
        js.push(j);
    }
    if let (Some(out), false) = (&a.dot, a.json) {
        println!("Hasse diagram of the skeleton written to {out}");
    }
    if a.json {
        println!("{}", json!({"entries": js}));
    }
    Ok(0)
}
