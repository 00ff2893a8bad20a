//! The continuous prediction models of the groups (docs/algorithms.md §12.1): the platform's
//! double integrators, tilt coordination and the organs of [`crate::perception::vestibular`],
//! driven by the difference between the simulator's and the vehicle's felt signal (internal
//! aerospace axes, SI); and the same with the linearised CNS observer of
//! [`crate::perception::linear`] appended (docs/algorithms.md §12.8), for a cost on the
//! perceived error.

use crate::filters::StateSpace;
use crate::perception::linear::{self, Plane};
use crate::perception::observer::Gains;
use crate::perception::vestibular::{Canal, Otolith};
use nalgebra::SMatrix;

/// The semicircular canal of [P] Eq. 19 without its adaptation term τ_a s/(τ_a s + 1)
/// (τ_a = 80 s, far beyond the horizon): `G τ_1 s (τ_L s + 1)/((τ_1 s + 1)(τ_2 s + 1))`,
/// 2 states. With the adaptation the error states keep the memory of a cue the platform
/// could not give for minutes, and the plan would chase that after-effect instead of
/// returning to neutral; without it the memory fades with τ_1 = 5.73 s.
fn canal_without_adaptation(c: &Canal) -> Option<StateSpace<2, 1, 1>> {
    if !(c.tau_1 > 0.0 && c.tau_2 > 0.0 && c.tau_lead >= 0.0) {
        return None;
    }
    let k = c.gain * c.tau_1;
    crate::filters::from_transfer_function::<2>(
        &[k * c.tau_lead, k, 0.0],
        &[c.tau_1 * c.tau_2, c.tau_1 + c.tau_2, 1.0],
    )
}

/// The continuous model of a tilt group: z = [q, q̇, θ, θ̇, otolith (2), canal (2)],
/// w = [q̈, θ̈, f_ref, ω_ref], y = [ê_f, ê_ω, e_f, e_ω, q, q̇, θ, θ̇] with
/// e_f = q̈ + coupling·θ − f_ref, e_ω = θ̇ − ω_ref.
pub(super) fn tilt_model(
    coupling: f64,
    oto: &Otolith,
    canal: &Canal,
) -> Option<StateSpace<8, 4, 8>> {
    let o = oto.state_space()?;
    let c = canal_without_adaptation(canal)?;
    let mut s = StateSpace::<8, 4, 8>::zeros();
    s.a[(0, 1)] = 1.0;
    s.a[(2, 3)] = 1.0;
    s.b[(1, 0)] = 1.0;
    s.b[(3, 1)] = 1.0;
    for i in 0..2 {
        for j in 0..2 {
            s.a[(4 + i, 4 + j)] = o.a[(i, j)];
        }
        // e_f = w0 + coupling·θ − w2
        s.a[(4 + i, 2)] += o.b[i] * coupling;
        s.b[(4 + i, 0)] += o.b[i];
        s.b[(4 + i, 2)] -= o.b[i];
        s.c[(0, 4 + i)] = o.c[i];
    }
    s.c[(0, 2)] = o.d[0] * coupling;
    s.d[(0, 0)] = o.d[0];
    s.d[(0, 2)] = -o.d[0];
    for i in 0..2 {
        for j in 0..2 {
            s.a[(6 + i, 6 + j)] = c.a[(i, j)];
        }
        // e_ω = θ̇ − w3
        s.a[(6 + i, 3)] += c.b[i];
        s.b[(6 + i, 3)] -= c.b[i];
        s.c[(1, 6 + i)] = c.c[i];
    }
    s.c[(1, 3)] = c.d[0];
    s.d[(1, 3)] = -c.d[0];
    s.c[(2, 2)] = coupling;
    s.d[(2, 0)] = 1.0;
    s.d[(2, 2)] = -1.0;
    s.c[(3, 3)] = 1.0;
    s.d[(3, 3)] = -1.0;
    for i in 0..4 {
        s.c[(4 + i, i)] = 1.0;
    }
    Some(s)
}

