//! Hemispheric (surface) flux of a column, F = 2π ∫₀¹ I(μ) μ dμ (paper §4.1).
//!
//! - [`flux`]: Σ_j W_j I(μ_j) over an angle set ([`Angles`]): any (μ, W), Gauss–
//!   Legendre of a chosen order, or Pyrat Bay's default set; the intensities by
//!   either scheme, accumulated per wavenumber block (no scratch).
//! - [`flux_e3`]: angle-free and exact for a source linear in τ within each
//!   layer: F = 2π \[B(τ_b) E3(τ_b) + ∫ B(τ) E2(τ) dτ\]. With ∫E2 = −E3 and
//!   ∫τE2 = −τE3 − E4, layer k (h = τ\[k+1\] − τ\[k\]) gives
//!   B\[k\] (E3_k − E3_{k+1} − H_k) + B\[k+1\] H_k, H_k = (E4_k − E4_{k+1})/h − E3_{k+1}
//!   = (1/h) ∫₀^h u E2(τ\[k\] + u) du; for h < 0.05 H_k is taken from that integral
//!   by 8-point Gauss–Legendre (the difference form cancels), h = 0 gives 0.
//!
//! Accuracy (tests/emission): isothermal columns give π B to 1e-13 by every
//! angle set and by E3; Gauss–Legendre LINEAR fluxes converge to the E3 flux.
use super::plane_parallel::{block_intensities, check_mu, Column, RtScheme, BLK};
use super::quadrature::{gauss_legendre_mu, pyratbay_angles, MAX_GAUSS_ORDER, PYRATBAY_NANGLES};
use crate::error::{ensure_finite, ensure_len, Error};
use crate::Result;
use core::f64::consts::PI;

/// The angles of a hemispheric flux.
#[derive(Debug, Clone, Copy)]
pub enum Angles<'a> {
    /// Cosines μ_j in (0, 1] with flux weights W_j (F = Σ W_j I(μ_j); they should sum to π).
    Custom {
        /// Cosines of the ray angles.
        mu: &'a [f64],
        /// Hemispheric-flux weights (finite).
        weights: &'a [f64],
    },
    /// Gauss–Legendre in μ of this order (1..=[`MAX_GAUSS_ORDER`]), see [`gauss_legendre_mu`].
    GaussLegendre(usize),
    /// Pyrat Bay 2.x's default set (0, 20, 40, 60, 80 degrees), see [`pyratbay_angles`].
    PyratBay,
}

/// Resolves an angle set into stack arrays; returns the count.
pub(crate) fn resolve(
    angles: &Angles,
    mu: &mut [f64; MAX_GAUSS_ORDER],
    w: &mut [f64; MAX_GAUSS_ORDER],
) -> Result<usize> {
    match *angles {
        Angles::Custom { mu: m, weights } => {
            ensure_len(weights.len(), m.len())?;
            check_mu(m)?;
            ensure_finite(weights)?;
            if m.len() > MAX_GAUSS_ORDER {
                // long custom sets are handled by the caller in chunks
                return Ok(m.len());
            }
            mu[..m.len()].copy_from_slice(m);
            w[..m.len()].copy_from_slice(weights);
            Ok(m.len())
        }
        Angles::GaussLegendre(n) => {
            if n == 0 || n > MAX_GAUSS_ORDER {
                return Err(Error::Domain);
            }
            gauss_legendre_mu(&mut mu[..n], &mut w[..n])?;
            Ok(n)
        }
        Angles::PyratBay => {
            let (m, ww) = pyratbay_angles();
            mu[..PYRATBAY_NANGLES].copy_from_slice(&m);
            w[..PYRATBAY_NANGLES].copy_from_slice(&ww);
            Ok(PYRATBAY_NANGLES)
        }
    }
}

/// The (μ, W) pairs of an angle set, whatever its length.
pub(crate) fn angle_at<'b>(
    angles: &'b Angles,
    mu: &'b [f64; MAX_GAUSS_ORDER],
    w: &'b [f64; MAX_GAUSS_ORDER],
    n: usize,
) -> (&'b [f64], &'b [f64]) {
    match *angles {
        Angles::Custom { mu: m, weights } => (m, weights),
        _ => (&mu[..n], &w[..n]),
    }
}

