//! Physical maps: the exact minimum over longitude of a longitudinal map, and
//! whether the map goes negative (the most common complaint about
//! phase-curve maps; Cubillos et al. 2021 §2.2 did not enforce positivity).
//!
//! Method: J(φ) = a0 + Σ a_k cos kφ + b_k sin kφ has its minimum at a root of
//! J′. On each of 16 base intervals, a certified subdivision: an interval with
//! |J′| > M2·h/2 at both ends holds no root of J′ (M2 = Σ k² √(a_k² + b_k²)
//! bounds |J″|); one with |J″| > M3·h/2 at both ends has J′ monotone, hence
//! at most one root, found (if J′ goes from − to +) by safeguarded Newton on
//! J′ to 1e-13 rad; other intervals are split, down to 1e-9 rad, where the
//! endpoints bound J to O(M3 h³). No grid search; no allocation.
//!
//! Special cases: odd k ≥ 3 must be 0 (`Nullspace`); order ≤ 4; harmonics
//! near f64::MAX are scaled down by 2^-16 and tiny ones (Σ r_k < 2^-800,
//! subnormal derivatives) up by 2^600 for the search (exact). Tested:
//! the minimum agrees with a refined dense grid search to 1e-12
//! (tests/fourier/physical.rs).

use super::map::{map_coefficients, n_coef, MAX_COEF, MAX_ORDER};
use crate::error::Error;
use crate::Result;
use core::f64::consts::PI;

/// Below this Σ√(a_k² + b_k²) (2^-800) the harmonics are rescaled before the
/// search (see `Trig::minimum`); 2^-800 · 2^-30 (h ≥ 1e-9) is still normal.
const TINY: f64 = 1.499696813895631e-241;

/// Map coefficients `[a0, a1, b1, …]` and their derivatives' evaluation.
pub(crate) struct Trig {
    m: [f64; MAX_COEF],
    order: usize,
}

