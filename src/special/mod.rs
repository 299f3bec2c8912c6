//! Special functions: the exponential integrals E_n.
mod expint;

pub use expint::*;
