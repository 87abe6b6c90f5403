//! The zoomed inset: a region too small to see at the scale of the annuli (under
//! [`AREA_SHARE`] of the plot's area) is drawn again, enlarged, in a box in a corner of the
//! plot that does not cover it, with the part of the plot it shows marked and joined to it.

use handsynth_workspace::limits::limit_circle_ref;
use handsynth_workspace::{Outcome, Point, Workspace};

use super::{Frame, NEUTRAL, PLOT, finger_colour, p_marker, region_path};
use crate::axes;
use crate::page::{INK, REGION_FILL, REGION_OPACITY, REGION_STROKE, Rect};
use crate::svg_writer::SvgWriter;
use crate::text::number;

/// The inset's side, pixels.
const SIZE: f64 = 150.0;
/// Its distance from the plot's edges, pixels (clear of the frame and the tick marks).
const MARGIN: f64 = 8.0;
/// The region's share of the plot's area under which it gets an inset: issue 13's 1 %.
pub(super) const AREA_SHARE: f64 = 0.01;
/// The inset shows the region's box this many times its larger side, so the region fills it
/// with a margin.
const PAD: f64 = 1.3;
/// The least enlargement worth an inset: a long thin region may be small in area and still
/// span the plot.
const MIN_ZOOM: f64 = 2.0;
/// The least side of the mark of what the inset shows, pixels: a smaller one could not be seen.
const MARK_MIN_PX: f64 = 8.0;
/// The space kept between the inset and the mark (and the region), pixels.
const CLEARANCE: f64 = 10.0;

/// Where the inset goes and what it shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Inset {
    /// Its box on the page.
    pub(super) rect: Rect,
    /// Its world-to-pixel map.
    frame: Frame,
    /// What it shows, in the plot's pixels `[x0, y0, x1, y1]`.
    pub(super) mark: [f64; 4],
    /// Its scale over the plot's.
    zoom: f64,
}

/// `[x0, y0, x1, y1]` of `r`.
fn corners(r: Rect) -> [f64; 4] {
    [r.x, r.y, r.right(), r.bottom()]
}

fn meets(a: [f64; 4], b: [f64; 4]) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}

/// The inset of `workspace` drawn in `frame`, if its region is small enough to need one; it
/// goes in the corner of the plot that covers none of the region and the fewest of `busy` (the
/// points drawn: joints, bases, centres), the farthest from the region of those.
pub(super) fn plan(workspace: &Workspace, frame: &Frame, busy: &[(f64, f64)]) -> Option<Inset> {
    if workspace.outcome != Outcome::Region {
        return None;
    }
    let [x0, y0, x1, y1] = workspace.region.bbox?;
    let area_px = workspace.region.area * frame.scale * frame.scale;
    if !(area_px.is_finite() && area_px < AREA_SHARE * PLOT.w * PLOT.h) {
        return None;
    }
    let span = PAD * (x1 - x0).max(y1 - y0);
    let centre = Point::new(0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let (c, side) = (frame.px(centre)?, frame.len(span)?);
    let zoom = SIZE / side;
    if !(zoom.is_finite() && zoom >= MIN_ZOOM) {
        return None;
    }
    let half = 0.5 * side.max(MARK_MIN_PX);
    let mark = [c.0 - half, c.1 - half, c.0 + half, c.1 + half];
    let (left, top) = (PLOT.x + MARGIN, PLOT.y + MARGIN);
    let (right, bottom) = (PLOT.right() - MARGIN - SIZE, PLOT.bottom() - MARGIN - SIZE);
    let keep_clear = [
        mark[0] - CLEARANCE,
        mark[1] - CLEARANCE,
        mark[2] + CLEARANCE,
        mark[3] + CLEARANCE,
    ];
    let rect = [(left, top), (right, top), (left, bottom), (right, bottom)]
        .into_iter()
        .map(|(x, y)| Rect {
            x,
            y,
            w: SIZE,
            h: SIZE,
        })
        .filter(|r| !meets(corners(*r), keep_clear))
        .map(|r| {
            let b = corners(r);
            let covered = busy
                .iter()
                .filter(|p| p.0 > b[0] && p.0 < b[2] && p.1 > b[1] && p.1 < b[3])
                .count();
            let (rx, ry) = r.centre();
            (covered, -(rx - c.0).hypot(ry - c.1), r)
        })
        .min_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)))?
        .2;
    let world_x0 = centre.x - 0.5 * span;
    let world_y0 = centre.y - 0.5 * span;
    let frame = Frame::square_in(rect, world_x0, world_y0, span)?;
    Some(Inset {
        rect,
        frame,
        mark,
        zoom,
    })
}

