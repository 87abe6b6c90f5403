//! Each command line as a request to the command layer ([`handsynth_commands`]): the parsed
//! arguments become the request, the answer is rendered in `--format`, and the pictures and
//! tables the options name are written to their files.

use std::path::{Path, PathBuf};

use handsynth_commands as commands;
use handsynth_commands::{
    ChartAxis, ChartRequest, CriteriaRequest, Format, HandFile, HandOptions, LimitOptions,
    MobilityRequest, OrientationRequest, SynthesizeRequest, WorkspaceRequest, Written,
};

use crate::args::{ChartArgs, Cli, Command, HandArgs, LimitArgs, MobilityArgs, SynthesizeArgs};
use crate::files::{check_writable, write_atomically};
use crate::{BadInput, args};

/// Runs the command and returns everything it prints.
pub(crate) fn run(cli: &Cli) -> anyhow::Result<String> {
    match &cli.command {
        Command::Export(args) => return crate::export::run(args, cli.format),
        Command::Report(args) => return crate::report_command::run(args, cli.format),
        _ => {}
    }
    let format = answer_format(cli.format)?;
    Ok(match &cli.command {
        Command::Contacts => commands::contacts().render(format)?,
        Command::Hands => commands::hands()?.render(format)?,
        Command::Mobility(args) => commands::mobility(&mobility(args))?.render(format)?,
        Command::Synthesize(args) => commands::synthesize(&synthesize(args))?.render(format)?,
        Command::PaperCheck => {
            crate::progress::while_working("paper-check", commands::paper_check)?.render(format)?
        }
        Command::Workspace(args) => {
            let request = WorkspaceRequest {
                hand: hand(&args.hand)?,
                phi: args.phi,
                phi_range: args.phi_range,
                actuated: args.actuated.clone(),
                characteristic_length: args.characteristic_length,
            };
            let pictures = Pictures::checked(&args.svg, &args.png)?;
            // Tracing the loci of every working mode can take a second or two.
            let answer = if request.actuated.is_some() {
                crate::progress::while_working("workspace", || commands::workspace(&request))?
            } else {
                commands::workspace(&request)?
            };
            pictures.write(|| answer.svg())?;
            answer.render(format)?
        }
        Command::Criteria(args) => commands::criteria(&CriteriaRequest {
            base_side: args.base_side,
            links: args.links.clone(),
        })?
        .render(format)?,
        Command::Chart(args) => chart(args, format)?,
        Command::Orientation(args) => {
            let request = OrientationRequest {
                hand: hand(&args.hand)?,
                profile: args.profile,
            };
            let pictures = Pictures::checked(&args.svg, &args.png)?;
            let answer = commands::orientation(&request)?;
            pictures.write(|| answer.svg())?;
            answer.render(format)?
        }
        Command::Atlas(args) => crate::atlas::run(args, format)?,
        Command::Optimize(args) => {
            let request = commands::OptimizeRequest {
                metric: args.metric.clone(),
                phi: args.phi,
                phi_range: args.phi_range,
                base_side: args.base_side,
                links: args.links.clone(),
                grasp_radius: args.grasp_radius,
                hand: args
                    .hand
                    .as_ref()
                    .map(|path| {
                        std::fs::read_to_string(path)
                            .map(|text| HandFile {
                                name: path.display().to_string(),
                                text,
                            })
                            .map_err(|e| {
                                BadInput(format!("cannot read hand file '{}': {e}", path.display()))
                            })
                    })
                    .transpose()?,
                total_length: args.total_length,
                actuated: args.actuated.clone(),
                seed: args.seed,
                starts: args.starts,
                max_iterations: args.max_iterations,
            };
            request.validate()?;
            let pictures = Pictures::checked(&args.svg, &args.png)?;
            let answer = crate::progress::while_working("optimize", || {
                commands::optimize(&request, &|_| {})
            })?;
            pictures.write(|| answer.svg())?;
            answer.render(format)?
        }
        Command::Report(_) | Command::Export(_) => unreachable!("run above"),
        Command::Serve(args) => crate::serve::run(args)?,
    })
}

/// The form of a command's answer; a model's forms are `export`'s alone.
fn answer_format(f: args::Format) -> anyhow::Result<Format> {
    Ok(match f {
        args::Format::Text => Format::Text,
        args::Format::Json => Format::Json,
        args::Format::Csv => Format::Csv,
        args::Format::Md => Format::Md,
        args::Format::Tex => Format::Tex,
        args::Format::Mjcf | args::Format::Urdf => {
            return Err(crate::bad_value(
                "--format",
                f.name(),
                "a model is written by export alone: expected text, json, csv, md or tex",
            ));
        }
    })
}

