//! `synthesize`: every admissible structure, or the counts per cell.

use handsynth_screw::{GenericReport, Options};
use handsynth_synthesis::{
    CellCount, Finger, IntRange, Query, Space, Structure, closed_form, count, enumerate,
    explanation, for_each_structure,
};
use serde::Serialize;

use crate::error::{Result, bad, bad_value};
use crate::generic;
use crate::limits::{LIMIT_OPTIONS, LimitOptions, contact_dof, limits, space};
use crate::options::{CommandSpec, OptionSpec, Query as OptionQuery, ValueKind};
use crate::table::{
    Table, json_sorted, list, markdown_text, space_label, tex_comment, tuple, wrap_after,
};
use crate::values::{parse_range, parse_seed, parse_trials};
use crate::{Cancel, Format};

/// The options of `synthesize`.
const SYNTHESIZE_OWN: [OptionSpec; 8] = [
    OptionSpec::new(
        "contact-dof",
        ValueKind::Range,
        "Contact freedoms f to consider: N or A..B (default: every f of Table 1).",
    )
    .with_example("3"),
    OptionSpec::new(
        "contact",
        ValueKind::Name,
        "Only this contact type, by its Table 1 name (see `handsynth contacts`).",
    ),
    OptionSpec::new(
        "mixed",
        ValueKind::Flag,
        "Let the fingers of one hand have different contacts (structures are multisets of (contact DOF, joints) pairs).",
    ),
    OptionSpec::new(
        "count",
        ValueKind::Flag,
        "Count the structures of each (F, n, f) cell instead of listing them.",
    ),
    OptionSpec::new(
        "explain",
        ValueKind::Flag,
        "State the closed form of the admissible set and its derivation, and check it live.",
    ),
    OptionSpec::new(
        "verify",
        ValueKind::Flag,
        "Check every structure listed with screw theory on random generic geometry (at most 20000 structures, and structures × trials at most 100000; not with --count).",
    ),
    OptionSpec::new(
        "trials",
        ValueKind::Count,
        "Random instances --verify draws for each structure, 1 to 1000 [default: 3]; only with --verify.",
    )
    .with_check(|t| parse_trials(t).map(drop)),
    OptionSpec::new(
        "seed",
        ValueKind::Seed,
        "Seed of --verify's random instances [default: 1]; only with --verify.",
    ),
];

/// `synthesize`: its options.
pub const SYNTHESIZE: CommandSpec = CommandSpec {
    name: "synthesize",
    about: "Enumerate every admissible hand structure. With no options: the report's Table 4.",
    groups: &[&SYNTHESIZE_OWN, &LIMIT_OPTIONS],
    takes_hand: false,
    draws: false,
    tabulates: false,
};

/// Which structures to list or count.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SynthesizeRequest {
    /// Contact freedoms to consider (default: every f of Table 1).
    pub contact_dof: Option<IntRange>,
    /// Only this contact type, by its Table 1 name.
    pub contact: Option<String>,
    /// Fingers of one hand may have different contacts.
    pub mixed: bool,
    /// Count the structures of each cell instead of listing them.
    pub count: bool,
    /// State the closed form and check it against the search.
    pub explain: bool,
    /// Check every structure by screw theory on generic geometry.
    pub verify: bool,
    /// Random instances of `verify` (default 3).
    pub trials: Option<u32>,
    /// Seed of `verify` (default 1).
    pub seed: Option<u64>,
    /// The bounds of admissibility.
    pub limits: LimitOptions,
}

impl SynthesizeRequest {
    /// The request a query describes.
    pub fn from_query(query: &OptionQuery) -> Result<SynthesizeRequest> {
        query.conflict("contact-dof", "contact")?;
        query.conflict("verify", "count")?;
        Ok(SynthesizeRequest {
            contact_dof: query.value("contact-dof", parse_range)?,
            contact: query.value("contact", |t| Ok(t.to_owned()))?,
            mixed: query.flag("mixed")?,
            count: query.flag("count")?,
            explain: query.flag("explain")?,
            verify: query.flag("verify")?,
            trials: query.value("trials", parse_trials)?,
            seed: query.value("seed", parse_seed)?,
            limits: LimitOptions::from_query(query)?,
        })
    }
}

