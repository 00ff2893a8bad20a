//! Property test of the platform envelope (issue 6): for every algorithm, with and without
//! the FD301 port, over random and adversarial input histories — steps of ±50 m/s² and
//! ±5 rad/s, chirps, white noise, long sustained inputs, random changes of the tunable
//! parameters between steps (limits reduced below the state included) — the commanded
//! motion never leaves the envelope in force and every output is finite.
//!
//! "The envelope in force" after a reduction of the limits is that of src/limits.rs
//! ("Limits changed during a run"): the acceleration limit holds at every step; a state
//! that the reduction left outside is brought back at the full rates within the minimum
//! time those rates allow (checked against a bound computed from the state at the change),
//! never moving further out than its stopping distance, and is inside from then on.
//!
//! The histories come from a seeded PRNG (xorshift64*), so a failure names its case and
//! reproduces. `ENVELOPE_CASES=n` runs n histories per configuration instead of the default.

#[path = "../src/test_support/rng.rs"]
mod rng;
use motion_cueing::fmi2::instance::Values;
use motion_cueing::motion::PlatformMotion;
use motion_cueing::pipeline::{Inputs, Outputs, Pipeline};
use motion_cueing::variables::enums::algorithm;
use motion_cueing::variables::{self as vars, Causality, Kind, Slot, Variability};
use nalgebra::Vector3;
use rng::Rng;

const AXES: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];
const FD301_AXES: [usize; 3] = [2, 3, 4];

/// The value of every item of the `algorithm` enumeration, from the generated list.
fn algorithms() -> impl Iterator<Item = i32> {
    algorithm::ALL.into_iter().map(|(_, value)| value)
}

fn set(v: &mut Values, name: &str, x: f64) {
    let var = vars::lookup(name).unwrap_or_else(|| panic!("{name} not declared"));
    match var.slot() {
        Slot::Real => v.real[var.vr as usize] = x,
        Slot::Integer => v.integer[var.vr as usize] = x as i32,
        Slot::Boolean => v.boolean[var.vr as usize] = x != 0.0,
        Slot::String | Slot::Array => panic!("{name} is not a number"),
    }
}

fn get(v: &Values, name: &str) -> f64 {
    v.real[vars::lookup(name).unwrap().vr as usize]
}

/// The limits in force, per axis: (position, velocity, acceleration).
fn limits(v: &Values, fd301: bool) -> [(f64, f64, f64); 6] {
    let mut out = [(0.0, 0.0, 0.0); 6];
    for (i, axis) in AXES.iter().enumerate() {
        let prefix = if fd301 { "fd301" } else { "platform" };
        if fd301 && !FD301_AXES.contains(&i) {
            continue; // locked
        }
        out[i] = (
            get(v, &format!("{prefix}.limit.{axis}")),
            get(v, &format!("{prefix}.limit.velocity.{axis}")),
            get(v, &format!("{prefix}.limit.acceleration.{axis}")),
        );
    }
    out
}

fn axis(m: &PlatformMotion, i: usize) -> (f64, f64, f64) {
    if i < 3 {
        (m.position[i], m.velocity[i], m.acceleration[i])
    } else {
        (
            m.attitude[i - 3],
            m.attitude_rate[i - 3],
            m.attitude_acceleration[i - 3],
        )
    }
}

fn feasible(p: f64, v: f64, (l, vm, am): (f64, f64, f64)) -> bool {
    let towards = if v * p >= 0.0 {
        l - p.abs()
    } else {
        l + p.abs()
    };
    p.abs() <= l && v.abs() <= vm && v * v <= 2.0 * am * towards.max(0.0) + 1e-9
}

fn all_finite(o: &Outputs) -> bool {
    let m = &o.platform;
    let vecs = [
        m.position,
        m.velocity,
        m.acceleration,
        m.attitude,
        m.attitude_rate,
        m.attitude_acceleration,
        o.vehicle.angular_velocity,
        o.vehicle.specific_force,
        o.vehicle.vor,
        o.vehicle.acceleration,
        o.vehicle.gravity,
        o.simulator.angular_velocity,
        o.simulator.specific_force,
        o.simulator.vor,
        o.simulator.acceleration,
        o.simulator.gravity,
    ];
    vecs.iter().all(|v| v.iter().all(|x| x.is_finite()))
        && [
            o.vehicle.tilt_roll,
            o.vehicle.tilt_pitch,
            o.simulator.tilt_roll,
            o.simulator.tilt_pitch,
            o.error_specific_force,
            o.error_angular_velocity,
            o.error_vor,
            o.fd301.heave,
            o.fd301.roll,
            o.fd301.pitch,
        ]
        .iter()
        .all(|x| x.is_finite())
}

