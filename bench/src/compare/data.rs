//! The comparison's numbers as CSV files for the docs to quote
//! (`--data DIR`): `bench-speed.csv`, one row per case and side, and
//! `bench-ratios.csv`, one row per case and ratio, each with its units
//! sidecar (`bench-speed.units.json`, `bench-ratios.units.json`).

use super::Plan;
use super::measured::{Clock, Measured, Ratio, Side, ratios, sides};
use crate::worker::Precision;
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::units::{Column, Dim, UnitSystem, sidecar, sidecar_name};

/// Header of `bench-speed.csv`.
const SPEED_HEADER: &str = "case,beads,side,timed_steps,runs,cpu_ns_per_bead_step,\
                            wall_ns_per_bead_step,check_max_dr_d";

/// Header of `bench-ratios.csv`.
const RATIO_HEADER: &str = "case,beads,ratio,lammps_deck,cpu,wall";

/// The columns of `bench-speed.csv`: name, unit, meaning.
const SPEED_COLUMNS: [(&str, &str, &str); 8] = [
    ("case", "1", "the benchmark case (scene)"),
    ("beads", "1", "bodies in the scene, intruders included"),
    (
        "side",
        "1",
        "the stepper measured: a swirl scalar or a LAMMPS deck",
    ),
    ("timed_steps", "1", "steps timed per run"),
    ("runs", "1", "timed runs of the side"),
    (
        "cpu_ns_per_bead_step",
        "ns",
        "median CPU time per bead and step",
    ),
    (
        "wall_ns_per_bead_step",
        "ns",
        "median wall-clock time per bead and step",
    ),
    (
        "check_max_dr_d",
        "d",
        "largest position difference from swirl f64 after the check steps, in bead diameters",
    ),
];

/// The columns of `bench-ratios.csv`: name, unit, meaning.
const RATIO_COLUMNS: [(&str, &str, &str); 6] = [
    ("case", "1", "the benchmark case (scene)"),
    ("beads", "1", "bodies in the scene, intruders included"),
    (
        "ratio",
        "1",
        "which sides are compared: the faster over the slower one's steps per second",
    ),
    (
        "lammps_deck",
        "1",
        "the LAMMPS deck of a ratio against LAMMPS",
    ),
    ("cpu", "1", "the ratio of the median CPU times"),
    ("wall", "1", "the ratio of the median wall-clock times"),
];

/// The units sidecar of `file` with `columns`.
fn units(file: &str, columns: &[(&str, &'static str, &str)]) -> String {
    let cols: Vec<Column> = columns
        .iter()
        .map(|&(name, unit, meaning)| Column::new(name, Dim::Named(unit), meaning))
        .collect();
    sidecar(file, UnitSystem::Cgs, &cols, |_| None)
}

/// A number for a CSV cell: empty when not finite, else four significant
/// digits.
fn cell(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.4}")
    } else {
        String::new()
    }
}

/// `bench-speed.csv`: median ns per bead-step of every side on both
/// clocks, and each side's check distance to swirl f64 (`d`).
pub fn speed_csv(plan: &Plan<'_>, measured: &[Measured]) -> String {
    let mut out = format!("{SPEED_HEADER}\n");
    for m in measured {
        for side in sides(plan) {
            let check = match side {
                Side::Swirl(p) => m.early.of(p).map(|d| d.max),
                Side::Lammps(d) => m.early.deck(d).map(|d| d.max),
                Side::Fastest => None,
            };
            let _ = writeln!(
                out,
                "{},{},{},{},{},{},{},{}",
                m.case.name,
                m.case.beads,
                side.label(),
                plan.steps,
                m.seconds(side, Clock::Cpu).len(),
                cell(m.ns_per_bead_step(side, Clock::Cpu, plan.steps)),
                cell(m.ns_per_bead_step(side, Clock::Wall, plan.steps)),
                check.map_or(String::new(), |d| format!("{d:.1e}")),
            );
        }
    }
    out
}

/// The ratios of the speed table, and each swirl float scalar against
/// every deck on its own.
fn all_ratios(plan: &Plan<'_>) -> Vec<Ratio> {
    let mut out = ratios(plan);
    if plan.lmp.is_none() {
        return out;
    }
    for &p in plan
        .scalars
        .iter()
        .filter(|p| !matches!(p, Precision::Fixed | Precision::FixedPairs))
    {
        for &d in plan.drives {
            out.push(Ratio {
                header: format!("{} / LAMMPS {}", p.label(), d.fix()),
                faster: Side::Swirl(p),
                slower: Side::Lammps(d),
                digits: 2,
            });
        }
    }
    out
}

/// `bench-ratios.csv`: every ratio on both clocks; `lammps_deck` names the
/// deck a ratio against LAMMPS used.
pub fn ratios_csv(plan: &Plan<'_>, measured: &[Measured]) -> String {
    let mut out = format!("{RATIO_HEADER}\n");
    for m in measured {
        for r in all_ratios(plan) {
            let deck = match r.slower {
                Side::Lammps(d) => d.fix(),
                Side::Fastest => m.fastest().map_or("none passed", |d| d.fix()),
                Side::Swirl(_) => "",
            };
            let _ = writeln!(
                out,
                "{},{},{},{},{},{}",
                m.case.name,
                m.case.beads,
                r.header,
                deck,
                cell(m.ratio(&r, Clock::Cpu, plan.steps)),
                cell(m.ratio(&r, Clock::Wall, plan.steps)),
            );
        }
    }
    out
}

/// Writes both files into `dir` (each through a sibling temporary file
/// renamed over it).
pub fn write(dir: &Path, plan: &Plan<'_>, measured: &[Measured]) -> Result<(), String> {
    for (name, text, columns) in [
        (
            "bench-speed.csv",
            speed_csv(plan, measured),
            &SPEED_COLUMNS[..],
        ),
        (
            "bench-ratios.csv",
            ratios_csv(plan, measured),
            &RATIO_COLUMNS[..],
        ),
    ] {
        crate::write_atomically(&dir.join(name), &text)?;
        crate::write_atomically(&dir.join(sidecar_name(name)), &units(name, columns))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sidecars name exactly the headers' columns, and the committed
    /// data in `docs/data` carries them as `--data` writes them.
    #[test]
    fn the_sidecars_cover_the_headers_and_docs_data_has_them() {
        let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/data");
        for (name, header, columns) in [
            ("bench-speed.csv", SPEED_HEADER, &SPEED_COLUMNS[..]),
            ("bench-ratios.csv", RATIO_HEADER, &RATIO_COLUMNS[..]),
        ] {
            let names: Vec<&str> = columns.iter().map(|c| c.0).collect();
            assert_eq!(names.join(","), header);
            let committed = std::fs::read_to_string(docs.join(name)).unwrap();
            assert_eq!(committed.lines().next(), Some(header), "{name}");
            let side = std::fs::read_to_string(docs.join(sidecar_name(name)));
            assert_eq!(side.ok(), Some(units(name, columns)), "docs/data: {name}");
        }
    }
}
