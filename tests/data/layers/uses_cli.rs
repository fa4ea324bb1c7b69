//! The library may not use the command line.
use crate::cli::args::Cli;
