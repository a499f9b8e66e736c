//! Check (d): the energy ledgers. The kernel's
//! ([`swirl_kernel::EnergyLedger`]) and the reference's own
//! (`crate::reference::ledger`) account the same window from the same
//! state, and every channel's work, `ΔKE` and `ΔU` are compared relative
//! to the injected work (the reference's drive work).
//!
//! The common start is the kernel's state after the horizon's warm-up, read
//! back and given to a fresh kernel world and a fresh reference (both
//! evaluate its forces afresh, so both ledgers account the window's first
//! step). The window is [`WINDOW`] steps, over which the horizon check
//! holds an f64-class kernel within 1e-9 d of the reference.
//!
//! **Tolerance.** Two things part the ledgers: the scalar's force rounding,
//! at most the force check's tolerance `e_F` relative to `F_typ` (1e-12 for
//! f64, 1e-5 for f32), and the trajectories' own parting, `delta` (the RMS
//! position difference at the end of the window, in `d`, measured in the
//! same run). A contact force is `k xi` with `xi` up to the maximum overlap
//! `x d`, so a position difference `delta d` changes it by `delta / x` of
//! its size. Every power term is then off by at most `e_F + delta / x` of
//! its magnitude, and a channel's work by that much of the gross work `G`
//! (the sum of the magnitudes of every channel's work and of `ΔKE`, `ΔU`):
//! `|W_kernel - W_ref| <= (e_F + delta / x) G`, and the check holds the
//! kernel to that bound (`MARGIN` = 1: it adds every term's error at its
//! worst, and measured differences are 10 to 600 times below it; on the
//! small fig45 plate with an intruder, 1.7e-13 of the bound's 1.1e-11 in
//! f64, 7.9e-9 of 8.5e-8 in I16F48, 2.2e-4 of 7.1e-3 in f32). The parting
//! `delta` is only allowed up to what the horizon check allows the scalar
//! over these steps (1e-9 d for f64 and I16F48, 1e-3 d for f32): beyond it
//! the trajectories are no longer one and the check fails.

use super::bridge::{Tamper, placed, reference_of, rms_difference};
use super::force_tolerance;
use super::stepped::Stepped;
use crate::reference::CHANNEL_NAMES;
use crate::scenario::Scenario;
use swirl_kernel::{EnergyLedger, Error, Scalar, Stiffness};

/// Steps of the window (the horizon check's `CLOSE_STEPS`).
pub const WINDOW: u64 = super::horizon::CLOSE_STEPS;
/// Factor between the error bound of the module docs and the tolerance
/// (1: the bound already adds every term's error at its worst).
pub(crate) const MARGIN: f64 = 1.0;

/// The compared entries: the six works, then `ΔKE` and `ΔU`.
pub(crate) const ENTRIES: [&str; 8] = [
    CHANNEL_NAMES[0],
    CHANNEL_NAMES[1],
    CHANNEL_NAMES[2],
    CHANNEL_NAMES[3],
    CHANNEL_NAMES[4],
    CHANNEL_NAMES[5],
    "delta_ke",
    "delta_u",
];

/// One entry of both ledgers (physical energy units).
#[derive(Clone, Debug, Default, serde::Serialize)]
pub(crate) struct Entry {
    /// Its name ([`ENTRIES`]).
    pub(crate) name: &'static str,
    /// The kernel's value.
    pub(crate) kernel: f64,
    /// The reference's value.
    pub(crate) reference: f64,
    /// `|kernel - reference| / |injected work|`.
    pub(crate) relative: f64,
}

/// The two ledgers over one window, compared.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct Comparison {
    /// Steps accounted by both.
    pub steps: u64,
    /// The reference's drive work over the window (physical units).
    pub(crate) injected: f64,
    /// The gross work `G` of the module docs.
    pub(crate) gross: f64,
    /// RMS position difference at the end of the window (units of `d`).
    pub(crate) parted: f64,
    /// The largest `parted` allowed (units of `d`).
    pub(crate) parted_limit: f64,
    /// Each entry.
    pub(crate) entries: Vec<Entry>,
    /// The largest `relative`.
    pub(crate) worst: f64,
    /// The tolerance on `relative`.
    pub(crate) tolerance: f64,
    /// The kernel's and the reference's closing errors over the window,
    /// relative to the injected work.
    pub(crate) closing: [f64; 2],
}

