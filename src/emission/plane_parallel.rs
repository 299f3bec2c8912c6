//! Emergent intensity of a plane-parallel column in LTE (paper §4.1):
//! I(μ) = B(τ_b) e^(−τ_b/μ) + ∫₀^τ_b B(τ) e^(−τ/μ) dτ/μ, with the bottom
//! boundary at τ_b = τ\[ideep\] (upward intensity B there, as Pyrat Bay).
//!
//! Schemes:
//! - [`RtScheme::Trapezoid`]: Pyrat Bay 2.x `_trapezoid.intensity` in meaning:
//!   I = B\[L\] e_L − Σ_{k=itop}^{L−1} ½ (B\[k\] + B\[k+1\]) (e_{k+1} − e_k),
//!   e_k = e^(−τ\[k\]/μ), L = ideep; when L − itop = 1 the intensity is B\[L\]
//!   (Pyrat Bay's one-layer case).
//! - [`RtScheme::Linear`]: B linear in τ inside each layer, integrated exactly:
//!   layer k gives B\[k\] (e_k − e_{k+1} − G_k) + B\[k+1\] G_k with Δ = (τ\[k+1\] − τ\[k\])/μ
//!   and G_k = (e_k − e_{k+1})/Δ − e_{k+1}, plus B\[L\] e_L at the bottom.
//!   For B = a + bτ with the boundary at τ_b: I = a + bμ (1 − e^(−τ_b/μ)) when τ\[itop\] = 0.
//!
//! Both are evaluated after summation by parts, which removes the bottom term:
//! I = B\[itop\] e_itop + Σ_{k<L} (B\[k+1\] − B\[k\]) Q_k, with TRAPEZOID
//! Q_k = ½ (e_k + e_{k+1}) and LINEAR Q_k = (e_k − e_{k+1})/Δ = e_k (1 − e^(−Δ))/Δ.
//! An isothermal column then gives B e_itop exactly, a linear source
//! a e_itop + bμ (e_itop − e_L) up to rounding, at any spacing. For Δ < 0.02 the
//! LINEAR Q_k uses the series of (1 − e^(−Δ))/Δ (7 terms) instead of the
//! cancelling quotient (Δ = 0 gives Q = e_k); thick layers need nothing special.
//!
//! Method: wavenumber blocks of 64 on the stack, layers outer, wavenumbers
//! inner and contiguous; exponentials by a vectorisable e^x (`exp.rs`).
//! τ is used as given (measured from the observer; normally τ\[itop\] = 0).
//! Accuracy (tests/emission): TRAPEZOID equals Pyrat Bay 2.1.2 to ≤ 1e-12
//! relative; LINEAR exact to 1e-13 relative for isothermal and linear sources
//! at any layer spacing, second order on smooth sources.
// Index loops over several equal-length block arrays: the form LLVM vectorises.
#![allow(clippy::needless_range_loop)]
use crate::error::{ensure_len, Error};
use crate::special::exp::exp_neg;
use crate::Result;

/// Wavenumbers per block of the kernels (stack scratch).
pub(crate) const BLK: usize = 64;

/// Integration scheme of the intensity.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RtScheme {
    /// Pyrat Bay 2.x's trapezoid over d e^(−τ/μ) (C value `RESPECT_RT_TRAPEZOID` = 0).
    Trapezoid,
    /// Exact for a source linear in τ within each layer (C value `RESPECT_RT_LINEAR` = 1).
    Linear,
}

impl RtScheme {
    /// The scheme of a C value (0 Trapezoid, 1 Linear); `BadOption` otherwise.
    ///
    /// ```
    /// assert_eq!(respect::RtScheme::from_i32(1), Ok(respect::RtScheme::Linear));
    /// assert!(respect::RtScheme::from_i32(7).is_err());
    /// ```
    pub fn from_i32(v: i32) -> Result<Self> {
        match v {
            0 => Ok(RtScheme::Trapezoid),
            1 => Ok(RtScheme::Linear),
            _ => Err(Error::BadOption),
        }
    }
}

