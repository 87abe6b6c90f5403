//! The optimiser: Nelder–Mead (argmin) on the space scaled to the unit box, from several
//! starts drawn with a seeded generator (ChaCha8, so runs repeat on any machine), the starts on
//! all cores; and an atlas over the same box beside it.

use std::cell::RefCell;
use std::sync::atomic::{AtomicBool, Ordering};

use argmin::core::{CostFunction, Error, Executor, State};
use argmin::solver::neldermead::NelderMead;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::Serialize;

use crate::hand_space::HandSpace;
use crate::metric::Objective;
use crate::space::{DesignError, DesignSpace};

/// How the optimiser runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// The generator's seed: the starts after the first two (the box's centre, the atlas's
    /// best cell).
    pub seed: u64,
    /// Starts in all (at least 1).
    pub starts: usize,
    /// Nelder–Mead iterations a start, at most.
    pub max_iterations: u64,
    /// Designs of the atlas beside it, at most ([`ATLAS_DESIGNS`] by default).
    pub atlas_designs: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            seed: 1,
            starts: 8,
            max_iterations: 300,
            atlas_designs: ATLAS_DESIGNS,
        }
    }
}

/// Designs of the atlas beside an optimisation, at most: `k` values a variable with `kᵈ` at most
/// this (`k` at most 201).
pub const ATLAS_DESIGNS: usize = 4096;

/// The initial simplex's edge, as a fraction of each variable's range.
const SIMPLEX: f64 = 0.15;

/// Nelder–Mead stops when its simplex's values differ by less than this (standard deviation).
const VALUE_SPREAD: f64 = 1e-11;

/// One start's run.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Run {
    /// Where it started: the variables' values.
    pub start: Vec<f64>,
    /// Where it ended.
    pub best: Vec<f64>,
    /// The metric there.
    pub value: f64,
    /// The metric's evaluations it took.
    pub evaluations: usize,
    /// Its Nelder–Mead iterations.
    pub iterations: u64,
    /// The best value so far after each evaluation (the convergence plot).
    #[serde(skip)]
    pub history: Vec<f64>,
}

/// The best cell of an atlas over the same space.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct AtlasCheck {
    /// Values a variable (both ends included).
    pub points_per_axis: usize,
    /// Designs evaluated.
    pub designs: usize,
    /// The best design's variables.
    pub best: Vec<f64>,
    /// Its value.
    pub value: f64,
    /// The optimum's value less it (never below 0: the atlas's best cell is a start).
    pub gap: f64,
}

/// What an optimisation found.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Optimum {
    /// The variables, by name (`base_side`, `l1`, `l2`, `l3`).
    pub variables: Vec<&'static str>,
    /// Their bounds, in order.
    pub bounds: Vec<[f64; 2]>,
    /// The best design: `L`.
    pub base_side: f64,
    /// `l1`.
    pub l1: f64,
    /// `l2`.
    pub l2: f64,
    /// `l3`.
    pub grasp_radius: f64,
    /// The metric there.
    pub value: f64,
    /// Evaluations in all, over every start.
    pub evaluations: usize,
    /// Each start's run, in order (the first from the box's centre, the second from the
    /// atlas's best cell).
    pub runs: Vec<Run>,
    /// The atlas over the same space.
    pub atlas: AtlasCheck,
}

/// The cost Nelder–Mead minimises: minus the metric at the clamped point, plus a penalty
/// growing with the distance outside the box (so that the simplex comes back into it).
struct Cost<'a> {
    space: &'a dyn Space,
    objective: &'a Objective,
    history: RefCell<Vec<f64>>,
    progress: &'a (dyn Fn(usize) + Sync),
    stop: &'a AtomicBool,
}

impl CostFunction for Cost<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, x: &Vec<f64>) -> Result<f64, Error> {
        if self.stop.load(Ordering::Relaxed) {
            return Err(Error::msg("stopped"));
        }
        let value = self.space.value(self.objective, x);
        let outside: f64 = x
            .iter()
            .map(|&t| (t - t.clamp(0.0, 1.0)).powi(2))
            .sum::<f64>()
            .sqrt();
        let mut history = self.history.borrow_mut();
        let best = history.last().map_or(value, |&b: &f64| b.max(value));
        history.push(best);
        (self.progress)(1);
        Ok(-value + (value.abs() + 1.0) * 10.0 * outside)
    }
}

