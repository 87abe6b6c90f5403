//! Helpers shared by the integration tests of this crate.

// Each test file is its own crate and uses only some of these.
#![allow(dead_code)]

use handsynth_workspace::Point;
use rand::{Rng as _, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A seeded generator (ChaCha8), so that the cases are the same on every run, with the few
/// draws the tests make.
pub(crate) struct Rng(ChaCha8Rng);

impl Rng {
    /// The generator seeded with `seed`.
    pub(crate) fn new(seed: u64) -> Rng {
        Rng(ChaCha8Rng::seed_from_u64(seed))
    }

    /// Uniform in `[0, 1)`.
    pub(crate) fn unit(&mut self) -> f64 {
        self.0.random()
    }

    /// Uniform in `[lo, hi)` (`lo` itself when the two are equal).
    pub(crate) fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Uniform in `lo..=hi`.
    pub(crate) fn count(&mut self, lo: usize, hi: usize) -> usize {
        self.0.random_range(lo..=hi)
    }

    /// True with probability `p`.
    pub(crate) fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    /// Uniform in the box `[x_min, y_min, x_max, y_max]`.
    pub(crate) fn in_box(&mut self, b: [f64; 4]) -> Point {
        let x = self.range(b[0], b[2]);
        Point::new(x, self.range(b[1], b[3]))
    }
}
