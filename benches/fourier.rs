//! Speed of the ReSpect pipeline and of the map Monte Carlo on the WASP-43b
//! inputs (17 wavelengths × 15 phases → 16 phases; 10,000 draws × 17
//! wavelengths × 16 longitudes). Targets: ≤ 20 µs and ≤ 20 ms single core.
//! Peers: benches/peers/fourier_peers.py (numpy) on the same inputs.
use criterion::{criterion_group, criterion_main, Criterion};
use rand_xoshiro::rand_core::SeedableRng;
use std::hint::black_box;

/// (phases, flux [15][17], err) from the compendium file, or a WASP-43b-like
/// synthetic set when the data folder is absent.
fn inputs() -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/data/wasp43b/stevenson2017_disk_spectra.csv");
    if let Ok(text) = std::fs::read_to_string(&path) {
        let rows: Vec<Vec<f64>> = text
            .lines()
            .filter(|l| !l.starts_with('#') && !l.starts_with("orbital"))
            .map(|l| l.split(',').map(|v| v.trim().parse().unwrap()).collect())
            .collect();
        let mut ph: Vec<f64> = rows.iter().map(|r| r[0]).collect();
        ph.dedup();
        return (
            ph,
            rows.iter().map(|r| r[2]).collect(),
            rows.iter().map(|r| r[3]).collect(),
        );
    }
    eprintln!("NOTICE: WASP-43b data absent; synthetic inputs");
    let ph: Vec<f64> = (1..16).map(|i| i as f64 / 16.0).collect();
    let mut f = Vec::new();
    for &p in &ph {
        let xi = respect::phase_angle(p);
        for j in 0..17 {
            f.push((1.0 + 0.05 * j as f64) * (4e-4 + 2.5e-4 * xi.cos() + 6e-5 * (2.0 * xi).cos()));
        }
    }
    (ph, f, vec![5e-5; 15 * 17])
}

fn bench(c: &mut Criterion) {
    let (ph, f, e) = inputs();
    let nw = 17;
    let out_phase: Vec<f64> = (0..16).map(|i| i as f64 / 16.0).collect();
    let (mut r, mut re) = (vec![0.0; 16 * nw], vec![0.0; 16 * nw]);
    c.bench_function(
        "resolve_spectra 17 wl x 15 phases -> 16 phases (order 2)",
        |b| {
            b.iter(|| {
                respect::resolve_spectra(
                    black_box(&ph),
                    black_box(&f),
                    &e,
                    nw,
                    2,
                    &out_phase,
                    &mut r,
                    &mut re,
                )
                .unwrap()
            })
        },
    );
    // coefficient means and covariances of the 17 fits
    let xi: Vec<f64> = ph.iter().map(|&p| respect::phase_angle(p)).collect();
    let (mut mean, mut cov) = (Vec::new(), Vec::new());
    for j in 0..nw {
        let y: Vec<f64> = (0..15).map(|i| f[i * nw + j]).collect();
        let s: Vec<f64> = (0..15).map(|i| e[i * nw + j]).collect();
        let fit = respect::fourier_fit(&xi, &y, &s, 2).unwrap();
        mean.extend_from_slice(fit.coef());
        cov.extend_from_slice(fit.cov());
    }
    let phi: Vec<f64> = out_phase
        .iter()
        .map(|&p| respect::sub_observer_longitude(p))
        .collect();
    let (mut m, mut sd) = (vec![0.0; 16 * nw], vec![0.0; 16 * nw]);
    let mut g = c.benchmark_group("montecarlo");
    g.sample_size(10);
    g.bench_function(
        "montecarlo_map 10,000 draws x 17 wl x 16 lon (mean, std)",
        |b| {
            let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(1);
            b.iter(|| {
                let mut s = respect::GaussianCoefficients::new(&mean, &cov, 2).unwrap();
                respect::montecarlo_map(
                    &mut s,
                    &mut rng,
                    &phi,
                    10_000,
                    &[],
                    &mut [],
                    &mut m,
                    &mut sd,
                    &mut [],
                )
                .unwrap()
            })
        },
    );
    let q = [15.87, 50.0, 84.13];
    let mut pct = vec![0.0; 3 * 16 * nw];
    let mut scratch = vec![0.0; respect::montecarlo_scratch_len(10_000, 16, 3)];
    g.bench_function(
        "montecarlo_map 10,000 draws x 17 wl x 16 lon (+3 percentiles)",
        |b| {
            let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(1);
            b.iter(|| {
                let mut s = respect::GaussianCoefficients::new(&mean, &cov, 2).unwrap();
                respect::montecarlo_map(
                    &mut s,
                    &mut rng,
                    &phi,
                    10_000,
                    &q,
                    &mut scratch,
                    &mut m,
                    &mut sd,
                    &mut pct,
                )
                .unwrap()
            })
        },
    );
    g.bench_function("nonnegative_fraction 10,000 draws x 17 wl", |b| {
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(1);
        let mut fr = vec![0.0; nw];
        b.iter(|| {
            let mut s = respect::GaussianCoefficients::new(&mean, &cov, 2).unwrap();
            respect::nonnegative_fraction(&mut s, &mut rng, 10_000, &mut fr).unwrap()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
