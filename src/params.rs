//! How algorithms read their parameters, and how they report a bad one.
//!
//! Every parameter is declared once, in `modelDescription/` (name, unit, default, range,
//! source). An algorithm never sees a value reference: it reads its parameters by their
//! structured FMI name through a [`ParamSource`] when it is (re)configured, which happens in
//! `fmi2ExitInitializationMode` and at a communication point after a tunable parameter was
//! set — never inside a step.

/// Read access to parameter values by their FMI name (e.g. `"classical.translation.omega"`).
///
/// Implementations panic on a name that is not declared: that is a programming error that
/// the unit tests (which configure every algorithm from the declared defaults) catch.
pub trait ParamSource {
    /// A Real parameter, in its SI unit.
    fn real(&self, name: &str) -> f64;
    /// An Integer or Enumeration parameter.
    fn integer(&self, name: &str) -> i32;
    /// A Boolean parameter.
    fn boolean(&self, name: &str) -> bool;
}

/// A parameter value that cannot be used, with the parameter's FMI name.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// The structured name of the offending parameter (or parameters, comma-separated).
    pub name: String,
    /// Why it was refused, in words a simulator engineer understands.
    pub reason: String,
}

impl ParamError {
    pub fn new(name: impl Into<String>, reason: impl Into<String>) -> Self {
        ParamError {
            name: name.into(),
            reason: reason.into(),
        }
    }
}

impl std::fmt::Display for ParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "parameter {}: {}", self.name, self.reason)
    }
}

impl std::error::Error for ParamError {}

/// Reads a Real parameter that must be finite and strictly positive.
pub fn positive(src: &dyn ParamSource, name: &str) -> Result<f64, ParamError> {
    let v = src.real(name);
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(ParamError::new(
            name,
            format!("must be finite and > 0, got {v}"),
        ))
    }
}

/// Reads a Real parameter that must be finite and ≥ 0.
pub fn non_negative(src: &dyn ParamSource, name: &str) -> Result<f64, ParamError> {
    let v = src.real(name);
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(ParamError::new(
            name,
            format!("must be finite and >= 0, got {v}"),
        ))
    }
}

/// Reads a Real parameter that must be finite.
pub fn finite(src: &dyn ParamSource, name: &str) -> Result<f64, ParamError> {
    let v = src.real(name);
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ParamError::new(name, format!("must be finite, got {v}")))
    }
}
