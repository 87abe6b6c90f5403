//! `optimize`: the dimensions of the report's symmetric hand that maximise a metric, every
//! dimension given as a range a variable ([`handsynth_design`]), with the best cell of an atlas
//! over the same space beside the optimum, and the convergence as a picture.

use std::sync::atomic::AtomicBool;
use std::time::Instant;

use handsynth_actuation::Actuated;
use handsynth_design::{
    AtlasCheck, DesignSpace, Dimension, FREE_GRID, HandSpace, MAP_GRID, Metric, Objective, Run,
    Settings, VOLUME_STEP_DEG, optimize as maximise, optimize_hand,
};
use handsynth_workspace::degrees_to_radians;
use serde::Serialize;

use crate::Format;
use crate::error::{Error, Result, bad_value};
use crate::hand::HandFile;
use crate::options::{CommandSpec, OptionSpec, Query, ValueKind};
use crate::table::{Table, json, markdown_text, num, tex_comment};
use crate::values::{
    parse_angle, parse_angle_range, parse_choice, parse_count, parse_dimension, parse_dimensions,
    parse_length, parse_seed,
};

/// The words `--metric` takes.
pub const OPTIMIZE_METRICS: [&str; 6] = [
    "area",
    "orientation",
    "total-area",
    "volume",
    "singularity-free",
    "gci",
];

/// The joints `--actuated` drives for the actuated metrics.
const DRIVEN: [&str; 2] = ["base", "elbow"];

/// The most `--starts`.
pub const MAX_STARTS: u32 = 64;

const OPTIMIZE_OWN: [OptionSpec; 11] = [
    OptionSpec::new(
        "metric",
        ValueKind::Choice(&OPTIMIZE_METRICS),
        "What to maximise: area at --phi, orientation (the total orientation range, degrees), total-area over --phi-range, volume (∫ area dφ over --phi-range, a full turn by default), singularity-free (the area free of Type II loci about the pose shown, at --phi) or gci (the global conditioning index at --phi), the last two with --actuated.",
    )
    .with_default("area"),
    OptionSpec::new(
        "phi",
        ValueKind::Angle,
        "Orientation φ of the object, degrees, for area, singularity-free and gci [default: 0].",
    ),
    OptionSpec::new(
        "phi-range",
        ValueKind::AngleRange,
        "Orientations A..B, degrees: for total-area (required) and volume (default: a full turn).",
    ),
    OptionSpec::new(
        "base-side",
        ValueKind::Dimension,
        "Side L of the base triangle, or a range A..B: a variable (or --hand FILE, any hand whose numbers written \"A..B\" are the variables).",
    )
    .with_example("0.5..2"),
    OptionSpec::new(
        "links",
        ValueKind::Dimensions,
        "Link lengths l1,l2 of every finger, each a length or a range A..B (a variable).",
    )
    .with_example("0.1..0.9,0.1..0.9"),
    OptionSpec::new(
        "grasp-radius",
        ValueKind::Dimension,
        "Circumradius l3 of the grasp triangle (the object's size), or a range A..B: a variable.",
    )
    .with_example("0.3"),
    OptionSpec::new(
        "total-length",
        ValueKind::Length,
        "Fix l1 + l2 to this length: l2 is what l1 leaves of it (the design trades their ratio).",
    )
    .with_example("1"),
    OptionSpec::new(
        "actuated",
        ValueKind::Choice(&DRIVEN),
        "The joint driven on every finger, for singularity-free and gci [default: base].",
    ),
    OptionSpec::new(
        "seed",
        ValueKind::Seed,
        "Seed of the starts after the first (the space's centre) [default: 1].",
    ),
    OptionSpec::new(
        "starts",
        ValueKind::Count,
        "Nelder–Mead starts, 1 to 64 [default: 8].",
    ),
    OptionSpec::new(
        "max-iterations",
        ValueKind::Count,
        "Nelder–Mead iterations a start, at most, 1 to 10000 [default: 300].",
    ),
];

