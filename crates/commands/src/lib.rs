//! The handsynth command layer: every command as a typed request and a typed answer, and the
//! answer's renderings beside it. The command line, the web page and the Python package are
//! thin shells over it: each maps its own input (clap arguments, a query string, keyword
//! arguments) to a request, calls the command, and shows the answer.
//!
//! # Map
//!
//! | task | items |
//! |---|---|
//! | every command, by name, with its options | [`COMMANDS`], [`CommandSpec`], [`OptionSpec`], [`ValueKind`] |
//! | a request from name/value pairs (the web's query string) | [`Request::from_query`], [`Query`] |
//! | a request from typed values (the command line, Python) | the `*Request` structs below |
//! | run any request; its answer in any format, its picture, its data table | [`run`] → [`Answer`], [`Answer::render`], [`Answer::svg`], [`Answer::table_csv`] |
//! | the values options take, parsed from text | [`values`] |
//! | the JSON schema of each command's answer (the web API's OpenAPI document) | [`answer_schema`], [`answer_components`] |
//! | how a command fails | [`Error`] |
//! | stop a long command from another thread (the web server's deadline) | [`Cancel`], [`run_cancellable`] |
//! | a lower bound on an answer's size, before it is computed | [`Request::json_bytes_at_least`] |
//!
//! | command | request → answer | function |
//! |---|---|---|
//! | `contacts` (Table 1) | — → [`ContactsAnswer`] | [`contacts()`] |
//! | `hands` (the catalogue of real hands) | — → [`HandsAnswer`] | [`hands()`] |
//! | `mobility` | [`MobilityRequest`] → [`MobilityAnswer`] | [`mobility()`] |
//! | `synthesize` | [`SynthesizeRequest`] → [`SynthesizeAnswer`] | [`synthesize()`] |
//! | `paper-check` | — → [`PaperCheckAnswer`] | [`paper_check()`] |
//! | `workspace` | [`WorkspaceRequest`] → [`WorkspaceAnswer`] | [`workspace()`] |
//! | `criteria` | [`CriteriaRequest`] → [`CriteriaAnswer`] | [`criteria()`] |
//! | `chart` | [`ChartRequest`] → [`ChartAnswer`] | [`chart()`] |
//! | `orientation` | [`OrientationRequest`] → [`OrientationAnswer`] | [`orientation()`] |
//! | `atlas` | [`AtlasRequest`] → [`AtlasAnswer`] | [`atlas()`] |
//! | `optimize` | [`OptimizeRequest`] → [`OptimizeAnswer`] | [`optimize()`] |
//!
//! Every answer is `serde::Serialize`: its JSON is [`Format::Json`]'s rendering. Files are the
//! caller's: an answer gives its picture as SVG text (PNG through
//! [`handsynth_render::svg_to_png`]) and its data table as CSV text, and the caller writes them
//! where it likes.

mod atlas;
mod chart;
mod contacts;
mod criteria;
mod error;
pub mod export;
mod generic;
mod hand;
mod hands;
mod limits;
mod mobility;
mod optimize;
mod options;
mod orientation;
mod paper_check;
mod synthesize;
pub mod table;
pub mod values;
mod workspace;

pub use atlas::{ATLAS, AtlasAnswer, AtlasFiles, AtlasRequest, MAX_GRID, atlas, parse_metric};
pub use chart::{CHART, ChartAnswer, ChartAxis, ChartRequest, Curve, Written, chart};
pub use contacts::{CONTACTS, ContactRow, ContactsAnswer, contacts};
pub use criteria::{CRITERIA, CriteriaAnswer, CriteriaRequest, criteria};
pub use error::{Error, Result, readable};
pub use hand::{ChosenHand, HAND_ONLY, HandFile, HandOptions, OBJECTS, choose, symmetric};
pub use hands::{CouplingRow, FingerRow, HANDS, HandRow, HandsAnswer, StatusRow, hands};
pub use limits::LimitOptions;
pub use mobility::{MOBILITY, MobilityAnswer, MobilityRequest, mobility};
pub use optimize::{
    DesignRow, MAX_STARTS, OPTIMIZE, OPTIMIZE_METRICS, OptimizeAnswer, OptimizeRequest, optimize,
};
pub use options::{CommandSpec, OptionSpec, Query, ValueKind};
pub use orientation::{
    MAX_PROFILE, ORIENTATION, OrientationAnswer, OrientationRequest, orientation, parse_profile,
};
pub use paper_check::{PAPER_CHECK, PaperCheckAnswer, paper_check};
pub use synthesize::{
    CountRow, SYNTHESIZE, StructureRow, SynthesizeAnswer, SynthesizeRequest, synthesize,
};
pub use workspace::{
    ACTUATIONS, ActuationRow, ConstantWorkspaceAnswer, TotalWorkspaceAnswer, WORKSPACE,
    WorkspaceAnswer, WorkspaceRequest, workspace,
};

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use serde::Serialize;
use utoipa::ToSchema;
use utoipa::openapi::{Ref, RefOr, schema::Schema};

