//! The command line, parsed by clap into plain option structs (doc comments are the help).
//! Values are checked here where a parser can check them; [`crate::commands`] builds the
//! library queries from these and checks what needs more than one value.

use clap::{Args, Parser, Subcommand, ValueEnum};
use handsynth_commands::values::{
    parse_angle, parse_angle_range, parse_angle_ranges, parse_angles, parse_count, parse_dimension,
    parse_dimensions, parse_length, parse_length_range, parse_lengths, parse_list,
    parse_positive_length, parse_range, parse_seed, parse_trials,
};
use handsynth_synthesis::IntRange;

/// Structural synthesis and workspace analysis of multi-fingered robot hands.
///
/// After the report "Structural Synthesis and Geometry Analysis for Multi-Finger Hands"
/// (NSC 89-2212-E-002-015, National Taiwan University, 2000).
#[derive(Debug, Parser)]
#[command(name = "handsynth", version, max_term_width = 100)]
pub(crate) struct Cli {
    /// Output format.
    #[arg(long, global = true, value_enum, default_value_t = Format::Text)]
    pub(crate) format: Format,
    #[command(subcommand)]
    pub(crate) command: Command,
}

/// How a command writes its answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum Format {
    /// Aligned text for a terminal, laid out like the report's tables.
    Text,
    /// JSON, with the field names fixed in ARCHITECTURE.md (the JSON contract).
    Json,
    /// Comma-separated values with a header row.
    Csv,
    /// Markdown tables.
    Md,
    /// LaTeX `tabular` environments.
    Tex,
    /// A MuJoCo model (MJCF XML): `export` only.
    Mjcf,
    /// A URDF model (the open hand): `export` only.
    Urdf,
}

impl Format {
    /// Its name on the command line (`mjcf`), for the messages that refuse it.
    pub(crate) fn name(self) -> String {
        self.to_possible_value()
            .map_or_else(String::new, |v| v.get_name().to_owned())
    }
}

#[derive(Debug, Subcommand)]
pub(crate) enum Command {
    /// The report's Table 1: the freedoms each contact leaves, in space and in the plane.
    Contacts,
    /// The catalogue of real hands (Stanford/JPL, Utah/MIT, Barrett, DLR II, Shadow, Allegro,
    /// LEAP, TriFinger) with their sources, through the report's conditions: mobility with every
    /// joint and with the couplings, and the report's verdict.
    Hands,
    /// Grübler's mobility of one hand and every admissibility condition, with its numbers.
    Mobility(MobilityArgs),
    /// Enumerate every admissible hand structure. With no options: the report's Table 4.
    Synthesize(SynthesizeArgs),
    /// The report's Tables 2-4 beside the computed ones, and its workspace criteria against
    /// the exact answer.
    PaperCheck,
    /// The exact workspace of the object's reference point P at one orientation.
    Workspace(WorkspaceArgs),
    /// The report's Eq. 24/25 ranges of the grasp radius l3 beside the exact ones.
    Criteria(CriteriaArgs),
    /// Design charts: l3 against φ (the exact feasible set and the report's Eq. 20 set), or
    /// against l1 + l2 or |l1 − l2| (the report's Eq. 20 hyperbolas), as SVG or PNG.
    Chart(ChartArgs),
    /// The orientations φ at which the object can be held at all, as exact intervals.
    Orientation(OrientationArgs),
    /// An atlas of designs: a metric of the report's symmetric hand over an N × N grid of
    /// (l1, l2), as CSV and a heat map.
    Atlas(AtlasArgs),
    /// The dimensions of the report's symmetric hand that maximise a metric: every dimension
    /// given as a range A..B is a variable (seeded multi-start Nelder-Mead, beside the best
    /// cell of an atlas over the same space).
    Optimize(OptimizeArgs),
    /// A structure as a model a simulator loads, on the generic geometry of `mobility
    /// --generic`'s seed: --format mjcf (MuJoCo: the hand holding its object, each contact the
    /// joints of its freedoms closed by a weld, couplings as joint equalities, the pose as its
    /// keyframe) or --format urdf (the open hand). Standard output without --out.
    Export(ExportArgs),
    /// The research report reproduced section by section — Table 1, Tables 2-4 recomputed with
    /// every difference explained, the closed form, the workspace of its symmetric hand, the
    /// orientation profile, the design charts and the counterexamples — as one self-contained
    /// HTML page, DIR/index.html (--format md: DIR/index.md with its SVG files beside it).
    /// Default hand: L = 1, links 0.6,0.4, grasp radius 0.5.
    Report(ReportArgs),
    /// A local web page for exploring designs, and its JSON API (GET /api/<command>?<option>=
    /// <value>&… answers what `handsynth <command> --<option> <value> … --format json` prints).
    ///
    /// Bounds: 512 connections (or half the descriptor limit); 10 s for a request's head and
    /// for an idle connection; 5 s a request (then 503, its command stopped); one heavy request
    /// a core; answers up to 8 MiB; narrower work limits than the command line's (README,
    /// "Limits and guarantees").
    Serve(ServeArgs),
}

