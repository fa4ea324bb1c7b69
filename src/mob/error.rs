//! The errors of the checks on categories of mobility (Definitions 9-14, `catcheck mob` and
//! `catcheck robot`): typed, each saying what and where.
//!
//! An internal re-check that fails (a witness found by a search that the core then rejects) is
//! [`MobError::WitnessRejected`]; the command line reports it as an input/usage error (exit 2)
//! with its message, never as an answer.

use std::fmt;

/// Why a check on categories of mobility could not give an answer.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum MobError {
    /// A witness found here or by a search is rejected by the core (an internal error).
    WitnessRejected {
        /// What was found (`the section`, `the isomorphism`, ...).
        what: String,
        /// The core's counterexample.
        why: String,
    },
    /// A search below this module failed.
    Search(crate::search::SearchError),
    /// A projection given as a functor is not one.
    NotAFunctor {
        /// Onto which part (`robot`, `target`).
        part: &'static str,
        /// The core's counterexample.
        why: String,
    },
    /// The entries of a theory file do not give what the command needs.
    Input {
        /// What names the place (`file#entry`, `file`).
        at: String,
        /// What is wrong.
        message: String,
    },
    /// The skeleton is too large to draw.
    TooLargeToDraw {
        /// Its objects.
        objects: usize,
        /// The limit (`--dot-max`).
        max: usize,
    },
}

impl MobError {
    /// An input error at `at`.
    pub fn input(at: impl Into<String>, message: impl Into<String>) -> Self {
        MobError::Input {
            at: at.into(),
            message: message.into(),
        }
    }

    /// An internal re-check failure.
    pub fn rejected(what: impl Into<String>, why: impl Into<String>) -> Self {
        MobError::WitnessRejected {
            what: what.into(),
            why: why.into(),
        }
    }
}

impl fmt::Display for MobError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MobError::WitnessRejected { what, why } => write!(
                f,
                "internal error: {what} is rejected by the core: {why} (please report it)"
            ),
            MobError::Search(e) => write!(f, "{e}"),
            MobError::NotAFunctor { part, why } => {
                write!(f, "the projection onto the {part} is not a functor: {why}")
            }
            MobError::Input { at, message } => write!(f, "{at}: {message}"),
            MobError::TooLargeToDraw { objects, max } => write!(
                f,
                "the skeleton has {objects} objects, above the --dot-max limit of {max}: a drawing that large is unreadable; raise --dot-max to draw it anyway"
            ),
        }
    }
}

impl std::error::Error for MobError {}
