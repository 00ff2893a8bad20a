//! Coordinated adaptive washout (Parrish, Dieudonne & Martin 1975; Reid & Nahon 1985;
//! [P] §2.2, Eqs 7–18; docs/algorithms.md §3).
//!
//! Frames and units: aerospace axes (x forward, y right, z down), SI, radians. Input: the
//! specific force f_A (m/s², body) and angular velocity ω_A (rad/s, body) of the vehicle —
//! or, for the CNS-based control, the CNS estimates of them, which need nothing special.
//! Output: the platform demand S_I (inertial, m), Ṡ_I, β_S = (φ_S, θ_S, ψ_S) and β̇_S.
//!
//! # Modes (docs/algorithms.md §3.1, errata §9.5)
//! With β_S the simulator attitude this algorithm commands (its own state),
//! `f_I = L_IS(β_S) f_A` and `a_I = f_I + g_I` (Reid–Nahon attitude feedback, §2.1), and the
//! vehicle Euler rates `β̇_A = T_S(β_S) ω_A`:
//! - pitch/surge: `S̈_x = λ_x a_I^x − d_x Ṡ_x − e_x S_x` (7), `θ̇_S = LIM(γ_x f_I^x) + δ_x θ̇_A` (8);
//! - roll/sway: `S̈_y = λ_y a_I^y − d_y Ṡ_y − e_y S_y`, `φ̇_S = −LIM(γ_y f_I^y) + δ_y φ̇_A`
//!   (the minus sign rolls the left wing down for a rightward f_y, docs/algorithms.md §1, §3.1);
//! - yaw: `ψ̇_S = δ_ψ ψ̇_A − k_ψ1 ∫ψ_S dt − k_ψ2 ψ_S` (13);
//! - heave: `S̈_z = λ_z a_I^z − k_z1 ∫S_z dt − k_z2 S_z − k_z3 Ṡ_z` (16, a_I^z for [P]'s a_I^x).
//!
//! LIM is the tilt-rate limit `tilt.rateLimit` (clip to ±R). A sustained f_x is captured by
//! the tilt when f_I^x → 0, i.e. tan θ_S = f_x/g: the pitch settles at atan(4/9.81) = 22.2°
//! for the paper's 4 m/s² step (§9.2).
//!
//! # Adaptation (Eqs 9–12, 14–15, 17–18; gradients of §3.2)
//! Each adaptive parameter p ∈ {λ_x, γ_x, δ_x, λ_y, γ_y, δ_y, δ_ψ, λ_z} follows the steepest
//! descent `ṗ = −G_p ∂J/∂p` of its mode's cost J_x, J_y, J_ψ, J_z (docs/algorithms.md §3.1). The
//! gradients use the **filtered sensitivities** of §3.2 (MIT rule: the filters
//! differentiated with the parameters frozen), integrated as states alongside the modes:
//! - σ_λ = ∂S/∂λ: `σ̈_λ = a_I − d σ̇_λ − e σ_λ` (2 states per axis);
//! - σ_γ = ∂θ_S/∂γ: `σ̇_γ = f_I^x − σ_γ/T_σ` (roll: `−f_I^y`), the forcing 0 while LIM
//!   saturates (1 state);
//! - σ_δ = ∂θ_S/∂δ: `σ̇_δ = θ̇_A − σ_δ/T_σ` (roll: φ̇_A) (1 state);
//! - yaw σ = ∂ψ_S/∂δ_ψ, `σ̇ = ψ̇_A − k_ψ1 ∫σ − k_ψ2 σ` (2 states);
//! - heave σ = ∂S_z/∂λ_z, `σ̈ = a_I^z − k_z1 ∫σ − k_z2 σ − k_z3 σ̇` (3 states).
//!
//! The plain-integral shortcut (σ_λ replaced by ∬a) diverges under a sustained input
//! (§3.2) and is not used.
//!
//! **Forgetting** (issue 23; an inference, not in [P]): the tilt sensitivities of [P] are
//! plain integrals, so they keep for ever what they once integrated, and an input that holds
//! f_I^x away from 0 for long (the CNS estimate's slowly fading rate after a spin, which the
//! δ term turns into a tilt the γ term must hold against) winds σ_γ up without bound; its
//! W_5 term (ρ W_5 θ_S σ_γ) then drove γ_y to 0 — the tilt loop opened, f_I^y stayed, σ_γ grew
//! further — and `cnsBased`, parked at 3° roll after a 1 s roll at −50 rad/s, went to 0.02°
//! instead of back to 3° (tests/python/test_return.py). Both tilt sensitivities therefore
//! forget with the time constant T_σ = [`SENSITIVITY_MEMORY`] = 30 s, the leak the exact
//! sensitivity has through f_I(θ_S) (below) made slow enough that the paper's step4 keeps its
//! published response (§9.0; measured: surge +0.1828/−0.1786 m against +0.1828/−0.1914 m
//! without it, γ_x down to 0.679 against 0.660; `cargo test --release --lib step4_reproduces`).
//!
//! **Neglected coupling** (as §3.2 prescribes, and as is customary): a_I depends on β_S, so
//! the specific-force error term of J_x also depends on γ and δ through θ_S; strictly
//! ∂J_x/∂γ would contain `−(a_I^x − S̈_x)(∂a_I^x/∂θ σ_γ − ∂S̈_x/∂γ)` with
//! `∂a_I^x/∂θ = −sin θ f_x + cos θ f_z` and a further sensitivity filter for ∂S̈/∂γ; likewise
//! σ_γ and σ_δ ignore that f_I^x itself depends on θ_S (which would make them leaky). Both
//! are dropped.
//!
//! # Bounds and guards (docs/algorithms.md §3.1, §10; all documented as inference)
//! - Projection: λ ∈ [0, λ_max], γ ∈ [0, γ_max], δ ∈ [0, 1] (λ_z shares λ_max). The vector
//!   field is projected (no outward rate at a bound) and the state is clipped after every
//!   step, so no input can drive a parameter out.
//! - Rate clamp: `|ṗ| ≤ (p_max − p_min)/T_sweep` (`adaptive.bound.sweepTime`). This bounds
//!   the gradient the adaptation sees, whatever the sensitivities are, and keeps the
//!   explicit integration well-behaved when a violent input makes the adaptation stiff.
//! - Attitude clamp: |φ_S|, |θ_S| ≤ `adaptive.bound.tiltMax` (< 90°, keeps T_S regular);
//!   while the clamp holds, the tilt sensitivities σ_γ, σ_δ are frozen like under LIM.
//! - Every other state is a stable linear filter (d, e, k_ψ2, k_z3 > 0, k_z2 k_z3 > k_z1)
//!   of bounded signals, or an integral of one (σ_γ, σ_δ, ∫ψ, ∫S_z, ∫σ_z: at most linear
//!   growth), so all states stay finite for finite inputs.
//! - A non-finite input is ignored (the state is held and the last demand returned).
//!
//! # Integration
//! The whole system is one explicit nonlinear ODE in 32 states (the modes are coupled
//! through L_IS(β_S)). Each call integrates it with the classical 4th-order Runge–Kutta
//! method, the input held over the step (ZOH) and every stage evaluating the attitude
//! feedback at its own state — so "β_S of the previous step" of the discrete description
//! becomes the exact continuous feedback and the result does not depend on dt (step4: 1 ms
//! and 5 ms agree to ~1e-4 of the peaks). The step is split into n ≤ [`MAX_SUBSTEPS`]
//! equal sub-steps where an estimate κ of the fastest local rate (filter poles, tilt-loop
//! gain γ|f|, adaptation rates G·W·input²) would give κ·h > 0.5, so that strong inputs at
//! a 5 ms step stay accurate too; beyond that (violent inputs) the rate clamp and the
//! projection keep the result bounded.
//!
//! CNS-based control: the lead feeds the CNS estimates (f̂ = â − ĝ in z-down axes, ω̂) as
//! the [`VehicleMotion`]; they have the same form and magnitude as the vehicle signals.

use crate::frames::{EulerTrig, GRAVITY_INERTIAL};
use crate::math;
use crate::motion::{PlatformDemand, PlatformMotion, VehicleMotion};
use crate::params::{ParamError, ParamSource, non_negative, positive};
use crate::variables::names::{self, adaptive};
use nalgebra::Vector3;

/// Number of states of the ODE.
const N: usize = 32;
type State = [f64; N];

