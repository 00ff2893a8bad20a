//! One group of degrees of freedom (docs/algorithms.md §12): its prediction model discretised
//! per block, the cost condensed to the inputs of all blocks and normalised (fixed at
//! initialisation), and the accepted plan played out between solves.

use super::horizon::Lookahead;
use super::horizon::reference_decays;
use super::legs::LEG_RHO;
use super::rows::{ConstraintMap, DofLimits, PreviewBand, braking, leg_rows, reach, tilt_angle};

/// cnsMpc, a tilt alone with a preview: its felt force at a block end keeps to the band of the
/// vehicle's force there and this long after, s (our choice, measured on the library's FD301
/// runs with preview, docs/algorithms.md §12.9: 0.1 s left two wrong-way cues of 0.74 and 0.55
/// m/s², 0.2 none; 0.3 a larger error) — so the tilt is back before the vehicle's force turns,
/// not only at the turn.
pub(super) const ANTICIPATION: f64 = 0.2;

/// cnsMpc without preview: the vehicle's specific force counts as held on one side while it
/// stays beyond this, m/s² (the design threshold of surge and sway perception,
/// docs/metrics.md), for [`DofLimits::follow`].
pub(super) const HELD_FORCE: f64 = 0.17;
use crate::filters::{Discrete, StateSpace};
use crate::motion::VehicleMotion;
use crate::washout::qp::{Admm, LinearMap, Settings};
use nalgebra::{DMatrix, SVector};

/// The weights of a group's cost outputs and inputs (docs/algorithms.md §12.2).
pub(super) struct GroupWeights<'a> {
    pub(super) outputs: &'a [f64],
    pub(super) effort: &'a [f64],
    pub(super) jerk: &'a [f64],
}

/// One group of degrees of freedom: its model, condensed QP, solver and plan.
///
/// Model: states z (the nd platform double integrators first, `[q_d, q̇_d]` at `2d, 2d+1`,
/// then the organ states), inputs w = [u (nd accelerations); r (the vehicle references)],
/// cost outputs y = C z + D w.
#[derive(Clone, Debug)]
pub(super) struct Group<const NZ: usize, const NW: usize, const NY: usize> {
    pub(super) nd: usize,
    pub(super) model: StateSpace<NZ, NW, NY>,
    /// The model discretised for the last internal step.
    pub(super) step_d: Discrete<NZ, NW, NY>,
    /// Block lengths, s, and their start times.
    pub(super) start: Vec<f64>,
    /// The reference decay `e^{−t/τ_r}` at each block end.
    pub(super) decay_end: Vec<f64>,
    /// The group's references (f and/or ω components, in the order of the model's
    /// reference inputs) of a vehicle motion.
    pub(super) select: fn(&VehicleMotion) -> [f64; 2],
    /// δ of the felt-force rows, m/s².
    pub(super) felt_margin: f64,
    /// cnsMpc, a tilt group whose translation is locked (the FD301): the coupling c_g of its
    /// felt force c_g·angle, which keeps to the false-cue band with a preview through the tilt's
    /// position rows (there are no felt rows).
    pub(super) alone_band: Option<f64>,
    /// cnsMpc, a tilt group (translation + tilt): the coupling c_g of the tilt's felt force
    /// c_g·angle (+g pitch, −g roll, aerospace axes).
    pub(super) tilt_coupling: Option<f64>,
    /// Yaw: with preview the rate rows keep the platform's rate between 0 and the vehicle's
    /// within this margin, rad/s.
    pub(super) rate_band: Option<f64>,
    pub(super) horizon: f64,
    pub(super) map: ConstraintMap,
    pub(super) admm: Admm,
    /// With preview, surge + pitch and sway + roll: the map with the felt-force rows and its
    /// own solver (without preview the problem is the one without them, bit for bit).
    pub(super) felt: Option<(ConstraintMap, Admm)>,
    /// κ: the condensed cost is κ times the cost of docs/algorithms.md §12.2, in the
    /// normalised inputs.
    #[cfg_attr(not(test), allow(dead_code))]
    pub(super) cost_scale: f64,
    /// Linear term q̃ = m_theta · θ, θ = [z; r; u_applied; p_0 … p_{N−1}]
    /// (docs/algorithms.md §12.6), row-major n × np.
    pub(super) m_theta: Vec<f64>,
    pub(super) theta: Vec<f64>,
    pub(super) q: Vec<f64>,
    pub(super) lo: Vec<f64>,
    pub(super) hi: Vec<f64>,
    pub(super) limits: [DofLimits; 2],
    /// On a hexapod, the physical bounds of the actuator rows Σ_d J_{i,d}·q_{d,k}, the lower
    /// ones (`k·6 + i`) then the upper ones, set before each solve (`legs.rs`); else empty.
    pub(super) leg_bounds: Vec<f64>,
    // Dynamic state.
    pub(super) z: SVector<f64, NZ>,
    /// The accepted plan: physical input per block and dof, `plan[k·nd + d]`.
    pub(super) plan: Vec<f64>,
    /// Time since the accepted plan was computed, s.
    pub(super) plan_age: f64,
    /// The input applied in the last internal step.
    pub(super) applied: [f64; 2],
    /// cnsMpc, a tilt group: how long the vehicle's force r[0] has stayed beyond
    /// [`HELD_FORCE`] on the side `held_side` (±1; 0: neither), s.
    pub(super) held: f64,
    pub(super) held_side: f64,
    /// cnsMpc on a box, the surge and sway groups: the translation's travel along the cab's
    /// axis for the next solve, k·ℓL (m) with k of the present yaw
    /// ([`super::cab::travel_factor`]); None: ℓL. Set before each solve (not state).
    pub(super) cab_travel: Option<f64>,
}

