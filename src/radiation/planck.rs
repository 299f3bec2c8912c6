//! Planck function per unit wavenumber and per unit wavelength, and dB/dT.
//!
//! Source: the ReSpect paper (Cubillos et al. 2021) §4.1 and Pyrat Bay's
//! `blackbody_wn` convention: B(ν̃, T) = 2 h c² ν̃³ / (exp(h c ν̃ / k T) − 1)
//! in erg s⁻¹ cm⁻² sr⁻¹ cm, ν̃ in cm⁻¹, T in K; CODATA 2018 exact h, c, k.
//!
//! Method: x = c₂ ν̃ / T and the numerator c₁ ν̃³ are formed in double-double
//! (c₁ = 2hc², c₂ = hc/k as correctly rounded hi + lo pairs, computed with
//! mpmath in scripts/gen_reference.py and checked by a test), so the
//! argument error is not amplified by x in the Wien limit.
//! - x < 700: B = c₁ν̃³ / expm1(x), with a branch-free expm1 of the dd
//!   argument: for x < 0.7 `expm1_dd` (reduction by ln 2 in dd, Taylor
//!   polynomial, compensated reconstruction; accurate in the Rayleigh–Jeans
//!   limit, where expm1(x) ≈ x), for x ≥ 0.7 the shorter
//!   `special::exp::expm1_pos_dd` ((2^n − 1) + 2^n s, both terms exact, one
//!   rounding at the result's scale); both vectorise in the 2-D loop, whose
//!   rows run at the SIMD level chosen at run time by `crate::simd` (same
//!   bits; a row whose x all lie on one side of 0.7 runs one form only);
//! - x ≥ 700: B = c₁ν̃³ e^(−x) with e^(−x) = 2^(−j) e^(−r), r = x − j ln 2 in
//!   dd, the power of two applied last, so values down to the subnormal range
//!   are returned (no inf/NaN for x up to 1e6 and beyond; 0 only where the
//!   true value is below half the smallest subnormal).
//!
//! Special cases: ν̃ = 0 → 0; ν̃ = +∞ → 0; T = +∞ → +∞ (ν̃ > 0); NaN for
//! T ≤ 0, ν̃ < 0 or NaN input (scalar functions); the array forms return a status.
//!
//! Accuracy (tests/radiation/planck.rs against 50-digit mpmath tables): at most
//! 4 ulp for B over T ∈ [1, 1e5] K, ν̃ ∈ [1e-3, 1e6] cm⁻¹ where B is normal
//! (max and median printed by the test), subnormal values within 2 × 2^-1074;
//! the same for the per-wavelength form; dB/dT at most 4 ulp; the integral
//! ∫B dν̃ = σT⁴/π to 1e-10.

use crate::special::dd::{two_prod, two_sum, Dd, LN2_HI, LN2_LO};

/// Planck constant, erg s (CODATA 2018, exact).
pub const PLANCK_H: f64 = 6.626_070_15e-27;
/// Speed of light, cm s⁻¹ (exact).
pub const SPEED_OF_LIGHT: f64 = 2.997_924_58e10;
/// Boltzmann constant, erg K⁻¹ (CODATA 2018, exact).
pub const BOLTZMANN_K: f64 = 1.380_649e-16;

/// First radiation constant for radiance, c₁ = 2 h c² = 1.191 042 972 397 188 4e-5 erg cm² s⁻¹,
/// correctly rounded (checked against mpmath by a test).
pub const PLANCK_C1: f64 = C1.hi;
/// Second radiation constant c₂ = h c / k = 1.438 776 877 503 933 8 cm K, correctly rounded.
pub const PLANCK_C2: f64 = C2.hi;

// hi + lo pairs from scripts/gen_reference.py (tests/data/planck_constants.txt).
const C1: Dd = Dd::new(
    f64::from_bits(0x3ee8_fa5c_ff25_678e),
    3.768_008_884_422_376e-22,
);
const C2: Dd = Dd::new(
    f64::from_bits(0x3ff7_053a_e731_ed22),
    8.967_968_474_929_929e-18,
);
/// 2 h c² · 10¹⁶: B_λ per micron with λ in micron.
const C1_UM: Dd = Dd::new(f64::from_bits(0x423b_bb2b_5917_b806), -1.447_854_55e-7);
/// h c / k in micron K.
const C2_UM: Dd = Dd::new(
    f64::from_bits(0x40cc_19e2_6738_71f8),
    9.678_511_210_690_03e-14,
);

