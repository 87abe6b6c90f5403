//! `handsynth._native`: the native half of the Python package `handsynth` (ARCHITECTURE.md,
//! "The Python package"). The Python half (`python/handsynth/`) builds one function a command
//! from [`commands`] and wraps the answers in objects; this half does the work.
//!
//! # Map
//!
//! | Python | here | what |
//! |---|---|---|
//! | `handsynth.report(…)`, `handsynth.export(…)`, `handsynth.serve(…)` | [`report`], [`export`], [`serve`] | the command line's own three: the report's page, a simulator's model, the web page |
//! | `handsynth.<command>(**options)` | [`run`] | keyword arguments → the command layer's request (values checked there, in the command line's words) → the answer's JSON, picture and table |
//! | the functions' signatures and docs | [`commands`] | every command's options, kinds, help and defaults |
//! | `Hand.from_toml` | [`check_hand`] | a hand file's text checked as the commands check it |
//! | `handsynth.areas` | [`areas`] | the area kernel over an `(N, k, 4)` array, on all cores |
//! | `handsynth.symmetric_areas` | [`symmetric_areas`] | the report's hand over five arrays, on all cores |
//! | `handsynth.Error`, `InputError`, `InternalError` | [`Error`] … | the command layer's failures |
//!
//! Python values become the command layer's option text here ([`option_text`]): the kinds of
//! [`ValueKind`] take Python's types (an `int`, a `(lo, hi)` tuple for a range, a list for a
//! list), anything else is a `TypeError`. The text then goes through the same parser as the
//! web's query string ([`Request::from_query`]), so a bad value gets the command line's message.

use handsynth_commands::{CommandSpec, Format, HandFile, HandOptions, Request, ValueKind};
use handsynth_workspace::hand::in_range;
use handsynth_workspace::kernel::{MAX_FINGERS, intersection_area, symmetric_area};
use handsynth_workspace::{
    Annulus, PlanarHand, Point, SymmetricHand, Tolerance, degrees_to_radians,
};
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1, PyReadonlyArray3};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use rayon::prelude::*;

pyo3::create_exception!(
    handsynth,
    Error,
    PyValueError,
    "Every failure of a handsynth command (a ValueError)."
);
pyo3::create_exception!(
    handsynth,
    InputError,
    Error,
    "The input makes no sense (the command line's exit code 2): the message names the value and what was expected."
);
pyo3::create_exception!(
    handsynth,
    InternalError,
    Error,
    "A failure that is not the input's (the command line's exit code 1)."
);

/// The command layer's error as the Python exception of its kind, with its one-line message.
fn raised(e: handsynth_commands::Error) -> PyErr {
    // (As the command line shows it: long values cut, control characters escaped.)
    let message = handsynth_commands::readable(e.message());
    if e.is_bad_input() {
        InputError::new_err(message)
    } else {
        InternalError::new_err(message)
    }
}

/// A message as the command line shows it (`handsynth_commands::readable`): long values cut,
/// control characters escaped, one line.
#[pyfunction]
fn readable(message: &str) -> String {
    handsynth_commands::readable(message)
}

/// Runs `command` with `options` (keyword arguments, `None` for an option not given) and a
/// hand file `(name, text)`; returns the answer's JSON, its picture (SVG) if it has one, and its
/// data table (CSV) if it has one. The GIL is released while the command runs.
#[pyfunction]
#[pyo3(signature = (command, options, hand=None))]
fn run(
    py: Python<'_>,
    command: &str,
    options: &Bound<'_, PyDict>,
    hand: Option<(String, String)>,
) -> PyResult<(String, Option<String>, Option<String>)> {
    let spec = handsynth_commands::command(command).map_err(raised)?;
    let pairs = pairs(spec, options)?;
    let hand = hand.map(|(name, text)| HandFile { name, text });
    let request = Request::from_query(command, &pairs, hand).map_err(raised)?;
    let (json, svg, csv) = py
        .detach(|| {
            let answer = handsynth_commands::run(&request)?;
            Ok((
                answer.render(Format::Json)?,
                answer.svg(),
                answer.table_csv(),
            ))
        })
        .map_err(raised)?;
    Ok((json, svg, csv))
}

