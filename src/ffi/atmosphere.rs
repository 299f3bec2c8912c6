//! C shims of `atmosphere/` (temperature profiles and their Jacobians).
//!
//! Every `params` pointer must point to exactly 6 doubles (1 for the
//! isothermal profile): the fixed signatures carry no parameter count.
use super::{at_least, checked_len, guard, input, optional, output, respect_status, status};
use crate::{GUILLOT_NPARAMS, MADHU_NPARAMS};

/// Reads the 6 parameters at `params`.
unsafe fn params6(params: *const f64) -> super::FfiResult<[f64; 6]> {
    let s = unsafe { input(params, 6) }?;
    let mut a = [0.0; 6];
    a.copy_from_slice(s);
    Ok(a)
}

/// Guillot (2010) / Line et al. (2013) profile (see `respect::tp_guillot`):
/// `temp_out[i]` (K) at `pressure[i]` (bar, strictly increasing), `params` =
/// exactly 6 doubles `[log10 kappa', log10 gamma1, log10 gamma2, alpha, T_irr,
/// T_int]`, `gravity` = `nlayers` doubles in cm s^-2 or NULL for g = 1.
///
/// # Safety
/// `pressure`, `temp_out` (and `gravity` unless NULL) point to `nlayers`
/// doubles, `params` to 6 doubles; NULL required pointers are reported.
#[no_mangle]
pub unsafe extern "C" fn respect_tp_guillot(
    pressure: *const f64,
    nlayers: usize,
    params: *const f64,
    gravity: *const f64,
    temp_out: *mut f64,
) -> respect_status {
    guard(|| {
        let p = unsafe { input(pressure, nlayers) }?;
        let theta = unsafe { params6(params) }?;
        let g = unsafe { optional(gravity, nlayers) }?;
        let pin = unsafe { input(params, GUILLOT_NPARAMS) }?;
        let ins: [&[f64]; 3] = [p, pin, g.unwrap_or(&[])];
        let out = unsafe { output(temp_out, nlayers, &ins) }?;
        at_least(nlayers, 1)?;
        status(crate::tp_guillot(p, &theta, g, out))
    })
}

/// Analytic Jacobian of the Guillot profile (see
/// `respect::tp_guillot_jacobian`): `jac[i*6 + j] = dT_i/dparams_j`
/// (`[nlayers][6]`, row-major); `temp_out` receives the profile unless NULL.
/// Domain error for T_irr = T_int = 0 (T = 0 is not differentiable).
///
/// # Safety
/// As `respect_tp_guillot`; `jac` points to `6 * nlayers` doubles.
#[no_mangle]
pub unsafe extern "C" fn respect_tp_guillot_jacobian(
    pressure: *const f64,
    nlayers: usize,
    params: *const f64,
    gravity: *const f64,
    temp_out: *mut f64,
    jac: *mut f64,
) -> respect_status {
    guard(|| {
        let p = unsafe { input(pressure, nlayers) }?;
        let theta = unsafe { params6(params) }?;
        let pin = unsafe { input(params, GUILLOT_NPARAMS) }?;
        let g = unsafe { optional(gravity, nlayers) }?;
        let njac = checked_len(nlayers, GUILLOT_NPARAMS)?;
        let ins: [&[f64]; 3] = [p, pin, g.unwrap_or(&[])];
        let (t, j) = unsafe { profile_and_jacobian(temp_out, nlayers, jac, njac, &ins) }?;
        at_least(nlayers, 1)?;
        status(crate::tp_guillot_jacobian(p, &theta, g, t, j))
    })
}

/// Largest Gaussian kernel radius (layers) of the Madhu smoothing
/// (`respect::MAX_SMOOTH_RADIUS`).
pub const RESPECT_MAX_SMOOTH_RADIUS: usize = crate::MAX_SMOOTH_RADIUS;

/// Smoothing flag of `respect_tp_madhu`: the raw three-layer profile.
pub const RESPECT_MADHU_RAW: i32 = 0;
/// Smoothing flag of `respect_tp_madhu`: Pyrat Bay's Gaussian smoothing.
pub const RESPECT_MADHU_SMOOTH: i32 = 1;

fn smooth_flag(smooth: i32) -> super::FfiResult<bool> {
    match smooth {
        RESPECT_MADHU_RAW => Ok(false),
        RESPECT_MADHU_SMOOTH => Ok(true),
        _ => Err(respect_status::RESPECT_ERR_BAD_OPTION),
    }
}

/// The optional profile output (`temp_out`; NULL: none) and the Jacobian
/// output of a `*_jacobian` shim. Neither may overlap `inputs` (at most 3),
/// and the Jacobian may not overlap the profile.
///
/// # Safety
/// As [`output`] for `temp_out` (when not NULL) and `jac`.
unsafe fn profile_and_jacobian<'a>(
    temp_out: *mut f64,
    nlayers: usize,
    jac: *mut f64,
    njac: usize,
    inputs: &[&[f64]],
) -> super::FfiResult<(Option<&'a mut [f64]>, &'a mut [f64])> {
    let n = inputs.len().min(3);
    let mut ins: [&[f64]; 4] = [&[]; 4];
    ins[..n].copy_from_slice(&inputs[..n]);
    let t = if temp_out.is_null() {
        None
    } else {
        Some(unsafe { output(temp_out, nlayers, &ins[..n]) }?)
    };
    let mut m = n;
    if let Some(t) = &t {
        ins[n] = t;
        m += 1;
    }
    let j = unsafe { output(jac, njac, &ins[..m]) }?;
    Ok((t, j))
}

