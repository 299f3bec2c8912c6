//! Planck 2-D on the paper grid: 61 layers x 17,000 wavenumbers log-spaced
//! over 1–5.5 micron (R ≈ 10,000), temperatures 500–2500 K; with a plain fill
//! of the same buffer as the memory-bound reference.
//! `cargo bench --bench planck -- --warm-up-time 1 --measurement-time 3`
use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};

/// The paper grid (also built by benches/peers/planck_peers.py).
pub fn grid() -> (Vec<f64>, Vec<f64>) {
    let nwave = 17_000;
    let (wn_lo, wn_hi): (f64, f64) = (1e4 / 5.5, 1e4 / 1.0);
    let wn = (0..nwave)
        .map(|i| wn_lo * (wn_hi / wn_lo).powf(i as f64 / (nwave - 1) as f64))
        .collect();
    let temp = (0..61).map(|i| 500.0 + 2000.0 * i as f64 / 60.0).collect();
    (wn, temp)
}

fn bench(c: &mut Criterion) {
    let (wn, temp) = grid();
    let mut out = vec![0.0; wn.len() * temp.len()];
    let mut g = c.benchmark_group("planck_paper_grid");
    g.throughput(Throughput::Elements(out.len() as u64));
    g.sample_size(10);
    g.bench_function("planck_wn_2d", |b| {
        b.iter(|| respect::planck_wn_2d(black_box(&wn), black_box(&temp), &mut out))
    });
    g.bench_function("planck_wn_dt_2d", |b| {
        b.iter(|| respect::planck_wn_dt_2d(black_box(&wn), black_box(&temp), &mut out))
    });
    g.bench_function("fill", |b| {
        b.iter(|| black_box(&mut out).fill(black_box(1.0)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