// Pitch/surge (x, offset 0) and roll/sway (y, offset Y) share one layout.
/// Offset of the roll/sway block.
const Y: usize = 10;
const S: usize = 0; // position S, m
const V: usize = 1; // velocity Ṡ, m/s
const ANG: usize = 2; // θ_S (x) or φ_S (y), rad
const LAM: usize = 3; // λ, 1
const GAM: usize = 4; // γ, rad·s/m
const DEL: usize = 5; // δ, 1
const SL: usize = 6; // σ_λ = ∂S/∂λ, m
const SLD: usize = 7; // σ̇_λ, m/s
const SG: usize = 8; // σ_γ = ∂θ/∂γ, m/s (rad per rad·s/m)
const SD: usize = 9; // σ_δ = ∂θ/∂δ, rad
// Yaw.
const PSI: usize = 20; // ψ_S, rad
const PSI_I: usize = 21; // ∫ψ_S dt, rad·s
const DPSI: usize = 22; // δ_ψ, 1
const SPSI: usize = 23; // σ = ∂ψ_S/∂δ_ψ, rad
const SPSI_I: usize = 24; // ∫σ dt, rad·s
// Heave.
const SZ: usize = 25; // S_z, m (down)
const VZ: usize = 26; // Ṡ_z, m/s
const SZ_I: usize = 27; // ∫S_z dt, m·s
const LAMZ: usize = 28; // λ_z, 1
const SGZ: usize = 29; // σ = ∂S_z/∂λ_z, m
const SGZD: usize = 30; // σ̇, m/s
const SGZ_I: usize = 31; // ∫σ dt, m·s

/// Memory of the tilt sensitivities σ_γ, σ_δ, s: both forget what they integrated with this
/// time constant (module docs, "Forgetting"; docs/algorithms.md §3.2).
const SENSITIVITY_MEMORY: f64 = 30.0;

/// Most sub-steps one call may take (bounds the cost of a step under violent inputs).
pub const MAX_SUBSTEPS: usize = 8;
/// Largest κ·h of one sub-step (RK4 is accurate to well below 1 % there).
const KAPPA_H: f64 = 0.5;

/// The current adaptive parameters, for tests and diagnostics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdaptiveGains {
    /// Translational scales λ_x, λ_y, λ_z (1), in [0, λ_max].
    pub lambda: [f64; 3],
    /// Tilt gains γ_x, γ_y (rad/s per m/s²), in [0, γ_max].
    pub gamma: [f64; 2],
    /// Rotational scales δ_x, δ_y, δ_ψ (1), in [0, 1].
    pub delta: [f64; 3],
}

/// Pitch/surge or roll/sway coefficients ([P] Eqs 7–12, docs/algorithms.md §3.3).
#[derive(Clone, Copy, Debug, PartialEq)]
struct AxisParams {
    /// d (1/s), e (1/s²): fixed filter coefficients.
    d: f64,
    e: f64,
    /// W_1..W_8 (index 0..7), ρ.
    w: [f64; 8],
    rho: f64,
    /// G_λ, G_γ, G_δ.
    g_lambda: f64,
    g_gamma: f64,
    g_delta: f64,
    /// P_λ, P_γ, P_δ: initial values and cost references (fixed).
    p_lambda: f64,
    p_gamma: f64,
    p_delta: f64,
}

/// Yaw coefficients ([P] Eqs 13–15).
#[derive(Clone, Copy, Debug, PartialEq)]
struct YawParams {
    k1: f64,
    k2: f64,
    w: [f64; 3],
    rho: f64,
    g_delta: f64,
    p_delta: f64,
}

/// Heave coefficients ([P] Eqs 16–18).
#[derive(Clone, Copy, Debug, PartialEq)]
struct HeaveParams {
    k1: f64,
    k2: f64,
    k3: f64,
    w: [f64; 3],
    rho: f64,
    g_lambda: f64,
    p_lambda: f64,
    /// `adaptive.z.tiltCoupling`: the heave input is a_I^z = (L_IS(β_S) f_A)_z + g, which a
    /// tilt alone drives ([P]: true); false: the body's own vertical specific force motion
    /// part f_A,z + g, so the tilt of the pitch and roll modes does not move heave.
    tilt_coupling: bool,
}

/// Bounds and guards (docs/algorithms.md §3.1, §10).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Bounds {
    lambda_max: f64,
    gamma_max: f64,
    /// Largest |ṗ| for λ, γ, δ: range / sweepTime.
    rate_lambda: f64,
    rate_gamma: f64,
    rate_delta: f64,
    /// |φ_S|, |θ_S| ≤ tilt_max, rad.
    tilt_max: f64,
    /// LIM: |tilt rate| ≤ tilt_rate, rad/s (`tilt.rateLimit`).
    tilt_rate: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct Params {
    x: AxisParams,
    y: AxisParams,
    yaw: YawParams,
    heave: HeaveParams,
    bounds: Bounds,
    /// Upper bound of the spectral radius of the linear filters, 1/s (for sub-stepping).
    kappa_linear: f64,
}

/// The coordinated adaptive washout: parameters and its 32 states (see the module docs).
/// Plain data: cloning it saves the complete state (FMU state get/set).
#[derive(Clone, Copy, Debug)]
pub struct Adaptive {
    p: Params,
    x: State,
    /// The demand of the last step (returned again for a non-finite input).
    last: PlatformDemand,
    /// Derived, not state: the sines and cosines of (φ_S, θ_S) clipped to the tilt bound
    /// and ψ_S of `x`, refreshed by [`Adaptive::project`] whenever `x` changes (and by the
    /// state visitor). The attitude feedback at the state a step ends on is needed twice —
    /// for the demanded rates and for the first RK4 stage of the next step — and is
    /// computed once.
    trig: EulerTrig,
}

fn axis_params(src: &dyn ParamSource, n: adaptive::XY) -> Result<AxisParams, ParamError> {
    let mut w = [0.0; 8];
    let w_names = [n.w1, n.w2, n.w3, n.w4, n.w5, n.w6, n.w7, n.w8];
    for (wi, name) in w.iter_mut().zip(w_names) {
        *wi = non_negative(src, name)?;
    }
    Ok(AxisParams {
        d: positive(src, n.d)?,
        e: positive(src, n.e)?,
        w,
        rho: non_negative(src, n.rho)?,
        g_lambda: non_negative(src, n.gain_lambda)?,
        g_gamma: non_negative(src, n.gain_gamma)?,
        g_delta: non_negative(src, n.gain_delta)?,
        p_lambda: non_negative(src, n.initial_lambda)?,
        p_gamma: non_negative(src, n.initial_gamma)?,
        p_delta: non_negative(src, n.initial_delta)?,
    })
}

