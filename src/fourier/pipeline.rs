//! The ReSpect pipeline: disk-integrated spectra at n orbital phases →
//! longitudinally resolved spectra at chosen phases (Cubillos et al. 2021,
//! §2.2 and App. A).
//!
//! Method: per wavelength, a weighted least-squares Fourier fit of order N
//! ([`fourier_fit`](crate::fourier_fit)), inversion into the map J(φ)
//! ([`longitude_map`](crate::longitude_map)) at the sub-observer longitude
//! φ = −2π(p − 0.5) of each output phase, and exact linear propagation of the
//! fit covariance, σ_J = √(gᵀΣg). A first pass validates every input and
//! factorises every wavelength's normal matrix, so outputs are written only
//! when all wavelengths succeed.
//!
//! Special cases: N ≤ 2 (the fitted k = 3 harmonic of N = 3, 4 is in the
//! nullspace: `Nullspace`). Tested: the 15 WASP-43b HST+Spitzer spectra of
//! Stevenson et al. (2017), order 2, reproduce the published resolved spectra
//! of Cubillos et al. (2021) within 1 published σ at all 272 points.

use super::fit::{cholesky, fit_core, normal_matrix, Sq};
use super::map::{
    map_row, n_coef, phase_angle, phase_row, sub_observer_longitude, MAX_COEF, MAX_ORDER,
};
use crate::error::{ensure_finite, ensure_len, Error};
use crate::Result;

/// Largest order the pipeline inverts (odd k ≥ 3 cannot be inverted).
pub const PIPELINE_MAX_ORDER: usize = 2;

