//! What the picture adds for a hand with limits or an object: the pose in the elbow modes the
//! interference check chose, the object's outline at that pose, each limited joint's range as a
//! light sector, the elbow modes `a`/`b` and the links in collision.
//!
//! All of it is drawn only for such a hand ([`Limited::of`]), so a hand without either is drawn
//! as it always was.

use std::f64::consts::{FRAC_PI_2, PI};

use handsynth_workspace::interference::{Interference, LinkRef, Obstacle};
use handsynth_workspace::limits::{AngleRange, FingerLimits};
use handsynth_workspace::workspace::FingerPose;
use handsynth_workspace::{PlanarHand, Point, Witness, Workspace, forward};

use super::Frame;
use crate::svg_writer::{SvgWriter, n};

/// The radius of the sector at a finger's base, as a share of its proximal link, and of those
/// at the elbow and the contact, as a share of its distal link: large enough to read the
/// range, small enough to stay near its joint.
const BASE_SECTOR: f64 = 0.35;
/// See [`BASE_SECTOR`]; the contact's is smaller, since the contacts crowd round the object.
const ELBOW_SECTOR: f64 = 0.3;
/// See [`BASE_SECTOR`].
const CONTACT_SECTOR: f64 = 0.22;
/// The least radius of a sector, pixels: a smaller one could not be seen.
const SECTOR_MIN_PX: f64 = 9.0;
/// The largest, pixels: a finger drawn at a large scale keeps its sectors about its joints.
const SECTOR_MAX_PX: f64 = 70.0;
/// The sectors' fill opacity: light, under the fingers.
pub(super) const SECTOR_OPACITY: f64 = 0.16;

/// The attributes of the object's outline: black, thin, a light fill that lets the region
/// under it show.
pub(super) const OUTLINE_ATTRS: &str = r##"class="object-outline" fill="#000000" fill-opacity="0.07" stroke="#000000" stroke-width="1.3" stroke-linejoin="round""##;

/// The elbow mode of the `k`th pose of `witness` the picture shows (an index into its
/// `configurations`): the interference check's choice when it made one; else the first within
/// the finger's limits; else the first.
pub(super) fn shown_mode(witness: &Witness, k: usize) -> usize {
    witness
        .interference
        .as_ref()
        .and_then(|i| i.modes.get(k).copied())
        .filter(|&m| m < 2)
        .or_else(|| {
            witness
                .fingers
                .get(k)
                .and_then(|pose| pose.within_limits)
                .and_then(|w| w.iter().position(|&ok| ok))
        })
        .unwrap_or(0)
}

/// The joint positions (base … tip) of the finger of `pose` in its configuration `mode`.
pub(super) fn finger_points(hand: &PlanarHand, pose: &FingerPose, mode: usize) -> Vec<Point> {
    pose.finger
        .checked_sub(1)
        .and_then(|i| hand.fingers.get(i))
        .zip(pose.configurations.get(mode))
        .map(|(f, c)| forward(f, c))
        .unwrap_or_default()
}

/// A hand with limits or an object, as the picture needs it.
pub(super) struct Limited {
    /// Each finger's effective limits (its contact's cut by the outline), as the computation
    /// used them; all `None` for a hand that does not validate (its limits are not trusted).
    limits: Vec<Option<FingerLimits>>,
}

impl Limited {
    /// `Some` if `hand` has limits or an object, or `workspace` says it was computed with them.
    pub(super) fn of(hand: &PlanarHand, workspace: &Workspace) -> Option<Limited> {
        // `FingerLimits::of` indexes the limits it is given: only a valid hand is asked.
        let limits: Vec<Option<FingerLimits>> = if hand.validate().is_ok() {
            (1..=hand.fingers.len())
                .map(|k| FingerLimits::of(hand, k).ok().flatten())
                .collect()
        } else {
            vec![None; hand.fingers.len()]
        };
        let interference = workspace
            .witness
            .as_ref()
            .is_some_and(|w| w.interference.is_some());
        (workspace.limited
            || interference
            || hand.object.is_some()
            || limits.iter().any(Option::is_some))
        .then_some(Limited { limits })
    }