/// The continuous model of the heave group: z = [q, q̇, otolith (2)], w = [q̈, f_ref],
/// y = [ê_f, e_f, q, q̇], e_f = q̈ − f_ref.
pub(super) fn heave_model(oto: &Otolith) -> Option<StateSpace<4, 2, 4>> {
    let o = oto.state_space()?;
    let mut s = StateSpace::<4, 2, 4>::zeros();
    s.a[(0, 1)] = 1.0;
    s.b[(1, 0)] = 1.0;
    for i in 0..2 {
        for j in 0..2 {
            s.a[(2 + i, 2 + j)] = o.a[(i, j)];
        }
        s.b[(2 + i, 0)] = o.b[i];
        s.b[(2 + i, 1)] = -o.b[i];
        s.c[(0, 2 + i)] = o.c[i];
    }
    s.d[(0, 0)] = o.d[0];
    s.d[(0, 1)] = -o.d[0];
    s.d[(1, 0)] = 1.0;
    s.d[(1, 1)] = -1.0;
    s.c[(2, 0)] = 1.0;
    s.c[(3, 1)] = 1.0;
    Some(s)
}

/// The continuous model of the yaw group: z = [ψ, ψ̇, canal (2)], w = [ψ̈, ω_ref],
/// y = [ê_ω, e_ω, ψ, ψ̇], e_ω = ψ̇ − ω_ref.
pub(super) fn yaw_model(canal: &Canal) -> Option<StateSpace<4, 2, 4>> {
    let c = canal_without_adaptation(canal)?;
    let mut s = StateSpace::<4, 2, 4>::zeros();
    s.a[(0, 1)] = 1.0;
    s.b[(1, 0)] = 1.0;
    for i in 0..2 {
        for j in 0..2 {
            s.a[(2 + i, 2 + j)] = c.a[(i, j)];
        }
        s.a[(2 + i, 1)] = c.b[i];
        s.b[(2 + i, 1)] = -c.b[i];
        s.c[(0, 2 + i)] = c.c[i];
    }
    s.c[(0, 1)] = c.d[0];
    s.d[(0, 1)] = -c.d[0];
    s.c[(1, 1)] = 1.0;
    s.d[(1, 1)] = -1.0;
    s.c[(2, 0)] = 1.0;
    s.c[(3, 1)] = 1.0;
    Some(s)
}

/// `base` in series with the linear CNS `cns`, which is driven by the outputs `rows` of `base`
/// (its physical errors e = C_r z + D_r w): states [z; z_c], the inputs w of `base`, outputs
/// [y; y_c] with
///
/// ```text
/// ż_c = A_c z_c + B_c (C_r z + D_r w),    y_c = C_c z_c + D_c (C_r z + D_r w).
/// ```
///
/// `None` unless NT = N + K and PT = P + O.
fn with_cns<
    const N: usize,
    const M: usize,
    const P: usize,
    const K: usize,
    const I: usize,
    const O: usize,
    const NT: usize,
    const PT: usize,
>(
    base: &StateSpace<N, M, P>,
    rows: [usize; I],
    cns: &StateSpace<K, I, O>,
) -> Option<StateSpace<NT, M, PT>> {
    if NT != N + K || PT != P + O || rows.iter().any(|&r| r >= P) {
        return None;
    }
    let mut ce = SMatrix::<f64, I, N>::zeros();
    let mut de = SMatrix::<f64, I, M>::zeros();
    for (i, &r) in rows.iter().enumerate() {
        ce.set_row(i, &base.c.row(r));
        de.set_row(i, &base.d.row(r));
    }
    let mut s = StateSpace::<NT, M, PT>::zeros();
    s.a.fixed_view_mut::<N, N>(0, 0).copy_from(&base.a);
    s.a.fixed_view_mut::<K, N>(N, 0).copy_from(&(cns.b * ce));
    s.a.fixed_view_mut::<K, K>(N, N).copy_from(&cns.a);
    s.b.fixed_view_mut::<N, M>(0, 0).copy_from(&base.b);
    s.b.fixed_view_mut::<K, M>(N, 0).copy_from(&(cns.b * de));
    s.c.fixed_view_mut::<P, N>(0, 0).copy_from(&base.c);
    s.c.fixed_view_mut::<O, N>(P, 0).copy_from(&(cns.d * ce));
    s.c.fixed_view_mut::<O, K>(P, N).copy_from(&cns.c);
    s.d.fixed_view_mut::<P, M>(0, 0).copy_from(&base.d);
    s.d.fixed_view_mut::<O, M>(P, 0).copy_from(&(cns.d * de));
    Some(s)
}

