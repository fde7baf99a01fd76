//! What the integration tests share: a seeded generator of random test points.

#![allow(dead_code)]

use nalgebra::Vector6;
use rand::{Rng as _, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// A seeded generator (Xoshiro256++): the same seed gives the same test points.
pub struct Rng(Xoshiro256PlusPlus);

impl Rng {
    /// A generator from `seed`.
    pub fn new(seed: u64) -> Self {
        Self(Xoshiro256PlusPlus::seed_from_u64(seed))
    }
    /// A uniform 64-bit word.
    pub fn next_u64(&mut self) -> u64 {
        self.0.random::<u64>()
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.0.random::<f64>()
    }
    /// A vector with components uniform in [−s, s).
    pub fn vec6(&mut self, s: f64) -> Vector6<f64> {
        Vector6::from_fn(|_, _| self.uniform(-s, s))
    }
}
