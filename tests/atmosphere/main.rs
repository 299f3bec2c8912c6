//! Temperature profiles: live Pyrat Bay 2.1.2 parity, the published WASP-43b
//! Madhu profiles, analytic Jacobians against finite differences, physics
//! limits, the smoothing kernel and bad input.
#[path = "../common/mod.rs"]
mod common;

use respect::{
    gaussian_smooth, madhu_smoothing_sigma, tp_guillot, tp_guillot_jacobian, tp_isothermal,
    tp_isothermal_jacobian, tp_madhu, tp_madhu_jacobian, Error, MAX_SMOOTH_RADIUS,
};
use std::path::{Path, PathBuf};

/// SplitMix64: a seeded generator for reproducible random parameters.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64 // in (0, 1)
    }
    fn uniform(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

/// The paper's grid: `n` levels log-spaced from 1e-8 to 100 bar.
fn grid(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| 10f64.powf(-8.0 + 10.0 * i as f64 / (n - 1) as f64))
        .collect()
}

/// A smooth, non-constant gravity profile (cm s^-2).
fn gravity(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| 2200.0 * (1.0 - 0.3 * (i as f64 / n as f64)) + 50.0 * (i as f64).sin())
        .collect()
}

/// Guillot prior of the paper (Table 1).
fn guillot_prior(r: &mut Rng) -> [f64; 6] {
    [
        r.uniform(-7.0, 3.0),
        r.uniform(-4.0, 4.0),
        r.uniform(-4.0, 4.0),
        r.uniform(0.0, 1.0),
        r.uniform(100.0, 3000.0),
        r.uniform(0.0, 500.0),
    ]
}

/// Madhu prior of the paper (Table 3), p3 > p1 by rejection.
fn madhu_prior(r: &mut Rng) -> [f64; 6] {
    loop {
        let t = [
            r.uniform(-7.0, 2.0),
            r.uniform(-7.0, 2.0),
            r.uniform(-5.0, 2.0),
            r.uniform(0.0, 2.0),
            r.uniform(0.0, 2.0),
            r.uniform(100.0, 3000.0),
        ];
        if t[2] > t[0] {
            return t;
        }
    }
}

fn scratch_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("respect-atm-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn read_bin(path: &Path) -> Vec<f64> {
    std::fs::read(path)
        .unwrap()
        .chunks_exact(8)
        .map(|b| f64::from_le_bytes(b.try_into().unwrap()))
        .collect()
}

fn script() -> PathBuf {
    common::root().join("tests/atmosphere/pyratbay_tp.py")
}

/// Number of random parameter sets on the (61-layer, 1000-layer) grids:
/// 10,000 on both in optimised builds; in debug builds 10,000 and 1,000 (the
/// 1000-layer half costs ~40 s unoptimised). `RESPECT_TP_SETS=N` sets both.
fn nsets() -> (usize, usize) {
    if let Some(n) = std::env::var("RESPECT_TP_SETS")
        .ok()
        .and_then(|s| s.parse().ok())
    {
        return (n, n);
    }
    if cfg!(debug_assertions) {
        (10_000, 1_000)
    } else {
        (10_000, 10_000)
    }
}