/// Above this x = c₂ν̃/T the result is 0 for any finite numerator (< 2^1024).
const X_ZERO: f64 = 2000.0;

/// The dd quotient c / t for a dd constant c and a positive double t.
#[inline(always)]
fn dd_over(c: Dd, t: f64) -> Dd {
    let hi = c.hi / t;
    let (p, e) = two_prod(hi, t);
    Dd::new(hi, ((c.hi - p) - e + c.lo) / t)
}

/// x = (c_hi + c_lo) · w as (hi, lo).
#[inline(always)]
fn dd_times(c: Dd, w: f64) -> (f64, f64) {
    let (p, e) = two_prod(c.hi, w);
    (p, e + c.lo * w)
}

/// c₁ ν̃³ rounded once (dd evaluation).
#[inline(always)]
fn numerator_wn(wn: f64) -> f64 {
    let (p, e) = two_prod(wn, wn);
    Dd::new(p, e).mul_d(wn).mul(C1).to_f64()
}

/// e^(−x) for x = x_hi + x_lo ≥ 700 as (m, j) with e^(−x) = m · 2^(−j), m ∈ (0.7, 1.5).
#[inline]
fn exp_neg_split(x_hi: f64, x_lo: f64) -> (f64, i32) {
    let j = libm::floor(x_hi * core::f64::consts::LOG2_E + 0.5);
    // j < 2^21 here (x < X_ZERO), so j·LN2_HI is exact and x_hi − j·LN2_HI too.
    let r = (x_hi - j * LN2_HI) - j * LN2_LO + x_lo;
    (libm::exp(-r), j as i32)
}

/// 1/(k + 2)!, k = 0..=11: the Taylor coefficients of (e^r − 1 − r)/r².
const INV_FACT2: [f64; 12] = {
    let mut c = [0.0; 12];
    let mut f = 2.0;
    let mut k = 0;
    while k < 12 {
        c[k] = 1.0 / f;
        f *= (k + 3) as f64;
        k += 1;
    }
    c
};

/// expm1(x_hi + x_lo) for |x_hi| < 700, branch-free (the 2-D loop
/// vectorises): x = j ln 2 + r, |r| ≤ ln2/2, r = r_hi + r_lo in dd,
/// e^r − 1 = r + r² P(r) (Taylor to r¹³, truncation < 2^-56 relative), then
/// expm1(x) = (2^j − 1) + 2^j r + 2^j (r_lo(1 + r) + r² P(r)), the first two
/// terms summed exactly. About 1 ulp.
#[inline(always)]
fn expm1_dd(x_hi: f64, x_lo: f64) -> f64 {
    const SHIFT: f64 = 6_755_399_441_055_744.0; // 1.5 · 2^52
    let t = x_hi * core::f64::consts::LOG2_E + SHIFT;
    let j = t - SHIFT; // round(x / ln 2), |j| ≤ 1010
    let r_hi = x_hi - j * LN2_HI; // exact
                                  // r = r_hi − j·LN2_LO + x_lo as a normalised dd (r, r_lo), |r_lo| ≲ 2^-53 |r|
                                  // (x_lo can reach ulp(x)/2 ~ 6e-14, so it is folded into r too)
    let (r, r_lo) = two_sum(r_hi, x_lo - j * LN2_LO);
    // P(r) = Σ r^k / (k + 2)!, k = 0..=11
    let mut p = 0.0;
    let mut k = INV_FACT2.len();
    while k > 0 {
        k -= 1;
        p = p * r + INV_FACT2[k];
    }
    let tail = r_lo * (1.0 + r) + r * r * p;
    // 2^j from the low bits of t
    let s = f64::from_bits(t.to_bits().wrapping_sub(SHIFT.to_bits()).wrapping_add(1023) << 52);
    let (hi, lo) = two_sum(s - 1.0, s * r);
    hi + (lo + s * tail)
}

