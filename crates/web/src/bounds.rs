//! What the web page adds to the command layer's own checks: bounds on the work one request
//! may ask for (fingers, mobility, joints, trials, grid sides, profile samples), in the command
//! line's wording. The command line allows more.

use handsynth_commands::Request;

use crate::Limits;

/// `invalid value 'VALUE' for '--NAME': the web page allows WHAT LIMIT (the command line allows
/// more)`.
fn too_large(name: &str, value: impl std::fmt::Display, what: &str, limit: u32) -> String {
    format!(
        "invalid value '{value}' for '--{name}': the web page allows {what} {limit} (the command line allows more)"
    )
}

fn list(values: &[u32]) -> String {
    values
        .iter()
        .map(u32::to_string)
        .collect::<Vec<_>>()
        .join(",")
}

fn at_most(name: &str, value: Option<u32>, limit: u32) -> Result<(), String> {
    match value {
        Some(v) if v > limit => Err(too_large(name, v, "at most", limit)),
        _ => Ok(()),
    }
}

fn items_at_most(name: &str, values: Option<&[u32]>, limit: u32) -> Result<(), String> {
    match values {
        Some(v) if v.len() > limit as usize => {
            Err(too_large(name, list(v), "at most", limit) + " (one value a finger)")
        }
        _ => Ok(()),
    }
}

/// The bounds of the admissibility options.
fn limits(l: &handsynth_commands::LimitOptions, limits: &Limits) -> Result<(), String> {
    for (name, range, limit) in [
        ("mobility", l.mobility, limits.max_mobility),
        ("fingers", l.fingers, limits.max_fingers),
    ] {
        if range.max() > limit {
            return Err(too_large(name, range, "an upper end of at most", limit));
        }
    }
    at_most("min-joints", Some(l.min_joints), limits.max_joints)?;
    at_most("max-joints", l.max_joints, limits.max_joints)
}

/// The largest atlas grid side the web takes for the orientation metric of a hand with limits.
const LIMITED_ORIENTATION_GRID: u32 = 5;

/// Checks `request` against the web's `limits`.
pub(crate) fn check(request: &Request, limits: &Limits) -> Result<(), String> {
    match request {
        Request::Mobility(r) => {
            items_at_most("joints", Some(&r.joints), limits.max_fingers)?;
            items_at_most("contact-dof", r.contact_dof.as_deref(), limits.max_fingers)?;
            at_most("trials", r.trials, limits.max_trials)?;
            self::limits(&r.limits, limits)
        }
        Request::Synthesize(r) => {
            if r.verify {
                // Its work grows with the number of structures, which only the enumeration
                // knows (up to 100000 screw-theory instances, tens of seconds).
                return Err(
                    "unknown option 'verify' for 'synthesize': the web page does not offer it (the command line does)"
                        .to_owned(),
                );
            }
            self::limits(&r.limits, limits)
        }
        Request::Orientation(r) => at_most("profile", r.profile, limits.max_profile),
        Request::Atlas(r) => {
            if r.is_real() && r.maps_orientations() {
                // With limits each design's orientations take the arc engine tens of
                // milliseconds (17 designs a second on two cores): 25 fit the time limit.
                at_most("grid", Some(r.grid), LIMITED_ORIENTATION_GRID)
            } else {
                at_most("grid", Some(r.grid), limits.max_atlas_grid)
            }
        }
        Request::Optimize(r) => {
            if r.is_actuated() {
                // Every design's loci or conditioning map: tens to hundreds of milliseconds a
                // design, thousands of designs.
                return Err(format!(
                    "invalid value '{}' for '--metric': the web page offers area, orientation, total-area and volume (the command line also singularity-free and gci)",
                    r.metric
                ));
            }
            if r.hand.is_some() && r.metric != "area" {
                // A hand file's designs go through the arc engine, not the symmetric kernel.
                return Err(format!(
                    "invalid value '{}' for '--metric': with a hand file the web page offers area (the command line every metric)",
                    r.metric
                ));
            }
            at_most("starts", r.starts, OPTIMIZE_STARTS)?;
            at_most("max-iterations", r.max_iterations, OPTIMIZE_ITERATIONS)
        }
        _ => Ok(()),
    }
}

