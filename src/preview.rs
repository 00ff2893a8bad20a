//! The preview of the vehicle's future motion for `algorithm = mpc` (issue 13).
//!
//! preview-core replaces this file: this branch (the interface plumbing) carries only the
//! items of the agreed API it compiles against — [`Rows`], [`ARRAY_ROWS`], [`ARRAY_COLUMNS`],
//! `Pipeline::set_preview` and `Pipeline::advance_at` — with placeholder bodies.

use crate::params::ParamError;
use crate::pipeline::Pipeline;
use crate::vehicle::Inputs;

/// A preview read from a file: the vehicle inputs (user frame) at strictly increasing
/// simulation times.
#[derive(Clone, Debug, Default)]
pub struct Rows {
    pub time: Vec<f64>,
    pub inputs: Vec<Inputs>,
}

/// Rows of the FMI 3.0 array input `mpc.preview.vehicle`.
pub const ARRAY_ROWS: usize = 51;

/// Columns of the FMI 3.0 array input `mpc.preview.vehicle`, in order (row-major).
pub const ARRAY_COLUMNS: [&str; 8] = [
    "vehicle.acceleration.x",
    "vehicle.acceleration.y",
    "vehicle.acceleration.z",
    "vehicle.angularVelocity.x",
    "vehicle.angularVelocity.y",
    "vehicle.angularVelocity.z",
    "vehicle.attitude.roll",
    "vehicle.attitude.pitch",
];

// preview-core replaces this: placeholder bodies for the interface plumbing.
impl Pipeline {
    /// At exitInitializationMode, after `initialise`. Err(ParamError) on bad rows.
    pub fn set_preview(&mut self, rows: &Rows) -> Result<(), ParamError> {
        // preview-core replaces this
        if rows.time.len() != rows.inputs.len() {
            return Err(ParamError::new(
                "mpc.preview.file",
                format!(
                    "{} times but {} rows of inputs",
                    rows.time.len(),
                    rows.inputs.len()
                ),
            ));
        }
        if rows
            .time
            .windows(2)
            .any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
        {
            return Err(ParamError::new(
                "mpc.preview.file",
                "the times are not strictly increasing",
            ));
        }
        Ok(())
    }

    /// advance at simulation time t with the FMI 3.0 array (row-major ARRAY_ROWS × 8, user
    /// frame) or None.
    pub fn advance_at(&mut self, u: &Inputs, h: f64, _t: f64, _array: Option<&[f64]>) {
        // preview-core replaces this
        self.advance(u, h);
    }
}
