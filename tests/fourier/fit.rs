//! The weighted least-squares fit: noiseless recovery, covariance vs refit
//! scatter, order selection.
use super::{gauss, rng, uniform};
use respect::{fourier_fit, n_coef, phase_curve, select_order, Criterion};
use std::f64::consts::PI;

fn phases(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| respect::phase_angle((i as f64 + 1.0) / (n as f64 + 1.0)))
        .collect()
}

#[test]
fn noiseless_recovery() {
    let mut r = rng(2);
    for order in 0..=4usize {
        for n in [n_coef(order), 15, 40] {
            let xi: Vec<f64> = (0..n)
                .map(|i| -PI + 2.0 * PI * (i as f64 + uniform(&mut r, 0.1, 0.9)) / n as f64)
                .collect();
            let c: Vec<f64> = (0..n_coef(order))
                .map(|_| uniform(&mut r, -1.0, 1.0))
                .collect();
            let mut y = vec![0.0; n];
            phase_curve(&c, order, &xi, &mut y).unwrap();
            let sig: Vec<f64> = (0..n).map(|_| uniform(&mut r, 0.5, 2.0)).collect();
            let fit = fourier_fit(&xi, &y, &sig, order).unwrap();
            for (a, b) in fit.coef().iter().zip(&c) {
                assert!((a - b).abs() < 1e-10, "order {order} n {n}: {a} vs {b}");
            }
            assert!(fit.chi2() < 1e-18);
        }
    }
}

#[test]
fn covariance_matches_refit_scatter() {
    let mut r = rng(3);
    let xi = phases(15);
    let c = [4e-4, 2.5e-4, 5e-5, 6e-5, -2e-5];
    let mut y0 = vec![0.0; 15];
    phase_curve(&c, 2, &xi, &mut y0).unwrap();
    let sig: Vec<f64> = (0..15)
        .map(|i| 5e-5 * (1.0 + 0.5 * (i as f64 / 7.0 - 1.0)))
        .collect();
    let cov = fourier_fit(&xi, &y0, &sig, 2).unwrap().cov().to_vec();
    let nrep = 4000;
    let mut sum = [0.0; 5];
    let mut sum2 = [[0.0; 5]; 5];
    let mut chi2 = 0.0;
    for _ in 0..nrep {
        let y: Vec<f64> = y0
            .iter()
            .zip(&sig)
            .map(|(v, s)| v + s * gauss(&mut r))
            .collect();
        let f = fourier_fit(&xi, &y, &sig, 2).unwrap();
        chi2 += f.chi2();
        for i in 0..5 {
            sum[i] += f.coef()[i];
            for j in 0..5 {
                sum2[i][j] += f.coef()[i] * f.coef()[j];
            }
        }
    }
    let nf = nrep as f64;
    for i in 0..5 {
        for j in 0..5 {
            let emp = sum2[i][j] / nf - sum[i] * sum[j] / (nf * nf);
            let scale = (cov[i * 5 + i] * cov[j * 5 + j]).sqrt();
            // sampling error of a covariance from 4000 refits: ≈ 2.2 % of the scale
            assert!(
                (emp - cov[i * 5 + j]).abs() < 0.1 * scale,
                "cov[{i}][{j}] {emp:e} vs {:e}",
                cov[i * 5 + j]
            );
        }
    }
    // mean χ² = n − k
    assert!((chi2 / nf - 10.0).abs() < 0.3, "mean chi2 {}", chi2 / nf);
}

#[test]
fn bic_picks_order_2_at_realistic_snr() {
    // WASP-43b 4.5 µm-like curve (Stevenson et al. 2017): F0 ≈ 2.3e-3,
    // C1 ≈ 1.9e-3, second harmonic ~ 10 % of it, σ ≈ 1.3e-4 at 15 phases.
    let mut r = rng(4);
    let xi = phases(15);
    let c = [2.3e-3, 1.9e-3, -3.5e-4, 2.5e-4, -1.5e-4];
    let mut y0 = vec![0.0; 15];
    phase_curve(&c, 2, &xi, &mut y0).unwrap();
    let sig = vec![1.0e-4; 15];
    let mut picks = [0usize; 5];
    let trials = 200;
    for _ in 0..trials {
        let y: Vec<f64> = y0
            .iter()
            .zip(&sig)
            .map(|(v, s)| v + s * gauss(&mut r))
            .collect();
        let best = select_order(&xi, &y, &sig, 4, Criterion::Bic).unwrap();
        picks[best.order()] += 1;
    }
    eprintln!("BIC order picks (0..4) over {trials} noisy order-2 curves: {picks:?}");
    assert!(picks[2] as f64 > 0.85 * trials as f64, "{picks:?}");
    // and order 1 on order-1 data
    let c1 = [2.3e-3, 1.9e-3, -3.5e-4, 0.0, 0.0];
    phase_curve(&c1, 2, &xi, &mut y0).unwrap();
    let mut ones = 0;
    for _ in 0..trials {
        let y: Vec<f64> = y0
            .iter()
            .zip(&sig)
            .map(|(v, s)| v + s * gauss(&mut r))
            .collect();
        ones += (select_order(&xi, &y, &sig, 4, Criterion::Bic)
            .unwrap()
            .order()
            == 1) as usize;
    }
    assert!(ones as f64 > 0.85 * trials as f64, "order-1 picks {ones}");
}

#[test]
fn information_criteria() {
    let xi = phases(15);
    let y: Vec<f64> = xi
        .iter()
        .map(|x| 1.0 + 0.1 * x.cos() + 0.01 * (3.0 * x).sin())
        .collect();
    let f = fourier_fit(&xi, &y, &[0.01; 15], 2).unwrap();
    assert!((f.bic() - (f.chi2() + 5.0 * 15f64.ln())).abs() < 1e-12);
    assert!((f.aic() - (f.chi2() + 10.0)).abs() < 1e-12);
}
