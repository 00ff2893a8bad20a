//! Model-predictive motion cueing (`algorithm = mpc`, issue 13): the platform motion is
//! planned over a horizon **with** the platform's limits as hard constraints and the
//! driver's vestibular organs in the cost, re-planned every `mpc.samplePeriod`, inside
//! `fmi2DoStep`. Four independent groups of degrees of freedom (surge + pitch, sway + roll,
//! heave, yaw), each a condensed QP solved by the in-crate ADMM ([`crate::washout::qp`]).
//!
//! docs/algorithms.md §12 gives the equations, the rationale and the measurements: the
//! prediction model, the cost, the constraint rows (a table), the horizon and its move
//! blocking, the reference with and without preview, the solver and its fallback.
//!
//! The files, one idea each:
//! - this one: the [`Mpc`] (its parameters, the four groups, the staggered re-planning);
//! - `models`: the continuous prediction models (tilt, heave, yaw; the canal without its
//!   adaptation);
//! - `problem`: a group, its condensed QP set up at initialisation and its plan played out;
//! - `cab`: cnsMpc's translation along the cab's yawed axes;
//! - `legs`: on a hexapod, the actuator rows' model and their bounds from every group's plan;
//! - `rows`: the constraint rows (planned limits, the linear map, the bounds of every solve);
//! - `solve`: a re-plan (linear term, warm start, the ADMM with and without the band);
//! - `horizon`: the blocks ([`block_lengths`]), the reference's decay and the preview over
//!   the blocks;
//! - `state`: the FMU-state serialisation.

mod cab;
#[cfg(test)]
mod explore;
mod horizon;
mod legs;
mod models;
mod problem;
mod rows;
mod solve;
mod state;
#[cfg(test)]
mod tests;

pub use horizon::block_lengths;
pub use rows::SCALE_RATIO;
pub use solve::ACCEPT_RESIDUAL;

use crate::filters::StateSpace;
use crate::frames::GRAVITY;
use crate::motion::{PlatformDemand, PlatformMotion, VehicleMotion};
use crate::params::{ParamError, ParamSource, non_negative, positive};
use crate::perception::linear::Plane;
use crate::perception::observer::Observer;
use crate::perception::vestibular::{Canal, Otolith};
use crate::preview::Table;
use crate::variables::names::{self, mpc};
use crate::washout::qp::{Outcome, Settings};
use horizon::Lookahead;
use legs::{AXES, Legs};
use nalgebra::Vector3;
use problem::{Group, GroupWeights};
use rows::{DofLimits, PreviewBand, TiltRule, planned_limits};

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
    /// Iterations of every group solve together (a diagnostic: not in the FMU state).
    pub iterations: u64,
    /// Largest iteration count of one internal step after the first (summed over the groups
    /// that solved in it; with the staggering one group).
    pub max_step_iterations: u32,
}

/// The phase of each group's solve within the sample period (surge+pitch, sway+roll, heave,
/// yaw), as a fraction of it, rounded to whole internal steps: the two large groups (2·blocks
/// variables) half a period apart, the small ones between them.
pub const SOLVE_PHASE: [f64; 4] = [0.0, 0.5, 0.25, 0.75];

/// The model-predictive washout (docs/algorithms.md §12): `mpc` ([`Mpc`]) and, with the
/// linearised CNS in its groups' models and its perceived error in the cost, `cnsMpc`
/// ([`CnsMpc`], §12.9). The sizes are those of the groups' models: the tilt groups' states
/// TZ and outputs TY, heave's outputs HY (yaw's model is the mpc's in both, §12.9).
#[derive(Clone, Debug)]
pub struct Planner<const TZ: usize, const TY: usize, const HY: usize> {
    surge_pitch: Group<TZ, 4, TY>,
    sway_roll: Group<TZ, 4, TY>,
    heave: Group<4, 2, HY>,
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
    /// On a hexapod, the actuator rows' model (`legs.rs`; not state).
    legs: Option<Legs>,
    /// How the tilt is bounded (the mpc's rule, or the cnsMpc's).
    tilt: TiltRule,
    /// The surge and sway groups plan along the cab's yawed axes (`cab.rs`; cnsMpc on a
    /// box): each step's increments of their plan are turned by the yaw into the demand,
    /// which holds the base-frame translation (in the FMU state).
    cab_frame: bool,
    /// With `cab_frame`: the base-frame room of the turned translation, [`CAB_ROOM`] of the
    /// output stage's idle zone (1 − z)·L of surge and sway (m; z = `platform.softZone`).
    cab_room: [f64; 2],
}