#[derive(Debug, Args)]
pub(crate) struct ServeArgs {
    /// Address to listen on (loopback by default; port 0 picks a free port).
    #[arg(long, value_name = "IP:PORT", default_value = "127.0.0.1:8080")]
    pub(crate) addr: std::net::SocketAddr,
}

/// What makes the report's symmetric hand real: joint and contact limits, and its object.
#[derive(Debug, Clone, Default, Args)]
pub(crate) struct RealFingerArgs {
    /// Joint limits A..B,C..D of θ1 (proximal, absolute) and θ2 (elbow), degrees, in finger 1's
    /// frame; finger i's θ1 limits turn by (i − 1)·120° (the report's symmetric hand).
    #[arg(long, value_name = "A..B,C..D", value_parser = parse_angle_ranges, allow_hyphen_values = true)]
    pub(crate) joint_limits: Option<::std::vec::Vec<(f64, f64)>>,
    /// Contact joint limit A..B of ψ (the distal link's direction from the contact, object
    /// frame), degrees, in finger 1's frame; turned by (i − 1)·120° for finger i (the report's
    /// symmetric hand).
    #[arg(long, value_name = "A..B", value_parser = parse_angle_range, allow_hyphen_values = true)]
    pub(crate) contact_limits: Option<(f64, f64)>,
    /// The object's shape (the report's symmetric hand): triangle, the grasp triangle; the
    /// distal links may not enter it.
    #[arg(long, value_name = "SHAPE", value_parser = clap::builder::PossibleValuesParser::new(handsynth_commands::OBJECTS))]
    pub(crate) object: Option<String>,
}

/// A planar hand: the report's symmetric one, or any hand from a file.
#[derive(Debug, Clone, Args)]
pub(crate) struct HandArgs {
    /// Side L of the base triangle (the report's symmetric hand).
    #[arg(long, value_name = "L", value_parser = parse_length, allow_hyphen_values = true)]
    pub(crate) base_side: Option<f64>,
    /// Link lengths l1,l2 of every finger (the report's symmetric hand).
    #[arg(long, value_name = "L1,L2", value_parser = parse_lengths, allow_hyphen_values = true)]
    pub(crate) links: Option<::std::vec::Vec<f64>>,
    /// Circumradius l3 of the grasp triangle (the report's symmetric hand).
    #[arg(long, value_name = "L3", value_parser = parse_length, allow_hyphen_values = true)]
    pub(crate) grasp_radius: Option<f64>,
    /// Limits and the object of the report's symmetric hand.
    #[command(flatten)]
    pub(crate) real: RealFingerArgs,
    /// Any planar hand, from a TOML file of 2 to 16 [[finger]] tables (base, links, contact).
    #[arg(long, value_name = "FILE", conflicts_with_all = ["base_side", "links", "grasp_radius", "joint_limits", "contact_limits", "object"])]
    pub(crate) hand: Option<std::path::PathBuf>,
}

