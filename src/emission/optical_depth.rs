//! Optical depth of a plane-parallel column, cumulated by the trapezoid rule
//! from the top layer `itop` (paper §4.1; Pyrat Bay 2.x
//! `_trapezoid.plane_parallel_optical_depth`, reproduced in behaviour).
//!
//! Method: τ\[itop\] = 0 and
//! τ\[k\] = τ\[k−1\] + ½ (e\[k−1\] + e\[k\]) (z\[k−1\] − z\[k\])   (extinction e, altitude z), or
//! τ\[k\] = τ\[k−1\] + ½ (κ\[k−1\]/g\[k−1\] + κ\[k\]/g\[k\]) (p\[k\] − p\[k−1\])   (mass opacity κ).
//! `ideep[w]` is the first layer k > itop with τ\[k\]\[w\] ≥ τ_max (as Pyrat Bay:
//! the test starts below itop and is inclusive), else nlayers − 1.
//! Special cases and differences from Pyrat Bay (documented, tested):
//! - rows above `itop` are set to 0 (as Pyrat Bay);
//! - rows below `ideep[w]` hold the continued cumulative sum (Pyrat Bay leaves
//!   them as they were, zeros in its own use); every row is therefore defined
//!   and monotone, and no kernel of this module reads them;
//! - `itop = nlayers − 1` gives ideep = nlayers − 1 (Pyrat Bay reports nlayers).
//!
//! Accuracy: equal to Pyrat Bay 2.1.2 to 1e-14 relative at and above ideep,
//! ideep identical (tests/emission, live parity).
use crate::error::{ensure_finite, ensure_len, Error};
use crate::Result;

/// Barye per bar.
const BARYE_PER_BAR: f64 = 1.0e6;

/// The checks both forms share, in this order: sizes, `ideep`, `tau_max`,
/// `itop`, then the opacity (`src_len`) and `tau` lengths.
fn check_common(
    nlayers: usize,
    nwave: usize,
    itop: usize,
    tau_max: f64,
    ideep: &[i32],
    src_len: usize,
    tau_len: usize,
) -> Result<()> {
    if nwave == 0 || nlayers == 0 {
        return Err(Error::BadLength);
    }
    ensure_len(ideep.len(), nwave)?;
    if nlayers > i32::MAX as usize {
        return Err(Error::BadLength);
    }
    if tau_max.is_nan() {
        return Err(Error::NonFinite);
    }
    if itop >= nlayers || tau_max < 0.0 {
        return Err(Error::Domain);
    }
    ensure_len(src_len, nlayers.checked_mul(nwave).ok_or(Error::BadLength)?)?;
    ensure_len(tau_len, src_len)
}

/// One pass over an opacity array: `NonFinite` before `Domain` (negative).
fn check_values(xs: &[f64]) -> Result<()> {
    let (mut nonfinite, mut negative) = (false, false);
    for &x in xs {
        nonfinite |= !x.is_finite();
        negative |= x < 0.0;
    }
    if nonfinite {
        Err(Error::NonFinite)
    } else if negative {
        Err(Error::Domain)
    } else {
        Ok(())
    }
}

/// Cumulates `tau` and `ideep`: row k is `step(k, τ[k−1], a, b)` element by
/// element, with a, b the opacities of layers k − 1 and k from `src`; at the
/// active SIMD level (`crate::simd`).
fn cumulate<F: Fn(usize, f64, f64, f64) -> f64>(
    tau: &mut [f64],
    nwave: usize,
    itop: usize,
    tau_max: f64,
    ideep: &mut [i32],
    src: &[f64],
    step: F,
) {
    crate::simd::dispatch(Cumulate {
        tau,
        nwave,
        itop,
        tau_max,
        ideep,
        src,
        step,
    });
}

/// The arguments of [`cumulate`] as a dispatched kernel.
struct Cumulate<'a, F> {
    tau: &'a mut [f64],
    nwave: usize,
    itop: usize,
    tau_max: f64,
    ideep: &'a mut [i32],
    src: &'a [f64],
    step: F,
}

impl<F: Fn(usize, f64, f64, f64) -> f64> crate::simd::Kernel for Cumulate<'_, F> {
    type Output = ();
    #[inline(always)]
    fn run<const FMA: bool>(self) {
        let Cumulate {
            tau,
            nwave,
            itop,
            tau_max,
            ideep,
            src,
            step,
        } = self;
        cumulate_body(tau, nwave, itop, tau_max, ideep, src, step);
    }
}

/// The body of [`cumulate`] (one source, instantiated per SIMD level).
#[inline(always)]
fn cumulate_body(
    tau: &mut [f64],
    nwave: usize,
    itop: usize,
    tau_max: f64,
    ideep: &mut [i32],
    src: &[f64],
    step: impl Fn(usize, f64, f64, f64) -> f64,
) {
    let nlayers = tau.len() / nwave;
    let last = (nlayers - 1) as i32;
    for v in tau[..(itop + 1) * nwave].iter_mut() {
        *v = 0.0;
    }
    for d in ideep.iter_mut() {
        *d = last;
    }
    for k in itop + 1..nlayers {
        let (above, below) = tau.split_at_mut(k * nwave);
        let prev = &above[(k - 1) * nwave..];
        let row = &mut below[..nwave];
        let s0 = &src[(k - 1) * nwave..k * nwave];
        let s1 = &src[k * nwave..(k + 1) * nwave];
        let kk = k as i32;
        for (((t, d), &p), (&a, &b)) in row
            .iter_mut()
            .zip(ideep.iter_mut())
            .zip(prev)
            .zip(s0.iter().zip(s1))
        {
            *t = step(k, p, a, b);
            // first crossing only: ideep is still nlayers − 1 before it
            *d = if *t >= tau_max && *d == last { kk } else { *d };
        }
    }
}