    /// Finger `finger`'s (1-based) limits, if any.
    fn of_finger(&self, finger: usize) -> Option<&FingerLimits> {
        finger
            .checked_sub(1)
            .and_then(|i| self.limits.get(i))
            .and_then(Option::as_ref)
    }
}

/// The object's outline in pixels, placed at the witness (`P`, φ), if the hand has one with at
/// least three vertices on the page.
pub(super) fn outline_px(
    hand: &PlanarHand,
    witness: &Witness,
    phi: f64,
    frame: &Frame,
) -> Option<Vec<(f64, f64)>> {
    let points: Vec<(f64, f64)> = hand
        .object
        .as_ref()?
        .placed(witness.point, phi)
        .into_iter()
        .filter_map(|p| frame.px(p))
        .collect();
    (points.len() > 2).then_some(points)
}

/// The SVG path of the sector about pixel `c` of radius `r` pixels over the world directions
/// `range` (counter-clockwise from its start), split into arcs of at most a quarter turn so no
/// arc command is ambiguous.
pub(super) fn sector_path(c: (f64, f64), r: f64, range: AngleRange) -> Option<String> {
    let ok = |v: f64| v.is_finite() && v.abs() < 1e7;
    if !(ok(c.0) && ok(c.1) && ok(r) && r > 0.0 && ok(range.start) && ok(range.width)) {
        return None;
    }
    let width = range.width.clamp(0.0, 2.0 * PI);
    // World angles, y up, to the screen's, y down.
    let at = |t: f64| (c.0 + r * t.cos(), c.1 - r * t.sin());
    let count = (width / FRAC_PI_2).ceil().clamp(1.0, 4.0) as usize;
    let p0 = at(range.start);
    let mut d = format!("M{} {} L{} {}", n(c.0), n(c.1), n(p0.0), n(p0.1));
    for k in 1..=count {
        let p = at(range.start + width * k as f64 / count as f64);
        // World counter-clockwise is screen clockwise: sweep-flag 0.
        d.push_str(&format!(" A{} {} 0 0 0 {} {}", n(r), n(r), n(p.0), n(p.1)));
    }
    d.push_str(" Z");
    Some(d)
}

/// A sector's radius in pixels: `share` of the world length `link`, within the bounds.
fn sector_radius(frame: &Frame, link: f64, share: f64) -> Option<f64> {
    frame
        .len(share * link)
        .map(|r| r.clamp(SECTOR_MIN_PX, SECTOR_MAX_PX))
}

/// Draws the sectors of the limited joints of the finger of `pose`, whose joints are `points`
/// (base, elbow, tip) in the mode shown: the range of θ1 at the base, of the distal link's
/// direction θ1 + θ2 at the elbow (θ1 as shown), and of the distal link's direction from the
/// contact ψ + φ at the tip.
pub(super) fn draw_sectors(
    w: &mut SvgWriter,
    frame: &Frame,
    hand: &PlanarHand,
    limited: &Limited,
    pose: &FingerPose,
    mode: usize,
    phi: f64,
) {
    let colour = super::finger_colour(pose.finger.saturating_sub(1));
    let Some(limits) = limited.of_finger(pose.finger) else {
        return;
    };
    let Some(finger) = pose.finger.checked_sub(1).and_then(|i| hand.fingers.get(i)) else {
        return;
    };
    let points = finger_points(hand, pose, mode);
    let (&[l1, l2], [base, elbow, tip]) = (finger.links.as_slice(), points.as_slice()) else {
        return;
    };
    let theta1 = pose
        .configurations
        .get(mode)
        .and_then(|c| c.joint_angles.first().copied());
    let attrs = format!(
        r#"class="limit-sector" fill="{colour}" fill-opacity="{SECTOR_OPACITY}" stroke="{colour}" stroke-opacity="0.6" stroke-width="1" stroke-linejoin="round""#
    );
    let elbow_range = limits.theta2.zip(theta1).map(|(r, t1)| AngleRange {
        start: r.start + t1,
        width: r.width,
    });
    let contact_range = limits.psi.map(|r| AngleRange {
        start: r.start + phi,
        width: r.width,
    });
    for (at, range, link, share) in [
        (*base, limits.theta1, l1, BASE_SECTOR),
        (*elbow, elbow_range, l2, ELBOW_SECTOR),
        (*tip, contact_range, l2, CONTACT_SECTOR),
    ] {
        if let (Some(range), Some(c), Some(r)) =
            (range, frame.px(at), sector_radius(frame, link, share))
            && let Some(d) = sector_path(c, r, range)
        {
            w.path(&d, &attrs);
        }
    }
}