/// JSON is rendered from the whole answer ([`SynthesizeAnswer::render`]), never by the
/// listing or the counts.
fn json_is_the_answers() -> crate::Error {
    crate::Error::Internal("JSON is rendered from the whole answer".to_owned())
}

/// The query that the options describe.
fn query(args: &SynthesizeRequest) -> Result<Query> {
    let space = space(args.limits.planar);
    let contact_dofs = match (&args.contact_dof, &args.contact) {
        (_, Some(name)) => IntRange::single(contact_dof(name, space)?),
        (Some(range), None) => {
            space
                .check_contact_dof(range.max())
                .map_err(|e| bad_value("--contact-dof", range, e))?;
            *range
        }
        (None, None) => IntRange::new("contact DOF", 0, space.max_contact_dof())?,
    };
    let query = Query {
        space,
        limits: limits(&args.limits)?,
        contact_dofs,
        mixed: args.mixed,
    };
    query.validate()?;
    Ok(query)
}

/// One line of the report's layout: a cell and what it holds.
struct Group<T> {
    mobility: u32,
    fingers: usize,
    dofs: Vec<u32>,
    items: Vec<T>,
}

fn group_structures(structures: &[StructureRow]) -> Vec<Group<Vec<u32>>> {
    let mut groups: Vec<Group<Vec<u32>>> = Vec::new();
    for s in structures {
        match groups.last_mut() {
            Some(g)
                if g.mobility == s.mobility
                    && g.fingers == s.fingers
                    && g.dofs == s.contact_dof =>
            {
                g.items.push(s.joints.clone());
            }
            _ => groups.push(Group {
                mobility: s.mobility,
                fingers: s.fingers,
                dofs: s.contact_dof.clone(),
                items: vec![s.joints.clone()],
            }),
        }
    }
    groups
}

/// How the contacts of a cell are shown: `f` for uniform contacts, the list for mixed ones.
fn dof_label(dofs: &[u32], mixed: bool) -> String {
    if mixed {
        list(dofs)
    } else {
        dofs.first().map_or_else(String::new, u32::to_string)
    }
}

/// The report's layout: F and n printed where they change, then f, then the cell's items.
fn grouped_text<T>(
    groups: &[Group<T>],
    mixed: bool,
    item: impl Fn(&T) -> String,
    heading: &str,
) -> String {
    let wf = groups
        .iter()
        .map(|g| g.mobility.to_string().len())
        .max()
        .unwrap_or(1)
        .max(1);
    let wn = groups
        .iter()
        .map(|g| g.fingers.to_string().len())
        .max()
        .unwrap_or(1)
        .max(1);
    let wd = groups
        .iter()
        .map(|g| dof_label(&g.dofs, mixed).len())
        .max()
        .unwrap_or(1)
        .max(1);
    let f_head = if mixed { "f per finger" } else { "f" };
    let wd = wd.max(f_head.len());
    let mut out = format!(" {:>wf$}  {:>wn$}  {:<wd$}  {heading}\n", "F", "n", f_head);
    let mut last: Option<(u32, usize)> = None;
    for g in groups {
        let f_col = if last.map(|l| l.0) == Some(g.mobility) {
            String::new()
        } else {
            g.mobility.to_string()
        };
        let n_col = if last == Some((g.mobility, g.fingers)) {
            String::new()
        } else {
            g.fingers.to_string()
        };
        if last.is_some() && last.map(|l| l.0) != Some(g.mobility) {
            out.push('\n');
        }
        last = Some((g.mobility, g.fingers));
        let prefix = format!(
            " {f_col:>wf$}  {n_col:>wn$}  {:<wd$}  ",
            dof_label(&g.dofs, mixed)
        );
        let items: Vec<String> = g.items.iter().map(&item).collect();
        out.push_str(&wrap_after(&prefix, &items, ", "));
    }
    out
}

fn describe(query: &Query) -> String {
    let l = &query.limits;
    let joints = match l.max_joints {
        Some(max) => format!("{} ≤ N_i ≤ {max}", l.min_joints),
        None => format!("N_i ≥ {}", l.min_joints),
    };
    let contacts = if query.mixed {
        "mixed contacts"
    } else {
        "uniform contacts"
    };
    let mut text = format!(
        "{}, {contacts}\nF {}, n {}, f {}, {joints}",
        space_label(query.space),
        l.mobility,
        l.fingers,
        query.contact_dofs
    );
    if *query == Query::report(Space::Spatial) {
        text.push_str("\n(the report's Table 4, recomputed)");
    }
    text
}

