//! Uncertainties: exact propagation vs Monte Carlo, the App.-A bound, App. B
//! difference metric, App. C linearised sigmas vs draws through the exact
//! re-parameterisation.
use super::rng;
use respect::*;
use std::f64::consts::PI;

fn lons(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| sub_observer_longitude(i as f64 / n as f64))
        .collect()
}

/// A realistic correlated order-2 covariance (from a fit of 15 phases).
fn fitted_cov() -> (Vec<f64>, Vec<f64>) {
    let xi: Vec<f64> = (1..16).map(|i| phase_angle(i as f64 / 16.0)).collect();
    let c = [4e-4, 2.5e-4, 5e-5, 6e-5, -2e-5];
    let mut y = vec![0.0; 15];
    phase_curve(&c, 2, &xi, &mut y).unwrap();
    let sig: Vec<f64> = (0..15).map(|i| 5e-5 * (1.0 + 0.04 * i as f64)).collect();
    let f = fourier_fit(&xi, &y, &sig, 2).unwrap();
    (f.coef().to_vec(), f.cov().to_vec())
}

#[test]
fn covariance_propagation_matches_10000_draws() {
    let (c, cov) = fitted_cov();
    let phi = lons(16);
    let mut sig = vec![0.0; 16];
    map_sigma_cov(&cov, 2, &phi, &mut sig).unwrap();
    let mut j = vec![0.0; 16];
    longitude_map(&c, 2, &phi, &mut j).unwrap();
    let mut s = GaussianCoefficients::new(&c, &cov, 2).unwrap();
    let (mut mean, mut std) = (vec![0.0; 16], vec![0.0; 16]);
    let q = [15.865525393145708, 50.0, 84.13447460685429];
    let mut pct = vec![0.0; 48];
    let mut scratch = vec![0.0; montecarlo_scratch_len(10_000, 16, 3)];
    montecarlo_map(
        &mut s,
        &mut rng(5),
        &phi,
        10_000,
        &q,
        &mut scratch,
        &mut mean,
        &mut std,
        &mut pct,
    )
    .unwrap();
    let mut worst = 0.0f64;
    for i in 0..16 {
        let e = (std[i] / sig[i] - 1.0).abs();
        worst = worst.max(e);
        assert!(e < 0.03, "lon {i}: MC {} vs {}", std[i], sig[i]);
        assert!((mean[i] - j[i]).abs() < 0.05 * sig[i]);
        // Gaussian: the 16/84 percentiles are mean ∓ σ
        assert!(((pct[32 + i] - pct[i]) / (2.0 * sig[i]) - 1.0).abs() < 0.05);
        assert!((pct[16 + i] - j[i]).abs() < 0.05 * sig[i]);
    }
    eprintln!(
        "MC (10,000 draws) vs covariance propagation: worst σ ratio error {:.2} %",
        100.0 * worst
    );
    // the phase curve sigma too, against an independent evaluation
    let mut sf = vec![0.0; 16];
    phase_curve_sigma_cov(&cov, 2, &phi, &mut sf).unwrap();
    for (i, &p) in phi.iter().enumerate() {
        let g = [1.0, p.cos(), p.sin(), (2.0 * p).cos(), (2.0 * p).sin()];
        let v: f64 = (0..5)
            .flat_map(|a| (0..5).map(move |b| (a, b)))
            .map(|(a, b)| g[a] * cov[a * 5 + b] * g[b])
            .sum();
        assert!((sf[i] / v.sqrt() - 1.0).abs() < 1e-12);
    }
}

#[test]
fn linear_sum_is_a_true_bound() {
    let (_, cov) = fitted_cov();
    let sig: Vec<f64> = (0..5).map(|i| cov[i * 5 + i].sqrt()).collect();
    let phi = lons(64);
    let (mut full, mut diag, mut bound) = (vec![0.0; 64], vec![0.0; 64], vec![0.0; 64]);
    map_sigma_cov(&cov, 2, &phi, &mut full).unwrap();
    map_sigma_diag(&sig, 2, &phi, &mut diag).unwrap();
    map_sigma_bound(&sig, 2, &phi, &mut bound).unwrap();
    for i in 0..64 {
        assert!(bound[i] >= full[i] && bound[i] >= diag[i]);
    }
    // the diagonal formula equals the full one with correlations removed
    let mut dcov = vec![0.0; 25];
    for i in 0..5 {
        dcov[i * 5 + i] = cov[i * 5 + i];
    }
    let mut d2 = vec![0.0; 64];
    map_sigma_cov(&dcov, 2, &phi, &mut d2).unwrap();
    for i in 0..64 {
        assert!((d2[i] / diag[i] - 1.0).abs() < 1e-13);
    }
}

