//! The FMI 3.0 common and co-simulation functions (fmi3Functions.h), hand-written: with
//! `fmi2/ffi.rs` the only `unsafe` code of the crate.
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
#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::names::{Fmi3Type, fmi3_message, variable};
use crate::instance::state::{Call, ModelState};
use crate::instance::{Instance, LogFn, Status};
use crate::variables::FMI3_TIME_VR;
use std::cell::Cell;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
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

/// How many value references the skin translates at a time (a stack buffer: no allocation).
const CHUNK: usize = 64;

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

unsafe fn handle<'a>(c: Fmi3Instance) -> Option<&'a mut Handle> {
    let h = c as *mut Handle;
    if h.is_null() || !(h as usize).is_multiple_of(std::mem::align_of::<Handle>()) {
        return None;
    }
    // SAFETY: non-NULL and aligned; a pointer from fmi3InstantiateCoSimulation points to a
    // live Handle until fmi3FreeInstance. Anything else is the importer's undefined
    // behaviour; the magic number makes a stale or foreign pointer likely to be caught.
    let h = unsafe { &mut *h };
    (h.magic == MAGIC).then_some(h)
}

unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the importer passes an array of n elements (FMI 3.0 §2.2.6).
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: as for `slice`, and the importer owns the array exclusively for the call.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// The bytes of a C string without its NUL, or `None` if NULL (UTF-8 is checked by the core).
unsafe fn bytes<'a>(p: *const c_char) -> Option<&'a [u8]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: a non-NULL fmi3String is NUL-terminated.
    Some(unsafe { CStr::from_ptr(p) }.to_bytes())
}

unsafe fn string<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: a non-NULL fmi3String is NUL-terminated.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panic".into())
}

fn error(inst: &mut Instance, fname: &str, what: &str) -> Status {
    let msg = format!("{fname}: {what}");
    inst.log(Status::Error, "logStatusError", &msg);
    inst.finish(Status::Error)
}

fn null_error(inst: &mut Instance, fname: &str, what: &str) -> Status {
    error(inst, fname, &format!("{what} is NULL"))
}

/// Runs `body` on the handle behind `c` under the panic boundary.
unsafe fn with(
    c: Fmi3Instance,
    fname: &'static str,
    body: impl FnOnce(&mut Handle) -> Status,
) -> Fmi3Status {
    let Some(h) = (unsafe { handle(c) }) else {
        return Status::Error as c_int;
    };
    h.current.set(fname);
    match catch_unwind(AssertUnwindSafe(|| {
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
    })) {
        Ok(s) => s as c_int,
        Err(p) => {
            let msg = format!(
                "{fname}: internal error (panic: {}); the instance is unusable",
                panic_message(&*p)
            );
            let _ = catch_unwind(AssertUnwindSafe(|| {
                h.inst.log(Status::Fatal, "logStatusFatal", &msg);
                h.inst.finish(Status::Fatal);
            }));
            Status::Fatal as c_int
        }
    }
}

// ---------------------------------------------------------------------------------------
// Inquiry, logging, life cycle

#[unsafe(export_name = "fmi3GetVersion")]
pub extern "C" fn fmi3_get_version() -> *const c_char {
    c"3.0".as_ptr()
}

#[unsafe(export_name = "fmi3SetDebugLogging")]
pub unsafe extern "C" fn fmi3_set_debug_logging(
    c: Fmi3Instance,
    on: Fmi3Boolean,
    n: usize,
    categories: *const *const c_char,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3SetDebugLogging", |h| {
            let Some(ptrs) = slice(categories, n) else {
                return null_error(&mut h.inst, "fmi3SetDebugLogging", "categories");
            };
            let mut names = Vec::with_capacity(n);
            for &p in ptrs {
                match string(p) {
                    Some(s) => names.push(s),
                    None => {
                        return null_error(
                            &mut h.inst,
                            "fmi3SetDebugLogging",
                            "a category (or it is not UTF-8)",
                        );
                    }
                }
            }
            h.inst.set_debug_logging(on != 0, &names)
        })
    }
}