/// One atmospheric column: optical depth and source on the same layers.
#[derive(Debug, Clone, Copy)]
pub struct Column<'a> {
    /// Optical depth τ `[nlayers][nwave]` (unitless), non-decreasing with layer
    /// index from `itop` to the bottom layer of each wavenumber, τ\[itop\] ≥ 0.
    pub tau: &'a [f64],
    /// Source function (Planck intensity) `[nlayers][nwave]`, erg s⁻¹ cm⁻² sr⁻¹ cm.
    pub bbody: &'a [f64],
    /// Number of wavenumbers (row length).
    pub nwave: usize,
    /// Bottom layer per wavenumber (`nwave`, in \[itop, nlayers − 1\]); `None`: nlayers − 1.
    pub ideep: Option<&'a [i32]>,
    /// Top layer of the integration.
    pub itop: usize,
}

impl<'a> Column<'a> {
    /// A column with every wavenumber integrated from layer 0 to the bottom.
    ///
    /// ```
    /// let c = respect::Column::new(&[0.0, 1.0], &[2.0, 2.0], 1);
    /// assert_eq!(c.nlayers(), 2);
    /// ```
    pub fn new(tau: &'a [f64], bbody: &'a [f64], nwave: usize) -> Self {
        Column {
            tau,
            bbody,
            nwave,
            ideep: None,
            itop: 0,
        }
    }

    /// Number of layers (`tau.len() / nwave`, 0 when nwave is 0).
    ///
    /// ```
    /// assert_eq!(respect::Column::new(&[0.0; 6], &[0.0; 6], 3).nlayers(), 2);
    /// ```
    pub fn nlayers(&self) -> usize {
        self.tau.len().checked_div(self.nwave).unwrap_or(0)
    }

    /// Bottom layer of wavenumber `w` (valid after `validate`).
    #[inline(always)]
    pub(crate) fn last(&self, w: usize) -> usize {
        match self.ideep {
            Some(d) => d.get(w).map_or(0, |&v| v as usize),
            None => self.nlayers() - 1,
        }
    }

    /// Checks lengths, itop, ideep and the used part of τ and B; returns nlayers.
    pub(crate) fn validate(&self) -> Result<usize> {
        let nw = self.nwave;
        if nw == 0 || self.tau.is_empty() || !self.tau.len().is_multiple_of(nw) {
            return Err(Error::BadLength);
        }
        ensure_len(self.bbody.len(), self.tau.len())?;
        let nl = self.tau.len() / nw;
        if nl > i32::MAX as usize {
            return Err(Error::BadLength);
        }
        if let Some(d) = self.ideep {
            ensure_len(d.len(), nw)?;
        }
        if self.itop >= nl {
            return Err(Error::Domain);
        }
        if let Some(d) = self.ideep {
            if d.iter().any(|&v| v < self.itop as i32 || v as usize >= nl) {
                return Err(Error::Domain);
            }
        }
        let kmax = (0..nw).map(|w| self.last(w)).max().unwrap_or(0);
        // the used rows only (itop..=ideep[w] of each wavenumber), one pass
        let mut nonfinite = false;
        let mut negative = false;
        let mut decreasing = false;
        for k in self.itop..=kmax {
            let t = &self.tau[k * nw..(k + 1) * nw];
            let b = &self.bbody[k * nw..(k + 1) * nw];
            let prev = if k == self.itop {
                t
            } else {
                &self.tau[(k - 1) * nw..k * nw]
            };
            let kk = k as i32;
            // τ < 0 below itop is also a decrease: reported as NotMonotonic
            let top = k == self.itop;
            let rows = t.iter().zip(b).zip(prev);
            let (mut nf, mut dec, mut neg) = (false, false, false);
            match self.ideep {
                Some(d) => {
                    for (((&tv, &bv), &pv), &dv) in rows.zip(d) {
                        let on = kk <= dv;
                        nf |= on & !((tv.abs() < f64::INFINITY) & (bv.abs() < f64::INFINITY));
                        dec |= on & (tv < pv);
                        neg |= on & top & (tv < 0.0);
                    }
                }
                None => {
                    for ((&tv, &bv), &pv) in rows {
                        nf |= !((tv.abs() < f64::INFINITY) & (bv.abs() < f64::INFINITY));
                        dec |= tv < pv;
                        neg |= top & (tv < 0.0);
                    }
                }
            }
            nonfinite |= nf;
            decreasing |= dec;
            negative |= neg;
        }
        let finite = !nonfinite;
        if !finite {
            return Err(Error::NonFinite);
        }
        if negative {
            return Err(Error::Domain);
        }
        if decreasing {
            return Err(Error::NotMonotonic);
        }
        Ok(nl)
    }
}

