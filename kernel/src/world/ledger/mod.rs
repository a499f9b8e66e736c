//! The energy ledger: where the drive's work goes, step by step, in the
//! plate frame (`docs/physics.md` §4b).
//!
//! Velocity Verlet changes a bead's velocity by `dt (a_n + a_{n+1}) / 2`
//! over a step, so its kinetic energy changes by exactly
//! `dt m / 4 (a_n + a_{n+1}) . (v_n + v_{n+1})`, and that sum splits term by
//! term into the work of each force: the drive's body force, the contact
//! springs, the bead-bead dashpots, the wall dashpot, the wall friction
//! and the bottom friction ([`Channel`]). The ledger sums those works, in
//! `f64` with compensated sums, and keeps the kinetic energy and the
//! elastic energy `sum k xi² / 2` of every contact. In exact arithmetic the
//! works add up to the change of kinetic energy; what is left (the closing
//! error) is the rounding of the kicks, bounded as it goes in
//! [`EnergyTotals::closing_bound`]. The spring work plus the change of
//! elastic energy is the integrator's energy error, of order `dt²`.
//!
//! The ledger is opt-in and outside the world: [`World::step_with_ledger`]
//! takes the very step [`World::step`] takes (the same bits) and reads the
//! state around it; the world keeps its size and its speed.

mod listed;
mod split;

use super::World;
use crate::{Scalar, StepError, Vec2};
pub use split::CHANNELS;
use split::{Split, wide};

/// An energy channel of the ledger: the force whose work it sums.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Channel {
    /// The drive's body force `m A w² u` of the plate frame (the injected work).
    Drive = 0,
    /// The contact springs `k xi`, bead-bead and wall.
    Elastic = 1,
    /// The bead-bead dashpots `gamma xi_dot`.
    BeadDashpot = 2,
    /// The wall's dashpot.
    WallDashpot = 3,
    /// The wall friction `min(mu_k m |v_t|, mu_C |F_n|)`.
    WallFriction = 4,
    /// The bottom friction `-mu_b m v`.
    BottomFriction = 5,
}

/// The ledger's totals since it started, physical energy units (mass unit
/// times length unit squared per time unit squared: erg in CGS), from
/// [`EnergyLedger::totals`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnergyTotals {
    /// Steps accounted.
    pub steps: u64,
    /// Work of each channel, in the order of [`Channel`].
    pub work: [f64; CHANNELS],
    /// Kinetic energy (plate frame) now and when the ledger started.
    pub kinetic: f64,
    /// Kinetic energy when the ledger started.
    pub kinetic_start: f64,
    /// Elastic energy `sum k xi² / 2` of every contact now.
    pub elastic: f64,
    /// Elastic energy when the ledger started.
    pub elastic_start: f64,
    /// `(kinetic - kinetic_start) - sum(work)`: zero in exact arithmetic.
    pub closing_error: f64,
    /// Bound on `|closing_error|` from the rounding of every kick and of
    /// the ledger's own sums (`docs/physics.md` §4b).
    pub closing_bound: f64,
    /// `work[Elastic] + (elastic - elastic_start)`: the energy the
    /// integrator made (positive) or lost in the springs, `O(dt²)`.
    pub integrator_error: f64,
}

/// A compensated (Neumaier) running sum.
#[derive(Clone, Copy, Debug, Default)]
struct Sum {
    sum: f64,
    carry: f64,
}

impl Sum {
    fn add(&mut self, x: f64) {
        let t = self.sum + x;
        self.carry += if self.sum.abs() >= x.abs() {
            (self.sum - t) + x
        } else {
            (x - t) + self.sum
        };
        self.sum = t;
    }

    fn value(&self) -> f64 {
        self.sum + self.carry
    }
}

/// Unit roundoff of `f64`.
const U64: f64 = f64::EPSILON / 2.0;

/// The energy ledger of a world of up to `N` beads: the per-bead split of
/// the last force evaluation (by bead, so the cell list's reordering does
/// not matter) and the running totals. About `240 N` bytes: build it once
/// (on the heap on a host) and pass it to every
/// [`step_with_ledger`](World::step_with_ledger).
///
/// A ledger follows one world from the step it is first used on. If that
/// world's forces are not evaluated yet (a fresh world) it accounts that
/// very step; otherwise the first step only records the split. Adding a
/// bead restarts it.
///
/// ```
/// use swirl_kernel::{Bead, EnergyLedger, Params, World};
/// let mut w = World::<f64, 8>::new(&Params::default()).unwrap();
/// w.add_bead(Bead::background(6.5, 0.0)).unwrap();
/// w.add_bead(Bead::background(0.0, 0.0).moving(30.0, 0.0)).unwrap();
/// let mut ledger = EnergyLedger::<8>::new();
/// for _ in 0..20_000 {
///     w.step_with_ledger(&mut ledger).unwrap();
/// }
/// let t = ledger.totals();
/// let drive = t.work[0];
/// assert!(drive.abs() > 0.0 && t.closing_error.abs() <= t.closing_bound);
/// assert!(t.closing_error.abs() <= 1e-12 * drive.abs());
/// ```
#[derive(Clone, Debug)]
pub struct EnergyLedger<const N: usize> {
    now: [Split; N],
    next: [Split; N],
    /// Velocities at the start of the step, by bead (scaled).
    start: [Vec2<f64>; N],
    /// The world's step count and bead count at which `now` holds the
    /// split of its current forces.
    at: Option<(u64, usize)>,
    work: [Sum; CHANNELS],
    /// Sum of the magnitudes of every work term (for the bound).
    work_abs: f64,
    bound: f64,
    kinetic: f64,
    kinetic_start: f64,
    elastic: f64,
    elastic_start: f64,
    steps: u64,
    /// One scaled energy unit in physical units.
    unit: f64,
}

