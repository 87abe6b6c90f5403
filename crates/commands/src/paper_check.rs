//! `paper-check`: the report's Tables 2-4 beside the computed ones.

use handsynth_synthesis::paper::{self, CellComparison, Difference, TableCheck};

use handsynth_workspace::criteria::{CriterionSurvey, EQ19A_TYPO, EQ24C_NOTE, SurveyGrid, survey};
use handsynth_workspace::{Outcome, SymmetricHand, constant_orientation};

use crate::Format;
use crate::error::Result;
use crate::generic;
use crate::options::CommandSpec;
use crate::table::{Table, json_sorted, list, num, tuple, wrap_after};
use handsynth_screw::{GenericReport, Nearest, Options};
use handsynth_synthesis::{Finger, Query, Space, enumerate};
use serde::Serialize;

/// The generic check over one of the report's ranges.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
struct RangeCheck {
    space: &'static str,
    mixed: bool,
    structures: usize,
    agree: usize,
    redraws: u32,
    matrix: Nearest,
    projection: Nearest,
}

/// The generic half: every admissible structure of the report's ranges (spatial and planar,
/// uniform and mixed contacts), one random instance each, and an inadmissible hand for
/// contrast.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
struct GenericCheck {
    seed: u64,
    trials: u32,
    ranges: Vec<RangeCheck>,
    all_agree: bool,
    /// (1,1,6) with point contacts with friction: Davies fails, the geometry shows how.
    contrast: GenericReport,
}

fn generic_check(cancel: &crate::Cancel) -> Result<GenericCheck> {
    // One instance a structure: 16 779 structures, and a draw is generic with probability 1.
    let options: Options = generic::options(1, 1);
    let mut ranges = Vec::new();
    for space in [Space::Spatial, Space::Planar] {
        for mixed in [false, true] {
            let query = Query {
                mixed,
                ..Query::report(space)
            };
            cancel.check()?;
            let structures = enumerate(&query)?;
            let fingers: Vec<&[Finger]> = structures.iter().map(|s| s.fingers.as_slice()).collect();
            let reports = generic::check_all(space, &fingers, &options, cancel)?;
            let (agree, redraws, matrix, projection) = generic::summary(&reports);
            ranges.push(RangeCheck {
                space: space.name(),
                mixed,
                structures: reports.len(),
                agree,
                redraws,
                matrix,
                projection,
            });
        }
    }
    let all_agree = ranges.iter().all(|r| r.agree == r.structures);
    let model =
        handsynth_screw::model_fingers(Space::Spatial, &[1, 1, 6].map(|n| Finger::new(n, 3)))?;
    let contrast = generic::check(Space::Spatial, &model, &[], &generic::options(1, 3))?;
    Ok(GenericCheck {
        seed: options.seed,
        trials: options.trials,
        ranges,
        all_agree,
        contrast,
    })
}

fn generic_table(check: &GenericCheck) -> Table {
    let mut t = Table::new(&[
        "space",
        "contacts",
        "structures",
        "agree",
        "redraws",
        "σ kept",
        "σ dropped",
        "proj. σ kept",
    ]);
    for r in &check.ranges {
        t.push(vec![
            r.space.to_owned(),
            if r.mixed { "mixed" } else { "uniform" }.to_owned(),
            r.structures.to_string(),
            r.agree.to_string(),
            r.redraws.to_string(),
            generic::sigma(r.matrix.smallest_kept),
            generic::sigma(r.matrix.largest_dropped),
            generic::sigma(r.projection.smallest_kept),
        ]);
    }
    t
}

/// The verdict and the contrast, after the table.
fn generic_verdict(check: &GenericCheck) -> String {
    let total: usize = check.ranges.iter().map(|r| r.structures).sum();
    let agree: usize = check.ranges.iter().map(|r| r.agree).sum();
    let mut out = if check.all_agree {
        generic::wrap_words(
            "",
            &format!(
                "All {total} admissible structures agree: total = object = F, internal \
                 mobility 0."
            ),
        )
    } else {
        generic::wrap_words(
            "",
            &format!(
                "{} of {total} admissible structures do NOT agree.",
                total - agree
            ),
        )
    };
    let c = &check.contrast;
    out.push_str(&generic::wrap_words(
        "",
        &format!(
            "For contrast, the inadmissible (1,1,6) with point contacts with friction \
             (Davies fails): Grübler F = {}, generic total {}, object {}, internal {}.",
            c.grubler, c.total, c.object, c.internal
        ),
    ));
    for reason in &c.reasons {
        out.push_str(&generic::wrap_words("  - ", reason));
    }
    out
}

