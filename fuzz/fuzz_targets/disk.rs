//! Disk weights and node-mode disk flux on arbitrary grids, nodes, phases.
#![no_main]
use libfuzzer_sys::fuzz_target;
use respect::ffi::*;
use respect_fuzz::{check, check_nonfinite, out, Bytes};

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    let which = b.u8() % 3;
    let (nlat, nlon, nslice) = (b.len(12), b.len(24), b.len(8));
    let (nnode, nphase, nwave) = (b.len(6), b.len(4), b.len(3));
    let nodes = b.vec(nnode);
    let phase = b.vec(nphase);
    let inodes = b.vec(nslice * nnode * nwave);
    let st;
    if which == 0 {
        let mut o = out(nphase * nslice * nnode);
        st = unsafe {
            respect_disk_weights(
                nlat,
                nlon,
                nslice,
                nodes.as_ptr(),
                nnode,
                phase.as_ptr(),
                nphase,
                o.as_mut_ptr(),
            )
        };
        check("disk_weights", st, &[&o]);
    } else if which == 2 {
        // column slices: tau/bbody [nslice][nlayers][nwave]
        let (nl, itop, scheme) = (b.len(5), b.len(5), b.i32());
        let tau: Vec<f64> = (0..nslice * nl * nwave)
            .map(|i| {
                if b.u8() % 8 == 0 {
                    b.f64()
                } else {
                    (i % (nl * nwave.max(1)).max(1)) as f64
                }
            })
            .collect();
        let bb = b.vec(nslice * nl * nwave);
        let need = respect_disk_flux_scratch_len(nlat, nlon, nslice, nwave, nphase, nnode);
        let ns = if b.u8() % 4 == 0 { b.len(64) } else { need };
        if ns > 1 << 16 {
            return;
        }
        let mut scratch = out(ns);
        let mut o = out(nphase * nwave);
        st = unsafe {
            respect_disk_flux(
                nlat,
                nlon,
                nslice,
                tau.as_ptr(),
                bb.as_ptr(),
                nl,
                nwave,
                std::ptr::null(),
                itop,
                scheme,
                nnode,
                phase.as_ptr(),
                nphase,
                scratch.as_mut_ptr(),
                ns,
                o.as_mut_ptr(),
            )
        };
        check("disk_flux", st, &[&o]);
    } else {
        let mut o = out(nphase * nwave);
        st = unsafe {
            respect_disk_flux_nodes(
                nlat,
                nlon,
                nslice,
                nodes.as_ptr(),
                nnode,
                inodes.as_ptr(),
                nwave,
                phase.as_ptr(),
                nphase,
                o.as_mut_ptr(),
            )
        };
        check("disk_flux_nodes", st, &[&o]);
    }
    if which == 2 {
        // respect_disk_flux has no node array (Gauss nodes from nnode)
        check_nonfinite("disk_flux", st, &[&phase]);
    } else {
        check_nonfinite("disk", st, &[&nodes, &phase]);
    }
});