/// Above this x the Planck rows use the shorter `exp::expm1_pos_dd` (no
/// cancellation left to compensate: e^x − 1 ≥ 1.01), below it `expm1_dd`.
const X_FAST: f64 = 0.7;

/// expm1(x_hi + x_lo) for 0 ≤ x_hi < 700: the form of [`X_FAST`].
#[inline(always)]
fn expm1_any(x_hi: f64, x_lo: f64) -> f64 {
    if x_hi >= X_FAST {
        crate::special::exp::expm1_pos_dd(x_hi, x_lo)
    } else {
        expm1_dd(x_hi, x_lo)
    }
}

/// num / expm1(x) for x = x_hi + x_lo ≥ 0 and a finite num ≥ 0 (the Planck
/// quotient).
#[inline(always)]
fn planck_quot(num: f64, x_hi: f64, x_lo: f64) -> f64 {
    if x_hi < 700.0 {
        num / expm1_any(x_hi, x_lo)
    } else if x_hi < X_ZERO {
        wien(num, x_hi, x_lo, 1.0)
    } else {
        0.0
    }
}

/// (num · e^(−x)) · factor for 700 ≤ x = x_hi + x_lo < `X_ZERO` (the Wien
/// limit, where eˣ − 1 = eˣ), the power of two of e^(−x) applied last.
#[inline]
fn wien(num: f64, x_hi: f64, x_lo: f64, factor: f64) -> f64 {
    let (m, j) = exp_neg_split(x_hi, x_lo);
    // keep m·num normal before the final power of two
    let (num, j) = if num > 1e300 {
        (num * 5.421_010_862_427_522e-20, j - 64)
    } else {
        (num, j)
    };
    libm::scalbn((num * m) * factor, -j)
}

/// Planck intensity per unit wavenumber, B(ν̃, T) = 2 h c² ν̃³ / (exp(h c ν̃ / k T) − 1),
/// in erg s⁻¹ cm⁻² sr⁻¹ cm, for `wn` = ν̃ in cm⁻¹ and `temp` = T in K.
///
/// NaN for `temp ≤ 0`, `wn < 0` or NaN input; 0 for `wn = 0` or `wn = +∞`.
/// At most 4 ulp from the exact value (see the module header).
///
/// ```
/// let b = respect::planck_wn(1000.0, 1000.0);
/// assert!((b / 3.704_025_613_720_854_4e3 - 1.0).abs() < 1e-15); // mpmath, 50 digits
/// assert!(respect::planck_wn(1000.0, 0.0).is_nan());
/// ```
pub fn planck_wn(wn: f64, temp: f64) -> f64 {
    limit_if_nan(planck_wn_direct(wn, temp), wn, temp, false)
}

fn planck_wn_direct(wn: f64, temp: f64) -> f64 {
    if wn.is_nan() || temp.is_nan() || temp <= 0.0 || wn < 0.0 {
        return f64::NAN;
    }
    if wn == 0.0 || wn == f64::INFINITY {
        return 0.0;
    }
    if temp == f64::INFINITY {
        return f64::INFINITY;
    }
    let c = dd_over(C2, temp);
    let x = c.hi * wn;
    if x >= X_ZERO {
        return 0.0;
    }
    if wn > 1e100 {
        return planck_wn_huge(wn, c, temp);
    }
    let (x_hi, x_lo) = dd_times(c, wn);
    planck_quot(numerator_wn(wn), x_hi, x_lo)
}

/// ν̃ > 1e100 (far outside any physical use): plain evaluation ordered to
/// avoid a spurious overflow of ν̃³; no NaN.
#[cold]
fn planck_wn_huge(wn: f64, c: Dd, _temp: f64) -> f64 {
    let x = c.hi * wn;
    let e = libm::expm1(x);
    if e == f64::INFINITY {
        return 0.0;
    }
    ((C1.hi * wn) * wn) * (wn / e)
}

