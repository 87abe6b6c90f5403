//! What the report page says, section by section, computed by the library crates. Nothing
//! here computes a table, a workspace or a criterion itself: it calls `handsynth_synthesis`,
//! `handsynth_workspace` and `handsynth_render` and puts their answers into [`Block`]s.

use handsynth_render::{
    ReachAxis, SvgOptions, phi_chart_svg_with, profile_svg_with, reach_chart_svg_with,
    workspace_svg_with,
};
use handsynth_synthesis::paper::{self, DifferenceKind, TableCheck};
use handsynth_synthesis::{
    Condition, ContactType, Finger, Limits, Query, Space, assess, closed_form, count, enumerate,
    explanation, uniform_cell_count, uniform_joint_total,
};
use handsynth_workspace::criteria::{
    CriterionSurvey, EQ19A_TYPO, EQ24C_NOTE, Interval, SurveyGrid, compare, exact_nonempty,
    report_eq20_holds, report_eq24, survey,
};
use handsynth_workspace::{
    Outcome, PlanarHand, SymmetricHand, area_profile, constant_orientation, feasible_orientations,
};

use crate::{Block, Cell, Document, Figure, Section, Table};
use handsynth_commands::table::{intervals, num, tuple};
use handsynth_commands::{ChosenHand, Error, Result};

/// The report, as it asks to be cited.
pub const CITATION: &str = "Structural Synthesis and Geometry Analysis for Multi-Finger \
     Hands, NSC 89-2212-E-002-015, National Taiwan University, 2000 (journal version: Lee & \
     Tsai, ASME J. Mech. Des., 2002)";

/// The hand the page shows when none is given: the report draws its symmetric hand (Fig. 2)
/// without numbers; `L = 1` as in its coordinates, two links a finger, and a grasp triangle
/// whose workspace shrinks as the object turns and is gone before φ = ±180°.
pub const DEFAULT_HAND: SymmetricHand = SymmetricHand {
    base_side: 1.0,
    l1: 0.6,
    l2: 0.4,
    grasp_radius: 0.5,
};

/// The orientations of the report's Fig. 2 made real, degrees.
pub const FIGURE_PHIS: [f64; 4] = [0.0, 60.0, 120.0, 180.0];

/// Samples of the orientation profile over (−180°, 180°] (as `handsynth orientation --svg`).
const PROFILE_SAMPLES: u32 = 360;

/// The orientations of the Eq. 20 curves on the reach charts (as `handsynth chart`), degrees.
const REACH_PHIS: [f64; 5] = [0.0, 60.0, 90.0, 120.0, 180.0];

/// The counterexample to Eq. 23a (ARCHITECTURE.md, the report and its criteria): `L = 1`, `l1 = 1.25`,
/// `l2 = 0.75`, `l3 = 1/√3 + 0.1`, `φ = 0`.
fn counterexample_hand() -> SymmetricHand {
    SymmetricHand {
        base_side: 1.0,
        l1: 1.25,
        l2: 0.75,
        grasp_radius: 1.0 / 3f64.sqrt() + 0.1,
    }
}

/// A picture's ids prefixed by its file's stem: the pictures share one page, and each has its
/// own clip paths and patterns.
fn ids(stem: &str) -> SvgOptions {
    SvgOptions::with_id_prefix(stem)
}

fn bad(e: impl std::fmt::Display) -> Error {
    Error::BadInput(e.to_string())
}

/// The whole page for the hand `chosen`.
pub fn document(chosen: &ChosenHand) -> Result<Document> {
    let check = paper::check_all();
    let grid = SurveyGrid::default();
    let surveys = survey(&grid);
    let mut sections = vec![about(chosen), table_1(), constraints_section()];
    // The tables' disagreements with each other go with the last table printed.
    let last = check.tables.len().saturating_sub(1);
    sections.extend(check.tables.iter().enumerate().map(|(i, t)| {
        let between: &[paper::Inconsistency] = if i == last {
            &check.inconsistencies
        } else {
            &[]
        };
        paper_table(t, between)
    }));
    sections.extend([
        real_hands_section()?,
        closed_form_section()?,
        workspace_section(chosen)?,
        orientation_section(chosen)?,
        real_fingers_section()?,
        charts_section(chosen)?,
        dimensions_section()?,
        counterexamples_section(&grid, &surveys)?,
        conclusions(&check, &surveys),
    ]);
    Ok(Document {
        title: "Structural Synthesis and Geometry Analysis for Multi-Finger Hands — recomputed"
            .to_owned(),
        subtitle: vec![
            format!(
                "The research report, section by section, recomputed by handsynth: {CITATION}."
            ),
            format!("Workspace sections: {}.", chosen.label),
        ],
        sections,
    })
}

/// `three`, as a word up to twelve (hands have few fingers), digits beyond.
fn count_word(n: usize) -> String {
    const WORDS: [&str; 13] = [
        "zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten",
        "eleven", "twelve",
    ];
    WORDS
        .get(n)
        .map_or_else(|| n.to_string(), |w| (*w).to_owned())
}

fn about(chosen: &ChosenHand) -> Section {
    let mut blocks = vec![
        Block::Para(format!(
            "This page follows the research report ({CITATION}) section by section and \
             recomputes everything it prints: the contact table, the structural synthesis \
             (Tables 2–4, by enumeration over the report's conditions), the admissible set in \
             closed form, and the workspace analysis of its symmetric three-fingered planar \
             hand, by an exact arc-region engine (the boundary is circular arcs, the area is \
             Green's theorem in closed form: no grid, no polygon)."
        )),
        Block::Para(
            "Synthesis: the report's ranges 3 ≤ F ≤ 6 (Eq. 3) and 3 ≤ n ≤ 6 (Eq. 4), spatial \
             hands (λ = 6), the same contact on every finger, at least one joint a finger."
                .to_owned(),
        ),
        Block::Para(format!("Workspace: {}.", chosen.label)),
    ];
    if chosen.symmetric == Some(DEFAULT_HAND) {
        blocks.push(Block::Para(format!(
            "The report draws this hand (its Fig. 2) without numbers. The default here is \
             L = {}, l1 = {}, l2 = {}, l3 = {}: its workspace shrinks as the object turns and \
             is gone before φ = ±180°, and the report's own Eq. 24 calls it infeasible at \
             φ = 0 (see the design charts). Choose another with \
             --base-side, --links and --grasp-radius, or any planar hand with --hand FILE.",
            DEFAULT_HAND.base_side, DEFAULT_HAND.l1, DEFAULT_HAND.l2, DEFAULT_HAND.grasp_radius
        )));
    }
    if let Some(s) = &chosen.symmetric {
        blocks.push(Block::Para(format!(
            "To make this page again: handsynth report --base-side {} --links {},{} \
             --grasp-radius {} (add --format md for Markdown).",
            s.base_side, s.l1, s.l2, s.grasp_radius
        )));
    }
    blocks.push(Block::Note(
        "Highlighted: every place where the computation differs from what the report prints, \
         each with its reason."
            .to_owned(),
    ));
    Section {
        id: "about",
        title: "About this page".to_owned(),
        blocks,
    }
}

