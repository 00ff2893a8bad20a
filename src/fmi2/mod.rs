//! The FMI 2.0 co-simulation boundary.
//!
//! - `ffi` — the 34 exported C functions; the only module with `unsafe`;
//! - [`instance`] — one instance in safe Rust: values, the pipeline, logging, the checks;
//! - [`snapshot`] — FMU states and their serialised format;
//! - [`state`] — the state machine of the standard, as one table.

#[allow(unsafe_code)]
mod ffi;
pub mod instance;
pub mod snapshot;
pub mod state;
