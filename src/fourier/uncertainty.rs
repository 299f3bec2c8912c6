//! Uncertainty of a phase curve and of its longitudinal map
//! (Cubillos et al. 2021, App. A, eqs. `good_phase_error`, `good_phase_error_map`).
//!
//! Method: both F(ξ) and J(φ) are linear in the coefficients, y = gᵀc, so the
//! exact variance is gᵀΣg (full covariance Σ) or Σ_i g_i² σ_i² (independent
//! sigmas). The paper's Appendix-A expression adds the sigmas linearly with
//! signed cos/sin factors; that is not a variance and can even vanish. We offer
//! the linear sum with |g_i| only, σ_bound = Σ_i |g_i| σ_i, which is a true
//! upper bound on the standard deviation for any correlation (Cauchy–Schwarz).
//!
//! Special cases: the covariance must be finite, symmetric (relative 1e-12)
//! and positive semi-definite (smallest eigenvalue ≥ −1e-10 × largest),
//! otherwise `NotPositiveSemidefinite`; order ≤ [`MAX_ORDER`](crate::MAX_ORDER).
//! Tested against a 10,000-draw Monte Carlo to 3 % (tests/fourier/uncertainty.rs).

use super::map::{check_coef, map_row, n_coef, phase_row, MAX_COEF, MAX_ORDER};
use crate::error::{ensure_finite, ensure_len, Error};
use crate::Result;
use nalgebra::SMatrix;

pub(crate) type Mat = SMatrix<f64, MAX_COEF, MAX_COEF>;

/// Validates a row-major `n × n` covariance and returns it padded into a
/// fixed 9 × 9 matrix (symmetrised; unused block zero).
pub(crate) fn check_cov(cov: &[f64], n: usize) -> Result<Mat> {
    if n > MAX_COEF {
        return Err(Error::BadLength);
    }
    ensure_len(cov.len(), n * n)?;
    ensure_finite(cov)?;
    let mut m = Mat::zeros();
    for i in 0..n {
        for j in 0..n {
            let (a, b) = (cov[i * n + j], cov[j * n + i]);
            if (a - b).abs() > 1e-12 * a.abs().max(b.abs()) {
                return Err(Error::NotPositiveSemidefinite);
            }
            m[(i, j)] = 0.5 * (a + b);
        }
    }
    for i in 0..n {
        if m[(i, i)] < 0.0 {
            return Err(Error::NotPositiveSemidefinite);
        }
    }
    let ev = m.symmetric_eigenvalues();
    let max = ev.iter().fold(0.0f64, |a, &b| a.max(b));
    let min = ev.iter().fold(f64::INFINITY, |a, &b| a.min(b));
    if min < -1e-10 * max {
        return Err(Error::NotPositiveSemidefinite);
    }
    Ok(m)
}

/// A square-root factor L (Σ = L Lᵀ) of a validated covariance, from its
/// eigen-decomposition (negative rounding eigenvalues clipped to 0), so that
/// singular (PSD but not PD) covariances are allowed.
pub(crate) fn cov_factor(m: &Mat) -> Mat {
    let e = m.symmetric_eigen();
    let mut l = e.eigenvectors;
    for j in 0..MAX_COEF {
        let s = libm::sqrt(e.eigenvalues[j].max(0.0));
        for i in 0..MAX_COEF {
            l[(i, j)] *= s;
        }
    }
    l
}

fn quad(m: &Mat, g: &[f64]) -> f64 {
    let n = g.len();
    let mut s = 0.0;
    for i in 0..n {
        let mut t = 0.0;
        for j in 0..n {
            t += m[(i, j)] * g[j];
        }
        s += g[i] * t;
    }
    s.max(0.0)
}

fn check_common(order: usize, x: &[f64], out: &[f64]) -> Result<()> {
    if order > MAX_ORDER {
        return Err(Error::BadLength);
    }
    if x.is_empty() {
        return Err(Error::BadLength);
    }
    ensure_len(out.len(), x.len())?;
    ensure_finite(x)
}

fn check_sigma(sigma: &[f64], order: usize) -> Result<()> {
    check_coef(sigma, order)?;
    if sigma.iter().any(|&s| s < 0.0) {
        return Err(Error::Domain);
    }
    Ok(())
}

/// Which linear functional of the coefficients.
#[derive(Clone, Copy)]
pub(crate) enum Kind {
    Phase,
    Map,
}

pub(crate) fn row(kind: Kind, x: f64, order: usize, g: &mut [f64]) {
    match kind {
        Kind::Phase => phase_row(x, order, g),
        Kind::Map => map_row(x, order, g),
    }
}

fn sigma_cov(kind: Kind, cov: &[f64], order: usize, x: &[f64], out: &mut [f64]) -> Result<()> {
    check_common(order, x, out)?;
    let n = n_coef(order);
    let m = check_cov(cov, n)?;
    let mut g = [0.0; MAX_COEF];
    for (o, &v) in out.iter_mut().zip(x) {
        row(kind, v, order, &mut g);
        *o = libm::sqrt(quad(&m, &g[..n]));
    }
    Ok(())
}