fn read_params(src: &dyn ParamSource) -> Result<Params, ParamError> {
    let x = axis_params(src, adaptive::x::NAMES)?;
    let y = axis_params(src, adaptive::y::NAMES)?;
    let yaw = YawParams {
        k1: non_negative(src, adaptive::yaw::K1)?,
        k2: positive(src, adaptive::yaw::K2)?,
        w: [
            non_negative(src, adaptive::yaw::W1)?,
            non_negative(src, adaptive::yaw::W2)?,
            non_negative(src, adaptive::yaw::W3)?,
        ],
        rho: non_negative(src, adaptive::yaw::RHO)?,
        g_delta: non_negative(src, adaptive::yaw::gain::DELTA)?,
        p_delta: non_negative(src, adaptive::yaw::initial::DELTA)?,
    };
    let heave = HeaveParams {
        k1: non_negative(src, adaptive::z::K1)?,
        k2: positive(src, adaptive::z::K2)?,
        k3: positive(src, adaptive::z::K3)?,
        w: [
            non_negative(src, adaptive::z::W1)?,
            non_negative(src, adaptive::z::W2)?,
            non_negative(src, adaptive::z::W3)?,
        ],
        rho: non_negative(src, adaptive::z::RHO)?,
        g_lambda: non_negative(src, adaptive::z::gain::LAMBDA)?,
        p_lambda: non_negative(src, adaptive::z::initial::LAMBDA)?,
        tilt_coupling: src.boolean(adaptive::z::TILT_COUPLING),
    };
    if heave.k2 * heave.k3 <= heave.k1 {
        return Err(ParamError::new(
            [adaptive::z::K1, adaptive::z::K2, adaptive::z::K3].join(", "),
            "the heave filter s^3 + k3 s^2 + k2 s + k1 must be stable: need k2*k3 > k1",
        ));
    }
    let lambda_max = positive(src, adaptive::bound::LAMBDA_MAX)?;
    let gamma_max = positive(src, adaptive::bound::GAMMA_MAX)?;
    let sweep = positive(src, adaptive::bound::SWEEP_TIME)?;
    let tilt_max = positive(src, adaptive::bound::TILT_MAX)?;
    if tilt_max > 1.5 {
        return Err(ParamError::new(
            adaptive::bound::TILT_MAX,
            format!("must be <= 1.5 rad (below 90 deg), got {tilt_max}"),
        ));
    }
    let tilt_rate = non_negative(src, names::tilt::RATE_LIMIT)?;
    // The δ bounds are [0, 1], so their references must lie there. P_λ and P_γ may exceed
    // λ_max, γ_max: the state starts at P projected into the bounds, the cost keeps P.
    for (name, v) in [
        (adaptive::x::initial::DELTA, x.p_delta),
        (adaptive::y::initial::DELTA, y.p_delta),
        (adaptive::yaw::initial::DELTA, yaw.p_delta),
    ] {
        if v > 1.0 {
            return Err(ParamError::new(
                name,
                format!("must lie in [0, 1], got {v}"),
            ));
        }
    }
    // |s| of the roots of s² + d s + e is at most d + √e; of s³ + k3 s² + k2 s + k1 at most
    // k3 + √k2 + ∛k1 (a Cauchy-type bound, generous).
    let kappa_linear = (x.d + x.e.sqrt())
        .max(y.d + y.e.sqrt())
        .max(yaw.k2 + yaw.k1.sqrt())
        .max(heave.k3 + heave.k2.sqrt() + math::cbrt(heave.k1));
    Ok(Params {
        x,
        y,
        yaw,
        heave,
        bounds: Bounds {
            lambda_max,
            gamma_max,
            rate_lambda: lambda_max / sweep,
            rate_gamma: gamma_max / sweep,
            rate_delta: 1.0 / sweep,
            tilt_max,
            tilt_rate,
        },
        kappa_linear,
    })
}

/// `v` clipped to [lo, hi] (lo ≤ hi); never panics, and maps NaN to `lo`.
#[inline]
fn clip(v: f64, lo: f64, hi: f64) -> f64 {
    if v >= lo {
        if v <= hi { v } else { hi }
    } else {
        lo
    }
}

/// The rate of a bounded parameter p ∈ [lo, hi]: −G·grad clipped to ±rate, then projected
/// (no outward rate at a bound). G = 0 freezes p whatever the gradient.
#[inline]
fn adapt(p: f64, lo: f64, hi: f64, gain: f64, grad: f64, rate: f64) -> f64 {
    if gain == 0.0 {
        return 0.0;
    }
    let r = clip(-gain * grad, -rate, rate);
    if (p <= lo && r < 0.0) || (p >= hi && r > 0.0) {
        0.0
    } else {
        r
    }
}

/// The input of one step, held over it: f_A (m/s², body) and ω_A (rad/s, body).
struct Input {
    f: [f64; 3],
    w: [f64; 3],
}

impl Adaptive {
    /// Reads and checks the parameters (`adaptive.*`, `tilt.rateLimit`); the state starts at
    /// neutral with each adaptive parameter at its initial value P (projected into its
    /// bounds should P lie outside them).
    pub fn new(src: &dyn ParamSource) -> Result<Self, ParamError> {
        let p = read_params(src)?;
        let mut x = [0.0; N];
        for (o, a) in [(0, &p.x), (Y, &p.y)] {
            x[o + LAM] = a.p_lambda;
            x[o + GAM] = a.p_gamma;
            x[o + DEL] = a.p_delta;
        }
        x[DPSI] = p.yaw.p_delta;
        x[LAMZ] = p.heave.p_lambda;
        let mut a = Adaptive {
            p,
            x,
            last: PlatformDemand::default(),
            trig: EulerTrig::new(Vector3::zeros()),
        };
        a.project();
        Ok(a)
    }

    /// Applies changed tunable parameters (weights, ρ, gains G, bounds, `tilt.rateLimit`),
    /// keeping the state; the fixed ones (d, e, k, P) keep their initial values. The
    /// adaptive parameters and attitude are projected into the (possibly new) bounds at once.
    pub fn retune(&mut self, src: &dyn ParamSource) -> Result<(), ParamError> {
        let mut p = read_params(src)?;
        let old = self.p;
        for (new, old) in [(&mut p.x, &old.x), (&mut p.y, &old.y)] {
            new.d = old.d;
            new.e = old.e;
            new.p_lambda = old.p_lambda;
            new.p_gamma = old.p_gamma;
            new.p_delta = old.p_delta;
        }
        p.yaw.k1 = old.yaw.k1;
        p.yaw.k2 = old.yaw.k2;
        p.yaw.p_delta = old.yaw.p_delta;
        p.heave.k1 = old.heave.k1;
        p.heave.k2 = old.heave.k2;
        p.heave.k3 = old.heave.k3;
        p.heave.p_lambda = old.heave.p_lambda;
        p.kappa_linear = old.kappa_linear;
        self.p = p;
        self.project();
        Ok(())
    }

    /// The current adaptive parameters.
    pub fn gains(&self) -> AdaptiveGains {
        let x = &self.x;
        AdaptiveGains {
            lambda: [x[LAM], x[Y + LAM], x[LAMZ]],
            gamma: [x[GAM], x[Y + GAM]],
            delta: [x[DEL], x[Y + DEL], x[DPSI]],
        }
    }

    /// One step of `dt` seconds with the input held (module docs: RK4, sub-stepped).
    pub fn step(&mut self, input: &VehicleMotion, dt: f64) -> PlatformDemand {
        let u = Input {
            f: input.specific_force.into(),
            w: input.angular_velocity.into(),
        };
        let ok = u.f.iter().chain(u.w.iter()).all(|v| v.is_finite());
        if !(ok && dt > 0.0 && dt.is_finite()) {
            return self.last;
        }
        let n = self.substeps(&u, dt);
        let h = dt / n as f64;
        let mut k1 = [0.0; N];
        for _ in 0..n {
            self.rk4(&u, h, &mut k1);
        }
        // The rates at the final state: only the attitude rates of the right-hand side.
        let rates = self.attitude_rates(&self.x, &self.trig, &u);
        let x = &self.x;
        self.last = PlatformDemand {
            position: Vector3::new(x[S], x[Y + S], x[SZ]),
            velocity: Vector3::new(x[V], x[Y + V], x[VZ]),
            attitude: Vector3::new(x[Y + ANG], x[ANG], x[PSI]),
            attitude_rate: rates,
        };
        self.last
    }

    /// Anti-windup ([`crate::pipeline`]): re-bases the motion states on the motion the
    /// output stage commanded, on the axes of `axes` (surge, sway, heave, roll, pitch, yaw):
    /// positions, velocities and angles become the commanded ones (the tilt clipped to its
    /// bound), so the washout and its adaptation continue from what the platform does. The
    /// adaptive parameters and sensitivities are kept.
    pub fn rebase(&mut self, to: &PlatformMotion, axes: [bool; 6], _dt: f64) {
        let slots = [(S, V, 0), (Y + S, Y + V, 1), (SZ, VZ, 2)];
        for (s, v, i) in slots {
            if axes[i] {
                self.x[s] = to.position[i];
                self.x[v] = to.velocity[i];
                self.last.position[i] = to.position[i];
                self.last.velocity[i] = to.velocity[i];
            }
        }
        for (slot, j) in [(Y + ANG, 0), (ANG, 1), (PSI, 2)] {
            if axes[3 + j] {
                self.x[slot] = to.attitude[j];
                self.last.attitude[j] = to.attitude[j];
                self.last.attitude_rate[j] = to.attitude_rate[j];
            }
        }
        self.project();
    }

