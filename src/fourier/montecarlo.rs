//! Monte Carlo propagation of coefficient uncertainties into the map
//! (Cubillos et al. 2021 §2.2: 10,000 draws through the published
//! phase-curve parameters).
//!
//! Method: per wavelength, `ndraw` coefficient vectors from a
//! [`CoefficientSampler`] — a multivariate normal from a covariance
//! ([`GaussianCoefficients`], factor Σ = L Lᵀ from the eigen-decomposition,
//! so PSD-singular covariances work), or independent normal draws of the
//! Stevenson et al. (2014, 2017) parameters pushed through the exact,
//! non-linear transform ([`Stevenson2014Draws`], [`Stevenson2017Draws`]).
//! Normal deviates: `rand_distr::StandardNormal` (Ziggurat); any
//! `rand_core::Rng` (the C ABI seeds `rand_xoshiro::Xoshiro256PlusPlus`).
//! Mean and standard deviation (ddof = 1; batches of 64 draws combined by
//! Chan et al.'s stable parallel update) are accumulated in the outputs; percentiles (numpy's default linear interpolation) sort each
//! longitude's draws in caller scratch ([`montecarlo_scratch_len`]).
//!
//! Validation of every wavelength happens before any output is written.
//! Tested: covariance propagation vs 10,000 draws within 3 %; App. C
//! linearised sigmas vs draws through the exact transform (tests/fourier).

use super::map::{check_nullspace, map_coefficients, map_row, n_coef, MAX_COEF, MAX_ORDER};
use super::physical::NonnegScreen;
use super::reparam::{stevenson2014_coefficients, stevenson2017_coefficients};
use super::uncertainty::{check_cov, cov_factor, Mat};
use crate::error::{ensure_finite, ensure_len, Error};
use crate::Result;
use rand_core::Rng;
use rand_distr::{Distribution, StandardNormal};

/// A source of random phase-curve coefficient vectors, one distribution per
/// wavelength.
pub trait CoefficientSampler {
    /// Order N of the drawn series (coefficient length 1 + 2N).
    fn order(&self) -> usize;
    /// Number of wavelengths.
    fn nwave(&self) -> usize;
    /// Validates and prepares wavelength `iw` (< `nwave`). Called for every
    /// wavelength before any draw, and again before drawing from it.
    fn prepare(&mut self, iw: usize) -> Result<()>;
    /// Draws one coefficient vector of the prepared wavelength into `coef`
    /// (length 1 + 2N).
    fn draw<R: Rng + ?Sized>(&mut self, rng: &mut R, coef: &mut [f64]);
}

fn normal<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    StandardNormal.sample(rng)
}

/// Multivariate-normal coefficients: `mean` `[nwave][1+2N]`, row-major
/// covariances `cov` `[nwave][1+2N][1+2N]`.
#[derive(Debug, Clone)]
pub struct GaussianCoefficients<'a> {
    mean: &'a [f64],
    cov: &'a [f64],
    order: usize,
    nwave: usize,
    iw: usize,
    l: [[f64; MAX_COEF]; MAX_COEF],
}

impl<'a> GaussianCoefficients<'a> {
    /// Checks lengths (order ≤ 4, `mean.len() = nwave (1+2N)`,
    /// `cov.len() = nwave (1+2N)²`, nwave ≥ 1).
    ///
    /// ```
    /// let s = respect::GaussianCoefficients::new(&[1.0, 0.1, 0.0], &[1e-4, 0.0, 0.0, 0.0, 1e-4, 0.0, 0.0, 0.0, 1e-4], 1);
    /// assert!(s.is_ok());
    /// ```
    pub fn new(mean: &'a [f64], cov: &'a [f64], order: usize) -> Result<Self> {
        if order > MAX_ORDER {
            return Err(Error::BadLength);
        }
        let k = n_coef(order);
        if mean.is_empty() || !mean.len().is_multiple_of(k) {
            return Err(Error::BadLength);
        }
        let nwave = mean.len() / k;
        ensure_len(cov.len(), nwave * k * k)?;
        Ok(GaussianCoefficients {
            mean,
            cov,
            order,
            nwave,
            iw: usize::MAX,
            l: [[0.0; MAX_COEF]; MAX_COEF],
        })
    }
}

