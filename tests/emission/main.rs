//! Emission kernels: Pyrat Bay parity (optical depth, TRAPEZOID intensity,
//! default angles), exactness of LINEAR, convergence order, fluxes, cloud deck,
//! Jacobians against finite differences, and bad input.
#[path = "../common/mod.rs"]
mod common;

use common::{rel, write_table};
use respect::{
    cloud_deck, flux, flux_e3, flux_jacobian, gauss_legendre_mu, intensity, intensity_jacobian,
    optical_depth, optical_depth_pressure, pyratbay_angles, Angles, Column, Error, RtScheme,
};
use std::f64::consts::PI;

/// SplitMix64: a small seeded generator for the test inputs.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn uniform(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

fn seed() -> u64 {
    std::env::var("RESPECT_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20211)
}

/// A realistic column: altitudes over 61 layers, log-uniform random extinction.
fn random_column(rng: &mut Rng, nl: usize, nw: usize) -> (Vec<f64>, Vec<f64>) {
    let alt: Vec<f64> = (0..nl)
        .map(|k| 1e8 * (1.0 - k as f64 / (nl - 1) as f64))
        .collect();
    let ext: Vec<f64> = (0..nl * nw)
        .map(|i| {
            let k = (i / nw) as f64;
            // extinction grows with depth (pressure) and is log-uniform in 4 dex
            10f64.powf(rng.uniform(-4.0, 0.0) + 6.0 * k / nl as f64 - 9.0)
        })
        .collect();
    (ext, alt)
}

fn rows(v: &[f64], nw: usize) -> Vec<Vec<f64>> {
    v.chunks(nw).map(|r| r.to_vec()).collect()
}

fn col_of(v: &[f64]) -> Vec<Vec<f64>> {
    v.iter().map(|&x| vec![x]).collect()
}

#[test]
fn pyratbay_parity() {
    let Some(py) = common::pyratbay_python() else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("respect_emission_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut rng = Rng(seed());
    let (nl, nw) = (61, 300);
    let (ext, alt) = random_column(&mut rng, nl, nw);
    let (itop, tau_max) = (2usize, 20.0);
    let mut tau = vec![0.0; nl * nw];
    let mut ideep = vec![0i32; nw];
    optical_depth(&ext, &alt, nw, itop, tau_max, &mut tau, &mut ideep).unwrap();
    // realistic ideep: a spread over the column
    let spread = ideep.iter().max().unwrap() - ideep.iter().min().unwrap();
    assert!(spread > 10, "ideep spread {spread}");
    write_table(&dir.join("od_ext.txt"), &rows(&ext, nw));
    write_table(&dir.join("od_alt.txt"), &col_of(&alt));
    write_table(&dir.join("od_params.txt"), &[vec![itop as f64, tau_max]]);
    // intensity inputs: the same column, B from a Guillot-like warm profile
    let wn: Vec<f64> = (0..nw).map(|w| 1800.0 + 25.0 * w as f64).collect();
    let temp: Vec<f64> = (0..nl)
        .map(|k| 900.0 + 800.0 * (k as f64 / nl as f64).powi(2))
        .collect();
    let mut bb = vec![0.0; nl * nw];
    respect::planck_wn_2d(&wn, &temp, &mut bb).unwrap();
    // a few wavenumbers with Pyrat Bay's one-layer case and ideep = itop
    let mut rt_ideep = ideep.clone();
    rt_ideep[0] = itop as i32 + 1;
    rt_ideep[1] = itop as i32;
    rt_ideep[2] = nl as i32 - 1;
    // Pyrat Bay's default angles and one more (μ = 0.3)
    let (pbm, _) = pyratbay_angles();
    let mu = [pbm[0], pbm[1], pbm[2], pbm[3], pbm[4], 0.3];
    write_table(&dir.join("rt_tau.txt"), &rows(&tau, nw));
    write_table(&dir.join("rt_bb.txt"), &rows(&bb, nw));
    write_table(
        &dir.join("rt_ideep.txt"),
        &col_of(&rt_ideep.iter().map(|&d| d as f64).collect::<Vec<_>>()),
    );
    write_table(&dir.join("rt_mu.txt"), &col_of(&mu));
    write_table(&dir.join("rt_itop.txt"), &[vec![itop as f64]]);
    let script = common::root().join("tests/emission/pyratbay_parity.py");
    common::run_python(&py, &script, &[dir.to_str().unwrap()]);

    // optical depth and ideep
    let pb_depth = common::read_table(&dir.join("od_depth.txt"));
    let pb_ideep = common::read_table(&dir.join("od_ideep.txt"));
    let mut worst = 0f64;
    for w in 0..nw {
        assert_eq!(ideep[w] as f64, pb_ideep[w][0], "ideep at w = {w}");
        for k in 0..=ideep[w] as usize {
            worst = worst.max(rel(tau[k * nw + w], pb_depth[k][w]));
        }
    }
    println!("optical depth: max rel diff {worst:.2e} vs Pyrat Bay (rows <= ideep), ideep equal");
    assert!(worst <= 1e-14, "optical depth rel {worst:e}");

    // TRAPEZOID intensity
    let pb_int = common::read_table(&dir.join("rt_intensity.txt"));
    let col = Column {
        tau: &tau,
        bbody: &bb,
        nwave: nw,
        ideep: Some(&rt_ideep),
        itop,
    };
    let mut out = vec![0.0; mu.len() * nw];
    intensity(&col, &mu, RtScheme::Trapezoid, &mut out).unwrap();
    let mut worst = 0f64;
    for j in 0..mu.len() {
        for w in 0..nw {
            worst = worst.max(rel(out[j * nw + w], pb_int[j][w]));
        }
    }
    println!(
        "TRAPEZOID intensity: max rel diff {worst:.2e} vs Pyrat Bay ({} mu x {nw} wn)",
        mu.len()
    );
    assert!(worst <= 1e-12, "intensity rel {worst:e}");

    // default angles
    let pb_ang = common::read_table(&dir.join("pb_angles.txt"));
    let (m, wt) = pyratbay_angles();
    for j in 0..5 {
        assert!(
            rel(m[j], pb_ang[0][j]) <= 1e-15 || (m[j] - pb_ang[0][j]).abs() < 1e-16,
            "mu {j}"
        );
        assert!(
            rel(wt[j], pb_ang[1][j]) <= 1e-15,
            "weight {j}: {} {}",
            wt[j],
            pb_ang[1][j]
        );
    }
    // flux with Pyrat Bay's angles = Σ_j W_j I_j of Pyrat Bay's intensities (its `spec.spectrum`)
    let mut f = vec![0.0; nw];
    flux(&col, Angles::PyratBay, RtScheme::Trapezoid, &mut f).unwrap();
    let mut worst = 0f64;
    for w in 0..nw {
        let want: f64 = (0..5).map(|j| pb_ang[1][j] * pb_int[j][w]).sum();
        worst = worst.max(rel(f[w], want));
    }
    println!("flux (Pyrat Bay angles, TRAPEZOID): max rel diff {worst:.2e} vs Pyrat Bay's Σ W I");
    assert!(worst <= 1e-12, "flux rel {worst:e}");
    std::fs::remove_dir_all(&dir).ok();
}

/// Analytic intensity of B = a + bτ with the boundary at τ_b (τ[itop] = 0).
fn linear_exact(a: f64, b: f64, tau_b: f64, mu: f64) -> f64 {
    a + b * mu * -(-tau_b / mu).exp_m1()
}

/// Grids of every kind of spacing: very thin, thin, uniform, thick.
fn grids() -> Vec<Vec<f64>> {
    let mut g = vec![];
    g.push((0..61).map(|k| 20.0 * k as f64 / 60.0).collect());
    g.push(
        (0..61)
            .map(|k| {
                if k == 0 {
                    0.0
                } else {
                    1e-10 * 10f64.powf(k as f64 / 5.0)
                }
            })
            .collect(),
    );
    g.push(vec![
        0.0, 1e-300, 1e-200, 1e-14, 1e-9, 1e-9, 3e-5, 0.0199, 0.0399, 0.0601, 0.11, 0.3, 2.0, 40.0,
        800.0,
    ]);
    g.push(vec![0.0, 1e-5, 2e-5, 3e-5, 4e-5]);
    g.push(vec![0.0, 500.0, 1000.0]);
    g
}

#[test]
fn linear_is_exact_for_isothermal_and_linear_sources() {
    let mus = [1.0, 0.9, 0.5, 0.17, 0.01, 1e-4];
    let mut worst = 0f64;
    for t in grids() {
        let nl = t.len();
        let tb = t[nl - 1];
        for (a, b) in [(3.0, 0.0), (2.5, 0.7), (100.0, -0.01), (1e-3, 5.0)] {
            let bb: Vec<f64> = t.iter().map(|&x| a + b * x).collect();
            let mut out = vec![0.0; mus.len()];
            intensity(&Column::new(&t, &bb, 1), &mus, RtScheme::Linear, &mut out).unwrap();
            for (j, &m) in mus.iter().enumerate() {
                let want = linear_exact(a, b, tb, m);
                let r = rel(out[j], want);
                worst = worst.max(r);
                assert!(
                    r <= 1e-13,
                    "grid {t:?} a {a} b {b} mu {m}: {} vs {want} ({r:e})",
                    out[j]
                );
            }
        }
    }
    println!("LINEAR: max rel error {worst:.2e} on isothermal/linear sources over all grids");
}

#[test]
fn linear_second_order_and_better_than_trapezoid() {
    // B = e^(aτ) on [0, T], exact I = (1 − e^(−(1/μ − a)T)) / (1 − aμ) + e^((a − 1/μ)T)
    let (a, tt, mu): (f64, f64, f64) = (0.3, 10.0, 0.5);
    let exact = (1.0 - (-(1.0 / mu - a) * tt).exp()) / (1.0 - a * mu) + ((a - 1.0 / mu) * tt).exp();
    let mut pts = vec![];
    for n in [10usize, 20, 40, 80, 160] {
        let t: Vec<f64> = (0..=n).map(|k| tt * k as f64 / n as f64).collect();
        let bb: Vec<f64> = t.iter().map(|&x| (a * x).exp()).collect();
        let col = Column::new(&t, &bb, 1);
        let (mut il, mut it) = ([0.0], [0.0]);
        intensity(&col, &[mu], RtScheme::Linear, &mut il).unwrap();
        intensity(&col, &[mu], RtScheme::Trapezoid, &mut it).unwrap();
        let (el, et) = (rel(il[0], exact), rel(it[0], exact));
        println!("n = {n:4}: LINEAR err {el:.3e}, TRAPEZOID err {et:.3e}");
        assert!(el < et, "LINEAR must beat TRAPEZOID at n = {n}");
        pts.push(((tt / n as f64).ln(), el.ln()));
    }
    let np = pts.len() as f64;
    let (sx, sy) = pts.iter().fold((0.0, 0.0), |s, p| (s.0 + p.0, s.1 + p.1));
    let (mx, my) = (sx / np, sy / np);
    let slope = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum::<f64>()
        / pts.iter().map(|p| (p.0 - mx).powi(2)).sum::<f64>();
    println!("LINEAR error vs layer thickness: fitted slope {slope:.3}");
    assert!((slope - 2.0).abs() < 0.1, "slope {slope}");
}

#[test]
fn isothermal_flux_is_pi_b() {
    let t: Vec<f64> = vec![0.0, 1e-6, 0.01, 0.3, 1.0, 5.0, 40.0, 90.0];
    let bb = vec![4.2; t.len()];
    let col = Column::new(&t, &bb, 1);
    let want = PI * 4.2;
    let (m, w) = pyratbay_angles();
    for scheme in [RtScheme::Linear, RtScheme::Trapezoid] {
        for angles in [
            Angles::GaussLegendre(1),
            Angles::GaussLegendre(7),
            Angles::GaussLegendre(64),
            Angles::PyratBay,
            Angles::Custom {
                mu: &m,
                weights: &w,
            },
        ] {
            let mut f = [0.0];
            flux(&col, angles, scheme, &mut f).unwrap();
            assert!(rel(f[0], want) <= 1e-13, "{angles:?} {scheme:?}: {}", f[0]);
        }
    }
    let mut f = [0.0];
    flux_e3(&col, &mut f).unwrap();
    assert!(rel(f[0], want) <= 1e-13, "E3 {}", f[0]);
}

#[test]
fn gauss_legendre_nodes() {
    let (mut m, mut w) = ([0.0; 2], [0.0; 2]);
    gauss_legendre_mu(&mut m, &mut w).unwrap();
    let x = 1.0 / 3f64.sqrt();
    assert!(rel(m[0], 0.5 * (1.0 + x)) < 1e-15 && rel(m[1], 0.5 * (1.0 - x)) < 1e-15);
    for n in [3usize, 10, 33, 64] {
        let (mut m, mut w) = (vec![0.0; n], vec![0.0; n]);
        gauss_legendre_mu(&mut m, &mut w).unwrap();
        // Σ W μ^p = 2π ∫ μ^(p+1) dμ = 2π / (p + 2), exact for p + 1 ≤ 2n − 1
        for p in 0..(2 * n - 2).min(40) {
            let s: f64 = m.iter().zip(&w).map(|(m, w)| w * m.powi(p as i32)).sum();
            assert!(
                rel(s, 2.0 * PI / (p as f64 + 2.0)) < 1e-13,
                "n {n} p {p}: {s}"
            );
        }
    }
    assert_eq!(
        gauss_legendre_mu(&mut [0.0; 65], &mut [0.0; 65]),
        Err(Error::Domain)
    );
    assert_eq!(gauss_legendre_mu(&mut [], &mut []), Err(Error::Domain));
}

#[test]
fn gauss_flux_converges_to_e3() {
    let mut rng = Rng(seed() + 1);
    let (nl, nw) = (40, 4);
    let (ext, alt) = random_column(&mut rng, nl, nw);
    let mut tau = vec![0.0; nl * nw];
    let mut ideep = vec![0; nw];
    optical_depth(&ext, &alt, nw, 0, 20.0, &mut tau, &mut ideep).unwrap();
    let bb: Vec<f64> = (0..nl * nw)
        .map(|i| 1.0 + (i / nw) as f64 * 0.05 + rng.uniform(0.0, 0.1))
        .collect();
    let col = Column {
        tau: &tau,
        bbody: &bb,
        nwave: nw,
        ideep: Some(&ideep),
        itop: 0,
    };
    let mut fe = vec![0.0; nw];
    flux_e3(&col, &mut fe).unwrap();
    let mut prev = f64::INFINITY;
    for n in [2usize, 4, 8, 16, 32, 64] {
        let mut f = vec![0.0; nw];
        flux(&col, Angles::GaussLegendre(n), RtScheme::Linear, &mut f).unwrap();
        let err = (0..nw).map(|w| rel(f[w], fe[w])).fold(0.0, f64::max);
        println!("Gauss-Legendre order {n:2}: max rel diff to E3 flux {err:.3e}");
        assert!(err < prev || err < 1e-13, "no convergence at order {n}");
        prev = err;
    }
    assert!(prev < 1e-8, "order 64 still {prev:e} from E3");
}

fn planck_dt(wn: f64, t: f64) -> f64 {
    // ∂B/∂T = B x eˣ / ((eˣ − 1) T), x = c2 wn / T
    let c2 = respect::PLANCK_H * respect::SPEED_OF_LIGHT / respect::BOLTZMANN_K;
    let x = c2 * wn / t;
    respect::planck_wn(wn, t) * x / (-(-x).exp_m1()) / t
}

#[test]
fn jacobians_match_finite_differences() {
    let mut rng = Rng(seed() + 2);
    let (nl, nw) = (12, 3);
    let mut tau = vec![0.0; nl * nw];
    for w in 0..nw {
        for k in 1..nl {
            tau[k * nw + w] = tau[(k - 1) * nw + w] + 10f64.powf(rng.uniform(-3.0, 0.5));
        }
    }
    let wn = [1000.0, 2000.0, 4000.0];
    let temp: Vec<f64> = (0..nl).map(|k| 1000.0 + 60.0 * k as f64).collect();
    let bfor = |temp: &[f64]| {
        let mut b = vec![0.0; nl * nw];
        respect::planck_wn_2d(&wn, temp, &mut b).unwrap();
        b
    };
    let bb = bfor(&temp);
    let dbdt: Vec<f64> = (0..nl * nw)
        .map(|i| planck_dt(wn[i % nw], temp[i / nw]))
        .collect();
    let ideep = [nl as i32 - 1, 3, 5];
    let mu = [1.0, 0.4];
    let (pm, pw) = pyratbay_angles();
    let mut worst = 0f64;
    for scheme in [RtScheme::Trapezoid, RtScheme::Linear] {
        for itop in [0usize, 2] {
            let mk = |b: &'_ [f64]| -> Vec<f64> {
                let col = Column {
                    tau: &tau,
                    bbody: b,
                    nwave: nw,
                    ideep: Some(&ideep),
                    itop,
                };
                let mut o = vec![0.0; mu.len() * nw + nw];
                intensity(&col, &mu, scheme, &mut o[..mu.len() * nw]).unwrap();
                flux(
                    &col,
                    Angles::Custom {
                        mu: &pm,
                        weights: &pw,
                    },
                    scheme,
                    &mut o[mu.len() * nw..],
                )
                .unwrap();
                o
            };
            let col = Column {
                tau: &tau,
                bbody: &bb,
                nwave: nw,
                ideep: Some(&ideep),
                itop,
            };
            let mut jb = vec![0.0; mu.len() * nl * nw];
            let mut jt = vec![0.0; mu.len() * nl * nw];
            let mut fb = vec![0.0; nl * nw];
            let mut ft = vec![0.0; nl * nw];
            intensity_jacobian(&col, &mu, scheme, None, &mut jb).unwrap();
            intensity_jacobian(&col, &mu, scheme, Some(&dbdt), &mut jt).unwrap();
            let ang = Angles::Custom {
                mu: &pm,
                weights: &pw,
            };
            flux_jacobian(&col, ang, scheme, None, &mut fb).unwrap();
            flux_jacobian(&col, ang, scheme, Some(&dbdt), &mut ft).unwrap();
            for k in 0..nl {
                // ∂/∂T[k]: perturb the temperature of layer k (all wavenumbers);
                // central differences at h and h/2 combined by Richardson (error O(h⁴))
                let fd_t = |h: f64| {
                    let (mut tp, mut tm) = (temp.clone(), temp.clone());
                    tp[k] += h;
                    tm[k] -= h;
                    let (ip, im) = (mk(&bfor(&tp)), mk(&bfor(&tm)));
                    ip.iter()
                        .zip(&im)
                        .map(|(a, b)| (a - b) / (2.0 * h))
                        .collect::<Vec<f64>>()
                };
                let h = 2e-3 * temp[k];
                let (d1, d2) = (fd_t(h), fd_t(0.5 * h));
                let fdt: Vec<f64> = d1
                    .iter()
                    .zip(&d2)
                    .map(|(a, b)| (4.0 * b - a) / 3.0)
                    .collect();
                // ∂/∂B[k]: I is linear in B, so a central difference is exact up to rounding
                let (mut bp, mut bm) = (bb.clone(), bb.clone());
                for w in 0..nw {
                    bp[k * nw + w] *= 1.0 + 1e-3;
                    bm[k * nw + w] *= 1.0 - 1e-3;
                }
                let (jp, jm) = (mk(&bp), mk(&bm));
                for w in 0..nw {
                    let db = 2e-3 * bb[k * nw + w];
                    // 1e-6 relative, with a floor of 1e-10 of the output's largest
                    // derivative (the rounding of the differences); zeros must be exact
                    let mut check = |got: f64, fd: f64, scale: f64, what: &str| {
                        if got == 0.0 || fd.abs() <= 1e-10 * scale {
                            assert!(
                                (got - fd).abs() <= 1e-10 * scale,
                                "{what} {scheme:?} itop {itop} k {k} w {w}: {got} vs {fd}"
                            );
                            return;
                        }
                        let e = rel(got, fd);
                        worst = worst.max(e);
                        assert!(
                            e <= 1e-6,
                            "{what} {scheme:?} itop {itop} k {k} w {w}: {got} vs {fd} ({e:e})"
                        );
                    };
                    for j in 0..=mu.len() {
                        let o = j * nw + w;
                        let fdb = (jp[o] - jm[o]) / db;
                        let (gt, gb, st, sb) = if j < mu.len() {
                            let at = |a: &[f64], kk: usize| a[j * nl * nw + kk * nw + w];
                            let st = (0..nl).map(|kk| at(&jt, kk).abs()).fold(0.0, f64::max);
                            let sb = (0..nl).map(|kk| at(&jb, kk).abs()).fold(0.0, f64::max);
                            (at(&jt, k), at(&jb, k), st, sb)
                        } else {
                            let st = (0..nl).map(|kk| ft[kk * nw + w].abs()).fold(0.0, f64::max);
                            let sb = (0..nl).map(|kk| fb[kk * nw + w].abs()).fold(0.0, f64::max);
                            (ft[k * nw + w], fb[k * nw + w], st, sb)
                        };
                        let what = if j < mu.len() { "I" } else { "F" };
                        check(gt, fdt[o], st, what);
                        check(gb, fdb, sb, what);
                    }
                }
            }
        }
    }
    println!(
        "Jacobians (dI/dB, dI/dT, dF/dB, dF/dT) vs central differences: max rel error {worst:.2e}"
    );
}

#[test]
fn optical_depth_pressure_matches_altitude_form() {
    // hydrostatic: dz = −dp/(ρ g), extinction e = κρ ⇒ e dz = −κ dp / g: with ρ = 1 g/cm³
    // and altitude z = −10⁶ p / g the two forms coincide.
    let (nl, nw) = (20, 3);
    let g = 980.0;
    let p: Vec<f64> = (0..nl).map(|k| 1e-6 * 10f64.powf(k as f64 * 0.4)).collect();
    let z: Vec<f64> = p.iter().map(|&p| -1e6 * p / g).collect();
    let kappa: Vec<f64> = (0..nl * nw)
        .map(|i| 0.01 * (1.0 + (i % 7) as f64))
        .collect();
    let (mut t1, mut t2) = (vec![0.0; nl * nw], vec![0.0; nl * nw]);
    let (mut d1, mut d2) = (vec![0; nw], vec![0; nw]);
    optical_depth(&kappa, &z, nw, 1, 5.0, &mut t1, &mut d1).unwrap();
    optical_depth_pressure(&kappa, &p, &[g], nw, 1, 5.0, &mut t2, &mut d2).unwrap();
    assert_eq!(d1, d2);
    for i in 0..nl * nw {
        assert!(
            (t1[i] - t2[i]).abs() <= 1e-13 * t1[i].max(1e-300),
            "{i}: {} {}",
            t1[i],
            t2[i]
        );
    }
    let gv = vec![g; nl];
    optical_depth_pressure(&kappa, &p, &gv, nw, 1, 5.0, &mut t1, &mut d1).unwrap();
    assert_eq!(t1, t2);
}

#[test]
fn cloud_deck_cuts_the_column() {
    let (nl, nw) = (6, 2);
    let p = [1e-4, 1e-3, 1e-2, 1e-1, 1.0, 10.0];
    let mut tau: Vec<f64> = (0..nl * nw)
        .map(|i| ((i / nw) as f64).powi(2) * (1 + i % nw) as f64)
        .collect();
    let mut bb: Vec<f64> = (0..nl * nw).map(|i| 1.0 + (i / nw) as f64).collect();
    let mut ideep = [5, 2];
    let (t0, b0) = (tau.clone(), bb.clone());
    // a deck exactly on layer 3 equals cutting the column there
    let ic = cloud_deck(&p, 1e-1, &mut tau, &mut bb, &mut ideep).unwrap();
    assert_eq!((ic, ideep), (3, [3, 2]));
    assert_eq!((&tau, &bb), (&t0, &b0));
    let col = Column {
        tau: &tau,
        bbody: &bb,
        nwave: nw,
        ideep: Some(&ideep),
        itop: 0,
    };
    let mut i1 = [0.0; 2];
    intensity(&col, &[0.6], RtScheme::Linear, &mut i1).unwrap();
    let cut = Column {
        tau: &t0[..4 * nw],
        bbody: &b0[..4 * nw],
        nwave: nw,
        ideep: Some(&[3, 2]),
        itop: 0,
    };
    let mut i2 = [0.0; 2];
    intensity(&cut, &[0.6], RtScheme::Linear, &mut i2).unwrap();
    assert_eq!(i1, i2);
    // between layers: linear interpolation in pressure of row icloud
    let (mut tau, mut bb, mut ideep) = (t0.clone(), b0.clone(), [5, 5]);
    let ic = cloud_deck(&p, 0.55, &mut tau, &mut bb, &mut ideep).unwrap();
    assert_eq!((ic, ideep), (4, [4, 4]));
    let f = (0.55 - 0.1) / 0.9;
    assert!(rel(bb[4 * nw], b0[3 * nw] + f * (b0[4 * nw] - b0[3 * nw])) < 1e-15);
    assert!(
        rel(
            tau[4 * nw + 1],
            t0[3 * nw + 1] + f * (t0[4 * nw + 1] - t0[3 * nw + 1])
        ) < 1e-15
    );
    // below the bottom: nothing changes but the index
    let (mut tau, mut bb, mut ideep) = (t0.clone(), b0.clone(), [5, 1]);
    assert_eq!(cloud_deck(&p, 100.0, &mut tau, &mut bb, &mut ideep), Ok(5));
    assert_eq!((&tau, &bb, ideep), (&t0, &b0, [5, 1]));
    // bad input leaves everything untouched
    for (pc, want) in [(1e-5, Error::Domain), (f64::NAN, Error::NonFinite)] {
        assert_eq!(cloud_deck(&p, pc, &mut tau, &mut bb, &mut ideep), Err(want));
    }
    let mut badi = [6, 0];
    assert_eq!(
        cloud_deck(&p, 0.5, &mut tau, &mut bb, &mut badi),
        Err(Error::Domain)
    );
    let pd = [1e-4, 1e-3, 1e-3, 1e-1, 1.0, 10.0];
    assert_eq!(
        cloud_deck(&pd, 0.5, &mut tau, &mut bb, &mut ideep),
        Err(Error::NotMonotonic)
    );
    assert_eq!((&tau, &bb, ideep), (&t0, &b0, [5, 1]));
}

#[test]
fn optical_depth_semantics() {
    // Pyrat Bay: the cut test is inclusive and starts below itop
    let ext = [1.0; 10];
    let z = [4.0, 3.0, 2.0, 1.0, 0.0];
    let (mut tau, mut ideep) = ([9.0; 10], [9; 2]);
    optical_depth(&ext, &z, 2, 0, 2.0, &mut tau, &mut ideep).unwrap();
    assert_eq!(ideep, [2, 2]);
    assert_eq!(tau, [0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 4.0, 4.0]);
    optical_depth(&ext, &z, 2, 1, 0.0, &mut tau, &mut ideep).unwrap();
    assert_eq!(ideep, [2, 2]);
    assert_eq!(&tau[..6], &[0.0, 0.0, 0.0, 0.0, 1.0, 1.0]);
    optical_depth(&ext, &z, 2, 4, 0.0, &mut tau, &mut ideep).unwrap();
    assert_eq!((ideep, tau), ([4, 4], [0.0; 10]));
    optical_depth(&ext, &z, 2, 0, f64::INFINITY, &mut tau, &mut ideep).unwrap();
    assert_eq!(ideep, [4, 4]);
}

#[test]
fn bad_input_each_has_its_status_and_leaves_outputs_untouched() {
    let nw = 2;
    let tau = [0.0, 0.0, 1.0, 2.0, 3.0, 4.0];
    let bb = [1.0; 6];
    let mu = [1.0, 0.5];
    let ok = Column {
        tau: &tau,
        bbody: &bb,
        nwave: nw,
        ideep: None,
        itop: 0,
    };
    let canary = 1234.5678;
    let mut out = [canary; 4];
    let mut fo = [canary; 2];
    let mut jo = [canary; 12];
    let mut fj = [canary; 6];
    let mut check = |col: Column, mu: &[f64], want: Error| {
        for s in [RtScheme::Trapezoid, RtScheme::Linear] {
            assert_eq!(
                intensity(&col, mu, s, &mut out),
                Err(want),
                "{col:?} {mu:?}"
            );
            assert_eq!(intensity_jacobian(&col, mu, s, None, &mut jo), Err(want));
            if !mu.is_empty() && mu.len() == 2 {
                let ang = Angles::Custom {
                    mu,
                    weights: &[1.0, 2.0],
                };
                assert_eq!(flux(&col, ang, s, &mut fo), Err(want));
                assert_eq!(flux_jacobian(&col, ang, s, None, &mut fj), Err(want));
            }
        }
        if mu == [1.0, 0.5] {
            assert_eq!(flux_e3(&col, &mut fo), Err(want));
        }
    };
    let dec = [0.0, 0.0, 1.0, 2.0, 0.5, 4.0];
    let neg = [-1.0, 0.0, 1.0, 2.0, 3.0, 4.0];
    let nan = [0.0, 0.0, f64::NAN, 2.0, 3.0, 4.0];
    let inf = [0.0, 0.0, 1.0, 2.0, 3.0, f64::INFINITY];
    check(Column { tau: &dec, ..ok }, &mu, Error::NotMonotonic);
    check(Column { tau: &neg, ..ok }, &mu, Error::Domain);
    // negative below itop is a decrease with depth
    let negdeep = [0.0, 0.0, 1.0, 2.0, -1.0, 4.0];
    check(
        Column {
            tau: &negdeep,
            ..ok
        },
        &mu,
        Error::NotMonotonic,
    );
    check(Column { tau: &nan, ..ok }, &mu, Error::NonFinite);
    check(Column { bbody: &inf, ..ok }, &mu, Error::NonFinite);
    check(ok, &[1.0, 0.0], Error::Domain);
    check(ok, &[1.0, 1.5], Error::Domain);
    check(ok, &[1.0, f64::NAN], Error::NonFinite);
    check(ok, &[], Error::BadLength);
    check(
        Column {
            ideep: Some(&[2, 3]),
            ..ok
        },
        &mu,
        Error::Domain,
    );
    check(
        Column {
            ideep: Some(&[0, 2]),
            itop: 1,
            ..ok
        },
        &mu,
        Error::Domain,
    );
    check(
        Column {
            ideep: Some(&[-1, 2]),
            ..ok
        },
        &mu,
        Error::Domain,
    );
    check(Column { itop: 3, ..ok }, &mu, Error::Domain);
    check(Column { nwave: 0, ..ok }, &mu, Error::BadLength);
    check(
        Column {
            tau: &[],
            bbody: &[],
            ..ok
        },
        &mu,
        Error::BadLength,
    );
    check(
        Column {
            bbody: &bb[..4],
            ..ok
        },
        &mu,
        Error::BadLength,
    );
    check(
        Column {
            ideep: Some(&[2]),
            ..ok
        },
        &mu,
        Error::BadLength,
    );
    // τ below ideep is not read: a NaN there is fine
    let below = [0.0, 0.0, 1.0, 2.0, f64::NAN, f64::NAN];
    let c = Column {
        tau: &below,
        ideep: Some(&[1, 1]),
        ..ok
    };
    let mut o2 = [0.0; 4];
    intensity(&c, &mu, RtScheme::Linear, &mut o2).unwrap();
    // quadrature orders
    for s in [RtScheme::Trapezoid, RtScheme::Linear] {
        assert_eq!(
            flux(&ok, Angles::GaussLegendre(0), s, &mut fo),
            Err(Error::Domain)
        );
        assert_eq!(
            flux(&ok, Angles::GaussLegendre(65), s, &mut fo),
            Err(Error::Domain)
        );
        assert_eq!(
            flux(
                &ok,
                Angles::Custom {
                    mu: &mu,
                    weights: &[1.0]
                },
                s,
                &mut fo
            ),
            Err(Error::BadLength)
        );
        assert_eq!(
            flux(
                &ok,
                Angles::Custom {
                    mu: &mu,
                    weights: &[1.0, f64::NAN]
                },
                s,
                &mut fo
            ),
            Err(Error::NonFinite)
        );
        assert_eq!(intensity(&ok, &mu, s, &mut [0.0; 3]), Err(Error::BadLength));
        assert_eq!(
            intensity_jacobian(&ok, &mu, s, Some(&[1.0; 5]), &mut jo),
            Err(Error::BadLength)
        );
        assert_eq!(
            intensity_jacobian(&ok, &mu, s, Some(&inf), &mut jo),
            Err(Error::NonFinite)
        );
    }
    assert_eq!(RtScheme::from_i32(2), Err(Error::BadOption));
    assert_eq!(RtScheme::from_i32(-1), Err(Error::BadOption));
    assert!(out
        .iter()
        .chain(&fo)
        .chain(&jo)
        .chain(&fj)
        .all(|&v| v == canary));

    // optical depth
    let ext = [1.0; 6];
    let z = [2.0, 1.0, 0.0];
    let (mut t, mut d) = ([canary; 6], [7i32; 2]);
    let g = [980.0];
    let p = [0.1, 1.0, 10.0];
    assert_eq!(
        optical_depth(&ext, &z, 2, 3, 1.0, &mut t, &mut d),
        Err(Error::Domain)
    );
    assert_eq!(
        optical_depth(&ext, &z, 0, 0, 1.0, &mut t, &mut d),
        Err(Error::BadLength)
    );
    assert_eq!(
        optical_depth(&ext, &z, 2, 0, f64::NAN, &mut t, &mut d),
        Err(Error::NonFinite)
    );
    assert_eq!(
        optical_depth(&ext, &z, 2, 0, -1.0, &mut t, &mut d),
        Err(Error::Domain)
    );
    assert_eq!(
        optical_depth(&ext, &[2.0, 2.0, 0.0], 2, 0, 1.0, &mut t, &mut d),
        Err(Error::NotMonotonic)
    );
    assert_eq!(
        optical_depth(&ext, &[2.0, f64::NAN, 0.0], 2, 0, 1.0, &mut t, &mut d),
        Err(Error::NonFinite)
    );
    let nege = [1.0, -1.0, 1.0, 1.0, 1.0, 1.0];
    assert_eq!(
        optical_depth(&nege, &z, 2, 0, 1.0, &mut t, &mut d),
        Err(Error::Domain)
    );
    assert_eq!(
        optical_depth(&ext[..4], &z, 2, 0, 1.0, &mut t, &mut d),
        Err(Error::BadLength)
    );
    assert_eq!(
        optical_depth_pressure(&ext, &p, &[0.0], 2, 0, 1.0, &mut t, &mut d),
        Err(Error::Domain)
    );
    assert_eq!(
        optical_depth_pressure(&ext, &p, &[1.0, 2.0], 2, 0, 1.0, &mut t, &mut d),
        Err(Error::BadLength)
    );
    assert_eq!(
        optical_depth_pressure(&ext, &[1.0, 0.1, 10.0], &g, 2, 0, 1.0, &mut t, &mut d),
        Err(Error::NotMonotonic)
    );
    assert!(t.iter().all(|&v| v == canary) && d == [7, 7]);
}
