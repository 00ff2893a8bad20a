//! Axes, Euler angles and the conversion between the user's frame and ours.
//!
//! Internally every algorithm works in the literature's frame (docs/algorithms.md §1):
//! **aerospace axes**, x forward, y right, z down, for both the vehicle body and the
//! simulator's inertial frame, with Euler angles β = (φ roll, θ pitch, ψ yaw) in the
//! 3-2-1 (z-y-x) sequence; nose up θ > 0, right wing down φ > 0, nose right ψ > 0.
//!
//! The user chooses the axes of every vector input and output with the parameter `frame`
//! (docs/interface.md §Frames). ISO 8855 (x forward, y left, z up) differs from aerospace by a
//! rotation of 180° about x, i.e. `v_aero = diag(1, −1, −1) · v_iso`. The same diagonal maps
//! angular velocities and the 3-2-1 Euler angles (roll is unchanged, pitch and yaw change
//! sign), so the conversion is its own inverse and happens exactly once, at the FMI boundary.

use crate::math;
use nalgebra::{Matrix3, Vector3};

/// Standard gravity, m/s². The one value of g used everywhere in the crate.
pub const GRAVITY: f64 = 9.81;

/// Gravity in inertial aerospace axes (z down), m/s²: `g_I = [0, 0, +g]` ([P] Eq. 1).
pub const GRAVITY_INERTIAL: Vector3<f64> = Vector3::new(0.0, 0.0, GRAVITY);

/// The axes in which the user supplies and receives vectors (docs/interface.md, enumeration `Frame`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Frame {
    /// ISO 8855: x forward, y left, z up (FMI value 1).
    Iso8855,
    /// Aerospace: x forward, y right, z down (FMI value 2). The internal frame.
    Aerospace,
}

impl Frame {
    /// The frame for an FMI enumeration value, or `None` if out of range.
    pub fn from_fmi(value: i32) -> Option<Self> {
        use crate::variables::enums::frame;
        match value {
            frame::ISO8855 => Some(Frame::Iso8855),
            frame::AEROSPACE => Some(Frame::Aerospace),
            _ => None,
        }
    }

    /// Converts a vector (or a 3-2-1 Euler-angle triple) from this frame to aerospace axes.
    /// The map is an involution, so [`Frame::from_aerospace`] is the same operation.
    #[inline]
    pub fn to_aerospace(self, v: Vector3<f64>) -> Vector3<f64> {
        match self {
            Frame::Aerospace => v,
            Frame::Iso8855 => Vector3::new(v.x, -v.y, -v.z),
        }
    }

    /// Converts a vector (or Euler-angle triple) from aerospace axes to this frame.
    #[inline]
    pub fn from_aerospace(self, v: Vector3<f64>) -> Vector3<f64> {
        self.to_aerospace(v)
    }
}

/// The sines and cosines of a 3-2-1 Euler triple, computed once and shared by the matrices
/// built from them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerTrig {
    pub sin_roll: f64,
    pub cos_roll: f64,
    pub sin_pitch: f64,
    pub cos_pitch: f64,
    pub sin_yaw: f64,
    pub cos_yaw: f64,
}

impl EulerTrig {
    /// For Euler angles β = (φ, θ, ψ), rad.
    pub fn new(euler: Vector3<f64>) -> Self {
        let (sin_roll, cos_roll) = math::sin_cos(euler.x);
        let (sin_pitch, cos_pitch) = math::sin_cos(euler.y);
        let (sin_yaw, cos_yaw) = math::sin_cos(euler.z);
        EulerTrig {
            sin_roll,
            cos_roll,
            sin_pitch,
            cos_pitch,
            sin_yaw,
            cos_yaw,
        }
    }

    /// L_IS, see [`body_to_inertial`].
    pub fn body_to_inertial(&self) -> Matrix3<f64> {
        let (sf, cf, st, ct, sp, cp) = (
            self.sin_roll,
            self.cos_roll,
            self.sin_pitch,
            self.cos_pitch,
            self.sin_yaw,
            self.cos_yaw,
        );
        Matrix3::new(
            ct * cp,
            sf * st * cp - cf * sp,
            cf * st * cp + sf * sp,
            ct * sp,
            sf * st * sp + cf * cp,
            cf * st * sp - sf * cp,
            -st,
            sf * ct,
            cf * ct,
        )
    }

    /// T_S⁻¹, see [`euler_rates_to_body_rates`].
    pub fn euler_rates_to_body_rates(&self) -> Matrix3<f64> {
        let (sf, cf, st, ct) = (self.sin_roll, self.cos_roll, self.sin_pitch, self.cos_pitch);
        Matrix3::new(1.0, 0.0, -st, 0.0, cf, sf * ct, 0.0, -sf, cf * ct)
    }
}

/// Body → inertial rotation L_IS(β) for 3-2-1 Euler angles β = (φ, θ, ψ), rad
/// (docs/algorithms.md §2.2; Reid & Nahon 1985). `v_inertial = L_IS · v_body`.
pub fn body_to_inertial(euler: Vector3<f64>) -> Matrix3<f64> {
    EulerTrig::new(euler).body_to_inertial()
}

