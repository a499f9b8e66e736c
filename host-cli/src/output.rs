//! Run outputs: `timeseries.csv`, `summary.json` and the `scenario.toml`
//! that was run, written into a staging directory beside the target and
//! renamed into place at the end, so a failed run leaves no half-written
//! output directory.

use crate::mean::{circular_time_mean_deg, time_mean};
use crate::run::Sample;
use serde::Serialize;
use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use swirl_kernel::Observables;

/// The time-series file name.
pub const TIMESERIES: &str = "timeseries.csv";
/// The summary file name.
pub const SUMMARY: &str = "summary.json";
/// The scenario file name (the scenario as run, overrides applied).
pub const SCENARIO: &str = "scenario.toml";

/// The columns of `timeseries.csv` for `intruders` intruders.
///
/// ```
/// let h = swirl_host::output::csv_columns(1);
/// assert_eq!(h.first().map(String::as_str), Some("time"));
/// assert_eq!(h.last().map(String::as_str), Some("r_intruder_0"));
/// ```
pub fn csv_columns(intruders: usize) -> Vec<String> {
    let fixed = [
        "time",
        "cm_x",
        "cm_y",
        "r_cm",
        "theta_deg",
        "w_s",
        "e_cm",
        "v_r",
        "kinetic_energy",
    ];
    fixed
        .iter()
        .map(|s| (*s).to_owned())
        .chain((0..intruders).map(|k| format!("r_intruder_{k}")))
        .collect()
}

/// `v` in its shortest round-trip form, in exponent notation when it is
/// tiny or huge (`1.5e-31`, not 31 zeros).
///
/// ```
/// use swirl_host::output::number;
/// assert_eq!(number(0.25), "0.25");
/// assert_eq!(number(-2.5e-31), "-2.5e-31");
/// assert_eq!(number(0.0), "0");
/// ```
pub fn number(v: f64) -> String {
    let a = v.abs();
    if a != 0.0 && !(1e-4..1e15).contains(&a) {
        format!("{v:e}")
    } else {
        v.to_string()
    }
}

/// The observables every table starts with, in [`csv_columns`]' order:
/// time, CM position, `r_cm`, `theta`, `w_s`, `E_CM`, `<v_r>`.
pub fn observable_row(o: &Observables) -> [f64; 8] {
    [
        o.time,
        o.cm[0],
        o.cm[1],
        o.r_cm,
        o.theta_deg,
        o.spin,
        o.e_cm,
        o.v_r_mean,
    ]
}

/// Writes the samples as CSV (header line, then one row per sample; full
/// `f64` precision, shortest round-trip form, see [`number`]).
pub fn write_timeseries(
    out: &mut impl Write,
    samples: &[Sample],
    intruders: usize,
) -> io::Result<()> {
    writeln!(out, "{}", csv_columns(intruders).join(","))?;
    for s in samples {
        let mut row = observable_row(&s.obs).map(number).to_vec();
        row.push(number(s.obs.kinetic_energy));
        row.extend(s.intruders.iter().copied().map(number));
        writeln!(out, "{}", row.join(","))?;
    }
    Ok(())
}

/// Time means over `(from, end]` of a run's samples.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Means {
    /// `r_cm`.
    pub r_cm: f64,
    /// Circular mean of `theta` (degrees).
    pub theta_deg: f64,
    /// Length of the mean of `e^{i theta}` (1: steady phase lag).
    pub theta_resultant: f64,
    /// `w_s`.
    pub w_s: f64,
    /// `E_CM`.
    pub e_cm: f64,
    /// `<v_r>`.
    pub v_r_mean: f64,
    /// Total kinetic energy.
    pub kinetic_energy: f64,
}

/// The means of the samples after `from`; `None` if no sample lies after
/// it.
pub fn means(samples: &[Sample], from: f64) -> Option<Means> {
    let times: Vec<f64> = samples.iter().map(|s| s.obs.time).collect();
    let series = |f: fn(&Sample) -> f64| {
        let v: Vec<f64> = samples.iter().map(f).collect();
        time_mean(&times, &v, from)
    };
    let theta: Vec<f64> = samples.iter().map(|s| s.obs.theta_deg).collect();
    let (theta_deg, theta_resultant) =
        circular_time_mean_deg(&times, &theta, from).unwrap_or((0.0, 0.0));
    Some(Means {
        r_cm: series(|s| s.obs.r_cm)?,
        theta_deg,
        theta_resultant,
        w_s: series(|s| s.obs.spin)?,
        e_cm: series(|s| s.obs.e_cm)?,
        v_r_mean: series(|s| s.obs.v_r_mean)?,
        kinetic_energy: series(|s| s.obs.kinetic_energy)?,
    })
}

