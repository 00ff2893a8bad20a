#![doc = include_str!("../README.md")]
#![deny(unsafe_code)]

// The pipeline, in the order a vehicle sample travels through it.
#[allow(unsafe_code)]
mod ffi;
pub mod filters;
pub mod fmi2;
pub mod fmi3;
pub mod frames;
pub mod instance;
pub mod limits;
pub mod math;
pub mod motion;
pub mod params;
pub mod perception;
pub mod pipeline;
pub mod platform;
pub mod preview;
pub mod state_visit;
#[cfg(test)]
pub(crate) mod test_support;
pub mod variables;
pub mod vehicle;
pub mod washout;

/// The FD301 port, a mechanism of [`platform`].
pub use platform::fd301;
