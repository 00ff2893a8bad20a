//! The FMI 3.0 co-simulation boundary: a thin skin over the same instance core as FMI 2.0.
//!
//! - `ffi` — the exported C functions (all of FMI 3.0; those of model exchange and
//!   scheduled execution refuse), one file per section; with `fmi2/ffi.rs` and the shared
//!   helpers (`src/ffi.rs`) the only `unsafe` code of the crate;
//! - [`names`] — the FMI 3.0 names of the core's messages, and the value-reference mapping.
//!
//! What differs from FMI 2.0, and where it is handled (all in the skin):
//! - value references are unique over all types: the FMI 3.0 value reference is the
//!   declaration index of `VARIABLES`, mapped to the per-type FMI 2.0 one of the core;
//! - Float64 for Real, Int32 for Integer, Int64 for Enumeration (FMI 3.0 §2.2.6.2: the
//!   values of an Enumeration variable are get and set with `fmi3GetInt64`/`fmi3SetInt64`),
//!   `fmi3Boolean` is a C `bool` (one byte), not an `int`;
//! - `fmi3EnterInitializationMode` carries the experiment (FMI 2.0's `fmi2SetupExperiment`);
//! - `fmi3DoStep` returns its flags through pointers; this FMU has no event mode and never
//!   returns early;
//! - Configuration and Reconfiguration Mode are accepted (tunable parameters may be set in
//!   them, as in Step Mode).

#[allow(unsafe_code)]
mod ffi;
pub mod names;

/// The exported FMI 3.0 functions (fmi3Functions.h), sorted: all of them, since importers
/// (fmpy among them) resolve every function when loading the library. Those of Model
/// Exchange and Scheduled Execution return `fmi3Error` (their instantiation returns NULL).
pub const FMI3_FUNCTIONS: [&str; 75] = [
    "fmi3ActivateModelPartition",
    "fmi3CompletedIntegratorStep",
    "fmi3DeserializeFMUState",
    "fmi3DoStep",
    "fmi3EnterConfigurationMode",
    "fmi3EnterContinuousTimeMode",
    "fmi3EnterEventMode",
    "fmi3EnterInitializationMode",
    "fmi3EnterStepMode",
    "fmi3EvaluateDiscreteStates",
    "fmi3ExitConfigurationMode",
    "fmi3ExitInitializationMode",
    "fmi3FreeFMUState",
    "fmi3FreeInstance",
    "fmi3GetAdjointDerivative",
    "fmi3GetBinary",
    "fmi3GetBoolean",
    "fmi3GetClock",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetContinuousStates",
    "fmi3GetDirectionalDerivative",
    "fmi3GetEventIndicators",
    "fmi3GetFMUState",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt16",
    "fmi3GetInt32",
    "fmi3GetInt64",
    "fmi3GetInt8",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetOutputDerivatives",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3GetString",
    "fmi3GetUInt16",
    "fmi3GetUInt32",
    "fmi3GetUInt64",
    "fmi3GetUInt8",
    "fmi3GetVariableDependencies",
    "fmi3GetVersion",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateScheduledExecution",
    "fmi3Reset",
    "fmi3SerializeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SetBinary",
    "fmi3SetBoolean",
    "fmi3SetClock",
    "fmi3SetContinuousStates",
    "fmi3SetDebugLogging",
    "fmi3SetFMUState",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt16",
    "fmi3SetInt32",
    "fmi3SetInt64",
    "fmi3SetInt8",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3SetString",
    "fmi3SetTime",
    "fmi3SetUInt16",
    "fmi3SetUInt32",
    "fmi3SetUInt64",
    "fmi3SetUInt8",
    "fmi3Terminate",
    "fmi3UpdateDiscreteStates",
];
