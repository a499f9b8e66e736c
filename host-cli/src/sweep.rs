//! `swirl sweep (FILE | --preset NAME) [--set K=V]... [--grid K=VALUES]...
//! [--seeds K] [--periods P] [--out DIR] [--jobs J] [--shard K/N]` and the
//! sweep half of `swirl merge DIR...`.

use crate::args::{Interval, parse_interval};
use crate::exit::{CliError, positive};
use crate::merge as shard;
use clap::Args;
use serde_json::json;
use std::path::{Path, PathBuf};
use std::time::Instant;
use swirl_host::fields::plan::Request;
use swirl_host::run::output::SUMMARY;
use swirl_host::run::staging::{Staging, StagingError, check_target};
use swirl_host::scenario::{Override, Scenario, apply_override, parse_table};
use swirl_host::sweep::SweepError;
use swirl_host::sweep::fields as sweep_fields;
use swirl_host::sweep::file::{self, FileSweep};
use swirl_host::sweep::grid::{Axis, Grid};
use swirl_host::sweep::runs::{Definition, RunResult, observables, run_all};
use swirl_host::sweep::{plots, tables};
use swirl_host::text::count;
use swirl_host::units::sidecar_name;
use toml::Value;

/// `swirl sweep` arguments.
#[derive(Args, Debug, Clone)]
pub struct SweepArgs {
    /// Scenario TOML file; a `[sweep]` table in it may give `grid = [...]`
    /// (specs as for --grid) and `seeds = K`.
    #[arg(required_unless_present = "preset", conflicts_with = "preset")]
    pub file: Option<PathBuf>,
    /// Start from a built-in scenario (list them: swirl presets).
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// Override a scenario key for every run (as for swirl run).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// An axis: KEY=START:STOP:STEP (inclusive) or KEY=V1,V2,...; any key
    /// --set takes (N, A, eps, 'intruder[0].M'). Repeatable; the first
    /// varies slowest. Replaces the file's axis of the same key.
    #[arg(long, value_name = "KEY=VALUES")]
    pub grid: Vec<String>,
    /// Runs per grid point, with seeds S, S+1, ..., S+K-1 (S: the `seed`
    /// key) [default: the file's seeds, else 1].
    #[arg(long, value_name = "K")]
    pub seeds: Option<usize>,
    /// Run length in drive periods (the `periods` key).
    #[arg(long, value_name = "P")]
    pub periods: Option<f64>,
    /// Output directory [default: out/sweep-<preset or file stem>]; with
    /// --shard, the directory that collects the shard files.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Run only slice K of N of the runs (those with index K-1 mod N) and
    /// write DIR/shard-K-of-N.json for `swirl merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Worker threads [default: all cores].
    #[arg(long, value_name = "J", default_value_t = 0, hide_default_value = true)]
    pub jobs: usize,
    /// Also take every run's coarse-grained fields (docs/fields.md), as
    /// swirl run --fields-every does, and write DIR/fields/: per grid point
    /// the radial profiles' means over the seeds with their intervals, and
    /// every run's own profiles. Drive periods (0.1) or steps (5000steps).
    #[arg(long, value_name = "P", value_parser = parse_interval)]
    pub fields_every: Option<Interval>,
    /// The fields' kernel width (the cutoff c of Lucy's kernel, in the
    /// scenario's length unit) [default: 4 d, two bead diameters].
    #[arg(
        long,
        value_name = "C",
        requires = "fields_every",
        allow_negative_numbers = true
    )]
    pub fields_width: Option<f64>,
    /// Replace a previous sweep's output directory.
    #[arg(long)]
    pub force: bool,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
}

