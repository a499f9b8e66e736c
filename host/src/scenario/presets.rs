//! Built-in scenarios from the paper, in CGS (cm, g, s).
//!
//! Every preset leaves `eps`, `mu_k`, `mu_c`, `mu_b`, the stiffness and the
//! time step at their defaults (0.96, 1e4 1/s, 0.5, 0, 1 % overlap, 50
//! steps per contact). Run lengths are chosen so that each preset finishes in a
//! few to a few tens of seconds in release builds; `--periods` runs longer.

use super::{Frequency, Intruder, RunSettings, ScalarKind, Scenario};
use swirl_kernel::{Stiffness, TimeStep};

/// A preset's name and one-line description.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PresetInfo {
    /// Name for `--preset`.
    pub name: &'static str,
    /// What it is.
    pub summary: &'static str,
}

/// All presets, in the order `swirl presets` lists them.
pub const PRESETS: &[PresetInfo] = &[
    PresetInfo {
        name: "fig1",
        summary: "paper Fig. 1: 375 beads, R = 6.9 cm, A = 1.8 cm, 1.2 Hz, steel intruder (D = 0.67 cm, M = 10.04 g, p = 0.12 < 1: migrates inward) starting near the rim",
    },
    PresetInfo {
        name: "swirl375",
        summary: "the Fig. 1 set-up without the intruder: the collective swirling cluster",
    },
    PresetInfo {
        name: "fig45",
        summary: "base of the Fig. 4/5 sweeps: R = 4.5 cm, w = 7.54 1/s, N = 100, A = 1.5 cm (vary N and A with --set)",
    },
    PresetInfo {
        name: "fig7",
        summary: "paper Fig. 7: N = 185, R = 17 d, A = 1 cm, T = 1 s, eps = 0.96 (from its caption); assumed, not in the paper: d = 0.3 cm, m = 0.39 g (the Fig. 1 beads) and the intruder D = 2 d, M = m (p = 1.5 > 1: migrates outward) near the centre",
    },
];

/// Background bead radius `d` of every preset (cm).
const D: f64 = 0.3;
/// Background bead mass `m` of every preset (g).
const M: f64 = 0.39;

fn base(name: &str, description: &str) -> Scenario {
    Scenario {
        name: Some(name.to_owned()),
        description: Some(description.to_owned()),
        n_beads: 375,
        bead_radius: D,
        bead_mass: M,
        plate_radius: 6.9,
        amplitude: 1.8,
        frequency: Frequency::Hz(1.2),
        eps: 0.96,
        mu_k: 1.0e4,
        mu_c: 0.5,
        mu_b: 0.0,
        stiffness: Stiffness::MaxOverlap(0.01),
        time_step: TimeStep::PerContact(50.0),
        intruders: Vec::new(),
        run: RunSettings {
            periods: 6.0,
            sample_every: 0.05,
            average_from: None,
            seed: 1,
            scalar: ScalarKind::F32,
        },
    }
}

impl Scenario {
    /// A built-in scenario by name (see [`PRESETS`]).
    pub fn preset(name: &str) -> Option<Self> {
        preset(name)
    }
}

/// The preset called `name`, if there is one.
pub fn preset(name: &str) -> Option<Scenario> {
    let info = PRESETS.iter().find(|p| p.name == name)?;
    let mut s = base(info.name, info.summary);
    match name {
        "fig1" => {
            s.intruders.push(Intruder {
                radius: 0.67,
                mass: 10.04,
                r0: 6.0,
                angle_deg: 0.0,
            });
        }
        "swirl375" => {}
        "fig45" => {
            s.n_beads = 100;
            s.plate_radius = 4.5;
            s.amplitude = 1.5;
            s.frequency = Frequency::Angular(7.54);
            s.run.periods = 20.0;
        }
        "fig7" => {
            s.n_beads = 185;
            s.plate_radius = 17.0 * D;
            s.amplitude = 1.0;
            s.frequency = Frequency::Hz(1.0);
            s.intruders.push(Intruder {
                radius: 2.0 * D,
                mass: M,
                r0: D,
                angle_deg: 0.0,
            });
            s.run.periods = 20.0;
        }
        _ => return None,
    }
    Some(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_listed_preset_exists_and_validates() {
        for p in PRESETS {
            let s = preset(p.name).unwrap();
            let text = s.to_toml();
            assert_eq!(Scenario::from_toml_str(&text).unwrap(), s, "{}", p.name);
        }
        assert!(preset("nope").is_none());
    }

    #[test]
    fn migration_parameters_match_the_descriptions() {
        let fig1 = preset("fig1").unwrap();
        assert!((fig1.intruders[0].p(D, M) - 0.1209).abs() < 1e-4);
        let fig7 = preset("fig7").unwrap();
        assert!((fig7.intruders[0].p(D, M) - 1.5).abs() < 1e-12);
    }
}
