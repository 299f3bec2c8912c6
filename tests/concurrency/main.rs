//! Concurrency: 8 threads call every kernel of the C ABI at once, each on its
//! own inputs, and every result must be bit-identical to a serial run of the
//! same inputs (the kernels keep no global state; Monte Carlo draws depend on
//! the seed only).
//!
//! One `KERNELS` line per kernel: `(name, number of output doubles, body)`,
//! where the body gets a perturbation `e` in [0, 0.05) (every thread and
//! round has its own) and writes its outputs into one flat buffer.
#![cfg(feature = "ffi")]

use respect::ffi::respect_status::RESPECT_OK;
use respect::ffi::*;
use std::ptr::{null, null_mut};

type Body = fn(f64, &mut [f64]) -> respect_status;

const P5: [f64; 5] = [1e-4, 1e-3, 1e-2, 1e-1, 1.0];
const TAU: [f64; 8] = [0.0, 0.0, 1.0, 2.0, 2.0, 4.0, 3.0, 6.0];
const MU: [f64; 2] = [1.0, 0.5];
const W: [f64; 2] = [1.5, 1.6];
const IDEEP: [i32; 2] = [3, 3];
const COV1: [f64; 9] = [1e-4, 0.0, 0.0, 0.0, 1e-4, 0.0, 0.0, 0.0, 1e-4];
const PHI: [f64; 3] = [0.0, 1.0, 2.0];
const NODES: [f64; 3] = [0.2, 0.5, 0.9];

fn scaled<const N: usize>(v: [f64; N], e: f64) -> [f64; N] {
    v.map(|x| x * (1.0 + e))
}

fn xi15() -> [f64; 15] {
    core::array::from_fn(|i| 2.0 * core::f64::consts::PI * ((i + 1) as f64 / 16.0 - 0.5))
}

fn y15(e: f64) -> [f64; 15] {
    xi15().map(|x| 1.0 + (0.3 + e) * x.cos() - 0.1 * (2.0 * x).sin())
}

fn bb(e: f64) -> [f64; 8] {
    core::array::from_fn(|i| 5.0 + e * i as f64)
}

