//! `swirl reproduce FIG [--quick] [--out DIR] [--shard K/N] [--seed S]
//! [--jobs J] [--only-job I] [--runs R] [--periods P] [--dump-every P]`
//! and `swirl merge DIR... [--out DIR]`.

use super::ensemble::{JobResult, run_all};
use super::{
    FIGURES, SHARD_FORMAT, ShardFile, Sizes, all_jobs, analyse, combine, figures_of, shard_name,
};
use crate::cli::{CliError, write_atomic};
use crate::run::output::SUMMARY;
use crate::run::staging::{Staging, check_target};
use clap::Args;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// `swirl reproduce` arguments.
#[derive(Args, Debug, Clone)]
pub struct ReproduceArgs {
    /// fig1, fig2, fig4, fig5, fig6, fig7 (Figs. 7 and 8), omega (drive
    /// frequency: energy and N_c), wall (wall friction and migration),
    /// bottom (bottom friction) or all.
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

/// `swirl merge` arguments.
#[derive(Args, Debug, Clone)]
pub struct MergeArgs {
    /// Directories holding shard-K-of-N.json files.
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// Output directory [default: out/reproduce-merged].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace a previous reproduction's output directory.
    #[arg(long)]
    pub force: bool,
}

fn parse_shard(s: &str) -> Result<(usize, usize), CliError> {
    let bad = || CliError::bad_input(format!("--shard `{s}`: expected K/N with 1 <= K <= N"));
    let (k, n) = s.split_once('/').ok_or_else(bad)?;
    let (k, n): (usize, usize) = (
        k.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if k == 0 || k > n {
        return Err(bad());
    }
    Ok((k, n))
}

/// `swirl reproduce`.
pub fn command(args: ReproduceArgs) -> Result<(), CliError> {
    let figures = figures_of(&args.figure).ok_or_else(|| {
        CliError::bad_input(format!(
            "unknown figure `{}` (figures: {}, all)",
            args.figure,
            FIGURES.join(", ")
        ))
    })?;
    if args.runs == Some(0) {
        return Err(CliError::bad_input("--runs must be at least 1"));
    }
    if let Some(p) = args.periods.filter(|p| !(p.is_finite() && *p > 0.0)) {
        return Err(CliError::bad_input(format!(
            "--periods {p}: must be positive"
        )));
    }
    if let Some(p) = args.dump_every.filter(|p| !(p.is_finite() && *p > 0.0)) {
        return Err(CliError::bad_input(format!(
            "--dump-every {p}: must be positive"
        )));
    }
    let sizes = Sizes {
        quick: args.quick,
        runs: args.runs,
        periods: args.periods,
    };
    let jobs = all_jobs(&figures, &sizes, args.seed);
    for j in &jobs {
        j.scenario().map_err(CliError::bad_input)?;
    }
    let shard = args.shard.as_deref().map(parse_shard).transpose()?;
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
        (None, Some((k, n))) => (0..jobs.len()).filter(|i| i % n == k - 1).collect(),
        (None, None) => (0..jobs.len()).collect(),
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
    .map_err(CliError::failure)?;
    let wall = start.elapsed().as_secs_f64();
    if let Some((k, n)) = shard {
        let file = ShardFile {
            format: SHARD_FORMAT.to_owned(),
            figures,
            sizes,
            seed: args.seed,
            total_jobs: jobs.len(),
            shard: (k, n),
            results: selected.into_iter().zip(results).collect(),
        };
        let text = serde_json::to_string(&file)
            .map_err(|e| CliError::failure(format!("cannot encode the shard: {e}")))?;
        let path = out.join(shard_name(k, n));
        write_atomic(&path, &text)?;
        println!(
            "shard {k}/{n}: {} jobs in {wall:.1} s -> {} (combine all shards with: swirl merge {})",
            file.results.len(),
            path.display(),
            out.display()
        );
        return Ok(());
    }
    if let (Some(i), Some(r)) = (args.only_job, results.first()) {
        return write_one(&out, i, r, args.force);
    }
    finish(
        &figures,
        &sizes,
        args.seed,
        &results,
        &out,
        args.force,
        Some(wall),
    )
}

/// The outputs of one job run alone: `job.csv`, `summary.json`.
fn write_one(out: &Path, index: usize, r: &JobResult, force: bool) -> Result<(), CliError> {
    let fail = |e: String| CliError::failure(format!("cannot write {}: {e}", out.display()));
    let staging = Staging::create(out).map_err(|e| fail(e.to_string()))?;
    let header: Vec<&str> = r.columns.iter().map(String::as_str).collect();
    super::report::write_csv(&staging.path(""), "job.csv", &header, &r.rows).map_err(fail)?;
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
        r.job.group,
        r.job.label,
        r.rows.len(),
        r.wall_s,
        dir.join("job.csv").display()
    );
    Ok(())
}

/// Analyses complete results into `out` (staged): one directory per
/// figure, `report.md`, `jobs.csv`, `summary.json`.
pub fn finish(
    figures: &[String],
    sizes: &Sizes,
    seed: u64,
    results: &[JobResult],
    out: &Path,
    force: bool,
    wall: Option<f64>,
) -> Result<(), CliError> {
    let fail = |e: String| CliError::failure(format!("cannot write {}: {e}", out.display()));
    let staging = Staging::create(out).map_err(|e| fail(e.to_string()))?;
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
        super::report::count(results.len(), "run"),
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
        let section = analyse(f, results, sizes, &dir).map_err(CliError::failure)?;
        std::fs::write(dir.join("section.md"), &section).map_err(|e| fail(e.to_string()))?;
        report += &section;
        report.push('\n');
    }
    let mut jobs_csv = String::from("index,group,label,seed,wall_s,failed,command\n");
    for (i, r) in results.iter().enumerate() {
        let _ = writeln!(
            jobs_csv,
            "{i},{},{},{},{:.3},{},\"{}\"",
            r.job.group,
            r.job.label,
            r.job.seed,
            r.wall_s,
            r.failed.is_some(),
            r.job.command()
        );
    }
    staging
        .write("jobs.csv", jobs_csv.as_bytes())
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

/// `swirl merge`.
pub fn merge(args: MergeArgs) -> Result<(), CliError> {
    let mut shards = Vec::new();
    for d in &args.dirs {
        let entries = std::fs::read_dir(d)
            .map_err(|e| CliError::bad_input(format!("cannot read {}: {e}", d.display())))?;
        let mut names: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                p.file_name()
                    .and_then(|n| n.to_str())
                    .is_some_and(|n| n.starts_with("shard-") && n.ends_with(".json"))
            })
            .collect();
        names.sort();
        for p in names {
            let text = std::fs::read_to_string(&p)
                .map_err(|e| CliError::bad_input(format!("cannot read {}: {e}", p.display())))?;
            let s: ShardFile = serde_json::from_str(&text).map_err(|e| {
                CliError::bad_input(format!("{}: not a shard file: {e}", p.display()))
            })?;
            shards.push(s);
        }
    }
    let (figures, sizes, seed, results) = combine(&shards).map_err(CliError::bad_input)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out/reproduce-merged"));
    check_target(&out, args.force).map_err(CliError::bad_input)?;
    finish(&figures, &sizes, seed, &results, &out, args.force, None)
}
