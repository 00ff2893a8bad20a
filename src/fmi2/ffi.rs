//! The 34 FMI 2.0 common and co-simulation functions, hand-written: with `src/fmi3/ffi/` and
//! the helpers both share (`src/ffi.rs`), the only `unsafe` code of the crate.
//!
//! Rules, once for all functions:
//! - **Panics** never cross this boundary: every body runs under `catch_unwind`. A panic is
//!   logged and becomes `fmi2Fatal` (the instance enters the fatal state), NULL from
//!   `fmi2Instantiate`, or nothing for `fmi2FreeInstance`.
//! - **NULL**: a NULL component gives `fmi2Error` (`fmi2FreeInstance(NULL)` is a no-op); a
//!   NULL array with `n == 0` is fine, with `n > 0` it is `fmi2Error`. Slices are built only
//!   from checked, non-NULL pointers.
//! - **Enumerations** of the C API (`fmi2Type`, `fmi2StatusKind`) arrive as `int` and are
//!   range-checked; they are never Rust enums at the boundary.
//! - **Logging** calls the importer's variadic logger with the format `"%s"` and the message
//!   as its argument, so no user text is ever a format string. The callbacks struct is
//!   copied in `fmi2Instantiate`.
//! - **Ownership**: the component is a `Box<Handle>` turned into a raw pointer by
//!   `fmi2Instantiate` and back by `fmi2FreeInstance`; a magic number catches stale or
//!   foreign pointers (best effort).
#![allow(clippy::missing_safety_doc)]

use crate::ffi::{self, InstanceHandle, bytes, null_error, slice, slice_mut, string};
use crate::instance::state::Call;
use crate::instance::{Instance, LogFn, Status, StatusKind};
use std::ffi::{CString, c_char, c_int, c_uint, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

type Component = *mut c_void;
type ValueReference = c_uint;
type Fmi2Status = c_int;

/// `fmi2CallbackLogger`: C-variadic; called only as `logger(env, name, status, category, "%s", msg)`.
type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

/// `fmi2CallbackFunctions` (fmi2FunctionTypes.h), field order as in the header.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct CallbackFunctions {
    logger: Option<Logger>,
    allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    component_environment: *mut c_void,
}

const MAGIC: u64 = 0x4d6f_7469_6f6e_4375; // "MotionCu"

struct Handle {
    magic: u64,
    inst: Instance,
}

impl InstanceHandle for Handle {
    const MAGIC: u64 = MAGIC;
    fn magic(&self) -> u64 {
        self.magic
    }
    fn instance(&mut self) -> &mut Instance {
        &mut self.inst
    }
}

/// The handle behind a component pointer, or `None` for NULL or a foreign pointer.
unsafe fn handle<'a>(c: Component) -> Option<&'a mut Handle> {
    unsafe { ffi::handle(c) }
}

/// Runs `body` on the instance behind `c` under the panic boundary.
unsafe fn with(
    c: Component,
    fname: &str,
    body: impl FnOnce(&mut Instance) -> Status,
) -> Fmi2Status {
    unsafe {
        ffi::with(c, fname, |h: &mut Handle| {
            #[cfg(test)]
            tests::maybe_panic(&h.inst);
            body(&mut h.inst)
        })
    }
}

/// Logs the call when `logFmiCalls` is on (the arguments are formatted only then).
macro_rules! log_call {
    ($inst:expr, $($arg:tt)*) => {
        if $inst.logs_calls() {
            let msg = format!($($arg)*);
            $inst.log(Status::Ok, "logFmiCalls", &msg);
        }
    };
}

// ---------------------------------------------------------------------------------------
// Inquiry