/// Body rates → Euler rates, T_S(β): `β̇ = T_S · [p, q, r]` (docs/algorithms.md §2.2).
/// Singular at θ = ±90°; callers keep |θ| well below that (platform tilt limits).
pub fn body_rates_to_euler_rates(euler: Vector3<f64>) -> Matrix3<f64> {
    let (sf, cf) = math::sin_cos(euler.x);
    let ct = math::cos(euler.y);
    let tt = math::tan(euler.y);
    Matrix3::new(1.0, sf * tt, cf * tt, 0.0, cf, -sf, 0.0, sf / ct, cf / ct)
}

/// Euler rates → body rates, T_S⁻¹(β): `[p, q, r] = T_S⁻¹ · β̇`. Defined for every attitude.
pub fn euler_rates_to_body_rates(euler: Vector3<f64>) -> Matrix3<f64> {
    EulerTrig::new(euler).euler_rates_to_body_rates()
}

/// Gravity as a body-fixed accelerometer sees it *removed*: the specific force of a body at
/// rest with roll φ and pitch θ, in body aerospace axes, m/s²:
/// `f = −L_ISᵀ g_I = [g sinθ, −g sinφ cosθ, −g cosφ cosθ]` (docs/algorithms.md §1).
pub fn specific_force_at_rest(roll: f64, pitch: f64) -> Vector3<f64> {
    let (sf, cf) = math::sin_cos(roll);
    let (st, ct) = math::sin_cos(pitch);
    Vector3::new(GRAVITY * st, -GRAVITY * sf * ct, -GRAVITY * cf * ct)
}

/// Maps a vector between body aerospace axes (x fwd, y right, z down) and the head axes of
/// the CNS literature (x forward, y left, z up; docs/algorithms.md §1). Its own inverse.
#[inline]
pub fn aerospace_to_head(v: Vector3<f64>) -> Vector3<f64> {
    Vector3::new(v.x, -v.y, -v.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    const EPS: f64 = 1e-12;

    #[test]
    fn iso_conversion_is_an_involution_and_flips_y_z() {
        let v = Vector3::new(1.0, 2.0, 3.0);
        assert_eq!(
            Frame::Iso8855.to_aerospace(v),
            Vector3::new(1.0, -2.0, -3.0)
        );
        assert_eq!(
            Frame::Iso8855.from_aerospace(Frame::Iso8855.to_aerospace(v)),
            v
        );
        assert_eq!(Frame::Aerospace.to_aerospace(v), v);
    }

    #[test]
    fn pitch_up_in_aerospace_is_pitch_down_negated_in_iso() {
        // Interface.md: a sustained forward acceleration is cued by tilting back, which is
        // positive pitch in aerospace and negative pitch in ISO 8855.
        let tilt_back_aero = Vector3::new(0.0, 0.2, 0.0);
        assert!(Frame::Iso8855.from_aerospace(tilt_back_aero).y < 0.0);
    }

    #[test]
    fn body_to_inertial_is_a_rotation() {
        let m = body_to_inertial(Vector3::new(0.3, -0.4, 1.1));
        assert!((m * m.transpose() - Matrix3::identity()).norm() < EPS);
        assert!((m.determinant() - 1.0).abs() < EPS);
    }

    #[test]
    fn nose_up_pitch_points_body_x_upwards() {
        // θ > 0 (nose up): the body x axis has a negative (upward) inertial z component.
        let m = body_to_inertial(Vector3::new(0.0, 0.3, 0.0));
        let x_inertial = m * Vector3::x();
        assert!(x_inertial.z < 0.0);
        assert!((x_inertial.z + math::sin(0.3f64)).abs() < EPS);
    }

    #[test]
    fn right_wing_down_roll_points_body_y_downwards() {
        let m = body_to_inertial(Vector3::new(0.3, 0.0, 0.0));
        assert!((m * Vector3::y()).z > 0.0);
    }

    #[test]
    fn euler_rate_maps_are_inverse() {
        let e = Vector3::new(0.2, -0.5, 2.0);
        let p = body_rates_to_euler_rates(e) * euler_rates_to_body_rates(e);
        assert!((p - Matrix3::identity()).norm() < 1e-12);
    }

    #[test]
    fn euler_rates_match_finite_difference_of_rotation() {
        // d/dt L_IS = L_IS [ω×]: check T_S against a numerical derivative.
        let e = Vector3::new(0.3, 0.2, -0.7);
        let w = Vector3::new(0.1, -0.2, 0.3);
        let h = 1e-6;
        let e2 = e + body_rates_to_euler_rates(e) * w * h;
        let d = (body_to_inertial(e2) - body_to_inertial(e)) / h;
        let want = body_to_inertial(e) * w.cross_matrix();
        assert!((d - want).norm() < 1e-5);
    }

    #[test]
    fn specific_force_at_rest_matches_rotated_gravity() {
        let (r, p) = (0.2, -0.3);
        let m = body_to_inertial(Vector3::new(r, p, 0.0));
        let want = -(m.transpose() * GRAVITY_INERTIAL);
        assert!((specific_force_at_rest(r, p) - want).norm() < EPS);
        // Level: the accelerometer reads 1 g upwards, i.e. −g along z-down.
        assert_eq!(
            specific_force_at_rest(0.0, 0.0),
            Vector3::new(0.0, -0.0, -GRAVITY)
        );
    }
}
