//! Every SIMD level this CPU supports (respect::simd::available) against the
//! portable path, kernel by kernel: the dispatched bodies use the same
//! arithmetic at every level (no explicit FMA; Rust does not contract), so the
//! results must be bit-identical. Inputs: odd sizes (not multiples of the
//! vector width or of the 64-wide blocks), itop > 0, per-wavenumber ideep,
//! thin and thick layers (both LINEAR branches), seeded.
#[path = "../common/mod.rs"]
mod common;
use common::ulp_err;
use respect::simd::{available, with_level, SimdLevel};
use respect::{flux, intensity, optical_depth, optical_depth_pressure, Angles, Column, RtScheme};

/// Deterministic uniform [0, 1) (splitmix64).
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

/// Runs `f` at every available level and asserts the outputs equal the
/// portable ones bit for bit.
fn same_at_every_level<T: PartialEq + std::fmt::Debug>(name: &str, f: impl Fn() -> Vec<T>) {
    let want = with_level(SimdLevel::Portable, &f);
    for &level in available() {
        let got = with_level(level, &f);
        assert_eq!(got.len(), want.len());
        let bad = got.iter().zip(&want).position(|(g, w)| g != w);
        assert!(
            bad.is_none(),
            "{name} at {level:?}: element {:?} differs: {:?}",
            bad,
            bad.map(|i| (&got[i], &want[i]))
        );
    }
    eprintln!("{name}: bit-identical at {:?}", available());
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

const NL: usize = 23;
const NW: usize = 203;

/// A column: extinction spanning thin and thick layers, altitudes.
fn column() -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let u = uniform(NL * NW, 99);
    let ext = (0..NL * NW)
        .map(|i| 10f64.powf(-5.0 * u[i] + 8.0 * (i / NW) as f64 / NL as f64 - 7.0))
        .collect();
    let alt = (0..NL)
        .map(|k| 1e7 * (1.0 - k as f64 / NL as f64))
        .collect();
    let b = uniform(NL * NW, 5).iter().map(|v| 1.0 + v).collect();
    (ext, alt, b)
}

#[test]
fn levels_are_detected_consistently() {
    let avail = available();
    assert_eq!(avail[0], SimdLevel::Portable);
    assert_eq!(*avail.last().unwrap(), respect::simd::detected());
    for &l in SimdLevel::ALL.iter() {
        assert_eq!(
            with_level(l, respect::simd::active),
            l.min(respect::simd::detected())
        );
    }
    eprintln!("levels available here: {avail:?}");
}

#[test]
fn optical_depth_identical() {
    let (ext, alt, _) = column();
    for (itop, tau_max) in [(0, 20.0), (3, 2.0), (0, f64::INFINITY)] {
        same_at_every_level("optical_depth", || {
            let (mut tau, mut ideep) = (vec![0.0; NL * NW], vec![0i32; NW]);
            optical_depth(&ext, &alt, NW, itop, tau_max, &mut tau, &mut ideep).unwrap();
            let mut v = bits(&tau);
            v.extend(ideep.iter().map(|&d| d as u64));
            v
        });
    }
    let p: Vec<f64> = (0..NL).map(|k| 1e-6 * 10f64.powf(0.3 * k as f64)).collect();
    let g: Vec<f64> = (0..NL).map(|k| 2000.0 + k as f64).collect();
    same_at_every_level("optical_depth_pressure", || {
        let (mut tau, mut ideep) = (vec![0.0; NL * NW], vec![0i32; NW]);
        optical_depth_pressure(&ext, &p, &g, NW, 1, 10.0, &mut tau, &mut ideep).unwrap();
        let mut v = bits(&tau);
        v.extend(ideep.iter().map(|&d| d as u64));
        v
    });
}

#[test]
fn intensity_and_flux_identical() {
    let (ext, alt, b) = column();
    let mu = [1.0, 0.83, 0.51, 0.27, 0.05];
    let w = [0.1, 0.2, 0.3, 0.2, 0.2];
    for (itop, tau_max) in [(0, 20.0), (2, 5.0), (0, f64::INFINITY)] {
        let (mut tau, mut ideep) = (vec![0.0; NL * NW], vec![0i32; NW]);
        optical_depth(&ext, &alt, NW, itop, tau_max, &mut tau, &mut ideep).unwrap();
        for ideep in [Some(&ideep[..]), None] {
            let col = Column {
                tau: &tau,
                bbody: &b,
                nwave: NW,
                ideep,
                itop,
            };
            for scheme in [RtScheme::Trapezoid, RtScheme::Linear] {
                same_at_every_level("intensity", || {
                    let mut out = vec![0.0; mu.len() * NW];
                    intensity(&col, &mu, scheme, &mut out).unwrap();
                    bits(&out)
                });
                same_at_every_level("flux", || {
                    let mut out = vec![0.0; NW];
                    let angles = Angles::Custom {
                        mu: &mu,
                        weights: &w,
                    };
                    flux(&col, angles, scheme, &mut out).unwrap();
                    bits(&out)
                });
            }
        }
    }
}

