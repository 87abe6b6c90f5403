//! `handsynth workspace`: the exact constant-orientation workspace of a planar hand.

use handsynth_workspace::criteria::{exact_nonempty, report_eq20_holds};
use handsynth_workspace::workspace::circle_ref;
use handsynth_workspace::{Outcome, Point, Witness, Workspace, constant_orientation};
use serde::Serialize;

use super::hand::{ChosenHand, choose};
use crate::args::{Format, WorkspaceArgs};
use crate::output::{Table, json, num, write_atomically};

mod total;

#[derive(Serialize)]
struct ArcRow {
    finger: usize,
    side: handsynth_workspace::CircleKind,
    center: Point,
    radius: f64,
    start_deg: f64,
    end_deg: f64,
}

#[derive(Serialize)]
pub(super) struct PoseRow {
    finger: usize,
    tip: Point,
    elbow_a_deg: Vec<f64>,
    elbow_b_deg: Vec<f64>,
}

#[derive(Serialize)]
struct WitnessRow {
    point: Point,
    fingers: Vec<PoseRow>,
}

#[derive(Serialize)]
struct AnnulusRow {
    finger: usize,
    center: Point,
    outer: f64,
    inner: f64,
}

/// The report's test beside the exact answer, for the symmetric hand.
#[derive(Serialize)]
struct ReportCriterion {
    /// Circumradius of C1C2C3 (Eq. 20).
    circumradius: f64,
    /// Eq. 20 (= Eq. 19a with ≥, and 19b): the circumcentre lies in all annuli.
    eq20_holds: bool,
    /// The exact answer (closed form, the same as `outcome != "empty"`).
    exact_nonempty: bool,
}

#[derive(Serialize)]
struct Answer<'a> {
    outcome: Outcome,
    area: f64,
    empty: bool,
    perimeter: f64,
    bbox: Option<[f64; 4]>,
    phi_deg: f64,
    arcs: Vec<ArcRow>,
    witness: Option<WitnessRow>,
    ruled_out_by: &'a Option<handsynth_workspace::RuledOut>,
    annuli: Vec<AnnulusRow>,
    report_criterion: Option<ReportCriterion>,
    tolerance: handsynth_workspace::Tolerance,
}

fn answer<'a>(chosen: &ChosenHand, w: &'a Workspace, phi_deg: f64) -> Answer<'a> {
    let arcs = w
        .region
        .merged_arcs()
        .iter()
        .map(|a| {
            let c = circle_ref(a.index);
            ArcRow {
                finger: c.finger,
                side: c.kind,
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
    Answer {
        outcome: w.outcome,
        area: w.region.area,
        empty: w.outcome == Outcome::Empty,
        perimeter: w.region.perimeter,
        bbox: w.region.bbox,
        phi_deg,
        arcs,
        witness,
        ruled_out_by: &w.ruled_out_by,
        annuli,
        report_criterion: chosen.symmetric.map(|s| ReportCriterion {
            circumradius: s.centre_circumradius(w.phi),
            eq20_holds: report_eq20_holds(&s, w.phi),
            exact_nonempty: exact_nonempty(&s, w.phi),
        }),
        tolerance: w.tolerance,
    }
}

/// Each finger's tip and joint angles (degrees) in both elbow modes.
pub(super) fn poses(witness: &Witness) -> Vec<PoseRow> {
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
        })
        .collect()
}

/// The witness's finger poses as text, two lines a finger.
pub(super) fn pose_lines(fingers: &[PoseRow]) -> String {
    fingers
        .iter()
        .map(|f| {
            format!(
                "  finger {}: tip at {}\n    elbow a: {}    elbow b: {}\n",
                f.finger,
                point(f.tip),
                degrees(&f.elbow_a_deg),
                degrees(&f.elbow_b_deg)
            )
        })
        .collect()
}

pub(super) fn point(p: Point) -> String {
    format!("({}, {})", num(p.x, 6), num(p.y, 6))
}

fn degrees(angles: &[f64]) -> String {
    angles
        .iter()
        .map(|a| format!("{}°", num(*a, 3)))
        .collect::<Vec<_>>()
        .join(", ")
}

