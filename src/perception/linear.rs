//! The CNS observer of [`super::observer`] linearised about upright rest: the linear models a
//! planner can carry in its prediction (docs/algorithms.md §5.5, issue 21).
//!
//! # Frame, units, the point of linearisation
//!
//! Internal **aerospace** axes (x fwd, y right, z down), SI units. The point is the head at
//! rest and level: specific force `s₀ = [0, 0, −g]`, angular velocity 0, the observer in its
//! steady state there (ĝ along the GIF, every filter at 0). The inputs are the deviations from
//! it, δs = s − s₀ (m/s²) and ω (rad/s); the outputs the deviations of what the observer
//! reports, the perceived specific force δŝ = ŝ − s₀ and the perceived angular velocity ω̂.
//!
//! # The equations (derived from the observer's, module docs of [`super::observer`])
//!
//! To first order the three axes separate into two **tilt planes** (surge + pitch: δs_x with
//! q; sway + roll: δs_y with p), **heave** (δs_z) and **yaw** (r); nothing couples them (the
//! cross products ω̂ × ĝ and α_oto × α̂_oto are of second order off these pairs). In a tilt
//! plane, with the coupling c = +g (surge + pitch: a nose-up tilt θ gives s_x = gθ) or
//! c = −g (sway + roll: a right-down roll φ gives s_y = −gφ), let β be the perceived tilt (the
//! small angle of ĝ off the vertical, the observer's `tilt_pitch` or `tilt_roll`, rad). Then,
//! without the otolith low-pass (the default, as in \[P\]):
//!
//! ```text
//! canal      ż_c = A_c z_c + B_c ω,   α = C_c z_c + D_c ω         (3 states, the observer's own)
//! conflict   E   = (δs − c β) / (c (1 − K_a))                     (the GIF-direction error e_f, rad)
//! rate       ω̂   = [K_ω (α + x̂/τ̂) + K_fω E] / (1 + K_ω)
//! internal   x̂̇   = ω̂ − x̂/τ̂                                         (internal canal model)
//! gravity    β̇   = ω̂ + K_f E                                       (ĝ̇ = −(ω̂ + K_f e_f) × ĝ)
//! force      δŝ  = (c β − K_a δs) / (1 − K_a)                      (ŝ = â − ĝ, â = K_a(f − ĝ)/(1 − K_a))
//! ```
//!
//! The conflict follows from e_f = ∠(f, f̂) about unit(f × f̂) with f = g·(…) the GIF and
//! f̂ = (ĝ − K_a f)/(1 − K_a): its in-plane component is (f_∥ − f̂_∥)/g, and
//! f_∥ − f̂_∥ = (f_∥ − ĝ_∥)/(1 − K_a). A held δs is felt at first as −K_a/(1 − K_a) of it
//! (2/3 with K_a = −2) and, as β turns to δs/c (the somatogravic tilt), wholly: E → 0 and
//! δŝ → δs. A real tilt θ (δs = cθ, ω = θ̇) is perceived as one: β → θ.
//!
//! Heave: f stays along ĝ, so e_f = 0 and ĝ does not move; `δŝ_z = −K_a/(1 − K_a)·δs_z`, a
//! pure gain ([`heave_gain`]), exact for any amplitude that keeps the GIF pointing down.
//! Yaw: ĝ is along the axis of rotation, so e_f = 0 to first order and only the canal loop
//! remains: `ω̂ = K_ω(α + x̂/τ̂)/(1 + K_ω)`, `x̂̇ = ω̂ − x̂/τ̂` ([`yaw`]).
//!
//! With the otolith low-pass on (`cns.otolith.lowPassFrequency` > 0) the otoliths and the
//! internal otolith model carry states of their own; these models do not cover it and return
//! `None`. The canal low-pass is the canal's third state and is covered.
//!
//! Source: the observer of Merfeld et al. (1993) and Merfeld & Zupan (2002) as implemented in
//! [`super::observer`]; the linearisation is ours. The tests hold every model against the
//! nonlinear observer driven by small inputs.

