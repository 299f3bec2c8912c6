//! The main job of respect: the synthetic experiment of Cubillos et al.
//! (2021, §4) in miniature, with no input files; or `--input FILE.csv` for
//! real phase-resolved spectra.
//!
//! Synthetic mode (default): a WASP-43b-like planet of 16 longitudinal slices
//! whose temperature profiles (Guillot 2010 / Line et al. 2013 form) peak at a
//! hot spot 25° east of the sub-stellar point; a parametric non-gray opacity
//! (a continuum plus Gaussian water-like bands at 1.15, 1.4, 1.85 and 2.7 µm
//! and a CO-like band at 4.6 µm, growing as p^0.3); intensities by the
//! linear-source scheme; disk integration over a 32 × 64 latitude–longitude
//! grid at 16 orbital phases (fast mode with 10 Gauss nodes in μ, checked
//! against the exact mode); R = 100 bins over 1.0–5.5 µm; JWST-like 60 ppm
//! error bars (no noise added, as in the paper); a weighted order-2 Fourier
//! fit per wavelength, inverted to longitudinally resolved spectra at the 16
//! sub-observer longitudes and compared with the true local spectrum of the
//! slice that faces the observer (a planet covered by that slice's column).
//!
//! Writes `<out>/respect_main.csv` and `<out>/respect_main.svg` (default
//! `out/`), and prints a table of distances from the local truth in σ.
//!
//! Run: `cargo run --release --example respect_main [-- --help]`
#![allow(clippy::needless_range_loop)]

mod csv;
mod plot;

use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::time::Instant;

use respect::{Angles, Column, ColumnSlices, DiskGrid, DiskMode, RtScheme};

const USAGE: &str = "\
usage: respect_main [--input FILE.csv] [--out DIR] [--grid NLATxNLON] [--resolution R]
                    [--order N] [--quick] [--no-exact]

  (no --input)      the paper's synthetic experiment in miniature (no input files)
  --input FILE.csv  real data: columns orbital_phase, wavelength_um, flux_ratio,
                    flux_ratio_err (e.g. ../shared/data/wasp43b/stevenson2017_disk_spectra.csv)
  --out DIR         output folder (default: out)
  --grid NLATxNLON  latitude x longitude grid of the synthetic planet (default 32x64)
  --resolution R    spectral resolving power of the synthetic spectra (default 100)
  --order N         Fourier order of the fits (default 2)
  --quick           reduced grid (16x32, R = 30) for a fast check
  --no-exact        skip the exact-mode disk integration (fast mode only)";

/// Options of one run.
#[derive(Debug, Clone)]
struct Config {
    input: Option<PathBuf>,
    out: PathBuf,
    grid: DiskGrid,
    resolution: f64,
    order: usize,
    exact: bool,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            input: None,
            out: PathBuf::from("out"),
            grid: respect::PAPER_GRID,
            resolution: 100.0,
            order: 2,
            exact: true,
        }
    }
}