#[derive(Debug, Args)]
pub(crate) struct WorkspaceArgs {
    #[command(flatten)]
    pub(crate) hand: HandArgs,
    /// Orientation φ of the object, degrees.
    #[arg(long, value_name = "DEG", default_value_t = 0.0, value_parser = parse_angle, allow_hyphen_values = true)]
    pub(crate) phi: f64,
    /// Instead of one orientation: the total-orientation workspace, the points from which the
    /// object can turn through every orientation in [A, B] degrees (A ≤ B; B − A ≥ 360 is a
    /// full turn).
    #[arg(long, value_name = "A..B", value_parser = parse_angle_range, allow_hyphen_values = true, conflicts_with = "phi")]
    pub(crate) phi_range: Option<(f64, f64)>,
    /// Drive these joints of every finger — base (θ1), elbow (θ2) or all — and trace the Type
    /// II singularity loci at φ, per working mode (a hand file may say it per finger instead,
    /// with actuated = ["base"] keys).
    #[arg(long, value_name = "JOINTS", value_parser = clap::builder::PossibleValuesParser::new(handsynth_commands::ACTUATIONS))]
    pub(crate) actuated: Option<String>,
    /// With an actuation: the length L that makes the object's rotation commensurate with its
    /// translation in the Jacobian's conditioning (default: the hand's size, its fingers' mean
    /// length).
    #[arg(long, value_name = "L", value_parser = parse_positive_length, allow_hyphen_values = true)]
    pub(crate) characteristic_length: Option<f64>,
    /// Also draw the hand and its workspace as SVG into FILE.
    #[arg(long, value_name = "FILE")]
    pub(crate) svg: Option<std::path::PathBuf>,
    /// Also draw it as PNG into FILE.
    #[arg(long, value_name = "FILE")]
    pub(crate) png: Option<std::path::PathBuf>,
}

#[derive(Debug, Args)]
pub(crate) struct ReportArgs {
    #[command(flatten)]
    pub(crate) hand: HandArgs,
    /// Folder to write the report into, created if missing.
    #[arg(long, value_name = "DIR", default_value = "report")]
    pub(crate) out: std::path::PathBuf,
}

#[derive(Debug, Args)]
pub(crate) struct OrientationArgs {
    #[command(flatten)]
    pub(crate) hand: HandArgs,
    /// Also give the workspace area at N orientations spread over (−180°, 180°].
    #[arg(long, value_name = "N", value_parser = handsynth_commands::parse_profile, allow_hyphen_values = true)]
    pub(crate) profile: Option<u32>,
    /// Also draw area against φ, feasible orientations shaded, as SVG into FILE.
    #[arg(long, value_name = "FILE")]
    pub(crate) svg: Option<std::path::PathBuf>,
    /// Also draw it as PNG into FILE.
    #[arg(long, value_name = "FILE")]
    pub(crate) png: Option<std::path::PathBuf>,
}

#[derive(Debug, Args)]
pub(crate) struct CriteriaArgs {
    /// Side L of the base triangle.
    #[arg(long, value_name = "L", value_parser = parse_length, allow_hyphen_values = true)]
    pub(crate) base_side: f64,
    /// Link lengths l1,l2 of every finger.
    #[arg(long, value_name = "L1,L2", value_parser = parse_lengths, allow_hyphen_values = true)]
    pub(crate) links: ::std::vec::Vec<f64>,
}

