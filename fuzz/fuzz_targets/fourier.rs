//! Maps, uncertainties, fits, order selection, re-parameterisations, the
//! pipeline, the exact minimum and the Monte Carlo on arbitrary inputs.
#![no_main]
use libfuzzer_sys::fuzz_target;
use respect::ffi::*;
use respect_fuzz::{check, check_nonfinite, out, Bytes};

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    let which = b.u8() % 16;
    let order = b.len(5);
    let nc = 1 + 2 * order;
    let n = b.len(20);
    let coef = b.vec(nc);
    let cov = if b.u8().is_multiple_of(2) {
        // diagonal, often valid
        let mut c = vec![0.0; nc * nc];
        for i in 0..nc {
            c[i * nc + i] = b.f64().abs();
        }
        c
    } else {
        b.vec(nc * nc)
    };
    let x = b.vec(n);
    let y = b.vec(n);
    let s = b.vec(n);
    let (p1, p2) = (b.f64(), b.f64());
    let par = b.vec(5);
    let sig = b.vec(5);
    let (nw, nout, nlon, ndraw, npct) = (b.len(3), b.len(4), b.len(4), b.len(40), b.len(2));
    let seed = b.u64();
    let pct_in = b.vec(npct);
    let crit = b.i32();
    let mut o1 = out(n.max(nc * nc).max(nw * nc * nc).max(64));
    let mut o2 = out(o1.len());
    let mut o3 = out(o1.len());
    let mut scratch = out(ndraw * nlon + 1);
    let mut best = [usize::MAX];
    let st = unsafe {
        match which {
            0 => respect_phase_curve(coef.as_ptr(), order, x.as_ptr(), n, o1.as_mut_ptr()),
            1 => respect_longitude_map(coef.as_ptr(), order, x.as_ptr(), n, o1.as_mut_ptr()),
            2 => respect_map_sigma(cov.as_ptr(), order, x.as_ptr(), n, o1.as_mut_ptr()),
            3 => respect_map_sigma_diag(coef.as_ptr(), order, x.as_ptr(), n, o1.as_mut_ptr()),
            4 => respect_map_difference(
                coef.as_ptr(),
                cov.as_ptr(),
                order,
                x.as_ptr(),
                n,
                o1.as_mut_ptr(),
                o2.as_mut_ptr(),
                o3.as_mut_ptr(),
            ),
            5 => respect_fourier_fit(
                x.as_ptr(),
                y.as_ptr(),
                s.as_ptr(),
                n,
                order,
                o1.as_mut_ptr(),
                o2.as_mut_ptr(),
                o3.as_mut_ptr(),
            ),
            6 => respect_select_order(
                x.as_ptr(),
                y.as_ptr(),
                s.as_ptr(),
                n,
                order,
                crit,
                best.as_mut_ptr(),
                o1.as_mut_ptr(),
                o2.as_mut_ptr(),
            ),
            7 => respect_stevenson2014_to_fourier(
                par.as_ptr(),
                sig.as_ptr(),
                p1,
                o1.as_mut_ptr(),
                o2.as_mut_ptr(),
            ),
            8 => respect_stevenson2017_to_fourier(
                par.as_ptr(),
                sig.as_ptr(),
                p1,
                p2,
                o1.as_mut_ptr(),
                o2.as_mut_ptr(),
            ),
            9 => {
                let k = (n / 2).max(1);
                let nwv = nw.max(1);
                let (f, fe) = (b.vec(k * nwv), b.vec(k * nwv));
                respect_resolve_spectra(
                    x.as_ptr(),
                    k.min(n),
                    f.as_ptr(),
                    fe.as_ptr(),
                    nwv,
                    order,
                    y.as_ptr(),
                    nout.min(n),
                    o1.as_mut_ptr(),
                    o2.as_mut_ptr(),
                )
            }
            10 => respect_map_minimum(coef.as_ptr(), order, o1.as_mut_ptr(), o2.as_mut_ptr()),
            11 | 12 => {
                // one wavelength's coefficients repeated nw times
                let c: Vec<f64> = (0..nw).flat_map(|_| coef.iter().copied()).collect();
                let v: Vec<f64> = (0..nw).flat_map(|_| cov.iter().copied()).collect();
                if which == 11 {
                    respect_montecarlo_map(
                        c.as_ptr(),
                        v.as_ptr(),
                        nw,
                        order,
                        x.as_ptr(),
                        nlon.min(n),
                        ndraw,
                        seed,
                        pct_in.as_ptr(),
                        npct,
                        scratch.as_mut_ptr(),
                        scratch.len(),
                        o1.as_mut_ptr(),
                        o2.as_mut_ptr(),
                        o3.as_mut_ptr(),
                    )
                } else {
                    respect_nonnegative_fraction(
                        c.as_ptr(),
                        v.as_ptr(),
                        nw,
                        order,
                        ndraw,
                        seed,
                        o1.as_mut_ptr(),
                    )
                }
            }
            13 | 14 => {
                let k = if which == 13 { 5 } else { 3 };
                let pp: Vec<f64> = (0..nw).flat_map(|_| par[..k].iter().copied()).collect();
                let ss: Vec<f64> = (0..nw).flat_map(|_| sig[..k].iter().copied()).collect();
                if which == 13 {
                    respect_montecarlo_map_stevenson2017(
                        pp.as_ptr(),
                        ss.as_ptr(),
                        nw,
                        p1,
                        p2,
                        x.as_ptr(),
                        nlon.min(n),
                        ndraw,
                        seed,
                        pct_in.as_ptr(),
                        npct,
                        scratch.as_mut_ptr(),
                        scratch.len(),
                        o1.as_mut_ptr(),
                        o2.as_mut_ptr(),
                        o3.as_mut_ptr(),
                    )
                } else {
                    respect_montecarlo_map_stevenson2014(
                        pp.as_ptr(),
                        ss.as_ptr(),
                        nw,
                        p1,
                        x.as_ptr(),
                        nlon.min(n),
                        ndraw,
                        seed,
                        pct_in.as_ptr(),
                        npct,
                        scratch.as_mut_ptr(),
                        scratch.len(),
                        o1.as_mut_ptr(),
                        o2.as_mut_ptr(),
                        o3.as_mut_ptr(),
                    )
                }
            }
            _ => respect_phase_curve(coef.as_ptr(), order, x.as_ptr(), n, o1.as_mut_ptr()),
        }
    };
    check("fourier", st, &[&o1, &o2, &o3]);
    if st != respect_status::RESPECT_OK {
        assert_eq!(best[0], usize::MAX, "best_order written on error");
    }
    if which <= 1 {
        check_nonfinite("map", st, &[&coef, &x]);
    }
    if which == 5 {
        check_nonfinite("fit", st, &[&x, &y, &s]);
    }
});
