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
    /// Print the canonical form of a category (equal forms exactly for isomorphic categories).
    Canon(CanonArgs),
    /// Generate every category with n arrows, once up to isomorphism, and count them.
    Enumerate(EnumerateArgs),
    /// Benchmarks (each checks its answers and compares with a baseline in the same run).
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

/// `catcheck canon`.
#[derive(Debug, Args)]
pub struct CanonArgs {
    /// The category: `FILE#name` (theory file), or with `--format table` a table file (`FILE:K`
    /// for line K; without `:K` every line gets its canonical table).
    pub category: String,
    /// Input format.
    #[arg(long, value_enum, default_value = "theory")]
    pub format: Format,
    /// Machine output: one JSON object per category (JSON Lines).
    #[arg(long)]
    pub json: bool,
}

/// `catcheck enumerate`.
#[derive(Debug, Args)]
pub struct EnumerateArgs {
    /// The number of arrows (identities included).
    #[arg(long)]
    pub arrows: usize,
    /// Only categories with this many objects.
    #[arg(long)]
    pub objects: Option<usize>,
    /// Only skeletal categories (no two distinct isomorphic objects).
    #[arg(long)]
    pub skeletal: bool,
    /// Write every generated category to this file, one composition table per line.
    #[arg(long)]
    pub emit: Option<PathBuf>,
    /// Also compute the canonical form of every generated category and check that no two are
    /// equal, and that the skeleton of each is among the skeletal categories generated.
    #[arg(long)]
    pub verify: bool,
    /// Machine output: the last line is one JSON object.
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
    /// Canonical-form throughput against nauty's and Traces' canonical labelling (dreadnaut).
    Canon(BenchCanonArgs),
}

/// `catcheck bench canon`.
#[derive(Debug, Args)]
pub struct BenchCanonArgs {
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
    /// Machine output: the last line is one JSON object.
    #[arg(long)]
    pub json: bool,
}
