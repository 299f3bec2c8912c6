//! Radiation: the Planck function.
mod planck;

pub use planck::*;
