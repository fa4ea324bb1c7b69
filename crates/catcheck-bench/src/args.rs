//! Every flag of every benchmark, in one place (the same subcommands and flags as the former
//! `catcheck bench SUB`).

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// catcheck-bench: catcheck's benchmarks. Each checks its answers and measures against its
/// baseline in the same run.
///
/// Exit statuses: 0 every check holds, 1 a check of `count` or `gripper` fails, 2 usage error,
/// a wrong answer, or a baseline that could not be run.
#[derive(Debug, Parser)]
#[command(name = "catcheck-bench", version, about, long_about = None)]
pub struct Cli {
    /// The benchmark.
    #[command(subcommand)]
    pub command: BenchCommand,
}

/// The benchmarks.
#[derive(Debug, Subcommand)]
pub enum BenchCommand {
    /// Axiom checks on large explicit categories: Light's test against every triple.
    Axioms(AxiomsArgs),
    /// Speed against accuracy of the count methods, against Python's math.comb (and GMP).
    Count(CountArgs),
    /// catcheck's isomorphism test against nauty and Traces on the same pairs.
    Iso(IsoArgs),
    /// The block model's moves by combinatorial ranking against hashing every arrangement.
    Mob(MobArgs),
    /// The gripper simulator: cycles per second on one thread and on all threads, against the
    /// NumPy reference (scripts/gripper_reference.py) run on the same parameters.
    Gripper(GripperArgs),
    /// Canonical-form throughput against nauty's and Traces' canonical labelling (dreadnaut).
    Canon(CanonArgs),
}

/// `catcheck-bench axioms`.
#[derive(Debug, Args)]
pub struct AxiomsArgs {
    /// Orders of the groups Z_n x Z_m (as one-object categories), written NxM.
    #[arg(long, value_delimiter = ',', default_values_t = ["20x10".to_string(), "25x20".to_string(), "40x25".to_string(), "50x40".to_string(), "100x50".to_string(), "100x100".to_string()])]
    pub groups: Vec<String>,
    /// Sizes of the posets (a chain and a grid of each size), as explicit categories.
    #[arg(long, value_delimiter = ',', default_values_t = [50usize, 100, 200])]
    pub posets: Vec<usize>,
    /// Run the reference (every triple) only up to this many composable triples.
    #[arg(long, default_value_t = 2_000_000_000)]
    pub max_reference_triples: u64,
    /// Machine output (JSON Lines, one object per case).
    #[arg(long)]
    pub json: bool,
}

/// `catcheck-bench count`.
#[derive(Debug, Args)]
pub struct CountArgs {
    /// Smallest N as log2 N (scale 0: M = B = N).
    #[arg(long, default_value_t = 4, value_parser = clap::value_parser!(u32).range(0..=26))]
    pub min_log2_n: u32,
    /// Largest N as log2 N (the range of BENCHMARKS.md goes to 22; Python needs ~30 s at 20).
    #[arg(long, default_value_t = 18, value_parser = clap::value_parser!(u32).range(0..=26))]
    pub max_log2_n: u32,
    /// Largest N, as log2 N, at which Python's math.comb is run (it is quadratic-time).
    #[arg(long, default_value_t = 20)]
    pub python_max_log2_n: u32,
    /// Skip the Python and GMP baselines.
    #[arg(long)]
    pub no_python: bool,
    /// Output directory for bench-count.csv and bench-count.svg.
    #[arg(long, default_value = "out/bench-count")]
    pub out: PathBuf,
    /// Each measurement repeats until this many milliseconds have passed, and takes the best.
    #[arg(long, default_value_t = 200)]
    pub min_time_ms: u64,
}

/// `catcheck-bench iso`.
#[derive(Debug, Args)]
pub struct IsoArgs {
    /// Small sizes only (a quick run).
    #[arg(long)]
    pub quick: bool,
    /// Pairs per family and size.
    #[arg(long, default_value_t = 3)]
    pub pairs: usize,
    /// Random seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Only the families whose name contains this text.
    #[arg(long)]
    pub family: Option<String>,
    /// Give up on nauty or Traces after this many seconds per run (the row then shows `>`).
    #[arg(long, default_value_t = 20)]
    pub nauty_timeout: u64,
    /// Machine output (one JSON object per row, then a summary object).
    #[arg(long)]
    pub json: bool,
}

/// `catcheck-bench mob`.
#[derive(Debug, Args)]
pub struct MobArgs {
    /// Small sizes only (a quick run).
    #[arg(long)]
    pub quick: bool,
    /// Machine output: one JSON document on standard output.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck-bench gripper`.
#[derive(Debug, Args)]
pub struct GripperArgs {
    /// Runs timed for catcheck.
    #[arg(long, default_value_t = 200)]
    pub runs: usize,
    /// Runs timed for the NumPy reference (batched over runs).
    #[arg(long, default_value_t = 200)]
    pub numpy_runs: usize,
    /// Cycles per run.
    #[arg(long, default_value_t = 3000)]
    pub cycles: usize,
    /// Finest scale.
    #[arg(long, default_value_t = 2)]
    pub smin: u32,
    /// The Python interpreter for the reference.
    #[arg(long, default_value = "python3")]
    pub python: String,
    /// The reference script.
    #[arg(long, default_value = "scripts/gripper_reference.py")]
    pub script: PathBuf,
    /// Print the figures as JSON.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck-bench canon`.
#[derive(Debug, Args)]
pub struct CanonArgs {
    /// Categories with this many arrows from the enumerator (all of them) are the input.
    #[arg(long, default_value_t = 5)]
    pub arrows: usize,
    /// Also a relabelled copy of each (random, seeded), so that classes have two members.
    #[arg(long, default_value_t = 1)]
    pub copies: usize,
    /// Groups Z_n (n = 2..=max) and products added as larger inputs.
    #[arg(long, default_value_t = 0)]
    pub groups_up_to: usize,
    /// The seed of the relabellings.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The dreadnaut executable.
    #[arg(long, default_value = "dreadnaut")]
    pub dreadnaut: String,
    /// Machine output: one JSON document on standard output.
    #[arg(long)]
    pub json: bool,
}
