//! Bad input: each gets its status and leaves outputs untouched.
use respect::*;

const CANARY: f64 = 1234.5678;

fn phases() -> Vec<f64> {
    (1..16).map(|i| i as f64 / 16.0).collect()
}

#[test]
fn pipeline_bad_input() {
    let ph = phases();
    let nw = 3;
    let f: Vec<f64> = (0..45).map(|i| 1e-4 * (1.0 + (i as f64).sin())).collect();
    let e = vec![1e-5; 45];
    let op = [0.0, 0.5];
    let mut r = [CANARY; 6];
    let mut re = [CANARY; 6];
    let mut call = |ph: &[f64], f: &[f64], e: &[f64], nw: usize, order: usize, op: &[f64]| {
        let n = op.len() * nw;
        let res = resolve_spectra(
            ph,
            f,
            e,
            nw,
            order,
            op,
            &mut r[..n.min(6)],
            &mut re[..n.min(6)],
        );
        assert!(r.iter().chain(&re).all(|&v| v == CANARY), "output touched");
        res
    };
    use Error::*;
    assert_eq!(
        call(&ph[..4], &f[..12], &e[..12], nw, 2, &op),
        Err(BadLength)
    ); // nphase < 2N+1
    assert_eq!(call(&ph, &f, &e, 0, 2, &op), Err(BadLength));
    assert_eq!(call(&ph, &f, &e, nw, 2, &[]), Err(BadLength));
    assert_eq!(call(&ph, &f, &e, nw, 5, &op), Err(BadLength));
    assert_eq!(call(&ph, &f, &e, nw, 3, &op), Err(Nullspace));
    let mut e2 = e.clone();
    e2[44] = 0.0;
    assert_eq!(call(&ph, &f, &e2, nw, 2, &op), Err(Domain));
    e2[44] = -1e-5;
    assert_eq!(call(&ph, &f, &e2, nw, 2, &op), Err(Domain));
    e2[44] = f64::NAN;
    assert_eq!(call(&ph, &f, &e2, nw, 2, &op), Err(NonFinite));
    let mut f2 = f.clone();
    f2[44] = f64::INFINITY;
    assert_eq!(call(&ph, &f2, &e, nw, 2, &op), Err(NonFinite));
    assert_eq!(call(&[0.3; 15], &f, &e, nw, 2, &op), Err(Singular));
    // only 3 distinct phases for 5 coefficients
    let ph3: Vec<f64> = (0..15).map(|i| [0.1, 0.4, 0.7][i % 3]).collect();
    assert_eq!(call(&ph3, &f, &e, nw, 2, &op), Err(Singular));
    assert_eq!(call(&ph, &f, &e, nw, 2, &[f64::NAN, 0.5]), Err(NonFinite));
}

#[test]
fn covariance_must_be_symmetric_psd() {
    let mut out = [CANARY; 2];
    let phi = [0.0, 1.0];
    let mut cov = [0.0; 9];
    cov[0] = 1.0;
    cov[4] = 1.0;
    cov[8] = 1.0;
    cov[1] = 0.5; // not symmetric
    assert_eq!(
        map_sigma_cov(&cov, 1, &phi, &mut out),
        Err(Error::NotPositiveSemidefinite)
    );
    cov[3] = 0.5;
    assert!(map_sigma_cov(&cov, 1, &phi, &mut out).is_ok());
    out = [CANARY; 2];
    cov[1] = 2.0;
    cov[3] = 2.0; // symmetric, indefinite
    assert_eq!(
        map_sigma_cov(&cov, 1, &phi, &mut out),
        Err(Error::NotPositiveSemidefinite)
    );
    cov[0] = -1.0;
    assert_eq!(
        map_sigma_cov(&cov, 1, &phi, &mut out),
        Err(Error::NotPositiveSemidefinite)
    );
    cov[0] = f64::NAN;
    assert_eq!(
        map_sigma_cov(&cov, 1, &phi, &mut out),
        Err(Error::NonFinite)
    );
    assert_eq!(out, [CANARY; 2]);
    // PSD but singular is fine
    let sing = [1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0];
    assert!(map_sigma_cov(&sing, 1, &phi, &mut out).is_ok());
    let mut s = GaussianCoefficients::new(
        &[1.0, 0.0, 0.0],
        &[1.0, 2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        1,
    )
    .unwrap();
    let (mut m, mut sd) = ([CANARY], [CANARY]);
    assert_eq!(
        montecarlo_map(
            &mut s,
            &mut super::rng(0),
            &[0.0],
            10,
            &[],
            &mut [],
            &mut m,
            &mut sd,
            &mut []
        ),
        Err(Error::NotPositiveSemidefinite)
    );
    assert_eq!((m, sd), ([CANARY], [CANARY]));
}

#[test]
fn fit_and_map_bad_input() {
    let xi: Vec<f64> = (0..6).map(|i| i as f64).collect();
    let y = [1.0; 6];
    assert_eq!(
        fourier_fit(&xi, &y, &[1.0; 6], 3).err(),
        Some(Error::BadLength)
    );
    assert_eq!(
        fourier_fit(&xi, &y, &[1.0; 6], 5).err(),
        Some(Error::BadLength)
    );
    assert_eq!(
        fourier_fit(&xi, &y, &[1.0, 1.0, 1.0, 1.0, 1.0, 0.0], 2).err(),
        Some(Error::Domain)
    );
    assert_eq!(
        fourier_fit(&[0.5; 6], &y, &[1.0; 6], 1).err(),
        Some(Error::Singular)
    );
    assert_eq!(
        fourier_fit(&xi, &[1.0, 1.0, f64::NAN, 1.0, 1.0, 1.0], &[1.0; 6], 1).err(),
        Some(Error::NonFinite)
    );
    let mut out = [CANARY];
    assert_eq!(
        phase_curve(&[1.0, 0.0], 1, &[0.0], &mut out),
        Err(Error::BadLength)
    );
    assert_eq!(
        phase_curve(&[1.0, 0.0, 0.0], 1, &[f64::NAN], &mut out),
        Err(Error::NonFinite)
    );
    assert_eq!(
        phase_curve(&[1.0, 0.0, 0.0], 1, &[], &mut []),
        Err(Error::BadLength)
    );
    assert_eq!(
        longitude_map(&[1.0, 0.0, 0.0, 0.0, 0.0, 0.1, 0.0], 3, &[0.0], &mut out),
        Err(Error::Nullspace)
    );
    assert_eq!(
        map_minimum(&[1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1], 3),
        Err(Error::Nullspace)
    );
    assert_eq!(out, [CANARY]);
    let (mut c, mut v) = ([CANARY; 3], [CANARY; 9]);
    assert_eq!(
        stevenson2014_to_fourier(&[1.0, 0.1, 0.0], &[0.1, -0.1, 1.0], 0.8, &mut c, &mut v),
        Err(Error::Domain)
    );
    assert_eq!(
        stevenson2014_to_fourier(&[1.0, 0.1, 0.0], &[0.1, 0.1, 1.0], 0.0, &mut c, &mut v),
        Err(Error::Domain)
    );
    assert_eq!((c, v), ([CANARY; 3], [CANARY; 9]));
}