#[unsafe(export_name = "fmi3InstantiateCoSimulation")]
pub unsafe extern "C" fn fmi3_instantiate_co_simulation(
    instance_name: *const c_char,
    token: *const c_char,
    resource_path: *const c_char,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    event_mode_used: Fmi3Boolean,
    _early_return_allowed: Fmi3Boolean,
    _required_intermediate: *const ValueReference,
    _n_required_intermediate: usize,
    environment: *mut c_void,
    log_message: Option<LogMessage>,
    _intermediate_update: *const c_void,
) -> Fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        #[cfg(test)]
        if unsafe { string(instance_name) } == Some(tests::PANIC) {
            panic!("injected panic");
        }
        let name = unsafe { string(instance_name) }.unwrap_or("");
        let current: Rc<Cell<&'static str>> = Rc::new(Cell::new("fmi3InstantiateCoSimulation"));
        let cur = current.clone();
        // A NULL logMessage is allowed in FMI 3.0: then nothing is logged.
        let log: LogFn = Box::new(move |status, category, msg| {
            let Some(logger) = log_message else { return };
            let cat = CString::new(category).unwrap_or_default();
            let msg =
                CString::new(fmi3_message(cur.get(), msg).replace('\0', " ")).unwrap_or_default();
            // SAFETY: the importer's fmi3LogMessageCallback with NUL-terminated strings
            // that live for the call.
            unsafe { logger(environment, status as c_int, cat.as_ptr(), msg.as_ptr()) };
        });
        let mut log = log;
        if event_mode_used != 0 {
            log(
                Status::Error,
                "logStatusError",
                "fmi3InstantiateCoSimulation: eventModeUsed = true, but this FMU has no event mode (hasEventMode = false)",
            );
            return std::ptr::null_mut();
        }
        let token = unsafe { string(token) }.unwrap_or("");
        let resources = unsafe { string(resource_path) }.map(String::from);
        let Some(mut inst) = Instance::new(name, true, token, logging_on != 0, log) else {
            return std::ptr::null_mut();
        };
        inst.set_fmi3();
        // FMI 3.0 passes a path, not a URI: a relative mpc.preview.file is read from it.
        if let Some(p) = resources {
            inst.log(Status::Ok, "logEvents", &format!("resources at {p}"));
            inst.set_resources(Some(std::path::PathBuf::from(p)));
        }
        Box::into_raw(Box::new(Handle {
            magic: MAGIC,
            inst,
            current,
            configuration: false,
        })) as Fmi3Instance
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// Model Exchange and Scheduled Execution are not offered: the logger (if any) says so.
unsafe fn not_offered(
    instance_name: *const c_char,
    environment: *mut c_void,
    log_message: Option<LogMessage>,
    which: &str,
) -> Fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if let Some(logger) = log_message {
            let _ = instance_name;
            let msg = CString::new(format!(
                "fmi3Instantiate{which}: this FMU supports Co-Simulation only (fmi3InstantiateCoSimulation)"
            ))
            .unwrap_or_default();
            // SAFETY: the importer's fmi3LogMessageCallback, NUL-terminated strings.
            unsafe {
                logger(
                    environment,
                    Status::Error as c_int,
                    c"logStatusError".as_ptr(),
                    msg.as_ptr(),
                )
            };
        }
    }));
    std::ptr::null_mut()
}

#[unsafe(export_name = "fmi3InstantiateModelExchange")]
pub unsafe extern "C" fn fmi3_instantiate_model_exchange(
    instance_name: *const c_char,
    _token: *const c_char,
    _resource_path: *const c_char,
    _visible: Fmi3Boolean,
    _logging_on: Fmi3Boolean,
    environment: *mut c_void,
    log_message: Option<LogMessage>,
) -> Fmi3Instance {
    unsafe { not_offered(instance_name, environment, log_message, "ModelExchange") }
}

#[unsafe(export_name = "fmi3InstantiateScheduledExecution")]
pub unsafe extern "C" fn fmi3_instantiate_scheduled_execution(
    instance_name: *const c_char,
    _token: *const c_char,
    _resource_path: *const c_char,
    _visible: Fmi3Boolean,
    _logging_on: Fmi3Boolean,
    environment: *mut c_void,
    log_message: Option<LogMessage>,
    _clock_update: *const c_void,
    _lock_preemption: *const c_void,
    _unlock_preemption: *const c_void,
) -> Fmi3Instance {
    unsafe {
        not_offered(
            instance_name,
            environment,
            log_message,
            "ScheduledExecution",
        )
    }
}

#[unsafe(export_name = "fmi3FreeInstance")]
pub unsafe extern "C" fn fmi3_free_instance(c: Fmi3Instance) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if let Some(h) = unsafe { handle(c) } {
            #[cfg(test)]
            tests::maybe_panic(&h.inst);
            h.current.set("fmi3FreeInstance");
            if h.inst.logs_calls() {
                h.inst.log(Status::Ok, "logFmiCalls", "fmi3FreeInstance()");
            }
            h.magic = 0;
            // SAFETY: the pointer came from Box::into_raw and is freed once.
            drop(unsafe { Box::from_raw(h as *mut Handle) });
        }
    }));
}

#[unsafe(export_name = "fmi3EnterInitializationMode")]
pub unsafe extern "C" fn fmi3_enter_initialization_mode(
    c: Fmi3Instance,
    tol_defined: Fmi3Boolean,
    tol: f64,
    start: f64,
    stop_defined: Fmi3Boolean,
    stop: f64,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3EnterInitializationMode", |h| {
            let s = h.inst.setup_experiment(
                (tol_defined != 0).then_some(tol),
                start,
                (stop_defined != 0).then_some(stop),
            );
            if s != Status::Ok {
                return s;
            }
            h.inst.enter_initialization_mode()
        })
    }
}

#[unsafe(export_name = "fmi3ExitInitializationMode")]
pub unsafe extern "C" fn fmi3_exit_initialization_mode(c: Fmi3Instance) -> Fmi3Status {
    unsafe {
        with(c, "fmi3ExitInitializationMode", |h| {
            h.inst.exit_initialization_mode()
        })
    }
}

#[unsafe(export_name = "fmi3Terminate")]
pub unsafe extern "C" fn fmi3_terminate(c: Fmi3Instance) -> Fmi3Status {
    unsafe { with(c, "fmi3Terminate", |h| h.inst.terminate()) }
}

#[unsafe(export_name = "fmi3Reset")]
pub unsafe extern "C" fn fmi3_reset(c: Fmi3Instance) -> Fmi3Status {
    unsafe {
        with(c, "fmi3Reset", |h| {
            let s = h.inst.reset();
            if s == Status::Ok {
                h.configuration = false;
            }
            s
        })
    }
}

