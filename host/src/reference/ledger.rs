//! The reference's own energy ledger: the same account as the kernel's
//! (`docs/physics.md` §4b), written apart from it from the reference's
//! forces, so that `swirl validate` compares two opinions.
//!
//! Velocity Verlet moves a velocity by `dt / 2 (a_n + a_{n+1})` over a
//! step, so `ΔKE = dt / 4 · sum_i (F_n + F_{n+1}) · (v_n + v_{n+1})` with
//! `F = m a` the bead's whole force (the drive's body force included), and
//! the sum splits by force: each channel's work is that sum over its part
//! of `F`. A contact's parts are read off the reference's own contact
//! force: the spring `k xi` along the normal, the rest of the normal
//! component is the dashpot (bead-bead or wall), and at the wall the
//! tangential component is the friction. Energies in physical units; plain
//! `f64` sums.

use super::{Partner, Reference, dot, scale};

/// Number of channels.
pub(crate) const CHANNELS: usize = 6;

/// The channels, in the kernel's order (`swirl_kernel::Channel`), as
/// `ledger.csv` names them.
pub(crate) const CHANNEL_NAMES: [&str; CHANNELS] = [
    "w_drive",
    "w_elastic",
    "w_bead_dashpot",
    "w_wall_dashpot",
    "w_wall_friction",
    "w_bottom_friction",
];

/// Every bead's force split by channel at one evaluation.
type Split = Vec<[[f64; 2]; CHANNELS]>;

/// The totals since the ledger started (physical units).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub(crate) struct LedgerTotals {
    /// Steps accounted.
    pub(crate) steps: u64,
    /// Work of each channel, in the order of [`CHANNEL_NAMES`].
    pub(crate) work: [f64; CHANNELS],
    /// Kinetic energy `sum m v² / 2` in the plate frame, now.
    pub(crate) kinetic: f64,
    /// The kinetic energy when the ledger started.
    pub(crate) kinetic_start: f64,
    /// Elastic energy `sum k xi² / 2` of every contact, now.
    pub(crate) elastic: f64,
    /// The elastic energy when the ledger started.
    pub(crate) elastic_start: f64,
}

impl LedgerTotals {
    /// `ΔKE - sum(work)`: zero in exact arithmetic.
    pub(crate) fn closing_error(&self) -> f64 {
        (self.kinetic - self.kinetic_start) - self.work.iter().sum::<f64>()
    }
}

/// A ledger following one [`Reference`] from [`Reference::start_ledger`].
#[derive(Clone, Debug)]
pub(crate) struct Ledger {
    split: Split,
    totals: LedgerTotals,
}

impl Ledger {
    /// The totals so far.
    pub(crate) fn totals(&self) -> LedgerTotals {
        self.totals
    }
}

impl Reference {
    /// Starts a ledger at the current state. The forces are evaluated
    /// afresh at it (as [`at_step`](Self::at_step) does): after a plain
    /// [`step`](Self::step) they saw the half-step velocities.
    pub(crate) fn start_ledger(&mut self) -> Ledger {
        self.acc = self.accelerations();
        let (split, elastic) = self.split();
        let kinetic = self.kinetic_energy();
        Ledger {
            split,
            totals: LedgerTotals {
                kinetic,
                kinetic_start: kinetic,
                elastic,
                elastic_start: elastic,
                ..LedgerTotals::default()
            },
        }
    }

    /// One [`step`](Self::step) (the same step) with `ledger` kept.
    pub(crate) fn step_with_ledger(&mut self, ledger: &mut Ledger) {
        let before: Vec<[f64; 2]> = self.beads.iter().map(|b| b.vel).collect();
        let mut after = (Vec::new(), 0.0);
        self.step_then(|r| after = r.split());
        let (split, elastic) = after;
        let quarter = 0.25 * self.constants.dt;
        let t = &mut ledger.totals;
        for (((b, v0), f0), f1) in self
            .beads
            .iter()
            .zip(&before)
            .zip(&ledger.split)
            .zip(&split)
        {
            let sum = [v0[0] + b.vel[0], v0[1] + b.vel[1]];
            for (c, w) in t.work.iter_mut().enumerate() {
                *w += quarter * dot([f0[c][0] + f1[c][0], f0[c][1] + f1[c][1]], sum);
            }
        }
        t.kinetic = self.kinetic_energy();
        t.elastic = elastic;
        t.steps += 1;
        ledger.split = split;
    }

    /// Kinetic energy `sum m v² / 2` in the plate frame.
    pub(crate) fn kinetic_energy(&self) -> f64 {
        self.beads
            .iter()
            .map(|b| 0.5 * b.mass * dot(b.vel, b.vel))
            .sum()
    }

