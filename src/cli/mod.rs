//! Command dispatch and the exit-status convention.

use clap::Parser;

pub mod args;

/// The property holds.
pub const EXIT_HOLDS: i32 = 0;
/// The property does not hold.
pub const EXIT_FAILS: i32 = 1;
/// Input or usage error.
pub const EXIT_USAGE: i32 = 2;
/// Undecided within the limits.
#[allow(dead_code)]
pub const EXIT_UNDECIDED: i32 = 3;

/// An error of the command line: printed as `catcheck: <message>`, exit status 2.
#[derive(Debug)]
pub struct CliError(pub String);

impl<T: std::fmt::Display> From<T> for CliError {
    fn from(e: T) -> Self {
        CliError(e.to_string())
    }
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
        args::Command::Functors(a) => search::functors(a),
        args::Command::Iso(a) => search::iso(a),
        args::Command::Skeleton(a) => search::skeleton(a),
        args::Command::Equivalence(a) => search::equivalence(a),
        args::Command::Funcat(a) => search::funcat(a),
        args::Command::Verify(a) => search::verify(a),
        args::Command::Bench(b) => match b.command {
            args::BenchCommand::Axioms(a) => bench_axioms::run(a),
            args::BenchCommand::Iso(a) => bench_iso::run(a),
        },
    };
    match result {
        Ok(code) => code,
        Err(CliError(msg)) => {
            eprintln!("catcheck: {msg}");
            EXIT_USAGE
        }
    }
}

mod bench_axioms;
mod bench_iso;
mod check;
mod search;