/// `optimize`: its options.
pub const OPTIMIZE: CommandSpec = CommandSpec {
    name: "optimize",
    about: "The dimensions of the report's symmetric hand that maximise a metric: every dimension given as a range A..B is a variable; seeded multi-start Nelder–Mead, beside the best cell of an atlas over the same space.",
    groups: &[&OPTIMIZE_OWN],
    takes_hand: true,
    draws: true,
    tabulates: false,
};

/// An optimisation of the report's symmetric hand.
#[derive(Debug, Clone, PartialEq)]
pub struct OptimizeRequest {
    /// One of [`OPTIMIZE_METRICS`].
    pub metric: String,
    /// Degrees.
    pub phi: Option<f64>,
    /// Degrees.
    pub phi_range: Option<(f64, f64)>,
    /// `L`: `(A, B)`, equal when fixed (the symmetric hand).
    pub base_side: Option<(f64, f64)>,
    /// `l1`, `l2`, each `(A, B)` (the symmetric hand).
    pub links: Option<Vec<(f64, f64)>>,
    /// `l3` (the symmetric hand).
    pub grasp_radius: Option<(f64, f64)>,
    /// Instead of the symmetric hand: a hand file whose numbers written `"A..B"` are the
    /// variables.
    pub hand: Option<HandFile>,
    /// `l1 + l2`, if fixed.
    pub total_length: Option<f64>,
    /// `base` or `elbow`.
    pub actuated: Option<String>,
    /// Default 1.
    pub seed: Option<u64>,
    /// Default 8.
    pub starts: Option<u32>,
    /// Default 300.
    pub max_iterations: Option<u32>,
}

impl OptimizeRequest {
    /// The request a query describes.
    pub fn from_query(query: &Query, hand: Option<HandFile>) -> Result<OptimizeRequest> {
        Ok(OptimizeRequest {
            metric: query.value_or("metric", |t| parse_choice(t, &OPTIMIZE_METRICS))?,
            phi: query.value("phi", parse_angle)?,
            phi_range: query.value("phi-range", parse_angle_range)?,
            base_side: query.value("base-side", parse_dimension)?,
            links: query.value("links", parse_dimensions)?,
            grasp_radius: query.value("grasp-radius", parse_dimension)?,
            hand,
            total_length: query.value("total-length", parse_length)?,
            actuated: query.value("actuated", |t| parse_choice(t, &DRIVEN))?,
            seed: query.value("seed", parse_seed)?,
            starts: query.value("starts", parse_count)?,
            max_iterations: query.value("max-iterations", parse_count)?,
        })
    }

    /// The metric.
    pub fn metric(&self) -> Result<Metric> {
        Metric::ALL
            .into_iter()
            .find(|m| m.name() == self.metric)
            .ok_or_else(|| {
                bad_value(
                    "--metric",
                    &self.metric,
                    format!("expected one of {}", OPTIMIZE_METRICS.join(", ")),
                )
            })
    }

    /// Whether its metric traces the singularity loci or the conditioning map of every design
    /// (seconds of work, not milliseconds).
    pub fn is_actuated(&self) -> bool {
        matches!(self.metric.as_str(), "singularity-free" | "gci")
    }

    /// The space, the objective and the settings, every option checked against the metric.
    fn parts(&self) -> Result<(Searched, Objective, Settings)> {
        let metric = self.metric()?;
        let given: Vec<&str> = [
            ("--base-side", self.base_side.is_some()),
            ("--links", self.links.is_some()),
            ("--grasp-radius", self.grasp_radius.is_some()),
            ("--total-length", self.total_length.is_some()),
        ]
        .into_iter()
        .filter(|(_, g)| *g)
        .map(|(n, _)| n)
        .collect();
        let searched = match (&self.hand, &self.base_side, &self.links, &self.grasp_radius) {
            (Some(file), ..) => {
                if !given.is_empty() {
                    return Err(Error::BadInput(format!(
                        "{}: the hand file gives the hand (its numbers written \"A..B\" are the variables): give --hand or the symmetric hand's dimensions, not both",
                        given.join(", ")
                    )));
                }
                Searched::File(
                    HandSpace::parse(&file.text)
                        .map_err(|e| Error::BadInput(format!("hand file '{}': {e}", file.name)))?,
                )
            }
            (None, Some(base), Some(links), Some(l3)) => {
                Searched::Symmetric(self.symmetric(*base, links, *l3)?)
            }
            _ => {
                let missing: Vec<&str> = [
                    ("--base-side", self.base_side.is_none()),
                    ("--links", self.links.is_none()),
                    ("--grasp-radius", self.grasp_radius.is_none()),
                ]
                .into_iter()
                .filter(|(_, m)| *m)
                .map(|(n, _)| n)
                .collect();
                return Err(Error::BadInput(format!(
                    "missing {}: give the symmetric hand's --base-side, --links and --grasp-radius (ranges A..B are the variables), or --hand FILE",
                    missing.join(", ")
                )));
            }
        };
        let (objective, settings) = self.objective_and_settings(metric)?;
        Ok((searched, objective, settings))
    }

