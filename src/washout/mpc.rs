//! Model-predictive motion cueing (`algorithm = mpc`, issue 13): the
//! platform motion is planned over a horizon **with** the platform's limits as hard
//! constraints and the driver's vestibular organs in the cost, re-planned every
//! `mpc.samplePeriod`, inside `fmi2DoStep`.
//!
//! # Prediction model (per group of degrees of freedom, internal aerospace axes, SI)
//!
//! Four independent groups, each a linear model with exact zero-order-hold discretisation
//! ([`crate::filters`]) per move-blocked interval:
//!
//! | group | platform states (input) | felt specific force / angular velocity | organs |
//! |---|---|---|---|
//! | surge + pitch | x, ẋ (ẍ); θ, θ̇ (θ̈) | f_x = ẍ + g·θ, ω_y = θ̇ | otolith x, canal pitch |
//! | sway + roll | y, ẏ (ÿ); φ, φ̇ (φ̈) | f_y = ÿ − g·φ, ω_x = φ̇ | otolith y, canal roll |
//! | heave | z, ż (z̈) | f_z + g = z̈ | otolith z |
//! | yaw | ψ, ψ̇ (ψ̈) | ω_z = ψ̇ | canal yaw |
//!
//! The felt terms are the linearisation of the motion at the head
//! ([`crate::perception::simulator`]) about neutral, with the head at the motion reference
//! point: tilt coordination is the `±g·angle` coupling (a forward acceleration is cued by a
//! positive — nose-up — pitch in aerospace axes, a rightward one by a negative roll). The
//! organs are the linear otolith and semicircular-canal models of
//! [`crate::perception::vestibular`] ([P] Eqs 19–20; the canal without its 80 s adaptation,
//! [`canal_without_adaptation`]), driven by the *difference* between the
//! simulator's and the vehicle's felt signal, so their states are those of the perceived
//! error (both organs are linear).
//!
//! # Cost (per group, the mean over the horizon T_h)
//!
//! ```text
//! J = (1/T_h) ∫ [ w_pf ê_f² + w_pω ê_ω² + w_f e_f² + w_ω e_ω²            (perceived and physical errors)
//!               + w_p,t q_t² + w_v,t q̇_t² + w_p,r θ² + w_v,r θ̇²           (return to neutral;
//!                                                                    yaw: w_yaw ψ² + w_v,r ψ̇²)
//!               + w_a,t ẍ² + w_a,r θ̈² ] dt + (1/T_h) Σ_k w_j Δu_k² / τ̄_k   (effort, smoothness)
//! ```
//!
//! e = simulator − vehicle felt signal, ê its otolith/canal response (in multiples of the
//! perception threshold), sampled at the end of each block and weighted by the block's
//! length; Δu_k the change of an input from one block to the next (to the input applied
//! now for the first), τ̄_k the mean length of the two blocks: the integral of the squared
//! jerk. The physical force term `w_f` is needed: a perceived-error cost alone lets the
//! otolith's high-pass character plan wrong-way cues (issue #13).
//!
//! # Constraints, hard (per degree of freedom)
//!
//! With ℓ = `mpc.limitFraction` and the envelope in force (`platform.limit.*`, or
//! `fd301.limit.*` when `fd301.enabled`; [`crate::limits::Envelope`]): |u| ≤ ℓA on every
//! block, |q| ≤ ℓL and |q̇| ≤ ℓV at every block end, and for roll and pitch (the tilt)
//! |q| ≤ asin(F_t/g), F_t = `mpc.tilt.maxSpecificForce`, and |q̇ − ω_ref(t)| ≤
//! ℓ·`tilt.rateLimit` (the platform's rate beyond the vehicle's own roll or pitch rate, as
//! predicted by the reference, stays below the canal threshold with a margin; widened to
//! what the platform can reach from its present rate at ℓA, so it is never infeasible by
//! itself). The angle bound is what makes the false-cue targets reachable without preview:
//! a tilt the vehicle stops asking for returns at the tilt rate, so it is felt at most F_t
//! spuriously or the wrong way. And **terminal stoppability**: |q_N + c·q̇_N| ≤ ℓL with
//! c = V_ℓ/(2A_ℓ). Because the stopping distance q̇²/(2A) lies between 0 and c·|q̇| for
//! |q̇| ≤ V, the stopping point of a full-deceleration brake from the end of the plan is
//! inside the limits: the plan always ends where the platform can stop. ℓ = 0.75 keeps the
//! plan below the output stage's soft zone (0.8 L by default). **Planned stop**, at every
//! block end: |q_k + c_s·q̇_k| ≤ ℓL with c_s = ℓ·√(L/(2A_p)), L the envelope's limit and A_p
//! the stage's planning acceleration (`platform.planning.acceleration.*`): the stage brakes a
//! motion towards a limit once |q̇| > √(2A_p(L − |q|)) ([`crate::limits`]); the row's line lies
//! below that concave curve on [0, ℓL] (it does at both ends), so a plan that keeps to it
//! leaves the stage idle. Widened, like the rate rows, to what braking at ℓA from the present
//! state gives, so it is never infeasible by itself; c_s is fixed at initialisation (the
//! matrix of the rows is), a retune changes the bounds only.
//! An axis whose limits are 0 (the FD301's surge, sway, yaw) is locked: its input is 0, and
//! the planning knows it (tilt alone carries the sustained cue).
//!
//! # Horizon, move blocking, rate
//!
//! `mpc.horizon` is divided into `mpc.blocks` intervals of whole multiples of
//! `mpc.samplePeriod`, growing geometrically from one sample period (the first block is the
//! one played out until the next solve). Each group's problem is re-solved every sample
//! period; between solves the plan is played out at the internal step (exact double
//! integration of the planned accelerations, so the output stage's pass-through reproduces
//! it exactly). The groups are **staggered**: all four solve at the first step, then each
//! at its own phase of the period ([`SOLVE_PHASE`]: surge+pitch at 0, heave at ¼, sway+roll
//! at ½, yaw at ¾, rounded to whole internal steps), so that one internal step holds at
//! most one solve and the worst step costs one group's solve, not four. A plan is timed by
//! its own age, so a group's plan is played out from whenever that group solved.
//!
//! # Reference
//!
//! The cost and the tilt-rate bound compare the platform with a reference r(s) of the
//! vehicle's felt signals over the horizon (s from now; per group the components of the
//! table above: f_x and ω_y, f_y and ω_x, f_z + g, ω_z). In the QP it enters per block as
//! its block mean r_k, and at the block ends for the tilt-rate bound; the parameter vector
//! of the linear term is θ = [z; r; u_applied; p_0 … p_{N−1}] (`m_theta`: the columns of r
//! carry the block means d_k of `e^{−s/τ_r}`, those of p_k a reference over block k alone).
//!
//! - **No preview**: r(s) = r_now·e^{−s/τ_r}, τ_r = `mpc.reference.timeConstant`, so
//!   r_k = r_now·d_k (θ's p part unused: the QP is exactly that of before the preview); a
//!   large τ_r holds the present value.
//! - **With preview** ([`crate::preview::Table`], [`Mpc::step_with`]): p(t) the preview's
//!   value at simulation time t, p̄_k its mean over block k (the exact mean of the linearly
//!   interpolated rows). `r_k = p̄_k + (r_now − p(t))·d_k`: the preview, corrected by the
//!   present mismatch between the live input and the preview, the correction decaying with
//!   τ_r (θ: r replaced by r_now − p(t), p_k = p̄_k). An exact preview has no correction.
//!   The tilt-rate bound uses `ω_ref(t_k) = p(t + t_k) + (ω_now − p(t))·e^{−t_k/τ_r}` at
//!   the block ends t_k.
//! - **Past the end of the preview** (t_e, its last value p_e), the preview continues as
//!   `rest + (p_e − rest)·e^{−(t − t_e)/τ_r}` (rest: f = [0, 0, −g], ω = 0): the assumption
//!   without preview, from the last known value. Blocks straddling t_e take the exact mean
//!   of the two parts; as t_e passes through the horizon the references change
//!   continuously, and once t ≥ t_e the mpc plans without preview. Before the preview's
//!   first time its first value holds.
//! - **False-cue bands** (with preview only): at every block end the felt force of
//!   surge and pitch and of sway and roll, u_k + c_g·θ_k, stays in
//!   [min(0, f_ref) − δ_f, max(0, f_ref) + δ_f] (`mpc.preview.forceMargin`; rows of their own solver, the condensed cost
//!   unchanged; the group re-solves without them if they cannot be met), and the yaw rate in
//!   [min(0, ω_ref) − δ_ω, max(0, ω_ref) + δ_ω] (`mpc.preview.rateMargin`, widened to what
//!   the platform can reach): knowing the future, the plain cost pre-positions the platform
//!   before an onset, felt as a wrong-way cue (docs/algorithms.md §12).
//!
//! # Solver, fallback
//!
//! The condensed QP of a group (inputs of all blocks as variables; P and the constraint map
//! fixed at initialisation, the linear term and the bounds computed from the current state
//! each solve) is solved by [`super::qp::Admm`], warm-started by the previous plan shifted
//! by one sample period, with at most `mpc.solver.maxIterations` iterations. A solution is
//! taken when its primal residual is below [`ACCEPT_RESIDUAL`] (in units of the rows'
//! scales: the limits, the inputs' capped by [`SCALE_RATIO`]); otherwise the last accepted
//! plan goes on being played out (shifted), and past its end the
//! platform brakes at ℓA to rest — feasible by the terminal constraint. The output stage
//! ([`crate::limits`]) still guarantees the envelope whatever the plan.

use super::qp::{Admm, LinearMap, Outcome, Settings};
use crate::filters::{Discrete, StateSpace};
use crate::frames::GRAVITY;
use crate::limits::Envelope;
use crate::math;
use crate::motion::{PlatformDemand, PlatformMotion, VehicleMotion};
use crate::params::{ParamError, ParamSource, non_negative, positive};
use crate::perception::vestibular::{Canal, Otolith};
use crate::preview::Table;
use nalgebra::{DMatrix, SMatrix, SVector, Vector3};

/// The parameter names (modelDescription/variables/70-mpc.xml).
pub mod names {
    pub const SAMPLE_PERIOD: &str = "mpc.samplePeriod";
    pub const HORIZON: &str = "mpc.horizon";
    pub const BLOCKS: &str = "mpc.blocks";
    pub const LIMIT_FRACTION: &str = "mpc.limitFraction";
    pub const REFERENCE_TIME_CONSTANT: &str = "mpc.reference.timeConstant";
    pub const W_PERCEIVED_FORCE: &str = "mpc.weight.perceivedSpecificForce";
    pub const W_PERCEIVED_RATE: &str = "mpc.weight.perceivedAngularVelocity";
    pub const W_FORCE: &str = "mpc.weight.specificForce";
    pub const W_RATE: &str = "mpc.weight.angularVelocity";
    pub const W_POSITION: &str = "mpc.weight.position";
    pub const W_VELOCITY: &str = "mpc.weight.velocity";
    pub const W_ANGLE: &str = "mpc.weight.angle";
    pub const W_ANGLE_RATE: &str = "mpc.weight.angleRate";
    pub const W_YAW: &str = "mpc.weight.yaw";
    pub const W_ACCELERATION: &str = "mpc.weight.acceleration";
    pub const W_ANGULAR_ACCELERATION: &str = "mpc.weight.angularAcceleration";
    pub const W_JERK: &str = "mpc.weight.jerk";
    pub const W_ANGULAR_JERK: &str = "mpc.weight.angularJerk";
    pub const MAX_ITERATIONS: &str = "mpc.solver.maxIterations";
    pub const RHO: &str = "mpc.solver.rho";
    pub const TOLERANCE: &str = "mpc.solver.tolerance";
    pub const TILT_MAX_FORCE: &str = "mpc.tilt.maxSpecificForce";
    pub const PREVIEW_FORCE_MARGIN: &str = crate::variables::names::MPC_PREVIEW_FORCE_MARGIN;
    pub const PREVIEW_RATE_MARGIN: &str = crate::variables::names::MPC_PREVIEW_RATE_MARGIN;
    pub const TILT_RATE_LIMIT: &str = "tilt.rateLimit";
    pub const FD301: &str = "fd301.enabled";
}

/// The largest ratio of the input scale (normally the planned acceleration limit) to the
/// acceleration that moves a degree of freedom by its position scale over the horizon
/// (4L/T_h²) or by its velocity scale (2V/T_h): our choice, round, and large enough to leave
/// the scales of the default envelopes (6-DOF and FD301) unchanged — their largest ratio is
/// 0.63, for roll and pitch: 3.93 rad/s² against the 6.28 that the tilt-rate scale gives, so
/// any value above 125 would.
pub const SCALE_RATIO: f64 = 200.0;

/// The false-cue band a group keeps to when the vehicle's future is known (module
/// documentation, "Reference with preview").
#[derive(Clone, Copy, Debug)]
enum PreviewBand {
    /// Heave: none.
    None,
    /// Surge + pitch, sway + roll: the felt force u + coupling·angle between 0 and the
    /// vehicle's within `margin` (m/s²), if the translation is not locked.
    Felt { coupling: f64, margin: f64 },
    /// Yaw: the rate between 0 and the vehicle's within `margin` (rad/s).
    Rate { margin: f64 },
}