/// The kinds of input history.
#[derive(Clone, Copy, Debug)]
enum History {
    /// Random steps of up to ±50 m/s² and ±5 rad/s on random inputs at random times.
    Steps,
    /// A sine sweep on every input, 0.05 Hz to 20 Hz.
    Chirp,
    /// Uniform white noise of ±50 m/s², ±5 rad/s, every step.
    Noise,
    /// The extremes held: ±50 m/s² and ±5 rad/s (and ±200, ±50 at times) for the whole run.
    Sustained,
}

const HISTORIES: [History; 4] = [
    History::Steps,
    History::Chirp,
    History::Noise,
    History::Sustained,
];

/// The tunable Real parameters, for random changes.
fn tunables() -> Vec<&'static vars::Variable> {
    vars::VARIABLES
        .iter()
        .filter(|v| {
            v.kind == Kind::Real
                && v.causality == Causality::Parameter
                && v.variability == Variability::Tunable
        })
        .collect()
}

/// A random change of the tunable parameters: the envelope (often reduced below the
/// state), and a few of the others scaled by up to ×3 either way.
fn change(v: &mut Values, rng: &mut Rng, tun: &[&'static vars::Variable]) {
    for prefix in ["platform", "fd301"] {
        for axis in AXES {
            if prefix == "fd301" && !["heave", "roll", "pitch"].contains(&axis) {
                continue;
            }
            if rng.next() < 0.5 {
                set(v, &format!("{prefix}.limit.{axis}"), rng.uniform(0.02, 2.0));
                set(
                    v,
                    &format!("{prefix}.limit.velocity.{axis}"),
                    rng.uniform(0.02, 2.0),
                );
                set(
                    v,
                    &format!("{prefix}.limit.acceleration.{axis}"),
                    rng.uniform(0.2, 20.0),
                );
            }
        }
    }
    if rng.next() < 0.3 {
        set(v, "platform.softZone", rng.uniform(0.01, 0.99));
        set(v, "platform.trackingBandwidth", rng.uniform(0.1, 20.0));
    }
    for _ in 0..3 {
        let var = tun[(rng.next() * tun.len() as f64) as usize % tun.len()];
        if var.name.contains(".limit") || var.name.starts_with("platform.") {
            continue;
        }
        let x = v.real[var.vr as usize];
        let y = if x == 0.0 {
            rng.uniform(0.0, 1.0)
        } else {
            x * 3f64.powf(rng.uniform(-1.0, 1.0))
        };
        v.real[var.vr as usize] = y.clamp(var.min, var.max);
    }
}

struct Case {
    algorithm: i32,
    fd301: bool,
    history: History,
    seed: u64,
    duration: f64,
}

/// Runs one case and checks the property at every communication point; returns the number
/// of recoveries (states left outside by a reduction) it saw.
fn run(case: &Case) -> usize {
    let name = format!(
        "algorithm {} fd301 {} {:?} seed {:#x}",
        case.algorithm, case.fd301, case.history, case.seed
    );
    let mut rng = Rng(case.seed);
    let mut values = Values::defaults();
    set(&mut values, "algorithm", f64::from(case.algorithm));
    set(
        &mut values,
        "fd301.enabled",
        f64::from(u8::from(case.fd301)),
    );
    // Coarser internal steps for some cases: faster, and the bounds do not depend on dt.
    let max_step = [1e-3, 2e-3, 5e-3][(rng.next() * 3.0) as usize % 3];
    set(&mut values, "solver.maxStep", max_step);
    if rng.next() < 0.5 {
        set(&mut values, "frame", 2.0);
    }
    let mut p = Pipeline::new(&values).unwrap_or_else(|e| panic!("{name}: {e}"));
    p.initialise(&Inputs::default());
    let tun = tunables();
    let mut lim = limits(&values, case.fd301);
    // Per axis: (end of a recovery window, excursion bound, speed bound).
    let mut recovery = [(f64::NEG_INFINITY, 0.0, 0.0); 6];
    let mut recoveries = 0;
    let mut u = Inputs::default();
    let mut t = 0.0;
    let (mut sweep_phase, sweep_rate) = (0.0, rng.uniform(0.5, 2.0));
    // Parameter changes per second: none, occasional or frequent.
    let change_rate = [0.0, 0.5, 3.0][(rng.next() * 3.0) as usize % 3];
    while t < case.duration {
        // The communication step: mostly one internal step, so every internal step's
        // acceleration is seen; sometimes several.
        let h = if rng.next() < 0.8 {
            max_step
        } else {
            max_step * (1.0 + (rng.next() * 20.0).floor())
        };
        match case.history {
            History::Steps => {
                if rng.next() < 0.01 {
                    let k = (rng.next() * 8.0) as usize % 8;
                    let amp = if rng.next() < 0.2 { 0.0 } else { rng.next() };
                    match k {
                        0..=2 => u.acceleration[k] = rng.sign() * 50.0 * amp,
                        3..=5 => u.angular_velocity[k - 3] = rng.sign() * 5.0 * amp,
                        6 => u.roll = rng.uniform(-1.0, 1.0),
                        _ => u.pitch = rng.uniform(-1.0, 1.0),
                    }
                }
            }
            History::Chirp => {
                // frequency rising exponentially from 0.05 Hz to 20 Hz over the run
                let f = 0.05 * 400f64.powf(t / case.duration) * sweep_rate;
                sweep_phase += 2.0 * std::f64::consts::PI * f * h;
                let s = sweep_phase.sin();
                let c = (1.3 * sweep_phase).cos();
                u.acceleration = Vector3::new(50.0 * s, -50.0 * c, 20.0 * s * c);
                u.angular_velocity = Vector3::new(5.0 * c, 5.0 * s, -5.0 * s);
            }
            History::Noise => {
                for k in 0..3 {
                    u.acceleration[k] = rng.uniform(-50.0, 50.0);
                    u.angular_velocity[k] = rng.uniform(-5.0, 5.0);
                }
            }
            History::Sustained => {
                if t == 0.0 {
                    let big = rng.next() < 0.3;
                    let (a, w) = if big { (200.0, 50.0) } else { (50.0, 5.0) };
                    for k in 0..3 {
                        u.acceleration[k] = rng.sign() * a;
                        u.angular_velocity[k] = rng.sign() * w;
                    }
                }
                if t > 0.8 * case.duration {
                    u = Inputs::default(); // released: the platform heads back
                }
            }
        }
        if rng.next() < change_rate * h {
            let before = p.outputs().platform;
            let saved = values.clone();
            change(&mut values, &mut rng, &tun);
            if p.retune(&values).is_err() {
                values = saved;
                p.retune(&values)
                    .unwrap_or_else(|e| panic!("{name}: restoring: {e}"));
            }
            lim = limits(&values, case.fd301);
            for (i, r) in recovery.iter_mut().enumerate() {
                let (pos, vel, _) = axis(&before, i);
                let (l, vm, am) = lim[i];
                if l == 0.0 {
                    continue;
                }
                if feasible(pos, vel, lim[i]) {
                    *r = (f64::NEG_INFINITY, 0.0, 0.0);
                } else {
                    recoveries += 1;
                    let stop = vel * vel / (2.0 * am);
                    let speed = vm.min((4.0 * am * l).sqrt() - am * max_step);
                    let window = (vel.abs() + vm) / am
                        + (pos.abs() + stop + l) / speed
                        + 10.0 * max_step
                        + h;
                    *r = (
                        t + window,
                        pos.abs() + stop + 1e-9,
                        vel.abs().max(vm) + 1e-12,
                    );
                }
            }
        }
        let o = p.step(&u, h);
        t += h;
        assert!(all_finite(&o), "{name} t={t}: a non-finite output {o:?}");
        for (i, r) in recovery.iter().enumerate() {
            let (pos, vel, acc) = axis(&o.platform, i);
            let (l, vm, am) = lim[i];
            if l == 0.0 {
                assert_eq!(
                    (pos, vel, acc),
                    (0.0, 0.0, 0.0),
                    "{name} t={t}: locked axis {i}"
                );
                continue;
            }
            assert!(
                acc.abs() <= am * (1.0 + 1e-9),
                "{name} t={t} axis {i}: a={acc} > {am}"
            );
            if t < r.0 {
                assert!(
                    pos.abs() <= r.1.max(l) && vel.abs() <= r.2,
                    "{name} t={t} axis {i}: recovering p={pos} v={vel} {r:?}"
                );
            } else {
                assert!(
                    pos.abs() <= l && vel.abs() <= vm * (1.0 + 1e-12),
                    "{name} t={t} axis {i}: p={pos} > {l} or v={vel} > {vm}"
                );
            }
        }
        if case.fd301 {
            let m = &o.platform;
            assert_eq!(
                (o.fd301.heave, o.fd301.roll, o.fd301.pitch),
                (m.position.z, m.attitude.x, m.attitude.y)
            );
            assert_eq!(o.fd301.saturated, o.limited);
        } else {
            assert_eq!(o.fd301, Default::default(), "{name}: fd301.* stay neutral");
        }
    }
    recoveries
}

fn cases_per_config() -> usize {
    std::env::var("ENVELOPE_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(8)
}

fn property(algorithm: i32) {
    let mut recoveries = 0;
    for fd301 in [false, true] {
        for n in 0..cases_per_config() {
            let history = HISTORIES[n % HISTORIES.len()];
            let seed = 0x9e37_79b9_7f4a_7c15
                ^ ((algorithm as u64) << 40)
                ^ ((n as u64) << 8)
                ^ u64::from(fd301);
            recoveries += run(&Case {
                algorithm,
                fd301,
                history,
                seed,
                // long sustained inputs; the others shorter
                duration: if matches!(history, History::Sustained) {
                    30.0
                } else {
                    8.0
                },
            });
        }
    }
    assert!(
        recoveries > 0,
        "the histories must reduce the limits below the state at least once"
    );
}

// The same property searched by proptest: any algorithm, with or without the FD301, any
// history kind and seed (short runs; proptest shrinks a failure to the simplest case).
proptest::proptest! {
    #![proptest_config(proptest::test_runner::Config { cases: 12, failure_persistence: None, ..Default::default() })]
    #[test]
    fn proptest_any_case_stays_inside_the_envelope(
        algorithm in 1i32..=5,
        fd301 in proptest::bool::ANY,
        history in 0usize..HISTORIES.len(),
        seed in proptest::num::u64::ANY,
    ) {
        run(&Case { algorithm, fd301, history: HISTORIES[history], seed, duration: 3.0 });
    }
}

#[test]
fn classical_never_leaves_the_envelope() {
    property(algorithm::CLASSICAL);
}

#[test]
fn adaptive_never_leaves_the_envelope() {
    property(algorithm::ADAPTIVE);
}

#[test]
fn optimal_never_leaves_the_envelope() {
    property(algorithm::OPTIMAL);
}

#[test]
fn cns_based_never_leaves_the_envelope() {
    property(algorithm::CNS_BASED);
}

#[test]
fn mpc_never_leaves_the_envelope() {
    property(algorithm::MPC);
}

/// When the input stops, the platform returns to neutral, inside its limits all the way:
/// ±50 m/s² held for 10 s with a ±5 rad/s doublet on every axis (the vehicle ends where it
/// started, as a real one does), then 60 s of no input.
#[test]
fn the_platform_returns_to_neutral_inside_its_limits_when_the_input_stops() {
    for fd301 in [false, true] {
        for algorithm in algorithms() {
            let mut values = Values::defaults();
            set(&mut values, "algorithm", f64::from(algorithm));
            set(&mut values, "fd301.enabled", f64::from(u8::from(fd301)));
            set(&mut values, "solver.maxStep", 2e-3);
            let lim = limits(&values, fd301);
            let mut p = Pipeline::new(&values).unwrap();
            p.initialise(&Inputs::default());
            let mut u = Inputs {
                acceleration: Vector3::new(50.0, -50.0, 50.0),
                ..Default::default()
            };
            let mut worst = [0.0f64; 6];
            for k in 0..35_000 {
                let t = k as f64 * 2e-3;
                let s = if t < 1.0 {
                    1.0
                } else if t < 2.0 {
                    -1.0
                } else {
                    0.0
                };
                u.angular_velocity = Vector3::new(5.0, -5.0, 5.0) * s;
                if t >= 10.0 {
                    u = Inputs::default();
                }
                let o = p.step(&u, 2e-3);
                for (i, w) in worst.iter_mut().enumerate() {
                    let (pos, vel, acc) = axis(&o.platform, i);
                    let (l, vm, am) = lim[i];
                    assert!(
                        pos.abs() <= l
                            && vel.abs() <= vm * (1.0 + 1e-12)
                            && acc.abs() <= am * (1.0 + 1e-9),
                        "algorithm {algorithm} fd301 {fd301} t={t} axis {i}"
                    );
                    if t >= 69.0 {
                        *w = w.max(pos.abs() / l.max(1e-300));
                    }
                }
            }
            let largest = worst.iter().fold(0.0f64, |a, b| a.max(*b));
            println!(
                "algorithm {algorithm} fd301 {fd301}: last second at most {largest:.4} of a limit"
            );
            // the last second, as a fraction of each limit (2 %: the optimal washout's yaw,
            // re-based on a platform held at its limits, decays with its canal model's
            // time constants, 0.45° after 60 s)
            assert!(
                worst.iter().all(|w| *w < 0.02),
                "algorithm {algorithm} fd301 {fd301}: {worst:?}"
            );
        }
    }
}

// ---- Bad input never reaches the platform (through the FMI instance) -------------------

use motion_cueing::fmi2::instance::{Instance, LogFn, Status};
use std::cell::RefCell;
use std::rc::Rc;

fn instance(algorithm: i32, fd301: bool) -> (Instance, Rc<RefCell<Vec<String>>>) {
    let log = Rc::new(RefCell::new(Vec::new()));
    let l2 = log.clone();
    let f: LogFn = Box::new(move |s, c, m| l2.borrow_mut().push(format!("{s:?} {c} {m}")));
    let mut i = Instance::new("envelope", true, vars::GUID, false, f).unwrap();
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    let alg = vars::lookup("algorithm").unwrap().vr;
    assert_eq!(i.set_integer(&[alg], &[algorithm]), Status::Ok);
    let en = vars::lookup("fd301.enabled").unwrap().vr;
    assert_eq!(i.set_boolean(&[en], &[i32::from(fd301)]), Status::Ok);
    (i, log)
}

fn reals(causality: Causality) -> Vec<&'static vars::Variable> {
    vars::VARIABLES
        .iter()
        .filter(|v| v.kind == Kind::Real && v.causality == causality && v.dimensions.is_empty())
        .collect()
}

#[test]
fn every_input_has_finite_physical_bounds_and_refuses_what_lies_beyond() {
    let inputs = reals(Causality::Input);
    // 8 head-motion inputs (00-interface.xml) and 14 alternatives of a vehicle model
    // (05-vehicle.xml).
    assert_eq!(inputs.len(), 8 + 14);
    let (mut i, log) = instance(4, false);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    for v in &inputs {
        assert!(v.min.is_finite() && v.max.is_finite(), "{}", v.name);
        let good = 0.5 * v.max;
        assert_eq!(i.set_real(&[v.vr], &[good]), Status::Ok, "{}", v.name);
        for bad in [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            v.max * 1.01,
            v.min * 1.01,
        ] {
            log.borrow_mut().clear();
            assert_eq!(
                i.set_real(&[v.vr], &[bad]),
                Status::Warning,
                "{} = {bad}",
                v.name
            );
            let msg = log.borrow().join("\n");
            assert!(msg.contains(v.name) && msg.contains("Warning"), "{msg}");
            let mut out = [0.0];
            assert_eq!(i.get_real(&[v.vr], &mut out), Status::Ok);
            assert_eq!(out[0], good, "{}: the last good value is kept", v.name);
        }
        assert_eq!(i.set_real(&[v.vr], &[0.0]), Status::Ok);
    }
    // a refused input does not stop the simulation
    assert_eq!(i.do_step(0.0, 1e-3), Status::Ok);
}

#[test]
fn every_real_parameter_refuses_non_finite_values_by_name() {
    let params = reals(Causality::Parameter);
    assert!(params.len() > 100, "{}", params.len());
    let (mut i, log) = instance(4, false);
    for v in &params {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            log.borrow_mut().clear();
            assert_eq!(
                i.set_real(&[v.vr], &[bad]),
                Status::Error,
                "{} = {bad}",
                v.name
            );
            assert!(log.borrow().join("\n").contains(v.name), "{}", v.name);
            // fmi2Error puts the instance in the error state; fmi2Reset recovers
            assert_eq!(i.reset(), Status::Ok);
            assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
            assert_eq!(i.enter_initialization_mode(), Status::Ok);
        }
    }
    // and a tunable one during the run, as well as one beyond its declared range
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    let lim = vars::lookup("fd301.limit.heave").unwrap();
    assert_eq!(i.set_real(&[lim.vr], &[f64::NAN]), Status::Error);
    assert!(log.borrow().last().unwrap().contains("fd301.limit.heave"));
    assert_eq!(i.reset(), Status::Ok);
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.set_real(&[lim.vr], &[lim.max * 2.0]), Status::Error);
}