/// The tilt group's model ([`tilt_model`], coupling `plane.coupling()`) with the linearised
/// CNS of the plane ([`linear::tilt_plane`]) driven by its physical errors e_f, e_ω:
/// z = [tilt_model's 8; canal (3), x̂, β], w = [q̈, θ̈, f_ref, ω_ref],
/// y = [ê_f, ê_ω, e_f, e_ω, q, q̇, θ, θ̇, p_f, p_ω], p the perceived error, simulator − vehicle,
/// of specific force (m/s²) and angular velocity (rad/s). The CNS being linear, p is the
/// difference of what the simulator's and the vehicle's motion are perceived as. `None` when
/// either part is (the otolith low-pass on, an organ constant not positive).
pub(super) fn tilt_model_cns(
    plane: Plane,
    gains: &Gains,
    oto: &Otolith,
    canal: &Canal,
) -> Option<StateSpace<13, 4, 10>> {
    let base = tilt_model(plane.coupling(), oto, canal)?;
    with_cns(&base, [2, 3], &linear::tilt_plane(gains, plane)?)
}

/// The yaw group's model ([`yaw_model`]) with the linearised CNS of yaw ([`linear::yaw`])
/// driven by its physical error e_ω: z = [yaw_model's 4; canal (3), x̂], w = [ψ̈, ω_ref],
/// y = [ê_ω, e_ω, ψ, ψ̇, p_ω], p_ω the perceived yaw-rate error (rad/s). Not used by
/// `cnsMpc` yet (docs/algorithms.md §12.9: its slow mode keeps a yaw's after-effect).
#[cfg_attr(not(test), allow(dead_code))]
pub(super) fn yaw_model_cns(gains: &Gains, canal: &Canal) -> Option<StateSpace<8, 2, 5>> {
    with_cns(&yaw_model(canal)?, [1], &linear::yaw(gains)?)
}