#[test]
fn pyratbay_parity() {
    let Some(py) = common::pyratbay_python() else {
        return;
    };
    let (nsets61, nsets1000) = nsets();
    let nsets = nsets61.max(nsets1000);
    let dir = scratch_dir("parity");
    let mut rng = Rng(20211);
    let gp: Vec<[f64; 6]> = (0..nsets).map(|_| guillot_prior(&mut rng)).collect();
    let mp: Vec<[f64; 6]> = (0..nsets).map(|_| madhu_prior(&mut rng)).collect();
    let rows = |v: &[[f64; 6]]| v.iter().map(|t| t.to_vec()).collect::<Vec<_>>();
    common::write_table(&dir.join("guillot_params.txt"), &rows(&gp));
    common::write_table(&dir.join("madhu_params.txt"), &rows(&mp));
    for n in [61, 1000] {
        common::write_table(&dir.join(format!("pressure_{n}.txt")), &[grid(n)]);
        common::write_table(&dir.join(format!("gravity_{n}.txt")), &[gravity(n)]);
    }
    let clock = std::time::Instant::now();
    common::run_python(
        &py,
        &script(),
        &["parity", dir.to_str().unwrap(), &nsets1000.to_string()],
    );
    eprintln!("Pyrat Bay side: {:.1} s", clock.elapsed().as_secs_f64());
    let clock = std::time::Instant::now();

    let mut worst = 0.0f64;
    for n in [61, 1000] {
        let nsets = if n == 61 { nsets61 } else { nsets1000 };
        let (gp, mp) = (&gp[..nsets], &mp[..nsets]);
        let p = grid(n);
        let g = gravity(n);
        let mut t = vec![0.0; n];
        for (tag, grav) in [("nograv", None), ("grav", Some(&g[..]))] {
            let want = read_bin(&dir.join(format!("guillot_{n}_{tag}.bin")));
            assert_eq!(want.len(), nsets * n);
            let mut max = 0.0f64;
            for (theta, w) in gp.iter().zip(want.chunks_exact(n)) {
                tp_guillot(&p, theta, grav, &mut t).unwrap();
                for (&a, &b) in t.iter().zip(w) {
                    max = max.max(common::rel(a, b));
                }
            }
            eprintln!(
                "Guillot {n} layers, {tag}: max rel diff vs Pyrat Bay = {max:.3e} ({nsets} sets)"
            );
            worst = worst.max(max);
        }
        for (tag, smooth) in [("smooth", true), ("raw", false)] {
            let want = read_bin(&dir.join(format!("madhu_{n}_{tag}.bin")));
            assert_eq!(want.len(), nsets * n);
            let mut max = 0.0f64;
            for (theta, w) in mp.iter().zip(want.chunks_exact(n)) {
                tp_madhu(&p, theta, smooth, &mut t).unwrap();
                for (&a, &b) in t.iter().zip(w) {
                    max = max.max(common::rel(a, b));
                }
            }
            eprintln!(
                "Madhu {n} layers, {tag}: max rel diff vs Pyrat Bay = {max:.3e} ({nsets} sets)"
            );
            worst = worst.max(max);
        }
    }
    eprintln!("respect side: {:.1} s", clock.elapsed().as_secs_f64());
    let _ = std::fs::remove_dir_all(&dir);
    assert!(worst <= 1e-12, "parity {worst:e} > 1e-12");
}

/// The Guillot parity residual (~3e-13 at log γ ≈ −4) is Pyrat Bay's own
/// rounding: its literal `1 + (γτ/2 − 1)e^(−γτ)` cancels for small γτ and is
/// then divided by γ. A 40-digit mpmath evaluation of the same formula shows
/// respect is the closer one there.
#[test]
fn guillot_vs_mpmath() {
    let Some(py) = common::pyratbay_python() else {
        return;
    };
    let dir = scratch_dir("mpmath");
    let p = grid(61);
    let mut rng = Rng(7);
    // The worst corner of the prior for cancellation: log γ1 near −4.
    let sets: Vec<[f64; 6]> = (0..24)
        .map(|_| {
            let mut t = guillot_prior(&mut rng);
            t[1] = rng.uniform(-4.0, -3.8);
            t[3] = rng.uniform(0.0, 0.2);
            t
        })
        .collect();
    common::write_table(&dir.join("pressure.txt"), &[p.clone()]);
    common::write_table(
        &dir.join("params.txt"),
        &sets.iter().map(|t| t.to_vec()).collect::<Vec<_>>(),
    );
    common::run_python(&py, &script(), &["mpmath", dir.to_str().unwrap()]);
    let want = common::read_table(&dir.join("mpmath.txt"));
    let pb = common::read_table(&dir.join("pyratbay.txt"));
    let (mut ours_err, mut pb_err) = (0.0f64, 0.0f64);
    let mut t = vec![0.0; p.len()];
    for ((theta, w), b) in sets.iter().zip(&want).zip(&pb) {
        tp_guillot(&p, theta, None, &mut t).unwrap();
        for ((&a, &w), &b) in t.iter().zip(w).zip(b) {
            ours_err = ours_err.max(common::rel(a, w));
            pb_err = pb_err.max(common::rel(b, w));
        }
    }
    eprintln!("Guillot vs 40-digit mpmath (log γ1 in [-4, -3.8]): respect {ours_err:.2e}, Pyrat Bay {pb_err:.2e}");
    let _ = std::fs::remove_dir_all(&dir);
    assert!(ours_err <= 2e-14, "respect vs mpmath {ours_err:e}");
    assert!(ours_err < pb_err);
}

/// Half a unit in the last place of a value printed with `%.10g`.
fn printed_halfulp(s: &str) -> f64 {
    let v: f64 = s.parse().unwrap();
    if v == 0.0 {
        return 0.5e-10;
    }
    0.5 * 10f64.powi(v.abs().log10().floor() as i32 - 9)
}

