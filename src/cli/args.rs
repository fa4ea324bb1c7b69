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