fn table_1() -> Section {
    let find = |geometry: &str, friction: bool| {
        ContactType::ALL
            .iter()
            .copied()
            .find(|c| c.geometry() == geometry && c.friction() == friction)
    };
    let geometries = ["point", "line", "plane", "soft finger"];
    let mut layout = Table::new(
        Some("Table 1. Contact geometry and degree-of-freedom (the report's layout)"),
        &["Type of contact", "Point", "Line", "Plane", "Soft finger"],
    );
    for (label, friction) in [("Without friction", false), ("With friction", true)] {
        let mut row = vec![label.to_owned()];
        for g in geometries {
            row.push(match find(g, friction) {
                Some(c) => match c.planar_dof() {
                    Some(p) => format!("{} ({p})", c.spatial_dof()),
                    None => c.spatial_dof().to_string(),
                },
                None => "-".to_owned(),
            });
        }
        layout.push(row);
    }
    let mut list = Table::new(
        Some("Every contact, by its name on the command line (--contact)"),
        &["contact", "geometry", "friction", "f (space)", "f (plane)"],
    );
    for c in ContactType::ALL {
        list.push(vec![
            c.name().to_owned(),
            c.geometry().to_owned(),
            if c.friction() { "with" } else { "without" }.to_owned(),
            c.spatial_dof().to_string(),
            c.planar_dof()
                .map_or_else(|| "—".to_owned(), |d| d.to_string()),
        ]);
    }
    Section {
        id: "table-1",
        title: "Table 1. Contact geometry and degree of freedom".to_owned(),
        blocks: vec![
            Block::Para(
                "The relative freedoms f a contact leaves between fingertip and object; in \
                 parentheses the planar case (λ = 3); soft finger after the report's ref. 11. \
                 A contact with no planar meaning is refused in planar mode. The table is \
                 the library's (handsynth_synthesis::ContactType) and agrees with the report."
                    .to_owned(),
            ),
            Block::Table(layout),
            Block::Table(list),
        ],
    }
}

/// Whether `n` fingers with contact freedom `f` pass the report's force-closure count (Eq. 5a),
/// as the library's assessment decides it.
fn force_closure_holds(n: u32, f: u32) -> bool {
    let fingers = vec![Finger::new(1, f); n as usize];
    assess(Space::Spatial, &fingers, &Limits::default())
        .checks
        .iter()
        .any(|c| c.condition == Condition::ForceClosure && c.holds)
}

/// Every check of one structure, as `handsynth mobility` lists them.
fn checks_table(joints: &[u32], f: u32) -> Table {
    let fingers: Vec<Finger> = joints.iter().map(|&n| Finger::new(n, f)).collect();
    let a = assess(Space::Spatial, &fingers, &Limits::default());
    let mut t = Table::new(
        Some(&format!(
            "{}, f = {f}: F = {} by Eq. 2 — {}",
            tuple(joints),
            a.mobility,
            if a.admissible() {
                "admissible"
            } else {
                "not admissible"
            }
        )),
        &["Eq.", "condition", "holds"],
    );
    for c in &a.checks {
        t.push(vec![
            c.equation.unwrap_or("—").to_owned(),
            c.statement.clone(),
            if c.holds { "yes" } else { "no" }.to_owned(),
        ]);
    }
    t
}

fn constraints_section() -> Section {
    let ns: Vec<u32> = (3..=6).collect();
    let mut limits = Table::new(
        Some("Eq. 5b: the largest contact freedom f that still immobilises the object"),
        &["n", "f ≤", "constraints n(6 − f) at that f"],
    );
    for &n in &ns {
        let f_max = (0..=Space::Spatial.max_contact_dof())
            .rev()
            .find(|&f| force_closure_holds(n, f));
        limits.push(vec![
            n.to_string(),
            f_max.map_or_else(|| "—".to_owned(), |f| f.to_string()),
            f_max.map_or_else(
                || "—".to_owned(),
                |f| (n * (Space::Spatial.lambda() - f)).to_string(),
            ),
        ]);
    }
    let total_1 = uniform_joint_total(Space::Spatial, 3, 3, 0);
    let total_2 = uniform_joint_total(Space::Spatial, 6, 4, 0);
    Section {
        id: "constraints",
        title: "Constraint conditions and the two examples".to_owned(),
        blocks: vec![
            Block::Para(
                "A hand holding an object is a closed chain: base, object, and per finger a \
                 serial chain of N_i one-joint links ending in a contact with f freedoms. The \
                 report's conditions, as the library checks them:"
                    .to_owned(),
            ),
            Block::Pre(
                "F = 6 + Σ N_i − n(6 − f)                        (Eq. 2, Grübler)\n\
                 3 ≤ F ≤ 6,  3 ≤ n ≤ 6                           (Eq. 3, 4)\n\
                 n(6 − f) ≥ 7,  i.e.  f ≤ ⌊(6n − 7)/n⌋            (Eq. 5a, 5b: force closure)\n\
                 N_i + … + N_x − l(6 − f) + 6 ≥ F,  1 ≤ l < n     (Eq. 6c, Davies; l = 1: Eq. 9)"
                    .to_owned(),
            ),
            Block::Para(
                "The report's \"nearest integer\" in Eq. 5b is the floor, as its own examples \
                 show (n = 3 gives f ≤ 3, n = 4 gives f ≤ 4):"
                    .to_owned(),
            ),
            Block::Table(limits),
            Block::Heading("Example 1: F = 3, n = 3".to_owned()),
            Block::Para(format!(
                "With f = 0, Eq. 2 gives N1 + N2 + N3 = {total_1} (Eq. 11); Eq. 9 and 6a give \
                 N_i ≥ 3 (Eq. 12) and N_i + N_j ≥ 9 (Eq. 13). Every condition of the first \
                 solution, and of a candidate with the same joint total that the conditions \
                 reject:"
            )),
            Block::Table(checks_table(&[3, 6, 6], 0)),
            Block::Table(checks_table(&[2, 6, 7], 0)),
            Block::Heading("Example 2: F = 6, n = 4".to_owned()),
            Block::Para(format!(
                "With f = 0, Eq. 2 gives N1 + N2 + N3 + N4 = {total_2} (Eq. 15), and Eq. 16–18 \
                 leave only (6,6,6,6):"
            )),
            Block::Table(checks_table(&[6, 6, 6, 6], 0)),
        ],
    }
}

fn tuples(list: &[Vec<u32>]) -> String {
    if list.is_empty() {
        "(none)".to_owned()
    } else {
        list.iter().map(|j| tuple(j)).collect::<Vec<_>>().join(", ")
    }
}