fn generic_text(check: &GenericCheck) -> String {
    let mut out = generic::wrap_words(
        "",
        &format!(
            "The report's ranges on generic geometry (screw theory: every admissible structure \
             of F 3..6, n 3..6, every f of Table 1; {} random instance each, seed {}):",
            check.trials, check.seed
        ),
    );
    out.push('\n');
    out.push_str(&generic_table(check).to_text());
    out.push_str(
        "(σ: the smallest singular value kept and the largest dropped, relative to the\n\
         largest, over all structures; proj.: of the null space projected on the object.)\n",
    );
    out.push_str(&generic_verdict(check));
    out.push_str(&generic::threshold_text(&check.contrast.tolerance));
    out
}

fn tuples(list: &[Vec<u32>]) -> Vec<String> {
    list.iter().map(|j| tuple(j)).collect()
}

fn cell_label(c: &CellComparison) -> String {
    format!(
        "{} {} {}",
        c.cell.mobility, c.cell.fingers, c.cell.contact_dof
    )
}

/// A table in the report's layout: `=` where the report and the computation agree, otherwise
/// both, one under the other.
fn table_text(t: &TableCheck) -> String {
    let mut out = format!(
        "Table {}. {}\n  F n f     (= report and computation agree; ≠ they differ)\n",
        t.table, t.title
    );
    for c in &t.cells {
        let label = cell_label(c);
        if c.agrees() {
            out.push_str(&wrap_after(
                &format!("  {label}  =  "),
                &tuples(&c.paper),
                ", ",
            ));
        } else {
            let none = || vec!["(none)".to_owned()];
            let paper = if c.paper.is_empty() {
                none()
            } else {
                tuples(&c.paper)
            };
            let computed = if c.computed.is_empty() {
                none()
            } else {
                tuples(&c.computed)
            };
            out.push_str(&wrap_after(
                &format!("  {label}  ≠  report:   "),
                &paper,
                ", ",
            ));
            out.push_str(&wrap_after(
                &format!("  {}     computed: ", " ".repeat(label.len())),
                &computed,
                ", ",
            ));
        }
    }
    out
}

/// A difference as text: its one wording, wrapped to the text width.
fn difference_text(d: &Difference) -> String {
    generic::wrap_words("  - ", &d.to_string())
}

fn differences_table(check: &paper::PaperCheck) -> Table {
    let mut table = Table::new(&[
        "table",
        "mobility",
        "fingers",
        "contact_dof",
        "joints",
        "kind",
        "reason",
    ]);
    for d in check.differences() {
        table.push(vec![
            d.table.to_string(),
            d.mobility.to_string(),
            d.fingers.to_string(),
            d.contact_dof.to_string(),
            list(&d.joints),
            d.kind.name().to_owned(),
            d.full_reason(),
        ]);
    }
    table
}

fn inconsistencies_table(check: &paper::PaperCheck) -> Table {
    let mut table = Table::new(&[
        "listed_in",
        "absent_from",
        "mobility",
        "fingers",
        "contact_dof",
        "joints",
    ]);
    for i in &check.inconsistencies {
        table.push(vec![
            i.listed_in.to_string(),
            i.absent_from.to_string(),
            i.cell.mobility.to_string(),
            i.cell.fingers.to_string(),
            i.cell.contact_dof.to_string(),
            list(&i.joints),
        ]);
    }
    table
}

fn comparison_table(t: &TableCheck) -> Table {
    let mut table = Table::new(&["F", "n", "f", "report", "computed", "agree"]);
    for c in &t.cells {
        table.push(vec![
            c.cell.mobility.to_string(),
            c.cell.fingers.to_string(),
            c.cell.contact_dof.to_string(),
            tuples(&c.paper).join(", "),
            tuples(&c.computed).join(", "),
            if c.agrees() { "yes" } else { "NO" }.to_owned(),
        ]);
    }
    table
}

