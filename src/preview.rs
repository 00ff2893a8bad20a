//! The vehicle's future motion, when the master knows it (issue 13): a scripted scenario, a
//! recorded lap, the OMCT. The model-predictive washout (`algorithm = mpc`,
//! [`crate::washout::mpc`], docs/algorithms.md §12 "Reference with preview") plans against it
//! instead of assuming that the present motion decays.
//!
//! Two sources, both in the user's frame and in the form of the FMU's inputs:
//!
//! - **rows** ([`Rows`]), e.g. the CSV file `mpc.preview.file`: strictly increasing times of
//!   the simulation clock, one [`Inputs`] per time. [`crate::pipeline::Pipeline::set_preview`]
//!   converts them once, at initialisation, exactly as the live inputs are converted (the
//!   vehicle conversion of `crate::vehicle`, then gravity and the frame), into a [`Table`];
//! - **the FMI 3.0 array** `mpc.preview.vehicle` ([`ARRAY_ROWS`] × [`ARRAY_COLUMNS`],
//!   row-major): row i is the motion at t + i·`mpc.preview.samplePeriod`, t the communication
//!   point at the start of the step. It is converted into a preallocated [`Table`] at every
//!   step ([`Table::refill_from_array`]): the columns are the acceleration and the body rates
//!   of the vehicle's reference point, moved to the head at `vehicle.headPosition` r with
//!   `a_head = a + α × r + ω × (ω × r)`, α the central difference of ω over the rows
//!   (one-sided at the first and last row); then gravity from roll and pitch
//!   (`vehicle.accelerationKind`) and the frame, as for the live inputs. The array carries no
//!   velocities, quaternions or Euler rates: the `vehicle.*Kind` parameters do not apply to
//!   it.
//!
//! # Table
//!
//! The felt specific force f and body angular velocity ω (internal aerospace axes,
//! [`VehicleMotion`]) at strictly increasing times t_0 < … < t_{n−1}, linearly interpolated
//! between them; before t_0 the first sample holds. Lookups allocate nothing and take
//! O(log n) (a binary search and the running integral of the interpolant, so a block mean is
//! the exact mean of the piecewise-linear signal, the trapezoid rule over the samples inside
//! and interpolated ends):
//!
//! - [`Table::at`] and [`Table::mean`]: `None` past the last time;
//! - [`Table::at_held`] and [`Table::mean_held`]: past the last time t_e, the last sample p_e
//!   decaying towards rest (f = [0, 0, −g], ω = 0) as `e^{−(t − t_e)/τ}` — the assumption of the washout without preview,
//!   continued from the last known value, so that the reference does not jump where the
//!   preview ends.

use crate::frames::GRAVITY;
use crate::math;
use crate::motion::VehicleMotion;
use crate::variables::names;
use crate::vehicle::Inputs;
use nalgebra::Vector3;

/// The parameter of the preview file (declared by the interface, String).
pub const FILE: &str = names::mpc::preview::FILE;
/// The time between two rows of the array (Real, s).
pub const SAMPLE_PERIOD: &str = names::mpc::preview::SAMPLE_PERIOD;
/// The FMI 3.0 array input.
pub const ARRAY: &str = names::mpc::preview::VEHICLE;

/// The vehicle's future inputs as the master will give them (user frame, the FMU's inputs
/// form), e.g. read from a CSV file: strictly increasing finite times (s, simulation time),
/// one `Inputs` per time.
#[derive(Clone, Debug, Default)]
pub struct Rows {
    pub time: Vec<f64>,
    pub inputs: Vec<Inputs>,
}

/// FMI 3.0 array input `mpc.preview.vehicle`: ARRAY_ROWS rows × ARRAY_COLUMNS columns,
/// row-major; row i is the vehicle's motion at t + i·mpc.preview.samplePeriod (t = the
/// communication point at the start of the step), in the user's frame, with the columns below.
pub const ARRAY_ROWS: usize = 51;
pub const ARRAY_COLUMNS: [&str; 8] = [
    names::vehicle::acceleration::X,
    names::vehicle::acceleration::Y,
    names::vehicle::acceleration::Z,
    names::vehicle::angular_velocity::X,
    names::vehicle::angular_velocity::Y,
    names::vehicle::angular_velocity::Z,
    names::vehicle::attitude::ROLL,
    names::vehicle::attitude::PITCH,
];
/// The number of values of the array, ARRAY_ROWS × ARRAY_COLUMNS.
pub const ARRAY_LEN: usize = ARRAY_ROWS * ARRAY_COLUMNS.len();

