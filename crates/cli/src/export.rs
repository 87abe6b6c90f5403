//! `handsynth export`: a structure as a model a simulator loads ([`handsynth_commands::export`]),
//! MJCF or URDF, on standard output or into `--out FILE`.

use handsynth_commands::{LimitOptions, MobilityRequest};

use crate::args::{ExportArgs, Format};
use crate::bad_value;
use crate::files::{check_writable, write_atomically};

pub(crate) fn run(args: &ExportArgs, format: Format) -> anyhow::Result<String> {
    let mjcf = match format {
        Format::Mjcf => true,
        Format::Urdf => false,
        Format::Text => {
            // (Also the default: the user may have given no --format at all.)
            return Err(crate::BadInput(
                "export writes a model: add --format mjcf (MuJoCo) or --format urdf".to_owned(),
            )
            .into());
        }
        other => {
            return Err(bad_value(
                "--format",
                other.name(),
                "export writes a model: expected mjcf (MuJoCo) or urdf",
            ));
        }
    };
    if let Some(path) = &args.out {
        check_writable("--out", path)?;
    }
    let request = MobilityRequest {
        joints: args.joints.clone().unwrap_or_default(),
        contact_dof: args.contact_dof.clone(),
        contact: args.contact.clone(),
        model: args.model.clone(),
        generic: false,
        trials: None,
        seed: args.seed,
        limits: LimitOptions {
            planar: args.planar,
            ..LimitOptions::default()
        },
    };
    let export = if let Some(path) = &args.geometry {
        let text = std::fs::read_to_string(path).map_err(|e| {
            crate::BadInput(format!(
                "cannot read geometry file '{}': {e}",
                path.display()
            ))
        })?;
        handsynth_commands::export::export_geometry(&path.display().to_string(), &text)?
    } else if args.hand.base_side.is_some() || args.hand.hand.is_some() {
        handsynth_commands::export::export_hand(
            &crate::run::hand(&args.hand)?,
            args.phi.unwrap_or(0.0),
        )?
    } else {
        handsynth_commands::export::export(&request)?
    };
    let text = if mjcf {
        export.model.mjcf()
    } else {
        export.model.urdf()
    };
    Ok(match &args.out {
        None => text,
        Some(path) => {
            write_atomically(path, text.as_bytes())?;
            let measured = export
                .total
                .map_or_else(String::new, |t| format!(", {t} on this geometry"));
            let count = if export.couplings > 0 {
                format!(
                    "Grübler's {} less {} couplings",
                    export.mobility + export.couplings as i64,
                    export.couplings
                )
            } else {
                "Grübler".to_owned()
            };
            let what = if mjcf {
                format!("MJCF, {} degrees of freedom closed", export.model.dofs())
            } else {
                format!(
                    "URDF, {} finger joints (the open hand)",
                    export.model.finger_joints()
                )
            };
            format!(
                "wrote {} ({what}; mobility {} by {count}{measured})\n",
                path.display(),
                export.mobility
            )
        }
    })
}
