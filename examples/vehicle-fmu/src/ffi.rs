//! The FMI 2.0 co-simulation C functions of the example vehicle: thin shims over
//! [`Vehicle`], the only `unsafe` code of this crate. The rules of MotionCueing's own boundary
//! (src/fmi2/ffi.rs) in short: no panic crosses it (`catch_unwind`, a panic is `fmi2Fatal`),
//! a NULL component is `fmi2Error`, NULL arrays are accepted only when `nvr == 0`, the logger
//! is called with the format `"%s"`. The functions an example does not need (FMU states,
//! derivatives, asynchronous steps, Boolean and String variables) log why and return
//! `fmi2Error`.
#![allow(clippy::missing_safety_doc)]

use crate::{GUID, REALS, Vehicle};
use std::ffi::{CStr, CString, c_char, c_int, c_uint, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

type Component = *mut c_void;
const OK: c_int = 0;
const ERROR: c_int = 3;
const FATAL: c_int = 4;

type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

#[repr(C)]
#[derive(Clone, Copy)]
pub struct CallbackFunctions {
    logger: Option<Logger>,
    allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    component_environment: *mut c_void,
}

struct Handle {
    name: CString,
    callbacks: CallbackFunctions,
    vehicle: Vehicle,
}

impl Handle {
    fn log_error(&self, msg: &str) {
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let msg = CString::new(msg.replace('\0', " ")).unwrap_or_default();
        // SAFETY: the importer's logger, called as fmi2CallbackLogger with the format "%s".
        unsafe {
            logger(
                self.callbacks.component_environment,
                self.name.as_ptr(),
                ERROR,
                c"logStatusError".as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            );
        }
    }

    fn status(&self, r: Result<(), String>) -> c_int {
        match r {
            Ok(()) => OK,
            Err(e) => {
                self.log_error(&e);
                ERROR
            }
        }
    }
}

/// Runs `f` on the instance behind `c`, a panic becoming `fmi2Fatal`.
unsafe fn with(c: Component, f: impl FnOnce(&mut Handle) -> c_int) -> c_int {
    if c.is_null() {
        return ERROR;
    }
    // SAFETY: a non-NULL component comes from fmi2Instantiate and lives until fmi2FreeInstance.
    let h = unsafe { &mut *(c as *mut Handle) };
    catch_unwind(AssertUnwindSafe(|| f(h))).unwrap_or(FATAL)
}

unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the importer passes an array of n elements.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the importer passes an array of n elements.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

#[unsafe(export_name = "fmi2GetTypesPlatform")]
pub extern "C" fn fmi2_get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(export_name = "fmi2GetVersion")]
pub extern "C" fn fmi2_get_version() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(export_name = "fmi2Instantiate")]
pub unsafe extern "C" fn fmi2_instantiate(
    name: *const c_char,
    fmu_type: c_int,
    guid: *const c_char,
    _resources: *const c_char,
    functions: *const CallbackFunctions,
    _visible: c_int,
    _logging_on: c_int,
) -> Component {
    if name.is_null() || guid.is_null() || functions.is_null() {
        return std::ptr::null_mut();
    }
    catch_unwind(|| {
        // SAFETY: checked non-NULL; C strings and the callbacks struct of the importer.
        let (name, guid, callbacks) =
            unsafe { (CStr::from_ptr(name), CStr::from_ptr(guid), *functions) };
        let h = Handle {
            name: name.to_owned(),
            callbacks,
            vehicle: Vehicle::new(),
        };
        if fmu_type != 1 || guid.to_bytes() != GUID.as_bytes() {
            h.log_error("fmi2Instantiate: co-simulation only, and the GUID must be this build's");
            return std::ptr::null_mut();
        }
        Box::into_raw(Box::new(h)) as Component
    })
    .unwrap_or(std::ptr::null_mut())
}

#[unsafe(export_name = "fmi2FreeInstance")]
pub unsafe extern "C" fn fmi2_free_instance(c: Component) {
    if !c.is_null() {
        // SAFETY: the Box of fmi2Instantiate, freed once.
        drop(unsafe { Box::from_raw(c as *mut Handle) });
    }
}