#[rustfmt::skip]
const KERNELS: &[(&str, usize, Body)] = &[
    ("tp_guillot", 5, |e, o| unsafe { respect_tp_guillot(P5.as_ptr(), 5, [-2.0, -1.0, 0.5, 0.3, 1200.0 * (1.0 + e), 100.0].as_ptr(), null(), o.as_mut_ptr()) }),
    ("tp_guillot_jacobian", 35, |e, o| { let (t, j) = o.split_at_mut(5); unsafe { respect_tp_guillot_jacobian(P5.as_ptr(), 5, [-2.0, -1.0, 0.5, 0.3, 1200.0, 100.0 + e].as_ptr(), null(), t.as_mut_ptr(), j.as_mut_ptr()) } }),
    ("tp_madhu", 5, |e, o| unsafe { respect_tp_madhu(P5.as_ptr(), 5, [-3.0, -4.0, 0.5, 1.0, 0.5, 1000.0 + e].as_ptr(), 1, o.as_mut_ptr()) }),
    ("tp_madhu_jacobian", 35, |e, o| { let (t, j) = o.split_at_mut(5); unsafe { respect_tp_madhu_jacobian(P5.as_ptr(), 5, [-3.0, -4.0, 0.5, 1.0 + e, 0.5, 1000.0].as_ptr(), 1, t.as_mut_ptr(), j.as_mut_ptr()) } }),
    ("tp_isothermal", 5, |e, o| unsafe { respect_tp_isothermal(P5.as_ptr(), 5, [1500.0 + e].as_ptr(), o.as_mut_ptr()) }),
    ("tp_isothermal_jacobian", 10, |e, o| { let (t, j) = o.split_at_mut(5); unsafe { respect_tp_isothermal_jacobian(scaled(P5, e).as_ptr(), 5, [1500.0].as_ptr(), t.as_mut_ptr(), j.as_mut_ptr()) } }),
    ("disk_weights", 24, |e, o| unsafe { respect_disk_weights(8, 16, 4, NODES.as_ptr(), 3, [0.3 + e, 0.6].as_ptr(), 2, o.as_mut_ptr()) }),
    ("disk_flux_nodes", 4, |e, o| { let i: [f64; 24] = core::array::from_fn(|k| 1.0 + e * k as f64); unsafe { respect_disk_flux_nodes(8, 16, 4, NODES.as_ptr(), 3, i.as_ptr(), 2, [0.3, 0.6 + e].as_ptr(), 2, o.as_mut_ptr()) } }),
    ("optical_depth", 10, |e, o| { let (t, i) = o.split_at_mut(8); let mut id = [0i32; 2]; let s = unsafe { respect_optical_depth(scaled([1.0, 2.0, 1.0, 2.0, 1.0, 2.0, 1.0, 2.0], e).as_ptr(), [3.0, 2.0, 1.0, 0.0].as_ptr(), 4, 2, 0, 2.0, t.as_mut_ptr(), id.as_mut_ptr()) }; i[0] = id[0] as f64; i[1] = id[1] as f64; s }),
    ("optical_depth_pressure", 10, |e, o| { let (t, i) = o.split_at_mut(8); let mut id = [0i32; 2]; let s = unsafe { respect_optical_depth_pressure(scaled([1.0, 2.0, 1.0, 2.0, 1.0, 2.0, 1.0, 2.0], e).as_ptr(), [0.01, 0.1, 1.0, 10.0].as_ptr(), 4, 2, [980.0].as_ptr(), 1, 0, 1e4, t.as_mut_ptr(), id.as_mut_ptr()) }; i[0] = id[0] as f64; i[1] = id[1] as f64; s }),
    ("intensity", 4, |e, o| unsafe { respect_intensity(scaled(TAU, e).as_ptr(), bb(e).as_ptr(), 4, 2, IDEEP.as_ptr(), 0, MU.as_ptr(), 2, 1, o.as_mut_ptr()) }),
    ("flux", 2, |e, o| unsafe { respect_flux(scaled(TAU, e).as_ptr(), bb(e).as_ptr(), 4, 2, IDEEP.as_ptr(), 0, MU.as_ptr(), W.as_ptr(), 2, 0, o.as_mut_ptr()) }),
    ("flux_gauss", 2, |e, o| unsafe { respect_flux_gauss(scaled(TAU, e).as_ptr(), bb(e).as_ptr(), 4, 2, null(), 0, 8, 1, o.as_mut_ptr()) }),
    ("flux_e3", 2, |e, o| unsafe { respect_flux_e3(scaled(TAU, e).as_ptr(), bb(e).as_ptr(), 4, 2, null(), 0, o.as_mut_ptr()) }),
    ("gauss_legendre_mu", 16, |e, o| { let n = 4 + (e * 80.0) as usize % 5; let (m, w) = o.split_at_mut(8); unsafe { respect_gauss_legendre_mu(n, m.as_mut_ptr(), w.as_mut_ptr()) } }),
    ("pyratbay_angles", 10, |_, o| { let (m, w) = o.split_at_mut(5); unsafe { respect_pyratbay_angles(m.as_mut_ptr(), w.as_mut_ptr()) } }),
    ("cloud_deck", 19, |e, o| { let (t, r) = o.split_at_mut(8); let (b, r) = r.split_at_mut(8); t.copy_from_slice(&scaled(TAU, e)); b.copy_from_slice(&bb(e)); let (mut id, mut ic) = ([3i32, 3], [0i32]); let s = unsafe { respect_cloud_deck([0.01, 0.1, 1.0, 10.0].as_ptr(), 4, 2, 0.3 + e, t.as_mut_ptr(), b.as_mut_ptr(), id.as_mut_ptr(), ic.as_mut_ptr()) }; r[0] = (id[0] + 10 * id[1]) as f64; r[1] = ic[0] as f64; r[2] = 0.0; s }),
    ("intensity_jacobian", 16, |e, o| unsafe { respect_intensity_jacobian(scaled(TAU, e).as_ptr(), bb(e).as_ptr(), 4, 2, IDEEP.as_ptr(), 0, MU.as_ptr(), 2, 1, bb(e).as_ptr(), o.as_mut_ptr()) }),
    ("flux_jacobian", 8, |e, o| unsafe { respect_flux_jacobian(scaled(TAU, e).as_ptr(), bb(e).as_ptr(), 4, 2, null(), 0, MU.as_ptr(), W.as_ptr(), 2, 0, null(), o.as_mut_ptr()) }),
    ("phase_curve", 3, |e, o| unsafe { respect_phase_curve([1.0, 0.2 + e, -0.1, 0.05, 0.03].as_ptr(), 2, PHI.as_ptr(), 3, o.as_mut_ptr()) }),
    ("longitude_map", 3, |e, o| unsafe { respect_longitude_map([1.0, 0.2, -0.1 + e, 0.05, 0.03].as_ptr(), 2, PHI.as_ptr(), 3, o.as_mut_ptr()) }),
    ("map_sigma", 3, |e, o| unsafe { respect_map_sigma(scaled(COV1, e).as_ptr(), 1, PHI.as_ptr(), 3, o.as_mut_ptr()) }),
    ("map_sigma_diag", 3, |e, o| unsafe { respect_map_sigma_diag([0.01, 0.02 + e, 0.01].as_ptr(), 1, PHI.as_ptr(), 3, o.as_mut_ptr()) }),
    ("map_difference", 9, |e, o| { let (d, r) = o.split_at_mut(3); let (s1, s2) = r.split_at_mut(3); unsafe { respect_map_difference([1.0, 0.1 + e, 0.0].as_ptr(), COV1.as_ptr(), 1, PHI.as_ptr(), 3, d.as_mut_ptr(), s1.as_mut_ptr(), s2.as_mut_ptr()) } }),
    ("fourier_fit", 31, |e, o| { let (c, r) = o.split_at_mut(5); let (v, x) = r.split_at_mut(25); unsafe { respect_fourier_fit(xi15().as_ptr(), y15(e).as_ptr(), [0.01; 15].as_ptr(), 15, 2, c.as_mut_ptr(), v.as_mut_ptr(), x.as_mut_ptr()) } }),
    ("select_order", 3, |e, o| { let mut best = 0usize; let (b, a) = o.split_at_mut(1); let s = unsafe { respect_select_order(xi15().as_ptr(), y15(e).as_ptr(), [0.01; 15].as_ptr(), 15, 3, 0, &mut best, b.as_mut_ptr(), a[..1].as_mut_ptr()) }; a[1] = best as f64; s }),
    ("stevenson2014_to_fourier", 12, |e, o| { let (c, v) = o.split_at_mut(3); unsafe { respect_stevenson2014_to_fourier([4e-4, 2e-4, e].as_ptr(), [1e-5, 1e-5, 3.0].as_ptr(), 0.813475, c.as_mut_ptr(), v.as_mut_ptr()) } }),
    ("stevenson2017_to_fourier", 30, |e, o| { let (c, v) = o.split_at_mut(5); unsafe { respect_stevenson2017_to_fourier([2.3e-3, 1.9e-3, -0.02 + e, 2.0e-4, 0.01].as_ptr(), [4e-5, 5e-5, 0.002, 3e-5, 0.004].as_ptr(), 0.813475, 0.0, c.as_mut_ptr(), v.as_mut_ptr()) } }),
    ("resolve_spectra", 8, |e, o| { let ph: [f64; 15] = core::array::from_fn(|i| (i + 1) as f64 / 16.0); let f: [f64; 30] = core::array::from_fn(|k| { let x = xi15()[k / 2]; (1.0 + 0.1 * (k % 2) as f64) * (4e-4 + (2.5e-4 + e * 1e-3) * x.cos()) }); let (r, re) = o.split_at_mut(4); unsafe { respect_resolve_spectra(ph.as_ptr(), 15, f.as_ptr(), [5e-5; 30].as_ptr(), 2, 2, [0.5, 0.0].as_ptr(), 2, r.as_mut_ptr(), re.as_mut_ptr()) } }),
    ("map_minimum", 2, |e, o| { let (a, b) = o.split_at_mut(1); unsafe { respect_map_minimum([1.0, 0.2, -0.1 + e, 0.05, 0.03].as_ptr(), 2, a.as_mut_ptr(), b.as_mut_ptr()) } }),
    ("montecarlo_map", 6, |e, o| { let mut scratch = [0.0; 400]; let (m, r) = o.split_at_mut(2); let (s, p) = r.split_at_mut(2); unsafe { respect_montecarlo_map([1.0, 0.1 + e, 0.0].as_ptr(), COV1.as_ptr(), 1, 1, PHI.as_ptr(), 2, 200, (e * 1e6) as u64, [50.0].as_ptr(), 1, scratch.as_mut_ptr(), 400, m.as_mut_ptr(), s.as_mut_ptr(), p.as_mut_ptr()) } }),
    ("nonnegative_fraction", 1, |e, o| unsafe { respect_nonnegative_fraction([0.01, 0.01 + e, 0.0].as_ptr(), COV1.as_ptr(), 1, 1, 300, (e * 1e6) as u64, o.as_mut_ptr()) }),
    ("montecarlo_map_stevenson2017", 6, |e, o| { let mut scratch = [0.0; 400]; let (m, r) = o.split_at_mut(2); let (s, p) = r.split_at_mut(2); unsafe { respect_montecarlo_map_stevenson2017([2.3e-3, 1.9e-3, -0.02, 2.0e-4, 0.01 + e].as_ptr(), [4e-5, 5e-5, 0.002, 3e-5, 0.004].as_ptr(), 1, 0.813475, 0.0, PHI.as_ptr(), 2, 200, 3, [50.0].as_ptr(), 1, scratch.as_mut_ptr(), 400, m.as_mut_ptr(), s.as_mut_ptr(), p.as_mut_ptr()) } }),
    ("montecarlo_map_stevenson2014", 6, |e, o| { let (m, r) = o.split_at_mut(2); let (s, _) = r.split_at_mut(2); unsafe { respect_montecarlo_map_stevenson2014([4e-4, 2e-4 + e * 1e-3, 0.0].as_ptr(), [1e-5, 1e-5, 3.0].as_ptr(), 1, 0.813475, PHI.as_ptr(), 2, 200, 5, null(), 0, null_mut(), 0, m.as_mut_ptr(), s.as_mut_ptr(), null_mut()) } }),
    ("planck_wn_2d", 6, |e, o| unsafe { respect_planck_wn_2d([1000.0, 2000.0 + e].as_ptr(), 2, [1000.0, 1500.0, 2000.0 + e].as_ptr(), 3, o.as_mut_ptr()) }),
    ("expn_array", 3, |e, o| unsafe { respect_expn_array(1 + (e * 100.0) as i32 % 3, [0.5 + e, 1.0, 2.0].as_ptr(), 3, o.as_mut_ptr()) }),
    ("planck_wn_dt_2d", 6, |e, o| unsafe { respect_planck_wn_dt_2d([1000.0, 2000.0 + e].as_ptr(), 2, [1000.0, 1500.0, 2000.0 + e].as_ptr(), 3, o.as_mut_ptr()) }),
    ("planck_wl_2d", 6, |e, o| unsafe { respect_planck_wl_2d([1.0, 10.0 + e].as_ptr(), 2, [1000.0, 1500.0 + e, 2000.0].as_ptr(), 3, o.as_mut_ptr()) }),
    ("planck_wn_dt", 1, |e, o| { o[0] = respect_planck_wn_dt(1000.0 + e, 1500.0); RESPECT_OK }),
    ("planck_wl", 1, |e, o| { o[0] = respect_planck_wl(2.0 + e, 1500.0); RESPECT_OK }),
    ("disk_flux_scratch_len", 1, |e, o| { o[0] = respect_disk_flux_scratch_len(8, 16, 4, 2 + (e * 100.0) as usize, 2, 0) as f64; RESPECT_OK }),
    ("disk_flux", 4, |e, o| { let t: Vec<f64> = (0..4).flat_map(|_| scaled(TAU, e)).collect(); let b: Vec<f64> = (0..32).map(|i| 5.0 + e * i as f64).collect(); let n = respect_disk_flux_scratch_len(8, 16, 4, 2, 2, 3); let mut scratch = vec![0.0; n]; unsafe { respect_disk_flux(8, 16, 4, t.as_ptr(), b.as_ptr(), 4, 2, null(), 0, 1, 3, [0.3 + e, 0.6].as_ptr(), 2, scratch.as_mut_ptr(), n, o.as_mut_ptr()) } }),
    ("planck_wn", 1, |e, o| { o[0] = respect_planck_wn(1000.0 + e, 1500.0); RESPECT_OK }),
    ("expn", 1, |e, o| { o[0] = respect_expn(2, 0.5 + e); RESPECT_OK }),
];

