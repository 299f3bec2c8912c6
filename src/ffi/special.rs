//! C shims of `special/` (exponential integrals).
use super::{guard, input, output, respect_status};

/// Exponential integral E_n(x) = ∫₁^∞ e^(−xt) t^(−n) dt (see `respect::expn`):
/// at most 4 ulp for n = 1, 2, 3. E_0 = e^(−x)/x; E_n(0) = 1/(n−1) for n ≥ 2,
/// +inf for n ≤ 1; NaN for n < 0, x < 0 or NaN x.
#[no_mangle]
pub extern "C" fn respect_expn(n: i32, x: f64) -> f64 {
    crate::expn(n, x)
}

/// Fills `out[i] = E_n(x[i])` for `i < len` (the bits of `respect_expn`;
/// x = 0 gives E_n(0), +inf gives 0). NULL → NULL_POINTER, len = 0 →
/// BAD_LENGTH, overlap → OVERLAP, a NaN x → NON_FINITE, n < 0 or an x < 0
/// (−inf included) → DOMAIN; `out` untouched on error.
///
/// # Safety
/// `x` and `out` must point to `len` doubles each (NULL is reported).
#[no_mangle]
pub unsafe extern "C" fn respect_expn_array(
    n: i32,
    x: *const f64,
    len: usize,
    out: *mut f64,
) -> respect_status {
    guard(|| {
        let xs = unsafe { input(x, len) }?;
        let out = unsafe { output(out, len, &[xs]) }?;
        super::at_least(len, 1)?;
        super::status(crate::expn_array(n, xs, out))
    })
}
