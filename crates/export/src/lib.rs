//! Models a simulator loads: a hand structure on the generic geometry of the screw-theory check
//! (`handsynth mobility --generic`), holding its object, written as MuJoCo's MJCF and as URDF.
//!
//! | item | what |
//! |---|---|
//! | [`Model::generic`] | a structure (fingers of revolute joints, a Table 1 contact each, couplings) on the generic instance of a seed |
//! | [`Model::mjcf`] | the closed hand: fingers as chains of joints, the object a free body, each contact the joints of its freedoms, closed by a weld; couplings as joint equalities; the pose as the first keyframe |
//! | [`geometry::read`] | given geometry: joint axes and contact frames from a TOML file, as an instance |
//! | [`Model::urdf`] | the open hand (URDF holds no closed loop): the fingers, the contacts listed in a comment |
//!
//! The model's reference configuration (every joint at 0) is the instance: each body's frame is
//! the world's, moved to a point of its joint's axis, so the joint twists at that pose are the
//! instance's, and MuJoCo's constraint Jacobian there is the closure matrix of the check
//! (ARCHITECTURE.md, "Models for simulators").

use std::fmt::Write;

pub mod geometry;

use handsynth_screw::{Instance, RateConstraint, Twist};
use handsynth_synthesis::{ContactType, Space};

/// A point or a direction in space.
pub type Vec3 = [f64; 3];

/// One joint of a model, at the reference configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Joint {
    /// A revolute joint about the line through `point` along `axis`.
    Hinge {
        /// A point of the axis.
        point: Vec3,
        /// The unit axis.
        axis: Vec3,
    },
    /// A prismatic joint along `axis`.
    Slide {
        /// The unit direction.
        axis: Vec3,
    },
    /// Three rotations about `point` (a point contact with friction).
    Ball {
        /// The centre.
        point: Vec3,
    },
}

/// One finger: its joints palm to tip, and its contact with the object.
#[derive(Debug, Clone, PartialEq)]
pub struct Finger {
    /// Revolute joints, palm to tip.
    pub joints: Vec<Joint>,
    /// Each joint's range, radians (none: it turns freely).
    pub ranges: Vec<Option<(f64, f64)>>,
    /// The contact joint's range, radians (a planar hand's one contact hinge).
    pub contact_range: Option<(f64, f64)>,
    /// The contact of Table 1.
    pub contact: ContactType,
    /// Where the contact is: its joints' point, the fingertip.
    pub contact_point: Vec3,
    /// The contact's freedoms as joints (their count is its `f`).
    pub contact_joints: Vec<Joint>,
}

/// A hand holding an object, ready to write.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    /// What it is, for the model's name and comments.
    pub name: String,
    /// Spatial, or planar (every axis along z, every slide in the plane).
    pub space: Space,
    /// The fingers.
    pub fingers: Vec<Finger>,
    /// Where the object's frame is.
    pub object: Vec3,
    /// Rigid couplings of joint rates (`θ_to = ratio·θ_from`, finger and joint from 0).
    pub couplings: Vec<RateConstraint>,
    /// The exported pose, when it is not the reference configuration.
    pub pose: Option<Pose>,
    /// What the reference configuration is, in words (for the model's comment).
    pub geometry: String,
}

/// A pose other than the reference configuration: every joint's value and the object's place.
#[derive(Debug, Clone, PartialEq)]
pub struct Pose {
    /// Per finger: its joints' values, then its contact joints', radians.
    pub joints: Vec<Vec<f64>>,
    /// The object's frame: its origin, and its angle about z.
    pub object: (Vec3, f64),
    /// Per finger: the object's pose in the contact body's frame at the pose (the weld's
    /// `relpose`: position, quaternion `w x y z`).
    pub welds: Vec<[f64; 7]>,
}

/// A planar finger at a pose, for [`Model::planar_hand`].
#[derive(Debug, Clone, PartialEq)]
pub struct PlanarFingerPose {
    /// The proximal joint, in the hand's plane.
    pub base: [f64; 2],
    /// Link lengths, proximal first.
    pub links: Vec<f64>,
    /// Joint angles at the pose, radians: the first absolute (from +x), the rest relative.
    pub angles: Vec<f64>,
    /// Each joint's range, radians, containing its angle.
    pub ranges: Vec<Option<(f64, f64)>>,
    /// The contact hinge's range, radians, as its joint coordinate (0 at the pose).
    pub contact_range: Option<(f64, f64)>,
}

