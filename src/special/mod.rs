//! Special functions: the exponential integrals Eₙ and the vectorisable e^x
//! they and the emission kernels share.
pub(crate) mod dd;
pub(crate) mod exp;
mod expint;
pub(crate) mod expint123;
mod expint_tables;

pub use expint::*;
