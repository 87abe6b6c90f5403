//! Joint and contact limits (issue 13): the exact workspace against an oracle that decides
//! membership by inverse kinematics on a fine grid, full-turn limits against no limits, and
//! the monotonicity of narrowing a limit.

use std::f64::consts::PI;

use handsynth_workspace::{Outcome, PlanarFinger, PlanarHand, constant_orientation};
use rand::{Rng as _, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Whether `theta` (degrees) lies in `[lo, hi]` modulo 360.
fn in_limit(theta_deg: f64, [lo, hi]: [f64; 2]) -> bool {
    (theta_deg - lo).rem_euclid(360.0) <= hi - lo
}

/// Whether finger `f`'s tip reaches `tip` with every angle inside its limits, the object at
/// orientation `phi` (radians): both elbow solutions, written out from the model in the issue
/// (θ1 absolute, θ2 from the proximal link to the distal one, ψ the direction from the tip back
/// along the distal link, less φ).
fn reaches(f: &PlanarFinger, tip: [f64; 2], phi: f64) -> bool {
    reaches_outside(f, tip, phi, None)
}

/// Whether `p` is strictly inside the polygon `v` (crossing number, written out here apart
/// from the library's).
fn inside(v: &[[f64; 2]], p: [f64; 2]) -> bool {
    let mut odd = false;
    for k in 0..v.len() {
        let (a, b) = (v[k], v[(k + 1) % v.len()]);
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            odd ^= p[0] < x;
        }
    }
    odd
}

