//! C shims of `disk/`.