/// Temperature derivative of the Planck intensity per unit wavenumber,
/// ∂B/∂T = B(ν̃, T) · (x / T) · eˣ / (eˣ − 1), x = h c ν̃ / k T,
/// in erg s⁻¹ cm⁻² sr⁻¹ cm K⁻¹, for `wn` in cm⁻¹ and `temp` in K.
///
/// NaN for `temp ≤ 0`, `wn < 0` or NaN input; 0 for `wn = 0` or `wn = +∞`.
///
/// ```
/// let (wn, t) = (2000.0, 1200.0);
/// let h = 1e-3;
/// let fd = (respect::planck_wn(wn, t + h) - respect::planck_wn(wn, t - h)) / (2.0 * h);
/// assert!((respect::planck_wn_dt(wn, t) / fd - 1.0).abs() < 1e-8);
/// ```
pub fn planck_wn_dt(wn: f64, temp: f64) -> f64 {
    limit_if_nan(planck_wn_dt_direct(wn, temp), wn, temp, true)
}

fn planck_wn_dt_direct(wn: f64, temp: f64) -> f64 {
    if wn.is_nan() || temp.is_nan() || temp <= 0.0 || wn < 0.0 {
        return f64::NAN;
    }
    if wn == 0.0 || wn == f64::INFINITY || temp == f64::INFINITY && wn > 1e100 {
        return 0.0;
    }
    if temp == f64::INFINITY {
        return f64::INFINITY;
    }
    let c = dd_over(C2, temp);
    if c.hi * wn >= X_ZERO || wn > 1e100 {
        return 0.0;
    }
    let (x_hi, x_lo) = dd_times(c, wn);
    dt_quot(numerator_wn(wn), x_hi, x_lo, temp)
}

/// num · (x/T) · eˣ / (eˣ − 1)².
#[inline(always)]
fn dt_quot(num: f64, x_hi: f64, x_lo: f64, temp: f64) -> f64 {
    let xt = x_hi / temp;
    if x_hi < 700.0 {
        let e = expm1_dd(x_hi, x_lo);
        // −expm1(−x) = 1 − e^(−x), accurate for small x
        let f = -expm1_dd(-x_hi, -x_lo);
        (num / e) * (xt / f)
    } else if x_hi < X_ZERO {
        wien(num, x_hi, x_lo, xt)
    } else {
        0.0
    }
}

/// Planck intensity per unit wavelength,
/// B_λ(λ, T) = 2 h c² λ⁻⁵ / (exp(h c / λ k T) − 1), in
/// erg s⁻¹ cm⁻² sr⁻¹ µm⁻¹ (per micron of wavelength), for `wl_um` = λ in
/// micron and `temp` = T in K. Equals `planck_wn(1e4/λ, T) · (1e4/λ)² · 1e-4`.
///
/// NaN for `temp ≤ 0`, `wl_um ≤ 0` or NaN input; 0 for `wl_um = +∞`.
/// At most 4 ulp from the exact value over λ ∈ [1e-2, 1e7] µm, T ∈ [1, 1e5] K.
///
/// ```
/// let bl = respect::planck_wl(2.0, 1000.0);
/// let wn = 1e4 / 2.0;
/// let via_wn = respect::planck_wn(wn, 1000.0) * wn * wn * 1e-4;
/// assert!((bl / via_wn - 1.0).abs() < 1e-14);
/// ```
pub fn planck_wl(wl_um: f64, temp: f64) -> f64 {
    let v = planck_wl_direct(wl_um, temp);
    if v.is_nan() && wl_um > 0.0 && temp > 0.0 && temp < f64::INFINITY {
        // λ → 0 (wn = +inf): 0; λ → ∞: Rayleigh–Jeans through B_λ = B_wn wn² 1e-4
        let wn = 1e4 / wl_um;
        if wn == f64::INFINITY {
            return 0.0;
        }
        return limit_if_nan(f64::NAN, wn, temp, false) * (wn * 1e-2) * (wn * 1e-2);
    }
    v
}

