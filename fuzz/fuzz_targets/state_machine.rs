//! The safe FMI instance (`src/fmi2/instance.rs`) driven by arbitrary call sequences.
//!
//! Oracles, after every call: no panic; a call that returned OK, Warning or Discard was
//! allowed in the state the instance was in (the table of `src/fmi2/state.rs`); a call that
//! returned Error left the instance in the error state (or fatal); the FMU states that a
//! Get or DeSerialize created are the ones the instance holds.
#![no_main]

use libfuzzer_sys::arbitrary::{self, Arbitrary};
use libfuzzer_sys::fuzz_target;
use motion_cueing::fmi2::instance::{Instance, Status};
use motion_cueing::fmi2::state::{Call, ModelState, allowed};
use motion_cueing::variables::{GUID, LOG_CATEGORIES, N_BOOLEAN, N_INTEGER, N_REAL};

#[derive(Arbitrary, Debug)]
enum Op {
    SetDebugLogging(bool, Vec<u8>),
    SetupExperiment(Option<f64>, f64, Option<f64>),
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal(Vec<u16>),
    GetInteger(Vec<u8>),
    GetBoolean(Vec<u8>),
    GetString(Vec<u32>),
    SetReal(Vec<(u16, f64)>),
    SetRealInRange(u16, u16),
    SetInteger(Vec<(u8, i32)>),
    SetBoolean(Vec<(u8, i32)>),
    SetString(Vec<u32>),
    GetFmuState(u8),
    SetFmuState(u8),
    FreeFmuState(u8),
    Serialize(u8, u16),
    Deserialize(u8, u16, u8, u8),
    DoStep(f64, f64),
    DoStepNow(u16),
    Status(i32),
    NotOffered(u8),
}

/// Keeps a step affordable: at most 1 s (10⁵ internal steps at the smallest solver.maxStep).
fn affordable(h: f64) -> f64 {
    if h.is_finite() && h > 1.0 && h < 1e12 {
        1.0
    } else {
        h
    }
}