impl<const N: usize> Default for EnergyLedger<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> EnergyLedger<N> {
    /// An empty ledger.
    pub const fn new() -> Self {
        const EMPTY: Split = Split {
            a: [Vec2::new(0.0, 0.0); CHANNELS],
            abs: Vec2::new(0.0, 0.0),
            terms: 0,
        };
        Self {
            now: [EMPTY; N],
            next: [EMPTY; N],
            start: [Vec2::new(0.0, 0.0); N],
            at: None,
            work: [Sum {
                sum: 0.0,
                carry: 0.0,
            }; CHANNELS],
            work_abs: 0.0,
            bound: 0.0,
            kinetic: 0.0,
            kinetic_start: 0.0,
            elastic: 0.0,
            elastic_start: 0.0,
            steps: 0,
            unit: 0.0,
        }
    }

    /// The totals since the ledger started (physical units).
    pub fn totals(&self) -> EnergyTotals {
        let u = self.unit;
        let work = self.work.map(|w| w.value() * u);
        let total = self.work.iter().map(Sum::value).sum::<f64>();
        let closing = (self.kinetic - self.kinetic_start) - total;
        // The ledger's own rounding: each work term (a few operations), the
        // compensated sums, the two kinetic energies and the difference.
        let own = 8.0 * U64 * (self.work_abs + self.kinetic + self.kinetic_start)
            + 2.0 * U64 * total.abs();
        EnergyTotals {
            steps: self.steps,
            work,
            kinetic: self.kinetic * u,
            kinetic_start: self.kinetic_start * u,
            elastic: self.elastic * u,
            elastic_start: self.elastic_start * u,
            closing_error: closing * u,
            closing_bound: (self.bound + own) * u,
            integrator_error: (self.work[1].value() + self.elastic - self.elastic_start) * u,
        }
    }

    /// Starts the totals afresh (the per-bead buffers are overwritten by
    /// the next step anyway).
    fn restart(&mut self, unit: f64) {
        self.at = None;
        self.work = [Sum::default(); CHANNELS];
        self.work_abs = 0.0;
        self.bound = 0.0;
        self.kinetic = 0.0;
        self.kinetic_start = 0.0;
        self.elastic = 0.0;
        self.elastic_start = 0.0;
        self.steps = 0;
        self.unit = unit;
    }
}

/// The scalar's rounding: unit roundoff (relative, zero for fixed point)
/// and absolute resolution (one unit in the last place for fixed point,
/// the smallest subnormal for floats), probed through `from_f64`.
fn rounding<S: Scalar>() -> (f64, f64) {
    let resolves = |x: f64, from: f64| S::from_f64(from + x).to_f64() != from;
    let smallest = |from: f64| {
        let mut x = 1.0f64;
        while x > 1e-320 && resolves(x / 2.0, from) {
            x /= 2.0;
        }
        x
    };
    let absolute = smallest(0.0);
    if absolute > 1e-30 {
        (0.0, absolute)
    } else {
        // `1 + eps/2` ties to even, so the probe finds `eps = 2u`.
        (smallest(1.0) / 2.0, absolute)
    }
}

impl<S: Scalar, const N: usize> World<S, N> {
    /// [`step`](Self::step) with the energy ledger kept: the same step, to
    /// the bit (the ledger only reads the state around the force
    /// evaluations), and the same errors, after which the step is
    /// accounted too.
    pub fn step_with_ledger(&mut self, ledger: &mut EnergyLedger<N>) -> Result<(), StepError> {
        self.step_accounted(ledger, |w, out| {
            let through = w.compute_forces();
            (through, w.split_forces(out, None))
        })
    }

