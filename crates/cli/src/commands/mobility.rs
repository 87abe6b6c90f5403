//! `handsynth mobility`: Grübler's mobility of one hand and every admissibility condition.

use handsynth_screw::{GenericReport, ModelFinger, model_fingers};
use handsynth_synthesis::{ContactType, Finger, assess, enumerate, mobility};
use serde::Serialize;

use super::{contact_dof, generic, limits, signed, space, space_label};
use crate::args::{Format, MobilityArgs};
use crate::bad_value;
use crate::output::{Table, json, list, tex_comment, tuple, wrap_after};

pub(crate) fn run(args: &MobilityArgs, format: Format) -> anyhow::Result<String> {
    let space = space(args.limits.planar);
    let limits = limits(&args.limits)?;
    let n = args.joints.len();
    if n > enumerate::MAX_FINGERS as usize {
        return Err(crate::BadInput(format!(
            "invalid value for '--joints': {n} joint counts, expected at most {} fingers",
            enumerate::MAX_FINGERS
        ))
        .into());
    }
    if let Some(&j) = args.joints.iter().find(|&&j| j > enumerate::MAX_JOINTS) {
        return Err(bad_value(
            "--joints",
            list(&args.joints),
            format!(
                "{j} joints: expected at most {} a finger",
                enumerate::MAX_JOINTS
            ),
        ));
    }
    let dofs: Vec<u32> = match (&args.contact_dof, &args.contact) {
        (_, Some(name)) => vec![contact_dof(name, space)?; n],
        (Some(d), None) if d.len() == 1 => vec![d[0]; n],
        (Some(d), None) if d.len() == n => d.clone(),
        (Some(d), None) => {
            return Err(bad_value(
                "--contact-dof",
                list(d),
                format!("expected one value or {n} (one per finger of --joints)"),
            ));
        }
        (None, None) => unreachable!("clap requires --contact-dof or --contact"),
    };
    if let Some(given) = &args.contact_dof {
        for &d in given {
            space
                .check_contact_dof(d)
                .map_err(|e| bad_value("--contact-dof", list(given), e))?;
        }
    }
    let fingers: Vec<Finger> = args
        .joints
        .iter()
        .zip(&dofs)
        .map(|(&j, &d)| Finger::new(j, d))
        .collect();
    let assessment = assess(space, &fingers, &limits);
    let options = generic::options_if(args.generic, "--generic", args.seed, args.trials)?;
    let generic = if let Some(options) = options {
        let model: Vec<ModelFinger> = match &args.contact {
            Some(name) => {
                let contact =
                    ContactType::from_name(name).map_err(|e| bad_value("--contact", name, e))?;
                args.joints
                    .iter()
                    .map(|&joints| ModelFinger { joints, contact })
                    .collect()
            }
            None => model_fingers(space, &fingers)?,
        };
        Some(generic::check(space, &model, &options)?)
    } else {
        None
    };

    #[derive(Serialize)]
    struct Answer<'a> {
        mobility: i64,
        admissible: bool,
        violations: Vec<&'a handsynth_synthesis::Check>,
        checks: &'a [handsynth_synthesis::Check],
        space: &'static str,
        joints: &'a [u32],
        contact_dof: &'a [u32],
        #[serde(skip_serializing_if = "Option::is_none")]
        generic: Option<&'a GenericReport>,
    }
    let answer = Answer {
        mobility: assessment.mobility,
        admissible: assessment.admissible(),
        violations: assessment.violations().collect(),
        checks: &assessment.checks,
        space: space.name(),
        joints: &args.joints,
        contact_dof: &dofs,
        generic: generic.as_ref(),
    };

    let lambda = space.lambda() as i64;
    let joint_sum: i64 = args.joints.iter().map(|&j| j as i64).sum();
    let constraint_sum: i64 = fingers.iter().map(|f| f.constraints(space)).sum();
    debug_assert_eq!(
        mobility(space, &fingers),
        lambda + joint_sum - constraint_sum
    );
    let grubler = format!(
        "F = λ + ΣN − Σ(λ − f) = {lambda} + {joint_sum} − {constraint_sum} = {}",
        signed(assessment.mobility)
    );

    let mut table = Table::new(&["eq.", "condition", "holds"]);
    let mut csv = Table::new(&["equation", "condition", "value", "min", "max", "holds"]);
    csv.push(vec![
        "2".to_owned(),
        grubler.clone(),
        assessment.mobility.to_string(),
        String::new(),
        String::new(),
        String::new(),
    ]);
    let bound = |b: Option<i64>| b.map_or_else(String::new, |v| v.to_string());
    for c in &assessment.checks {
        let holds = if c.holds { "yes" } else { "NO" }.to_owned();
        let eq = c.equation.unwrap_or("—").to_owned();
        table.push(vec![eq.clone(), c.statement.clone(), holds.clone()]);
        csv.push(vec![
            eq,
            c.statement.clone(),
            c.value.to_string(),
            bound(c.min),
            bound(c.max),
            holds,
        ]);
    }
    let noun = if n == 1 { "finger" } else { "fingers" };
    let parts = [
        format!("joints {}", tuple(&args.joints)),
        format!("contact DOF {}", tuple(&dofs)),
        space_label(space),
    ];
    let mut summary = wrap_after(&format!("Hand: {n} {noun}, "), &parts, ", ");
    summary.push_str(&format!("Mobility {grubler} (Grübler, Eq. 2)\n"));
    if answer.admissible {
        summary.push_str("Verdict: admissible\n");
    } else {
        let failed: Vec<String> = answer
            .violations
            .iter()
            .map(|c| violation_label(c))
            .collect();
        summary.push_str(&wrap_after(
            "Verdict: NOT admissible: fails ",
            &failed,
            ", ",
        ));
    }
    let Some(report) = &generic else {
        return Ok(match format {
            Format::Json => json(&answer)?,
            Format::Csv => csv.to_csv()?,
            Format::Md => format!("{}\n{}", summary.replace('\n', "  \n"), table.to_markdown()),
            Format::Tex => format!("{}{}", tex_comment(&summary), table.to_tex()),
            Format::Text => format!("{summary}\n{}", table.to_text()),
        });
    };
    generic_csv_rows(&mut csv, report);
    let heading = generic_heading(report);
    let trials = generic::trials_table(report);
    let after = format!(
        "{}Object-twist projection: {}.\n{}",
        generic::verdict_text(report),
        generic::nearest_text(&report.projection),
        generic::threshold_text(&report.tolerance)
    );
    Ok(match format {
        Format::Json => json(&answer)?,
        Format::Csv => csv.to_csv()?,
        Format::Md => format!(
            "{}\n{}\n{}\n\n{}\n{}",
            summary.replace('\n', "  \n"),
            table.to_markdown(),
            heading.trim_end(),
            trials.to_markdown(),
            after.replace('\n', "  \n")
        ),
        Format::Tex => format!(
            "{}{}{}{}{}",
            tex_comment(&summary),
            table.to_tex(),
            tex_comment(&heading),
            trials.to_tex(),
            tex_comment(&after)
        ),
        Format::Text => format!(
            "{summary}\n{}\n{heading}{}{after}",
            table.to_text(),
            trials.to_text()
        ),
    })
}