fn paper_table(t: &TableCheck, inconsistencies: &[paper::Inconsistency]) -> Section {
    let agreeing = t.cells.iter().filter(|c| c.agrees()).count();
    let mut table = Table::new(
        Some(&format!(
            "Table {}. {}: printed and recomputed",
            t.table, t.title
        )),
        &["F", "n", "f", "the report prints", "computed", "agree"],
    );
    for c in &t.cells {
        let differs = !c.agrees();
        table.push_cells(vec![
            Cell::plain(c.cell.mobility.to_string()),
            Cell::plain(c.cell.fingers.to_string()),
            Cell::plain(c.cell.contact_dof.to_string()),
            Cell::marked(tuples(&c.paper), differs),
            Cell::marked(tuples(&c.computed), differs),
            Cell::marked(if differs { "no" } else { "yes" }, differs),
        ]);
    }
    let mut blocks = vec![
        Block::Para(format!(
            "Recomputed by enumerating every joint distribution N_1 ≤ … ≤ N_n that satisfies \
             the report's conditions (Eq. 2, 3, 4, 5b and Davies' Eq. 6c) over the cells the \
             table covers. {agreeing} of its {} cells agree with the report.",
            t.cells.len()
        )),
        Block::Table(table),
    ];
    if t.differences.is_empty() {
        blocks.push(Block::Para(
            "No differences: the report's table is what the conditions give.".to_owned(),
        ));
    } else {
        blocks.push(Block::Heading(format!(
            "Differences from the report ({})",
            t.differences.len()
        )));
        let items = t
            .differences
            .iter()
            .map(|d| {
                let text = d.to_string();
                (text, true)
            })
            .collect();
        blocks.push(Block::List(items));
        if t.table == 4 {
            blocks.push(Block::Note(
                "Table 4 reached us through text extraction, with its row labels displaced; \
                 the transcription (handsynth_synthesis::paper) keeps every printed tuple, \
                 says where it had to decide which row a tuple belongs to, and is never \
                 edited to agree with the computation."
                    .to_owned(),
            ));
        }
    }
    if !inconsistencies.is_empty() {
        blocks.push(Block::Heading(format!(
            "The report's tables against each other ({})",
            inconsistencies.len()
        )));
        blocks.push(Block::List(
            inconsistencies
                .iter()
                .map(|i| {
                    (
                        format!(
                            "F = {}, n = {}, f = {}: {} is listed in Table {} and absent from \
                             Table {}",
                            i.cell.mobility,
                            i.cell.fingers,
                            i.cell.contact_dof,
                            tuple(&i.joints),
                            i.listed_in,
                            i.absent_from
                        ),
                        true,
                    )
                })
                .collect(),
        ));
    }
    let id = match t.table {
        2 => "table-2",
        3 => "table-3",
        _ => "table-4",
    };
    Section {
        id,
        title: format!("Table {}. {}", t.table, t.title),
        blocks,
    }
}

/// The catalogue of real hands (`handsynth hands`) through the report's conditions.
fn real_hands_section() -> Result<Section> {
    let answer = handsynth_commands::hands()?;
    let mut table = Table::new(
        Some(
            "Real hands, point contacts with friction, in space: F with every joint, F' with \
             each rigid coupling one freedom fewer",
        ),
        &[
            "hand",
            "joints",
            "couplings (rigid, underactuated)",
            "actuators",
            "F",
            "F'",
            "the report's conditions",
        ],
    );
    let mut verdicts = Vec::with_capacity(answer.hands.len());
    for h in &answer.hands {
        let joints: Vec<u32> = h.fingers.iter().map(|f| f.joints).collect();
        let rigid = h.couplings.iter().filter(|c| c.kind == "rigid").count();
        table.push(vec![
            h.full_name.clone(),
            tuple(&joints),
            format!("{rigid}, {}", h.couplings.len() - rigid),
            h.actuators.to_string(),
            h.mobility.to_string(),
            h.coupled_mobility.to_string(),
            if h.admissible { "admitted" } else { "rejected" }.to_owned(),
        ]);
        verdicts.push((
            format!(
                "{}: {}. Source: {}.",
                h.full_name,
                h.verdict,
                without_addresses(&h.source)
            ),
            false,
        ));
    }
    Ok(Section {
        id: "real-hands",
        title: "Real hands through the report's conditions".to_owned(),
        blocks: vec![
            Block::Para(
                "Eight hands of the literature and of today's labs (crates/catalogue/hands.toml, \
                 each fact with its source and how sure it is: confirmed, secondary, \
                 unconfirmed, inferred or a modelling choice), each counted by Eq. 2 with its \
                 joints and judged by the report's conditions at its bounds (3 ≤ F ≤ 6, \
                 3 ≤ n ≤ 6). No source states a design contact model: every fingertip is taken \
                 as a point contact with friction, the report's own. A rigid coupling (a joint \
                 driven in a fixed ratio with another, as the DLR hand's distal with its medial \
                 joint, or the Barrett hand's TorqueSwitch) is a constraint on the joint rates \
                 and takes one freedom; an underactuated one (the Shadow hand's J1 and J2 on one \
                 actuator) takes none. handsynth mobility --model NAME --generic checks each \
                 hand by screw theory with its couplings as rows of the closure matrix."
                    .to_owned(),
            ),
            Block::Table(table),
            Block::List(verdicts),
            Block::Para(
                "The report's synthesis admits the hands built for exactly the object's \
                 freedoms (the Stanford/JPL hand and TriFinger, (3,3,3): F = 6, a structure of \
                 Table 4) and the Barrett hand's joints (F = 5, which cannot give the object all \
                 six freedoms). It rejects the anthropomorphic hands: four or five fingers of \
                 four or five joints give F from 10 to 13, redundant beyond Eq. 3's six, and \
                 Davies' condition (Eq. 9) fails for single fingers, which then move on their \
                 own with the object held. Coupling lowers the DLR hand's count to F' = 7, \
                 still above six, and leaves the Barrett hand's grasp one freedom (F' = 1): its \
                 four motors spread and close the fingers, and the object held by three \
                 fingertips has one way to move."
                    .to_owned(),
            ),
        ],
    })
}

/// A source without its web addresses (the page loads and links nothing outside itself; the
/// addresses are in the catalogue file).
fn without_addresses(source: &str) -> String {
    let words: Vec<&str> = source
        .split(' ')
        .filter(|w| !w.starts_with("http://") && !w.starts_with("https://"))
        .collect();
    words.join(" ").trim_end_matches(':').to_owned()
}