/// The published WASP-43b model profiles: 31 of 32 reproduced to the bound
/// propagated from the printed precision; the hand-edited slice differs.
#[test]
fn published_wasp43b_profiles() {
    let Some(dir) = common::wasp43b_dir() else {
        return;
    };
    let path = dir.join("madhu_3d_model_profiles.csv");
    let text = std::fs::read_to_string(&path).unwrap();
    let (header, rows) = common::read_csv(&path);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (ip, il, it0) = (col("orbital_phase"), col("ilat"), col("T_0"));
    let ipar = col("log_p1_bar");
    // The grid: 61 levels log-spaced 1e-8..100 bar, checked against the
    // header's printed (10-digit) pressures.
    let p = grid(61);
    let line = text
        .lines()
        .find(|l| l.starts_with("# pressure_bar ="))
        .unwrap();
    let printed: Vec<f64> = line
        .trim_start_matches("# pressure_bar =")
        .split_whitespace()
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(printed.len(), 61);
    for (a, b) in p.iter().zip(&printed) {
        assert!(common::rel(*a, *b) < 1e-9);
    }
    // The hand-edited slice named in the header.
    assert!(text.contains("orbital_phase 0.1250, ilat 5 was edited by hand"));
    assert_eq!(rows.len(), 32);
    let (mut t, mut jac) = (vec![0.0; 61], vec![0.0; 61 * 6]);
    let mut reproduced = 0;
    let (mut max_err, mut max_ratio, mut max_bound) = (0.0f64, 0.0f64, 0.0f64);
    let mut all_params = Vec::new();
    for row in &rows {
        let theta: [f64; 6] = core::array::from_fn(|j| row[ipar + j].parse().unwrap());
        let dtheta: [f64; 6] = core::array::from_fn(|j| printed_halfulp(&row[ipar + j]));
        all_params.push(theta.to_vec());
        tp_madhu_jacobian(&p, &theta, true, Some(&mut t), &mut jac).unwrap();
        let edited = row[ip] == "0.1250" && row[il] == "5";
        let mut ok = true;
        let mut worst = 0.0f64;
        for k in 0..61 {
            let want: f64 = row[it0 + k].parse().unwrap();
            let dt_printed = 0.5e-10; // T printed with 10 decimals
                                      // |∂T/∂θ| · δθ (first order; the second order is < 1e-15 K),
                                      // plus the printed T and a few ulp of the barye/bar log shift.
            let bound: f64 = (0..6)
                .map(|j| jac[k * 6 + j].abs() * dtheta[j])
                .sum::<f64>()
                + dt_printed
                + 1e-13 * want.abs();
            let err = (t[k] - want).abs();
            worst = worst.max(err);
            if err > bound {
                ok = false;
            } else if !edited {
                max_ratio = max_ratio.max(err / bound);
                max_bound = max_bound.max(bound);
            }
        }
        if edited {
            assert!(
                !ok && worst > 100.0,
                "the hand-edited slice should differ ({worst} K)"
            );
            eprintln!("hand-edited slice (phase 0.1250, ilat 5): max |ΔT| = {worst:.1} K");
        } else {
            assert!(
                ok,
                "slice {} {}: {worst:e} K beyond the printed-precision bound",
                row[ip], row[il]
            );
            reproduced += 1;
            max_err = max_err.max(worst);
        }
    }
    assert_eq!(reproduced, 31);
    eprintln!(
        "published Madhu profiles: 31/32 reproduced; max |ΔT| = {max_err:.2e} K, \
         max |ΔT|/bound = {max_ratio:.2}, largest bound = {max_bound:.2e} K \
         (parameters printed to 10 digits: 1e-9 K is not resolvable)"
    );
    // What Pyrat Bay itself gives on the same printed parameters.
    if let Some(py) = common::pyratbay_python() {
        let d = scratch_dir("published");
        common::write_table(&d.join("pressure.txt"), &[p.clone()]);
        common::write_table(&d.join("params.txt"), &all_params);
        common::run_python(&py, &script(), &["published", d.to_str().unwrap()]);
        let pb = common::read_table(&d.join("pyratbay.txt"));
        let (mut pb_csv, mut ours_pb) = (0.0f64, 0.0f64);
        for ((row, theta), b) in rows.iter().zip(&all_params).zip(&pb) {
            let theta: [f64; 6] = theta.clone().try_into().unwrap();
            tp_madhu(&p, &theta, true, &mut t).unwrap();
            let edited = row[ip] == "0.1250" && row[il] == "5";
            for k in 0..61 {
                ours_pb = ours_pb.max((t[k] - b[k]).abs());
                if !edited {
                    pb_csv = pb_csv.max((b[k] - row[it0 + k].parse::<f64>().unwrap()).abs());
                }
            }
        }
        eprintln!("Pyrat Bay on the printed parameters: max |ΔT| vs CSV = {pb_csv:.2e} K; respect vs Pyrat Bay = {ours_pb:.2e} K");
        let _ = std::fs::remove_dir_all(&d);
        assert!(ours_pb <= 1e-9, "respect vs Pyrat Bay {ours_pb:e} K");
    }
}