/// The workspace half: the report's criteria over a grid, and its Eq. 24c claim tried.
#[derive(Debug, Clone)]
struct WorkspaceCheck {
    grid: SurveyGrid,
    surveys: Vec<CriterionSurvey>,
    /// Eq. 24c's design L = 1, l1 = 0.6, l2 = 0.4, l3 = 1/√3, φ = 0: the engine's outcome and area.
    eq24c: (SymmetricHand, Outcome, f64),
}

fn workspace_check() -> Result<WorkspaceCheck> {
    let grid = SurveyGrid::default();
    let s = SymmetricHand {
        base_side: 1.0,
        l1: 0.6,
        l2: 0.4,
        grasp_radius: 1.0 / 3f64.sqrt(),
    };
    let internal =
        |e: handsynth_workspace::HandError| crate::Error::internal("Eq. 24c's design", e);
    let w = constant_orientation(&s.hand().map_err(internal)?, 0.0).map_err(internal)?;
    Ok(WorkspaceCheck {
        grid,
        surveys: survey(&grid),
        eq24c: (s, w.outcome, w.region.area),
    })
}

fn survey_table(check: &WorkspaceCheck) -> Table {
    let mut t = Table::new(&[
        "criterion",
        "φ (deg)",
        "designs",
        "agree",
        "missed",
        "wrongly admitted",
    ]);
    for s in &check.surveys {
        t.push(vec![
            s.criterion.to_owned(),
            phi_list(&s.phi_deg),
            s.designs.to_string(),
            s.agree.to_string(),
            s.missed_by_report.to_string(),
            s.wrongly_admitted_by_report.to_string(),
        ]);
    }
    t
}

/// `0` or `0..180 by 30`.
fn phi_list(phis: &[f64]) -> String {
    match phis {
        [one] => num(*one, 3),
        [first, second, .., last] => format!(
            "{}..{} by {}",
            num(*first, 3),
            num(*last, 3),
            num(second - first, 3)
        ),
        _ => phis
            .iter()
            .map(|p| num(*p, 3))
            .collect::<Vec<_>>()
            .join(","),
    }
}

fn worst_table(check: &WorkspaceCheck) -> Table {
    let mut t = Table::new(&["criterion", "l1", "l2", "l3", "φ (deg)", "exact area"]);
    for s in &check.surveys {
        for c in &s.worst {
            t.push(vec![
                s.criterion.to_owned(),
                num(c.l1, 6),
                num(c.l2, 6),
                num(c.l3, 6),
                num(c.phi_deg, 3),
                num(c.area, 6),
            ]);
        }
    }
    t
}

fn workspace_text(check: &WorkspaceCheck) -> String {
    let g = &check.grid;
    let mut out = format!(
        "The report's workspace criteria against the exact answer\n\
         (symmetric hand, L = 1; l1, l2 in {s}..{m}, l3 in 0..{a}, step {s}):\n\n",
        s = num(g.step, 6),
        m = num(g.max_link, 6),
        a = num(g.max_grasp, 6)
    );
    out.push_str(&survey_table(check).to_text());
    out.push_str(
        "(missed: the report's criterion says empty, the workspace is not; wrongly\n\
         admitted: the reverse.)\n",
    );
    out.push_str(
        "
The largest workspaces the report's criteria call infeasible:
",
    );
    out.push_str(&worst_table(check).to_text());
    let (s, outcome, area) = &check.eq24c;
    let words = |t: &str| t.split(' ').map(str::to_owned).collect::<Vec<_>>();
    out.push('\n');
    out.push_str(&wrap_after("Eq. 24c: ", &words(EQ24C_NOTE), " "));
    out.push_str(&format!(
        "  For L = 1, l1 = {}, l2 = {}, l3 = 1/√3: the engine finds a {} of area
  {} (4π·l1·l2 = {}).
",
        s.l1,
        s.l2,
        match outcome {
            Outcome::Region => "region",
            Outcome::Point => "point",
            Outcome::Curve => "curve",
            Outcome::Empty => "nothing",
        },
        num(*area, 9),
        num(4.0 * std::f64::consts::PI * s.l1 * s.l2, 9)
    ));
    out.push_str(&wrap_after("Eq. 19a: ", &words(EQ19A_TYPO), " "));
    out
}

