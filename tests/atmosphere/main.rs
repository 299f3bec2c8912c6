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
            // A smoothed value is a sum Σ w_k T_k; where the prior's raw
            // profile turns negative (T2 ≪ 0 for small a2) the sum cancels
            // and its rounding error is relative to Σ w_k |T_k| (its
            // condition), not to the result. Plain relative difference is
            // asserted for profiles with T > 0 everywhere (every physical
            // profile), the conditioned one for the others.
            let (mut max, mut max_cond, mut cancelling) = (0.0f64, 0.0f64, 0usize);
            let mut abs_raw = vec![0.0; n];
            for (theta, w) in mp.iter().zip(want.chunks_exact(n)) {
                tp_madhu(&p, theta, smooth, &mut t).unwrap();
                tp_madhu(&p, theta, false, &mut abs_raw).unwrap();
                let one_sign = abs_raw.iter().all(|&x| x > 0.0);
                abs_raw.iter_mut().for_each(|x| *x = x.abs());
                if smooth {
                    gaussian_smooth(&mut abs_raw, madhu_smoothing_sigma(&p).unwrap()).unwrap();
                }
                for ((&a, &b), &c) in t.iter().zip(w).zip(&abs_raw) {
                    if one_sign {
                        max = max.max(common::rel(a, b));
                    } else {
                        max_cond = max_cond.max((a - b).abs() / c);
                    }
                }
                cancelling += usize::from(!one_sign);
            }
            eprintln!(
                "Madhu {n} layers, {tag}: max rel diff vs Pyrat Bay = {max:.3e} ({} sets with T > 0); \
                 {max_cond:.3e} relative to Σ w|T| ({cancelling} sets with T ≤ 0 somewhere)",
                nsets - cancelling
            );
            worst = worst.max(max).max(max_cond);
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
    let sets: Vec<[f64; 6]> = (0..12)
        .map(|_| {
            let mut t = guillot_prior(&mut rng);
            t[1] = rng.uniform(-4.0, -3.8);
            t[3] = rng.uniform(0.0, 0.2);
            t
        })
        .collect();
    common::write_table(&dir.join("pressure.txt"), std::slice::from_ref(&p));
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
        common::write_table(&d.join("pressure.txt"), std::slice::from_ref(&p));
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

/// Central finite difference of `f` in parameter `j` with step `h`.
fn central(
    f: &mut dyn FnMut(&[f64; 6], &mut [f64]),
    theta: &[f64; 6],
    j: usize,
    h: f64,
    out: &mut [f64],
) {
    let n = out.len();
    let (mut tp, mut tm) = (vec![0.0; n], vec![0.0; n]);
    let (mut a, mut b) = (*theta, *theta);
    a[j] += h;
    b[j] -= h;
    f(&a, &mut tp);
    f(&b, &mut tm);
    for (o, (x, y)) in out.iter_mut().zip(tp.iter().zip(&tm)) {
        *o = (x - y) / (2.0 * h);
    }
}

/// |J − FD| ≤ 1e-6 |FD|, or below the finite difference's own rounding
/// floor (1e-9 of the profile's scale per unit step) for entries ≈ 0.
fn check_jacobian(name: &str, jac: &[f64], fd: &[f64], j: usize, floor: f64) -> f64 {
    let mut worst = 0.0f64;
    for (i, &d) in fd.iter().enumerate() {
        let a = jac[i * 6 + j];
        let err = (a - d).abs();
        assert!(
            err <= 1e-6 * d.abs() || err <= floor,
            "{name} dT[{i}]/dθ{j}: analytic {a:e}, finite difference {d:e}"
        );
        if d.abs() * 1e-6 > floor {
            worst = worst.max(err / d.abs());
        }
    }
    worst
}

