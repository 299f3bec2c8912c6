//! A vectorisable `e^x` for the emission kernels (private).
//!
//! Source: Cody & Waite argument reduction x = n ln2 + r, |r| ≤ ln2/2, with
//! ln2 split in two parts; e^r by its Taylor polynomial to degree 13
//! (truncation < 5e-18 relative) in Estrin's form; 2^n built from the bits.
//! x < −708 is clamped and gives e^(−708) ≈ 3.3e-308 (absolute error below the
//! smallest normal double, irrelevant to every sum it enters; no subnormals). Written with plain arithmetic, bit
//! casts and selects only (no calls, no tables, no integer compares), so the
//! compiler vectorises the loops that call it with baseline SSE2.
//! Domain: x ≤ 0 (the kernels only need e^(−τ/μ)).
//! Tested in tests/emission (unit test against `f64::exp`: ≤ 2 ulp over [−708, 0]).

const LOG2E: f64 = core::f64::consts::LOG2_E;
/// ln 2 rounded to 32 significant bits (n · LN2_HI is exact for |n| < 2^21).
const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
/// ln 2 − LN2_HI.
const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
/// 1.5 · 2^52: adding it rounds to an integer held in the low mantissa bits.
const MAGIC: f64 = 6_755_399_441_055_744.0;
/// Arguments below this are clamped to it (e^CUT ≈ 3.3e-308, no subnormal results).
const CUT: f64 = -708.0;

/// e^x for x ≤ 0 (see the module header).
#[inline(always)]
pub(crate) fn exp_neg(x: f64) -> f64 {
    let xc = if x < CUT { CUT } else { x };
    let t = xc * LOG2E + MAGIC;
    let nf = t - MAGIC;
    let r = (xc - nf * LN2_HI) - nf * LN2_LO;
    // Taylor polynomial of e^r to degree 13 in Estrin's form (short
    // dependency chains: the loops are latency-bound with Horner's form).
    let r2 = r * r;
    let r4 = r2 * r2;
    let r8 = r4 * r4;
    let p01 = 1.0 + r;
    let p23 = 0.5 + r * (1.0 / 6.0);
    let p45 = 1.0 / 24.0 + r * (1.0 / 120.0);
    let p67 = 1.0 / 720.0 + r * (1.0 / 5_040.0);
    let p89 = 1.0 / 40_320.0 + r * (1.0 / 362_880.0);
    let p1011 = 1.0 / 3_628_800.0 + r * (1.0 / 39_916_800.0);
    let p1213 = 1.0 / 479_001_600.0 + r * (1.0 / 6_227_020_800.0);
    let q0 = p01 + p23 * r2;
    let q1 = p45 + p67 * r2;
    let q2 = p89 + p1011 * r2;
    let s0 = q0 + q1 * r4;
    let s1 = q2 + p1213 * r4;
    let p = s0 + s1 * r8;
    // 2^n from the integer held in t's mantissa (n ≥ −1022 after the clamp)
    let k = t.to_bits().wrapping_sub(MAGIC.to_bits());
    p * f64::from_bits(k.wrapping_add(1023) << 52)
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
        assert!(worst <= 2.0, "exp_neg: {worst} ulp");
        assert_eq!(exp_neg(0.0), 1.0);
        for x in [-708.5, -1e300, f64::NEG_INFINITY] {
            let y = exp_neg(x);
            assert!(y.is_normal() && y < 3.4e-308, "{x}: {y}");
        }
    }
}
