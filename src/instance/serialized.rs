//! FMU states (FMI 2.0.4 §2.1.8): the in-memory copy and its serialised form.
//!
//! An in-memory FMU state is a [`SavedState`]: a clone of everything of an instance that a
//! simulation changes — the values of all variables, the state-machine state, start, stop
//! and current time, a pending retune, and the pipeline (only in *stepComplete*, the one
//! state in which it is used again). Logging settings and the instance name are the
//! importer's, not the simulation's, and are not part of it.
//!
//! # Serialised format, version 3
//!
//! (Version 1 had an FNV-1a hash of the GUID where version 2 has the GUID's first 64 bits;
//! version 3 adds the String values, the FMI 3.0 array elements and the preview.)
//!
//! Explicit and little-endian throughout:
//!
//! | offset | size | field |
//! |---|---|---|
//! | 0 | 8 | magic `MCueFMUs` |
//! | 8 | 4 | format version (`u32`, 1) |
//! | 12 | 8 | build identifier: the first 64 bits of the GUID (a content hash), `u64` |
//! | 20 | 8 | payload length n (`u64`) |
//! | 28 | n | payload |
//! | 28 + n | 4 | CRC-32 (IEEE 802.3, as zlib) of bytes 0 .. 28 + n |
//!
//! The payload: the numbers of Real, Integer, Boolean and String variables and of array
//! elements (5 × `u32`); the model state (`u8`: 1 instantiated, 2 initializationMode,
//! 3 stepComplete, 4 stepFailed, 5 stepCanceled, 6 terminated, 7 error); flags (`u8`:
//! 1 stopTime defined, 2 retune pending, 4 pipeline follows, 8 preview follows); startTime,
//! stopTime (0 if undefined) and time (3 × `f64`); the values (`f64` per Real, `i32` per
//! Integer, `u8` 0/1 per Boolean, per String its length in bytes `u32` and its UTF-8 bytes,
//! `f64` per array element); with a pending retune, the parameter values in effect before it
//! (the same layout again); with the preview (read from `mpc.preview.file` at
//! initialisation; carried here so that a state restores without the file), its number of
//! columns `u32`, their FMI 2.0 value references (`u32` each), its number of rows `u64`, the
//! times and the values row by row (`f64`); with the pipeline, its dynamic state as
//! [`crate::state_visit`] visits it (`f64`, `u8` 0/1 for a bool, `u32`).
//!
//! Deserialising checks, in order: the size, magic, version, GUID hash, length and checksum;
//! then the payload as `fmi2Set*` would check the values (finite and within [min, max] for
//! inputs and parameters), and the combination of state and flags; every state has exactly
//! one encoding (an undefined stopTime is +0, a Boolean 0 or 1), so `encode(decode(b)) == b`. The pipeline is rebuilt
//! from the parameter values in effect (`Pipeline::new`), then its dynamic state is
//! overwritten from the payload, which must be consumed exactly; a preview is checked as the
//! file was and given to the rebuilt pipeline (`Pipeline::set_preview`) before that. Any failure is a message
//! for the log and `fmi2Error`; nothing is ever read outside the given bytes.

use super::preview_file::Table;
use super::state::ModelState;
use super::values::{MAX_STRING_BYTES, Values};
use crate::pipeline::Pipeline;
use crate::state_visit::{StateVisitor, VisitState};
use crate::variables::{
    self as vars, Causality, Kind, N_ARRAY_ELEMENTS, N_BOOLEAN, N_INTEGER, N_REAL, N_STRING, Slot,
};
use std::sync::Arc;

/// `MCueFMUs`.
pub const MAGIC: [u8; 8] = *b"MCueFMUs";
/// The format version this build writes and reads.
pub const VERSION: u32 = 3;
/// Magic, version, GUID hash, length.
pub const HEADER: usize = 28;
/// The CRC-32.
pub const TRAILER: usize = 4;

const STOP_DEFINED: u8 = 1;
const RETUNE_PENDING: u8 = 2;
const HAS_PIPELINE: u8 = 4;
const HAS_PREVIEW: u8 = 8;