#[unsafe(export_name = "fmi3EnterConfigurationMode")]
pub unsafe extern "C" fn fmi3_enter_configuration_mode(c: Fmi3Instance) -> Fmi3Status {
    unsafe {
        with(c, "fmi3EnterConfigurationMode", |h| match h.inst.state() {
            ModelState::Instantiated | ModelState::StepComplete => {
                h.configuration = true;
                Status::Ok
            }
            s => error(
                &mut h.inst,
                "fmi3EnterConfigurationMode",
                &format!("Illegal call sequence (the instance is in state {s:?})"),
            ),
        })
    }
}

#[unsafe(export_name = "fmi3ExitConfigurationMode")]
pub unsafe extern "C" fn fmi3_exit_configuration_mode(c: Fmi3Instance) -> Fmi3Status {
    unsafe {
        with(c, "fmi3ExitConfigurationMode", |h| {
            if !h.configuration {
                return error(
                    &mut h.inst,
                    "fmi3ExitConfigurationMode",
                    "Illegal call sequence (the instance is not in Configuration Mode)",
                );
            }
            h.configuration = false;
            Status::Ok
        })
    }
}

// ---------------------------------------------------------------------------------------
// Values

/// Translates FMI 3.0 value references (`vrs`) into the core's FMI 2.0 ones (`out`).
fn translate(
    inst: &mut Instance,
    fname: &str,
    ty: Fmi3Type,
    vrs: &[u32],
    out: &mut [u32],
) -> Result<(), Status> {
    for (o, &vr) in out.iter_mut().zip(vrs) {
        match variable(ty, vr) {
            Ok(v) => *o = v.vr,
            Err(why) => return Err(error(inst, fname, &why)),
        }
    }
    Ok(())
}

/// The check the functions of the scalar-only types make: `nValues == nValueReferences`
/// (only Float64 has an array variable, `mpc.preview.vehicle`; see [`float64_counts`]).
fn counts(inst: &mut Instance, fname: &str, nvr: usize, nvalues: usize) -> Result<(), Status> {
    if nvr != nvalues {
        return Err(error(
            inst,
            fname,
            &format!(
                "nValues = {nvalues} but nValueReferences = {nvr}: every variable of this type is a scalar"
            ),
        ));
    }
    Ok(())
}

/// The array variable of an FMI 3.0 value reference, if it is one.
fn array_variable(vr: u32) -> Option<&'static crate::variables::Variable> {
    crate::variables::VARIABLES
        .get(vr as usize)
        .filter(|v| !v.dimensions.is_empty())
}

/// FMI 3.0 §2.2.6.3: `nValues` counts every element of an array variable (row-major), one
/// for a scalar. Whether one of `vrs` is an array, or the error.
fn float64_counts(
    h: &mut Handle,
    fname: &str,
    vrs: &[u32],
    nvalues: usize,
) -> Result<bool, Status> {
    let mut arrays = false;
    let mut n = 0usize;
    for &vr in vrs {
        match array_variable(vr) {
            Some(v) => {
                arrays = true;
                n += v.elements();
            }
            None => n += 1,
        }
    }
    if n != nvalues {
        return Err(error(
            &mut h.inst,
            fname,
            &format!(
                "nValues = {nvalues} but the {} value references have {n} values (an array counts each of its elements, FMI 3.0 \u{a7}2.2.6.3)",
                vrs.len()
            ),
        ));
    }
    Ok(arrays)
}

/// Gets values chunk by chunk: `core` reads FMI 2.0 value references into `C`, `conv` turns
/// them into the FMI 3.0 type `T`.
fn get_chunked<C: Copy + Default, T>(
    h: &mut Handle,
    fname: &str,
    ty: Fmi3Type,
    vrs: &[u32],
    out: &mut [T],
    core: fn(&mut Instance, &[u32], &mut [C]) -> Status,
    conv: fn(C) -> T,
) -> Status {
    let mut status = Status::Ok;
    let mut vr2 = [0u32; CHUNK];
    let mut buf = [C::default(); CHUNK];
    for (v, o) in vrs.chunks(CHUNK).zip(out.chunks_mut(CHUNK)) {
        let n = v.len();
        if let Err(s) = translate(&mut h.inst, fname, ty, v, &mut vr2[..n]) {
            return s;
        }
        let s = core(&mut h.inst, &vr2[..n], &mut buf[..n]);
        if s >= Status::Error {
            return s;
        }
        status = status.max(s);
        for (o, &b) in o.iter_mut().zip(&buf[..n]) {
            *o = conv(b);
        }
    }
    status
}

/// Sets values chunk by chunk: `conv` turns an FMI 3.0 value into the core's type (or says
/// why it cannot), `core` sets FMI 2.0 value references.
fn set_chunked<C: Copy + Default, T: Copy>(
    h: &mut Handle,
    fname: &str,
    ty: Fmi3Type,
    vrs: &[u32],
    values: &[T],
    core: fn(&mut Instance, &[u32], &[C]) -> Status,
    conv: fn(T) -> Option<C>,
) -> Status {
    let mut status = Status::Ok;
    let mut vr2 = [0u32; CHUNK];
    let mut buf = [C::default(); CHUNK];
    for (v, x) in vrs.chunks(CHUNK).zip(values.chunks(CHUNK)) {
        let n = v.len();
        if let Err(s) = translate(&mut h.inst, fname, ty, v, &mut vr2[..n]) {
            return s;
        }
        for (i, (b, &x)) in buf[..n].iter_mut().zip(x).enumerate() {
            match conv(x) {
                Some(c) => *b = c,
                None => {
                    let name = variable(ty, v[i]).map_or("?", |v| v.name);
                    return error(
                        &mut h.inst,
                        fname,
                        &format!("{name}: the value is out of the range of its type"),
                    );
                }
            }
        }
        let s = core(&mut h.inst, &vr2[..n], &buf[..n]);
        if s >= Status::Error {
            return s;
        }
        status = status.max(s);
    }
    status
}

