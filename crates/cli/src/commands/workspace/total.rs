//! `handsynth workspace --phi-range A..B`: the total-orientation workspace, the positions of P
//! from which the object can turn through every orientation of the range.

use handsynth_workspace::total::{SweptCircle, swept_circle_ref};
use handsynth_workspace::{Outcome, Point, TotalWorkspace, total_orientation};
use serde::Serialize;

use super::{PoseRow, draw, formatted, outcome_lines, point, pose_lines, poses};
use crate::args::{Format, WorkspaceArgs};
use crate::commands::hand::ChosenHand;
use crate::output::{Table, num};

#[derive(Serialize)]
struct ArcRow {
    finger: usize,
    side: &'static str,
    circle: SweptCircle,
    center: Point,
    radius: f64,
    start_deg: f64,
    end_deg: f64,
}

#[derive(Serialize)]
struct WitnessRow {
    point: Point,
    at_start: Vec<PoseRow>,
    at_end: Vec<PoseRow>,
}

#[derive(Serialize)]
struct SweptRow {
    finger: usize,
    base: Point,
    rho: f64,
    start_deg: f64,
    sweep_deg: f64,
    outer: f64,
    inner: f64,
}

#[derive(Serialize)]
struct Answer {
    outcome: Outcome,
    area: f64,
    empty: bool,
    perimeter: f64,
    bbox: Option<[f64; 4]>,
    phi_range_deg: [f64; 2],
    full_turn: bool,
    arcs: Vec<ArcRow>,
    witness: Option<WitnessRow>,
    ruled_out_by: Option<handsynth_workspace::RuledOut>,
    swept: Vec<SweptRow>,
    tolerance: handsynth_workspace::Tolerance,
}

fn answer(w: &TotalWorkspace, range_deg: [f64; 2]) -> Answer {
    let arcs = w
        .region
        .merged_arcs()
        .iter()
        .map(|a| {
            let (finger, circle) = swept_circle_ref(a.index);
            ArcRow {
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
    Answer {
        outcome: w.outcome,
        area: w.region.area,
        empty: w.outcome == Outcome::Empty,
        perimeter: w.region.perimeter,
        bbox: w.region.bbox,
        phi_range_deg: range_deg,
        full_turn: w.full_turn,
        arcs,
        witness: w.witness.as_ref().map(|[start, end]| WitnessRow {
            point: start.point,
            at_start: poses(start),
            at_end: poses(end),
        }),
        ruled_out_by: w.ruled_out_by.clone(),
        swept,
        tolerance: w.tolerance,
    }
}

fn text(chosen: &ChosenHand, a: &Answer) -> String {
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
    if !a.arcs.is_empty() {
        out.push_str(&format!(
            "\nBoundary: {} arcs, region on the left. Circles of radius R, r (outer and inner\n\
             reach) about c_A, c_B (the annulus centres at φ = {lo}° and {hi}°), and R − ρ,\n\
             ρ + r, ρ − r about the base E (ρ = |p|, the contact's distance from P)\n",
            a.arcs.len()
        ));
        out.push_str(&arc_table(a).to_text());
    }
    out
}

fn arc_table(a: &Answer) -> Table {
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

pub(super) fn run(
    args: &WorkspaceArgs,
    chosen: &ChosenHand,
    a_deg: f64,
    b_deg: f64,
    format: Format,
) -> anyhow::Result<String> {
    let w = total_orientation(&chosen.hand, a_deg.to_radians(), b_deg.to_radians())
        .map_err(|e| crate::BadInput(e.to_string()))?;
    let a = answer(&w, [a_deg, b_deg]);
    draw(args, || {
        let title = format!(
            "Workspace of P for every φ in [{}°, {}°] — {}",
            num(a_deg, 3),
            num(b_deg, 3),
            chosen.label
        );
        handsynth_render::total_workspace_svg(&chosen.hand, &w, &title)
    })?;
    formatted(format, &a, &text(chosen, &a), &arc_table(&a))
}
