//! Guillot (2010) three-channel Eddington temperature profile in the
//! parameterisation of Line et al. (2013), parameter-compatible with Pyrat
//! Bay 2.x `tmodels.Guillot` (Cubillos et al. 2021, §4.1 and Table 1).
//!
//! Source: Guillot (2010, A&A 520, A27) eq. 29; Line et al. (2013, ApJ 775,
//! 137) eqs. 13–14; the paper's eq. `T = T_irr (ξ/4)^(1/4)` is the case
//! α = 0, T_int = 0.
//!
//! Method: with θ = [log10 κ', log10 γ1, log10 γ2, α, T_irr, T_int],
//! τ = κ' p_barye / g (p_barye = 10⁶ p_bar, g in cm s⁻², default 1),
//! `T⁴ = ¾ [T_int⁴ (⅔ + τ) + T_irr⁴ ((1 − α) ξ(γ1, τ) + α ξ(γ2, τ))]`,
//! `ξ(γ, τ) = ⅔ [1 + (1/γ)(1 + (γτ/2 − 1) e^(−γτ)) + γ (1 − τ²/2) E2(γτ)]`.
//! `1 + (x/2 − 1) e^(−x)` is evaluated as `(1 − e^(−x)) + (x/2) e^(−x)` with
//! 1 − e^(−x) from the same reduction as e^(−x) (`special::exp`, no
//! cancellation for small γτ; Pyrat Bay's literal form loses up to
//! ~1e-16/(γ x) there). The profile runs in chunks of 64 layers, vectorised:
//! E2 of each stream through the fast kernel of `special::expint_low_order`
//! (its table form E2 = e^(−x) P shares e^(−x) with ξ), then ξ and T; the
//! Jacobian uses the same arithmetic per layer (its profile is the profile,
//! bit for bit), with E1 too. 10^θ by `pow10` (≤ 2 ulp).
//!
//! Jacobian: analytic, `dT/dθ = T/(4S) dS/dθ` with `S = T⁴/¾`,
//! `dξ/dτ = ⅔ [e^(−x)(3/2 − x/2) − γ τ E2(x) − γ²(1 − τ²/2) E1(x)]`,
//! `dξ/dγ = ⅔ [−A/γ + (τ/γ) e^(−x)(3/2 − x/2) + (1 − τ²/2)(E2(x) − x E1(x))]`
//! (x = γτ, A = (1/γ)(1 + (x/2 − 1)e^(−x))), written as τ ∂/∂τ and γ ∂/∂γ so
//! that no E1(x) singularity appears as x → 0. The profile is smooth in θ
//! everywhere except where T = 0 (T_irr = T_int = 0), which the Jacobian
//! rejects as a domain error.
//!
//! Accuracy: equal to Pyrat Bay 2.1.2 to ≤ 1e-12 relative (10,000 random
//! parameter sets over the paper's priors, 61 and 1000 layers, with and
//! without gravity); Jacobian equal to central finite differences to 1e-6.
use crate::error::{ensure_finite, ensure_len, Error};
use core::f64::consts::LN_10;

/// Number of parameters of the Guillot profile.
pub const GUILLOT_NPARAMS: usize = 6;

/// Validated parameters.
struct Params {
    kappa: f64,
    gamma: [f64; 2],
    alpha: f64,
    t_irr: f64,
    t_int: f64,
    t_irr4: f64,
    t_int4: f64,
}

fn check(
    pressure: &[f64],
    params: &[f64; GUILLOT_NPARAMS],
    gravity: Option<&[f64]>,
) -> crate::Result<Params> {
    super::check_pressure(pressure, 1)?;
    ensure_finite(params)?;
    if let Some(g) = gravity {
        ensure_len(g.len(), pressure.len())?;
        ensure_finite(g)?;
        if g.iter().any(|&v| v <= 0.0) {
            return Err(Error::Domain);
        }
    }
    let [lk, lg1, lg2, alpha, t_irr, t_int] = *params;
    if !(0.0..=1.0).contains(&alpha) || t_irr < 0.0 || t_int < 0.0 {
        return Err(Error::Domain);
    }
    let t_irr2 = t_irr * t_irr;
    let t_int2 = t_int * t_int;
    Ok(Params {
        kappa: pow10(lk),
        gamma: [pow10(lg1), pow10(lg2)],
        alpha,
        t_irr,
        t_int,
        t_irr4: t_irr2 * t_irr2,
        t_int4: t_int2 * t_int2,
    })
}

