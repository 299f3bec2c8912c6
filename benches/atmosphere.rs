//! Temperature profiles on the paper's 61-layer grid (1e-8..100 bar):
//! Guillot (g = 1 and a gravity profile), Madhu raw and smoothed, and the
//! analytic Jacobians. Pyrat Bay on the same inputs: benches/peers/tp_peers.py.
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn grid(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| 10f64.powf(-8.0 + 10.0 * i as f64 / (n - 1) as f64))
        .collect()
}

const GUILLOT: [f64; 6] = [-4.8, -0.6, 0.0, 0.3, 1200.0, 100.0];
const MADHU: [f64; 6] = [-3.5, -4.0, 0.5, 1.0, 0.5, 1100.0];

fn bench(c: &mut Criterion) {
    let p = grid(61);
    let g = vec![2200.0; 61];
    let mut t = vec![0.0; 61];
    let mut j = vec![0.0; 6 * 61];
    let mut grp = c.benchmark_group("tp_61_layers");
    grp.bench_function("guillot", |b| {
        b.iter(|| respect::tp_guillot(black_box(&p), black_box(&GUILLOT), None, &mut t).unwrap())
    });
    let mut alpha0 = GUILLOT;
    alpha0[3] = 0.0;
    grp.bench_function("guillot_alpha0", |b| {
        b.iter(|| respect::tp_guillot(black_box(&p), black_box(&alpha0), None, &mut t).unwrap())
    });
    grp.bench_function("guillot_gravity", |b| {
        b.iter(|| {
            respect::tp_guillot(black_box(&p), black_box(&GUILLOT), Some(&g), &mut t).unwrap()
        })
    });
    grp.bench_function("guillot_jacobian", |b| {
        b.iter(|| {
            respect::tp_guillot_jacobian(
                black_box(&p),
                black_box(&GUILLOT),
                None,
                Some(&mut t),
                &mut j,
            )
            .unwrap()
        })
    });
    for (name, smooth) in [("madhu_raw", false), ("madhu_smooth", true)] {
        grp.bench_function(name, |b| {
            b.iter(|| respect::tp_madhu(black_box(&p), black_box(&MADHU), smooth, &mut t).unwrap())
        });
        grp.bench_function(format!("{name}_jacobian"), |b| {
            b.iter(|| {
                respect::tp_madhu_jacobian(
                    black_box(&p),
                    black_box(&MADHU),
                    smooth,
                    Some(&mut t),
                    &mut j,
                )
                .unwrap()
            })
        });
    }
    grp.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