/// The unit quaternion `w x y z` of a turn by `angle` about z.
fn about_z(angle: f64) -> [f64; 4] {
    [(angle / 2.0).cos(), 0.0, 0.0, (angle / 2.0).sin()]
}

/// Length of `v`.
fn norm(v: Vec3) -> f64 {
    v.iter().map(|c| c * c).sum::<f64>().sqrt()
}

fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// A twist of the instance as the joint it is: a rotation about a line (a point of it is
/// `ω × v / |ω|²` for `v = p × ω`) or a translation. Planar twists `(ω, vx, vy)` are those of
/// a joint about z or along the plane.
fn joint_of(space: Space, twist: &Twist) -> Joint {
    let (w, v): (Vec3, Vec3) = match (space, &twist.0[..]) {
        (Space::Spatial, &[wx, wy, wz, vx, vy, vz]) => ([wx, wy, wz], [vx, vy, vz]),
        (_, &[w, vx, vy]) => ([0.0, 0.0, w], [vx, vy, 0.0]),
        _ => ([0.0; 3], [0.0; 3]),
    };
    let size = norm(w);
    if size > 0.0 {
        let p = cross(w, v).map(|c| c / (size * size));
        Joint::Hinge {
            point: p,
            axis: w.map(|c| c / size),
        }
    } else {
        let length = norm(v);
        Joint::Slide {
            axis: v.map(|c| c / length.max(f64::MIN_POSITIVE)),
        }
    }
}

impl Model {
    /// The structure whose instance is `instance` (its fingers' contacts `contacts`), with
    /// `couplings`: every twist of the instance becomes the joint it is.
    pub fn generic(
        name: &str,
        instance: &Instance,
        contacts: &[ContactType],
        couplings: &[RateConstraint],
    ) -> Model {
        let space = instance.space;
        let fingers: Vec<Finger> = instance
            .fingers
            .iter()
            .zip(contacts)
            .map(|(f, &contact)| {
                let joints: Vec<Joint> = f.joints.iter().map(|t| joint_of(space, t)).collect();
                let free: Vec<Joint> = f.contact.iter().map(|t| joint_of(space, t)).collect();
                // The contact's point, through which its rotations pass.
                let point = f.contact_point;
                let contact_joints =
                    if contact == ContactType::PointFriction && space == Space::Spatial {
                        vec![Joint::Ball { point }]
                    } else if contact == ContactType::Point && space == Space::Spatial {
                        // A ball at the point, and the two slides of the tangent plane.
                        std::iter::once(Joint::Ball { point })
                            .chain(
                                free.iter()
                                    .copied()
                                    .filter(|j| matches!(j, Joint::Slide { .. })),
                            )
                            .collect()
                    } else {
                        free
                    };
                Finger {
                    ranges: vec![None; joints.len()],
                    contact_range: None,
                    joints,
                    contact,
                    contact_point: point,
                    contact_joints,
                }
            })
            .collect();
        let n = fingers.len().max(1) as f64;
        let mut object = [0.0; 3];
        for f in &fingers {
            for (o, c) in object.iter_mut().zip(f.contact_point) {
                *o += c / n;
            }
        }
        Model {
            name: name.to_owned(),
            space,
            fingers,
            object,
            couplings: couplings.to_vec(),
            pose: None,
            geometry: "the generic instance of the screw-theory check".to_owned(),
        }
    }

