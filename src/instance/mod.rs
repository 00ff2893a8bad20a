//! The instance core shared by the FMI 2.0 and FMI 3.0 skins (`src/fmi2/`, `src/fmi3/`):
//! one FMU instance in safe Rust, without a single pointer — the value store
//! ([`values`]), the parameter checks, the state machine ([`state`]), step splitting and FMU
//! state capture and serialisation ([`serialized`]). Its messages name the FMI 2.0 functions;
//! the FMI 3.0 skin renames them (`fmi3::names`), as it maps value references and types.
//!
//! Each skin turns each C call into one call of a method here. Every method begins with
//! [`Instance::begin`], which checks the state machine, and ends in [`Instance::finish`],
//! which applies the one escalation rule: a call that returns `Error` puts the instance in
//! the error state, `Fatal` in the fatal state.

pub mod preview_file;
pub mod serialized;
pub mod state;
pub mod values;

use crate::pipeline::{Inputs, Outputs, Pipeline};
use crate::variables::{self as vars, Causality, Kind, LOG_CATEGORIES, Slot, Variability};
use nalgebra::Vector3;
use serialized::SavedState;
use state::{Call, ModelState, allowed};
use std::collections::BTreeMap;
use std::ffi::CString;
use std::path::PathBuf;
use std::sync::Arc;
pub use values::{MAX_STRING_BYTES, Values};

/// `fmi2Status`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// `fmi2StatusKind`, read as an integer at the boundary.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatusKind {
    DoStepStatus,
    PendingStatus,
    LastSuccessfulTime,
    Terminated,
}

impl StatusKind {
    pub fn from_fmi(v: i32) -> Option<Self> {
        Some(match v {
            0 => StatusKind::DoStepStatus,
            1 => StatusKind::PendingStatus,
            2 => StatusKind::LastSuccessfulTime,
            3 => StatusKind::Terminated,
            _ => return None,
        })
    }
}

/// The logger: status, category, message. The FFI layer forwards it to the importer's
/// callback (with the format `"%s"`); tests capture it.
pub type LogFn = Box<dyn FnMut(Status, &str, &str)>;

/// One instance of the FMU.
pub struct Instance {
    name: String,
    log: LogFn,
    /// Debug categories switched on (errors and warnings are always reported).
    enabled: [bool; LOG_CATEGORIES.len()],
    state: ModelState,
    values: Values,
    pipeline: Option<Pipeline>,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    /// With a tunable parameter changed since the last step: the parameter values the
    /// pipeline still runs on (the change takes effect at the next `fmi2DoStep`).
    applied: Option<Values>,
    /// The FMU states of this instance (`fmi2FMUstate` is the address of one of them).
    states: BTreeMap<usize, Box<SavedState>>,
    /// The `perception.*` values are not yet written for the last step: `fmi2DoStep`
    /// leaves them (and the pipeline their computation) until `fmi2GetReal` asks for one, a
    /// state is captured or the values are copied for a retune.
    perception_pending: bool,
    /// The local folder of the FMU's resources, if the importer gave a usable one
    /// (relative `mpc.preview.file` paths are read from it).
    resources: Option<PathBuf>,
    /// Whether the FMI 3.0 skin drives this instance (the array input exists only there).
    fmi3: bool,
    /// The preview read from `mpc.preview.file` at initialisation, in force in the pipeline
    /// (kept for FMU states: a serialised state carries it, so it restores without the file).
    preview: Option<Arc<preview_file::Table>>,
    /// The String values of the last `fmi2GetString`, NUL-terminated: valid for the
    /// importer until the next call (FMI 2.0 §2.1.7, FMI 3.0 §2.2.6.1).
    strings_out: Vec<CString>,
}

/// The value references of the `perception.*` outputs: one contiguous range (a test
/// checks it against the variable names).
const PERCEPTION_VRS: std::ops::RangeInclusive<u32> =
    vars::real::PERCEPTION_VEHICLE_ANGULAR_VELOCITY_X..=vars::real::PERCEPTION_ERROR_VOR;

/// The log category of the FMI call trace. `loggingOn = fmi2True` in `fmi2Instantiate`
/// switches on every category but this one (FMI 2.0 leaves the choice to the FMU), so a
/// master's "debug logging" is not flooded with one message per call; it is switched on by
/// naming it (or `logAll`) in `fmi2SetDebugLogging`, or with `nCategories = 0`, which means
/// all categories.
pub const CALLS_CATEGORY: &str = "logFmiCalls";

const REL_TIME_TOL: f64 = 1e-8;

/// The most internal steps one `fmi2DoStep` may take (⌈h / solver.maxStep⌉): at the
/// default 1 ms, a step of up to 10⁴ s. A longer step is refused instead of hanging the host.
pub const MAX_INTERNAL_STEPS: f64 = 1e7;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= REL_TIME_TOL * a.abs().max(b.abs()).max(1.0)
}

impl Instance {
    /// `fmi2Instantiate` after the pointer checks: checks the arguments, burns in the
    /// start values. On failure the error has been logged and `None` is returned.
    pub fn new(
        name: &str,
        co_simulation: bool,
        guid: &str,
        logging_on: bool,
        mut log: LogFn,
    ) -> Option<Self> {
        let fail = |log: &mut LogFn, msg: &str| {
            log(
                Status::Error,
                "logStatusError",
                &format!("fmi2Instantiate: {msg}"),
            );
            None
        };
        if name.trim().is_empty() {
            return fail(
                &mut log,
                "instanceName must contain a character that is not white space",
            );
        }
        if !co_simulation {
            return fail(
                &mut log,
                "this FMU supports Co-Simulation only (fmuType = fmi2CoSimulation)",
            );
        }
        if guid != vars::GUID {
            return fail(
                &mut log,
                &format!(
                    "Wrong GUID {guid:?}: this binary is {} (is the modelDescription.xml of another build?)",
                    vars::GUID
                ),
            );
        }
        Some(Instance {
            name: name.to_string(),
            log,
            enabled: std::array::from_fn(|i| logging_on && LOG_CATEGORIES[i] != CALLS_CATEGORY),
            state: ModelState::Instantiated,
            values: Values::defaults(),
            perception_pending: false,
            pipeline: None,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            applied: None,
            states: BTreeMap::new(),
            resources: None,
            fmi3: false,
            preview: None,
            strings_out: Vec::new(),
        })
    }

    /// The FMU's resources folder (from `fmuResourceLocation` / `resourcePath`), for
    /// relative `mpc.preview.file` paths.
    pub fn set_resources(&mut self, folder: Option<PathBuf>) {
        self.resources = folder;
    }

    /// Marks the instance as driven by the FMI 3.0 skin (which has the array input
    /// `mpc.preview.vehicle`).
    pub fn set_fmi3(&mut self) {
        self.fmi3 = true;
    }

    /// The instance name given to `fmi2Instantiate`.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The current state.
    pub fn state(&self) -> ModelState {
        self.state
    }

    /// Logs `msg`. Warnings, errors and fatal errors always reach the importer; everything
    /// else (debug categories, `fmi2Discard` messages) only while its category is switched on.
    pub fn log(&mut self, status: Status, category: &str, msg: &str) {
        let cat = match status {
            Status::Ok | Status::Pending => category,
            Status::Warning => "logStatusWarning",
            Status::Discard => "logStatusDiscard",
            Status::Error => "logStatusError",
            Status::Fatal => "logStatusFatal",
        };
        let on = matches!(status, Status::Warning | Status::Error | Status::Fatal)
            || LOG_CATEGORIES
                .iter()
                .position(|c| *c == cat)
                .is_some_and(|i| self.enabled[i]);
        if on {
            (self.log)(status, cat, msg);
        }
    }

    /// Whether FMI calls are being logged (`logFmiCalls`).
    pub fn logs_calls(&self) -> bool {
        LOG_CATEGORIES
            .iter()
            .position(|c| *c == CALLS_CATEGORY)
            .is_some_and(|i| self.enabled[i])
    }

    /// Logs `msg` as an error and applies the escalation rule: the instance enters the error state.
    fn fail(&mut self, msg: &str) -> Status {
        self.log(Status::Error, "logStatusError", msg);
        self.finish(Status::Error)
    }

    /// Checks that `call` is allowed in the current state.
    fn begin(&mut self, call: Call, fname: &str) -> Result<(), Status> {
        if allowed(call).contains(&self.state) {
            Ok(())
        } else {
            let msg = format!(
                "{fname}: Illegal call sequence (the instance is in state {:?})",
                self.state
            );
            Err(self.fail(&msg))
        }
    }

