// Quick start (Rust): a Guillot profile, its Planck source and the flux of
// one gray column. Included verbatim in README.md ## Embedding; run by tests/readme.
use respect::{flux_e3, optical_depth_pressure, planck_wn_2d, tp_guillot, Column};

fn main() -> respect::Result<()> {
    const NL: usize = 41;
    const NW: usize = 3;
    let mut p = [0.0; NL];
    for (i, v) in p.iter_mut().enumerate() {
        *v = 10f64.powf(-6.0 + 8.0 * i as f64 / (NL - 1) as f64); // bar
    }
    let wn = [1000.0, 2000.0, 4000.0]; // cm-1
    let mut temp = [0.0; NL];
    tp_guillot(&p, &[-4.5, -0.8, -0.8, 0.5, 1500.0, 100.0], None, &mut temp)?;

    let mut bbody = [0.0; NL * NW];
    planck_wn_2d(&wn, &temp, &mut bbody)?;
    let kappa = [0.01; NL * NW]; // cm2 g-1
    let (mut tau, mut ideep) = ([0.0; NL * NW], [0i32; NW]);
    optical_depth_pressure(
        &kappa,
        &p,
        &[2187.0],
        NW,
        0,
        f64::INFINITY,
        &mut tau,
        &mut ideep,
    )?;

    let mut flux = [0.0; NW];
    flux_e3(&Column::new(&tau, &bbody, NW), &mut flux)?;
    let (t0, t1) = (temp[0], temp[NL - 1]);
    println!("T = {t0:.1} .. {t1:.1} K, F = {flux:?} erg s-1 cm-2 cm");
    assert!(flux.iter().all(|f| f.is_finite() && *f > 0.0));
    Ok(())
}
