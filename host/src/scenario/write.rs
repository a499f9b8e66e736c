//! The scenario as a complete, commented TOML document.

use super::keys::{INTRUDER_KEYS, KEYS};
use super::{Frequency, RunSettings, Scenario};
use swirl_kernel::{Stiffness, TimeStep};
use toml::{Table, Value};

/// Keys with their values, in document order.
type Entries = Vec<(&'static str, Value)>;

impl Scenario {
    /// The scenario's keys and values in document order: the top-level
    /// ones, then one list per intruder.
    fn entries(&self) -> (Entries, Vec<Entries>) {
        let float = Value::Float;
        let mut top = Vec::new();
        if let Some(n) = &self.name {
            top.push(("name", Value::String(n.clone())));
        }
        if let Some(d) = &self.description {
            top.push(("description", Value::String(d.clone())));
        }
        top.push(("N", Value::Integer(self.n_beads as i64)));
        top.push(("d", float(self.bead_radius)));
        top.push(("m", float(self.bead_mass)));
        top.push(("R", float(self.plate_radius)));
        top.push(("A", float(self.amplitude)));
        top.push(match self.frequency {
            Frequency::Hz(f) => ("f", float(f)),
            Frequency::Angular(w) => ("w", float(w)),
        });
        top.push(("eps", float(self.eps)));
        top.push(("mu_k", float(self.mu_k)));
        top.push(("mu_c", float(self.mu_c)));
        top.push(("mu_b", float(self.mu_b)));
        top.push(match self.stiffness {
            Stiffness::Direct(k) => ("k", float(k)),
            Stiffness::MaxOverlap(x) => ("max_overlap", float(x)),
        });
        top.push(match self.time_step {
            TimeStep::Direct(dt) => ("dt", float(dt)),
            TimeStep::PerContact(n) => ("steps_per_contact", float(n)),
        });
        top.push(("periods", float(self.run.periods)));
        top.push(("sample_every", float(self.run.sample_every)));
        if let Some(t) = self.run.average_from {
            top.push(("average_from", float(t)));
        }
        top.push(("seed", Value::Integer(self.run.seed as i64)));
        top.push(("scalar", Value::String(self.run.scalar.name().to_owned())));
        // Only when not the default: the same outputs either way, so a
        // scenario written before the key existed stays byte-identical.
        if self.run.world != RunSettings::DEFAULT.world {
            top.push(("world", Value::String(self.run.world.name().to_owned())));
        }
        if self.units != crate::units::UnitSystem::Cgs {
            top.push(("units", Value::String(self.units.name().to_owned())));
        }
        let intruders = self
            .intruders
            .iter()
            .map(|b| {
                vec![
                    ("D", float(b.radius)),
                    ("M", float(b.mass)),
                    ("r0", float(b.r0)),
                    ("angle_deg", float(b.angle_deg)),
                ]
            })
            .collect();
        (top, intruders)
    }

    /// The scenario as a table that [`Scenario::from_table`] reads back
    /// to an equal scenario: overrides apply to it without TOML text.
    pub fn to_table(&self) -> Table {
        let (top, intruders) = self.entries();
        let mut t: Table = top.into_iter().map(|(k, v)| (k.to_owned(), v)).collect();
        if !intruders.is_empty() {
            let items = intruders
                .into_iter()
                .map(|b| Value::Table(b.into_iter().map(|(k, v)| (k.to_owned(), v)).collect()))
                .collect();
            t.insert("intruder".to_owned(), Value::Array(items));
        }
        t
    }

    /// The scenario as a complete, commented TOML document that
    /// [`Scenario::from_toml_str`] reads back to an equal scenario.
    pub fn to_toml(&self) -> String {
        let doc = |k: &str| {
            KEYS.iter()
                .chain(INTRUDER_KEYS)
                .find(|d| d.key == k)
                .map_or("", |d| d.meaning)
        };
        let line = |k: &str, v: &Value| format!("{:<24} # {}\n", format!("{k} = {v}"), doc(k));
        let (top, intruders) = self.entries();
        let mut out: String = top.iter().map(|(k, v)| line(k, v)).collect();
        for (b, items) in self.intruders.iter().zip(&intruders) {
            out.push('\n');
            let p = b.p(self.bead_radius, self.bead_mass);
            out.push_str(&format!(
                "[[intruder]] # p = (1 + D/d) / (1 + M/m) = {p:.3}\n"
            ));
            for (k, v) in items {
                let doc = INTRUDER_KEYS
                    .iter()
                    .find(|d| d.key == *k)
                    .map_or("", |d| d.meaning);
                out.push_str(&format!("{:<24} # {doc}\n", format!("{k} = {v}")));
            }
        }
        out
    }
}
