//! Disk integration of a planet whose slices are plane-parallel columns
//! (τ and B `[nlayers][nwave]` each), the forward model of Cubillos et al.
//! (2021) §4.1: each slice's intensity comes from `emission::intensity`.
//!
//! Modes: [`DiskMode::Exact`] evaluates every visible cell's μ;
//! [`DiskMode::Nodes`]`(n)` evaluates each slice at n Gauss–Legendre nodes in
//! μ once and interpolates (see `integrate.rs`); tests/disk measures its error
//! against exact (≤ 1e-4 relative with 8 nodes on the main job's planet).

use crate::emission::{gauss_legendre_mu, intensity, Column, RtScheme, MAX_GAUSS_ORDER};
use crate::{Error, Result};

use super::grid::DiskGrid;
use super::integrate::{
    disk_flux_exact, disk_flux_exact_scratch_len, disk_flux_nodes, SliceIntensity, DISK_MAX_NODES,
};

/// How the intensity of each slice is sampled in μ.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DiskMode {
    /// The intensity at every visible cell's μ.
    Exact,
    /// The intensity at this many Gauss–Legendre nodes in μ (1 ..= 64),
    /// interpolated by the polynomial through them.
    Nodes(usize),
}

/// `nslice` plane-parallel columns stored contiguously: `tau` and `bbody`
/// `[nslice][nlayers][nwave]`, `ideep` `[nslice][nwave]` (or `None`: the
/// bottom layer), integrated from layer `itop` with `scheme`.
#[derive(Debug, Clone, Copy)]
pub struct ColumnSlices<'a> {
    tau: &'a [f64],
    bbody: &'a [f64],
    ideep: Option<&'a [i32]>,
    nslice: usize,
    nwave: usize,
    itop: usize,
    scheme: RtScheme,
}

impl<'a> ColumnSlices<'a> {
    /// Checks the lengths and every column (as `emission::intensity` does:
    /// `BadLength`, `NonFinite`, `NotMonotonic`, `Domain` for ideep/itop).
    ///
    /// ```
    /// let tau = [0.0, 1.0, 30.0, 0.0, 1.0, 30.0]; // 2 slices x 3 layers x 1 wavelength
    /// let b = [1.0; 6];
    /// let s = respect::ColumnSlices::new(&tau, &b, None, 2, 1, 0, respect::RtScheme::Linear).unwrap();
    /// assert_eq!(s.nslice(), 2);
    /// ```
    pub fn new(
        tau: &'a [f64],
        bbody: &'a [f64],
        ideep: Option<&'a [i32]>,
        nslice: usize,
        nwave: usize,
        itop: usize,
        scheme: RtScheme,
    ) -> Result<Self> {
        if nslice == 0 || nwave == 0 || !tau.len().is_multiple_of(nslice) || tau.is_empty() {
            return Err(Error::BadLength);
        }
        crate::error::ensure_len(bbody.len(), tau.len())?;
        if let Some(d) = ideep {
            crate::error::ensure_len(d.len(), nslice.checked_mul(nwave).ok_or(Error::BadLength)?)?;
        }
        let s = ColumnSlices {
            tau,
            bbody,
            ideep,
            nslice,
            nwave,
            itop,
            scheme,
        };
        if !(tau.len() / nslice).is_multiple_of(nwave) {
            return Err(Error::BadLength);
        }
        for k in 0..nslice {
            s.column(k).validate()?;
        }
        Ok(s)
    }

    /// Number of slices.
    pub fn nslice(&self) -> usize {
        self.nslice
    }

    /// The column of slice `k < nslice`.
    pub fn column(&self, k: usize) -> Column<'a> {
        let n = self.tau.len() / self.nslice;
        Column {
            tau: &self.tau[k * n..(k + 1) * n],
            bbody: &self.bbody[k * n..(k + 1) * n],
            nwave: self.nwave,
            ideep: self.ideep.map(|d| &d[k * self.nwave..(k + 1) * self.nwave]),
            itop: self.itop,
        }
    }
}

