//! `atlas`: a metric of the report's symmetric hand for every design of an N × N grid of link
//! lengths (l1, l2) ([`handsynth_workspace::atlas`]), as a table of designs and a heat map.

use std::fmt::Write as _;
use std::time::Instant;

use handsynth_render::HeatMap;
use handsynth_workspace::atlas::{
    AtlasAxes, AtlasGrid, AtlasMetric, AtlasSpec, AtlasSummary, BestDesign, atlas_grid,
};
use handsynth_workspace::{SymmetricLimits, degrees_to_radians};
use rayon::prelude::*;
use serde::Serialize;

use crate::Format;
use crate::error::{Error, Result, bad_value};
use crate::hand::{OBJECTS, REAL_FINGER_OPTIONS, symmetric_limits};
use crate::options::{CommandSpec, OptionSpec, Query, ValueKind};
use crate::table::{Table, grouped, json, markdown_text, num, tex_comment};
use crate::values::{
    parse_angle, parse_angle_range, parse_angle_ranges, parse_choice, parse_count, parse_length,
    parse_length_range,
};

/// The largest `--grid`.
pub const MAX_GRID: u32 = 4000;

/// The words `--metric` takes.
const METRICS: [&str; 2] = ["area", "orientation"];

const ATLAS_OWN: [OptionSpec; 10] = [
    OptionSpec::new(
        "base-side",
        ValueKind::Length,
        "Side L of the base triangle (with --l1 and --l2).",
    )
    .with_example("1"),
    OptionSpec::new(
        "grasp-radius",
        ValueKind::Length,
        "Circumradius l3 of the grasp triangle.",
    )
    .with_example("0.3"),
    OptionSpec::new(
        "l1",
        ValueKind::LengthRange,
        "Range of the proximal link l1, A..B: N evenly spaced values, both ends included.",
    )
    .with_example("0.1..1.5"),
    OptionSpec::new(
        "l2",
        ValueKind::LengthRange,
        "Range of the distal link l2, A..B: N evenly spaced values, both ends included.",
    )
    .with_example("0.1..1.5"),
    OptionSpec::new(
        "total-length",
        ValueKind::Length,
        "Instead of --base-side, --l1 and --l2: fix l1 + l2 to this length, and map the designer's proportions, --ratio (l2/l1) and --palm (L/l3).",
    ),
    OptionSpec::new(
        "ratio",
        ValueKind::LengthRange,
        "With --total-length: the range of the distal-to-proximal ratio l2/l1, A..B (A > 0).",
    ),
    OptionSpec::new(
        "palm",
        ValueKind::LengthRange,
        "With --total-length: the range of the palm against the object, L/l3 (the base triangle's side over the grasp triangle's circumradius), A..B (A > 0).",
    ),
    OptionSpec::new(
        "grid",
        ValueKind::Count,
        "Values per axis: N × N designs, N from 1 to 4000.",
    )
    .with_example("10"),
    OptionSpec::new(
        "metric",
        ValueKind::Choice(&METRICS),
        "What to compute for every design.",
    )
    .with_default("area"),
    OptionSpec::new(
        "phi",
        ValueKind::Angle,
        "Orientation φ of the object for the area metric, degrees [default: 0].",
    ),
];

/// `atlas`: its options.
pub const ATLAS: CommandSpec = CommandSpec {
    name: "atlas",
    about: "An atlas of designs: a metric of the report's symmetric hand over an N × N grid of (l1, l2), as CSV and a heat map.",
    groups: &[&ATLAS_OWN, &REAL_FINGER_OPTIONS],
    takes_hand: false,
    draws: true,
    tabulates: true,
};

/// `area` or `orientation`.
pub fn parse_metric(text: &str) -> Result<AtlasMetric, String> {
    match text {
        "area" => Ok(AtlasMetric::Area),
        "orientation" => Ok(AtlasMetric::Orientation),
        other => Err(format!(
            "'{other}' is not known: expected one of {}",
            METRICS.join(", ")
        )),
    }
}