/// `algorithm = mpc`: the groups' models of docs/algorithms.md §12.1.
pub type Mpc = Planner<8, 8, 4>;

/// `algorithm = cnsMpc`: the tilt and heave groups' models with the linearised CNS (§12.8);
/// yaw as the mpc's (§12.9 says why).
pub type CnsMpc = Planner<13, 10, 5>;

/// The continuous models of the four groups and the weights of the outputs they have beyond
/// the mpc's (the perceived errors p_f, p_ω of §12.8; unused by the mpc's models).
struct Models<const TZ: usize, const TY: usize, const HY: usize> {
    surge_pitch: StateSpace<TZ, 4, TY>,
    sway_roll: StateSpace<TZ, 4, TY>,
    heave: StateSpace<4, 2, HY>,
    yaw: StateSpace<4, 2, 4>,
    /// Weights of p_f (s⁴/m²) and p_ω (s²/rad²).
    perceived: [f64; 2],
    /// How the tilt is bounded.
    tilt: TiltRule,
    /// The parameter of the reference's time constant τ_r (§12.6).
    reference_time_constant: &'static str,
}

/// Whether the surge and sway groups plan along the cab's axes: the rule asks for it
/// (cnsMpc), on a box (not a hexapod, not the FD301) with both translations free — a locked
/// surge or sway is locked along the base's axis, which a turned plan would move.
fn turns_with_cab(rule: TiltRule, hexapod: bool, fd301: bool, lim: &[DofLimits; 6]) -> bool {
    rule.cab_frame && !hexapod && !fd301 && lim[0].position > 0.0 && lim[1].position > 0.0
}

/// With the translation in the cab frame: [`CAB_ROOM`]·(1 − z)·L of surge and sway, m
/// (`Planner::cab_room`).
fn cab_room(src: &dyn ParamSource, cab_frame: bool) -> Result<[f64; 2], ParamError> {
    if !cab_frame {
        return Ok([f64::INFINITY; 2]);
    }
    let env = crate::limits::Envelope::from_source(src)?;
    Ok([0, 1].map(|i| CAB_ROOM * (1.0 - env.soft_zone) * env.position[i]))
}

/// The share of the output stage's idle zone (1 − z)·L that cnsMpc's turned translation plans
/// in: the rest is for the solver's tolerance and the yaw's change between solves (measured:
/// with 1, the halved envelope's step steer held the sway at 0.400–0.401 m of a 0.4 m idle
/// zone, 9 % of its steps shaped; docs/algorithms.md §12.9).
const CAB_ROOM: f64 = 0.97;

/// ℓ = `mpc.limitFraction`, in (0, 1].
fn fraction(src: &dyn ParamSource) -> Result<f64, ParamError> {
    let f = positive(src, mpc::LIMIT_FRACTION)?;
    if f > 1.0 {
        return Err(ParamError::new(
            mpc::LIMIT_FRACTION,
            format!("must be <= 1, got {f}"),
        ));
    }
    Ok(f)
}

/// `mpc.samplePeriod` (s), `mpc.horizon` (s) and `mpc.blocks`, checked: 1 to 200 blocks, the
/// horizon between `mpc.blocks` and 1e5 sample periods.
fn horizon_parameters(src: &dyn ParamSource) -> Result<(f64, f64, i32), ParamError> {
    let ts = positive(src, mpc::SAMPLE_PERIOD)?;
    let horizon = positive(src, mpc::HORIZON)?;
    let blocks = src.integer(mpc::BLOCKS);
    if !(1..=200).contains(&blocks) {
        return Err(ParamError::new(
            mpc::BLOCKS,
            format!("must be in 1..=200, got {blocks}"),
        ));
    }
    let samples = (horizon / ts).round();
    if samples < f64::from(blocks) || samples > 1e5 {
        return Err(ParamError::new(
            format!("{}, {}, {}", mpc::HORIZON, mpc::SAMPLE_PERIOD, mpc::BLOCKS),
            format!(
                "the horizon must hold between {} and 1e5 sample periods, got {samples} for {blocks} blocks",
                mpc::BLOCKS
            ),
        ));
    }
    Ok((ts, horizon, blocks))
}

