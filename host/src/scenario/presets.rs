//! Built-in scenarios from the paper, in CGS (cm, g, s): the scenes of
//! [`swirl_kernel::scenes`] with a run length.
//!
//! Every preset leaves `eps`, `mu_k`, `mu_c`, `mu_b`, the stiffness and the
//! time step at their defaults (0.96, 1e4 1/s, 0.5, 0, 1 % overlap, 50
//! steps per contact). Run lengths are chosen so that each preset finishes in a
//! few to a few tens of seconds in release builds; `--periods` runs longer.

use super::{Intruder, RunSettings, Scenario};
use core::f64::consts::TAU;
use swirl_kernel::scenes::{self, Frequency, Scene};

/// A preset: one of the paper's scenes and how long it runs.
#[derive(Clone, Copy, Debug)]
pub struct PresetInfo {
    /// Name for `--preset` (the scene's).
    pub name: &'static str,
    /// The set-up.
    pub(crate) scene: &'static Scene,
    /// Run length in drive periods.
    pub(crate) periods: f64,
    /// Its one-line description from the scene's numbers.
    describe: fn(&Scene) -> String,
}

/// All presets, in the order `swirl presets` lists them.
pub const PRESETS: &[PresetInfo] = &[
    preset_of(&scenes::FIG1, 6.0, fig1),
    preset_of(&scenes::SWIRL375, 6.0, swirl375),
    preset_of(&scenes::FIG45, 20.0, fig45),
    preset_of(&scenes::FIG7, 20.0, fig7),
];

const fn preset_of(
    scene: &'static Scene,
    periods: f64,
    describe: fn(&Scene) -> String,
) -> PresetInfo {
    PresetInfo {
        name: scene.name,
        scene,
        periods,
        describe,
    }
}

/// `p = (1 + D/d) / (1 + M/m)` of a scene's first intruder.
fn p(s: &Scene) -> f64 {
    let (q, b) = (&s.params, &s.intruders[0]);
    (1.0 + b.radius / q.bead_radius) / (1.0 + b.mass / q.bead_mass)
}

/// The drive frequency in Hz.
fn hz(f: Frequency) -> f64 {
    match f {
        Frequency::Hz(f) => f,
        Frequency::Angular(w) => w / TAU,
    }
}

fn fig1(s: &Scene) -> String {
    let (q, b) = (&s.params, &s.intruders[0]);
    format!(
        "paper Fig. 1: {} beads, R = {} cm, A = {} cm, {} Hz, steel intruder (D = {} cm, M = {} g, p = {:.2} < 1: migrates inward) starting near the rim",
        s.beads,
        q.plate_radius,
        q.amplitude,
        hz(s.frequency),
        b.radius,
        b.mass,
        p(s)
    )
}

fn swirl375(_: &Scene) -> String {
    "the Fig. 1 set-up without the intruder: the collective swirling cluster".into()
}

fn fig45(s: &Scene) -> String {
    let q = &s.params;
    format!(
        "base of the Fig. 4/5 sweeps: R = {} cm, w = {} 1/s, N = {}, A = {} cm (vary N and A with --set)",
        q.plate_radius, q.omega, s.beads, q.amplitude
    )
}

fn fig7(s: &Scene) -> String {
    let q = &s.params;
    let d = q.bead_radius;
    format!(
        "paper Fig. 7: N = {}, R = {:.0} d, A = {} cm, T = {} s, eps = {} (from its caption); assumed, not in the paper: d = {d} cm, m = {} g (the Fig. 1 beads) and the intruder D = {:.0} d, M = m (p = {} > 1: migrates outward) near the centre",
        s.beads,
        q.plate_radius / d,
        q.amplitude,
        1.0 / hz(s.frequency),
        q.eps,
        q.bead_mass,
        s.intruders[0].radius / d,
        p(s)
    )
}

impl PresetInfo {
    /// What it is, in one line, with the scene's numbers.
    pub fn summary(&self) -> String {
        (self.describe)(self.scene)
    }

    /// The preset as a scenario.
    pub(crate) fn scenario(&self) -> Scenario {
        let (s, q) = (self.scene, &self.scene.params);
        Scenario {
            name: Some(self.name.to_owned()),
            description: Some(self.summary()),
            n_beads: s.beads,
            bead_radius: q.bead_radius,
            bead_mass: q.bead_mass,
            plate_radius: q.plate_radius,
            amplitude: q.amplitude,
            frequency: s.frequency.into(),
            eps: q.eps,
            mu_k: q.mu_k,
            mu_c: q.mu_c,
            mu_b: q.mu_b,
            stiffness: q.stiffness,
            time_step: q.time_step,
            intruders: s
                .intruders
                .iter()
                .map(|b| Intruder {
                    radius: b.radius,
                    mass: b.mass,
                    r0: b.distance,
                    angle_deg: b.angle.to_degrees(),
                })
                .collect(),
            run: RunSettings {
                periods: self.periods,
                ..RunSettings::DEFAULT
            },
            units: crate::units::UnitSystem::Cgs,
        }
    }
}

impl Scenario {
    /// A built-in scenario by name (see [`PRESETS`]).
    pub fn preset(name: &str) -> Option<Self> {
        preset(name)
    }
}

/// The error message for a preset name that is not one, with the closest
/// name if there is one (what `swirl run --preset` and Python's
/// `swirl.Scenario` say).
pub fn unknown(name: &str) -> String {
    let names: Vec<&str> = PRESETS.iter().map(|p| p.name).collect();
    let hint = match super::closest(name, &names) {
        Some(near) => format!("did you mean `{near}`? "),
        None => String::new(),
    };
    format!(
        "unknown preset `{name}` ({hint}presets: {})",
        names.join(", ")
    )
}

/// The preset called `name`, if there is one.
pub fn preset(name: &str) -> Option<Scenario> {
    PRESETS
        .iter()
        .find(|p| p.name == name)
        .map(PresetInfo::scenario)
}

#[cfg(test)]
mod tests {
    use super::*;
    use swirl_kernel::scenes::{BEAD_MASS, BEAD_RADIUS};

    #[test]
    fn every_listed_preset_exists_and_validates() {
        for p in PRESETS {
            let s = preset(p.name).unwrap();
            let text = s.to_toml();
            assert_eq!(Scenario::from_toml_str(&text).unwrap(), s, "{}", p.name);
            assert_eq!(s.params(), p.scene.params, "{}", p.name);
        }
        assert!(preset("nope").is_none());
    }

    #[test]
    fn migration_parameters_match_the_descriptions() {
        let fig1 = preset("fig1").unwrap();
        assert!((fig1.intruders[0].p(BEAD_RADIUS, BEAD_MASS) - 0.1209).abs() < 1e-4);
        assert!(fig1.description.unwrap().contains("p = 0.12 < 1"));
        let fig7 = preset("fig7").unwrap();
        assert!((fig7.intruders[0].p(BEAD_RADIUS, BEAD_MASS) - 1.5).abs() < 1e-12);
        assert!(fig7.description.unwrap().contains("p = 1.5 > 1"));
    }
}
