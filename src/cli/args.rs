//! Every flag of every command, in one place.

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// catcheck: verify finite categories exactly, and apply them to soft robotics.
///
/// Exit statuses: 0 the property holds, 1 it does not, 2 input or usage error, 3 undecided.
#[derive(Debug, Parser)]
#[command(name = "catcheck", version, about, long_about = None)]
pub struct Cli {
    /// The command.
    #[command(subcommand)]
    pub command: Command,
}

/// The commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Check every entry of a theory file (or every line of a composition-table file).
    Check(CheckArgs),
    /// The gripper simulator of Section 3 (Fig. 4), its calibration, and the transition systems
    /// it generates.
    Gripper(GripperArgs),
    /// Benchmarks (each checks its answer and reports ratios against a baseline run beside it).
    Bench(BenchArgs),
}

/// `catcheck check`.
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// The theory file (JSON), or a composition-table file with `--format table`.
    pub file: PathBuf,
    /// Input format.
    #[arg(long, value_enum, default_value = "theory")]
    pub format: Format,
    /// Associativity check: `generators` (Light's test) or `reference` (every triple).
    #[arg(long, value_enum, default_value = "generators")]
    pub assoc: AssocArg,
    /// How many counterexamples to report per entry.
    #[arg(long, default_value_t = 3)]
    pub max_errors: usize,
    /// Machine output: one JSON object per entry (JSON Lines).
    #[arg(long)]
    pub json: bool,
}

/// Input format of a category file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// catcheck's JSON theory format (docs/theory-format.md).
    Theory,
    /// One composition table per line (`m[i][j]` = `i∘j`, or `n` when undefined).
    Table,
}

/// Associativity method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum AssocArg {
    /// Light's test on a generating set.
    Generators,
    /// Every composable triple.
    Reference,
}

/// `catcheck gripper`.
#[derive(Debug, Args)]
pub struct GripperArgs {
    /// The subcommand.
    #[command(subcommand)]
    pub command: GripperCommand,
}

/// The gripper subcommands.
#[derive(Debug, Subcommand)]
pub enum GripperCommand {
    /// Simulate runs from the flat start; CSV with one row per cycle (row 0 is the flat start):
    /// cycle, ra_mean, ra_sem, particles_mean [, win_sK ... win_none with --scales].
    Simulate(GripperSimulateArgs),
    /// Reproduce the panels of the paper's Fig. 4 as CSV and SVG files in a directory.
    Fig4(GripperFig4Args),
    /// Find the height unit that reproduces the paper's crossovers (375, 888, 1398).
    Calibrate(GripperCalibrateArgs),
    /// Speed against accuracy: runs (10 to 1000) against the standard errors of the crossovers
    /// and of R_a and against the time taken; the incremental tracker against full
    /// recomputation. CSV and SVG in a directory.
    Accuracy(GripperAccuracyArgs),
    /// Build the transition system of all runs of a small gripper (every random choice and
    /// every tie a branch) and write it as a theory file.
    Mob(GripperMobArgs),
}

/// The model's flags, shared by the gripper subcommands that simulate.
#[derive(Debug, Clone, Args)]
pub struct GripperModelArgs {
    /// Pixels N (a power of two).
    #[arg(long, default_value_t = 1024)]
    pub n: usize,
    /// Target profile: A = sin(2πx/N·w), B = 0.8·(sin(2πx/N·w/2) + sin(2πx/N·w)).
    #[arg(long, value_enum, default_value = "a")]
    pub target: TargetArg,
    /// Target profile read from a file: N numbers separated by spaces, commas or newlines
    /// (`#` starts a comment). Overrides --target.
    #[arg(long, value_name = "FILE")]
    pub target_file: Option<PathBuf>,
    /// Periods w of the fast sine over the N pixels (the paper: 8).
    #[arg(long, default_value_t = 8)]
    pub waves: u32,
    /// Finest scale S_min (areas of 2^S_min pixels).
    #[arg(long, default_value_t = 2)]
    pub smin: u32,
    /// Coarsest scale S_max (at most log2 N − 1).
    #[arg(long, default_value_t = 7)]
    pub smax: u32,
    /// Height unit (one particle's height, in the target's units). The default reproduces the
    /// paper's crossovers (`catcheck gripper calibrate`, docs/gripper.md).
    #[arg(long, default_value_t = catcheck::gripper::DEFAULT_UNIT)]
    pub unit: f64,
    /// Cycles per run.
    #[arg(long, default_value_t = 3000)]
    pub cycles: usize,
}

/// How runs are executed.
#[derive(Debug, Clone, Args)]
pub struct GripperRunArgs {
    /// Runs from the flat start, averaged.
    #[arg(long, default_value_t = 1000)]
    pub runs: usize,
    /// Seed: run r uses a stream derived from (seed, r), so output does not depend on --threads.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Worker threads (0: all available cores).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
}

/// A built-in target.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum TargetArg {
    /// TARGET A (one spatial frequency).
    A,
    /// TARGET B (two spatial frequencies).
    B,
}

/// The target part's state in `gripper mob`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum TargetStateArg {
    /// "held" at rest, "free" otherwise.
    Held,
    /// One state.
    Constant,
}

