//! No-allocation checks for `disk/`.