const THREADS: usize = 8;
const ROUNDS: usize = 6;

fn perturbation(thread: usize, round: usize) -> f64 {
    0.05 * ((thread * ROUNDS + round) as f64) / ((THREADS * ROUNDS) as f64)
}

fn run(k: usize, e: f64) -> Vec<u64> {
    let (name, n, body) = KERNELS[k];
    let mut out = vec![0.0; n];
    let st = body(e, &mut out);
    assert_eq!(st, RESPECT_OK, "{name} (e = {e}) failed");
    out.iter().map(|v| v.to_bits()).collect()
}

#[test]
fn every_header_kernel_is_in_the_table() {
    let header = include_str!("../../include/respect.h");
    let mut missing = Vec::new();
    for line in header.lines() {
        let Some(pos) = line.find(" respect_") else {
            continue;
        };
        let rest = &line[pos + " respect_".len()..];
        let Some(end) = rest.find('(') else { continue };
        let name = &rest[..end];
        if matches!(name, "status_message" | "version") {
            continue;
        }
        if !KERNELS.iter().any(|k| k.0 == name) {
            missing.push(name.to_string());
        }
    }
    assert!(
        missing.is_empty(),
        "kernels missing from tests/concurrency: {missing:?}"
    );
}

/// The functions declared in include/respect.h (without the `respect_`
/// prefix): the declaration lines `<type> [*]respect_<name>(...);`.
fn header_functions() -> Vec<&'static str> {
    let header = include_str!("../../include/respect.h");
    header
        .lines()
        .filter(|l| !l.starts_with("//") && !l.starts_with('#') && l.trim_end().ends_with(");"))
        .filter_map(|l| {
            let decl = &l[..l.find('(')?];
            let name = decl.rsplit([' ', '*']).next()?;
            name.strip_prefix("respect_")
        })
        .collect()
}