#[test]
fn difference_metric_matches_appendix_b() {
    let (c, cov) = fitted_cov();
    let phi = lons(16);
    let (mut d, mut sd, mut sbd) = (vec![0.0; 16], vec![0.0; 16], vec![0.0; 16]);
    map_difference(&c, &cov, 2, &phi, &mut d, &mut sd, &mut sbd).unwrap();
    let mut dcov = vec![0.0; 25];
    for i in 0..5 {
        dcov[i * 5 + i] = cov[i * 5 + i];
    }
    let (mut d2, mut sd2, mut sbd2) = (vec![0.0; 16], vec![0.0; 16], vec![0.0; 16]);
    map_difference(&c, &dcov, 2, &phi, &mut d2, &mut sd2, &mut sbd2).unwrap();
    let s: Vec<f64> = (0..5).map(|i| cov[i * 5 + i].sqrt()).collect();
    let (mut sj, mut sf) = (vec![0.0; 16], vec![0.0; 16]);
    map_sigma_cov(&cov, 2, &phi, &mut sj).unwrap();
    let mphi: Vec<f64> = phi.iter().map(|p| -p).collect();
    phase_curve_sigma_cov(&cov, 2, &mphi, &mut sf).unwrap();
    for (i, &p) in phi.iter().enumerate() {
        let a = 4.0 / PI - 1.0;
        let want = a * (c[1] * p.cos() - c[2] * p.sin())
            + 2.0 * (c[3] * (2.0 * p).cos() - c[4] * (2.0 * p).sin());
        assert!(
            (d[i] - want).abs() < 1e-15 * c[0].abs() * 10.0,
            "{} {want}",
            d[i]
        );
        // eq. difference_uncertainty (independent sigmas)
        let v = a * a * (s[1].powi(2) * p.cos().powi(2) + s[2].powi(2) * p.sin().powi(2))
            + 4.0
                * (s[3].powi(2) * (2.0 * p).cos().powi(2) + s[4].powi(2) * (2.0 * p).sin().powi(2));
        assert!((sd2[i] / v.sqrt() - 1.0).abs() < 1e-12);
        assert!((sbd[i] / (sj[i].hypot(sf[i])) - 1.0).abs() < 1e-12);
    }
}

/// App. C: linearised sigmas vs 10,000 draws through the exact transform.
fn appc_ratio(sig_dt_min: f64) -> (f64, f64) {
    let period = 0.813475; // WASP-43b, days
    let params = [4e-4, 2.0e-4, 40.0];
    let sig = [2e-5, 1.5e-5, sig_dt_min];
    let (mut coef, mut cov) = ([0.0; 3], [0.0; 9]);
    stevenson2014_to_fourier(&params, &sig, period, &mut coef, &mut cov).unwrap();
    let phi = [0.0, PI / 2.0];
    let mut lin = [0.0; 2];
    map_sigma_cov(&cov, 1, &phi, &mut lin).unwrap();
    let mut s = Stevenson2014Draws::new(&params, &sig, period).unwrap();
    let (mut mean, mut std) = ([0.0; 2], [0.0; 2]);
    montecarlo_map(
        &mut s,
        &mut rng(6),
        &phi,
        10_000,
        &[],
        &mut [],
        &mut mean,
        &mut std,
        &mut [],
    )
    .unwrap();
    (std[0] / lin[0], std[1] / lin[1])
}

#[test]
fn appendix_c_linearised_vs_exact_monte_carlo() {
    // small phase-offset error (3 min of a 1171-min orbit): they agree
    let (a, b) = appc_ratio(3.0);
    eprintln!("App. C, sigma_dt = 3 min: MC/linear sigma_J at phi = 0, pi/2: {a:.3}, {b:.3}");
    assert!((a - 1.0).abs() < 0.03 && (b - 1.0).abs() < 0.03, "{a} {b}");
    // large phase-offset errors: the linearisation fails
    for sdt in [60.0, 120.0, 240.0] {
        let (a, b) = appc_ratio(sdt);
        eprintln!(
            "App. C, sigma_dt = {sdt} min: MC/linear sigma_J at phi = 0, pi/2: {a:.3}, {b:.3}"
        );
    }
    let (a, b) = appc_ratio(240.0);
    assert!((a - 1.0).abs() > 0.1 || (b - 1.0).abs() > 0.1, "{a} {b}");
}

