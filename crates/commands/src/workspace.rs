//! `workspace`: the exact constant-orientation workspace of a planar hand, or with a range of
//! orientations the total-orientation workspace ([`total`]).

use handsynth_workspace::CircleKind;
use handsynth_workspace::criteria::{exact_nonempty, report_eq20_holds};
use handsynth_workspace::limits::limit_circle_ref;
use handsynth_workspace::workspace::circle_ref;
use handsynth_workspace::{
    Outcome, Point, Witness, Workspace, constant_orientation, degrees_to_radians,
};
use serde::Serialize;

use crate::Format;
use crate::error::{Error, Result};
use crate::hand::{ChosenHand, HAND_OPTIONS, HandFile, HandOptions, REAL_FINGER_OPTIONS, choose};
use crate::options::{CommandSpec, OptionSpec, Query, ValueKind};
use crate::table::{Table, json, markdown_text, num, tex_comment};
use crate::values::{parse_angle, parse_angle_range};

mod total;

pub use total::TotalWorkspaceAnswer;

const WORKSPACE_OWN: [OptionSpec; 2] = [
    OptionSpec::new(
        "phi",
        ValueKind::Angle,
        "Orientation φ of the object, degrees.",
    )
    .with_default("0")
    .with_example("20"),
    OptionSpec::new(
        "phi-range",
        ValueKind::AngleRange,
        "Instead of one orientation: the total-orientation workspace, the points from which the object can turn through every orientation in [A, B] degrees (A ≤ B; B − A ≥ 360 is a full turn).",
    ),
];

/// `workspace`: its options.
pub const WORKSPACE: CommandSpec = CommandSpec {
    name: "workspace",
    about: "The exact workspace of the object's reference point P at one orientation.",
    groups: &[&HAND_OPTIONS, &REAL_FINGER_OPTIONS, &WORKSPACE_OWN],
    takes_hand: true,
    draws: true,
    tabulates: false,
};

/// A planar hand and the orientation (or range of orientations) of its object.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct WorkspaceRequest {
    /// The hand.
    pub hand: HandOptions,
    /// Orientation φ of the object, degrees.
    pub phi: f64,
    /// Instead of one orientation, every orientation of `[A, B]`, degrees.
    pub phi_range: Option<(f64, f64)>,
}

impl WorkspaceRequest {
    /// The request a query describes, with an uploaded hand if any.
    pub fn from_query(query: &Query, file: Option<HandFile>) -> Result<WorkspaceRequest> {
        query.conflict("phi", "phi-range")?;
        Ok(WorkspaceRequest {
            hand: HandOptions::from_query(query, file)?,
            phi: query.value_or("phi", parse_angle)?,
            phi_range: query.value("phi-range", parse_angle_range)?,
        })
    }
}

/// The workspace at one orientation, or over a range of them. Its JSON is the inner answer's.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
#[serde(untagged)]
pub enum WorkspaceAnswer {
    /// At one orientation.
    Constant(ConstantWorkspaceAnswer),
    /// Over every orientation of a range.
    Total(TotalWorkspaceAnswer),
}

/// The workspace the request asks for.
pub fn workspace(args: &WorkspaceRequest) -> Result<WorkspaceAnswer> {
    let chosen = choose(&args.hand)?;
    if let Some((a, b)) = args.phi_range {
        return total::total(chosen, a, b).map(WorkspaceAnswer::Total);
    }
    let w = constant_orientation(&chosen.hand, degrees_to_radians(args.phi))
        .map_err(|e| Error::BadInput(e.to_string()))?;
    Ok(WorkspaceAnswer::Constant(answer(chosen, w, args.phi)))
}

impl WorkspaceAnswer {
    /// The answer in `format`.
    pub fn render(&self, format: Format) -> Result<String> {
        match self {
            WorkspaceAnswer::Constant(a) => a.render(format),
            WorkspaceAnswer::Total(a) => a.render(format),
        }
    }

    /// The hand and its workspace, as an SVG document.
    pub fn svg(&self) -> String {
        match self {
            WorkspaceAnswer::Constant(a) => a.svg(),
            WorkspaceAnswer::Total(a) => a.svg(),
        }
    }
}

/// One arc of the boundary.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct ArcRow {
    /// The finger whose annulus it bounds.
    pub finger: usize,
    /// Its outer or inner circle (with limits: `outer` where the region lies inside the
    /// circle, `inner` where outside).
    pub side: handsynth_workspace::CircleKind,
    /// With limits: which of the finger's candidate circles (`stretched`, `folded`,
    /// `elbow_at_start`, …, `contact_at_end`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub limit: Option<handsynth_workspace::limits::LimitCircle>,
    /// The circle's centre.
    pub center: Point,
    /// Its radius.
    pub radius: f64,
    /// Where the arc starts, degrees.
    pub start_deg: f64,
    /// Where it ends, degrees.
    pub end_deg: f64,
}

