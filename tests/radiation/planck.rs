//! Planck functions against the 50-digit mpmath tables of
//! scripts/gen_reference.py, the Stefan–Boltzmann identity, the limits and
//! the bad inputs. `cargo test --test radiation -- --nocapture` prints the
//! max/median ulp.

use respect::{
    planck_wl, planck_wl_2d, planck_wn, planck_wn_2d, planck_wn_dt, planck_wn_dt_2d, Error,
};

use super::common::{hex, ulp_err};

fn rows(text: &str) -> Vec<Vec<String>> {
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| l.split_whitespace().map(String::from).collect())
        .collect()
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v.get(v.len() / 2).copied().unwrap_or(0.0)
}

/// Checks `f` against (hi, lo) pairs; returns (max, median) ulp over normal values.
fn check(
    name: &str,
    pts: &[(f64, f64, f64, f64)],
    f: impl Fn(f64, f64) -> f64,
    tol: f64,
) -> (f64, f64) {
    let mut errs = Vec::new();
    let (mut nsub, mut nzero) = (0, 0);
    for &(t, w, hi, lo) in pts {
        let got = f(w, t);
        assert!(
            !got.is_nan() && got.is_finite(),
            "{name}({w:e}, {t:e}) = {got}"
        );
        let e = ulp_err(got, hi, lo);
        if hi.is_normal() {
            assert!(
                e <= tol,
                "{name}({w:e}, {t:e}) = {got:e}, want {hi:e}: {e} ulp"
            );
            errs.push(e);
        } else {
            assert!(
                e <= 2.0,
                "{name}({w:e}, {t:e}) = {got:e}, want {hi:e}: {e} x 2^-1074"
            );
            if hi == 0.0 {
                nzero += 1;
            } else {
                nsub += 1;
            }
        }
    }
    let max = errs.iter().cloned().fold(0.0, f64::max);
    let n = errs.len();
    let med = median(&mut errs);
    println!("{name}: {n} normal values max {max:.3} ulp, median {med:.3} ulp; {nsub} subnormal, {nzero} zero (within 2 x 2^-1074)");
    (max, med)
}

/// (T, x, reference hi, reference lo)
type Points = Vec<(f64, f64, f64, f64)>;

fn wn_table() -> (Points, Points) {
    let mut b = Vec::new();
    let mut d = Vec::new();
    for r in rows(include_str!("../data/planck.txt")) {
        let (t, w) = (hex(&r[0]), hex(&r[1]));
        b.push((t, w, hex(&r[2]), r[3].parse().unwrap()));
        d.push((t, w, hex(&r[4]), r[5].parse().unwrap()));
    }
    (b, d)
}

#[test]
fn planck_wn_within_4_ulp_of_mpmath() {
    let (b, _) = wn_table();
    check("planck_wn", &b, planck_wn, 4.0);
    // the 2-D form is bitwise the scalar function
    let wn: Vec<f64> = b.iter().map(|p| p.1).take(300).collect();
    let temp = [1.0, 37.5, 1000.0, 1e5];
    let mut out = vec![0.0; wn.len() * temp.len()];
    planck_wn_2d(&wn, &temp, &mut out).unwrap();
    for (l, &t) in temp.iter().enumerate() {
        for (i, &w) in wn.iter().enumerate() {
            assert_eq!(out[l * wn.len() + i].to_bits(), planck_wn(w, t).to_bits());
        }
    }
}

#[test]
fn planck_wn_dt_within_4_ulp_of_mpmath() {
    let (_, d) = wn_table();
    check("planck_wn_dt", &d, planck_wn_dt, 4.0);
    let wn: Vec<f64> = d.iter().map(|p| p.1).take(200).collect();
    let temp = [3.0, 1500.0];
    let mut out = vec![0.0; wn.len() * temp.len()];
    planck_wn_dt_2d(&wn, &temp, &mut out).unwrap();
    for (l, &t) in temp.iter().enumerate() {
        for (i, &w) in wn.iter().enumerate() {
            assert_eq!(
                out[l * wn.len() + i].to_bits(),
                planck_wn_dt(w, t).to_bits()
            );
        }
    }
}

#[test]
fn planck_wl_within_4_ulp_of_mpmath() {
    let pts: Vec<_> = rows(include_str!("../data/planck_wl.txt"))
        .iter()
        .map(|r| (hex(&r[0]), hex(&r[1]), hex(&r[2]), r[3].parse().unwrap()))
        .collect();
    check("planck_wl", &pts, planck_wl, 4.0);
    let wl: Vec<f64> = pts.iter().map(|p| p.1).take(100).collect();
    let temp = [10.0, 2000.0];
    let mut out = vec![0.0; wl.len() * temp.len()];
    planck_wl_2d(&wl, &temp, &mut out).unwrap();
    assert_eq!(
        out[wl.len() + 7].to_bits(),
        planck_wl(wl[7], 2000.0).to_bits()
    );
}

