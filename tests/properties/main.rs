//! Property tests (proptest, 256 cases each, fixed seed) over the safe Rust
//! API: arbitrary f64 bit patterns and lengths never panic, errors leave
//! outputs untouched, and documented results hold (E_n ≥ 0 and decreasing
//! in x, B ≥ 0, isothermal profile constant, phase curve at ξ = 0 equal to
//! F0 + ΣC_k, map minimum ≤ the map everywhere, Gauss–Legendre weights sum
//! to π). Includes the regression of the map_minimum hang (coefficients
//! near f64::MAX) found by the bad-input matrix.
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

const CANARY: u64 = 0x7ff8_dead_beef_0002;

fn runner() -> TestRunner {
    let config = Config {
        cases: 256,
        failure_persistence: None,
        ..Config::default()
    };
    TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &[8; 32]))
}

/// Any bit pattern half the time, else a moderate value.
fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<u64>().prop_map(f64::from_bits),
        -1e3f64..1e3,
        Just(0.0),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(5e-324),
    ]
}

fn untouched(v: &[f64]) -> bool {
    v.iter().all(|x| x.to_bits() == CANARY)
}

fn canary(n: usize) -> Vec<f64> {
    vec![f64::from_bits(CANARY); n]
}

#[test]
fn expn_and_planck_scalars() {
    runner()
        .run(&(any::<i32>(), any_f64(), any_f64()), |(n, x, t)| {
            let v = respect::expn(n, x);
            prop_assert!(v.is_nan() || v >= 0.0, "E_{}({}) = {}", n, x, v);
            if (0..50).contains(&n) && x.is_finite() && x > 0.0 && x < 1e3 {
                prop_assert!(respect::expn(n, x * 1.5) <= v);
            }
            let b = respect::planck_wn(x, t);
            prop_assert!(b.is_nan() || b >= 0.0, "B({}, {}) = {}", x, t, b);
            Ok(())
        })
        .unwrap();
}

#[test]
fn planck_2d_and_expn_array() {
    let s = (
        prop::collection::vec(any_f64(), 0..6),
        prop::collection::vec(any_f64(), 0..6),
    );
    runner()
        .run(&s, |(wn, temp)| {
            let mut out = canary(wn.len() * temp.len());
            match respect::planck_wn_2d(&wn, &temp, &mut out) {
                Ok(()) => prop_assert!(!out.iter().any(|v| v.to_bits() == CANARY)),
                Err(_) => prop_assert!(untouched(&out)),
            }
            let mut out = canary(wn.len());
            if respect::expn_array(2, &wn, &mut out).is_err() {
                prop_assert!(untouched(&out));
            }
            Ok(())
        })
        .unwrap();
}

#[test]
fn profiles() {
    let s = (
        prop::collection::vec(any_f64(), 0..12),
        prop::array::uniform6(any_f64()),
        any::<bool>(),
    );
    runner()
        .run(&s, |(mut p, params, smooth)| {
            if p.len() % 2 == 0 {
                // a valid grid half the time
                for (i, v) in p.iter_mut().enumerate() {
                    *v = 10f64.powf(-6.0 + i as f64);
                }
            }
            let mut t = canary(p.len());
            if respect::tp_guillot(&p, &params, None, &mut t).is_err() {
                prop_assert!(untouched(&t));
            }
            let mut t = canary(p.len());
            if respect::tp_madhu(&p, &params, smooth, &mut t).is_err() {
                prop_assert!(untouched(&t));
            }
            let mut t = canary(p.len());
            match respect::tp_isothermal(&p, params[0], &mut t) {
                Ok(()) => prop_assert!(t.iter().all(|v| *v == params[0])),
                Err(_) => prop_assert!(untouched(&t)),
            }
            Ok(())
        })
        .unwrap();
}

#[test]
fn fourier_maps() {
    let s = (
        0usize..6,
        prop::collection::vec(any_f64(), 11),
        prop::collection::vec(-10.0f64..10.0, 1..8),
    );
    runner()
        .run(&s, |(order, coef, phi)| {
            let c = &coef[..1 + 2 * order];
            let mut out = canary(phi.len());
            match respect::phase_curve(c, order, &[0.0], &mut out[..1]) {
                Ok(()) if c.iter().all(|v| v.abs() < 1e300) => {
                    let want: f64 = c[0] + (1..=order).map(|k| c[2 * k - 1]).sum::<f64>();
                    prop_assert!(
                        (out[0] - want).abs() <= 1e-12 * c.iter().map(|v| v.abs()).sum::<f64>()
                    );
                }
                Ok(()) => {}
                Err(_) => prop_assert!(untouched(&out)),
            }
            let mut out = canary(phi.len());
            let map = respect::longitude_map(c, order, &phi, &mut out);
            if map.is_err() {
                prop_assert!(untouched(&out));
            }
            if let (Ok((_, jmin)), Ok(())) = (respect::map_minimum(c, order), map) {
                for v in &out {
                    prop_assert!(
                        jmin <= v + 1e-9 * v.abs().max(1.0),
                        "minimum {} above the map {}",
                        jmin,
                        v
                    );
                }
            }
            Ok(())
        })
        .unwrap();
}