/// Contents of `summary.json`. Quantities are in the scenario's units
/// (CGS for the presets); `*_s` names are times.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// The scenario's `name`, or the file stem.
    pub scenario: String,
    /// The preset run, if any.
    pub preset: Option<String>,
    /// The scenario file run, if any.
    pub file: Option<String>,
    /// Background beads `N`.
    pub n_beads: usize,
    /// Intruders.
    pub n_intruders: usize,
    /// Kernel scalar type.
    pub scalar: String,
    /// World capacity used.
    pub capacity: usize,
    /// Placement seed.
    pub seed: u64,
    /// Contact stiffness `k` used.
    pub k: f64,
    /// Time step `dt` used.
    pub dt: f64,
    /// Bead-bead contact duration `t_c`.
    pub contact_time: f64,
    /// Drive period `2 pi / w`.
    pub period_s: f64,
    /// Periods run.
    pub periods: f64,
    /// Steps run.
    pub steps: u64,
    /// Simulated time.
    pub sim_time_s: f64,
    /// Wall-clock time of the stepping.
    pub wall_time_s: f64,
    /// Nanoseconds per bead-step.
    pub ns_per_bead_step: f64,
    /// Samples in `timeseries.csv`.
    pub samples: usize,
    /// Start of the time means.
    pub average_from_s: f64,
    /// Mean `r_cm`.
    pub r_cm: f64,
    /// Circular mean of `theta` (degrees).
    pub theta_deg: f64,
    /// Length of the mean of `e^{i theta}` (near 1: a steady lag).
    pub theta_resultant: f64,
    /// Mean spin `w_s`.
    pub w_s: f64,
    /// Mean `E_CM`.
    pub e_cm: f64,
    /// Mean `<v_r>`.
    pub v_r_mean: f64,
    /// Mean total kinetic energy.
    pub kinetic_energy: f64,
    /// Each intruder's migration parameter `p = (1 + D/d) / (1 + M/m)`.
    pub p_intruder: Vec<f64>,
    /// Each intruder's initial distance from the background CM.
    pub r_intruder_initial: Vec<f64>,
    /// Each intruder's final distance from the background CM.
    pub r_intruder_final: Vec<f64>,
    /// FNV-1a digest of the final state.
    pub state_digest: String,
}

/// `Ok` if the absent `target` can be created: its nearest existing
/// ancestor is a directory that takes a new entry (probed with an empty
/// file, removed at once), so that an unwritable `--out` is bad input
/// before the run rather than a failure after it.
fn creatable(target: &Path) -> Result<(), String> {
    let mut ancestor = target.parent();
    while let Some(a) = ancestor {
        if a.as_os_str().is_empty() || a.exists() {
            break;
        }
        ancestor = a.parent();
    }
    let dir = match ancestor {
        Some(a) if !a.as_os_str().is_empty() => a,
        _ => Path::new("."),
    };
    let why = |reason: String| {
        format!(
            "cannot create output directory {}: {} {reason}",
            target.display(),
            dir.display()
        )
    };
    if !dir.is_dir() {
        return Err(why("is not a directory".into()));
    }
    let probe = dir.join(format!(".swirl-probe-{}", std::process::id()));
    match fs::File::create(&probe) {
        Ok(_) => {
            let _ = fs::remove_file(&probe);
            Ok(())
        }
        Err(e) => Err(why(format!("is not writable ({e})"))),
    }
}

/// A staging directory beside `target`, renamed onto it by
/// [`Staging::commit`]; removed when dropped uncommitted.
#[derive(Debug)]
pub struct Staging {
    target: PathBuf,
    dir: PathBuf,
    committed: bool,
}

