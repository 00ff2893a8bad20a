//! The whole data flow of one communication step, in one place:
//!
//! ```text
//! vehicle inputs (user frame) ──► to aerospace axes, specific force f = a − g(attitude)
//!   ──► CNS observer (vehicle stream) ──► perception.vehicle.*
//!   ──► washout algorithm (fed with f, ω; or, for cnsBased, with the CNS estimates)
//!   ──► output stage (envelope) ──► platform.*
//!       (with fd301.enabled: demand projected on heave/roll/pitch, FD301 envelope ──► fd301.*)
//!   ──► motion at the driver's head ──► CNS observer (simulator stream) ──► perception.simulator.*
//! ```
//!
//! **Anti-windup.** Wherever the output stage commanded another motion than the algorithm
//! demanded (a limit, the soft zone, the planned stop, a rejoin), the algorithm's own state
//! is re-based on the commanded motion (`rebase` of each washout), so it never runs away
//! from what the platform does: when the input allows, the platform returns to the vehicle's
//! steady state as quickly as the algorithm's own dynamics would from there. Locked axes
//! (a limit of 0, the FD301's surge, sway and yaw) are not re-based: their demand is
//! discarded by the user's choice of platform, not shaped. `platform.antiWindup = false` turns
//! this off ([P]'s filters run open loop; the reproduction settings do, so that the stage's
//! acceleration limit on a filter's rate step does not change Table 5).
//!
//! A communication step of h seconds is split into n = ⌈h / solver.maxStep⌉ equal internal
//! steps with the inputs held (the FMI co-simulation convention), so results do not depend
//! on the communication step beyond that split.
//!
//! **Preview** (`algorithm = mpc`, crate::preview): the vehicle's future inputs, from a file
//! converted once by [`Pipeline::set_preview`] (the same conversion as the live inputs) or
//! from the FMI 3.0 array converted at every step by [`Pipeline::advance_at`], which also
//! gives the simulation time the mpc looks the preview up at. [`Pipeline::advance`] plans
//! without preview.

use crate::fd301;
use crate::frames::{Frame, specific_force_at_rest};
use crate::motion::{PlatformMotion, VehicleMotion};
use crate::params::{ParamError, ParamSource, positive};
use crate::perception::observer::{Observer, Perception};
use crate::perception::simulator::{head_motion, head_offset};
use crate::platform::{self, Mechanism};
use crate::preview::{self, Rows, Table};
use crate::variables::enums::acceleration_kind;
use crate::variables::names;
use crate::washout::{self, Commanded, StepContext, Washout};
use nalgebra::Vector3;

pub use crate::vehicle::Inputs;

/// What `vehicle.acceleration` contains (enumeration `AccelerationKind`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AccelerationKind {
    /// Kinematic acceleration; gravity is added from the vehicle attitude.
    Kinematic,
    /// Specific force, as an accelerometer reads it.
    SpecificForce,
}

/// Everything the FMU reports after a step: in the internal frame inside the pipeline, in
/// the user's frame ([`Outputs::in_frame`]) where the pipeline hands it out.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    pub platform: PlatformMotion,
    /// The output stage in force (6-DOF, or the FD301's) limited an axis during the last
    /// communication step.
    pub limited: bool,
    /// The FD301 port's commands (neutral when `fd301.enabled = false`).
    pub fd301: fd301::Command,
    /// A hexapod's actuators (all 0 for `platform.kinematics = box`); frame-free.
    pub actuators: crate::platform::ActuatorReport,
    pub vehicle: Perception,
    pub simulator: Perception,
    /// Norms of simulator minus vehicle: specific force (m/s²), angular velocity, VOR (rad/s).
    pub error_specific_force: f64,
    pub error_angular_velocity: f64,
    pub error_vor: f64,
}

impl Outputs {
    /// These outputs, computed in the internal (aerospace) axes, in the axes of `frame`
    /// (docs/interface.md, conventions): every vector converts; the FD301 heave converts
    /// like z, its roll and pitch like the first two Euler angles, and so do the perceived
    /// tilts; the error norms and the flags stay. The conversion flips signs only, exactly.
    pub fn in_frame(&self, frame: Frame) -> Outputs {
        let c = |v: Vector3<f64>| frame.from_aerospace(v);
        let mut o = *self;
        let (p, q) = (&mut o.platform, &self.platform);
        p.position = c(q.position);
        p.velocity = c(q.velocity);
        p.acceleration = c(q.acceleration);
        p.attitude = c(q.attitude);
        p.attitude_rate = c(q.attitude_rate);
        p.attitude_acceleration = c(q.attitude_acceleration);
        o.fd301.heave = c(Vector3::new(0.0, 0.0, self.fd301.heave)).z;
        let a = c(Vector3::new(self.fd301.roll, self.fd301.pitch, 0.0));
        (o.fd301.roll, o.fd301.pitch) = (a.x, a.y);
        for (p, q) in [
            (&mut o.vehicle, &self.vehicle),
            (&mut o.simulator, &self.simulator),
        ] {
            p.angular_velocity = c(q.angular_velocity);
            p.specific_force = c(q.specific_force);
            p.vor = c(q.vor);
            p.acceleration = c(q.acceleration);
            p.gravity = c(q.gravity);
            let t = c(Vector3::new(q.tilt_roll, q.tilt_pitch, 0.0));
            (p.tilt_roll, p.tilt_pitch) = (t.x, t.y);
        }
        o
    }
}

/// The configured pipeline and its state.
#[derive(Clone, Debug)]
pub struct Pipeline {
    frame: Frame,
    kind: AccelerationKind,
    max_step: f64,
    /// The vehicle's inputs → the motion at the head (crate::vehicle), run first.
    vehicle: crate::vehicle::Converter,
    /// Offset of the driver's head from the platform's motion reference point, body
    /// aerospace axes, m (`cns.headOffset.*`).
    head_offset: Vector3<f64>,
    /// The value of `algorithm` (the `Algorithm` enumeration) and the algorithm it selects
    /// (crate::washout).
    algorithm_code: i32,
    algorithm: Box<dyn Washout>,
    vehicle_observer: Observer,
    simulator_observer: Observer,
    /// The mechanism the parameters select (crate::platform): the 6-DOF box, or with
    /// `fd301.enabled` the FD301 port.
    platform: Box<dyn Mechanism>,
    outputs: Outputs,
    /// `platform.antiWindup`: the algorithm re-bases on the commanded motion (module
    /// documentation).
    anti_windup: bool,
    /// The preview of the vehicle's motion from `mpc.preview.file` ([`Pipeline::set_preview`]),
    /// configuration like the parameters.
    preview: Option<Table>,
    /// The FMI 3.0 array preview, refilled at every step (not state), and its row spacing
    /// `mpc.preview.samplePeriod`, s.
    array_preview: Table,
    array_period: f64,
    /// Derived, not state: the perception fields of `outputs` (vehicle, simulator, the
    /// errors) are not yet computed for the current observer states. [`Pipeline::advance`]
    /// leaves them to [`Pipeline::outputs`] (a platform loop reads only the platform
    /// outputs); the state visitor computes them before it visits `outputs`.
    perception_stale: bool,
}

