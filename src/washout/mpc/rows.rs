//! The constraint rows of a group's QP (docs/algorithms.md §12.3 and its
//! table of the rows): the planned limits of each degree of freedom, the rows as a linear map
//! of the normalised inputs, and their bounds from the present state at every solve.

use crate::frames::GRAVITY;
use crate::limits::Envelope;
use crate::math;
use crate::params::{ParamError, ParamSource, non_negative};
use crate::variables::names::{self, mpc};
use crate::washout::qp::LinearMap;

/// The largest ratio of the input scale (normally the planned acceleration limit) to the
/// acceleration that moves a degree of freedom by its position scale over the horizon
/// (4L/T_h²) or by its velocity scale (2V/T_h): our choice, round, and large enough to leave
/// the scales of the default envelopes (6-DOF and FD301) unchanged — their largest ratio is
/// 0.63, for roll and pitch: 3.93 rad/s² against the 6.28 that the tilt-rate scale gives, so
/// any value above 125 would.
pub const SCALE_RATIO: f64 = 200.0;

/// The false-cue band a group keeps to when the vehicle's future is known
/// (docs/algorithms.md §12.7, the false-cue bands).
#[derive(Clone, Copy, Debug)]
pub(super) enum PreviewBand {
    /// Heave: none.
    None,
    /// Surge + pitch, sway + roll: the felt force u + coupling·angle between 0 and the
    /// vehicle's within `margin` (m/s²), if the translation is not locked.
    Felt { coupling: f64, margin: f64 },
    /// Yaw: the rate between 0 and the vehicle's within `margin` (rad/s).
    Rate { margin: f64 },
}

/// The planned limits of one degree of freedom (ℓ applied): position, velocity, acceleration.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct DofLimits {
    pub(super) position: f64,
    pub(super) velocity: f64,
    pub(super) acceleration: f64,
    /// Roll and pitch: the largest rate of the platform beyond the vehicle's own angular
    /// velocity (the tilt's rate, kept below the canal threshold), rad/s.
    pub(super) tilt_rate: Option<f64>,
    /// Roll and pitch: how the tilt rate is bounded ([`TiltRule::band`]); with it the
    /// position rows are widened, as the planned-stop rows are, to what braking at ℓA from the
    /// present state gives (the bound changes with the preview).
    pub(super) tilt_band: bool,
    /// The position limit while a preview is in force (roll and pitch: with
    /// [`TiltRule::max_specific_force_preview`]), else `position`.
    pub(super) position_preview: f64,
    /// The output stage's planned braking bound as a linear row at every block end,
    /// |q + c_s·q̇| ≤ `stop_position` (docs/algorithms.md §12.3, planned stop): c_s, s.
    pub(super) stop: f64,
    /// ℓ·L of the envelope in force (without the tilt's angle bound), m or rad.
    pub(super) stop_position: f64,
    /// cnsMpc, roll and pitch without preview: the share k of the vehicle's present specific
    /// force that the tilt's felt force may add to its bound on the vehicle's side once the
    /// force has held that side for `hold_time` ([`TiltRule::force_share`]); 0: none.
    pub(super) follow: f64,
    /// With `follow`: how long the vehicle's force must have stayed on its side before the
    /// extra is allowed, s (`cnsMpc.tilt.holdTime`).
    pub(super) hold_time: f64,
    /// With `follow`: +1, the extra only for a positive vehicle force (pitch: accelerating,
    /// not braking, whose force ends at standstill at once); 0, either side.
    pub(super) follow_side: f64,
    /// cnsMpc, roll and pitch (with `tilt_band`): the share of the vehicle's own angular
    /// velocity the tilt's rate band reaches beyond the tilt rate without preview — 1, or on a
    /// hexapod `cnsMpc.tilt.hexapodRateShare`.
    pub(super) rate_share: f64,
}

