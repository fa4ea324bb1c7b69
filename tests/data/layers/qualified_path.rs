//! Qualified paths, no `use`.

pub fn draw(p: &crate::gripper::Params) -> String {
    let r = crate::gripper::simulate(p);
    format!("{}", crate::gripper::name(&r))
}