macro_rules! getter {
    ($export:literal, $fn:ident, $t:ty, $ty:expr, $c:ty, $core:expr, $conv:expr) => {
        #[unsafe(export_name = $export)]
        pub unsafe extern "C" fn $fn(
            c: Fmi3Instance,
            vr: *const ValueReference,
            nvr: usize,
            values: *mut $t,
            nvalues: usize,
        ) -> Fmi3Status {
            unsafe {
                with(c, $export, |h| {
                    if let Err(s) = counts(&mut h.inst, $export, nvr, nvalues) {
                        return s;
                    }
                    let (Some(vr), Some(out)) = (slice(vr, nvr), slice_mut(values, nvalues)) else {
                        return null_error(&mut h.inst, $export, "valueReferences or values");
                    };
                    get_chunked::<$c, $t>(h, $export, $ty, vr, out, $core, $conv)
                })
            }
        }
    };
}

macro_rules! setter {
    ($export:literal, $fn:ident, $t:ty, $ty:expr, $c:ty, $core:expr, $conv:expr) => {
        #[unsafe(export_name = $export)]
        pub unsafe extern "C" fn $fn(
            c: Fmi3Instance,
            vr: *const ValueReference,
            nvr: usize,
            values: *const $t,
            nvalues: usize,
        ) -> Fmi3Status {
            unsafe {
                with(c, $export, |h| {
                    if let Err(s) = counts(&mut h.inst, $export, nvr, nvalues) {
                        return s;
                    }
                    let (Some(vr), Some(v)) = (slice(vr, nvr), slice(values, nvalues)) else {
                        return null_error(&mut h.inst, $export, "valueReferences or values");
                    };
                    set_chunked::<$c, $t>(h, $export, $ty, vr, v, $core, $conv)
                })
            }
        }
    };
}

/// `fmi3GetFloat64`: the Float64 variables of the core, and the independent variable `time`
/// (FMI 3.0 only, value reference [`FMI3_TIME_VR`]).
#[unsafe(export_name = "fmi3GetFloat64")]
pub unsafe extern "C" fn fmi3_get_float64(
    c: Fmi3Instance,
    vr: *const ValueReference,
    nvr: usize,
    values: *mut f64,
    nvalues: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetFloat64";
    unsafe {
        with(c, F, |h| {
            let Some(vr) = slice(vr, nvr) else {
                return null_error(&mut h.inst, F, "valueReferences");
            };
            let arrays = match float64_counts(h, F, vr, nvalues) {
                Ok(a) => a,
                Err(s) => return s,
            };
            let Some(out) = slice_mut(values, nvalues) else {
                return null_error(&mut h.inst, F, "values");
            };
            if arrays {
                return get_float64_each(h, vr, out);
            }
            if !vr.contains(&FMI3_TIME_VR) {
                return get_chunked::<f64, f64>(
                    h,
                    F,
                    Fmi3Type::Float64,
                    vr,
                    out,
                    Instance::get_real,
                    |x| x,
                );
            }
            // With the time among them: one by one (the state check is the core's).
            let mut status = h.inst.get_real(&[], &mut []);
            for (v, o) in vr.iter().zip(out.iter_mut()) {
                if status >= Status::Error {
                    break;
                }
                status = status.max(if *v == FMI3_TIME_VR {
                    *o = h.inst.last_successful_time();
                    Status::Ok
                } else {
                    get_chunked::<f64, f64>(
                        h,
                        F,
                        Fmi3Type::Float64,
                        std::slice::from_ref(v),
                        std::slice::from_mut(o),
                        Instance::get_real,
                        |x| x,
                    )
                });
            }
            status
        })
    }
}

/// `fmi3GetFloat64` one value reference at a time, arrays and the time among them.
fn get_float64_each(h: &mut Handle, vrs: &[u32], out: &mut [f64]) -> Status {
    const F: &str = "fmi3GetFloat64";
    // The state check is the core's.
    let mut status = h.inst.get_real(&[], &mut []);
    let mut at = 0;
    for &v in vrs {
        if status >= Status::Error {
            break;
        }
        let s = if v == FMI3_TIME_VR {
            out[at] = h.inst.last_successful_time();
            at += 1;
            Status::Ok
        } else if let Some(var) = array_variable(v) {
            let n = var.elements();
            let s = h.inst.get_array(var, &mut out[at..at + n]);
            at += n;
            s
        } else {
            at += 1;
            get_chunked::<f64, f64>(
                h,
                F,
                Fmi3Type::Float64,
                std::slice::from_ref(&v),
                &mut out[at - 1..at],
                Instance::get_real,
                |x| x,
            )
        };
        status = status.max(s);
    }
    status
}