/// Maximises `objective` over `space`: an atlas over it, then Nelder–Mead from
/// `settings.starts` starts (the box's centre, the atlas's best cell, then seeded uniform
/// points) on all cores, each end put on a bound it nearly reaches where no worse; `progress(k)` is told of every `k` more
/// evaluations; `stop`, when set, ends the work with [`DesignError::Objective`].
pub fn optimize(
    space: &DesignSpace,
    objective: &Objective,
    settings: &Settings,
    progress: &(dyn Fn(usize) + Sync),
    stop: &AtomicBool,
) -> Result<Optimum, DesignError> {
    let bounds = space.bounds()?;
    let (runs, atlas, best) = search(&bounds, objective, settings, progress, stop)?;
    let hand = bounds.hand(&to_unit(&bounds.ranges(), &best.best));
    Ok(Optimum {
        variables: bounds.variables.iter().map(|v| v.0.name()).collect(),
        bounds: bounds.variables.iter().map(|v| [v.1, v.2]).collect(),
        base_side: hand.base_side,
        l1: hand.l1,
        l2: hand.l2,
        grasp_radius: hand.grasp_radius,
        value: best.value,
        evaluations: runs.iter().map(|r| r.evaluations).sum(),
        runs,
        atlas,
    })
}

/// What an optimisation over a hand file found.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct HandOptimum {
    /// The variables: where each range stands in the file (`finger[2].links[1]`, 1-based).
    pub variables: Vec<String>,
    /// Their bounds, in order.
    pub bounds: Vec<[f64; 2]>,
    /// Their values at the best design.
    pub best: Vec<f64>,
    /// The metric there.
    pub value: f64,
    /// Evaluations in all, over every start.
    pub evaluations: usize,
    /// Each start's run.
    pub runs: Vec<Run>,
    /// The atlas over the same space.
    pub atlas: AtlasCheck,
    /// The best hand, as a hand file.
    pub hand_toml: String,
}

/// [`optimize()`] over the ranges of a hand file ([`HandSpace`]).
pub fn optimize_hand(
    space: &HandSpace,
    objective: &Objective,
    settings: &Settings,
    progress: &(dyn Fn(usize) + Sync),
    stop: &AtomicBool,
) -> Result<HandOptimum, DesignError> {
    let (runs, atlas, best) = search(space, objective, settings, progress, stop)?;
    let unit = to_unit(&space.ranges(), &best.best);
    Ok(HandOptimum {
        variables: space.variables().iter().map(|v| v.0.clone()).collect(),
        bounds: space.variables().iter().map(|v| [v.1, v.2]).collect(),
        best: best.best.clone(),
        value: best.value,
        evaluations: runs.iter().map(|r| r.evaluations).sum(),
        hand_toml: space.toml(&unit),
        runs,
        atlas,
    })
}

/// A space the optimiser searches: its variables' ranges, and the metric at a point of the unit
/// box (each coordinate the fraction of its variable's range, clamped).
pub(crate) trait Space: Sync {
    /// Each variable's `(lo, hi)`.
    fn ranges(&self) -> Vec<(f64, f64)>;
    /// The metric at `x`.
    fn value(&self, objective: &Objective, x: &[f64]) -> f64;
}

/// The atlas, then the starts, polished; the runs, the atlas, the best run.
fn search(
    space: &dyn Space,
    objective: &Objective,
    settings: &Settings,
    progress: &(dyn Fn(usize) + Sync),
    stop: &AtomicBool,
) -> Result<(Vec<Run>, AtlasCheck, Run), DesignError> {
    if objective.metric == crate::Metric::TotalArea && objective.phi_range.is_none() {
        return Err(DesignError::Objective(
            "--metric total-area needs --phi-range A..B".to_owned(),
        ));
    }
    let d = space.ranges().len();
    if d == 0 {
        return Err(DesignError::NoVariable);
    }
    // The atlas first: its best cell is the second start, so that the optimum is never below
    // it (the first is the space's centre, the rest seeded uniform points).
    let (mut atlas, atlas_best) = atlas(space, objective, settings.atlas_designs, progress, stop)?;
    let mut rng = ChaCha8Rng::seed_from_u64(settings.seed);
    let starts: Vec<Vec<f64>> = (0..settings.starts.max(1))
        .map(|k| match k {
            0 => vec![0.5; d],
            1 => atlas_best.clone(),
            _ => (0..d).map(|_| rng.random::<f64>()).collect(),
        })
        .collect();
    let mut runs: Vec<Run> = starts
        .par_iter()
        .map(|start| run(space, objective, start, settings, progress, stop))
        .collect::<Result<_, _>>()?;
    for r in &mut runs {
        polish(space, objective, r);
    }
    let best = runs
        .iter()
        .enumerate()
        .max_by(|(i, a), (j, b)| a.value.total_cmp(&b.value).then(j.cmp(i)))
        .map(|(_, r)| r.clone())
        .ok_or(DesignError::NoVariable)?;
    atlas.gap = best.value - atlas.value;
    Ok((runs, atlas, best))
}

/// The variables' values at `x` (clamped).
fn values(ranges: &[(f64, f64)], x: &[f64]) -> Vec<f64> {
    ranges
        .iter()
        .zip(x)
        .map(|(&(lo, hi), &t)| lo + t.clamp(0.0, 1.0) * (hi - lo))
        .collect()
}

