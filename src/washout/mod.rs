//! The motion-cueing (washout) algorithms: vehicle motion in, platform demand out.
//!
//! Every algorithm has the same shape (see `classical` for the model):
//! - `new(&dyn ParamSource) -> Result<Self, ParamError>` reads and checks its parameters
//!   (named `classical.*`, `adaptive.*`, `optimal.*`, `mpc.*`) and designs its coefficients;
//! - `retune(&dyn ParamSource) -> Result<(), ParamError>` applies changed tunable parameters
//!   at a communication point, keeping the state;
//! - `step(&mut self, &VehicleMotion, dt) -> PlatformDemand` advances by one internal step
//!   `dt ≤ solver.maxStep` (s) and allocates nothing.
//!
//! Inputs and outputs are in the internal frame of [`crate::frames`].

pub mod adaptive;
pub mod classical;
pub mod mpc;
pub mod optimal;
pub mod qp;
pub mod riccati;
