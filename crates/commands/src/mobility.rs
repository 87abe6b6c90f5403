//! `mobility`: Grübler's mobility of one hand and every admissibility condition.

use handsynth_catalogue::CatalogueHand;
use handsynth_screw::{GenericReport, ModelFinger, RateConstraint, model_fingers};
use handsynth_synthesis::{ContactType, Finger, Space, assess, enumerate};
use serde::Serialize;

use crate::Format;
use crate::error::{Result, bad, bad_value};
use crate::generic;
use crate::hands::HandRow;
use crate::limits::{LIMIT_OPTIONS, LimitOptions, contact_dof, limits, space};
use crate::options::{CommandSpec, OptionSpec, Query, ValueKind};
use crate::table::{Table, json, list, signed, space_label, tex_comment, tuple, wrap_after};
use crate::values::{parse_list, parse_seed, parse_trials};

/// The options of `mobility`.
const MOBILITY_OWN: [OptionSpec; 7] = [
    OptionSpec::new(
        "joints",
        ValueKind::List,
        "Joints of each finger, comma-separated: 3,6,6.",
    )
    .with_example("2,3,3"),
    OptionSpec::new(
        "contact-dof",
        ValueKind::List,
        "Contact freedom f: one value for every finger, or one per finger (0,1,3).",
    )
    .with_example("3"),
    OptionSpec::new(
        "contact",
        ValueKind::Name,
        "Contact type of every finger, by its Table 1 name (see `handsynth contacts`).",
    ),
    OptionSpec::new(
        "model",
        ValueKind::Name,
        "A hand of the catalogue, by name (see `handsynth hands`), instead of --joints and --contact: its joints, its contact, and its couplings (in the generic check, as constraints on the joint rates).",
    ),
    OptionSpec::new(
        "generic",
        ValueKind::Flag,
        "Also check the hand with screw theory on random generic geometry: total, object and internal mobility beside Grübler's count.",
    ),
    OptionSpec::new(
        "trials",
        ValueKind::Count,
        "Random instances the generic check draws, 1 to 1000 [default: 3]; only with --generic.",
    )
    .with_check(|t| parse_trials(t).map(drop)),
    OptionSpec::new(
        "seed",
        ValueKind::Seed,
        "Seed of the generic check's random instances [default: 1]; only with --generic.",
    ),
];

/// `mobility`: its options.
pub const MOBILITY: CommandSpec = CommandSpec {
    name: "mobility",
    about: "Grübler's mobility of one hand and every admissibility condition, with its numbers.",
    groups: &[&MOBILITY_OWN, &LIMIT_OPTIONS],
    takes_hand: false,
    draws: false,
    tabulates: false,
};

/// One hand's structure: joints and contacts per finger, and the bounds it is judged by.
#[derive(Debug, Clone, PartialEq)]
pub struct MobilityRequest {
    /// Joints of each finger.
    pub joints: Vec<u32>,
    /// Contact freedom: one value for every finger, or one per finger.
    pub contact_dof: Option<Vec<u32>>,
    /// Contact type of every finger, by its Table 1 name (instead of `contact_dof`).
    pub contact: Option<String>,
    /// A catalogued hand, by name, instead of `joints` and `contact`.
    pub model: Option<String>,
    /// Also check it by screw theory on generic geometry.
    pub generic: bool,
    /// Random instances of the generic check (default 3).
    pub trials: Option<u32>,
    /// Seed of the generic check (default 1).
    pub seed: Option<u64>,
    /// The bounds of admissibility.
    pub limits: LimitOptions,
}

impl MobilityRequest {
    /// The request a query describes.
    pub fn from_query(query: &Query) -> Result<MobilityRequest> {
        for other in ["joints", "contact-dof", "contact"] {
            query.conflict(other, "model")?;
        }
        query.conflict("contact-dof", "contact")?;
        if !query.has("model") {
            query.require(&["joints", "contact-dof|contact|model"])?;
        }
        Ok(MobilityRequest {
            joints: query.value("joints", parse_list)?.unwrap_or_default(),
            contact_dof: query.value("contact-dof", parse_list)?,
            contact: query.value("contact", |t| Ok(t.to_owned()))?,
            model: query.value("model", |t| Ok(t.to_owned()))?,
            generic: query.flag("generic")?,
            trials: query.value("trials", parse_trials)?,
            seed: query.value("seed", parse_seed)?,
            limits: LimitOptions::from_query(query)?,
        })
    }
}