    /// Number of RK4 sub-steps for this step: κ·h ≤ [`KAPPA_H`] with κ an estimate of the
    /// fastest local time scale, at most [`MAX_SUBSTEPS`].
    fn substeps(&self, u: &Input, dt: f64) -> usize {
        let (p, x) = (&self.p, &self.x);
        let (f_i, rates) = kinematics(&self.trig, &u.f, &u.w);
        let a_z = heave_input(&p.heave, &f_i, &u.f);
        let f_norm = (u.f[0] * u.f[0] + u.f[1] * u.f[1] + u.f[2] * u.f[2]).sqrt();
        let mut k = p.kappa_linear;
        for (o, a, fh, ra) in [(0, &p.x, f_i[0], rates[1]), (Y, &p.y, f_i[1], rates[0])] {
            let w = &a.w;
            k = k
                .max(x[o + GAM] * f_norm) // tilt loop: |∂(γ f_I)/∂θ| ≤ γ|f|
                .max(a.g_gamma * ((w[0] + a.rho * w[3]) * fh * fh + w[6]))
                .max(a.g_lambda * (fh * fh + w[5]))
                .max(a.g_delta * ((w[0] + a.rho * w[3]) * ra * ra + w[7]));
        }
        let yw = &p.yaw;
        k = k.max(yw.g_delta * ((1.0 + yw.rho * yw.w[0]) * rates[2] * rates[2] + yw.w[2]));
        k = k.max(p.heave.g_lambda * (a_z * a_z + p.heave.w[2]));
        let n = (k * dt / KAPPA_H).ceil();
        if n.is_finite() {
            (n as usize).clamp(1, MAX_SUBSTEPS)
        } else {
            MAX_SUBSTEPS
        }
    }

    /// One classical RK4 step of length h, then the projection onto the bounds. `k` is
    /// scratch space for the stage derivatives.
    fn rk4(&mut self, u: &Input, h: f64, k: &mut State) {
        // Written with `while` loops over plain arrays: range iterators are slow in
        // unoptimised (test) builds, and this is the inner loop.
        let x0 = self.x;
        let mut acc = x0; // x0 + h/6 (k1 + 2 k2 + 2 k3 + k4), accumulated
        let mut xs = x0; // the stage state
        // Stage 1 is at x0, whose kinematics `trig` already holds.
        let mut trig = self.trig;
        for (stage, (c_stage, c_acc)) in [(0.5, 1.0), (0.5, 2.0), (1.0, 2.0), (0.0, 1.0)]
            .into_iter()
            .enumerate()
        {
            if stage > 0 {
                trig = self.trig_of(&xs);
            }
            self.deriv(&xs, &trig, u, k);
            let (hs, ha) = (c_stage * h, c_acc * h / 6.0);
            let mut i = 0;
            while i < N {
                acc[i] += ha * k[i];
                xs[i] = x0[i] + hs * k[i];
                i += 1;
            }
        }
        self.x = acc;
        self.project();
    }

    /// The sines and cosines of the attitude of `x` as the bounds see it (RK stages may sit
    /// slightly outside): (φ_S, θ_S) clipped to the tilt bound, ψ_S.
    #[inline]
    fn trig_of(&self, x: &State) -> EulerTrig {
        let t = self.p.bounds.tilt_max;
        EulerTrig::new(Vector3::new(
            clip(x[Y + ANG], -t, t),
            clip(x[ANG], -t, t),
            x[PSI],
        ))
    }

    /// Clips the adaptive parameters and the tilt into their bounds.
    fn project(&mut self) {
        let b = self.p.bounds;
        for o in [0, Y] {
            self.x[o + LAM] = clip(self.x[o + LAM], 0.0, b.lambda_max);
            self.x[o + GAM] = clip(self.x[o + GAM], 0.0, b.gamma_max);
            self.x[o + DEL] = clip(self.x[o + DEL], 0.0, 1.0);
            self.x[o + ANG] = clip(self.x[o + ANG], -b.tilt_max, b.tilt_max);
        }
        self.x[DPSI] = clip(self.x[DPSI], 0.0, 1.0);
        self.x[LAMZ] = clip(self.x[LAMZ], 0.0, b.lambda_max);
        self.trig = self.trig_of(&self.x);
    }

    /// The simulator Euler rates β̇_S of [`Adaptive::deriv`] alone (for the demand at the
    /// end of a step, where the rest of the right-hand side is not used).
    fn attitude_rates(&self, x: &State, trig: &EulerTrig, u: &Input) -> Vector3<f64> {
        let b = &self.p.bounds;
        let t = b.tilt_max;
        let (phi, theta) = (clip(x[Y + ANG], -t, t), clip(x[ANG], -t, t));
        let (f_i, rates_a) = kinematics(trig, &u.f, &u.w);
        let axis = |o: usize, acc: f64, ang: f64, ang_rate_a: f64, sign: f64| {
            let gam = clip(x[o + GAM], 0.0, b.gamma_max);
            let del = clip(x[o + DEL], 0.0, 1.0);
            tilt(b, gam, del, acc, ang, ang_rate_a, sign).0
        };
        Vector3::new(
            axis(Y, f_i[1], phi, rates_a[0], -1.0),
            axis(0, f_i[0], theta, rates_a[1], 1.0),
            yaw_rate(&self.p.yaw, clip(x[DPSI], 0.0, 1.0), rates_a[2], x),
        )
    }

    /// The right-hand side ẋ = F(x, u) into `dx` (every element written), and the simulator
    /// Euler rates β̇_S = (φ̇, θ̇, ψ̇); `trig` is [`Adaptive::trig_of`] of `x`.
    fn deriv(&self, x: &State, trig: &EulerTrig, u: &Input, dx: &mut State) -> Vector3<f64> {
        let p = &self.p;
        let b = &p.bounds;
        // The tilt as the bounds see it (RK stages may sit slightly outside).
        let t = b.tilt_max;
        let (phi, theta) = (clip(x[Y + ANG], -t, t), clip(x[ANG], -t, t));
        // f_I = L_IS(β_S) f_A, a_I = f_I + g_I (docs/algorithms.md §3.1); β̇_A = T_S(β_S) ω_A.
        let (f_i, rates_a) = kinematics(trig, &u.f, &u.w);
        let a_i = [f_i[0], f_i[1], heave_input(&p.heave, &f_i, &u.f)];
        let mut rates_s = [0.0; 3];

        // Pitch/surge (o = 0) and roll/sway (o = Y): Eqs 7–12 and their §3.2 gradients.
        // `sign` is +1 for pitch (θ̇ = +LIM(γ f_I^x)) and −1 for roll (φ̇ = −LIM(γ f_I^y)).
        for (o, a, acc, ang, ang_rate_a, sign) in [
            (0, &p.x, a_i[0], theta, rates_a[1], 1.0),
            (Y, &p.y, a_i[1], phi, rates_a[0], -1.0),
        ] {
            let w = &a.w;
            let lam = clip(x[o + LAM], 0.0, b.lambda_max);
            let gam = clip(x[o + GAM], 0.0, b.gamma_max);
            let del = clip(x[o + DEL], 0.0, 1.0);
            // Translation (7) and its sensitivity σ_λ.
            let s_acc = lam * acc - a.d * x[o + V] - a.e * x[o + S];
            let sl_acc = acc - a.d * x[o + SLD] - a.e * x[o + SL];
            dx[o + S] = x[o + V];
            dx[o + V] = s_acc;
            dx[o + SL] = x[o + SLD];
            dx[o + SLD] = sl_acc;
            // Tilt (8) with LIM, and the tilt sensitivities.
            let (rate, d_sg, d_sd) = tilt(b, gam, del, acc, ang, ang_rate_a, sign);
            dx[o + ANG] = rate;
            dx[o + SG] = d_sg - x[o + SG] / SENSITIVITY_MEMORY;
            dx[o + SD] = d_sd - x[o + SD] / SENSITIVITY_MEMORY;
            // Gradients of J (9), docs/algorithms.md §3.2.
            let rate_err = ang_rate_a - rate;
            let g_lam = -(acc - s_acc) * sl_acc
                + a.rho * (w[1] * x[o + V] * x[o + SLD] + w[2] * x[o + S] * x[o + SL])
                + w[5] * (lam - a.p_lambda);
            let g_gam = -w[0] * rate_err * d_sg
                + a.rho * (w[3] * rate * d_sg + w[4] * ang * x[o + SG])
                + w[6] * (gam - a.p_gamma);
            let g_del = -w[0] * rate_err * d_sd
                + a.rho * (w[3] * rate * d_sd + w[4] * ang * x[o + SD])
                + w[7] * (del - a.p_delta);
            dx[o + LAM] = adapt(lam, 0.0, b.lambda_max, a.g_lambda, g_lam, b.rate_lambda);
            dx[o + GAM] = adapt(gam, 0.0, b.gamma_max, a.g_gamma, g_gam, b.rate_gamma);
            dx[o + DEL] = adapt(del, 0.0, 1.0, a.g_delta, g_del, b.rate_delta);
            rates_s[if o == 0 { 1 } else { 0 }] = rate;
        }

        // Yaw (13)–(15).
        {
            let yw = &p.yaw;
            let del = clip(x[DPSI], 0.0, 1.0);
            let psi = x[PSI];
            let psi_rate = yaw_rate(yw, del, rates_a[2], x);
            let sig_rate = rates_a[2] - yw.k1 * x[SPSI_I] - yw.k2 * x[SPSI];
            dx[PSI] = psi_rate;
            dx[PSI_I] = psi;
            dx[SPSI] = sig_rate;
            dx[SPSI_I] = x[SPSI];
            let grad = -(rates_a[2] - psi_rate) * sig_rate
                + yw.rho * (yw.w[0] * psi_rate * sig_rate + yw.w[1] * psi * x[SPSI])
                + yw.w[2] * (del - yw.p_delta);
            dx[DPSI] = adapt(del, 0.0, 1.0, yw.g_delta, grad, b.rate_delta);
            rates_s[2] = psi_rate;
        }

        // Heave (16)–(18), with a_I^z (erratum) and λ_z in the cost.
        {
            let hv = &p.heave;
            let lam = clip(x[LAMZ], 0.0, b.lambda_max);
            let az = a_i[2];
            let s_acc = lam * az - hv.k1 * x[SZ_I] - hv.k2 * x[SZ] - hv.k3 * x[VZ];
            let sg_acc = az - hv.k1 * x[SGZ_I] - hv.k2 * x[SGZ] - hv.k3 * x[SGZD];
            dx[SZ] = x[VZ];
            dx[VZ] = s_acc;
            dx[SZ_I] = x[SZ];
            dx[SGZ] = x[SGZD];
            dx[SGZD] = sg_acc;
            dx[SGZ_I] = x[SGZ];
            let grad = -(az - s_acc) * sg_acc
                + hv.rho * (hv.w[0] * x[VZ] * x[SGZD] + hv.w[1] * x[SZ] * x[SGZ])
                + hv.w[2] * (lam - hv.p_lambda);
            dx[LAMZ] = adapt(lam, 0.0, b.lambda_max, hv.g_lambda, grad, b.rate_lambda);
        }
        Vector3::from(rates_s)
    }
}