/// Optical depth from extinction `extinction` (cm⁻¹, `[nlayers][nwave]`) over
/// altitude `altitude` (cm, strictly decreasing with layer index), trapezoid-
/// cumulated from layer `itop` (τ = 0 there):
/// τ\[k\] = τ\[k−1\] + ½ (e\[k−1\] + e\[k\]) (z\[k−1\] − z\[k\]).
///
/// Writes `tau` (`[nlayers][nwave]`, unitless) and `ideep` (`nwave`): the first
/// layer k > itop with τ\[k\] ≥ `tau_max`, else nlayers − 1 (Pyrat Bay 2.x
/// semantics; `tau_max = +inf` disables the cut).
///
/// Errors: `BadLength` (empty or inconsistent lengths), `NonFinite` (NaN/inf in
/// extinction or altitude, NaN tau_max), `Domain` (itop ≥ nlayers, negative
/// extinction, tau_max < 0), `NotMonotonic` (altitude not strictly decreasing).
/// Outputs untouched on error.
///
/// ```
/// let ext = [1.0, 2.0, 1.0, 2.0, 1.0, 2.0];
/// let z = [2.0, 1.0, 0.0];
/// let (mut tau, mut ideep) = ([0.0; 6], [0i32; 2]);
/// respect::optical_depth(&ext, &z, 2, 0, 1.5, &mut tau, &mut ideep).unwrap();
/// assert_eq!(tau, [0.0, 0.0, 1.0, 2.0, 2.0, 4.0]);
/// assert_eq!(ideep, [2, 1]);
/// ```
pub fn optical_depth(
    extinction: &[f64],
    altitude: &[f64],
    nwave: usize,
    itop: usize,
    tau_max: f64,
    tau: &mut [f64],
    ideep: &mut [i32],
) -> Result<()> {
    let nlayers = altitude.len();
    check_common(
        nlayers,
        nwave,
        itop,
        tau_max,
        ideep,
        extinction.len(),
        tau.len(),
    )?;
    ensure_finite(altitude)?;
    check_values(extinction)?;
    if altitude.windows(2).any(|w| w[1] >= w[0]) {
        return Err(Error::NotMonotonic);
    }
    cumulate(
        tau,
        nwave,
        itop,
        tau_max,
        ideep,
        extinction,
        |k, p, a, b| p + 0.5 * (a + b) * (altitude[k - 1] - altitude[k]),
    );
    Ok(())
}

/// Optical depth from mass opacity `kappa` (cm² g⁻¹, `[nlayers][nwave]`) over
/// pressure `pressure` (bar, strictly increasing with layer index) with
/// gravity `gravity` (cm s⁻², one value for all layers or one per layer),
/// for users without altitudes: dτ = κ dp / g, trapezoid-cumulated from `itop`:
/// τ\[k\] = τ\[k−1\] + ½ (κ\[k−1\]/g\[k−1\] + κ\[k\]/g\[k\]) · 10⁶ (p\[k\] − p\[k−1\]).
///
/// `tau_max`, `ideep`, errors and untouched outputs as [`optical_depth`];
/// `gravity` must have length 1 or nlayers, with finite positive values (`Domain`).
///
/// ```
/// let kappa = [1e-6, 1e-6];
/// let (mut tau, mut ideep) = ([0.0; 2], [0i32; 1]);
/// respect::optical_depth_pressure(&kappa, &[0.0, 1.0], &[10.0], 1, 0, f64::INFINITY, &mut tau, &mut ideep).unwrap();
/// assert!((tau[1] - 0.1).abs() < 1e-15);
/// ```
#[allow(clippy::too_many_arguments)]
pub fn optical_depth_pressure(
    kappa: &[f64],
    pressure: &[f64],
    gravity: &[f64],
    nwave: usize,
    itop: usize,
    tau_max: f64,
    tau: &mut [f64],
    ideep: &mut [i32],
) -> Result<()> {
    let nlayers = pressure.len();
    check_common(nlayers, nwave, itop, tau_max, ideep, kappa.len(), tau.len())?;
    if gravity.len() != 1 && gravity.len() != nlayers {
        return Err(Error::BadLength);
    }
    ensure_finite(pressure)?;
    ensure_finite(gravity)?;
    check_values(kappa)?;
    if gravity.iter().any(|&g| g <= 0.0) || pressure[0] < 0.0 {
        return Err(Error::Domain);
    }
    crate::error::ensure_increasing(pressure)?;
    let g = |k: usize| {
        if gravity.len() == 1 {
            gravity[0]
        } else {
            gravity[k]
        }
    };
    cumulate(tau, nwave, itop, tau_max, ideep, kappa, |k, p, a, b| {
        let dp = BARYE_PER_BAR * (pressure[k] - pressure[k - 1]);
        p + (0.5 * dp / g(k - 1) * a + 0.5 * dp / g(k) * b)
    });
    Ok(())
}