impl<const NZ: usize, const NW: usize, const NY: usize> Group<NZ, NW, NY> {
    /// The group of `nd` degrees of freedom of the continuous `model` over the blocks `tau`
    /// (s): the condensed QP ([`sensitivities`], [`condensed_cost`], [`normalise`]), its
    /// constraint map ([`ConstraintMap::new`]) and solvers, the platform at rest.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn new(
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
        // θ = [z; r; u_applied; p_0 … p_{N−1}] (docs/algorithms.md §12.6).
        let np = NZ + nr + nd + nb * nr;
        let horizon: f64 = tau.iter().sum();
        let decays = reference_decays(tau, reference_tau);
        let disc: Vec<Discrete<NZ, NW, NY>> = tau.iter().map(|&t| model.discretize(t)).collect();
        let (gy, fy) = sensitivities(&disc, nd, &decays.mean);
        let (h, m) =
            condensed_cost::<NZ, NW, NY>(&gy, &fy, nd, tau, horizon, sample_period, &weights);
        let map = ConstraintMap::new(nd, tau, &limits, horizon);
        let (kappa, p, m_theta) = normalise(&h, &m, &map.input_scale, nd)?;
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
            start: decays.start,
            decay_end: decays.end,
            select,
            felt_margin: match band {
                PreviewBand::Felt { margin, .. } => margin,
                _ => 0.0,
            },
            alone_band: match band {
                PreviewBand::Felt { coupling, .. }
                    if nd == 2 && limits[0].acceleration == 0.0 && limits[1].tilt_band =>
                {
                    Some(coupling)
                }
                _ => None,
            },
            tilt_coupling: match band {
                PreviewBand::Felt { coupling, .. } if nd == 2 && limits[1].tilt_band => {
                    Some(coupling)
                }
                _ => None,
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
            leg_bounds: Vec::new(),
            z: SVector::zeros(),
            plan: vec![0.0; n],
            plan_age: 0.0,
            applied: [0.0; 2],
            held: 0.0,
            held_side: 0.0,
            cab_travel: None,
        })
    }

    /// On a hexapod: the actuator rows with the coefficients `legs` (per actuator, of this
    /// group's degrees of freedom) and the scale `leg_scale` (`legs.rs`); the solvers set up
    /// again for the map with them, the actuator rows with [`LEG_RHO`] times the ADMM step of
    /// the others.
    pub(super) fn with_legs(
        mut self,
        legs: Vec<[f64; 2]>,
        leg_scale: f64,
        settings: Settings,
    ) -> Result<Self, &'static str> {
        let nb = self.start.len();
        self.leg_bounds = vec![0.0; 2 * legs.len() * nb];
        (self.map.legs, self.map.leg_actuators) = leg_rows(&legs, self.nd);
        self.map.leg_scale = leg_scale;
        let p = self.admm.p().to_vec();
        let bad = |_| "the condensed cost is not positive definite";
        // Per-row ρ (qp.rs): the actuator rows LEG_RHO times the others' step.
        let weights = |map: &ConstraintMap| {
            let legs = map.leg_offset()..map.leg_offset() + map.leg_rows();
            (0..map.rows())
                .map(|i| if legs.contains(&i) { LEG_RHO } else { 1.0 })
                .collect::<Vec<f64>>()
        };
        self.admm =
            Admm::with_row_rho(&p, &self.map, settings, &weights(&self.map)).map_err(bad)?;
        if let Some((fmap, fadmm)) = self.felt.as_mut() {
            fmap.legs = self.map.legs.clone();
            fmap.leg_actuators = self.map.leg_actuators.clone();
            fmap.leg_scale = leg_scale;
            *fadmm = Admm::with_row_rho(&p, fmap, settings, &weights(fmap)).map_err(bad)?;
        }
        let rows = self
            .felt
            .as_ref()
            .map_or(self.map.rows(), |(m, _)| m.rows());
        self.lo = vec![0.0; rows];
        self.hi = vec![0.0; rows];
        Ok(self)
    }

    /// The planned input of dof d at time t after the plan was made (None past its end).
    pub(super) fn plan_at(&self, t: f64, d: usize) -> Option<f64> {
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

    /// Advances the state by one internal step `dt` with the vehicle references `r`,
    /// playing out the plan (or braking past its end).
    pub(super) fn advance(&mut self, r: &[f64], dt: f64) {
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
        if self.tilt_coupling.is_some() && self.limits[1].follow > 0.0 {
            let side = if r[0] > HELD_FORCE {
                1.0
            } else if r[0] < -HELD_FORCE {
                -1.0
            } else {
                0.0
            };
            self.held = if side != 0.0 && side == self.held_side {
                self.held + dt
            } else {
                0.0
            };
            self.held_side = side;
        }
    }

    /// New planned limits (after a retune); a state outside them is moved inside (the
    /// output stage smooths the jump).
    pub(super) fn set_limits(&mut self, limits: [DofLimits; 2]) {
        self.limits = limits;
        for (d, lim) in limits.iter().enumerate().take(self.nd) {
            self.z[2 * d] = self.z[2 * d].clamp(-lim.position, lim.position);
            self.z[2 * d + 1] = self.z[2 * d + 1].clamp(-lim.velocity, lim.velocity);
        }
    }

    /// The normalised cost matrix P of the condensed problem (row-major).
    #[cfg(test)]
    pub(super) fn admm_p(&self) -> Vec<f64> {
        self.admm.p().to_vec()
    }

    /// Position and velocity of dof d.
    pub(super) fn dof(&self, d: usize) -> (f64, f64) {
        (self.z[2 * d], self.z[2 * d + 1])
    }

    /// Anti-windup: the platform states of dof `d` set to the motion the output stage
    /// commanded (position and its rate); the next solve plans from there.
    pub(super) fn rebase_dof(&mut self, d: usize, position: f64, rate: f64) {
        self.z[2 * d] = position;
        self.z[2 * d + 1] = rate;
    }
}

