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
    /// Find functors between two finite categories (count, list, or the first).
    Functors(FunctorsArgs),
    /// Decide whether two categories are isomorphic.
    Iso(IsoArgs),
    /// The skeleton of a category: isomorphism classes, representatives, retraction.
    Skeleton(SkeletonArgs),
    /// Decide whether two categories are equivalent (and whether isomorphic).
    Equivalence(EquivalenceArgs),
    /// Build the functor category Fun(A, B).
    Funcat(FuncatArgs),
    /// Re-check a certificate with the checking core only.
    Verify(VerifyArgs),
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
    /// catcheck's isomorphism test against nauty and Traces on the same pairs.
    Iso(BenchIsoArgs),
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

// ---- issue 4: search (functors, iso, skeleton, equivalence, funcat, verify, bench iso) ----

/// Search limits shared by the search commands.
#[derive(Debug, Args, Clone)]
pub struct BudgetArgs {
    /// Stop after this many search nodes (the answer is then "undecided", exit status 3).
    #[arg(long)]
    pub max_nodes: Option<u64>,
    /// Stop after this many seconds of wall-clock time (undecided, exit status 3).
    #[arg(long)]
    pub timeout: Option<f64>,
}

/// `catcheck functors`.
#[derive(Debug, Args)]
pub struct FunctorsArgs {
    /// The source category: `FILE#name`, `FILE`, or `FILE:K` with `--format table`.
    pub source: String,
    /// The target category.
    pub target: String,
    /// Input format of both categories.
    #[arg(long, value_enum, default_value = "theory")]
    pub format: Format,
    /// Print the exact number of functors.
    #[arg(long, group = "mode")]
    pub count: bool,
    /// Print every functor (JSON Lines with `--json`).
    #[arg(long, group = "mode")]
    pub all: bool,
    /// Print the first functor found (the default).
    #[arg(long, group = "mode")]
    pub first: bool,
    /// Fix an image: `X=Y` (object or arrow names; prefix `object:` or `arrow:` when a name
    /// is both). Repeatable.
    #[arg(long, value_name = "X=Y")]
    pub fix: Vec<String>,
    /// Only full functors (surjective on every hom-set).
    #[arg(long)]
    pub full: bool,
    /// Only faithful functors (injective on every hom-set).
    #[arg(long)]
    pub faithful: bool,
    /// Only functors bijective on objects.
    #[arg(long)]
    pub bijective_on_objects: bool,
    /// Only sections `s` of the functor entry `FILE#P` (`P: target → source`, `P ∘ s = Id`).
    #[arg(long, value_name = "FILE#P")]
    pub section_of: Option<String>,
    /// Stop listing or counting after this many functors (the count is then a lower bound:
    /// undecided, exit status 3).
    #[arg(long)]
    pub limit: Option<u64>,
    /// Search limits.
    #[command(flatten)]
    pub budget: BudgetArgs,
    /// Write the first functor found as a certificate.
    #[arg(long, value_name = "OUT.json")]
    pub certificate: Option<PathBuf>,
    /// Machine output.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck iso`.
#[derive(Debug, Args)]
pub struct IsoArgs {
    /// The first category: `FILE#name`, `FILE`, or `FILE:K` with `--format table`.
    pub left: String,
    /// The second category.
    pub right: String,
    /// Input format of both categories.
    #[arg(long, value_enum, default_value = "theory")]
    pub format: Format,
    /// Search limits.
    #[command(flatten)]
    pub budget: BudgetArgs,
    /// Write the isomorphism as a certificate.
    #[arg(long, value_name = "OUT.json")]
    pub certificate: Option<PathBuf>,
    /// Machine output.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck skeleton`.
#[derive(Debug, Args)]
pub struct SkeletonArgs {
    /// The category: `FILE#name`, `FILE`, or `FILE:K` with `--format table`.
    pub category: String,
    /// Input format.
    #[arg(long, value_enum, default_value = "theory")]
    pub format: Format,
    /// Write the skeleton as a theory file (with the source, the retraction and the inclusion
    /// for explicit categories).
    #[arg(long, value_name = "OUT.json")]
    pub emit: Option<PathBuf>,
    /// Write the equivalence of the category with its skeleton as a certificate.
    #[arg(long, value_name = "OUT.json")]
    pub certificate: Option<PathBuf>,
    /// Machine output.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck equivalence`.
#[derive(Debug, Args)]
pub struct EquivalenceArgs {
    /// A theory file holding the two categories (or `--left`, `--right`), or two category
    /// specs (`FILE#name`, `FILE`, `FILE:K`).
    #[arg(num_args = 1..=2, required = true)]
    pub files: Vec<String>,
    /// The entry of the file that is the first category.
    #[arg(long)]
    pub left: Option<String>,
    /// The entry of the file that is the second category.
    #[arg(long)]
    pub right: Option<String>,
    /// Input format.
    #[arg(long, value_enum, default_value = "theory")]
    pub format: Format,
    /// Search limits.
    #[command(flatten)]
    pub budget: BudgetArgs,
    /// Write the equivalence as a certificate.
    #[arg(long, value_name = "OUT.json")]
    pub certificate: Option<PathBuf>,
    /// Machine output.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck funcat`.
#[derive(Debug, Args)]
pub struct FuncatArgs {
    /// The source category A.
    pub source: String,
    /// The target category B.
    pub target: String,
    /// Input format of both categories.
    #[arg(long, value_enum, default_value = "theory")]
    pub format: Format,
    /// Refuse when Fun(A, B) has more objects (functors).
    #[arg(long, default_value_t = 10_000)]
    pub max_objects: u64,
    /// Refuse when Fun(A, B) has more arrows (natural transformations).
    #[arg(long, default_value_t = 200_000)]
    pub max_arrows: u64,
    /// Write Fun(A, B) as a theory file.
    #[arg(long, value_name = "OUT.json")]
    pub emit: Option<PathBuf>,
    /// Search limits.
    #[command(flatten)]
    pub budget: BudgetArgs,
    /// Machine output.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck verify`.
#[derive(Debug, Args)]
pub struct VerifyArgs {
    /// The certificate.
    pub certificate: PathBuf,
    /// Machine output.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck bench iso`.
#[derive(Debug, Args)]
pub struct BenchIsoArgs {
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