impl SliceIntensity for ColumnSlices<'_> {
    fn nslice(&self) -> usize {
        self.nslice
    }
    fn nwave(&self) -> usize {
        self.nwave
    }
    fn intensity(&self, slice: usize, mu: &[f64], out: &mut [f64]) -> Result<()> {
        intensity(&self.column(slice), mu, self.scheme, out)
    }
}

/// Scratch length (doubles) of [`disk_flux_columns`] (`usize::MAX` if it
/// overflows: no buffer is that long).
///
/// ```
/// use respect::{disk_flux_columns_scratch_len, DiskMode, PAPER_GRID};
/// assert_eq!(disk_flux_columns_scratch_len(&PAPER_GRID, 16, 100, 4, DiskMode::Nodes(8)), 16 * 8 * 100);
/// ```
pub fn disk_flux_columns_scratch_len(
    grid: &DiskGrid,
    nslice: usize,
    nwave: usize,
    nphase: usize,
    mode: DiskMode,
) -> usize {
    match mode {
        DiskMode::Exact => disk_flux_exact_scratch_len(grid, nslice, nwave, nphase),
        DiskMode::Nodes(n) => nslice.saturating_mul(n).saturating_mul(nwave),
    }
}

/// Disk-integrated flux `out[nphase][nwave]` (erg s⁻¹ cm⁻² cm per unit
/// planet radius², i.e. `F = Σ I μ ΔA` on the unit sphere: a uniform planet
/// of intensity I gives π I) of the column slices at orbital phases
/// `phase` ∈ [0, 1), in `mode`. `scratch` holds
/// [`disk_flux_columns_scratch_len`] doubles. Errors: `BadLength` (grid,
/// slices, scratch, out), `Domain` (a node count of 0 or above 64), the
/// phase errors of [`disk_flux_exact`]; `out` is untouched on error.
///
/// ```
/// use respect::{disk_flux_columns, disk_flux_columns_scratch_len, ColumnSlices, DiskMode, RtScheme, PAPER_GRID};
/// let tau = [0.0, 1.0, 50.0].repeat(4); // 4 isothermal, opaque slices, 1 wavelength
/// let b = [2.0; 12];
/// let s = ColumnSlices::new(&tau, &b, None, 4, 1, 0, RtScheme::Linear).unwrap();
/// let mode = DiskMode::Nodes(6);
/// let mut scratch = vec![0.0; disk_flux_columns_scratch_len(&PAPER_GRID, 4, 1, 1, mode)];
/// let mut f = [0.0];
/// disk_flux_columns(&PAPER_GRID, &s, mode, &[0.5], &mut scratch, &mut f).unwrap();
/// assert!((f[0] / (2.0 * core::f64::consts::PI) - 1.0).abs() < 2e-3);
/// ```
pub fn disk_flux_columns(
    grid: &DiskGrid,
    slices: &ColumnSlices,
    mode: DiskMode,
    phase: &[f64],
    scratch: &mut [f64],
    out: &mut [f64],
) -> Result<()> {
    match mode {
        DiskMode::Exact => disk_flux_exact(grid, slices, phase, scratch, out),
        DiskMode::Nodes(n) => {
            if n == 0 || n > DISK_MAX_NODES.min(MAX_GAUSS_ORDER) {
                return Err(Error::Domain);
            }
            grid.cells_per_slice(slices.nslice)?;
            let nw = slices.nwave;
            if Some(scratch.len()) != slices.nslice.checked_mul(n).and_then(|x| x.checked_mul(nw))
                || Some(out.len()) != phase.len().checked_mul(nw)
            {
                return Err(Error::BadLength);
            }
            let (mut nodes, mut w) = ([0.0; MAX_GAUSS_ORDER], [0.0; MAX_GAUSS_ORDER]);
            gauss_legendre_mu(&mut nodes[..n], &mut w[..n])?;
            for (k, chunk) in scratch.chunks_exact_mut(n * nw).enumerate() {
                slices.intensity(k, &nodes[..n], chunk)?;
            }
            disk_flux_nodes(grid, slices.nslice, &nodes[..n], scratch, nw, phase, out)
        }
    }
}
