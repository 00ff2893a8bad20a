//! What the vehicle model gives → what the pipeline takes; the vehicle's reference point →
//! the driver's head (docs/vehicle.md).
//!
//! A vehicle model outputs the motion of its reference point (usually its centre of gravity,
//! CG) in whatever form it has: accelerations or velocities, body rates or Euler-angle rates,
//! Euler angles or a quaternion. The pipeline takes the motion *at the driver's head*: body
//! acceleration a (kinematic or specific force, `vehicle.accelerationKind`), body angular
//! velocity ω, roll φ and pitch θ ([`Inputs`]). [`Converter`] turns the one into the other at
//! the start of every communication step, before anything else sees the inputs.
//!
//! # Frame
//!
//! Every vector here is in the axes the user chose with `frame` (body axes for accelerations,
//! rates and `vehicle.headPosition`; inertial axes for an inertial velocity), and the Euler
//! angles are the 3-2-1 angles of that frame. ISO 8855 and aerospace axes differ by a proper
//! rotation (180° about x), under which cross products, T_S⁻¹ and L_IS keep their form, so
//! the same equations hold in both frames (a unit test checks it) and the result goes on to
//! the pipeline's one frame conversion unchanged.
//!
//! # Equations (SI units)
//!
//! 1. Attitude. `eulerAngles`: (φ, θ, ψ) = `vehicle.attitude.roll/pitch/yaw`. `quaternion`:
//!    q = (w, x, y, z), normalised, rotates body vectors into inertial axes (the rotation
//!    L_IS of [`crate::frames::body_to_inertial`]); the 3-2-1 angles are
//!    `φ = atan2(2(wx + yz), 1 − 2(x² + y²))`, `θ = asin(2(wy − zx))`,
//!    `ψ = atan2(2(wz + xy), 1 − 2(y² + z²))`. A quaternion of norm below 0.5 is no
//!    attitude: the last good one is kept.
//! 2. Body rates. `bodyRates`: ω = `vehicle.angularVelocity`. `eulerRates`: the 3-2-1
//!    kinematics ω = T_S⁻¹(φ, θ) β̇, `T_S⁻¹ = [1, 0, −sθ; 0, cφ, sφ cθ; 0, −sφ, cφ cθ]`
//!    ([`crate::frames::euler_rates_to_body_rates`], docs/algorithms.md §2.2), regular at every
//!    attitude.
//! 3. Reference-point acceleration. `acceleration`: a_ref = `vehicle.acceleration`.
//!    `bodyVelocity` (v in body axes): `a_ref = v̇ + ω × v` (the derivative of body-axis
//!    components plus the transport term). `inertialVelocity`: `a_ref = L_ISᵀ(φ, θ, ψ) v̇_I`.
//!    v̇ is the output of [`Differentiator`].
//! 4. Angular acceleration α: `derived` = the [`Differentiator`] applied to ω; `input` =
//!    `vehicle.angularAcceleration`.
//! 5. The head, at r = `vehicle.headPosition` from the reference point (body axes, rigid
//!    body): `a_head = a_ref + α × r + ω × (ω × r)`, `ω_head = ω`. Gravity is uniform, so
//!    the same holds for a specific-force input. With r = 0 the inputs pass unchanged.
//!
//! Everything is a fixed-size `Vector3`: no allocation, a few dozen flops per step.

use crate::frames::{EulerTrig, euler_rates_to_body_rates};
use crate::math;
use crate::params::{ParamError, ParamSource, finite, positive};
use crate::state_visit::{StateVisitor, VisitState};
use crate::variables::names;
use nalgebra::Vector3;

/// The vehicle inputs of one communication step, in the user's frame (docs/interface.md).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    /// `vehicle.acceleration.*`, m/s².
    pub acceleration: Vector3<f64>,
    /// `vehicle.angularVelocity.*`, rad/s.
    pub angular_velocity: Vector3<f64>,
    /// `vehicle.attitude.roll`, rad.
    pub roll: f64,
    /// `vehicle.attitude.pitch`, rad.
    pub pitch: f64,
    /// What a vehicle model may give instead, converted by [`Converter`].
    pub vehicle: OtherInputs,
}

