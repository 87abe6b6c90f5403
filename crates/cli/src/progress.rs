//! Progress on a terminal: a bar for the atlas, a spinner for a command that works for
//! seconds. Both draw on stderr only when it is a terminal, and only once the work has taken
//! a second, so that quick runs and pipes see nothing.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use handsynth_commands::table::grouped;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressState, ProgressStyle};

/// How long work goes before its progress is shown.
const SHOW_AFTER: Duration = Duration::from_secs(1);

/// A progress bar over `total` steps.
pub(crate) struct Progress {
    bar: ProgressBar,
    start: Instant,
    shown: AtomicBool,
}

impl Progress {
    /// A bar of `total` designs.
    pub(crate) fn designs(total: u64) -> Progress {
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template(
            "atlas {bar:40.cyan/blue} {done}/{all} designs, {rate}/s, {eta} left",
        ) {
            let rate = |state: &ProgressState, w: &mut dyn std::fmt::Write| {
                let _ = w.write_str(&grouped(state.per_sec().round() as usize));
            };
            let done = |state: &ProgressState, w: &mut dyn std::fmt::Write| {
                let _ = w.write_str(&grouped(state.pos() as usize));
            };
            let all = |state: &ProgressState, w: &mut dyn std::fmt::Write| {
                let _ = w.write_str(&grouped(state.len().unwrap_or(0) as usize));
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

    /// `steps` more are done.
    pub(crate) fn advance(&self, steps: usize) {
        self.bar.inc(steps as u64);
        self.show_if_slow();
    }

    fn show_if_slow(&self) {
        if !self.shown.load(Ordering::Relaxed)
            && self.start.elapsed() >= SHOW_AFTER
            && !self.shown.swap(true, Ordering::Relaxed)
        {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.bar.enable_steady_tick(Duration::from_millis(250));
        }
    }

    /// Clears the bar.
    pub(crate) fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// Runs `work`, with a spinner naming `what` on a terminal if it takes over a second.
pub(crate) fn while_working<T>(what: &str, work: impl FnOnce() -> T) -> T {
    let spinner = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
    if let Ok(style) = ProgressStyle::with_template("{spinner} {msg} ({elapsed})") {
        spinner.set_style(style);
    }
    spinner.set_message(format!("{what}: working"));
    let done = AtomicBool::new(false);
    let result = std::thread::scope(|scope| {
        scope.spawn(|| {
            let start = Instant::now();
            while !done.load(Ordering::Relaxed) {
                if start.elapsed() >= SHOW_AFTER && spinner.is_hidden() {
                    spinner.set_draw_target(ProgressDrawTarget::stderr());
                }
                spinner.tick();
                std::thread::sleep(Duration::from_millis(100));
            }
        });
        let result = work();
        done.store(true, Ordering::Relaxed);
        result
    });
    spinner.finish_and_clear();
    result
}