/// A copy of the dynamic state of an instance (an `fmi2FMUstate`).
#[derive(Clone, Debug)]
pub struct SavedState {
    pub model_state: ModelState,
    pub values: Values,
    /// With a retune pending: the parameter values the pipeline still runs on.
    pub applied: Option<Values>,
    /// Present exactly in stepComplete.
    pub pipeline: Option<Pipeline>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub time: f64,
    /// The preview in force (only with the pipeline).
    pub preview: Option<Arc<Table>>,
}

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), as zlib's `crc32` (crc32fast).
pub fn crc32(data: &[u8]) -> u32 {
    crc32fast::hash(data)
}

/// The build identifier in the header: the first 64 bits of the GUID, which is itself a
/// content hash of the interface (modeldesc), read as big-endian hex digits.
pub fn guid_id(guid: &str) -> u64 {
    let hex: String = guid
        .chars()
        .filter(char::is_ascii_hexdigit)
        .take(16)
        .collect();
    u64::from_str_radix(&hex, 16).unwrap_or(0)
}

/// The build identifier of this build's GUID.
pub fn guid_hash() -> u64 {
    guid_id(vars::GUID)
}

fn state_code(s: ModelState) -> u8 {
    match s {
        ModelState::Instantiated => 1,
        ModelState::InitializationMode => 2,
        ModelState::StepComplete => 3,
        ModelState::StepFailed => 4,
        ModelState::StepCanceled => 5,
        ModelState::Terminated => 6,
        ModelState::Error => 7,
        // Never saved: fmi2GetFMUstate is refused in the fatal state.
        ModelState::Fatal => 0,
    }
}

fn state_from_code(c: u8) -> Option<ModelState> {
    Some(match c {
        1 => ModelState::Instantiated,
        2 => ModelState::InitializationMode,
        3 => ModelState::StepComplete,
        4 => ModelState::StepFailed,
        5 => ModelState::StepCanceled,
        6 => ModelState::Terminated,
        7 => ModelState::Error,
        _ => return None,
    })
}

/// Appends little-endian fields.
struct Writer(Vec<u8>);

impl Writer {
    fn values(&mut self, v: &Values) {
        for x in &v.real {
            self.0.extend_from_slice(&x.to_le_bytes());
        }
        for x in &v.integer {
            self.0.extend_from_slice(&x.to_le_bytes());
        }
        for &x in &v.boolean {
            self.0.push(u8::from(x));
        }
        for x in &v.string {
            self.0.extend_from_slice(&(x.len() as u32).to_le_bytes());
            self.0.extend_from_slice(x.as_bytes());
        }
        for x in &v.array {
            self.0.extend_from_slice(&x.to_le_bytes());
        }
    }
    fn preview(&mut self, t: &Table) {
        self.0
            .extend_from_slice(&(t.columns.len() as u32).to_le_bytes());
        for vr in &t.columns {
            self.0.extend_from_slice(&vr.to_le_bytes());
        }
        self.0
            .extend_from_slice(&(t.time.len() as u64).to_le_bytes());
        for x in t.time.iter().chain(&t.data) {
            self.0.extend_from_slice(&x.to_le_bytes());
        }
    }
}

