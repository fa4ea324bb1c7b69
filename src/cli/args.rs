//! Every flag of every command, in one place.

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;
use std::time::Duration;

/// The largest `--timeout` any command accepts, in seconds (about 31.7 years).
pub const MAX_TIMEOUT_SECONDS: f64 = 1e9;

/// The one check of a `--timeout` value: a number of seconds from 0 to 1e9 (inclusive); the
/// message states that range (without the flag's name, which the caller or clap adds).
pub fn timeout_duration(t: f64) -> Result<Duration, String> {
    if t.is_finite() && (0.0..=MAX_TIMEOUT_SECONDS).contains(&t) {
        Ok(Duration::from_secs_f64(t.abs()))
    } else {
        Err(format!(
            "expected a number of seconds from 0 to 1e9, found {t}"
        ))
    }
}

/// The parser of every `--timeout` flag (clap's `value_parser`): [`timeout_duration`]'s range,
/// the value taken to the nanosecond ([`to_nanoseconds`]).
pub fn parse_timeout(s: &str) -> Result<f64, String> {
    let t: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("expected a number of seconds from 0 to 1e9, found {s:?}"))?;
    timeout_duration(t).map(|_| to_nanoseconds(t))
}

/// `t` seconds to the nanosecond, the clock's resolution (a positive `t` below 1 ns is 1 ns, so
/// that it stays a limit, not "no limit"): the value every message echoes, so that
/// `--timeout 1e-300` is echoed as `0.000000001`, not with 300 zeros. A value that is already
/// whole nanoseconds (up to the rounding of a float) is kept exactly as given.
pub fn to_nanoseconds(t: f64) -> f64 {
    if t == 0.0 {
        return t;
    }
    let rounded = (t * 1e9).round().max(1.0) / 1e9;
    if (rounded - t).abs() <= t * 1e-15 {
        t
    } else {
        rounded
    }
}

/// The parser of `--max-errors`: a whole number from 1 (a failing entry reports at least one
/// counterexample, so 0 would say nothing true).
pub fn parse_max_errors(s: &str) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(0) => Err(
            "expected a number of counterexamples from 1 up, found 0 (a failing entry \
             always reports at least one)"
                .into(),
        ),
        Ok(n) => Ok(n),
        Err(_) => Err(format!(
            "expected a number of counterexamples from 1 up, found {s:?}"
        )),
    }
}

/// `--timeout`'s help worded for one command: `#[command(mut_args(timeout_help("...")))]` on
/// the struct that flattens [`TimeLimit`] (`mut_args`, unlike `mut_arg`, keeps the arguments in
/// their order, which the completion scripts follow).
fn timeout_help(help: &'static str) -> impl FnMut(clap::Arg) -> clap::Arg {
    move |a| {
        if a.get_id() == "timeout" {
            a.help(help)
        } else {
            a
        }
    }
}

/// `--timeout SECONDS`, the one declaration of the flag: flattened (`#[command(flatten)]`) into
/// every command that has a time limit, [`BudgetArgs`] and [`StepBudgetArgs`] included. A
/// command words its help with [`timeout_help`]; its budget, the clock started, is
/// `TimeLimit::budget` (in `load.rs`), the one place where the flag becomes the library's
/// `Budget` (`--timeout 0`: no limit).
#[derive(Debug, Args, Clone, Copy, PartialEq)]
pub struct TimeLimit {
    /// Stop after this many seconds of wall-clock time (undecided, exit status 3). Default 600
    /// (GUIDE.md "Limits"); at most 1e9; 0 is no limit.
    #[arg(long, default_value_t = catcheck::search::budget::DEFAULT_TIMEOUT_SECS, value_parser = parse_timeout)]
    pub timeout: f64,
}