/// How an answer is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Format {
    /// Aligned text for a terminal, laid out like the report's tables.
    #[default]
    Text,
    /// JSON, with the field names of ARCHITECTURE.md's contract.
    Json,
    /// Comma-separated values with a header row.
    Csv,
    /// Markdown tables.
    Md,
    /// LaTeX `tabular` environments.
    Tex,
}

/// Every command of the layer, in the order the command line lists them. `report` (a folder of
/// files) and `serve` (the web server) are the command line's own and are not here.
pub const COMMANDS: [&CommandSpec; 11] = [
    &CONTACTS,
    &HANDS,
    &MOBILITY,
    &SYNTHESIZE,
    &PAPER_CHECK,
    &WORKSPACE,
    &CRITERIA,
    &CHART,
    &ORIENTATION,
    &ATLAS,
    &OPTIMIZE,
];

/// The command called `name`.
pub fn command(name: &str) -> Result<&'static CommandSpec> {
    COMMANDS
        .iter()
        .copied()
        .find(|c| c.name == name)
        .ok_or_else(|| {
            let names: Vec<&str> = COMMANDS.iter().map(|c| c.name).collect();
            Error::BadInput(format!(
                "unknown command '{name}': expected one of {}",
                names.join(", ")
            ))
        })
}

/// Any command's request.
#[derive(Debug, Clone, PartialEq)]
pub enum Request {
    /// `contacts`.
    Contacts,
    /// `hands`.
    Hands,
    /// `mobility`.
    Mobility(MobilityRequest),
    /// `synthesize`.
    Synthesize(SynthesizeRequest),
    /// `paper-check`.
    PaperCheck,
    /// `workspace`.
    Workspace(WorkspaceRequest),
    /// `criteria`.
    Criteria(CriteriaRequest),
    /// `chart`.
    Chart(ChartRequest),
    /// `orientation`.
    Orientation(OrientationRequest),
    /// `atlas`.
    Atlas(AtlasRequest),
    /// `optimize`.
    Optimize(OptimizeRequest),
}

impl Request {
    /// The request for `command` that `pairs` (option name without dashes, value as text)
    /// describe, with an uploaded hand file for the commands that take one. Bad values are
    /// refused in the command line's own words.
    pub fn from_query(
        command: &str,
        pairs: &[(String, String)],
        hand: Option<HandFile>,
    ) -> Result<Request> {
        let spec = self::command(command)?;
        if hand.is_some() && !spec.takes_hand {
            return Err(Error::BadInput(format!("'{command}' takes no hand file")));
        }
        let query = Query::new(spec, pairs)?;
        Ok(match spec.name {
            "contacts" => Request::Contacts,
            "hands" => Request::Hands,
            "mobility" => Request::Mobility(MobilityRequest::from_query(&query)?),
            "synthesize" => Request::Synthesize(SynthesizeRequest::from_query(&query)?),
            "paper-check" => Request::PaperCheck,
            "workspace" => Request::Workspace(WorkspaceRequest::from_query(&query, hand)?),
            "criteria" => Request::Criteria(CriteriaRequest::from_query(&query)?),
            "chart" => Request::Chart(ChartRequest::from_query(&query)?),
            "orientation" => Request::Orientation(OrientationRequest::from_query(&query, hand)?),
            "atlas" => Request::Atlas(AtlasRequest::from_query(&query)?),
            _ => Request::Optimize(OptimizeRequest::from_query(&query, hand)?),
        })
    }

    /// A lower bound on the size in bytes of the answer's JSON ([`Format::Json`]), computed
    /// without building the answer, for the answers whose size a request can make unbounded:
    /// `synthesize`'s listing (its structures are counted first, by the same search with no
    /// allocation a structure, itself bounded by its node budget). 0 for the others, whose size
    /// their options bound. Fails as the command would on a request it refuses.
    pub fn json_bytes_at_least(&self) -> Result<u64> {
        match self {
            Request::Synthesize(r) => synthesize::json_bytes_at_least(r),
            _ => Ok(0),
        }
    }

    /// Its command.
    pub fn spec(&self) -> &'static CommandSpec {
        match self {
            Request::Contacts => &CONTACTS,
            Request::Hands => &HANDS,
            Request::Mobility(_) => &MOBILITY,
            Request::Synthesize(_) => &SYNTHESIZE,
            Request::PaperCheck => &PAPER_CHECK,
            Request::Workspace(_) => &WORKSPACE,
            Request::Criteria(_) => &CRITERIA,
            Request::Chart(_) => &CHART,
            Request::Orientation(_) => &ORIENTATION,
            Request::Atlas(_) => &ATLAS,
            Request::Optimize(_) => &OPTIMIZE,
        }
    }
}

