//! Angle sets for the hemispheric flux F = 2π ∫₀¹ I(μ) μ dμ ≈ Σ_j W_j I(μ_j).
//!
//! - Gauss–Legendre of order n on μ ∈ (0, 1): μ_j = (1 + x_j)/2 and
//!   W_j = π μ_j w_j, with (x_j, w_j) the Legendre nodes and weights on (−1, 1),
//!   found by Newton's method on the three-term recurrence (no allocation,
//!   orders 1..=[`MAX_GAUSS_ORDER`]). Exact for I polynomial in μ of degree ≤ 2n − 2.
//! - Pyrat Bay 2.x's default set (its `raygrid` 0, 20, 40, 60, 80 degrees):
//!   μ_j = cos θ_j, W_j = π (sin² b_{j+1} − sin² b_j) with b the midpoints
//!   between the angles, b_0 = 0 and b_5 = π/2 (the projected area of each ring).
//!
//! Both sets have Σ W_j = π (to rounding), so an isothermal column gives π B.
//! Accuracy (tests/emission): nodes and weights to 1e-15 against the closed
//! forms of orders 1–3 and Σ W μ^k identities up to order 64; the Pyrat Bay set
//! equals Pyrat Bay's to 1e-15.
use crate::error::{ensure_len, Error};
use crate::Result;
use core::f64::consts::PI;

/// Largest supported Gauss–Legendre order.
pub const MAX_GAUSS_ORDER: usize = 64;

/// Number of angles in Pyrat Bay's default set.
pub const PYRATBAY_NANGLES: usize = 5;

/// Gauss–Legendre nodes `mu` in (0, 1) (decreasing) and hemispheric-flux
/// weights `weights` (W_j = π μ_j w_j, so F = Σ W_j I(μ_j), erg s⁻¹ cm⁻² cm when I
/// is per steradian) of order `mu.len()`.
///
/// Errors: `BadLength` if `mu.len() ≠ weights.len()`; `Domain` for order 0 or
/// above [`MAX_GAUSS_ORDER`]. Outputs untouched on error.
///
/// ```
/// let (mut mu, mut w) = ([0.0; 1], [0.0; 1]);
/// respect::gauss_legendre_mu(&mut mu, &mut w).unwrap();
/// assert_eq!(mu[0], 0.5);
/// assert!((w[0] - std::f64::consts::PI).abs() < 1e-15);
/// ```
pub fn gauss_legendre_mu(mu: &mut [f64], weights: &mut [f64]) -> Result<()> {
    let n = mu.len();
    ensure_len(weights.len(), n)?;
    if n == 0 || n > MAX_GAUSS_ORDER {
        return Err(Error::Domain);
    }
    let nf = n as f64;
    for i in 0..n {
        // Newton from the Tricomi-like initial guess, x decreasing with i
        let mut x = libm::cos(PI * (i as f64 + 0.75) / (nf + 0.5));
        let mut dp = 1.0;
        for _ in 0..100 {
            let (p, d) = legendre(n, x);
            dp = d;
            let dx = p / d;
            x -= dx;
            if dx.abs() <= 1e-16 {
                let (_, d2) = legendre(n, x);
                dp = d2;
                break;
            }
        }
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        let m = 0.5 * (1.0 + x);
        mu[i] = m;
        weights[i] = PI * m * w;
    }
    Ok(())
}

/// P_n(x) and P_n'(x) by the recurrence.
fn legendre(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    for k in 2..=n {
        let kf = k as f64;
        let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
        p0 = p1;
        p1 = p2;
    }
    let d = n as f64 * (x * p1 - p0) / (x * x - 1.0);
    (p1, d)
}

/// Pyrat Bay 2.x's default emission angles (0, 20, 40, 60, 80 degrees) as
/// cosines `mu` and hemispheric-flux weights `weights` (sum π), so that
/// F = Σ W_j I(μ_j) reproduces Pyrat Bay's `spec.spectrum`.
///
/// ```
/// let (mu, w) = respect::pyratbay_angles();
/// assert_eq!(mu[0], 1.0);
/// assert!((w.iter().sum::<f64>() - std::f64::consts::PI).abs() < 1e-15);
/// ```
pub fn pyratbay_angles() -> ([f64; PYRATBAY_NANGLES], [f64; PYRATBAY_NANGLES]) {
    let deg = PI / 180.0;
    let theta = [0.0, 20.0 * deg, 40.0 * deg, 60.0 * deg, 80.0 * deg];
    let mut bounds = [0.0; PYRATBAY_NANGLES + 1];
    bounds[PYRATBAY_NANGLES] = 0.5 * PI;
    for j in 1..PYRATBAY_NANGLES {
        bounds[j] = 0.5 * (theta[j - 1] + theta[j]);
    }
    let mut mu = [0.0; PYRATBAY_NANGLES];
    let mut w = [0.0; PYRATBAY_NANGLES];
    for j in 0..PYRATBAY_NANGLES {
        mu[j] = libm::cos(theta[j]);
        let (s1, s0) = (libm::sin(bounds[j + 1]), libm::sin(bounds[j]));
        w[j] = PI * (s1 * s1 - s0 * s0);
    }
    (mu, w)
}