fn parse_args(args: &[String]) -> Result<Config, String> {
    let mut c = Config::default();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut val = |name: &str| {
            it.next()
                .cloned()
                .ok_or_else(|| format!("{name} needs a value\n{USAGE}"))
        };
        match a.as_str() {
            "--input" => c.input = Some(PathBuf::from(val("--input")?)),
            "--out" => c.out = PathBuf::from(val("--out")?),
            "--grid" => {
                let v = val("--grid")?;
                let (a, b) = v
                    .split_once('x')
                    .ok_or(format!("--grid {v}: expected NLATxNLON"))?;
                let parse = |s: &str| {
                    s.parse::<usize>()
                        .map_err(|_| format!("--grid {v}: not a number"))
                };
                c.grid =
                    DiskGrid::new(parse(a)?, parse(b)?).map_err(|e| format!("--grid {v}: {e}"))?;
            }
            "--resolution" => {
                let v = val("--resolution")?;
                c.resolution = v
                    .parse()
                    .ok()
                    .filter(|r: &f64| *r >= 5.0 && *r <= 3000.0)
                    .ok_or(format!("--resolution {v}: expected 5..3000"))?;
            }
            "--order" => {
                let v = val("--order")?;
                c.order = v
                    .parse()
                    .ok()
                    .filter(|n| (1..=2).contains(n))
                    .ok_or(format!(
                        "--order {v}: expected 1 or 2 (odd orders >= 3 are in the nullspace)"
                    ))?;
            }
            "--quick" => {
                c.grid = DiskGrid { nlat: 16, nlon: 32 };
                c.resolution = 30.0;
            }
            "--no-exact" => c.exact = false,
            "-h" | "--help" => return Err(USAGE.to_string()),
            other => return Err(format!("unknown argument `{other}`\n{USAGE}")),
        }
    }
    Ok(c)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = parse_args(&args).and_then(|c| {
        if c.input.is_some() {
            real_data(&c)
        } else {
            synthetic(&c).map(|_| ())
        }
    });
    if let Err(e) = result {
        eprintln!("respect_main: {e}");
        std::process::exit(1);
    }
}

// --- the synthetic planet ---------------------------------------------------

const NSLICE: usize = 16;
const NLAYERS: usize = 61;
const HOTSPOT_EAST_DEG: f64 = 25.0;
const GRAVITY: f64 = 4.7e3; // cm s^-2, WASP-43b
const T_STAR: f64 = 4400.0; // K, WASP-43
const RP_RS: f64 = 0.1595;
const SIGMA_PPM: f64 = 60.0;
const TAU_MAX: f64 = 20.0;
const NNODES: usize = 10;

/// Longitude (radians, eastward from the sub-stellar point) at the centre of slice `s`.
fn slice_longitude(s: usize) -> f64 {
    -PI + 2.0 * PI * s as f64 / NSLICE as f64
}

/// Guillot parameters of slice `s`: the irradiation temperature peaks at the hot spot.
fn slice_params(s: usize) -> [f64; 6] {
    let hot = 0.5 * (1.0 + (slice_longitude(s) - HOTSPOT_EAST_DEG.to_radians()).cos());
    let t_irr = 750.0 + 1150.0 * hot.powf(1.5);
    [-5.5, -0.8, 0.0, 0.0, t_irr, 150.0]
}

/// Mass opacity (cm² g⁻¹) at wavelength `wl` (µm) and pressure `p` (bar).
fn opacity(wl: f64, p: f64) -> f64 {
    let band = |c: f64, w: f64, s: f64| s * (-0.5 * ((wl - c) / w).powi(2)).exp();
    let bands = band(1.15, 0.05, 0.3)
        + band(1.4, 0.07, 1.0)
        + band(1.85, 0.09, 1.5)
        + band(2.7, 0.15, 3.0)
        + band(4.6, 0.12, 1.2);
    (0.004 + 0.8 * bands) * (p / 0.1).powf(0.3)
}

/// The columns of every slice: τ and B `[nslice][nlayers][nwave]`, ideep `[nslice][nwave]`.
struct Planet {
    wl: Vec<f64>,
    wn: Vec<f64>,
    tau: Vec<f64>,
    bbody: Vec<f64>,
    ideep: Vec<i32>,
    temp: Vec<f64>,
}

