//! E_n and Planck: scalar functions never crash and give NaN or a value
//! >= 0; the array entry points honour the status contract.
#![no_main]
use libfuzzer_sys::fuzz_target;
use respect::ffi::*;
use respect_fuzz::{check, out, Bytes};

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    match b.u8() % 6 {
        0 => {
            let (n, x) = (b.i32(), b.f64());
            let v = respect_expn(n, x);
            assert!(v.is_nan() || v >= 0.0, "expn({n}, {x}) = {v}");
            let (wn, t) = (b.f64(), b.f64());
            for (f, name) in [
                (
                    respect_planck_wn as extern "C" fn(f64, f64) -> f64,
                    "planck_wn",
                ),
                (respect_planck_wn_dt, "planck_wn_dt"),
                (respect_planck_wl, "planck_wl"),
            ] {
                let v = f(wn, t);
                assert!(v.is_nan() || v >= 0.0, "{name}({wn}, {t}) = {v}");
            }
        }
        1 => {
            let (n, len) = (b.i32(), b.len(16));
            let x = b.vec(len);
            let mut o = out(len);
            let st = unsafe { respect_expn_array(n, x.as_ptr(), len, o.as_mut_ptr()) };
            check("expn_array", st, &[&o]);
        }
        k => {
            let (nw, nl) = (b.len(8), b.len(8));
            let (wn, t) = (b.vec(nw), b.vec(nl));
            let mut o = out(nw * nl);
            type F2 = unsafe extern "C" fn(
                *const f64,
                usize,
                *const f64,
                usize,
                *mut f64,
            ) -> respect_status;
            let f: F2 = match k {
                2 | 3 => respect_planck_wn_2d,
                4 => respect_planck_wn_dt_2d,
                _ => respect_planck_wl_2d,
            };
            let st = unsafe { f(wn.as_ptr(), nw, t.as_ptr(), nl, o.as_mut_ptr()) };
            check("planck_wn_2d", st, &[&o]);
            respect_fuzz::check_nonfinite("planck_wn_2d", st, &[&wn, &t]);
            if st == respect_status::RESPECT_OK {
                assert!(
                    o.iter().all(|v| *v >= 0.0), // not NaN; +inf only when B overflows (T near f64::MAX),
                    "planck 2-D (case {k}): wn {wn:?} t {t:?} -> {o:?}"
                );
            }
        }
    }
});
