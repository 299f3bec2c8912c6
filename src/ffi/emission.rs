//! C shims of `emission/`.