impl Comparison {
    /// Whether every entry is within the tolerance, with work injected.
    pub(crate) fn pass(&self) -> bool {
        self.injected > 0.0
            && self.steps > 0
            && self.parted <= self.parted_limit
            && self.worst <= self.tolerance
    }
}

/// Compares the entries (in [`ENTRIES`] order) of the kernel and the
/// reference: each relative to the reference's injected work, against
/// `MARGIN (force_rel + parted / max_overlap) G / injected`, with `parted`
/// (in `d`) at most `parted_limit`.
pub(crate) fn compare(
    kernel: &[f64; 8],
    reference: &[f64; 8],
    force_rel: f64,
    (parted, parted_limit): (f64, f64),
    max_overlap: f64,
) -> Comparison {
    let injected = reference[0];
    let gross: f64 = reference.iter().map(|x| x.abs()).sum();
    let scale = injected.abs().max(f64::MIN_POSITIVE);
    let entries: Vec<Entry> = ENTRIES
        .iter()
        .zip(kernel.iter().zip(reference))
        .map(|(&name, (&k, &r))| Entry {
            name,
            kernel: k,
            reference: r,
            relative: (k - r).abs() / scale,
        })
        .collect();
    let worst = entries.iter().map(|e| e.relative).fold(0.0, |a: f64, b| {
        if b.is_nan() { f64::INFINITY } else { a.max(b) }
    });
    Comparison {
        injected,
        gross,
        parted,
        parted_limit,
        worst,
        tolerance: MARGIN * (force_rel + parted / max_overlap) * gross / scale,
        entries,
        ..Comparison::default()
    }
}