/// How a planner bounds its tilt (roll and pitch): the parameter of its largest specific
/// force, how much of the translation's masking it adds, and the form of its rate bound.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct TiltRule {
    /// The parameter of F_t (m/s²): `mpc.tilt.maxSpecificForce`, or for `cnsMpc` the base
    /// `cnsMpc.tilt.maxSpecificForce` that a tilt alone keeps.
    pub(super) max_specific_force: &'static str,
    /// `cnsMpc`: the parameters of the masking factors m (without preview) and m_p (while a
    /// preview is in force): the tilt bound is F_t + m·e, e the force the group's translation
    /// can mask while the extra tilt returns ([`masking`]).
    pub(super) masking: Option<(&'static str, &'static str)>,
    /// false (`mpc`): |q̇ − ω_ref| ≤ rate, the rate about the vehicle's own;
    /// true (`cnsMpc`): min(0, ω_ref) − rate ≤ q̇ ≤ max(0, ω_ref) + rate, the rate between 0 and
    /// the vehicle's within the rate — the false-cue test of docs/metrics.md itself (never
    /// the other way, never beyond the vehicle, by more than the rate), which also lets the
    /// tilt return while the vehicle rotates the other way slowly.
    pub(super) band: bool,
    /// `cnsMpc`: the parameters of k (roll, pitch), the share of the vehicle's present
    /// specific force |f| the tilt may give beyond its bound F on the vehicle's side without
    /// preview, once f has held that side for `cnsMpc.tilt.holdTime`: F + k·|f| comes back to
    /// F at the tilt rate ω in k·|f|/(g·ω), before a vehicle force changing at no more than
    /// J = g·ω/k (m/s³) has gone from f to 0 — so the extra is never felt the wrong way by a
    /// vehicle that turns no faster. The pitch's only while the vehicle accelerates: a
    /// braking car's force ends at standstill at once.
    pub(super) force_share: Option<(&'static str, &'static str)>,
    /// `cnsMpc`: the parameter of the time the vehicle's force must hold its side before the
    /// share applies.
    pub(super) hold_time: Option<&'static str>,
    /// `cnsMpc`: the parameter of the share of the vehicle's rate the tilt-rate band reaches
    /// on a hexapod without preview ([`DofLimits::rate_share`]).
    pub(super) hexapod_rate_share: Option<&'static str>,
    /// `cnsMpc` on a box: the surge and sway groups plan the translation along the cab's
    /// yawed axes (`cab.rs`), their travels scaled by [`super::cab::travel_factor`] so that
    /// the turned plan stays inside the output stage's idle zone. Not on a hexapod (its
    /// actuator rows take the groups' positions as the base's) nor the FD301 (no translation,
    /// no yaw).
    pub(super) cab_frame: bool,
}

impl TiltRule {
    /// `mpc`'s rule (docs/algorithms.md §12.3).
    pub(super) const MPC: TiltRule = TiltRule {
        max_specific_force: mpc::tilt::MAX_SPECIFIC_FORCE,
        masking: None,
        band: false,
        force_share: None,
        hold_time: None,
        hexapod_rate_share: None,
        cab_frame: false,
    };

    /// `cnsMpc`'s rule (docs/algorithms.md §12.9).
    pub(super) const CNS_MPC: TiltRule = TiltRule {
        max_specific_force: names::cns_mpc::tilt::MAX_SPECIFIC_FORCE,
        masking: Some((
            names::cns_mpc::tilt::MASKING,
            names::cns_mpc::tilt::PREVIEW_MASKING,
        )),
        band: true,
        force_share: Some((
            names::cns_mpc::tilt::force_share::ROLL,
            names::cns_mpc::tilt::force_share::PITCH,
        )),
        hold_time: Some(names::cns_mpc::tilt::HOLD_TIME),
        hexapod_rate_share: Some(names::cns_mpc::tilt::HEXAPOD_RATE_SHARE),
        cab_frame: true,
    };
}

/// e (m/s²), the extra tilt force a translation of planned half-travel `travel` (m) can mask
/// while that extra returns at the tilt rate `rate` (rad/s): the extra e returns in
/// T = e/(g·rate); holding a translational acceleration e for T from one planned end towards
/// the other takes ½·e·T² ≤ 2·travel, so e = (4·travel·(g·rate)²)^(1/3). 0 for a locked
/// translation (the FD301's surge and sway): nothing masks a tilt alone.
pub(super) fn masking(travel: f64, rate: f64) -> f64 {
    let gr = GRAVITY * rate;
    if travel > 0.0 {
        math::cbrt(4.0 * travel * gr * gr)
    } else {
        0.0
    }
}

