//! `workspace --phi-range A..B`: the total-orientation workspace, the positions of P
//! from which the object can turn through every orientation of the range.

use handsynth_workspace::total::{SweptCircle, swept_circle_ref};
use handsynth_workspace::{
    Outcome, Point, TotalWorkspace, degree_range_to_radians, total_orientation,
};
use serde::Serialize;

use super::{PoseRow, formatted, outcome_lines, point, pose_lines, poses};
use crate::Format;
use crate::error::{Error, Result};
use crate::hand::ChosenHand;
use crate::table::{Table, num};

/// One arc of the boundary, on one of a finger's seven circles.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct TotalArcRow {
    /// The finger.
    pub finger: usize,
    /// `outer` or `inner`: the side of the region the circle bounds.
    pub side: &'static str,
    /// Which of the seven circles.
    pub circle: SweptCircle,
    /// Its centre.
    pub center: Point,
    /// Its radius.
    pub radius: f64,
    /// Where the arc starts, degrees.
    pub start_deg: f64,
    /// Where it ends, degrees.
    pub end_deg: f64,
}

/// A point held at every orientation of the range, with the poses at both ends.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct TotalWitnessRow {
    /// The position of P.
    pub point: Point,
    /// The fingers at the range's start.
    pub at_start: Vec<PoseRow>,
    /// The fingers at its end.
    pub at_end: Vec<PoseRow>,
}

/// One finger's annulus swept over the range.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct SweptRow {
    /// The finger.
    pub finger: usize,
    /// Its base, the centre of the arc its annulus centre runs on.
    pub base: Point,
    /// The radius of that arc (the contact's distance from P).
    pub rho: f64,
    /// Where the arc starts, degrees.
    pub start_deg: f64,
    /// How far it sweeps, degrees.
    pub sweep_deg: f64,
    /// The annulus's outer radius.
    pub outer: f64,
    /// Its inner radius.
    pub inner: f64,
}

/// The total-orientation workspace: the positions of P from which the object can turn through
/// every orientation of a range.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct TotalWorkspaceAnswer {
    /// Empty, a point or a region.
    pub outcome: Outcome,
    /// Its area.
    pub area: f64,
    /// Whether it is empty.
    pub empty: bool,
    /// Its perimeter.
    pub perimeter: f64,
    /// Its bounding box, `[x_min, y_min, x_max, y_max]`.
    pub bbox: Option<[f64; 4]>,
    /// The range, degrees.
    pub phi_range_deg: [f64; 2],
    /// Whether the range is a full turn.
    pub full_turn: bool,
    /// Its boundary.
    pub arcs: Vec<TotalArcRow>,
    /// A point of it, with the fingers' poses at both ends of the range.
    pub witness: Option<TotalWitnessRow>,
    /// When empty: the fewest fingers that rule it out.
    pub ruled_out_by: Option<handsynth_workspace::RuledOut>,
    /// Every finger's annulus swept over the range.
    pub swept: Vec<SweptRow>,
    /// The tolerance the engine decided with.
    pub tolerance: handsynth_workspace::Tolerance,
    #[serde(skip)]
    chosen: ChosenHand,
    #[serde(skip)]
    workspace: TotalWorkspace,
}

fn answer(chosen: ChosenHand, w: TotalWorkspace, range_deg: [f64; 2]) -> TotalWorkspaceAnswer {
    let arcs = w
        .region
        .merged_arcs()
        .iter()
        .map(|a| {
            let (finger, circle) = swept_circle_ref(a.index);
            TotalArcRow {
                finger,
                side: if circle.is_outer() { "outer" } else { "inner" },
                circle,
                center: a.circle.center,
                radius: a.circle.radius,
                start_deg: a.start.to_degrees(),
                end_deg: a.end().to_degrees(),
            }
        })
        .collect();
    let swept = w
        .swept
        .iter()
        .enumerate()
        .map(|(i, s)| SweptRow {
            finger: i + 1,
            base: s.base,
            rho: s.rho,
            start_deg: s.start.to_degrees(),
            sweep_deg: s.sweep.to_degrees(),
            outer: s.outer,
            inner: s.inner,
        })
        .collect();
    TotalWorkspaceAnswer {
        outcome: w.outcome,
        area: w.region.area,
        empty: w.outcome == Outcome::Empty,
        perimeter: w.region.perimeter,
        bbox: w.region.bbox,
        phi_range_deg: range_deg,
        full_turn: w.full_turn,
        arcs,
        witness: w.witness.as_ref().map(|[start, end]| TotalWitnessRow {
            point: start.point,
            at_start: poses(start),
            at_end: poses(end),
        }),
        ruled_out_by: w.ruled_out_by.clone(),
        swept,
        tolerance: w.tolerance,
        chosen,
        workspace: w,
    }
}

