//! The one registry of the reproduction: every section (figure or claim)
//! with its job group, in report order, and the typed key of every job.
//!
//! A group's jobs come from [`Group::jobs`] and a section's report from
//! its entry in [`SECTIONS`]; both are matches or fields the compiler
//! checks, so a section cannot exist without its jobs or its analysis.
//! An analysis finds its runs by their [`JobKey`], never by a label.

use crate::PaperError;
use crate::ensemble::{Job, JobResult};
use crate::{Sizes, claims, energy, fig1, fig2, fig6, fig7, fig45, large, speed};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::Path;

/// A job group: the runs one or more sections share (Figs. 4 and 5 one
/// N x A sweep).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Group {
    /// Fig. 1: the steel intruder's path.
    Fig1,
    /// Fig. 2: a background bead's trochoid.
    Fig2,
    /// Figs. 4 and 5: the N x A sweep.
    Fig45,
    /// Fig. 6: direction against p.
    Fig6,
    /// Figs. 7 and 8: the two ensembles.
    Fig7,
    /// Claim: the drive frequency.
    Omega,
    /// Claim: wall friction.
    Wall,
    /// Claim: bottom friction.
    Bottom,
    /// Claim: migration speed against p.
    Speed,
    /// Fig. 6's large intruders.
    Large,
    /// Fig. 6's large intruder's ring against p and coverage.
    Ring,
    /// Fig. 4's sweep with the energy ledger.
    Energy,
}

impl Group {
    /// The group's name (`jobs.csv`, dump file names).
    pub fn name(self) -> &'static str {
        match self {
            Group::Fig1 => "fig1",
            Group::Fig2 => "fig2",
            Group::Fig45 => "fig45",
            Group::Fig6 => "fig6",
            Group::Fig7 => "fig7",
            Group::Omega => "omega",
            Group::Wall => "wall",
            Group::Bottom => "bottom",
            Group::Speed => "speed",
            Group::Large => "large",
            Group::Ring => "ring",
            Group::Energy => "energy",
        }
    }

    /// The group's jobs.
    pub fn jobs(self, sizes: &Sizes, seed: u64) -> Vec<Job> {
        match self {
            Group::Fig1 => fig1::jobs(sizes, seed),
            Group::Fig2 => fig2::jobs(sizes, seed),
            Group::Fig45 => fig45::jobs(sizes, seed),
            Group::Fig6 => fig6::jobs(sizes, seed),
            Group::Fig7 => fig7::jobs(sizes, seed),
            Group::Omega => claims::omega::jobs(sizes, seed),
            Group::Wall => claims::wall::jobs(sizes, seed),
            Group::Bottom => claims::bottom::jobs(sizes, seed),
            Group::Speed => speed::jobs(sizes, seed),
            Group::Large => large::jobs(sizes, seed),
            Group::Ring => claims::ring::jobs(sizes, seed),
            Group::Energy => energy::jobs(sizes, seed),
        }
    }
}

/// Which run a job is: its group and its point, typed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum JobKey {
    /// The Fig. 1 preset.
    Fig1,
    /// The swirl375 preset.
    Fig2,
    /// One point of the N x A sweep.
    Fig45(fig45::Key),
    /// One p of Fig. 6.
    Fig6(fig6::Key),
    /// One ensemble of Figs. 7 and 8.
    Fig7(fig7::Key),
    /// One drive frequency and N.
    Omega(claims::omega::Key),
    /// One intruder and wall friction.
    Wall(claims::wall::Key),
    /// One bottom drag and measurement.
    Bottom(claims::bottom::Key),
    /// One p of the speed claim.
    Speed(speed::Key),
    /// One large-intruder case.
    Large(large::Key),
    /// One p, coverage and start of the ring scan.
    Ring(claims::ring::Key),
    /// One point of the energy sweep (Fig. 4's grid).
    Energy(fig45::Key),
}

impl JobKey {
    /// The key's group.
    pub fn group(&self) -> Group {
        match self {
            JobKey::Fig1 => Group::Fig1,
            JobKey::Fig2 => Group::Fig2,
            JobKey::Fig45(_) => Group::Fig45,
            JobKey::Fig6(_) => Group::Fig6,
            JobKey::Fig7(_) => Group::Fig7,
            JobKey::Omega(_) => Group::Omega,
            JobKey::Wall(_) => Group::Wall,
            JobKey::Bottom(_) => Group::Bottom,
            JobKey::Speed(_) => Group::Speed,
            JobKey::Large(_) => Group::Large,
            JobKey::Ring(_) => Group::Ring,
            JobKey::Energy(_) => Group::Energy,
        }
    }
}

/// The label of `jobs.csv` and the progress lines (`A=1.5 N=100 run 0`).
impl fmt::Display for JobKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            JobKey::Fig1 => f.write_str("fig1 preset"),
            JobKey::Fig2 => f.write_str("swirl375"),
            JobKey::Fig45(k) => k.fmt(f),
            JobKey::Fig6(k) => k.fmt(f),
            JobKey::Fig7(k) => k.fmt(f),
            JobKey::Omega(k) => k.fmt(f),
            JobKey::Wall(k) => k.fmt(f),
            JobKey::Bottom(k) => k.fmt(f),
            JobKey::Speed(k) => k.fmt(f),
            JobKey::Large(k) => k.fmt(f),
            JobKey::Ring(k) => k.fmt(f),
            JobKey::Energy(k) => write!(f, "energy {k}"),
        }
    }
}

