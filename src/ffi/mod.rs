//! The C ABI: status codes, version, the panic guard and the pointer helpers
//! every entry point uses. One file per domain mirrors `src/`.
//!
//! Conventions (see `include/respect.h` and DESIGN.md):
//! - every fallible function returns [`respect_status`] and writes its results
//!   through caller-owned pointers, only on success;
//! - every pointer is followed by its length; a NULL pointer, a misaligned
//!   pointer, a zero or inconsistent length, NaN/inf and out-of-domain values
//!   each return their own status;
//! - output buffers must not overlap input buffers
//!   ([`respect_status::RESPECT_ERR_OVERLAP`] otherwise);
//! - in `std` builds every entry point runs inside `catch_unwind`, so no panic
//!   crosses the boundary ([`respect_status::RESPECT_ERR_PANIC`]).
#![allow(non_camel_case_types)]

use core::ffi::c_char;

use crate::Error;

mod atmosphere;
mod disk;
mod emission;
mod fourier;
mod radiation;
mod special;

pub use atmosphere::*;
pub use disk::*;
pub use emission::*;
pub use fourier::*;
pub use radiation::*;
pub use special::*;

/// Major version of the library (matches `respect_version()`).
pub const RESPECT_VERSION_MAJOR: u32 = 0;
/// Minor version of the library.
pub const RESPECT_VERSION_MINOR: u32 = 1;
/// Patch version of the library.
pub const RESPECT_VERSION_PATCH: u32 = 0;

/// Status of a fallible entry point. Values are explicit and never reused.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum respect_status {
    /// Success: the outputs were written.
    RESPECT_OK = 0,
    /// A required pointer is NULL.
    RESPECT_ERR_NULL_POINTER = 1,
    /// A length is zero, too small, or inconsistent with another length.
    RESPECT_ERR_BAD_LENGTH = 2,
    /// NaN or ±inf where a finite value is required.
    RESPECT_ERR_NON_FINITE = 3,
    /// A finite value outside the domain of the kernel.
    RESPECT_ERR_DOMAIN = 4,
    /// An odd harmonic k ≥ 3 in a map inversion (nullspace of disk integration).
    RESPECT_ERR_NULLSPACE = 5,
    /// A singular least-squares problem.
    RESPECT_ERR_SINGULAR = 6,
    /// A Rust panic was caught at the boundary (a bug: please report it).
    RESPECT_ERR_PANIC = 7,
    /// A grid that must be strictly monotonic is not.
    RESPECT_ERR_NOT_MONOTONIC = 8,
    /// A covariance matrix is not symmetric positive semi-definite.
    RESPECT_ERR_NOT_PSD = 9,
    /// An enumerated option (scheme, mode) has an unknown value.
    RESPECT_ERR_BAD_OPTION = 10,
    /// A pointer is not aligned for its element type.
    RESPECT_ERR_MISALIGNED = 11,
    /// An output buffer overlaps an input buffer.
    RESPECT_ERR_OVERLAP = 12,
}

use respect_status::*;

impl From<Error> for respect_status {
    fn from(e: Error) -> Self {
        match e {
            Error::BadLength => RESPECT_ERR_BAD_LENGTH,
            Error::NonFinite => RESPECT_ERR_NON_FINITE,
            Error::Domain => RESPECT_ERR_DOMAIN,
            Error::Nullspace => RESPECT_ERR_NULLSPACE,
            Error::Singular => RESPECT_ERR_SINGULAR,
            Error::NotMonotonic => RESPECT_ERR_NOT_MONOTONIC,
            Error::NotPositiveSemidefinite => RESPECT_ERR_NOT_PSD,
            Error::BadOption => RESPECT_ERR_BAD_OPTION,
        }
    }
}

/// A static, NUL-terminated description of a status value. Unknown values
/// give "unknown status". The string must not be freed.
#[no_mangle]
pub extern "C" fn respect_status_message(status: i32) -> *const c_char {
    let s: &'static core::ffi::CStr = match status {
        0 => c"success",
        1 => c"a required pointer is NULL",
        2 => c"a length is zero, too small or inconsistent",
        3 => c"an input is NaN or infinite",
        4 => c"an input is outside the domain of the kernel",
        5 => c"odd harmonic k >= 3 is in the nullspace of disk integration",
        6 => c"the least-squares problem is singular",
        7 => c"a Rust panic was caught at the C boundary (a bug in respect)",
        8 => c"a grid that must be strictly monotonic is not",
        9 => c"a covariance matrix is not symmetric positive semi-definite",
        10 => c"an enumerated option has an unknown value",
        11 => c"a pointer is not aligned for its element type",
        12 => c"an output buffer overlaps an input buffer",
        _ => c"unknown status",
    };
    s.as_ptr()
}

