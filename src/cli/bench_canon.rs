//! `catcheck bench canon` (written below).
use super::args::BenchCanonArgs;
use super::CliError;

/// Runs `catcheck bench canon`.
pub fn run(_a: BenchCanonArgs) -> Result<i32, CliError> {
    Err(CliError("not yet".into()))
}
