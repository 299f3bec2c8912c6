//! Positivity: the exact map minimum vs a dense grid, the non-negative
//! fraction of Monte Carlo maps.
use super::{rng, uniform};
use respect::*;
use std::f64::consts::PI;

/// Dense grid (2^16 points) then a local 2^12-point refinement around the
/// best cell, twice: resolves the minimum to ≪ 1e-12.
fn grid_min(c: &[f64], order: usize) -> f64 {
    let n = 1 << 16;
    let phi: Vec<f64> = (0..n).map(|i| 2.0 * PI * i as f64 / n as f64).collect();
    let mut j = vec![0.0; n];
    longitude_map(c, order, &phi, &mut j).unwrap();
    let (mut best, mut bv) = (0usize, f64::INFINITY);
    for (i, &v) in j.iter().enumerate() {
        if v < bv {
            bv = v;
            best = i;
        }
    }
    let (mut centre, mut h) = (phi[best], 2.0 * PI / n as f64);
    for _ in 0..3 {
        let m = 4096;
        let p: Vec<f64> = (0..=m)
            .map(|i| centre - h + 2.0 * h * i as f64 / m as f64)
            .collect();
        let mut v = vec![0.0; m + 1];
        longitude_map(c, order, &p, &mut v).unwrap();
        let (i, &vmin) = v
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))
            .unwrap();
        bv = bv.min(vmin);
        centre = p[i];
        h = 2.0 * h / m as f64;
    }
    bv
}

#[test]
fn exact_minimum_matches_dense_grid() {
    let mut r = rng(7);
    let mut worst = 0.0f64;
    for trial in 0..60 {
        let order = if trial % 3 == 0 { 1 } else { 2 };
        let mut c = vec![0.0; n_coef(order)];
        c[0] = uniform(&mut r, -0.2, 1.0);
        for v in c.iter_mut().skip(1) {
            *v = uniform(&mut r, -0.3, 0.3);
        }
        if trial == 1 {
            // near-degenerate: a flat inflection
            c = vec![1.0, 0.3, 0.0, 0.3 / (3.0 * PI), 0.0]; // a1 = 4 a2: triple root of J′ at π
        }
        let (phi, jmin) = map_minimum(&c, order).unwrap();
        let g = grid_min(&c, order);
        let mut at = [0.0];
        longitude_map(&c, order, &[phi], &mut at).unwrap();
        assert!((at[0] - jmin).abs() < 1e-15, "{} {jmin}", at[0]);
        assert!(
            jmin <= g + 1e-15,
            "trial {trial}: exact {jmin} above grid {g}"
        );
        assert!(g - jmin < 1e-12, "trial {trial}: exact {jmin} grid {g}");
        worst = worst.max((g - jmin).abs());
        assert_eq!(map_is_negative(&c, order).unwrap(), jmin < 0.0);
    }
    eprintln!("map minimum: worst |grid - exact| = {worst:.2e}");
    // order 1 closed form: F0 − (4/π) √(C1² + D1²)
    let (_, m) = map_minimum(&[1.0, 0.3, -0.4], 1).unwrap();
    assert!((m - (1.0 - 4.0 / PI * 0.5)).abs() < 1e-15);
}

/// Regression (found by fuzzing `fourier`): harmonics so small that J′ and
/// J″ are subnormal defeated every certificate of the subdivision (~2^32
/// intervals, 13 s for one call in a debug build). The minimum must lie where
/// the same map scaled by 2^600 (exact) has its minimum, by a dense grid.
#[test]
fn tiny_harmonics_minimum() {
    let up = 2f64.powi(600);
    for (c, order) in [
        // the fuzzer's input
        (
            &[
                2.45387593591015e-310,
                2.405e-320,
                0.0,
                5e-324,
                0.0,
                0.0,
                0.0,
                1.3e-322,
                0.0,
            ][..],
            4,
        ),
        (&[1.0, 1e-315, -3e-316, 0.0, 2e-317][..], 2),
        (&[0.0, 3e-300, 1e-301, -1e-300, 0.0][..], 2),
    ] {
        let (phi, jmin) = map_minimum(c, order).unwrap();
        let mut at = [0.0];
        longitude_map(c, order, &[phi], &mut at).unwrap();
        assert_eq!(at[0], jmin, "{c:?}");
        let s: Vec<f64> = c.iter().map(|v| v * up).collect();
        longitude_map(&s, order, &[phi], &mut at).unwrap();
        let g = grid_min(&s, order);
        let scale = s[1..].iter().fold(0.0f64, |a, v| a.max(v.abs()));
        assert!(
            at[0] - g < 1e-12 * scale,
            "{c:?}: J(phi) {} above the grid minimum {g} (scaled by 2^600)",
            at[0]
        );
    }
}

#[test]
fn nonnegative_fraction_converges() {
    // a map whose minimum is ≈ 0.3 σ above zero: a sizeable fraction of draws goes negative
    let c = [1.0 - 0.4833802276324186 + 0.03, 0.5, 0.0, 0.04, 0.0];
    let (_, jmin) = map_minimum(&c, 2).unwrap();
    let mut cov = vec![0.0; 25];
    for (i, s) in [0.05f64, 0.04, 0.04, 0.02, 0.02].iter().enumerate() {
        cov[i * 5 + i] = s * s;
    }
    eprintln!("nominal minimum {jmin}");
    let mut fr = Vec::new();
    for (k, nd) in [1000usize, 4000, 16000].iter().enumerate() {
        let mut s = GaussianCoefficients::new(&c, &cov, 2).unwrap();
        let mut f = [0.0];
        nonnegative_fraction(&mut s, &mut rng(100 + k as u64), *nd, &mut f).unwrap();
        fr.push(f[0]);
    }
    // a long reference run
    let mut s = GaussianCoefficients::new(&c, &cov, 2).unwrap();
    let mut fref = [0.0];
    nonnegative_fraction(&mut s, &mut rng(99), 64000, &mut fref).unwrap();
    eprintln!(
        "non-negative fraction at 1k, 4k, 16k draws: {fr:?}; 64k: {}",
        fref[0]
    );
    let p = fref[0];
    assert!(p > 0.05 && p < 0.95);
    for (f, nd) in fr.iter().zip([1000.0, 4000.0, 16000.0]) {
        let se = (p * (1.0 - p) / nd).sqrt();
        assert!((f - p).abs() < 4.0 * se, "{f} vs {p} ± {se}");
    }
    // a grid check of the same statistic on the long run's draws would take
    // long in debug; instead compare with a direct grid test for 2000 draws
    let mut s = GaussianCoefficients::new(&c, &cov, 2).unwrap();
    let mut a = [0.0];
    nonnegative_fraction(&mut s, &mut rng(5), 2000, &mut a).unwrap();
    let mut r = rng(5);
    let mut g = GaussianCoefficients::new(&c, &cov, 2).unwrap();
    g.prepare(0).unwrap();
    let phi: Vec<f64> = (0..2048).map(|i| 2.0 * PI * i as f64 / 2048.0).collect();
    let mut j = vec![0.0; 2048];
    let mut good = 0;
    let mut coef = [0.0; 5];
    for _ in 0..2000 {
        g.draw(&mut r, &mut coef);
        longitude_map(&coef, 2, &phi, &mut j).unwrap();
        good += j.iter().all(|&v| v >= 0.0) as usize;
    }
    // the grid can only overestimate the fraction (it can miss a dip)
    let fg = good as f64 / 2000.0;
    assert!(fg >= a[0] && fg - a[0] < 0.005, "grid {fg} exact {}", a[0]);
}
