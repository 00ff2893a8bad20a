//! The FMI 3.0 common and co-simulation functions (fmi3Functions.h), hand-written: with
//! `fmi2/ffi.rs` and the helpers both share (`src/ffi.rs`) the only `unsafe` code of the crate.
//!
//! The rules of `fmi2/ffi.rs` hold here too: every body runs under `catch_unwind` (a panic
//! is logged and becomes `fmi3Fatal`, NULL from an instantiation, nothing for
//! `fmi3FreeInstance`); a NULL instance gives `fmi3Error` (`fmi3FreeInstance(NULL)` is a
//! no-op); a NULL array with a count of 0 is fine, with a count > 0 `fmi3Error`; slices are
//! built only from checked, non-NULL pointers; `fmi3Boolean` arrives as a byte and is read
//! as `!= 0` (never as a Rust `bool`); the instance is a `Box<Handle>` with a magic number.
//! The logger is `fmi3LogMessageCallback` (not variadic): the message is passed as data.
//!
//! The state machine is the core's table (`instance::state`, whose states map one to one:
//! StepComplete is Step Mode), plus Configuration Mode kept here.
//!
//! This file holds the handle and the boundary every function runs under; the functions are
//! in one file per section: [`lifecycle`], [`values`] (with [`other_types`], the types this
//! FMU has no variables of), [`dependencies`], [`state`] (FMU states), [`not_offered`] and
//! [`stepping`].
#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::names::{Fmi3Type, fmi3_message, variable};
use crate::ffi::{self, InstanceHandle, bytes, error, null_error, slice, slice_mut, string};
use crate::instance::state::{Call, ModelState};
use crate::instance::{Instance, LogFn, Status};
use crate::variables::FMI3_TIME_VR;
use std::cell::Cell;
use std::ffi::{CString, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::rc::Rc;

type Fmi3Instance = *mut c_void;
type ValueReference = u32;
type Fmi3Status = c_int;
/// `fmi3Boolean` (C99 `bool`): one byte, read as `!= 0`.
type Fmi3Boolean = u8;

/// `fmi3LogMessageCallback`.
type LogMessage = unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char);

const MAGIC: u64 = 0x4d43_4649_4d49_3330; // "MCFIMI30"

struct Handle {
    magic: u64,
    inst: Instance,
    /// The FMI 3.0 function being called: the log callback names it in the core's messages.
    current: Rc<Cell<&'static str>>,
    /// In Configuration Mode (from Instantiated) or Reconfiguration Mode (from Step Mode).
    configuration: bool,
}

/// The functions allowed in (Re)Configuration Mode (FMI 3.0 §3.2/§4.2): setting and
/// getting parameters, leaving the mode, logging and freeing.
const IN_CONFIGURATION: &[&str] = &[
    "fmi3ExitConfigurationMode",
    "fmi3SetDebugLogging",
    "fmi3GetFloat64",
    "fmi3GetInt32",
    "fmi3GetInt64",
    "fmi3GetBoolean",
    "fmi3SetFloat64",
    "fmi3SetInt32",
    "fmi3SetInt64",
    "fmi3SetBoolean",
    "fmi3GetString",
    "fmi3SetString",
    "fmi3Reset",
];

impl InstanceHandle for Handle {
    const MAGIC: u64 = MAGIC;
    fn magic(&self) -> u64 {
        self.magic
    }
    fn instance(&mut self) -> &mut Instance {
        &mut self.inst
    }
}

unsafe fn handle<'a>(c: Fmi3Instance) -> Option<&'a mut Handle> {
    unsafe { ffi::handle(c) }
}

/// Runs `body` on the handle behind `c` under the panic boundary.
unsafe fn with(
    c: Fmi3Instance,
    fname: &'static str,
    body: impl FnOnce(&mut Handle) -> Status,
) -> Fmi3Status {
    unsafe {
        ffi::with(c, fname, |h: &mut Handle| {
            h.current.set(fname);
            if h.inst.logs_calls() {
                h.inst.log(Status::Ok, "logFmiCalls", &format!("{fname}()"));
            }
            if h.configuration && !IN_CONFIGURATION.contains(&fname) {
                return error(
                    &mut h.inst,
                    fname,
                    "Illegal call sequence (the instance is in Configuration Mode)",
                );
            }
            #[cfg(test)]
            tests::maybe_panic(&h.inst);
            body(h)
        })
    }
}

mod dependencies;
mod lifecycle;
mod not_offered;
mod other_types;
mod state;
mod stepping;
mod values;

#[cfg(test)]
pub(crate) mod tests {
    use super::dependencies::*;
    use super::lifecycle::*;
    use super::stepping::*;
    use super::values::*;
    use super::*;
    use crate::variables::{self as vars, GUID, VARIABLES};
    use std::ffi::CStr;
    use std::sync::Mutex;

    pub const PANIC: &str = "fmi3-panic-please";