#[test]
fn planck_wn_2d_identical_and_equal_to_scalar() {
    // wavenumbers across the Rayleigh–Jeans, peak and Wien regimes, the
    // x ≥ 700 path and ν̃ = 0 (both fall back inside a chunk), odd length
    let mut wn: Vec<f64> = uniform(301, 3)
        .iter()
        .map(|u| 10f64.powf(8.0 * u - 3.0))
        .collect();
    wn[17] = 0.0;
    wn[200] = 5e5;
    let temp = [1.0, 30.0, 300.0, 1234.5, 3000.0, 1e5];
    same_at_every_level("planck_wn_2d", || {
        let mut out = vec![0.0; wn.len() * temp.len()];
        respect::planck_wn_2d(&wn, &temp, &mut out).unwrap();
        for (l, &t) in temp.iter().enumerate() {
            for (i, &w) in wn.iter().enumerate() {
                let s = respect::planck_wn(w, t);
                assert_eq!(out[l * wn.len() + i].to_bits(), s.to_bits(), "{w} {t}");
            }
        }
        bits(&out)
    });
}

#[test]
fn expn_array_within_4_ulp_of_mpmath_at_every_level() {
    // (n, x, hi, lo) of tests/data/expn.txt (50-digit mpmath), in file order:
    // chunks then mix the continued-fraction range with the series range.
    let rows: Vec<(i32, f64, f64, f64)> = include_str!("../data/expn.txt")
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            let h = |s: &str| f64::from_bits(u64::from_str_radix(s, 16).unwrap());
            (
                f[1].parse().unwrap(),
                h(f[2]),
                h(f[3]),
                f[4].parse().unwrap(),
            )
        })
        .collect();
    for n in [1, 2, 3, 4, 5, 10, 20, 50] {
        let sel: Vec<&(i32, f64, f64, f64)> = rows.iter().filter(|r| r.0 == n).collect();
        let xs: Vec<f64> = sel.iter().map(|r| r.1).collect();
        for &level in available() {
            let mut out = vec![0.0; xs.len()];
            with_level(level, || respect::expn_array(n, &xs, &mut out)).unwrap();
            let (mut worst, mut at) = (0f64, 0.0);
            for (r, &o) in sel.iter().zip(&out) {
                let e = ulp_err(o, r.2, r.3);
                if e > worst {
                    (worst, at) = (e, r.1);
                }
            }
            eprintln!(
                "expn_array n = {n} at {level:?}: {} values, max {worst:.3} ulp (x = {at:e})",
                xs.len()
            );
            assert!(
                worst <= 4.0,
                "expn_array n = {n} at {level:?}: {worst} ulp at x = {at:e}"
            );
        }
    }
}

#[test]
fn expn_array_bitwise_equal_to_scalar_at_every_level() {
    // both sides of every continued-fraction depth breakpoint, the series
    // ranges, x > 700, 0 and inf lanes, mixed within chunks
    let mut xs: Vec<f64> = uniform(517, 21)
        .iter()
        .map(|u| 10f64.powf(6.0 * u - 4.0))
        .collect();
    for b in [
        1.0, 1.25, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0, 25.0, 40.0, 70.0, 100.0, 200.0, 400.0,
    ] {
        xs.extend([
            f64::from_bits(f64::to_bits(b) - 1),
            b,
            f64::from_bits(f64::to_bits(b) + 1),
        ]);
    }
    xs.extend([0.0, 700.0, 700.5, 745.0, 800.0, f64::INFINITY]);
    for n in [0, 1, 2, 3, 4, 7, 50] {
        same_at_every_level("expn_array", || {
            let mut out = vec![0.0; xs.len()];
            respect::expn_array(n, &xs, &mut out).unwrap();
            for (&x, &o) in xs.iter().zip(&out) {
                let s = respect::expn(n, x);
                assert!(
                    o.to_bits() == s.to_bits() || (o.is_nan() && s.is_nan()),
                    "n {n} x {x}: {o} vs {s}"
                );
            }
            bits(&out)
        });
    }
}

#[test]
fn disk_flux_nodes_identical() {
    // the wavelength loops run through simd::axpy (dispatched)
    let grid = respect::DiskGrid::new(8, 16).unwrap();
    let (nslice, nwave) = (4, 37);
    let nodes = [0.1, 0.5, 0.9];
    let inodes: Vec<f64> = uniform(nslice * nodes.len() * nwave, 5)
        .iter()
        .map(|u| 1.0 + u)
        .collect();
    let phase = [0.0, 0.2, 0.5, 0.77];
    same_at_every_level("disk_flux_nodes", || {
        let mut out = vec![0.0; phase.len() * nwave];
        respect::disk_flux_nodes(&grid, nslice, &nodes, &inodes, nwave, &phase, &mut out).unwrap();
        bits(&out)
    });
}