#[unsafe(export_name = "fmi2SetDebugLogging")]
pub unsafe extern "C" fn fmi2_set_debug_logging(
    c: Component,
    _on: c_int,
    _n: usize,
    _categories: *const *const c_char,
) -> c_int {
    unsafe { with(c, |_| OK) }
}

#[unsafe(export_name = "fmi2SetupExperiment")]
pub unsafe extern "C" fn fmi2_setup_experiment(
    c: Component,
    _tol_defined: c_int,
    _tol: f64,
    start: f64,
    _stop_defined: c_int,
    _stop: f64,
) -> c_int {
    unsafe {
        with(c, |h| {
            h.vehicle.time = start;
            OK
        })
    }
}

#[unsafe(export_name = "fmi2EnterInitializationMode")]
pub unsafe extern "C" fn fmi2_enter_initialization_mode(c: Component) -> c_int {
    unsafe { with(c, |_| OK) }
}

#[unsafe(export_name = "fmi2ExitInitializationMode")]
pub unsafe extern "C" fn fmi2_exit_initialization_mode(c: Component) -> c_int {
    unsafe {
        with(c, |h| {
            let r = h.vehicle.initialise();
            h.status(r.map_err(|e| format!("fmi2ExitInitializationMode: {e}")))
        })
    }
}

#[unsafe(export_name = "fmi2Terminate")]
pub unsafe extern "C" fn fmi2_terminate(c: Component) -> c_int {
    unsafe { with(c, |_| OK) }
}

#[unsafe(export_name = "fmi2Reset")]
pub unsafe extern "C" fn fmi2_reset(c: Component) -> c_int {
    unsafe {
        with(c, |h| {
            h.vehicle = Vehicle::new();
            OK
        })
    }
}

#[unsafe(export_name = "fmi2GetReal")]
pub unsafe extern "C" fn fmi2_get_real(
    c: Component,
    vr: *const c_uint,
    n: usize,
    value: *mut f64,
) -> c_int {
    unsafe {
        with(c, |h| {
            let (Some(vr), Some(out)) = (slice(vr, n), slice_mut(value, n)) else {
                return h.status(Err("fmi2GetReal: NULL array".into()));
            };
            for (r, o) in vr.iter().zip(out) {
                match h.vehicle.reals.get(*r as usize) {
                    Some(x) => *o = *x,
                    None => return h.status(Err(format!("fmi2GetReal: unknown vr {r}"))),
                }
            }
            OK
        })
    }
}

#[unsafe(export_name = "fmi2SetReal")]
pub unsafe extern "C" fn fmi2_set_real(
    c: Component,
    vr: *const c_uint,
    n: usize,
    value: *const f64,
) -> c_int {
    unsafe {
        with(c, |h| {
            let (Some(vr), Some(vals)) = (slice(vr, n), slice(value, n)) else {
                return h.status(Err("fmi2SetReal: NULL array".into()));
            };
            for (r, x) in vr.iter().zip(vals) {
                match REALS.get(*r as usize) {
                    Some(v) if v.causality == crate::Causality::Parameter => {
                        h.vehicle.reals[*r as usize] = *x
                    }
                    _ => {
                        return h.status(Err(format!(
                            "fmi2SetReal: vr {r} is not a parameter of this FMU"
                        )));
                    }
                }
            }
            OK
        })
    }
}

#[unsafe(export_name = "fmi2GetInteger")]
pub unsafe extern "C" fn fmi2_get_integer(
    c: Component,
    vr: *const c_uint,
    n: usize,
    value: *mut c_int,
) -> c_int {
    unsafe {
        with(c, |h| {
            let (Some(vr), Some(out)) = (slice(vr, n), slice_mut(value, n)) else {
                return h.status(Err("fmi2GetInteger: NULL array".into()));
            };
            for (r, o) in vr.iter().zip(out) {
                if *r != 0 {
                    return h.status(Err(format!("fmi2GetInteger: unknown vr {r}")));
                }
                *o = h.vehicle.manoeuvre;
            }
            OK
        })
    }
}

