//! Planar hands: fingers as revolute chains from base points, touching the object at fixed
//! points of its frame (point contact with friction, a revolute pair, as in the report).

use serde::{Deserialize, Deserializer, Serialize};

use crate::geometry::{Circle, Point};
use crate::object::ObjectShape;
use crate::tolerance::Tolerance;

/// Bad input for a hand: the field and what was expected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HandError {
    /// A length that is negative, zero where it must be positive, not finite, or beyond
    /// 1e100 (or, for a non-zero length, below 1e-100).
    #[error("{field} = {value:?}: expected {expected}")]
    BadLength {
        /// Which field, e.g. `finger 2 links[1]`.
        field: String,
        /// The value given.
        value: f64,
        /// What a length there must be, e.g. `a positive finite length`.
        expected: &'static str,
    },
    /// A coordinate that is not finite, or of magnitude beyond 1e100.
    #[error("{field} = {value:?}: expected a finite coordinate of magnitude at most 1e100")]
    BadCoordinate {
        /// Which field.
        field: String,
        /// The value given.
        value: f64,
    },
    /// A finger without links.
    #[error("finger {finger} has no links: expected at least one link length")]
    NoLinks {
        /// The finger, 1-based.
        finger: usize,
    },
    /// Fewer than two fingers.
    #[error("a hand has {count} finger(s): expected at least 2")]
    TooFewFingers {
        /// How many were given.
        count: usize,
    },
    /// More fingers than [`MAX_HAND_FINGERS`].
    #[error("a hand has {count} fingers: expected at most {MAX_HAND_FINGERS}")]
    TooManyFingers {
        /// How many were given.
        count: usize,
    },
    /// An angle that is not finite.
    #[error("{field} = {value}: expected a finite angle")]
    BadAngle {
        /// Which field.
        field: String,
        /// The value given.
        value: f64,
    },
    /// A hand file that is not valid TOML or not of the expected shape.
    #[error("line {line}, column {column}: {message}")]
    Parse {
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// What is wrong.
        message: String,
    },
    /// A range of orientations whose start is after its end.
    #[error("orientation range {start}..{end} rad: expected start ≤ end")]
    BadRange {
        /// The start given, radians.
        start: f64,
        /// The end given, radians.
        end: f64,
    },
    /// A joint or contact limit that is not a finite interval `lo ≤ hi` at most a turn wide.
    #[error("{field} = [{lo}, {hi}]: expected {expected}")]
    BadLimit {
        /// Which limit, e.g. `finger 2 joint_limits_deg[1]`.
        field: String,
        /// The interval's start given, degrees.
        lo: f64,
        /// Its end, degrees.
        hi: f64,
        /// What a limit must be.
        expected: &'static str,
    },
    /// Joint limits for a number of joints other than the finger has.
    #[error(
        "finger {finger} joint_limits_deg has {given} interval(s): expected {joints}, one per joint (the finger has {joints} link(s))"
    )]
    LimitCount {
        /// The finger, 1-based.
        finger: usize,
        /// How many intervals were given.
        given: usize,
        /// How many joints the finger has.
        joints: usize,
    },
    /// A finger of other than two links in a hand with limits.
    #[error(
        "finger {finger} has {links} link(s) in a hand with limits: the workspace with limits is computed exactly when every finger has two links (give every finger two links, or no limits narrower than a turn)"
    )]
    LimitsNeedTwoLinks {
        /// The finger, 1-based.
        finger: usize,
        /// How many links it has.
        links: usize,
    },
    /// An `actuated` list that repeats a joint, or drives a finger of other than two links.
    #[error("finger {finger} actuated {what}")]
    BadActuation {
        /// The finger, 1-based.
        finger: usize,
        /// What is wrong.
        what: String,
    },
    /// An object outline that is not a simple polygon.
    #[error("object outline {fault}")]
    BadOutline {
        /// What is wrong with it.
        fault: String,
    },
    /// A contact that is not on the object's outline.
    #[error(
        "finger {finger} contact [{x}, {y}] is {distance:.3e} from the object's outline: expected it on the outline (within the tolerance {tolerance:.1e})"
    )]
    ContactOffOutline {
        /// The finger, 1-based.
        finger: usize,
        /// The contact's coordinates, object frame.
        x: f64,
        /// Its ordinate.
        y: f64,
        /// Its distance from the outline.
        distance: f64,
        /// The tolerance's length.
        tolerance: f64,
    },
    /// Contact limits that the object's outline leaves empty or cuts in two.
    #[error(
        "finger {finger} contact_limits_deg = [{lo}, {hi}]: the directions that do not enter the object run from {free_lo}° to {free_hi}°, which {what}"
    )]
    ContactAgainstOutline {
        /// The finger, 1-based.
        finger: usize,
        /// The limit given, degrees.
        lo: f64,
        /// Its end.
        hi: f64,
        /// Where the free directions start, degrees.
        free_lo: f64,
        /// Where they end, degrees.
        free_hi: f64,
        /// What goes wrong, in words.
        what: &'static str,
    },
    /// Limits the analysis cannot yet take exactly.
    #[error("{what}: {why}")]
    Unsupported {
        /// What was asked.
        what: String,
        /// Why it is refused.
        why: &'static str,
    },
    /// A value of a hand file that is out of range.
    #[error("line {line}: {source}")]
    Invalid {
        /// 1-based line of the offending value.
        line: usize,
        /// What is wrong with it.
        source: Box<HandError>,
    },
}

