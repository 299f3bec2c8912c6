//! Optical depth, intensity, fluxes, cloud deck and Jacobians on arbitrary
//! columns (tau, B, ideep, itop, mu, schemes): status contract.
#![no_main]
use libfuzzer_sys::fuzz_target;
use respect::ffi::*;
use respect_fuzz::{check, out, Bytes};
use std::ptr::null;

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    let which = b.u8() % 11;
    let (nl, nw, nmu) = (b.len(8), b.len(4), b.len(6));
    let itop = b.len(8);
    let scheme = b.i32();
    let grid = b.grid(nl);
    let tau = if b.u8().is_multiple_of(2) {
        // a valid-looking cumulative tau per wavelength
        let mut t = vec![0.0; nl * nw];
        for w in 0..nw {
            let mut acc = 0.0;
            for l in 0..nl {
                t[l * nw + w] = acc;
                acc += b.u8() as f64 / 16.0;
            }
        }
        t
    } else {
        b.vec(nl * nw)
    };
    let bb = b.vec(nl * nw);
    let ideep: Vec<i32> = (0..nw).map(|_| b.i32()).collect();
    let ip = if b.u8().is_multiple_of(2) {
        ideep.as_ptr()
    } else {
        null()
    };
    let mu = b.vec(nmu);
    let w = b.vec(nmu);
    let order = b.len(70);
    let x = b.f64();
    let dbdt = b.vec(nl * nw);
    let dp = if b.u8().is_multiple_of(2) {
        dbdt.as_ptr()
    } else {
        null()
    };
    let g = b.vec(nl.max(1));
    let ng = if b.u8().is_multiple_of(2) { 1 } else { nl };
    let mut o = out(nmu.max(1) * nl.max(1) * nw.max(1).max(70) * 2);
    let mut o2 = out(70);
    let mut id = vec![i32::MIN; nw];
    let st = unsafe {
        match which {
            0 => respect_optical_depth(
                bb.as_ptr(),
                grid.as_ptr(),
                nl,
                nw,
                itop,
                x,
                o.as_mut_ptr(),
                id.as_mut_ptr(),
            ),
            1 => respect_optical_depth_pressure(
                bb.as_ptr(),
                grid.as_ptr(),
                nl,
                nw,
                g.as_ptr(),
                ng,
                itop,
                x,
                o.as_mut_ptr(),
                id.as_mut_ptr(),
            ),
            2 => respect_intensity(
                tau.as_ptr(),
                bb.as_ptr(),
                nl,
                nw,
                ip,
                itop,
                mu.as_ptr(),
                nmu,
                scheme,
                o.as_mut_ptr(),
            ),
            3 => respect_flux(
                tau.as_ptr(),
                bb.as_ptr(),
                nl,
                nw,
                ip,
                itop,
                mu.as_ptr(),
                w.as_ptr(),
                nmu,
                scheme,
                o.as_mut_ptr(),
            ),
            4 => respect_flux_gauss(
                tau.as_ptr(),
                bb.as_ptr(),
                nl,
                nw,
                ip,
                itop,
                order,
                scheme,
                o.as_mut_ptr(),
            ),
            5 => respect_flux_e3(tau.as_ptr(), bb.as_ptr(), nl, nw, ip, itop, o.as_mut_ptr()),
            6 => respect_gauss_legendre_mu(order, o.as_mut_ptr(), o2.as_mut_ptr()),
            7 => respect_pyratbay_angles(o.as_mut_ptr(), o2.as_mut_ptr()),
            8 => respect_intensity_jacobian(
                tau.as_ptr(),
                bb.as_ptr(),
                nl,
                nw,
                ip,
                itop,
                mu.as_ptr(),
                nmu,
                scheme,
                dp,
                o.as_mut_ptr(),
            ),
            9 => respect_flux_jacobian(
                tau.as_ptr(),
                bb.as_ptr(),
                nl,
                nw,
                ip,
                itop,
                mu.as_ptr(),
                w.as_ptr(),
                nmu,
                scheme,
                dp,
                o.as_mut_ptr(),
            ),
            _ => {
                // in place: copies of tau, bb and ideep are the outputs
                let (mut t2, mut b2, mut i2, mut ic) =
                    (tau.clone(), bb.clone(), ideep.clone(), [i32::MIN]);
                let st = respect_cloud_deck(
                    grid.as_ptr(),
                    nl,
                    nw,
                    x,
                    t2.as_mut_ptr(),
                    b2.as_mut_ptr(),
                    i2.as_mut_ptr(),
                    ic.as_mut_ptr(),
                );
                if st != respect_status::RESPECT_OK {
                    let same = |a: &[f64], b: &[f64]| {
                        a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
                    };
                    assert!(
                        same(&t2, &tau) && same(&b2, &bb) && i2 == ideep && ic[0] == i32::MIN,
                        "cloud_deck wrote on error"
                    );
                }
                st
            }
        }
    };
    check("emission", st, &[&o, &o2]);
    if st != respect_status::RESPECT_OK {
        assert!(id.iter().all(|v| *v == i32::MIN), "ideep written on error");
    }
});