/// The links (finger, link; 1-based) in a collision at the pose shown: both links of a
/// crossing, and a link that enters the object.
fn colliding_links(interference: Option<&Interference>) -> Vec<LinkRef> {
    let mut links = Vec::new();
    for c in interference.map_or(&[][..], |i| &i.collisions[..]) {
        links.push(c.link);
        if let Obstacle::Link(other) = c.with {
            links.push(other);
        }
    }
    links.sort_by_key(|l| (l.finger, l.link));
    links.dedup();
    links
}

/// The attributes of the mark under a link in collision: a wide dashed stroke in the warning
/// colour `warn`, which [`COLLISION_GAP_ATTRS`] and the finger's own stroke over it leave as a
/// dashed edge either side.
pub(super) fn collision_attrs(warn: &str) -> String {
    format!(
        r#"class="collision" fill="none" stroke="{warn}" stroke-width="12" stroke-dasharray="4 3" stroke-linecap="butt""#
    )
}

/// A white stroke between the dashed edge and the finger's stroke, so that a finger drawn in a
/// colour near the warning's stays its own.
pub(super) const COLLISION_GAP_ATTRS: &str =
    r##"fill="none" stroke="#ffffff" stroke-width="8" stroke-linecap="butt""##;

/// Marks, under the fingers, the links of `witness`'s pose that are in a collision: all the
/// dashed edges first, then the gaps, so that no mark covers another finger's link.
pub(super) fn draw_collisions(
    w: &mut SvgWriter,
    frame: &Frame,
    hand: &PlanarHand,
    witness: &Witness,
    warn: &str,
) {
    let colliding = colliding_links(witness.interference.as_ref());
    if colliding.is_empty() {
        return;
    }
    let mut segments = Vec::new();
    for (k, pose) in witness.fingers.iter().enumerate() {
        let joints: Vec<Option<(f64, f64)>> = finger_points(hand, pose, shown_mode(witness, k))
            .into_iter()
            .map(|p| frame.px(p))
            .collect();
        for l in colliding.iter().filter(|l| l.finger == pose.finger) {
            let ends = l
                .link
                .checked_sub(1)
                .and_then(|i| joints.get(i).copied().flatten())
                .zip(joints.get(l.link).copied().flatten());
            segments.extend(ends);
        }
    }
    let dashed = collision_attrs(warn);
    for &(a, b) in &segments {
        w.line(a, b, &dashed);
    }
    for &(a, b) in &segments {
        w.line(a, b, COLLISION_GAP_ATTRS);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sectors_are_closed_and_split_into_quarter_turns() {
        let d = sector_path(
            (100.0, 100.0),
            20.0,
            AngleRange {
                start: 0.0,
                width: 1.5 * PI,
            },
        )
        .expect("a sector");
        assert!(d.starts_with("M100.00 100.00 L120.00 100.00"), "{d}");
        assert_eq!(d.matches(" A").count(), 3, "{d}");
        assert!(
            d.ends_with("100.00 120.00 Z"),
            "ends a three-quarter turn on, below: {d}"
        );
        for bad in [f64::NAN, f64::INFINITY] {
            assert!(
                sector_path(
                    (bad, 0.0),
                    1.0,
                    AngleRange {
                        start: 0.0,
                        width: 1.0
                    }
                )
                .is_none()
            );
            assert!(
                sector_path(
                    (0.0, 0.0),
                    1.0,
                    AngleRange {
                        start: bad,
                        width: 1.0
                    }
                )
                .is_none()
            );
        }
    }
}
