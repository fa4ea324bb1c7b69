//! `catcheck check`.
use super::args::CheckArgs;
use super::CliError;

/// Runs `catcheck check`.
pub fn run(_a: CheckArgs) -> Result<i32, CliError> {
    Err(CliError("not yet".into()))
}
