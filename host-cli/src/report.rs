//! The end of a run: the contents of `summary.json`, and the closing
//! report on stdout (text or `--json`) with the command that runs it
//! longer.

use crate::args::Origin;
use crate::exit::CliError;
use serde::Serialize;
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::run::Simulation;
use swirl_host::run::checkpoint;
use swirl_host::run::dump::TRAJECTORY;
use swirl_host::run::output::{self, MeanSums, Summary};
use swirl_host::scenario::Scenario;
use swirl_host::text::{count, short};
use swirl_host::units::Dim;

/// What a run directory's checkpoints carry into its summary.
pub(super) struct Record {
    /// Seconds of stepping from step `timed_from_step` on.
    pub(super) wall_s: f64,
    /// The step the wall time counts from (0: the whole run).
    pub(super) timed_from_step: u64,
    /// The index of the directory's first sample.
    pub(super) first_sample: u64,
    /// The run's id.
    pub(super) run_id: String,
}

/// `summary.json` of a run of `scenario` that ended in `sim` after
/// the samples summed in `sums`, with its `record`.
pub(super) fn summary(
    scenario: &Scenario,
    origin: &Origin,
    sim: &dyn Simulation,
    sums: &MeanSums,
    record: Record,
) -> Result<Summary, CliError> {
    let Record {
        wall_s: wall,
        timed_from_step,
        first_sample,
        run_id,
    } = record;
    let timed = sim.steps().saturating_sub(timed_from_step);
    let from = scenario.average_from();
    let means = sums
        .means()
        .ok_or_else(|| CliError::failure(format!("no sample after average_from = {from}")))?;
    let resolved = sim.resolved();
    let (d, m) = (scenario.bead_radius, scenario.bead_mass);
    let (preset, file) = origin.preset_and_file();
    Ok(Summary {
        scenario: scenario.name.clone().unwrap_or_else(|| origin.label()),
        preset,
        file,
        n_beads: scenario.n_beads,
        n_intruders: scenario.intruders.len(),
        scalar: sim.scalar_name().to_owned(),
        capacity: sim.capacity(),
        seed: scenario.run.seed,
        k: resolved.stiffness,
        dt: resolved.dt,
        contact_time: resolved.contact_time,
        period_s: scenario.period(),
        periods: scenario.run.periods,
        steps: sim.steps(),
        sim_time_s: sim.time(),
        wall_time_s: wall,
        ns_per_bead_step: wall * 1e9 / (timed as f64 * sim.len() as f64),
        timed_from_step,
        samples: sums.samples,
        first_sample,
        average_from_s: from,
        r_cm: means.r_cm,
        theta_deg: means.theta_deg,
        theta_resultant: means.theta_resultant,
        w_s: means.w_s,
        e_cm: means.e_cm,
        v_r_mean: means.v_r_mean,
        kinetic_energy: means.kinetic_energy,
        p_intruder: scenario.intruders.iter().map(|b| b.p(d, m)).collect(),
        r_intruder_initial: sums.first_intruders.clone(),
        r_intruder_final: sums.last_intruders.clone(),
        state_digest: format!("{:016x}", sim.state_digest()),
        run_id,
    })
}

/// The command that extends the run in `dir` to `periods` periods, the
/// way this one was started ([`invocation`]).
pub(super) fn longer_command(dir: &Path, periods: f64) -> String {
    let dir = quoted(&dir.display().to_string());
    format!("{} run --resume {dir} --periods {periods}", invocation())
}

/// How this process was started: `cargo run [--release] -p PACKAGE --`
/// under `cargo run` (cargo sets `CARGO_PKG_NAME` for the program it runs
/// from its `target` directory), else the program as typed (`swirl`,
/// `./target/release/swirl`).
pub(super) fn invocation() -> String {
    let exe = std::env::current_exe().unwrap_or_default();
    let in_target = exe.ancestors().any(|a| a.ends_with("target"));
    match std::env::var("CARGO_PKG_NAME") {
        Ok(package) if !package.is_empty() && in_target => {
            let release = exe.parent().is_some_and(|p| p.ends_with("release"));
            let profile = if release { " --release" } else { "" };
            format!("cargo run{profile} -p {package} --")
        }
        _ => std::env::args()
            .next()
            .map_or_else(|| "swirl".to_owned(), |a| quoted(&a)),
    }
}

