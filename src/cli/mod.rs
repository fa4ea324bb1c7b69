//! Command dispatch and the exit-status convention.

use clap::Parser;

pub mod args;

pub use catcheck::status::{EXIT_FAILS, EXIT_HOLDS, EXIT_UNDECIDED, EXIT_USAGE};

/// An error of the command line: printed as `catcheck: <message>`, exit status 2.
#[derive(Debug)]
pub struct CliError(pub String);

impl<T: std::fmt::Display> From<T> for CliError {
    fn from(e: T) -> Self {
        CliError(e.to_string())
    }
}

/// The message of `catcheck bench ...`: the benchmarks are the program `catcheck-bench` now,
/// with the same subcommands and flags.
fn moved_bench(rest: &[String]) -> CliError {
    let args = if rest.is_empty() {
        "SUB ...".to_string()
    } else {
        rest.join(" ")
    };
    CliError(format!(
        "the benchmarks moved out of catcheck into their own program: run \
         `cargo run --release -p catcheck-bench -- {args}` (subcommands: axioms, count, iso, \
         mob, gripper, canon)"
    ))
}

/// Parses the command line and runs the command; returns the exit status.
pub fn run() -> i32 {
    let cli = match args::Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = match e.kind() {
                clap::error::ErrorKind::DisplayHelp | clap::error::ErrorKind::DisplayVersion => 0,
                _ => EXIT_USAGE,
            };
            let _ = e.print();
            return code;
        }
    };
    let result: Result<i32, CliError> = match cli.command {
        args::Command::Check(a) => check::run(a),
        args::Command::Count(a) => count::run(a),
        args::Command::Mob(a) => mob::run(a),
        args::Command::Robot(a) => robot::run(a),
        args::Command::Functors(a) => search::functors(a),
        args::Command::Iso(a) => search::iso(a),
        args::Command::Skeleton(a) => search::skeleton(a),
        args::Command::Equivalence(a) => search::equivalence(a),
        args::Command::Funcat(a) => search::funcat(a),
        args::Command::Verify(a) => search::verify(a),
        args::Command::Gripper(a) => gripper::run(a),
        args::Command::Bench(a) => Err(moved_bench(&a.rest)),
        args::Command::Canon(a) => canon::run(a),
        args::Command::Enumerate(a) => enumerate::run(a),
    };
    match result {
        Ok(code) => code,
        Err(CliError(msg)) => {
            eprintln!("catcheck: {msg}");
            EXIT_USAGE
        }
    }
}

mod canon;
mod check;
mod count;
mod enumerate;
mod gripper;
mod mob;
mod robot;
mod search;
