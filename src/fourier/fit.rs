//! Weighted linear least-squares fit of a phase curve to a Fourier series of
//! order N (Cubillos et al. 2021 §4.2 order selection; App. A model).
//!
//! Method: normal equations AᵀWA c = AᵀWy with W = diag(1/σ²), in fixed-size
//! 9 × 9 storage (N ≤ [`MAX_ORDER`] = 4, no allocation), Cholesky
//! factorisation with a relative pivot test (pivot < 1e-12 × its diagonal →
//! `Singular`, e.g. all phases equal or fewer distinct phases than
//! coefficients), one step of iterative refinement, covariance (AᵀWA)⁻¹.
//! χ² = Σ ((y − Ac)/σ)², BIC = χ² + k ln n, AIC = χ² + 2k (k = 1 + 2N;
//! Gaussian likelihood up to a constant common to all orders).
//!
//! Tested: noiseless recovery to 1e-10, covariance vs the scatter of refits of
//! noisy data, BIC picks order 2 on order-2 data (tests/fourier/fit.rs).

use super::map::{n_coef, phase_row, MAX_COEF, MAX_ORDER};
use crate::error::{ensure_finite, ensure_len, Error};
use crate::Result;

/// Result of [`fourier_fit`]: coefficients `[F0, C1, D1, …]`, their
/// covariance, χ² and the information criteria.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FourierFit {
    order: usize,
    n: usize,
    coef: [f64; MAX_COEF],
    cov: [f64; MAX_COEF * MAX_COEF],
    chi2: f64,
}

impl FourierFit {
    /// Fitted order N.
    pub fn order(&self) -> usize {
        self.order
    }
    /// Best-fit coefficients `[F0, C1, D1, …, CN, DN]` (length 1 + 2N).
    pub fn coef(&self) -> &[f64] {
        // order ≤ MAX_ORDER always; the min lets the compiler drop the check
        &self.coef[..n_coef(self.order.min(MAX_ORDER))]
    }
    /// Row-major (1 + 2N) × (1 + 2N) covariance (AᵀWA)⁻¹ of the coefficients.
    pub fn cov(&self) -> &[f64] {
        let k = n_coef(self.order.min(MAX_ORDER));
        &self.cov[..k * k]
    }
    /// χ² = Σ ((y − model)/σ)² at the best fit.
    pub fn chi2(&self) -> f64 {
        self.chi2
    }
    /// Bayesian information criterion χ² + k ln n (k = 1 + 2N parameters, n points).
    pub fn bic(&self) -> f64 {
        self.chi2 + n_coef(self.order) as f64 * libm::log(self.n as f64)
    }
    /// Akaike information criterion χ² + 2k.
    pub fn aic(&self) -> f64 {
        self.chi2 + 2.0 * n_coef(self.order) as f64
    }
}

pub(crate) type Sq = [[f64; MAX_COEF]; MAX_COEF];

/// In-place Cholesky of the leading k × k block; `Singular` on a relative pivot < 1e-12.
pub(crate) fn cholesky(a: &mut Sq, k: usize) -> Result<()> {
    for j in 0..k {
        let diag = a[j][j];
        let mut d = diag;
        for m in 0..j {
            d -= a[j][m] * a[j][m];
        }
        if d.partial_cmp(&(1e-12 * diag)) != Some(core::cmp::Ordering::Greater) || !d.is_finite() {
            return Err(Error::Singular);
        }
        let l = libm::sqrt(d);
        a[j][j] = l;
        for i in j + 1..k {
            let mut s = a[i][j];
            for m in 0..j {
                s -= a[i][m] * a[j][m];
            }
            a[i][j] = s / l;
        }
    }
    Ok(())
}

