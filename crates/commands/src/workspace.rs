//! `workspace`: the exact constant-orientation workspace of a planar hand, or with a range of
//! orientations the total-orientation workspace ([`total`]).

use handsynth_actuation::{
    Actuated, Conditioning, GRID, Loci, MAP, MOBILITY, ModeLoci, Scheme, SingularityFree, VERTEX,
    singularity_free, trace_loci,
};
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
use crate::values::{parse_angle, parse_angle_range, parse_choice, parse_positive_length};

mod total;

pub use total::TotalWorkspaceAnswer;

/// What `--actuated` names: the same joints driven on every finger.
pub const ACTUATIONS: [&str; 3] = ["base", "elbow", "all"];

const WORKSPACE_OWN: [OptionSpec; 4] = [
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
    OptionSpec::new(
        "actuated",
        ValueKind::Choice(&ACTUATIONS),
        "Drive these joints of every finger — base (θ1), elbow (θ2) or all — and trace the Type II singularity loci at φ, per working mode (a hand file may say it per finger instead, with actuated = [\"base\"] keys).",
    ),
    OptionSpec::new(
        "characteristic-length",
        ValueKind::Length,
        "With an actuation: the length L that makes the object's rotation commensurate with its translation in the Jacobian's conditioning (default: the hand's size, its fingers' mean length).",
    )
    .with_check(|t| parse_positive_length(t).map(drop)),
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
    /// The joints driven on every finger, one of [`ACTUATIONS`]: then the singularity loci.
    pub actuated: Option<String>,
    /// The conditioning's characteristic length (default: the fingers' mean length).
    pub characteristic_length: Option<f64>,
}