impl Planet {
    fn build(resolution: f64) -> respect::Result<Planet> {
        let nwave = ((5.5f64 / 1.0).ln() * resolution).round() as usize;
        let wl: Vec<f64> = (0..nwave)
            .map(|i| 1.0 * (5.5f64 / 1.0).powf((i as f64 + 0.5) / nwave as f64))
            .collect();
        let wn: Vec<f64> = wl.iter().map(|w| 1e4 / w).collect();
        let pressure: Vec<f64> = (0..NLAYERS)
            .map(|i| 10f64.powf(-8.0 + 10.0 * i as f64 / (NLAYERS - 1) as f64))
            .collect();
        let n2 = NLAYERS * nwave;
        let mut planet = Planet {
            tau: vec![0.0; NSLICE * n2],
            bbody: vec![0.0; NSLICE * n2],
            ideep: vec![0; NSLICE * nwave],
            temp: vec![0.0; NSLICE * NLAYERS],
            wl,
            wn,
        };
        let mut kappa = vec![0.0; n2];
        for (l, &p) in pressure.iter().enumerate() {
            for (w, &x) in planet.wl.iter().enumerate() {
                kappa[l * nwave + w] = opacity(x, p);
            }
        }
        for s in 0..NSLICE {
            let t = &mut planet.temp[s * NLAYERS..(s + 1) * NLAYERS];
            respect::tp_guillot(&pressure, &slice_params(s), None, t)?;
            respect::planck_wn_2d(&planet.wn, t, &mut planet.bbody[s * n2..(s + 1) * n2])?;
            respect::optical_depth_pressure(
                &kappa,
                &pressure,
                &[GRAVITY],
                nwave,
                0,
                TAU_MAX,
                &mut planet.tau[s * n2..(s + 1) * n2],
                &mut planet.ideep[s * nwave..(s + 1) * nwave],
            )?;
        }
        Ok(planet)
    }

    fn nwave(&self) -> usize {
        self.wn.len()
    }

    fn column(&self, s: usize) -> Column<'_> {
        let (nw, n2) = (self.nwave(), NLAYERS * self.nwave());
        Column {
            tau: &self.tau[s * n2..(s + 1) * n2],
            bbody: &self.bbody[s * n2..(s + 1) * n2],
            nwave: nw,
            ideep: Some(&self.ideep[s * nw..(s + 1) * nw]),
            itop: 0,
        }
    }

    /// The 16 columns as disk-integration slices (linear-source intensities).
    fn slices(&self) -> respect::Result<ColumnSlices<'_>> {
        ColumnSlices::new(
            &self.tau,
            &self.bbody,
            Some(&self.ideep),
            NSLICE,
            self.nwave(),
            0,
            RtScheme::Linear,
        )
    }

    /// π B of the star at every wavelength.
    fn star_flux(&self) -> Vec<f64> {
        self.wn
            .iter()
            .map(|&w| PI * respect::planck_wn(w, T_STAR))
            .collect()
    }
}

/// What the synthetic experiment found, per phase (read by the tests).
#[cfg_attr(not(test), allow(dead_code))]
#[derive(Debug)]
struct Outcome {
    phase: Vec<f64>,
    /// RMS over wavelengths of (disk − local)/σ_data.
    disk_sigma: Vec<f64>,
    /// RMS over wavelengths of (resolved − local)/σ_resolved.
    resolved_sigma: Vec<f64>,
    fast_vs_exact: Option<f64>,
}

fn rms(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x * x, n + 1));
    (s / n.max(1) as f64).sqrt()
}