#[unsafe(export_name = "fmi2GetTypesPlatform")]
pub extern "C" fn fmi2_get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(export_name = "fmi2GetVersion")]
pub extern "C" fn fmi2_get_version() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(export_name = "fmi2SetDebugLogging")]
pub unsafe extern "C" fn fmi2_set_debug_logging(
    c: Component,
    on: c_int,
    n: usize,
    categories: *const *const c_char,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SetDebugLogging", |inst| {
            log_call!(inst, "fmi2SetDebugLogging(loggingOn={on}, nCategories={n})");
            let Some(ptrs) = slice(categories, n) else {
                return null_error(inst, "fmi2SetDebugLogging", "categories");
            };
            let mut names = Vec::with_capacity(n);
            for &p in ptrs {
                match string(p) {
                    Some(s) => names.push(s),
                    None => {
                        return null_error(
                            inst,
                            "fmi2SetDebugLogging",
                            "a category (or it is not UTF-8)",
                        );
                    }
                }
            }
            inst.set_debug_logging(on != 0, &names)
        })
    }
}

// ---------------------------------------------------------------------------------------
// Life cycle

#[unsafe(export_name = "fmi2Instantiate")]
pub unsafe extern "C" fn fmi2_instantiate(
    instance_name: *const c_char,
    fmu_type: c_int,
    guid: *const c_char,
    resource_location: *const c_char,
    functions: *const CallbackFunctions,
    _visible: c_int,
    logging_on: c_int,
) -> Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        #[cfg(test)]
        if unsafe { string(instance_name) } == Some(tests::PANIC) {
            panic!("injected panic");
        }
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-NULL; FMI 2.0.5: valid only during this call, so it is copied.
        let cb: CallbackFunctions = unsafe { *functions };
        let Some(logger) = cb.logger else {
            return std::ptr::null_mut();
        };
        let name = unsafe { string(instance_name) }.unwrap_or("");
        let c_name = CString::new(name).unwrap_or_default();
        let env = cb.component_environment;
        let log: LogFn = Box::new(move |status, category, msg| {
            let cat = CString::new(category).unwrap_or_default();
            let msg = CString::new(msg.replace('\0', " ")).unwrap_or_default();
            // SAFETY: the importer's logger, called as fmi2CallbackLogger with the format
            // "%s" and one NUL-terminated string argument.
            unsafe {
                logger(
                    env,
                    c_name.as_ptr(),
                    status as c_int,
                    cat.as_ptr(),
                    c"%s".as_ptr(),
                    msg.as_ptr(),
                )
            };
        });
        let guid = unsafe { string(guid) }.unwrap_or("");
        let mut log = log;
        if fmu_type != 0 && fmu_type != 1 {
            log(
                Status::Error,
                "logStatusError",
                &format!("fmi2Instantiate: fmuType = {fmu_type} is not a fmi2Type"),
            );
            return std::ptr::null_mut();
        }
        let resources = unsafe { string(resource_location) }.map(String::from);
        let Some(mut inst) = Instance::new(name, fmu_type == 1, guid, logging_on != 0, log) else {
            return std::ptr::null_mut();
        };
        // Only a relative mpc.preview.file is read from the resources: an unusable location
        // is reported, not refused (such a path is refused at initialisation).
        match resources.as_deref().map(crate::instance::resource_path) {
            Some(Some(p)) => {
                inst.log(
                    Status::Ok,
                    "logEvents",
                    &format!("resources at {}", p.display()),
                );
                inst.set_resources(Some(p));
            }
            Some(None) => inst.log(
                Status::Ok,
                "logEvents",
                "fmuResourceLocation is not a local file URI; a relative mpc.preview.file cannot be read",
            ),
            None => {}
        }
        Box::into_raw(Box::new(Handle { magic: MAGIC, inst })) as Component
    }));
    result.unwrap_or(std::ptr::null_mut())
}

#[unsafe(export_name = "fmi2FreeInstance")]
pub unsafe extern "C" fn fmi2_free_instance(c: Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if let Some(h) = unsafe { handle(c) } {
            #[cfg(test)]
            tests::maybe_panic(&h.inst);
            log_call!(h.inst, "fmi2FreeInstance()");
            h.magic = 0;
            // SAFETY: the pointer came from Box::into_raw in fmi2Instantiate and is freed once.
            drop(unsafe { Box::from_raw(h as *mut Handle) });
        }
    }));
}