impl StateVisitor for Writer {
    fn f64(&mut self, x: &mut f64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    fn bool(&mut self, x: &mut bool) {
        self.0.push(u8::from(*x));
    }
    fn u32(&mut self, x: &mut u32) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
}

/// The serialised form of `s` (the pipeline is only read; `&mut` because one visit serves
/// both directions).
pub fn encode(s: &mut SavedState) -> Vec<u8> {
    let mut w = Writer(Vec::with_capacity(4096));
    w.0.extend_from_slice(&MAGIC);
    w.0.extend_from_slice(&VERSION.to_le_bytes());
    w.0.extend_from_slice(&guid_hash().to_le_bytes());
    w.0.extend_from_slice(&0u64.to_le_bytes()); // length, patched below
    for n in [N_REAL, N_INTEGER, N_BOOLEAN, N_STRING, N_ARRAY_ELEMENTS] {
        w.0.extend_from_slice(&(n as u32).to_le_bytes());
    }
    w.0.push(state_code(s.model_state));
    let mut flags = 0;
    if s.stop_time.is_some() {
        flags |= STOP_DEFINED;
    }
    if s.applied.is_some() {
        flags |= RETUNE_PENDING;
    }
    if s.pipeline.is_some() {
        flags |= HAS_PIPELINE;
    }
    if s.preview.is_some() {
        flags |= HAS_PREVIEW;
    }
    w.0.push(flags);
    for t in [s.start_time, s.stop_time.unwrap_or(0.0), s.time] {
        w.0.extend_from_slice(&t.to_le_bytes());
    }
    w.values(&s.values);
    if let Some(a) = &s.applied {
        w.values(a);
    }
    if let Some(t) = &s.preview {
        w.preview(t);
    }
    if let Some(p) = s.pipeline.as_mut() {
        p.visit_state(&mut w);
    }
    let n = (w.0.len() - HEADER) as u64;
    w.0[20..28].copy_from_slice(&n.to_le_bytes());
    let crc = crc32(&w.0);
    w.0.extend_from_slice(&crc.to_le_bytes());
    w.0
}

/// Reads little-endian fields from the payload; the first failure sticks.
struct Reader<'a> {
    data: &'a [u8],
    pos: usize,
    error: Option<String>,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Option<&'a [u8]> {
        if self.error.is_some() {
            return None;
        }
        match self.data.get(self.pos..self.pos + n) {
            Some(b) => {
                self.pos += n;
                Some(b)
            }
            None => {
                self.error = Some(format!(
                    "the payload ends at byte {} but more state follows",
                    self.data.len()
                ));
                None
            }
        }
    }
    fn array<const N: usize>(&mut self) -> Option<[u8; N]> {
        self.take(N).map(|b| b.try_into().expect("N bytes"))
    }
    fn u8(&mut self) -> Option<u8> {
        self.array::<1>().map(|b| b[0])
    }
    fn u32(&mut self) -> Option<u32> {
        self.array().map(u32::from_le_bytes)
    }
    fn f64(&mut self) -> Option<f64> {
        self.array().map(f64::from_le_bytes)
    }
    fn u64(&mut self) -> Option<u64> {
        self.array().map(u64::from_le_bytes)
    }
    fn left(&self) -> usize {
        self.data.len().saturating_sub(self.pos)
    }
    /// A preview table, checked as the file was.
    fn preview(&mut self) -> Option<Table> {
        let n = self.u32()? as usize;
        if n.saturating_mul(4) > self.left() {
            self.fail(format!(
                "the preview announces {n} columns, more than the payload holds"
            ));
            return None;
        }
        let mut columns = Vec::with_capacity(n);
        for _ in 0..n {
            columns.push(self.u32()?);
        }
        let rows = self.u64()?;
        let values = rows.saturating_mul(n as u64 + 1);
        if values.saturating_mul(8) > self.left() as u64 {
            self.fail(format!(
                "the preview announces {rows} rows, more than the payload holds"
            ));
            return None;
        }
        let rows = rows as usize;
        let mut time = Vec::with_capacity(rows);
        for _ in 0..rows {
            time.push(self.f64()?);
        }
        let mut data = Vec::with_capacity(rows * n);
        for _ in 0..rows * n {
            data.push(self.f64()?);
        }
        let t = Table {
            columns,
            time,
            data,
        };
        if let Err(e) = t.check() {
            self.fail(e);
            return None;
        }
        Some(t)
    }
    fn fail(&mut self, msg: String) {
        if self.error.is_none() {
            self.error = Some(msg);
        }
    }
    fn flag(&mut self, what: &str) -> Option<bool> {
        match self.u8()? {
            0 => Some(false),
            1 => Some(true),
            b => {
                self.fail(format!("{what}: {b} is not a Boolean (0 or 1)"));
                None
            }
        }
    }

    /// A values block, checked as `fmi2Set*` checks values (outputs are taken as they are).
    fn values(&mut self, what: &str) -> Option<Values> {
        let mut v = Values::defaults();
        for x in v.real.iter_mut() {
            *x = self.f64()?;
        }
        for x in v.integer.iter_mut() {
            *x = i32::from_le_bytes(self.array()?);
        }
        for x in v.boolean.iter_mut() {
            *x = self.flag(what)?;
        }
        for x in v.string.iter_mut() {
            let n = self.u32()? as usize;
            if n > MAX_STRING_BYTES {
                self.fail(format!(
                    "{what}: a String of {n} bytes, more than {MAX_STRING_BYTES}"
                ));
                return None;
            }
            match std::str::from_utf8(self.take(n)?) {
                Ok(t) if !t.contains('\0') => *x = t.to_string(),
                _ => {
                    self.fail(format!("{what}: a String is not UTF-8 without NUL"));
                    return None;
                }
            }
        }
        for x in v.array.iter_mut() {
            *x = self.f64()?;
            if !x.is_finite() {
                self.fail(format!("{what}: an array element is {x}, not finite"));
                return None;
            }
        }
        for var in vars::VARIABLES.iter() {
            if var.causality == Causality::Output {
                continue;
            }
            let x = match var.slot() {
                Slot::Real => v.real[var.vr as usize],
                Slot::Integer if var.kind == Kind::Integer => f64::from(v.integer[var.vr as usize]),
                _ => continue,
            };
            if !(x.is_finite() && x >= var.min && x <= var.max) {
                self.fail(format!(
                    "{what}: {} = {x} is not finite within [{}, {}]",
                    var.name, var.min, var.max
                ));
                return None;
            }
        }
        Some(v)
    }
}

