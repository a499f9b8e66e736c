//! The markdown of the same-physics check (every side's end state against
//! swirl f64, and the verdict per LAMMPS deck) and of LAMMPS's own timing
//! breakdown.

use super::measured::{Agreement, Measured, med};
use super::{Plan, SAME_TRAJECTORY};
use crate::harness::Bench;
use crate::lammps::Drive;
use crate::sample::Sample;
use crate::table::Table;
use crate::worker::Precision;

/// The swirl scalars compared with f64 in the check table (all but f64).
fn others(plan: &Plan<'_>) -> Vec<Precision> {
    plan.scalars
        .iter()
        .copied()
        .filter(|&p| p != Precision::F64)
        .collect()
}

/// The LAMMPS decks that ran.
fn decks<'a>(plan: &Plan<'a>) -> &'a [Drive] {
    if plan.lmp.is_some() { plan.drives } else { &[] }
}

/// `"f32 / f64 / fixed / LAMMPS addforce"`: the sides of the end-state
/// columns.
fn end_state_sides(plan: &Plan<'_>) -> String {
    let mut names: Vec<String> = plan.scalars.iter().map(|p| p.label().into()).collect();
    names.extend(decks(plan).iter().map(|d| format!("LAMMPS {}", d.fix())));
    names.join(" / ")
}

/// The check table's header.
pub fn check_header(plan: &Plan<'_>) -> Vec<String> {
    let mut header = vec!["case".to_string(), "after steps".to_string()];
    header.extend(
        others(plan)
            .iter()
            .map(|p| format!("{} vs f64: max Δr (d)", p.label())),
    );
    for d in decks(plan) {
        header.push(format!("LAMMPS {} vs f64: max Δr (d)", d.fix()));
        header.push(format!("LAMMPS {} vs f64: rms Δr (d)", d.fix()));
    }
    header.extend([
        format!("KE {} (erg)", end_state_sides(plan)),
        format!("r_cm {} (cm)", end_state_sides(plan)),
        "contacts/bead".to_string(),
    ]);
    header
}

/// The deviation cells of one agreement: each other scalar's max, then
/// each deck's max and rms.
fn agreement_cells(plan: &Plan<'_>, a: &Agreement) -> Vec<String> {
    let e = |d: Option<f64>| d.map_or("—".to_string(), |d| format!("{d:.1e}"));
    let mut cells: Vec<String> = others(plan)
        .iter()
        .map(|&p| e(a.of(p).map(|d| d.max)))
        .collect();
    for &d in decks(plan) {
        cells.push(e(a.deck(d).map(|d| d.max)));
        cells.push(e(a.deck(d).map(|d| d.rms)));
    }
    cells
}

/// The row at the end of the first timed run; `None` if a side has no run.
pub fn late_row(bench: &Bench, plan: &Plan<'_>, m: &Measured) -> Option<Vec<String>> {
    let firsts: Vec<&Sample> = plan
        .scalars
        .iter()
        .map(|&p| m.samples(p).first())
        .collect::<Option<_>>()?;
    let reference = m.samples(Precision::F64).first()?;
    let mut ke: Vec<String> = firsts
        .iter()
        .map(|s| format!("{:.5e}", s.kinetic_energy))
        .collect();
    let mut rcm: Vec<String> = firsts.iter().map(|s| format!("{:.5}", s.r_cm)).collect();
    for &d in decks(plan) {
        let o = m.outcomes(d).first();
        ke.push(o.map_or("—".into(), |o| format!("{:.5e}", o.kinetic_energy)));
        rcm.push(o.map_or("—".into(), |o| format!("{:.5}", o.r_cm)));
    }
    let mut row = vec![
        m.case.name.clone(),
        format!("{} (timed run)", bench.warmup + plan.steps),
    ];
    row.extend(agreement_cells(plan, &m.late));
    row.extend([
        ke.join(" / "),
        rcm.join(" / "),
        format!("{:.2}", reference.contacts_per_bead),
    ]);
    Some(row)
}