impl Pipeline {
    /// Reads every parameter, checks it, and designs the selected algorithm (for `optimal`,
    /// this solves its Riccati equations).
    pub fn new(src: &dyn ParamSource) -> Result<Self, ParamError> {
        let frame = Frame::from_fmi(src.integer(names::FRAME)).ok_or_else(|| {
            ParamError::new(
                names::FRAME,
                format!("unknown value {}", src.integer(names::FRAME)),
            )
        })?;
        let kind = match src.integer(names::vehicle::ACCELERATION_KIND) {
            acceleration_kind::KINEMATIC => AccelerationKind::Kinematic,
            acceleration_kind::SPECIFIC_FORCE => AccelerationKind::SpecificForce,
            v => {
                return Err(ParamError::new(
                    names::vehicle::ACCELERATION_KIND,
                    format!("unknown value {v}"),
                ));
            }
        };
        let algorithm_code = src.integer(names::ALGORITHM);
        let algorithm = washout::build(algorithm_code, src)?;
        let observer = Observer::new(src)?;
        let mut p = Pipeline {
            frame,
            kind,
            max_step: positive(src, names::solver::MAX_STEP)?,
            vehicle: crate::vehicle::Converter::new(src)?,
            head_offset: head_offset(src)?,
            algorithm_code,
            algorithm,
            vehicle_observer: observer.clone(),
            simulator_observer: observer,
            platform: platform::build(src)?,
            outputs: Outputs::default(),
            anti_windup: src.boolean(names::platform::ANTI_WINDUP),
            preview: None,
            array_preview: Table::for_array(),
            array_period: positive(src, preview::SAMPLE_PERIOD)?,
            perception_stale: false,
        };
        p.publish(false);
        Ok(p)
    }

    /// Starts both CNS observers in the steady state of the initial motion — the vehicle's
    /// inputs at initialisation and the platform at neutral — so that a vehicle that starts
    /// on a slope does not feel a transient (Observer::reset_to).
    pub fn initialise(&mut self, u: &Inputs) {
        let u = &self.vehicle.initialise(u);
        let vehicle = self.vehicle_motion(u);
        self.vehicle_observer.reset_to(&vehicle);
        let neutral = head_motion(&self.platform.motion(), self.head_offset);
        self.simulator_observer.reset_to(&neutral);
        self.publish(false);
    }

    /// Applies changed tunable parameters at a communication point, keeping all state.
    pub fn retune(&mut self, src: &dyn ParamSource) -> Result<(), ParamError> {
        // The outputs of the last step are those of the parameters it ran with.
        self.refresh_perception();
        self.algorithm.retune(src)?;
        self.vehicle_observer.retune(src)?;
        self.simulator_observer.retune(src)?;
        self.head_offset = head_offset(src)?;
        self.platform.retune(src)?;
        Ok(())
    }

    /// The user's frame.
    pub fn frame(&self) -> Frame {
        self.frame
    }

    /// The outputs of the last step (neutral before the first) in the user's frame, the
    /// perception computed now if [`Pipeline::advance`] left it.
    pub fn outputs(&mut self) -> Outputs {
        self.refresh_perception();
        self.outputs.in_frame(self.frame)
    }

    /// The outputs of the last step in the user's frame, whose perception fields
    /// (`vehicle`, `simulator`, `error_*`) may be out of date (see
    /// [`Pipeline::perception_stale`]); `platform`, `limited` and `fd301` always hold.
    pub fn motion_outputs(&self) -> Outputs {
        self.outputs.in_frame(self.frame)
    }

    /// Whether the perception fields of [`Pipeline::motion_outputs`] are out of date.
    pub fn perception_stale(&self) -> bool {
        self.perception_stale
    }

    /// Computes the perception outputs for the current observer states if they are out of
    /// date.
    pub fn refresh_perception(&mut self) {
        if self.perception_stale {
            perceive(
                &mut self.outputs,
                &self.vehicle_observer,
                &self.simulator_observer,
            );
            self.perception_stale = false;
        }
    }

    /// The vehicle motion of the inputs in the internal frame: aerospace axes, specific force.
    ///
    /// With `kinematic` acceleration, gravity's direction in the vehicle body comes from
    /// `vehicle.attitude` (roll φ, pitch θ): `f = a − L_ISᵀ g_I = a + [g sinθ, −g sinφ cosθ,
    /// −g cosφ cosθ]`. With `specificForce`, the input already contains it. The washout and
    /// the vehicle-side CNS observer both take this one specific force, so they agree.
    pub fn vehicle_motion(&self, u: &Inputs) -> VehicleMotion {
        vehicle_motion(self.frame, self.kind, u)
    }

    /// At exitInitializationMode, after `initialise`: converts the rows (the same conversion
    /// as the live inputs: the vehicle conversion of `crate::vehicle` run over the rows in
    /// order, then [`Pipeline::vehicle_motion`]) into the preview table of felt specific
    /// force and angular velocity (internal aerospace axes) that `mpc` reads. Err naming
    /// `mpc.preview.file` on non-finite values, non-increasing times, fewer than 2 rows.
    /// With another algorithm than mpc it is stored and unused.
    pub fn set_preview(&mut self, rows: &Rows) -> Result<(), ParamError> {
        let err = |reason: String| ParamError::new(preview::FILE, reason);
        if rows.time.len() != rows.inputs.len() {
            return Err(err(format!(
                "{} times but {} rows of inputs",
                rows.time.len(),
                rows.inputs.len()
            )));
        }
        if let Some(i) = rows.inputs.iter().position(|u| !inputs_finite(u)) {
            return Err(err(format!("row {}: an input is not finite", i + 1)));
        }
        // Checked here so that the conversion below only sees good times.
        Table::new(
            rows.time.clone(),
            &vec![VehicleMotion::default(); rows.time.len()],
        )
        .map_err(err)?;
        let mut converter = self.vehicle;
        let mut samples = Vec::with_capacity(rows.inputs.len());
        for (i, u) in rows.inputs.iter().enumerate() {
            let converted = if i == 0 {
                converter.initialise(u)
            } else {
                converter.convert(u, rows.time[i] - rows.time[i - 1])
            };
            samples.push(self.vehicle_motion(&converted));
        }
        self.preview = Some(Table::new(rows.time.clone(), &samples).map_err(err)?);
        Ok(())
    }

    /// The preview table set by [`Pipeline::set_preview`], if any.
    pub fn preview(&self) -> Option<&Table> {
        self.preview.as_ref()
    }

    /// Replaces the preview table, e.g. with the one of the pipeline a restored FMU state
    /// replaces (the table is configuration, not state: a pipeline rebuilt from the
    /// parameters has none until it is given one; it depends only on fixed parameters).
    pub fn set_preview_table(&mut self, table: Option<Table>) {
        self.preview = table;
    }

    /// Advances one communication step of `h` seconds (h > 0, finite) with the inputs held.
    pub fn step(&mut self, u: &Inputs, h: f64) -> Outputs {
        self.advance(u, h);
        self.outputs()
    }