/// [`reaches`], and, with an outline (object frame), the distal link leaving the contact in a
/// direction that does not enter the object: a point a hair along it is not inside.
fn reaches_outside(
    f: &PlanarFinger,
    tip: [f64; 2],
    phi: f64,
    outline: Option<&[[f64; 2]]>,
) -> bool {
    let (l1, l2) = (f.links[0], f.links[1]);
    let (dx, dy) = (tip[0] - f.base[0], tip[1] - f.base[1]);
    let d2 = dx * dx + dy * dy;
    let c = (d2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
    if !(-1.0..=1.0).contains(&c) {
        return false;
    }
    [c.acos(), -c.acos()].iter().any(|&t2| {
        // The elbow from the tip: A = tip − l2·u(θ1 + θ2), and A − E = l1·u(θ1).
        let t1 = dy.atan2(dx) - (l2 * t2.sin()).atan2(l1 + l2 * t2.cos());
        let (ax, ay) = (f.base[0] + l1 * t1.cos(), f.base[1] + l1 * t1.sin());
        let psi = (ay - tip[1]).atan2(ax - tip[0]) - phi;
        let deg = |r: f64| r.to_degrees();
        f.joint_limits_deg
            .as_ref()
            .is_none_or(|l| in_limit(deg(t1), l[0]) && in_limit(deg(t2), l[1]))
            && f.contact_limits_deg.is_none_or(|l| in_limit(deg(psi), l))
            && outline.is_none_or(|v| {
                let hair = 1e-7;
                let q = [
                    f.contact[0] + hair * psi.cos(),
                    f.contact[1] + hair * psi.sin(),
                ];
                !inside(v, q)
            })
    })
}

/// The workspace's area by counting grid cells whose centre every finger reaches, over the
/// box where every finger's full reach overlaps; and the cell's side.
fn grid_area(hand: &PlanarHand, phi: f64, n: usize) -> (f64, f64) {
    let mut bbox = [
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::INFINITY,
    ];
    for f in &hand.fingers {
        let (s, c) = phi.sin_cos();
        let q = [
            c * f.contact[0] - s * f.contact[1],
            s * f.contact[0] + c * f.contact[1],
        ];
        let r = f.links[0] + f.links[1];
        let centre = [f.base[0] - q[0], f.base[1] - q[1]];
        bbox = [
            bbox[0].max(centre[0] - r),
            bbox[1].max(centre[1] - r),
            bbox[2].min(centre[0] + r),
            bbox[3].min(centre[1] + r),
        ];
    }
    if bbox[0] >= bbox[2] || bbox[1] >= bbox[3] {
        return (0.0, 0.0);
    }
    let h = (bbox[2] - bbox[0]).max(bbox[3] - bbox[1]) / n as f64;
    let (nx, ny) = (
        ((bbox[2] - bbox[0]) / h).ceil() as usize,
        ((bbox[3] - bbox[1]) / h).ceil() as usize,
    );
    let mut count = 0usize;
    for i in 0..nx {
        for j in 0..ny {
            let p = [
                bbox[0] + (i as f64 + 0.5) * h,
                bbox[1] + (j as f64 + 0.5) * h,
            ];
            let all = hand.fingers.iter().all(|f| {
                let (s, c) = phi.sin_cos();
                let tip = [
                    p[0] + c * f.contact[0] - s * f.contact[1],
                    p[1] + s * f.contact[0] + c * f.contact[1],
                ];
                reaches_outside(
                    f,
                    tip,
                    phi,
                    hand.object.as_ref().map(|o| o.outline.as_slice()),
                )
            });
            count += usize::from(all);
        }
    }
    (count as f64 * h * h, h)
}

fn finger(base: [f64; 2], links: [f64; 2], contact: [f64; 2]) -> PlanarFinger {
    PlanarFinger {
        base,
        links: links.to_vec(),
        contact,
        ..Default::default()
    }
}

/// A hand of `n` two-link fingers around a unit circle holding an object of radius 0.2–0.4.
fn random_hand(rng: &mut ChaCha8Rng, n: usize) -> PlanarHand {
    let r = rng.random_range(0.2..0.4);
    PlanarHand {
        object: None,
        fingers: (0..n)
            .map(|i| {
                let a = 2.0 * PI * i as f64 / n as f64 + rng.random_range(-0.2..0.2);
                let b = a + rng.random_range(-0.3..0.3);
                finger(
                    [a.cos(), a.sin()],
                    [rng.random_range(0.45..0.9), rng.random_range(0.45..0.9)],
                    [r * b.cos(), r * b.sin()],
                )
            })
            .collect(),
    }
}

/// Random limits: some joints free, the elbow sometimes of one sign (a fixed working mode).
fn random_limits(rng: &mut ChaCha8Rng, hand: &mut PlanarHand) {
    for f in &mut hand.fingers {
        let interval = |rng: &mut ChaCha8Rng, width: std::ops::Range<f64>| {
            let lo = rng.random_range(-180.0..180.0);
            [lo, lo + rng.random_range(width)]
        };
        let theta1 = if rng.random_bool(0.8) {
            interval(rng, 120.0..330.0)
        } else {
            [-180.0, 180.0]
        };
        let theta2 = match rng.random_range(0..4) {
            0 => [0.0, rng.random_range(60.0..180.0)],
            1 => [-rng.random_range(60.0..180.0), 0.0],
            2 => interval(rng, 90.0..330.0),
            _ => [-180.0, 180.0],
        };
        f.joint_limits_deg = Some(vec![theta1, theta2]);
        f.contact_limits_deg = rng.random_bool(0.6).then(|| interval(rng, 150.0..330.0));
    }
}

/// An outline through every contact of `hand` (contacts on a circle about the object's
/// origin): each contact a vertex, or the midpoint of an edge, with a few more vertices between
/// them — star-shaped about the origin, so simple, and concave now and then.
fn random_outline(rng: &mut ChaCha8Rng, hand: &mut PlanarHand) {
    let mut angles: Vec<f64> = hand
        .fingers
        .iter()
        .map(|f| f.contact[1].atan2(f.contact[0]))
        .collect();
    angles.sort_by(f64::total_cmp);
    let r = hand.fingers[0].contact[0].hypot(hand.fingers[0].contact[1]);
    let n = angles.len();
    let mut vertices = Vec::new();
    for k in 0..n {
        let (a, next) = (
            angles[k],
            angles[(k + 1) % n] + if k + 1 == n { 2.0 * PI } else { 0.0 },
        );
        let gap = next - a;
        let prev_gap = a - angles[(k + n - 1) % n] + if k == 0 { 2.0 * PI } else { 0.0 };
        if rng.random_bool(0.5) {
            vertices.push([r * a.cos(), r * a.sin()]);
        } else {
            // The contact the midpoint of a chord of a circle of radius r / cos δ.
            let d = (0.3 * gap.min(prev_gap)).min(0.3);
            let rr = r / d.cos();
            vertices.push([rr * (a - d).cos(), rr * (a - d).sin()]);
            vertices.push([rr * (a + d).cos(), rr * (a + d).sin()]);
        }
        if gap > 0.8 {
            // A vertex between contacts, in or out: concave or convex there.
            let m = a + 0.5 * gap;
            let rm = r * rng.random_range(0.5..1.2);
            vertices.push([rm * m.cos(), rm * m.sin()]);
        }
    }
    hand.object = Some(handsynth_workspace::object::ObjectShape { outline: vertices });
}

#[test]
fn the_workspace_with_an_outline_is_the_grid_of_points_inverse_kinematics_accepts() {
    let mut rng = ChaCha8Rng::seed_from_u64(0x13_0005);
    let (mut regions, mut checked, mut tries) = (0, 0, 0);
    while checked < 24 && tries < 400 {
        tries += 1;
        let n = 2 + checked % 5;
        let mut hand = random_hand(&mut rng, n);
        random_limits(&mut rng, &mut hand);
        random_outline(&mut rng, &mut hand);
        // Contact limits the outline would cut in two are refused; those hands are skipped.
        let Ok(exact) = constant_orientation(&hand, rng.random_range(-0.6..0.6)) else {
            continue;
        };
        let phi = exact.phi;
        let (grid, h) = grid_area(&hand, phi, 250);
        checked += 1;
        let allowed = 0.25 * (2f64.sqrt() * exact.region.perimeter * h + 4.0 * h * h);
        assert!(
            (exact.region.area - grid).abs() <= allowed,
            "case {checked}: exact {} ({:?}), grid {grid} (allowed {allowed}), {hand:?}, phi {phi}",
            exact.region.area,
            exact.outcome
        );
        regions += usize::from(exact.outcome == Outcome::Region);
    }
    assert!(checked >= 24, "only {checked} hands in {tries} tries");
    assert!(
        regions >= 8,
        "only {regions} of {checked} cases had a region"
    );
}

#[test]
fn an_outline_narrows_the_workspace_and_bad_outlines_are_named() {
    let mut rng = ChaCha8Rng::seed_from_u64(0x13_0006);
    let mut narrowed = 0;
    for _ in 0..12 {
        let hand = random_hand(&mut rng, 3);
        let mut shaped = hand.clone();
        random_outline(&mut rng, &mut shaped);
        let phi = rng.random_range(-0.5..0.5);
        let free = constant_orientation(&hand, phi).expect("valid");
        let with = constant_orientation(&shaped, phi).expect("valid");
        let slack = free.tolerance.length * free.region.perimeter.max(1.0);
        assert!(with.region.area <= free.region.area + slack);
        narrowed += usize::from(with.region.area < free.region.area - slack);
    }
    assert!(narrowed >= 3, "the outline narrowed only {narrowed} of 12");
    let mut hand = random_hand(&mut rng, 3);
    hand.object = Some(handsynth_workspace::object::ObjectShape {
        outline: vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]],
    });
    let e = constant_orientation(&hand, 0.0).expect_err("a bow tie");
    assert!(e.to_string().contains("edges 1 and 3 meet"), "{e}");
    hand.object = Some(handsynth_workspace::object::ObjectShape {
        outline: vec![[-5.0, -5.0], [5.0, -5.0], [0.0, 5.0]],
    });
    let e = constant_orientation(&hand, 0.0).expect_err("contacts off the outline");
    assert!(e.to_string().contains("from the object's outline"), "{e}");
}

