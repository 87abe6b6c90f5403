//! The catalogue of real hands: `hands.toml` (in this crate's folder, the data and its sources
//! in one file), read into typed hands and checked once.
//!
//! | item | what |
//! |---|---|
//! | [`catalogue`] | every hand, in the file's order |
//! | [`find`] | one hand by name, or an error naming the ones there are |
//! | [`CatalogueHand`] | fingers, [`Coupling`]s, actuators, contact, sources, and how sure each fact is ([`Status`]) |
//! | [`CatalogueHand::mobility`], [`CatalogueHand::independent_mobility`] | Grübler's count with every joint, and with each rigid coupling one freedom fewer |
//!
//! A coupling is a linear constraint on joint rates ([`CouplingKind::Rigid`]: one joint's rate a
//! fixed multiple of another's) or one actuator driving several joints through a differential
//! ([`CouplingKind::Underactuated`]: no constraint on the rates). ARCHITECTURE.md, "Real hands",
//! says how the counts and the generic check use them.

use std::sync::OnceLock;

use handsynth_synthesis::{ContactType, Finger, Space};
use serde::{Deserialize, Serialize};

/// The data file, compiled in.
const DATA: &str = include_str!("../hands.toml");

/// What can be wrong with the catalogue file, or with a name asked for.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// The file does not parse, or a hand in it does not make sense.
    #[error("the catalogue (crates/catalogue/hands.toml): {0}")]
    Data(String),
    /// No hand of that name.
    #[error("'{name}' is not a catalogued hand: expected one of {known}")]
    Unknown {
        /// The name asked for.
        name: String,
        /// The names there are, comma-separated.
        known: String,
    },
}

/// How sure a fact of the catalogue is (the file's header says what each means).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Certainty {
    /// Read in the maker's documentation, a published model file or the paper itself.
    Confirmed,
    /// Read only in a third party's summary.
    Secondary,
    /// General knowledge; no source readable here says it.
    Unconfirmed,
    /// Follows from confirmed facts by a step the notes state.
    Inferred,
    /// handsynth's modelling choice.
    Choice,
}

impl Certainty {
    /// Its word in the file.
    pub fn word(self) -> &'static str {
        match self {
            Certainty::Confirmed => "confirmed",
            Certainty::Secondary => "secondary",
            Certainty::Unconfirmed => "unconfirmed",
            Certainty::Inferred => "inferred",
            Certainty::Choice => "choice",
        }
    }
}

/// How sure each kind of fact of a hand is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Status {
    /// The number of fingers.
    pub fingers: Certainty,
    /// The joints of each finger.
    pub joints: Certainty,
    /// The couplings (or that there are none).
    pub couplings: Certainty,
    /// The number of actuators.
    pub actuators: Certainty,
    /// The fingertip contact.
    pub contact: Certainty,
}

/// One finger: its name and its revolute joints.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CatalogueFinger {
    /// Its name in the sources (`thumb`, `F1`).
    pub name: String,
    /// Revolute joints, palm to tip.
    pub joints: u32,
}

/// What a coupling does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CouplingKind {
    /// `to`'s rate is `ratio` times `from`'s: one freedom fewer.
    Rigid,
    /// One actuator drives both through a differential: the rates stay free.
    Underactuated,
}

/// A joint of a hand: its finger's index and its own, from 0, palm to tip.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct JointRef {
    /// The finger, in the hand's order.
    pub finger: usize,
    /// The joint, palm to tip.
    pub joint: usize,
}

/// Two joints coupled.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Coupling {
    /// Rigid or underactuated.
    pub kind: CouplingKind,
    /// The driving joint.
    pub from: JointRef,
    /// The driven joint.
    pub to: JointRef,
    /// `to`'s rate over `from`'s (rigid couplings only).
    pub ratio: Option<f64>,
    /// `FINGER.INDEX` of each, as the file writes them.
    pub joints: [String; 2],
    /// Why, in the sources' words.
    pub why: String,
}

/// A real hand.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CatalogueHand {
    /// Its name on the command line: `barrett-bh8`.
    pub name: String,
    /// Its full name.
    pub full_name: String,
    /// Where its facts come from.
    pub sources: Vec<String>,
    /// Its fingers, in the file's order.
    pub fingers: Vec<CatalogueFinger>,
    /// Its couplings.
    pub couplings: Vec<Coupling>,
    /// Its actuators (motors, or pneumatic actuators).
    pub actuators: u32,
    /// The fingertip contact it is analysed with.
    pub contact: ContactType,
    /// How sure each fact is.
    pub status: Status,
    /// What the facts rest on, and what was chosen.
    pub notes: String,
}

