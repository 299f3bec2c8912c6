//! Madhusudhan & Seager (2009) three-layer temperature profile with Pyrat
//! Bay 2.x's optional Gaussian smoothing (Cubillos et al. 2021, §4.1, Table 3).
//!
//! Source: Madhusudhan & Seager (2009, ApJ 707, 24) eqs. 1–2 (thermal
//! inversion allowed, the deep isothermal layer 3); Pyrat Bay 2.x
//! `tmodels.Madhu` for the parameterisation and smoothing.
//!
//! Method: θ = [log10 p1, log10 p2, log10 p3 (bar), a1, a2, T0];
//! L = log10 p, L0 = log10 p[0] (the top of the grid), c = log10 e:
//! - layer 1, L < L1:        T = T0 + ((L − L0)/(a1 c))²
//! - layer 2, L1 ≤ L < L3:   T = T2 + ((L − L2)/(a2 c))²
//! - layer 3, L ≥ L3:        T = T3
//!
//! with T1 = T0 + ((L1 − L0)/(a1 c))², T2 = T1 − ((L1 − L2)/(a2 c))²,
//! T3 = T2 + ((L3 − L2)/(a2 c))² (continuity at p1 and p3). Smoothing (when
//! requested): [`crate::gaussian_smooth`] in layer index with
//! σ = 0.33 / (L[1] − L[0]) layers (0.33 dex for a uniform log grid),
//! truncated at 4σ, nearest-edge, in place (no allocation; σ bounded by
//! [`crate::MAX_SMOOTH_RADIUS`]).
//!
//! Special cases: p1 > p3 is a domain error (Pyrat Bay silently returns a
//! profile of zeros: the layers would overlap and T3 would not be the
//! deep-layer temperature); a1, a2 ≤ 0 or T0 ≤ 0 are domain errors. The
//! profile itself is not checked: parameters inside the paper's prior can
//! give T ≤ 0 in layers 2–3 (T2 = T1 − ((L1 − L2)/(a2 c))² ≪ 0 for small a2;
//! ~6% of prior draws on 1e-8..100 bar), which Pyrat Bay also returns.
//!
//! Jacobian: analytic on the raw profile; the smoothed Jacobian is the raw
//! Jacobian smoothed column by column (smoothing is linear). T is continuous
//! but not differentiable in L1 and L3 where a grid level coincides with
//! p1 or p3 (layer membership changes; we give the derivative of the layer
//! the level belongs to: layer 2 at L = L1, layer 3 at L = L3).
//!
//! Accuracy: equal to Pyrat Bay 2.1.2 to ≤ 1e-12 relative (10,000 random
//! parameter sets over the paper's priors, 61 and 1000 layers, raw and
//! smoothed); Jacobian equal to central finite differences to 1e-6;
//! reproduces the published WASP-43b profiles to their printed precision.
use crate::error::{ensure_finite, ensure_len, Error};
use core::f64::consts::LOG10_E;

/// Number of parameters of the Madhusudhan & Seager profile.
pub const MADHU_NPARAMS: usize = 6;

/// The smoothing σ (in layers) of Pyrat Bay's Madhu profile on `pressure`:
/// `0.33 / (log10 p[1] − log10 p[0])`.
///
/// Errors: `BadLength` for fewer than 2 layers; `NonFinite`, `Domain`
/// (p ≤ 0), `NotMonotonic` as the profiles.
///
/// ```
/// let p: Vec<f64> = (0..61).map(|i| 10f64.powf(-8.0 + i as f64 / 6.0)).collect();
/// assert!((respect::madhu_smoothing_sigma(&p).unwrap() - 1.98).abs() < 1e-12);
/// ```
pub fn madhu_smoothing_sigma(pressure: &[f64]) -> crate::Result<f64> {
    super::check_pressure(pressure, 2)?;
    let (Some(&p0), Some(&p1)) = (pressure.first(), pressure.get(1)) else {
        return Err(Error::BadLength);
    };
    Ok(0.33 / (libm::log10(p1) - libm::log10(p0)))
}

struct Params {
    l0: f64,
    l1: f64,
    l2: f64,
    l3: f64,
    a1c: f64,
    a2c: f64,
    t0: f64,
    t2: f64,
    t3: f64,
    a1: f64,
    a2: f64,
}

