//! The body of the `args` fuzz target, shared by `fuzz/fuzz_targets/args.rs` and
//! `tests/it/fuzz_replay.rs` (both include it with `#[path]`).
//!
//! The input is a command line, one argument per line (`catcheck` itself is implied). It goes
//! through the real flag definitions of the program (`src/cli/args.rs` and `src/cli/help.rs`,
//! which the includer provides as `crate::cli`) with clap's `try_get_matches_from`; a parsed
//! command's size and number arguments then go through the library's own checks, with the work
//! capped so that every input runs in milliseconds:
//!
//! - `count`: `BlockModel::new` (N, S, B), then the lgamma estimate;
//! - `gripper simulate`: `Params::model` (--n, --smin, --smax, --unit, --cycles, --waves);
//!   `fig4`, `calibrate`, `accuracy`: the paper's model with their --unit(s), --cycles and
//!   --tracker-n;
//! - `gripper mob`: `check_pixels`, `Params::model`, `check_model`, and the generation itself
//!   for N <= 8 with the horizon and the state cap cut down;
//! - `enumerate --part`: the part's round trip through its text.
//!
//! The parser must return a command or a typed clap error, never panic.

#![allow(dead_code)]

use crate::cli::args::{Cli, Command, GripperCommand, GripperModelArgs};
use clap::FromArgMatches;

/// The cap on `gripper mob`'s horizon and states in this target.
const MOB_HORIZON: usize = 12;
/// The cap on `gripper mob`'s states in this target.
const MOB_STATES: usize = 300;

/// The argument vector of a fuzz input: `catcheck`, then one argument per line.
pub fn argv(data: &[u8]) -> Vec<String> {
    let text = String::from_utf8_lossy(data);
    let mut v = vec!["catcheck".to_string()];
    v.extend(text.lines().map(str::to_string));
    v
}

/// The `args` target.
pub fn args(data: &[u8]) {
    let argv = argv(data);
    // The command tree is built once (building it costs more than parsing a line).
    static COMMAND: std::sync::OnceLock<clap::Command> = std::sync::OnceLock::new();
    let parsed = COMMAND
        .get_or_init(crate::cli::help::command)
        .clone()
        .try_get_matches_from(&argv)
        .and_then(|m| Cli::from_arg_matches(&m));
    let cli = match parsed {
        Ok(c) => c,
        Err(e) => {
            // A typed error with a message (help and version pages are errors too).
            let _ = e.kind();
            let _ = e.render().to_string();
            return;
        }
    };
    match cli.command {
        Command::Count(c) => {
            use catcheck::count::{lgamma_counts, BlockModel};
            if let Some(s) = c.scale {
                if let Ok(model) = BlockModel::new(c.n, s, c.blocks) {
                    let lg = lgamma_counts(&model);
                    assert!(lg.states.is_zero() || lg.states.ln().is_finite());
                }
            }
        }
        Command::Gripper(g) => match g.command {
            GripperCommand::Simulate(a) => model(&a.model),
            GripperCommand::Fig4(a) => paper(1024, a.unit, a.cycles),
            GripperCommand::Calibrate(a) => {
                for &u in a.units.iter().take(16) {
                    paper(1024, u, a.cycles);
                }
            }
            GripperCommand::Accuracy(a) => {
                for &n in a.tracker_n.iter().take(8) {
                    paper(n, a.unit, a.cycles);
                }
            }
            GripperCommand::Mob(a) => {
                use catcheck::gripper::mob::TargetState;
                use catcheck::gripper::mob::{
                    check_model, check_pixels, generate_within, MobRequest,
                };
                if check_pixels(a.n).is_err() {
                    return;
                }
                let params = catcheck::gripper::Params {
                    n: a.n,
                    target: target(a.target),
                    waves: a.waves,
                    smin: a.smin,
                    smax: a.smax.unwrap_or(a.n.trailing_zeros() - 1),
                    unit: a.unit,
                    cycles: a.horizon.max(1),
                };
                let Ok(m) = params.model() else {
                    return;
                };
                if check_model(&m).is_err() || a.n > 8 {
                    return;
                }
                let req = MobRequest {
                    params,
                    horizon: a.horizon.min(MOB_HORIZON),
                    allow_open: a.allow_open,
                    target_state: TargetState::Held,
                };
                let budget = catcheck::budget::Budget::unlimited()
                    .with_max_states(Some(a.max_states.min(MOB_STATES)));
                let _ = generate_within(&req, &budget);
            }
        },
        Command::Enumerate(e) => {
            if let Some(p) = e.part {
                let back: catcheck::enumerate::split::Part =
                    p.to_string().parse().expect("a part's text reads back");
                assert_eq!(back.to_string(), p.to_string());
            }
        }
        _ => {}
    }
}

fn target(t: crate::cli::args::TargetArg) -> catcheck::gripper::TargetKind {
    match t {
        crate::cli::args::TargetArg::A => catcheck::gripper::TargetKind::A,
        crate::cli::args::TargetArg::B => catcheck::gripper::TargetKind::B,
    }
}

/// The model of the simulating gripper commands (the target file is not read here: the `target`
/// target reads target files).
fn model(m: &GripperModelArgs) {
    let params = catcheck::gripper::Params {
        n: m.n,
        target: target(m.target),
        waves: m.waves,
        smin: m.smin,
        smax: m.smax,
        unit: m.unit,
        cycles: m.cycles,
    };
    if let Ok(model) = params.model() {
        assert_eq!(model.n, m.n);
    }
}

/// The paper's model (TARGET A, S_min 2) with `n` pixels, `unit` and `cycles`.
fn paper(n: usize, unit: f64, cycles: usize) {
    let params = catcheck::gripper::Params {
        n,
        unit,
        cycles,
        smax: n.trailing_zeros().saturating_sub(1).min(7),
        ..catcheck::gripper::Params::paper(catcheck::gripper::TargetKind::A, 2)
    };
    let _ = params.model();
}
