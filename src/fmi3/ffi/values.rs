//! Values: get and set of Float64 (scalars, the time and the array input), Int32, Int64
//! (Enumerations), Boolean and String, the FMI 3.0 value references translated to the core's.

use super::*;

/// How many value references the skin translates at a time (a stack buffer: no allocation).
const CHUNK: usize = 64;

/// Translates FMI 3.0 value references (`vrs`) into the core's FMI 2.0 ones (`out`).
pub(super) fn translate(
    inst: &mut Instance,
    fname: &str,
    ty: Fmi3Type,
    vrs: &[u32],
    out: &mut [u32],
) -> Result<(), Status> {
    for (o, &vr) in out.iter_mut().zip(vrs) {
        match variable(ty, vr) {
            Ok(v) => *o = v.vr,
            Err(why) => return Err(error(inst, fname, &why)),
        }
    }
    Ok(())
}

/// The check the functions of the scalar-only types make: `nValues == nValueReferences`
/// (only Float64 has an array variable, `mpc.preview.vehicle`; see [`float64_counts`]).
pub(super) fn counts(
    inst: &mut Instance,
    fname: &str,
    nvr: usize,
    nvalues: usize,
) -> Result<(), Status> {
    if nvr != nvalues {
        return Err(error(
            inst,
            fname,
            &format!(
                "nValues = {nvalues} but nValueReferences = {nvr}: every variable of this type is a scalar"
            ),
        ));
    }
    Ok(())
}

/// The array variable of an FMI 3.0 value reference, if it is one.
fn array_variable(vr: u32) -> Option<&'static crate::variables::Variable> {
    crate::variables::VARIABLES
        .get(vr as usize)
        .filter(|v| !v.dimensions.is_empty())
}

/// FMI 3.0 §2.2.6.3: `nValues` counts every element of an array variable (row-major), one
/// for a scalar. Whether one of `vrs` is an array, or the error.
fn float64_counts(
    h: &mut Handle,
    fname: &str,
    vrs: &[u32],
    nvalues: usize,
) -> Result<bool, Status> {
    let mut arrays = false;
    let mut n = 0usize;
    for &vr in vrs {
        match array_variable(vr) {
            Some(v) => {
                arrays = true;
                n += v.elements();
            }
            None => n += 1,
        }
    }
    if n != nvalues {
        return Err(error(
            &mut h.inst,
            fname,
            &format!(
                "nValues = {nvalues} but the {} value references have {n} values (an array counts each of its elements, FMI 3.0 \u{a7}2.2.6.3)",
                vrs.len()
            ),
        ));
    }
    Ok(arrays)
}

/// Gets values chunk by chunk: `core` reads FMI 2.0 value references into `C`, `conv` turns
/// them into the FMI 3.0 type `T`.
fn get_chunked<C: Copy + Default, T>(
    h: &mut Handle,
    fname: &str,
    ty: Fmi3Type,
    vrs: &[u32],
    out: &mut [T],
    core: fn(&mut Instance, &[u32], &mut [C]) -> Status,
    conv: fn(C) -> T,
) -> Status {
    let mut status = Status::Ok;
    let mut vr2 = [0u32; CHUNK];
    let mut buf = [C::default(); CHUNK];
    for (v, o) in vrs.chunks(CHUNK).zip(out.chunks_mut(CHUNK)) {
        let n = v.len();
        if let Err(s) = translate(&mut h.inst, fname, ty, v, &mut vr2[..n]) {
            return s;
        }
        let s = core(&mut h.inst, &vr2[..n], &mut buf[..n]);
        if s >= Status::Error {
            return s;
        }
        status = status.max(s);
        for (o, &b) in o.iter_mut().zip(&buf[..n]) {
            *o = conv(b);
        }
    }
    status
}

/// Sets values chunk by chunk: `conv` turns an FMI 3.0 value into the core's type (or says
/// why it cannot), `core` sets FMI 2.0 value references.
fn set_chunked<C: Copy + Default, T: Copy>(
    h: &mut Handle,
    fname: &str,
    ty: Fmi3Type,
    vrs: &[u32],
    values: &[T],
    core: fn(&mut Instance, &[u32], &[C]) -> Status,
    conv: fn(T) -> Option<C>,
) -> Status {
    let mut status = Status::Ok;
    let mut vr2 = [0u32; CHUNK];
    let mut buf = [C::default(); CHUNK];
    for (v, x) in vrs.chunks(CHUNK).zip(values.chunks(CHUNK)) {
        let n = v.len();
        if let Err(s) = translate(&mut h.inst, fname, ty, v, &mut vr2[..n]) {
            return s;
        }
        for (i, (b, &x)) in buf[..n].iter_mut().zip(x).enumerate() {
            match conv(x) {
                Some(c) => *b = c,
                None => {
                    let name = variable(ty, v[i]).map_or("?", |v| v.name);
                    return error(
                        &mut h.inst,
                        fname,
                        &format!("{name}: the value is out of the range of its type"),
                    );
                }
            }
        }
        let s = core(&mut h.inst, &vr2[..n], &buf[..n]);
        if s >= Status::Error {
            return s;
        }
        status = status.max(s);
    }
    status
}