use super::observer::Gains;
use crate::filters::StateSpace;
use crate::frames::GRAVITY;
use nalgebra::SMatrix;

/// A tilt plane of the linearised observer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Plane {
    /// Surge and pitch: δs_x and q (aerospace y), the perceived pitch (nose up positive).
    SurgePitch,
    /// Sway and roll: δs_y and p (aerospace x), the perceived roll (right side down positive).
    SwayRoll,
}

impl Plane {
    /// The tilt's coupling c into the specific force of the plane, m/s² per rad: a tilt β
    /// gives δs = c·β (+g for pitch, −g for roll; the same as the mpc's tilt coordination).
    pub fn coupling(self) -> f64 {
        match self {
            Plane::SurgePitch => GRAVITY,
            Plane::SwayRoll => -GRAVITY,
        }
    }
}

/// The linear model of a tilt plane (module docs): states z = [canal (3), x̂ (rad), β (rad)],
/// inputs w = [δs (m/s²), ω (rad/s)], outputs y = [δŝ (m/s²), ω̂ (rad/s)], all of the plane
/// in aerospace axes. `None` with the otolith low-pass on, or for gains that make the loops
/// singular (1 + K_ω = 0, 1 − K_a = 0, τ̂ ≤ 0; the observer's parameter checks exclude them).
pub fn tilt_plane(g: &Gains, plane: Plane) -> Option<StateSpace<5, 2, 2>> {
    if !loops_regular(g) {
        return None;
    }
    let c = plane.coupling();
    let cw = g.k_omega / (1.0 + g.k_omega);
    let cfw = g.k_f_omega / (1.0 + g.k_omega);
    let inv_tau = 1.0 / g.tau_hat;
    let one_minus_ka = 1.0 - g.k_a;
    // E = e_s·δs − e_b·β.
    let (e_s, e_b) = (1.0 / (c * one_minus_ka), 1.0 / one_minus_ka);
    let cc = &g.canal;
    let mut s = StateSpace::<5, 2, 2>::zeros();
    // The ω̂ row of C and D: c_ω(C_c z_c + x̂/τ̂) − c_fω e_b β + c_fω e_s δs + c_ω D_c ω.
    let mut w_row = SMatrix::<f64, 1, 5>::zeros();
    for i in 0..3 {
        w_row[i] = cw * cc.c[i];
        for j in 0..3 {
            s.a[(i, j)] = cc.a[(i, j)];
        }
        s.b[(i, 1)] = cc.b[i];
    }
    w_row[3] = cw * inv_tau;
    w_row[4] = -cfw * e_b;
    let w_d = [cfw * e_s, cw * cc.d[0]];
    for j in 0..5 {
        // x̂̇ = ω̂ − x̂/τ̂, β̇ = ω̂ + K_f E.
        s.a[(3, j)] = w_row[j];
        s.a[(4, j)] = w_row[j];
        s.c[(1, j)] = w_row[j];
    }
    s.a[(3, 3)] -= inv_tau;
    s.a[(4, 4)] -= g.k_f * e_b;
    for (k, &dk) in w_d.iter().enumerate() {
        s.b[(3, k)] = dk;
        s.b[(4, k)] = dk;
        s.d[(1, k)] = dk;
    }
    s.b[(4, 0)] += g.k_f * e_s;
    // δŝ = (c β − K_a δs)/(1 − K_a).
    s.c[(0, 4)] = c / one_minus_ka;
    s.d[(0, 0)] = -g.k_a / one_minus_ka;
    Some(s)
}