/// The mark of what the inset shows, in the plot, and the line joining it to the inset.
pub(super) fn draw_mark(w: &mut SvgWriter, inset: &Inset) {
    let m = inset.mark;
    w.rect(
        m[0],
        m[1],
        m[2] - m[0],
        m[3] - m[1],
        &format!(
            r#"class="zoom-mark" fill="none" stroke="{REGION_STROKE}" stroke-width="1.5" stroke-dasharray="3 2""#
        ),
    );
    // From the mark's corner nearest the inset to the inset's corner nearest the mark.
    let r = inset.rect;
    let (rc, mc) = (r.centre(), (0.5 * (m[0] + m[2]), 0.5 * (m[1] + m[3])));
    let from = (
        if rc.0 < mc.0 { m[0] } else { m[2] },
        if rc.1 < mc.1 { m[1] } else { m[3] },
    );
    let to = (
        if mc.0 < rc.0 { r.x } else { r.right() },
        if mc.1 < rc.1 { r.y } else { r.bottom() },
    );
    w.line(
        from,
        to,
        &format!(
            r#"class="zoom-mark" stroke="{REGION_STROKE}" stroke-width="1" stroke-dasharray="3 2""#
        ),
    );
}

/// The inset: its box, the region enlarged with the circles that bound it and `P`, the zoom
/// and a scale bar. `clip` is the id name of the clip path of [`Inset::rect`].
pub(super) fn draw(w: &mut SvgWriter, inset: &Inset, workspace: &Workspace, clip: &str) {
    let r = inset.rect;
    let frame = &inset.frame;
    w.rect(
        r.x,
        r.y,
        r.w,
        r.h,
        r##"class="zoom-inset" fill="#ffffff" stroke="none""##,
    );
    w.clipped(clip);
    // The bounding circles, continued past the region: which constraints meet there.
    let mut seen: Vec<usize> = Vec::new();
    for arc in &workspace.region.arcs {
        if seen.contains(&arc.index) {
            continue;
        }
        seen.push(arc.index);
        // A workspace with limits numbers its circles by finger (`limit_circle_ref`): each is
        // drawn in its finger's colour; others in grey.
        let colour = if workspace.limited {
            finger_colour(limit_circle_ref(arc.index).0.saturating_sub(1))
        } else {
            NEUTRAL
        };
        if let (Some(c), Some(radius)) = (frame.px(arc.circle.center), frame.len(arc.circle.radius))
            && radius > 0.0
        {
            w.circle(
                c,
                radius,
                &format!(
                    r#"fill="none" stroke="{colour}" stroke-width="1" stroke-opacity="0.8" stroke-dasharray="4 3""#
                ),
            );
        }
    }
    if let Some(d) = region_path(&workspace.region.arcs, frame) {
        w.path(
            &d,
            &format!(
                r#"fill="{REGION_FILL}" fill-opacity="{REGION_OPACITY}" fill-rule="nonzero" stroke="{REGION_STROKE}" stroke-width="1.5" stroke-linejoin="round""#
            ),
        );
    }
    if let Some(c) = workspace
        .witness
        .as_ref()
        .and_then(|witness| frame.px(witness.point))
    {
        p_marker(w, c);
    }
    w.end_group();
    w.rect(
        r.x,
        r.y,
        r.w,
        r.h,
        &format!(r#"fill="none" stroke="{INK}" stroke-width="1""#),
    );
    let text = format!(r#"font-size="10" fill="{INK}""#);
    w.label(
        r.x + 5.0,
        r.y + 13.0,
        &text,
        &format!("zoom ×{}", zoom_text(inset.zoom)),
    );
    // A scale bar a quarter of the side or so, bottom left.
    if let Some(step) = axes::nice_step(frame.span(), 4.0)
        && let Some(len) = frame.len(step).filter(|&l| l > 2.0 && l < r.w - 20.0)
    {
        let (x0, y) = (r.x + 8.0, r.bottom() - 8.0);
        let attrs = format!(r#"stroke="{INK}" stroke-width="1.5""#);
        w.line((x0, y), (x0 + len, y), &attrs);
        w.line((x0, y - 3.0), (x0, y + 3.0), &attrs);
        w.line((x0 + len, y - 3.0), (x0 + len, y + 3.0), &attrs);
        w.label(x0, y - 5.0, &text, &number(step));
    }
}

/// The zoom, to about two significant figures (3.4, 12, 150).
fn zoom_text(zoom: f64) -> String {
    if zoom < 10.0 {
        format!("{zoom:.1}")
    } else if zoom < 100.0 {
        format!("{zoom:.0}")
    } else {
        format!("{:.0}", (zoom / 10.0).round() * 10.0)
    }
}