#[test]
fn guillot_jacobian_matches_finite_differences() {
    let p = grid(61);
    let g = gravity(61);
    let mut rng = Rng(99);
    let mut worst = 0.0f64;
    for k in 0..200 {
        let mut theta = guillot_prior(&mut rng);
        theta[3] = rng.uniform(0.01, 0.99); // α away from the ends of [0, 1]
        let grav = if k % 2 == 0 { None } else { Some(&g[..]) };
        let mut jac = vec![0.0; 61 * 6];
        let mut t = vec![0.0; 61];
        tp_guillot_jacobian(&p, &theta, grav, Some(&mut t), &mut jac).unwrap();
        let mut t2 = vec![0.0; 61];
        tp_guillot(&p, &theta, grav, &mut t2).unwrap();
        assert_eq!(t, t2, "the Jacobian's profile is the profile");
        let tmax = t.iter().fold(0.0f64, |m, &x| m.max(x));
        let mut f = |th: &[f64; 6], out: &mut [f64]| tp_guillot(&p, th, grav, out).unwrap();
        for j in 0..6 {
            let h = match j {
                0..=2 => 1e-4,
                3 => 1e-5,
                _ => 1e-4 * theta[j].max(1.0),
            };
            let mut fd = vec![0.0; 61];
            central(&mut f, &theta, j, h, &mut fd);
            // rounding floor of the difference quotient: ~1e-15 T / h, and
            // its h² truncation; both far below 1e-6 of non-negligible entries
            let floor = 1e-12 * tmax / h + 1e-9 * tmax;
            worst = worst.max(check_jacobian("Guillot", &jac, &fd, j, floor));
        }
    }
    eprintln!("Guillot Jacobian vs central differences: max rel diff {worst:.2e}");
}

#[test]
fn madhu_jacobian_matches_finite_differences() {
    let mut rng = Rng(4242);
    let mut worst = 0.0f64;
    let mut tested = 0;
    for (n, smooth) in [(61, false), (61, true), (200, true)] {
        let p = grid(n);
        let lp: Vec<f64> = p.iter().map(|x| x.log10()).collect();
        let mut count = 0;
        while count < 100 {
            let mut theta = madhu_prior(&mut rng);
            theta[3] = rng.uniform(0.2, 2.0);
            theta[4] = rng.uniform(0.2, 2.0);
            // away from layer boundaries: no level within 1e-3 dex of p1, p3
            let hl = 1e-5;
            if lp
                .iter()
                .any(|&l| (l - theta[0]).abs() < 1e-3 || (l - theta[2]).abs() < 1e-3)
            {
                continue;
            }
            count += 1;
            let mut jac = vec![0.0; n * 6];
            let mut t = vec![0.0; n];
            tp_madhu_jacobian(&p, &theta, smooth, Some(&mut t), &mut jac).unwrap();
            let mut t2 = vec![0.0; n];
            tp_madhu(&p, &theta, smooth, &mut t2).unwrap();
            assert_eq!(t, t2, "the Jacobian's profile is the profile");
            let scale = t.iter().fold(0.0f64, |m, &x| m.max(x.abs()));
            let mut f = |th: &[f64; 6], out: &mut [f64]| tp_madhu(&p, th, smooth, out).unwrap();
            for j in 0..6 {
                let h = match j {
                    0..=2 => hl,
                    3 | 4 => 1e-5 * theta[j],
                    _ => 1e-3,
                };
                let mut fd = vec![0.0; n];
                central(&mut f, &theta, j, h, &mut fd);
                // T = T2 + v² can cancel: the rounding floor scales with the
                // largest term, bounded by (10 dex / (a c))².
                let terms = (10.0 / (theta[3].min(theta[4]) * std::f64::consts::LOG10_E)).powi(2);
                let floor = 1e-15 * (scale + terms) / h;
                worst = worst.max(check_jacobian("Madhu", &jac, &fd, j, floor));
            }
            tested += 1;
        }
    }
    eprintln!("Madhu Jacobian vs central differences ({tested} sets, raw and smoothed): max rel diff {worst:.2e}");
}

#[test]
fn isothermal_profile_and_jacobian() {
    let p = grid(5);
    let (mut t, mut j) = ([0.0; 5], [0.0; 5]);
    tp_isothermal(&p, 1234.5, &mut t).unwrap();
    assert_eq!(t, [1234.5; 5]);
    tp_isothermal_jacobian(&p, 1234.5, Some(&mut t), &mut j).unwrap();
    assert_eq!(j, [1.0; 5]);
    assert_eq!(tp_isothermal(&p, 0.0, &mut t), Err(Error::Domain));
    assert_eq!(tp_isothermal(&p, f64::NAN, &mut t), Err(Error::NonFinite));
    assert_eq!(
        tp_isothermal(&p[..0], 1.0, &mut t[..0]),
        Err(Error::BadLength)
    );
    assert_eq!(tp_isothermal(&p, 1.0, &mut t[..4]), Err(Error::BadLength));
    assert_eq!(
        tp_isothermal_jacobian(&p, 1.0, None, &mut j[..4]),
        Err(Error::BadLength)
    );
}

