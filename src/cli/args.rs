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