/// The inputs a vehicle model may give instead of the head's acceleration and body rates
/// (user frame, SI); which of them are read is chosen by the `vehicle.*Kind` parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OtherInputs {
    /// `vehicle.velocity.*`, m/s, body or inertial axes.
    pub velocity: Vector3<f64>,
    /// `vehicle.attitude.yaw`, rad.
    pub yaw: f64,
    /// `vehicle.attitude.quaternion.{w, x, y, z}`, body to inertial.
    pub quaternion: [f64; 4],
    /// `vehicle.eulerRate.{roll, pitch, yaw}`, rad/s.
    pub euler_rates: Vector3<f64>,
    /// `vehicle.angularAcceleration.*`, rad/s², body axes.
    pub angular_acceleration: Vector3<f64>,
}

impl Default for OtherInputs {
    /// Zero motion, level attitude (the identity quaternion), as the declared start values.
    fn default() -> Self {
        OtherInputs {
            velocity: Vector3::zeros(),
            yaw: 0.0,
            quaternion: [1.0, 0.0, 0.0, 0.0],
            euler_rates: Vector3::zeros(),
            angular_acceleration: Vector3::zeros(),
        }
    }
}

/// `vehicle.motionKind`: which input carries the linear motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MotionKind {
    /// `vehicle.acceleration.*` (1).
    Acceleration,
    /// `vehicle.velocity.*` in body axes (2).
    BodyVelocity,
    /// `vehicle.velocity.*` in inertial axes (3).
    InertialVelocity,
}

/// `vehicle.angularRateKind`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RateKind {
    /// `vehicle.angularVelocity.*` (1).
    BodyRates,
    /// `vehicle.eulerRate.*` (2).
    EulerRates,
}

/// `vehicle.attitudeKind`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AttitudeKind {
    /// `vehicle.attitude.roll/pitch/yaw` (1).
    EulerAngles,
    /// `vehicle.attitude.quaternion.*` (2).
    Quaternion,
}

/// `vehicle.angularAccelerationKind`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AngularAccelerationKind {
    /// Derived from ω by the [`Differentiator`] (1).
    Derived,
    /// `vehicle.angularAcceleration.*` (2).
    Input,
}

/// A derivative of a sampled 3-vector that a one-sample jump does not turn into a jolt.
///
/// 1. **Jump guard.** The increment of the input over a communication step of h seconds is
///    clamped per axis to ±`max_rate`·h; the excess is a discontinuity of the model (a mode
///    switch, a reset), added to `offset` and never differentiated. The filter sees
///    `x = u − offset`, a signal whose slope is at most `max_rate`.
/// 2. **Critically damped state-variable filter**, natural frequency ω_c (rad/s):
///    `ẍ_f = ω_c² (x − x_f) − 2 ω_c ẋ_f`, output `ẋ_f`; `ẋ_f(s)/x(s) = s ω_c² / (s + ω_c)²`.
///    Its low-pass part ω_c²/(s + ω_c)² has a non-negative impulse response of unit area,
///    so the derivative never overshoots the slope it sees: |ẋ_f| ≤ `max_rate` (1 + h ω_c/e)
///    for any input, and an isolated jump gives at most `max_rate`·h·ω_c/e. A ramp of slope s
///    gives s after a lag of 2/ω_c.
/// 3. **Discretisation**: exact for the input held over the step (ZOH), for any h, with
///    `Φ = e^{−ω_c h} [1 + ω_c h, h; −ω_c² h, 1 − ω_c h]` acting on the deviation from the
///    equilibrium `[x, 0]`.
#[derive(Clone, Copy, Debug)]
pub struct Differentiator {
    /// ω_c, rad/s.
    omega: f64,
    /// The largest slope taken as motion, units of the input per second.
    max_rate: f64,
    /// Filter state x_f.
    value: Vector3<f64>,
    /// Filter state ẋ_f: the derivative.
    rate: Vector3<f64>,
    /// The last input sample u.
    last: Vector3<f64>,
    /// Sum of the increments taken as discontinuities.
    offset: Vector3<f64>,
    /// Cache, not state: the step h of `decay` = e^{−ω_c h} (NaN before the first step).
    cached_step: f64,
    decay: f64,
}

impl Differentiator {
    /// A differentiator at rest at zero, natural frequency `omega` (rad/s) and jump
    /// threshold `max_rate`.
    pub fn new(omega: f64, max_rate: f64) -> Self {
        Differentiator {
            omega,
            max_rate,
            value: Vector3::zeros(),
            rate: Vector3::zeros(),
            last: Vector3::zeros(),
            offset: Vector3::zeros(),
            cached_step: f64::NAN,
            decay: f64::NAN,
        }
    }

