//! Disk-integrated flux of a planet of longitudinal slices, exact and fast.
//!
//! Source: Cubillos et al. (2021) §4.1, Eq. (disk_flux):
//! F(p) = Σ_visible cells I_slice(μ) μ ΔA, geometry in `grid.rs`.
//!
//! Modes:
//! - **exact** ([`disk_flux_exact`]): the intensity of each slice is evaluated
//!   at the μ of every visible cell (one call per slice and phase).
//! - **nodes** ([`disk_weights`], [`disk_flux_nodes`]): each slice's intensity
//!   is known at a few μ nodes (e.g. Gauss–Legendre nodes on (0, 1]) and is
//!   interpolated in μ by the polynomial through them (barycentric Lagrange
//!   form). Since the interpolant is linear in the node intensities, the whole
//!   disk sum collapses to weights `a[p][s][k] = Σ_cells μ ΔA ℓ_k(μ_cell)`:
//!   `F[p] = Σ_s Σ_k a[p][s][k] I_s(μ_k)`. Its error against exact is measured in
//!   tests/disk (≤ 1e-4 relative is the target).
//!
//! Special cases: cells with μ ≤ 0 are not visible; μ is clamped to ≤ 1.
//! Phases must lie in [0, 1).

use crate::{Error, Result};

use super::grid::DiskGrid;

/// Largest number of μ nodes of the node mode.
pub const DISK_MAX_NODES: usize = 64;

/// The intensity of each slice of a planet, as a function of μ.
///
/// Implementations validate their columns when they are built; `intensity`
/// is then called only with μ ∈ (0, 1] and `slice < nslice()`.
pub trait SliceIntensity {
    /// Number of slices.
    fn nslice(&self) -> usize;
    /// Number of spectral points of each intensity.
    fn nwave(&self) -> usize;
    /// Writes `out[k * nwave + w] = I_slice(mu[k])` at spectral point w
    /// (`out.len() == mu.len() * nwave`).
    fn intensity(&self, slice: usize, mu: &[f64], out: &mut [f64]) -> Result<()>;
}

/// What both node forms check first, in this order: the grid and slices
/// (cells per slice), the nodes (their barycentric weights), the phases.
fn node_setup(
    grid: &DiskGrid,
    nslice: usize,
    nodes: &[f64],
    phase: &[f64],
) -> Result<(usize, [f64; DISK_MAX_NODES])> {
    let per = grid.cells_per_slice(nslice)?;
    let bary = barycentric(nodes)?;
    check_phases(phase)?;
    Ok((per, bary))
}

/// The product of `sizes`, `None` on overflow (no buffer is that long).
fn product(sizes: &[usize]) -> Option<usize> {
    sizes.iter().try_fold(1usize, |p, &n| p.checked_mul(n))
}

fn check_phases(phase: &[f64]) -> Result<()> {
    if phase.is_empty() {
        return Err(Error::BadLength);
    }
    crate::error::ensure_finite(phase)?;
    if phase.iter().any(|&p| !(0.0..1.0).contains(&p)) {
        return Err(Error::Domain);
    }
    Ok(())
}

/// Calls `f(mu, weight)` for the visible cells of `slice` at `phase`.
fn slice_cells(
    grid: &DiskGrid,
    nslice: usize,
    per: usize,
    slice: usize,
    phase: f64,
    mut f: impl FnMut(f64, f64),
) {
    let lon_obs = super::grid::observer_longitude(phase);
    let dlon = grid.dlon();
    for j in slice * per..(slice + 1) * per {
        let c = libm::cos(grid.lon(j, nslice) - lon_obs);
        if c <= 0.0 {
            continue;
        }
        for i in 0..grid.half_rows() {
            let (cos_lat, dsin, mult) = grid.row(i);
            let mu = cos_lat * c;
            if mu > 0.0 {
                f(mu.min(1.0), mu * dlon * dsin * mult);
            }
        }
    }
}

/// Scratch length (doubles) of [`disk_flux_exact`].
///
/// ```
/// let n = respect::disk_flux_exact_scratch_len(&respect::PAPER_GRID, 16, 100, 8);
/// assert_eq!(n, 4 * 16 * (100 + 1) + 8 * 100);
/// ```
pub fn disk_flux_exact_scratch_len(
    grid: &DiskGrid,
    nslice: usize,
    nwave: usize,
    nphase: usize,
) -> usize {
    // saturating: a length that overflows can never be a real buffer, so
    // the kernels then report BadLength instead of panicking or wrapping
    let per = grid.nlon / nslice.max(1);
    let cells = per.saturating_mul(grid.half_rows());
    cells
        .saturating_mul(nwave.saturating_add(1))
        .saturating_add(nphase.saturating_mul(nwave))
}