/// catcheck: verify finite categories exactly, and apply them to soft robotics.
///
/// Exit statuses: 0 the property holds, 1 it does not, 2 input or usage error, 3 undecided,
/// 141 standard output closed early. A file argument `-` reads standard input; an output file
/// `-` (`--emit -`, `--certificate -`, `--out -`) is standard output.
#[derive(Debug, Parser)]
#[command(name = "catcheck", version, about, long_about = None)]
pub struct Cli {
    /// The memory budget: bytes, or a number with K, M, G or T (powers of 1024), e.g. 512M, 4G.
    /// Wins over CATCHECK_MAX_MEMORY; default half the physical memory. Passing it is exit
    /// status 3 with "out of memory".
    #[arg(long, global = true, value_name = "SIZE", value_parser = catcheck::memory::parse_limit)]
    pub max_memory: Option<usize>,
    /// The command.
    #[command(subcommand)]
    pub command: Command,
}

/// The commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Check every entry of a theory file (or every line of a composition-table file).
    Check(CheckArgs),
    /// Count the states and transitions of the block model of Fig. 4E (exactly by default).
    Count(CountArgs),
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
    /// The gripper simulator of Section 3 (Fig. 4), its calibration, and the transition systems
    /// it generates.
    Gripper(GripperArgs),
    /// Moved: the benchmarks are the program `catcheck-bench`
    /// (`cargo run --release -p catcheck-bench -- SUB ...`); this only says so (exit status 2).
    #[command(hide = true, disable_help_flag = true)]
    Bench(MovedBenchArgs),
    /// The size of a category of mobility (objects, transitions, arrows, components, skeleton).
    Mob(MobArgs),
    /// Definitions 9-14 (control, hard, soft, critical states, effective, effectively soft).
    ///
    /// One line per definition: holds or not, with the witness or counterexample. Exit status:
    /// 0 effectively soft (Def. 14; Def. 11 soft when the file has no target part), 1 not,
    /// 2 input error, 3 undecided (a search budget ran out).
    Robot(RobotArgs),
    /// Print the canonical form of a category (equal forms exactly for isomorphic categories).
    Canon(CanonArgs),
    /// Generate every category with n arrows, once up to isomorphism, and count them.
    Enumerate(EnumerateArgs),
    /// Print a shell completion script (bash, zsh, fish, elvish, powershell) on standard output.
    Completions(CompletionsArgs),
    /// Print catcheck's man page (roff) on standard output.
    Man(ManArgs),
    /// The limit of a diagram (a functor entry D: J -> C), re-checked by the core.
    Limit(LimitArgs),
    /// The colimit of a diagram (a functor entry D: J -> C), re-checked by the core.
    Colimit(LimitArgs),
    /// The product of two objects of a category.
    Product(TwoArgs),
    /// The coproduct of two objects of a category.
    Coproduct(TwoArgs),
    /// The equalizer of two parallel arrows of a category.
    Equalizer(TwoArgs),
    /// The coequalizer of two parallel arrows of a category.
    Coequalizer(TwoArgs),
    /// The pullback of two arrows f: a -> c, g: b -> c of a category.
    Pullback(TwoArgs),
    /// The pushout of two arrows f: c -> a, g: c -> b of a category.
    Pushout(TwoArgs),
    /// The terminal object of a category.
    Terminal(OneArgs),
    /// The initial object of a category.
    Initial(OneArgs),
    /// Whether a functor (a monotone map, or between explicit categories) has a right or left
    /// adjoint.
    Adjoint(AdjointArgs),
    /// The pointwise left or right Kan extension of F: A -> C along K: A -> B, re-checked by
    /// the core.
    Kan(KanArgs),
}

/// `catcheck completions`.
#[derive(Debug, Args)]
pub struct CompletionsArgs {
    /// The shell: bash, zsh, fish, elvish or powershell.
    #[arg(value_enum, ignore_case = true)]
    pub shell: clap_complete::Shell,
}

/// `catcheck man`.
#[derive(Debug, Args)]
pub struct ManArgs {}

