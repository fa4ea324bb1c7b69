//! `catcheck-bench`: catcheck's benchmarks, out of the shipped `catcheck` binary. Each
//! benchmark checks its answers and measures against its baseline in the same run, as
//! `catcheck bench SUB` did, with the same subcommands and flags:
//! `cargo run --release -p catcheck-bench -- SUB ...`.
//!
//! | file | benchmark |
//! |---|---|
//! | [`axioms`] | Light's associativity test against every triple |
//! | [`count`] | the count methods against Python's `math.comb` and GMP; CSV and SVG |
//! | [`iso`] | the isomorphism test against nauty and Traces |
//! | [`mob`] | the block model's moves by ranking against hashing |
//! | [`gripper`] | the simulator on one and on all threads against the NumPy reference |
//! | [`canon`] | canonical forms against nauty's and Traces' canonical labelling |
//!
//! Exit statuses ([`catcheck::status`]): 0 every check holds, 1 a check of `count` or `gripper`
//! fails, 2 a usage error, a wrong answer or a baseline that could not be run. Timings never
//! decide the exit status.

/// `println!` to standard output, returning `Result<(), BenchError>` instead of panicking: a
/// failed write is the benchmark's error (exit 2, or 141 for a closed pipe). Use as `outln!(...)?`.
macro_rules! outln {
    () => {
        catcheck::status::write_stdout(format_args!("\n")).map_err($crate::error::BenchError::from)
    };
    ($($arg:tt)*) => {
        catcheck::status::write_stdout(format_args!("{}\n", format_args!($($arg)*)))
            .map_err($crate::error::BenchError::from)
    };
}

/// `eprintln!` to standard error, returning `Result<(), BenchError>` (see [`outln!`]).
macro_rules! errln {
    ($($arg:tt)*) => {
        catcheck::status::write_stderr(format_args!("{}\n", format_args!($($arg)*)))
            .map_err($crate::error::BenchError::from)
    };
}

mod args;
mod axioms;
mod canon;
mod count;
mod error;
mod gripper;
mod iso;
mod mob;

use args::{BenchCommand, Cli};
use catcheck::status::{EXIT_HOLDS, EXIT_USAGE};
use clap::Parser;
use error::BenchError;

/// Prints one `--json` document (or JSON Lines record) of `catcheck-bench SUB` on standard
/// output: the keys of `body` and the two keys every document has, `command` (`"bench SUB"`, as
/// `catcheck bench SUB` was; it tells these documents from `catcheck`'s) and `catcheck_version`
/// ([`catcheck::VERSION`]). Keys are sorted. GUIDE.md, "JSON output", is the contract.
pub(crate) fn print_json(command: &str, body: serde_json::Value) -> Result<(), BenchError> {
    outln!("{}", catcheck::status::json_document(command, body))
}

/// The memory budget (`CATCHECK_MAX_MEMORY`, default half the physical memory): passing it is
/// exit status 3 with a message, not an abort (`catcheck::memory`).
#[global_allocator]
static ALLOC: catcheck::memory::Budget = catcheck::memory::Budget::new("catcheck-bench");

fn main() {
    if let Err(msg) = catcheck::memory::init() {
        let _ = catcheck::status::write_stderr(format_args!("catcheck-bench: {msg}\n"));
        std::process::exit(EXIT_USAGE);
    }
    // `catcheck-bench ... | head`: a closed stdout ends it quietly with status 141.
    catcheck::status::exit_quietly_on_closed_stdout();
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = match e.kind() {
                clap::error::ErrorKind::DisplayHelp | clap::error::ErrorKind::DisplayVersion => {
                    EXIT_HOLDS
                }
                _ => EXIT_USAGE,
            };
            // `--help >/dev/full`: the help is output like any other.
            std::process::exit(catcheck::status::printed("catcheck-bench", e.print(), code));
        }
    };
    let result: Result<i32, BenchError> = match cli.command {
        BenchCommand::Axioms(a) => axioms::run(a),
        BenchCommand::Count(a) => count::run(a),
        BenchCommand::Iso(a) => iso::run(a),
        BenchCommand::Mob(a) => mob::run(a),
        BenchCommand::Gripper(a) => gripper::run(a),
        BenchCommand::Canon(a) => canon::run(a),
    };
    let code = match result {
        Ok(code) => code,
        Err(e) => catcheck::status::report_error("catcheck-bench", &format_args!("{e}")),
    };
    let code = catcheck::status::finish("catcheck-bench", code);
    std::process::exit(code);
}
