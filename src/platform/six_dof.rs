//! The 6-DOF platform as a box: per axis a symmetric position, velocity and acceleration
//! limit (`platform.limit.*`), kept by the output stage of [`crate::limits`]. The default
//! mechanism.

use super::mechanism::{Mechanism, Stage};
use crate::limits::{Envelope, OutputStage};
use crate::motion::{PlatformDemand, PlatformMotion};
use crate::params::{ParamError, ParamSource};
use crate::state_visit::{StateVisitor, VisitState};

/// The box of `platform.limit.*` (module documentation).
#[derive(Clone, Debug)]
pub struct SixDofBox {
    stage: OutputStage,
}

impl SixDofBox {
    /// Reads and checks `platform.limit.*`, `platform.planning.*`, the soft zone and the
    /// tracking bandwidth.
    pub fn new(src: &dyn ParamSource) -> Result<Self, ParamError> {
        Ok(SixDofBox {
            stage: OutputStage::new(Envelope::from_source(src)?),
        })
    }
}

impl Mechanism for SixDofBox {
    fn retune(&mut self, src: &dyn ParamSource) -> Result<(), ParamError> {
        self.stage.set_envelope(Envelope::from_source(src)?);
        Ok(())
    }
    fn command(&mut self, demand: &PlatformDemand, dt: f64) -> Stage {
        self.stage.command(demand, dt)
    }
    fn follow_rebased(&mut self, axes: [bool; 6]) {
        self.stage.follow_rebased(axes);
    }
    fn motion(&self) -> PlatformMotion {
        self.stage.motion()
    }
}

/// The FMU state is the stage's.
impl VisitState for SixDofBox {
    fn visit_state(&mut self, v: &mut dyn StateVisitor) {
        self.stage.visit_state(v)
    }
}
