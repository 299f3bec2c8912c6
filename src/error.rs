//! The error type of the safe Rust API. Each variant maps to one status code
//! of the C ABI (`respect_status`, see `src/ffi/mod.rs`).

/// Why a kernel refused its input. Outputs are left untouched whenever a
/// kernel returns an error.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Error {
    /// A length is zero, too small, or inconsistent with another length.
    BadLength,
    /// NaN or ±inf where a finite value is required.
    NonFinite,
    /// A finite value outside the domain of the kernel (T ≤ 0, μ ∉ (0, 1], p1 > p3, …).
    Domain,
    /// A map inversion needs an odd harmonic k ≥ 3, which is in the nullspace
    /// of edge-on disk integration (transfer factor T_k = 0).
    Nullspace,
    /// A least-squares design matrix is singular (e.g. all phases equal).
    Singular,
    /// A grid that must be strictly monotonic is not (pressure, altitude, τ).
    NotMonotonic,
    /// A covariance matrix is not symmetric positive semi-definite.
    NotPositiveSemidefinite,
    /// An enumerated option (scheme, mode) has an unknown value.
    BadOption,
}

/// `core::result::Result` specialised to [`Error`].
pub type Result<T> = core::result::Result<T, Error>;

impl Error {
    /// A static description of the error (the same text as `respect_status_message`).
    pub const fn message(self) -> &'static str {
        match self {
            Error::BadLength => "a length is zero, too small or inconsistent",
            Error::NonFinite => "an input is NaN or infinite",
            Error::Domain => "an input is outside the domain of the kernel",
            Error::Nullspace => "odd harmonic k >= 3 is in the nullspace of disk integration",
            Error::Singular => "the least-squares problem is singular",
            Error::NotMonotonic => "a grid that must be strictly monotonic is not",
            Error::NotPositiveSemidefinite => {
                "a covariance matrix is not symmetric positive semi-definite"
            }
            Error::BadOption => "an enumerated option has an unknown value",
        }
    }
}

impl core::fmt::Display for Error {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.message())
    }
}

#[cfg(feature = "std")]
impl std::error::Error for Error {}

/// Checks that every value of `xs` is finite.
pub(crate) fn ensure_finite(xs: &[f64]) -> Result<()> {
    // a branch-free fold (vectorises; valid input is read to the end anyway)
    if xs.iter().fold(true, |ok, x| ok & x.is_finite()) {
        Ok(())
    } else {
        Err(Error::NonFinite)
    }
}

/// Checks that `xs` is strictly increasing.
pub(crate) fn ensure_increasing(xs: &[f64]) -> Result<()> {
    let ok = xs
        .iter()
        .zip(xs.iter().skip(1))
        .fold(true, |ok, (a, b)| ok & (a < b));
    if ok {
        Ok(())
    } else {
        Err(Error::NotMonotonic)
    }
}

/// Checks `got == want`.
pub(crate) fn ensure_len(got: usize, want: usize) -> Result<()> {
    if got == want {
        Ok(())
    } else {
        Err(Error::BadLength)
    }
}
