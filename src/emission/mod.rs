//! Single-column emission: optical depth, intensity, hemispheric flux, the
//! gray cloud deck and the Jacobians of intensity and flux (paper §4.1, §2.3).
//!
//! Layout: every 2-D array is row-major `[nlayers][nwave]` with layer 0 at the
//! top of the atmosphere; intensities are `[nmu][nwave]`; intensity Jacobians
//! `[nmu][nlayers][nwave]`. The optical depth is measured from the observer
//! (normally `tau[itop][w] = 0`).
mod cloud;
mod flux;
mod jacobian;
mod optical_depth;
mod plane_parallel;
mod quadrature;

pub use cloud::*;
pub use flux::*;
pub use jacobian::*;
pub use optical_depth::*;
pub use plane_parallel::*;
pub use quadrature::*;
