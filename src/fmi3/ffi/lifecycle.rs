//! Inquiry, logging, life cycle: the version, debug logging, instantiation (Co-Simulation
//! only), Configuration Mode, initialisation, termination, reset and freeing.

use super::*;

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
        if unsafe { string(instance_name) } == Some(super::tests::PANIC) {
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
            super::tests::maybe_panic(&h.inst);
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
