//! Runtime SIMD dispatch: the crate's single exception to `#![deny(unsafe_code)]`
//! outside `src/ffi/`.
//!
//! The default x86_64 target enables only SSE2. The hot kernels (intensity,
//! optical depth, Planck 2-D rows, the continued fraction of E_n arrays) are written once as
//! `#[inline(always)]` bodies behind the (private) `Kernel` trait; `dispatch` runs a
//! body inside one of three instantiations:
//! - [`SimdLevel::Avx512`]: `#[target_feature(enable = "avx512f,avx512dq,avx512vl,avx512bw,avx2,fma")]`;
//! - [`SimdLevel::Avx2`]: `#[target_feature(enable = "avx2,fma")]`;
//! - [`SimdLevel::Portable`]: the plain build (SSE2 on x86_64, whatever the
//!   target has elsewhere, and always in `no_std` builds, which cannot detect).
//!
//! The level is chosen once per process by `is_x86_feature_detected!` (std
//! only; no allocation) and can be capped per thread by [`with_level`] (tests
//! and benchmarks compare the levels with it). Rust never contracts `a * b + c`
//! into an FMA by itself, so a body that uses no explicit `mul_add` gives
//! bit-identical results at every level; the one FMA use, `two_prod`, is an
//! exact product and so bitwise equal to Dekker's (tested in tests/simd:
//! intensity, flux, optical depth, Planck 2-D and `expn_array` are the same
//! bits at every level available on the machine).
//!
//! One kernel needs what the auto-vectoriser will not emit (LLVM's x86 cost
//! model prefers scalar loads to gathers): `table_horner`, the polynomial
//! of a per-lane table row of the fast E₁/E₂/E₃, with explicit AVX-512/AVX2
//! gathers (`core::arch`), the same operations in the same order as the
//! scalar form, hence the same bits.
//!
//! `unsafe` here: calling a `#[target_feature]` function from a context
//! without those features (each call is preceded by the check that the CPU has
//! them), and the gather intrinsics, whose row indices are masked to the
//! table's 128 rows and whose lanes are within the slices (SAFETY comments
//! below). Nothing else in the crate is `unsafe` outside `src/ffi/`.

/// An instruction-set level of the dispatched kernels (ordered: higher is wider).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum SimdLevel {
    /// The build's own target features (SSE2 on x86_64); the `no_std` path.
    Portable = 0,
    /// AVX2 + FMA (256-bit vectors).
    Avx2 = 1,
    /// AVX-512 F/DQ/VL/BW (512-bit vectors).
    Avx512 = 2,
}

impl SimdLevel {
    /// All levels, lowest first.
    pub const ALL: [SimdLevel; 3] = [SimdLevel::Portable, SimdLevel::Avx2, SimdLevel::Avx512];

    #[cfg_attr(not(all(feature = "std", target_arch = "x86_64")), allow(dead_code))]
    fn from_u8(v: u8) -> SimdLevel {
        match v {
            2 => SimdLevel::Avx512,
            1 => SimdLevel::Avx2,
            _ => SimdLevel::Portable,
        }
    }

    /// Lower-case name (`"portable"`, `"avx2"`, `"avx512"`).
    ///
    /// ```
    /// assert_eq!(respect::simd::SimdLevel::Avx2.name(), "avx2");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            SimdLevel::Portable => "portable",
            SimdLevel::Avx2 => "avx2",
            SimdLevel::Avx512 => "avx512",
        }
    }
}

/// A kernel body instantiated per level: `run` must be `#[inline(always)]` so
/// that it is compiled inside each `#[target_feature]` wrapper. `FMA` is true
/// in the AVX2 and AVX-512 instantiations: a body may then use [`two_prod`]
/// (bitwise equal to Dekker's product either way).
pub(crate) trait Kernel {
    /// What the kernel returns.
    type Output;
    /// The body.
    fn run<const FMA: bool>(self) -> Self::Output;
}

/// p + e = a · b exactly: one fused multiply-add when `FMA` (the hardware
/// instruction inside the AVX2/AVX-512 instantiations), else Dekker's
/// product (`special::dd::two_prod`). Both give the exact error term, so the
/// two forms return the same bits (for |a|, |b| < 2^995 and no underflow, the
/// range of dd.rs).
#[inline(always)]
pub(crate) fn two_prod<const FMA: bool>(a: f64, b: f64) -> (f64, f64) {
    if FMA {
        let p = a * b;
        (p, fused(a, b, -p))
    } else {
        crate::special::dd::two_prod(a, b)
    }
}