/// The keyword arguments `options` as the command's `(option, text)` pairs, in the order given
/// (`None` is an option not given).
fn pairs(spec: &CommandSpec, options: &Bound<'_, PyDict>) -> PyResult<Vec<(String, String)>> {
    let mut pairs = Vec::new();
    for (key, value) in options.iter() {
        let key: String = key.extract()?;
        let name = key.replace('_', "-");
        let Some(option) = spec.option(&name) else {
            return Err(PyTypeError::new_err(format!(
                "{}() got an unexpected keyword argument '{key}'",
                python_name(spec.name)
            )));
        };
        if value.is_none() {
            continue;
        }
        pairs.push((name, option_text(spec.name, &key, option.kind, &value)?));
    }
    Ok(pairs)
}

/// The report for the hand `options` (and `hand`, a file's `(name, text)`) describe, the
/// report's default hand's dimensions where none are given: the page's text (HTML, or Markdown
/// when `markdown`), the SVG files a Markdown page links to `(name, svg)`, and the sections'
/// titles. The GIL is released while it is written.
#[pyfunction]
#[pyo3(signature = (options, hand=None, markdown=false))]
#[allow(clippy::type_complexity)]
fn report(
    py: Python<'_>,
    options: &Bound<'_, PyDict>,
    hand: Option<(String, String)>,
    markdown: bool,
) -> PyResult<(String, Vec<(String, String)>, Vec<String>)> {
    use handsynth_report as report;
    let pairs = pairs(&handsynth_commands::HAND_ONLY, options)?;
    let hand = hand.map(|(name, text)| HandFile { name, text });
    let options = HandOptions::from_pairs(&pairs, hand).map_err(raised)?;
    py.detach(|| {
        let chosen =
            handsynth_commands::choose(&options.or_dimensions(&report::content::DEFAULT_HAND))?;
        let doc = report::content::document(&chosen)?;
        let titles = doc.sections.iter().map(|s| s.title.clone()).collect();
        Ok(if markdown {
            let (text, files) = report::markdown::render(&doc);
            (text, files, titles)
        } else {
            (report::html::render(&doc), Vec::new(), titles)
        })
    })
    .map_err(raised)
}

/// The structure `options` describe (`mobility`'s options: `joints` with `contact` or
/// `contact_dof`, or `model`; `seed`, `planar`) as a model: MJCF when `mjcf`, else URDF; with
/// its closed degrees of freedom, Grübler's mobility (less the rigid couplings) and the generic
/// total on its geometry. The command line's `export`.
#[pyfunction]
fn export(options: &Bound<'_, PyDict>, mjcf: bool) -> PyResult<(String, usize, i64, Option<u32>)> {
    let pairs = pairs(&handsynth_commands::MOBILITY, options)?;
    let Request::Mobility(request) =
        Request::from_query("mobility", &pairs, None).map_err(raised)?
    else {
        return Err(InternalError::new_err("export: not a mobility request"));
    };
    let e = handsynth_commands::export::export(&request).map_err(raised)?;
    let text = if mjcf { e.model.mjcf() } else { e.model.urdf() };
    Ok((text, e.model.dofs(), e.mobility, e.total))
}