    /// [`Pipeline::step`] without computing the perception outputs, which
    /// [`Pipeline::outputs`] computes when they are asked for (the same values: they depend
    /// only on the state the step ends in). No preview.
    pub fn advance(&mut self, u: &Inputs, h: f64) {
        self.run(u, h, f64::NAN, Source::None);
    }

    /// `advance` at simulation time `t` (the communication point at the step's start), with,
    /// for FMI 3.0, the array preview of this step (`Some(&[f64; ARRAY_ROWS*8])`, user frame;
    /// `None` when `mpc.preview.useArray` is false): the mpc plans with the array if given
    /// (an array of another length or with a non-finite value: without preview for this
    /// step, the instance reports it), otherwise with the table of
    /// [`Pipeline::set_preview`] if any. Allocates nothing.
    pub fn advance_at(&mut self, u: &Inputs, h: f64, t: f64, array: Option<&[f64]>) {
        let source = match array {
            Some(a) => {
                let (frame, kind) = (self.frame, self.kind);
                self.array_preview.refill_from_array(
                    t,
                    self.array_period,
                    a,
                    self.vehicle.head(),
                    |u| vehicle_motion(frame, kind, u),
                );
                Source::Array
            }
            None => Source::File,
        };
        self.run(u, h, t, source);
    }

    /// The step of [`Pipeline::advance`] and [`Pipeline::advance_at`].
    fn run(&mut self, u: &Inputs, h: f64, t: f64, source: Source) {
        let u = &self.vehicle.convert(u, h);
        let vehicle = self.vehicle_motion(u);
        let n = (h / self.max_step - 1e-9).ceil().max(1.0);
        let dt = h / n;
        let mut limited = false;
        let table = match source {
            Source::None => None,
            Source::File => self.preview.as_ref(),
            Source::Array => Some(&self.array_preview),
        };
        for i in 0..n as u64 {
            self.vehicle_observer.advance(&vehicle, dt);
            let ctx = StepContext {
                dt,
                time: t + i as f64 * dt,
                preview: table,
                vehicle_cns: &self.vehicle_observer,
            };
            let demand = self.algorithm.step(&vehicle, &ctx);
            let stage = self.platform.command(&demand, dt);
            limited |= stage.limited;
            if self.anti_windup && stage.shaped.iter().any(|&a| a) {
                self.algorithm.rebase(&Commanded {
                    motion: &stage.motion,
                    axes: stage.shaped,
                    dt,
                });
                self.platform.follow_rebased(stage.shaped);
            }
            self.simulator_observer
                .advance(&head_motion(&stage.motion, self.head_offset), dt);
        }
        self.publish_motion(limited);
        self.perception_stale = true;
    }

    /// Collects the outputs of the current state.
    fn publish(&mut self, limited: bool) {
        self.publish_motion(limited);
        self.perception_stale = true;
        self.refresh_perception();
    }

    /// Collects the platform outputs of the current state.
    fn publish_motion(&mut self, limited: bool) {
        let o = &mut self.outputs;
        o.platform = self.platform.motion();
        o.limited = limited;
        let report = self.platform.report(limited);
        o.fd301 = report.fd301;
        o.actuators = report.actuators;
    }
}

/// Which preview a step plans with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Source {
    None,
    File,
    Array,
}

/// [`Pipeline::vehicle_motion`] of the frame and the acceleration kind.
fn vehicle_motion(frame: Frame, kind: AccelerationKind, u: &Inputs) -> VehicleMotion {
    let a = frame.to_aerospace(u.acceleration);
    let attitude = frame.to_aerospace(Vector3::new(u.roll, u.pitch, 0.0));
    let specific_force = match kind {
        AccelerationKind::Kinematic => a + specific_force_at_rest(attitude.x, attitude.y),
        AccelerationKind::SpecificForce => a,
    };
    VehicleMotion {
        specific_force,
        angular_velocity: frame.to_aerospace(u.angular_velocity),
    }
}

/// Every number of the inputs is finite.
fn inputs_finite(u: &Inputs) -> bool {
    let o = &u.vehicle;
    u.acceleration
        .iter()
        .chain(u.angular_velocity.iter())
        .chain(o.velocity.iter())
        .chain(o.euler_rates.iter())
        .chain(o.angular_acceleration.iter())
        .chain(o.quaternion.iter())
        .chain([u.roll, u.pitch, o.yaw].iter())
        .all(|x| x.is_finite())
}

/// The perception outputs of `o` for the two observers' current states.
fn perceive(o: &mut Outputs, vehicle: &Observer, simulator: &Observer) {
    let (v, s) = (vehicle.perception(), simulator.perception());
    o.vehicle = v;
    o.simulator = s;
    o.error_specific_force = (s.specific_force - v.specific_force).norm();
    o.error_angular_velocity = (s.angular_velocity - v.angular_velocity).norm();
    o.error_vor = (s.vor - v.vor).norm();
}

/// FMU-state serialisation: the dynamic state of the block (see `crate::state_visit`).
mod state_visit {
    use super::{Outputs, Pipeline, perceive};
    use crate::state_visit::{StateVisitor, VisitState};
    use crate::variables::names;

    impl VisitState for Outputs {
        fn visit_state(&mut self, v: &mut dyn StateVisitor) {
            let Outputs {
                platform,
                limited,
                fd301,
                actuators,
                vehicle,
                simulator,
                error_specific_force,
                error_angular_velocity,
                error_vor,
            } = self;
            platform.visit_state(v);
            v.bool(limited);
            fd301.visit_state(v);
            actuators.visit_state(v);
            vehicle.visit_state(v);
            simulator.visit_state(v);
            v.f64(error_specific_force);
            v.f64(error_angular_velocity);
            v.f64(error_vor);
        }
    }

    /// The dynamic state of every block, in data-flow order, and the last outputs. The
    /// configuration (frame, acceleration kind, step limit, head offset, the FD301 switch,
    /// the algorithm's parameters) follows from the parameter values the pipeline is rebuilt
    /// from. Every field is named, so a new one does not compile until it is handled here.
    impl VisitState for Pipeline {
        fn visit_state(&mut self, v: &mut dyn StateVisitor) {
            let Pipeline {
                frame: _,
                kind: _,
                max_step: _,
                vehicle,
                head_offset: _,
                algorithm_code,
                algorithm,
                vehicle_observer,
                simulator_observer,
                platform,
                outputs,
                anti_windup: _,
                preview: _,
                array_preview: _,
                array_period: _,
                perception_stale,
            } = self;
            vehicle.visit_state(v);
            // The enumeration value: a state restores only into the same algorithm.
            v.tag(names::ALGORITHM, *algorithm_code as u32);
            algorithm.visit_state(v);
            vehicle_observer.visit_state(v);
            simulator_observer.visit_state(v);
            platform.visit_state(v);
            // The perception outputs are derived from the observers: computed before they
            // are written, and read back with the rest (so never out of date after a visit).
            if *perception_stale {
                perceive(outputs, vehicle_observer, simulator_observer);
                *perception_stale = false;
            }
            outputs.visit_state(v);
        }
    }