#[test]
fn radiation_constants_are_correctly_rounded() {
    let mut seen = 0;
    for r in rows(include_str!("../data/planck_constants.txt")) {
        let v = hex(&r[1]);
        match r[0].as_str() {
            "C1" => {
                assert_eq!(respect::PLANCK_C1, v);
                seen += 1;
            }
            "C2" => {
                assert_eq!(respect::PLANCK_C2, v);
                seen += 1;
            }
            _ => {}
        }
    }
    assert_eq!(seen, 2);
    // and they follow from the exact CODATA values
    let (h, c, k) = (
        respect::PLANCK_H,
        respect::SPEED_OF_LIGHT,
        respect::BOLTZMANN_K,
    );
    assert!((respect::PLANCK_C1 / (2.0 * h * c * c) - 1.0).abs() < 4e-16);
    assert!((respect::PLANCK_C2 / (h * c / k) - 1.0).abs() < 4e-16);
}

#[test]
fn integral_over_wavenumber_is_sigma_t4_over_pi() {
    // σ from the same exact constants: σ T⁴/π = 2 π⁴ k⁴ T⁴ / (15 h³ c²).
    let (h, c, k) = (
        respect::PLANCK_H,
        respect::SPEED_OF_LIGHT,
        respect::BOLTZMANN_K,
    );
    let pi = core::f64::consts::PI;
    for t in [1.0, 50.0, 300.0, 1234.5, 1e4, 1e5] {
        let want = 2.0 * pi.powi(4) * (k * t).powi(4) / (15.0 * h.powi(3) * c * c);
        // ν̃ = (T / c₂) u, u ∈ [0, 64]: composite Gauss–Legendre (5 points) on 2000 panels.
        let scale = t / respect::PLANCK_C2;
        let gl = [
            (0.0, 0.568_888_888_888_888_9),
            (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
            (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
            (-0.906_179_845_938_664, 0.236_926_885_056_189_08),
            (0.906_179_845_938_664, 0.236_926_885_056_189_08),
        ];
        let (a, b, panels) = (0.0, 64.0, 2000);
        let hw = (b - a) / panels as f64;
        let mut sum = 0.0;
        for i in 0..panels {
            let mid = a + (i as f64 + 0.5) * hw;
            for &(node, wt) in &gl {
                let u = mid + 0.5 * hw * node;
                sum += wt * 0.5 * hw * planck_wn(u * scale, t);
            }
        }
        let got = sum * scale;
        let r = (got / want - 1.0).abs();
        println!("T = {t:e} K: ∫B dν̃ / (σT⁴/π) − 1 = {r:e}");
        assert!(r < 1e-10, "T = {t}: {got:e} vs {want:e}");
    }
}

#[test]
fn planck_limits() {
    // Rayleigh–Jeans: B → c₁ ν̃² T / c₂ (relative correction x/2)
    let (wn, t) = (1e-3, 1e5);
    let rj = respect::PLANCK_C1 * wn * wn * t / respect::PLANCK_C2;
    let x = respect::PLANCK_C2 * wn / t;
    assert!((planck_wn(wn, t) / rj - (1.0 - x / 2.0)).abs() < 1e-15);
    // Wien limit: no inf/NaN up to x = 1e6, subnormal before zero
    let t = 1.0;
    let mut last = f64::MAX;
    let mut saw_subnormal = false;
    for i in 0..2000 {
        let x = 600.0 + i as f64 * 0.1;
        let wn = x * t / respect::PLANCK_C2;
        let b = planck_wn(wn, t);
        assert!(b.is_finite() && b >= 0.0 && b <= last, "x = {x}: {b:e}");
        saw_subnormal |= b > 0.0 && !b.is_normal();
        last = b;
    }
    assert!(saw_subnormal);
    assert_eq!(planck_wn(1e6, 1.0), 0.0);
    assert_eq!(planck_wn(1e300, 1.0), 0.0);
    assert_eq!(planck_wn_dt(1e6, 1.0), 0.0);
    // special values
    assert_eq!(planck_wn(0.0, 300.0), 0.0);
    assert_eq!(planck_wn(f64::INFINITY, 300.0), 0.0);
    assert_eq!(planck_wn(1.0, f64::INFINITY), f64::INFINITY);
    assert!(planck_wn(1e200, 1e300).is_finite() || planck_wn(1e200, 1e300) == f64::INFINITY);
    for (w, t) in [
        (1.0, 0.0),
        (1.0, -1.0),
        (-1.0, 1.0),
        (f64::NAN, 1.0),
        (1.0, f64::NAN),
    ] {
        assert!(planck_wn(w, t).is_nan());
        assert!(planck_wn_dt(w, t).is_nan());
    }
    for (w, t) in [
        (1.0, 0.0),
        (0.0, 1.0),
        (-1.0, 1.0),
        (f64::NAN, 1.0),
        (1.0, f64::NAN),
    ] {
        assert!(planck_wl(w, t).is_nan());
    }
}

#[test]
fn planck_arrays_reject_bad_input_untouched() {
    let wn = [1000.0, 2000.0];
    let temp = [500.0, 1000.0, 1500.0];
    type F = fn(&[f64], &[f64], &mut [f64]) -> respect::Result<()>;
    for f in [planck_wn_2d as F, planck_wn_dt_2d as F, planck_wl_2d as F] {
        let mut out = [7.0; 6];
        assert_eq!(f(&wn, &temp, &mut out[..5]), Err(Error::BadLength));
        assert_eq!(f(&[], &temp, &mut out[..0]), Err(Error::BadLength));
        assert_eq!(f(&wn, &[], &mut out[..0]), Err(Error::BadLength));
        for (bad, err) in [
            (f64::NAN, Error::NonFinite),
            (f64::INFINITY, Error::NonFinite),
            (-5.0, Error::Domain),
            (0.0, Error::Domain),
        ] {
            assert_eq!(f(&wn, &[500.0, bad, 1.0], &mut out), Err(err));
        }
        assert_eq!(f(&[1000.0, -1.0], &temp, &mut out), Err(Error::Domain));
        assert_eq!(
            f(&[1000.0, f64::NAN], &temp, &mut out),
            Err(Error::NonFinite)
        );
        assert_eq!(out, [7.0; 6]);
    }
    let mut out = [7.0; 6];
    assert_eq!(
        planck_wl_2d(&[1.0, 0.0], &temp, &mut out),
        Err(Error::Domain)
    );
    assert_eq!(out, [7.0; 6]);
}

#[test]
fn planck_2d_equals_scalar_at_tiny_and_ordinary_wavenumbers() {
    // the 2-D form skips its NaN repair pass unless some 0 < wn < 1e-90
    // (numerator underflow, 0/0): both cases give the scalar limits
    // (T > 2^995, where the dd argument overflows, needs it too: found by fuzzing)
    let temp = [1.0, 300.0, 1e5, 2.48e-130, 1e300, 1e308, f64::MAX];
    for wn in [
        vec![5e-324, 1e-300, 1e-95, 1e-80, 1.0, 1000.0],
        vec![1e-80, 1e-3, 1.0, 1000.0, 1e6],
        vec![0.0, 1e-3, 1e4],
        vec![
            3.4709879829733387e-29,
            0.484375,
            3.984375,
            0.03125,
            0.953125,
        ],
    ] {
        let mut out = vec![0.0; wn.len() * temp.len()];
        respect::planck_wn_2d(&wn, &temp, &mut out).unwrap();
        for (l, &t) in temp.iter().enumerate() {
            for (w, &v) in wn.iter().enumerate() {
                let (got, want) = (out[l * wn.len() + w], respect::planck_wn(v, t));
                assert!(!got.is_nan(), "wn {v:e}, T {t}");
                assert_eq!(
                    got.to_bits(),
                    want.to_bits(),
                    "wn {v:e}, T {t}: {got:e} vs {want:e}"
                );
            }
        }
    }
}

#[test]
fn planck_2d_rows_crossing_the_form_switch_equal_scalar() {
    // x = c2 wn / T crosses 0.7 inside the rows: a sorted grid splits each
    // row there, an unsorted one selects per element; both give the scalar
    // bits at every SIMD level
    let temp = [300.0, 1000.0, 3000.0];
    let sorted: Vec<f64> = (0..500).map(|i| 10.0 + 20.0 * i as f64).collect();
    let mut shuffled = sorted.clone();
    shuffled.reverse();
    shuffled.swap(3, 400);
    for wn in [&sorted, &shuffled] {
        for level in respect::simd::available() {
            let mut out = vec![0.0; wn.len() * temp.len()];
            respect::simd::with_level(*level, || respect::planck_wn_2d(wn, &temp, &mut out))
                .unwrap();
            for (l, &t) in temp.iter().enumerate() {
                for (w, &v) in wn.iter().enumerate() {
                    let (got, want) = (out[l * wn.len() + w], respect::planck_wn(v, t));
                    assert_eq!(got.to_bits(), want.to_bits(), "wn {v}, T {t} at {level:?}");
                }
            }
        }
    }
}
