//! `hands`: the catalogue of real hands ([`handsynth_catalogue`]) through the report's
//! conditions; and the summary of one of them that `mobility --model NAME` adds to its answer.

use handsynth_catalogue::{CatalogueHand, Certainty, CouplingKind};
use handsynth_screw::RateConstraint;
use handsynth_synthesis::{Limits, Space, assess};
use serde::Serialize;

use crate::Format;
use crate::error::{Error, Result, bad_value};
use crate::options::CommandSpec;
use crate::table::{Table, json, signed, tuple};

/// `hands` takes no options.
pub const HANDS: CommandSpec = CommandSpec {
    name: "hands",
    about: "The catalogue of real hands (Stanford/JPL, Utah/MIT, Barrett, DLR II, Shadow, Allegro, LEAP, TriFinger) with their sources, through the report's conditions: mobility with every joint and with the couplings, and the report's verdict.",
    groups: &[],
    takes_hand: false,
    draws: false,
    tabulates: false,
};

/// One finger of a catalogued hand.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct FingerRow {
    /// Its name in the sources.
    pub name: String,
    /// Its revolute joints.
    pub joints: u32,
}

/// One coupling of a catalogued hand.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct CouplingRow {
    /// `rigid` (the driven joint's rate a fixed multiple of the driver's: one freedom fewer)
    /// or `underactuated` (one actuator through a differential: the rates stay free).
    pub kind: &'static str,
    /// The driving and the driven joint, `FINGER.INDEX` (from 0, palm to tip).
    pub joints: [String; 2],
    /// The driven joint's rate over the driver's (rigid couplings).
    pub ratio: Option<f64>,
    /// Why, in the sources' words.
    pub why: String,
}

/// How sure each fact of a hand is: `confirmed`, `secondary`, `unconfirmed`, `inferred` or
/// `choice` (the catalogue's header says what each means).
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct StatusRow {
    /// The number of fingers.
    pub fingers: &'static str,
    /// The joints of each finger.
    pub joints: &'static str,
    /// The couplings.
    pub couplings: &'static str,
    /// The number of actuators.
    pub actuators: &'static str,
    /// The contact.
    pub contact: &'static str,
}

/// A catalogued hand, its facts and what the report's conditions say of it.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct HandRow {
    /// Its name, for `mobility --model`.
    pub name: String,
    /// Its full name.
    pub full_name: String,
    /// Its first source (the paper, or the maker's documentation).
    pub source: String,
    /// Every source.
    pub sources: Vec<String>,
    /// Its fingers.
    pub fingers: Vec<FingerRow>,
    /// Its couplings.
    pub couplings: Vec<CouplingRow>,
    /// Its actuators.
    pub actuators: u32,
    /// The contact it is analysed with, by its Table 1 name.
    pub contact: &'static str,
    /// How sure each fact is.
    pub status: StatusRow,
    /// What the facts rest on, and what was chosen.
    pub notes: String,
    /// Its joints, all fingers.
    pub total_joints: u32,
    /// The open hand's freedoms: its joints less one a rigid coupling.
    pub open_freedoms: i64,
    /// Grübler's mobility of the hand holding an object, every joint free (Eq. 2).
    pub mobility: i64,
    /// The same with each rigid coupling one freedom fewer.
    pub coupled_mobility: i64,
    /// Whether the coupled count lies in the report's range of F (Eq. 3, 3 to 6).
    pub coupled_in_range: bool,
    /// Whether the report's conditions admit its structure (the default bounds: F and n from 3
    /// to 6).
    pub admissible: bool,
    /// The conditions it fails, by equation (`3`, `9 (finger 1)`, …).
    pub violations: Vec<String>,
    /// Its verdict in words: what the report's synthesis says and what coupling does.
    pub verdict: String,
}

/// The catalogue.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct HandsAnswer {
    /// Every hand, in the catalogue's order.
    pub hands: Vec<HandRow>,
}

/// The catalogue, each hand through the report's conditions in space.
pub fn hands() -> Result<HandsAnswer> {
    let hands = catalogue()?.iter().map(row).collect();
    Ok(HandsAnswer { hands })
}

/// The catalogue, or its defect as an internal error (the crate's tests check the file).
fn catalogue() -> Result<&'static [CatalogueHand]> {
    handsynth_catalogue::catalogue().map_err(|e| Error::internal("the catalogue", e))
}