/// `paper-check` takes no options.
pub const PAPER_CHECK: CommandSpec = CommandSpec {
    name: "paper-check",
    about: "The report's Tables 2-4 beside the computed ones, and its workspace criteria against the exact answer.",
    groups: &[],
    takes_hand: false,
    draws: false,
    tabulates: false,
};

/// The report's tables, its ranges on generic geometry and its workspace criteria, each
/// beside the computation. Its JSON keys are in alphabetical order, as they have always been.
#[derive(Debug, Clone)]
pub struct PaperCheckAnswer {
    check: paper::PaperCheck,
    ws: WorkspaceCheck,
    screw: GenericCheck,
}

/// The JSON of [`PaperCheckAnswer`] (and its schema): the report's tables, its ranges on generic
/// geometry and its workspace criteria, each beside the computation.
#[derive(Serialize, utoipa::ToSchema)]
#[schema(as = PaperCheckAnswer)]
struct PaperCheckJson<'a> {
    differences: Vec<&'a Difference>,
    inconsistencies: &'a [paper::Inconsistency],
    tables: &'a [TableCheck],
    generic: &'a GenericCheck,
    workspace: WorkspaceJson<'a>,
}

/// The workspace half: the survey grid, each criterion against the exact answer over it,
/// Eq. 24c's design and Eq. 19a's misprint.
#[derive(Serialize, utoipa::ToSchema)]
#[schema(as = PaperCheckWorkspace)]
struct WorkspaceJson<'a> {
    grid: SurveyGrid,
    criteria: &'a [CriterionSurvey],
    eq24c: Eq24cJson,
    eq19a: &'static str,
}

/// Eq. 24c's design tried.
#[derive(Serialize, utoipa::ToSchema)]
#[schema(as = Eq24c)]
struct Eq24cJson {
    base_side: f64,
    l1: f64,
    l2: f64,
    l3: f64,
    outcome: Outcome,
    area: f64,
    note: &'static str,
}

/// The schema of [`PaperCheckAnswer`]'s JSON: [`PaperCheckJson`]'s, which its `Serialize` writes.
impl utoipa::PartialSchema for PaperCheckAnswer {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        <PaperCheckJson<'static> as utoipa::PartialSchema>::schema()
    }
}

impl utoipa::ToSchema for PaperCheckAnswer {
    fn name() -> std::borrow::Cow<'static, str> {
        <PaperCheckJson<'static> as utoipa::ToSchema>::name()
    }

    fn schemas(
        schemas: &mut Vec<(
            String,
            utoipa::openapi::RefOr<utoipa::openapi::schema::Schema>,
        )>,
    ) {
        <PaperCheckJson<'static> as utoipa::ToSchema>::schemas(schemas);
    }
}

impl Serialize for PaperCheckAnswer {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let (s, outcome, area) = self.ws.eq24c;
        PaperCheckJson {
            differences: self.check.differences().collect(),
            inconsistencies: &self.check.inconsistencies,
            tables: &self.check.tables,
            generic: &self.screw,
            workspace: WorkspaceJson {
                grid: self.ws.grid,
                criteria: &self.ws.surveys,
                eq24c: Eq24cJson {
                    base_side: s.base_side,
                    l1: s.l1,
                    l2: s.l2,
                    l3: s.grasp_radius,
                    outcome,
                    area,
                    note: EQ24C_NOTE,
                },
                eq19a: EQ19A_TYPO,
            },
        }
        .serialize(serializer)
    }
}

/// The report's tables and criteria against the computation.
pub fn paper_check() -> Result<PaperCheckAnswer> {
    paper_check_cancellable(&crate::Cancel::never())
}

/// [`paper_check`], stopping when `cancel` is set: between its checks, and between the four
/// ranges of the screw-theory check.
pub(crate) fn paper_check_cancellable(cancel: &crate::Cancel) -> Result<PaperCheckAnswer> {
    let check = paper::check_all();
    cancel.check()?;
    let ws = workspace_check()?;
    Ok(PaperCheckAnswer {
        check,
        ws,
        screw: generic_check(cancel)?,
    })
}

