//! Real data: the ReSpect pipeline on the WASP-43b HST+Spitzer phase spectra
//! of Stevenson et al. (2017) reproduces the resolved spectra published with
//! Cubillos et al. (2021).
use super::common;
use respect::resolve_spectra;
use std::path::Path;

/// (phases, wavelengths, values [phase][wave], errors) of a compendium CSV.
fn load(path: &Path) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
    let (header, rows) = common::read_csv(path);
    assert_eq!(
        header,
        [
            "orbital_phase",
            "wavelength_um",
            "flux_ratio",
            "flux_ratio_err"
        ]
    );
    let num: Vec<Vec<f64>> = rows
        .iter()
        .map(|r| r.iter().map(|v| v.parse().unwrap()).collect())
        .collect();
    let mut phases: Vec<f64> = num.iter().map(|r| r[0]).collect();
    phases.dedup();
    let nw = num.len() / phases.len();
    let waves: Vec<f64> = num[..nw].iter().map(|r| r[1]).collect();
    for (i, r) in num.iter().enumerate() {
        assert_eq!(r[0], phases[i / nw]);
        assert_eq!(r[1], waves[i % nw]);
    }
    (
        phases,
        waves,
        num.iter().map(|r| r[2]).collect(),
        num.iter().map(|r| r[3]).collect(),
    )
}

fn resolve(dir: &Path, out_phase: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let (ph, wl, f, e) = load(&dir.join("stevenson2017_disk_spectra.csv"));
    assert_eq!((ph.len(), wl.len()), (15, 17));
    let n = out_phase.len() * wl.len();
    let (mut r, mut re) = (vec![0.0; n], vec![0.0; n]);
    resolve_spectra(&ph, &f, &e, wl.len(), 2, out_phase, &mut r, &mut re).unwrap();
    (wl, r, re)
}

#[test]
fn reproduces_published_resolved_spectra() {
    let Some(dir) = common::wasp43b_dir() else {
        return;
    };
    let (pp, pw, pv, pe) = load(&dir.join("respect2021_resolved_spectra.csv"));
    assert_eq!((pp.len(), pw.len()), (16, 17));
    let (wl, r, re) = resolve(&dir, &pp);
    assert_eq!(wl, pw);
    let mut worst = 0.0f64;
    let mut ratio = (f64::INFINITY, 0.0f64);
    for i in 0..pv.len() {
        let z = (r[i] - pv[i]).abs() / pe[i];
        worst = worst.max(z);
        ratio = (ratio.0.min(re[i] / pe[i]), ratio.1.max(re[i] / pe[i]));
        assert!(
            z <= 1.0,
            "phase {} wl {}: {:e} vs published {:e} ± {:e}",
            pp[i / 17],
            wl[i % 17],
            r[i],
            pv[i],
            pe[i]
        );
    }
    eprintln!(
        "WASP-43b: 272 resolved points within {worst:.3} published sigma; our sigma / published sigma in [{:.2}, {:.2}]",
        ratio.0, ratio.1
    );
}

#[test]
fn the_data_pin_the_longitude_convention() {
    // φ = +2π(p − 0.5) (equivalently, +D_k in the map) is what resolving at
    // phase 1 − p gives: the published spectra rule it out.
    let Some(dir) = common::wasp43b_dir() else {
        return;
    };
    let (pp, _, pv, pe) = load(&dir.join("respect2021_resolved_spectra.csv"));
    let flipped: Vec<f64> = pp.iter().map(|p| 1.0 - p).collect();
    let (_, r, _) = resolve(&dir, &flipped);
    let off = (0..pv.len())
        .filter(|&i| (r[i] - pv[i]).abs() > pe[i])
        .count();
    eprintln!("mirrored longitude convention: {off} of 272 points off by > 1 published sigma");
    assert!(off > 50, "{off}");
}

#[test]
fn three_phase_release() {
    // respect2021_resolved_3phase.csv was derived from the published fits of
    // Stevenson et al. 2017 (HST) and Mendonca et al. 2018 (Spitzer). The HST
    // disk spectra at 0.25/0.5/0.75 in stevenson_mendonca_disk_3phase.csv are
    // identical to ours, so the 15 HST wavelengths are reproducible from the
    // 15-phase fit; the Spitzer values come from the Mendonca et al.
    // reanalysis, whose phase-curve parameters are not in the data folder
    // (3 phases cannot constrain an order-2 fit), so they are only reported.
    let Some(dir) = common::wasp43b_dir() else {
        return;
    };
    let (pp, pw, pv, pe) = load(&dir.join("respect2021_resolved_3phase.csv"));
    let (dp, _, dv, _) = load(&dir.join("stevenson_mendonca_disk_3phase.csv"));
    let (sp, _, sv, _) = load(&dir.join("stevenson2017_disk_spectra.csv"));
    assert_eq!(pp, [0.25, 0.5, 0.75]);
    for (ip, p) in dp.iter().enumerate() {
        let is = sp.iter().position(|q| q == p).unwrap();
        for w in 0..15 {
            assert_eq!(
                dv[ip * 17 + w],
                sv[is * 17 + w],
                "HST disk spectra differ at phase {p}"
            );
        }
    }
    let (wl, r, _) = resolve(&dir, &pp);
    assert_eq!(wl, pw);
    let mut worst = 0.0f64;
    for ip in 0..3 {
        for w in 0..17 {
            let i = ip * 17 + w;
            let z = (r[i] - pv[i]).abs() / pe[i];
            if w < 15 {
                worst = worst.max(z);
                assert!(
                    z <= 1.0,
                    "phase {} wl {}: {:e} vs {:e} ± {:e}",
                    pp[ip],
                    wl[w],
                    r[i],
                    pv[i],
                    pe[i]
                );
            } else {
                eprintln!(
                    "3-phase release, Spitzer {} um at phase {}: ours (Stevenson 2017 data) {:.3e}, published (Mendonca 2018) {:.3e} ± {:.1e}",
                    wl[w], pp[ip], r[i], pv[i], pe[i]
                );
            }
        }
    }
    eprintln!("3-phase release: 45 HST points within {worst:.3} published sigma");
}
