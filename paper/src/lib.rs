//! `swirl reproduce`: the paper's Figs. 1, 2, 4, 5, 6, 7 and 8 as job
//! lists (see [`ensemble`]), analyses with fits ([`fit`]), charts
//! (`swirl_host::chart`) and markdown sections combined into `report.md`
//! ([`report`]). See `docs/reproduction.md`.
//!
//! Jobs belong to groups that figures share (Figs. 4 and 5 use one N x A
//! sweep, Figs. 7 and 8 one pair of ensembles). The jobs of the requested
//! figures form one list, indexed globally; `--shard K/N` runs the jobs
//! whose index is `K - 1 mod N` and writes them to a shard file that
//! `swirl merge` combines with the others into the same outputs
//! (`swirl_host::shard`, with [`Reproduction`] as the definition).

mod claims;
mod columns;
mod energy;
pub mod ensemble;
pub mod error;
mod fig1;
mod fig2;
mod fig45;
mod fig6;
mod fig7;
pub mod fit;
mod large;
pub mod report;
pub mod sections;
mod speed;

use ensemble::{Job, JobResult};
pub use error::{InvalidShard, PaperError};
pub use sections::{
    Group, JobKey, SECTIONS, Section, all_jobs, analyse, figure_names, figures_of, groups,
};
use serde::{Deserialize, Serialize};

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

impl swirl_host::shard::Sharded for Reproduction {
    type Result = (usize, JobResult);
    const FORMAT: &'static str = "swirl-reproduce-shard/3";
    const WHOLE: &'static str = "reproduction";
    const ITEM: &'static str = "job";
    const PARTS: &'static str = "figures, sizes or seed";
    type Invalid = InvalidShard;
    fn total(&self) -> Result<usize, InvalidShard> {
        if self.figures.len() > 64 {
            return Err(InvalidShard::Figures(self.figures.len()));
        }
        let n = self.jobs().len();
        if n > swirl_host::shard::MAX_ITEMS {
            return Err(InvalidShard::Jobs(n));
        }
        Ok(n)
    }
    fn index(result: &(usize, JobResult)) -> usize {
        result.0
    }
    /// The job must be this reproduction's job at its index (so its seed),
    /// every row as long as the columns, with a state digest.
    fn check(&self, (i, r): &(usize, JobResult)) -> Result<(), InvalidShard> {
        let jobs = self.jobs();
        let Some(want) = jobs.get(*i) else {
            return Err(InvalidShard::Beyond(jobs.len()));
        };
        if r.job != *want {
            return Err(InvalidShard::OtherJob {
                found: swirl_host::text::clip(&r.job.label()),
                found_seed: r.job.seed,
                want: want.label(),
                want_seed: want.seed,
            });
        }
        if let Some(row) = r.rows.iter().position(|row| row.len() != r.columns.len()) {
            return Err(InvalidShard::Row {
                row,
                values: r.rows[row].len(),
                columns: r.columns.len(),
            });
        }
        if !swirl_host::shard::is_state_digest(&r.state_digest) {
            return Err(InvalidShard::NoDigest);
        }
        Ok(())
    }
}