/// Checks a set of cosines: non-empty, finite, in (0, 1].
pub(crate) fn check_mu(mu: &[f64]) -> Result<()> {
    if mu.is_empty() {
        return Err(Error::BadLength);
    }
    crate::error::ensure_finite(mu)?;
    if mu.iter().any(|&m| !(m > 0.0 && m <= 1.0)) {
        return Err(Error::Domain);
    }
    Ok(())
}

/// G_k / e_k = (1 − (1 + Δ) e^(−Δ))/Δ by its series, for Δ < 0.05.
#[inline(always)]
pub(crate) fn g_series(d: f64) -> f64 {
    let mut p = -1.0 / 45_360.0;
    p = p * d + 1.0 / 5_760.0;
    p = p * d - 1.0 / 840.0;
    p = p * d + 1.0 / 144.0;
    p = p * d - 1.0 / 30.0;
    p = p * d + 1.0 / 8.0;
    p = p * d - 1.0 / 3.0;
    p = p * d + 0.5;
    p * d
}

/// Threshold of Δ below which the series of G is used.
pub(crate) const G_SERIES_MAX: f64 = 0.05;

/// Intensities at the cosine `mu` of wavenumbers w0..w0+n (n ≤ BLK) into
/// `res[..n]`, at the active SIMD level (`crate::simd`).
pub(crate) fn block_intensity(
    col: &Column,
    nl: usize,
    mu: f64,
    scheme: RtScheme,
    w0: usize,
    n: usize,
    res: &mut [f64; BLK],
) {
    crate::simd::dispatch(BlockIntensity {
        col,
        nl,
        mu,
        scheme,
        w0,
        n,
        res,
    });
}

/// The arguments of [`block_intensity`] as a dispatched kernel.
struct BlockIntensity<'a, 'b> {
    col: &'a Column<'b>,
    nl: usize,
    mu: f64,
    scheme: RtScheme,
    w0: usize,
    n: usize,
    res: &'a mut [f64; BLK],
}

impl crate::simd::Kernel for BlockIntensity<'_, '_> {
    type Output = ();
    #[inline(always)]
    fn run<const FMA: bool>(self) {
        block_intensity_body(
            self.col,
            self.nl,
            self.mu,
            self.scheme,
            self.w0,
            self.n,
            self.res,
        );
    }
}

/// The body of [`block_intensity`] (one source, instantiated per SIMD level).
#[inline(always)]
fn block_intensity_body(
    col: &Column,
    nl: usize,
    mu: f64,
    scheme: RtScheme,
    w0: usize,
    n: usize,
    res: &mut [f64; BLK],
) {
    let nw = col.nwave;
    let itop = col.itop;
    let inv = 1.0 / mu;
    let mut lastf = [0.0f64; BLK];
    let mut eprev = [0.0f64; BLK];
    let mut acc = [0.0f64; BLK];
    let mut kmax = itop;
    for i in 0..n {
        let l = col.last(w0 + i);
        kmax = kmax.max(l);
        lastf[i] = l as f64;
    }
    let t0 = &col.tau[itop * nw + w0..][..n];
    exp_row(t0, inv, &mut eprev[..n]);
    let etop = eprev;
    // Both schemes in telescoped form (summation by parts of the bottom term):
    // I = B[itop] e_itop + Σ_{k<L} (B[k+1] − B[k]) Q_k, with
    // TRAPEZOID Q_k = ½ (e_k + e_{k+1}) and LINEAR Q_k = (e_k − e_{k+1})/Δ_k.
    for k in itop..kmax.min(nl - 1) {
        let kf = k as f64;
        let ta = &col.tau[k * nw + w0..][..n];
        let tb = &col.tau[(k + 1) * nw + w0..][..n];
        let ba = &col.bbody[k * nw + w0..][..n];
        let bb = &col.bbody[(k + 1) * nw + w0..][..n];
        let (lastf, eprev, acc) = (&lastf[..n], &mut eprev[..n], &mut acc[..n]);
        match scheme {
            RtScheme::Trapezoid => {
                for i in 0..n {
                    let e = exp_neg(-tb[i] * inv);
                    let term = (bb[i] - ba[i]) * (eprev[i] + e);
                    acc[i] += if kf < lastf[i] { term } else { 0.0 };
                    eprev[i] = e;
                }
            }
            RtScheme::Linear => {
                for i in 0..n {
                    let e = exp_neg(-tb[i] * inv);
                    let d = (tb[i] - ta[i]) * inv;
                    let q = if d < PHI_SERIES_MAX {
                        eprev[i] * phi_series(d)
                    } else {
                        (eprev[i] - e) / d
                    };
                    let term = (bb[i] - ba[i]) * q;
                    acc[i] += if kf < lastf[i] { term } else { 0.0 };
                    eprev[i] = e;
                }
            }
        }
    }
    let bt = &col.bbody[itop * nw + w0..][..n];
    for i in 0..n {
        let l = col.last(w0 + i);
        let top = bt[i] * etop[i];
        res[i] = match scheme {
            RtScheme::Trapezoid if l == itop + 1 => col.bbody[l * nw + w0 + i],
            RtScheme::Trapezoid => top + 0.5 * acc[i],
            RtScheme::Linear => top + acc[i],
        };
    }
}