/// The most fingers a hand may have. The orientation analysis looks at every triple of the
/// fingers' circles and decides the workspace between its events, so its cost grows like the
/// fifth power of the count (measured: 10 fingers 0.2 s, 16 fingers 1.5 s, 20 fingers 5 s, 30
/// fingers 37 s; a hand file of 116,000 fingers never finished). Real hands have at most a
/// handful; at this bound every command answers within about two seconds.
pub const MAX_HAND_FINGERS: usize = 16;

/// One finger: a revolute chain from `base`, touching the object at `contact`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanarFinger {
    /// The proximal joint, `E_i`, in the hand frame.
    #[serde(deserialize_with = "point2")]
    pub base: Point2,
    /// Link lengths `l_i1, l_i2, …`, proximal first.
    pub links: Vec<f64>,
    /// The contact point `p_i`: seen from the object's reference point `P`, in the object's
    /// frame (at orientation φ = 0 it is also the hand frame's direction).
    #[serde(deserialize_with = "point2")]
    pub contact: Point2,
    /// Joint limits, degrees: one `[lo, hi]` per joint, `θ1` (the proximal joint's absolute
    /// angle from the hand frame's +x axis) then `θ2` (the elbow: from the proximal link's
    /// direction to the distal link's, counter-clockwise positive; its sign is the working
    /// mode), then one per further link; `lo ≤ hi`, `hi − lo ≤ 360`, taken modulo 360. None:
    /// every joint turns freely (see `limits`).
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "intervals"
    )]
    pub joint_limits_deg: Option<Vec<Point2>>,
    /// Limits of the contact joint `ψ`, degrees: the direction from the contact back along
    /// the distal link, in the object's frame (its absolute angle less φ).
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "interval"
    )]
    pub contact_limits_deg: Option<Point2>,
    /// The joints an actuator drives, `["base"]`, `["elbow"]` or `["base", "elbow"]` (for the
    /// singularity loci, `handsynth-actuation`); none: the finger is not driven. A hand file
    /// with no `actuated` key anywhere says nothing of its actuation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub actuated: Option<Vec<DrivenJoint>>,
}

/// A joint of a two-link finger that an actuator can drive (the contact joint never is).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DrivenJoint {
    /// The proximal joint `θ1`, at the palm.
    Base,
    /// The elbow `θ2`.
    Elbow,
}

/// `[x, y]` as it appears in files and JSON.
pub type Point2 = [f64; 2];

/// Reads a [`Point2`] that is exactly two numbers: serde's own array reader stops after two and
/// lets a third value, or any junk after the second, pass unseen.
fn point2<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Point2, D::Error> {
    let values = Vec::<f64>::deserialize(deserializer)?;
    <Point2>::try_from(values.as_slice()).map_err(|_| {
        serde::de::Error::invalid_length(values.len(), &"a point [x, y] of two numbers")
    })
}

