//! FMU states (FMI 2.0.4 §2.1.8): capturing, restoring, freeing and (de)serialising the
//! states an instance owns; an `fmi2FMUstate` is the address of one of them. The in-memory
//! state and its serialised form are in [`super::serialized`].

use super::serialized::{self, SavedState};
use super::state::{Call, ModelState};
use super::{Instance, Status};

impl Instance {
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
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::instance::tests::*;
    use crate::instance::*;
    use crate::math;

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
}