/// Any command's answer. Its JSON is the inner answer's.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
#[serde(untagged)]
#[allow(clippy::large_enum_variant)]
pub enum Answer {
    /// `contacts`.
    Contacts(ContactsAnswer),
    /// `hands`.
    Hands(HandsAnswer),
    /// `mobility`.
    Mobility(MobilityAnswer),
    /// `synthesize`.
    Synthesize(SynthesizeAnswer),
    /// `paper-check`.
    PaperCheck(PaperCheckAnswer),
    /// `workspace`.
    Workspace(WorkspaceAnswer),
    /// `criteria`.
    Criteria(CriteriaAnswer),
    /// `chart`.
    Chart(ChartAnswer),
    /// `orientation`.
    Orientation(OrientationAnswer),
    /// `atlas`.
    Atlas(AtlasAnswer),
    /// `optimize`.
    Optimize(OptimizeAnswer),
}

/// The JSON schema of `command`'s answer, as [`Format::Json`] writes it: a reference to one of
/// [`answer_components`] (`#/components/schemas/<Name>`). `/api/openapi.json` declares it as the
/// body of the command's JSON answers.
pub fn answer_schema(command: &str) -> Result<RefOr<Schema>> {
    let spec = self::command(command)?;
    Ok(RefOr::Ref(
        Ref::from_schema_name((answer_type(spec).name)()),
    ))
}

/// Every named schema the answers' schemas refer to, each once, by name: the
/// `components.schemas` of an OpenAPI document that uses [`answer_schema`].
pub fn answer_components() -> BTreeMap<String, RefOr<Schema>> {
    let mut all = Vec::new();
    for spec in COMMANDS {
        (answer_type(spec).collect)(&mut all);
    }
    all.into_iter().collect()
}

/// An answer type's schema name and the function that collects its schema with every schema
/// it refers to.
struct AnswerType {
    name: fn() -> Cow<'static, str>,
    collect: fn(&mut Vec<(String, RefOr<Schema>)>),
}

impl AnswerType {
    fn of<T: ToSchema>() -> AnswerType {
        AnswerType {
            name: T::name,
            collect: |out| {
                out.push((T::name().into_owned(), T::schema()));
                T::schemas(out);
            },
        }
    }
}

/// The answer type of each command, as [`run`] gives it.
fn answer_type(spec: &CommandSpec) -> AnswerType {
    match spec.name {
        "contacts" => AnswerType::of::<ContactsAnswer>(),
        "hands" => AnswerType::of::<HandsAnswer>(),
        "mobility" => AnswerType::of::<MobilityAnswer>(),
        "synthesize" => AnswerType::of::<SynthesizeAnswer>(),
        "paper-check" => AnswerType::of::<PaperCheckAnswer>(),
        "workspace" => AnswerType::of::<WorkspaceAnswer>(),
        "criteria" => AnswerType::of::<CriteriaAnswer>(),
        "chart" => AnswerType::of::<ChartAnswer>(),
        "orientation" => AnswerType::of::<OrientationAnswer>(),
        "atlas" => AnswerType::of::<AtlasAnswer>(),
        _ => AnswerType::of::<OptimizeAnswer>(),
    }
}

/// A request to stop a command that is running on another thread: the web server sets it when
/// it has answered a request 503 (out of time) or the client has gone, and the long commands
/// check it between steps of their work and stop with [`Cancel::STOPPED`]. The command line
/// uses [`Cancel::never`] (through [`run`] and the command functions).
///
/// Where a command checks: before and after every command ([`run_cancellable`]); `synthesize`
/// between its search, its check against the closed form and its listing, and every
/// [`Cancel::EVERY`] structures of the listing; `paper-check` between its checks and before
/// every structure of its screw-theory check (its survey of the criteria, a fixed amount of
/// work, runs to its end); `orientation` between the orientations and the profile. The steps
/// between two checks are bounded by the commands' own limits (the search's node budget, the
/// grid and profile sizes the web allows).
#[derive(Debug, Clone, Default)]
pub struct Cancel(Option<Arc<AtomicBool>>);

impl Cancel {
    /// The message of a command that was stopped.
    pub const STOPPED: &'static str = "the command was stopped: its caller no longer waits for it";
    /// Items a loop handles between two checks.
    pub const EVERY: usize = 4096;

    /// One that nobody can set: the command line's.
    pub const fn never() -> Cancel {
        Cancel(None)
    }

    /// A new one, not set; clones share it.
    pub fn new() -> Cancel {
        Cancel(Some(Arc::new(AtomicBool::new(false))))
    }

