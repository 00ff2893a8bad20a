//! The CNS-based control of \[P\] §4 (docs/algorithms.md §5.4): the adaptive washout
//! ([`super::adaptive`]) fed, instead of the vehicle's specific force and angular velocity,
//! with what the driver's central nervous system estimates of them — the CNS observer of the
//! vehicle stream (`crate::perception::observer`): f̂ = â − ĝ and ω̂, body aerospace axes,
//! m/s² and rad/s. Its parameters are the adaptive washout's (`adaptive.*`) and the CNS
//! model's (`cns.*`).

use super::adaptive::Adaptive;
use super::{Commanded, StepContext, Washout};
use crate::motion::{PlatformDemand, VehicleMotion};
use crate::params::{ParamError, ParamSource};
use crate::state_visit::{StateVisitor, VisitState};

/// The adaptive washout on the CNS estimate (module documentation).
#[derive(Clone, Debug)]
pub struct CnsBased(Adaptive);

impl CnsBased {
    /// Reads and checks the adaptive washout's parameters.
    pub fn new(src: &dyn ParamSource) -> Result<Self, ParamError> {
        Ok(CnsBased(Adaptive::new(src)?))
    }
}

impl Washout for CnsBased {
    fn retune(&mut self, src: &dyn ParamSource) -> Result<(), ParamError> {
        self.0.retune(src)
    }
    /// The vehicle's own motion is not used: the CNS estimate replaces it.
    fn step(&mut self, _vehicle: &VehicleMotion, ctx: &StepContext) -> PlatformDemand {
        self.0.step(&ctx.vehicle_cns.estimate(), ctx.dt)
    }
    fn rebase(&mut self, c: &Commanded) {
        self.0.rebase(c.motion, c.axes, c.dt)
    }
}

/// The FMU state is the adaptive washout's.
impl VisitState for CnsBased {
    fn visit_state(&mut self, v: &mut dyn StateVisitor) {
        self.0.visit_state(v)
    }
}
