//! Double-double ("dd") helpers: error-free transformations (Knuth two-sum,
//! Dekker/Veltkamp product, no FMA needed) and a few compensated
//! operations, shared by `special/` and `radiation/` where a result must be
//! close to correctly rounded. Inputs are assumed well inside the double
//! range (|a| < 2^995 for the products).

/// s + e = a + b exactly (Knuth).
#[inline(always)]
pub(crate) const fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// s + e = a + b exactly, for |a| ≥ |b| (or a = 0).
#[inline(always)]
pub(crate) const fn fast_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// Veltkamp split: a = h + l with h holding the top 26 bits.
#[inline(always)]
pub(crate) const fn split(a: f64) -> (f64, f64) {
    let c = 134_217_729.0 * a;
    let h = c - (c - a);
    (h, a - h)
}

/// p + e = a · b exactly (Dekker).
#[inline(always)]
pub(crate) const fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

/// A double-double number hi + lo with |lo| ≤ ulp(hi)/2.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Dd {
    pub hi: f64,
    pub lo: f64,
}

impl Dd {
    pub const ZERO: Dd = Dd { hi: 0.0, lo: 0.0 };

    #[inline(always)]
    pub const fn new(hi: f64, lo: f64) -> Dd {
        Dd { hi, lo }
    }

    #[inline(always)]
    pub const fn from(a: f64) -> Dd {
        Dd { hi: a, lo: 0.0 }
    }

    /// The dd reciprocal of an exactly representable integer-valued `a`.
    #[inline(always)]
    pub const fn recip(a: f64) -> Dd {
        let hi = 1.0 / a;
        let (p, e) = two_prod(hi, a);
        Dd {
            hi,
            lo: ((1.0 - p) - e) / a,
        }
    }

    #[inline(always)]
    pub const fn add(self, b: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, b.hi);
        let (s, e) = fast_two_sum(s, e + self.lo + b.lo);
        Dd { hi: s, lo: e }
    }

    #[inline(always)]
    pub fn add_d(self, b: f64) -> Dd {
        let (s, e) = two_sum(self.hi, b);
        let (s, e) = fast_two_sum(s, e + self.lo);
        Dd { hi: s, lo: e }
    }

    #[inline(always)]
    pub const fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }

    #[inline(always)]
    pub fn mul_d(self, b: f64) -> Dd {
        let (p, e) = two_prod(self.hi, b);
        let (p, e) = fast_two_sum(p, e + self.lo * b);
        Dd { hi: p, lo: e }
    }

    #[inline(always)]
    pub fn mul(self, b: Dd) -> Dd {
        let (p, e) = two_prod(self.hi, b.hi);
        let (p, e) = fast_two_sum(p, e + (self.hi * b.lo + self.lo * b.hi));
        Dd { hi: p, lo: e }
    }

    #[inline(always)]
    pub fn div_d(self, b: f64) -> Dd {
        let q = self.hi / b;
        let (p, e) = two_prod(q, b);
        let r = ((self.hi - p) - e + self.lo) / b;
        let (q, r) = fast_two_sum(q, r);
        Dd { hi: q, lo: r }
    }

    #[inline(always)]
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }
}

/// ln 2 in three parts: `LN2_HI` has 32 significant bits, so `k · LN2_HI`
/// is exact for |k| < 2^21.
pub(crate) const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000); // 6.93147180369123816490e-1
pub(crate) const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76); // 1.90821492927058770002e-10

/// 1/(2j + 3), j = 0..10: the coefficients of R(z) in `ln_dd`.
const RECIP_ODD: [f64; 10] = {
    let mut c = [0.0; 10];
    let mut j = 0;
    while j < 10 {
        c[j] = 1.0 / (2 * j + 3) as f64;
        j += 1;
    }
    c
};

/// Natural logarithm of a positive finite `x` as a double-double, relative
/// error about 2^-70. Method: x = 2^e m with m ∈ [√½, √2), f = m − 1 exact,
/// ln m = 2 atanh(s) with s = f / (2 + f) in dd, ln m = 2s + 2s³ R(s²).
pub(crate) fn ln_dd(x: f64) -> Dd {
    let mut bits = x.to_bits();
    let mut e: i32 = 0;
    if bits < (1u64 << 52) {
        // subnormal: scale by 2^54
        bits = (x * 18_014_398_509_481_984.0).to_bits();
        e = -54;
    }
    e += ((bits >> 52) as i32) - 1023;
    let mut m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    if m > core::f64::consts::SQRT_2 {
        m *= 0.5;
        e += 1;
    }
    let f = m - 1.0; // exact (Sterbenz)
    let (u_hi, u_lo) = two_sum(2.0, f);
    let s_hi = f / u_hi;
    let (p, pe) = two_prod(s_hi, u_hi);
    let s_lo = ((f - p) - pe - s_hi * u_lo) / u_hi;
    let s2 = s_hi * s_hi;
    // R(z) = Σ z^j / (2j + 3), z = s² ≤ 0.0295; 10 terms reach 2^-60 of R.
    let mut r = 0.0;
    let mut j = 10;
    while j > 0 {
        j -= 1;
        r = r * s2 + RECIP_ODD[j];
    }
    let tail = 2.0 * s_hi * s2 * r;
    let ef = f64::from(e);
    // e·LN2_HI exact; the rest summed in dd.
    let lnm = Dd::new(2.0 * s_hi, 2.0 * s_lo).add_d(tail);
    Dd::new(ef * LN2_HI, ef * LN2_LO).add(lnm)
}