/// Madhusudhan & Seager (2009) profile (see `respect::tp_madhu`):
/// `temp_out[i]` (K) at `pressure[i]` (bar, strictly increasing), `params` =
/// exactly 6 doubles `[log10 p1, log10 p2, log10 p3 (bar), a1, a2, T0]`;
/// `smooth` = `RESPECT_MADHU_RAW` (0) or `RESPECT_MADHU_SMOOTH` (1, Pyrat
/// Bay's smoothing; needs nlayers >= 2), any other value is
/// `RESPECT_ERR_BAD_OPTION`. p1 > p3 is `RESPECT_ERR_DOMAIN`; a smoothing
/// kernel radius above `RESPECT_MAX_SMOOTH_RADIUS` (511 layers: sigma of
/// 127.875 layers or more, a first grid step of 0.00258 dex or less) is
/// `RESPECT_ERR_BAD_LENGTH`.
///
/// # Safety
/// `pressure` and `temp_out` point to `nlayers` doubles, `params` to 6.
#[no_mangle]
pub unsafe extern "C" fn respect_tp_madhu(
    pressure: *const f64,
    nlayers: usize,
    params: *const f64,
    smooth: i32,
    temp_out: *mut f64,
) -> respect_status {
    guard(|| {
        let p = unsafe { input(pressure, nlayers) }?;
        let theta = unsafe { params6(params) }?;
        let pin = unsafe { input(params, MADHU_NPARAMS) }?;
        let out = unsafe { output(temp_out, nlayers, &[p, pin]) }?;
        at_least(nlayers, 1)?;
        let sm = smooth_flag(smooth)?;
        status(crate::tp_madhu(p, &theta, sm, out))
    })
}

/// Analytic Jacobian of the Madhu profile (see `respect::tp_madhu_jacobian`):
/// `jac[i*6 + j] = dT_i/dparams_j` (`[nlayers][6]`, row-major; smoothed
/// column by column when `smooth`); `temp_out` receives the profile unless
/// NULL.
///
/// # Safety
/// As `respect_tp_madhu`; `jac` points to `6 * nlayers` doubles.
#[no_mangle]
pub unsafe extern "C" fn respect_tp_madhu_jacobian(
    pressure: *const f64,
    nlayers: usize,
    params: *const f64,
    smooth: i32,
    temp_out: *mut f64,
    jac: *mut f64,
) -> respect_status {
    guard(|| {
        let p = unsafe { input(pressure, nlayers) }?;
        let theta = unsafe { params6(params) }?;
        let pin = unsafe { input(params, MADHU_NPARAMS) }?;
        let njac = checked_len(nlayers, MADHU_NPARAMS)?;
        let (t, j) = unsafe { profile_and_jacobian(temp_out, nlayers, jac, njac, &[p, pin]) }?;
        at_least(nlayers, 1)?;
        let sm = smooth_flag(smooth)?;
        status(crate::tp_madhu_jacobian(p, &theta, sm, t, j))
    })
}

/// Isothermal profile: `temp_out[i] = params[0]` (K, > 0) for the `nlayers`
/// levels of `pressure` (bar, validated like the other profiles). `params`
/// points to exactly 1 double.
///
/// # Safety
/// `pressure` and `temp_out` point to `nlayers` doubles, `params` to 1.
#[no_mangle]
pub unsafe extern "C" fn respect_tp_isothermal(
    pressure: *const f64,
    nlayers: usize,
    params: *const f64,
    temp_out: *mut f64,
) -> respect_status {
    guard(|| {
        let p = unsafe { input(pressure, nlayers) }?;
        let pin = unsafe { input(params, 1) }?;
        let out = unsafe { output(temp_out, nlayers, &[p, pin]) }?;
        at_least(nlayers, 1)?;
        status(crate::tp_isothermal(p, pin[0], out))
    })
}

/// Jacobian of the isothermal profile: `jac[i] = 1` (`[nlayers][1]`);
/// `temp_out` receives the profile unless NULL.
///
/// # Safety
/// As `respect_tp_isothermal`; `jac` points to `nlayers` doubles.
#[no_mangle]
pub unsafe extern "C" fn respect_tp_isothermal_jacobian(
    pressure: *const f64,
    nlayers: usize,
    params: *const f64,
    temp_out: *mut f64,
    jac: *mut f64,
) -> respect_status {
    guard(|| {
        let p = unsafe { input(pressure, nlayers) }?;
        let pin = unsafe { input(params, 1) }?;
        let (t, j) = unsafe { profile_and_jacobian(temp_out, nlayers, jac, nlayers, &[p, pin]) }?;
        at_least(nlayers, 1)?;
        status(crate::tp_isothermal_jacobian(p, pin[0], t, j))
    })
}