/// The tilt rate of one axis, (8) with LIM and the attitude clamp, and the rates of its
/// tilt sensitivities σ̇_γ, σ̇_δ: `acc` = a_I^x = f_I^x (roll: the y components), `ang` the
/// clipped angle, `ang_rate_a` the vehicle's Euler rate, `sign` +1 for pitch, −1 for roll.
#[inline(always)]
fn tilt(
    b: &Bounds,
    gam: f64,
    del: f64,
    acc: f64,
    ang: f64,
    ang_rate_a: f64,
    sign: f64,
) -> (f64, f64, f64) {
    let tilt_cmd = gam * acc; // f_I^x = a_I^x (g_I has no horizontal component)
    let tilt = clip(tilt_cmd, -b.tilt_rate, b.tilt_rate);
    let saturated = tilt_cmd.abs() > b.tilt_rate;
    let rate = sign * tilt + del * ang_rate_a;
    if (ang >= b.tilt_max && rate > 0.0) || (ang <= -b.tilt_max && rate < 0.0) {
        // Held by the attitude clamp: nothing moves the angle, so ∂θ̇/∂p = 0.
        return (0.0, 0.0, 0.0);
    }
    let d_sg = if saturated { 0.0 } else { sign * acc };
    (rate, d_sg, ang_rate_a)
}

/// ψ̇_S of (13): `δ_ψ ψ̇_A − k_ψ1 ∫ψ_S − k_ψ2 ψ_S`.
#[inline(always)]
fn yaw_rate(yw: &YawParams, del: f64, rate_a: f64, x: &State) -> f64 {
    del * rate_a - yw.k1 * x[PSI_I] - yw.k2 * x[PSI]
}

/// The heave mode's input a_z, m/s² (down): with `tilt_coupling` the inertial
/// `f_I^z + g` of [P] Eq. 16 (a tilt of the platform alone moves it), otherwise the body's
/// vertical specific force motion part `f_A,z + g` (`HeaveParams::tilt_coupling`).
#[inline]
fn heave_input(h: &HeaveParams, f_i: &[f64; 3], f: &[f64; 3]) -> f64 {
    if h.tilt_coupling {
        f_i[2] + GRAVITY_INERTIAL.z
    } else {
        f[2] + GRAVITY_INERTIAL.z
    }
}

/// `(L_IS(β) f, T_S(β) ω)` for β = (φ, θ, ψ): [`crate::frames::body_to_inertial`] and
/// [`crate::frames::body_rates_to_euler_rates`] written out in scalars, because the generic matrix code is
/// slow in unoptimised (test) builds and this is the inner loop. A test checks both against
/// `crate::frames`.
#[inline]
fn kinematics(trig: &EulerTrig, f: &[f64; 3], w: &[f64; 3]) -> ([f64; 3], [f64; 3]) {
    let (sf, cf) = (trig.sin_roll, trig.cos_roll);
    let (st, ct) = (trig.sin_pitch, trig.cos_pitch);
    let (sp, cp) = (trig.sin_yaw, trig.cos_yaw);
    let f_i = [
        ct * cp * f[0] + (sf * st * cp - cf * sp) * f[1] + (cf * st * cp + sf * sp) * f[2],
        ct * sp * f[0] + (sf * st * sp + cf * cp) * f[1] + (cf * st * sp - sf * cp) * f[2],
        -st * f[0] + sf * ct * f[1] + cf * ct * f[2],
    ];
    let tt = st / ct;
    let rates = [
        w[0] + (sf * w[1] + cf * w[2]) * tt,
        cf * w[1] - sf * w[2],
        (sf * w[1] + cf * w[2]) / ct,
    ];
    (f_i, rates)
}

/// The shape of every algorithm ([`super::Washout`]): the inherent methods above.
impl super::Washout for Adaptive {
    fn retune(&mut self, src: &dyn ParamSource) -> Result<(), ParamError> {
        Adaptive::retune(self, src)
    }
    fn step(&mut self, vehicle: &VehicleMotion, ctx: &super::StepContext) -> PlatformDemand {
        Adaptive::step(self, vehicle, ctx.dt)
    }
    fn rebase(&mut self, c: &super::Commanded) {
        Adaptive::rebase(self, c.motion, c.axes, c.dt)
    }
}

/// FMU-state serialisation: the dynamic state of the block (see `crate::state_visit`).
mod state_visit {
    use super::Adaptive;
    use crate::state_visit::{StateVisitor, VisitState};

    /// The dynamic state: the 32 states (motion, adaptive parameters, sensitivities) and the
    /// last demand (the parameters follow from the FMU's parameter values).
    impl VisitState for Adaptive {
        fn visit_state(&mut self, v: &mut dyn StateVisitor) {
            // The parameters follow from the FMU's parameter values; `trig` is derived
            // from x (not serialised) and refreshed below, after a restore.
            let Adaptive {
                p: _,
                x,
                last,
                trig: _,
            } = self;
            x.visit_state(v);
            last.visit_state(v);
            self.trig = self.trig_of(&self.x);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::{GRAVITY, body_rates_to_euler_rates, body_to_inertial};
    use crate::test_support::Rng;
    use crate::test_support::{Defaults, at_rest as rest};

    const DEG: f64 = std::f64::consts::PI / 180.0;

    /// [P]'s values (presets/paper.ssv) of the parameters whose defaults were tuned for the
    /// default envelope (docs/assessment.md): the tests below check [P]'s design.
    fn paper() -> Defaults {
        Defaults::paper()
    }

    /// One scalar of a demand.
    type Signal = fn(&PlatformDemand) -> f64;

    /// The parameters of step4 (docs/interface.md): defaults with the tilt-rate limit opened and
    /// the heave mode driven by the tilted specific force, as in [P].
    fn open() -> Defaults {
        paper()
            .with(names::tilt::RATE_LIMIT, 100.0)
            .with("adaptive.z.tiltCoupling", 1.0)
    }

    /// A run: the demand and the gains after every step; step k ends at t = (k+1)·dt.
    struct Run {
        demand: Vec<PlatformDemand>,
        gains: Vec<AdaptiveGains>,
    }

    impl Run {
        fn max(&self, f: impl Fn(&PlatformDemand) -> f64) -> f64 {
            self.demand.iter().map(f).fold(f64::NEG_INFINITY, f64::max)
        }
        fn min(&self, f: impl Fn(&PlatformDemand) -> f64) -> f64 {
            self.demand.iter().map(f).fold(f64::INFINITY, f64::min)
        }
        fn gain_range(&self, f: impl Fn(&AdaptiveGains) -> f64) -> (f64, f64) {
            let v = self.gains.iter().map(f);
            v.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), g| {
                (lo.min(g), hi.max(g))
            })
        }
    }

