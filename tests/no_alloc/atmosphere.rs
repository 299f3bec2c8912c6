//! No-allocation checks for `atmosphere/`.