/// One admissible structure.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct StructureRow {
    /// Its mobility F.
    pub mobility: u32,
    /// Its number of fingers n.
    pub fingers: usize,
    /// Contact freedom of each finger.
    pub contact_dof: Vec<u32>,
    /// Joints of each finger, in the same order.
    pub joints: Vec<u32>,
    /// The screw-theory check, with `verify`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub generic: Option<GenericReport>,
}

/// The number of structures of one (F, n, f) cell.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct CountRow {
    /// The cell's mobility F.
    pub mobility: u32,
    /// Its number of fingers n.
    pub fingers: u32,
    /// Its contact freedoms.
    pub contact_dof: Vec<u32>,
    /// How many structures it holds.
    pub count: u64,
}

/// The admissible structures (or their counts per cell) of a query. Its JSON keys are in
/// alphabetical order, as they have always been.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct SynthesizeAnswer {
    /// `spatial` or `planar`.
    pub space: &'static str,
    /// Whether fingers may have different contacts.
    pub mixed: bool,
    /// Every structure, unless counted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub structures: Option<Vec<StructureRow>>,
    /// The count of each cell, when counted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cells: Option<Vec<CountRow>>,
    /// The number of structures.
    pub total: u64,
    /// The closed form and its check, with `explain`.
    pub explanation: Option<String>,
    #[serde(skip)]
    query: Query,
    #[serde(skip)]
    verify: Option<Options>,
}

/// The `--explain` text: the closed form, and whether it reproduces the search on this query.
fn explain(query: &Query, structures: &[Structure]) -> Result<String> {
    let from_formula = closed_form(query)?;
    let verdict = if from_formula == structures {
        format!(
            "Check: for this query the closed form gives the same {} structures as the\nsearch.\n",
            structures.len()
        )
    } else {
        format!(
            "Check FAILED: the closed form gives {} structures, the search {}.\nPlease report this.\n",
            from_formula.len(),
            structures.len()
        )
    };
    Ok(format!("{}\n{verdict}", explanation(query.space)))
}

/// Every admissible structure of the request, or the counts of its cells.
pub fn synthesize(args: &SynthesizeRequest) -> Result<SynthesizeAnswer> {
    synthesize_cancellable(args, &Cancel::never())
}

/// [`synthesize`], stopping when `cancel` is set: between the search, the check against the
/// closed form and the rendering, and every [`Cancel::EVERY`] structures of the listing.
pub(crate) fn synthesize_cancellable(
    args: &SynthesizeRequest,
    cancel: &Cancel,
) -> Result<SynthesizeAnswer> {
    if args.verify && args.count {
        return Err(bad("the argument '--verify' cannot be used with '--count'"));
    }
    let query = query(args)?;
    let verify = generic::options_if(args.verify, "--verify", args.seed, args.trials)?;
    // One search serves the listing and the explanation's check.
    let listed = if args.count {
        None
    } else {
        Some(enumerate(&query)?)
    };
    cancel.check()?;
    let explanation = if args.explain {
        let searched = match &listed {
            Some(structures) => std::borrow::Cow::Borrowed(structures),
            None => std::borrow::Cow::Owned(enumerate(&query)?),
        };
        cancel.check()?;
        Some(explain(&query, &searched)?)
    } else {
        None
    };
    cancel.check()?;
    let mut answer = SynthesizeAnswer {
        space: query.space.name(),
        mixed: query.mixed,
        structures: None,
        cells: None,
        total: 0,
        explanation,
        query,
        verify,
    };
    match listed {
        None => {
            let cells: Vec<CellCount> = count(&answer.query)?;
            answer.total = cells.iter().map(|c| c.count).sum();
            answer.cells = Some(
                cells
                    .into_iter()
                    .map(|c| CountRow {
                        mobility: c.mobility,
                        fingers: c.fingers,
                        contact_dof: c.contact_dofs,
                        count: c.count,
                    })
                    .collect(),
            );
        }
        Some(structures) => {
            let reports = match &answer.verify {
                Some(options) => Some(verify_all(&answer.query, &structures, options, cancel)?),
                None => None,
            };
            let mut generic_reports = reports.into_iter().flatten();
            let mut rows = Vec::with_capacity(structures.len());
            for (i, s) in structures.iter().enumerate() {
                if i % Cancel::EVERY == 0 {
                    cancel.check()?;
                }
                rows.push(StructureRow {
                    mobility: s.mobility,
                    fingers: s.fingers.len(),
                    contact_dof: s.contact_dofs(),
                    joints: s.joints(),
                    generic: generic_reports.next(),
                });
            }
            answer.total = rows.len() as u64;
            answer.structures = Some(rows);
        }
    }
    Ok(answer)
}

