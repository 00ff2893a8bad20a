//! Dependencies: every output has none (ModelStructure dependencies=""); other variables
//! are not unknowns.

use super::*;

fn output_or_error(h: &mut Handle, fname: &str, vr: u32) -> Result<(), Status> {
    use crate::variables::{Causality, VARIABLES};
    match VARIABLES.get(vr as usize) {
        Some(v) if v.causality == Causality::Output => Ok(()),
        Some(v) => Err(error(
            &mut h.inst,
            fname,
            &format!(
                "{} is not an output: dependencies are defined for unknowns only",
                v.name
            ),
        )),
        None => Err(error(
            &mut h.inst,
            fname,
            &format!("unknown value reference {vr}"),
        )),
    }
}

#[unsafe(export_name = "fmi3GetNumberOfVariableDependencies")]
pub unsafe extern "C" fn fmi3_get_number_of_variable_dependencies(
    c: Fmi3Instance,
    vr: ValueReference,
    n: *mut usize,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3GetNumberOfVariableDependencies", |h| {
            if n.is_null() {
                return null_error(
                    &mut h.inst,
                    "fmi3GetNumberOfVariableDependencies",
                    "nDependencies",
                );
            }
            if let Err(s) = output_or_error(h, "fmi3GetNumberOfVariableDependencies", vr) {
                return s;
            }
            // SAFETY: non-NULL pointer to the importer's size_t.
            *n = 0;
            Status::Ok
        })
    }
}

#[unsafe(export_name = "fmi3GetVariableDependencies")]
pub unsafe extern "C" fn fmi3_get_variable_dependencies(
    c: Fmi3Instance,
    dependent: ValueReference,
    _element_indices_of_dependent: *mut usize,
    _independents: *mut ValueReference,
    _element_indices_of_independents: *mut usize,
    _dependency_kinds: *mut c_int,
    n: usize,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3GetVariableDependencies", |h| {
            if let Err(s) = output_or_error(h, "fmi3GetVariableDependencies", dependent) {
                return s;
            }
            if n != 0 {
                return error(
                    &mut h.inst,
                    "fmi3GetVariableDependencies",
                    &format!("nDependencies = {n}, but the output has 0 dependencies"),
                );
            }
            Status::Ok
        })
    }
}