/// One finger of a witness pose.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct PoseRow {
    /// The finger.
    pub finger: usize,
    /// Its tip, at the contact.
    pub tip: Point,
    /// Its joint angles in elbow mode a, degrees.
    pub elbow_a_deg: Vec<f64>,
    /// Its joint angles in elbow mode b, degrees.
    pub elbow_b_deg: Vec<f64>,
    /// For a finger with limits: whether mode a and mode b keep every angle within its limit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub within_limits: Option<[bool; 2]>,
}

/// A point of the workspace, with every finger's pose.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct WitnessRow {
    /// The position of P.
    pub point: Point,
    /// The fingers reaching it.
    pub fingers: Vec<PoseRow>,
    /// For a hand with limits or an object: the elbow modes of the pose shown, its
    /// collisions, and the search for a free pose (checked at this pose, not over the region).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub interference: Option<handsynth_workspace::interference::Interference>,
}

/// One finger's annulus.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct AnnulusRow {
    /// The finger.
    pub finger: usize,
    /// The annulus centre.
    pub center: Point,
    /// Its outer radius.
    pub outer: f64,
    /// Its inner radius.
    pub inner: f64,
}

/// The report's test beside the exact answer, for the symmetric hand.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct ReportCriterion {
    /// Circumradius of C1C2C3 (Eq. 20).
    pub circumradius: f64,
    /// Eq. 20 (= Eq. 19a with ≥, and 19b): the circumcentre lies in all annuli.
    pub eq20_holds: bool,
    /// The exact answer (closed form, the same as `outcome != "empty"`).
    pub exact_nonempty: bool,
}

/// The exact workspace at one orientation.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct ConstantWorkspaceAnswer {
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
    /// The orientation, degrees.
    pub phi_deg: f64,
    /// Its boundary.
    pub arcs: Vec<ArcRow>,
    /// A point of it, with the fingers' poses.
    pub witness: Option<WitnessRow>,
    /// When empty: the fewest fingers that rule it out.
    pub ruled_out_by: Option<handsynth_workspace::RuledOut>,
    /// Every finger's annulus.
    pub annuli: Vec<AnnulusRow>,
    /// The report's test, for its symmetric hand.
    pub report_criterion: Option<ReportCriterion>,
    /// The tolerance the engine decided with.
    pub tolerance: handsynth_workspace::Tolerance,
    #[serde(skip)]
    chosen: ChosenHand,
    #[serde(skip)]
    workspace: Workspace,
}

fn answer(chosen: ChosenHand, w: Workspace, phi_deg: f64) -> ConstantWorkspaceAnswer {
    let arcs = w
        .region
        .merged_arcs()
        .iter()
        .map(|a| {
            let (finger, side, limit) = if w.limited {
                let (finger, kind) = limit_circle_ref(a.index);
                let side = if a.sweep >= 0.0 {
                    CircleKind::Outer
                } else {
                    CircleKind::Inner
                };
                (finger, side, Some(kind))
            } else {
                let c = circle_ref(a.index);
                (c.finger, c.kind, None)
            };
            ArcRow {
                finger,
                side,
                limit,
                center: a.circle.center,
                radius: a.circle.radius,
                start_deg: a.start.to_degrees(),
                end_deg: a.end().to_degrees(),
            }
        })
        .collect();
    let witness = w.witness.as_ref().map(|wit| WitnessRow {
        point: wit.point,
        fingers: poses(wit),
        interference: wit.interference.clone(),
    });
    let annuli = w
        .annuli
        .iter()
        .enumerate()
        .map(|(i, a)| AnnulusRow {
            finger: i + 1,
            center: a.center,
            outer: a.outer,
            inner: a.inner,
        })
        .collect();
    ConstantWorkspaceAnswer {
        outcome: w.outcome,
        area: w.region.area,
        empty: w.outcome == Outcome::Empty,
        perimeter: w.region.perimeter,
        bbox: w.region.bbox,
        phi_deg,
        arcs,
        witness,
        ruled_out_by: w.ruled_out_by.clone(),
        annuli,
        report_criterion: chosen.symmetric.map(|s| ReportCriterion {
            circumradius: s.centre_circumradius(w.phi),
            eq20_holds: report_eq20_holds(&s, w.phi),
            exact_nonempty: exact_nonempty(&s, w.phi),
        }),
        tolerance: w.tolerance,
        chosen,
        workspace: w,
    }
}

