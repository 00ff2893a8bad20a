//! Classical washout (Reid & Nahon 1985; Nahon & Reid 1990; [P] §2.1, Fig. 2; docs/algorithms.md §2).
//!
//! Vehicle specific force f_A and angular velocity ω_A (body aerospace axes, SI) in, platform
//! demand out (inertial aerospace axes, 3-2-1 Euler angles). Per internal step of `dt` s:
//!
//! 1. **Scale and limit** (§2.5), per axis: `f_AS = f_trim + SL_f(f_A − f_trim)` with the
//!    level-at-rest trim `f_trim = [0, 0, −g]` (only the motion part is scaled, so K ≠ 1 does
//!    not inject a permanent heave acceleration), and `ω_AS = SL_ω(ω_A)`. `SL` is
//!    `clamp(K·u, ±limit)` or the odd cubic of [`Scaling`].
//! 2. **Translational channel:** `a_I = L_IS(β_S)·f_AS + g_I` (Reid–Nahon attitude feedback,
//!    β_S the algorithm's own output attitude of the previous step) on x and y; on z the
//!    same with `classical.heave.tiltCoupling = true` ([P]), by default `a_I,z = f_AS,z + g`,
//!    so the tilt coordination does not drive heave (with the coupling, a sustained 4 m/s²
//!    tilt pulls heave down by ≈ f²/(2g)/ω² ≈ 0.8 m, [P] Table 5), `S_I = ∬ HP_TR(s)·a_I`
//!    with `HP_TR = s²/(s² + 2ζω s + ω²)` ([P] Eq. 2), optionally times `s/(s + ω_b)`. The
//!    position and velocity are states of the filter (p = q1, v = q2, §2.3): no integrator.
//! 3. **Tilt coordination:** `f_AL = LP(s)·f_AS` on x and y, `LP = ω²/(s² + 2ζω s + ω²)`
//!    ([P] Eq. 3); `β_SL` from the tilt law of [`TiltLaw`] (§1: θ from f_x, φ from f_y, a
//!    forward force pitches nose up, a rightward force rolls left wing down); then the rate
//!    limit `|β̇_SL| ≤ tilt.rateLimit` per axis.
//! 4. **Rotational channel:** `β̇_A = T_S(β_S)·ω_AS`, `β̇_SH = HP_RO(s)·β̇_A` with
//!    `HP_RO = s/(s + ω)` ([P] Eq. 5), `β_SH = ∫β̇_SH` = the HP1 state (§2.3).
//! 5. **Output:** `β_S = β_SL + β_SH` ([P] Eq. 6; yaw has no tilt), `β̇_S = β̇_SL + β̇_SH`.
//!
//! **Fitted to the envelope** (`classical.fitToEnvelope`, default true). The defaults are tuned
//! for the default 6-DOF envelope (surge, sway ±1 m, heave ±0.5 m, rotations ±30°); on the
//! envelope the user states, the cues are scaled so that the same manoeuvre uses the same
//! share of it: the translational channel's input a_I on axis i by `min(1, L_i/L_ref,i)`, the
//! tilt and the roll/pitch rates by `min(1, L_roll/30°, L_pitch/30°)`, the yaw rate by
//! `min(1, L_yaw/30°)`, L the position limits in force (`fd301.limit.*` with the FD301, whose
//! locked surge, sway and yaw give 0). The filters are linear, so position, velocity and
//! acceleration of the demand scale alike and a halved envelope (positions, rates and
//! accelerations halved) sees the same limiting as the default one. Larger envelopes are not
//! scaled up (factor at most 1); the reproduction settings (every limit 100) are unaffected.
//!
//! **Integration.** The LTI blocks (HP_TR, LP, HP_RO) are discretised exactly (ZOH, via
//! [`crate::filters`]) for the step `dt`, re-discretised only when `dt` changes. Their inputs
//! are held over the step. The nonlinear parts — the L_IS and T_S feedback of the previous
//! step's attitude, the tilt law and the rate limit — are evaluated once per internal step
//! (explicit, first order in `dt`); the pipeline keeps `dt ≤ solver.maxStep ≤ 5 ms`, where the
//! result agrees with 1 ms to well under 1 % of the peak (tests below). The tilt rate is the
//! rate-limited increment divided by `dt`, so the reported attitude rate integrates exactly
//! to the reported tilt.
//!
//! Defaults ([P] Table 3 and our calibration, docs/algorithms.md §9.1): ζ = 0.75, ω = 1 rad/s for
//! HP_TR and LP, ω = 1 rad/s for HP_RO, K = 1, limits wide open, small-angle tilt, no
//! third-order term. With `tilt.rateLimit` opened up these reproduce [P] Table 5.

use crate::math;
use nalgebra::{Matrix3, SMatrix, Vector2, Vector3};
use std::f64::consts::FRAC_PI_6;

use crate::filters::{Discrete, StateSpace, high_pass_1, high_pass_2, low_pass_2};
use crate::frames::{GRAVITY, GRAVITY_INERTIAL, body_rates_to_euler_rates, body_to_inertial};
use crate::motion::{PlatformDemand, PlatformMotion, VehicleMotion};
use crate::params::{ParamError, ParamSource, non_negative, positive};

use crate::variables::names::{self, classical};

/// The level-at-rest specific force `[0, 0, −g]` (body aerospace, m/s²): the trim about which
/// the specific force is scaled (docs/algorithms.md §2.5).
const TRIM: Vector3<f64> = Vector3::new(0.0, 0.0, -GRAVITY);

/// The step the filters are discretised for before the first call to `step`, s (the default
/// `solver.maxStep`); any other `dt` re-discretises.
const INITIAL_DT: f64 = 1e-3;

/// The shape of a scaling-and-limiting block (docs/algorithms.md §2.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// `y = clamp(K·u, ±limit)` (FMI value 1).
    Linear,
    /// Odd cubic `y = K·u − K·u³/(3 u_max²)` on `|u| < u_max = 1.5·limit/K`, `±limit` beyond
    /// (FMI value 2): slope K at the origin, `y(u_max) = limit` and `y′(u_max) = 0`, i.e. the
    /// NASA Langley "third-order polynomial" gain with c2 = 0, parametrised by its small-signal
    /// gain and its saturation level.
    Cubic,
}

impl Shape {
    fn read(src: &dyn ParamSource, name: &str) -> Result<Self, ParamError> {
        match src.integer(name) {
            1 => Ok(Shape::Linear),
            2 => Ok(Shape::Cubic),
            v => Err(ParamError::new(
                name,
                format!("must be 1 (linear) or 2 (cubic), got {v}"),
            )),
        }
    }
}

/// Scaling and limiting of one input axis (docs/algorithms.md §2.5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scaling {
    /// Small-signal gain K ≥ 0, 1.
    pub gain: f64,
    /// Output limit > 0, in the unit of the input (m/s² or rad/s).
    pub limit: f64,
    pub shape: Shape,
}

impl Scaling {
    fn read(
        src: &dyn ParamSource,
        gain: &str,
        limit: &str,
        shape: Shape,
    ) -> Result<Self, ParamError> {
        Ok(Scaling {
            gain: non_negative(src, gain)?,
            limit: positive(src, limit)?,
            shape,
        })
    }