impl Trig {
    /// `mapcoef` holds the n_coef(order) map coefficients (order ≤ MAX_ORDER).
    pub(crate) fn new(mapcoef: &[f64], order: usize) -> Self {
        let mut m = [0.0; MAX_COEF];
        for (d, s) in m.iter_mut().zip(mapcoef.iter().take(n_coef(order))) {
            *d = *s;
        }
        Trig {
            m,
            order: order.min(MAX_ORDER),
        }
    }
    /// (k, a_k, b_k) for k = 1..=order (no index can fail: m has MAX_COEF
    /// elements and order ≤ MAX_ORDER).
    fn harmonics(&self) -> impl Iterator<Item = (f64, f64, f64)> + '_ {
        self.m[1..]
            .chunks_exact(2)
            .take(self.order)
            .enumerate()
            .map(|(i, ab)| ((i + 1) as f64, ab[0], ab[1]))
    }
    /// (J, J′, J″) at φ.
    fn eval(&self, phi: f64) -> (f64, f64, f64) {
        let (s1, c1) = libm::sincos(phi);
        let (mut s, mut c) = (0.0, 1.0);
        let (mut j0, mut j1, mut j2) = (self.m[0], 0.0, 0.0);
        for (kf, a, b) in self.harmonics() {
            let (sk, ck) = (s * c1 + c * s1, c * c1 - s * s1);
            j0 += a * ck + b * sk;
            j1 += kf * (b * ck - a * sk);
            j2 -= kf * kf * (a * ck + b * sk);
            s = sk;
            c = ck;
        }
        (j0, j1, j2)
    }
    fn bounds(&self) -> (f64, f64, f64) {
        let (mut m1, mut m2, mut m3) = (0.0, 0.0, 0.0);
        for (kf, a, b) in self.harmonics() {
            let r = libm::hypot(a, b);
            m1 += r;
            m2 += kf * kf * r;
            m3 += kf * kf * kf * r;
        }
        (m1, m2, m3)
    }

    /// Certified global minimum (φ in [0, 2π), J_min).
    pub(crate) fn minimum(&self) -> (f64, f64) {
        let (m1, m2, m3) = self.bounds();
        if m1 == 0.0 {
            return (0.0, self.m[0]);
        }
        if !(m3.is_finite() && self.m[0].is_finite()) {
            // The bounds overflow (|coefficients| near f64::MAX) or a
            // coefficient is not finite: nothing would ever be pruned and the
            // subdivision would visit ~2^33 intervals. Solve the problem
            // scaled by 2^-16 (exact) when the coefficients are finite.
            const SCALE: f64 = 65536.0;
            if self.m.iter().all(|v| v.is_finite()) {
                let m = self.m.map(|v| v / SCALE);
                let (phi, v) = Trig { m, ..*self }.minimum();
                return (phi, v * SCALE);
            }
            return (0.0, f64::NAN);
        }
        if m1 < TINY {
            // Harmonics so small that J′, J″ and the bounds M2·h/2, M3·h/2
            // are subnormal: their lost precision defeats every certificate
            // and the subdivision visits ~2^32 intervals (found by fuzzing:
            // 10+ s for one call). Locate the minimum of the harmonics
            // scaled by 2^600 (exact for subnormals too; a0 does not move the
            // minimum), then evaluate J there with the given coefficients.
            const UP: f64 = 4.149515568880993e180; // 2^600
            let mut m = self.m.map(|v| v * UP);
            m[0] = 0.0;
            let (phi, _) = Trig { m, ..*self }.minimum();
            return (phi, self.eval(phi).0);
        }
        const NBASE: usize = 16;
        const HMIN: f64 = 1e-9;
        let mut best = (0.0, f64::INFINITY);
        let mut consider = |phi: f64, v: f64| {
            if v < best.1 {
                best = (phi, v);
            }
        };
        for ib in 0..NBASE {
            let lo = 2.0 * PI * ib as f64 / NBASE as f64;
            let hi = 2.0 * PI * (ib + 1) as f64 / NBASE as f64;
            let mut stack = [(0.0f64, 0.0f64); 64];
            let mut top = 1;
            stack[0] = (lo, hi);
            while top > 0 {
                top -= 1;
                let Some(&(x0, x1)) = stack.get(top) else {
                    break; // top < stack.len() always (pushes are checked)
                };
                let h = x1 - x0;
                let e0 = self.eval(x0);
                let e1 = self.eval(x1);
                consider(x0, e0.0);
                consider(x1, e1.0);
                if e0.1.abs() > 0.5 * m2 * h && e1.1.abs() > 0.5 * m2 * h {
                    continue; // no critical point inside
                }
                let monotone = e0.2.abs() > 0.5 * m3 * h && e1.2.abs() > 0.5 * m3 * h;
                if monotone || h < HMIN || top + 2 > stack.len() {
                    if e0.1 < 0.0 && e1.1 > 0.0 {
                        let t = self.newton(x0, x1);
                        consider(t, self.eval(t).0);
                    }
                    continue;
                }
                let mid = 0.5 * (x0 + x1);
                stack[top] = (mid, x1);
                stack[top + 1] = (x0, mid);
                top += 2;
            }
        }
        best
    }

    /// Root of J′ in [lo, hi] with J′(lo) < 0 < J′(hi): Newton safeguarded by bisection.
    fn newton(&self, mut lo: f64, mut hi: f64) -> f64 {
        let mut x = 0.5 * (lo + hi);
        for _ in 0..100 {
            let (_, d1, d2) = self.eval(x);
            if d1 < 0.0 {
                lo = x;
            } else {
                hi = x;
            }
            let newt = x - d1 / d2;
            let next = if d2 > 0.0 && newt > lo && newt < hi {
                newt
            } else {
                0.5 * (lo + hi)
            };
            if (next - x).abs() < 1e-13 || hi - lo < 1e-13 {
                return next;
            }
            x = next;
        }
        x
    }
}