#[unsafe(export_name = "fmi2SetupExperiment")]
pub unsafe extern "C" fn fmi2_setup_experiment(
    c: Component,
    tol_defined: c_int,
    tol: f64,
    start: f64,
    stop_defined: c_int,
    stop: f64,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SetupExperiment", |inst| {
            log_call!(
                inst,
                "fmi2SetupExperiment(toleranceDefined={tol_defined}, tolerance={tol}, startTime={start}, stopTimeDefined={stop_defined}, stopTime={stop})"
            );
            inst.setup_experiment(
                (tol_defined != 0).then_some(tol),
                start,
                (stop_defined != 0).then_some(stop),
            )
        })
    }
}

#[unsafe(export_name = "fmi2EnterInitializationMode")]
pub unsafe extern "C" fn fmi2_enter_initialization_mode(c: Component) -> Fmi2Status {
    unsafe {
        with(c, "fmi2EnterInitializationMode", |inst| {
            log_call!(inst, "fmi2EnterInitializationMode()");
            inst.enter_initialization_mode()
        })
    }
}

#[unsafe(export_name = "fmi2ExitInitializationMode")]
pub unsafe extern "C" fn fmi2_exit_initialization_mode(c: Component) -> Fmi2Status {
    unsafe {
        with(c, "fmi2ExitInitializationMode", |inst| {
            log_call!(inst, "fmi2ExitInitializationMode()");
            inst.exit_initialization_mode()
        })
    }
}

#[unsafe(export_name = "fmi2Terminate")]
pub unsafe extern "C" fn fmi2_terminate(c: Component) -> Fmi2Status {
    unsafe {
        with(c, "fmi2Terminate", |inst| {
            log_call!(inst, "fmi2Terminate()");
            inst.terminate()
        })
    }
}

#[unsafe(export_name = "fmi2Reset")]
pub unsafe extern "C" fn fmi2_reset(c: Component) -> Fmi2Status {
    unsafe {
        with(c, "fmi2Reset", |inst| {
            log_call!(inst, "fmi2Reset()");
            inst.reset()
        })
    }
}

// ---------------------------------------------------------------------------------------
// Values

macro_rules! getter {
    ($export:literal, $fn:ident, $c_ty:ty, $method:ident) => {
        #[unsafe(export_name = $export)]
        pub unsafe extern "C" fn $fn(
            c: Component,
            vr: *const ValueReference,
            n: usize,
            value: *mut $c_ty,
        ) -> Fmi2Status {
            unsafe {
                with(c, $export, |inst| {
                    log_call!(inst, "{}(nvr={n})", $export);
                    let (Some(vr), Some(out)) = (slice(vr, n), slice_mut(value, n)) else {
                        return null_error(inst, $export, "vr or value");
                    };
                    inst.$method(vr, out)
                })
            }
        }
    };
}

macro_rules! setter {
    ($export:literal, $fn:ident, $c_ty:ty, $method:ident) => {
        #[unsafe(export_name = $export)]
        pub unsafe extern "C" fn $fn(
            c: Component,
            vr: *const ValueReference,
            n: usize,
            value: *const $c_ty,
        ) -> Fmi2Status {
            unsafe {
                with(c, $export, |inst| {
                    log_call!(inst, "{}(nvr={n})", $export);
                    let (Some(vr), Some(v)) = (slice(vr, n), slice(value, n)) else {
                        return null_error(inst, $export, "vr or value");
                    };
                    inst.$method(vr, v)
                })
            }
        }
    };
}

