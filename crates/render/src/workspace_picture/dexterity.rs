//! The dexterity map under the singularity loci: the Jacobian's inverse condition number over
//! the workspace, in viridis (as the atlas's heat maps), drawn as rectangles so that the PNG
//! (resvg, without raster images) shows it as the SVG does.

use handsynth_workspace::Point;

use super::Frame;
use crate::heatmap::viridis;
use crate::svg_writer::SvgWriter;

/// The inverse condition number on a square lattice of points, for the picture.
#[derive(Debug, Clone, Default)]
pub struct ConditioningMap {
    /// The lattice's first point.
    pub origin: Point,
    /// The spacing of its points.
    pub spacing: f64,
    /// Points along each side.
    pub grid: usize,
    /// The value at each point, row by row from `origin` (`x` fastest); `None` outside the
    /// mode's workspace.
    pub values: Vec<Option<f64>>,
    /// The greatest value: the top of the colour scale (its bottom is 0).
    pub top: f64,
}

/// Cells along a side at most: the lattice is averaged over blocks to keep the SVG small.
const CELLS: usize = 100;

/// Colour levels: neighbouring cells of one level along a row are one rectangle.
const LEVELS: f64 = 48.0;

/// The colour of `v` on the map's scale.
pub(crate) fn colour(v: f64, top: f64) -> String {
    let t = if top > 0.0 { v / top } else { 0.0 };
    let [r, g, b] = viridis((t * LEVELS).round() / LEVELS);
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// Draws `map` in `frame`: each block of lattice points one cell, its mean's colour.
pub(crate) fn draw(w: &mut SvgWriter, frame: &Frame, map: &ConditioningMap) {
    let n = map.grid;
    if n == 0 || map.values.len() < n * n || map.spacing.is_nan() || map.spacing <= 0.0 {
        return;
    }
    let block = n.div_ceil(CELLS);
    let cells = n.div_ceil(block);
    let side = block as f64 * map.spacing;
    let mean = |bi: usize, bj: usize| -> Option<f64> {
        let (mut sum, mut count) = (0.0, 0usize);
        for j in bj * block..((bj + 1) * block).min(n) {
            for i in bi * block..((bi + 1) * block).min(n) {
                if let Some(v) = map.values[j * n + i].filter(|v| v.is_finite()) {
                    sum += v;
                    count += 1;
                }
            }
        }
        (count > 0).then(|| sum / count as f64)
    };
    // A block's lower-left corner: half a spacing before its first point.
    let corner = |bi: usize, bj: usize| {
        map.origin + Point::new(bi as f64 * side, bj as f64 * side)
            - Point::new(0.5, 0.5) * map.spacing
    };
    for bj in 0..cells {
        let mut bi = 0;
        while bi < cells {
            let Some(v) = mean(bi, bj) else {
                bi += 1;
                continue;
            };
            let fill = colour(v, map.top);
            let start = bi;
            bi += 1;
            while bi < cells && mean(bi, bj).is_some_and(|u| colour(u, map.top) == fill) {
                bi += 1;
            }
            let (Some((x0, y1)), Some((x1, y0))) =
                (frame.px(corner(start, bj)), frame.px(corner(bi, bj + 1)))
            else {
                continue;
            };
            // A hair wider than the cell, so that neighbours leave no seam.
            w.rect(
                x0,
                y0,
                x1 - x0 + 0.3,
                y1 - y0 + 0.3,
                &format!(r#"fill="{fill}" stroke="none""#),
            );
        }
    }
}
