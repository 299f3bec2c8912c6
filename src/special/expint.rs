//! Exponential integrals Eₙ(x) = ∫₁^∞ e^(−x t) t^(−n) dt, integer n ≥ 0, x ≥ 0.
//!
//! Source: Abramowitz & Stegun (1964) §5.1 (eqs. 5.1.12 series, 5.1.22
//! continued fraction); used by the Guillot (2010) profile and hemispheric
//! fluxes of the ReSpect paper (Cubillos et al. 2021, §2.3).
//!
//! Method: n = 1 … 4 (the orders the profiles and fluxes use) by the fast
//! vectorisable kernel of `expint_low_order.rs` (series with a split logarithm below
//! x = 1/4, mpmath-fitted tables of e^x Eₙ above). Other orders by range:
//! - 0 < x ≤ 1: the power series
//!   Eₙ(x) = (−x)^(n−1)/(n−1)! · (ψ(n) − ln x) − Σ_{k≥0, k≠n−1} (−x)^k / ((k−n+1) k!),
//!   with the logarithm (`ln_dd`), ψ(n) and the terms k ≤ 3 in double-double
//!   arithmetic (they cancel near x = 1), the tail k = 4…20 by Horner in double.
//! - x > 1: the even contraction of the continued fraction
//!   Eₙ(x) = e^(−x) / (x + n − 1·n / (x + n + 2 − 2(n+1) / (x + n + 4 − …))),
//!   evaluated backward (as a ratio, one division at the end) from a fixed
//!   depth, tabulated in x, that reaches 2^-58 truncation error.
//! - x > 700: e^(−x) = e^(−(x−700)) · e^(−700), multiplied in an order that
//!   keeps every intermediate normal, so results down to the subnormal range
//!   are returned without premature underflow.
//!
//! Special cases: E₀(x) = e^(−x)/x; Eₙ(0) = 1/(n−1) for n ≥ 2 and +∞ for
//! n ≤ 1; Eₙ(+∞) = 0; NaN for n < 0, x < 0 or NaN x.
//!
//! `expn_array` runs n = 1 … 4 through the vectorised form of the same
//! kernel, and the continued-fraction range of other orders in SIMD lanes
//! (`CfChunk`, runtime dispatch by `crate::simd`) with the scalar arithmetic
//! lane by lane: the bits of `expn` either way (tested at every level in tests/simd).
//!
//! Accuracy (tests/special/expint.rs against 50-digit mpmath tables):
//! at most 4 ulp for n = 1, 2, 3 over x ∈ [1e-300, 745] (normal results;
//! measured ≤ 1.65 ulp, medians ≤ 0.45),
//! subnormal results within 2 units of 2^-1074; spot checks n = 0, 4, 5, 10,
//! 20, 50 to the same bound. The test prints max/median ulp per range.

use super::dd::{ln_dd, Dd};

/// Euler–Mascheroni constant γ as a double-double.
const EULER_GAMMA: Dd = Dd::new(0.577_215_664_901_532_9, -4.942_915_152_430_645e-18);

/// e^(−700) rounded to a double (normal: 9.86e-305).
const EXP_M700: f64 = 9.859_676_543_759_77e-305;

/// Reciprocals 1/k for k = 0..=21 (index 0 unused).
const RECIP: [f64; 22] = {
    let mut r = [0.0; 22];
    let mut k = 1;
    while k < 22 {
        r[k] = 1.0 / (k as f64);
        k += 1;
    }
    r
};

