//! E₁ … E₄ at fresh seeded points against mpmath run live
//! (tests/special/expint_dense.py, 40 digits): 4,000 points per order —
//! log-uniform over [1e-300, 745], uniform over [0, 2] (where the kernel
//! changes form at 1/4 and its tables are narrowest), and the table interval
//! edges (x = 2^e (1 + q/8) and their neighbours). Needs a Python with mpmath
//! (`RESPECT_PYTHON`, as for the Pyrat Bay tests); skipped with a notice
//! otherwise, a failure under `RESPECT_REQUIRE_PYRATBAY=1` (CI).

use super::common::{hex, ulp_err};
use rand_core::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use respect::{expn, expn_array};

/// Uniform in [a, b) from the top 53 bits.
fn uniform(rng: &mut Xoshiro256PlusPlus, a: f64, b: f64) -> f64 {
    a + (b - a) * ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
}

fn points(rng: &mut Xoshiro256PlusPlus) -> Vec<f64> {
    let mut xs = Vec::new();
    let (lo, hi) = (1e-300f64.ln(), 745f64.ln());
    for _ in 0..2000 {
        xs.push(uniform(rng, lo, hi).exp());
    }
    for _ in 0..1500 {
        xs.push(uniform(rng, 0.0, 2.0));
    }
    // interval edges of the tables and the series/table switch
    for e in -2..=9 {
        for q in 0..8 {
            let x = 2f64.powi(e) * (1.0 + q as f64 / 8.0);
            if x <= 745.0 {
                let up = f64::from_bits(x.to_bits() + 1);
                let down = f64::from_bits(x.to_bits() - 1);
                xs.extend([x, up, down]);
            }
        }
    }
    while xs.len() < 4_000 {
        xs.push(uniform(rng, 700.0, 745.0));
    }
    xs.retain(|&x| x > 0.0);
    xs
}

#[test]
fn expn_n1234_dense_against_live_mpmath() {
    let Some(py) = super::common::python_with("mpmath") else {
        return;
    };
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(20261216);
    let xs = points(&mut rng);
    let dir = std::env::temp_dir().join(format!("respect-expint-dense-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let src = dir.join("x.txt");
    let mut s = String::new();
    for n in 1..=4 {
        for &x in &xs {
            s.push_str(&format!("{n} {:016x}\n", x.to_bits()));
        }
    }
    std::fs::write(&src, s).unwrap();
    let script = super::common::root().join("tests/special/expint_dense.py");
    let dst = dir.join("ref.txt");
    super::common::run_python(
        &py,
        &script,
        &[src.to_str().unwrap(), dst.to_str().unwrap()],
    );
    let text = std::fs::read_to_string(&dst).unwrap();
    let mut worst = [(0.0f64, 0.0f64); 4];
    let mut errs: [Vec<f64>; 4] = Default::default();
    let mut arr_in: [Vec<f64>; 4] = Default::default();
    let mut arr_want: [Vec<f64>; 4] = Default::default();
    for line in text.lines() {
        let f: Vec<&str> = line.split_whitespace().collect();
        let n: i32 = f[0].parse().unwrap();
        let (x, hi, lo) = (hex(f[1]), hex(f[2]), f[3].parse::<f64>().unwrap());
        let got = expn(n, x);
        let e = ulp_err(got, hi, lo);
        let k = (n - 1) as usize;
        if hi.is_normal() {
            assert!(e <= 4.0, "E_{n}({x:e}) = {got:e}, want {hi:e}: {e} ulp");
            errs[k].push(e);
        } else {
            assert!(
                e <= 2.0,
                "E_{n}({x:e}) = {got:e}, want {hi:e}: {e} x 2^-1074"
            );
        }
        if e > worst[k].0 {
            worst[k] = (e, x);
        }
        arr_in[k].push(x);
        arr_want[k].push(got);
    }
    for k in 0..4 {
        let v = &mut errs[k];
        v.sort_by(|a, b| a.partial_cmp(b).unwrap());
        println!(
            "E_{}: {} points, max {:.3} ulp at x = {:e}, median {:.3} ulp",
            k + 1,
            v.len(),
            worst[k].0,
            worst[k].1,
            v[v.len() / 2]
        );
        // the array form gives the same bits
        let mut out = vec![0.0; arr_in[k].len()];
        expn_array(k as i32 + 1, &arr_in[k], &mut out).unwrap();
        assert!(out
            .iter()
            .zip(&arr_want[k])
            .all(|(a, b)| a.to_bits() == b.to_bits()));
    }
    std::fs::remove_dir_all(&dir).ok();
}
