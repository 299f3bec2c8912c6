//! Isothermal temperature profile, T(p) = T_iso (Pyrat Bay 2.x
//! `tmodels.Isothermal`); its Jacobian dT/dT_iso = 1.
//!
//! Special cases: none; T_iso must be finite and > 0. Tested exactly.
use crate::error::Error;

/// Fills `temp[i] = t_iso` (K) for every layer of the pressure grid
/// `pressure` (bar; validated like the other profiles: non-empty, finite,
/// positive, strictly increasing).
///
/// Errors: `BadLength` for an empty grid or `temp.len() != pressure.len()`,
/// `NonFinite`, `Domain` for p ≤ 0 or `t_iso ≤ 0`, `NotMonotonic`.
/// `temp` is untouched on error.
///
/// ```
/// let mut t = [0.0; 3];
/// respect::tp_isothermal(&[1e-3, 1e-2, 1e-1], 1500.0, &mut t).unwrap();
/// assert_eq!(t, [1500.0; 3]);
/// ```
pub fn tp_isothermal(pressure: &[f64], t_iso: f64, temp: &mut [f64]) -> crate::Result<()> {
    check(pressure, t_iso)?;
    crate::error::ensure_len(temp.len(), pressure.len())?;
    temp.fill(t_iso);
    Ok(())
}

/// Jacobian of [`tp_isothermal`]: `jac[i] = dT_i/dT_iso = 1` (`[nlayers][1]`);
/// `temp`, when given, receives the profile.
///
/// Errors as [`tp_isothermal`] (`BadLength` also for `jac.len() != nlayers`).
///
/// ```
/// let mut j = [0.0; 2];
/// respect::tp_isothermal_jacobian(&[1.0, 2.0], 900.0, None, &mut j).unwrap();
/// assert_eq!(j, [1.0, 1.0]);
/// ```
pub fn tp_isothermal_jacobian(
    pressure: &[f64],
    t_iso: f64,
    temp: Option<&mut [f64]>,
    jac: &mut [f64],
) -> crate::Result<()> {
    check(pressure, t_iso)?;
    crate::error::ensure_len(jac.len(), pressure.len())?;
    if let Some(t) = &temp {
        crate::error::ensure_len(t.len(), pressure.len())?;
    }
    jac.fill(1.0);
    if let Some(t) = temp {
        t.fill(t_iso);
    }
    Ok(())
}

fn check(pressure: &[f64], t_iso: f64) -> crate::Result<()> {
    super::check_pressure(pressure, 1)?;
    if !t_iso.is_finite() {
        return Err(Error::NonFinite);
    }
    if t_iso <= 0.0 {
        return Err(Error::Domain);
    }
    Ok(())
}
