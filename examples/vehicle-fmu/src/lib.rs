//! An example vehicle-dynamics FMU (FMI 2.0 co-simulation) that drives MotionCueing.fmu in
//! the co-simulations of `examples/` (examples/README.md). The model is in [`model`] (safe,
//! no pointers); [`Vehicle`] is one instance with its variables; `ffi` is the thin C
//! boundary, the only `unsafe` code of this crate.

mod ffi;
pub mod model;

use model::{CAR, Command, Manoeuvre, Outputs, Rates, State};

/// The GUID of [`model_description`]; changed by hand whenever a variable changes.
pub const GUID: &str = "{6b1f0c52-3e7a-4d0b-9a51-2f8d5e4c7a11}";
/// The modelIdentifier (and the shared library's name).
pub const MODEL_IDENTIFIER: &str = "Vehicle";
/// The internal integration step, s: a communication step is split into steps no longer.
pub const MAX_STEP: f64 = 1e-3;

/// Causality of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Output,
}

/// One Real variable: value reference = its index in [`REALS`].
pub struct Real {
    pub name: &'static str,
    pub causality: Causality,
    pub unit: &'static str,
    pub start: f64,
    pub description: &'static str,
}

const fn out(name: &'static str, unit: &'static str, description: &'static str) -> Real {
    Real {
        name,
        causality: Causality::Output,
        unit,
        start: 0.0,
        description,
    }
}

/// Every Real variable, in value-reference order. Axes ISO 8855 (x forward, y left, z up),
/// 3-2-1 Euler angles.
pub const REALS: [Real; 32] = [
    Real {
        name: "speed0",
        causality: Causality::Parameter,
        unit: "m/s",
        start: 25.0,
        description: "Initial and held speed (the launch and the composite drive start from rest)",
    },
    Real {
        name: "mu",
        causality: Causality::Parameter,
        unit: "1",
        start: 1.0,
        description: "Tyre-road friction coefficient",
    },
    out(
        "acceleration.x",
        "m/s2",
        "Kinematic acceleration of the CG along body x (gravity excluded)",
    ),
    out(
        "acceleration.y",
        "m/s2",
        "Kinematic acceleration of the CG along body y",
    ),
    out(
        "acceleration.z",
        "m/s2",
        "Kinematic acceleration of the CG along body z (the body heave on a rough road)",
    ),
    out(
        "angularVelocity.x",
        "rad/s",
        "Body angular velocity about x",
    ),
    out(
        "angularVelocity.y",
        "rad/s",
        "Body angular velocity about y",
    ),
    out(
        "angularVelocity.z",
        "rad/s",
        "Body angular velocity about z",
    ),
    out(
        "angularAcceleration.x",
        "rad/s2",
        "Body angular acceleration about x",
    ),
    out(
        "angularAcceleration.y",
        "rad/s2",
        "Body angular acceleration about y",
    ),
    out(
        "angularAcceleration.z",
        "rad/s2",
        "Body angular acceleration about z",
    ),
    out("eulerRate.roll", "rad/s", "Roll Euler-angle rate"),
    out("eulerRate.pitch", "rad/s", "Pitch Euler-angle rate"),
    out("eulerRate.yaw", "rad/s", "Yaw Euler-angle rate"),
    out("velocity.x", "m/s", "Velocity of the CG along body x"),
    out("velocity.y", "m/s", "Velocity of the CG along body y"),
    out("velocity.z", "m/s", "Velocity of the CG along body z"),
    out(
        "velocityInertial.x",
        "m/s",
        "Velocity of the CG along inertial x",
    ),
    out(
        "velocityInertial.y",
        "m/s",
        "Velocity of the CG along inertial y",
    ),
    out(
        "velocityInertial.z",
        "m/s",
        "Velocity of the CG along inertial z",
    ),
    out("attitude.roll", "rad", "Roll angle (right side down > 0)"),
    out("attitude.pitch", "rad", "Pitch angle (nose down > 0)"),
    out("attitude.yaw", "rad", "Heading (left > 0)"),
    out(
        "attitude.quaternion.w",
        "1",
        "Attitude quaternion (body to inertial), scalar part",
    ),
    out("attitude.quaternion.x", "1", "Attitude quaternion, x"),
    out("attitude.quaternion.y", "1", "Attitude quaternion, y"),
    out("attitude.quaternion.z", "1", "Attitude quaternion, z"),
    out("position.x", "m", "CG position along inertial x"),
    out("position.y", "m", "CG position along inertial y"),
    out("speed", "m/s", "Forward speed u"),
    out(
        "steer",
        "rad",
        "Road-wheel steering angle of the driver (left > 0)",
    ),
    out(
        "driver.acceleration",
        "m/s2",
        "Longitudinal acceleration the driver demands",
    ),
];