impl StateVisitor for Reader<'_> {
    fn f64(&mut self, x: &mut f64) {
        if let Some(v) = Reader::f64(self) {
            *x = v;
        }
    }
    fn bool(&mut self, x: &mut bool) {
        if let Some(v) = self.flag("pipeline state") {
            *x = v;
        }
    }
    fn u32(&mut self, x: &mut u32) {
        if let Some(v) = Reader::u32(self) {
            *x = v;
        }
    }
    fn refuse(&mut self, what: &'static str) {
        self.fail(format!("the pipeline state is for another {what}"));
    }
}

/// Checks a serialised FMU state and rebuilds it; `Err` says what is wrong.
pub fn decode(bytes: &[u8]) -> Result<SavedState, String> {
    if bytes.is_empty() {
        return Err("the serialised state is empty (size 0)".into());
    }
    if bytes.len() < HEADER + TRAILER {
        return Err(format!(
            "the serialised state has {} bytes, fewer than its {}-byte header and checksum (truncated?)",
            bytes.len(),
            HEADER + TRAILER
        ));
    }
    if bytes[0..8] != MAGIC {
        return Err("these bytes are not a MotionCueing FMU state (wrong magic number)".into());
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
    if version != VERSION {
        return Err(format!(
            "the state has format version {version}; this FMU reads version {VERSION}"
        ));
    }
    let guid = u64::from_le_bytes(bytes[12..20].try_into().expect("8 bytes"));
    if guid != guid_hash() {
        return Err(format!(
            "the state belongs to another FMU (GUID hash {guid:#018x}; this FMU, {}, has {:#018x})",
            vars::GUID,
            guid_hash()
        ));
    }
    let len = u64::from_le_bytes(bytes[20..28].try_into().expect("8 bytes"));
    let have = (bytes.len() - HEADER - TRAILER) as u64;
    if len != have {
        return Err(format!(
            "the header announces a {len}-byte payload but {have} bytes follow it (truncated or extended?)"
        ));
    }
    let body = bytes.len() - TRAILER;
    let crc = u32::from_le_bytes(bytes[body..].try_into().expect("4 bytes"));
    if crc != crc32(&bytes[..body]) {
        return Err("checksum mismatch: the serialised state is corrupted".into());
    }
    let mut r = Reader {
        data: &bytes[HEADER..body],
        pos: 0,
        error: None,
    };
    let result = payload(&mut r);
    match (result, r.error) {
        (_, Some(e)) => Err(e),
        (Some(s), None) if r.pos == r.data.len() => Ok(s),
        (Some(_), None) => Err(format!(
            "{} bytes are left over after the state",
            r.data.len() - r.pos
        )),
        (None, None) => Err("the payload is malformed".into()),
    }
}

fn payload(r: &mut Reader) -> Option<SavedState> {
    let counts = [r.u32()?, r.u32()?, r.u32()?, r.u32()?, r.u32()?];
    let ours = [N_REAL, N_INTEGER, N_BOOLEAN, N_STRING, N_ARRAY_ELEMENTS].map(|n| n as u32);
    if counts != ours {
        r.fail(format!(
            "the state has {counts:?} Real, Integer, Boolean and String variables and array elements; this FMU has {ours:?}"
        ));
        return None;
    }
    let code = r.u8()?;
    let Some(model_state) = state_from_code(code) else {
        r.fail(format!("unknown model state {code}"));
        return None;
    };
    let flags = r.u8()?;
    if flags & !(STOP_DEFINED | RETUNE_PENDING | HAS_PIPELINE | HAS_PREVIEW) != 0 {
        r.fail(format!("unknown flags {flags:#04x}"));
        return None;
    }
    let has_pipeline = flags & HAS_PIPELINE != 0;
    if has_pipeline != (model_state == ModelState::StepComplete)
        || (flags & (RETUNE_PENDING | HAS_PREVIEW) != 0 && !has_pipeline)
    {
        r.fail(format!(
            "flags {flags:#04x} do not fit the model state {model_state:?}"
        ));
        return None;
    }
    let (start_time, stop, time) = (r.f64()?, r.f64()?, r.f64()?);
    let stop_time = (flags & STOP_DEFINED != 0).then_some(stop);
    if stop_time.is_none() && stop.to_bits() != 0 {
        // One encoding per state: an undefined stopTime is written as +0.
        r.fail(format!("stopTime {stop} is given but flagged undefined"));
        return None;
    }
    if !(start_time.is_finite()
        && time.is_finite()
        && stop_time.is_none_or(|s| s.is_finite() && s >= start_time))
    {
        r.fail(format!(
            "startTime {start_time}, stopTime {stop_time:?} and time {time} must be finite with stopTime >= startTime"
        ));
        return None;
    }
    let values = r.values("the values")?;
    let applied = if flags & RETUNE_PENDING != 0 {
        Some(r.values("the parameter values in effect")?)
    } else {
        None
    };
    let preview = if flags & HAS_PREVIEW != 0 {
        Some(Arc::new(r.preview()?))
    } else {
        None
    };
    let pipeline = if has_pipeline {
        match Pipeline::new(applied.as_ref().unwrap_or(&values)) {
            Ok(mut p) => {
                if let Some(t) = &preview
                    && let Err(e) = p.set_preview(&t.rows())
                {
                    r.fail(format!("the preview of the state is refused: {e}"));
                    return None;
                }
                p.visit_state(r);
                Some(p)
            }
            Err(e) => {
                r.fail(format!("the parameters of the state are refused: {e}"));
                return None;
            }
        }
    } else {
        None
    };
    Some(SavedState {
        model_state,
        values,
        applied,
        pipeline,
        start_time,
        stop_time,
        time,
        preview,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::instance::{Instance, Status};
    use crate::math;
    use crate::variables::{boolean, integer, real};

    /// An initialised instance; a negative `algorithm` is its absolute value with the FD301
    /// port enabled.
    fn ready(algorithm: i32, frame: i32) -> Instance {
        let mut i = Instance::new("t", true, vars::GUID, false, Box::new(|_, _, _| {})).unwrap();
        assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
        assert_eq!(i.enter_initialization_mode(), Status::Ok);
        let vrs = [integer::ALGORITHM, integer::FRAME];
        assert_eq!(i.set_integer(&vrs, &[algorithm.abs(), frame]), Status::Ok);
        let fd301 = [boolean::FD301_ENABLED];
        assert_eq!(
            i.set_boolean(&fd301, &[i32::from(algorithm < 0)]),
            Status::Ok
        );
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        i
    }

    /// `n` steps of `h` from the instance's time with lively inputs (a function of the
    /// step index); returns the bits of every Real and Boolean after each step.
    fn drive(i: &mut Instance, k0: usize, n: usize, h: f64) -> Vec<u64> {
        let all_real: Vec<u32> = (0..N_REAL as u32).collect();
        let all_bool: Vec<u32> = (0..N_BOOLEAN as u32).collect();
        let mut out = Vec::new();
        for k in k0..k0 + n {
            let t = k as f64 * 0.01;
            let u = [
                3.0 * math::sin(0.7 * t),
                -2.0 * math::cos(1.3 * t),
                1.5 * math::sin(0.4 * t),
                0.3 * math::sin(2.1 * t),
                -0.2 * math::cos(0.9 * t),
                0.4 * math::sin(0.5 * t),
                0.05 * math::sin(0.3 * t),
                -0.04 * math::cos(0.2 * t),
            ];
            let vrs = [
                real::VEHICLE_ACCELERATION_X,
                real::VEHICLE_ACCELERATION_Y,
                real::VEHICLE_ACCELERATION_Z,
                real::VEHICLE_ANGULAR_VELOCITY_X,
                real::VEHICLE_ANGULAR_VELOCITY_Y,
                real::VEHICLE_ANGULAR_VELOCITY_Z,
                real::VEHICLE_ATTITUDE_ROLL,
                real::VEHICLE_ATTITUDE_PITCH,
            ];
            assert_eq!(i.set_real(&vrs, &u), Status::Ok);
            let now = i.last_successful_time();
            assert_eq!(i.do_step(now, h), Status::Ok);
            let mut r = vec![0.0; N_REAL];
            let mut b = vec![0; N_BOOLEAN];
            assert_eq!(i.get_real(&all_real, &mut r), Status::Ok);
            assert_eq!(i.get_boolean(&all_bool, &mut b), Status::Ok);
            out.extend(r.iter().map(|x| x.to_bits()));
            out.extend(b.iter().map(|&x| x as u64));
        }
        out
    }

    fn blob(i: &mut Instance) -> Vec<u8> {
        let id = i.get_fmu_state(0).unwrap();
        let n = i.serialized_fmu_state_size(id).unwrap();
        let mut b = vec![0; n];
        assert_eq!(i.serialize_fmu_state(id, &mut b), Status::Ok);
        assert_eq!(i.free_fmu_state(id), Status::Ok);
        b
    }

    /// `b` with its checksum made valid again.
    fn reseal(mut b: Vec<u8>) -> Vec<u8> {
        let body = b.len() - TRAILER;
        let crc = crc32(&b[..body]);
        b[body..].copy_from_slice(&crc.to_le_bytes());
        b
    }

    #[test]
    fn restoring_a_state_repeats_the_run_bit_for_bit() {
        for (algorithm, frame) in [
            (1, 1),
            (2, 2),
            (3, 1),
            (4, 2),
            (5, 1),
            (-4, 1),
            (-3, 2),
            (-5, 2),
        ] {
            let mut i = ready(algorithm, frame);
            drive(&mut i, 0, 150, 0.01);
            let id = i.get_fmu_state(0).unwrap();
            let first = drive(&mut i, 150, 100, 0.01);
            // A state is reusable: Get with it overwrites it in place.
            assert_eq!(i.get_fmu_state(id), Ok(id));
            assert_eq!(i.set_fmu_state(id), Status::Ok);
            assert_eq!(drive(&mut i, 250, 5, 0.01).len(), 5 * (N_REAL + N_BOOLEAN));
            assert_eq!(i.fmu_states(), 1);
            let mut again = ready(algorithm, frame);
            drive(&mut again, 0, 150, 0.01);
            let id2 = again.get_fmu_state(0).unwrap();
            drive(&mut again, 150, 30, 0.01);
            assert_eq!(again.set_fmu_state(id2), Status::Ok);
            assert_eq!(
                drive(&mut again, 150, 100, 0.01),
                first,
                "algorithm {algorithm}"
            );
        }
    }

    #[test]
    fn a_serialised_state_continues_identically_in_a_fresh_instance() {
        for (algorithm, frame) in [
            (1, 2),
            (2, 1),
            (3, 2),
            (4, 1),
            (5, 2),
            (-1, 1),
            (-4, 2),
            (-5, 1),
        ] {
            let mut i = ready(algorithm, frame);
            drive(&mut i, 0, 120, 0.01);
            let b = blob(&mut i);
            assert_eq!(&b[..8], b"MCueFMUs");
            let original = drive(&mut i, 120, 100, 0.01);
            // A fresh instance with other settings, still before initialisation.
            let mut fresh =
                Instance::new("f", true, vars::GUID, false, Box::new(|_, _, _| {})).unwrap();
            let id = fresh.deserialize_fmu_state(0, &b).unwrap();
            assert_eq!(fresh.set_fmu_state(id), Status::Ok);
            assert_eq!(
                drive(&mut fresh, 120, 100, 0.01),
                original,
                "algorithm {algorithm}"
            );
            // Serialising the restored state gives the same bytes; deserialising into a
            // state of the instance reuses it.
            let mut back = ready(algorithm, frame);
            let id = back.deserialize_fmu_state(0, &b).unwrap();
            assert_eq!(back.deserialize_fmu_state(id, &b), Ok(id));
            assert_eq!(
                back.deserialize_fmu_state(12345, &b).map(|x| x == id),
                Ok(false)
            );
            assert_eq!(back.fmu_states(), 2);
            assert_eq!(back.set_fmu_state(id), Status::Ok);
            assert_eq!(blob(&mut back), b);
        }
    }

    #[test]
    fn a_pending_retune_survives_serialisation() {
        let mut i = ready(4, 1);
        drive(&mut i, 0, 50, 0.01);
        let vr = [real::TILT_RATE_LIMIT, real::CNS_TARGET_DISTANCE];
        assert_eq!(i.set_real(&vr, &[0.2, 2.5]), Status::Ok);
        let b = blob(&mut i);
        let original = drive(&mut i, 50, 60, 0.01);
        let mut fresh = ready(1, 1);
        let id = fresh.deserialize_fmu_state(0, &b).unwrap();
        assert_eq!(fresh.set_fmu_state(id), Status::Ok);
        assert_eq!(drive(&mut fresh, 50, 60, 0.01), original);
    }

    #[test]
    fn states_of_every_model_state_round_trip() {
        let mut i = Instance::new("t", true, vars::GUID, false, Box::new(|_, _, _| {})).unwrap();
        let mut seen = Vec::new();
        let mut check = |i: &mut Instance| {
            let b = blob(i);
            let s = decode(&b).unwrap();
            assert_eq!(s.model_state, i.state());
            assert_eq!(s.pipeline.is_some(), i.state() == ModelState::StepComplete);
            seen.push(s.model_state);
        };
        check(&mut i);
        assert_eq!(i.setup_experiment(None, 1.5, Some(9.0)), Status::Ok);
        assert_eq!(i.enter_initialization_mode(), Status::Ok);
        check(&mut i);
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        check(&mut i);
        assert_eq!(i.terminate(), Status::Ok);
        check(&mut i);
        assert_eq!(i.do_step(0.0, 1.0), Status::Error);
        check(&mut i);
        assert_eq!(
            seen,
            [
                ModelState::Instantiated,
                ModelState::InitializationMode,
                ModelState::StepComplete,
                ModelState::Terminated,
                ModelState::Error
            ]
        );
    }

    #[test]
    fn every_flipped_byte_and_bit_is_refused() {
        let mut i = ready(4, 1);
        drive(&mut i, 0, 20, 0.01);
        let b = blob(&mut i);
        assert!(decode(&b).is_ok());
        for k in 0..b.len() {
            for flip in [0xff, 1 << (k % 8)] {
                let mut c = b.clone();
                c[k] ^= flip;
                assert!(decode(&c).is_err(), "byte {k} ^ {flip:#x} accepted");
            }
        }
    }

    #[test]
    fn truncated_extended_foreign_and_other_versions_are_refused() {
        let mut i = ready(2, 1);
        drive(&mut i, 0, 10, 0.01);
        let b = blob(&mut i);
        for n in 0..b.len() {
            assert!(decode(&b[..n]).is_err(), "truncated to {n}");
        }
        assert!(decode(&[]).unwrap_err().contains("size 0"));
        let mut longer = b.clone();
        longer.push(0);
        assert!(decode(&longer).unwrap_err().contains("payload"));
        let mut v2 = b.clone();
        v2[8..12].copy_from_slice(&1u32.to_le_bytes());
        assert!(decode(&reseal(v2)).unwrap_err().contains("version 1"));
        let mut foreign = b.clone();
        foreign[12..20]
            .copy_from_slice(&guid_id("{1ae5e10d-9521-4de3-80b9-d0eaaa7d5af1}").to_le_bytes());
        assert!(
            decode(&reseal(foreign))
                .unwrap_err()
                .contains("another FMU")
        );
        let mut magic = b.clone();
        magic[0] = b'X';
        assert!(decode(&magic).unwrap_err().contains("magic"));
        let mut crc = b.clone();
        *crc.last_mut().unwrap() ^= 0x10;
        assert!(decode(&crc).unwrap_err().contains("checksum"));
    }

    /// Payloads with a valid checksum but contents this FMU never writes.
    #[test]
    fn well_sealed_nonsense_is_refused() {
        let mut i = ready(2, 1);
        drive(&mut i, 0, 10, 0.01);
        let b = blob(&mut i);
        let p = HEADER; // payload start
        let state = p + 20;
        let flags = state + 1;
        let values = flags + 1 + 24;
        type Corrupt<'a> = Box<dyn Fn(&mut Vec<u8>) + 'a>;
        let cases: Vec<(&str, Corrupt)> = vec![
            ("Real, Integer, Boolean and String", Box::new(|c| c[p] ^= 1)),
            ("model state", Box::new(|c| c[state] = 0)),
            ("model state", Box::new(|c| c[state] = 8)),
            ("do not fit", Box::new(|c| c[state] = 6)),
            ("unknown flags", Box::new(|c| c[flags] |= 0x80)),
            (
                "flagged undefined",
                Box::new(|c| c[flags + 1 + 8] = 1), // stopTime bytes, no stopTime defined
            ),
            ("do not fit", Box::new(|c| c[flags] &= !HAS_PIPELINE)),
            (
                "must be finite",
                Box::new(|c| {
                    c[flags + 1 + 16..flags + 1 + 24].copy_from_slice(&f64::NAN.to_le_bytes())
                }),
            ),
            (
                "vehicle.acceleration.x",
                Box::new(|c| {
                    let at = values + 8 * real::VEHICLE_ACCELERATION_X as usize;
                    c[at..at + 8].copy_from_slice(&f64::NAN.to_le_bytes())
                }),
            ),
            (
                "tilt.rateLimit",
                Box::new(|c| {
                    let at = values + 8 * real::TILT_RATE_LIMIT as usize;
                    c[at..at + 8].copy_from_slice(&(-1.0f64).to_le_bytes())
                }),
            ),
            (
                "not a Boolean",
                Box::new(|c| {
                    c[values + 8 * N_REAL + 4 * N_INTEGER + boolean::STATUS_LIMITED as usize] = 2
                }),
            ),
            (
                "another algorithm",
                Box::new(|c| {
                    let at = values + 8 * N_REAL + 4 * integer::ALGORITHM as usize;
                    c[at..at + 4].copy_from_slice(&1i32.to_le_bytes())
                }),
            ),
            (
                "parameters of the state are refused",
                Box::new(|c| {
                    let at = values + 8 * N_REAL + 4 * integer::ALGORITHM as usize;
                    c[at..at + 4].copy_from_slice(&9i32.to_le_bytes())
                }),
            ),
        ];
        for (want, corrupt) in cases {
            let mut c = b.clone();
            corrupt(&mut c);
            let e = decode(&reseal(c)).unwrap_err();
            assert!(e.contains(want), "{want:?} not in {e:?}");
        }
        // One byte more or less inside the payload, with the length and checksum fixed.
        for delta in [1i64, -1] {
            let mut c = b.clone();
            let body = c.len() - TRAILER;
            if delta > 0 {
                c.insert(body, 0);
            } else {
                c.remove(body - 1);
            }
            let n = (c.len() - HEADER - TRAILER) as u64;
            c[20..28].copy_from_slice(&n.to_le_bytes());
            let e = decode(&reseal(c)).unwrap_err();
            assert!(e.contains("left over") || e.contains("ends at"), "{e}");
        }
    }

    #[test]
    fn states_are_refused_by_other_instances_and_after_free() {
        let mut a = ready(1, 1);
        let mut b = ready(1, 1);
        let id = a.get_fmu_state(0).unwrap();
        assert_eq!(b.set_fmu_state(id), Status::Error);
        assert_eq!(b.state(), ModelState::Error);
        assert_eq!(a.free_fmu_state(id), Status::Ok);
        assert_eq!(a.free_fmu_state(0), Status::Ok, "NULL is ignored");
        assert_eq!(a.set_fmu_state(id), Status::Error);
        assert_eq!(a.get_fmu_state(id), Err(Status::Error));
        assert_eq!(a.fmu_states(), 0);
    }

    #[test]
    fn checksums_match_the_standard_check_values() {
        // The check value of CRC-32/ISO-HDLC and the FNV-1a test vectors.
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        assert_eq!(crc32(b""), 0);
        assert_eq!(
            guid_id("{1ae5e10d-9521-4de3-80b9-d0eaaa7d5af1}"),
            0x1ae5_e10d_9521_4de3
        );
    }
}
