//! Allowed: crate::mob in a comment, down the layers, inside the module.
use crate::construct::cyclic_group;
use crate::{core::ObjId, hasse};
use super::iso;
use self::inner::X;
use std::collections::HashMap;
macro_rules! m {
    () => {
        $crate::mob::x()
    };
}
pub fn f() -> &'static str {
    let _ = crate::hasse::covers();
    "crate::mob::Mob"
}
mod inner {
    pub struct X;
    use super::super::construct;
}
#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::ids;
}