fn closed_form_section() -> Result<Section> {
    let query = Query::report(Space::Spatial);
    let searched = enumerate(&query)?;
    let formula = closed_form(&query)?;
    let cells = count(&query)?;
    let verdict = if formula == searched {
        Block::Para(format!(
            "Check: on the report's ranges the closed form gives the same {} structures, in \
             {} cells, as the enumeration behind Tables 2–4.",
            searched.len(),
            cells.len()
        ))
    } else {
        Block::Note(format!(
            "Check FAILED: the closed form gives {} structures, the enumeration {}. Please \
             report this.",
            formula.len(),
            searched.len()
        ))
    };
    let max_f = Space::Spatial.max_contact_dof();
    let min_joints = query.limits.min_joints;
    let mut headers: Vec<String> = vec!["F".to_owned(), "n".to_owned()];
    headers.extend((0..=max_f).map(|f| format!("f = {f}")));
    let header_refs: Vec<&str> = headers.iter().map(String::as_str).collect();
    let mut rows = Vec::new();
    let mut all_agree = true;
    for mobility in query.limits.mobility.iter() {
        for fingers in query.limits.fingers.iter() {
            let mut row = vec![
                Cell::plain(mobility.to_string()),
                Cell::plain(fingers.to_string()),
            ];
            for f in 0..=max_f {
                let searched = cells
                    .iter()
                    .find(|c| {
                        c.mobility == mobility
                            && c.fingers == fingers
                            && c.contact_dofs.iter().all(|&d| d == f)
                    })
                    .map_or(0, |c| c.count);
                let partitions =
                    uniform_cell_count(Space::Spatial, mobility, fingers, f, min_joints);
                row.push(if partitions != searched {
                    all_agree = false;
                    Cell::marked(
                        format!("closed form {partitions}, enumeration {searched}"),
                        true,
                    )
                } else if searched == 0 {
                    Cell::plain("—")
                } else {
                    Cell::plain(searched.to_string())
                });
            }
            rows.push(row);
        }
    }
    let mut counts = Table::new(
        Some(&format!(
            "Structures per cell (F, n, f): the partitions of 6 − F into at most n parts, each \
             at most 6 − f − {min_joints} (— : none){}",
            if all_agree {
                ", the enumeration's count in every cell"
            } else {
                "; highlighted where the enumeration counts otherwise"
            }
        )),
        &header_refs,
    );
    for row in rows {
        counts.push_cells(row);
    }
    Ok(Section {
        id: "closed-form",
        title: "The admissible set in closed form".to_owned(),
        blocks: vec![
            Block::Para(
                "The report enumerates; its conditions also have a closed form. Davies' \
                 condition on the n − 1 fingers other than one bounds every finger from above, \
                 and once that holds every other subchain condition, the report's Eq. 9 \
                 included, follows:"
                    .to_owned(),
            ),
            Block::Pre(explanation(Space::Spatial)),
            verdict,
            Block::Table(counts),
        ],
    })
}

fn outcome_words(outcome: Outcome) -> &'static str {
    match outcome {
        Outcome::Region => "region",
        Outcome::Point => "a single point",
        Outcome::Curve => "a curve",
        Outcome::Empty => "empty",
    }
}

fn yes_no(b: bool) -> &'static str {
    if b { "non-empty" } else { "empty" }
}

fn workspace_section(chosen: &ChosenHand) -> Result<Section> {
    let mut headers = vec!["φ", "outcome", "area"];
    if chosen.symmetric.is_some() {
        headers.extend([
            "circumradius of C1C2C3 (Eq. 20)",
            "the report's test (Eq. 19–20)",
            "exact",
        ]);
    }
    let mut table = Table::new(Some("The workspace of P at each orientation"), &headers);
    let mut figures = Vec::new();
    for phi_deg in FIGURE_PHIS {
        let phi = phi_deg.to_radians();
        let w = constant_orientation(&chosen.hand, phi).map_err(bad)?;
        let mut row = vec![
            Cell::plain(format!("{}°", num(phi_deg, 3))),
            Cell::plain(outcome_words(w.outcome)),
            Cell::plain(num(w.region.area, 6)),
        ];
        if let Some(s) = &chosen.symmetric {
            let report = report_eq20_holds(s, phi);
            let exact = exact_nonempty(s, phi);
            row.extend([
                Cell::plain(num(s.centre_circumradius(phi), 6)),
                Cell::marked(yes_no(report), report != exact),
                Cell::marked(yes_no(exact), report != exact),
            ]);
        }
        table.push_cells(row);
        let title = format!(
            "Workspace of P at φ = {}° — {}",
            num(phi_deg, 3),
            chosen.label
        );
        let caption = match w.outcome {
            Outcome::Empty => format!(
                "φ = {}°: no position of P works{}",
                num(phi_deg, 3),
                w.ruled_out_by
                    .as_ref()
                    .map_or_else(String::new, |r| format!(" — {}", r.reason))
            ),
            _ => format!(
                "φ = {}°: the workspace of P ({}, area {}), the annuli of the {} fingers and \
                 the fingers in one pose that reaches it.",
                num(phi_deg, 3),
                outcome_words(w.outcome),
                num(w.region.area, 6),
                chosen.hand.fingers.len()
            ),
        };
        figures.push(Block::Figure(Figure {
            svg: workspace_svg_with(
                &chosen.hand,
                &w,
                &title,
                &ids(&format!("workspace-phi-{}", num(phi_deg, 3))),
            ),
            file: format!("workspace-phi-{}.svg", num(phi_deg, 3)),
            caption,
        }));
    }
    let fingers = count_word(chosen.hand.fingers.len());
    let grasp = if chosen.hand.fingers.len() == 3 {
        "grasp triangle"
    } else {
        "object"
    };
    let mut blocks = vec![Block::Para(format!(
        "The report's Fig. 2: for a fixed orientation φ of the {grasp}, finger i keeps \
         P in an annulus about C_i (kinematic inversion), and the workspace of P is the \
         intersection of the {fingers} annuli. Here it is computed exactly and drawn, at four \
         orientations."
    ))];
    blocks.push(Block::Table(table));
    if chosen.symmetric.is_some() {
        blocks.push(Block::Para(
            "The report's test asks whether the circumcentre of C1C2C3 lies in all three \
             annuli (Eq. 19, with Eq. 19a's printed ≤ read as ≥; Eq. 20 squared). It is \
             sufficient, not necessary: where it says empty and the exact answer does not, \
             the row is highlighted."
                .to_owned(),
        ));
    }
    blocks.extend(figures);
    Ok(Section {
        id: "workspace",
        title: format!("Workspace of the {fingers}-fingered planar hand (Fig. 2)"),
        blocks,
    })
}

