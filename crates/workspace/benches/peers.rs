//! The area kernel beside its peers, on one fixed set of symmetric hands and orientations:
//! the timing half of `bench/run` (which also times Shapely, in Python, on the same set).
//!
//! ```text
//! cargo bench -p handsynth-workspace --bench peers -- generate CASES.csv
//! cargo bench -p handsynth-workspace --bench peers -- run CASES.csv [PEER.tsv ...]
//! cargo bench -p handsynth-workspace --bench peers -- profile CASES.csv SECONDS
//! ```
//!
//! `generate` writes the set: a grid of `l1, l2, l3, φ` of the report's symmetric hand with
//! `L = 1`, one row per case with the three annuli spelled out, so that every peer intersects
//! the very same circles. `run` times this project's kernel ([`symmetric_area`], and
//! [`intersection_area`] on the annuli read back), the engine it reproduces ([`classify`]) and
//! a polygon approximation with the `geo` crate (regular N-gons inscribed in the circles,
//! annuli as polygons with a hole, intersected by `BooleanOps`), reads the areas and times that
//! other peers wrote (`PEER.tsv`: a first line `name<TAB>median<TAB>best<TAB>note`, seconds
//! per evaluation, then one area per case), and prints one table: time per evaluation,
//! throughput, ratio to the kernel, and each peer's area error against the kernel.
//!
//! Timing is a plain loop over the set under `std::time::Instant`, inputs and results through
//! `black_box`, repeated. The set is timed in chunks of [`CHUNK`] cases; "median" is the median
//! over the repetitions of a whole pass, "best" the sum over the chunks of each one's fastest
//! repetition, which is what a pass costs when no other process interrupts it (the machine is
//! shared). `profile` times the kernel alone, for a profiler to watch.

use std::error::Error;
use std::f64::consts::TAU;
use std::fmt::Write as _;
use std::hint::black_box;
use std::time::Instant;

use geo::{Area, BooleanOps, Coord, LineString, MultiPolygon, Polygon};
use handsynth_workspace::kernel::{intersection_area, symmetric_annuli, symmetric_area};
use handsynth_workspace::{Annulus, Point, SymmetricHand, Tolerance, classify};

type Result<T> = std::result::Result<T, Box<dyn Error>>;

/// The grid: `l1 × l2 × l3 × φ`, ten values each, `L = 1`.
fn grid() -> Vec<(SymmetricHand, f64)> {
    let steps = |lo: f64, hi: f64| (0..10).map(move |k| lo + (hi - lo) * f64::from(k) / 9.0);
    let mut cases = Vec::with_capacity(10_000);
    for l1 in steps(0.3, 1.2) {
        for l2 in steps(0.1, 1.0) {
            for l3 in steps(0.0, 0.9) {
                // φ over the whole turn, off the symmetric orientations by a little.
                for k in 0..10 {
                    let phi = 0.05 + TAU * f64::from(k) / 10.0;
                    let hand = SymmetricHand {
                        base_side: 1.0,
                        l1,
                        l2,
                        grasp_radius: l3,
                    };
                    cases.push((hand, phi));
                }
            }
        }
    }
    cases
}

/// One case as read back: the hand, φ, its annuli and tolerance.
struct Case {
    hand: SymmetricHand,
    phi: f64,
    annuli: [Annulus; 3],
    tol: Tolerance,
}

const HEADER: &str = "l,l1,l2,l3,phi,c1x,c1y,c2x,c2y,c3x,c3y,outer,inner";

fn generate(path: &str) -> Result<()> {
    let mut text = String::from(HEADER);
    text.push('\n');
    for (hand, phi) in grid() {
        let (annuli, _) = symmetric_annuli(&hand, phi);
        // `{}` prints the shortest decimal that reads back to the same f64.
        let mut row = format!(
            "{},{},{},{},{}",
            hand.base_side, hand.l1, hand.l2, hand.grasp_radius, phi
        );
        for a in &annuli {
            write!(row, ",{},{}", a.center.x, a.center.y)?;
        }
        writeln!(row, ",{},{}", annuli[0].outer, annuli[0].inner)?;
        text.push_str(&row);
    }
    std::fs::write(path, text)?;
    eprintln!("peers: wrote {} cases to {path}", grid().len());
    Ok(())
}