/// The hand `--model NAME` names.
pub(crate) fn find(name: &str) -> Result<&'static CatalogueHand> {
    catalogue()?;
    handsynth_catalogue::find(name).map_err(|e| match e {
        handsynth_catalogue::Error::Unknown { known, .. } => bad_value(
            "--model",
            name,
            format!("not a catalogued hand: expected one of {known} (see `handsynth hands`)"),
        ),
        other => Error::internal("the catalogue", other),
    })
}

/// A catalogued hand's rigid couplings as constraints on its joint rates (the screw check's
/// and the MJCF's); underactuated couplings constrain no rate.
pub(crate) fn rate_constraints(hand: &CatalogueHand) -> Vec<RateConstraint> {
    hand.couplings
        .iter()
        .filter_map(|c| {
            c.ratio.map(|ratio| RateConstraint {
                from: (c.from.finger, c.from.joint),
                to: (c.to.finger, c.to.joint),
                ratio,
            })
        })
        .collect()
}

fn word(c: Certainty) -> &'static str {
    c.word()
}

/// A catalogued hand's row: its facts, and the report's conditions at the default bounds.
pub(crate) fn row(hand: &CatalogueHand) -> HandRow {
    let space = Space::Spatial;
    let assessment = assess(space, &hand.structure(space), &Limits::default());
    let violations: Vec<String> = assessment
        .violations()
        .map(crate::mobility::violation_label)
        .collect();
    let total_joints: u32 = hand.joints().iter().sum();
    let rigid = hand.rigid_couplings() as i64;
    let mobility = hand.mobility(space);
    let coupled_mobility = hand.independent_mobility(space);
    HandRow {
        name: hand.name.clone(),
        full_name: hand.full_name.clone(),
        source: hand.sources[0].clone(),
        sources: hand.sources.clone(),
        fingers: hand
            .fingers
            .iter()
            .map(|f| FingerRow {
                name: f.name.clone(),
                joints: f.joints,
            })
            .collect(),
        couplings: hand
            .couplings
            .iter()
            .map(|c| CouplingRow {
                kind: match c.kind {
                    CouplingKind::Rigid => "rigid",
                    CouplingKind::Underactuated => "underactuated",
                },
                joints: c.joints.clone(),
                ratio: c.ratio,
                why: c.why.clone(),
            })
            .collect(),
        actuators: hand.actuators,
        contact: hand.contact.name(),
        status: StatusRow {
            fingers: word(hand.status.fingers),
            joints: word(hand.status.joints),
            couplings: word(hand.status.couplings),
            actuators: word(hand.status.actuators),
            contact: word(hand.status.contact),
        },
        notes: hand.notes.clone(),
        total_joints,
        open_freedoms: i64::from(total_joints) - rigid,
        mobility,
        coupled_mobility,
        coupled_in_range: Limits::default().mobility.contains(coupled_mobility),
        admissible: assessment.admissible(),
        verdict: format!(
            "{}; {}",
            verdict(
                mobility,
                coupled_mobility,
                rigid,
                assessment.admissible(),
                &violations,
            ),
            actuation(i64::from(total_joints) - rigid, hand)
        ),
        violations,
    }
}

/// What the report's synthesis says of a hand, and what its couplings do, in a sentence.
fn verdict(f: i64, coupled: i64, rigid: i64, admissible: bool, violations: &[String]) -> String {
    let lambda = Space::Spatial.lambda() as i64;
    let mut out = if admissible {
        format!("admitted: F = {f}")
    } else {
        format!("rejected (fails {}): F = {f}", by_equation(violations))
    };
    out.push_str(&match f.cmp(&lambda) {
        std::cmp::Ordering::Less => {
            format!(", so it cannot give the object all {lambda} freedoms (it moves it {f} ways)")
        }
        std::cmp::Ordering::Equal => format!(", exactly the object's {lambda} freedoms"),
        std::cmp::Ordering::Greater => format!(
            ", {} more than the object's {lambda}: redundant, the extra motions internal",
            f - lambda
        ),
    });
    if rigid > 0 {
        let range = Limits::default().mobility;
        let (least, most) = (i64::from(range.min()), i64::from(range.max()));
        let place = if coupled < least {
            format!("below the report's least mobility, {least}")
        } else if coupled > most {
            format!("still above the report's {most}")
        } else {
            format!("within the report's {least} to {most}")
        };
        out.push_str(&format!(
            "; its {rigid} rigid coupling{} leave{} F' = {}, {place}",
            if rigid == 1 { "" } else { "s" },
            if rigid == 1 { "s" } else { "" },
            signed(coupled)
        ));
    }
    out
}

