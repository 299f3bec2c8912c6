//! A vectorisable `e^x` for the emission kernels (private).
//!
//! Source: Cody & Waite argument reduction x = n ln2 + r, |r| ≤ ln2/2, with
//! ln2 split in two parts; e^r by its Taylor polynomial to degree 13
//! (truncation < 5e-18 relative); 2^n applied in two exact steps so that
//! subnormal results are rounded once. Written with plain arithmetic, bit
//! casts and selects only (no calls, no tables, no integer compares), so the
//! compiler vectorises the loops that call it with baseline SSE2.
//! Domain: x ≤ 0 (the kernels only need e^(−τ/μ)); x < −745.2 gives 0.
//! Tested in tests/emission (against `f64::exp`: ≤ 2 ulp over [−745, 0]).

const LOG2E: f64 = core::f64::consts::LOG2_E;
const LN2_HI: f64 = 6.931_471_803_691_238_164_90e-1;
const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;
/// 1.5 · 2^52: adding it rounds to an integer held in the low mantissa bits.
const MAGIC: f64 = 6_755_399_441_055_744.0;

/// e^x for x ≤ 0 (see the module header).
#[inline(always)]
pub(crate) fn exp_neg(x: f64) -> f64 {
    let xc = if x < -746.0 { -746.0 } else { x };
    let t = xc * LOG2E + MAGIC;
    let nf = t - MAGIC;
    let r = (xc - nf * LN2_HI) - nf * LN2_LO;
    // Taylor polynomial of e^r, Horner form.
    let mut p = 1.0 / 6_227_020_800.0;
    p = p * r + 1.0 / 479_001_600.0;
    p = p * r + 1.0 / 39_916_800.0;
    p = p * r + 1.0 / 3_628_800.0;
    p = p * r + 1.0 / 362_880.0;
    p = p * r + 1.0 / 40_320.0;
    p = p * r + 1.0 / 5_040.0;
    p = p * r + 1.0 / 720.0;
    p = p * r + 1.0 / 120.0;
    p = p * r + 1.0 / 24.0;
    p = p * r + 1.0 / 6.0;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0;
    // 2^n = 2^n1 · 2^n2 with n1 = round(n/2): both factors are normal.
    let n1f = (nf * 0.5 + MAGIC) - MAGIC;
    let n2f = nf - n1f;
    let k1 = (n1f + MAGIC).to_bits().wrapping_sub(MAGIC.to_bits());
    let k2 = (n2f + MAGIC).to_bits().wrapping_sub(MAGIC.to_bits());
    let s1 = f64::from_bits(k1.wrapping_add(1023) << 52);
    let s2 = f64::from_bits(k2.wrapping_add(1023) << 52);
    let y = p * s1 * s2;
    if x < -745.2 {
        0.0
    } else {
        y
    }
}
