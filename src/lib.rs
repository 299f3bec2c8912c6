//! # respect
//!
//! Allocation-free numerical kernels for longitudinally resolved spectral
//! retrieval of exoplanet atmospheres (ReSpect; Cubillos et al. 2021, AJ 162, 87)
//! and the forward kernels of a 1-D emission spectrum, with a stable C ABI.
//!
//! The core is `#![no_std]` without `alloc` when built with
//! `--no-default-features`; every kernel writes into caller-provided slices.
//!
//! Domains (one kernel per file, flat public API re-exported here):
//! - [`special`]: exponential integrals E_n.
//! - [`radiation`]: the Planck function.
//! - [`atmosphere`]: temperature profiles.
//! - [`emission`]: optical depth, intensity and flux of one column.
//! - [`fourier`]: phase-curve / map algebra and the ReSpect pipeline.
//! - [`disk`]: disk integration over a latitude–longitude grid.
//!
//! Units: wavenumber cm⁻¹, wavelength µm, pressure bar, temperature K,
//! altitude cm, extinction cm⁻¹, angles radians, orbital phase as a fraction.
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod atmosphere;
pub mod disk;
pub mod emission;
mod error;
pub mod fourier;
pub mod radiation;
pub mod special;
// Runtime SIMD dispatch: the one module with `unsafe` outside src/ffi/ (see its header).
#[allow(unsafe_code)]
pub mod simd;

#[cfg(feature = "ffi")]
#[allow(unsafe_code)]
pub mod ffi;

pub use atmosphere::*;
pub use disk::*;
pub use emission::*;
pub use error::{Error, Result};
pub use fourier::*;
pub use radiation::*;
pub use special::*;