    #[cfg(test)]
    mod tests {
        use super::*;
        use crate::state_visit::test_support::*;
        use nalgebra::Vector3;

        #[test]
        fn outputs_visit_all_their_fields() {
            let mut o = Outputs::default();
            o.visit_state(&mut Fill(0.0));
            // 18 platform, 1 flag, FD301 3 + 1 flag, 6 × 4 actuators, 2 × 17 perception,
            // 3 errors.
            assert_eq!(bits(&mut o).len(), 18 + 1 + 4 + 24 + 2 * 17 + 3);
            assert!(o.limited && o.fd301.saturated);
            let last = Vector3::new(16.0, 17.0, 18.0);
            assert_eq!(o.platform.attitude_acceleration, last);
            assert_eq!(o.fd301.pitch, 21.0);
            assert_eq!(o.actuators.crank_rate[5], 21.0 + 24.0);
            assert_eq!(o.error_vor, 18.0 + 3.0 + 24.0 + 2.0 * 17.0 + 3.0);
        }
    }
}

#[cfg(test)]
mod preview_tests {
    use super::*;
    use crate::frames::GRAVITY;
    use crate::preview::{ARRAY_COLUMNS, ARRAY_LEN, ARRAY_ROWS};
    use crate::test_support::Defaults;
    use std::alloc::{GlobalAlloc, Layout, System};
    use std::cell::Cell;

