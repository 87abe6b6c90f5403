//! The dexterity (inverse condition number of the Jacobian) against what can be derived: 1
//! where the symmetric hand's Jacobian is isotropic, the closed form beside it, 0 on the loci.

use handsynth_actuation::{
    Actuated, ActuationError, Scheme, conditioning, inverse_condition, trace_loci,
};
use handsynth_workspace::{
    PlanarHand, Point, SymmetricHand, constant_orientation, forward, inverse,
};

fn report_hand() -> PlanarHand {
    SymmetricHand {
        base_side: 1.0,
        l1: 0.6,
        l2: 0.4,
        grasp_radius: 0.3,
    }
    .hand()
    .expect("valid")
}

fn centre(hand: &PlanarHand) -> Point {
    hand.fingers
        .iter()
        .fold(Point::new(0.0, 0.0), |s, f| s + f.base_point())
        * (1.0 / 3.0)
}

/// With the object at the centre `O` of the symmetric hand, the three fingers are one finger
/// turned by 120° twice, so with the base joints driven the rows of `J_q⁻¹·J_x'` are
/// `(d_i, c/L)/λ` with unit `d_i` 120° apart, one lever `λ` and one moment `c`:
/// `MᵀM = diag(3/2, 3/2, 3c²/L²)/λ²`. The Jacobian is isotropic for `L = √2·|c|`, and for any
/// other `L` its inverse condition number is `√(min/max)` of `3/2` and `3c²/L²`.
#[test]
fn the_symmetric_pose_is_isotropic_at_the_length_its_moment_gives() {
    let hand = report_hand();
    let o = centre(&hand);
    let scheme = Scheme::uniform(Actuated::Base, 3);
    let tol = hand.tolerance();
    for phi_deg in [0.0_f64, 20.0, 45.0] {
        let phi = phi_deg.to_radians();
        for sign in [1i8, -1] {
            // Finger 1's distal direction and moment, from the workspace crate's kinematics.
            let f = &hand.fingers[0];
            let tip = o + f.contact_vector().rotated(phi);
            let Some(configs) = inverse(f, tip, &tol) else {
                continue;
            };
            let config = configs
                .iter()
                .find(|c| (c.joint_angles[1] > 0.0) == (sign > 0))
                .expect("a mode");
            let joints = forward(f, config);
            let d = (tip - joints[1]) * (1.0 / f.links[1]);
            let r = tip - o;
            let c = r.x * d.y - r.y * d.x;
            let mode = [sign; 3];
            let isotropic = std::f64::consts::SQRT_2 * c.abs();
            let at = |length: f64| {
                inverse_condition(&hand, phi, &scheme, o, &mode, length)
                    .expect("three actuators")
                    .expect("reached")
            };
            assert!(
                (at(isotropic) - 1.0).abs() < 1e-9,
                "φ {phi_deg}, mode {sign}"
            );
            for length in [0.5 * isotropic, 3.0 * isotropic] {
                let (a, b): (f64, f64) = (1.5, 3.0 * c * c / (length * length));
                let want = (a.min(b) / a.max(b)).sqrt();
                assert!(
                    (at(length) - want).abs() < 1e-9,
                    "φ {phi_deg}, L {length}: {} against {want}",
                    at(length)
                );
            }
        }
    }
}

#[test]
fn the_conditioning_vanishes_on_the_loci_and_averages_within_bounds() {
    let hand = report_hand();
    let phi = 20f64.to_radians();
    let scheme = Scheme::uniform(Actuated::Base, 3);
    let bbox = constant_orientation(&hand, phi)
        .expect("a workspace")
        .region
        .bbox;
    let mode = vec![1, 1, 1];
    let loci = trace_loci(
        &hand,
        phi,
        &scheme,
        bbox,
        64,
        Some(std::slice::from_ref(&mode)),
    )
    .expect("three actuators");
    let length = hand.tolerance().scale;
    let mut on = 0;
    for p in loci.modes[0].curves.iter().flatten().take(50) {
        let k = inverse_condition(&hand, phi, &scheme, *p, &mode, length)
            .expect("three actuators")
            .expect("reached");
        assert!(k < 1e-6, "{k} at {p:?}, a point of the locus");
        on += 1;
    }
    assert!(on > 10);
    let map = conditioning(
        &hand,
        phi,
        &scheme,
        bbox.expect("a region"),
        60,
        &mode,
        length,
    )
    .expect("three actuators");
    assert!(map.points > 100, "{} points", map.points);
    assert!(map.gci > 0.0 && map.gci < 1.0, "{}", map.gci);
    assert!(map.range[0] >= 0.0 && map.range[1] <= 1.0 && map.range[0] < map.range[1]);
    assert_eq!(map.values.len(), 60 * 60);
    // Redundant actuation has no square Jacobian.
    let all = Scheme::uniform(Actuated::Both, 3);
    assert_eq!(
        conditioning(&hand, phi, &all, bbox.expect("a region"), 60, &mode, length).map(|c| c.gci),
        Err(ActuationError::NotSquare { actuators: 6 })
    );
}