fn synthetic(c: &Config) -> Result<Outcome, String> {
    let start = Instant::now();
    let err = |e: respect::Error| e.to_string();
    let phase: Vec<f64> = (0..16).map(|i| i as f64 / 16.0).collect();
    let grid = c.grid;
    grid.cells_per_slice(NSLICE).map_err(|_| {
        format!(
            "--grid: the longitude count {} must be a multiple of {NSLICE}",
            grid.nlon
        )
    })?;

    eprintln!("[1/5] building {NSLICE} columns ({NLAYERS} layers) ...");
    let planet = Planet::build(c.resolution).map_err(err)?;
    let nw = planet.nwave();
    let (np, ns) = (phase.len(), NSLICE);
    let star = planet.star_flux();
    let to_ratio = |f: &mut [f64]| {
        for row in f.chunks_exact_mut(nw) {
            for (v, s) in row.iter_mut().zip(&star) {
                *v = *v / s * RP_RS * RP_RS;
            }
        }
    };

    eprintln!("[2/5] disk integration, fast mode ({NNODES} Gauss nodes in mu), {} x {} grid, {np} phases, {nw} wavelengths ...", grid.nlat, grid.nlon);
    let slices = planet.slices().map_err(err)?;
    let integrate = |mode: DiskMode| -> Result<(Vec<f64>, f64), String> {
        let t = Instant::now();
        let mut scratch =
            vec![0.0; respect::disk_flux_columns_scratch_len(&grid, ns, nw, np, mode)];
        let mut f = vec![0.0; np * nw];
        respect::disk_flux_columns(&grid, &slices, mode, &phase, &mut scratch, &mut f)
            .map_err(err)?;
        Ok((f, t.elapsed().as_secs_f64()))
    };
    let (mut disk, fast_time) = integrate(DiskMode::Nodes(NNODES))?;

    let mut fast_vs_exact = None;
    if c.exact {
        eprintln!("[3/5] disk integration, exact mode (intensity at every cell's mu) ...");
        let (exact, exact_time) = integrate(DiskMode::Exact)?;
        let d = disk
            .iter()
            .zip(&exact)
            .map(|(a, b)| ((a - b) / b).abs())
            .fold(0.0f64, f64::max);
        println!(
            "timing: exact {:.1} ms, fast {:.1} ms ({:.0}x faster); fast vs exact max relative difference {d:.2e}",
            exact_time * 1e3,
            fast_time * 1e3,
            exact_time / fast_time.max(1e-9)
        );
        fast_vs_exact = Some(d);
    } else {
        eprintln!("[3/5] exact mode skipped (--no-exact)");
        println!("timing: fast {:.1} ms", fast_time * 1e3);
    }
    to_ratio(&mut disk);
    let data_err = vec![SIGMA_PPM * 1e-6; np * nw];

    eprintln!(
        "[4/5] order-{} fits and longitudinally resolved spectra ...",
        c.order
    );
    let mut resolved = vec![0.0; np * nw];
    let mut resolved_err = vec![0.0; np * nw];
    respect::resolve_spectra(
        &phase,
        &disk,
        &data_err,
        nw,
        c.order,
        &phase,
        &mut resolved,
        &mut resolved_err,
    )
    .map_err(err)?;

    // local truth: the hemispheric flux of the slice facing the observer
    let mut local = vec![0.0; np * nw];
    for (ip, &p) in phase.iter().enumerate() {
        let phi = respect::sub_observer_longitude(p);
        let s = (((phi + PI) / (2.0 * PI) * ns as f64).round() as usize) % ns;
        respect::flux(
            &planet.column(s),
            Angles::GaussLegendre(16),
            RtScheme::Linear,
            &mut local[ip * nw..(ip + 1) * nw],
        )
        .map_err(err)?;
    }
    to_ratio(&mut local);

    let mut out = Outcome {
        phase: phase.clone(),
        disk_sigma: vec![],
        resolved_sigma: vec![],
        fast_vs_exact,
    };
    println!();
    println!("Distance from the local truth (RMS over {nw} wavelengths, in sigma):");
    println!(
        "{:>7} {:>10} {:>16} {:>14}",
        "phase", "lon (deg)", "disk-integrated", "resolved"
    );
    for ip in 0..np {
        let r = ip * nw..(ip + 1) * nw;
        let ds = rms(disk[r.clone()]
            .iter()
            .zip(&local[r.clone()])
            .zip(&data_err[r.clone()])
            .map(|((d, l), e)| (d - l) / e));
        let rs = rms(resolved[r.clone()]
            .iter()
            .zip(&local[r.clone()])
            .zip(&resolved_err[r])
            .map(|((d, l), e)| (d - l) / e));
        println!(
            "{:>7.4} {:>10.1} {:>16.2} {:>14.2}",
            phase[ip],
            respect::sub_observer_longitude(phase[ip]).to_degrees() + 0.0,
            ds,
            rs
        );
        out.disk_sigma.push(ds);
        out.resolved_sigma.push(rs);
    }

    eprintln!("[5/5] writing {} ...", c.out.display());
    let comment = format!(
        "respect main job, synthetic WASP-43b-like planet: {NSLICE} slices, hot spot {HOTSPOT_EAST_DEG} deg east,\n\
         {}x{} grid, R = {}, sigma = {SIGMA_PPM} ppm, order-{} fits. Columns: disk-integrated flux ratio and its error,\n\
         longitudinally resolved flux ratio and its error, true local flux ratio of the sub-observer slice.",
        grid.nlat, grid.nlon, c.resolution, c.order
    );
    let table = csv::format_columns(
        &comment,
        &phase,
        &planet.wl,
        &[
            ("disk", &disk),
            ("disk_err", &data_err),
            ("resolved", &resolved),
            ("resolved_err", &resolved_err),
            ("local", &local),
        ],
    );
    let plots = Plots {
        wl: &planet.wl,
        phase: &phase,
        disk: &disk,
        resolved: &resolved,
        resolved_err: &resolved_err,
        local: Some(&local),
        order: c.order,
        data: (&phase, &disk, &data_err),
    };
    write_outputs(
        &c.out,
        &table,
        &plots,
        "respect: synthetic WASP-43b-like planet",
    )?;
    println!(
        "\nwrote {}/respect_main.csv and {}/respect_main.svg in {:.2} s",
        c.out.display(),
        c.out.display(),
        start.elapsed().as_secs_f64()
    );
    Ok(out)
}