/// Nelder–Mead creeps towards a bound it should sit on: each variable within [`SNAP`] of a
/// bound is put on it, where that is no worse.
fn polish(space: &dyn Space, objective: &Objective, run: &mut Run) {
    let ranges = space.ranges();
    let mut x = to_unit(&ranges, &run.best);
    for i in 0..x.len() {
        for end in [0.0, 1.0] {
            if (x[i] - end).abs() < SNAP && x[i] != end {
                let mut y = x.clone();
                y[i] = end;
                let v = space.value(objective, &y);
                if v >= run.value {
                    run.value = v;
                    x = y;
                }
            }
        }
    }
    run.best = values(&ranges, &x);
}

/// How near a bound (a fraction of the range) a variable is put on it, if no worse there.
const SNAP: f64 = 1e-2;

/// The variables' values as fractions of their ranges.
fn to_unit(ranges: &[(f64, f64)], values: &[f64]) -> Vec<f64> {
    ranges
        .iter()
        .zip(values)
        .map(|(&(lo, hi), &v)| (v - lo) / (hi - lo))
        .collect()
}

fn stopped() -> DesignError {
    DesignError::Objective("stopped".to_owned())
}

/// One start's Nelder–Mead.
fn run(
    space: &dyn Space,
    objective: &Objective,
    start: &[f64],
    settings: &Settings,
    progress: &(dyn Fn(usize) + Sync),
    stop: &AtomicBool,
) -> Result<Run, DesignError> {
    let d = start.len();
    let mut simplex = vec![start.to_vec()];
    for i in 0..d {
        let mut p = start.to_vec();
        p[i] += if p[i] + SIMPLEX <= 1.0 {
            SIMPLEX
        } else {
            -SIMPLEX
        };
        simplex.push(p);
    }
    let cost = Cost {
        space,
        objective,
        history: RefCell::new(Vec::new()),
        progress,
        stop,
    };
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(VALUE_SPREAD)
        .map_err(|e| DesignError::Objective(e.to_string()))?;
    let result = Executor::new(cost, solver)
        .configure(|s| s.max_iters(settings.max_iterations))
        .run();
    if stop.load(Ordering::Relaxed) {
        return Err(stopped());
    }
    let result = result.map_err(|e| DesignError::Objective(e.to_string()))?;
    let state = result.state();
    let iterations = state.get_iter();
    let x: Vec<f64> = state
        .get_best_param()
        .cloned()
        .unwrap_or_else(|| start.to_vec())
        .iter()
        .map(|t| t.clamp(0.0, 1.0))
        .collect();
    let value = space.value(objective, &x);
    let history = result
        .problem
        .problem
        .map(|c| c.history.into_inner())
        .unwrap_or_default();
    Ok(Run {
        start: values(&space.ranges(), start),
        best: values(&space.ranges(), &x),
        value,
        evaluations: history.len(),
        iterations,
        history,
    })
}

/// The atlas over the unit box: `k` values a variable, `kᵈ ≤ most`, on all cores.
fn atlas(
    space: &dyn Space,
    objective: &Objective,
    most: usize,
    progress: &(dyn Fn(usize) + Sync),
    stop: &AtomicBool,
) -> Result<(AtlasCheck, Vec<f64>), DesignError> {
    let ranges = space.ranges();
    let d = ranges.len() as i32;
    let mut k = 2usize;
    while (k + 1).pow(d as u32) <= most && k < 201 {
        k += 1;
    }
    let designs = k.pow(d as u32);
    let scored: Vec<(f64, usize)> = (0..designs)
        .into_par_iter()
        .map(|index| {
            if stop.load(Ordering::Relaxed) {
                return (f64::NEG_INFINITY, index);
            }
            let v = space.value(objective, &cell(index, k, d as usize));
            progress(1);
            (v, index)
        })
        .collect();
    if stop.load(Ordering::Relaxed) {
        return Err(stopped());
    }
    let (value, index) = scored
        .into_iter()
        .max_by(|a, b| a.0.total_cmp(&b.0).then(b.1.cmp(&a.1)))
        .unwrap_or((0.0, 0));
    let best = cell(index, k, d as usize);
    Ok((
        AtlasCheck {
            points_per_axis: k,
            designs,
            best: values(&ranges, &best),
            value,
            gap: 0.0,
        },
        best,
    ))
}

/// The point of atlas cell `index` (the first variable fastest) on `k` values a variable.
fn cell(mut index: usize, k: usize, d: usize) -> Vec<f64> {
    (0..d)
        .map(|_| {
            let i = index % k;
            index /= k;
            i as f64 / (k - 1) as f64
        })
        .collect()
}