    /// The escalation rule: Error → error state, Fatal → fatal state (which nothing leaves).
    pub fn finish(&mut self, status: Status) -> Status {
        match status {
            Status::Error if self.state != ModelState::Fatal => self.state = ModelState::Error,
            Status::Fatal => self.state = ModelState::Fatal,
            _ => {}
        }
        status
    }

    /// `fmi2SetDebugLogging`. An empty `categories` means all categories.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        if let Err(s) = self.begin(Call::SetDebugLogging, "fmi2SetDebugLogging") {
            return s;
        }
        if let Some(bad) = categories.iter().find(|c| !LOG_CATEGORIES.contains(c)) {
            let msg = format!(
                "fmi2SetDebugLogging: unknown log category {bad:?}; known are {LOG_CATEGORIES:?}"
            );
            return self.fail(&msg);
        }
        let all = categories.is_empty() || categories.contains(&"logAll");
        for (i, c) in LOG_CATEGORIES.iter().enumerate() {
            if all || categories.contains(c) {
                self.enabled[i] = on;
            }
        }
        Status::Ok
    }

    /// `fmi2SetupExperiment`. The tolerance is not used (the algorithms are discretised
    /// exactly or at a fixed internal step).
    pub fn setup_experiment(
        &mut self,
        _tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        if let Err(s) = self.begin(Call::SetupExperiment, "fmi2SetupExperiment") {
            return s;
        }
        if !start.is_finite() || stop.is_some_and(|s| !(s.is_finite() && s >= start)) {
            let msg = format!(
                "fmi2SetupExperiment: startTime {start} and stopTime {stop:?} must be finite with stopTime >= startTime"
            );
            return self.fail(&msg);
        }
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        Status::Ok
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.begin(Call::EnterInitializationMode, "fmi2EnterInitializationMode") {
            return s;
        }
        self.state = ModelState::InitializationMode;
        Status::Ok
    }

    /// `fmi2ExitInitializationMode`: checks every parameter and designs the algorithm.
    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.begin(Call::ExitInitializationMode, "fmi2ExitInitializationMode") {
            return s;
        }
        match Pipeline::new(&self.values) {
            Ok(mut p) => {
                p.initialise(&self.inputs());
                let warning = match self.load_preview(&mut p) {
                    Ok(w) => w,
                    Err(e) => {
                        let msg = format!("fmi2ExitInitializationMode: {e}");
                        return self.fail(&msg);
                    }
                };
                self.pipeline = Some(p);
                self.publish();
                self.applied = None;
                self.state = ModelState::StepComplete;
                let msg = format!("initialised: {}", self.enumerations_in_effect().join(", "));
                self.log(Status::Ok, "logEvents", &msg);
                match warning {
                    Some(w) => {
                        let msg = format!("fmi2ExitInitializationMode: {w}");
                        self.log(Status::Warning, "logStatusWarning", &msg);
                        Status::Warning
                    }
                    None => Status::Ok,
                }
            }
            Err(e) => {
                let msg = format!("fmi2ExitInitializationMode: {e}");
                self.fail(&msg)
            }
        }
    }

    /// The preview parameters at initialisation (docs/interface.md#preview): reads
    /// `mpc.preview.file` into the pipeline, or checks that `mpc.preview.useArray` can be
    /// honoured. `Ok(Some(warning))` when they are set but the algorithm does not use them;
    /// `Err` names the parameter and why.
    fn load_preview(&mut self, p: &mut Pipeline) -> Result<Option<String>, String> {
        use crate::params::ParamSource;
        use vars::names::{MPC_PREVIEW_FILE as FILE, MPC_PREVIEW_USE_ARRAY as USE_ARRAY};
        self.preview = None;
        let file = self.values.string[vars::string::MPC_PREVIEW_FILE as usize].clone();
        let use_array = self.values.boolean[vars::boolean::MPC_PREVIEW_USE_ARRAY as usize];
        if use_array && !self.fmi3 {
            return Err(format!(
                "{USE_ARRAY} = true refused: the array input mpc.preview.vehicle exists in FMI 3.0 only (in FMI 2.0, give the preview as {FILE})"
            ));
        }
        if use_array && !file.is_empty() {
            return Err(format!(
                "{USE_ARRAY} = true and {FILE} = {file:?} refused: give the preview one way, the array input or the file"
            ));
        }
        if self.values.integer(vars::names::ALGORITHM) != vars::enums::algorithm::MPC {
            return Ok(if use_array {
                Some(format!(
                    "{USE_ARRAY} is only used by algorithm = mpc; it is ignored"
                ))
            } else if !file.is_empty() {
                Some(format!(
                    "{FILE} is only used by algorithm = mpc; the file {file:?} is not read"
                ))
            } else {
                None
            });
        }
        if file.is_empty() {
            return Ok(None);
        }
        let at = |e: String| format!("{FILE} = {file:?}: {e}");
        let path = preview_file::resolve(&file, self.resources.as_deref()).map_err(at)?;
        let table = preview_file::read(&path).map_err(at)?;
        p.set_preview(&table.rows())
            .map_err(|e| at(e.to_string()))?;
        let msg = format!(
            "preview: {} rows of {} inputs from {}, t = {} .. {} s",
            table.time.len(),
            table.columns.len(),
            path.display(),
            table.time[0],
            table.time[table.time.len() - 1]
        );
        self.log(Status::Ok, "logEvents", &msg);
        self.preview = Some(Arc::new(table));
        Ok(None)
    }

    /// Each Enumeration parameter as it takes effect, `name = item (value)`, with the alias
    /// named when it decided (model.xml, "Integer aliases").
    fn enumerations_in_effect(&self) -> Vec<String> {
        vars::VARIABLES
            .iter()
            .filter(|v| v.kind == Kind::Enumeration)
            .map(|v| {
                let x = vars::effective_integer(v, &self.values.integer);
                let item = v
                    .items
                    .iter()
                    .find(|(_, i)| *i == x)
                    .map_or("?", |(n, _)| n);
                match vars::alias_of_enumeration(v.vr) {
                    Some(a) if self.values.integer[a.vr as usize] != 0 => {
                        format!("{} = {item} ({x}, from {})", v.name, a.name)
                    }
                    _ => format!("{} = {item} ({x})", v.name),
                }
            })
            .collect()
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.begin(Call::Terminate, "fmi2Terminate") {
            return s;
        }
        self.state = ModelState::Terminated;
        Status::Ok
    }

    /// `fmi2Reset`: back to the state after `fmi2Instantiate`, every variable at its start.
    pub fn reset(&mut self) -> Status {
        if let Err(s) = self.begin(Call::Reset, "fmi2Reset") {
            return s;
        }
        self.values = Values::defaults();
        self.pipeline = None;
        self.preview = None;
        self.perception_pending = false;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.applied = None;
        self.state = ModelState::Instantiated;
        Status::Ok
    }

    /// The variable of `vr` (a table look-up, inlined into the getters and setters), or
    /// the error for an unknown one.
    #[inline]
    fn check_vr(
        &mut self,
        fname: &str,
        slot: Slot,
        vr: u32,
    ) -> Result<&'static vars::Variable, Status> {
        match vars::by_vr(slot, vr) {
            Some(v) => Ok(v),
            None => Err(self.unknown_vr(fname, slot, vr)),
        }
    }

    #[cold]
    #[inline(never)]
    fn unknown_vr(&mut self, fname: &str, slot: Slot, vr: u32) -> Status {
        let msg = format!("{fname}: unknown value reference {vr} ({slot:?})");
        self.fail(&msg)
    }

    /// `fmi2GetReal` (and the other getters through [`Instance::get`]).
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        if self.perception_pending && vrs.iter().any(|vr| PERCEPTION_VRS.contains(vr)) {
            self.publish_perception();
        }
        self.get(vrs, out, Slot::Real, "fmi2GetReal", |v, vr| v.real[vr])
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        self.get(vrs, out, Slot::Integer, "fmi2GetInteger", |v, vr| {
            v.integer[vr]
        })
    }

    /// `fmi2GetBoolean`.
    /// Booleans are `fmi2Boolean` integers: 1 for true, 0 for false.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        self.get(vrs, out, Slot::Boolean, "fmi2GetBoolean", |v, vr| {
            i32::from(v.boolean[vr])
        })
    }

    /// `fmi2GetString`: the values as NUL-terminated strings, which stay valid until the
    /// next `get_string` (the skins hand out their addresses).
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<&[CString], Status> {
        self.begin(Call::Get, "fmi2GetString")?;
        self.strings_out.clear();
        for &vr in vrs {
            self.check_vr("fmi2GetString", Slot::String, vr)?;
            // Set values never hold a NUL (they come from C strings), nor do start values.
            let c = CString::new(self.values.string[vr as usize].as_str()).unwrap_or_default();
            self.strings_out.push(c);
        }
        Ok(&self.strings_out)
    }

    fn get<T: Copy>(
        &mut self,
        vrs: &[u32],
        out: &mut [T],
        slot: Slot,
        fname: &str,
        read: fn(&Values, usize) -> T,
    ) -> Status {
        if let Err(s) = self.begin(Call::Get, fname) {
            return s;
        }
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            if let Err(s) = self.check_vr(fname, slot, *vr) {
                return s;
            }
            *o = read(&self.values, *vr as usize);
        }
        Status::Ok
    }

    /// Whether `var` may be set now (FMI 2.0.4 §4.2.4, conditions 1, 3 and 6).
    fn settable(&self, var: &vars::Variable) -> Result<(), String> {
        match (var.causality, self.state) {
            (Causality::Output, _) => Err("it is an output".into()),
            (Causality::Parameter, ModelState::StepComplete)
                if var.variability == Variability::Fixed =>
            {
                Err(
                    "it is a fixed parameter and can only be set before fmi2ExitInitializationMode"
                        .into(),
                )
            }
            _ => Ok(()),
        }
    }

    /// `fmi2SetReal`. A non-finite value, or one outside the variable's [min, max], is
    /// refused: for an input the last good value is kept and `fmi2Warning` returned; for a
    /// parameter it is `fmi2Error`.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        if let Err(s) = self.begin(Call::Set, "fmi2SetReal") {
            return s;
        }
        let mut status = Status::Ok;
        for (&vr, &x) in vrs.iter().zip(values) {
            let var = match self.check_vr("fmi2SetReal", Slot::Real, vr) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if let Err(why) = self.settable(var) {
                let msg = format!("fmi2SetReal: {} cannot be set now: {why}", var.name);
                return self.fail(&msg);
            }
            if !(x.is_finite() && x >= var.min && x <= var.max) {
                let msg = format!(
                    "fmi2SetReal: {} = {x} refused: it must be finite and within [{}, {}] {}",
                    var.name, var.min, var.max, var.unit
                );
                if var.causality == Causality::Input {
                    let msg = format!(
                        "{msg}; the last good value {} is kept",
                        self.values.real[vr as usize]
                    );
                    self.log(Status::Warning, "logStatusWarning", &msg);
                    status = status.max(Status::Warning);
                    continue;
                }
                return self.fail(&msg);
            }
            self.note_parameter_change(var);
            self.values.real[vr as usize] = x;
        }
        status
    }

    /// `fmi2SetInteger` (Integer and Enumeration variables).
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        if let Err(s) = self.begin(Call::Set, "fmi2SetInteger") {
            return s;
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            let var = match self.check_vr("fmi2SetInteger", Slot::Integer, vr) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if let Err(why) = self.settable(var) {
                let msg = format!("fmi2SetInteger: {} cannot be set now: {why}", var.name);
                return self.fail(&msg);
            }
            if !var.items.is_empty() {
                let accepted =
                    var.items.iter().any(|(_, v)| *v == x) || (var.alias_of.is_some() && x == 0);
                if !accepted {
                    return self.refuse_item(var, x);
                }
                self.note_parameter_change(var);
                self.values.integer[vr as usize] = x;
                continue;
            }
            let xf = f64::from(x);
            if var.kind == Kind::Integer && !(xf >= var.min && xf <= var.max) {
                let msg = format!(
                    "fmi2SetInteger: {} = {x} refused: it must be within [{}, {}]",
                    var.name, var.min, var.max
                );
                return self.fail(&msg);
            }
            self.note_parameter_change(var);
            self.values.integer[vr as usize] = x;
        }
        Status::Ok
    }

    /// Refuses a value that is not an item of the Enumeration `var` (or, for its Integer
    /// alias, neither 0 nor an item): `fmi2Error`, naming the variable and the items.
    #[cold]
    #[inline(never)]
    fn refuse_item(&mut self, var: &vars::Variable, x: i32) -> Status {
        let items: Vec<String> = var
            .items
            .iter()
            .map(|(n, v)| format!("{v} ({n})"))
            .collect();
        let msg = match var.alias_of.and_then(|e| vars::by_vr(Slot::Integer, e)) {
            Some(e) => format!(
                "fmi2SetInteger: {} = {x} refused: it must be 0 (leave the choice to {}) or one of {}",
                var.name,
                e.name,
                items.join(", ")
            ),
            None => format!(
                "fmi2SetInteger: {} = {x} refused: it is not an item of the enumeration; it must be one of {}",
                var.name,
                items.join(", ")
            ),
        };
        self.fail(&msg)
    }

    /// `fmi2SetBoolean`: any non-zero `fmi2Boolean` is true.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        if let Err(s) = self.begin(Call::Set, "fmi2SetBoolean") {
            return s;
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            let var = match self.check_vr("fmi2SetBoolean", Slot::Boolean, vr) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if let Err(why) = self.settable(var) {
                let msg = format!("fmi2SetBoolean: {} cannot be set now: {why}", var.name);
                return self.fail(&msg);
            }
            self.note_parameter_change(var);
            self.values.boolean[vr as usize] = x != 0;
        }
        Status::Ok
    }

    /// `fmi2SetString`. Each value is the bytes of a C string without its NUL, or `None`
    /// for a NULL pointer; NULL, text that is not UTF-8 or longer than [`MAX_STRING_BYTES`]
    /// is refused (`fmi2Error`, naming the variable). Values before the refused one are set.
    pub fn set_string(&mut self, vrs: &[u32], values: &[Option<&[u8]>]) -> Status {
        const F: &str = "fmi2SetString";
        if let Err(s) = self.begin(Call::Set, F) {
            return s;
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            let var = match self.check_vr(F, Slot::String, vr) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if let Err(why) = self.settable(var) {
                let msg = format!("{F}: {} cannot be set now: {why}", var.name);
                return self.fail(&msg);
            }
            let text = match x.map(std::str::from_utf8) {
                None => Err("the value is NULL".to_string()),
                Some(Err(e)) => Err(format!(
                    "the value is not UTF-8 (byte {} is not)",
                    e.valid_up_to()
                )),
                Some(Ok(t)) if t.len() > MAX_STRING_BYTES => Err(format!(
                    "the value has {} bytes, more than the {MAX_STRING_BYTES} a String may have",
                    t.len()
                )),
                Some(Ok(t)) => Ok(t),
            };
            match text {
                Ok(t) => {
                    self.note_parameter_change(var);
                    let v = &mut self.values.string[vr as usize];
                    v.clear();
                    v.push_str(t);
                }
                Err(why) => {
                    let msg = format!("{F}: {} refused: {why}", var.name);
                    return self.fail(&msg);
                }
            }
        }
        Status::Ok
    }

    /// The FMI 3.0 array `var` (an FMI 3.0-only variable) read into `out`, one value per
    /// element, row-major (FMI 3.0 §2.2.6.3).
    pub fn get_array(&mut self, var: &vars::Variable, out: &mut [f64]) -> Status {
        if let Err(s) = self.begin(Call::Get, "fmi3GetFloat64") {
            return s;
        }
        let at = var.vr as usize;
        out.copy_from_slice(&self.values.array[at..at + out.len()]);
        Status::Ok
    }

    /// Sets the FMI 3.0 array `var` from `values` (every element, row-major). A non-finite
    /// element is refused as a scalar input is: it keeps its last good value, and the call
    /// returns a warning naming the element (`name[row,column]`, 1-based).
    pub fn set_array(&mut self, var: &vars::Variable, values: &[f64]) -> Status {
        const F: &str = "fmi3SetFloat64";
        if let Err(s) = self.begin(Call::Set, F) {
            return s;
        }
        if let Err(why) = self.settable(var) {
            let msg = format!("{F}: {} cannot be set now: {why}", var.name);
            return self.fail(&msg);
        }
        let at = var.vr as usize;
        let cols = var.dimensions.last().copied().unwrap_or(1).max(1);
        let mut refused = None;
        for (k, (slot, &x)) in self.values.array[at..at + values.len()]
            .iter_mut()
            .zip(values)
            .enumerate()
        {
            if x.is_finite() && x >= var.min && x <= var.max {
                *slot = x;
            } else if refused.is_none() {
                refused = Some((k, x));
            }
        }
        match refused {
            None => Status::Ok,
            Some((k, x)) => {
                let msg = format!(
                    "{F}: {}[{},{}] = {x} refused: every element must be finite; the refused elements keep their last good values",
                    var.name,
                    k / cols + 1,
                    k % cols + 1
                );
                self.log(Status::Warning, "logStatusWarning", &msg);
                Status::Warning
            }
        }
    }

    /// Called before a value is written: the first tunable change after a step keeps the
    /// parameter values in effect (for FMU states) and schedules the retune.
    fn note_parameter_change(&mut self, var: &vars::Variable) {
        if var.causality == Causality::Parameter
            && self.state == ModelState::StepComplete
            && self.applied.is_none()
        {
            self.publish_perception();
            self.applied = Some(self.values.clone());
        }
    }

    /// `fmi2DoStep`.
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        if let Err(s) = self.begin(Call::DoStep, "fmi2DoStep") {
            return s;
        }
        if !(h.is_finite() && h > 0.0) {
            let msg = format!("fmi2DoStep: communicationStepSize = {h} must be finite and > 0");
            return self.fail(&msg);
        }
        if !t.is_finite() || !close(t, self.time) {
            let msg = format!(
                "fmi2DoStep: currentCommunicationPoint = {t:.17} but the FMU is at {:.17}",
                self.time
            );
            return self.fail(&msg);
        }
        if let Some(stop) = self.stop_time
            && t + h > stop
            && !close(t + h, stop)
        {
            let msg = format!(
                "fmi2DoStep: the step to {} would pass stopTime = {stop}",
                t + h
            );
            return self.fail(&msg);
        }
        let max_step = self.values.real[vars::real::SOLVER_MAX_STEP as usize];
        if (h / max_step - 1e-9).ceil() > MAX_INTERNAL_STEPS {
            let msg = format!(
                "fmi2DoStep: communicationStepSize = {h} would take more than {MAX_INTERNAL_STEPS:e} internal steps of solver.maxStep = {max_step} s; use shorter communication steps"
            );
            return self.fail(&msg);
        }
        let inputs = self.inputs();
        let Some(pipeline) = self.pipeline.as_mut() else {
            return self.fail("fmi2DoStep: internal error: no pipeline after initialisation");
        };
        if self.applied.take().is_some()
            && let Err(e) = pipeline.retune(&self.values)
        {
            let msg = format!("fmi2DoStep: retuning failed: {e}");
            return self.fail(&msg);
        }
        // mpc.preview.useArray is fixed: as set at initialisation (refused there in FMI 2.0).
        let array = self.values.boolean[vars::boolean::MPC_PREVIEW_USE_ARRAY as usize]
            .then_some(&self.values.array[..]);
        pipeline.advance_at(&inputs, h, t, array);
        self.publish_motion();
        self.time = t + h;
        Status::Ok
    }

    /// The vehicle inputs as they stand in the values.
    fn inputs(&self) -> Inputs {
        inputs_of(&self.values)
    }

    /// The preview in force (read from `mpc.preview.file`), if any.
    pub fn preview(&self) -> Option<&preview_file::Table> {
        self.preview.as_deref()
    }

    /// Writes the pipeline's outputs, converted to the user's frame, into the values.
    fn publish(&mut self) {
        self.publish_motion();
        self.publish_perception();
    }

    /// Writes the platform outputs, `status.limited` and the FD301 commands of the last
    /// step (in the user's frame, as the pipeline gives them) into the values; the
    /// `perception.*` ones are left to [`Instance::publish_perception`].
    fn publish_motion(&mut self) {
        self.perception_pending = true;
        let Some(p) = self.pipeline.as_ref() else {
            return;
        };
        let o: Outputs = p.motion_outputs();
        let r = &mut self.values.real;
        use vars::real as R;
        put3(
            r,
            [R::PLATFORM_SURGE, R::PLATFORM_SWAY, R::PLATFORM_HEAVE],
            o.platform.position,
        );
        put3(
            r,
            [R::PLATFORM_ROLL, R::PLATFORM_PITCH, R::PLATFORM_YAW],
            o.platform.attitude,
        );
        put3(
            r,
            [
                R::PLATFORM_VELOCITY_SURGE,
                R::PLATFORM_VELOCITY_SWAY,
                R::PLATFORM_VELOCITY_HEAVE,
            ],
            o.platform.velocity,
        );
        put3(
            r,
            [
                R::PLATFORM_VELOCITY_ROLL,
                R::PLATFORM_VELOCITY_PITCH,
                R::PLATFORM_VELOCITY_YAW,
            ],
            o.platform.attitude_rate,
        );
        put3(
            r,
            [
                R::PLATFORM_ACCELERATION_SURGE,
                R::PLATFORM_ACCELERATION_SWAY,
                R::PLATFORM_ACCELERATION_HEAVE,
            ],
            o.platform.acceleration,
        );
        put3(
            r,
            [
                R::PLATFORM_ACCELERATION_ROLL,
                R::PLATFORM_ACCELERATION_PITCH,
                R::PLATFORM_ACCELERATION_YAW,
            ],
            o.platform.attitude_acceleration,
        );
        self.values.boolean[vars::boolean::STATUS_LIMITED as usize] = o.limited;
        r[R::FD301_HEAVE as usize] = o.fd301.heave;
        r[R::FD301_ROLL as usize] = o.fd301.roll;
        r[R::FD301_PITCH as usize] = o.fd301.pitch;
        self.values.boolean[vars::boolean::FD301_SATURATED as usize] = o.fd301.saturated;
    }

    /// Writes the `perception.*` outputs into the values if [`Instance::publish_motion`]
    /// left them.
    fn publish_perception(&mut self) {
        if !self.perception_pending {
            return;
        }
        self.perception_pending = false;
        let Some(p) = self.pipeline.as_mut() else {
            return;
        };
        let o: Outputs = p.outputs();
        let r = &mut self.values.real;
        use vars::real as R;
        let streams = [
            (
                &o.vehicle,
                [
                    R::PERCEPTION_VEHICLE_ANGULAR_VELOCITY_X,
                    R::PERCEPTION_VEHICLE_ANGULAR_VELOCITY_Y,
                    R::PERCEPTION_VEHICLE_ANGULAR_VELOCITY_Z,
                ],
                [
                    R::PERCEPTION_VEHICLE_SPECIFIC_FORCE_X,
                    R::PERCEPTION_VEHICLE_SPECIFIC_FORCE_Y,
                    R::PERCEPTION_VEHICLE_SPECIFIC_FORCE_Z,
                ],
                [
                    R::PERCEPTION_VEHICLE_VOR_X,
                    R::PERCEPTION_VEHICLE_VOR_Y,
                    R::PERCEPTION_VEHICLE_VOR_Z,
                ],
                [
                    R::PERCEPTION_VEHICLE_TILT_ROLL,
                    R::PERCEPTION_VEHICLE_TILT_PITCH,
                ],
            ),
            (
                &o.simulator,
                [
                    R::PERCEPTION_SIMULATOR_ANGULAR_VELOCITY_X,
                    R::PERCEPTION_SIMULATOR_ANGULAR_VELOCITY_Y,
                    R::PERCEPTION_SIMULATOR_ANGULAR_VELOCITY_Z,
                ],
                [
                    R::PERCEPTION_SIMULATOR_SPECIFIC_FORCE_X,
                    R::PERCEPTION_SIMULATOR_SPECIFIC_FORCE_Y,
                    R::PERCEPTION_SIMULATOR_SPECIFIC_FORCE_Z,
                ],
                [
                    R::PERCEPTION_SIMULATOR_VOR_X,
                    R::PERCEPTION_SIMULATOR_VOR_Y,
                    R::PERCEPTION_SIMULATOR_VOR_Z,
                ],
                [
                    R::PERCEPTION_SIMULATOR_TILT_ROLL,
                    R::PERCEPTION_SIMULATOR_TILT_PITCH,
                ],
            ),
        ];
        for (p, w, sf, vor, tilt) in streams {
            put3(r, w, p.angular_velocity);
            put3(r, sf, p.specific_force);
            put3(r, vor, p.vor);
            r[tilt[0] as usize] = p.tilt_roll;
            r[tilt[1] as usize] = p.tilt_pitch;
        }
        r[R::PERCEPTION_ERROR_SPECIFIC_FORCE as usize] = o.error_specific_force;
        r[R::PERCEPTION_ERROR_ANGULAR_VELOCITY as usize] = o.error_angular_velocity;
        r[R::PERCEPTION_ERROR_VOR as usize] = o.error_vor;
    }

    /// A copy of the dynamic state (the pipeline only where it is used again: stepComplete).
    fn capture(&self) -> SavedState {
        let stepping = self.state == ModelState::StepComplete;
        SavedState {
            model_state: self.state,
            values: self.values.clone(),
            applied: self.applied.clone().filter(|_| stepping),
            pipeline: self.pipeline.clone().filter(|_| stepping),
            start_time: self.start_time,
            stop_time: self.stop_time,
            time: self.time,
            preview: self.preview.clone().filter(|_| stepping),
        }
    }

    /// Puts `s` into a box of this instance and returns its handle (the box's address).
    fn adopt(&mut self, s: SavedState) -> usize {
        let b = Box::new(s);
        let id = &*b as *const SavedState as usize;
        self.states.insert(id, b);
        id
    }

    fn unknown_state(&mut self, fname: &str, id: usize) -> Status {
        let msg = if id == 0 {
            format!("{fname}: the FMU state is NULL")
        } else {
            format!(
                "{fname}: the FMU state is not one of this instance's (freed already, or from another instance?)"
            )
        };
        self.fail(&msg)
    }

    /// The number of FMU states this instance holds (freed with it at the latest).
    pub fn fmu_states(&self) -> usize {
        self.states.len()
    }

    /// `fmi2GetFMUstate`: `prev` is `*FMUstate` on entry; 0 asks for a new state, else
    /// `prev` must be a state of this instance, which is overwritten in place. Returns the
    /// state's handle.
    pub fn get_fmu_state(&mut self, prev: usize) -> Result<usize, Status> {
        self.begin(Call::GetFmuState, "fmi2GetFMUstate")?;
        self.publish_perception();
        let s = self.capture();
        if prev == 0 {
            return Ok(self.adopt(s));
        }
        match self.states.get_mut(&prev) {
            Some(b) => {
                **b = s;
                Ok(prev)
            }
            None => Err(self.unknown_state("fmi2GetFMUstate", prev)),
        }
    }

    /// `fmi2SetFMUstate`: restores a state of this instance (which remains valid).
    pub fn set_fmu_state(&mut self, id: usize) -> Status {
        if let Err(s) = self.begin(Call::SetFmuState, "fmi2SetFMUstate") {
            return s;
        }
        let Some(saved) = self.states.get(&id) else {
            return self.unknown_state("fmi2SetFMUstate", id);
        };
        let saved = saved.as_ref();
        self.state = saved.model_state;
        self.values.clone_from(&saved.values);
        // Captured with every output written.
        self.perception_pending = false;
        self.applied.clone_from(&saved.applied);
        self.pipeline.clone_from(&saved.pipeline);
        self.start_time = saved.start_time;
        self.stop_time = saved.stop_time;
        self.time = saved.time;
        self.preview.clone_from(&saved.preview);
        self.log(Status::Ok, "logEvents", "FMU state restored");
        Status::Ok
    }

    /// `fmi2FreeFMUstate`: 0 (a NULL state) is ignored.
    pub fn free_fmu_state(&mut self, id: usize) -> Status {
        if let Err(s) = self.begin(Call::SetFmuState, "fmi2FreeFMUstate") {
            return s;
        }
        if id == 0 {
            return Status::Ok;
        }
        match self.states.remove(&id) {
            Some(_) => Status::Ok,
            None => self.unknown_state("fmi2FreeFMUstate", id),
        }
    }

    fn encoded(&mut self, fname: &str, id: usize) -> Result<Vec<u8>, Status> {
        self.begin(Call::SetFmuState, fname)?;
        match self.states.get_mut(&id) {
            Some(b) => Ok(serialized::encode(b)),
            None => Err(self.unknown_state(fname, id)),
        }
    }

    /// `fmi2SerializedFMUstateSize`.
    pub fn serialized_fmu_state_size(&mut self, id: usize) -> Result<usize, Status> {
        self.encoded("fmi2SerializedFMUstateSize", id)
            .map(|b| b.len())
    }

    /// `fmi2SerializeFMUstate` into `out`, which must hold at least
    /// `fmi2SerializedFMUstateSize` bytes (the state takes exactly that many).
    pub fn serialize_fmu_state(&mut self, id: usize, out: &mut [u8]) -> Status {
        let bytes = match self.encoded("fmi2SerializeFMUstate", id) {
            Ok(b) => b,
            Err(s) => return s,
        };
        match out.get_mut(..bytes.len()) {
            Some(o) => {
                o.copy_from_slice(&bytes);
                Status::Ok
            }
            None => {
                let msg = format!(
                    "fmi2SerializeFMUstate: size = {} is too small: the state takes {} bytes (fmi2SerializedFMUstateSize)",
                    out.len(),
                    bytes.len()
                );
                self.fail(&msg)
            }
        }
    }

    /// `fmi2DeSerializeFMUstate`: checks `bytes` and makes them a state of this instance (see
    /// `serialized` for the format and the checks). `prev` is `*FMUstate` on entry: a state of
    /// this instance is overwritten in place (as fmi2GetFMUstate does; FMI 2.0 leaves it
    /// open), anything else is ignored and a new state made.
    pub fn deserialize_fmu_state(&mut self, prev: usize, bytes: &[u8]) -> Result<usize, Status> {
        self.begin(Call::SetFmuState, "fmi2DeSerializeFMUstate")?;
        match serialized::decode(bytes) {
            Ok(s) => match self.states.get_mut(&prev) {
                Some(b) => {
                    **b = s;
                    Ok(prev)
                }
                None => Ok(self.adopt(s)),
            },
            Err(e) => {
                let msg = format!("fmi2DeSerializeFMUstate: refused: {e}");
                Err(self.fail(&msg))
            }
        }
    }

    /// `fmi2GetStatus` and its typed variants, by kind.
    pub fn status_kind(&mut self, fname: &str, kind: i32) -> Result<StatusKind, Status> {
        self.begin(Call::GetStatus, fname)?;
        StatusKind::from_fmi(kind).ok_or_else(|| {
            let msg = format!("{fname}: unknown fmi2StatusKind {kind}");
            self.fail(&msg)
        })
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&self) -> f64 {
        self.time
    }

    /// Logs why a status kind cannot be given, and returns `fmi2Discard`.
    pub fn no_status(&mut self, fname: &str, kind: StatusKind) -> Status {
        let msg = format!(
            "{fname}: {kind:?} is not available: fmi2DoStep is synchronous and never pending"
        );
        self.log(Status::Discard, "logStatusDiscard", &msg);
        Status::Discard
    }

    /// A function this FMU does not offer: logs why and returns `fmi2Error`, after the
    /// state-machine check (so an out-of-sequence call is reported as such).
    pub fn unsupported(&mut self, call: Call, fname: &str, why: &str) -> Status {
        if let Err(s) = self.begin(call, fname) {
            return s;
        }
        let msg = format!("{fname}: not supported: {why}");
        self.fail(&msg)
    }
}

