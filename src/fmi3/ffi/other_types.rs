//! Values of the types this FMU has no variables of (Float32, the 8-, 16- and unsigned
//! integers, Binary, Clock): every value reference is refused, naming it.

use super::values::{counts, translate};
use super::*;

/// The types this FMU has no variables of: any value reference is refused, naming it.
fn none_of_type(h: &mut Handle, fname: &str, ty: &'static str, vrs: &[u32]) -> Status {
    let mut scratch = [0u32; 1];
    for &vr in vrs {
        if let Err(s) = translate(&mut h.inst, fname, Fmi3Type::Other(ty), &[vr], &mut scratch) {
            return s;
        }
    }
    Status::Ok
}

macro_rules! no_variables {
    ($($export:literal $fn:ident $ptr:ty, $ty:literal;)*) => {$(
        #[unsafe(export_name = $export)]
        pub unsafe extern "C" fn $fn(
            c: Fmi3Instance,
            vr: *const ValueReference,
            nvr: usize,
            _values: $ptr,
            nvalues: usize,
        ) -> Fmi3Status {
            unsafe {
                with(c, $export, |h| {
                    if let Err(s) = counts(&mut h.inst, $export, nvr, nvalues) {
                        return s;
                    }
                    let Some(vr) = slice(vr, nvr) else {
                        return null_error(&mut h.inst, $export, "valueReferences");
                    };
                    none_of_type(h, $export, $ty, vr)
                })
            }
        }
    )*};
}

no_variables! {
    "fmi3GetFloat32" fmi3_get_float32 *mut f32, "Float32";
    "fmi3GetInt8" fmi3_get_int8 *mut i8, "Int8";
    "fmi3GetUInt8" fmi3_get_uint8 *mut u8, "UInt8";
    "fmi3GetInt16" fmi3_get_int16 *mut i16, "Int16";
    "fmi3GetUInt16" fmi3_get_uint16 *mut u16, "UInt16";
    "fmi3GetUInt32" fmi3_get_uint32 *mut u32, "UInt32";
    "fmi3GetUInt64" fmi3_get_uint64 *mut u64, "UInt64";
    "fmi3SetFloat32" fmi3_set_float32 *const f32, "Float32";
    "fmi3SetInt8" fmi3_set_int8 *const i8, "Int8";
    "fmi3SetUInt8" fmi3_set_uint8 *const u8, "UInt8";
    "fmi3SetInt16" fmi3_set_int16 *const i16, "Int16";
    "fmi3SetUInt16" fmi3_set_uint16 *const u16, "UInt16";
    "fmi3SetUInt32" fmi3_set_uint32 *const u32, "UInt32";
    "fmi3SetUInt64" fmi3_set_uint64 *const u64, "UInt64";
}

#[unsafe(export_name = "fmi3GetBinary")]
pub unsafe extern "C" fn fmi3_get_binary(
    c: Fmi3Instance,
    vr: *const ValueReference,
    nvr: usize,
    _sizes: *mut usize,
    _values: *mut *const u8,
    nvalues: usize,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3GetBinary", |h| {
            if let Err(s) = counts(&mut h.inst, "fmi3GetBinary", nvr, nvalues) {
                return s;
            }
            let Some(vr) = slice(vr, nvr) else {
                return null_error(&mut h.inst, "fmi3GetBinary", "valueReferences");
            };
            none_of_type(h, "fmi3GetBinary", "Binary", vr)
        })
    }
}

#[unsafe(export_name = "fmi3SetBinary")]
pub unsafe extern "C" fn fmi3_set_binary(
    c: Fmi3Instance,
    vr: *const ValueReference,
    nvr: usize,
    _sizes: *const usize,
    _values: *const *const u8,
    nvalues: usize,
) -> Fmi3Status {
    unsafe {
        with(c, "fmi3SetBinary", |h| {
            if let Err(s) = counts(&mut h.inst, "fmi3SetBinary", nvr, nvalues) {
                return s;
            }
            let Some(vr) = slice(vr, nvr) else {
                return null_error(&mut h.inst, "fmi3SetBinary", "valueReferences");
            };
            none_of_type(h, "fmi3SetBinary", "Binary", vr)
        })
    }
}

macro_rules! clock_functions {
    ($($export:literal $fn:ident ($($arg:ident: $t:ty),*);)*) => {$(
        #[unsafe(export_name = $export)]
        pub unsafe extern "C" fn $fn(
            c: Fmi3Instance,
            vr: *const ValueReference,
            nvr: usize,
            $($arg: $t),*
        ) -> Fmi3Status {
            $(let _ = $arg;)*
            unsafe {
                with(c, $export, |h| {
                    let Some(vr) = slice(vr, nvr) else {
                        return null_error(&mut h.inst, $export, "valueReferences");
                    };
                    none_of_type(h, $export, "Clock", vr)
                })
            }
        }
    )*};
}

clock_functions! {
    "fmi3GetClock" fmi3_get_clock (values: *mut Fmi3Boolean);
    "fmi3SetClock" fmi3_set_clock (values: *const Fmi3Boolean);
    "fmi3GetIntervalDecimal" fmi3_get_interval_decimal (intervals: *mut f64, qualifiers: *mut c_int);
    "fmi3GetIntervalFraction" fmi3_get_interval_fraction (counters: *mut u64, resolutions: *mut u64, qualifiers: *mut c_int);
    "fmi3GetShiftDecimal" fmi3_get_shift_decimal (shifts: *mut f64);
    "fmi3GetShiftFraction" fmi3_get_shift_fraction (counters: *mut u64, resolutions: *mut u64);
    "fmi3SetIntervalDecimal" fmi3_set_interval_decimal (intervals: *const f64);
    "fmi3SetIntervalFraction" fmi3_set_interval_fraction (counters: *const u64, resolutions: *const u64);
    "fmi3SetShiftDecimal" fmi3_set_shift_decimal (shifts: *const f64);
    "fmi3SetShiftFraction" fmi3_set_shift_fraction (counters: *const u64, resolutions: *const u64);
}
