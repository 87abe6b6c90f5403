//! Given geometry: a structure's joint axes and contact frames from a TOML file
//! (`handsynth export --geometry FILE`), as the instance [`Model::generic`](crate::Model)
//! builds on. Special positions (parallel or meeting axes) are allowed: that is what a given
//! geometry is for, and its mobility is the analysis of this instance, not Grübler's.
//!
//! ```toml
//! space = "spatial"                     # or "planar" (points and directions of two numbers)
//! [[finger]]
//! contact = "point-friction"            # a Table 1 name
//! joints = [{ point = [0, 0, 0], axis = [0, 0, 1] }, { point = [1, 0, 0], axis = [0, 1, 0] }]
//! contact_point = [1, 1, 0]
//! contact_normal = [0, 0, 1]            # spatial; default z
//! contact_tangent = [1, 0, 0]           # default: any unit vector across the normal
//! ```

use handsynth_screw::twist::{planar_revolute, spatial_revolute};
use handsynth_screw::{
    FingerInstance, Instance, PlanarFrame, SpatialFrame, planar_free_twists, spatial_free_twists,
};
use handsynth_synthesis::{ContactType, Space};
use serde::Deserialize;

/// The file.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    #[serde(default)]
    space: Option<String>,
    finger: Vec<RawFinger>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFinger {
    contact: String,
    joints: Vec<RawJoint>,
    contact_point: Vec<f64>,
    contact_normal: Option<Vec<f64>>,
    contact_tangent: Option<Vec<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawJoint {
    point: Vec<f64>,
    axis: Option<Vec<f64>>,
}

/// A structure's geometry read from `text`: its instance and each finger's contact. The
/// message names the field and says what was expected.
pub fn read(text: &str) -> Result<(Instance, Vec<ContactType>), String> {
    let file: File = toml::from_str(text).map_err(|e| e.to_string().trim().replace('\n', " "))?;
    let space = match file.space.as_deref() {
        None | Some("spatial") => Space::Spatial,
        Some("planar") => Space::Planar,
        Some(other) => return Err(format!("space = '{other}': expected spatial or planar")),
    };
    if file.finger.is_empty() {
        return Err("no [[finger]]: expected at least one".to_owned());
    }
    let dim = if space == Space::Spatial { 3 } else { 2 };
    let mut fingers = Vec::with_capacity(file.finger.len());
    let mut contacts = Vec::with_capacity(file.finger.len());
    for (i, f) in file.finger.iter().enumerate() {
        let at = |field: &str| format!("finger {}: {field}", i + 1);
        let vector = |field: &str, v: &[f64], unit: bool| -> Result<Vec<f64>, String> {
            if v.len() != dim || !v.iter().all(|c| c.is_finite() && c.abs() <= 1e6) {
                return Err(format!(
                    "{} = {v:?}: expected {dim} finite numbers of magnitude at most 1e6",
                    at(field)
                ));
            }
            if !unit {
                return Ok(v.to_vec());
            }
            let n = v.iter().map(|c| c * c).sum::<f64>().sqrt();
            if n < 1e-9 {
                return Err(format!(
                    "{} = {v:?}: expected a non-zero direction",
                    at(field)
                ));
            }
            Ok(v.iter().map(|c| c / n).collect())
        };
        let contact =
            ContactType::from_name(&f.contact).map_err(|e| format!("{}: {e}", at("contact")))?;
        contact
            .dof(space)
            .map_err(|e| format!("{}: {e}", at("contact")))?;
        if f.joints.is_empty() {
            return Err(format!("{}: expected at least one joint", at("joints")));
        }
        let c = vector("contact_point", &f.contact_point, false)?;
        let (joints, free) = match space {
            Space::Spatial => {
                let mut joints = Vec::with_capacity(f.joints.len());
                for (j, joint) in f.joints.iter().enumerate() {
                    let field = format!("joints[{j}]");
                    let p = vector(&format!("{field}.point"), &joint.point, false)?;
                    let axis = joint
                        .axis
                        .as_ref()
                        .ok_or_else(|| format!("{}: expected an axis", at(&field)))?;
                    let d = vector(&format!("{field}.axis"), axis, true)?;
                    joints.push(spatial_revolute([p[0], p[1], p[2]], [d[0], d[1], d[2]]));
                }
                let n = match &f.contact_normal {
                    Some(n) => vector("contact_normal", n, true)?,
                    None => vec![0.0, 0.0, 1.0],
                };
                let n = [n[0], n[1], n[2]];
                let guess = match &f.contact_tangent {
                    Some(t) => vector("contact_tangent", t, true)?,
                    None if n[0].abs() < 0.9 => vec![1.0, 0.0, 0.0],
                    None => vec![0.0, 1.0, 0.0],
                };
                let along: f64 = (0..3).map(|k| guess[k] * n[k]).sum();
                let t: Vec<f64> = (0..3).map(|k| guess[k] - along * n[k]).collect();
                let len = t.iter().map(|c| c * c).sum::<f64>().sqrt();
                if len < 1e-6 {
                    return Err(format!(
                        "{}: along the normal: expected a direction across it",
                        at("contact_tangent")
                    ));
                }
                let t1 = [t[0] / len, t[1] / len, t[2] / len];
                let t2 = [
                    n[1] * t1[2] - n[2] * t1[1],
                    n[2] * t1[0] - n[0] * t1[2],
                    n[0] * t1[1] - n[1] * t1[0],
                ];
                let frame = SpatialFrame {
                    point: [c[0], c[1], c[2]],
                    normal: n,
                    tangent1: t1,
                    tangent2: t2,
                };
                (joints, spatial_free_twists(contact, &frame))
            }
            Space::Planar => {
                let mut joints = Vec::with_capacity(f.joints.len());
                for (j, joint) in f.joints.iter().enumerate() {
                    let p = vector(&format!("joints[{j}].point"), &joint.point, false)?;
                    if joint.axis.is_some() {
                        return Err(format!(
                            "{}: a planar joint turns about z: expected no axis",
                            at(&format!("joints[{j}]"))
                        ));
                    }
                    joints.push(planar_revolute([p[0], p[1]]));
                }
                let t = match &f.contact_tangent {
                    Some(t) => vector("contact_tangent", t, true)?,
                    None => vec![1.0, 0.0],
                };
                let frame = PlanarFrame {
                    point: [c[0], c[1]],
                    tangent: [t[0], t[1]],
                };
                let free = planar_free_twists(contact, &frame)
                    .map_err(|e| format!("{}: {e}", at("contact")))?;
                (joints, free)
            }
        };
        let contact_point = [c[0], c[1], if dim == 3 { c[2] } else { 0.0 }];
        fingers.push(FingerInstance {
            joints,
            contact: free,
            contact_point,
        });
        contacts.push(contact);
    }
    Ok((Instance { space, fingers }, contacts))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_reads_and_a_bad_one_is_named() {
        let good = "[[finger]]\ncontact = \"point-friction\"\njoints = [{ point = [0, 0, 0], axis = [0, 0, 2] }]\ncontact_point = [1, 0, 0]\n";
        let (instance, contacts) = read(good).expect("reads");
        assert_eq!(
            (instance.fingers.len(), contacts),
            (1, vec![ContactType::PointFriction])
        );
        assert_eq!(instance.fingers[0].contact.len(), 3);
        for (bad, says) in [
            (
                good.replace("axis = [0, 0, 2]", "axis = [0, 0, 0]"),
                "finger 1: joints[0].axis",
            ),
            (good.replace("point-friction", "glue"), "finger 1: contact"),
            (
                good.replace("[1, 0, 0]", "[1, 0]"),
                "finger 1: contact_point",
            ),
            (format!("space = \"curved\"\n{good}"), "space = 'curved'"),
        ] {
            let e = read(&bad).expect_err(&bad);
            assert!(e.contains(says), "{e}");
        }
    }
}