/// The tilt angle whose felt force g·sin(angle) is `f` (m/s²), rad; f ≥ g: no bound on the
/// tilt but the envelope.
pub(super) fn tilt_angle(f: f64) -> f64 {
    if f >= GRAVITY {
        f64::INFINITY
    } else {
        math::asin(f / GRAVITY)
    }
}

/// The planned limits of every axis (surge, sway, heave, roll, pitch, yaw) from the
/// envelope in force, ℓ, the tilt-rate limit and the tilt's largest specific force
/// F_t (`rule`'s parameter): |θ|, |φ| ≤ asin(F_t/g), so that a tilt cue the
/// vehicle stops giving returns to neutral at the tilt-rate limit within F_t/(g·rate)
/// and is never felt as more than F_t the wrong way or spuriously. With cnsMpc's rule
/// F_t + m·e ([`masking`]; with a preview m_p, and a tilt alone δ_f + g·ω_t·T_h at least),
/// docs/algorithms.md §12.9.
pub(super) fn planned_limits(
    src: &dyn ParamSource,
    fd301: bool,
    fraction: f64,
    rule: TiltRule,
) -> Result<[DofLimits; 6], ParamError> {
    let (env, hexapod) = if fd301 {
        (crate::fd301::envelope(src)?, false)
    } else if let Some(inscribed) = super::legs::planning_envelope(src)? {
        (inscribed, true)
    } else {
        (Envelope::from_source(src)?, false)
    };
    let tilt_rate = fraction * non_negative(src, names::tilt::RATE_LIMIT)?;
    let tilt_force = non_negative(src, rule.max_specific_force)?;
    // cnsMpc, a tilt alone with a preview (its translation locked, not a hexapod): the
    // felt-force band's margin δ_f and the horizon, s, set its bound.
    let alone_band = rule.band && !hexapod;
    let (margin, horizon) = if alone_band {
        (
            non_negative(src, mpc::preview::FORCE_MARGIN)?,
            non_negative(src, mpc::HORIZON)?,
        )
    } else {
        (0.0, 0.0)
    };
    // On a hexapod the translation that would mask the tilt's return moves the same
    // actuators as the tilt (their rows bind first, measured: docs/algorithms.md §12.9): no
    // masking is counted there.
    let share = match rule.force_share {
        Some((roll, pitch)) if !hexapod => [non_negative(src, roll)?, non_negative(src, pitch)?],
        _ => [0.0; 2],
    };
    let hold = match rule.hold_time {
        Some(name) if !hexapod => non_negative(src, name)?,
        _ => 0.0,
    };
    // Without preview the planner does not know when the vehicle's rotation ends; on a
    // hexapod the actuators the tilt shares with the translation may not stop a rotation it
    // followed in time (measured: docs/algorithms.md §12.9), so its band reaches only a share.
    let rate_share = match rule.hexapod_rate_share {
        Some(name) if hexapod => non_negative(src, name)?,
        _ => 1.0,
    };
    let (m, m_preview) = match rule.masking {
        Some((m, mp)) if !hexapod => (non_negative(src, m)?, non_negative(src, mp)?),
        _ => (0.0, 0.0),
    };
    let travel = env.position.map(|p| fraction * p);
    let mut out = [DofLimits::default(); 6];
    for (i, o) in out.iter_mut().enumerate() {
        *o = DofLimits {
            position: travel[i],
            velocity: fraction * env.velocity[i],
            acceleration: fraction * env.acceleration[i],
            tilt_rate: None,
            tilt_band: false,
            position_preview: travel[i],
            // The stage's planned bound |q̇| ≤ √(2 A_p (L − |q|)) (crate::limits) holds on
            // [0, ℓL] if it holds at both ends of the row's line: c_s = ℓ √(L / (2 A_p)).
            stop: fraction * (env.position[i] / (2.0 * env.planning_acceleration[i / 3])).sqrt(),
            stop_position: travel[i],
            follow: 0.0,
            hold_time: 0.0,
            follow_side: 0.0,
            rate_share: 1.0,
        };
        if i == 3 || i == 4 {
            o.tilt_rate = Some(tilt_rate.min(o.velocity));
            o.tilt_band = rule.band;
            // Roll goes with sway (1), pitch with surge (0); mpc: m = m_p = 0, F_t alone.
            let e = masking(travel[4 - i], o.tilt_rate.unwrap_or(0.0));
            let (f, mut fp) = (tilt_force + m * e, tilt_force + m_preview * e);
            if alone_band && env.position[4 - i] == 0.0 {
                // cnsMpc, a tilt alone with a preview: the band of its felt force holds it
                // (problem.rs); the bound is as large as returns to the band's margin δ_f at
                // the tilt rate within the horizon, δ_f + g·ω_t·T_h.
                fp = fp.max(margin + GRAVITY * o.tilt_rate.unwrap_or(0.0) * horizon);
            }
            o.follow = share[i - 3];
            o.hold_time = hold;
            o.follow_side = if i == 4 { 1.0 } else { 0.0 };
            o.rate_share = rate_share;
            o.position = o.position.min(tilt_angle(f));
            o.position_preview = o.position_preview.min(tilt_angle(fp));
        }
    }
    Ok(out)
}