/// Each finger's tip and joint angles (degrees) in both elbow modes.
pub(crate) fn poses(witness: &Witness) -> Vec<PoseRow> {
    let degrees = |c: &handsynth_workspace::Configuration| {
        c.joint_angles.iter().map(|q| q.to_degrees()).collect()
    };
    witness
        .fingers
        .iter()
        .map(|p| PoseRow {
            finger: p.finger,
            tip: p.tip,
            elbow_a_deg: degrees(&p.configurations[0]),
            elbow_b_deg: degrees(&p.configurations[1]),
            within_limits: p.within_limits,
        })
        .collect()
}

/// The witness's finger poses as text, two lines a finger.
pub(crate) fn pose_lines(fingers: &[PoseRow]) -> String {
    fingers
        .iter()
        .map(|f| {
            let mark = |k: usize| match f.within_limits {
                Some(within) if within[k] => " (within limits)",
                Some(_) => " (outside limits)",
                None => "",
            };
            format!(
                "  finger {}: tip at {}\n    elbow a: {}{}    elbow b: {}{}\n",
                f.finger,
                point(f.tip),
                degrees(&f.elbow_a_deg),
                mark(0),
                degrees(&f.elbow_b_deg),
                mark(1)
            )
        })
        .collect()
}

/// The interference at the witness: the pose shown, its collisions, the search.
pub(crate) fn interference_lines(i: &handsynth_workspace::interference::Interference) -> String {
    use handsynth_workspace::interference::Obstacle;
    let modes: Vec<&str> = i
        .modes
        .iter()
        .map(|&m| if m == 0 { "a" } else { "b" })
        .collect();
    let mut out = format!(
        "Interference, checked at this pose only (not over the region), elbows {}: ",
        modes.join(", ")
    );
    if i.collisions.is_empty() {
        out.push_str(
            "none
",
        );
    } else {
        out.push_str(&format!(
            "{} collision(s)
",
            i.collisions.len()
        ));
        for c in &i.collisions {
            let how = match c.with {
                Obstacle::Object => "inside it",
                Obstacle::Link(_) => "deep (the shortest piece the crossing cuts)",
            };
            out.push_str(&format!(
                "  {} × {}: {} {how}
",
                c.link,
                c.with,
                num(c.depth, 6)
            ));
        }
    }
    if let Some(s) = &i.search {
        let looked = format!(
            "{} point(s) of the region on a grid of spacing {}, deepest first, up to {} elbow-mode combinations each",
            s.points,
            num(s.spacing, 6),
            s.modes_per_point
        );
        if s.found {
            out.push_str(&format!(
                "The deepest point {} collides; this is the deepest free pose of {looked}.
",
                point(s.from)
            ));
        } else {
            out.push_str(&format!(
                "No collision-free pose found: searched {looked}; the deepest pose is shown.
"
            ));
        }
    }
    out
}

pub(crate) fn point(p: Point) -> String {
    format!("({}, {})", num(p.x, 6), num(p.y, 6))
}

fn degrees(angles: &[f64]) -> String {
    angles
        .iter()
        .map(|a| format!("{}°", num(*a, 3)))
        .collect::<Vec<_>>()
        .join(", ")
}

