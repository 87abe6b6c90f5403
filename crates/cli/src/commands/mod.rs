//! One module a command; each turns parsed options into library calls and rendered text.

mod atlas;
mod chart;
mod contacts;
mod criteria;
mod generic;
pub(crate) mod hand;
mod mobility;
mod orientation;
mod paper_check;
mod report;
mod serve;
mod synthesize;
mod workspace;

use handsynth_synthesis::{ContactType, Limits, Space, enumerate};

use crate::args::{Cli, Command, LimitArgs};
use crate::bad_value;

/// Runs the command and returns everything it prints.
pub(crate) fn run(cli: &Cli) -> anyhow::Result<String> {
    match &cli.command {
        Command::Contacts => contacts::run(cli.format),
        Command::Mobility(args) => mobility::run(args, cli.format),
        Command::Synthesize(args) => synthesize::run(args, cli.format),
        Command::PaperCheck => paper_check::run(cli.format),
        Command::Workspace(args) => workspace::run(args, cli.format),
        Command::Criteria(args) => criteria::run(args, cli.format),
        Command::Chart(args) => chart::run(args, cli.format),
        Command::Orientation(args) => orientation::run(args, cli.format),
        Command::Atlas(args) => atlas::run(args, cli.format),
        Command::Report(args) => report::run(args, cli.format),
        Command::Serve(args) => serve::run(args),
    }
}

pub(crate) fn space(planar: bool) -> Space {
    if planar {
        Space::Planar
    } else {
        Space::Spatial
    }
}

/// The limits of `--mobility`, `--fingers`, `--min-joints`, `--max-joints`, each checked with
/// its flag named.
pub(crate) fn limits(args: &LimitArgs) -> anyhow::Result<Limits> {
    if args.fingers.min() == 0 {
        return Err(bad_value(
            "--fingers",
            args.fingers,
            "a hand needs at least one finger",
        ));
    }
    if args.fingers.max() > enumerate::MAX_FINGERS {
        return Err(bad_value(
            "--fingers",
            args.fingers,
            format!("expected at most {} fingers", enumerate::MAX_FINGERS),
        ));
    }
    if args.mobility.max() > enumerate::MAX_MOBILITY {
        return Err(bad_value(
            "--mobility",
            args.mobility,
            format!("expected a mobility of at most {}", enumerate::MAX_MOBILITY),
        ));
    }
    for (flag, value) in [
        ("--min-joints", Some(args.min_joints)),
        ("--max-joints", args.max_joints),
    ] {
        if let Some(v) = value.filter(|&v| v > enumerate::MAX_JOINTS) {
            return Err(bad_value(
                flag,
                v,
                format!("expected at most {} joints", enumerate::MAX_JOINTS),
            ));
        }
    }
    if let Some(max) = args.max_joints.filter(|&m| m < args.min_joints) {
        return Err(bad_value(
            "--max-joints",
            max,
            format!("expected at least --min-joints ({})", args.min_joints),
        ));
    }
    Ok(Limits {
        mobility: args.mobility,
        fingers: args.fingers,
        min_joints: args.min_joints,
        max_joints: args.max_joints,
    })
}

/// The freedoms `--contact NAME` leaves in `space`.
pub(crate) fn contact_dof(name: &str, space: Space) -> anyhow::Result<u32> {
    let contact = ContactType::from_name(name).map_err(|e| bad_value("--contact", name, e))?;
    contact.dof(space).map_err(|e| {
        let planar: Vec<&str> = ContactType::ALL
            .iter()
            .filter(|c| c.planar_dof().is_some())
            .map(|c| c.name())
            .collect();
        bad_value(
            "--contact",
            name,
            format!("{e}; drop --planar, or choose one of {}", planar.join(", ")),
        )
    })
}

/// An integer with a true minus sign, as the rest of the text writes it.
pub(crate) fn signed(value: i64) -> String {
    if value < 0 {
        format!("−{}", value.unsigned_abs())
    } else {
        value.to_string()
    }
}

/// `spatial (λ = 6)`.
pub(crate) fn space_label(space: Space) -> String {
    format!("{} (λ = {})", space.name(), space.lambda())
}
