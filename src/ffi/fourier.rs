//! C shims of `fourier/`: phase curve, map, uncertainties, difference metric,
//! re-parameterisations, least-squares fit, the ReSpect pipeline, Monte Carlo
//! and map minimum. Coefficients are `[F0, C1, D1, …, CN, DN]` (1 + 2N doubles),
//! covariances row-major (1 + 2N)².
use super::{at_least, checked_len, guard, input, output, respect_status, status, FfiResult};
use respect_status::*;

fn ncoef(order: usize) -> FfiResult<usize> {
    checked_len(order, 2)?
        .checked_add(1)
        .ok_or(RESPECT_ERR_BAD_LENGTH)
}

/// Phase curve F(ξ) = F0 + Σ C_k cos kξ + D_k sin kξ at `n` phase angles `xi`
/// (rad from eclipse, ξ = 2π(p − 0.5)) into `out`.
///
/// # Safety
/// `coef` holds 1 + 2·`order` doubles; `xi`, `out` hold `n` doubles.
#[no_mangle]
pub unsafe extern "C" fn respect_phase_curve(
    coef: *const f64,
    order: usize,
    xi: *const f64,
    n: usize,
    out: *mut f64,
) -> respect_status {
    guard(|| {
        let c = unsafe { input(coef, ncoef(order)?) }?;
        let x = unsafe { input(xi, n) }?;
        let o = unsafe { output(out, n, &[c, x]) }?;
        at_least(n, 1)?;
        status(crate::phase_curve(c, order, x, o))
    })
}

/// Longitudinal map J(φ) = F0 + Σ (C_k cos kφ − D_k sin kφ)/T_k at `n`
/// longitudes `phi` (rad, 0 sub-stellar, eastward positive) into `out`.
/// `RESPECT_ERR_NULLSPACE` if an odd harmonic k ≥ 3 is non-zero.
///
/// # Safety
/// `coef` holds 1 + 2·`order` doubles; `phi`, `out` hold `n` doubles.
#[no_mangle]
pub unsafe extern "C" fn respect_longitude_map(
    coef: *const f64,
    order: usize,
    phi: *const f64,
    n: usize,
    out: *mut f64,
) -> respect_status {
    guard(|| {
        let c = unsafe { input(coef, ncoef(order)?) }?;
        let x = unsafe { input(phi, n) }?;
        let o = unsafe { output(out, n, &[c, x]) }?;
        at_least(n, 1)?;
        status(crate::longitude_map(c, order, x, o))
    })
}

/// Map standard deviation σ_J(φ) = √(gᵀΣg) from the full covariance `cov`
/// ((1 + 2N)², order ≤ 4) at `n` longitudes. `RESPECT_ERR_NOT_PSD` if `cov`
/// is not symmetric positive semi-definite.
///
/// # Safety
/// `cov` holds (1 + 2·`order`)² doubles; `phi`, `out` hold `n` doubles.
#[no_mangle]
pub unsafe extern "C" fn respect_map_sigma(
    cov: *const f64,
    order: usize,
    phi: *const f64,
    n: usize,
    out: *mut f64,
) -> respect_status {
    guard(|| {
        let k = ncoef(order)?;
        let c = unsafe { input(cov, checked_len(k, k)?) }?;
        let x = unsafe { input(phi, n) }?;
        let o = unsafe { output(out, n, &[c, x]) }?;
        at_least(n, 1)?;
        status(crate::map_sigma_cov(c, order, x, o))
    })
}

/// Map standard deviation from independent coefficient sigmas `sigma`
/// (1 + 2N), σ_J = √(Σ g_i² σ_i²).
///
/// # Safety
/// `sigma` holds 1 + 2·`order` doubles; `phi`, `out` hold `n` doubles.
#[no_mangle]
pub unsafe extern "C" fn respect_map_sigma_diag(
    sigma: *const f64,
    order: usize,
    phi: *const f64,
    n: usize,
    out: *mut f64,
) -> respect_status {
    guard(|| {
        let s = unsafe { input(sigma, ncoef(order)?) }?;
        let x = unsafe { input(phi, n) }?;
        let o = unsafe { output(out, n, &[s, x]) }?;
        at_least(n, 1)?;
        status(crate::map_sigma_diag(s, order, x, o))
    })
}