/// The sweep a command line asks for, and its default output name.
fn definition(args: &SweepArgs) -> Result<(Definition, String), CliError> {
    let (mut table, stem) = match (&args.file, &args.preset) {
        (Some(path), _) => {
            let text = swirl_host::scenario::read_file(path)
                .map_err(|e| CliError::bad_input(e.to_string()))?;
            let table = parse_table(&text)
                .map_err(|e| CliError::bad_input(format!("{}: {e}", path.display())))?;
            let stem = path
                .file_stem()
                .map_or("sweep".into(), |s| s.to_string_lossy().into_owned());
            (table, stem)
        }
        (None, Some(name)) => {
            let s = Scenario::preset(name).ok_or_else(|| {
                CliError::bad_input(format!(
                    "unknown preset `{name}` (list them: swirl presets)"
                ))
            })?;
            (s.to_table(), name.clone())
        }
        (None, None) => return Err(CliError::bad_input("give a scenario FILE or --preset NAME")),
    };
    let FileSweep {
        mut axes,
        seeds: file_seeds,
        fields: file_fields,
    } = match table.remove("sweep") {
        None => FileSweep::default(),
        Some(Value::Table(t)) => file::read(&t)?,
        Some(_) => return Err(CliError::bad_input("`sweep` must be a table ([sweep])")),
    };
    for spec in &args.grid {
        let a = Axis::parse(spec)?;
        match axes.iter_mut().find(|b| b.key == a.key) {
            Some(b) => *b = a,
            None => axes.push(a),
        }
    }
    for s in &args.set {
        apply_override(&mut table, s)?;
    }
    if let Some(p) = args.periods {
        Override::float("periods", p).apply(&mut table)?;
    }
    let base = Scenario::from_table(table)?;
    let seeds = args.seeds.or(file_seeds).unwrap_or(1);
    if seeds == 0 {
        return Err(CliError::bad_input("--seeds must be at least 1"));
    }
    let fields = match (args.fields_every, file_fields) {
        (Some(every), f) => Some(Request {
            every: every.into(),
            width: args.fields_width.or(f.and_then(|f| f.width)),
        }),
        (None, f) => f,
    };
    let def = Definition {
        scenario: base,
        grid: Grid::new(axes)?,
        seeds,
        fields,
    };
    if let Some(a) = def.grid.axes.iter().find(|a| a.key == "seed")
        && seeds > 1
    {
        return Err(CliError::bad_input(format!(
            "sweep `seed` ({} values) or give --seeds, not both",
            a.values.len()
        )));
    }
    Ok((def, stem))
}

/// `swirl sweep`.
pub fn command(args: SweepArgs) -> Result<(), CliError> {
    positive("--periods", args.periods)?;
    let (def, stem) = definition(&args)?;
    def.check()?;
    def.total()?;
    let shard = args.shard.as_deref().map(shard::parse).transpose()?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("out/sweep-{stem}")));
    if shard.is_none() {
        check_target(&out, args.force).map_err(CliError::bad_input)?;
    }
    let indices = shard::indices(shard, def.runs());
    let start = Instant::now();
    let results = run_all(&def, &indices, args.jobs, !args.quiet)
        .map_err(|e| CliError::failure(e.to_string()))?;
    let wall = start.elapsed().as_secs_f64();
    let rate = rate(&results, wall);
    if let Some(k_n) = shard {
        let done = format!(
            "{} in {wall:.1} s ({rate})",
            count(results.len() as f64, "run")
        );
        return shard::write(&out, def, k_n, results, &done);
    }
    let dir = finish(&def, &results, &out, args.force)?;
    println!(
        "sweep: {} x {} = {} in {wall:.1} s ({rate}) -> {}",
        count(def.grid.len() as f64, "point"),
        count(def.seeds as f64, "seed"),
        count(results.len() as f64, "run"),
        dir.display()
    );
    Ok(())
}

/// Runs and bead-steps per second of wall time, for the closing line.
fn rate(results: &[RunResult], wall: f64) -> String {
    let bead_steps: f64 = results.iter().map(|r| r.bead_steps).sum();
    let wall = wall.max(1e-9);
    format!(
        "{:.2} runs/s, {:.2e} bead-steps/s",
        results.len() as f64 / wall,
        bead_steps / wall
    )
}