/// Reads a limit `[lo, hi]` that is exactly two numbers.
fn interval<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Option<Point2>, D::Error> {
    let values = Vec::<f64>::deserialize(deserializer)?;
    <Point2>::try_from(values.as_slice())
        .map(Some)
        .map_err(|_| {
            serde::de::Error::invalid_length(values.len(), &"a limit [lo, hi] of two numbers")
        })
}

/// Reads a list of limits, each exactly two numbers.
fn intervals<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Option<Vec<Point2>>, D::Error> {
    let lists = Vec::<Vec<f64>>::deserialize(deserializer)?;
    lists
        .iter()
        .map(|values| {
            <Point2>::try_from(values.as_slice()).map_err(|_| {
                serde::de::Error::invalid_length(values.len(), &"a limit [lo, hi] of two numbers")
            })
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

fn pt(p: Point2) -> Point {
    Point::new(p[0], p[1])
}

impl PlanarFinger {
    /// The base point `E_i`.
    pub fn base_point(&self) -> Point {
        pt(self.base)
    }

    /// The contact vector `p_i`.
    pub fn contact_vector(&self) -> Point {
        pt(self.contact)
    }

    /// Outer reach radius: the sum of the links.
    pub fn outer_radius(&self) -> f64 {
        self.links.iter().sum()
    }

    /// Inner reach radius: `max(0, 2·max l − Σ l)` (for two links, `|l1 − l2|`).
    pub fn inner_radius(&self) -> f64 {
        let longest = self.links.iter().copied().fold(0.0, f64::max);
        (2.0 * longest - self.outer_radius()).max(0.0)
    }

    /// Where `P` must be for the tip to reach the contact at orientation `phi`:
    /// the centre `C_i = E_i − R(φ) p_i` of the finger's annulus of `P`.
    pub fn annulus_center(&self, phi: f64) -> Point {
        self.base_point() - self.contact_vector().rotated(phi)
    }

    /// The contact point `B_i = P + R(φ) p_i` in the hand frame.
    pub fn tip_target(&self, object: Point, phi: f64) -> Point {
        object + self.contact_vector().rotated(phi)
    }
}

/// A planar hand: two or more fingers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanarHand {
    /// The fingers, in order.
    #[serde(rename = "finger")]
    pub fingers: Vec<PlanarFinger>,
    /// The object's shape, if given: it limits every contact joint to the directions that do
    /// not enter the object ([`ObjectShape::free_directions`]) and the interference check
    /// tests the links against it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub object: Option<ObjectShape>,
}

/// The report's symmetric hand: base side `L`, equal links on every finger, an equilateral
/// grasp triangle of circumradius `l3`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SymmetricHand {
    /// `L`, the side of the base triangle.
    pub base_side: f64,
    /// `l1`, the proximal link of every finger.
    pub l1: f64,
    /// `l2`, the distal link of every finger.
    pub l2: f64,
    /// `l3`, the circumradius of the grasp triangle.
    pub grasp_radius: f64,
}

impl SymmetricHand {
    /// Checks the lengths: `L`, `l1`, `l2` positive, `l3` non-negative, all finite.
    pub fn validate(&self) -> Result<(), HandError> {
        positive("base side", self.base_side)?;
        positive("l1", self.l1)?;
        positive("l2", self.l2)?;
        non_negative("grasp radius", self.grasp_radius)?;
        Ok(())
    }

    /// The hand: `E_1 = (0, 0)`, `E_2 = (L, 0)`, `E_3 = (L/2, √3 L/2)`; at φ = 0 contact `i`
    /// sits at `P − l3·u(θ_i)`, `θ_i` the direction from `E_i` to the base triangle's centre,
    /// so that `C_i = E_i + l3·u(φ + θ_i)`: the report's coordinates of `C_1, C_2, C_3`.
    pub fn hand(&self) -> Result<PlanarHand, HandError> {
        self.validate()?;
        let fingers = self
            .bases_and_contacts()
            .iter()
            .map(|&(b, p)| PlanarFinger {
                base: [b.x, b.y],
                links: vec![self.l1, self.l2],
                contact: [p.x, p.y],
                ..Default::default()
            })
            .collect();
        Ok(PlanarHand {
            object: None,
            fingers,
        })
    }

    /// Each finger's base and contact (in the object's frame), as [`hand`](Self::hand) places
    /// them: the bases at the corners of the palm's triangle, each contact `l3` from the
    /// object's centre, towards the base.
    pub fn bases_and_contacts(&self) -> [(Point, Point); 3] {
        let l = self.base_side;
        let bases = [[0.0, 0.0], [l, 0.0], [l / 2.0, 3f64.sqrt() / 2.0 * l]];
        let centre = self.palm_centre();
        bases.map(|b| {
            let theta = (centre - pt(b)).angle();
            (pt(b), Point::unit(theta) * (-self.grasp_radius))
        })
    }

    /// The centre of the palm's triangle, about which a third of a turn carries each base onto
    /// the next (and each contact, with the object there, onto the next).
    pub fn palm_centre(&self) -> Point {
        let l = self.base_side;
        Point::new(l / 2.0, l / (2.0 * 3f64.sqrt()))
    }

    /// The report's Eq. 20: the circumradius of `C_1C_2C_3`,
    /// `√(l3² + L²/3 − (2/√3)·l3·L·cos φ)`.
    pub fn centre_circumradius(&self, phi: f64) -> f64 {
        let (l, l3) = (self.base_side, self.grasp_radius);
        (l3 * l3 + l * l / 3.0 - 2.0 / 3f64.sqrt() * l3 * l * phi.cos())
            .max(0.0)
            .sqrt()
    }
}

/// The report's hand made real: limits given in finger 1's frame — finger `i`'s frame is the
/// hand frame turned by `(i − 1)·120°`, so its `θ1` and `ψ` limits turn with it and its `θ2`
/// limit does not — and, optionally, the grasp triangle as the object's outline.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct SymmetricLimits {
    /// `θ1` then `θ2` of finger 1, degrees.
    pub joints: Option<[[f64; 2]; 2]>,
    /// `ψ` of finger 1, degrees.
    pub contact: Option<[f64; 2]>,
    /// Whether the object is the grasp triangle (through the three contacts).
    pub triangle: bool,
}

