//! Every dispatched kernel at every SIMD level this CPU supports, on the
//! paper's grid (61 layers × 17,000 wavenumbers; benches/emission.rs's column):
//! intensity (TRAPEZOID, LINEAR; 5 angles), optical depth, Planck 2-D next to
//! a plain fill of the same buffer (the memory-bound limit), E1/E2/E3 arrays,
//! the full column (Planck + optical depth + intensity + flux) and its scaling
//! in nwave and nlayers, and node-mode disk integration vs grid size.
//! Run: cargo bench --bench simd -- --warm-up-time 1 --measurement-time 3
//! Levels are forced with respect::simd::with_level.
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use respect::simd::{available, with_level};
use respect::{
    expn_array, flux, intensity, optical_depth, planck_wn_2d, pyratbay_angles, Angles, Column,
    RtScheme,
};
use std::hint::black_box;

const NL: usize = 61;
const NW: usize = 17_000;

/// Deterministic uniform [0, 1) (splitmix64), as benches/emission.rs.
fn uniform(n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed;
    (0..n)
        .map(|_| {
            s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = s;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        })
        .collect()
}

/// (extinction, altitude, wavenumber, temperature) of an nl × nw column.
pub fn inputs(nl: usize, nw: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
    let u = uniform(nl * nw, 12345);
    let alt = (0..nl)
        .map(|k| 1e8 * (1.0 - k as f64 / (nl - 1) as f64))
        .collect();
    let ext = (0..nl * nw)
        .map(|i| 10f64.powf(-4.0 * u[i] + 6.0 * (i / nw) as f64 / nl as f64 - 8.0))
        .collect();
    let wn = (0..nw)
        .map(|w| 1818.0 + w as f64 * (10000.0 - 1818.0) / nw as f64)
        .collect();
    let temp = (0..nl)
        .map(|k| 900.0 + 800.0 * (k as f64 / nl as f64).powi(2))
        .collect();
    (ext, alt, wn, temp)
}

/// Scratch of the full column.
pub struct ColumnBuffers {
    bb: Vec<f64>,
    tau: Vec<f64>,
    ideep: Vec<i32>,
    flux: Vec<f64>,
}

impl ColumnBuffers {
    /// Buffers for an nl × nw column.
    pub fn new(nl: usize, nw: usize) -> Self {
        ColumnBuffers {
            bb: vec![0.0; nl * nw],
            tau: vec![0.0; nl * nw],
            ideep: vec![0; nw],
            flux: vec![0.0; nw],
        }
    }
}

/// Planck + optical depth + TRAPEZOID flux at Pyrat Bay's 5 angles.
pub fn full_column(ext: &[f64], alt: &[f64], wn: &[f64], temp: &[f64], s: &mut ColumnBuffers) {
    let nw = wn.len();
    planck_wn_2d(wn, temp, &mut s.bb).unwrap();
    optical_depth(ext, alt, nw, 0, 20.0, &mut s.tau, &mut s.ideep).unwrap();
    let (mu, w) = pyratbay_angles();
    let col = Column {
        tau: &s.tau,
        bbody: &s.bb,
        nwave: nw,
        ideep: Some(&s.ideep),
        itop: 0,
    };
    let angles = Angles::Custom {
        mu: &mu,
        weights: &w,
    };
    flux(&col, angles, RtScheme::Trapezoid, &mut s.flux).unwrap();
}