fn prepare(coef: &[f64], order: usize) -> Result<Trig> {
    if order > MAX_ORDER {
        return Err(Error::BadLength);
    }
    let mut m = [0.0; MAX_COEF];
    map_coefficients(coef, order, &mut m[..n_coef(order)])?;
    if !m.iter().all(|v| v.is_finite()) {
        // finite phase-curve coefficients whose map coefficients overflow
        return Err(Error::Domain);
    }
    Ok(Trig::new(&m[..n_coef(order)], order))
}

/// Exact minimum over longitude of the map J(φ) of the phase-curve
/// coefficients `coef` (`[F0, C1, D1, …]`, order ≤ 4): returns
/// `(φ_min in [0, 2π), J(φ_min))`.
///
/// Errors: `BadLength`, `NonFinite`, `Nullspace`; `Domain` if the map
/// coefficients overflow (|coefficients| near `f64::MAX`).
///
/// ```
/// // J = 1 + 3·0.1 cos 2φ has its minimum 0.7 at φ = π/2
/// let (phi, jmin) = respect::map_minimum(&[1.0, 0.0, 0.0, 0.1, 0.0], 2).unwrap();
/// assert!((jmin - 0.7).abs() < 1e-15);
/// assert!((phi - core::f64::consts::FRAC_PI_2).abs() < 1e-7);
/// ```
pub fn map_minimum(coef: &[f64], order: usize) -> Result<(f64, f64)> {
    Ok(prepare(coef, order)?.minimum())
}

/// `true` if the map of `coef` goes below zero somewhere (exact minimum < 0).
///
/// Errors: as [`map_minimum`].
///
/// ```
/// assert!(respect::map_is_negative(&[0.1, 0.5, 0.0], 1).unwrap());
/// assert!(!respect::map_is_negative(&[1.0, 0.5, 0.0], 1).unwrap());
/// ```
pub fn map_is_negative(coef: &[f64], order: usize) -> Result<bool> {
    Ok(map_minimum(coef, order)?.1 < 0.0)
}

/// Points of the screening grid of [`NonnegScreen`].
const NSCREEN: usize = 32;

/// cos kφ, sin kφ on a 32-point grid, built once per Monte Carlo run so that
/// most draws are decided without a root search.
pub(crate) struct NonnegScreen {
    cs: [[(f64, f64); MAX_ORDER]; NSCREEN],
}

impl NonnegScreen {
    pub(crate) fn new() -> Self {
        let mut cs = [[(0.0, 0.0); MAX_ORDER]; NSCREEN];
        for (i, row) in cs.iter_mut().enumerate() {
            let phi = 2.0 * PI * i as f64 / NSCREEN as f64;
            for (k, e) in row.iter_mut().enumerate() {
                let (s, c) = libm::sincos((k + 1) as f64 * phi);
                *e = (c, s);
            }
        }
        NonnegScreen { cs }
    }

    /// Non-negativity of a map from its map coefficients: quick accept
    /// (a0 ≥ Σ r_k), quick reject (a negative grid value), certified accept
    /// (grid minimum − M2 h²/8 ≥ 0, since |J″| ≤ M2 bounds the dip between
    /// grid points), otherwise the exact minimum.
    pub(crate) fn nonnegative(&self, mapcoef: &[f64], order: usize) -> bool {
        let t = Trig::new(mapcoef, order);
        let (m1, m2, _) = t.bounds();
        if t.m[0] - m1 >= 0.0 {
            return true;
        }
        if t.m[0] + m1 < 0.0 {
            return false;
        }
        let mut gmin = f64::INFINITY;
        for row in &self.cs {
            let mut v = t.m[0];
            for (k, &(c, s)) in row.iter().enumerate().take(order) {
                v += t.m[2 * k + 1] * c + t.m[2 * k + 2] * s;
            }
            if v < 0.0 {
                return false;
            }
            gmin = gmin.min(v);
        }
        let h = 2.0 * PI / NSCREEN as f64;
        if gmin - m2 * h * h / 8.0 >= 0.0 {
            return true;
        }
        t.minimum().1 >= 0.0
    }
}
