//! C shims of `fourier/`.