/// The one Integer variable, value reference 0.
pub const MANOEUVRE: &str = "manoeuvre";

/// The FMI 2.0 modelDescription.xml of this FMU, generated from [`REALS`].
pub fn model_description() -> String {
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"Vehicle\" guid=\"{GUID}\" \
         description=\"Single-track vehicle with saturating tyres, load transfer, body roll and pitch, and a scripted driver (MotionCueing examples)\" \
         generationTool=\"MotionCueing examples/vehicle-fmu\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">\n"
    ));
    x.push_str(&format!(
        "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" canHandleVariableCommunicationStepSize=\"true\" canNotUseMemoryManagementFunctions=\"true\"/>\n"
    ));
    x.push_str("  <UnitDefinitions>\n");
    for (u, base) in [
        ("1", ""),
        ("m", "m=\"1\""),
        ("m/s", "m=\"1\" s=\"-1\""),
        ("m/s2", "m=\"1\" s=\"-2\""),
        ("rad", "rad=\"1\""),
        ("rad/s", "rad=\"1\" s=\"-1\""),
        ("rad/s2", "rad=\"1\" s=\"-2\""),
    ] {
        if base.is_empty() {
            x.push_str(&format!("    <Unit name=\"{u}\"/>\n"));
        } else {
            x.push_str(&format!(
                "    <Unit name=\"{u}\"><BaseUnit {base}/></Unit>\n"
            ));
        }
    }
    x.push_str("  </UnitDefinitions>\n");
    x.push_str("  <DefaultExperiment startTime=\"0\" stopTime=\"10\" stepSize=\"0.001\"/>\n");
    x.push_str("  <ModelVariables>\n");
    let mut outputs = vec![];
    for (vr, v) in REALS.iter().enumerate() {
        let (caus, var, start) = match v.causality {
            Causality::Parameter => (
                "parameter",
                "fixed\" initial=\"exact",
                format!(" start=\"{}\"", v.start),
            ),
            Causality::Output => ("output", "continuous", String::new()),
        };
        if v.causality == Causality::Output {
            outputs.push(vr + 1);
        }
        x.push_str(&format!(
            "    <ScalarVariable name=\"{}\" valueReference=\"{vr}\" causality=\"{caus}\" variability=\"{var}\" description=\"{}\"><Real unit=\"{}\"{start}/></ScalarVariable>\n",
            v.name, v.description, v.unit
        ));
    }
    x.push_str(&format!(
        "    <ScalarVariable name=\"{MANOEUVRE}\" valueReference=\"0\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\" description=\"1 hard brake, 2 launch, 3 double lane change (ISO 3888-1 style), 4 slalom, 5 step steer (ISO 7401 style), 6 city stop, 7 steady-state corner, 8 rough road (ISO 8608 B/C), 9 composite drive (examples/README.md)\"><Integer start=\"1\" min=\"1\" max=\"9\"/></ScalarVariable>\n"
    ));
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    for i in &outputs {
        x.push_str(&format!(
            "      <Unknown index=\"{i}\" dependencies=\"\"/>\n"
        ));
    }
    x.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for i in &outputs {
        x.push_str(&format!("      <Unknown index=\"{i}\"/>\n"));
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// One instance: parameters, state, outputs.
pub struct Vehicle {
    pub reals: [f64; REALS.len()],
    pub manoeuvre: i32,
    pub time: f64,
    state: State,
    /// The longitudinal acceleration of the last step (load transfer).
    ax: f64,
    initialised: bool,
}

impl Default for Vehicle {
    fn default() -> Self {
        Self::new()
    }
}

impl Vehicle {
    pub fn new() -> Self {
        Vehicle {
            reals: REALS.map(|r| r.start),
            manoeuvre: 1,
            time: 0.0,
            state: State::default(),
            ax: 0.0,
            initialised: false,
        }
    }

    fn manoeuvre(&self) -> Result<Manoeuvre, String> {
        Manoeuvre::from_int(self.manoeuvre)
            .ok_or_else(|| format!("manoeuvre = {} is not one of 1..=9", self.manoeuvre))
    }

    /// `fmi2ExitInitializationMode`: checks the parameters, starts at speed0 (rest for the
    /// launch), computes the outputs.
    pub fn initialise(&mut self) -> Result<(), String> {
        let m = self.manoeuvre()?;
        let (u0, mu) = (self.reals[0], self.reals[1]);
        if !(u0.is_finite() && (0.0..=70.0).contains(&u0)) {
            return Err(format!("speed0 = {u0} m/s must be within [0, 70]"));
        }
        if !(mu.is_finite() && mu > 0.05 && mu <= 2.0) {
            return Err(format!("mu = {mu} must be within (0.05, 2]"));
        }
        self.state = State {
            u: if matches!(m, Manoeuvre::Launch | Manoeuvre::Composite) {
                0.0
            } else {
                u0
            },
            ..Default::default()
        };
        self.ax = 0.0;
        self.initialised = true;
        self.publish();
        Ok(())
    }

    fn command(&self) -> Command {
        let m = self.manoeuvre().unwrap_or(Manoeuvre::HardBrake);
        model::driver(m, self.reals[0], self.time, &self.state)
    }

    fn rates(&self, cmd: &Command) -> Rates {
        model::rates(&CAR, self.reals[1], &self.state, cmd, self.ax)
    }

    /// Writes the outputs of the current state and time.
    fn publish(&mut self) {
        let cmd = self.command();
        let k = self.rates(&cmd);
        let o: Outputs = model::outputs(&self.state, &k);
        let vals = [
            o.acceleration.as_slice(),
            &o.angular_velocity,
            &o.angular_acceleration,
            &o.euler_rate,
            &o.velocity_body,
            &o.velocity_inertial,
            &o.attitude,
            &o.quaternion,
            &[
                self.state.x,
                self.state.y,
                self.state.u,
                cmd.steer,
                cmd.accel,
            ],
        ]
        .concat();
        self.reals[2..].copy_from_slice(&vals);
    }

    /// `fmi2DoStep`: integrates [t, t + h] in equal RK4 steps of at most [`MAX_STEP`].
    pub fn do_step(&mut self, h: f64) -> Result<(), String> {
        if !self.initialised {
            return Err("fmi2DoStep before fmi2ExitInitializationMode".into());
        }
        if !(h.is_finite() && h > 0.0 && h <= 1e4) {
            return Err(format!("communicationStepSize = {h} must be in (0, 1e4] s"));
        }
        let n = (h / MAX_STEP - 1e-9).ceil().max(1.0) as usize;
        let dt = h / n as f64;
        for _ in 0..n {
            let cmd = self.command();
            let k = self.rates(&cmd);
            self.state = model::rk4(&CAR, self.reals[1], &self.state, &cmd, self.ax, dt);
            self.ax = k.ax;
            self.time += dt;
        }
        self.publish();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_committed_description_is_the_generated_one() {
        // `cargo xtask examples` packs the committed file; regenerate it with
        // `VEHICLE_FMU_WRITE_DESCRIPTION=1 cargo test -p vehicle_fmu` after a change.
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription.xml");
        if std::env::var_os("VEHICLE_FMU_WRITE_DESCRIPTION").is_some() {
            std::fs::write(path, model_description()).unwrap();
        }
        let committed = std::fs::read_to_string(path).unwrap_or_default();
        assert!(
            committed == model_description(),
            "{path} differs from model_description(): regenerate it"
        );
    }

    #[test]
    fn the_description_lists_every_variable_once() {
        let xml = model_description();
        for (vr, v) in REALS.iter().enumerate() {
            assert!(xml.contains(&format!("name=\"{}\" valueReference=\"{vr}\"", v.name)));
        }
        assert_eq!(xml.matches("<ScalarVariable").count(), REALS.len() + 1);
    }

    #[test]
    fn an_instance_brakes_in_steps_of_any_size() {
        let mut v = Vehicle::new();
        v.initialise().unwrap();
        for _ in 0..200 {
            v.do_step(0.01).unwrap();
        }
        let ax = v.reals[2];
        assert!((ax + 8.0).abs() < 0.3, "{ax}");
        assert!(v.reals[21] > 0.0); // braking dives the nose: pitch > 0 in ISO 8855
        v.manoeuvre = 10;
        assert!(v.initialise().is_err());
    }
}
