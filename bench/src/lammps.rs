//! The LAMMPS side: the same system as a LAMMPS input (template
//! `bench/lammps/swirl.in`), a data file with swirl's placed beads, one
//! pinned `lmp` run, and what its log says.
//!
//! Mapping of the kernel's contact law (docs/physics.md §1) onto LAMMPS's
//! `gran/hooke` (`F_n = k_n xi - m_eff gamma_n v_n`, `m_eff` the reduced
//! mass for a pair and the bead mass against a wall): the same `k`, and
//! `gamma_n = gamma / m_eff = c(eps) sqrt(k / m_eff)`, so bead-bead and
//! bead-wall need different `gamma_n`.

use crate::cases::Case;
use crate::pin::{Pinning, run_captured};
use std::fs;
use std::path::{Path, PathBuf};
use swirl_kernel::params::damping_factor;

/// The input template.
const TEMPLATE: &str = include_str!("../lammps/swirl.in");

/// How LAMMPS applies the drive's body force (both give the same
/// trajectory to round-off).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, clap::ValueEnum)]
pub enum Drive {
    /// `fix addforce` with equal-style variables.
    Addforce,
    /// `fix gravity` along a variable unit vector (cheaper in LAMMPS).
    Gravity,
}

impl Drive {
    /// Both decks, in run order.
    pub const ALL: [Drive; 2] = [Drive::Addforce, Drive::Gravity];

    /// File name and text of the included drive file.
    fn file(self) -> (&'static str, &'static str) {
        match self {
            Drive::Addforce => (
                "drive-addforce.in",
                include_str!("../lammps/drive-addforce.in"),
            ),
            Drive::Gravity => (
                "drive-gravity.in",
                include_str!("../lammps/drive-gravity.in"),
            ),
        }
    }

    /// The fix that applies it.
    pub fn fix(self) -> &'static str {
        match self {
            Drive::Addforce => "addforce",
            Drive::Gravity => "gravity",
        }
    }
}

/// The numbers LAMMPS needs, CGS.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Constants {
    /// Bead mass `m`.
    pub mass: f64,
    /// Bead diameter `2 d`.
    pub diameter: f64,
    /// Normal stiffness `k` (`Resolved::stiffness`).
    pub kn: f64,
    /// Bead-bead `gamma_n` (1/s).
    pub gn_pair: f64,
    /// Bead-wall `gamma_n` (1/s).
    pub gn_wall: f64,
    /// Time step.
    pub dt: f64,
}

impl Constants {
    /// Derives the constants from the case's validated parameters.
    pub fn of(case: &Case) -> Result<Self, String> {
        let r = case
            .params
            .validate()
            .map_err(|e| format!("{}: {e}", case.name))?;
        let p = r.params;
        let c = damping_factor(p.eps);
        let (m, k) = (p.bead_mass, r.stiffness);
        // gamma = c sqrt(m_eff k), gamma_n = gamma / m_eff.
        let gamma_n = |m_eff: f64| c * (k / m_eff).sqrt();
        Ok(Self {
            mass: m,
            diameter: 2.0 * p.bead_radius,
            kn: k,
            gn_pair: gamma_n(0.5 * m),
            gn_wall: gamma_n(m),
            dt: r.dt,
        })
    }
}

/// `lmp` on `PATH`, if any.
pub fn find_lmp() -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|dir| dir.join("lmp"))
        .find(|p| p.is_file())
}

/// Writes a LAMMPS data file (`atom_style sphere`) with beads in the
/// `[x, y, vx, vy]` rows of `state` (CGS, plate frame), in a box one bead
/// diameter wider than the plate.
pub fn write_data(path: &Path, case: &Case, state: &[[f64; 4]]) -> Result<(), String> {
    let c = Constants::of(case)?;
    let half = case.params.plate_radius + c.diameter;
    let n = state.len();
    let mut text = format!(
        "swirl-bench: {} ({n} beads)\n\n{n} atoms\n1 atom types\n\n\
         {lo} {half} xlo xhi\n{lo} {half} ylo yhi\n-0.5 0.5 zlo zhi\n\n\
         Atoms # sphere\n\n",
        case.name,
        lo = -half,
    );
    for (i, s) in state.iter().enumerate() {
        // id type diameter density x y z; the mass is set afterwards.
        text.push_str(&format!(
            "{} 1 {} 1.0 {} {} 0.0\n",
            i + 1,
            c.diameter,
            s[0],
            s[1]
        ));
    }
    text.push_str("\nVelocities\n\n");
    for (i, s) in state.iter().enumerate() {
        // id vx vy vz wx wy wz
        text.push_str(&format!("{} {} {} 0.0 0.0 0.0 0.0\n", i + 1, s[2], s[3]));
    }
    fs::write(path, text).map_err(|e| format!("lammps data: cannot write {}: {e}", path.display()))
}

