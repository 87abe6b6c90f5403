//! An atlas of designs: a metric of the report's symmetric hand for every design of an
//! `n × n` grid — of link lengths `(l1, l2)`, or of proportions at a fixed finger length (the
//! distal-to-proximal ratio `l2/l1` and the palm against the object `L/l3`) — computed on every
//! core, and its best design.
//!
//! Designs are evaluated in parallel (rayon), one `l1` value a task, and collected in order, so
//! the values are the same whatever the number of threads.

use rayon::prelude::*;
use serde::Serialize;

use crate::hand::{HandError, SymmetricHand, SymmetricLimits};
use crate::kernel::{self, AreaKernel};
use crate::limits::symmetric_finger_limits;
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
            AtlasMetric::Area => Ok(AreaKernel::new().symmetric_limited_area(
                hand,
                &symmetric_finger_limits(hand, limits)?,
                phi,
            )),
            AtlasMetric::Orientation => Ok(feasible_orientations(&limits.apply(hand.hand()?)?)?
                .total
                .to_degrees()),
        }
    }
}

/// The two axes of an atlas.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AtlasAxes {
    /// `x = l1`, `y = l2`, the palm's side fixed.
    Links {
        /// Side L of the base triangle.
        base_side: f64,
    },
    /// `x = l2/l1`, `y = L/l3` (the palm's side over the object's circumradius), at a fixed
    /// `l1 + l2`: the trades a designer makes, where the links' axes only say that longer
    /// fingers reach farther.
    Proportions {
        /// `l1 + l2`.
        total_length: f64,
    },
}

/// What an atlas covers: the axes, their ranges, the object and the grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtlasSpec {
    /// What the axes are (and the dimension they fix).
    pub axes: AtlasAxes,
    /// Circumradius l3 of the grasp triangle.
    pub grasp_radius: f64,
    /// The range of the first axis (`l1`, or `l2/l1`), both ends included.
    pub x: [f64; 2],
    /// The range of the second (`l2`, or `L/l3`), both ends included.
    pub y: [f64; 2],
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
    /// The first axis's values, ascending.
    pub x: Vec<f64>,
    /// The second's, ascending.
    pub y: Vec<f64>,
    /// `values[i * n + j]` is the design `(x[i], y[j])`.
    pub values: Vec<f64>,
}

/// The best design of an atlas: the greatest value, the first (by `x`, then `y`) among equals.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct BestDesign {
    /// Its proximal link.
    pub l1: f64,
    /// Its distal link.
    pub l2: f64,
    /// Its value.
    pub value: f64,
    /// With the proportions' axes: its palm's side `L`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub base_side: Option<f64>,
    /// With the proportions' axes: `l2/l1`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub l2_over_l1: Option<f64>,
    /// With the proportions' axes: `L/l3`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub palm_over_object: Option<f64>,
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
    /// The design at `(x, y)`: `(l1, l2)`, or `(l2/l1, L/l3)` at the fixed total length.
    pub fn design(&self, x: f64, y: f64) -> SymmetricHand {
        match self.axes {
            AtlasAxes::Links { base_side } => SymmetricHand {
                base_side,
                l1: x,
                l2: y,
                grasp_radius: self.grasp_radius,
            },
            AtlasAxes::Proportions { total_length } => SymmetricHand {
                base_side: y * self.grasp_radius,
                l1: total_length / (1.0 + x),
                l2: total_length * x / (1.0 + x),
                grasp_radius: self.grasp_radius,
            },
        }
    }

    /// The best design's record at `(x, y)`.
    fn best(&self, x: f64, y: f64, value: f64) -> BestDesign {
        let d = self.design(x, y);
        let proportions = matches!(self.axes, AtlasAxes::Proportions { .. });
        BestDesign {
            l1: d.l1,
            l2: d.l2,
            value,
            base_side: proportions.then_some(d.base_side),
            l2_over_l1: proportions.then_some(x),
            palm_over_object: proportions.then_some(y),
        }
    }

    /// Checks both corners of the grid: every design lies between them (for the proportions,
    /// every link and palm is monotone in its axis).
    pub fn validate(&self) -> Result<(), HandError> {
        for (x, y) in [(self.x[0], self.y[0]), (self.x[1], self.y[1])] {
            let design = self.design(x, y);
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
    let (xs, ys) = (grid_axis(spec.x, n), grid_axis(spec.y, n));
    // The area with limits: each finger's limits are the same for every design (they are
    // angles), so they are found once, and each thread keeps its kernel's arrays.
    let limited = (spec.metric == AtlasMetric::Area && !spec.limits.is_none())
        .then(|| symmetric_finger_limits(&spec.design(spec.x[0], spec.y[0]), &spec.limits))
        .transpose()?;
    let columns = xs
        .par_iter()
        .map_init(
            AreaKernel::new,
            |kernel, &x| -> Result<Vec<f64>, HandError> {
                let mut column = Vec::with_capacity(n);
                for (j, &y) in ys.iter().enumerate() {
                    let design = spec.design(x, y);
                    column.push(match &limited {
                        Some(limits) => kernel.symmetric_limited_area(&design, limits, spec.phi),
                        None => spec.metric.eval(&design, &spec.limits, spec.phi)?,
                    });
                    if (j + 1).is_multiple_of(BATCH) {
                        progress(BATCH);
                    }
                }
                progress(n % BATCH);
                Ok(column)
            },
        )
        .collect::<Result<Vec<Vec<f64>>, HandError>>()?;
    Ok(AtlasGrid {
        x: xs,
        y: ys,
        values: columns.concat(),
    })
}

impl AtlasGrid {
    /// The best design (as `spec` makes it), how many share its value, and how many are not 0.
    pub fn summary(&self, spec: &AtlasSpec) -> AtlasSummary {
        let n = self.y.len();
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
                s.best = Some(spec.best(self.x[k / n], self.y[k % n], v));
                s.best_count = 0;
            }
            if s.best.is_some_and(|b| v == b.value) {
                s.best_count += 1;
            }
        }
        s
    }

    /// The values as rows of `y` and columns of `x` (`[j * n + i]`), as a heat map wants them.
    pub fn transposed(&self) -> Vec<f64> {
        let (n1, n2) = (self.x.len(), self.y.len());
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
            x: vec![1.0, 2.0],
            y: vec![10.0, 20.0],
            values: vec![0.0, 3.0, 3.0, 1.0],
        };
        let spec = AtlasSpec {
            axes: AtlasAxes::Links { base_side: 1.0 },
            grasp_radius: 0.3,
            x: [1.0, 2.0],
            y: [10.0, 20.0],
            n: 2,
            metric: AtlasMetric::Area,
            phi: 0.0,
            limits: SymmetricLimits::default(),
        };
        let s = grid.summary(&spec);
        assert_eq!(
            s.best,
            Some(BestDesign {
                l1: 1.0,
                l2: 20.0,
                value: 3.0,
                base_side: None,
                l2_over_l1: None,
                palm_over_object: None,
            })
        );
        assert_eq!((s.best_count, s.nonzero), (2, 3));
        assert_eq!(grid.transposed(), vec![0.0, 3.0, 3.0, 1.0]);
    }
}