/// The weights of the cost, `mpc.weight.*` (docs/algorithms.md §12.2), each ≥ 0.
struct Weights {
    perceived_force: f64,
    perceived_rate: f64,
    force: f64,
    rate: f64,
    position: f64,
    velocity: f64,
    angle: f64,
    angle_rate: f64,
    yaw: f64,
    acceleration: f64,
    angular_acceleration: f64,
    jerk: f64,
    angular_jerk: f64,
}

impl Weights {
    fn from_source(src: &dyn ParamSource) -> Result<Self, ParamError> {
        let w = |name: &str| non_negative(src, name);
        Ok(Weights {
            perceived_force: w(mpc::weight::PERCEIVED_SPECIFIC_FORCE)?,
            perceived_rate: w(mpc::weight::PERCEIVED_ANGULAR_VELOCITY)?,
            force: w(mpc::weight::SPECIFIC_FORCE)?,
            rate: w(mpc::weight::ANGULAR_VELOCITY)?,
            position: w(mpc::weight::POSITION)?,
            velocity: w(mpc::weight::VELOCITY)?,
            angle: w(mpc::weight::ANGLE)?,
            angle_rate: w(mpc::weight::ANGLE_RATE)?,
            yaw: w(mpc::weight::YAW)?,
            acceleration: w(mpc::weight::ACCELERATION)?,
            angular_acceleration: w(mpc::weight::ANGULAR_ACCELERATION)?,
            jerk: w(mpc::weight::JERK)?,
            angular_jerk: w(mpc::weight::ANGULAR_JERK)?,
        })
    }
}

/// `mpc.solver.maxIterations` (1 to 100 000) and the ADMM's settings (`mpc.solver.rho`,
/// `mpc.solver.tolerance`; σ and the relaxation α fixed).
fn solver_parameters(src: &dyn ParamSource) -> Result<(u32, Settings), ParamError> {
    let max_iterations = src.integer(mpc::solver::MAX_ITERATIONS);
    if !(1..=100_000).contains(&max_iterations) {
        return Err(ParamError::new(
            mpc::solver::MAX_ITERATIONS,
            format!("must be in 1..=100000, got {max_iterations}"),
        ));
    }
    let settings = Settings {
        rho: positive(src, mpc::solver::RHO)?,
        sigma: 1e-6,
        alpha: 1.6,
        tolerance: positive(src, mpc::solver::TOLERANCE)?,
    };
    Ok((max_iterations as u32, settings))
}

/// What the four groups share at initialisation: the blocks (s), the sample period and
/// τ_r (s), the weights, the solver's settings and the margins of the preview's bands.
struct Design<'a> {
    tau: &'a [f64],
    sample_period: f64,
    reference_tau: f64,
    weights: Weights,
    settings: Settings,
    force_margin: f64,
    rate_margin: f64,
    /// The weights of the outputs beyond the mpc's: p_f, p_ω (§12.8).
    perceived: [f64; 2],
}