/// The constraint rows of a group as a linear map of the normalised inputs x (the input
/// of block k, degree of freedom d is `x[k·nd + d]·input_scale[d]`). Rows per degree of
/// freedom, in this order: the N inputs, the N positions, the N velocities at the block
/// ends, the N planned-stop combinations q_k + c_s·q̇_k, the terminal combination; each
/// divided by its scale (the planned limit at initialisation, or 1 for a locked axis; the
/// input's at most [`SCALE_RATIO`] times what moves the position or velocity rows by their
/// scale over the horizon) so that the bounds and the coefficients are of order 1.
#[derive(Clone, Debug)]
pub(super) struct ConstraintMap {
    pub(super) nd: usize,
    pub(super) tau: Vec<f64>,
    pub(super) input_scale: [f64; 2],
    pub(super) position_scale: [f64; 2],
    pub(super) velocity_scale: [f64; 2],
    /// c of the terminal row q_N + c·q̇_N, s.
    pub(super) terminal: [f64; 2],
    /// c_s of the planned-stop rows q_k + c_s·q̇_k, s.
    pub(super) stop: [f64; 2],
    /// The planned-stop rows' scale: their bound ℓL at initialisation (or 1), m or rad.
    pub(super) stop_scale: [f64; 2],
    /// Tilt groups with a translation: the coupling c_g (±g) of the felt-force rows
    /// f_k = u_{0,k} + c_g·q_{1,k} after all the degrees of freedom's rows (one per block);
    /// 0: no such rows.
    pub(super) felt: f64,
    /// On a hexapod, the actuator rows (`legs.rs`): the coefficients c_r of each row, one row
    /// Σ_d c_{r,d}·q_{d,k} per block and coefficient vector after the degrees of freedom's
    /// rows (`k·R + r`, R = `legs.len()`); empty: no such rows. Actuators whose coefficients
    /// are parallel share a row ([`LegActuator`]).
    pub(super) legs: Vec<[f64; 2]>,
    /// Per actuator: its coefficients in the group and its row.
    pub(super) leg_actuators: Vec<LegActuator>,
    /// The actuator rows' scale: the usable half-travel, m or rad.
    pub(super) leg_scale: f64,
}

/// One actuator of a hexapod in a group's actuator rows: J_{i,d} of the group's degrees of
/// freedom in the neutral Jacobian (m/m, m/rad, rad/m or rad/rad) and the row it shares, its
/// coefficients `factor` times the row's (J_i = factor·c_row).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct LegActuator {
    pub(super) coefficients: [f64; 2],
    /// None: J_i = 0, the group does not move this actuator.
    pub(super) row: Option<usize>,
    pub(super) factor: f64,
}