/// The most `optimize --starts` the web takes (its default).
const OPTIMIZE_STARTS: u32 = 8;

/// The most `optimize --max-iterations` the web takes (its default).
const OPTIMIZE_ITERATIONS: u32 = 300;

/// Whether `request` is heavy, for [`Limits::max_heavy`]: work that within the web's bounds
/// can take a good part of a second or more (a search, a grid, a sweep over orientations), where
/// the light commands answer in milliseconds.
pub(crate) fn heavy(request: &Request) -> bool {
    match request {
        Request::Synthesize(_) | Request::PaperCheck | Request::Atlas(_) | Request::Optimize(_) => {
            true
        }
        Request::Orientation(r) => r.profile.is_some(),
        // The singularity loci: every working mode traced on a grid (from the flag, or an
        // uploaded hand file's `actuated` keys).
        Request::Workspace(r) => {
            r.phi_range.is_some()
                || r.actuated.is_some()
                || r.hand
                    .file
                    .as_ref()
                    .is_some_and(|f| f.text.contains("actuated"))
        }
        Request::Contacts
        | Request::Hands
        | Request::Mobility(_)
        | Request::Criteria(_)
        | Request::Chart(_) => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn request(command: &str, pairs: &[(&str, &str)]) -> Request {
        let pairs: Vec<(String, String)> = pairs
            .iter()
            .map(|(n, v)| ((*n).to_owned(), (*v).to_owned()))
            .collect();
        Request::from_query(command, &pairs, None).expect("a valid request")
    }

    #[test]
    fn searches_grids_and_sweeps_are_heavy_and_the_rest_light() {
        let symmetric = [
            ("base-side", "1"),
            ("links", "0.6,0.4"),
            ("grasp-radius", "0.3"),
        ];
        let with = |extra: &[(&'static str, &'static str)]| {
            let mut pairs = symmetric.to_vec();
            pairs.extend_from_slice(extra);
            pairs
        };
        for (command, pairs, expected) in [
            ("synthesize", vec![], true),
            ("paper-check", vec![], true),
            ("orientation", with(&[("profile", "10")]), true),
            ("orientation", with(&[]), false),
            ("workspace", with(&[("phi-range", "0..10")]), true),
            ("workspace", with(&[("actuated", "base")]), true),
            ("workspace", with(&[]), false),
            ("contacts", vec![], false),
            (
                "mobility",
                vec![("joints", "3,6,6"), ("contact-dof", "0")],
                false,
            ),
        ] {
            assert_eq!(
                heavy(&request(command, &pairs)),
                expected,
                "{command} {pairs:?}"
            );
        }
    }

    #[test]
    fn requests_over_the_web_limits_are_refused() {
        let limits = Limits::default();
        let e = check(
            &request(
                "atlas",
                &[
                    ("grid", "41"),
                    ("base-side", "1"),
                    ("grasp-radius", "0.3"),
                    ("l1", "0.1..1"),
                    ("l2", "0.1..1"),
                ],
            ),
            &limits,
        )
        .expect_err("refused");
        assert!(e.contains("'41' for '--grid'"), "{e}");
        let e =
            check(&request("synthesize", &[("fingers", "3..9")]), &limits).expect_err("refused");
        assert!(e.contains("'3..9' for '--fingers'"), "{e}");
        let e = check(
            &request(
                "mobility",
                &[("joints", "1,1,1,1,1,1,1,1,1"), ("contact-dof", "3")],
            ),
            &limits,
        )
        .expect_err("refused");
        assert!(e.contains("'--joints'"), "{e}");
        assert!(check(&request("synthesize", &[("fingers", "3..8")]), &limits).is_ok());
    }
}
