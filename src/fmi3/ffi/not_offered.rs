//! Not offered: derivatives, events, step-mode entry (there is no event mode), and the
//! functions of Model Exchange and Scheduled Execution (exported because importers such as
//! fmpy resolve every FMI 3.0 function when they load the library)

use super::*;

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