/// The actuator rows of `nd` degrees of freedom for the actuators' coefficients `legs` (per
/// actuator): one row per direction, the first actuator's coefficients, every actuator
/// parallel to it (the sine of their angle at most 1e-6) a multiple of that row, and no
/// row for an actuator the group does not move.
pub(super) fn leg_rows(legs: &[[f64; 2]], nd: usize) -> (Vec<[f64; 2]>, Vec<LegActuator>) {
    let dot = |a: &[f64; 2], b: &[f64; 2]| (0..nd).map(|d| a[d] * b[d]).sum::<f64>();
    let largest = legs.iter().map(|c| dot(c, c)).fold(0.0, f64::max);
    let mut rows: Vec<[f64; 2]> = Vec::new();
    let actuators = legs
        .iter()
        .map(|c| {
            let cc = dot(c, c);
            if cc <= 1e-24 * largest {
                return LegActuator {
                    coefficients: *c,
                    row: None,
                    factor: 0.0,
                };
            }
            let found = rows.iter().position(|r| {
                let (rr, cr) = (dot(r, r), dot(c, r));
                (cc * rr - cr * cr).abs() <= 1e-12 * cc * rr
            });
            let row = found.unwrap_or_else(|| {
                rows.push(*c);
                rows.len() - 1
            });
            let r = &rows[row];
            LegActuator {
                coefficients: *c,
                row: Some(row),
                factor: dot(c, r) / dot(r, r),
            }
        })
        .collect();
    (rows, actuators)
}

impl ConstraintMap {
    /// The rows of `nd` degrees of freedom over the blocks `tau` (s, summing to `horizon`),
    /// scaled by the planned `limits` at initialisation; no felt-force rows.
    pub(super) fn new(nd: usize, tau: &[f64], limits: &[DofLimits; 2], horizon: f64) -> Self {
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
        ConstraintMap {
            nd,
            tau: tau.to_vec(),
            input_scale,
            position_scale,
            velocity_scale,
            terminal,
            stop,
            stop_scale,
            felt: 0.0,
            legs: Vec::new(),
            leg_actuators: Vec::new(),
            leg_scale: 1.0,
        }
    }