impl Design<'_> {
    /// A tilt group (surge + pitch: `coupling` = g, sway + roll: −g; the otolith of surge and
    /// sway, the canal of pitch and roll) with the planned limits `l` (translation, tilt) and
    /// the vehicle's references `select` (f, ω).
    fn tilt<const NZ: usize, const NY: usize>(
        &self,
        model: StateSpace<NZ, 4, NY>,
        coupling: f64,
        l: [DofLimits; 2],
        select: fn(&VehicleMotion) -> [f64; 2],
    ) -> Result<Group<NZ, 4, NY>, &'static str> {
        let w = &self.weights;
        let outputs = self.outputs(&[
            w.perceived_force,
            w.perceived_rate,
            w.force,
            w.rate,
            w.position,
            w.velocity,
            w.angle,
            w.angle_rate,
        ]);
        Group::new(
            model,
            2,
            self.tau,
            self.sample_period,
            self.reference_tau,
            GroupWeights {
                outputs: &outputs[..NY],
                effort: &[w.acceleration, w.angular_acceleration],
                jerk: &[w.jerk, w.angular_jerk],
            },
            l,
            self.settings,
            select,
            PreviewBand::Felt {
                coupling,
                margin: self.force_margin,
            },
        )
    }

    /// The tilt groups' output weights: the mpc's `base`, then p_f and p_ω (§12.8).
    fn outputs(&self, base: &[f64; 8]) -> Vec<f64> {
        let mut v = base.to_vec();
        v.extend_from_slice(&self.perceived);
        v
    }

    /// The heave group with the planned limits `l`; no preview band.
    fn heave<const NY: usize>(
        &self,
        model: StateSpace<4, 2, NY>,
        l: DofLimits,
    ) -> Result<Group<4, 2, NY>, &'static str> {
        let w = &self.weights;
        let mut outputs = vec![w.perceived_force, w.force, w.position, w.velocity];
        outputs.push(self.perceived[0]);
        Group::new(
            model,
            1,
            self.tau,
            self.sample_period,
            self.reference_tau,
            GroupWeights {
                outputs: &outputs[..NY],
                effort: &[w.acceleration],
                jerk: &[w.jerk],
            },
            [l, DofLimits::default()],
            self.settings,
            |m| [m.specific_force.z + GRAVITY, 0.0],
            PreviewBand::None,
        )
    }

    /// The yaw group with the planned limits `l`; with preview its rate band.
    fn yaw<const NZ: usize, const NY: usize>(
        &self,
        model: StateSpace<NZ, 2, NY>,
        l: DofLimits,
    ) -> Result<Group<NZ, 2, NY>, &'static str> {
        let w = &self.weights;
        let mut outputs = vec![w.perceived_rate, w.rate, w.yaw, w.angle_rate];
        outputs.push(self.perceived[1]);
        Group::new(
            model,
            1,
            self.tau,
            self.sample_period,
            self.reference_tau,
            GroupWeights {
                outputs: &outputs[..NY],
                effort: &[w.angular_acceleration],
                jerk: &[w.angular_jerk],
            },
            [l, DofLimits::default()],
            self.settings,
            |m| [m.angular_velocity.z, 0.0],
            PreviewBand::Rate {
                margin: self.rate_margin,
            },
        )
    }
}

/// The vehicle's references of the groups now (f_x, ω_y; f_y, ω_x; f_z + g; ω_z), a
/// non-finite component as 0.
struct References {
    surge_pitch: [f64; 2],
    sway_roll: [f64; 2],
    heave: [f64; 1],
    yaw: [f64; 1],
}

impl References {
    fn of(input: &VehicleMotion) -> Self {
        let f = input.specific_force;
        let w = input.angular_velocity;
        // A non-finite input never reaches the plan (the FMI layer refuses it anyway).
        let ok = |x: f64| if x.is_finite() { x } else { 0.0 };
        References {
            surge_pitch: [ok(f.x), ok(w.y)],
            sway_roll: [ok(f.y), ok(w.x)],
            heave: [ok(f.z + GRAVITY)],
            yaw: [ok(w.z)],
        }
    }
}

impl Mpc {
    /// Reads and checks the parameters (`mpc.*`, the envelope in force, `tilt.rateLimit`),
    /// builds the four condensed problems and their solvers. The platform starts at rest.
    pub fn new(src: &dyn ParamSource) -> Result<Self, ParamError> {
        let valid = "valid organ constants";
        let tilt =
            |c| models::tilt_model(c, &Otolith::SURGE_SWAY, &Canal::PITCH_ROLL).expect(valid);
        Planner::build(
            src,
            Models {
                surge_pitch: tilt(GRAVITY),
                sway_roll: tilt(-GRAVITY),
                heave: models::heave_model(&Otolith::HEAVE).expect(valid),
                yaw: models::yaw_model(&Canal::YAW).expect(valid),
                perceived: [0.0; 2],
                tilt: TiltRule::MPC,
                reference_time_constant: mpc::reference::TIME_CONSTANT,
            },
        )
    }
}

