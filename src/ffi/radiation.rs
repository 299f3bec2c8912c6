//! C shims of `radiation/` (Planck function).
use super::{at_least, checked_len, guard, input, output, respect_status, status};

/// Planck intensity per unit wavenumber (erg s⁻¹ cm⁻² sr⁻¹ cm) at `wn` (cm⁻¹)
/// and `temp` (K). NaN for temp ≤ 0, wn < 0 or NaN input.
#[no_mangle]
pub extern "C" fn respect_planck_wn(wn: f64, temp: f64) -> f64 {
    crate::planck_wn(wn, temp)
}

/// Fills `out[l][w] = B(wn[w], temp[l])`, row-major `[nlayers][nwave]`.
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
    guard(|| {
        let wn = unsafe { input(wn, nwave) }?;
        let temp = unsafe { input(temp, nlayers) }?;
        let n = checked_len(nlayers, nwave)?;
        let out = unsafe { output(out, n, &[wn, temp]) }?;
        at_least(nwave, 1)?;
        at_least(nlayers, 1)?;
        status(crate::planck_wn_2d(wn, temp, out))
    })
}