/// `Generic check (screw theory): 3 random instances, seed 1, contacts point-friction.`
fn generic_heading(r: &GenericReport) -> String {
    let mut names: Vec<&str> = r.contacts.iter().map(|c| c.name()).collect();
    names.dedup();
    let noun = if r.trials.len() == 1 {
        "instance"
    } else {
        "instances"
    };
    let contacts = if names.len() == 1 {
        "contact"
    } else {
        "contacts"
    };
    generic::wrap_words(
        "",
        &format!(
            "Generic check (screw theory): {} random {noun}, seed {}, {contacts} {}.",
            r.trials.len(),
            r.seed,
            names.join(", ")
        ),
    )
}

/// Three rows: generic total = F, object = F, internal = 0.
fn generic_csv_rows(csv: &mut Table, r: &GenericReport) {
    let f = r.grubler;
    for (what, value, want) in [
        ("generic total mobility = F", r.total, f),
        ("generic object mobility = F", r.object, f),
        ("generic internal mobility = 0", r.internal, 0),
    ] {
        csv.push(vec![
            "screw".to_owned(),
            what.to_owned(),
            value.to_string(),
            want.to_string(),
            want.to_string(),
            generic::yes_no(i64::from(value) == want),
        ]);
    }
}

/// `Eq. 9 (finger 1)`, `Eq. 6a (fingers 1, 2)`, `Eq. 5a`.
fn violation_label(check: &handsynth_synthesis::Check) -> String {
    use handsynth_synthesis::Condition;
    let eq = check
        .equation
        .map_or_else(|| "the joint range".to_owned(), |e| format!("Eq. {e}"));
    match &check.condition {
        Condition::Subchain { fingers } | Condition::JointRange { fingers }
            if !fingers.is_empty() =>
        {
            let names: Vec<String> = fingers.iter().map(usize::to_string).collect();
            let noun = if fingers.len() == 1 {
                "finger"
            } else {
                "fingers"
            };
            format!("{eq} ({noun} {})", names.join(", "))
        }
        _ => eq,
    }
}