/// `catcheck gripper simulate`.
#[derive(Debug, Args)]
pub struct GripperSimulateArgs {
    /// The model.
    #[command(flatten)]
    pub model: GripperModelArgs,
    /// Runs, seed, threads.
    #[command(flatten)]
    pub run: GripperRunArgs,
    /// Write the CSV here instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Add the winning scale's distribution (fraction of runs per scale, and none) per cycle.
    #[arg(long)]
    pub scales: bool,
    /// Use the full-recomputation reference tracker instead of the incremental one (same
    /// output, slower).
    #[arg(long)]
    pub reference: bool,
    /// Print a JSON summary to standard output (the CSV then goes only to --out).
    #[arg(long)]
    pub json: bool,
}

/// `catcheck gripper fig4`.
#[derive(Debug, Args)]
pub struct GripperFig4Args {
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Height unit.
    #[arg(long, default_value_t = catcheck::gripper::DEFAULT_UNIT)]
    pub unit: f64,
    /// Cycles per run.
    #[arg(long, default_value_t = 3000)]
    pub cycles: usize,
    /// Runs, seed, threads.
    #[command(flatten)]
    pub run: GripperRunArgs,
    /// Print a JSON summary (files written, crossovers) to standard output.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck gripper calibrate`.
#[derive(Debug, Args)]
pub struct GripperCalibrateArgs {
    /// Candidate height units, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "0.01,0.0125,0.014,0.015,0.015625,0.016,0.017,0.02,0.025,0.03"
    )]
    pub units: Vec<f64>,
    /// Cycles per run (must exceed the last crossover, 1398).
    #[arg(long, default_value_t = 3000)]
    pub cycles: usize,
    /// Runs, seed, threads.
    #[command(flatten)]
    pub run: GripperRunArgs,
    /// Print the table as JSON.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck gripper accuracy`.
#[derive(Debug, Args)]
pub struct GripperAccuracyArgs {
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Numbers of runs, comma-separated (the largest is also the bootstrap pool).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "10,20,50,100,200,500,1000"
    )]
    pub runs_list: Vec<usize>,
    /// Bootstrap resamples per number of runs.
    #[arg(long, default_value_t = 100)]
    pub resamples: usize,
    /// Cycles per run.
    #[arg(long, default_value_t = 3000)]
    pub cycles: usize,
    /// Height unit.
    #[arg(long, default_value_t = catcheck::gripper::DEFAULT_UNIT)]
    pub unit: f64,
    /// Pixel counts for the incremental-against-full comparison, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "128,256,512,1024,2048,4096"
    )]
    pub tracker_n: Vec<usize>,
    /// Runs per pixel count in that comparison (each timed three times, best kept).
    #[arg(long, default_value_t = 8)]
    pub tracker_runs: usize,
    /// Seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Worker threads (0: all available cores).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Print the tables as JSON.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck gripper mob`.
#[derive(Debug, Args)]
pub struct GripperMobArgs {
    /// Pixels N (a power of two, 8 to 32 is the useful range).
    #[arg(long, default_value_t = 16)]
    pub n: usize,
    /// Target profile.
    #[arg(long, value_enum, default_value = "a")]
    pub target: TargetArg,
    /// Target profile read from a file (N numbers). Overrides --target.
    #[arg(long, value_name = "FILE")]
    pub target_file: Option<PathBuf>,
    /// Periods of the fast sine over the N pixels.
    #[arg(long, default_value_t = 2)]
    pub waves: u32,
    /// Finest scale.
    #[arg(long, default_value_t = 1)]
    pub smin: u32,
    /// Coarsest scale (default: log2 N − 1).
    #[arg(long)]
    pub smax: Option<u32>,
    /// Height unit: the target is quantised to whole units of this size.
    #[arg(long, default_value_t = 0.5)]
    pub unit: f64,
    /// Horizon: cycles explored from the flat start.
    #[arg(long, default_value_t = 200)]
    pub horizon: usize,
    /// Refuse (exit 3) above this many states.
    #[arg(long, default_value_t = 200_000)]
    pub max_states: usize,
    /// The target part's state: `held` ("held" when the gripper is at rest, "free" otherwise)
    /// or `constant` (one state).
    #[arg(long, value_enum, default_value = "held")]
    pub target_state: TargetStateArg,
    /// Write the system even if the horizon cut it (states at the horizon keep no successors;
    /// the description says how many).
    #[arg(long)]
    pub allow_open: bool,
    /// Write the theory file here instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Print a JSON summary (states, transitions, critical-state labels) to standard output
    /// (use with --out).
    #[arg(long)]
    pub json: bool,
}

/// `catcheck bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// The benchmark.
    #[command(subcommand)]
    pub command: BenchCommand,
}

/// The benchmarks.
#[derive(Debug, Subcommand)]
pub enum BenchCommand {
    /// The gripper simulator: cycles per second on one thread and on all threads, against the
    /// NumPy reference (scripts/gripper_reference.py) run on the same parameters.
    Gripper(BenchGripperArgs),
}

/// `catcheck bench gripper`.
#[derive(Debug, Args)]
pub struct BenchGripperArgs {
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
