//! The main job's SVG figure (plotters, SVG backend only): spectra at three
//! phases (disk-integrated, longitudinally resolved ± 1σ, and the local truth
//! when known) and the phase curves at two wavelengths with their fits.

use plotters::prelude::*;
use std::path::Path;

/// One spectrum panel.
pub struct SpectrumPanel<'a> {
    pub title: String,
    pub wavelength: &'a [f64],
    pub disk: &'a [f64],
    pub resolved: &'a [f64],
    pub resolved_err: &'a [f64],
    pub local: Option<&'a [f64]>,
}

/// One phase-curve panel: data points with errors and a dense model curve.
pub struct CurvePanel {
    pub title: String,
    pub phase: Vec<f64>,
    pub flux: Vec<f64>,
    pub err: Vec<f64>,
    pub model_phase: Vec<f64>,
    pub model: Vec<f64>,
}

fn range(vals: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = vals
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    let pad = 0.08 * (hi - lo).max(1e-12);
    (lo - pad, hi + pad)
}

const PPM: f64 = 1e6;

type DrawResult = Result<(), Box<dyn std::error::Error>>;

fn spectrum<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    p: &SpectrumPanel,
) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let all = p.disk.iter().chain(p.local.unwrap_or(&[])).copied().chain(
        p.resolved
            .iter()
            .zip(p.resolved_err)
            .flat_map(|(r, e)| [r - e, r + e]),
    );
    let (lo, hi) = range(all.map(|v| v * PPM));
    let (w0, w1) = range(p.wavelength.iter().copied());
    let mut chart = ChartBuilder::on(area)
        .caption(&p.title, ("sans-serif", 16))
        .margin(8)
        .x_label_area_size(32)
        .y_label_area_size(56)
        .build_cartesian_2d(w0..w1, lo..hi)?;
    chart
        .configure_mesh()
        .x_desc("wavelength (µm)")
        .y_desc("Fp/Fs (ppm)")
        .draw()?;
    let xy = |v: &[f64]| {
        p.wavelength
            .iter()
            .zip(v)
            .map(|(&w, &f)| (w, f * PPM))
            .collect::<Vec<_>>()
    };
    chart
        .draw_series(LineSeries::new(xy(p.disk), BLUE.stroke_width(2)))?
        .label("disk-integrated")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLUE));
    chart.draw_series(p.wavelength.iter().zip(p.resolved).zip(p.resolved_err).map(
        |((&w, &r), &e)| {
            ErrorBar::new_vertical(w, (r - e) * PPM, r * PPM, (r + e) * PPM, RED.filled(), 3)
        },
    ))?;
    chart
        .draw_series(LineSeries::new(xy(p.resolved), RED.stroke_width(2)))?
        .label("resolved ± 1σ")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], RED));
    if let Some(local) = p.local {
        chart
            .draw_series(LineSeries::new(xy(local), BLACK.stroke_width(1)))?
            .label("local truth")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLACK));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

fn curve<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    c: &CurvePanel,
) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let all = c
        .flux
        .iter()
        .zip(&c.err)
        .flat_map(|(f, e)| [f - e, f + e])
        .chain(c.model.iter().copied());
    let (lo, hi) = range(all.map(|v| v * PPM));
    let mut chart = ChartBuilder::on(area)
        .caption(&c.title, ("sans-serif", 16))
        .margin(8)
        .x_label_area_size(32)
        .y_label_area_size(56)
        .build_cartesian_2d(0f64..1f64, lo..hi)?;
    chart
        .configure_mesh()
        .x_desc("orbital phase")
        .y_desc("Fp/Fs (ppm)")
        .draw()?;
    chart
        .draw_series(
            c.phase
                .iter()
                .zip(&c.flux)
                .zip(&c.err)
                .map(|((&p, &f), &e)| {
                    ErrorBar::new_vertical(
                        p,
                        (f - e) * PPM,
                        f * PPM,
                        (f + e) * PPM,
                        BLUE.filled(),
                        4,
                    )
                }),
        )?
        .label("disk-integrated ± 1σ")
        .legend(|(x, y)| Circle::new((x + 8, y), 3, BLUE.filled()));
    chart
        .draw_series(LineSeries::new(
            c.model_phase
                .iter()
                .zip(&c.model)
                .map(|(&p, &f)| (p, f * PPM)),
            RED.stroke_width(2),
        ))?
        .label("order-2 fit")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], RED));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

/// Draws up to three spectrum panels (top row) and two phase-curve panels
/// (bottom row) into an SVG file.
pub fn draw(
    path: &Path,
    title: &str,
    spectra: &[SpectrumPanel],
    curves: &[CurvePanel],
) -> DrawResult {
    let root = SVGBackend::new(path, (1500, 900)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(title, ("sans-serif", 22))?;
    let (top, bottom) = root.split_vertically(450);
    for (area, p) in top.split_evenly((1, 3)).iter().zip(spectra) {
        spectrum(area, p)?;
    }
    for (area, c) in bottom.split_evenly((1, 2)).iter().zip(curves) {
        curve(area, c)?;
    }
    root.present()?;
    Ok(())
}