    /// A planar hand holding its object at `object` (the point P and the angle φ): each
    /// finger a chain of hinges about z, stretched along +x at the reference configuration
    /// (every angle 0, as the joint coordinates θ count), its contact a hinge at the tip (a
    /// point contact with friction); the pose is the fingers' `angles` with the contact hinges
    /// at 0, and each weld holds the object where it is there.
    pub fn planar_hand(name: &str, fingers: &[PlanarFingerPose], object: ([f64; 2], f64)) -> Model {
        let ([px, py], phi) = object;
        let mut welds = Vec::with_capacity(fingers.len());
        let mut values = Vec::with_capacity(fingers.len());
        let model_fingers = fingers
            .iter()
            .map(|f| {
                let mut joints = Vec::with_capacity(f.links.len());
                let mut x = f.base[0];
                for &l in &f.links {
                    joints.push(Joint::Hinge {
                        point: [x, f.base[1], 0.0],
                        axis: [0.0, 0.0, 1.0],
                    });
                    x += l;
                }
                let tip = [x, f.base[1], 0.0];
                // The tip at the pose, and the distal link's direction there.
                let (mut at, mut angle) = (f.base, 0.0);
                for (&l, &a) in f.links.iter().zip(&f.angles) {
                    angle += a;
                    at = [at[0] + l * angle.cos(), at[1] + l * angle.sin()];
                }
                let (dx, dy) = (px - at[0], py - at[1]);
                let (c, s) = (angle.cos(), angle.sin());
                let q = about_z(phi - angle);
                welds.push([
                    c * dx + s * dy,
                    -s * dx + c * dy,
                    0.0,
                    q[0],
                    q[1],
                    q[2],
                    q[3],
                ]);
                let mut value = f.angles.clone();
                value.push(0.0);
                values.push(value);
                Finger {
                    ranges: f.ranges.clone(),
                    contact_range: f.contact_range,
                    joints,
                    contact: ContactType::PointFriction,
                    contact_point: tip,
                    contact_joints: vec![Joint::Hinge {
                        point: tip,
                        axis: [0.0, 0.0, 1.0],
                    }],
                }
            })
            .collect();
        Model {
            name: name.to_owned(),
            space: Space::Planar,
            fingers: model_fingers,
            object: [px, py, 0.0],
            couplings: Vec::new(),
            geometry: "every finger stretched along +x".to_owned(),
            pose: Some(Pose {
                joints: values,
                object: ([px, py, 0.0], phi),
                welds,
            }),
        }
    }

    /// The fingers' own joints (the open hand's, without the contacts and the object).
    pub fn finger_joints(&self) -> usize {
        self.fingers.iter().map(|f| f.joints.len()).sum()
    }

    /// The degrees of freedom of the closed model's joints: every joint's, the contacts', and
    /// the object's six.
    pub fn dofs(&self) -> usize {
        let joint = |j: &Joint| {
            if matches!(j, Joint::Ball { .. }) {
                3
            } else {
                1
            }
        };
        6 + self
            .fingers
            .iter()
            .map(|f| {
                f.joints
                    .iter()
                    .chain(&f.contact_joints)
                    .map(joint)
                    .sum::<usize>()
            })
            .sum::<usize>()
    }

