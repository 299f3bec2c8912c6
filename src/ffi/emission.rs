//! C shims of `emission/`: optical depth, intensity, flux, quadrature, cloud
//! deck and Jacobians. Each checks its pointers and lengths, then calls the
//! safe kernel; outputs are written only on success.
use super::{checked_len, guard, input, optional, output, respect_status, status, FfiResult};
use crate::{Angles, Column, RtScheme};
use respect_status::*;

/// Pyrat Bay 2.x's trapezoid intensity scheme (`scheme` argument).
pub const RESPECT_RT_TRAPEZOID: i32 = 0;
/// Intensity scheme exact for a source linear in τ within each layer.
pub const RESPECT_RT_LINEAR: i32 = 1;
/// Largest Gauss–Legendre order of `respect_gauss_legendre_mu` / `respect_flux_gauss`.
pub const RESPECT_MAX_GAUSS_ORDER: usize = 64;
/// Number of angles of Pyrat Bay's default set (`respect_pyratbay_angles`).
pub const RESPECT_PYRATBAY_NANGLES: usize = 5;
const _: () = assert!(
    RESPECT_MAX_GAUSS_ORDER == crate::MAX_GAUSS_ORDER
        && RESPECT_PYRATBAY_NANGLES == crate::PYRATBAY_NANGLES
);

/// Borrows a column: `tau`, `bbody` `[nlayers][nwave]`, `ideep` (`nwave`, optional).
unsafe fn column<'a>(
    tau: *const f64,
    bbody: *const f64,
    nlayers: usize,
    nwave: usize,
    ideep: *const i32,
    itop: usize,
) -> FfiResult<Column<'a>> {
    let n = checked_len(nlayers, nwave)?;
    let tau = unsafe { input(tau, n) }?;
    let bbody = unsafe { input(bbody, n) }?;
    let ideep = unsafe { optional(ideep, nwave) }?;
    if n == 0 {
        return Err(RESPECT_ERR_BAD_LENGTH);
    }
    Ok(Column {
        tau,
        bbody,
        nwave,
        ideep,
        itop,
    })
}

/// Optical depth from extinction (cm⁻¹, `[nlayers][nwave]`) over altitude (cm,
/// strictly decreasing, `nlayers`), trapezoid-cumulated from layer `itop`, with
/// the Pyrat Bay `tau_max` cut: writes `tau` `[nlayers][nwave]` and `ideep`
/// (`nwave`: first layer below itop with τ ≥ tau_max, else nlayers − 1).
///
/// # Safety
/// Pointers to arrays of the stated lengths (NULL is reported).
#[no_mangle]
pub unsafe extern "C" fn respect_optical_depth(
    extinction: *const f64,
    altitude: *const f64,
    nlayers: usize,
    nwave: usize,
    itop: usize,
    tau_max: f64,
    tau: *mut f64,
    ideep: *mut i32,
) -> respect_status {
    guard(|| {
        let n = checked_len(nlayers, nwave)?;
        let ext = unsafe { input(extinction, n) }?;
        let z = unsafe { input(altitude, nlayers) }?;
        let tau = unsafe { output(tau, n, &[ext, z]) }?;
        let ideep = unsafe { output(ideep, nwave, &[]) }?;
        status(crate::optical_depth(
            ext, z, nwave, itop, tau_max, tau, ideep,
        ))
    })
}

/// Optical depth from mass opacity κ (cm² g⁻¹, `[nlayers][nwave]`) over pressure
/// (bar, strictly increasing) with gravity (cm s⁻², `ngravity` = 1 or nlayers):
/// dτ = κ dp / g, cut and `ideep` as `respect_optical_depth`.
///
/// # Safety
/// Pointers to arrays of the stated lengths (NULL is reported).
#[no_mangle]
pub unsafe extern "C" fn respect_optical_depth_pressure(
    kappa: *const f64,
    pressure: *const f64,
    nlayers: usize,
    nwave: usize,
    gravity: *const f64,
    ngravity: usize,
    itop: usize,
    tau_max: f64,
    tau: *mut f64,
    ideep: *mut i32,
) -> respect_status {
    guard(|| {
        let n = checked_len(nlayers, nwave)?;
        let kappa = unsafe { input(kappa, n) }?;
        let p = unsafe { input(pressure, nlayers) }?;
        let g = unsafe { input(gravity, ngravity) }?;
        let tau = unsafe { output(tau, n, &[kappa, p, g]) }?;
        let ideep = unsafe { output(ideep, nwave, &[]) }?;
        status(crate::optical_depth_pressure(
            kappa, p, g, nwave, itop, tau_max, tau, ideep,
        ))
    })
}