impl AtlasRequest {
    /// Whether its designs take limits or an object (each then traced with its limits: slower).
    pub fn is_real(&self) -> bool {
        self.joint_limits.is_some() || self.contact_limits.is_some() || self.object.is_some()
    }

    /// Whether it maps the orientation metric.
    pub fn maps_orientations(&self) -> bool {
        self.metric == AtlasMetric::Orientation
    }
}

/// The CSV column and JSON name of a metric.
fn column(metric: AtlasMetric) -> &'static str {
    match metric {
        AtlasMetric::Area => "area",
        AtlasMetric::Orientation => "orientation_deg",
    }
}

/// What a metric's values are, for people.
fn label(metric: AtlasMetric, phi_deg: f64) -> String {
    match metric {
        AtlasMetric::Area => format!("workspace area at φ = {}°", num(phi_deg, 6)),
        AtlasMetric::Orientation => "total orientation range, degrees".to_owned(),
    }
}

/// What a zero means.
fn zero_label(metric: AtlasMetric) -> &'static str {
    match metric {
        AtlasMetric::Area => "empty workspace",
        AtlasMetric::Orientation => "no orientation",
    }
}

/// A grid of designs of the report's symmetric hand.
#[derive(Debug, Clone, PartialEq)]
pub struct AtlasRequest {
    /// Side L of the base triangle (the links' axes).
    pub base_side: Option<f64>,
    /// Circumradius l3 of the grasp triangle.
    pub grasp_radius: f64,
    /// The range of l1 (the links' axes).
    pub l1: Option<(f64, f64)>,
    /// The range of l2 (the links' axes).
    pub l2: Option<(f64, f64)>,
    /// `l1 + l2`: the proportions' axes instead of the links'.
    pub total_length: Option<f64>,
    /// The range of `l2/l1` (the proportions' axes).
    pub ratio: Option<(f64, f64)>,
    /// The range of `L/l3` (the proportions' axes).
    pub palm: Option<(f64, f64)>,
    /// Values per axis.
    pub grid: u32,
    /// What to compute.
    pub metric: AtlasMetric,
    /// The orientation of the area metric, degrees (default 0).
    pub phi: Option<f64>,
    /// Joint limits θ1, θ2 of finger 1, degrees (turned for the others).
    pub joint_limits: Option<Vec<(f64, f64)>>,
    /// Contact limit ψ of finger 1, degrees (turned for the others).
    pub contact_limits: Option<(f64, f64)>,
    /// The object's shape, one of [`OBJECTS`].
    pub object: Option<String>,
}

impl AtlasRequest {
    /// The request a query describes.
    pub fn from_query(query: &Query) -> Result<AtlasRequest> {
        query.require(&["grasp-radius", "grid"])?;
        Ok(AtlasRequest {
            base_side: query.value("base-side", parse_length)?,
            grasp_radius: query.required("grasp-radius", parse_length)?,
            l1: query.value("l1", parse_length_range)?,
            l2: query.value("l2", parse_length_range)?,
            total_length: query.value("total-length", parse_length)?,
            ratio: query.value("ratio", parse_length_range)?,
            palm: query.value("palm", parse_length_range)?,
            grid: query.required("grid", parse_count)?,
            metric: query.value_or("metric", parse_metric)?,
            phi: query.value("phi", parse_angle)?,
            joint_limits: query.value("joint-limits", parse_angle_ranges)?,
            contact_limits: query.value("contact-limits", parse_angle_range)?,
            object: query.value("object", |t| parse_choice(t, &OBJECTS))?,
        })
    }