/// The heave group's model ([`heave_model`]) with the perceived heave error
/// p_f = k·e_f (k = [`linear::heave_gain`], no states): z = [heave_model's 4],
/// w = [q̈, f_ref], y = [ê_f, e_f, q, q̇, p_f].
pub(super) fn heave_model_cns(gains: &Gains, oto: &Otolith) -> Option<StateSpace<4, 2, 5>> {
    let gain = StateSpace::<0, 1, 1> {
        a: SMatrix::zeros(),
        b: SMatrix::zeros(),
        c: SMatrix::zeros(),
        d: SMatrix::<f64, 1, 1>::new(linear::heave_gain(gains)?),
    };
    with_cns(&heave_model(oto)?, [1], &gain)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::filters::Discrete;
    use crate::frames::GRAVITY;
    use crate::motion::{PlatformMotion, VehicleMotion};
    use crate::perception::observer::{Observer, Perception};
    use crate::perception::simulator::head_motion;
    use crate::test_support::{Defaults, Rng};
    use nalgebra::{SVector, Vector3};

    fn gains() -> Gains {
        Observer::new(&Defaults::new()).unwrap().gains()
    }

    #[test]
    fn the_cns_models_extend_the_groups_models_unchanged() {
        let g = gains();
        for plane in [Plane::SurgePitch, Plane::SwayRoll] {
            let base =
                tilt_model(plane.coupling(), &Otolith::SURGE_SWAY, &Canal::PITCH_ROLL).unwrap();
            let m = tilt_model_cns(plane, &g, &Otolith::SURGE_SWAY, &Canal::PITCH_ROLL).unwrap();
            assert_eq!(m.a.fixed_view::<8, 8>(0, 0), base.a);
            assert_eq!(m.a.fixed_view::<8, 5>(0, 8), SMatrix::<f64, 8, 5>::zeros());
            assert_eq!(m.b.fixed_view::<8, 4>(0, 0), base.b);
            assert_eq!(m.c.fixed_view::<8, 8>(0, 0), base.c);
            assert_eq!(m.d.fixed_view::<8, 4>(0, 0), base.d);
        }
        let base = yaw_model(&Canal::YAW).unwrap();
        let m = yaw_model_cns(&g, &Canal::YAW).unwrap();
        assert_eq!(m.a.fixed_view::<4, 4>(0, 0), base.a);
        assert_eq!(m.c.fixed_view::<4, 4>(0, 0), base.c);
        let base = heave_model(&Otolith::HEAVE).unwrap();
        let m = heave_model_cns(&g, &Otolith::HEAVE).unwrap();
        assert_eq!(m.a, base.a);
        assert_eq!(m.c.fixed_view::<4, 4>(0, 0), base.c);
        // p_f = (2/3)·e_f.
        assert_eq!(m.c.row(4), base.c.row(1) * (2.0 / 3.0));
        assert_eq!(m.d.row(4), base.d.row(1) * (2.0 / 3.0));
        // Sizes that do not add up are refused.
        let cns = linear::yaw(&g).unwrap();
        assert!(with_cns::<4, 2, 4, 4, 1, 1, 9, 5>(&base, [1], &cns).is_none());
        assert!(with_cns::<4, 2, 4, 4, 1, 1, 8, 5>(&base, [4], &cns).is_none());
        let low_pass = Defaults::new().with(
            crate::variables::names::cns::otolith::LOW_PASS_FREQUENCY,
            2.0,
        );
        let g2 = Observer::new(&low_pass).unwrap().gains();
        assert!(
            tilt_model_cns(
                Plane::SurgePitch,
                &g2,
                &Otolith::SURGE_SWAY,
                &Canal::PITCH_ROLL
            )
            .is_none()
        );
        assert!(heave_model_cns(&g2, &Otolith::HEAVE).is_none());
    }

    /// A group's degree of freedom as the platform moves it.
    #[derive(Clone, Copy)]
    enum Dof {
        Surge,
        Sway,
        Heave,
        Roll,
        Pitch,
        Yaw,
    }

    /// Runs the continuous `model` (ZOH, steps of h) beside the nonlinear truth: the platform
    /// of its `dofs` (states [q_d, q̇_d] first, inputs u_d first, then the references) played
    /// through the motion at the head (`head_motion`, head at the reference point) into one
    /// nonlinear observer, the vehicle's references (`vehicle`) into another; `read` gives the
    /// perceived error, simulator − vehicle, to compare with the model's last outputs. Inputs
    /// and references are random staircases of amplitude `a` (m/s², a/g for rad/s and
    /// rad/s²; `angular[i]`: input i is angular). Returns the worst difference over the peak.
    #[allow(clippy::too_many_arguments)]
    fn against_the_observers<const NZ: usize, const NW: usize, const NY: usize, const NP: usize>(
        model: &StateSpace<NZ, NW, NY>,
        dofs: &[Dof],
        angular: [bool; NW],
        a: f64,
        vehicle: impl Fn(&[f64; NW]) -> VehicleMotion,
        read: impl Fn(&Perception, &Perception) -> [f64; NP],
    ) -> [f64; NP] {
        let (h, t_end) = (2e-4, 12.0);
        let mut rng = Rng(0x0C05_0021);
        let stairs: Vec<[f64; NW]> = (0..24)
            .map(|_| {
                std::array::from_fn(|i| {
                    let s = if angular[i] { a / GRAVITY } else { a };
                    rng.uniform(-s, s)
                })
            })
            .collect();
        let src = Defaults::new();
        let (mut sim, mut veh) = (Observer::new(&src).unwrap(), Observer::new(&src).unwrap());
        let d: Discrete<NZ, NW, NY> = model.discretize(h);
        let mut z = SVector::<f64, NZ>::zeros();
        let (mut worst, mut peak) = ([0.0f64; NP], [0.0f64; NP]);
        for k in 0..(t_end / h).round() as usize {
            let w = stairs[((k as f64 * h / 0.5) as usize).min(23)];
            // The platform at the middle of the step (its input held over the step).
            let mut pm = PlatformMotion::default();
            let mut held = [(0.0, 0.0); 2];
            for (i, dof) in dofs.iter().enumerate() {
                let (q, v, u) = (z[2 * i], z[2 * i + 1], w[i]);
                let (qm, vm) = (q + v * h / 2.0 + u * h * h / 8.0, v + u * h / 2.0);
                held[i] = (qm, vm);
                match dof {
                    Dof::Surge => pm.acceleration.x = u,
                    Dof::Sway => pm.acceleration.y = u,
                    Dof::Heave => pm.acceleration.z = u,
                    Dof::Roll | Dof::Pitch | Dof::Yaw => {
                        let j = match dof {
                            Dof::Roll => 0,
                            Dof::Pitch => 1,
                            _ => 2,
                        };
                        pm.attitude[j] = qm;
                        pm.attitude_rate[j] = vm;
                        pm.attitude_acceleration[j] = u;
                    }
                }
            }
            d.step(&mut z, &SVector::from(w));
            // The outputs at the end of the step with the platform held at the middle, as
            // the observer saw it (its outputs feed through the held input): else the
            // comparison itself would differ by O(h).
            let mut zc = z;
            for i in 0..dofs.len() {
                let (q, v) = held[i];
                zc[2 * i] = q;
                zc[2 * i + 1] = v;
            }
            let y = model.c * zc + model.d * SVector::from(w);
            let ps = sim.step(&head_motion(&pm, Vector3::zeros()), h);
            let pv = veh.step(&vehicle(&w), h);
            let truth = read(&ps, &pv);
            for i in 0..NP {
                peak[i] = peak[i].max(truth[i].abs());
                worst[i] = worst[i].max((y[NY - NP + i] - truth[i]).abs());
            }
        }
        assert!(peak.iter().all(|&p| p > 0.0), "{peak:?}");
        std::array::from_fn(|i| worst[i] / peak[i])
    }

    fn motion(f: [f64; 3], w: [f64; 3]) -> VehicleMotion {
        VehicleMotion {
            specific_force: Vector3::new(f[0], f[1], f[2] - GRAVITY),
            angular_velocity: Vector3::from(w),
        }
    }

    #[test]
    fn the_perceived_errors_match_two_nonlinear_observers() {
        let g = gains();
        let (oto, canal) = (&Otolith::SURGE_SWAY, &Canal::PITCH_ROLL);
        let a = 1e-4;
        let angular = [false, true, false, true];
        let e = against_the_observers(
            &tilt_model_cns(Plane::SurgePitch, &g, oto, canal).unwrap(),
            &[Dof::Surge, Dof::Pitch],
            angular,
            a,
            |w| motion([w[2], 0.0, 0.0], [0.0, w[3], 0.0]),
            |s, v| {
                [
                    s.specific_force.x - v.specific_force.x,
                    s.angular_velocity.y - v.angular_velocity.y,
                ]
            },
        );
        eprintln!("surge + pitch: worst/peak {e:?}");
        assert!(e.iter().all(|&x| x < 1e-6), "{e:?}");
        let e = against_the_observers(
            &tilt_model_cns(Plane::SwayRoll, &g, oto, canal).unwrap(),
            &[Dof::Sway, Dof::Roll],
            angular,
            a,
            |w| motion([0.0, w[2], 0.0], [w[3], 0.0, 0.0]),
            |s, v| {
                [
                    s.specific_force.y - v.specific_force.y,
                    s.angular_velocity.x - v.angular_velocity.x,
                ]
            },
        );
        eprintln!("sway + roll: worst/peak {e:?}");
        assert!(e.iter().all(|&x| x < 1e-6), "{e:?}");
        let e = against_the_observers(
            &heave_model_cns(&g, &Otolith::HEAVE).unwrap(),
            &[Dof::Heave],
            [false, false],
            a,
            |w| motion([0.0, 0.0, w[1]], [0.0; 3]),
            |s, v| [s.specific_force.z - v.specific_force.z],
        );
        eprintln!("heave: worst/peak {e:?}");
        assert!(e[0] < 1e-6, "{e:?}");
        let e = against_the_observers(
            &yaw_model_cns(&g, &Canal::YAW).unwrap(),
            &[Dof::Yaw],
            [true, true],
            a,
            |w| motion([0.0; 3], [0.0, 0.0, w[1]]),
            |s, v| [s.angular_velocity.z - v.angular_velocity.z],
        );
        eprintln!("yaw: worst/peak {e:?}");
        assert!(e[0] < 1e-6, "{e:?}");
    }
}