/// The library version as a static, NUL-terminated string "MAJOR.MINOR.PATCH".
#[no_mangle]
pub extern "C" fn respect_version() -> *const c_char {
    c"0.1.0".as_ptr()
}

/// Result type of the shim: the error side is already a status.
pub(crate) type FfiResult<T> = core::result::Result<T, respect_status>;

impl From<respect_status> for FfiResult<()> {
    fn from(s: respect_status) -> Self {
        match s {
            RESPECT_OK => Ok(()),
            e => Err(e),
        }
    }
}

/// Runs the body of an entry point; in `std` builds a panic becomes
/// `RESPECT_ERR_PANIC` instead of unwinding into C.
pub(crate) fn guard<F: FnOnce() -> FfiResult<()>>(body: F) -> respect_status {
    #[cfg(feature = "std")]
    let r = match std::panic::catch_unwind(std::panic::AssertUnwindSafe(body)) {
        Ok(r) => r,
        Err(_) => return RESPECT_ERR_PANIC,
    };
    #[cfg(not(feature = "std"))]
    let r = body();
    match r {
        Ok(()) => RESPECT_OK,
        Err(s) => s,
    }
}

/// Converts a kernel result into the shim's result type.
pub(crate) fn status<T>(r: crate::Result<T>) -> FfiResult<T> {
    r.map_err(respect_status::from)
}

/// `n` must be at least `min`.
pub(crate) fn at_least(n: usize, min: usize) -> FfiResult<usize> {
    if n >= min {
        Ok(n)
    } else {
        Err(RESPECT_ERR_BAD_LENGTH)
    }
}

/// `a * b` as a length, `RESPECT_ERR_BAD_LENGTH` on overflow.
pub(crate) fn checked_len(a: usize, b: usize) -> FfiResult<usize> {
    a.checked_mul(b).ok_or(RESPECT_ERR_BAD_LENGTH)
}

fn check_ptr<T>(p: *const T, n: usize) -> FfiResult<()> {
    if p.is_null() {
        return Err(RESPECT_ERR_NULL_POINTER);
    }
    if !(p as usize).is_multiple_of(core::mem::align_of::<T>()) {
        return Err(RESPECT_ERR_MISALIGNED);
    }
    match n.checked_mul(core::mem::size_of::<T>()) {
        Some(bytes) if bytes <= isize::MAX as usize => Ok(()),
        _ => Err(RESPECT_ERR_BAD_LENGTH),
    }
}

/// Borrows `n` elements at `p` as an input slice.
///
/// # Safety
/// If `p` is not NULL it must point to `n` readable, initialised elements that
/// stay valid and unmodified for `'a`.
pub(crate) unsafe fn input<'a, T>(p: *const T, n: usize) -> FfiResult<&'a [T]> {
    check_ptr(p, n)?;
    // SAFETY: non-null, aligned, size checked; validity is the caller's contract.
    Ok(unsafe { core::slice::from_raw_parts(p, n) })
}

/// Borrows `n` elements at `p` as an output slice, after checking that it
/// overlaps none of `inputs`.
///
/// # Safety
/// If `p` is not NULL it must point to `n` writable elements, valid for `'a`
/// and not accessed through any other pointer meanwhile.
pub(crate) unsafe fn output<'a, T>(p: *mut T, n: usize, inputs: &[&[T]]) -> FfiResult<&'a mut [T]> {
    check_ptr(p as *const T, n)?;
    let lo = p as usize;
    let hi = lo + n * core::mem::size_of::<T>();
    for s in inputs {
        let a = s.as_ptr() as usize;
        let b = a + core::mem::size_of_val(*s);
        if lo < b && a < hi {
            return Err(RESPECT_ERR_OVERLAP);
        }
    }
    // SAFETY: non-null, aligned, size checked, disjoint from the inputs;
    // validity and exclusivity are the caller's contract.
    Ok(unsafe { core::slice::from_raw_parts_mut(p, n) })
}

/// An optional input: NULL gives `None`.
///
/// # Safety
/// As [`input`] when `p` is not NULL.
pub(crate) unsafe fn optional<'a, T>(p: *const T, n: usize) -> FfiResult<Option<&'a [T]>> {
    if p.is_null() {
        Ok(None)
    } else {
        // SAFETY: forwarded contract.
        unsafe { input(p, n) }.map(Some)
    }
}