fn orientation_section(chosen: &ChosenHand) -> Result<Section> {
    let set = feasible_orientations(&chosen.hand).map_err(bad)?;
    let degrees: Vec<Interval> = set
        .intervals
        .iter()
        .map(|[a, b]| [a.to_degrees(), b.to_degrees()])
        .collect();
    let points: Vec<(f64, f64)> = area_profile(&chosen.hand, PROFILE_SAMPLES)
        .iter()
        .map(|p| (p.phi_deg, p.area))
        .collect();
    let mut table = Table::new(
        Some("Orientations at which the object can be held"),
        &["from", "to", "width"],
    );
    for [a, b] in &degrees {
        table.push(vec![
            format!("{}°", num(*a, 6)),
            format!("{}°", num(*b, 6)),
            format!("{}°", num(b - a, 6)),
        ]);
    }
    let mut blocks = vec![Block::Para(
        "The orientations φ at which the workspace is not empty, as exact intervals (up to \
         1e-12 rad): their ends are circle tangencies and triple concurrencies found in \
         closed form and as polynomial roots, not by sampling. The report looks at φ = 0 \
         (Eq. 24) and φ = π (Eq. 25); here is every φ."
            .to_owned(),
    )];
    if degrees.is_empty() {
        blocks.push(Block::Para(
            "None: the workspace is empty at every orientation.".to_owned(),
        ));
    } else {
        blocks.push(Block::Table(table));
        blocks.push(Block::Para(format!(
            "In all {}° ({} rad) of the full turn.",
            num(set.total.to_degrees(), 6),
            num(set.total, 9)
        )));
    }
    let title = format!("Workspace area against orientation — {}", chosen.label);
    blocks.push(Block::Figure(Figure {
        file: "orientation-profile.svg".to_owned(),
        svg: profile_svg_with(&points, &degrees, &title, &ids("orientation-profile")),
        caption: format!(
            "The area of the workspace of P against φ ({PROFILE_SAMPLES} orientations), the \
             feasible orientations shaded."
        ),
    }));
    Ok(Section {
        id: "orientation",
        title: "Orientation workspace".to_owned(),
        blocks,
    })
}

/// The hand of the section on real fingers: `examples/real-hand.toml` of the repository.
const REAL_HAND: &str = include_str!("../../../examples/real-hand.toml");

/// Its orientation, degrees.
const REAL_PHI: f64 = 30.0;

/// Degrees of a limit, as the table shows it.
fn limit_text(r: Option<handsynth_workspace::limits::AngleRange>) -> String {
    r.map_or_else(
        || "free".to_owned(),
        |r| {
            let [a, b] = r.signed_degrees();
            format!("{}° .. {}°", num(a, 3), num(b, 3))
        },
    )
}

/// Beyond the report: a hand with joint limits and an object with a shape, its exact
/// workspace and orientations, and a pose inside the limits checked for interference.
fn real_fingers_section() -> Result<Section> {
    use handsynth_workspace::limits::FingerLimits;
    let hand = PlanarHand::from_toml(REAL_HAND).map_err(bad)?;
    let mut free = hand.clone();
    free.object = None;
    for f in &mut free.fingers {
        f.joint_limits_deg = None;
        f.contact_limits_deg = None;
    }
    let phi = REAL_PHI.to_radians();
    let w = constant_orientation(&hand, phi).map_err(bad)?;
    let w_free = constant_orientation(&free, phi).map_err(bad)?;
    let set = feasible_orientations(&hand).map_err(bad)?;
    let set_free = feasible_orientations(&free).map_err(bad)?;
    let mut limits = Table::new(
        Some("The limits each finger works within (ψ cut by the outline)"),
        &["finger", "θ1", "θ2", "ψ"],
    );
    for n in 1..=hand.fingers.len() {
        let l = FingerLimits::of(&hand, n).map_err(bad)?;
        limits.push(vec![
            n.to_string(),
            limit_text(l.and_then(|l| l.theta1)),
            limit_text(l.and_then(|l| l.theta2)),
            limit_text(l.and_then(|l| l.psi)),
        ]);
    }
    let mut compare = Table::new(
        Some("With the limits and the object, and with neither"),
        &["", "area at φ = 30°", "orientations held"],
    );
    for (name, ws, os) in [
        ("with limits and object", &w, &set),
        ("fingers turning freely, no object", &w_free, &set_free),
    ] {
        compare.push(vec![
            name.to_owned(),
            num(ws.region.area, 6),
            format!(
                "{}° in {}",
                num(os.total.to_degrees(), 6),
                intervals(
                    &os.intervals
                        .iter()
                        .map(|i| i.map(f64::to_degrees))
                        .collect::<Vec<_>>(),
                    3
                )
            ),
        ]);
    }
    let mut blocks = vec![
        Block::Para(
            "The report's fingers turn freely and its object is a point set. Real joints stop, \
             and the distal link may not pass through the object. Here a hand of three \
             two-link fingers with joint limits (each elbow of one sign: one working mode) \
             holds a hexagon by three of its corners; the contact joint may point only where \
             the hexagon is not. The workspace is still bounded by circular arcs (a limit on θ1 \
             gives arcs of radius l2 about the elbow at the limit, on θ2 arcs about the base, \
             on ψ arcs of radius l1), so it is computed exactly by the same arc engine; so are \
             the orientations."
                .to_owned(),
        ),
        Block::Table(limits),
        Block::Table(compare),
    ];
    if let Some(wit) = &w.witness {
        let mut pose = Table::new(
            Some("The pose shown: P at the deepest point of the region, every angle in its limits"),
            &["finger", "tip", "θ1", "θ2"],
        );
        let modes = wit.interference.as_ref().map(|i| i.modes.clone());
        for (k, f) in wit.fingers.iter().enumerate() {
            let m = modes.as_ref().map_or(0, |m| m[k]);
            let q = &f.configurations[m].joint_angles;
            pose.push(vec![
                f.finger.to_string(),
                format!("({}, {})", num(f.tip.x, 6), num(f.tip.y, 6)),
                format!("{}°", num(q[0].to_degrees(), 3)),
                format!("{}°", num(q[1].to_degrees(), 3)),
            ]);
        }
        blocks.push(Block::Table(pose));
        if let Some(i) = &wit.interference {
            let said = if i.collisions.is_empty() {
                "no link enters the object and no two fingers' links cross".to_owned()
            } else {
                i.collisions
                    .iter()
                    .map(|c| format!("{} × {} ({})", c.link, c.with, num(c.depth, 6)))
                    .collect::<Vec<_>>()
                    .join("; ")
            };
            blocks.push(Block::Para(format!(
                "Interference at P = ({}, {}), checked at this pose only, not over the region: {said}.",
                num(wit.point.x, 6),
                num(wit.point.y, 6)
            )));
        }
    }
    blocks.push(Block::Figure(Figure {
        svg: workspace_svg_with(
            &hand,
            &w,
            "Workspace of P at φ = 30° — examples/real-hand.toml",
            &ids("real-hand"),
        ),
        file: "real-hand.svg".to_owned(),
        caption: "examples/real-hand.toml at φ = 30°: the workspace within the limits, the \
                  hexagon, and the fingers at the pose shown."
            .to_owned(),
    }));
    Ok(Section {
        id: "real-fingers",
        title: "Beyond the report: real fingers (joint limits and the object's shape)".to_owned(),
        blocks,
    })
}

