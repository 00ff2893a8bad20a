//! FMU state: an fmi3FMUState is the address of a state the instance owns, only ever
//! compared with the instance's own states, never dereferenced.

use super::*;

#[unsafe(export_name = "fmi3GetFMUState")]
pub unsafe extern "C" fn fmi3_get_fmu_state(
    c: Fmi3Instance,
    state: *mut *mut c_void,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3GetFMUState", |h| {
            if state.is_null() {
                return null_error(&mut h.inst, "fmi3GetFMUState", "FMUState");
            }
            // SAFETY: non-NULL; the importer passes a pointer to an fmi3FMUState variable.
            match h.inst.get_fmu_state(*state as usize) {
                Ok(id) => {
                    *state = id as *mut c_void;
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

#[unsafe(export_name = "fmi3SetFMUState")]
pub unsafe extern "C" fn fmi3_set_fmu_state(c: Fmi3Instance, state: *mut c_void) -> Fmi3Status {
    unsafe {
        with(c, "fmi3SetFMUState", |h| {
            h.inst.set_fmu_state(state as usize)
        })
    }
}

#[unsafe(export_name = "fmi3FreeFMUState")]
pub unsafe extern "C" fn fmi3_free_fmu_state(
    c: Fmi3Instance,
    state: *mut *mut c_void,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3FreeFMUState", |h| {
            if state.is_null() {
                return null_error(&mut h.inst, "fmi3FreeFMUState", "FMUState");
            }
            // FMI 3.0: freeing a NULL state is a no-op.
            if (*state).is_null() {
                return Status::Ok;
            }
            let s = h.inst.free_fmu_state(*state as usize);
            if s == Status::Ok {
                *state = std::ptr::null_mut();
            }
            s
        })
    }
}

#[unsafe(export_name = "fmi3SerializedFMUStateSize")]
pub unsafe extern "C" fn fmi3_serialized_fmu_state_size(
    c: Fmi3Instance,
    state: *mut c_void,
    size: *mut usize,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3SerializedFMUStateSize", |h| {
            if size.is_null() {
                return null_error(&mut h.inst, "fmi3SerializedFMUStateSize", "size");
            }
            match h.inst.serialized_fmu_state_size(state as usize) {
                Ok(n) => {
                    // SAFETY: non-NULL pointer to the importer's size_t.
                    *size = n;
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

#[unsafe(export_name = "fmi3SerializeFMUState")]
pub unsafe extern "C" fn fmi3_serialize_fmu_state(
    c: Fmi3Instance,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3SerializeFMUState", |h| {
            let Some(out) = slice_mut(bytes, size) else {
                return null_error(&mut h.inst, "fmi3SerializeFMUState", "serializedState");
            };
            h.inst.serialize_fmu_state(state as usize, out)
        })
    }
}

#[unsafe(export_name = "fmi3DeserializeFMUState")]
pub unsafe extern "C" fn fmi3_deserialize_fmu_state(
    c: Fmi3Instance,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3DeserializeFMUState", |h| {
            if state.is_null() {
                return null_error(&mut h.inst, "fmi3DeserializeFMUState", "FMUState");
            }
            let Some(input) = slice(bytes, size) else {
                return null_error(&mut h.inst, "fmi3DeserializeFMUState", "serializedState");
            };
            // SAFETY: non-NULL pointer to the importer's fmi3FMUState variable; its value is
            // only compared with this instance's states.
            match h.inst.deserialize_fmu_state(*state as usize, input) {
                Ok(id) => {
                    *state = id as *mut c_void;
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}
