//! `swirl reproduce`: the paper's Figs. 1, 2, 4, 5, 6, 7 and 8 as job
//! lists (see [`ensemble`]), analyses with fits ([`fit`]), charts
//! ([`plot`]) and markdown sections combined into `report.md`
//! ([`report`]). See `docs/reproduction.md`.
//!
//! Jobs belong to groups that figures share (Figs. 4 and 5 use one N x A
//! sweep, Figs. 7 and 8 one pair of ensembles). The jobs of the requested
//! figures form one list, indexed globally; `--shard K/N` runs the jobs
//! whose index is `K - 1 mod N` and writes them to a shard file that
//! `swirl merge` combines with the others into the same outputs
//! (`crate::cli::shard`, with [`Reproduction`] as the definition).

pub mod claims;
pub mod cli;
pub mod ensemble;
pub mod fig1;
pub mod fig2;
pub mod fig45;
pub mod fig6;
pub mod fig7;
pub mod fit;
pub mod large;
pub mod plot;
pub mod report;
pub mod speed;

use ensemble::{Job, JobResult};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The figures and the claims, in report order, each with its job group
/// (figures of one group share its jobs).
pub const SECTIONS: &[(&str, &str)] = &[
    ("fig1", "fig1"),
    ("fig2", "fig2"),
    ("fig4", "fig45"),
    ("fig5", "fig45"),
    ("fig6", "fig6"),
    ("fig7", "fig7"),
    ("omega", "omega"),
    ("wall", "wall"),
    ("bottom", "bottom"),
    ("speed", "speed"),
    ("large", "large"),
];

/// The names of [`SECTIONS`], in report order.
pub fn figure_names() -> Vec<&'static str> {
    SECTIONS.iter().map(|(f, _)| *f).collect()
}

/// Run sizes: quick or full, and the overrides.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sizes {
    /// Quick (test) sizes.
    pub quick: bool,
    /// Runs per ensemble instead of the default.
    pub runs: Option<usize>,
    /// Periods per run instead of the default.
    pub periods: Option<f64>,
}

impl Sizes {
    /// Runs per ensemble: the override, or `quick` / `full`.
    pub fn runs(&self, quick: usize, full: usize) -> usize {
        self.runs
            .unwrap_or(if self.quick { quick } else { full })
            .max(1)
    }

    /// Periods per run: the override, or `quick` / `full`.
    pub fn periods(&self, quick: f64, full: f64) -> f64 {
        self.periods
            .unwrap_or(if self.quick { quick } else { full })
    }

    /// One line for report headers.
    pub fn describe(&self) -> String {
        let mut s = if self.quick {
            "quick mode (fewer and shorter runs than the paper; numbers are indicative only)"
                .to_owned()
        } else {
            "full mode".to_owned()
        };
        if let Some(r) = self.runs {
            s += &format!(", runs per ensemble overridden to {r}");
        }
        if let Some(p) = self.periods {
            s += &format!(", periods per run overridden to {p}");
        }
        s
    }
}

/// The job group of a figure.
pub fn group_of(figure: &str) -> Option<&'static str> {
    SECTIONS.iter().find(|(f, _)| *f == figure).map(|(_, g)| *g)
}

/// The figures of a `FIG` argument (`all` or one name).
pub fn figures_of(arg: &str) -> Option<Vec<String>> {
    if arg == "all" {
        return Some(figure_names().into_iter().map(str::to_owned).collect());
    }
    group_of(arg).map(|_| vec![arg.to_owned()])
}

/// The groups of `figures`, each once, in order.
pub fn groups(figures: &[String]) -> Vec<&'static str> {
    let mut g: Vec<&'static str> = Vec::new();
    for f in figures {
        if let Some(x) = group_of(f)
            && !g.contains(&x)
        {
            g.push(x);
        }
    }
    g
}

/// A group's jobs.
pub fn group_jobs(group: &str, sizes: &Sizes, seed: u64) -> Vec<Job> {
    match group {
        "fig1" => fig1::jobs(sizes, seed),
        "fig2" => fig2::jobs(sizes, seed),
        "fig45" => fig45::jobs(sizes, seed),
        "fig6" => fig6::jobs(sizes, seed),
        "fig7" => fig7::jobs(sizes, seed),
        "omega" => claims::omega::jobs(sizes, seed),
        "wall" => claims::wall::jobs(sizes, seed),
        "bottom" => claims::bottom::jobs(sizes, seed),
        "speed" => speed::jobs(sizes, seed),
        "large" => large::jobs(sizes, seed),
        _ => Vec::new(),
    }
}

/// All jobs of `figures`, in global index order.
pub fn all_jobs(figures: &[String], sizes: &Sizes, seed: u64) -> Vec<Job> {
    groups(figures)
        .into_iter()
        .flat_map(|g| group_jobs(g, sizes, seed))
        .collect()
}

/// One figure's analysis: writes its files into `dir`, returns its
/// markdown section (image paths relative to the output root).
pub fn analyse(
    figure: &str,
    results: &[JobResult],
    sizes: &Sizes,
    dir: &Path,
) -> Result<String, String> {
    let group = group_of(figure).unwrap_or("");
    let mine: Vec<JobResult> = results
        .iter()
        .filter(|r| r.job.group == group)
        .cloned()
        .collect();
    match figure {
        "fig1" => fig1::analyse(&mine, sizes, dir),
        "fig2" => fig2::analyse(&mine, sizes, dir),
        "fig4" => fig45::analyse_fig4(&mine, sizes, dir),
        "fig5" => fig45::analyse_fig5(&mine, sizes, dir),
        "fig6" => fig6::analyse(&mine, sizes, dir),
        "fig7" => fig7::analyse(&mine, sizes, dir),
        "omega" => claims::omega::analyse(&mine, sizes, dir),
        "wall" => claims::wall::analyse(&mine, sizes, dir),
        "bottom" => claims::bottom::analyse(&mine, sizes, dir),
        "speed" => speed::analyse(&mine, sizes, dir),
        "large" => large::analyse(&mine, sizes, dir),
        _ => Err(format!("unknown figure `{figure}`")),
    }
}

/// What a reproduction is: its figures, sizes and base seed. Two shards
/// belong together when these are equal.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Reproduction {
    /// Figures requested.
    pub figures: Vec<String>,
    /// Sizes used.
    pub sizes: Sizes,
    /// Base seed.
    pub seed: u64,
}

impl Reproduction {
    /// All its jobs, in global index order.
    pub fn jobs(&self) -> Vec<Job> {
        all_jobs(&self.figures, &self.sizes, self.seed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every section of `all` has jobs and an analysis: a name added to
    /// [`SECTIONS`] without its arms in [`group_jobs`] or [`analyse`]
    /// (or the other way round) fails here.
    #[test]
    fn every_section_has_jobs_and_an_analysis() {
        let sizes = Sizes {
            quick: true,
            runs: None,
            periods: None,
        };
        let dir = tempfile::tempdir().unwrap();
        for (figure, group) in SECTIONS {
            assert!(
                !group_jobs(group, &sizes, 1).is_empty(),
                "{figure}: no jobs"
            );
            if let Err(e) = analyse(figure, &[], &sizes, dir.path()) {
                assert!(!e.contains("unknown figure"), "{figure}: {e}");
            }
        }
        assert_eq!(figures_of("all").unwrap().len(), SECTIONS.len());
        assert!(figures_of("nope").is_none());
    }
}