#[test]
fn full_turn_limits_give_exactly_the_answers_without_limits() {
    let mut rng = ChaCha8Rng::seed_from_u64(13);
    for case in 0..12 {
        let hand = random_hand(&mut rng, 2 + case % 3);
        let phi = rng.random_range(-PI..PI);
        let mut limited = hand.clone();
        for (k, f) in limited.fingers.iter_mut().enumerate() {
            let turn = [[-180.0, 180.0], [0.0, 360.0], [330.0, 690.0]][(case + k) % 3];
            f.joint_limits_deg = Some(vec![turn, turn]);
            f.contact_limits_deg = Some(turn);
        }
        let free = constant_orientation(&hand, phi).expect("valid");
        let full = constant_orientation(&limited, phi).expect("valid");
        assert_eq!(free.outcome, full.outcome, "case {case}");
        assert_eq!(free.region, full.region, "case {case}");
    }
}

#[test]
fn the_workspace_with_limits_is_the_grid_of_points_inverse_kinematics_accepts() {
    let mut rng = ChaCha8Rng::seed_from_u64(0x13_0001);
    let (mut regions, mut checked) = (0, 0);
    while checked < 40 {
        let n = 2 + checked % 5;
        let mut hand = random_hand(&mut rng, n);
        random_limits(&mut rng, &mut hand);
        let phi = rng.random_range(-0.6..0.6);
        let exact = constant_orientation(&hand, phi).expect("valid");
        let (grid, h) = grid_area(&hand, phi, 300);
        checked += 1;
        // A cell is miscounted only where the boundary crosses it: at most √2 × the
        // perimeter over h such cells, each of area h². Their errors largely cancel: a
        // quarter of that bound (the 40 cases here reach at most 2 % of it).
        let allowed = 0.25 * (2f64.sqrt() * exact.region.perimeter * h + 4.0 * h * h);
        assert!(
            (exact.region.area - grid).abs() <= allowed,
            "case {checked}: exact {} ({:?}), grid {grid} (allowed {allowed}), {hand:?}, phi {phi}",
            exact.region.area,
            exact.outcome
        );
        if exact.outcome == Outcome::Region {
            regions += 1;
            let w = exact.witness.as_ref().expect("a witness");
            for pose in &w.fingers {
                let ok = pose.within_limits.expect("limits marked");
                assert!(
                    ok.iter().any(|&b| b),
                    "case {checked}: no pose within limits"
                );
            }
        }
    }
    assert!(
        regions >= 12,
        "only {regions} of {checked} cases had a region"
    );
}