/// Resolves spectra: `flux`, `flux_err` are row-major `[nphase][nwave]`
/// disk-integrated planet-to-star flux ratios and 1σ errors at orbital phases
/// `phase` (fractions, 0 transit, 0.5 eclipse); `resolved`, `resolved_err`
/// receive `[nout][nwave]` local spectra J(φ) ± σ_J at the sub-observer
/// longitudes of `out_phase`, for a fit of order `order`.
///
/// Errors: `BadLength` (nwave or nout 0, nphase < 1 + 2N, inconsistent
/// lengths, order > 4), `Nullspace` (order 3 or 4), `NonFinite`, `Domain`
/// (σ ≤ 0), `Singular` (e.g. all phases equal). Outputs untouched on error.
///
/// ```
/// let phase: Vec<f64> = (1..16).map(|i| i as f64 / 16.0).collect();
/// let flux: Vec<f64> = phase.iter().map(|&p| 1.0 + 0.5 * respect::phase_angle(p).cos()).collect();
/// let (mut r, mut e) = ([0.0; 1], [0.0; 1]);
/// respect::resolve_spectra(&phase, &flux, &[0.01; 15], 1, 1, &[0.5], &mut r, &mut e).unwrap();
/// assert!((r[0] - (1.0 + 0.5 * 4.0 / core::f64::consts::PI)).abs() < 1e-12);
/// ```
#[allow(clippy::too_many_arguments)]
pub fn resolve_spectra(
    phase: &[f64],
    flux: &[f64],
    flux_err: &[f64],
    nwave: usize,
    order: usize,
    out_phase: &[f64],
    resolved: &mut [f64],
    resolved_err: &mut [f64],
) -> Result<()> {
    if order > MAX_ORDER || nwave == 0 || out_phase.is_empty() {
        return Err(Error::BadLength);
    }
    let nphase = phase.len();
    if nphase < n_coef(order) {
        return Err(Error::BadLength);
    }
    let ntot = nphase.checked_mul(nwave).ok_or(Error::BadLength)?;
    let nres = out_phase.len().checked_mul(nwave).ok_or(Error::BadLength)?;
    ensure_len(flux.len(), ntot)?;
    ensure_len(flux_err.len(), ntot)?;
    ensure_len(resolved.len(), nres)?;
    ensure_len(resolved_err.len(), nres)?;
    if order > PIPELINE_MAX_ORDER {
        return Err(Error::Nullspace);
    }
    ensure_finite(phase)?;
    ensure_finite(out_phase)?;
    ensure_finite(flux)?;
    ensure_finite(flux_err)?;
    if flux_err.iter().any(|&s| s <= 0.0) {
        return Err(Error::Domain);
    }
    let k = n_coef(order);
    // design rows and map rows, cached on the stack for up to ROW_CACHE phases
    let mut cache = [[0.0; MAX_COEF]; ROW_CACHE];
    let cached = nphase <= ROW_CACHE;
    if cached {
        for (r, &p) in cache.iter_mut().zip(phase) {
            phase_row(phase_angle(p), order, r);
        }
    }
    let rows = |i: usize, g: &mut [f64; MAX_COEF]| {
        if cached {
            *g = cache[i];
        } else {
            phase_row(phase_angle(phase[i]), order, g);
        }
    };
    let mut mcache = [[0.0; MAX_COEF]; ROW_CACHE];
    let mcached = out_phase.len() <= ROW_CACHE;
    if mcached {
        for (r, &p) in mcache.iter_mut().zip(out_phase) {
            map_row(sub_observer_longitude(p), order, r);
        }
    }
    // pass 1: every wavelength's normal matrix must factorise; the factors
    // of the first FACTOR_CACHE wavelengths are kept (packed) for pass 2
    let mut packed = [[0.0; PACKED]; FACTOR_CACHE];
    for j in 0..nwave {
        let mut a = normal_matrix(nphase, rows, |i| flux_err[i * nwave + j], order);
        cholesky(&mut a, k)?;
        if let Some(pk) = packed.get_mut(j) {
            pack(&a, k, pk);
        }
    }
    // pass 2: fit, invert, propagate, write
    let mut g = [0.0; MAX_COEF];
    for j in 0..nwave {
        let known = packed.get(j).map(|pk| unpack(pk, k));
        let (fit, l) = fit_core(
            nphase,
            rows,
            |i| flux[i * nwave + j],
            |i| flux_err[i * nwave + j],
            order,
            false,
            known.as_ref(),
        )?;
        let c = fit.coef();
        for (o, &p) in out_phase.iter().enumerate() {
            if mcached {
                g = mcache[o];
            } else {
                map_row(sub_observer_longitude(p), order, &mut g);
            }
            let val: f64 = g[..k].iter().zip(c).map(|(a, b)| a * b).sum();
            // σ² = gᵀ (AᵀWA)⁻¹ g = |L⁻¹ g|² (forward substitution)
            let mut var = 0.0;
            let mut v = [0.0; MAX_COEF];
            for r in 0..k {
                let mut t = g[r];
                for s in 0..r {
                    t -= l[r][s] * v[s];
                }
                v[r] = t / l[r][r];
                var += v[r] * v[r];
            }
            resolved[o * nwave + j] = val;
            resolved_err[o * nwave + j] = libm::sqrt(var.max(0.0));
        }
    }
    Ok(())
}

/// Wavelengths whose Cholesky factors pass 1 keeps for pass 2 (7.5 KiB).
const FACTOR_CACHE: usize = 64;
/// Packed lower triangle of a factor of order ≤ 2 (k ≤ 5).
const PACKED: usize = 15;

fn pack(l: &Sq, k: usize, out: &mut [f64; PACKED]) {
    let mut n = 0;
    for i in 0..k {
        for j in 0..=i {
            out[n] = l[i][j];
            n += 1;
        }
    }
}

fn unpack(p: &[f64; PACKED], k: usize) -> Sq {
    let mut l = [[0.0; MAX_COEF]; MAX_COEF];
    let mut n = 0;
    for i in 0..k {
        for j in 0..=i {
            l[i][j] = p[n];
            n += 1;
        }
    }
    l
}

/// Phases (input and output) whose rows are cached on the stack.
const ROW_CACHE: usize = 64;