#[derive(Debug, Args)]
pub(crate) struct AtlasArgs {
    /// Side L of the base triangle (with --l1 and --l2).
    #[arg(long, value_name = "L", value_parser = parse_length, allow_hyphen_values = true)]
    pub(crate) base_side: Option<f64>,
    /// Circumradius l3 of the grasp triangle.
    #[arg(long, value_name = "L3", value_parser = parse_length, allow_hyphen_values = true)]
    pub(crate) grasp_radius: f64,
    /// Range of the proximal link l1, A..B: N evenly spaced values, both ends included.
    #[arg(long, value_name = "A..B", value_parser = parse_length_range, allow_hyphen_values = true)]
    pub(crate) l1: Option<(f64, f64)>,
    /// Range of the distal link l2, A..B: N evenly spaced values, both ends included.
    #[arg(long, value_name = "A..B", value_parser = parse_length_range, allow_hyphen_values = true)]
    pub(crate) l2: Option<(f64, f64)>,
    /// Instead of --base-side, --l1 and --l2: fix l1 + l2 to this length, and map the designer's
    /// proportions, --ratio (l2/l1) and --palm (L/l3).
    #[arg(long, value_name = "L", value_parser = parse_length, allow_hyphen_values = true)]
    pub(crate) total_length: Option<f64>,
    /// With --total-length: the range of the distal-to-proximal ratio l2/l1, A..B (A > 0).
    #[arg(long, value_name = "A..B", value_parser = parse_length_range, allow_hyphen_values = true)]
    pub(crate) ratio: Option<(f64, f64)>,
    /// With --total-length: the range of the palm against the object, L/l3 (the base
    /// triangle's side over the grasp triangle's circumradius), A..B (A > 0).
    #[arg(long, value_name = "A..B", value_parser = parse_length_range, allow_hyphen_values = true)]
    pub(crate) palm: Option<(f64, f64)>,
    /// Values per axis: N × N designs, N from 1 to 4000.
    #[arg(long, value_name = "N", value_parser = parse_count, allow_hyphen_values = true)]
    pub(crate) grid: u32,
    /// What to compute for every design.
    #[arg(long, value_enum, default_value_t = AtlasMetric::Area)]
    pub(crate) metric: AtlasMetric,
    /// Orientation φ of the object for the area metric, degrees [default: 0].
    #[arg(long, value_name = "DEG", value_parser = parse_angle, allow_hyphen_values = true)]
    pub(crate) phi: Option<f64>,
    /// Limits and the object every design takes.
    #[command(flatten)]
    pub(crate) real: RealFingerArgs,
    /// Write every design into FILE as CSV: l1,l2,<metric>, one row a design (`-`: to standard
    /// output, instead of the summary).
    #[arg(long, value_name = "FILE")]
    pub(crate) csv: Option<std::path::PathBuf>,
    /// Also draw the atlas as a heat map, PNG, into FILE.
    #[arg(long, value_name = "FILE")]
    pub(crate) png: Option<std::path::PathBuf>,
    /// Also draw the heat map as SVG into FILE.
    #[arg(long, value_name = "FILE")]
    pub(crate) svg: Option<std::path::PathBuf>,
}

#[derive(Debug, Args)]
pub(crate) struct OptimizeArgs {
    /// What to maximise: area at --phi, orientation (the total orientation range, degrees),
    /// total-area over --phi-range, volume (∫ area dφ over --phi-range, a full turn by default),
    /// singularity-free (the area free of Type II loci about the pose shown, at --phi) or gci
    /// (the global conditioning index at --phi), the last two with --actuated.
    #[arg(long, value_name = "METRIC", default_value = "area", value_parser = clap::builder::PossibleValuesParser::new(handsynth_commands::OPTIMIZE_METRICS))]
    pub(crate) metric: String,
    /// Orientation φ of the object, degrees, for area, singularity-free and gci [default: 0].
    #[arg(long, value_name = "DEG", value_parser = parse_angle, allow_hyphen_values = true)]
    pub(crate) phi: Option<f64>,
    /// Orientations A..B, degrees: for total-area (required) and volume (default: a full turn).
    #[arg(long, value_name = "A..B", value_parser = parse_angle_range, allow_hyphen_values = true)]
    pub(crate) phi_range: Option<(f64, f64)>,
    /// Side L of the base triangle, or a range A..B: a variable (or --hand FILE, any hand whose
    /// numbers written "A..B" are the variables).
    #[arg(long, value_name = "L|A..B", value_parser = parse_dimension, allow_hyphen_values = true)]
    pub(crate) base_side: Option<(f64, f64)>,
    /// Link lengths l1,l2 of every finger, each a length or a range A..B (a variable).
    #[arg(long, value_name = "L1,L2", value_parser = parse_dimensions, allow_hyphen_values = true)]
    pub(crate) links: Option<::std::vec::Vec<(f64, f64)>>,
    /// Circumradius l3 of the grasp triangle (the object's size), or a range A..B: a variable.
    #[arg(long, value_name = "L3|A..B", value_parser = parse_dimension, allow_hyphen_values = true)]
    pub(crate) grasp_radius: Option<(f64, f64)>,
    /// Instead of the symmetric hand: a hand file whose numbers written as the string "A..B"
    /// are the variables (links = ["0.4..0.8", 0.4]).
    #[arg(long, value_name = "FILE")]
    pub(crate) hand: Option<std::path::PathBuf>,
    /// Fix l1 + l2 to this length: l2 is what l1 leaves of it (the design trades their ratio).
    #[arg(long, value_name = "L", value_parser = parse_length, allow_hyphen_values = true)]
    pub(crate) total_length: Option<f64>,
    /// The joint driven on every finger, for singularity-free and gci [default: base].
    #[arg(long, value_name = "JOINT", value_parser = clap::builder::PossibleValuesParser::new(["base", "elbow"]))]
    pub(crate) actuated: Option<String>,
    /// Seed of the starts after the first (the space's centre) [default: 1].
    #[arg(long, value_name = "N", value_parser = parse_seed, allow_hyphen_values = true)]
    pub(crate) seed: Option<u64>,
    /// Nelder-Mead starts, 1 to 64 [default: 8].
    #[arg(long, value_name = "N", value_parser = parse_count, allow_hyphen_values = true)]
    pub(crate) starts: Option<u32>,
    /// Nelder-Mead iterations a start, at most, 1 to 10000 [default: 300].
    #[arg(long, value_name = "N", value_parser = parse_count, allow_hyphen_values = true)]
    pub(crate) max_iterations: Option<u32>,
    /// Also draw the convergence (best so far against evaluations, a line a start) as SVG
    /// into FILE.
    #[arg(long, value_name = "FILE")]
    pub(crate) svg: Option<std::path::PathBuf>,
    /// Also draw it as PNG into FILE.
    #[arg(long, value_name = "FILE")]
    pub(crate) png: Option<std::path::PathBuf>,
}