    /// Checks what one value cannot tell alone, and both corners of the grid: before any work.
    pub fn validate(&self) -> Result<()> {
        if self.grid == 0 || self.grid > MAX_GRID {
            return Err(bad_value(
                "--grid",
                self.grid,
                format!("expected 1 to {MAX_GRID} values per axis"),
            ));
        }
        let axes = self.axes()?;
        if let AtlasAxes::Links { base_side } = axes
            && base_side <= 0.0
        {
            return Err(bad_value(
                "--base-side",
                base_side,
                "expected a positive length",
            ));
        }
        let (x, y) = self.ranges()?;
        let names = match axes {
            AtlasAxes::Links { .. } => ["--l1", "--l2"],
            AtlasAxes::Proportions { .. } => ["--ratio", "--palm"],
        };
        for (flag, (a, b)) in names.into_iter().zip([x, y]) {
            if a <= 0.0 {
                return Err(bad_value(
                    flag,
                    format!("{a}..{b}"),
                    "expected A > 0 (links, ratios and palms are positive)",
                ));
            }
        }
        if let AtlasAxes::Proportions { total_length } = axes {
            if total_length <= 0.0 {
                return Err(bad_value(
                    "--total-length",
                    total_length,
                    "expected a positive length",
                ));
            }
            if self.grasp_radius <= 0.0 {
                return Err(bad_value(
                    "--grasp-radius",
                    self.grasp_radius,
                    "--palm is L/l3: expected a positive l3",
                ));
            }
        }
        if self.metric != AtlasMetric::Area
            && let Some(phi) = self.phi
        {
            return Err(bad_value(
                "--phi",
                phi,
                "--phi applies to --metric area only (the orientation metric covers every φ)",
            ));
        }
        let (_, said) = self.limits()?;
        self.spec()?.validate().map_err(|e| {
            Error::BadInput(if said.is_empty() {
                e.to_string()
            } else {
                format!("with {said}: {e}")
            })
        })
    }

    /// The limits and object every design takes, and what they say.
    fn limits(&self) -> Result<(SymmetricLimits, String)> {
        symmetric_limits(
            self.joint_limits.as_deref(),
            self.contact_limits,
            self.object.as_deref(),
            self.grasp_radius,
        )
    }