macro_rules! getter {
    ($export:literal, $fn:ident, $t:ty, $ty:expr, $c:ty, $core:expr, $conv:expr) => {
        #[unsafe(export_name = $export)]
        pub unsafe extern "C" fn $fn(
            c: Fmi3Instance,
            vr: *const ValueReference,
            nvr: usize,
            values: *mut $t,
            nvalues: usize,
        ) -> Fmi3Status {
            unsafe {
                with(c, $export, |h| {
                    if let Err(s) = counts(&mut h.inst, $export, nvr, nvalues) {
                        return s;
                    }
                    let (Some(vr), Some(out)) = (slice(vr, nvr), slice_mut(values, nvalues)) else {
                        return null_error(&mut h.inst, $export, "valueReferences or values");
                    };
                    get_chunked::<$c, $t>(h, $export, $ty, vr, out, $core, $conv)
                })
            }
        }
    };
}

macro_rules! setter {
    ($export:literal, $fn:ident, $t:ty, $ty:expr, $c:ty, $core:expr, $conv:expr) => {
        #[unsafe(export_name = $export)]
        pub unsafe extern "C" fn $fn(
            c: Fmi3Instance,
            vr: *const ValueReference,
            nvr: usize,
            values: *const $t,
            nvalues: usize,
        ) -> Fmi3Status {
            unsafe {
                with(c, $export, |h| {
                    if let Err(s) = counts(&mut h.inst, $export, nvr, nvalues) {
                        return s;
                    }
                    let (Some(vr), Some(v)) = (slice(vr, nvr), slice(values, nvalues)) else {
                        return null_error(&mut h.inst, $export, "valueReferences or values");
                    };
                    set_chunked::<$c, $t>(h, $export, $ty, vr, v, $core, $conv)
                })
            }
        }
    };
}

/// `fmi3GetFloat64`: the Float64 variables of the core, and the independent variable `time`
/// (FMI 3.0 only, value reference [`FMI3_TIME_VR`]).
#[unsafe(export_name = "fmi3GetFloat64")]
pub unsafe extern "C" fn fmi3_get_float64(
    c: Fmi3Instance,
    vr: *const ValueReference,
    nvr: usize,
    values: *mut f64,
    nvalues: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetFloat64";
    unsafe {
        with(c, F, |h| {
            let Some(vr) = slice(vr, nvr) else {
                return null_error(&mut h.inst, F, "valueReferences");
            };
            let arrays = match float64_counts(h, F, vr, nvalues) {
                Ok(a) => a,
                Err(s) => return s,
            };
            let Some(out) = slice_mut(values, nvalues) else {
                return null_error(&mut h.inst, F, "values");
            };
            if arrays {
                return get_float64_each(h, vr, out);
            }
            if !vr.contains(&FMI3_TIME_VR) {
                return get_chunked::<f64, f64>(
                    h,
                    F,
                    Fmi3Type::Float64,
                    vr,
                    out,
                    Instance::get_real,
                    |x| x,
                );
            }
            // With the time among them: one by one (the state check is the core's).
            let mut status = h.inst.get_real(&[], &mut []);
            for (v, o) in vr.iter().zip(out.iter_mut()) {
                if status >= Status::Error {
                    break;
                }
                status = status.max(if *v == FMI3_TIME_VR {
                    *o = h.inst.last_successful_time();
                    Status::Ok
                } else {
                    get_chunked::<f64, f64>(
                        h,
                        F,
                        Fmi3Type::Float64,
                        std::slice::from_ref(v),
                        std::slice::from_mut(o),
                        Instance::get_real,
                        |x| x,
                    )
                });
            }
            status
        })
    }
}

/// `fmi3GetFloat64` one value reference at a time, arrays and the time among them.
fn get_float64_each(h: &mut Handle, vrs: &[u32], out: &mut [f64]) -> Status {
    const F: &str = "fmi3GetFloat64";
    // The state check is the core's.
    let mut status = h.inst.get_real(&[], &mut []);
    let mut at = 0;
    for &v in vrs {
        if status >= Status::Error {
            break;
        }
        let s = if v == FMI3_TIME_VR {
            out[at] = h.inst.last_successful_time();
            at += 1;
            Status::Ok
        } else if let Some(var) = array_variable(v) {
            let n = var.elements();
            let s = h.inst.get_array(var, &mut out[at..at + n]);
            at += n;
            s
        } else {
            at += 1;
            get_chunked::<f64, f64>(
                h,
                F,
                Fmi3Type::Float64,
                std::slice::from_ref(&v),
                &mut out[at - 1..at],
                Instance::get_real,
                |x| x,
            )
        };
        status = status.max(s);
    }
    status
}