/// Difference metric of App. B at `n` longitudes: δ = J(φ) − F(−φ), σ_δ, σ_Δ.
///
/// # Safety
/// `coef` 1 + 2N doubles, `cov` (1 + 2N)², `phi` and the three outputs `n` each.
#[no_mangle]
pub unsafe extern "C" fn respect_map_difference(
    coef: *const f64,
    cov: *const f64,
    order: usize,
    phi: *const f64,
    n: usize,
    delta: *mut f64,
    sigma_delta: *mut f64,
    sigma_big_delta: *mut f64,
) -> respect_status {
    guard(|| {
        let k = ncoef(order)?;
        let c = unsafe { input(coef, k) }?;
        let v = unsafe { input(cov, checked_len(k, k)?) }?;
        let x = unsafe { input(phi, n) }?;
        let d = unsafe { output(delta, n, &[c, v, x]) }?;
        let sd = unsafe { output(sigma_delta, n, &[c, v, x, d]) }?;
        let sbd = unsafe { output(sigma_big_delta, n, &[c, v, x, d, sd]) }?;
        at_least(n, 1)?;
        status(crate::map_difference(c, v, order, x, d, sd, sbd))
    })
}

/// Weighted least-squares Fourier fit of order N ≤ 4 to `n` points
/// (`xi` rad from eclipse, `y`, `sigma` > 0): `coef` (1 + 2N), `cov`
/// ((1 + 2N)², row-major; may be NULL) and `chi2` (one double; may be NULL).
/// `RESPECT_ERR_BAD_LENGTH` for n < 1 + 2N or N > 4, `RESPECT_ERR_SINGULAR`
/// for degenerate phases, `RESPECT_ERR_DOMAIN` for σ ≤ 0.
///
/// # Safety
/// `xi`, `y`, `sigma` hold `n` doubles; outputs as described.
#[no_mangle]
pub unsafe extern "C" fn respect_fourier_fit(
    xi: *const f64,
    y: *const f64,
    sigma: *const f64,
    n: usize,
    order: usize,
    coef: *mut f64,
    cov: *mut f64,
    chi2: *mut f64,
) -> respect_status {
    guard(|| {
        let k = ncoef(order)?;
        let x = unsafe { input(xi, n) }?;
        let yy = unsafe { input(y, n) }?;
        let s = unsafe { input(sigma, n) }?;
        let c = unsafe { output(coef, k, &[x, yy, s]) }?;
        let v = if cov.is_null() {
            None
        } else {
            Some(unsafe { output(cov, checked_len(k, k)?, &[x, yy, s, c]) }?)
        };
        let q = if chi2.is_null() {
            None
        } else {
            Some(unsafe { output(chi2, 1, &[x, yy, s, c]) }?)
        };
        let fit = status(crate::fourier_fit(x, yy, s, order))?;
        // both k (k * k) long: copy by iteration (no length-mismatch panic)
        for (d, s) in c.iter_mut().zip(fit.coef()) {
            *d = *s;
        }
        if let Some(v) = v {
            for (d, s) in v.iter_mut().zip(fit.cov()) {
                *d = *s;
            }
        }
        if let Some(q) = q {
            q[0] = fit.chi2();
        }
        Ok(())
    })
}

/// Order selection criterion: Bayesian information criterion.
pub const RESPECT_CRITERION_BIC: i32 = 0;
/// Order selection criterion: Akaike information criterion.
pub const RESPECT_CRITERION_AIC: i32 = 1;

/// Fits orders 1..=`max_order` (≤ 4) and writes the order with the lowest
/// criterion (`RESPECT_CRITERION_BIC` or `_AIC`) to `best_order`, and its
/// BIC and AIC to `bic`, `aic` (each may be NULL).
///
/// # Safety
/// `xi`, `y`, `sigma` hold `n` doubles; `best_order` one size_t.
#[no_mangle]
pub unsafe extern "C" fn respect_select_order(
    xi: *const f64,
    y: *const f64,
    sigma: *const f64,
    n: usize,
    max_order: usize,
    criterion: i32,
    best_order: *mut usize,
    bic: *mut f64,
    aic: *mut f64,
) -> respect_status {
    guard(|| {
        let x = unsafe { input(xi, n) }?;
        let yy = unsafe { input(y, n) }?;
        let s = unsafe { input(sigma, n) }?;
        let crit = match criterion {
            RESPECT_CRITERION_BIC => crate::Criterion::Bic,
            RESPECT_CRITERION_AIC => crate::Criterion::Aic,
            _ => return Err(RESPECT_ERR_BAD_OPTION),
        };
        let bo = unsafe { output(best_order, 1, &[]) }?;
        let b = if bic.is_null() {
            None
        } else {
            Some(unsafe { output(bic, 1, &[x, yy, s]) }?)
        };
        let a = if aic.is_null() {
            None
        } else {
            Some(unsafe { output(aic, 1, &[x, yy, s]) }?)
        };
        let fit = status(crate::select_order(x, yy, s, max_order, crit))?;
        bo[0] = fit.order();
        if let Some(b) = b {
            b[0] = fit.bic();
        }
        if let Some(a) = a {
            a[0] = fit.aic();
        }
        Ok(())
    })
}