// --- real data ----------------------------------------------------------------

fn real_data(c: &Config) -> Result<(), String> {
    let path = c.input.as_ref().ok_or("no input")?;
    let data = csv::read(path)?;
    let (np, nw) = (data.phase.len(), data.wavelength.len());
    eprintln!(
        "read {np} phases x {nw} wavelengths from {}",
        path.display()
    );
    let out_phase: Vec<f64> = (0..16).map(|i| i as f64 / 16.0).collect();
    let mut resolved = vec![0.0; out_phase.len() * nw];
    let mut resolved_err = vec![0.0; out_phase.len() * nw];
    respect::resolve_spectra(
        &data.phase,
        &data.flux,
        &data.err,
        nw,
        c.order,
        &out_phase,
        &mut resolved,
        &mut resolved_err,
    )
    .map_err(|e| format!("{}: cannot resolve the spectra: {e}", path.display()))?;
    // the disk spectra at the output phases, from the same fits
    let mut disk = vec![0.0; out_phase.len() * nw];
    let mut disk_err = vec![0.0; out_phase.len() * nw];
    let xi: Vec<f64> = out_phase.iter().map(|&p| respect::phase_angle(p)).collect();
    for iw in 0..nw {
        let y: Vec<f64> = (0..np).map(|ip| data.flux[ip * nw + iw]).collect();
        let s: Vec<f64> = (0..np).map(|ip| data.err[ip * nw + iw]).collect();
        let x: Vec<f64> = data
            .phase
            .iter()
            .map(|&p| respect::phase_angle(p))
            .collect();
        let fit = respect::fourier_fit(&x, &y, &s, c.order)
            .map_err(|e| format!("fit at {} um: {e}", data.wavelength[iw]))?;
        let (mut f, mut fe) = (vec![0.0; xi.len()], vec![0.0; xi.len()]);
        respect::phase_curve(fit.coef(), c.order, &xi, &mut f).map_err(|e| e.to_string())?;
        respect::phase_curve_sigma_cov(fit.cov(), c.order, &xi, &mut fe)
            .map_err(|e| e.to_string())?;
        for ip in 0..xi.len() {
            disk[ip * nw + iw] = f[ip];
            disk_err[ip * nw + iw] = fe[ip];
        }
    }
    let comment = format!(
        "respect main job on {}: order-{} fits; disk-integrated model and longitudinally resolved spectra at 16 phases",
        path.display(),
        c.order
    );
    let table = csv::format_columns(
        &comment,
        &out_phase,
        &data.wavelength,
        &[
            ("disk_model", &disk),
            ("disk_model_err", &disk_err),
            ("resolved", &resolved),
            ("resolved_err", &resolved_err),
        ],
    );
    println!(
        "{:>7} {:>10} {:>16} {:>14}",
        "phase", "lon (deg)", "mean resolved", "mean sigma"
    );
    for (ip, p) in out_phase.iter().enumerate() {
        let r = &resolved[ip * nw..(ip + 1) * nw];
        let e = &resolved_err[ip * nw..(ip + 1) * nw];
        println!(
            "{p:>7.4} {:>10.1} {:>16.3e} {:>14.3e}",
            respect::sub_observer_longitude(*p).to_degrees(),
            r.iter().sum::<f64>() / nw as f64,
            e.iter().sum::<f64>() / nw as f64
        );
    }
    let plots = Plots {
        wl: &data.wavelength,
        phase: &out_phase,
        disk: &disk,
        resolved: &resolved,
        resolved_err: &resolved_err,
        local: None,
        order: c.order,
        data: (&data.phase, &data.flux, &data.err),
    };
    write_outputs(
        &c.out,
        &table,
        &plots,
        &format!(
            "respect: {}",
            path.file_name()
                .map(|s| s.to_string_lossy())
                .unwrap_or_default()
        ),
    )?;
    println!(
        "wrote {}/respect_main.csv and {}/respect_main.svg",
        c.out.display(),
        c.out.display()
    );
    Ok(())
}

