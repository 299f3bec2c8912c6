//! No-allocation checks for `fourier/`.
use rand_xoshiro::rand_core::SeedableRng;

#[test]
fn fourier_kernels_allocate_nothing() {
    let coef = [4e-4, 2.5e-4, 5e-5, 6e-5, -2e-5];
    let phase: Vec<f64> = (1..16).map(|i| i as f64 / 16.0).collect();
    let xi: Vec<f64> = phase.iter().map(|&p| respect::phase_angle(p)).collect();
    let phi: Vec<f64> = (0..16)
        .map(|i| respect::sub_observer_longitude(i as f64 / 16.0))
        .collect();
    let mut y = vec![0.0; 15];
    let mut out = vec![0.0; 16];
    let (mut o2, mut o3) = (vec![0.0; 16], vec![0.0; 16]);
    respect::phase_curve(&coef, 2, &xi, &mut y).unwrap();
    let sig = vec![5e-5; 15];
    let fit = respect::fourier_fit(&xi, &y, &sig, 2).unwrap();
    let cov = fit.cov().to_vec();
    let sd: Vec<f64> = (0..5).map(|i| cov[i * 6].sqrt()).collect();
    assert_no_alloc!("phase_curve", respect::phase_curve(&coef, 2, &xi, &mut y));
    assert_no_alloc!(
        "longitude_map",
        respect::longitude_map(&coef, 2, &phi, &mut out)
    );
    assert_no_alloc!(
        "map_coefficients",
        respect::map_coefficients(&coef, 2, &mut [0.0; 5])
    );
    assert_no_alloc!(
        "map_sigma_cov",
        respect::map_sigma_cov(&cov, 2, &phi, &mut out)
    );
    assert_no_alloc!(
        "phase_curve_sigma_cov",
        respect::phase_curve_sigma_cov(&cov, 2, &phi, &mut out)
    );
    assert_no_alloc!(
        "map_sigma_diag",
        respect::map_sigma_diag(&sd, 2, &phi, &mut out)
    );
    assert_no_alloc!(
        "map_sigma_bound",
        respect::map_sigma_bound(&sd, 2, &phi, &mut out)
    );
    assert_no_alloc!(
        "map_difference",
        respect::map_difference(&coef, &cov, 2, &phi, &mut out, &mut o2, &mut o3)
    );
    assert_no_alloc!("fourier_fit", respect::fourier_fit(&xi, &y, &sig, 2));
    assert_no_alloc!(
        "select_order",
        respect::select_order(&xi, &y, &sig, 4, respect::Criterion::Bic)
    );
    assert_no_alloc!("map_minimum", respect::map_minimum(&coef, 2));
    assert_no_alloc!("stevenson2014_to_fourier", {
        respect::stevenson2014_to_fourier(
            &[4e-4, 2e-4, 40.0],
            &[1e-5, 1e-5, 3.0],
            0.81,
            &mut [0.0; 3],
            &mut [0.0; 9],
        )
    });
    assert_no_alloc!("stevenson2017_to_fourier", {
        let p = [2.3e-3, 1.9e-3, 0.03, 2e-4, 0.05];
        respect::stevenson2017_to_fourier(&p, &[1e-5; 5], 0.81, 0.0, &mut [0.0; 5], &mut [0.0; 25])
    });
    let nw = 4;
    let flux: Vec<f64> = (0..15 * nw)
        .map(|i| y[i / nw] * (1.0 + 0.01 * (i % nw) as f64))
        .collect();
    let ferr = vec![5e-5; 15 * nw];
    let (mut r, mut re) = (vec![0.0; 16 * nw], vec![0.0; 16 * nw]);
    let op: Vec<f64> = (0..16).map(|i| i as f64 / 16.0).collect();
    assert_no_alloc!(
        "resolve_spectra",
        respect::resolve_spectra(&phase, &flux, &ferr, nw, 2, &op, &mut r, &mut re)
    );
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(3);
    let mut scratch = vec![0.0; respect::montecarlo_scratch_len(200, 16, 2)];
    let (mut m, mut s, mut pc) = (vec![0.0; 16], vec![0.0; 16], vec![0.0; 32]);
    assert_no_alloc!("montecarlo_map", {
        let mut smp = respect::GaussianCoefficients::new(&coef, &cov, 2).unwrap();
        respect::montecarlo_map(
            &mut smp,
            &mut rng,
            &phi,
            200,
            &[16.0, 84.0],
            &mut scratch,
            &mut m,
            &mut s,
            &mut pc,
        )
    });
    assert_no_alloc!("montecarlo_map stevenson2017", {
        let p = [2.3e-3, 1.9e-3, 0.03, 2e-4, 0.05];
        let sg = [1e-5; 5];
        let mut smp = respect::Stevenson2017Draws::new(&p, &sg, 0.81, 0.0).unwrap();
        respect::montecarlo_map(
            &mut smp,
            &mut rng,
            &phi,
            200,
            &[],
            &mut [],
            &mut m,
            &mut s,
            &mut [],
        )
    });
    assert_no_alloc!("nonnegative_fraction", {
        let mut smp = respect::GaussianCoefficients::new(&coef, &cov, 2).unwrap();
        respect::nonnegative_fraction(&mut smp, &mut rng, 200, &mut [0.0])
    });
}