impl WorkspaceRequest {
    /// The request a query describes, with an uploaded hand if any.
    pub fn from_query(query: &Query, file: Option<HandFile>) -> Result<WorkspaceRequest> {
        query.conflict("phi", "phi-range")?;
        Ok(WorkspaceRequest {
            hand: HandOptions::from_query(query, file)?,
            phi: query.value_or("phi", parse_angle)?,
            phi_range: query.value("phi-range", parse_angle_range)?,
            actuated: query.value("actuated", |t| parse_choice(t, &ACTUATIONS))?,
            characteristic_length: query.value("characteristic-length", parse_positive_length)?,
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
    let scheme = scheme(&chosen, args.actuated.as_deref())?;
    if let Some((a, b)) = args.phi_range {
        if scheme.is_some() {
            return Err(Error::BadInput(
                "--actuated traces the singularity loci at one orientation: give --phi, not --phi-range"
                    .to_owned(),
            ));
        }
        return total::total(chosen, a, b).map(WorkspaceAnswer::Total);
    }
    if args.characteristic_length.is_some() && scheme.is_none() {
        return Err(Error::BadInput(
            "--characteristic-length scales the conditioning of an actuation: give --actuated (or a hand file's actuated keys)"
                .to_owned(),
        ));
    }
    let phi = degrees_to_radians(args.phi);
    let w = constant_orientation(&chosen.hand, phi).map_err(|e| Error::BadInput(e.to_string()))?;
    let bad = |e: handsynth_actuation::ActuationError| Error::BadInput(e.to_string());
    let actuation = scheme
        .as_ref()
        .map(|s| trace_loci(&chosen.hand, phi, s, w.region.bbox, GRID, None).map_err(bad))
        .transpose()?;
    // The conditioning of the mode of the pose shown, for three actuators and a region.
    let length = args
        .characteristic_length
        .unwrap_or_else(|| chosen.hand.mean_finger_length());
    let mode = w.shown_mode();
    let conditioning = match (&scheme, w.region.bbox, w.outcome) {
        (Some(s), Some(bbox), Outcome::Region) if s.actuators() == MOBILITY => Some(
            handsynth_actuation::conditioning(&chosen.hand, phi, s, bbox, MAP, &mode, length)
                .map_err(bad)?,
        ),
        _ => None,
    };
    // The singularity-free part about the pose, for the same mode.
    let free = match (&scheme, &actuation, &w.witness) {
        (Some(s), Some(loci), Some(wit)) if conditioning.is_some() => loci
            .modes
            .iter()
            .find(|m| m.mode == mode)
            .map(|m| singularity_free(&chosen.hand, phi, s, m, loci.resolution, wit.point)),
        _ => None,
    };
    let mut a = answer(chosen, w, args.phi);
    if let Some(free) = free {
        a.free_outline = free.as_ref().map(|f| f.outline.clone()).unwrap_or_default();
        a.singularity_free = Some(Box::new(FreeRow::of(&mode, free)));
    }
    a.actuation = actuation.as_ref().map(ActuationRow::of);
    a.singularities = actuation.map(|l| l.modes);
    a.conditioning = conditioning;
    Ok(WorkspaceAnswer::Constant(a))
}

/// The actuation `--actuated` names for every finger, or the hand file's; both is an error.
fn scheme(chosen: &ChosenHand, flag: Option<&str>) -> Result<Option<Scheme>> {
    let fingers = chosen.hand.fingers.len();
    let from_file = Scheme::of_hand(&chosen.hand);
    match (flag, from_file) {
        (Some(_), Some(_)) => Err(Error::BadInput(
            "the hand file gives its fingers' actuated joints: give --actuated or the file's keys, not both"
                .to_owned(),
        )),
        (Some(name), None) => {
            let driven = match name {
                "base" => Actuated::Base,
                "elbow" => Actuated::Elbow,
                _ => Actuated::Both,
            };
            Ok(Some(Scheme::uniform(driven, fingers)))
        }
        (None, file) => Ok(file),
    }
}

/// The singularity-free workspace, as the answer gives it.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct FreeRow {
    /// The working mode (the pose's): `θ2`'s sign finger by finger.
    pub mode: Vec<i8>,
    /// The area of the part of the mode's workspace reached from the pose without crossing a
    /// locus (Green's theorem over the region's arcs and the traced curves); `null` with `why`.
    pub area: Option<f64>,
    /// What the tracing allows `area` to be off by: the curves' chords, the cells it left
    /// uncertain, the stretches of edge it could not bound (ARCHITECTURE.md, "Actuation and
    /// singularities").
    pub error_bound: Option<f64>,
    /// The area of the mode's whole workspace at the orientation.
    pub mode_area: Option<f64>,
    /// Why there is no area: the pose singular, the mode singular everywhere, the curves not
    /// closed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub why: Option<String>,
}

impl FreeRow {
    fn of(
        mode: &[i8],
        free: std::result::Result<SingularityFree, handsynth_actuation::FreeError>,
    ) -> FreeRow {
        match free {
            Ok(f) => FreeRow {
                mode: f.mode,
                area: Some(f.area),
                error_bound: Some(f.error_bound),
                mode_area: Some(f.mode_area),
                why: None,
            },
            Err(e) => FreeRow {
                mode: mode.to_vec(),
                area: None,
                error_bound: None,
                mode_area: None,
                why: Some(e.to_string()),
            },
        }
    }
}

/// The actuation, as the answer gives it.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct ActuationRow {
    /// The joints driven, finger by finger.
    pub fingers: Vec<Actuated>,
    /// How many actuators in all.
    pub actuators: usize,
    /// The hand's mobility, 3.
    pub mobility: usize,
    /// More actuators than the mobility: singular only where every three transmitted forces
    /// are dependent (generically no curves, none traced).
    pub redundant: bool,
    /// The side of the grid cells the loci were traced on: every zero of the determinant lies
    /// in a traced cell certified to hold only the curve drawn, in one counted `unresolved` or
    /// `edge`, or in one across the edge a curve is drawn through (`edge_traced`).
    pub resolution: f64,
    /// How close to the true curve each vertex lies, as a fraction of the hand's size.
    pub vertex_tolerance: f64,
}

impl ActuationRow {
    fn of(loci: &Loci) -> ActuationRow {
        ActuationRow {
            fingers: loci.scheme.fingers.clone(),
            actuators: loci.scheme.actuators(),
            mobility: MOBILITY,
            redundant: loci.redundant,
            resolution: loci.resolution,
            vertex_tolerance: VERTEX,
        }
    }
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
    /// With an actuation: which joints are driven.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub actuation: Option<ActuationRow>,
    /// With an actuation of three actuators: the Type II singularity loci, one entry a working
    /// mode (`θ2`'s sign finger by finger, `1` positive), each with its curves (polylines).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub singularities: Option<Vec<ModeLoci>>,
    /// With three actuators: the Jacobian's inverse condition number over the workspace, for
    /// the mode of the pose shown, and its average (the global conditioning index).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub conditioning: Option<Conditioning>,
    /// With three actuators: the part of the pose's mode's workspace the object reaches from
    /// the pose without crossing a locus, and its area.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub singularity_free: Option<Box<FreeRow>>,
    #[serde(skip)]
    chosen: ChosenHand,
    #[serde(skip)]
    free_outline: Vec<Vec<Point>>,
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
        actuation: None,
        singularities: None,
        conditioning: None,
        singularity_free: None,
        free_outline: Vec::new(),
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
        match self.drawn_loci() {
            Some(loci) => handsynth_render::workspace_svg_with_loci(
                &self.chosen.hand,
                &self.workspace,
                &title,
                &loci,
            ),
            None => handsynth_render::workspace_svg(&self.chosen.hand, &self.workspace, &title),
        }
    }