impl CnsMpc {
    /// [`Mpc::new`] with the linearised CNS of the `cns.*` parameters in the groups' models
    /// (docs/algorithms.md §12.8; its canals without their adaptation, as the mpc's organs),
    /// the weights `cnsMpc.weight.*` on its perceived errors, its own tilt rule (the bound with
    /// the translation's masking, the rate band: `cnsMpc.tilt.*`) and reference time constant.
    /// The CNS must have its otolith low-pass off (the linearisation does not cover it).
    pub fn new(src: &dyn ParamSource) -> Result<Self, ParamError> {
        Planner::build(src, Self::models(src)?)
    }

    /// The models, weights and rules of [`CnsMpc::new`].
    fn models(src: &dyn ParamSource) -> Result<Models<13, 10, 5>, ParamError> {
        let gains = Observer::new(src)?.gains().without_canal_adaptation();
        let no_low_pass = || {
            ParamError::new(
                names::cns::otolith::LOW_PASS_FREQUENCY,
                "must be 0 with algorithm = cnsMpc (its linearised CNS has no otolith low-pass)",
            )
        };
        let (oto, canal) = (&Otolith::SURGE_SWAY, &Canal::PITCH_ROLL);
        let tilt = |p| models::tilt_model_cns(p, &gains, oto, canal).ok_or_else(no_low_pass);
        Ok(Models {
            surge_pitch: tilt(Plane::SurgePitch)?,
            sway_roll: tilt(Plane::SwayRoll)?,
            heave: models::heave_model_cns(&gains, &Otolith::HEAVE).ok_or_else(no_low_pass)?,
            // Not yaw_model_cns: its slow internal-model mode (τ̂(1 + K_ω) = 23 s) keeps
            // the after-effect of a yaw the platform could not follow, and the plan
            // chases it instead of returning (docs/algorithms.md §12.9).
            yaw: models::yaw_model(&Canal::YAW).expect("valid organ constants"),
            perceived: [
                non_negative(src, names::cns_mpc::weight::PERCEIVED_SPECIFIC_FORCE)?,
                non_negative(src, names::cns_mpc::weight::PERCEIVED_ANGULAR_VELOCITY)?,
            ],
            tilt: TiltRule::CNS_MPC,
            reference_time_constant: names::cns_mpc::reference::TIME_CONSTANT,
        })
    }

    /// cnsMpc's models with the mpc's tilt rule and reference time constant (a test's
    /// comparison with the mpc).
    #[cfg(test)]
    fn with_mpc_rules(src: &dyn ParamSource) -> Result<Self, ParamError> {
        let models = Models {
            tilt: TiltRule::MPC,
            reference_time_constant: mpc::reference::TIME_CONSTANT,
            ..Self::models(src)?
        };
        Planner::build(src, models)
    }
}