    /// The axes: the links' (`--base-side`, `--l1`, `--l2`) or the proportions'
    /// (`--total-length`, `--ratio`, `--palm`), one set whole and nothing of the other.
    fn axes(&self) -> Result<AtlasAxes> {
        let links = [
            ("--base-side", self.base_side.is_some()),
            ("--l1", self.l1.is_some()),
            ("--l2", self.l2.is_some()),
        ];
        let proportions = [
            ("--total-length", self.total_length.is_some()),
            ("--ratio", self.ratio.is_some()),
            ("--palm", self.palm.is_some()),
        ];
        let given = |set: &[(&'static str, bool)]| -> Vec<&'static str> {
            set.iter().filter(|(_, g)| *g).map(|(n, _)| *n).collect()
        };
        let missing = |set: &[(&'static str, bool)]| -> Vec<&'static str> {
            set.iter().filter(|(_, g)| !*g).map(|(n, _)| *n).collect()
        };
        let (l, p) = (given(&links), given(&proportions));
        match (l.is_empty(), p.is_empty()) {
            (false, false) => Err(Error::BadInput(format!(
                "{} and {} are two kinds of axes: give --base-side, --l1 and --l2, or --total-length, --ratio and --palm",
                l.join(", "),
                p.join(", ")
            ))),
            (_, true) if l.len() < 3 => Err(Error::BadInput(format!(
                "missing {}: the links' axes need --base-side, --l1 and --l2 (or the proportions': --total-length, --ratio and --palm)",
                missing(&links).join(", ")
            ))),
            (true, false) if p.len() < 3 => Err(Error::BadInput(format!(
                "missing {}: the proportions' axes need --total-length, --ratio and --palm",
                missing(&proportions).join(", ")
            ))),
            (_, true) => Ok(AtlasAxes::Links {
                base_side: self.base_side.unwrap_or(0.0),
            }),
            _ => Ok(AtlasAxes::Proportions {
                total_length: self.total_length.unwrap_or(0.0),
            }),
        }
    }

    /// The two axes' ranges.
    fn ranges(&self) -> Result<((f64, f64), (f64, f64))> {
        Ok(match self.axes()? {
            AtlasAxes::Links { .. } => (self.l1.unwrap_or_default(), self.l2.unwrap_or_default()),
            AtlasAxes::Proportions { .. } => (
                self.ratio.unwrap_or_default(),
                self.palm.unwrap_or_default(),
            ),
        })
    }

    fn spec(&self) -> Result<AtlasSpec> {
        let (x, y) = self.ranges()?;
        Ok(AtlasSpec {
            limits: self.limits()?.0,
            axes: self.axes()?,
            grasp_radius: self.grasp_radius,
            x: [x.0, x.1],
            y: [y.0, y.1],
            n: self.grid as usize,
            metric: self.metric,
            phi: degrees_to_radians(self.phi.unwrap_or(0.0)),
        })
    }
}

/// Where the caller wrote the atlas.
#[derive(Debug, Clone, Default, Serialize, utoipa::ToSchema)]
pub struct AtlasFiles {
    /// The table of designs.
    pub csv: Option<String>,
    /// The heat map, PNG.
    pub png: Option<String>,
    /// The heat map, SVG.
    pub svg: Option<String>,
}

/// An atlas: every design's value ([`AtlasAnswer::table_csv`]), the best, and how long it took.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct AtlasAnswer {
    /// `area` or `orientation_deg`.
    pub metric: &'static str,
    /// The orientation of the area metric, degrees.
    pub phi_deg: Option<f64>,
    /// Side L of the base triangle (`null` with the proportions' axes: it varies).
    pub base_side: Option<f64>,
    /// Circumradius l3 of the grasp triangle.
    pub grasp_radius: f64,
    /// Values per axis.
    pub grid: usize,
    /// Designs in all.
    pub designs: usize,
    /// The range of l1 (the links' axes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub l1: Option<[f64; 2]>,
    /// The range of l2 (the links' axes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub l2: Option<[f64; 2]>,
    /// `l1 + l2` (the proportions' axes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub total_length: Option<f64>,
    /// The range of `l2/l1` (the proportions' axes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ratio: Option<[f64; 2]>,
    /// The range of `L/l3` (the proportions' axes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub palm: Option<[f64; 2]>,
    /// `null` when every design's value is 0.
    pub best: Option<BestDesign>,
    /// How many designs reach the best value (the best is the first of them in CSV order).
    pub best_count: usize,
    /// Designs whose value is not 0.
    pub nonzero: usize,
    /// Time to evaluate the designs.
    pub seconds: f64,
    /// Designs evaluated a second.
    pub designs_per_second: f64,
    /// Time of the whole run, files included ([`AtlasAnswer::finished`]).
    pub total_seconds: f64,
    /// Threads used.
    pub threads: usize,
    /// The files the caller wrote.
    pub files: AtlasFiles,
    /// The limits and object every design took, in words (absent: the report's free fingers).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub limits: Option<String>,
    #[serde(skip)]
    values: AtlasGrid,
    #[serde(skip)]
    kind: AtlasMetric,
    #[serde(skip)]
    axes: AtlasAxes,
    #[serde(skip)]
    started: Instant,
}

/// The atlas a request asks for; `progress(k)` is told each time `k` more designs are done.
pub fn atlas(args: &AtlasRequest, progress: &(dyn Fn(usize) + Sync)) -> Result<AtlasAnswer> {
    let started = Instant::now();
    args.validate()?;
    let n = args.grid as usize;
    let phi_deg = args.phi.unwrap_or(0.0);
    let spec = args.spec()?;
    let (_, limits_said) = args.limits()?;
    let compute = Instant::now();
    let values = atlas_grid(&spec, progress).map_err(|e| Error::BadInput(e.to_string()))?;
    let seconds = compute.elapsed().as_secs_f64();
    let AtlasSummary {
        best,
        best_count,
        nonzero,
    } = values.summary(&spec);
    let links = matches!(spec.axes, AtlasAxes::Links { .. });
    let (x, y) = (Some(spec.x), Some(spec.y));
    let designs = n * n;
    Ok(AtlasAnswer {
        metric: column(args.metric),
        phi_deg: (args.metric == AtlasMetric::Area).then_some(phi_deg),
        base_side: args.base_side,
        grasp_radius: args.grasp_radius,
        grid: n,
        designs,
        l1: x.filter(|_| links),
        l2: y.filter(|_| links),
        total_length: args.total_length,
        ratio: x.filter(|_| !links),
        palm: y.filter(|_| !links),
        best,
        best_count,
        nonzero,
        seconds,
        designs_per_second: designs as f64 / seconds.max(1e-9),
        total_seconds: started.elapsed().as_secs_f64(),
        threads: rayon::current_num_threads(),
        files: AtlasFiles::default(),
        limits: (!limits_said.is_empty()).then_some(limits_said),
        values,
        kind: args.metric,
        axes: spec.axes,
        started,
    })
}

impl AtlasAnswer {
    /// The axes' names: in the CSV header, and for people.
    fn axis_names(&self) -> [(&'static str, &'static str); 2] {
        match self.axes {
            AtlasAxes::Links { .. } => [("l1", "l1"), ("l2", "l2")],
            AtlasAxes::Proportions { .. } => {
                [("l2_over_l1", "l2/l1"), ("palm_over_object", "L/l3")]
            }
        }
    }

    /// The axes' ranges.
    fn ranges(&self) -> [[f64; 2]; 2] {
        [
            self.l1.or(self.ratio).unwrap_or_default(),
            self.l2.or(self.palm).unwrap_or_default(),
        ]
    }

    /// Every design as CSV, `l1,l2,<metric>` (with the proportions' axes
    /// `l2_over_l1,palm_over_object,<metric>`), one row a design (the first axis, then the
    /// second, ascending), at full precision. Rows are formatted on all cores.
    pub fn table_csv(&self) -> String {
        let [(x_name, _), (y_name, _)] = self.axis_names();
        let header = format!("{x_name},{y_name},{}\n", self.metric);
        let n = self.grid;
        // Each y is written n times: format it once.
        let y_text: Vec<String> = self.values.y.iter().map(f64::to_string).collect();
        let columns: Vec<String> = self
            .values
            .x
            .par_iter()
            .enumerate()
            .map(|(i, x)| {
                let mut csv = String::with_capacity(n * 48);
                let x_text = format!("{x},");
                for (y_text, v) in y_text.iter().zip(&self.values.values[i * n..(i + 1) * n]) {
                    csv.push_str(&x_text);
                    csv.push_str(y_text);
                    let _ = writeln!(csv, ",{v}");
                }
                csv
            })
            .collect();
        let mut csv =
            String::with_capacity(header.len() + columns.iter().map(String::len).sum::<usize>());
        csv.push_str(&header);
        for column in columns {
            csv.push_str(&column);
        }
        csv
    }

    /// The heat map with the best design marked, for [`handsynth_render`].
    fn heat_map<T>(&self, draw: impl FnOnce(&HeatMap) -> T) -> T {
        let n = self.grid;
        let label = label(self.kind, self.phi_deg.unwrap_or(0.0));
        let title = format!("Atlas of the report's symmetric hand: {label}");
        let [x, y] = self.ranges();
        let subtitle = match self.axes {
            AtlasAxes::Links { base_side } => format!(
                "L = {base_side}, l3 = {}; {n} × {n} designs, l1 (proximal link) {} .. {}, l2 (distal link) {} .. {}",
                self.grasp_radius, x[0], x[1], y[0], y[1]
            ),
            AtlasAxes::Proportions { total_length } => format!(
                "l1 + l2 = {total_length}, l3 = {}; {n} × {n} designs, l2/l1 {} .. {}, palm L/l3 {} .. {}",
                self.grasp_radius, x[0], x[1], y[0], y[1]
            ),
        };
        let [(_, x_label), (_, y_label)] = self.axis_names();
        let best_note = if self.best_count > 1 {
            format!(
                "(the first of {} with this value)",
                designs(self.best_count)
            )
        } else {
            String::new()
        };
        let grid = self.values.transposed();
        let map = HeatMap {
            values: &grid,
            columns: n,
            rows: n,
            x_range: [self.values.x[0], self.values.x[n - 1]],
            y_range: [self.values.y[0], self.values.y[n - 1]],
            x_label,
            y_label,
            metric_label: &label,
            zero_label: Some(zero_label(self.kind)),
            best: self.best.map(|b| match (b.l2_over_l1, b.palm_over_object) {
                (Some(r), Some(p)) => [r, p, b.value],
                _ => [b.l1, b.l2, b.value],
            }),
            best_note: &best_note,
            title: &title,
            subtitle: &subtitle,
        };
        draw(&map)
    }

    /// The heat map as an SVG document.
    pub fn svg(&self) -> String {
        self.heat_map(handsynth_render::heatmap_svg)
    }

    /// The heat map as PNG (drawn at a pixel a design, not through the SVG).
    pub fn png(&self) -> Result<Vec<u8>> {
        Ok(self.heat_map(handsynth_render::heatmap_png)?)
    }

    /// Says where the caller wrote the files and when it finished, for the text and JSON.
    pub fn finished(&mut self, files: AtlasFiles) {
        self.files = files;
        self.total_seconds = self.started.elapsed().as_secs_f64();
    }

    /// The answer in `format`.
    pub fn render(&self, format: Format) -> Result<String> {
        let label = label(self.kind, self.phi_deg.unwrap_or(0.0));
        Ok(match format {
            Format::Json => json(self)?,
            Format::Text => text(self, &label),
            Format::Md => format!(
                "{}\n{}",
                markdown_text(&text(self, &label)),
                table(self).to_markdown()
            ),
            Format::Csv => {
                // One row: the quantities are the columns, so that a program reads them typed.
                let t = table(self);
                let headers: Vec<&str> = t.rows.iter().map(|r| r[0].as_str()).collect();
                let mut wide = Table::new(&headers);
                wide.push(t.rows.iter().map(|r| r[1].clone()).collect());
                wide.to_csv()?
            }
            Format::Tex => format!(
                "{}{}",
                tex_comment(&text(self, &label)),
                table(self).to_tex()
            ),
        })
    }
}

/// `1 design`, `1 000 designs`.
fn designs(v: usize) -> String {
    format!("{} design{}", grouped(v), if v == 1 { "" } else { "s" })
}

/// `0.356 ms`, `745 ms`, `2.41 s`.
fn duration(seconds: f64) -> String {
    if seconds < 1.0 {
        format!(
            "{} ms",
            num(seconds * 1e3, if seconds < 0.01 { 3 } else { 0 })
        )
    } else {
        format!("{} s", num(seconds, 2))
    }
}

/// The text answer: every line but those naming files within 80 columns.
fn text(a: &AtlasAnswer, label: &str) -> String {
    const INDENT: &str = "        ";
    let mut out = match a.axes {
        AtlasAxes::Links { base_side } => format!(
            "Atlas: {label}\nThe report's symmetric hand, L = {base_side}, l3 = {}\n",
            a.grasp_radius
        ),
        AtlasAxes::Proportions { total_length } => format!(
            "Atlas: {label}\nThe report's symmetric hand, l1 + l2 = {total_length}, l3 = {}\n",
            a.grasp_radius
        ),
    };
    if let Some(limits) = &a.limits {
        // Each design traced with its limits (the area kernel with limits; the orientation
        // engine): exact, slower than the report's free fingers.
        out.push_str(&format!(
            "With {limits} (exact, each design traced with its limits)\n"
        ));
    }
    out.push_str(&format!(
        "Grid:   {g} × {g} = {}\n",
        designs(a.designs),
        g = a.grid
    ));
    let [(_, x_name), (_, y_name)] = a.axis_names();
    for (name, r) in [x_name, y_name].into_iter().zip(a.ranges()) {
        if a.grid > 1 {
            out.push_str(&format!(
                "{INDENT}{name} = {} .. {}, step {}\n",
                r[0],
                r[1],
                num((r[1] - r[0]) / (a.grid - 1) as f64, 9)
            ));
        } else {
            out.push_str(&format!(
                "{INDENT}{name} = {} (a grid of 1: the range's start)\n",
                r[0]
            ));
        }
    }
    match &a.best {
        Some(b) => {
            out.push_str(&format!(
                "Best:   {} = {}\n{INDENT}at l1 = {}, l2 = {}\n",
                a.metric,
                num(b.value, 9),
                b.l1,
                b.l2
            ));
            if let (Some(r), Some(p), Some(l)) = (b.l2_over_l1, b.palm_over_object, b.base_side) {
                out.push_str(&format!(
                    "{INDENT}(l2/l1 = {r}, L/l3 = {p}: L = {})\n",
                    num(l, 9)
                ));
            }
            if a.best_count > 1 {
                out.push_str(&format!(
                    "{INDENT}(the first, by {x_name} then {y_name}, of {} with this value)\n",
                    designs(a.best_count)
                ));
            }
        }
        None => out.push_str(&format!(
            "Best:   none — every design has {} = 0\n",
            a.metric
        )),
    }
    out.push_str(&format!(
        "Non-zero {}: {} of {} ({} %)\n",
        a.metric,
        grouped(a.nonzero),
        designs(a.designs),
        num(100.0 * a.nonzero as f64 / a.designs as f64, 2)
    ));
    out.push_str(&format!(
        "Time:   {} on {} thread{}, {} designs/s ({} in all)\n",
        duration(a.seconds),
        a.threads,
        if a.threads == 1 { "" } else { "s" },
        grouped(a.designs_per_second.round() as usize),
        duration(a.total_seconds)
    ));
    let mut lead = "Wrote:  ";
    if let Some(csv) = &a.files.csv {
        out.push_str(&format!(
            "{lead}{csv} (CSV: {},{},{}, a row a design)\n",
            a.axis_names()[0].0,
            a.axis_names()[1].0,
            a.metric
        ));
        lead = INDENT;
    }
    for (path, kind) in [(&a.files.svg, "SVG"), (&a.files.png, "PNG")] {
        if let Some(p) = path {
            out.push_str(&format!("{lead}{p} (heat map, {kind})\n"));
            lead = INDENT;
        }
    }
    out
}

fn table(a: &AtlasAnswer) -> Table {
    let mut t = Table::new(&["quantity", "value"]);
    let mut row = |k: &str, v: String| t.push(vec![k.to_owned(), v]);
    row("metric", a.metric.to_owned());
    if let Some(phi) = a.phi_deg {
        row("phi_deg", phi.to_string());
    }
    if let Some(l) = a.base_side {
        row("base_side", l.to_string());
    }
    if let Some(t) = a.total_length {
        row("total_length", t.to_string());
    }
    row("grasp_radius", a.grasp_radius.to_string());
    row("grid", a.grid.to_string());
    row("designs", a.designs.to_string());
    let [(x, _), (y, _)] = a.axis_names();
    let [xr, yr] = a.ranges();
    row(&format!("{x}_from"), xr[0].to_string());
    row(&format!("{x}_to"), xr[1].to_string());
    row(&format!("{y}_from"), yr[0].to_string());
    row(&format!("{y}_to"), yr[1].to_string());
    if let Some(b) = &a.best {
        row("best_l1", b.l1.to_string());
        row("best_l2", b.l2.to_string());
        if let (Some(r), Some(p), Some(l)) = (b.l2_over_l1, b.palm_over_object, b.base_side) {
            row("best_l2_over_l1", r.to_string());
            row("best_palm_over_object", p.to_string());
            row("best_base_side", l.to_string());
        }
        row(&format!("best_{}", a.metric), b.value.to_string());
        row("best_count", a.best_count.to_string());
    }
    row("nonzero", a.nonzero.to_string());
    row("seconds", a.seconds.to_string());
    row(
        "designs_per_second",
        a.designs_per_second.round().to_string(),
    );
    row("threads", a.threads.to_string());
    if let Some(p) = &a.files.csv {
        row("csv", p.clone());
    }
    if let Some(p) = &a.files.svg {
        row("svg", p.clone());
    }
    if let Some(p) = &a.files.png {
        row("png", p.clone());
    }
    t
}