#[test]
fn narrowing_a_limit_never_enlarges_and_the_two_working_modes_cover_the_free_one() {
    let mut rng = ChaCha8Rng::seed_from_u64(0x13_0002);
    let mut covered = 0;
    for case in 0..16 {
        let mut hand = random_hand(&mut rng, 3);
        random_limits(&mut rng, &mut hand);
        // The elbows free, so that the modes split it.
        for f in &mut hand.fingers {
            f.joint_limits_deg.as_mut().expect("set")[1] = [-180.0, 180.0];
        }
        let phi = rng.random_range(-0.5..0.5);
        let whole = constant_orientation(&hand, phi).expect("valid");
        let slack = whole.tolerance.length * whole.region.perimeter.max(1.0);
        // Finger 1's proximal limit narrowed at both ends.
        let mut narrow = hand.clone();
        let l = &mut narrow.fingers[0].joint_limits_deg.as_mut().expect("set")[0];
        let w = l[1] - l[0];
        *l = [l[0] + 0.2 * w, l[1] - 0.2 * w];
        let narrowed = constant_orientation(&narrow, phi).expect("valid");
        assert!(
            narrowed.region.area <= whole.region.area + slack,
            "case {case}: narrowing gave {} > {}",
            narrowed.region.area,
            whole.region.area
        );
        // Finger 1's working modes.
        let mode = |sign: f64| {
            let mut m = hand.clone();
            m.fingers[0].joint_limits_deg.as_mut().expect("set")[1] = if sign > 0.0 {
                [0.0, 180.0]
            } else {
                [-180.0, 0.0]
            };
            constant_orientation(&m, phi).expect("valid").region.area
        };
        let (a, b) = (mode(1.0), mode(-1.0));
        assert!(
            a <= whole.region.area + slack && b <= whole.region.area + slack,
            "case {case}"
        );
        assert!(
            a + b >= whole.region.area - slack,
            "case {case}: modes {a} + {b} < {}",
            whole.region.area
        );
        covered += usize::from(whole.region.area > 0.0);
    }
    assert!(covered >= 5, "only {covered} cases had area");
}