fn planck_wl_direct(wl_um: f64, temp: f64) -> f64 {
    if wl_um.is_nan() || temp.is_nan() || temp <= 0.0 || wl_um <= 0.0 {
        return f64::NAN;
    }
    if wl_um == f64::INFINITY {
        return 0.0;
    }
    if temp == f64::INFINITY {
        return f64::INFINITY;
    }
    if !(1e-50..=1e50).contains(&wl_um) {
        // far outside physical use: through the wavenumber form
        let wn = 1e4 / wl_um;
        return planck_wn(wn, temp) * (wn * 1e-2) * (wn * 1e-2);
    }
    let c = dd_over(C2_UM, temp);
    let x_hi = c.hi / wl_um;
    if x_hi >= X_ZERO {
        return 0.0;
    }
    let (p, e) = two_prod(x_hi, wl_um);
    let x_lo = ((c.hi - p) - e + c.lo) / wl_um;
    // c₁ / λ⁵ in dd
    let (p, e) = two_prod(wl_um, wl_um);
    let w2 = Dd::new(p, e);
    let w5 = w2.mul(w2).mul_d(wl_um);
    let q = C1_UM.hi / w5.hi;
    let (p, e) = two_prod(q, w5.hi);
    let num = q + (((C1_UM.hi - p) - e + C1_UM.lo) - q * w5.lo) / w5.hi;
    planck_quot(num, x_hi, x_lo)
}

/// Validates a (wavenumber, temperature) grid pair and the output length.
fn check_grid(wn: &[f64], temp: &[f64], out_len: usize) -> crate::Result<()> {
    use crate::error::{ensure_finite, ensure_len, Error};
    if wn.is_empty() || temp.is_empty() {
        return Err(Error::BadLength);
    }
    ensure_len(
        out_len,
        wn.len().checked_mul(temp.len()).ok_or(Error::BadLength)?,
    )?;
    ensure_finite(wn)?;
    ensure_finite(temp)?;
    if wn.iter().any(|&w| w < 0.0) || temp.iter().any(|&t| t <= 0.0) {
        return Err(Error::Domain);
    }
    Ok(())
}

/// Fills `out[l * wn.len() + w] = B(wn[w], temp[l])` (row-major
/// `[nlayers][nwave]`, see [`planck_wn`]; erg s⁻¹ cm⁻² sr⁻¹ cm), bitwise equal
/// to the scalar function.
///
/// Errors: `BadLength` for empty grids or `out.len() != temp.len() * wn.len()`,
/// `NonFinite` for NaN/inf, `Domain` for `wn < 0` or `temp ≤ 0`. `out` is
/// untouched on error.
///
/// ```
/// let mut out = [0.0; 4];
/// respect::planck_wn_2d(&[1000.0, 2000.0], &[500.0, 1500.0], &mut out).unwrap();
/// assert_eq!(out[3], respect::planck_wn(2000.0, 1500.0));
/// ```
pub fn planck_wn_2d(wn: &[f64], temp: &[f64], out: &mut [f64]) -> crate::Result<()> {
    check_grid(wn, temp, out.len())?;
    let nw = wn.len();
    if wn.iter().any(|&w| w > 1e100) {
        for (row, &t) in out.chunks_exact_mut(nw).zip(temp) {
            for (o, &w) in row.iter_mut().zip(wn) {
                *o = planck_wn(w, t);
            }
        }
        return Ok(());
    }
    // Row 0 first holds the numerators c₁ν̃³ (shared by all layers), then is
    // overwritten last.
    let (first, rest) = out.split_at_mut(nw);
    for (n, &w) in first.iter_mut().zip(wn) {
        *n = numerator_wn(w);
    }
    let wn_min = wn.iter().fold(f64::INFINITY, |a, &b| a.min(b));
    let wn_max = wn.iter().fold(0.0f64, |a, &b| a.max(b));
    let sorted = wn
        .iter()
        .zip(wn.iter().skip(1))
        .fold(true, |s, (a, b)| s & (a <= b));
    for (row, &t) in rest.chunks_exact_mut(nw).zip(temp.iter().skip(1)) {
        planck_row(wn, first, t, row, (wn_min, wn_max, sorted));
    }
    if let Some(&t0) = temp.first() {
        // in place: each element reads its own numerator before writing
        for (o, &w) in first.iter_mut().zip(wn) {
            *o = planck_one(*o, w, dd_over(C2, t0));
        }
    }
    // NaN needs a numerator c₁ν̃³ that underflows (0/0 for 0 < ν̃ < ~1e-100)
    // or T beyond the double-double range of the argument (T > 2^995: the
    // split products overflow; found by fuzzing); otherwise the pass over the
    // whole output is skipped.
    let tiny_wn = wn.iter().fold(false, |a, &w| a | ((w > 0.0) & (w < 1e-90)));
    let huge_t = temp.iter().fold(false, |a, &t| a | (t > 1e290));
    if tiny_wn || huge_t {
        fix_nan_rows(wn, temp, out, planck_wn);
    }
    Ok(())
}

