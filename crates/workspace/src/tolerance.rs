//! The one tolerance policy of the crate: every comparison of lengths, angles and areas that
//! cannot be decided exactly goes through a [`Tolerance`], scaled to the size of the problem.

use serde::Serialize;

/// Comparison slack for one problem, derived from its size.
///
/// Lengths within [`length`](Tolerance::length) of each other are equal: two circles whose
/// centres and radii agree that closely are the same circle, a distance that close to a sum of
/// radii is a tangency, a point that close to a disk is in it. Angles within
/// [`angle`](Tolerance::angle) radians split a circle at the same place. Areas below
/// [`area`](Tolerance::area) are zero.
///
/// All three come from [`RELATIVE`](Tolerance::RELATIVE) and the problem's `scale` (for a hand:
/// its largest coordinate or reach): `length = RELATIVE·scale`, `area = RELATIVE·scale²`,
/// `angle = RELATIVE`. `RELATIVE = 1e-9` sits well above f64 rounding in the intersection
/// formulas (about 1e-15 relative, amplified near tangency to about 1e-8 in the positions of
/// the crossing points, not in their existence) and well below any feature a designer draws.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Tolerance {
    /// The problem's size, in its own length unit.
    pub scale: f64,
    /// Slack for lengths.
    pub length: f64,
    /// Slack for angles, radians.
    pub angle: f64,
    /// Slack for areas.
    pub area: f64,
}

impl Tolerance {
    /// The relative slack every tolerance is built from.
    pub const RELATIVE: f64 = 1e-9;

    /// The tolerance for a problem of size `scale` (taken as 1 if not positive and finite).
    pub fn for_scale(scale: f64) -> Tolerance {
        let scale = if scale.is_finite() && scale > 0.0 {
            scale
        } else {
            1.0
        };
        Tolerance {
            scale,
            length: Self::RELATIVE * scale,
            angle: Self::RELATIVE,
            area: Self::RELATIVE * scale * scale,
        }
    }

    /// `a ≈ b` as lengths.
    pub fn same_length(&self, a: f64, b: f64) -> bool {
        (a - b).abs() <= self.length
    }
}
