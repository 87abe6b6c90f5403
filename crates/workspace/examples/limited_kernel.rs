//! The area kernel with limits, evaluated a fixed number of times on the bench's hand (the
//! report's symmetric hand, l1 = 0.6, l2 = 0.4, l3 = 0.3, every joint and contact limit set,
//! φ = 20°): for counting its instructions under valgrind, a figure that does not drift with
//! the machine's load (`bench/run`; the README's speed table).
//!
//!     cargo run --release -p handsynth-workspace --example limited_kernel -- 1000

use handsynth_workspace::kernel::AreaKernel;
use handsynth_workspace::limits::limited_fingers;
use handsynth_workspace::{SymmetricHand, SymmetricLimits};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let evaluations: usize = match std::env::args().nth(1) {
        Some(n) => n.parse().unwrap_or_else(|_| {
            eprintln!("error: the number of evaluations '{n}' is not a whole number");
            std::process::exit(2)
        }),
        None => 1000,
    };
    let hand = SymmetricHand {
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
    let hand = limits.apply(hand.hand()?)?;
    let fingers = limited_fingers(&hand, 20f64.to_radians())?;
    let tol = hand.tolerance();
    let mut kernel = AreaKernel::new();
    let mut area = 0.0;
    for _ in 0..evaluations {
        area = kernel.limited_area(std::hint::black_box(&fingers), &tol);
    }
    println!("{evaluations} evaluations, area {area}");
    Ok(())
}