    /// Counts the allocations of the current thread (the other tests run on other threads).
    struct Counting;
    thread_local! {
        static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
    }
    // SAFETY-free wrapper: every call is forwarded to the system allocator.
    #[allow(unsafe_code)]
    unsafe impl GlobalAlloc for Counting {
        unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
            ALLOCATIONS.with(|c| c.set(c.get() + 1));
            // SAFETY: forwarded with the caller's layout.
            unsafe { System.alloc(layout) }
        }
        unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
            // SAFETY: forwarded with the caller's pointer and layout.
            unsafe { System.dealloc(ptr, layout) }
        }
        unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
            ALLOCATIONS.with(|c| c.set(c.get() + 1));
            // SAFETY: forwarded with the caller's arguments.
            unsafe { System.realloc(ptr, layout, new_size) }
        }
    }
    #[global_allocator]
    static COUNTING: Counting = Counting;

    fn allocations() -> u64 {
        ALLOCATIONS.with(Cell::get)
    }

    fn mpc(frame: f64) -> Defaults {
        Defaults::new().with("algorithm", 5.0).with("frame", frame)
    }

    /// A surge step of the kinematic acceleration: 3 m/s² on [2 s, 6 s), level, at rest
    /// otherwise.
    fn surge_step(t: f64) -> Inputs {
        Inputs {
            acceleration: Vector3::new(if (2.0..6.0).contains(&t) { 3.0 } else { 0.0 }, 0.0, 0.0),
            ..Default::default()
        }
    }

    fn rows(f: impl Fn(f64) -> Inputs, h: f64, t_end: f64) -> Rows {
        let n = (t_end / h).round() as usize + 1;
        let time: Vec<f64> = (0..n).map(|i| i as f64 * h).collect();
        Rows {
            inputs: time.iter().map(|&t| f(t)).collect(),
            time,
        }
    }

    #[test]
    fn bad_rows_are_refused_with_the_parameter_name() {
        let mut p = Pipeline::new(&mpc(1.0)).unwrap();
        let good = rows(surge_step, 0.01, 1.0);
        let mut bad = Vec::new();
        let mut r = good.clone();
        r.time[5] = r.time[4];
        bad.push(("non-increasing", r));
        let mut r = good.clone();
        r.time[3] = f64::NAN;
        bad.push(("NaN time", r));
        let mut r = good.clone();
        r.inputs[7].angular_velocity.y = f64::INFINITY;
        bad.push(("infinite rate", r));
        let mut r = good.clone();
        r.inputs[2].vehicle.quaternion[1] = f64::NAN;
        bad.push(("NaN quaternion", r));
        let mut r = good.clone();
        r.time.pop();
        bad.push(("lengths", r));
        let mut r = good.clone();
        r.time.truncate(1);
        r.inputs.truncate(1);
        bad.push(("one row", r));
        bad.push(("empty", Rows::default()));
        for (what, r) in bad {
            let e = p.set_preview(&r).unwrap_err();
            assert_eq!(e.name, preview::FILE, "{what}: {e}");
            println!("{what}: {e}");
        }
        assert!(p.preview().is_none());
        p.set_preview(&good).unwrap();
        assert_eq!(p.preview().unwrap().samples().count(), 101);
    }

    /// The same motion in ISO 8855 and in aerospace axes (y, z and the pitch flip sign).
    fn mirrored(u: &Inputs) -> Inputs {
        let f = Frame::Iso8855;
        let mut m = *u;
        m.acceleration = f.from_aerospace(u.acceleration);
        m.angular_velocity = f.from_aerospace(u.angular_velocity);
        let e = f.from_aerospace(Vector3::new(u.roll, u.pitch, 0.0));
        (m.roll, m.pitch) = (e.x, e.y);
        m
    }

    fn wavy(t: f64) -> Inputs {
        Inputs {
            acceleration: Vector3::new(
                crate::math::sin(t),
                0.5 * crate::math::cos(2.0 * t),
                0.2 * t,
            ),
            angular_velocity: Vector3::new(0.1, -0.2 * t, 0.3 * crate::math::sin(t)),
            roll: 0.05 * t,
            pitch: -0.03,
            ..Default::default()
        }
    }

    #[test]
    fn iso8855_and_aerospace_rows_give_the_same_table() {
        // With the head away from the reference point, so that the conversion's derivative
        // and cross products are in it.
        let head = Vector3::new(1.2, -0.4, 0.3);
        let set = |frame: f64, r: Vector3<f64>| {
            mpc(frame)
                .with("vehicle.headPosition.x", r.x)
                .with("vehicle.headPosition.y", r.y)
                .with("vehicle.headPosition.z", r.z)
        };
        let mut aero = Pipeline::new(&set(2.0, head)).unwrap();
        let mut iso = Pipeline::new(&set(1.0, Frame::Iso8855.from_aerospace(head))).unwrap();
        let ra = rows(wavy, 0.01, 3.0);
        let ri = Rows {
            time: ra.time.clone(),
            inputs: ra.inputs.iter().map(mirrored).collect(),
        };
        aero.set_preview(&ra).unwrap();
        iso.set_preview(&ri).unwrap();
        let mut moving = 0.0f64;
        for ((ta, a), (ti, i)) in aero
            .preview()
            .unwrap()
            .samples()
            .zip(iso.preview().unwrap().samples())
        {
            assert_eq!(ta, ti);
            assert!((a.specific_force - i.specific_force).norm() < 1e-12, "{ta}");
            assert!((a.angular_velocity - i.angular_velocity).norm() < 1e-12);
            moving = moving.max((a.specific_force - Vector3::new(0.0, 0.0, -GRAVITY)).norm());
        }
        assert!(moving > 0.5);
        // And the table is the live conversion: the felt force of the rows at 1 s, converted
        // step by step as the live inputs would be.
        let mut live = Pipeline::new(&set(2.0, head)).unwrap();
        live.initialise(&ra.inputs[0]);
        let mut conv = live.vehicle;
        conv.initialise(&ra.inputs[0]);
        let mut m = VehicleMotion::default();
        for u in &ra.inputs[1..=100] {
            m = live.vehicle_motion(&conv.convert(u, 0.01));
        }
        let t = aero.preview().unwrap().at(1.0).unwrap();
        assert!((t.specific_force - m.specific_force).norm() < 1e-12);
    }

    /// The array of `f(t0 + i·Ts)` (user frame), row-major.
    fn array(f: impl Fn(f64) -> Inputs, t0: f64, ts: f64) -> Vec<f64> {
        (0..ARRAY_ROWS)
            .flat_map(|i| {
                let u = f(t0 + i as f64 * ts);
                let (a, w) = (u.acceleration, u.angular_velocity);
                [a.x, a.y, a.z, w.x, w.y, w.z, u.roll, u.pitch]
            })
            .collect()
    }

    #[test]
    fn the_array_of_a_level_still_vehicle_is_one_g_up_in_either_frame() {
        assert_eq!(ARRAY_LEN, 51 * ARRAY_COLUMNS.len());
        let zero = vec![0.0; ARRAY_LEN];
        for frame in [1.0, 2.0] {
            let mut p = Pipeline::new(&mpc(frame)).unwrap();
            p.initialise(&Inputs::default());
            p.advance_at(&Inputs::default(), 0.01, 0.5, Some(&zero));
            assert!(p.array_preview.is_valid());
            for (i, (t, m)) in p.array_preview.samples().enumerate() {
                assert!((t - (0.5 + 0.05 * i as f64)).abs() < 1e-12);
                assert_eq!(m.specific_force, Vector3::new(0.0, 0.0, -GRAVITY));
                assert_eq!(m.angular_velocity, Vector3::zeros());
            }
        }
        // A moving vehicle: the same table from either frame's array.
        let mut aero = Pipeline::new(&mpc(2.0)).unwrap();
        let mut iso = Pipeline::new(&mpc(1.0)).unwrap();
        aero.advance_at(&Inputs::default(), 0.01, 1.0, Some(&array(wavy, 1.0, 0.05)));
        iso.advance_at(
            &Inputs::default(),
            0.01,
            1.0,
            Some(&array(|t| mirrored(&wavy(t)), 1.0, 0.05)),
        );
        for ((_, a), (_, i)) in aero
            .array_preview
            .samples()
            .zip(iso.array_preview.samples())
        {
            assert!((a.specific_force - i.specific_force).norm() < 1e-12);
            assert!((a.angular_velocity - i.angular_velocity).norm() < 1e-12);
        }
        // Kinematic: roll and pitch add gravity as for the live inputs.
        let u = wavy(1.0);
        let (_, m) = aero.array_preview.samples().next().unwrap();
        assert!((m.specific_force - aero.vehicle_motion(&u).specific_force).norm() < 1e-12);
    }

    /// Runs the surge step for 10 s at h = 10 ms; returns (pitch and surge at 1.9 s, Σ of the
    /// squared physical felt-force error and of the squared perceived error, times h).
    fn run_surge_step(preview: Option<&str>) -> ((f64, f64), f64, f64) {
        let mut p = Pipeline::new(&mpc(2.0)).unwrap();
        p.initialise(&surge_step(0.0));
        let h = 0.01;
        match preview {
            Some("file") => p.set_preview(&rows(surge_step, h, 10.0)).unwrap(),
            Some("short") => p.set_preview(&rows(surge_step, h, 1.0)).unwrap(),
            _ => {}
        }
        let (mut before, mut physical, mut perceived) = ((0.0, 0.0), 0.0, 0.0);
        for k in 0..1000 {
            let t = k as f64 * h;
            let u = surge_step(t);
            match preview {
                None => p.advance(&u, h),
                Some("array") => p.advance_at(&u, h, t, Some(&array(surge_step, t, 0.05))),
                Some(_) => p.advance_at(&u, h, t, None),
            }
            let o = p.outputs();
            let felt =
                o.platform.acceleration.x + GRAVITY * crate::math::sin(o.platform.attitude.y);
            let vehicle = surge_step(t + h).acceleration.x;
            physical += (felt - vehicle).powi(2) * h;
            perceived += o.error_specific_force.powi(2) * h;
            if k == 189 {
                before = (o.platform.attitude.y, o.platform.position.x);
            }
        }
        (before, physical, perceived)
    }

    /// A sway step: 3 m/s² to the right (aerospace y) on [2 s, 6 s), level, at rest otherwise.
    fn sway_step(t: f64) -> Inputs {
        Inputs {
            acceleration: Vector3::new(0.0, if (2.0..6.0).contains(&t) { 3.0 } else { 0.0 }, 0.0),
            ..Default::default()
        }
    }

    /// The felt force of the platform's tilt along a step, sway (`lateral`) or surge, aerospace
    /// axes: f_y = −g·sin φ, f_x = g·sin θ.
    fn tilt_felt(p: &mut Pipeline, lateral: bool) -> f64 {
        let a = p.outputs().platform.attitude;
        if lateral {
            -GRAVITY * crate::math::sin(a.x)
        } else {
            GRAVITY * crate::math::sin(a.y)
        }
    }

    /// The largest |felt force| along the step before it — f_x = ẍ + g·sin θ (surge) or
    /// f_y = ÿ − g·sin φ (sway), at the motion reference point, aerospace axes — with the
    /// step as an exact preview file.
    fn pre_cue(step: fn(f64) -> Inputs, force_margin: f64) -> f64 {
        let src = mpc(2.0).with("mpc.preview.forceMargin", force_margin);
        let mut p = Pipeline::new(&src).unwrap();
        p.initialise(&step(0.0));
        let h = 0.01;
        p.set_preview(&rows(step, h, 10.0)).unwrap();
        let lateral = step(3.0).acceleration.y != 0.0;
        let mut worst = 0.0f64;
        for k in 0..195 {
            let t = k as f64 * h;
            p.advance_at(&step(t), h, t, None);
            let o = p.outputs().platform;
            let felt = if lateral {
                o.acceleration.y - GRAVITY * crate::math::sin(o.attitude.x)
            } else {
                o.acceleration.x + GRAVITY * crate::math::sin(o.attitude.y)
            };
            worst = worst.max(felt.abs());
        }
        worst
    }

    #[test]
    fn with_preview_the_felt_force_keeps_to_its_band_before_an_onset() {
        // The vehicle's force is 0 before 2 s: the felt force of the preparation stays within
        // mpc.preview.forceMargin (0.3 m/s², plus the ADMM's tolerance and the discretisation
        // between block ends); without the band (a margin of 100) the plan pre-positions with
        // a larger felt force — the rows are what keeps it small. Both groups, so the sign of
        // each tilt coupling (+g pitch, −g roll) is pinned.
        for (axis, step) in [
            ("surge", surge_step as fn(f64) -> Inputs),
            ("sway", sway_step),
        ] {
            let (with_band, without) = (pre_cue(step, 0.3), pre_cue(step, 100.0));
            println!(
                "{axis}: largest felt force before the step {with_band:.3} (band 0.3), {without:.3} (no band)"
            );
            assert!(with_band <= 0.36, "{axis}: {with_band}");
            assert!(
                without > with_band + 0.1,
                "{axis}: {without} vs {with_band}"
            );
        }
    }

    /// cnsMpc on the FD301 (surge and sway locked: a tilt alone, no felt rows) with a surge
    /// and a sway step known exactly: the preview's band, through the tilt's position rows,
    /// lets the tilt go past the bound it keeps without preview (cnsMpc.tilt.maxSpecificForce,
    /// 0.55 m/s²) while the vehicle accelerates and brings it back to the band's margin (0.3
    /// m/s², plus the solver's tolerance and the discretisation) when the step ends; without the
    /// band (a margin of 100: the bound the envelope's) it is still tilted after the end. Both
    /// groups, so the sign of each tilt coupling (+g pitch, −g roll) is pinned.
    #[test]
    fn with_preview_a_tilt_alone_keeps_to_its_band() {
        use crate::variables::{enums, names};
        let run = |step: fn(f64) -> Inputs, margin: f64| {
            let src = Defaults::new()
                .with(names::ALGORITHM, f64::from(enums::algorithm::CNS_MPC))
                .with(names::FRAME, 2.0)
                .with(names::fd301::ENABLED, 1.0)
                .with(names::mpc::preview::FORCE_MARGIN, margin);
            let mut p = Pipeline::new(&src).unwrap();
            p.initialise(&step(0.0));
            let h = 0.01;
            p.set_preview(&rows(step, h, 10.0)).unwrap();
            let lateral = step(3.0).acceleration.y != 0.0;
            let (mut during, mut after) = (0.0f64, 0.0f64);
            for k in 0..800 {
                let t = k as f64 * h;
                p.advance_at(&step(t), h, t, None);
                let felt = tilt_felt(&mut p, lateral);
                if (2.0..6.0).contains(&t) {
                    during = during.max(felt);
                } else if t >= 6.0 {
                    after = after.max(felt.abs());
                }
            }
            (during, after)
        };
        for (axis, step) in [
            ("surge", surge_step as fn(f64) -> Inputs),
            ("sway", sway_step),
        ] {
            let ((during, after), (_, unbanded)) = (run(step, 0.3), run(step, 100.0));
            println!(
                "{axis}, tilt alone with preview: largest felt force during the step {during:.3}, \
                 after it {after:.3} m/s² (band 0.3); without the band {unbanded:.3} after it"
            );
            assert!(during > 0.55 + 0.1, "{axis}: {during}");
            assert!(after <= 0.36, "{axis}: {after}");
            assert!(unbanded > after + 0.1, "{axis}: {unbanded} vs {after}");
        }
    }

    fn braking_step(t: f64) -> Inputs {
        let mut i = surge_step(t);
        i.acceleration.x = -i.acceleration.x;
        i
    }

    fn left_step(t: f64) -> Inputs {
        let mut i = sway_step(t);
        i.acceleration.y = -i.acceleration.y;
        i
    }

    /// A yawing S-bend (aerospace axes): 3 m/s² to the right with a yaw rate of 0.2 rad/s on
    /// [1 s, 7 s), reversed into the mirror corner over 0.5 s, held to 10 s.
    fn yawing_s_bend(t: f64) -> Inputs {
        let side = if t < 1.0 {
            0.0
        } else if t < 7.0 {
            1.0
        } else {
            (1.0 - 4.0 * (t - 7.0)).max(-1.0)
        };
        Inputs {
            acceleration: Vector3::new(0.0, 3.0 * side, 0.0),
            angular_velocity: Vector3::new(0.0, 0.0, 0.2 * side),
            ..Default::default()
        }
    }

    /// cnsMpc's translation along the cab's yawed axes (docs/algorithms.md §12.9, "Its
    /// translation turns with the cab"): in a yawing S-bend the platform yaws by tens of
    /// degrees, and the physical specific force at the seat, f = L_ISᵀ(β)(S̈ − g_I) computed
    /// here from the platform's motion with nalgebra's rotation (independent of `cab.rs`),
    /// keeps the sway's acceleration out of the surge: at the reversal the mpc (base-frame
    /// translation) gives a surge cue of sin ψ·a_Y, cnsMpc only its tilt's and the yaw rate's
    /// small terms; both stay inside the idle zone.
    #[test]
    fn in_a_yawed_cab_the_translation_is_planned_along_the_cabs_axes() {
        use crate::variables::{enums, names};
        let run = |algorithm: i32| {
            let src = Defaults::new()
                .with(names::ALGORITHM, f64::from(algorithm))
                .with(names::FRAME, 2.0);
            let mut p = Pipeline::new(&src).unwrap();
            p.initialise(&yawing_s_bend(0.0));
            let h = 0.01;
            let (mut yaw, mut surge, mut limited) = (0.0f64, 0.0f64, false);
            for k in 0..1000 {
                let t = k as f64 * h;
                p.advance_at(&yawing_s_bend(t), h, t, None);
                let o = p.outputs();
                let m = o.platform;
                let r = nalgebra::Rotation3::from_euler_angles(
                    m.attitude.x,
                    m.attitude.y,
                    m.attitude.z,
                );
                let f = r.transpose() * (m.acceleration - Vector3::new(0.0, 0.0, GRAVITY));
                if t < 7.0 {
                    yaw = yaw.max(m.attitude.z.abs());
                }
                if (7.0..8.5).contains(&t) {
                    surge = surge.max(f.x.abs());
                }
                limited |= o.limited;
            }
            (yaw.to_degrees(), surge, limited)
        };
        let (yaw_m, surge_m, lim_m) = run(enums::algorithm::MPC);
        let (yaw_c, surge_c, lim_c) = run(enums::algorithm::CNS_MPC);
        println!(
            "largest yaw before the reversal: mpc {yaw_m:.1}°, cnsMpc {yaw_c:.1}°; largest \
             felt surge at the reversal: mpc {surge_m:.3} m/s², cnsMpc {surge_c:.3} m/s²; \
             limited: {lim_m} {lim_c}"
        );
        assert!(
            yaw_m > 15.0 && yaw_c > 15.0,
            "the platform yaws: {yaw_m} {yaw_c}"
        );
        assert!(
            surge_m > 0.3,
            "the base-frame sway is felt in surge: {surge_m}"
        );
        assert!(surge_c < 0.15, "the cab-frame sway is not: {surge_c}");
        assert!(!lim_c, "the turned plan stays in the idle zone");
    }

    /// cnsMpc on the FD301 (a tilt alone) without preview: a 3 m/s² step held for 4 s. Its
    /// tilt's bound is F_t = cnsMpc.tilt.maxSpecificForce until the force has held its side
    /// for cnsMpc.tilt.holdTime, then F_t + k·3 on the step's side (k =
    /// cnsMpc.tilt.forceShare.*), computed here from the parameters: the felt force goes past
    /// F_t and stays below F_t + 3k; not while braking (pitch) nor with a hold time longer than
    /// the step. Both signs of sway (the roll's coupling −g), surge accelerating and braking.
    #[test]
    fn without_preview_a_held_force_lets_the_tilt_give_a_share_of_it() {
        use crate::variables::{enums, names};
        let run = |step: fn(f64) -> Inputs, hold: f64, k: f64| {
            let src = Defaults::new()
                .with(names::ALGORITHM, f64::from(enums::algorithm::CNS_MPC))
                .with(names::FRAME, 2.0)
                .with(names::fd301::ENABLED, 1.0)
                .with(names::cns_mpc::tilt::HOLD_TIME, hold)
                .with(names::cns_mpc::tilt::force_share::ROLL, k)
                .with(names::cns_mpc::tilt::force_share::PITCH, k);
            let mut p = Pipeline::new(&src).unwrap();
            p.initialise(&step(0.0));
            let h = 0.01;
            let side = step(3.0).acceleration;
            let (lateral, sign) = if side.y != 0.0 {
                (true, side.y.signum())
            } else {
                (false, side.x.signum())
            };
            let mut during = 0.0f64;
            for k in 0..800 {
                let t = k as f64 * h;
                p.advance_at(&step(t), h, t, None);
                let felt = tilt_felt(&mut p, lateral);
                if (2.0..6.5).contains(&t) {
                    during = during.max(sign * felt);
                }
            }
            during
        };
        let d = Defaults::new();
        let base = d.real(names::cns_mpc::tilt::MAX_SPECIFIC_FORCE);
        let hold = d.real(names::cns_mpc::tilt::HOLD_TIME);
        assert!(hold < 3.0);
        // the default: no share (docs/algorithms.md §12.9, why)
        assert_eq!(d.real(names::cns_mpc::tilt::force_share::ROLL), 0.0);
        assert_eq!(d.real(names::cns_mpc::tilt::force_share::PITCH), 0.0);
        let k_measured = 0.3;
        // the solver's tolerance and the angle between block ends
        let tol = 0.03;
        for (name, step) in [
            ("sway right", sway_step as fn(f64) -> Inputs),
            ("sway left", left_step),
            ("surge accelerating", surge_step),
        ] {
            // k = 0.1: the bound F_t + 0.3 binds within the step; k = 0.3's bound does not
            // within 4 s (the tilt grows at ℓ·tilt.rateLimit at most)
            let (bound, held) = (base + 3.0 * 0.1, run(step, hold, 0.1));
            let (free, short) = (run(step, hold, k_measured), run(step, 10.0, k_measured));
            let none = run(step, hold, 0.0);
            println!(
                "{name}: largest felt force {held:.3} m/s² (bound {bound:.3}); k = 0.3: \
                 {free:.3} (bound {:.3}), with a hold time of 10 s {short:.3}, k = 0: {none:.3} \
                 (bound {base})",
                base + 3.0 * k_measured
            );
            assert!(held > bound - 0.05 && held <= bound + tol, "{name}: {held}");
            assert!(
                free > bound + 0.1 && free <= base + 3.0 * k_measured + tol,
                "{name}: {free}"
            );
            assert!(short > base - 0.1 && short <= base + tol, "{name}: {short}");
            assert!(none > base - 0.1 && none <= base + tol, "{name}: {none}");
        }
        let braking = run(braking_step, hold, k_measured);
        println!("surge braking: largest felt force {braking:.3} m/s² (bound {base})");
        assert!(braking > base - 0.1 && braking <= base + tol, "{braking}");
    }

    #[test]
    fn an_exact_preview_anticipates_a_surge_step_and_lowers_the_errors() {
        let (b0, phys0, perc0) = run_surge_step(None);
        println!(
            "no preview: at 1.9 s pitch {:.2e} rad, surge {:.2e} m; ∫e² physical {phys0:.3}, perceived {perc0:.3}",
            b0.0, b0.1
        );
        assert!(b0.0.abs() < 1e-9 && b0.1.abs() < 1e-9, "{b0:?}");
        for source in ["file", "array"] {
            let (b, phys, perc) = run_surge_step(Some(source));
            println!(
                "{source}: at 1.9 s pitch {:.2e} rad, surge {:.2e} m; ∫e² physical {phys:.3}, perceived {perc:.3}",
                b.0, b.1
            );
            // Before the step: nose up and surging back or forward, ahead of the force.
            assert!(b.0 > 1e-3, "{source}: {b:?}");
            assert!(phys < 0.9 * phys0, "{source}: {phys} vs {phys0}");
            assert!(perc < perc0, "{source}: {perc} vs {perc0}");
        }
        // A preview that ends at 1 s (before the step): as without preview once it ended.
        let (b, phys, _) = run_surge_step(Some("short"));
        assert!(b.0.abs() < 1e-9 && b.1.abs() < 1e-9, "{b:?}");
        assert!((phys - phys0).abs() < 1e-9 * phys0);
    }

    #[test]
    fn a_step_with_preview_allocates_nothing() {
        let ts = 0.05;
        let a = array(wavy, 0.0, ts);
        for source in ["file", "array"] {
            let mut p = Pipeline::new(&mpc(1.0)).unwrap();
            p.initialise(&wavy(0.0));
            p.set_preview(&rows(wavy, 0.01, 5.0)).unwrap();
            // Past the first solves (and the end of the file at 5 s: the held part too).
            for k in 0..50 {
                let t = k as f64 * 0.1;
                p.advance_at(&wavy(t), 0.01, t, (source == "array").then_some(&a[..]));
            }
            let before = allocations();
            for k in 0..700 {
                let t = 0.5 + k as f64 * 0.01;
                p.advance_at(&wavy(t), 0.01, t, (source == "array").then_some(&a[..]));
            }
            let n = allocations() - before;
            assert_eq!(n, 0, "{source}: {n} allocations in 700 steps");
        }
        // The counter counts.
        let before = allocations();
        let v = std::hint::black_box(vec![1u8; 10]);
        assert!(allocations() > before && v.len() == 10);
    }

    #[test]
    fn a_step_on_a_hexapod_allocates_nothing() {
        use crate::variables::enums::{algorithm, kinematics};
        for (kind, code) in [
            (kinematics::HEXAPOD, algorithm::CLASSICAL),
            (kinematics::HEXAPOD, algorithm::MPC),
            (kinematics::HEXAPOD_ROTARY, algorithm::OPTIMAL),
        ] {
            let file = if kind == kinematics::HEXAPOD {
                "hexapod-midsize.ssv"
            } else {
                "hexapodRotary-hobby.ssv"
            };
            let src = Defaults::preset(file).with(names::ALGORITHM, f64::from(code));
            let mut p = Pipeline::new(&src).unwrap();
            p.initialise(&wavy(0.0));
            for k in 0..50 {
                p.advance(&wavy(k as f64 * 0.1), 0.01);
            }
            let before = allocations();
            let mut limited = 0;
            for k in 0..700 {
                let mut u = wavy(0.5 + k as f64 * 0.01);
                u.acceleration *= 8.0;
                p.advance(&u, 0.01);
                limited += usize::from(p.outputs().limited);
            }
            let n = allocations() - before;
            // Strong enough that a stage acts (but for mpc, which plans inside the actuators).
            assert!(
                limited > 0 || code == algorithm::MPC,
                "{file}: never limited"
            );
            assert_eq!(
                n, 0,
                "{file}, algorithm {code}: {n} allocations in 700 steps"
            );
        }
    }
}