/// The orientations at which the object can be held, with limits, against the engine at
/// 720 orientations (with outlines in two of six hands): every sampled orientation with a workspace lies in an interval, and every
/// interval wider than two samples holds a sample with a workspace.
#[test]
fn orientation_intervals_with_limits_agree_with_dense_sampling() {
    use handsynth_workspace::feasible_orientations;
    use handsynth_workspace::limits::outcome_at;
    let mut rng = ChaCha8Rng::seed_from_u64(0x13_0003);
    let (mut partial, mut cases) = (0, 0);
    while cases < 6 {
        let mut hand = random_hand(&mut rng, 2 + cases % 2);
        random_limits(&mut rng, &mut hand);
        if cases >= 4 {
            // With an outline too (contact limits it would cut in two: another hand).
            random_outline(&mut rng, &mut hand);
        }
        let Ok(set) = feasible_orientations(&hand) else {
            continue;
        };
        cases += 1;
        let inside = |phi: f64| {
            set.intervals
                .iter()
                .any(|&[a, b]| a - 1e-9 <= phi && phi <= b + 1e-9)
        };
        let n = 720;
        let mut held = Vec::with_capacity(n);
        for k in 0..n {
            let phi = -PI + 2.0 * PI * (k as f64 + 0.5) / n as f64;
            let here = outcome_at(&hand, phi).expect("valid") != Outcome::Empty;
            assert!(
                !here || inside(phi),
                "case {cases}: held at {phi} outside {:?}",
                set.intervals
            );
            held.push((phi, here));
        }
        for &[a, b] in &set.intervals {
            if b - a > 4.0 * PI / n as f64 {
                assert!(
                    held.iter().any(|&(phi, h)| h && a <= phi && phi <= b),
                    "case {cases}: nothing held in [{a}, {b}]"
                );
            }
        }
        partial += usize::from(set.total > 0.0 && set.total < 2.0 * PI - 1e-9);
    }
    assert!(partial >= 2, "only {partial} hands had a partial range");
}

/// The witness of a hand with limits is the region's deepest point: no point of the region
/// (checked on a grid, by the inverse-kinematics oracle) lies farther from the boundary than it
/// does, beyond 1e-6 of the hand's size; its poses put the tips on the contacts.
#[test]
fn the_witness_is_the_deepest_point_of_the_region() {
    let mut rng = ChaCha8Rng::seed_from_u64(0x13_0004);
    let mut regions = 0;
    let mut tries = 0;
    while regions < 8 && tries < 200 {
        tries += 1;
        let mut hand = random_hand(&mut rng, 3);
        random_limits(&mut rng, &mut hand);
        let phi = rng.random_range(-0.5..0.5);
        let w = constant_orientation(&hand, phi).expect("valid");
        if w.outcome != Outcome::Region {
            continue;
        }
        regions += 1;
        let arcs = &w.region.arcs;
        let depth = |p: handsynth_workspace::Point| {
            arcs.iter()
                .map(|a| a.distance_to(p))
                .fold(f64::INFINITY, f64::min)
        };
        let witness = w.witness.as_ref().expect("a witness");
        let searched = witness
            .interference
            .as_ref()
            .and_then(|i| i.search.as_ref())
            .map(|s| s.from);
        // If the deepest pose collided and a free one was found, the search started from the
        // deepest point: that is the one to check.
        let deepest = depth(searched.unwrap_or(witness.point));
        let b = w.region.bbox.expect("a box");
        let n = 120;
        let (s, c) = phi.sin_cos();
        for i in 0..n {
            for j in 0..n {
                let p = handsynth_workspace::Point::new(
                    b[0] + (b[2] - b[0]) * (i as f64 + 0.5) / n as f64,
                    b[1] + (b[3] - b[1]) * (j as f64 + 0.5) / n as f64,
                );
                let inside = hand.fingers.iter().all(|f| {
                    let tip = [
                        p.x + c * f.contact[0] - s * f.contact[1],
                        p.y + s * f.contact[0] + c * f.contact[1],
                    ];
                    reaches(f, tip, phi)
                });
                if inside {
                    assert!(
                        depth(p) <= deepest + 1e-6 * w.tolerance.scale,
                        "{p:?} is {} from the boundary, the witness {deepest}",
                        depth(p)
                    );
                }
            }
        }
        for pose in &witness.fingers {
            let f = &hand.fingers[pose.finger - 1];
            for config in &pose.configurations {
                let tip = handsynth_workspace::forward(f, config)
                    .last()
                    .copied()
                    .expect("a tip");
                assert!(
                    tip.distance(pose.tip) <= 1e-9,
                    "{tip:?} against {:?}",
                    pose.tip
                );
            }
        }
    }
    assert!(regions >= 8, "only {regions} regions in {tries} hands");
}