// --- output -------------------------------------------------------------------

struct Plots<'a> {
    wl: &'a [f64],
    phase: &'a [f64],
    disk: &'a [f64],
    resolved: &'a [f64],
    resolved_err: &'a [f64],
    local: Option<&'a [f64]>,
    order: usize,
    /// The observed (or simulated) disk-integrated data for the phase-curve panels.
    data: (&'a [f64], &'a [f64], &'a [f64]),
}

/// Writes the CSV and the SVG, each through a temporary file renamed into
/// place: nothing partial is left on failure.
fn write_outputs(dir: &Path, table: &str, p: &Plots, title: &str) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let nw = p.wl.len();
    let row = |v: &'static str, ip: usize| -> &[f64] {
        let src = match v {
            "disk" => p.disk,
            "resolved" => p.resolved,
            "err" => p.resolved_err,
            _ => p.local.unwrap_or(p.disk),
        };
        &src[ip * nw..(ip + 1) * nw]
    };
    let nearest_phase = |q: f64| {
        (0..p.phase.len())
            .min_by(|&a, &b| (p.phase[a] - q).abs().total_cmp(&(p.phase[b] - q).abs()))
            .unwrap_or(0)
    };
    let spectra: Vec<plot::SpectrumPanel> = [0.25, 0.5, 0.75]
        .iter()
        .map(|&q| {
            let ip = nearest_phase(q);
            plot::SpectrumPanel {
                title: format!(
                    "phase {:.3} (lon {:.0}°)",
                    p.phase[ip],
                    respect::sub_observer_longitude(p.phase[ip]).to_degrees() + 0.0
                ),
                wavelength: p.wl,
                disk: row("disk", ip),
                resolved: row("resolved", ip),
                resolved_err: row("err", ip),
                local: p.local.map(|_| row("local", ip)),
            }
        })
        .collect();
    let mut curves = Vec::new();
    for target in [1.4, 4.5] {
        let iw = (0..nw)
            .min_by(|&a, &b| {
                (p.wl[a] - target)
                    .abs()
                    .total_cmp(&(p.wl[b] - target).abs())
            })
            .unwrap_or(0);
        let (dphase, dflux, derr) = p.data;
        let flux: Vec<f64> = (0..dphase.len()).map(|ip| dflux[ip * nw + iw]).collect();
        let err: Vec<f64> = (0..dphase.len()).map(|ip| derr[ip * nw + iw]).collect();
        let xi: Vec<f64> = dphase.iter().map(|&q| respect::phase_angle(q)).collect();
        let fit = respect::fourier_fit(&xi, &flux, &err, p.order).map_err(|e| e.to_string())?;
        let model_phase: Vec<f64> = (0..=200).map(|i| i as f64 / 200.0).collect();
        let mx: Vec<f64> = model_phase
            .iter()
            .map(|&q| respect::phase_angle(q))
            .collect();
        let mut model = vec![0.0; mx.len()];
        respect::phase_curve(fit.coef(), p.order, &mx, &mut model).map_err(|e| e.to_string())?;
        curves.push(plot::CurvePanel {
            title: format!("phase curve at {:.3} µm", p.wl[iw]),
            phase: dphase.to_vec(),
            flux,
            err,
            model_phase,
            model,
        });
    }
    let svg = dir.join("respect_main.svg");
    let tmp = dir.join("respect_main.svg.partial");
    plot::draw(&tmp, title, &spectra, &curves).map_err(|e| format!("{}: {e}", tmp.display()))?;
    csv::write_atomic(&dir.join("respect_main.csv"), table)?;
    std::fs::rename(&tmp, &svg).map_err(|e| format!("{}: {e}", svg.display()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's qualitative result on a reduced grid: near quadrature and
    /// at the hot spot the resolved spectra are closer to the local truth
    /// than the disk-integrated ones; the fast mode is within 1e-4 of exact.
    #[test]
    fn reduced_run_shows_the_papers_claim() {
        let dir = std::env::temp_dir().join(format!("respect-main-test-{}", std::process::id()));
        let c = Config {
            out: dir.clone(),
            ..parse_args(&["--quick".to_string()]).unwrap()
        };
        let o = synthetic(&c).unwrap();
        assert!(
            o.fast_vs_exact.unwrap() < 1e-4,
            "fast vs exact {:?}",
            o.fast_vs_exact
        );
        let at = |q: f64| o.phase.iter().position(|&p| (p - q).abs() < 1e-12).unwrap();
        // quadratures and the hot spot (25° east faces the observer near phase 0.43)
        for q in [0.25, 0.75, 0.4375, 0.5] {
            let i = at(q);
            assert!(
                o.resolved_sigma[i] < o.disk_sigma[i],
                "phase {q}: resolved {} vs disk {}",
                o.resolved_sigma[i],
                o.disk_sigma[i]
            );
        }
        assert!(dir.join("respect_main.csv").exists() && dir.join("respect_main.svg").exists());
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn bad_arguments_are_reported() {
        assert!(parse_args(&["--grid".into(), "32y64".into()]).is_err());
        assert!(parse_args(&["--order".into(), "3".into()]).is_err());
        assert!(parse_args(&["--bogus".into()]).is_err());
        let c = Config {
            grid: DiskGrid { nlat: 8, nlon: 20 },
            exact: false,
            ..Config::default()
        };
        assert!(synthetic(&c).unwrap_err().contains("multiple of 16"));
    }

    #[test]
    fn malformed_input_writes_nothing() {
        let dir = std::env::temp_dir().join(format!("respect-main-bad-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let input = dir.join("bad.csv");
        std::fs::write(&input, "orbital_phase,wavelength_um,flux_ratio,flux_ratio_err\n0.1,1.0,1e-4,1e-5\n0.2,1.0,oops,1e-5\n").unwrap();
        let out = dir.join("out");
        let c = Config {
            input: Some(input),
            out: out.clone(),
            ..Config::default()
        };
        let e = real_data(&c).unwrap_err();
        assert!(e.contains("bad.csv:3:"), "{e}");
        assert!(!out.exists(), "output folder written on failure");
        std::fs::remove_dir_all(&dir).ok();
    }
}