/// `fmi3SetFloat64` one value reference at a time, with arrays among them.
fn set_float64_each(h: &mut Handle, vrs: &[u32], values: &[f64]) -> Status {
    const F: &str = "fmi3SetFloat64";
    let mut status = Status::Ok;
    let mut at = 0;
    for &v in vrs {
        let s = if let Some(var) = array_variable(v) {
            let n = var.elements();
            let s = h.inst.set_array(var, &values[at..at + n]);
            at += n;
            s
        } else {
            at += 1;
            set_chunked::<f64, f64>(
                h,
                F,
                Fmi3Type::Float64,
                std::slice::from_ref(&v),
                &values[at - 1..at],
                Instance::set_real,
                Some,
            )
        };
        if s >= Status::Error {
            return s;
        }
        status = status.max(s);
    }
    status
}

/// `fmi3SetFloat64`: the Float64 variables of the core and the array input
/// `mpc.preview.vehicle` (FMI 3.0 only, every element in `values`, row-major).
#[unsafe(export_name = "fmi3SetFloat64")]
pub unsafe extern "C" fn fmi3_set_float64(
    c: Fmi3Instance,
    vr: *const ValueReference,
    nvr: usize,
    values: *const f64,
    nvalues: usize,
) -> Fmi3Status {
    const F: &str = "fmi3SetFloat64";
    unsafe {
        with(c, F, |h| {
            let Some(vr) = slice(vr, nvr) else {
                return null_error(&mut h.inst, F, "valueReferences");
            };
            let arrays = match float64_counts(h, F, vr, nvalues) {
                Ok(a) => a,
                Err(s) => return s,
            };
            let Some(v) = slice(values, nvalues) else {
                return null_error(&mut h.inst, F, "values");
            };
            if arrays {
                return set_float64_each(h, vr, v);
            }
            set_chunked::<f64, f64>(h, F, Fmi3Type::Float64, vr, v, Instance::set_real, Some)
        })
    }
}

/// `fmi3GetString`: the strings stay valid until the next `fmi3GetString` of the instance.
#[unsafe(export_name = "fmi3GetString")]
pub unsafe extern "C" fn fmi3_get_string(
    c: Fmi3Instance,
    vr: *const ValueReference,
    nvr: usize,
    values: *mut *const c_char,
    nvalues: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetString";
    unsafe {
        with(c, F, |h| {
            if let Err(s) = counts(&mut h.inst, F, nvr, nvalues) {
                return s;
            }
            let (Some(vr), Some(out)) = (slice(vr, nvr), slice_mut(values, nvalues)) else {
                return null_error(&mut h.inst, F, "valueReferences or values");
            };
            let mut vr2 = Vec::with_capacity(vr.len());
            for &v in vr {
                match variable(Fmi3Type::String, v) {
                    Ok(var) => vr2.push(var.vr),
                    Err(why) => return error(&mut h.inst, F, &why),
                }
            }
            match h.inst.get_string(&vr2) {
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

/// `fmi3SetString`: NULL, non-UTF-8 and overlong values are refused by the core.
#[unsafe(export_name = "fmi3SetString")]
pub unsafe extern "C" fn fmi3_set_string(
    c: Fmi3Instance,
    vr: *const ValueReference,
    nvr: usize,
    values: *const *const c_char,
    nvalues: usize,
) -> Fmi3Status {
    const F: &str = "fmi3SetString";
    unsafe {
        with(c, F, |h| {
            if let Err(s) = counts(&mut h.inst, F, nvr, nvalues) {
                return s;
            }
            let (Some(vr), Some(ptrs)) = (slice(vr, nvr), slice(values, nvalues)) else {
                return null_error(&mut h.inst, F, "valueReferences or values");
            };
            let mut vr2 = Vec::with_capacity(vr.len());
            for &v in vr {
                match variable(Fmi3Type::String, v) {
                    Ok(var) => vr2.push(var.vr),
                    Err(why) => return error(&mut h.inst, F, &why),
                }
            }
            let values: Vec<Option<&[u8]>> = ptrs.iter().map(|&p| bytes(p)).collect();
            h.inst.set_string(&vr2, &values)
        })
    }
}

getter!(
    "fmi3GetInt32",
    fmi3_get_int32,
    i32,
    Fmi3Type::Int32,
    i32,
    Instance::get_integer,
    |x| x
);
getter!(
    "fmi3GetInt64",
    fmi3_get_int64,
    i64,
    Fmi3Type::Int64,
    i32,
    Instance::get_integer,
    i64::from
);
getter!(
    "fmi3GetBoolean",
    fmi3_get_boolean,
    Fmi3Boolean,
    Fmi3Type::Boolean,
    i32,
    Instance::get_boolean,
    |x| u8::from(x != 0)
);
setter!(
    "fmi3SetInt32",
    fmi3_set_int32,
    i32,
    Fmi3Type::Int32,
    i32,
    Instance::set_integer,
    Some
);
setter!(
    "fmi3SetInt64",
    fmi3_set_int64,
    i64,
    Fmi3Type::Int64,
    i32,
    Instance::set_integer,
    |x| i32::try_from(x).ok()
);
setter!(
    "fmi3SetBoolean",
    fmi3_set_boolean,
    Fmi3Boolean,
    Fmi3Type::Boolean,
    i32,
    Instance::set_boolean,
    |x| Some(i32::from(x != 0))
);

/// The types this FMU has no variables of: any value reference is refused, naming it.
fn none_of_type(h: &mut Handle, fname: &str, ty: &'static str, vrs: &[u32]) -> Status {
    let mut scratch = [0u32; 1];
    for &vr in vrs {
        if let Err(s) = translate(&mut h.inst, fname, Fmi3Type::Other(ty), &[vr], &mut scratch) {
            return s;
        }
    }
    Status::Ok
}

macro_rules! no_variables {
    ($($export:literal $fn:ident $ptr:ty, $ty:literal;)*) => {$(
        #[unsafe(export_name = $export)]
        pub unsafe extern "C" fn $fn(
            c: Fmi3Instance,
            vr: *const ValueReference,
            nvr: usize,
            _values: $ptr,
            nvalues: usize,
        ) -> Fmi3Status {
            unsafe {
                with(c, $export, |h| {
                    if let Err(s) = counts(&mut h.inst, $export, nvr, nvalues) {
                        return s;
                    }
                    let Some(vr) = slice(vr, nvr) else {
                        return null_error(&mut h.inst, $export, "valueReferences");
                    };
                    none_of_type(h, $export, $ty, vr)
                })
            }
        }
    )*};
}

no_variables! {
    "fmi3GetFloat32" fmi3_get_float32 *mut f32, "Float32";
    "fmi3GetInt8" fmi3_get_int8 *mut i8, "Int8";
    "fmi3GetUInt8" fmi3_get_uint8 *mut u8, "UInt8";
    "fmi3GetInt16" fmi3_get_int16 *mut i16, "Int16";
    "fmi3GetUInt16" fmi3_get_uint16 *mut u16, "UInt16";
    "fmi3GetUInt32" fmi3_get_uint32 *mut u32, "UInt32";
    "fmi3GetUInt64" fmi3_get_uint64 *mut u64, "UInt64";
    "fmi3SetFloat32" fmi3_set_float32 *const f32, "Float32";
    "fmi3SetInt8" fmi3_set_int8 *const i8, "Int8";
    "fmi3SetUInt8" fmi3_set_uint8 *const u8, "UInt8";
    "fmi3SetInt16" fmi3_set_int16 *const i16, "Int16";
    "fmi3SetUInt16" fmi3_set_uint16 *const u16, "UInt16";
    "fmi3SetUInt32" fmi3_set_uint32 *const u32, "UInt32";
    "fmi3SetUInt64" fmi3_set_uint64 *const u64, "UInt64";
}

#[unsafe(export_name = "fmi3GetBinary")]
pub unsafe extern "C" fn fmi3_get_binary(
    c: Fmi3Instance,
    vr: *const ValueReference,
    nvr: usize,
    _sizes: *mut usize,
    _values: *mut *const u8,
    nvalues: usize,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3GetBinary", |h| {
            if let Err(s) = counts(&mut h.inst, "fmi3GetBinary", nvr, nvalues) {
                return s;
            }
            let Some(vr) = slice(vr, nvr) else {
                return null_error(&mut h.inst, "fmi3GetBinary", "valueReferences");
            };
            none_of_type(h, "fmi3GetBinary", "Binary", vr)
        })
    }
}

#[unsafe(export_name = "fmi3SetBinary")]
pub unsafe extern "C" fn fmi3_set_binary(
    c: Fmi3Instance,
    vr: *const ValueReference,
    nvr: usize,
    _sizes: *const usize,
    _values: *const *const u8,
    nvalues: usize,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3SetBinary", |h| {
            if let Err(s) = counts(&mut h.inst, "fmi3SetBinary", nvr, nvalues) {
                return s;
            }
            let Some(vr) = slice(vr, nvr) else {
                return null_error(&mut h.inst, "fmi3SetBinary", "valueReferences");
            };
            none_of_type(h, "fmi3SetBinary", "Binary", vr)
        })
    }
}

