//! Inversion exactness: disk-integrating the map numerically returns the phase curve.
use super::{rng, uniform};
use respect::{longitude_map, n_coef, phase_curve, transfer_factor};
use std::f64::consts::PI;

/// Edge-on disk integral of a latitude-independent map J(φ) seen from
/// sub-observer longitude `phi0`: Σ J μ dA / Σ μ dA over the visible
/// hemisphere, μ = cos(lat) cos(φ − φ0), on a fine midpoint lat–lon grid
/// (the longitude cells span the visible hemisphere exactly).
fn disk_integrate(coef: &[f64], order: usize, phi0: f64) -> f64 {
    let (nlat, nlon) = (90, 4000);
    let dl = PI / nlon as f64;
    let lons: Vec<f64> = (0..nlon)
        .map(|j| phi0 - PI / 2.0 + (j as f64 + 0.5) * dl)
        .collect();
    let mut jmap = vec![0.0; nlon];
    longitude_map(coef, order, &lons, &mut jmap).unwrap();
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..nlat {
        let lat0 = -PI / 2.0 + PI * i as f64 / nlat as f64;
        let lat1 = lat0 + PI / nlat as f64;
        let latc = 0.5 * (lat0 + lat1);
        for (lon, jv) in lons.iter().zip(&jmap) {
            let mu = latc.cos() * (lon - phi0).cos();
            let da = dl * (lat1.sin() - lat0.sin());
            num += jv * mu * da;
            den += mu * da;
        }
    }
    num / den
}

#[test]
fn transfer_factors() {
    assert_eq!(transfer_factor(0), 1.0);
    assert_eq!(transfer_factor(1), PI / 4.0);
    assert_eq!(transfer_factor(2), 1.0 / 3.0);
    assert_eq!(transfer_factor(4), -1.0 / 15.0);
    assert_eq!(transfer_factor(3), 0.0);
    assert_eq!(transfer_factor(5), 0.0);
    assert_eq!(transfer_factor(6), 1.0 / 35.0);
}

#[test]
fn paper_order2_map() {
    // Cubillos et al. 2021 eq. normalized_map
    let c = [1.0, 0.2, -0.1, 0.05, 0.03];
    let phi = [0.0, 0.4, -1.3, 2.9];
    let mut j = [0.0; 4];
    longitude_map(&c, 2, &phi, &mut j).unwrap();
    for (p, v) in phi.iter().zip(j) {
        let want = c[0]
            + 4.0 / PI * (c[1] * p.cos() - c[2] * p.sin())
            + 3.0 * (c[3] * (2.0 * p).cos() - c[4] * (2.0 * p).sin());
        assert!((v - want).abs() < 1e-15, "{v} {want}");
    }
}

#[test]
fn inversion_is_exact_orders_1_2_4() {
    let mut r = rng(1);
    let mut worst = 0.0f64;
    for order in [1usize, 2, 4] {
        for _trial in 0..3 {
            let mut c = vec![0.0; n_coef(order)];
            c[0] = 1.0;
            for k in 1..=order {
                if k % 2 == 1 && k >= 3 {
                    continue;
                }
                let amp = 0.15 / (k * k) as f64;
                c[2 * k - 1] = uniform(&mut r, -amp, amp);
                c[2 * k] = uniform(&mut r, -amp, amp);
            }
            for i in 0..12 {
                let xi = -PI + 2.0 * PI * (i as f64 + 0.3) / 12.0;
                let mut f = [0.0];
                phase_curve(&c, order, &[xi], &mut f).unwrap();
                let num = disk_integrate(&c, order, -xi); // sub-observer longitude φ0 = −ξ
                let e = (num - f[0]).abs() / f[0].abs();
                worst = worst.max(e);
                assert!(e < 1e-6, "order {order} xi {xi}: {num} vs {} ({e:e})", f[0]);
            }
        }
    }
    eprintln!("inversion: worst relative error {worst:.2e} (orders 1, 2, 4)");
}

#[test]
fn nullspace_is_refused_unless_zero() {
    let mut out = [0.0];
    let mut c = [1.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0];
    assert!(longitude_map(&c, 3, &[0.0], &mut out).is_ok());
    c[5] = 1e-300;
    assert_eq!(
        longitude_map(&c, 3, &[0.0], &mut out),
        Err(respect::Error::Nullspace)
    );
    assert_eq!(out[0], 1.0 + 0.1 / (PI / 4.0)); // from the successful call only
}

#[test]
fn high_orders_are_evaluated_term_by_term() {
    // order 6 (beyond the fixed-size kernels) still works for the map algebra
    let mut c = vec![0.0; n_coef(6)];
    c[0] = 1.0;
    c[11] = 0.01; // C6
    let mut j = [0.0];
    longitude_map(&c, 6, &[0.3], &mut j).unwrap();
    assert!((j[0] - (1.0 + 0.01 * (6.0f64 * 0.3).cos() * 35.0)).abs() < 1e-14);
}