/// cnsMpc's translation along the cab's axes, a state beyond its travel (a yaw turned the box
/// under it): the least return its position rows ask, accelerating at 0.1 m/s² (below the
/// 0.17 m/s² threshold of docs/metrics.md) to 0.1 m/s (docs/algorithms.md §12.9; measured:
/// without it the parked return test left the sway 6 cm off for 200 s).
pub(super) const CAB_RETURN: (f64, f64) = (0.1, 0.1);

/// The bounds of the rows at every solve (the row families of `rows.rs`).
impl<const NZ: usize, const NW: usize, const NY: usize> Group<NZ, NW, NY> {
    /// The bounds of every degree of freedom's rows: the planned limits less the free motion
    /// from the current state, for the present references `r` and the preview if any.
    pub(super) fn set_bounds(&mut self, r: &[f64], preview: Option<&Lookahead>) {
        let nb = self.start.len();
        let rpd = self.map.rows_per_dof();
        for d in 0..self.nd {
            let lim = self.limits[d];
            let (q0, v0) = (self.z[2 * d], self.z[2 * d + 1]);
            let o = d * rpd;
            let (is, ps, vs) = (
                self.map.input_scale[d],
                self.map.position_scale[d],
                self.map.velocity_scale[d],
            );
            let position = if preview.is_some() {
                lim.position_preview
            } else {
                lim.position
            };
            // cnsMpc: widened to what braking at ℓA from the state now gives (the bound
            // changes when a preview starts or ends); mpc: the bound as it is.
            let widen = |qb: f64| {
                if lim.tilt_band {
                    ((-position).min(qb), position.max(qb))
                } else {
                    (-position, position)
                }
            };
            // cnsMpc's translation along the cab's axes: within its travel for the yaw now,
            // widened to what braking at ℓA from the state now gives; a state beyond it comes
            // back at least as [`CAB_RETURN`] does (at `t` s, the block end; None: the
            // terminal row), so that it is not parked where a yaw left it.
            let cab_travel = if d == 0 { self.cab_travel } else { None };
            let bound = |qb: f64, t: Option<f64>| match cab_travel {
                Some(travel) => {
                    let (lo, hi) = (-position.min(travel), position.min(travel));
                    let (a, v) = CAB_RETURN;
                    let (up, down) = match t {
                        Some(t) => (
                            qb.max(reach(q0, v0, a, v, t)),
                            qb.min(reach(q0, v0, a, -v, t)),
                        ),
                        None => (qb, qb),
                    };
                    (lo.min(up), hi.max(down))
                }
                None => widen(qb),
            };
            // cnsMpc without preview: once the vehicle's force f has held its side for the
            // hold time, the tilt's bound F there grows to F + k·|f| (felt as c_g·angle; the
            // pitch only while accelerating), inside ℓL; F on the other side. Widened to the
            // nearest the tilt can come at ℓA and the tilt rate, so that when the extra ends
            // it returns at that rate ([`DofLimits::follow`]).
            let follow = match (self.tilt_coupling, preview) {
                (Some(c), None) if d == 1 && lim.follow > 0.0 => {
                    let f = r[0];
                    let base = crate::frames::GRAVITY * crate::math::sin(position);
                    let extra = if self.held >= lim.hold_time
                        && f * self.held_side > 0.0
                        && f * lim.follow_side >= 0.0
                    {
                        lim.follow * f.abs()
                    } else {
                        0.0
                    };
                    let far = lim.stop_position.min(tilt_angle(base + extra));
                    Some(if (f >= 0.0) == (c > 0.0) {
                        (-position, far.max(position))
                    } else {
                        (-far.max(position), position)
                    })
                }
                _ => None,
            };
            for k in 0..nb {
                let t_end = self.start[k] + self.map.tau[k];
                let qf = q0 + v0 * t_end;
                self.lo[o + k] = -lim.acceleration / is;
                self.hi[o + k] = lim.acceleration / is;
                let (qb, vb) = braking(q0, v0, lim.acceleration, t_end);
                let (plo, phi) = match (self.alone_band, preview) {
                    (Some(c), Some(_)) if d == 1 => {
                        // A tilt alone with a preview: its felt force c_g·angle between 0
                        // and the vehicle's within δ_f (the felt rows' band), there and
                        // [`ANTICIPATION`] later, and inside the bound; widened to the nearest
                        // the tilt can come at ℓA and the tilt rate (never infeasible by itself).
                        let k2 = (k..nb)
                            .find(|&j| self.start[j] + self.map.tau[j] >= t_end + ANTICIPATION)
                            .unwrap_or(k);
                        let (f, f2) = (
                            self.reference_at_end(r, preview, k, 0),
                            self.reference_at_end(r, preview, k2, 0),
                        );
                        let (flo, fhi) = (
                            f.min(0.0).max(f2.min(0.0)) - self.felt_margin,
                            f.max(0.0).min(f2.max(0.0)) + self.felt_margin,
                        );
                        let (alo, ahi) = if c > 0.0 {
                            (flo / c, fhi / c)
                        } else {
                            (fhi / c, flo / c)
                        };
                        let (lo, hi) = ((-position).max(alo), position.min(ahi));
                        let (a, v) = (lim.acceleration, lim.tilt_rate.unwrap_or(lim.velocity));
                        (
                            lo.min(reach(q0, v0, a, v, t_end)),
                            hi.max(reach(q0, v0, a, -v, t_end)),
                        )
                    }
                    _ => match follow {
                        Some((lo, hi)) => {
                            let (a, v) = (lim.acceleration, lim.tilt_rate.unwrap_or(lim.velocity));
                            (
                                lo.min(reach(q0, v0, a, v, t_end)),
                                hi.max(reach(q0, v0, a, -v, t_end)),
                            )
                        }
                        None => bound(qb, Some(t_end)),
                    },
                };
                self.lo[o + nb + k] = (plo - qf) / ps;
                self.hi[o + nb + k] = (phi - qf) / ps;
                let (vlo, vhi) = self.velocity_bounds(d, k, r, preview);
                self.lo[o + 2 * nb + k] = (vlo - v0) / vs;
                self.hi[o + 2 * nb + k] = (vhi - v0) / vs;
                // Planned stop |q + c_s·q̇| ≤ ℓL, widened to what braking at ℓA from the
                // state now gives (never infeasible by itself, e.g. after a rebase).
                let c = self.map.stop[d];
                let free = qf + c * v0;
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
            let (qb, vb) = braking(q0, v0, lim.acceleration, self.horizon);
            let (tlo, thi) = match follow {
                Some((lo, hi)) => {
                    let qt_b = qb + self.map.terminal[d] * vb;
                    (lo.min(qt_b), hi.max(qt_b))
                }
                None => bound(qb + self.map.terminal[d] * vb, None),
            };
            self.lo[o + 4 * nb] = (tlo - qt) / ps;
            self.hi[o + 4 * nb] = (thi - qt) / ps;
        }
        self.set_leg_bounds();
    }

    /// The actuator rows' bounds: the budget of `leg_bounds`, of the actuators sharing a row
    /// the tightest, less the free motion from the current state, widened to what braking at
    /// ℓA from the state now gives (never infeasible by itself).
    fn set_leg_bounds(&mut self) {
        let (nb, nl, nr) = (
            self.start.len(),
            self.map.leg_actuators.len(),
            self.map.legs.len(),
        );
        let off = self.nd * self.map.rows_per_dof();
        for k in 0..nb {
            let t_end = self.start[k] + self.map.tau[k];
            let (lo, hi) = (&mut self.lo[off + k * nr..], &mut self.hi[off + k * nr..]);
            lo[..nr].fill(f64::NEG_INFINITY);
            hi[..nr].fill(f64::INFINITY);
            for (i, a) in self.map.leg_actuators.iter().enumerate() {
                let Some(r) = a.row else { continue };
                let (b_lo, b_hi) = (
                    self.leg_bounds[k * nl + i] / a.factor,
                    self.leg_bounds[(nb + k) * nl + i] / a.factor,
                );
                let (b_lo, b_hi) = if a.factor > 0.0 {
                    (b_lo, b_hi)
                } else {
                    (b_hi, b_lo)
                };
                lo[r] = lo[r].max(b_lo);
                hi[r] = hi[r].min(b_hi);
            }
            for (r, c) in self.map.legs.iter().enumerate() {
                let (mut free, mut brake) = (0.0, 0.0);
                for (d, cd) in c.iter().enumerate().take(self.nd) {
                    let (q0, v0) = (self.z[2 * d], self.z[2 * d + 1]);
                    free += cd * (q0 + v0 * t_end);
                    brake += cd * braking(q0, v0, self.limits[d].acceleration, t_end).0;
                }
                lo[r] = (lo[r].min(brake) - free) / self.map.leg_scale;
                hi[r] = (hi[r].max(brake) - free) / self.map.leg_scale;
            }
        }
    }

    /// The bounds of dof d's velocity at the end of block k (physical, rad/s or m/s): the
    /// planned limit; for the tilt relative to the reference's rate; for yaw with preview
    /// within the false-cue band; the last two widened to what the platform can reach.
    pub(super) fn velocity_bounds(
        &self,
        d: usize,
        k: usize,
        r: &[f64],
        preview: Option<&Lookahead>,
    ) -> (f64, f64) {
        let lim = self.limits[d];
        let v0 = self.z[2 * d + 1];
        let t_end = self.start[k] + self.map.tau[k];
        let (mut vlo, mut vhi) = (-lim.velocity, lim.velocity);
        if let Some(tilt_rate) = lim.tilt_rate {
            // |q̇ − ω_ref(t)| ≤ tilt rate, widened to what the platform can reach
            // from its rate now (the bound is never infeasible by itself).
            let w = self.reference_at_end(r, preview, k, r.len() - 1);
            let reach = lim.acceleration * t_end;
            let (wlo, whi) = if lim.tilt_band {
                // cnsMpc: between 0 and the vehicle's rate; without preview on a hexapod
                // between 0 and a share of it ([`DofLimits::rate_share`]).
                let c = if preview.is_none() {
                    lim.rate_share
                } else {
                    1.0
                };
                (c * w.min(0.0), c * w.max(0.0))
            } else {
                (w, w)
            };
            vlo = vlo.max((wlo - tilt_rate).min(v0 + reach));
            vhi = vhi.min((whi + tilt_rate).max(v0 - reach));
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
        (vlo, vhi)
    }

    /// Whether the felt-force rows are in force: with a preview, and for cnsMpc (its tilt
    /// groups with a translation) without one too, the band then that of the vehicle's present
    /// force decaying as the plan assumes (docs/algorithms.md §12.9).
    pub(super) fn felt_rows(&self, preview: Option<&Lookahead>) -> bool {
        preview.is_some() || self.tilt_coupling.is_some()
    }

    /// With felt-force rows in force: their bounds, the felt force between 0 and the
    /// vehicle's, within the margin (docs/algorithms.md §12.7, the false-cue bands).
    pub(super) fn set_felt_bounds(&mut self, r: &[f64], preview: Option<&Lookahead>) {
        let nb = self.start.len();
        let rows = self.map.rows();
        if let (true, Some((fmap, _))) = (self.felt_rows(preview), self.felt.as_ref()) {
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
    }
}

/// The references over the horizon (`horizon.rs`).
impl<const NZ: usize, const NW: usize, const NY: usize> Group<NZ, NW, NY> {
    /// Reference component `c` of the group at the end of block k (docs/algorithms.md §12.6
    /// and §12.7), from the present references `r` and the preview if any: the present value
    /// decaying as e^{−t/τ_r}, or with a preview its value there plus the decaying present
    /// mismatch.
    pub(super) fn reference_at_end(
        &self,
        r: &[f64],
        preview: Option<&Lookahead>,
        k: usize,
        c: usize,
    ) -> f64 {
        match preview {
            None => r[c] * self.decay_end[k],
            Some(p) => {
                (self.select)(&p.end[k])[c] + (r[c] - (self.select)(&p.now)[c]) * self.decay_end[k]
            }
        }
    }
}

/// Output sensitivities of the blocks' models `disc` (nd inputs first, then the references):
/// Y (the outputs at every block end, stacked nb·NY) = gy·u + fy·θ, u the inputs of all
/// blocks (`u[k·nd + d]`), θ = [z; r; u_applied; p_0 … p_{N−1}] with the references r
/// entering block k as `decay[k]·r` (the u_applied columns of fy are 0: they enter the jerk
/// term only, [`condensed_cost`]).
fn sensitivities<const NZ: usize, const NW: usize, const NY: usize>(
    disc: &[Discrete<NZ, NW, NY>],
    nd: usize,
    decay: &[f64],
) -> (DMatrix<f64>, DMatrix<f64>) {
    let nb = disc.len();
    let nr = NW - nd;
    let np = NZ + nr + nd + nb * nr;
    let rows = nb * NY;
    let mut gy = DMatrix::<f64>::zeros(rows, nb * nd);
    let mut fy = DMatrix::<f64>::zeros(rows, np);
    for kb in 0..nb {
        for d in 0..nd {
            block_response(disc, kb, d, &mut gy, kb * nd + d);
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
            block_response(disc, kb, nd + c, &mut fy, NZ + nr + nd + kb * nr + c);
        }
    }
    (gy, fy)
}

/// Column `col` of `out`: the outputs at the block ends (from rest) of a unit input `input`
/// of the model over block `kb` alone.
fn block_response<const NZ: usize, const NW: usize, const NY: usize>(
    disc: &[Discrete<NZ, NW, NY>],
    kb: usize,
    input: usize,
    out: &mut DMatrix<f64>,
    col: usize,
) {
    let mut z = SVector::<f64, NZ>::zeros();
    for (k, dk) in disc.iter().enumerate().skip(kb) {
        let mut w = SVector::<f64, NW>::zeros();
        if k == kb {
            w[input] = 1.0;
        }
        let y = dk.step(&mut z, &w);
        for i in 0..NY {
            out[(k * NY + i, col)] = y[i];
        }
    }
}

/// The condensed cost ½ uᵀ h u + uᵀ m θ (up to a constant) of the outputs Y = gy·u + fy·θ:
/// each block's outputs weighted by its length over the `horizon`, the effort, and the
/// jerk Δu_k²/τ̄_k (Δu_0 against the input applied now, θ's u_applied part; τ̄_0 with the
/// `sample_period`) (docs/algorithms.md §12.2).
fn condensed_cost<const NZ: usize, const NW: usize, const NY: usize>(
    gy: &DMatrix<f64>,
    fy: &DMatrix<f64>,
    nd: usize,
    tau: &[f64],
    horizon: f64,
    sample_period: f64,
    weights: &GroupWeights,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let nb = tau.len();
    let nr = NW - nd;
    let rows = nb * NY;
    let mut omega = DMatrix::<f64>::zeros(rows, rows);
    for k in 0..nb {
        for i in 0..NY {
            omega[(k * NY + i, k * NY + i)] = 2.0 * tau[k] / horizon * weights.outputs[i];
        }
    }
    let gto = gy.transpose() * &omega;
    let mut h = &gto * gy;
    let mut m = &gto * fy;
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
    (h, m)
}

/// The cost in the normalised inputs x = u / scale (`input_scale[d]` of dof d), scaled to a
/// unit mean diagonal: κ, P = κ·S h S and m_theta = κ·S m (both row-major).
fn normalise(
    h: &DMatrix<f64>,
    m: &DMatrix<f64>,
    input_scale: &[f64; 2],
    nd: usize,
) -> Result<(f64, Vec<f64>, Vec<f64>), &'static str> {
    let (n, np) = (h.nrows(), m.ncols());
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
    Ok((kappa, p, m_theta))
}