/// A [`VehicleMotion`] as six numbers: f, then ω.
type Six = [f64; 6];

/// At rest and level: f = [0, 0, −g], ω = 0. Past the end of a table the motion decays
/// towards it (what the washout without preview assumes of f + g and ω).
const REST: Six = [0.0, 0.0, -GRAVITY, 0.0, 0.0, 0.0];

fn pack(m: &VehicleMotion) -> Six {
    let (f, w) = (m.specific_force, m.angular_velocity);
    [f.x, f.y, f.z, w.x, w.y, w.z]
}

fn unpack(v: Six) -> VehicleMotion {
    VehicleMotion {
        specific_force: Vector3::new(v[0], v[1], v[2]),
        angular_velocity: Vector3::new(v[3], v[4], v[5]),
    }
}

fn lerp(a: &Six, b: &Six, s: f64) -> Six {
    std::array::from_fn(|i| a[i] + (b[i] - a[i]) * s)
}

/// The felt vehicle motion over time (module documentation).
#[derive(Clone, Debug, Default)]
pub struct Table {
    time: Vec<f64>,
    samples: Vec<Six>,
    /// `cumulative[i]` = ∫ from t_0 to t_i of the interpolant.
    cumulative: Vec<Six>,
    /// The array table: whether its last refill held a valid preview.
    valid: bool,
}

impl Table {
    /// A table of the samples at `time`; Err (why, naming the row) unless there are at least
    /// two, as many samples as times, every value finite and the times strictly increasing.
    pub fn new(time: Vec<f64>, samples: &[VehicleMotion]) -> Result<Table, String> {
        if time.len() != samples.len() {
            return Err(format!(
                "{} times but {} samples",
                time.len(),
                samples.len()
            ));
        }
        if time.len() < 2 {
            return Err(format!("at least 2 rows are needed, got {}", time.len()));
        }
        for (i, t) in time.iter().enumerate() {
            if !t.is_finite() {
                return Err(format!("row {}: time {t} is not finite", i + 1));
            }
            if i > 0 && *t <= time[i - 1] {
                return Err(format!(
                    "row {}: time {t} does not increase (previous {})",
                    i + 1,
                    time[i - 1]
                ));
            }
        }
        let samples: Vec<Six> = samples.iter().map(pack).collect();
        if let Some(i) = samples
            .iter()
            .position(|s| s.iter().any(|x| !x.is_finite()))
        {
            return Err(format!("row {}: a value is not finite", i + 1));
        }
        let mut t = Table {
            cumulative: vec![[0.0; 6]; time.len()],
            time,
            samples,
            valid: true,
        };
        t.integrate();
        Ok(t)
    }

    /// The table of the FMI 3.0 array: [`ARRAY_ROWS`] samples, preallocated, invalid until
    /// the first [`Table::refill_from_array`].
    pub fn for_array() -> Table {
        Table {
            time: (0..ARRAY_ROWS).map(|i| i as f64).collect(),
            samples: vec![[0.0; 6]; ARRAY_ROWS],
            cumulative: vec![[0.0; 6]; ARRAY_ROWS],
            valid: false,
        }
    }

    /// Whether the table holds a preview (always, but for an array table whose last refill
    /// was refused).
    pub fn is_valid(&self) -> bool {
        self.valid
    }

    /// The first and the last time.
    pub fn start(&self) -> f64 {
        self.time[0]
    }
    pub fn end(&self) -> f64 {
        self.time[self.time.len() - 1]
    }

