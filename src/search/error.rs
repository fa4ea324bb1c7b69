//! The errors of the search layer.
//!
//! A search answers yes (with a witness the kernel accepted), no (with the reason) or undecided
//! (out of budget); those are [`super::iso::Decision`]s, not errors. An error is one of two
//! things: the caller gave something the search cannot use (a constraint functor that is not a
//! functor, a table too large to build), or an internal re-check failed: a witness the search
//! built was rejected by the kernel. The second is a defect of the search, never an answer; the
//! command line reports it as an internal error (exit status 2).

use crate::core::{BuildError, ThinError};
use std::fmt;

/// Why a search gave no answer.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum SearchError {
    /// A witness built by the search was rejected by the kernel (an internal error).
    WitnessRejected {
        /// What was rejected ("the isomorphism found", "a functor found", ...).
        what: &'static str,
        /// The kernel's reason.
        reason: String,
    },
    /// The functor given as `section_of` is not a functor from the target to the source.
    SectionNotAFunctor {
        /// The kernel's reason.
        reason: String,
    },
    /// A category the search needs could not be built (too many arrows or composable pairs).
    TooLarge(BuildError),
    /// An explicit thin category is too large to be read as a preorder.
    PreorderTooLarge(ThinError),
}

impl SearchError {
    /// Whether this is an internal error (a failed re-check) rather than a problem with the
    /// input.
    pub fn is_internal(&self) -> bool {
        matches!(self, SearchError::WitnessRejected { .. })
    }

    pub(crate) fn rejected(what: &'static str, reason: impl fmt::Display) -> Self {
        SearchError::WitnessRejected {
            what,
            reason: reason.to_string(),
        }
    }
}

impl fmt::Display for SearchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SearchError::WitnessRejected { what, reason } => write!(
                f,
                "internal error: {what} fails the kernel's check: {reason}"
            ),
            SearchError::SectionNotAFunctor { reason } => write!(
                f,
                "the functor is not a functor from the target to the source: {reason}"
            ),
            SearchError::TooLarge(e) => write!(f, "the category cannot be built: {e}"),
            SearchError::PreorderTooLarge(e) => {
                write!(f, "the category cannot be read as a preorder: {e}")
            }
        }
    }
}

impl std::error::Error for SearchError {}
