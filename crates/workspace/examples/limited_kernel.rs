//! The area kernel with limits, evaluated a fixed number of times on the bench's hand (the
//! report's symmetric hand, l1 = 0.6, l2 = 0.4, l3 = 0.3, every joint and contact limit set,
//! φ = 20°): for counting its instructions under valgrind, a figure that does not drift with
//! the machine's load (`bench/run`; the README's speed table).
//!
//! With `symmetric` after the count, the atlas's path for the same hand instead: the fingers
//! built from the design each time, then the kernel along finger 1's circles (a third of the
//! boundary, by the hand's symmetry).
//!
//!     cargo run --release -p handsynth-workspace --example limited_kernel -- 1000
//!     cargo run --release -p handsynth-workspace --example limited_kernel -- 1000 symmetric

use handsynth_workspace::kernel::AreaKernel;
use handsynth_workspace::limits::{limited_fingers, symmetric_finger_limits};
use handsynth_workspace::{SymmetricHand, SymmetricLimits};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let evaluations: usize = match std::env::args().nth(1) {
        Some(n) => n.parse().unwrap_or_else(|_| {
            eprintln!("error: the number of evaluations '{n}' is not a whole number");
            std::process::exit(2)
        }),
        None => 1000,
    };
    let symmetric = match std::env::args().nth(2).as_deref() {
        None => false,
        Some("symmetric") => true,
        Some(other) => {
            eprintln!("error: the path '{other}' is not 'symmetric' (or nothing, the kernel)");
            std::process::exit(2)
        }
    };
    let design = SymmetricHand {
        base_side: 1.0,
        l1: 0.6,
        l2: 0.4,
        grasp_radius: 0.3,
    };
    let limits = SymmetricLimits {
        joints: Some([[-60.0, 120.0], [-170.0, 170.0]]),
        contact: Some([120.0, 300.0]),
        triangle: false,
    };
    let phi = 20f64.to_radians();
    let hand = limits.apply(design.hand()?)?;
    let fingers = limited_fingers(&hand, phi)?;
    let each = symmetric_finger_limits(&design, &limits)?;
    let tol = hand.tolerance();
    let mut kernel = AreaKernel::new();
    let mut area = 0.0;
    for _ in 0..evaluations {
        area = if symmetric {
            kernel.symmetric_limited_area(std::hint::black_box(&design), &each, phi)
        } else {
            kernel.limited_area(std::hint::black_box(&fingers), &tol)
        };
    }
    println!("{evaluations} evaluations, area {area}");
    Ok(())
}