    /// The sample times and samples (for tests and diagnostics).
    pub fn samples(&self) -> impl Iterator<Item = (f64, VehicleMotion)> + '_ {
        self.time
            .iter()
            .zip(&self.samples)
            .map(|(&t, s)| (t, unpack(*s)))
    }

    /// The running integral of the interpolant at every sample (trapezoids).
    fn integrate(&mut self) {
        self.cumulative[0] = [0.0; 6];
        for i in 1..self.time.len() {
            let h = self.time[i] - self.time[i - 1];
            let (a, b) = (self.samples[i - 1], self.samples[i]);
            let c = self.cumulative[i - 1];
            self.cumulative[i] = std::array::from_fn(|j| c[j] + 0.5 * h * (a[j] + b[j]));
        }
    }

    /// The segment [t_i, t_{i+1}] that holds t (the first or the last outside).
    fn segment(&self, t: f64) -> usize {
        let n = self.time.len();
        self.time
            .partition_point(|&x| x <= t)
            .saturating_sub(1)
            .min(n - 2)
    }

    /// The interpolant at t in [t_0, t_e]; the first sample before t_0.
    fn value(&self, t: f64) -> Six {
        if t <= self.time[0] {
            return self.samples[0];
        }
        let i = self.segment(t);
        let s = ((t - self.time[i]) / (self.time[i + 1] - self.time[i])).min(1.0);
        lerp(&self.samples[i], &self.samples[i + 1], s)
    }

    /// ∫ from t_0 to t of the interpolant, t ≤ t_e (negative before t_0, the first sample
    /// held).
    fn integral(&self, t: f64) -> Six {
        if t <= self.time[0] {
            let (s, d) = (self.samples[0], t - self.time[0]);
            return std::array::from_fn(|j| s[j] * d);
        }
        let i = self.segment(t);
        let (c, a, d) = (self.cumulative[i], self.samples[i], t - self.time[i]);
        let v = self.value(t);
        std::array::from_fn(|j| c[j] + 0.5 * d * (a[j] + v[j]))
    }

    /// The motion at time t; `None` past the last time.
    pub fn at(&self, t: f64) -> Option<VehicleMotion> {
        (t <= self.end()).then(|| unpack(self.value(t)))
    }

    /// The mean motion over [a, b] (a < b; the value at a if b ≤ a); `None` if b is past the
    /// last time.
    pub fn mean(&self, a: f64, b: f64) -> Option<VehicleMotion> {
        if b.is_nan() || b > self.end() {
            return None;
        }
        if a.is_nan() || b <= a {
            return self.at(a);
        }
        let (fa, fb) = (self.integral(a), self.integral(b));
        Some(unpack(std::array::from_fn(|j| (fb[j] - fa[j]) / (b - a))))
    }

    /// [`Table::at`]; past the last time t_e the last sample p_e decaying towards rest:
    /// `rest + (p_e − rest)·e^{−(t − t_e)/τ}`.
    pub fn at_held(&self, t: f64, tau: f64) -> VehicleMotion {
        let e = self.end();
        if t <= e {
            return unpack(self.value(t));
        }
        let k = math::exp(-(t - e) / tau);
        let last = self.samples[self.samples.len() - 1];
        unpack(std::array::from_fn(|j| REST[j] + (last[j] - REST[j]) * k))
    }

    /// [`Table::mean`]; past the last time t_e the last sample decaying towards rest as in
    /// [`Table::at_held`] (the exact mean of that exponential for the part of [a, b] past t_e).
    pub fn mean_held(&self, a: f64, b: f64, tau: f64) -> VehicleMotion {
        if a.is_nan() || b.is_nan() || b <= a {
            return self.at_held(a, tau);
        }
        let e = self.end();
        if b <= e {
            return self.mean(a, b).unwrap_or_default();
        }
        // ∫ over [a, min(b, t_e)] of the interpolant + ∫ over [c, b], c = max(a, t_e), of
        // rest + (p_e − rest)·e^{−(s − t_e)/τ}
        //   = rest·(b − c) + (p_e − rest)·τ·(e^{−(c − t_e)/τ} − e^{−(b − t_e)/τ}).
        let inside = if a < e {
            let (fa, fe) = (self.integral(a), self.integral(e));
            std::array::from_fn(|j| fe[j] - fa[j])
        } else {
            [0.0; 6]
        };
        let from = a.max(e);
        let weight = tau * (math::exp(-(from - e) / tau) - math::exp(-(b - e) / tau));
        let last = self.samples[self.samples.len() - 1];
        unpack(std::array::from_fn(|j| {
            (inside[j] + REST[j] * (b - from) + (last[j] - REST[j]) * weight) / (b - a)
        }))
    }

    /// Refills the array table (allocates nothing): row i at `t0 + i·dt`, the array in the
    /// user's frame (module documentation), `head` = `vehicle.headPosition` (user frame),
    /// `convert` = gravity and the frame of the live inputs
    /// ([`crate::pipeline::Pipeline::vehicle_motion`]). An array of another length than
    /// [`ARRAY_LEN`], a non-finite value or a non-positive `dt` leaves the table invalid
    /// (returns false): the step runs without preview.
    pub fn refill_from_array(
        &mut self,
        t0: f64,
        dt: f64,
        array: &[f64],
        head: Vector3<f64>,
        convert: impl Fn(&Inputs) -> VehicleMotion,
    ) -> bool {
        let nc = ARRAY_COLUMNS.len();
        self.valid = array.len() == ARRAY_LEN
            && self.time.len() == ARRAY_ROWS
            && dt > 0.0
            && t0.is_finite()
            && (t0 + dt * (ARRAY_ROWS - 1) as f64).is_finite()
            && array.iter().all(|x| x.is_finite());
        if !self.valid {
            return false;
        }
        let row = |i: usize| &array[i * nc..(i + 1) * nc];
        let omega = |i: usize| {
            let r = row(i);
            Vector3::new(r[3], r[4], r[5])
        };
        for i in 0..ARRAY_ROWS {
            let r = row(i);
            let w = omega(i);
            let alpha = if i == 0 {
                (omega(1) - w) / dt
            } else if i == ARRAY_ROWS - 1 {
                (w - omega(i - 1)) / dt
            } else {
                (omega(i + 1) - omega(i - 1)) / (2.0 * dt)
            };
            let a = Vector3::new(r[0], r[1], r[2]);
            let u = Inputs {
                acceleration: a + alpha.cross(&head) + w.cross(&w.cross(&head)),
                angular_velocity: w,
                roll: r[6],
                pitch: r[7],
                ..Default::default()
            };
            self.time[i] = t0 + i as f64 * dt;
            self.samples[i] = pack(&convert(&u));
        }
        self.valid = self.samples.iter().flatten().all(|x| x.is_finite());
        self.integrate();
        self.valid
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn motion(fx: f64, wz: f64) -> VehicleMotion {
        VehicleMotion {
            specific_force: Vector3::new(fx, 0.0, -GRAVITY),
            angular_velocity: Vector3::new(0.0, 0.0, wz),
        }
    }

    /// f_x = t² on a non-uniform grid: the interpolant and its exact integral by hand.
    #[test]
    fn lookups_are_those_of_the_piecewise_linear_signal() {
        let time = vec![0.0, 0.5, 1.0, 2.0, 4.0];
        let s: Vec<_> = time.iter().map(|&t| motion(t * t, 1.0 - t)).collect();
        let tab = Table::new(time, &s).unwrap();
        // Interpolation: between 2 and 4, f_x goes 4 → 16.
        assert_eq!(tab.at(3.0).unwrap().specific_force.x, 10.0);
        assert_eq!(tab.at(-1.0).unwrap().specific_force.x, 0.0); // first held before
        assert!(tab.at(4.0 + 1e-9).is_none());
        assert!(tab.mean(1.0, 4.5).is_none());
        // Mean over [0.25, 3]: ∫ of the interpolant = 0.25·(0+0.25)/2·... computed piecewise:
        let f = |t: f64| tab.at(t).unwrap().specific_force.x;
        let pieces = [(0.25, 0.5), (0.5, 1.0), (1.0, 2.0), (2.0, 3.0)];
        let want: f64 = pieces
            .iter()
            .map(|&(a, b)| 0.5 * (b - a) * (f(a) + f(b)))
            .sum();
        let got = tab.mean(0.25, 3.0).unwrap();
        assert!(
            (got.specific_force.x - want / 2.75).abs() < 1e-14,
            "{got:?}"
        );
        // ω_z = 1 − t is linear: its mean is the value at the midpoint, exactly.
        assert!((got.angular_velocity.z - (1.0 - 1.625)).abs() < 1e-14);
        assert_eq!(got.specific_force.z, -GRAVITY);
        // Before the start: the first sample held.
        let m = tab.mean(-2.0, -1.0).unwrap();
        assert_eq!(m.angular_velocity.z, 1.0);
    }

    #[test]
    fn past_the_end_the_last_value_decays_continuously() {
        let tab = Table::new(vec![0.0, 1.0], &[motion(0.0, 0.0), motion(2.0, 0.0)]).unwrap();
        let tau = 0.5;
        assert_eq!(tab.at_held(1.0, tau).specific_force.x, 2.0);
        let v = tab.at_held(1.0 + 1e-9, tau).specific_force.x;
        assert!((v - 2.0).abs() < 1e-8);
        let v = tab.at_held(2.0, tau).specific_force.x;
        assert!((v - 2.0 * math::exp(-2.0)).abs() < 1e-15);
        // f_z = −g is rest: it stays.
        assert_eq!(tab.at_held(3.0, tau).specific_force.z, -GRAVITY);
        assert!((tab.mean_held(0.5, 3.0, tau).specific_force.z + GRAVITY).abs() < 1e-14);
        // A block straddling the end: ∫_{0.5}^{1} 2s ds + ∫_1^2 2e^{−(s−1)/τ} ds.
        let want = (1.0 - 0.25) + 2.0 * tau * (1.0 - math::exp(-2.0));
        let got = tab.mean_held(0.5, 2.0, tau).specific_force.x;
        assert!((got - want / 1.5).abs() < 1e-14, "{got}");
        // Entirely past the end: the mean of the exponential.
        let got = tab.mean_held(1.5, 2.0, tau).specific_force.x;
        let want = 2.0 * tau * (math::exp(-1.0) - math::exp(-2.0)) / 0.5;
        assert!((got - want).abs() < 1e-14);
        // Continuity of the block mean as the end passes through the block.
        let a = tab.mean_held(0.9, 1.0, tau).specific_force.x;
        let b = tab.mean_held(0.9, 1.0 + 1e-9, tau).specific_force.x;
        assert!((a - b).abs() < 1e-8);
    }

    #[test]
    fn bad_rows_are_refused() {
        let s = [motion(0.0, 0.0); 3];
        assert!(
            Table::new(vec![0.0], &s[..1])
                .unwrap_err()
                .contains("2 rows")
        );
        let e = Table::new(vec![0.0, 1.0, 1.0], &s).unwrap_err();
        assert!(e.contains("row 3") && e.contains("increase"), "{e}");
        let e = Table::new(vec![0.0, f64::NAN, 1.0], &s).unwrap_err();
        assert!(e.contains("row 2"), "{e}");
        let mut bad = s;
        bad[1].angular_velocity.y = f64::INFINITY;
        let e = Table::new(vec![0.0, 1.0, 2.0], &bad).unwrap_err();
        assert!(e.contains("row 2"), "{e}");
        assert!(Table::new(vec![0.0, 1.0], &s).is_err());
    }

    /// The array of a vehicle at constant acceleration a, constant yaw rate r, in aerospace
    /// axes, converted with gravity added (kinematic), head at r_h.
    fn array(a: [f64; 3], w: [f64; 3], roll: f64, pitch: f64) -> Vec<f64> {
        (0..ARRAY_ROWS)
            .flat_map(|_| [a[0], a[1], a[2], w[0], w[1], w[2], roll, pitch])
            .collect()
    }

    fn kinematic(u: &Inputs) -> VehicleMotion {
        VehicleMotion {
            specific_force: u.acceleration + crate::frames::specific_force_at_rest(u.roll, u.pitch),
            angular_velocity: u.angular_velocity,
        }
    }

    #[test]
    fn the_array_of_a_level_still_vehicle_is_one_g_up() {
        let mut tab = Table::for_array();
        assert!(!tab.is_valid());
        let a = array([0.0; 3], [0.0; 3], 0.0, 0.0);
        assert!(tab.refill_from_array(2.0, 0.05, &a, Vector3::new(1.0, 0.5, -0.3), kinematic));
        for (i, (t, m)) in tab.samples().enumerate() {
            assert!((t - (2.0 + 0.05 * i as f64)).abs() < 1e-12);
            assert_eq!(m.specific_force, Vector3::new(0.0, 0.0, -GRAVITY));
            assert_eq!(m.angular_velocity, Vector3::zeros());
        }
        assert!((tab.end() - 4.5).abs() < 1e-12);
        // Wrong length or a NaN: invalid, no preview.
        assert!(!tab.refill_from_array(2.0, 0.05, &a[1..], Vector3::zeros(), kinematic));
        assert!(!tab.is_valid());
        let mut b = a.clone();
        b[100] = f64::NAN;
        assert!(!tab.refill_from_array(2.0, 0.05, &b, Vector3::zeros(), kinematic));
        assert!(tab.refill_from_array(2.0, 0.05, &a, Vector3::zeros(), kinematic));
    }

    #[test]
    fn the_array_moves_the_motion_to_the_head() {
        // Yaw rate ramping at α = 0.4 rad/s², head 1.5 m ahead: α × r along y, −ω² x along x
        // (the central difference of a ramp is exact).
        let (alpha, x, dt) = (0.4, 1.5, 0.05);
        let a: Vec<f64> = (0..ARRAY_ROWS)
            .flat_map(|i| {
                let w = 0.1 + alpha * dt * i as f64;
                [0.0, 0.0, 0.0, 0.0, 0.0, w, 0.0, 0.0]
            })
            .collect();
        let mut tab = Table::for_array();
        assert!(tab.refill_from_array(0.0, dt, &a, Vector3::new(x, 0.0, 0.0), kinematic));
        for (i, (_, m)) in tab.samples().enumerate() {
            let w = 0.1 + alpha * dt * i as f64;
            let want = Vector3::new(-w * w * x, alpha * x, -GRAVITY);
            assert!((m.specific_force - want).norm() < 1e-12, "{i}: {m:?}");
        }
    }
}
