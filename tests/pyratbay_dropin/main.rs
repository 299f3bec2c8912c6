//! The Pyrat Bay drop-in (python/respect_pyratbay.py) against Pyrat Bay 2.1.2
//! itself: a small plane-parallel emission forward model written with Pyrat
//! Bay's own calls (Guillot and Madhu profiles, `blackbody_wn_2D`,
//! `plane_parallel_rt` -> `_trapezoid.intensity`, the raygrid quadrature) run
//! natively and with the drop-ins patched in (tests/pyratbay_dropin/dropin.py).
//!
//! - profiles and intensity patched, Pyrat Bay's Planck: spectra equal to
//!   1e-10 relative (measured: 4.4e-16);
//! - everything patched: the spectra differ only by the Planck constants
//!   (respect CODATA 2018, Pyrat Bay 2.1.2 CODATA 1986: h = 6.6260755e-27,
//!   k = 1.380658e-16). The measured offset (-9.5e-6 .. -5.9e-5 on this
//!   column) must lie within the smallest and largest B ratio of the
//!   column's layers at each wavenumber (the trapezoid intensity is a
//!   positive combination of the layers' B), and the B ratio itself must
//!   follow (h18/h86) expm1(x86)/expm1(x18) to 1e-10.
//!
//! Runs with `RESPECT_PYTHON` = a Python with pyratbay (required in CI through
//! `RESPECT_REQUIRE_PYRATBAY=1`); the shared library is built for the test.

#[path = "../common/mod.rs"]
mod common;

use std::path::PathBuf;
use std::process::Command;

/// librespect.so built with the same command as capi/tests/ffi.rs (its own
/// target directory, shared with that test, so the build is done once).
fn shared_library() -> PathBuf {
    let target = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("capi-build");
    let release = !cfg!(debug_assertions);
    let mut cmd = Command::new(env!("CARGO"));
    cmd.args(["build", "--quiet", "-p", "respect-capi", "--lib"])
        .arg("--manifest-path")
        .arg(common::root().join("Cargo.toml"))
        .env("CARGO_TARGET_DIR", &target);
    if release {
        cmd.arg("--release");
    }
    let status = cmd.status().expect("cannot run cargo");
    assert!(status.success(), "building respect-capi failed");
    let so = target
        .join(if release { "release" } else { "debug" })
        .join("librespect.so");
    assert!(so.exists(), "{} not built", so.display());
    so
}

#[test]
fn pyratbay_emission_spectrum_with_dropins() {
    let Some(py) = common::pyratbay_python() else {
        return;
    };
    let lib = shared_library();
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("pyratbay_dropin");
    std::fs::create_dir_all(&dir).unwrap();
    let script = common::root().join("tests/pyratbay_dropin/dropin.py");
    let out = Command::new(&py)
        .arg(&script)
        .arg(&dir)
        .env("RESPECT_LIB", &lib)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{} failed:\n{}",
        script.display(),
        String::from_utf8_lossy(&out.stderr)
    );

    let c = &common::read_table(&dir.join("components.txt"))[0];
    let (t_guillot, t_madhu, t_bad, i_rel, planck_formula, mask, off_rj, off_1000) =
        (c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]);
    println!(
        "temperature: Guillot {t_guillot:.2e}, Madhu {t_madhu:.2e}; intensity {i_rel:.2e}; \
         Planck ratio formula {planck_formula:.2e}; Planck offset (respect/Pyrat Bay - 1): \
         Rayleigh-Jeans {off_rj:.4e}, 1000 cm-1 and 100 K {off_1000:.4e}"
    );
    assert!(
        t_guillot < 1e-12,
        "Guillot temperatures differ by {t_guillot:e}"
    );
    assert!(t_madhu < 1e-12, "Madhu temperatures differ by {t_madhu:e}");
    assert_eq!(t_bad, 0.0, "Madhu p1 > p3 must give zeros as Pyrat Bay");
    assert!(i_rel < 1e-12, "intensity differs by {i_rel:e}");
    assert!(planck_formula < 1e-10, "{planck_formula:e}");
    assert_eq!(mask, 0.0, "blackbody_wn_2D(last=...) wrote other rows");
    // k86/k18 - 1 in the Rayleigh-Jeans limit
    assert!(
        (off_rj - (1.380649 / 1.380658 - 1.0)).abs() < 1e-9,
        "{off_rj:e}"
    );
    assert!(off_1000 < -8e-5 && off_1000 > -8.6e-5, "{off_1000:e}");

    for profile in ["guillot", "madhu"] {
        let rows = common::read_table(&dir.join(format!("spectra_{profile}.txt")));
        assert_eq!(rows.len(), 300);
        let (mut same, mut lo, mut hi) = (0.0f64, f64::INFINITY, f64::NEG_INFINITY);
        for r in &rows {
            let (f_pb, f_same, f_all, rmin, rmax) = (r[1], r[2], r[3], r[4], r[5]);
            assert!(f_pb > 0.0);
            same = same.max(common::rel(f_same, f_pb));
            let off = f_all / f_pb - 1.0;
            lo = lo.min(off);
            hi = hi.max(off);
            assert!(
                off >= rmin - 1.0 - 1e-12 && off <= rmax - 1.0 + 1e-12,
                "{profile} wn {}: offset {off:e} outside the layers' Planck ratios [{:e}, {:e}]",
                r[0],
                rmin - 1.0,
                rmax - 1.0
            );
        }
        println!(
            "{profile}: spectrum with Pyrat Bay's Planck: max rel. diff {same:.2e}; \
             all drop-ins (CODATA 2018 Planck): offset {lo:.3e} .. {hi:.3e}"
        );
        assert!(same < 1e-10, "{profile}: spectrum differs by {same:e}");
        assert!(hi < 0.0 && lo > -1e-3, "{profile}: offset {lo:e} .. {hi:e}");
    }
}