impl SymmetricLimits {
    /// Whether it sets nothing: the report's hand as it is.
    pub fn is_none(&self) -> bool {
        self.joints.is_none() && self.contact.is_none() && !self.triangle
    }

    /// `hand` (the report's, from [`SymmetricHand::hand`]) with these limits and object,
    /// checked.
    pub fn apply(&self, mut hand: PlanarHand) -> Result<PlanarHand, HandError> {
        for (i, f) in hand.fingers.iter_mut().enumerate() {
            let turn = 120.0 * i as f64;
            let turned = |[a, b]: [f64; 2]| [a + turn, b + turn];
            if let Some([t1, t2]) = self.joints {
                f.joint_limits_deg = Some(vec![turned(t1), t2]);
            }
            f.contact_limits_deg = self.contact.map(turned);
        }
        if self.triangle {
            hand.object = Some(ObjectShape {
                outline: hand.fingers.iter().map(|f| f.contact).collect(),
            });
        }
        hand.validate()?;
        Ok(hand)
    }
}

/// The largest magnitude of a hand's lengths and coordinates, and 1/it the smallest non-zero
/// length: the geometry squares them (areas, squared distances), and the squares, with the
/// tolerance's `1e-9` relative slack, must stay well inside f64's range. (A hand of size 1e300 overflowed
/// to "empty"; at size 1e-150 the tolerance's area slack, 1e-9·scale², is subnormal.)
pub const MAGNITUDE: f64 = 1e100;

/// Whether `value`'s magnitude is 0 or within `MAGNITUDE`'s range (from 1/it to it).
pub fn in_range(value: f64) -> bool {
    value == 0.0 || (1.0 / MAGNITUDE..=MAGNITUDE).contains(&value.abs())
}

/// A field's name in an error: a literal, or made only when the value is bad (a hand is
/// checked once a design in sweeps: its names are formatted only for the message).
trait FieldName {
    fn name(self) -> String;
}

impl FieldName for &str {
    fn name(self) -> String {
        self.to_owned()
    }
}

impl<F: FnOnce() -> String> FieldName for F {
    fn name(self) -> String {
        self()
    }
}

fn positive(field: impl FieldName, value: f64) -> Result<f64, HandError> {
    let expected = if !(value.is_finite() && value > 0.0) {
        "a positive finite length"
    } else if !in_range(value) {
        "a positive length from 1e-100 to 1e100"
    } else {
        return Ok(value);
    };
    Err(HandError::BadLength {
        field: field.name(),
        value,
        expected,
    })
}