    /// At rest at `u`: derivative 0, no discontinuity recorded.
    pub fn reset(&mut self, u: Vector3<f64>) {
        self.value = u;
        self.rate = Vector3::zeros();
        self.last = u;
        self.offset = Vector3::zeros();
    }

    /// Takes the sample `u` held for `h` seconds and returns the derivative at the end of
    /// the step.
    pub fn step(&mut self, u: Vector3<f64>, h: f64) -> Vector3<f64> {
        let limit = self.max_rate * h;
        let du = u - self.last;
        self.last = u;
        let accepted = du.map(|d| d.clamp(-limit, limit));
        self.offset += du - accepted;
        let x = u - self.offset;
        if h != self.cached_step {
            self.cached_step = h;
            self.decay = math::exp(-self.omega * h);
        }
        let (w, e) = (self.omega, self.decay);
        let d0 = self.value - x;
        let d1 = self.rate;
        self.value = x + (d0 * (1.0 + w * h) + d1 * h) * e;
        self.rate = (d0 * (-w * w * h) + d1 * (1.0 - w * h)) * e;
        self.rate
    }

    /// The derivative at the end of the last step.
    pub fn derivative(&self) -> Vector3<f64> {
        self.rate
    }
}

impl VisitState for Differentiator {
    fn visit_state(&mut self, v: &mut dyn StateVisitor) {
        let Differentiator {
            omega: _,
            max_rate: _,
            value,
            rate,
            last,
            offset,
            cached_step: _,
            decay: _,
        } = self;
        value.visit_state(v);
        rate.visit_state(v);
        last.visit_state(v);
        offset.visit_state(v);
    }
}

/// The configured conversion and its state (the two differentiators and the last good
/// attitude).
#[derive(Clone, Copy, Debug)]
pub struct Converter {
    motion: MotionKind,
    rates: RateKind,
    attitude_kind: AttitudeKind,
    angular_acceleration: AngularAccelerationKind,
    /// r, the head relative to the reference point, body axes of `frame`, m.
    head: Vector3<f64>,
    /// Of the velocity (motion kinds 2 and 3).
    velocity: Differentiator,
    /// Of the body rates (angular acceleration `derived`).
    angular: Differentiator,
    /// The last good (φ, θ, ψ), rad.
    attitude: Vector3<f64>,
}

fn kind<T>(src: &dyn ParamSource, name: &str, items: &[T]) -> Result<T, ParamError>
where
    T: Copy,
{
    let v = src.integer(name);
    usize::try_from(v)
        .ok()
        .and_then(|i| i.checked_sub(1))
        .and_then(|i| items.get(i).copied())
        .ok_or_else(|| {
            ParamError::new(
                name,
                format!("unknown value {v}: it must be 1..={}", items.len()),
            )
        })
}

impl Converter {
    /// Reads `vehicle.headPosition.*`, the four `vehicle.*Kind` parameters and the derivative
    /// filter's; refuses a velocity input with `vehicle.accelerationKind = specificForce`
    /// (a derived acceleration is kinematic).
    pub fn new(src: &dyn ParamSource) -> Result<Self, ParamError> {
        let motion = kind(
            src,
            names::vehicle::MOTION_KIND,
            &[
                MotionKind::Acceleration,
                MotionKind::BodyVelocity,
                MotionKind::InertialVelocity,
            ],
        )?;
        if motion != MotionKind::Acceleration && src.integer(names::vehicle::ACCELERATION_KIND) == 2
        {
            return Err(ParamError::new(
                [
                    names::vehicle::MOTION_KIND,
                    names::vehicle::ACCELERATION_KIND,
                ]
                .join(", "),
                "an acceleration derived from vehicle.velocity is kinematic: set vehicle.accelerationKind = kinematic (1)",
            ));
        }
        let rates = kind(
            src,
            names::vehicle::ANGULAR_RATE_KIND,
            &[RateKind::BodyRates, RateKind::EulerRates],
        )?;
        let attitude_kind = kind(
            src,
            names::vehicle::ATTITUDE_KIND,
            &[AttitudeKind::EulerAngles, AttitudeKind::Quaternion],
        )?;
        let angular_acceleration = kind(
            src,
            names::vehicle::ANGULAR_ACCELERATION_KIND,
            &[
                AngularAccelerationKind::Derived,
                AngularAccelerationKind::Input,
            ],
        )?;
        let head = Vector3::new(
            finite(src, names::vehicle::head_position::X)?,
            finite(src, names::vehicle::head_position::Y)?,
            finite(src, names::vehicle::head_position::Z)?,
        );
        let omega = 2.0 * std::f64::consts::PI * positive(src, names::vehicle::derivative::CUTOFF)?;
        Ok(Converter {
            motion,
            rates,
            attitude_kind,
            angular_acceleration,
            head,
            velocity: Differentiator::new(
                omega,
                positive(src, names::vehicle::velocity::MAX_ACCELERATION)?,
            ),
            angular: Differentiator::new(
                omega,
                positive(src, names::vehicle::angular_velocity::MAX_ACCELERATION)?,
            ),
            attitude: Vector3::zeros(),
        })
    }