/// `text` as one shell word (single-quoted if it needs it).
fn quoted(text: &str) -> String {
    let plain = |c: char| c.is_ascii_alphanumeric() || "-_./=:+,@%".contains(c);
    if !text.is_empty() && text.chars().all(plain) {
        text.to_owned()
    } else {
        format!("'{}'", text.replace('\'', "'\\''"))
    }
}

/// The files of a run directory; `dumped`: `trajectory.xyz` was
/// written; `fields`: the `fields/` files written.
fn files(dumped: bool, fields: &[String]) -> Vec<String> {
    let mut files: Vec<String> = [
        output::TIMESERIES,
        swirl_host::units::TIMESERIES_UNITS,
        output::SUMMARY,
        output::SCENARIO,
        checkpoint::FILE,
    ]
    .map(str::to_owned)
    .to_vec();
    if dumped {
        files.push(TRAJECTORY.to_owned());
    }
    files.extend(fields.iter().cloned());
    files
}

/// The closing report as one JSON object: `summary.json`'s fields, then
/// `directory`, `files` and `run_longer`.
pub(super) fn json_report(
    s: &Summary,
    dir: &Path,
    dumped: bool,
    fields: &[String],
    longer: &str,
) -> Result<String, CliError> {
    #[derive(Serialize)]
    struct Report<'a> {
        #[serde(flatten)]
        summary: &'a Summary,
        directory: String,
        files: Vec<String>,
        run_longer: &'a str,
    }
    let report = Report {
        summary: s,
        directory: dir.display().to_string(),
        files: files(dumped, fields),
        run_longer: longer,
    };
    serde_json::to_string(&report)
        .map(|j| format!("{j}\n"))
        .map_err(|e| CliError::failure(format!("cannot encode the report: {e}")))
}

/// The closing report of a run; `dumped`: `trajectory.xyz` was written,
/// `fields`: the `fields/` files written.
pub(super) fn closing_report(
    s: &Summary,
    scenario: &Scenario,
    dir: &Path,
    dumped: bool,
    fields: &[String],
    longer: &str,
) -> String {
    let mut t = String::new();
    let timed = match s.timed_from_step {
        0 => String::new(),
        from => format!(
            " of steps {from} to {} only (the stepping before step {from} was not timed)",
            s.steps
        ),
    };
    let _ = writeln!(
        t,
        "{}: {} + {}, {}, {} = {} s in {}, {:.1} s wall{timed} ({:.0} ns/bead-step)",
        s.scenario,
        count(s.n_beads as f64, "bead"),
        count(s.n_intruders as f64, "intruder"),
        s.scalar,
        count(s.periods, "period"),
        short(s.sim_time_s),
        count(s.steps as f64, "step"),
        s.wall_time_s,
        s.ns_per_bead_step
    );
    let _ = writeln!(
        t,
        "means over t > {} s: r_cm = {} {length}, theta = {} deg (resultant {}), w_s = {} rad/s, E_CM = {} {energy}, <v_r> = {} {velocity}",
        short(s.average_from_s),
        short(s.r_cm),
        short(s.theta_deg),
        short(s.theta_resultant),
        short(s.w_s),
        short(s.e_cm),
        short(s.v_r_mean),
        length = scenario.units.unit(Dim::Length),
        energy = scenario.units.unit(Dim::Energy),
        velocity = scenario.units.unit(Dim::Velocity),
    );
    for (k, b) in scenario.intruders.iter().enumerate() {
        let (r0, r1) = (
            s.r_intruder_initial.get(k).copied().unwrap_or(f64::NAN),
            s.r_intruder_final.get(k).copied().unwrap_or(f64::NAN),
        );
        let _ = writeln!(
            t,
            "intruder {k} (p = {:.3}): distance from the CM {} -> {} {}",
            b.p(scenario.bead_radius, scenario.bead_mass),
            short(r0),
            short(r1),
            scenario.units.unit(Dim::Length)
        );
    }
    let _ = writeln!(
        t,
        "outputs: {} ({})",
        dir.display(),
        files(dumped, fields).join(", ")
    );
    let _ = writeln!(t, "run longer: {longer}");
    t
}