/// Hemispheric flux F = Σ_j W_j I(μ_j) (erg s⁻¹ cm⁻² cm when B is per
/// steradian) of the column `col` over the angle set `angles`, intensities by
/// `scheme`, written to `out` (`nwave`).
///
/// Errors: as [`crate::intensity`]; `Domain` for a Gauss–Legendre order of 0 or
/// above [`MAX_GAUSS_ORDER`]; `BadLength` for custom μ and W of different
/// lengths; `NonFinite` for non-finite custom weights. `out` untouched on error.
///
/// ```
/// use respect::{flux, Angles, Column, RtScheme};
/// let (tau, b) = ([0.0, 2.0, 30.0], [3.0, 3.0, 3.0]);
/// let mut f = [0.0];
/// flux(&Column::new(&tau, &b, 1), Angles::GaussLegendre(4), RtScheme::Linear, &mut f).unwrap();
/// assert!((f[0] / (std::f64::consts::PI * 3.0) - 1.0).abs() < 1e-13);
/// ```
pub fn flux(col: &Column, angles: Angles, scheme: RtScheme, out: &mut [f64]) -> Result<()> {
    let nl = col.validate()?;
    let (mut mb, mut wb) = ([0.0; MAX_GAUSS_ORDER], [0.0; MAX_GAUSS_ORDER]);
    let n = resolve(&angles, &mut mb, &mut wb)?;
    ensure_len(out.len(), col.nwave)?;
    let (mu, w) = angle_at(&angles, &mb, &wb, n);
    let nw = col.nwave;
    let mut w0 = 0;
    while w0 < nw {
        let m = BLK.min(nw - w0);
        let o = &mut out[w0..w0 + m];
        for v in o.iter_mut() {
            *v = 0.0;
        }
        block_intensities(col, nl, mu, scheme, w0, m, |j, r| {
            let wj = w[j];
            for (v, &r) in o.iter_mut().zip(r) {
                *v += wj * r;
            }
        });
        w0 += m;
    }
    Ok(())
}

/// 8-point Gauss–Legendre nodes and weights on (0, 1).
const GL8_X: [f64; 8] = [
    0.019_855_071_751_231_912,
    0.101_666_761_293_186_64,
    0.237_233_795_041_835_5,
    0.408_282_678_752_175_1,
    0.591_717_321_247_824_8,
    0.762_766_204_958_164_5,
    0.898_333_238_706_813_4,
    0.980_144_928_248_768_1,
];
const GL8_W: [f64; 8] = [
    0.050_614_268_145_188_53,
    0.111_190_517_226_687_21,
    0.156_853_322_938_943_44,
    0.181_341_891_689_180_83,
    0.181_341_891_689_180_83,
    0.156_853_322_938_943_44,
    0.111_190_517_226_687_21,
    0.050_614_268_145_188_53,
];

/// H = (1/h) ∫₀^h u E2(τ + u) du.
fn h_thin(tau: f64, h: f64) -> f64 {
    let mut s = 0.0;
    for (x, w) in GL8_X.iter().zip(GL8_W) {
        let u = x * h;
        s += w * u * crate::expn(2, tau + u);
    }
    s
}

/// Angle-free hemispheric flux, exact for a source linear in τ within each
/// layer: F = 2π [B(τ_b) E3(τ_b) + ∫_{τ\[itop\]}^{τ_b} B(τ) E2(τ) dτ], written to
/// `out` (`nwave`), same units as [`flux`]. The limit of [`flux`] with
/// [`RtScheme::Linear`] as the Gauss–Legendre order grows.
///
/// Errors and untouched output as [`crate::intensity`] (no angles).
///
/// ```
/// use respect::{flux_e3, Column};
/// let (tau, b) = ([0.0, 2.0, 30.0], [3.0, 3.0, 3.0]);
/// let mut f = [0.0];
/// flux_e3(&Column::new(&tau, &b, 1), &mut f).unwrap();
/// assert!((f[0] / (std::f64::consts::PI * 3.0) - 1.0).abs() < 1e-13);
/// ```
pub fn flux_e3(col: &Column, out: &mut [f64]) -> Result<()> {
    col.validate()?;
    ensure_len(out.len(), col.nwave)?;
    let nw = col.nwave;
    for (w, o) in out.iter_mut().enumerate() {
        let l = col.last(w);
        let t = |k: usize| col.tau[k * nw + w];
        let b = |k: usize| col.bbody[k * nw + w];
        let mut e3a = crate::expn(3, t(col.itop));
        let mut e4a = crate::expn(4, t(col.itop));
        let mut s = 0.0;
        for k in col.itop..l {
            let (ta, tb) = (t(k), t(k + 1));
            let h = tb - ta;
            let e3b = crate::expn(3, tb);
            let e4b = crate::expn(4, tb);
            let hh = if h == 0.0 {
                0.0
            } else if h < 0.05 {
                h_thin(ta, h)
            } else {
                (e4a - e4b) / h - e3b
            };
            s += b(k) * (e3a - e3b - hh) + b(k + 1) * hh;
            e3a = e3b;
            e4a = e4b;
        }
        *o = 2.0 * PI * (s + b(l) * e3a);
    }
    Ok(())
}
