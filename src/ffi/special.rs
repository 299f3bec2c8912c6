//! C shims of `special/` (exponential integrals).
use super::{guard, input, output, respect_status};

/// Exponential integral E_n(x) (see `respect::expn`). NaN for n < 0, x < 0 or NaN x.
#[no_mangle]
pub extern "C" fn respect_expn(n: i32, x: f64) -> f64 {
    crate::expn(n, x)
}

/// Fills `out[i] = E_n(x[i])` for `i < len`.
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