    /// The scaled and limited value of `u`; odd, monotone, `|y| ≤ limit`.
    pub fn apply(&self, u: f64) -> f64 {
        match self.shape {
            Shape::Linear => (self.gain * u).clamp(-self.limit, self.limit),
            Shape::Cubic => {
                if self.gain == 0.0 {
                    return 0.0;
                }
                let u_max = 1.5 * self.limit / self.gain;
                if u.abs() >= u_max {
                    self.limit.copysign(u)
                } else {
                    self.gain * u * (1.0 - u * u / (3.0 * u_max * u_max))
                }
            }
        }
    }
}

/// How the tilt (φ_SL, θ_SL) follows from the low-passed specific force f_AL (docs/algorithms.md §1,
/// body aerospace axes; the static relation is `f = [g sinθ, −g sinφ cosθ, −g cosφ cosθ]`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TiltLaw {
    /// θ = f_x/g, φ = −f_y/g, each clamped to ±π/2 (FMI value 1, the default: it reproduces
    /// [P] Table 5, docs/algorithms.md §9.1).
    SmallAngle,
    /// θ = asin(f_x/g), φ = −asin(f_y/(g cosθ)), arguments clamped to [−1, 1] (value 2).
    Asin,
    /// [P] Eq. 4, β_SL = atan(f_AL/g) per axis, with the signs of §1: θ = atan(f_x/g),
    /// φ = −atan(f_y/g) (value 3).
    Atan,
}

impl TiltLaw {
    fn read(src: &dyn ParamSource) -> Result<Self, ParamError> {
        match src.integer(classical::tilt::LAW) {
            1 => Ok(TiltLaw::SmallAngle),
            2 => Ok(TiltLaw::Asin),
            3 => Ok(TiltLaw::Atan),
            v => Err(ParamError::new(
                classical::tilt::LAW,
                format!("must be 1 (small angle), 2 (asin) or 3 (atan), got {v}"),
            )),
        }
    }

    /// The tilt (φ, θ), rad, that cues the low-passed specific force (f_x, f_y), m/s².
    pub fn tilt(self, fx: f64, fy: f64) -> (f64, f64) {
        use std::f64::consts::FRAC_PI_2;
        match self {
            TiltLaw::SmallAngle => (
                (-fy / GRAVITY).clamp(-FRAC_PI_2, FRAC_PI_2),
                (fx / GRAVITY).clamp(-FRAC_PI_2, FRAC_PI_2),
            ),
            TiltLaw::Asin => {
                let theta = math::asin((fx / GRAVITY).clamp(-1.0, 1.0));
                // cosθ ≥ 0 on the asin range; keep the division finite at θ = ±90°.
                let den = (GRAVITY * math::cos(theta)).max(1e-12);
                (-math::asin((fy / den).clamp(-1.0, 1.0)), theta)
            }
            TiltLaw::Atan => (-math::atan2(fy, GRAVITY), math::atan2(fx, GRAVITY)),
        }
    }
}

/// The tunable parameters (everything but the tilt law and the third-order switch).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Tunables {
    /// Scaling of the specific force motion part, x, y, z.
    specific_force: [Scaling; 3],
    /// Scaling of the body rates p, q, r.
    angular_rate: [Scaling; 3],
    /// HP_TR damping and natural frequency (rad/s), third-order break ω_b (rad/s).
    tr_zeta: f64,
    tr_omega: f64,
    tr_omega_b: f64,
    /// LP damping and natural frequency (rad/s).
    lp_zeta: f64,
    lp_omega: f64,
    /// HP_RO break frequency, rad/s.
    ro_omega: f64,
    /// Tilt-rate limit, rad/s.
    tilt_rate_limit: f64,
    /// The envelope fit (`classical.fitToEnvelope`): factors on the translational channel's
    /// input per inertial axis x, y, z, on the tilt and the roll/pitch rates, and on the yaw
    /// rate, each `min(1, L / L_ref)` for the limit L in force (1 without the fit).
    fit: EnvelopeFit,
}

/// The reference envelope the defaults are tuned for: the default 6-DOF position limits
/// (surge, sway 1 m, heave 0.5 m, rotations 30°).
const REFERENCE_LIMITS: [f64; 6] = [1.0, 1.0, 0.5, FRAC_PI_6, FRAC_PI_6, FRAC_PI_6];

/// The cue scaling that fits the classical washout to the envelope in force (module
/// documentation, "Fitted to the envelope").
#[derive(Clone, Copy, Debug, PartialEq)]
struct EnvelopeFit {
    translation: [f64; 3],
    tilt: f64,
    yaw: f64,
}

impl EnvelopeFit {
    const NONE: EnvelopeFit = EnvelopeFit {
        translation: [1.0; 3],
        tilt: 1.0,
        yaw: 1.0,
    };

    /// From the position limits in force (`fd301.limit.*` with `fd301.enabled`, surge, sway
    /// and yaw then 0; `platform.limit.*` otherwise), when `classical.fitToEnvelope`.
    fn read(src: &dyn ParamSource) -> Result<Self, ParamError> {
        if !src.boolean(classical::FIT_TO_ENVELOPE) {
            return Ok(Self::NONE);
        }
        let fd301 = src.boolean(names::fd301::ENABLED);
        let mut l = [0.0; 6];
        for (i, platform_limit) in names::platform::limit::AXES.into_iter().enumerate() {
            let on_fd301 = crate::fd301::AXES.iter().position(|&a| a == i);
            l[i] = match (fd301, on_fd301) {
                (true, None) => 0.0,
                (true, Some(j)) => non_negative(src, names::fd301::limit::AXES[j])?,
                (false, _) => non_negative(src, platform_limit)?,
            };
        }
        let f = |i: usize| (l[i] / REFERENCE_LIMITS[i]).min(1.0);
        Ok(EnvelopeFit {
            translation: [f(0), f(1), f(2)],
            tilt: f(3).min(f(4)),
            yaw: f(5),
        })
    }
}

impl Tunables {
    fn read(src: &dyn ParamSource) -> Result<Self, ParamError> {
        let sf_shape = Shape::read(src, classical::scaling::specific_force::SHAPE)?;
        let rate_shape = Shape::read(src, classical::scaling::angular_rate::SHAPE)?;
        let mut specific_force = [Scaling {
            gain: 1.0,
            limit: 1.0,
            shape: sf_shape,
        }; 3];
        let mut angular_rate = [Scaling {
            gain: 1.0,
            limit: 1.0,
            shape: rate_shape,
        }; 3];
        for i in 0..3 {
            specific_force[i] = Scaling::read(
                src,
                classical::scaling::specific_force::GAIN[i],
                classical::scaling::specific_force::LIMIT[i],
                sf_shape,
            )?;
            angular_rate[i] = Scaling::read(
                src,
                classical::scaling::angular_rate::GAIN[i],
                classical::scaling::angular_rate::LIMIT[i],
                rate_shape,
            )?;
        }
        Ok(Tunables {
            specific_force,
            angular_rate,
            tr_zeta: positive(src, classical::translation::ZETA)?,
            tr_omega: positive(src, classical::translation::OMEGA)?,
            tr_omega_b: positive(src, classical::translation::OMEGA_B)?,
            lp_zeta: positive(src, classical::tilt::ZETA)?,
            lp_omega: positive(src, classical::tilt::OMEGA)?,
            ro_omega: positive(src, classical::rotation::OMEGA)?,
            tilt_rate_limit: non_negative(src, names::tilt::RATE_LIMIT)?,
            fit: EnvelopeFit::read(src)?,
        })
    }
}