    /// The rows of degree of freedom `d` of [`LinearMap::apply`], one at a time.
    fn apply_dof(&self, d: usize, x: &[f64], out: &mut [f64]) {
        let n = self.blocks();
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

    /// Degree of freedom `d` of [`LinearMap::apply_t`], one at a time (`legs_y` the
    /// actuator rows' part of `y`).
    fn apply_t_dof(&self, d: usize, y: &[f64], legs_y: &[f64], out: &mut [f64]) {
        let n = self.blocks();
        let nl = self.legs.len();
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
            if nl > 0 {
                let yl = &legs_y[k * nl..(k + 1) * nl];
                let s: f64 = self.legs.iter().zip(yl).map(|(c, yi)| c[d] * yi).sum();
                pq += s / self.leg_scale;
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

    /// The degrees of freedom's rows of [`LinearMap::apply`] for two degrees of freedom, both
    /// integrated in one pass (each one's operations as in the one-at-a-time loop, so the
    /// compiler may pair them in vector registers).
    fn apply_pair(&self, x: &[f64], out: &mut [f64]) {
        let n = self.blocks();
        let rpd = self.rows_per_dof();
        let (o0, o1) = out[..2 * rpd].split_at_mut(rpd);
        let (is, ps, vs) = (self.input_scale, self.position_scale, self.velocity_scale);
        let (stop, ss) = (self.stop, self.stop_scale);
        let (mut q, mut v) = ([0.0f64; 2], [0.0f64; 2]);
        for (k, (&t, xk)) in self.tau.iter().zip(x.chunks_exact(2)).enumerate() {
            for d in 0..2 {
                let u = xk[d] * is[d];
                q[d] += v[d] * t + 0.5 * u * t * t;
                v[d] += u * t;
            }
            let pos = [q[0] / ps[0], q[1] / ps[1]];
            let vel = [v[0] / vs[0], v[1] / vs[1]];
            let brake = [
                (q[0] + stop[0] * v[0]) / ss[0],
                (q[1] + stop[1] * v[1]) / ss[1],
            ];
            (o0[k], o1[k]) = (xk[0], xk[1]);
            (o0[n + k], o1[n + k]) = (pos[0], pos[1]);
            (o0[2 * n + k], o1[2 * n + k]) = (vel[0], vel[1]);
            (o0[3 * n + k], o1[3 * n + k]) = (brake[0], brake[1]);
        }
        o0[4 * n] = (q[0] + self.terminal[0] * v[0]) / ps[0];
        o1[4 * n] = (q[1] + self.terminal[1] * v[1]) / ps[1];
    }

    /// [`LinearMap::apply_t`] for two degrees of freedom, both adjoint recursions in one pass
    /// (each one's operations as in the one-at-a-time loop); `legs_y` the actuator rows' part
    /// of `y`.
    fn apply_t_pair(&self, y: &[f64], legs_y: &[f64], out: &mut [f64]) {
        let n = self.blocks();
        let (rpd, nl) = (self.rows_per_dof(), self.legs.len());
        let yd = [&y[..rpd], &y[rpd..2 * rpd]];
        let (is, ps, vs) = (self.input_scale, self.position_scale, self.velocity_scale);
        let (stop, ss, term) = (self.stop, self.stop_scale, self.terminal);
        let felt = if self.felt != 0.0 {
            &y[self.felt_offset()..self.felt_offset() + n]
        } else {
            &y[..0]
        };
        let mut pq = [yd[0][4 * n] / ps[0], yd[1][4 * n] / ps[1]];
        let mut pv = [
            yd[0][4 * n] * term[0] / ps[0],
            yd[1][4 * n] * term[1] / ps[1],
        ];
        for k in (0..n).rev() {
            let t = self.tau[k];
            for d in 0..2 {
                pq[d] += yd[d][n + k] / ps[d] + yd[d][3 * n + k] / ss[d];
            }
            if !felt.is_empty() {
                pq[1] += self.felt * felt[k] / is[0];
            }
            if nl > 0 {
                let yl = &legs_y[k * nl..(k + 1) * nl];
                for (d, p) in pq.iter_mut().enumerate() {
                    let s: f64 = self.legs.iter().zip(yl).map(|(c, yi)| c[d] * yi).sum();
                    *p += s / self.leg_scale;
                }
            }
            for d in 0..2 {
                pv[d] += yd[d][2 * n + k] / vs[d] + yd[d][3 * n + k] * stop[d] / ss[d];
            }
            for d in 0..2 {
                out[k * 2 + d] = yd[d][k] + is[d] * (pq[d] * 0.5 * t * t + pv[d] * t);
            }
            if !felt.is_empty() {
                out[k * 2] += felt[k];
            }
            for d in 0..2 {
                pv[d] += pq[d] * t;
            }
        }
    }

    fn blocks(&self) -> usize {
        self.tau.len()
    }
    pub(super) fn rows_per_dof(&self) -> usize {
        4 * self.blocks() + 1
    }
    /// The first actuator row.
    pub(super) fn leg_offset(&self) -> usize {
        self.nd * self.rows_per_dof()
    }
    pub(super) fn leg_rows(&self) -> usize {
        self.legs.len() * self.blocks()
    }
    /// The first felt-force row.
    fn felt_offset(&self) -> usize {
        self.leg_offset() + self.leg_rows()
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
        self.nd * self.rows_per_dof() + self.leg_rows() + self.felt_rows()
    }
    /// Forward: the double integrator from rest.
    fn apply(&self, x: &[f64], out: &mut [f64]) {
        let n = self.blocks();
        if self.nd == 2 {
            self.apply_pair(x, out);
        } else {
            for d in 0..self.nd {
                self.apply_dof(d, x, out);
            }
        }
        if !self.legs.is_empty() {
            // Σ_d J_{i,d}·q_{d,k}, from the position rows just written
            let (off, rpd, nl) = (self.leg_offset(), self.rows_per_dof(), self.legs.len());
            let (dofs, legs) = out.split_at_mut(off);
            let ps = self.position_scale;
            let pos = |d: usize| &dofs[d * rpd + n..d * rpd + 2 * n];
            let rows = legs[..n * nl].chunks_exact_mut(nl);
            if self.nd == 2 {
                for ((row, &p0), &p1) in rows.zip(pos(0)).zip(pos(1)) {
                    for (o, c) in row.iter_mut().zip(&self.legs) {
                        let mut s = 0.0;
                        s += c[0] * p0 * ps[0];
                        s += c[1] * p1 * ps[1];
                        *o = s / self.leg_scale;
                    }
                }
            } else {
                for (row, &p0) in rows.zip(pos(0)) {
                    for (o, c) in row.iter_mut().zip(&self.legs) {
                        let mut s = 0.0;
                        s += c[0] * p0 * ps[0];
                        *o = s / self.leg_scale;
                    }
                }
            }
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
        let legs_y = &y[self.leg_offset()..self.leg_offset() + self.leg_rows()];
        if self.nd == 2 {
            self.apply_t_pair(y, legs_y, out);
        } else {
            for d in 0..self.nd {
                self.apply_t_dof(d, y, legs_y, out);
            }
        }
    }
}

/// The position after `t` seconds from (q0, v0) of changing the velocity at `a` (> 0) to
/// `v_target` and holding it there: the farthest a degree of freedom gets towards the side of
/// `v_target` at that acceleration and speed.
pub(super) fn reach(q0: f64, v0: f64, a: f64, v_target: f64, t: f64) -> f64 {
    if a <= 0.0 {
        return q0 + v0 * t;
    }
    let dv = v_target - v0;
    let u = dv.signum() * a;
    let t_r = dv.abs() / a;
    if t <= t_r {
        q0 + v0 * t + 0.5 * u * t * t
    } else {
        q0 + v0 * t_r + 0.5 * u * t_r * t_r + v_target * (t - t_r)
    }
}

/// Position and velocity after `t` seconds of braking at `a` (≥ 0) from (q0, v0) to rest,
/// then at rest.
pub(super) fn braking(q0: f64, v0: f64, a: f64, t: f64) -> (f64, f64) {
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

#[cfg(test)]
mod tests {
    use super::super::Mpc;
    use super::*;
    use crate::test_support::{Defaults, Rng};

    /// The two-at-a-time passes of the map and its transpose give the one-at-a-time loops'
    /// values bit for bit: the box's and the hexapod's maps, with and without felt rows.
    #[test]
    fn the_paired_passes_equal_the_one_at_a_time_loops() {
        let box_ = Mpc::new(&Defaults::new()).unwrap();
        let hexapod = Mpc::new(&Defaults::preset("hexapod-midsize.ssv")).unwrap();
        let mut rng = Rng(11);
        for m in [&box_, &hexapod] {
            for g in [&m.surge_pitch, &m.sway_roll] {
                let felt = g.felt.as_ref().map(|(map, _)| map);
                assert!(felt.is_some_and(|f| f.felt != 0.0));
                for map in std::iter::once(&g.map).chain(felt) {
                    assert_eq!(map.nd, 2);
                    let x: Vec<f64> = (0..map.cols()).map(|_| rng.uniform(-1.0, 1.0)).collect();
                    let y: Vec<f64> = (0..map.rows()).map(|_| rng.uniform(-1.0, 1.0)).collect();
                    let (mut ax, mut ax1) = (vec![0.0; map.rows()], vec![0.0; map.rows()]);
                    map.apply(&x, &mut ax);
                    // the one-at-a-time rows of the degrees of freedom; the others as apply's
                    ax1.copy_from_slice(&ax);
                    for d in 0..2 {
                        map.apply_dof(d, &x, &mut ax1);
                    }
                    let (mut aty, mut aty1) = (vec![0.0; map.cols()], vec![0.0; map.cols()]);
                    map.apply_t(&y, &mut aty);
                    let legs_y = &y[map.leg_offset()..map.leg_offset() + map.leg_rows()];
                    for d in 0..2 {
                        map.apply_t_dof(d, &y, legs_y, &mut aty1);
                    }
                    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                    assert_eq!(bits(&ax), bits(&ax1));
                    assert_eq!(bits(&aty), bits(&aty1));
                    assert!(map.leg_rows() > 0 || std::ptr::eq(m, &box_));
                }
            }
        }
    }
}