    /// The symmetric hand's space.
    fn symmetric(
        &self,
        base_side: (f64, f64),
        links: &[(f64, f64)],
        grasp_radius: (f64, f64),
    ) -> Result<DesignSpace> {
        let [l1, l2] = links[..] else {
            return Err(bad_value(
                "--links",
                links
                    .iter()
                    .map(|(a, b)| {
                        if a == b {
                            num(*a, 12)
                        } else {
                            format!("{a}..{b}")
                        }
                    })
                    .collect::<Vec<_>>()
                    .join(","),
                "expected two, l1,l2 (each a length or a range A..B)",
            ));
        };
        let dimension = |(a, b): (f64, f64)| {
            if a == b {
                Dimension::Fixed(a)
            } else {
                Dimension::Between(a, b)
            }
        };
        let space = DesignSpace {
            base_side: dimension(base_side),
            l1: dimension(l1),
            l2: dimension(l2),
            grasp_radius: dimension(grasp_radius),
            total_length: self.total_length,
        };
        Ok(space)
    }

    /// The objective and the settings, every option checked against the metric.
    fn objective_and_settings(&self, metric: Metric) -> Result<(Objective, Settings)> {
        let uses_phi = matches!(metric, Metric::Area | Metric::SingularityFree | Metric::Gci);
        if let (false, Some(phi)) = (uses_phi, self.phi) {
            return Err(bad_value(
                "--phi",
                phi,
                format!("--metric {} does not take an orientation", metric.name()),
            ));
        }
        let uses_range = matches!(metric, Metric::TotalArea | Metric::Volume);
        if let (false, Some((a, b))) = (uses_range, self.phi_range) {
            return Err(bad_value(
                "--phi-range",
                format!("{a}..{b}"),
                format!(
                    "--metric {} does not take a range (total-area and volume do)",
                    metric.name()
                ),
            ));
        }
        if metric == Metric::TotalArea && self.phi_range.is_none() {
            return Err(Error::BadInput(
                "--metric total-area needs --phi-range A..B".to_owned(),
            ));
        }
        if let (false, Some(a)) = (self.is_actuated(), &self.actuated) {
            return Err(bad_value(
                "--actuated",
                a,
                format!(
                    "--metric {} needs no actuation (singularity-free and gci do)",
                    metric.name()
                ),
            ));
        }
        let starts = self.starts.unwrap_or(8);
        if !(1..=MAX_STARTS).contains(&starts) {
            return Err(bad_value(
                "--starts",
                starts,
                format!("expected 1 to {MAX_STARTS}"),
            ));
        }
        let iterations = self.max_iterations.unwrap_or(300);
        if !(1..=10_000).contains(&iterations) {
            return Err(bad_value(
                "--max-iterations",
                iterations,
                "expected 1 to 10000",
            ));
        }
        let objective = Objective {
            metric,
            phi: degrees_to_radians(self.phi.unwrap_or(0.0)),
            phi_range: self
                .phi_range
                .map(|(a, b)| (degrees_to_radians(a), degrees_to_radians(b))),
            actuated: match self.actuated.as_deref() {
                Some("elbow") => Actuated::Elbow,
                _ => Actuated::Base,
            },
        };
        let settings = Settings {
            seed: self.seed.unwrap_or(1),
            starts: starts as usize,
            max_iterations: u64::from(iterations),
            ..Settings::default()
        };
        Ok((objective, settings))
    }

