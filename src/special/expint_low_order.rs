//! Fast, vectorisable E₁ … E₄ for x ∈ (0, 746) (crate-private), used by
//! [`crate::expn`], [`crate::expn_array`], the Guillot profile and the
//! angle-free flux (E₃, E₄).
//!
//! Source: Abramowitz & Stegun (1964) eq. 5.1.11/5.1.12 (power series with
//! the logarithm) and §5.1 for Eₙ(x) = ∫₁^∞ e^(−x t) t^(−n) dt; the tables
//! are Chebyshev interpolants of e^x Eₙ(x) computed with mpmath
//! (scripts/gen_expint_tables.py → expint_tables.rs).
//!
//! Method (every step branch-free, table rows picked by bit arithmetic, so
//! the array loops vectorise under `crate::simd` dispatch, the table
//! polynomials with explicit gathers in `simd::table_horner`; no FMA, so
//! every SIMD level gives the same bits as the scalar [`branch`]):
//! - x < 1/4, the series with ln x split as k ln2 + log(1 + f) (fdlibm's
//!   s = f/(2 + f) form, atanh series to s²⁰):
//!   E₁ = −k·ln2_hi + [(h(x) − f − k·ln2_lo) + (f²/2 − s(f²/2 + R))],
//!   h(x) = −γ − Σ_{k≥1} (−x)^k/(k·k!) to x¹²;
//!   E₂ = 1 + x (ln x + r(x)), r(x) = −(1 − γ) − Σ_{k≥2} (−1)^k x^(k−1)/((k−1) k!);
//!   E₃ = (½ − x) + x² (½ (ψ(3) − ln x) + w(x)), w(x) = −Σ_{k≥3} (−1)^k x^(k−2)/((k−2) k!);
//!   E₄ = ((⅓ − x/2) + x²/2) + x³ ((ln x − ψ(4))/6 + v(x)), v(x) = −Σ_{k≥4} (−1)^k x^(k−3)/((k−3) k!);
//!   no cancellation beyond a factor 1.4 in any of them for x < 1/4.
//! - 1/4 ≤ x < 746: x = 2^e m, m ∈ [1, 2); the top three bits q of m pick the
//!   interval j = 8 (e + 2) + q of width 2^e/8, and e^x Eₙ(x) = P_{n,j}(u),
//!   u = m − 1 − (2q + 1)/16 (exact), |u| ≤ 1/16, a degree-11 polynomial with a
//!   double-double constant term (interpolation error ≤ 2^-57.4); then
//!   Eₙ = e^(−x) · P, with e^(−x) from `exp::exp_neg`, and for x > 700 as
//!   (e^(700 − x) · P) · e^(−700) so that results into the subnormal range
//!   keep their precision until the last rounding.
//!
//! Accuracy (tests/special against the 50-digit mpmath tables, normal results):
//! ≤ 4 ulp for n = 1, 2, 3 over [1e-300, 745] (tables of tests/data) and
//! n = 1 … 4 at 4,000 fresh points per order (live mpmath, tests/special/
//! expint_dense.rs); the tests print the maxima (about 2 ulp) and medians.
use super::exp::exp_neg;
use super::expint_tables::{DEG, F1, F2, F3, F4};
use crate::simd::{row_horner, ROW};

const _: () = assert!(DEG + 2 == ROW);

/// Below this x the series form is used; at and above it the tables.
pub(crate) const X_SERIES: f64 = 0.25;
/// Eₙ(x) < 2^-1075 for x ≥ this (every n ≥ 0): the result rounds to 0.
pub(crate) const X_ZERO: f64 = 746.0;

/// Euler–Mascheroni γ.
const EULER: f64 = 0.577_215_664_901_532_9;
/// ln 2 rounded to 32 significant bits (k · LN2_HI is exact for |k| < 2^21).
const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
/// ln 2 − LN2_HI.
const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
/// e^(−700) rounded to a double (normal: 9.86e-305).
pub(crate) const EXP_M700: f64 = 9.859_676_543_759_77e-305;
const TWO54: f64 = 18_014_398_509_481_984.0;

/// k! for k ≤ 20 (exact in double up to 22!).
const fn fact(k: usize) -> f64 {
    let mut f = 1.0;
    let mut i = 2;
    while i <= k {
        f *= i as f64;
        i += 1;
    }
    f
}

