//! The platform: what the output stage keeps the command inside. One interface,
//! [`Mechanism`] (`mechanism.rs`), and one file per mechanism:
//!
//! - [`six_dof`]: the 6-DOF box of `platform.limit.*` (the default);
//! - [`fd301`]: the Force Dynamics 301 port (`fd301.enabled`), heave, roll and pitch.
//!
//! **A new mechanism** is a file here with its `impl Mechanism`, its variables file in
//! `modelDescription/variables/`, and one arm of [`build`] (docs/architecture.md).

pub mod fd301;
pub mod mechanism;
pub mod six_dof;

pub use mechanism::{Mechanism, Report, Stage};

use crate::params::{ParamError, ParamSource};
use crate::variables::names;

/// The mechanism the parameters select: the FD301 port with `fd301.enabled`, else the 6-DOF
/// box.
pub fn build(src: &dyn ParamSource) -> Result<Box<dyn Mechanism>, ParamError> {
    Ok(if src.boolean(names::fd301::ENABLED) {
        Box::new(fd301::Fd301::new(src)?)
    } else {
        Box::new(six_dof::SixDofBox::new(src)?)
    })
}