impl CoefficientSampler for GaussianCoefficients<'_> {
    fn order(&self) -> usize {
        self.order
    }
    fn nwave(&self) -> usize {
        self.nwave
    }
    fn prepare(&mut self, iw: usize) -> Result<()> {
        let k = n_coef(self.order);
        if iw >= self.nwave {
            return Err(Error::BadLength);
        }
        let mean = &self.mean[iw * k..(iw + 1) * k];
        ensure_finite(mean)?;
        check_nullspace(mean, self.order)?;
        let m = check_cov(&self.cov[iw * k * k..(iw + 1) * k * k], k)?;
        for kk in (3..=self.order).step_by(2) {
            for idx in [2 * kk - 1, 2 * kk] {
                if m[(idx, idx)] != 0.0 {
                    return Err(Error::Nullspace);
                }
            }
        }
        let l: Mat = cov_factor(&m);
        for i in 0..MAX_COEF {
            for j in 0..MAX_COEF {
                self.l[i][j] = l[(i, j)];
            }
        }
        self.iw = iw;
        Ok(())
    }
    fn draw<R: Rng + ?Sized>(&mut self, rng: &mut R, coef: &mut [f64]) {
        let k = n_coef(self.order);
        let mut z = [0.0; MAX_COEF];
        for v in z.iter_mut().take(k) {
            *v = normal(rng);
        }
        let mean = &self.mean[self.iw * k..(self.iw + 1) * k];
        for ((c, &m), row) in coef.iter_mut().zip(mean).zip(&self.l) {
            *c = m + row[..k]
                .iter()
                .zip(&z[..k])
                .map(|(a, b)| a * b)
                .sum::<f64>();
        }
        // the nullspace harmonics have zero variance: keep them exactly 0
        for kk in (3..=self.order).step_by(2) {
            coef[2 * kk - 1] = 0.0;
            coef[2 * kk] = 0.0;
        }
    }
}

/// Independent normal draws of `N` parameters per wavelength (`params`,
/// `sigma`: `[nwave][N]`): the part the Stevenson samplers share.
#[derive(Debug, Clone)]
struct NormalRows<'a, const N: usize> {
    params: &'a [f64],
    sigma: &'a [f64],
    nwave: usize,
    iw: usize,
}

impl<'a, const N: usize> NormalRows<'a, N> {
    fn new(params: &'a [f64], sigma: &'a [f64]) -> Result<Self> {
        if params.is_empty() || !params.len().is_multiple_of(N) {
            return Err(Error::BadLength);
        }
        ensure_len(sigma.len(), params.len())?;
        Ok(NormalRows {
            params,
            sigma,
            nwave: params.len() / N,
            iw: 0,
        })
    }

    /// Selects wavelength `iw` after checking its row (finite, σ ≥ 0).
    fn prepare(&mut self, iw: usize) -> Result<()> {
        if iw >= self.nwave {
            return Err(Error::BadLength);
        }
        let (p, s) = (
            &self.params[N * iw..N * iw + N],
            &self.sigma[N * iw..N * iw + N],
        );
        ensure_finite(p)?;
        ensure_finite(s)?;
        if s.iter().any(|&v| v < 0.0) {
            return Err(Error::Domain);
        }
        self.iw = iw;
        Ok(())
    }

    /// One draw of the selected row's parameters.
    fn draw<R: Rng + ?Sized>(&self, rng: &mut R) -> [f64; N] {
        let (p, s) = (&self.params[N * self.iw..], &self.sigma[N * self.iw..]);
        let mut q = [0.0; N];
        for i in 0..N {
            q[i] = p[i] + s[i] * normal(rng);
        }
        q
    }
}

/// Independent normal draws of the Stevenson et al. (2014) HST parameters
/// `[F0, c1, Δt (min)]` (`params`, `sigma`: `[nwave][3]`), period in days,
/// through the exact transform (order 1).
#[derive(Debug, Clone)]
pub struct Stevenson2014Draws<'a> {
    rows: NormalRows<'a, 3>,
    period: f64,
}