fn text(chosen: &ChosenHand, a: &TotalWorkspaceAnswer) -> (String, String) {
    let [lo, hi] = a.phi_range_deg.map(|d| num(d, 6));
    let mut out = format!(
        "Total-orientation workspace of P for φ in [{lo}°, {hi}°]{}\n{}\n\n",
        if a.full_turn { " (a full turn)" } else { "" },
        chosen.label
    );
    out.push_str(&outcome_lines(
        a.outcome,
        [a.area, a.perimeter],
        a.bbox,
        [
            "empty — from no position of P can the object turn through the range",
            "a single point or curve (zero area) — the swept annuli only touch",
        ],
    ));
    if let Some(why) = &a.ruled_out_by {
        out.push_str(&format!("Why: {}\n", why.reason));
    }
    if let Some(wit) = &a.witness {
        out.push_str(&format!(
            "Witness: P = {}, held at every φ of the range.\nJoint angles at φ = {lo}°, both elbow modes:\n",
            point(wit.point)
        ));
        out.push_str(&pose_lines(&wit.at_start));
        out.push_str(&format!("and at φ = {hi}°:\n"));
        out.push_str(&pose_lines(&wit.at_end));
    }
    let mut boundary = String::new();
    if !a.arcs.is_empty() {
        boundary.push_str(&format!(
            "\nBoundary: {} arcs, region on the left. Circles of radius R, r (outer and inner\n\
             reach) about c_A, c_B (the annulus centres at φ = {lo}° and {hi}°), and R − ρ,\n\
             ρ + r, ρ − r about the base E (ρ = |p|, the contact's distance from P)\n",
            a.arcs.len()
        ));
    }
    (out, boundary)
}

/// The boundary as CSV: one arc a row, one value a cell, numbers at full precision; the circle
/// by its JSON name (`outer_at_start`, …).
fn arc_csv(a: &TotalWorkspaceAnswer) -> Table {
    let mut t = Table::new(&[
        "finger", "circle", "cx", "cy", "radius", "from_deg", "to_deg",
    ]);
    for r in &a.arcs {
        let circle = serde_json::to_value(r.circle)
            .ok()
            .and_then(|v| v.as_str().map(str::to_owned))
            .unwrap_or_else(|| r.circle.describe().to_owned());
        t.push(vec![
            r.finger.to_string(),
            circle,
            r.center.x.to_string(),
            r.center.y.to_string(),
            r.radius.to_string(),
            r.start_deg.to_string(),
            r.end_deg.to_string(),
        ]);
    }
    t
}

fn arc_table(a: &TotalWorkspaceAnswer) -> Table {
    let mut t = Table::new(&["finger", "circle", "centre", "radius", "from", "to"]);
    for r in &a.arcs {
        t.push(vec![
            r.finger.to_string(),
            r.circle.describe().to_owned(),
            point(r.center),
            num(r.radius, 6),
            format!("{}°", num(r.start_deg, 4)),
            format!("{}°", num(r.end_deg, 4)),
        ]);
    }
    t
}

/// The total-orientation workspace of `chosen` over `[a_deg, b_deg]`.
pub(super) fn total(chosen: ChosenHand, a_deg: f64, b_deg: f64) -> Result<TotalWorkspaceAnswer> {
    let (a, b) = degree_range_to_radians(a_deg, b_deg);
    let w = total_orientation(&chosen.hand, a, b).map_err(|e| Error::BadInput(e.to_string()))?;
    Ok(answer(chosen, w, [a_deg, b_deg]))
}

impl TotalWorkspaceAnswer {
    /// The hand at the range's start, its swept annuli and the exact region, as SVG.
    pub fn svg(&self) -> String {
        let [a_deg, b_deg] = self.phi_range_deg;
        let title = format!(
            "Workspace of P for every φ in [{}°, {}°] — {}",
            num(a_deg, 3),
            num(b_deg, 3),
            self.chosen.label
        );
        handsynth_render::total_workspace_svg(&self.chosen.hand, &self.workspace, &title)
    }

    /// The answer in `format`.
    pub fn render(&self, format: Format) -> Result<String> {
        formatted(
            format,
            self,
            text(&self.chosen, self),
            &arc_table(self),
            &arc_csv(self),
        )
    }
}
