//! Special functions: the exponential integrals Eₙ.
pub(crate) mod dd;
mod expint;

pub use expint::*;
