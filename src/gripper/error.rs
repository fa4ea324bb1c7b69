//! The errors of the gripper simulator: every rejection of a parameter or a target file, each
//! saying what was wrong and where.

use std::fmt;

/// A rejected parameter, target file or request.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum GripperError {
    /// `N` is not a power of two (or is too small or too large).
    BadPixelCount {
        /// The rejected value.
        n: usize,
        /// Why.
        why: String,
    },
    /// A scale parameter is out of range or the scales are out of order.
    BadScale {
        /// What is wrong, naming the flags.
        why: String,
    },
    /// Zero runs, zero cycles, a non-positive height unit, and similar.
    BadParameter {
        /// The parameter (as its flag).
        name: &'static str,
        /// Why.
        why: String,
    },
    /// A target file could not be used.
    BadTarget {
        /// The file.
        path: String,
        /// Where in the file (line and field), when it applies.
        location: Option<(usize, usize)>,
        /// What was expected and found.
        why: String,
    },
    /// A file could not be written or read.
    Io {
        /// The file.
        path: String,
        /// The system's message.
        why: String,
    },
    /// The parameters would overflow the exact integer arithmetic.
    TooLarge {
        /// What is too large.
        why: String,
    },
    /// The budget (`--timeout`, `--max-memory`, the stop flag) ran out before the work was
    /// done: undecided (exit status 3), nothing written.
    Undecided {
        /// How far it got, naming the limit that stopped it.
        why: String,
    },
}

impl fmt::Display for GripperError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GripperError::BadPixelCount { n, why } => write!(f, "--n {n}: {why}"),
            GripperError::BadScale { why } => write!(f, "{why}"),
            GripperError::BadParameter { name, why } => write!(f, "{name}: {why}"),
            GripperError::BadTarget {
                path,
                location: Some((line, field)),
                why,
            } => write!(f, "{path}: line {line}, value {field}: {why}"),
            GripperError::BadTarget {
                path,
                location: None,
                why,
            } => write!(f, "{path}: {why}"),
            GripperError::Io { path, why } => write!(f, "{path}: {why}"),
            GripperError::TooLarge { why } => write!(f, "too large: {why}"),
            GripperError::Undecided { why } => write!(f, "undecided: {why}"),
        }
    }
}

impl std::error::Error for GripperError {}
