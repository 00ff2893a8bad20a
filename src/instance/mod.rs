//! The instance core shared by the FMI 2.0 and FMI 3.0 skins (`src/fmi2/`, `src/fmi3/`):
//! one FMU instance in safe Rust, without a single pointer. Its messages name the FMI 2.0
//! functions; the FMI 3.0 skin renames them (`fmi3::names`), as it maps value references
//! and types.
//!
//! - this file: the [`Instance`] type, its life cycle (instantiation, logging, the state
//!   machine of [`state`], initialisation, step splitting, status);
//! - `access`: get and set of values, the value store being [`values`];
//! - `outputs`: the vehicle inputs read from the values, the outputs written into them;
//! - `fmu_state`: the FMU states an instance owns; their serialised form is [`serialized`];
//! - [`preview_file`]: the preview file, parsed and loaded at initialisation.
//!
//! Each skin turns each C call into one call of a method here. Every method begins with
//! [`Instance::begin`], which checks the state machine, and ends in [`Instance::finish`],
//! which applies the one escalation rule: a call that returns `Error` puts the instance in
//! the error state, `Fatal` in the fatal state.

mod access;
mod fmu_state;
mod outputs;
pub mod preview_file;
pub mod serialized;
pub mod state;
pub mod values;

use crate::pipeline::{Inputs, Pipeline};
use crate::variables::{self as vars, Kind, LOG_CATEGORIES};
use outputs::inputs_of;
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
pub(crate) mod tests {
    use super::*;
    use std::path::PathBuf;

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

    pub(crate) fn logged() -> (std::rc::Rc<std::cell::RefCell<Vec<String>>>, LogFn) {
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

    /// A temporary folder of this test process, removed when dropped.
    pub(crate) struct TempDir(pub(crate) PathBuf);
    impl TempDir {
        pub(crate) fn new(tag: &str) -> Self {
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

    pub(crate) const PREVIEW: &str =
        "time,vehicle.acceleration.x,vehicle.attitude.pitch\n0,0,0\n1,2,0.05\n2,2,0.05\n";

    /// An instance with `algorithm` and the preview parameters set, in initialisation mode.
    pub(crate) fn with_preview(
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
