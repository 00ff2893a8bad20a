//! The motion the platform produces at the driver's head (docs/algorithms.md §6), so that the CNS
//! observer can rate what the simulator makes the driver feel, in the same terms as the
//! vehicle motion.
//!
//! For a platform at S_I (inertial aerospace axes, origin at the neutral point) with 3-2-1
//! attitude β_S = (φ, θ, ψ) and a head at the platform-fixed offset r from the motion
//! reference point (platform body axes, m), the head is at `p = S_I + L_IS(β_S) r`, and an
//! accelerometer there reads, in platform body axes,
//!
//! ```text
//! f_S = L_ISᵀ (S̈_I − g_I) + ω̇_S × r + ω_S × (ω_S × r),      ω_S = T_S⁻¹ β̇_S
//! ```
//!
//! (differentiate p twice with `L̇_IS = L_IS [ω_S×]`). The tilt is in the first term: at
//! rest, tilted, `f_S = −L_ISᵀ g_I` ([`crate::frames::specific_force_at_rest`]). The body
//! angular acceleration comes from the Euler accelerations exactly, by differentiating
//! `ω_S = T_S⁻¹(β) β̇`:
//!
//! ```text
//! ω̇_S = T_S⁻¹ β̈ + (d/dt T_S⁻¹) β̇,
//! T_S⁻¹ = [1, 0, −sθ; 0, cφ, sφ cθ; 0, −sφ, cφ cθ],
//! (d/dt T_S⁻¹) β̇ = [ −cθ θ̇ ψ̇,
//!                    −sφ φ̇ θ̇ + (cφ cθ φ̇ − sφ sθ θ̇) ψ̇,
//!                    −cφ φ̇ θ̇ − (sφ cθ φ̇ + cφ sθ θ̇) ψ̇ ].
//! ```
//!
//! The head's angular velocity is the platform's, ω_S (rigid body). Everything here is in
//! the internal aerospace axes; the result is a [`VehicleMotion`] that
//! [`super::observer::Observer`] takes as it takes the vehicle's.

use nalgebra::Vector3;

use crate::frames::{EulerTrig, Frame, GRAVITY_INERTIAL};
use crate::motion::{PlatformMotion, VehicleMotion};
use crate::params::{ParamError, ParamSource, finite};
use crate::variables::names;

/// The specific force and angular velocity at the driver's head (platform body aerospace
/// axes, SI) that `platform` produces; `head_offset` is r, the head relative to the motion
/// reference point in platform body axes, m. See the module documentation for the
/// equations. Three sin/cos pairs, no allocation; singular nowhere (T_S⁻¹ is regular).
pub fn head_motion(platform: &PlatformMotion, head_offset: Vector3<f64>) -> VehicleMotion {
    let trig = EulerTrig::new(platform.attitude);
    let (sf, cf, st, ct) = (trig.sin_roll, trig.cos_roll, trig.sin_pitch, trig.cos_pitch);
    let l = trig.body_to_inertial();
    let t_inv = trig.euler_rates_to_body_rates();
    let rate = platform.attitude_rate;
    let (pd, td, yd) = (rate.x, rate.y, rate.z);
    let omega = t_inv * rate;
    let t_inv_dot_rate = Vector3::new(
        -ct * td * yd,
        -sf * pd * td + (cf * ct * pd - sf * st * td) * yd,
        -cf * pd * td - (sf * ct * pd + cf * st * td) * yd,
    );
    let omega_dot = t_inv * platform.attitude_acceleration + t_inv_dot_rate;
    let r = head_offset;
    let specific_force = l.tr_mul(&(platform.acceleration - GRAVITY_INERTIAL))
        + omega_dot.cross(&r)
        + omega.cross(&omega.cross(&r));
    VehicleMotion {
        specific_force,
        angular_velocity: omega,
    }
}

