//! A vectorisable `e^x` for x ≤ 0, shared by the emission kernels and the
//! fast E₁, E₂, E₃ (crate-private).
//!
//! Source: Cody & Waite argument reduction x = n ln2 + r, |r| ≤ ln2/2, with
//! ln2 split in two parts; e^r = 1 + s, s = r + r² P(r) with P of degree 9
//! (the degree-11 near-minimax polynomial of e^r, a Chebyshev interpolant,
//! 8.5e-18 relative) in Estrin's form, so that the only rounding at the
//! scale of the result is the last addition 1 + s; 2^n built from the bits.
//! x < −708 is clamped and gives e^(−708) ≈ 3.3e-308 (absolute error below the
//! smallest normal double, irrelevant to every sum it enters; no subnormals). Written with plain arithmetic, bit
//! casts and selects only (no calls, no tables, no integer compares), so the
//! compiler vectorises the loops that call it with baseline SSE2.
//! Domain: x ≤ 0 (the kernels only need e^(−τ/μ) and e^(−x) of E_n).
//! Tested below against `f64::exp` (≤ 1 ulp over [−708, 0], 200,001 points)
//! and through E_n against 50-digit mpmath (tests/special).

const LOG2E: f64 = core::f64::consts::LOG2_E;
/// ln 2 rounded to 32 significant bits (n · LN2_HI is exact for |n| < 2^21).
const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
/// ln 2 − LN2_HI.
const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
/// 1.5 · 2^52: adding it rounds to an integer held in the low mantissa bits.
const MAGIC: f64 = 6_755_399_441_055_744.0;
/// Arguments below this are clamped to it (e^CUT ≈ 3.3e-308, no subnormal results).
const CUT: f64 = -708.0;

/// Coefficients A2..A11 of e^r: the degree-11 interpolant of e^r = 1 + r q(r)
/// at the Chebyshev nodes of |r| ≤ 1.0001 ln2/2 (mpmath, 40 digits), rounded;
/// generator: scripts/exp_coefficients.py.
const A: [f64; 10] = [
    0.500_000_000_000_000_6,
    0.166_666_666_666_666_7,
    0.041_666_666_666_573_066,
    0.008_333_333_333_326_136,
    0.001_388_888_893_251_478,
    0.000_198_412_698_748_206_27,
    2.480_150_431_378_554e-5,
    2.755_725_540_020_642_2e-6,
    2.762_637_106_569_635_4e-7,
    2.510_521_700_472_074_5e-8,
];

/// (2^n, s) with e^x = 2^n (1 + s), |s| ≤ 0.415, for x ≤ 0 (clamped at −708).
#[inline(always)]
fn exp_parts(x: f64) -> (f64, f64) {
    let xc = if x < CUT { CUT } else { x };
    let t = xc * LOG2E + MAGIC;
    let nf = t - MAGIC;
    let r = (xc - nf * LN2_HI) - nf * LN2_LO;
    // s = e^r − 1 = r + r² (A2 + A3 r + … + A11 r⁹) (near-minimax on
    // |r| ≤ ln2/2, relative error 8.5e-18) with P in Estrin's form: short
    // dependency chains, since the loops are latency- and port-bound.
    let s = expm1_reduced(r);
    // 2^n from the integer held in t's mantissa (n ≥ −1022 after the clamp)
    let k = t.to_bits().wrapping_sub(MAGIC.to_bits());
    (f64::from_bits(k.wrapping_add(1023) << 52), s)
}

/// e^(x_hi + x_lo) − 1 for 0.5 ≤ x_hi < 709 and |x_lo| ≤ ulp(x_hi) (a
/// double-double argument), as (2^n − 1) + 2^n s with the reduction
/// r = (x_hi − n·ln2_hi) + (x_lo − n·ln2_lo) and e^r = 1 + s as in
/// [`exp_neg`]: 2^n − 1 and 2^n s are exact (1 ≤ n ≤ 1023), so the result
/// is rounded once at its own scale (≤ 1.5 ulp; used by the Planck rows).
#[inline(always)]
pub(crate) fn expm1_pos_dd(x_hi: f64, x_lo: f64) -> f64 {
    let t = x_hi * LOG2E + MAGIC;
    let nf = t - MAGIC;
    let r = (x_hi - nf * LN2_HI) + (x_lo - nf * LN2_LO);
    let s = expm1_reduced(r);
    let k = t.to_bits().wrapping_sub(MAGIC.to_bits());
    let two_n = f64::from_bits(k.wrapping_add(1023) << 52);
    (two_n - 1.0) + two_n * s
}

/// e^r − 1 for |r| ≤ ln2/2 (+ rounding): r + r² P(r), P in Estrin's form.
#[inline(always)]
fn expm1_reduced(r: f64) -> f64 {
    let r2 = r * r;
    let r4 = r2 * r2;
    let r8 = r4 * r4;
    let p01 = A[0] + r * A[1];
    let p23 = A[2] + r * A[3];
    let p45 = A[4] + r * A[5];
    let p67 = A[6] + r * A[7];
    let p89 = A[8] + r * A[9];
    let q0 = p01 + p23 * r2;
    let q1 = p45 + p67 * r2;
    let p = (q0 + q1 * r4) + p89 * r8;
    r + r2 * p
}

/// e^x for x ≤ 0 (see the module header).
#[inline(always)]
pub(crate) fn exp_neg(x: f64) -> f64 {
    let (two_n, s) = exp_parts(x);
    (1.0 + s) * two_n
}

/// (e^x, 1 − e^x) for x ≤ 0: the second as (1 − 2^n) − 2^n s, exact but for
/// the rounding of s and of the last operations (no cancellation as x → 0,
/// where it is −s = −expm1(x) to ~1 ulp). Both 1 − 2^n and 2^n s are exact
/// in double for n ≥ −52.
#[inline(always)]
pub(crate) fn exp_neg_and_one_minus(x: f64) -> (f64, f64) {
    let (two_n, s) = exp_parts(x);
    ((1.0 + s) * two_n, (1.0 - two_n) - two_n * s)
}

#[cfg(all(test, feature = "std"))]
mod tests {
    use super::exp_neg;

    #[test]
    fn close_to_std_exp() {
        let mut worst = 0f64;
        let n = 200_000;
        for i in 0..=n {
            let x = -708.0 * (i as f64 / n as f64).powi(3);
            let (got, want) = (exp_neg(x), x.exp());
            let ulp = f64::EPSILON * want;
            worst = worst.max((got - want).abs() / ulp);
        }
        println!("exp_neg: max {worst:.3} ulp (of f64::EPSILON · e^x) vs f64::exp");
        assert!(worst <= 1.0, "exp_neg: {worst} ulp");
        assert_eq!(exp_neg(0.0), 1.0);
        // 1 − e^x against −expm1 from std (relative, in units of EPSILON)
        let mut worst1 = 0f64;
        for i in 1..=n {
            let x = -40.0 * (i as f64 / n as f64).powi(6);
            let (e, om) = super::exp_neg_and_one_minus(x);
            assert_eq!(e.to_bits(), exp_neg(x).to_bits());
            let want = -x.exp_m1();
            worst1 = worst1.max(((om - want) / want).abs() / f64::EPSILON);
        }
        println!("1 - e^x: max {worst1:.3} (relative, units of EPSILON) vs -f64::exp_m1");
        assert!(worst1 <= 1.0, "1 - e^x: {worst1}");
        for x in [-708.5, -1e300, f64::NEG_INFINITY] {
            let y = exp_neg(x);
            assert!(y.is_normal() && y < 3.4e-308, "{x}: {y}");
        }
    }
}
