//! `catcheck-bench mob`: the block model's moves by combinatorial ranking (`Ranker::all_moves`)
//! against the straightforward construction that numbers every arrangement in a hash map
//! (`block::hashed_moves`), on the same models in the same run.
//!
//! Both constructions must give the same sorted move list (checked; a difference is a bug,
//! exit status 2, "wrong answer"). Each is timed in-process, repeated until at least 50 ms have passed, and the
//! ratio is hashed time over ranked time (above 1: ranking faster). The time to build the whole
//! `Mob` (moves, then the core's preorder) is shown beside them.

use crate::args::MobArgs;
use crate::error::{library, BenchError};
use catcheck::mob::block::{hashed_moves, BlockModel};
use catcheck::status::EXIT_HOLDS;
use serde_json::json;
use std::time::{Duration, Instant};

fn time<T>(mut f: impl FnMut() -> T) -> (T, f64) {
    let start = Instant::now();
    let mut reps = 0u32;
    let mut out;
    loop {
        out = f();
        reps += 1;
        if start.elapsed() >= Duration::from_millis(50) {
            break;
        }
    }
    (out, start.elapsed().as_secs_f64() / reps as f64)
}

/// Runs `catcheck-bench mob`.
pub fn run(a: MobArgs) -> Result<i32, BenchError> {
    let mut models = vec![(1024u64, 7u64, 8u64), (1024, 6, 6), (1024, 6, 8)];
    if !a.quick {
        models.extend([(1024, 6, 9), (1024, 6, 10)]);
    }
    let mut rows = Vec::new();
    if !a.json {
        outln!(
            "{:<12} {:>12} {:>12} {:>12} {:>12} {:>8} {:>12}",
            "N,S,B",
            "arrangements",
            "moves",
            "ranked ms",
            "hashed ms",
            "ratio",
            "Mob ms"
        )?;
    }
    for (n, s, b) in models {
        let m = BlockModel::new(n, s, Some(b)).map_err(library)?;
        let rk = m.ranker(usize::MAX).map_err(library)?;
        let (ranked, t_rank) = time(|| rk.all_moves());
        let (hashed, t_hash) = time(|| hashed_moves(&rk));
        if ranked != hashed {
            return Err(BenchError::WrongAnswer(format!(
                "ranked and hashed moves differ for N={n}, S={s}, B={b}"
            )));
        }
        if m.n_moves() != num_bigint::BigUint::from(ranked.len()) {
            return Err(BenchError::WrongAnswer(format!(
                "{} moves built, the closed form says {}",
                ranked.len(),
                m.n_moves()
            )));
        }
        drop(hashed);
        let (mob, t_mob) = time(|| m.build(usize::MAX));
        let mob = mob.map_err(library)?;
        if mob.preorder.n_components() != 1 {
            return Err(BenchError::WrongAnswer(
                "the block model is not one component".into(),
            ));
        }
        let label = format!("{n},{s},{b}");
        if !a.json {
            outln!(
                "{:<12} {:>12} {:>12} {:>12.3} {:>12.3} {:>8.1} {:>12.3}",
                label,
                rk.total(),
                ranked.len(),
                t_rank * 1e3,
                t_hash * 1e3,
                t_hash / t_rank,
                t_mob * 1e3
            )?;
        }
        rows.push(
            json!({"model": label, "arrangements": rk.total(), "moves": ranked.len(),
            "ranked_s": t_rank, "hashed_s": t_hash, "ratio": t_hash / t_rank, "mob_s": t_mob}),
        );
    }
    if a.json {
        crate::print_json("bench mob", json!({"bench": "mob", "rows": rows}))?;
    }
    Ok(EXIT_HOLDS)
}