macro_rules! clock_functions {
    ($($export:literal $fn:ident ($($arg:ident: $t:ty),*);)*) => {$(
        #[unsafe(export_name = $export)]
        pub unsafe extern "C" fn $fn(
            c: Fmi3Instance,
            vr: *const ValueReference,
            nvr: usize,
            $($arg: $t),*
        ) -> Fmi3Status {
            $(let _ = $arg;)*
            unsafe {
                with(c, $export, |h| {
                    let Some(vr) = slice(vr, nvr) else {
                        return null_error(&mut h.inst, $export, "valueReferences");
                    };
                    none_of_type(h, $export, "Clock", vr)
                })
            }
        }
    )*};
}

clock_functions! {
    "fmi3GetClock" fmi3_get_clock (values: *mut Fmi3Boolean);
    "fmi3SetClock" fmi3_set_clock (values: *const Fmi3Boolean);
    "fmi3GetIntervalDecimal" fmi3_get_interval_decimal (intervals: *mut f64, qualifiers: *mut c_int);
    "fmi3GetIntervalFraction" fmi3_get_interval_fraction (counters: *mut u64, resolutions: *mut u64, qualifiers: *mut c_int);
    "fmi3GetShiftDecimal" fmi3_get_shift_decimal (shifts: *mut f64);
    "fmi3GetShiftFraction" fmi3_get_shift_fraction (counters: *mut u64, resolutions: *mut u64);
    "fmi3SetIntervalDecimal" fmi3_set_interval_decimal (intervals: *const f64);
    "fmi3SetIntervalFraction" fmi3_set_interval_fraction (counters: *const u64, resolutions: *const u64);
    "fmi3SetShiftDecimal" fmi3_set_shift_decimal (shifts: *const f64);
    "fmi3SetShiftFraction" fmi3_set_shift_fraction (counters: *const u64, resolutions: *const u64);
}

// ---------------------------------------------------------------------------------------
// Dependencies: every output has none (ModelStructure dependencies=""); other variables
// are not unknowns.