    /// Sets it: every command checking it (or a clone) stops at its next check.
    pub fn cancel(&self) {
        if let Some(flag) = &self.0 {
            flag.store(true, Ordering::Relaxed);
        }
    }

    /// Whether it was set.
    pub fn is_cancelled(&self) -> bool {
        self.0.as_ref().is_some_and(|f| f.load(Ordering::Relaxed))
    }

    /// `Err(Error::Internal(STOPPED))` once it is set.
    pub fn check(&self) -> Result<()> {
        if self.is_cancelled() {
            return Err(Error::Internal(Cancel::STOPPED.to_owned()));
        }
        Ok(())
    }
}

/// Runs any request (an atlas without progress reports), never stopped.
pub fn run(request: &Request) -> Result<Answer> {
    run_cancellable(request, &Cancel::never())
}

/// [`run`], stopping with an error soon after `cancel` is set (see [`Cancel`] for where).
pub fn run_cancellable(request: &Request, cancel: &Cancel) -> Result<Answer> {
    cancel.check()?;
    let answer = match request {
        Request::Contacts => Answer::Contacts(contacts()),
        Request::Hands => Answer::Hands(hands()?),
        Request::Mobility(r) => Answer::Mobility(mobility(r)?),
        Request::Synthesize(r) => {
            Answer::Synthesize(synthesize::synthesize_cancellable(r, cancel)?)
        }
        Request::PaperCheck => Answer::PaperCheck(paper_check::paper_check_cancellable(cancel)?),
        Request::Workspace(r) => Answer::Workspace(workspace(r)?),
        Request::Criteria(r) => Answer::Criteria(criteria(r)?),
        Request::Chart(r) => Answer::Chart(chart(r)?),
        Request::Orientation(r) => {
            Answer::Orientation(orientation::orientation_cancellable(r, cancel)?)
        }
        Request::Atlas(r) => Answer::Atlas(atlas(r, &|_| {})?),
        Request::Optimize(r) => Answer::Optimize(optimize(r, &|_| {})?),
    };
    cancel.check()?;
    Ok(answer)
}

impl Answer {
    /// The answer in `format`.
    pub fn render(&self, format: Format) -> Result<String> {
        match self {
            Answer::Contacts(a) => a.render(format),
            Answer::Hands(a) => a.render(format),
            Answer::Mobility(a) => a.render(format),
            Answer::Synthesize(a) => a.render(format),
            Answer::PaperCheck(a) => a.render(format),
            Answer::Workspace(a) => a.render(format),
            Answer::Criteria(a) => a.render(format),
            Answer::Chart(a) => a.render(format),
            Answer::Orientation(a) => a.render(format),
            Answer::Atlas(a) => a.render(format),
            Answer::Optimize(a) => a.render(format),
        }
    }

    /// Its picture as an SVG document, for the commands that draw one.
    pub fn svg(&self) -> Option<String> {
        match self {
            Answer::Workspace(a) => Some(a.svg()),
            Answer::Chart(a) => Some(a.svg()),
            Answer::Orientation(a) => Some(a.svg()),
            Answer::Atlas(a) => Some(a.svg()),
            Answer::Optimize(a) => Some(a.svg()),
            _ => None,
        }
    }

    /// Its data table as CSV, for the commands that have one beside their answer (`atlas`).
    pub fn table_csv(&self) -> Option<String> {
        match self {
            Answer::Atlas(a) => Some(a.table_csv()),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cancelled_request_stops_and_a_never_cancelled_one_cannot_be() {
        let cancel = Cancel::new();
        assert!(run_cancellable(&Request::Contacts, &cancel).is_ok());
        cancel.cancel();
        for request in [
            Request::Contacts,
            Request::PaperCheck,
            Request::Synthesize(SynthesizeRequest::default()),
        ] {
            let e = run_cancellable(&request, &cancel).expect_err("stopped");
            assert_eq!(e.message(), Cancel::STOPPED);
        }
        let never = Cancel::never();
        never.cancel();
        assert!(!never.is_cancelled() && never.check().is_ok());
    }

    /// utoipa names a schema by its type's last path segment, and [`answer_components`] keeps
    /// one schema a name: two different types of one name (`Tolerance` of the workspace and of
    /// the screw check) would lose one of them without a word.
    #[test]
    fn no_two_answer_types_share_a_schema_name() {
        let mut all = Vec::new();
        for spec in COMMANDS {
            (answer_type(spec).collect)(&mut all);
        }
        for (i, (name, schema)) in all.iter().enumerate() {
            for (other_name, other) in &all[..i] {
                assert!(
                    name != other_name || schema == other,
                    "two different schemas named {name}"
                );
            }
        }
        assert_eq!(answer_components().len(), {
            let mut names: Vec<&String> = all.iter().map(|(n, _)| n).collect();
            names.sort();
            names.dedup();
            names.len()
        });
    }
}
