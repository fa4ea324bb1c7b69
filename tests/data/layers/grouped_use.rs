//! hasse may use the kernel only.
use crate::{
    construct,
    core::ObjId,
    search::iso::isomorphism,
};