/// The quantity an atlas maps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum AtlasMetric {
    /// The area of the constant-orientation workspace of P at --phi (CSV column `area`).
    Area,
    /// The total length of the orientation workspace: every φ at which the object can be held,
    /// degrees (CSV column `orientation_deg`).
    Orientation,
}

#[derive(Debug, Args)]
pub(crate) struct ChartArgs {
    /// Side L of the base triangle.
    #[arg(long, value_name = "L", value_parser = parse_length, allow_hyphen_values = true)]
    pub(crate) base_side: f64,
    /// Link lengths l1,l2 of every finger (on the reach charts: the design marked).
    #[arg(long, value_name = "L1,L2", value_parser = parse_lengths, allow_hyphen_values = true)]
    pub(crate) links: ::std::vec::Vec<f64>,
    /// What the x axis shows.
    #[arg(long = "x", value_name = "AXIS", value_enum, default_value_t = ChartAxis::Phi)]
    pub(crate) x: ChartAxis,
    /// Orientations φ of the Eq. 20 curves, degrees, comma-separated (reach charts only;
    /// default 0,60,90,120,180).
    #[arg(long, value_name = "DEGREES", value_parser = parse_angles, allow_hyphen_values = true)]
    pub(crate) phis: Option<::std::vec::Vec<f64>>,
    /// Write the chart as SVG into FILE.
    #[arg(long, value_name = "FILE")]
    pub(crate) svg: Option<std::path::PathBuf>,
    /// Write the chart as PNG into FILE.
    #[arg(long, value_name = "FILE")]
    pub(crate) png: Option<std::path::PathBuf>,
}

/// The x axis of `handsynth chart`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum ChartAxis {
    /// The orientation φ: the exact feasible set of l3 and the report's Eq. 20 set.
    Phi,
    /// l1 + l2 (also: sum): the report's Eq. 20a curves, one per --phis.
    #[value(alias = "sum")]
    Reach,
    /// |l1 − l2| (also: reach-difference): the report's Eq. 20b curves, one per --phis.
    #[value(alias = "reach-difference")]
    Difference,
}

/// Options shared by the commands that judge admissibility.
#[derive(Debug, Clone, Args)]
pub(crate) struct LimitArgs {
    /// Admissible total mobility F: N or A..B (the report's Eq. 3: 3..6).
    #[arg(long, value_name = "RANGE", default_value = "3..6", value_parser = parse_range, allow_hyphen_values = true)]
    pub(crate) mobility: IntRange,
    /// Admissible number of fingers n: N or A..B (the report's Eq. 4: 3..6).
    #[arg(long, value_name = "RANGE", default_value = "3..6", value_parser = parse_range, allow_hyphen_values = true)]
    pub(crate) fingers: IntRange,
    /// Fewest joints a finger may have.
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = parse_count, allow_hyphen_values = true)]
    pub(crate) min_joints: u32,
    /// Most joints a finger may have (no bound by default).
    #[arg(long, value_name = "N", value_parser = parse_count, allow_hyphen_values = true)]
    pub(crate) max_joints: Option<u32>,
    /// Planar hand (λ = 3) instead of spatial (λ = 6).
    #[arg(long)]
    pub(crate) planar: bool,
}