/// Series coefficients, index i = power of x in the polynomial:
/// `H[i] = −(−1)^i/(i·i!)` (h(x) = −γ + Σ H[i] xⁱ, i ≥ 1);
/// `R[i] = −(−1)^(i+1)/(i·(i+1)!)` (r(x) = −(1 − γ) + Σ R[i] xⁱ, i ≥ 1);
/// `W[i] = −(−1)^(i+2)/(i·(i+2)!)` (w(x) = Σ W[i] xⁱ, i ≥ 1);
/// `V[i] = −(−1)^(i+3)/(i·(i+3)!)` (v(x) = Σ V[i] xⁱ, i ≥ 1).
const NSER: usize = 13;
const H: [f64; NSER] = series_coefs(0);
const R: [f64; NSER] = series_coefs(1);
const W: [f64; NSER] = series_coefs(2);
const V: [f64; NSER] = series_coefs(3);

const fn series_coefs(shift: usize) -> [f64; NSER] {
    let mut c = [0.0; NSER];
    let mut i = 1;
    while i < NSER {
        let k = i + shift; // the power of (−x) in the series term
        let sign = if k.is_multiple_of(2) { -1.0 } else { 1.0 };
        c[i] = sign / (i as f64 * fact(k));
        i += 1;
    }
    c
}

/// log(1 + f) = 2 atanh(s) = 2s + s R(s²), R(z) = Σ_{k≥1} 2 z^k/(2k + 1) (k ≤ 10;
/// |s| ≤ 0.1716, the first dropped term is 2^-66 of the result).
const LG: [f64; 10] = {
    let mut c = [0.0; 10];
    let mut k = 1;
    while k <= 10 {
        c[k - 1] = 2.0 / (2 * k + 1) as f64;
        k += 1;
    }
    c
};

/// ln x as (k, f, c) with ln x = k·ln2 + f − c, c = f²/2 − s(f²/2 + R),
/// for 0 < x < ∞ (subnormal x rescaled by 2^54).
#[inline(always)]
fn log_split(x: f64) -> (f64, f64, f64) {
    let sub = x < f64::MIN_POSITIVE;
    let xs = if sub { x * TWO54 } else { x };
    let kadj = if sub { -54.0 } else { 0.0 };
    // m ∈ [√½, √2): take the exponent of x·√2 … via the bits: shift the
    // mantissa down one binade when it is ≥ √2
    let bits = xs.to_bits();
    let hi = bits >> 52;
    let mant = bits & 0x000f_ffff_ffff_ffff;
    let big = mant >= 0x0006_a09e_667f_3bcd; // m ≥ √2
    let m = f64::from_bits(
        mant | if big {
            0x3fe0_0000_0000_0000
        } else {
            0x3ff0_0000_0000_0000
        },
    );
    // the exponent as a double by the 2^52 trick (exact; a u64 → f64 conversion
    // would not vectorise below AVX-512)
    let e = f64::from_bits(hi | 0x4330_0000_0000_0000) - (4_503_599_627_370_496.0 + 1023.0);
    let k = e + if big { 1.0 } else { 0.0 } + kadj;
    let f = m - 1.0;
    let s = f / (2.0 + f);
    let z = s * s;
    let z2 = z * z;
    let z4 = z2 * z2;
    // R(z) = z (LG0 + LG1 z + … + LG9 z⁹), Estrin
    let r01 = LG[0] + z * LG[1];
    let r23 = LG[2] + z * LG[3];
    let r45 = LG[4] + z * LG[5];
    let r67 = LG[6] + z * LG[7];
    let r89 = LG[8] + z * LG[9];
    let rr = z * ((r01 + r23 * z2) + (r45 + r67 * z2) * z4 + r89 * (z4 * z4));
    let hfsq = 0.5 * f * f;
    (k, f, hfsq - s * (hfsq + rr))
}

/// ln x (≤ 1 ulp) from [`log_split`].
#[inline(always)]
fn ln_from(k: f64, f: f64, c: f64) -> f64 {
    k * LN2_HI + ((f - c) + k * LN2_LO)
}

/// Σ_{i=1}^{12} c[i] xⁱ⁻¹ by Horner (written out: a loop here would keep
/// the caller's loop from vectorising).
#[inline(always)]
fn poly_tail(c: &[f64; NSER], x: f64) -> f64 {
    let p = c[12] * x + c[11];
    let p = p * x + c[10];
    let p = p * x + c[9];
    let p = p * x + c[8];
    let p = p * x + c[7];
    let p = p * x + c[6];
    let p = p * x + c[5];
    let p = p * x + c[4];
    let p = p * x + c[3];
    let p = p * x + c[2];
    p * x + c[1]
}