/// HP_TR with position and velocity states, as one 3-state block `a_I → a_IH`.
///
/// States `[x_b, q1, q2]`: `x_b` is the state of the optional front stage `s/(s + ω_b)`
/// (§2.3, `ẋ_b = −ω_b x_b + u`, output `u − ω_b x_b`), and `q1`, `q2` those of
/// [`high_pass_2`], driven by that output: `q1 = ∬ a_IH` is the position and `q2 = ∫ a_IH` the
/// velocity. The cascade is realised as one system so that ZOH stays exact for it (the front
/// stage's output is not constant over a step). Without the third-order term `x_b` is a dead
/// state (zero row and input) and the block is [`high_pass_2`] alone. Output: `a_IH`.
fn translational_high_pass(zeta: f64, omega: f64, third_order: Option<f64>) -> StateSpace<3, 1, 1> {
    let hp2 = high_pass_2(zeta, omega);
    let mut sys = StateSpace::<3, 1, 1> {
        a: SMatrix::zeros(),
        b: SMatrix::zeros(),
        c: SMatrix::zeros(),
        d: hp2.d,
    };
    sys.a.fixed_view_mut::<2, 2>(1, 1).copy_from(&hp2.a);
    sys.c.fixed_view_mut::<1, 2>(0, 1).copy_from(&hp2.c);
    match third_order {
        None => sys.b.fixed_view_mut::<2, 1>(1, 0).copy_from(&hp2.b),
        Some(omega_b) => {
            // Series connection hp1 → hp2: ẋ_b = a1 x_b + b1 u, q̇ = a2 q + b2 (c1 x_b + d1 u),
            // y = c2 q + d2 (c1 x_b + d1 u).
            let hp1 = high_pass_1(omega_b);
            sys.a[(0, 0)] = hp1.a[(0, 0)];
            sys.b[(0, 0)] = hp1.b[(0, 0)];
            sys.a
                .fixed_view_mut::<2, 1>(1, 0)
                .copy_from(&(hp2.b * hp1.c));
            sys.b
                .fixed_view_mut::<2, 1>(1, 0)
                .copy_from(&(hp2.b * hp1.d));
            sys.c[(0, 0)] = (hp2.d * hp1.c)[(0, 0)];
            sys.d = hp2.d * hp1.d;
        }
    }
    sys
}

/// `Φ X + Γ uᵀ`: advances the states X (one column per axis) of blocks that share the ZOH
/// coefficients Φ, Γ, each column as [`Discrete::step`] would with its own held input u_j.
/// Written as plain loops over the column-major storage because nalgebra's generic products
/// are about 20 times slower in the unoptimised builds the test suites run; identical in
/// release.
fn advance<const R: usize, const C: usize>(
    phi: &SMatrix<f64, R, R>,
    x: &SMatrix<f64, R, C>,
    gamma: &SMatrix<f64, R, 1>,
    u: &[f64; C],
) -> SMatrix<f64, R, C> {
    let (p, g, xs) = (&phi.data.0, &gamma.data.0[0], &x.data.0);
    let mut y = [[0.0; R]; C];
    for (j, col) in y.iter_mut().enumerate() {
        for (i, v) in col.iter_mut().enumerate() {
            *v = g[i] * u[j];
            for k in 0..R {
                *v += p[k][i] * xs[j][k];
            }
        }
    }
    SMatrix::from_data(nalgebra::ArrayStorage(y))
}

/// `M v` for 3 × 3, plain loops for the reason given at [`advance`].
fn mat_vec(m: &Matrix3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    let (c, x) = (&m.data.0, &v.data.0[0]);
    Vector3::new(
        c[0][0] * x[0] + c[1][0] * x[1] + c[2][0] * x[2],
        c[0][1] * x[0] + c[1][1] * x[1] + c[2][1] * x[2],
        c[0][2] * x[0] + c[1][2] * x[1] + c[2][2] * x[2],
    )
}

/// The classical washout: coefficients and state. Plain data, `Clone` for FMU state saving.
#[derive(Clone, Debug)]
pub struct Classical {
    tun: Tunables,
    /// Fixed: the tilt law and whether HP_TR has the third-order term.
    tilt_law: TiltLaw,
    third_order: bool,
    /// Fixed: `classical.heave.tiltCoupling` — the heave channel is driven by the z
    /// component of L_IS(β_S) f_AS + g_I, which the tilt alone moves ([P]); false: by the
    /// body's vertical specific force motion part f_AS,z + g only.
    heave_tilt_coupling: bool,
    /// Continuous designs.
    hp_tr: StateSpace<3, 1, 1>,
    lp: StateSpace<2, 1, 1>,
    hp_ro: StateSpace<1, 1, 1>,
    /// Their ZOH discretisations for the current step (all for the same `h`).
    hp_tr_d: Discrete<3, 1, 1>,
    lp_d: Discrete<2, 1, 1>,
    hp_ro_d: Discrete<1, 1, 1>,
    /// HP_TR states, one column per inertial axis x, y, z: rows `[x_b, position, velocity]`.
    tr: SMatrix<f64, 3, 3>,
    /// LP states, one column each for f_x and f_y.
    lp_state: SMatrix<f64, 2, 2>,
    /// HP_RO states per Euler angle: β_SH (φ, θ, ψ), rad.
    ro: Vector3<f64>,
    /// Rate-limited tilt (φ_SL, θ_SL), rad.
    tilt: Vector2<f64>,
    /// The last demand; its attitude is the β_S fed back into L_IS and T_S.
    demand: PlatformDemand,
}

impl Classical {
    /// Reads and checks the parameters (`classical.*`, `tilt.rateLimit`), designs the filters.
    /// The state starts at rest: zero position, velocity and attitude.
    pub fn new(src: &dyn ParamSource) -> Result<Self, ParamError> {
        let tun = Tunables::read(src)?;
        let tilt_law = TiltLaw::read(src)?;
        let third_order = src.boolean(classical::translation::THIRD_ORDER);
        let heave_tilt_coupling = src.boolean(classical::heave::TILT_COUPLING);
        let (hp_tr, lp, hp_ro) = Self::design(&tun, third_order);
        Ok(Classical {
            tun,
            tilt_law,
            third_order,
            heave_tilt_coupling,
            hp_tr,
            lp,
            hp_ro,
            hp_tr_d: hp_tr.discretize(INITIAL_DT),
            lp_d: lp.discretize(INITIAL_DT),
            hp_ro_d: hp_ro.discretize(INITIAL_DT),
            tr: SMatrix::zeros(),
            lp_state: SMatrix::zeros(),
            ro: Vector3::zeros(),
            tilt: Vector2::zeros(),
            demand: PlatformDemand::default(),
        })
    }