/// Stevenson et al. (2014) `[F0, c1, Δt (min)]` ± `sigma`, period (days) →
/// `coef` (3) and linearised `cov` (9).
///
/// # Safety
/// `params`, `sigma`, `coef` hold 3 doubles, `cov` 9.
#[no_mangle]
pub unsafe extern "C" fn respect_stevenson2014_to_fourier(
    params: *const f64,
    sigma: *const f64,
    period: f64,
    coef: *mut f64,
    cov: *mut f64,
) -> respect_status {
    guard(|| {
        let p = unsafe { input(params, 3) }?;
        let s = unsafe { input(sigma, 3) }?;
        let c = unsafe { output(coef, 3, &[p, s]) }?;
        let v = unsafe { output(cov, 9, &[p, s, c]) }?;
        status(crate::stevenson2014_to_fourier(p, s, period, c, v))
    })
}

/// Stevenson et al. (2017) `[F0, c1, c2, c3, c4]` ± `sigma`, period, eclipse
/// time `t_e` → `coef` (5) and linearised `cov` (25).
///
/// # Safety
/// `params`, `sigma`, `coef` hold 5 doubles, `cov` 25.
#[no_mangle]
pub unsafe extern "C" fn respect_stevenson2017_to_fourier(
    params: *const f64,
    sigma: *const f64,
    period: f64,
    t_e: f64,
    coef: *mut f64,
    cov: *mut f64,
) -> respect_status {
    guard(|| {
        let p = unsafe { input(params, 5) }?;
        let s = unsafe { input(sigma, 5) }?;
        let c = unsafe { output(coef, 5, &[p, s]) }?;
        let v = unsafe { output(cov, 25, &[p, s, c]) }?;
        status(crate::stevenson2017_to_fourier(p, s, period, t_e, c, v))
    })
}

/// The ReSpect pipeline: `flux`, `flux_err` `[nphase][nwave]` at orbital phases
/// `phase` → `resolved`, `resolved_err` `[nout][nwave]` at the sub-observer
/// longitudes φ = −2π(p − 0.5) of `out_phase`, by a weighted fit of order
/// `order` ≤ 2 per wavelength. Outputs untouched on any error.
///
/// # Safety
/// Each pointer holds the number of doubles its shape says.
#[no_mangle]
pub unsafe extern "C" fn respect_resolve_spectra(
    phase: *const f64,
    nphase: usize,
    flux: *const f64,
    flux_err: *const f64,
    nwave: usize,
    order: usize,
    out_phase: *const f64,
    nout: usize,
    resolved: *mut f64,
    resolved_err: *mut f64,
) -> respect_status {
    guard(|| {
        let ntot = checked_len(nphase, nwave)?;
        let nres = checked_len(nout, nwave)?;
        let p = unsafe { input(phase, nphase) }?;
        let f = unsafe { input(flux, ntot) }?;
        let e = unsafe { input(flux_err, ntot) }?;
        let op = unsafe { input(out_phase, nout) }?;
        let r = unsafe { output(resolved, nres, &[p, f, e, op]) }?;
        let re = unsafe { output(resolved_err, nres, &[p, f, e, op, r]) }?;
        at_least(nwave, 1)?;
        at_least(nout, 1)?;
        at_least(nphase, 1)?;
        status(crate::resolve_spectra(p, f, e, nwave, order, op, r, re))
    })
}

/// Exact minimum over longitude of the map of `coef` (order ≤ 4): writes the
/// longitude (rad, [0, 2π)) to `phi_min` and the value to `j_min`.
///
/// # Safety
/// `coef` holds 1 + 2·`order` doubles; `phi_min`, `j_min` one double each.
#[no_mangle]
pub unsafe extern "C" fn respect_map_minimum(
    coef: *const f64,
    order: usize,
    phi_min: *mut f64,
    j_min: *mut f64,
) -> respect_status {
    guard(|| {
        let c = unsafe { input(coef, ncoef(order)?) }?;
        let pm = unsafe { output(phi_min, 1, &[c]) }?;
        let jm = unsafe { output(j_min, 1, &[c, pm]) }?;
        let (p, j) = status(crate::map_minimum(c, order))?;
        pm[0] = p;
        jm[0] = j;
        Ok(())
    })
}