    /// A step with the ledger kept, its forces evaluated by `evaluate`:
    /// into a `force` of zeros, what [`compute_forces`](Self::compute_forces)
    /// leaves there, to the bit, returning the same bead and the
    /// [`split_forces`](Self::split_forces) of that evaluation into its
    /// second argument.
    fn step_accounted(
        &mut self,
        ledger: &mut EnergyLedger<N>,
        mut evaluate: impl FnMut(&mut Self, &mut [Split; N]) -> (Option<usize>, f64),
    ) -> Result<(), StepError> {
        let u = self.units();
        let unit = u.mass * u.length * u.length / (u.time * u.time);
        let here = (self.steps, self.len);
        let n = self.len;
        let accounted = if ledger.at == Some(here) && self.forces_current {
            true
        } else if !self.forces_current {
            // What `step` would evaluate first, then split.
            super::step::clear(self.force.get_mut(..n).unwrap_or(&mut []));
            ledger.restart(unit);
            (_, ledger.elastic_start) = evaluate(self, &mut ledger.now);
            ledger.elastic = ledger.elastic_start;
            ledger.kinetic_start = self.kinetic_scaled();
            ledger.kinetic = ledger.kinetic_start;
            true
        } else {
            ledger.restart(unit);
            false
        };
        for slot in 0..n {
            let id = self.grid.bead(slot);
            if let (Some(s), Some(&v)) = (ledger.start.get_mut(id), self.vel.get(slot)) {
                *s = wide(v);
            }
        }
        let mut elastic = 0.0;
        let result = self.step_with(|w| {
            let through;
            (through, elastic) = evaluate(w, &mut ledger.next);
            through
        });
        if accounted {
            self.account(ledger);
        } else {
            ledger.kinetic_start = self.kinetic_scaled();
            ledger.kinetic = ledger.kinetic_start;
            ledger.elastic_start = elastic;
        }
        ledger.elastic = elastic;
        core::mem::swap(&mut ledger.now, &mut ledger.next);
        ledger.at = Some((self.steps, self.len));
        result
    }

    /// Adds the step just taken to the ledger: every bead's work by
    /// channel, its kinetic energy, and the rounding bound of its kicks.
    fn account(&self, ledger: &mut EnergyLedger<N>) {
        let (rel, ulp) = rounding::<S>();
        // The ledger's `f64` split of each summed term adds its own.
        let rel = rel + 2.0 * U64;
        let inv = self.inv_mass.0.map(|x| x.to_f64());
        let mut kinetic = Sum::default();
        for slot in 0..self.len {
            let id = self.grid.bead(slot);
            let s = self.species.get(slot).copied().unwrap_or(0) as usize;
            let m = 1.0 / inv.get(s).copied().unwrap_or(1.0);
            let (Some(a0), Some(a1), Some(&v0), Some(&v1)) = (
                ledger.now.get(id),
                ledger.next.get(id),
                ledger.start.get(id),
                self.vel.get(slot),
            ) else {
                continue;
            };
            let v1 = wide(v1);
            let sum = v0 + v1;
            for (c, w) in ledger.work.iter_mut().enumerate() {
                let (Some(&x0), Some(&x1)) = (a0.a.get(c), a1.a.get(c)) else {
                    continue;
                };
                let term = 0.25 * m * (x0 + x1).dot(sum);
                w.add(term);
                let da = x0 + x1;
                ledger.work_abs += 0.25 * m * (da.x.abs() * sum.x.abs() + da.y.abs() * sum.y.abs());
            }
            kinetic.add(0.5 * m * v1.norm2());
            // Each half kick rounds the sum of its terms, the product by
            // 1/m, the drive's addition and the new velocity; per
            // component, with |v'| at most |v| plus the kick.
            let half = |v: f64, abs: f64, terms: u32| {
                rel * (f64::from(terms + 2) * abs + v.abs()) + 2.0 * ulp
            };
            let dx =
                half(v0.x.abs() + a0.abs.x, a0.abs.x, a0.terms) + half(v1.x, a1.abs.x, a1.terms);
            let dy =
                half(v0.y.abs() + a0.abs.y, a0.abs.y, a0.terms) + half(v1.y, a1.abs.y, a1.terms);
            // Velocity Verlet's kick adds half the acceleration.
            ledger.bound += 0.5 * m * (sum.x.abs() * dx + sum.y.abs() * dy);
        }
        ledger.kinetic = kinetic.value();
        ledger.steps += 1;
    }

    /// The kinetic energy `sum m v² / 2` (scaled units).
    fn kinetic_scaled(&self) -> f64 {
        let inv = self.inv_mass.0.map(|x| x.to_f64());
        let mut kinetic = Sum::default();
        for slot in 0..self.len {
            let s = self.species.get(slot).copied().unwrap_or(0) as usize;
            let m = 1.0 / inv.get(s).copied().unwrap_or(1.0);
            let v = self.vel.get(slot).map_or(Vec2::ZERO, |&v| wide(v));
            kinetic.add(0.5 * m * v.norm2());
        }
        kinetic.value()
    }
}
