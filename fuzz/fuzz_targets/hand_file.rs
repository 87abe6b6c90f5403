//! The hand-file parser, `PlanarHand::from_toml`: it never panics; an error is one line that
//! points inside the file; what it accepts is exactly a list of `[[finger]]` tables of `base`
//! (two numbers), `links` (numbers) and `contact` (two numbers), read independently here from
//! the TOML, validates, survives writing out and reading back, and gives finite answers (scale,
//! tolerance, annuli, the workspace at φ = 0). Conversely a file of that shape with values in
//! the documented ranges is accepted.

#![no_main]

use handsynth_fuzz::check_error_line;
use handsynth_workspace::{HandError, Outcome, PlanarFinger, PlanarHand, constant_orientation};
use libfuzzer_sys::fuzz_target;

/// Fingers beyond which the workspace is not computed (its cost grows like the cube of the
/// count; eight is the web page's bound).
const MAX_COMPUTED_FINGERS: usize = 8;

/// The documented bound on a hand's finger count (issue 12, defect 6): a well-formed file of at
/// most this many fingers must be accepted.
const ACCEPTED_FINGERS: usize = handsynth_workspace::MAX_HAND_FINGERS;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let parsed = PlanarHand::from_toml(text);
    let expected = reading(text);
    match parsed {
        Err(e) => {
            check_error_line("from_toml", &e.to_string());
            check_position(text, &e);
            if let Some(fingers) = expected
                && (2..=ACCEPTED_FINGERS).contains(&fingers.len())
                && fingers.iter().all(in_documented_ranges)
                && limits_fit(&fingers)
            {
                panic!("a well-formed hand with values in range was refused: {e}");
            }
        }
        Ok(hand) => {
            let Some(fingers) = expected else {
                panic!(
                    "accepted a file that is not a list of well-formed [[finger]] tables: {hand:?}"
                );
            };
            assert_eq!(hand.fingers, fingers, "the hand read is not the file's");
            assert_eq!(
                hand.validate(),
                Ok(()),
                "an accepted hand does not validate"
            );
            check_answers(&hand);
            // Written out and read back: the same hand.
            let written = toml::to_string(&hand).expect("a hand serialises as TOML");
            let again = PlanarHand::from_toml(&written)
                .unwrap_or_else(|e| panic!("the hand written out is refused: {e}\n{written}"));
            assert_eq!(again, hand, "written out and read back, the hand changed");
        }
    }
});

/// The line (and column) an error names lie inside the file.
fn check_position(text: &str, e: &HandError) {
    let lines = text.split('\n').count();
    let line = match e {
        HandError::Parse { line, column, .. } => {
            assert!(*column >= 1, "{e}");
            *line
        }
        HandError::Invalid { line, .. } => *line,
        _ => return,
    };
    assert!(
        (1..=lines).contains(&line),
        "{e}: line {line} of a file of {lines}"
    );
}

/// The fingers of `text` read straight from its TOML, if it is exactly a top-level `finger`
/// array of tables with the keys `base`, `links` and `contact` (and optionally
/// `joint_limits_deg`, a list of pairs of numbers, and `contact_limits_deg`, a pair) and
/// nothing else, `base` and `contact` arrays of two numbers, `links` an array of numbers
/// (integers read as floats).
fn reading(text: &str) -> Option<Vec<PlanarFinger>> {
    let table: toml::Table = toml::from_str(text).ok()?;
    if table.len() != 1 {
        return None;
    }
    let fingers = table.get("finger")?.as_array()?;
    fingers
        .iter()
        .map(|f| {
            let f = f.as_table()?;
            let optional = ["joint_limits_deg", "contact_limits_deg"];
            let required = ["base", "links", "contact"];
            if !required.iter().all(|k| f.contains_key(*k))
                || !f
                    .keys()
                    .all(|k| required.contains(&k.as_str()) || optional.contains(&k.as_str()))
            {
                return None;
            }
            let number = |v: &toml::Value| match v {
                toml::Value::Float(x) => Some(*x),
                toml::Value::Integer(i) => Some(*i as f64),
                _ => None,
            };
            let numbers = |key: &str| -> Option<Vec<f64>> {
                f.get(key)?.as_array()?.iter().map(number).collect()
            };
            let point = |key: &str| -> Option<[f64; 2]> { numbers(key)?.try_into().ok() };
            let pair = |v: &toml::Value| -> Option<[f64; 2]> {
                v.as_array()?
                    .iter()
                    .map(number)
                    .collect::<Option<Vec<_>>>()?
                    .try_into()
                    .ok()
            };
            let joint_limits_deg = match f.get("joint_limits_deg") {
                None => None,
                Some(v) => Some(v.as_array()?.iter().map(pair).collect::<Option<Vec<_>>>()?),
            };
            let contact_limits_deg = match f.get("contact_limits_deg") {
                None => None,
                Some(v) => Some(pair(v)?),
            };
            Some(PlanarFinger {
                base: point("base")?,
                links: numbers("links")?,
                contact: point("contact")?,
                joint_limits_deg,
                contact_limits_deg,
                // (A file with `actuated` keys is not read here: see the key check above.)
                actuated: None,
            })
        })
        .collect()
}