fn text(chosen: &ChosenHand, a: &Answer) -> String {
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
    if let Some(why) = a.ruled_out_by {
        out.push_str(&format!("Why: {}\n", why.reason));
    }
    if let Some(wit) = &a.witness {
        out.push_str(&format!(
            "Witness: P = {}; joint angles, both elbow modes:\n",
            point(wit.point)
        ));
        out.push_str(&pose_lines(&wit.fingers));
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
    if !a.arcs.is_empty() {
        out.push_str(&format!(
            "\nBoundary: {} arcs, region on the left (outer circles counter-clockwise,\ninner clockwise)\n",
            a.arcs.len()
        ));
        out.push_str(&arc_table(a).to_text());
    }
    out
}

/// The `Outcome:` line (with `said`, what empty and point mean here) and, for a region, its
/// bounding box.
pub(super) fn outcome_lines(
    outcome: Outcome,
    [area, perimeter]: [f64; 2],
    bbox: Option<[f64; 4]>,
    said: [&str; 2],
) -> String {
    let what = match outcome {
        Outcome::Empty => said[0].to_owned(),
        Outcome::Point => said[1].to_owned(),
        Outcome::Region => format!(
            "a region of area {}, perimeter {}",
            num(area, 9),
            num(perimeter, 9)
        ),
    };
    let mut out = format!("Outcome: {what}\n");
    if let (Some(b), Outcome::Region) = (bbox, outcome) {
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

fn arc_table(a: &Answer) -> Table {
    let mut t = Table::new(&["finger", "circle", "centre", "radius", "from", "to"]);
    for r in &a.arcs {
        t.push(vec![
            r.finger.to_string(),
            match r.side {
                handsynth_workspace::CircleKind::Outer => "outer",
                handsynth_workspace::CircleKind::Inner => "inner",
            }
            .to_owned(),
            point(r.center),
            num(r.radius, 6),
            format!("{}°", num(r.start_deg, 4)),
            format!("{}°", num(r.end_deg, 4)),
        ]);
    }
    t
}

pub(crate) fn run(args: &WorkspaceArgs, format: Format) -> anyhow::Result<String> {
    let chosen = choose(&args.hand)?;
    for (flag, path) in [("--svg", &args.svg), ("--png", &args.png)] {
        if let Some(path) = path {
            crate::output::check_writable(flag, path)?;
        }
    }
    if let Some((a, b)) = args.phi_range {
        return total::run(args, &chosen, a, b, format);
    }
    let w = constant_orientation(&chosen.hand, args.phi.to_radians())
        .map_err(|e| crate::BadInput(e.to_string()))?;
    let a = answer(&chosen, &w, args.phi);
    draw(args, || {
        let title = format!(
            "Workspace of P at φ = {}° — {}",
            num(args.phi, 3),
            chosen.label
        );
        handsynth_render::workspace_svg(&chosen.hand, &w, &title)
    })?;
    formatted(format, &a, &text(&chosen, &a), &arc_table(&a))
}

/// Writes `--svg` and `--png`, if asked for, from the picture `svg` draws.
pub(super) fn draw(args: &WorkspaceArgs, svg: impl FnOnce() -> String) -> anyhow::Result<()> {
    if args.svg.is_none() && args.png.is_none() {
        return Ok(());
    }
    let svg = svg();
    if let Some(path) = &args.svg {
        write_atomically(path, svg.as_bytes())?;
    }
    if let Some(path) = &args.png {
        let png = handsynth_render::svg_to_png(&svg)?;
        write_atomically(path, &png)?;
    }
    Ok(())
}

/// The answer in `format`: JSON of `answer`, the arc table as CSV, or the text with the table.
pub(super) fn formatted(
    format: Format,
    answer: &impl Serialize,
    text: &str,
    arcs: &Table,
) -> anyhow::Result<String> {
    Ok(match format {
        Format::Json => json(answer)?,
        Format::Csv => arcs.to_csv()?,
        Format::Md => format!("```text\n{text}```\n\n{}", arcs.to_markdown()),
        Format::Tex => format!("{}{}", crate::output::tex_comment(text), arcs.to_tex()),
        Format::Text => text.to_owned(),
    })
}
