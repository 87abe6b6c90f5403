//! An atlas of designs: a metric of the report's symmetric hand for every design of an
//! `n × n` grid of link lengths `(l1, l2)`, computed on every core, and its best design.
//!
//! Designs are evaluated in parallel (rayon), one `l1` value a task, and collected in order, so
//! the values are the same whatever the number of threads.

use rayon::prelude::*;
use serde::Serialize;

use crate::hand::{HandError, SymmetricHand, SymmetricLimits};
use crate::kernel;
use crate::limits::area_at;
use crate::orientation::feasible_orientations;

/// The quantity an atlas maps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum AtlasMetric {
    /// The area of the constant-orientation workspace at one orientation.
    #[default]
    Area,
    /// The total length of the orientation workspace, degrees.
    Orientation,
}

impl AtlasMetric {
    /// The value of one design at orientation `phi` (radians; the orientation metric covers
    /// every φ and ignores it), with `limits` (none: the area kernel of annuli; some: the area
    /// kernel with limits, exact, slower).
    pub fn eval(
        self,
        hand: &SymmetricHand,
        limits: &SymmetricLimits,
        phi: f64,
    ) -> Result<f64, HandError> {
        match self {
            AtlasMetric::Area if limits.is_none() => Ok(kernel::symmetric_area(hand, phi)),
            AtlasMetric::Area => area_at(&limits.apply(hand.hand()?)?, phi),
            AtlasMetric::Orientation => Ok(feasible_orientations(&limits.apply(hand.hand()?)?)?
                .total
                .to_degrees()),
        }
    }
}

/// What an atlas covers: the fixed dimensions, the two link ranges and the grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtlasSpec {
    /// Side L of the base triangle.
    pub base_side: f64,
    /// Circumradius l3 of the grasp triangle.
    pub grasp_radius: f64,
    /// The range of the proximal link `l1`, both ends included.
    pub l1: [f64; 2],
    /// The range of the distal link `l2`, both ends included.
    pub l2: [f64; 2],
    /// Values per axis.
    pub n: usize,
    /// What to compute.
    pub metric: AtlasMetric,
    /// The orientation of the area metric, radians.
    pub phi: f64,
    /// The limits and object every design takes.
    pub limits: SymmetricLimits,
}

/// The values of every design of an atlas.
#[derive(Debug, Clone, PartialEq)]
pub struct AtlasGrid {
    /// The `l1` values, ascending.
    pub l1: Vec<f64>,
    /// The `l2` values, ascending.
    pub l2: Vec<f64>,
    /// `values[i * n + j]` is the design `(l1[i], l2[j])`.
    pub values: Vec<f64>,
}

/// The best design of an atlas: the greatest value, the first (by `l1`, then `l2`) among equals.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct BestDesign {
    /// Its proximal link.
    pub l1: f64,
    /// Its distal link.
    pub l2: f64,
    /// Its value.
    pub value: f64,
}

/// What the values of an atlas add up to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtlasSummary {
    /// The best design; none when every value is 0.
    pub best: Option<BestDesign>,
    /// How many designs reach the best value.
    pub best_count: usize,
    /// How many designs have a value other than 0.
    pub nonzero: usize,
}

/// `n` evenly spaced values from `a` to `b`, both included (`a` alone when `n` is 1).
pub fn grid_axis([a, b]: [f64; 2], n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| {
            if i + 1 == n && n > 1 {
                b
            } else if i == 0 {
                a
            } else {
                a + (b - a) * (i as f64 / (n - 1) as f64)
            }
        })
        .collect()
}

impl AtlasSpec {
    /// The design `(l1, l2)`.
    pub fn design(&self, l1: f64, l2: f64) -> SymmetricHand {
        SymmetricHand {
            base_side: self.base_side,
            l1,
            l2,
            grasp_radius: self.grasp_radius,
        }
    }

    /// Checks both corners of the grid: every design lies between them.
    pub fn validate(&self) -> Result<(), HandError> {
        for (l1, l2) in [(self.l1[0], self.l2[0]), (self.l1[1], self.l2[1])] {
            let design = self.design(l1, l2);
            design.validate()?;
            self.limits.apply(design.hand()?)?;
        }
        Ok(())
    }
}

/// Every design's value, on all cores; `progress(k)` is told each time `k` more designs are
/// done (from any thread, in batches).
pub fn atlas_grid(
    spec: &AtlasSpec,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<AtlasGrid, HandError> {
    /// Designs between two progress reports.
    const BATCH: usize = 64;
    spec.validate()?;
    let n = spec.n;
    let (l1s, l2s) = (grid_axis(spec.l1, n), grid_axis(spec.l2, n));
    let columns = l1s
        .par_iter()
        .map(|&l1| -> Result<Vec<f64>, HandError> {
            let mut column = Vec::with_capacity(n);
            for (j, &l2) in l2s.iter().enumerate() {
                column.push(
                    spec.metric
                        .eval(&spec.design(l1, l2), &spec.limits, spec.phi)?,
                );
                if (j + 1).is_multiple_of(BATCH) {
                    progress(BATCH);
                }
            }
            progress(n % BATCH);
            Ok(column)
        })
        .collect::<Result<Vec<Vec<f64>>, HandError>>()?;
    Ok(AtlasGrid {
        l1: l1s,
        l2: l2s,
        values: columns.concat(),
    })
}

impl AtlasGrid {
    /// The best design, how many share its value, and how many are not 0.
    pub fn summary(&self) -> AtlasSummary {
        let n = self.l2.len();
        let mut s = AtlasSummary {
            best: None,
            best_count: 0,
            nonzero: 0,
        };
        for (k, &v) in self.values.iter().enumerate() {
            if v != 0.0 {
                s.nonzero += 1;
            }
            if v > 0.0 && s.best.is_none_or(|b| v > b.value) {
                s.best = Some(BestDesign {
                    l1: self.l1[k / n],
                    l2: self.l2[k % n],
                    value: v,
                });
                s.best_count = 0;
            }
            if s.best.is_some_and(|b| v == b.value) {
                s.best_count += 1;
            }
        }
        s
    }

    /// The values as rows of `l2` and columns of `l1` (`[j * n + i]`), as a heat map wants them.
    pub fn transposed(&self) -> Vec<f64> {
        let (n1, n2) = (self.l1.len(), self.l2.len());
        let mut out = vec![0.0; n1 * n2];
        for (k, &v) in self.values.iter().enumerate() {
            out[(k % n2) * n1 + k / n2] = v;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_include_both_ends() {
        assert_eq!(grid_axis([0.5, 1.5], 3), vec![0.5, 1.0, 1.5]);
        assert_eq!(grid_axis([0.5, 1.5], 1), vec![0.5]);
    }

    #[test]
    fn the_best_is_the_first_of_equals_and_zeros_are_counted() {
        let grid = AtlasGrid {
            l1: vec![1.0, 2.0],
            l2: vec![10.0, 20.0],
            values: vec![0.0, 3.0, 3.0, 1.0],
        };
        let s = grid.summary();
        assert_eq!(
            s.best,
            Some(BestDesign {
                l1: 1.0,
                l2: 20.0,
                value: 3.0
            })
        );
        assert_eq!((s.best_count, s.nonzero), (2, 3));
        assert_eq!(grid.transposed(), vec![0.0, 3.0, 3.0, 1.0]);
    }
}