/// Exponential integral Eₙ(x) = ∫₁^∞ e^(−x t) t^(−n) dt for integer order
/// `n ≥ 0` and `x ≥ 0` (dimensionless).
///
/// Returns NaN for `n < 0`, `x < 0` or NaN `x`; `+∞` for `x = 0, n ≤ 1`;
/// `1/(n−1)` for `x = 0, n ≥ 2`; 0 for `x = +∞`. At most 4 ulp from the
/// exact value for n = 1, 2, 3 (see the module header).
///
/// ```
/// let e1 = respect::expn(1, 1.0);
/// assert!((e1 / 0.219_383_934_395_520_27 - 1.0).abs() < 3e-16); // mpmath: 0.21938393439552027368
/// assert_eq!(respect::expn(2, 0.0), 1.0);
/// assert!(respect::expn(1, -1.0).is_nan());
/// ```
pub fn expn(n: i32, x: f64) -> f64 {
    if n < 0 || x.is_nan() || x < 0.0 {
        return f64::NAN;
    }
    if x == 0.0 {
        return if n <= 1 {
            f64::INFINITY
        } else {
            1.0 / f64::from(n - 1)
        };
    }
    if x > 746.0 {
        // Eₙ(x) < e^(−x) < 2^-1075 for every n: rounds to 0 (also covers +∞)
        return 0.0;
    }
    if n == 0 {
        return exp_neg_times(x, 1.0 / x);
    }
    match n {
        1 => return super::expint_low_order::branch::<1>(x),
        2 => return super::expint_low_order::branch::<2>(x),
        3 => return super::expint_low_order::branch::<3>(x),
        4 => return super::expint_low_order::branch::<4>(x),
        _ => {}
    }
    if x <= 1.0 {
        series(n, x)
    } else {
        exp_neg_times(x, cont_frac(n, x))
    }
}

/// e^(−x) · h for x > 0 and a normal h, without premature underflow.
#[inline]
fn exp_neg_times(x: f64, h: f64) -> f64 {
    if x <= 700.0 {
        libm::exp(-x) * h
    } else {
        // x − 700 is exact; the product stays normal until the last rounding.
        (libm::exp(700.0 - x) * h) * EXP_M700
    }
}

/// The power series for 0 < x ≤ 1, n ≥ 1.
fn series(n: i32, x: f64) -> f64 {
    let nm1 = n - 1;
    // ψ(n) − ln x, needed when the log term k = n − 1 is within k ≤ 20.
    let log_term = || {
        let mut psi = EULER_GAMMA.neg();
        let mut i = 1;
        while i < n && i < 21 {
            psi = psi.add(Dd::recip(f64::from(i)));
            i += 1;
        }
        psi.add(ln_dd(x).neg())
    };
    // Terms k = 0..=3 in dd: p = (−x)^k / k!.
    let mut sum = Dd::ZERO;
    let mut p = Dd::from(1.0);
    let mx = -x;
    for k in 0..4i32 {
        if k == nm1 {
            sum = sum.add(p.mul(log_term()));
        } else {
            sum = sum.add(p.div_d(f64::from(k - nm1)).neg());
        }
        p = p.mul_d(mx).div_d(f64::from(k + 1));
    }
    // p = (−x)^4/4!. Tail Σ_{k=4}^{20} w_k (−x)^(k−4) 4!/k! by Horner, with
    // w_k = −1/(k−n+1), or ψ(n) − ln x at k = n − 1.
    if x < 1e-5 {
        // the tail is below 2^-60 of the result
        return sum.to_f64();
    }
    let w = |k: i32| -> f64 {
        let d = k - nm1;
        if d == 0 {
            log_term().to_f64()
        } else if d > 0 && d < 22 {
            -RECIP[d as usize]
        } else {
            -1.0 / f64::from(d)
        }
    };
    let mut h = w(20);
    let mut k = 19;
    while k >= 4 {
        h = w(k) + h * mx * RECIP[(k + 1) as usize];
        k -= 1;
    }
    sum.add_d(p.hi * h).to_f64()
}

/// Depth of the continued fraction reaching 2^-58 truncation error for
/// x ≥ the breakpoint (measured with mpmath for n = 1, 2, 3, 5; larger n
/// converge faster), with a margin of 2–4 terms.
#[inline]
fn cf_depth(x: f64) -> u32 {
    for &(lo, d) in &CF_DEPTH {
        if x >= lo {
            return d;
        }
    }
    122
}