    /// Every bead's force by channel at the current state, and the elastic
    /// energy of every contact.
    fn split(&self) -> (Split, f64) {
        let c = &self.constants;
        let g = self.drive();
        let mut out: Split = self
            .beads
            .iter()
            .map(|b| {
                let mut parts = [[0.0; 2]; CHANNELS];
                parts[0] = scale(g, b.mass);
                parts
            })
            .collect();
        if c.mu_b > 0.0 {
            for (o, f) in out.iter_mut().zip(self.bottom_friction()) {
                o[5] = f;
            }
        }
        let mut elastic = 0.0;
        for contact in self.contacts() {
            let i = contact.i;
            let a = self.beads[i].pos;
            elastic += 0.5 * c.k * contact.overlap * contact.overlap;
            // The unit normal pointing from the partner to bead i.
            let (normal, dashpot) = match contact.partner {
                Partner::Bead(j) => {
                    let b = self.beads[j].pos;
                    let delta = [a[0] - b[0], a[1] - b[1]];
                    let dist = dot(delta, delta).sqrt();
                    let n = if dist > 0.0 {
                        scale(delta, 1.0 / dist)
                    } else {
                        [1.0, 0.0]
                    };
                    (n, 2)
                }
                Partner::Wall => (scale(a, -1.0 / dot(a, a).sqrt()), 3),
            };
            let spring = scale(normal, c.k * contact.overlap);
            let along = scale(normal, dot(contact.force, normal));
            let tangential = [contact.force[0] - along[0], contact.force[1] - along[1]];
            let damp = [along[0] - spring[0], along[1] - spring[1]];
            let mut add = |k: usize, ch: usize, f: [f64; 2], sign: f64| {
                out[k][ch][0] += sign * f[0];
                out[k][ch][1] += sign * f[1];
            };
            add(i, 1, spring, 1.0);
            add(i, dashpot, damp, 1.0);
            match contact.partner {
                Partner::Bead(j) => {
                    // No tangential force between beads: `force` is normal.
                    add(i, dashpot, tangential, 1.0);
                    add(j, 1, spring, -1.0);
                    add(j, dashpot, damp, -1.0);
                    add(j, dashpot, tangential, -1.0);
                }
                Partner::Wall => add(i, 4, tangential, 1.0),
            }
        }
        (out, elastic)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::Body;
    use swirl_kernel::{Channel, Params};

    /// The names follow the kernel's channel order.
    #[test]
    fn the_channels_are_in_the_kernels_order() {
        for (c, name) in [
            (Channel::Drive, "w_drive"),
            (Channel::Elastic, "w_elastic"),
            (Channel::BeadDashpot, "w_bead_dashpot"),
            (Channel::WallDashpot, "w_wall_dashpot"),
            (Channel::WallFriction, "w_wall_friction"),
            (Channel::BottomFriction, "w_bottom_friction"),
        ] {
            assert_eq!(CHANNEL_NAMES[c as usize], name);
        }
    }

    /// A busy small system with every channel on: the ledger closes to
    /// rounding (`f64`, a few thousand steps of sums of ~100 terms: 1e-12
    /// of the injected work is ~1e4 times the unit roundoff), every
    /// dissipation channel dissipates, and the ledgered step is the plain
    /// step to the bit.
    #[test]
    fn the_reference_ledger_closes_and_takes_the_same_steps() {
        let p = Params {
            plate_radius: 2.6,
            mu_b: 2.0,
            ..Params::default()
        };
        // A 6 x 6 square of beads 0.02 cm apart, the corners 0.11 cm from
        // the wall, moving at up to 20 cm/s in pseudo-random directions.
        let mut seed = 7_u64;
        let mut speed = || {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
            40.0 * ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
        };
        let mut beads = Vec::new();
        for i in 0..6 {
            for j in 0..6 {
                let (x, y) = (-1.55 + 0.62 * f64::from(i), -1.55 + 0.62 * f64::from(j));
                beads.push(Body {
                    pos: [x, y],
                    vel: [speed(), speed()],
                    radius: 0.3,
                    mass: 0.39,
                    intruder: false,
                });
            }
        }
        let mut plain = Reference::new(&p, beads.clone());
        let mut with = Reference::new(&p, beads);
        let mut ledger = with.start_ledger();
        for _ in 0..4000 {
            plain.step();
            with.step_with_ledger(&mut ledger);
        }
        assert_eq!(plain.beads, with.beads);
        let t = ledger.totals();
        let drive = t.work[0];
        eprintln!("reference ledger: {t:?}, closing {:.3e}", t.closing_error());
        assert!(drive > 0.0, "{t:?}");
        assert!(t.closing_error().abs() <= 1e-12 * drive, "{t:?}");
        for (name, w) in CHANNEL_NAMES.iter().zip(t.work).skip(2) {
            assert!(w < 0.0, "{name} = {w}");
        }
        assert_eq!(t.steps, 4000);
    }
}