    /// Runs `input(t)` (t the start of the step, the input held over it) for `t_end` s.
    fn run(src: &Defaults, dt: f64, t_end: f64, input: impl Fn(f64) -> VehicleMotion) -> Run {
        let mut a = Adaptive::new(src).unwrap();
        let n = (t_end / dt).round() as usize;
        let mut r = Run {
            demand: Vec::with_capacity(n),
            gains: Vec::with_capacity(n),
        };
        for k in 0..n {
            r.demand.push(a.step(&input(k as f64 * dt), dt));
            r.gains.push(a.gains());
        }
        r
    }

    /// Scenario step4: f_x = 4 m/s² on [1 s, 21 s), level at rest otherwise, 40 s. The
    /// switching instants are whole numbers of steps for every dt used here.
    fn step4(src: &Defaults, dt: f64) -> Run {
        run(src, dt, 40.0, |t| {
            let mut u = rest();
            if (1.0 - 1e-9..21.0 - 1e-9).contains(&t) {
                u.specific_force.x = 4.0;
            }
            u
        })
    }

    #[test]
    fn step4_reproduces_the_adaptive_row_of_9_0() {
        let r = step4(&open(), 1e-3);
        let (s_max, s_min) = (r.max(|d| d.position.x), r.min(|d| d.position.x));
        let z_min = r.min(|d| d.position.z);
        let pitch_max = r.max(|d| d.attitude.y);
        let pitch_20 = r.demand[19_999].attitude.y; // t = 20 s, input still held
        let tilt_rate = r.max(|d| d.attitude_rate.y.abs());
        let gamma = r.gain_range(|g| g.gamma[0]);
        let lambda = r.gain_range(|g| g.lambda[0]);
        eprintln!(
            "step4 adaptive: surge +{s_max:.4}/{s_min:.4} m, heave min {z_min:.4} m, pitch max {:.3} deg, \
             pitch(20 s) {:.3} deg, peak tilt rate {:.1} deg/s, gamma_x {:.3}..{:.3}, lambda_x {:.4}..{:.4}",
            pitch_max / DEG,
            pitch_20 / DEG,
            tilt_rate / DEG,
            gamma.0,
            gamma.1,
            lambda.0,
            lambda.1
        );
        // §9.0: surge 0.18 m ± 20 % ([P]: +0.18/−0.18), heave −0.82 ± 0.1 m, pitch 22.2 ± 1°.
        assert!((s_max - 0.18).abs() <= 0.2 * 0.18, "surge peak {s_max}");
        assert!(
            (-s_min - 0.18).abs() <= 0.2 * 0.18,
            "surge negative peak {s_min}"
        );
        assert!((z_min + 0.82).abs() <= 0.1, "heave min {z_min}");
        assert!(
            (pitch_max / DEG - 22.2).abs() <= 1.0,
            "pitch max {}",
            pitch_max / DEG
        );
        // §9.0: the pitch settles at atan(4/9.81) ± 0.5° while the input is held.
        assert!(
            (pitch_20 - math::atan(4.0 / GRAVITY)).abs() <= 0.5 * DEG,
            "pitch(20 s) {}",
            pitch_20 / DEG
        );
        // §9.2: the W_x1 tilt-rate penalty pulls γ down from P_γ = 2 (to ≈ 0.65), λ stays near 1.
        assert!(gamma.0 < 1.0 && gamma.1 <= 2.0, "gamma {gamma:?}");
        assert!(lambda.0 > 0.85 && lambda.1 < 1.1, "lambda {lambda:?}");
        // No rotation input: δ has no gradient and stays at P_δ = 1; the sway/roll and yaw
        // modes stay at rest.
        assert!(r.gains.iter().all(|g| g.delta == [1.0; 3]));
        assert!(
            r.demand
                .iter()
                .all(|d| d.position.y.abs() < 1e-12 && d.attitude.x.abs() < 1e-12)
        );
    }

    #[test]
    fn one_and_five_ms_steps_agree_within_one_percent_of_the_peak() {
        let (r1, r5) = (step4(&open(), 1e-3), step4(&open(), 5e-3));
        let signals: [(&str, Signal); 4] = [
            ("surge", |d| d.position.x),
            ("heave", |d| d.position.z),
            ("pitch", |d| d.attitude.y),
            ("pitch rate", |d| d.attitude_rate.y),
        ];
        for (name, f) in signals {
            let peak = r1.max(|d| f(d).abs());
            // Step k of the 5 ms run ends where step 5k + 4 of the 1 ms run ends.
            let err = (0..r5.demand.len())
                .map(|k| (f(&r5.demand[k]) - f(&r1.demand[5 * k + 4])).abs())
                .fold(0.0, f64::max);
            eprintln!(
                "{name}: 1 ms vs 5 ms max difference {:.3e} = {:.4} % of the peak",
                err,
                100.0 * err / peak
            );
            assert!(err <= 0.01 * peak, "{name}: {err} vs peak {peak}");
        }
    }

    #[test]
    fn three_deg_per_s_tilt_rate_limit_grows_the_surge() {
        // Defaults: tilt.rateLimit = 3°/s. §9.2: the surge grows to ≈ 1.77 m (loose check).
        let r = step4(&paper(), 1e-3);
        let surge = r.max(|d| d.position.x.abs());
        let rate = r.max(|d| d.attitude_rate.y.abs());
        eprintln!(
            "3 deg/s: surge peak {surge:.3} m, peak tilt rate {:.4} deg/s",
            rate / DEG
        );
        assert!((1.2..2.4).contains(&surge), "surge {surge}");
        assert!(
            rate <= 3.0 * DEG * (1.0 + 1e-12),
            "tilt rate {}",
            rate / DEG
        );
        // Still captured by tilt before the release (22.2° needs 7.4 s at 3°/s).
        assert!((r.demand[19_999].attitude.y - math::atan(4.0 / GRAVITY)).abs() <= 0.5 * DEG);
    }

    /// By default the tilt modes do not drive heave: on step4 heave stays at neutral (with
    /// [P]'s coupling it reaches −0.81 m, Table 5), the tilt is that of the coupled run.
    #[test]
    fn the_tilt_does_not_drive_heave_by_default() {
        // The paper's values (its preset couples the tilt into heave) with the default coupling.
        let uncoupled = paper().with("adaptive.z.tiltCoupling", 0.0);
        let r = step4(&uncoupled.with(names::tilt::RATE_LIMIT, 100.0), 1e-3);
        let heave = r.max(|d| d.position.z.abs());
        assert!(heave < 1e-9, "heave {heave}");
        let coupled = step4(&open(), 1e-3);
        assert!(coupled.min(|d| d.position.z) < -0.5);
        assert!(r.max(|d| d.attitude.y) > 0.3);
    }

    #[test]
    fn adapting_lambda_z_lowers_the_heave_peak() {
        // §3.3: G_λz = 0.1 lowers the heave peak from −0.81 to ≈ −0.75 m; λ_z falls below P_z.
        let r = step4(&open().with("adaptive.z.gain.lambda", 0.1), 1e-3);
        let z_min = r.min(|d| d.position.z);
        let lz = r.gain_range(|g| g.lambda[2]);
        eprintln!(
            "G_lambda_z = 0.1: heave min {z_min:.4} m, lambda_z {:.3}..{:.3}",
            lz.0, lz.1
        );
        assert!((z_min + 0.75).abs() <= 0.03, "heave {z_min}");
        assert!(lz.0 < 0.95 && lz.1 < 1.1, "lambda_z {lz:?}");
    }

    /// The demand after `t` seconds of a constant input, at 1 ms.
    fn hold(u: VehicleMotion, t: f64) -> Run {
        run(&paper(), 1e-3, t, |_| u)
    }

