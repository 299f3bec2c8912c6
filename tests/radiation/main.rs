//! Tests of `radiation/` (mirrors src/radiation/).
#[path = "../common/mod.rs"]
mod common;

mod planck;
