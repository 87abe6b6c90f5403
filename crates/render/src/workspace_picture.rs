//! The workspace picture: the SVG drawing of one constant-orientation workspace (or a
//! total-orientation one) with the hand that holds the object.
//!
//! World coordinates (the hand frame, y up) map to the square plot area on the left with one
//! scale for both axes; the legend and the numbers sit in a panel on the right, outside the
//! drawing. Every coordinate is checked to be finite before it is written, so any input gives
//! a well-formed document.

use std::f64::consts::{FRAC_PI_2, TAU};
use std::fmt::Write as _;

use handsynth_workspace::{
    Arc, CircleKind, Outcome, PlanarHand, Point, RuledOut, TotalWorkspace, Workspace,
};

use crate::axes::{self, Axes};
use crate::label_placement::Placer;
use crate::page::{self, INK, Panel, REGION_FILL, REGION_OPACITY, REGION_STROKE, Rect};
use crate::svg_writer::{SvgOptions, SvgWriter, n};
use crate::text::{number, truncate, wrap};

mod dexterity;
mod inset;
mod pose;

pub use dexterity::ConditioningMap;
use inset::Inset;
use pose::{Limited, finger_points, shown_mode};

/// Document width, pixels.
pub(crate) const WIDTH: f64 = 800.0;
/// Document height, pixels.
pub(crate) const HEIGHT: f64 = 640.0;
/// Left edge of the square plot area.
const PLOT_LEFT: f64 = 64.0;
/// Top edge of the plot area.
const PLOT_TOP: f64 = 60.0;
/// Side of the plot area.
const PLOT_SIZE: f64 = 516.0;
/// Left edge of the legend panel.
const PANEL_LEFT: f64 = 596.0;
/// Width of the legend panel.
const PANEL_WIDTH: f64 = 196.0;
/// The plot area.
const PLOT: Rect = Rect {
    x: PLOT_LEFT,
    y: PLOT_TOP,
    w: PLOT_SIZE,
    h: PLOT_SIZE,
};
/// The panel: beside the plot, as tall.
const PANEL: Panel = Panel {
    rect: Rect {
        x: PANEL_LEFT,
        y: PLOT_TOP,
        w: PANEL_WIDTH,
        h: PLOT_SIZE,
    },
    chars: 30,
};
/// Width of the white halo behind labels, pixels.
const HALO: f64 = 3.5;

/// The object (grasp polygon, P).
const OBJECT: &str = "#000000";
/// The base polygon and base joints.
const BASE: &str = "#555555";
/// Neutral colour of legend samples that stand for every finger.
const NEUTRAL: &str = "#666666";
/// Warnings (empty workspace).
const WARN: &str = "#c00000";

/// One colour per finger, repeated after eight.
const FINGER_COLOURS: [&str; 8] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#e377c2", "#8c564b", "#17becf", "#7f7f00",
];

fn finger_colour(index: usize) -> &'static str {
    FINGER_COLOURS[index % FINGER_COLOURS.len()]
}

/// World-to-pixel map of a square area of the page (the plot, or the zoomed inset): one
/// scale, y flipped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Frame {
    /// The area's left edge, pixels.
    left: f64,
    /// The area's top edge, pixels.
    top: f64,
    /// The area's side, pixels.
    size: f64,
    /// World x at the left edge of the area.
    x0: f64,
    /// World y at the bottom edge of the area.
    y0: f64,
    /// Pixels per world unit.
    scale: f64,
}

impl Frame {
    /// The view `[x0, x0 + span] × [y0, y0 + span]` in the plot area.
    fn square(x0: f64, y0: f64, span: f64) -> Frame {
        Frame::square_in(PLOT, x0, y0, span).unwrap_or(Frame {
            left: PLOT_LEFT,
            top: PLOT_TOP,
            size: PLOT_SIZE,
            x0: -1.0,
            y0: -1.0,
            scale: PLOT_SIZE / 2.0,
        })
    }

    /// The view `[x0, x0 + span] × [y0, y0 + span]` in the square `area` (its width is the
    /// side), if finite.
    fn square_in(area: Rect, x0: f64, y0: f64, span: f64) -> Option<Frame> {
        let frame = Frame {
            left: area.x,
            top: area.y,
            size: area.w,
            x0,
            y0,
            scale: area.w / span,
        };
        ([frame.x0, frame.y0, frame.scale]
            .iter()
            .all(|v| v.is_finite())
            && frame.scale > 0.0)
            .then_some(frame)
    }

    /// The world length of the area's side.
    fn span(&self) -> f64 {
        self.size / self.scale
    }

    /// The pixel of world point `p`, if it is finite and not absurdly far off the page.
    pub(crate) fn px(&self, p: Point) -> Option<(f64, f64)> {
        let x = self.left + (p.x - self.x0) * self.scale;
        let y = self.top + self.size - (p.y - self.y0) * self.scale;
        let sane = |v: f64| v.is_finite() && v.abs() < 1e7;
        (sane(x) && sane(y)).then_some((x, y))
    }

    /// A world length in pixels, if finite and not absurd.
    fn len(&self, l: f64) -> Option<f64> {
        let v = l * self.scale;
        (0.0..1e7).contains(&v).then_some(v)
    }
}

/// The frame that shows the annuli's outer circles, the bases and the fingers, with a margin.
pub(crate) fn frame_for(hand: &PlanarHand, workspace: &Workspace) -> Frame {
    let mut b = [
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    ];
    let mut add = |p: Point| {
        if p.is_finite() {
            b[0] = b[0].min(p.x);
            b[1] = b[1].min(p.y);
            b[2] = b[2].max(p.x);
            b[3] = b[3].max(p.y);
        }
    };
    for a in &workspace.annuli {
        if a.outer.is_finite() && a.outer >= 0.0 {
            add(a.center + Point::new(a.outer, a.outer));
            add(a.center - Point::new(a.outer, a.outer));
        } else {
            add(a.center);
        }
    }
    for f in &hand.fingers {
        add(f.base_point());
    }
    if let Some(w) = &workspace.witness {
        add(w.point);
        for (k, pose) in w.fingers.iter().enumerate() {
            add(pose.tip);
            for p in finger_points(hand, pose, shown_mode(w, k)) {
                add(p);
            }
        }
    }
    if let Some([x0, y0, x1, y1]) = workspace.region.bbox {
        add(Point::new(x0, y0));
        add(Point::new(x1, y1));
    }
    if !(b[0] <= b[2] && b[1] <= b[3]) {
        return Frame::square(-1.0, -1.0, 2.0);
    }
    let (w, h) = (b[2] - b[0], b[3] - b[1]);
    let mut span = w.max(h);
    if !(span.is_finite() && span > 0.0) {
        span = if span.is_finite() {
            // A single point: show a unit square about it (or a bit more far from the origin).
            (b[0].abs().max(b[1].abs()) * 0.2).max(1.0)
        } else {
            return Frame::square(-1.0, -1.0, 2.0);
        };
    }
    span *= 1.12;
    let (cx, cy) = (0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]));
    Frame::square(cx - 0.5 * span, cy - 0.5 * span, span)
}

