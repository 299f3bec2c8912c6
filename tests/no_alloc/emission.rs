//! No-allocation checks for `emission/`.
use respect::{
    cloud_deck, flux, flux_e3, flux_jacobian, gauss_legendre_mu, intensity, intensity_jacobian,
    optical_depth, optical_depth_pressure, pyratbay_angles, Angles, Column, RtScheme,
};

#[test]
fn emission_kernels_allocate_nothing() {
    let (nl, nw) = (8, 150);
    let alt: Vec<f64> = (0..nl).map(|k| (nl - k) as f64).collect();
    let p: Vec<f64> = (0..nl).map(|k| 10f64.powi(k as i32 - 4)).collect();
    let ext: Vec<f64> = (0..nl * nw).map(|i| 0.1 + (i % 13) as f64).collect();
    let bb: Vec<f64> = (0..nl * nw).map(|i| 1.0 + (i / nw) as f64).collect();
    let mut tau = vec![0.0; nl * nw];
    let mut ideep = vec![0i32; nw];
    assert_no_alloc!(
        "optical_depth",
        optical_depth(&ext, &alt, nw, 0, 20.0, &mut tau, &mut ideep).unwrap()
    );
    let mut t2 = tau.clone();
    let mut d2 = ideep.clone();
    assert_no_alloc!(
        "optical_depth_pressure",
        optical_depth_pressure(&ext, &p, &[980.0], nw, 0, 20.0, &mut t2, &mut d2).unwrap()
    );
    let mu = [1.0, 0.5, 0.2];
    let col = Column {
        tau: &tau,
        bbody: &bb,
        nwave: nw,
        ideep: Some(&ideep),
        itop: 0,
    };
    let mut out = vec![0.0; mu.len() * nw];
    let mut f = vec![0.0; nw];
    let mut jac = vec![0.0; mu.len() * nl * nw];
    let mut fj = vec![0.0; nl * nw];
    let (pm, pw) = pyratbay_angles();
    for s in [RtScheme::Trapezoid, RtScheme::Linear] {
        assert_no_alloc!("intensity", intensity(&col, &mu, s, &mut out).unwrap());
        assert_no_alloc!(
            "flux GL",
            flux(&col, Angles::GaussLegendre(16), s, &mut f).unwrap()
        );
        assert_no_alloc!("flux PB", flux(&col, Angles::PyratBay, s, &mut f).unwrap());
        let ang = Angles::Custom {
            mu: &pm,
            weights: &pw,
        };
        assert_no_alloc!("flux custom", flux(&col, ang, s, &mut f).unwrap());
        assert_no_alloc!(
            "intensity_jacobian",
            intensity_jacobian(&col, &mu, s, Some(&bb), &mut jac).unwrap()
        );
        assert_no_alloc!(
            "flux_jacobian",
            flux_jacobian(&col, ang, s, None, &mut fj).unwrap()
        );
    }
    assert_no_alloc!("flux_e3", flux_e3(&col, &mut f).unwrap());
    let (mut m, mut w) = ([0.0; 64], [0.0; 64]);
    assert_no_alloc!(
        "gauss_legendre_mu",
        gauss_legendre_mu(&mut m, &mut w).unwrap()
    );
    assert_no_alloc!("pyratbay_angles", pyratbay_angles());
    let mut bb2 = bb.clone();
    assert_no_alloc!(
        "cloud_deck",
        cloud_deck(&p, 0.05, &mut t2, &mut bb2, &mut d2).unwrap()
    );
}
