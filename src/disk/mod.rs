//! Disk integration of a longitudinally varying planet seen edge-on
//! (Cubillos et al. 2021 §4.1, Eq. disk_flux): a regular latitude–longitude
//! grid whose longitude cells are grouped into slices, each slice one column.
mod columns;
mod grid;
mod integrate;

pub use columns::*;
pub use grid::*;
pub use integrate::*;