/// The open hand's freedoms against its actuators, in words.
fn actuation(open: i64, hand: &CatalogueHand) -> String {
    let a = i64::from(hand.actuators);
    let under = hand
        .couplings
        .iter()
        .filter(|c| c.kind == CouplingKind::Underactuated)
        .count();
    let how = match a.cmp(&open) {
        std::cmp::Ordering::Equal => "one a freedom".to_owned(),
        std::cmp::Ordering::Less if under > 0 => format!(
            "{} fewer, through its {under} underactuated coupling{}",
            open - a,
            if under == 1 { "" } else { "s" }
        ),
        std::cmp::Ordering::Less => format!("{} fewer", open - a),
        std::cmp::Ordering::Greater => {
            format!("{} more (tendons that pull but cannot push)", a - open)
        }
    };
    format!("the open hand has {open} freedoms for {a} actuators, {how}")
}

/// `Eq. 3, Eq. 9 (×5), Eq. 6a (×2)`: the failed conditions, each equation once, in order.
fn by_equation(violations: &[String]) -> String {
    let mut counts: Vec<(&str, usize)> = Vec::new();
    for v in violations {
        let eq = v.split(" (").next().unwrap_or(v);
        match counts.iter_mut().find(|(e, _)| *e == eq) {
            Some((_, n)) => *n += 1,
            None => counts.push((eq, 1)),
        }
    }
    counts
        .iter()
        .map(|&(eq, n)| {
            if n == 1 {
                eq.to_owned()
            } else {
                format!("{eq} (×{n})")
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

impl HandsAnswer {
    fn table(&self) -> Table {
        let mut table = Table::new(&[
            "hand",
            "joints",
            "ΣN",
            "rigid",
            "actuators",
            "F",
            "F'",
            "report",
            "F' in 3..6",
        ]);
        for h in &self.hands {
            let joints: Vec<u32> = h.fingers.iter().map(|f| f.joints).collect();
            table.push(vec![
                h.name.clone(),
                tuple(&joints),
                h.total_joints.to_string(),
                h.couplings
                    .iter()
                    .filter(|c| c.kind == "rigid")
                    .count()
                    .to_string(),
                h.actuators.to_string(),
                signed(h.mobility),
                signed(h.coupled_mobility),
                if h.admissible { "admitted" } else { "rejected" }.to_owned(),
                if h.coupled_in_range { "yes" } else { "no" }.to_owned(),
            ]);
        }
        table
    }

    /// The answer in `format`.
    pub fn render(&self, format: Format) -> Result<String> {
        let table = self.table();
        let mut notes = String::new();
        for h in &self.hands {
            notes.push_str(&format!("{} — {}: {}.\n", h.name, h.full_name, h.verdict));
        }
        let legend = "Real hands through the report's conditions, in space (λ = 6), every contact a \
                      point with friction (a modelling choice: no source states one). F: Grübler's \
                      mobility with every joint, and the report's verdict on it; F': with each \
                      rigid coupling one freedom fewer, and whether it lies in Eq. 3's range. \
                      Sources and how sure each fact is: --format json, or crates/catalogue/hands.toml.";
        Ok(match format {
            Format::Json => json(self)?,
            Format::Csv => table.to_csv()?,
            Format::Md => format!(
                "{legend}\n\n{}\n{}",
                table.to_markdown(),
                notes.replace('\n', "  \n")
            ),
            Format::Tex => format!(
                "{}{}{}",
                crate::table::tex_comment(legend),
                table.to_tex(),
                crate::table::tex_comment(&notes)
            ),
            Format::Text => format!(
                "{}\n{}\n{}",
                crate::generic::wrap_words("", legend),
                table.to_text(),
                notes
                    .lines()
                    .map(|l| crate::generic::wrap_words("", l))
                    .collect::<String>()
            ),
        })
    }
}