    #[test]
    fn signs_follow_the_aerospace_conventions() {
        // Forward specific force → surge forward, nose up (θ > 0), as the tilt cue needs.
        let mut u = rest();
        u.specific_force.x = 2.0;
        let d = *hold(u, 0.5).demand.last().unwrap();
        assert!(
            d.position.x > 0.0 && d.attitude.y > 0.0 && d.attitude_rate.y > 0.0,
            "{d:?}"
        );
        // Rightward specific force → sway right, roll left wing down (φ < 0, docs/algorithms.md §1).
        let mut u = rest();
        u.specific_force.y = 2.0;
        let d = *hold(u, 0.5).demand.last().unwrap();
        assert!(
            d.position.y > 0.0 && d.attitude.x < 0.0 && d.attitude_rate.x < 0.0,
            "{d:?}"
        );
        // Upward specific force (accelerating up: f_z more negative) → heave up (S_z < 0).
        let mut u = rest();
        u.specific_force.z = -GRAVITY - 2.0;
        let d = *hold(u, 0.5).demand.last().unwrap();
        assert!(d.position.z < 0.0 && d.velocity.z < 0.0, "{d:?}");
        // Body rates → the same-signed Euler angles (δ = 1).
        for (axis, get) in [
            (
                0,
                (|d: &PlatformDemand| d.attitude.x) as fn(&PlatformDemand) -> f64,
            ),
            (1, |d| d.attitude.y),
        ] {
            let mut u = rest();
            u.angular_velocity[axis] = 0.2;
            let d = *hold(u, 0.3).demand.last().unwrap();
            assert!(get(&d) > 0.0, "axis {axis}: {d:?}");
        }
        // Positive yaw rate → positive yaw at first, washed out while the rate is held
        // (k_ψ1 > 0: ψ → 0 as ∫ψ takes up δ ψ̇_A).
        let mut u = rest();
        u.angular_velocity.z = 0.2;
        let r = hold(u, 80.0);
        let peak = r.max(|d| d.attitude.z);
        let end = r.demand.last().unwrap().attitude.z;
        let dpsi = r.gain_range(|g| g.delta[2]);
        eprintln!(
            "yaw 0.2 rad/s held: peak {peak:.4} rad, after 80 s {end:.2e} rad, delta_psi {:.3}..{:.3}",
            dpsi.0, dpsi.1
        );
        assert!(r.demand[199].attitude.z > 0.0 && r.demand[199].attitude_rate.z > 0.0);
        assert!(
            peak > 0.0 && end.abs() < 0.1 * peak,
            "peak {peak}, end {end}"
        );
    }

    #[test]
    fn at_rest_the_demand_stays_exactly_neutral() {
        let r = hold(rest(), 10.0);
        assert!(
            r.demand.iter().all(|d| *d == PlatformDemand::default()),
            "{:?}",
            r.demand.last()
        );
        let p = AdaptiveGains {
            lambda: [1.0; 3],
            gamma: [2.0; 2],
            delta: [1.0; 3],
        };
        assert!(r.gains.iter().all(|g| *g == p));
    }

    #[test]
    fn scalar_kinematics_match_the_frames_module() {
        let (att, f, w) = (
            Vector3::new(0.3, -0.4, 1.1),
            Vector3::new(1.0, -2.0, -9.0),
            Vector3::new(0.2, -0.5, 0.7),
        );
        let (fi, rates) = kinematics(&EulerTrig::new(att), &f.into(), &w.into());
        assert!((Vector3::from(fi) - body_to_inertial(att) * f).norm() < 1e-12);
        assert!((Vector3::from(rates) - body_rates_to_euler_rates(att) * w).norm() < 1e-12);
    }

    #[test]
    fn sensitivities_are_the_exact_parameter_derivatives_where_nothing_is_neglected() {
        // With the adaptation frozen (G = 0), S_x, S_z, ψ_S are linear in λ_x, λ_z, δ_ψ and
        // the tilt does not depend on them, so σ_λ, σ_z, σ_ψ must equal finite differences.
        // Translation: a tilting forward and upward specific force; yaw: a yaw rate at rest
        // (with a horizontal f the yaw angle would feed back through L_IS(ψ)).
        let translation = VehicleMotion {
            specific_force: Vector3::new(3.0, 0.0, -GRAVITY - 1.0),
            ..rest()
        };
        let yaw = VehicleMotion {
            angular_velocity: Vector3::new(0.0, 0.0, 0.3),
            ..rest()
        };
        let frozen = |lx: f64, lz: f64, dpsi: f64, u: VehicleMotion| {
            let src = open()
                .with("adaptive.x.gain.lambda", 0.0)
                .with("adaptive.x.gain.gamma", 0.0)
                .with("adaptive.yaw.gain.delta", 0.0)
                .with("adaptive.x.initial.lambda", lx)
                .with("adaptive.z.initial.lambda", lz)
                .with("adaptive.yaw.initial.delta", dpsi);
            let mut a = Adaptive::new(&src).unwrap();
            for _ in 0..1500 {
                a.step(&u, 1e-3);
            }
            a.x
        };
        let eps = 1e-3;
        let (x0, x1, x2) = (
            frozen(1.0, 1.0, 0.5, translation),
            frozen(1.0 + eps, 1.0, 0.5, translation),
            frozen(1.0, 1.0 + eps, 0.5, translation),
        );
        let (y0, y1) = (frozen(1.0, 1.0, 0.5, yaw), frozen(1.0, 1.0, 0.5 + eps, yaw));
        for (name, fd, sigma) in [
            ("sigma_lambda_x", (x1[S] - x0[S]) / eps, x0[SL]),
            ("sigma_lambda_x'", (x1[V] - x0[V]) / eps, x0[SLD]),
            ("sigma_z", (x2[SZ] - x0[SZ]) / eps, x0[SGZ]),
            ("sigma_z'", (x2[VZ] - x0[VZ]) / eps, x0[SGZD]),
            ("sigma_psi", (y1[PSI] - y0[PSI]) / eps, y0[SPSI]),
        ] {
            assert!(
                (fd - sigma).abs() <= 1e-6 * sigma.abs().max(1e-3),
                "{name}: {fd} vs {sigma}"
            );
            assert!(sigma.abs() > 1e-3, "{name} is trivially zero");
        }
    }