    pub fn maybe_panic(inst: &Instance) {
        if inst.name() == PANIC {
            panic!("injected panic");
        }
    }

    static LOG: Mutex<Vec<(i32, String, String)>> = Mutex::new(Vec::new());

    unsafe extern "C" fn logger(
        _: *mut c_void,
        status: c_int,
        cat: *const c_char,
        msg: *const c_char,
    ) {
        let s = |p| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
        LOG.lock().unwrap().push((status, s(cat), s(msg)));
    }

    fn instantiate(name: &CStr, token: &str) -> Fmi3Instance {
        let token = CString::new(token).unwrap();
        unsafe {
            fmi3_instantiate_co_simulation(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                0,
                1,
                0,
                0,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                Some(logger),
                std::ptr::null(),
            )
        }
    }

    fn vr3(name: &str) -> u32 {
        VARIABLES.iter().position(|v| v.name == name).unwrap() as u32
    }

    fn messages(of: &str) -> Vec<String> {
        LOG.lock()
            .unwrap()
            .iter()
            .filter(|(_, _, m)| m.contains(of))
            .map(|(_, _, m)| m.clone())
            .collect()
    }

    #[test]
    fn a_session_sets_gets_steps_and_names_fmi3_functions_in_messages() {
        let c = instantiate(c"fmi3-session", GUID);
        assert!(!c.is_null());
        unsafe {
            assert_eq!(fmi3_enter_initialization_mode(c, 0, 0.0, 0.0, 1, 1.0), 0);
            assert_eq!(fmi3_exit_initialization_mode(c), 0);
            let ax = vr3(vars::names::VEHICLE_ACCELERATION_X);
            assert_eq!(fmi3_set_float64(c, &ax, 1, &2.0, 1), 0);
            let (mut e, mut term, mut early, mut last) = (1u8, 1u8, 1u8, -1.0);
            assert_eq!(
                fmi3_do_step(c, 0.0, 0.01, 1, &mut e, &mut term, &mut early, &mut last),
                0
            );
            assert_eq!((e, term, early, last), (0, 0, 0, 0.01));
            // The independent variable reads the time; it cannot be set.
            let mut t = [0.0; 2];
            assert_eq!(
                fmi3_get_float64(c, [FMI3_TIME_VR, ax].as_ptr(), 2, t.as_mut_ptr(), 2),
                0
            );
            assert_eq!(t, [0.01, 2.0]);
            assert_eq!(fmi3_set_float64(c, &FMI3_TIME_VR, 1, &1.0, 1), 3);
            assert_eq!(fmi3_reset(c), 0);
            assert_eq!(fmi3_enter_initialization_mode(c, 0, 0.0, 0.0, 1, 1.0), 0);
            assert_eq!(fmi3_exit_initialization_mode(c), 0);
            let mut alg = 0i64;
            let a = vr3(vars::names::ALGORITHM);
            assert_eq!(fmi3_get_int64(c, &a, 1, &mut alg, 1), 0);
            assert_eq!(alg, i64::from(vars::enums::algorithm::CLASSICAL)); // the declared default
            // An Enumeration through Int32 is refused, naming the variable and the type.
            let mut wrong = 0i32;
            assert_eq!(fmi3_get_int32(c, &a, 1, &mut wrong, 1), 3);
            let m = messages("value reference");
            assert!(
                m.iter()
                    .any(|m| m.starts_with("fmi3GetInt32: value reference")
                        && m.contains("algorithm")),
                "{m:?}"
            );
            // nValues must equal the number of value references.
            let mut two = [0.0; 2];
            assert_eq!(fmi3_get_float64(c, &ax, 1, two.as_mut_ptr(), 2), 3);
            fmi3_free_instance(c);
        }
    }