#[test]
fn appendix_c_formulas() {
    let (period, te) = (0.813475, 0.1);
    let p = [2.3e-3, 1.9e-3, 0.03, 2.0e-4, 0.05];
    let s = [5e-5, 6e-5, 0.004, 3e-5, 0.006];
    let (mut c, mut v) = ([0.0; 5], [0.0; 25]);
    stevenson2017_to_fourier(&p, &s, period, te, &mut c, &mut v).unwrap();
    let x1 = 2.0 * PI * (p[2] - te) / period;
    let x3 = 2.0 * PI * (p[4] - te) / period;
    let sx1 = 2.0 * PI / period * s[2];
    let sx3 = 2.0 * PI / period * s[4];
    let want = [
        s[0].powi(2),
        s[1].powi(2) * x1.cos().powi(2) + sx1.powi(2) * p[1].powi(2) * x1.sin().powi(2),
        s[1].powi(2) * x1.sin().powi(2) + sx1.powi(2) * p[1].powi(2) * x1.cos().powi(2),
        s[3].powi(2) * (2.0 * x3).cos().powi(2)
            + 4.0 * sx3.powi(2) * p[3].powi(2) * (2.0 * x3).sin().powi(2),
        s[3].powi(2) * (2.0 * x3).sin().powi(2)
            + 4.0 * sx3.powi(2) * p[3].powi(2) * (2.0 * x3).cos().powi(2),
    ];
    for i in 0..5 {
        assert!((v[i * 6] / want[i] - 1.0).abs() < 1e-12, "{i}");
    }
    assert!(
        (c[1] - p[1] * x1.cos()).abs() < 1e-18 && (c[4] - p[3] * (2.0 * x3).sin()).abs() < 1e-18
    );
    // eclipse depth -> F0
    let depth = c[0] + c[1] + c[3];
    assert!((f0_from_eclipse_depth(depth, &c).unwrap() - c[0]).abs() < 1e-18);
}

#[test]
fn appendix_c_spitzer_linearised_vs_exact_monte_carlo() {
    // Stevenson et al. 2017 4.5 µm-like parameters, small errors: agree to 3 %
    let (period, te) = (0.813475, 0.0);
    let p = [2.3e-3, 1.9e-3, -0.02, 2.0e-4, 0.01];
    let s = [4e-5, 5e-5, 0.002, 3e-5, 0.004];
    let (mut c, mut v) = ([0.0; 5], [0.0; 25]);
    stevenson2017_to_fourier(&p, &s, period, te, &mut c, &mut v).unwrap();
    let phi = lons(8);
    let mut lin = vec![0.0; 8];
    map_sigma_cov(&v, 2, &phi, &mut lin).unwrap();
    let mut smp = Stevenson2017Draws::new(&p, &s, period, te).unwrap();
    let (mut mean, mut std) = (vec![0.0; 8], vec![0.0; 8]);
    montecarlo_map(
        &mut smp,
        &mut rng(8),
        &phi,
        10_000,
        &[],
        &mut [],
        &mut mean,
        &mut std,
        &mut [],
    )
    .unwrap();
    let mut j = vec![0.0; 8];
    longitude_map(&c, 2, &phi, &mut j).unwrap();
    for i in 0..8 {
        assert!(
            (std[i] / lin[i] - 1.0).abs() < 0.03,
            "lon {i}: {} vs {}",
            std[i],
            lin[i]
        );
        assert!((mean[i] - j[i]).abs() < 0.05 * lin[i]);
    }
}

#[test]
fn percentiles_match_numpy_linear_definition() {
    // 101 draws: the percentile of a sorted copy, numpy's default 'linear'
    let (c, cov) = fitted_cov();
    let phi = [0.3, -1.2];
    let q = [0.0, 2.5, 50.0, 97.5, 100.0, 33.3];
    let nd = 101;
    let mut scratch = vec![0.0; montecarlo_scratch_len(nd, 2, q.len())];
    let (mut m, mut s, mut pc) = (vec![0.0; 2], vec![0.0; 2], vec![0.0; 2 * q.len()]);
    let mut smp = GaussianCoefficients::new(&c, &cov, 2).unwrap();
    montecarlo_map(
        &mut smp,
        &mut rng(9),
        &phi,
        nd,
        &q,
        &mut scratch,
        &mut m,
        &mut s,
        &mut pc,
    )
    .unwrap();
    // redraw the same values
    let mut smp = GaussianCoefficients::new(&c, &cov, 2).unwrap();
    smp.prepare(0).unwrap();
    let mut r = rng(9);
    let mut vals = vec![vec![0.0; nd]; 2];
    let mut coef = [0.0; 5];
    for d in 0..nd {
        smp.draw(&mut r, &mut coef);
        let mut o = [0.0; 2];
        longitude_map(&coef, 2, &phi, &mut o).unwrap();
        vals[0][d] = o[0];
        vals[1][d] = o[1];
    }
    for (l, v) in vals.iter_mut().enumerate() {
        let mean: f64 = v.iter().sum::<f64>() / nd as f64;
        let var: f64 = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (nd - 1) as f64;
        assert!((m[l] - mean).abs() < 1e-12 * mean.abs().max(1e-4));
        assert!((s[l] / var.sqrt() - 1.0).abs() < 1e-10);
        v.sort_by(f64::total_cmp);
        for (iq, &qq) in q.iter().enumerate() {
            let h = (nd - 1) as f64 * qq / 100.0;
            let lo = h.floor() as usize;
            let hi = (lo + 1).min(nd - 1);
            let want = v[lo] + (h - lo as f64) * (v[hi] - v[lo]);
            assert!(
                (pc[iq * 2 + l] - want).abs() <= 1e-15 * want.abs().max(1e-4),
                "q {qq}"
            );
        }
    }
}
