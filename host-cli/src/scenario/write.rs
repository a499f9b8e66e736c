//! The scenario as a complete, commented TOML document.

use super::keys::{INTRUDER_KEYS, KEYS};
use super::{Frequency, Scenario};
use swirl_kernel::{Stiffness, TimeStep};
use toml::Value;

impl Scenario {
    /// The scenario as a complete, commented TOML document that
    /// [`Scenario::from_toml_str`] reads back to an equal scenario.
    pub fn to_toml(&self) -> String {
        let mut out = String::new();
        let mut line = |k: &str, v: Value| {
            let doc = KEYS
                .iter()
                .chain(INTRUDER_KEYS)
                .find(|d| d.key == k)
                .map_or("", |d| d.meaning);
            out.push_str(&format!("{:<24} # {doc}\n", format!("{k} = {v}")));
        };
        let float = Value::Float;
        if let Some(n) = &self.name {
            line("name", Value::String(n.clone()));
        }
        if let Some(d) = &self.description {
            line("description", Value::String(d.clone()));
        }
        line("N", Value::Integer(self.n_beads as i64));
        line("d", float(self.bead_radius));
        line("m", float(self.bead_mass));
        line("R", float(self.plate_radius));
        line("A", float(self.amplitude));
        match self.frequency {
            Frequency::Hz(f) => line("f", float(f)),
            Frequency::Angular(w) => line("w", float(w)),
        }
        line("eps", float(self.eps));
        line("mu_k", float(self.mu_k));
        line("mu_c", float(self.mu_c));
        line("mu_b", float(self.mu_b));
        match self.stiffness {
            Stiffness::Direct(k) => line("k", float(k)),
            Stiffness::MaxOverlap(x) => line("max_overlap", float(x)),
        }
        match self.time_step {
            TimeStep::Direct(dt) => line("dt", float(dt)),
            TimeStep::PerContact(n) => line("steps_per_contact", float(n)),
        }
        line("periods", float(self.run.periods));
        line("sample_every", float(self.run.sample_every));
        if let Some(t) = self.run.average_from {
            line("average_from", float(t));
        }
        line("seed", Value::Integer(self.run.seed as i64));
        line("scalar", Value::String(self.run.scalar.name().to_owned()));
        for b in &self.intruders {
            out.push('\n');
            let p = b.p(self.bead_radius, self.bead_mass);
            out.push_str(&format!(
                "[[intruder]] # p = (1 + D/d) / (1 + M/m) = {p:.3}\n"
            ));
            let mut item = |k: &str, v: f64| {
                let doc = INTRUDER_KEYS
                    .iter()
                    .find(|d| d.key == k)
                    .map_or("", |d| d.meaning);
                out.push_str(&format!("{:<24} # {doc}\n", format!("{k} = {}", float(v))));
            };
            item("D", b.radius);
            item("M", b.mass);
            item("r0", b.r0);
            item("angle_deg", b.angle_deg);
        }
        out
    }
}