/// A hand's mobility and every condition, with its numbers.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct MobilityAnswer {
    /// Grübler's mobility F.
    pub mobility: i64,
    /// Whether every condition holds.
    pub admissible: bool,
    /// The conditions that fail.
    pub violations: Vec<handsynth_synthesis::Check>,
    /// Every condition, with its numbers and equation.
    pub checks: Vec<handsynth_synthesis::Check>,
    /// `spatial` or `planar`.
    pub space: &'static str,
    /// Joints of each finger.
    pub joints: Vec<u32>,
    /// Contact freedom of each finger.
    pub contact_dof: Vec<u32>,
    /// The screw-theory check, when asked for (of a catalogued hand: with its rigid couplings
    /// as constraints on the joint rates).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub generic: Option<GenericReport>,
    /// The catalogued hand, with `--model`: its facts, sources and counts.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub model: Option<HandRow>,
    /// λ, ΣN and Σ(λ − f), for the text's formula.
    #[serde(skip)]
    sums: [i64; 3],
    #[serde(skip)]
    space_kind: Space,
}

/// Grübler's mobility of one hand and every admissibility condition.
pub fn mobility(args: &MobilityRequest) -> Result<MobilityAnswer> {
    let Some(name) = &args.model else {
        return mobility_of(args, None);
    };
    let hand = crate::hands::find(name)?;
    if args.joints.len() + args.contact_dof.iter().len() + args.contact.iter().len() > 0 {
        return Err(bad(
            "--model gives the joints and the contact: not with --joints, --contact-dof or --contact",
        ));
    }
    if args.limits.planar {
        return Err(bad_value(
            "--model",
            name,
            "a catalogued hand is spatial: not with --planar",
        ));
    }
    let request = MobilityRequest {
        joints: hand.joints(),
        contact: Some(hand.contact.name().to_owned()),
        model: None,
        ..args.clone()
    };
    mobility_of(&request, Some(hand))
}

/// [`mobility`] of a hand given by its joints and contact, with the catalogued hand it is.
fn mobility_of(args: &MobilityRequest, model: Option<&CatalogueHand>) -> Result<MobilityAnswer> {
    let space = space(args.limits.planar);
    let limits = limits(&args.limits)?;
    let n = args.joints.len();
    if n > enumerate::MAX_FINGERS as usize {
        return Err(bad(format!(
            "invalid value for '--joints': {n} joint counts, expected at most {} fingers",
            enumerate::MAX_FINGERS
        )));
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
        (None, None) => {
            return Err(bad(
                "the following required arguments were not provided: <--contact-dof|--contact>",
            ));
        }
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
    let constraints: Vec<RateConstraint> =
        model.map_or_else(Vec::new, crate::hands::rate_constraints);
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
        Some(generic::check(space, &model, &constraints, &options)?)
    } else {
        None
    };

    let lambda = space.lambda() as i64;
    let joint_sum: i64 = args.joints.iter().map(|&j| j as i64).sum();
    let constraint_sum: i64 = fingers.iter().map(|f| f.constraints(space)).sum();
    debug_assert_eq!(
        handsynth_synthesis::mobility(space, &fingers),
        lambda + joint_sum - constraint_sum
    );
    Ok(MobilityAnswer {
        mobility: assessment.mobility,
        admissible: assessment.admissible(),
        violations: assessment.violations().cloned().collect(),
        checks: assessment.checks.clone(),
        space: space.name(),
        joints: args.joints.clone(),
        contact_dof: dofs,
        generic,
        model: model.map(crate::hands::row),
        sums: [lambda, joint_sum, constraint_sum],
        space_kind: space,
    })
}

impl MobilityAnswer {
    /// Spatial or planar.
    pub fn space_kind(&self) -> Space {
        self.space_kind
    }

