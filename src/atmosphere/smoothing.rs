//! Gaussian smoothing in layer index with nearest-edge extension, in place
//! and without allocation: exactly `scipy.ndimage.gaussian_filter1d(x, sigma,
//! mode='nearest', truncate=4.0)`, which Pyrat Bay 2.x applies to the
//! Madhusudhan & Seager profile.
//!
//! Method: weights `w_k = exp(−k²/(2σ²)) / Σ_j exp(−j²/(2σ²))` for
//! `|k| ≤ r = ⌊4σ + 0.5⌋` (scipy's radius), `y_i = w_0 x_i + Σ_{k=1}^{r}
//! w_k (x_{i−k} + x_{i+k})` summed from k = r down to 1, indices clamped to
//! `[0, n−1]` (scipy's `NI_Correlate1D` order for symmetric kernels).
//! In place: the `r` already overwritten inputs are kept in a ring buffer
//! on the stack, so the kernel radius is
//! bounded by [`MAX_SMOOTH_RADIUS`]; beyond it the call returns
//! `Error::BadLength` (the grid is too fine for the bounded buffer).
//!
//! Accuracy: equal to scipy up to the summation order of the normalisation
//! (a few ulp); tested against Pyrat Bay to ≤ 1e-12 relative.
use crate::error::Error;

/// Largest Gaussian kernel radius (in samples) the in-place smoothing
/// supports: σ < 127.875 samples, i.e. for Pyrat Bay's Madhu smoothing a
/// first grid step > 0.00258 dex (e.g. 10 decades in up to ~3,870 layers).
/// The stack cost is `2 × 8 × (MAX_SMOOTH_RADIUS + 1)` bytes (8 KiB), plus
/// 3 KiB for the 6-column Jacobian path.
pub const MAX_SMOOTH_RADIUS: usize = 511;
const RING: usize = MAX_SMOOTH_RADIUS + 1; // power of two

/// The truncation radius of a Gaussian of standard deviation `sigma`
/// samples: `⌊4σ + 0.5⌋` (scipy's `truncate=4.0`).
///
/// Errors: `NonFinite` for NaN/inf σ, `Domain` for σ ≤ 0, `BadLength` when
/// the radius exceeds [`MAX_SMOOTH_RADIUS`].
///
/// ```
/// assert_eq!(respect::smoothing_radius(1.98).unwrap(), 8);
/// ```
pub fn smoothing_radius(sigma: f64) -> crate::Result<usize> {
    if !sigma.is_finite() {
        return Err(Error::NonFinite);
    }
    if sigma <= 0.0 {
        return Err(Error::Domain);
    }
    let r = 4.0 * sigma + 0.5;
    if r >= (MAX_SMOOTH_RADIUS + 1) as f64 {
        return Err(Error::BadLength);
    }
    Ok(r as usize)
}

/// The normalised half kernel `w[0..=r]` of σ (`w` of length ≥ r + 1).
fn weights(sigma: f64, r: usize, w: &mut [f64; RING]) {
    let c = -0.5 / (sigma * sigma);
    let mut sum = 0.0;
    for (k, wk) in w.iter_mut().enumerate().take(r + 1) {
        let kf = (k * k) as f64;
        *wk = libm::exp(c * kf);
        sum += if k == 0 { *wk } else { 2.0 * *wk };
    }
    for wk in w.iter_mut().take(r + 1) {
        *wk /= sum;
    }
}

/// Smooths samples `data[offset + i * stride]`, `i < n`, in place.
/// `data.len() ≥ offset + (n − 1) * stride + 1` is the caller's invariant.
fn smooth_strided(data: &mut [f64], n: usize, stride: usize, offset: usize, w: &[f64], r: usize) {
    let mut ring = [0.0f64; RING];
    let mask = RING - 1;
    let at = |i: usize| offset + i * stride;
    let first = data.get(at(0)).copied().unwrap_or(0.0);
    let last = data.get(at(n - 1)).copied().unwrap_or(0.0);
    for i in 0..n {
        let xi = data.get(at(i)).copied().unwrap_or(0.0);
        ring[i & mask] = xi;
        let mut acc = xi * w[0];
        // scipy's order: outermost pair first, k = r, r-1, ..., 1.
        for k in (1..=r).rev() {
            let wk = w.get(k).copied().unwrap_or(0.0);
            let lo = if k > i { first } else { ring[(i - k) & mask] };
            let hi = if i + k >= n {
                last
            } else {
                data.get(at(i + k)).copied().unwrap_or(0.0)
            };
            acc += (hi + lo) * wk;
        }
        if let Some(d) = data.get_mut(at(i)) {
            *d = acc;
        }
    }
}