/// Exact disk integration: `out[p * nwave + w] = Σ_cells I_s(μ) μ ΔA` at each
/// orbital phase `phase[p]` ∈ [0, 1), with every visible cell's own μ.
///
/// `scratch` must hold [`disk_flux_exact_scratch_len`] doubles. Errors:
/// `BadLength` (empty phases, grid sizes 0, `nslice` not dividing `nlon`,
/// wrong `out` or `scratch` length), `NonFinite`/`Domain` for phases, and any
/// error of the model; `out` is untouched on error.
///
/// ```
/// use respect::{disk_flux_exact, disk_flux_exact_scratch_len, DiskGrid, SliceIntensity};
/// struct Uniform;
/// impl SliceIntensity for Uniform {
///     fn nslice(&self) -> usize { 4 }
///     fn nwave(&self) -> usize { 1 }
///     fn intensity(&self, _: usize, mu: &[f64], out: &mut [f64]) -> respect::Result<()> {
///         out[..mu.len()].fill(1.0);
///         Ok(())
///     }
/// }
/// let grid = DiskGrid::new(64, 128).unwrap();
/// let mut scratch = vec![0.0; disk_flux_exact_scratch_len(&grid, 4, 1, 1)];
/// let mut f = [0.0];
/// disk_flux_exact(&grid, &Uniform, &[0.3], &mut scratch, &mut f).unwrap();
/// assert!((f[0] / core::f64::consts::PI - 1.0).abs() < 1e-3);
/// ```
pub fn disk_flux_exact(
    grid: &DiskGrid,
    model: &impl SliceIntensity,
    phase: &[f64],
    scratch: &mut [f64],
    out: &mut [f64],
) -> Result<()> {
    let nslice = model.nslice();
    let nwave = model.nwave();
    let per = grid.cells_per_slice(nslice)?;
    check_phases(phase)?;
    if nwave == 0 || out.len() != phase.len() * nwave {
        return Err(Error::BadLength);
    }
    if scratch.len() != disk_flux_exact_scratch_len(grid, nslice, nwave, phase.len()) {
        return Err(Error::BadLength);
    }
    let cap = per * grid.half_rows();
    let (mus, rest) = scratch.split_at_mut(cap);
    let (ibuf, acc) = rest.split_at_mut(cap * nwave);
    acc.fill(0.0);
    for (&p, row) in phase.iter().zip(acc.chunks_exact_mut(nwave)) {
        for s in 0..nslice {
            let mut n = 0;
            slice_cells(grid, nslice, per, s, p, |mu, _| {
                if let Some(m) = mus.get_mut(n) {
                    *m = mu;
                }
                n += 1;
            });
            if n == 0 {
                continue;
            }
            let n = n.min(cap);
            let ib = &mut ibuf[..n * nwave];
            model.intensity(s, &mus[..n], ib)?;
            let mut k = 0;
            slice_cells(grid, nslice, per, s, p, |_, wt| {
                if let Some(ik) = ib.get(k * nwave..(k + 1) * nwave) {
                    crate::simd::axpy(wt, ik, row);
                }
                k += 1;
            });
        }
    }
    out.copy_from_slice(acc);
    Ok(())
}

/// Barycentric weights of the μ nodes, after validating them (finite, in
/// (0, 1], distinct, 1 ≤ n ≤ [`DISK_MAX_NODES`]).
fn barycentric(nodes: &[f64]) -> Result<[f64; DISK_MAX_NODES]> {
    if nodes.is_empty() || nodes.len() > DISK_MAX_NODES {
        return Err(Error::BadLength);
    }
    crate::error::ensure_finite(nodes)?;
    if nodes.iter().any(|&x| !(x > 0.0 && x <= 1.0)) {
        return Err(Error::Domain);
    }
    let mut w = [0.0; DISK_MAX_NODES];
    for (k, &xk) in nodes.iter().enumerate() {
        let mut prod = 1.0;
        for (m, &xm) in nodes.iter().enumerate() {
            if m != k {
                prod *= xk - xm;
            }
        }
        if prod == 0.0 {
            return Err(Error::Domain);
        }
        w[k] = 1.0 / prod;
    }
    Ok(w)
}