/// Largest primal residual (in units of the rows' scales, normally the planned limits) of a
/// solution that is played out.
pub const ACCEPT_RESIDUAL: f64 = 0.02;

/// The planned limits of one degree of freedom (ℓ applied): position, velocity, acceleration.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct DofLimits {
    position: f64,
    velocity: f64,
    acceleration: f64,
    /// Roll and pitch: the largest rate of the platform beyond the vehicle's own angular
    /// velocity (the tilt's rate, kept below the canal threshold), rad/s.
    tilt_rate: Option<f64>,
    /// The output stage's planned braking bound as a linear row at every block end,
    /// |q + c_s·q̇| ≤ `stop_position` (module documentation, "Planned stop"): c_s, s.
    stop: f64,
    /// ℓ·L of the envelope in force (without the tilt's angle bound), m or rad.
    stop_position: f64,
}

/// The constraint rows of a group as a linear map of the normalised inputs x (the input
/// of block k, degree of freedom d is `x[k·nd + d]·input_scale[d]`). Rows per degree of
/// freedom, in this order: the N inputs, the N positions, the N velocities at the block
/// ends, the N planned-stop combinations q_k + c_s·q̇_k, the terminal combination; each
/// divided by its scale (the planned limit at initialisation, or 1 for a locked axis; the
/// input's at most [`SCALE_RATIO`] times what moves the position or velocity rows by their
/// scale over the horizon) so that the bounds and the coefficients are of order 1.
#[derive(Clone, Debug)]
struct ConstraintMap {
    nd: usize,
    tau: Vec<f64>,
    input_scale: [f64; 2],
    position_scale: [f64; 2],
    velocity_scale: [f64; 2],
    /// c of the terminal row q_N + c·q̇_N, s.
    terminal: [f64; 2],
    /// c_s of the planned-stop rows q_k + c_s·q̇_k, s.
    stop: [f64; 2],
    /// The planned-stop rows' scale: their bound ℓL at initialisation (or 1), m or rad.
    stop_scale: [f64; 2],
    /// Tilt groups with a translation: the coupling c_g (±g) of the felt-force rows
    /// f_k = u_{0,k} + c_g·q_{1,k} after all the degrees of freedom's rows (one per block);
    /// 0: no such rows.
    felt: f64,
}

impl ConstraintMap {
    fn blocks(&self) -> usize {
        self.tau.len()
    }
    fn rows_per_dof(&self) -> usize {
        4 * self.blocks() + 1
    }
}

impl ConstraintMap {
    /// The first felt-force row.
    fn felt_offset(&self) -> usize {
        self.nd * self.rows_per_dof()
    }
    fn felt_rows(&self) -> usize {
        if self.felt != 0.0 { self.blocks() } else { 0 }
    }
}

impl LinearMap for ConstraintMap {
    fn cols(&self) -> usize {
        self.nd * self.blocks()
    }
    fn rows(&self) -> usize {
        self.nd * self.rows_per_dof() + self.felt_rows()
    }
    /// Forward: the double integrator from rest.
    fn apply(&self, x: &[f64], out: &mut [f64]) {
        let n = self.blocks();
        for d in 0..self.nd {
            let o = &mut out[d * self.rows_per_dof()..(d + 1) * self.rows_per_dof()];
            let (mut q, mut v) = (0.0, 0.0);
            for (k, &t) in self.tau.iter().enumerate() {
                let xn = x[k * self.nd + d];
                let u = xn * self.input_scale[d];
                q += v * t + 0.5 * u * t * t;
                v += u * t;
                o[k] = xn;
                o[n + k] = q / self.position_scale[d];
                o[2 * n + k] = v / self.velocity_scale[d];
                o[3 * n + k] = (q + self.stop[d] * v) / self.stop_scale[d];
            }
            o[4 * n] = (q + self.terminal[d] * v) / self.position_scale[d];
        }
        if self.felt != 0.0 {
            // f_k = u_{0,k} + c_g·q_{1,k}, in units of the translation's input scale
            let off = self.felt_offset();
            let (mut q, mut v) = (0.0, 0.0);
            for (k, &t) in self.tau.iter().enumerate() {
                let u1 = x[k * self.nd + 1] * self.input_scale[1];
                q += v * t + 0.5 * u1 * t * t;
                v += u1 * t;
                let u0 = x[k * self.nd] * self.input_scale[0];
                out[off + k] = (u0 + self.felt * q) / self.input_scale[0];
            }
        }
    }
    /// Backward: the adjoint recursion of [`ConstraintMap::apply`].
    fn apply_t(&self, y: &[f64], out: &mut [f64]) {
        let n = self.blocks();
        for d in 0..self.nd {
            let yd = &y[d * self.rows_per_dof()..(d + 1) * self.rows_per_dof()];
            let mut pq = yd[4 * n] / self.position_scale[d];
            let mut pv = yd[4 * n] * self.terminal[d] / self.position_scale[d];
            let felt = if self.felt != 0.0 {
                &y[self.felt_offset()..self.felt_offset() + n]
            } else {
                &y[..0]
            };
            for k in (0..n).rev() {
                let t = self.tau[k];
                pq += yd[n + k] / self.position_scale[d] + yd[3 * n + k] / self.stop_scale[d];
                if d == 1 && !felt.is_empty() {
                    pq += self.felt * felt[k] / self.input_scale[0];
                }
                pv += yd[2 * n + k] / self.velocity_scale[d]
                    + yd[3 * n + k] * self.stop[d] / self.stop_scale[d];
                out[k * self.nd + d] = yd[k] + self.input_scale[d] * (pq * 0.5 * t * t + pv * t);
                if d == 0 && !felt.is_empty() {
                    out[k * self.nd] += felt[k];
                }
                pv += pq * t;
            }
        }
    }
}

/// The weights of a group's cost outputs and inputs (module documentation).
struct GroupWeights<'a> {
    outputs: &'a [f64],
    effort: &'a [f64],
    jerk: &'a [f64],
}

/// One group of degrees of freedom: its model, condensed QP, solver and plan.
///
/// Model: states z (the nd platform double integrators first, `[q_d, q̇_d]` at `2d, 2d+1`,
/// then the organ states), inputs w = [u (nd accelerations); r (the vehicle references)],
/// cost outputs y = C z + D w.
#[derive(Clone, Debug)]
struct Group<const NZ: usize, const NW: usize, const NY: usize> {
    nd: usize,
    model: StateSpace<NZ, NW, NY>,
    /// The model discretised for the last internal step.
    step_d: Discrete<NZ, NW, NY>,
    /// Block lengths, s, and their start times.
    start: Vec<f64>,
    /// The reference decay `e^{−t/τ_r}` at each block end.
    decay_end: Vec<f64>,
    /// The group's references (f and/or ω components, in the order of the model's
    /// reference inputs) of a vehicle motion.
    select: fn(&VehicleMotion) -> [f64; 2],
    /// δ of the felt-force rows, m/s².
    felt_margin: f64,
    /// Yaw: with preview the rate rows keep the platform's rate between 0 and the vehicle's
    /// within this margin, rad/s.
    rate_band: Option<f64>,
    horizon: f64,
    map: ConstraintMap,
    admm: Admm,
    /// With preview, surge + pitch and sway + roll: the map with the felt-force rows and its
    /// own solver (without preview the problem is the one without them, bit for bit).
    felt: Option<(ConstraintMap, Admm)>,
    /// κ: the condensed cost is κ times the cost of the module documentation, in the
    /// normalised inputs.
    #[cfg_attr(not(test), allow(dead_code))]
    cost_scale: f64,
    /// Linear term q̃ = m_theta · θ, θ = [z; r; u_applied; p_0 … p_{N−1}] (module
    /// documentation, "Reference"), row-major n × np.
    m_theta: Vec<f64>,
    theta: Vec<f64>,
    q: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    limits: [DofLimits; 2],
    // Dynamic state.
    z: SVector<f64, NZ>,
    /// The accepted plan: physical input per block and dof, `plan[k·nd + d]`.
    plan: Vec<f64>,
    /// Time since the accepted plan was computed, s.
    plan_age: f64,
    /// The input applied in the last internal step.
    applied: [f64; 2],
}