fn in_any(set: &[Interval], x: f64) -> bool {
    set.iter().any(|i| i[0] <= x && x <= i[1])
}

fn charts_section(chosen: &ChosenHand) -> Result<Section> {
    let id = "design-charts";
    let title = "Design charts: the report's Eq. 20, 24 and 25 beside the exact sets".to_owned();
    let Some(s) = &chosen.symmetric else {
        return Ok(Section {
            id,
            title,
            blocks: vec![Block::Para(
                "The report's Eq. 20–25 and its charts are for its symmetric hand; the hand \
                 from the file is not one, so there is nothing to put them beside. Its exact \
                 workspace and orientations are above."
                    .to_owned(),
            )],
        });
    };
    let c = compare(s.base_side, s.l1, s.l2).map_err(bad)?;
    let mut table = Table::new(
        Some("Grasp radii l3 ≥ 0 with a non-empty workspace"),
        &[
            "orientation",
            "the report",
            "exact",
            "missed by the report",
            "wrongly admitted by the report",
        ],
    );
    for (name, side) in [("φ = 0, Eq. 24", &c.phi0), ("φ = π, Eq. 25", &c.phipi)] {
        let missed = !side.missed_by_seed.is_empty();
        let wrong = !side.wrongly_admitted_by_seed.is_empty();
        table.push_cells(vec![
            Cell::plain(name),
            Cell::plain(intervals(&side.seed, 6)),
            Cell::plain(intervals(&side.exact, 6)),
            Cell::marked(intervals(&side.missed_by_seed, 6), missed),
            Cell::marked(intervals(&side.wrongly_admitted_by_seed, 6), wrong),
        ]);
    }
    let l3 = s.grasp_radius;
    let says = |set: &[Interval]| {
        if in_any(set, l3) {
            "feasible"
        } else {
            "infeasible"
        }
    };
    let design = format!(
        "the report's symmetric hand, L = {}, l1 = {}, l2 = {}",
        num(s.base_side, 6),
        num(s.l1, 6),
        num(s.l2, 6)
    );
    let verdict = format!(
        "This page's hand, l3 = {}: at φ = 0 the report's Eq. 24 says {}, the exact answer {}; \
         at φ = π Eq. 25 says {}, the exact answer {}.",
        num(l3, 6),
        says(&c.phi0.seed),
        says(&c.phi0.exact),
        says(&c.phipi.seed),
        says(&c.phipi.exact)
    );
    let verdict_block = if says(&c.phi0.seed) != says(&c.phi0.exact)
        || says(&c.phipi.seed) != says(&c.phipi.exact)
    {
        Block::Note(verdict)
    } else {
        Block::Para(verdict)
    };
    let phi_title = format!("l3 against φ — {design}");
    let reach_phis: Vec<f64> = REACH_PHIS.iter().map(|d| d.to_radians()).collect();
    let mut blocks = vec![
        Block::Para(
            "The report turns its test into ranges of the grasp radius l3: Eq. 20 at any φ, \
             Eq. 24 at φ = 0 (\"least non-empty workspace\") and Eq. 25 at φ = π (\"maximum \
             orientation range\"). Beside them, the exact ranges (closed form of the symmetric \
             hand: with ρ the circumradius of C1C2C3, R = l1 + l2 and r = |l1 − l2|, the \
             workspace is non-empty iff ρ ≤ R and max(ρ, √(R² − 3ρR + 3ρ²)) ≥ r; the \
             report's test is r ≤ ρ ≤ R)."
                .to_owned(),
        ),
        Block::Table(table),
        verdict_block,
        Block::Figure(Figure {
            file: "chart-phi.svg".to_owned(),
            svg: phi_chart_svg_with(s.base_side, s.l1, s.l2, &phi_title, &ids("chart-phi")),
            caption: "l3 against φ: filled, the exact set with a non-empty workspace; hatched, \
                      the report's Eq. 20 set; dashed red, what the exact set has beyond the \
                      report's."
                .to_owned(),
        }),
    ];
    for (axis, file) in [
        (ReachAxis::Sum, "chart-reach.svg"),
        (ReachAxis::Difference, "chart-difference.svg"),
    ] {
        let title = format!(
            "l3 against {} — the report's {} curves, L = {}",
            axis.label(),
            axis.equation(),
            num(s.base_side, 6)
        );
        blocks.push(Block::Figure(Figure {
            file: file.to_owned(),
            svg: reach_chart_svg_with(
                s.base_side,
                &reach_phis,
                axis,
                Some([s.l1, s.l2]),
                &title,
                &ids(file.trim_end_matches(".svg")),
            ),
            caption: format!(
                "The report's {} hyperbolas in the (l3, {}) plane, one per φ = {}°; this \
                 design's {} marked.",
                axis.equation(),
                axis.label(),
                REACH_PHIS
                    .iter()
                    .map(|d| num(*d, 3))
                    .collect::<Vec<_>>()
                    .join(", "),
                axis.label()
            ),
        }));
    }
    blocks.push(Block::Note(EQ19A_TYPO.to_owned()));
    Ok(Section { id, title, blocks })
}

fn survey_tables(surveys: &[CriterionSurvey]) -> (Table, Table) {
    let mut counts = Table::new(
        Some("The report's criteria against the exact answer over a grid of designs"),
        &[
            "criterion",
            "φ",
            "designs",
            "agree",
            "called infeasible, workspace not empty",
            "called feasible, workspace empty",
        ],
    );
    let mut worst = Table::new(
        Some("The largest workspaces the report's criteria call infeasible"),
        &["criterion", "l1", "l2", "l3", "φ", "exact area"],
    );
    for s in surveys {
        let phis = match s.phi_deg.as_slice() {
            [one] => format!("{}°", num(*one, 3)),
            [first, second, .., last] => format!(
                "{}° to {}° by {}°",
                num(*first, 3),
                num(*last, 3),
                num(second - first, 3)
            ),
            _ => String::new(),
        };
        counts.push_cells(vec![
            Cell::plain(s.criterion),
            Cell::plain(phis),
            Cell::plain(s.designs.to_string()),
            Cell::plain(s.agree.to_string()),
            Cell::marked(s.missed_by_report.to_string(), s.missed_by_report > 0),
            Cell::marked(
                s.wrongly_admitted_by_report.to_string(),
                s.wrongly_admitted_by_report > 0,
            ),
        ]);
        for c in &s.worst {
            worst.push(vec![
                s.criterion.to_owned(),
                num(c.l1, 6),
                num(c.l2, 6),
                num(c.l3, 6),
                format!("{}°", num(c.phi_deg, 3)),
                num(c.area, 6),
            ]);
        }
    }
    (counts, worst)
}