/// The perceived heave specific force per unit of its deviation, `−K_a/(1 − K_a)` (module
/// docs; 2/3 with the default K_a = −2). `None` with the otolith low-pass on (heave then has
/// dynamics) or K_a = 1.
pub fn heave_gain(g: &Gains) -> Option<f64> {
    (g.otolith_low_pass == 0.0 && g.k_a != 1.0).then(|| -g.k_a / (1.0 - g.k_a))
}

/// The linear model of yaw (module docs): states z = [canal (3), x̂ (rad)], input r (rad/s),
/// output r̂ (rad/s). `None` for gains that make the canal loop singular (1 + K_ω = 0,
/// τ̂ ≤ 0).
pub fn yaw(g: &Gains) -> Option<StateSpace<4, 1, 1>> {
    if !(g.k_omega != -1.0 && g.tau_hat > 0.0) {
        return None;
    }
    let cw = g.k_omega / (1.0 + g.k_omega);
    let inv_tau = 1.0 / g.tau_hat;
    let cc = &g.canal;
    let mut s = StateSpace::<4, 1, 1>::zeros();
    for i in 0..3 {
        for j in 0..3 {
            s.a[(i, j)] = cc.a[(i, j)];
        }
        s.b[i] = cc.b[i];
        s.c[i] = cw * cc.c[i];
    }
    s.c[3] = cw * inv_tau;
    s.d[0] = cw * cc.d[0];
    for j in 0..4 {
        s.a[(3, j)] = s.c[j];
    }
    s.a[(3, 3)] -= inv_tau;
    s.b[3] = s.d[0];
    Some(s)
}

