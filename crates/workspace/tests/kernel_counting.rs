//! Inputs outside the domain where the kernel may classify pieces by counting crossings (see
//! `arrangement::crossing_weight`): it must fall back to classifying each piece at its
//! midpoint, as the engine does. In a debug build (the tests') every counted piece is checked
//! against its midpoint classification by a `debug_assert` in the arrangement core, so a case
//! counted where it should not be fails there; here the area is held to the engine's. The cases
//! are an independent review's counterexamples to an earlier, narrower domain.

use handsynth_workspace::kernel::intersection_area;
use handsynth_workspace::{Annulus, Point, Tolerance, classify};

fn annulus(x: f64, y: f64, outer: f64, inner: f64) -> Annulus {
    Annulus {
        center: Point::new(x, y),
        outer,
        inner,
    }
}

/// Three annuli whose circles cross well: counting would be used for them.
fn well_crossed() -> Vec<Annulus> {
    vec![
        annulus(0.0, 0.0, 1.0, 0.5),
        annulus(0.9, 0.2, 1.0, 0.3),
        annulus(0.3, 0.8, 1.1, 0.2),
    ]
}

/// The kernel gives the engine's area (to rounding: the two sum Green's theorem differently).
fn assert_as_engine(annuli: &[Annulus], tol: &Tolerance) {
    let (kernel, engine) = (intersection_area(annuli, tol), classify(annuli, tol).1.area);
    assert!(
        (kernel - engine).abs() <= 1e-12 * engine.max(tol.scale * tol.scale),
        "kernel {kernel}, engine {engine}: {annuli:?}"
    );
}

#[test]
fn the_well_crossed_hand_gives_the_engines_area() {
    // The hand the first two cases spoil (counted, in a debug build checked piece by piece).
    let annuli = well_crossed();
    let tol = Tolerance::for_scale(2.0);
    let (kernel, engine) = (
        intersection_area(&annuli, &tol),
        classify(&annuli, &tol).1.area,
    );
    assert!(
        engine > 0.0 && (kernel - engine).abs() <= 1e-12 * engine,
        "kernel {kernel}, engine {engine}"
    );
}

#[test]
fn an_annulus_whose_hole_exceeds_its_disk_is_not_counted() {
    let mut annuli = well_crossed();
    annuli[0].inner = 1.3;
    assert_as_engine(&annuli, &Tolerance::for_scale(2.0));
}

#[test]
fn a_nan_hole_is_not_counted() {
    let mut annuli = well_crossed();
    annuli[1].inner = f64::NAN;
    assert_as_engine(&annuli, &Tolerance::for_scale(2.0));
}

#[test]
fn a_tolerance_below_rounding_is_not_counted() {
    // Annulus 3 touches circle 0 to within rounding; with a tolerance that small `intersect`
    // calls them disjoint, and the engine's midpoint falls inside annulus 3 by rounding.
    let annuli = [
        annulus(0.0, 0.0, 1.0, 0.0),
        annulus(
            0.42828459270802716,
            1.1209693607092566,
            0.3836566513153989,
            0.0,
        ),
        annulus(
            -0.4605304970014426,
            -0.19470917115432515,
            1.498333796347805,
            0.0,
        ),
        annulus(
            0.5315011795506617,
            1.3911229766401874,
            0.48919999999999997,
            0.0,
        ),
    ];
    for scale in [1e-12, 1e-9, 1e-7] {
        assert_as_engine(&annuli, &Tolerance::for_scale(scale));
    }
}

#[test]
fn nearly_concentric_circles_give_the_engines_area() {
    // The crossings of nearly concentric circles lie off them by far more than rounding; the
    // area's Green's terms must take the ends' directions, not the crossing points.
    let annuli = [
        annulus(
            -0.0017217209409179312,
            0.0029349855533386134,
            0.024826504806463267,
            0.0,
        ),
        annulus(
            1.3537072546977998e-10,
            2.7977542498271945e-11,
            0.038562728255865944,
            0.02570848550391063,
        ),
        annulus(0.0, 0.0, 0.03856272804851854, 0.02570848536567903),
    ];
    let tol = Tolerance::for_scale(0.038562728419214216);
    let (kernel, engine) = (
        intersection_area(&annuli, &tol),
        classify(&annuli, &tol).1.area,
    );
    assert!(
        (kernel - engine).abs() <= 1e-12 * tol.scale * tol.scale,
        "kernel {kernel}, engine {engine}"
    );
}