#[unsafe(export_name = "fmi2SetInteger")]
pub unsafe extern "C" fn fmi2_set_integer(
    c: Component,
    vr: *const c_uint,
    n: usize,
    value: *const c_int,
) -> c_int {
    unsafe {
        with(c, |h| {
            let (Some(vr), Some(vals)) = (slice(vr, n), slice(value, n)) else {
                return h.status(Err("fmi2SetInteger: NULL array".into()));
            };
            for (r, x) in vr.iter().zip(vals) {
                if *r != 0 {
                    return h.status(Err(format!("fmi2SetInteger: unknown vr {r}")));
                }
                h.vehicle.manoeuvre = *x;
            }
            OK
        })
    }
}

#[unsafe(export_name = "fmi2DoStep")]
pub unsafe extern "C" fn fmi2_do_step(
    c: Component,
    _t: f64,
    step: f64,
    _no_set_prior: c_int,
) -> c_int {
    unsafe {
        with(c, |h| {
            let r = h.vehicle.do_step(step);
            h.status(r.map_err(|e| format!("fmi2DoStep: {e}")))
        })
    }
}

/// The functions this example does not offer: each logs its name and returns fmi2Error.
macro_rules! not_offered {
    ($($sym:literal fn $name:ident($($arg:ident: $ty:ty),*);)*) => {$(
        #[unsafe(export_name = $sym)]
        pub unsafe extern "C" fn $name(c: Component, $($arg: $ty),*) -> c_int {
            $(let _ = $arg;)*
            unsafe {
                with(c, |h| h.status(Err(format!("{}: not offered by this example FMU", $sym))))
            }
        }
    )*};
}

not_offered! {
    "fmi2GetBoolean" fn fmi2_get_boolean(vr: *const c_uint, n: usize, v: *mut c_int);
    "fmi2SetBoolean" fn fmi2_set_boolean(vr: *const c_uint, n: usize, v: *const c_int);
    "fmi2GetString" fn fmi2_get_string(vr: *const c_uint, n: usize, v: *mut *const c_char);
    "fmi2SetString" fn fmi2_set_string(vr: *const c_uint, n: usize, v: *const *const c_char);
    "fmi2GetFMUstate" fn fmi2_get_fmu_state(s: *mut *mut c_void);
    "fmi2SetFMUstate" fn fmi2_set_fmu_state(s: *mut c_void);
    "fmi2FreeFMUstate" fn fmi2_free_fmu_state(s: *mut *mut c_void);
    "fmi2SerializedFMUstateSize" fn fmi2_serialized_fmu_state_size(s: *mut c_void, n: *mut usize);
    "fmi2SerializeFMUstate" fn fmi2_serialize_fmu_state(s: *mut c_void, b: *mut c_char, n: usize);
    "fmi2DeSerializeFMUstate" fn fmi2_deserialize_fmu_state(b: *const c_char, n: usize, s: *mut *mut c_void);
    "fmi2GetDirectionalDerivative" fn fmi2_get_directional_derivative(a: *const c_uint, na: usize, b: *const c_uint, nb: usize, dv: *const f64, out: *mut f64);
    "fmi2SetRealInputDerivatives" fn fmi2_set_real_input_derivatives(vr: *const c_uint, n: usize, o: *const c_int, v: *const f64);
    "fmi2GetRealOutputDerivatives" fn fmi2_get_real_output_derivatives(vr: *const c_uint, n: usize, o: *const c_int, v: *mut f64);
    "fmi2CancelStep" fn fmi2_cancel_step();
    "fmi2GetStatus" fn fmi2_get_status(k: c_int, v: *mut c_int);
    "fmi2GetRealStatus" fn fmi2_get_real_status(k: c_int, v: *mut f64);
    "fmi2GetIntegerStatus" fn fmi2_get_integer_status(k: c_int, v: *mut c_int);
    "fmi2GetBooleanStatus" fn fmi2_get_boolean_status(k: c_int, v: *mut c_int);
    "fmi2GetStringStatus" fn fmi2_get_string_status(k: c_int, v: *mut *const c_char);
}