/// Writes the complete results into `out` (staged): `runs.csv`,
/// `points.csv`, `points.json`, `sweep.toml`, `summary.json`, `plots/`.
/// Everything in it is a function of the results, so a merged sweep is
/// byte for byte the unsharded one.
fn finish(
    def: &Definition,
    results: &[RunResult],
    out: &Path,
    force: bool,
) -> Result<PathBuf, CliError> {
    let fail = |e: String| CliError::failure(format!("cannot write {}: {e}", out.display()));
    let intruders = def.check()?;
    let names = observables(intruders);
    let points = tables::points(def, results, &names);
    let system = def.scenario(0)?.units;
    let staging = Staging::create(out).map_err(|e| match e {
        StagingError::Held(held) => CliError::bad_input(held.to_string()),
        e => fail(e.to_string()),
    })?;
    let write = |file: &str, text: &str| {
        staging
            .write(file, text.as_bytes())
            .map_err(|e| fail(e.to_string()))
    };
    let table = |e: SweepError| fail(e.to_string());
    write(
        "runs.csv",
        &tables::runs_csv(def, results, &names).map_err(table)?,
    )?;
    write(
        "points.csv",
        &tables::points_csv(def, &points, &names).map_err(table)?,
    )?;
    let (runs_units, points_units) = tables::sidecars(def, &names, system);
    write(&sidecar_name("runs.csv"), &runs_units)?;
    write(&sidecar_name("points.csv"), &points_units)?;
    write(
        "points.json",
        &tables::points_json(def, &points, &names, results),
    )?;
    write("sweep.toml", &file::write(def))?;
    let plotted =
        plots::draw(def, &points, &names, system, &staging.path("plots")).map_err(table)?;
    let fields = match &def.fields {
        None => None,
        Some(request) => {
            let dir = staging.path(sweep_fields::files::DIR);
            let profiles = sweep_fields::aggregate::points(def, results);
            let files = sweep_fields::files::write(&dir, def, request, &profiles, results, system)
                .map_err(table)?;
            let plots = sweep_fields::plots::draw(def, &profiles, system, &dir.join("plots"))
                .map_err(table)?;
            let maps = sweep_fields::map::points(def, results);
            let maps =
                sweep_fields::map::write(&dir.join(sweep_fields::map::DIR), def, &maps, system)
                    .map_err(table)?;
            Some(json!({"files": files, "plots": plots, "maps": maps}))
        }
    };
    let failed = results.iter().filter(|r| r.failed.is_some()).count();
    let mut summary = json!({
        "points": def.grid.len(),
        "seeds": def.seeds,
        "runs": results.len(),
        "failed_runs": failed,
        "bead_steps": results.iter().map(|r| r.bead_steps).sum::<f64>(),
        "axes": def.grid.axes.iter().map(|a| json!({
            "key": a.key,
            "values": a.values.iter().map(tables::value).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
        "unit_system": system.name(),
        "observables": names,
        "plots": plotted.as_ref().ok(),
    });
    if let (Some(f), Some(m)) = (fields, summary.as_object_mut()) {
        m.insert("fields".into(), f);
    }
    write(SUMMARY, &format!("{summary:#}\n"))?;
    let dir = staging.commit(force).map_err(|e| fail(e.to_string()))?;
    if let Err(why) = plotted {
        eprintln!("swirl: no plots: {why}");
    }
    if failed > 0 {
        eprintln!(
            "swirl: {} stopped by a step error (listed in points.json; excluded from the means)",
            count(failed as f64, "run")
        );
    }
    Ok(dir)
}

/// `swirl merge DIR... [--out DIR]` for sweep shards.
pub fn merge(args: shard::MergeArgs) -> Result<(), CliError> {
    let (def, results, files) = shard::read_all::<Definition>(&args.dirs)?;
    let out = args
        .out
        .unwrap_or_else(|| PathBuf::from("out/sweep-merged"));
    check_target(&out, args.force).map_err(CliError::bad_input)?;
    let dir = finish(&def, &results, &out, args.force)?;
    println!(
        "sweep: {} from {} merged -> {}",
        count(results.len() as f64, "run"),
        count(files as f64, "shard"),
        dir.display()
    );
    Ok(())
}

impl From<SweepError> for CliError {
    fn from(e: SweepError) -> Self {
        match e {
            SweepError::Run(_) | SweepError::Output(_) => Self::failure(e.to_string()),
            _ => Self::bad_input(e.to_string()),
        }
    }
}