/// `catcheck check`.
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// The theory file (JSON), or a composition-table file with `--format table` (`-`:
    /// standard input).
    pub file: PathBuf,
    /// Input format.
    #[arg(long, value_enum, default_value = "theory")]
    pub format: Format,
    /// Associativity check: `generators` (Light's test) or `reference` (every triple).
    #[arg(long, value_enum, default_value = "generators")]
    pub assoc: AssocArg,
    /// How many counterexamples to report per entry (at least 1).
    #[arg(long, default_value_t = 3, value_parser = parse_max_errors)]
    pub max_errors: usize,
    /// Time and step limits (reading the file included).
    #[command(flatten)]
    pub budget: StepBudgetArgs,
    /// Machine output: one JSON object per entry (JSON Lines).
    #[arg(long)]
    pub json: bool,
}

/// The limits of the commands that check or build rather than search (`check`, `skeleton`):
/// a time limit and a limit on elementary steps (composites looked up).
#[derive(Debug, Args, Clone)]
#[command(mut_args(timeout_help(
    "Stop after this many seconds of wall-clock time, reading the input included \
     (undecided, exit status 3, saying how far it got); every phase reads the clock. \
     Default 600 (GUIDE.md \"Limits\"); at most 1e9; 0 is no limit",
)))]
pub struct StepBudgetArgs {
    /// Stop after about this many elementary steps (composites looked up, counted in blocks of
    /// 65,536): undecided, exit status 3, saying how far it got. No default limit.
    #[arg(long)]
    pub max_steps: Option<u64>,
    /// The time limit, `--timeout` (its help worded above).
    #[command(flatten)]
    pub time: TimeLimit,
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

// ---- search (functors, iso, skeleton, equivalence, funcat, verify) ----

/// Search limits shared by the search commands.
#[derive(Debug, Args, Clone)]
#[command(mut_args(timeout_help(
    "Stop after this many seconds of wall-clock time (undecided, exit status 3, saying \
     how far it got); every phase reads the clock. Default 600 (GUIDE.md \"Limits\"); at \
     most 1e9",
)))]
pub struct BudgetArgs {
    /// Stop after this many search nodes (the answer is then "undecided", exit status 3).
    #[arg(long)]
    pub max_nodes: Option<u64>,
    /// The time limit, `--timeout` (its help worded above).
    #[command(flatten)]
    pub time: TimeLimit,
}

