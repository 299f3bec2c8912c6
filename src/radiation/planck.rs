//! Planck function per unit wavenumber, B(ν̃, T) = 2 h c² ν̃³ / (exp(h c ν̃ / k T) − 1),
//! in erg s⁻¹ cm⁻² sr⁻¹ cm (Pyrat Bay's `blackbody_wn` convention), CODATA 2018.
//!
//! NOTE: provisional implementation; accuracy work (≤ 4 ulp, Wien limit
//! without spurious underflow) is tracked by issue 2.

/// Planck constant, erg s (CODATA 2018, exact).
pub const PLANCK_H: f64 = 6.626_070_15e-27;
/// Speed of light, cm s⁻¹ (exact).
pub const SPEED_OF_LIGHT: f64 = 2.997_924_58e10;
/// Boltzmann constant, erg K⁻¹ (CODATA 2018, exact).
pub const BOLTZMANN_K: f64 = 1.380_649e-16;

const C1: f64 = 2.0 * PLANCK_H * SPEED_OF_LIGHT * SPEED_OF_LIGHT;
const C2: f64 = PLANCK_H * SPEED_OF_LIGHT / BOLTZMANN_K;

/// Planck intensity per unit wavenumber `wn` (cm⁻¹) at temperature `temp` (K),
/// in erg s⁻¹ cm⁻² sr⁻¹ cm. NaN for `temp ≤ 0`, `wn < 0` or NaN input.
///
/// ```
/// let b = respect::planck_wn(1000.0, 1000.0);
/// assert!((b / 3704.04 - 1.0).abs() < 1e-5);
/// ```
pub fn planck_wn(wn: f64, temp: f64) -> f64 {
    if wn.is_nan() || temp.is_nan() || temp <= 0.0 || wn < 0.0 {
        return f64::NAN;
    }
    C1 * wn * wn * wn / libm::expm1(C2 * wn / temp)
}

/// Fills `out[l * wn.len() + w] = B(wn[w], temp[l])` (row-major `[nlayers][nwave]`).
///
/// Errors: `BadLength` for empty grids or `out.len() != temp.len() * wn.len()`,
/// `NonFinite` for NaN/inf, `Domain` for `wn < 0` or `temp ≤ 0`. `out` is
/// untouched on error.
///
/// ```
/// let mut out = [0.0; 4];
/// respect::planck_wn_2d(&[1000.0, 2000.0], &[500.0, 1500.0], &mut out).unwrap();
/// assert_eq!(out[3], respect::planck_wn(2000.0, 1500.0));
/// ```
pub fn planck_wn_2d(wn: &[f64], temp: &[f64], out: &mut [f64]) -> crate::Result<()> {
    use crate::error::{ensure_finite, ensure_len, Error};
    if wn.is_empty() || temp.is_empty() {
        return Err(Error::BadLength);
    }
    ensure_len(out.len(), wn.len() * temp.len())?;
    ensure_finite(wn)?;
    ensure_finite(temp)?;
    if wn.iter().any(|&w| w < 0.0) || temp.iter().any(|&t| t <= 0.0) {
        return Err(Error::Domain);
    }
    for (row, &t) in out.chunks_exact_mut(wn.len()).zip(temp) {
        for (o, &w) in row.iter_mut().zip(wn) {
            *o = planck_wn(w, t);
        }
    }
    Ok(())
}
