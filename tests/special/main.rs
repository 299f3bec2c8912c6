//! Tests of `special/` (mirrors src/special/).
#[path = "../common/mod.rs"]
mod common;

mod expint;
mod expint_dense;