/// The interference check against an independent one: at the pose shown, links are sampled
/// at 2000 points each against the outline (a point deeper inside than the tolerance is a
/// collision) and tested pairwise for a proper crossing, written out here. A pose said to be
/// free has neither; every collision said is there.
#[test]
fn the_interference_at_the_pose_shown_is_what_sampling_the_links_finds() {
    use handsynth_workspace::interference::Obstacle;
    let mut rng = ChaCha8Rng::seed_from_u64(0x13_0007);
    let (mut free, mut colliding, mut moved, mut tries) = (0, 0, 0, 0);
    while (free < 6 || colliding < 3) && tries < 400 {
        tries += 1;
        let mut hand = random_hand(&mut rng, 3 + tries % 2);
        random_limits(&mut rng, &mut hand);
        random_outline(&mut rng, &mut hand);
        let phi = rng.random_range(-0.5..0.5);
        let Ok(w) = constant_orientation(&hand, phi) else {
            continue;
        };
        let Some(wit) = &w.witness else { continue };
        let i = wit.interference.as_ref().expect("checked with limits");
        let (s, c) = phi.sin_cos();
        let outline: Vec<[f64; 2]> = hand
            .object
            .as_ref()
            .expect("an outline")
            .outline
            .iter()
            .map(|v| {
                [
                    wit.point.x + c * v[0] - s * v[1],
                    wit.point.y + s * v[0] + c * v[1],
                ]
            })
            .collect();
        // The joints of each finger in the mode shown: base, elbow, tip.
        let chains: Vec<[[f64; 2]; 3]> = wit
            .fingers
            .iter()
            .zip(&i.modes)
            .map(|(pose, &m)| {
                let f = &hand.fingers[pose.finger - 1];
                let q = &pose.configurations[m].joint_angles;
                let a = [
                    f.base[0] + f.links[0] * q[0].cos(),
                    f.base[1] + f.links[0] * q[0].sin(),
                ];
                let t = [
                    a[0] + f.links[1] * (q[0] + q[1]).cos(),
                    a[1] + f.links[1] * (q[0] + q[1]).sin(),
                ];
                assert!(
                    (t[0] - pose.tip.x).hypot(t[1] - pose.tip.y) <= 1e-9,
                    "the tip on its contact"
                );
                assert!(
                    pose.within_limits.expect("marked")[m],
                    "the mode shown keeps within the limits"
                );
                [f.base, a, t]
            })
            .collect();
        let tol = w.tolerance.length;
        let dist_to_outline = |p: [f64; 2]| {
            (0..outline.len())
                .map(|k| {
                    let (a, b) = (outline[k], outline[(k + 1) % outline.len()]);
                    let d = [b[0] - a[0], b[1] - a[1]];
                    let t = (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1])
                        / (d[0] * d[0] + d[1] * d[1]))
                        .clamp(0.0, 1.0);
                    (p[0] - a[0] - t * d[0]).hypot(p[1] - a[1] - t * d[1])
                })
                .fold(f64::INFINITY, f64::min)
        };
        let into_object = |f: usize, l: usize| {
            let (a, b) = (chains[f][l], chains[f][l + 1]);
            (1..2000).any(|k| {
                let t = k as f64 / 2000.0;
                let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
                inside(&outline, p) && dist_to_outline(p) > 4.0 * tol
            })
        };
        let turn = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
            (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
        };
        let cross_properly = |(f, l): (usize, usize), (g, m): (usize, usize)| {
            let (a, b) = (chains[f][l], chains[f][l + 1]);
            let (c, d) = (chains[g][m], chains[g][m + 1]);
            turn(a, b, c) * turn(a, b, d) < 0.0 && turn(c, d, a) * turn(c, d, b) < 0.0
        };
        let said_object = |f: usize, l: usize| {
            i.collisions.iter().any(|c| {
                c.link.finger == f + 1 && c.link.link == l + 1 && c.with == Obstacle::Object
            })
        };
        for f in 0..chains.len() {
            for l in 0..2 {
                if into_object(f, l) {
                    assert!(
                        said_object(f, l),
                        "finger {} link {} enters the object",
                        f + 1,
                        l + 1
                    );
                }
            }
        }
        for c in &i.collisions {
            let (f, l) = (c.link.finger - 1, c.link.link - 1);
            match c.with {
                Obstacle::Object => {
                    let (a, b) = (chains[f][l], chains[f][l + 1]);
                    let inside_len = (0..2000)
                        .filter(|&k| {
                            let t = (k as f64 + 0.5) / 2000.0;
                            inside(
                                &outline,
                                [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])],
                            )
                        })
                        .count() as f64
                        / 2000.0
                        * (b[0] - a[0]).hypot(b[1] - a[1]);
                    let step = (b[0] - a[0]).hypot(b[1] - a[1]) / 2000.0;
                    assert!(
                        (inside_len - c.depth).abs() <= 4.0 * step,
                        "depth {} against sampled {inside_len}",
                        c.depth
                    );
                }
                Obstacle::Link(o) => {
                    assert!(
                        cross_properly((f, l), (o.finger - 1, o.link - 1)),
                        "a crossing said where there is none: {c:?}"
                    );
                }
            }
        }
        for f in 0..chains.len() {
            for g in f + 1..chains.len() {
                for l in 0..2 {
                    for m in 0..2 {
                        if cross_properly((f, l), (g, m)) {
                            assert!(
                                i.collisions.iter().any(|c| c.link.finger == f + 1
                                    && c.link.link == l + 1
                                    && c.with
                                        == Obstacle::Link(
                                            handsynth_workspace::interference::LinkRef {
                                                finger: g + 1,
                                                link: m + 1,
                                            }
                                        )),
                                "finger {} link {} crosses finger {} link {} unsaid",
                                f + 1,
                                l + 1,
                                g + 1,
                                m + 1
                            );
                        }
                    }
                }
            }
        }
        if i.collisions.is_empty() {
            free += 1;
        } else {
            colliding += 1;
        }
        if let Some(search) = &i.search {
            moved += usize::from(search.found);
            assert_eq!(search.found, i.collisions.is_empty());
        }
    }
    assert!(
        free >= 6 && colliding >= 3,
        "free {free}, colliding {colliding} in {tries} tries"
    );
    eprintln!("free {free}, colliding {colliding}, moved by the search {moved}, tries {tries}");
}