impl CatalogueHand {
    /// Every finger's joints, in order.
    pub fn joints(&self) -> Vec<u32> {
        self.fingers.iter().map(|f| f.joints).collect()
    }

    /// The fingers as the synthesis sees them in `space`: joints and the contact's freedoms.
    pub fn structure(&self, space: Space) -> Vec<Finger> {
        let dof = self.contact.dof(space).unwrap_or(0);
        self.fingers
            .iter()
            .map(|f| Finger::new(f.joints, dof))
            .collect()
    }

    /// The rigid couplings: each a constraint on the joint rates.
    pub fn rigid_couplings(&self) -> usize {
        self.couplings
            .iter()
            .filter(|c| c.kind == CouplingKind::Rigid)
            .count()
    }

    /// Grübler's count (the report's Eq. 2) with every joint.
    pub fn mobility(&self, space: Space) -> i64 {
        handsynth_synthesis::mobility(space, &self.structure(space))
    }

    /// Grübler's count with each rigid coupling one freedom fewer: the freedoms the joints
    /// have once coupled, if the constraints are independent (the generic check says whether
    /// they are).
    pub fn independent_mobility(&self, space: Space) -> i64 {
        self.mobility(space) - self.rigid_couplings() as i64
    }
}

/// The file's own shapes, before their names are checked.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    hand: Vec<RawHand>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawHand {
    name: String,
    full_name: String,
    sources: Vec<String>,
    fingers: Vec<CatalogueFinger>,
    #[serde(default)]
    couplings: Vec<RawCoupling>,
    actuators: u32,
    contact: String,
    status: Status,
    notes: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCoupling {
    kind: CouplingKind,
    from: String,
    to: String,
    ratio: Option<f64>,
    why: String,
}

/// Reads and checks the catalogue's text.
fn parse(text: &str) -> Result<Vec<CatalogueHand>, Error> {
    let file: File = toml::from_str(text).map_err(|e| Error::Data(e.to_string()))?;
    let mut hands: Vec<CatalogueHand> = Vec::with_capacity(file.hand.len());
    for raw in file.hand {
        let bad = |why: String| Error::Data(format!("hand '{}': {why}", raw.name));
        if raw.name.is_empty()
            || !raw
                .name
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
        {
            return Err(bad(
                "a name is lowercase letters, digits and dashes".to_owned()
            ));
        }
        if hands.iter().any(|h| h.name == raw.name) {
            return Err(bad("named twice".to_owned()));
        }
        if raw.sources.is_empty() {
            return Err(bad("no source".to_owned()));
        }
        if raw.fingers.is_empty() || raw.fingers.iter().any(|f| f.joints == 0) {
            return Err(bad(
                "every finger needs a joint, and a hand a finger".to_owned()
            ));
        }
        for (i, f) in raw.fingers.iter().enumerate() {
            if raw.fingers[..i].iter().any(|g| g.name == f.name) || f.name.contains('.') {
                return Err(bad(format!(
                    "finger name '{}' repeated or with a dot",
                    f.name
                )));
            }
        }
        let joint = |text: &str| -> Result<JointRef, Error> {
            let (finger, index) = text
                .split_once('.')
                .ok_or_else(|| bad(format!("joint '{text}': expected FINGER.INDEX")))?;
            let finger = raw
                .fingers
                .iter()
                .position(|f| f.name == finger)
                .ok_or_else(|| bad(format!("joint '{text}': no finger '{finger}'")))?;
            let joint: usize = index
                .parse()
                .ok()
                .filter(|&j| j < raw.fingers[finger].joints as usize)
                .ok_or_else(|| bad(format!("joint '{text}': no joint {index} in that finger")))?;
            Ok(JointRef { finger, joint })
        };
        let mut couplings = Vec::with_capacity(raw.couplings.len());
        for c in &raw.couplings {
            let (from, to) = (joint(&c.from)?, joint(&c.to)?);
            if from == to {
                return Err(bad(format!("coupling of '{}' with itself", c.from)));
            }
            match (c.kind, c.ratio) {
                (CouplingKind::Rigid, Some(r)) if r.is_finite() && r != 0.0 => {}
                (CouplingKind::Underactuated, None) => {}
                _ => {
                    return Err(bad(format!(
                        "coupling {} → {}: a rigid coupling needs a finite non-zero ratio, an underactuated one none",
                        c.from, c.to
                    )));
                }
            }
            couplings.push(Coupling {
                kind: c.kind,
                from,
                to,
                ratio: c.ratio,
                joints: [c.from.clone(), c.to.clone()],
                why: c.why.clone(),
            });
        }
        let contact = ContactType::from_name(&raw.contact).map_err(|e| bad(e.to_string()))?;
        hands.push(CatalogueHand {
            name: raw.name,
            full_name: raw.full_name,
            sources: raw.sources,
            fingers: raw.fingers,
            couplings,
            actuators: raw.actuators,
            contact,
            status: raw.status,
            notes: raw.notes,
        });
    }
    Ok(hands)
}