/// ξ(γ, τ) from x = γτ, e = e^(−x), om = 1 − e^(−x) and E2(x):
/// `(a, ξ)` with a = (1/γ)(1 + (x/2 − 1) e^(−x)) = (om + (x/2) e)/γ.
#[inline(always)]
fn xi_from(gamma: f64, tau: f64, x: f64, e: f64, om: f64, e2: f64) -> (f64, f64) {
    let a = (om + 0.5 * x * e) * (1.0 / gamma);
    let q = 1.0 - 0.5 * tau * tau;
    (a, 2.0 / 3.0 * (a + gamma * q * e2 + 1.0))
}

/// (e^(−x), 1 − e^(−x)) for x ≥ 0, taken as (0, 1) beyond x = 700 (every
/// product e^(−x) enters is then below 1e-300 of ξ).
#[inline(always)]
fn exp_pair(x: f64) -> (f64, f64) {
    let (e, om) = crate::special::exp::exp_neg_and_one_minus(-x);
    if x > 700.0 {
        (0.0, 1.0)
    } else {
        (e, om)
    }
}

/// 10^v = e^(v ln10) with v ln10 as a double-double h + l (Dekker's exact
/// product, ln10 in two parts): e^h + e^h l, within 2 ulp of `pow(10, v)`
/// (tested below) at a third of its cost.
fn pow10(v: f64) -> f64 {
    const LN10_HI: f64 = LN_10;
    const LN10_LO: f64 = -2.170_756_223_382_249_4e-16;
    let (h, e) = crate::special::dd::two_prod(v, LN10_HI);
    let l = e + v * LN10_LO;
    let eh = libm::exp(h);
    eh + eh * l
}

/// `(ξ, τ ∂ξ/∂τ, γ ∂ξ/∂γ)` at (γ, τ) from x = γτ, E1(x) and E2(x) (the
/// same ξ bits as the chunked profile).
#[inline(always)]
fn xi_deriv(gamma: f64, tau: f64, x: f64, e1: f64, e2: f64) -> (f64, f64, f64) {
    let (e, om) = exp_pair(x);
    let (a, xi) = xi_from(gamma, tau, x, e, om, e2);
    let q = 1.0 - 0.5 * tau * tau;
    let xe1 = x * e1;
    let da = tau * e * (1.5 - 0.5 * x);
    let tau_dtau = 2.0 / 3.0 * (da - gamma * (tau * tau * e2 + q * xe1));
    let gam_dgam = 2.0 / 3.0 * (da - a + gamma * q * (e2 - xe1));
    (xi, tau_dtau, gam_dgam)
}

// Layers per chunk of the profile, and the E_n scratch reused by the chunks.
use crate::special::expint_low_order::{Parts, CHUNK};

/// ξ of one stream over a chunk (≤ `CHUNK` layers): x = γτ, the two forms
/// of E2 (`expint_low_order::chunk_parts`), then per layer (vectorised) one
/// e^(−x) serving both E2 = e^(−x) P(u) and ξ; the same bits as
/// [`crate::expn`] and [`exp_pair`] (the scalar form of the Jacobian).
fn xi_chunk(gamma: f64, tau: &[f64], x: &mut [f64], parts: &mut Parts, xi: &mut [f64]) {
    for (x, &t) in x.iter_mut().zip(tau) {
        *x = gamma * t;
    }
    crate::special::expint_low_order::chunk_parts::<2>(x, parts);
    // XiRow zips: it runs over the chunk's lanes
    crate::simd::dispatch(XiRow {
        gamma,
        tau,
        x,
        poly: &parts.poly,
        ser: &parts.ser,
        xi,
    });
}

struct XiRow<'a> {
    gamma: f64,
    tau: &'a [f64],
    x: &'a [f64],
    poly: &'a [f64],
    ser: &'a [f64],
    xi: &'a mut [f64],
}