/// Eₙ(x), n = 1 … 4, for 0 < x < 1/4 (the series form of the header).
#[inline(always)]
pub(crate) fn series<const N: usize>(x: f64) -> f64 {
    let (k, f, c) = log_split(x);
    match N {
        1 => {
            let h = x * poly_tail(&H, x) - EULER;
            -k * LN2_HI + (((h - f) - k * LN2_LO) + c)
        }
        2 => {
            let r = x * poly_tail(&R, x) - (1.0 - EULER);
            1.0 + x * (ln_from(k, f, c) + r)
        }
        3 => {
            let w = x * poly_tail(&W, x);
            let psi3 = 1.5 - EULER;
            (0.5 - x) + (x * x) * (0.5 * (psi3 - ln_from(k, f, c)) + w)
        }
        _ => {
            let v = x * poly_tail(&V, x);
            let psi4 = 11.0 / 6.0 - EULER;
            ((1.0 / 3.0 - 0.5 * x) + 0.5 * (x * x))
                + (x * x * x) * ((ln_from(k, f, c) - psi4) * (1.0 / 6.0) + v)
        }
    }
}

/// The table of order N.
#[inline(always)]
fn tab<const N: usize>() -> &'static [[f64; ROW]; 128] {
    match N {
        1 => &F1,
        2 => &F2,
        3 => &F3,
        _ => &F4,
    }
}

/// Row index j and polynomial variable u of x (any x: j is masked to the
/// 128 rows; meaningful for 1/4 ≤ x < 1024).
#[inline(always)]
fn row_of(x: f64) -> (u32, f64) {
    let bits = x.to_bits();
    // (biased exponent, top 3 mantissa bits) − that of 1/4
    let j = ((bits >> 49).wrapping_sub(1021 << 3) & 127) as u32;
    let m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    let centre = f64::from_bits((bits & (7 << 49)) | (1 << 48) | 0x3ff0_0000_0000_0000);
    (j, m - centre)
}

/// e^(−x) · P, for x > 700 as (e^(700 − x) · P) · e^(−700).
#[inline(always)]
fn times_exp(x: f64, poly: f64) -> f64 {
    let far = x > 700.0;
    let shift = if far { 700.0 } else { 0.0 };
    let scale = if far { EXP_M700 } else { 1.0 };
    (exp_neg(shift - x) * poly) * scale
}

/// Eₙ(x), n = 1 … 4, for 1/4 ≤ x < 746 (the table form of the header).
#[inline(always)]
pub(crate) fn table<const N: usize>(x: f64) -> f64 {
    let (j, u) = row_of(x);
    times_exp(x, row_horner(&tab::<N>()[j as usize], u))
}

/// Eₙ(x), n = 1 … 4, for 0 < x < 746 with a branch (scalar callers).
#[inline]
pub(crate) fn branch<const N: usize>(x: f64) -> f64 {
    if x < X_SERIES {
        series::<N>(x)
    } else {
        table::<N>(x)
    }
}

/// Eₙ at the special points and outside (0, 746), as [`crate::expn`]:
/// `v` for 0 < x < 746; E₁(0) = +∞, Eₙ(0) = 1/(n − 1); 0 for x ≥ 746
/// (and +∞); NaN for x < 0 or NaN.
#[inline(always)]
pub(crate) fn finish<const N: usize>(x: f64, v: f64) -> f64 {
    let at0 = if N == 1 {
        f64::INFINITY
    } else {
        1.0 / (N as f64 - 1.0)
    };
    let inside = (x > 0.0) & (x < X_ZERO);
    let r = if x >= X_ZERO { 0.0 } else { f64::NAN };
    let r = if x == 0.0 { at0 } else { r };
    if inside {
        v
    } else {
        r
    }
}

/// `out[i] = Eₙ(xs[i])`, n = 1 … 4, at the active SIMD level (bitwise
/// equal to [`crate::expn`]); `out.len() == xs.len()` is checked by the caller.
///
/// Chunks of [`CHUNK`]: [`chunk_parts`], then the selection and the special
/// values (vectorised).
pub(crate) fn fill<const N: usize>(xs: &[f64], out: &mut [f64]) {
    let mut parts = Parts::new();
    for (x, o) in xs.chunks(CHUNK).zip(out.chunks_mut(CHUNK)) {
        chunk_parts::<N>(x, &mut parts);
        // Finish zips: it runs over min(x, o) = the chunk's lanes
        crate::simd::dispatch(Finish::<N> {
            xs: x,
            poly: &parts.poly,
            ser: &parts.ser,
            out: o,
        });
    }
}

/// The two forms of a chunk ([`chunk_parts`]) and its scratch; made once
/// per call and reused by every chunk (stack, 1.75 KiB).
pub(crate) struct Parts {
    /// The table polynomial P(u) of the lanes with 1/4 ≤ x < 746.
    pub(crate) poly: [f64; CHUNK],
    /// The series form of the lanes with 0 < x < 1/4.
    pub(crate) ser: [f64; CHUNK],
    j: [u32; CHUNK],
    u: [f64; CHUNK],
}

impl Parts {
    pub(crate) const fn new() -> Self {
        Parts {
            poly: [0.0; CHUNK],
            ser: [0.0; CHUNK],
            j: [0; CHUNK],
            u: [0.0; CHUNK],
        }
    }
}