/// √x, correctly rounded: `f64::sqrt` (the vectorisable LLVM intrinsic) with
/// std, `libm::sqrt` without; the same bits either way (IEEE 754).
#[inline(always)]
pub(crate) fn sqrt(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.sqrt()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::sqrt(x)
    }
}

/// a · b + c rounded once (only reached where the FMA instruction is enabled).
#[inline(always)]
fn fused(a: f64, b: f64, c: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        a.mul_add(b, c)
    }
    #[cfg(not(feature = "std"))]
    {
        libm::fma(a, b, c)
    }
}

#[cfg(all(feature = "std", target_arch = "x86_64"))]
mod imp {
    use super::{Kernel, SimdLevel, ROW};
    use core::cell::Cell;
    use core::sync::atomic::{AtomicU8, Ordering};

    const UNKNOWN: u8 = u8::MAX;
    static DETECTED: AtomicU8 = AtomicU8::new(UNKNOWN);

    std::thread_local! {
        static CAP: Cell<u8> = const { Cell::new(SimdLevel::Avx512 as u8) };
    }

    fn cpu() -> SimdLevel {
        let avx2 = std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma");
        let avx512 = avx2
            && std::is_x86_feature_detected!("avx512f")
            && std::is_x86_feature_detected!("avx512dq")
            && std::is_x86_feature_detected!("avx512vl")
            && std::is_x86_feature_detected!("avx512bw");
        if avx512 {
            SimdLevel::Avx512
        } else if avx2 {
            SimdLevel::Avx2
        } else {
            SimdLevel::Portable
        }
    }

    pub(super) fn detected() -> SimdLevel {
        let v = DETECTED.load(Ordering::Relaxed);
        if v != UNKNOWN {
            return SimdLevel::from_u8(v);
        }
        let level = cpu();
        DETECTED.store(level as u8, Ordering::Relaxed);
        level
    }

    pub(super) fn active() -> SimdLevel {
        detected().min(SimdLevel::from_u8(CAP.with(Cell::get)))
    }

    pub(super) fn with_level<R>(level: SimdLevel, f: impl FnOnce() -> R) -> R {
        struct Restore(u8);
        impl Drop for Restore {
            fn drop(&mut self) {
                CAP.with(|c| c.set(self.0));
            }
        }
        let _restore = Restore(CAP.with(|c| c.replace(level as u8)));
        f()
    }

    #[target_feature(enable = "avx512f,avx512dq,avx512vl,avx512bw,avx2,fma")]
    fn run_avx512<K: Kernel>(k: K) -> K::Output {
        k.run::<true>()
    }

    #[target_feature(enable = "avx2,fma")]
    fn run_avx2<K: Kernel>(k: K) -> K::Output {
        k.run::<true>()
    }

    pub(super) fn table_horner(tab: &[[f64; ROW]; 128], j: &[u32], u: &[f64], out: &mut [f64]) {
        match active() {
            // SAFETY: Avx512 is active only when avx512f (and the rest) were detected.
            SimdLevel::Avx512 => unsafe { super::gather::horner_avx512(tab, j, u, out) },
            // SAFETY: Avx2 is active only when avx2 and fma were detected.
            SimdLevel::Avx2 => unsafe { super::gather::horner_avx2(tab, j, u, out) },
            SimdLevel::Portable => super::table_horner_scalar(tab, j, u, out),
        }
    }

    #[inline]
    pub(super) fn dispatch<K: Kernel>(k: K) -> K::Output {
        match active() {
            // SAFETY: active() ≤ detected(), and detected() is Avx512 only when
            // is_x86_feature_detected! reported avx512f, avx512dq, avx512vl,
            // avx512bw, avx2 and fma on this CPU.
            SimdLevel::Avx512 => unsafe { run_avx512(k) },
            // SAFETY: Avx2 is selected only when avx2 and fma were detected.
            SimdLevel::Avx2 => unsafe { run_avx2(k) },
            SimdLevel::Portable => k.run::<false>(),
        }
    }
}