    /// `vehicle.headPosition`: the head relative to the reference point, body axes of
    /// `frame`, m.
    pub fn head(&self) -> Vector3<f64> {
        self.head
    }

    /// The attitude (φ, θ, ψ) of the inputs, or the last good one.
    fn attitude(&mut self, u: &Inputs) -> Vector3<f64> {
        match self.attitude_kind {
            AttitudeKind::EulerAngles => {
                self.attitude = Vector3::new(u.roll, u.pitch, u.vehicle.yaw);
            }
            AttitudeKind::Quaternion => {
                if let Some(e) = quaternion_to_euler(u.vehicle.quaternion) {
                    self.attitude = e;
                }
            }
        }
        self.attitude
    }

    /// The body rates of the inputs at `attitude`.
    fn body_rates(&self, u: &Inputs, attitude: Vector3<f64>) -> Vector3<f64> {
        match self.rates {
            RateKind::BodyRates => u.angular_velocity,
            RateKind::EulerRates => euler_rates_to_body_rates(attitude) * u.vehicle.euler_rates,
        }
    }

    /// Starts the differentiators at rest at the inputs (the pipeline's initial equilibrium)
    /// and returns the converted inputs.
    pub fn initialise(&mut self, u: &Inputs) -> Inputs {
        let attitude = self.attitude(u);
        let omega = self.body_rates(u, attitude);
        self.velocity.reset(u.vehicle.velocity);
        self.angular.reset(omega);
        self.head_inputs(u, attitude, omega)
    }

    /// Converts the inputs of one communication step of `h` seconds (h > 0) into the motion
    /// at the head, advancing the differentiators. See the module documentation.
    pub fn convert(&mut self, u: &Inputs, h: f64) -> Inputs {
        let attitude = self.attitude(u);
        let omega = self.body_rates(u, attitude);
        // Each differentiator runs only where its output is used (a skipped one stays at
        // rest; the result is the same).
        if self.motion != MotionKind::Acceleration {
            self.velocity.step(u.vehicle.velocity, h);
        }
        if self.angular_acceleration == AngularAccelerationKind::Derived
            && self.head != Vector3::zeros()
        {
            self.angular.step(omega, h);
        }
        self.head_inputs(u, attitude, omega)
    }

    /// Steps 3 to 5 of the module documentation, from the differentiators' current outputs.
    fn head_inputs(&self, u: &Inputs, attitude: Vector3<f64>, omega: Vector3<f64>) -> Inputs {
        let a_ref = match self.motion {
            MotionKind::Acceleration => u.acceleration,
            MotionKind::BodyVelocity => {
                self.velocity.derivative() + omega.cross(&u.vehicle.velocity)
            }
            MotionKind::InertialVelocity => EulerTrig::new(attitude)
                .body_to_inertial()
                .tr_mul(&self.velocity.derivative()),
        };
        let alpha = match self.angular_acceleration {
            AngularAccelerationKind::Derived => self.angular.derivative(),
            AngularAccelerationKind::Input => u.vehicle.angular_acceleration,
        };
        let r = self.head;
        Inputs {
            acceleration: a_ref + alpha.cross(&r) + omega.cross(&omega.cross(&r)),
            angular_velocity: omega,
            roll: attitude.x,
            pitch: attitude.y,
            vehicle: u.vehicle,
        }
    }
}

/// The 3-2-1 Euler angles (φ, θ, ψ) of the body-to-inertial quaternion q = (w, x, y, z),
/// normalised first; `None` if |q| < 0.5.
pub fn quaternion_to_euler(q: [f64; 4]) -> Option<Vector3<f64>> {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    if n.is_nan() || n < 0.5 {
        return None;
    }
    let [w, x, y, z] = q.map(|c| c / n);
    Some(Vector3::new(
        math::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y)),
        math::asin((2.0 * (w * y - z * x)).clamp(-1.0, 1.0)),
        math::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)),
    ))
}