/// A measurement, not a test (ignored; docs/algorithms.md §12 quotes it): every scenario of
/// the library (`scenarios/*.csv`, 100 Hz, ISO 8855, kinematic) through the pipeline with
/// `algorithm = mpc`, without preview and with the scenario itself as the preview file. The
/// false cues follow tools/assess/metrics.py on the x and y axes (0.1 s causal moving average
/// of both signals; vehicle cue when |f| > 0.17 m/s²; wrong-way = |platform| when of the
/// other sign, spurious = |platform − vehicle| when the vehicle gives none), with the
/// platform's felt force linearised at the motion reference point (f_x = ẍ + g·sin θ,
/// f_y = ÿ − g·sin φ, aerospace axes), and the time per step. Run with
/// `cargo test --release --lib measure_scenarios_with_preview -- --ignored --nocapture`
/// (`PREVIEW_WHEN=1`: also when each new worst wrong-way cue happens; `PREVIEW_MPC=key=value,…`
/// overrides `mpc.*` parameters of the runs with preview).
#[cfg(test)]
mod preview_measure {
    use super::*;
    use crate::frames::GRAVITY;
    use crate::test_support::Defaults;

    fn read(path: &std::path::Path) -> Rows {
        let text = std::fs::read_to_string(path).unwrap();
        let mut rows = Rows::default();
        for line in text.lines().skip(1).filter(|l| !l.trim().is_empty()) {
            let v: Vec<f64> = line.split(',').map(|x| x.trim().parse().unwrap()).collect();
            rows.time.push(v[0]);
            rows.inputs.push(Inputs {
                acceleration: Vector3::new(v[1], v[2], v[3]),
                angular_velocity: Vector3::new(v[4], v[5], v[6]),
                roll: v[7],
                pitch: v[8],
                ..Default::default()
            });
        }
        rows
    }

