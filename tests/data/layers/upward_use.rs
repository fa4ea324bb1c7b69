//! A construction that looks up at mob (a comment naming crate::mob is no use).

use crate::mob::Mob;