/// `catcheck functors`. A category is `FILE#name`, `FILE` or `FILE:K`; `-` as FILE (`-#name`)
/// reads standard input.
#[derive(Debug, Args)]
pub struct FunctorsArgs {
    /// The source category: `FILE#name`, `FILE`, or `FILE:K` with `--format table`.
    #[arg(allow_hyphen_values = true)]
    pub source: String,
    /// The target category.
    #[arg(allow_hyphen_values = true)]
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
    #[arg(long, value_name = "FILE#P", allow_hyphen_values = true)]
    pub section_of: Option<String>,
    /// Stop listing or counting after this many functors (the count is then a lower bound:
    /// undecided, exit status 3); at least 1.
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    pub limit: Option<u64>,
    /// Search limits.
    #[command(flatten)]
    pub budget: BudgetArgs,
    /// Write the first functor found as a certificate (`-`: standard output).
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
    #[arg(allow_hyphen_values = true)]
    pub left: String,
    /// The second category.
    #[arg(allow_hyphen_values = true)]
    pub right: String,
    /// Input format of both categories.
    #[arg(long, value_enum, default_value = "theory")]
    pub format: Format,
    /// Search limits.
    #[command(flatten)]
    pub budget: BudgetArgs,
    /// Write the isomorphism as a certificate (`-`: standard output).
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
    #[arg(allow_hyphen_values = true)]
    pub category: String,
    /// Input format.
    #[arg(long, value_enum, default_value = "theory")]
    pub format: Format,
    /// Write the skeleton as a theory file (with the source, the retraction and the inclusion
    /// for explicit categories; `-`: standard output).
    #[arg(long, value_name = "OUT.json")]
    pub emit: Option<PathBuf>,
    /// Write the equivalence of the category with its skeleton as a certificate (`-`: standard
    /// output).
    #[arg(long, value_name = "OUT.json")]
    pub certificate: Option<PathBuf>,
    /// Time and step limits (reading the file included).
    #[command(flatten)]
    pub budget: StepBudgetArgs,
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
    /// Write the equivalence as a certificate (`-`: standard output).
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
    #[arg(allow_hyphen_values = true)]
    pub source: String,
    /// The target category B.
    #[arg(allow_hyphen_values = true)]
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
    /// Write Fun(A, B) as a theory file (`-`: standard output).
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
#[command(mut_args(timeout_help(
    "Stop after this many seconds of wall-clock time, reading included (undecided, exit \
     status 3, saying how far it got). Default 600 (GUIDE.md \"Limits\"); at most 1e9; 0 is \
     no limit",
)))]
pub struct VerifyArgs {
    /// The certificate.
    pub certificate: PathBuf,
    /// The time limit, `--timeout` (its help worded above).
    #[command(flatten)]
    pub time: TimeLimit,
    /// Machine output.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck bench ...`: the arguments, kept only to name the new command in the message.
#[derive(Debug, Args)]
pub struct MovedBenchArgs {
    /// Everything after `bench`.
    #[arg(trailing_var_arg = true, allow_hyphen_values = true, num_args = 0..)]
    pub rest: Vec<String>,
}

// ---- categories of mobility (catcheck mob, catcheck robot) ----

/// `catcheck mob`.
#[derive(Debug, Args)]
#[command(mut_args(timeout_help(
    "Stop after this many seconds of wall-clock time (undecided, exit status 3, saying \
     which phase and how far it got). Default 600 (GUIDE.md \"Limits\"); at most 1e9",
)))]
pub struct MobArgs {
    /// The theory file, or FILE#name for one entry (all category entries when no name is given).
    #[arg(required_unless_present = "block", allow_hyphen_values = true)]
    pub file: Option<String>,
    /// A block model instead of a file: N,SCALE or N,SCALE,BLOCKS (blocks default N/2^SCALE).
    #[arg(long, value_name = "N,S[,B]", conflicts_with = "file")]
    pub block: Option<String>,
    /// Refuse to build a transition system or block model with more states than this.
    #[arg(long, default_value_t = catcheck::mob::DEFAULT_MAX_STATES)]
    pub max_states: usize,
    /// Write the Hasse diagram of the skeleton (of an explicit category: its generating arrows)
    /// in Graphviz DOT to this file (`-`: stdout).
    #[arg(long, value_name = "FILE")]
    pub dot: Option<String>,
    /// The largest skeleton (objects), or explicit category (arrows), drawn by --dot.
    #[arg(long, default_value_t = catcheck::mob::hasse::DEFAULT_MAX_DOT)]
    pub dot_max: usize,
    /// The time limit, `--timeout` (its help worded above).
    #[command(flatten)]
    pub time: TimeLimit,
    /// Machine output: one JSON document on standard output.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck robot`.
///
/// Exit status: 0 effectively soft (Def. 14; Def. 11 soft when the file has no target part),
/// 1 not, 2 input error, 3 undecided.
#[derive(Debug, Args)]
#[command(mut_args(timeout_help(
    "Seconds of wall-clock time for all the isomorphism and equivalence searches together \
     (undecided beyond). Default 600 (GUIDE.md \"Limits\")",
)))]
pub struct RobotArgs {
    /// The theory file holding one composite (FILE#name to pick one), or two categories and a
    /// functor between them (read as P_robot: composite → robot, with no target part).
    #[arg(allow_hyphen_values = true)]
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
    /// The time limit, `--timeout` (its help worded above).
    #[command(flatten)]
    pub time: TimeLimit,
    /// How many examples to name per line.
    #[arg(long, default_value_t = 3)]
    pub examples: usize,
    /// Definition 12: `isomorphic` (docs/semantics.md: Mob from c is isomorphic to the target's Mob from
    /// P_target(c)) or `through-projection` (P_target itself restricts to an isomorphism).
    #[arg(long, value_enum, default_value = "isomorphic")]
    pub critical: CriticalArg,
    /// Machine output: one JSON document on standard output.
    #[arg(long)]
    pub json: bool,
}

