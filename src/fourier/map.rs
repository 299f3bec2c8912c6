//! Phase curve and longitudinal brightness map of a Fourier series
//! (Cubillos et al. 2021, App. A, eqs. `good_phase` and `normalized_map`;
//! Cowan & Agol 2008).
//!
//! Method: direct evaluation. `T_k` is the edge-on disk-integration transfer
//! factor of harmonic k relative to k = 0, i.e. the cosine moment of the
//! normalised visibility kernel max(cos x, 0)/2: T_0 = 1, T_1 = π/4, even k:
//! T_k = cos(kπ/2)/(1 − k²) (T_2 = 1/3, T_4 = −1/15), odd k ≥ 3: 0 (nullspace).
//! The map of order 2 is the paper's eq. `normalized_map` (4/π and 3 factors).
//!
//! Special cases: a map needs every odd k ≥ 3 coefficient to be exactly 0,
//! otherwise `Nullspace`. Tested: numerical disk integration of the map
//! (fine latitude–longitude grid, edge-on, μ dA weights) returns the phase
//! curve to 1e-6 relative for orders 1, 2, 4 (tests/fourier/map.rs).

use crate::error::{ensure_finite, ensure_len, Error};
use crate::Result;
use core::f64::consts::PI;

/// Largest order handled by the fixed-size kernels (fit, covariance checks,
/// Monte Carlo, pipeline): 1 + 2·4 = 9 coefficients.
pub const MAX_ORDER: usize = 4;
/// Number of coefficients at [`MAX_ORDER`].
pub const MAX_COEF: usize = 1 + 2 * MAX_ORDER;

/// Number of coefficients `1 + 2N` of an order-`N` series.
///
/// ```
/// assert_eq!(respect::n_coef(2), 5);
/// ```
pub const fn n_coef(order: usize) -> usize {
    1 + 2 * order
}

/// Phase angle from eclipse ξ = 2π (p − 0.5) (radians) of the orbital phase
/// fraction `p` (0 transit, 0.5 eclipse).
///
/// ```
/// assert_eq!(respect::phase_angle(0.5), 0.0);
/// ```
pub fn phase_angle(p: f64) -> f64 {
    2.0 * PI * (p - 0.5)
}

/// Sub-observer longitude φ = −2π (p − 0.5) (radians; 0 at the sub-stellar
/// point, increasing eastward) facing the observer at orbital phase `p`.
///
/// ```
/// assert_eq!(respect::sub_observer_longitude(0.5), 0.0);
/// assert!(respect::sub_observer_longitude(0.75) < 0.0); // west after eclipse
/// ```
pub fn sub_observer_longitude(p: f64) -> f64 {
    -2.0 * PI * (p - 0.5)
}

/// Transfer factor T_k of harmonic `k` under edge-on disk integration,
/// relative to k = 0: 1, π/4, then cos(kπ/2)/(1 − k²) for even k and 0 for odd
/// k ≥ 3 (nullspace).
///
/// ```
/// assert_eq!(respect::transfer_factor(2), 1.0 / 3.0);
/// assert_eq!(respect::transfer_factor(3), 0.0);
/// ```
pub fn transfer_factor(k: usize) -> f64 {
    match k {
        0 => 1.0,
        1 => PI / 4.0,
        _ if k % 2 == 1 => 0.0,
        _ => {
            let sign = if (k / 2).is_multiple_of(2) { 1.0 } else { -1.0 };
            let kf = k as f64;
            sign / (1.0 - kf * kf)
        }
    }
}

/// Checks the coefficient vector of an order-`order` series.
pub(crate) fn check_coef(coef: &[f64], order: usize) -> Result<()> {
    ensure_len(
        coef.len(),
        order.checked_mul(2).ok_or(Error::BadLength)? + 1,
    )?;
    ensure_finite(coef)
}

