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
    /// The size of a category of mobility (objects, transitions, arrows, components, skeleton).
    Mob(MobArgs),
    /// Definitions 9-14 (control, hard, soft, critical states, effective, effectively soft).
    Robot(RobotArgs),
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

/// `catcheck mob`.
#[derive(Debug, Args)]
pub struct MobArgs {
    /// The theory file, or FILE#name for one entry (all category entries when no name is given).
    #[arg(required_unless_present = "block")]
    pub file: Option<String>,
    /// A block model instead of a file: N,SCALE or N,SCALE,BLOCKS (blocks default N/2^SCALE).
    #[arg(long, value_name = "N,S[,B]", conflicts_with = "file")]
    pub block: Option<String>,
    /// Refuse to build a transition system or block model with more states than this.
    #[arg(long, default_value_t = catcheck::mob::DEFAULT_MAX_STATES)]
    pub max_states: usize,
    /// Write the Hasse diagram of the skeleton in Graphviz DOT to this file (`-`: stdout).
    #[arg(long, value_name = "FILE")]
    pub dot: Option<String>,
    /// The largest skeleton drawn by --dot.
    #[arg(long, default_value_t = catcheck::mob::hasse::DEFAULT_MAX_DOT)]
    pub dot_max: usize,
    /// Machine output: the last line is one JSON object.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck robot`.
///
/// Exit status: 0 effectively soft (Def. 14; Def. 11 soft when the file has no target part),
/// 1 not, 2 input error, 3 undecided.
#[derive(Debug, Args)]
pub struct RobotArgs {
    /// The theory file holding one composite (FILE#name to pick one), or two categories and a
    /// functor between them (read as P_robot: composite → robot, with no target part).
    pub file: String,
    /// Refuse to build a transition system or block model with more states than this.
    #[arg(long, default_value_t = catcheck::mob::DEFAULT_MAX_STATES)]
    pub max_states: usize,
    /// Search nodes for the sections of Definition 9 (the count is a lower bound beyond).
    #[arg(long, default_value_t = 1_000_000)]
    pub max_section_nodes: u64,
    /// Search nodes of each isomorphism or equivalence search (undecided beyond).
    #[arg(long, default_value_t = 10_000_000)]
    pub max_nodes: u64,
    /// How many examples to name per line.
    #[arg(long, default_value_t = 3)]
    pub examples: usize,
    /// Machine output: the last line is one JSON object.
    #[arg(long)]
    pub json: bool,
}