    /// Applies changed tunable parameters, keeping the state (filter states, tilt, attitude).
    /// The fixed parameters (`classical.tilt.law`, `classical.translation.thirdOrder`) are
    /// not re-read. On error nothing changes.
    pub fn retune(&mut self, src: &dyn ParamSource) -> Result<(), ParamError> {
        let tun = Tunables::read(src)?;
        if tun != self.tun {
            self.tun = tun;
            (self.hp_tr, self.lp, self.hp_ro) = Self::design(&tun, self.third_order);
            self.discretise(self.hp_tr_d.h);
        }
        Ok(())
    }

    /// One internal step of `dt` s with the input held: returns the demand at the end of the
    /// step. A `dt` that is not finite and positive leaves the state alone and returns the
    /// last demand.
    pub fn step(&mut self, input: &VehicleMotion, dt: f64) -> PlatformDemand {
        if !(dt > 0.0 && dt.is_finite()) {
            return self.demand;
        }
        if dt != self.hp_tr_d.h {
            self.discretise(dt);
        }
        let beta = self.demand.attitude; // β_S of the previous step
        let t = &self.tun;

        // 1. Scale and limit (§2.5): the specific force about the level-at-rest trim.
        let motion = input.specific_force - TRIM;
        let f_as = TRIM + Vector3::from_fn(|i, _| t.specific_force[i].apply(motion[i]));
        let fit = [t.fit.tilt, t.fit.tilt, t.fit.yaw];
        let w_as =
            Vector3::from_fn(|i, _| fit[i] * t.angular_rate[i].apply(input.angular_velocity[i]));

        // 2. Translational channel: a_I = L_IS(β_S) f_AS + g_I (inertial, m/s²), then HP_TR;
        //    position and velocity are the filter states q1, q2.
        //    The three axes share the coefficients: `X ← Φ X + Γ a_Iᵀ` advances every column
        //    as `Discrete::step` would.
        let mut a_i = mat_vec(&body_to_inertial(beta), &f_as) + GRAVITY_INERTIAL;
        if !self.heave_tilt_coupling {
            // Heave from the vertical motion part alone: the tilt does not drive it.
            a_i.z = f_as.z + GRAVITY_INERTIAL.z;
        }
        let a_i = a_i.component_mul(&Vector3::from(t.fit.translation));
        self.tr = advance(
            &self.hp_tr_d.phi,
            &self.tr,
            &self.hp_tr_d.gamma,
            &[a_i.x, a_i.y, a_i.z],
        );
        let position = Vector3::new(self.tr[(1, 0)], self.tr[(1, 1)], self.tr[(1, 2)]);
        let velocity = Vector3::new(self.tr[(2, 0)], self.tr[(2, 1)], self.tr[(2, 2)]);

        // 3. Tilt coordination: LP on f_AS x, y (body, m/s²), tilt law, rate limit (rad/s).
        let lp = &self.lp_d;
        self.lp_state = advance(&lp.phi, &self.lp_state, &lp.gamma, &[f_as.x, f_as.y]);
        let f_al = |j: usize| lp.c[0] * self.lp_state[(0, j)] + lp.c[1] * self.lp_state[(1, j)]; // D = 0
        let (phi_c, theta_c) = self.tilt_law.tilt(f_al(0), f_al(1));
        let (phi_c, theta_c) = (t.fit.tilt * phi_c, t.fit.tilt * theta_c);
        let max_step = t.tilt_rate_limit * dt;
        let increment = Vector2::new(
            (phi_c - self.tilt.x).clamp(-max_step, max_step),
            (theta_c - self.tilt.y).clamp(-max_step, max_step),
        );
        self.tilt += increment;
        let tilt_rate = increment / dt;

        // 4. Rotational channel: β̇_A = T_S(β_S) ω_AS (Euler rates, rad/s), HP_RO; the HP1
        //    state is β_SH = ∫ β̇_SH.
        //    One-state blocks with shared scalar coefficients, advanced for the three angles.
        let beta_dot_a = mat_vec(&body_rates_to_euler_rates(beta), &w_as);
        let ro = &self.hp_ro_d;
        self.ro = self.ro * ro.phi[0] + beta_dot_a * ro.gamma[0];
        let rate_h = self.ro * ro.c[0] + beta_dot_a * ro.d[0];
        let beta_h = self.ro;

        // 5. β_S = β_SL + β_SH ([P] Eq. 6); yaw has no tilt.
        self.demand = PlatformDemand {
            position,
            velocity,
            attitude: beta_h + Vector3::new(self.tilt.x, self.tilt.y, 0.0),
            attitude_rate: rate_h + Vector3::new(tilt_rate.x, tilt_rate.y, 0.0),
        };
        self.demand
    }

    /// Anti-windup ([`crate::pipeline`]): re-bases the state on the motion the output
    /// stage commanded, on the axes of `axes` (surge, sway, heave, roll, pitch, yaw), so the
    /// filters continue from what the platform does, not from a demand it could not follow.
    /// Translations: the HP_TR position and velocity states become the commanded ones. Roll
    /// and pitch: the rate-limited tilt β_SL takes the difference (the sustained part, which
    /// is what would wind up); yaw: the HP_RO state β_SH. The β_S fed back into L_IS and T_S
    /// is the commanded attitude.
    pub fn rebase(&mut self, to: &PlatformMotion, axes: [bool; 6], _dt: f64) {
        for i in 0..3 {
            if axes[i] {
                self.tr[(1, i)] = to.position[i];
                self.tr[(2, i)] = to.velocity[i];
                self.demand.position[i] = to.position[i];
                self.demand.velocity[i] = to.velocity[i];
            }
            if axes[3 + i] {
                let d = to.attitude[i] - self.demand.attitude[i];
                if i < 2 {
                    self.tilt[i] += d;
                } else {
                    self.ro[2] += d;
                }
                self.demand.attitude[i] = to.attitude[i];
                self.demand.attitude_rate[i] = to.attitude_rate[i];
            }
        }
    }

    /// The demand of the last step (all zero before the first): what the outputs show at a
    /// communication point, and the β_S the next step feeds back.
    pub fn demand(&self) -> &PlatformDemand {
        &self.demand
    }

    /// The continuous HP_TR, LP and HP_RO for these parameters.
    fn design(
        t: &Tunables,
        third_order: bool,
    ) -> (
        StateSpace<3, 1, 1>,
        StateSpace<2, 1, 1>,
        StateSpace<1, 1, 1>,
    ) {
        (
            translational_high_pass(t.tr_zeta, t.tr_omega, third_order.then_some(t.tr_omega_b)),
            low_pass_2(t.lp_zeta, t.lp_omega),
            high_pass_1(t.ro_omega),
        )
    }

    /// Exact ZOH coefficients of every LTI block for the step `h`.
    fn discretise(&mut self, h: f64) {
        self.hp_tr_d = self.hp_tr.discretize(h);
        self.lp_d = self.lp.discretize(h);
        self.hp_ro_d = self.hp_ro.discretize(h);
    }
}