/// Monte Carlo of the map: per wavelength, `ndraw` multivariate-normal draws
/// of the coefficients (`coef` `[nwave][1+2N]`, `cov` `[nwave][1+2N][1+2N]`),
/// with Xoshiro256++ seeded by `seed`; writes `mean`, `stddev` (ddof = 1) `[nlon][nwave]`
/// and, for the `npct` percentiles (0–100, may be NULL when `npct` = 0),
/// `pct` `[npct][nlon][nwave]`. `scratch` holds `nscratch` ≥ ndraw·nlon
/// doubles when `npct` > 0 (else may be NULL).
///
/// # Safety
/// Each pointer holds the number of doubles its shape says.
#[no_mangle]
pub unsafe extern "C" fn respect_montecarlo_map(
    coef: *const f64,
    cov: *const f64,
    nwave: usize,
    order: usize,
    phi: *const f64,
    nlon: usize,
    ndraw: usize,
    seed: u64,
    percentiles: *const f64,
    npct: usize,
    scratch: *mut f64,
    nscratch: usize,
    mean: *mut f64,
    stddev: *mut f64,
    pct: *mut f64,
) -> respect_status {
    use rand_xoshiro::rand_core::SeedableRng;
    guard(|| {
        let k = ncoef(order)?;
        let c = unsafe { input(coef, checked_len(nwave, k)?) }?;
        let v = unsafe { input(cov, checked_len(checked_len(nwave, k)?, k)?) }?;
        let x = unsafe { input(phi, nlon) }?;
        let q = if npct == 0 {
            &[][..]
        } else {
            unsafe { input(percentiles, npct) }?
        };
        let nout = checked_len(nlon, nwave)?;
        let m = unsafe { output(mean, nout, &[c, v, x, q]) }?;
        let s = unsafe { output(stddev, nout, &[c, v, x, q, m]) }?;
        let pc: &mut [f64] = if npct == 0 {
            &mut []
        } else {
            unsafe { output(pct, checked_len(nout, npct)?, &[c, v, x, q, m, s]) }?
        };
        let sc: &mut [f64] = if nscratch == 0 {
            &mut []
        } else {
            unsafe { output(scratch, nscratch, &[c, v, x, q, m, s, pc]) }?
        };
        at_least(nwave, 1)?;
        let mut sampler = status(crate::GaussianCoefficients::new(c, v, order))?;
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
        status(crate::montecarlo_map(
            &mut sampler,
            &mut rng,
            x,
            ndraw,
            q,
            sc,
            m,
            s,
            pc,
        ))
    })
}

/// Fraction of `ndraw` multivariate-normal draws (as [`respect_montecarlo_map`])
/// whose map is non-negative at every longitude (exact minimum), per
/// wavelength, into `out` (`nwave`).
///
/// # Safety
/// Each pointer holds the number of doubles its shape says.
#[no_mangle]
pub unsafe extern "C" fn respect_nonnegative_fraction(
    coef: *const f64,
    cov: *const f64,
    nwave: usize,
    order: usize,
    ndraw: usize,
    seed: u64,
    out: *mut f64,
) -> respect_status {
    use rand_xoshiro::rand_core::SeedableRng;
    guard(|| {
        let k = ncoef(order)?;
        let c = unsafe { input(coef, checked_len(nwave, k)?) }?;
        let v = unsafe { input(cov, checked_len(checked_len(nwave, k)?, k)?) }?;
        let o = unsafe { output(out, nwave, &[c, v]) }?;
        at_least(nwave, 1)?;
        let mut sampler = status(crate::GaussianCoefficients::new(c, v, order))?;
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
        status(crate::nonnegative_fraction(
            &mut sampler,
            &mut rng,
            ndraw,
            o,
        ))
    })
}