    /// Checks everything a request can be refused for, before any work.
    pub fn validate(&self) -> Result<()> {
        match self.parts()?.0 {
            Searched::Symmetric(space) => space
                .variables()
                .map(|_| ())
                .map_err(|e| Error::BadInput(e.to_string())),
            Searched::File(_) => Ok(()),
        }
    }
}

/// What an optimisation searches: the symmetric hand's dimensions, or a hand file's ranges.
enum Searched {
    Symmetric(DesignSpace),
    File(HandSpace),
}

/// The best design, with the ratios a designer reads.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct DesignRow {
    /// `L`, the side of the base triangle.
    pub base_side: f64,
    /// `l1`.
    pub l1: f64,
    /// `l2`.
    pub l2: f64,
    /// `l3`, the grasp triangle's circumradius.
    pub l3: f64,
    /// `l2 / l1`.
    pub l2_over_l1: f64,
    /// The palm against the object: `L / l3` (the base triangle's side over the grasp
    /// triangle's circumradius; `null` for a point object).
    pub palm_over_object: Option<f64>,
}

/// What `optimize` found.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct OptimizeAnswer {
    /// The metric's name.
    pub metric: &'static str,
    /// Its value at the best design.
    pub value: f64,
    /// The best design of the symmetric hand (`null` for a hand file: see `best` and
    /// `hand_toml`).
    pub design: Option<DesignRow>,
    /// The variables' values at the best design, in order.
    pub best: Vec<f64>,
    /// For a hand file: the best hand, as a hand file.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hand_toml: Option<String>,
    /// The orientation of the metric, degrees, where it takes one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub phi_deg: Option<f64>,
    /// The range of the metric, degrees, where it takes one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub phi_range_deg: Option<[f64; 2]>,
    /// The driven joint, for the actuated metrics.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub actuated: Option<&'static str>,
    /// The variables, by name (`base_side`, `l1`, `l2`, `l3`; for a hand file where each range
    /// stands, `finger[2].links[1]`, 1-based), and their bounds.
    pub variables: Vec<String>,
    /// Their bounds, in order.
    pub bounds: Vec<[f64; 2]>,
    /// `l1 + l2`, if fixed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub total_length: Option<f64>,
    /// Evaluations of the metric over every start.
    pub evaluations: usize,
    /// The seed of the starts.
    pub seed: u64,
    /// Each start's run (the first from the space's centre).
    pub runs: Vec<Run>,
    /// The best cell of an atlas over the same space, and the optimum's lead over it.
    pub atlas: AtlasCheck,
    /// How the metric is computed, where an approximation enters (the volume's step, the
    /// grids of the actuated metrics).
    pub method: String,
    /// Time of the whole optimisation, atlas included.
    pub seconds: f64,
}