    /// The closed hand as MuJoCo's MJCF.
    pub fn mjcf(&self) -> String {
        let mut x = String::new();
        let _ = writeln!(x, "<mujoco model=\"{}\">", escape(&self.name));
        let reference = if self.pose.is_some() {
            "The reference configuration (every joint at 0) has every finger stretched along +x; \
             the keyframe 'exported' is the pose the hand holds its object in (the welds hold \
             there)."
                .to_owned()
        } else {
            format!(
                "The reference configuration (every joint at 0) is {}, and the keyframe \
                 'exported' is that pose.",
                self.geometry
            )
        };
        let _ = writeln!(
            x,
            "  <!-- Written by handsynth export. {reference} The object is a free body; each \
             contact is the joints of its Table 1 freedoms between the fingertip and a contact \
             body welded to the object. Mobility at the pose: degrees of freedom less the rank \
             of the equality constraints' Jacobian. -->"
        );
        x.push_str("  <compiler angle=\"radian\" autolimits=\"true\"/>\n");
        x.push_str("  <option gravity=\"0 0 0\" jacobian=\"dense\"/>\n");
        x.push_str(
            "  <default>\n    <geom contype=\"0\" conaffinity=\"0\" density=\"1000\" size=\"0.02\"/>\n  </default>\n",
        );
        x.push_str("  <worldbody>\n");
        for (i, f) in self.fingers.iter().enumerate() {
            let mut at = [0.0; 3];
            let mut depth = 2;
            for (j, joint) in f.joints.iter().enumerate() {
                let origin = joint_point(joint, at);
                let _ = writeln!(
                    x,
                    "{}<body name=\"f{}_link{}\" pos=\"{}\">",
                    pad(depth),
                    i + 1,
                    j + 1,
                    triple(sub(origin, at))
                );
                x.push_str(&mjcf_joint(
                    joint,
                    &format!("f{}_j{}", i + 1, j + 1),
                    origin,
                    f.ranges.get(j).copied().flatten(),
                    depth + 1,
                ));
                let _ = writeln!(x, "{}<geom type=\"sphere\"/>", pad(depth + 1));
                at = origin;
                depth += 1;
            }
            let _ = writeln!(
                x,
                "{}<body name=\"f{}_contact\" pos=\"{}\">",
                pad(depth),
                i + 1,
                triple(sub(f.contact_point, at))
            );
            for (k, joint) in f.contact_joints.iter().enumerate() {
                x.push_str(&mjcf_joint(
                    joint,
                    &format!("f{}_c{}", i + 1, k + 1),
                    f.contact_point,
                    f.contact_range.filter(|_| k == 0),
                    depth + 1,
                ));
            }
            let _ = writeln!(x, "{}<geom type=\"sphere\" size=\"0.01\"/>", pad(depth + 1));
            for d in (2..=depth).rev() {
                let _ = writeln!(x, "{}</body>", pad(d));
            }
        }
        let object_angle = self.pose.as_ref().map_or(0.0, |p| p.object.1);
        let _ = writeln!(
            x,
            "    <body name=\"object\" pos=\"{}\" quat=\"{}\">",
            triple(self.object),
            about_z(object_angle).map(number).join(" ")
        );
        x.push_str("      <freejoint name=\"object\"/>\n");
        x.push_str("      <geom type=\"sphere\" size=\"0.05\"/>\n");
        x.push_str("    </body>\n  </worldbody>\n  <equality>\n");
        for i in 0..self.fingers.len() {
            // At a pose other than the reference, the weld holds the object where it is there.
            let relpose = self
                .pose
                .as_ref()
                .and_then(|p| p.welds.get(i))
                .map_or_else(String::new, |r| {
                    format!(" relpose=\"{}\"", r.map(number).join(" "))
                });
            let _ = writeln!(
                x,
                "    <weld name=\"contact{}\" body1=\"f{}_contact\" body2=\"object\"{relpose}/>",
                i + 1,
                i + 1
            );
        }
        for c in &self.couplings {
            let _ = writeln!(
                x,
                "    <joint joint1=\"f{}_j{}\" joint2=\"f{}_j{}\" polycoef=\"0 {} 0 0 0\"/>",
                c.to.0 + 1,
                c.to.1 + 1,
                c.from.0 + 1,
                c.from.1 + 1,
                number(c.ratio)
            );
        }
        x.push_str("  </equality>\n  <keyframe>\n");
        let mut qpos: Vec<String> = Vec::new();
        for (i, f) in self.fingers.iter().enumerate() {
            let values = self.pose.as_ref().and_then(|p| p.joints.get(i));
            for (k, j) in f.joints.iter().chain(&f.contact_joints).enumerate() {
                match j {
                    Joint::Ball { .. } => qpos.extend(["1", "0", "0", "0"].map(str::to_owned)),
                    _ => qpos.push(number(
                        values.and_then(|v| v.get(k)).copied().unwrap_or(0.0),
                    )),
                }
            }
        }
        qpos.push(triple(self.object));
        qpos.push(about_z(object_angle).map(number).join(" "));
        let _ = writeln!(
            x,
            "    <key name=\"exported\" qpos=\"{}\"/>",
            qpos.join(" ")
        );
        x.push_str("  </keyframe>\n</mujoco>\n");
        x
    }