fn non_negative(field: &str, value: f64) -> Result<f64, HandError> {
    let expected = if !(value.is_finite() && value >= 0.0) {
        "a non-negative finite length"
    } else if !in_range(value) {
        "0 or a length from 1e-100 to 1e100"
    } else {
        return Ok(value);
    };
    Err(HandError::BadLength {
        field: field.name(),
        value,
        expected,
    })
}

fn finite(field: impl FieldName, value: f64) -> Result<f64, HandError> {
    if value.is_finite() && value.abs() <= MAGNITUDE {
        Ok(value)
    } else {
        Err(HandError::BadCoordinate {
            field: field.name(),
            value,
        })
    }
}

/// A limit `[lo, hi]`, degrees: finite, `lo ≤ hi`, at most a turn wide.
fn limit(field: impl FieldName, [lo, hi]: Point2) -> Result<(), HandError> {
    let expected =
        if !(lo.is_finite() && hi.is_finite() && lo.abs() <= MAGNITUDE && hi.abs() <= MAGNITUDE) {
            "finite angles in degrees, of magnitude at most 1e100"
        } else if lo > hi {
            "lo ≤ hi (degrees; an interval through 180° is written e.g. [150, 210])"
        } else if hi - lo > 360.0 {
            "an interval at most 360° wide"
        } else {
            return Ok(());
        };
    Err(HandError::BadLimit {
        field: field.name(),
        lo,
        hi,
        expected,
    })
}

impl PlanarHand {
    /// The fingers' mean length, each the sum of its links (1 for the report's hand of
    /// `l1 + l2 = 1`): the hand's size where a length must be made commensurate.
    pub fn mean_finger_length(&self) -> f64 {
        let total: f64 = self
            .fingers
            .iter()
            .map(|f| f.links.iter().sum::<f64>())
            .sum();
        total / self.fingers.len().max(1) as f64
    }

    /// Checks the hand: from two to [`MAX_HAND_FINGERS`] fingers, each with at least one
    /// positive finite link, finite coordinates, and limits (if any) one per joint, each a
    /// finite interval at most a turn wide.
    pub fn validate(&self) -> Result<(), HandError> {
        if self.fingers.len() < 2 {
            return Err(HandError::TooFewFingers {
                count: self.fingers.len(),
            });
        }
        if self.fingers.len() > MAX_HAND_FINGERS {
            return Err(HandError::TooManyFingers {
                count: self.fingers.len(),
            });
        }
        for (i, f) in self.fingers.iter().enumerate() {
            let n = i + 1;
            if f.links.is_empty() {
                return Err(HandError::NoLinks { finger: n });
            }
            for (k, &l) in f.links.iter().enumerate() {
                positive(|| format!("finger {n} links[{k}]"), l)?;
            }
            for (k, &v) in f.base.iter().enumerate() {
                finite(|| format!("finger {n} base[{k}]"), v)?;
            }
            for (k, &v) in f.contact.iter().enumerate() {
                finite(|| format!("finger {n} contact[{k}]"), v)?;
            }
            if let Some(limits) = &f.joint_limits_deg {
                if limits.len() != f.links.len() {
                    return Err(HandError::LimitCount {
                        finger: n,
                        given: limits.len(),
                        joints: f.links.len(),
                    });
                }
                for (k, &l) in limits.iter().enumerate() {
                    limit(|| format!("finger {n} joint_limits_deg[{k}]"), l)?;
                }
            }
            if let Some(l) = f.contact_limits_deg {
                limit(|| format!("finger {n} contact_limits_deg"), l)?;
            }
            if let Some(driven) = &f.actuated {
                if let Some(k) = (1..driven.len()).find(|&k| driven[..k].contains(&driven[k])) {
                    return Err(HandError::BadActuation {
                        finger: n,
                        what: format!("names {:?} twice", driven[k]).to_lowercase(),
                    });
                }
                if !driven.is_empty() && f.links.len() != 2 {
                    return Err(HandError::BadActuation {
                        finger: n,
                        what: format!(
                            "drives joints of a finger of {} link(s): actuation is analysed for two-link fingers",
                            f.links.len()
                        ),
                    });
                }
            }
        }
        if let Some(object) = &self.object {
            object.check().map_err(|fault| HandError::BadOutline {
                fault: fault.to_string(),
            })?;
            let tol = self.tolerance();
            for (i, f) in self.fingers.iter().enumerate() {
                let distance = object.distance_to(f.contact_vector());
                if distance > tol.length {
                    return Err(HandError::ContactOffOutline {
                        finger: i + 1,
                        x: f.contact[0],
                        y: f.contact[1],
                        distance,
                        tolerance: tol.length,
                    });
                }
            }
        }
        let narrow = |l: &Point2| l[1] - l[0] < 360.0;
        let limited = self.object.is_some()
            || self.fingers.iter().any(|f| {
                f.contact_limits_deg.as_ref().is_some_and(narrow)
                    || f.joint_limits_deg.iter().flatten().any(narrow)
            });
        if let Some(i) = self.fingers.iter().position(|f| f.links.len() != 2)
            && limited
        {
            return Err(HandError::LimitsNeedTwoLinks {
                finger: i + 1,
                links: self.fingers[i].links.len(),
            });
        }
        if self.object.is_some() {
            // The outline cuts each contact's limits: they must leave one interval.
            for n in 1..=self.fingers.len() {
                crate::limits::FingerLimits::of(self, n)?;
            }
        }
        Ok(())
    }