#[test]
fn the_symmetric_hands_area_with_limits_is_the_general_paths() {
    // The atlas's path (the fingers built from the design and each finger's limits found once,
    // no hand built) against `area_at` on the hand built and limited: random designs, limits,
    // objects and orientations. The same area to rounding (the same arithmetic but for the
    // object's directions, and Green's sum along finger 1's circles alone, three times, where
    // `area_at` sums every finger's), and a zero exactly where the other is. A quarter of
    // the cases at φ = 0, the atlas's, where the hand's tangencies meet; some with the
    // contacts on the bases there (`l3 = L/√3`), where the three fingers' annuli coincide.
    use handsynth_workspace::kernel::AreaKernel;
    use handsynth_workspace::limits::{area_at, symmetric_finger_limits};
    use handsynth_workspace::{SymmetricHand, SymmetricLimits};
    let mut rng = ChaCha8Rng::seed_from_u64(0x5EED_5359_4D4C_0001);
    let mut kernel = AreaKernel::new();
    let (mut compared, mut regions) = (0, 0);
    for case in 0..300 {
        let design = SymmetricHand {
            base_side: rng.random_range(0.5..2.0),
            l1: rng.random_range(0.1..1.5),
            l2: rng.random_range(0.1..1.5),
            grasp_radius: rng.random_range(0.05..0.6),
        };
        let design = if case % 8 == 5 {
            SymmetricHand {
                grasp_radius: design.base_side / 3f64.sqrt(),
                ..design
            }
        } else {
            design
        };
        let mut limit = |width: f64| {
            let lo = rng.random_range(-180.0..180.0);
            [lo, lo + rng.random_range(width * 0.3..width)]
        };
        let limits = SymmetricLimits {
            joints: (case % 4 != 0).then(|| [limit(300.0), limit(300.0)]),
            contact: (case % 3 != 0).then(|| limit(300.0)),
            triangle: case % 5 == 0,
        };
        let Ok(hand) = design.hand().and_then(|h| limits.apply(h)) else {
            continue;
        };
        let phi = if case % 4 == 1 {
            0.0
        } else {
            rng.random_range(-PI..PI)
        };
        let Ok(each) = symmetric_finger_limits(&design, &limits) else {
            assert!(area_at(&hand, phi).is_err(), "case {case}");
            continue;
        };
        let general = area_at(&hand, phi).expect("the hand is valid");
        let fast = kernel.symmetric_limited_area(&design, &each, phi);
        let scale2 = hand.tolerance().scale.powi(2);
        assert!(
            (fast - general).abs() <= 1e-12 * general.max(scale2),
            "case {case}: {fast} against {general}, {design:?}, {limits:?}, phi {phi}"
        );
        assert_eq!(fast > 0.0, general > 0.0, "case {case}");
        compared += 1;
        regions += usize::from(general > 0.0);
    }
    assert!(
        compared >= 150 && regions >= 30,
        "{compared} compared, {regions} regions"
    );
}