impl<const TZ: usize, const TY: usize, const HY: usize> Planner<TZ, TY, HY> {
    /// Reads and checks the parameters (`mpc.*`, the envelope in force, `tilt.rateLimit`),
    /// builds the four condensed problems of `models` and their solvers. The platform starts
    /// at rest.
    fn build(src: &dyn ParamSource, models: Models<TZ, TY, HY>) -> Result<Self, ParamError> {
        let (ts, horizon, blocks) = horizon_parameters(src)?;
        let tau_r = positive(src, models.reference_time_constant)?;
        let weights = Weights::from_source(src)?;
        let (max_iterations, settings) = solver_parameters(src)?;
        let fraction = fraction(src)?;
        let fd301 = src.boolean(names::fd301::ENABLED);
        let lim = planned_limits(src, fd301, fraction, models.tilt)?;
        let tau = block_lengths(ts, horizon, blocks as usize);
        let design = Design {
            tau: &tau,
            sample_period: ts,
            reference_tau: tau_r,
            weights,
            settings,
            force_margin: non_negative(src, mpc::preview::FORCE_MARGIN)?,
            rate_margin: non_negative(src, mpc::preview::RATE_MARGIN)?,
            perceived: models.perceived,
        };
        // A design that fails is the weights' fault: `mpc.weight.*`.
        let weights = mpc::weight::POSITION
            .rsplit_once('.')
            .map_or("", |(p, _)| p);
        let err = |e: &str| ParamError::new(format!("{weights}.*"), e.to_string());
        let mut surge_pitch = design
            .tilt(models.surge_pitch, GRAVITY, [lim[0], lim[4]], |m| {
                [m.specific_force.x, m.angular_velocity.y]
            })
            .map_err(err)?;
        let mut sway_roll = design
            .tilt(models.sway_roll, -GRAVITY, [lim[1], lim[3]], |m| {
                [m.specific_force.y, m.angular_velocity.x]
            })
            .map_err(err)?;
        let mut heave = design.heave(models.heave, lim[2]).map_err(err)?;
        let mut yaw = design.yaw(models.yaw, lim[5]).map_err(err)?;
        let legs = if fd301 {
            None
        } else {
            Legs::from_source(src, tau.len())?
        };
        if let Some(l) = &legs {
            let s = l.scale();
            surge_pitch = surge_pitch
                .with_legs(l.coefficients(AXES[0]), s, settings)
                .map_err(err)?;
            sway_roll = sway_roll
                .with_legs(l.coefficients(AXES[1]), s, settings)
                .map_err(err)?;
            heave = heave
                .with_legs(l.coefficients(AXES[2]), s, settings)
                .map_err(err)?;
            yaw = yaw
                .with_legs(l.coefficients(AXES[3]), s, settings)
                .map_err(err)?;
        }
        let cab_frame = turns_with_cab(models.tilt, legs.is_some(), fd301, &lim);
        Ok(Planner {
            surge_pitch,
            sway_roll,
            heave,
            yaw,
            sample_period: ts,
            max_iterations,
            fraction,
            fd301,
            since_solve: [0.0; 4],
            started: false,
            stats: Stats::default(),
            demand: PlatformDemand::default(),
            lookahead: Lookahead::new(&tau, tau_r),
            cab_frame,
            cab_room: cab_room(src, cab_frame)?,
            legs,
            tilt: models.tilt,
        })
    }

    /// Applies changed tunable parameters (the envelope and `tilt.rateLimit`; the `mpc.*`
    /// parameters are fixed), keeping the state. On error nothing changes.
    pub fn retune(&mut self, src: &dyn ParamSource) -> Result<(), ParamError> {
        let lim = planned_limits(src, self.fd301, self.fraction, self.tilt)?;
        self.surge_pitch.set_limits([lim[0], lim[4]]);
        self.sway_roll.set_limits([lim[1], lim[3]]);
        self.heave.set_limits([lim[2], DofLimits::default()]);
        self.yaw.set_limits([lim[5], DofLimits::default()]);
        let cab_frame = turns_with_cab(self.tilt, self.legs.is_some(), self.fd301, &lim);
        if self.cab_frame && !cab_frame {
            // back to the base's axes: the groups take the base-frame state of the demand
            let (p, v) = (self.demand.position, self.demand.velocity);
            self.surge_pitch.rebase_dof(0, p.x, v.x);
            self.sway_roll.rebase_dof(0, p.y, v.y);
            self.surge_pitch.cab_travel = None;
            self.sway_roll.cab_travel = None;
        }
        self.cab_frame = cab_frame;
        self.cab_room = cab_room(src, cab_frame)?;
        Ok(())
    }

    /// One internal step of `dt` s with the input held: re-plans each group whose sample
    /// period has passed since its last plan (all of them at the first step, then each at its
    /// phase [`SOLVE_PHASE`]), plays the plans out, returns the demand at the end of the step.
    /// Allocates nothing. Without preview: [`Planner::step_with`] with `None`.
    pub fn step(&mut self, input: &VehicleMotion, dt: f64) -> PlatformDemand {
        self.step_with(input, dt, 0.0, None)
    }

