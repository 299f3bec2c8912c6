//! Temperature profiles and their Jacobians on arbitrary grids and
//! parameters: status contract, non-finite inputs always refused.
#![no_main]
use libfuzzer_sys::fuzz_target;
use respect::ffi::*;
use respect_fuzz::{check, check_nonfinite, out, Bytes};
use std::ptr::null;

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    let which = b.u8() % 6;
    let n = b.len(24);
    let p = b.grid(n);
    let params = b.vec(6);
    let use_g = b.u8().is_multiple_of(2);
    let g = b.vec(n);
    let gp = if use_g { g.as_ptr() } else { null() };
    let smooth = b.i32();
    let (mut t, mut j) = (out(n), out(6 * n));
    let st = unsafe {
        match which {
            0 => respect_tp_guillot(p.as_ptr(), n, params.as_ptr(), gp, t.as_mut_ptr()),
            1 => respect_tp_guillot_jacobian(
                p.as_ptr(),
                n,
                params.as_ptr(),
                gp,
                t.as_mut_ptr(),
                j.as_mut_ptr(),
            ),
            2 => respect_tp_madhu(p.as_ptr(), n, params.as_ptr(), smooth, t.as_mut_ptr()),
            3 => respect_tp_madhu_jacobian(
                p.as_ptr(),
                n,
                params.as_ptr(),
                smooth,
                t.as_mut_ptr(),
                j.as_mut_ptr(),
            ),
            4 => respect_tp_isothermal(p.as_ptr(), n, params.as_ptr(), t.as_mut_ptr()),
            _ => respect_tp_isothermal_jacobian(
                p.as_ptr(),
                n,
                params.as_ptr(),
                t.as_mut_ptr(),
                j.as_mut_ptr(),
            ),
        }
    };
    check("tp", st, &[&t, &j]);
    let np = if which >= 4 { 1 } else { 6 };
    check_nonfinite("tp", st, &[&p, &params[..np]]);
    if use_g && which < 2 {
        check_nonfinite("tp_guillot gravity", st, &[&g]);
    }
    if st == respect_status::RESPECT_OK && which == 4 {
        assert!(t.iter().all(|v| *v == params[0] && *v > 0.0));
    }
});