/// Every catalogued hand, in the file's order. The file is checked by this crate's tests, so
/// an error here is a defect of the build, reported, not a panic.
pub fn catalogue() -> Result<&'static [CatalogueHand], Error> {
    static HANDS: OnceLock<Result<Vec<CatalogueHand>, Error>> = OnceLock::new();
    HANDS
        .get_or_init(|| parse(DATA))
        .as_ref()
        .map(Vec::as_slice)
        .map_err(Clone::clone)
}

/// The hand called `name`.
pub fn find(name: &str) -> Result<&'static CatalogueHand, Error> {
    let hands = catalogue()?;
    hands
        .iter()
        .find(|h| h.name == name)
        .ok_or_else(|| Error::Unknown {
            name: name.to_owned(),
            known: hands
                .iter()
                .map(|h| h.name.as_str())
                .collect::<Vec<_>>()
                .join(", "),
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_file_reads_and_holds_the_eight_hands_the_issue_names() {
        let names: Vec<&str> = catalogue()
            .expect("reads")
            .iter()
            .map(|h| h.name.as_str())
            .collect();
        assert_eq!(
            names,
            [
                "stanford-jpl",
                "utah-mit",
                "barrett-bh8",
                "dlr-ii",
                "shadow",
                "allegro",
                "leap",
                "trifinger"
            ]
        );
    }

    #[test]
    fn counts_follow_grubler_and_the_couplings() {
        let count = |name: &str| {
            let h = find(name).expect("catalogued");
            (
                h.mobility(Space::Spatial),
                h.independent_mobility(Space::Spatial),
            )
        };
        // 6 + ΣN − Σ(6 − 3), point contacts with friction.
        assert_eq!(count("stanford-jpl"), (6, 6));
        assert_eq!(count("trifinger"), (6, 6));
        assert_eq!(count("allegro"), (10, 10));
        // 8 joints: 6 + 8 − 9 = 5; the spread and three TorqueSwitches take 4.
        assert_eq!(count("barrett-bh8"), (5, 1));
        // 17 joints: 6 + 17 − 12 = 11; four 1:1 couplings.
        assert_eq!(count("dlr-ii"), (11, 7));
        // Underactuated couplings leave the rates free.
        assert_eq!(count("shadow"), (13, 13));
    }

    #[test]
    fn a_bad_file_is_refused_with_the_hand_named() {
        let good = "[[hand]]\nname = \"h\"\nfull_name = \"H\"\nsources = [\"s\"]\nfingers = [{ name = \"a\", joints = 2 }]\nactuators = 2\ncontact = \"point-friction\"\nstatus = { fingers = \"confirmed\", joints = \"confirmed\", couplings = \"confirmed\", actuators = \"confirmed\", contact = \"choice\" }\nnotes = \"\"\n";
        assert_eq!(parse(good).map(|h| h.len()), Ok(1));
        for (change, why) in [
            (
                "joints = 2 }]",
                "joints = 2 }]\ncouplings = [{ kind = \"rigid\", from = \"a.0\", to = \"a.2\", ratio = 1.0, why = \"\" }]",
            ),
            (
                "joints = 2 }]",
                "joints = 2 }]\ncouplings = [{ kind = \"rigid\", from = \"a.0\", to = \"a.1\", why = \"\" }]",
            ),
            ("\"point-friction\"", "\"glue\""),
            ("sources = [\"s\"]", "sources = []"),
        ] {
            let text = good.replace(change, why);
            let e = parse(&text).expect_err(&text);
            assert!(e.to_string().contains("hand 'h'"), "{e}");
        }
        assert!(matches!(find("nothing"), Err(Error::Unknown { .. })));
    }
}