/// Bytes of one structure's row in the listing's JSON, less its separating comma: pretty JSON
/// (two spaces an indent level, the row at the third level), keys in alphabetical order:
///
/// ```text
///     {                        6 bytes with its newline
///       "contact_dof": [      23
///         0,                   9 + digits, + 1 for the comma of all but the last
///       ],                     9
///       "fingers": 3,         19 + digits
///       "joints": [           18
///         3,                   9 + digits (+ 1)
///       ],                     9
///       "mobility": 3         19 + digits
///     }                        6
/// ```
///
/// so 6 + 23 + 9 + 19 + 18 + 9 + 19 + 6 = 109 bytes, plus 9 + digits + 1 for each value of
/// the two lists (less one comma each), plus the digits of `F` and `n`.
fn row_json_bytes(mobility: u32, fingers: &[Finger]) -> u64 {
    const FIXED: u64 = 109;
    const PER_VALUE: u64 = 10;
    fn digits(v: u64) -> u64 {
        u64::from(v.checked_ilog10().unwrap_or(0)) + 1
    }
    let n = fingers.len() as u64;
    let values: u64 = fingers
        .iter()
        .map(|f| digits(f.joints.into()) + digits(f.contact_dof.into()))
        .sum();
    FIXED + 2 * (PER_VALUE * n).saturating_sub(1) + values + digits(n) + digits(mobility.into())
}

/// A lower bound on the size of the JSON answer, from a search that lists nothing: the rows of
/// the structures it visits (0 with `count`, whose cells the ranges bound).
pub(crate) fn json_bytes_at_least(args: &SynthesizeRequest) -> Result<u64> {
    if args.count {
        return Ok(0);
    }
    let query = query(args)?;
    let mut bytes = 0u64;
    for_each_structure(&query, |mobility, fingers| {
        bytes = bytes.saturating_add(row_json_bytes(mobility, fingers));
    })?;
    Ok(bytes)
}

impl SynthesizeAnswer {
    /// The answer in `format`.
    pub fn render(&self, format: Format) -> Result<String> {
        let mut out = String::new();
        if let Some(text) = &self.explanation {
            match format {
                Format::Text => out.push_str(&format!("{text}\n")),
                Format::Md => out.push_str(&format!("{}\n", markdown_text(text))),
                Format::Tex => out.push_str(&tex_comment(text)),
                Format::Json | Format::Csv => {}
            }
        }
        if format == Format::Json {
            return json_sorted(self);
        }
        match (&self.cells, &self.structures) {
            (Some(cells), _) => out.push_str(&counts(&self.query, cells, self.total, format)?),
            (None, rows) => out.push_str(&listing(
                &self.query,
                rows.as_deref().unwrap_or_default(),
                format,
                self.verify.as_ref(),
            )?),
        }
        Ok(out)
    }
}

/// The generic check of every structure, refused before any work if there are too many.
fn verify_all(
    query: &Query,
    structures: &[Structure],
    options: &Options,
    cancel: &Cancel,
) -> Result<Vec<GenericReport>> {
    let n = structures.len();
    let checks = n as u64 * u64::from(options.trials);
    if n > generic::MAX_VERIFIED || checks > generic::MAX_VERIFIED_TRIALS {
        return Err(bad(format!(
            "--verify would check {n} structures × {} trials = {checks} instances: expected at \
             most {} structures and {} instances (narrow --mobility, --fingers or \
             --contact-dof, or lower --trials)",
            options.trials,
            generic::MAX_VERIFIED,
            generic::MAX_VERIFIED_TRIALS
        )));
    }
    let fingers: Vec<&[handsynth_synthesis::Finger]> =
        structures.iter().map(|s| s.fingers.as_slice()).collect();
    generic::check_all(query.space, &fingers, options, cancel)
}

