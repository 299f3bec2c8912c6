//! Single-column emission: optical depth, intensity, hemispheric flux.