fn read_cases(path: &str) -> Result<Vec<Case>> {
    let text = std::fs::read_to_string(path)?;
    let mut lines = text.lines();
    if lines.next() != Some(HEADER) {
        return Err(format!("{path}: expected the header {HEADER}").into());
    }
    lines
        .map(|line| {
            let v: Vec<f64> = line
                .split(',')
                .map(str::parse)
                .collect::<std::result::Result<_, _>>()?;
            if v.len() != 13 {
                return Err(format!("{path}: expected 13 fields, got {line}").into());
            }
            let hand = SymmetricHand {
                base_side: v[0],
                l1: v[1],
                l2: v[2],
                grasp_radius: v[3],
            };
            let annulus = |k: usize| Annulus {
                center: Point::new(v[5 + 2 * k], v[6 + 2 * k]),
                outer: v[11],
                inner: v[12],
            };
            let (_, tol) = symmetric_annuli(&hand, v[4]);
            Ok(Case {
                hand,
                phi: v[4],
                annuli: [annulus(0), annulus(1), annulus(2)],
                tol,
            })
        })
        .collect()
}

/// Seconds per evaluation.
#[derive(Debug, Clone, Copy)]
struct Timing {
    /// The median over the repetitions of the time of a whole pass.
    median: f64,
    /// Each chunk of cases at its fastest over the repetitions, summed: the pass as it runs
    /// when nothing else interrupts it (the machine is shared).
    best: f64,
}

/// Cases timed together: short enough that some repetition of a chunk runs undisturbed.
const CHUNK: usize = 100;

/// Times `reps` passes of `f` over all cases; returns the timing and the areas.
fn time_pass(cases: &[Case], reps: usize, f: impl Fn(&Case) -> f64) -> (Timing, Vec<f64>) {
    let mut areas = vec![0.0; cases.len()];
    let mut best = vec![f64::INFINITY; cases.len().div_ceil(CHUNK)];
    let mut totals = Vec::with_capacity(reps);
    for _ in 0..reps {
        let mut total = 0.0;
        for ((chunk, out), best) in cases
            .chunks(CHUNK)
            .zip(areas.chunks_mut(CHUNK))
            .zip(best.iter_mut())
        {
            let start = Instant::now();
            for (case, area) in chunk.iter().zip(out) {
                *area = black_box(f(black_box(case)));
            }
            let t = start.elapsed().as_secs_f64();
            *best = best.min(t);
            total += t;
        }
        totals.push(total);
    }
    totals.sort_by(f64::total_cmp);
    let n = cases.len() as f64;
    let timing = Timing {
        median: totals[totals.len() / 2] / n,
        best: best.iter().sum::<f64>() / n,
    };
    (timing, areas)
}

/// The regular `n`-gon inscribed in the circle about `c` of radius `r`.
fn ring(c: Point, r: f64, n: usize) -> LineString<f64> {
    (0..=n)
        .map(|k| {
            let p = c + Point::unit(TAU * (k % n) as f64 / n as f64) * r;
            Coord { x: p.x, y: p.y }
        })
        .collect()
}

/// The intersection of the annuli, each an inscribed `n`-gon with an `n`-gon hole, by `geo`.
fn geo_area(annuli: &[Annulus], n: usize) -> f64 {
    let polygon = |a: &Annulus| {
        let holes = if a.inner > 0.0 {
            vec![ring(a.center, a.inner, n)]
        } else {
            Vec::new()
        };
        Polygon::new(ring(a.center, a.outer, n), holes)
    };
    let mut acc = MultiPolygon::new(vec![polygon(&annuli[0])]);
    for a in &annuli[1..] {
        acc = acc.intersection(&polygon(a));
    }
    acc.unsigned_area()
}

