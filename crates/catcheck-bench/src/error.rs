//! Why a benchmark stopped without a result: every case is exit status 2, printed as
//! `catcheck-bench: <message>`.
//!
//! A wrong answer (catcheck's or a baseline's) is its own case: the benchmark then measured
//! nothing that can be trusted, and says which input and which tool disagreed.

use std::fmt;

/// Why a benchmark stopped.
#[derive(Debug)]
#[non_exhaustive]
pub enum BenchError {
    /// A flag's value is out of range or inconsistent with another flag.
    Usage(String),
    /// An answer failed its check: catcheck's or a baseline's answer is not the known one, or
    /// two constructions that must agree differ.
    WrongAnswer(String),
    /// The library refused an input or a computation (the message says which).
    Library(String),
    /// A baseline could not be run (not installed, failed, unreadable output).
    Baseline(String),
    /// Standard output or standard error could not be written (a full disk; a closed pipe is
    /// exit status 141 and no message, see `catcheck::status::write_stdout`).
    Output(catcheck::status::OutputError),
}

impl From<catcheck::status::OutputError> for BenchError {
    fn from(e: catcheck::status::OutputError) -> Self {
        BenchError::Output(e)
    }
}

impl fmt::Display for BenchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BenchError::Usage(m) | BenchError::Library(m) | BenchError::Baseline(m) => {
                f.write_str(m)
            }
            BenchError::WrongAnswer(m) => write!(f, "wrong answer: {m}"),
            BenchError::Output(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for BenchError {}

/// A library error, as [`BenchError::Library`].
pub fn library(e: impl fmt::Display) -> BenchError {
    BenchError::Library(e.to_string())
}
