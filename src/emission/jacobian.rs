//! Jacobians of the intensity and the flux with respect to the source of each
//! layer, ∂I(μ)/∂B\[k\] and ∂F/∂B\[k\], and with respect to temperature through
//! ∂B/∂T supplied by the caller: ∂I/∂T\[k\] = ∂I/∂B\[k\] · ∂B/∂T\[k\].
//!
//! I is linear in B, so ∂I/∂B\[k\] is the weight of B\[k\] in the scheme:
//! - TRAPEZOID: c_k = d_k \[k < L\] + d_{k−1} \[itop < k ≤ L\] + e_L \[k = L\],
//!   d_k = −½ (e_{k+1} − e_k); when L − itop = 1, c_L = 1 and the rest 0;
//! - LINEAR: c_k = (e_k − e_{k+1} − G_k) \[k < L\] + G_{k−1} \[itop < k ≤ L\] + e_L \[k = L\]
//!   (G_k as in `plane_parallel.rs`);
//!   rows above itop and below L are 0. Flux: Σ_j W_j c_k(μ_j).
//!
//! ∂B/∂T comes from the Planck module (or any source model): the caller passes
//! it as an array `[nlayers][nwave]`, which keeps this kernel free of any
//! assumption about how B was made.
//!
//! Accuracy (tests/emission): equal to central finite differences of
//! [`crate::intensity`] and [`crate::flux`] to 1e-6 relative.
// Index loops over several equal-length block arrays: the form LLVM vectorises.
#![allow(clippy::needless_range_loop)]
use super::flux::{angle_at, resolve, Angles};
use super::plane_parallel::{check_mu, g_series, Column, RtScheme, BLK, G_SERIES_MAX};
use super::quadrature::MAX_GAUSS_ORDER;
use crate::error::{ensure_finite, ensure_len, Error};
use crate::special::exp::exp_neg;
use crate::Result;

/// Calls `sink(k, c)` for every layer k (0..nl) with c = ∂I(μ)/∂B\[k\] over the
/// wavenumbers w0..w0+n.
fn block_coeffs(
    col: &Column,
    nl: usize,
    mu: f64,
    scheme: RtScheme,
    w0: usize,
    n: usize,
    mut sink: impl FnMut(usize, &[f64]),
) {
    let nw = col.nwave;
    let itop = col.itop;
    let inv = 1.0 / mu;
    let mut lastf = [0.0f64; BLK];
    let mut one = [0.0f64; BLK];
    let mut ecur = [0.0f64; BLK];
    let mut carry = [0.0f64; BLK];
    let mut c = [0.0f64; BLK];
    let zeros = [0.0f64; BLK];
    let mut kmax = itop;
    for i in 0..n {
        let l = col.last(w0 + i);
        kmax = kmax.max(l);
        lastf[i] = l as f64;
        let special = scheme == RtScheme::Trapezoid && l == itop + 1;
        one[i] = if special { 1.0 } else { 0.0 };
    }
    let t0 = &col.tau[itop * nw + w0..][..n];
    for i in 0..n {
        ecur[i] = exp_neg(-t0[i] * inv);
    }
    for k in 0..itop {
        sink(k, &zeros[..n]);
    }
    for k in itop..=kmax {
        let kf = k as f64;
        let kn = (k + 1).min(nl - 1);
        let ta = &col.tau[k * nw + w0..][..n];
        let tb = &col.tau[kn * nw + w0..][..n];
        let (lastf, one, ecur, carry, c) = (
            &lastf[..n],
            &one[..n],
            &mut ecur[..n],
            &mut carry[..n],
            &mut c[..n],
        );
        for i in 0..n {
            let e = exp_neg(-tb[i] * inv);
            let (own, next) = match scheme {
                RtScheme::Trapezoid => {
                    let d = -0.5 * (e - ecur[i]);
                    (d, d)
                }
                RtScheme::Linear => {
                    let dl = (tb[i] - ta[i]) * inv;
                    let diff = ecur[i] - e;
                    let g = if dl < G_SERIES_MAX {
                        ecur[i] * g_series(dl)
                    } else {
                        diff / dl - e
                    };
                    (diff - g, g)
                }
            };
            let below = kf < lastf[i];
            let at = kf == lastf[i];
            let mut v = carry[i] + if below { own } else { 0.0 } + if at { ecur[i] } else { 0.0 };
            // Pyrat Bay's one-layer case: I = B[L]
            v = if one[i] == 1.0 {
                if at {
                    1.0
                } else {
                    0.0
                }
            } else {
                v
            };
            c[i] = if kf > lastf[i] { 0.0 } else { v };
            carry[i] = if below { next } else { 0.0 };
            ecur[i] = e;
        }
        sink(k, c);
    }
    for k in kmax + 1..nl {
        sink(k, &zeros[..n]);
    }
}

fn check_dbdt(col: &Column, dbdt: Option<&[f64]>) -> Result<()> {
    if let Some(d) = dbdt {
        ensure_len(d.len(), col.tau.len())?;
        ensure_finite(d)?;
    }
    Ok(())
}