#[derive(Debug, Args)]
#[command(group = clap::ArgGroup::new("contact-kind").required(true).args(["contact_dof", "contact", "model"]))]
pub(crate) struct MobilityArgs {
    /// Joints of each finger, comma-separated: 3,6,6.
    #[arg(long, value_name = "LIST", value_parser = parse_list, allow_hyphen_values = true, required_unless_present = "model", conflicts_with = "model")]
    pub(crate) joints: Option<::std::vec::Vec<u32>>,
    /// Contact freedom f: one value for every finger, or one per finger (0,1,3).
    #[arg(long, value_name = "LIST", value_parser = parse_list, allow_hyphen_values = true)]
    pub(crate) contact_dof: Option<::std::vec::Vec<u32>>,
    /// Contact type of every finger, by its Table 1 name (see `handsynth contacts`).
    #[arg(long, value_name = "NAME")]
    pub(crate) contact: Option<String>,
    /// A hand of the catalogue, by name (see `handsynth hands`), instead of --joints and
    /// --contact: its joints, its contact, and its couplings (in the generic check, as
    /// constraints on the joint rates).
    #[arg(long, value_name = "NAME")]
    pub(crate) model: Option<String>,
    /// Also check the hand with screw theory on random generic geometry: total, object and
    /// internal mobility beside Grübler's count.
    #[arg(long)]
    pub(crate) generic: bool,
    /// Random instances the generic check draws, 1 to 1000 [default: 3]; only with --generic.
    #[arg(long, value_name = "K", value_parser = parse_trials, allow_hyphen_values = true)]
    pub(crate) trials: Option<u32>,
    /// Seed of the generic check's random instances [default: 1]; only with --generic.
    #[arg(long, value_name = "S", value_parser = parse_seed, allow_hyphen_values = true)]
    pub(crate) seed: Option<u64>,
    #[command(flatten)]
    pub(crate) limits: LimitArgs,
}

#[derive(Debug, Args)]
#[command(group = clap::ArgGroup::new("export-what").required(true).args(["contact_dof", "contact", "model", "base_side", "hand", "geometry"]))]
pub(crate) struct ExportArgs {
    /// Joints of each finger, comma-separated: 3,3,3.
    #[arg(long, value_name = "LIST", value_parser = parse_list, allow_hyphen_values = true, required_unless_present_any = ["model", "base_side", "hand", "geometry"], conflicts_with_all = ["model", "base_side", "hand", "geometry"])]
    pub(crate) joints: Option<::std::vec::Vec<u32>>,
    /// A structure on given geometry instead: every joint's axis and every contact's frame, from
    /// a TOML file (ARCHITECTURE.md, "Models for simulators").
    #[arg(long, value_name = "FILE")]
    pub(crate) geometry: Option<std::path::PathBuf>,
    /// Contact freedom f: one value for every finger, or one per finger.
    #[arg(long, value_name = "LIST", value_parser = parse_list, allow_hyphen_values = true)]
    pub(crate) contact_dof: Option<::std::vec::Vec<u32>>,
    /// Contact type of every finger, by its Table 1 name (see `handsynth contacts`).
    #[arg(long, value_name = "NAME")]
    pub(crate) contact: Option<String>,
    /// A hand of the catalogue, by name (see `handsynth hands`): its joints, contact and
    /// couplings.
    #[arg(long, value_name = "NAME")]
    pub(crate) model: Option<String>,
    /// Seed of the generic geometry (the generic check's first instance) [default: 1].
    #[arg(long, value_name = "S", value_parser = parse_seed, allow_hyphen_values = true, conflicts_with_all = ["base_side", "hand", "geometry"])]
    pub(crate) seed: Option<u64>,
    /// Planar hand (λ = 3): every axis along z.
    #[arg(long, conflicts_with_all = ["base_side", "hand", "geometry", "model"])]
    pub(crate) planar: bool,
    /// Write the model into FILE (whole or not at all) instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub(crate) out: Option<std::path::PathBuf>,
    /// A planar hand instead of a structure: the report's symmetric hand or --hand FILE,
    /// holding its object at the witness pose of --phi.
    #[command(flatten)]
    pub(crate) hand: HandArgs,
    /// With a planar hand: the object's orientation φ, degrees [default: 0].
    #[arg(long, value_name = "DEGREES", value_parser = parse_angle, allow_hyphen_values = true, conflicts_with_all = ["joints", "model", "geometry", "contact", "contact_dof"])]
    pub(crate) phi: Option<f64>,
}