/// (breakpoint, depth) of [`cf_depth`], decreasing breakpoints.
const CF_DEPTH: [(f64, u32); 16] = [
    (400.0, 6),
    (200.0, 7),
    (100.0, 8),
    (70.0, 9),
    (40.0, 11),
    (25.0, 13),
    (16.0, 17),
    (12.0, 19),
    (8.0, 25),
    (6.0, 30),
    (4.0, 41),
    (3.0, 50),
    (2.0, 68),
    (1.5, 86),
    (1.25, 101),
    (1.0, 122),
];

/// [`cf_depth`] as f64, branch-free (selects from the smallest breakpoint up).
#[inline(always)]
fn cf_depth_f(x: f64) -> f64 {
    let mut d = 122.0;
    let mut i = CF_DEPTH.len();
    while i > 0 {
        i -= 1;
        let (lo, di) = CF_DEPTH[i];
        d = if x >= lo { f64::from(di) } else { d };
    }
    d
}

/// e^x Eₙ(x) for x > 1, n ≥ 1: the continued fraction
/// 1/(b₀ + a₁/(b₁ + a₂/(b₂ + …))), b_k = x + n + 2k, a_k = −k(n + k − 1),
/// evaluated backward from depth N as a ratio p/q (t_{k−1} = b_{k−1} + a_k/t_k
/// with t = p/q: no division until the end; the forward recurrence of the
/// convergents is unstable here and loses up to 100 ulp).
fn cont_frac(n: i32, x: f64) -> f64 {
    let nf = f64::from(n);
    let depth = cf_depth(x);
    // b_k = (x + n) + 2k, rounded once each: a running b −= 2 would carry the
    // rounding of the deepest b_N (at magnitude ~2N) into b₀.
    let xn = x + nf;
    let mut p = xn + 2.0 * f64::from(depth);
    let mut q = 1.0;
    let mut k = depth;
    while k >= 1 {
        let kf = f64::from(k);
        let a = -kf * (nf + kf - 1.0);
        let b = xn + 2.0 * (kf - 1.0);
        let next = b * p + a * q;
        q = p;
        p = next;
        if p.abs() > 1e150 {
            // exact power-of-two rescaling keeps the recurrence in range
            const S: f64 = 1.0 / 1.157_920_892_373_162e77; // 2^-256
            p *= S;
            q *= S;
        }
        k -= 1;
    }
    q / p
}

/// Fills `out[i] = Eₙ(xs[i])` (see [`expn`]), the same bits as the scalar
/// function. n = 1 … 4 run the vectorised kernel of `expint_low_order.rs`;
/// for other n ≥ 1 the continued fraction of the elements that need it runs
/// 64 at a time in SIMD lanes (runtime dispatch, `crate::simd`).
/// `x = 0` gives Eₙ(0) (+∞ for n ≤ 1), `x = +∞` gives 0.
///
/// Errors (`out` untouched): `BadLength` when `out.len() != xs.len()`,
/// `Domain` for n < 0 or an x < 0 (−∞ included), `NonFinite` for a NaN x.
///
/// ```
/// let mut out = [0.0; 2];
/// respect::expn_array(2, &[0.0, 1.0], &mut out).unwrap();
/// assert_eq!(out, [1.0, respect::expn(2, 1.0)]);
/// assert_eq!(respect::expn_array(2, &[f64::NAN, 1.0], &mut out), Err(respect::Error::NonFinite));
/// assert_eq!(respect::expn_array(2, &[-1.0, 1.0], &mut out), Err(respect::Error::Domain));
/// ```
pub fn expn_array(n: i32, xs: &[f64], out: &mut [f64]) -> crate::Result<()> {
    crate::error::ensure_len(out.len(), xs.len())?;
    if n < 0 {
        return Err(crate::Error::Domain);
    }
    // one branch-free pass: NaN before negative
    let (nan, neg) = xs
        .iter()
        .fold((false, false), |(a, b), &x| (a | x.is_nan(), b | (x < 0.0)));
    if nan {
        return Err(crate::Error::NonFinite);
    }
    if neg {
        return Err(crate::Error::Domain);
    }
    // direct calls (no function pointer: scripts/no-panic.sh follows them)
    match n {
        1 => super::expint_low_order::fill::<1>(xs, out),
        2 => super::expint_low_order::fill::<2>(xs, out),
        3 => super::expint_low_order::fill::<3>(xs, out),
        4 => super::expint_low_order::fill::<4>(xs, out),
        _ => return expn_array_general(n, xs, out),
    }
    Ok(())
}