/// Emergent intensity `out` `[nmu][nwave]` of the column (`tau`, `bbody`
/// `[nlayers][nwave]`, bottom layers `ideep` or NULL for nlayers − 1, top layer
/// `itop`) at the cosines `mu` (in (0, 1]) by `scheme` (`RESPECT_RT_TRAPEZOID`,
/// `RESPECT_RT_LINEAR`; other values give `RESPECT_ERR_BAD_OPTION`).
///
/// # Safety
/// Pointers to arrays of the stated lengths (NULL is reported; `ideep` may be NULL).
#[no_mangle]
pub unsafe extern "C" fn respect_intensity(
    tau: *const f64,
    bbody: *const f64,
    nlayers: usize,
    nwave: usize,
    ideep: *const i32,
    itop: usize,
    mu: *const f64,
    nmu: usize,
    scheme: i32,
    out: *mut f64,
) -> respect_status {
    guard(|| {
        let col = unsafe { column(tau, bbody, nlayers, nwave, ideep, itop) }?;
        let mu = unsafe { input(mu, nmu) }?;
        let out = unsafe { output(out, checked_len(nmu, nwave)?, &[col.tau, col.bbody, mu]) }?;
        let scheme = status(RtScheme::from_i32(scheme))?;
        status(crate::intensity(&col, mu, scheme, out))
    })
}

/// Hemispheric flux `out` (`nwave`) = Σ_j weights\[j\] I(mu\[j\]) of the column (as
/// `respect_intensity`) over any angle set (`nmu` cosines and weights).
///
/// # Safety
/// Pointers to arrays of the stated lengths (NULL is reported; `ideep` may be NULL).
#[no_mangle]
pub unsafe extern "C" fn respect_flux(
    tau: *const f64,
    bbody: *const f64,
    nlayers: usize,
    nwave: usize,
    ideep: *const i32,
    itop: usize,
    mu: *const f64,
    weights: *const f64,
    nmu: usize,
    scheme: i32,
    out: *mut f64,
) -> respect_status {
    guard(|| {
        let col = unsafe { column(tau, bbody, nlayers, nwave, ideep, itop) }?;
        let mu = unsafe { input(mu, nmu) }?;
        let weights = unsafe { input(weights, nmu) }?;
        let out = unsafe { output(out, nwave, &[col.tau, col.bbody, mu, weights]) }?;
        let scheme = status(RtScheme::from_i32(scheme))?;
        status(crate::flux(
            &col,
            Angles::Custom { mu, weights },
            scheme,
            out,
        ))
    })
}

/// Hemispheric flux by Gauss–Legendre quadrature in μ of order `order`
/// (1..=`RESPECT_MAX_GAUSS_ORDER`, else `RESPECT_ERR_DOMAIN`).
///
/// # Safety
/// Pointers to arrays of the stated lengths (NULL is reported; `ideep` may be NULL).
#[no_mangle]
pub unsafe extern "C" fn respect_flux_gauss(
    tau: *const f64,
    bbody: *const f64,
    nlayers: usize,
    nwave: usize,
    ideep: *const i32,
    itop: usize,
    order: usize,
    scheme: i32,
    out: *mut f64,
) -> respect_status {
    guard(|| {
        let col = unsafe { column(tau, bbody, nlayers, nwave, ideep, itop) }?;
        let out = unsafe { output(out, nwave, &[col.tau, col.bbody]) }?;
        let scheme = status(RtScheme::from_i32(scheme))?;
        status(crate::flux(&col, Angles::GaussLegendre(order), scheme, out))
    })
}

/// Angle-free hemispheric flux, exact for a source linear in τ within each layer:
/// F = 2π \[B(τ_b) E3(τ_b) + ∫ B E2 dτ\].
///
/// # Safety
/// Pointers to arrays of the stated lengths (NULL is reported; `ideep` may be NULL).
#[no_mangle]
pub unsafe extern "C" fn respect_flux_e3(
    tau: *const f64,
    bbody: *const f64,
    nlayers: usize,
    nwave: usize,
    ideep: *const i32,
    itop: usize,
    out: *mut f64,
) -> respect_status {
    guard(|| {
        let col = unsafe { column(tau, bbody, nlayers, nwave, ideep, itop) }?;
        let out = unsafe { output(out, nwave, &[col.tau, col.bbody]) }?;
        status(crate::flux_e3(&col, out))
    })
}

/// Gauss–Legendre cosines `mu` and hemispheric-flux weights `weights` (each
/// `order` long; F = Σ W_j I(μ_j)).
///
/// # Safety
/// `mu` and `weights` point to `order` doubles (NULL is reported).
#[no_mangle]
pub unsafe extern "C" fn respect_gauss_legendre_mu(
    order: usize,
    mu: *mut f64,
    weights: *mut f64,
) -> respect_status {
    guard(|| {
        let mu = unsafe { output(mu, order, &[]) }?;
        let weights = unsafe { output(weights, order, &[mu]) }?;
        status(crate::gauss_legendre_mu(mu, weights))
    })
}

