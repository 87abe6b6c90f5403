//! Pictures of planar multi-finger hands and their workspaces, after *Structural Synthesis and
//! Geometry Analysis for Multi-Finger Hands* (NSC 89-2212-E-002-015, National Taiwan
//! University, 2000) — "the report".
//!
//! The drawing is SVG, built as text from the exact arc boundary of the workspace (SVG arc
//! commands, no polygon approximation); PNG is the same SVG rasterised by the pure-Rust
//! [`resvg`].
//!
//! # Map
//!
//! What the crate draws, and the functions that draw it. Every picture is a standalone SVG
//! document; each function has a `_with` twin that takes [`SvgOptions`] (an id prefix, for a
//! page that holds several pictures).
//!
//! | task | items | file |
//! |---|---|---|
//! | one constant-orientation workspace, with the hand holding the object | [`workspace_svg`], [`workspace_svg_with`] | `workspace_picture.rs` |
//! | a total-orientation workspace (every φ of a range) the same way | [`total_workspace_svg`], [`total_workspace_svg_with`] | `workspace_picture.rs` |
//! | design charts: `l3` against `φ` (exact and Eq. 20 sets), against `l1 + l2` or `\|l1 − l2\|` (Eq. 20 hyperbolas) | [`phi_chart_svg`], [`reach_chart_svg`] (and `_with`), [`ReachAxis`] | `chart.rs` |
//! | a heat map of a grid of values (an atlas of designs), SVG or PNG | [`heatmap_svg`], [`heatmap_svg_with`], [`heatmap_png`] ← [`HeatMap`] | `heatmap.rs` |
//! | the orientation profile: workspace area against φ | [`profile_svg`], [`profile_svg_with`] | `profile.rs` |
//! | an optimisation's convergence: best so far against evaluations, a line a start | [`convergence_svg`] | `convergence.rs` |
//! | any SVG document rasterised to PNG bytes, and what can go wrong | [`svg_to_png`], [`RenderError`] | `raster.rs`, `error.rs` |
//! | numbers and markup for a reader, the same everywhere (true minus sign, no `−0`) | [`text::number`], [`text::number_with`], [`text::escape_xml`], [`text::escape_xml_lines`] | `text.rs` |
//!
//! How the pictures are made, inside the crate:
//!
//! | part | file |
//! |---|---|
//! | the one SVG writer: elements, coordinates, escaped text with its symbols (`l1`, `L`) in serif italic, ids with their prefix | `svg_writer.rs` |
//! | the furniture every page shares: heading, plot frame, panel, legend rows, shared colours | `page.rs` |
//! | axes: nice steps, ticks and their labels, grid and axis names | `axes.rs` |
//! | placing point labels clear of each other and of the drawing | `label_placement.rs` |
//!
//! ```
//! use handsynth_workspace::{SymmetricHand, constant_orientation};
//!
//! let hand = SymmetricHand { base_side: 1.0, l1: 0.6, l2: 0.4, grasp_radius: 0.3 }
//!     .hand()
//!     .expect("valid hand");
//! let ws = constant_orientation(&hand, 0.0).expect("valid orientation");
//! let svg = handsynth_render::workspace_svg(&hand, &ws, "Symmetric hand, φ = 0°");
//! assert!(svg.starts_with("<svg"));
//! let png = handsynth_render::svg_to_png(&svg).expect("renders");
//! assert_eq!(&png[1..4], b"PNG");
//! ```

mod axes;
pub mod chart;
pub mod convergence;
mod error;
pub mod heatmap;
mod label_placement;
mod page;
pub mod profile;
mod raster;
mod svg_writer;
pub mod text;
mod workspace_picture;

pub use chart::{
    ReachAxis, phi_chart_svg, phi_chart_svg_with, reach_chart_svg, reach_chart_svg_with,
};
pub use convergence::convergence_svg;
pub use error::RenderError;
pub use heatmap::{HeatMap, heatmap_png, heatmap_svg, heatmap_svg_with};
pub use profile::{profile_svg, profile_svg_with};
pub use raster::svg_to_png;
pub use svg_writer::SvgOptions;
pub use workspace_picture::{
    ConditioningMap, SingularLoci, total_workspace_svg, total_workspace_svg_with, workspace_svg,
    workspace_svg_with, workspace_svg_with_loci,
};
