//! A progress bar on stderr that appears only once a run has taken more
//! than a second (and only on a terminal: indicatif draws nothing when
//! stderr is redirected).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::time::{Duration, Instant};

/// How long a run goes before the bar appears.
const DELAY: Duration = Duration::from_secs(1);

/// Progress over a known number of steps.
#[derive(Debug)]
pub struct Progress {
    total: u64,
    start: Instant,
    enabled: bool,
    bar: Option<ProgressBar>,
}

impl Progress {
    /// Progress over `total` steps; `enabled = false` (`--quiet`) never
    /// draws.
    pub fn new(total: u64, enabled: bool) -> Self {
        Self {
            total,
            start: Instant::now(),
            enabled,
            bar: None,
        }
    }

    /// Reports `done` steps.
    pub fn update(&mut self, done: u64) {
        if self.bar.is_none() && self.enabled && self.start.elapsed() >= DELAY {
            let bar = ProgressBar::with_draw_target(Some(self.total), ProgressDrawTarget::stderr())
                .with_elapsed(self.start.elapsed());
            let style = ProgressStyle::with_template(
                "{elapsed_precise} [{wide_bar}] {percent:>3}% of {human_len} steps, ETA {eta}",
            )
            .map(|s| s.progress_chars("=> "));
            if let Ok(style) = style {
                bar.set_style(style);
            }
            // The rate estimate starts now, not from step 0.
            bar.set_position(done);
            bar.reset_eta();
            self.bar = Some(bar);
        }
        if let Some(bar) = &self.bar {
            bar.set_position(done);
        }
    }

    /// Removes the bar.
    pub fn finish(self) {
        if let Some(bar) = self.bar {
            bar.finish_and_clear();
        }
    }
}