/// Pyrat Bay 2.x's default angles (0, 20, 40, 60, 80 degrees): cosines `mu`
/// and flux weights `weights`, `RESPECT_PYRATBAY_NANGLES` each.
///
/// # Safety
/// `mu` and `weights` point to `RESPECT_PYRATBAY_NANGLES` doubles (NULL is reported).
#[no_mangle]
pub unsafe extern "C" fn respect_pyratbay_angles(
    mu: *mut f64,
    weights: *mut f64,
) -> respect_status {
    guard(|| {
        let n = crate::PYRATBAY_NANGLES;
        let mu = unsafe { output(mu, n, &[]) }?;
        let weights = unsafe { output(weights, n, &[mu]) }?;
        let (m, w) = crate::pyratbay_angles();
        mu.copy_from_slice(&m);
        weights.copy_from_slice(&w);
        Ok(())
    })
}

/// Opaque gray cloud deck at `p_cloud` (bar) applied in place to `tau`, `bbody`
/// (`[nlayers][nwave]`) and `ideep` (`nwave`) on `pressure` (bar, increasing);
/// writes the cloud layer index to `icloud`.
///
/// # Safety
/// Pointers to arrays of the stated lengths (NULL is reported).
#[no_mangle]
pub unsafe extern "C" fn respect_cloud_deck(
    pressure: *const f64,
    nlayers: usize,
    nwave: usize,
    p_cloud: f64,
    tau: *mut f64,
    bbody: *mut f64,
    ideep: *mut i32,
    icloud: *mut i32,
) -> respect_status {
    guard(|| {
        let n = checked_len(nlayers, nwave)?;
        let p = unsafe { input(pressure, nlayers) }?;
        let tau = unsafe { output(tau, n, &[p]) }?;
        let bbody = unsafe { output(bbody, n, &[p, tau]) }?;
        let ideep = unsafe { output(ideep, nwave, &[]) }?;
        let icloud = unsafe { output(icloud, 1, &[]) }?;
        let ic = status(crate::cloud_deck(p, p_cloud, tau, bbody, ideep))?;
        icloud[0] = ic as i32;
        Ok(())
    })
}

/// Intensity Jacobian `out` `[nmu][nlayers][nwave]`: ∂I/∂B (when `dbdt` is NULL)
/// or ∂I/∂T = ∂I/∂B · dbdt (`dbdt` = ∂B/∂T `[nlayers][nwave]`).
///
/// # Safety
/// Pointers to arrays of the stated lengths (NULL is reported; `ideep`, `dbdt` may be NULL).
#[no_mangle]
pub unsafe extern "C" fn respect_intensity_jacobian(
    tau: *const f64,
    bbody: *const f64,
    nlayers: usize,
    nwave: usize,
    ideep: *const i32,
    itop: usize,
    mu: *const f64,
    nmu: usize,
    scheme: i32,
    dbdt: *const f64,
    out: *mut f64,
) -> respect_status {
    guard(|| {
        let col = unsafe { column(tau, bbody, nlayers, nwave, ideep, itop) }?;
        let mu = unsafe { input(mu, nmu) }?;
        let dbdt = unsafe { optional(dbdt, col.tau.len()) }?;
        let n = checked_len(nmu, col.tau.len())?;
        let ins: [&[f64]; 4] = [col.tau, col.bbody, mu, dbdt.unwrap_or(&[])];
        let out = unsafe { output(out, n, &ins) }?;
        let scheme = status(RtScheme::from_i32(scheme))?;
        status(crate::intensity_jacobian(&col, mu, scheme, dbdt, out))
    })
}

/// Flux Jacobian `out` `[nlayers][nwave]` over the angle set (`mu`, `weights`,
/// `nmu`): ∂F/∂B (`dbdt` NULL) or ∂F/∂T (`dbdt` = ∂B/∂T).
///
/// # Safety
/// Pointers to arrays of the stated lengths (NULL is reported; `ideep`, `dbdt` may be NULL).
#[no_mangle]
pub unsafe extern "C" fn respect_flux_jacobian(
    tau: *const f64,
    bbody: *const f64,
    nlayers: usize,
    nwave: usize,
    ideep: *const i32,
    itop: usize,
    mu: *const f64,
    weights: *const f64,
    nmu: usize,
    scheme: i32,
    dbdt: *const f64,
    out: *mut f64,
) -> respect_status {
    guard(|| {
        let col = unsafe { column(tau, bbody, nlayers, nwave, ideep, itop) }?;
        let mu = unsafe { input(mu, nmu) }?;
        let weights = unsafe { input(weights, nmu) }?;
        let dbdt = unsafe { optional(dbdt, col.tau.len()) }?;
        let ins: [&[f64]; 5] = [col.tau, col.bbody, mu, weights, dbdt.unwrap_or(&[])];
        let out = unsafe { output(out, col.tau.len(), &ins) }?;
        let scheme = status(RtScheme::from_i32(scheme))?;
        status(crate::flux_jacobian(
            &col,
            Angles::Custom { mu, weights },
            scheme,
            dbdt,
            out,
        ))
    })
}