/// The verdict on each LAMMPS deck against swirl f64 after the check
/// steps.
fn verdicts(plan: &Plan<'_>, m: &Measured) -> Vec<String> {
    let own = m.early.swirl.first().map_or(String::new(), |(p, own)| {
        format!(
            ", while swirl's own {} run parts from f64 by {:.1e} d",
            p.label(),
            own.max
        )
    });
    m.early
        .lammps
        .iter()
        .map(|(drive, d)| {
            if d.max <= SAME_TRAJECTORY {
                format!(
                    "- {} (LAMMPS `fix {}`): **same trajectory** — LAMMPS and swirl f64 stay \
                     within {:.1e} d of each other for {} steps (limit {SAME_TRAJECTORY:.0e} \
                     d){own}: what is left is round-off.",
                    m.case.name,
                    drive.fix(),
                    d.max,
                    plan.check_steps
                )
            } else {
                format!(
                    "- {} (LAMMPS `fix {}`): **MISMATCH** — LAMMPS and swirl f64 part by \
                     {:.1e} d within {} steps (limit {SAME_TRAJECTORY:.0e} d): the two sides \
                     do not simulate the same system, and this deck's timings compare \
                     different things (it is never the headline).",
                    m.case.name,
                    drive.fix(),
                    d.max,
                    plan.check_steps
                )
            }
        })
        .collect()
}

/// The same-physics section.
pub fn render_check(bench: &Bench, plan: &Plan<'_>, measured: &[Measured]) -> String {
    let mut t = Table::new(check_header(plan));
    for m in measured {
        let mut early = vec![m.case.name.clone(), plan.check_steps.to_string()];
        early.extend(agreement_cells(plan, &m.early));
        t.row(early);
        if let Some(row) = late_row(bench, plan, m) {
            t.row(row);
        }
    }
    let verdicts: Vec<String> = measured.iter().flat_map(|m| verdicts(plan, m)).collect();
    format!(
        "\nSame physics? Per-bead distance of the end states to swirl f64, in bead radii `d` \
         (plate frame): after a short untimed run from the placed beads given random velocities \
         (uniform in the disc of radius `A w`, so that bead-bead, bead-wall and drive forces \
         all act), and at the end of the first timed run. Only LAMMPS is held to a limit; the \
         other swirl scalars part from f64 by their round-off. The dynamics is chaotic, so \
         round-off grows until the trajectories are unrelated; by then only collective \
         quantities can agree.\n\n{}{}",
        t.render(),
        if verdicts.is_empty() {
            String::new()
        } else {
            format!("\n{}\n", verdicts.join("\n"))
        }
    )
}

/// LAMMPS's own breakdown of its loop time, per case and deck.
pub fn render_breakdown(plan: &Plan<'_>, measured: &[Measured]) -> String {
    let names = ["Pair", "Neigh", "Comm", "Output", "Modify", "Other"];
    let mut header = vec!["case".to_string(), "deck".to_string()];
    header.extend(names.iter().map(|n| format!("{n} %")));
    header.push("neighbour builds".into());
    let mut t = Table::new(header);
    for m in measured {
        for (drive, outcomes) in &m.lammps {
            let mut row = vec![m.case.name.clone(), format!("fix {}", drive.fix())];
            for name in names {
                row.push(format!(
                    "{:.1}",
                    med(outcomes.iter().filter_map(|o| o
                        .sections
                        .iter()
                        .find(|s| s.name == name)
                        .map(|s| s.percent)))
                ));
            }
            row.push(
                outcomes
                    .first()
                    .map_or(String::new(), |o| o.neighbor_builds.to_string()),
            );
            t.row(row);
        }
    }
    format!(
        "\nWhere LAMMPS spends its loop time (its own breakdown, median %; skin {} cm; \
         `Modify` = the fixes: nve, wall/gran, the drive's fix, enforce2d):\n\n{}",
        plan.skin,
        t.render()
    )
}