    #[test]
    fn the_preview_array_counts_every_element_and_strings_round_trip() {
        let c = instantiate(c"fmi3-array", GUID);
        unsafe {
            let a = vr3(vars::names::MPC_PREVIEW_VEHICLE);
            let ax = vr3(vars::names::VEHICLE_ACCELERATION_X);
            let n = vars::N_ARRAY_ELEMENTS;
            let x: Vec<f64> = (0..n).map(|k| k as f64 - 100.0).collect();
            // nValues = the 408 elements of the array and 1 for the scalar, in order.
            let mut v = vec![3.0];
            v.extend(&x);
            assert_eq!(
                fmi3_set_float64(c, [ax, a].as_ptr(), 2, v.as_ptr(), n + 1),
                0
            );
            assert_eq!(
                fmi3_set_float64(c, &a, 1, x.as_ptr(), n - 1),
                3,
                "one short"
            );
            let m = messages("nValues");
            assert!(
                m.iter().any(|m| m.contains("nValues = 407 but the 1 value references have 408 values")),
                "{m:?}"
            );
            fmi3_reset(c);
            assert_eq!(
                fmi3_set_float64(c, [ax, a].as_ptr(), 2, v.as_ptr(), n + 1),
                0
            );
            assert_eq!(fmi3_enter_initialization_mode(c, 0, 0.0, 0.0, 0, 0.0), 0);
            let mut out = vec![0.0; n + 2];
            assert_eq!(
                fmi3_get_float64(
                    c,
                    [a, FMI3_TIME_VR, ax].as_ptr(),
                    3,
                    out.as_mut_ptr(),
                    n + 2
                ),
                0
            );
            assert_eq!(&out[..n], &x[..]);
            assert_eq!((out[n], out[n + 1]), (0.0, 3.0));
            // The String parameter through fmi3GetString / fmi3SetString.
            let s = vr3(vars::names::MPC_PREVIEW_FILE);
            let text = c"/tmp/x.csv";
            assert_eq!(fmi3_set_string(c, &s, 1, &text.as_ptr(), 1), 0);
            let mut p: *const c_char = std::ptr::null();
            assert_eq!(fmi3_get_string(c, &s, 1, &mut p, 1), 0);
            assert_eq!(CStr::from_ptr(p), text);
            let null: *const c_char = std::ptr::null();
            assert_eq!(fmi3_set_string(c, &s, 1, &null, 1), 3);
            assert!(
                messages("mpc.preview.file refused: the value is NULL")
                    .iter()
                    .any(|m| m.starts_with("fmi3SetString:")),
            );
            fmi3_free_instance(c);
        }
    }

    #[test]
    fn a_non_finite_input_is_refused_with_a_warning_naming_the_fmi3_function() {
        let c = instantiate(c"fmi3-nan", GUID);
        unsafe {
            let ax = vr3(vars::names::VEHICLE_ACCELERATION_X);
            // An input keeps its last good value: fmi3Warning.
            assert_eq!(fmi3_set_float64(c, &ax, 1, &f64::NAN, 1), 1);
            fmi3_free_instance(c);
        }
        let m = messages("vehicle.acceleration.x");
        assert!(m.iter().any(|m| m.starts_with("fmi3SetFloat64:")), "{m:?}");
        assert!(m.iter().all(|m| !m.contains("fmi2")), "{m:?}");
    }

    #[test]
    fn wrong_token_null_arguments_and_panics_are_contained() {
        assert!(instantiate(c"fmi3-token", "{not-the-token}").is_null());
        assert!(
            messages("Wrong GUID")
                .iter()
                .any(|m| m.starts_with("fmi3InstantiateCoSimulation:"))
        );
        unsafe {
            assert_eq!(fmi3_terminate(std::ptr::null_mut()), 3);
            fmi3_free_instance(std::ptr::null_mut());
            let c = instantiate(c"fmi3-null", GUID);
            assert_eq!(
                fmi3_get_float64(c, std::ptr::null(), 1, std::ptr::null_mut(), 1),
                3
            );
            assert_eq!(
                fmi3_do_step(
                    c,
                    0.0,
                    0.1,
                    0,
                    std::ptr::null_mut(),
                    std::ptr::null_mut(),
                    std::ptr::null_mut(),
                    std::ptr::null_mut()
                ),
                3
            );
            fmi3_free_instance(c);
            assert!(instantiate(c"fmi3-panic-please", GUID).is_null());
        }
    }

    #[test]
    fn configuration_mode_allows_parameters_only() {
        let c = instantiate(c"fmi3-config", GUID);
        unsafe {
            assert_eq!(fmi3_enter_configuration_mode(c), 0);
            let t = vr3(vars::names::TILT_RATE_LIMIT);
            assert_eq!(fmi3_set_float64(c, &t, 1, &0.1, 1), 0);
            assert_eq!(fmi3_enter_initialization_mode(c, 0, 0.0, 0.0, 0, 0.0), 3);
            fmi3_free_instance(c);
            let c = instantiate(c"fmi3-config2", GUID);
            assert_eq!(fmi3_enter_configuration_mode(c), 0);
            assert_eq!(fmi3_exit_configuration_mode(c), 0);
            assert_eq!(fmi3_enter_initialization_mode(c, 0, 0.0, 0.0, 0, 0.0), 0);
            fmi3_free_instance(c);
        }
    }

    #[test]
    fn outputs_have_no_dependencies() {
        let c = instantiate(c"fmi3-deps", GUID);
        unsafe {
            let out = VARIABLES
                .iter()
                .position(|v| v.causality == vars::Causality::Output)
                .unwrap() as u32;
            let mut n = 7usize;
            assert_eq!(fmi3_get_number_of_variable_dependencies(c, out, &mut n), 0);
            assert_eq!(n, 0);
            let input = vr3(vars::names::VEHICLE_ACCELERATION_X);
            assert_eq!(
                fmi3_get_number_of_variable_dependencies(c, input, &mut n),
                3
            );
            fmi3_free_instance(c);
        }
    }
}
