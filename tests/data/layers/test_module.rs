//! count uses nothing; its unit tests may build inputs with construct, not with mob.

pub fn f() {}

#[cfg(test)]
mod tests {
    use crate::construct::cyclic_group;
    use crate::mob::Mob;
    use super::super::mob::scene;
}