getter!("fmi2GetReal", fmi2_get_real, f64, get_real);
getter!("fmi2GetInteger", fmi2_get_integer, c_int, get_integer);
getter!("fmi2GetBoolean", fmi2_get_boolean, c_int, get_boolean);
setter!("fmi2SetReal", fmi2_set_real, f64, set_real);
setter!("fmi2SetInteger", fmi2_set_integer, c_int, set_integer);
setter!("fmi2SetBoolean", fmi2_set_boolean, c_int, set_boolean);

#[unsafe(export_name = "fmi2GetString")]
pub unsafe extern "C" fn fmi2_get_string(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut *const c_char,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2GetString", |inst| {
            log_call!(inst, "fmi2GetString(nvr={n})");
            let (Some(vr), Some(out)) = (slice(vr, n), slice_mut(value, n)) else {
                return null_error(inst, "fmi2GetString", "vr or value");
            };
            // The strings live in the instance until its next fmi2GetString (FMI 2.0
            // §2.1.7: valid until the next call of the FMU's functions).
            match inst.get_string(vr) {
                Ok(strings) => {
                    for (o, s) in out.iter_mut().zip(strings) {
                        *o = s.as_ptr();
                    }
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

#[unsafe(export_name = "fmi2SetString")]
pub unsafe extern "C" fn fmi2_set_string(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const *const c_char,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SetString", |inst| {
            log_call!(inst, "fmi2SetString(nvr={n})");
            let (Some(vr), Some(ptrs)) = (slice(vr, n), slice(value, n)) else {
                return null_error(inst, "fmi2SetString", "vr or value");
            };
            // Each non-NULL fmi2String is NUL-terminated (FMI 2.0 §2.1.2); NULL ones are
            // refused by the core, naming the variable.
            let values: Vec<Option<&[u8]>> = ptrs.iter().map(|&p| bytes(p)).collect();
            inst.set_string(vr, &values)
        })
    }
}

// ---------------------------------------------------------------------------------------
// FMU state: an fmi2FMUstate is the address of a state the instance owns; it is only ever
// compared with the instance's own states, never dereferenced, so a stale or foreign
// pointer is refused safely.