/// The paper's three-parameter form (α = 0, T_int = 0): T = T_irr (ξ/4)^(1/4),
/// ξ = 2 + (2/γ)[1 + (γτ/2 − 1)e^(−γτ)] + 2γ(1 − τ²/2) E2(γτ), evaluated here
/// literally (moderate γ, where the literal form does not cancel).
#[test]
fn guillot_reduces_to_the_paper_equation() {
    let p = grid(61);
    let mut rng = Rng(11);
    let mut t = vec![0.0; 61];
    let mut worst = 0.0f64;
    for _ in 0..200 {
        let (lk, lg, tirr) = (
            rng.uniform(-7.0, 3.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(100.0, 3000.0),
        );
        tp_guillot(
            &p,
            &[lk, lg, rng.uniform(-4.0, 4.0), 0.0, tirr, 0.0],
            None,
            &mut t,
        )
        .unwrap();
        let (k, g) = (10f64.powf(lk), 10f64.powf(lg));
        for (&pb, &ti) in p.iter().zip(&t) {
            let tau = k * pb * 1e6;
            let x = g * tau;
            let xi = 2.0
                + 2.0 / g * (1.0 + (x / 2.0 - 1.0) * (-x).exp())
                + 2.0 * g * (1.0 - tau * tau / 2.0) * respect::expn(2, x);
            worst = worst.max(common::rel(ti, tirr * (xi / 4.0).powf(0.25)));
        }
    }
    eprintln!("Guillot vs the paper's eq. (alpha = 0, T_int = 0): max rel diff {worst:.2e}");
    assert!(worst < 1e-13);
}

/// Deep atmosphere: T⁴ → ¾ T_int⁴ (⅔ + τ) + ½ T_irr⁴ ((1−α)(1 + 1/γ1) + α(1 + 1/γ2))
/// (the e^(−γτ) and E2 terms vanish), and T⁴/(¾ T_int⁴ τ) → 1.
#[test]
fn guillot_deep_atmosphere_limit() {
    let p = grid(61);
    let theta = [1.0, -0.5, 0.7, 0.3, 1500.0, 300.0];
    let mut t = vec![0.0; 61];
    tp_guillot(&p, &theta, None, &mut t).unwrap();
    let (k, g1, g2, al, tirr, tint) = (
        10f64.powf(theta[0]),
        10f64.powf(theta[1]),
        10f64.powf(theta[2]),
        theta[3],
        theta[4],
        theta[5],
    );
    for (&pb, &ti) in p.iter().zip(&t) {
        let tau = k * pb * 1e6;
        if g1.min(g2) * tau < 800.0 {
            continue; // e^(−γτ) not yet below 1e-300
        }
        let t4 = 0.75 * tint.powi(4) * (2.0 / 3.0 + tau)
            + 0.5 * tirr.powi(4) * ((1.0 - al) * (1.0 + 1.0 / g1) + al * (1.0 + 1.0 / g2));
        assert!(common::rel(ti.powi(4), t4) < 1e-14, "{pb} bar");
    }
    let last = *t.last().unwrap();
    let tau = k * 100.0 * 1e6;
    assert!((last.powi(4) / (0.75 * tint.powi(4) * tau) - 1.0).abs() < 1e-5);
}

/// Upper atmosphere (τ → 0): isothermal at T⁴ = ½ T_int⁴ + ½ T_irr⁴ (1 + (1−α)γ1 + αγ2);
/// γ → 0: the irradiation acts like internal heat, T⁴ = ¾ (T_int⁴ + T_irr⁴)(⅔ + τ).
#[test]
fn guillot_isothermal_and_gamma_limits() {
    let p = grid(61);
    let theta = [-6.0, 0.5, -0.5, 0.4, 1500.0, 200.0];
    let mut t = vec![0.0; 61];
    tp_guillot(&p, &theta, None, &mut t).unwrap();
    let (g1, g2) = (10f64.powf(0.5), 10f64.powf(-0.5));
    let top =
        (0.5 * 200f64.powi(4) + 0.5 * 1500f64.powi(4) * (1.0 + 0.6 * g1 + 0.4 * g2)).powf(0.25);
    // τ = 1e-6 · 1e-2 = 1e-8 at the top, 1e-7 six levels down: flat to O(γτ)
    assert!(common::rel(t[0], top) < 1e-7);
    assert!(common::rel(t[0], t[6]) < 1e-6);
    // γ → 0
    for lk in [-4.0, -2.0] {
        let theta = [lk, -8.0, -8.5, 0.3, 1200.0, 150.0];
        tp_guillot(&p, &theta, None, &mut t).unwrap();
        for (&pb, &ti) in p.iter().zip(&t) {
            let tau = 10f64.powf(lk) * pb * 1e6;
            if tau > 10.0 {
                continue;
            }
            let t4 = 0.75 * (150f64.powi(4) + 1200f64.powi(4)) * (2.0 / 3.0 + tau);
            assert!(common::rel(ti, t4.powf(0.25)) < 1e-6, "tau {tau}");
        }
    }
}

/// The smoothing kernel: an impulse gives scipy's normalised weights, sums
/// are preserved in the interior, constants are fixed, the radius is bounded.
#[test]
fn gaussian_smoothing_kernel() {
    let sigma = 1.98;
    let r = respect::smoothing_radius(sigma).unwrap();
    assert_eq!(r, 8);
    let mut x = vec![0.0; 41];
    x[20] = 1.0;
    gaussian_smooth(&mut x, sigma).unwrap();
    let norm: f64 = (-8i32..=8)
        .map(|k| (-0.5 * (k * k) as f64 / (sigma * sigma)).exp())
        .sum();
    for (i, &v) in x.iter().enumerate() {
        let k = i as i32 - 20;
        let want = if k.abs() <= 8 {
            (-0.5 * (k * k) as f64 / (sigma * sigma)).exp() / norm
        } else {
            0.0
        };
        assert!((v - want).abs() <= 1e-16, "{i}");
    }
    let mut c = vec![7.25; 10];
    gaussian_smooth(&mut c, 30.0).unwrap(); // radius ≫ n: nearest-edge extension
    assert!(c.iter().all(|&v| (v - 7.25).abs() < 1e-14));
    // nearest mode: a step at the edge is extended, not reflected
    // (reflect mode would give w1 + w2·0 + w3 + w4 ... with x[-2] = x[1])
    let mut s = vec![0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0];
    gaussian_smooth(&mut s, 1.0).unwrap();
    let w: Vec<f64> = (0..=4).map(|k| (-0.5 * (k * k) as f64).exp()).collect();
    let wsum = w[0] + 2.0 * (w[1] + w[2] + w[3] + w[4]);
    assert!((s[0] - (w[1] + w[2] + w[3] + w[4]) / wsum).abs() < 1e-16);
    assert!((s[6] - 1.0).abs() < 1e-15);
    let mut x = [1.0; 4];
    assert_eq!(
        gaussian_smooth(&mut x, (MAX_SMOOTH_RADIUS + 1) as f64 / 4.0),
        Err(Error::BadLength)
    );
    assert_eq!(gaussian_smooth(&mut x, 0.0), Err(Error::Domain));
    assert_eq!(gaussian_smooth(&mut x, f64::NAN), Err(Error::NonFinite));
    assert_eq!(gaussian_smooth(&mut [], 1.0), Err(Error::BadLength));
    assert_eq!(
        respect::smoothing_radius(MAX_SMOOTH_RADIUS as f64 / 4.0),
        Ok(MAX_SMOOTH_RADIUS)
    );
    assert!(gaussian_smooth(&mut x, MAX_SMOOTH_RADIUS as f64 / 4.0).is_ok());
    // Madhu on a grid too fine for the bounded buffer
    let fine: Vec<f64> = (0..5000)
        .map(|i| 10f64.powf(-8.0 + 10.0 * i as f64 / 4999.0))
        .collect();
    assert!(madhu_smoothing_sigma(&fine).unwrap() > 128.0);
    let mut t = vec![0.0; 5000];
    assert_eq!(
        tp_madhu(&fine, &[-3.0, -4.0, 0.5, 1.0, 0.5, 1000.0], true, &mut t),
        Err(Error::BadLength)
    );
    assert!(tp_madhu(&fine, &[-3.0, -4.0, 0.5, 1.0, 0.5, 1000.0], false, &mut t).is_ok());
}

/// Bad input: each case its own error, outputs untouched.
#[test]
fn bad_input() {
    let p = grid(10);
    let good_g = [-2.0, -1.0, 0.5, 0.3, 1200.0, 100.0];
    let good_m = [-3.0, -4.0, 0.5, 1.0, 0.5, 1000.0];
    let canary = 1234.5678;
    let mut t = vec![canary; 10];
    let mut j = vec![canary; 60];
    let with = |i: usize, v: f64, base: [f64; 6]| {
        let mut th = base;
        th[i] = v;
        th
    };
    // Guillot parameters
    for (th, e) in [
        (with(0, f64::NAN, good_g), Error::NonFinite),
        (with(5, f64::INFINITY, good_g), Error::NonFinite),
        (with(4, -1.0, good_g), Error::Domain),
        (with(5, -1.0, good_g), Error::Domain),
        (with(3, -0.01, good_g), Error::Domain),
        (with(3, 1.01, good_g), Error::Domain),
    ] {
        assert_eq!(tp_guillot(&p, &th, None, &mut t), Err(e), "{th:?}");
        assert_eq!(
            tp_guillot_jacobian(&p, &th, None, Some(&mut t), &mut j),
            Err(e),
            "{th:?}"
        );
    }
    let zero = with(4, 0.0, with(5, 0.0, good_g));
    assert!(tp_guillot(&p, &zero, None, &mut [0.0; 10]).is_ok());
    assert_eq!(
        tp_guillot_jacobian(&p, &zero, None, None, &mut j),
        Err(Error::Domain)
    );
    // Madhu parameters
    for (th, e) in [
        (with(0, f64::NAN, good_m), Error::NonFinite),
        (with(5, f64::NEG_INFINITY, good_m), Error::NonFinite),
        (with(0, 0.6, good_m), Error::Domain), // p1 > p3
        (with(3, 0.0, good_m), Error::Domain),
        (with(4, -0.5, good_m), Error::Domain),
        (with(5, 0.0, good_m), Error::Domain),
    ] {
        for smooth in [false, true] {
            assert_eq!(tp_madhu(&p, &th, smooth, &mut t), Err(e), "{th:?}");
            assert_eq!(
                tp_madhu_jacobian(&p, &th, smooth, Some(&mut t), &mut j),
                Err(e),
                "{th:?}"
            );
        }
    }
    // pressure grids
    let mut bad = p.clone();
    bad[3] = f64::NAN;
    let mut neg = p.clone();
    neg[0] = -1.0;
    let mut zero_p = p.clone();
    zero_p[0] = 0.0;
    let mut dec = p.clone();
    dec.swap(4, 5);
    let mut dup = p.clone();
    dup[5] = dup[4];
    for (pp, e) in [
        (&bad, Error::NonFinite),
        (&neg, Error::Domain),
        (&zero_p, Error::Domain),
        (&dec, Error::NotMonotonic),
        (&dup, Error::NotMonotonic),
    ] {
        assert_eq!(tp_guillot(pp, &good_g, None, &mut t), Err(e));
        assert_eq!(tp_madhu(pp, &good_m, true, &mut t), Err(e));
        assert_eq!(tp_madhu(pp, &good_m, false, &mut t), Err(e));
        assert_eq!(tp_isothermal(pp, 1000.0, &mut t), Err(e));
    }
    // lengths
    assert_eq!(
        tp_guillot(&p[..0], &good_g, None, &mut t[..0]),
        Err(Error::BadLength)
    );
    assert_eq!(
        tp_guillot(&p, &good_g, None, &mut t[..9]),
        Err(Error::BadLength)
    );
    assert_eq!(
        tp_guillot(&p, &good_g, Some(&[1.0; 9]), &mut t),
        Err(Error::BadLength)
    );
    assert_eq!(
        tp_guillot_jacobian(&p, &good_g, None, None, &mut j[..59]),
        Err(Error::BadLength)
    );
    assert_eq!(
        tp_madhu(&p[..0], &good_m, false, &mut t[..0]),
        Err(Error::BadLength)
    );
    assert_eq!(
        tp_madhu(&p[..1], &good_m, true, &mut t[..1]),
        Err(Error::BadLength)
    );
    assert!(tp_madhu(&p[..1], &good_m, false, &mut [0.0]).is_ok());
    assert_eq!(
        tp_madhu_jacobian(&p, &good_m, true, None, &mut j[..59]),
        Err(Error::BadLength)
    );
    assert_eq!(
        tp_madhu_jacobian(&p, &good_m, true, Some(&mut t[..9]), &mut j),
        Err(Error::BadLength)
    );
    // gravity
    let mut g = [1000.0; 10];
    g[2] = 0.0;
    assert_eq!(
        tp_guillot(&p, &good_g, Some(&g), &mut t),
        Err(Error::Domain)
    );
    g[2] = f64::NAN;
    assert_eq!(
        tp_guillot(&p, &good_g, Some(&g), &mut t),
        Err(Error::NonFinite)
    );
    assert!(
        t.iter().chain(&j).all(|&v| v == canary),
        "outputs touched on error"
    );
}

/// Pyrat Bay's constants and conventions that the parity relies on.
#[test]
fn madhu_conventions() {
    let p = grid(61);
    let sigma = madhu_smoothing_sigma(&p).unwrap();
    assert!((sigma - 1.98).abs() < 1e-12);
    // p1 = p3 is allowed (no layer 2)
    let mut t = vec![0.0; 61];
    tp_madhu(&p, &[-2.0, -3.0, -2.0, 1.0, 0.5, 900.0], false, &mut t).unwrap();
    let l0 = -8.0f64;
    let t1 = 900.0 + ((-2.0 - l0) / std::f64::consts::LOG10_E).powi(2);
    assert!(
        common::rel(t[60], t1) < 1e-14,
        "continuity: T3 = T1 when p1 = p3"
    );
}

/// The smoothed Jacobian is the raw Jacobian smoothed column by column,
/// through both internal paths (all columns at once for radius < 64, one
/// column at a time above: 1000 layers have radius 132).
#[test]
fn smoothed_jacobian_is_the_smoothed_raw_jacobian() {
    let mut rng = Rng(5);
    for n in [61, 1000] {
        let p = grid(n);
        let sigma = madhu_smoothing_sigma(&p).unwrap();
        for _ in 0..5 {
            let theta = madhu_prior(&mut rng);
            let (mut raw, mut sm) = (vec![0.0; 6 * n], vec![0.0; 6 * n]);
            tp_madhu_jacobian(&p, &theta, false, None, &mut raw).unwrap();
            tp_madhu_jacobian(&p, &theta, true, None, &mut sm).unwrap();
            for j in 0..6 {
                let mut col: Vec<f64> = (0..n).map(|i| raw[i * 6 + j]).collect();
                gaussian_smooth(&mut col, sigma).unwrap();
                for i in 0..n {
                    assert_eq!(sm[i * 6 + j], col[i], "n {n} layer {i} param {j}");
                }
            }
        }
    }
}

/// The profile skips a zero-weight stream (α = 0 or 1) and reuses ξ when
/// γ1 = γ2: the values are those of the full evaluation (the Jacobian's).
#[test]
fn guillot_shortcuts_change_nothing() {
    let p = grid(61);
    let mut rng = Rng(3);
    for k in 0..60 {
        let mut theta = guillot_prior(&mut rng);
        match k % 3 {
            0 => theta[3] = 0.0,
            1 => theta[3] = 1.0,
            _ => theta[2] = theta[1],
        }
        let (mut t, mut tj, mut j) = (vec![0.0; 61], vec![0.0; 61], vec![0.0; 366]);
        tp_guillot(&p, &theta, None, &mut t).unwrap();
        tp_guillot_jacobian(&p, &theta, None, Some(&mut tj), &mut j).unwrap();
        assert_eq!(t, tj, "{theta:?}");
    }
}

#[test]
fn guillot_profile_and_jacobian_agree_over_several_chunks() {
    // 200 layers = 4 chunks of the vectorised profile (64, 64, 64, 8); the
    // Jacobian's profile must be the profile bit for bit, in every stream
    // shortcut (α = 0, α = 1, γ1 = γ2) and with gravity
    let p = grid(200);
    let g = gravity(200);
    let mut rng = Rng(7);
    for k in 0..40 {
        let mut theta = guillot_prior(&mut rng);
        match k % 4 {
            0 => theta[3] = 0.0,
            1 => theta[3] = 1.0,
            2 => theta[2] = theta[1],
            _ => {}
        }
        let grav = if k % 2 == 0 { None } else { Some(&g[..]) };
        let mut jac = vec![0.0; 200 * 6];
        let (mut t, mut t2) = (vec![0.0; 200], vec![0.0; 200]);
        tp_guillot_jacobian(&p, &theta, grav, Some(&mut t), &mut jac).unwrap();
        tp_guillot(&p, &theta, grav, &mut t2).unwrap();
        assert_eq!(t, t2, "{theta:?}");
        assert!(jac.iter().all(|v| v.is_finite()));
        // the last chunk alone gives the same layers as the full grid
        let mut t3 = vec![0.0; 8];
        let grav3 = grav.map(|g| &g[192..]);
        tp_guillot(&p[192..], &theta, grav3, &mut t3).unwrap();
        assert_eq!(&t2[192..], &t3[..]);
    }
}
