//! What a designer maximises, and its value for one design of the symmetric hand.

use std::f64::consts::PI;

use handsynth_actuation::{Actuated, Scheme, conditioning, singularity_free, trace_loci};
use handsynth_workspace::kernel::symmetric_area;
use handsynth_workspace::{
    Outcome, PlanarHand, SymmetricHand, constant_orientation, feasible_orientations,
    total_orientation,
};
use serde::Serialize;

/// The quantity an optimisation maximises.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub enum Metric {
    /// The area of the constant-orientation workspace at `φ`.
    Area,
    /// The total length of the orientation workspace, degrees.
    Orientation,
    /// The area of the total-orientation workspace over a range of `φ`.
    TotalArea,
    /// The volume of the pose space, `∫ area(φ) dφ` over a range (a full turn by default),
    /// area × radians.
    Volume,
    /// The area of the singularity-free part of the workspace at `φ` about the pose shown, for an
    /// actuation.
    SingularityFree,
    /// The global conditioning index at `φ`, for an actuation.
    Gci,
}

impl Metric {
    /// Its name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Metric::Area => "area",
            Metric::Orientation => "orientation",
            Metric::TotalArea => "total-area",
            Metric::Volume => "volume",
            Metric::SingularityFree => "singularity-free",
            Metric::Gci => "gci",
        }
    }

    /// Every metric, in the order of the command line's help.
    pub const ALL: [Metric; 6] = [
        Metric::Area,
        Metric::Orientation,
        Metric::TotalArea,
        Metric::Volume,
        Metric::SingularityFree,
        Metric::Gci,
    ];
}

/// The step of the volume's Simpson rule, degrees at most.
pub const VOLUME_STEP_DEG: f64 = 2.0;

/// Points along each side of the conditioning map in the optimiser (coarser than `workspace`'s
/// 200, for speed; its GCI differs from that one's in the third digit).
pub const MAP_GRID: usize = 100;

/// Cells along each side of the loci's grid for the singularity-free metric (coarser than
/// `workspace`'s 256, for speed).
pub const FREE_GRID: usize = 128;

/// A metric with what it needs: the orientation or range, the actuation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Objective {
    /// What to maximise.
    pub metric: Metric,
    /// The orientation of `area`, `singularity-free` and `gci`, radians.
    pub phi: f64,
    /// The range of `total-area` (required) and `volume` (default: a full turn), radians.
    pub phi_range: Option<(f64, f64)>,
    /// The driven joint of every finger, for `singularity-free` and `gci`.
    pub actuated: Actuated,
}

impl Objective {
    /// The metric's value for `hand`; 0 where the design has no workspace or the metric no
    /// value (a singularity-free part that could not be closed counts as none).
    pub fn value(&self, hand: &SymmetricHand) -> f64 {
        let v = self.raw(hand).unwrap_or(0.0);
        if v.is_finite() { v.max(0.0) } else { 0.0 }
    }

    fn raw(&self, hand: &SymmetricHand) -> Option<f64> {
        hand.validate().ok()?;
        match self.metric {
            // The symmetric hand's own kernel: exact, a hundred times the engine's speed.
            Metric::Area => Some(symmetric_area(hand, self.phi)),
            Metric::Volume => {
                let (a, b) = self.phi_range.unwrap_or((-PI, PI));
                Some(simpson(|phi| symmetric_area(hand, phi), a, b))
            }
            _ => self.raw_planar(&hand.hand().ok()?),
        }
    }

    /// The metric's value for any planar hand (a hand file); 0 where it has no workspace or the
    /// metric no value. The exact engine throughout (the symmetric hand's kernel is faster).
    pub fn value_of(&self, hand: &PlanarHand) -> f64 {
        let v = self.raw_planar(hand).unwrap_or(0.0);
        if v.is_finite() { v.max(0.0) } else { 0.0 }
    }

    fn raw_planar(&self, hand: &PlanarHand) -> Option<f64> {
        let area = |phi: f64| {
            constant_orientation(hand, phi).ok().map_or(0.0, |w| {
                if w.outcome == Outcome::Region {
                    w.region.area
                } else {
                    0.0
                }
            })
        };
        match self.metric {
            Metric::Area => Some(area(self.phi)),
            Metric::Orientation => Some(feasible_orientations(hand).ok()?.total.to_degrees()),
            Metric::TotalArea => {
                let (a, b) = self.phi_range?;
                let total = total_orientation(hand, a, b).ok()?;
                Some(if total.outcome == Outcome::Region {
                    total.region.area
                } else {
                    0.0
                })
            }
            Metric::Volume => {
                let (a, b) = self.phi_range.unwrap_or((-PI, PI));
                Some(simpson(area, a, b))
            }
            Metric::SingularityFree | Metric::Gci => self.actuated_planar(hand),
        }
    }

    fn actuated_planar(&self, planar: &PlanarHand) -> Option<f64> {
        let w = constant_orientation(planar, self.phi).ok()?;
        if w.outcome != Outcome::Region {
            return Some(0.0);
        }
        let bbox = w.region.bbox?;
        let n = planar.fingers.len();
        // The mode of the pose `workspace` shows.
        let mode = w.shown_mode();
        let scheme = Scheme::uniform(self.actuated, n);
        if self.metric == Metric::Gci {
            let length = planar.mean_finger_length();
            return conditioning(planar, self.phi, &scheme, bbox, MAP_GRID, &mode, length)
                .ok()
                .map(|c| c.gci);
        }
        let witness = w.witness?.point;
        let loci = trace_loci(
            planar,
            self.phi,
            &scheme,
            Some(bbox),
            FREE_GRID,
            Some(std::slice::from_ref(&mode)),
        )
        .ok()?;
        singularity_free(
            planar,
            self.phi,
            &scheme,
            &loci.modes[0],
            loci.resolution,
            witness,
        )
        .ok()
        .map(|f| f.area)
    }
}

/// `∫ f` over `[a, b]` by Simpson's rule, steps of at most [`VOLUME_STEP_DEG`].
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let span = b - a;
    if span <= 0.0 {
        return 0.0;
    }
    let mut n = (span / VOLUME_STEP_DEG.to_radians()).ceil() as usize;
    n += n % 2;
    let n = n.max(2);
    let h = span / n as f64;
    let inner: f64 = (1..n)
        .map(|k| f(a + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 })
        .sum();
    (f(a) + f(b) + inner) * h / 3.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simpson_is_exact_for_cubics_and_close_for_a_sine() {
        let cubic = simpson(|x| x * x * x - 2.0 * x + 1.0, 0.0, 2.0);
        assert!((cubic - 2.0).abs() < 1e-12, "{cubic}");
        let sine = simpson(f64::sin, 0.0, PI);
        assert!((sine - 2.0).abs() < 1e-6, "{sine}");
    }
}
