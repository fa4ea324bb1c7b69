//! `super::super` from count::exact is the crate root.
use super::helper;

use super::super::mob::Mob;
