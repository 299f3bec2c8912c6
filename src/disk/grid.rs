//! The latitude–longitude grid of disk integration and its geometry.
//!
//! Source: Cubillos et al. (2021) §4.1, Eq. (disk_flux), after Blecic et al.
//! (2017): F(ξ) = Σ_cells I(μ) μ ΔA over the visible cells (μ > 0), with
//! ΔA = Δlon (sin lat_hi − sin lat_lo) (the paper writes it with colatitude θ:
//! sin θ Δθ Δφ) and μ = cos(lat) cos(lon − lon_obs) at the cell centre.
//! The planet has unit radius, so a uniform intensity I gives F → π I as the
//! grid is refined (second order in the cell size; tests/disk shows it).
//!
//! Conventions:
//! - latitude cells i = 0..nlat span [−π/2, π/2] uniformly;
//! - longitude cells j = 0..nlon span [−π − π/nslice, π − π/nslice) uniformly,
//!   and cell j belongs to slice s = ⌊j / (nlon/nslice)⌋, so slice s is
//!   centred at longitude −π + 2π s / nslice: slice 0 at the anti-stellar
//!   point, slice nslice/2 at the sub-stellar point (longitude 0, eastward
//!   positive). `nlon` must be a multiple of `nslice`.
//! - the sub-observer longitude at orbital phase p (0 transit, 0.5 eclipse) is
//!   lon_obs = π − 2π p.
//! - rows i and nlat − 1 − i are mirror images (north–south symmetry): only
//!   the northern half is evaluated, with weight 2.

use core::f64::consts::PI;

use crate::{Error, Result};

/// A regular latitude–longitude grid over the whole planet.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DiskGrid {
    /// Number of latitude cells (≥ 1).
    pub nlat: usize,
    /// Number of longitude cells (≥ 1, a multiple of the slice count).
    pub nlon: usize,
}

/// The paper's grid: 32 latitudes × 64 longitudes.
pub const PAPER_GRID: DiskGrid = DiskGrid { nlat: 32, nlon: 64 };

impl Default for DiskGrid {
    fn default() -> Self {
        PAPER_GRID
    }
}

/// Sub-observer longitude (radians) at orbital phase `phase` (fraction, 0 = transit):
/// lon_obs = π − 2π p (the same as the map's φ = −2π (p − 0.5)).
pub(crate) fn observer_longitude(phase: f64) -> f64 {
    PI - 2.0 * PI * phase
}

impl DiskGrid {
    /// A grid of `nlat` × `nlon` cells; `BadLength` when either is 0.
    ///
    /// ```
    /// let g = respect::DiskGrid::new(32, 64).unwrap();
    /// assert_eq!(g, respect::PAPER_GRID);
    /// ```
    pub fn new(nlat: usize, nlon: usize) -> Result<Self> {
        if nlat == 0 || nlon == 0 {
            return Err(Error::BadLength);
        }
        Ok(Self { nlat, nlon })
    }

    /// Longitude cells per slice, `BadLength` unless `nslice` divides `nlon`.
    ///
    /// ```
    /// assert_eq!(respect::PAPER_GRID.cells_per_slice(16), Ok(4));
    /// assert!(respect::PAPER_GRID.cells_per_slice(5).is_err());
    /// ```
    pub fn cells_per_slice(&self, nslice: usize) -> Result<usize> {
        if self.nlat == 0 || self.nlon == 0 || nslice == 0 || !self.nlon.is_multiple_of(nslice) {
            return Err(Error::BadLength);
        }
        Ok(self.nlon / nslice)
    }

    /// Number of latitude rows evaluated (the northern half, and the
    /// equatorial row when `nlat` is odd).
    pub fn half_rows(&self) -> usize {
        self.nlat.div_ceil(2)
    }

    /// Latitude row `i < half_rows()`: (cos of the centre latitude,
    /// sin lat_hi − sin lat_lo, multiplicity 2 or 1 for the equatorial row).
    pub(crate) fn row(&self, i: usize) -> (f64, f64, f64) {
        let dlat = PI / self.nlat as f64;
        let lo = -PI / 2.0 + i as f64 * dlat;
        let hi = lo + dlat;
        let centre = lo + 0.5 * dlat;
        let mult = if 2 * i + 1 == self.nlat { 1.0 } else { 2.0 };
        (libm::cos(centre), libm::sin(hi) - libm::sin(lo), mult)
    }

    /// Centre longitude of longitude cell `j` for `nslice` slices.
    pub(crate) fn lon(&self, j: usize, nslice: usize) -> f64 {
        let dlon = 2.0 * PI / self.nlon as f64;
        -PI - PI / nslice as f64 + (j as f64 + 0.5) * dlon
    }

    /// Width of a longitude cell (radians).
    pub(crate) fn dlon(&self) -> f64 {
        2.0 * PI / self.nlon as f64
    }
}