fuzz_target!(|ops: Vec<Op>| {
    let mut inst = Instance::new("fuzz", true, GUID, false, Box::new(|_, _, _| {})).unwrap();
    let mut states: Vec<usize> = Vec::new();
    let mut blobs: Vec<Vec<u8>> = Vec::new();
    for op in ops.into_iter().take(64) {
        let before = inst.state();
        let (call, status) = match op {
            Op::SetDebugLogging(on, cats) => {
                let names: Vec<&str> = cats
                    .iter()
                    .map(|&i| LOG_CATEGORIES.get(i as usize).copied().unwrap_or("nope"))
                    .collect();
                (Call::SetDebugLogging, inst.set_debug_logging(on, &names))
            }
            Op::SetupExperiment(tol, start, stop) => (
                Call::SetupExperiment,
                inst.setup_experiment(tol, start, stop),
            ),
            Op::EnterInitializationMode => (
                Call::EnterInitializationMode,
                inst.enter_initialization_mode(),
            ),
            Op::ExitInitializationMode => (
                Call::ExitInitializationMode,
                inst.exit_initialization_mode(),
            ),
            Op::Terminate => (Call::Terminate, inst.terminate()),
            Op::Reset => (Call::Reset, inst.reset()),
            Op::GetReal(v) => {
                let vrs: Vec<u32> = v
                    .iter()
                    .map(|&x| u32::from(x) % (N_REAL as u32 + 2))
                    .collect();
                let mut out = vec![0.0; vrs.len()];
                (Call::Get, inst.get_real(&vrs, &mut out))
            }
            Op::GetInteger(v) => {
                let vrs: Vec<u32> = v
                    .iter()
                    .map(|&x| u32::from(x) % (N_INTEGER as u32 + 2))
                    .collect();
                let mut out = vec![0; vrs.len()];
                (Call::Get, inst.get_integer(&vrs, &mut out))
            }
            Op::GetBoolean(v) => {
                let vrs: Vec<u32> = v
                    .iter()
                    .map(|&x| u32::from(x) % (N_BOOLEAN as u32 + 2))
                    .collect();
                let mut out = vec![0; vrs.len()];
                (Call::Get, inst.get_boolean(&vrs, &mut out))
            }
            Op::GetString(vrs) => (Call::Get, inst.get_string(&vrs)),
            Op::SetReal(v) => {
                let (vrs, xs): (Vec<u32>, Vec<f64>) = v
                    .iter()
                    .map(|&(r, x)| (u32::from(r) % (N_REAL as u32 + 2), x))
                    .unzip();
                (Call::Set, inst.set_real(&vrs, &xs))
            }
            Op::SetRealInRange(r, frac) => {
                let var = &motion_cueing::variables::VARIABLES
                    [usize::from(r) % motion_cueing::variables::VARIABLES.len()];
                let (lo, hi) = (var.min.max(-1e3), var.max.min(1e3));
                let x = lo + (hi - lo) * f64::from(frac) / 65535.0;
                if var.slot() == motion_cueing::variables::Slot::Real {
                    (Call::Set, inst.set_real(&[var.vr], &[x]))
                } else {
                    (Call::Set, inst.set_integer(&[var.vr], &[x as i32]))
                }
            }
            Op::SetInteger(v) => {
                let (vrs, xs): (Vec<u32>, Vec<i32>) = v
                    .iter()
                    .map(|&(r, x)| (u32::from(r) % (N_INTEGER as u32 + 2), x))
                    .unzip();
                (Call::Set, inst.set_integer(&vrs, &xs))
            }
            Op::SetBoolean(v) => {
                let (vrs, xs): (Vec<u32>, Vec<i32>) = v
                    .iter()
                    .map(|&(r, x)| (u32::from(r) % (N_BOOLEAN as u32 + 2), x))
                    .unzip();
                (Call::Set, inst.set_boolean(&vrs, &xs))
            }
            Op::SetString(vrs) => (Call::Set, inst.set_string(&vrs)),
            Op::GetFmuState(i) => {
                let prev = if i % 3 == 0 { 0 } else { pick(&states, i) };
                match inst.get_fmu_state(prev) {
                    Ok(id) => {
                        if prev == 0 {
                            states.push(id);
                        } else {
                            assert_eq!(id, prev, "GetFMUstate reuses the state");
                        }
                        (Call::GetFmuState, Status::Ok)
                    }
                    Err(s) => (Call::GetFmuState, s),
                }
            }
            Op::SetFmuState(i) => (Call::SetFmuState, inst.set_fmu_state(pick(&states, i))),
            Op::FreeFmuState(i) => {
                let id = pick(&states, i);
                let s = inst.free_fmu_state(id);
                if s == Status::Ok {
                    states.retain(|&x| x != id);
                }
                (Call::SetFmuState, s)
            }
            Op::Serialize(i, extra) => {
                let id = pick(&states, i);
                match inst.serialized_fmu_state_size(id) {
                    Ok(n) => {
                        let mut buf =
                            vec![0u8; n + usize::from(extra % 3) - usize::from(extra % 5 == 0)];
                        let s = inst.serialize_fmu_state(id, &mut buf);
                        if s == Status::Ok {
                            buf.truncate(n);
                            blobs.push(buf);
                        }
                        (Call::SetFmuState, s)
                    }
                    Err(s) => (Call::SetFmuState, s),
                }
            }
            Op::Deserialize(i, at, flip, reuse) => {
                let mut b = if blobs.is_empty() {
                    Vec::new()
                } else {
                    blobs[usize::from(i) % blobs.len()].clone()
                };
                if !b.is_empty() && flip != 0 {
                    let k = usize::from(at) % b.len();
                    b[k] ^= flip;
                }
                let prev = if reuse % 2 == 0 {
                    0
                } else {
                    pick(&states, reuse)
                };
                match inst.deserialize_fmu_state(prev, &b) {
                    Ok(id) => {
                        assert!(flip == 0 || b.is_empty(), "a flipped byte was accepted");
                        if states.contains(&prev) {
                            assert_eq!(id, prev, "DeSerialize reuses a state of the instance");
                        } else {
                            states.push(id);
                        }
                        (Call::SetFmuState, Status::Ok)
                    }
                    Err(s) => (Call::SetFmuState, s),
                }
            }
            Op::DoStep(t, h) => (Call::DoStep, inst.do_step(t, affordable(h))),
            Op::DoStepNow(h) => {
                let t = inst.last_successful_time();
                (Call::DoStep, inst.do_step(t, f64::from(h) * 1e-5))
            }
            Op::Status(kind) => match inst.status_kind("fmi2GetStatus", kind) {
                Ok(_) => (Call::GetStatus, Status::Ok),
                Err(s) => (Call::GetStatus, s),
            },
            Op::NotOffered(i) => {
                let (call, name) = match i % 4 {
                    0 => (
                        Call::GetDirectionalDerivative,
                        "fmi2GetDirectionalDerivative",
                    ),
                    1 => (Call::SetRealInputDerivatives, "fmi2SetRealInputDerivatives"),
                    2 => (
                        Call::GetRealOutputDerivatives,
                        "fmi2GetRealOutputDerivatives",
                    ),
                    _ => (Call::CancelStep, "fmi2CancelStep"),
                };
                let s = inst.unsupported(call, name, "fuzzing");
                assert_eq!(s, Status::Error);
                (call, s)
            }
        };
        if status <= Status::Discard {
            assert!(
                allowed(call).contains(&before),
                "{call:?} succeeded in {before:?}"
            );
        }
        if status == Status::Error {
            assert_eq!(
                inst.state(),
                ModelState::Error,
                "{call:?} failed in {before:?}"
            );
        }
        assert_eq!(inst.fmu_states(), states.len());
    }
});

/// One of the states, or an invented handle (0 is NULL), never a live one by accident.
fn pick(states: &[usize], i: u8) -> usize {
    match (states.is_empty(), i % 4) {
        (false, 0..=2) => states[usize::from(i) % states.len()],
        _ => usize::from(i % 2) * 8, // 0 (NULL) or 8 (no Box lives there)
    }
}
