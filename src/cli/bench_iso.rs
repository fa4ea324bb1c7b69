//! `catcheck bench iso`.
use super::args::BenchIsoArgs;
use super::CliError;

/// Runs `catcheck bench iso`.
pub fn run(_a: BenchIsoArgs) -> Result<i32, CliError> {
    Err(CliError("not yet".into()))
}
