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
    String,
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
/// start is 0 or 1); `start` is NaN for outputs and Strings, whose start is `start_str`.
#[derive(Clone, Copy, Debug)]
pub struct Variable {
    pub name: &'static str,
    pub vr: u32,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    pub start: f64,
    /// The start of a String variable ("" for the other types).
    pub start_str: &'static str,
    pub min: f64,
    pub max: f64,
    pub unit: &'static str,
    pub description: &'static str,
    /// The items (name, value) of an Enumeration, and of its Integer alias; empty otherwise.
    pub items: &'static [(&'static str, i32)],
    /// For the Integer alias `<name>Code` that build.rs generates for every Enumeration
    /// parameter: the value reference of that Enumeration (model.xml, "Integer aliases").
    pub alias_of: Option<u32>,
    /// The dimensions of an array (FMI 3.0 only, row-major); empty for a scalar.
    pub dimensions: &'static [usize],
    /// Declared in the FMI 3.0 description only (the arrays): no FMI 2.0 value reference;
    /// `vr` is the offset of its first element in [`Slot::Array`].
    pub fmi3_only: bool,
}

impl Variable {
    /// The array (Real, Integer/Enumeration, Boolean) the variable's value lives in.
    pub fn slot(&self) -> Slot {
        match self.kind {
            _ if !self.dimensions.is_empty() => Slot::Array,
            Kind::Real => Slot::Real,
            Kind::Integer | Kind::Enumeration => Slot::Integer,
            Kind::Boolean => Slot::Boolean,
            Kind::String => Slot::String,
        }
    }
    /// The number of values: the product of the dimensions (1 for a scalar).
    pub fn elements(&self) -> usize {
        self.dimensions.iter().product()
    }
}

/// The value stores of an instance: the FMI 2.0 value-reference spaces (Real,
/// Integer/Enumeration, Boolean, String), and the elements of the FMI 3.0-only Float64
/// arrays.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    Real,
    Integer,
    Boolean,
    String,
    Array,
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
        Slot::String => &STRING_INDEX,
        // By the offset of the first element.
        Slot::Array => {
            return ARRAY_INDEX
                .iter()
                .map(|&i| &VARIABLES[i as usize])
                .find(|v| v.vr == vr);
        }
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
            (Slot::String, N_STRING),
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
    fn the_preview_array_has_the_shape_of_the_preview() {
        let v = lookup(names::mpc::preview::VEHICLE).unwrap();
        assert_eq!(
            v.dimensions,
            [
                crate::preview::ARRAY_ROWS,
                crate::preview::ARRAY_COLUMNS.len()
            ]
        );
        assert!(v.fmi3_only && v.slot() == Slot::Array);
        assert_eq!(v.elements(), N_ARRAY_ELEMENTS);
        assert_eq!(
            by_vr(Slot::Array, array::MPC_PREVIEW_VEHICLE).map(|x| x.name),
            Some(v.name)
        );
        // The columns are inputs of the FMU, in that order.
        for c in crate::preview::ARRAY_COLUMNS {
            assert_eq!(
                lookup(c).map(|v| v.causality),
                Some(Causality::Input),
                "{c}"
            );
        }
        let s = lookup(names::mpc::preview::FILE).unwrap();
        assert_eq!(
            (s.slot(), s.vr, s.start_str),
            (Slot::String, string::MPC_PREVIEW_FILE, "")
        );
    }

    #[test]
    fn guid_is_braced_and_in_the_description() {
        assert!(GUID.starts_with('{') && GUID.ends_with('}') && GUID.len() == 38);
        assert!(MODEL_DESCRIPTION.contains(&format!("guid=\"{GUID}\"")));
    }
}