/// One row of the table.
struct Row {
    name: String,
    seconds: Timing,
    areas: Vec<f64>,
    note: String,
}

/// A peer's areas against the kernel's.
struct Errors {
    /// Largest relative error over the cases where the kernel finds a region.
    max: f64,
    /// The same over regions of area at least 1e-3 (`L = 1`): away from slivers, where a
    /// relative error means most.
    max_sizable: f64,
    /// Mean relative error over the regions.
    mean: f64,
    /// Σ|Δ| / Σ area over the regions.
    total: f64,
    /// Cases where one finds area and the other none.
    disagree: usize,
}

fn errors(peer: &[f64], ours: &[f64]) -> Errors {
    let (mut max, mut max_sizable, mut sum, mut n) = (0.0f64, 0.0f64, 0.0, 0);
    let (mut abs, mut total, mut disagree) = (0.0, 0.0, 0);
    for (&p, &o) in peer.iter().zip(ours) {
        if o > 0.0 {
            let e = (p - o).abs() / o;
            max = max.max(e);
            if o >= 1e-3 {
                max_sizable = max_sizable.max(e);
            }
            sum += e;
            n += 1;
            abs += (p - o).abs();
            total += o;
        }
        // A polygon's sliver of a region, or a region the polygons miss: area either side of
        // 1e-12 of the base side squared.
        if (o > 1e-12) != (p > 1e-12) {
            disagree += 1;
        }
    }
    Errors {
        max,
        max_sizable,
        mean: sum / n.max(1) as f64,
        total: abs / total.max(f64::MIN_POSITIVE),
        disagree,
    }
}

fn read_peer(path: &str, count: usize) -> Result<Row> {
    let text = std::fs::read_to_string(path)?;
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap_or_default().split('\t').collect();
    let [name, median, best, note] = head[..] else {
        return Err(format!("{path}: expected `name<TAB>median<TAB>best<TAB>note` first").into());
    };
    let areas: Vec<f64> = lines
        .map(str::parse)
        .collect::<std::result::Result<_, _>>()?;
    if areas.len() != count {
        return Err(format!("{path}: {} areas for {count} cases", areas.len()).into());
    }
    Ok(Row {
        name: name.to_owned(),
        seconds: Timing {
            median: median.parse()?,
            best: best.parse()?,
        },
        areas,
        note: note.to_owned(),
    })
}

fn human_time(s: f64) -> String {
    if s < 1e-6 {
        format!("{:.0} ns", s * 1e9)
    } else if s < 1e-3 {
        format!("{:.2} µs", s * 1e6)
    } else {
        format!("{:.2} ms", s * 1e3)
    }
}

fn run(cases_path: &str, peers: &[String]) -> Result<()> {
    let cases = read_cases(cases_path)?;
    let n = cases.len();
    // The kernels' passes are short (about 10 ms): 101 of them, so that a few seconds of
    // other activity on the machine cannot cover them all.
    let (ours, areas) = time_pass(&cases, 101, |c| symmetric_area(&c.hand, c.phi));
    let regions = areas.iter().filter(|&&a| a > 0.0).count();
    let mut rows = vec![Row {
        name: "handsynth kernel::symmetric_area".into(),
        seconds: ours,
        areas: areas.clone(),
        note: "exact; from (hand, φ)".into(),
    }];
    let (t, a) = time_pass(&cases, 101, |c| intersection_area(&c.annuli, &c.tol));
    rows.push(Row {
        name: "handsynth kernel::intersection_area".into(),
        seconds: t,
        areas: a,
        note: "exact; from the annuli".into(),
    });
    let (t, a) = time_pass(&cases, 5, |c| classify(&c.annuli, &c.tol).1.area);
    rows.push(Row {
        name: "handsynth classify (the engine)".into(),
        seconds: t,
        areas: a,
        note: "exact; boundary, witness, allocates".into(),
    });
    for (sides, reps) in [(64, 5), (1024, 3)] {
        let (t, a) = time_pass(&cases, reps, |c| geo_area(&c.annuli, sides));
        rows.push(Row {
            name: format!("geo BooleanOps, {sides}-gons"),
            seconds: t,
            areas: a,
            note: "inscribed n-gons, annulus = polygon with hole".into(),
        });
    }
    for path in peers {
        rows.push(read_peer(path, n)?);
    }

    println!(
        "{n} cases ({regions} with a region, {} empty or of zero area by the kernel)\n",
        n - regions
    );
    println!(
        "| peer | time / evaluation (median pass) | evaluations / s | time ÷ kernel's | undisturbed time / evaluation | ÷ kernel's | max rel. error | max rel. error, area ≥ 1e-3 | mean rel. error | Σ\\|Δ\\| ÷ Σ area | region/none disagreements | note |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|");
    for row in &rows {
        let e = errors(&row.areas, &areas);
        let t = row.seconds;
        println!(
            "| {} | {} | {:.3e} | {:.1} | {} | {:.1} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {} | {} |",
            row.name,
            human_time(t.median),
            1.0 / t.median,
            t.median / ours.median,
            human_time(t.best),
            t.best / ours.best,
            e.max,
            e.max_sizable,
            e.mean,
            e.total,
            e.disagree,
            row.note
        );
    }
    Ok(())
}