/// Whether the closed-form loops of a tilt plane exist: no otolith low-pass, 1 + K_ω ≠ 0,
/// 1 − K_a ≠ 0, τ̂ > 0.
fn loops_regular(g: &Gains) -> bool {
    g.otolith_low_pass == 0.0 && g.k_omega != -1.0 && g.k_a != 1.0 && g.tau_hat > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::filters::Discrete;
    use crate::motion::VehicleMotion;
    use crate::perception::observer::{Observer, Perception};
    use crate::test_support::{Defaults, Rng};
    use crate::variables::names::cns;
    use nalgebra::{SVector, Vector3};

    /// The MIT Observer's gains with its 2 Hz canal low-pass (the otolith one is not
    /// covered), docs/algorithms.md §5.2.
    fn observer_gains() -> Defaults {
        Defaults::new()
            .with(cns::gain::OMEGA, 8.0)
            .with(cns::gain::F, 4.0)
            .with(cns::gain::F_OMEGA, 8.0)
            .with(cns::gain::A, -4.0)
            .with(cns::canal::LOW_PASS_FREQUENCY, 2.0)
    }

    /// The worst difference of `linear` from `nonlinear` over a run, relative to the peak of
    /// `nonlinear`, per output, for the outputs of both at the end of every step.
    fn relative_errors<const P: usize>(runs: &[([f64; P], [f64; P])]) -> [f64; P] {
        let mut out = [0.0; P];
        for (i, o) in out.iter_mut().enumerate() {
            let peak = runs.iter().map(|(_, n)| n[i].abs()).fold(0.0, f64::max);
            assert!(peak > 0.0, "output {i} never moves");
            let worst = runs
                .iter()
                .map(|(l, n)| (l[i] - n[i]).abs())
                .fold(0.0, f64::max);
            *o = worst / peak;
        }
        out
    }

    /// Runs the nonlinear observer of `src` and the linear `model` side by side for `t_end` at
    /// steps of `h`, the input `u(t)` (sampled at the middle of each step) entering the model
    /// as it is and the observer through `motion`; `read` picks the observer's outputs.
    #[allow(clippy::too_many_arguments)]
    fn compare<const N: usize, const M: usize, const P: usize>(
        src: &Defaults,
        model: &StateSpace<N, M, P>,
        h: f64,
        t_end: f64,
        u: impl Fn(f64) -> [f64; M],
        motion: impl Fn(&[f64; M]) -> VehicleMotion,
        read: impl Fn(&Perception) -> [f64; P],
    ) -> Vec<([f64; P], [f64; P])> {
        let mut obs = Observer::new(src).unwrap();
        let d: Discrete<N, M, P> = model.discretize(h);
        let mut z = SVector::<f64, N>::zeros();
        let n = (t_end / h).round() as usize;
        (0..n)
            .map(|k| {
                let uk = u((k as f64 + 0.5) * h);
                let y = d.step(&mut z, &SVector::from(uk));
                let p = obs.step(&motion(&uk), h);
                (std::array::from_fn(|i| y[i]), read(&p))
            })
            .collect()
    }

    fn plane_motion(plane: Plane) -> impl Fn(&[f64; 2]) -> VehicleMotion {
        move |u: &[f64; 2]| {
            let (f, w) = match plane {
                Plane::SurgePitch => ([u[0], 0.0, -GRAVITY], [0.0, u[1], 0.0]),
                Plane::SwayRoll => ([0.0, u[0], -GRAVITY], [u[1], 0.0, 0.0]),
            };
            VehicleMotion {
                specific_force: Vector3::from(f),
                angular_velocity: Vector3::from(w),
            }
        }
    }

    /// [δŝ, ω̂, perceived tilt] of the plane from the observer.
    fn plane_read(plane: Plane) -> impl Fn(&Perception) -> [f64; 3] {
        move |p: &Perception| match plane {
            Plane::SurgePitch => [p.specific_force.x, p.angular_velocity.y, p.tilt_pitch],
            Plane::SwayRoll => [p.specific_force.y, p.angular_velocity.x, p.tilt_roll],
        }
    }

    /// The plane's model with β (its last state) as a third output.
    fn with_tilt(m: &StateSpace<5, 2, 2>) -> StateSpace<5, 2, 3> {
        let mut s = StateSpace::<5, 2, 3> {
            a: m.a,
            b: m.b,
            c: SMatrix::zeros(),
            d: SMatrix::zeros(),
        };
        for j in 0..5 {
            s.c[(0, j)] = m.c[(0, j)];
            s.c[(1, j)] = m.c[(1, j)];
        }
        s.d.fixed_view_mut::<2, 2>(0, 0).copy_from(&m.d);
        s.c[(2, 4)] = 1.0;
        s
    }

    /// A step of specific force (held from 0.5 s), a pulse of angular velocity (1 s to 1.5 s)
    /// and a random staircase of both, of amplitude `a` (m/s², and a/g rad/s).
    fn plane_inputs(a: f64) -> [Box<dyn Fn(f64) -> [f64; 2]>; 3] {
        let mut rng = Rng(0x5EED_0021);
        let stairs: Vec<[f64; 2]> = (0..40)
            .map(|_| [rng.uniform(-a, a), rng.uniform(-a, a) / GRAVITY])
            .collect();
        [
            Box::new(move |t| [if t >= 0.5 { a } else { 0.0 }, 0.0]),
            Box::new(move |t| {
                [
                    0.0,
                    if (1.0..1.5).contains(&t) {
                        a / GRAVITY
                    } else {
                        0.0
                    },
                ]
            }),
            Box::new(move |t| stairs[((t / 0.5) as usize).min(39)]),
        ]
    }

    #[test]
    fn the_tilt_planes_match_the_observer_for_small_inputs() {
        for (name, src) in [("Merfeld", Defaults::new()), ("Observer", observer_gains())] {
            let gains = Observer::new(&src).unwrap().gains();
            for plane in [Plane::SurgePitch, Plane::SwayRoll] {
                let model = with_tilt(&tilt_plane(&gains, plane).unwrap());
                for (i, u) in plane_inputs(1e-5).iter().enumerate() {
                    let runs = compare(
                        &src,
                        &model,
                        2e-4,
                        20.0,
                        u,
                        plane_motion(plane),
                        plane_read(plane),
                    );
                    let e = relative_errors(&runs);
                    eprintln!(
                        "{name} {plane:?} input {i}: worst/peak {:?}",
                        e.map(|x| format!("{x:.1e}"))
                    );
                    assert!(e.iter().all(|&x| x < 1e-6), "{name} {plane:?} {i}: {e:?}");
                }
            }
        }
    }

    #[test]
    fn the_difference_is_of_third_order_in_the_amplitude() {
        // A plane is odd in its inputs (mirroring them mirrors the observer), so what the
        // linear model leaves out is of third order: ten times the amplitude, a hundred times
        // the relative difference. A wrong coefficient would not scale so.
        let src = Defaults::new();
        let gains = Observer::new(&src).unwrap().gains();
        let model = with_tilt(&tilt_plane(&gains, Plane::SurgePitch).unwrap());
        let worst = |a: f64| {
            let u = &plane_inputs(a)[2];
            let runs = compare(
                &src,
                &model,
                2e-4,
                20.0,
                u,
                plane_motion(Plane::SurgePitch),
                plane_read(Plane::SurgePitch),
            );
            relative_errors(&runs).into_iter().fold(0.0, f64::max)
        };
        let (small, large) = (worst(1e-2), worst(1e-1));
        eprintln!("relative difference at 1e-2 m/s²: {small:.2e}, at 1e-1: {large:.2e}");
        assert!((large / small - 100.0).abs() < 10.0, "{small} {large}");
    }

    #[test]
    fn the_linearisation_holds_to_a_few_percent_for_driving_steps() {
        // What a planner's prediction of the vehicle's perception gives up: a held step of
        // specific force of driving size, worst difference over the peak per output
        // [δŝ, ω̂, β], against the observer (the sizes docs/algorithms.md §5.5 quotes).
        let src = Defaults::new();
        let gains = Observer::new(&src).unwrap().gains();
        let model = with_tilt(&tilt_plane(&gains, Plane::SurgePitch).unwrap());
        for (a, bound) in [(1.0, 0.01), (4.0, 0.15)] {
            let runs = compare(
                &src,
                &model,
                1e-3,
                20.0,
                &plane_inputs(a)[0],
                plane_motion(Plane::SurgePitch),
                plane_read(Plane::SurgePitch),
            );
            let e = relative_errors(&runs);
            eprintln!(
                "step of {a} m/s²: worst/peak {:?}",
                e.map(|x| format!("{x:.4}"))
            );
            assert!(e.iter().all(|&x| x < bound), "{a}: {e:?}");
        }
    }

    #[test]
    fn the_yaw_model_matches_the_observer() {
        for src in [Defaults::new(), observer_gains()] {
            let gains = Observer::new(&src).unwrap().gains();
            let model = yaw(&gains).unwrap();
            for (i, u) in plane_inputs(1e-3).iter().enumerate().skip(1) {
                let runs = compare(
                    &src,
                    &model,
                    2e-4,
                    20.0,
                    |t| [u(t)[1]],
                    |w| VehicleMotion {
                        specific_force: Vector3::new(0.0, 0.0, -GRAVITY),
                        angular_velocity: Vector3::new(0.0, 0.0, w[0]),
                    },
                    |p| [p.angular_velocity.z],
                );
                let e = relative_errors(&runs);
                eprintln!(
                    "yaw input {i}: worst/peak {:?}",
                    e.map(|x| format!("{x:.1e}"))
                );
                assert!(e[0] < 1e-6, "{i}: {e:?}");
            }
        }
    }

    #[test]
    fn the_heave_gain_is_exact() {
        // Heave keeps the GIF along ĝ: the observer is linear there for any amplitude.
        for (src, want) in [(Defaults::new(), 2.0 / 3.0), (observer_gains(), 0.8)] {
            let mut obs = Observer::new(&src).unwrap();
            let k = heave_gain(&obs.gains()).unwrap();
            assert!((k - want).abs() < 1e-15, "{k}");
            for (t, ds) in [(0.1, 3.0), (0.5, -5.0), (2.0, 1e-4)] {
                let p = obs.step(
                    &VehicleMotion {
                        specific_force: Vector3::new(0.0, 0.0, -GRAVITY + ds),
                        angular_velocity: Vector3::zeros(),
                    },
                    t,
                );
                let got = p.specific_force.z + GRAVITY;
                assert!(
                    (got - k * ds).abs() < 1e-12 * ds.abs().max(1.0),
                    "{got} {ds}"
                );
            }
        }
    }

    #[test]
    fn held_inputs_reach_the_somatogravic_and_tilt_steady_states() {
        // DC gains: a held δs is felt wholly and as a tilt β = δs/c; a held rate is adapted
        // away only by the canal (with τ_a the canal itself returns to 0: ω̂ → 0).
        let gains = Observer::new(&Defaults::new()).unwrap().gains();
        for plane in [Plane::SurgePitch, Plane::SwayRoll] {
            let m = with_tilt(&tilt_plane(&gains, plane).unwrap());
            // The canal's third state is an integrator without input (the low-pass off):
            // the steady state from a long ZOH run instead of A⁻¹.
            let d = m.discretize(1.0);
            let mut z = SVector::<f64, 5>::zeros();
            let mut y = SVector::<f64, 3>::zeros();
            for _ in 0..3000 {
                y = d.step(&mut z, &SVector::from([1.0, 0.0]));
            }
            let c = plane.coupling();
            assert!((y[0] - 1.0).abs() < 1e-9 && y[1].abs() < 1e-9, "{y:?}");
            assert!((y[2] - 1.0 / c).abs() < 1e-9, "{y:?}");
            // The first instant: −K_a/(1 − K_a) of δs, and ω̂ from the conflict's feedthrough.
            assert!((m.d[(0, 0)] - 2.0 / 3.0).abs() < 1e-15);
        }
    }

    #[test]
    fn the_canal_without_adaptation_is_the_first_order_high_pass() {
        // s/(s + 1/τ_d): a unit rate step gives α = e^{−t/τ_d}; the adapted canal differs
        // from it by the 80 s adaptation only (and, with the low-pass, both have it).
        for src in [Defaults::new(), observer_gains()] {
            let g = Observer::new(&src).unwrap().gains();
            let (adapted, unadapted) = (g.canal, g.without_canal_adaptation().canal);
            let (da, du) = (adapted.discretize(1e-3), unadapted.discretize(1e-3));
            let (mut za, mut zu) = (SVector::<f64, 3>::zeros(), SVector::<f64, 3>::zeros());
            let one = SVector::<f64, 1>::new(1.0);
            for k in 1..=3000 {
                let (ya, yu) = (da.step(&mut za, &one)[0], du.step(&mut zu, &one)[0]);
                let t = k as f64 * 1e-3;
                if g.canal.d[0] == 1.0 {
                    // No low-pass: exactly the exponential.
                    assert!((yu - crate::math::exp(-t / 5.7)).abs() < 1e-12, "{t}: {yu}");
                }
                // The adaptation's share grows as t/τ_a.
                assert!((ya - yu).abs() < 1.5 * t / 80.0, "{t}: {ya} {yu}");
            }
        }
    }

    #[test]
    fn the_otolith_low_pass_is_not_covered() {
        let src = Defaults::new().with(cns::otolith::LOW_PASS_FREQUENCY, 2.0);
        let gains = Observer::new(&src).unwrap().gains();
        assert!(gains.otolith_low_pass > 0.0);
        assert!(tilt_plane(&gains, Plane::SurgePitch).is_none());
        assert!(heave_gain(&gains).is_none());
        // Yaw does not see the otoliths.
        assert!(yaw(&gains).is_some());
    }
}