/// Shared body of the Monte Carlo shims.
///
/// # Safety
/// As the callers.
#[allow(clippy::too_many_arguments)]
unsafe fn mc_outputs<S: crate::CoefficientSampler>(
    sampler: &mut S,
    inputs: [&[f64]; 2],
    phi: &[f64],
    ndraw: usize,
    seed: u64,
    percentiles: *const f64,
    npct: usize,
    scratch: *mut f64,
    nscratch: usize,
    mean: *mut f64,
    stddev: *mut f64,
    pct: *mut f64,
) -> FfiResult<()> {
    use rand_xoshiro::rand_core::SeedableRng;
    let nwave = sampler.nwave();
    let nlon = phi.len();
    let q = if npct == 0 {
        &[][..]
    } else {
        unsafe { input(percentiles, npct) }?
    };
    let nout = checked_len(nlon, nwave)?;
    let [a, b] = [inputs[0], inputs[1]];
    let m = unsafe { output(mean, nout, &[a, b, phi, q]) }?;
    let s = unsafe { output(stddev, nout, &[a, b, phi, q, m]) }?;
    let pc: &mut [f64] = if npct == 0 {
        &mut []
    } else {
        unsafe { output(pct, checked_len(nout, npct)?, &[a, b, phi, q, m, s]) }?
    };
    let sc: &mut [f64] = if nscratch == 0 {
        &mut []
    } else {
        unsafe { output(scratch, nscratch, &[a, b, phi, q, m, s, pc]) }?
    };
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
    status(crate::montecarlo_map(
        sampler, &mut rng, phi, ndraw, q, sc, m, s, pc,
    ))
}

/// Monte Carlo of the map through the exact Stevenson et al. (2017)
/// transform: independent normal draws of `params` `[nwave][5]`
/// (`[F0, c1, c2, c3, c4]`) with `sigma` `[nwave][5]`, period and eclipse time
/// `t_e`; outputs as [`respect_montecarlo_map`].
///
/// # Safety
/// Each pointer holds the number of doubles its shape says; the outputs must
/// not overlap each other or the inputs.
#[no_mangle]
pub unsafe extern "C" fn respect_montecarlo_map_stevenson2017(
    params: *const f64,
    sigma: *const f64,
    nwave: usize,
    period: f64,
    t_e: f64,
    phi: *const f64,
    nlon: usize,
    ndraw: usize,
    seed: u64,
    percentiles: *const f64,
    npct: usize,
    scratch: *mut f64,
    nscratch: usize,
    mean: *mut f64,
    stddev: *mut f64,
    pct: *mut f64,
) -> respect_status {
    guard(|| {
        let n = checked_len(nwave, 5)?;
        let p = unsafe { input(params, n) }?;
        let s = unsafe { input(sigma, n) }?;
        let x = unsafe { input(phi, nlon) }?;
        at_least(nwave, 1)?;
        let mut sampler = status(crate::Stevenson2017Draws::new(p, s, period, t_e))?;
        unsafe {
            mc_outputs(
                &mut sampler,
                [p, s],
                x,
                ndraw,
                seed,
                percentiles,
                npct,
                scratch,
                nscratch,
                mean,
                stddev,
                pct,
            )
        }
    })
}

/// Monte Carlo of the map through the exact Stevenson et al. (2014)
/// transform: `params` `[nwave][3]` (`[F0, c1, Δt (min)]`) ± `sigma`, period
/// (days); outputs as [`respect_montecarlo_map`].
///
/// # Safety
/// Each pointer holds the number of doubles its shape says; the outputs must
/// not overlap each other or the inputs.
#[no_mangle]
pub unsafe extern "C" fn respect_montecarlo_map_stevenson2014(
    params: *const f64,
    sigma: *const f64,
    nwave: usize,
    period: f64,
    phi: *const f64,
    nlon: usize,
    ndraw: usize,
    seed: u64,
    percentiles: *const f64,
    npct: usize,
    scratch: *mut f64,
    nscratch: usize,
    mean: *mut f64,
    stddev: *mut f64,
    pct: *mut f64,
) -> respect_status {
    guard(|| {
        let n = checked_len(nwave, 3)?;
        let p = unsafe { input(params, n) }?;
        let s = unsafe { input(sigma, n) }?;
        let x = unsafe { input(phi, nlon) }?;
        at_least(nwave, 1)?;
        let mut sampler = status(crate::Stevenson2014Draws::new(p, s, period))?;
        unsafe {
            mc_outputs(
                &mut sampler,
                [p, s],
                x,
                ndraw,
                seed,
                percentiles,
                npct,
                scratch,
                nscratch,
                mean,
                stddev,
                pct,
            )
        }
    })
}
