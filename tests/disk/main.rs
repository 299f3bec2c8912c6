//! Disk integration (src/disk/): geometry, convergence, the Fourier transfer
//! factors, node mode against exact mode, bad input.

use core::f64::consts::PI;

use respect::{
    disk_flux_exact, disk_flux_exact_scratch_len, disk_flux_nodes, disk_weights, DiskGrid, Error,
    SliceIntensity, PAPER_GRID,
};

/// Slices whose intensity is `f(slice_centre_longitude, mu, w)`.
struct Analytic<F: Fn(f64, f64, usize) -> f64> {
    nslice: usize,
    nwave: usize,
    f: F,
}

impl<F: Fn(f64, f64, usize) -> f64> SliceIntensity for Analytic<F> {
    fn nslice(&self) -> usize {
        self.nslice
    }
    fn nwave(&self) -> usize {
        self.nwave
    }
    fn intensity(&self, slice: usize, mu: &[f64], out: &mut [f64]) -> respect::Result<()> {
        let lon = -PI + 2.0 * PI * slice as f64 / self.nslice as f64;
        for (k, &m) in mu.iter().enumerate() {
            assert!(m > 0.0 && m <= 1.0, "mu {m} outside (0, 1]");
            for w in 0..self.nwave {
                out[k * self.nwave + w] = (self.f)(lon, m, w);
            }
        }
        Ok(())
    }
}

fn exact(grid: &DiskGrid, model: &impl SliceIntensity, phase: &[f64]) -> Vec<f64> {
    let mut scratch =
        vec![0.0; disk_flux_exact_scratch_len(grid, model.nslice(), model.nwave(), phase.len())];
    let mut out = vec![0.0; phase.len() * model.nwave()];
    disk_flux_exact(grid, model, phase, &mut scratch, &mut out).unwrap();
    out
}

/// Gauss–Legendre nodes on (0, 1) by Newton iteration on P_n (test-only oracle).
fn gauss_nodes(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                    p0 = p1;
                    p1 = p2;
                }
                let dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                x -= p1 / dp;
            }
            0.5 * (x + 1.0)
        })
        .collect()
}

#[test]
fn uniform_planet_gives_pi_with_second_order_convergence() {
    let mut prev = f64::INFINITY;
    println!("grid        |F/(pi I) - 1|");
    for (nlat, nlon) in [
        (8, 16),
        (16, 32),
        (32, 64),
        (64, 128),
        (128, 256),
        (256, 512),
    ] {
        let grid = DiskGrid::new(nlat, nlon).unwrap();
        let model = Analytic {
            nslice: 16,
            nwave: 2,
            f: |_, _, w| 1.0 + w as f64,
        };
        let phase = [0.0, 0.1, 0.25, 0.5, 0.8];
        let f = exact(&grid, &model, &phase);
        let err = f
            .chunks(2)
            .flat_map(|r| [(r[0] / PI - 1.0).abs(), (r[1] / (2.0 * PI) - 1.0).abs()])
            .fold(0.0f64, f64::max);
        println!("{nlat:>4} x {nlon:<4}  {err:.3e}");
        if prev.is_finite() {
            assert!(
                err < prev / 3.5,
                "error {err} did not fall as the square of the cell size ({prev})"
            );
        }
        prev = err;
    }
    assert!(prev < 5e-5);
}

