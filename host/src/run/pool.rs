//! Many runs at once: a rayon pool, longest run first, under one progress
//! bar over all their steps (`swirl reproduce`, `swirl sweep`).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;

/// One item of work: its steps (for the bar) and its cost (for the order,
/// e.g. steps times beads).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Size {
    /// Steps the run takes.
    pub steps: u64,
    /// Its relative cost.
    pub cost: u64,
}

/// The thread pool could not be started.
#[derive(Debug, thiserror::Error)]
#[error("cannot start {threads} threads: {source}")]
pub struct ThreadsError {
    /// Threads asked for.
    pub(crate) threads: usize,
    /// rayon's error.
    pub(crate) source: rayon::ThreadPoolBuildError,
}

/// Runs `work(i, tick)` for every `i < sizes.len()` on `threads` threads
/// (0: all cores), the costliest first so that the last to finish are
/// short; `tick(n)` advances the bar by `n` steps (hidden unless
/// `progress`). Results in index order; the first error, if any.
pub fn run_all<R: Send, E: Send + From<ThreadsError>>(
    sizes: &[Size],
    threads: usize,
    progress: bool,
    work: impl Fn(usize, &(dyn Fn(u64) + Sync)) -> Result<R, E> + Sync,
) -> Result<Vec<R>, E> {
    let total = sizes.iter().map(|s| s.steps).sum();
    let bar = if progress {
        ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    if let Ok(style) = ProgressStyle::with_template(
        "{elapsed_precise} [{wide_bar}] {percent:>3}% of {human_len} steps ({msg}), ETA {eta}",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(crate::text::count(sizes.len() as f64, "run"));
    let mut order: Vec<usize> = (0..sizes.len()).collect();
    order.sort_by_key(|&i| std::cmp::Reverse(sizes[i].cost));
    let tick = |n: u64| bar.inc(n);
    let run = || -> Vec<(usize, Result<R, E>)> {
        order.par_iter().map(|&i| (i, work(i, &tick))).collect()
    };
    let mut done = if threads > 0 {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .stack_size(super::threads::STACK_BYTES)
            .build()
            .map_err(|source| ThreadsError { threads, source })?
            .install(run)
    } else {
        run()
    };
    bar.finish_and_clear();
    done.sort_by_key(|(i, _)| *i);
    done.into_iter().map(|(_, r)| r).collect()
}
