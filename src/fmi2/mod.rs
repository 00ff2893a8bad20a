//! The FMI 2.0 co-simulation boundary: a thin skin over the instance core
//! ([`crate::instance`]).
//!
//! - `ffi` — the 34 exported C functions; with `fmi3/ffi/` and the shared helpers
//!   (`src/ffi.rs`) the only `unsafe` code.
//!
//! The core's modules are also reachable under their former paths here
//! (`fmi2::instance`, `fmi2::state`, `fmi2::serialized`), for code written against them.

#[allow(unsafe_code)]
mod ffi;

pub use crate::instance;
pub use crate::instance::{serialized, state};