/// The limit that a direct evaluation missed when it gave NaN for valid
/// arguments (0/0 or ∞/∞ at the extremes of x = c₂ wn / T, e.g. a subnormal
/// wavenumber): Rayleigh–Jeans for x < 1 (B = c₁/c₂ wn² T, dB/dT = c₁/c₂ wn²),
/// else 0. Found by the bad-input matrix / fuzzing (issue 8).
fn limit_if_nan(v: f64, wn: f64, temp: f64, dt: bool) -> f64 {
    if !v.is_nan()
        || wn.is_nan()
        || wn < 0.0
        || temp.is_nan()
        || temp <= 0.0
        || temp == f64::INFINITY
    {
        return v;
    }
    if C2.hi * (wn / temp) < 1.0 {
        let r = C1.hi / C2.hi * wn * wn;
        if dt {
            r
        } else {
            r * temp
        }
    } else {
        0.0
    }
}

/// Replaces the NaN elements of a 2-D evaluation (valid arguments only) by
/// the scalar function, which takes the limits.
fn fix_nan_rows(wn: &[f64], temp: &[f64], out: &mut [f64], f: fn(f64, f64) -> f64) {
    for (row, &t) in out.chunks_exact_mut(wn.len()).zip(temp) {
        for (o, &w) in row.iter_mut().zip(wn) {
            if o.is_nan() {
                *o = f(w, t);
            }
        }
    }
}

#[inline(always)]
fn planck_one(num: f64, w: f64, c: Dd) -> f64 {
    if w == 0.0 || c.hi * w >= X_ZERO {
        return 0.0;
    }
    let (x_hi, x_lo) = dd_times(c, w);
    planck_quot(num, x_hi, x_lo)
}

/// One layer; `wn_min`/`wn_max` bound the grid, so that when every x is in
/// (0, 700) the loop is branch-free (same arithmetic as the scalar path).
/// The row runs at the active SIMD level (`crate::simd`).
fn planck_row(wn: &[f64], num: &[f64], t: f64, row: &mut [f64], bounds: (f64, f64, bool)) {
    let (wn_min, wn_max, sorted) = bounds;
    crate::simd::dispatch(PlanckRow {
        wn,
        num,
        t,
        row,
        wn_min,
        wn_max,
        sorted,
    });
}

/// The row loop of the short form (every x ≥ 0.7).
#[inline(always)]
fn row_fast<const FMA: bool>(wn: &[f64], num: &[f64], c: Dd, row: &mut [f64]) {
    for ((o, &w), &n) in row.iter_mut().zip(wn).zip(num) {
        let (p, e) = crate::simd::two_prod::<FMA>(c.hi, w);
        *o = n / crate::special::exp::expm1_pos_dd(p, e + c.lo * w);
    }
}

/// The row loop of the compensated form (every 0 < x < 0.7).
#[inline(always)]
fn row_small<const FMA: bool>(wn: &[f64], num: &[f64], c: Dd, row: &mut [f64]) {
    for ((o, &w), &n) in row.iter_mut().zip(wn).zip(num) {
        // dd_times(c, w)
        let (p, e) = crate::simd::two_prod::<FMA>(c.hi, w);
        *o = n / expm1_dd(p, e + c.lo * w);
    }
}

/// The arguments of [`planck_row`] as a dispatched kernel.
struct PlanckRow<'a> {
    wn: &'a [f64],
    num: &'a [f64],
    t: f64,
    row: &'a mut [f64],
    wn_min: f64,
    wn_max: f64,
    /// `wn` non-decreasing: a row crossing x = 0.7 splits there.
    sorted: bool,
}