impl PaperCheckAnswer {
    /// The answer in `format`.
    pub fn render(&self, format: Format) -> Result<String> {
        let (check, ws, screw) = (&self.check, &self.ws, &self.screw);
        let n_diff = check.differences().count();
        Ok(match format {
            Format::Json => json_sorted(self)?,
            Format::Csv => differences_table(check).to_csv()?,
            Format::Md => {
                let mut out = String::from("# The report's tables against the computation\n\n");
                for t in &check.tables {
                    out.push_str(&format!(
                        "## Table {}. {}\n\n{}\n",
                        t.table,
                        t.title,
                        comparison_table(t).to_markdown()
                    ));
                }
                out.push_str(&format!(
                    "## Differences ({n_diff})\n\n{}\n",
                    differences_table(check).to_markdown()
                ));
                out.push_str(&format!(
                    "## The report's tables against each other ({})\n\n{}",
                    check.inconsistencies.len(),
                    inconsistencies_table(check).to_markdown()
                ));
                out.push_str(&format!(
                    "\n## The report's ranges on generic geometry\n\n{}\n{}",
                    generic_table(screw).to_markdown(),
                    generic_verdict(screw).replace('\n', "  \n")
                ));
                out.push_str(&format!(
                "\n## The report's workspace criteria against the exact answer\n\n{}\n\
                 Largest workspaces the criteria call infeasible:\n\n{}\n{EQ24C_NOTE}\n\n{EQ19A_TYPO}\n",
                survey_table(ws).to_markdown(),
                worst_table(ws).to_markdown()
            ));
                out
            }
            Format::Tex => {
                let mut out = String::new();
                for t in &check.tables {
                    out.push_str(&format!(
                        "% Table {}. {}\n{}\n",
                        t.table,
                        t.title,
                        comparison_table(t).to_tex()
                    ));
                }
                out.push_str(&format!(
                    "% Differences\n{}\n",
                    differences_table(check).to_tex()
                ));
                out.push_str(&format!(
                    "% The report's tables against each other\n{}",
                    inconsistencies_table(check).to_tex()
                ));
                out.push_str(&format!(
                    "% The report's ranges on generic geometry\n{}",
                    generic_table(screw).to_tex()
                ));
                out.push_str(&format!(
                    "% The report's workspace criteria against the exact answer\n{}",
                    survey_table(ws).to_tex()
                ));
                out
            }
            Format::Text => {
                let mut out = String::from(
                    "The report's Tables 2-4 beside the enumeration (spatial, uniform contacts)\n\n",
                );
                for t in &check.tables {
                    out.push_str(&table_text(t));
                    out.push('\n');
                }
                out.push_str(&format!("Differences from the computation ({n_diff}):\n"));
                for d in check.differences() {
                    out.push_str(&difference_text(d));
                }
                out.push_str(&format!(
                    "\nThe report's tables against each other ({}):\n",
                    check.inconsistencies.len()
                ));
                for i in &check.inconsistencies {
                    out.push_str(&format!(
                        "  F={} n={} f={}  {}  listed in Table {}, absent from Table {}\n",
                        i.cell.mobility,
                        i.cell.fingers,
                        i.cell.contact_dof,
                        tuple(&i.joints),
                        i.listed_in,
                        i.absent_from
                    ));
                }
                out.push('\n');
                out.push_str(&generic_text(screw));
                out.push('\n');
                out.push_str(&workspace_text(ws));
                out
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The screw-theory check, most of paper-check's work on the web, stops partway when
    /// cancelled partway (it checks before every structure).
    #[test]
    fn the_generic_check_stops_when_cancelled_while_it_runs() {
        let cancel = crate::Cancel::new();
        let remote = cancel.clone();
        let stopper = std::thread::spawn(move || {
            std::thread::sleep(std::time::Duration::from_millis(50));
            remote.cancel();
        });
        let started = std::time::Instant::now();
        let e = generic_check(&cancel).expect_err("stopped partway");
        assert_eq!(e.message(), crate::Cancel::STOPPED);
        assert!(started.elapsed() < std::time::Duration::from_secs(2));
        stopper.join().expect("the stopper");
    }
}
