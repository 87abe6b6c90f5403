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
//! | task | items |
//! |---|---|
//! | one constant-orientation workspace as a standalone SVG document | [`workspace_svg`] |
//! | a total-orientation workspace (every φ of a range) the same way | [`total_workspace_svg`] |
//! | a heat map of a grid of values (an atlas of designs), SVG or PNG | [`heatmap_svg`], [`heatmap_png`] ← [`HeatMap`] |
//! | design charts: `l3` against `φ` (exact and Eq. 20 sets), against `l1 + l2` or `\|l1 − l2\|` (Eq. 20 hyperbolas) | [`phi_chart_svg`], [`reach_chart_svg`], [`ReachAxis`] |
//! | any SVG document rasterised to PNG bytes | [`svg_to_png`] |
//! | what can go wrong while rasterising | [`RenderError`] |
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
mod doc;
mod error;
pub mod heatmap;
mod labels;
pub mod profile;
mod raster;
mod svg;
mod text;

pub use chart::{ReachAxis, phi_chart_svg, reach_chart_svg};
pub use error::RenderError;
pub use heatmap::{HeatMap, heatmap_png, heatmap_svg};
pub use profile::profile_svg;
pub use raster::svg_to_png;
pub use svg::{total_workspace_svg, workspace_svg};
