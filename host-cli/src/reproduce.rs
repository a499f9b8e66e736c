//! `swirl reproduce FIG [--quick] [--out DIR] [--shard K/N] [--seed S]
//! [--jobs J] [--only-job I] [--runs R] [--periods P] [--dump-every P]`
//! and `swirl merge DIR... [--out DIR]`.

use crate::exit::{CliError, positive};
use crate::merge::{self as shard, MergeArgs};
use clap::Args;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;
use swirl_host::run::output::{SUMMARY, csv_table};
use swirl_host::run::staging::{Staging, StagingError, check_target};
use swirl_host::units::{Column, Dim, UnitSystem, sidecar, sidecar_name};
use swirl_paper::ensemble::{JobResult, run_all};
use swirl_paper::{Reproduction, Sizes, all_jobs, analyse, figure_names, figures_of};

/// `swirl reproduce` arguments.
#[derive(Args, Debug, Clone)]
pub struct ReproduceArgs {
    /// fig1, fig2, fig4, fig5, fig6, fig7 (Figs. 7 and 8), omega (drive
    /// frequency: energy and N_c), wall (wall friction and migration),
    /// bottom (bottom friction), speed (migration speed against p), large
    /// (Fig. 6's large intruders), ring (the large intruder's ring against
    /// p and coverage), energy (Fig. 4's sweep with the energy ledger),
    /// all, or names joined by commas (fig4,fig5 runs their shared sweep
    /// once).
    pub figure: String,
    /// Test sizes: a few short runs per figure (the report says so).
    #[arg(long)]
    pub quick: bool,
    /// Output directory [default: out/reproduce-FIG]; with --shard, the
    /// directory that collects the shard files.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Run only slice K of N of the jobs (1 <= K <= N) and write
    /// DIR/shard-K-of-N.json for `swirl merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Base seed: job I uses seed S + I (I within its figure group).
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// Worker threads [default: all cores].
    #[arg(long, value_name = "J", default_value_t = 0, hide_default_value = true)]
    pub jobs: usize,
    /// Run only the job with this global index (see jobs.csv) and write
    /// its table.
    #[arg(long, value_name = "I")]
    pub only_job: Option<usize>,
    /// Runs per ensemble instead of the mode's default.
    #[arg(long, value_name = "R")]
    pub runs: Option<usize>,
    /// Drive periods per run instead of the mode's default.
    #[arg(long, value_name = "P")]
    pub periods: Option<f64>,
    /// Write an extended XYZ trajectory per job every P drive periods into
    /// DIR/dumps/.
    #[arg(long, value_name = "P")]
    pub dump_every: Option<f64>,
    /// Replace a previous reproduction's output directory.
    #[arg(long)]
    pub force: bool,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
}

/// `swirl reproduce`.
pub fn command(args: ReproduceArgs) -> Result<(), CliError> {
    let figures = figures_of(&args.figure).ok_or_else(|| {
        CliError::bad_input(format!(
            "unknown figure `{}` (figures: {}, all)",
            args.figure,
            figure_names().join(", ")
        ))
    })?;
    if args.runs == Some(0) {
        return Err(CliError::bad_input("--runs must be at least 1"));
    }
    positive("--periods", args.periods)?;
    positive("--dump-every", args.dump_every)?;
    let def = Reproduction {
        figures,
        sizes: Sizes {
            quick: args.quick,
            runs: args.runs,
            periods: args.periods,
        },
        seed: args.seed,
    };
    let jobs = def.jobs();
    for j in &jobs {
        j.scenario()
            .map_err(|e| CliError::bad_input(e.to_string()))?;
    }
    let shard = args.shard.as_deref().map(shard::parse).transpose()?;
    let selected: Vec<usize> = match (args.only_job, shard) {
        (Some(_), Some(_)) => {
            return Err(CliError::bad_input(
                "--only-job and --shard exclude each other",
            ));
        }
        (Some(i), None) if i >= jobs.len() => {
            return Err(CliError::bad_input(format!(
                "--only-job {i}: there are {} jobs (0..{})",
                jobs.len(),
                jobs.len().saturating_sub(1)
            )));
        }
        (Some(i), None) => vec![i],
        (None, shard) => shard::indices(shard, jobs.len()),
    };
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("out/reproduce-{}", args.figure)));
    let whole = shard.is_none() && args.only_job.is_none();
    if whole || args.only_job.is_some() {
        check_target(&out, args.force).map_err(CliError::bad_input)?;
    }
    let dumps = args.dump_every.map(|_| out.join("dumps"));
    if let Some(d) = &dumps {
        std::fs::create_dir_all(d)
            .map_err(|e| CliError::bad_input(format!("cannot create {}: {e}", d.display())))?;
    }
    let picked: Vec<_> = selected.iter().map(|&i| jobs[i].clone()).collect();
    let start = Instant::now();
    let results = run_all(
        &picked,
        args.jobs,
        !args.quiet,
        args.dump_every.zip(dumps.as_deref()),
    )
    .map_err(|e| CliError::failure(e.to_string()))?;
    let wall = start.elapsed().as_secs_f64();
    if let Some(k_n) = shard {
        let done = format!(
            "{} in {wall:.1} s",
            swirl_host::text::count(results.len() as f64, "job")
        );
        let results = selected.into_iter().zip(results).collect();
        return shard::write(&out, def, k_n, results, &done);
    }
    if let (Some(i), Some(r)) = (args.only_job, results.first()) {
        return write_one(&out, i, r, args.force);
    }
    finish(&def, &results, &out, args.force, Some(wall))
}