#[unsafe(export_name = "fmi2GetFMUstate")]
pub unsafe extern "C" fn fmi2_get_fmu_state(c: Component, state: *mut *mut c_void) -> Fmi2Status {
    unsafe {
        with(c, "fmi2GetFMUstate", |inst| {
            log_call!(inst, "fmi2GetFMUstate()");
            if state.is_null() {
                return null_error(inst, "fmi2GetFMUstate", "FMUstate");
            }
            // SAFETY: non-NULL; the importer passes a pointer to an fmi2FMUstate variable.
            match inst.get_fmu_state(*state as usize) {
                Ok(id) => {
                    *state = id as *mut c_void;
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

#[unsafe(export_name = "fmi2SetFMUstate")]
pub unsafe extern "C" fn fmi2_set_fmu_state(c: Component, state: *mut c_void) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SetFMUstate", |inst| {
            log_call!(inst, "fmi2SetFMUstate()");
            inst.set_fmu_state(state as usize)
        })
    }
}

#[unsafe(export_name = "fmi2FreeFMUstate")]
pub unsafe extern "C" fn fmi2_free_fmu_state(c: Component, state: *mut *mut c_void) -> Fmi2Status {
    unsafe {
        with(c, "fmi2FreeFMUstate", |inst| {
            log_call!(inst, "fmi2FreeFMUstate()");
            if state.is_null() {
                return null_error(inst, "fmi2FreeFMUstate", "FMUstate");
            }
            // SAFETY: non-NULL, as in fmi2GetFMUstate.
            let s = inst.free_fmu_state(*state as usize);
            if s == Status::Ok {
                *state = std::ptr::null_mut();
            }
            s
        })
    }
}

#[unsafe(export_name = "fmi2SerializedFMUstateSize")]
pub unsafe extern "C" fn fmi2_serialized_fmu_state_size(
    c: Component,
    state: *mut c_void,
    size: *mut usize,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SerializedFMUstateSize", |inst| {
            log_call!(inst, "fmi2SerializedFMUstateSize()");
            if size.is_null() {
                return null_error(inst, "fmi2SerializedFMUstateSize", "size");
            }
            match inst.serialized_fmu_state_size(state as usize) {
                Ok(n) => {
                    // SAFETY: non-NULL pointer to the importer's size_t.
                    *size = n;
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

#[unsafe(export_name = "fmi2SerializeFMUstate")]
pub unsafe extern "C" fn fmi2_serialize_fmu_state(
    c: Component,
    state: *mut c_void,
    bytes: *mut c_char,
    size: usize,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SerializeFMUstate", |inst| {
            log_call!(inst, "fmi2SerializeFMUstate(size={size})");
            let Some(out) = slice_mut(bytes as *mut u8, size) else {
                return null_error(inst, "fmi2SerializeFMUstate", "serializedState");
            };
            inst.serialize_fmu_state(state as usize, out)
        })
    }
}

#[unsafe(export_name = "fmi2DeSerializeFMUstate")]
pub unsafe extern "C" fn fmi2_de_serialize_fmu_state(
    c: Component,
    bytes: *const c_char,
    size: usize,
    state: *mut *mut c_void,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2DeSerializeFMUstate", |inst| {
            log_call!(inst, "fmi2DeSerializeFMUstate(size={size})");
            if state.is_null() {
                return null_error(inst, "fmi2DeSerializeFMUstate", "FMUstate");
            }
            let Some(input) = slice(bytes as *const u8, size) else {
                return null_error(inst, "fmi2DeSerializeFMUstate", "serializedState");
            };
            // SAFETY: non-NULL pointer to the importer's fmi2FMUstate variable. Its value is
            // only compared with this instance's states, never dereferenced.
            match inst.deserialize_fmu_state(*state as usize, input) {
                Ok(id) => {
                    *state = id as *mut c_void;
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

// ---------------------------------------------------------------------------------------
// Derivatives (not offered)

#[unsafe(export_name = "fmi2GetDirectionalDerivative")]
pub unsafe extern "C" fn fmi2_get_directional_derivative(
    c: Component,
    _unknown: *const ValueReference,
    _n_unknown: usize,
    _known: *const ValueReference,
    _n_known: usize,
    _dv_known: *const f64,
    _dv_unknown: *mut f64,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2GetDirectionalDerivative", |inst| {
            inst.unsupported(
                Call::GetDirectionalDerivative,
                "fmi2GetDirectionalDerivative",
                "providesDirectionalDerivative is false",
            )
        })
    }
}

#[unsafe(export_name = "fmi2SetRealInputDerivatives")]
pub unsafe extern "C" fn fmi2_set_real_input_derivatives(
    c: Component,
    _vr: *const ValueReference,
    _n: usize,
    _order: *const c_int,
    _value: *const f64,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SetRealInputDerivatives", |inst| {
            inst.unsupported(
                Call::SetRealInputDerivatives,
                "fmi2SetRealInputDerivatives",
                "canInterpolateInputs is false: inputs are held over each step",
            )
        })
    }
}

#[unsafe(export_name = "fmi2GetRealOutputDerivatives")]
pub unsafe extern "C" fn fmi2_get_real_output_derivatives(
    c: Component,
    _vr: *const ValueReference,
    _n: usize,
    _order: *const c_int,
    _value: *mut f64,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2GetRealOutputDerivatives", |inst| {
            inst.unsupported(
                Call::GetRealOutputDerivatives,
                "fmi2GetRealOutputDerivatives",
                "maxOutputDerivativeOrder is 0",
            )
        })
    }
}

// ---------------------------------------------------------------------------------------
// Stepping and status