impl<const NZ: usize, const NW: usize, const NY: usize> Group<NZ, NW, NY> {
    #[allow(clippy::too_many_arguments)]
    fn new(
        model: StateSpace<NZ, NW, NY>,
        nd: usize,
        tau: &[f64],
        sample_period: f64,
        reference_tau: f64,
        weights: GroupWeights,
        limits: [DofLimits; 2],
        settings: Settings,
        select: fn(&VehicleMotion) -> [f64; 2],
        band: PreviewBand,
    ) -> Result<Self, &'static str> {
        let nb = tau.len();
        let n = nb * nd;
        let nr = NW - nd;
        // θ = [z; r; u_applied; p_0 … p_{N−1}] (module documentation, "Reference").
        let np = NZ + nr + nd + nb * nr;
        let horizon: f64 = tau.iter().sum();
        let mut start = Vec::with_capacity(nb);
        let mut decay = Vec::with_capacity(nb);
        let mut decay_end = Vec::with_capacity(nb);
        let mut t0 = 0.0;
        for &t in tau {
            start.push(t0);
            let (a, b) = (
                math::exp(-t0 / reference_tau),
                math::exp(-(t0 + t) / reference_tau),
            );
            decay.push(reference_tau * (a - b) / t);
            decay_end.push(b);
            t0 += t;
        }
        let disc: Vec<Discrete<NZ, NW, NY>> = tau.iter().map(|&t| model.discretize(t)).collect();
        // Output sensitivities: Y (stacked nb·NY) = gy·u + fy·θ.
        let rows = nb * NY;
        let mut gy = DMatrix::<f64>::zeros(rows, n);
        let mut fy = DMatrix::<f64>::zeros(rows, np);
        for kb in 0..nb {
            for d in 0..nd {
                let mut z = SVector::<f64, NZ>::zeros();
                for k in kb..nb {
                    let mut w = SVector::<f64, NW>::zeros();
                    if k == kb {
                        w[d] = 1.0;
                    }
                    let y = disc[k].step(&mut z, &w);
                    for i in 0..NY {
                        gy[(k * NY + i, kb * nd + d)] = y[i];
                    }
                }
            }
        }
        for c in 0..NZ + nr {
            let mut z = SVector::<f64, NZ>::zeros();
            if c < NZ {
                z[c] = 1.0;
            }
            for k in 0..nb {
                let mut w = SVector::<f64, NW>::zeros();
                if c >= NZ {
                    w[nd + c - NZ] = decay[k];
                }
                let y = disc[k].step(&mut z, &w);
                for i in 0..NY {
                    fy[(k * NY + i, c)] = y[i];
                }
            }
        }
        // The preview's columns: reference c over block kb alone.
        for kb in 0..nb {
            for c in 0..nr {
                let col = NZ + nr + nd + kb * nr + c;
                let mut z = SVector::<f64, NZ>::zeros();
                for k in kb..nb {
                    let mut w = SVector::<f64, NW>::zeros();
                    if k == kb {
                        w[nd + c] = 1.0;
                    }
                    let y = disc[k].step(&mut z, &w);
                    for i in 0..NY {
                        fy[(k * NY + i, col)] = y[i];
                    }
                }
            }
        }
        let mut omega = DMatrix::<f64>::zeros(rows, rows);
        for k in 0..nb {
            for i in 0..NY {
                omega[(k * NY + i, k * NY + i)] = 2.0 * tau[k] / horizon * weights.outputs[i];
            }
        }
        let gto = gy.transpose() * &omega;
        let mut h = &gto * &gy;
        let mut m = &gto * &fy;
        for k in 0..nb {
            let tbar = 0.5 * (tau[k] + if k == 0 { sample_period } else { tau[k - 1] });
            for d in 0..nd {
                let j = k * nd + d;
                h[(j, j)] += 2.0 * tau[k] / horizon * weights.effort[d];
                let c = 2.0 * weights.jerk[d] / (horizon * tbar);
                h[(j, j)] += c;
                if k == 0 {
                    m[(j, NZ + nr + d)] -= c;
                } else {
                    let i = j - nd;
                    h[(i, i)] += c;
                    h[(i, j)] -= c;
                    h[(j, i)] -= c;
                }
            }
        }
        // Normalised inputs x = u / scale, cost scaled to a unit mean diagonal.
        let scale = |v: f64| if v > 0.0 { v } else { 1.0 };
        let mut input_scale = [1.0; 2];
        let mut position_scale = [1.0; 2];
        let mut velocity_scale = [1.0; 2];
        let mut terminal = [0.0; 2];
        let mut stop = [0.0; 2];
        let mut stop_scale = [1.0; 2];
        for d in 0..nd {
            stop[d] = limits[d].stop;
            stop_scale[d] = scale(limits[d].stop_position);
            input_scale[d] = scale(limits[d].acceleration);
            // At most the acceleration whose effect over the horizon is SCALE_RATIO times the
            // position or velocity scale: with a far larger one (limits opened, the
            // reproduction settings) the position rows' coefficients (up to s·T_h²/4 / L)
            // dwarf the other rows, and the ADMM (one ρ for all rows) no longer converges.
            let vs = limits[d].tilt_rate.unwrap_or(limits[d].velocity);
            let reach = (4.0 * SCALE_RATIO * limits[d].position / (horizon * horizon))
                .min(2.0 * SCALE_RATIO * vs / horizon);
            if reach > 0.0 {
                input_scale[d] = input_scale[d].min(reach);
            }
            position_scale[d] = scale(limits[d].position);
            // the tilt's rows in units of the tilt rate (its bound is the tight one)
            velocity_scale[d] = scale(limits[d].tilt_rate.unwrap_or(limits[d].velocity));
            if limits[d].acceleration > 0.0 {
                terminal[d] = limits[d].velocity / (2.0 * limits[d].acceleration);
            }
        }
        let s = |j: usize| input_scale[j % nd];
        let mean_diag = (0..n).map(|j| h[(j, j)] * s(j) * s(j)).sum::<f64>() / n as f64;
        if !(mean_diag > 0.0 && mean_diag.is_finite()) {
            return Err("the cost has no curvature (all weights 0?)");
        }
        let kappa = 1.0 / mean_diag;
        let mut p = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                p[i * n + j] = kappa * s(i) * s(j) * h[(i, j)];
            }
        }
        let mut m_theta = vec![0.0; n * np];
        for i in 0..n {
            for c in 0..np {
                m_theta[i * np + c] = kappa * s(i) * m[(i, c)];
            }
        }
        let map = ConstraintMap {
            nd,
            tau: tau.to_vec(),
            input_scale,
            position_scale,
            velocity_scale,
            terminal,
            stop,
            stop_scale,
            felt: 0.0,
        };
        let admm = Admm::new(&p, &map, settings)
            .map_err(|_| "the condensed cost is not positive definite")?;
        let felt = match band {
            PreviewBand::Felt { coupling, .. } if nd == 2 && limits[0].acceleration > 0.0 => {
                let map = ConstraintMap {
                    felt: coupling,
                    ..map.clone()
                };
                let admm = Admm::new(&p, &map, settings)
                    .map_err(|_| "the condensed cost is not positive definite")?;
                Some((map, admm))
            }
            _ => None,
        };
        let m_rows = felt.as_ref().map_or(map.rows(), |(m, _)| m.rows());
        Ok(Group {
            nd,
            model,
            step_d: model.discretize(1e-3),
            start,
            decay_end,
            select,
            felt_margin: match band {
                PreviewBand::Felt { margin, .. } => margin,
                _ => 0.0,
            },
            rate_band: match band {
                PreviewBand::Rate { margin } if nd == 1 => Some(margin),
                _ => None,
            },
            horizon,
            map,
            admm,
            felt,
            cost_scale: kappa,
            m_theta,
            theta: vec![0.0; np],
            q: vec![0.0; n],
            lo: vec![0.0; m_rows],
            hi: vec![0.0; m_rows],
            limits,
            z: SVector::zeros(),
            plan: vec![0.0; n],
            plan_age: 0.0,
            applied: [0.0; 2],
        })
    }

    /// The planned input of dof d at time t after the plan was made (None past its end).
    fn plan_at(&self, t: f64, d: usize) -> Option<f64> {
        if t >= self.horizon - 1e-12 {
            return None;
        }
        let k = self
            .start
            .iter()
            .rposition(|&s| s <= t + 1e-12)
            .unwrap_or(0);
        Some(self.plan[k * self.nd + d])
    }

    /// The angular-velocity reference (the last one) at the end of block k (module
    /// documentation, "Reference"), from the present references `r` and the preview if any.
    /// Reference component `c` of the group at the end of block k: the present value decaying
    /// as e^{−t/τ_r}, or with a preview its value there plus the decaying present mismatch.
    fn reference_at_end(&self, r: &[f64], preview: Option<&Lookahead>, k: usize, c: usize) -> f64 {
        match preview {
            None => r[c] * self.decay_end[k],
            Some(p) => {
                (self.select)(&p.end[k])[c] + (r[c] - (self.select)(&p.now)[c]) * self.decay_end[k]
            }
        }
    }

    /// Solves the group's QP from the current state for the present references `r` and the
    /// preview of the vehicle's motion over the blocks, if any; returns the outcome and
    /// whether the new plan was taken.
    fn solve(
        &mut self,
        r: &[f64],
        preview: Option<&Lookahead>,
        max_iterations: u32,
    ) -> (Outcome, bool) {
        let nd = self.nd;
        let nb = self.start.len();
        let np = self.theta.len();
        let nr = NW - nd;
        // Parameters θ = [z; r; u_applied; p_0 … p_{N−1}] and the linear term. Without
        // preview the p_k are not used (the product stops before them); with one, r is
        // replaced by the mismatch r − p(now) and p_k is the preview's block mean.
        let used = NZ + nr + nd;
        for i in 0..NZ {
            self.theta[i] = self.z[i];
        }
        for (c, &rc) in r.iter().enumerate() {
            self.theta[NZ + c] = rc;
        }
        for d in 0..nd {
            self.theta[NZ + nr + d] = self.applied[d];
        }
        let used = match preview {
            None => used,
            Some(p) => {
                let now = (self.select)(&p.now);
                for c in 0..nr {
                    self.theta[NZ + c] = r[c] - now[c];
                }
                for (k, m) in p.mean.iter().enumerate() {
                    let pk = (self.select)(m);
                    self.theta[used + k * nr..used + (k + 1) * nr].copy_from_slice(&pk[..nr]);
                }
                np
            }
        };
        for (qi, row) in self.q.iter_mut().zip(self.m_theta.chunks_exact(np)) {
            *qi = row[..used]
                .iter()
                .zip(&self.theta[..used])
                .map(|(a, b)| a * b)
                .sum();
        }
        // Bounds: the planned limits less the free motion from the current state.
        let rpd = self.map.rows_per_dof();
        for d in 0..nd {
            let lim = self.limits[d];
            let (q0, v0) = (self.z[2 * d], self.z[2 * d + 1]);
            let o = d * rpd;
            let (is, ps, vs) = (
                self.map.input_scale[d],
                self.map.position_scale[d],
                self.map.velocity_scale[d],
            );
            for k in 0..nb {
                let t_end = self.start[k] + self.map.tau[k];
                let qf = q0 + v0 * t_end;
                self.lo[o + k] = -lim.acceleration / is;
                self.hi[o + k] = lim.acceleration / is;
                self.lo[o + nb + k] = (-lim.position - qf) / ps;
                self.hi[o + nb + k] = (lim.position - qf) / ps;
                let (mut vlo, mut vhi) = (-lim.velocity, lim.velocity);
                if let Some(tilt_rate) = lim.tilt_rate {
                    // |q̇ − ω_ref(t)| ≤ tilt rate, widened to what the platform can reach
                    // from its rate now (the bound is never infeasible by itself).
                    let w = self.reference_at_end(r, preview, k, r.len() - 1);
                    let reach = lim.acceleration * t_end;
                    vlo = vlo.max((w - tilt_rate).min(v0 + reach));
                    vhi = vhi.min((w + tilt_rate).max(v0 - reach));
                    if vlo > vhi {
                        (vlo, vhi) = (-lim.velocity, lim.velocity);
                    }
                }
                if let (Some(margin), Some(_)) = (self.rate_band, preview) {
                    // With preview, yaw: the platform's rate between 0 and the vehicle's,
                    // within the margin, widened to what it can reach from its rate now.
                    let w = self.reference_at_end(r, preview, k, r.len() - 1);
                    let reach = lim.acceleration * t_end;
                    let blo = vlo.max((w.min(0.0) - margin).min(v0 + reach));
                    let bhi = vhi.min((w.max(0.0) + margin).max(v0 - reach));
                    if blo <= bhi {
                        (vlo, vhi) = (blo, bhi);
                    }
                }
                self.lo[o + 2 * nb + k] = (vlo - v0) / vs;
                self.hi[o + 2 * nb + k] = (vhi - v0) / vs;
                // Planned stop |q + c_s·q̇| ≤ ℓL, widened to what braking at ℓA from the
                // state now gives (never infeasible by itself, e.g. after a rebase).
                let c = self.map.stop[d];
                let free = qf + c * v0;
                let (qb, vb) = braking(q0, v0, lim.acceleration, t_end);
                let brake = qb + c * vb;
                let (slo, shi) = (
                    (-lim.stop_position).min(brake),
                    lim.stop_position.max(brake),
                );
                let ss = self.map.stop_scale[d];
                self.lo[o + 3 * nb + k] = (slo - free) / ss;
                self.hi[o + 3 * nb + k] = (shi - free) / ss;
            }
            let qt = q0 + v0 * self.horizon + self.map.terminal[d] * v0;
            self.lo[o + 4 * nb] = (-lim.position - qt) / ps;
            self.hi[o + 4 * nb] = (lim.position - qt) / ps;
        }
        // Warm start: the accepted plan shifted by its age (braking past its end is not
        // known here: 0).
        for k in 0..nb {
            for d in 0..nd {
                let u = self
                    .plan_at(self.plan_age + self.start[k], d)
                    .unwrap_or(0.0);
                self.admm.x[k * nd + d] = u / self.map.input_scale[d];
            }
        }
        let rows = self.map.rows();
        // With preview, first with the felt-force rows: between 0 and the vehicle's force,
        // within the margin (module documentation); if they cannot be met from here, the
        // problem without them.
        let mut solved = None;
        if let (Some(_), Some((fmap, _))) = (preview, self.felt.as_ref()) {
            let (t0, w0) = (self.z[2], self.z[3]);
            let (coupling, is0) = (fmap.felt, fmap.input_scale[0]);
            for k in 0..nb {
                let t_end = self.start[k] + self.map.tau[k];
                let f = self.reference_at_end(r, preview, k, 0);
                let free = coupling * (t0 + w0 * t_end);
                self.lo[rows + k] = (f.min(0.0) - self.felt_margin - free) / is0;
                self.hi[rows + k] = (f.max(0.0) + self.felt_margin - free) / is0;
            }
        }
        if let (Some(_), Some((fmap, fadmm))) = (preview, self.felt.as_mut()) {
            fadmm.x.copy_from_slice(&self.admm.x);
            let out = fadmm.solve(fmap, &self.q, &self.lo, &self.hi, max_iterations);
            if out.primal_residual <= ACCEPT_RESIDUAL && fadmm.x.iter().all(|x| x.is_finite()) {
                self.admm.x.copy_from_slice(&fadmm.x);
                solved = Some(out);
            } else if !fadmm.x.iter().all(|x| x.is_finite()) {
                fadmm.reset();
            }
        }
        let out = match solved {
            Some(out) => out,
            None => self.admm.solve(
                &self.map,
                &self.q,
                &self.lo[..rows],
                &self.hi[..rows],
                max_iterations,
            ),
        };
        let finite = self.admm.x.iter().all(|x| x.is_finite());
        let take = finite && out.primal_residual <= ACCEPT_RESIDUAL;
        if take {
            for j in 0..nb * nd {
                let d = j % nd;
                let a = self.limits[d].acceleration;
                self.plan[j] = (self.admm.x[j] * self.map.input_scale[d]).clamp(-a, a);
            }
            self.plan_age = 0.0;
        } else if !finite {
            self.admm.reset();
        }
        (out, take)
    }

    /// Advances the state by one internal step `dt` with the vehicle references `r`,
    /// playing out the plan (or braking past its end).
    fn advance(&mut self, r: &[f64], dt: f64) {
        if dt != self.step_d.h {
            self.step_d = self.model.discretize(dt);
        }
        let mut w = SVector::<f64, NW>::zeros();
        for d in 0..self.nd {
            let lim = self.limits[d];
            let u = match self.plan_at(self.plan_age, d) {
                Some(u) => u,
                None => (-self.z[2 * d + 1] / dt).clamp(-lim.acceleration, lim.acceleration),
            };
            w[d] = u;
            self.applied[d] = u;
        }
        for (c, &rc) in r.iter().enumerate() {
            w[self.nd + c] = rc;
        }
        self.step_d.step(&mut self.z, &w);
        self.plan_age += dt;
    }

    /// New planned limits (after a retune); a state outside them is moved inside (the
    /// output stage smooths the jump).
    fn set_limits(&mut self, limits: [DofLimits; 2]) {
        self.limits = limits;
        for (d, lim) in limits.iter().enumerate().take(self.nd) {
            self.z[2 * d] = self.z[2 * d].clamp(-lim.position, lim.position);
            self.z[2 * d + 1] = self.z[2 * d + 1].clamp(-lim.velocity, lim.velocity);
        }
    }

    /// The normalised cost matrix P of the condensed problem (row-major).
    #[cfg(test)]
    fn admm_p(&self) -> Vec<f64> {
        self.admm.p().to_vec()
    }

    /// Position and velocity of dof d.
    fn dof(&self, d: usize) -> (f64, f64) {
        (self.z[2 * d], self.z[2 * d + 1])
    }

    /// Anti-windup: the platform states of dof `d` set to the motion the output stage
    /// commanded (position and its rate); the next solve plans from there.
    fn rebase_dof(&mut self, d: usize, position: f64, rate: f64) {
        self.z[2 * d] = position;
        self.z[2 * d + 1] = rate;
    }
}