pub(crate) fn chol_solve(l: &Sq, k: usize, b: &mut [f64; MAX_COEF]) {
    for i in 0..k {
        let mut s = b[i];
        for m in 0..i {
            s -= l[i][m] * b[m];
        }
        b[i] = s / l[i][i];
    }
    for i in (0..k).rev() {
        let mut s = b[i];
        for m in i + 1..k {
            s -= l[m][i] * b[m];
        }
        b[i] = s / l[i][i];
    }
}

/// Validates the inputs of a fit (shared with the pipeline).
pub(crate) fn check_fit_inputs(xi: &[f64], y: &[f64], sigma: &[f64], order: usize) -> Result<()> {
    if order > MAX_ORDER {
        return Err(Error::BadLength);
    }
    if xi.len() < n_coef(order) {
        return Err(Error::BadLength);
    }
    ensure_len(y.len(), xi.len())?;
    ensure_len(sigma.len(), xi.len())?;
    ensure_finite(xi)?;
    ensure_finite(y)?;
    ensure_finite(sigma)?;
    if sigma.iter().any(|&s| s <= 0.0) {
        return Err(Error::Domain);
    }
    Ok(())
}

/// Normal matrix AᵀWA (leading k × k block, zero elsewhere) of the design rows `rows(i)`.
pub(crate) fn normal_matrix(
    n: usize,
    rows: impl Fn(usize, &mut [f64; MAX_COEF]),
    sigma: impl Fn(usize) -> f64,
    order: usize,
) -> Sq {
    let k = n_coef(order);
    let mut a = [[0.0; MAX_COEF]; MAX_COEF];
    let mut g = [0.0; MAX_COEF];
    for i in 0..n {
        rows(i, &mut g);
        let w = 1.0 / (sigma(i) * sigma(i));
        for r in 0..k {
            let gw = g[r] * w;
            for c in 0..=r {
                a[r][c] += gw * g[c];
            }
        }
    }
    for r in 0..k {
        for c in 0..r {
            a[c][r] = a[r][c];
        }
    }
    a
}

/// The fit core: `y(i)`, `sigma(i)` accessors so the pipeline can fit strided
/// columns; `factor` is the Cholesky factor of AᵀWA when already known.
pub(crate) fn fit_core(
    n: usize,
    rows: impl Fn(usize, &mut [f64; MAX_COEF]) + Copy,
    y: impl Fn(usize) -> f64 + Copy,
    sigma: impl Fn(usize) -> f64 + Copy,
    order: usize,
    with_cov: bool,
    factor: Option<&Sq>,
) -> Result<(FourierFit, Sq)> {
    let k = n_coef(order);
    let l = match factor {
        Some(l) => *l,
        None => {
            let mut l = normal_matrix(n, rows, sigma, order);
            cholesky(&mut l, k)?;
            l
        }
    };
    let mut g = [0.0; MAX_COEF];
    let rhs = |c: &[f64; MAX_COEF], g: &mut [f64; MAX_COEF]| -> ([f64; MAX_COEF], f64) {
        let mut b = [0.0; MAX_COEF];
        let mut chi2 = 0.0;
        for i in 0..n {
            rows(i, g);
            let model: f64 = (0..k).map(|m| g[m] * c[m]).sum();
            let inv = 1.0 / sigma(i);
            let z = (y(i) - model) * inv;
            chi2 += z * z;
            let r = z * inv;
            for m in 0..k {
                b[m] += g[m] * r;
            }
        }
        (b, chi2)
    };
    let zero = [0.0; MAX_COEF];
    let (mut c, _) = rhs(&zero, &mut g);
    chol_solve(&l, k, &mut c);
    // one step of iterative refinement on the residual; χ² from the same
    // pass (the refinement changes the residuals only at rounding level)
    let (mut dc, chi2) = rhs(&c, &mut g);
    chol_solve(&l, k, &mut dc);
    for m in 0..k {
        c[m] += dc[m];
    }
    let mut cov = [0.0; MAX_COEF * MAX_COEF];
    if with_cov {
        for j in 0..k {
            let mut e = [0.0; MAX_COEF];
            e[j] = 1.0;
            chol_solve(&l, k, &mut e);
            for i in 0..k {
                cov[i * k + j] = e[i];
            }
        }
        for i in 0..k {
            for j in 0..i {
                let v = 0.5 * (cov[i * k + j] + cov[j * k + i]);
                cov[i * k + j] = v;
                cov[j * k + i] = v;
            }
        }
    }
    Ok((
        FourierFit {
            order,
            n,
            coef: c,
            cov,
            chi2,
        },
        l,
    ))
}