/// NaN, ±Inf and absurd values thrown at every input during a violent run, for every
/// algorithm with and without the FD301: each is refused, and every output stays finite
/// and inside the envelope.
#[test]
fn refused_inputs_leave_every_output_finite_for_every_algorithm() {
    let outputs: Vec<u32> = reals(Causality::Output).iter().map(|v| v.vr).collect();
    let inputs = reals(Causality::Input);
    let mut rng = Rng(0x0bad_1dea);
    for fd301 in [false, true] {
        for algorithm in algorithms() {
            let (mut i, log) = instance(algorithm, fd301);
            assert_eq!(i.exit_initialization_mode(), Status::Ok);
            let mut values = Values::defaults();
            set(&mut values, "fd301.enabled", f64::from(u8::from(fd301)));
            let lim = limits(&values, fd301);
            let mut out = vec![0.0; outputs.len()];
            let mut t = 0.0;
            let mut refused = 0;
            for k in 0..2000 {
                let v = inputs[k % inputs.len()];
                let x = match k % 5 {
                    0 => f64::NAN,
                    1 => f64::INFINITY,
                    2 => -1e300,
                    _ => rng.uniform(0.9 * v.min, 0.9 * v.max),
                };
                let s = i.set_real(&[v.vr], &[x]);
                if k % 5 < 3 {
                    assert_eq!(s, Status::Warning);
                    refused += 1;
                } else {
                    assert_eq!(s, Status::Ok);
                }
                assert_eq!(i.do_step(t, 5e-3), Status::Ok, "{:?}", log.borrow().last());
                t += 5e-3;
                assert_eq!(i.get_real(&outputs, &mut out), Status::Ok);
                assert!(
                    out.iter().all(|x| x.is_finite()),
                    "algorithm {algorithm} fd301 {fd301} step {k}"
                );
                for (n, (l, vm, _)) in AXES.iter().zip(lim) {
                    let mut pv = [0.0; 2];
                    let vrs = [
                        vars::lookup(&format!("platform.{n}")).unwrap().vr,
                        vars::lookup(&format!("platform.velocity.{n}")).unwrap().vr,
                    ];
                    assert_eq!(i.get_real(&vrs, &mut pv), Status::Ok);
                    assert!(pv[0].abs() <= l && pv[1].abs() <= vm * (1.0 + 1e-12), "{n}");
                }
            }
            assert_eq!(refused, 1200);
        }
    }
}