#[unsafe(export_name = "fmi2DoStep")]
pub unsafe extern "C" fn fmi2_do_step(
    c: Component,
    t: f64,
    h: f64,
    _no_prior: c_int,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2DoStep", |inst| {
            log_call!(
                inst,
                "fmi2DoStep(currentCommunicationPoint={t}, communicationStepSize={h})"
            );
            inst.do_step(t, h)
        })
    }
}

#[unsafe(export_name = "fmi2CancelStep")]
pub unsafe extern "C" fn fmi2_cancel_step(c: Component) -> Fmi2Status {
    unsafe {
        with(c, "fmi2CancelStep", |inst| {
            inst.unsupported(
                Call::CancelStep,
                "fmi2CancelStep",
                "fmi2DoStep is synchronous",
            )
        })
    }
}

/// The shared body of the five `fmi2Get*Status` functions: checks `value` and `kind`, then
/// writes the answer for kinds this FMU reports, or logs why not and returns `fmi2Discard`.
unsafe fn status<T>(
    c: Component,
    fname: &str,
    kind: c_int,
    value: *mut T,
    answer: impl FnOnce(&Instance, StatusKind) -> Option<T>,
) -> Fmi2Status {
    unsafe {
        with(c, fname, |inst| {
            if value.is_null() {
                return null_error(inst, fname, "value");
            }
            match inst.status_kind(fname, kind) {
                Ok(k) => match answer(inst, k) {
                    Some(v) => {
                        *value = v;
                        Status::Ok
                    }
                    None => inst.no_status(fname, k),
                },
                Err(s) => s,
            }
        })
    }
}

#[unsafe(export_name = "fmi2GetStatus")]
pub unsafe extern "C" fn fmi2_get_status(
    c: Component,
    kind: c_int,
    value: *mut c_int,
) -> Fmi2Status {
    unsafe { status(c, "fmi2GetStatus", kind, value, |_, _| None) }
}

#[unsafe(export_name = "fmi2GetRealStatus")]
pub unsafe extern "C" fn fmi2_get_real_status(
    c: Component,
    kind: c_int,
    value: *mut f64,
) -> Fmi2Status {
    unsafe {
        status(c, "fmi2GetRealStatus", kind, value, |inst, k| {
            (k == StatusKind::LastSuccessfulTime).then(|| inst.last_successful_time())
        })
    }
}

#[unsafe(export_name = "fmi2GetIntegerStatus")]
pub unsafe extern "C" fn fmi2_get_integer_status(
    c: Component,
    kind: c_int,
    value: *mut c_int,
) -> Fmi2Status {
    unsafe { status(c, "fmi2GetIntegerStatus", kind, value, |_, _| None) }
}

#[unsafe(export_name = "fmi2GetBooleanStatus")]
pub unsafe extern "C" fn fmi2_get_boolean_status(
    c: Component,
    kind: c_int,
    value: *mut c_int,
) -> Fmi2Status {
    // The FMU never asks the master to stop: fmi2Terminated is false.
    unsafe {
        status(c, "fmi2GetBooleanStatus", kind, value, |_, k| {
            (k == StatusKind::Terminated).then_some(0)
        })
    }
}

#[unsafe(export_name = "fmi2GetStringStatus")]
pub unsafe extern "C" fn fmi2_get_string_status(
    c: Component,
    kind: c_int,
    value: *mut *const c_char,
) -> Fmi2Status {
    unsafe { status(c, "fmi2GetStringStatus", kind, value, |_, _| None) }
}