/// A planar hand (the hand options `options`, or a hand file `(name, text)`) holding its
/// object at the witness pose of `phi` degrees, as a model: MJCF when `mjcf`, else URDF. The
/// command line's `export` with a hand.
#[pyfunction]
#[pyo3(signature = (options, hand, phi, mjcf))]
fn export_hand(
    options: &Bound<'_, PyDict>,
    hand: Option<(String, String)>,
    phi: Option<Bound<'_, PyAny>>,
    mjcf: bool,
) -> PyResult<String> {
    let pairs = pairs(&handsynth_commands::HAND_ONLY, options)?;
    // φ as the command line reads `--phi`: its text, by the same parser.
    let phi = match phi {
        None => 0.0,
        Some(value) => {
            let text = option_text("export", "phi", ValueKind::Angle, &value)?;
            handsynth_commands::values::parse_angle(&text).map_err(|why| {
                InputError::new_err(handsynth_commands::readable(&format!(
                    "invalid value '{text}' for '--phi': {why}"
                )))
            })?
        }
    };
    let hand = hand.map(|(name, text)| HandFile { name, text });
    let options = HandOptions::from_pairs(&pairs, hand).map_err(raised)?;
    let e = handsynth_commands::export::export_hand(&options, phi).map_err(raised)?;
    Ok(if mjcf { e.model.mjcf() } else { e.model.urdf() })
}

/// A structure on given geometry (the TOML text of `handsynth export --geometry`, named `name`
/// in messages) as a model: MJCF when `mjcf`, else URDF.
#[pyfunction]
fn export_geometry(name: &str, text: &str, mjcf: bool) -> PyResult<String> {
    let e = handsynth_commands::export::export_geometry(name, text).map_err(raised)?;
    Ok(if mjcf { e.model.mjcf() } else { e.model.urdf() })
}

/// Serves the web page on `addr` (`IP:PORT`; port 0 picks a free one) until interrupted
/// (Ctrl-C: `KeyboardInterrupt`), printing where it listens; the command line's `serve`. The
/// GIL is released while it serves.
#[pyfunction]
fn serve(py: Python<'_>, addr: &str) -> PyResult<()> {
    let refused = |why: String| {
        InputError::new_err(handsynth_commands::readable(&format!(
            "invalid value '{addr}' for '--addr': {why}"
        )))
    };
    let socket: std::net::SocketAddr = addr
        .parse()
        .map_err(|e: std::net::AddrParseError| refused(e.to_string()))?;
    let listener = std::net::TcpListener::bind(socket)
        .map_err(|e| refused(format!("cannot listen there: {e}")))?;
    let local = listener
        .local_addr()
        .map_err(|e| InternalError::new_err(e.to_string()))?;
    let print = py.import("builtins")?.getattr("print")?;
    print.call1((format!(
        "handsynth: serving on http://{local}/ (Ctrl-C to stop)"
    ),))?;
    py.import("sys")?.getattr("stdout")?.call_method0("flush")?;
    let (stop, stopped) = std::sync::mpsc::channel();
    let server = std::thread::spawn(move || {
        handsynth_web::serve_blocking(listener, handsynth_web::Limits::default(), stopped)
    });
    loop {
        // Python's signal handlers run only on its own thread: look every 100 ms.
        let finished = py.detach(|| {
            std::thread::sleep(std::time::Duration::from_millis(100));
            server.is_finished()
        });
        if finished {
            break;
        }
        if let Err(interrupted) = py.check_signals() {
            let _ = stop.send(());
            let _ = py.detach(|| server.join());
            return Err(interrupted);
        }
    }
    match server.join() {
        Ok(Ok(())) => Ok(()),
        Ok(Err(e)) => Err(InternalError::new_err(format!("serving: {e}"))),
        Err(_) => Err(InternalError::new_err("the server stopped unexpectedly")),
    }
}

/// `paper-check` → `paper_check`.
fn python_name(command: &str) -> String {
    command.replace('-', "_")
}