/// Validates and returns the parameters and, when smoothing, (σ, radius).
fn check(
    pressure: &[f64],
    params: &[f64; MADHU_NPARAMS],
    smooth: bool,
) -> crate::Result<(Params, Option<(f64, usize)>)> {
    super::check_pressure(pressure, if smooth { 2 } else { 1 })?;
    ensure_finite(params)?;
    let [l1, l2, l3, a1, a2, t0] = *params;
    if l1 > l3 || a1 <= 0.0 || a2 <= 0.0 || t0 <= 0.0 {
        return Err(Error::Domain);
    }
    let sm = if smooth {
        let sigma = madhu_smoothing_sigma(pressure)?;
        Some((sigma, crate::smoothing_radius(sigma)?))
    } else {
        None
    };
    let l0 = pressure.first().map_or(0.0, |&p| libm::log10(p));
    let a1c = a1 * LOG10_E;
    let a2c = a2 * LOG10_E;
    let sq = |v: f64| v * v;
    let t1 = t0 + sq((l1 - l0) / a1c);
    let t2 = t1 - sq((l1 - l2) / a2c);
    let t3 = t2 + sq((l3 - l2) / a2c);
    Ok((
        Params {
            l0,
            l1,
            l2,
            l3,
            a1c,
            a2c,
            t0,
            t2,
            t3,
            a1,
            a2,
        },
        sm,
    ))
}

impl Params {
    #[inline(always)]
    fn temp(&self, l: f64) -> f64 {
        if l < self.l1 {
            let u = (l - self.l0) / self.a1c;
            self.t0 + u * u
        } else if l < self.l3 {
            let v = (l - self.l2) / self.a2c;
            self.t2 + v * v
        } else {
            self.t3
        }
    }

    /// ∂T/∂θ at log-pressure `l` into `row` (6 values).
    #[inline(always)]
    fn grad(&self, l: f64, row: &mut [f64]) {
        let u1 = (self.l1 - self.l0) / self.a1c;
        let w = (self.l1 - self.l2) / self.a2c;
        // Shared by layers 2 and 3: dT2/dθ.
        let dt2 = [
            2.0 * u1 / self.a1c - 2.0 * w / self.a2c,
            2.0 * w / self.a2c,
            0.0,
            -2.0 * u1 * u1 / self.a1,
            2.0 * w * w / self.a2,
            1.0,
        ];
        let g = if l < self.l1 {
            let u = (l - self.l0) / self.a1c;
            [0.0, 0.0, 0.0, -2.0 * u * u / self.a1, 0.0, 1.0]
        } else {
            // v: (l - L2) in layer 2, (L3 - L2) in layer 3
            let (v, d3) = if l < self.l3 {
                ((l - self.l2) / self.a2c, 0.0)
            } else {
                let z = (self.l3 - self.l2) / self.a2c;
                (z, 2.0 * z / self.a2c)
            };
            [
                dt2[0],
                dt2[1] - 2.0 * v / self.a2c,
                d3,
                dt2[3],
                dt2[4] - 2.0 * v * v / self.a2,
                1.0,
            ]
        };
        for (r, x) in row.iter_mut().zip(g) {
            *r = x;
        }
    }
}

/// Madhusudhan & Seager (2009) temperature profile (K) on `pressure` (bar,
/// strictly increasing, layer 0 at the top), with `params = [log10 p1,
/// log10 p2, log10 p3 (bar), a1, a2, T0 (K)]`, L = log10 p, `L0 = log10 p[0]`,
/// c = log10 e:
///
/// `T = T0 + ((L − L0)/(a1 c))²` for L < L1, `T2 + ((L − L2)/(a2 c))²` for
/// L1 ≤ L < L3, `T3` for L ≥ L3, with T2, T3 from continuity; then, when
/// `smooth`, the Gaussian smoothing of Pyrat Bay 2.x (`σ = 0.33/(L[1] − L[0])`
/// layers, truncated at 4σ, nearest edge; see [`crate::gaussian_smooth`]).
/// `smooth = true` equals Pyrat Bay 2.x `tmodels.Madhu(pressure)(params)`.
///
/// Errors: `BadLength` for an empty grid (fewer than 2 layers when
/// smoothing), `temp.len() != pressure.len()`, or a smoothing radius above
/// [`crate::MAX_SMOOTH_RADIUS`]; `NonFinite` for NaN/inf; `Domain` for
/// p ≤ 0, p1 > p3, a1 ≤ 0, a2 ≤ 0, T0 ≤ 0; `NotMonotonic` for a grid that
/// is not strictly increasing. `temp` is untouched on error.
///
/// ```
/// let p: Vec<f64> = (0..61).map(|i| 10f64.powf(-8.0 + i as f64 / 6.0)).collect();
/// let mut t = vec![0.0; 61];
/// let theta = [-3.0, -4.0, 0.5, 1.0, 0.5, 1000.0];
/// respect::tp_madhu(&p, &theta, false, &mut t).unwrap();
/// assert_eq!(t[0], 1000.0);
/// assert_eq!(t[60], t[59]); // isothermal below p3
/// ```
pub fn tp_madhu(
    pressure: &[f64],
    params: &[f64; MADHU_NPARAMS],
    smooth: bool,
    temp: &mut [f64],
) -> crate::Result<()> {
    let (q, sm) = check(pressure, params, smooth)?;
    ensure_len(temp.len(), pressure.len())?;
    for (t, &p) in temp.iter_mut().zip(pressure) {
        *t = q.temp(libm::log10(p));
    }
    if let Some((sigma, r)) = sm {
        crate::atmosphere::smoothing::smooth_columns(temp, pressure.len(), 1, sigma, r);
    }
    Ok(())
}