#[test]
fn fourier_fit_and_quadrature() {
    let s = (
        prop::collection::vec(any_f64(), 0..12),
        0usize..6,
        1usize..70,
    );
    runner()
        .run(&s, |(y, order, nq)| {
            let xi: Vec<f64> = (0..y.len()).map(|i| -3.0 + 0.5 * i as f64).collect();
            let sigma = vec![0.1; y.len()];
            if let Ok(fit) = respect::fourier_fit(&xi, &y, &sigma, order) {
                prop_assert_eq!(fit.coef().len(), 1 + 2 * order);
                prop_assert!(y.iter().all(|v| v.is_finite()));
            }
            let (mut mu, mut w) = (canary(nq), canary(nq));
            match respect::gauss_legendre_mu(&mut mu, &mut w) {
                Ok(()) => {
                    prop_assert!((w.iter().sum::<f64>() - core::f64::consts::PI).abs() < 1e-12);
                    prop_assert!(mu.iter().all(|m| *m > 0.0 && *m <= 1.0));
                }
                Err(_) => prop_assert!(untouched(&mu) && untouched(&w)),
            }
            Ok(())
        })
        .unwrap();
}

/// Regression (bad-input matrix): finite coefficients near f64::MAX made the
/// certified subdivision of map_minimum visit ~2^33 intervals (a hang).
#[test]
fn map_minimum_with_huge_coefficients_returns() {
    assert_eq!(
        respect::map_minimum(&[1e308; 5], 2),
        Err(respect::Error::Domain)
    );
    let (phi, jmin) = respect::map_minimum(&[1e306, 1e306, 0.0, 0.0, 0.0], 2).unwrap();
    assert!(jmin.is_finite() && (0.0..2.0 * core::f64::consts::PI).contains(&phi));
    let small = respect::map_minimum(&[1.0, 1.0, 0.0, 0.0, 0.0], 2).unwrap();
    assert!((jmin / 1e306 - small.1).abs() < 1e-12 && (phi - small.0).abs() < 1e-9);
}

/// Regression (bad-input matrix): the scratch length of the column disk
/// integration overflowed (a panic in debug builds, an abort at the C
/// boundary, a wrapped length in release); it now saturates.
#[test]
fn disk_scratch_len_saturates() {
    let grid = respect::DiskGrid::new(8, 16).unwrap();
    for n in [usize::MAX, usize::MAX / 2] {
        for mode in [respect::DiskMode::Exact, respect::DiskMode::Nodes(3)] {
            assert_eq!(
                respect::disk_flux_columns_scratch_len(&grid, 4, n, n, mode),
                usize::MAX
            );
        }
    }
}

/// Regression (fuzzing): valid arguments at the extremes (subnormal or huge
/// wavenumber / wavelength) gave NaN (0/0, ∞/∞); now the limits
/// (Rayleigh–Jeans, or 0).
#[test]
fn planck_limits_are_not_nan() {
    let vals = [
        5e-324, 1e-310, 1e-300, 1e-60, 1e-3, 1.0, 1e3, 1e60, 1e200, 1e308,
    ];
    for &x in &vals {
        for &t in &vals {
            for v in [
                respect::planck_wn(x, t),
                respect::planck_wn_dt(x, t),
                respect::planck_wl(x, t),
            ] {
                assert!(v >= 0.0, "({x}, {t}) -> {v}");
            }
        }
    }
    assert_eq!(respect::planck_wl(5e-324, 1000.0), 0.0);
    let mut out = [0.0; 100];
    respect::planck_wn_2d(&vals, &vals, &mut out).unwrap();
    assert!(out.iter().all(|v| *v >= 0.0));
    respect::planck_wl_2d(&vals, &vals, &mut out).unwrap();
    assert!(out.iter().all(|v| *v >= 0.0));
}