/// One section of LAMMPS's timing breakdown.
#[derive(Clone, Debug, PartialEq)]
pub struct Section {
    /// `Pair`, `Neigh`, `Comm`, `Output`, `Modify`, `Other`.
    pub name: String,
    /// Share of the loop time (%).
    pub percent: f64,
}

/// What one LAMMPS run reports about its timed `run`.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// Loop time of the timed run (wall, s).
    pub seconds: f64,
    /// On-CPU time of the timed run: loop time times LAMMPS's `% CPU use`
    /// (its `getrusage` CPU time over the loop's wall time).
    pub cpu_seconds: f64,
    /// Kinetic energy at its end (erg).
    pub kinetic_energy: f64,
    /// `|r_cm|` at its end (cm).
    pub r_cm: f64,
    /// Where the loop time went.
    pub sections: Vec<Section>,
    /// Neighbour list builds during the timed run.
    pub neighbor_builds: u64,
}

/// Everything for one `lmp` invocation.
pub struct Job<'a> {
    /// The `lmp` binary.
    pub lmp: &'a Path,
    /// How to pin it.
    pub pinning: Pinning,
    /// Scratch directory (input, data and dump files).
    pub dir: &'a Path,
    /// The system.
    pub case: &'a Case,
    /// Untimed steps.
    pub warmup: u64,
    /// Timed steps.
    pub steps: u64,
    /// Neighbour skin (cm).
    pub skin: f64,
    /// How the drive is applied.
    pub drive: Drive,
    /// The data file to start from.
    pub data: &'a Path,
    /// Tells the dumps of several jobs on one case apart.
    pub tag: &'a str,
}

impl Job<'_> {
    /// Path of the final-state dump the job writes.
    pub fn dump_path(&self) -> PathBuf {
        self.dir.join(format!(
            "{}.{}.lammps-{}.dump",
            self.case.name,
            self.tag,
            self.drive.fix()
        ))
    }

    /// Runs `lmp` on core 0 and parses its output. The data file must exist.
    pub fn run(&self) -> Result<Outcome, String> {
        let input = self.dir.join("swirl.in");
        fs::write(&input, TEMPLATE).map_err(|e| format!("lammps input: cannot write: {e}"))?;
        let (drive_name, drive_text) = self.drive.file();
        let drive = self.dir.join(drive_name);
        fs::write(&drive, drive_text).map_err(|e| format!("lammps input: cannot write: {e}"))?;
        let c = Constants::of(self.case)?;
        let p = &self.case.params;
        let vars: [(&str, String); 16] = [
            ("data", self.data.display().to_string()),
            ("drive", drive.display().to_string()),
            ("dump", self.dump_path().display().to_string()),
            ("mass", c.mass.to_string()),
            ("kn", c.kn.to_string()),
            ("gn_pair", c.gn_pair.to_string()),
            ("gn_wall", c.gn_wall.to_string()),
            ("mu_k", p.mu_k.to_string()),
            ("mu_c", p.mu_c.to_string()),
            ("radius", p.plate_radius.to_string()),
            ("accel", (p.amplitude * p.omega * p.omega).to_string()),
            ("omega", p.omega.to_string()),
            ("dt", c.dt.to_string()),
            ("skin", self.skin.to_string()),
            ("warmup", self.warmup.to_string()),
            ("steps", self.steps.to_string()),
        ];
        let mut cmd = self.pinning.command("0", self.lmp);
        cmd.arg("-in").arg(&input).args(["-log", "none", "-nocite"]);
        for (name, value) in &vars {
            cmd.arg("-var").arg(name).arg(value);
        }
        cmd.env("OMP_NUM_THREADS", "1").current_dir(self.dir);
        let out = run_captured(cmd, "lmp")?;
        parse(&out, self.steps)
    }
}