/// Adds `scale · ℓ_k(mu)` to `acc[k]` for the Lagrange basis through `nodes`.
fn add_lagrange(nodes: &[f64], bary: &[f64], mu: f64, scale: f64, acc: &mut [f64]) {
    if let Some(k) = nodes.iter().position(|&x| x == mu) {
        acc[k] += scale;
        return;
    }
    let mut den = 0.0;
    for (&x, &b) in nodes.iter().zip(bary) {
        den += b / (mu - x);
    }
    for ((a, &x), &b) in acc.iter_mut().zip(nodes).zip(bary) {
        *a += scale * (b / (mu - x)) / den;
    }
}

/// Disk weights of the node mode: `out[(p * nslice + s) * nnode + k]` =
/// Σ over the visible cells of slice s at phase p of μ ΔA ℓ_k(μ), where ℓ_k
/// is the Lagrange basis polynomial of node k. With intensities I_s(μ_k) at
/// the nodes, `F[p] = Σ_s Σ_k weight · I_s(μ_k)` — for users with their own
/// radiative transfer.
///
/// ```
/// let nodes = [0.2, 0.5, 0.9];
/// let mut w = [0.0; 2 * 3];
/// respect::disk_weights(&respect::PAPER_GRID, 2, &nodes, &[0.5], &mut w).unwrap();
/// // a uniform intensity 1 gives ≈ π
/// let total: f64 = w.iter().sum();
/// assert!((total / core::f64::consts::PI - 1.0).abs() < 2e-3);
/// ```
pub fn disk_weights(
    grid: &DiskGrid,
    nslice: usize,
    nodes: &[f64],
    phase: &[f64],
    out: &mut [f64],
) -> Result<()> {
    let (per, bary) = node_setup(grid, nslice, nodes, phase)?;
    let nnode = nodes.len();
    if Some(out.len()) != product(&[phase.len(), nslice, nnode]) {
        return Err(Error::BadLength);
    }
    for (&p, wp) in phase.iter().zip(out.chunks_exact_mut(nslice * nnode)) {
        for (s, ws) in wp.chunks_exact_mut(nnode).enumerate() {
            ws.fill(0.0);
            slice_cells(grid, nslice, per, s, p, |mu, wt| {
                add_lagrange(nodes, &bary[..nnode], mu, wt, ws)
            });
        }
    }
    Ok(())
}

/// Node-mode disk integration: `inodes[(s * nnode + k) * nwave + w]` is the
/// intensity of slice s at μ = `nodes[k]`; writes `out[p * nwave + w]`.
///
/// Errors as [`disk_weights`], plus `BadLength` for `inodes`/`out` lengths and
/// `NonFinite` for non-finite intensities; `out` is untouched on error.
///
/// ```
/// let nodes = [0.2, 0.5, 0.9];
/// let inodes = [2.0; 4 * 3]; // 4 slices, 3 nodes, 1 wavelength: uniform I = 2
/// let mut f = [0.0];
/// respect::disk_flux_nodes(&respect::PAPER_GRID, 4, &nodes, &inodes, 1, &[0.25], &mut f).unwrap();
/// assert!((f[0] / (2.0 * core::f64::consts::PI) - 1.0).abs() < 2e-3);
/// ```
pub fn disk_flux_nodes(
    grid: &DiskGrid,
    nslice: usize,
    nodes: &[f64],
    inodes: &[f64],
    nwave: usize,
    phase: &[f64],
    out: &mut [f64],
) -> Result<()> {
    let (per, bary) = node_setup(grid, nslice, nodes, phase)?;
    let nnode = nodes.len();
    if nwave == 0
        || Some(inodes.len()) != product(&[nslice, nnode, nwave])
        || Some(out.len()) != product(&[phase.len(), nwave])
    {
        return Err(Error::BadLength);
    }
    crate::error::ensure_finite(inodes)?;
    for (&p, row) in phase.iter().zip(out.chunks_exact_mut(nwave)) {
        row.fill(0.0);
        for (s, is) in inodes.chunks_exact(nnode * nwave).enumerate() {
            let mut a = [0.0; DISK_MAX_NODES];
            slice_cells(grid, nslice, per, s, p, |mu, wt| {
                add_lagrange(nodes, &bary[..nnode], mu, wt, &mut a[..nnode])
            });
            for (&ak, ik) in a[..nnode].iter().zip(is.chunks_exact(nwave)) {
                crate::simd::axpy(ak, ik, row);
            }
        }
    }
    Ok(())
}
