//! C shims of `disk/` (disk integration of a planet of longitudinal slices).
use super::{checked_len, guard, input, output, respect_status, status};
use crate::{DiskGrid, DiskMode};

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

/// Scratch length (doubles) that [`respect_disk_flux`] needs for these sizes
/// (`nnode` = 0 for the exact mode). 0 for an invalid grid/slice count,
/// `SIZE_MAX` if the length overflows.
#[no_mangle]
pub extern "C" fn respect_disk_flux_scratch_len(
    nlat: usize,
    nlon: usize,
    nslice: usize,
    nwave: usize,
    nphase: usize,
    nnode: usize,
) -> usize {
    let Ok(grid) = DiskGrid::new(nlat, nlon) else {
        return 0;
    };
    if grid.cells_per_slice(nslice).is_err() {
        return 0;
    }
    let mode = if nnode == 0 {
        DiskMode::Exact
    } else {
        DiskMode::Nodes(nnode)
    };
    crate::disk_flux_columns_scratch_len(&grid, nslice, nwave, nphase, mode)
}

/// Disk-integrated flux `out[nphase][nwave]` of a planet of `nslice`
/// plane-parallel column slices (`tau`, `bbody` `[nslice][nlayers][nwave]`,
/// `ideep` `[nslice][nwave]` or NULL for the bottom layer, top layer `itop`,
/// `scheme` `RESPECT_RT_TRAPEZOID` or `RESPECT_RT_LINEAR`) on an `nlat` ×
/// `nlon` grid (`nslice` divides `nlon`; slice s is centred at longitude
/// −π + 2π s/nslice, eastward from the sub-stellar point), at orbital phases
/// `phase` ∈ [0, 1). `nnode` = 0: exact mode (every cell's μ); otherwise the
/// intensity at `nnode` Gauss–Legendre nodes (≤ 64), interpolated in μ.
/// `scratch` holds `respect_disk_flux_scratch_len(...)` doubles (`nscratch`).
/// A uniform planet of intensity I gives π I.
///
/// # Safety
/// Every pointer must point to the number of elements given above (NULL is
/// reported, except `ideep`, which is optional).
#[no_mangle]
pub unsafe extern "C" fn respect_disk_flux(
    nlat: usize,
    nlon: usize,
    nslice: usize,
    tau: *const f64,
    bbody: *const f64,
    nlayers: usize,
    nwave: usize,
    ideep: *const i32,
    itop: usize,
    scheme: i32,
    nnode: usize,
    phase: *const f64,
    nphase: usize,
    scratch: *mut f64,
    nscratch: usize,
    out: *mut f64,
) -> respect_status {
    guard(|| {
        let n3 = checked_len(checked_len(nslice, nlayers)?, nwave)?;
        let tau = unsafe { input(tau, n3) }?;
        let bbody = unsafe { input(bbody, n3) }?;
        let ideep = unsafe { super::optional(ideep, checked_len(nslice, nwave)?) }?;
        let phase = unsafe { input(phase, nphase) }?;
        let scratch = unsafe { output(scratch, nscratch, &[tau, bbody, phase]) }?;
        // `scratch` is listed with the inputs so that `out` may not overlap it either
        let out = unsafe {
            output(
                out,
                checked_len(nphase, nwave)?,
                &[tau, bbody, phase, &*scratch],
            )
        }?;
        let grid = status(DiskGrid::new(nlat, nlon))?;
        let scheme = status(crate::RtScheme::from_i32(scheme))?;
        let slices = status(crate::ColumnSlices::new(
            tau, bbody, ideep, nslice, nwave, itop, scheme,
        ))?;
        let mode = if nnode == 0 {
            DiskMode::Exact
        } else {
            DiskMode::Nodes(nnode)
        };
        status(crate::disk_flux_columns(
            &grid, &slices, mode, phase, scratch, out,
        ))
    })
}