impl crate::simd::Kernel for XiRow<'_> {
    type Output = ();
    #[inline(always)]
    fn run<const FMA: bool>(self) {
        use crate::special::expint_low_order::{finish, EXP_M700, X_SERIES};
        let it = self
            .tau
            .iter()
            .zip(self.x)
            .zip(self.poly.iter().zip(self.ser));
        for (((&tau, &x), (&p, &s)), xi) in it.zip(self.xi.iter_mut()) {
            // e^(700 − x) · e^(−700) beyond 700, as expint_low_order::table
            let far = x > 700.0;
            let (es, oms) =
                crate::special::exp::exp_neg_and_one_minus(if far { 700.0 } else { 0.0 } - x);
            let e2t = (es * p) * if far { EXP_M700 } else { 1.0 };
            let e2 = finish::<2>(x, if x < X_SERIES { s } else { e2t });
            let (e, om) = if far { (0.0, 1.0) } else { (es, oms) };
            *xi = xi_from(self.gamma, tau, x, e, om, e2).1;
        }
    }
}

/// T = (¾ S)^(1/4) of a chunk (vectorised).
struct TRow<'a> {
    q: &'a Params,
    tau: &'a [f64],
    xi1: &'a [f64],
    xi2: &'a [f64],
    temp: &'a mut [f64],
}

impl crate::simd::Kernel for TRow<'_> {
    type Output = ();
    #[inline(always)]
    fn run<const FMA: bool>(self) {
        let q = self.q;
        let it = self.tau.iter().zip(self.xi1).zip(self.xi2);
        for (((&tau, &xi1), &xi2), t) in it.zip(self.temp.iter_mut()) {
            *t = temperature(q, tau, xi1, xi2);
        }
    }
}

/// T = (¾ [T_int⁴ (⅔ + τ) + T_irr⁴ ((1 − α) ξ1 + α ξ2)])^(1/4) and the sum S.
#[inline(always)]
fn temperature_and_sum(q: &Params, tau: f64, xi1: f64, xi2: f64) -> (f64, f64) {
    let s =
        q.t_int4 * (2.0 / 3.0 + tau) + q.t_irr4 * (1.0 - q.alpha) * xi1 + q.t_irr4 * q.alpha * xi2;
    (crate::simd::sqrt(crate::simd::sqrt(0.75 * s)), s)
}

#[inline(always)]
fn temperature(q: &Params, tau: f64, xi1: f64, xi2: f64) -> f64 {
    temperature_and_sum(q, tau, xi1, xi2).0
}

/// The optical depth of layer `i`: κ' (10⁶ p_bar) / g.
#[inline(always)]
fn tau(kappa: f64, p: f64, gravity: Option<&[f64]>, i: usize) -> f64 {
    let g = gravity.and_then(|g| g.get(i).copied()).unwrap_or(1.0);
    kappa * (p * 1e6) / g
}