impl VisitState for Converter {
    /// The differentiators and the last good attitude; the kinds and r follow from the
    /// parameters.
    fn visit_state(&mut self, v: &mut dyn StateVisitor) {
        let Converter {
            motion: _,
            rates: _,
            attitude_kind: _,
            angular_acceleration: _,
            head: _,
            velocity,
            angular,
            attitude,
        } = self;
        velocity.visit_state(v);
        angular.visit_state(v);
        attitude.visit_state(v);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::{Frame, body_to_inertial};
    use crate::test_support::Defaults;

    const H: f64 = 1e-3;

    fn converter(d: Defaults) -> Converter {
        Converter::new(&d).unwrap()
    }

    #[test]
    fn defaults_pass_the_inputs_unchanged() {
        let mut c = converter(Defaults::new());
        let u = Inputs {
            acceleration: Vector3::new(1.0, -2.0, 3.0),
            angular_velocity: Vector3::new(0.1, 0.2, -0.3),
            roll: 0.05,
            pitch: -0.1,
            ..Default::default()
        };
        for _ in 0..10 {
            assert_eq!(c.convert(&u, H), u);
        }
    }

    #[test]
    fn constant_yaw_rate_at_a_lateral_offset_is_centripetal() {
        // Yaw rate r about z at a head y from the CG: ω × (ω × r) = −r² y along y.
        let (rate, y) = (0.7, 0.4);
        let mut c = converter(
            Defaults::new()
                .with("vehicle.headPosition.y", y)
                .with("frame", 2.0),
        );
        let u = Inputs {
            angular_velocity: Vector3::new(0.0, 0.0, rate),
            ..Default::default()
        };
        c.initialise(&u);
        let o = c.convert(&u, H);
        assert!((o.acceleration - Vector3::new(0.0, -rate * rate * y, 0.0)).norm() < 1e-12);
        assert_eq!(o.angular_velocity, u.angular_velocity);
    }

    #[test]
    fn yaw_ramp_gives_the_tangential_acceleration_once_the_filter_settled() {
        // ṙ = α constant, head at x ahead of the CG: α × r = α x along y, plus −r² x along x.
        let (alpha, x) = (2.0, 1.5);
        let mut c = converter(Defaults::new().with("vehicle.headPosition.x", x));
        let mut u = Inputs::default();
        c.initialise(&u);
        let mut o = u;
        let n = 1000; // 1 s, ≫ the filter's settling (2/ω_c = 32 ms at 10 Hz)
        for k in 1..=n {
            u.angular_velocity.z = alpha * k as f64 * H;
            o = c.convert(&u, H);
        }
        let r = u.angular_velocity.z;
        // The staircase of a ramp, differentiated exactly: the Riemann sum of the filter's
        // impulse response, 1 − (ω_c h)²/12 + O(h³) of the slope.
        let omega_h = 2.0 * std::f64::consts::PI * 10.0 * H;
        let want = alpha * x * (1.0 - omega_h * omega_h / 12.0);
        assert!((o.acceleration.y - want).abs() < 1e-5 * alpha * x, "{o:?}");
        assert!((o.acceleration.x + r * r * x).abs() < 1e-9);
        // With the angular acceleration an input, exactly.
        let mut c = converter(
            Defaults::new()
                .with("vehicle.headPosition.x", x)
                .with("vehicle.angularAccelerationKind", 2.0),
        );
        u.vehicle.angular_acceleration.z = alpha;
        let o = c.convert(&u, H);
        assert!((o.acceleration - Vector3::new(-r * r * x, alpha * x, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn the_derivative_filter_follows_a_sine_by_its_frequency_response() {
        let omega = 2.0 * std::f64::consts::PI * 10.0;
        let mut d = Differentiator::new(omega, 100.0);
        d.reset(Vector3::zeros());
        // Sine of 1 Hz, amplitude 1: |H(jw)| = w ω²/(ω² + w²), phase 90° − 2 atan(w/ω).
        let w = 2.0 * std::f64::consts::PI;
        let mut worst = 0.0f64;
        for k in 1..=4000 {
            let t = k as f64 * H;
            let got = d.step(Vector3::new(math::sin(w * t), 0.0, 0.0), H).x;
            if t > 1.0 {
                let gain = w * omega * omega / (omega * omega + w * w);
                let phase = std::f64::consts::FRAC_PI_2 - 2.0 * math::atan(w / omega);
                // The sample of t, held over [t, t + h], is read at t + h: the staircase is the
                // sine delayed by h/2.
                let want = gain * math::sin(w * (t + H / 2.0) + phase);
                worst = worst.max((got - want).abs());
            }
        }
        assert!(worst < 2e-3 * w, "{worst}");
    }

    #[test]
    fn a_five_metre_per_second_jump_in_one_sample_gives_a_bounded_smooth_acceleration() {
        let d = Defaults::new().with("vehicle.motionKind", 2.0);
        let mut c = converter(d);
        let omega = 2.0 * std::f64::consts::PI * 10.0;
        let max_rate = 20.0;
        let mut u = Inputs::default();
        u.vehicle.velocity.x = 10.0;
        c.initialise(&u);
        let (mut peak, mut jerk, mut prev) = (0.0f64, 0.0f64, 0.0);
        for k in 0..3000 {
            u.vehicle.velocity.x = if k < 1000 { 10.0 } else { 15.0 };
            let a = c.convert(&u, H).acceleration.x;
            peak = peak.max(a.abs());
            jerk = jerk.max(((a - prev) / H).abs());
            prev = a;
        }
        // The bound of Differentiator: an isolated jump gives at most max_rate·h·ω_c/e.
        let bound = max_rate * H * omega / std::f64::consts::E;
        assert!(peak <= bound * (1.0 + 1e-9), "{peak} > {bound}");
        assert!(peak > 0.9 * bound, "{peak}"); // the accepted part is motion
        assert!(jerk < max_rate * H * omega * omega, "{jerk}");
    }

    #[test]
    fn a_body_velocity_in_a_steady_turn_gives_the_centripetal_acceleration() {
        // v along x, yaw rate r: a = ω × v = (0, 0, r) × (v, 0, 0) = (0, r v, 0).
        let (v, r) = (20.0, 0.3);
        let mut c = converter(Defaults::new().with("vehicle.motionKind", 2.0));
        let mut u = Inputs {
            angular_velocity: Vector3::new(0.0, 0.0, r),
            ..Default::default()
        };
        u.vehicle.velocity = Vector3::new(v, 0.0, 0.0);
        c.initialise(&u);
        let o = c.convert(&u, H);
        assert!((o.acceleration - Vector3::new(0.0, r * v, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn an_inertial_velocity_is_differentiated_and_rotated_to_body_axes() {
        // Heading ψ, accelerating along inertial x at 2 m/s²: body a = L_ISᵀ [2, 0, 0].
        let psi = 0.6;
        let mut c = converter(Defaults::new().with("vehicle.motionKind", 3.0));
        let mut u = Inputs::default();
        u.vehicle.yaw = psi;
        c.initialise(&u);
        let mut o = u;
        for k in 1..=1000 {
            u.vehicle.velocity.x = 2.0 * k as f64 * H;
            o = c.convert(&u, H);
        }
        let omega_h = 2.0 * std::f64::consts::PI * 10.0 * H;
        let want = body_to_inertial(Vector3::new(0.0, 0.0, psi)).transpose()
            * Vector3::new(2.0 * (1.0 - omega_h * omega_h / 12.0), 0.0, 0.0);
        assert!((o.acceleration - want).norm() < 1e-5, "{o:?}");
    }

    #[test]
    fn euler_rates_become_body_rates_by_the_3_2_1_kinematics() {
        let mut c = converter(Defaults::new().with("vehicle.angularRateKind", 2.0));
        let mut u = Inputs {
            roll: 0.3,
            pitch: -0.4,
            ..Default::default()
        };
        u.vehicle.euler_rates = Vector3::new(0.1, 0.2, 0.5);
        let o = c.initialise(&u);
        let (sf, cf, st, ct) = (
            math::sin(0.3f64),
            math::cos(0.3f64),
            math::sin(-0.4f64),
            math::cos(-0.4f64),
        );
        let want = Vector3::new(
            0.1 - st * 0.5,
            cf * 0.2 + sf * ct * 0.5,
            -sf * 0.2 + cf * ct * 0.5,
        );
        assert!((o.angular_velocity - want).norm() < 1e-14);
    }

    #[test]
    fn a_quaternion_gives_the_euler_angles_of_the_same_rotation() {
        let e = Vector3::new(0.3, -0.5, 2.0);
        let m = body_to_inertial(e);
        let q = nalgebra::UnitQuaternion::from_matrix(&m);
        let got = quaternion_to_euler([q.w * 2.0, q.i * 2.0, q.j * 2.0, q.k * 2.0]).unwrap();
        assert!((got - e).norm() < 1e-12, "{got}");
        assert!(quaternion_to_euler([0.1, 0.1, 0.0, 0.0]).is_none());
        let mut c = converter(Defaults::new().with("vehicle.attitudeKind", 2.0));
        let mut u = Inputs::default();
        u.vehicle.quaternion = [q.w, q.i, q.j, q.k];
        let o = c.convert(&u, H);
        assert!((o.roll - 0.3).abs() < 1e-12 && (o.pitch + 0.5).abs() < 1e-12);
        u.vehicle.quaternion = [0.0; 4];
        assert_eq!(c.convert(&u, H).roll, o.roll); // the last good attitude
    }

    #[test]
    fn the_equations_hold_alike_in_both_frames() {
        // Converting in ISO 8855 then to aerospace equals converting in aerospace.
        let f = Frame::Iso8855;
        let set = |frame: f64, r: Vector3<f64>| {
            Defaults::new()
                .with("frame", frame)
                .with("vehicle.motionKind", 3.0)
                .with("vehicle.angularRateKind", 2.0)
                .with("vehicle.headPosition.x", r.x)
                .with("vehicle.headPosition.y", r.y)
                .with("vehicle.headPosition.z", r.z)
        };
        let r = Vector3::new(0.8, -0.3, 0.5);
        let mut iso = converter(set(1.0, f.from_aerospace(r)));
        let mut aero = converter(set(2.0, r));
        let mut ui = Inputs::default();
        let mut ua = Inputs::default();
        for k in 0..500 {
            let t = k as f64 * H;
            let euler = Vector3::new(0.2 * math::sin(t), 0.1 * t, 0.3 + t);
            let rates = Vector3::new(0.2 * math::cos(t), 0.1, 1.0);
            let vel = Vector3::new(3.0 * t, 1.0 + t * t, -0.5 * t);
            ua.roll = euler.x;
            ua.pitch = euler.y;
            ua.vehicle.yaw = euler.z;
            ua.vehicle.euler_rates = rates;
            ua.vehicle.velocity = vel;
            let ei = f.from_aerospace(euler);
            ui.roll = ei.x;
            ui.pitch = ei.y;
            ui.vehicle.yaw = ei.z;
            ui.vehicle.euler_rates = f.from_aerospace(rates);
            ui.vehicle.velocity = f.from_aerospace(vel);
            let oi = iso.convert(&ui, H);
            let oa = aero.convert(&ua, H);
            let e = (f.to_aerospace(oi.acceleration) - oa.acceleration).norm();
            assert!(e < 1e-9, "{k}: {e} {oi:?} {oa:?}");
            assert!((f.to_aerospace(oi.angular_velocity) - oa.angular_velocity).norm() < 1e-12);
            assert!((oi.roll - oa.roll).abs() < 1e-12 && (oi.pitch + oa.pitch).abs() < 1e-12);
        }
    }

    #[test]
    fn bad_kinds_and_combinations_are_refused_by_name() {
        let e = Converter::new(&Defaults::new().with("vehicle.motionKind", 4.0)).unwrap_err();
        assert_eq!(e.name, "vehicle.motionKind");
        let e = Converter::new(
            &Defaults::new()
                .with("vehicle.motionKind", 2.0)
                .with("vehicle.accelerationKind", 2.0),
        )
        .unwrap_err();
        assert!(e.name.contains("vehicle.accelerationKind"), "{e}");
        let e = Converter::new(&Defaults::new().with("vehicle.attitudeKind", 0.0)).unwrap_err();
        assert_eq!(e.name, "vehicle.attitudeKind");
    }

    #[test]
    fn the_state_round_trips_through_a_visit() {
        use crate::state_visit::test_support::{Fill, bits};
        let mut c = converter(Defaults::new().with("vehicle.motionKind", 2.0));
        c.visit_state(&mut Fill(0.0));
        assert_eq!(bits(&mut c).len(), 2 * 12 + 3);
        assert_eq!(c.attitude, Vector3::new(25.0, 26.0, 27.0));
    }
}