    /// The open hand as URDF: a fixed palm, each finger a chain of revolute joints ending in a
    /// fingertip link at its contact point; the object and the contacts in a comment.
    pub fn urdf(&self) -> String {
        let mut x = String::new();
        x.push_str("<?xml version=\"1.0\"?>\n");
        let _ = writeln!(x, "<robot name=\"{}\">", escape(&self.name));
        x.push_str(
            "  <!-- Written by handsynth export. URDF holds no closed loop: the object and the \
             contacts are left out. -->\n",
        );
        match &self.pose {
            None => {
                x.push_str("  <!-- At every joint 0 each fingertip link is at its contact. -->\n")
            }
            Some(pose) => {
                let angles: Vec<String> = self
                    .fingers
                    .iter()
                    .zip(&pose.joints)
                    .enumerate()
                    .flat_map(|(i, (f, values))| {
                        (0..f.joints.len())
                            .map(move |j| format!("f{}_j{} = {}", i + 1, j + 1, number(values[j])))
                    })
                    .collect();
                let _ = writeln!(
                    x,
                    "  <!-- The exported pose (each fingertip link at its contact there): {} -->",
                    angles.join(", ")
                );
            }
        }
        for (i, f) in self.fingers.iter().enumerate() {
            let freedoms: usize = f
                .contact_joints
                .iter()
                .map(|j| {
                    if matches!(j, Joint::Ball { .. }) {
                        3
                    } else {
                        1
                    }
                })
                .sum();
            // (A posed hand's contacts are where its fingertips are at the pose.)
            let place = if self.pose.is_none() {
                format!(
                    " at {} (the object's frame at {})",
                    triple(f.contact_point),
                    triple(self.object)
                )
            } else {
                String::new()
            };
            let _ = writeln!(
                x,
                "  <!-- finger {}: contact {} (f = {freedoms}){place} with the object -->",
                i + 1,
                f.contact.name()
            );
        }
        x.push_str("  <link name=\"palm\"/>\n");
        for (i, f) in self.fingers.iter().enumerate() {
            let mut parent = "palm".to_owned();
            let mut at = [0.0; 3];
            for (j, joint) in f.joints.iter().enumerate() {
                let Joint::Hinge { point, axis } = *joint else {
                    continue;
                };
                let link = format!("f{}_link{}", i + 1, j + 1);
                let name = format!("f{}_j{}", i + 1, j + 1);
                let mimic = self
                    .couplings
                    .iter()
                    .find(|c| c.to == (i, j))
                    .map(|c| {
                        format!(
                            "<mimic joint=\"f{}_j{}\" multiplier=\"{}\"/>",
                            c.from.0 + 1,
                            c.from.1 + 1,
                            number(c.ratio)
                        )
                    })
                    .unwrap_or_default();
                let (kind, limit) = match f.ranges.get(j).copied().flatten() {
                    Some((lo, hi)) => (
                        "revolute",
                        format!(
                            "<limit lower=\"{}\" upper=\"{}\" effort=\"0\" velocity=\"0\"/>",
                            number(lo),
                            number(hi)
                        ),
                    ),
                    None => ("continuous", String::new()),
                };
                let _ = writeln!(x, "  <link name=\"{link}\"/>");
                let _ = writeln!(
                    x,
                    "  <joint name=\"{name}\" type=\"{kind}\"><parent link=\"{parent}\"/><child link=\"{link}\"/><origin xyz=\"{}\"/><axis xyz=\"{}\"/>{limit}{mimic}</joint>",
                    triple(sub(point, at)),
                    triple(axis)
                );
                parent = link;
                at = point;
            }
            let tip = format!("f{}_tip", i + 1);
            let _ = writeln!(x, "  <link name=\"{tip}\"/>");
            let _ = writeln!(
                x,
                "  <joint name=\"f{}_tip\" type=\"fixed\"><parent link=\"{parent}\"/><child link=\"{tip}\"/><origin xyz=\"{}\"/></joint>",
                i + 1,
                triple(sub(f.contact_point, at))
            );
        }
        x.push_str("</robot>\n");
        x
    }
}

/// The point a joint's body sits at: its axis' point (a slide keeps the parent's).
fn joint_point(joint: &Joint, parent: Vec3) -> Vec3 {
    match *joint {
        Joint::Hinge { point, .. } | Joint::Ball { point } => point,
        Joint::Slide { .. } => parent,
    }
}