impl ConstantWorkspaceAnswer {
    /// The hand, its annuli and the exact region, as an SVG document.
    pub fn svg(&self) -> String {
        let title = format!(
            "Workspace of P at φ = {}° — {}",
            num(self.phi_deg, 3),
            self.chosen.label
        );
        handsynth_render::workspace_svg(&self.chosen.hand, &self.workspace, &title)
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

fn text(chosen: &ChosenHand, a: &ConstantWorkspaceAnswer) -> (String, String) {
    let mut out = format!(
        "Workspace of P at φ = {}°\n{}\n\n",
        num(a.phi_deg, 6),
        chosen.label
    );
    out.push_str(&outcome_lines(
        a.outcome,
        [a.area, a.perimeter],
        a.bbox,
        [
            "empty — no position of P works",
            "a single point — the annuli only touch (zero area)",
        ],
    ));
    if let Some(why) = &a.ruled_out_by {
        out.push_str(&format!("Why: {}\n", why.reason));
    }
    if let Some(wit) = &a.witness {
        out.push_str(&format!(
            "Witness: P = {}; joint angles, both elbow modes:\n",
            point(wit.point)
        ));
        out.push_str(&pose_lines(&wit.fingers));
        if let Some(i) = &wit.interference {
            out.push_str(&interference_lines(i));
        }
    }
    if let Some(c) = &a.report_criterion {
        let verdict = |b: bool| if b { "non-empty" } else { "empty" };
        let mut line = format!(
            "The report's test (Eq. 19-20: the circumcentre of C1C2C3 lies in all annuli;\n\
             Eq. 19a's printed ≤ read as ≥): circumradius {} → {}; exact: {}\n",
            num(c.circumradius, 6),
            verdict(c.eq20_holds),
            verdict(c.exact_nonempty),
        );
        if c.eq20_holds != c.exact_nonempty {
            line.push_str(
                "The report's test is sufficient, not necessary: it misses this design.\n",
            );
        }
        out.push_str(&line);
    }
    let mut boundary = String::new();
    if a.outcome == Outcome::Curve {
        boundary.push_str(&format!(
            "\nCurve: {} arcs, counter-clockwise\n",
            a.arcs.len()
        ));
    } else if !a.arcs.is_empty() {
        boundary.push_str(&format!(
            "\nBoundary: {} arcs, region on the left (outer circles counter-clockwise,\ninner clockwise)\n",
            a.arcs.len()
        ));
    }
    (out, boundary)
}

/// The `Outcome:` line (with `said`, what empty and point mean here) and, for a region, its
/// bounding box.
pub(crate) fn outcome_lines(
    outcome: Outcome,
    [area, perimeter]: [f64; 2],
    bbox: Option<[f64; 4]>,
    said: [&str; 2],
) -> String {
    let what = match outcome {
        Outcome::Empty => said[0].to_owned(),
        Outcome::Point => said[1].to_owned(),
        Outcome::Curve => format!(
            "a curve of length {} and no area: the annuli meet along arcs of a circle",
            num(perimeter, 9)
        ),
        Outcome::Region => format!(
            "a region of area {}, perimeter {}",
            num(area, 9),
            num(perimeter, 9)
        ),
    };
    let mut out = format!("Outcome: {what}\n");
    if let (Some(b), Outcome::Region | Outcome::Curve) = (bbox, outcome) {
        out.push_str(&format!(
            "Bounding box: x {} .. {}, y {} .. {}\n",
            num(b[0], 6),
            num(b[2], 6),
            num(b[1], 6),
            num(b[3], 6)
        ));
    }
    out
}

/// `outer` or `inner`.
fn side_name(kind: handsynth_workspace::CircleKind) -> &'static str {
    match kind {
        handsynth_workspace::CircleKind::Outer => "outer",
        handsynth_workspace::CircleKind::Inner => "inner",
    }
}

fn arc_table(a: &ConstantWorkspaceAnswer) -> Table {
    let mut t = Table::new(&["finger", "circle", "centre", "radius", "from", "to"]);
    for r in &a.arcs {
        t.push(vec![
            r.finger.to_string(),
            r.limit
                .map_or(side_name(r.side), |l| l.describe())
                .to_owned(),
            point(r.center),
            num(r.radius, 6),
            format!("{}°", num(r.start_deg, 4)),
            format!("{}°", num(r.end_deg, 4)),
        ]);
    }
    t
}

/// The boundary as CSV: one arc a row, one value a cell, numbers at full precision.
fn arc_csv(a: &ConstantWorkspaceAnswer) -> Table {
    let mut t = Table::new(&[
        "finger", "circle", "cx", "cy", "radius", "from_deg", "to_deg",
    ]);
    for r in &a.arcs {
        t.push(vec![
            r.finger.to_string(),
            r.limit.map_or(side_name(r.side), |l| l.name()).to_owned(),
            r.center.x.to_string(),
            r.center.y.to_string(),
            r.radius.to_string(),
            r.start_deg.to_string(),
            r.end_deg.to_string(),
        ]);
    }
    t
}

/// The answer in `format`: JSON of `answer`; the arcs as CSV; or the summary, the boundary's
/// heading and the arc table as text, Markdown or LaTeX.
pub(crate) fn formatted(
    format: Format,
    answer: &impl Serialize,
    (summary, boundary): (String, String),
    arcs: &Table,
    csv: &Table,
) -> Result<String> {
    Ok(match format {
        Format::Json => json(answer)?,
        Format::Csv => csv.to_csv()?,
        Format::Md => format!(
            "{}\n{}\n{}",
            markdown_text(&summary),
            markdown_text(&boundary),
            arcs.to_markdown()
        ),
        Format::Tex => format!("{}{}", tex_comment(&(summary + &boundary)), arcs.to_tex()),
        Format::Text if boundary.is_empty() => summary,
        Format::Text => format!("{summary}{boundary}{}", arcs.to_text()),
    })
}