impl<'a> Stevenson2014Draws<'a> {
    /// Checks lengths and the period (finite, > 0).
    ///
    /// ```
    /// assert!(respect::Stevenson2014Draws::new(&[4e-4, 2e-4, 10.0], &[1e-5, 1e-5, 5.0], 0.813).is_ok());
    /// ```
    pub fn new(params: &'a [f64], sigma: &'a [f64], period: f64) -> Result<Self> {
        let rows = NormalRows::new(params, sigma)?;
        if !period.is_finite() {
            return Err(Error::NonFinite);
        }
        if period <= 0.0 {
            return Err(Error::Domain);
        }
        Ok(Stevenson2014Draws { rows, period })
    }
}

impl CoefficientSampler for Stevenson2014Draws<'_> {
    fn order(&self) -> usize {
        1
    }
    fn nwave(&self) -> usize {
        self.rows.nwave
    }
    fn prepare(&mut self, iw: usize) -> Result<()> {
        self.rows.prepare(iw)
    }
    fn draw<R: Rng + ?Sized>(&mut self, rng: &mut R, coef: &mut [f64]) {
        let q = self.rows.draw(rng);
        coef[..3].copy_from_slice(&stevenson2014_coefficients(&q, self.period));
    }
}

/// Independent normal draws of the Stevenson et al. (2017) Spitzer parameters
/// `[F0, c1, c2, c3, c4]` (`params`, `sigma`: `[nwave][5]`) with period and
/// eclipse time, through the exact transform (order 2).
#[derive(Debug, Clone)]
pub struct Stevenson2017Draws<'a> {
    rows: NormalRows<'a, 5>,
    period: f64,
    t_e: f64,
}

impl<'a> Stevenson2017Draws<'a> {
    /// Checks lengths, period (finite, > 0) and `t_e` (finite).
    ///
    /// ```
    /// let p = [4e-4, 2e-4, 0.0, 3e-5, 0.0];
    /// assert!(respect::Stevenson2017Draws::new(&p, &[1e-5; 5], 0.813, 0.0).is_ok());
    /// ```
    pub fn new(params: &'a [f64], sigma: &'a [f64], period: f64, t_e: f64) -> Result<Self> {
        let rows = NormalRows::new(params, sigma)?;
        if !period.is_finite() || !t_e.is_finite() {
            return Err(Error::NonFinite);
        }
        if period <= 0.0 {
            return Err(Error::Domain);
        }
        Ok(Stevenson2017Draws { rows, period, t_e })
    }
}

impl CoefficientSampler for Stevenson2017Draws<'_> {
    fn order(&self) -> usize {
        2
    }
    fn nwave(&self) -> usize {
        self.rows.nwave
    }
    fn prepare(&mut self, iw: usize) -> Result<()> {
        self.rows.prepare(iw)
    }
    fn draw<R: Rng + ?Sized>(&mut self, rng: &mut R, coef: &mut [f64]) {
        let q = self.rows.draw(rng);
        coef[..5].copy_from_slice(&stevenson2017_coefficients(&q, self.period, self.t_e));
    }
}