/// The optimisation a request asks for; `progress(k)` is told of every `k` more evaluations.
pub fn optimize(
    args: &OptimizeRequest,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<OptimizeAnswer> {
    let started = Instant::now();
    let (searched, objective, settings) = args.parts()?;
    let never = AtomicBool::new(false);
    let bad = |e: handsynth_design::DesignError| Error::BadInput(e.to_string());
    let found = match &searched {
        Searched::Symmetric(space) => {
            let o = maximise(space, &objective, &settings, progress, &never).map_err(bad)?;
            let design = DesignRow {
                base_side: o.base_side,
                l1: o.l1,
                l2: o.l2,
                l3: o.grasp_radius,
                l2_over_l1: o.l2 / o.l1,
                palm_over_object: (o.grasp_radius > 0.0).then(|| o.base_side / o.grasp_radius),
            };
            let best = o
                .runs
                .iter()
                .max_by(|a, b| a.value.total_cmp(&b.value))
                .map(|r| r.best.clone())
                .unwrap_or_default();
            Found {
                variables: o.variables.iter().map(|v| (*v).to_owned()).collect(),
                bounds: o.bounds,
                best,
                value: o.value,
                evaluations: o.evaluations,
                runs: o.runs,
                atlas: o.atlas,
                design: Some(design),
                hand_toml: None,
            }
        }
        Searched::File(space) => {
            let o = optimize_hand(space, &objective, &settings, progress, &never).map_err(bad)?;
            Found {
                variables: o.variables,
                bounds: o.bounds,
                best: o.best,
                value: o.value,
                evaluations: o.evaluations,
                runs: o.runs,
                atlas: o.atlas,
                design: None,
                hand_toml: Some(o.hand_toml),
            }
        }
    };
    let metric = objective.metric;
    let method = match metric {
        Metric::Area if found.design.is_some() => {
            "the exact area (the area kernel of three annuli)".to_owned()
        }
        Metric::Area => "the exact area (the arc engine)".to_owned(),
        Metric::Orientation => "the exact orientation intervals".to_owned(),
        Metric::TotalArea => "the exact total-orientation workspace".to_owned(),
        Metric::Volume => {
            format!("Simpson's rule over φ, steps of at most {VOLUME_STEP_DEG}°, of the exact area")
        }
        Metric::SingularityFree => format!(
            "the singularity-free area of mode (−,−,−) about the pose shown, loci on {FREE_GRID}² cells"
        ),
        Metric::Gci => {
            format!("the GCI of mode (−,−,−) on a {MAP_GRID} × {MAP_GRID} grid, L = l1 + l2")
        }
    };
    let takes_phi = matches!(metric, Metric::Area | Metric::SingularityFree | Metric::Gci);
    let range = match (metric, args.phi_range) {
        (Metric::Volume, None) => Some([-180.0, 180.0]),
        (Metric::Volume | Metric::TotalArea, Some((a, b))) => Some([a, b]),
        _ => None,
    };
    Ok(OptimizeAnswer {
        metric: metric.name(),
        value: found.value,
        design: found.design,
        best: found.best,
        hand_toml: found.hand_toml,
        phi_deg: takes_phi.then(|| args.phi.unwrap_or(0.0)),
        phi_range_deg: range,
        actuated: args.is_actuated().then_some(match objective.actuated {
            Actuated::Elbow => "elbow",
            _ => "base",
        }),
        variables: found.variables,
        bounds: found.bounds,
        total_length: args.total_length,
        evaluations: found.evaluations,
        seed: settings.seed,
        runs: found.runs,
        atlas: found.atlas,
        method,
        seconds: started.elapsed().as_secs_f64(),
    })
}

/// What either search found, as the answer gives it.
struct Found {
    variables: Vec<String>,
    bounds: Vec<[f64; 2]>,
    best: Vec<f64>,
    value: f64,
    evaluations: usize,
    runs: Vec<Run>,
    atlas: AtlasCheck,
    design: Option<DesignRow>,
    hand_toml: Option<String>,
}

/// The metric's name for people.
fn metric_label(a: &OptimizeAnswer) -> String {
    match a.metric {
        "area" => format!(
            "workspace area at φ = {}°",
            num(a.phi_deg.unwrap_or(0.0), 6)
        ),
        "orientation" => "total orientation range, degrees".to_owned(),
        "total-area" => "total-orientation workspace area".to_owned(),
        "volume" => "pose-space volume ∫ area dφ".to_owned(),
        "singularity-free" => "singularity-free area".to_owned(),
        _ => "global conditioning index".to_owned(),
    }
}

impl OptimizeAnswer {
    /// The convergence: each start's best so far against its evaluations, and the atlas's best.
    pub fn svg(&self) -> String {
        let runs: Vec<Vec<f64>> = self.runs.iter().map(|r| r.history.clone()).collect();
        let title = format!(
            "Optimising the {} — {} start(s), seed {}, {} evaluations",
            metric_label(self),
            self.runs.len(),
            self.seed,
            self.evaluations
        );
        handsynth_render::convergence_svg(&runs, self.atlas.value, &title, &metric_label(self))
    }

    fn runs_table(&self) -> Table {
        let mut headers: Vec<String> = vec!["start".to_owned()];
        headers.extend(self.variables.iter().map(|v| format!("{v} from")));
        headers.extend(self.variables.iter().map(|v| format!("{v} at end")));
        headers.extend([
            "value".to_owned(),
            "evaluations".to_owned(),
            "iterations".to_owned(),
        ]);
        let refs: Vec<&str> = headers.iter().map(String::as_str).collect();
        let mut t = Table::new(&refs);
        for (k, r) in self.runs.iter().enumerate() {
            let mut row = vec![(k + 1).to_string()];
            row.extend(r.start.iter().map(|v| num(*v, 6)));
            row.extend(r.best.iter().map(|v| num(*v, 6)));
            row.push(num(r.value, 9));
            row.push(r.evaluations.to_string());
            row.push(r.iterations.to_string());
            t.push(row);
        }
        t
    }

    fn text(&self) -> String {
        let d = &self.design;
        let mut out = format!("Optimum of the {}\n", metric_label(self));
        if let Some([a, b]) = self.phi_range_deg {
            out.push_str(&format!("over φ from {}° to {}°\n", num(a, 6), num(b, 6)));
        }
        if let Some(a) = self.actuated {
            out.push_str(&format!("driven joints: {a} on every finger\n"));
        }
        out.push_str(&format!("computed as {}\n\n", self.method));
        let bounds: Vec<String> = self
            .variables
            .iter()
            .zip(&self.bounds)
            .map(|(v, [a, b])| format!("{v} in {}..{}", num(*a, 6), num(*b, 6)))
            .collect();
        out.push_str(&format!("Variables: {}", bounds.join(", ")));
        if let Some(t) = self.total_length {
            out.push_str(&format!(
                " (l1 + l2 = {}, l2 = {} − l1)",
                num(t, 6),
                num(t, 6)
            ));
        }
        out.push('\n');
        match d {
            Some(d) => {
                out.push_str(&format!(
                    "Best: {} = {} at L = {}, l1 = {}, l2 = {}, l3 = {}\n",
                    self.metric,
                    num(self.value, 9),
                    num(d.base_side, 6),
                    num(d.l1, 6),
                    num(d.l2, 6),
                    num(d.l3, 6)
                ));
                out.push_str(&format!(
                    "      l2/l1 = {}, palm/object L/l3 = {}\n",
                    num(d.l2_over_l1, 4),
                    d.palm_over_object.map_or("—".to_owned(), |r| num(r, 4))
                ));
            }
            None => {
                let at: Vec<String> = self
                    .variables
                    .iter()
                    .zip(&self.best)
                    .map(|(v, x)| format!("{v} = {}", num(*x, 6)))
                    .collect();
                out.push_str(&format!(
                    "Best: {} = {} at {}\n",
                    self.metric,
                    num(self.value, 9),
                    at.join(", ")
                ));
            }
        }
        let agree = self
            .runs
            .iter()
            .filter(|r| (r.value - self.value).abs() <= 1e-6 * self.value.abs().max(1e-12))
            .count();
        out.push_str(&format!(
            "Nelder–Mead from {} start(s), seed {}: {} evaluations; {} start(s) reached the best to 1e-6\n",
            self.runs.len(),
            self.seed,
            self.evaluations,
            agree
        ));
        let a = &self.atlas;
        let at: Vec<String> = self
            .variables
            .iter()
            .zip(&a.best)
            .map(|(v, x)| format!("{v} = {}", num(*x, 6)))
            .collect();
        out.push_str(&format!(
            "Atlas over the same space, {} values a variable ({} designs): best {} at {}; the optimum is {} above it\n",
            a.points_per_axis,
            a.designs,
            num(a.value, 9),
            at.join(", "),
            num(a.gap, 3)
        ));
        if let Some(toml) = &self.hand_toml {
            out.push_str("The best hand, as a hand file:\n");
            out.push_str(toml);
        }
        // (The time is in the JSON only: the text of a run repeats.)
        out.push('\n');
        out
    }

    /// The answer in `format`.
    pub fn render(&self, format: Format) -> Result<String> {
        let runs = self.runs_table();
        Ok(match format {
            Format::Json => json(self)?,
            Format::Csv => runs.to_csv()?,
            Format::Md => format!("{}\n{}", markdown_text(&self.text()), runs.to_markdown()),
            Format::Tex => format!("{}{}", tex_comment(&self.text()), runs.to_tex()),
            Format::Text => format!("{}{}", self.text(), runs.to_text()),
        })
    }
}
