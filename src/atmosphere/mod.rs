//! Temperature profiles: Guillot (2010) in the Line et al. (2013) form,
//! Madhusudhan & Seager (2009), isothermal; each with its analytic Jacobian
//! dT/dθ (`[nlayers][nparams]`, row-major). Pressure in bar, layer 0 at the
//! top (lowest pressure), temperature in K.
mod guillot;
mod isothermal;
mod madhu;
mod smoothing;

pub use guillot::*;
pub use isothermal::*;
pub use madhu::*;
pub use smoothing::*;

use crate::error::{ensure_finite, ensure_increasing, Error};

/// Checks a pressure grid: non-empty (at least `min` layers), finite,
/// positive and strictly increasing.
fn check_pressure(pressure: &[f64], min: usize) -> crate::Result<()> {
    if pressure.len() < min.max(1) {
        return Err(Error::BadLength);
    }
    ensure_finite(pressure)?;
    if !pressure.iter().fold(true, |ok, &p| ok & (p > 0.0)) {
        return Err(Error::Domain);
    }
    ensure_increasing(pressure)
}