/// The reading of Definition 12 (`catcheck robot --critical`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum CriticalArg {
    /// Any isomorphism of the two categories (docs/semantics.md).
    Isomorphic,
    /// The projection onto the target restricts to an isomorphism.
    ThroughProjection,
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
    /// Target profile (TARGET A or B; `a`, `A`, `b`, `B`): A = sin(2πx/N·w), B = 0.8·(sin(2πx/N·w/2) + sin(2πx/N·w)).
    #[arg(long, value_enum, ignore_case = true, default_value = "a")]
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
    /// paper's crossovers (`catcheck gripper calibrate`, GUIDE.md).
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
#[command(mut_args(timeout_help(
    "Stop after this many seconds of wall-clock time (undecided, exit status 3, saying how \
     many runs were done; no file is written). Default 600 (GUIDE.md \"Limits\"); at most \
     1e9; 0 is no limit",
)))]
pub struct GripperSimulateArgs {
    /// The model.
    #[command(flatten)]
    pub model: GripperModelArgs,
    /// Runs, seed, threads.
    #[command(flatten)]
    pub run: GripperRunArgs,
    /// Write the CSV to this file instead of standard output (`-`: standard output).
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
    /// The time limit, `--timeout` (its help worded above).
    #[command(flatten)]
    pub time: TimeLimit,
}

/// `catcheck gripper fig4`.
#[derive(Debug, Args)]
#[command(mut_args(timeout_help(
    "Stop after this many seconds of wall-clock time (undecided, exit status 3, saying how \
     many runs were done; no file is written). Default 600 (GUIDE.md \"Limits\"); at most \
     1e9; 0 is no limit",
)))]
pub struct GripperFig4Args {
    /// Output directory (created if missing; not `-`).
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
    /// The time limit, `--timeout` (its help worded above).
    #[command(flatten)]
    pub time: TimeLimit,
}

/// `catcheck gripper calibrate`.
#[derive(Debug, Args)]
#[command(mut_args(timeout_help(
    "Stop after this many seconds of wall-clock time (undecided, exit status 3, saying how \
     many runs were done; no file is written). Default 600 (GUIDE.md \"Limits\"); at most \
     1e9; 0 is no limit",
)))]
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
    /// The time limit, `--timeout` (its help worded above).
    #[command(flatten)]
    pub time: TimeLimit,
}

/// `catcheck gripper accuracy`.
#[derive(Debug, Args)]
pub struct GripperAccuracyArgs {
    /// Output directory (created if missing; not `-`).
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
#[command(mut_args(timeout_help(
    "Stop after this many seconds of wall-clock time (undecided, exit status 3, saying \
     how far the exploration got). Default 600 (GUIDE.md \"Limits\"); at most 1e9",
)))]
pub struct GripperMobArgs {
    /// Pixels N (a power of two, 8 to 32 is the useful range).
    #[arg(long, default_value_t = 16)]
    pub n: usize,
    /// Target profile (TARGET A or B; either case).
    #[arg(long, value_enum, ignore_case = true, default_value = "a")]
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
    /// The time limit, `--timeout` (its help worded above).
    #[command(flatten)]
    pub time: TimeLimit,
    /// The target part's state: `held` ("held" when the gripper is at rest, "free" otherwise)
    /// or `constant` (one state).
    #[arg(long, value_enum, default_value = "held")]
    pub target_state: TargetStateArg,
    /// Write the system even if the horizon cut it (states at the horizon keep no successors;
    /// the description says how many).
    #[arg(long)]
    pub allow_open: bool,
    /// Write the theory file to this file instead of standard output (`-`: standard output).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Print a JSON summary (states, transitions, critical-state labels) to standard output
    /// (use with --out).
    #[arg(long)]
    pub json: bool,
}

