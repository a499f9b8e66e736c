//! `swirl validate (FILE | --preset NAME) [--scalar f64|f32|fixed]
//! [--quick] [--json FILE] [--seeds K] [--resolve REL [--max-seeds K]]
//! [--plot FILE.svg]`: exit 0 when every check
//! passes, 1 when any fails, 2 on bad input.

use crate::exit::CliError;
use clap::Args;
use std::path::{Path, PathBuf};
use swirl_host::scenario::{ScalarKind, Scenario, apply_override, parse_table};
use swirl_host::validate::{Options, divergence_curves, plot, validate};

/// `swirl validate` arguments.
#[derive(Args, Debug, Clone)]
pub struct ValidateArgs {
    /// Scenario TOML file.
    #[arg(required_unless_present = "preset", conflicts_with = "preset")]
    pub file: Option<PathBuf>,
    /// Validate on a built-in scenario (list them: swirl presets).
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// Override a scenario key (as in `swirl run`). Repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Kernel scalar type to validate.
    #[arg(long, value_parser = ["f32", "f64", "fixed"], default_value = "f64")]
    pub scalar: String,
    /// CI length: ensembles of 2 periods (means over the second) and a
    /// shorter horizon.
    #[arg(long)]
    pub quick: bool,
    /// Seeds per ensemble (kernel and reference each).
    #[arg(long, value_name = "K", default_value_t = 8)]
    pub seeds: usize,
    /// Random configurations of the force check.
    #[arg(long, value_name = "C", default_value_t = 1000)]
    pub configurations: usize,
    /// Size the ensembles (from a pilot of --seeds) so that the statistics
    /// check detects a relative difference REL in w_s, theta and E_CM (at
    /// 99 %, with 80 % power); adds a `resolution` check per observable.
    #[arg(long, value_name = "REL")]
    pub resolve: Option<f64>,
    /// With --resolve: the largest ensemble it may grow to (each seed is
    /// one kernel and one reference run); if that is not enough, the
    /// `resolution` checks fail.
    #[arg(long, value_name = "K", default_value_t = swirl_host::validate::MAX_RESOLVE_SEEDS)]
    pub max_seeds: usize,
    /// Write the whole report as JSON to FILE.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Also run the short horizon in f64 and f32 and plot both divergence
    /// curves into FILE (SVG).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
}

fn scenario(args: &ValidateArgs) -> Result<Scenario, CliError> {
    let mut table = match (&args.preset, &args.file) {
        (Some(name), _) => Scenario::preset(name)
            .ok_or_else(|| {
                CliError::bad_input(format!("unknown preset `{name}` (see: swirl presets)"))
            })?
            .to_table(),
        (None, Some(path)) => parse_table(
            &swirl_host::scenario::read_file(path)
                .map_err(|e| CliError::bad_input(e.to_string()))?,
        )?,
        (None, None) => return Err(CliError::bad_input("give a scenario FILE or --preset NAME")),
    };
    for s in &args.set {
        apply_override(&mut table, s)?;
    }
    Ok(Scenario::from_table(table)?)
}

/// Writes `text` to `path` through a temporary file in the same folder, so
/// that no half-written file is left behind.
fn write_whole(path: &Path, text: &str) -> Result<(), CliError> {
    let tmp = path.with_extension("partial");
    let fail =
        |e: std::io::Error| CliError::bad_input(format!("cannot write {}: {e}", path.display()));
    std::fs::write(&tmp, text).map_err(fail)?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        fail(e)
    })
}

/// Runs the checks, prints them, writes the JSON and the plot if asked.
pub fn command(args: ValidateArgs) -> Result<(), CliError> {
    let scenario = scenario(&args)?;
    if let Some(rel) = args.resolve
        && (rel.is_nan() || rel <= 0.0 || rel >= 1.0)
    {
        return Err(CliError::bad_input(format!(
            "--resolve: a relative difference in (0, 1), got {rel}"
        )));
    }
    let scalar = match args.scalar.as_str() {
        "f32" => ScalarKind::F32,
        "fixed" => ScalarKind::Fixed,
        _ => ScalarKind::F64,
    };
    let opts = Options {
        seeds: args.seeds,
        configurations: args.configurations,
        progress: !args.quiet,
        resolve: args.resolve,
        max_seeds: args.max_seeds,
        ..if args.quick {
            Options::quick()
        } else {
            Options::full()
        }
    };
    let report = validate(&scenario, scalar, &opts)?;
    print!("{}", report.text());
    if let Some(path) = &args.json {
        let text = serde_json::to_string_pretty(&report)
            .map_err(|e| CliError::failure(format!("cannot encode the report: {e}")))?;
        write_whole(path, &text)?;
    }
    if let Some(path) = &args.plot {
        let curves = divergence_curves(&scenario, &opts)?;
        let title = report.scenario.clone();
        let tmp = path.with_extension("partial.svg");
        plot::divergence_svg(&tmp, &title, &curves)
            .map_err(|e| CliError::bad_input(e.to_string()))?;
        std::fs::rename(&tmp, path)
            .map_err(|e| CliError::bad_input(format!("cannot write {}: {e}", path.display())))?;
    }
    if report.passed() {
        Ok(())
    } else {
        Err(CliError::failure(
            "validation failed (see the FAIL lines above)",
        ))
    }
}