    /// The answer in `format`.
    pub fn render(&self, format: Format) -> Result<String> {
        let [lambda, joint_sum, constraint_sum] = self.sums;
        let space = self.space_kind;
        let n = self.joints.len();
        let grubler = format!(
            "F = λ + ΣN − Σ(λ − f) = {lambda} + {joint_sum} − {constraint_sum} = {}",
            signed(self.mobility)
        );

        let mut table = Table::new(&["eq.", "condition", "holds"]);
        let mut csv = Table::new(&["equation", "condition", "value", "min", "max", "holds"]);
        csv.push(vec![
            "2".to_owned(),
            grubler.clone(),
            self.mobility.to_string(),
            String::new(),
            String::new(),
            String::new(),
        ]);
        let bound = |b: Option<i64>| b.map_or_else(String::new, |v| v.to_string());
        for c in &self.checks {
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
            format!("joints {}", tuple(&self.joints)),
            format!("contact DOF {}", tuple(&self.contact_dof)),
            space_label(space),
        ];
        let mut summary = self.model.as_ref().map_or_else(String::new, model_text);
        summary.push_str(&wrap_after(&format!("Hand: {n} {noun}, "), &parts, ", "));
        summary.push_str(&format!("Mobility {grubler} (Grübler, Eq. 2)\n"));
        if self.admissible {
            summary.push_str("Verdict: admissible\n");
        } else {
            let failed: Vec<String> = self.violations.iter().map(violation_label).collect();
            summary.push_str(&wrap_after(
                "Verdict: NOT admissible: fails ",
                &failed,
                ", ",
            ));
        }
        let Some(report) = &self.generic else {
            return Ok(match format {
                Format::Json => json(self)?,
                Format::Csv => csv.to_csv()?,
                Format::Md => format!("{}\n{}", summary.replace('\n', "  \n"), table.to_markdown()),
                Format::Tex => format!("{}{}", tex_comment(&summary), table.to_tex()),
                Format::Text => format!("{summary}\n{}", table.to_text()),
            });
        };
        generic_csv_rows(&mut csv, report);
        let mut heading = generic_heading(report);
        if let Some(m) = self
            .model
            .as_ref()
            .filter(|m| m.coupled_mobility != m.mobility)
        {
            heading.push_str(&generic::wrap_words(
                "",
                &format!(
                    "The hand's rigid couplings are rows of the closure matrix (constraints on the joint rates): Grübler's count below is F' = {}.",
                    signed(m.coupled_mobility)
                ),
            ));
        }
        let trials = generic::trials_table(report);
        let after = format!(
            "{}Object-twist projection: {}.\n{}",
            generic::verdict_text(report),
            generic::nearest_text(&report.projection),
            generic::threshold_text(&report.tolerance)
        );
        Ok(match format {
            Format::Json => json(self)?,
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
}

/// What `--model` adds above the hand: the catalogued hand, its couplings and its source.
fn model_text(m: &HandRow) -> String {
    let fingers: Vec<String> = m
        .fingers
        .iter()
        .map(|f| format!("{} {}", f.name, f.joints))
        .collect();
    let mut out = generic::wrap_words("Model: ", &format!("{} — {}", m.name, m.full_name));
    out.push_str(&generic::wrap_words(
        "Fingers (joints): ",
        &format!(
            "{}; {} actuators; contact {} ({})",
            fingers.join(", "),
            m.actuators,
            m.contact,
            m.status.contact
        ),
    ));
    if m.couplings.is_empty() {
        out.push_str(
            "Couplings: none
",
        );
    } else {
        let couplings: Vec<String> = m
            .couplings
            .iter()
            .map(|c| match c.ratio {
                Some(r) => format!(
                    "{} {}→{} ×{}",
                    c.kind,
                    c.joints[0],
                    c.joints[1],
                    crate::table::num(r, 4)
                ),
                None => format!("{} {}+{}", c.kind, c.joints[0], c.joints[1]),
            })
            .collect();
        let rigid = m.couplings.iter().filter(|c| c.kind == "rigid").count();
        out.push_str(&generic::wrap_words(
            "Couplings: ",
            &format!(
                "{}; with them F' = F − {rigid} = {}",
                couplings.join(", "),
                signed(m.coupled_mobility)
            ),
        ));
    }
    out.push_str(&generic::wrap_words(
        "Source: ",
        &format!(
            "{} (every source, and how sure each fact is: --format json)",
            m.source
        ),
    ));
    out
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
pub(crate) fn violation_label(check: &handsynth_synthesis::Check) -> String {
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