    /// The loci of the working mode of the pose the picture draws ([`Workspace::shown_mode`]).
    fn drawn_loci(&self) -> Option<handsynth_render::SingularLoci> {
        let modes = self.singularities.as_ref()?;
        let mode = self.workspace.shown_mode();
        let found = modes.iter().find(|m| m.mode == mode)?;
        let signs: Vec<&str> = mode
            .iter()
            .map(|&s| if s > 0 { "+" } else { "−" })
            .collect();
        Some(handsynth_render::SingularLoci {
            mode: format!("({})", signs.join(",")),
            curves: found.curves.clone(),
            free: self.free_outline.clone(),
            map: self
                .conditioning
                .as_ref()
                .map(|c| handsynth_render::ConditioningMap {
                    origin: c.origin,
                    spacing: c.spacing,
                    grid: c.grid,
                    values: c.values.clone(),
                    top: c.range[1],
                }),
        })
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
    if let Some(act) = &a.actuation {
        out.push_str(&actuation_lines(
            act,
            a.singularities.as_deref().unwrap_or(&[]),
        ));
    }
    if let Some(c) = &a.conditioning {
        let mode: Vec<&str> = c
            .mode
            .iter()
            .map(|&s| if s > 0 { "+" } else { "−" })
            .collect();
        out.push_str(&format!(
            "Conditioning of mode ({}), the pose's (the Jacobian's inverse condition number, rotation\n\
             scaled by L = {}): global conditioning index {} over {} points of a {} × {} grid,\n\
             from {} to {}\n",
            mode.join(","),
            num(c.characteristic_length, 6),
            num(c.gci, 4),
            c.points,
            c.grid,
            c.grid,
            num(c.range[0], 4),
            num(c.range[1], 4)
        ));
    }
    if let Some(f) = &a.singularity_free {
        out.push_str(&free_line(f));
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

/// The singularity-free workspace's line.
fn free_line(f: &FreeRow) -> String {
    let mode: Vec<&str> = f
        .mode
        .iter()
        .map(|&s| if s > 0 { "+" } else { "−" })
        .collect();
    match (f.area, f.error_bound, f.mode_area, &f.why) {
        (Some(area), Some(bound), Some(whole), _) => format!(
            "Singularity-free from the pose, mode ({}): area {} ± {:.1e}, {} % of the mode's {}\n",
            mode.join(","),
            num(area, 6),
            bound,
            num(100.0 * area / whole, 3),
            num(whole, 6)
        ),
        (_, _, _, why) => format!(
            "Singularity-free from the pose, mode ({}): no area: {}\n",
            mode.join(","),
            why.as_deref().unwrap_or("not computed")
        ),
    }
}

/// The actuation and the loci, mode by mode.
fn actuation_lines(act: &ActuationRow, loci: &[ModeLoci]) -> String {
    let scheme = Scheme {
        fingers: act.fingers.clone(),
    };
    let mut out = format!("Actuation: {}\n", scheme.describe());
    if act.redundant {
        return out;
    }
    out.push_str(&format!(
        "Type II singularity loci (three force lines concurrent or parallel), per working mode\n\
         (θ2's sign, finger by finger), on a grid of cell {}; vertices within {:e} of the hand's size:\n",
        num(act.resolution, 6),
        act.vertex_tolerance
    ));
    for m in loci {
        let mode: Vec<&str> = m
            .mode
            .iter()
            .map(|&s| if s > 0 { "+" } else { "−" })
            .collect();
        if m.everywhere {
            out.push_str(&format!(
                "  ({}): singular everywhere at this orientation (the three force lines always meet)\n",
                mode.join(",")
            ));
            continue;
        }
        let vertices: usize = m.curves.iter().map(Vec::len).sum();
        let length: f64 = m
            .curves
            .iter()
            .flat_map(|c| c.windows(2))
            .map(|w| w[0].distance(w[1]))
            .sum();
        out.push_str(&format!(
            "  ({}): {} curve(s), {} vertices, length {}; {} cell(s) unresolved, {} at the edge, {} drawn across it; a branch not drawn spans at most {}\n",
            mode.join(","),
            m.curves.len(),
            vertices,
            num(length, 4),
            m.unresolved,
            m.edge,
            m.edge_traced,
            num(m.missed_extent, 4)
        ));
    }
    out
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