// ---- canonical forms and enumeration (canon, enumerate) ----

/// `catcheck canon`.
#[derive(Debug, Args)]
pub struct CanonArgs {
    /// The category: `FILE#name` (theory file), or with `--format table` a table file (`FILE:K`
    /// for line K; without `:K` every line gets its canonical table).
    #[arg(allow_hyphen_values = true)]
    pub category: String,
    /// Input format.
    #[arg(long, value_enum, default_value = "theory")]
    pub format: Format,
    /// Machine output: one JSON object per category (JSON Lines).
    #[arg(long)]
    pub json: bool,
    /// Print the SmallCategories database's form instead: the lexicographically least table of
    /// the class with the identities first (arrows `0..k`), a line of its file
    /// `database/cats<n>-<k>.txt`.
    #[arg(long)]
    pub lexmin: bool,
    /// Search limits (`--max-nodes`: tree nodes of the canonical search, default 10,000,000;
    /// `--timeout` counts from before the input is read).
    #[command(flatten)]
    pub budget: BudgetArgs,
}

/// `catcheck enumerate`.
#[derive(Debug, Args)]
#[command(subcommand_negates_reqs = true, args_conflicts_with_subcommands = true)]
pub struct EnumerateArgs {
    /// `merge FILES...`: sum the parts of a split run.
    #[command(subcommand)]
    pub command: Option<EnumerateCommand>,
    /// The number of arrows (identities included).
    #[arg(long, required = true)]
    pub arrows: Option<usize>,
    /// Worker threads (default: all cores); the output is the same for every number.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Run only part RES of MOD (0 <= RES < MOD; nauty geng's convention): the parts of a cell
    /// are disjoint, their union is the cell, and `enumerate merge` sums their `--json` files.
    #[arg(long, value_name = "RES/MOD")]
    pub part: Option<catcheck::enumerate::split::Part>,
    /// Only categories with this many objects.
    #[arg(long)]
    pub objects: Option<usize>,
    /// Only skeletal categories (no two distinct isomorphic objects).
    #[arg(long)]
    pub skeletal: bool,
    /// Write every generated category to this file, one composition table per line (`-`:
    /// standard output).
    #[arg(long)]
    pub emit: Option<PathBuf>,
    /// Also compute the canonical form of every generated category and check that no two are
    /// equal, and that the skeleton of each is among the skeletal categories generated.
    #[arg(long)]
    pub verify: bool,
    /// Machine output: exactly one JSON object on standard output (no table).
    #[arg(long)]
    pub json: bool,
    /// Time and node limits (undecided beyond, exit status 3, saying how far it got).
    #[command(flatten)]
    pub budget: BudgetArgs,
    /// Instead of listing the classes, check the labelled count (a plain backtracking over
    /// composition tables on the arrows 0..n-1) against the sum of n!/|Aut(C)| over the classes
    /// generated, per object number; exit status 0 when they agree, 1 when not.
    #[arg(long, conflicts_with_all = ["skeletal", "emit", "verify"])]
    pub labelled_check: bool,
}

/// The subcommands of `catcheck enumerate`.
#[derive(Debug, Subcommand)]
pub enum EnumerateCommand {
    /// Sum the `--json` outputs of the parts `0/MOD .. MOD-1/MOD` of one cell into the counts of
    /// the whole cell; refuses (exit 2) a missing, duplicated or mismatched part.
    Merge(MergeArgs),
}