fn output_or_error(h: &mut Handle, fname: &str, vr: u32) -> Result<(), Status> {
    use crate::variables::{Causality, VARIABLES};
    match VARIABLES.get(vr as usize) {
        Some(v) if v.causality == Causality::Output => Ok(()),
        Some(v) => Err(error(
            &mut h.inst,
            fname,
            &format!(
                "{} is not an output: dependencies are defined for unknowns only",
                v.name
            ),
        )),
        None => Err(error(
            &mut h.inst,
            fname,
            &format!("unknown value reference {vr}"),
        )),
    }
}

#[unsafe(export_name = "fmi3GetNumberOfVariableDependencies")]
pub unsafe extern "C" fn fmi3_get_number_of_variable_dependencies(
    c: Fmi3Instance,
    vr: ValueReference,
    n: *mut usize,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3GetNumberOfVariableDependencies", |h| {
            if n.is_null() {
                return null_error(
                    &mut h.inst,
                    "fmi3GetNumberOfVariableDependencies",
                    "nDependencies",
                );
            }
            if let Err(s) = output_or_error(h, "fmi3GetNumberOfVariableDependencies", vr) {
                return s;
            }
            // SAFETY: non-NULL pointer to the importer's size_t.
            *n = 0;
            Status::Ok
        })
    }
}

#[unsafe(export_name = "fmi3GetVariableDependencies")]
pub unsafe extern "C" fn fmi3_get_variable_dependencies(
    c: Fmi3Instance,
    dependent: ValueReference,
    _element_indices_of_dependent: *mut usize,
    _independents: *mut ValueReference,
    _element_indices_of_independents: *mut usize,
    _dependency_kinds: *mut c_int,
    n: usize,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3GetVariableDependencies", |h| {
            if let Err(s) = output_or_error(h, "fmi3GetVariableDependencies", dependent) {
                return s;
            }
            if n != 0 {
                return error(
                    &mut h.inst,
                    "fmi3GetVariableDependencies",
                    &format!("nDependencies = {n}, but the output has 0 dependencies"),
                );
            }
            Status::Ok
        })
    }
}

// ---------------------------------------------------------------------------------------
// FMU state: an fmi3FMUState is the address of a state the instance owns, only ever
// compared with the instance's own states, never dereferenced.

#[unsafe(export_name = "fmi3GetFMUState")]
pub unsafe extern "C" fn fmi3_get_fmu_state(
    c: Fmi3Instance,
    state: *mut *mut c_void,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3GetFMUState", |h| {
            if state.is_null() {
                return null_error(&mut h.inst, "fmi3GetFMUState", "FMUState");
            }
            // SAFETY: non-NULL; the importer passes a pointer to an fmi3FMUState variable.
            match h.inst.get_fmu_state(*state as usize) {
                Ok(id) => {
                    *state = id as *mut c_void;
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

#[unsafe(export_name = "fmi3SetFMUState")]
pub unsafe extern "C" fn fmi3_set_fmu_state(c: Fmi3Instance, state: *mut c_void) -> Fmi3Status {
    unsafe {
        with(c, "fmi3SetFMUState", |h| {
            h.inst.set_fmu_state(state as usize)
        })
    }
}

#[unsafe(export_name = "fmi3FreeFMUState")]
pub unsafe extern "C" fn fmi3_free_fmu_state(
    c: Fmi3Instance,
    state: *mut *mut c_void,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3FreeFMUState", |h| {
            if state.is_null() {
                return null_error(&mut h.inst, "fmi3FreeFMUState", "FMUState");
            }
            // FMI 3.0: freeing a NULL state is a no-op.
            if (*state).is_null() {
                return Status::Ok;
            }
            let s = h.inst.free_fmu_state(*state as usize);
            if s == Status::Ok {
                *state = std::ptr::null_mut();
            }
            s
        })
    }
}

#[unsafe(export_name = "fmi3SerializedFMUStateSize")]
pub unsafe extern "C" fn fmi3_serialized_fmu_state_size(
    c: Fmi3Instance,
    state: *mut c_void,
    size: *mut usize,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3SerializedFMUStateSize", |h| {
            if size.is_null() {
                return null_error(&mut h.inst, "fmi3SerializedFMUStateSize", "size");
            }
            match h.inst.serialized_fmu_state_size(state as usize) {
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

#[unsafe(export_name = "fmi3SerializeFMUState")]
pub unsafe extern "C" fn fmi3_serialize_fmu_state(
    c: Fmi3Instance,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3SerializeFMUState", |h| {
            let Some(out) = slice_mut(bytes, size) else {
                return null_error(&mut h.inst, "fmi3SerializeFMUState", "serializedState");
            };
            h.inst.serialize_fmu_state(state as usize, out)
        })
    }
}

