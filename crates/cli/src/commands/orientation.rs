//! `handsynth orientation`: the orientations at which the object can be held, as exact
//! intervals, and optionally the area profile.

use handsynth_workspace::{classify, feasible_orientations};
use serde::Serialize;

use super::hand::choose;
use crate::args::{Format, OrientationArgs};
use crate::output::{Table, check_writable, json, num, write_atomically};

#[derive(Serialize)]
struct ProfilePoint {
    phi_deg: f64,
    area: f64,
}

#[derive(Serialize)]
struct Answer {
    intervals_deg: Vec<[f64; 2]>,
    total_deg: f64,
    intervals_rad: Vec<[f64; 2]>,
    total_rad: f64,
    events: usize,
    profile: Option<Vec<ProfilePoint>>,
}

pub(crate) fn run(args: &OrientationArgs, format: Format) -> anyhow::Result<String> {
    let chosen = choose(&args.hand)?;
    for (flag, path) in [("--svg", &args.svg), ("--png", &args.png)] {
        if let Some(path) = path {
            check_writable(flag, path)?;
        }
    }
    let set = feasible_orientations(&chosen.hand).map_err(|e| crate::BadInput(e.to_string()))?;
    let drawing = args.svg.is_some() || args.png.is_some();
    // A picture needs a curve: 360 samples unless --profile says otherwise.
    let samples = args.profile.or(drawing.then_some(360));
    let tol = chosen.hand.tolerance();
    let profile: Option<Vec<ProfilePoint>> = samples.map(|n| {
        (1..=n)
            .map(|k| {
                let phi_deg = -180.0 + 360.0 * f64::from(k) / f64::from(n);
                let area = classify(&chosen.hand.annuli(phi_deg.to_radians()), &tol)
                    .1
                    .area;
                ProfilePoint { phi_deg, area }
            })
            .collect()
    });
    let intervals_deg: Vec<[f64; 2]> = set
        .intervals
        .iter()
        .map(|[a, b]| [a.to_degrees(), b.to_degrees()])
        .collect();
    let answer = Answer {
        total_deg: set.total.to_degrees(),
        intervals_deg,
        intervals_rad: set.intervals.clone(),
        total_rad: set.total,
        events: set.events,
        profile: args.profile.and(profile.as_ref().map(|p| {
            p.iter()
                .map(|q| ProfilePoint {
                    phi_deg: q.phi_deg,
                    area: q.area,
                })
                .collect()
        })),
    };
    if drawing {
        let points: Vec<(f64, f64)> = profile
            .iter()
            .flatten()
            .map(|p| (p.phi_deg, p.area))
            .collect();
        let title = format!("Workspace area against orientation — {}", chosen.label);
        let svg = handsynth_render::profile_svg(&points, &answer.intervals_deg, &title);
        if let Some(path) = &args.svg {
            write_atomically(path, svg.as_bytes())?;
        }
        if let Some(path) = &args.png {
            write_atomically(path, &handsynth_render::svg_to_png(&svg)?)?;
        }
    }
    let mut table = Table::new(&["from_deg", "to_deg", "width_deg"]);
    for [a, b] in &answer.intervals_deg {
        table.push(vec![a.to_string(), b.to_string(), (b - a).to_string()]);
    }
    let text = || {
        let mut out = format!(
            "Orientations at which the object can be held\n{}\n\n",
            chosen.label
        );
        if answer.intervals_deg.is_empty() {
            out.push_str("None: the workspace is empty at every orientation.\n");
        } else {
            let mut t = Table::new(&["from", "to", "width"]);
            for [a, b] in &answer.intervals_deg {
                t.push(vec![
                    format!("{}°", num(*a, 9)),
                    format!("{}°", num(*b, 9)),
                    format!("{}°", num(b - a, 9)),
                ]);
            }
            out.push_str(&t.to_text());
            out.push_str(&format!(
                "\nTotal: {}° ({} rad), from {} candidate events\n",
                num(answer.total_deg, 9),
                num(answer.total_rad, 12),
                answer.events
            ));
        }
        out.push_str(
            "Intervals are exact up to 1e-12 rad: their ends are circle tangencies and triple\n\
             concurrencies found from closed forms and polynomial roots, not by sampling.\n",
        );
        if let (Some(points), Some(_)) = (&profile, args.profile) {
            out.push_str("\nArea profile:\n");
            let mut t = Table::new(&["φ", "area"]);
            for p in points {
                t.push(vec![format!("{}°", num(p.phi_deg, 6)), num(p.area, 9)]);
            }
            out.push_str(&t.to_text());
        }
        out
    };
    Ok(match format {
        Format::Json => json(&answer)?,
        Format::Csv => table.to_csv()?,
        Format::Md => format!("```text\n{}```\n", text()),
        Format::Tex => format!("{}{}", crate::output::tex_comment(&text()), table.to_tex()),
        Format::Text => text(),
    })
}
