//! What the FMI 3.0 skin translates: the core's function names in messages, and value
//! references.

use crate::variables::{FMI3_TIME_VR, Kind, VARIABLES, Variable};

/// The core names its calls as FMI 2.0 does; an FMI 3.0 importer reads them under their
/// FMI 3.0 names. The leading `fmi2Xxx:` of a message becomes the FMI 3.0 function being
/// called (`current`); other names follow this table, then `fmi2` → `fmi3`.
const RENAMES: &[(&str, &str)] = &[
    ("fmi2SetupExperiment", "fmi3EnterInitializationMode"),
    ("fmi2Instantiate", "fmi3InstantiateCoSimulation"),
    ("fmi2GetReal", "fmi3GetFloat64"),
    ("fmi2SetReal", "fmi3SetFloat64"),
    ("fmi2GetInteger", "fmi3GetInt32/fmi3GetInt64"),
    ("fmi2SetInteger", "fmi3SetInt32/fmi3SetInt64"),
    ("fmi2GetString", "fmi3GetString"),
    ("fmi2SetString", "fmi3SetString"),
    ("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState"),
    ("FMUstate", "FMUState"),
    ("fmi2", "fmi3"),
];

/// The message `msg` of the core as the FMI 3.0 function `current` reports it.
pub fn fmi3_message(current: &str, msg: &str) -> String {
    let mut s = match msg.split_once(": ") {
        Some((head, rest)) if head.starts_with("fmi2") && !head.contains(' ') => {
            format!("{current}: {rest}")
        }
        _ => msg.to_string(),
    };
    for (from, to) in RENAMES {
        if s.contains(from) {
            s = s.replace(from, to);
        }
    }
    s
}

/// The FMI 3.0 type functions and the base type of the variables they reach.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi3Type {
    Float64,
    Int32,
    Int64,
    Boolean,
    String,
    /// Float32, (U)Int8/16, UInt32/64, Binary, Clock: this FMU has none.
    Other(&'static str),
}

impl Fmi3Type {
    pub fn name(self) -> &'static str {
        match self {
            Fmi3Type::Float64 => "Float64",
            Fmi3Type::Int32 => "Int32",
            Fmi3Type::Int64 => "Int64 (Enumeration)",
            Fmi3Type::Boolean => "Boolean",
            Fmi3Type::String => "String",
            Fmi3Type::Other(n) => n,
        }
    }
    fn reaches(self, kind: Kind) -> bool {
        matches!(
            (self, kind),
            (Fmi3Type::Float64, Kind::Real)
                | (Fmi3Type::Int32, Kind::Integer)
                | (Fmi3Type::Int64, Kind::Enumeration)
                | (Fmi3Type::Boolean, Kind::Boolean)
                | (Fmi3Type::String, Kind::String)
        )
    }
}

/// The variable of an FMI 3.0 value reference reached by a function of type `ty`, or the
/// message why not.
pub fn variable(ty: Fmi3Type, vr: u32) -> Result<&'static Variable, String> {
    match VARIABLES.get(vr as usize) {
        Some(v) if ty.reaches(v.kind) => Ok(v),
        None if vr == FMI3_TIME_VR => Err(format!(
            "value reference {vr} is the independent variable time: it can only be read (fmi3GetFloat64)"
        )),
        Some(v) => Err(format!(
            "value reference {vr} is {} ({:?}), not of type {}",
            v.name,
            v.kind,
            ty.name()
        )),
        None => Err(format!(
            "unknown value reference {vr} (this FMU has {} variables and time)",
            VARIABLES.len()
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::{names, real};

    #[test]
    fn core_messages_read_with_fmi3_names() {
        assert_eq!(
            fmi3_message(
                "fmi3SetFloat64",
                "fmi2SetReal: vehicle.acceleration.x = NaN is not finite"
            ),
            "fmi3SetFloat64: vehicle.acceleration.x = NaN is not finite"
        );
        assert_eq!(
            fmi3_message(
                "fmi3DoStep",
                "retuned; takes effect at the next fmi2DoStep (fmi2Error)"
            ),
            "retuned; takes effect at the next fmi3DoStep (fmi3Error)"
        );
        assert_eq!(
            fmi3_message("fmi3GetFMUState", "fmi2GetFMUstate: too many states"),
            "fmi3GetFMUState: too many states"
        );
    }

    #[test]
    fn value_references_are_declaration_indices_typed_by_function() {
        let i = VARIABLES
            .iter()
            .position(|v| v.name == names::vehicle::acceleration::X)
            .unwrap();
        let v = variable(Fmi3Type::Float64, i as u32).unwrap();
        assert_eq!(v.vr, real::VEHICLE_ACCELERATION_X);
        let alg = VARIABLES
            .iter()
            .position(|v| v.name == names::ALGORITHM)
            .unwrap() as u32;
        assert!(variable(Fmi3Type::Int64, alg).is_ok());
        let e = variable(Fmi3Type::Int32, alg).unwrap_err();
        assert!(
            e.contains("algorithm") && e.contains("not of type Int32"),
            "{e}"
        );
        assert!(
            variable(Fmi3Type::Int32, alg + 1).is_ok(),
            "algorithmCode is an Int32"
        );
        assert!(variable(Fmi3Type::Float64, VARIABLES.len() as u32).is_err());
    }
}
