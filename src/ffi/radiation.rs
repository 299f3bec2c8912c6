//! C shims of `radiation/` (Planck functions).
use super::{at_least, checked_len, guard, input, output, respect_status, status};

/// Planck intensity per unit wavenumber, B = 2hc² wn³ / (exp(hc wn / kT) − 1),
/// in erg s⁻¹ cm⁻² sr⁻¹ cm, at `wn` (cm⁻¹) and `temp` (K); CODATA 2018.
/// NaN for temp ≤ 0, wn < 0 or NaN input; 0 for wn = 0.
#[no_mangle]
pub extern "C" fn respect_planck_wn(wn: f64, temp: f64) -> f64 {
    crate::planck_wn(wn, temp)
}

/// Temperature derivative dB/dT of the Planck intensity per unit wavenumber,
/// in erg s⁻¹ cm⁻² sr⁻¹ cm K⁻¹, at `wn` (cm⁻¹) and `temp` (K).
/// NaN for temp ≤ 0, wn < 0 or NaN input.
#[no_mangle]
pub extern "C" fn respect_planck_wn_dt(wn: f64, temp: f64) -> f64 {
    crate::planck_wn_dt(wn, temp)
}

/// Planck intensity per unit wavelength, B_λ = 2hc² λ⁻⁵ / (exp(hc / λkT) − 1),
/// in erg s⁻¹ cm⁻² sr⁻¹ µm⁻¹ (per micron), at `wl_um` (micron) and `temp` (K).
/// NaN for temp ≤ 0, wl_um ≤ 0 or NaN input.
#[no_mangle]
pub extern "C" fn respect_planck_wl(wl_um: f64, temp: f64) -> f64 {
    crate::planck_wl(wl_um, temp)
}

type Grid2d = fn(&[f64], &[f64], &mut [f64]) -> crate::Result<()>;

/// The shared body of the 2-D shims.
unsafe fn grid_2d(
    f: Grid2d,
    x: *const f64,
    nwave: usize,
    temp: *const f64,
    nlayers: usize,
    out: *mut f64,
) -> respect_status {
    guard(|| {
        let x = unsafe { input(x, nwave) }?;
        let temp = unsafe { input(temp, nlayers) }?;
        let n = checked_len(nlayers, nwave)?;
        let out = unsafe { output(out, n, &[x, temp]) }?;
        at_least(nwave, 1)?;
        at_least(nlayers, 1)?;
        status(f(x, temp, out))
    })
}

/// Fills `out[l][w] = B(wn[w], temp[l])` (erg s⁻¹ cm⁻² sr⁻¹ cm), row-major
/// `[nlayers][nwave]`. NULL → NULL_POINTER, zero length → BAD_LENGTH,
/// NaN/inf → NON_FINITE, wn < 0 or temp ≤ 0 → DOMAIN; `out` untouched on error.
///
/// # Safety
/// `wn` must point to `nwave` doubles, `temp` to `nlayers`, `out` to
/// `nlayers * nwave` (NULL is reported).
#[no_mangle]
pub unsafe extern "C" fn respect_planck_wn_2d(
    wn: *const f64,
    nwave: usize,
    temp: *const f64,
    nlayers: usize,
    out: *mut f64,
) -> respect_status {
    unsafe { grid_2d(crate::planck_wn_2d, wn, nwave, temp, nlayers, out) }
}

/// Fills `out[l][w] = dB/dT(wn[w], temp[l])` (erg s⁻¹ cm⁻² sr⁻¹ cm K⁻¹),
/// row-major `[nlayers][nwave]`; statuses as `respect_planck_wn_2d`.
///
/// # Safety
/// As `respect_planck_wn_2d`.
#[no_mangle]
pub unsafe extern "C" fn respect_planck_wn_dt_2d(
    wn: *const f64,
    nwave: usize,
    temp: *const f64,
    nlayers: usize,
    out: *mut f64,
) -> respect_status {
    unsafe { grid_2d(crate::planck_wn_dt_2d, wn, nwave, temp, nlayers, out) }
}

/// Fills `out[l][w] = B_λ(wl_um[w], temp[l])` (erg s⁻¹ cm⁻² sr⁻¹ µm⁻¹,
/// wavelength in micron), row-major `[nlayers][nwave]`; statuses as
/// `respect_planck_wn_2d`, with wl ≤ 0 → DOMAIN.
///
/// # Safety
/// `wl_um` must point to `nwave` doubles, `temp` to `nlayers`, `out` to
/// `nlayers * nwave` (NULL is reported).
#[no_mangle]
pub unsafe extern "C" fn respect_planck_wl_2d(
    wl_um: *const f64,
    nwave: usize,
    temp: *const f64,
    nlayers: usize,
    out: *mut f64,
) -> respect_status {
    unsafe { grid_2d(crate::planck_wl_2d, wl_um, nwave, temp, nlayers, out) }
}
