//! `handsynth atlas` on the command line: the command layer computes the atlas; here are its
//! progress bar, its files and Ctrl-C.
//!
//! Files are written only once everything is computed, each into a temporary file that is then
//! renamed ([`write_atomically`]); Ctrl-C waits for a file being written to be whole, and exits
//! with code 130, so that an interrupted run leaves neither a half-written file nor a temporary
//! one.

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, PoisonError};

use handsynth_commands::{AtlasFiles, AtlasRequest, Format, atlas};
use handsynth_workspace::atlas::AtlasMetric;

use crate::args::{self, AtlasArgs};
use crate::bad_value;
use crate::files::{check_writable, write_atomically};
use crate::progress::Progress;

/// Exit code of a run stopped by Ctrl-C (128 + SIGINT), or by SIGTERM or SIGHUP, which are
/// handled the same way.
const INTERRUPTED: i32 = 130;

/// The `--csv` path that means standard output.
const STDOUT: &str = "-";

/// Files this run has written; locked while a file is being written, so that Ctrl-C waits for
/// it to be whole (and renamed) before the process exits.
static WRITTEN: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// On Ctrl-C: wait for a file being written, say what was written, exit with code 130.
fn exit_cleanly_on_interrupt() {
    // A second handler cannot be installed (only one command runs per process): then the
    // default action stands, which leaves at most a stale `.NAME.PID.tmp` beside a target.
    let _ = ctrlc::set_handler(|| {
        let written = WRITTEN
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .clone();
        let what = if written.is_empty() {
            "no file written".to_owned()
        } else {
            format!("wrote only {}", written.join(", "))
        };
        eprintln!("\nerror: interrupted: {what}");
        std::process::exit(INTERRUPTED);
    });
}

/// Writes `bytes` atomically, holding the lock Ctrl-C waits for.
fn write_file(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    let mut written = WRITTEN.lock().unwrap_or_else(PoisonError::into_inner);
    write_atomically(path, bytes)?;
    written.push(path.display().to_string());
    Ok(())
}

/// Refuses, before any work, outputs that cannot be written or that name one file twice.
fn check_outputs(args: &AtlasArgs) -> anyhow::Result<()> {
    let mut outputs: Vec<(&str, &PathBuf)> = Vec::new();
    outputs.extend(
        args.csv
            .iter()
            .filter(|p| p.as_os_str() != STDOUT)
            .map(|p| ("--csv", p)),
    );
    outputs.extend(args.png.iter().map(|p| ("--png", p)));
    outputs.extend(args.svg.iter().map(|p| ("--svg", p)));
    for (i, (flag, path)) in outputs.iter().enumerate() {
        check_writable(flag, path)?;
        if let Some((other, _)) = outputs[..i].iter().find(|(_, p)| p == path) {
            return Err(bad_value(
                flag,
                path.display(),
                format!("{other} writes the same file: expected another name"),
            ));
        }
    }
    Ok(())
}

pub(crate) fn run(args: &AtlasArgs, format: Format) -> anyhow::Result<String> {
    let request = AtlasRequest {
        base_side: args.base_side,
        grasp_radius: args.grasp_radius,
        l1: args.l1,
        l2: args.l2,
        total_length: args.total_length,
        ratio: args.ratio,
        palm: args.palm,
        grid: args.grid,
        metric: match args.metric {
            args::AtlasMetric::Area => AtlasMetric::Area,
            args::AtlasMetric::Orientation => AtlasMetric::Orientation,
        },
        phi: args.phi,
        joint_limits: args.real.joint_limits.clone(),
        contact_limits: args.real.contact_limits,
        object: args.real.object.clone(),
    };
    request.validate()?;
    check_outputs(args)?;
    // A new run starts with nothing written.
    WRITTEN
        .lock()
        .unwrap_or_else(PoisonError::into_inner)
        .clear();
    exit_cleanly_on_interrupt();
    let n = u64::from(args.grid);
    let progress = Progress::designs(n * n);
    let answer = atlas(&request, &|k| progress.advance(k));
    progress.finish();
    let mut answer = answer?;

    // Pictures first, then every file: nothing is written if a picture fails.
    let svg = args.svg.as_ref().map(|_| answer.svg());
    let png = args.png.as_ref().map(|_| answer.png()).transpose()?;
    let to_stdout = args.csv.as_ref().is_some_and(|p| p.as_os_str() == STDOUT);
    let mut files = AtlasFiles::default();
    if let Some(path) = args.csv.as_ref().filter(|_| !to_stdout) {
        write_file(path, answer.table_csv().as_bytes())?;
        files.csv = Some(path.display().to_string());
    }
    if let (Some(path), Some(svg)) = (&args.svg, &svg) {
        write_file(path, svg.as_bytes())?;
        files.svg = Some(path.display().to_string());
    }
    if let (Some(path), Some(png)) = (&args.png, &png) {
        write_file(path, png)?;
        files.png = Some(path.display().to_string());
    }
    answer.finished(files);
    if to_stdout {
        // The table is the output: written here, as it may be large; the summary is left out.
        let mut stdout = std::io::stdout().lock();
        match stdout
            .write_all(answer.table_csv().as_bytes())
            .and_then(|()| stdout.flush())
        {
            Ok(()) => {}
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {}
            Err(e) => return Err(anyhow::anyhow!("writing the CSV to standard output: {e}")),
        }
        return Ok(String::new());
    }
    Ok(answer.render(format)?)
}