/// Every command, as `(name, about, takes_hand, draws, options)`, each option
/// `(name, kind, help, default)` with Python's names (underscores) and a description of the
/// Python types its kind takes.
#[pyfunction]
#[allow(clippy::type_complexity)]
fn commands() -> Vec<(
    String,
    String,
    bool,
    bool,
    Vec<(String, String, String, Option<String>)>,
)> {
    handsynth_commands::COMMANDS
        .iter()
        .map(|c| {
            (
                python_name(c.name),
                c.about.to_owned(),
                c.takes_hand,
                c.draws,
                c.options()
                    .map(|o| {
                        (
                            o.name.replace('-', "_"),
                            takes(o.kind).to_owned(),
                            match o.kind {
                                // (The words a choice takes, which the help does not always list.)
                                ValueKind::Choice(words) => {
                                    format!("{} One of: {}.", o.help, words.join(", "))
                                }
                                _ => o.help.to_owned(),
                            },
                            o.default.map(str::to_owned),
                        )
                    })
                    .collect(),
            )
        })
        .collect()
}

/// What Python values an option of `kind` takes, in words (and in the stubs' types).
fn takes(kind: ValueKind) -> &'static str {
    match kind {
        ValueKind::Flag => "bool",
        ValueKind::Count | ValueKind::Seed => "int",
        ValueKind::Range => "int | tuple[int, int]",
        ValueKind::List => "int | Sequence[int]",
        ValueKind::Length | ValueKind::Angle => "float",
        ValueKind::Lengths | ValueKind::Angles => "float | Sequence[float]",
        ValueKind::LengthRange | ValueKind::AngleRange => "tuple[float, float]",
        ValueKind::Dimension => "float | tuple[float, float]",
        ValueKind::Dimensions => "Sequence[float | tuple[float, float]]",
        ValueKind::AngleRanges => "tuple[float, float] | Sequence[tuple[float, float]]",
        ValueKind::Name | ValueKind::Choice(_) => "str",
    }
}

/// The option text for a Python value of an option of `kind`, as the command line would be
/// given it: `3`, `1,1,6`, `0.5..2`. A value of another type is a `TypeError`.
fn option_text(
    command: &str,
    key: &str,
    kind: ValueKind,
    value: &Bound<'_, PyAny>,
) -> PyResult<String> {
    let wrong = || {
        let type_name = value
            .get_type()
            .name()
            .map_or_else(|_| "?".to_owned(), |n| n.to_string());
        PyTypeError::new_err(format!(
            "{}(): {key} takes {}, not {type_name}",
            python_name(command),
            takes(kind)
        ))
    };
    let text = match kind {
        ValueKind::Flag => value.cast::<PyBool>().map(|b| b.is_true().to_string()).ok(),
        ValueKind::Count | ValueKind::Seed => integer(value),
        ValueKind::Range => integer(value).or_else(|| range(value, integer)),
        ValueKind::List => integer(value).or_else(|| list(value, integer)),
        ValueKind::Length | ValueKind::Angle => number(value),
        ValueKind::Lengths | ValueKind::Angles => number(value).or_else(|| list(value, number)),
        ValueKind::LengthRange | ValueKind::AngleRange => range(value, number),
        ValueKind::Dimension => number(value).or_else(|| range(value, number)),
        ValueKind::Dimensions => {
            number(value).or_else(|| list(value, |v| number(v).or_else(|| range(v, number))))
        }
        ValueKind::AngleRanges => {
            range(value, number).or_else(|| list(value, |v| range(v, number)))
        }
        ValueKind::Name | ValueKind::Choice(_) => value
            .is_instance_of::<PyString>()
            .then(|| value.extract::<String>().ok())
            .flatten(),
    };
    text.ok_or_else(wrong)
}

/// An `int` (not a `bool`) as its decimal text, of any size (the parser says what is too
/// large, in the command line's words).
fn integer(value: &Bound<'_, PyAny>) -> Option<String> {
    if value.is_instance_of::<PyBool>() || !value.is_instance_of::<PyInt>() {
        return None;
    }
    value.str().ok().map(|s| s.to_string())
}