/// With the FD301, `perception.simulator.*` is the CNS observer run on the motion of the FD301
/// command at the driver's head — not on the 6-DOF demand: an observer fed here with the
/// published motion gives the same perception, step by step, on the paper's experiment
/// (rampStepRamp2, every algorithm).
#[test]
fn the_simulator_perception_is_that_of_the_fd301_motion() {
    use motion_cueing::perception::observer::Observer;
    use motion_cueing::perception::simulator::{head_motion, head_offset};
    for algorithm in algorithms() {
        let mut values = Values::defaults();
        set(&mut values, "algorithm", f64::from(algorithm));
        set(&mut values, "fd301.enabled", 1.0);
        // The pipeline hands out its outputs in the user's frame; the observer here runs in
        // the internal (aerospace) axes, so the user's frame is aerospace.
        set(&mut values, "frame", 2.0);
        let mut p = Pipeline::new(&values).unwrap();
        p.initialise(&Inputs::default());
        let mut observer = Observer::new(&values).unwrap();
        let r = head_offset(&values).unwrap();
        observer.reset_to(&head_motion(&PlatformMotion::default(), r));
        let (mut moved, mut worst) = (0.0f64, 0.0f64);
        for k in 1..=10_000 {
            let t = k as f64 * 1e-3;
            // rampStepRamp2, iso8855 forward
            let ax = (2.0 * (t - 1.0))
                .clamp(0.0, 2.0)
                .min((2.0 * (7.0 - t)).max(0.0));
            let u = Inputs {
                acceleration: Vector3::new(ax, 0.0, 0.0),
                ..Default::default()
            };
            let o = p.step(&u, 1e-3);
            observer.advance(&head_motion(&o.platform, r), 1e-3);
            let mine = observer.perception();
            worst = worst
                .max((mine.specific_force - o.simulator.specific_force).norm())
                .max((mine.vor - o.simulator.vor).norm());
            moved = moved.max(o.platform.attitude.y.abs());
            assert_eq!(o.platform.position.x, 0.0);
        }
        assert!(moved > 0.05, "algorithm {algorithm}: the FD301 pitches");
        assert!(worst < 1e-12, "algorithm {algorithm}: {worst}");
    }
}
