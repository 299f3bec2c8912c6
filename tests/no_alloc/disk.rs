//! No-allocation checks for `disk/`.

use respect::{
    disk_flux_exact, disk_flux_exact_scratch_len, disk_flux_nodes, disk_weights, SliceIntensity,
    PAPER_GRID,
};

struct Flat;
impl SliceIntensity for Flat {
    fn nslice(&self) -> usize {
        16
    }
    fn nwave(&self) -> usize {
        3
    }
    fn intensity(&self, _: usize, mu: &[f64], out: &mut [f64]) -> respect::Result<()> {
        for (o, m) in out.chunks_exact_mut(3).zip(mu) {
            o.fill(*m);
        }
        Ok(())
    }
}

#[test]
fn disk_integration_allocates_nothing() {
    let phase = [0.0, 0.25, 0.5, 0.75];
    let mut scratch = vec![0.0; disk_flux_exact_scratch_len(&PAPER_GRID, 16, 3, 4)];
    let mut out = vec![0.0; 12];
    assert_no_alloc!(
        "disk_flux_exact",
        disk_flux_exact(&PAPER_GRID, &Flat, &phase, &mut scratch, &mut out)
    );
    let nodes = [0.1, 0.4, 0.7, 0.95];
    let inodes = vec![1.0; 16 * 4 * 3];
    let mut w = vec![0.0; 4 * 16 * 4];
    assert_no_alloc!(
        "disk_weights",
        disk_weights(&PAPER_GRID, 16, &nodes, &phase, &mut w)
    );
    assert_no_alloc!(
        "disk_flux_nodes",
        disk_flux_nodes(&PAPER_GRID, 16, &nodes, &inodes, 3, &phase, &mut out)
    );
}

#[test]
fn column_disk_integration_allocates_nothing() {
    use respect::{
        disk_flux_columns, disk_flux_columns_scratch_len, ColumnSlices, DiskMode, RtScheme,
    };
    let tau: Vec<f64> = (0..16)
        .flat_map(|_| (0..10).flat_map(|l| [l as f64, 2.0 * l as f64]))
        .collect();
    let b = vec![1.0; tau.len()];
    let phase = [0.1, 0.6];
    for mode in [DiskMode::Exact, DiskMode::Nodes(8)] {
        let mut scratch = vec![0.0; disk_flux_columns_scratch_len(&PAPER_GRID, 16, 2, 2, mode)];
        let mut out = vec![0.0; 4];
        assert_no_alloc!("disk_flux_columns", {
            let s = ColumnSlices::new(&tau, &b, None, 16, 2, 0, RtScheme::Linear).unwrap();
            disk_flux_columns(&PAPER_GRID, &s, mode, &phase, &mut scratch, &mut out)
        });
    }
}