    /// Drives random violent inputs through the algorithm for `t_total` simulated seconds
    /// and checks, after every step, the bounds of every adaptive parameter and attitude and
    /// the finiteness of every state and output. Returns (γ range, λ range, max |state|).
    fn torture(src: &Defaults, seed: u64, t_total: f64) -> ((f64, f64), (f64, f64), f64) {
        let mut rng = Rng(seed);
        let mut a = Adaptive::new(src).unwrap();
        let (lmax, gmax, tmax) = (
            a.p.bounds.lambda_max,
            a.p.bounds.gamma_max,
            a.p.bounds.tilt_max,
        );
        let (mut gr, mut lr, mut big) = (
            (f64::INFINITY, f64::NEG_INFINITY),
            (f64::INFINITY, f64::NEG_INFINITY),
            0.0f64,
        );
        let mut t = 0.0;
        while t < t_total {
            // A segment: its kind, duration and step size (dt may change between calls).
            let kind = rng.pick(6);
            let dur = match kind {
                4 => rng.uniform(20.0, 60.0), // long sustained input
                _ => rng.uniform(0.005, 8.0),
            };
            let dt = [1e-3, 2.5e-3, 5e-3, 5e-3][rng.pick(4) as usize];
            let gravity = if rng.pick(3) == 0 {
                Vector3::zeros()
            } else {
                rest().specific_force
            };
            let (f0, w0) = (Vector3::from(rng.vec3(50.0)), Vector3::from(rng.vec3(5.0)));
            let n = ((dur / dt).ceil() as usize).max(1);
            for _ in 0..n {
                let u = match kind {
                    0 | 4 => VehicleMotion {
                        specific_force: gravity + f0,
                        angular_velocity: w0,
                    },
                    1 => VehicleMotion {
                        specific_force: gravity + Vector3::from(rng.vec3(50.0)),
                        angular_velocity: Vector3::from(rng.vec3(5.0)),
                    },
                    2 => VehicleMotion {
                        specific_force: f0,
                        angular_velocity: Vector3::from(rng.vec3(5.0)),
                    },
                    3 => rest(),
                    _ => {
                        // Bang-bang: ±50 m/s² / ±5 rad/s steps on every axis, every few steps.
                        let s = |r: &mut Rng, m: f64| if r.pick(2) == 0 { m } else { -m };
                        let f =
                            Vector3::new(s(&mut rng, 50.0), s(&mut rng, 50.0), s(&mut rng, 50.0));
                        let w = Vector3::new(s(&mut rng, 5.0), s(&mut rng, 5.0), s(&mut rng, 5.0));
                        VehicleMotion {
                            specific_force: gravity + f,
                            angular_velocity: w,
                        }
                    }
                };
                let d = a.step(&u, dt);
                t += dt;
                let g = a.gains();
                for l in g.lambda {
                    assert!((0.0..=lmax).contains(&l), "lambda {l} at t = {t}");
                }
                for gm in g.gamma {
                    assert!((0.0..=gmax).contains(&gm), "gamma {gm} at t = {t}");
                }
                for dl in g.delta {
                    assert!((0.0..=1.0).contains(&dl), "delta {dl} at t = {t}");
                }
                assert!(
                    d.attitude.x.abs() <= tmax && d.attitude.y.abs() <= tmax,
                    "tilt {:?} at t = {t}",
                    d.attitude
                );
                let outs = [d.position, d.velocity, d.attitude, d.attitude_rate];
                assert!(
                    outs.iter().all(|v| v.iter().all(|c| c.is_finite())),
                    "output {d:?} at t = {t}"
                );
                assert!(
                    a.x.iter().all(|v| v.is_finite()),
                    "state {:?} at t = {t}",
                    a.x
                );
                gr = (
                    gr.0.min(g.gamma[0].min(g.gamma[1])),
                    gr.1.max(g.gamma[0].max(g.gamma[1])),
                );
                lr = (
                    lr.0.min(g.lambda[0].min(g.lambda[1])),
                    lr.1.max(g.lambda[0].max(g.lambda[1])),
                );
                big = big.max(a.x.iter().fold(0.0f64, |m, v| m.max(v.abs())));
            }
        }
        (gr, lr, big)
    }

    #[test]
    fn violent_random_inputs_keep_every_parameter_in_bounds_and_every_output_finite() {
        // 2.5 simulated minutes with the tilt-rate limit opened: the tilt loop at full gain.
        let (gr, lr, big) = torture(&open(), 0x5EED_0001, 150.0);
        eprintln!(
            "torture, open tilt rate: gamma {:.3}..{:.3}, lambda {:.3}..{:.3}, max |state| {big:.3e}",
            gr.0, gr.1, lr.0, lr.1
        );
        // The inputs drove γ to both of its bounds and λ to its lower one (not vacuous).
        assert!(gr == (0.0, 5.0) && lr.0 == 0.0, "{gr:?} {lr:?}");
    }

    #[test]
    fn violent_random_inputs_with_the_default_tilt_rate_limit() {
        // 1.5 simulated minutes with tilt.rateLimit = 3°/s (LIM mostly saturated).
        let (gr, lr, big) = torture(&paper(), 0x5EED_0002, 90.0);
        eprintln!(
            "torture, 3 deg/s: gamma {:.3}..{:.3}, lambda {:.3}..{:.3}, max |state| {big:.3e}",
            gr.0, gr.1, lr.0, lr.1
        );
    }

    #[test]
    fn cns_like_estimates_are_handled_like_vehicle_signals() {
        // The CNS-based control feeds the CNS estimates: f̂ tracks f within ~0.1 s
        // (docs/algorithms.md §9.4), with small errors, and ω̂ shows a transient perceived
        // rotation. Modelled here by a first-order lag of 0.1 s, seeded noise and a pitch-rate
        // pulse. The demand must stay bounded and still capture the held f by tilt.
        let mut rng = Rng(42);
        let mut a = Adaptive::new(&open()).unwrap();
        let dt = 1e-3;
        let mut f_hat = rest().specific_force;
        let (mut surge, mut pitch_20) = (0.0f64, 0.0);
        for k in 0..40_000 {
            let t = k as f64 * dt;
            let f = Vector3::new(
                if (1.0..21.0).contains(&t) { 4.0 } else { 0.0 },
                0.0,
                -GRAVITY,
            );
            f_hat += (f - f_hat) * (dt / 0.1);
            let w_hat = Vector3::new(
                0.0,
                if t >= 1.0 {
                    0.05 * math::exp(-(t - 1.0))
                } else {
                    0.0
                },
                0.0,
            );
            let u = VehicleMotion {
                specific_force: f_hat + Vector3::from(rng.vec3(0.05)),
                angular_velocity: w_hat + Vector3::from(rng.vec3(0.002)),
            };
            let d = a.step(&u, dt);
            assert!(
                [d.position, d.velocity, d.attitude, d.attitude_rate]
                    .iter()
                    .all(|v| v.iter().all(|c| c.is_finite()))
            );
            surge = surge.max(d.position.x.abs());
            if k == 19_999 {
                pitch_20 = d.attitude.y;
            }
        }
        eprintln!(
            "CNS-like input: surge peak {surge:.4} m, pitch(20 s) {:.3} deg",
            pitch_20 / DEG
        );
        assert!(surge <= 0.2 * 1.2, "surge {surge}");
        assert!(
            (pitch_20 - math::atan(4.0 / GRAVITY)).abs() <= 0.5 * DEG,
            "pitch {}",
            pitch_20 / DEG
        );
    }

    #[test]
    fn non_finite_inputs_and_steps_are_ignored_without_panic() {
        let mut a = Adaptive::new(&open()).unwrap();
        let mut u = rest();
        u.specific_force.x = 4.0;
        for _ in 0..500 {
            a.step(&u, 1e-3);
        }
        let (x, last) = (a.x, a.last);
        let mut bad = u;
        bad.specific_force.y = f64::NAN;
        assert_eq!(a.step(&bad, 1e-3), last);
        bad = u;
        bad.angular_velocity.z = f64::INFINITY;
        assert_eq!(a.step(&bad, 1e-3), last);
        assert_eq!(a.step(&u, f64::NAN), last);
        assert_eq!(a.step(&u, 0.0), last);
        assert_eq!(a.x, x);
        let d = a.step(&u, 1e-3);
        assert!(d.attitude.y > last.attitude.y);
    }

    #[test]
    fn retune_keeps_the_state_applies_new_bounds_and_names_bad_parameters() {
        let mut a = Adaptive::new(&open()).unwrap();
        let mut u = rest();
        u.specific_force.x = 4.0;
        for _ in 0..300 {
            a.step(&u, 1e-3);
        }
        let before = a;
        assert!(a.gains().gamma[0] > 0.5);
        // Tighter γ bound, and an attempt to change a fixed coefficient (d is kept).
        a.retune(
            &open()
                .with("adaptive.bound.gammaMax", 0.5)
                .with("adaptive.x.d", 3.0),
        )
        .unwrap();
        assert_eq!(a.gains().gamma[0], 0.5);
        assert_eq!(a.p.x.d, 1.5);
        assert_eq!(a.x[S], before.x[S]);
        for _ in 0..2000 {
            a.step(&u, 1e-3);
            assert!(a.gains().gamma[0] <= 0.5);
        }
        // A bad value is refused with its name, and nothing changes.
        let keep = a;
        let e = a.retune(&open().with("adaptive.x.w3", -1.0)).unwrap_err();
        assert_eq!(e.name, "adaptive.x.w3");
        assert_eq!(a.x, keep.x);
        assert_eq!(a.p, keep.p);
        let e = Adaptive::new(&open().with("adaptive.z.k1", 2.0)).unwrap_err();
        assert!(e.name.contains("adaptive.z.k1"), "{e}");
        let e = Adaptive::new(&open().with("adaptive.yaw.initial.delta", 1.5)).unwrap_err();
        assert_eq!(e.name, "adaptive.yaw.initial.delta");
        let e = Adaptive::new(&open().with(names::tilt::RATE_LIMIT, -1.0)).unwrap_err();
        assert_eq!(e.name, names::tilt::RATE_LIMIT);
        // P above its bound: the state starts projected into the bound.
        let a = Adaptive::new(&open().with("adaptive.bound.gammaMax", 1.0)).unwrap();
        assert_eq!(a.gains().gamma, [1.0, 1.0]);
    }
}
