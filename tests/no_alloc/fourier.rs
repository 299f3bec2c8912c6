//! No-allocation checks for `fourier/`.
