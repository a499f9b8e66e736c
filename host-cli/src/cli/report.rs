//! The end of a run: the contents of `summary.json`, and the closing
//! report on stdout with the command that runs it longer.

use super::CliError;
use super::run::{Origin, RunArgs};
use crate::run::dump::TRAJECTORY;
use crate::run::output::{self, Summary};
use crate::run::{Sample, Simulation};
use crate::scenario::Scenario;
use std::fmt::Write as _;
use std::path::Path;

/// `summary.json` of a run of `scenario` that ended in `sim` after
/// `samples`, `wall` seconds of stepping.
pub(super) fn summary(
    scenario: &Scenario,
    origin: &Origin,
    sim: &dyn Simulation,
    samples: &[Sample],
    wall: f64,
) -> Result<Summary, CliError> {
    let from = scenario.average_from();
    let means = output::means(samples, from)
        .ok_or_else(|| CliError::failure(format!("no sample after average_from = {from}")))?;
    let resolved = sim.resolved();
    let (first, last) = (samples.first(), samples.last());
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
        ns_per_bead_step: wall * 1e9 / (sim.steps() as f64 * sim.len() as f64),
        samples: samples.len(),
        average_from_s: from,
        r_cm: means.r_cm,
        theta_deg: means.theta_deg,
        theta_resultant: means.theta_resultant,
        w_s: means.w_s,
        e_cm: means.e_cm,
        v_r_mean: means.v_r_mean,
        kinetic_energy: means.kinetic_energy,
        p_intruder: scenario.intruders.iter().map(|b| b.p(d, m)).collect(),
        r_intruder_initial: first.map(|s| s.intruders.clone()).unwrap_or_default(),
        r_intruder_final: last.map(|s| s.intruders.clone()).unwrap_or_default(),
        state_digest: format!("{:016x}", sim.state_digest()),
    })
}

/// The command that runs the same scenario for `periods` periods.
pub(super) fn longer_command(args: &RunArgs, origin: &Origin, periods: f64, out: &Path) -> String {
    let mut cmd = format!("swirl run {}", origin.argument());
    for s in &args.set {
        let _ = write!(cmd, " --set '{s}'");
    }
    if let Some(s) = &args.scalar {
        let _ = write!(cmd, " --scalar {s}");
    }
    if let Some(s) = args.seed {
        let _ = write!(cmd, " --seed {s}");
    }
    if let Some(s) = args.sample_every {
        let _ = write!(cmd, " --sample-every {s}");
    }
    if let Some(p) = args.dump_every {
        let _ = write!(cmd, " --dump-every {p}");
    }
    if let Some(k) = args.checkpoint_every {
        let _ = write!(cmd, " --checkpoint-every {k}");
    }
    let _ = write!(cmd, " --periods {periods} --out {}", out.display());
    cmd
}

/// The closing report of a run; `dumped`: `trajectory.xyz` was written.
pub(super) fn closing_report(
    s: &Summary,
    scenario: &Scenario,
    dir: &Path,
    dumped: bool,
    longer: &str,
) -> String {
    let mut t = String::new();
    let _ = writeln!(
        t,
        "{}: {} beads + {} intruder(s), {}, {} periods = {:.4} time units in {} steps, {:.1} s wall ({:.0} ns/bead-step)",
        s.scenario,
        s.n_beads,
        s.n_intruders,
        s.scalar,
        s.periods,
        s.sim_time_s,
        s.steps,
        s.wall_time_s,
        s.ns_per_bead_step
    );
    let _ = writeln!(
        t,
        "means over t > {:.4}: r_cm = {:.4}, theta = {:.2} deg (resultant {:.3}), w_s = {:.4}, E_CM = {:.4e}, <v_r> = {:.4e}",
        s.average_from_s, s.r_cm, s.theta_deg, s.theta_resultant, s.w_s, s.e_cm, s.v_r_mean
    );
    for (k, b) in scenario.intruders.iter().enumerate() {
        let (r0, r1) = (
            s.r_intruder_initial.get(k).copied().unwrap_or(f64::NAN),
            s.r_intruder_final.get(k).copied().unwrap_or(f64::NAN),
        );
        let _ = writeln!(
            t,
            "intruder {k} (p = {:.3}): distance from the CM {r0:.4} -> {r1:.4}",
            b.p(scenario.bead_radius, scenario.bead_mass)
        );
    }
    let mut files = vec![output::TIMESERIES, output::SUMMARY, output::SCENARIO];
    if dumped {
        files.push(TRAJECTORY);
    }
    let _ = writeln!(t, "outputs: {} ({})", dir.display(), files.join(", "));
    let _ = writeln!(t, "run longer: {longer}");
    t
}
