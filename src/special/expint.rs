//! Exponential integrals E_n(x) = ∫₁^∞ e^(−x t) / tⁿ dt.
//!
//! Source: Abramowitz & Stegun (1964) §5.1; method of Press et al.,
//! Numerical Recipes (2007) §6.3: power series for x ≤ 1, continued fraction
//! (modified Lentz) above.
//!
//! Special cases: E_0(x) = e^(−x)/x; E_n(0) = 1/(n−1) for n ≥ 2, +∞ for n ≤ 1;
//! NaN for x < 0, NaN x or n < 0.
//!
//! NOTE: provisional implementation; accuracy work (≤ 4 ulp against mpmath)
//! is tracked by issue 2.

const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// Exponential integral E_n(x) for integer order `n ≥ 0` and `x ≥ 0`.
///
/// Returns NaN for `n < 0`, `x < 0` or NaN `x`; `+∞` for `x = 0, n ≤ 1`.
///
/// ```
/// let e1 = respect::expn(1, 1.0);
/// assert!((e1 - 0.219_383_934_395_520_27).abs() < 1e-15);
/// ```
pub fn expn(n: i32, x: f64) -> f64 {
    if n < 0 || x.is_nan() || x < 0.0 {
        return f64::NAN;
    }
    if x == 0.0 {
        return if n <= 1 {
            f64::INFINITY
        } else {
            1.0 / f64::from(n - 1)
        };
    }
    if x == f64::INFINITY {
        return 0.0;
    }
    if n == 0 {
        return libm::exp(-x) / x;
    }
    let nf = f64::from(n);
    let nm1 = n - 1;
    if x > 1.0 {
        // Continued fraction, modified Lentz.
        let tiny = 1e-300;
        let mut b = x + nf;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        let mut i = 1;
        while i < 10_000 {
            let an = -f64::from(i) * (f64::from(nm1) + f64::from(i));
            b += 2.0;
            d = 1.0 / (an * d + b);
            c = b + an / c;
            let del = c * d;
            h *= del;
            if (del - 1.0).abs() <= f64::EPSILON * 0.5 {
                break;
            }
            i += 1;
        }
        h * libm::exp(-x)
    } else {
        let mut ans = if nm1 != 0 {
            1.0 / f64::from(nm1)
        } else {
            -libm::log(x) - EULER_GAMMA
        };
        let mut fact = 1.0;
        let mut i = 1;
        while i < 10_000 {
            fact *= -x / f64::from(i);
            let del = if i != nm1 {
                -fact / f64::from(i - nm1)
            } else {
                let mut psi = -EULER_GAMMA;
                for ii in 1..=nm1 {
                    psi += 1.0 / f64::from(ii);
                }
                fact * (-libm::log(x) + psi)
            };
            ans += del;
            if del.abs() < ans.abs() * f64::EPSILON * 0.5 {
                break;
            }
            i += 1;
        }
        ans
    }
}

/// Fills `out[i] = E_n(xs[i])`. Lengths must match.
///
/// ```
/// let mut out = [0.0; 2];
/// respect::expn_array(2, &[0.0, 1.0], &mut out).unwrap();
/// assert_eq!(out[0], 1.0);
/// ```
pub fn expn_array(n: i32, xs: &[f64], out: &mut [f64]) -> crate::Result<()> {
    crate::error::ensure_len(out.len(), xs.len())?;
    for (o, &x) in out.iter_mut().zip(xs) {
        *o = expn(n, x);
    }
    Ok(())
}