/// The head offset r from `cns.headOffset.x/.y/.z`, converted from the axes chosen by the
/// `frame` parameter (as every user-facing vector) to the internal aerospace axes, m.
pub fn head_offset(src: &dyn ParamSource) -> Result<Vector3<f64>, ParamError> {
    let v = Vector3::new(
        finite(src, names::cns::head_offset::X)?,
        finite(src, names::cns::head_offset::Y)?,
        finite(src, names::cns::head_offset::Z)?,
    );
    let frame = src.integer(names::FRAME);
    let frame = Frame::from_fmi(frame)
        .ok_or_else(|| ParamError::new(names::FRAME, format!("not a Frame value: {frame}")))?;
    Ok(frame.to_aerospace(v))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::{
        GRAVITY, body_to_inertial, euler_rates_to_body_rates, specific_force_at_rest,
    };
    use crate::math;
    use crate::test_support::Defaults;

    fn at_rest(attitude: Vector3<f64>) -> PlatformMotion {
        PlatformMotion {
            attitude,
            ..PlatformMotion::default()
        }
    }

    #[test]
    fn at_rest_tilted_the_head_feels_tilted_gravity() {
        for &(roll, pitch, yaw) in &[(0.0, 0.0, 0.0), (0.0, 0.3, 0.0), (-0.2, 0.1, 1.3)] {
            let m = head_motion(
                &at_rest(Vector3::new(roll, pitch, yaw)),
                Vector3::new(0.5, -0.2, -0.9),
            );
            assert!((m.specific_force - specific_force_at_rest(roll, pitch)).norm() < 1e-12);
            assert_eq!(m.angular_velocity, Vector3::zeros());
        }
        // Nose up: the accelerometer reads +g sinθ forward, as a forward acceleration would.
        let m = head_motion(&at_rest(Vector3::new(0.0, 0.2, 0.0)), Vector3::zeros());
        assert!((m.specific_force.x - GRAVITY * math::sin(0.2f64)).abs() < 1e-12);
    }

    #[test]
    fn pure_translation_gives_a_minus_g() {
        let a = Vector3::new(1.5, -0.7, 2.0);
        let m = head_motion(
            &PlatformMotion {
                acceleration: a,
                velocity: Vector3::new(3.0, 1.0, 0.0),
                ..Default::default()
            },
            Vector3::new(0.3, 0.0, -1.0),
        );
        assert!((m.specific_force - (a - GRAVITY_INERTIAL)).norm() < 1e-12);
        assert_eq!(m.specific_force.z, 2.0 - GRAVITY);
    }

    #[test]
    fn constant_yaw_rate_with_offset_gives_the_centripetal_term() {
        let (r, offset) = (0.8, Vector3::new(1.0, 0.5, -0.7));
        let m = head_motion(
            &PlatformMotion {
                attitude: Vector3::new(0.0, 0.0, 2.0),
                attitude_rate: Vector3::new(0.0, 0.0, r),
                ..Default::default()
            },
            offset,
        );
        // ω × (ω × r) = −r² (r_x, r_y, 0), towards the axis.
        let want = Vector3::new(-r * r * offset.x, -r * r * offset.y, -GRAVITY);
        assert!(
            (m.specific_force - want).norm() < 1e-12,
            "{:?}",
            m.specific_force
        );
        assert_eq!(m.angular_velocity, Vector3::new(0.0, 0.0, r));
    }

    /// A smooth platform trajectory and its analytic derivatives at time t.
    fn trajectory(t: f64) -> PlatformMotion {
        let s = |a: f64, w: f64, p: f64| {
            (
                a * math::sin(w * t + p),
                a * w * math::cos(w * t + p),
                -a * w * w * math::sin(w * t + p),
            )
        };
        let (x, y, z) = (s(0.4, 1.1, 0.2), s(-0.3, 0.7, 1.0), s(0.2, 1.9, -0.4));
        let (f, th, ps) = (s(0.3, 1.3, 0.5), s(0.25, 0.9, -0.3), s(0.6, 0.5, 0.8));
        PlatformMotion {
            position: Vector3::new(x.0, y.0, z.0),
            velocity: Vector3::new(x.1, y.1, z.1),
            acceleration: Vector3::new(x.2, y.2, z.2),
            attitude: Vector3::new(f.0, th.0, ps.0),
            attitude_rate: Vector3::new(f.1, th.1, ps.1),
            attitude_acceleration: Vector3::new(f.2, th.2, ps.2),
        }
    }

    #[test]
    fn matches_the_second_derivative_of_the_head_position() {
        // p = S + L_IS r, differentiated numerically; f = L_ISᵀ(p̈ − g_I).
        let r = Vector3::new(0.6, -0.4, -1.1);
        let head = |t: f64| {
            let m = trajectory(t);
            m.position + body_to_inertial(m.attitude) * r
        };
        let h = 1e-4;
        for &t in &[0.0, 0.7, 2.3, 5.1] {
            let m = trajectory(t);
            let l = body_to_inertial(m.attitude);
            let p_dd = (head(t + h) - head(t) * 2.0 + head(t - h)) / (h * h);
            let want = l.transpose() * (p_dd - GRAVITY_INERTIAL);
            let got = head_motion(&m, r);
            assert!(
                (got.specific_force - want).norm() < 1e-5,
                "t={t}: {:?} vs {want:?}",
                got.specific_force
            );
            // ω from L̇ = L [ω×] (numerically) and T_S⁻¹ of frames.
            let l_dot = (body_to_inertial(trajectory(t + h).attitude)
                - body_to_inertial(trajectory(t - h).attitude))
                / (2.0 * h);
            let w = l.transpose() * l_dot;
            let w_num = Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
            assert!((got.angular_velocity - w_num).norm() < 1e-7, "t={t}");
            assert!(
                (got.angular_velocity - euler_rates_to_body_rates(m.attitude) * m.attitude_rate)
                    .norm()
                    < 1e-14
            );
        }
    }

    #[test]
    fn angular_acceleration_is_the_derivative_of_the_body_rate() {
        // Isolates the (d/dt T_S⁻¹) β̇ term: ω̇ × r with r = unit vectors reads ω̇ off directly.
        let omega = |t: f64| {
            let m = trajectory(t);
            euler_rates_to_body_rates(m.attitude) * m.attitude_rate
        };
        let h = 1e-5;
        for &t in &[0.3, 1.9, 4.4] {
            let m = trajectory(t);
            let w_dot = (omega(t + h) - omega(t - h)) / (2.0 * h);
            let w = omega(t);
            for e in [Vector3::x(), Vector3::y(), Vector3::z()] {
                let base = head_motion(&m, Vector3::zeros()).specific_force;
                let got = head_motion(&m, e).specific_force - base - w.cross(&w.cross(&e));
                assert!((got - w_dot.cross(&e)).norm() < 1e-8, "t={t}");
            }
        }
    }

    #[test]
    fn head_offset_parameters_follow_the_frame() {
        let src = Defaults::new()
            .with("cns.headOffset.x", 0.5)
            .with("cns.headOffset.y", 0.2)
            .with("cns.headOffset.z", 0.9);
        // frame = iso8855 (default): y left, z up → aerospace y right, z down.
        assert_eq!(head_offset(&src).unwrap(), Vector3::new(0.5, -0.2, -0.9));
        let aero = Defaults::new()
            .with("cns.headOffset.y", 0.2)
            .with("frame", 2.0);
        assert_eq!(head_offset(&aero).unwrap(), Vector3::new(0.0, 0.2, 0.0));
        assert_eq!(head_offset(&Defaults::new()).unwrap(), Vector3::zeros());
        let bad = Defaults::new().with("cns.headOffset.z", f64::NAN);
        assert_eq!(head_offset(&bad).unwrap_err().name, "cns.headOffset.z");
    }
}
