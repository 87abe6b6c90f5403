//! The one rank tolerance of the crate, and ranks read from singular values with it.
//!
//! A singular value `σ` counts as zero when `σ < relative · scale`, where `scale` is the
//! largest singular value of the matrix (for the closure matrix and each finger's block) or 1
//! (for the object-twist part of an orthonormal null-space basis, whose singular values are
//! at most 1). The default `relative = 1e-9` sits far from both sides of what these matrices
//! produce: their exact zeros come out near `1e-16 … 1e-14` relative, their generic non-zero
//! values above `1e-4` in practice. A value within a factor `grey_zone` (default 1000) of the
//! threshold, on either side, is too close to call: the draw is called degenerate and
//! redrawn.
//!
//! Measured over the report's Table 4 (120 structures × 800 instances) and its mixed planar
//! range (73 × 1000): one draw in about 10⁵ was redrawn, and the smallest value kept was
//! `2e-6` (on the object-twist projection; `1e-3` on the closure matrix). The exact zeros of
//! inadmissible hands — (1,1,6) and (1,1,1,1,6) in space, (1,1,3) in the plane, 1000 instances
//! each — came out at most `1e-14`. A wrong rank needs a generic value below `1e-12` or an
//! exact zero above `1e-6`: neither came within two decades.

use serde::{Deserialize, Serialize};

use crate::Error;

/// The rank threshold and the grey zone around it, relative to the matrix's scale.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema), schema(as = ScrewTolerance))]
pub struct Tolerance {
    /// `σ < relative · scale` counts as zero.
    pub relative: f64,
    /// A value in `[threshold / grey_zone, threshold · grey_zone)` makes the draw degenerate.
    pub grey_zone: f64,
}

impl Default for Tolerance {
    /// `relative = 1e-9`, `grey_zone = 1e3`: degenerate between `1e-12` and `1e-6` relative.
    fn default() -> Tolerance {
        Tolerance {
            relative: 1e-9,
            grey_zone: 1e3,
        }
    }
}

impl Tolerance {
    /// Checks that the threshold and its grey zone lie strictly between 0 and 1.
    pub fn validate(&self) -> Result<(), Error> {
        let ok = self.relative.is_finite()
            && self.grey_zone.is_finite()
            && self.relative > 0.0
            && self.grey_zone >= 1.0
            && self.relative * self.grey_zone < 1.0;
        if ok {
            Ok(())
        } else {
            Err(Error::BadTolerance {
                relative: self.relative,
                grey_zone: self.grey_zone,
            })
        }
    }

    /// Reads a rank from `singular` (any order), relative to `scale`.
    pub fn rank(&self, singular: &[f64], scale: f64) -> Rank {
        let mut rank = Rank::default();
        if scale <= 0.0 {
            // A zero matrix: every value is an exact zero.
            rank.largest_dropped = singular.iter().copied().reduce(f64::max).map(|_| 0.0);
            return rank;
        }
        let low = self.relative / self.grey_zone;
        let high = self.relative * self.grey_zone;
        for &s in singular {
            let r = s / scale;
            if r < self.relative {
                rank.largest_dropped = Some(rank.largest_dropped.map_or(r, |d: f64| d.max(r)));
            } else {
                rank.rank += 1;
                rank.smallest_kept = Some(rank.smallest_kept.map_or(r, |k: f64| k.min(r)));
            }
            if (low..high).contains(&r) {
                rank.grey = true;
            }
        }
        rank
    }
}

/// A rank and the singular values (relative to the scale) on each side of the threshold.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Rank {
    /// Singular values at or above the threshold.
    pub rank: usize,
    /// The smallest of them, relative to the scale.
    pub smallest_kept: Option<f64>,
    /// The largest value below the threshold, relative to the scale.
    pub largest_dropped: Option<f64>,
    /// Whether some value fell in the grey zone.
    pub grey: bool,
}

impl Rank {
    /// The two values nearest the threshold.
    pub fn nearest(&self) -> Nearest {
        Nearest {
            smallest_kept: self.smallest_kept,
            largest_dropped: self.largest_dropped,
        }
    }
}

/// The singular values nearest the threshold, relative to the matrix's scale.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Nearest {
    /// The smallest value counted as non-zero (`None`: none was).
    pub smallest_kept: Option<f64>,
    /// The largest value counted as zero (`None`: none was).
    pub largest_dropped: Option<f64>,
}

impl Nearest {
    /// The worse of two: the smaller kept value and the larger dropped one.
    pub fn worst(self, other: Nearest) -> Nearest {
        fn pick(a: Option<f64>, b: Option<f64>, f: fn(f64, f64) -> f64) -> Option<f64> {
            match (a, b) {
                (Some(x), Some(y)) => Some(f(x, y)),
                (x, None) => x,
                (None, y) => y,
            }
        }
        Nearest {
            smallest_kept: pick(self.smallest_kept, other.smallest_kept, f64::min),
            largest_dropped: pick(self.largest_dropped, other.largest_dropped, f64::max),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranks_split_at_the_threshold_and_flag_the_grey_zone() {
        let t = Tolerance::default();
        let r = t.rank(&[2.0, 1e-3, 1e-15], 2.0);
        assert_eq!(r.rank, 2);
        assert_eq!(r.smallest_kept, Some(5e-4));
        assert_eq!(r.largest_dropped, Some(5e-16));
        assert!(!r.grey);
        assert!(t.rank(&[1.0, 1e-8], 1.0).grey);
        assert!(t.rank(&[1.0, 1e-11], 1.0).grey);
        assert!(!t.rank(&[1.0, 1e-13], 1.0).grey);
    }

    #[test]
    fn a_zero_matrix_has_rank_zero() {
        let r = Tolerance::default().rank(&[0.0, 0.0], 0.0);
        assert_eq!((r.rank, r.largest_dropped), (0, Some(0.0)));
    }

    #[test]
    fn bad_tolerances_are_refused() {
        for (relative, grey_zone) in [(0.0, 10.0), (1e-9, 0.5), (0.1, 100.0), (f64::NAN, 1.0)] {
            assert!(
                Tolerance {
                    relative,
                    grey_zone
                }
                .validate()
                .is_err()
            );
        }
        assert!(Tolerance::default().validate().is_ok());
    }
}
