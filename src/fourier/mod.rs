//! Fourier map algebra of phase curves and the ReSpect pipeline
//! (Cubillos et al. 2021, §2.2 and Appendices A–C).
//!
//! Conventions (DESIGN.md, checked against the paper and the published
//! WASP-43b resolved spectra):
//! - orbital phase fraction `p` (0 transit, 0.5 eclipse), phase angle from
//!   eclipse `ξ = 2π (p − 0.5)` ([`phase_angle`]);
//! - phase curve `F(ξ) = F0 + Σ_k C_k cos kξ + D_k sin kξ`, coefficients laid out
//!   `[F0, C1, D1, …, CN, DN]` (length `1 + 2N`, [`n_coef`]);
//! - longitudinal map `J(φ) = F0 + Σ_k (C_k cos kφ − D_k sin kφ) / T_k`
//!   ([`transfer_factor`]), sub-observer longitude at phase `p`:
//!   `φ = −2π (p − 0.5)` ([`sub_observer_longitude`]).
//!
//! Fixed-size kernels (fit, covariance checks, Monte Carlo) support orders up
//! to [`MAX_ORDER`] = 4 (9 coefficients) and return `BadLength` beyond.

// Index loops read like the linear algebra they implement.
#![allow(clippy::needless_range_loop)]

mod difference;
mod fit;
mod map;
mod montecarlo;
mod physical;
mod pipeline;
mod reparam;
mod uncertainty;

pub use difference::*;
pub use fit::*;
pub use map::*;
pub use montecarlo::*;
pub use physical::*;
pub use pipeline::*;
pub use reparam::*;
pub use uncertainty::*;