/// Jacobian of the intensity: `out[j][k][w]` = ∂I(μ_j, w)/∂B\[k\]\[w\] (unitless;
/// `dbdt = None`), or ∂I/∂T\[k\]\[w\] = ∂I/∂B\[k\]\[w\] · `dbdt[k][w]` (erg s⁻¹ cm⁻² sr⁻¹ cm K⁻¹
/// when `dbdt` is ∂B/∂T `[nlayers][nwave]` in erg s⁻¹ cm⁻² sr⁻¹ cm K⁻¹).
/// `out` is `[nmu][nlayers][nwave]`; rows outside [itop, ideep\[w\]] are 0.
///
/// Errors: as [`crate::intensity`]; `BadLength`/`NonFinite` for `dbdt`. `out`
/// untouched on error.
///
/// ```
/// use respect::{intensity_jacobian, Column, RtScheme};
/// let (tau, b) = ([0.0, 1.0], [1.0, 2.0]);
/// let mut jac = [0.0; 2];
/// intensity_jacobian(&Column::new(&tau, &b, 1), &[1.0], RtScheme::Linear, None, &mut jac).unwrap();
/// // I = B0 (1 − 2/e) + B1 (1/e + 1 − 2/e) ... weights sum to 1
/// assert!((jac[0] + jac[1] - 1.0).abs() < 1e-15);
/// ```
pub fn intensity_jacobian(
    col: &Column,
    mu: &[f64],
    scheme: RtScheme,
    dbdt: Option<&[f64]>,
    out: &mut [f64],
) -> Result<()> {
    let nl = col.validate()?;
    check_mu(mu)?;
    check_dbdt(col, dbdt)?;
    let per_mu = col.tau.len();
    ensure_len(
        out.len(),
        mu.len().checked_mul(per_mu).ok_or(Error::BadLength)?,
    )?;
    let nw = col.nwave;
    let mut w0 = 0;
    while w0 < nw {
        let n = BLK.min(nw - w0);
        for (j, &m) in mu.iter().enumerate() {
            let oj = &mut out[j * per_mu..(j + 1) * per_mu];
            block_coeffs(col, nl, m, scheme, w0, n, |k, c| {
                let o = &mut oj[k * nw + w0..][..n];
                match dbdt {
                    Some(d) => {
                        for ((o, &c), &d) in o.iter_mut().zip(c).zip(&d[k * nw + w0..][..n]) {
                            *o = c * d;
                        }
                    }
                    None => o.copy_from_slice(c),
                }
            });
        }
        w0 += n;
    }
    Ok(())
}

/// Jacobian of the flux: `out[k][w]` = ∂F(w)/∂B\[k\]\[w\] = Σ_j W_j ∂I(μ_j)/∂B\[k\]
/// (sr; `dbdt = None`) or ∂F/∂T\[k\]\[w\] with ∂B/∂T `dbdt` `[nlayers][nwave]`.
/// `out` is `[nlayers][nwave]`.
///
/// Errors: as [`crate::flux`]; `BadLength`/`NonFinite` for `dbdt`. `out`
/// untouched on error.
///
/// ```
/// use respect::{flux_jacobian, Angles, Column, RtScheme};
/// let (tau, b) = ([0.0, 1.0, 50.0], [1.0, 2.0, 3.0]);
/// let mut jac = [0.0; 3];
/// flux_jacobian(&Column::new(&tau, &b, 1), Angles::PyratBay, RtScheme::Linear, None, &mut jac).unwrap();
/// assert!((jac.iter().sum::<f64>() - std::f64::consts::PI).abs() < 1e-13);
/// ```
pub fn flux_jacobian(
    col: &Column,
    angles: Angles,
    scheme: RtScheme,
    dbdt: Option<&[f64]>,
    out: &mut [f64],
) -> Result<()> {
    let nl = col.validate()?;
    let (mut mb, mut wb) = ([0.0; MAX_GAUSS_ORDER], [0.0; MAX_GAUSS_ORDER]);
    let nang = resolve(&angles, &mut mb, &mut wb)?;
    check_dbdt(col, dbdt)?;
    ensure_len(out.len(), col.tau.len())?;
    let (mu, wts) = angle_at(&angles, &mb, &wb, nang);
    let nw = col.nwave;
    for v in out.iter_mut() {
        *v = 0.0;
    }
    let mut w0 = 0;
    while w0 < nw {
        let n = BLK.min(nw - w0);
        for (&m, &wj) in mu.iter().zip(wts) {
            block_coeffs(col, nl, m, scheme, w0, n, |k, c| {
                let o = &mut out[k * nw + w0..][..n];
                match dbdt {
                    Some(d) => {
                        for ((o, &c), &d) in o.iter_mut().zip(c).zip(&d[k * nw + w0..][..n]) {
                            *o += wj * c * d;
                        }
                    }
                    None => {
                        for (o, &c) in o.iter_mut().zip(c) {
                            *o += wj * c;
                        }
                    }
                }
            });
        }
        w0 += n;
    }
    Ok(())
}
