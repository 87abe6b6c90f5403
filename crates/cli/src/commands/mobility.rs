//! `handsynth mobility`: Grübler's mobility of one hand and every admissibility condition.

use handsynth_synthesis::{Finger, assess, enumerate, mobility};
use serde::Serialize;

use super::{contact_dof, limits, space, space_label};
use crate::args::{Format, MobilityArgs};
use crate::bad_value;
use crate::output::{Table, json, list, tuple};

pub(crate) fn run(args: &MobilityArgs, format: Format) -> anyhow::Result<String> {
    let space = space(args.limits.planar);
    let limits = limits(&args.limits)?;
    let n = args.joints.len();
    if n > enumerate::MAX_FINGERS as usize {
        return Err(bad_value(
            "--joints",
            format!("a list of {n}"),
            format!("expected at most {} fingers", enumerate::MAX_FINGERS),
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

    let mut table = Table::new(&["eq.", "condition", "holds"]);
    for c in &assessment.checks {
        table.push(vec![
            c.equation.unwrap_or("—").to_owned(),
            c.statement.clone(),
            if c.holds { "yes" } else { "NO" }.to_owned(),
        ]);
    }
    let lambda = space.lambda() as i64;
    let joint_sum: i64 = args.joints.iter().map(|&j| j as i64).sum();
    let constraint_sum: i64 = fingers.iter().map(|f| f.constraints(space)).sum();
    debug_assert_eq!(
        mobility(space, &fingers),
        lambda + joint_sum - constraint_sum
    );
    let verdict = if answer.admissible {
        "admissible".to_owned()
    } else {
        let failed: Vec<String> = answer
            .violations
            .iter()
            .map(|c| violation_label(c))
            .collect();
        format!("NOT admissible: fails {}", failed.join(", "))
    };
    let summary = format!(
        "Hand: {n} fingers, joints {}, contact DOF {}, {}\n\
         Mobility F = λ + ΣN − Σ(λ − f) = {lambda} + {joint_sum} − {constraint_sum} = {} (Grübler, Eq. 2)\n\
         Verdict: {verdict}\n",
        tuple(&args.joints),
        tuple(&dofs),
        space_label(space),
        assessment.mobility,
    );
    Ok(match format {
        Format::Json => json(&answer)?,
        Format::Csv => table.to_csv()?,
        Format::Md => format!("{}\n{}", summary.replace('\n', "  \n"), table.to_markdown()),
        Format::Tex => format!(
            "% {}\n{}",
            summary.trim_end().replace('\n', "\n% "),
            table.to_tex()
        ),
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
