//! The main job of respect (for now a small demonstration printing E_2 and
//! Planck values; issue 6 turns it into the paper's synthetic experiment).
//!
//! Run: `cargo run --release --example respect_main`

fn main() {
    println!("respect {}", env!("CARGO_PKG_VERSION"));
    println!("{:>12} {:>24}", "x", "E_2(x)");
    for x in [1e-10, 1e-3, 0.1, 1.0, 10.0, 100.0, 700.0] {
        println!("{x:>12e} {:>24.17e}", respect::expn(2, x));
    }
    println!();
    println!(
        "{:>12} {:>10} {:>24}",
        "wn [cm-1]", "T [K]", "B [erg/s/cm2/sr/cm-1]"
    );
    for (wn, t) in [
        (1000.0, 300.0),
        (2000.0, 1000.0),
        (5000.0, 1500.0),
        (10000.0, 3000.0),
    ] {
        println!("{wn:>12.1} {t:>10.1} {:>24.17e}", respect::planck_wn(wn, t));
    }
}