impl crate::simd::Kernel for PlanckRow<'_> {
    type Output = ();
    /// The branch-free loop uses `simd::two_prod` for `dd_times`: one FMA
    /// where the level has it, Dekker's product otherwise — the same bits.
    #[inline(always)]
    fn run<const FMA: bool>(self) {
        let PlanckRow {
            wn,
            num,
            t,
            row,
            wn_min,
            wn_max,
            sorted,
        } = self;
        let c = dd_over(C2, t);
        if c.hi * wn_min >= X_FAST && c.hi * wn_max < 700.0 {
            // every x in [0.7, 700): the short expm1
            row_fast::<FMA>(wn, num, c, row);
        } else if wn_min > 0.0 && c.hi * wn_max < X_FAST {
            row_small::<FMA>(wn, num, c, row);
        } else if sorted && wn_min > 0.0 && c.hi * wn_max < 700.0 {
            // x increasing along the row: each form on its side of 0.7
            // (the same test p = c.hi · w ≥ 0.7 as the scalar path)
            let k = wn.partition_point(|&w| c.hi * w < X_FAST);
            let (wa, wb) = wn.split_at(k.min(wn.len()));
            let (na, nb) = num.split_at(k.min(num.len()));
            let (ra, rb) = row.split_at_mut(k.min(row.len()));
            row_small::<FMA>(wa, na, c, ra);
            row_fast::<FMA>(wb, nb, c, rb);
        } else if wn_min > 0.0 && c.hi * wn_max < 700.0 {
            // both forms, selected per element (branch-free)
            for ((o, &w), &n) in row.iter_mut().zip(wn).zip(num) {
                let (p, e) = crate::simd::two_prod::<FMA>(c.hi, w);
                let lo = e + c.lo * w;
                let fast = crate::special::exp::expm1_pos_dd(if p >= X_FAST { p } else { 1.0 }, lo);
                let slow = expm1_dd(p, lo);
                *o = n / if p >= X_FAST { fast } else { slow };
            }
        } else {
            for ((o, &w), &n) in row.iter_mut().zip(wn).zip(num) {
                *o = planck_one(n, w, c);
            }
        }
    }
}

/// Fills `out[l * wn.len() + w] = ∂B/∂T(wn[w], temp[l])` (see [`planck_wn_dt`];
/// erg s⁻¹ cm⁻² sr⁻¹ cm K⁻¹), row-major `[nlayers][nwave]`, bitwise equal to
/// the scalar function.
///
/// Errors as [`planck_wn_2d`]; `out` is untouched on error.
///
/// ```
/// let mut out = [0.0; 2];
/// respect::planck_wn_dt_2d(&[1000.0, 2000.0], &[700.0], &mut out).unwrap();
/// assert_eq!(out[1], respect::planck_wn_dt(2000.0, 700.0));
/// ```
pub fn planck_wn_dt_2d(wn: &[f64], temp: &[f64], out: &mut [f64]) -> crate::Result<()> {
    check_grid(wn, temp, out.len())?;
    for (row, &t) in out.chunks_exact_mut(wn.len()).zip(temp) {
        for (o, &w) in row.iter_mut().zip(wn) {
            *o = planck_wn_dt(w, t);
        }
    }
    Ok(())
}

/// Fills `out[l * wl.len() + w] = B_λ(wl[w], temp[l])` (see [`planck_wl`];
/// erg s⁻¹ cm⁻² sr⁻¹ µm⁻¹, wavelength in micron), row-major `[nlayers][nwave]`.
///
/// Errors: `BadLength`, `NonFinite` as [`planck_wn_2d`]; `Domain` for
/// `wl ≤ 0` or `temp ≤ 0`. `out` is untouched on error.
///
/// ```
/// let mut out = [0.0; 2];
/// respect::planck_wl_2d(&[1.0, 5.0], &[900.0], &mut out).unwrap();
/// assert_eq!(out[0], respect::planck_wl(1.0, 900.0));
/// ```
pub fn planck_wl_2d(wl: &[f64], temp: &[f64], out: &mut [f64]) -> crate::Result<()> {
    check_grid(wl, temp, out.len())?;
    if wl.contains(&0.0) {
        return Err(crate::Error::Domain);
    }
    for (row, &t) in out.chunks_exact_mut(wl.len()).zip(temp) {
        for (o, &w) in row.iter_mut().zip(wl) {
            *o = planck_wl(w, t);
        }
    }
    Ok(())
}