/// A section's report: analyses its group's results, writes its files
/// into the directory, returns its markdown section.
pub type Report = fn(&[JobResult], &Sizes, &Path) -> Result<String, PaperError>;

/// One section of `report.md`.
#[derive(Clone, Copy, Debug)]
pub struct Section {
    /// Its `swirl reproduce` name.
    pub name: &'static str,
    /// The group whose jobs it analyses.
    pub group: Group,
    /// Its analysis and rendering.
    pub report: Report,
}

/// Every section, in report order.
pub const SECTIONS: [Section; 13] = [
    Section {
        name: "fig1",
        group: Group::Fig1,
        report: fig1::report,
    },
    Section {
        name: "fig2",
        group: Group::Fig2,
        report: fig2::report,
    },
    Section {
        name: "fig4",
        group: Group::Fig45,
        report: fig45::report_fig4,
    },
    Section {
        name: "fig5",
        group: Group::Fig45,
        report: fig45::report_fig5,
    },
    Section {
        name: "fig6",
        group: Group::Fig6,
        report: fig6::report,
    },
    Section {
        name: "fig7",
        group: Group::Fig7,
        report: fig7::report,
    },
    Section {
        name: "omega",
        group: Group::Omega,
        report: claims::omega::report,
    },
    Section {
        name: "wall",
        group: Group::Wall,
        report: claims::wall::report,
    },
    Section {
        name: "bottom",
        group: Group::Bottom,
        report: claims::bottom::report,
    },
    Section {
        name: "speed",
        group: Group::Speed,
        report: speed::report,
    },
    Section {
        name: "large",
        group: Group::Large,
        report: large::report,
    },
    Section {
        name: "ring",
        group: Group::Ring,
        report: claims::ring::report,
    },
    Section {
        name: "energy",
        group: Group::Energy,
        report: energy::report,
    },
];

/// The section called `name`.
pub fn section(name: &str) -> Option<&'static Section> {
    SECTIONS.iter().find(|s| s.name == name)
}

/// The names of [`SECTIONS`], in report order.
pub fn figure_names() -> Vec<&'static str> {
    SECTIONS.iter().map(|s| s.name).collect()
}

/// The figures of a `FIG` argument: `all`, one name, or names joined by
/// commas (`fig4,fig5`: sections that share their runs, run once), each
/// once, in the argument's order. `None` if any name is unknown.
pub fn figures_of(arg: &str) -> Option<Vec<String>> {
    if arg == "all" {
        return Some(figure_names().into_iter().map(str::to_owned).collect());
    }
    let mut out: Vec<String> = Vec::new();
    for name in arg.split(',') {
        section(name)?;
        if !out.iter().any(|f| f == name) {
            out.push(name.to_owned());
        }
    }
    Some(out)
}

/// The groups of `figures`, each once, in order.
pub fn groups(figures: &[String]) -> Vec<Group> {
    let mut g: Vec<Group> = Vec::new();
    for f in figures {
        if let Some(s) = section(f)
            && !g.contains(&s.group)
        {
            g.push(s.group);
        }
    }
    g
}

/// All jobs of `figures`, in global index order.
pub fn all_jobs(figures: &[String], sizes: &Sizes, seed: u64) -> Vec<Job> {
    groups(figures)
        .into_iter()
        .flat_map(|g| g.jobs(sizes, seed))
        .collect()
}

/// One section's report over the results of its group: writes its files
/// into `dir`, returns its markdown (image paths relative to the output
/// root).
pub fn analyse(
    figure: &str,
    results: &[JobResult],
    sizes: &Sizes,
    dir: &Path,
) -> Result<String, PaperError> {
    let s = section(figure).ok_or_else(|| PaperError::UnknownSection(figure.to_owned()))?;
    let mine: Vec<JobResult> = results
        .iter()
        .filter(|r| r.job.key.group() == s.group)
        .cloned()
        .collect();
    (s.report)(&mine, sizes, dir)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every group has jobs whose keys are of that group, and every
    /// section's name is found.
    #[test]
    fn every_group_has_its_own_jobs() {
        let sizes = Sizes {
            quick: true,
            runs: None,
            periods: None,
        };
        for s in &SECTIONS {
            let jobs = s.group.jobs(&sizes, 1);
            assert!(!jobs.is_empty(), "{}: no jobs", s.name);
            assert!(jobs.iter().all(|j| j.key.group() == s.group), "{}", s.name);
            assert_eq!(section(s.name).map(|x| x.name), Some(s.name));
        }
        assert_eq!(figures_of("all").unwrap().len(), SECTIONS.len());
        assert!(figures_of("nope").is_none());
        assert_eq!(
            figures_of("fig4,fig5,fig4").unwrap(),
            vec!["fig4".to_owned(), "fig5".to_owned()]
        );
        assert!(figures_of("fig4,nope").is_none() && figures_of("fig4,").is_none());
    }
}