/// The vehicle inputs as they stand in `values`.
pub(crate) fn inputs_of(values: &Values) -> Inputs {
    let r = &values.real;
    let g = |vr: u32| r[vr as usize];
    use vars::real as R;
    Inputs {
        acceleration: Vector3::new(
            g(R::VEHICLE_ACCELERATION_X),
            g(R::VEHICLE_ACCELERATION_Y),
            g(R::VEHICLE_ACCELERATION_Z),
        ),
        angular_velocity: Vector3::new(
            g(R::VEHICLE_ANGULAR_VELOCITY_X),
            g(R::VEHICLE_ANGULAR_VELOCITY_Y),
            g(R::VEHICLE_ANGULAR_VELOCITY_Z),
        ),
        roll: g(R::VEHICLE_ATTITUDE_ROLL),
        pitch: g(R::VEHICLE_ATTITUDE_PITCH),
        vehicle: crate::vehicle::OtherInputs {
            velocity: Vector3::new(
                g(R::VEHICLE_VELOCITY_X),
                g(R::VEHICLE_VELOCITY_Y),
                g(R::VEHICLE_VELOCITY_Z),
            ),
            yaw: g(R::VEHICLE_ATTITUDE_YAW),
            quaternion: [
                g(R::VEHICLE_ATTITUDE_QUATERNION_W),
                g(R::VEHICLE_ATTITUDE_QUATERNION_X),
                g(R::VEHICLE_ATTITUDE_QUATERNION_Y),
                g(R::VEHICLE_ATTITUDE_QUATERNION_Z),
            ],
            euler_rates: Vector3::new(
                g(R::VEHICLE_EULER_RATE_ROLL),
                g(R::VEHICLE_EULER_RATE_PITCH),
                g(R::VEHICLE_EULER_RATE_YAW),
            ),
            angular_acceleration: Vector3::new(
                g(R::VEHICLE_ANGULAR_ACCELERATION_X),
                g(R::VEHICLE_ANGULAR_ACCELERATION_Y),
                g(R::VEHICLE_ANGULAR_ACCELERATION_Z),
            ),
        },
    }
}