/// Checks that every odd harmonic k ≥ 3 is exactly zero.
pub(crate) fn check_nullspace(coef: &[f64], order: usize) -> Result<()> {
    // (a_k, b_k) pairs by iteration: no index can fail
    let pairs = coef.get(1..).unwrap_or(&[]).chunks_exact(2).take(order);
    for (i, ab) in pairs.enumerate() {
        let k = i + 1;
        if k >= 3 && k % 2 == 1 && ab.iter().any(|&v| v != 0.0) {
            return Err(Error::Nullspace);
        }
    }
    Ok(())
}

/// Writes the gradient of F(ξ) with respect to the coefficients,
/// `[1, cos ξ, sin ξ, …, cos Nξ, sin Nξ]`, into `row[..1 + 2N]`.
pub(crate) fn phase_row(xi: f64, order: usize, row: &mut [f64]) {
    let Some((r0, rest)) = row.split_first_mut() else {
        return;
    };
    *r0 = 1.0;
    let (s1, c1) = libm::sincos(xi);
    let (mut s, mut c) = (0.0, 1.0);
    for (i, pair) in rest.chunks_exact_mut(2).take(order).enumerate() {
        let k = i + 1;
        // exact angles for k ≤ 2, recurrence beyond is accurate to a few ulp
        let (sk, ck) = if k <= 2 {
            libm::sincos(k as f64 * xi)
        } else {
            (s * c1 + c * s1, c * c1 - s * s1)
        };
        if let [a, b] = pair {
            *a = ck;
            *b = sk;
        }
        s = sk;
        c = ck;
    }
}