/// The documented ranges (`HandError::BadLength`, `BadCoordinate`): links from 1e-100 to
/// 1e100, coordinates of magnitude at most 1e100, at least one link.
fn in_documented_ranges(f: &PlanarFinger) -> bool {
    let limit =
        |[lo, hi]: [f64; 2]| lo.abs() <= 1e100 && hi.abs() <= 1e100 && lo <= hi && hi - lo <= 360.0;
    !f.links.is_empty()
        && f.links.iter().all(|l| (1e-100..=1e100).contains(l))
        && f.base.iter().chain(&f.contact).all(|x| x.abs() <= 1e100)
        && f.joint_limits_deg
            .as_ref()
            .is_none_or(|l| l.len() == f.links.len() && l.iter().all(|&j| limit(j)))
        && f.contact_limits_deg.is_none_or(limit)
}

/// Whether the fingers may be one hand: limits narrower than a turn need every finger to have
/// two links (`HandError::LimitsNeedTwoLinks`).
fn limits_fit(fingers: &[PlanarFinger]) -> bool {
    let narrow = |l: &[f64; 2]| l[1] - l[0] < 360.0;
    let limited = fingers.iter().any(|f| {
        f.contact_limits_deg.as_ref().is_some_and(narrow)
            || f.joint_limits_deg.iter().flatten().any(narrow)
    });
    !limited || fingers.iter().all(|f| f.links.len() == 2)
}

/// Every answer about an accepted hand is finite, and the workspace's measures make sense.
fn check_answers(hand: &PlanarHand) {
    let scale = hand.scale();
    assert!(scale.is_finite() && scale > 0.0, "scale {scale}");
    let tol = hand.tolerance();
    for v in [tol.scale, tol.length, tol.angle, tol.area] {
        assert!(v.is_finite() && v > 0.0, "tolerance {tol:?}");
    }
    for phi in [0.0, 1.0, -2.5, std::f64::consts::PI] {
        for a in hand.annuli(phi) {
            assert!(
                a.center.x.is_finite()
                    && a.center.y.is_finite()
                    && a.outer.is_finite()
                    && a.inner.is_finite()
                    && a.outer >= a.inner
                    && a.inner >= 0.0,
                "annulus {a:?} at {phi}"
            );
        }
    }
    if hand.fingers.len() > MAX_COMPUTED_FINGERS {
        return;
    }
    let w = constant_orientation(hand, 0.0).expect("an accepted hand has a workspace");
    let r = &w.region;
    assert!(
        r.area.is_finite() && r.area >= 0.0,
        "area {} ({:?})",
        r.area,
        w.outcome
    );
    assert!(
        r.perimeter.is_finite() && r.perimeter >= 0.0,
        "perimeter {}",
        r.perimeter
    );
    if let Some(b) = r.bbox {
        assert!(
            b.iter().all(|v| v.is_finite()) && b[0] <= b[2] && b[1] <= b[3],
            "bbox {b:?}"
        );
    }
    for arc in &r.arcs {
        let c = arc.circle;
        assert!(
            [c.center.x, c.center.y, c.radius, arc.start, arc.sweep]
                .iter()
                .all(|v| v.is_finite()),
            "arc {arc:?}"
        );
    }
    if let Some(witness) = &w.witness {
        assert!(witness.point.x.is_finite() && witness.point.y.is_finite());
    }
    // "A position of P with the finger poses, unless empty"; "why it is empty, if it is".
    assert_eq!(
        w.outcome == Outcome::Empty,
        w.witness.is_none(),
        "{:?} with witness {:?}",
        w.outcome,
        w.witness
    );
    assert_eq!(w.outcome == Outcome::Empty, w.ruled_out_by.is_some());
    let smallest = w
        .annuli
        .iter()
        .map(|a| a.area())
        .fold(f64::INFINITY, f64::min);
    assert!(
        r.area <= smallest * (1.0 + 1e-9) + tol.area,
        "area {} above the smallest annulus's {smallest}",
        r.area
    );
}
