//! Special functions: the exponential integrals Eₙ and the vectorisable e^x
//! they and the emission kernels share.
pub(crate) mod dd;
pub(crate) mod exp;
mod expint;
pub(crate) mod expint_low_order;
#[rustfmt::skip] // generated (scripts/gen_expint_tables.py): one row per line
mod expint_tables;

pub use expint::*;
