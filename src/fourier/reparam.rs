//! Re-parameterisations of published phase curves into Fourier coefficients
//! (Cubillos et al. 2021, App. C; Stevenson et al. 2014, 2017).
//!
//! - Stevenson et al. (2014) HST form F(t) = F0 + c1 cos(2π/P [(t − t_e) − Δt]),
//!   Δt in minutes, P in days: ξ1 = 2π Δt / (1440 P), C1 = c1 cos ξ1,
//!   D1 = c1 sin ξ1.
//! - Stevenson et al. (2017) Spitzer form
//!   F(t) = F0 + c1 cos(2π/P [t − c2]) + c3 cos(4π/P [t − c4]):
//!   ξ1 = 2π (c2 − t_e)/P, ξ3 = 2π (c4 − t_e)/P,
//!   C1 = c1 cos ξ1, D1 = c1 sin ξ1, C2 = c3 cos 2ξ3, D2 = c3 sin 2ξ3.
//! - eclipse depth → F0: the eclipse depth is F(ξ = 0) = F0 + Σ_k C_k.
//!
//! Method: the exact transform, and its first-order (linearised) covariance
//! J diag(σ²) Jᵀ, whose diagonal is App. C's σ_C1² = σ_c1² cos²ξ1 +
//! σ_ξ1² c1² sin²ξ1 etc.; the off-diagonal terms (C1–D1, C2–D2) App. C leaves
//! out are kept. As in App. C, the uncertainties of P and t_e are neglected.
//! Tested: linearised sigmas vs Monte Carlo through the exact transform agree
//! for small phase-offset errors and part for large ones (tests/fourier).

use crate::error::{ensure_finite, ensure_len, Error};
use crate::Result;
use core::f64::consts::PI;

/// Minutes per day (Δt of Stevenson et al. 2014 is in minutes, P in days).
pub const MINUTES_PER_DAY: f64 = 1440.0;

fn check(vals: &[f64], sig: &[f64], cov_out: &[f64], n: usize) -> Result<()> {
    ensure_len(sig.len(), vals.len())?;
    ensure_len(cov_out.len(), n * n)?;
    ensure_finite(vals)?;
    ensure_finite(sig)?;
    if sig.iter().any(|&s| s < 0.0) {
        return Err(Error::Domain);
    }
    Ok(())
}

/// Exact Stevenson et al. (2014) transform of `params = [F0, c1, Δt (min)]`
/// with period `period` (days) into `[F0, C1, D1]`.
///
/// ```
/// let c = respect::stevenson2014_coefficients(&[1.0, 0.5, 0.0], 0.8);
/// assert_eq!(c, [1.0, 0.5, 0.0]);
/// ```
pub fn stevenson2014_coefficients(params: &[f64; 3], period: f64) -> [f64; 3] {
    let xi1 = 2.0 * PI * params[2] / (MINUTES_PER_DAY * period);
    let (s, c) = libm::sincos(xi1);
    [params[0], params[1] * c, params[1] * s]
}

/// Exact Stevenson et al. (2017) transform of `params = [F0, c1, c2, c3, c4]`
/// (c2, c4 in the time unit of `period` and `t_e`) into `[F0, C1, D1, C2, D2]`.
///
/// ```
/// let c = respect::stevenson2017_coefficients(&[1.0, 0.5, 2.0, 0.1, 2.0], 4.0, 2.0);
/// assert_eq!(c, [1.0, 0.5, 0.0, 0.1, 0.0]);
/// ```
pub fn stevenson2017_coefficients(params: &[f64; 5], period: f64, t_e: f64) -> [f64; 5] {
    let xi1 = 2.0 * PI * (params[2] - t_e) / period;
    let xi3 = 2.0 * PI * (params[4] - t_e) / period;
    let (s1, c1) = libm::sincos(xi1);
    let (s3, c3) = libm::sincos(2.0 * xi3);
    [
        params[0],
        params[1] * c1,
        params[1] * s1,
        params[3] * c3,
        params[3] * s3,
    ]
}

