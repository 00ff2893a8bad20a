//! The value store: the values of every variable, one array per base type, indexed by the
//! (FMI 2.0, per-type) value reference; and the parameter source the pipeline is built from.

use crate::params::ParamSource;
use crate::variables::{
    self as vars, N_ARRAY_ELEMENTS, N_BOOLEAN, N_INTEGER, N_REAL, N_STRING, Slot,
};

/// The longest String value accepted (bytes of UTF-8): a path, with room to spare
/// (PATH_MAX is 4096 on Linux).
pub const MAX_STRING_BYTES: usize = 4096;

/// The values of every variable, one array per base type, indexed by value reference; the
/// elements of the FMI 3.0-only arrays in one flat store (an array's `vr` is the offset of
/// its first element).
#[derive(Clone, Debug, PartialEq)]
pub struct Values {
    pub real: [f64; N_REAL],
    pub integer: [i32; N_INTEGER],
    pub boolean: [bool; N_BOOLEAN],
    pub string: [String; N_STRING],
    pub array: [f64; N_ARRAY_ELEMENTS],
}

impl Values {
    /// The start values of modelDescription.xml ("burned in"); outputs start at 0.
    pub fn defaults() -> Self {
        let mut v = Values {
            real: [0.0; N_REAL],
            integer: [0; N_INTEGER],
            boolean: [false; N_BOOLEAN],
            string: std::array::from_fn(|_| String::new()),
            array: [0.0; N_ARRAY_ELEMENTS],
        };
        for var in vars::VARIABLES.iter() {
            let start = if var.start.is_nan() { 0.0 } else { var.start };
            match var.slot() {
                Slot::Real => v.real[var.vr as usize] = start,
                Slot::Integer => v.integer[var.vr as usize] = start as i32,
                Slot::Boolean => v.boolean[var.vr as usize] = start != 0.0,
                Slot::String => v.string[var.vr as usize] = var.start_str.to_string(),
                Slot::Array => {
                    let at = var.vr as usize;
                    v.array[at..at + var.elements()].fill(start);
                }
            }
        }
        v
    }
}

impl ParamSource for Values {
    fn real(&self, name: &str) -> f64 {
        self.real[declared(name, Slot::Real).vr as usize]
    }
    /// An Enumeration reads through its Integer alias when that is set (not 0).
    fn integer(&self, name: &str) -> i32 {
        vars::effective_integer(declared(name, Slot::Integer), &self.integer)
    }
    fn boolean(&self, name: &str) -> bool {
        self.boolean[declared(name, Slot::Boolean).vr as usize]
    }
}

fn declared(name: &str, slot: Slot) -> &'static vars::Variable {
    match vars::lookup(name) {
        Some(v) if v.slot() == slot => v,
        _ => panic!("parameter {name} ({slot:?}) is not declared in modelDescription/"),
    }
}
