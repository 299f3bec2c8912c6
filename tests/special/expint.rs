//! Eₙ(x) against the 50-digit mpmath tables of scripts/gen_reference.py,
//! the recurrence identity and the special cases.
//! `cargo test --test special -- --nocapture` prints max/median ulp per range.

use super::common::{hex, ulp_err};
use respect::{expn, expn_array};

struct Row {
    layer: char,
    n: i32,
    x: f64,
    hi: f64,
    lo: f64,
}

fn table() -> Vec<Row> {
    include_str!("../data/expn.txt")
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            Row {
                layer: f[0].chars().next().unwrap(),
                n: f[1].parse().unwrap(),
                x: hex(f[2]),
                hi: hex(f[3]),
                lo: f[4].parse().unwrap(),
            }
        })
        .collect()
}

fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

const RANGES: [(f64, f64, &str); 5] = [
    (0.0, 1e-10, "[1e-300, 1e-10)"),
    (1e-10, 1.0, "[1e-10, 1)"),
    (1.0, 10.0, "[1, 10)"),
    (10.0, 100.0, "[10, 100)"),
    (100.0, 746.0, "[100, 745]"),
];

#[test]
fn expn_n123_within_4_ulp_of_mpmath() {
    let rows = table();
    for n in 1..=3 {
        let mut worst = (0.0, 0.0);
        let mut all_random = Vec::new();
        println!("E_{n}: range            points   max ulp  median ulp");
        for &(a, b, name) in &RANGES {
            let mut errs = Vec::new();
            for r in rows.iter().filter(|r| r.n == n && r.x >= a && r.x < b) {
                let got = expn(n, r.x);
                let e = ulp_err(got, r.hi, r.lo);
                if r.hi.is_normal() {
                    assert!(
                        e <= 4.0,
                        "E_{n}({:e}) = {got:e}, want {:e}: {e} ulp",
                        r.x,
                        r.hi
                    );
                } else {
                    // subnormal result: absolute error in units of 2^-1074
                    assert!(
                        e <= 2.0,
                        "E_{n}({:e}) = {got:e}, want {:e}: {e} x 2^-1074",
                        r.x,
                        r.hi
                    );
                }
                if e > worst.0 {
                    worst = (e, r.x);
                }
                if r.hi.is_normal() {
                    errs.push(e);
                }
                if r.layer == 'r' && r.hi.is_normal() {
                    all_random.push(e);
                }
            }
            let n_pts = errs.len();
            let max = errs.iter().cloned().fold(0.0, f64::max);
            println!(
                "     {name:<18} {n_pts:>6}   {max:>7.3}  {:>9.3}",
                median(&mut errs)
            );
        }
        let m = median(&mut all_random);
        println!(
            "E_{n}: log-uniform layer ({} points): median {m:.3} ulp; worst {:.3} ulp at x = {:e}",
            all_random.len(),
            worst.0,
            worst.1
        );
        if n <= 2 {
            assert!(m <= 0.5, "E_{n}: median {m} ulp over the log-uniform draws");
        }
    }
}

#[test]
fn expn_spot_checks_other_orders() {
    let rows = table();
    for n in [0, 4, 5, 10, 20, 50] {
        let mut max: f64 = 0.0;
        for r in rows.iter().filter(|r| r.n == n) {
            let got = expn(n, r.x);
            if r.hi.is_infinite() {
                assert_eq!(got, r.hi, "E_{n}({:e})", r.x);
                continue;
            }
            let e = ulp_err(got, r.hi, r.lo);
            assert!(
                e <= 4.0,
                "E_{n}({:e}) = {got:e}, want {:e}: {e} ulp",
                r.x,
                r.hi
            );
            max = max.max(e);
        }
        println!("E_{n}: spot checks max {max:.3} ulp");
    }
}

#[test]
fn expn_recurrence_identity() {
    // n E_{n+1}(x) = e^-x − x E_n(x), checked in a form free of cancellation
    // (both sides positive) for n = 1..=20.
    let mut worst: f64 = 0.0;
    for i in 0..400 {
        let x = 10f64.powf(-6.0 + 8.8 * f64::from(i) / 399.0); // 1e-6 .. 630
        for n in 1..=20 {
            let lhs = f64::from(n) * expn(n + 1, x) + x * expn(n, x);
            let rhs = libm::exp(-x);
            let r = ((lhs - rhs) / rhs).abs();
            worst = worst.max(r);
            assert!(r < 4e-15, "n = {n}, x = {x:e}: {lhs:e} vs {rhs:e}");
        }
    }
    println!("recurrence identity: worst relative residual {worst:e}");
}