#[derive(Debug, Args)]
pub(crate) struct SynthesizeArgs {
    /// Contact freedoms f to consider: N or A..B (default: every f of Table 1).
    #[arg(long, value_name = "RANGE", value_parser = parse_range, allow_hyphen_values = true, conflicts_with = "contact")]
    pub(crate) contact_dof: Option<IntRange>,
    /// Only this contact type, by its Table 1 name (see `handsynth contacts`).
    #[arg(long, value_name = "NAME")]
    pub(crate) contact: Option<String>,
    /// Let the fingers of one hand have different contacts (structures are multisets of
    /// (contact DOF, joints) pairs).
    #[arg(long)]
    pub(crate) mixed: bool,
    /// Count the structures of each (F, n, f) cell instead of listing them.
    #[arg(long)]
    pub(crate) count: bool,
    /// State the closed form of the admissible set and its derivation, and check it live.
    #[arg(long)]
    pub(crate) explain: bool,
    /// Check every structure listed with screw theory on random generic geometry (at most
    /// 20000 structures, and structures × trials at most 100000; not with --count).
    #[arg(long, conflicts_with = "count")]
    pub(crate) verify: bool,
    /// Random instances --verify draws for each structure, 1 to 1000 [default: 3]; only with
    /// --verify.
    #[arg(long, value_name = "K", value_parser = parse_trials, allow_hyphen_values = true)]
    pub(crate) trials: Option<u32>,
    /// Seed of --verify's random instances [default: 1]; only with --verify.
    #[arg(long, value_name = "S", value_parser = parse_seed, allow_hyphen_values = true)]
    pub(crate) seed: Option<u64>,
    #[command(flatten)]
    pub(crate) limits: LimitArgs,
}

#[cfg(test)]
mod tests {
    use clap::CommandFactory;

    use super::Cli;

    /// The options that are the command line's own: files it writes, and `--hand FILE` (the web
    /// takes the file as its request body).
    const FILE_OPTIONS: [&str; 5] = ["svg", "png", "csv", "hand", "out"];

    /// Every option of every command of the layer is an option of the command line of the same
    /// name and kind, and the reverse: the web, the OpenAPI document and the command line accept
    /// one set of options.
    #[test]
    fn the_command_line_and_the_command_layer_have_the_same_options() {
        let cli = Cli::command();
        for spec in handsynth_commands::COMMANDS {
            let sub = cli
                .find_subcommand(spec.name)
                .unwrap_or_else(|| panic!("no subcommand {}", spec.name));
            let mut from_cli: Vec<(String, bool)> = sub
                .get_arguments()
                .filter_map(|a| {
                    a.get_long()
                        .map(|l| (l.to_owned(), !a.get_action().takes_values()))
                })
                .filter(|(l, _)| {
                    !FILE_OPTIONS.contains(&l.as_str()) && l != "format" && l != "help"
                })
                .collect();
            let mut from_layer: Vec<(String, bool)> = spec
                .options()
                .map(|o| {
                    (
                        o.name.to_owned(),
                        o.kind == handsynth_commands::ValueKind::Flag,
                    )
                })
                .collect();
            from_cli.sort();
            from_layer.sort();
            assert_eq!(from_cli, from_layer, "{}", spec.name);
            let takes_hand = sub.get_arguments().any(|a| a.get_long() == Some("hand"));
            assert_eq!(takes_hand, spec.takes_hand, "{}", spec.name);
        }
    }
}
