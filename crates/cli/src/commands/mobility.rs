//! `handsynth mobility`: Grübler's mobility of one hand and every admissibility condition.

use handsynth_synthesis::{Finger, assess, enumerate, mobility};
use serde::Serialize;

use super::{contact_dof, limits, signed, space, space_label};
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

    #[derive(Serialize)]
    struct Answer<'a> {
        mobility: i64,
        admissible: bool,
        violations: Vec<&'a handsynth_synthesis::Check>,
        checks: &'a [handsynth_synthesis::Check],
        space: &'static str,
        joints: &'a [u32],
        contact_dof: &'a [u32],
    }
    let answer = Answer {
        mobility: assessment.mobility,
        admissible: assessment.admissible(),
        violations: assessment.violations().collect(),
        checks: &assessment.checks,
        space: space.name(),
        joints: &args.joints,
        contact_dof: &dofs,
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
    Ok(match format {
        Format::Json => json(&answer)?,
        Format::Csv => csv.to_csv()?,
        Format::Md => format!("{}\n{}", summary.replace('\n', "  \n"), table.to_markdown()),
        Format::Tex => format!("{}{}", tex_comment(&summary), table.to_tex()),
        Format::Text => format!("{summary}\n{}", table.to_text()),
    })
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
