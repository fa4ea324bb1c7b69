//! `catcheck mob`: the size of a category of mobility, and the Hasse diagram of its skeleton
//! (the work is in `catcheck::mob::sizes` and `catcheck::mob::hasse`).

use super::args::MobArgs;
use super::CliError;
use catcheck::mob::read::load_file_with;
use catcheck::mob::sizes::{mob_sizes, MobItem, MobSize};
use catcheck::mob::{self, hasse, BlockModel, MobOptions};
use catcheck::theory::spec::split_entry;
use serde::Serialize;
use std::io::IsTerminal;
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

/// Runs `catcheck mob`.
pub fn run(a: MobArgs) -> Result<i32, CliError> {
    let owned_block;
    let theory;
    let items: Vec<MobItem<'_>> = if let Some(b) = &a.block {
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
        let p = &owned_block.preorder;
        vec![MobItem {
            size: MobSize::of(format!("block {b}"), m.describe(), p, vec![]),
            mob: p,
        }]
    } else {
        let spec = a.file.as_deref().unwrap_or_default();
        let (file, name) = split_entry(spec);
        let opts = MobOptions {
            max_states: a.max_states,
        };
        theory = load_file_with(Path::new(file), &opts)?;
        mob_sizes(&theory, file, name)?
    };
    if let Some(out) = &a.dot {
        if out == "-" && a.json {
            return Err(CliError(
                "--dot - writes the drawing to standard output; with --json give --dot FILE".into(),
            ));
        }
        let [one] = items.as_slice() else {
            return Err(CliError(format!(
                "--dot draws one category; the file holds {}: name one as FILE#NAME",
                items.len()
            )));
        };
        let dot = hasse::to_dot(one.mob, &one.size.name, a.dot_max)
            .map_err(|e| CliError(format!("--dot: {e}")))?;
        if out == "-" {
            print!("{dot}");
            return Ok(0);
        }
        catcheck::output::write_whole(std::path::Path::new(out), dot.as_bytes())
            .map_err(|e| CliError(format!("--dot {out}: cannot write: {e}")))?;
    }
    if a.json {
        let r = Report {
            entries: items.iter().map(|it| &it.size).collect(),
        };
        // Through a `Value`: its keys come out sorted, as they always have.
        println!("{}", serde_json::to_value(&r)?);
    } else {
        for it in &items {
            print!("{}", it.size.text());
        }
        if let Some(out) = &a.dot {
            println!("Hasse diagram of the skeleton written to {out}");
        }
    }
    Ok(0)
}
