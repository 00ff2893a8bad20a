//! The FMI 2.0 co-simulation state machine (FMI 2.0.4 §4.2.4), as one table.
//!
//! Each FMI function is allowed in the states marked in [`allowed`]; any other call logs
//! "Illegal call sequence" and returns `fmi2Error` (the Reference-FMUs policy, since the
//! standard leaves such calls undefined). `stepInProgress` never occurs: `fmi2DoStep` is
//! synchronous.

/// The states of an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    /// After any `fmi2Error`: only reading, state handling, `fmi2Reset` and freeing remain.
    Error,
    /// After `fmi2Fatal`: nothing but `fmi2FreeInstance`.
    Fatal,
}

/// The FMI functions that depend on the state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    GetFmuState,
    SetFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
}

use Call as C;
use ModelState as S;

const ALL_BUT_FATAL: &[ModelState] = &[
    S::Instantiated,
    S::InitializationMode,
    S::StepComplete,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
];
const READABLE: &[ModelState] = &[
    S::InitializationMode,
    S::StepComplete,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
];

/// The states in which `call` is allowed: the table of FMI 2.0.4 §4.2.4 (conditions on
/// individual variables, such as which may be set when, are checked by the caller).
pub fn allowed(call: Call) -> &'static [ModelState] {
    match call {
        C::SetDebugLogging | C::Reset | C::SetFmuState => ALL_BUT_FATAL,
        C::SetupExperiment | C::EnterInitializationMode => &[S::Instantiated],
        C::ExitInitializationMode => &[S::InitializationMode],
        C::Terminate => &[S::StepComplete, S::StepFailed],
        C::Get | C::GetDirectionalDerivative => READABLE,
        C::Set | C::SetRealInputDerivatives => {
            &[S::Instantiated, S::InitializationMode, S::StepComplete]
        }
        C::GetFmuState => ALL_BUT_FATAL,
        C::GetRealOutputDerivatives => &[
            S::StepComplete,
            S::StepFailed,
            S::StepCanceled,
            S::Terminated,
            S::Error,
        ],
        C::DoStep => &[S::StepComplete],
        // Only in stepInProgress, which a synchronous FMU never enters.
        C::CancelStep => &[],
        C::GetStatus => &[S::StepComplete, S::StepFailed, S::Terminated],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nothing_but_free_after_fatal() {
        for call in [
            C::SetDebugLogging,
            C::Reset,
            C::Get,
            C::Set,
            C::DoStep,
            C::GetFmuState,
            C::SetFmuState,
            C::GetStatus,
        ] {
            assert!(!allowed(call).contains(&S::Fatal), "{call:?}");
        }
    }

    #[test]
    fn terminate_is_refused_after_an_error() {
        assert!(!allowed(C::Terminate).contains(&S::Error));
        assert!(allowed(C::Reset).contains(&S::Error));
    }

    #[test]
    fn get_is_refused_before_initialization_mode() {
        assert!(!allowed(C::Get).contains(&S::Instantiated));
        assert!(allowed(C::Get).contains(&S::InitializationMode));
    }
}
