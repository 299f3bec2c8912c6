//! Emission kernels on the paper's grid: 61 layers × 17,000 wavenumbers, τ
//! from log-uniform random opacities with the τ_max = 20 cut (as a realistic
//! column), 5 angles (Pyrat Bay's default set).
//! Run: cargo bench --bench emission -- --warm-up-time 1 --measurement-time 3
//! Peers (Pyrat Bay, same inputs): benches/peers/emission_peers.py.
use criterion::{criterion_group, criterion_main, Criterion};
use respect::{flux, flux_e3, intensity, optical_depth, pyratbay_angles, Angles, Column, RtScheme};
use std::hint::black_box;

const NL: usize = 61;
const NW: usize = 17_000;

/// The benchmark column (same recipe as emission_peers.py).
pub fn column() -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut s: u64 = 12345;
    let mut next = || {
        s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    let alt: Vec<f64> = (0..NL)
        .map(|k| 1e8 * (1.0 - k as f64 / (NL - 1) as f64))
        .collect();
    let ext: Vec<f64> = (0..NL * NW)
        .map(|i| 10f64.powf(-4.0 * next() + 6.0 * (i / NW) as f64 / NL as f64 - 8.0))
        .collect();
    let wn: Vec<f64> = (0..NW)
        .map(|w| 1818.0 + w as f64 * (10000.0 - 1818.0) / NW as f64)
        .collect();
    let temp: Vec<f64> = (0..NL)
        .map(|k| 900.0 + 800.0 * (k as f64 / NL as f64).powi(2))
        .collect();
    let mut bb = vec![0.0; NL * NW];
    respect::planck_wn_2d(&wn, &temp, &mut bb).unwrap();
    (ext, alt, bb)
}

fn bench(c: &mut Criterion) {
    let (ext, alt, bb) = column();
    let mut tau = vec![0.0; NL * NW];
    let mut ideep = vec![0i32; NW];
    optical_depth(&ext, &alt, NW, 0, 20.0, &mut tau, &mut ideep).unwrap();
    let used: usize = ideep.iter().map(|&d| d as usize).sum();
    eprintln!(
        "emission bench: {NL} layers x {NW} wn, mean ideep {:.1}, {} used layer-intervals per mu",
        used as f64 / NW as f64,
        used
    );
    let (mu, w) = pyratbay_angles();
    let col = Column {
        tau: &tau,
        bbody: &bb,
        nwave: NW,
        ideep: Some(&ideep),
        itop: 0,
    };
    let mut out = vec![0.0; mu.len() * NW];
    let mut g = c.benchmark_group("emission");
    g.sample_size(10);
    let (mut t2, mut d2) = (tau.clone(), ideep.clone());
    g.bench_function("optical_depth", |b| {
        b.iter(|| optical_depth(black_box(&ext), &alt, NW, 0, 20.0, &mut t2, &mut d2))
    });
    g.bench_function("intensity_trapezoid_5mu", |b| {
        b.iter(|| intensity(black_box(&col), &mu, RtScheme::Trapezoid, &mut out))
    });
    g.bench_function("intensity_linear_5mu", |b| {
        b.iter(|| intensity(black_box(&col), &mu, RtScheme::Linear, &mut out))
    });
    let mut f = vec![0.0; NW];
    g.bench_function("flux_linear_pyratbay_angles", |b| {
        b.iter(|| {
            flux(
                black_box(&col),
                Angles::Custom {
                    mu: &mu,
                    weights: &w,
                },
                RtScheme::Linear,
                &mut f,
            )
        })
    });
    g.bench_function("flux_e3", |b| b.iter(|| flux_e3(black_box(&col), &mut f)));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
