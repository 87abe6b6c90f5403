//! `handsynth atlas`: a metric of the report's symmetric hand for every design of an N × N grid
//! of link lengths (l1, l2), written as CSV and drawn as a heat map.
//!
//! Designs are evaluated on every core (rayon), one l1 value a task; the tasks' results are
//! collected in order, so the output is the same whatever the number of threads. Files are
//! written only once everything is computed, each into a temporary file that is then renamed
//! ([`write_atomically`]); Ctrl-C waits for a file being written to be whole, and exits with
//! code 130, so that an interrupted run leaves neither a half-written file nor a temporary one.

use std::fmt::Write as _;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Mutex, PoisonError};
use std::time::{Duration, Instant};

use handsynth_render::HeatMap;
use handsynth_workspace::{HandError, SymmetricHand, feasible_orientations, kernel};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressState, ProgressStyle};
use rayon::prelude::*;
use serde::Serialize;

use crate::args::{AtlasArgs, AtlasMetric, Format};
use crate::output::{Table, check_writable, json, num, write_atomically};
use crate::{BadInput, bad_value};

/// The largest `--grid`.
const MAX_GRID: u32 = 4000;
/// How long a run goes before its progress bar is shown (on a terminal only).
const SHOW_PROGRESS_AFTER: Duration = Duration::from_secs(1);
/// Designs between two progress updates.
const PROGRESS_BATCH: usize = 64;
/// Exit code of a run stopped by Ctrl-C (128 + SIGINT).
const INTERRUPTED: i32 = 130;

impl AtlasMetric {
    /// The CSV column and JSON name.
    fn column(self) -> &'static str {
        match self {
            AtlasMetric::Area => "area",
            AtlasMetric::Orientation => "orientation_deg",
        }
    }

    /// What the values are, for people.
    fn label(self, phi_deg: f64) -> String {
        match self {
            AtlasMetric::Area => format!("workspace area at φ = {}°", num(phi_deg, 6)),
            AtlasMetric::Orientation => "total orientation range, degrees".to_owned(),
        }
    }

    /// What a zero means.
    fn zero_label(self) -> &'static str {
        match self {
            AtlasMetric::Area => "empty workspace",
            AtlasMetric::Orientation => "no orientation",
        }
    }

    /// The value of one design.
    fn eval(self, hand: &SymmetricHand, phi: f64) -> Result<f64, HandError> {
        match self {
            AtlasMetric::Area => Ok(kernel::symmetric_area(hand, phi)),
            AtlasMetric::Orientation => {
                Ok(feasible_orientations(&hand.hand()?)?.total.to_degrees())
            }
        }
    }
}

/// `n` evenly spaced values from `a` to `b`, both included (`a` alone when `n` is 1).
fn axis((a, b): (f64, f64), n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| {
            if i + 1 == n && n > 1 {
                b
            } else if i == 0 {
                a
            } else {
                a + (b - a) * (i as f64 / (n - 1) as f64)
            }
        })
        .collect()
}