/// The per-structure table of `--verify`, for text, Markdown and LaTeX.
fn verified_table(rows: &[StructureRow], mixed: bool) -> Table {
    let mut t = Table::new(&[
        "F", "n", "f", "joints", "total", "object", "internal", "agrees",
    ]);
    for r in rows {
        let Some(g) = &r.generic else { continue };
        t.push(vec![
            r.mobility.to_string(),
            r.fingers.to_string(),
            dof_label(&r.contact_dof, mixed),
            tuple(&r.joints),
            g.total.to_string(),
            g.object.to_string(),
            g.internal.to_string(),
            generic::yes_no(g.agrees),
        ]);
    }
    t
}

/// What `--verify` found, in a few lines.
fn verified_summary(reports: &[GenericReport], options: &Options) -> String {
    let (agree, redraws, matrix, projection) = generic::summary(reports);
    let n = reports.len();
    let verdict = if agree == n {
        format!("all {n} agree (total = object = F, internal 0)")
    } else {
        format!("{agree} of {n} agree, {} do NOT", n - agree)
    };
    let noun = if options.trials == 1 {
        "instance"
    } else {
        "instances"
    };
    let mut out = generic::wrap_words(
        "",
        &format!(
            "Generic check (screw theory, {} random {noun} each, seed {}): {verdict}; \
             {redraws} {}.",
            options.trials,
            options.seed,
            if redraws == 1 { "redraw" } else { "redraws" }
        ),
    );
    out.push_str(&generic::wrap_words(
        "",
        &format!(
            "Nearest singular values (relative): closure matrix {}; object-twist projection {}.",
            generic::nearest_text(&matrix),
            generic::nearest_text(&projection)
        ),
    ));
    out.push_str(&generic::threshold_text(&options.tolerance));
    out
}

fn listing(
    query: &Query,
    rows: &[StructureRow],
    format: Format,
    verify: Option<&Options>,
) -> Result<String> {
    let reports: Vec<GenericReport> = rows.iter().filter_map(|r| r.generic.clone()).collect();
    let verified_text = verify.map(|o| verified_summary(&reports, o));
    let mut headers = vec!["mobility", "fingers", "contact_dof", "joints"];
    if verify.is_some() {
        headers.extend([
            "generic_total",
            "generic_object",
            "generic_internal",
            "generic_agrees",
        ]);
    }
    let mut table = Table::new(&headers);
    for r in rows {
        let mut row = vec![
            r.mobility.to_string(),
            r.fingers.to_string(),
            list(&r.contact_dof),
            list(&r.joints),
        ];
        if let Some(g) = &r.generic {
            row.extend([
                g.total.to_string(),
                g.object.to_string(),
                g.internal.to_string(),
                g.agrees.to_string(),
            ]);
        }
        table.push(row);
    }
    let groups = group_structures(rows);
    let cells_table = || {
        let mut t = Table::new(&["F", "n", "f", "structures"]);
        for g in &groups {
            t.push(vec![
                g.mobility.to_string(),
                g.fingers.to_string(),
                dof_label(&g.dofs, query.mixed),
                g.items
                    .iter()
                    .map(|j| tuple(j))
                    .collect::<Vec<_>>()
                    .join(", "),
            ]);
        }
        t
    };
    let summary = format!("{} structures in {} cells.\n", rows.len(), groups.len());
    if let Some(verified) = &verified_text {
        // JSON and CSV carry the check in their rows; the other formats get a row a structure.
        let t = verified_table(rows, query.mixed);
        match format {
            Format::Md => {
                return Ok(format!(
                    "## Admissible structures, checked on generic geometry\n\n{}\n\n{}\n{summary}{}",
                    describe(query).replace('\n', "  \n"),
                    t.to_markdown(),
                    verified.replace('\n', "  \n")
                ));
            }
            Format::Tex => {
                return Ok(format!(
                    "% Admissible structures, checked on generic geometry:\n{}{}{}",
                    tex_comment(&describe(query)),
                    t.to_tex(),
                    tex_comment(verified)
                ));
            }
            Format::Text => {
                return Ok(format!(
                    "Admissible structures — {}\n\n{}\n{summary}{verified}",
                    describe(query),
                    t.to_text()
                ));
            }
            Format::Json | Format::Csv => {}
        }
    }
    Ok(match format {
        Format::Json => return Err(json_is_the_answers()),
        Format::Csv => table.to_csv()?,
        Format::Md => format!(
            "## Admissible structures\n\n{}\n\n{}\n{summary}",
            describe(query).replace('\n', "  \n"),
            cells_table().to_markdown()
        ),
        Format::Tex => format!(
            "% Admissible structures:\n{}{}",
            tex_comment(&describe(query)),
            cells_table().to_tex()
        ),
        Format::Text if rows.is_empty() => {
            format!(
                "Admissible structures — {}\n\nNo admissible structures.\n",
                describe(query)
            )
        }
        Format::Text => {
            let heading = if query.mixed {
                "structures (N per finger, same order)"
            } else {
                "structures (N_1 ≤ … ≤ N_n)"
            };
            format!(
                "Admissible structures — {}\n\n{}\n{summary}",
                describe(query),
                grouped_text(&groups, query.mixed, |j| tuple(j), heading)
            )
        }
    })
}

