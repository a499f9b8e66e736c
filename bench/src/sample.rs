//! One timed measurement, and the one-line text form the worker prints
//! and the parent reads back.

use std::collections::HashMap;

/// Prefix of the worker's report line.
const TAG: &str = "swirl-bench-sample";

/// One timed window of `steps` steps in each of `worlds` parallel worlds.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Wall time of the timed window (s).
    pub seconds: f64,
    /// On-CPU time of the timed window, summed over the worlds' threads
    /// (s; NaN if the platform cannot tell).
    pub cpu_seconds: f64,
    /// Steps per world in the window.
    pub steps: u64,
    /// Worlds run side by side.
    pub worlds: usize,
    /// Beads per world.
    pub beads: usize,
    /// Total kinetic energy at the end (erg, plate frame; first world).
    pub kinetic_energy: f64,
    /// Distance of the centre of mass from the plate centre at the end
    /// (cm; first world).
    pub r_cm: f64,
    /// Bead-bead contacts per bead at the end (first world).
    pub contacts_per_bead: f64,
}

impl Sample {
    /// Steps per wall second, summed over the worlds.
    pub fn steps_per_second(&self) -> f64 {
        (self.steps as f64 * self.worlds as f64) / self.seconds
    }

    /// Steps per on-CPU second of one world (the worlds' CPU time summed).
    pub fn steps_per_cpu_second(&self) -> f64 {
        (self.steps as f64 * self.worlds as f64) / self.cpu_seconds
    }

    /// On-CPU nanoseconds per bead and step.
    pub fn cpu_ns_per_bead_step(&self) -> f64 {
        1e9 * self.cpu_seconds / self.bead_steps()
    }

    fn bead_steps(&self) -> f64 {
        self.steps as f64 * self.worlds as f64 * self.beads as f64
    }

    /// The report line: `swirl-bench-sample key=value ...`.
    pub fn to_line(&self) -> String {
        format!(
            "{TAG} seconds={} cpu={} steps={} worlds={} beads={} ke={} rcm={} contacts={}",
            self.seconds,
            self.cpu_seconds,
            self.steps,
            self.worlds,
            self.beads,
            self.kinetic_energy,
            self.r_cm,
            self.contacts_per_bead
        )
    }

    /// Finds and parses the report line in a worker's stdout.
    pub fn parse(stdout: &str) -> Result<Self, String> {
        let line = stdout
            .lines()
            .find_map(|l| l.strip_prefix(TAG))
            .ok_or("worker printed no sample line")?;
        let fields: HashMap<&str, &str> = line
            .split_whitespace()
            .filter_map(|kv| kv.split_once('='))
            .collect();
        let get = |key: &str| -> Result<f64, String> {
            fields
                .get(key)
                .and_then(|v| v.parse::<f64>().ok())
                .ok_or_else(|| format!("sample line: missing or bad `{key}`"))
        };
        Ok(Self {
            seconds: get("seconds")?,
            cpu_seconds: get("cpu")?,
            steps: get("steps")? as u64,
            worlds: get("worlds")? as usize,
            beads: get("beads")? as usize,
            kinetic_energy: get("ke")?,
            r_cm: get("rcm")?,
            contacts_per_bead: get("contacts")?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_round_trips() {
        let s = Sample {
            seconds: 0.123456789,
            cpu_seconds: 0.1,
            steps: 20000,
            worlds: 2,
            beads: 375,
            kinetic_energy: 1.5e3,
            r_cm: 0.1 + 0.2,
            contacts_per_bead: 2.25,
        };
        let out = format!("noise\n{}\nmore\n", s.to_line());
        assert_eq!(Sample::parse(&out), Ok(s.clone()));
        assert!((s.cpu_ns_per_bead_step() - 1e9 * 0.1 / (40000.0 * 375.0)).abs() < 1e-9);
        assert!((s.steps_per_second() - 40000.0 / 0.123456789).abs() < 1e-6);
        assert!(Sample::parse("nothing").is_err());
    }
}
