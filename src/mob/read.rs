//! Reading theory files with the basic kinds and the kinds of this module: what every command
//! of `catcheck` reads. The readers of [`crate::theory`] of the same names, with
//! [`super::kinds`]; every read takes its limits, a [`Budget`], explicitly (its state limit,
//! [`Budget::states_limit`], bounds the transition systems and block models read).

use super::kinds;
use crate::budget::Budget;
use crate::theory::spec::NamedCategory;
use crate::theory::{Theory, TheoryError};
use std::path::Path;

/// [`crate::theory::parse_str_within`] with the basic and mob kinds.
pub fn parse_str_within(text: &str, file: &str, budget: &Budget) -> Result<Theory, TheoryError> {
    crate::theory::parse_str_within(text, file, &kinds(), budget)
}

/// [`crate::theory::load_file_within`] with the basic and mob kinds.
pub fn load_file_within(path: &Path, budget: &Budget) -> Result<Theory, TheoryError> {
    crate::theory::load_file_within(path, &kinds(), budget)
}

/// [`crate::theory::spec::resolve_theory_owned_within`] with the basic and mob kinds: the
/// category alone, moved out of the theory read.
pub fn resolve_theory_owned_within(
    spec: &str,
    budget: &Budget,
) -> Result<NamedCategory, TheoryError> {
    crate::theory::spec::resolve_theory_owned_within(spec, &kinds(), budget)
}

/// [`crate::theory::spec::resolve_theory_within`] with the basic and mob kinds.
pub fn resolve_theory_within(
    spec: &str,
    budget: &Budget,
) -> Result<(NamedCategory, Theory), TheoryError> {
    crate::theory::spec::resolve_theory_within(spec, &kinds(), budget)
}