#[cfg(not(all(feature = "std", target_arch = "x86_64")))]
mod imp {
    use super::{Kernel, SimdLevel, ROW};

    pub(super) fn table_horner(tab: &[[f64; ROW]; 128], j: &[u32], u: &[f64], out: &mut [f64]) {
        super::table_horner_scalar(tab, j, u, out)
    }

    pub(super) fn detected() -> SimdLevel {
        SimdLevel::Portable
    }

    pub(super) fn active() -> SimdLevel {
        SimdLevel::Portable
    }

    pub(super) fn with_level<R>(_level: SimdLevel, f: impl FnOnce() -> R) -> R {
        f()
    }

    #[inline(always)]
    pub(super) fn dispatch<K: Kernel>(k: K) -> K::Output {
        k.run::<false>()
    }
}

/// Runs a kernel body at the active level.
#[inline]
pub(crate) fn dispatch<K: Kernel>(k: K) -> K::Output {
    imp::dispatch(k)
}

/// The highest level this CPU supports; always
/// `Portable` without `std` or off x86_64.
///
/// ```
/// let l = respect::simd::detected();
/// assert!(l >= respect::simd::SimdLevel::Portable);
/// ```
pub fn detected() -> SimdLevel {
    imp::detected()
}

/// The level the kernels use in this thread now (≤ [`detected`]).
///
/// ```
/// assert!(respect::simd::active() <= respect::simd::detected());
/// ```
pub fn active() -> SimdLevel {
    imp::active()
}

/// The levels this CPU can run, lowest first (`Portable` always included).
///
/// ```
/// assert_eq!(respect::simd::available()[0], respect::simd::SimdLevel::Portable);
/// ```
pub fn available() -> &'static [SimdLevel] {
    &SimdLevel::ALL[..=detected() as usize]
}

/// Runs `f` with the kernels of this thread capped at `level` (never above
/// [`detected`]); the previous cap is restored afterwards, also on panic.
/// Without `std` it only runs `f`.
///
/// ```
/// use respect::simd::{active, with_level, SimdLevel};
/// assert_eq!(with_level(SimdLevel::Portable, active), SimdLevel::Portable);
/// ```
pub fn with_level<R>(level: SimdLevel, f: impl FnOnce() -> R) -> R {
    imp::with_level(level, f)
}

/// `y[i] += a · x[i]` (plain multiply and add: the same bits at every level)
/// at the active SIMD level; the disk integration's wavelength loops.
pub(crate) fn axpy(a: f64, x: &[f64], y: &mut [f64]) {
    dispatch(Axpy { a, x, y });
}

struct Axpy<'a> {
    a: f64,
    x: &'a [f64],
    y: &'a mut [f64],
}

impl Kernel for Axpy<'_> {
    type Output = ();
    #[inline(always)]
    fn run<const FMA: bool>(self) {
        for (y, &x) in self.y.iter_mut().zip(self.x) {
            *y += self.a * x;
        }
    }
}

/// Columns of a fast-E_n table row: 12 polynomial coefficients (u⁰ … u¹¹)
/// and the low part of the constant term.
pub(crate) const ROW: usize = 13;

/// `out[i] = row[0] + (row[12] + u·(row[1] + u·(… + u·row[11])))` with
/// `row = tab[j[i] & 127]` and `u = u[i]`, for i < min of the lengths: the
/// per-lane table polynomial of `special::expint_low_order` (plain multiplies and
/// adds in that order at every level, so the bits of the scalar form).
pub(crate) fn table_horner(tab: &[[f64; ROW]; 128], j: &[u32], u: &[f64], out: &mut [f64]) {
    let n = j.len().min(u.len()).min(out.len());
    let (j, u, out) = (&j[..n], &u[..n], &mut out[..n]);
    imp::table_horner(tab, j, u, out);
}

/// The scalar form of [`table_horner`] for one lane.
#[inline(always)]
pub(crate) fn row_horner(row: &[f64; ROW], u: f64) -> f64 {
    let p = row[11] * u + row[10];
    let p = p * u + row[9];
    let p = p * u + row[8];
    let p = p * u + row[7];
    let p = p * u + row[6];
    let p = p * u + row[5];
    let p = p * u + row[4];
    let p = p * u + row[3];
    let p = p * u + row[2];
    let p = p * u + row[1];
    row[0] + (row[12] + p * u)
}

