//! Every command's request validation (`crates/commands`): a request built from arbitrary
//! option values (`Request::from_query`, the path of the web and of Python), then the checks
//! each command makes when it runs (`run`), then its renderings. Never a panic; every error is
//! bad input (an internal error from input is a bug) in one line of bounded length.
//!
//! Requests that pass validation but ask for much work are not run (the fuzz-local bounds in
//! `affordable`, well inside the library's own): the target is validation, not speed.

#![no_main]

use arbitrary::Arbitrary;
use handsynth_commands::{COMMANDS, Format, HandFile, OptionSpec, Request, ValueKind, run};
use handsynth_fuzz::{Num, check_error_line};
use handsynth_synthesis::ContactType;
use handsynth_workspace::PlanarHand;
use libfuzzer_sys::fuzz_target;

#[derive(Debug, Arbitrary)]
struct Input {
    command: u8,
    options: Vec<(Name, Value)>,
    hand: Option<Hand>,
}

#[derive(Debug, Arbitrary)]
enum Name {
    /// The command's option of this index.
    Option(u8),
    /// Any name.
    Any(String),
}

/// A value, shaped for the kinds of option there are.
#[derive(Debug, Arbitrary)]
enum Value {
    Text(String),
    /// A number, written with `{}` or `{:e}` (and a leading `+` or spaces).
    Number(Num, u8),
    Int(i64),
    /// `a..b` (or `a..=b`) of numbers.
    Range(Num, Num, bool),
    /// `a..b` of integers.
    IntRange(u16, u16),
    /// Comma-separated numbers.
    List(Vec<Num>),
    /// Comma-separated small integers.
    IntList(Vec<u8>),
    /// A word some option takes: a contact name, a choice, a flag word.
    Word(u8),
    /// The option's own default or example.
    Example,
}

#[derive(Debug, Arbitrary)]
enum Hand {
    Text(String),
    Fingers(Vec<Finger>),
}

#[derive(Debug, Arbitrary)]
struct Finger {
    base: (Num, Num),
    links: Vec<Num>,
    contact: (Num, Num),
}

const FLAG_WORDS: [&str; 9] = ["true", "false", "1", "0", "on", "off", "", "yes", "TRUE"];

fn number(n: Num, style: u8) -> String {
    let v = n.value();
    let text = if style & 1 == 0 {
        format!("{v}")
    } else {
        format!("{v:e}")
    };
    match style >> 1 & 3 {
        0 => text,
        1 => format!("+{text}"),
        2 => format!(" {text} "),
        _ => text.to_uppercase(),
    }
}

fn words(option: Option<&OptionSpec>) -> Vec<&'static str> {
    let mut all: Vec<&'static str> = ContactType::ALL.iter().map(|c| c.name()).collect();
    all.extend(FLAG_WORDS);
    if let Some(OptionSpec {
        kind: ValueKind::Choice(choices),
        ..
    }) = option
    {
        all.extend(choices.iter());
    }
    all.extend([
        "inf",
        "-inf",
        "NaN",
        "-0",
        "1e400",
        "sum",
        "reach-difference",
    ]);
    all
}

fn text(value: &Value, option: Option<&OptionSpec>) -> String {
    match value {
        Value::Text(s) => s.clone(),
        Value::Number(n, style) => number(*n, *style),
        Value::Int(i) => i.to_string(),
        Value::Range(a, b, inclusive) => {
            let sep = if *inclusive { "..=" } else { ".." };
            format!("{}{sep}{}", number(*a, 0), number(*b, 0))
        }
        Value::IntRange(a, b) => format!("{a}..{b}"),
        Value::List(v) => v
            .iter()
            .map(|n| number(*n, 0))
            .collect::<Vec<_>>()
            .join(","),
        Value::IntList(v) => v.iter().map(u8::to_string).collect::<Vec<_>>().join(","),
        Value::Word(k) => {
            let w = words(option);
            w[usize::from(*k) % w.len()].to_owned()
        }
        Value::Example => option
            .and_then(|o| o.example.or(o.default))
            .unwrap_or("1")
            .to_owned(),
    }
}

fn hand_text(hand: &Hand) -> String {
    match hand {
        Hand::Text(s) => s.clone(),
        Hand::Fingers(fingers) => {
            let mut out = String::new();
            for f in fingers {
                let links: Vec<String> = f.links.iter().map(|n| toml_number(n.value())).collect();
                out.push_str(&format!(
                    "[[finger]]\nbase = [{}, {}]\nlinks = [{}]\ncontact = [{}, {}]\n",
                    toml_number(f.base.0.value()),
                    toml_number(f.base.1.value()),
                    links.join(", "),
                    toml_number(f.contact.0.value()),
                    toml_number(f.contact.1.value()),
                ));
            }
            out
        }
    }
}