#[test]
fn the_area_kernel_with_limits_decides_as_the_engine_does() {
    // The same arrangement core with its fast paths (circles outside another finger's reach
    // not split, reaches apart ending the call, the first arc proving interior) against the
    // engine's exact classification of every piece: hands of 2–6 fingers, random limits, with
    // and without outlines, at random orientations. The same outcome, the area to rounding.
    use handsynth_workspace::limits::area_at;
    let mut rng = ChaCha8Rng::seed_from_u64(0x5EED_4C49_4D4B_0001);
    let (mut regions, mut zero) = (0, 0);
    for case in 0..160 {
        let n = 2 + case % 5;
        let mut hand = random_hand(&mut rng, n);
        random_limits(&mut rng, &mut hand);
        if case % 3 == 0 {
            random_outline(&mut rng, &mut hand);
        }
        let phi = rng.random_range(-0.6..0.6);
        // A hand whose outline cuts a contact's limits in two is refused by both alike.
        let Ok(engine) = constant_orientation(&hand, phi) else {
            assert!(area_at(&hand, phi).is_err(), "case {case}: {hand:?}");
            continue;
        };
        let kernel = area_at(&hand, phi).expect("the engine took the hand");
        let scale2 = hand.tolerance().scale.powi(2);
        assert!(
            (kernel - engine.region.area).abs() <= 1e-12 * engine.region.area.max(scale2),
            "case {case}: kernel {kernel}, engine {} ({:?}), {hand:?}, phi {phi}",
            engine.region.area,
            engine.outcome
        );
        assert_eq!(
            kernel > 0.0,
            engine.outcome == Outcome::Region,
            "case {case}"
        );
        if kernel > 0.0 {
            regions += 1;
        } else {
            zero += 1;
        }
    }
    assert!(
        regions >= 20 && zero >= 20,
        "{regions} regions, {zero} empty"
    );
}