/// The marker of the object's reference point P: a ring with four ticks, the centre left open
/// so that what lies under P stays visible.
fn p_marker(w: &mut SvgWriter, c: (f64, f64)) {
    w.circle(
        c,
        5.5,
        &format!(r#"fill="none" stroke="{OBJECT}" stroke-width="2""#),
    );
    for (dx, dy) in [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
        w.line(
            (c.0 + 5.5 * dx, c.1 + 5.5 * dy),
            (c.0 + 10.0 * dx, c.1 + 10.0 * dy),
            &format!(r#"stroke="{OBJECT}" stroke-width="2""#),
        );
    }
}

/// A "+" marker.
fn cross(w: &mut SvgWriter, c: (f64, f64), size: f64, colour: &str) {
    let attrs = format!(r#"stroke="{colour}" stroke-width="2""#);
    w.line((c.0 - size, c.1), (c.0 + size, c.1), &attrs);
    w.line((c.0, c.1 - size), (c.0, c.1 + size), &attrs);
}

/// A filled square marker (a base joint).
fn square(w: &mut SvgWriter, c: (f64, f64), half: f64, colour: &str) {
    w.rect(
        c.0 - half,
        c.1 - half,
        2.0 * half,
        2.0 * half,
        &format!(r##"fill="{colour}" stroke="#ffffff" stroke-width="1""##),
    );
}

/// The SVG path data of the region bounded by `arcs` (each with the region on its left), built
/// from SVG arc commands: the arcs are chained into closed loops by matching each arc's end to
/// another's start, and every arc is split into pieces of at most a quarter turn, so that no
/// arc command is ambiguous (a full circle becomes four). Filled with the non-zero rule, outer
/// loops (counter-clockwise) fill and holes (clockwise) stay empty.
fn region_path(arcs: &[Arc], frame: &Frame) -> Option<String> {
    struct Piece {
        start: Point,
        end: Point,
        arc: Arc,
    }
    let pieces: Vec<Piece> = arcs
        .iter()
        .filter(|a| {
            a.start.is_finite()
                && a.sweep.is_finite()
                && a.sweep != 0.0
                && a.circle.center.is_finite()
                && a.circle.radius.is_finite()
                && a.circle.radius > 0.0
        })
        .map(|a| {
            let mut arc = *a;
            arc.sweep = arc.sweep.clamp(-TAU, TAU);
            Piece {
                start: arc.point_at(0.0),
                end: arc.point_at(1.0),
                arc,
            }
        })
        .collect();
    if pieces.is_empty() {
        return None;
    }
    let tol = 1e-4 * frame.span();
    let mut used = vec![false; pieces.len()];
    let mut d = String::new();
    while let Some(first) = used.iter().position(|u| !u) {
        let loop_start = pieces[first].start;
        let (x, y) = frame.px(loop_start)?;
        let _ = write!(d, "M{} {}", n(x), n(y));
        let mut current = first;
        loop {
            used[current] = true;
            let arc = pieces[current].arc;
            let r = frame.len(arc.circle.radius)?;
            let count = (arc.sweep.abs() / FRAC_PI_2).ceil().clamp(1.0, 4.0);
            // World counter-clockwise is screen clockwise once y is flipped: sweep-flag 0.
            let flag = if arc.sweep > 0.0 { 0 } else { 1 };
            for k in 1..=count as usize {
                let (x, y) = frame.px(arc.point_at(k as f64 / count))?;
                let _ = write!(d, " A{} {} 0 0 {flag} {} {}", n(r), n(r), n(x), n(y));
            }
            let end = pieces[current].end;
            if end.distance(loop_start) <= tol {
                break;
            }
            let next = (0..pieces.len())
                .filter(|&j| !used[j])
                .map(|j| (j, pieces[j].start.distance(end)))
                .filter(|&(_, dist)| dist <= tol)
                .min_by(|a, b| a.1.total_cmp(&b.1));
            match next {
                Some((j, _)) => current = j,
                None => break,
            }
        }
        d.push_str(" Z ");
    }
    Some(d.trim_end().to_owned())
}

/// A complete standalone SVG document (800 × 640 px, white background) of the
/// constant-orientation workspace `workspace` of `hand`, titled `title`.
///
/// The square plot on the left shows, in the hand frame with y up and one scale on both axes
/// (numeric ticks at a 1, 2 or 5 × 10^k step and a light grid):
///
/// - the base polygon through the finger bases (the base triangle for three fingers), the
///   bases marked and labelled `E1`, `E2`, …;
/// - per finger, in its own colour, the outer circle of the annulus of `P` (solid) and the
///   inner circle (dashed), the centres `C1`, `C2`, … marked;
/// - the workspace region filled, its boundary drawn exactly with SVG arc commands; a marked
///   dot if the workspace is a single point; if it is empty, the circles that rule it out
///   drawn thick and the reason written in the panel;
/// - the fingers in the witness configuration (the first elbow mode) as thick polylines with
///   joint dots, the object's grasp polygon through the tips `B1`, `B2`, … and the witness
///   position of `P`.
///
/// A hand with limits or an object (or a workspace computed with them) shows more:
///
/// - the pose in the elbow modes the interference check chose (else the first within the
///   limits), each elbow labelled `a` (θ2 ≤ 0, `configurations[0]`) or `b`;
/// - the object's outline placed at the witness (`P`, φ), in place of the grasp polygon;
/// - each limited joint's range as a light sector in its finger's colour, from the effective
///   limits ([`FingerLimits::of`](handsynth_workspace::limits::FingerLimits::of): the
///   contact's cut by the outline): θ1 at the base, the distal link's direction θ1 + θ2 at the
///   elbow, its direction from the contact ψ + φ at the tip;
/// - the links in a collision at the pose shown outlined in dashed red, and the panel saying
///   how many (checked at the pose shown, not over the region) and what the search for a free
///   pose found;
/// - if the region is under 1 % of the plot's area, an inset in a corner of the plot that
///   covers neither the region nor, as far as it can, the hand: the region enlarged with the
///   circles that bound it, `P`, the zoom and a scale bar, joined to a mark of where it is.
///
/// A hand without limits or an object is drawn exactly as before they were added.
///
/// The panel on the right holds the legend, the colour of each finger, the outcome (φ, area,
/// `P`) and a scale bar. The title (XML-escaped) is at the top. Text uses the families
/// "DejaVu Sans, Arial, Helvetica, sans-serif", with the symbols `l1`, `l2`, `l3`, `L` in a
/// serif italic ("DejaVu Serif, …"), and numbers with a true minus sign
/// ([`crate::text::number`]).
///
/// Never panics: non-finite coordinates are left out, and a hand and workspace that do not
/// belong together are drawn as far as they agree.
pub fn workspace_svg(hand: &PlanarHand, workspace: &Workspace, title: &str) -> String {
    workspace_svg_with(hand, workspace, title, &SvgOptions::default())
}

/// [`workspace_svg`] with `options`: its ids prefixed by [`SvgOptions::id_prefix`], for a page
/// that holds several pictures.
pub fn workspace_svg_with(
    hand: &PlanarHand,
    workspace: &Workspace,
    title: &str,
    options: &SvgOptions,
) -> String {
    let orientation = Orientation::at(workspace.phi);
    draw_workspace(hand, workspace, title, &orientation, options, None)
}

impl Orientation {
    /// The subtitle and panel line of a workspace at one orientation `phi` (radians).
    fn at(phi: f64) -> Orientation {
        let phi = number(phi.to_degrees());
        Orientation {
            subtitle: format!(
                "Where the object's reference point P can be at orientation φ = {phi}° (hand frame, y up)"
            ),
            panel: format!("φ = {phi}°"),
        }
    }
}

/// [`workspace_svg`] with the Type II singularity loci of the pose's working mode drawn over
/// the region, and named in the legend.
pub fn workspace_svg_with_loci(
    hand: &PlanarHand,
    workspace: &Workspace,
    title: &str,
    loci: &SingularLoci,
) -> String {
    let orientation = Orientation::at(workspace.phi);
    draw_workspace(
        hand,
        workspace,
        title,
        &orientation,
        &SvgOptions::default(),
        Some(loci.clone()),
    )
}

/// The total-orientation workspace over `[A, B]`: as [`workspace_svg`], with the region of the
/// points from which the object turns through the whole range, the annuli drawn at `φ = A` and
/// the fingers holding the witness at `φ = A`.
pub fn total_workspace_svg(hand: &PlanarHand, total: &TotalWorkspace, title: &str) -> String {
    total_workspace_svg_with(hand, total, title, &SvgOptions::default())
}

/// [`total_workspace_svg`] with `options`: its ids prefixed by [`SvgOptions::id_prefix`].
pub fn total_workspace_svg_with(
    hand: &PlanarHand,
    total: &TotalWorkspace,
    title: &str,
    options: &SvgOptions,
) -> String {
    let (a, b) = total.phi_range;
    let (a_deg, b_deg) = (number(a.to_degrees()), number(b.to_degrees()));
    let at_start = Workspace {
        phi: a,
        outcome: total.outcome,
        region: total.region.clone(),
        witness: total.witness.as_ref().map(|[start, _]| start.clone()),
        ruled_out_by: None,
        annuli: hand.annuli(a),
        tolerance: total.tolerance,
        limited: false,
    };
    let orientation = Orientation {
        subtitle: format!(
            "Where P can be while the object turns through every φ in [{a_deg}°, {b_deg}°] (annuli and fingers at φ = {a_deg}°)"
        ),
        panel: format!("φ ∈ [{a_deg}°, {b_deg}°]"),
    };
    draw_workspace(hand, &at_start, title, &orientation, options, None)
}

/// The name of the inset's clip path.
const INSET_CLIP: &str = "zoom-inset";

/// The name of the dexterity map's clip path: the region.
const MAP_CLIP: &str = "region-clip";

/// What the picture of a hand with limits or an object adds.
struct Extras {
    /// The hand's limits, if it has limits or an object.
    limited: Option<Limited>,
    /// The zoomed inset, if the region needs one.
    inset: Option<Inset>,
    /// The singularity loci of the working mode of the pose drawn, if asked for.
    singular: Option<SingularLoci>,
    /// With a dexterity map: the region's outline (an SVG path), which clips it.
    map_clip: Option<String>,
}

/// Type II singularity loci to draw over the region: the curves of one working mode (that of
/// the pose drawn), and the mode as the legend names it, e.g. `(−,−,−)`.
#[derive(Debug, Clone, Default)]
pub struct SingularLoci {
    /// The mode, as written in the legend.
    pub mode: String,
    /// Its curves, polylines in the hand frame.
    pub curves: Vec<Vec<Point>>,
    /// The part of the mode's workspace free of them about the pose, if known: its outer
    /// boundary then its holes, closed polylines (outlined).
    pub free: Vec<Vec<Point>>,
    /// The mode's dexterity map, drawn under the loci, if known.
    pub map: Option<ConditioningMap>,
}

/// The colour of singularity loci: dark magenta, apart from every finger's colour.
const SINGULAR: &str = "#8e24aa";

/// The pixels of what the plot marks (bases, joints, contacts, centres, `P`), for the inset to
/// keep clear of.
fn busy_points(hand: &PlanarHand, workspace: &Workspace, frame: &Frame) -> Vec<(f64, f64)> {
    let mut points: Vec<Point> = hand.fingers.iter().map(|f| f.base_point()).collect();
    points.extend(workspace.annuli.iter().map(|a| a.center));
    if let Some(w) = &workspace.witness {
        points.push(w.point);
        for (k, pose) in w.fingers.iter().enumerate() {
            let joints = finger_points(hand, pose, shown_mode(w, k));
            // The links between, too: an inset over a link would hide it.
            for pair in joints.windows(2) {
                points.extend([0.25, 0.5, 0.75].map(|t| pair[0] + (pair[1] - pair[0]) * t));
            }
            points.extend(joints);
        }
    }
    points.into_iter().filter_map(|p| frame.px(p)).collect()
}

/// How the picture names the orientation: under the title, and in the panel.
struct Orientation {
    subtitle: String,
    panel: String,
}

fn draw_workspace(
    hand: &PlanarHand,
    workspace: &Workspace,
    title: &str,
    orientation: &Orientation,
    options: &SvgOptions,
    singular: Option<SingularLoci>,
) -> String {
    let frame = frame_for(hand, workspace);
    let limited = Limited::of(hand, workspace);
    // Only a hand with limits or an object gets the inset: the picture of a hand without is
    // kept as it was.
    let inset = limited
        .as_ref()
        .and_then(|_| inset::plan(workspace, &frame, &busy_points(hand, workspace, &frame)));
    // The dexterity map is cut to the region's exact outline (its cells are a lattice's).
    let map_clip = singular
        .as_ref()
        .filter(|s| s.map.is_some())
        .and_then(|_| region_path(&workspace.region.arcs, &frame));
    let extras = Extras {
        limited,
        inset,
        singular,
        map_clip,
    };
    let title = page::title_line(title, WIDTH);
    let mut w = SvgWriter::open(WIDTH, HEIGHT, &title, options, HALO);
    let mut clips = vec![w.clip_rect("plot-area", PLOT.x, PLOT.y, PLOT.w, PLOT.h)];
    if let Some(i) = &extras.inset {
        clips.push(w.clip_rect(INSET_CLIP, i.rect.x, i.rect.y, i.rect.w, i.rect.h));
    }
    if let Some(d) = &extras.map_clip {
        clips.push(format!(
            r#"<clipPath id="{}"><path d="{d}"/></clipPath>"#,
            w.id(MAP_CLIP)
        ));
    }
    w.defs(&clips);
    w.background();
    page::heading(&mut w, &title, &[&orientation.subtitle]);

    let step = axes::nice_step(frame.span(), 9.0);
    if let Some(step) = step {
        let span = frame.span();
        let x = axes::ticks_along(frame.x0, frame.x0 + span, step, 40, "", |x| {
            frame.px(Point::new(x, frame.y0)).map(|p| p.0)
        });
        let y = axes::ticks_along(frame.y0, frame.y0 + span, step, 40, "", |y| {
            frame.px(Point::new(frame.x0, y)).map(|p| p.1)
        });
        axes::draw(
            &mut w,
            &Axes {
                plot: PLOT,
                x,
                y,
                grid: true,
                x_name: "x",
                y_name: "y",
                y_name_x: 16.0,
            },
        );
    }

    w.clipped("plot-area");
    draw_plot(&mut w, hand, workspace, &frame, &extras);
    w.end_group();
    page::plot_frame(&mut w, PLOT);

    draw_panel(
        &mut w,
        hand,
        workspace,
        &frame,
        step,
        &orientation.panel,
        &extras,
    );
    w.finish()
}

/// A unit direction for a label of point `p` of a group with centroid `centroid`: away from
/// the centroid, or spread round the clock when the points coincide.
fn away(p: Point, centroid: Point, index: usize, count: usize, tiny: f64) -> Point {
    let d = p - centroid;
    let len = d.norm();
    if len.is_finite() && len > tiny {
        d * (1.0 / len)
    } else {
        Point::unit(-FRAC_PI_2 + TAU * index as f64 / count.max(1) as f64)
    }
}

fn centroid(points: &[Point]) -> Point {
    let finite: Vec<Point> = points.iter().copied().filter(|p| p.is_finite()).collect();
    if finite.is_empty() {
        return Point::default();
    }
    finite.iter().fold(Point::default(), |s, &p| s + p) * (1.0 / finite.len() as f64)
}

/// Writes a bold point label centred at `c` (from [`Placer::place`]).
fn point_label(w: &mut SvgWriter, c: (f64, f64), font: f64, colour: &str, text: &str) {
    w.label(
        c.0,
        c.1 + 0.36 * font,
        &format!(
            r#"text-anchor="middle" font-size="{}" font-weight="bold" fill="{colour}""#,
            n(font)
        ),
        text,
    );
}

/// World direction `d` as a screen direction (y down).
fn screen(d: Point) -> (f64, f64) {
    (d.x, -d.y)
}

/// The smallest region, in pixels across, drawn without a ring round it.
const SMALL_REGION_PX: f64 = 30.0;

/// The pixel box of the region, if it has one.
fn region_px(workspace: &Workspace, frame: &Frame) -> Option<[f64; 4]> {
    let [x0, y0, x1, y1] = workspace.region.bbox?;
    let (a, b) = (frame.px(Point::new(x0, y1))?, frame.px(Point::new(x1, y0))?);
    Some([a.0, a.1, b.0, b.1])
}

/// Whether the region is too small at this scale to be seen without a ring round it.
fn region_is_small(workspace: &Workspace, frame: &Frame) -> bool {
    workspace.outcome == Outcome::Region
        && region_px(workspace, frame)
            .is_some_and(|b| (b[2] - b[0]).max(b[3] - b[1]) < SMALL_REGION_PX)
}

/// Everything inside the plot area.
fn draw_plot(
    w: &mut SvgWriter,
    hand: &PlanarHand,
    workspace: &Workspace,
    frame: &Frame,
    extras: &Extras,
) {
    let tiny = 1e-6 * frame.span();
    let highlighted = |finger: usize, kind: CircleKind| {
        workspace.ruled_out_by.as_ref().is_some_and(|r: &RuledOut| {
            r.circles
                .iter()
                .any(|c| c.finger == finger && c.kind == kind)
        })
    };
    let mut placer = Placer::within([
        PLOT_LEFT + 2.0,
        PLOT_TOP + 2.0,
        PLOT_LEFT + PLOT_SIZE - 2.0,
        PLOT_TOP + PLOT_SIZE - 2.0,
    ]);
    if let Some(i) = &extras.inset {
        placer.reserve([i.rect.x, i.rect.y, i.rect.right(), i.rect.bottom()]);
    }

    // A curve: its arcs, thick, open (no chord closes them).
    if workspace.outcome == Outcome::Curve {
        for arc in &workspace.region.arcs {
            if let Some(d) = region_path(std::slice::from_ref(arc), frame) {
                w.path(
                    d.trim_end_matches('Z').trim_end(),
                    &format!(
                        r#"fill="none" stroke="{REGION_STROKE}" stroke-width="4" stroke-linecap="round""#
                    ),
                );
            }
        }
    }
    // The region, under everything else.
    if workspace.outcome == Outcome::Region {
        if let Some(d) = region_path(&workspace.region.arcs, frame) {
            w.path(
                &d,
                &format!(
                    r#"fill="{REGION_FILL}" fill-opacity="{REGION_OPACITY}" fill-rule="nonzero" stroke="{REGION_STROKE}" stroke-width="1.5" stroke-linejoin="round""#
                ),
            );
        }
        if let Some(i) = &extras.inset {
            // The inset's mark says where the region is, as the ring would.
            inset::draw_mark(w, i);
            let m = i.mark;
            placer.reserve([m[0] - 1.0, m[1] - 1.0, m[2] + 1.0, m[3] + 1.0]);
        } else if region_is_small(workspace, frame)
            && let Some(b) = region_px(workspace, frame)
        {
            let c = (0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]));
            let r = (0.5 * (b[2] - b[0]).hypot(b[3] - b[1]) + 5.0).max(16.0);
            let ring = format!(
                r#"fill="none" stroke="{REGION_STROKE}" stroke-width="2" stroke-dasharray="3 3""#
            );
            w.circle(c, r, &ring);
            placer.obstacle(c, r + 1.0);
        }
    }

    // The singularity loci, over the region, and the part free of them about the pose.
    if let Some(s) = &extras.singular {
        if let (Some(map), Some(_)) = (&s.map, &extras.map_clip) {
            w.clipped(MAP_CLIP);
            dexterity::draw(w, frame, map);
            w.end_group();
        }
        for ring in &s.free {
            let px: Vec<(f64, f64)> = ring.iter().filter_map(|&p| frame.px(p)).collect();
            // White under dashes, to show over the map's dark and light alike.
            w.poly(
                &px,
                true,
                r#"fill="none" stroke="white" stroke-width="3.5" stroke-linejoin="round""#,
            );
            w.poly(
                &px,
                true,
                &format!(
                    r#"class="singularity-free" fill="none" stroke="{SINGULAR}" stroke-width="1.8" stroke-dasharray="6 3" stroke-linejoin="round""#
                ),
            );
        }
        for curve in &s.curves {
            let px: Vec<(f64, f64)> = curve.iter().filter_map(|&p| frame.px(p)).collect();
            w.poly(
                &px,
                false,
                &format!(
                    r#"fill="none" stroke="{SINGULAR}" stroke-width="2" stroke-linejoin="round" stroke-linecap="round""#
                ),
            );
        }
    }

    // The annuli. Circles that coincide on the picture are drawn in turns of their fingers'
    // colours, so that none hides another.
    let mut circles: Vec<(usize, CircleKind, (f64, f64), f64)> = Vec::new();
    for (i, a) in workspace.annuli.iter().enumerate() {
        let Some(c) = frame.px(a.center) else {
            continue;
        };
        for (kind, radius) in [(CircleKind::Outer, a.outer), (CircleKind::Inner, a.inner)] {
            if let Some(r) = frame.len(radius).filter(|&r| r > 0.0) {
                circles.push((i, kind, c, r));
            }
        }
    }
    let same = |a: &(usize, CircleKind, (f64, f64), f64),
                b: &(usize, CircleKind, (f64, f64), f64)| {
        (a.2.0 - b.2.0).abs() < 0.5 && (a.2.1 - b.2.1).abs() < 0.5 && (a.3 - b.3).abs() < 0.5
    };
    for (k, circle) in circles.iter().enumerate() {
        let &(i, kind, c, r) = circle;
        let group = circles.iter().filter(|o| same(o, circle)).count();
        let turn = circles[..k].iter().filter(|o| same(o, circle)).count();
        let width = if highlighted(i + 1, kind) { 3.5 } else { 1.3 };
        let dash = match (kind, group) {
            (CircleKind::Outer, 1) => String::new(),
            (CircleKind::Inner, 1) => r#" stroke-dasharray="7 4""#.to_owned(),
            (CircleKind::Outer, m) => format!(
                r#" stroke-dasharray="10 {}" stroke-dashoffset="{}""#,
                10 * (m - 1),
                10 * turn
            ),
            (CircleKind::Inner, m) => format!(
                r#" stroke-dasharray="7 {}" stroke-dashoffset="{}""#,
                11 * m - 7,
                11 * turn
            ),
        };
        w.circle(
            c,
            r,
            &format!(
                r#"fill="none" stroke="{}" stroke-width="{width}"{dash}"#,
                finger_colour(i)
            ),
        );
    }

    // The base polygon.
    let bases: Vec<Point> = hand.fingers.iter().map(|f| f.base_point()).collect();
    let base_px: Vec<(f64, f64)> = bases.iter().filter_map(|&p| frame.px(p)).collect();
    w.poly(
        &base_px,
        base_px.len() > 2,
        &format!(r#"fill="none" stroke="{BASE}" stroke-width="2" stroke-linejoin="round""#),
    );
    let edges = |placer: &mut Placer, points: &[(f64, f64)], closed: bool, radius: f64| {
        let count = if closed && points.len() > 2 {
            points.len()
        } else {
            points.len().saturating_sub(1)
        };
        for k in 0..count {
            placer.segment(points[k], points[(k + 1) % points.len()], radius);
        }
    };
    edges(&mut placer, &base_px, true, 2.0);

    // The object and the fingers in the witness pose.
    if let Some(witness) = &workspace.witness {
        if workspace.outcome == Outcome::Point
            && let Some(c) = frame.px(witness.point)
        {
            let dot = format!(
                r#"fill="{REGION_FILL}" fill-opacity="0.8" stroke="{REGION_STROKE}" stroke-width="1.5""#
            );
            w.circle(c, 9.0, &dot);
        }
        let tips: Vec<(f64, f64)> = witness
            .fingers
            .iter()
            .filter_map(|f| frame.px(f.tip))
            .collect();
        // The object: its outline where the hand has one, else the polygon of the contacts.
        if let Some(outline) = pose::outline_px(hand, witness, workspace.phi, frame) {
            w.poly(&outline, true, pose::OUTLINE_ATTRS);
            edges(&mut placer, &outline, true, 1.5);
        } else {
            w.poly(
                &tips,
                tips.len() > 2,
                &format!(
                    r#"fill="none" stroke="{OBJECT}" stroke-width="2.2" stroke-linejoin="round""#
                ),
            );
            edges(&mut placer, &tips, true, 2.0);
        }
        if let Some(limited) = &extras.limited {
            for (k, pose) in witness.fingers.iter().enumerate() {
                pose::draw_sectors(
                    w,
                    frame,
                    hand,
                    limited,
                    pose,
                    shown_mode(witness, k),
                    workspace.phi,
                );
            }
        }
        pose::draw_collisions(w, frame, hand, witness, WARN);
        for (k, pose) in witness.fingers.iter().enumerate() {
            let colour = finger_colour(pose.finger.saturating_sub(1));
            let joints: Vec<(f64, f64)> = finger_points(hand, pose, shown_mode(witness, k))
                .into_iter()
                .filter_map(|p| frame.px(p))
                .collect();
            w.poly(
                &joints,
                false,
                &format!(
                    r#"fill="none" stroke="{colour}" stroke-width="5" stroke-linecap="round" stroke-linejoin="round" stroke-opacity="0.9""#
                ),
            );
            edges(&mut placer, &joints, false, 3.5);
            // Joints between links (not the base, not the tip).
            for &j in joints.iter().skip(1).take(joints.len().saturating_sub(2)) {
                w.circle(
                    j,
                    4.0,
                    &format!(r##"fill="#ffffff" stroke="{colour}" stroke-width="2""##),
                );
                placer.obstacle(j, 5.0);
            }
        }
        for &t in &tips {
            w.circle(t, 3.5, &format!(r#"fill="{OBJECT}""#));
            placer.obstacle(t, 4.5);
        }
    }

    // Centres and bases, over the fingers.
    let centres: Vec<Point> = workspace.annuli.iter().map(|a| a.center).collect();
    for (i, &c) in centres.iter().enumerate() {
        if let Some(p) = frame.px(c) {
            cross(w, p, 5.0, finger_colour(i));
            placer.obstacle(p, 6.0);
        }
    }
    for &p in &base_px {
        square(w, p, 5.0, BASE);
        placer.obstacle(p, 7.0);
    }

    // P, over everything but the labels.
    let p_px = workspace
        .witness
        .as_ref()
        .and_then(|witness| frame.px(witness.point));
    if let Some(c) = p_px {
        p_marker(w, c);
        placer.obstacle(c, 11.0);
    }

    // Labels: P first, then the contacts, the bases and the centres.
    if let Some(c) = p_px {
        let at = placer.place(c, (1.0, -1.0), 9.0, 1, 14.0);
        point_label(w, at, 14.0, OBJECT, "P");
    }
    if let Some(witness) = &workspace.witness {
        let count = witness.fingers.len();
        for (k, pose) in witness.fingers.iter().enumerate() {
            if let Some(p) = frame.px(pose.tip) {
                let dir = screen(away(pose.tip, witness.point, k, count, tiny));
                let text = format!("B{}", pose.finger);
                let at = placer.place(p, dir, 5.0, text.chars().count(), 13.0);
                point_label(w, at, 13.0, OBJECT, &text);
            }
        }
        // The elbow modes, beside each elbow on its outer side.
        if extras.limited.is_some() {
            for (k, pose) in witness.fingers.iter().enumerate() {
                let mode = shown_mode(witness, k);
                let joints = finger_points(hand, pose, mode);
                let (Some(&base), Some(&elbow), Some(&tip)) =
                    (joints.first(), joints.get(1), joints.last())
                else {
                    continue;
                };
                if joints.len() < 3 {
                    continue;
                }
                if let Some(p) = frame.px(elbow) {
                    let mid = (base + tip) * 0.5;
                    let dir = screen(away(elbow, mid, k, count, tiny));
                    let at = placer.place(p, dir, 6.0, 1, MODE_FONT);
                    let colour = finger_colour(pose.finger.saturating_sub(1));
                    w.label(
                        at.0,
                        at.1 + 0.36 * MODE_FONT,
                        &format!(
                            r#"class="elbow-mode" text-anchor="middle" font-size="{}" font-weight="bold" font-style="italic" fill="{colour}""#,
                            n(MODE_FONT)
                        ),
                        if mode == 0 { "a" } else { "b" },
                    );
                }
            }
        }
    }
    let base_mid = centroid(&bases);
    for (i, &b) in bases.iter().enumerate() {
        if let Some(p) = frame.px(b) {
            let dir = screen(away(b, base_mid, i, bases.len(), tiny));
            let text = format!("E{}", i + 1);
            let at = placer.place(p, dir, 7.0, text.chars().count(), 13.0);
            point_label(w, at, 13.0, BASE, &text);
        }
    }
    let centre_mid = centroid(&centres);
    for (i, &c) in centres.iter().enumerate() {
        if let Some(p) = frame.px(c) {
            let dir = screen(away(c, centre_mid, i, centres.len(), tiny));
            let text = format!("C{}", i + 1);
            let at = placer.place(p, dir, 5.0, text.chars().count(), 13.0);
            point_label(w, at, 13.0, finger_colour(i), &text);
        }
    }
    if workspace.outcome == Outcome::Empty {
        w.label(
            PLOT_LEFT + PLOT_SIZE / 2.0,
            PLOT_TOP + 28.0,
            &format!(r#"text-anchor="middle" font-size="18" font-weight="bold" fill="{WARN}""#),
            "workspace empty",
        );
    }
    if let Some(i) = &extras.inset {
        inset::draw(w, i, workspace, INSET_CLIP);
    }
}

/// The size of the elbow-mode letters, pixels: smaller than the point labels.
const MODE_FONT: f64 = 12.0;

/// The lowest baseline of the panel's result lines, above the scale bar.
const RESULT_BOTTOM: f64 = PLOT_TOP + PLOT_SIZE - 56.0;
/// The lowest baseline of the interference lines: small text, clear of the scale bar's label
/// (its baseline 32 px from the bottom, 12 px high).
const INTERFERENCE_BOTTOM: f64 = PLOT_TOP + PLOT_SIZE - 48.0;
/// The most characters of a line of the interference notes (11 px in the panel's width).
const NOTE_CHARS: usize = 33;
/// The spacing of the legend rows a hand with limits or an object adds: a little tighter, so
/// the result below them keeps its room.
const LIMITED_ROW: f64 = 19.0;

/// The panel's lines on interference at the pose shown: how many collisions, that it is the
/// pose's and not the region's, and the search for a free pose if there was one; cut at
/// [`INTERFERENCE_BOTTOM`].
fn interference_lines(
    w: &mut SvgWriter,
    y: &mut f64,
    interference: &handsynth_workspace::interference::Interference,
) {
    let count = interference.collisions.len();
    if *y + 17.0 > INTERFERENCE_BOTTOM {
        return;
    }
    *y += 17.0;
    if count == 0 {
        PANEL.note(w, *y, 0.0, "", "no interference at this pose");
    } else {
        PANEL.note(
            w,
            *y,
            0.0,
            &format!(r#"font-weight="bold" fill="{WARN}""#),
            &format!(
                "{count} collision{} at this pose",
                if count == 1 { "" } else { "s" }
            ),
        );
    }
    let mut notes = vec!["(checked at the pose shown, not over the region)".to_owned()];
    if let Some(s) = &interference.search {
        let points = format!("{} point{}", s.points, if s.points == 1 { "" } else { "s" });
        notes.push(if s.found {
            format!("(the deepest pose collides: this one was found in a search of {points})")
        } else {
            format!("no free pose in {points} tried")
        });
    }
    for note in notes {
        for l in wrap(&note, NOTE_CHARS) {
            if *y + 15.0 > INTERFERENCE_BOTTOM {
                return;
            }
            *y += 15.0;
            PANEL.small(w, *y, "#333333", &l);
        }
    }
}

/// The legend, the finger colours, the result and the scale bar.
fn draw_panel(
    w: &mut SvgWriter,
    hand: &PlanarHand,
    workspace: &Workspace,
    frame: &Frame,
    step: Option<f64>,
    orientation: &str,
    extras: &Extras,
) {
    let panel = PANEL;
    let x = panel.left();
    PANEL.draw(w);
    let mut y = PLOT_TOP + 20.0;
    panel.heading(w, y, "Legend");
    y += 20.0;

    // Region.
    let region_text = match workspace.outcome {
        Outcome::Region => "workspace of P",
        Outcome::Point => "workspace: one point",
        Outcome::Curve => "workspace: a curve",
        Outcome::Empty => "workspace (empty)",
    };
    panel.row(w, y, region_text, |w, x, y| {
        page::swatch(
            w,
            x,
            y,
            &format!(
                r#"fill="{REGION_FILL}" fill-opacity="{REGION_OPACITY}" stroke="{REGION_STROKE}" stroke-width="1.5""#
            ),
        );
    });
    y += 21.0;
    panel.row(w, y, "outer circle (reach)", |w, x, y| {
        page::line_sample(
            w,
            x,
            y,
            &format!(r#"stroke="{NEUTRAL}" stroke-width="1.5""#),
        );
    });
    y += 21.0;
    panel.row(w, y, "inner circle", |w, x, y| {
        page::line_sample(
            w,
            x,
            y,
            &format!(r#"stroke="{NEUTRAL}" stroke-width="1.5" stroke-dasharray="7 4""#),
        );
    });
    y += 21.0;
    panel.row(w, y, "Ci  annulus centre", |w, x, y| {
        cross(w, (x + 15.0, y), 5.0, NEUTRAL);
    });
    y += 21.0;
    panel.row(w, y, "Ei  base, base polygon", |w, x, y| {
        page::line_sample(w, x, y, &format!(r#"stroke="{BASE}" stroke-width="2""#));
        square(w, (x + 2.0, y), 4.5, BASE);
        square(w, (x + 28.0, y), 4.5, BASE);
    });
    if workspace.witness.is_some() {
        y += 21.0;
        panel.row(w, y, "finger (a pose at P)", |w, x, y| {
            w.line(
                (x, y + 3.0),
                (x + 30.0, y - 3.0),
                &format!(r#"stroke="{NEUTRAL}" stroke-width="5" stroke-linecap="round""#),
            );
            w.circle(
                (x + 15.0, y),
                4.0,
                &format!(r##"fill="#ffffff" stroke="{NEUTRAL}" stroke-width="2""##),
            );
        });
        y += 21.0;
        if hand.object.is_some() {
            panel.row(w, y, "object outline, Bi", |w, x, y| {
                let triangle = [(x, y + 5.0), (x + 30.0, y + 5.0), (x + 15.0, y - 6.0)];
                w.poly(&triangle, true, pose::OUTLINE_ATTRS);
                w.circle((x, y + 5.0), 3.0, &format!(r#"fill="{OBJECT}""#));
                w.circle((x + 30.0, y + 5.0), 3.0, &format!(r#"fill="{OBJECT}""#));
            });
        } else {
            panel.row(w, y, "object, contacts Bi", |w, x, y| {
                page::line_sample(w, x, y, &format!(r#"stroke="{OBJECT}" stroke-width="2.2""#));
                w.circle((x, y), 3.5, &format!(r#"fill="{OBJECT}""#));
                w.circle((x + 30.0, y), 3.5, &format!(r#"fill="{OBJECT}""#));
            });
        }
        y += 21.0;
        panel.row(w, y, "P  object's ref. point", |w, x, y| {
            p_marker(w, (x + 15.0, y));
        });
        if let Some(s) = &extras.singular {
            y += 21.0;
            let label = format!("Type II singular {}", s.mode);
            panel.row(w, y, &label, |w, x, y| {
                page::line_sample(w, x, y, &format!(r#"stroke="{SINGULAR}" stroke-width="2""#));
            });
            if !s.free.is_empty() {
                y += 21.0;
                panel.row(w, y, "free of them from P", |w, x, y| {
                    page::line_sample(
                        w,
                        x,
                        y,
                        &format!(
                            r#"stroke="{SINGULAR}" stroke-width="1.8" stroke-dasharray="6 3""#
                        ),
                    );
                });
            }
            if let Some(map) = &s.map {
                y += 21.0;
                let label = format!("σmin/σmax, 0 to {}", number(map.top));
                panel.row(w, y, &label, |w, x, y| {
                    for k in 0..6 {
                        let v = map.top * k as f64 / 5.0;
                        w.rect(
                            x + 5.0 * k as f64,
                            y - 6.0,
                            5.3,
                            12.0,
                            &format!(r#"fill="{}" stroke="none""#, dexterity::colour(v, map.top)),
                        );
                    }
                });
            }
        }
        if extras.limited.is_some() {
            y += LIMITED_ROW;
            panel.row(w, y, "joint limits (allowed)", |w, x, y| {
                let range = handsynth_workspace::limits::AngleRange {
                    start: 0.0,
                    width: FRAC_PI_2,
                };
                if let Some(d) = pose::sector_path((x + 8.0, y + 7.0), 16.0, range) {
                    w.path(
                        &d,
                        &format!(
                            r#"fill="{NEUTRAL}" fill-opacity="{}" stroke="{NEUTRAL}" stroke-opacity="0.6" stroke-width="1""#,
                            pose::SECTOR_OPACITY
                        ),
                    );
                }
            });
            y += LIMITED_ROW;
            panel.row(w, y, "elbow mode", |w, x, y| {
                w.text(
                    x + 15.0,
                    y + 4.0,
                    &format!(
                        r#"text-anchor="middle" font-size="{}" font-weight="bold" font-style="italic" fill="{NEUTRAL}""#,
                        n(MODE_FONT)
                    ),
                    "a b",
                );
            });
            // The convention of `inverse`: elbow a first, with θ2 ≤ 0 on two links.
            y += 16.0;
            w.text(
                x + 38.0,
                y,
                r##"font-size="11" fill="#333333""##,
                "a: θ2 ≤ 0,  b: θ2 ≥ 0",
            );
            y += 2.0;
        }
        let collisions = workspace
            .witness
            .as_ref()
            .and_then(|wt| wt.interference.as_ref())
            .is_some_and(|i| !i.collisions.is_empty());
        if collisions {
            y += LIMITED_ROW;
            panel.row(w, y, "link in collision", |w, x, y| {
                w.line((x, y), (x + 30.0, y), &pose::collision_attrs(WARN));
                w.line((x, y), (x + 30.0, y), pose::COLLISION_GAP_ATTRS);
                page::line_sample(w, x, y, &format!(r#"stroke="{NEUTRAL}" stroke-width="5""#));
            });
        }
    }

    // Finger colours.
    // A hand with limits has more to say: its sections sit a little closer.
    let tighter = if extras.limited.is_some() { 4.0 } else { 0.0 };
    y += 28.0 - tighter;
    panel.heading(w, y, "Fingers");
    let count = hand.fingers.len().max(workspace.annuli.len());
    let shown = count.min(12);
    for i in 0..shown {
        if i % 4 == 0 {
            y += 20.0;
        }
        let cx = x + (i % 4) as f64 * 46.0;
        w.line(
            (cx, y),
            (cx + 20.0, y),
            &format!(
                r#"stroke="{}" stroke-width="5" stroke-linecap="round""#,
                finger_colour(i)
            ),
        );
        w.text(
            cx + 25.0,
            y + 4.0,
            r#"font-size="12""#,
            &format!("{}", i + 1),
        );
    }
    if count > shown {
        y += 18.0;
        panel.small(w, y, "#000000", &format!("… and {} more", count - shown));
    }

    // Result.
    y += 30.0 - tighter;
    panel.heading(w, y, "Result");
    let line = |w: &mut SvgWriter, y: &mut f64, attrs: &str, text: &str| {
        *y += 17.0;
        panel.note(w, *y, 0.0, attrs, text);
    };
    line(w, &mut y, "", orientation);
    match workspace.outcome {
        Outcome::Region => {
            line(w, &mut y, "", "outcome: region");
            // With an inset, the inset says it (and the panel has the interference to say).
            if extras.inset.is_none() && region_is_small(workspace, frame) {
                line(w, &mut y, "", "(small at this scale: ringed)");
            }
            line(
                w,
                &mut y,
                "",
                &format!("area = {}", number(workspace.region.area)),
            );
        }
        Outcome::Point => {
            line(w, &mut y, "", "outcome: a single point");
            line(w, &mut y, "", "area = 0");
        }
        Outcome::Curve => {
            line(w, &mut y, "", "outcome: a curve");
            line(
                w,
                &mut y,
                "",
                &format!("length = {}", number(workspace.region.perimeter)),
            );
        }
        Outcome::Empty => {
            line(
                w,
                &mut y,
                &format!(r#"font-weight="bold" fill="{WARN}""#),
                "outcome: empty",
            );
        }
    }
    if let Some(witness) = &workspace.witness {
        line(
            w,
            &mut y,
            "",
            &format!(
                "P = ({}, {})",
                number(witness.point.x),
                number(witness.point.y)
            ),
        );
        if let Some(i) = &witness.interference {
            interference_lines(w, &mut y, i);
        }
    }
    if let Some(r) = &workspace.ruled_out_by {
        let fingers: Vec<String> = r.fingers.iter().map(ToString::to_string).collect();
        line(
            w,
            &mut y,
            "",
            &format!("ruled out by fingers {}:", fingers.join(", ")),
        );
        let bottom = RESULT_BOTTOM;
        let lines = wrap(&r.reason, 29);
        for (k, l) in lines.iter().enumerate() {
            if y + 15.0 > bottom {
                break;
            }
            let text = if k + 1 < lines.len() && y + 30.0 > bottom {
                truncate(&format!("{l} …"), 30)
            } else {
                l.clone()
            };
            y += 15.0;
            panel.small(w, y, "#333333", &text);
        }
        if y + 15.0 <= bottom {
            y += 15.0;
            panel.small(w, y, "#333333", "(those circles drawn thick)");
        }
    }

    // Scale bar.
    if let Some(step) = step
        && let Some(len) = frame
            .len(step)
            .filter(|&l| l > 2.0 && l <= PANEL_WIDTH - 20.0)
    {
        let by = PLOT_TOP + PLOT_SIZE - 22.0;
        let attrs = format!(r#"stroke="{INK}" stroke-width="2""#);
        let (x0, x1) = (x, x + len);
        w.line((x0, by), (x1, by), &attrs);
        w.line((x0, by - 5.0), (x0, by + 5.0), &attrs);
        w.line((x1, by - 5.0), (x1, by + 5.0), &attrs);
        panel.note(
            w,
            by - 10.0,
            0.0,
            "",
            &format!(
                "scale: {} length unit{}",
                number(step),
                if step == 1.0 { "" } else { "s" }
            ),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The checks of the helpers this module had (`escape`, `wrap`, `short`, `n`,
    /// `truncate`), on the shared ones that replaced them; `short`'s ASCII minus and untrimmed
    /// exponent are now the shared formatter's true minus and trimmed exponent.
    #[test]
    fn escaping_and_wrapping() {
        use crate::text::escape_xml;
        assert_eq!(escape_xml("a<b & \"c\"\u{1}"), "a&lt;b &amp; &quot;c&quot;");
        assert_eq!(
            wrap("one two three four", 9),
            vec!["one two", "three", "four"]
        );
        assert_eq!(number(10.503_61), "10.5");
        assert_eq!(number(0.0), "0");
        assert_eq!(number(-0.000_01), "\u{2212}1e\u{2212}5");
        assert_eq!(number(123.0), "123");
        assert_eq!(n(-0.001), "0.00");
        assert_eq!(truncate("abcdef", 4), "abc…");
    }

    #[test]
    fn full_circles_are_split_into_quarter_arcs() {
        use handsynth_workspace::Circle;
        let frame = Frame::square(-2.0, -2.0, 4.0);
        let arc = Arc {
            circle: Circle::new(Point::new(0.0, 0.0), 1.0),
            index: 0,
            start: 0.0,
            sweep: TAU,
        };
        let d = region_path(&[arc], &frame).expect("a path");
        assert_eq!(d.matches('A').count(), 4, "{d}");
        assert!(d.starts_with('M') && d.ends_with('Z'));
    }

    /// The witness point shows the region's fill; a point outside every circle shows the white
    /// background.
    #[test]
    fn the_region_is_filled_where_the_witness_is() {
        use handsynth_workspace::{SymmetricHand, constant_orientation};
        let hand = SymmetricHand {
            base_side: 1.0,
            l1: 1.25,
            l2: 0.75,
            grasp_radius: 0.6774,
        }
        .hand()
        .expect("valid hand");
        let ws = constant_orientation(&hand, 0.0).expect("valid φ");
        assert_eq!(ws.outcome, Outcome::Region);
        let witness = ws.witness.as_ref().expect("a witness").point;
        let svg = workspace_svg(&hand, &ws, "pixels");
        let pixmap = crate::raster::render_pixmap(&svg).expect("renders");
        assert_eq!((pixmap.width(), pixmap.height()), (800, 640));
        let rgb = |(x, y): (f64, f64)| {
            let c = pixmap
                .pixel(x.round() as u32, y.round() as u32)
                .expect("on the picture");
            [c.red(), c.green(), c.blue(), c.alpha()]
        };

        // The fill over white, channel by channel.
        let fill = [1, 3, 5].map(|i| {
            let c = u8::from_str_radix(&REGION_FILL[i..i + 2], 16).expect("a hex colour");
            255.0 * (1.0 - REGION_OPACITY) + f64::from(c) * REGION_OPACITY
        });
        let at_p = rgb(frame_for(&hand, &ws)
            .px(witness)
            .expect("P is on the picture"));
        for (got, want) in at_p.iter().zip(fill) {
            assert!(
                (f64::from(*got) - want).abs() <= 12.0,
                "pixel at P {at_p:?}, expected about {fill:?}"
            );
        }
        assert_eq!(at_p[3], 255);

        // The top-left corner of the plot: outside every outer circle.
        let frame = frame_for(&hand, &ws);
        let corner = Point::new(
            frame.x0 + 0.01 * frame.span(),
            frame.y0 + 0.99 * frame.span(),
        );
        assert!(
            ws.annuli
                .iter()
                .all(|a| corner.distance(a.center) > a.outer)
        );
        let outside = rgb(frame.px(corner).expect("on the picture"));
        assert!(outside.iter().all(|&c| c >= 235), "background {outside:?}");
        assert_eq!(rgb((2.0, 2.0)), [255, 255, 255, 255]);
    }
}