fn sigma_diag(
    kind: Kind,
    bound: bool,
    sigma: &[f64],
    order: usize,
    x: &[f64],
    out: &mut [f64],
) -> Result<()> {
    check_common(order, x, out)?;
    check_sigma(sigma, order)?;
    let n = n_coef(order);
    let mut g = [0.0; MAX_COEF];
    for (o, &v) in out.iter_mut().zip(x) {
        row(kind, v, order, &mut g);
        *o = if bound {
            g[..n].iter().zip(sigma).map(|(a, s)| a.abs() * s).sum()
        } else {
            libm::sqrt(g[..n].iter().zip(sigma).map(|(a, s)| a * a * s * s).sum())
        };
    }
    Ok(())
}

/// Standard deviation of the map, σ_J(φ) = √(gᵀ Σ g) with
/// g = ∂J/∂c = `[1, cos φ/T_1, −sin φ/T_1, …]`, from the row-major
/// `(1+2N) × (1+2N)` coefficient covariance `cov`, at longitudes `phi` (rad).
///
/// Errors: `BadLength` (lengths, order > 4), `NonFinite`,
/// `NotPositiveSemidefinite`. `out` untouched on error.
///
/// ```
/// let cov = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
/// let mut s = [0.0];
/// respect::map_sigma_cov(&cov, 1, &[0.0], &mut s).unwrap();
/// let t = core::f64::consts::PI / 4.0;
/// assert!((s[0] - (1.0 + 1.0 / (t * t)).sqrt()).abs() < 1e-15);
/// ```
pub fn map_sigma_cov(cov: &[f64], order: usize, phi: &[f64], out: &mut [f64]) -> Result<()> {
    sigma_cov(Kind::Map, cov, order, phi, out)
}

/// Standard deviation of the phase curve, σ_F(ξ) = √(gᵀ Σ g) with
/// g = `[1, cos ξ, sin ξ, …]`, from the full covariance (see [`map_sigma_cov`]).
///
/// ```
/// let cov = [4.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
/// let mut s = [0.0];
/// respect::phase_curve_sigma_cov(&cov, 1, &[0.3], &mut s).unwrap();
/// assert!((s[0] - 5f64.sqrt()).abs() < 1e-15);
/// ```
pub fn phase_curve_sigma_cov(cov: &[f64], order: usize, xi: &[f64], out: &mut [f64]) -> Result<()> {
    sigma_cov(Kind::Phase, cov, order, xi, out)
}

/// Standard deviation of the map from independent coefficient sigmas,
/// σ_J(φ) = √(Σ_i g_i² σ_i²) (the diagonal special case of [`map_sigma_cov`]).
///
/// Errors: `BadLength`, `NonFinite`, `Domain` (σ < 0). `out` untouched on error.
///
/// ```
/// let mut s = [0.0];
/// respect::map_sigma_diag(&[0.0, 0.0, 0.0, 1.0, 0.0], 2, &[0.0], &mut s).unwrap();
/// assert!((s[0] - 3.0).abs() < 1e-14);
/// ```
pub fn map_sigma_diag(sigma: &[f64], order: usize, phi: &[f64], out: &mut [f64]) -> Result<()> {
    sigma_diag(Kind::Map, false, sigma, order, phi, out)
}

/// Standard deviation of the phase curve from independent coefficient
/// sigmas, σ_F(ξ) = √(Σ_i g_i² σ_i²).
///
/// ```
/// let mut s = [0.0];
/// respect::phase_curve_sigma_diag(&[3.0, 4.0, 0.0], 1, &[0.0], &mut s).unwrap();
/// assert!((s[0] - 5.0).abs() < 1e-15);
/// ```
pub fn phase_curve_sigma_diag(
    sigma: &[f64],
    order: usize,
    xi: &[f64],
    out: &mut [f64],
) -> Result<()> {
    sigma_diag(Kind::Phase, false, sigma, order, xi, out)
}

/// Upper bound on σ_J(φ) in the spirit of the paper's Appendix-A linear sum,
/// made a true bound by taking magnitudes: σ_bound = Σ_i |g_i| σ_i ≥ σ_J for
/// any correlation between the coefficients. Not a standard deviation.
///
/// ```
/// let mut b = [0.0];
/// let mut s = [0.0];
/// let sig = [1.0, 1.0, 1.0];
/// respect::map_sigma_bound(&sig, 1, &[0.7], &mut b).unwrap();
/// respect::map_sigma_diag(&sig, 1, &[0.7], &mut s).unwrap();
/// assert!(b[0] >= s[0]);
/// ```
pub fn map_sigma_bound(sigma: &[f64], order: usize, phi: &[f64], out: &mut [f64]) -> Result<()> {
    sigma_diag(Kind::Map, true, sigma, order, phi, out)
}

/// Validates a covariance: `Ok` if `cov` (row-major `n × n`, n ≤ 9) is finite,
/// symmetric to 1e-12 relative and positive semi-definite (eigenvalues
/// ≥ −1e-10 × the largest).
///
/// ```
/// assert!(respect::check_covariance(&[1.0, 2.0, 2.0, 1.0], 2).is_err());
/// assert!(respect::check_covariance(&[2.0, 1.0, 1.0, 2.0], 2).is_ok());
/// ```
pub fn check_covariance(cov: &[f64], n: usize) -> Result<()> {
    if n == 0 {
        return Err(Error::BadLength);
    }
    check_cov(cov, n).map(|_| ())
}