/// Position and velocity after `t` seconds of braking at `a` (≥ 0) from (q0, v0) to rest,
/// then at rest.
fn braking(q0: f64, v0: f64, a: f64, t: f64) -> (f64, f64) {
    if a <= 0.0 {
        return (q0 + v0 * t, v0);
    }
    let t_stop = v0.abs() / a;
    if t >= t_stop {
        (q0 + 0.5 * v0 * t_stop, 0.0)
    } else {
        let u = -v0.signum() * a;
        (q0 + v0 * t + 0.5 * u * t * t, v0 + u * t)
    }
}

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
fn tilt_model(coupling: f64, oto: &Otolith, canal: &Canal) -> Option<StateSpace<8, 4, 8>> {
    let o = oto.state_space()?;
    let c = canal_without_adaptation(canal)?;
    let mut s = StateSpace::<8, 4, 8> {
        a: SMatrix::zeros(),
        b: SMatrix::zeros(),
        c: SMatrix::zeros(),
        d: SMatrix::zeros(),
    };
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
fn heave_model(oto: &Otolith) -> Option<StateSpace<4, 2, 4>> {
    let o = oto.state_space()?;
    let mut s = StateSpace::<4, 2, 4> {
        a: SMatrix::zeros(),
        b: SMatrix::zeros(),
        c: SMatrix::zeros(),
        d: SMatrix::zeros(),
    };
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
fn yaw_model(canal: &Canal) -> Option<StateSpace<4, 2, 4>> {
    let c = canal_without_adaptation(canal)?;
    let mut s = StateSpace::<4, 2, 4> {
        a: SMatrix::zeros(),
        b: SMatrix::zeros(),
        c: SMatrix::zeros(),
        d: SMatrix::zeros(),
    };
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

/// Block lengths (s): `blocks` whole multiples of `ts` summing to `horizon`, the first one
/// `ts`, growing geometrically (ratio found by bisection, boundaries rounded, each ≥ 1).
pub fn block_lengths(ts: f64, horizon: f64, blocks: usize) -> Vec<f64> {
    let total = (horizon / ts).round().max(blocks as f64) as i64;
    let sum = |r: f64| (0..blocks).map(|k| r.powi(k as i32)).sum::<f64>();
    let (mut lo, mut hi) = (1.0f64, 2.0f64);
    while sum(hi) < total as f64 {
        hi *= 2.0;
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if sum(mid) < total as f64 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let r = 0.5 * (lo + hi);
    // Floors of r^k (≥ 1, non-decreasing); the few samples they lose go one each to the
    // last blocks, which keeps the lengths non-decreasing.
    let mut len: Vec<i64> = (0..blocks)
        .map(|k| (r.powi(k as i32) + 1e-9).floor().max(1.0) as i64)
        .collect();
    let mut deficit = total - len.iter().sum::<i64>();
    let mut k = blocks;
    while deficit > 0 {
        k = if k == 0 { blocks - 1 } else { k - 1 };
        len[k] += 1;
        deficit -= 1;
    }
    while deficit < 0 {
        // Only if rounding made the floors too long: take from the last blocks.
        k = if k == 0 { blocks - 1 } else { k - 1 };
        if len[k] > 1 {
            len[k] -= 1;
            deficit += 1;
        }
    }
    let out: Vec<f64> = len.iter().map(|&l| l as f64 * ts).collect();
    out
}

/// The preview over the blocks of the horizon at the time of a solve (module documentation,
/// "Reference with preview"); derived from the table at every solve, not state; its buffers
/// are allocated at initialisation.
#[derive(Clone, Debug)]
struct Lookahead {
    /// Block starts (from now) and lengths, s.
    start: Vec<f64>,
    tau: Vec<f64>,
    /// τ_r, s: past the table's end its last value decays with it.
    reference_tau: f64,
    /// The preview now, its mean over each block, its value at each block's end.
    now: VehicleMotion,
    mean: Vec<VehicleMotion>,
    end: Vec<VehicleMotion>,
}

impl Lookahead {
    fn new(tau: &[f64], reference_tau: f64) -> Self {
        let mut start = Vec::with_capacity(tau.len());
        let mut t0 = 0.0;
        for &t in tau {
            start.push(t0);
            t0 += t;
        }
        Lookahead {
            start,
            tau: tau.to_vec(),
            reference_tau,
            now: VehicleMotion::default(),
            mean: vec![VehicleMotion::default(); tau.len()],
            end: vec![VehicleMotion::default(); tau.len()],
        }
    }

    /// The preview of `table` over the horizon from time `t` (allocates nothing).
    fn fill(&mut self, table: &Table, t: f64) {
        let tr = self.reference_tau;
        self.now = table.at_held(t, tr);
        for k in 0..self.tau.len() {
            let a = t + self.start[k];
            let b = a + self.tau[k];
            self.mean[k] = table.mean_held(a, b, tr);
            self.end[k] = table.at_held(b, tr);
        }
    }
}

/// What the solver did, for tests and the benchmark.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stats {
    /// Group solves made.
    pub solves: u64,
    /// Group solves whose result was not taken (the shifted plan went on).
    pub fallbacks: u64,
    /// Group solves that stopped at the iteration cap.
    pub capped: u64,
    /// Largest iteration count of one group solve.
    pub max_iterations: u32,
    /// Largest iteration count of one internal step after the first (summed over the groups
    /// that solved in it; with the staggering one group).
    pub max_step_iterations: u32,
}

/// The phase of each group's solve within the sample period (surge+pitch, sway+roll, heave,
/// yaw), as a fraction of it, rounded to whole internal steps: the two large groups (2·blocks
/// variables) half a period apart, the small ones between them.
pub const SOLVE_PHASE: [f64; 4] = [0.0, 0.5, 0.25, 0.75];

/// The model-predictive washout (module documentation).
#[derive(Clone, Debug)]
pub struct Mpc {
    surge_pitch: Group<8, 4, 8>,
    sway_roll: Group<8, 4, 8>,
    heave: Group<4, 2, 4>,
    yaw: Group<4, 2, 4>,
    sample_period: f64,
    max_iterations: u32,
    fraction: f64,
    fd301: bool,
    // Dynamic state.
    /// Per group (surge+pitch, sway+roll, heave, yaw): time since its last solve, s.
    since_solve: [f64; 4],
    started: bool,
    stats: Stats,
    demand: PlatformDemand,
    /// Workspace of the solves with preview (not state).
    lookahead: Lookahead,
}

/// The planned limits of every axis (surge, sway, heave, roll, pitch, yaw) from the
/// envelope in force, ℓ, the tilt-rate limit and the tilt's largest specific force
/// F_t = `mpc.tilt.maxSpecificForce`: |θ|, |φ| ≤ asin(F_t/g), so that a tilt cue the
/// vehicle stops giving returns to neutral at the tilt-rate limit within F_t/(g·rate)
/// and is never felt as more than F_t the wrong way or spuriously.
fn planned_limits(
    src: &dyn ParamSource,
    fd301: bool,
    fraction: f64,
) -> Result<[DofLimits; 6], ParamError> {
    let env = if fd301 {
        crate::fd301::envelope(src)?
    } else {
        Envelope::from_source(src)?
    };
    let tilt_rate = fraction * non_negative(src, names::TILT_RATE_LIMIT)?;
    let tilt_force = non_negative(src, names::TILT_MAX_FORCE)?;
    // F_t ≥ g: no bound on the tilt but the envelope.
    let tilt_angle = if tilt_force >= GRAVITY {
        f64::INFINITY
    } else {
        math::asin(tilt_force / GRAVITY)
    };
    let mut out = [DofLimits::default(); 6];
    for (i, o) in out.iter_mut().enumerate() {
        *o = DofLimits {
            position: fraction * env.position[i],
            velocity: fraction * env.velocity[i],
            acceleration: fraction * env.acceleration[i],
            tilt_rate: None,
            // The stage's planned bound |q̇| ≤ √(2 A_p (L − |q|)) (crate::limits) holds on
            // [0, ℓL] if it holds at both ends of the row's line: c_s = ℓ √(L / (2 A_p)).
            stop: fraction * (env.position[i] / (2.0 * env.planning_acceleration[i / 3])).sqrt(),
            stop_position: fraction * env.position[i],
        };
        if i == 3 || i == 4 {
            o.tilt_rate = Some(tilt_rate.min(o.velocity));
            o.position = o.position.min(tilt_angle);
        }
    }
    Ok(out)
}

fn fraction(src: &dyn ParamSource) -> Result<f64, ParamError> {
    let f = positive(src, names::LIMIT_FRACTION)?;
    if f > 1.0 {
        return Err(ParamError::new(
            names::LIMIT_FRACTION,
            format!("must be <= 1, got {f}"),
        ));
    }
    Ok(f)
}

impl Mpc {
    /// Reads and checks the parameters (`mpc.*`, the envelope in force, `tilt.rateLimit`),
    /// builds the four condensed problems and their solvers. The platform starts at rest.
    pub fn new(src: &dyn ParamSource) -> Result<Self, ParamError> {
        let ts = positive(src, names::SAMPLE_PERIOD)?;
        let horizon = positive(src, names::HORIZON)?;
        let blocks = src.integer(names::BLOCKS);
        if !(1..=200).contains(&blocks) {
            return Err(ParamError::new(
                names::BLOCKS,
                format!("must be in 1..=200, got {blocks}"),
            ));
        }
        let samples = (horizon / ts).round();
        if samples < f64::from(blocks) || samples > 1e5 {
            return Err(ParamError::new(
                format!(
                    "{}, {}, {}",
                    names::HORIZON,
                    names::SAMPLE_PERIOD,
                    names::BLOCKS
                ),
                format!(
                    "the horizon must hold between mpc.blocks and 1e5 sample periods, got {samples} for {blocks} blocks"
                ),
            ));
        }
        let tau_r = positive(src, names::REFERENCE_TIME_CONSTANT)?;
        let w = |name: &str| non_negative(src, name);
        let (wpf, wpw, wf, ww) = (
            w(names::W_PERCEIVED_FORCE)?,
            w(names::W_PERCEIVED_RATE)?,
            w(names::W_FORCE)?,
            w(names::W_RATE)?,
        );
        let (wp, wv, wa, wav, wyaw) = (
            w(names::W_POSITION)?,
            w(names::W_VELOCITY)?,
            w(names::W_ANGLE)?,
            w(names::W_ANGLE_RATE)?,
            w(names::W_YAW)?,
        );
        let (wacc, wang, wj, wjr) = (
            w(names::W_ACCELERATION)?,
            w(names::W_ANGULAR_ACCELERATION)?,
            w(names::W_JERK)?,
            w(names::W_ANGULAR_JERK)?,
        );
        let max_iterations = src.integer(names::MAX_ITERATIONS);
        if !(1..=100_000).contains(&max_iterations) {
            return Err(ParamError::new(
                names::MAX_ITERATIONS,
                format!("must be in 1..=100000, got {max_iterations}"),
            ));
        }
        let settings = Settings {
            rho: positive(src, names::RHO)?,
            sigma: 1e-6,
            alpha: 1.6,
            tolerance: positive(src, names::TOLERANCE)?,
        };
        let fraction = fraction(src)?;
        let fd301 = src.boolean(names::FD301);
        let lim = planned_limits(src, fd301, fraction)?;
        let tau = block_lengths(ts, horizon, blocks as usize);
        let force_margin = non_negative(src, names::PREVIEW_FORCE_MARGIN)?;
        let rate_margin = non_negative(src, names::PREVIEW_RATE_MARGIN)?;
        let err = |e: &str| ParamError::new("mpc.weight.*", e.to_string());
        let tilt_w = [wpf, wpw, wf, ww, wp, wv, wa, wav];
        let tilt = |coupling: f64,
                    oto: &Otolith,
                    canal: &Canal,
                    l: [DofLimits; 2],
                    select: fn(&VehicleMotion) -> [f64; 2]| {
            Group::new(
                tilt_model(coupling, oto, canal).expect("valid organ constants"),
                2,
                &tau,
                ts,
                tau_r,
                GroupWeights {
                    outputs: &tilt_w,
                    effort: &[wacc, wang],
                    jerk: &[wj, wjr],
                },
                l,
                settings,
                select,
                PreviewBand::Felt {
                    coupling,
                    margin: force_margin,
                },
            )
        };
        let surge_pitch = tilt(
            GRAVITY,
            &Otolith::SURGE_SWAY,
            &Canal::PITCH_ROLL,
            [lim[0], lim[4]],
            |m| [m.specific_force.x, m.angular_velocity.y],
        )
        .map_err(err)?;
        let sway_roll = tilt(
            -GRAVITY,
            &Otolith::SURGE_SWAY,
            &Canal::PITCH_ROLL,
            [lim[1], lim[3]],
            |m| [m.specific_force.y, m.angular_velocity.x],
        )
        .map_err(err)?;
        let heave = Group::new(
            heave_model(&Otolith::HEAVE).expect("valid organ constants"),
            1,
            &tau,
            ts,
            tau_r,
            GroupWeights {
                outputs: &[wpf, wf, wp, wv],
                effort: &[wacc],
                jerk: &[wj],
            },
            [lim[2], DofLimits::default()],
            settings,
            |m| [m.specific_force.z + GRAVITY, 0.0],
            PreviewBand::None,
        )
        .map_err(err)?;
        let yaw = Group::new(
            yaw_model(&Canal::YAW).expect("valid organ constants"),
            1,
            &tau,
            ts,
            tau_r,
            GroupWeights {
                outputs: &[wpw, ww, wyaw, wav],
                effort: &[wang],
                jerk: &[wjr],
            },
            [lim[5], DofLimits::default()],
            settings,
            |m| [m.angular_velocity.z, 0.0],
            PreviewBand::Rate {
                margin: rate_margin,
            },
        )
        .map_err(err)?;
        Ok(Mpc {
            surge_pitch,
            sway_roll,
            heave,
            yaw,
            sample_period: ts,
            max_iterations: max_iterations as u32,
            fraction,
            fd301,
            since_solve: [0.0; 4],
            started: false,
            stats: Stats::default(),
            demand: PlatformDemand::default(),
            lookahead: Lookahead::new(&tau, tau_r),
        })
    }

    /// Applies changed tunable parameters (the envelope and `tilt.rateLimit`; the `mpc.*`
    /// parameters are fixed), keeping the state. On error nothing changes.
    pub fn retune(&mut self, src: &dyn ParamSource) -> Result<(), ParamError> {
        let lim = planned_limits(src, self.fd301, self.fraction)?;
        self.surge_pitch.set_limits([lim[0], lim[4]]);
        self.sway_roll.set_limits([lim[1], lim[3]]);
        self.heave.set_limits([lim[2], DofLimits::default()]);
        self.yaw.set_limits([lim[5], DofLimits::default()]);
        Ok(())
    }

    /// One internal step of `dt` s with the input held: re-plans each group whose sample
    /// period has passed since its last plan (all of them at the first step, then each at its
    /// phase [`SOLVE_PHASE`]), plays the plans out, returns the demand at the end of the step.
    /// Allocates nothing. Without preview: [`Mpc::step_with`] with `None`.
    pub fn step(&mut self, input: &VehicleMotion, dt: f64) -> PlatformDemand {
        self.step_with(input, dt, 0.0, None)
    }

    /// [`Mpc::step`] at simulation time `t` (the start of the step), planning with the
    /// `preview` of the vehicle's motion if any (module documentation, "Reference with
    /// preview"). Allocates nothing.
    pub fn step_with(
        &mut self,
        input: &VehicleMotion,
        dt: f64,
        t: f64,
        preview: Option<&Table>,
    ) -> PlatformDemand {
        if !(dt > 0.0 && dt.is_finite()) {
            return self.demand;
        }
        let f = input.specific_force;
        let w = input.angular_velocity;
        // A non-finite input never reaches the plan (the FMI layer refuses it anyway).
        let ok = |x: f64| if x.is_finite() { x } else { 0.0 };
        let rx = [ok(f.x), ok(w.y)];
        let ry = [ok(f.y), ok(w.x)];
        let rz = [ok(f.z + GRAVITY)];
        let rr = [ok(w.z)];
        // Staggered re-planning: every group solves at the first step (so that there is a
        // plan), then once per sample period at its own phase (SOLVE_PHASE), so that a step
        // holds at most one group's solve.
        let first = !self.started;
        let ts = self.sample_period;
        let due = |s: f64| first || s >= ts * (1.0 - 1e-9);
        let it = self.max_iterations;
        let mut outcomes: [Option<(Outcome, bool)>; 4] = [None; 4];
        let any_due = self.since_solve.iter().any(|&s| due(s));
        let ahead = match preview {
            Some(table) if any_due && table.is_valid() && t.is_finite() && t < table.end() => {
                self.lookahead.fill(table, t);
                Some(&self.lookahead)
            }
            _ => None,
        };
        if due(self.since_solve[0]) {
            outcomes[0] = Some(self.surge_pitch.solve(&rx, ahead, it));
        }
        if due(self.since_solve[1]) {
            outcomes[1] = Some(self.sway_roll.solve(&ry, ahead, it));
        }
        if due(self.since_solve[2]) {
            outcomes[2] = Some(self.heave.solve(&rz, ahead, it));
        }
        if due(self.since_solve[3]) {
            outcomes[3] = Some(self.yaw.solve(&rr, ahead, it));
        }
        let mut step_iterations = 0;
        for (g, outcome) in outcomes.iter().enumerate() {
            let Some((o, taken)) = *outcome else {
                continue;
            };
            self.since_solve[g] = if first {
                // the phase in whole internal steps, as time already elapsed of the period
                let offset = (SOLVE_PHASE[g] * ts / dt).round() * dt;
                if offset > 0.0 && offset < ts * (1.0 - 1e-9) {
                    ts - offset
                } else {
                    0.0
                }
            } else {
                0.0
            };
            self.stats.solves += 1;
            self.stats.fallbacks += u64::from(!taken);
            self.stats.capped += u64::from(!o.converged);
            self.stats.max_iterations = self.stats.max_iterations.max(o.iterations);
            step_iterations += o.iterations;
        }
        self.started = true;
        if !first {
            self.stats.max_step_iterations = self.stats.max_step_iterations.max(step_iterations);
        }
        self.surge_pitch.advance(&rx, dt);
        self.sway_roll.advance(&ry, dt);
        self.heave.advance(&rz, dt);
        self.yaw.advance(&rr, dt);
        for s in &mut self.since_solve {
            *s += dt;
        }
        let (x, vx) = self.surge_pitch.dof(0);
        let (th, vth) = self.surge_pitch.dof(1);
        let (y, vy) = self.sway_roll.dof(0);
        let (ph, vph) = self.sway_roll.dof(1);
        let (z, vz) = self.heave.dof(0);
        let (ps, vps) = self.yaw.dof(0);
        self.demand = PlatformDemand {
            position: Vector3::new(x, y, z),
            velocity: Vector3::new(vx, vy, vz),
            attitude: Vector3::new(ph, th, ps),
            attitude_rate: Vector3::new(vph, vth, vps),
        };
        self.demand
    }

    /// Anti-windup (as the other washouts): on every axis the output stage shaped (`axes`:
    /// surge, sway, heave, roll, pitch, yaw), the plan's platform states take the commanded
    /// motion `to`, so the plan never runs away from what the platform does. The mpc keeps
    /// to `mpc.limitFraction` of the envelope itself, so this acts only when the stage had
    /// to (limits reduced during a run, a fallback).
    pub fn rebase(&mut self, to: &PlatformMotion, axes: [bool; 6], _dt: f64) {
        let (p, v, a, ar) = (to.position, to.velocity, to.attitude, to.attitude_rate);
        if axes[0] {
            self.surge_pitch.rebase_dof(0, p.x, v.x);
        }
        if axes[4] {
            self.surge_pitch.rebase_dof(1, a.y, ar.y);
        }
        if axes[1] {
            self.sway_roll.rebase_dof(0, p.y, v.y);
        }
        if axes[3] {
            self.sway_roll.rebase_dof(1, a.x, ar.x);
        }
        if axes[2] {
            self.heave.rebase_dof(0, p.z, v.z);
        }
        if axes[5] {
            self.yaw.rebase_dof(0, a.z, ar.z);
        }
        for i in 0..3 {
            if axes[i] {
                self.demand.position[i] = p[i];
                self.demand.velocity[i] = v[i];
            }
            if axes[3 + i] {
                self.demand.attitude[i] = a[i];
                self.demand.attitude_rate[i] = ar[i];
            }
        }
    }

    /// The last demand.
    pub fn demand(&self) -> &PlatformDemand {
        &self.demand
    }

    /// What the solver did so far.
    pub fn stats(&self) -> Stats {
        self.stats
    }
}

/// FMU-state serialisation: the dynamic state of the block (see `crate::state_visit`).
mod state_visit {
    use super::{Group, Mpc, Stats};
    use crate::state_visit::{StateVisitor, VisitState};

    fn slice(xs: &mut [f64], v: &mut dyn StateVisitor) {
        for x in xs {
            v.f64(x);
        }
    }

    /// The group's state, its accepted plan and the solver's warm start (which decides the
    /// next plan); the model, the condensed problem and the workspaces follow from the
    /// parameters (the bounds and the linear term are recomputed at every solve).
    impl<const NZ: usize, const NW: usize, const NY: usize> VisitState for Group<NZ, NW, NY> {
        fn visit_state(&mut self, v: &mut dyn StateVisitor) {
            let Group {
                nd: _,
                model: _,
                step_d: _,
                start: _,
                decay_end: _,
                select: _,
                felt_margin: _,
                rate_band: _,
                horizon: _,
                map: _,
                admm,
                felt,
                cost_scale: _,
                m_theta: _,
                theta: _,
                q: _,
                lo: _,
                hi: _,
                limits: _,
                z,
                plan,
                plan_age,
                applied,
            } = self;
            z.visit_state(v);
            slice(plan, v);
            plan_age.visit_state(v);
            applied.visit_state(v);
            slice(&mut admm.x, v);
            slice(&mut admm.z, v);
            slice(&mut admm.y, v);
            v.u32(&mut admm.rung);
            if let Some((_, admm)) = felt {
                slice(&mut admm.x, v);
                slice(&mut admm.z, v);
                slice(&mut admm.y, v);
                v.u32(&mut admm.rung);
            }
        }
    }

    impl VisitState for Mpc {
        fn visit_state(&mut self, v: &mut dyn StateVisitor) {
            let Mpc {
                surge_pitch,
                sway_roll,
                heave,
                yaw,
                sample_period: _,
                max_iterations: _,
                fraction: _,
                fd301: _,
                since_solve,
                started,
                stats,
                demand,
                lookahead: _,
            } = self;
            surge_pitch.visit_state(v);
            sway_roll.visit_state(v);
            heave.visit_state(v);
            yaw.visit_state(v);
            for s in since_solve.iter_mut() {
                s.visit_state(v);
            }
            started.visit_state(v);
            let Stats {
                solves,
                fallbacks,
                capped,
                max_iterations,
                max_step_iterations,
            } = stats;
            for c in [solves, fallbacks, capped] {
                let mut lo = *c as u32;
                let mut hi = (*c >> 32) as u32;
                v.u32(&mut lo);
                v.u32(&mut hi);
                *c = u64::from(lo) | (u64::from(hi) << 32);
            }
            v.u32(max_iterations);
            v.u32(max_step_iterations);
            demand.visit_state(v);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::test_support::Defaults;
    use std::collections::HashMap;

    const DEG: f64 = std::f64::consts::PI / 180.0;

    fn input(f: [f64; 3], w: [f64; 3]) -> VehicleMotion {
        VehicleMotion {
            specific_force: Vector3::from(f),
            angular_velocity: Vector3::from(w),
        }
    }

    /// step4 (docs/interface.md): f_x = 4 m/s² on [1 s, 21 s), `t_end` s, dt = 1 ms.
    fn step4(m: &mut Mpc, t_end: f64) -> Vec<PlatformDemand> {
        (0..(t_end * 1e3).round() as usize)
            .map(|k| {
                let t = (k as f64 + 0.5) * 1e-3;
                let fx = if (1.0..21.0).contains(&t) { 4.0 } else { 0.0 };
                m.step(&input([fx, 0.0, -GRAVITY], [0.0; 3]), 1e-3)
            })
            .collect()
    }

    /// A small deterministic generator (xorshift) for the adversarial inputs.
    struct Rng(u64);
    impl Rng {
        fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            lo + (hi - lo) * (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    #[test]
    fn blocks_are_whole_sample_periods_growing_from_one() {
        let tau = block_lengths(0.01, 2.5, 34);
        assert_eq!(tau.len(), 34);
        assert!((tau[0] - 0.01).abs() < 1e-15);
        assert!((tau.iter().sum::<f64>() - 2.5).abs() < 1e-12);
        for w in tau.windows(2) {
            assert!(w[1] >= w[0] - 1e-12, "{tau:?}");
        }
        for t in &tau {
            let m = t / 0.01;
            assert!((m - m.round()).abs() < 1e-9 && m >= 1.0 - 1e-9);
        }
        // As many blocks as samples: all of one sample.
        assert!(
            block_lengths(0.01, 0.1, 10)
                .iter()
                .all(|t| (t - 0.01).abs() < 1e-15)
        );
    }

    #[test]
    fn the_constraint_map_and_its_transpose_agree() {
        let m = Mpc::new(&Defaults::new()).unwrap();
        let map = &m.surge_pitch.map;
        let mut rng = Rng(7);
        let x: Vec<f64> = (0..map.cols()).map(|_| rng.uniform(-1.0, 1.0)).collect();
        let y: Vec<f64> = (0..map.rows()).map(|_| rng.uniform(-1.0, 1.0)).collect();
        let (mut ax, mut aty) = (vec![0.0; map.rows()], vec![0.0; map.cols()]);
        map.apply(&x, &mut ax);
        map.apply_t(&y, &mut aty);
        let lhs: f64 = ax.iter().zip(&y).map(|(a, b)| a * b).sum();
        let rhs: f64 = aty.iter().zip(&x).map(|(a, b)| a * b).sum();
        assert!(
            (lhs - rhs).abs() < 1e-12 * lhs.abs().max(1.0),
            "{lhs} {rhs}"
        );
    }

    #[test]
    fn a_forward_acceleration_surges_forward_and_tilts_nose_up() {
        // Aerospace axes: a sustained forward specific force is cued by positive pitch (nose
        // up, the head feels +g·sinθ forward) and an onset surge forwards.
        let mut m = Mpc::new(&Defaults::new()).unwrap();
        let run = step4(&mut m, 6.0);
        let d = run[2000];
        assert!(d.position.x > 0.05 && d.velocity.x > 0.0, "{d:?}");
        assert!(d.attitude.y > 1.0 * DEG, "{d:?}");
        assert!(run.iter().all(|d| d.attitude.y >= -1e-9));
        // Sideways: a rightward force is cued by a negative roll (f_y = −g sinφ) and a
        // rightward sway.
        let mut m = Mpc::new(&Defaults::new()).unwrap();
        let mut d = PlatformDemand::default();
        for _ in 0..3000 {
            d = m.step(&input([0.0, 3.0, -GRAVITY], [0.0; 3]), 1e-3);
        }
        assert!(d.attitude.x < -DEG && d.position.y > 0.0, "{d:?}");
        // Down: heave follows; a yaw rate is reproduced by a yaw rate.
        let mut m = Mpc::new(&Defaults::new()).unwrap();
        for _ in 0..300 {
            d = m.step(&input([0.0, 0.0, -GRAVITY + 2.0], [0.0, 0.0, 0.3]), 1e-3);
        }
        assert!(d.velocity.z > 0.0 && d.attitude_rate.z > 0.0, "{d:?}");
    }

    /// Checks every step of `run` against the planned limits (with the solver's accepted
    /// residual), and returns the largest ratio |value| / planned limit per quantity.
    fn check_envelope(m: &Mpc, run: &[PlatformDemand]) -> f64 {
        let lims = [
            m.surge_pitch.limits[0],
            m.sway_roll.limits[0],
            m.heave.limits[0],
            m.sway_roll.limits[1],
            m.surge_pitch.limits[1],
            m.yaw.limits[0],
        ];
        let mut worst: f64 = 0.0;
        let tol = 1.0 + ACCEPT_RESIDUAL;
        for (k, d) in run.iter().enumerate() {
            let pos = [
                d.position.x,
                d.position.y,
                d.position.z,
                d.attitude.x,
                d.attitude.y,
                d.attitude.z,
            ];
            let vel = [
                d.velocity.x,
                d.velocity.y,
                d.velocity.z,
                d.attitude_rate.x,
                d.attitude_rate.y,
                d.attitude_rate.z,
            ];
            for i in 0..6 {
                let (l, v) = (lims[i].position, lims[i].velocity);
                assert!(pos[i].is_finite() && vel[i].is_finite());
                assert!(
                    pos[i].abs() <= tol * l + 1e-9,
                    "step {k} axis {i}: {} > {l}",
                    pos[i]
                );
                assert!(
                    vel[i].abs() <= tol * v + 1e-9,
                    "step {k} axis {i}: rate {} > {v}",
                    vel[i]
                );
                if l > 0.0 {
                    worst = worst.max(pos[i].abs() / l).max(vel[i].abs() / v);
                }
            }
        }
        worst
    }

    fn adversarial(m: &mut Mpc, seed: u64, seconds: f64) -> Vec<PlatformDemand> {
        let mut rng = Rng(seed);
        let mut u = input([0.0, 0.0, -GRAVITY], [0.0; 3]);
        (0..(seconds * 1e3) as usize)
            .map(|k| {
                if k % 700 == 0 {
                    let big = rng.uniform(0.0, 1.0) < 0.3;
                    let a = if big { 30.0 } else { 6.0 };
                    u = input(
                        [
                            rng.uniform(-a, a),
                            rng.uniform(-a, a),
                            -GRAVITY + rng.uniform(-a, a),
                        ],
                        [
                            rng.uniform(-1.0, 1.0),
                            rng.uniform(-1.0, 1.0),
                            rng.uniform(-2.0, 2.0),
                        ],
                    );
                }
                m.step(&u, 1e-3)
            })
            .collect()
    }

    #[test]
    fn the_plan_keeps_to_its_limits_on_every_step_of_adversarial_input() {
        for (fd301, seed) in [(false, 1), (false, 2), (true, 3)] {
            let src = Defaults::new().with("fd301.enabled", f64::from(u8::from(fd301)));
            let mut m = Mpc::new(&src).unwrap();
            let run = adversarial(&mut m, seed, 60.0);
            let worst = check_envelope(&m, &run);
            let st = m.stats();
            println!("fd301 {fd301}: worst |value|/planned limit {worst:.4}, {st:?}");
            assert!(
                worst > 0.9,
                "the input should drive the plan to its limits: {worst}"
            );
            if fd301 {
                // Locked axes stay at neutral exactly.
                for d in &run {
                    assert_eq!((d.position.x, d.position.y, d.attitude.z), (0.0, 0.0, 0.0));
                }
            }
        }
    }

    #[test]
    fn the_groups_solve_staggered_once_per_sample_period() {
        let mut m = Mpc::new(&Defaults::new()).unwrap();
        let u = input([2.0, 1.0, -GRAVITY + 0.5], [0.1, 0.1, 0.2]);
        m.step(&u, 1e-3);
        assert_eq!(
            m.stats().solves,
            4,
            "all four groups plan at the first step"
        );
        // Then one group at a time, each once per 10 ms: at steps 3 (heave), 5 (sway+roll),
        // 8 (yaw), 10 (surge+pitch) of every period.
        let mut solved_at = Vec::new();
        for k in 1..=40 {
            let before = m.stats().solves;
            m.step(&u, 1e-3);
            let n = m.stats().solves - before;
            assert!(n <= 1, "step {k}: {n} solves");
            if n == 1 {
                solved_at.push(k % 10);
            }
        }
        assert_eq!(solved_at, [3, 5, 8, 0].repeat(4));
        assert!(m.stats().max_step_iterations <= m.stats().max_iterations);
        // A sample period of one internal step: no staggering possible, all four every step.
        let mut m = Mpc::new(&Defaults::new().with(names::SAMPLE_PERIOD, 0.001)).unwrap();
        for k in 1..=5u64 {
            m.step(&u, 1e-3);
            assert_eq!(m.stats().solves, 4 * k);
        }
    }

    /// docs/interface.md "Reproduction settings": every platform position and velocity limit
    /// 100, every acceleration limit 10⁴, `tilt.rateLimit` 100 rad/s.
    fn reproduction_settings() -> Defaults {
        let mut src = Defaults::new().with(names::TILT_RATE_LIMIT, 100.0);
        for ax in ["surge", "sway", "heave", "roll", "pitch", "yaw"] {
            src = src
                .with(&format!("platform.limit.{ax}"), 100.0)
                .with(&format!("platform.limit.velocity.{ax}"), 100.0)
                .with(&format!("platform.limit.acceleration.{ax}"), 1e4);
        }
        src
    }

    #[test]
    fn step4_under_the_reproduction_settings_does_not_chatter() {
        // With the input scale at the opened acceleration limit (7500 rad/s² planned) the
        // pitch rows were 10⁵ times the others, the ADMM did not converge and the pitch
        // chattered between ±2° from block to block (427 °/s, 599 sign changes of the pitch
        // acceleration between 10 ms blocks, 12 % fallbacks; now 22 °/s, 30, none).
        let mut m = Mpc::new(&reproduction_settings()).unwrap();
        let run = step4(&mut m, 25.0);
        let rate: Vec<f64> = run.iter().map(|d| d.attitude_rate.y).collect();
        let max_rate = rate.iter().fold(0.0f64, |a, r| a.max(r.abs()));
        // The pitch acceleration of each 10 ms block (the plan holds it over the block).
        let acc: Vec<f64> = rate
            .chunks_exact(10)
            .map(|c| (c[9] - c[0]) / 9e-3)
            .collect();
        let significant: Vec<f64> = acc.into_iter().filter(|a| a.abs() > 1e-3).collect();
        let flips = significant
            .windows(2)
            .filter(|w| w[0].signum() != w[1].signum())
            .count();
        let st = m.stats();
        println!(
            "reproduction step4: max pitch rate {:.2} deg/s, {flips} sign changes of the block pitch acceleration, {st:?}",
            max_rate / DEG
        );
        // The pitch is bounded at asin(F_t/g) = 3.2°: a smooth cue tilts there and back in
        // about a second each way.
        assert!(
            run.iter().any(|d| d.attitude.y > 2.0 * DEG),
            "the tilt is used"
        );
        assert!(max_rate < 0.5, "pitch rate {:.1} deg/s", max_rate / DEG);
        assert!(flips < 100, "{flips} sign changes");
        assert!(st.fallbacks * 100 < st.solves, "{st:?}");
    }

    #[test]
    fn non_finite_input_and_step_give_a_finite_demand() {
        let mut m = Mpc::new(&Defaults::new()).unwrap();
        step4(&mut m, 2.0);
        let last = *m.demand();
        assert_eq!(
            m.step(&input([1.0, 0.0, -GRAVITY], [0.0; 3]), f64::NAN),
            last
        );
        for _ in 0..100 {
            let d = m.step(
                &input([f64::NAN, f64::INFINITY, -GRAVITY], [f64::NAN; 3]),
                1e-3,
            );
            assert!(
                d.position
                    .iter()
                    .chain(d.attitude.iter())
                    .all(|x| x.is_finite())
            );
        }
    }

    #[test]
    fn reduced_limits_bring_the_plan_inside() {
        let mut m = Mpc::new(&Defaults::new()).unwrap();
        step4(&mut m, 4.0);
        assert!(m.demand().position.x > 0.5);
        let src = Defaults::new().with("platform.limit.surge", 0.4);
        m.retune(&src).unwrap();
        let run: Vec<_> = (0..3000)
            .map(|_| m.step(&input([4.0, 0.0, -GRAVITY], [0.0; 3]), 1e-3))
            .collect();
        check_envelope(&m, &run);
        assert!(m.demand().position.x.abs() <= 0.75 * 0.4 * (1.0 + ACCEPT_RESIDUAL));
    }

    #[test]
    fn bad_parameters_are_refused_with_their_name() {
        for (name, v) in [
            (names::SAMPLE_PERIOD, 0.0),
            (names::HORIZON, f64::NAN),
            (names::BLOCKS, 0.0),
            (names::LIMIT_FRACTION, 1.5),
            (names::W_FORCE, -1.0),
            (names::RHO, 0.0),
        ] {
            let e = Mpc::new(&Defaults::new().with(name, v)).unwrap_err();
            assert!(e.name.contains(name), "{name}: {e}");
        }
        // Fewer samples in the horizon than blocks.
        let e = Mpc::new(&Defaults::new().with(names::HORIZON, 0.1)).unwrap_err();
        assert!(e.name.contains(names::HORIZON), "{e}");
        // All weights 0: no curvature.
        let mut src = Defaults::new();
        for n in [
            names::W_PERCEIVED_FORCE,
            names::W_PERCEIVED_RATE,
            names::W_FORCE,
            names::W_RATE,
            names::W_POSITION,
            names::W_VELOCITY,
            names::W_ANGLE,
            names::W_ANGLE_RATE,
            names::W_ACCELERATION,
            names::W_ANGULAR_ACCELERATION,
            names::W_JERK,
            names::W_ANGULAR_JERK,
        ] {
            src = src.with(n, 0.0);
        }
        assert!(Mpc::new(&src).is_err());
    }

    /// The cost of a group's plan `u` (physical inputs per block) from its state with the
    /// block references `refs` (`refs[k·nr + c]`), by direct simulation of the discretised
    /// model block by block — the formula of the module documentation, independently of the
    /// condensation.
    fn simulated_cost<const NZ: usize, const NW: usize, const NY: usize>(
        g: &Group<NZ, NW, NY>,
        w: &GroupWeights,
        ts: f64,
        refs: &[f64],
        u: &[f64],
    ) -> f64 {
        let nd = g.nd;
        let mut z = g.z;
        let mut j = 0.0;
        let mut prev_u = [g.applied[0], g.applied[1]];
        let mut prev_tau = ts;
        let nr = NW - nd;
        for (k, &t) in g.map.tau.iter().enumerate() {
            let mut wv = SVector::<f64, NW>::zeros();
            for d in 0..nd {
                wv[d] = u[k * nd + d];
            }
            for c in 0..nr {
                wv[nd + c] = refs[k * nr + c];
            }
            let y = g.model.discretize(t).step(&mut z, &wv);
            for i in 0..NY {
                j += t / g.horizon * w.outputs[i] * y[i] * y[i];
            }
            for d in 0..nd {
                let du = u[k * nd + d] - prev_u[d];
                j += t / g.horizon * w.effort[d] * wv[d] * wv[d];
                j += w.jerk[d] * du * du / (g.horizon * 0.5 * (t + prev_tau));
                prev_u[d] = u[k * nd + d];
            }
            prev_tau = t;
        }
        j
    }

    /// The block references without preview, independently of the group's tables: r times
    /// the mean of e^{−t/τ_r} over each block.
    fn decayed<const NZ: usize, const NW: usize, const NY: usize>(
        g: &Group<NZ, NW, NY>,
        r: &[f64],
        tau_r: f64,
    ) -> Vec<f64> {
        let mut out = Vec::new();
        for (k, &t) in g.map.tau.iter().enumerate() {
            let t0 = g.start[k];
            let decay = tau_r * (math::exp(-t0 / tau_r) - math::exp(-(t0 + t) / tau_r)) / t;
            out.extend(r.iter().map(|rc| rc * decay));
        }
        out
    }

    #[test]
    fn the_unconstrained_solution_is_the_least_squares_one() {
        // Limits far away: no constraint is active, and the plan must minimise the cost
        // itself. The least-squares solution is computed from the simulated cost alone (a
        // quadratic: its gradient and Hessian by exact central differences), not from the
        // condensed matrices.
        let src = Defaults::new()
            .with("platform.limit.surge", 1000.0)
            .with("platform.limit.velocity.surge", 1000.0)
            .with("platform.limit.acceleration.surge", 10000.0)
            .with("platform.limit.pitch", 1000.0)
            .with("platform.limit.velocity.pitch", 1000.0)
            .with("platform.limit.acceleration.pitch", 10000.0)
            .with("tilt.rateLimit", 1000.0)
            .with(names::MAX_ITERATIONS, 100_000.0)
            .with(names::TOLERANCE, 1e-13)
            // a well-conditioned cost: the solver's accuracy is what is tested here
            .with(names::W_RATE, 1.0)
            .with(names::W_FORCE, 4.0)
            .with(names::TILT_MAX_FORCE, GRAVITY);
        let mut m = Mpc::new(&src).unwrap();
        // A state with motion in every part of the model, then one solve.
        for k in 0..1500 {
            let fx = if k < 700 { 3.0 } else { -1.0 };
            m.step(&input([fx, 0.0, -GRAVITY], [0.0, 0.05, 0.0]), 1e-3);
        }
        let g = &mut m.surge_pitch;
        let r = [2.0, 0.1];
        let (o, taken) = g.solve(&r, None, 100_000);
        assert!(o.converged && taken, "{o:?}");
        let d = &src;
        let wo = [
            d.real(names::W_PERCEIVED_FORCE),
            d.real(names::W_PERCEIVED_RATE),
            d.real(names::W_FORCE),
            d.real(names::W_RATE),
            d.real(names::W_POSITION),
            d.real(names::W_VELOCITY),
            d.real(names::W_ANGLE),
            d.real(names::W_ANGLE_RATE),
        ];
        let we = [
            d.real(names::W_ACCELERATION),
            d.real(names::W_ANGULAR_ACCELERATION),
        ];
        let wj = [d.real(names::W_JERK), d.real(names::W_ANGULAR_JERK)];
        let w = GroupWeights {
            outputs: &wo,
            effort: &we,
            jerk: &wj,
        };
        let (ts, tau_r) = (
            d.real(names::SAMPLE_PERIOD),
            d.real(names::REFERENCE_TIME_CONSTANT),
        );
        let n = g.plan.len();
        let h = 1.0;
        let zero = vec![0.0; n];
        let refs = decayed(g, &r, tau_r);
        let cost = |u: &[f64]| simulated_cost(g, &w, ts, &refs, u);
        let j0 = cost(&zero);
        let mut grad = DMatrix::<f64>::zeros(n, 1);
        let mut hess = DMatrix::<f64>::zeros(n, n);
        let mut e = zero.clone();
        for i in 0..n {
            e[i] = h;
            let jp = cost(&e);
            e[i] = -h;
            let jm = cost(&e);
            e[i] = 0.0;
            grad[i] = (jp - jm) / (2.0 * h);
            hess[(i, i)] = (jp - 2.0 * j0 + jm) / (h * h);
        }
        for i in 0..n {
            for k in 0..i {
                e[i] = h;
                e[k] = h;
                let jpp = cost(&e);
                e[k] = -h;
                let jpm = cost(&e);
                e[i] = -h;
                let jmm = cost(&e);
                e[k] = h;
                let jmp = cost(&e);
                e[i] = 0.0;
                e[k] = 0.0;
                let v = (jpp - jpm - jmp + jmm) / (4.0 * h * h);
                hess[(i, k)] = v;
                hess[(k, i)] = v;
            }
        }
        let ls = hess
            .clone()
            .cholesky()
            .expect("positive definite")
            .solve(&(-grad));
        let ours = DMatrix::from_column_slice(n, 1, &g.plan);
        let rel = (&ours - &ls).norm() / ls.norm();
        println!(
            "unconstrained: |u - u_ls| / |u_ls| = {rel:.3e}, {} iterations",
            o.iterations
        );
        assert!(rel < 1e-6, "{rel}");
        assert!(ls.norm() > 0.1, "a non-trivial plan: {}", ls.norm());
    }

    /// A preview of f_x = 1 + sin t, ω_y = 0.02 t, f_y = 0.5 t, ω_x = cos(2t), heave
    /// f_z = −g + 0.3 t, yaw ω_z = 0.1 − 0.05 t, sampled every 20 ms on [0, t_end].
    fn smooth_table(t_end: f64) -> Table {
        let n = (t_end / 0.02).round() as usize + 1;
        let time: Vec<f64> = (0..n).map(|i| i as f64 * 0.02).collect();
        let s: Vec<_> = time
            .iter()
            .map(|&t| {
                input(
                    [1.0 + math::sin(t), 0.5 * t, -GRAVITY + 0.3 * t],
                    [math::cos(2.0 * t), 0.02 * t, 0.1 - 0.05 * t],
                )
            })
            .collect();
        Table::new(time, &s).unwrap()
    }

    /// q = κ·s_i·∂J/∂u_i at u = 0, J the simulated cost of the block references `refs`
    /// (a quadratic: its gradient by exact central differences).
    fn check_linear_term<const NZ: usize, const NW: usize, const NY: usize>(
        g: &Group<NZ, NW, NY>,
        w: &GroupWeights,
        ts: f64,
        refs: &[f64],
    ) -> f64 {
        let n = g.q.len();
        let mut e = vec![0.0; n];
        let mut worst = 0.0f64;
        let scale = g.q.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        assert!(scale > 1e-6, "a non-trivial linear term");
        for i in 0..n {
            e[i] = 1.0;
            let jp = simulated_cost(g, w, ts, refs, &e);
            e[i] = -1.0;
            let jm = simulated_cost(g, w, ts, refs, &e);
            e[i] = 0.0;
            let grad = (jp - jm) / 2.0;
            let want = g.cost_scale * g.map.input_scale[i % g.nd] * grad;
            worst = worst.max((g.q[i] - want).abs() / scale);
        }
        worst
    }

    #[test]
    fn the_linear_term_is_that_of_the_block_references_with_and_without_preview() {
        // A random state of every part of the model, a random applied input, random present
        // references; the linear term of the condensed QP against the simulated cost.
        let src = Defaults::new();
        let mut m = Mpc::new(&src).unwrap();
        let (ts, tau_r) = (
            src.real(names::SAMPLE_PERIOD),
            src.real(names::REFERENCE_TIME_CONSTANT),
        );
        let d = &src;
        let wo = [
            d.real(names::W_PERCEIVED_FORCE),
            d.real(names::W_PERCEIVED_RATE),
            d.real(names::W_FORCE),
            d.real(names::W_RATE),
            d.real(names::W_POSITION),
            d.real(names::W_VELOCITY),
            d.real(names::W_ANGLE),
            d.real(names::W_ANGLE_RATE),
        ];
        let we = [
            d.real(names::W_ACCELERATION),
            d.real(names::W_ANGULAR_ACCELERATION),
        ];
        let wj = [d.real(names::W_JERK), d.real(names::W_ANGULAR_JERK)];
        let w = GroupWeights {
            outputs: &wo,
            effort: &we,
            jerk: &wj,
        };
        let mut rng = Rng(11);
        let g = &mut m.surge_pitch;
        for i in 0..8 {
            g.z[i] = rng.uniform(-0.3, 0.3);
        }
        g.applied = [rng.uniform(-1.0, 1.0), rng.uniform(-0.1, 0.1)];
        let r = [rng.uniform(-3.0, 3.0), rng.uniform(-0.2, 0.2)];
        // Without preview: r times the block means of e^{−t/τ_r} (the QP of before the
        // preview, whose golden copy mpc_qp_matches_clarabel checks too).
        g.solve(&r, None, 1);
        let refs = decayed(g, &r, tau_r);
        let worst = check_linear_term(g, &w, ts, &refs);
        println!("no preview: worst |q - q_simulated| / max|q| = {worst:.2e}");
        assert!(worst < 1e-9, "{worst}");
        // The same q from the preview's columns given r·decay_k as block references (the
        // layout of a preview) as from the columns of the decaying reference.
        let np = g.theta.len();
        let mut theta = g.theta.clone();
        theta[8] = 0.0;
        theta[9] = 0.0;
        theta[12..].copy_from_slice(&refs);
        let worst =
            g.q.iter()
                .zip(g.m_theta.chunks_exact(np))
                .map(|(q, row)| (q - row.iter().zip(&theta).map(|(a, b)| a * b).sum::<f64>()).abs())
                .fold(0.0, f64::max);
        let scale = g.q.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        println!(
            "decaying vs block columns: worst |Δq| / max|q| = {:.2e}",
            worst / scale
        );
        assert!(worst < 1e-12 * scale, "{worst}");
        // With a preview from t = 0.7: p_k + (r − p(now))·decay_k, the table ending inside
        // the horizon (2 s), so the held part is in the test too.
        let table = smooth_table(2.0);
        let mut ahead = Lookahead::new(&g.map.tau, tau_r);
        let t = 0.7;
        ahead.fill(&table, t);
        g.solve(&r, Some(&ahead), 1);
        let now = table.at(t).unwrap();
        let mut refs = Vec::new();
        for (k, &tk) in g.map.tau.iter().enumerate() {
            let (a, b) = (t + g.start[k], t + g.start[k] + tk);
            let decay = tau_r * (math::exp(-(a - t) / tau_r) - math::exp(-(b - t) / tau_r)) / tk;
            // the block mean: the table's own over the known part, by a fine Riemann sum of
            // the held exponential past its end
            let known = b.min(2.0);
            let mut sum = 0.0;
            if a < known {
                sum += table.mean(a, known).unwrap().specific_force.x * (known - a);
            }
            let (steps, from) = (20_000, a.max(2.0));
            let last = table.at(2.0).unwrap().specific_force.x;
            if b > from {
                let h = (b - from) / steps as f64;
                for j in 0..steps {
                    let s = from + (j as f64 + 0.5) * h;
                    sum += last * math::exp(-(s - 2.0) / tau_r) * h;
                }
            }
            let p_fx = sum / tk;
            let p_wy = {
                let mut sum = 0.0;
                if a < known {
                    sum += table.mean(a, known).unwrap().angular_velocity.y * (known - a);
                }
                if b > from {
                    let last = table.at(2.0).unwrap().angular_velocity.y;
                    sum += last
                        * tau_r
                        * (math::exp(-(from - 2.0) / tau_r) - math::exp(-(b - 2.0) / tau_r));
                }
                sum / tk
            };
            refs.push(p_fx + (r[0] - now.specific_force.x) * decay);
            refs.push(p_wy + (r[1] - now.angular_velocity.y) * decay);
        }
        let worst = check_linear_term(g, &w, ts, &refs);
        println!("preview: worst |q - q_simulated| / max|q| = {worst:.2e}");
        assert!(worst < 1e-7, "{worst}");
        // The preview changes the problem.
        let with = g.q.clone();
        g.solve(&r, None, 1);
        let diff = with
            .iter()
            .zip(&g.q)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(diff > 1e-3, "{diff}");
    }

    #[test]
    fn a_preview_ending_inside_the_horizon_falls_back_without_a_jump() {
        // The problems (linear term and bounds) just before and just after the end of the
        // table are the same, and from the end on they are those without preview.
        let src = Defaults::new();
        let mut m = Mpc::new(&src).unwrap();
        step4(&mut m, 1.5);
        let tau_r = src.real(names::REFERENCE_TIME_CONSTANT);
        let table = smooth_table(2.0);
        let g = &mut m.surge_pitch;
        let r = [3.0, 0.05];
        let mut ahead = Lookahead::new(&g.map.tau, tau_r);
        let mut theta = |t: f64, preview: bool| {
            ahead.fill(&table, t);
            g.solve(&r, preview.then_some(&ahead), 1);
            (g.q.clone(), g.lo.clone(), g.hi.clone())
        };
        let (before, lo_b, hi_b) = theta(2.0 - 1e-7, true);
        let (after, lo_a, hi_a) = theta(2.0 + 1e-7, true);
        let (none, lo_n, hi_n) = theta(2.0 + 1e-7, false);
        let gap = |x: &[f64], y: &[f64]| {
            x.iter()
                .zip(y)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
        };
        println!(
            "across the end: q {:.2e}, bounds {:.2e}; after vs none {:.2e}",
            gap(&before, &after),
            gap(&lo_b, &lo_a).max(gap(&hi_b, &hi_a)),
            gap(&after, &none)
        );
        assert!(gap(&before, &after) < 1e-5);
        assert!(gap(&lo_b, &lo_a).max(gap(&hi_b, &hi_a)) < 1e-5);
        assert!(gap(&after, &none) < 1e-12 && gap(&lo_a, &lo_n).max(gap(&hi_a, &hi_n)) < 1e-12);
        assert!(before.iter().any(|x| x.abs() > 0.01));
        // Well before the end it is another problem.
        let (early, _, _) = theta(1.0, true);
        assert!(gap(&early, &none) > 0.1);
    }

    // --- Golden test: one QP solved by an independent solver (tools/mpc_qp_reference.py) ---

    const PROBLEM: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/mpc_qp_problem.txt");
    const REFERENCE: &str = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/mpc_qp_clarabel.txt"
    );

    /// The configuration of the golden problem, every mpc parameter given (so that a change
    /// of the defaults does not invalidate the data).
    fn golden_source() -> Defaults {
        Defaults::new()
            .with(names::SAMPLE_PERIOD, 0.01)
            .with(names::HORIZON, 2.5)
            .with(names::BLOCKS, 34.0)
            .with(names::LIMIT_FRACTION, 0.75)
            .with(names::REFERENCE_TIME_CONSTANT, 1.0)
            .with(names::W_PERCEIVED_FORCE, 1.0)
            .with(names::W_PERCEIVED_RATE, 1.0)
            .with(names::W_FORCE, 4.0)
            .with(names::W_RATE, 1.0)
            .with(names::W_POSITION, 0.5)
            .with(names::W_VELOCITY, 0.5)
            .with(names::W_ANGLE, 0.1)
            .with(names::W_ANGLE_RATE, 0.1)
            .with(names::W_YAW, 100.0)
            .with(names::W_ACCELERATION, 0.01)
            .with(names::W_ANGULAR_ACCELERATION, 0.01)
            .with(names::W_JERK, 1e-4)
            .with(names::W_ANGULAR_JERK, 1e-4)
            .with(names::TILT_MAX_FORCE, 0.6)
            .with(names::RHO, 0.1)
            .with(names::TOLERANCE, 1e-13)
            .with(names::MAX_ITERATIONS, 100_000.0)
    }

    fn write_blocks(blocks: &[(&str, usize, usize, &[f64])]) -> String {
        let mut s = String::from(
            "# One surge+pitch QP of the mpc washout (src/washout/mpc.rs, test mpc_qp_matches_clarabel), step4 at t = 1.5 s:\n\
             # minimise 1/2 x'Px + q'x subject to l <= A x <= u; x_ours is the in-crate ADMM solution.\n\
             # Blocks: a line `name rows cols`, then the rows. Written by `MOTION_CUEING_WRITE_MPC_QP=1 cargo test --lib mpc_qp`.\n",
        );
        for (name, r, c, data) in blocks {
            s += &format!("{name} {r} {c}\n");
            for i in 0..*r {
                let row: Vec<String> = (0..*c)
                    .map(|j| match data[i * c + j] {
                        0.0 => "0".to_string(),
                        v => format!("{v:.17e}"),
                    })
                    .collect();
                s += &row.join(" ");
                s.push('\n');
            }
        }
        s
    }

    fn parse_blocks(text: &str) -> HashMap<String, Vec<f64>> {
        let mut out = HashMap::new();
        let mut lines = text
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty() && !l.starts_with('#'));
        while let Some(head) = lines.next() {
            let h: Vec<&str> = head.split_whitespace().collect();
            let (r, c): (usize, usize) = (h[1].parse().unwrap(), h[2].parse().unwrap());
            let mut v = Vec::with_capacity(r * c);
            for _ in 0..r {
                v.extend(
                    lines
                        .next()
                        .unwrap()
                        .split_whitespace()
                        .map(|x| x.parse::<f64>().unwrap()),
                );
            }
            assert_eq!(v.len(), r * c, "block {}", h[0]);
            out.insert(h[0].to_string(), v);
        }
        out
    }

    #[test]
    fn mpc_qp_matches_clarabel() {
        let mut m = Mpc::new(&golden_source()).unwrap();
        // step4 up to 1.5 s: surge near its limit and the tilt rate at its limit, so that
        // constraints are active.
        step4(&mut m, 1.5);
        let g = &mut m.surge_pitch;
        let (o, taken) = g.solve(&[4.0, 0.0], None, 100_000);
        assert!(o.converged && taken, "{o:?}");
        let (n, rows) = (g.map.cols(), g.map.rows());
        let mut a = vec![0.0; rows * n];
        let mut e = vec![0.0; n];
        let mut col = vec![0.0; rows];
        for j in 0..n {
            e.fill(0.0);
            e[j] = 1.0;
            g.map.apply(&e, &mut col);
            for i in 0..rows {
                a[i * n + j] = col[i];
            }
        }
        let x = g.admm.x.clone();
        let mut ax = vec![0.0; rows];
        g.map.apply(&x, &mut ax);
        let active = (0..rows)
            .filter(|&i| ax[i] >= g.hi[i] - 1e-7 || ax[i] <= g.lo[i] + 1e-7)
            .count();
        println!(
            "golden QP: n = {n}, m = {rows}, {active} active rows, {} iterations",
            o.iterations
        );
        assert!(
            active >= 5,
            "the golden problem should have active constraints: {active}"
        );
        if std::env::var("MOTION_CUEING_WRITE_MPC_QP").as_deref() == Ok("1") {
            let text = write_blocks(&[
                ("P", n, n, &g.admm_p()),
                ("q", n, 1, &g.q),
                ("A", rows, n, &a),
                ("l", rows, 1, &g.lo[..rows]),
                ("u", rows, 1, &g.hi[..rows]),
                ("x_ours", n, 1, &x),
            ]);
            std::fs::write(PROBLEM, text).unwrap();
            println!("wrote {PROBLEM}; now run tools/mpc_qp_reference.py");
        }
        let stored =
            parse_blocks(&std::fs::read_to_string(PROBLEM).expect("tests/data/mpc_qp_problem.txt"));
        let same = |name: &str, v: &[f64]| {
            let s = &stored[name];
            s.len() == v.len()
                && s.iter()
                    .zip(v)
                    .all(|(a, b)| (a - b).abs() <= 1e-12 * (1.0 + b.abs()))
        };
        assert!(
            same("P", &g.admm_p())
                && same("q", &g.q)
                && same("A", &a)
                && same("l", &g.lo[..rows])
                && same("u", &g.hi[..rows]),
            "the problem differs from the committed one: regenerate the data \
             (MOTION_CUEING_WRITE_MPC_QP=1, then tools/mpc_qp_reference.py)"
        );
        let reference = parse_blocks(
            &std::fs::read_to_string(REFERENCE).expect("tests/data/mpc_qp_clarabel.txt"),
        );
        let xr = &reference["x"];
        let num: f64 = x
            .iter()
            .zip(xr)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>()
            .sqrt();
        let den: f64 = xr.iter().map(|b| b * b).sum::<f64>().sqrt();
        println!(
            "golden QP: |x - x_clarabel| / |x_clarabel| = {:.3e}",
            num / den
        );
        assert!(num / den < 1e-6, "{}", num / den);
    }
}

/// A measurement, not a test (ignored; docs/performance.md quotes it): time per step and the
/// share of capped and fallen-back solves on the benchmark's moving input (`MPC_ADV=1`: ×8),
/// with `MPC_W=key=value,...` overriding `mpc.*` parameters. Run with
/// `cargo test --release --lib explore_bench -- --ignored --nocapture`.
#[cfg(test)]
mod explore_speed {
    use super::*;
    use crate::params::test_support::Defaults;

    #[test]
    #[ignore]
    fn explore_bench_input() {
        let spec = std::env::var("MPC_W").unwrap_or_default();
        let mut src = Defaults::new();
        for kv in spec.split(',').filter(|s| !s.is_empty()) {
            let (k, v) = kv.split_once('=').unwrap();
            src = src.with(&format!("mpc.{k}"), v.parse().unwrap());
        }
        let amp = [
            [0.6, 0.3],
            [1.0, 0.4],
            [0.5, 0.2],
            [0.08, 0.03],
            [0.06, 0.02],
            [0.15, 0.05],
        ];
        let cyc = [
            [2.0, 13.0],
            [3.0, 17.0],
            [5.0, 29.0],
            [4.0, 11.0],
            [3.0, 19.0],
            [1.0, 7.0],
        ];
        let mut m = Mpc::new(&src).unwrap();
        let n = 40_000;
        let mut single = Vec::with_capacity(n as usize);
        let t0 = std::time::Instant::now();
        for k in 0..n {
            let ts = std::time::Instant::now();
            let ph = 2.0 * std::f64::consts::PI * (k % 8192) as f64 / 8192.0;
            let u: Vec<f64> = (0..6)
                .map(|j| {
                    amp[j][0] * math::sin(cyc[j][0] * ph + 0.3 * j as f64)
                        + amp[j][1] * math::sin(cyc[j][1] * ph + 0.7 * j as f64)
                })
                .collect();
            let g = if std::env::var("MPC_ADV").is_ok() {
                8.0
            } else {
                1.0
            };
            let v = VehicleMotion {
                specific_force: Vector3::new(g * u[0], g * u[1], g * u[2] - GRAVITY),
                angular_velocity: Vector3::new(g * u[3], g * u[4], g * u[5]),
            };
            m.step(&v, 1e-3);
            single.push(ts.elapsed().as_secs_f64() * 1e6);
        }
        let el = t0.elapsed();
        let s = m.stats();
        single.sort_by(f64::total_cmp);
        let q = |p: f64| single[((single.len() - 1) as f64 * p).round() as usize];
        println!(
            "{spec}: {:?}/step, single step p99 {:.1} / p99.99 {:.1} / max {:.1} µs (wall time), capped {:.1} %, fallbacks {:.2} %, most iterations of a solve {} and of a step {}",
            el / n,
            q(0.99),
            q(0.9999),
            q(1.0),
            100.0 * s.capped as f64 / s.solves as f64,
            100.0 * s.fallbacks as f64 / s.solves as f64,
            s.max_iterations,
            s.max_step_iterations
        );
    }
}

#[cfg(test)]
mod explore_repro {
    use super::*;
    use crate::params::test_support::Defaults;

    #[test]
    #[ignore]
    fn explore_reproduction_step4() {
        let spec = std::env::var("MPC_W").unwrap_or_default();
        let mut src = Defaults::new().with("tilt.rateLimit", 100.0);
        for ax in ["surge", "sway", "heave", "roll", "pitch", "yaw"] {
            src = src
                .with(&format!("platform.limit.{ax}"), 100.0)
                .with(&format!("platform.limit.velocity.{ax}"), 100.0)
                .with(&format!("platform.limit.acceleration.{ax}"), 1e4);
        }
        for kv in spec.split(',').filter(|s| !s.is_empty()) {
            let (k, v) = kv.split_once('=').unwrap();
            src = src.with(&format!("mpc.{k}"), v.parse().unwrap());
        }
        let mut m = Mpc::new(&src).unwrap();
        let mut prev_rate = 0.0;
        let mut prev_acc_sign = 0.0;
        let (mut flips, mut max_rate, mut max_x, mut max_th) = (0, 0.0f64, 0.0f64, 0.0f64);
        for k in 0..30_000 {
            let t = (k as f64 + 0.5) * 1e-3;
            let fx = if (1.0..21.0).contains(&t) { 4.0 } else { 0.0 };
            let d = m.step(
                &VehicleMotion {
                    specific_force: Vector3::new(fx, 0.0, -GRAVITY),
                    angular_velocity: Vector3::zeros(),
                },
                1e-3,
            );
            let r = d.attitude_rate.y;
            let acc = (r - prev_rate) / 1e-3;
            if acc.abs() > 1e-6 {
                let s = acc.signum();
                if s != prev_acc_sign && prev_acc_sign != 0.0 {
                    flips += 1;
                }
                prev_acc_sign = s;
            }
            prev_rate = r;
            max_rate = max_rate.max(r.abs());
            max_x = max_x.max(d.position.x.abs());
            max_th = max_th.max(d.attitude.y.abs());
            if std::env::var("MPC_TRACE").is_ok() && k % 10 == 0 && k < 3000 {
                println!(
                    "{t:.3} x {:.4} th {:.5} thdot {:.5}",
                    d.position.x, d.attitude.y, r
                );
            }
        }
        println!(
            "{spec}: max pitch rate {:.2} deg/s, pitch-acc sign flips {flips}, max surge {max_x:.3} m, max pitch {:.3} deg, {:?}",
            max_rate * 180.0 / std::f64::consts::PI,
            max_th * 180.0 / std::f64::consts::PI,
            m.stats()
        );
    }
}
