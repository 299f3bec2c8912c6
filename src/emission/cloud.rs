//! Opaque gray cloud deck at pressure p_cloud (paper §2.3; Pyrat Bay 2.x
//! `clouds.Deck` in behaviour): the column becomes opaque at the cloud top,
//! which becomes the bottom boundary of the intensity integral.
//!
//! Method: icloud = the first layer with p ≥ p_cloud (the layer right below the
//! cloud top, as Pyrat Bay). Row icloud of τ and B is replaced by its linear
//! interpolation in pressure between layers icloud − 1 and icloud at p_cloud,
//! and ideep\[w\] = min(ideep\[w\], icloud). The bottom boundary then emits
//! B(p_cloud) e^(−τ(p_cloud)/μ).
//! Differences from Pyrat Bay: Pyrat Bay interpolates the temperature and
//! evaluates B at it, and keeps τ of layer icloud; here B and τ are both
//! interpolated (no Planck call, the deck sits at p_cloud in optical depth too).
//! A deck at or below the bottom layer leaves the column as it is
//! (icloud = nlayers − 1); a deck above the top layer (p_cloud < p\[0\]) is a
//! domain error. Exact (tests/emission: a deck on a layer equals cutting there).
use crate::error::{ensure_finite, ensure_increasing, ensure_len, Error};
use crate::Result;

/// Applies an opaque gray cloud deck at `p_cloud` (bar) to a column in place:
/// `pressure` (bar, strictly increasing, `nlayers`), `tau` and `bbody`
/// (`[nlayers][nwave]`), `ideep` (`nwave`, in \[0, nlayers − 1\]). Returns icloud,
/// the first layer with p ≥ p_cloud, whose row now holds τ and B interpolated
/// linearly in pressure to p_cloud; every ideep is clipped to icloud.
///
/// Errors: `BadLength` (empty or inconsistent lengths), `NonFinite` (NaN/inf in
/// pressure, τ or B, or p_cloud), `NotMonotonic` (pressure), `Domain`
/// (p_cloud < pressure\[0\], ideep outside \[0, nlayers − 1\]). Nothing is changed on error.
///
/// ```
/// let p = [0.1, 1.0, 10.0];
/// let mut tau = [0.0, 1.0, 3.0];
/// let mut b = [1.0, 2.0, 4.0];
/// let mut ideep = [2];
/// let ic = respect::cloud_deck(&p, 5.5, &mut tau, &mut b, &mut ideep).unwrap();
/// assert_eq!((ic, ideep[0]), (2, 2));
/// assert_eq!((tau[2], b[2]), (2.0, 3.0));
/// ```
pub fn cloud_deck(
    pressure: &[f64],
    p_cloud: f64,
    tau: &mut [f64],
    bbody: &mut [f64],
    ideep: &mut [i32],
) -> Result<usize> {
    let nl = pressure.len();
    let nw = ideep.len();
    if nl == 0 || nw == 0 {
        return Err(Error::BadLength);
    }
    ensure_len(tau.len(), nl.checked_mul(nw).ok_or(Error::BadLength)?)?;
    ensure_len(bbody.len(), tau.len())?;
    ensure_finite(pressure)?;
    ensure_finite(tau)?;
    ensure_finite(bbody)?;
    if !p_cloud.is_finite() {
        return Err(Error::NonFinite);
    }
    ensure_increasing(pressure)?;
    if p_cloud < pressure[0] || ideep.iter().any(|&d| d < 0 || d as usize >= nl) {
        return Err(Error::Domain);
    }
    let ic = pressure
        .iter()
        .position(|&p| p >= p_cloud)
        .unwrap_or(nl - 1);
    if ic > 0 && pressure[ic] >= p_cloud {
        let f = (p_cloud - pressure[ic - 1]) / (pressure[ic] - pressure[ic - 1]);
        for arr in [&mut *tau, &mut *bbody] {
            let (a, b) = arr.split_at_mut(ic * nw);
            let above = &a[(ic - 1) * nw..];
            for (v, &u) in b[..nw].iter_mut().zip(above) {
                *v = u + f * (*v - u);
            }
        }
    }
    let icl = ic as i32;
    for d in ideep.iter_mut() {
        *d = (*d).min(icl);
    }
    Ok(ic)
}