#[test]
fn a_fourier_map_gives_its_phase_curve() {
    // J(lon) = F0 + sum_k (C_k cos k lon - D_k sin k lon) / T_k, mu-independent;
    // disk-integrated and divided by pi it is F0 + sum_k C_k cos k xi + D_k sin k xi.
    let (f0, c1, d1, c2, d2) = (1.0, 0.3, -0.1, 0.05, 0.02);
    let (t1, t2) = (PI / 4.0, 1.0 / 3.0);
    let map = move |lon: f64| {
        f0 + (c1 * lon.cos() - d1 * lon.sin()) / t1
            + (c2 * (2.0 * lon).cos() - d2 * (2.0 * lon).sin()) / t2
    };
    // the Fourier module's phase curve of the same coefficients
    let curve = |p: f64| {
        let mut out = [0.0];
        respect::phase_curve(
            &[f0, c1, d1, c2, d2],
            2,
            &[respect::phase_angle(p)],
            &mut out,
        )
        .unwrap();
        out[0]
    };
    let phase: Vec<f64> = (0..16).map(|i| i as f64 / 16.0).collect();
    let mut prev = f64::INFINITY;
    for (nlat, nlon) in [(32, 64), (64, 128), (128, 256)] {
        let grid = DiskGrid::new(nlat, nlon).unwrap();
        // every longitude cell its own slice, the map sampled at its centre
        let model = Analytic {
            nslice: nlon,
            nwave: 1,
            f: move |lon, _, _| map(lon),
        };
        let f = exact(&grid, &model, &phase);
        let err = phase
            .iter()
            .zip(&f)
            .map(|(&p, &fp)| (fp / PI - curve(p)).abs() / curve(p))
            .fold(0.0f64, f64::max);
        println!("{nlat} x {nlon}: max relative error {err:.3e}");
        assert!(err < prev, "no convergence");
        prev = err;
    }
    assert!(prev < 2e-4, "{prev}");
}

/// A limb-darkened, longitudinally varying, multi-wavelength planet.
fn limb_darkened(lon: f64, mu: f64, w: usize) -> f64 {
    let t = 1.0 + 0.4 * (lon - 0.4).cos();
    let tau = 0.5 + w as f64;
    t * (0.3 + 0.7 * mu) + 0.5 * t * t * (1.0 - (-tau / mu).exp()) * mu
}