/// The outputs of one job run alone: `job.csv`, `summary.json`.
fn write_one(out: &Path, index: usize, r: &JobResult, force: bool) -> Result<(), CliError> {
    let fail = |e: String| CliError::failure(format!("cannot write {}: {e}", out.display()));
    let header = r
        .columns
        .iter()
        .map(|c| {
            swirl_paper::ensemble::job_column(c)
                .ok_or_else(|| CliError::failure(format!("job.csv: no unit known for column {c}")))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let staging = Staging::create(out).map_err(|e| match e {
        StagingError::Held(held) => CliError::bad_input(held.to_string()),
        e => fail(e.to_string()),
    })?;
    swirl_paper::report::write_csv(&staging.path(""), "job.csv", &header, &r.rows)
        .map_err(|e| fail(e.to_string()))?;
    let meta = serde_json::json!({
        "index": index,
        "job": r.job,
        "command": r.job.command(),
        "failed": r.failed,
        "wall_s": r.wall_s,
    });
    staging
        .write(SUMMARY, format!("{meta:#}\n").as_bytes())
        .map_err(|e| fail(e.to_string()))?;
    let dir = staging.commit(force).map_err(|e| fail(e.to_string()))?;
    println!(
        "job {index} ({} {}): {} samples in {:.1} s -> {}",
        r.job.group(),
        r.job.label(),
        r.rows.len(),
        r.wall_s,
        dir.join("job.csv").display()
    );
    Ok(())
}

/// Analyses complete results into `out` (staged): one directory per
/// figure, `report.md`, `jobs.csv` with `jobs.units.json`, `summary.json`.
pub fn finish(
    def: &Reproduction,
    results: &[JobResult],
    out: &Path,
    force: bool,
    wall: Option<f64>,
) -> Result<(), CliError> {
    let Reproduction {
        figures,
        sizes,
        seed,
    } = def;
    let seed = *seed;
    let fail = |e: String| CliError::failure(format!("cannot write {}: {e}", out.display()));
    let staging = Staging::create(out).map_err(|e| match e {
        StagingError::Held(held) => CliError::bad_input(held.to_string()),
        e => fail(e.to_string()),
    })?;
    let root = staging.path("");
    let mut report = String::from("# swirl reproduce: report\n\n");
    let _ = writeln!(
        report,
        "Figures: {}. {}. Base seed {seed}.",
        figures.join(", "),
        sizes.describe()
    );
    let cpu: f64 = results.iter().map(|r| r.wall_s).sum();
    let bead_steps: f64 = results.iter().map(|r| r.bead_steps).sum();
    let failed = results.iter().filter(|r| r.failed.is_some()).count();
    let _ = writeln!(
        report,
        "\n{} ({failed} stopped by a step error), {:.3e} bead-steps, {cpu:.1} s summed run time ({:.0} ns/bead-step){}.\n",
        swirl_paper::report::count(results.len(), "run"),
        bead_steps,
        1e9 * cpu / bead_steps.max(1.0),
        wall.map_or(String::from(", merged from shards"), |w| format!(
            ", {w:.1} s wall"
        ))
    );
    let full = Sizes {
        quick: false,
        runs: None,
        periods: None,
    };
    let full_cost: f64 = all_jobs(figures, &full, seed)
        .iter()
        .filter_map(|j| Some(j.steps().ok()? as f64 * j.scenario().ok()?.total_beads() as f64))
        .sum();
    let _ = writeln!(
        report,
        "Full mode of these figures: {full_cost:.3e} bead-steps, about {:.0} s of run time at this rate (divide by the cores available).\n",
        full_cost * cpu / bead_steps.max(1.0)
    );
    for f in figures {
        let dir = root.join(f);
        std::fs::create_dir_all(&dir).map_err(|e| fail(e.to_string()))?;
        let section =
            analyse(f, results, sizes, &dir).map_err(|e| CliError::failure(e.to_string()))?;
        std::fs::write(dir.join("section.md"), &section).map_err(|e| fail(e.to_string()))?;
        report += &section;
        report.push('\n');
    }
    let columns = job_columns();
    let rows = results.iter().enumerate().map(|(i, r)| {
        vec![
            i.to_string(),
            r.job.group().to_owned(),
            r.job.label(),
            r.job.seed.to_string(),
            format!("{:.3}", r.wall_s),
            r.failed.is_some().to_string(),
            r.job.command(),
        ]
    });
    let head: Vec<String> = columns.iter().map(|c| c.name.clone()).collect();
    let jobs_csv = csv_table(std::iter::once(head).chain(rows)).map_err(|e| fail(e.to_string()))?;
    staging
        .write(JOBS, jobs_csv.as_bytes())
        .map_err(|e| fail(e.to_string()))?;
    let units = sidecar(JOBS, UnitSystem::Cgs, &columns, |_| None);
    staging
        .write(&sidecar_name(JOBS), units.as_bytes())
        .map_err(|e| fail(e.to_string()))?;
    staging
        .write("report.md", report.as_bytes())
        .map_err(|e| fail(e.to_string()))?;
    let meta = serde_json::json!({
        "figures": figures,
        "sizes": sizes,
        "seed": seed,
        "runs": results.len(),
        "run_time_s": cpu,
        "wall_s": wall,
        "bead_steps": bead_steps,
    });
    staging
        .write(SUMMARY, format!("{meta:#}\n").as_bytes())
        .map_err(|e| fail(e.to_string()))?;
    let dir = staging.commit(force).map_err(|e| fail(e.to_string()))?;
    println!("report: {}", dir.join("report.md").display());
    Ok(())
}

/// The table of every job of a reproduction.
const JOBS: &str = "jobs.csv";

/// The columns of `jobs.csv`, with their units (`jobs.units.json`).
fn job_columns() -> Vec<Column> {
    vec![
        Column::new("index", Dim::One, "the job's global index (--only-job I)"),
        Column::new(
            "group",
            Dim::One,
            "the job's group (fig1, fig45, omega, ...)",
        ),
        Column::new(
            "label",
            Dim::One,
            "the job's set-up and run within its group",
        ),
        Column::new("seed", Dim::One, "placement seed"),
        Column::new("wall_s", Dim::Time, "wall-clock time of the job's run"),
        Column::new("failed", Dim::One, "true if a step error stopped the run"),
        Column::new(
            "command",
            Dim::One,
            "the `swirl run` command that runs the job alone",
        ),
    ]
}

/// `swirl merge DIR... [--out DIR]` for reproduce shards.
pub fn merge(args: MergeArgs) -> Result<(), CliError> {
    let (def, results, _) = shard::read_all::<Reproduction>(&args.dirs)?;
    let results: Vec<JobResult> = results.into_iter().map(|(_, r)| r).collect();
    let out = args
        .out
        .unwrap_or_else(|| PathBuf::from("out/reproduce-merged"));
    check_target(&out, args.force).map_err(CliError::bad_input)?;
    finish(&def, &results, &out, args.force, None)
}