/// A joint of a body whose origin is `origin` (every frame is the world's, moved).
fn mjcf_joint(
    joint: &Joint,
    name: &str,
    origin: Vec3,
    range: Option<(f64, f64)>,
    depth: usize,
) -> String {
    let range = range.map_or_else(String::new, |(lo, hi)| {
        format!(" range=\"{} {}\"", number(lo), number(hi))
    });
    match *joint {
        Joint::Hinge { point, axis } => format!(
            "{}<joint name=\"{name}\" type=\"hinge\" pos=\"{}\" axis=\"{}\"{range}/>\n",
            pad(depth),
            triple(sub(point, origin)),
            triple(axis)
        ),
        Joint::Slide { axis } => format!(
            "{}<joint name=\"{name}\" type=\"slide\" axis=\"{}\"/>\n",
            pad(depth),
            triple(axis)
        ),
        Joint::Ball { point } => format!(
            "{}<joint name=\"{name}\" type=\"ball\" pos=\"{}\"/>\n",
            pad(depth),
            triple(sub(point, origin))
        ),
    }
}

fn pad(depth: usize) -> String {
    "  ".repeat(depth)
}

/// A number as the shortest text that reads back to it.
fn number(v: f64) -> String {
    if v == 0.0 {
        "0".to_owned()
    } else {
        format!("{v:?}")
    }
}

fn triple(v: Vec3) -> String {
    v.map(number).join(" ")
}

/// Text safe inside an XML attribute or comment.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace("--", "- -")
}

#[cfg(test)]
mod tests {
    use super::*;
    use handsynth_screw::{ModelFinger, Options, first_generic_instance};

    #[test]
    fn a_twist_becomes_the_joint_it_is() {
        let twist = handsynth_screw::twist::spatial_revolute([0.3, -0.2, 0.5], [0.0, 0.6, 0.8]);
        let Joint::Hinge { point, axis } = joint_of(Space::Spatial, &twist) else {
            panic!("a rotation");
        };
        assert!(
            axis.iter()
                .zip([0.0, 0.6, 0.8])
                .all(|(a, b)| (a - b).abs() < 1e-15)
        );
        // The point is on the axis: (point − given) is along it.
        let off = sub(point, [0.3, -0.2, 0.5]);
        assert!(norm(cross(off, axis)) < 1e-15);
        let slide = handsynth_screw::twist::spatial_translation([0.0, 0.0, 2.0]);
        assert_eq!(
            joint_of(Space::Spatial, &slide),
            Joint::Slide {
                axis: [0.0, 0.0, 1.0]
            }
        );
        let planar = handsynth_screw::twist::planar_revolute([0.25, -0.5]);
        assert_eq!(
            joint_of(Space::Planar, &planar),
            Joint::Hinge {
                point: [0.25, -0.5, 0.0],
                axis: [0.0, 0.0, 1.0]
            }
        );
    }

    #[test]
    fn the_models_are_well_formed_xml_with_every_joint() {
        let fingers = [3, 3, 3].map(|joints| ModelFinger {
            joints,
            contact: ContactType::PointFriction,
        });
        let (instance, _) =
            first_generic_instance(Space::Spatial, &fingers, &[], &Options::default())
                .expect("drawn");
        let model = Model::generic("test", &instance, &[ContactType::PointFriction; 3], &[]);
        assert_eq!(model.dofs(), 9 + 9 + 6);
        let mjcf = model.mjcf();
        let doc = roxmltree::Document::parse(&mjcf).expect("MJCF is XML");
        let joints = doc
            .descendants()
            .filter(|n| n.has_tag_name("joint") && n.attribute("type").is_some())
            .count();
        assert_eq!(joints, 9 + 3);
        assert_eq!(
            doc.descendants().filter(|n| n.has_tag_name("weld")).count(),
            3
        );
        let urdf = model.urdf();
        let doc = roxmltree::Document::parse(&urdf).expect("URDF is XML");
        let revolute = doc
            .descendants()
            .filter(|n| n.attribute("type") == Some("continuous"))
            .count();
        assert_eq!(revolute, 9);
    }
}
