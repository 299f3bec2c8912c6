//! Disk integration on the case: 16 slices × 61 layers × 500
//! wavenumbers × 16 phases on the paper's 32 × 64 grid, exact mode vs the
//! fast (Gauss-node) mode with 8 and 10 nodes.
//!
//! Run: `cargo bench --bench disk`

use criterion::{criterion_group, criterion_main, Criterion};
use respect::{
    disk_flux_columns, disk_flux_columns_scratch_len, ColumnSlices, DiskMode, RtScheme, PAPER_GRID,
};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let (ns, nl, nw, np) = (16, 61, 500, 16);
    let mut tau = vec![0.0; ns * nl * nw];
    let mut b = vec![0.0; ns * nl * nw];
    for s in 0..ns {
        for l in 0..nl {
            for w in 0..nw {
                let k = (s * nl + l) * nw + w;
                tau[k] = if l == 0 {
                    0.0
                } else {
                    1e-6 * 10f64.powf(8.0 * l as f64 / (nl - 1) as f64) * (1.0 + (w % 7) as f64)
                };
                b[k] = 1e3 * (1.0 + 0.01 * l as f64) * (1.0 + 0.1 * s as f64);
            }
        }
    }
    let slices = ColumnSlices::new(&tau, &b, None, ns, nw, 0, RtScheme::Linear).unwrap();
    let phase: Vec<f64> = (0..np).map(|i| i as f64 / np as f64).collect();
    let mut g = c.benchmark_group("disk_16x61x500x16_on_32x64");
    g.sample_size(10);
    for (name, mode) in [
        ("exact", DiskMode::Exact),
        ("fast_8_nodes", DiskMode::Nodes(8)),
        ("fast_10_nodes", DiskMode::Nodes(10)),
    ] {
        let mut scratch = vec![0.0; disk_flux_columns_scratch_len(&PAPER_GRID, ns, nw, np, mode)];
        let mut out = vec![0.0; np * nw];
        g.bench_function(name, |bch| {
            bch.iter(|| {
                disk_flux_columns(
                    &PAPER_GRID,
                    &slices,
                    mode,
                    black_box(&phase),
                    &mut scratch,
                    &mut out,
                )
                .unwrap()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
