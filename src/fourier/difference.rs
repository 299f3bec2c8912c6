//! Difference between the resolved map and the phase curve
//! (Cubillos et al. 2021, App. B, eqs. `difference`, `difference_uncertainty`,
//! `diagnostic`).
//!
//! Method: δ(φ) = J(φ) − F(−φ) is linear in the coefficients, δ = hᵀc with
//! h = g_J(φ) − g_F(−φ) (F0 cancels); σ_δ = √(hᵀΣh) exactly, with the full
//! covariance (the paper's eq. is the diagonal case). σ_Δ is the paper's
//! "salient" metric √(σ_F(−φ)² + σ_J(φ)²), which by definition treats the
//! two spectra as independent (it is what a retrieval sees when it compares
//! the resolved spectrum with the disk-integrated one); we evaluate each term
//! exactly from Σ instead of the paper's linear sums.
//!
//! Special cases: odd k ≥ 3 must be 0 (`Nullspace`). Tested against the
//! paper's closed form for order 2 and against Monte Carlo (tests/fourier).

use super::map::{check_coef, check_nullspace, map_row, n_coef, phase_row, MAX_COEF, MAX_ORDER};
use super::uncertainty::check_cov;
use crate::error::{ensure_finite, ensure_len, Error};
use crate::Result;

/// Map-minus-phase-curve difference at longitudes `phi` (rad):
/// `delta[i] = J(φ_i) − F(−φ_i)`, `sigma_delta[i] = √(hᵀΣh)`,
/// `sigma_big_delta[i] = √(σ_F(−φ_i)² + σ_J(φ_i)²)`, from the coefficients
/// `coef` (`[F0, C1, D1, …]`) and their row-major covariance `cov`.
/// The shape of the map differs significantly from the phase curve where
/// |δ|/σ_δ > 1; |δ|/σ_Δ > 1 is the paper's more salient test.
///
/// Errors: `BadLength` (lengths, order > 4), `NonFinite`, `Nullspace`,
/// `NotPositiveSemidefinite`. Outputs untouched on error.
///
/// ```
/// let coef = [1.0, 0.3, 0.0, 0.0, 0.0];
/// let cov = [0.0; 25];
/// let (mut d, mut sd, mut sbd) = ([0.0], [0.0], [0.0]);
/// respect::map_difference(&coef, &cov, 2, &[0.0], &mut d, &mut sd, &mut sbd).unwrap();
/// let want = (4.0 / core::f64::consts::PI - 1.0) * 0.3;
/// assert!((d[0] - want).abs() < 1e-15);
/// ```
pub fn map_difference(
    coef: &[f64],
    cov: &[f64],
    order: usize,
    phi: &[f64],
    delta: &mut [f64],
    sigma_delta: &mut [f64],
    sigma_big_delta: &mut [f64],
) -> Result<()> {
    if order > MAX_ORDER || phi.is_empty() {
        return Err(Error::BadLength);
    }
    check_coef(coef, order)?;
    check_nullspace(coef, order)?;
    let n = n_coef(order);
    ensure_len(delta.len(), phi.len())?;
    ensure_len(sigma_delta.len(), phi.len())?;
    ensure_len(sigma_big_delta.len(), phi.len())?;
    ensure_finite(phi)?;
    let m = check_cov(cov, n)?;
    let (mut gj, mut gf, mut h) = ([0.0; MAX_COEF], [0.0; MAX_COEF], [0.0; MAX_COEF]);
    let q = |g: &[f64]| -> f64 {
        let mut s = 0.0;
        for i in 0..n {
            for j in 0..n {
                s += g[i] * m[(i, j)] * g[j];
            }
        }
        s.max(0.0)
    };
    for i in 0..phi.len() {
        map_row(phi[i], order, &mut gj);
        phase_row(-phi[i], order, &mut gf);
        for j in 0..n {
            h[j] = gj[j] - gf[j];
        }
        h[0] = 0.0; // F0 cancels exactly
        delta[i] = h[..n].iter().zip(coef).map(|(a, b)| a * b).sum();
        sigma_delta[i] = libm::sqrt(q(&h[..n]));
        sigma_big_delta[i] = libm::sqrt(q(&gj[..n]) + q(&gf[..n]));
    }
    Ok(())
}