/// [`expn_array`] for n ∉ {1, 2, 3, 4}.
fn expn_array_general(n: i32, xs: &[f64], out: &mut [f64]) -> crate::Result<()> {
    if n < 1 {
        for (o, &x) in out.iter_mut().zip(xs) {
            *o = expn(n, x);
        }
        return Ok(());
    }
    for (o, x) in out.chunks_mut(CHUNK).zip(xs.chunks(CHUNK)) {
        crate::simd::dispatch(CfChunk { n, xs: x, out: o });
    }
    Ok(())
}

/// Lanes of the vectorised continued fraction.
const CHUNK: usize = 64;

/// One chunk of [`expn_array`] (n ≥ 1) at the active SIMD level: the lanes
/// in the continued-fraction range of [`expn`] (x > 2 for n ≤ 3, x > 1
/// otherwise, x ≤ 700) run the backward recurrence of [`cont_frac`] side by
/// side, each from its own depth (a lane waits, by a select, until k reaches
/// its depth) with the rescaling as a select, so every lane does exactly the
/// scalar arithmetic; then e^(−x) · h as [`exp_neg_times`]. Every other lane
/// is the scalar [`expn`]. Bitwise equal to the scalar function.
struct CfChunk<'a> {
    n: i32,
    xs: &'a [f64],
    out: &'a mut [f64],
}

impl crate::simd::Kernel for CfChunk<'_> {
    type Output = ();
    #[inline(always)]
    fn run<const FMA: bool>(self) {
        let CfChunk { n, xs, out } = self;
        let m = xs.len().min(out.len()).min(CHUNK);
        let (xs, out) = (&xs[..m], &mut out[..m]);
        let nf = f64::from(n);
        let lo = if n <= 3 { 2.0 } else { 1.0 };
        let in_cf = |x: f64| (x > lo) & (x <= 700.0);
        let mut p = [0.0f64; CHUNK];
        let mut q = [1.0f64; CHUNK];
        let mut xn = [0.0f64; CHUNK];
        let mut depth = [0.0f64; CHUNK];
        let (p, q, xn, depth) = (&mut p[..m], &mut q[..m], &mut xn[..m], &mut depth[..m]);
        let mut dmax = 0.0f64;
        for (((p, xn), d), &x) in p
            .iter_mut()
            .zip(xn.iter_mut())
            .zip(depth.iter_mut())
            .zip(xs)
        {
            // lanes outside the range get depth 0 (no update) and are replaced below
            *d = if in_cf(x) { cf_depth_f(x) } else { 0.0 };
            *xn = x + nf;
            *p = *xn + 2.0 * *d;
            dmax = if *d > dmax { *d } else { dmax };
        }
        if dmax == 0.0 {
            for (o, &x) in out.iter_mut().zip(xs) {
                *o = expn(n, x);
            }
            return;
        }
        let mut kf = dmax;
        while kf >= 1.0 {
            let a = -kf * (nf + kf - 1.0);
            let b2 = 2.0 * (kf - 1.0);
            for (((p, q), &xn), &d) in p
                .iter_mut()
                .zip(q.iter_mut())
                .zip(xn.iter())
                .zip(depth.iter())
            {
                let next = (xn + b2) * *p + a * *q;
                // exact power-of-two rescaling keeps the recurrence in range
                const S: f64 = 1.0 / 1.157_920_892_373_162e77; // 2^-256
                let s = if next.abs() > 1e150 { S } else { 1.0 };
                let on = kf <= d;
                let (np, nq) = (next * s, *p * s);
                *q = if on { nq } else { *q };
                *p = if on { np } else { *p };
            }
            kf -= 1.0;
        }
        for ((o, &x), (&p, &q)) in out.iter_mut().zip(xs).zip(p.iter().zip(q.iter())) {
            *o = if in_cf(x) {
                exp_neg_times(x, q / p)
            } else {
                expn(n, x)
            };
        }
    }
}