/// `catcheck enumerate merge`.
#[derive(Debug, Args)]
#[command(mut_args(timeout_help(
    "Wall-clock limit in seconds for reading the parts (undecided beyond, exit status 3; \
     0 is no limit)",
)))]
pub struct MergeArgs {
    /// The `--json` outputs of the parts, one file each.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Machine output: one JSON document on standard output.
    #[arg(long)]
    pub json: bool,
    /// The time limit, `--timeout` (its help worded above).
    #[command(flatten)]
    pub time: TimeLimit,
}

/// `catcheck limit` and `catcheck colimit`.
#[derive(Debug, Args)]
pub struct LimitArgs {
    /// The diagram: `FILE#D`, a functor entry `D: J → C` of a theory file.
    #[arg(allow_hyphen_values = true)]
    pub diagram: String,
    /// Search limits (explicit categories; a thin one is answered on its bitsets).
    #[command(flatten)]
    pub budget: BudgetArgs,
    /// Machine output.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck product`, `coproduct`, `equalizer`, `coequalizer`, `pullback`, `pushout`.
#[derive(Debug, Args)]
pub struct TwoArgs {
    /// The category: `FILE#C`, or `FILE` when the file holds one category.
    #[arg(allow_hyphen_values = true)]
    pub category: String,
    /// The first object (product, coproduct) or arrow (equalizer, coequalizer, pullback,
    /// pushout) of the category, by name.
    pub first: String,
    /// The second.
    pub second: String,
    /// Search limits (explicit categories; a thin one is answered on its bitsets).
    #[command(flatten)]
    pub budget: BudgetArgs,
    /// Machine output.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck terminal` and `catcheck initial`.
#[derive(Debug, Args)]
pub struct OneArgs {
    /// The category: `FILE#C`, or `FILE` when the file holds one category.
    #[arg(allow_hyphen_values = true)]
    pub category: String,
    /// Search limits (explicit categories; a thin one is answered on its bitsets).
    #[command(flatten)]
    pub budget: BudgetArgs,
    /// Machine output.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck adjoint`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("side").required(true).args(["right", "left"])))]
pub struct AdjointArgs {
    /// The functor: `FILE#F`, a functor entry between thin categories (a monotone map) or
    /// between explicit categories.
    #[arg(allow_hyphen_values = true)]
    pub functor: String,
    /// Decide whether it has a right adjoint `G` (`F p ≤ q ⟺ p ≤ G q`; explicit: a universal
    /// arrow `ε_d: F G d → d` at every `d`).
    #[arg(long)]
    pub right: bool,
    /// Decide whether it has a left adjoint `G` (`G q ≤ p ⟺ q ≤ F p`; explicit: a universal
    /// arrow `η_d: d → F G d` at every `d`).
    #[arg(long)]
    pub left: bool,
    /// The budget (the clock starts before the file is read).
    #[command(flatten)]
    pub budget: BudgetArgs,
    /// Machine output.
    #[arg(long)]
    pub json: bool,
}

/// `catcheck kan`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("side").required(true).args(["right", "left"])))]
pub struct KanArgs {
    /// The functor to extend along: `FILE#K`, a functor entry `K: A → B`.
    #[arg(allow_hyphen_values = true)]
    pub along: String,
    /// The functor to extend: `FILE#F`, a functor entry `F: A → C` (the same `A`: the same
    /// entry of the same file).
    #[arg(allow_hyphen_values = true)]
    pub functor: String,
    /// The left Kan extension `Lan_K F` (pointwise colimits over `(K ↓ b)`).
    #[arg(long)]
    pub left: bool,
    /// The right Kan extension `Ran_K F` (pointwise limits over `(b ↓ K)`).
    #[arg(long)]
    pub right: bool,
    /// The budget of the comma categories and the pointwise searches together (the clock
    /// starts before the files are read).
    #[command(flatten)]
    pub budget: BudgetArgs,
    /// Machine output.
    #[arg(long)]
    pub json: bool,
}