/// The design question of "Choosing the dimensions": the palm from 0.5 to 2, `l1 + l2 = 1`, the
/// object's circumradius 0.3.
const DESIGN_SPACE: handsynth_design::DesignSpace = handsynth_design::DesignSpace {
    base_side: handsynth_design::Dimension::Between(0.5, 2.0),
    l1: handsynth_design::Dimension::Between(0.1, 0.9),
    l2: handsynth_design::Dimension::Between(0.1, 0.9),
    grasp_radius: handsynth_design::Dimension::Fixed(0.3),
    total_length: Some(1.0),
};

/// The section's optimiser: fewer starts and a smaller atlas than `optimize`'s defaults, so that
/// the page is built in seconds (every start agrees on this smooth problem).
const DESIGN_SETTINGS: handsynth_design::Settings = handsynth_design::Settings {
    seed: 1,
    starts: 4,
    max_iterations: 300,
    atlas_designs: 256,
};

fn dimensions_section() -> Result<Section> {
    use handsynth_design::{Metric, Objective, optimize};
    let never = std::sync::atomic::AtomicBool::new(false);
    let objective = |range: Option<(f64, f64)>| Objective {
        metric: Metric::Volume,
        phi: 0.0,
        phi_range: range,
        actuated: handsynth_actuation::Actuated::Base,
    };
    let near = Some((-30f64.to_radians(), 30f64.to_radians()));
    let mut table = Table::new(
        Some(
            "The symmetric hand's best dimensions for the pose-space volume ∫ area(φ) dφ, l1 + l2 = 1, l3 = 0.3, L from 0.5 to 2",
        ),
        &[
            "φ over",
            "L",
            "l1",
            "l2",
            "l2/l1",
            "palm circumradius L/√3",
            "volume",
            "atlas's best",
            "starts agreeing",
            "evaluations",
        ],
    );
    let mut found = Vec::new();
    for (label, range) in [("±30°", near), ("a full turn", None)] {
        let o = optimize(
            &DESIGN_SPACE,
            &objective(range),
            &DESIGN_SETTINGS,
            &|_| {},
            &never,
        )
        .map_err(bad)?;
        let agree = o
            .runs
            .iter()
            .filter(|r| (r.value - o.value).abs() <= 1e-6 * o.value)
            .count();
        table.push(vec![
            label.to_owned(),
            num(o.base_side, 4),
            num(o.l1, 4),
            num(o.l2, 4),
            num(o.l2 / o.l1, 4),
            num(o.base_side / 3f64.sqrt(), 4),
            num(o.value, 6),
            num(o.atlas.value, 6),
            format!("{agree} of {}", o.runs.len()),
            o.evaluations.to_string(),
        ]);
        found.push(o);
    }
    let near_best = &found[0];
    let runs: Vec<Vec<f64>> = near_best.runs.iter().map(|r| r.history.clone()).collect();
    let blocks = vec![
        Block::Para(
            "An atlas over (l1, l2) always puts its best design at the longest links: the \
             workspace grows with reach. What a designer trades is the split of a given finger \
             length between the links, and the palm against the object. So: fix l1 + l2 = 1 and \
             the object's circumradius l3 = 0.3, let the palm's side L run from 0.5 to 2, and \
             maximise the volume of the pose space, the workspace's area integrated over the \
             orientations φ (Simpson's rule on 2° steps of the exact area), by Nelder–Mead from \
             seeded starts and the best cell of an atlas (handsynth optimize)."
                .to_owned(),
        ),
        Block::Table(table),
        Block::Figure(Figure {
            file: "dimensions.svg".to_owned(),
            svg: handsynth_render::convergence_svg(
                &runs,
                near_best.atlas.value,
                "Optimising the pose-space volume over ±30° — l1 + l2 = 1, l3 = 0.3, L from 0.5 to 2",
                "pose-space volume ∫ area dφ",
            ),
            caption: "Each start's best volume so far against its evaluations; the atlas's best \
                      cell dashed"
                .to_owned(),
        }),
        Block::List(vec![
            (
                "Equal links win, whatever the range: for a fixed l1 + l2 a finger's annulus has \
                 area π((l1 + l2)² − (l1 − l2)²) = 4π·l1·l2, greatest at l1 = l2, and the \
                 optimiser lands there from every start."
                    .to_owned(),
                false,
            ),
            (
                format!(
                    "For orientations near the grasp's own (±30°) the best palm is L = {}: its \
                     circumradius {} is just under the object's 0.3, the palm whose triangle \
                     matches the grasp triangle, so that at φ = 0 the three annuli coincide.",
                    num(near_best.base_side, 4),
                    num(near_best.base_side / 3f64.sqrt(), 4)
                ),
                false,
            ),
            (
                format!(
                    "Over a full turn the smallest palm allowed wins (L = {}): as the palm \
                     shrinks to a point the annuli's centres run on one circle and the area is \
                     the same at every φ. The planar model has no bodies — it lets the fingers \
                     pass through each other and the object — so this is the model's optimum, not \
                     a design: a palm smaller than the object needs the bodies (joint limits and \
                     the object's outline, above) to be judged.",
                    num(found[1].base_side, 4)
                ),
                true,
            ),
        ]),
        Block::Heading("Against the literature".to_owned()),
        Block::Para(
            "Borràs and Dollar (Dimensional synthesis of three-fingered robot hands for maximal \
             precision manipulation workspace, IJRR 34(14), 2015, 1731–1746) optimise the \
             workspace of a spatial tripod grasp over nine parameters of hand and object, and \
             find the distal link best at 1 to 1.2 times the proximal, the fingers and contacts \
             symmetric, and the palm's radius about half a finger length larger than the \
             object's. The planar model agrees on the links (a ratio of 1, the lower end of \
             theirs) and on symmetry (the symmetric hand is where the optimum lies here by \
             construction). It disagrees on the palm: here the palm's circumradius matches the \
             object's. The difference is the geometry, not the method: in their hand each \
             finger moves in a plane through the palm's axis and reaches up and in to an object \
             held above the palm, so a palm wider than the object gives the fingers room to \
             move it; in the report's planar hand the fingers lie in the object's plane, and \
             the workspace is largest where the three annuli nearly coincide."
                .to_owned(),
        ),
    ];
    Ok(Section {
        id: "dimensions",
        title: "Choosing the dimensions".to_owned(),
        blocks,
    })
}