/// The kernel alone over the set, again and again for about `seconds`: something to point a
/// profiler at (`perf record -- …/peers profile CASES.csv 10`), and a quick timing.
fn profile(cases_path: &str, seconds: f64) -> Result<()> {
    let cases = read_cases(cases_path)?;
    // One pass takes about 10 ms.
    let reps = ((seconds * 100.0) as usize).max(1);
    let (t, _) = time_pass(&cases, reps, |c| symmetric_area(&c.hand, c.phi));
    eprintln!(
        "peers: {reps} passes, {} per evaluation (median pass), {} undisturbed",
        human_time(t.median),
        human_time(t.best)
    );
    // Each case alone, at its fastest of a few tries of 20 calls: how the cost spreads.
    let mut each: Vec<(f64, f64)> = cases
        .iter()
        .map(|c| {
            let fastest = (0..5)
                .map(|_| {
                    let start = Instant::now();
                    for _ in 0..20 {
                        black_box(symmetric_area(black_box(&c.hand), black_box(c.phi)));
                    }
                    start.elapsed().as_secs_f64() / 20.0
                })
                .fold(f64::INFINITY, f64::min);
            (fastest, symmetric_area(&c.hand, c.phi))
        })
        .collect();
    each.sort_by(|a, b| a.0.total_cmp(&b.0));
    let at = |q: f64| human_time(each[((each.len() - 1) as f64 * q) as usize].0);
    let regions: Vec<f64> = each.iter().filter(|e| e.1 > 0.0).map(|e| e.0).collect();
    eprintln!(
        "peers: one case at a time: median {}, 90% {}, 99% {}, slowest {}; mean over regions {}, over the rest {}",
        at(0.5),
        at(0.9),
        at(0.99),
        at(1.0),
        human_time(regions.iter().sum::<f64>() / regions.len().max(1) as f64),
        human_time(
            each.iter().filter(|e| e.1 == 0.0).map(|e| e.0).sum::<f64>()
                / (each.len() - regions.len()).max(1) as f64
        ),
    );
    Ok(())
}

fn main() -> Result<()> {
    // `cargo bench` appends `--bench`; nothing else is an option here.
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    match args.first().map(String::as_str) {
        Some("generate") if args.len() == 2 => generate(&args[1]),
        Some("run") if args.len() >= 2 => run(&args[1], &args[2..]),
        Some("profile") if args.len() == 3 => profile(&args[1], args[2].parse()?),
        _ => {
            // Run by a plain `cargo bench`: say how to use it and succeed.
            eprintln!(
                "peers: usage: peers generate CASES.csv | peers run CASES.csv [PEER.tsv ...] | \
                 peers profile CASES.csv SECONDS (bench/run does the first two)"
            );
            Ok(())
        }
    }
}