/// out[i] = e^(−tau[i] · inv).
#[inline(always)]
fn exp_row(tau: &[f64], inv: f64, out: &mut [f64]) {
    for (o, &t) in out.iter_mut().zip(tau) {
        *o = exp_neg(-t * inv);
    }
}

/// Calls `sink(j, I_j)` for every cosine of `mu` with the intensities of the
/// wavenumbers w0..w0+n.
pub(crate) fn block_intensities(
    col: &Column,
    nl: usize,
    mu: &[f64],
    scheme: RtScheme,
    w0: usize,
    n: usize,
    mut sink: impl FnMut(usize, &[f64]),
) {
    let mut res = [0.0f64; BLK];
    for (j, &m) in mu.iter().enumerate() {
        block_intensity(col, nl, m, scheme, w0, n, &mut res);
        sink(j, &res[..n]);
    }
}

/// Threshold of Δ below which the series of Q/e_k = (1 − e^(−Δ))/Δ is used
/// (there the quotient form would lose up to 2ε/Δ ≈ 2e-14 relatively).
pub(crate) const PHI_SERIES_MAX: f64 = 0.02;

/// (1 − e^(−Δ))/Δ by its series, for Δ < 0.02 (7 terms, truncation < 4e-17).
#[inline(always)]
pub(crate) fn phi_series(d: f64) -> f64 {
    let mut p = 1.0 / 5_040.0;
    p = p * d - 1.0 / 720.0;
    p = p * d + 1.0 / 120.0;
    p = p * d - 1.0 / 24.0;
    p = p * d + 1.0 / 6.0;
    p = p * d - 0.5;
    p * d + 1.0
}

/// Emergent intensity at the cosines `mu` (each in (0, 1]) of the column
/// `col` by `scheme`, written to `out` `[nmu][nwave]` in erg s⁻¹ cm⁻² sr⁻¹ cm
/// (the unit of `bbody`): I(μ) = B(τ_b) e^(−τ_b/μ) + ∫ B e^(−τ/μ) dτ/μ.
///
/// Errors: `BadLength` (nwave = 0, no layers, lengths inconsistent, empty
/// `mu`, `out.len() ≠ nmu·nwave`), `Domain` (itop ≥ nlayers, ideep outside
/// \[itop, nlayers − 1\], τ\[itop\] < 0, μ ∉ (0, 1]), `NonFinite` (NaN/inf in
/// the used τ, B or μ), `NotMonotonic` (τ decreasing with depth). `out` is
/// untouched on error.
///
/// ```
/// use respect::{intensity, Column, RtScheme};
/// let tau = [0.0, 0.5, 3.0];
/// let b = [7.0, 7.0, 7.0];
/// let mut out = [0.0; 2];
/// intensity(&Column::new(&tau, &b, 1), &[1.0, 0.5], RtScheme::Linear, &mut out).unwrap();
/// assert!((out[0] - 7.0).abs() < 1e-13 && (out[1] - 7.0).abs() < 1e-13);
/// ```
pub fn intensity(col: &Column, mu: &[f64], scheme: RtScheme, out: &mut [f64]) -> Result<()> {
    let nl = col.validate()?;
    check_mu(mu)?;
    ensure_len(
        out.len(),
        mu.len().checked_mul(col.nwave).ok_or(Error::BadLength)?,
    )?;
    let nw = col.nwave;
    let mut w0 = 0;
    while w0 < nw {
        let n = BLK.min(nw - w0);
        block_intensities(col, nl, mu, scheme, w0, n, |j, r| {
            out[j * nw + w0..][..n].copy_from_slice(r);
        });
        w0 += n;
    }
    Ok(())
}