/// Parses the output of the last `run` in a LAMMPS screen log.
pub fn parse(out: &str, steps: u64) -> Result<Outcome, String> {
    let lines: Vec<&str> = out.lines().collect();
    let loop_at = lines
        .iter()
        .rposition(|l| l.starts_with("Loop time of"))
        .ok_or("lmp: no `Loop time` line in its output")?;
    let loop_line = lines.get(loop_at).copied().unwrap_or_default();
    let words: Vec<&str> = loop_line.split_whitespace().collect();
    let seconds: f64 = words
        .get(3)
        .and_then(|w| w.parse().ok())
        .ok_or("lmp: unreadable `Loop time` line")?;
    let ran: u64 = words
        .iter()
        .position(|&w| w == "for")
        .and_then(|i| words.get(i + 1))
        .and_then(|w| w.parse().ok())
        .ok_or("lmp: unreadable step count in `Loop time` line")?;
    if ran != steps {
        return Err(format!("lmp: ran {ran} steps, expected {steps}"));
    }
    // The last thermo line before `Loop time`: step ke rcm.
    let thermo: Vec<f64> = lines
        .get(..loop_at)
        .and_then(|before| before.last())
        .map(|l| {
            l.split_whitespace()
                .filter_map(|w| w.parse().ok())
                .collect()
        })
        .unwrap_or_default();
    let (Some(&ke), Some(&rcm)) = (thermo.get(1), thermo.get(2)) else {
        return Err("lmp: no thermo line before `Loop time`".into());
    };
    let after = lines.get(loop_at..).unwrap_or_default();
    let cpu_percent: f64 = after
        .iter()
        .find_map(|l| {
            l.split_once("% CPU use")
                .map(|(pct, _)| pct.trim().parse().ok())
        })
        .flatten()
        .ok_or("lmp: no `% CPU use` line after `Loop time`")?;
    let sections = after
        .iter()
        .skip_while(|l| !l.starts_with("Section |"))
        .skip(2)
        .take_while(|l| l.contains('|'))
        .filter_map(|l| {
            let cols: Vec<&str> = l.split('|').map(str::trim).collect();
            Some(Section {
                name: cols.first()?.to_string(),
                percent: cols.last()?.parse().ok()?,
            })
        })
        .collect();
    let neighbor_builds = after
        .iter()
        .find_map(|l| l.strip_prefix("Neighbor list builds = "))
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or(0);
    Ok(Outcome {
        seconds,
        cpu_seconds: seconds * cpu_percent / 100.0,
        kinetic_energy: ke,
        r_cm: rcm,
        sections,
        neighbor_builds,
    })
}

/// Reads a `write_dump ... custom id x y vx vy` file into `[x, y, vx, vy]`
/// per atom, in id order.
pub fn read_dump(path: &Path) -> Result<Vec<[f64; 4]>, String> {
    let text = fs::read_to_string(path)
        .map_err(|e| format!("lammps dump: cannot read {}: {e}", path.display()))?;
    let mut rows: Vec<(u64, [f64; 4])> = text
        .lines()
        .skip_while(|l| !l.starts_with("ITEM: ATOMS"))
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l
                .split_whitespace()
                .filter_map(|w| w.parse().ok())
                .collect();
            match v.as_slice() {
                [id, x, y, vx, vy] => Ok((*id as u64, [*x, *y, *vx, *vy])),
                _ => Err(format!("lammps dump: bad line `{l}`")),
            }
        })
        .collect::<Result<_, _>>()?;
    rows.sort_by_key(|r| r.0);
    Ok(rows.into_iter().map(|r| r.1).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    const LOG: &str = "\
Step c_ke v_rcm
       0   1.5   0.25
     100   2.5   0.125
Loop time of 0.5 on 1 procs for 100 steps with 375 atoms

Performance: 1.0 tau/day, 200.0 timesteps/s
80.0% CPU use with 1 MPI tasks x 1 OpenMP threads

MPI task timing breakdown:
Section |  min time  |  avg time  |  max time  |%varavg| %total
---------------------------------------------------------------
Pair    | 0.3        | 0.3        | 0.3        |   0.0 | 60.00
Neigh   | 0.1        | 0.1        | 0.1        |   0.0 | 20.00
Modify  | 0.1        | 0.1        | 0.1        |   0.0 | 20.00

Nlocal:            375 ave         375 max         375 min
Neighbor list builds = 7
Dangerous builds = 0
";

    #[test]
    fn parses_loop_time_thermo_and_breakdown() {
        let o = parse(LOG, 100).unwrap();
        assert_eq!(o.seconds, 0.5);
        assert_eq!(o.cpu_seconds, 0.4);
        assert_eq!((o.kinetic_energy, o.r_cm), (2.5, 0.125));
        assert_eq!(o.sections.len(), 3);
        assert_eq!(o.sections[0].name, "Pair");
        assert_eq!(o.sections[0].percent, 60.0);
        assert_eq!(o.neighbor_builds, 7);
        assert!(parse(LOG, 200).unwrap_err().contains("expected 200"));
    }

    #[test]
    fn damping_per_unit_mass_follows_the_reduced_mass() {
        let c = Constants::of(&Case::swirl375()).unwrap();
        // gamma_n ∝ 1/sqrt(m_eff): the pair (m/2) is sqrt 2 above the wall (m).
        assert!((c.gn_pair / c.gn_wall - 2f64.sqrt()).abs() < 1e-12);
        // m_eff gamma_n = c(eps) sqrt(m_eff k) (docs/physics.md §1).
        let r = Case::swirl375().params.validate().unwrap();
        let want = damping_factor(0.96) * (0.39 * r.stiffness).sqrt();
        assert!((0.39 * c.gn_wall / want - 1.0).abs() < 1e-12);
    }
}