fn table_horner_scalar(tab: &[[f64; ROW]; 128], j: &[u32], u: &[f64], out: &mut [f64]) {
    for ((o, &ji), &ui) in out.iter_mut().zip(j).zip(u) {
        *o = row_horner(&tab[(ji & 127) as usize], ui);
    }
}

/// The gathers of [`table_horner`] (x86_64 with std only).
#[cfg(all(feature = "std", target_arch = "x86_64"))]
mod gather {
    use super::ROW;
    use core::arch::x86_64::*;

    /// AVX-512: 8 lanes per step; the tail by the scalar form.
    ///
    /// Safety: the CPU must have avx512f; `j`, `u`, `out` have equal lengths.
    #[target_feature(enable = "avx512f,avx512dq,avx512vl,avx512bw,avx2,fma")]
    pub(super) unsafe fn horner_avx512(
        tab: &[[f64; ROW]; 128],
        j: &[u32],
        u: &[f64],
        out: &mut [f64],
    ) {
        let base = tab.as_ptr() as *const f64;
        let n = out.len();
        let mut i = 0;
        while i + 8 <= n {
            // SAFETY: lanes i..i+8 are within the three slices (i + 8 ≤ n, equal
            // lengths); every row offset (j & 127)·ROW + k, k < ROW, is within
            // the 128·ROW doubles of `tab`.
            unsafe {
                let ji = _mm256_loadu_si256(j.as_ptr().add(i) as *const __m256i);
                let ji = _mm256_and_si256(ji, _mm256_set1_epi32(127));
                let off = _mm256_mullo_epi32(ji, _mm256_set1_epi32(ROW as i32));
                let uv = _mm512_loadu_pd(u.as_ptr().add(i));
                macro_rules! g {
                    ($k:expr) => {
                        _mm512_i32gather_pd::<8>(off, base.add($k))
                    };
                }
                let mut p = _mm512_add_pd(_mm512_mul_pd(g!(11), uv), g!(10));
                for k in (1..10).rev() {
                    p = _mm512_add_pd(_mm512_mul_pd(p, uv), g!(k));
                }
                let r = _mm512_add_pd(g!(0), _mm512_add_pd(g!(12), _mm512_mul_pd(p, uv)));
                _mm512_storeu_pd(out.as_mut_ptr().add(i), r);
            }
            i += 8;
        }
        super::table_horner_scalar(tab, &j[i..], &u[i..], &mut out[i..]);
    }

    /// AVX2: 4 lanes per step; the tail by the scalar form.
    ///
    /// Safety: the CPU must have avx2; `j`, `u`, `out` have equal lengths.
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn horner_avx2(
        tab: &[[f64; ROW]; 128],
        j: &[u32],
        u: &[f64],
        out: &mut [f64],
    ) {
        let base = tab.as_ptr() as *const f64;
        let n = out.len();
        let mut i = 0;
        while i + 4 <= n {
            // SAFETY: as in horner_avx512, with 4 lanes.
            unsafe {
                let ji = _mm_loadu_si128(j.as_ptr().add(i) as *const __m128i);
                let ji = _mm_and_si128(ji, _mm_set1_epi32(127));
                let off = _mm_mullo_epi32(ji, _mm_set1_epi32(ROW as i32));
                let uv = _mm256_loadu_pd(u.as_ptr().add(i));
                macro_rules! g {
                    ($k:expr) => {
                        _mm256_i32gather_pd::<8>(base.add($k), off)
                    };
                }
                let mut p = _mm256_add_pd(_mm256_mul_pd(g!(11), uv), g!(10));
                for k in (1..10).rev() {
                    p = _mm256_add_pd(_mm256_mul_pd(p, uv), g!(k));
                }
                let r = _mm256_add_pd(g!(0), _mm256_add_pd(g!(12), _mm256_mul_pd(p, uv)));
                _mm256_storeu_pd(out.as_mut_ptr().add(i), r);
            }
            i += 4;
        }
        super::table_horner_scalar(tab, &j[i..], &u[i..], &mut out[i..]);
    }
}
