//! `handsynth synthesize`: every admissible structure, or the counts per cell.

use handsynth_screw::{GenericReport, Options};
use handsynth_synthesis::{
    CellCount, IntRange, Query, Space, Structure, closed_form, count, enumerate, explanation,
};
use serde::Serialize;

use super::{contact_dof, generic, limits, space, space_label};
use crate::args::{Format, SynthesizeArgs};
use crate::bad_value;
use crate::output::{Table, json, list, tex_comment, tuple, wrap_after};

/// The query that the options describe.
fn query(args: &SynthesizeArgs) -> anyhow::Result<Query> {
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

fn group_structures(structures: &[Structure]) -> Vec<Group<Vec<u32>>> {
    let mut groups: Vec<Group<Vec<u32>>> = Vec::new();
    for s in structures {
        let dofs = s.contact_dofs();
        match groups.last_mut() {
            Some(g)
                if g.mobility == s.mobility && g.fingers == s.fingers.len() && g.dofs == dofs =>
            {
                g.items.push(s.joints());
            }
            _ => groups.push(Group {
                mobility: s.mobility,
                fingers: s.fingers.len(),
                dofs,
                items: vec![s.joints()],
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

#[derive(Serialize)]
struct StructureRow {
    mobility: u32,
    fingers: usize,
    contact_dof: Vec<u32>,
    joints: Vec<u32>,
    #[serde(skip_serializing_if = "Option::is_none")]
    generic: Option<GenericReport>,
}

#[derive(Serialize)]
struct CountRow<'a> {
    mobility: u32,
    fingers: u32,
    contact_dof: &'a [u32],
    count: u64,
}

/// The `--explain` text: the closed form, and whether it reproduces the search on this query.
fn explain(query: &Query, structures: &[Structure]) -> anyhow::Result<String> {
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

pub(crate) fn run(args: &SynthesizeArgs, format: Format) -> anyhow::Result<String> {
    let query = query(args)?;
    let verify = generic::options_if(args.verify, "--verify", args.seed, args.trials)?;
    let structures_for_explain;
    let explanation = if args.explain {
        structures_for_explain = enumerate(&query)?;
        Some(explain(&query, &structures_for_explain)?)
    } else {
        None
    };
    let mut out = String::new();
    if let Some(text) = &explanation {
        match format {
            Format::Text => out.push_str(&format!("{text}\n")),
            Format::Md => out.push_str(&format!("```text\n{text}```\n\n")),
            Format::Tex => out.push_str(&tex_comment(text)),
            Format::Json | Format::Csv => {}
        }
    }
    if args.count {
        out.push_str(&counts(&query, format, explanation.as_deref())?);
    } else {
        out.push_str(&listing(&query, format, explanation.as_deref(), verify)?);
    }
    Ok(out)
}

/// The generic check of every structure, refused before any work if there are too many.
fn verify_all(
    query: &Query,
    structures: &[Structure],
    options: &Options,
) -> anyhow::Result<Vec<GenericReport>> {
    let n = structures.len();
    let checks = n as u64 * u64::from(options.trials);
    if n > generic::MAX_VERIFIED || checks > generic::MAX_VERIFIED_TRIALS {
        return Err(crate::BadInput(format!(
            "--verify would check {n} structures × {} trials = {checks} instances: expected at \
             most {} structures and {} instances (narrow --mobility, --fingers or \
             --contact-dof, or lower --trials)",
            options.trials,
            generic::MAX_VERIFIED,
            generic::MAX_VERIFIED_TRIALS
        ))
        .into());
    }
    let fingers: Vec<&[handsynth_synthesis::Finger]> =
        structures.iter().map(|s| s.fingers.as_slice()).collect();
    generic::check_all(query.space, &fingers, options)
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
    format: Format,
    explanation: Option<&str>,
    verify: Option<Options>,
) -> anyhow::Result<String> {
    let structures = enumerate(query)?;
    let reports = match &verify {
        Some(options) => Some(verify_all(query, &structures, options)?),
        None => None,
    };
    let verified_text = match (&reports, &verify) {
        (Some(r), Some(o)) => Some(verified_summary(r, o)),
        _ => None,
    };
    let mut generic_reports = reports.into_iter().flatten();
    let rows: Vec<StructureRow> = structures
        .iter()
        .map(|s| StructureRow {
            mobility: s.mobility,
            fingers: s.fingers.len(),
            contact_dof: s.contact_dofs(),
            joints: s.joints(),
            generic: generic_reports.next(),
        })
        .collect();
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
    for r in &rows {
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
    let groups = group_structures(&structures);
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
    let summary = format!(
        "{} structures in {} cells.\n",
        structures.len(),
        groups.len()
    );
    if let Some(verified) = &verified_text {
        // JSON and CSV carry the check in their rows; the other formats get a row a structure.
        let t = verified_table(&rows, query.mixed);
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
        Format::Json => json(&serde_json::json!({
            "space": query.space.name(),
            "mixed": query.mixed,
            "structures": rows,
            "total": rows.len(),
            "explanation": explanation,
        }))?,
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
        Format::Text if structures.is_empty() => {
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

fn counts(query: &Query, format: Format, explanation: Option<&str>) -> anyhow::Result<String> {
    let cells: Vec<CellCount> = count(query)?;
    let total: u64 = cells.iter().map(|c| c.count).sum();
    let rows: Vec<CountRow> = cells
        .iter()
        .map(|c| CountRow {
            mobility: c.mobility,
            fingers: c.fingers,
            contact_dof: &c.contact_dofs,
            count: c.count,
        })
        .collect();
    let mut table = Table::new(&["mobility", "fingers", "contact_dof", "count"]);
    for r in &rows {
        table.push(vec![
            r.mobility.to_string(),
            r.fingers.to_string(),
            if query.mixed {
                list(r.contact_dof)
            } else {
                dof_label(r.contact_dof, false)
            },
            r.count.to_string(),
        ]);
    }
    let summary = format!("{total} structures in {} cells.\n", cells.len());
    Ok(match format {
        Format::Json => json(&serde_json::json!({
            "space": query.space.name(),
            "mixed": query.mixed,
            "cells": rows,
            "total": total,
            "explanation": explanation,
        }))?,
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
            let groups: Vec<Group<u64>> = cells
                .iter()
                .map(|c| Group {
                    mobility: c.mobility,
                    fingers: c.fingers as usize,
                    dofs: c.contact_dofs.clone(),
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