/// ffi-tests/c/test_threads.c (8 pthreads) has one `X(name, ...)` line per
/// header function, status_message and version included.
#[test]
fn every_header_function_is_in_the_c_table() {
    let c = include_str!("../../ffi-tests/c/test_threads.c");
    let rows: Vec<&str> = c
        .lines()
        .filter_map(|l| l.trim_start().strip_prefix("X(")?.split(',').next())
        .collect();
    let header = header_functions();
    assert!(
        header.len() > 40,
        "header parse found {} functions",
        header.len()
    );
    let missing: Vec<_> = header.iter().filter(|n| !rows.contains(n)).collect();
    assert!(
        missing.is_empty(),
        "header functions missing from ffi-tests/c/test_threads.c: {missing:?}"
    );
    let unknown: Vec<_> = rows.iter().filter(|r| !header.contains(r)).collect();
    assert!(
        unknown.is_empty(),
        "test_threads.c rows not in the header: {unknown:?}"
    );
}

#[test]
fn eight_threads_bit_identical_to_serial() {
    let serial: Vec<Vec<Vec<u64>>> = (0..THREADS * ROUNDS)
        .map(|i| {
            (0..KERNELS.len())
                .map(|k| run(k, perturbation(i / ROUNDS, i % ROUNDS)))
                .collect()
        })
        .collect();
    let barrier = std::sync::Barrier::new(THREADS);
    let results: Vec<Vec<Vec<Vec<u64>>>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..THREADS)
            .map(|t| {
                let barrier = &barrier;
                s.spawn(move || {
                    barrier.wait();
                    // every thread runs the kernels in a different order
                    (0..ROUNDS)
                        .map(|r| {
                            let mut res = vec![Vec::new(); KERNELS.len()];
                            for j in 0..KERNELS.len() {
                                let n = KERNELS.len();
                                let k = (if t % 2 == 1 { n - 1 - j } else { j } + 3 * t + r) % n;
                                res[k] = run(k, perturbation(t, r));
                            }
                            res
                        })
                        .collect()
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for t in 0..THREADS {
        for r in 0..ROUNDS {
            for (k, kernel) in KERNELS.iter().enumerate() {
                assert_eq!(
                    results[t][r][k],
                    serial[t * ROUNDS + r][k],
                    "{}: thread {t} round {r} differs from the serial run",
                    kernel.0
                );
            }
        }
    }
}