fn counterexamples_section(grid: &SurveyGrid, surveys: &[CriterionSurvey]) -> Result<Section> {
    let s = counterexample_hand();
    let hand: PlanarHand = s.hand().map_err(bad)?;
    let w = constant_orientation(&hand, 0.0).map_err(bad)?;
    let k = s.base_side / 3f64.sqrt();
    let diff = (s.l1 - s.l2).abs();
    let eq24 = in_any(&report_eq24(s.base_side, s.l1, s.l2), s.grasp_radius);
    let eq20 = report_eq20_holds(&s, 0.0);
    let label = format!(
        "L = 1, l1 = {}, l2 = {}, l3 = 1/√3 + 0.1 = {}",
        num(s.l1, 6),
        num(s.l2, 6),
        num(s.grasp_radius, 6)
    );
    let (counts, worst) = survey_tables(surveys);
    let e24 = SymmetricHand {
        base_side: 1.0,
        l1: 0.6,
        l2: 0.4,
        grasp_radius: 1.0 / 3f64.sqrt(),
    };
    let w24 = constant_orientation(&e24.hand().map_err(bad)?, 0.0).map_err(bad)?;
    let blocks = vec![
        Block::Heading(format!(
            "A design the report calls infeasible: {label}, φ = 0"
        )),
        Block::Note(format!(
            "The report's Eq. 23a asks l3 ≤ L/√3 − |l1 − l2| = {} or l3 ≥ L/√3 + |l1 − l2| = {}; \
             l3 = {} is neither, so Eq. 23a (and Eq. 24) call the design infeasible{}. The \
             arc-region engine finds the three annuli sharing a {} of area {}.",
            num(k - diff, 6),
            num(k + diff, 6),
            num(s.grasp_radius, 6),
            if eq24 || eq20 {
                " — but this build's reading of them admits it: please report this"
            } else {
                ", and so does the Eq. 20 test"
            },
            outcome_words(w.outcome),
            num(w.region.area, 6)
        )),
        Block::Figure(Figure {
            file: "counterexample.svg".to_owned(),
            svg: workspace_svg_with(
                &hand,
                &w,
                &format!("Workspace of P at φ = 0° — the report's symmetric hand, {label}"),
                &ids("counterexample"),
            ),
            caption: format!(
                "{label}, φ = 0: the workspace the report's Eq. 23a says cannot exist (area {})",
                num(w.region.area, 6)
            ),
        }),
        Block::Heading("How often the criteria are wrong".to_owned()),
        Block::Para(format!(
            "Every symmetric design with L = 1, l1 and l2 in {s}..{m} and l3 in 0..{a} by steps \
             of {s}, judged by the report's criterion and by the exact closed form; the \
             largest misses measured by the arc-region engine. The criteria are sufficient: \
             they never admit an empty workspace, but they reject many that are not.",
            s = num(grid.step, 6),
            m = num(grid.max_link, 6),
            a = num(grid.max_grasp, 6)
        )),
        Block::Table(counts),
        Block::Table(worst),
        Block::Heading("Eq. 24c".to_owned()),
        Block::Note(format!(
            "{EQ24C_NOTE} For L = 1, l1 = 0.6, l2 = 0.4, l3 = 1/√3 the engine finds a {} of \
             area {} (4π·l1·l2 = {}).",
            outcome_words(w24.outcome),
            num(w24.region.area, 9),
            num(4.0 * std::f64::consts::PI * e24.l1 * e24.l2, 9)
        )),
    ];
    Ok(Section {
        id: "counterexamples",
        title: "Counterexamples to the report's workspace criteria".to_owned(),
        blocks,
    })
}

fn conclusions(check: &paper::PaperCheck, surveys: &[CriterionSurvey]) -> Section {
    let mut items = Vec::new();
    for t in &check.tables {
        let n = t.differences.len();
        items.push(if n == 0 {
            (
                format!(
                    "Table {}: all {} cells are what the conditions give.",
                    t.table,
                    t.cells.len()
                ),
                false,
            )
        } else {
            let missing = t
                .differences
                .iter()
                .filter(|d| d.kind == DifferenceKind::MissingFromPaper)
                .count();
            (
                format!(
                    "Table {}: {} of its {} cells differ — admissible structures missing from \
                     it: {missing}; printed structures not admissible where they stand: {}.",
                    t.table,
                    t.cells.iter().filter(|c| !c.agrees()).count(),
                    t.cells.len(),
                    n - missing
                ),
                true,
            )
        });
    }
    if !check.inconsistencies.is_empty() {
        items.push((
            format!(
                "Structures on which the report's tables disagree with each other: {}.",
                check.inconsistencies.len()
            ),
            true,
        ));
    }
    for sv in surveys {
        items.push((
            format!(
                "{}: of {} designs it calls {} infeasible whose workspace is not empty, and \
                 {} feasible whose workspace is empty.",
                sv.criterion, sv.designs, sv.missed_by_report, sv.wrongly_admitted_by_report
            ),
            sv.missed_by_report > 0 || sv.wrongly_admitted_by_report > 0,
        ));
    }
    let differences = check.differences().count();
    let sufficient = surveys.iter().all(|s| s.wrongly_admitted_by_report == 0);
    let verdict = format!(
        "So the synthesis stands{}, and the workspace criteria are {}",
        if differences == 0 {
            String::new()
        } else {
            format!(" once the {differences} differences above are corrected")
        },
        if sufficient {
            "sufficient conditions, not necessary ones: a designer who trusts them rejects \
             good designs, never accepts bad ones."
        } else {
            "not even sufficient on this grid: see the counts above."
        }
    );
    Section {
        id: "conclusions",
        title: "Conclusions, recomputed".to_owned(),
        blocks: vec![
            Block::Para(
                "The report concludes that its constraints enumerate the admissible hands \
                 within 3 ≤ F ≤ 6 and 3 ≤ n ≤ 6, and that its Eq. 24–25 are what the object \
                 size must fulfil for a non-empty workspace. Recomputed:"
                    .to_owned(),
            ),
            Block::List(items),
            Block::Para(verdict),
        ],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The real-hands section's closing paragraph states which hands are admitted and the
    /// counts; it is prose, so the facts it states are held to the catalogue here.
    #[test]
    fn the_real_hands_prose_is_the_catalogues() {
        let answer = handsynth_commands::hands().expect("the catalogue");
        let admitted: Vec<&str> = answer
            .hands
            .iter()
            .filter(|h| h.admissible)
            .map(|h| h.name.as_str())
            .collect();
        assert_eq!(admitted, ["stanford-jpl", "barrett-bh8", "trifinger"]);
        let rejected_f: Vec<i64> = answer
            .hands
            .iter()
            .filter(|h| !h.admissible)
            .map(|h| h.mobility)
            .collect();
        assert_eq!(
            (rejected_f.iter().min(), rejected_f.iter().max()),
            (Some(&10), Some(&13))
        );
        for h in answer.hands.iter().filter(|h| !h.admissible) {
            assert!(
                h.violations.iter().any(|v| v.starts_with("Eq. 9 (finger")),
                "{}",
                h.name
            );
        }
        let coupled = |name: &str| {
            let h = answer
                .hands
                .iter()
                .find(|h| h.name == name)
                .expect("catalogued");
            (h.mobility, h.coupled_mobility)
        };
        assert_eq!((coupled("dlr-ii").1, coupled("barrett-bh8")), (7, (5, 1)));
        let section = real_hands_section().expect("the section");
        assert_eq!(section.id, "real-hands");
    }
}