/// The hand the options describe; a hand file is read here, and named by its path.
pub(crate) fn hand(args: &HandArgs) -> anyhow::Result<HandOptions> {
    let file = match &args.hand {
        Some(path) => Some(HandFile {
            name: path.display().to_string(),
            text: std::fs::read_to_string(path).map_err(|e| {
                BadInput(format!("cannot read hand file '{}': {e}", path.display()))
            })?,
        }),
        None => None,
    };
    Ok(HandOptions {
        base_side: args.base_side,
        links: args.links.clone(),
        grasp_radius: args.grasp_radius,
        joint_limits: args.real.joint_limits.clone(),
        contact_limits: args.real.contact_limits,
        object: args.real.object.clone(),
        file,
    })
}

fn limits(args: &LimitArgs) -> LimitOptions {
    LimitOptions {
        mobility: args.mobility,
        fingers: args.fingers,
        min_joints: args.min_joints,
        max_joints: args.max_joints,
        planar: args.planar,
    }
}

fn mobility(args: &MobilityArgs) -> MobilityRequest {
    MobilityRequest {
        joints: args.joints.clone().unwrap_or_default(),
        contact_dof: args.contact_dof.clone(),
        contact: args.contact.clone(),
        model: args.model.clone(),
        generic: args.generic,
        trials: args.trials,
        seed: args.seed,
        limits: limits(&args.limits),
    }
}

fn synthesize(args: &SynthesizeArgs) -> SynthesizeRequest {
    SynthesizeRequest {
        contact_dof: args.contact_dof,
        contact: args.contact.clone(),
        mixed: args.mixed,
        count: args.count,
        explain: args.explain,
        verify: args.verify,
        trials: args.trials,
        seed: args.seed,
        limits: limits(&args.limits),
    }
}

/// The `--svg` and `--png` files of a picture, checked before any work.
struct Pictures<'a> {
    svg: Option<&'a Path>,
    png: Option<&'a Path>,
}

impl<'a> Pictures<'a> {
    fn checked(svg: &'a Option<PathBuf>, png: &'a Option<PathBuf>) -> anyhow::Result<Pictures<'a>> {
        for (flag, path) in [("--svg", svg), ("--png", png)] {
            if let Some(path) = path {
                check_writable(flag, path)?;
            }
        }
        Ok(Pictures {
            svg: svg.as_deref(),
            png: png.as_deref(),
        })
    }

    /// Writes the picture `svg` draws, if asked for (the PNG is rendered first: nothing is
    /// written if it fails); returns what was written.
    fn write(
        &self,
        svg: impl FnOnce() -> String,
    ) -> anyhow::Result<Vec<(&'static str, &'a Path, Vec<u8>)>> {
        if self.svg.is_none() && self.png.is_none() {
            return Ok(Vec::new());
        }
        let svg = svg();
        let png = self
            .png
            .map(|_| handsynth_render::svg_to_png(&svg))
            .transpose()?;
        let mut written = Vec::new();
        if let Some(path) = self.svg {
            write_atomically(path, svg.as_bytes())?;
            written.push(("svg", path, Vec::new()));
        }
        if let (Some(path), Some(png)) = (self.png, png) {
            write_atomically(path, &png)?;
            written.push(("png", path, png));
        }
        Ok(written)
    }
}

/// The `[width, height]` of a PNG, from its header.
fn png_size(png: &[u8]) -> [u32; 2] {
    let be = |i: usize| {
        png.get(i..i + 4)
            .and_then(|b| <[u8; 4]>::try_from(b).ok())
            .map_or(0, u32::from_be_bytes)
    };
    [be(16), be(20)]
}

/// A chart is a picture: it needs `--svg`, `--png` or both, and the text says what was written.
fn chart(args: &ChartArgs, format: Format) -> anyhow::Result<String> {
    let request = ChartRequest {
        base_side: args.base_side,
        links: args.links.clone(),
        x: match args.x {
            args::ChartAxis::Phi => ChartAxis::Phi,
            args::ChartAxis::Reach => ChartAxis::Reach,
            args::ChartAxis::Difference => ChartAxis::Difference,
        },
        phis: args.phis.clone(),
    };
    // The hand's own errors come first, as they always have.
    handsynth_commands::symmetric(args.base_side, &args.links, 0.0)?;
    if args.svg.is_none() && args.png.is_none() {
        return Err(BadInput(
            "no output file: a chart is a picture, expected --svg FILE, --png FILE or both"
                .to_owned(),
        )
        .into());
    }
    let pictures = Pictures::checked(&args.svg, &args.png)?;
    let mut answer = commands::chart(&request)?;
    for (kind, path, png) in pictures.write(|| answer.svg())? {
        let size_px = if kind == "png" {
            png_size(&png)
        } else {
            answer.svg_size_px()
        };
        answer.wrote(Written {
            format: kind,
            path: path.display().to_string(),
            size_px,
        });
    }
    Ok(answer.render(format)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn png_size_reads_the_header() {
        let png = handsynth_render::svg_to_png(
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="30" height="20"><rect width="5" height="5"/></svg>"#,
        )
        .expect("renders");
        assert_eq!(png_size(&png), [30, 20]);
        assert_eq!(png_size(b"short"), [0, 0]);
    }
}