/// `fmi3SetFloat64` one value reference at a time, with arrays among them.
fn set_float64_each(h: &mut Handle, vrs: &[u32], values: &[f64]) -> Status {
    const F: &str = "fmi3SetFloat64";
    let mut status = Status::Ok;
    let mut at = 0;
    for &v in vrs {
        let s = if let Some(var) = array_variable(v) {
            let n = var.elements();
            let s = h.inst.set_array(var, &values[at..at + n]);
            at += n;
            s
        } else {
            at += 1;
            set_chunked::<f64, f64>(
                h,
                F,
                Fmi3Type::Float64,
                std::slice::from_ref(&v),
                &values[at - 1..at],
                Instance::set_real,
                Some,
            )
        };
        if s >= Status::Error {
            return s;
        }
        status = status.max(s);
    }
    status
}

/// `fmi3SetFloat64`: the Float64 variables of the core and the array input
/// `mpc.preview.vehicle` (FMI 3.0 only, every element in `values`, row-major).
#[unsafe(export_name = "fmi3SetFloat64")]
pub unsafe extern "C" fn fmi3_set_float64(
    c: Fmi3Instance,
    vr: *const ValueReference,
    nvr: usize,
    values: *const f64,
    nvalues: usize,
) -> Fmi3Status {
    const F: &str = "fmi3SetFloat64";
    unsafe {
        with(c, F, |h| {
            let Some(vr) = slice(vr, nvr) else {
                return null_error(&mut h.inst, F, "valueReferences");
            };
            let arrays = match float64_counts(h, F, vr, nvalues) {
                Ok(a) => a,
                Err(s) => return s,
            };
            let Some(v) = slice(values, nvalues) else {
                return null_error(&mut h.inst, F, "values");
            };
            if arrays {
                return set_float64_each(h, vr, v);
            }
            set_chunked::<f64, f64>(h, F, Fmi3Type::Float64, vr, v, Instance::set_real, Some)
        })
    }
}

/// `fmi3GetString`: the strings stay valid until the next `fmi3GetString` of the instance.
#[unsafe(export_name = "fmi3GetString")]
pub unsafe extern "C" fn fmi3_get_string(
    c: Fmi3Instance,
    vr: *const ValueReference,
    nvr: usize,
    values: *mut *const c_char,
    nvalues: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetString";
    unsafe {
        with(c, F, |h| {
            if let Err(s) = counts(&mut h.inst, F, nvr, nvalues) {
                return s;
            }
            let (Some(vr), Some(out)) = (slice(vr, nvr), slice_mut(values, nvalues)) else {
                return null_error(&mut h.inst, F, "valueReferences or values");
            };
            let mut vr2 = Vec::with_capacity(vr.len());
            for &v in vr {
                match variable(Fmi3Type::String, v) {
                    Ok(var) => vr2.push(var.vr),
                    Err(why) => return error(&mut h.inst, F, &why),
                }
            }
            match h.inst.get_string(&vr2) {
                Ok(strings) => {
                    for (o, s) in out.iter_mut().zip(strings) {
                        *o = s.as_ptr();
                    }
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

/// `fmi3SetString`: NULL, non-UTF-8 and overlong values are refused by the core.
#[unsafe(export_name = "fmi3SetString")]
pub unsafe extern "C" fn fmi3_set_string(
    c: Fmi3Instance,
    vr: *const ValueReference,
    nvr: usize,
    values: *const *const c_char,
    nvalues: usize,
) -> Fmi3Status {
    const F: &str = "fmi3SetString";
    unsafe {
        with(c, F, |h| {
            if let Err(s) = counts(&mut h.inst, F, nvr, nvalues) {
                return s;
            }
            let (Some(vr), Some(ptrs)) = (slice(vr, nvr), slice(values, nvalues)) else {
                return null_error(&mut h.inst, F, "valueReferences or values");
            };
            let mut vr2 = Vec::with_capacity(vr.len());
            for &v in vr {
                match variable(Fmi3Type::String, v) {
                    Ok(var) => vr2.push(var.vr),
                    Err(why) => return error(&mut h.inst, F, &why),
                }
            }
            let values: Vec<Option<&[u8]>> = ptrs.iter().map(|&p| bytes(p)).collect();
            h.inst.set_string(&vr2, &values)
        })
    }
}

getter!(
    "fmi3GetInt32",
    fmi3_get_int32,
    i32,
    Fmi3Type::Int32,
    i32,
    Instance::get_integer,
    |x| x
);
getter!(
    "fmi3GetInt64",
    fmi3_get_int64,
    i64,
    Fmi3Type::Int64,
    i32,
    Instance::get_integer,
    i64::from
);
getter!(
    "fmi3GetBoolean",
    fmi3_get_boolean,
    Fmi3Boolean,
    Fmi3Type::Boolean,
    i32,
    Instance::get_boolean,
    |x| u8::from(x != 0)
);
setter!(
    "fmi3SetInt32",
    fmi3_set_int32,
    i32,
    Fmi3Type::Int32,
    i32,
    Instance::set_integer,
    Some
);
setter!(
    "fmi3SetInt64",
    fmi3_set_int64,
    i64,
    Fmi3Type::Int64,
    i32,
    Instance::set_integer,
    |x| i32::try_from(x).ok()
);
setter!(
    "fmi3SetBoolean",
    fmi3_set_boolean,
    Fmi3Boolean,
    Fmi3Type::Boolean,
    i32,
    Instance::set_boolean,
    |x| Some(i32::from(x != 0))
);
