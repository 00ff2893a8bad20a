//! Stepping: `fmi3DoStep`.

use super::*;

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
