//! Reading and writing the phase-resolved spectra CSV of the main job:
//! columns `orbital_phase, wavelength_um, flux_ratio, flux_ratio_err` (any
//! order, named in a header line; `#` lines are comments), like
//! `../shared/data/wasp43b/stevenson2017_disk_spectra.csv`.

use std::fmt::Write as _;
use std::path::Path;

/// Spectra on a full (phase × wavelength) grid.
#[derive(Debug, Clone)]
pub struct PhaseSpectra {
    /// Orbital phases (fractions), increasing.
    pub phase: Vec<f64>,
    /// Wavelengths (µm), increasing.
    pub wavelength: Vec<f64>,
    /// `[nphase][nwave]` flux ratios.
    pub flux: Vec<f64>,
    /// `[nphase][nwave]` 1σ uncertainties.
    pub err: Vec<f64>,
}

const COLUMNS: [&str; 4] = [
    "orbital_phase",
    "wavelength_um",
    "flux_ratio",
    "flux_ratio_err",
];

/// Parses the CSV text; errors name the file and line.
pub fn parse(name: &str, text: &str) -> Result<PhaseSpectra, String> {
    let mut idx: Option<[usize; 4]> = None;
    let mut rows: Vec<(usize, [f64; 4])> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let lineno = i + 1;
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let Some(cols) = idx else {
            let mut found = [0; 4];
            for (k, want) in COLUMNS.iter().enumerate() {
                found[k] = fields.iter().position(|f| f == want).ok_or_else(|| {
                    format!("{name}:{lineno}: header lacks column `{want}` (have: {line})")
                })?;
            }
            idx = Some(found);
            continue;
        };
        let mut v = [0.0; 4];
        for (k, &c) in cols.iter().enumerate() {
            let f = fields.get(c).ok_or_else(|| {
                format!(
                    "{name}:{lineno}: expected at least {} fields, found {}",
                    c + 1,
                    fields.len()
                )
            })?;
            v[k] = f
                .parse::<f64>()
                .map_err(|_| format!("{name}:{lineno}: `{f}` is not a number ({})", COLUMNS[k]))?;
            if !v[k].is_finite() {
                return Err(format!("{name}:{lineno}: {} is not finite", COLUMNS[k]));
            }
        }
        if !(0.0..1.0).contains(&v[0]) {
            return Err(format!(
                "{name}:{lineno}: orbital_phase {} outside [0, 1)",
                v[0]
            ));
        }
        if v[1] <= 0.0 {
            return Err(format!(
                "{name}:{lineno}: wavelength_um {} must be positive",
                v[1]
            ));
        }
        if v[3] <= 0.0 {
            return Err(format!(
                "{name}:{lineno}: flux_ratio_err {} must be positive",
                v[3]
            ));
        }
        rows.push((lineno, v));
    }
    if idx.is_none() {
        return Err(format!("{name}: no header line"));
    }
    if rows.is_empty() {
        return Err(format!("{name}: no data rows"));
    }
    let mut phase: Vec<f64> = rows.iter().map(|r| r.1[0]).collect();
    let mut wavelength: Vec<f64> = rows.iter().map(|r| r.1[1]).collect();
    for v in [&mut phase, &mut wavelength] {
        v.sort_by(f64::total_cmp);
        v.dedup();
    }
    let (np, nw) = (phase.len(), wavelength.len());
    let mut flux = vec![f64::NAN; np * nw];
    let mut err = vec![f64::NAN; np * nw];
    for (lineno, v) in &rows {
        let ip = phase.iter().position(|&p| p == v[0]).unwrap_or(0);
        let iw = wavelength.iter().position(|&w| w == v[1]).unwrap_or(0);
        let k = ip * nw + iw;
        if !flux[k].is_nan() {
            return Err(format!(
                "{name}:{lineno}: duplicate (phase {}, wavelength {})",
                v[0], v[1]
            ));
        }
        flux[k] = v[2];
        err[k] = v[3];
    }
    if let Some(k) = flux.iter().position(|f| f.is_nan()) {
        return Err(format!(
            "{name}: not a full grid: no row for phase {} at wavelength {}",
            phase[k / nw],
            wavelength[k % nw]
        ));
    }
    Ok(PhaseSpectra {
        phase,
        wavelength,
        flux,
        err,
    })
}

/// Reads and parses a CSV file.
pub fn read(path: &Path) -> Result<PhaseSpectra, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    parse(&path.display().to_string(), &text)
}

/// Writes a table to `path` atomically (a temporary file renamed into place),
/// so a failure never leaves a partial file.
pub fn write_atomic(path: &Path, text: &str) -> Result<(), String> {
    let tmp = path.with_extension("partial");
    std::fs::write(&tmp, text).map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| format!("{}: {e}", path.display()))
}

/// CSV text of named `[nphase][nwave]` columns.
pub fn format_columns(
    comment: &str,
    phase: &[f64],
    wavelength: &[f64],
    cols: &[(&str, &[f64])],
) -> String {
    let mut s = String::new();
    for l in comment.lines() {
        let _ = writeln!(s, "# {l}");
    }
    s.push_str("orbital_phase,wavelength_um");
    for (name, _) in cols {
        let _ = write!(s, ",{name}");
    }
    s.push('\n');
    for (ip, p) in phase.iter().enumerate() {
        for (iw, w) in wavelength.iter().enumerate() {
            let _ = write!(s, "{p:.6},{w:.6}");
            for (_, v) in cols {
                let _ = write!(s, ",{:.9e}", v[ip * wavelength.len() + iw]);
            }
            s.push('\n');
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn malformed_rows_name_their_line() {
        let h = "# c\norbital_phase,wavelength_um,flux_ratio,flux_ratio_err\n";
        let e = parse("f", &format!("{h}0.1,1.0,1e-4,1e-5\n0.1,x,1e-4,1e-5\n")).unwrap_err();
        assert!(e.starts_with("f:4:"), "{e}");
        let e = parse("f", &format!("{h}0.1,1.0,1e-4\n")).unwrap_err();
        assert!(e.starts_with("f:3:"), "{e}");
        let e = parse("f", &format!("{h}1.5,1.0,1e-4,1e-5\n")).unwrap_err();
        assert!(e.contains("outside"), "{e}");
        let e = parse("f", &format!("{h}0.1,1.0,1e-4,1e-5\n0.2,2.0,1e-4,1e-5\n")).unwrap_err();
        assert!(e.contains("not a full grid"), "{e}");
        assert!(parse("f", "a,b\n1,2\n")
            .unwrap_err()
            .contains("header lacks"));
        let ok = parse("f", &format!("{h}0.2,1.0,1,0.1\n0.1,1.0,2,0.2\n")).unwrap();
        assert_eq!(ok.phase, vec![0.1, 0.2]);
        assert_eq!(ok.flux, vec![2.0, 1.0]);
    }
}
