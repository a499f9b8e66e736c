//! The benchmarked systems: the two paper set-ups and the constant-coverage
//! size sweep, all in CGS units.

use swirl_kernel::{Params, scenes};

/// Bead counts of the size sweep (`--scaling`); also the capacities the
/// worker is compiled for.
pub const SCALING_BEADS: [usize; 5] = [185, 375, 1000, 2000, 5000];

/// One system to run: parameters and number of background beads (no
/// intruders: every bead has the same radius and mass).
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    /// Name used on the command line and in tables.
    pub name: String,
    /// Physical parameters (CGS).
    pub params: Params,
    /// Number of background beads.
    pub beads: usize,
}

impl Case {
    /// The paper's Fig. 7 set-up without its intruder
    /// ([`scenes::FIG7`]: `N = 185`, `R = 17 d`, `A = 1 cm`, `w = 2 pi 1/s`).
    pub fn fig7() -> Self {
        Self::of(&scenes::FIG7)
    }

    /// The paper's Fig. 1 set-up without intruder ([`scenes::SWIRL375`]:
    /// `Params::default()`, `N = 375`).
    pub fn swirl375() -> Self {
        Self::of(&scenes::SWIRL375)
    }

    /// `scene`'s plate and background beads, under its name.
    fn of(scene: &scenes::Scene) -> Self {
        Self {
            name: scene.name.into(),
            params: scene.params,
            beads: scene.beads,
        }
    }

    /// `swirl375` grown to `beads` beads at its own coverage
    /// `N d² / R²` (70.9 %): `R = 6.9 cm sqrt(N / 375)`.
    pub fn scaled(beads: usize) -> Self {
        let base = Self::swirl375();
        Self {
            name: format!("n{beads}"),
            params: Params {
                plate_radius: base.params.plate_radius * (beads as f64 / base.beads as f64).sqrt(),
                ..base.params
            },
            beads,
        }
    }

    /// The case called `name`: `fig7`, `swirl375` or `n<N>` with `N` one of
    /// [`SCALING_BEADS`].
    pub fn by_name(name: &str) -> Option<Self> {
        match name {
            "fig7" => Some(Self::fig7()),
            "swirl375" => Some(Self::swirl375()),
            _ => {
                let n: usize = name.strip_prefix('n')?.parse().ok()?;
                SCALING_BEADS.contains(&n).then(|| Self::scaled(n))
            }
        }
    }

    /// Area fraction covered by the beads, `N d² / R²`.
    pub fn coverage(&self) -> f64 {
        let p = &self.params;
        self.beads as f64 * (p.bead_radius / p.plate_radius).powi(2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for case in [Case::fig7(), Case::swirl375(), Case::scaled(2000)] {
            assert_eq!(Case::by_name(&case.name), Some(case.clone()));
        }
        assert_eq!(Case::by_name("n7"), None);
        assert_eq!(Case::by_name("fig8"), None);
    }

    #[test]
    fn sweep_keeps_the_coverage_of_swirl375() {
        let c0 = Case::swirl375().coverage();
        assert!((c0 - 0.709).abs() < 1e-3, "{c0}");
        for n in SCALING_BEADS {
            assert!((Case::scaled(n).coverage() - c0).abs() < 1e-12);
        }
    }
}