    fn smooth(x: &[f64], n: usize) -> Vec<f64> {
        let mut out = Vec::with_capacity(x.len());
        let mut sum = 0.0;
        for i in 0..x.len() {
            sum += x[i];
            if i >= n {
                sum -= x[i - n];
            }
            out.push(sum / (i + 1).min(n) as f64);
        }
        out
    }

    /// (wrong-way, spurious, RMS of the physical error, RMS of the perceived error, µs per
    /// step of `advance`/`advance_at`).
    fn run(rows: &Rows, preview: bool) -> [f64; 5] {
        let mut src = Defaults::new().with("algorithm", 5.0);
        if preview {
            let spec = std::env::var("PREVIEW_MPC").unwrap_or_default();
            for kv in spec.split(',').filter(|s| !s.is_empty()) {
                let (k, v) = kv.split_once('=').unwrap();
                src = src.with(&format!("mpc.{k}"), v.parse().unwrap());
            }
        }
        let mut p = Pipeline::new(&src).unwrap();
        p.initialise(&rows.inputs[0]);
        if preview {
            p.set_preview(rows).unwrap();
        }
        let (mut veh, mut plat) = ([Vec::new(), Vec::new()], [Vec::new(), Vec::new()]);
        let mut perceived = 0.0;
        let mut elapsed = std::time::Duration::ZERO;
        let n = rows.time.len();
        for i in 0..n - 1 {
            let (t, h) = (rows.time[i], rows.time[i + 1] - rows.time[i]);
            let u = &rows.inputs[i];
            let converted = p.vehicle;
            let v = p.vehicle_motion(&converted.clone().convert(u, h));
            let start = std::time::Instant::now();
            if preview {
                p.advance_at(u, h, t, None);
            } else {
                p.advance(u, h);
            }
            elapsed += start.elapsed();
            let m = p.outputs.platform;
            veh[0].push(v.specific_force.x);
            veh[1].push(v.specific_force.y);
            plat[0].push(m.acceleration.x + GRAVITY * crate::math::sin(m.attitude.y));
            plat[1].push(m.acceleration.y - GRAVITY * crate::math::sin(m.attitude.x));
            perceived += p.outputs().error_specific_force.powi(2);
        }
        let (mut wrong, mut spurious, mut physical) = (0.0f64, 0.0f64, 0.0);
        for a in 0..2 {
            let (v, q) = (smooth(&veh[a], 10), smooth(&plat[a], 10));
            for (i, (v, q)) in v.iter().zip(&q).enumerate() {
                if v.abs() > 0.17 {
                    if v * q < 0.0 {
                        if q.abs() > wrong && std::env::var("PREVIEW_WHEN").is_ok() {
                            println!(
                                "  wrong-way axis {a} at {:.2} s: vehicle {v:.2}, platform {q:.2}",
                                rows.time[i]
                            );
                        }
                        wrong = wrong.max(q.abs());
                    }
                } else {
                    spurious = spurious.max((q - v).abs());
                }
            }
            physical += veh[a]
                .iter()
                .zip(&plat[a])
                .map(|(v, q)| (q - v).powi(2))
                .sum::<f64>();
        }
        let k = (n - 1) as f64;
        if let Some(a) = p
            .algorithm
            .as_any()
            .downcast_ref::<crate::washout::mpc::Mpc>()
        {
            let st = a.stats();
            println!(
                "  preview {preview}: {} solves, {:.1} % at the iteration cap, {:.2} % fallbacks",
                st.solves,
                100.0 * st.capped as f64 / st.solves as f64,
                100.0 * st.fallbacks as f64 / st.solves as f64
            );
        }
        [
            wrong,
            spurious,
            (physical / k).sqrt(),
            (perceived / k).sqrt(),
            elapsed.as_secs_f64() * 1e6 / k,
        ]
    }

    #[test]
    #[ignore]
    fn measure_scenarios_with_preview() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
        let mut files: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "csv"))
            .collect();
        files.sort();
        println!(
            "| scenario | preview | wrong-way m/s² | spurious m/s² | physical f error RMS m/s² | perceived f error RMS m/s² | µs per 10 ms step |"
        );
        println!("|---|---|---|---|---|---|---|");
        for f in files {
            let rows = read(&f);
            let name = f.file_stem().unwrap().to_string_lossy().to_string();
            for preview in [false, true] {
                let m = run(&rows, preview);
                println!(
                    "| {name} | {} | {:.2} | {:.2} | {:.3} | {:.3} | {:.0} |",
                    if preview { "yes" } else { "no" },
                    m[0],
                    m[1],
                    m[2],
                    m[3],
                    m[4]
                );
            }
        }
    }
}