/// Files this run has written; locked while a file is being written, so that Ctrl-C waits for
/// it to be whole (and renamed) before the process exits.
static WRITTEN: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// On Ctrl-C: wait for a file being written, say what was written, exit with code 130.
fn exit_cleanly_on_interrupt() {
    // A new run (the web server runs many in one process) starts with nothing written.
    WRITTEN
        .lock()
        .unwrap_or_else(PoisonError::into_inner)
        .clear();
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

/// A progress bar on stderr, shown only once the run has taken a second, and only if stderr is
/// a terminal (indicatif's stderr target draws nothing otherwise).
struct Progress {
    bar: ProgressBar,
    start: Instant,
    shown: AtomicBool,
}

impl Progress {
    fn new(total: u64) -> Progress {
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template(
            "atlas {bar:40.cyan/blue} {done}/{all} designs, {rate}/s, {eta} left",
        ) {
            let rate = |state: &ProgressState, w: &mut dyn std::fmt::Write| {
                let _ = w.write_str(&count(state.per_sec().round() as usize));
            };
            let done = |state: &ProgressState, w: &mut dyn std::fmt::Write| {
                let _ = w.write_str(&count(state.pos() as usize));
            };
            let all = |state: &ProgressState, w: &mut dyn std::fmt::Write| {
                let _ = w.write_str(&count(state.len().unwrap_or(0) as usize));
            };
            bar.set_style(
                style
                    .with_key("rate", rate)
                    .with_key("done", done)
                    .with_key("all", all)
                    .progress_chars("█▉▊▋▌▍▎▏ "),
            );
        }
        Progress {
            bar,
            start: Instant::now(),
            shown: AtomicBool::new(false),
        }
    }

    fn advance(&self, designs: usize) {
        self.bar.inc(designs as u64);
        if !self.shown.load(Ordering::Relaxed)
            && self.start.elapsed() >= SHOW_PROGRESS_AFTER
            && !self.shown.swap(true, Ordering::Relaxed)
        {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.bar.enable_steady_tick(Duration::from_millis(250));
        }
    }
}

/// One l1 value's designs: their values (l2 ascending) and their CSV rows.
struct Column {
    values: Vec<f64>,
    csv: String,
}

/// The best design: the greatest value, the first in CSV order among equals.
#[derive(Debug, Clone, Copy, Serialize)]
struct Best {
    l1: f64,
    l2: f64,
    value: f64,
}

#[derive(Serialize)]
struct Files {
    csv: String,
    png: Option<String>,
    svg: Option<String>,
}

#[derive(Serialize)]
struct Answer {
    metric: &'static str,
    phi_deg: Option<f64>,
    base_side: f64,
    grasp_radius: f64,
    grid: usize,
    designs: usize,
    l1: [f64; 2],
    l2: [f64; 2],
    /// `null` when every design's value is 0.
    best: Option<Best>,
    /// How many designs reach the best value (the best is the first of them in CSV order).
    best_count: usize,
    /// Designs whose value is not 0.
    nonzero: usize,
    /// Time to evaluate the designs.
    seconds: f64,
    designs_per_second: f64,
    /// Time of the whole run, files included.
    total_seconds: f64,
    threads: usize,
    files: Files,
}

fn check(args: &AtlasArgs) -> anyhow::Result<()> {
    if args.grid == 0 || args.grid > MAX_GRID {
        return Err(bad_value(
            "--grid",
            args.grid,
            format!("expected 1 to {MAX_GRID} values per axis"),
        ));
    }
    if args.base_side <= 0.0 {
        return Err(bad_value(
            "--base-side",
            args.base_side,
            "expected a positive length",
        ));
    }
    for (flag, (a, b)) in [("--l1", args.l1), ("--l2", args.l2)] {
        if a <= 0.0 {
            return Err(bad_value(
                flag,
                format!("{a}..{b}"),
                "links must be positive: expected A > 0",
            ));
        }
    }
    if args.metric != AtlasMetric::Area && args.phi.is_some() {
        return Err(bad_value(
            "--phi",
            args.phi.unwrap_or_default(),
            "--phi applies to --metric area only (the orientation metric covers every φ)",
        ));
    }
    let mut outputs = vec![("--csv", &args.csv)];
    outputs.extend(args.png.iter().map(|p| ("--png", p)));
    outputs.extend(args.svg.iter().map(|p| ("--svg", p)));
    for (i, (flag, path)) in outputs.iter().enumerate() {
        check_writable(flag, path)?;
        if path.is_dir() {
            return Err(bad_value(
                flag,
                path.display(),
                "this is a folder: expected a file name",
            ));
        }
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
    let started = Instant::now();
    check(args)?;
    let n = args.grid as usize;
    let phi_deg = args.phi.unwrap_or(0.0);
    let phi = phi_deg.to_radians();
    let metric = args.metric;
    let design = |l1: f64, l2: f64| SymmetricHand {
        base_side: args.base_side,
        l1,
        l2,
        grasp_radius: args.grasp_radius,
    };
    // Both corners: every design of the grid lies between them.
    for (l1, l2) in [(args.l1.0, args.l2.0), (args.l1.1, args.l2.1)] {
        design(l1, l2)
            .validate()
            .map_err(|e| BadInput(e.to_string()))?;
    }
    let (l1s, l2s) = (axis(args.l1, n), axis(args.l2, n));
    exit_cleanly_on_interrupt();

    // Evaluate: one task an l1 value, collected in order.
    // Each l2 is written n times: format it once.
    let l2_text: Vec<String> = l2s.iter().map(f64::to_string).collect();
    let progress = Progress::new((n * n) as u64);
    let compute = Instant::now();
    let columns = l1s
        .par_iter()
        .map(|&l1| -> Result<Column, HandError> {
            let mut column = Column {
                values: Vec::with_capacity(n),
                csv: String::with_capacity(n * 48),
            };
            let l1_text = format!("{l1},");
            for (j, (&l2, l2_text)) in l2s.iter().zip(&l2_text).enumerate() {
                let v = metric.eval(&design(l1, l2), phi)?;
                column.values.push(v);
                column.csv.push_str(&l1_text);
                column.csv.push_str(l2_text);
                let _ = writeln!(column.csv, ",{v}");
                if (j + 1).is_multiple_of(PROGRESS_BATCH) {
                    progress.advance(PROGRESS_BATCH);
                }
            }
            progress.advance(n % PROGRESS_BATCH);
            Ok(column)
        })
        .collect::<Result<Vec<Column>, HandError>>();
    let seconds = compute.elapsed().as_secs_f64();
    progress.bar.finish_and_clear();
    let columns = columns.map_err(|e| BadInput(e.to_string()))?;

    // The best design, the first among equals in CSV order (l1, then l2, ascending).
    let mut best: Option<Best> = None;
    let (mut nonzero, mut best_count) = (0, 0);
    for (i, column) in columns.iter().enumerate() {
        for (j, &v) in column.values.iter().enumerate() {
            if v != 0.0 {
                nonzero += 1;
            }
            if v > 0.0 && best.is_none_or(|b| v > b.value) {
                best = Some(Best {
                    l1: l1s[i],
                    l2: l2s[j],
                    value: v,
                });
                best_count = 0;
            }
            if best.is_some_and(|b| v == b.value) {
                best_count += 1;
            }
        }
    }

    // The heat map wants rows of l2 and columns of l1.
    let picture = if args.png.is_some() || args.svg.is_some() {
        let mut grid = vec![0.0; n * n];
        for (i, column) in columns.iter().enumerate() {
            for (j, &v) in column.values.iter().enumerate() {
                grid[j * n + i] = v;
            }
        }
        Some(grid)
    } else {
        None
    };

    let header = format!("l1,l2,{}\n", metric.column());
    let mut csv =
        String::with_capacity(header.len() + columns.iter().map(|c| c.csv.len()).sum::<usize>());
    csv.push_str(&header);
    // Each column is freed once copied: the CSV is held about once, not twice.
    for column in columns {
        csv.push_str(&column.csv);
    }

    let label = metric.label(phi_deg);
    let mut svg_text = None;
    let mut png_bytes = None;
    if let Some(grid) = &picture {
        let title = format!("Atlas of the report's symmetric hand: {label}");
        let subtitle = format!(
            "L = {}, l3 = {}; {n} × {n} designs, l1 (proximal link) {} .. {}, l2 (distal link) {} .. {}",
            args.base_side, args.grasp_radius, args.l1.0, args.l1.1, args.l2.0, args.l2.1
        );
        let best_note = if best_count > 1 {
            format!("(the first of {} with this value)", designs(best_count))
        } else {
            String::new()
        };
        let map = HeatMap {
            values: grid,
            columns: n,
            rows: n,
            x_range: [l1s[0], l1s[n - 1]],
            y_range: [l2s[0], l2s[n - 1]],
            x_label: "l1",
            y_label: "l2",
            metric_label: &label,
            zero_label: Some(metric.zero_label()),
            best: best.map(|b| [b.l1, b.l2, b.value]),
            best_note: &best_note,
            title: &title,
            subtitle: &subtitle,
        };
        if args.svg.is_some() {
            svg_text = Some(handsynth_render::heatmap_svg(&map));
        }
        if args.png.is_some() {
            png_bytes = Some(handsynth_render::heatmap_png(&map)?);
        }
    }

    write_file(&args.csv, csv.as_bytes())?;
    drop(csv);
    if let (Some(path), Some(svg)) = (&args.svg, &svg_text) {
        write_file(path, svg.as_bytes())?;
    }
    if let (Some(path), Some(png)) = (&args.png, &png_bytes) {
        write_file(path, png)?;
    }

    let designs = n * n;
    let answer = Answer {
        metric: metric.column(),
        phi_deg: (metric == AtlasMetric::Area).then_some(phi_deg),
        base_side: args.base_side,
        grasp_radius: args.grasp_radius,
        grid: n,
        designs,
        l1: [args.l1.0, args.l1.1],
        l2: [args.l2.0, args.l2.1],
        best,
        best_count,
        nonzero,
        seconds,
        designs_per_second: designs as f64 / seconds.max(1e-9),
        total_seconds: started.elapsed().as_secs_f64(),
        threads: rayon::current_num_threads(),
        files: Files {
            csv: args.csv.display().to_string(),
            png: args.png.as_ref().map(|p| p.display().to_string()),
            svg: args.svg.as_ref().map(|p| p.display().to_string()),
        },
    };
    Ok(match format {
        Format::Json => json(&answer)?,
        Format::Text => text(&answer, &label),
        Format::Md => format!(
            "```text\n{}```\n\n{}",
            text(&answer, &label),
            table(&answer).to_markdown()
        ),
        Format::Csv => table(&answer).to_csv()?,
        Format::Tex => format!(
            "{}{}",
            crate::output::tex_comment(&text(&answer, &label)),
            table(&answer).to_tex()
        ),
    })
}

/// `1234567` as `1 234 567`.
fn count(v: usize) -> String {
    let digits = v.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

/// `1 design`, `1 000 designs`.
fn designs(v: usize) -> String {
    format!("{} design{}", count(v), if v == 1 { "" } else { "s" })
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
fn text(a: &Answer, label: &str) -> String {
    const INDENT: &str = "        ";
    let mut out = format!(
        "Atlas: {label}\nThe report's symmetric hand, L = {}, l3 = {}\n",
        a.base_side, a.grasp_radius
    );
    out.push_str(&format!(
        "Grid:   {g} × {g} = {}\n",
        designs(a.designs),
        g = a.grid
    ));
    for (name, r) in [("l1", a.l1), ("l2", a.l2)] {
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
            if a.best_count > 1 {
                out.push_str(&format!(
                    "{INDENT}(the first, by l1 then l2, of {} with this value)\n",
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
        count(a.nonzero),
        designs(a.designs),
        num(100.0 * a.nonzero as f64 / a.designs as f64, 2)
    ));
    out.push_str(&format!(
        "Time:   {} on {} thread{}, {} designs/s ({} in all)\n",
        duration(a.seconds),
        a.threads,
        if a.threads == 1 { "" } else { "s" },
        count(a.designs_per_second.round() as usize),
        duration(a.total_seconds)
    ));
    out.push_str(&format!(
        "Wrote:  {} (CSV: l1,l2,{}, a row a design)\n",
        a.files.csv, a.metric
    ));
    for (path, kind) in [(&a.files.svg, "SVG"), (&a.files.png, "PNG")] {
        if let Some(p) = path {
            out.push_str(&format!("{INDENT}{p} (heat map, {kind})\n"));
        }
    }
    out
}

fn table(a: &Answer) -> Table {
    let mut t = Table::new(&["quantity", "value"]);
    let mut row = |k: &str, v: String| t.push(vec![k.to_owned(), v]);
    row("metric", a.metric.to_owned());
    if let Some(phi) = a.phi_deg {
        row("phi_deg", phi.to_string());
    }
    row("base_side", a.base_side.to_string());
    row("grasp_radius", a.grasp_radius.to_string());
    row("grid", a.grid.to_string());
    row("designs", a.designs.to_string());
    row("l1", format!("{}..{}", a.l1[0], a.l1[1]));
    row("l2", format!("{}..{}", a.l2[0], a.l2[1]));
    if let Some(b) = &a.best {
        row("best_l1", b.l1.to_string());
        row("best_l2", b.l2.to_string());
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
    row("csv", a.files.csv.clone());
    if let Some(p) = &a.files.svg {
        row("svg", p.clone());
    }
    if let Some(p) = &a.files.png {
        row("png", p.clone());
    }
    t
}