/// Runs both ledgers over [`WINDOW`] steps from the common start after
/// `warmup_steps` of the kernel (each kernel world passed through
/// `tamper`).
pub(crate) fn check<S: Scalar + Send + Sync, const N: usize>(
    scenario: &Scenario,
    warmup_steps: u64,
    tamper: Tamper<'_, S, N>,
) -> Result<Comparison, Error> {
    let params = scenario.params();
    let resolved = params.validate()?;
    // The scenario's world, as `swirl run --ledger` steps it.
    let kind = crate::run::ledger::ledger_world(scenario.run.world);
    let mut world = Stepped::new(kind, placed::<S, N>(scenario, scenario.run.seed)?);
    tamper(world.world_mut());
    if world.run(warmup_steps).is_err() {
        return Ok(Comparison::default());
    }
    // The warmed world itself goes on, as in the horizon check (rebuilding
    // it from its bodies would refuse the overlaps of touching contacts);
    // its stored forces saw the half-step velocities, so both evaluate the
    // common start afresh.
    world.world_mut().reevaluate_forces();
    let mut reference = reference_of(world.world());
    let mut kernel_ledger = Box::new(EnergyLedger::<N>::new());
    let mut reference_ledger = reference.start_ledger();
    // On a world whose forces are current, the kernel's ledger starts after
    // its first step: the reference's totals after that step are its start.
    if world.step_with_ledger(&mut kernel_ledger).is_err() {
        return Ok(Comparison::default());
    }
    reference.step_with_ledger(&mut reference_ledger);
    let first = reference_ledger.totals();
    let mut steps = 0;
    for _ in 0..WINDOW {
        if world.step_with_ledger(&mut kernel_ledger).is_err() {
            break;
        }
        reference.step_with_ledger(&mut reference_ledger);
        steps += 1;
    }
    let (k, r) = (kernel_ledger.totals(), reference_ledger.totals());
    let mut kernel = [0.0; 8];
    kernel[..6].copy_from_slice(&k.work);
    kernel[6] = k.kinetic - k.kinetic_start;
    kernel[7] = k.elastic - k.elastic_start;
    let mut refr = [0.0; 8];
    for (c, (end, start)) in refr.iter_mut().zip(r.work.iter().zip(&first.work)) {
        *c = end - start;
    }
    refr[6] = r.kinetic - first.kinetic;
    refr[7] = r.elastic - first.elastic;
    let p = &resolved.params;
    let typical = (resolved.stiffness * p.bead_mass).sqrt() * p.amplitude * p.omega;
    let max_overlap = match p.stiffness {
        Stiffness::MaxOverlap(x) => x,
        // The overlap at which a bead hitting the wall at the plate speed
        // stops, in d.
        Stiffness::Direct(k) => p.amplitude * p.omega * (p.bead_mass / k).sqrt() / p.bead_radius,
    };
    let parted = rms_difference(world.world(), &reference);
    let limit = if super::unit_roundoff::<S>() < 1e-12 {
        super::horizon::CLOSE
    } else {
        super::horizon::PARTED
    };
    let mut c = compare(
        &kernel,
        &refr,
        force_tolerance::<S>(typical, &resolved),
        (parted, limit),
        max_overlap,
    );
    c.steps = if k.steps == r.steps - first.steps {
        steps
    } else {
        0
    };
    let scale = c.injected.abs().max(f64::MIN_POSITIVE);
    c.closing = [k.closing_error / scale, r.closing_error() / scale];
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Entries as a real comparison has them: drive 100, dissipation and
    /// a change of kinetic and elastic energy.
    fn reference() -> [f64; 8] {
        [100.0, -5.0, -40.0, -20.0, -25.0, -10.0, 5.0, 5.0]
    }

    /// Equal ledgers up to rounding pass; the tolerance is the formula of
    /// the module docs.
    #[test]
    fn ledgers_within_rounding_pass() {
        let r = reference();
        let k = r.map(|x| x * (1.0 + 1e-13));
        let c = compare(&k, &r, 1e-12, (1e-12, 1e-9), 0.01);
        assert!(c.worst > 0.0 && c.worst < 1e-12, "{c:?}");
        let want = MARGIN * (1e-12 + 1e-10) * 210.0 / 100.0;
        assert!((c.tolerance / want - 1.0).abs() < 1e-12, "{c:?}");
        let c = Comparison { steps: 1, ..c };
        assert!(c.pass());
        // The same ledgers from trajectories parted beyond the limit fail.
        let far = Comparison {
            steps: 1,
            ..compare(&k, &r, 1e-12, (2e-9, 1e-9), 0.01)
        };
        assert!(!far.pass());
    }

    /// A ledger with one entry wrong fails, whichever entry it is: off by
    /// 1e-6 of the injected work is about 50 times the tolerance at f64
    /// rounding and 1e-10 d of parting (2.1e-8).
    #[test]
    fn a_wrong_channel_fails() {
        let r = reference();
        for i in 0..8 {
            let mut k = r;
            k[i] += 1e-4;
            let c = Comparison {
                steps: 1,
                ..compare(&k, &r, 1e-12, (1e-10, 1e-9), 0.01)
            };
            assert!(!c.pass(), "{}: {c:?}", ENTRIES[i]);
            assert!((c.entries[i].relative - 1e-6).abs() < 1e-9);
        }
        // A NaN anywhere fails too, and so does a window without work.
        let mut k = r;
        k[4] = f64::NAN;
        assert!(
            !Comparison {
                steps: 1,
                ..compare(&k, &r, 1e-12, (0.0, 1e-9), 0.01)
            }
            .pass()
        );
        let mut none = r;
        none[0] = 0.0;
        assert!(
            !Comparison {
                steps: 1,
                ..compare(&none, &none, 1e-12, (0.0, 1e-9), 0.01)
            }
            .pass()
        );
    }
}
