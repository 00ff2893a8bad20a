//! The helpers both FMI boundaries share (`src/fmi2/ffi.rs`, `src/fmi3/ffi/`): the instance
//! handle behind a C pointer, slices and strings from C arguments, the panic boundary and the
//! errors for NULL arguments. With the two skins, the only `unsafe` code of the crate.
//!
//! The rules they implement are written once in `src/fmi2/ffi.rs`: a NULL or foreign handle
//! is `Error`; a NULL array with a count of 0 is fine, with a count > 0 it is refused; slices
//! are built only from checked, non-NULL pointers; a panic never crosses the boundary, it is
//! logged and becomes `Fatal`.
#![allow(clippy::missing_safety_doc)]

use crate::instance::{Instance, Status};
use std::ffi::{CStr, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// A skin's instance handle: the box behind the C pointer, marked by the skin's magic
/// number (which catches stale or foreign pointers, best effort).
pub(crate) trait InstanceHandle {
    /// The skin's magic number.
    const MAGIC: u64;
    /// The magic number this handle holds (0 once freed).
    fn magic(&self) -> u64;
    /// The instance core.
    fn instance(&mut self) -> &mut Instance;
}

/// The handle behind a C pointer, or `None` for NULL or a foreign pointer.
pub(crate) unsafe fn handle<'a, H: InstanceHandle>(c: *mut c_void) -> Option<&'a mut H> {
    let h = c as *mut H;
    if h.is_null() || !(h as usize).is_multiple_of(std::mem::align_of::<H>()) {
        return None;
    }
    // SAFETY: non-NULL and aligned; a pointer from the skin's instantiation points to a live
    // handle until it is freed. Anything else is the importer's undefined behaviour; the
    // magic number makes a stale or foreign pointer likely to be caught.
    let h = unsafe { &mut *h };
    (h.magic() == H::MAGIC).then_some(h)
}

/// A slice from a C array, or `None` if it is NULL with `n > 0`.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the importer passes an array of n elements (FMI 2.0 §2.1, FMI 3.0 §2.2.6).
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// A mutable slice from a C array, or `None` if it is NULL with `n > 0`.
pub(crate) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: as for `slice`, and the importer owns the array exclusively for the call.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// A C string as UTF-8, or `None` if NULL or not UTF-8.
pub(crate) unsafe fn string<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: a non-NULL fmi2String / fmi3String is NUL-terminated (FMI 2.0 §2.1.2).
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

/// The bytes of a C string without its NUL, or `None` if NULL (UTF-8 is checked by the core).
pub(crate) unsafe fn bytes<'a>(p: *const c_char) -> Option<&'a [u8]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: a non-NULL fmi2String / fmi3String is NUL-terminated (FMI 2.0 §2.1.2).
    Some(unsafe { CStr::from_ptr(p) }.to_bytes())
}

/// The message of a caught panic.
pub(crate) fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panic".into())
}

/// Runs `body` on the handle behind `c` under the panic boundary: a NULL or foreign handle
/// is `Error`; a panic is logged (naming `fname`), puts the instance in the fatal state and
/// is `Fatal`.
pub(crate) unsafe fn with<H: InstanceHandle>(
    c: *mut c_void,
    fname: &str,
    body: impl FnOnce(&mut H) -> Status,
) -> c_int {
    let Some(h) = (unsafe { handle::<H>(c) }) else {
        return Status::Error as c_int;
    };
    match catch_unwind(AssertUnwindSafe(|| body(h))) {
        Ok(s) => s as c_int,
        Err(p) => {
            let msg = format!(
                "{fname}: internal error (panic: {}); the instance is unusable",
                panic_message(&*p)
            );
            let _ = catch_unwind(AssertUnwindSafe(|| {
                let inst = h.instance();
                inst.log(Status::Fatal, "logStatusFatal", &msg);
                inst.finish(Status::Fatal);
            }));
            Status::Fatal as c_int
        }
    }
}

/// Logs `{fname}: {what}` as an error and puts the instance in the error state.
pub(crate) fn error(inst: &mut Instance, fname: &str, what: &str) -> Status {
    let msg = format!("{fname}: {what}");
    inst.log(Status::Error, "logStatusError", &msg);
    inst.finish(Status::Error)
}

/// The error for a NULL argument: `{fname}: {what} is NULL`.
pub(crate) fn null_error(inst: &mut Instance, fname: &str, what: &str) -> Status {
    error(inst, fname, &format!("{what} is NULL"))
}