/// Weighted least-squares fit of `y ± sigma` at phase angles `xi` (rad from
/// eclipse) to F(ξ) = F0 + Σ_{k≤N} C_k cos kξ + D_k sin kξ, N = `order` ≤ 4.
///
/// Errors: `BadLength` (order > 4, fewer than 1 + 2N points, inconsistent
/// lengths), `NonFinite`, `Domain` (σ ≤ 0), `Singular` (degenerate phases).
///
/// ```
/// let xi: Vec<f64> = (0..8).map(|i| i as f64 * 0.7).collect();
/// let y: Vec<f64> = xi.iter().map(|x| 2.0 + 0.5 * x.cos() - 0.25 * x.sin()).collect();
/// let fit = respect::fourier_fit(&xi, &y, &[0.1; 8], 1).unwrap();
/// assert!((fit.coef()[1] - 0.5).abs() < 1e-12 && fit.chi2() < 1e-20);
/// ```
pub fn fourier_fit(xi: &[f64], y: &[f64], sigma: &[f64], order: usize) -> Result<FourierFit> {
    check_fit_inputs(xi, y, sigma, order)?;
    fit_core(
        xi.len(),
        |i, g| phase_row(xi[i], order, g),
        |i| y[i],
        |i| sigma[i],
        order,
        true,
        None,
    )
    .map(|f| f.0)
}

/// Information criterion used by [`select_order`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Criterion {
    /// Bayesian information criterion χ² + k ln n.
    Bic,
    /// Akaike information criterion χ² + 2k.
    Aic,
}

/// Fits orders 1..=`max_order` (≤ 4; orders needing more than n points are
/// skipped) and returns the fit with the lowest criterion.
///
/// Errors: as [`fourier_fit`]; `BadLength` if `max_order` is 0 or > 4.
///
/// ```
/// use respect::Criterion;
/// let xi: Vec<f64> = (0..15).map(|i| (i as f64 / 15.0 - 0.5) * 6.283).collect();
/// let y: Vec<f64> = xi.iter().map(|x| 1.0 + 0.5 * x.cos() + 0.2 * (2.0 * x).cos()).collect();
/// let best = respect::select_order(&xi, &y, &[0.01; 15], 4, Criterion::Bic).unwrap();
/// assert_eq!(best.order(), 2);
/// ```
pub fn select_order(
    xi: &[f64],
    y: &[f64],
    sigma: &[f64],
    max_order: usize,
    criterion: Criterion,
) -> Result<FourierFit> {
    if max_order == 0 || max_order > MAX_ORDER {
        return Err(Error::BadLength);
    }
    check_fit_inputs(xi, y, sigma, 1)?;
    let mut best: Option<FourierFit> = None;
    for order in 1..=max_order {
        if xi.len() < n_coef(order) {
            break;
        }
        let f = fit_core(
            xi.len(),
            |i, g| phase_row(xi[i], order, g),
            |i| y[i],
            |i| sigma[i],
            order,
            true,
            None,
        )?
        .0;
        let score = |f: &FourierFit| match criterion {
            Criterion::Bic => f.bic(),
            Criterion::Aic => f.aic(),
        };
        if best.as_ref().is_none_or(|b| score(&f) < score(b)) {
            best = Some(f);
        }
    }
    best.ok_or(Error::BadLength)
}
