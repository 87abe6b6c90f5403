//! Writes one of each picture of the crate, SVG and PNG, into a folder, to look at them:
//! `cargo run -p handsynth-render --example gallery -- /tmp/gallery` (the folder is made if
//! missing). The PNGs are set with the system's fonts, as the command line's are.

use std::path::{Path, PathBuf};

use handsynth_render::{
    HeatMap, ReachAxis, heatmap_png, heatmap_svg, phi_chart_svg, profile_svg, reach_chart_svg,
    svg_to_png, total_workspace_svg, workspace_svg,
};
use handsynth_workspace::{
    PlanarHand, SymmetricHand, constant_orientation, feasible_orientations, total_orientation,
};

fn write(dir: &Path, name: &str, svg: &str) -> Result<(), Box<dyn std::error::Error>> {
    std::fs::write(dir.join(format!("{name}.svg")), svg)?;
    std::fs::write(dir.join(format!("{name}.png")), svg_to_png(svg)?)?;
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "gallery".to_owned()),
    );
    std::fs::create_dir_all(&dir)?;

    let design = SymmetricHand {
        base_side: 1.0,
        l1: 1.25,
        l2: 0.75,
        grasp_radius: 0.6774,
    };
    let hand = design.hand()?;
    let ws = constant_orientation(&hand, 0.0)?;
    write(
        &dir,
        "workspace",
        &workspace_svg(
            &hand,
            &ws,
            "Symmetric hand: L = 1, l1 = 1.25, l2 = 0.75, l3 = 0.6774",
        ),
    )?;
    let total = total_workspace_svg(
        &hand,
        &total_orientation(&hand, 0.0, 40f64.to_radians())?,
        "Total-orientation workspace, φ from 0° to 40°",
    );
    write(&dir, "total", &total)?;

    // A hand with limits and an object (`examples/limited-hand.toml` with a triangle): the
    // limits' sectors, the elbow modes, the collisions at the pose and the zoomed inset.
    let limited = PlanarHand::from_toml(concat!(
        include_str!("../../../examples/limited-hand.toml"),
        "\n[object]\noutline = [[-0.15, -0.09], [0.15, -0.09], [0.0, 0.17]]\n"
    ))?;
    write(
        &dir,
        "workspace_limited",
        &workspace_svg(
            &limited,
            &constant_orientation(&limited, 120f64.to_radians())?,
            "A hand with limits holding a triangle, φ = 120°",
        ),
    )?;

    write(
        &dir,
        "phi_chart",
        &phi_chart_svg(
            1.0,
            1.25,
            0.75,
            "l3 against φ for L = 1, l1 = 1.25, l2 = 0.75",
        ),
    )?;
    let phis: Vec<f64> = [0.0f64, 60.0, 90.0, 120.0, 180.0]
        .iter()
        .map(|d| d.to_radians())
        .collect();
    write(
        &dir,
        "reach_sum",
        &reach_chart_svg(
            1.0,
            &phis,
            ReachAxis::Sum,
            Some([1.25, 0.75]),
            "l3 against l1 + l2",
        ),
    )?;
    write(
        &dir,
        "reach_difference",
        &reach_chart_svg(
            1.0,
            &phis,
            ReachAxis::Difference,
            Some([1.25, 0.75]),
            "l3 against |l1 − l2|",
        ),
    )?;

    let (columns, rows) = (40, 30);
    let values: Vec<f64> = (0..rows)
        .flat_map(|r| {
            (0..columns).map(move |c| {
                let (x, y) = (f64::from(c) / 39.0, f64::from(r) / 29.0);
                if x + y < 0.3 {
                    0.0
                } else {
                    (x * 3.0).sin() * y - 0.2
                }
            })
        })
        .collect();
    let map = HeatMap {
        values: &values,
        columns: columns as usize,
        rows: rows as usize,
        x_range: [0.1, 1.5],
        y_range: [0.1, 1.2],
        x_label: "l1",
        y_label: "l2",
        metric_label: "workspace area",
        zero_label: Some("empty workspace"),
        best: Some([0.85, 1.2, 0.797]),
        best_note: "",
        title: "Atlas: area over l1 × l2 (L = 1, l3 = 0.3, φ = 0)",
        subtitle: "40 × 30 designs",
    };
    std::fs::write(dir.join("heatmap.svg"), heatmap_svg(&map))?;
    std::fs::write(dir.join("heatmap.png"), heatmap_png(&map)?)?;

    let small = SymmetricHand {
        base_side: 1.0,
        l1: 0.6,
        l2: 0.4,
        grasp_radius: 0.3,
    }
    .hand()?;
    let points: Vec<(f64, f64)> = (0..=72)
        .map(|k| {
            let deg = -180.0 + 5.0 * f64::from(k);
            let area = constant_orientation(&small, deg.to_radians())
                .map(|w| w.region.area)
                .unwrap_or(f64::NAN);
            (deg, area)
        })
        .collect();
    let intervals: Vec<[f64; 2]> = feasible_orientations(&small)?
        .intervals
        .iter()
        .map(|[a, b]| [a.to_degrees(), b.to_degrees()])
        .collect();
    write(
        &dir,
        "profile",
        &profile_svg(
            &points,
            &intervals,
            "Orientation profile — L = 1, l1 = 0.6, l2 = 0.4, l3 = 0.3",
        ),
    )?;
    println!("{}", dir.display());
    Ok(())
}