/// Gaussian-smooths `values` in place, as `scipy.ndimage.gaussian_filter1d(
/// values, sigma, mode='nearest', truncate=4.0)`: `y_i = Σ_{|k|≤r} w_k
/// x_{clamp(i+k)}`, `w_k ∝ exp(−k²/(2σ²))`, `Σ w_k = 1`, `r = ⌊4σ + 0.5⌋`,
/// σ in samples. No allocation (bounded stack buffer, see
/// [`MAX_SMOOTH_RADIUS`]).
///
/// Errors: `BadLength` for an empty slice or a radius above
/// [`MAX_SMOOTH_RADIUS`], `NonFinite` for NaN/inf σ or values, `Domain` for
/// σ ≤ 0. `values` is untouched on error.
///
/// ```
/// let mut x = [0.0; 11];
/// x[5] = 1.0;
/// respect::gaussian_smooth(&mut x, 1.0).unwrap(); // radius 4
/// assert!((x.iter().sum::<f64>() - 1.0).abs() < 1e-15);
/// assert!(x[5] > x[4] && x[4] > x[3] && x[0] == 0.0);
/// ```
pub fn gaussian_smooth(values: &mut [f64], sigma: f64) -> crate::Result<()> {
    if values.is_empty() {
        return Err(Error::BadLength);
    }
    let r = smoothing_radius(sigma)?;
    crate::error::ensure_finite(values)?;
    let n = values.len();
    smooth_columns(values, n, 1, sigma, r);
    Ok(())
}

/// Ring capacity (rows) of the all-columns-at-once path of [`smooth_rows`].
const ROW_RING: usize = 64;

/// Smooths the 6 columns of the row-major `[n][6]` array `data` together
/// (independent accumulators per row: 6 dependency chains instead of one).
/// Needs `r < ROW_RING`; the same arithmetic, per column, as `smooth_strided`.
fn smooth_rows6(data: &mut [f64], n: usize, w: &[f64], r: usize) {
    const C: usize = 6;
    let mut ring = [[0.0f64; C]; ROW_RING];
    let mask = ROW_RING - 1;
    let row = |d: &[f64], i: usize| -> [f64; C] {
        let mut x = [0.0; C];
        if let Some(s) = d.get(i * C..i * C + C) {
            x.copy_from_slice(s);
        }
        x
    };
    let first = row(data, 0);
    let last = row(data, n - 1);
    for i in 0..n {
        let xi = row(data, i);
        ring[i & mask] = xi;
        let w0 = w.first().copied().unwrap_or(0.0);
        let mut acc = xi.map(|x| x * w0);
        for k in (1..=r).rev() {
            let wk = w.get(k).copied().unwrap_or(0.0);
            let lo = if k > i { first } else { ring[(i - k) & mask] };
            let hi = if i + k >= n { last } else { row(data, i + k) };
            for c in 0..C {
                acc[c] += (lo[c] + hi[c]) * wk;
            }
        }
        if let Some(d) = data.get_mut(i * C..i * C + C) {
            d.copy_from_slice(&acc);
        }
    }
}

/// Smooths each of the `stride` columns of the row-major `[n][stride]`
/// array `data` (validated by the caller; `r = smoothing_radius(sigma)`).
pub(crate) fn smooth_columns(data: &mut [f64], n: usize, stride: usize, sigma: f64, r: usize) {
    let mut w = [0.0f64; RING];
    weights(sigma, r, &mut w);
    if stride == 6 && r < ROW_RING {
        smooth_rows6(data, n, &w, r);
        return;
    }
    for col in 0..stride {
        smooth_strided(data, n, stride, col, &w, r);
    }
}