/// Stevenson et al. (2014) HST parameters `params = [F0, c1, Δt (minutes)]`
/// with independent sigmas `sigma`, period `period` (days) → Fourier
/// coefficients `coef = [F0, C1, D1]` and their linearised row-major 3 × 3
/// covariance `cov` (σ_ξ1 = 2π σ_Δt / (1440 P), App. C).
///
/// Errors: `BadLength`, `NonFinite`, `Domain` (σ < 0 or P ≤ 0). Outputs
/// untouched on error.
///
/// ```
/// let (mut c, mut v) = ([0.0; 3], [0.0; 9]);
/// respect::stevenson2014_to_fourier(&[4e-4, 2e-4, 0.0], &[1e-5, 1e-5, 10.0], 0.813, &mut c, &mut v).unwrap();
/// assert!((v[4].sqrt() - 1e-5).abs() < 1e-18); // σ_C1 = σ_c1 at zero offset
/// ```
pub fn stevenson2014_to_fourier(
    params: &[f64],
    sigma: &[f64],
    period: f64,
    coef: &mut [f64],
    cov: &mut [f64],
) -> Result<()> {
    ensure_len(params.len(), 3)?;
    ensure_len(coef.len(), 3)?;
    check(params, sigma, cov, 3)?;
    if !period.is_finite() {
        return Err(Error::NonFinite);
    }
    if period <= 0.0 {
        return Err(Error::Domain);
    }
    let p = [params[0], params[1], params[2]];
    let k = 2.0 * PI / (MINUTES_PER_DAY * period);
    let (s, c) = libm::sincos(k * p[2]);
    // Jacobian rows: F0, C1, D1 wrt (F0, c1, Δt)
    let jac = [
        [1.0, 0.0, 0.0],
        [0.0, c, -p[1] * s * k],
        [0.0, s, p[1] * c * k],
    ];
    fill_cov(&jac, sigma, cov);
    coef.copy_from_slice(&stevenson2014_coefficients(&p, period));
    Ok(())
}

/// Stevenson et al. (2017) Spitzer parameters `params = [F0, c1, c2, c3, c4]`
/// with independent sigmas `sigma`, period `period` and eclipse time `t_e`
/// (same time unit as c2, c4) → `coef = [F0, C1, D1, C2, D2]` and the
/// linearised row-major 5 × 5 covariance `cov` (σ_ξ1 = 2π σ_c2 / P,
/// σ_ξ3 = 2π σ_c4 / P).
///
/// Errors: `BadLength`, `NonFinite`, `Domain` (σ < 0, P ≤ 0). Outputs
/// untouched on error.
///
/// ```
/// let (mut c, mut v) = ([0.0; 5], [0.0; 25]);
/// let p = [4e-4, 2e-4, 0.0, 3e-5, 0.0];
/// respect::stevenson2017_to_fourier(&p, &[1e-5; 5], 1.0, 0.0, &mut c, &mut v).unwrap();
/// assert!((v[24].sqrt() - 2.0 * 2.0 * core::f64::consts::PI * 1e-5 * 3e-5).abs() < 1e-20);
/// ```
pub fn stevenson2017_to_fourier(
    params: &[f64],
    sigma: &[f64],
    period: f64,
    t_e: f64,
    coef: &mut [f64],
    cov: &mut [f64],
) -> Result<()> {
    ensure_len(params.len(), 5)?;
    ensure_len(coef.len(), 5)?;
    check(params, sigma, cov, 5)?;
    if !period.is_finite() || !t_e.is_finite() {
        return Err(Error::NonFinite);
    }
    if period <= 0.0 {
        return Err(Error::Domain);
    }
    let p = [params[0], params[1], params[2], params[3], params[4]];
    let k = 2.0 * PI / period;
    let (s1, c1) = libm::sincos(k * (p[2] - t_e));
    let (s3, c3) = libm::sincos(2.0 * k * (p[4] - t_e));
    let jac = [
        [1.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, c1, -p[1] * s1 * k, 0.0, 0.0],
        [0.0, s1, p[1] * c1 * k, 0.0, 0.0],
        [0.0, 0.0, 0.0, c3, -2.0 * p[3] * s3 * k],
        [0.0, 0.0, 0.0, s3, 2.0 * p[3] * c3 * k],
    ];
    fill_cov(&jac, sigma, cov);
    coef.copy_from_slice(&stevenson2017_coefficients(&p, period, t_e));
    Ok(())
}

fn fill_cov<const N: usize>(jac: &[[f64; N]; N], sigma: &[f64], cov: &mut [f64]) {
    for i in 0..N {
        for j in 0..N {
            cov[i * N + j] = (0..N)
                .map(|m| jac[i][m] * jac[j][m] * sigma[m] * sigma[m])
                .sum();
        }
    }
}

/// F0 from an eclipse depth: the eclipse depth is the phase curve at eclipse,
/// F(ξ = 0) = F0 + Σ_k C_k, so F0 = depth − Σ_k C_k, with
/// `coef = [_, C1, D1, …]` (its first element is ignored).
///
/// Errors: `BadLength` (even or zero length), `NonFinite`.
///
/// ```
/// let f0 = respect::f0_from_eclipse_depth(5e-4, &[0.0, 1e-4, 3e-5]).unwrap();
/// assert!((f0 - 4e-4).abs() < 1e-19);
/// ```
pub fn f0_from_eclipse_depth(depth: f64, coef: &[f64]) -> Result<f64> {
    if coef.len().is_multiple_of(2) {
        return Err(Error::BadLength);
    }
    ensure_finite(coef)?;
    if !depth.is_finite() {
        return Err(Error::NonFinite);
    }
    Ok(depth - coef.iter().skip(1).step_by(2).sum::<f64>())
}