/// Panic injection (checklist §6b C4): an instance named [`tests::PANIC`] panics in every
/// entry point, test builds only; each must return `fmi2Fatal` (NULL, nothing) and log.
#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::state::ModelState;
    use crate::variables::GUID;
    use std::cell::RefCell;
    use std::ptr::null_mut;
    use std::rc::Rc;

    pub const PANIC: &str = "panic in every call";

    pub fn maybe_panic(inst: &Instance) {
        if inst.name() == PANIC {
            panic!("injected panic");
        }
    }

    type Log = Rc<RefCell<Vec<String>>>;

    fn component(name: &str) -> (Component, Log) {
        let log: Log = Rc::default();
        let l2 = log.clone();
        let f: LogFn = Box::new(move |s, c, m| l2.borrow_mut().push(format!("{s:?} {c} {m}")));
        let inst = Instance::new(name, true, GUID, false, f).unwrap();
        let c = Box::into_raw(Box::new(Handle { magic: MAGIC, inst })) as Component;
        (c, log)
    }

    fn state_of(c: Component) -> ModelState {
        unsafe { handle(c) }.unwrap().inst.state()
    }

    #[test]
    fn a_panic_in_any_entry_point_is_fatal_and_logged_and_never_unwinds() {
        let vr = [0u32];
        let (mut real, mut int) = ([0.0f64], [0 as c_int]);
        let mut string = [std::ptr::null::<c_char>()];
        let (mut st, mut size): (*mut c_void, usize) = (null_mut(), 0);
        let mut bytes = [0 as c_char; 8];
        let order = [1 as c_int];
        // Raw pointers for the closures (the panic comes before any write through them).
        let (real, int, string) = (real.as_mut_ptr(), int.as_mut_ptr(), string.as_mut_ptr());
        let (stp, size, bytes): (*mut *mut c_void, *mut usize, *mut c_char) =
            (&mut st, &mut size, bytes.as_mut_ptr());
        let st = st;
        let vr = vr.as_ptr();
        let order = order.as_ptr();
        type Call<'a> = (&'static str, Box<dyn Fn(Component) -> Fmi2Status + 'a>);
        let calls: Vec<Call> = unsafe {
            vec![
                (
                    "fmi2SetDebugLogging",
                    Box::new(|c| fmi2_set_debug_logging(c, 1, 0, std::ptr::null())),
                ),
                (
                    "fmi2SetupExperiment",
                    Box::new(|c| fmi2_setup_experiment(c, 0, 0.0, 0.0, 0, 0.0)),
                ),
                (
                    "fmi2EnterInitializationMode",
                    Box::new(|c| fmi2_enter_initialization_mode(c)),
                ),
                (
                    "fmi2ExitInitializationMode",
                    Box::new(|c| fmi2_exit_initialization_mode(c)),
                ),
                ("fmi2Terminate", Box::new(|c| fmi2_terminate(c))),
                ("fmi2Reset", Box::new(|c| fmi2_reset(c))),
                ("fmi2GetReal", Box::new(|c| fmi2_get_real(c, vr, 1, real))),
                (
                    "fmi2GetInteger",
                    Box::new(|c| fmi2_get_integer(c, vr, 1, int)),
                ),
                (
                    "fmi2GetBoolean",
                    Box::new(|c| fmi2_get_boolean(c, vr, 1, int)),
                ),
                (
                    "fmi2GetString",
                    Box::new(|c| fmi2_get_string(c, vr, 1, string)),
                ),
                ("fmi2SetReal", Box::new(|c| fmi2_set_real(c, vr, 1, real))),
                (
                    "fmi2SetInteger",
                    Box::new(|c| fmi2_set_integer(c, vr, 1, int)),
                ),
                (
                    "fmi2SetBoolean",
                    Box::new(|c| fmi2_set_boolean(c, vr, 1, int)),
                ),
                (
                    "fmi2SetString",
                    Box::new(|c| fmi2_set_string(c, vr, 1, string as *const *const c_char)),
                ),
                ("fmi2GetFMUstate", Box::new(|c| fmi2_get_fmu_state(c, stp))),
                ("fmi2SetFMUstate", Box::new(|c| fmi2_set_fmu_state(c, st))),
                (
                    "fmi2FreeFMUstate",
                    Box::new(|c| fmi2_free_fmu_state(c, stp)),
                ),
                (
                    "fmi2SerializedFMUstateSize",
                    Box::new(|c| fmi2_serialized_fmu_state_size(c, st, size)),
                ),
                (
                    "fmi2SerializeFMUstate",
                    Box::new(|c| fmi2_serialize_fmu_state(c, st, bytes, 8)),
                ),
                (
                    "fmi2DeSerializeFMUstate",
                    Box::new(|c| fmi2_de_serialize_fmu_state(c, bytes, 8, stp)),
                ),
                (
                    "fmi2GetDirectionalDerivative",
                    Box::new(|c| fmi2_get_directional_derivative(c, vr, 1, vr, 1, real, real)),
                ),
                (
                    "fmi2SetRealInputDerivatives",
                    Box::new(|c| fmi2_set_real_input_derivatives(c, vr, 1, order, real)),
                ),
                (
                    "fmi2GetRealOutputDerivatives",
                    Box::new(|c| fmi2_get_real_output_derivatives(c, vr, 1, order, real)),
                ),
                ("fmi2DoStep", Box::new(|c| fmi2_do_step(c, 0.0, 1e-3, 0))),
                ("fmi2CancelStep", Box::new(|c| fmi2_cancel_step(c))),
                ("fmi2GetStatus", Box::new(|c| fmi2_get_status(c, 0, int))),
                (
                    "fmi2GetRealStatus",
                    Box::new(|c| fmi2_get_real_status(c, 2, real)),
                ),
                (
                    "fmi2GetIntegerStatus",
                    Box::new(|c| fmi2_get_integer_status(c, 0, int)),
                ),
                (
                    "fmi2GetBooleanStatus",
                    Box::new(|c| fmi2_get_boolean_status(c, 3, int)),
                ),
                (
                    "fmi2GetStringStatus",
                    Box::new(|c| fmi2_get_string_status(c, 0, string)),
                ),
            ]
        };
        // 30 functions take a component; with Instantiate, FreeInstance, GetTypesPlatform
        // and GetVersion (which cannot panic: they return static strings) that is all 34.
        assert_eq!(calls.len(), 30);
        for (fname, call) in &calls {
            let (c, log) = component(PANIC);
            assert_eq!(call(c), Status::Fatal as c_int, "{fname}");
            assert_eq!(state_of(c), ModelState::Fatal, "{fname}");
            let last = log.borrow().last().cloned().unwrap_or_default();
            assert!(
                last.contains(fname) && last.contains("injected panic"),
                "{fname}: {last}"
            );
            // The instance stays fatal; freeing it panics too, and is caught.
            assert_eq!(call(c), Status::Fatal as c_int, "{fname}");
            unsafe { fmi2_free_instance(c) };
        }
        let p = unsafe {
            fmi2_instantiate(
                c"panic in every call".as_ptr(),
                1,
                c"{}".as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0,
            )
        };
        assert!(p.is_null());
    }

    #[test]
    fn after_fatal_only_free_remains_and_null_components_are_errors() {
        let (c, log) = component("fatal");
        unsafe { handle(c) }.unwrap().inst.finish(Status::Fatal);
        unsafe {
            assert_eq!(fmi2_reset(c), Status::Error as c_int);
            // A NULL array in the fatal state is an error that keeps the state fatal.
            assert_eq!(
                fmi2_get_real(c, std::ptr::null(), 1, null_mut()),
                Status::Error as c_int
            );
            assert_eq!(fmi2_get_fmu_state(c, null_mut()), Status::Error as c_int);
        }
        assert_eq!(state_of(c), ModelState::Fatal);
        assert!(
            log.borrow()
                .iter()
                .any(|m| m.contains("Illegal call sequence"))
        );
        unsafe {
            fmi2_free_instance(c);
            fmi2_free_instance(null_mut());
            assert_eq!(
                fmi2_do_step(null_mut(), 0.0, 1e-3, 0),
                Status::Error as c_int
            );
            assert_eq!(
                fmi2_set_fmu_state(null_mut(), null_mut()),
                Status::Error as c_int
            );
        }
    }
}