/// Guillot (2010) / Line et al. (2013) temperature profile (K) on the
/// pressure grid `pressure` (bar, strictly increasing, layer 0 at the top):
///
/// `T⁴ = ¾ [T_int⁴ (⅔ + τ) + T_irr⁴ ((1 − α) ξ(γ1, τ) + α ξ(γ2, τ))]`,
/// `ξ(γ, τ) = ⅔ [1 + (1/γ)(1 + (γτ/2 − 1) e^(−γτ)) + γ (1 − τ²/2) E2(γτ)]`,
/// `τ = κ' · 10⁶ p / g`,
///
/// with `params = [log10 κ', log10 γ1, log10 γ2, α, T_irr (K), T_int (K)]`
/// (κ' in cm² g⁻¹ × g, γ dimensionless) and `gravity` in cm s⁻² per layer
/// (`None`: g = 1, so κ' = κ/g), exactly as Pyrat Bay 2.x
/// `tmodels.Guillot(pressure, gravity)(params)`.
///
/// Errors: `BadLength` for an empty grid or `temp`/`gravity` lengths other
/// than `pressure.len()`; `NonFinite` for NaN/inf pressure, parameters or
/// gravity; `Domain` for p ≤ 0, g ≤ 0, α ∉ [0, 1], T_irr < 0, T_int < 0;
/// `NotMonotonic` for a pressure grid that is not strictly increasing.
/// `temp` is untouched on error. (Extreme log κ' or log γ can overflow τ and
/// give non-finite temperatures, as in Pyrat Bay.)
///
/// ```
/// let p = [1e-12, 1e-3, 1.0];
/// let mut t = [0.0; 3];
/// respect::tp_guillot(&p, &[-2.0, -1.0, 0.0, 0.0, 1200.0, 0.0], None, &mut t).unwrap();
/// // upper atmosphere: T⁴ → ½ T_irr⁴ (1 + γ1)
/// let top = 1200.0 * (0.5f64 * (1.0 + 0.1)).powf(0.25);
/// assert!((t[0] / top - 1.0).abs() < 1e-6);
/// ```
pub fn tp_guillot(
    pressure: &[f64],
    params: &[f64; GUILLOT_NPARAMS],
    gravity: Option<&[f64]>,
    temp: &mut [f64],
) -> crate::Result<()> {
    let q = check(pressure, params, gravity)?;
    ensure_len(temp.len(), pressure.len())?;
    let (g1, g2) = (q.gamma[0], q.gamma[1]);
    // A stream of zero weight is not evaluated (α = 0: the paper's
    // three-parameter form; α = 1), nor twice when γ1 = γ2: the same value as
    // evaluating it, since its ξ is finite.
    let use1 = q.alpha < 1.0;
    let use2 = q.alpha != 0.0 && !(g2 == g1 && use1);
    // buffers made once, reused by every chunk (lanes past the chunk's end
    // keep finite values of the previous one: computed, never used)
    let mut tau_b = [0.0; CHUNK];
    let mut x = [0.0; CHUNK];
    let (mut xi1, mut xi2) = ([0.0; CHUNK], [0.0; CHUNK]);
    let mut t_b = [0.0; CHUNK];
    let mut parts = Parts::new();
    for (c, (temp, p)) in temp
        .chunks_mut(CHUNK)
        .zip(pressure.chunks(CHUNK))
        .enumerate()
    {
        let m = temp.len().min(p.len());
        for (i, (t, &p)) in tau_b.iter_mut().zip(p).enumerate() {
            *t = tau(q.kappa, p, gravity, c * CHUNK + i);
        }
        // whole vectors of 8 layers (no scalar remainders)
        let m8 = m.next_multiple_of(8).min(CHUNK);
        let x = &mut x[..m8];
        if use1 {
            xi_chunk(g1, &tau_b[..m8], x, &mut parts, &mut xi1[..m8]);
        }
        if use2 {
            xi_chunk(g2, &tau_b[..m8], x, &mut parts, &mut xi2[..m8]);
        } else if q.alpha != 0.0 {
            xi2 = xi1;
        }
        crate::simd::dispatch(TRow {
            q: &q,
            tau: &tau_b[..m8],
            xi1: &xi1[..m8],
            xi2: &xi2[..m8],
            temp: &mut t_b[..m8],
        });
        temp.copy_from_slice(&t_b[..m]);
    }
    Ok(())
}

