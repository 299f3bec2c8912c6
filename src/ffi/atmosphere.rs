//! C shims of `atmosphere/`.