fn counts(query: &Query, rows: &[CountRow], total: u64, format: Format) -> Result<String> {
    let mut table = Table::new(&["mobility", "fingers", "contact_dof", "count"]);
    for r in rows {
        table.push(vec![
            r.mobility.to_string(),
            r.fingers.to_string(),
            if query.mixed {
                list(&r.contact_dof)
            } else {
                dof_label(&r.contact_dof, false)
            },
            r.count.to_string(),
        ]);
    }
    let summary = format!("{total} structures in {} cells.\n", rows.len());
    Ok(match format {
        Format::Json => return Err(json_is_the_answers()),
        Format::Csv => table.to_csv()?,
        Format::Md => format!(
            "## Admissible structures per cell\n\n{}\n\n{}\n{summary}",
            describe(query).replace('\n', "  \n"),
            table.to_markdown()
        ),
        Format::Tex => format!(
            "% Admissible structures per cell:\n{}{}",
            tex_comment(&describe(query)),
            table.to_tex()
        ),
        Format::Text => {
            let groups: Vec<Group<u64>> = rows
                .iter()
                .map(|c| Group {
                    mobility: c.mobility,
                    fingers: c.fingers as usize,
                    dofs: c.contact_dof.clone(),
                    items: vec![c.count],
                })
                .collect();
            format!(
                "Admissible structures per cell — {}\n\n{}\n{summary}",
                describe(query),
                grouped_text(&groups, query.mixed, u64::to_string, "count")
            )
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn request(mixed: bool, fingers: (u32, u32), mobility: (u32, u32)) -> SynthesizeRequest {
        let mut r = SynthesizeRequest {
            mixed,
            ..SynthesizeRequest::default()
        };
        r.limits.fingers = IntRange::new("finger", fingers.0, fingers.1).expect("a range");
        r.limits.mobility = IntRange::new("mobility", mobility.0, mobility.1).expect("a range");
        r
    }

    /// The bound is a bound, and a tight one: the answer is its rows, the commas between them
    /// and a few hundred bytes of other fields.
    #[test]
    fn the_json_size_bound_is_below_the_answer_and_close_to_it() {
        for args in [
            SynthesizeRequest::default(),
            request(false, (1, 8), (0, 12)),
            request(true, (2, 4), (0, 6)),
            request(true, (1, 12), (10, 12)),
        ] {
            let bound = json_bytes_at_least(&args).expect("a valid request");
            let answer = synthesize(&args).expect("a valid request");
            let json = answer.render(Format::Json).expect("JSON").len() as u64;
            let rows = answer.total;
            assert!(bound <= json, "{args:?}: {bound} > {json}");
            assert!(json - bound <= 300 + rows, "{args:?}: {bound} for {json}");
        }
        let counted = SynthesizeRequest {
            count: true,
            ..SynthesizeRequest::default()
        };
        assert_eq!(json_bytes_at_least(&counted), Ok(0));
    }

    #[test]
    fn a_cancelled_synthesis_stops() {
        let cancel = Cancel::new();
        assert!(synthesize_cancellable(&SynthesizeRequest::default(), &cancel).is_ok());
        cancel.cancel();
        let e =
            synthesize_cancellable(&SynthesizeRequest::default(), &cancel).expect_err("stopped");
        assert_eq!(e.message(), Cancel::STOPPED);
        assert!(!e.is_bad_input());
    }
}