/// An `int` or a `float` (not a `bool`) as text: a float as Python's `repr` (`0.1`, `1e+300`,
/// `nan`), the shortest text that parses back to it.
fn number(value: &Bound<'_, PyAny>) -> Option<String> {
    if value.is_instance_of::<PyFloat>() {
        return value.repr().ok().map(|s| s.to_string());
    }
    integer(value)
}

/// The items of a list or a tuple.
fn items<'py>(value: &Bound<'py, PyAny>) -> Option<Vec<Bound<'py, PyAny>>> {
    if let Ok(l) = value.cast::<PyList>() {
        Some(l.iter().collect())
    } else if let Ok(t) = value.cast::<PyTuple>() {
        Some(t.iter().collect())
    } else {
        None
    }
}

/// A `(lo, hi)` pair as `lo..hi`.
fn range(
    value: &Bound<'_, PyAny>,
    end: impl Fn(&Bound<'_, PyAny>) -> Option<String>,
) -> Option<String> {
    match items(value)?.as_slice() {
        [lo, hi] => Some(format!("{}..{}", end(lo)?, end(hi)?)),
        _ => None,
    }
}

/// A list or tuple as comma-separated items.
fn list(
    value: &Bound<'_, PyAny>,
    item: impl Fn(&Bound<'_, PyAny>) -> Option<String>,
) -> Option<String> {
    let texts: Option<Vec<String>> = items(value)?.iter().map(item).collect();
    texts.map(|t| t.join(","))
}

/// Checks a hand file's text as the commands do; the message names the file.
#[pyfunction]
fn check_hand(name: &str, text: &str) -> PyResult<()> {
    PlanarHand::from_toml(text).map(|_| ()).map_err(|e| {
        InputError::new_err(handsynth_commands::readable(&format!(
            "hand file '{name}': {e}"
        )))
    })
}

/// The area of the intersection of each design's annuli: `annuli` of shape `(N, k, 4)`, per
/// design and finger the centre's `x`, `y`, the inner and the outer radius. Each design is
/// decided with the tolerance of its size (the largest `|centre| + outer`), as a hand's is.
/// On all cores, the GIL released.
#[pyfunction]
fn areas<'py>(
    py: Python<'py>,
    annuli: PyReadonlyArray3<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let view = annuli.as_array();
    let (n, k, four) = view.dim();
    if four != 4 {
        return Err(InputError::new_err(format!(
            "invalid value for 'annuli': shape ({n}, {k}, {four}), expected (N, k, 4): centre x, centre y, inner radius, outer radius"
        )));
    }
    if k == 0 {
        return Err(InputError::new_err(format!(
            "invalid value for 'annuli': shape ({n}, 0, 4): expected at least one annulus a design"
        )));
    }
    // A copy, taken with the GIL held: the caller's buffer could change under a call that
    // runs without it.
    let owned: Vec<f64> = view.iter().copied().collect();
    let flat: &[f64] = &owned;
    // (Beyond the hands' range the squares the geometry takes overflow: an area of 1e400 would
    // come out 0, silently.)
    let sound = |r: &[f64]| r.iter().all(|&v| in_range(v)) && r[2] >= 0.0 && r[3] >= r[2];
    let bad = flat.par_chunks_exact(4).position_first(|r| !sound(r));
    if let Some(i) = bad {
        let r = &flat[4 * i..4 * i + 4];
        let at = format!("annuli[{}, {}]", i / k, i % k);
        let why = if !r.iter().all(|v| v.is_finite()) {
            format!("({}, {}, {}, {}) is not finite", r[0], r[1], r[2], r[3])
        } else if !r.iter().all(|&v| in_range(v)) {
            format!(
                "({:?}, {:?}, {:?}, {:?}): expected 0 or magnitudes from 1e-100 to 1e100, as a hand's lengths",
                r[0], r[1], r[2], r[3]
            )
        } else {
            format!("radii {}, {}: expected 0 ≤ inner ≤ outer", r[2], r[3])
        };
        return Err(InputError::new_err(format!(
            "invalid value for '{at}': {why}"
        )));
    }
    let out: Vec<f64> = py.detach(|| {
        // Up to the kernel's stack size on the stack; more fingers in a vector a design.
        let area = |rows: &[f64], design: &mut [Annulus]| {
            let mut scale: f64 = 0.0;
            for (a, r) in design.iter_mut().zip(rows.chunks_exact(4)) {
                let center = Point::new(r[0], r[1]);
                scale = scale.max(center.norm() + r[3]);
                *a = Annulus {
                    center,
                    inner: r[2],
                    outer: r[3],
                };
            }
            intersection_area(design, &Tolerance::for_scale(scale))
        };
        let empty = Annulus {
            center: Point::new(0.0, 0.0),
            inner: 0.0,
            outer: 0.0,
        };
        flat.par_chunks_exact(4 * k)
            .map(|rows| {
                if k <= MAX_FINGERS {
                    let mut design = [empty; MAX_FINGERS];
                    area(rows, &mut design[..k])
                } else {
                    area(rows, &mut vec![empty; k])
                }
            })
            .collect()
    });
    Ok(out.into_pyarray(py))
}

/// The area of the report's symmetric hand's workspace at `phi_deg` for each design: five
/// arrays of one length (the Python side broadcasts them). Every design is checked as the
/// commands check the hand. On all cores, the GIL released.
#[pyfunction]
fn symmetric_areas<'py>(
    py: Python<'py>,
    base_side: PyReadonlyArray1<'py, f64>,
    l1: PyReadonlyArray1<'py, f64>,
    l2: PyReadonlyArray1<'py, f64>,
    l3: PyReadonlyArray1<'py, f64>,
    phi_deg: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let columns = [&base_side, &l1, &l2, &l3, &phi_deg].map(|a| a.as_array().to_vec());
    let n = columns[0].len();
    if columns.iter().any(|c| c.len() != n) {
        return Err(InputError::new_err(
            "symmetric_areas: the five arrays must have one length".to_owned(),
        ));
    }
    let [side, a, b, r, phi] = &columns;
    let hand = |i: usize| SymmetricHand {
        base_side: side[i],
        l1: a[i],
        l2: b[i],
        grasp_radius: r[i],
    };
    for (i, angle) in phi.iter().enumerate() {
        if !angle.is_finite() {
            return Err(InputError::new_err(format!(
                "invalid value '{angle}' for 'phi_deg[{i}]': expected a finite angle in degrees"
            )));
        }
        if let Err(e) = hand(i).validate() {
            return Err(InputError::new_err(format!("design {i}: {e}")));
        }
    }
    let out: Vec<f64> = py.detach(|| {
        (0..n)
            .into_par_iter()
            .map(|i| symmetric_area(&hand(i), degrees_to_radians(phi[i])))
            .collect()
    });
    Ok(out.into_pyarray(py))
}

/// The module `handsynth._native`.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(report, m)?)?;
    m.add_function(wrap_pyfunction!(export, m)?)?;
    m.add_function(wrap_pyfunction!(export_hand, m)?)?;
    m.add_function(wrap_pyfunction!(export_geometry, m)?)?;
    m.add_function(wrap_pyfunction!(serve, m)?)?;
    m.add_function(wrap_pyfunction!(commands, m)?)?;
    m.add_function(wrap_pyfunction!(check_hand, m)?)?;
    m.add_function(wrap_pyfunction!(readable, m)?)?;
    m.add_function(wrap_pyfunction!(areas, m)?)?;
    m.add_function(wrap_pyfunction!(symmetric_areas, m)?)?;
    let py = m.py();
    m.add("Error", py.get_type::<Error>())?;
    m.add("InputError", py.get_type::<InputError>())?;
    m.add("InternalError", py.get_type::<InternalError>())?;
    Ok(())
}