/// The shape of every algorithm ([`super::Washout`]): the inherent methods above.
impl super::Washout for Classical {
    fn retune(&mut self, src: &dyn ParamSource) -> Result<(), ParamError> {
        Classical::retune(self, src)
    }
    fn step(&mut self, vehicle: &VehicleMotion, ctx: &super::StepContext) -> PlatformDemand {
        Classical::step(self, vehicle, ctx.dt)
    }
    fn rebase(&mut self, c: &super::Commanded) {
        Classical::rebase(self, c.motion, c.axes, c.dt)
    }
}

/// FMU-state serialisation: the dynamic state of the block (see `crate::state_visit`).
mod state_visit {
    use super::Classical;
    use crate::state_visit::{StateVisitor, VisitState};

    /// The dynamic state: the filter states, the rate-limited tilt and the last demand (the
    /// coefficients and their discretisation follow from the parameters and the step).
    impl VisitState for Classical {
        fn visit_state(&mut self, v: &mut dyn StateVisitor) {
            // Every field named: a new one does not compile until it is visited or skipped.
            let Classical {
                tun: _,
                tilt_law: _,
                third_order: _,
                heave_tilt_coupling: _,
                hp_tr: _,
                lp: _,
                hp_ro: _,
                hp_tr_d: _,
                lp_d: _,
                hp_ro_d: _,
                tr,
                lp_state,
                ro,
                tilt,
                demand,
            } = self;
            tr.visit_state(v);
            lp_state.visit_state(v);
            ro.visit_state(v);
            tilt.visit_state(v);
            demand.visit_state(v);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::{self, Defaults, at_rest, input};

    const DEG: f64 = std::f64::consts::PI / 180.0;

    /// The Table 5 configuration of docs/interface.md: defaults with the tilt-rate limit opened
    /// and the heave driven by the tilted specific force, as in [P].
    fn open() -> Defaults {
        paper().with("tilt.rateLimit", 100.0)
    }

    /// [P]'s classical washout (Table 3, docs/algorithms.md §9.1), which the defaults replaced
    /// by values tuned for the default envelope: unit gains, no scaling limit, ζ = 0.75 and
    /// ω = 1 rad/s, no third-order term, no envelope fit, heave driven by the tilted specific
    /// force (the same as `PAPER` of tools/scenarios.py).
    fn paper() -> Defaults {
        Defaults::paper()
    }

    /// Runs `n` steps of `dt` with a held input, returning the demand after each step.
    fn run_held(alg: &mut Classical, u: &VehicleMotion, dt: f64, n: usize) -> Vec<PlatformDemand> {
        (0..n).map(|_| alg.step(u, dt)).collect()
    }

    /// Scenario `step4` (docs/interface.md): f_x = 4 m/s² on [1 s, 21 s), level at rest otherwise,
    /// 40 s. The input of a step is the one at its midpoint; returns the demand at the end of
    /// each step (time (k + 1)·dt).
    fn step4(src: &Defaults, dt: f64) -> Vec<PlatformDemand> {
        let mut alg = Classical::new(src).unwrap();
        let n = (40.0 / dt).round() as usize;
        (0..n)
            .map(|k| alg.step(&test_support::step4((k as f64 + 0.5) * dt), dt))
            .collect()
    }

    fn max_of(run: &[PlatformDemand], f: impl Fn(&PlatformDemand) -> f64) -> f64 {
        run.iter().map(f).fold(f64::NEG_INFINITY, f64::max)
    }

    fn min_of(run: &[PlatformDemand], f: impl Fn(&PlatformDemand) -> f64) -> f64 {
        run.iter().map(f).fold(f64::INFINITY, f64::min)
    }

    /// Unit-step response of ω²/(s² + 2ζωs + ω²), ζ < 1, and its derivative.
    fn second_order_step(zeta: f64, omega: f64, t: f64) -> (f64, f64) {
        let wd = omega * (1.0 - zeta * zeta).sqrt();
        let e = math::exp(-zeta * omega * t);
        let y = 1.0 - e * (math::cos(wd * t) + zeta * omega / wd * math::sin(wd * t));
        let dy = e * omega * omega / wd * math::sin(wd * t);
        (y, dy)
    }

    #[test]
    fn batched_update_equals_discrete_step() {
        let d = translational_high_pass(0.7, 1.3, Some(0.25)).discretize(3e-3);
        let x = SMatrix::<f64, 3, 2>::new(0.1, -0.4, 0.2, 1.0, 0.3, -2.0);
        let u = [1.5, -0.7];
        let y = advance(&d.phi, &x, &d.gamma, &u);
        for (j, uj) in u.iter().enumerate() {
            let mut xj = x.column(j).into_owned();
            d.step(&mut xj, &nalgebra::Vector1::new(*uj));
            assert!((y.column(j) - xj).norm() < 1e-15);
        }
        let m = body_to_inertial(Vector3::new(0.3, -0.2, 1.0));
        let v = Vector3::new(1.0, -2.0, 0.5);
        assert!((mat_vec(&m, &v) - m * v).norm() < 1e-15);
    }

    #[test]
    fn translational_high_pass_matches_analytic() {
        // Heave channel, no tilt or rotation: a_I,z = Δ exactly, so the position is
        // Δ/(s(s² + 2ζωs + ω²)) = Δ/ω² · step response, the velocity its derivative.
        for &(zeta, omega) in &[(0.75, 1.0), (0.5, 2.0)] {
            let src = open()
                .with("classical.translation.zeta", zeta)
                .with("classical.translation.omega", omega);
            let mut alg = Classical::new(&src).unwrap();
            let delta = -1.5; // upward specific force increment = upward (−z) acceleration
            let dt = 1e-3;
            let run = run_held(
                &mut alg,
                &input([0.0, 0.0, -GRAVITY + delta], [0.0; 3]),
                dt,
                8000,
            );
            for k in (99..8000).step_by(700) {
                let t = (k + 1) as f64 * dt;
                let (y, dy) = second_order_step(zeta, omega, t);
                let d = &run[k];
                assert!(
                    (d.position.z - delta / (omega * omega) * y).abs() < 1e-10,
                    "p at t={t}"
                );
                assert!(
                    (d.velocity.z - delta / (omega * omega) * dy).abs() < 1e-10,
                    "v at t={t}"
                );
                assert_eq!(d.position.xy(), nalgebra::Vector2::zeros());
                assert_eq!(d.attitude, Vector3::zeros());
            }
        }
    }

    #[test]
    fn third_order_high_pass_matches_analytic() {
        // p = Δ/((s + ω_b)(s² + 2ζωs + ω²)) = A/(s + ω_b) + (B s + C)/(s² + 2ζωs + ω²).
        let (zeta, omega, wb, delta) = (0.75, 1.0, 0.3, 2.0);
        let src = open()
            .with("classical.translation.thirdOrder", 1.0)
            .with("classical.translation.omegaB", wb);
        let mut alg = Classical::new(&src).unwrap();
        let dt = 2e-3;
        let run = run_held(
            &mut alg,
            &input([0.0, 0.0, -GRAVITY + delta], [0.0; 3]),
            dt,
            10000,
        );
        let a = 1.0 / (wb * wb - 2.0 * zeta * omega * wb + omega * omega);
        let b = -a;
        let c = (1.0 - a * omega * omega) / wb;
        let wd = omega * (1.0 - zeta * zeta).sqrt();
        for k in (49..10000).step_by(900) {
            let t = (k + 1) as f64 * dt;
            let e = math::exp(-zeta * omega * t);
            let p = a * math::exp(-wb * t)
                + b * e * math::cos(wd * t)
                + (c - b * zeta * omega) / wd * e * math::sin(wd * t);
            assert!(
                (run[k].position.z - delta * p).abs() < 1e-10,
                "t={t}: {} vs {}",
                run[k].position.z,
                delta * p
            );
        }
    }

    #[test]
    fn tilt_low_pass_and_laws_match_analytic() {
        // f_x step Δ: f_AL = Δ·(LP step response); θ = law(f_AL); the rate limit does not
        // engage (100 rad/s). The reported rate is the mean over the step.
        let (zeta, omega, delta, dt) = (0.6, 2.0, 4.0, 1e-3);
        type Law = fn(f64) -> f64;
        let laws: [(f64, Law); 3] = [
            (1.0, |f| f / GRAVITY),
            (2.0, |f| math::asin(f / GRAVITY)),
            (3.0, |f| math::atan(f / GRAVITY)),
        ];
        for (law, theta_of) in laws {
            let src = open()
                .with("classical.tilt.zeta", zeta)
                .with("classical.tilt.omega", omega)
                .with("classical.tilt.law", law);
            let mut alg = Classical::new(&src).unwrap();
            let run = run_held(&mut alg, &input([delta, 0.0, -GRAVITY], [0.0; 3]), dt, 6000);
            for k in (9..6000).step_by(500) {
                let t = (k + 1) as f64 * dt;
                let (y, _) = second_order_step(zeta, omega, t);
                let want = theta_of(delta * y);
                assert!((run[k].attitude.y - want).abs() < 1e-12, "law {law} t={t}");
                let prev = theta_of(delta * second_order_step(zeta, omega, t - dt).0);
                assert!(
                    (run[k].attitude_rate.y - (want - prev) / dt).abs() < 1e-8,
                    "law {law} rate t={t}"
                );
                assert_eq!(run[k].attitude.x, 0.0);
            }
        }
    }

    #[test]
    fn rotational_high_pass_matches_analytic() {
        // A body-rate step about one axis from level: T_S = I along that axis for as long as
        // the other angles stay 0, so β_SH = r(1 − e^{−ωt})/ω and β̇_SH = r e^{−ωt}.
        for &omega in &[1.0, 2.5] {
            for axis in 0..3 {
                let src = open().with("classical.rotation.omega", omega);
                let mut alg = Classical::new(&src).unwrap();
                let mut w = [0.0; 3];
                w[axis] = 0.2;
                let dt = 1e-3;
                let run = run_held(&mut alg, &input([0.0, 0.0, -GRAVITY], w), dt, 5000);
                for k in (0..5000).step_by(450) {
                    let t = (k + 1) as f64 * dt;
                    let want = 0.2 * (1.0 - math::exp(-omega * t)) / omega;
                    let d = &run[k];
                    assert!((d.attitude[axis] - want).abs() < 1e-12, "axis {axis} t={t}");
                    assert!((d.attitude_rate[axis] - 0.2 * math::exp(-omega * t)).abs() < 1e-12);
                    for j in (0..3).filter(|&j| j != axis) {
                        assert!(d.attitude[j].abs() < 1e-15, "axis {axis} leaks into {j}");
                    }
                }
            }
        }
    }

    /// The classical row of docs/algorithms.md §9.0 on step4: surge ±2.10 m ± 5 %, heave min
    /// −0.81 ± 0.05 m, pitch max 24.4° ± 1°.
    #[test]
    fn reproduces_table_5() {
        let run = step4(&open(), 1e-3);
        let surge_max = max_of(&run, |d| d.position.x);
        let surge_min = min_of(&run, |d| d.position.x);
        let heave_min = min_of(&run, |d| d.position.z);
        let pitch_max = max_of(&run, |d| d.attitude.y) / DEG;
        println!(
            "classical step4: surge +{surge_max:.3}/{surge_min:.3} m, heave min {heave_min:.3} m, pitch max {pitch_max:.2} deg"
        );
        assert!(
            (surge_max - 2.10).abs() <= 0.05 * 2.10,
            "surge max {surge_max}"
        );
        assert!(
            (-surge_min - 2.10).abs() <= 0.05 * 2.10,
            "surge min {surge_min}"
        );
        assert!((heave_min + 0.81).abs() <= 0.05, "heave min {heave_min}");
        assert!((pitch_max - 24.4).abs() <= 1.0, "pitch max {pitch_max}");
        // A pure longitudinal input moves nothing laterally.
        assert!(
            run.iter()
                .all(|d| d.position.y == 0.0 && d.attitude.x == 0.0 && d.attitude.z == 0.0)
        );
    }

    #[test]
    fn default_tilt_rate_limit_holds() {
        // Default tilt.rateLimit = 3 °/s: the unlimited tilt rate peaks at ≈ 10 °/s (§9.1),
        // so the limit must engage and never be exceeded.
        let limit = 3.0 * DEG;
        let run = step4(&paper(), 1e-3);
        let peak = max_of(&run, |d| {
            d.attitude_rate.x.abs().max(d.attitude_rate.y.abs())
        });
        println!("3 deg/s limit: peak tilt rate {:.6} deg/s", peak / DEG);
        assert!(
            peak <= limit * (1.0 + 1e-9),
            "tilt rate {} deg/s",
            peak / DEG
        );
        assert!(peak >= limit * (1.0 - 1e-9), "the limit never engaged");
        // §9.1, bold row plus 3 °/s: surge +3.01/−2.98 m, heave −0.79 m, pitch 23.4°.
        let surge_max = max_of(&run, |d| d.position.x);
        let surge_min = min_of(&run, |d| d.position.x);
        let heave_min = min_of(&run, |d| d.position.z);
        let pitch_max = max_of(&run, |d| d.attitude.y) / DEG;
        println!(
            "3 deg/s limit: surge +{surge_max:.3}/{surge_min:.3} m, heave min {heave_min:.3} m, pitch max {pitch_max:.2} deg"
        );
        assert!(
            (surge_max - 3.01).abs() <= 0.05 * 3.01,
            "surge max {surge_max}"
        );
        assert!(
            (surge_min + 2.98).abs() <= 0.05 * 2.98,
            "surge min {surge_min}"
        );
        assert!((heave_min + 0.79).abs() <= 0.05, "heave min {heave_min}");
        assert!((pitch_max - 23.4).abs() <= 1.0, "pitch max {pitch_max}");
    }

    #[test]
    fn signs_forward_pitches_up_rightward_rolls_left() {
        for law in [1.0, 2.0, 3.0] {
            let src = open().with("classical.tilt.law", law);
            // Forward specific force: the platform first moves forward, then tilts nose up.
            let mut alg = Classical::new(&src).unwrap();
            let run = run_held(&mut alg, &input([2.0, 0.0, -GRAVITY], [0.0; 3]), 1e-3, 5000);
            assert!(
                run[499].position.x > 0.0 && run[499].velocity.x > 0.0,
                "law {law}"
            );
            assert!(
                run[4999].attitude.y > 0.0,
                "law {law}: forward force must pitch nose up"
            );
            assert_eq!(run[4999].attitude.x, 0.0);
            // Rightward specific force: moves right (+y), rolls left wing down (φ < 0).
            let mut alg = Classical::new(&src).unwrap();
            let run = run_held(&mut alg, &input([0.0, 2.0, -GRAVITY], [0.0; 3]), 1e-3, 5000);
            assert!(
                run[499].position.y > 0.0 && run[499].velocity.y > 0.0,
                "law {law}"
            );
            assert!(
                run[4999].attitude.x < 0.0,
                "law {law}: rightward force must roll left wing down"
            );
            assert_eq!(run[4999].attitude.y, 0.0);
        }
        // An upward specific force increment (f_z more negative) lifts the platform (−z).
        let mut alg = Classical::new(&open()).unwrap();
        let run = run_held(
            &mut alg,
            &input([0.0, 0.0, -GRAVITY - 1.0], [0.0; 3]),
            1e-3,
            500,
        );
        assert!(run[499].position.z < 0.0);
    }

    #[test]
    fn level_at_rest_gives_zero_demand() {
        // Also with scale factors ≠ 1 and cubic shapes: the −g trim is never scaled.
        let scaled = open()
            .with("classical.scaling.specificForce.z.gain", 0.5)
            .with("classical.scaling.specificForce.x.gain", 0.3)
            .with("classical.scaling.specificForce.shape", 2.0)
            .with("classical.scaling.specificForce.z.limit", 2.0);
        for src in [Defaults::new(), open(), scaled] {
            let mut alg = Classical::new(&src).unwrap();
            for d in run_held(&mut alg, &at_rest(), 1e-3, 10000) {
                assert_eq!(d, PlatformDemand::default());
            }
        }
    }

    #[test]
    fn one_and_five_ms_agree_within_one_percent() {
        for src in [open(), Defaults::new()] {
            let fine = step4(&src, 1e-3);
            let coarse = step4(&src, 5e-3);
            type Channel = fn(&PlatformDemand) -> f64;
            let channels: [(&str, Channel); 3] = [
                ("surge", |d| d.position.x),
                ("heave", |d| d.position.z),
                ("pitch", |d| d.attitude.y),
            ];
            for (name, f) in channels {
                let peak = max_of(&fine, |d| f(d).abs());
                // Step k of 5 ms ends at the same time as step 5k + 4 of 1 ms.
                let diff = coarse
                    .iter()
                    .enumerate()
                    .map(|(k, d)| (f(d) - f(&fine[5 * k + 4])).abs())
                    .fold(0.0, f64::max);
                println!(
                    "{name}: 1 ms vs 5 ms max difference {:.4} % of the peak",
                    100.0 * diff / peak
                );
                assert!(diff <= 0.01 * peak, "{name}: {diff} vs peak {peak}");
            }
        }
    }

    /// Without the coupling (the default) the tilt does not drive heave: with [P]'s other
    /// parameters a sustained 4 m/s² tilts the platform as with the coupling, but heave stays
    /// at neutral (with it: −0.79 m, Table 5).
    #[test]
    fn the_tilt_does_not_drive_heave_by_default() {
        let hold = input([4.0, 0.0, -GRAVITY], [0.0; 3]);
        let decoupled = open().with("classical.heave.tiltCoupling", 0.0);
        let mut c = Classical::new(&decoupled).unwrap();
        let r = run_held(&mut c, &hold, 1e-3, 20_000);
        let heave = max_of(&r, |d| d.position.z.abs());
        assert!(heave < 1e-9, "heave {heave}");
        assert!((r.last().unwrap().attitude.y - 4.0 / GRAVITY).abs() < 1e-3);
        let mut coupled = Classical::new(&open()).unwrap();
        let r = run_held(&mut coupled, &hold, 1e-3, 20_000);
        assert!(max_of(&r, |d| d.position.z.abs()) > 0.5);
    }

    #[test]
    fn third_order_returns_surge_to_neutral() {
        // A sustained forward force: with HP_TR alone the tilt mismatch and the tilt-induced
        // heave leave steady offsets (a_ss/ω²); the third-order term removes them.
        let hold = input([4.0, 0.0, -GRAVITY], [0.0; 3]);
        let mut second = Classical::new(&open()).unwrap();
        let mut third =
            Classical::new(&open().with("classical.translation.thirdOrder", 1.0)).unwrap();
        let r2 = run_held(&mut second, &hold, 5e-3, 24000);
        let r3 = run_held(&mut third, &hold, 5e-3, 24000);
        let (end2, end3) = (r2.last().unwrap(), r3.last().unwrap());
        let peak3 = max_of(&r3, |d| d.position.x.abs());
        println!(
            "sustained 4 m/s2 at 120 s: 2nd order surge {:.3} heave {:.3}; 3rd order surge {:.2e} heave {:.2e}, peak {peak3:.3}",
            end2.position.x, end2.position.z, end3.position.x, end3.position.z
        );
        assert!(
            end2.position.z < -0.5,
            "2nd order keeps the tilt-induced heave offset"
        );
        assert!(end3.position.x.abs() < 1e-3 * peak3 && end3.position.z.abs() < 1e-3);
        assert!(end3.velocity.norm() < 1e-4);
        // The tilt still holds the sustained force.
        assert!((end3.attitude.y - 4.0 / GRAVITY).abs() < 1e-6);
    }

    #[test]
    fn scale_factor_halves_the_surge_cue() {
        // A small input (θ ≈ 0.02 rad), where the cue is linear in K to ≈ 0.1 %.
        let u = input([0.2, 0.0, -GRAVITY], [0.0; 3]);
        let peak = |k: f64| {
            let mut alg =
                Classical::new(&open().with("classical.scaling.specificForce.x.gain", k)).unwrap();
            let run = run_held(&mut alg, &u, 1e-3, 10000);
            (
                max_of(&run, |d| d.position.x),
                max_of(&run, |d| d.attitude.y),
            )
        };
        let (s1, p1) = peak(1.0);
        let (s05, p05) = peak(0.5);
        println!(
            "K = 1: surge {s1:.5} m; K = 0.5: surge {s05:.5} m (ratio {:.4})",
            s05 / s1
        );
        assert!((s05 / s1 - 0.5).abs() < 0.005);
        assert!((p05 / p1 - 0.5).abs() < 0.005);
        // The heave channel is linear: exactly half.
        let z = input([0.0, 0.0, -GRAVITY - 2.0], [0.0; 3]);
        let mut a = Classical::new(&open()).unwrap();
        let mut b =
            Classical::new(&open().with("classical.scaling.specificForce.z.gain", 0.5)).unwrap();
        for _ in 0..3000 {
            let (da, db) = (a.step(&z, 1e-3), b.step(&z, 1e-3));
            assert!((db.position.z - 0.5 * da.position.z).abs() < 1e-12);
        }
    }

    #[test]
    fn scaling_shapes() {
        let lin = Scaling {
            gain: 0.5,
            limit: 2.0,
            shape: Shape::Linear,
        };
        assert_eq!(lin.apply(3.0), 1.5);
        assert_eq!(lin.apply(-10.0), -2.0);
        let cub = Scaling {
            gain: 0.8,
            limit: 2.0,
            shape: Shape::Cubic,
        };
        let u_max = 1.5 * 2.0 / 0.8;
        let h = 1e-6;
        // Slope K at 0, y(u_max) = limit with zero slope, odd, monotone, saturated beyond.
        assert!(((cub.apply(h) - cub.apply(-h)) / (2.0 * h) - 0.8).abs() < 1e-9);
        assert!((cub.apply(u_max) - 2.0).abs() < 1e-12);
        assert!((cub.apply(u_max - h) - 2.0).abs() < 1e-9);
        assert!(((cub.apply(u_max) - cub.apply(u_max - h)) / h).abs() < 1e-5);
        assert_eq!(cub.apply(-1.3), -cub.apply(1.3));
        assert_eq!(cub.apply(50.0), 2.0);
        let mut last = -f64::INFINITY;
        for i in -100..=100 {
            let y = cub.apply(f64::from(i) * 0.05);
            assert!(y >= last && y.abs() <= 2.0);
            last = y;
        }
        assert_eq!(
            Scaling {
                gain: 0.0,
                limit: 1.0,
                shape: Shape::Cubic
            }
            .apply(5.0),
            0.0
        );
        // Through the algorithm: a limited heave input Δ = −4 with limit 2 behaves as Δ = −2.
        for shape in [1.0, 2.0] {
            let src = open()
                .with("classical.scaling.specificForce.z.limit", 2.0)
                .with("classical.scaling.specificForce.shape", shape);
            let mut alg = Classical::new(&src).unwrap();
            let run = run_held(
                &mut alg,
                &input([0.0, 0.0, -GRAVITY - 4.0], [0.0; 3]),
                1e-3,
                3000,
            );
            let want = -2.0 * second_order_step(0.75, 1.0, 3.0).0;
            assert!((run[2999].position.z - want).abs() < 1e-10, "shape {shape}");
        }
    }

    #[test]
    fn angular_rate_scaling_applies() {
        let src = open()
            .with("classical.scaling.angularRate.yaw.gain", 0.5)
            .with("classical.scaling.angularRate.roll.limit", 0.05);
        let mut alg = Classical::new(&src).unwrap();
        let run = run_held(
            &mut alg,
            &input([0.0, 0.0, -GRAVITY], [0.0, 0.0, 0.2]),
            1e-3,
            1000,
        );
        assert!((run[999].attitude.z - 0.1 * (1.0 - math::exp(-1.0f64))).abs() < 1e-12);
        let mut alg = Classical::new(&src).unwrap();
        let run = run_held(
            &mut alg,
            &input([0.0, 0.0, -GRAVITY], [0.2, 0.0, 0.0]),
            1e-3,
            1000,
        );
        assert!((run[999].attitude.x - 0.05 * (1.0 - math::exp(-1.0f64))).abs() < 1e-12);
    }

    #[test]
    fn retune_keeps_state() {
        let u = input([4.0, 1.0, -GRAVITY], [0.0; 3]);
        let dt = 1e-3;
        let mut reference = Classical::new(&open()).unwrap();
        let mut retuned = Classical::new(&open()).unwrap();
        let a = run_held(&mut reference, &u, dt, 3000);
        run_held(&mut retuned, &u, dt, 1500);
        // Same parameters: retune is a no-op, the trajectory continues bit for bit.
        retuned.retune(&open()).unwrap();
        let b = run_held(&mut retuned, &u, dt, 1500);
        assert_eq!(a[1500..], b[..]);
        // Changed tunables: the state is kept, so position and attitude continue from where
        // they were (a reset would jump to ≈ 0), and the new values act at once.
        let before = *b.last().unwrap();
        let limit = 1e-3;
        let changed = || {
            open()
                .with("classical.translation.omega", 2.0)
                .with("tilt.rateLimit", limit)
        };
        retuned.retune(&changed()).unwrap();
        let after = retuned.step(&u, dt);
        let unchanged = reference.step(&u, dt);
        assert!(before.position.norm() > 0.1 && before.attitude.norm() > 0.1);
        assert!(
            (after.position - before.position).norm() < 2.0 * dt * before.velocity.norm() + 1e-6
        );
        assert!((after.attitude - before.attitude).norm() <= 2.0 * limit * dt);
        assert!(after.position != unchanged.position && after.attitude != unchanged.attitude);
        for d in run_held(&mut retuned, &u, dt, 1000) {
            assert!(d.attitude_rate.x.abs().max(d.attitude_rate.y.abs()) <= limit * (1.0 + 1e-9));
        }
        // Invalid values are refused with the parameter's name, and nothing changes.
        let snapshot = format!("{retuned:?}");
        let err = retuned
            .retune(&changed().with("classical.tilt.omega", 0.0))
            .unwrap_err();
        assert_eq!(err.name, "classical.tilt.omega");
        assert_eq!(format!("{retuned:?}"), snapshot);
    }

    #[test]
    fn bad_parameters_are_named() {
        let cases = [
            ("classical.translation.omega", 0.0),
            ("classical.translation.zeta", -1.0),
            ("classical.tilt.law", 4.0),
            ("classical.scaling.specificForce.shape", 3.0),
            ("classical.scaling.angularRate.pitch.limit", 0.0),
            ("classical.scaling.specificForce.y.gain", -0.1),
            ("tilt.rateLimit", f64::NAN),
        ];
        for (name, v) in cases {
            let err = Classical::new(&Defaults::new().with(name, v)).unwrap_err();
            assert_eq!(err.name, name);
        }
    }

    #[test]
    fn odd_steps_do_not_panic() {
        let mut alg = Classical::new(&open()).unwrap();
        let u = input([4.0, 0.0, -GRAVITY], [0.0; 3]);
        let d = alg.step(&u, 1e-3);
        assert_eq!(*alg.demand(), d);
        assert_eq!(alg.step(&u, 0.0), d);
        assert_eq!(alg.step(&u, f64::NAN), d);
        assert_eq!(alg.step(&u, -1.0), d);
        // Extreme inputs: the tilt laws stay within their ranges, and nothing panics.
        for law in [1.0, 2.0, 3.0] {
            let mut alg = Classical::new(&open().with("classical.tilt.law", law)).unwrap();
            let d = run_held(
                &mut alg,
                &input([200.0, -200.0, 200.0], [0.0; 3]),
                5e-3,
                400,
            );
            assert!(d.iter().all(|d| {
                d.position
                    .iter()
                    .chain(d.attitude.iter())
                    .all(|v| v.is_finite())
            }));
            assert!(
                d.iter()
                    .all(|d| d.attitude.x.abs() <= 1.571 && d.attitude.y.abs() <= 1.571)
            );
            run_held(
                &mut alg,
                &input([200.0, -200.0, 200.0], [50.0, -50.0, 50.0]),
                5e-3,
                400,
            );
            let _ = alg.step(&input([f64::NAN, f64::INFINITY, 0.0], [f64::NAN; 3]), 1e-3);
        }
    }
}