    /// The hand's size: the largest base distance from the origin plus contact distance plus
    /// reach. The [`Tolerance`] is scaled to it.
    pub fn scale(&self) -> f64 {
        self.fingers
            .iter()
            .map(|f| f.base_point().norm() + f.contact_vector().norm() + f.outer_radius())
            .fold(0.0, f64::max)
    }

    /// The tolerance for this hand.
    pub fn tolerance(&self) -> Tolerance {
        Tolerance::for_scale(self.scale())
    }

    /// The annuli of `P` at orientation `phi`: per finger, its outer and inner circle.
    pub fn annuli(&self, phi: f64) -> Vec<Annulus> {
        self.fingers
            .iter()
            .map(|f| Annulus {
                center: f.annulus_center(phi),
                outer: f.outer_radius(),
                inner: f.inner_radius(),
            })
            .collect()
    }

    /// Parses a hand file:
    ///
    /// ```toml
    /// [[finger]]
    /// base = [0.0, 0.0]      # E_i
    /// links = [0.6, 0.4]     # l_i1, l_i2, ...
    /// contact = [0.1, -0.2]  # p_i, seen from P in the object frame at phi = 0
    /// joint_limits_deg = [[-30.0, 120.0], [0.0, 150.0]]  # optional: theta1, theta2
    /// contact_limits_deg = [90.0, 270.0]                # optional: psi
    ///
    /// [object]                                          # optional: the object's shape
    /// outline = [[0.1, -0.2], [-0.1, -0.2], [0.0, 0.2]] # object frame, through every contact
    /// ```
    ///
    /// Errors name the line and the field.
    pub fn from_toml(text: &str) -> Result<PlanarHand, HandError> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct File {
            finger: Vec<toml::Spanned<PlanarFinger>>,
            object: Option<toml::Spanned<ObjectShape>>,
        }
        let file: File = toml::from_str(text).map_err(|e| {
            let (line, column) = e.span().map_or((1, 1), |s| line_column(text, s.start));
            HandError::Parse {
                line,
                column,
                message: e.message().trim().to_owned(),
            }
        })?;
        let hand = PlanarHand {
            fingers: file.finger.iter().map(|f| f.get_ref().clone()).collect(),
            object: file.object.as_ref().map(|o| o.get_ref().clone()),
        };
        if let Err(e) = hand.validate() {
            // Point at the finger table the problem is in.
            let line = match &e {
                HandError::NoLinks { finger } => file.finger.get(finger - 1),
                HandError::LimitCount { finger, .. }
                | HandError::LimitsNeedTwoLinks { finger, .. }
                | HandError::ContactOffOutline { finger, .. }
                | HandError::ContactAgainstOutline { finger, .. } => file.finger.get(finger - 1),
                HandError::BadLength { field, .. }
                | HandError::BadCoordinate { field, .. }
                | HandError::BadLimit { field, .. } => field
                    .strip_prefix("finger ")
                    .and_then(|rest| rest.split(' ').next())
                    .and_then(|n| n.parse::<usize>().ok())
                    .and_then(|n| file.finger.get(n - 1)),
                _ => None,
            }
            .map(|f| f.span().start)
            .or_else(|| match &e {
                HandError::BadOutline { .. } => file.object.as_ref().map(|o| o.span().start),
                _ => None,
            })
            .map_or(1, |start| line_column(text, start).0);
            return Err(HandError::Invalid {
                line,
                source: Box::new(e),
            });
        }
        Ok(hand)
    }
}

fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

/// Where the object's reference point `P` may be for one finger: `inner ≤ |P − center| ≤ outer`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Annulus {
    /// `C_i`.
    pub center: Point,
    /// The finger's full reach.
    pub outer: f64,
    /// The finger's least reach (0: no hole).
    pub inner: f64,
}

impl Annulus {
    /// The outer circle.
    pub fn outer_circle(&self) -> Circle {
        Circle::new(self.center, self.outer)
    }

    /// The inner circle.
    pub fn inner_circle(&self) -> Circle {
        Circle::new(self.center, self.inner)
    }

    /// Area `π(R² − r²)`.
    pub fn area(&self) -> f64 {
        std::f64::consts::PI * (self.outer * self.outer - self.inner * self.inner)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symmetric_hand_reproduces_the_reports_centres() {
        let h = SymmetricHand {
            base_side: 1.3,
            l1: 0.6,
            l2: 0.4,
            grasp_radius: 0.3,
        };
        let hand = h.hand().expect("valid");
        let (l, l3) = (h.base_side, h.grasp_radius);
        for phi in [0.0, 0.4, -1.2, 3.0] {
            let pi6 = std::f64::consts::FRAC_PI_6;
            let pi2 = std::f64::consts::FRAC_PI_2;
            let report = [
                Point::new(l3 * (phi + pi6).cos(), l3 * (phi + pi6).sin()),
                Point::new(l - l3 * (phi - pi6).cos(), -l3 * (phi - pi6).sin()),
                Point::new(
                    l / 2.0 + l3 * (pi2 - phi).cos(),
                    3f64.sqrt() / 2.0 * l - l3 * (pi2 - phi).sin(),
                ),
            ];
            for (f, c) in hand.fingers.iter().zip(report) {
                assert!(f.annulus_center(phi).distance(c) < 1e-12, "phi {phi}");
            }
            // Eq. 20: their circumradius.
            let centres: Vec<Point> = hand.fingers.iter().map(|f| f.annulus_center(phi)).collect();
            let o = Point::new(l / 2.0, l / (2.0 * 3f64.sqrt()));
            for c in centres {
                assert!((c.distance(o) - h.centre_circumradius(phi)).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn reach_radii() {
        let f = PlanarFinger {
            base: [0.0, 0.0],
            links: vec![0.5, 2.0, 0.7],
            contact: [0.0, 0.0],
            ..Default::default()
        };
        assert!((f.outer_radius() - 3.2).abs() < 1e-15);
        assert!((f.inner_radius() - 0.8).abs() < 1e-15);
    }

    #[test]
    fn hand_files_parse_and_errors_name_line_and_field() {
        let ok = "[[finger]]\nbase = [0.0, 0.0]\nlinks = [0.6, 0.4]\ncontact = [0.1, -0.2]\n\
                  [[finger]]\nbase = [1.0, 0.0]\nlinks = [0.6, 0.4]\ncontact = [-0.1, -0.2]\n";
        assert_eq!(PlanarHand::from_toml(ok).map(|h| h.fingers.len()), Ok(2));
        let bad = ok.replace(
            "links = [0.6, 0.4]\ncontact = [-0.1",
            "links = [0.6, -0.4]\ncontact = [-0.1",
        );
        let e = PlanarHand::from_toml(&bad).expect_err("negative link");
        assert_eq!(
            e.to_string(),
            "line 5: finger 2 links[1] = -0.4: expected a positive finite length"
        );
        let e = PlanarHand::from_toml("[[finger]]\nbase = [0.0, 0.0]\nlinks = 3\n")
            .expect_err("not a list");
        assert!(matches!(e, HandError::Parse { line: 3, .. }), "{e}");
        let e = PlanarHand::from_toml(&ok[..ok.find("[[finger]]\nbase = [1.0").expect("two")])
            .expect_err("one finger");
        assert!(e.to_string().contains("expected at least 2"), "{e}");
    }

    /// Issue 12: an unknown key inside a finger, a point of three values and junk after a
    /// point's two numbers were accepted silently.
    #[test]
    fn finger_tables_are_read_strictly() {
        let ok = "[[finger]]\nbase = [0.0, 0.0]\nlinks = [0.6, 0.4]\ncontact = [0.1, -0.2]\n\
                  [[finger]]\nbase = [1.0, 0.0]\nlinks = [0.6, 0.4]\ncontact = [-0.1, -0.2]\n";
        let refused = |from: &str, to: &str| {
            let text = ok.replacen(from, to, 1);
            assert_ne!(text, ok, "{from} is in the file");
            match PlanarHand::from_toml(&text) {
                Err(HandError::Parse { line, message, .. }) => (line, message),
                other => panic!("{to}: {other:?}"),
            }
        };
        let (line, message) = refused(
            "links = [0.6, 0.4]\ncontact = [-0.1",
            "links = [0.6, 0.4]\nlinkz = [1.0]\ncontact = [-0.1",
        );
        assert_eq!(line, 8, "{message}");
        assert!(message.starts_with("unknown field `linkz`"), "{message}");
        let (line, message) = refused("base = [1.0, 0.0]", "base = [1.0, 0.0, 1.0]");
        assert_eq!(line, 6);
        assert_eq!(
            message,
            "invalid length 3, expected a point [x, y] of two numbers"
        );
        let (line, message) = refused("base = [1.0, 0.0]", "base = [1.0]");
        assert_eq!(
            (line, message.as_str()),
            (
                6,
                "invalid length 1, expected a point [x, y] of two numbers"
            )
        );
        let (line, message) = refused(
            "contact = [-0.1, -0.2]",
            "contact = [0.1, -0.2, \"junk\", [1]]",
        );
        assert_eq!(line, 8);
        assert!(message.contains("\"junk\""), "{message}");
    }

    #[test]
    fn the_finger_count_is_bounded() {
        let finger = PlanarFinger {
            base: [0.0, 0.0],
            links: vec![0.6, 0.4],
            contact: [0.1, 0.0],
            ..Default::default()
        };
        let hand = |n: usize| PlanarHand {
            object: None,
            fingers: vec![finger.clone(); n],
        };
        assert_eq!(hand(MAX_HAND_FINGERS).validate(), Ok(()));
        assert_eq!(
            hand(MAX_HAND_FINGERS + 1)
                .validate()
                .map_err(|e| e.to_string()),
            Err(format!(
                "a hand has {} fingers: expected at most {MAX_HAND_FINGERS}",
                MAX_HAND_FINGERS + 1
            ))
        );
    }

    #[test]
    fn lengths_and_coordinates_whose_squares_leave_f64_are_refused() {
        let hand = |base_side: f64, l2: f64, grasp_radius: f64| SymmetricHand {
            base_side,
            l1: 0.6,
            l2,
            grasp_radius,
        };
        assert_eq!(hand(1e100, 1e-100, 0.0).validate(), Ok(()));
        let message = |h: SymmetricHand| h.validate().map_err(|e| e.to_string());
        assert_eq!(
            message(hand(1e300, 0.4, 0.3)),
            Err("base side = 1e300: expected a positive length from 1e-100 to 1e100".into())
        );
        assert_eq!(
            message(hand(1.0, 1e-120, 0.3)),
            Err("l2 = 1e-120: expected a positive length from 1e-100 to 1e100".into())
        );
        assert_eq!(
            message(hand(1.0, 0.4, 1e101)),
            Err("grasp radius = 1e101: expected 0 or a length from 1e-100 to 1e100".into())
        );
        let mut far = hand(1.0, 0.4, 0.3).hand().expect("a hand");
        far.fingers[1].base[0] = -1e200;
        assert_eq!(
            far.validate().map_err(|e| e.to_string()),
            Err(
                "finger 2 base[0] = -1e200: expected a finite coordinate of magnitude at most \
                 1e100"
                    .into()
            )
        );
    }
}
