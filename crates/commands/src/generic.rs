//! The screw-theory check on generic geometry, shared by `mobility --generic`,
//! `synthesize --verify` and `paper-check`: running it, and its words and columns.

use handsynth_screw::{
    Error as ScrewError, GenericReport, ModelFinger, Nearest, Options, RateConstraint, Tolerance,
    generic_check_constrained, model_fingers,
};
use handsynth_synthesis::{Finger, Space};
use rayon::prelude::*;

use crate::error::{Error, Result, bad_value};
use crate::table::{Table, signed, tuple, wrap_after};

/// The most structures `synthesize --verify` checks.
pub(crate) const MAX_VERIFIED: usize = 20_000;
/// The most structure × trial checks one `synthesize --verify` makes: a few seconds' work.
pub(crate) const MAX_VERIFIED_TRIALS: u64 = 100_000;

pub(crate) fn options(seed: u64, trials: u32) -> Options {
    Options {
        seed,
        trials,
        tolerance: Tolerance::default(),
    }
}

/// The check's options from `--seed` and `--trials` (defaults 1 and 3) when `switch` (the flag
/// that asks for the check) is on; `None` when it is off, and an error naming the option when
/// one of them is given without it.
pub(crate) fn options_if(
    on: bool,
    switch: &str,
    seed: Option<u64>,
    trials: Option<u32>,
) -> Result<Option<Options>> {
    if on {
        return Ok(Some(options(seed.unwrap_or(1), trials.unwrap_or(3))));
    }
    let given = [
        ("--trials", trials.map(u64::from), "counts"),
        ("--seed", seed, "seeds"),
    ];
    match given
        .into_iter()
        .find_map(|(flag, v, does)| v.map(|v| (flag, v, does)))
    {
        Some((flag, v, does)) => Err(bad_value(
            flag,
            v,
            format!("it {does} the random instances of the screw-theory check; add {switch}"),
        )),
        None => Ok(None),
    }
}

/// Runs the check; a system too large for it is the user's `--joints`.
pub(crate) fn check(
    space: Space,
    fingers: &[ModelFinger],
    constraints: &[RateConstraint],
    options: &Options,
) -> Result<GenericReport> {
    generic_check_constrained(space, fingers, constraints, options).map_err(|e| match e {
        ScrewError::TooLarge { .. } => {
            let joints: Vec<u32> = fingers.iter().map(|f| f.joints).collect();
            bad_value(
                "--joints",
                tuple(&joints),
                format!("the generic check: {e}"),
            )
        }
        other => Error::internal("the generic check", other),
    })
}

/// Checks every structure (bare contact freedoms), in parallel, in order; stops when `cancel`
/// is set.
pub(crate) fn check_all(
    space: Space,
    structures: &[&[Finger]],
    options: &Options,
    cancel: &crate::Cancel,
) -> Result<Vec<GenericReport>> {
    structures
        .par_iter()
        .map(|fingers| {
            cancel.check()?;
            let model = model_fingers(space, fingers)?;
            check(space, &model, &[], options)
        })
        .collect()
}

/// `1.2e-3`, or `—` for none.
pub(crate) fn sigma(value: Option<f64>) -> String {
    value.map_or_else(|| "—".to_owned(), |v| format!("{v:.1e}"))
}

pub(crate) fn yes_no(b: bool) -> String {
    if b { "yes" } else { "NO" }.to_owned()
}

/// `text` after `prefix`, wrapped at word boundaries to the text width, ending in a newline.
pub(crate) fn wrap_words(prefix: &str, text: &str) -> String {
    let words: Vec<String> = text.split(' ').map(str::to_owned).collect();
    wrap_after(prefix, &words, " ")
}

/// The rank threshold in words, wrapped.
pub(crate) fn threshold_text(t: &Tolerance) -> String {
    wrap_words(
        "",
        &format!(
            "Rank threshold: σ < {:.0e} · σ_max; a draw with a singular value within ×{:.0e} of \
             it is redrawn.",
            t.relative, t.grey_zone
        ),
    )
}

/// `smallest kept 1.2e-3, largest dropped 4.4e-16`.
pub(crate) fn nearest_text(n: &Nearest) -> String {
    format!(
        "smallest kept {}, largest dropped {}",
        sigma(n.smallest_kept),
        sigma(n.largest_dropped)
    )
}

/// `Grübler F = 5; generic total 5, object 2, internal 3: DISAGREE` and the reasons.
pub(crate) fn verdict_text(r: &GenericReport) -> String {
    let mut out = format!(
        "Grübler F = {}; generic total {}, object {}, internal {}: ",
        signed(r.grubler),
        r.total,
        r.object,
        r.internal
    );
    if r.agrees {
        out.push_str("they agree.\n");
    } else {
        out.push_str("they DISAGREE:\n");
        for reason in &r.reasons {
            out.push_str(&wrap_words("  - ", reason));
        }
    }
    out
}

/// One row a trial.
pub(crate) fn trials_table(r: &GenericReport) -> Table {
    let mut t = Table::new(&[
        "trial",
        "total",
        "object",
        "internal",
        "σ kept (min)",
        "σ dropped (max)",
        "redraws",
    ]);
    for (i, trial) in r.trials.iter().enumerate() {
        t.push(vec![
            (i + 1).to_string(),
            trial.total.to_string(),
            trial.object.to_string(),
            trial.internal.to_string(),
            sigma(trial.matrix.smallest_kept),
            sigma(trial.matrix.largest_dropped),
            trial.redraws.to_string(),
        ]);
    }
    t
}

/// Over many reports: the worst singular values and the redraws.
pub(crate) fn summary(reports: &[GenericReport]) -> (usize, u32, Nearest, Nearest) {
    let agree = reports.iter().filter(|r| r.agrees).count();
    let redraws = reports.iter().map(|r| r.redraws).sum();
    let matrix = reports
        .iter()
        .fold(Nearest::default(), |n, r| n.worst(r.matrix));
    let projection = reports
        .iter()
        .fold(Nearest::default(), |n, r| n.worst(r.projection));
    (agree, redraws, matrix, projection)
}
