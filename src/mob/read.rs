//! Reading theory files with the basic kinds and the kinds of this module: what every command
//! of `catcheck` reads. The functions of [`crate::theory`] of the same names, with
//! [`super::kinds`] of the given (or default) [`MobOptions`].

use super::{kinds, MobOptions};
use crate::budget::Budget;
use crate::theory::spec::NamedCategory;
use crate::theory::{Theory, TheoryError};
use std::path::Path;

/// [`crate::theory::parse_str`] with the basic and mob kinds, default options.
pub fn parse_str(text: &str, file: &str) -> Result<Theory, TheoryError> {
    crate::theory::parse_str(text, file, &kinds(&MobOptions::default()))
}

/// [`crate::theory::load_file`] with the basic and mob kinds, default options.
pub fn load_file(path: &Path) -> Result<Theory, TheoryError> {
    load_file_with(path, &MobOptions::default())
}

/// [`crate::theory::load_file`] with the basic and mob kinds and `opts`.
pub fn load_file_with(path: &Path, opts: &MobOptions) -> Result<Theory, TheoryError> {
    crate::theory::load_file(path, &kinds(opts))
}

/// [`crate::theory::spec::resolve_theory_owned`] with the basic and mob kinds, default options:
/// the category alone, moved out of the theory read.
pub fn resolve_theory_owned(spec: &str) -> Result<NamedCategory, TheoryError> {
    crate::theory::spec::resolve_theory_owned(spec, &kinds(&MobOptions::default()))
}

/// [`crate::theory::spec::resolve_theory`] with the basic and mob kinds, default options.
pub fn resolve_theory(spec: &str) -> Result<(NamedCategory, Theory), TheoryError> {
    crate::theory::spec::resolve_theory(spec, &kinds(&MobOptions::default()))
}

/// [`parse_str`] within `budget` ([`crate::theory::parse_str_within`]).
pub fn parse_str_within(text: &str, file: &str, budget: &Budget) -> Result<Theory, TheoryError> {
    crate::theory::parse_str_within(text, file, &kinds(&MobOptions::default()), budget)
}

/// [`load_file_with`] within `budget` ([`crate::theory::load_file_within`]).
pub fn load_file_within(
    path: &Path,
    opts: &MobOptions,
    budget: &Budget,
) -> Result<Theory, TheoryError> {
    crate::theory::load_file_within(path, &kinds(opts), budget)
}

/// [`resolve_theory_owned`] read within `budget`.
pub fn resolve_theory_owned_within(
    spec: &str,
    budget: &Budget,
) -> Result<NamedCategory, TheoryError> {
    crate::theory::spec::resolve_theory_owned_within(spec, &kinds(&MobOptions::default()), budget)
}

/// [`resolve_theory`] read within `budget`.
pub fn resolve_theory_within(
    spec: &str,
    budget: &Budget,
) -> Result<(NamedCategory, Theory), TheoryError> {
    crate::theory::spec::resolve_theory_within(spec, &kinds(&MobOptions::default()), budget)
}