/// Lanes per chunk of [`fill`] (stack buffers of 64 values).
pub(crate) const CHUNK: usize = 64;

/// The two forms for one chunk (`x.len() ≤ CHUNK`):
/// `parts.poly[i]` = the table polynomial P(u) of every lane with
/// 1/4 ≤ x < 746 (row and u vectorised, the polynomials by
/// `simd::table_horner` with explicit gathers), `parts.ser[i]` = the series
/// form of every lane with 0 < x < 1/4; other entries are left as they were
/// (finite values of no use).
/// When the series lanes are a prefix (a profile, x increasing) each form
/// runs only over its own lanes (split at a multiple of 8), else over the
/// whole chunk.
pub(crate) fn chunk_parts<const N: usize>(x: &[f64], parts: &mut Parts) {
    let Parts { poly, ser, j, u } = parts;
    let m = x.len().min(CHUNK);
    let (cs, cl) = crate::simd::dispatch(Count { xs: x });
    let (cs, cl) = ((cs as usize).min(m), cl as usize);
    let prefix = cs > 0
        && cl > 0
        && x.get(..cs)
            .is_some_and(|p| crate::simd::dispatch(Count { xs: p }).0 as usize == cs);
    // split at multiples of 8 lanes (full AVX-512 vectors, no scalar
    // remainders; the lanes of the overlap get both forms)
    let (s_to, t_from) = if prefix {
        (cs.next_multiple_of(8).min(m), cs / 8 * 8)
    } else {
        (m, 0)
    };
    if cl > 0 {
        let parts = (
            x.get(t_from..m),
            j.get_mut(t_from..m),
            u.get_mut(t_from..m),
            poly.get_mut(t_from..m),
        );
        if let (Some(xs), Some(j), Some(u), Some(p)) = parts {
            crate::simd::dispatch(Prep { xs, j, u });
            crate::simd::table_horner(tab::<N>(), j, u, p);
        }
    }
    if cs > 0 {
        if let (Some(xs), Some(out)) = (x.get(..s_to), ser.get_mut(..s_to)) {
            crate::simd::dispatch(Series::<N> { xs, out });
        }
    }
}

/// Counts of the lanes with 0 < x < 1/4 (series) and with 1/4 ≤ x < 746
/// (tables): branch-free sums (a branch per lane costs more than the
/// kernels on random x).
struct Count<'a> {
    xs: &'a [f64],
}

impl crate::simd::Kernel for Count<'_> {
    type Output = (u32, u32);
    #[inline(always)]
    fn run<const FMA: bool>(self) -> (u32, u32) {
        let (mut s, mut t) = (0u32, 0u32);
        for &x in self.xs {
            s += u32::from((x > 0.0) & (x < X_SERIES));
            t += u32::from((X_SERIES..X_ZERO).contains(&x));
        }
        (s, t)
    }
}

/// Row and u of every lane (meaningful for 1/4 ≤ x < 746, finite otherwise).
struct Prep<'a> {
    xs: &'a [f64],
    j: &'a mut [u32],
    u: &'a mut [f64],
}

impl crate::simd::Kernel for Prep<'_> {
    type Output = ();
    #[inline(always)]
    fn run<const FMA: bool>(self) {
        for ((&x, j), u) in self.xs.iter().zip(self.j.iter_mut()).zip(self.u.iter_mut()) {
            (*j, *u) = row_of(x);
        }
    }
}

/// The series form of every lane (lanes at or above 1/4 take x = 1/8).
struct Series<'a, const N: usize> {
    xs: &'a [f64],
    out: &'a mut [f64],
}

impl<const N: usize> crate::simd::Kernel for Series<'_, N> {
    type Output = ();
    #[inline(always)]
    fn run<const FMA: bool>(self) {
        for (&x, o) in self.xs.iter().zip(self.out.iter_mut()) {
            let ok = (x > 0.0) & (x < X_SERIES);
            *o = series::<N>(if ok { x } else { 0.125 });
        }
    }
}

/// The selection: series or e^(−x) · P, then the special cases.
struct Finish<'a, const N: usize> {
    xs: &'a [f64],
    poly: &'a [f64],
    ser: &'a [f64],
    out: &'a mut [f64],
}

impl<const N: usize> crate::simd::Kernel for Finish<'_, N> {
    type Output = ();
    #[inline(always)]
    fn run<const FMA: bool>(self) {
        let it = self.xs.iter().zip(self.poly).zip(self.ser);
        for (((&x, &p), &s), o) in it.zip(self.out.iter_mut()) {
            let xt = if x < X_SERIES { 1.0 } else { x };
            let v = if x < X_SERIES { s } else { times_exp(xt, p) };
            *o = finish::<N>(x, v);
        }
    }
}