/// Writes the gradient of J(φ) with respect to the phase-curve coefficients,
/// `[1, cos φ/T_1, −sin φ/T_1, …]` (odd k ≥ 3 entries are 0), into `row[..1 + 2N]`.
pub(crate) fn map_row(phi: f64, order: usize, row: &mut [f64]) {
    phase_row(phi, order, row);
    let pairs = row
        .get_mut(1..)
        .unwrap_or(&mut [])
        .chunks_exact_mut(2)
        .take(order);
    for (i, pair) in pairs.enumerate() {
        let t = transfer_factor(i + 1);
        if let [a, b] = pair {
            if t == 0.0 {
                *a = 0.0;
                *b = 0.0;
            } else {
                *a /= t;
                *b = -*b / t;
            }
        }
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Phase curve F(ξ) = F0 + Σ_k C_k cos kξ + D_k sin kξ of `coef`
/// (`[F0, C1, D1, …]`, length 1 + 2·`order`), at `xi` (radians from eclipse).
///
/// Errors: `BadLength` (coefficient length, `out.len() != xi.len()`, empty
/// `xi`), `NonFinite`. `out` is untouched on error.
///
/// ```
/// let mut f = [0.0; 2];
/// respect::phase_curve(&[1.0, 0.5, 0.0], 1, &[0.0, core::f64::consts::PI], &mut f).unwrap();
/// assert_eq!(f, [1.5, 0.5]);
/// ```
pub fn phase_curve(coef: &[f64], order: usize, xi: &[f64], out: &mut [f64]) -> Result<()> {
    check_coef(coef, order)?;
    if xi.is_empty() {
        return Err(Error::BadLength);
    }
    ensure_len(out.len(), xi.len())?;
    ensure_finite(xi)?;
    let mut row = RowBuf::new(order);
    for (o, &x) in out.iter_mut().zip(xi) {
        phase_row_any(x, order, &mut row);
        *o = row.dot(coef);
    }
    Ok(())
}

/// Longitudinal map J(φ) = F0 + Σ_k (C_k cos kφ − D_k sin kφ)/T_k of the
/// phase-curve coefficients `coef` at longitudes `phi` (radians, 0 at the
/// sub-stellar point, eastward positive). Same normalisation as the
/// disk-integrated flux (a uniform map equals F0).
///
/// Errors: as [`phase_curve`], plus `Nullspace` if an odd harmonic k ≥ 3 is
/// non-zero. `out` is untouched on error.
///
/// ```
/// let mut j = [0.0];
/// respect::longitude_map(&[1.0, 0.5, 0.0], 1, &[0.0], &mut j).unwrap();
/// assert!((j[0] - (1.0 + 2.0 / core::f64::consts::PI)).abs() < 1e-15);
/// ```
pub fn longitude_map(coef: &[f64], order: usize, phi: &[f64], out: &mut [f64]) -> Result<()> {
    check_coef(coef, order)?;
    check_nullspace(coef, order)?;
    if phi.is_empty() {
        return Err(Error::BadLength);
    }
    ensure_len(out.len(), phi.len())?;
    ensure_finite(phi)?;
    let mut row = RowBuf::new(order);
    for (o, &p) in out.iter_mut().zip(phi) {
        map_row_any(p, order, &mut row);
        *o = row.dot(coef);
    }
    Ok(())
}

/// Map coefficients `[a0, a1, b1, …, aN, bN]` of J(φ) = a0 + Σ a_k cos kφ +
/// b_k sin kφ from the phase-curve coefficients: a_k = C_k/T_k, b_k = −D_k/T_k
/// (odd k ≥ 3 must be 0 and stay 0).
///
/// Errors: `BadLength`, `NonFinite`, `Nullspace`; `out` untouched on error.
///
/// ```
/// let mut m = [0.0; 5];
/// respect::map_coefficients(&[1.0, 0.0, 0.0, 0.1, 0.2], 2, &mut m).unwrap();
/// assert!((m[3] - 0.3).abs() < 1e-15 && (m[4] + 0.6).abs() < 1e-15);
/// ```
pub fn map_coefficients(coef: &[f64], order: usize, out: &mut [f64]) -> Result<()> {
    check_coef(coef, order)?;
    check_nullspace(coef, order)?;
    ensure_len(out.len(), coef.len())?;
    // out and coef both 1 + 2N long (checked): iterate, no index can fail
    let (Some((o0, out)), Some((c0, coef))) = (out.split_first_mut(), coef.split_first()) else {
        return Err(Error::BadLength);
    };
    *o0 = *c0;
    for (i, (o, c)) in out
        .chunks_exact_mut(2)
        .zip(coef.chunks_exact(2))
        .enumerate()
    {
        let t = transfer_factor(i + 1);
        if let ([oa, ob], [ca, cb]) = (o, c) {
            if t == 0.0 {
                *oa = 0.0;
                *ob = 0.0;
            } else {
                *oa = ca / t;
                *ob = -cb / t;
            }
        }
    }
    Ok(())
}

/// A row buffer of any order without allocation: orders above [`MAX_ORDER`]
/// are evaluated term by term.
pub(crate) struct RowBuf {
    row: [f64; MAX_COEF],
    order: usize,
    xi: f64,
    map: bool,
}

impl RowBuf {
    pub(crate) fn new(order: usize) -> Self {
        RowBuf {
            row: [0.0; MAX_COEF],
            order,
            xi: 0.0,
            map: false,
        }
    }
    fn dot(&self, coef: &[f64]) -> f64 {
        if self.order <= MAX_ORDER {
            return dot(&self.row[..n_coef(self.order)], coef);
        }
        let mut s = coef[0];
        for k in 1..=self.order {
            let (sk, ck) = libm::sincos(k as f64 * self.xi);
            if self.map {
                let t = transfer_factor(k);
                if t != 0.0 {
                    s += (coef[2 * k - 1] * ck - coef[2 * k] * sk) / t;
                }
            } else {
                s += coef[2 * k - 1] * ck + coef[2 * k] * sk;
            }
        }
        s
    }
}

fn phase_row_any(xi: f64, order: usize, r: &mut RowBuf) {
    r.xi = xi;
    r.map = false;
    if order <= MAX_ORDER {
        phase_row(xi, order, &mut r.row);
    }
}

fn map_row_any(phi: f64, order: usize, r: &mut RowBuf) {
    r.xi = phi;
    r.map = true;
    if order <= MAX_ORDER {
        map_row(phi, order, &mut r.row);
    }
}