/// Σ f(v) in four independent accumulators (breaks the dependency chain of
/// a serial sum so it pipelines).
fn sum4(vals: &[f64], f: impl Fn(f64) -> f64) -> f64 {
    let mut acc = [0.0; 4];
    let mut chunks = vals.chunks_exact(4);
    for c in &mut chunks {
        for (a, &v) in acc.iter_mut().zip(c) {
            *a += f(v);
        }
    }
    let mut tail = 0.0;
    for &v in chunks.remainder() {
        tail += f(v);
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// Draws per batch of the mean/variance update.
const BATCH: usize = 64;

/// Longitudes whose map rows are cached on the stack.
const LON_CACHE: usize = 64;

/// Scratch length (doubles) [`montecarlo_map`] needs: `ndraw × nlon` when
/// percentiles are requested, else 0.
///
/// ```
/// assert_eq!(respect::montecarlo_scratch_len(10_000, 16, 2), 160_000);
/// assert_eq!(respect::montecarlo_scratch_len(10_000, 16, 0), 0);
/// ```
pub fn montecarlo_scratch_len(ndraw: usize, nlon: usize, npercentiles: usize) -> usize {
    if npercentiles == 0 {
        0
    } else {
        ndraw.saturating_mul(nlon)
    }
}

fn validate_all<S: CoefficientSampler>(sampler: &mut S) -> Result<()> {
    if sampler.order() > MAX_ORDER || sampler.nwave() == 0 {
        return Err(Error::BadLength);
    }
    for iw in 0..sampler.nwave() {
        sampler.prepare(iw)?;
    }
    Ok(())
}

/// Monte Carlo statistics of the map J(φ) at longitudes `phi` (rad): for
/// each wavelength, `ndraw` coefficient vectors from `sampler`; writes
/// `mean`, `std` (ddof = 1) as `[nlon][nwave]` and, for each requested
/// percentile q ∈ [0, 100] of `percentiles`, `pct` as `[npct][nlon][nwave]`
/// (numpy's linear interpolation). `scratch` must hold
/// [`montecarlo_scratch_len`] doubles.
///
/// Errors: `BadLength` (ndraw < 2, empty `phi`, output/scratch lengths),
/// `NonFinite`, `Domain` (percentile outside [0, 100], σ < 0), the sampler's
/// errors (`NotPositiveSemidefinite`, `Nullspace`). Outputs untouched on error.
///
/// ```
/// use rand_xoshiro::rand_core::SeedableRng;
/// let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(1);
/// let cov = [1e-2, 0.0, 0.0, 0.0, 1e-2, 0.0, 0.0, 0.0, 1e-2];
/// let mut s = respect::GaussianCoefficients::new(&[1.0, 0.1, 0.0], &cov, 1).unwrap();
/// let (mut mean, mut std) = ([0.0], [0.0]);
/// respect::montecarlo_map(&mut s, &mut rng, &[0.0], 4000, &[], &mut [], &mut mean, &mut std, &mut []).unwrap();
/// let t = core::f64::consts::PI / 4.0;
/// assert!((std[0] / (1e-2 * (1.0 + 1.0 / (t * t))).sqrt() - 1.0).abs() < 0.05);
/// ```
#[allow(clippy::too_many_arguments)]
pub fn montecarlo_map<S: CoefficientSampler, R: Rng + ?Sized>(
    sampler: &mut S,
    rng: &mut R,
    phi: &[f64],
    ndraw: usize,
    percentiles: &[f64],
    scratch: &mut [f64],
    mean: &mut [f64],
    std: &mut [f64],
    pct: &mut [f64],
) -> Result<()> {
    let nlon = phi.len();
    if ndraw < 2 || nlon == 0 {
        return Err(Error::BadLength);
    }
    ensure_finite(phi)?;
    ensure_finite(percentiles)?;
    if percentiles.iter().any(|&q| !(0.0..=100.0).contains(&q)) {
        return Err(Error::Domain);
    }
    validate_all(sampler)?;
    let nwave = sampler.nwave();
    let order = sampler.order();
    let k = n_coef(order);
    let nout = nlon.checked_mul(nwave).ok_or(Error::BadLength)?;
    ensure_len(mean.len(), nout)?;
    ensure_len(std.len(), nout)?;
    ensure_len(
        pct.len(),
        nout.checked_mul(percentiles.len())
            .ok_or(Error::BadLength)?,
    )?;
    let npct = percentiles.len();
    let need = montecarlo_scratch_len(ndraw, nlon, npct);
    if need == usize::MAX || scratch.len() < need {
        return Err(Error::BadLength);
    }
    let mut batch = [[0.0; BATCH]; MAX_COEF]; // coefficient-major: vectorises over draws
    let mut coef = [0.0; MAX_COEF];
    let mut g = [0.0; MAX_COEF];
    // map rows cached on the stack for up to LON_CACHE longitudes
    let mut cache = [[0.0; MAX_COEF]; LON_CACHE];
    let cached = nlon <= LON_CACHE;
    if cached {
        for (r, &p) in cache.iter_mut().zip(phi) {
            map_row(p, order, r);
        }
    }
    for iw in 0..nwave {
        sampler.prepare(iw)?;
        for o in 0..nlon {
            mean[o * nwave + iw] = 0.0;
            std[o * nwave + iw] = 0.0;
        }
        // batches of BATCH draws; per longitude the batch mean and M2 are
        // combined with the running ones (Chan et al.'s parallel update)
        let mut done = 0usize;
        while done < ndraw {
            let nb = (ndraw - done).min(BATCH);
            for b in 0..nb {
                sampler.draw(rng, &mut coef[..k]);
                for m in 0..k {
                    batch[m][b] = coef[m];
                }
            }
            for (o, &p) in phi.iter().enumerate() {
                if cached {
                    g = cache[o];
                } else {
                    map_row(p, order, &mut g);
                }
                let mut vals = [0.0; BATCH];
                for m in 0..k {
                    let gm = g[m];
                    for (v, c) in vals.iter_mut().zip(&batch[m]) {
                        *v += gm * c;
                    }
                }
                let vals = &vals[..nb];
                let mb = sum4(vals, |v| v) / nb as f64;
                let m2b = sum4(vals, |v| (v - mb) * (v - mb));
                let idx = o * nwave + iw;
                let (na, nbf) = (done as f64, nb as f64);
                let delta = mb - mean[idx];
                let tot = na + nbf;
                mean[idx] += delta * nbf / tot;
                std[idx] += m2b + delta * delta * na * nbf / tot;
                if npct > 0 {
                    scratch[o * ndraw + done..o * ndraw + done + nb].copy_from_slice(vals);
                }
            }
            done += nb;
        }
        for o in 0..nlon {
            let idx = o * nwave + iw;
            std[idx] = libm::sqrt(std[idx] / (ndraw - 1) as f64);
            if npct > 0 {
                let col = &mut scratch[o * ndraw..(o + 1) * ndraw];
                for (iq, &q) in percentiles.iter().enumerate() {
                    let h = (ndraw - 1) as f64 * q / 100.0;
                    let lo = (libm::floor(h) as usize).min(ndraw - 1);
                    // O(n) selection: col[lo] is the lo-th order statistic and
                    // everything after it is ≥; the next one is their minimum
                    let (_, &mut vlo, rest) = col.select_nth_unstable_by(lo, f64::total_cmp);
                    let frac = h - lo as f64;
                    let vhi = if frac > 0.0 && !rest.is_empty() {
                        rest.iter().copied().fold(f64::INFINITY, f64::min)
                    } else {
                        vlo
                    };
                    pct[iq * nout + idx] = vlo + frac * (vhi - vlo);
                }
            }
        }
    }
    Ok(())
}

/// Fraction of `ndraw` Monte Carlo maps that are non-negative at every
/// longitude (exact minimum, not a grid), per wavelength: `out[iw]`.
///
/// Errors: `BadLength` (ndraw 0, `out.len() != nwave`), the sampler's errors.
/// `out` untouched on error.
///
/// ```
/// use rand_xoshiro::rand_core::SeedableRng;
/// let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(7);
/// let mut s = respect::GaussianCoefficients::new(&[1.0, 0.0, 0.0], &[0.0; 9], 1).unwrap();
/// let mut f = [0.0];
/// respect::nonnegative_fraction(&mut s, &mut rng, 100, &mut f).unwrap();
/// assert_eq!(f[0], 1.0);
/// ```
pub fn nonnegative_fraction<S: CoefficientSampler, R: Rng + ?Sized>(
    sampler: &mut S,
    rng: &mut R,
    ndraw: usize,
    out: &mut [f64],
) -> Result<()> {
    if ndraw == 0 {
        return Err(Error::BadLength);
    }
    validate_all(sampler)?;
    ensure_len(out.len(), sampler.nwave())?;
    let order = sampler.order();
    let k = n_coef(order);
    let mut coef = [0.0; MAX_COEF];
    let mut m = [0.0; MAX_COEF];
    let screen = NonnegScreen::new();
    for (iw, o) in out.iter_mut().enumerate() {
        sampler.prepare(iw)?;
        let mut good = 0usize;
        for _ in 0..ndraw {
            sampler.draw(rng, &mut coef[..k]);
            if map_coefficients(&coef[..k], order, &mut m[..k]).is_ok()
                && screen.nonnegative(&m[..k], order)
            {
                good += 1;
            }
        }
        *o = good as f64 / ndraw as f64;
    }
    Ok(())
}