/// Writes a vector to three Real values.
fn put3(r: &mut [f64], vrs: [u32; 3], v: Vector3<f64>) {
    for (vr, x) in vrs.iter().zip(v.iter()) {
        r[*vr as usize] = *x;
    }
}

/// The local folder of an `fmuResourceLocation` URI (FMI 2.0.4 §2.1.5; docs/fmi-conformance.md
/// §1.8): `file:///abs`, `file:/abs` and `file://localhost/abs`, percent-decoded exactly once.
/// `None` for other schemes or hosts, or a malformed escape.
pub fn resource_path(uri: &str) -> Option<std::path::PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(r) = rest.strip_prefix("//") {
        // authority: empty or localhost
        let (host, p) = r.split_at(r.find('/')?);
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        p
    } else {
        rest
    };
    if !path.starts_with('/') {
        return None;
    }
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Some(std::path::PathBuf::from(String::from_utf8(out).ok()?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math;
    use std::path::PathBuf;

    #[test]
    fn the_perception_range_holds_exactly_the_perception_outputs() {
        for v in vars::VARIABLES.iter().filter(|v| v.slot() == Slot::Real) {
            assert_eq!(
                PERCEPTION_VRS.contains(&v.vr),
                v.name.starts_with("perception."),
                "{} (vr {})",
                v.name,
                v.vr
            );
        }
    }

    #[test]
    fn resource_uris_in_every_form() {
        let want = Some(PathBuf::from("/a b/résumé/resources"));
        assert_eq!(
            resource_path("file:///a%20b/r%C3%A9sum%C3%A9/resources"),
            want
        );
        assert_eq!(resource_path("file:/a b/résumé/resources"), want);
        assert_eq!(
            resource_path("file://localhost/a%20b/résumé/resources"),
            want
        );
        // decoded once only: %2520 is a literal %20
        assert_eq!(
            resource_path("file:///x%2520y"),
            Some(PathBuf::from("/x%20y"))
        );
        assert_eq!(resource_path("file:///r/"), Some(PathBuf::from("/r/")));
        assert_eq!(resource_path("http://host/r"), None);
        assert_eq!(resource_path("file://otherhost/r"), None);
        assert_eq!(resource_path("file:///bad%zz"), None);
        assert_eq!(resource_path("file://C:/r"), None);
    }

    fn logged() -> (std::rc::Rc<std::cell::RefCell<Vec<String>>>, LogFn) {
        let log = std::rc::Rc::new(std::cell::RefCell::new(Vec::new()));
        let l2 = log.clone();
        (
            log,
            Box::new(move |s, c, m| l2.borrow_mut().push(format!("{s:?} {c} {m}"))),
        )
    }

    #[test]
    fn wrong_guid_and_model_exchange_are_refused() {
        let (log, f) = logged();
        assert!(Instance::new("a", true, "{nope}", false, f).is_none());
        assert!(log.borrow()[0].contains("Wrong GUID"));
        let (_, f) = logged();
        assert!(Instance::new("a", false, vars::GUID, false, f).is_none());
        let (_, f) = logged();
        assert!(Instance::new("  ", true, vars::GUID, false, f).is_none());
    }

    #[test]
    fn illegal_call_sequence_is_an_error() {
        let (log, f) = logged();
        let mut i = Instance::new("a", true, vars::GUID, false, f).unwrap();
        assert_eq!(i.do_step(0.0, 1e-3), Status::Error);
        assert!(
            log.borrow()
                .last()
                .unwrap()
                .contains("Illegal call sequence")
        );
        assert_eq!(i.state(), ModelState::Error);
        assert_eq!(i.terminate(), Status::Error);
        assert_eq!(i.reset(), Status::Ok);
        assert_eq!(i.state(), ModelState::Instantiated);
    }

    #[test]
    fn fixed_parameters_cannot_change_after_initialisation_and_inputs_are_checked() {
        let (log, f) = logged();
        let mut i = Instance::new("a", true, vars::GUID, false, f).unwrap();
        assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
        assert_eq!(i.enter_initialization_mode(), Status::Ok);
        assert_eq!(
            i.exit_initialization_mode(),
            Status::Ok,
            "{:?}",
            log.borrow()
        );
        let ax = vars::real::VEHICLE_ACCELERATION_X;
        assert_eq!(i.set_real(&[ax], &[2.0]), Status::Ok);
        assert_eq!(i.set_real(&[ax], &[f64::NAN]), Status::Warning);
        assert!(
            log.borrow()
                .last()
                .unwrap()
                .contains("vehicle.acceleration.x")
        );
        let mut out = [0.0];
        assert_eq!(i.do_step(0.0, 1e-3), Status::Ok);
        assert_eq!(i.get_real(&[ax], &mut out), Status::Ok);
        assert_eq!(out[0], 2.0);
        assert_eq!(
            i.set_real(&[vars::real::SOLVER_MAX_STEP], &[1e-3]),
            Status::Error
        );
        assert!(log.borrow().last().unwrap().contains("fixed parameter"));
    }

    #[test]
    fn perception_outputs_read_late_equal_those_read_every_step() {
        // Two instances on the same moving input; `b` reads every output after every step,
        // `a` reads only the platform outputs until the end, then everything. Equal bits.
        let start = || {
            let (_, f) = logged();
            let mut i = Instance::new("a", true, vars::GUID, false, f).unwrap();
            i.setup_experiment(None, 0.0, None);
            i.enter_initialization_mode();
            assert_eq!(i.exit_initialization_mode(), Status::Ok);
            i
        };
        let (mut a, mut b) = (start(), start());
        let all: Vec<u32> = (0..vars::N_REAL as u32).collect();
        let platform: Vec<u32> =
            (vars::real::PLATFORM_SURGE..=vars::real::PLATFORM_VELOCITY_YAW).collect();
        let (mut out_a, mut out_b) = (vec![0.0; all.len()], vec![0.0; all.len()]);
        let mut p = vec![0.0; platform.len()];
        for k in 0..500 {
            let t = k as f64 * 1e-3;
            let u = [
                2.0 * math::sin(3.0 * t),
                -1.5 * math::cos(2.0 * t),
                0.3 * math::sin(t),
                0.2 * math::sin(5.0 * t),
            ];
            let vrs = [
                vars::real::VEHICLE_ACCELERATION_X,
                vars::real::VEHICLE_ACCELERATION_Y,
                vars::real::VEHICLE_ANGULAR_VELOCITY_Y,
                vars::real::VEHICLE_ANGULAR_VELOCITY_Z,
            ];
            for i in [&mut a, &mut b] {
                assert_eq!(i.set_real(&vrs, &u), Status::Ok);
                assert_eq!(i.do_step(t, 1e-3), Status::Ok);
            }
            assert_eq!(a.get_real(&platform, &mut p), Status::Ok);
            assert_eq!(b.get_real(&all, &mut out_b), Status::Ok);
        }
        assert_eq!(a.get_real(&all, &mut out_a), Status::Ok);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&out_a), bits(&out_b));
        let err = vars::real::PERCEPTION_ERROR_SPECIFIC_FORCE as usize;
        assert!(out_a[err] > 0.0, "the perception outputs moved");
    }

    fn initialised(alg: Option<i32>, code: Option<i32>) -> (Instance, String) {
        let (log, f) = logged();
        let mut i = Instance::new("a", true, vars::GUID, true, f).unwrap();
        // set in either order: the rule does not depend on it
        if let Some(c) = code {
            assert_eq!(
                i.set_integer(&[vars::integer::ALGORITHM_CODE], &[c]),
                Status::Ok
            );
        }
        if let Some(a) = alg {
            assert_eq!(i.set_integer(&[vars::integer::ALGORITHM], &[a]), Status::Ok);
        }
        i.setup_experiment(None, 0.0, None);
        i.enter_initialization_mode();
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        let text = log.borrow().join("\n");
        (i, text)
    }

    #[test]
    fn the_integer_alias_overrides_the_enumeration_unless_it_is_0() {
        for (alg, code, want) in [
            (None, None, "algorithm = classical (1)"), // the declared default
            (Some(1), None, "algorithm = classical (1)"),
            (Some(1), Some(0), "algorithm = classical (1)"),
            (None, Some(3), "algorithm = optimal (3, from algorithmCode)"),
            (
                Some(2),
                Some(3),
                "algorithm = optimal (3, from algorithmCode)",
            ),
        ] {
            let (mut i, text) = initialised(alg, code);
            assert!(text.contains(want), "{alg:?} {code:?}: {text}");
            // both read back what was set
            let mut out = [0; 2];
            let vrs = [vars::integer::ALGORITHM, vars::integer::ALGORITHM_CODE];
            assert_eq!(i.get_integer(&vrs, &mut out), Status::Ok);
            assert_eq!(out, [alg.unwrap_or(1), code.unwrap_or(0)]);
        }
    }

    #[test]
    fn every_enumeration_has_an_alias_with_its_items_causality_and_variability() {
        let enums: Vec<_> = vars::VARIABLES
            .iter()
            .filter(|v| v.kind == Kind::Enumeration)
            .collect();
        assert!(enums.len() >= 3);
        for e in enums {
            let a = vars::alias_of_enumeration(e.vr).unwrap();
            assert_eq!(a.name, format!("{}Code", e.name));
            assert_eq!(a.kind, Kind::Integer);
            assert_eq!((a.causality, a.variability), (e.causality, e.variability));
            assert_eq!(a.items, e.items);
            assert_eq!((a.start, a.min), (0.0, 0.0));
            let max = e.items.iter().map(|(_, v)| *v).max().unwrap();
            assert_eq!(a.max, f64::from(max));
        }
    }

    #[test]
    fn an_invalid_enumeration_value_is_refused_when_set() {
        let (log, f) = logged();
        let mut i = Instance::new("a", true, vars::GUID, false, f).unwrap();
        for (vr, x, name) in [
            (vars::integer::ALGORITHM, 99, "algorithm = 99"),
            (vars::integer::ALGORITHM, 0, "algorithm = 0"),
            (vars::integer::FRAME, 3, "frame = 3"),
            (vars::integer::ALGORITHM_CODE, 99, "algorithmCode = 99"),
            (vars::integer::ALGORITHM_CODE, -1, "algorithmCode = -1"),
            (
                vars::integer::VEHICLE_ACCELERATION_KIND_CODE,
                3,
                "vehicle.accelerationKindCode = 3",
            ),
        ] {
            assert_eq!(i.set_integer(&[vr], &[x]), Status::Error, "{name}");
            let last = log.borrow().last().unwrap().clone();
            assert!(last.contains(name) && last.contains("refused"), "{last}");
            assert_eq!(i.state(), ModelState::Error);
            assert_eq!(i.reset(), Status::Ok);
        }
        assert!(log.borrow().iter().any(|m| {
            m.contains("it must be one of 1 (classical), 2 (adaptive), 3 (optimal), 4 (cnsBased)")
        }));
        // nothing was stored: the defaults initialise
        i.setup_experiment(None, 0.0, None);
        i.enter_initialization_mode();
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
    }

    #[test]
    fn logging_on_at_instantiation_leaves_the_call_trace_off() {
        let (_, f) = logged();
        let mut i = Instance::new("a", true, vars::GUID, true, f).unwrap();
        assert!(!i.logs_calls());
        assert_eq!(i.set_debug_logging(true, &[CALLS_CATEGORY]), Status::Ok);
        assert!(i.logs_calls());
        assert_eq!(i.set_debug_logging(false, &[CALLS_CATEGORY]), Status::Ok);
        assert!(!i.logs_calls());
        assert_eq!(i.set_debug_logging(true, &[]), Status::Ok, "all categories");
        assert!(i.logs_calls());
        assert_eq!(i.set_debug_logging(false, &[]), Status::Ok);
        assert_eq!(i.set_debug_logging(true, &["logAll"]), Status::Ok);
        assert!(i.logs_calls());
    }

    #[test]
    fn platform_accelerations_are_the_rate_of_the_platform_velocities() {
        let (_, f) = logged();
        let mut i = Instance::new("a", true, vars::GUID, false, f).unwrap();
        i.set_integer(&[vars::integer::ALGORITHM], &[1]);
        i.setup_experiment(None, 0.0, None);
        i.enter_initialization_mode();
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        use vars::real as R;
        let vel = [
            R::PLATFORM_VELOCITY_SURGE,
            R::PLATFORM_VELOCITY_SWAY,
            R::PLATFORM_VELOCITY_HEAVE,
            R::PLATFORM_VELOCITY_ROLL,
            R::PLATFORM_VELOCITY_PITCH,
            R::PLATFORM_VELOCITY_YAW,
        ];
        let acc = [
            R::PLATFORM_ACCELERATION_SURGE,
            R::PLATFORM_ACCELERATION_SWAY,
            R::PLATFORM_ACCELERATION_HEAVE,
            R::PLATFORM_ACCELERATION_ROLL,
            R::PLATFORM_ACCELERATION_PITCH,
            R::PLATFORM_ACCELERATION_YAW,
        ];
        let (mut v0, mut v1, mut a) = ([0.0; 6], [0.0; 6], [0.0; 6]);
        let h = 1e-3; // one internal step per communication step
        let mut peak = [0.0f64; 6];
        for k in 0..2000 {
            let t = k as f64 * h;
            let u = [
                2.0 * math::sin(3.0 * t),
                -1.0,
                // heave has its own input: the classical washout's heave is not driven by tilt
                1.5 * math::sin(4.0 * t),
                0.3 * math::sin(t),
                0.2 * math::sin(5.0 * t),
            ];
            let vrs = [
                R::VEHICLE_ACCELERATION_X,
                R::VEHICLE_ACCELERATION_Y,
                R::VEHICLE_ACCELERATION_Z,
                R::VEHICLE_ANGULAR_VELOCITY_X,
                R::VEHICLE_ANGULAR_VELOCITY_Z,
            ];
            assert_eq!(i.set_real(&vrs, &u), Status::Ok);
            assert_eq!(i.do_step(t, h), Status::Ok);
            i.get_real(&vel, &mut v1);
            i.get_real(&acc, &mut a);
            for j in 0..6 {
                let fd = (v1[j] - v0[j]) / h;
                assert!(
                    (fd - a[j]).abs() <= 1e-9 * (1.0 + a[j].abs()) / h,
                    "axis {j} step {k}: {fd} vs {}",
                    a[j]
                );
                peak[j] = peak[j].max(a[j].abs());
            }
            v0 = v1;
        }
        assert!(peak.iter().all(|&p| p > 1e-3), "every axis moved: {peak:?}");
    }

    /// A temporary folder of this test process, removed when dropped.
    struct TempDir(PathBuf);
    impl TempDir {
        fn new(tag: &str) -> Self {
            let d = std::env::temp_dir().join(format!("mc-preview-{tag}-{}", std::process::id()));
            std::fs::create_dir_all(&d).unwrap();
            TempDir(d)
        }
    }
    impl Drop for TempDir {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    const PREVIEW: &str =
        "time,vehicle.acceleration.x,vehicle.attitude.pitch\n0,0,0\n1,2,0.05\n2,2,0.05\n";

    /// An instance with `algorithm` and the preview parameters set, in initialisation mode.
    fn with_preview(
        algorithm: i32,
        file: &str,
        use_array: bool,
        fmi3: bool,
        resources: Option<PathBuf>,
    ) -> (Instance, std::rc::Rc<std::cell::RefCell<Vec<String>>>) {
        let (log, f) = logged();
        let mut i = Instance::new("p", true, vars::GUID, false, f).unwrap();
        if fmi3 {
            i.set_fmi3();
        }
        i.set_resources(resources);
        assert_eq!(
            i.set_integer(&[vars::integer::ALGORITHM], &[algorithm]),
            Status::Ok
        );
        let sv = vars::string::MPC_PREVIEW_FILE;
        assert_eq!(i.set_string(&[sv], &[Some(file.as_bytes())]), Status::Ok);
        let ua = vars::boolean::MPC_PREVIEW_USE_ARRAY;
        assert_eq!(i.set_boolean(&[ua], &[i32::from(use_array)]), Status::Ok);
        i.setup_experiment(None, 0.0, None);
        i.enter_initialization_mode();
        (i, log)
    }

    #[test]
    fn strings_round_trip_and_bad_ones_are_refused_naming_the_variable() {
        let (log, f) = logged();
        let mut i = Instance::new("s", true, vars::GUID, false, f).unwrap();
        let vr = vars::string::MPC_PREVIEW_FILE;
        i.enter_initialization_mode();
        assert_eq!(
            i.get_string(&[vr]).unwrap()[0].to_str(),
            Ok(""),
            "the start"
        );
        assert_eq!(
            i.set_string(&[vr], &[Some("/a b/é.csv".as_bytes())]),
            Status::Ok
        );
        assert_eq!(
            i.get_string(&[vr, vr]).unwrap()[1].to_str(),
            Ok("/a b/é.csv")
        );
        let long = vec![b'a'; MAX_STRING_BYTES + 1];
        for (value, want) in [
            (None, "the value is NULL"),
            (Some(&b"ab\xff"[..]), "not UTF-8 (byte 2"),
            (Some(&long[..]), "4097 bytes, more than the 4096"),
        ] {
            assert_eq!(i.set_string(&[vr], &[value]), Status::Error, "{want}");
            let last = log.borrow().last().unwrap().clone();
            assert!(
                last.contains("fmi2SetString: mpc.preview.file refused") && last.contains(want),
                "{last}"
            );
            assert_eq!(i.reset(), Status::Ok);
            i.enter_initialization_mode();
        }
        // The refused values left the start in place.
        assert_eq!(i.get_string(&[vr]).unwrap()[0].to_str(), Ok(""));
        assert_eq!(i.set_string(&[99], &[Some(&b"x"[..])]), Status::Error);
        assert!(
            log.borrow()
                .last()
                .unwrap()
                .contains("unknown value reference 99 (String)")
        );
        i.reset();
        i.enter_initialization_mode();
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        assert_eq!(i.set_string(&[vr], &[Some(&b"x.csv"[..])]), Status::Error);
        assert!(log.borrow().last().unwrap().contains("fixed parameter"));
    }

    #[test]
    fn the_preview_file_is_read_at_initialisation_absolute_or_in_the_resources() {
        let dir = TempDir::new("read");
        std::fs::write(dir.0.join("p.csv"), PREVIEW).unwrap();
        let abs = dir.0.join("p.csv").to_string_lossy().into_owned();
        let mpc = vars::enums::algorithm::MPC;
        for (file, resources) in [(abs.as_str(), None), ("p.csv", Some(dir.0.clone()))] {
            let (mut i, log) = with_preview(mpc, file, false, false, resources);
            assert_eq!(
                i.exit_initialization_mode(),
                Status::Ok,
                "{:?}",
                log.borrow()
            );
            let t = i.preview().unwrap();
            assert_eq!(t.time, [0.0, 1.0, 2.0]);
            assert_eq!(t.rows().inputs[1].pitch, 0.05);
            assert_eq!(i.do_step(0.0, 0.01), Status::Ok);
        }
        // Missing: an error naming the parameter and the file.
        let (mut i, log) = with_preview(mpc, "nope.csv", false, false, Some(dir.0.clone()));
        assert_eq!(i.exit_initialization_mode(), Status::Error);
        let last = log.borrow().last().unwrap().clone();
        assert!(
            last.contains(
                "fmi2ExitInitializationMode: mpc.preview.file = \"nope.csv\": cannot read"
            ) && last.contains(&dir.0.join("nope.csv").display().to_string()),
            "{last}"
        );
        assert_eq!(i.state(), ModelState::Error);
        // A relative path without a resources folder.
        let (mut i, log) = with_preview(mpc, "p.csv", false, false, None);
        assert_eq!(i.exit_initialization_mode(), Status::Error);
        assert!(log.borrow().last().unwrap().contains("absolute path"));
        // A bad file: the line is named.
        std::fs::write(
            dir.0.join("bad.csv"),
            "time,vehicle.acceleration.x\n0,1\n0,2\n",
        )
        .unwrap();
        let (mut i, log) = with_preview(mpc, "bad.csv", false, false, Some(dir.0.clone()));
        assert_eq!(i.exit_initialization_mode(), Status::Error);
        assert!(
            log.borrow()
                .last()
                .unwrap()
                .contains("bad.csv: line 3: time 0 does not follow 0")
        );
        // Another algorithm: a warning, and the file is not read.
        let (mut i, log) = with_preview(1, "nope.csv", false, false, Some(dir.0.clone()));
        assert_eq!(i.exit_initialization_mode(), Status::Warning);
        assert!(
            log.borrow()
                .iter()
                .any(|m| m.contains("mpc.preview.file is only used by algorithm = mpc"))
        );
        assert!(i.preview().is_none());
        assert_eq!(i.state(), ModelState::StepComplete);
    }

    #[test]
    fn use_array_is_refused_in_fmi2_and_with_a_file() {
        let mpc = vars::enums::algorithm::MPC;
        let (mut i, log) = with_preview(mpc, "", true, false, None);
        assert_eq!(i.exit_initialization_mode(), Status::Error);
        assert!(log.borrow().last().unwrap().contains(
            "mpc.preview.useArray = true refused: the array input mpc.preview.vehicle exists in FMI 3.0 only"
        ));
        let (mut i, log) = with_preview(mpc, "/x.csv", true, true, None);
        assert_eq!(i.exit_initialization_mode(), Status::Error);
        assert!(
            log.borrow()
                .last()
                .unwrap()
                .contains("give the preview one way")
        );
        let (mut i, _) = with_preview(mpc, "", true, true, None);
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        assert_eq!(i.do_step(0.0, 0.01), Status::Ok);
    }

    #[test]
    fn the_array_is_set_and_read_whole_and_non_finite_elements_are_refused() {
        let (log, f) = logged();
        let mut i = Instance::new("a", true, vars::GUID, false, f).unwrap();
        let v = vars::lookup(vars::names::MPC_PREVIEW_VEHICLE).unwrap();
        let n = v.elements();
        let x: Vec<f64> = (0..n).map(|k| k as f64 * 0.01).collect();
        assert_eq!(i.set_array(v, &x), Status::Ok);
        i.enter_initialization_mode();
        let mut out = vec![0.0; n];
        assert_eq!(i.get_array(v, &mut out), Status::Ok);
        assert_eq!(out, x);
        let mut bad = x.clone();
        bad[8 + 2] = f64::NAN; // row 2, column 3
        bad[n - 1] = f64::INFINITY;
        bad[0] = 7.0;
        assert_eq!(i.set_array(v, &bad), Status::Warning);
        let last = log.borrow().last().unwrap().clone();
        assert!(
            last.contains("mpc.preview.vehicle[2,3] = NaN refused"),
            "{last}"
        );
        i.get_array(v, &mut out);
        assert_eq!((out[0], out[10], out[n - 1]), (7.0, x[10], x[n - 1]));
    }

    #[test]
    fn a_serialised_state_keeps_the_preview_without_the_file() {
        let dir = TempDir::new("state");
        std::fs::write(dir.0.join("p.csv"), PREVIEW).unwrap();
        let mpc = vars::enums::algorithm::MPC;
        let (mut i, _) = with_preview(mpc, "p.csv", false, false, Some(dir.0.clone()));
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        let vrs = [vars::real::VEHICLE_ACCELERATION_X];
        let run = |i: &mut Instance, k0: usize| -> Vec<u64> {
            let mut out = Vec::new();
            for k in k0..k0 + 20 {
                i.set_real(&vrs, &[math::sin(k as f64 * 0.1)]);
                assert_eq!(i.do_step(k as f64 * 0.01, 0.01), Status::Ok);
                let mut p = [0.0];
                i.get_real(&[vars::real::PLATFORM_SURGE], &mut p);
                out.push(p[0].to_bits());
            }
            out
        };
        run(&mut i, 0);
        let id = i.get_fmu_state(0).unwrap();
        let size = i.serialized_fmu_state_size(id).unwrap();
        let mut bytes = vec![0u8; size];
        assert_eq!(i.serialize_fmu_state(id, &mut bytes), Status::Ok);
        let want = run(&mut i, 20);
        drop(dir); // the file is gone
        let (_, f) = logged();
        let mut fresh = Instance::new("f", true, vars::GUID, false, f).unwrap();
        let id = fresh.deserialize_fmu_state(0, &bytes).unwrap();
        assert_eq!(fresh.set_fmu_state(id), Status::Ok);
        assert_eq!(fresh.preview(), i.preview());
        assert!(fresh.preview().is_some());
        assert_eq!(run(&mut fresh, 20), want);
        // In memory too, and the string value with it.
        let again = i.get_fmu_state(0).unwrap();
        assert_eq!(i.set_fmu_state(again), Status::Ok);
        assert_eq!(
            i.get_string(&[vars::string::MPC_PREVIEW_FILE]).unwrap()[0].to_str(),
            Ok("p.csv")
        );
    }

    #[test]
    fn do_step_checks_time_and_step() {
        let (_, f) = logged();
        let mut i = Instance::new("a", true, vars::GUID, false, f).unwrap();
        i.setup_experiment(None, 0.0, Some(0.002));
        i.enter_initialization_mode();
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        assert_eq!(i.do_step(1e-12, 1e-3), Status::Ok);
        assert_eq!(i.do_step(1e-3 + 1e-13, 1e-3), Status::Ok);
        assert_eq!(i.do_step(2e-3, 1e-3), Status::Error, "past stopTime");
        i.reset();
        i.setup_experiment(None, 0.0, None);
        i.enter_initialization_mode();
        i.exit_initialization_mode();
        assert_eq!(
            i.do_step(1e-3, 1e-3),
            Status::Error,
            "wrong communication point"
        );
        i.reset();
        i.setup_experiment(None, 0.0, None);
        i.enter_initialization_mode();
        i.exit_initialization_mode();
        assert_eq!(i.do_step(0.0, -1.0), Status::Error);
    }
}
