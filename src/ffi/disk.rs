//! C shims of `disk/` (disk integration of a planet of longitudinal slices).
use super::{checked_len, guard, input, output, respect_status, status};
use crate::DiskGrid;

/// Disk weights of the node mode: `out[nphase][nslice][nnode]`, the sum over
/// the visible cells of each slice of μ ΔA ℓ_k(μ) (ℓ_k the Lagrange basis
/// through the μ `nodes`, each in (0, 1], distinct, at most 64). With the
/// intensities of slice s at the nodes, `F(p) = Σ_s Σ_k w[p][s][k] I_s(μ_k)`.
/// Grid `nlat` × `nlon` (`nslice` must divide `nlon`), phases in [0, 1).
///
/// # Safety
/// `nodes` must point to `nnode` doubles, `phase` to `nphase`, `out` to
/// `nphase * nslice * nnode` (NULL is reported).
#[no_mangle]
pub unsafe extern "C" fn respect_disk_weights(
    nlat: usize,
    nlon: usize,
    nslice: usize,
    nodes: *const f64,
    nnode: usize,
    phase: *const f64,
    nphase: usize,
    out: *mut f64,
) -> respect_status {
    guard(|| {
        let nodes = unsafe { input(nodes, nnode) }?;
        let phase = unsafe { input(phase, nphase) }?;
        let n = checked_len(checked_len(nphase, nslice)?, nnode)?;
        let out = unsafe { output(out, n, &[nodes, phase]) }?;
        let grid = status(DiskGrid::new(nlat, nlon))?;
        status(crate::disk_weights(&grid, nslice, nodes, phase, out))
    })
}

/// Node-mode disk-integrated flux `out[nphase][nwave]` from the intensities
/// `inodes[nslice][nnode][nwave]` of each slice at the μ `nodes`.
///
/// # Safety
/// `nodes`: `nnode` doubles; `inodes`: `nslice * nnode * nwave`; `phase`:
/// `nphase`; `out`: `nphase * nwave` (NULL is reported).
#[no_mangle]
pub unsafe extern "C" fn respect_disk_flux_nodes(
    nlat: usize,
    nlon: usize,
    nslice: usize,
    nodes: *const f64,
    nnode: usize,
    inodes: *const f64,
    nwave: usize,
    phase: *const f64,
    nphase: usize,
    out: *mut f64,
) -> respect_status {
    guard(|| {
        let nodes = unsafe { input(nodes, nnode) }?;
        let ni = checked_len(checked_len(nslice, nnode)?, nwave)?;
        let inodes = unsafe { input(inodes, ni) }?;
        let phase = unsafe { input(phase, nphase) }?;
        let n = checked_len(nphase, nwave)?;
        let out = unsafe { output(out, n, &[nodes, inodes, phase]) }?;
        let grid = status(DiskGrid::new(nlat, nlon))?;
        status(crate::disk_flux_nodes(
            &grid, nslice, nodes, inodes, nwave, phase, out,
        ))
    })
}