/// Analytic Jacobian of [`tp_madhu`]: `jac[i * 6 + j] = ∂T_i/∂θ_j`
/// (`[nlayers][6]`, row-major; K per dex for log p1, log p2, log p3, K per
/// unit a1, a2; dimensionless for T0); `temp`, when given, receives the
/// profile (the same values as [`tp_madhu`]). When `smooth`, every column is
/// smoothed like the profile (the Jacobian of the smoothed profile).
///
/// Raw: layer 1: `∂T/∂a1 = −2u²/a1` (u = (L − L0)/(a1 c)), `∂T/∂T0 = 1`;
/// layers 2–3 (v = (L − L2)/(a2 c) in layer 2, (L3 − L2)/(a2 c) in layer 3,
/// u1 = (L1 − L0)/(a1 c), w = (L1 − L2)/(a2 c)):
/// `∂T/∂L1 = 2u1/(a1 c) − 2w/(a2 c)`, `∂T/∂L2 = 2(w − v)/(a2 c)`,
/// `∂T/∂L3 = 2v/(a2 c)` in layer 3 (0 in layer 2), `∂T/∂a1 = −2u1²/a1`,
/// `∂T/∂a2 = 2(w² − v²)/a2`, `∂T/∂T0 = 1`. Not differentiable in L1 (L3)
/// when a grid level equals p1 (p3): the derivative of the level's layer is
/// given (layer 2 at L = L1, layer 3 at L = L3).
///
/// Errors as [`tp_madhu`]; also `BadLength` for `jac.len() != 6 nlayers`.
///
/// ```
/// let p = [1e-6, 1e-4, 1e-2, 1.0];
/// let mut jac = [0.0; 24];
/// respect::tp_madhu_jacobian(&p, &[-3.0, -4.0, -1.0, 1.0, 0.5, 1000.0], false, None, &mut jac).unwrap();
/// assert_eq!(jac[5], 1.0); // ∂T/∂T0
/// ```
pub fn tp_madhu_jacobian(
    pressure: &[f64],
    params: &[f64; MADHU_NPARAMS],
    smooth: bool,
    mut temp: Option<&mut [f64]>,
    jac: &mut [f64],
) -> crate::Result<()> {
    let (q, sm) = check(pressure, params, smooth)?;
    let n = pressure.len();
    ensure_len(
        jac.len(),
        n.checked_mul(MADHU_NPARAMS).ok_or(Error::BadLength)?,
    )?;
    if let Some(t) = &temp {
        ensure_len(t.len(), n)?;
    }
    for (i, (row, &p)) in jac
        .chunks_exact_mut(MADHU_NPARAMS)
        .zip(pressure)
        .enumerate()
    {
        let l = libm::log10(p);
        q.grad(l, row);
        if let Some(o) = temp.as_deref_mut().and_then(|t| t.get_mut(i)) {
            *o = q.temp(l);
        }
    }
    if let Some((sigma, r)) = sm {
        crate::atmosphere::smoothing::smooth_columns(jac, n, MADHU_NPARAMS, sigma, r);
        if let Some(t) = temp {
            crate::atmosphere::smoothing::smooth_columns(t, n, 1, sigma, r);
        }
    }
    Ok(())
}
