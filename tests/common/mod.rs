//! Helpers shared by the integration tests: the WASP-43b reference data
//! folder, the live Pyrat Bay harness and a tiny CSV reader.
//! Include with `#[path = "../common/mod.rs"] mod common;` (or `mod common;`
//! from a top-level test file).
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `../shared/data/wasp43b/` (or `$RESPECT_DATA`), or `None` with a visible
/// notice when it is absent.
pub fn wasp43b_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("RESPECT_DATA")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("../shared/data/wasp43b"));
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!(
            "NOTICE: {} is absent; WASP-43b data test skipped",
            dir.display()
        );
        None
    }
}

/// Reads a CSV file: lines starting with `#` are comments, the first other
/// line is the header. Returns (header, rows of fields).
pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'));
    let header = lines
        .next()
        .expect("CSV header")
        .split(',')
        .map(|s| s.trim().to_string())
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|s| s.trim().to_string()).collect())
        .collect();
    (header, rows)
}

/// The Python interpreter that has Pyrat Bay 2.x (`$RESPECT_PYTHON`, default
/// `python3`), or `None` with a visible notice. With
/// `RESPECT_REQUIRE_PYRATBAY=1` (set by `.ci/run`) its absence is a failure,
/// so the live parity tests cannot silently skip in CI.
pub fn pyratbay_python() -> Option<String> {
    python_with("pyratbay, numpy")
}

/// `$RESPECT_PYTHON` (default `python3`) if it can `import <modules>`; else
/// `None` with a notice, or a panic under `RESPECT_REQUIRE_PYRATBAY=1`.
pub fn python_with(modules: &str) -> Option<String> {
    let py = std::env::var("RESPECT_PYTHON").unwrap_or_else(|_| "python3".into());
    let ok = Command::new(&py)
        .args(["-c", &format!("import {modules}")])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    if ok {
        return Some(py);
    }
    if std::env::var("RESPECT_REQUIRE_PYRATBAY").as_deref() == Ok("1") {
        panic!("RESPECT_REQUIRE_PYRATBAY=1 but `{py}` cannot import {modules}");
    }
    eprintln!(
        "NOTICE: `{py}` cannot import {modules}; this live reference test is skipped \
         (set RESPECT_PYTHON to a Python with pyratbay==2.1.2, numpy and mpmath, as .ci/run does)"
    );
    None
}

/// Runs `python script args...` and returns its stdout; panics with stderr on failure.
pub fn run_python(py: &str, script: &Path, args: &[&str]) -> String {
    let out = Command::new(py)
        .arg(script)
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {py}: {e}"));
    assert!(
        out.status.success(),
        "{} failed:\n{}",
        script.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// Writes `rows` of doubles as whitespace-separated text, full precision
/// (`{:e}` round-trips exactly), one row per line.
pub fn write_table(path: &Path, rows: &[Vec<f64>]) {
    use std::fmt::Write;
    let mut s = String::new();
    for r in rows {
        for (i, v) in r.iter().enumerate() {
            if i > 0 {
                s.push(' ');
            }
            write!(s, "{v:e}").unwrap();
        }
        s.push('\n');
    }
    std::fs::write(path, s).unwrap();
}

/// Reads a table written by `write_table` (or numpy.savetxt with `%.17e`).
pub fn read_table(path: &Path) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| l.split_whitespace().map(|v| v.parse().unwrap()).collect())
        .collect()
}

/// Relative difference |a − b| / |b| (0 when both are 0).
pub fn rel(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / b.abs()
    }
}

/// Error of `got` in ulps of the exact value hi + lo (a double-double
/// reference, e.g. from the mpmath tables); for a subnormal or zero exact
/// value in units of the smallest subnormal, 2^-1074.
pub fn ulp_err(got: f64, hi: f64, lo: f64) -> f64 {
    if got == hi && lo == 0.0 {
        return 0.0;
    }
    let ulp = if hi.is_normal() {
        // 2^(e − 52) built from bits (powi underflows for small e)
        let e = ((hi.abs().to_bits() >> 52) as i64) - 1023 - 52;
        if e >= -1022 {
            f64::from_bits(((e + 1023) as u64) << 52)
        } else {
            f64::from_bits(1u64 << (e + 1074))
        }
    } else {
        f64::from_bits(1)
    };
    // (got − hi) is exact when got is within a few ulps of hi.
    ((got - hi) - lo).abs() / ulp
}

/// A double from its bits written in hexadecimal (the tables' format).
pub fn hex(s: &str) -> f64 {
    f64::from_bits(u64::from_str_radix(s, 16).unwrap())
}
