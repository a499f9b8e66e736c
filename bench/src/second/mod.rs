//! `swirl-bench second-opinion SCENARIO --seeds K`: the scenario run in
//! swirl and in LAMMPS from the same placed beads, seed by seed, and the
//! ensemble comparison of `r_cm`, `theta`, `w_s`, `E_CM` and the intruder's
//! drift, final distance and time to the rim, with Welch's 95 % intervals
//! and a verdict. The LAMMPS model (`deck.rs`) covers intruders, wall
//! friction on and off and bottom friction.

mod deck;
mod ensemble;

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;
use swirl_host::run::{Simulation, build};
use swirl_host::scenario::presets::preset;
use swirl_host::scenario::{ScalarKind, Scenario};
use swirl_kernel::BeadState;

/// `swirl-bench second-opinion`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A scenario TOML file or a preset name (`swirl run --preset` names).
    scenario: String,
    /// Seeds (independent placements) per code.
    #[arg(long, default_value_t = 4)]
    seeds: u64,
    /// First seed.
    #[arg(long, default_value_t = 1)]
    first_seed: u64,
    /// Run length in drive periods [default: the scenario's].
    #[arg(long)]
    periods: Option<f64>,
    /// swirl's scalar (`f32`, `f64`, `fixed`) [default: f64, as LAMMPS].
    #[arg(long, default_value = "f64")]
    scalar: String,
    /// Directory for the decks, data files and dumps [default: a fresh one
    /// under the system's temporary directory, removed at the end].
    #[arg(long)]
    scratch: Option<PathBuf>,
    /// `lmp` to run.
    #[arg(long, default_value = "lmp")]
    lmp: PathBuf,
}

/// How to get LAMMPS where `lmp` is missing.
const INSTALL: &str = "LAMMPS (`lmp`) not found: install it (Debian/Ubuntu: apt-get install lammps; conda: conda install -c conda-forge lammps; or build it from https://www.lammps.org with the GRANULAR package) or pass --lmp PATH";

fn load(name: &str) -> Result<Scenario, String> {
    if let Some(s) = preset(name) {
        return Ok(s);
    }
    let text = fs::read_to_string(name)
        .map_err(|e| format!("scenario: `{name}` is neither a preset nor a readable file: {e}"))?;
    Scenario::from_toml_str(&text).map_err(|e| format!("scenario {name}: {e}"))
}

/// The samples of one swirl run of `seed`, every `every` steps to `steps`,
/// and the placed beads it started from.
fn swirl_run(
    s: &Scenario,
    seed: u64,
    scalar: ScalarKind,
    steps: u64,
    every: u64,
) -> Result<(Vec<ensemble::Point>, Vec<BeadState>), String> {
    let mut sim = build(s, seed, scalar).map_err(|e| e.to_string())?;
    let beads = |sim: &dyn Simulation| (0..sim.len()).filter_map(|i| sim.bead(i)).collect();
    let start: Vec<BeadState> = beads(sim.as_ref());
    let omega = s.frequency.omega();
    let mut points = vec![ensemble::observe(0.0, omega, &start)];
    let mut done = 0;
    while done < steps {
        let k = every.min(steps - done);
        sim.run_steps(k)
            .map_err(|e| format!("swirl, seed {seed}: {e}"))?;
        done += k;
        if done % every == 0 {
            points.push(ensemble::observe(sim.time(), omega, &beads(sim.as_ref())));
        }
    }
    Ok((points, start))
}

/// The samples of the LAMMPS run of the same model from `start`.
fn lammps_run(
    args: &Args,
    dir: &Path,
    s: &Scenario,
    seed: u64,
    start: &[BeadState],
    steps: u64,
    every: u64,
) -> Result<Vec<ensemble::Point>, String> {
    let (data, dump, input) = (
        format!("seed{seed}.data"),
        format!("seed{seed}.dump"),
        dir.join(format!("seed{seed}.in")),
    );
    let write = |p: PathBuf, text: String| {
        fs::write(&p, text).map_err(|e| format!("cannot write {}: {e}", p.display()))
    };
    write(dir.join(&data), deck::data(s, start))?;
    write(
        input.clone(),
        deck::deck(s, start, steps, every, &data, &dump)?,
    )?;
    let out = Command::new(&args.lmp)
        .arg("-in")
        .arg(&input)
        .args(["-log", "none", "-nocite", "-screen", "none"])
        .env("OMP_NUM_THREADS", "1")
        .current_dir(dir)
        .output()
        .map_err(|e| match e.kind() {
            std::io::ErrorKind::NotFound => INSTALL.to_string(),
            _ => format!("cannot run {}: {e}", args.lmp.display()),
        })?;
    if !out.status.success() {
        return Err(format!(
            "lmp failed on {} ({}): {}",
            input.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    let text = fs::read_to_string(dir.join(&dump)).map_err(|e| format!("lammps dump: {e}"))?;
    let frames = deck::read_frames(&text, start)?;
    let dt = s.resolved().map_err(|e| e.to_string())?.dt;
    let omega = s.frequency.omega();
    Ok(frames
        .iter()
        .enumerate()
        .map(|(i, f)| ensemble::observe(i as f64 * every as f64 * dt, omega, f))
        .collect())
}

/// Runs the comparison and prints its table; `Err` on bad input or a
/// failed run.
pub fn main(args: &Args) -> Result<(), String> {
    let mut s = load(&args.scenario)?;
    if let Some(p) = args.periods {
        s.run.periods = p;
    }
    if args.seeds < 2 {
        return Err("--seeds: at least 2 for an interval".into());
    }
    let scalar = match args.scalar.as_str() {
        "f32" => ScalarKind::F32,
        "f64" => ScalarKind::F64,
        "fixed" => ScalarKind::Fixed,
        other => return Err(format!("--scalar: `{other}` (expected f32, f64 or fixed)")),
    };
    let dt = s.resolved().map_err(|e| e.to_string())?.dt;
    let steps = (s.run.periods * s.period() / dt).round() as u64;
    let every = ((s.run.sample_every * s.period() / dt).round() as u64).max(1);
    let (dir, temporary) = match &args.scratch {
        Some(d) => (d.clone(), false),
        None => (
            std::env::temp_dir().join(format!("swirl-second-opinion-{}", std::process::id())),
            true,
        ),
    };
    fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let from = s.average_from();
    let (mut a, mut b) = (Vec::new(), Vec::new());
    let result = (|| {
        for seed in args.first_seed..args.first_seed + args.seeds {
            eprintln!("seed {seed}: swirl ...");
            let (points, start) = swirl_run(&s, seed, scalar, steps, every)?;
            a.push(ensemble::summary(&points, from));
            eprintln!("seed {seed}: LAMMPS ...");
            let points = lammps_run(args, &dir, &s, seed, &start, steps, every)?;
            b.push(ensemble::summary(&points, from));
        }
        Ok::<(), String>(())
    })();
    if temporary {
        let _ = fs::remove_dir_all(&dir);
    }
    result?;
    let (table, agree) = ensemble::compare(&a, &b);
    println!(
        "second opinion: {} beads, {} periods ({steps} steps of {dt:.3e} s), means from t = {from:.3} s, {} seeds per code, swirl {} against LAMMPS\n\n{table}\nverdict: {}",
        s.total_beads(),
        s.run.periods,
        args.seeds,
        args.scalar,
        if agree {
            "agree (every 95 % Welch interval of the difference contains zero)"
        } else {
            "differ (at least one 95 % Welch interval excludes zero)"
        }
    );
    Ok(())
}