/// `Ok` if `target` may be written: absent, an empty directory, or — with
/// `force` — a previous run's output directory (one holding
/// `summary.json`). `--force` never deletes any other directory, and the
/// target must have a name of its own (not `.`, `..` or `/`). The message
/// says why not.
pub fn check_target(target: &Path, force: bool) -> Result<(), String> {
    let shown = target.display();
    if target.file_name().is_none() {
        return Err(format!(
            "output directory {shown} has no name of its own; give --out a new directory"
        ));
    }
    match fs::read_dir(target) {
        Ok(mut entries) => {
            if entries.next().is_none() || (force && target.join(SUMMARY).is_file()) {
                Ok(())
            } else if force {
                Err(format!(
                    "output directory {shown} is not a swirl output (no {SUMMARY}); --force replaces only those"
                ))
            } else {
                Err(format!(
                    "output directory {shown} exists and is not empty (use --force to replace it, or --out elsewhere)"
                ))
            }
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => creatable(target),
        Err(_) if target.exists() => Err(format!(
            "output path {shown} exists and is not a readable directory"
        )),
        Err(e) => Err(format!("cannot use output directory {shown}: {e}")),
    }
}

impl Staging {
    /// Creates the staging directory `.<name>.partial-<pid>` beside
    /// `target` (and `target`'s parent if needed).
    pub fn create(target: &Path) -> io::Result<Self> {
        let name = target
            .file_name()
            .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        fs::create_dir_all(&parent)?;
        let dir = parent.join(format!(".{name}.partial-{}", std::process::id()));
        if dir.exists() {
            fs::remove_dir_all(&dir)?;
        }
        fs::create_dir(&dir)?;
        Ok(Self {
            target: target.to_path_buf(),
            dir,
            committed: false,
        })
    }

    /// Path of `file` inside the staging directory.
    pub fn path(&self, file: &str) -> PathBuf {
        self.dir.join(file)
    }

    /// Writes `contents` to `file` in the staging directory.
    pub fn write(&self, file: &str, contents: &[u8]) -> io::Result<()> {
        fs::write(self.path(file), contents)
    }

    /// Replaces `target` (absent, empty, or — with `force` — anything)
    /// by the staging directory.
    pub fn commit(mut self, force: bool) -> io::Result<PathBuf> {
        if self.target.is_dir() {
            if force {
                fs::remove_dir_all(&self.target)?;
            } else {
                fs::remove_dir(&self.target)?;
            }
        }
        fs::rename(&self.dir, &self.target)?;
        self.committed = true;
        Ok(self.target.clone())
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.committed {
            let _ = fs::remove_dir_all(&self.dir);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use swirl_kernel::Observables;

    fn sample(time: f64, theta: f64) -> Sample {
        Sample {
            obs: Observables {
                time,
                theta_deg: theta,
                r_cm: time,
                ..Observables::default()
            },
            intruders: vec![2.0 * time],
        }
    }

    #[test]
    fn csv_has_a_column_per_value() {
        let mut buf = Vec::new();
        write_timeseries(&mut buf, &[sample(0.0, 1.0), sample(0.5, 2.0)], 1).unwrap();
        let text = String::from_utf8(buf).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 3);
        for l in &lines {
            assert_eq!(l.split(',').count(), 10);
        }
        assert_eq!(lines[2].split(',').next_back(), Some("1"));
    }

    #[test]
    fn means_use_the_window_and_circular_theta() {
        let s: Vec<Sample> = (0..=4)
            .map(|i| sample(i as f64, if i % 2 == 0 { 179.0 } else { -179.0 }))
            .collect();
        let m = means(&s, 2.0).unwrap();
        assert_eq!(m.r_cm, 3.5);
        assert!((m.theta_deg.abs() - 180.0).abs() < 1e-9, "{}", m.theta_deg);
        assert!(means(&s, 4.0).is_none());
    }

    #[test]
    fn staging_is_removed_unless_committed() {
        let base = std::env::temp_dir().join(format!("swirl-staging-{}", std::process::id()));
        let target = base.join("run");
        let st = Staging::create(&target).unwrap();
        st.write("a.txt", b"x").unwrap();
        let partial = st.path("");
        drop(st);
        assert!(!partial.exists());
        assert!(!target.exists());
        let st = Staging::create(&target).unwrap();
        st.write("a.txt", b"x").unwrap();
        st.commit(false).unwrap();
        assert!(target.join("a.txt").exists());
        assert!(check_target(&target, false).is_err());
        assert!(check_target(&target, true).is_err(), "not a run's output");
        fs::write(target.join(SUMMARY), "{}").unwrap();
        assert!(check_target(&target, true).is_ok());
        assert!(check_target(Path::new("."), true).is_err());
        assert!(check_target(Path::new("/"), true).is_err());
        fs::remove_dir_all(&base).unwrap();
    }
}