#[unsafe(export_name = "fmi3DeserializeFMUState")]
pub unsafe extern "C" fn fmi3_deserialize_fmu_state(
    c: Fmi3Instance,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3DeserializeFMUState", |h| {
            if state.is_null() {
                return null_error(&mut h.inst, "fmi3DeserializeFMUState", "FMUState");
            }
            let Some(input) = slice(bytes, size) else {
                return null_error(&mut h.inst, "fmi3DeserializeFMUState", "serializedState");
            };
            // SAFETY: non-NULL pointer to the importer's fmi3FMUState variable; its value is
            // only compared with this instance's states.
            match h.inst.deserialize_fmu_state(*state as usize, input) {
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
// Not offered: derivatives, events, step-mode entry (there is no event mode), and the
// functions of Model Exchange and Scheduled Execution (exported because importers such as
// fmpy resolve every FMI 3.0 function when they load the library)

/// Why a model-exchange function is refused: no instance of this FMU is a model-exchange one.
const ME: &str = "this instance is a co-simulation one (Model Exchange is not offered)";

macro_rules! unsupported {
    ($($export:literal $fn:ident ($($arg:ident: $t:ty),*) $call:expr, $why:expr;)*) => {$(
        #[unsafe(export_name = $export)]
        pub unsafe extern "C" fn $fn(c: Fmi3Instance, $($arg: $t),*) -> Fmi3Status {
            $(let _ = $arg;)*
            unsafe { with(c, $export, |h| h.inst.unsupported($call, $export, $why)) }
        }
    )*};
}

unsupported! {
    "fmi3GetDirectionalDerivative" fmi3_get_directional_derivative (
        unknowns: *const ValueReference, n_unknowns: usize, knowns: *const ValueReference,
        n_knowns: usize, seed: *const f64, n_seed: usize, sensitivity: *mut f64,
        n_sensitivity: usize
    ) Call::GetDirectionalDerivative, "providesDirectionalDerivatives is false";
    "fmi3GetAdjointDerivative" fmi3_get_adjoint_derivative (
        unknowns: *const ValueReference, n_unknowns: usize, knowns: *const ValueReference,
        n_knowns: usize, seed: *const f64, n_seed: usize, sensitivity: *mut f64,
        n_sensitivity: usize
    ) Call::GetDirectionalDerivative, "providesAdjointDerivatives is false";
    "fmi3GetOutputDerivatives" fmi3_get_output_derivatives (
        vr: *const ValueReference, nvr: usize, orders: *const c_int, values: *mut f64,
        nvalues: usize
    ) Call::GetRealOutputDerivatives, "maxOutputDerivativeOrder is 0";
    "fmi3EnterEventMode" fmi3_enter_event_mode () Call::Get, "hasEventMode is false";
    "fmi3ActivateModelPartition" fmi3_activate_model_partition (
        clock_reference: ValueReference, activation_time: f64
    ) Call::Get, "this instance is a co-simulation one (no Scheduled Execution)";
    "fmi3EnterContinuousTimeMode" fmi3_enter_continuous_time_mode () Call::Get, ME;
    "fmi3CompletedIntegratorStep" fmi3_completed_integrator_step (
        no_prior: Fmi3Boolean, enter_event_mode: *mut Fmi3Boolean, terminate: *mut Fmi3Boolean
    ) Call::Get, ME;
    "fmi3SetTime" fmi3_set_time (time: f64) Call::Get, ME;
    "fmi3SetContinuousStates" fmi3_set_continuous_states (x: *const f64, nx: usize) Call::Get, ME;
    "fmi3GetContinuousStateDerivatives" fmi3_get_continuous_state_derivatives (
        dx: *mut f64, nx: usize
    ) Call::Get, ME;
    "fmi3GetEventIndicators" fmi3_get_event_indicators (z: *mut f64, nz: usize) Call::Get, ME;
    "fmi3GetContinuousStates" fmi3_get_continuous_states (x: *mut f64, nx: usize) Call::Get, ME;
    "fmi3GetNominalsOfContinuousStates" fmi3_get_nominals_of_continuous_states (
        nominals: *mut f64, nx: usize
    ) Call::Get, ME;
    "fmi3GetNumberOfEventIndicators" fmi3_get_number_of_event_indicators (n: *mut usize) Call::Get, ME;
    "fmi3GetNumberOfContinuousStates" fmi3_get_number_of_continuous_states (n: *mut usize) Call::Get, ME;
    "fmi3EnterStepMode" fmi3_enter_step_mode () Call::Get,
        "hasEventMode is false: fmi3ExitInitializationMode enters Step Mode";
    "fmi3EvaluateDiscreteStates" fmi3_evaluate_discrete_states () Call::Get,
        "providesEvaluateDiscreteStates is false";
    "fmi3UpdateDiscreteStates" fmi3_update_discrete_states (
        discrete_states_need_update: *mut Fmi3Boolean, terminate: *mut Fmi3Boolean,
        nominals_changed: *mut Fmi3Boolean, values_changed: *mut Fmi3Boolean,
        next_event_time_defined: *mut Fmi3Boolean, next_event_time: *mut f64
    ) Call::Get, "hasEventMode is false";
}

// ---------------------------------------------------------------------------------------
// Stepping

#[unsafe(export_name = "fmi3DoStep")]
pub unsafe extern "C" fn fmi3_do_step(
    c: Fmi3Instance,
    t: f64,
    step: f64,
    _no_prior: Fmi3Boolean,
    event_handling_needed: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    early_return: *mut Fmi3Boolean,
    last_successful_time: *mut f64,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3DoStep", |h| {
            if event_handling_needed.is_null()
                || terminate_simulation.is_null()
                || early_return.is_null()
                || last_successful_time.is_null()
            {
                return null_error(
                    &mut h.inst,
                    "fmi3DoStep",
                    "eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime",
                );
            }
            let s = h.inst.do_step(t, step);
            // SAFETY: four non-NULL pointers to the importer's variables.
            *event_handling_needed = 0;
            *terminate_simulation = u8::from(s == Status::Fatal);
            *early_return = 0;
            *last_successful_time = h.inst.last_successful_time();
            s
        })
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::variables::{self as vars, GUID, VARIABLES};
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
