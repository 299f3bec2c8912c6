//! No-allocation checks for `emission/`.