/// `v` as a TOML float.
fn toml_number(v: f64) -> String {
    if v.is_nan() {
        "nan".to_owned()
    } else if v.is_infinite() {
        if v > 0.0 { "inf" } else { "-inf" }.to_owned()
    } else {
        format!("{v:e}")
    }
}

/// Whether running the request costs little: the library validates first, so a value beyond
/// the library's own bounds is cheap (it is refused); a valid one is run only if it is small.
fn affordable(request: &Request) -> bool {
    let small_hand = |h: &handsynth_commands::HandOptions, most: usize| {
        h.file.as_ref().is_none_or(|f| {
            PlanarHand::from_toml(&f.text).map_or(true, |hand| hand.fingers.len() <= most)
        })
    };
    let small_limits = |l: &handsynth_commands::LimitOptions, fingers: u32, mobility: u32| {
        (l.fingers.max() <= fingers || l.fingers.max() > 1000)
            && (l.mobility.max() <= mobility || l.mobility.max() > 10_000)
    };
    match request {
        Request::Contacts | Request::Hands => true,
        // No input: the same work every time, and seconds of it.
        Request::PaperCheck => false,
        Request::Mobility(r) => {
            let n = r.joints.len();
            let few = n <= 8 || n > 1000;
            if r.generic {
                few && n <= 4
                    && r.joints.iter().all(|&j| j <= 6 || j > 10_000)
                    && r.trials.is_none_or(|t| t <= 2 || t > 1000)
            } else {
                few
            }
        }
        Request::Synthesize(r) => {
            if r.verify {
                small_limits(&r.limits, 3, 3) && r.trials.is_none_or(|t| t <= 1 || t > 1000)
            } else if r.mixed {
                small_limits(&r.limits, 4, 7)
            } else {
                small_limits(&r.limits, 6, 8)
            }
        }
        Request::Workspace(r) => small_hand(&r.hand, 8),
        Request::Orientation(r) => {
            small_hand(&r.hand, 5) && r.profile.is_none_or(|p| p <= 100 || p > 100_000)
        }
        Request::Criteria(_) | Request::Chart(_) => true,
        Request::Atlas(r) => {
            let most = match r.metric {
                handsynth_workspace::atlas::AtlasMetric::Area => 4,
                _ => 2,
            };
            r.grid <= most || r.grid > 4000
        }
        // Thousands of evaluations, even for the cheapest metric: run only what it refuses.
        Request::Optimize(r) => r.validate().is_err(),
    }
}

fn check(context: &str, result: Result<(), handsynth_commands::Error>) {
    if let Err(e) = result {
        check_error_line(context, e.message());
        assert!(
            e.is_bad_input(),
            "{context}: an internal error from input: {}",
            e.message()
        );
    }
}

fuzz_target!(|input: Input| {
    let Some(spec) = COMMANDS.get(usize::from(input.command) % COMMANDS.len()) else {
        return;
    };
    let options: Vec<&OptionSpec> = spec.options().collect();
    let pairs: Vec<(String, String)> = input
        .options
        .iter()
        .map(|(name, value)| {
            let option = match name {
                Name::Option(k) if !options.is_empty() => {
                    Some(options[usize::from(*k) % options.len()])
                }
                _ => None,
            };
            let name = match (name, option) {
                (_, Some(o)) => o.name.to_owned(),
                (Name::Any(s), None) => s.clone(),
                (Name::Option(_), None) => "x".to_owned(),
            };
            (name, text(value, option))
        })
        .collect();
    let hand = input.hand.as_ref().map(|h| HandFile {
        name: "fuzz.toml".to_owned(),
        text: hand_text(h),
    });
    let context = format!("{} {pairs:?}", spec.name);
    let request = match Request::from_query(spec.name, &pairs, hand) {
        Ok(r) => r,
        Err(e) => return check(&context, Err(e)),
    };
    if !affordable(&request) {
        return;
    }
    let answer = match run(&request) {
        Ok(a) => a,
        Err(e) => return check(&context, Err(e)),
    };
    for format in [
        Format::Text,
        Format::Json,
        Format::Csv,
        Format::Md,
        Format::Tex,
    ] {
        check(
            &format!("{context} as {format:?}"),
            answer.render(format).map(|_| ()),
        );
    }
    if spec.draws {
        assert!(
            answer
                .svg()
                .is_some_and(|s| s.starts_with("<svg") || s.starts_with("<?xml"))
        );
    }
    if spec.tabulates {
        assert!(answer.table_csv().is_some());
    }
});
