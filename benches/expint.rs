//! E_n benches: scalar E1, E2, E3 and the array form on 4096 points
//! log-uniform in [1e-4, 1e2] (the optical depths of the Guillot profile),
//! plus a plain fill of the same buffer as the memory-bound reference.
//! `cargo bench --bench expint -- --warm-up-time 1 --measurement-time 3`
use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};

fn inputs() -> Vec<f64> {
    // deterministic log-uniform draws (xorshift64*, fixed seed)
    let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
    (0..4096)
        .map(|_| {
            s ^= s >> 12;
            s ^= s << 25;
            s ^= s >> 27;
            let u = (s.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64;
            10f64.powf(-4.0 + 6.0 * u)
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let xs = inputs();
    let mut out = vec![0.0; xs.len()];
    let mut g = c.benchmark_group("expn");
    g.throughput(Throughput::Elements(xs.len() as u64));
    for n in [1, 2, 3] {
        g.bench_with_input(BenchmarkId::new("scalar", n), &n, |b, &n| {
            b.iter(|| {
                let mut acc = 0.0;
                for &x in &xs {
                    acc += respect::expn(n, black_box(x));
                }
                acc
            })
        });
    }
    g.bench_function("array/2", |b| {
        b.iter(|| respect::expn_array(2, black_box(&xs), &mut out))
    });
    g.bench_function("fill", |b| {
        b.iter(|| black_box(&mut out).fill(black_box(1.0)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
