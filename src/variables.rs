//! The FMU's variables: the table `build.rs` generates from `modelDescription/`.
//!
//! Value references are assigned per base type in declaration order, so each type's values
//! live in one flat array indexed by value reference (see `fmi2::Values`).

/// The base type of a variable as the FMI functions see it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Enumeration,
    Boolean,
}

/// FMI 2.0 causality (only those this FMU uses).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

/// FMI 2.0 variability (only those this FMU uses).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// One declared variable. Start, min and max are stored as f64 for every type (a Boolean's
/// start is 0 or 1); `start` is NaN for outputs.
#[derive(Clone, Copy, Debug)]
pub struct Variable {
    pub name: &'static str,
    pub vr: u32,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    pub start: f64,
    pub min: f64,
    pub max: f64,
    pub unit: &'static str,
    pub description: &'static str,
    /// The items (name, value) of an Enumeration, and of its Integer alias; empty otherwise.
    pub items: &'static [(&'static str, i32)],
    /// For the Integer alias `<name>Code` that build.rs generates for every Enumeration
    /// parameter: the value reference of that Enumeration (model.xml, "Integer aliases").
    pub alias_of: Option<u32>,
}

impl Variable {
    /// The array (Real, Integer/Enumeration, Boolean) the variable's value lives in.
    pub fn slot(&self) -> Slot {
        match self.kind {
            Kind::Real => Slot::Real,
            Kind::Integer | Kind::Enumeration => Slot::Integer,
            Kind::Boolean => Slot::Boolean,
        }
    }
}

/// The three value arrays of an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    Real,
    Integer,
    Boolean,
}

include!(concat!(env!("OUT_DIR"), "/variables.rs"));

/// The Integer alias of the Enumeration with value reference `vr`, if it has one.
pub fn alias_of_enumeration(vr: u32) -> Option<&'static Variable> {
    VARIABLES.iter().find(|v| v.alias_of == Some(vr))
}

/// The value an Enumeration (or Integer) parameter takes effect with, given the Integer
/// values by value reference: the alias's value when it is not 0, else the variable's own
/// (model.xml, "Integer aliases"). The rule is independent of the order of the set calls.
pub fn effective_integer(var: &Variable, integer: &[i32]) -> i32 {
    match alias_of_enumeration(var.vr) {
        Some(a) if var.kind == Kind::Enumeration && integer[a.vr as usize] != 0 => {
            integer[a.vr as usize]
        }
        _ => integer[var.vr as usize],
    }
}

/// The variable of a structured name, or `None`.
pub fn lookup(name: &str) -> Option<&'static Variable> {
    VARIABLES.iter().find(|v| v.name == name)
}

/// The variable of a value reference in one slot, or `None` (constant time).
pub fn by_vr(slot: Slot, vr: u32) -> Option<&'static Variable> {
    let table: &[u16] = match slot {
        Slot::Real => &REAL_INDEX,
        Slot::Integer => &INTEGER_INDEX,
        Slot::Boolean => &BOOLEAN_INDEX,
    };
    table.get(vr as usize).map(|&i| &VARIABLES[i as usize])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_are_dense_per_slot() {
        for (slot, n) in [
            (Slot::Real, N_REAL),
            (Slot::Integer, N_INTEGER),
            (Slot::Boolean, N_BOOLEAN),
        ] {
            for vr in 0..n as u32 {
                let v = by_vr(slot, vr).unwrap();
                assert_eq!((v.slot(), v.vr), (slot, vr));
            }
            assert!(by_vr(slot, n as u32).is_none());
        }
    }

    #[test]
    fn generated_constants_match_the_table() {
        assert_eq!(
            lookup("vehicle.acceleration.x").unwrap().vr,
            real::VEHICLE_ACCELERATION_X
        );
        assert_eq!(lookup("algorithm").unwrap().vr, integer::ALGORITHM);
        assert_eq!(
            lookup("status.limited").unwrap().vr,
            boolean::STATUS_LIMITED
        );
    }

    #[test]
    fn guid_is_braced_and_in_the_description() {
        assert!(GUID.starts_with('{') && GUID.ends_with('}') && GUID.len() == 38);
        assert!(MODEL_DESCRIPTION.contains(&format!("guid=\"{GUID}\"")));
    }
}
