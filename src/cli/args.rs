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
    /// Benchmarks that check their answers and measure against a baseline in the same run.
    Bench(BenchArgs),
    /// Count the states and transitions of the block model of Fig. 4E (exactly by default).
    Count(CountArgs),
}

/// `catcheck bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Which benchmark.
    #[command(subcommand)]
    pub command: BenchCommand,
}

/// The benchmarks.
#[derive(Debug, Subcommand)]
pub enum BenchCommand {
    /// Axiom checks on large explicit categories: Light's test against every triple.
    Axioms(BenchAxiomsArgs),
    /// Speed against accuracy of the count methods, against Python's math.comb (and GMP).
    Count(BenchCountArgs),
}

/// `catcheck bench axioms`.
#[derive(Debug, Args)]
pub struct BenchAxiomsArgs {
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

/// `catcheck count`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("which_scales").required(true).args(["scale", "all_scales"])))]
pub struct CountArgs {
    /// N, the number of pixels: a power of two, 1 ..= 2^40.
    #[arg(long)]
    pub n: u64,
    /// S, the scale: M = N / 2^S areas (0 ..= log2 N).
    #[arg(long)]
    pub scale: Option<u32>,
    /// Every scale from 0 to log2 N, as a table (JSON Lines with --json).
    #[arg(long)]
    pub all_scales: bool,
    /// B, the number of blocks (default: B = M at each scale, as in the paper).
    #[arg(long)]
    pub blocks: Option<u64>,
    /// Counting method.
    #[arg(long, value_enum, default_value = "exact")]
    pub method: CountMethodArg,
    /// Machine output: one JSON object (one per line with --all-scales); exact counts are
    /// strings of decimal digits.
    #[arg(long)]
    pub json: bool,
}

/// Counting method of `catcheck count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum CountMethodArg {
    /// Big integers: prime factorisation and a balanced product tree.
    Exact,
    /// Floating-point product with a proven error bound; refuses on overflow.
    F64,
    /// Log-gamma estimate with an error bound.
    Lgamma,
}

/// `catcheck bench count`.
#[derive(Debug, Args)]
pub struct BenchCountArgs {
    /// Smallest N as log2 N (scale 0: M = B = N).
    #[arg(long, default_value_t = 4, value_parser = clap::value_parser!(u32).range(0..=26))]
    pub min_log2_n: u32,
    /// Largest N as log2 N (the full range is 22; Python needs ~30 s at 20).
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