#[test]
fn node_mode_matches_exact_mode() {
    let grid = PAPER_GRID;
    let nslice = 16;
    let nwave = 4;
    let model = Analytic {
        nslice,
        nwave,
        f: limb_darkened,
    };
    let phase: Vec<f64> = (0..16).map(|i| i as f64 / 16.0).collect();
    let f_exact = exact(&grid, &model, &phase);
    for nnode in [4, 6, 8, 12] {
        let nodes = gauss_nodes(nnode);
        let mut inodes = vec![0.0; nslice * nnode * nwave];
        for (s, chunk) in inodes.chunks_exact_mut(nnode * nwave).enumerate() {
            model.intensity(s, &nodes, chunk).unwrap();
        }
        let mut f = vec![0.0; phase.len() * nwave];
        disk_flux_nodes(&grid, nslice, &nodes, &inodes, nwave, &phase, &mut f).unwrap();
        let err = f
            .iter()
            .zip(&f_exact)
            .map(|(a, b)| ((a - b) / b).abs())
            .fold(0.0f64, f64::max);
        println!("{nnode} Gauss nodes: max relative difference from exact {err:.3e}");
        if nnode >= 8 {
            assert!(err < 1e-4, "{nnode} nodes: {err}");
        }

        // the weights reproduce the node-mode flux
        let mut w = vec![0.0; phase.len() * nslice * nnode];
        disk_weights(&grid, nslice, &nodes, &phase, &mut w).unwrap();
        for (p, wp) in w.chunks_exact(nslice * nnode).enumerate() {
            for iw in 0..nwave {
                let fw: f64 = (0..nslice * nnode)
                    .map(|sk| wp[sk] * inodes[sk * nwave + iw])
                    .sum();
                assert!((fw / f[p * nwave + iw] - 1.0).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn bad_input_is_refused_and_leaves_outputs_untouched() {
    let grid = PAPER_GRID;
    let model = Analytic {
        nslice: 16,
        nwave: 1,
        f: |_, _, _| 1.0,
    };
    let mut scratch = vec![0.0; disk_flux_exact_scratch_len(&grid, 16, 1, 2)];
    let mut out = [7.0; 2];
    let run = |phase: &[f64], scratch: &mut [f64], out: &mut [f64]| {
        disk_flux_exact(&grid, &model, phase, scratch, out)
    };
    assert_eq!(run(&[0.1, 1.0], &mut scratch, &mut out), Err(Error::Domain));
    assert_eq!(
        run(&[0.1, -0.1], &mut scratch, &mut out),
        Err(Error::Domain)
    );
    assert_eq!(
        run(&[0.1, f64::NAN], &mut scratch, &mut out),
        Err(Error::NonFinite)
    );
    assert_eq!(run(&[], &mut scratch, &mut out[..0]), Err(Error::BadLength));
    assert_eq!(
        run(&[0.1, 0.2], &mut scratch[1..], &mut out),
        Err(Error::BadLength)
    );
    assert_eq!(run(&[0.1], &mut scratch, &mut out), Err(Error::BadLength));
    let five = Analytic {
        nslice: 5,
        nwave: 1,
        f: |_, _, _| 1.0,
    };
    assert_eq!(
        disk_flux_exact(&grid, &five, &[0.1, 0.2], &mut scratch, &mut out),
        Err(Error::BadLength)
    );
    assert_eq!(out, [7.0; 2]);
    assert_eq!(DiskGrid::new(0, 64), Err(Error::BadLength));

    let nodes = [0.2, 0.5, 0.9];
    let inodes = [1.0; 16 * 3];
    let mut f = [7.0];
    let nm = |nodes: &[f64], inodes: &[f64], phase: &[f64], f: &mut [f64]| {
        disk_flux_nodes(&grid, 16, nodes, inodes, 1, phase, f)
    };
    assert_eq!(
        nm(&[0.2, 0.2, 0.9], &inodes, &[0.1], &mut f),
        Err(Error::Domain)
    );
    assert_eq!(
        nm(&[0.0, 0.5, 0.9], &inodes, &[0.1], &mut f),
        Err(Error::Domain)
    );
    assert_eq!(
        nm(&[0.2, 0.5, 1.5], &inodes, &[0.1], &mut f),
        Err(Error::Domain)
    );
    assert_eq!(
        nm(&[0.2, f64::NAN, 0.9], &inodes, &[0.1], &mut f),
        Err(Error::NonFinite)
    );
    assert_eq!(nm(&[], &inodes, &[0.1], &mut f), Err(Error::BadLength));
    assert_eq!(
        nm(&nodes, &inodes[1..], &[0.1], &mut f),
        Err(Error::BadLength)
    );
    let mut bad = inodes;
    bad[5] = f64::INFINITY;
    assert_eq!(nm(&nodes, &bad, &[0.1], &mut f), Err(Error::NonFinite));
    assert_eq!(f, [7.0]);
}

/// Isothermal, optically thick slices of plane-parallel columns: π B in both
/// modes, to the grid's discretisation error, falling as the grid is refined.
#[test]
fn isothermal_thick_columns_give_pi_b() {
    use respect::{
        disk_flux_columns, disk_flux_columns_scratch_len, ColumnSlices, DiskMode, RtScheme,
    };
    let (nslice, nlayers, nwave) = (8, 20, 3);
    let mut tau = vec![0.0; nslice * nlayers * nwave];
    let mut b = vec![0.0; tau.len()];
    for s in 0..nslice {
        for l in 0..nlayers {
            for w in 0..nwave {
                let k = (s * nlayers + l) * nwave + w;
                tau[k] = 1e-4 * 10f64.powf(l as f64 * 6.0 / (nlayers - 1) as f64) * (w + 1) as f64;
                b[k] = 5.0 + w as f64;
            }
        }
        for w in 0..nwave {
            tau[(s * nlayers) * nwave + w] = 0.0;
        }
    }
    for scheme in [RtScheme::Linear, RtScheme::Trapezoid] {
        let slices = ColumnSlices::new(&tau, &b, None, nslice, nwave, 0, scheme).unwrap();
        let (mut first, mut prev) = (f64::INFINITY, f64::INFINITY);
        for (nlat, nlon) in [(8, 16), (16, 32), (32, 64), (64, 128), (128, 256)] {
            let grid = DiskGrid::new(nlat, nlon).unwrap();
            let phase = [0.0, 0.3, 0.5];
            let mut errs = [0.0; 2];
            for (e, mode) in errs.iter_mut().zip([DiskMode::Exact, DiskMode::Nodes(6)]) {
                let mut scratch =
                    vec![0.0; disk_flux_columns_scratch_len(&grid, nslice, nwave, 3, mode)];
                let mut f = vec![0.0; 3 * nwave];
                disk_flux_columns(&grid, &slices, mode, &phase, &mut scratch, &mut f).unwrap();
                *e = f
                    .chunks(nwave)
                    .flat_map(|r| {
                        r.iter()
                            .enumerate()
                            .map(|(w, v)| (v / (PI * (5.0 + w as f64)) - 1.0).abs())
                    })
                    .fold(0.0, f64::max);
            }
            println!(
                "{scheme:?} {nlat} x {nlon}: |F/(pi B) - 1| exact {:.3e}, 6 nodes {:.3e}",
                errs[0], errs[1]
            );
            // an isothermal column has I(mu) = B exactly, so both modes agree
            assert!((errs[0] - errs[1]).abs() < 1e-12);
            if first.is_infinite() {
                first = errs[0];
            }
            prev = errs[0];
        }
        // the terminator cuts cells differently at each resolution, so the
        // error is not monotone at every phase; over a 16x refinement it must
        // fall by more than first order would give
        assert!(prev < first / 32.0 && prev < 1e-4, "{first} -> {prev}");
    }
}

#[test]
fn column_slices_refuse_bad_columns() {
    use respect::{ColumnSlices, RtScheme};
    let tau = [0.0, 1.0, 30.0, 0.0, 1.0, 30.0];
    let b = [1.0; 6];
    let lin = RtScheme::Linear;
    assert!(ColumnSlices::new(&tau, &b, None, 2, 1, 0, lin).is_ok());
    assert_eq!(
        ColumnSlices::new(&tau, &b, None, 4, 1, 0, lin).err(),
        Some(Error::BadLength)
    );
    assert_eq!(
        ColumnSlices::new(&tau, &b, None, 0, 1, 0, lin).err(),
        Some(Error::BadLength)
    );
    assert_eq!(
        ColumnSlices::new(&tau, &b[1..], None, 2, 1, 0, lin).err(),
        Some(Error::BadLength)
    );
    assert_eq!(
        ColumnSlices::new(&tau, &b, Some(&[2]), 2, 1, 0, lin).err(),
        Some(Error::BadLength)
    );
    let mut bad = tau;
    bad[4] = f64::NAN;
    assert_eq!(
        ColumnSlices::new(&bad, &b, None, 2, 1, 0, lin).err(),
        Some(Error::NonFinite)
    );
    bad[4] = -1.0;
    assert!(ColumnSlices::new(&bad, &b, None, 2, 1, 0, lin).is_err());
}

#[test]
fn node_forms_reject_size_products_that_overflow() {
    // nslice · nnode · nwave and nphase · nslice · nnode are checked products:
    // an overflowing size is BadLength (it used to overflow: a panic in debug
    // builds, a wrapped length in release)
    let grid = respect::DiskGrid::new(4, 8).unwrap();
    let nodes = [0.2, 0.8];
    let inodes = [1.0; 8];
    let mut out = [7.0; 4];
    let huge = usize::MAX / 2 + 1;
    assert_eq!(
        respect::disk_flux_nodes(&grid, 2, &nodes, &inodes, huge, &[0.5], &mut out),
        Err(respect::Error::BadLength)
    );
    assert_eq!(out, [7.0; 4]);
    let phase = vec![0.5; 3];
    let mut w = [7.0; 12];
    assert_eq!(
        respect::disk_weights(&grid, 2, &nodes, &phase, &mut w),
        Ok(())
    );
    assert_eq!(
        respect::disk_weights(&grid, 2, &nodes, &phase, &mut w[..11]),
        Err(respect::Error::BadLength)
    );
}