    /// [`Planner::step`] at simulation time `t` (the start of the step), planning with the
    /// `preview` of the vehicle's motion if any (docs/algorithms.md §12.7). Allocates nothing.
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
        let refs = References::of(input);
        let first = !self.started;
        // cnsMpc on a box: the translation's states along the cab's axes now (cab.rs).
        let cab = self.cab_frame.then(|| self.sync_cab());
        let outcomes = self.replan(&refs, t, preview);
        self.record_solves(&outcomes, first, dt);
        self.surge_pitch.advance(&refs.surge_pitch, dt);
        self.sway_roll.advance(&refs.sway_roll, dt);
        self.heave.advance(&refs.heave, dt);
        self.yaw.advance(&refs.yaw, dt);
        for s in &mut self.since_solve {
            *s += dt;
        }
        let (x, vx) = self.surge_pitch.dof(0);
        let (th, vth) = self.surge_pitch.dof(1);
        let (y, vy) = self.sway_roll.dof(0);
        let (ph, vph) = self.sway_roll.dof(1);
        let (z, vz) = self.heave.dof(0);
        let (ps, vps) = self.yaw.dof(0);
        let ([x, y], [vx, vy]) = match cab {
            // the step's cab-frame increments, turned into the base at the new yaw
            Some((pc, vc)) => {
                let (dp, dv) = cab::to_base(ps, [x - pc[0], y - pc[1]], [vx - vc[0], vy - vc[1]]);
                let (p, v) = (self.demand.position, self.demand.velocity);
                ([p.x + dp[0], p.y + dp[1]], [v.x + dv[0], v.y + dv[1]])
            }
            None => ([x, y], [vx, vy]),
        };
        self.demand = PlatformDemand {
            position: Vector3::new(x, y, z),
            velocity: Vector3::new(vx, vy, vz),
            attitude: Vector3::new(ph, th, ps),
            attitude_rate: Vector3::new(vph, vth, vps),
        };
        self.demand
    }

    /// With the translation along the cab's axes: the surge and sway groups' platform states
    /// set to the base-frame translation of the last demand turned into the cab at the yaw
    /// now, p_c = R(ψ)ᵀ·P, ṗ_c = R(ψ)ᵀ·Ṗ (cab.rs); returns them.
    fn sync_cab(&mut self) -> ([f64; 2], [f64; 2]) {
        let psi = self.yaw.dof(0).0;
        let (p, v) = (self.demand.position, self.demand.velocity);
        let (pc, vc) = cab::to_cab(psi, [p.x, p.y], [v.x, v.y]);
        self.surge_pitch.rebase_dof(0, pc[0], vc[0]);
        self.sway_roll.rebase_dof(0, pc[1], vc[1]);
        (pc, vc)
    }

    /// Staggered re-planning: every group solves at the first step (so that there is a
    /// plan), then once per sample period at its own phase ([`SOLVE_PHASE`]), so that a step
    /// holds at most one group's solve. Returns each group's outcome and whether its plan was
    /// taken, None for a group that did not solve.
    fn replan(
        &mut self,
        refs: &References,
        t: f64,
        preview: Option<&Table>,
    ) -> [Option<(Outcome, bool)>; 4] {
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
        if self.cab_frame && (due(self.since_solve[0]) || due(self.since_solve[1])) {
            let psi = self.yaw.dof(0).0;
            let (lx, ly) = (
                self.surge_pitch.limits[0].position,
                self.sway_roll.limits[0].position,
            );
            let k = cab::travel_factor([lx, ly], psi, self.cab_room);
            self.surge_pitch.cab_travel = Some(k * lx);
            self.sway_roll.cab_travel = Some(k * ly);
        }
        if due(self.since_solve[0]) {
            groups!(self).leg_budget(0);
            outcomes[0] = Some(self.surge_pitch.solve(&refs.surge_pitch, ahead, it));
        }
        if due(self.since_solve[1]) {
            groups!(self).leg_budget(1);
            outcomes[1] = Some(self.sway_roll.solve(&refs.sway_roll, ahead, it));
        }
        if due(self.since_solve[2]) {
            groups!(self).leg_budget(2);
            outcomes[2] = Some(self.heave.solve(&refs.heave, ahead, it));
        }
        if due(self.since_solve[3]) {
            groups!(self).leg_budget(3);
            outcomes[3] = Some(self.yaw.solve(&refs.yaw, ahead, it));
        }
        outcomes
    }

    /// After the solves of a step of `dt` (`first`: the first step): each solved group's
    /// time since its solve (at the first step its phase, in whole internal steps, as time
    /// already elapsed of the period) and the statistics.
    fn record_solves(&mut self, outcomes: &[Option<(Outcome, bool)>; 4], first: bool, dt: f64) {
        let ts = self.sample_period;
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
            self.stats.iterations += u64::from(o.iterations);
            step_iterations += o.iterations;
        }
        self.started = true;
        if !first {
            self.stats.max_step_iterations = self.stats.max_step_iterations.max(step_iterations);
        }
    }

    /// Anti-windup (as the other washouts): on every axis the output stage shaped (`axes`:
    /// surge, sway, heave, roll, pitch, yaw), the plan's platform states take the commanded
    /// motion `to`, so the plan never runs away from what the platform does. The mpc keeps
    /// to `mpc.limitFraction` of the envelope itself, so this acts only when the stage had
    /// to (limits reduced during a run, a fallback).
    pub fn rebase(&mut self, to: &PlatformMotion, axes: [bool; 6], _dt: f64) {
        let (p, v, a, ar) = (to.position, to.velocity, to.attitude, to.attitude_rate);
        // With the translation along the cab's axes the demand below is its base-frame state;
        // the next step turns it into the cab's (`sync_cab`).
        if !self.cab_frame {
            if axes[0] {
                self.surge_pitch.rebase_dof(0, p.x, v.x);
            }
            if axes[1] {
                self.sway_roll.rebase_dof(0, p.y, v.y);
            }
        }
        if axes[4] {
            self.surge_pitch.rebase_dof(1, a.y, ar.y);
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

/// The four groups and the actuator rows' model of an [`Mpc`], borrowed apart from its other
/// fields (the preview's workspace stays borrowed meanwhile).
macro_rules! groups {
    ($m:expr) => {
        Groups {
            surge_pitch: &mut $m.surge_pitch,
            sway_roll: &mut $m.sway_roll,
            heave: &mut $m.heave,
            yaw: &mut $m.yaw,
            legs: $m.legs.as_mut(),
        }
    };
}
use groups;

/// The four groups and the actuator rows' model, borrowed together.
struct Groups<'a, const TZ: usize, const TY: usize, const HY: usize> {
    surge_pitch: &'a mut Group<TZ, 4, TY>,
    sway_roll: &'a mut Group<TZ, 4, TY>,
    heave: &'a mut Group<4, 2, HY>,
    yaw: &'a mut Group<4, 2, 4>,
    legs: Option<&'a mut Legs>,
}

impl<const TZ: usize, const TY: usize, const HY: usize> Groups<'_, TZ, TY, HY> {
    /// On a hexapod, before group `g` re-plans: the pose of every group's current plan at
    /// each block end, and from it the bounds of g's actuator rows (`legs.rs`).
    fn leg_budget(self, g: usize) {
        let Some(legs) = self.legs else {
            return;
        };
        self.surge_pitch.predict(AXES[0], &mut legs.poses);
        self.sway_roll.predict(AXES[1], &mut legs.poses);
        self.heave.predict(AXES[2], &mut legs.poses);
        self.yaw.predict(AXES[3], &mut legs.poses);
        match g {
            0 => self.surge_pitch.set_leg_budget(legs, AXES[0]),
            1 => self.sway_roll.set_leg_budget(legs, AXES[1]),
            2 => self.heave.set_leg_budget(legs, AXES[2]),
            _ => self.yaw.set_leg_budget(legs, AXES[3]),
        }
    }
}

/// The shape of every algorithm ([`super::Washout`]): the mpc plans at `ctx.time` with the
/// preview `ctx.preview`.
impl<const TZ: usize, const TY: usize, const HY: usize> super::Washout for Planner<TZ, TY, HY> {
    fn retune(&mut self, src: &dyn ParamSource) -> Result<(), ParamError> {
        Planner::retune(self, src)
    }
    fn step(&mut self, vehicle: &VehicleMotion, ctx: &super::StepContext) -> PlatformDemand {
        self.step_with(vehicle, ctx.dt, ctx.time, ctx.preview)
    }
    fn rebase(&mut self, c: &super::Commanded) {
        Planner::rebase(self, c.motion, c.axes, c.dt)
    }
}