#[test]
fn expn_special_cases() {
    assert!(expn(-1, 1.0).is_nan());
    assert!(expn(1, -1.0).is_nan());
    assert!(expn(1, -0.0 - 1e-300).is_nan());
    assert!(expn(2, f64::NAN).is_nan());
    assert!(expn(0, f64::NEG_INFINITY).is_nan());
    assert_eq!(expn(0, 0.0), f64::INFINITY);
    assert_eq!(expn(1, 0.0), f64::INFINITY);
    assert_eq!(expn(1, -0.0), f64::INFINITY);
    assert_eq!(expn(2, 0.0), 1.0);
    assert_eq!(expn(3, 0.0), 0.5);
    assert_eq!(expn(11, 0.0), 0.1);
    for n in 0..5 {
        assert_eq!(expn(n, f64::INFINITY), 0.0);
        // far beyond the subnormal range: exactly 0, never NaN
        assert_eq!(expn(n, 800.0), 0.0);
        assert_eq!(expn(n, 1e300), 0.0);
    }
    // E_0 = e^-x / x
    assert_eq!(expn(0, 2.0), libm::exp(-2.0) / 2.0);
    // huge orders stay finite and positive
    let e = expn(1_000_000, 1.0);
    assert!(e > 0.0 && (e * 1_000_001.0 * core::f64::consts::E - 1.0).abs() < 1e-5);
    assert!(expn(i32::MAX, 0.5) > 0.0);
    // subnormal results are not flushed to zero
    assert!(expn(1, 730.0) > 0.0 && !expn(1, 730.0).is_normal());
}

#[test]
fn expn_array_matches_scalar_and_checks_length() {
    let xs = [0.0, 1e-300, 0.5, 1.0, 2.0, 700.0, 745.0, f64::INFINITY];
    let mut out = [0.0; 8];
    expn_array(2, &xs, &mut out).unwrap();
    for (o, &x) in out.iter().zip(&xs) {
        assert_eq!(o.to_bits(), expn(2, x).to_bits());
    }
    // invalid input: a status, out untouched (the scalar function gives NaN)
    for (n, bad, e) in [
        (2, f64::NAN, respect::Error::NonFinite),
        (2, -1.0, respect::Error::Domain),
        (2, f64::NEG_INFINITY, respect::Error::Domain),
        (-1, 1.0, respect::Error::Domain),
        (7, f64::NAN, respect::Error::NonFinite),
    ] {
        let mut o = [7.0; 3];
        assert_eq!(
            expn_array(n, &[1.0, bad, 2.0], &mut o),
            Err(e),
            "n {n} x {bad}"
        );
        assert_eq!(o, [7.0; 3]);
    }
    let mut short = [7.0; 3];
    assert_eq!(
        expn_array(2, &xs, &mut short),
        Err(respect::Error::BadLength)
    );
    assert_eq!(short, [7.0; 3]);
}

#[test]
fn expn_array_sorted_and_mixed_inputs_match_scalar_at_every_level() {
    // increasing x (a profile: the series lanes are a prefix of each chunk,
    // split at a multiple of 8), decreasing x, and specials mixed in
    let inc: Vec<f64> = (0..1000).map(|i| 1e-8 * 1.02f64.powi(i)).collect();
    let dec: Vec<f64> = inc.iter().rev().cloned().collect();
    let mut mixed = inc.clone();
    for (i, v) in mixed.iter_mut().enumerate().step_by(37) {
        *v = [0.0, 800.0, 1e-320, f64::INFINITY, 746.0, 5e-324][i % 6];
    }
    for level in respect::simd::available() {
        for xs in [&inc, &dec, &mixed] {
            for n in 1..=4 {
                let mut out = vec![0.0; xs.len()];
                respect::simd::with_level(*level, || expn_array(n, xs, &mut out)).unwrap();
                for (&x, &o) in xs.iter().zip(&out) {
                    assert_eq!(
                        o.to_bits(),
                        expn(n, x).to_bits(),
                        "E_{n}({x:e}) at {level:?}"
                    );
                }
            }
        }
    }
}
