//! Tests of `fourier/`: map inversion exactness, uncertainties vs Monte
//! Carlo, App. B/C, the fit, the pipeline on the published WASP-43b data,
//! positivity, and bad input.
#![allow(clippy::needless_range_loop)]
#[path = "../common/mod.rs"]
mod common;

mod errors;
mod fit;
mod map;
mod physical;
mod uncertainty;
mod wasp43b;

use rand_xoshiro::rand_core::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

/// The seeded generator of the tests (`RESPECT_SEED` overrides the seed).
pub fn rng(salt: u64) -> Xoshiro256PlusPlus {
    let seed = std::env::var("RESPECT_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20211u64);
    Xoshiro256PlusPlus::seed_from_u64(seed ^ salt)
}

/// Uniform deviate in [lo, hi).
pub fn uniform(r: &mut Xoshiro256PlusPlus, lo: f64, hi: f64) -> f64 {
    use rand_xoshiro::rand_core::Rng;
    lo + (hi - lo) * ((r.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
}

/// Standard normal deviate.
pub fn gauss(r: &mut Xoshiro256PlusPlus) -> f64 {
    use rand_distr::Distribution;
    rand_distr::StandardNormal.sample(r)
}
