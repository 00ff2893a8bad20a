//! The signals that travel between the stages of the pipeline, all in the internal frame
//! (aerospace axes, SI units; see [`crate::frames`]).

use nalgebra::Vector3;

/// The vehicle's motion at the driver's head, as the washout algorithms take it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct VehicleMotion {
    /// Specific force f = a − g in vehicle body axes (x fwd, y right, z down), m/s².
    /// Level and at rest it is `[0, 0, −9.81]`.
    pub specific_force: Vector3<f64>,
    /// Body angular velocity [p, q, r], vehicle body axes, rad/s.
    pub angular_velocity: Vector3<f64>,
}

/// The platform motion an algorithm asks for, before the output stage limits it.
///
/// Positions are in the simulator's inertial frame (x fwd, y right, z down, origin at the
/// neutral position); attitude is the 3-2-1 Euler triple (φ, θ, ψ) of the platform.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlatformDemand {
    /// Translation S_I, m.
    pub position: Vector3<f64>,
    /// Its rate Ṡ_I, m/s.
    pub velocity: Vector3<f64>,
    /// Euler angles β_S = (φ, θ, ψ), rad.
    pub attitude: Vector3<f64>,
    /// Euler-angle rates β̇_S, rad/s.
    pub attitude_rate: Vector3<f64>,
}

/// The motion the platform is commanded to make, after the output stage: the demand with
/// its envelope applied, and the accelerations that motion implies.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlatformMotion {
    /// Translation, m (inertial, z down).
    pub position: Vector3<f64>,
    /// Velocity, m/s.
    pub velocity: Vector3<f64>,
    /// Acceleration S̈_I, m/s².
    pub acceleration: Vector3<f64>,
    /// Euler angles (φ, θ, ψ), rad.
    pub attitude: Vector3<f64>,
    /// Euler-angle rates, rad/s.
    pub attitude_rate: Vector3<f64>,
    /// Euler-angle accelerations, rad/s².
    pub attitude_acceleration: Vector3<f64>,
}

/// FMU-state serialisation: the dynamic state of the block (see `crate::state_visit`).
mod state_visit {
    use super::{PlatformDemand, PlatformMotion};
    use crate::state_visit::{StateVisitor, VisitState};

    impl VisitState for PlatformDemand {
        fn visit_state(&mut self, v: &mut dyn StateVisitor) {
            let PlatformDemand {
                position,
                velocity,
                attitude,
                attitude_rate,
            } = self;
            position.visit_state(v);
            velocity.visit_state(v);
            attitude.visit_state(v);
            attitude_rate.visit_state(v);
        }
    }

    impl VisitState for PlatformMotion {
        fn visit_state(&mut self, v: &mut dyn StateVisitor) {
            let PlatformMotion {
                position,
                velocity,
                acceleration,
                attitude,
                attitude_rate,
                attitude_acceleration,
            } = self;
            position.visit_state(v);
            velocity.visit_state(v);
            acceleration.visit_state(v);
            attitude.visit_state(v);
            attitude_rate.visit_state(v);
            attitude_acceleration.visit_state(v);
        }
    }
}