/// Analytic Jacobian of [`tp_guillot`]: `jac[i * 6 + j] = ∂T_i/∂θ_j`
/// (`[nlayers][6]`, row-major, K per unit of each parameter: per dex for
/// the log parameters); `temp`, when given, receives the profile (the same
/// values as [`tp_guillot`]).
///
/// `∂T/∂θ = T/(4S) ∂S/∂θ` with `S = T⁴/¾`:
/// `∂S/∂log κ' = ln10 [T_int⁴ τ + T_irr⁴((1−α) τ∂ξ1/∂τ + α τ∂ξ2/∂τ)]`,
/// `∂S/∂log γ1 = ln10 T_irr⁴ (1−α) γ1∂ξ1/∂γ1`, `∂S/∂log γ2 = ln10 T_irr⁴ α γ2∂ξ2/∂γ2`,
/// `∂S/∂α = T_irr⁴ (ξ2 − ξ1)`, `∂S/∂T_irr = 4 T_irr³ ((1−α)ξ1 + αξ2)`,
/// `∂S/∂T_int = 4 T_int³ (⅔ + τ)`.
/// At α = 0 or 1 the α column is the one-sided derivative into [0, 1].
///
/// Errors as [`tp_guillot`]; also `BadLength` for `jac.len() != 6 nlayers`
/// and `Domain` for T_irr = T_int = 0 (T ≡ 0, where T is not differentiable).
///
/// ```
/// let p = [1e-3, 1e-1];
/// let theta = [-2.0, -1.0, 0.5, 0.3, 1200.0, 100.0];
/// let mut jac = [0.0; 12];
/// respect::tp_guillot_jacobian(&p, &theta, None, None, &mut jac).unwrap();
/// // T is homogeneous of degree 1 in (T_irr, T_int): T = T_irr ∂T/∂T_irr + T_int ∂T/∂T_int
/// let mut t = [0.0; 2];
/// respect::tp_guillot(&p, &theta, None, &mut t).unwrap();
/// assert!((1200.0 * jac[4] + 100.0 * jac[5] - t[0]).abs() < 1e-9 * t[0]);
/// ```
pub fn tp_guillot_jacobian(
    pressure: &[f64],
    params: &[f64; GUILLOT_NPARAMS],
    gravity: Option<&[f64]>,
    mut temp: Option<&mut [f64]>,
    jac: &mut [f64],
) -> crate::Result<()> {
    let q = check(pressure, params, gravity)?;
    let n = pressure.len();
    ensure_len(
        jac.len(),
        n.checked_mul(GUILLOT_NPARAMS).ok_or(Error::BadLength)?,
    )?;
    if let Some(t) = &temp {
        ensure_len(t.len(), n)?;
    }
    if q.t_irr == 0.0 && q.t_int == 0.0 {
        return Err(Error::Domain);
    }
    let al = q.alpha;
    let jchunks = jac.chunks_mut(GUILLOT_NPARAMS * CHUNK);
    for (c, (p, jrows)) in pressure.chunks(CHUNK).zip(jchunks).enumerate() {
        let m = p.len();
        let mut tau_b = [0.0; CHUNK];
        for (i, (t, &p)) in tau_b[..m].iter_mut().zip(p).enumerate() {
            *t = tau(q.kappa, p, gravity, c * CHUNK + i);
        }
        // E1, E2 of both streams over the chunk (vectorised, same bits as expn)
        let mut x = [[0.0; CHUNK]; 2];
        let mut e = [[[0.0; CHUNK]; 2]; 2];
        for (k, (x, e)) in x.iter_mut().zip(e.iter_mut()).enumerate() {
            for (x, &t) in x[..m].iter_mut().zip(&tau_b[..m]) {
                *x = q.gamma[k] * t;
            }
            let [e1, e2] = e;
            crate::special::expint_low_order::fill::<1>(&x[..m], &mut e1[..m]);
            crate::special::expint_low_order::fill::<2>(&x[..m], &mut e2[..m]);
        }
        let ([x1, x2], [[e11, e21], [e12, e22]]) = (&x, &e);
        let s1 = x1.iter().zip(e11).zip(e21);
        let s2 = x2.iter().zip(e12).zip(e22);
        let rows = jrows.chunks_exact_mut(GUILLOT_NPARAMS).zip(&tau_b[..m]);
        for (i, ((row, &tau), (((&x1, &e11), &e21), ((&x2, &e12), &e22)))) in
            rows.zip(s1.zip(s2)).enumerate()
        {
            let (xi1, t1, g1) = xi_deriv(q.gamma[0], tau, x1, e11, e21);
            let (xi2, t2, g2) = xi_deriv(q.gamma[1], tau, x2, e12, e22);
            let (t, s) = temperature_and_sum(&q, tau, xi1, xi2);
            if let Some(o) = temp
                .as_deref_mut()
                .and_then(|out| out.get_mut(c * CHUNK + i))
            {
                *o = t;
            }
            let f = t / (4.0 * s);
            let ds = [
                LN_10 * (q.t_int4 * tau + q.t_irr4 * ((1.0 - al) * t1 + al * t2)),
                LN_10 * q.t_irr4 * (1.0 - al) * g1,
                LN_10 * q.t_irr4 * al * g2,
                q.t_irr4 * (xi2 - xi1),
                4.0 * q.t_irr * q.t_irr * q.t_irr * ((1.0 - al) * xi1 + al * xi2),
                4.0 * q.t_int * q.t_int * q.t_int * (2.0 / 3.0 + tau),
            ];
            for (r, d) in row.iter_mut().zip(ds) {
                *r = f * d;
            }
        }
    }
    Ok(())
}

#[cfg(all(test, feature = "std"))]
mod tests {
    #[test]
    fn pow10_within_2_ulp_of_pow() {
        let mut worst = 0f64;
        for i in 0..=200_000 {
            let v = -12.0 + 24.0 * f64::from(i) / 200_000.0;
            let (got, want) = (super::pow10(v), 10f64.powf(v));
            worst = worst.max((got - want).abs() / (want * f64::EPSILON));
        }
        println!("pow10: max {worst:.3} (relative, units of EPSILON) vs f64::powf");
        assert!(worst <= 2.0, "{worst}");
        assert_eq!(super::pow10(0.0), 1.0);
    }
}