fn bench(c: &mut Criterion) {
    let (ext, alt, wn, temp) = inputs(NL, NW);
    let mut s = ColumnBuffers::new(NL, NW);
    full_column(&ext, &alt, &wn, &temp, &mut s);
    let used: usize = s.ideep.iter().map(|&d| d as usize).sum();
    eprintln!(
        "simd bench: levels {:?}; {NL} x {NW}, {used} used layer-intervals per mu",
        available()
    );
    let (mu, _) = pyratbay_angles();
    let mut out = vec![0.0; mu.len() * NW];
    let mut bb = vec![0.0; NL * NW];
    let mut tau = vec![0.0; NL * NW];
    let mut ideep = vec![0i32; NW];
    let e_x: Vec<f64> = uniform(NW, 7)
        .iter()
        .map(|u| 10f64.powf(6.0 * u - 4.0))
        .collect();
    let mut e_out = vec![0.0; NW];
    let mut g = c.benchmark_group("simd");
    g.sample_size(10);
    g.bench_function("fill_planck_buffer", |b| {
        b.iter(|| black_box(&mut bb).fill(black_box(1.0)))
    });
    for &level in available() {
        let name = level.name();
        with_level(level, || {
            g.bench_function(BenchmarkId::new("planck_wn_2d", name), |b| {
                b.iter(|| planck_wn_2d(black_box(&wn), &temp, &mut bb).unwrap())
            });
            g.bench_function(BenchmarkId::new("optical_depth", name), |b| {
                b.iter(|| optical_depth(black_box(&ext), &alt, NW, 0, 20.0, &mut tau, &mut ideep))
            });
            let col = Column {
                tau: &s.tau,
                bbody: &s.bb,
                nwave: NW,
                ideep: Some(&s.ideep),
                itop: 0,
            };
            for (sname, scheme) in [
                ("trapezoid", RtScheme::Trapezoid),
                ("linear", RtScheme::Linear),
            ] {
                g.bench_function(
                    BenchmarkId::new(format!("intensity_{sname}_5mu"), name),
                    |b| b.iter(|| intensity(black_box(&col), &mu, scheme, &mut out)),
                );
            }
            for n in [1, 2, 3] {
                g.bench_function(
                    BenchmarkId::new(format!("expn_array_e{n}_17000"), name),
                    |b| b.iter(|| expn_array(n, black_box(&e_x), &mut e_out)),
                );
            }
        });
    }
    g.finish();
    let mut g = c.benchmark_group("column");
    g.sample_size(10);
    for &level in available() {
        with_level(level, || {
            g.bench_function(BenchmarkId::new("full_61x17000", level.name()), |b| {
                b.iter(|| full_column(black_box(&ext), &alt, &wn, &temp, &mut s))
            });
        });
    }
    g.finish();
    // scaling (best level): nwave 1e3..1e5 at 61 layers, nlayers 20..200 at 17,000
    let mut g = c.benchmark_group("column_scaling");
    g.sample_size(10);
    for nw in [1_000, 3_000, 10_000, 30_000, 100_000] {
        let (ext, alt, wn, temp) = inputs(NL, nw);
        let mut s = ColumnBuffers::new(NL, nw);
        g.bench_function(BenchmarkId::new("nwave", nw), |b| {
            b.iter(|| full_column(black_box(&ext), &alt, &wn, &temp, &mut s))
        });
    }
    for nl in [20, 50, 100, 200] {
        let (ext, alt, wn, temp) = inputs(nl, NW);
        let mut s = ColumnBuffers::new(nl, NW);
        g.bench_function(BenchmarkId::new("nlayers", nl), |b| {
            b.iter(|| full_column(black_box(&ext), &alt, &wn, &temp, &mut s))
        });
    }
    g.finish();
    // disk integration (node mode) vs grid size: 8 slices, 3 nodes, 1000 wn, 10 phases
    let mut g = c.benchmark_group("disk_nodes_scaling");
    g.sample_size(10);
    let (nslice, nodes, nwave) = (8, [0.2, 0.5, 0.9], 1000);
    let inodes: Vec<f64> = uniform(nslice * nodes.len() * nwave, 11);
    let phase: Vec<f64> = (0..10).map(|i| i as f64 / 10.0).collect();
    let mut f = vec![0.0; phase.len() * nwave];
    for (nlat, nlon) in [(8, 16), (16, 32), (32, 64), (64, 128), (128, 256)] {
        let grid = respect::DiskGrid { nlat, nlon };
        g.bench_function(BenchmarkId::new("cells", nlat * nlon), |b| {
            b.iter(|| {
                respect::disk_flux_nodes(
                    &grid,
                    nslice,
                    &nodes,
                    black_box(&inodes),
                    nwave,
                    &phase,
                    &mut f,
                )
                .unwrap()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
